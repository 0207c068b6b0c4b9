"""Generate scenarios with the paper's character: corridors of grey containers that
hide objects and block some routes, one target among distractors that share faces
with it. The paper's are 9 x 7 m with rows of containers (``rows``); the search
suite adds larger areas, one long corridor with few doors (``corridor``), and
bays closed at one end (``dead-ends``); the warehouse suite, racks with aisles
and cross aisles (``warehouse``).

Every scenario is checked by the loader, every object must be reachable
(some free floor within viewing distance of it connects to the robot's
start), and the target must be discernible: for every other shape of the
library, some face of the target that the shape lacks can be seen whole
from a reachable pose (:mod:`kbsearch.experiment.truth`).
"""

import numpy as np

from kbsearch.errors import ScenarioError
from kbsearch.experiment.truth import undiscernible_from
from kbsearch.geometry import Pose2D
from kbsearch.grid import reachable_cells
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import (
    check_scenario,
    object_footprint,
    obstacle_footprint,
    point_rectangle_distance,
    rectangles_overlap,
)

CONTAINER_DEPTH, CONTAINER_HEIGHT = 0.6, 1.0
CLEARANCE = 0.25  # m kept free around every object, so the robot can pass between two
CELL = 0.1  # m, grid for the reachability check
VIEW_DISTANCE = 2.0  # m, an object counts as reachable if free floor this close is


def _corridors(rng: np.random.Generator, aoi) -> list[dict]:
    """Two or three rows of containers along x, each row with one or two gaps."""
    w, h = aoi
    rows = int(rng.integers(2, 4))
    obstacles = []
    for r in range(rows):
        y = h * (r + 1) / (rows + 1) + rng.uniform(-0.3, 0.3)
        x = rng.uniform(1.4, 2.2)
        while x < w - 1.2:
            length = round(min(float(rng.uniform(1.2, 2.4)), w - 0.8 - x), 2)
            if length < 0.8:
                break
            obstacles.append(
                {
                    "size": [length, CONTAINER_DEPTH, CONTAINER_HEIGHT],
                    "pose": [round(x + length / 2, 3), round(y, 3), 0.0],
                }
            )
            x = round(x + length + (rng.uniform(0.9, 1.5) if rng.random() < 0.6 else 0.01), 3)
    return obstacles


def _container(x0: float, y0: float, x1: float, y1: float) -> dict:
    """A container filling the rectangle (x0, y0)-(x1, y1), 1 m high."""
    return {
        "size": [round(float(x1 - x0), 2), round(float(y1 - y0), 2), CONTAINER_HEIGHT],
        "pose": [round(float(x0 + x1) / 2, 3), round(float(y0 + y1) / 2, 3), 0.0],
    }


def _row(rng: np.random.Generator, y: float, x0: float, x1: float, doors: int) -> list[dict]:
    """A row of containers along x from ``x0`` to ``x1`` with ``doors`` gaps of 0.9-1.3 m."""
    gaps = sorted(rng.uniform(x0 + 0.8, x1 - 2.0, size=doors)) if x1 - x0 > 3.0 else []
    obstacles, x = [], x0
    for gap in gaps:
        if gap - x >= 0.6:
            obstacles.append(_container(x, y - CONTAINER_DEPTH / 2, gap, y + CONTAINER_DEPTH / 2))
        x = max(x, gap + float(rng.uniform(0.9, 1.3)))
    if x1 - x >= 0.6:
        obstacles.append(_container(x, y - CONTAINER_DEPTH / 2, x1, y + CONTAINER_DEPTH / 2))
    return obstacles


