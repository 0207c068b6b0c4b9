"""Rigid poses and the SVD pose fit."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from kbsearch.geometry import (
    Pose,
    Pose2D,
    inside_convex,
    matrix_to_quaternion,
    pose_from_2d,
    quaternion_to_matrix,
    rigid_fit,
    width_across,
)

unit = st.floats(-1.0, 1.0, allow_nan=False)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_fit_recovers_a_random_pose_from_noisy_corners(seed):
    rng = np.random.default_rng(seed)
    truth = Pose(rng.uniform(-5, 5, size=3), random_rotation(rng))
    model = np.array([[0.0, -0.15, -0.2], [0.0, 0.15, -0.2], [0.0, 0.15, 0.2], [0.0, -0.15, 0.2]])
    seen = truth.apply(model) + rng.normal(scale=0.005, size=model.shape)
    fit = rigid_fit(model, seen)
    assert np.linalg.norm(fit.pose.position - truth.position) < 0.03
    angle = 2 * np.arccos(min(1.0, abs(float(np.dot(fit.pose.quaternion, truth.quaternion)))))
    assert angle < np.radians(5)
    assert fit.residual < 0.02


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_quaternion_matrix_round_trip(seed):
    q = random_rotation(np.random.default_rng(seed))
    back = matrix_to_quaternion(quaternion_to_matrix(q))
    assert min(np.linalg.norm(back - q), np.linalg.norm(back + q)) < 1e-9


def test_fit_is_a_rotation_never_a_reflection():
    model = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    mirrored = model * np.array([1, 1, -1])
    fit = rigid_fit(model, mirrored)
    assert np.isclose(np.linalg.det(quaternion_to_matrix(fit.pose.quaternion)), 1.0)
    assert fit.residual > 0.1


def test_floor_pose_turns_about_z():
    pose = pose_from_2d(Pose2D(1.0, 2.0, np.pi / 2))
    np.testing.assert_allclose(pose.apply([[1.0, 0.0, 0.0]]), [[1.0, 3.0, 0.0]], atol=1e-12)


def test_width_across_is_the_narrowest_extent_not_the_shortest_edge():
    rectangle = np.array([[0, 0], [10, 0], [10, 3], [0, 3]], float)
    assert np.isclose(width_across(rectangle), 3.0)
    # A sheared sliver, as a top face seen at a grazing angle: edges 10 and 2.8 long, 2 wide.
    sliver = np.array([[0, 0], [10, 0], [12, 2], [2, 2]], float)
    assert np.isclose(width_across(sliver), 2.0)
    assert np.isclose(width_across(np.roll(sliver[::-1], 1, axis=0)), 2.0)  # either winding


def test_inside_convex_with_an_inset_and_either_winding():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], float)
    points = np.array([[2, 2], [0.5, 2], [3.8, 3.8], [5, 2]], float)
    assert inside_convex(square, points).tolist() == [True, True, True, False]
    assert inside_convex(square[::-1], points, inset=1.0).tolist() == [True, False, False, False]
