"""The belief state: scene generation (Algorithm 1), merging, pruning, the cap, bad input."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kbsearch.errors import CallbackError
from kbsearch.geometry import Pose, Pose2D, matrix_to_quaternion, pose_from_2d
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.kb.belief import Belief
from kbsearch.kb.callbacks import GeometryContext
from kbsearch.observations import ObservedFace
from kbsearch.robot import DEFAULT_ROBOT
from kbsearch.visibility import OccluderView, predicted_faces


@pytest.fixture
def library(kb):
    return queries.shape_library(kb)


@pytest.fixture
def belief(kb, library):
    return Belief(kb, library, "TargetBox", (9.0, 7.0))


def seen(library, shape, pose, side, rng=None, noise=0.0):
    """An observed face made from the truth: the world corners of one face, plus noise."""
    face = next(f for f in library[shape].faces if f.iri.endswith("_" + side))
    corners = pose_from_2d(pose).apply(face.corners())
    if rng is not None:
        corners = corners + rng.normal(scale=noise, size=corners.shape)
    return ObservedFace.from_corners(face.colour, corners)


def camera_looking_at(point, from_xy):
    """A camera pose (OpenCV axes) at 0.55 m, at from_xy, looking at point."""
    eye = np.array([*from_xy, 0.55])
    forward = np.array(point) - eye
    forward[2] = 0
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0, 0, 1])
    down = np.cross(forward, right)
    return Pose(eye, matrix_to_quaternion(np.column_stack([right, down, forward])))


def scene_shapes(belief):
    return sorted(tuple(sorted(name for name, _ in scene)) for scene in belief.scenes())


def test_a_shared_face_gives_a_scene_per_shape_and_the_telling_face_leaves_one(belief, library):
    pose = Pose2D(4.0, 3.0, 0.3)
    belief.add_view(
        [seen(library, "TargetBox", pose, "left")], camera_looking_at([4, 3, 0.2], [3.5, 5.0])
    )
    assert scene_shapes(belief) == [("TargetBox",), ("TwinBlueFront",), ("TwinOrange",)]
    belief.add_view(
        [seen(library, "TargetBox", pose, "front")], camera_looking_at([4, 3, 0.2], [6.0, 3.5])
    )
    assert scene_shapes(belief) == [("TargetBox",), ("TwinOrange",)]
    belief.add_view(
        [seen(library, "TargetBox", pose, "right")], camera_looking_at([4, 3, 0.2], [4.5, 1.0])
    )
    assert scene_shapes(belief) == [("TargetBox",)]
    located = belief.target_location()
    assert located is not None and np.hypot(located.x - 4.0, located.y - 3.0) < 0.02


def part_of(face: ObservedFace, share: float) -> ObservedFace:
    """The first ``share`` of a face along its width, as seen past an edge of the image."""
    c = face.corners.copy()
    c[1] = c[0] + share * (c[1] - c[0])
    c[2] = c[3] + share * (c[2] - c[3])
    return ObservedFace.from_corners(face.colour, c, complete=False)


def test_faces_seen_only_in_part_tell_the_twins_apart(belief, library):
    """A face seen in part prunes no scene by being unseen, but it contradicts the
    scenes whose object has a face of another colour where it lies."""
    pose = Pose2D(4.0, 3.0, 0.3)
    belief.add_view(
        [seen(library, "TargetBox", pose, "left")], camera_looking_at([4, 3, 0.2], [3.5, 5.0])
    )
    assert scene_shapes(belief) == [("TargetBox",), ("TwinBlueFront",), ("TwinOrange",)]
    right = part_of(seen(library, "TargetBox", pose, "right"), 0.4)  # yellow, not orange
    belief.add_view([right], camera_looking_at([4, 3, 0.2], [4.5, 1.0]))
    assert scene_shapes(belief) == [("TargetBox",), ("TwinBlueFront",)]
    front = part_of(seen(library, "TargetBox", pose, "front"), 0.6)  # red, not blue
    belief.add_view([front], camera_looking_at([4, 3, 0.2], [6.0, 3.5]))
    assert scene_shapes(belief) == [("TargetBox",)]


def test_a_part_seen_first_keeps_its_twin_from_being_made(belief, library):
    pose = Pose2D(4.0, 3.0, 0.3)
    right = part_of(seen(library, "TargetBox", pose, "right"), 0.5)
    belief.add_view([right], camera_looking_at([4, 3, 0.2], [4.5, 1.0]))
    assert belief.scene_count() == 0  # a part alone makes no scene
    belief.add_view(
        [seen(library, "TargetBox", pose, "left")], camera_looking_at([4, 3, 0.2], [3.5, 5.0])
    )
    assert scene_shapes(belief) == [("TargetBox",), ("TwinBlueFront",)]


def test_the_same_face_twice_merges_and_does_not_double(belief, library):
    pose = Pose2D(4.0, 3.0, 0.0)
    rng = np.random.default_rng(0)
    for _ in range(3):
        belief.add_view(
            [seen(library, "GreenCube", pose, "front", rng, 0.005)],
            camera_looking_at([4, 3, 0.2], [6.0, 3.0]),
        )
    # Upright, a green 0.4 m square is the cube's front or its back (one world: the cube
    # turned half round looks the same), or the crate's front: two scenes, after the first
    # view and after the third.
    assert belief.scene_count() == len(belief.scenes()) == 2
    assert belief.unexplained_faces() == 0


def test_an_unknown_colour_and_nan_corners_are_ignored(belief, library):
    good = seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.0), "left")
    nan = ObservedFace.from_corners("red", np.full((4, 3), np.nan))
    odd = ObservedFace.from_corners("chartreuse", good.corners)
    update = belief.add_view([nan, odd, good], camera_looking_at([4, 3, 0.2], [4.0, 5.0]))
    assert update.ignored == 2 and update.faces == 1 and belief.scene_count() == 3


def test_a_face_no_scene_survives_keeps_the_belief(belief, library):
    belief.add_view(
        [seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.0), "left")],
        camera_looking_at([4, 3, 0.2], [4.0, 5.0]),
    )
    before = scene_shapes(belief)
    # A red face cutting right through the box: every candidate collides.
    inside = ObservedFace.from_corners(
        "red", [[4.0, 2.85, 0.0], [4.0, 3.15, 0.0], [4.0, 3.15, 0.4], [4.0, 2.85, 0.4]]
    )
    update = belief.add_view([inside], camera_looking_at([4, 3, 0.2], [5.5, 3.0]))
    assert update.unexplained == 1 and scene_shapes(belief) == before
    assert belief.unexplained_faces() == 1
    [(face, why)] = update.rejected
    assert why == "passed" and np.allclose(face.corners, inside.corners)  # the scenes refused it


def test_an_unexplained_face_says_which_test_stopped_its_match(belief, library):
    """A red face of a size no shape has fails at "size"; a red front where a yellow face
    was seen before, on the same plane, fails at "contradicted"."""
    camera = camera_looking_at([4, 3, 0.2], [5.5, 3.0])
    front = seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.0), "front")
    odd = dataclasses.replace(part_of(front, 0.3), complete=True)
    assert [why for _, why in belief.add_view([odd], camera).rejected] == ["size"]
    yellow = dataclasses.replace(part_of(front, 0.6), colour="yellow", complete=False)
    belief.add_view([yellow], camera)
    assert [why for _, why in belief.add_view([front], camera).rejected] == ["contradicted"]


def test_visibility_prunes_a_scene_whose_face_was_not_seen(belief, library):
    pose = Pose2D(4.0, 3.0, 0.0)
    belief.add_view(
        [seen(library, "TargetBox", pose, "left")], camera_looking_at([4, 3, 0.2], [4.0, 5.0])
    )
    # From +x every candidate's front (red or blue) should be seen whole; the red is seen.
    belief.add_view(
        [seen(library, "TargetBox", pose, "front")], camera_looking_at([4.25, 3, 0.2], [6.3, 3.0])
    )
    assert "TwinBlueFront" not in {n for s in belief.scenes() for n, _ in s}
    # A view of nothing where the box must show its back: every scene would go, so none does.
    before = belief.scene_count()
    update = belief.add_view([], camera_looking_at([3.75, 3, 0.2], [1.8, 3.0]))
    assert update.pruned == 0 and belief.scene_count() == before


def test_one_view_of_the_map_serves_every_scene_as_the_map_itself_would(library):
    """The map's voxels as one camera sees them are made once and serve the scenes of a
    view: each scene's own objects still do not hide their own faces, and the others'
    voxels, and a wall, still do."""
    box, k = library["TargetBox"], DEFAULT_ROBOT.intrinsics()
    here, there = pose_from_2d(Pose2D(4.0, 3.0, 0.0)), pose_from_2d(Pose2D(4.0, 4.2, 0.0))

    def skin(pose):
        """The map's voxels on a box: a grid over each face, 8 cm outside it."""
        points = []
        for corners in box.face_corners:
            c = pose.apply(corners)
            out = np.cross(c[1] - c[0], c[3] - c[0])
            out *= np.sign(out @ (c.mean(axis=0) - pose.position)) / np.linalg.norm(out)
            for u, v in np.ndindex(5, 5):
                a, b = 0.1 + 0.2 * u, 0.1 + 0.2 * v
                points.append(c[0] + a * (c[1] - c[0]) + b * (c[3] - c[0]) + 0.08 * out)
        return np.array(points)

    wall = [[5.0, y, z] for y in np.arange(2.6, 3.45, 0.1) for z in np.arange(0.05, 0.6, 0.1)]
    occupied = np.concatenate([skin(here), skin(there), wall])
    camera = camera_looking_at([4.0, 3.6, 0.2], [6.5, 3.6])
    view = OccluderView(camera, k, occupied)
    scenes = [[(box, here)], [(box, there)], [(box, here), (box, there)], []]
    shared = [predicted_faces(camera, k, objects, view) for objects in scenes]
    assert shared == [predicted_faces(camera, k, objects, occupied) for objects in scenes]
    # the wall hides the front of the box behind it, not that of the other
    assert shared == [[], [(0, 1)], [(1, 1)], []]
    # the KB's callback keeps a view for the same camera and the same map only
    assert view.made_for(camera, k, occupied)
    assert not view.made_for(camera, k, occupied.copy())
    assert not view.made_for(camera_looking_at([4.0, 3.6, 0.2], [6.5, 3.5]), k, occupied)


