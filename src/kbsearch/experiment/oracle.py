"""The oracle: how fast an all-knowing robot would find the target.

It knows the world. It drives the shortest free path from the start to the
nearest pose from which the target is told apart from every distractor in
the scenario, and makes one capture there. A pose tells the target apart
when the target faces it sees whole include, for every distractor's shape,
a face (colour and size) that shape lacks. Turning is not counted, so the time is
a lower bound on what any strategy can reach.
"""

import heapq
from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.inspection import clear_view, sees_whole
from kbsearch.mapping.voxels import dilate
from kbsearch.navigation import GRID_STEPS, cell_centre, to_cell
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import Scenario, object_footprint, obstacle_footprint
from kbsearch.world.spec import DEFAULT_ROBOT, RobotSpec


@dataclass(frozen=True)
class OracleView:
    time_s: float  # drive plus one capture's dwell
    distance_m: float
    pose: Pose2D
    faces: tuple[str, ...]  # the target faces seen whole from there


def _kinds(faces) -> set[tuple[str, float, float]]:
    """What an observation tells of faces: colour and size (width and height unordered)."""
    return {(f.colour, *sorted((round(f.width, 2), round(f.height, 2)))) for f in faces}


def _tells_apart(seen, distractors) -> bool:
    kinds = _kinds(seen)
    return all(kinds - _kinds(shape.faces) for shape in distractors)


def _occupancy(scenario: Scenario, library: ShapeLibrary, resolution: float, top: float):
    """(nx, ny, nz) voxels of the true containers and objects, leaving out the target."""
    nx, ny = (int(np.ceil(v / resolution)) for v in scenario.aoi)
    nz = int(np.ceil(top / resolution))
    centres = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij"), -1) + 0.5
    centres = centres * resolution
    occupied = np.zeros((nx, ny, nz), bool)
    boxes = [(obstacle_footprint(o.size, o.pose), o.size[2]) for o in scenario.obstacles]
    target = scenario.target_object()
    boxes += [
        (object_footprint(library, o.shape, o.pose), float(library[o.shape].bounds()[1][2]))
        for o in scenario.objects
        if o is not target
    ]
    for corners, height in boxes:
        inside = np.ones((nx, ny), bool)
        for i in range(4):
            p, q = corners[i], corners[(i + 1) % 4]
            edge = q - p
            inside &= edge[0] * (centres[..., 1] - p[1]) - edge[1] * (centres[..., 0] - p[0]) >= 0
        occupied[inside, : int(np.ceil(height / resolution))] = True
    return occupied


def _distances(free: np.ndarray, start) -> np.ndarray:
    """Shortest 8-connected path lengths (cells) from ``start`` over ``free`` (Dijkstra)."""
    dist = np.full(free.shape, np.inf)
    dist[start] = 0.0
    queue = [(0.0, start)]
    while queue:
        d, (x, y) = heapq.heappop(queue)
        if d > dist[x, y]:
            continue
        for dx, dy, step in GRID_STEPS:
            a, b = x + dx, y + dy
            if 0 <= a < free.shape[0] and 0 <= b < free.shape[1] and free[a, b]:
                if d + step < dist[a, b]:
                    dist[a, b] = d + step
                    heapq.heappush(queue, (d + step, (a, b)))
    return dist


def oracle_view(
    scenario: Scenario,
    library: ShapeLibrary,
    spec: RobotSpec = DEFAULT_ROBOT,
    resolution: float = 0.1,
) -> OracleView | None:
    """The oracle's view of the target, or None when no reachable pose tells it apart."""
    occupied = _occupancy(scenario, library, resolution, 2.0)
    blocked = occupied[:, :, 1:].any(axis=2)
    blocked[[0, -1], :] = blocked[:, [0, -1]] = True  # the walls
    free = ~dilate(blocked, spec.radius / resolution)
    start = to_cell(scenario.robot_start.x, scenario.robot_start.y, resolution)
    free[start] = True
    dist = _distances(free, start)
    target = scenario.target_object()
    faces = library[target.shape].faces
    distractors = [library[o.shape] for o in scenario.objects if o.shape != target.shape]
    corners = [pose_from_2d(target.pose).apply(f.corners()) for f in faces]
    for cell in np.argwhere(np.isfinite(dist))[np.argsort(dist[np.isfinite(dist)])]:
        x, y = cell_centre(cell, resolution)
        for aim in [(target.pose.x, target.pose.y)] + [c.mean(axis=0) for c in corners]:
            pose = Pose2D(x, y, float(np.arctan2(aim[1] - y, aim[0] - x)))
            seen = [
                f
                for f, c in zip(faces, corners, strict=True)
                if sees_whole(pose, c, spec) and clear_view(pose, c, spec, occupied, resolution)
            ]
            if seen and _tells_apart(seen, distractors):
                metres = float(dist[tuple(cell)]) * resolution
                return OracleView(
                    metres / spec.speed + spec.dwell, metres, pose, tuple(f.iri for f in seen)
                )
    return None
