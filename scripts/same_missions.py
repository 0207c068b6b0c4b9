"""Check that a change keeps missions exactly as they were.

Missions are deterministic with ``--no-compute-time``: the same scenario,
strategy and seed give the same ``events.log`` and ``result.json`` (less the
wall-clock fields). This script runs a set of missions with the code of the
checkout it sits in, and compares two such runs.

    python scripts/same_missions.py run OUT [--suite paper|search|warehouse] [--seeds 0 1]
        [--strategies planned reactive] [--time-limit S] [--jobs 2]
    python scripts/same_missions.py compare BEFORE AFTER [--ignore KEY,KEY]

To take the "before" run from an older commit, check it out beside this one
(``git worktree add /tmp/before REV``) and run that checkout's copy of this
script with the same Python. Exit status: 0 the same, 1 a difference, 2 bad use.
"""

import argparse
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from kbsearch.mission.output import WALL_CLOCK_FIELDS

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "sim" / "scenarios"
SUITES = {
    "paper": sorted((SCENARIOS / "paper").glob("s*.yaml")),
    "search": sorted((SCENARIOS / "search").glob("search*.yaml")),
    "warehouse": sorted((SCENARIOS / "warehouse").glob("warehouse*.yaml")),
}


def _mission(
    out: Path, scenario: Path, strategy: str, seed: int, time_limit: float | None
) -> tuple[str, int]:
    name = f"{scenario.stem}-{strategy}-{seed}"
    command = [
        sys.executable, "-m", "kbsearch", "run", str(scenario.relative_to(ROOT)),
        "--strategy", strategy, "--seed", str(seed), "--out", str(out / name),
        "--no-compute-time", "--no-pictures",
    ]  # fmt: skip
    if time_limit is not None:
        command += ["--time-limit", str(time_limit)]
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    return name, done.returncode


def run(args: argparse.Namespace) -> int:
    jobs = [
        (sc, st, seed) for sc in SUITES[args.suite] for st in args.strategies for seed in args.seeds
    ]
    args.out.mkdir(parents=True, exist_ok=True)
    with ThreadPoolExecutor(args.jobs) as pool:
        for name, status in pool.map(lambda j: _mission(args.out, *j, args.time_limit), jobs):
            print(f"{name}: exit {status}", flush=True)
    return 0


def _result(path: Path, ignore=()) -> dict:
    result = json.loads(path.read_text())
    for key in (*WALL_CLOCK_FIELDS, *ignore):
        result.pop(key, None)
    return result


def _first_difference(a: list[str], b: list[str]) -> str:
    for number, (x, y) in enumerate(zip(a, b, strict=False), start=1):
        if x != y:
            return f"line {number}:\n    - {x}\n    + {y}"
    return f"one has {len(a)} lines, the other {len(b)}"


def compare(args: argparse.Namespace) -> int:
    missions = sorted(p.name for p in args.before.iterdir() if (p / "result.json").is_file())
    if not missions:
        print(f"{args.before}: no missions", file=sys.stderr)
        return 2
    differ = 0
    for name in missions:
        a, b = args.before / name, args.after / name
        if not (b / "result.json").is_file():
            print(f"{name}: missing in {args.after}")
            differ += 1
            continue
        events_a = (a / "events.log").read_text().splitlines()
        events_b = (b / "events.log").read_text().splitlines()
        if events_a != events_b:
            print(f"{name}: events.log differs at {_first_difference(events_a, events_b)}")
            differ += 1
            continue
        ignore = [k for k in args.ignore.split(",") if k]
        ra, rb = _result(a / "result.json", ignore), _result(b / "result.json", ignore)
        if ra != rb:
            keys = sorted(k for k in ra.keys() | rb.keys() if ra.get(k) != rb.get(k))
            print(f"{name}: result.json differs in {', '.join(keys)}")
            differ += 1
    print(f"{len(missions) - differ} of {len(missions)} missions the same")
    return 1 if differ else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the missions into OUT")
    r.add_argument("out", type=Path)
    r.add_argument("--suite", choices=sorted(SUITES), default="paper")
    r.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    r.add_argument("--strategies", nargs="+", default=["planned", "reactive"])
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--time-limit", type=float, help="of each mission (warehouse: a few rounds)")
    r.set_defaults(run=run)
    c = sub.add_parser("compare", help="compare two runs")
    c.add_argument("before", type=Path)
    c.add_argument("after", type=Path)
    c.add_argument(
        "--ignore",
        default="",
        metavar="KEY,KEY",
        help="result.json keys a change added or meant to change",
    )
    c.set_defaults(run=compare)
    args = parser.parse_args()
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
