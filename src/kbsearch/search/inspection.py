"""Inspection points: where to look next, by weighting view cones over the voxel map.

Candidates are drawn uniformly over the reachable floor (free or unknown),
each with a heading. A candidate's weight sums its view cone: each voxel
that is occupied or unknown counts positively, a voxel inside an object the
KB already holds counts negatively (do not look again at what is found),
and seeing a target face whole (the best disambiguating face, or a face
seen in part) counts a great deal. Rays stop at the first occupied voxel.
N points, kept apart by a minimum separation, are chosen one at a time,
the best first; a target face counts only for the first point that sees
it, so five points do not queue for one face while another goes unseen.
The very first set, before anything is known, is drawn at random over the
AoI, as in the paper.

Given the belief over the target's place (:class:`TargetPlaces`), a cone
weighs instead what it would settle: the probability on the unseen floor
it sees below the target's top, and, for each target face it sees whole,
the weight of the candidate the face tells apart (for a face seen in part,
the chance that its object is the target). Exploring and telling apart are then
weighed in one unit, the probability that the look locates the target. As with
a face, a floor cell counts only for the first point chosen that sees it: each
point's weight is the chance that it locates the target where the points
before it did not, so a round's chances add up to no more than the belief
holds, and the tours order points by chances that are probabilities.

A look that was to see a target face whole and did not (the mission keeps such
looks) no longer counts: views within the minimum separation of it do not tell
that face.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose, Pose2D
from kbsearch.grid import distances, reachable_cells, to_cell, with_way_out
from kbsearch.mapping import OCCUPIED, UNKNOWN, VoxelMap
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import Shape, boxes_near, inside_boxes, posed_boxes
from kbsearch.tolerances import SEEN_AS_TOKEN_M
from kbsearch.visibility import clear_views, sees_whole_from

#: m the robot's centre keeps from what the map holds, beyond its radius, where views are
#: drawn (a little more than navigation's margin)
VIEW_MARGIN_M = 0.05


@dataclass(frozen=True)
class InspectionSettings:
    candidates: int = 500
    count: int = 5
    min_separation: float = 1.0  # m
    unknown_weight: float = 1.0
    occupied_weight: float = 1.0
    known_object_weight: float = -2.0
    disambiguating_weight: float = 60.0
    yaw_samples: int = 9
    pitch_samples: int = 5
    range_step: float = 0.2  # m
    clearance: float = 0.7  # m kept between a candidate and anything occupied
    structure_height: float = 0.9  # m: occupied columns taller than this are not objects


@dataclass(frozen=True)
class TargetPlaces:
    """The belief over the target's place, as inspection weighs views by it."""

    density: np.ndarray  # (nx, ny) probability of the target's centre in each map cell
    top: float  # the target's height (m): a view settles the floor it sees below it
    #: the chance that seeing each target face whole locates the target (aligned with
    #: the targets)
    face_weights: tuple[float, ...] = ()


@dataclass(frozen=True)
class InspectionPoint:
    pose: Pose2D
    weight: float
    #: the (4, 3) corners of each target face it sees whole, in the map as it was
    faces: tuple[np.ndarray, ...] = ()

    @property
    def telling(self) -> bool:
        """Whether it sees a target face whole: look there first."""
        return bool(self.faces)


def cone_rays(
    spec: RobotSpec, settings: InspectionSettings, resolution: float = np.inf
) -> tuple[np.ndarray, np.ndarray]:
    """Unit directions (R, 3) of a view cone facing +x, and the ranges (D,) sampled on them:
    ``settings.range_step`` apart, or a whole fraction of it no more than a voxel
    (``resolution``), so that a ray does not step over a wall one voxel thick into the
    unknown behind it (:func:`weigh_all` weighs the samples ``range_step`` apart)."""
    aspect = spec.width / spec.height_px
    half_v = np.radians(spec.fov_vertical_deg) / 2
    half_h = np.arctan(np.tan(half_v) * aspect)
    yaws = np.linspace(-half_h, half_h, settings.yaw_samples)
    pitches = np.linspace(-half_v, half_v, settings.pitch_samples)
    y, p = np.meshgrid(yaws, pitches)
    rays = np.stack([np.cos(p) * np.cos(y), np.cos(p) * np.sin(y), np.sin(p)], axis=-1)
    step = settings.range_step / max(1, int(np.ceil(settings.range_step / resolution - 1e-9)))
    ranges = np.arange(spec.min_range, spec.max_range + 1e-9, step)
    return rays.reshape(-1, 3), ranges