def three_boxes_apart(belief, library):
    """Three green sides 2 m apart, each of three shapes: three places that do not touch."""
    for k in range(3):
        belief.add_view(
            [seen(library, "TargetBox", Pose2D(2.0 + 2.0 * k, 3.0, 0.0), "left")],
            camera_looking_at([2.0 + 2.0 * k, 3, 0.2], [2.0 + 2.0 * k, 5.0]),
        )


def test_places_that_do_not_touch_are_factors_not_a_cross_product(belief, library):
    three_boxes_apart(belief, library)
    assert [len(ways) for ways in belief.factors()] == [3, 3, 3]
    assert belief.scene_count() == 27 and belief.exact()
    scenes = belief.scenes()
    assert len({tuple(scene) for scene in scenes}) == 27
    assert all(len(scene) == 3 for scene in scenes)
    assert belief.scenes(limit=4) == scenes[:4]
    rows = belief.kb.ask("is_scene(S)")
    assert len(rows) == 27


def test_the_cap_drops_ways_of_a_factor_and_says_so(kb, library):
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0), max_scenes=2)
    three_boxes_apart(belief, library)
    assert [len(ways) for ways in belief.factors()] == [2, 2, 2]
    assert belief.scene_count() == 8 and not belief.exact()


def test_a_callback_exception_names_the_callback(kb, library):
    broken = dataclasses.replace(GeometryContext.of(library), collider=None)  # no collision test
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0), geometry=broken)
    belief.add_view(
        [seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.0), "left")],
        camera_looking_at([4, 3, 0.2], [4.0, 5.0]),
    )
    with pytest.raises(CallbackError) as caught:  # near enough that the two may touch
        belief.add_view(
            [seen(library, "TargetBox", Pose2D(4.45, 3.0, 0.0), "left")],
            camera_looking_at([4.45, 3, 0.2], [4.45, 5.0]),
        )
    assert caught.value.callback == "py_collide"


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10_000))
def test_the_true_world_survives_noisy_observations_and_no_scene_collides(seed):
    # hypothesis runs many examples per test: rebuild the belief for each one.
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    kb.reset()
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0))
    rng = np.random.default_rng(seed)
    names = ["TargetBox", "TwinOrange", "RedPost", "GreenCube", "StepL"]
    world = [
        (
            names[i],
            Pose2D(1.5 + 2.0 * i, float(rng.uniform(1.5, 5.5)), float(rng.uniform(-np.pi, np.pi))),
        )
        for i in range(4)
    ]
    for _ in range(8):
        shape, pose = world[int(rng.integers(len(world)))]
        face = library[shape].faces[int(rng.integers(len(library[shape].faces)))]
        corners = pose_from_2d(pose).apply(face.corners())
        noisy = corners + rng.normal(scale=0.006, size=corners.shape)
        outward = face.normal()[:2] if abs(face.normal()[2]) < 0.5 else np.array([1.0, 0.0])
        eye = corners.mean(axis=0)[:2] + 2.0 * (
            outward
            @ np.array(
                [[np.cos(pose.yaw), np.sin(pose.yaw)], [-np.sin(pose.yaw), np.cos(pose.yaw)]]
            )
        )
        belief.add_view(
            [ObservedFace.from_corners(face.colour, noisy)],
            camera_looking_at(corners.mean(axis=0), eye),
        )
    collider = belief.geometry.collider
    truth_kept = False
    for scene in belief.scenes():
        posed = [(library[n].iri, pose_from_2d(p)) for n, p in scene]
        for i in range(len(posed)):
            for j in range(i + 1, len(posed)):
                assert not collider.collide(*posed[i], *posed[j])
        truth_kept |= all(
            any(n == s and np.hypot(p.x - q.x, p.y - q.y) < 0.1 for n, p in scene)
            for s, q in world
            if any(n == s for n, _ in scene)
        )
    assert truth_kept or not belief.exact()
    rows = kb.ask(
        "observed_face_complete(F), \\+ unexplained_face(F), "
        "is_scene(S), \\+ (scene_object(S, O), face_used_by(F, O))"
    )
    assert rows == []  # every scene explains every complete face it took in


