"""The 2D grid: A* paths with shortcuts, path lengths from one cell to all, flood fill
and dilation.

Grids are (nx, ny) bool arrays, True where the robot's centre may go, with
cells of ``resolution`` metres from the world origin. The one home of grid
searches: navigation, inspection points, the oracle and the scenario
generator all use these.
"""

import functools
import heapq
import itertools

import numpy as np
from scipy import ndimage, sparse
from scipy.sparse import csgraph

from kbsearch.geometry import Pose2D, ramps

GRID_STEPS = [
    (1, 0, 1.0),
    (-1, 0, 1.0),
    (0, 1, 1.0),
    (0, -1, 1.0),
    (1, 1, 2**0.5),
    (1, -1, 2**0.5),
    (-1, 1, 2**0.5),
    (-1, -1, 2**0.5),
]


def to_cell(x: float, y: float, resolution: float) -> tuple[int, int]:
    return int(x / resolution), int(y / resolution)


def cell_centre(cell, resolution: float) -> tuple[float, float]:
    return (cell[0] + 0.5) * resolution, (cell[1] + 0.5) * resolution


def nearest_free(grid: np.ndarray, cell, max_radius: int = 6):
    """The free cell nearest to ``cell`` (itself if free), or None within ``max_radius``."""
    x, y = cell
    if 0 <= x < grid.shape[0] and 0 <= y < grid.shape[1] and grid[x, y]:
        return cell
    for r in range(1, max_radius + 1):
        best = None
        for dx in range(-r, r + 1):
            for dy in range(-r, r + 1):
                a, b = x + dx, y + dy
                if 0 <= a < grid.shape[0] and 0 <= b < grid.shape[1] and grid[a, b]:
                    d = dx * dx + dy * dy
                    if best is None or d < best[0]:
                        best = (d, (a, b))
        if best:
            return best[1]
    return None


def line_free(grid: np.ndarray, a, b) -> bool:
    """Whether every cell on the straight line between two cells is free."""
    n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) * 2 + 1
    xs = np.rint(np.linspace(a[0], b[0], n)).astype(int)
    ys = np.rint(np.linspace(a[1], b[1], n)).astype(int)
    return bool(grid[xs, ys].all())


def lines_free(grid: np.ndarray, a, ends: np.ndarray) -> np.ndarray:
    """(K,) :func:`line_free` from cell ``a`` to each of the (K, 2) cells ``ends``, at once:
    the same cells on each line, as ``np.linspace`` places them (its arithmetic for one
    coordinate: k times the step, plus the start, the last point the end itself)."""
    a = np.asarray(a, np.int64)
    ends = np.asarray(ends, np.int64).reshape(-1, 2)
    n = np.abs(ends - a).max(axis=1) * 2 + 1
    line = np.repeat(np.arange(len(ends)), n)
    k = ramps(n).astype(np.float64)
    first = np.cumsum(n) - n
    cells = []
    for c in (0, 1):
        step = (ends[:, c] - a[c]).astype(np.float64) / np.maximum(n - 1, 1)
        at = np.where(step[line] == 0, float(a[c]), k * step[line] + float(a[c]))
        at[first + n - 1] = ends[:, c]
        cells.append(np.rint(at).astype(int))
    blocked = ~grid[cells[0], cells[1]]
    return np.add.reduceat(blocked, first) == 0


def with_way_out(grid: np.ndarray, start, passable: np.ndarray | None = None):
    """A copy of ``grid`` where the robot's cell ``start`` is free and, when it stands
    inside an obstacle's margin (it got there, so it fits), joined to the nearest free
    cell: along the fewest cells of ``passable`` (where nothing stands, such as the map
    with no margin), else by a straight line (4-connected, as A* cuts no corners); None
    when there is no free cell near. A free cell in an island of at most
    ``ISLAND_CELLS`` is joined to the rest along ``passable`` cells only."""
    free = grid.copy()
    if grid[start]:
        island = _island(grid, start) if passable is not None else None
        if island is not None:
            rest = grid.copy()
            rest[tuple(np.array(island).T)] = False
            for cell in _way_through(rest, start, passable) or ():
                free[cell] = True
        return free
    way = _way_through(grid, start, passable) if passable is not None else None
    if way is not None:
        for cell in way:
            free[cell] = True
        return free
    out = nearest_free(grid, start)
    if out is None:
        return None
    n = int(max(abs(out[0] - start[0]), abs(out[1] - start[1]))) + 1
    last = start
    for t in np.linspace(0.0, 1.0, n + 1):
        a = int(round(start[0] + t * (out[0] - start[0])))
        b = int(round(start[1] + t * (out[1] - start[1])))
        free[a, b] = free[last[0], b] = True  # 4-connected: A* cuts no corners
        last = (a, b)
    return free


