"""Classical planners behind one interface, each run in its own folder with limits.

- :class:`FastDownward` (from the up-fast-downward package) set up as FF:
  enforced hill-climbing with h_FF and helpful actions, then greedy
  best-first search with h_FF if EHC fails.
- :class:`FF`, when an ``ff`` binary is on the PATH.

A planner that is missing, crashes, times out, runs out of memory or proves
the task unsolvable raises a distinct :class:`kbsearch.errors.PlannerError`.
"""

import functools
import importlib.util
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from kbsearch.errors import (
    PlannerCrashed,
    PlannerMissing,
    PlannerOutOfMemory,
    PlannerTimeout,
    PlannerUnsolvable,
)

#: FF's search in Fast Downward: EHC with helpful actions, then GBFS, both on h_FF.
#: Fast Downward 26 has no continue_on_fail: iterated() always goes on to the
#: next phase when one fails, and continue_on_solve=false stops at the first plan.
FF_SEARCH = (
    "iterated([ehc(hff, preferred=[hff]), lazy_greedy([hff], preferred=[hff])],"
    " continue_on_solve=false)"
)
SEARCH = ["--evaluator", "hff=ff()", "--search", FF_SEARCH]
#: EHC that has no plan after this many seconds has failed, as FF's fails on a
#: dead end, and GBFS takes over: on one wumpus15 state EHC wandered a plateau
#: for 26 s (508,436 states) where GBFS took 0.1 s. EHC's own max_time cannot
#: do this: it is looked at only between plateaus. CPU time, not the clock,
#: so that a mission with --no-compute-time plans the same on a busy machine.
EHC_SECONDS = 1  # of CPU time, which load on the machine does not stretch
GBFS = ["--evaluator", "hff=ff()", "--search", "lazy_greedy([hff], preferred=[hff])"]


@dataclass(frozen=True)
class PlanResult:
    actions: tuple[str, ...]  # action names, lower case, as in the compiled domain
    seconds: float  # wall time of the planner process, start-up included


class FastDownward:
    """Fast Downward, set up as FF."""

    name = "fd"

    def __init__(self, time_limit: float = 60.0, memory_limit_mb: int = 4096):
        self.time_limit, self.memory_limit_mb = time_limit, memory_limit_mb

    @staticmethod
    @functools.cache
    def driver() -> Path:
        """Return the path of fast-downward.py from the up-fast-downward package."""
        spec = importlib.util.find_spec("up_fast_downward")
        if spec is None or not spec.submodule_search_locations:
            raise PlannerMissing("Fast Downward is not installed: pip install up-fast-downward")
        driver = Path(next(iter(spec.submodule_search_locations))) / "downward" / "fast-downward.py"
        if not driver.is_file():
            raise PlannerMissing(f"Fast Downward's driver is missing: {driver}")
        return driver

    def solve(self, domain: str, problem: str) -> PlanResult:
        """Plan for PDDL texts, through Fast Downward's translator; return the action names."""
        options = [
            "--overall-time-limit",
            f"{max(1, int(self.time_limit))}s",
            "--overall-memory-limit",
            f"{self.memory_limit_mb}M",
            "domain.pddl",
            "problem.pddl",
            # Mutex synthesis took 0.9 of 1.0 s per call on doors5 and
            # h_FF does not use mutexes: the compiled tasks are ground.
            "--translate-options",
            "--invariant-generation-max-candidates",
            "0",
            "--search-options",
        ]
        files = {"domain.pddl": domain, "problem.pddl": problem}
        return self._run([sys.executable, str(self.driver()), *options, *SEARCH], files)

    def solve_sas(self, task: str) -> PlanResult:
        """Plan for a task in Fast Downward's own format (:mod:`kbsearch.contingent.sas`),
        running its search alone: no Python start-up, no translator."""
        search = str(self.driver().parent / "builds" / "release" / "bin" / "downward")
        if not Path(search).is_file():
            raise PlannerMissing(f"Fast Downward's search is missing: {search}")
        if self.time_limit <= 2 * EHC_SECONDS:
            return self._run([search, *SEARCH], {}, task, self.time_limit)
        start = time.perf_counter()
        try:
            return self._run([search, *SEARCH], {}, task, EHC_SECONDS)
        except PlannerTimeout:
            result = self._run([search, *GBFS], {}, task, self.time_limit - EHC_SECONDS)
            return PlanResult(result.actions, time.perf_counter() - start)

    def _limit(self, pid: int, seconds: float) -> None:
        """Limit a started search process's memory and CPU time. Set from outside, not in
        a preexec_fn, so that the process can be spawned without copying this one."""
        memory = self.memory_limit_mb * 1024 * 1024
        cpu = max(1, round(seconds))
        try:
            resource.prlimit(pid, resource.RLIMIT_AS, (memory, memory))
            resource.prlimit(pid, resource.RLIMIT_CPU, (cpu, cpu + 1))
        except ProcessLookupError:  # it has finished already
            pass

    def _run(self, command, files: dict[str, str], stdin=None, seconds=None) -> PlanResult:
        """Run Fast Downward in a folder of its own. Given ``stdin``, it is the search
        alone, limited to ``seconds`` of CPU time and the memory limit here; else the
        driver, which sets its own limits."""
        seconds = self.time_limit if seconds is None else seconds
        with tempfile.TemporaryDirectory(prefix="kbsearch-fd-") as tmp:
            work = Path(tmp)
            for name, text in files.items():
                (work / name).write_text(text)
            start = time.perf_counter()
            pipe = subprocess.PIPE
            with subprocess.Popen(
                command, cwd=work, stdin=pipe, stdout=pipe, stderr=pipe, text=True
            ) as process:
                if stdin is not None:
                    self._limit(process.pid, seconds)
                try:
                    stdout, stderr = process.communicate(stdin, timeout=seconds + 30)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.communicate()
                    raise PlannerTimeout(f"Fast Downward took over {seconds:g} s") from None
            elapsed = time.perf_counter() - start
            done = subprocess.CompletedProcess(command, process.returncode, stdout, stderr)
            code = done.returncode
            if code in (10, 11):
                raise PlannerUnsolvable("Fast Downward proved the task unsolvable")
            if code == 12:
                raise PlannerUnsolvable("Fast Downward's search ended without a plan")
            if code in (22, 24):
                raise PlannerOutOfMemory(
                    f"Fast Downward ran out of memory ({self.memory_limit_mb} MB)"
                )
            if code in (23, -signal.SIGXCPU, -signal.SIGKILL):
                raise PlannerTimeout(f"Fast Downward took over {seconds:g} s")
            plans = sorted(work.glob("sas_plan*"))
            if code != 0 or not plans:
                tail = (done.stderr or done.stdout).strip().splitlines()[-1:] or ["no output"]
                raise PlannerCrashed(f"Fast Downward failed with status {code}: {tail[0]}")
            return PlanResult(parse_plan(plans[-1].read_text()), elapsed)


