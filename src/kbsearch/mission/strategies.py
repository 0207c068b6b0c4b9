"""How to search: the paper's planned system, its reactive baseline, and frontier exploration.

- ``planned``: inspection points weighed by the belief over the target's
  place (kbsearch.search.inspection): each look by the chance that it
  locates the target, the unseen floor it sees and the candidates' telling
  faces in one unit; a branching contingent plan over the scenes (built
  whole, stored in the KB, priced against the best fixed order) orders
  navigation, captures and face observations, and each OBSERVE-FACE takes
  the branch that the observation selects; the planner's goal is the
  paper's, every inspection point sensed, and the tours (the fixed order,
  and each branch's tail after its last observation) take the order whose
  expected time to locate the target is least. Replan when a move fails, a
  branch ends in a replan leaf, every point has been visited, the target
  may be somewhere the round's plan did not know of, a look saw a target
  candidate and made it likelier (the round's points were weighed by the
  chances it began with), or a look that was to see a target face whole
  left the candidates as they were (kept, so that later rounds look from
  elsewhere). A planner error falls back to the reactive choice for that
  round, and says so.
- ``planned-paper``: the paper's system: ``planned`` with inspection points
  weighted by the voxels their cones see (unknown and occupied count, the
  KB's objects count against) and a large bonus for each target face seen
  whole, and tours by length with those points first. The default until
  2026-12-17 (then named ``planned``).
- ``planned-knowledge``: ``planned-paper`` with the knowledge goal: a branch
  ends when its observations tell the target's place, or when it has sensed
  every point; each round runs the cheapest in expectation of the planner's
  plan, the best tour with a look at each token it passes, and the best
  fixed order. Measured slower than ``planned-paper`` on the paper suite
  (README, Decisions).
- ``planned-no-branch``: ``planned`` without OBSERVE-FACE, so that each plan
  is one fixed order: what branching is worth, measured.
- ``reactive``: the same detector and a similar point generator, but no KB
  objects and no disambiguating face; it greedily visits the point with the
  greatest expected increase in area viewed.
- ``frontier``: after Yamauchi (1997), go to the nearest frontier between
  known free floor and unknown floor, look, repeat.
"""

import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from kbsearch.contingent.plantree import run_tree
from kbsearch.errors import PlannerError, PlannerMissing
from kbsearch.files import write_text_atomically
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.grid import cell_centre, reachable_cells, with_way_out
from kbsearch.kb import queries
from kbsearch.mapping.unexplored import cell_density
from kbsearch.mission.context import MissionContext
from kbsearch.mission.environment import RobotEnvironment
from kbsearch.search.cost import seconds_or_none
from kbsearch.search.inspection import (
    InspectionSettings,
    TargetPlaces,
    inspection_points,
    shut_out_by_felt,
    walled_in,
)
from kbsearch.search.problem import write_problem
from kbsearch.search.round import (
    compile_problem,
    plan_term,
    plan_tree,
    price,
    search_domain,
    search_problem,
    write_plan,
)
from kbsearch.search.tours import fixed_order_plan, looking_tour_plan
from kbsearch.tolerances import NAVIGATION_MARGIN_M

REACTIVE = InspectionSettings(known_object_weight=0.0, disambiguating_weight=0.0)
PLANNING_SCENES = 24  # at most this many scenes (the fewest objects first) go to the planner


def _visit_greedily(ctx: MissionContext, points) -> None:
    reached = 0
    for point in sorted(points, key=lambda p: -p.weight):
        if ctx.go_to(point.pose):
            ctx.sense()
            reached += 1
    if not reached:
        look_around(ctx)


def _nothing_known(ctx: MissionContext) -> bool:
    """Whether the map is still empty: the first inspection points are then drawn at
    random, as in the paper. A mission starts with a capture, so it seldom is."""
    counts = ctx.voxels.counts()
    return counts.free == 0 and counts.occupied == 0