def cone_points(pose: Pose2D, rays, ranges, camera_height: float) -> np.ndarray:
    """(R, D, 3) world points of the view cone at ``pose``."""
    return _cones_points([pose], rays, ranges, camera_height)[0]


def _cones_points(poses, rays, ranges, camera_height: float) -> np.ndarray:
    """(N, R, D, 3) world points of the view cones at ``poses``."""

    def turned(yaw: float) -> np.ndarray:
        c, s = np.cos(yaw), np.sin(yaw)
        return rays @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]]).T

    directions = np.stack([turned(p.yaw) for p in poses])
    eyes = np.array([[p.x, p.y, camera_height] for p in poses])
    return eyes[:, None, None, :] + directions[:, :, None, :] * ranges[None, None, :, None]


def object_boxes(objects: list[tuple[Shape, Pose]]) -> tuple:
    """The boxes of the objects the KB holds, grown by 5 cm, for :func:`weigh_all`."""
    return posed_boxes(objects, grow=0.05)


def _cone_samples(poses, voxels: VoxelMap, rays, ranges, spec: RobotSpec, settings):
    """The view cones' sample points (N, R, D, 3) ``settings.range_step`` apart, their
    voxels' states, which are occupied, and which each cone sees.

    A ray ends at its first occupied voxel, and nothing outside the mapped AoI is seen.
    Visibility is tested at every voxel a ray crosses (``ranges`` are no more than a
    voxel apart); the samples returned are the cone's own, ``range_step`` apart. The
    cones go a few dozen at a time, whose samples stay in the processor's cache.
    """
    every = max(1, round(settings.range_step / (ranges[1] - ranges[0]))) if len(ranges) > 1 else 1

    def some(cones):
        points = _cones_points(cones, rays, ranges, spec.camera_height)
        states, inside = voxels.state_and_inside(points.reshape(-1, 3))
        states, inside = states.reshape(points.shape[:3]), inside.reshape(points.shape[:3])
        occupied = states == OCCUPIED
        blocked = np.cumsum(occupied, axis=2)
        visible = ((blocked == 0) | ((blocked == 1) & occupied)) & inside
        return tuple(a[:, :, ::every] for a in (points, states, occupied, visible))

    parts = [some(poses[i : i + 32]) for i in range(0, len(poses), 32)]
    return tuple(np.concatenate(a) for a in zip(*parts, strict=True))


@dataclass(frozen=True)
class FloorSeen:
    """The floor cells each view cone sees below the target's top, each once: the
    pairs (view, cell), with the probability of the target's place in the cell."""

    views: int
    view: np.ndarray  # (M,) the cone of each pair
    cell: np.ndarray  # (M,) its cell, flat
    mass: np.ndarray  # (M,) the probability in the cell

    def gains(self, covered: np.ndarray | None = None) -> np.ndarray:
        """(views,) the probability each cone sees, less the cells ``covered`` (a flat
        bool over the map's cells) that a view chosen already sees."""
        mass = self.mass if covered is None else np.where(covered[self.cell], 0.0, self.mass)
        return np.bincount(self.view, weights=mass, minlength=self.views)

    def cells_of(self, view: int) -> np.ndarray:
        """The cells cone ``view`` sees."""
        return self.cell[self.view == view]


def floor_seen(
    poses: list[Pose2D], voxels: VoxelMap, rays, ranges, spec: RobotSpec, settings, places
) -> FloorSeen:
    """The floor below the target's top that each view cone sees (:class:`FloorSeen`)."""
    points, _, _, visible = _cone_samples(poses, voxels, rays, ranges, spec, settings)
    low = visible & (points[..., 2] < places.top)
    nx, ny = places.density.shape
    view = np.nonzero(low)[0]
    cells = np.floor(points[low][:, :2] / voxels.resolution).astype(np.int64)
    pairs = np.sort(view * (nx * ny) + (cells[:, 0] * ny + cells[:, 1]))
    first = np.ones(len(pairs), bool)  # np.unique's answer, several times faster here
    first[1:] = pairs[1:] != pairs[:-1]
    pairs = pairs[first]
    view, cell = pairs // (nx * ny), pairs % (nx * ny)
    return FloorSeen(len(poses), view, cell, places.density.ravel()[cell])


