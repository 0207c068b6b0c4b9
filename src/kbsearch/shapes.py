"""Shapes as plain values: what the world, collision and visibility need of the library.

The library itself lives in the KB (kb/owl/shapes.ttl and any scenario
shapes); :func:`kbsearch.kb.queries.shape_library` reads it into these
values, so there is no second copy.
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

from kbsearch.geometry import Pose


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
