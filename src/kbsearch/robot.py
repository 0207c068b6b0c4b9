"""The robot: its description (DESIGN.md's time model, the camera's model) and what the
executive needs of one: its pose, moving along a path, a camera and a clock.

The MuJoCo robot (kbsearch.world) is one implementation; a real robot or a
ROS bridge can be another. Nothing here imports mujoco.
"""

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from kbsearch.geometry import Pose, Pose2D


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in pixels (OpenCV convention: x right, y down, z forward)."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def matrix(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])


@dataclass(frozen=True)
class RGBDFrame:
    """One capture.

    Attributes:
        rgb: (H, W, 3) uint8.
        depth: (H, W) float32 metres along the camera's z axis; NaN where invalid.
        intrinsics: the camera's pinhole model.
        camera: the camera frame (OpenCV axes) in the world.
        time: mission time (s) of the capture.
    """

    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: Intrinsics
    camera: Pose
    time: float


@dataclass(frozen=True)
class FollowResult:
    """How a move went: ``completed``, or blocked at ``failed_step`` of the path."""

    completed: bool
    pose: Pose2D  # where the robot stands now
    failed_step: int | None = None  # index into the path of the pose it could not reach
    distance: float = 0.0  # metres driven
    closed_ahead: bool = False  # stopped, not blocked: the map closed the way ahead


@dataclass(frozen=True)
class RobotSpec:
    """A differential-drive base with an RGB-D camera at Kinect height.

    Lengths are metres, angles degrees (fields of view) or radians per
    second (turning), times seconds.
    """

    radius: float = 0.18
    height: float = 0.35
    camera_height: float = 0.55
    speed: float = 0.3  # m/s
    turn_rate: float = 0.8  # rad/s
    dwell: float = 1.0  # s at each capture
    fov_vertical_deg: float = 43.0  # the horizontal field follows from the 4:3 image
    min_range: float = 0.5
    max_range: float = 4.5
    width: int = 320
    height_px: int = 240
    depth_noise: bool = True
    collision_step: float = 0.05  # m between contact checks along a move

    def intrinsics(self) -> Intrinsics:
        """The camera's pinhole model: square pixels, the vertical field of view over the
        image height, the principal point at the image centre."""
        h, w = self.height_px, self.width
        f = (h / 2) / np.tan(np.radians(self.fov_vertical_deg) / 2)
        return Intrinsics(f, f, w / 2, h / 2, w, h)


#: The default robot (frozen, so it can be shared).
DEFAULT_ROBOT = RobotSpec()


class Robot(Protocol):
    def pose(self) -> Pose2D: ...

    def follow(self, path: list[Pose2D]) -> FollowResult: ...

    def capture(self) -> RGBDFrame:
        """A capture for inspection: the robot stops and dwells."""
        ...

    def scan(self) -> RGBDFrame:
        """The camera's stream, for mapping: no stop, no dwell."""
        ...

    def clock(self) -> float: ...
