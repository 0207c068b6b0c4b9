"""Face detection: synthetic frames with known rectangles, odd frames, and rendered frames."""

import numpy as np
import pytest

from kbsearch.experiment.bench_perception import Tally, figures, score_world
from kbsearch.geometry import Pose, corner_error, matrix_to_quaternion
from kbsearch.loading import open_scenario
from kbsearch.perception import FaceDetector
from kbsearch.resources import sim_dir
from kbsearch.robot import Intrinsics, RGBDFrame
from kbsearch.tolerances import KB
from kbsearch.world.sim import SimulatedWorld

PALETTE = {
    "red": "#d62728",
    "green": "#2ca02c",
    "blue": "#1f4fd6",
    "yellow": "#f2d80f",
    "magenta": "#d62ad0",
    "cyan": "#17c8d9",
    "orange": "#f57f0e",
}
K = Intrinsics(290.0, 290.0, 160.0, 120.0, 320, 240)
# The camera at (0, 0, 0.5) looks along +x: OpenCV x = -y, y = -z, z = +x in the world.
CAMERA = Pose(
    np.array([0.0, 0.0, 0.5]),
    matrix_to_quaternion(np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], float)),
)


def synthetic(rects, wall_x=4.0, noise=0.0, rng=None):
    """Ray-cast axis-aligned rectangles facing the camera (planes x = const) and a grey wall.

    Each rect is (x, y0, y1, z0, z1, rgb); nearer ones hide farther ones.
    """
    vs, us = np.mgrid[0 : K.height, 0 : K.width]
    ry = -((us + 0.5 - K.cx) / K.fx)  # world y per metre of x
    rz = -((vs + 0.5 - K.cy) / K.fy)
    depth = np.full((K.height, K.width), wall_x, np.float32)
    rgb = np.full((K.height, K.width, 3), 128, np.uint8)
    for x, y0, y1, z0, z1, colour in sorted(rects, key=lambda r: -r[0]):
        y, z = ry * x, 0.5 + rz * x
        inside = (y >= y0) & (y <= y1) & (z >= z0) & (z <= z1) & (x < depth)
        depth[inside] = x
        rgb[inside] = colour
    if noise:
        depth = depth + rng.normal(scale=noise, size=depth.shape).astype(np.float32)
    return RGBDFrame(rgb, depth, K, CAMERA, 0.0)


def hex_rgb(name):
    h = PALETTE[name]
    return tuple(int(h[i : i + 2], 16) for i in (1, 3, 5))


@pytest.fixture
def detector():
    return FaceDetector(PALETTE, np.random.default_rng(0))


def test_a_rectangle_comes_back_within_a_centimetre(detector):
    frame = synthetic(
        [(2.0, -0.3, 0.2, 0.1, 0.7, hex_rgb("red"))], noise=0.005, rng=np.random.default_rng(1)
    )
    [face] = detector.detect(frame)
    truth = np.array([[2.0, 0.2, 0.1], [2.0, -0.3, 0.1], [2.0, -0.3, 0.7], [2.0, 0.2, 0.7]])
    assert face.colour == "red" and face.complete
    assert corner_error(face.corners, truth) < 0.01
    assert abs(face.width - 0.5) < 0.02 and abs(face.height - 0.6) < 0.02
    np.testing.assert_allclose(face.normal, [-1, 0, 0], atol=0.02)  # towards the camera
    # counter-clockwise as seen from the camera: (c1 - c0) x (c3 - c0) points at it
    assert (
        np.dot(
            np.cross(face.corners[1] - face.corners[0], face.corners[3] - face.corners[0]),
            [-1, 0, 0],
        )
        > 0
    )


def test_an_occluded_face_is_incomplete(detector):
    frame = synthetic(
        [(2.0, -0.3, 0.2, 0.1, 0.7, hex_rgb("blue")), (1.2, 0.0, 0.5, 0.0, 0.9, (120, 120, 120))]
    )  # a grey post in front
    [face] = detector.detect(frame)
    assert face.colour == "blue" and not face.complete


def test_a_face_cut_by_the_image_border_is_incomplete(detector):
    frame = synthetic([(1.5, -2.0, 0.2, 0.1, 0.7, hex_rgb("green"))])
    [face] = detector.detect(frame)
    assert not face.complete


def test_a_thin_strip_and_a_face_at_the_range_limit_are_incomplete(detector):
    """A strip 8 cm wide (what a blend of two colours makes at their edge) and a face
    whose corners lie 4.4 m away, at the edge of the camera's 4.5 m, are reported but not
    complete; the same face at 3 m is."""
    strip = synthetic([(2.0, -0.04, 0.04, 0.1, 0.5, hex_rgb("orange"))])
    assert [f.complete for f in detector.detect(strip)] == [False]
    far = synthetic([(4.4, -0.3, 0.3, 0.1, 0.6, hex_rgb("red"))], wall_x=6.0)
    assert [f.complete for f in detector.detect(far)] == [False]
    near = synthetic([(3.0, -0.3, 0.3, 0.1, 0.6, hex_rgb("red"))], wall_x=6.0)
    assert [f.complete for f in detector.detect(near)] == [True]


