"""Why faces go unexplained: each held against the true world, and the KB's time per quarter."""

import numpy as np
import pytest

from kbsearch.geometry import Pose, Pose2D
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.mission.executive import _per_quarter
from kbsearch.mission.unexplained import causes, diagnose, true_faces
from kbsearch.observations import ObservedFace
from kbsearch.world.scenario import PlacedObject

CAMERA = Pose(np.array([6.0, 3.0, 0.55]), np.array([1.0, 0.0, 0.0, 0.0]))


@pytest.fixture(scope="module")
def faces():
    """The true faces of two TargetBoxes side by side, fronts facing +x at x = 4.25."""
    library = queries.shape_library(KnowledgeBase())
    objects = [
        PlacedObject("TargetBox", Pose2D(4.0, 3.0, 0.0)),
        PlacedObject("TargetBox", Pose2D(4.0, 3.3, 0.0)),
    ]
    return true_faces(objects, library)


def front(faces, k=0):
    return [f for f in faces if f.face == "TargetBox_front"][k]


def seen(corners, colour="red"):
    return ObservedFace.from_corners(colour, corners)


def test_a_face_as_true_is_put_down_to_the_test_that_stopped_it(faces):
    truth = front(faces)
    assert diagnose(1.0, seen(truth.corners), "passed", CAMERA, faces)["cause"] == "belief"
    entry = diagnose(1.0, seen(truth.corners), "contradicted", CAMERA, faces)
    assert entry["cause"] == "contradicted" and entry["true_face"] == "TargetBox_front"
    assert entry["corner_error_m"] == 0.0 and entry["range_m"] == pytest.approx(1.75, abs=0.05)


def test_a_part_taken_for_a_whole_two_faces_merged_and_no_face_at_all(faces):
    truth = front(faces)
    part = truth.corners.copy()
    part[1] = part[0] + 0.6 * (part[1] - part[0])
    part[2] = part[3] + 0.6 * (part[2] - part[3])
    assert diagnose(1.0, seen(part), "size", CAMERA, faces)["cause"] == "partial"
    both = truth.corners.copy()  # out to the far edge of its neighbour's front
    both[np.isclose(both[:, 1], 3.15), 1] = 3.45
    assert diagnose(1.0, seen(both), "size", CAMERA, faces)["cause"] == "merged"
    wall = truth.corners + [0.0, 0.0, 1.0]
    assert diagnose(1.0, seen(wall), "floor", CAMERA, faces)["cause"] == "no-true-face"
    yellow = diagnose(1.0, seen(truth.corners, "yellow"), "size", CAMERA, faces)
    assert yellow["cause"] == "no-true-face"
    assert causes([{"cause": "belief"}, {"cause": "partial"}, {"cause": "belief"}]) == {
        "partial": 1,
        "belief": 2,
    }


def test_kb_time_per_observation_is_taken_per_quarter_of_the_observations():
    views = [(10, 0.01), (10, 0.01), (0, 0.005), (10, 0.02), (10, 0.04)]
    assert _per_quarter(views) == [1.0, 1.0, 2.5, 4.0]
    assert _per_quarter([(2, 0.1), (1, 0.1)]) == []
