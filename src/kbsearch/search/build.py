"""Build the search problem from the belief's scenes and the map.

Edges are grid paths between the waypoints, each checked against every
distinct object of the scenes with FCL (the robot's footprint swept along
it); where an object of some scene closes an edge, waypoints beside it may
open another way. Tokens come from a z-buffer over each group of scenes
that agree on the objects in view. Collisions and view cones are computed
once an object, as the scenes share most of theirs.
"""

import logging
from dataclasses import dataclass, replace

import numpy as np

from kbsearch.collision import ShapeCollider
from kbsearch.geometry import Pose, Pose2D, matrix_to_quaternion, pose_from_2d
from kbsearch.grid import path_length, plan_path
from kbsearch.robot import DEFAULT_ROBOT, Intrinsics, RobotSpec
from kbsearch.search.problem import Edge, Scene, SearchProblem, Token
from kbsearch.shapes import Shape, ShapeLibrary
from kbsearch.tolerances import SAME_TOKEN_FACE_M
from kbsearch.visibility import OccluderView, in_range, in_sight, in_view_cone, predicted_faces

_log = logging.getLogger(__name__)


def _camera_facing(at: Pose2D, point: np.ndarray, height: float) -> Pose:
    eye = np.array([at.x, at.y, height])
    forward = point - eye
    forward[2] = 0.0
    forward /= max(np.linalg.norm(forward), 1e-9)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    down = np.cross(forward, right)
    return Pose(eye, matrix_to_quaternion(np.column_stack([right, down, forward])))


def _turn(start: float, end: float) -> float:
    return float(abs(np.arctan2(np.sin(end - start), np.cos(end - start))))


def _travel_seconds(
    start: Pose2D, path: list[Pose2D], spec: RobotSpec, facing: bool, arriving: bool
) -> float:
    """The time to drive ``path`` from ``start``: its length and its turns, from ``start``'s
    yaw where the robot ``facing`` it sets off (the robot's pose, or a point it looked
    from), and to the last pose's yaw where it is ``arriving`` at a point to look from."""
    turns, heading, here = 0.0, start.yaw if facing else None, start
    for p in path:
        if np.hypot(p.x - here.x, p.y - here.y) > 1e-6:
            new = float(np.arctan2(p.y - here.y, p.x - here.x))
            turns += 0.0 if heading is None else _turn(heading, new)
            heading = new
        here = p
    if arriving and heading is not None:
        turns += _turn(heading, path[-1].yaw)
    return path_length(start, path) / spec.speed + turns / spec.turn_rate