def test_a_face_at_the_near_range_limit_is_incomplete(detector):
    """The camera measures no depth nearer than 0.5 m, so a face whose corners lie at
    0.52 m may run on where no depth is; at 0.7 m it is seen whole."""
    face = (-0.1, 0.1, 0.42, 0.58, hex_rgb("yellow"))
    assert [f.complete for f in detector.detect(synthetic([(0.52, *face)]))] == [False]
    assert [f.complete for f in detector.detect(synthetic([(0.7, *face)]))] == [True]


def turned(x, width, turn_deg, z0=0.1, z1=0.5, colour="red", wall_x=6.0):
    """Ray-cast one vertical rectangle centred at (x, 0), turned ``turn_deg`` from facing
    the camera about its vertical axis, before a grey wall."""
    vs, us = np.mgrid[0 : K.height, 0 : K.width]
    ry, rz = -((us + 0.5 - K.cx) / K.fx), -((vs + 0.5 - K.cy) / K.fy)
    t = np.radians(turn_deg)
    normal = np.array([-np.cos(t), np.sin(t)])  # towards the camera, in the floor plane
    along = np.array([np.sin(t), np.cos(t)])
    depth = x * normal[0] / (normal[0] + ry * normal[1])  # the ray (1, ry, rz) meets the plane
    u = (depth - x) * along[0] + depth * ry * along[1]
    z = 0.5 + rz * depth
    inside = (np.abs(u) <= width / 2) & (z >= z0) & (z <= z1) & (depth > 0) & (depth < wall_x)
    rgb = np.full((K.height, K.width, 3), 128, np.uint8)
    rgb[inside] = hex_rgb(colour)
    return RGBDFrame(rgb, np.where(inside, depth, wall_x).astype(np.float32), K, CAMERA, 0.0)


def test_a_face_seen_far_and_at_a_grazing_angle_is_incomplete(detector):
    """One pixel of a face 3 m away, turned 75 degrees, spans 4 cm of its width: more than
    half the KB's size tolerance, so its width could be off by more than the tolerance and
    it is not complete. Turned 30 degrees, or 1.2 m away, a pixel spans under 2 cm: the
    face is complete, and its width within the KB's tolerance."""
    assert [f.complete for f in detector.detect(turned(3.0, 0.4, 75))] == [False]
    for x, turn in ((3.0, 30), (1.2, 75)):
        [face] = detector.detect(turned(x, 0.4, turn))
        assert face.complete and abs(face.width - 0.4) <= KB["size_tolerance"], face.width


def test_two_faces_of_one_colour_side_by_side(detector):
    frame = synthetic(
        [(2.0, -0.6, -0.1, 0.1, 0.5, hex_rgb("cyan")), (3.0, 0.1, 0.6, 0.1, 0.5, hex_rgb("cyan"))]
    )
    faces = detector.detect(frame)
    assert len(faces) == 2 and all(f.complete for f in faces)


def test_grey_surfaces_give_no_faces(detector):
    assert detector.detect(synthetic([(2.0, -0.3, 0.2, 0.1, 0.7, (90, 92, 95))])) == []


@pytest.mark.parametrize(
    "frame",
    [
        RGBDFrame(
            np.full((240, 320, 3), 200, np.uint8),
            np.full((240, 320), np.nan, np.float32),
            K,
            CAMERA,
            0.0,
        ),
        RGBDFrame(
            np.zeros((240, 320, 3), np.uint8), np.full((240, 320), 2.0, np.float32), K, CAMERA, 0.0
        ),
    ],
)
def test_odd_frames_give_no_faces(detector, frame):
    assert detector.detect(frame) == []


def test_a_wall_at_twenty_centimetres(detector):
    frame = synthetic([(0.2, -5, 5, -5, 5, hex_rgb("red"))])
    frame = RGBDFrame(frame.rgb, np.where(frame.depth < 0.5, np.nan, frame.depth), K, CAMERA, 0)
    assert detector.detect(frame) == []


def test_nan_depth_pixels_are_handled(detector):
    frame = synthetic([(2.0, -0.3, 0.2, 0.1, 0.7, hex_rgb("orange"))])
    depth = frame.depth.copy()
    depth[::7, ::5] = np.nan
    [face] = detector.detect(RGBDFrame(frame.rgb, depth, K, CAMERA, 0.0))
    assert face.colour == "orange"


def test_rendered_frames_against_ground_truth():
    # The benchmark's harness on a small sample; margins the full benchmark supports.
    rng = np.random.default_rng(3)
    tally = Tally()
    for number in (4, 8):
        loaded = open_scenario(sim_dir() / "scenarios" / "paper" / f"s{number}.yaml")
        with SimulatedWorld(loaded.scenario, loaded.library, loaded.palette, rng) as world:
            score_world(world, FaceDetector(loaded.palette, rng), rng, 60, tally)
    result = figures(tally)
    assert result["complete_detections"] >= 5
    assert result["precision"] >= 0.9
    assert result["false_faces_off_objects"] == 0
    assert result["median_corner_error_m"] < 0.02
