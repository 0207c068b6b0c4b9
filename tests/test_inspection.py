"""Inspection points and the search problem."""

import logging

import numpy as np

from kbsearch.collision import ShapeCollider
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.mapping import VoxelMap
from kbsearch.robot import DEFAULT_ROBOT, Intrinsics
from kbsearch.search.build import _camera_facing, build_search_problem
from kbsearch.search.inspection import inspection_points, walled_in
from kbsearch.search.problem import write_problem
from kbsearch.visibility import in_range, in_sight, sees_whole

K = Intrinsics(290.0, 290.0, 160.0, 120.0, 320, 240)
# A 0.3 x 0.4 m face at x = 6, facing -x (towards the start).
FACE = np.array([[6.0, 3.65, 0.0], [6.0, 3.35, 0.0], [6.0, 3.35, 0.4], [6.0, 3.65, 0.4]])


def test_points_favour_the_face_to_be_seen_whole():
    voxels = VoxelMap((9.0, 7.0))
    rng = np.random.default_rng(0)
    points = inspection_points(rng, voxels, Pose2D(1.0, 1.0, 0.0), targets=[FACE])
    assert sees_whole(points[0].pose, FACE, DEFAULT_ROBOT)
    # Without the target, the first point is not chosen for that face.
    plain = inspection_points(np.random.default_rng(0), voxels, Pose2D(1.0, 1.0, 0.0))
    assert plain[0].weight < points[0].weight


def test_a_face_to_be_seen_whole_counts_once():
    """A second look at a face tells nothing the first did not: with one face, only the
    first point chosen has its bonus; with two, the first two points see one each."""
    from kbsearch.search.inspection import InspectionSettings

    bonus = InspectionSettings().disambiguating_weight * 100.0
    voxels = VoxelMap((9.0, 7.0))
    here = Pose2D(1.0, 1.0, 0.0)
    one = inspection_points(np.random.default_rng(0), voxels, here, targets=[FACE])
    assert [p.weight > bonus for p in one] == [True, False, False, False, False]
    # The same face near the far wall, facing -y, into the room.
    other = np.array([[1.35, 6.0, 0.0], [1.65, 6.0, 0.0], [1.65, 6.0, 0.4], [1.35, 6.0, 0.4]])
    two = inspection_points(np.random.default_rng(0), voxels, here, targets=[FACE, other])
    assert [p.weight > bonus for p in two] == [True, True, False, False, False]
    sees = [
        (sees_whole(p.pose, FACE, DEFAULT_ROBOT), sees_whole(p.pose, other, DEFAULT_ROBOT))
        for p in two[:2]
    ]
    assert sorted(sees) == [(False, True), (True, False)]


def test_a_face_is_told_from_the_nearest_view_that_tells_it():
    """Every view that sees a face whole tells it as much: of two, the nearer by the way
    the robot goes is chosen, though the farther sees more of the unknown."""
    from kbsearch.search.inspection import InspectionSettings, _choose

    far, near, other = Pose2D(8.0, 1.0, 0.0), Pose2D(2.0, 3.0, 0.0), Pose2D(5.0, 6.0, 0.0)
    tells = [frozenset({0}), frozenset({0}), frozenset()]
    settings = InspectionSettings(count=2)
    face = np.zeros((4, 3))
    args = ([far, near, other], [0.2, 0.1, 0.05], tells, [face], [1.0], settings)
    assert [p.pose for p in _choose(*args)] == [far, near]
    assert [p.pose for p in _choose(*args, travel=[60.0, 20.0, 30.0])] == [near, far]


def test_a_face_no_camera_can_see_gives_way_to_the_next():
    """A face against the AoI's wall, facing it, has no viewpoint: the target's next
    alternative, which can be seen, draws the point instead."""
    from kbsearch.search.inspection import InspectionSettings

    bonus = InspectionSettings().disambiguating_weight * 100.0
    walled = np.array([[8.9, 3.35, 0.0], [8.9, 3.65, 0.0], [8.9, 3.65, 0.4], [8.9, 3.35, 0.4]])
    voxels = VoxelMap((9.0, 7.0))
    points = inspection_points(
        np.random.default_rng(0), voxels, Pose2D(1.0, 1.0, 0.0), targets=[(walled, FACE)]
    )
    assert points[0].weight > bonus and sees_whole(points[0].pose, FACE, DEFAULT_ROBOT)
    alone = inspection_points(
        np.random.default_rng(0), voxels, Pose2D(1.0, 1.0, 0.0), targets=[(walled,)]
    )
    assert all(p.weight < bonus for p in alone)