def look_around(ctx: MissionContext) -> None:
    """Turn a quarter and look: what to do when nothing can be reached (time goes on).
    What the bumper felt may be what walls the robot in. After a bump the robot first
    backs out the way it came, and looks at what it felt; next time, what the bumper felt
    is forgotten (a real obstacle is felt again)."""
    if ctx.voxels.felt.any() and ctx.back_out():
        return
    freed = ctx.voxels.forget_felt()
    if freed:
        ctx.log(f"forgot {freed} voxels the bumper felt, which may wall the robot in")
    ctx.turn_to(ctx.robot.pose().yaw + np.pi / 2)
    ctx.sense()


def reactive(ctx: MissionContext, **_) -> None:
    """Visit the points with the largest view of unknown and occupied space, greedily."""
    first = _nothing_known(ctx)
    while True:
        ctx.check_time()
        start = time.perf_counter()
        points = inspection_points(
            ctx.rng, ctx.voxels, ctx.robot.pose(), first=first, spec=ctx.spec, settings=REACTIVE
        )
        ctx.record.planning_s += time.perf_counter() - start
        if not first:
            ctx.record.replans += 1
        first = False
        if not points or shut_out_by_felt(ctx.voxels, ctx.robot.pose(), ctx.spec):
            look_around(ctx)
            continue
        _visit_greedily(ctx, points)


def frontier(ctx: MissionContext, **_) -> None:
    """Go to the nearest frontier cell not yet looked from, face the unknown, look; repeat."""
    looked: list[Pose2D] = []
    while True:
        ctx.check_time()
        start = time.perf_counter()
        goal = nearest_frontier(ctx, looked)
        ctx.record.planning_s += time.perf_counter() - start
        if goal is None:
            look_around(ctx)
            continue
        ctx.record.replans += 1
        looked.append(goal)
        if ctx.go_to(goal):
            ctx.sense()
        else:
            look_around(ctx)


def nearest_frontier(ctx: MissionContext, looked=(), apart: float = 0.6) -> Pose2D | None:
    """The nearest reachable free cell next to unknown floor, facing the unknown, at least
    ``apart`` metres from every pose in ``looked``."""
    v = ctx.voxels
    here = ctx.robot.pose()
    start = (int(here.x / v.resolution), int(here.y / v.resolution))
    grid = with_way_out(v.navigation_grid(ctx.spec.radius + NAVIGATION_MARGIN_M), start)
    if grid is None:
        return None
    reach = reachable_cells(grid, start)
    known = v.known_floor()
    unknown = ~known
    near_unknown = np.zeros_like(unknown)
    near_unknown[1:] |= unknown[:-1]
    near_unknown[:-1] |= unknown[1:]
    near_unknown[:, 1:] |= unknown[:, :-1]
    near_unknown[:, :-1] |= unknown[:, 1:]
    cells = np.argwhere(reach & known & near_unknown)
    if len(cells) == 0:
        return None
    centres = np.array([cell_centre(c, v.resolution) for c in cells])
    if looked:
        seen = np.array([[p.x, p.y] for p in looked])
        fresh = np.min(np.linalg.norm(centres[:, None] - seen[None], axis=2), axis=1) >= apart
        if not fresh.any():
            return None
        cells, centres = cells[fresh], centres[fresh]
    distance = np.hypot(centres[:, 0] - here.x, centres[:, 1] - here.y)
    order = np.argsort(distance)
    pick = next((i for i in order if distance[i] > 0.5), order[0])
    x, y = centres[pick]
    a, b = cells[pick]
    window = unknown[max(a - 8, 0) : a + 9, max(b - 8, 0) : b + 9]
    ux, uy = np.argwhere(window).mean(axis=0) + [max(a - 8, 0), max(b - 8, 0)]
    yaw = float(np.arctan2((uy + 0.5) * v.resolution - y, (ux + 0.5) * v.resolution - x))
    return Pose2D(float(x), float(y), yaw)


