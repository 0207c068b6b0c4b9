"""What perception reports: coloured rectangles seen in one RGB-D view."""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose


@dataclass(frozen=True)
class ObservedFace:
    """A coloured rectangle found in one view.

    Attributes:
        colour: palette name, such as ``"red"``.
        corners: (4, 3) world-frame corners (m), counter-clockwise as seen
            from the visible side.
        normal: outward unit normal, towards the camera.
        width: length (m) of the edge from corner 0 to corner 1.
        height: length (m) of the edge from corner 0 to corner 3.
        complete: whether all four edges were really seen.
        view: the camera pose (OpenCV axes) in the world, if known.
        time: mission time (s) of the capture.
    """

    colour: str
    corners: np.ndarray
    normal: np.ndarray
    width: float
    height: float
    complete: bool = True
    view: Pose | None = None
    time: float = 0.0

    @classmethod
    def from_corners(cls, colour: str, corners, complete: bool = True, **kwargs) -> "ObservedFace":
        """Build a face from its four corners, deriving normal, width and height."""
        c = np.asarray(corners, dtype=float).reshape(4, 3)
        n = np.cross(c[1] - c[0], c[3] - c[0])
        norm = np.linalg.norm(n)
        normal = n / norm if norm > 0 else n
        width = float(np.linalg.norm(c[1] - c[0]))
        height = float(np.linalg.norm(c[3] - c[0]))
        return cls(colour, c, normal, width, height, complete, **kwargs)
