"""What the true world allows: the oracle's lower bound, and whether a target can be found.

Both know the world. The *oracle* drives the shortest free path from the
start to the nearest pose from which the target is told apart from every
distractor in the scenario, and makes one capture there. A pose tells the
target apart when the target faces it sees whole include, for every
distractor's shape, a face (colour and size) that shape lacks. Where no one
pose does (s8 and scale12: each view sees one face of the target, and no
one face tells it from every distractor), the oracle takes the shortest
tour of two captures whose faces together do. Turning is not counted, so its
time is a lower bound on what any strategy can reach (a strategy could need
three views where the oracle finds none with two: then it gives no time).

The KB does not know which distractors a scenario holds: it must tell the
target from every shape of the library. A target is *discernible* when, for
every other shape, some face of the target that the shape lacks can be
seen whole from some reachable pose. Where it is not (a telling face
against a container, say), no strategy can ever be sure of the target.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.grid import cell_centre, dilate, distances, to_cell
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.visibility import clear_view, sees_whole_from
from kbsearch.world.scenario import Scenario, object_footprint, obstacle_footprint

CLEARANCE = 0.05  # m kept between the robot and anything, as the mission's navigation does
SIGHT_MARGIN = 0.1  # m kept between a line of sight and anything it passes
VIEWS_AT_ONCE = 64  # cells whose views are tested together (the nearest are often enough)


@dataclass(frozen=True)
class OracleView:
    time_s: float  # drive plus each capture's dwell
    distance_m: float
    pose: Pose2D  # the last capture's
    faces: tuple[str, ...]  # the target faces seen whole, from every capture
    via: Pose2D | None = None  # the first of two captures, when one does not tell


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


def _free(scenario: Scenario, library: ShapeLibrary, spec: RobotSpec, resolution):
    """The true occupancy, and where the robot's centre may go."""
    occupied = _occupancy(scenario, library, resolution, 2.0)
    blocked = occupied[:, :, 1:].any(axis=2)
    blocked[[0, -1], :] = blocked[:, [0, -1]] = True  # the walls
    free = ~dilate(blocked, (spec.radius + CLEARANCE) / resolution)
    free[to_cell(scenario.robot_start.x, scenario.robot_start.y, resolution)] = True
    return occupied, free


def _reachable_poses(scenario: Scenario, library: ShapeLibrary, spec: RobotSpec, resolution):
    """The true occupancy, and every reachable cell with its path length (m), nearest first."""
    occupied, free = _free(scenario, library, spec, resolution)
    start = to_cell(scenario.robot_start.x, scenario.robot_start.y, resolution)
    dist = distances(free, start)
    cells = np.argwhere(np.isfinite(dist))
    metres = dist[tuple(cells.T)] * resolution
    order = np.argsort(metres, kind="stable")
    return occupied, cells[order], metres[order]


def _views(scenario: Scenario, library: ShapeLibrary, spec: RobotSpec, resolution: float):
    """Yield (metres, pose, faces seen whole) of the target from each reachable pose, the
    nearest first; each cell is tried facing the target and each of its faces."""
    occupied, cells, metres = _reachable_poses(scenario, library, spec, resolution)
    # A view that grazes a container's edge is not one a real map allows: sight lines
    # keep a voxel clear of everything.
    occupied = np.stack(
        [dilate(occupied[:, :, k], SIGHT_MARGIN / resolution) for k in range(occupied.shape[2])],
        axis=2,
    )
    target = scenario.target_object()
    faces = library[target.shape].faces
    corners = [pose_from_2d(target.pose).apply(f.corners()) for f in faces]
    aims = [np.array([target.pose.x, target.pose.y])] + [c.mean(axis=0)[:2] for c in corners]
    for first in range(0, len(cells), VIEWS_AT_ONCE):
        poses = [
            Pose2D(x, y, float(np.arctan2(aim[1] - y, aim[0] - x)))
            for x, y in (cell_centre(c, resolution) for c in cells[first : first + VIEWS_AT_ONCE])
            for aim in aims
        ]
        xy = np.array([[p.x, p.y] for p in poses])
        yaws = np.array([p.yaw for p in poses])
        whole = np.column_stack([sees_whole_from(xy, yaws, c, spec) for c in corners])
        for k, pose in enumerate(poses):
            seen = tuple(
                f
                for f, c, w in zip(faces, corners, whole[k], strict=True)
                if w and clear_view(pose, c, spec, occupied, resolution)
            )
            if seen:
                yield float(metres[first + k // len(aims)]), pose, seen


def oracle_view(
    scenario: Scenario,
    library: ShapeLibrary,
    spec: RobotSpec = DEFAULT_ROBOT,
    resolution: float = 0.1,
) -> OracleView | None:
    """The oracle's view of the target, or None when no reachable pose tells it apart."""
    target = scenario.target_object()
    distractors = [library[o.shape] for o in scenario.objects if o.shape != target.shape]
    views: dict[frozenset, list] = {}  # the faces seen (IRIs) -> (metres, pose), nearest first
    for metres, pose, seen in _views(scenario, library, spec, resolution):
        if _tells_apart(seen, distractors):
            return OracleView(
                metres / spec.speed + spec.dwell, metres, pose, tuple(f.iri for f in seen)
            )
        views.setdefault(frozenset(f.iri for f in seen), []).append((metres, pose))
    faces = {f.iri: f for f in library[target.shape].faces}

    def tells(iris) -> bool:
        return _tells_apart([faces[i] for i in iris], distractors)

    return _two_views(scenario, library, spec, resolution, views, tells)


def _two_views(scenario, library, spec, resolution, views, tells, nearest: int = 12):
    """The shortest tour of two captures whose faces together tell the target apart: the
    first at one of the ``nearest`` poses of each kind of view, the second anywhere."""
    _, free = _free(scenario, library, spec, resolution)
    best = None
    for first_seen, firsts in views.items():
        partners = [s for s in views if tells(first_seen | s)]
        if not partners:
            continue
        for metres, pose in firsts[:nearest]:
            onward = distances(free, to_cell(pose.x, pose.y, resolution)) * resolution
            for seen in partners:
                for _, second in views[seen]:
                    total = metres + onward[to_cell(second.x, second.y, resolution)]
                    if best is None or total < best[0]:
                        best = (total, pose, second, first_seen | seen)
    if best is None:
        return None
    total, via, pose, seen = float(best[0]), *best[1:]
    return OracleView(
        total / spec.speed + 2 * spec.dwell, float(total), pose, tuple(sorted(seen)), via
    )


def undiscernible_from(
    scenario: Scenario,
    library: ShapeLibrary,
    spec: RobotSpec = DEFAULT_ROBOT,
    resolution: float = 0.1,
) -> list[str]:
    """The library's shapes that no reachable view tells the target apart from."""
    target = scenario.target_object().shape
    left = {name: shape for name, shape in library.items() if name != target}
    for _, _, seen in _views(scenario, library, spec, resolution):
        left = {n: s for n, s in left.items() if not _tells_apart(seen, [s])}
        if not left:
            break
    return sorted(left)