def test_a_belief_wedged_by_a_false_face_is_rebuilt(belief, library):
    """A part of the target's green side taken for a whole (0.41 m wide) fits only the
    GreenCube and the LongCrate; the true side, seen whole again and again, then collides
    with them in every scene. After the third time, the scenes are rebuilt with the best
    supported face first, and the target is among them."""
    pose = Pose2D(4.0, 3.0, 0.3)
    left = seen(library, "TargetBox", pose, "left")
    false = dataclasses.replace(part_of(left, 0.82), complete=True)
    camera = camera_looking_at([4, 3, 0.2], [3.5, 5.0])
    belief.add_view([false], camera)
    assert "TargetBox" not in {n for scene in belief.scenes() for n, _ in scene}
    for _ in range(2):
        assert belief.add_view([left], camera).unexplained == 1
    assert belief.revisions == 0
    belief.add_view([left], camera)
    assert belief.revisions == 1
    shapes = {n for scene in belief.scenes() for n, _ in scene}
    assert "TargetBox" in shapes and "LongCrate" not in shapes
    belief.add_view([left], camera)  # explained now: no second rebuild
    assert belief.revisions == 1


def test_an_unexplained_face_whose_place_is_seen_consistently_fades(belief, library, kb):
    """A part of the target's green side taken for a whole, after the whole side placed
    the target: it fits only shapes that collide with the target, so it is unexplained.
    Each later view whose whole side, taken in, lies over it halves and thirds its weight:
    three such sightings between views of the whole weigh 1/3 + 1/2 + 1 and rebuild
    nothing, where three in a row weigh 3 and rebuild the scenes."""
    pose = Pose2D(4.0, 3.0, 0.3)
    left = seen(library, "TargetBox", pose, "left")
    false = dataclasses.replace(part_of(left, 0.82), complete=True)
    camera = camera_looking_at([4, 3, 0.2], [3.5, 5.0])
    belief.add_view([left], camera)
    for _ in range(2):
        assert belief.add_view([false], camera).rejected[0][1] == "passed"
        assert belief.add_view([left], camera).unexplained == 0
    belief.add_view([false], camera)
    weights = sorted(r["W"] for r in kb.ask("unexplained_face_weight(_, W)"))
    assert weights == pytest.approx([1 / 3, 1 / 2, 1])
    assert belief.revisions == 0
    for _ in range(2):
        belief.add_view([false], camera)
    assert belief.revisions == 1  # 1/3 + 1/2 + 1 + 1 + 1 >= 3


