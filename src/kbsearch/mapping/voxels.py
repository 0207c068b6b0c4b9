"""A voxel map of what the camera has seen: unknown, free or occupied.

The grid covers the AoI from the floor to 2 m, 0.1 m voxels by default.
Each frame is integrated by casting rays from the camera (vectorised, no
Python loop over pixels): voxels along a ray up to its end are free, the
voxel at its end is occupied, and nothing beyond the camera's range is
touched. A ray with no depth is taken as free to the range limit, but it is
counted apart: it may have met something nearer than the camera's least
range, so it does not show the space free to the KB. A ray with no depth that
would have met the floor within the range did meet something nearer than the
least range: it marks the voxel at that least range occupied (the farthest
the thing can be) and nothing free. A voxel is occupied once hit more often
than a third of the times a ray has passed through it.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose2D, ramps
from kbsearch.grid import dilate
from kbsearch.robot import RGBDFrame

UNKNOWN, FREE, OCCUPIED = 0, 1, 2


@dataclass(frozen=True)
class MapCounts:
    unknown: int
    free: int
    occupied: int


class VoxelMap:
    """Occupancy over a box of the world: x in [0, width], y in [0, depth], z in [0, top]."""

    def __init__(
        self,
        aoi: tuple[float, float],
        resolution: float = 0.1,
        top: float = 2.0,
        pixel_step: int = 4,
        min_range: float = 0.5,
        max_range: float = 4.5,
    ):
        self.resolution, self.top, self.aoi = resolution, top, (float(aoi[0]), float(aoi[1]))
        self.shape = (
            int(np.ceil(aoi[0] / resolution)),
            int(np.ceil(aoi[1] / resolution)),
            int(np.ceil(top / resolution)),
        )
        self.hits = np.zeros(self.shape, np.uint16)
        self.passes = np.zeros(self.shape, np.uint16)  # by rays that returned a depth
        self.blind = np.zeros(self.shape, np.uint16)  # by rays that returned none
        self.felt = np.zeros(self.shape, bool)  # what the bumper felt, below the camera's view
        self.travelled = np.zeros(self.shape[:2], bool)  # floor the robot's centre crossed
        self.pixel_step, self.min_range, self.max_range = pixel_step, min_range, max_range
        self._read: dict[str, np.ndarray] = {}  # what was read of the map since it changed
        self._stamp = np.zeros(self.hits.size, np.int32)  # scratch of _add, one per voxel

    # ---- integration -----------------------------------------------------------------

    def integrate(self, frame: RGBDFrame) -> None:
        """Cast the frame's rays (every ``pixel_step``-th pixel) into the map."""
        k, step = frame.intrinsics, self.pixel_step
        vs, us = np.mgrid[step // 2 : k.height : step, step // 2 : k.width : step]
        z = frame.depth[vs, us].astype(np.float64)
        hit = np.isfinite(z) & (z > 0)
        rays = np.stack(
            [(us + 0.5 - k.cx) / k.fx, (vs + 0.5 - k.cy) / k.fy, np.ones(us.shape)], axis=-1
        ).reshape(-1, 3)
        hit, z = hit.ravel(), z.ravel()
        length = np.where(hit, z, self.max_range / np.linalg.norm(rays, axis=1))
        rotation = frame.camera.matrix()[:3, :3]
        origin = frame.camera.position
        directions = rays @ rotation.T  # world direction per unit of camera z
        # the camera z at which each ray meets the floor (inf if it never does): with no
        # depth there although the floor lies in the range, something nearer blocked it
        down = directions[:, 2] < -1e-9
        floor = np.where(down, -origin[2] / np.where(down, directions[:, 2], -1.0), np.inf)
        near = ~hit & (floor > self.min_range + 0.05) & (floor < self.max_range - 0.15)
        self._add(self.hits, (origin + directions[near] * self.min_range).T)
        # A ray with no depth saw nothing up to the range only where nothing was too near
        # to measure: in an image column whose floor-bound rays were blocked so, the rays
        # above are blocked too (a wall the robot faces), and see nothing beyond it.
        blocked = near.reshape(us.shape).any(axis=0)
        near_column = np.broadcast_to(blocked, us.shape).ravel()
        ends = origin + directions * length[:, None]
        # Free space: samples every 0.75 voxel from the camera to a voxel before the end.
        travel = length * np.linalg.norm(directions, axis=1)
        n = int(np.ceil(travel.max() / (0.75 * self.resolution))) if len(travel) else 0
        if n:
            t = ((np.arange(n) + 0.5) / n).astype(np.float32)
            start = origin.astype(np.float32)
            span = (directions * length[:, None]).astype(np.float32).T.copy()  # by coordinate
            steps = _steps_before(travel, t, self.resolution)
            # only the samples counted, each (ray, step) the point it would be of all of them
            for counts, counted in ((self.passes, hit), (self.blind, ~(hit | near | near_column))):
                rays_counted = np.flatnonzero(counted)
                ray = np.repeat(rays_counted, steps[rays_counted])
                step = ramps(steps[rays_counted])
                at = t[step]
                self._add(counts, [span[c][ray] * at + start[c] for c in range(3)])
        self._add(self.hits, ends[hit].T)
        self._read.clear()

    def _add(self, counts: np.ndarray, points) -> None:
        """Count each voxel that ``points`` (their x, y and z rows) fall in once (one count
        per voxel per frame)."""
        scale = 1.0 / self.resolution
        px, py, pz = points  # by coordinate: a test along the short axis of (N, 3) is slow
        x, y, z = ((p * scale).astype(np.int32) for p in (px, py, pz))
        nx, ny, nz = self.shape
        inside = (px >= 0) & (py >= 0) & (pz >= 0) & (x < nx) & (y < ny) & (z < nz)
        flat = ((x * ny + y) * nz + z)[inside]
        # Each voxel once: of the points in one voxel, the one whose number is written
        # last (no pass over the whole map, as a mask of it would take).
        order = np.arange(len(flat), dtype=np.int32)
        self._stamp[flat] = order
        once = flat[self._stamp[flat] == order]
        view = counts.reshape(-1)
        bumped = view[once].astype(np.uint32) + 1
        view[once] = np.minimum(bumped, np.iinfo(np.uint16).max).astype(np.uint16)

    def mark_obstacle(self, x: float, y: float, radius: float = 0.12, top: float = 0.4) -> None:
        """Mark a low column at (x, y) occupied: what a bumper felt, below the camera's
        view. It stays occupied, whatever rays pass, until :meth:`forget_felt`."""
        r = self.resolution
        xs = np.arange(x - radius, x + radius + 1e-9, r / 2)
        ys = np.arange(y - radius, y + radius + 1e-9, r / 2)
        zs = np.arange(0.1 + r / 2, top, r / 2)
        grid = np.stack(np.meshgrid(xs, ys, zs, indexing="ij"), axis=-1).reshape(-1, 3)
        grid = grid[np.hypot(grid[:, 0] - x, grid[:, 1] - y) <= radius]
        index = (grid / self.resolution).astype(np.int32)
        index = index[self._inside(index)]
        self.felt[tuple(index.T)] = True
        self._read.clear()

    def mark_travelled(self, start: Pose2D, end: Pose2D) -> None:
        """Mark the floor the robot's centre crossed driving straight from ``start`` to
        ``end``: its footprint fitted there, whatever the map's margins now say."""
        r = self.resolution
        n = max(1, int(np.ceil(np.hypot(end.x - start.x, end.y - start.y) / (r / 2))))
        t = np.linspace(0.0, 1.0, n + 1)
        xy = np.stack([start.x + (end.x - start.x) * t, start.y + (end.y - start.y) * t], 1)
        cells = np.floor(xy / r).astype(int)
        # 4-connected, as the flood fills and A* are: a diagonal step takes the side cell
        # whose centre lies nearer the line, too
        sides = np.stack(
            [
                np.stack([cells[:-1, 0], cells[1:, 1]], axis=1),
                np.stack([cells[1:, 0], cells[:-1, 1]], axis=1),
            ]
        )
        direction = np.array([end.x - start.x, end.y - start.y])
        offset = (sides + 0.5) * r - np.array([start.x, start.y])
        off_line = np.abs(offset @ np.array([-direction[1], direction[0]]))
        cells = np.concatenate([cells, sides[np.argmin(off_line, axis=0), np.arange(len(xy) - 1)]])
        cells = cells[((cells >= 0) & (cells < self.shape[:2])).all(axis=1)]
        self.travelled[tuple(cells.T)] = True
        self._read.clear()

    def forget_felt(self) -> int:
        """Forget what the bumper felt (it may wall the robot in); return the voxels freed."""
        count = int(self.felt.sum())
        self.felt[:] = False
        self._read.clear()
        return count

    # ---- reading the map -------------------------------------------------------------

    def _kept(self, name: str, read) -> np.ndarray:
        """``read()``, kept read-only until the map changes (an inspection round reads the
        map thousands of times)."""
        if name not in self._read:
            self._read[name] = read()
            self._read[name].flags.writeable = False
        return self._read[name]

    def states(self) -> np.ndarray:
        """(nx, ny, nz) of UNKNOWN, FREE and OCCUPIED (read-only)."""

        def read():
            state = np.full(self.shape, UNKNOWN, np.uint8)
            state[(self.passes > 0) | (self.blind > 0)] = FREE
            state[self._occupied()] = OCCUPIED
            return state

        return self._kept("states", read)

    def _occupied(self) -> np.ndarray:
        return self._kept("occupied", lambda: self._seen_occupied() | self.felt)

    def _seen_occupied(self) -> np.ndarray:
        """What the camera's rays found occupied, without what the bumper felt."""
        return self._kept("seen occupied", lambda: _held(self.hits, self.passes, self.blind))

    def counts(self) -> MapCounts:
        s = self.states()
        return MapCounts(
            int((s == UNKNOWN).sum()), int((s == FREE).sum()), int((s == OCCUPIED).sum())
        )

    def occupied_centres(self) -> np.ndarray:
        """World centres (N, 3) of the occupied voxels (read-only): the occluders of the
        KB's and the planner's z-buffers."""
        return self._kept("occupied_centres", lambda: self.voxel_centres(self._occupied()))

    def voxel_centres(self, mask: np.ndarray) -> np.ndarray:
        """World centres (N, 3) of the voxels where ``mask`` is true, in the map's order."""
        # np.argwhere's indices, from the flat ones: twice as fast on a warehouse's map
        index = np.stack(np.unravel_index(np.flatnonzero(mask), mask.shape), axis=1)
        return (index + 0.5) * self.resolution

    def contains(self, points: np.ndarray) -> np.ndarray:
        """(N,) bool: whether each (N, 3) point lies inside the mapped box."""
        return self._inside(self._index(points))

    def _index(self, points: np.ndarray) -> np.ndarray:
        return np.floor(np.asarray(points) / self.resolution).astype(np.int64)

    def _inside(self, index: np.ndarray) -> np.ndarray:
        x, y, z = index.T.copy()  # by coordinate: a test along the short axis is slow
        nx, ny, nz = self.shape
        return (x >= 0) & (y >= 0) & (z >= 0) & (x < nx) & (y < ny) & (z < nz)

    def free_share(self, boxes, rotation: np.ndarray, position: np.ndarray) -> float:
        """The share of the voxels wholly inside the posed boxes that the map holds free.

        Args:
            boxes: (centre, half-extents) of boxes in a body frame; the body is posed by
                ``rotation`` (3, 3), a turn about z, and ``position`` (3,).

        Only rays that returned a depth beyond a voxel show it free here: a ray with no
        depth may have met something nearer than the camera's least range. A voxel that
        straddles a box's side is left out: rays that end on the side pass through its
        outer part, so it may be free though the box is there. 0.0 when no voxel lies
        wholly inside.
        """
        seen_free = self._kept("seen_free", lambda: (self.passes > 0) & ~self._occupied())
        r = self.resolution
        margin = np.array([r / np.sqrt(2), r / np.sqrt(2), r / 2])  # a voxel turned about z
        states = []
        for centre, half in boxes:
            inner = np.asarray(half) - margin
            if (inner < 0).any():
                continue
            reach = np.abs(rotation) @ np.asarray(half)
            middle = position + rotation @ np.asarray(centre)
            lo = np.floor((middle - reach) / r).astype(int)
            hi = np.floor((middle + reach) / r).astype(int)
            axes = [np.arange(a, b + 1) for a, b in zip(lo, hi, strict=True)]
            index = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
            local = ((index + 0.5) * r - middle) @ rotation
            index = index[(np.abs(local) <= inner).all(axis=1)]
            index = index[self._inside(index)]
            states.append(seen_free[tuple(index.T)])
        states = np.concatenate(states) if states else np.array([], bool)
        return float(np.mean(states)) if len(states) else 0.0

    def state_at(self, points: np.ndarray) -> np.ndarray:
        """The state of the voxel of each (N, 3) point; UNKNOWN outside the map."""
        return self._at(self.states(), points, np.uint8(UNKNOWN))

    def state_and_inside(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`state_at` and :meth:`contains` of the (N, 3) points at once."""
        index = self._index(points)
        inside = self._inside(index)
        nx, ny, nz = self.shape
        flat = np.where(inside, (index[:, 0] * ny + index[:, 1]) * nz + index[:, 2], 0)
        return np.where(inside, self.states().ravel()[flat], np.uint8(UNKNOWN)), inside

    def passes_at(self, points: np.ndarray) -> np.ndarray:
        """How many frames' rays that returned a depth passed through the voxel of each
        (N, 3) point, occupied or not; 0 outside the map."""
        return self._at(self.passes, points, np.int64(0))

    def _at(self, grid: np.ndarray, points: np.ndarray, outside) -> np.ndarray:
        """``grid``'s value at the voxel of each (N, 3) point; ``outside`` (whose type the
        answer takes) outside the map."""
        index = self._index(points)
        inside = self._inside(index)
        out = np.full(len(index), outside)
        out[inside] = grid[tuple(index[inside].T)]
        return out

    def navigation_grid(
        self,
        robot_radius: float = 0.18,
        robot_height: float = 0.45,
        floor: float = 0.05,
        travelled: bool = True,
        felt: bool = True,
        cells: tuple[tuple[int, int], tuple[int, int]] | None = None,
    ) -> np.ndarray:
        """(nx, ny) bool: True where the robot's centre may go (without ``felt``, as if
        the bumper had felt nothing).

        A column is blocked when a voxel between ``floor`` and ``robot_height``
        is occupied; blocked cells, and the AoI's edge, which is a wall, grow by the
        robot's radius. Unknown floor counts as passable (the planner is optimistic;
        moves are checked). With ``travelled``, so does the floor the robot's centre has
        crossed: a gap it drove through, which the grown cells of its sides may close on
        a grid of 10 cm cells (search18 seed 0 shut the robot out of the target's room),
        except near what the bumper felt (a bump on a strip crossed would wedge it).
        Read-only, kept until the map changes (a round asks for it several times).

        Given ``cells``, ``((x0, x1), (y0, y1))``, only the grid's ``[x0:x1, y0:y1]``,
        made from the map around it and not kept: a check of a few cells need not make
        the whole grid.
        """
        args = (robot_radius, robot_height, floor, travelled, felt)
        if cells is not None:
            return self._navigation(*args, cells)
        key = f"navigation {robot_radius!r} {robot_height!r} {floor!r} {travelled} {felt}"
        whole = ((0, self.shape[0]), (0, self.shape[1]))
        return self._kept(key, lambda: self._navigation(*args, whole))

    def _navigation(self, robot_radius, robot_height, floor, travelled, felt, cells):
        (x0, x1), (y0, y1) = cells
        grow = robot_radius / self.resolution
        reach = int(np.ceil(grow))  # the columns the grown cells reach from those cells
        ax, ay = max(0, x0 - reach), max(0, y0 - reach)
        around = np.s_[ax : min(self.shape[0], x1 + reach), ay : min(self.shape[1], y1 + reach)]
        own = np.s_[x0 - ax : x1 - ax, y0 - ay : y1 - ay]
        layers = self._layers(robot_height, floor)
        blocked = self._obstacles(around, layers, felt)
        free = ~dilate(blocked, grow)[own]
        x = (np.arange(x0, x1) + 0.5) * self.resolution
        y = (np.arange(y0, y1) + 0.5) * self.resolution
        free[(x < robot_radius) | (x > self.aoi[0] - robot_radius), :] = False
        free[:, (y < robot_radius) | (y > self.aoi[1] - robot_radius)] = False
        if travelled:
            crossed = self.travelled[x0:x1, y0:y1]
            if felt:  # unless the bumper has felt something there since
                bumped = self.felt[around][:, :, layers].any(axis=2)
                crossed = crossed & ~dilate(bumped, grow)[own]
            free |= crossed
        return free

    def obstacles(
        self, robot_height: float = 0.45, floor: float = 0.05, felt: bool = True
    ) -> np.ndarray:
        """(nx, ny) bool: columns with an occupied voxel between ``floor`` and
        ``robot_height``, where the robot's body cannot be (without ``felt``, as the
        camera found them)."""
        layers = self._layers(robot_height, floor)
        return self._kept(
            f"obstacles {robot_height!r} {floor!r} {felt}",
            lambda: self._obstacles(np.s_[:, :], layers, felt),
        )

    def _obstacles(self, columns, layers: slice, felt: bool) -> np.ndarray:
        """The obstacles of :meth:`obstacles` in the map's ``columns`` (a 2D slice)."""
        occupied = _held(*(a[columns][:, :, layers] for a in (self.hits, self.passes, self.blind)))
        if felt:
            occupied |= self.felt[columns][:, :, layers]
        return occupied.any(axis=2)

    def _layers(self, robot_height: float, floor: float) -> slice:
        """The voxel layers between ``floor`` and ``robot_height``."""
        lo = max(1, int(np.ceil(floor / self.resolution)))  # the floor itself lands in layer 0
        return slice(lo, int(np.ceil(robot_height / self.resolution)))

    def known_floor(self) -> np.ndarray:
        """(nx, ny) bool: columns whose lowest voxel layer above the floor has been seen."""
        return (self.passes[:, :, 1] > 0) | (self.blind[:, :, 1] > 0)


def _held(hits: np.ndarray, passes: np.ndarray, blind: np.ndarray) -> np.ndarray:
    """Where the rays' counts hold a voxel occupied (hit, and ``3 hits >= passes + blind``)."""
    return (hits > 0) & (3 * hits >= passes + blind)


def _steps_before(travel: np.ndarray, t: np.ndarray, resolution: float) -> np.ndarray:
    """(R,) for each ray, how many of the sample fractions ``t`` (increasing) lie a voxel
    or more before its end: the count of ``travel * t < travel - resolution``, found by a
    search and checked at its edge in the same arithmetic (the products grow with t)."""
    wide = t.astype(np.float64)
    limit = travel - resolution
    with np.errstate(divide="ignore", invalid="ignore"):
        guess = np.searchsorted(wide, limit / travel).clip(0, len(t))
    while True:  # the quotient's rounding may put the guess a step off
        back = (guess > 0) & ~(travel * wide[np.maximum(guess - 1, 0)] < limit)
        on = (guess < len(t)) & (travel * wide[np.minimum(guess, len(t) - 1)] < limit)
        if not (back.any() or on.any()):
            return guess
        guess = guess - back + (on & ~back)
