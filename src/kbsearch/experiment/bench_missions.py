"""Missions over a suite of scenarios (``kbsearch bench missions``).

Each trial is a (scenario, strategy, seed); strategies share seeds, so the
comparison is paired. Each finished trial is appended at once to a JSON
lines file and flushed, so an interrupted sweep loses only the trials
running; ``resume`` skips the trials already there. A truncated last line,
as left by a machine that died mid-write, is skipped and reported.
"""

import json
import logging
import os
import statistics
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from kbsearch.mission.executive import MissionConfig, run_mission
from kbsearch.resources import sim_dir

_log = logging.getLogger(__name__)

SUITES = {
    "paper": [f"paper/s{i}.yaml" for i in range(1, 9)],
    "scaling": [f"paper/s{i}.yaml" for i in range(1, 9)]
    + ["scale12.yaml", "scale16.yaml", "scale24.yaml"],
}


def suite_files(suite: str) -> list[Path]:
    if suite in SUITES:
        return [sim_dir() / "scenarios" / name for name in SUITES[suite]]
    return [Path(line.strip()) for line in Path(suite).read_text().splitlines() if line.strip()]


def read_results(path: Path) -> list[dict]:
    """Read a JSON lines results file; skip (and log) lines that do not parse."""
    rows = []
    if not path.exists():
        return rows
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError:
            _log.warning("%s:%d: skipped a truncated or broken line", path, number)
    return rows


def _trial(scenario: Path, strategy: str, seed: int, time_limit: float) -> dict:
    result = run_mission(MissionConfig(scenario, strategy, seed, None, time_limit, pictures=False))
    result.pop("scenes_over_time", None)
    return result


def run(
    out: Path | None = None,
    suite: str = "paper",
    strategies: tuple[str, ...] = ("planned", "reactive"),
    trials: int = 1,
    jobs: int = 2,
    time_limit: float = 1800.0,
    resume: bool = True,
) -> dict:
    """Run the suite; append each trial to ``out`` (JSON lines); return a summary."""
    out = Path(out) if out else Path("results/missions.jsonl")
    if out.suffix == ".json":
        out = out.with_suffix(".jsonl")
    out.parent.mkdir(parents=True, exist_ok=True)
    done = (
        {(Path(r["scenario"]).name, r["strategy"], r["seed"]) for r in read_results(out)}
        if resume
        else set()
    )
    tasks = [
        (f, s, seed)
        for f in suite_files(suite)
        for seed in range(trials)
        for s in strategies
        if (f.name, s, seed) not in done
    ]
    with open(out, "a", encoding="utf-8") as stream, ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(_trial, f, s, seed, time_limit) for f, s, seed in tasks]
        for future in as_completed(futures):
            stream.write(json.dumps(future.result()) + "\n")
            stream.flush()
            os.fsync(stream.fileno())
    rows = read_results(out)
    summary = {}
    for strategy in strategies:
        mine = [r for r in rows if r["strategy"] == strategy]
        found = [r for r in mine if r["outcome"] == "found"]
        summary[strategy] = {
            "trials": len(mine),
            "found": len(found),
            "false_finds": sum(r["outcome"] == "false_find" for r in mine),
            "mean_time_found_s": statistics.mean(r["mission_time_s"] for r in found)
            if found
            else None,
            "mean_compute_share": statistics.mean(r["compute_share"] for r in mine)
            if mine
            else None,
        }
    return {"results_file": str(out), "ran": len(tasks), **summary}
