"""Missions over a suite of scenarios (``kbsearch bench missions``).

Each trial is a (scenario, strategy, seed); strategies share seeds, so the
comparison is paired. Each finished trial is appended at once to a JSON
lines file and flushed, so an interrupted sweep loses only the trials
running; ``resume`` skips the trials already there, and refuses to mix
trials run under other options (the time limit, compute counting, the
planner, the scene cap). A truncated last line, as left by a machine that
died mid-write, is skipped and reported. A scenario that cannot be loaded
is a trial with outcome ``error``; so is a trial whose worker process died
twice (it is run once more first), and the sweep goes on.
"""

import logging
import multiprocessing
import signal
import statistics
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

from tqdm import tqdm

from kbsearch.errors import KbsearchError
from kbsearch.mission.executive import MissionConfig, run_mission
from kbsearch.mission.output import MissionResult, append_result, read_results
from kbsearch.resources import sim_dir

_log = logging.getLogger(__name__)

SUITES = {
    "paper": [f"paper/s{i}.yaml" for i in range(1, 9)],
    "scaling": [f"paper/s{i}.yaml" for i in range(1, 9)]
    + ["scale12.yaml", "scale16.yaml", "scale24.yaml"],
    "search": [f"search/search{k:02d}.yaml" for k in range(1, 25)],
    "warehouse": [f"warehouse/warehouse{k:02d}.yaml" for k in range(1, 7)],
}


@dataclass(frozen=True)
class TrialOptions:
    """The options that change a trial's outcome; a results file holds trials of one set."""

    time_limit_s: float = 1800.0
    compute_counted: bool = True
    planner: str = "fd"
    max_scenes: int = 500

    def differences(self, result: MissionResult) -> list[str]:
        """How ``result`` was run otherwise, as the options to say so."""
        return [
            f"{flag} {mine!r} (the file's trials: {getattr(result, name)!r})"
            for name, flag, mine in (
                ("time_limit_s", "--time-limit", self.time_limit_s),
                ("compute_counted", "compute counted", self.compute_counted),
                ("planner", "--planner", self.planner),
                ("max_scenes", "--max-scenes", self.max_scenes),
            )
            if getattr(result, name) != mine
        ]


def suite_files(suite: str) -> list[Path]:
    """The scenarios of a named suite, or of a file that lists one path a line.

    Raises:
        KbsearchError: neither a suite's name nor a readable file.
    """
    if suite in SUITES:
        return [sim_dir() / "scenarios" / name for name in SUITES[suite]]
    path = Path(suite)
    if not path.is_file():
        raise KbsearchError(
            f"unknown suite {suite[:60]!r}: use {', '.join(SUITES)} or a file of scenario paths"
        )
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise KbsearchError(f"{path}: cannot read the suite: {error}") from None
    return [Path(line.strip()) for line in lines if line.strip()]


def _trial(scenario: Path, strategy: str, seed: int, options: TrialOptions) -> MissionResult:
    config = MissionConfig(
        scenario,
        strategy,
        seed,
        None,
        options.time_limit_s,
        options.compute_counted,
        options.max_scenes,
        options.planner,
        pictures=False,
    )
    try:
        result = run_mission(config)
    except KbsearchError as error:  # a scenario that cannot be loaded: a trial that failed
        return _failed(scenario, strategy, seed, options, str(error))
    return replace(result, scenes_over_time=None)


def _failed(scenario, strategy, seed, options: TrialOptions, error: str) -> MissionResult:
    return MissionResult(
        scenario=str(scenario),
        strategy=strategy,
        seed=seed,
        outcome="error",
        error=error,
        mission_time_s=0.0,
        time_limit_s=options.time_limit_s,
        compute_counted=options.compute_counted,
        planner=options.planner,
        max_scenes=options.max_scenes,
    )


