"""Benchmark of the contingent planner (``kbsearch bench planner``).

On the project's own instances (:mod:`kbsearch.contingent.families`, made
afresh, so the figures can be measured from a clone with nothing beside
it) and on the CLG benchmarks when they are present ($KBSEARCH_CLG, or
shared/benchmarks/contingent/clg beside the checkout); when they are not,
the results say where to put them. Online mode on every instance, for the
first 20 hidden states (drawn from the belief, seeded, where an instance
lists none); offline mode on the project's instances and on the small CLG
instances the planner issue names. Instances run one after another,
each with the machine to itself: an online one shares its hidden states
among ``jobs`` processes, so its time is the wall time of solving them all
here. Every plan is replayed in its hidden state by the independent
simulator (:mod:`kbsearch.contingent.replay`), and an instance counts as
solved only when the planner says so and the replay agrees.

Two more measures, from the planner issue: plan length on the wumpus
instances over the first five hidden states of their hidden file (against the
K-replanner's steps), and growth on the project's ``medical`` family (PKS's
medicate, the CLG set's medpks, written anew) from 30 to 199 illnesses: time
and compiled size against instance size. The results file is rewritten after
each instance, so an interrupted run keeps what it finished.
"""

import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from kbsearch.contingent.families import write_instance, write_small
from kbsearch.contingent.planners import FastDownward
from kbsearch.contingent.solve import solve_files
from kbsearch.experiment.results import write_results
from kbsearch.resources import clg_dir

OFFLINE = (
    "doors5",
    "doors7",
    "localize3",
    "localize5",
    "localize7",
    "colorballs-02-2",
    "colorballs-02-3",
    "colorballs-02-4",
    "wumpus05",
    "clog5",
)
#: Steps of the K-replanner (Bonet and Geffner's, with FF 2.3) over the first five hidden
#: states, as measured beside kbsearch for the planner issue.
K_REPLANNER_STEPS = {"wumpus10": 144, "wumpus15": 260}
GROWTH_SIZES = (30, 50, 70, 99, 150, 199)
#: Hidden states, at most, of the plan-length runs over every listed state: the first
#: five are where the K-replanner was measured, but which of two mirror routes the first
#: plan takes is a tie that they happen to reward (the README, on plan length).
EVERY_LISTED = 1000


def instances(root: Path) -> list[Path]:
    return sorted(p.parent for p in root.glob("*/*/p.pddl"))


def _clg() -> list[Path]:
    root = clg_dir()
    found = instances(root) if root.is_dir() else []
    if not found:
        print(
            f"bench planner: no CLG benchmarks in {root}; set KBSEARCH_CLG, or put them in "
            "shared/benchmarks/contingent/clg beside the checkout, to measure them too",
            file=sys.stderr,
        )
    return found


def run_instance(
    folder: Path,
    mode: str,
    hidden_states: int,
    time_limit: float,
    jobs: int = 1,
    out: Path | None = None,
) -> dict:
    """Solve one instance in one mode and replay its plans; return its row.

    Args:
        out: where the compiled PDDL goes; the row then has its size.
    """
    hidden = folder / "hidden.pddl"
    start = time.perf_counter()
    try:
        summary = solve_files(
            folder / "d.pddl",
            folder / "p.pddl",
            hidden if hidden.exists() else None,
            mode=mode,
            planner=FastDownward(time_limit=time_limit),
            max_hidden=hidden_states,
            rng=np.random.default_rng(0),
            jobs=jobs,
            out=out,
            check=True,
        )
        row = summary.as_dict()
        row["planner_solved"] = row["solved"]
        row["solved"] = bool(summary.solved and summary.validated)
        if out is not None:
            row["compiled_domain_mb"] = (out / "compiled-domain.pddl").stat().st_size / 1e6
    except Exception as error:  # noqa: BLE001 - a failed instance is a result, not a crash
        row = {
            "solved": False,
            "mode": mode,
            "error": f"{type(error).__name__}: {error}",
            "time_s": time.perf_counter() - start,
        }
    row["instance"] = folder.name
    row["domain"] = folder.parent.name

    if mode == "online" and row.get("hidden_states"):
        row["time_per_state_s"] = row["time_s"] / row["hidden_states"]
    return row


def planner_start_up_s(repeats: int = 5) -> dict[str, float]:
    """Return the median wall time of Fast Downward on a trivial task, its fixed cost:
    through its driver and translator (PDDL), and its search alone (SAS, as kbsearch runs it).
    """
    domain = (
        "(define (domain d) (:predicates (p)) "
        "(:action a :parameters () :precondition (and) :effect (p)))"
    )
    problem = "(define (problem q) (:domain d) (:init) (:goal (p)))"
    task = "\n".join(
        ["begin_version", "3", "end_version", "begin_metric", "0", "end_metric", "1"]
        + ["begin_variable", "var0", "-1", "2", "Atom p()", "NegatedAtom p()", "end_variable"]
        + ["0", "begin_state", "1", "end_state", "begin_goal", "1", "0 0", "end_goal", "1"]
        + ["begin_operator", "a", "0", "1", "0 0 -1 0", "1", "end_operator", "0", ""]
    )
    planner = FastDownward()
    return {
        "pddl": statistics.median(planner.solve(domain, problem).seconds for _ in range(repeats)),
        "sas": statistics.median(planner.solve_sas(task).seconds for _ in range(repeats)),
    }


