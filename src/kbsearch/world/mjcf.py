"""Build the MJCF of a scenario: floor, walls, lights, containers, objects and the robot.

Each object is built from its shape in the library: every face is a thin
slab in its own colour, its outer side in the face's plane, over a neutral
grey core (for shapes whose faces all lie on their bounding box).
"""

from xml.sax.saxutils import quoteattr

import numpy as np

from kbsearch.geometry import Pose2D
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import Scenario

SLAB = 0.002  # m, thickness of a face slab: thin enough that its edge is sub-pixel
WALL_HEIGHT, WALL_THICKNESS = 1.0, 0.1
CONTAINER_RGBA = "0.55 0.56 0.58 1"
WALL_RGBA = "0.42 0.42 0.45 1"
CORE_RGBA = "0.62 0.62 0.60 1"


def _f(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in np.atleast_1d(values))


def _yaw_quat(yaw: float) -> str:
    return _f([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)])


def _rgba(hex_rgb: str) -> str:
    h = hex_rgb.lstrip("#")
    return _f([int(h[i : i + 2], 16) / 255 for i in (0, 2, 4)] + [1.0])


def object_body(
    index: int, shape_name: str, pose: Pose2D, library: ShapeLibrary, palette: dict[str, str]
) -> str:
    """Return the <body> of one object: a slab per face, and a core for box shapes."""
    shape = library[shape_name]
    lines = [
        f'    <body name="obj{index}" pos="{_f([pose.x, pose.y, 0])}" quat="{_yaw_quat(pose.yaw)}">'
    ]
    for j, face in enumerate(shape.faces):
        centre = face.placement.position - face.normal() * SLAB / 2
        lines.append(
            f'      <geom name="obj{index}_face{j}" type="box" '
            f'size="{_f([face.width / 2, face.height / 2, SLAB / 2])}" pos="{_f(centre)}" '
            f'quat="{_f(face.placement.quaternion)}" rgba="{_rgba(palette[face.colour])}"/>'
        )
    if shape.is_box():
        lo, hi = shape.bounds()
        lines.append(
            f'      <geom name="obj{index}_core" type="box" '
            f'size="{_f((hi - lo) / 2 - SLAB)}" pos="{_f((hi + lo) / 2)}" '
            f'rgba="{CORE_RGBA}"/>'
        )
    lines.append("    </body>")
    return "\n".join(lines)


def build_mjcf(
    scenario: Scenario,
    library: ShapeLibrary,
    palette: dict[str, str],
    robot: RobotSpec = DEFAULT_ROBOT,
) -> str:
    """Return the MJCF text of the scenario's world."""
    w, h = scenario.aoi
    fovy = robot.fov_vertical_deg
    body = [
        f"<mujoco model={quoteattr('kbsearch-' + scenario.name)}>",
        '  <compiler angle="radian"/>',
        '  <option timestep="0.01"/>',
        "  <visual>",
        '    <global offwidth="1280" offheight="960"/>',
        '    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>',
        '    <map znear="0.02" zfar="50"/>',
        "  </visual>",
        "  <asset>",
        '    <texture name="grid" type="2d" builtin="checker" rgb1="0.80 0.79 0.76" '
        'rgb2="0.74 0.73 0.70" width="64" height="64"/>',
        f'    <material name="floor" texture="grid" texrepeat="{_f([w, h])}" specular="0"/>',
        "  </asset>",
        "  <worldbody>",
        f'    <light name="sun" pos="{_f([w / 2, h / 2, 8])}" dir="0 0 -1" directional="true" '
        'diffuse="0.45 0.45 0.45" specular="0 0 0" castshadow="false"/>',
        f'    <geom name="floor" type="plane" pos="{_f([w / 2, h / 2, 0])}" '
        f'size="{_f([w / 2 + 1, h / 2 + 1, 0.1])}" material="floor" contype="0" conaffinity="0"/>',
    ]
    t = WALL_THICKNESS
    walls = [
        ([w / 2, -t / 2], [w / 2 + t, t / 2]),
        ([w / 2, h + t / 2], [w / 2 + t, t / 2]),
        ([-t / 2, h / 2], [t / 2, h / 2 + t]),
        ([w + t / 2, h / 2], [t / 2, h / 2 + t]),
    ]
    for i, (pos, half) in enumerate(walls):
        body.append(
            f'    <geom name="wall{i}" type="box" pos="{_f(pos + [WALL_HEIGHT / 2])}" '
            f'size="{_f(half + [WALL_HEIGHT / 2])}" rgba="{WALL_RGBA}"/>'
        )
    for i, ob in enumerate(scenario.obstacles):
        sx, sy, sz = ob.size
        body.append(
            f'    <geom name="container{i}" type="box" '
            f'pos="{_f([ob.pose.x, ob.pose.y, sz / 2])}" quat="{_yaw_quat(ob.pose.yaw)}" '
            f'size="{_f([sx / 2, sy / 2, sz / 2])}" rgba="{CONTAINER_RGBA}"/>'
        )
    for i, obj in enumerate(scenario.objects):
        body.append(object_body(i, obj.shape, obj.pose, library, palette))
    clearance = 0.01
    body += [
        '    <body name="robot" pos="0 0 0">',
        '      <joint name="robot_x" type="slide" axis="1 0 0"/>',
        '      <joint name="robot_y" type="slide" axis="0 1 0"/>',
        '      <joint name="robot_yaw" type="hinge" axis="0 0 1" ref="0"/>',
        f'      <geom name="robot_base" type="cylinder" '
        f'size="{_f([robot.radius, robot.height / 2])}" '
        f'pos="{_f([0, 0, clearance + robot.height / 2])}" rgba="0.15 0.15 0.18 1" '
        'contype="1" conaffinity="1"/>',
        f'      <camera name="rgbd" pos="{_f([0.05, 0, robot.camera_height])}" '
        f'xyaxes="0 -1 0 0 0 1" fovy="{fovy:g}"/>',
        "    </body>",
        "  </worldbody>",
        "</mujoco>",
    ]
    return "\n".join(body) + "\n"