def _corridor(rng: np.random.Generator, aoi) -> list[dict]:
    """One long corridor along x, 1.1-1.5 m wide, with a door or two in each wall, and a
    row with doors in the wider of the two halves beside it."""
    w, h = aoi
    middle, width = h * float(rng.uniform(0.4, 0.6)), float(rng.uniform(1.1, 1.5))
    x0, x1 = float(rng.uniform(1.5, 2.2)), w - float(rng.uniform(0.7, 1.2))
    walls = []
    for y in (middle - width / 2 - CONTAINER_DEPTH / 2, middle + width / 2 + CONTAINER_DEPTH / 2):
        walls += _row(rng, y, x0, x1, doors=int(rng.integers(1, 3)))
    below, above = middle - width / 2 - CONTAINER_DEPTH, h - (middle + width / 2 + CONTAINER_DEPTH)
    if max(below, above) > 3.0:
        y = below / 2 if below > above else h - above / 2
        walls += _row(rng, y, float(rng.uniform(1.4, 2.4)), w - 1.0, doors=2)
    return walls


def _dead_ends(rng: np.random.Generator, aoi) -> list[dict]:
    """A row along x with one door, and containers across it every 2.2-3.2 m on either
    side, each stopping 1.0-1.4 m short of the wall or, one in three, reaching it: the
    bays between them are closed at the row, and a side passage ends at a full one."""
    w, h = aoi
    y = h * float(rng.uniform(0.4, 0.6))
    walls = _row(rng, y, float(rng.uniform(1.5, 2.2)), w - 0.8, doors=1)
    x = float(rng.uniform(2.4, 3.2))
    while x < w - 1.2:
        for side, wall in ((-1, 0.0), (1, h)):
            edge = y + side * (CONTAINER_DEPTH / 2 + 0.01)  # clear of the row once rounded
            gap = 0.01 if rng.random() < 1 / 3 else float(rng.uniform(1.0, 1.4))
            end = wall - side * gap  # a full one 1 cm short, inside the AoI once rounded
            if abs(end - edge) >= 0.8:
                half = CONTAINER_DEPTH / 4
                walls.append(_container(x - half, min(edge, end), x + half, max(edge, end)))
        x += float(rng.uniform(2.2, 3.2))
    return walls


def _warehouse(rng: np.random.Generator, aoi) -> list[dict]:
    """Racks along x, two containers deep, with aisles of 1.6-2.2 m between them; cross
    aisles of 1.4-1.8 m cut every rack at the same places, every 4-7 m; a free strip
    along each wall of the AoI."""
    w, h = aoi
    depth = 2 * CONTAINER_DEPTH
    x0, x1 = float(rng.uniform(1.8, 2.4)), w - float(rng.uniform(1.2, 1.8))
    cuts, x = [], x0 + float(rng.uniform(4.0, 7.0))
    while x < x1 - 3.0:
        gap = float(rng.uniform(1.4, 1.8))
        cuts.append((x, x + gap))
        x += gap + float(rng.uniform(4.0, 7.0))
    racks, y = [], float(rng.uniform(1.4, 2.0))
    while y + depth <= h - 1.2:
        start = x0
        for a, b in [*cuts, (x1, x1)]:
            racks.append(_container(start, y, a, y + depth))
            start = b
        y += depth + float(rng.uniform(1.6, 2.2))
    return racks


LAYOUTS = {
    "rows": _corridors,
    "corridor": _corridor,
    "dead-ends": _dead_ends,
    "warehouse": _warehouse,
}


def _reachable(raw: dict, library: ShapeLibrary, robot: RobotSpec) -> bool:
    w, h = raw["aoi"]
    nx, ny = int(np.ceil(w / CELL)), int(np.ceil(h / CELL))
    xs, ys = (np.arange(nx) + 0.5) * CELL, (np.arange(ny) + 0.5) * CELL
    grid = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
    blocked = (
        (grid[:, 0] < robot.radius)
        | (grid[:, 0] > w - robot.radius)
        | (grid[:, 1] < robot.radius)
        | (grid[:, 1] > h - robot.radius)
    )
    rects = [obstacle_footprint(o["size"], Pose2D(*o["pose"])) for o in raw["obstacles"]]
    rects += [object_footprint(library, o["shape"], Pose2D(*o["pose"])) for o in raw["objects"]]
    for rect in rects:
        lo, hi = rect.min(axis=0) - robot.radius, rect.max(axis=0) + robot.radius
        near = np.flatnonzero(((grid >= lo) & (grid <= hi)).all(axis=1))
        for i in near:
            if not blocked[i] and point_rectangle_distance(grid[i], rect) < robot.radius + 0.02:
                blocked[i] = True
    free = ~blocked.reshape(nx, ny)
    start = (int(raw["robot"][0] / CELL), int(raw["robot"][1] / CELL))
    if not free[start]:
        return False
    seen = reachable_cells(free, start)
    cells = grid.reshape(nx, ny, 2)[seen]
    return all(
        np.min(np.linalg.norm(cells - o["pose"][:2], axis=1)) <= VIEW_DISTANCE
        for o in raw["objects"]
    )


