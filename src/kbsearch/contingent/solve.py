"""Solve a contingent problem from its files: what ``kbsearch plan`` and the benchmark run.

Online mode runs the K-replanner on each hidden state tried, in ``jobs``
processes at once; offline mode builds the whole branching plan and
validates it. Both write the compiled PDDL, the plans and a log to the
output folder when one is given.
"""

import json
import logging
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from kbsearch.contingent import execution
from kbsearch.contingent.grounding import ground
from kbsearch.contingent.online import Replanner, run_online
from kbsearch.contingent.plantree import build_plan_tree, validate
from kbsearch.contingent.reader import read_domain, read_problem
from kbsearch.contingent.replay import Simulator, replay_trace, replay_tree
from kbsearch.contingent.translation import translate, write_domain, write_problem
from kbsearch.contingent.worlds import WorldsTranslation, needs_worlds
from kbsearch.errors import PlannerError
from kbsearch.files import write_text_atomically

_log = logging.getLogger(__name__)

EVERY_STATE = 1000  # offline plans are validated in every initial state up to this many
OFFLINE_CALLS = 100000  # planner calls for one offline plan; past them, branches are left to replan
OFFLINE_NODES = 500000


@dataclass(frozen=True)
class Summary:
    """The figures of one ``kbsearch plan`` run; the keys of its ``--json`` output."""

    solved: bool  # goal reached on every hidden state tried, or the offline plan validated
    mode: str
    hidden_states: int
    steps: int  # online: actions carried out in all runs; offline: act and observe nodes
    replans: int
    planner_calls: int
    plan_nodes: int
    time_s: float
    planner_s: float
    validated: bool | None = None  # replayed by kbsearch.contingent.replay; None: not asked
    validation_failure: str = ""  # the first failing run or branch, and its step

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def compile_problem(problem):
    """Return the K(P) translation, or one copy per world where effects hang on hidden atoms."""
    return WorldsTranslation(problem) if needs_worlds(problem) else translate(problem)


def hidden_states(problem, limit: int, rng: np.random.Generator):
    """Return the first ``limit`` listed hidden states, or draw them from the belief."""
    listed = list(problem.hidden[:limit])
    if listed:
        return listed
    return [s - problem.known for s in execution.sample_initial_states(problem, rng, limit)]


