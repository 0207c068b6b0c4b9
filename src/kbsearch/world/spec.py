"""The robot and its camera, as numbers: DESIGN.md's time model (all configurable)."""

from dataclasses import dataclass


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


#: The default robot (frozen, so it can be shared).
DEFAULT_ROBOT = RobotSpec()
