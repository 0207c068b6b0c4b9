"""The voxel map: free space up to a wall, unknown behind it, and the navigation grid."""

import dataclasses
import itertools

import numpy as np
import pytest

from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.grid import dilate, line_free, lines_free, reachable_cells
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.kb.belief import Belief
from kbsearch.kb.callbacks import GeometryContext
from kbsearch.mapping import FREE, OCCUPIED, UNKNOWN, VoxelMap
from kbsearch.mapping.unexplored import hiding_cells
from kbsearch.shapes import posed_boxes
from kbsearch.world.scenario import check_scenario
from kbsearch.world.sim import SimulatedWorld


@pytest.fixture(scope="module")
def world():
    kb = KnowledgeBase()
    library, palette = queries.shape_library(kb), queries.palette(kb)
    raw = {
        "aoi": [9.0, 7.0],
        "robot": [1.0, 3.5, 0.0],
        "target": "TargetBox",
        "objects": [{"shape": "TargetBox", "pose": [8.0, 6.5, 0.0]}],
        "obstacles": [{"size": [0.6, 3.0, 1.0], "pose": [4.0, 3.5, 0.0]}],
    }
    with SimulatedWorld(
        check_scenario(raw, library), library, palette, np.random.default_rng(0)
    ) as w:
        yield w


def test_free_up_to_the_container_and_unknown_behind_it(world):
    voxels = VoxelMap(world.scenario.aoi)
    voxels.integrate(world.capture())
    row = voxels.state_at(np.array([[x, 3.5, 0.55] for x in np.arange(1.3, 6.0, 0.1)]))
    xs = np.arange(1.3, 6.0, 0.1)
    assert (row[xs < 3.55] == FREE).all()
    assert OCCUPIED in row[(xs > 3.6) & (xs < 3.85)]
    assert (row[xs > 4.4] == UNKNOWN).all()
    counts = voxels.counts()
    assert counts.free > 1000 and counts.occupied > 50


