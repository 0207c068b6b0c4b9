"""Rigid poses and the rigid fit of corresponding points (Kabsch/Umeyama by SVD).

Units are metres and radians. Quaternions are (w, x, y, z), as MuJoCo writes
them. This module imports nothing else from kbsearch.
"""

from typing import NamedTuple

import numpy as np


class Pose2D(NamedTuple):
    """A pose on the floor: x, y in metres and yaw in radians, in the world frame."""

    x: float
    y: float
    yaw: float


class Pose(NamedTuple):
    """A 6D pose: position (m) and unit quaternion (w, x, y, z)."""

    position: np.ndarray
    quaternion: np.ndarray

    def matrix(self) -> np.ndarray:
        """Return the 4x4 homogeneous transform."""
        t = np.eye(4)
        t[:3, :3] = quaternion_to_matrix(self.quaternion)
        t[:3, 3] = self.position
        return t

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Map (N, 3) points of this pose's frame into the parent frame."""
        points = np.asarray(points, dtype=float)
        return points @ quaternion_to_matrix(self.quaternion).T + self.position


class RigidFit(NamedTuple):
    """The best rigid transform from model points onto observed points."""

    pose: Pose
    residual: float  # root-mean-square distance (m) after the fit


def ramps(counts: np.ndarray) -> np.ndarray:
    """0, 1, ..., counts[0] - 1, 0, 1, ..., counts[1] - 1, ...: the step of each sample
    along its run, for runs of ``counts`` samples laid end to end."""
    counts = np.asarray(counts)
    return np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)


def pose_from_2d(pose: Pose2D, z: float = 0.0) -> Pose:
    """Return the 6D pose of a frame at ``pose`` on the floor, rotated by yaw about z."""
    half = pose.yaw / 2.0
    return Pose(np.array([pose.x, pose.y, z]), np.array([np.cos(half), 0.0, 0.0, np.sin(half)]))


def quaternion_to_matrix(q: np.ndarray) -> np.ndarray:
    """Return the rotation matrix of the unit quaternion (w, x, y, z)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quaternion(r: np.ndarray) -> np.ndarray:
    """Return the unit quaternion (w, x, y, z), with w >= 0, of a rotation matrix."""
    r = np.asarray(r, dtype=float)
    trace = np.trace(r)
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def rigid_fit(model: np.ndarray, observed: np.ndarray) -> RigidFit:
    """Fit the rotation and translation that best map ``model`` points onto ``observed``.

    Kabsch/Umeyama without scale: the SVD of the cross-covariance, with the
    reflection corrected.

    Args:
        model: (N, 3) points in the object frame, N >= 3 and not collinear.
        observed: (N, 3) corresponding points in the world frame.

    Returns:
        The pose of the object frame in the world and the RMS residual.
    """
    a = np.asarray(model, dtype=float)
    b = np.asarray(observed, dtype=float)
    if a.shape != b.shape or a.ndim != 2 or a.shape[1] != 3 or a.shape[0] < 3:
        raise ValueError(f"rigid_fit needs two (N, 3) arrays with N >= 3, got {a.shape}, {b.shape}")
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        raise ValueError("rigid_fit got non-finite points")
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    h = (a - ca).T @ (b - cb)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    t = cb - r @ ca
    residual = float(np.sqrt(np.mean(np.sum((a @ r.T + t - b) ** 2, axis=1))))
    return RigidFit(Pose(t, matrix_to_quaternion(r)), residual)


def _edge_normals(polygon: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The unit normals (E, 2) of a polygon's edges, turned to its inside, and the
    first vertex (E, 2) of each; edges of no length are left out."""
    edges = np.roll(polygon, -1, axis=0) - polygon
    lengths = np.linalg.norm(edges, axis=1)
    keep = lengths > 1e-12
    normals = np.stack([-edges[keep, 1], edges[keep, 0]], axis=1) / lengths[keep, None]
    area2 = np.dot(polygon[:, 0], np.roll(polygon[:, 1], -1)) - np.dot(
        polygon[:, 1], np.roll(polygon[:, 0], -1)
    )
    return (normals if area2 >= 0 else -normals), polygon[keep]


def corner_error(found: np.ndarray, truth: np.ndarray) -> float:
    """Mean corner distance (m) of two (4, 3) rectangles after the best cyclic shift of
    the found corners."""
    return min(
        float(np.linalg.norm(np.roll(found, k, axis=0) - truth, axis=1).mean()) for k in range(4)
    )


def width_across(polygon: np.ndarray) -> float:
    """The narrowest width of a convex polygon: for each edge, how far the polygon
    reaches from the edge's line; the least of those.

    Args:
        polygon: (N, 2) vertices in order, N >= 3 (pixels, say).
    """
    p = np.asarray(polygon, dtype=float)
    normals, starts = _edge_normals(p)
    if not len(normals):
        return 0.0
    reach = np.abs(p @ normals.T - np.sum(starts * normals, axis=1))  # (vertex, edge)
    return float(reach.max(axis=0).min())


def inside_convex(polygon: np.ndarray, points: np.ndarray, inset: float = 0.0) -> np.ndarray:
    """(M,) bool: which ``points`` (M, 2) lie inside a convex ``polygon`` (N, 2), at
    least ``inset`` in from each of its edges. Either winding."""
    p = np.asarray(polygon, dtype=float)
    normals, starts = _edge_normals(p)
    if not len(normals):
        return np.zeros(len(points), bool)
    depth = np.asarray(points, dtype=float) @ normals.T - np.sum(starts * normals, axis=1)
    return (depth >= inset).all(axis=1)