def planned(
    ctx: MissionContext,
    planner,
    pddl: Path,
    branch: bool = True,
    knowledge: bool = False,
    by_belief: bool = True,
    **_,
) -> None:
    """Contingent plans over the scenes, replanned round by round (the paper's system).

    Args:
        pddl: the folder that keeps each round's generated problem.
        branch: give the planner the OBSERVE-FACE actions; without them each plan is
            one fixed order, over the routes open in every scene.
        knowledge: the knowledge goal, met when the plan knows the target's place or
            has sensed every inspection point, instead of the paper's goal, every
            inspection point sensed.
        by_belief: weigh the inspection points by the belief over the target's place
            (what each look would settle) instead of the voxels they see, and order
            tours by the expected time to locate the target instead of their length.
    """
    domain = search_domain()
    first, rounds = _nothing_known(ctx), 0
    while True:
        ctx.check_time()
        rounds += 1
        if rounds > 1:
            ctx.record.replans += 1
        hypotheses, hiding = ctx.weigh_target_places()
        began, planning_before = ctx.mission_time(), ctx.record.planning_s
        start = time.perf_counter()
        belief, library = ctx.belief, ctx.belief.library
        scenes = belief.scenes(limit=PLANNING_SCENES)
        objects = [(library[n], pose_from_2d(p)) for scene in scenes for n, p in scene]
        places = None
        if by_belief:
            targets, places = _target_places(ctx, hypotheses, hiding)
        else:
            targets = belief.face_targets()
        points = inspection_points(
            ctx.rng,
            ctx.voxels,
            ctx.robot.pose(),
            objects,
            targets,
            first=first,
            spec=ctx.spec,
            places=places,
            failed=ctx.failed_looks,
        )
        first = False
        if walled_in(points, ctx.robot.pose()) or shut_out_by_felt(
            ctx.voxels, ctx.robot.pose(), ctx.spec
        ):
            ctx.record.planning_s += time.perf_counter() - start
            look_around(ctx)
            continue
        geometry = belief.geometry
        problem = search_problem(
            f"search-{rounds}",
            ctx.robot.pose(),
            [p.pose for p in points],
            scenes,
            library,
            geometry.collider,
            ctx.voxels,
            geometry.intrinsics,
            ctx.spec,
            first=() if by_belief else tuple(i for i, p in enumerate(points) if p.telling),
            target=belief.target if knowledge else None,
            chances=tuple(p.weight for p in points) if by_belief else (),
        )
        if not branch:
            problem = replace(problem, tokens=())
        path = pddl / f"search-{rounds}.pddl"
        write_text_atomically(path, write_problem(problem))
        translation = compile_problem(problem, domain)
        ctx.record.planning_s += time.perf_counter() - start
        ctx.log(
            f"round {rounds}: {len(points)} inspection points ({len(problem.dropped)} "
            f"dropped), {len(scenes)} scenes ({problem.scenes} to the planner), "
            f"{len(problem.edges)} edges, "
            f"{len(problem.tokens)} face tokens"
        )
        if not problem.goal_points():
            # The map has ways to the points (they were drawn where the robot can go),
            # but some scene's objects close each: go the map's way, and bump if need be.
            # Looking around instead left the robot in place while nothing changed.
            ctx.log(
                f"round {rounds}: no inspection point can be reached in every scene; "
                "the reactive choice instead"
            )
            _visit_greedily(ctx, points)
            continue
        start = time.perf_counter()
        try:
            planner_tree, tree = plan_tree(translation, problem, planner)
        except PlannerMissing:
            raise
        except PlannerError as error:
            tree, reason = None, str(error)
        ctx.record.planning_s += time.perf_counter() - start
        if tree is not None:
            ctx.record.planner_calls += tree.planner_calls
            reason = tree.nodes[tree.root].reason
        if tree is None or tree.nodes[tree.root].kind == "replan":
            ctx.record.planner_fallbacks += 1
            ctx.log(f"round {rounds}: the planner failed ({reason}); the reactive choice instead")
            _visit_greedily(ctx, points)
            continue
        start = time.perf_counter()
        plan = price(planner_tree, tree, translation, problem)
        if knowledge:
            plan = _cheaper(ctx, rounds, plan, problem, translation)
        ctx.record.planning_s += time.perf_counter() - start
        tree = plan.tree
        ctx.record.round_planning_s.append(ctx.record.planning_s - planning_before)
        _keep_plan(ctx, rounds, problem, path, plan)
        telling = {k + 1: p.faces for k, p in enumerate(points)} if by_belief else None
        environment = RobotEnvironment(ctx, problem, telling=telling, by_belief=by_belief)
        try:
            run = run_tree(tree, translation, environment)
        finally:  # the round's time as it turned out, beside the plan's expectation
            ctx.record.plans[-1]["realised_s"] = ctx.mission_time() - began
        if run.reached == "replan":
            ctx.log(f"round {rounds}: the plan's branch ends in a replan ({run.reason})")


