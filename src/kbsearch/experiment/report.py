"""The report of a mission sweep (``kbsearch report RESULTS``).

From a JSON lines results file it makes a markdown table per scenario and
strategy, the paper's Fig. 6 (successes, mean replans and mean time, side by
side per scenario) and two figures of compute time and scene count against
the number of objects. It adds the honest comparisons the paper's figure
lacks: the ratio of mission times over trials that both strategies solved,
with a bootstrap confidence interval, and a success-weighted mean that
counts a failure as the time limit. Each scenario's oracle time (see
:mod:`kbsearch.experiment.truth`) bounds what any strategy can reach.
"""

import logging
import statistics
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import stats

from kbsearch.errors import KbsearchError
from kbsearch.files import write_text_atomically
from kbsearch.mission.output import FACES_SEEN_BINS, MissionResult, read_results

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Cell:
    """One (scenario, strategy) of the sweep."""

    scenario: str
    strategy: str
    objects: int | None
    trials: int
    found: int
    false_finds: int
    errors: int
    mean_time_s: float | None  # of successful trials
    median_time_s: float | None
    weighted_time_s: float  # every trial, a failure counted as the time limit
    mean_replans: float
    planning_s: float
    perception_kb_s: float
    motion_s: float
    compute_share: float
    scenes_max: float


def scenario_name(row: MissionResult) -> str:
    return Path(row.scenario).stem


def _time_or_limit(row: MissionResult) -> float:
    if row.outcome == "found":
        return row.mission_time_s
    return row.time_limit_s


def _mean(values) -> float | None:
    values = list(values)
    return statistics.mean(values) if values else None


def cells(rows: list[MissionResult]) -> list[Cell]:
    """Summarise the rows per (scenario, strategy), in the order first seen."""
    groups: dict[tuple[str, str], list[MissionResult]] = {}
    for row in rows:
        groups.setdefault((scenario_name(row), row.strategy), []).append(row)
    out = []
    for (scenario, strategy), mine in groups.items():
        found = [r for r in mine if r.outcome == "found"]
        times = [r.mission_time_s for r in found]
        out.append(
            Cell(
                scenario,
                strategy,
                mine[0].objects,
                len(mine),
                len(found),
                sum(r.outcome == "false_find" for r in mine),
                sum(r.outcome == "error" for r in mine),
                _mean(times),
                statistics.median(times) if times else None,
                statistics.mean(_time_or_limit(r) for r in mine),
                statistics.mean(r.replans for r in mine),
                statistics.mean(r.planning_s for r in mine),
                statistics.mean(r.perception_s + r.kb_s for r in mine),
                statistics.mean(r.motion_s for r in mine),
                statistics.mean(r.compute_share for r in mine),
                statistics.mean(r.scenes_max for r in mine),
            )
        )
    return out


@dataclass(frozen=True)
class PairedRatio:
    """Mission time of ``a`` over that of ``b``, over the trials both found."""

    a: str
    b: str
    pairs: int
    ratio: float | None  # sum of a's times over sum of b's
    low: float | None  # 95 % bootstrap interval
    high: float | None
    weighted_ratio: float | None  # over every shared trial, failures at the time limit


def paired_ratio(
    rows: list[MissionResult], a: str, b: str, rng: np.random.Generator, resamples: int = 10_000
) -> PairedRatio:
    """Pair the trials of strategies ``a`` and ``b`` by (scenario, seed)."""
    by_key: dict[tuple, dict[str, MissionResult]] = {}
    for row in rows:
        by_key.setdefault((scenario_name(row), row.seed), {})[row.strategy] = row
    shared = [v for v in by_key.values() if a in v and b in v]
    both = [
        (v[a].mission_time_s, v[b].mission_time_s)
        for v in shared
        if v[a].outcome == "found" and v[b].outcome == "found"
    ]
    weighted = (
        sum(_time_or_limit(v[a]) for v in shared) / sum(_time_or_limit(v[b]) for v in shared)
        if shared
        else None
    )
    if not both:
        return PairedRatio(a, b, 0, None, None, None, weighted)
    times = np.array(both)
    ratio = float(times[:, 0].sum() / times[:, 1].sum())
    if len(times) == 1:  # one pair: every resample is that pair
        return PairedRatio(a, b, 1, ratio, ratio, ratio, weighted)
    interval = stats.bootstrap(
        (times[:, 0], times[:, 1]),
        lambda x, y, axis=-1: x.sum(axis=axis) / y.sum(axis=axis),
        paired=True,
        n_resamples=resamples,
        method="percentile",
        rng=rng,
    ).confidence_interval
    return PairedRatio(a, b, len(times), ratio, float(interval.low), float(interval.high), weighted)


