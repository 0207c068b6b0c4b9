"""How much an online plan's length owes to the order of the compiled actions.

Fast Downward breaks ties between equally good states by the order of the
operators. Where a problem has two plans of the same optimistic length, such
as the two mirror routes past the pits of wumpus, the order decides which one
the first plan takes, and the hidden state decides which of them was right.
This script runs the K-replanner on an instance with the compiled actions in
their own order and in shuffled ones (seeded), and prints the steps over the
first hidden states and over every listed one.

    python scripts/plan_ties.py DOMAIN PROBLEM HIDDEN [--orders 6] [--first 5] [--seed 0]

Exit status: 0 done, 2 bad input or a planner that cannot run.
"""

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

from kbsearch.contingent.grounding import ground
from kbsearch.contingent.planners import FastDownward
from kbsearch.contingent.reader import read_domain, read_problem
from kbsearch.contingent.solve import compile_problem, run_hidden_states
from kbsearch.contingent.translation import Translation
from kbsearch.errors import KbsearchError


def steps_by_order(domain: Path, problem: Path, hidden: Path, orders: int, seed: int) -> list:
    """Return (order's name, steps per listed hidden state) for the own order and shuffles."""
    pddl_domain = read_domain(domain)
    ground_problem = ground(pddl_domain, read_problem(problem, pddl_domain, hidden))
    translation = compile_problem(ground_problem)
    if not isinstance(translation, Translation):
        raise KbsearchError(f"{problem}: its effects hang on hidden atoms; not for this script")
    states = list(ground_problem.hidden)
    if not states:
        raise KbsearchError(f"{hidden}: lists no hidden states")
    rng = np.random.default_rng(seed)
    rows = []
    for number in range(orders + 1):
        actions = list(translation.actions)
        if number:
            actions = [actions[i] for i in rng.permutation(len(actions))]
        shuffled = dataclasses.replace(translation, actions=tuple(actions))
        runs = run_hidden_states(shuffled, ground_problem, states, FastDownward(60.0), jobs=2)
        if not all(run.solved for run in runs):
            raise KbsearchError(f"order {number}: a hidden state was not solved")
        rows.append(("own" if number == 0 else f"shuffle {number}", [r.steps for r in runs]))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("domain", type=Path)
    parser.add_argument("problem", type=Path)
    parser.add_argument("hidden", type=Path)
    parser.add_argument("--orders", type=int, default=6, help="shuffled orders besides the own")
    parser.add_argument("--first", type=int, default=5, help="the first hidden states summed")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    try:
        rows = steps_by_order(args.domain, args.problem, args.hidden, args.orders, args.seed)
    except KbsearchError as error:
        print(f"plan_ties: {error}", file=sys.stderr)
        return 2
    count = len(rows[0][1])
    print(f"| order | steps, first {args.first} | steps, all {count} | per state, all |")
    print("|---|---|---|---|")
    for name, steps in rows:
        print(f"| {name} | {sum(steps[: args.first])} | {sum(steps)} | {sum(steps) / count:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
