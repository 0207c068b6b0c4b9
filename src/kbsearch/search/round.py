"""One planning round of the search: from inspection points to a priced branching plan.

The planned strategy and ``kbsearch bench search`` share these steps:
:func:`search_problem` builds the round's contingent problem over the
scenes and the map, :func:`compile_problem` grounds and compiles it (as
data: no PDDL file is read back), :func:`plan_tree` asks the planner for
the whole branching plan and shortens its tails, :func:`price` prices both
against the best fixed order, and :func:`plan_term` gives the plan as the
KB stores it. :func:`write_plan`
keeps the round's plan as files for people, beside its problem's PDDL.
"""

import json
import math
from dataclasses import dataclass
from pathlib import Path

from kbsearch.collision import ShapeCollider
from kbsearch.contingent import pddl
from kbsearch.contingent.grounding import ground
from kbsearch.contingent.plantree import PlanTree, build_plan_tree
from kbsearch.contingent.reader import read_domain
from kbsearch.contingent.translation import Translation, translate
from kbsearch.files import write_text_atomically
from kbsearch.geometry import Pose2D
from kbsearch.kb import Compound, PlString
from kbsearch.mapping import VoxelMap
from kbsearch.resources import pddl_dir
from kbsearch.robot import Intrinsics, RobotSpec
from kbsearch.search.actions import Locate, Navigate, ObserveFace, SenseViewCone, action_named
from kbsearch.search.build import build_search_problem
from kbsearch.search.cost import PlanCost, plan_cost, seconds_or_none
from kbsearch.search.problem import Scene, SearchProblem, to_pddl
from kbsearch.search.tours import shorten_tails
from kbsearch.shapes import ShapeLibrary
from kbsearch.tolerances import NAVIGATION_MARGIN_M

PLAN_CALLS = 16  # planner calls for one round's branching plan; past them, branches replan


def search_domain() -> pddl.Domain:
    """Return the object-search contingent domain."""
    return read_domain(pddl_dir() / "object-search" / "domain.pddl")


def search_problem(
    name: str,
    robot: Pose2D,
    points: list[Pose2D],
    scenes: list[Scene],
    library: ShapeLibrary,
    collider: ShapeCollider,
    voxels: VoxelMap,
    intrinsics: Intrinsics,
    spec: RobotSpec,
    first: tuple[int, ...] = (),
    target: str | None = None,
    chances: tuple[float, ...] = (),
) -> SearchProblem:
    """Build the round's problem over ``scenes`` for visiting ``points`` in the map.

    Args:
        first: indices into ``points`` of those to visit before the others.
        target: the target's shape, for the knowledge goal (none: the paper's goal).
        chances: for each of ``points``, the chance that a look there locates the
            target: tours by the expected time to locate it (none: by length).
    """
    return build_search_problem(
        name,
        robot,
        points,
        scenes,
        library,
        collider,
        voxels.navigation_grid(spec.radius + NAVIGATION_MARGIN_M),
        voxels.resolution,
        intrinsics,
        spec,
        occluders=voxels.occupied_centres(),
        first=first,
        target=target,
        chances=chances,
    )


def compile_problem(problem: SearchProblem, domain: pddl.Domain) -> Translation:
    """Ground the problem and compile it into classical planning (K(P))."""
    return translate(ground(domain, to_pddl(problem)))