def weigh_all(
    poses: list[Pose2D],
    voxels: VoxelMap,
    boxes,
    rays,
    ranges,
    spec: RobotSpec,
    settings: InspectionSettings,
    structure: np.ndarray | None = None,
) -> np.ndarray:
    """(N,) the weight of each candidate's view cone by the voxels it sees, without the
    target faces it sees (by the belief over the target's place: :func:`floor_seen`).

    Args:
        boxes: the :func:`object_boxes` of the objects the KB holds.
        structure: (nx, ny) columns of walls and containers, whose voxels weigh nothing.
    """
    points, states, occupied, visible = _cone_samples(poses, voxels, rays, ranges, spec, settings)
    flat = points.reshape(-1, 3)

    def count(seen):
        return seen.sum(axis=(1, 2)).astype(float)

    weight = settings.unknown_weight * count(visible & (states == UNKNOWN))
    if structure is not None:  # occupied columns taller than any shape are walls, containers
        ix = np.clip((flat[:, 0] / voxels.resolution).astype(int), 0, structure.shape[0] - 1)
        iy = np.clip((flat[:, 1] / voxels.resolution).astype(int), 0, structure.shape[1] - 1)
        candidate = ~structure[ix, iy].reshape(points.shape[:3])
    else:
        candidate = True
    weight += settings.occupied_weight * count(visible & occupied & candidate)
    if boxes:  # only the boxes each cone can reach, and only at the points it sees
        for n, pose in enumerate(poses):
            eye = np.array([pose.x, pose.y, spec.camera_height])
            near = boxes_near(boxes, eye, float(ranges[-1]))
            inside = inside_boxes(points[n][visible[n]], near)
            weight[n] += settings.known_object_weight * float(inside.sum())
    return weight


def _seen_whole(xy: np.ndarray, yaws, corners, spec: RobotSpec, occupied, resolution: float):
    """Which of the poses (floor points ``xy``, headings ``yaws``) see the target face
    whole, with nothing between: their indices."""
    whole = np.flatnonzero(sees_whole_from(xy, yaws, corners, spec))
    return whole[clear_views(xy[whole], corners, spec, occupied, resolution)]


def _beside_failed(xy: np.ndarray, corners: np.ndarray, failed, near: float) -> np.ndarray:
    """(N,) whether each floor point lies within ``near`` of a failed look at this face
    (one whose faces have a centre within ``SEEN_AS_TOKEN_M`` of its centre)."""
    centre = corners.mean(axis=0)
    spots = [
        (pose.x, pose.y)
        for pose, faces in failed
        if any(np.linalg.norm(f.mean(axis=0) - centre) <= SEEN_AS_TOKEN_M for f in faces)
    ]
    if not spots or not len(xy):
        return np.zeros(len(xy), bool)
    gaps = np.linalg.norm(xy[:, None, :] - np.array(spots)[None], axis=2)
    return (gaps < near).any(axis=1)


def _viewpoints(
    rng, corners: np.ndarray, reach, voxels: VoxelMap, spec: RobotSpec, occupied, draws: int = 300
) -> np.ndarray:
    """(M, 2) floor points from where the face with these corners is seen whole.

    ``draws`` points are drawn 1.4 to 3.6 m in front of it, within 60 degrees of its
    normal, wherever the robot fits (the few poses that see a face whole may lie close
    to a wall); those that are reachable, see it whole and have a clear view are kept.
    """
    centre = corners.mean(axis=0)
    normal = np.cross(corners[1] - corners[0], corners[3] - corners[0])
    heading = np.arctan2(normal[1], normal[0]) + rng.uniform(-1.05, 1.05, draws)
    distance = rng.uniform(1.4, 3.6, draws)
    xy = centre[:2] + distance[:, None] * np.stack([np.cos(heading), np.sin(heading)], 1)
    cell = np.floor(xy / voxels.resolution).astype(int)
    inside = ((cell >= 0) & (cell < reach.shape)).all(axis=1)
    ok = np.zeros(draws, bool)
    ok[inside] = reach[tuple(cell[inside].T)]
    xy = xy[ok]
    facing = [float(np.arctan2(centre[1] - y, centre[0] - x)) for x, y in xy]
    return xy[_seen_whole(xy, np.array(facing), corners, spec, occupied, voxels.resolution)]