def test_an_unexplained_face_the_camera_saw_through_fades(kb, library):
    """A side floating 1 m above the floor is unexplained. A later view whose rays pass
    through the map just behind it (the frame's passes there grow) halves its weight;
    a view that passes nothing there leaves it."""
    from kbsearch.mapping import VoxelMap

    voxels = VoxelMap((9.0, 7.0))
    geometry = GeometryContext.of(library, voxels)
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0), geometry=geometry)
    floating = seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.3), "left")
    floating = dataclasses.replace(floating, corners=floating.corners + [0.0, 0.0, 1.0])
    camera = camera_looking_at([4, 3, 1.2], [3.5, 5.0])
    assert belief.add_view([floating], camera).unexplained == 1

    def weight():
        return kb.ask_one("unexplained_face_weight(_, W)")["W"]

    belief.add_view([], camera)
    assert weight() == 1.0
    centre, normal = floating.corners.mean(axis=0), floating.normal
    behind = np.floor((centre - 1.5 * voxels.resolution * normal) / voxels.resolution)
    voxels.passes[tuple(behind.astype(int))] += 1  # one frame saw through it
    belief.add_view([], camera)
    assert weight() == 0.5
    belief.add_view([], camera)
    assert weight() == 0.5


def test_a_rebuild_keeps_the_target_where_the_wedged_face_leaves_it(belief, library):
    """Far from a wedged face (the belief wedged by a false face, as above), the target's
    telling side placed it, and a false face over it, seen twice, stayed unexplained. The
    rebuild replays the wedged face, then the faces that placed the target, then the rest
    by support: the target's candidate is kept and the false face, seen more often than
    the side, stays unexplained."""
    wedge = Pose2D(2.0, 2.0, 0.3)
    left = seen(library, "TargetBox", wedge, "left")
    camera = camera_looking_at([2, 2, 0.2], [1.5, 4.0])
    belief.add_view([dataclasses.replace(part_of(left, 0.82), complete=True)], camera)
    there = Pose2D(7.0, 5.0, 0.0)
    beside = camera_looking_at([7, 5, 0.2], [7.0, 3.0])
    belief.add_view([seen(library, "TargetBox", there, "right")], beside)
    false = dataclasses.replace(
        part_of(seen(library, "TargetBox", there, "left"), 0.82), complete=True
    )
    for _ in range(2):
        assert belief.add_view([false], camera_looking_at([7, 5, 0.2], [7.0, 7.0])).unexplained
    for _ in range(3):
        belief.add_view([left], camera)
    assert belief.revisions == 1
    near = [p for p in belief.target_candidates() if np.hypot(p.x - 7.0, p.y - 5.0) < 0.1]
    assert near, belief.target_candidates()