def test_an_unreachable_point_is_dropped_with_a_log_line(caplog):
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    grid = np.ones((90, 70), bool)
    grid[60:80, 40:60] = False  # a walled-off room around the second point
    grid[65:75, 45:55] = True
    scenes = [[("TargetBox", Pose2D(4.0, 2.0, 0.0))]]
    with caplog.at_level(logging.INFO):
        problem = build_search_problem(
            "t",
            Pose2D(1.0, 1.0, 0.0),
            [Pose2D(2.0, 5.0, 0.0), Pose2D(7.0, 5.0, 0.0)],
            scenes,
            library,
            ShapeCollider({s.iri: s for s in library.values()}),
            grid,
            0.1,
            K,
        )
    assert problem.dropped == (2,)
    assert "unreachable" in caplog.text
    text = write_problem(problem)
    assert "(sensed w1)" in text and "(sensed w2)" not in text


def test_a_ways_time_counts_the_turns_from_the_yaw_set_off_with_and_to_the_points():
    """The robot faces -y; the point, 2 m out along +x, is looked from facing +y. There
    it turns a quarter from -y to +x, drives 2 m at 0.3 m/s, and turns a quarter to +y:
    6.67 + 2 * 1.96 s. Back, it turns a quarter from +y to -x and drives, with no turn at
    the robot's place, where it does not look: 6.67 + 1.96 s."""
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    problem = build_search_problem(
        "t",
        Pose2D(1.0, 1.0, -np.pi / 2),
        [Pose2D(3.0, 1.0, np.pi / 2)],
        [],
        library,
        ShapeCollider({s.iri: s for s in library.values()}),
        np.ones((50, 30), bool),
        0.1,
        K,
    )
    (edge,) = problem.edges
    quarter = np.pi / 2 / DEFAULT_ROBOT.turn_rate
    drive = 2.0 / DEFAULT_ROBOT.speed
    assert edge.seconds_from(0) == round(drive + 2 * quarter, 2)
    assert edge.seconds_from(1) == round(drive + quarter, 2)
    text = write_problem(problem)
    assert f"(= (travel-time e0 w0 w1) {drive + 2 * quarter:.2f})" in text
    assert f"(= (travel-time e0 w1 w0) {drive + quarter:.2f})" in text


def test_waypoints_beside_an_object_that_closes_the_way_keep_the_point():
    """In scene 0 a LongCrate stands across the straight way from the robot to the point;
    in scene 1 nothing does. Waypoints added beside the crate open a way round it, so the
    point is kept, and every scene reaches it."""
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    scenes = [[("LongCrate", Pose2D(3.0, 2.0, np.pi / 2))], [("GreenCube", Pose2D(6.0, 6.0, 0))]]
    args = (
        [Pose2D(5.0, 2.0, 0.0)],
        scenes,
        library,
        ShapeCollider({s.iri: s for s in library.values()}),
        np.ones((90, 70), bool),
        0.1,
        K,
    )
    alone = build_search_problem("alone", Pose2D(1.0, 2.0, 0.0), *args, max_connecting=0)
    assert alone.dropped == (1,) and not alone.connecting
    problem = build_search_problem("round", Pose2D(1.0, 2.0, 0.0), *args)
    assert problem.dropped == () and problem.connecting
    assert problem.goal_points() == [1]
    direct = next(e for e in problem.edges if e.ends == (0, 1))
    assert len(direct.open_in) == 1  # open only where the crate is not