@dataclass(frozen=True)
class RoundPlan:
    """A round's branching plan, and the planner's own before its tails were shortened."""

    tree: PlanTree
    planner_tree: PlanTree
    cost: PlanCost
    planner_cost: PlanCost
    # Where the cheapest of several plans was run (planned-knowledge): which ("plan",
    # "fixed order" or "looking tour"), and the planner's plan's figures beside it.
    chosen: dict | None = None

    def summary(self, number: int, problem: SearchProblem) -> dict:
        """The figures of the round's plan, as the mission's result keeps them."""
        return {
            "round": number,
            "scenes": sum(map(len, problem.classes)) or problem.scenes,
            "planner_scenes": problem.scenes,
            "steps": len(self.tree.nodes),
            "observations": self.tree.count("observe"),
            "expected_s": seconds_or_none(self.cost.expected_s),
            "planner_expected_s": seconds_or_none(self.planner_cost.expected_s),
            "per_scene_s": [seconds_or_none(c) for c in self.cost.per_scene_s],
            "fixed_order_s": seconds_or_none(self.cost.fixed_order_s),
            "fixed_order": list(self.cost.fixed_order),
        } | ({"chosen": self.chosen} if self.chosen else {})

    def tails_shortened(self) -> bool:
        return self.cost.expected_s < self.planner_cost.expected_s - 1e-6


def plan_tree(translation: Translation, problem: SearchProblem, planner, max_calls=PLAN_CALLS):
    """Return the planner's whole branching plan and the same with its tails shortened.

    Raises:
        PlannerError: the planner failed; PlannerMissing: there is none.
    """
    planner_tree = build_plan_tree(translation, planner, max_calls=max_calls)
    return planner_tree, shorten_tails(planner_tree, problem)


def price(planner_tree: PlanTree, tree: PlanTree, translation, problem) -> RoundPlan:
    """Price both plans (expected travel over the scenes) against the best fixed order."""
    return RoundPlan(
        tree,
        planner_tree,
        plan_cost(tree, translation, problem),
        plan_cost(planner_tree, translation, problem),
    )


def plan_term(problem: SearchProblem, plan: RoundPlan) -> Compound:
    """Return the plan as the KB's ``plan_assert/2`` takes it (kb/prolog/plans.pl)."""

    def kind(k: int) -> str:
        return "robot" if k == 0 else "waypoint" if k in problem.connecting else "inspection"

    waypoints = [
        Compound("waypoint", (f"w{k}", float(p.x), float(p.y), float(p.yaw), kind(k)))
        for k, p in enumerate(problem.waypoints)
    ]
    edges = {e.name: e for e in problem.edges}
    faces = {t.name: t.face for t in problem.tokens}
    steps = []
    for node in plan.tree.nodes.values():
        n = f"n{node.id}"
        if node.kind == "goal":
            steps.append(Compound("goal", (n,)))
            continue
        if node.kind == "replan":
            steps.append(Compound("replan", (n, PlString(node.reason))))
            continue
        action = action_named(node.action)
        if isinstance(action, Locate):  # the plan's goal: the target's place is known
            steps.append(Compound("goal", (n,)))
        elif isinstance(action, Navigate):
            at = (f"w{action.start}", f"w{action.end}")
            seconds = edges[action.edge].seconds_from(action.start)
            steps.append(Compound("navigate", (n, *at, seconds, f"n{node.next}")))
        elif isinstance(action, SenseViewCone):
            steps.append(Compound("sense", (n, f"w{action.waypoint}", f"n{node.next}")))
        elif isinstance(action, ObserveFace):
            yes, no = f"n{node.if_true}", f"n{node.if_false}"
            face = faces[action.token]
            steps.append(Compound("observe", (n, f"w{action.waypoint}", face, yes, no)))
    cost = [
        c if math.isfinite(c) else "inf" for c in (plan.cost.expected_s, plan.cost.fixed_order_s)
    ]
    return Compound("plan", (waypoints, f"n{plan.tree.root}", steps, *cost))


def write_plan(path: Path, problem: SearchProblem, plan: RoundPlan, number: int) -> None:
    """Keep the round's plan beside its problem's file ``path``: ``.plan.json`` (the plan's
    figures, the problem's geometry and the tree) and ``.plan.dot``."""
    document = {
        **plan.summary(number, problem),
        "problem": problem.to_dict(),
        "plan": json.loads(plan.tree.to_json()),
    }
    write_text_atomically(
        path.with_suffix(".plan.json"), json.dumps(document, indent=1, default=str) + "\n"
    )
    write_text_atomically(path.with_suffix(".plan.dot"), plan.tree.to_dot())