class FF:
    """The FF planner, when an ``ff`` binary is on the PATH."""

    name = "ff"

    def __init__(self, time_limit: float = 60.0, memory_limit_mb: int = 4096):
        self.time_limit, self.memory_limit_mb = time_limit, memory_limit_mb

    def solve(self, domain: str, problem: str) -> PlanResult:
        binary = shutil.which("ff")
        if binary is None:
            raise PlannerMissing(
                "no ff binary on the PATH (Debian and PyPI ship none); use --planner fd"
            )
        with tempfile.TemporaryDirectory(prefix="kbsearch-ff-") as tmp:
            work = Path(tmp)
            (work / "domain.pddl").write_text(domain)
            (work / "problem.pddl").write_text(problem)
            start = time.perf_counter()
            try:
                done = subprocess.run(
                    [binary, "-o", "domain.pddl", "-f", "problem.pddl"],
                    cwd=work,
                    capture_output=True,
                    text=True,
                    timeout=self.time_limit,
                )
            except subprocess.TimeoutExpired:
                raise PlannerTimeout(f"FF took over {self.time_limit:g} s") from None
            return PlanResult(
                parse_ff_output(done.stdout, done.returncode), time.perf_counter() - start
            )


def parse_plan(text: str) -> tuple[str, ...]:
    """Read a Fast Downward plan file: one ``(action)`` per line, ``;`` comments."""
    return tuple(
        line.strip()[1:-1].strip().lower()
        for line in text.splitlines()
        if line.strip().startswith("(")
    )


_FF_STEP = re.compile(r"^\s*(?:step)?\s*\d+:\s*(.+?)\s*$", re.IGNORECASE)


def parse_ff_output(stdout: str, returncode: int) -> tuple[str, ...]:
    """Read FF's printed plan (``step 0: A``, then ``1: B`` ...)."""
    lower = stdout.lower()
    if "goal can be simplified to true" in lower:
        return ()
    if "problem proven unsolvable" in lower or "goal can be simplified to false" in lower:
        raise PlannerUnsolvable("FF proved the task unsolvable")
    if "found legal plan" not in lower:
        raise PlannerCrashed(f"FF found no plan (status {returncode})")
    body = lower.split("found legal plan", 1)[1]
    steps = []
    for line in body.splitlines():
        match = _FF_STEP.match(line)
        if match:
            steps.append(match.group(1).lower())
        elif steps and line.strip() == "":
            break
    return tuple(steps)


PLANNERS = {"fd": FastDownward, "ff": FF}


def make_planner(name: str, time_limit: float = 60.0, memory_limit_mb: int = 4096):
    """Return a planner by name (``fd`` or ``ff``)."""
    if name not in PLANNERS:
        raise PlannerMissing(f"unknown planner {name!r}; use one of {', '.join(PLANNERS)}")
    return PLANNERS[name](time_limit, memory_limit_mb)