def test_points_look_away_from_known_objects():
    """A view cone onto an object the KB already holds weighs less than the same view of
    space not yet explained."""
    from kbsearch.search.inspection import InspectionSettings, cone_rays, object_boxes, weigh_all

    voxels = VoxelMap((9.0, 7.0))
    library = queries.shape_library(KnowledgeBase())
    crate = object_boxes([(library["LongCrate"], pose_from_2d(Pose2D(3.0, 1.0, 0.0)))])
    settings = InspectionSettings()
    rays, ranges = cone_rays(DEFAULT_ROBOT, settings)
    facing = Pose2D(1.0, 1.0, 0.0)
    away = Pose2D(1.0, 1.0, np.pi / 2)  # the crate is out of this cone: no difference
    args = (rays, ranges, DEFAULT_ROBOT, settings)
    near, apart = weigh_all([facing, away], voxels, crate, *args)
    assert near < weigh_all([facing], voxels, (), *args)[0]
    assert apart == weigh_all([away], voxels, (), *args)[0]


def test_a_robot_pressed_against_an_object_may_leave_it():
    """The robot stands where its footprint overlaps a cube every scene holds (pressed
    against it, or the cube's pose a few cm off): the way out does not count, so the
    point away from the cube stays reachable; the way on through the cube does count."""
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    collider = ShapeCollider({s.iri: s for s in library.values()})
    scenes = [[("GreenCube", Pose2D(3.0, 2.0, 0.0))]]  # 0.4 m: its side at x = 3.2
    pressed = Pose2D(3.3, 2.0, 0.0)
    assert collider.disc_collides(
        library["GreenCube"].iri, pose_from_2d(scenes[0][0][1]), np.array([3.3, 2.0]), 0.18
    )
    grid = np.ones((90, 70), bool)
    away = build_search_problem("away", pressed, [Pose2D(5.0, 2.0, 0.0)], scenes, library,
                                collider, grid, 0.1, K, max_connecting=0)  # fmt: skip
    assert away.dropped == ()
    through = build_search_problem("through", pressed, [Pose2D(1.0, 2.0, 0.0)], scenes,
                                   library, collider, grid, 0.1, K, max_connecting=0)  # fmt: skip
    assert through.dropped == (1,)


def _fig4_problem():
    """The paper's Fig. 4, by hand: two routes from w0 to the inspection point w3, by w1
    on the left or w2 on the right. In scene 0 a red wall blocks the right route's last
    edge (and its red face is seen from w0); in scene 1 a green wall blocks the left."""
    from kbsearch.search.problem import Edge, SearchProblem, Token

    waypoints = (
        Pose2D(4.0, 0.5, 1.57),
        Pose2D(1.0, 3.0, 1.57),
        Pose2D(7.0, 3.0, 1.57),
        Pose2D(4.0, 6.0, 1.57),
    )
    both, left, right = frozenset({0, 1}), frozenset({0}), frozenset({1})
    edges = (
        Edge("e0", (0, 1), (waypoints[1],), 13.0, 13.0, both),
        Edge("e1", (1, 3), (waypoints[3],), 13.0, 13.0, left),
        Edge("e2", (0, 2), (waypoints[2],), 12.0, 12.0, both),
        Edge("e3", (2, 3), (waypoints[3],), 12.0, 12.0, right),
    )
    red_face = Token("t0", 0, "red", np.array([5.5, 3.0, 0.2]), left, "red-wall-face")
    return SearchProblem("fig4", waypoints, edges, (red_face,), 2, (), connecting=(1, 2))


