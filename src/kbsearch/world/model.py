"""Build the MuJoCo model of a scenario with ``mujoco.MjSpec``: floor, walls, lights,
containers, objects and the robot.

The robot is a static model, sim/robot/robot.xml, attached last with the prefix
``robot_`` (its body is ``robot_body``, its camera ``robot_rgbd``), with its sizes set
from the RobotSpec in use. Each object is built from its shape in the library:
every face is a thin slab in its own colour, its outer side in the face's plane,
over a neutral grey core (for shapes whose faces all lie on their bounding box).
Numbers are rounded to six significant digits, as the MJCF text the world was
first built from wrote them, so the same scenario renders the same pixels.
"""

import mujoco
import numpy as np

from kbsearch.geometry import Pose2D
from kbsearch.resources import sim_dir
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import Scenario

SLAB = 0.002  # m, thickness of a face slab: thin enough that its edge is sub-pixel
WALL_HEIGHT, WALL_THICKNESS = 1.0, 0.1
CONTAINER_RGBA = (0.55, 0.56, 0.58, 1.0)
WALL_RGBA = (0.42, 0.42, 0.45, 1.0)
CORE_RGBA = (0.62, 0.62, 0.60, 1.0)
CLEARANCE = 0.01  # m between the floor and the robot's base
BOX = mujoco.mjtGeom.mjGEOM_BOX


def _g(values) -> list[float]:
    """Six significant digits, as %.6g writes them."""
    return [float(f"{float(v):.6g}") for v in np.atleast_1d(values)]


def _yaw_quat(yaw: float) -> list[float]:
    return _g([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)])


def _rgba(hex_rgb: str) -> list[float]:
    h = hex_rgb.lstrip("#")
    return _g([int(h[i : i + 2], 16) / 255 for i in (0, 2, 4)] + [1.0])


def _box(parent, name: str, size, pos, rgba, quat=None) -> None:
    geom = parent.add_geom(name=name, type=BOX, size=_g(size), pos=_g(pos), rgba=list(rgba))
    if quat is not None:
        geom.quat = _g(quat)


def _object(world, index: int, shape_name: str, pose: Pose2D, library, palette) -> None:
    """One object: a slab per face, and a core for box shapes."""
    shape = library[shape_name]
    body = world.add_body(name=f"obj{index}", pos=_g([pose.x, pose.y, 0]), quat=_yaw_quat(pose.yaw))
    for j, face in enumerate(shape.faces):
        centre = face.placement.position - face.normal() * SLAB / 2
        size = [face.width / 2, face.height / 2, SLAB / 2]
        rgba = _rgba(palette[face.colour])
        _box(body, f"obj{index}_face{j}", size, centre, rgba, face.placement.quaternion)
    if shape.is_box():
        lo, hi = shape.bounds()
        _box(body, f"obj{index}_core", (hi - lo) / 2 - SLAB, (hi + lo) / 2, CORE_RGBA)


def _robot(robot: RobotSpec) -> mujoco.MjSpec:
    spec = mujoco.MjSpec.from_file(str(sim_dir() / "robot" / "robot.xml"))
    base = spec.geom("base")
    base.size = _g([robot.radius, robot.height / 2, 0])
    base.pos = _g([0, 0, CLEARANCE + robot.height / 2])
    camera = spec.camera("rgbd")
    camera.pos = _g([0.05, 0, robot.camera_height])
    camera.fovy = robot.fov_vertical_deg
    return spec


def build_spec(
    scenario: Scenario,
    library: ShapeLibrary,
    palette: dict[str, str],
    robot: RobotSpec = DEFAULT_ROBOT,
) -> mujoco.MjSpec:
    """Return the MjSpec of the scenario's world."""
    w, h = scenario.aoi
    spec = mujoco.MjSpec()
    spec.modelname = f"kbsearch-{scenario.name}"
    spec.compiler.degree = False
    spec.option.timestep = 0.01
    spec.visual.global_.offwidth, spec.visual.global_.offheight = 1280, 960
    spec.visual.headlight.ambient = [0.45, 0.45, 0.45]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.headlight.specular = [0.0, 0.0, 0.0]
    spec.visual.map.znear, spec.visual.map.zfar = 0.02, 50.0
    spec.add_texture(
        name="grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.80, 0.79, 0.76],
        rgb2=[0.74, 0.73, 0.70],
        width=64,
        height=64,
    )
    floor = spec.add_material(name="floor", texrepeat=_g([w, h]), specular=0.0)
    floor.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"
    world = spec.worldbody
    world.add_light(
        name="sun",
        pos=_g([w / 2, h / 2, 8]),
        dir=[0.0, 0.0, -1.0],
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        diffuse=[0.45, 0.45, 0.45],
        specular=[0.0, 0.0, 0.0],
        castshadow=False,
    )
    world.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        pos=_g([w / 2, h / 2, 0]),
        size=_g([w / 2 + 1, h / 2 + 1, 0.1]),
        material="floor",
        contype=0,
        conaffinity=0,
    )
    t = WALL_THICKNESS
    walls = [
        ([w / 2, -t / 2], [w / 2 + t, t / 2]),
        ([w / 2, h + t / 2], [w / 2 + t, t / 2]),
        ([-t / 2, h / 2], [t / 2, h / 2 + t]),
        ([w + t / 2, h / 2], [t / 2, h / 2 + t]),
    ]
    for i, (pos, half) in enumerate(walls):
        _box(world, f"wall{i}", half + [WALL_HEIGHT / 2], pos + [WALL_HEIGHT / 2], WALL_RGBA)
    for i, ob in enumerate(scenario.obstacles):
        sx, sy, sz = ob.size
        _box(
            world,
            f"container{i}",
            [sx / 2, sy / 2, sz / 2],
            [ob.pose.x, ob.pose.y, sz / 2],
            CONTAINER_RGBA,
            _yaw_quat(ob.pose.yaw),
        )
    for i, obj in enumerate(scenario.objects):
        _object(world, i, obj.shape, obj.pose, library, palette)
    spec.attach(_robot(robot), prefix="robot_", frame=world.add_frame())
    return spec
