"""Collision tests between posed shapes, with python-fcl: the only code that imports fcl.

A shape's solid is the union of columns standing under its upward faces
(each from the floor to the face), which is exact for every shape in the
library and for any shape extruded up from the floor; a shape with no
upward face falls back to its bounding box. Solids are built once per
shape and shrunk by a millimetre so that touching objects do not collide;
poses are applied as transforms, never by rebuilding geometry.
"""

from functools import cache

import fcl
import numpy as np

from kbsearch.geometry import Pose, Pose2D, quaternion_to_matrix
from kbsearch.shapes import Shape

SHRINK = 0.001  # m


def shape_columns(shape: Shape) -> list[tuple[np.ndarray, np.ndarray]]:
    """Return (centre, half-extents) of the boxes whose union is the shape, in its frame."""
    boxes = []
    for face in shape.faces:
        if face.normal()[2] > 0.9:
            corners = face.corners()
            lo, hi = corners.min(axis=0), corners.max(axis=0)
            lo[2] = 0.0
            boxes.append(((lo + hi) / 2, (hi - lo) / 2))
    if not boxes:
        lo, hi = shape.bounds()
        boxes.append(((lo + hi) / 2, (hi - lo) / 2))
    return boxes


class ShapeCollider:
    """FCL solids of the library's shapes, cached by shape name."""

    def __init__(self, library: dict[str, Shape]):
        self.library = library

    @cache  # noqa: B019 - one collider per library, kept as long as the library
    def _solids(self, name: str):
        return [
            (centre, fcl.Box(*np.maximum(2 * half - 2 * SHRINK, 1e-4)))
            for centre, half in shape_columns(self.library[name])
        ]

    def _objects(self, name: str, pose: Pose):
        rotation = quaternion_to_matrix(pose.quaternion)
        return [
            fcl.CollisionObject(box, fcl.Transform(rotation, pose.position + rotation @ c))
            for c, box in self._solids(name)
        ]

    def collide(self, shape_a: str, pose_a: Pose, shape_b: str, pose_b: Pose) -> bool:
        """Whether two posed shapes overlap."""
        request = fcl.CollisionRequest()
        for a in self._objects(shape_a, pose_a):
            for b in self._objects(shape_b, pose_b):
                if fcl.collide(a, b, request, fcl.CollisionResult()):
                    return True
        return False

    def disc_collides(
        self,
        shape: str,
        pose: Pose,
        centre: Pose2D | np.ndarray,
        radius: float,
        height: float = 0.4,
    ) -> bool:
        """Whether a robot footprint (a vertical cylinder) at ``centre`` overlaps the shape."""
        x, y = (centre.x, centre.y) if isinstance(centre, Pose2D) else centre
        robot = fcl.CollisionObject(
            fcl.Cylinder(radius, height),
            fcl.Transform(np.eye(3), np.array([x, y, height / 2 + 0.01])),
        )
        request = fcl.CollisionRequest()
        return any(
            fcl.collide(robot, o, request, fcl.CollisionResult())
            for o in self._objects(shape, pose)
        )