#: cells: a free component this small around the robot is a gap that the margin's
#: rounding leaves where it stands (it got there, so it fits), not a place to move in
ISLAND_CELLS = 8


def _island(grid: np.ndarray, start, most: int = ISLAND_CELLS):
    """The free cells 4-connected to ``start`` when they are at most ``most``, else None."""
    seen, queue = {start}, [start]
    for x, y in queue:
        for nxt in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            inside = 0 <= nxt[0] < grid.shape[0] and 0 <= nxt[1] < grid.shape[1]
            if inside and nxt not in seen and grid[nxt]:
                seen.add(nxt)
                queue.append(nxt)
                if len(seen) > most:
                    return None
    return queue


def _way_through(grid: np.ndarray, start, passable: np.ndarray, most: int = 400):
    """The cells from ``start`` to the nearest free cell of ``grid`` through ``passable``
    ones (breadth first, 4-connected), or None past ``most`` cells."""
    came = {start: None}
    queue = [start]
    for cell in queue:
        if grid[cell]:
            way = []
            while cell is not None:
                way.append(cell)
                cell = came[cell]
            return way
        if len(queue) > most:
            return None
        x, y = cell
        for nxt in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            inside = 0 <= nxt[0] < grid.shape[0] and 0 <= nxt[1] < grid.shape[1]
            if inside and nxt not in came and passable[nxt]:
                came[nxt] = cell
                queue.append(nxt)
    return None


def plan_path(
    grid: np.ndarray,
    start: Pose2D,
    goal: Pose2D,
    resolution: float = 0.1,
    passable: np.ndarray | None = None,
) -> list[Pose2D] | None:
    """Return waypoints from ``start`` to ``goal``, each facing the next and the last at
    ``goal``'s yaw, or None.

    The start cell may be blocked (the robot stands near an obstacle): the way out
    goes through ``passable`` cells when given (see :func:`with_way_out`). The goal is
    moved to the nearest free cell.
    """
    s = to_cell(start.x, start.y, resolution)
    g = nearest_free(grid, to_cell(goal.x, goal.y, resolution))
    if g is None or not (0 <= s[0] < grid.shape[0] and 0 <= s[1] < grid.shape[1]):
        return None
    free = with_way_out(grid, s, passable)
    if free is None:
        return None
    # What A* would give, where no search is needed: no path out of the start's part of
    # the grid (A* cuts no corner, so its parts are 4-connected), and the straight line
    # whenever it is free (whatever cells A* went by, the shortcuts keep only the ends).
    labels, _ = ndimage.label(free)
    if labels[s] != labels[g]:
        return None
    cells = [s] if s == g else [s, g] if line_free(free, s, g) else _astar(free, s, g)
    kept = [cells[0]]
    i = 0
    while i < len(cells) - 1:  # to the farthest cell the line reaches, else the next
        j, top = i + 1, len(cells) - 1
        while top > i + 1:
            low = max(i + 2, top - 31)  # lines to 32 cells at a time, the farthest first
            free_to = np.flatnonzero(lines_free(free, cells[i], cells[low : top + 1]))
            if len(free_to):
                j = low + int(free_to[-1])
                break
            top = low - 1
        kept.append(cells[j])
        i = j
    path = [Pose2D(*cell_centre(c, resolution), 0.0) for c in kept[1:]]
    # Not to the centre of a cell beside the robot's, on the way out of a margin: the hop
    # gains nothing and may take it nearer what it touches (a container, in a warehouse).
    if len(path) > 1 and np.hypot(path[0].x - start.x, path[0].y - start.y) <= resolution:
        path = path[1:]
    if g == to_cell(goal.x, goal.y, resolution):
        path[-1:] = [Pose2D(goal.x, goal.y, goal.yaw)]
    elif path:
        path[-1] = Pose2D(path[-1].x, path[-1].y, goal.yaw)
    else:
        path = [Pose2D(start.x, start.y, goal.yaw)]
    return facing_on(path)