def test_the_navigation_grid_keeps_the_robot_off_the_wall():
    """Goals at (0.09, 2.90) or 0.01 m from the wall were sent, and bumped into it."""
    voxels = VoxelMap((9.0, 7.0))
    grid = voxels.navigation_grid(robot_radius=0.18)
    centres = (np.arange(grid.shape[0]) + 0.5) * voxels.resolution
    free_x = centres[grid[:, grid.shape[1] // 2]]
    assert free_x.min() >= 0.18 and free_x.max() <= 9.0 - 0.18
    assert free_x.min() < 0.18 + 2 * voxels.resolution  # and no further off than it must


def test_the_navigation_grid_blocks_the_container_and_its_margin(world):
    voxels = VoxelMap(world.scenario.aoi)
    voxels.integrate(world.capture())
    grid = voxels.navigation_grid(robot_radius=0.18)
    cell = lambda x, y: grid[int(x / 0.1), int(y / 0.1)]  # noqa: E731
    assert not cell(3.75, 3.5)  # the container's face
    assert not cell(3.6, 3.5)  # within the robot's radius of it
    assert cell(2.5, 3.5)  # free floor
    assert cell(4.5, 3.5)  # unseen: passable, the planner is optimistic


def test_integration_is_idempotent_per_voxel_and_frame(world):
    voxels = VoxelMap(world.scenario.aoi)
    frame = world.capture()
    voxels.integrate(frame)
    once = voxels.states().copy()
    voxels.integrate(frame)
    np.testing.assert_array_equal(voxels.states(), once)
    world.teleport(Pose2D(1.0, 3.5, 0.0))


def test_a_box_too_near_for_depth_is_marked_and_not_seen_free(world):
    """A frame whose depth is all missing (a box or a wall nearer than the camera's least
    range): the rays that would have met the floor within the range met something nearer,
    so each marks the voxel at the least range occupied and frees nothing, and so do the
    rays above them, which a wall the robot faces blocks too (search18 seed 0 lost its
    target behind a wall that frames like this had seen through). Neither shows the KB a
    box there to be free; a box in space rays with depth ran through does, and rays with
    no depth over what a frame measured see nothing up to the range."""
    from kbsearch.geometry import pose_from_2d, quaternion_to_matrix

    voxels = VoxelMap(world.scenario.aoi)
    world.teleport(Pose2D(1.0, 3.5, 0.0))
    frame = world.capture()
    blind = dataclasses.replace(frame, depth=np.full_like(frame.depth, np.nan))
    voxels.integrate(blind)
    eye = frame.camera.position
    low = eye + 0.5 * np.array([1.0, 0.0, -0.3])  # half a metre out on a ray to the floor
    assert voxels.state_at(np.array([low]))[0] == OCCUPIED
    assert not voxels.navigation_grid()[int(low[0] / 0.1), int(low[1] / 0.1)]
    assert voxels.state_at(np.array([[2.0, 3.5, 0.3]]))[0] == UNKNOWN  # behind it
    assert voxels.state_at(np.array([[2.0, 3.5, 0.8]]))[0] == UNKNOWN  # above, the same
    assert voxels.counts().free == 0
    box = [(np.array([0.0, 0.0, 0.2]), np.array([0.25, 0.15, 0.2]))]
    near = pose_from_2d(Pose2D(2.0, 3.5, 0.0))
    turn = quaternion_to_matrix(near.quaternion)
    assert voxels.free_share(box, turn, near.position) == 0.0
    voxels.integrate(frame)  # the container at 3.7 m returns depth: rays run through
    assert voxels.free_share(box, turn, near.position) > 0.5  # the KB's limit is 0.25
    assert voxels.state_at(np.array([[3.0, 3.5, 1.2]]))[0] == FREE  # over the container


def test_a_robot_squeezed_within_a_margin_leaves_the_way_it_fits():
    """The robot stands in a gap between two walls, within both margins. The nearest cell
    free of every margin lies across the lower wall; the way out goes along the gap, where
    nothing stands, not through the wall."""
    from kbsearch.grid import plan_path

    walls = np.zeros((40, 20), bool)
    walls[:30, 8] = walls[:30, 11] = True  # a gap of two cells, y = 0.9 to 1.1 m
    grid = ~dilate(walls, 2.5)  # every cell of the gap lies within a margin
    start, goal = Pose2D(0.55, 0.95, 0.0), Pose2D(3.8, 1.0, 0.0)
    assert not grid[5, 9]
    along = plan_path(grid, start, goal, 0.1, ~walls)
    assert int(along[0].y / 0.1) in (9, 10) and along[-1] == goal
    across = plan_path(grid, start, goal, 0.1)  # the nearest free cell, in a straight line
    assert int(across[0].y / 0.1) < 8


def test_the_way_out_of_a_margin_skips_the_centre_of_the_cell_beside_the_robot():
    """The robot stands in a margin, and its way out starts at the centre of the cell
    beside its own, 9 cm off: a hop that gains nothing and may take it into what it
    touches (warehouse02 seed 2 was wedged so, 50 moves in a row, driving north into a
    container 3 mm off its body). The path skips it and leaves from where the robot is."""
    from kbsearch.grid import plan_path

    grid = np.ones((20, 20), bool)
    margin = [(0, 0), (0, 4), (1, 0), (1, 1), (1, 2), (1, 3), (1, 4), (2, 0), (2, 1), (2, 2),
              (2, 3), (2, 4), (3, 0), (3, 2), (3, 3), (3, 4), (4, 0)]  # fmt: skip
    grid[tuple((np.array(margin) + 8).T)] = False  # the robot's cell (10, 10) among them
    start, goal = Pose2D(1.0887, 1.0102, 0.0), Pose2D(0.25, 0.25, 0.0)
    path = plan_path(grid, start, goal, 0.1)
    assert path[-1] == goal and len(path) >= 2
    assert np.hypot(path[0].x - start.x, path[0].y - start.y) > 0.1


def test_a_path_turns_once_at_each_corner():
    """Round a wall, each waypoint before the goal faces the next leg, and the last the
    goal's yaw. Waypoints had yaw 0: the robot turned to face +x at every corner and then
    to its next leg, up to 2 pi / turn rate (7.9 s) lost a corner, which no travel time
    the planner priced held."""
    from kbsearch.grid import plan_path

    walls = np.zeros((40, 40), bool)
    walls[20, :30] = True  # a wall at x = 2 m, open above y = 3 m
    start, goal = Pose2D(0.5, 0.5, 0.0), Pose2D(3.5, 0.5, -1.0)
    path = plan_path(~dilate(walls, 2.0), start, goal, 0.1)
    assert len(path) >= 3 and path[-1] == goal
    for a, b in itertools.pairwise(path):
        assert a.yaw == pytest.approx(np.arctan2(b.y - a.y, b.x - a.x))


def test_a_robot_on_an_island_of_the_margins_leaves_the_way_it_fits():
    """The robot's cell is free, but every cell around it lies within a margin: the
    rounding of two margins left one cell free where the robot stands (search10 seed 0
    looked around on such a cell for 1,700 s, every path out of it refused). It leaves
    along the cells where nothing stands, as out of a margin; without them it stays."""
    from kbsearch.grid import plan_path

    walls = np.zeros((40, 20), bool)
    walls[:30, 7] = walls[:30, 12] = True  # a corridor y = 0.8 to 1.2 m, narrower than
    grid = ~dilate(walls, 2.5)  # the margins: none of it is free ...
    grid[5, 9] = True  # ... but the robot's cell
    start, goal = Pose2D(0.55, 0.95, 0.0), Pose2D(3.8, 1.0, 0.0)
    along = plan_path(grid, start, goal, 0.1, ~walls)
    assert along is not None and along[-1] == goal
    assert all(7 < int(p.y / 0.1) < 12 for p in along)  # in the corridor, not across walls
    assert reachable_cells(grid, (5, 9)).sum() == 1
    assert plan_path(grid, start, goal, 0.1) is None  # nothing known to be passable
    room = np.ones((40, 40), bool)
    room[20:31, 20] = room[20:31, 30] = room[20, 20:31] = room[30, 20:31] = False
    # from a place larger than an island, the margins ringing the goal keep it out of reach
    assert plan_path(room, Pose2D(0.5, 0.5, 0.0), Pose2D(2.5, 2.5, 0.0), 0.1, room | True) is None


def test_a_region_seen_empty_loses_its_weight(world, kb):
    library = queries.shape_library(kb)
    voxels = VoxelMap(world.scenario.aoi)
    geometry = GeometryContext.of(library, voxels)
    belief = Belief(kb, library, "TargetBox", world.scenario.aoi, geometry=geometry)

    def weights():
        belief.update_unexplored()
        hypotheses = belief.target_hypotheses()
        assert all(h.where == "unexplored" for h in hypotheses)  # no face seen, no scene
        assert sum(h.weight for h in hypotheses) == pytest.approx(1.0)
        return {(int(h.x), int(h.y)): h.weight for h in hypotheses}

    before = weights()
    voxels.integrate(world.capture())  # from (1, 3.5), along +x, up to the container at 4 m
    after = weights()
    ahead, behind = (2, 3), (6, 3)
    assert before[ahead] == pytest.approx(before[behind])  # uniform per unit of floor
    assert before[ahead] > 0
    assert after.get(ahead, 0.0) == 0.0
    assert after[behind] > before[behind]  # the floor behind the container keeps the weight


def test_floor_too_narrow_for_the_target_or_filled_by_a_known_object_hides_nothing(kb):
    library = queries.shape_library(kb)
    target = library["TargetBox"]  # 0.5 x 0.3 m: the disc it fills is 0.15 m in radius
    voxels = VoxelMap((9.0, 7.0), resolution=0.05)
    voxels.passes[:, :, 1:9] = 1  # seen free everywhere but
    voxels.passes[40:44, :, :] = 0  # a strip 0.2 m wide
    voxels.passes[100:112, 60:72, :] = 0  # and a square 0.6 m wide
    hiding = hiding_cells(voxels, target)
    assert not hiding[40:44].any()
    # A free voxel counts where it lies wholly within 0.15 m of the centre: 0.115 m of
    # voxel centres, so the centre is three voxels in from the free ones.
    assert hiding[102:110, 62:70].all() and hiding.sum() == 64
    coarse = VoxelMap((9.0, 7.0))  # at 0.1 m only the cell itself is wholly inside
    coarse.passes[:, :, 1:5] = 1
    coarse.passes[20:22, :, :] = 0
    assert hiding_cells(coarse, target)[20:22, 2:-2].all()
    unseen = VoxelMap((9.0, 7.0))
    everywhere = hiding_cells(unseen, target)
    assert not everywhere[0].any() and not everywhere[:, -1].any()  # the disc in the AoI
    assert everywhere[2:-2, 2:-2].all()
    box = posed_boxes([(library["GreenCube"], pose_from_2d(Pose2D(3.0, 2.0, 0.0)))])
    known = hiding_cells(unseen, target, box)
    assert not known[30, 20] and known[10, 10]


def test_floor_under_or_closed_in_by_what_stands_taller_than_the_target_hides_nothing(kb):
    target = queries.shape_library(kb)["TargetBox"]  # 0.4 m tall
    walls = np.zeros((90, 70), bool)
    walls[40:50, 30:40] = True
    walls[41:49, 31:39] = False  # the sides of a container, 1 m square
    walls[20:23, 10:60] = True  # and a wall three cells thick

    def seen(height: int, gap: bool = False) -> VoxelMap:
        """Free below the target's top everywhere but the walls, seen up to ``height``
        layers, with the container's inside and the wall's middle never seen."""
        voxels = VoxelMap((9.0, 7.0))
        voxels.passes[:, :, 1:4] = 1
        voxels.passes[walls] = 0
        voxels.passes[41:49, 31:39] = voxels.passes[21, 10:60] = 0
        voxels.hits[walls, 1:height] = 1
        if gap:
            voxels.hits[40, 35] = 0
        return voxels

    hiding = hiding_cells(seen(10), target)  # 1 m tall
    assert not hiding[walls].any()
    assert not hiding[41:49, 31:39].any() and not hiding[21, 11:59].any()
    assert hiding.sum() == 0
    lower = hiding_cells(seen(5), target)  # no taller than the target: it may be there
    assert lower[walls].all() and lower[41:49, 31:39].all()
    gap = hiding_cells(seen(10, gap=True), target)  # a gap lets the container's inside out
    assert gap[41:49, 31:39].all() and not gap[21, 11:59].any()


def test_a_gap_the_robot_drove_through_stays_open_though_the_margins_close_it():
    """The grown margins of a gap's two sides may close it on the grid (10 cm cells) where
    the robot's footprint fits; the floor its centre crossed stays passable, but not for
    the clearance a view keeps."""
    voxels = VoxelMap((4.0, 4.0))
    voxels.hits[20, :, 1:5] = 1  # a wall seen at x = 2 m, with a 0.4 m gap at y = 2
    voxels.hits[20, 18:22] = 0
    closed = voxels.navigation_grid(0.22)
    assert not reachable_cells(closed, (10, 20))[30, 20]
    voxels.mark_travelled(Pose2D(1.0, 2.0, 0.0), Pose2D(3.0, 2.0, 0.0))
    assert reachable_cells(voxels.navigation_grid(0.22), (10, 20))[30, 20]
    assert (voxels.navigation_grid(0.22, travelled=False) == closed).all()
    voxels.forget_felt()  # forgetting what the bumper felt leaves the floor crossed
    assert voxels.travelled[15:25, 20].all()


def test_the_floor_crossed_on_a_slant_is_one_4_connected_strip():
    voxels = VoxelMap((4.0, 4.0))
    voxels.mark_travelled(Pose2D(0.55, 0.55, 0.0), Pose2D(3.45, 2.05, 0.0))
    strip = reachable_cells(voxels.travelled, (5, 5))
    assert strip[34, 20] and strip.sum() == voxels.travelled.sum()


def test_what_the_bumper_felt_closes_the_floor_crossed_near_it():
    voxels = VoxelMap((4.0, 4.0))
    voxels.mark_travelled(Pose2D(1.0, 2.0, 0.0), Pose2D(3.0, 2.0, 0.0))
    voxels.mark_obstacle(2.0, 2.0, radius=0.06)
    grid = voxels.navigation_grid(0.22)
    assert not grid[20, 20] and grid[10, 20] and grid[30, 20]


def test_a_path_needs_no_search_where_the_line_is_free_or_no_way_goes():
    """plan_path answers without A* what A* would: the straight line where it is free
    (whatever cells A* went by, the shortcuts keep only the ends), and None where the
    goal lies in another part of the grid. A* cuts no corner, so a line of blocked cells
    on the diagonal parts the grid, though a straight line may slip through it."""
    from kbsearch.grid import line_free, plan_path

    room = np.ones((40, 40), bool)
    start, goal = Pose2D(0.55, 0.55, 0.0), Pose2D(3.05, 2.05, 1.0)
    assert plan_path(room, start, goal, 0.1) == [goal]
    shut = room.copy()
    shut[np.add.outer(np.arange(40), np.arange(40)) == 35] = False
    assert line_free(shut, (5, 5), (30, 20))  # the line slips through the diagonal
    assert plan_path(shut, start, goal, 0.1) is None
    near = Pose2D(1.55, 1.05, 0.5)  # on the start's side, round nothing
    assert plan_path(shut, start, near, 0.1) == [near]


def test_a_frame_counts_the_samples_a_voxel_before_each_ray_end_as_the_matrix_did():
    """The free samples of each ray are a prefix of its steps; their count, found by a
    search, is what the (ray, step) comparison gives, even where the quotient rounds."""
    from kbsearch.mapping.voxels import _steps_before

    rng = np.random.default_rng(3)
    for n in (1, 7, 61):
        t = ((np.arange(n) + 0.5) / n).astype(np.float32)
        # travels at random, within 40 ulps of the steps' edges (where the quotient's
        # rounding puts a plain search a step off), and shorter than a voxel
        edges = 0.1 / (1 - t.astype(np.float64))
        near = edges[:, None] + np.arange(-40, 41)[None] * np.spacing(edges)[:, None]
        travel = np.concatenate([rng.uniform(0.01, 4.6, 5000), near.ravel(), [0.05, 0.1]])
        expected = ((travel[:, None] * t[None, :]) < (travel[:, None] - 0.1)).sum(axis=1)
        assert (_steps_before(travel, t, 0.1) == expected).all()


def test_the_map_read_at_points_gives_their_states_and_whether_they_lie_inside():
    voxels = VoxelMap((3.0, 2.0))
    voxels.hits[5, 5, 5] = voxels.passes[5, 5, 5] = 1
    voxels.passes[6, 5, 5] = 1
    points = np.array([[0.55, 0.55, 0.55], [0.65, 0.55, 0.55], [1.5, 1.5, 0.5], [-0.1, 0.5, 0.5]])
    states, inside = voxels.state_and_inside(points)
    assert states.tolist() == [OCCUPIED, FREE, UNKNOWN, UNKNOWN]
    assert inside.tolist() == [True, True, True, False]
    assert (states == voxels.state_at(points)).all() and (inside == voxels.contains(points)).all()


def test_voxel_centres_are_the_centres_of_the_masks_voxels_in_the_maps_order():
    voxels = VoxelMap((3.0, 2.0))
    rng = np.random.default_rng(4)
    for share in (0.0, 0.001, 0.3, 1.0):
        mask = rng.random(voxels.shape) < share
        expected = (np.argwhere(mask) + 0.5) * voxels.resolution
        assert np.array_equal(voxels.voxel_centres(mask), expected)


def test_the_navigation_grid_is_kept_until_the_map_changes(world):
    voxels = VoxelMap(world.scenario.aoi)
    voxels.integrate(world.capture())
    grid = voxels.navigation_grid(0.22)
    assert voxels.navigation_grid(0.22) is grid and not grid.flags.writeable
    assert voxels.navigation_grid(0.23) is not grid
    voxels.mark_obstacle(3.0, 3.5)
    assert voxels.navigation_grid(0.22) is not grid
    assert not voxels.navigation_grid(0.22)[30, 35] and grid[30, 35]


def test_lines_to_many_cells_at_once_are_the_lines_one_at_a_time():
    """``lines_free`` takes the cells ``np.linspace`` gives each line, across and along
    the axes and to the cell itself, so paths keep their shortcuts."""
    rng = np.random.default_rng(2)
    for _ in range(60):
        nx, ny = rng.integers(5, 200, size=2)
        grid = rng.random((nx, ny)) > rng.uniform(0.0, 0.3)
        a = (int(rng.integers(nx)), int(rng.integers(ny)))
        ends = np.column_stack([rng.integers(0, nx, 30), rng.integers(0, ny, 30)])
        ends[:4, 0], ends[4:8, 1], ends[8] = a[0], a[1], a
        expected = [line_free(grid, a, tuple(end)) for end in ends]
        assert lines_free(grid, a, ends).tolist() == expected


def test_a_mask_grown_row_by_row_is_the_dilation_by_the_whole_disc():
    from scipy import ndimage

    rng = np.random.default_rng(4)
    for _ in range(400):
        mask = rng.random(rng.integers(1, 40, size=2)) < rng.uniform(0.0, 0.2)
        radius = float(rng.choice([0.0, 0.5, 1.0, 2.2, 2.5, 3.0, rng.uniform(0, 8)]))
        r = int(np.ceil(radius))
        dx, dy = np.mgrid[-r : r + 1, -r : r + 1]
        disc = dx * dx + dy * dy <= radius * radius + 1e-9
        assert (dilate(mask, radius) == ndimage.binary_dilation(mask, structure=disc)).all()


def test_the_obstacles_are_the_columns_of_occupied_voxels_with_or_without_the_felt():
    rng = np.random.default_rng(5)
    voxels = VoxelMap((3.0, 2.0))
    for counts in (voxels.hits, voxels.passes, voxels.blind):
        counts[:] = rng.integers(0, 4, counts.shape) * (rng.random(counts.shape) < 0.3)
    voxels.felt[:] = rng.random(voxels.shape) < 0.01
    seen = (voxels.hits > 0) & (3 * voxels.hits >= voxels.passes + voxels.blind)
    for height, floor in ((0.45, 0.05), (0.3, 0.0), (1.2, 0.2)):
        layers = slice(max(1, int(np.ceil(floor / 0.1))), int(np.ceil(height / 0.1)))
        with_felt = (voxels.states() == OCCUPIED)[:, :, layers].any(axis=2)
        assert (voxels.obstacles(height, floor) == with_felt).all()
        assert (voxels.obstacles(height, floor, felt=False) == seen[:, :, layers].any(axis=2)).all()


def _plain_astar(grid, start, goal):
    """A* written plainly (tuples of cells, a dict of costs), its ties broken in the same
    order: the length so far, then the cell. The reference for the cells of a path."""
    import heapq

    from kbsearch.grid import GRID_STEPS

    nx, ny = grid.shape
    cost, came = {start: 0.0}, {}
    frontier = [(0.0, 0.0, (start[0] + 1) * (ny + 2) + start[1] + 1, start)]
    while frontier:
        _, g, _, cell = heapq.heappop(frontier)
        if cell == goal:
            out = [cell]
            while out[-1] != start:
                out.append(came[out[-1]])
            return out[::-1]
        if g > cost[cell]:
            continue
        for dx, dy, step in GRID_STEPS:
            nxt = (cell[0] + dx, cell[1] + dy)
            if not (0 <= nxt[0] < nx and 0 <= nxt[1] < ny and grid[nxt]):
                continue
            if dx and dy and not (grid[nxt[0], cell[1]] and grid[cell[0], nxt[1]]):
                continue
            new = g + step
            if new < cost.get(nxt, np.inf):
                cost[nxt], came[nxt] = new, cell
                h = float(np.hypot(goal[0] - nxt[0], goal[1] - nxt[1]))
                heapq.heappush(frontier, (new + h, new, (nxt[0] + 1) * (ny + 2) + nxt[1] + 1, nxt))
    return None


def test_a_star_finds_the_cells_a_plain_a_star_finds_ties_and_all():
    """The same cells, not only a path as short: a round's paths, and so the missions,
    depend on which of the shortest ways A* takes."""
    from kbsearch.grid import _astar

    rng = np.random.default_rng(6)
    for _ in range(150):
        nx, ny = (int(n) for n in rng.integers(2, 50, size=2))
        grid = rng.random((nx, ny)) > rng.uniform(0.0, 0.45)
        start, goal = ((int(rng.integers(nx)), int(rng.integers(ny))) for _ in range(2))
        grid[start] = grid[goal] = True
        assert _astar(grid, start, goal) == _plain_astar(grid, start, goal)


def test_a_part_of_the_navigation_grid_is_that_part_of_the_whole_grid():
    """Made from the map around it, the grown cells at its edges included, and at the
    map's own edges, with what the robot crossed and what its bumper felt."""
    rng = np.random.default_rng(8)
    voxels = VoxelMap((4.0, 3.0))
    for counts in (voxels.hits, voxels.passes, voxels.blind):
        counts[:] = rng.integers(0, 4, counts.shape) * (rng.random(counts.shape) < 0.05)
    voxels.felt[:] = rng.random(voxels.shape) < 0.002
    voxels.travelled[:] = rng.random(voxels.shape[:2]) < 0.2
    for radius in (0.18, 0.2, 0.22, 0.35):
        whole = voxels.navigation_grid(radius)
        for _ in range(40):
            x0, y0 = (int(rng.integers(n)) for n in whole.shape)
            x1, y1 = (
                int(rng.integers(x0, whole.shape[0])) + 1,
                int(rng.integers(y0, whole.shape[1])) + 1,
            )
            part = voxels.navigation_grid(radius, cells=((x0, x1), (y0, y1)))
            assert (part == whole[x0:x1, y0:y1]).all()