def test_the_fig4_plan_observes_then_takes_the_route_each_scene_allows(tmp_path):
    import math

    from kbsearch.contingent.planners import make_planner
    from kbsearch.contingent.plantree import build_plan_tree, validate
    from kbsearch.search.cost import plan_cost, scene_state
    from kbsearch.search.round import compile_problem, plan_term, price, search_domain

    problem = _fig4_problem()
    translation = compile_problem(problem, search_domain())
    tree = build_plan_tree(translation, make_planner("fd"))
    root = tree.nodes[tree.root]
    assert root.kind == "observe" and root.action == "observe-face t0 w0"

    def moves(node_id):
        out = []
        while tree.nodes[node_id].kind == "act":
            out.append(tree.nodes[node_id].action)
            node_id = tree.nodes[node_id].next
        assert tree.nodes[node_id].kind == "goal"
        return [a for a in out if a.startswith("navigate")]

    assert moves(root.if_true) == ["navigate e0 w0 w1", "navigate e1 w1 w3"]
    assert moves(root.if_false) == ["navigate e2 w0 w2", "navigate e3 w2 w3"]
    states = [scene_state(problem, translation, k) for k in range(2)]
    assert validate(tree, translation, states).valid
    cost = plan_cost(tree, translation, problem)
    assert cost.per_scene_s == (26.0, 24.0) and cost.expected_s == 25.0
    assert math.isinf(cost.fixed_order_s)  # without looking, no route is sure
    kb = KnowledgeBase()
    plan = queries.store_plan(kb, plan_term(problem, price(tree, tree, translation, problem)))
    text = kb.ask("with_output_to(string(S), plan_print(%p))", plan)[0]["S"]
    assert "expected travel 25.0 s, no fixed order" in text
    assert "  seen:" in text and "not seen:" in text and "navigate to (1.00, 3.00)" in text


def test_the_problem_file_reads_back_as_the_problem_the_planner_was_given(tmp_path):
    """The search hands its problem to the planner as data; the file it keeps is a record,
    and reading that record gives the same problem (several scenes, tokens, ties)."""
    from kbsearch.contingent.reader import read_problem
    from kbsearch.search.problem import to_pddl
    from kbsearch.search.round import search_domain

    problem = _fig4_problem()
    path = tmp_path / "fig4.pddl"
    path.write_text(write_problem(problem))
    assert read_problem(path, search_domain()) == to_pddl(problem)


def test_a_cone_does_not_see_through_a_wall_one_voxel_thick():
    """The floor behind a wall seen as one layer of occupied voxels weighs nothing in a
    cone that faces the wall: its rays are sampled no more than a voxel apart."""
    from kbsearch.search.inspection import InspectionSettings, TargetPlaces, cone_rays, floor_seen

    voxels = VoxelMap((9.0, 7.0))
    voxels.hits[30, :, :] = 1  # x in [3.0, 3.1): a wall, seen, everything else unknown
    density = np.zeros(voxels.shape[:2])
    density[31:, :] = 1.0 / density[31:, :].size  # the target is behind it
    places = TargetPlaces(density, top=0.4)
    settings = InspectionSettings()
    facing = [Pose2D(1.0, 3.5, yaw) for yaw in np.linspace(-0.6, 0.6, 7)]
    fine = cone_rays(DEFAULT_ROBOT, settings, voxels.resolution)
    coarse = cone_rays(DEFAULT_ROBOT, settings)  # 0.2 m apart: some rays step over it

    def weights(voxels, rays_ranges):
        seen = floor_seen(facing, voxels, *rays_ranges, DEFAULT_ROBOT, settings, places)
        return seen.gains()

    assert (weights(voxels, fine) == 0).all()
    assert (weights(voxels, coarse) > 0).any()
    # Where nothing stops the rays, the finer test weighs just what the cone's own samples
    # see: the weights are those of the samples range_step apart.
    open_floor = VoxelMap((9.0, 7.0))
    assert np.allclose(weights(open_floor, fine), weights(open_floor, coarse))