def _pending(out: Path, suite: str, strategies, trials: int, resume: bool, options) -> list:
    rows = read_results(out)
    if rows and not resume:
        raise KbsearchError(
            f"{out} already holds {len(rows)} trials: pass --resume to go on with them, "
            "or choose another --out"
        )
    for row in rows:
        differ = options.differences(row)
        if differ:
            raise KbsearchError(
                f"{out} holds trials run with other options; this sweep's {', '.join(differ)}: "
                "use the same options, or another --out"
            )
    done = {(Path(r.scenario).name, r.strategy, r.seed) for r in rows}
    return [
        (f, s, seed)
        for f in suite_files(suite)
        for seed in range(trials)
        for s in strategies
        if (f.name, s, seed) not in done
    ]


def _completed(tasks, jobs: int, options: TrialOptions, scheduler: str | None):
    """Run the trials; yield each result as it finishes."""
    if scheduler is None:
        yield from _in_processes(tasks, jobs, options)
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
        futures = [client.submit(_trial, *task, options, pure=False) for task in tasks]
        for future in distributed.as_completed(futures):
            yield future.result()


def _in_processes(tasks, jobs: int, options: TrialOptions, tries: int = 2):
    """Run the trials in ``jobs`` processes. A worker that dies (killed, out of memory)
    breaks the pool and takes down every trial not finished: they run again in a new
    pool, and a trial taken down ``tries`` times is recorded as an error.

    The workers are spawned, not forked: this process has threads (OpenBLAS's, OpenCV's,
    a broken pool's), and a child forked while one of them held a lock can wait for it
    for ever. Ctrl-C is the sweep's, not the workers': they ignore SIGINT, and a sweep
    that stops (interrupted, terminated, or its consumer gone) ends them at once, so
    that no trial cut short is recorded, none is waited for and none is left running."""
    left, deaths = list(tasks), {}
    spawn = multiprocessing.get_context("spawn")
    while left:
        broken = []
        with ProcessPoolExecutor(jobs, spawn, initializer=_ignore_ctrl_c) as pool:
            futures = {pool.submit(_trial, *task, options): task for task in left}
            try:
                for future in as_completed(futures):
                    try:
                        yield future.result()
                    except BrokenProcessPool:
                        broken.append(futures[future])
            except BaseException:
                _end_workers(pool)
                raise
        left = []
        for task in broken:
            deaths[task] = deaths.get(task, 0) + 1
            if deaths[task] >= tries:
                _log.warning("%s: the worker running it died %d times", task, tries)
                yield _failed(*task, options, f"the worker process died {tries} times")
            else:
                left.append(task)


def _ignore_ctrl_c() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextmanager
def _terminated_as_exit():
    """SIGTERM to the sweep leaves it as an exit does, in the main thread: its workers
    are ended, and the trials it finished are kept."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _exit)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _exit(signum, frame) -> None:
    raise SystemExit(128 + signum)


def _end_workers(pool: ProcessPoolExecutor) -> None:
    """Stop ``pool`` without waiting for its trials (Python 3.14 has terminate_workers)."""
    workers = list((pool._processes or {}).values())  # noqa: SLF001 - no public way before 3.14
    pool.shutdown(wait=False, cancel_futures=True)
    for worker in workers:
        worker.terminate()


class Progress:
    """A progress bar on a terminal (tqdm): trials done, found and failed, and the time
    left. Where stderr is not a terminal it shows nothing."""

    def __init__(self, total: int, stream=sys.stderr):
        self.found = self.failed = 0
        self.bar = tqdm(
            total=total, unit="trial", file=stream, disable=not stream.isatty(), leave=True
        )

    def update(self, result: MissionResult) -> None:
        self.found += result.outcome == "found"
        self.failed += result.outcome != "found"
        self.bar.set_postfix(found=self.found, failed=self.failed, refresh=False)
        self.bar.update(1)
        if self.bar.n >= self.bar.total:
            self.bar.close()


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
    max_scenes: int = 500,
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
    options = TrialOptions(time_limit, max_scenes=max_scenes)
    tasks = _pending(out, suite, strategies, trials, resume, options)
    started = time.monotonic()
    bar = Progress(len(tasks)) if progress and tasks else None
    with _terminated_as_exit(), open(out, "a", encoding="utf-8") as stream:
        if stream.tell() and not out.read_bytes().endswith(b"\n"):
            stream.write("\n")  # end a line cut short, so that it stays one bad line
        for result in _completed(tasks, jobs, options, scheduler):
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