def _seeable(rng, targets, reach, voxels: VoxelMap, spec: RobotSpec, occupied):
    """For each target, its first alternative that some viewpoint sees whole (else its
    first), and that face's viewpoints."""
    faces, views = [], []
    for target in targets:
        alternatives = [
            np.asarray(a, float) for a in ([target] if np.ndim(target) == 2 else target)
        ]
        seen = (
            (face, view)
            for face in alternatives
            for view in [_viewpoints(rng, face, reach, voxels, spec, occupied)]
            if len(view)
        )
        face, view = next(seen, (alternatives[0], np.empty((0, 2))))
        faces.append(face)
        views.append(view)
    return faces, views


def inspection_points(
    rng: np.random.Generator,
    voxels: VoxelMap,
    robot: Pose2D,
    objects: list[tuple[Shape, Pose]] = (),
    targets=(),
    first: bool = False,
    spec: RobotSpec = DEFAULT_ROBOT,
    settings: InspectionSettings = InspectionSettings(),
    places: TargetPlaces | None = None,
    failed=(),
) -> list[InspectionPoint]:
    """Choose the next inspection points.

    Args:
        objects: the objects the KB holds (in any scene), to look away from.
        targets: faces to see whole, each the (4, 3) world corners of one face, or a
            sequence of them, alternatives, the best first (of which the first that
            can be seen counts): the disambiguating faces of each target candidate,
            and faces seen in part.
        first: draw the points at random over the AoI, as before anything is known.
        places: weigh views by the belief over the target's place (module docstring).
        failed: looks that were to see target faces whole and did not, each the pose
            and the faces' corners: a view within ``settings.min_separation`` of one
            does not count as seeing its faces.
    """
    reach = _reach(voxels.navigation_grid(spec.radius + VIEW_MARGIN_M), robot, voxels.resolution)
    # Views of the open AoI keep clear of what is occupied: faces are seen whole only
    # from some way off.
    clear = reach & voxels.navigation_grid(settings.clearance, travelled=False)
    cells = np.argwhere(clear if clear.sum() >= 20 else reach)
    if len(cells) == 0:
        return []
    occupied = voxels.states() == OCCUPIED
    faces, views = _seeable(rng, targets, reach, voxels, spec, occupied)
    picks = cells[rng.integers(len(cells), size=settings.candidates)]
    jitter = rng.uniform(-0.5, 0.5, size=picks.shape) * voxels.resolution
    xy = (picks + 0.5) * voxels.resolution + jitter  # the cells' centres, jittered
    yaws = rng.uniform(-np.pi, np.pi, size=len(xy))
    if faces:  # half the candidates look at a target face from in front of it
        aim = rng.random(len(xy)) < 0.5
        which = rng.integers(len(faces), size=len(xy))
        for k in np.unique(which[aim]):
            mine = np.flatnonzero(aim & (which == k))
            if len(views[k]):
                xy[mine] = views[k][rng.integers(len(views[k]), size=len(mine))]
        centres = np.array([f.mean(axis=0) for f in faces])[which]
        yaws = np.where(aim, np.arctan2(centres[:, 1] - xy[:, 1], centres[:, 0] - xy[:, 0]), yaws)
    candidates = [Pose2D(float(x), float(y), float(t)) for (x, y), t in zip(xy, yaws, strict=True)]
    floor = None
    if first:
        weights = rng.random(len(candidates))
        tells = [frozenset()] * len(candidates)
    else:
        rays, ranges = cone_rays(spec, settings, voxels.resolution)
        if places is not None:
            floor = floor_seen(candidates, voxels, rays, ranges, spec, settings, places)
            weights = floor.gains()
        else:
            top = int(np.ceil(settings.structure_height / voxels.resolution))
            structure = occupied[:, :, top:].any(axis=2)
            boxes = object_boxes(objects)
            weights = weigh_all(candidates, voxels, boxes, rays, ranges, spec, settings, structure)
        telling: list[set[int]] = [set() for _ in candidates]
        for k, corners in enumerate(faces):
            seen = _seen_whole(xy, yaws, corners, spec, occupied, voxels.resolution)
            for i in seen[~_beside_failed(xy[seen], corners, failed, settings.min_separation)]:
                telling[i].add(k)
        tells = [frozenset(t) for t in telling]
    if places is None:
        bonus = [settings.disambiguating_weight * 100.0] * len(faces)
    else:
        bonus = list(places.face_weights)
    travel = None
    if any(tells):
        start = to_cell(robot.x, robot.y, voxels.resolution)
        cells_of = np.array([to_cell(p.x, p.y, voxels.resolution) for p in candidates])
        cells_of = np.clip(cells_of, 0, np.array(reach.shape) - 1)
        travel = distances(reach, start)[tuple(cells_of.T)]
    return _choose(candidates, weights, tells, faces, bonus, settings, travel, floor)