def test_the_cheap_tests_first_never_drop_what_the_exact_ones_keep():
    """The boxes near a cone hold every cone point any box holds, and the many-poses test
    of a face agrees with the test of each pose: they make rounds fast, not different."""
    from kbsearch.geometry import pose_from_2d
    from kbsearch.search.inspection import InspectionSettings, cone_points, cone_rays
    from kbsearch.shapes import boxes_near, inside_boxes, posed_boxes
    from kbsearch.visibility import sees_whole_from

    rng = np.random.default_rng(3)
    library = queries.shape_library(KnowledgeBase())
    names = sorted(library)
    objects = [
        (library[names[k % len(names)]], pose_from_2d(Pose2D(*rng.uniform(0, 20, 2), yaw)))
        for k, yaw in enumerate(rng.uniform(-np.pi, np.pi, 60))
    ]
    boxes = posed_boxes(objects, grow=0.05)
    rays, ranges = cone_rays(DEFAULT_ROBOT, InspectionSettings())
    some = 0
    for x, y, yaw in rng.uniform([0, 0, -np.pi], [20, 20, np.pi], (40, 3)):
        points = cone_points(Pose2D(x, y, yaw), rays, ranges, DEFAULT_ROBOT.camera_height)
        flat = points.reshape(-1, 3)
        eye = np.array([x, y, DEFAULT_ROBOT.camera_height])
        near = boxes_near(boxes, eye, float(ranges[-1]))
        assert not near or len(near[0]) < len(boxes[0])
        every = inside_boxes(flat, boxes)
        assert np.array_equal(inside_boxes(flat, near), every)
        some += int(every.any())
    assert some > 0
    xy = rng.uniform(2.0, 9.0, (4000, 2))
    yaws = np.arctan2(3.5 - xy[:, 1], 6.0 - xy[:, 0]) + rng.normal(0, 0.3, len(xy))
    many = sees_whole_from(xy, yaws, FACE, DEFAULT_ROBOT)
    poses = [Pose2D(*p, t) for p, t in zip(xy, yaws, strict=True)]
    each = np.array([sees_whole(pose, FACE, DEFAULT_ROBOT) for pose in poses])
    assert np.array_equal(many, each)
    assert many.any() and (~many).sum() > len(xy) / 4  # it does rule poses out


def test_by_the_belief_a_look_weighs_what_it_settles_of_the_targets_place():
    """Weighed by the belief over the target's place, a point is worth the probability
    on the unseen floor it sees, and a telling face adds its candidate's weight."""
    from kbsearch.search.inspection import TargetPlaces

    voxels = VoxelMap((9.0, 7.0))
    density = np.zeros(voxels.shape[:2])
    density[60:, :] = 0.1 / density[60:, :].size  # 0.1 on the floor beyond x = 6 m
    here = Pose2D(1.0, 1.0, 0.0)
    floor = TargetPlaces(density, top=0.4)
    points = inspection_points(np.random.default_rng(0), voxels, here, places=floor)
    assert 0 < points[0].weight <= 0.1
    assert points[0].pose.x > 6.0 - DEFAULT_ROBOT.max_range and np.cos(points[0].pose.yaw) > 0
    told = TargetPlaces(density, top=0.4, face_weights=(0.9,))
    telling = inspection_points(np.random.default_rng(0), voxels, here, targets=[FACE], places=told)
    assert sees_whole(telling[0].pose, FACE, DEFAULT_ROBOT)
    assert 0.9 <= telling[0].weight <= 1.0  # the nearest view that tells it: its own floor aside
    assert all(p.weight <= 0.1 for p in telling[1:])  # the face counts once


def test_the_floor_a_chosen_point_sees_counts_for_no_other():
    """Two views that see the same floor settle it once: after the first, the second
    point is the one that sees floor no point chosen sees, and each point's weight is
    the chance that it locates the target where the points before it did not."""
    from kbsearch.search.inspection import FloorSeen, InspectionSettings, _choose

    a, b, c = Pose2D(1.0, 1.0, 0.0), Pose2D(3.0, 1.0, 0.0), Pose2D(5.0, 5.0, 0.0)
    # a and b both see cells 0 and 1 (0.3 each); c sees cell 2 alone (0.2).
    floor = FloorSeen(
        3, np.array([0, 0, 1, 1, 2]), np.array([0, 1, 0, 1, 2]), np.array([0.3] * 4 + [0.2])
    )
    weights = floor.gains()
    assert np.allclose(weights, [0.6, 0.6, 0.2])
    settings = InspectionSettings(count=2)
    tells = [frozenset()] * 3
    counted_twice = _choose([a, b, c], weights, tells, [], [], settings)
    assert [p.pose for p in counted_twice] == [a, b]  # without the floor, b's 0.6 again
    chosen = _choose([a, b, c], weights, tells, [], [], settings, floor=floor)
    assert [p.pose for p in chosen] == [a, c]
    assert np.allclose([p.weight for p in chosen], [0.6, 0.2])


