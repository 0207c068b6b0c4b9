"""Benchmark of planning the search (``kbsearch bench search``).

In the paper's scenario s8 (8 objects), the map is what a sweep of
captures from the open floor shows. The scenes are made from the true
world by swapping the target for its twins and turning the symmetric
objects, until there are as many as asked. With 5 inspection points, the
figure is the wall time of one round's planning: building the contingent
problem (paths, FCL edge checks per scene, z-buffer face tokens), compiling
it, building the whole branching plan with Fast Downward and shortening
its tails. Each plan, and the planner's own before its tails were
shortened, is priced against the best fixed order.
"""

import itertools
import statistics
import time

import numpy as np

from kbsearch.collision import ShapeCollider
from kbsearch.contingent.planners import make_planner
from kbsearch.experiment.report import against_fixed_order
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.loading import open_scenario
from kbsearch.mapping import VoxelMap
from kbsearch.resources import sim_dir
from kbsearch.robot import DEFAULT_ROBOT
from kbsearch.search.cost import seconds_or_none
from kbsearch.search.inspection import inspection_points
from kbsearch.search.round import compile_problem, plan_tree, price, search_domain, search_problem
from kbsearch.world.sim import SimulatedWorld

TWINS = {"TargetBox": ["TargetBox", "TwinOrange", "TwinBlueFront"]}


def _scenes(scenario, count: int, rng: np.random.Generator) -> list[list]:
    """``count`` distinct scenes around the truth: the target's twins, objects turned."""
    options = []
    for o in scenario.objects:
        shapes = TWINS.get(o.shape, [o.shape])
        turns = [0.0, np.pi]
        options.append(
            [(s, Pose2D(o.pose.x, o.pose.y, o.pose.yaw + t)) for s in shapes for t in turns]
        )
    every = list(itertools.product(*options))
    picks = rng.choice(len(every), size=min(count, len(every)), replace=False)
    return [sorted(every[i]) for i in picks]


def _map(loaded, rng) -> VoxelMap:
    scenario = loaded.scenario
    voxels = VoxelMap(scenario.aoi)
    with SimulatedWorld(scenario, loaded.library, loaded.palette, rng) as world:
        for x in np.arange(0.6, scenario.aoi[0], 1.5):
            for y in np.arange(0.6, scenario.aoi[1], 1.5):
                for yaw in np.linspace(0, 2 * np.pi, 4, endpoint=False):
                    world.teleport(Pose2D(float(x), float(y), float(yaw)))
                    if not world.in_contact():
                        voxels.integrate(world.capture())
        intrinsics = world.intrinsics()
    return voxels, intrinsics


def run(out=None, counts=(5, 20, 50, 200), repeats: int = 3) -> dict:
    rng = np.random.default_rng(0)
    loaded = open_scenario(sim_dir() / "scenarios" / "paper" / "s8.yaml")
    library = loaded.library
    voxels, intrinsics = _map(loaded, rng)
    collider = ShapeCollider({shape.iri: shape for shape in library.values()})
    domain = search_domain()
    planner = make_planner("fd")
    robot = loaded.scenario.robot_start
    rows = []
    for count in counts:
        for r in range(repeats):
            scenes = _scenes(loaded.scenario, count, rng)
            objects = [(library[n], pose_from_2d(p)) for scene in scenes for n, p in scene]
            points = inspection_points(rng, voxels, robot, objects, spec=DEFAULT_ROBOT)
            start = time.perf_counter()
            problem = search_problem(
                f"bench-{count}-{r}",
                robot,
                [p.pose for p in points],
                scenes,
                library,
                collider,
                voxels,
                intrinsics,
                DEFAULT_ROBOT,
            )
            built = time.perf_counter()
            translation = compile_problem(problem, domain)
            compiled = time.perf_counter()
            planner_tree, tree = plan_tree(translation, problem, planner)
            planned = time.perf_counter()
            plan = price(planner_tree, tree, translation, problem)
            cost, planner_cost = plan.cost, plan.planner_cost
            rows.append(
                {
                    "scenes": len(scenes),
                    "planner_scenes": problem.scenes,
                    "points": len(points),
                    "tokens": len(problem.tokens),
                    "edges": len(problem.edges),
                    "problem_s": built - start,
                    "compile_s": compiled - built,
                    "plan_s": planned - compiled,
                    "total_s": planned - start,
                    "planner_calls": tree.planner_calls,
                    "plan_nodes": len(tree.nodes),
                    "observations": tree.count("observe"),
                    "expected_s": seconds_or_none(cost.expected_s),
                    "planner_expected_s": seconds_or_none(planner_cost.expected_s),
                    "fixed_order_s": seconds_or_none(cost.fixed_order_s),
                }
            )

    def median(n, key):
        values = [row[key] for row in rows if row["scenes"] == n]
        return statistics.median(values) if values else None

    figures = {f"planning_s_{n}_scenes": median(n, "total_s") for n in counts}
    figures |= {f"problem_s_{n}_scenes": median(n, "problem_s") for n in counts}
    counts = against_fixed_order(rows)
    figures["plans_dearer_than_fixed_order"] = f"{counts['dearer']} of {len(rows)}"
    figures["planner_plans_dearer_than_fixed_order"] = f"{counts['planner_dearer']} of {len(rows)}"
    figures["plans_with_observations"] = f"{counts['with_observations']} of {len(rows)}"
    figures["rows"] = rows
    return figures
