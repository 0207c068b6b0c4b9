"""Write docs/clg-planner-report.md from a `kbsearch bench planner` results file.

python scripts/planner_report.py results/bench-planner.json [--out docs/clg-planner-report.md]
"""

import argparse
import json
import statistics
from pathlib import Path


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.2f}"
    return str(value)


def report(results: dict) -> str:
    f = results.get("figures", results)
    rows = f["rows"]
    online = [r for r in rows if r["mode"] == "online"]
    clg = [r for r in online if r["suite"] == "clg"]
    lines = [
        "# The contingent planner on the CLG benchmarks and the project's own instances",
        "",
        f"`kbsearch bench planner`, finished {results.get('date', '?')} on "
        f"{results.get('machine', {}).get('cpu_count', '?')} cores, {f['wall_s'] / 60:.1f} min. "
        "Instances one "
        "after another; an online instance shares its hidden states between 2 processes. "
        "Online: the first 20 hidden states; offline: the whole branching plan. Every plan is "
        "replayed by `kbsearch.contingent.replay`, and *solved* means the planner says so "
        "and the replay agrees.",
        "",
        f"Online: {f['online_solved']} of {f['online_instances']} solved, "
        f"{f['online_validated']} replayed valid; per instance median "
        f"{f['online_time_per_instance_median_s']:.2f} s (CLG alone: "
        f"{statistics.median(r['time_s'] for r in clg):.2f} s over {len(clg)}), max "
        f"{f['online_time_per_instance_max_s']:.1f} s. Offline: {f['offline_validated']} of "
        f"{f['offline_instances']} validated.",
        "",
        "Plan length, wumpus, total steps over the first five hidden states (where the "
        "K-replanner was measured) and over every listed one:",
        "",
        "| instance | steps, first five | solved | K-replanner | steps, every listed state "
        "| states | per state |",
        "|---|---|---|---|---|---|---|",
    ]
    every = f.get("wumpus_steps_every_listed_state", {})
    for name, row in sorted(f["wumpus_steps_first_five"].items()):
        whole = every.get(name, {})
        states, steps = whole.get("hidden_states"), whole.get("steps")
        per_state = steps / states if steps is not None and states else None
        lines.append(
            f"| {name} | {row['steps']} | {_cell(row['solved'])} | {_cell(row['k_replanner'])} "
            f"| {_cell(steps)} | {_cell(states)} | {_cell(per_state)} |"
        )
    lines += [
        "",
        "Growth, the `medical` family (PKS's medicate), 20 hidden states:",
        "",
        "| instance | solved | time (s) | compiled domain (MB) |",
        "|---|---|---|---|",
    ]
    for row in f["growth"]:
        lines.append(
            f"| {row['instance']} | {_cell(row['solved'])} | {_cell(row.get('time_s'))} "
            f"| {_cell(row.get('compiled_domain_mb'))} |"
        )
    columns = ["instance", "suite", "mode", "solved", "validated", "hidden_states", "time_s"] + [
        "planner_s",
        "planner_calls",
        "replans",
        "steps",
        "plan_nodes",
    ]
    lines += ["", "| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in f["rows"]:
        lines.append("| " + " | ".join(_cell(row.get(c)) for c in columns) + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--out", type=Path, default=Path("docs/clg-planner-report.md"))
    args = parser.parse_args()
    args.out.write_text(report(json.loads(args.results.read_text())))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
