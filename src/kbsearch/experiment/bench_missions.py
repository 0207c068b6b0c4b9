"""Missions over a suite of scenarios (``kbsearch bench missions``).

Each trial is a (scenario, strategy, seed); strategies share seeds, so the
comparison is paired. Each finished trial is appended at once to a JSON
lines file and flushed, so an interrupted sweep loses only the trials
running; ``resume`` skips the trials already there. A truncated last line,
as left by a machine that died mid-write, is skipped and reported.
"""

import logging
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import replace
from pathlib import Path

from kbsearch.errors import KbsearchError
from kbsearch.mission.executive import MissionConfig, run_mission
from kbsearch.mission.output import MissionResult, append_result, read_results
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


def _trial(scenario: Path, strategy: str, seed: int, time_limit: float) -> MissionResult:
    result = run_mission(MissionConfig(scenario, strategy, seed, None, time_limit, pictures=False))
    return replace(result, scenes_over_time=None)


def _pending(out: Path, suite: str, strategies, trials: int, resume: bool) -> list[tuple]:
    rows = read_results(out)
    if rows and not resume:
        raise KbsearchError(
            f"{out} already holds {len(rows)} trials: pass --resume to go on with them, "
            "or choose another --out"
        )
    done = {(Path(r.scenario).name, r.strategy, r.seed) for r in rows}
    return [
        (f, s, seed)
        for f in suite_files(suite)
        for seed in range(trials)
        for s in strategies
        if (f.name, s, seed) not in done
    ]


def _completed(tasks, jobs: int, time_limit: float, scheduler: str | None):
    """Run the trials; yield each result as it finishes."""
    if scheduler is None:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = [pool.submit(_trial, f, s, seed, time_limit) for f, s, seed in tasks]
            for future in as_completed(futures):
                yield future.result()
        return
    import distributed  # the one place dask is used

    try:
        client = distributed.Client(scheduler, timeout="20s")
    except OSError as error:
        raise KbsearchError(f"no Dask scheduler at {scheduler}: {error}") from None
    with client:
        crowded = {w: n for w, n in client.nthreads().items() if n != 1}
        if crowded:
            raise KbsearchError(
                f"Dask workers {', '.join(crowded)} run {sorted(set(crowded.values()))} "
                "threads: start them with --nthreads 1, as pyswip is one Prolog per process"
            )
        futures = [
            client.submit(_trial, f, s, seed, time_limit, pure=False) for f, s, seed in tasks
        ]
        for future in distributed.as_completed(futures):
            yield future.result()


class Progress:
    """A progress line on stderr: trials done, successes so far, and the time left."""

    def __init__(self, total: int, stream=sys.stderr):
        self.total, self.done, self.found, self.stream = total, 0, 0, stream
        self.started = time.monotonic()

    def update(self, result: dict) -> None:
        self.done += 1
        self.found += result.outcome == "found"
        elapsed = time.monotonic() - self.started
        left = elapsed / self.done * (self.total - self.done)
        width = 30
        bar = "#" * round(width * self.done / self.total)
        line = (
            f"[{bar:<{width}}] {self.done}/{self.total} trials, {self.found} found, "
            f"{elapsed / 60:.1f} min so far, about {left / 60:.1f} min left"
        )
        tty = self.stream.isatty()
        self.stream.write(("\r" + line) if tty else line + "\n")
        if tty and self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def run(
    out: Path | None = None,
    suite: str = "paper",
    strategies: tuple[str, ...] = ("planned", "reactive"),
    trials: int = 1,
    jobs: int = 2,
    time_limit: float = 1800.0,
    resume: bool = True,
    scheduler: str | None = None,
    progress: bool = True,
) -> dict:
    """Run the suite; append each trial to ``out`` (JSON lines); return a summary.

    Args:
        resume: go on with the trials ``out`` holds; without it, a non-empty ``out``
            is an error, so that nothing is overwritten.
        scheduler: the address of a Dask scheduler to send the trials to, instead of
            ``jobs`` local processes.
    """
    out = Path(out) if out else Path("results/missions.jsonl")
    if out.suffix == ".json":
        out = out.with_suffix(".jsonl")
    out.parent.mkdir(parents=True, exist_ok=True)
    tasks = _pending(out, suite, strategies, trials, resume)
    started = time.monotonic()
    bar = Progress(len(tasks)) if progress and tasks else None
    with open(out, "a", encoding="utf-8") as stream:
        if stream.tell() and not out.read_bytes().endswith(b"\n"):
            stream.write("\n")  # end a line cut short, so that it stays one bad line
        for result in _completed(tasks, jobs, time_limit, scheduler):
            append_result(stream, result)
            if bar:
                bar.update(result)
    rows = read_results(out)
    summary = {}
    for strategy in strategies:
        mine = [r for r in rows if r.strategy == strategy]
        found = [r for r in mine if r.outcome == "found"]
        summary[strategy] = {
            "trials": len(mine),
            "found": len(found),
            "false_finds": sum(r.outcome == "false_find" for r in mine),
            "mean_time_found_s": statistics.mean(r.mission_time_s for r in found)
            if found
            else None,
            "mean_compute_share": statistics.mean(r.compute_share for r in mine) if mine else None,
        }
    return {
        "results_file": str(out),
        "ran": len(tasks),
        "wall_s": time.monotonic() - started,
        **summary,
    }