def _fmt(value, digits: int = 1) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def markdown(rows: list[MissionResult], oracle: dict[str, float | None] | None = None) -> str:
    """The report's tables, as markdown."""
    oracle = oracle or {}
    lines = [
        "| scenario (objects) | strategy | found | false finds | mean time (s) | median (s) "
        "| weighted mean (s) | vs oracle | replans | planning (s) | perception + KB (s) "
        "| motion (s) | compute share | scenes max |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in cells(rows):
        bound = oracle.get(c.scenario)
        versus = f"{c.mean_time_s / bound:.1f}x" if bound and c.mean_time_s else "-"
        lines.append(
            f"| {c.scenario} ({c.objects if c.objects is not None else '?'}) | {c.strategy} "
            f"| {c.found}/{c.trials} | {c.false_finds} | {_fmt(c.mean_time_s)} "
            f"| {_fmt(c.median_time_s)} | {_fmt(c.weighted_time_s)} | {versus} "
            f"| {c.mean_replans:.1f} | {c.planning_s:.1f} | {c.perception_kb_s:.1f} "
            f"| {c.motion_s:.1f} | {100 * c.compute_share:.1f} % | {c.scenes_max:.0f} |"
        )
    strategies = sorted({r.strategy for r in rows})
    lines += [
        "",
        "| strategy | found | false finds | mean time of successes (s) | weighted mean (s) |",
        "|---|---|---|---|---|",
    ]
    for s in strategies:
        mine = [r for r in rows if r.strategy == s]
        found = [r.mission_time_s for r in mine if r.outcome == "found"]
        lines.append(
            f"| {s} | {len(found)}/{len(mine)} "
            f"| {sum(r.outcome == 'false_find' for r in mine)} | {_fmt(_mean(found))} "
            f"| {_fmt(statistics.mean(_time_or_limit(r) for r in mine))} |"
        )
    if oracle:
        lines += ["", "| scenario | oracle time (s) |", "|---|---|"]
        lines += [f"| {name} | {_fmt(t)} |" for name, t in sorted(oracle.items())]
    lines += _where_time_goes(rows, oracle)
    lines += _plan_quality(rows)
    lines += _paired(rows, strategies)
    lines += _against_oracle(rows, strategies, oracle)
    lines += _branching(rows)
    lines += _belief(rows)
    lines += _kb_by_faces_seen(rows)
    return "\n".join(lines) + "\n"


PLANNED = ("planned", "planned-paper", "planned-knowledge", "planned-no-branch")


def pairings(strategies) -> list[tuple[str, str]]:
    """Which strategies the report pairs: each planned one against reactive, and
    ``planned`` against each of its ablations and the other baselines."""
    planned = [s for s in PLANNED if s in strategies]
    pairs = [(s, "reactive") for s in planned if "reactive" in strategies]
    if "planned" in strategies:
        pairs += [("planned", s) for s in strategies if s != "planned" and s != "reactive"]
    return pairs


def slower_pairs(rows: list[MissionResult], a: str, b: str, by: float = 0.1) -> tuple[int, int]:
    """Of the (scenario, seed) pairs that both found, how many ``a`` took more than
    ``by`` longer than ``b`` in, and how many there are."""
    times: dict[tuple, dict[str, float]] = {}
    for r in rows:
        if r.outcome == "found" and r.strategy in (a, b):
            times.setdefault((scenario_name(r), r.seed), {})[r.strategy] = r.mission_time_s
    both = [t for t in times.values() if a in t and b in t]
    return sum(t[a] > (1 + by) * t[b] for t in both), len(both)


def _paired(rows: list[MissionResult], strategies) -> list[str]:
    pairs = pairings(strategies)
    if not pairs:
        return []
    rng = np.random.default_rng(0)
    lines = [
        "",
        "| paired | trials both found | time ratio | 95 % bootstrap interval "
        "| ratio, failures at the limit | more than 10 % slower |",
        "|---|---|---|---|---|---|",
    ]
    for a, b in pairs:
        p = paired_ratio(rows, a, b, rng)
        slower, both = slower_pairs(rows, a, b)
        interval = f"{p.low:.2f} to {p.high:.2f}" if p.low is not None else "-"
        lines.append(
            f"| {a} / {b} | {p.pairs} | {_fmt(p.ratio, 2)} | {interval} "
            f"| {_fmt(p.weighted_ratio, 2)} | {slower} of {both} |"
        )
    return lines


def _against_oracle(rows: list[MissionResult], strategies, oracle: dict) -> list[str]:
    """Per strategy, the median over its successes of the time over the oracle's."""
    if not any(oracle.values()):
        return []
    lines = [
        "",
        "| strategy | successes with an oracle time | median time / oracle |",
        "|---|---|---|",
    ]
    for s in strategies:
        ratios = [
            r.mission_time_s / oracle[scenario_name(r)]
            for r in rows
            if r.strategy == s and r.outcome == "found" and oracle.get(scenario_name(r))
        ]
        median = statistics.median(ratios) if ratios else None
        lines.append(f"| {s} | {len(ratios)} | {_fmt(median, 2)} |")
    return lines


def _branching(rows: list[MissionResult]) -> list[str]:
    """The rounds of the knowledge goal whose scenes put the target at two or more
    places: how often the planner's plan branched, how often it was expected to take
    less than the best fixed order, and how often it was run."""
    lines = []
    for strategy in PLANNED:
        chosen = [
            p["chosen"] for r in rows if r.strategy == strategy for p in r.plans if "chosen" in p
        ]
        told = [c for c in chosen if c.get("hypotheses", 0) >= 2]
        if not told:
            continue
        if not lines:
            lines = [
                "",
                "| strategy | rounds with 2+ target places | the plan branches "
                "| expected below the fixed order | the branching plan run |",
                "|---|---|---|---|---|",
            ]
        branched = [c for c in told if c["plan_observations"] > 0]
        lines.append(
            f"| {strategy} | {len(told)} | {len(branched)} "
            f"| {sum(c['plan_below_fixed'] for c in told)} "
            f"| {sum(c['run'] == 'plan' and c['plan_observations'] > 0 for c in told)} |"
        )
    return lines


def kb_growth(row: MissionResult) -> float | None:
    """The KB time per observation in a mission's last quarter over its first."""
    quarters = row.kb_ms_per_observation
    return quarters[3] / quarters[0] if len(quarters) == 4 and quarters[0] > 0 else None


def _belief(rows: list[MissionResult]) -> list[str]:
    """Per strategy: the faces no scene explained (and their causes, held against the
    truth), the rebuilds, the largest scene count and the largest factor (what the cap
    bounds), the trials whose belief met the cap,
    and how the KB's time per observation grew from a mission's first quarter to its
    last."""
    lines = [
        "",
        "| strategy | face observations | unexplained | trials with a rebuild "
        "| most rebuilds | scenes max | largest factor | at the cap "
        "| KB last/first quarter, median (max) "
        "| a round's planning, median (max) s | causes of the unexplained |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for strategy in sorted({r.strategy for r in rows}):
        mine = [r for r in rows if r.strategy == strategy]
        observations = sum(r.observations for r in mine)
        unexplained = sum(r.unexplained_faces for r in mine)
        causes: dict[str, int] = {}
        for r in mine:
            for cause, n in r.unexplained_causes.items():
                causes[cause] = causes.get(cause, 0) + n
        growth = [g for g in map(kb_growth, mine) if g is not None]
        rounds = [t for r in mine for t in r.round_planning_s]
        share = f" ({100 * unexplained / observations:.1f} %)" if observations else ""
        lines.append(
            f"| {strategy} | {observations} | {unexplained}{share} "
            f"| {sum(r.belief_rebuilds > 0 for r in mine)}/{len(mine)} "
            f"| {max(r.belief_rebuilds for r in mine)} | {max(r.scenes_max for r in mine)} "
            f"| {max(r.largest_factor_max for r in mine)} "
            f"| {sum(not r.belief_exact for r in mine)} "
            f"| {_fmt(statistics.median(growth) if growth else None, 2)} "
            f"({_fmt(max(growth) if growth else None, 2)}) "
            f"| {_fmt(statistics.median(rounds) if rounds else None, 2)} "
            f"({_fmt(max(rounds) if rounds else None, 2)}) "
            f"| {', '.join(f'{c} {n}' for c, n in sorted(causes.items(), key=lambda x: -x[1]))} |"
        )
    return lines


def _kb_by_faces_seen(rows: list[MissionResult]) -> list[str]:
    """Per strategy: the KB's milliseconds per face observation by how many faces it held
    before, pooled over the trials (each bin: its seconds over its faces): the KB's time
    against the mission's length, with no one place's views deciding a trial's figure."""
    ends = [*FACES_SEEN_BINS[1:], None]
    heads = [f"{a}-{b}" if b else f"{a}+" for a, b in zip(FACES_SEEN_BINS, ends, strict=True)]
    lines = [
        "",
        "KB ms per face observation by the faces the KB held before it, pooled over the "
        "trials (observations in brackets):",
        "",
        "| strategy | " + " | ".join(heads) + " |",
        "|---|" + "---|" * len(heads),
    ]
    for strategy in sorted({r.strategy for r in rows}):
        bins = [r.kb_by_faces_seen for r in rows if r.strategy == strategy and r.kb_by_faces_seen]
        if not bins:
            continue
        faces = np.sum([[b[0] for b in trial] for trial in bins], axis=0)
        seconds = np.sum([[b[1] for b in trial] for trial in bins], axis=0)
        cells = [
            f"{1000 * t / n:.1f} ({int(n)})" if n else "-"
            for n, t in zip(faces, seconds, strict=True)
        ]
        lines.append(f"| {strategy} | " + " | ".join(cells) + " |")
    return lines


def _where_time_goes(rows: list[MissionResult], oracle: dict) -> list[str]:
    """Per scenario and strategy: when a face of the true target was first seen, how long
    locating it took from then, the blocked moves and the distance driven."""
    lines = [
        "",
        "| scenario | strategy | first sight of the target (s) | sight to located (s) "
        "| blocked moves | driven (m) | oracle (s) |",
        "|---|---|---|---|---|---|---|",
    ]
    groups: dict[tuple[str, str], list[MissionResult]] = {}
    for row in rows:
        groups.setdefault((scenario_name(row), row.strategy), []).append(row)
    for (scenario, strategy), mine in groups.items():
        seen = [r.first_target_sight_s for r in mine if r.first_target_sight_s is not None]
        after = [
            r.mission_time_s - r.first_target_sight_s
            for r in mine
            if r.outcome == "found" and r.first_target_sight_s is not None
        ]
        lines.append(
            f"| {scenario} | {strategy} | {_fmt(_mean(seen))} | {_fmt(_mean(after))} "
            f"| {statistics.mean(r.blocked_moves for r in mine):.1f} "
            f"| {statistics.mean(r.path_length_m for r in mine):.1f} "
            f"| {_fmt(oracle.get(scenario))} |"
        )
    return lines


def against_fixed_order(plans: list[dict]) -> dict[str, int]:
    """Counts of plans (each with ``expected_s``, ``planner_expected_s``, ``fixed_order_s``
    and ``observations``, as missions and ``bench search`` record them) against the best
    fixed order of the same points."""
    priced = [
        p for p in plans if p.get("expected_s") is not None and p.get("fixed_order_s") is not None
    ]

    def dearer(key):
        return sum(
            1 for p in priced if p.get(key) is not None and p[key] > p["fixed_order_s"] + 1e-6
        )

    return {
        "plans": len(plans),
        "priced": len(priced),
        "with_observations": sum(p["observations"] > 0 for p in plans),
        "dearer": dearer("expected_s"),
        "cheaper": sum(1 for p in priced if p["expected_s"] < p["fixed_order_s"] - 1e-6),
        "planner_dearer": dearer("planner_expected_s"),
    }


def _plan_quality(rows: list[MissionResult]) -> list[str]:
    """The planned rounds' plans against the best fixed order of the same points."""
    c = against_fixed_order([p for r in rows for p in r.plans])
    if not c["priced"]:
        return []
    return [
        "",
        "| planned rounds | with observations | dearer than the fixed order "
        "| cheaper | the planner's own plan dearer |",
        "|---|---|---|---|---|",
        f"| {c['plans']} | {c['with_observations']} | {c['dearer']} | {c['cheaper']} "
        f"| {c['planner_dearer']} |",
    ]


def oracle_times(rows: list[MissionResult]) -> dict[str, float | None]:
    """The oracle time of each scenario the rows name (None where no view tells apart)."""
    from kbsearch.experiment.truth import oracle_view
    from kbsearch.loading import open_scenario

    out = {}
    for path in dict.fromkeys(r.scenario for r in rows):
        loaded = open_scenario(Path(path))
        view = oracle_view(loaded.scenario, loaded.library)
        out[Path(path).stem] = view.time_s if view else None
    return out


def write_report(results: Path, out: Path, with_oracle: bool = True) -> tuple[str, list[Path]]:
    """Read ``results``; return the markdown and write it and the figures into ``out``."""
    from kbsearch.experiment import figures

    skipped: list[str] = []
    rows = read_results(Path(results), skipped)
    if not rows:
        why = f" (the first: {skipped[0]})" if skipped else ""
        raise KbsearchError(f"{results}: no trial results to report{why}"[:300])
    for line in skipped:
        _log.warning("%s", line)
    oracle = oracle_times(rows) if with_oracle else {}
    text = markdown(rows, oracle)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "report.md", out / "fig6.png", out / "growth.png"]
    write_text_atomically(written[0], text)
    summary = cells(rows)
    figures.save_fig6(written[1], summary)
    figures.save_growth(written[2], summary)
    return text, written
