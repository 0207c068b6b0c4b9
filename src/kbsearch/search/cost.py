"""What a search plan costs: its expected travel time over the scenes, against a fixed order.

The branching plan is run in each scene's world (the scene's open edges
and visible faces); its travel time there is the sum of its moves' travel
times. The expectation weighs the belief's scenes uniformly (a scene of the
problem by how many it stands for), or by given weights (their support).
The comparison is the best fixed order: the tour of the same inspection
points, with no observation, that is cheapest while using only edges open
in every scene, since without looking the robot cannot know which of the
others it may take. Where no such tour exists, its cost
is infinite: only observing can reach every point.
"""

import math
from dataclasses import dataclass

from kbsearch.contingent import execution, pddl
from kbsearch.contingent.plantree import PlanTree
from kbsearch.contingent.translation import Translation
from kbsearch.search.problem import SearchProblem
from kbsearch.search.tours import fixed_tour


@dataclass(frozen=True)
class PlanCost:
    expected_s: float  # the branching plan's expected travel time
    per_scene_s: tuple[float, ...]  # math.inf where the plan does not reach the goal
    fixed_order_s: float  # the best fixed order's travel time (math.inf: none exists)
    fixed_order: tuple[int, ...]  # its waypoints, from the robot's


def seconds_or_none(seconds: float) -> float | None:
    """Seconds for a JSON file: None where no plan or order reaches the goal (inf)."""
    return float(seconds) if math.isfinite(seconds) else None


def scene_state(problem: SearchProblem, translation: Translation, scene: int):
    """The full initial state of the search problem's world when scene ``scene`` is true."""
    true = {pddl.Atom("scene", (f"s{scene}",))} if problem.scenes > 1 else set()
    true |= {pddl.Atom("open", (e.name,)) for e in problem.edges if scene in e.open_in}
    true |= {pddl.Atom("seen", (t.name,)) for t in problem.tokens if scene in t.seen_in}
    true |= {
        pddl.Atom("target-at", (f"c{j}",))
        for j, holding in enumerate(problem.candidates)
        if scene in holding
    }
    ground = translation.problem
    return execution.initial_state(ground, frozenset(true & ground.uncertain))


def travel_in(tree: PlanTree, translation: Translation, state) -> float:
    """The travel time of the plan run in one full state; inf where it does not reach the goal."""
    index = {a.name: a for a in translation.problem.actions}
    node, total = tree.nodes[tree.root], 0.0
    for _ in range(100_000):
        if node.kind == "goal":
            return total
        if node.kind == "replan":
            return math.inf
        action = index[node.action]
        if node.kind == "act":
            if not execution.applicable(state, action):
                return math.inf
            state = execution.apply(state, action)
            total += action.cost if action.schema == "navigate" else 0.0
            node = tree.nodes[node.next]
        else:
            node = tree.nodes[node.if_true if action.observe in state else node.if_false]
    return math.inf


def fixed_order(problem: SearchProblem) -> tuple[float, tuple[int, ...]]:
    """The best fixed order (:func:`tours.fixed_tour`): its travel time and its waypoints,
    the robot's first."""
    tour = fixed_tour(problem)
    if tour is None:
        return math.inf, ()
    return tour.seconds, (0, *(point for point, _ in tour.legs))


def plan_cost(
    tree: PlanTree,
    translation: Translation,
    problem: SearchProblem,
    weights: list[float] | None = None,
) -> PlanCost:
    """The plan's expected travel time over the scenes, and the best fixed order's.

    Args:
        weights: of the problem's scenes; by default each weighs as many of the
            belief's scenes as it stands for, so the belief's scenes weigh alike.
    """
    per_scene = tuple(
        travel_in(tree, translation, scene_state(problem, translation, k))
        for k in range(problem.scenes)
    )
    w = weights or problem.weights()
    expected = sum(wk * c for wk, c in zip(w, per_scene, strict=True)) / sum(w)
    fixed, order = fixed_order(problem)
    return PlanCost(expected, per_scene, fixed, order)