def build_search_problem(
    name: str,
    robot: Pose2D,
    points: list[Pose2D],
    scenes: list[Scene],
    library: ShapeLibrary,
    collider: ShapeCollider,
    grid: np.ndarray,
    resolution: float,
    intrinsics: Intrinsics,
    spec: RobotSpec = DEFAULT_ROBOT,
    max_tokens: int = 24,
    occluders: np.ndarray | None = None,
    first: tuple[int, ...] = (),
    max_connecting: int = 4,
    target: str | None = None,
    chances: tuple[float, ...] = (),
) -> SearchProblem:
    """Build the contingent problem over ``scenes`` for visiting ``points``.

    Args:
        target: the target's shape: the places where scenes hold it are the problem's
            candidates (none without it).
        occluders: (N, 3) centres of the map's occupied voxels, which hide faces
            from a waypoint whatever the scene.
        first: indices into ``points`` of those to visit before the others.
        chances: for each of ``points``, the chance that a look there locates the
            target; tours then keep the expected time to locate it least.
        max_connecting: waypoints added beside objects that close an edge in some
            scene, so that another way may be open there.
    """
    waypoints = [robot, *points]
    n_scenes = max(1, len(scenes))
    objects, members = _distinct_objects(scenes, library)

    def edge(i: int, j: int) -> tuple[tuple[Pose2D, ...], frozenset[int], set[int]] | None:
        """The grid path from waypoint i to j, the scenes it is open in, and the objects
        that close it."""
        path = plan_path(grid, waypoints[i], waypoints[j], resolution)
        if path is None:
            return None
        if not scenes:
            return tuple(path), frozenset(range(n_scenes)), set()
        samples = np.array(_samples(waypoints[i], path))
        closing = {
            o
            for o, obj in enumerate(objects)
            if _blocks(collider, obj, waypoints[i], samples, spec)
        }
        open_in = frozenset(k for k, held in enumerate(members) if not closing & set(held))
        return tuple(path), open_in, closing

    found = {
        (i, j): edge(i, j) for i in range(len(waypoints)) for j in range(i + 1, len(waypoints))
    }
    # Where an object of some scene closes a way, waypoints around it may open another.
    closing = set().union(*(e[2] for e in found.values() if e is not None))
    connecting = _around(
        [objects[o] for o in sorted(closing)], waypoints, grid, resolution, spec, max_connecting
    )
    if connecting:
        old = len(waypoints)
        waypoints += connecting
        found |= {(i, j): edge(i, j) for j in range(old, len(waypoints)) for i in range(j)}
    goals = range(1, len(points) + 1)  # the inspection points: the robot turns to their yaws

    def seconds(i: int, path: list[Pose2D], j: int) -> float:
        """From i to j, as in the PDDL: the robot sets off from its own yaw or a point's
        (a connecting waypoint's is none), and turns to j's if j is a point."""
        return round(_travel_seconds(waypoints[i], path, spec, i == 0 or i in goals, j in goals), 2)

    edges = []
    for (i, j), e in sorted(found.items()):
        if e is not None and e[1]:
            path, open_in, _ = e
            back = [*path[-2::-1], waypoints[i]]
            edges.append(
                Edge(
                    f"e{len(edges)}",
                    (i, j),
                    path,
                    seconds(i, list(path), j),
                    seconds(j, back, i),
                    open_in,
                )
            )
    keep = [k for k in goals if all(_reachable(edges, k, s) for s in range(n_scenes))]
    dropped = tuple(k for k in goals if k not in keep)
    for k in dropped:
        _log.info(
            "inspection point %d at (%.2f, %.2f) is unreachable in some scene: dropped",
            k,
            waypoints[k].x,
            waypoints[k].y,
        )
    tokens = _tokens(waypoints, objects, members, intrinsics, spec, max_tokens, occluders)
    problem = SearchProblem(
        name,
        tuple(waypoints),
        tuple(edges),
        tokens,
        n_scenes,
        dropped,
        connecting=tuple(range(len(points) + 1, len(waypoints))),
        first=tuple(i + 1 for i in first if i + 1 in keep),
        candidates=_candidates(objects, members, target),
        chances=(0.0, *chances, *[0.0] * len(connecting)) if chances else (),
    )
    return _merged(problem)


def _candidates(objects, members, target: str | None) -> tuple[frozenset[int], ...]:
    """For each place where some scenes hold the target, those scenes; none where every
    scene holds it at one place (it is located) or there are fewer than two scenes."""
    holding: dict[tuple, set[int]] = {}
    for k, held in enumerate(members):
        for o in held:
            if objects[o].shape.name == target:
                holding.setdefault(objects[o].place, set()).add(k)
    if len(members) < 2 or any(len(h) == len(members) for h in holding.values()):
        return ()
    return tuple(frozenset(holding[place]) for place in sorted(holding))


def _around(objects, waypoints, grid, resolution: float, spec: RobotSpec, most: int):
    """Up to ``most`` floor points beside the objects, where the robot fits and no
    waypoint is near: a way round an object that closes an edge in some scene."""
    out: list[Pose2D] = []
    for o in objects:
        reach = _radius(o.shape) + spec.radius + 0.2
        x, y = o.pose.position[:2]
        for angle in np.arange(4) * np.pi / 2 + np.pi / 4:
            if len(out) >= most:
                return out
            p = Pose2D(float(x + reach * np.cos(angle)), float(y + reach * np.sin(angle)), 0.0)
            cell = (int(p.x / resolution), int(p.y / resolution))
            inside = 0 <= cell[0] < grid.shape[0] and 0 <= cell[1] < grid.shape[1]
            if (
                inside
                and grid[cell]
                and all(np.hypot(p.x - w.x, p.y - w.y) > 0.6 for w in [*waypoints, *out])
            ):
                out.append(p)
    return out