def run(
    out: Path | None = None,
    jobs: int = 2,  # processes for one online instance's hidden states
    hidden_states: int = 20,
    time_limit: float = 60.0,
    names: list[str] | None = None,
) -> dict:
    """Run the benchmark; return its figures (and keep them in ``out`` as it goes)."""
    scratch = Path(tempfile.mkdtemp(prefix="kbsearch-instances-"))
    own = write_small(scratch)
    suites = {f: "own" for f in own} | {f: "clg" for f in _clg()}
    folders = [f for f in suites if names is None or f.name in names]
    tasks = [(f, "online") for f in folders] + [
        (f, "offline") for f in folders if f.name in OFFLINE or suites[f] == "own"
    ]
    wumpus = [f for f in folders if f.name.startswith("wumpus") and (f / "hidden.pddl").exists()]
    growing = (
        []
        if names
        else [write_instance(scratch / "growth", "medical", n, max_hidden=20) for n in GROWTH_SIZES]
    )
    rows: list[dict] = []
    lengths: list[dict] = []  # wumpus, first five hidden states
    every: list[dict] = []  # wumpus, every listed hidden state
    growth: list[dict] = []  # medical, by size
    start_up = planner_start_up_s()

    def figures() -> dict:
        online = [r for r in rows if r["mode"] == "online"]
        offline = [r for r in rows if r["mode"] == "offline"]
        per_state = [r["time_per_state_s"] for r in online if "time_per_state_s" in r]
        calls = sum(r.get("planner_calls", 0) for r in rows)
        planner_s = sum(r.get("planner_s", 0.0) for r in rows)
        total = sum(r.get("time_s", 0.0) for r in rows)
        return {
            "clg_present": any(s == "clg" for s in suites.values()),
            "own_online_solved": f"{sum(r['solved'] for r in online if r['suite'] == 'own')} of "
            f"{sum(r['suite'] == 'own' for r in online)}",
            "own_offline_validated": f"{sum(r['solved'] for r in offline if r['suite'] == 'own')}"
            f" of {sum(r['suite'] == 'own' for r in offline)}",
            "online_instances": len(online),
            "online_solved": sum(r["solved"] for r in online),
            "online_unsolved": sorted(r["instance"] for r in online if not r["solved"]),
            "online_validated": sum(r.get("validated") is True for r in online),
            "offline_replayed": sum(r.get("validated") is True for r in offline),
            "online_time_per_state_median_s": statistics.median(per_state) if per_state else None,
            "online_time_per_state_max_s": max(per_state) if per_state else None,
            "online_time_per_instance_median_s": (
                statistics.median(r["time_s"] for r in online) if online else None
            ),
            "online_time_per_instance_max_s": max((r["time_s"] for r in online), default=None),
            "offline_instances": len(offline),
            "offline_validated": sum(r["solved"] for r in offline),
            "offline_unvalidated": sorted(r["instance"] for r in offline if not r["solved"]),
            "planner_calls": calls,
            "planner_s": planner_s,
            "planner_start_up_s": start_up["sas"],
            "translator_start_up_s": start_up["pddl"],
            # Start-up and planner seconds are summed over an instance's processes, and
            # so, with jobs > 1, are shares of its wall time that can add up past 1.
            "start_up_share_of_time": calls * start_up["sas"] / total if total else None,
            "planner_share_of_time": planner_s / total if total else None,
            "wumpus_steps_first_five": {
                r["instance"]: {
                    "steps": r.get("steps"),
                    "solved": r["solved"],
                    "k_replanner": K_REPLANNER_STEPS.get(r["instance"]),
                }
                for r in lengths
            },
            "wumpus_steps_every_listed_state": {
                r["instance"]: {
                    "steps": r.get("steps"),
                    "solved": r["solved"],
                    "hidden_states": r.get("hidden_states"),
                }
                for r in every
            },
            "growth": [
                {
                    key: r.get(key)
                    for key in ("instance", "solved", "time_s", "compiled_domain_mb", "error")
                    if key in r
                }
                for r in growth
            ],
            "wall_s": time.perf_counter() - began,
            "rows": sorted(rows, key=lambda r: (r["mode"], r["domain"], r["instance"])),
        }

    began = time.perf_counter()
    runs = [(rows, folder, mode, hidden_states, None) for folder, mode in tasks]
    runs += [(lengths, folder, "online", 5, None) for folder in wumpus]
    runs += [(every, folder, "online", EVERY_LISTED, None) for folder in wumpus]
    runs += [(growth, folder, "online", hidden_states, folder / "out") for folder in growing]
    for into, folder, mode, states, compiled in runs:
        row = run_instance(folder, mode, states, time_limit, jobs, compiled)
        into.append({**row, "suite": suites.get(folder, "own")})
        if out is not None:
            write_results(out, "planner", figures())
    return figures()