def generate_scenario(
    objects: int,
    rng: np.random.Generator,
    library: ShapeLibrary,
    name: str,
    target: str = "TargetBox",
    aoi=(9.0, 7.0),
    robot: RobotSpec = DEFAULT_ROBOT,
    attempts: int = 500,
    layout: str = "rows",
    shapes: tuple[str, ...] = (),
) -> dict:
    """Return a valid scenario, as the dict its YAML holds.

    Distractors are drawn from the other shapes, those sharing faces with
    the target twice as often.

    Args:
        layout: how the containers stand, one of :data:`LAYOUTS`.
        shapes: the scenario's own shape libraries (file names beside it), already
            in ``library``.

    Raises:
        ScenarioError: no valid layout was found in ``attempts`` tries.
    """
    if objects < 1:
        raise ScenarioError("a scenario needs at least one object, the target")
    if target not in library:
        raise ScenarioError(f"unknown target shape {target!r}")
    if layout not in LAYOUTS:
        raise ScenarioError(f"unknown layout {layout!r}: one of {', '.join(LAYOUTS)}")
    target_faces = {
        (f.colour, round(f.width, 3), round(f.height, 3)) for f in library[target].faces
    }
    others = sorted(n for n in library if n != target)
    weights = np.array(
        [
            2.0
            if target_faces
            & {(f.colour, round(f.width, 3), round(f.height, 3)) for f in library[n].faces}
            else 1.0
            for n in others
        ]
    )
    for _ in range(attempts):
        raw = {
            "name": name,
            "seed": int(rng.integers(2**31)),
            "aoi": list(aoi),
            "robot": [
                round(float(rng.uniform(0.5, 1.0)), 3),
                round(float(rng.uniform(0.5, aoi[1] - 0.5)), 3),
                0.0,
            ],
            "target": target,
            "objects": [],
            "obstacles": LAYOUTS[layout](rng, aoi),
        }
        if shapes:
            raw["shapes"] = list(shapes)
        drawn = [target] + [
            others[i] for i in rng.choice(len(others), size=objects - 1, p=weights / weights.sum())
        ]
        placed = True
        taken = [
            obstacle_footprint(o["size"], Pose2D(*o["pose"]), CLEARANCE) for o in raw["obstacles"]
        ]
        start = np.array(raw["robot"][:2])
        for shape in drawn:
            for _ in range(200):
                pose = Pose2D(
                    round(float(rng.uniform(0.4, aoi[0] - 0.4)), 3),
                    round(float(rng.uniform(0.4, aoi[1] - 0.4)), 3),
                    round(
                        float(rng.choice([0.0, 0.5, 1.0, 1.5]) * np.pi + rng.uniform(-0.3, 0.3)), 3
                    ),
                )
                rect = object_footprint(library, shape, pose)
                if (
                    rect.min() < 0.1
                    or (rect[:, 0] > aoi[0] - 0.1).any()
                    or (rect[:, 1] > aoi[1] - 0.1).any()
                    or point_rectangle_distance(start, rect) < 1.2
                    or any(rectangles_overlap(rect, other) for other in taken)
                ):
                    continue
                raw["objects"].append({"shape": shape, "pose": list(pose)})
                taken.append(object_footprint(library, shape, pose, CLEARANCE))
                break
            else:
                placed = False
                break
        if (
            placed
            and _reachable(raw, library, robot)
            and not undiscernible_from(check_scenario(raw, library, robot), library, robot)
        ):
            return raw
    raise ScenarioError(f"no valid layout with {objects} objects in {attempts} attempts")