def _merged(problem: SearchProblem) -> SearchProblem:
    """The problem over classes of scenes that every edge and token treats alike: the
    planner cannot tell them apart, and a oneof over hundreds of scenes makes the compiled
    problem quadratic in them."""
    signature: dict[tuple, list[int]] = {}
    for k in range(problem.scenes):
        key = (
            tuple(k in e.open_in for e in problem.edges)
            + tuple(k in t.seen_in for t in problem.tokens)
            + tuple(k in c for c in problem.candidates)
        )
        signature.setdefault(key, []).append(k)
    classes = tuple(tuple(c) for c in signature.values())
    of = {k: c for c, members in enumerate(classes) for k in members}

    def remap(scenes: frozenset[int]) -> frozenset[int]:
        return frozenset(of[k] for k in scenes)

    return replace(
        problem,
        edges=tuple(replace(e, open_in=remap(e.open_in)) for e in problem.edges),
        tokens=tuple(replace(t, seen_in=remap(t.seen_in)) for t in problem.tokens),
        candidates=tuple(remap(c) for c in problem.candidates),
        scenes=len(classes),
        classes=classes,
    )


@dataclass(frozen=True)
class _Object:
    """One object that one or more scenes hold: the same shape at the same pose."""

    shape: Shape
    pose: Pose
    place: tuple  # shape, position to 0.1 m and yaw to 0.1 rad: "the same object" to a token


def _distinct_objects(scenes: list[Scene], library: ShapeLibrary):
    """The distinct objects of the scenes (scenes share most of theirs), and for each scene
    the indices of its own: collisions and view cones are then computed once an object."""
    index: dict[tuple, int] = {}
    objects, members = [], []
    for scene in scenes:
        held = []
        for name, at in scene:
            key = (name, round(at.x, 4), round(at.y, 4), round(at.yaw % (2 * np.pi), 4))
            if key not in index:
                index[key] = len(objects)
                objects.append(_Object(library[name], pose_from_2d(at), _place(name, at)))
            held.append(index[key])
        members.append(held)
    return objects, members


def _place(name: str, at: Pose2D) -> tuple:
    """The shape, its position to 0.1 m and its yaw to 0.1 rad (a full turn is 0)."""
    tenths = round(float(at.yaw % (2 * np.pi)) * 10) % round(20 * np.pi)
    return (name, round(at.x, 1), round(at.y, 1), tenths)


def _radius(shape: Shape) -> float:
    """The radius of the floor disc about the shape's origin that holds its footprint."""
    lo, hi = shape.bounds()
    return float(np.hypot(*np.maximum(np.abs(lo), np.abs(hi))[:2]))


def _blocks(
    collider: ShapeCollider, o: _Object, start: Pose2D, samples: np.ndarray, spec: RobotSpec
) -> bool:
    """Whether the robot's footprint, swept from ``start`` through ``samples`` (N, 2, in
    the path's order), hits the object (FCL, on the samples near enough to touch it).

    A robot that stands in the object's footprint at ``start`` (pressed against it, or the
    object's pose a few cm off) may leave it: the way out, the first samples as long as
    each is farther from the object than the one before, does not count."""
    reach = _radius(o.shape) + spec.radius + 0.05
    centre = o.pose.position[:2]
    off = np.linalg.norm(samples - centre, axis=1)
    near = off <= reach
    if not near.any():
        return False

    def hits(point) -> bool:
        return collider.disc_collides(o.shape.iri, o.pose, point, spec.radius)

    first = 0
    if hits(np.array([start.x, start.y])):
        away = np.diff(np.concatenate([[np.hypot(start.x - centre[0], start.y - centre[1])], off]))
        first = int(np.argmin(away > 0)) if (away <= 0).any() else len(samples)
    return any(hits(point) for point in samples[first:][near[first:]])


def _samples(start: Pose2D, path: list[Pose2D], step: float = 0.1) -> list[np.ndarray]:
    points, here = [], np.array([start.x, start.y])
    for p in path:
        there = np.array([p.x, p.y])
        n = max(1, int(np.ceil(np.linalg.norm(there - here) / step)))
        points += [here + (there - here) * t for t in np.linspace(0, 1, n + 1)[1:]]
        here = there
    return points


def _reachable(edges: list[Edge], target: int, scene: int) -> bool:
    reached, frontier = {0}, [0]
    while frontier:
        here = frontier.pop()
        for e in edges:
            if scene in e.open_in and here in e.ends:
                other = e.ends[1] if e.ends[0] == here else e.ends[0]
                if other not in reached:
                    reached.add(other)
                    frontier.append(other)
    return target in reached