def test_a_rounds_chances_hold_no_more_than_the_belief():
    """Five points that all see the one place the target may be share its probability:
    their chances add up to what the belief holds there, not five times it."""
    from kbsearch.search.inspection import TargetPlaces

    voxels = VoxelMap((9.0, 7.0))
    density = np.zeros(voxels.shape[:2])
    density[44:46, 34:36] = 0.5 / 4  # 0.5 on a 0.2 m square at (4.5, 3.5)
    places = TargetPlaces(density, top=0.4)
    points = inspection_points(
        np.random.default_rng(0), voxels, Pose2D(1.0, 1.0, 0.0), places=places
    )
    assert len(points) == 5 and points[0].weight > 0.4
    assert sum(p.weight for p in points) <= 0.5 + 1e-9


def test_a_robot_walled_in_by_what_the_bumper_felt_has_no_point_away_until_it_forgets():
    voxels = VoxelMap((9.0, 7.0))
    here = Pose2D(4.5, 3.5, 0.0)
    for angle in np.linspace(0, 2 * np.pi, 24, endpoint=False):  # felt all round, 0.45 m off
        voxels.mark_obstacle(4.5 + 0.45 * np.cos(angle), 3.5 + 0.45 * np.sin(angle))
    walled = inspection_points(np.random.default_rng(0), voxels, here)
    assert walled and walled_in(walled, here)
    voxels.forget_felt()
    free = inspection_points(np.random.default_rng(0), voxels, here)
    assert not walled_in(free, here)


def test_a_gap_closed_only_by_what_the_bumper_felt_shuts_the_robot_out_until_it_forgets():
    """A wall across the map with a 1 m gap: a bump in the gap leaves a mark across it,
    which keeps the robot out of the far side for good unless it is forgotten (search06
    seeds 0 and 1 in a first version of re-routing). A mark in the open shuts nothing."""
    from kbsearch.search.inspection import shut_out_by_felt

    voxels = VoxelMap((9.0, 7.0))
    voxels.hits[45, :, 1:8] = 1  # a wall seen at x = 4.5 m ...
    voxels.hits[45, 30:40] = 0  # ... with a gap at y = 3 to 4 m
    here = Pose2D(2.0, 3.5, 0.0)
    assert not shut_out_by_felt(voxels, here)
    voxels.mark_obstacle(2.0, 5.5)  # in the open
    assert not shut_out_by_felt(voxels, here)
    voxels.mark_obstacle(4.5, 3.5)  # in the gap
    assert shut_out_by_felt(voxels, here)
    voxels.forget_felt()
    assert not shut_out_by_felt(voxels, here)


def test_a_face_out_of_range_of_a_camera_is_out_of_its_sight_whatever_its_heading():
    """``in_range`` passes every face ``in_sight`` sees, and stops those too far off."""
    rng = np.random.default_rng(5)
    square = np.array([[0, 0, 0], [0.4, 0, 0], [0.4, 0, 0.4], [0, 0, 0.4]]) - [0.2, 0, 0]
    faces, eyes = [], []
    for _ in range(150):
        turn = rng.uniform(-np.pi, np.pi)
        c, s = np.cos(turn), np.sin(turn)
        turned = square @ np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
        faces.append(turned + [*rng.uniform(0, 9, 2), 0.1])
        eyes.append(Pose2D(*rng.uniform(0, 9, 2), 0.0))
    sights = ranges = 0
    for at in eyes[:20]:
        eye = np.array([at.x, at.y, DEFAULT_ROBOT.camera_height])
        near = in_range(eye, np.stack(faces))
        for corners, ok in zip(faces, near, strict=True):
            camera = _camera_facing(at, corners.mean(axis=0), DEFAULT_ROBOT.camera_height)
            seen = in_sight(camera, DEFAULT_ROBOT.intrinsics(), corners)
            assert ok or not seen
            sights, ranges = sights + seen, ranges + ok
    assert 0 < sights < ranges < 20 * len(faces)
