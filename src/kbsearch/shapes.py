"""Shapes as plain values: what the world, collision and visibility need of the library.

The library itself lives in the KB (kb/owl/shapes.ttl and any scenario
shapes); :func:`kbsearch.kb.queries.shape_library` reads it into these
values, so there is no second copy.
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

from kbsearch.geometry import Pose, quaternion_to_matrix


class ShapeFace(NamedTuple):
    """One face of a shape, in the shape's object frame."""

    iri: str
    colour: str
    width: float
    height: float
    placement: Pose  # face frame: x along the width, y along the height, z outward

    def corners(self) -> np.ndarray:
        """Return the (4, 3) corners in the object frame, counter-clockwise from outside."""
        w, h = self.width / 2, self.height / 2
        local = np.array([[-w, -h, 0.0], [w, -h, 0.0], [w, h, 0.0], [-w, h, 0.0]])
        return self.placement.apply(local)

    def normal(self) -> np.ndarray:
        """Return the outward unit normal in the object frame."""
        return self.placement.apply(np.array([[0.0, 0.0, 1.0]]))[0] - self.placement.position


@dataclass(frozen=True, eq=False)
class Shape:
    """A rigid object type made of coloured rectangular faces."""

    name: str
    iri: str
    faces: tuple[ShapeFace, ...]

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Return the (min, max) corners of the axis-aligned box around the faces."""
        return self._bounds

    @cached_property
    def face_corners(self) -> tuple[np.ndarray, ...]:
        """Each face's (4, 3) corners in the object frame (``ShapeFace.corners``), once."""
        return tuple(face.corners() for face in self.faces)

    @cached_property
    def _bounds(self) -> tuple[np.ndarray, np.ndarray]:
        points = np.vstack([f.corners() for f in self.faces])
        lo, hi = points.min(axis=0), points.max(axis=0)
        lo.flags.writeable = hi.flags.writeable = False
        return lo, hi

    def footprint(self) -> np.ndarray:
        """Return the (4, 2) floor rectangle around the shape, in the object frame."""
        (x0, y0, _), (x1, y1, _) = self.bounds()
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])

    def is_box(self) -> bool:
        """Whether every face lies on the surface of the bounding box."""
        lo, hi = self.bounds()
        for face in self.faces:
            c = face.corners()
            if not any(
                np.allclose(c[:, k], lo[k], atol=1e-6) or np.allclose(c[:, k], hi[k], atol=1e-6)
                for k in range(3)
            ):
                return False
        return True


ShapeLibrary = dict[str, Shape]  # by name


def posed_boxes(objects: list[tuple[Shape, Pose]], grow: float = 0.0) -> tuple:
    """The bounding boxes of the distinct posed shapes (scenes share most of theirs), grown
    by ``grow``: (lo, hi) of shape (K, 3) in each object's frame, its rotation (K, 3, 3)
    and position (K, 3); () when there are none."""
    distinct = {}
    for shape, pose in objects:
        key = (shape.name, *np.round(pose.position, 3), *np.round(pose.quaternion, 3))
        distinct.setdefault(key, (shape, pose))
    if not distinct:
        return ()
    bounds = [shape.bounds() for shape, _ in distinct.values()]
    return (
        np.array([lo for lo, _ in bounds]) - grow,
        np.array([hi for _, hi in bounds]) + grow,
        np.array([quaternion_to_matrix(pose.quaternion) for _, pose in distinct.values()]),
        np.array([pose.position for _, pose in distinct.values()]),
    )


def boxes_near(boxes, centre: np.ndarray, reach: float) -> tuple:
    """The :func:`posed_boxes` that a point within ``reach`` of ``centre`` can lie in:
    those whose position is within ``reach`` and the box's own radius of it."""
    if not boxes:
        return ()
    lo, hi, rotation, position = boxes
    near = np.linalg.norm(position - centre, axis=1) <= reach + _radii(lo, hi) + 1e-6
    return (lo[near], hi[near], rotation[near], position[near]) if near.any() else ()


def _radii(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(K,) how far a point of each box can lie from its frame's origin."""
    return np.linalg.norm(np.maximum(np.abs(lo), np.abs(hi)), axis=1)


def inside_boxes(points: np.ndarray, boxes) -> np.ndarray:
    """(N,) whether each (N, 3) point lies in one of the :func:`posed_boxes`. Each box
    tests only the points within its radius along x and y (found by a search over the
    points sorted by x), in the same arithmetic as all of them at once."""
    inside = np.zeros(len(points), bool)
    if not boxes or not len(points):
        return inside
    lo, hi, rotation, position = boxes
    reach = _radii(lo, hi) + 1e-6
    order = np.argsort(points[:, 0], kind="stable")
    xs = points[order, 0]
    starts = np.searchsorted(xs, position[:, 0] - reach, side="left")
    ends = np.searchsorted(xs, position[:, 0] + reach, side="right")
    for k in range(len(lo)):
        near = order[starts[k] : ends[k]]
        near = near[np.abs(points[near, 1] - position[k, 1]) <= reach[k]]
        if len(near):
            offsets = (points[near] - position[k])[None]
            local = np.einsum("knd,kde->kne", offsets, rotation[k : k + 1])[0]
            inside[near] |= ((local >= lo[k]) & (local <= hi[k])).all(axis=1)
    return inside