def test_a_scene_count_beyond_64_bits_is_reported_at_the_largest(kb, library):
    """Forty boxes apart, each seen by the green side three shapes share: 3^40 scenes as
    40 factors, more than a 64-bit integer holds. The KB counts them exactly; Python,
    which pyswip gives no larger integer, gets the largest."""
    belief = Belief(kb, library, "TargetBox", (30.0, 20.0))
    for k in range(40):
        pose = Pose2D(0.8 + 1.1 * (k % 25), 1.5 + 3.0 * (k // 25), 0.0)
        face = seen(library, "TargetBox", pose, "left")
        update = belief.add_view(
            [face], camera_looking_at([pose.x, pose.y, 0.2], [pose.x, pose.y + 2])
        )
    assert update.scenes == belief.scene_count() == 2**63 - 1
    assert belief.largest_factor() == 3 and belief.exact()
    assert kb.holds("\\+ \\+ (scene_count(N), N =:= 3^40)")  # N never comes to Python


def test_a_face_no_shape_fits_rebuilds_nothing(belief, library):
    """A side floating 1 m above the floor fits no shape standing on it: unexplained each
    time it is seen, in any belief, so no sighting rebuilds the scenes."""
    floating = seen(library, "TargetBox", Pose2D(4.0, 3.0, 0.3), "left")
    floating = dataclasses.replace(floating, corners=floating.corners + [0.0, 0.0, 1.0])
    camera = camera_looking_at([4, 3, 1.2], [3.5, 5.0])
    for _ in range(6):
        update = belief.add_view([floating], camera)
        assert update.unexplained == 1 and [why for _, why in update.rejected] == ["floor"]
    assert belief.revisions == 0


def test_a_face_seen_in_part_may_be_the_target_by_the_share_of_shapes_of_its_colour(
    belief, library
):
    from kbsearch.kb.belief import TargetHypothesis

    pose = Pose2D(4.0, 3.0, 0.3)
    green = part_of(seen(library, "TargetBox", pose, "left"), 0.5)
    orange = part_of(seen(library, "TwinOrange", Pose2D(7.0, 5.0, 0.0), "right"), 0.5)
    belief.add_view([green, orange], camera_looking_at([4, 3, 0.2], [3.5, 5.0]))
    unseen = [TargetHypothesis("unexplored", 1.0, 1.0, 0.8, area=2.0)]
    targets, weights = belief.face_target_weights(unseen)
    assert len(targets) == 2  # no scene: no candidate, two faces seen in part
    by_colour = dict(zip(["green", "orange"], weights, strict=True))
    with_green = [s for s in library.values() if any(f.colour == "green" for f in s.faces)]
    assert by_colour["green"] == pytest.approx(0.8 / len(with_green))
    assert by_colour["orange"] == 0.0  # TargetBox has no orange face


def test_the_latest_faces_seen_in_part_are_the_last_made_whatever_the_stores_order(belief, library):
    """The store may give triples in another order than they were made (a large store
    did, and not the same in two runs): the latest faces seen in part are still the last
    made."""
    parts = [
        part_of(seen(library, "TargetBox", Pose2D(1.0 + 0.5 * k, 3.0, 0.0), "front"), 0.5)
        for k in range(14)
    ]
    belief.add_view(parts, camera_looking_at([4.5, 3.0, 0.2], [4.5, 6.5]))
    rows = belief.kb.ask(
        "is_observed_face(F), \\+ observed_face_complete(F), kb_individual_number(F, N)"
    )
    assert len(rows) == 14
    first = min(rows, key=lambda r: r["N"])["F"]
    # The first face made goes to the end of the store's order; its number stays.
    belief.kb.tell(
        "kb_abox_graph(G), rdf_retractall(%p, rdf:type, kbs:'ObservedFace'), "
        "rdf_assert(%p, rdf:type, kbs:'ObservedFace', G)",
        first,
        first,
    )
    assert belief.kb.ask("is_observed_face(F)")[-1]["F"] == first
    xs = sorted(round(float(t[0][:, 0].min()), 2) for t in belief.face_targets(recent=12))
    assert xs == [round(float(p.corners[:, 0].min()), 2) for p in parts[2:]]