def _target_places(ctx: MissionContext, hypotheses, hiding):
    """The faces to see whole and the belief over the target's place, as inspection
    weighs views by them."""
    belief = ctx.belief
    targets, face_weights = belief.face_target_weights(hypotheses)
    regions = [(h.x, h.y, h.weight) for h in hypotheses if h.where == "unexplored"]
    density = (
        cell_density(hiding, regions, ctx.voxels.resolution)
        if hiding is not None
        else np.zeros(ctx.voxels.shape[:2])
    )
    top = float(belief.library[belief.target].bounds()[1][2])
    return targets, TargetPlaces(density, top, tuple(face_weights))


def planned_paper(ctx: MissionContext, planner, pddl: Path, **_) -> None:
    """The paper's planned search: inspection points weighted by the voxels they see,
    tours by length."""
    planned(ctx, planner, pddl, by_belief=False)


def planned_no_branch(ctx: MissionContext, planner, pddl: Path, **_) -> None:
    """The planned search with no observation to branch on (an ablation of ``planned``)."""
    planned(ctx, planner, pddl, branch=False)


def planned_knowledge(ctx: MissionContext, planner, pddl: Path, **_) -> None:
    """The paper's planned search with the knowledge goal: a branch ends when it knows
    where the target is."""
    planned(ctx, planner, pddl, knowledge=True, by_belief=False)


def _cheaper(ctx: MissionContext, rounds: int, plan, problem, translation):
    """Of the planner's plan, the best fixed order and the best tour with a look at each
    token it passes, the one expected to take least; among equals, the one with the
    fewest observations (each costs a turn and a capture that the plan's costs leave
    out), and the planner's before the others. FF weighs no costs, and a branch that
    goes out of its way to look may not pay."""
    considered = {
        "hypotheses": len(problem.candidates),
        "plan_expected_s": seconds_or_none(plan.cost.expected_s),
        "plan_observations": plan.tree.count("observe"),
        "plan_below_fixed": bool(plan.cost.expected_s < plan.cost.fixed_order_s - 1e-6),
    }
    options = [("plan", plan)]
    for name, tree in (
        ("fixed order", fixed_order_plan(problem)),
        ("looking tour", looking_tour_plan(problem)),
    ):
        if tree is not None:
            options.append((name, price(plan.planner_tree, tree, translation, problem)))
    name, best = min(
        options,
        key=lambda option: (round(option[1].cost.expected_s, 6), option[1].tree.count("observe")),
    )
    if name != "plan":
        ctx.log(
            f"round {rounds}: the {name}, expected {best.cost.expected_s:.1f} s with "
            f"{best.tree.count('observe')} observations, instead of the plan's "
            f"{plan.cost.expected_s:.1f} s"
        )
    return replace(best, chosen={"run": name, **considered})


def _keep_plan(ctx: MissionContext, rounds: int, problem, path: Path, plan) -> None:
    """Store the round's priced plan in the KB, write it beside its problem, log it."""
    tree = plan.tree
    if plan.tails_shortened():
        ctx.record.tails_shortened += 1
    start = time.perf_counter()
    queries.store_plan(ctx.belief.kb, plan_term(problem, plan))
    ctx.record.kb_s += time.perf_counter() - start
    summary = plan.summary(rounds, problem)
    ctx.record.plans.append(summary)
    ctx.recording.plan(ctx.mission_time(), rounds, problem, tree)
    write_plan(path, problem, plan, rounds)
    ctx.log(
        f"round {rounds}: a plan of {len(tree.nodes)} steps, {summary['observations']} "
        f"observations; expected travel {plan.cost.expected_s:.1f} s (the planner's "
        f"{plan.planner_cost.expected_s:.1f} s before its tails were shortened), the best fixed "
        f"order {plan.cost.fixed_order_s:.1f} s"
    )