def facing_on(path: list[Pose2D]) -> list[Pose2D]:
    """``path`` with each waypoint before the last facing the next: the robot turns there
    once, to its next leg."""
    return [
        Pose2D(a.x, a.y, float(np.arctan2(b.y - a.y, b.x - a.x)))
        for a, b in itertools.pairwise(path)
    ] + path[-1:]


def path_length(start: Pose2D, path: list[Pose2D]) -> float:
    points = np.array([[start.x, start.y]] + [[p.x, p.y] for p in path])
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def _astar(grid: np.ndarray, start, goal):
    """The cells of a shortest 8-connected path from ``start`` to ``goal`` (no corner cut),
    or None: A* with the straight-line distance, ties broken by the path length so far and
    then by the cell.

    Cells are flat indices into the grid with a border of blocked cells, whose order is
    the cells' own, so the search runs in plain Python lists. Rows are
    ``2 (ny + 2) - 1`` cells long, so that a cell's straight line to the goal is in the
    table of :func:`_straight_lines` at the cell's index plus one shift for the goal.
    """
    nx, ny = grid.shape
    width = 2 * (ny + 2) - 1
    moves, open_moves = _moves(width), _open_moves(grid, width)
    lines = _straight_lines(nx + 2, ny + 2)
    gx, gy = goal[0] + 1, goal[1] + 1
    shift = (nx + 1 - gx) * width + (ny + 1 - gy)  # from a cell to its line in ``lines``
    first, last = (start[0] + 1) * width + start[1] + 1, gx * width + gy
    cost = [np.inf] * len(open_moves)
    came = [-1] * len(open_moves)
    cost[first] = 0.0
    frontier = [(0.0, 0.0, first)]
    push, pop = heapq.heappush, heapq.heappop
    while frontier:
        _, g, cell = pop(frontier)
        if cell == last:
            out = [cell]
            while out[-1] != first:
                out.append(came[out[-1]])
            return [(k // width - 1, k % width - 1) for k in reversed(out)]
        if g > cost[cell]:
            continue
        for offset, step in moves[open_moves[cell]]:
            nxt = cell + offset
            new = g + step
            if new < cost[nxt]:
                cost[nxt] = new
                came[nxt] = cell
                push(frontier, (new + lines[nxt + shift], new, nxt))
    return None


@functools.cache
def _moves(width: int) -> list[tuple[tuple[int, float], ...]]:
    """For each set of open moves from a cell (a bit for each of ``GRID_STEPS``), its
    moves (flat offset, length) in ``GRID_STEPS``' order, in rows ``width`` long."""
    steps = [(dx * width + dy, step) for dx, dy, step in GRID_STEPS]
    return [
        tuple(s for bit, s in enumerate(steps) if bits >> bit & 1)
        for bits in range(1 << len(steps))
    ]


_OPEN_MOVES: dict[tuple, list[int]] = {}  # of the last grids searched (a round's paths share one)


def _open_moves(grid: np.ndarray, width: int) -> list[int]:
    """Each cell's open moves (see :func:`_moves`), in rows ``width`` long with a border:
    a diagonal move needs the two cells beside it open too."""
    key = (grid.shape, np.asarray(grid, bool).tobytes())
    if key not in _OPEN_MOVES:
        free = np.zeros((grid.shape[0] + 2, width), bool)
        free[1:-1, 1 : grid.shape[1] + 1] = grid
        flat = free.ravel()
        inner = slice(width + 1, flat.size - width - 1)  # the cells with eight neighbours
        bits = np.zeros(flat.size, np.int32)
        for bit, (dx, dy, _) in enumerate(GRID_STEPS):
            to = np.roll(flat, -(dx * width + dy))[inner]
            if dx and dy:
                to = to & np.roll(flat, -dx * width)[inner] & np.roll(flat, -dy)[inner]
            bits[inner] |= to.astype(np.int32) << bit
        while len(_OPEN_MOVES) >= 4:
            del _OPEN_MOVES[next(iter(_OPEN_MOVES))]
        _OPEN_MOVES[key] = bits.tolist()
    return _OPEN_MOVES[key]


@functools.lru_cache(maxsize=4)
def _straight_lines(nx: int, ny: int) -> list[float]:
    """The length of every offset (dx, dy) between two cells of an nx by ny grid, flat in
    rows ``2 ny - 1`` long: offset (dx, dy) at ``(dx + nx - 1) (2 ny - 1) + dy + ny - 1``."""
    dx, dy = np.mgrid[1 - nx : nx, 1 - ny : ny]
    return np.hypot(dx, dy).ravel().tolist()


def distances(free: np.ndarray, start) -> np.ndarray:
    """Shortest 8-connected path lengths (cells) from ``start`` over ``free`` (Dijkstra),
    inf where no path goes."""
    nodes = free.copy()
    nodes[start] = True
    index = np.full(free.shape, -1)
    cells = np.argwhere(nodes)
    index[tuple(cells.T)] = np.arange(len(cells))
    tails, heads, steps = [], [], []
    for dx, dy, step in GRID_STEPS:
        to = cells + (dx, dy)
        inside = (to >= 0).all(axis=1) & (to < free.shape).all(axis=1)
        ok = np.flatnonzero(inside)[free[tuple(to[inside].T)]]
        tails.append(ok)
        heads.append(index[tuple(to[ok].T)])
        steps.append(np.full(len(ok), step))
    graph = sparse.csr_matrix(
        (np.concatenate(steps), (np.concatenate(tails), np.concatenate(heads))),
        shape=(len(cells), len(cells)),
    )
    reached = csgraph.dijkstra(graph, indices=index[start])
    dist = np.full(free.shape, np.inf)
    dist[tuple(cells.T)] = reached
    return dist


def reachable_cells(grid: np.ndarray, start_cell) -> np.ndarray:
    """(nx, ny) bool: the free cells 4-connected to ``start_cell`` (a flood fill)."""
    x, y = start_cell
    if not (0 <= x < grid.shape[0] and 0 <= y < grid.shape[1]):
        return np.zeros(grid.shape, dtype=bool)
    free = grid.astype(bool)
    free[x, y] = True  # the robot's own cell, even inside an obstacle's margin
    labels, _ = ndimage.label(free)
    return labels == labels[x, y]


def closed_in(walls: np.ndarray, seen: np.ndarray) -> np.ndarray:
    """(nx, ny) bool: the cells that ``walls`` closes in (4-connected, the AoI's edge a
    wall too) where nothing was ``seen``; none while nothing was seen anywhere."""
    if not seen.any():
        return np.zeros_like(walls)
    labels, _ = ndimage.label(~walls)
    open_ = np.unique(labels[seen & ~walls])
    return ~walls & ~np.isin(labels, open_)


def dilate(mask: np.ndarray, radius_cells: float) -> np.ndarray:
    """Grow a 2D mask by a disc of ``radius_cells``: row by row of the disc, the mask grown
    along y by the row's half-width, shifted along x by the row's offset, or-ed (ndimage's
    dilation by the whole disc takes two to three times as long)."""
    mask = np.asarray(mask, bool)
    nx = mask.shape[0]
    r = int(np.ceil(radius_cells))
    limit = radius_cells * radius_cells + 1e-9
    grown = np.zeros_like(mask)
    along = {0: mask}  # the mask grown along y, by half-width
    for dx in range(-r, r + 1):
        half = max((dy for dy in range(r + 1) if dx * dx + dy * dy <= limit), default=-1)
        if half < 0 or abs(dx) >= nx:
            continue
        if half not in along:
            along[half] = ndimage.maximum_filter1d(mask, 2 * half + 1, axis=1, mode="constant")
        grown[max(0, -dx) : nx - max(0, dx)] |= along[half][max(0, dx) : nx + min(0, dx)]
    return grown