def run_hidden_states(translation, problem, states: list, planner, jobs: int = 1) -> list:
    """Run the K-replanner on each hidden state; return their OnlineRuns, in order.

    One process keeps one :class:`Replanner`, so runs there share the plans they
    have in common. With ``jobs`` > 1 the states are shared out among forked
    processes, which inherit the compiled problem rather than pickle it, and
    the first plan, which every run starts with.
    """
    global _worker
    _worker = (translation, problem, Replanner(translation, planner))
    try:
        workers = min(jobs, len(states))
        if workers <= 1:
            return [_run_one(hidden) for hidden in states]
        try:
            _worker[2].plan(translation.initial())
        except PlannerError:
            pass  # every run will meet it, and say so
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(workers, mp_context=context) as pool:
            # In runs, not one by one: neighbouring listed states share more plans.
            return list(pool.map(_run_one, states, chunksize=-(-len(states) // workers)))
    finally:
        _worker = None


_worker = None  # (translation, problem, replanner) of the online runs, for forked workers


def _run_one(hidden):
    translation, problem, replanner = _worker
    return run_online(translation, execution.HiddenState(problem, hidden), replanner)


def solve_files(
    domain_file: Path,
    problem_file: Path,
    hidden_file: Path | None = None,
    *,
    mode: str = "online",
    planner=None,
    max_hidden: int = 20,
    out: Path | None = None,
    rng: np.random.Generator | None = None,
    validation_samples: int = 200,
    jobs: int = 1,
    check: bool = False,
) -> Summary:
    """Read, compile and solve a contingent problem.

    Args:
        planner: a back end from :mod:`kbsearch.contingent.planners`.
        rng: draws hidden states when none are listed, and validation samples.
        jobs: processes for the online runs (offline mode plans in one).
        check: replay every run (online) or the plan in every state it was
            validated in (offline) with :mod:`kbsearch.contingent.replay`,
            apart from the planner's own bookkeeping.
    """
    if mode not in ("online", "offline"):
        raise ValueError(f"mode is online or offline, not {mode!r}")
    rng = rng if rng is not None else np.random.default_rng(0)
    start = time.perf_counter()
    domain = read_domain(domain_file)
    problem = read_problem(problem_file, domain, hidden_file)
    ground_problem = ground(domain, problem)
    translation = compile_problem(ground_problem)
    states = hidden_states(ground_problem, max_hidden, rng)
    task, task_start = translation.classical(translation.initial())
    log = [
        f"{len(ground_problem.actions)} ground actions, {len(task.actions)} compiled "
        f"actions, {len(task.fluents)} knowledge fluents, {len(states)} hidden states"
        + (f", {len(translation.worlds)} worlds" if hasattr(translation, "worlds") else "")
    ]
    if out is not None:  # the first task (for worlds, the first sample's)
        out.mkdir(parents=True, exist_ok=True)
        write_text_atomically(out / "compiled-domain.pddl", write_domain(task))
        write_text_atomically(out / "compiled-problem.pddl", write_problem(task, task_start))
    if mode == "online":
        runs = run_hidden_states(translation, ground_problem, states, planner, jobs)
        for number, run in enumerate(runs):
            log.append(
                f"hidden state {number}: {'solved' if run.solved else 'failed'} in "
                f"{run.steps} steps, {run.replans} replans {run.reason}".rstrip()
            )
        if out is not None:
            write_text_atomically(
                out / "runs.json",
                json.dumps(
                    [
                        {
                            "solved": r.solved,
                            "steps": r.steps,
                            "replans": r.replans,
                            "planner_calls": r.planner_calls,
                            "reason": r.reason,
                            "trace": r.trace,
                        }
                        for r in runs
                    ],
                    indent=1,
                ),
            )
        summary = Summary(
            bool(runs) and all(r.solved for r in runs),
            mode,
            len(runs),
            sum(r.steps for r in runs),
            sum(r.replans for r in runs),
            sum(r.planner_calls for r in runs),
            0,
            time.perf_counter() - start,
            sum(r.planner_s for r in runs),
        )
    else:
        tree = build_plan_tree(translation, planner, OFFLINE_CALLS, OFFLINE_NODES)
        full = execution.all_initial_states(ground_problem, EVERY_STATE)
        if full is None:  # too many to try each: the listed ones and a sample
            full = [execution.initial_state(ground_problem, h) for h in ground_problem.hidden]
            full += execution.sample_initial_states(ground_problem, rng, validation_samples)
        result = validate(tree, translation, full)
        log.append(
            f"plan: {len(tree.nodes)} nodes, {tree.count('observe')} observations, "
            f"{tree.count('replan')} replan leaves; validated on {result.states} states, "
            f"{len(result.failures)} failures"
        )
        log += result.failures[:20]
        if out is not None:
            write_text_atomically(out / "plan.json", tree.to_json())
            write_text_atomically(out / "plan.dot", tree.to_dot())
        summary = Summary(
            result.valid and result.states > 0,
            mode,
            result.states,
            tree.count("act") + tree.count("observe"),
            0,
            tree.planner_calls,
            len(tree.nodes),
            time.perf_counter() - start,
            tree.planner_s,
        )
    if check:
        simulator = Simulator(domain, problem)
        if mode == "online":
            verdicts = [
                replay_trace(simulator, h, r.trace) for h, r in zip(states, runs, strict=True)
            ]
        else:
            plan = json.loads(tree.to_json())
            verdicts = [replay_tree(simulator, s & ground_problem.uncertain, plan) for s in full]
        summary = _with_verdicts(summary, verdicts, mode)
        log.append(
            "replayed: "
            + ("valid" if summary.validated else f"NOT valid: {summary.validation_failure}")
        )
    if out is not None:
        write_text_atomically(out / "log.txt", "\n".join(log) + "\n")
    for line in log:
        _log.info(line)
    return summary


def _with_verdicts(summary: Summary, verdicts, mode: str) -> Summary:
    """The summary with the replays' verdict: valid when every one is."""
    what = "hidden state" if mode == "online" else "state"
    failures = [f"{what} {n}: {v.failure}" for n, v in enumerate(verdicts) if not v.valid]
    valid = bool(verdicts) and not failures
    failure = failures[0] if failures else "" if verdicts else "nothing to replay"
    return replace(summary, validated=valid, validation_failure=failure)