def walled_in(points: list[InspectionPoint], here: Pose2D, near: float = 0.5) -> bool:
    """Whether no inspection point lies more than ``near`` metres from the robot: the
    floor it can reach has room for none away from where it stands. What the bumper felt
    may wall it in: a variant that drew its points on the floor seen looked from one
    place for 330 rounds in search22 seed 0."""
    return all(np.hypot(p.pose.x - here.x, p.pose.y - here.y) <= near for p in points)


def shut_out_by_felt(
    voxels: VoxelMap, here: Pose2D, spec: RobotSpec = DEFAULT_ROBOT, least: float = 1.0
) -> bool:
    """Whether what the bumper felt cuts the robot off more than ``least`` m^2 of floor
    it could reach without it, beyond the felt marks' own margins: a bump in a narrow gap
    marks the gap, and the mark stays (a robot was shut in one room so, for good)."""
    if not voxels.felt.any():
        return False
    margin = spec.radius + VIEW_MARGIN_M
    grids = {felt: voxels.navigation_grid(margin, felt=felt) for felt in (True, False)}
    reach = {felt: _reach(grid, here, voxels.resolution) for felt, grid in grids.items()}
    marks = grids[False] & ~grids[True]
    cut = int((reach[False] & ~reach[True] & ~marks).sum())
    return cut * voxels.resolution**2 > least


def _reach(grid: np.ndarray, here: Pose2D, resolution: float) -> np.ndarray:
    """(nx, ny) bool: the cells of ``grid`` the robot at ``here`` reaches, out of a
    margin it stands in; none when no free cell is near."""
    start = to_cell(here.x, here.y, resolution)
    joined = with_way_out(grid, start)
    return np.zeros_like(grid) if joined is None else reachable_cells(joined, start)


def _choose(
    candidates, weights, tells, faces, bonus, settings: InspectionSettings, travel=None, floor=None
):
    """The ``settings.count`` best candidates, kept apart, chosen one at a time; each
    holds the corners of the ``faces`` it tells (``tells`` and ``bonus`` index them).

    A target face counts (its ``bonus``) only for the first point chosen that sees it
    whole: a second look at a face adds nothing a first did not, so the bonus goes to the
    faces no point chosen yet tells. Its bonus is the same from every view that tells it,
    so where ``travel`` gives each candidate's path length from the robot, a point chosen
    for the faces it tells is the nearest of the candidates that tell them all. So with
    the floor: where ``floor`` (:class:`FloorSeen`) gives the candidates' weights, a cell
    counts only for the first point chosen that sees it, and each point's weight is the
    chance that it locates the target where the points before it did not.
    """
    told: set[int] = set()
    covered = None if floor is None else np.zeros(floor.cell.max(initial=0) + 1, bool)
    chosen: list[InspectionPoint] = []

    def apart(p: Pose2D) -> bool:
        return all(
            np.hypot(p.x - q.pose.x, p.y - q.pose.y) >= settings.min_separation for q in chosen
        )

    while len(chosen) < settings.count:
        gain = np.array(
            [w + sum(bonus[k] for k in t - told) for w, t in zip(weights, tells, strict=True)]
        )
        best = next((i for i in np.argsort(-gain) if apart(candidates[i])), None)
        if best is None:
            break
        new = tells[best] - told
        if new and travel is not None:
            best = min(
                (i for i, t in enumerate(tells) if new <= t and apart(candidates[i])),
                key=lambda i: (travel[i], -gain[i]),
            )
        seen = tuple(faces[k] for k in sorted(tells[best]))
        chosen.append(InspectionPoint(candidates[best], float(gain[best]), seen))
        told |= tells[best]
        if floor is not None:
            covered[floor.cells_of(best)] = True
            weights = floor.gains(covered)
    return chosen