def _tokens(
    waypoints, objects, members, intrinsics, spec, max_tokens, occluders=None
) -> tuple[Token, ...]:
    n = len(members)
    if n < 2:
        return ()
    holding: dict[tuple, set] = {}
    for k, held in enumerate(members):
        for o in held:
            holding.setdefault(objects[o].place, set()).add(k)
    # Faces of objects that some scenes hold and others do not.
    uncertain = {}
    for o in objects:
        if len(holding[o.place]) < n:
            for face in o.shape.faces:
                corners = o.pose.apply(face.corners())
                key = (face.colour, tuple(np.round(corners.mean(axis=0), 1)))
                uncertain[key] = (face.colour, corners, face.iri)
    # Which objects have a face of that colour there (the others cannot show it).
    placed = [
        [(face.colour, o.pose.apply(face.corners()).mean(axis=0)) for face in o.shape.faces]
        for o in objects
    ]
    showing: dict[tuple, set] = {}

    def shows(key) -> set:
        if key not in showing:
            colour, corners, _ = uncertain[key]
            centre = corners.mean(axis=0)
            showing[key] = {
                o
                for o, faces in enumerate(placed)
                if any(_same_face(c, at, colour, centre) for c, at in faces)
            }
        return showing[key]

    listed = list(uncertain)
    posed = np.stack([uncertain[key][1] for key in listed]) if listed else np.empty((0, 4, 3))
    found: dict[tuple, set] = {}
    for w, at in enumerate(waypoints):
        eye = np.array([at.x, at.y, spec.camera_height])
        for i in np.flatnonzero(in_range(eye, posed)):
            key = listed[i]
            colour, corners, _ = uncertain[key]
            centre = corners.mean(axis=0)
            camera = _camera_facing(at, centre, spec.camera_height)
            if not in_sight(camera, intrinsics, corners):
                continue  # no scene can show it from here
            near = _occluders_near(occluders, camera.position, spec.max_range)
            if near is not None and len(near):  # shared by the groups below
                near = OccluderView(camera, intrinsics, near)
            in_cone = [
                in_view_cone(camera, intrinsics, o.shape, o.pose, spec.max_range) for o in objects
            ]
            # Scenes that agree on the objects in view predict the same faces: one
            # z-buffer serves them all.
            predicted: dict[tuple, bool] = {}
            seen_in = set()
            for k, held in enumerate(members):
                group = tuple(sorted(o for o in held if in_cone[o]))
                if group not in predicted:
                    shapes = [(objects[o].shape, objects[o].pose) for o in group]
                    predicted[group] = bool(shows(key) & set(group)) and _predicts(
                        camera, intrinsics, shapes, near, colour, centre
                    )
                if predicted[group]:
                    seen_in.add(k)
            if 0 < len(seen_in) < n:
                found.setdefault((w, frozenset(seen_in)), set()).add(key)
    ranked = sorted(found.items(), key=lambda kv: (abs(len(kv[0][1]) - n / 2), kv[0][0]))
    tokens = []
    for (w, seen_in), keys in ranked[:max_tokens]:
        colour, corners, face = uncertain[sorted(keys)[0]]
        tokens.append(Token(f"t{len(tokens)}", w, colour, corners.mean(axis=0), seen_in, face))
    return tuple(tokens)


def _face_at(face, pose: Pose, colour: str, centre: np.ndarray) -> bool:
    """Whether ``face`` posed at ``pose`` is a face of ``colour`` centred at ``centre``."""
    return _same_face(face.colour, pose.apply(face.corners()).mean(axis=0), colour, centre)


def _same_face(colour: str, at: np.ndarray, other: str, centre: np.ndarray) -> bool:
    """Whether a face of ``colour`` centred ``at`` is the face of ``other`` at ``centre``."""
    return colour == other and np.linalg.norm(at - centre) < SAME_TOKEN_FACE_M


def _occluders_near(occluders, eye: np.ndarray, reach: float):
    """The occluding voxel centres within ``reach`` of the camera (the others hide nothing)."""
    if occluders is None or not len(occluders):
        return occluders
    return occluders[np.linalg.norm(occluders - eye, axis=1) <= reach]


def _predicts(camera, intrinsics, shapes, occluders, colour: str, centre: np.ndarray) -> bool:
    """Whether the camera must see a face of ``colour`` at ``centre`` among ``shapes``."""
    return any(
        _face_at(shapes[i][0].faces[j], shapes[i][1], colour, centre)
        for i, j in predicted_faces(camera, intrinsics, shapes, occluders)
    )
