"""Inspection points and the search problem."""

import logging

import numpy as np

from kbsearch.collision import ShapeCollider
from kbsearch.geometry import Pose2D
from kbsearch.inspection import inspection_points, sees_whole
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.mapping import VoxelMap
from kbsearch.planning.search import build_search_problem, write_problem
from kbsearch.robot import Intrinsics
from kbsearch.world.spec import DEFAULT_ROBOT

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
