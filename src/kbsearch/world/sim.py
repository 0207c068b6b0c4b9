"""The MuJoCo robot: RGB-D capture, motion with contact checks, a clock, and ground truth.

Frames: the world is right-handed, z up; the camera frame reported in an
RGBDFrame follows OpenCV (x right, y down, z forward), converted here from
MuJoCo's camera axes (x right, y up, looking along -z).
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from kbsearch.geometry import Pose, Pose2D, inside_convex, matrix_to_quaternion
from kbsearch.robot import DEFAULT_ROBOT, FollowResult, Intrinsics, RGBDFrame, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.model import build_spec
from kbsearch.world.scenario import Scenario

_MJ_TO_CV = np.diag([1.0, -1.0, -1.0])


NEAR_CLIP_M = 0.01  # m from the camera: MuJoCo draws nothing nearer


def _hidden_share(seg: np.ndarray, uv: np.ndarray, geom: int, inset: float = 1.0) -> float:
    """The share of pixels inside a convex outline (uv, pixels), ``inset`` pixels in from
    it, where the segmentation shows something other than ``geom``."""
    lo = np.maximum(np.floor(uv.min(axis=0)).astype(int), 0)
    hi = np.minimum(np.ceil(uv.max(axis=0)).astype(int), [seg.shape[1], seg.shape[0]])
    us, vs = np.meshgrid(np.arange(lo[0], hi[0]) + 0.5, np.arange(lo[1], hi[1]) + 0.5)
    inner = inside_convex(uv, np.stack([us.ravel(), vs.ravel()], axis=1), inset)
    if not inner.any():
        return 0.0
    shown = seg[lo[1] : hi[1], lo[0] : hi[0]].ravel()[inner]
    return float(np.mean(shown != geom))


def depth_sigma(z: np.ndarray) -> np.ndarray:
    """Kinect-like depth noise (m) at depth z (m), after Nguyen et al. 2012."""
    return 0.0012 + 0.0019 * (z - 0.4) ** 2


@dataclass(frozen=True)
class FaceSighting:
    """Ground truth: how much of one face the camera sees."""

    object_index: int
    face_index: int  # into the shape's faces
    pixels: int  # pixels of the face in the segmentation render
    complete: bool  # all of it in the image, in range, facing the camera and unoccluded


def _wrap(angle: float) -> float:
    return float((angle + np.pi) % (2 * np.pi) - np.pi)


class SimulatedWorld:
    """A scenario in MuJoCo, with the robot in it. Implements kbsearch.robot.Robot."""

    def __init__(
        self,
        scenario: Scenario,
        library: ShapeLibrary,
        palette: dict[str, str],
        rng: np.random.Generator,
        spec: RobotSpec = DEFAULT_ROBOT,
    ):
        self.scenario, self.library, self.spec, self.rng = scenario, library, spec, rng
        self.model = build_spec(scenario, library, palette, spec).compile()
        # MuJoCo's near clipping plane is a share of the model's extent: 0.3 m in the
        # paper's worlds, 1 m in a 30 x 20 m one. What lies nearer is not drawn, and the
        # camera would see through it to the inside of its far side. A fixed centimetre
        # leaves the near surface in the depth image (where the range rule drops it).
        self.model.vis.map.znear = NEAR_CLIP_M / self.model.stat.extent
        self.data = mujoco.MjData(self.model)
        self._qpos = [self.model.joint(n).qposadr[0] for n in ("robot_x", "robot_y", "robot_yaw")]
        self._robot_geom = self.model.geom("robot_base").id
        self._camera = self.model.camera("robot_rgbd").id
        self._renderer = mujoco.Renderer(self.model, spec.height_px, spec.width)
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        self._time = 0.0
        self._set_pose(scenario.robot_start)

    # ---- the Robot protocol ----------------------------------------------------

    def pose(self) -> Pose2D:
        q = self.data.qpos
        return Pose2D(
            float(q[self._qpos[0]]), float(q[self._qpos[1]]), _wrap(float(q[self._qpos[2]]))
        )

    def clock(self) -> float:
        return self._time

    def capture(self) -> RGBDFrame:
        """Render RGB and metric depth (noisy by default); the robot dwells for it."""
        self._time += self.spec.dwell
        return self.scan()

    def scan(self) -> RGBDFrame:
        """Render RGB and metric depth (noisy by default) from the robot's camera, now."""
        rgb, depth = self.render_rgbd()
        invalid = (depth < self.spec.min_range) | (depth > self.spec.max_range)
        if self.spec.depth_noise:
            depth = depth + self.rng.normal(size=depth.shape).astype(np.float32) * depth_sigma(
                depth
            ).astype(np.float32)
        depth[invalid] = np.nan  # judged on the true depth: noise does not bring the sky in
        return RGBDFrame(
            rgb, depth.astype(np.float32), self.intrinsics(), self.camera_pose(), self._time
        )

    def follow(self, path: list[Pose2D]) -> FollowResult:
        """Drive along ``path``: turn towards each pose, drive straight, then turn to its yaw.

        Contacts are checked at steps of at most ``spec.collision_step``; a
        blocked move stops at the last free pose. A step is blocked where the
        robot's body goes deeper into something than it was: a robot that
        touches an object (its body a few mm in it) may drive away from it, or
        along it, but not into it.
        """
        driven = 0.0
        for index, goal in enumerate(path):
            here = self.pose()
            delta = np.array([goal.x - here.x, goal.y - here.y])
            distance = float(np.linalg.norm(delta))
            if distance > 1e-6:
                heading = float(np.arctan2(delta[1], delta[0]))
                self._turn_to(heading)
                depth = self._penetration()  # by what the robot touches
                steps = max(1, int(np.ceil(distance / self.spec.collision_step)))
                for k in range(1, steps + 1):
                    t = k / steps
                    pose = Pose2D(here.x + t * delta[0], here.y + t * delta[1], heading)
                    previous = self.pose()
                    self._set_pose(pose)
                    now = self._penetration()
                    if any(d > depth.get(g, 0.0) + 1e-6 for g, d in now.items()):
                        self._set_pose(previous)
                        step = float(np.hypot(previous.x - here.x, previous.y - here.y))
                        self._time += step / self.spec.speed
                        return FollowResult(False, previous, index, driven + step)
                    depth = now  # out of something, it may not go back in
                driven += distance
                self._time += distance / self.spec.speed
            self._turn_to(goal.yaw)
        return FollowResult(True, self.pose(), None, driven)

    # ---- rendering and geometry -----------------------------------------------

    def intrinsics(self) -> Intrinsics:
        return self.spec.intrinsics()

    def camera_pose(self) -> Pose:
        """The camera frame (OpenCV axes) in the world."""
        rotation = self.data.cam_xmat[self._camera].reshape(3, 3) @ _MJ_TO_CV
        return Pose(self.data.cam_xpos[self._camera].copy(), matrix_to_quaternion(rotation))

    def render_rgbd(self) -> tuple[np.ndarray, np.ndarray]:
        """Render noise-free RGB (uint8) and depth (float32 m) from the robot's camera."""
        r = self._renderer
        r.update_scene(self.data, camera=self._camera)
        rgb = r.render().copy()
        r.enable_depth_rendering()
        r.update_scene(self.data, camera=self._camera)
        depth = r.render().astype(np.float32)
        r.disable_depth_rendering()
        return rgb, depth

    def render_segmentation(self) -> np.ndarray:
        """(H, W) geom ids seen by the camera, -1 for none. For tests and scoring only."""
        r = self._renderer
        r.enable_segmentation_rendering()
        r.update_scene(self.data, camera=self._camera)
        seg = r.render()
        r.disable_segmentation_rendering()
        ids = seg[..., 0].copy()
        ids[seg[..., 1] != int(mujoco.mjtObj.mjOBJ_GEOM)] = -1
        return ids

    def in_contact(self) -> bool:
        """Whether the robot's base touches anything."""
        return bool(self._penetration())

    def _penetration(self) -> dict[int, float]:
        """How deep (m) the robot's base is in each geom it touches."""
        mujoco.mj_forward(self.model, self.data)
        depth: dict[int, float] = {}
        for i in range(self.data.ncon):
            c = self.data.contact[i]
            if self._robot_geom in (c.geom1, c.geom2) and c.dist < 0:
                other = c.geom2 if c.geom1 == self._robot_geom else c.geom1
                depth[other] = max(depth.get(other, 0.0), -float(c.dist))
        return depth

    def teleport(self, pose: Pose2D) -> None:
        """Put the robot at ``pose`` without moving through the world or using time."""
        self._set_pose(pose)

    # ---- ground truth -------------------------------------------------------------

    def face_geom(self, object_index: int, face_index: int) -> int:
        return self.model.geom(f"obj{object_index}_face{face_index}").id

    def visible_faces(self, max_hidden: float = 0.01) -> list[FaceSighting]:
        """Ground truth: every face the camera sees, and whether it sees all of it.

        A face is complete when it faces the camera, lies in the range and in the
        image, and the segmentation render shows it at every pixel inside its
        projected outline (pixels within one of the outline excepted, and up to
        ``max_hidden`` of the rest, for the rasteriser's rounding).
        """
        seg = self.render_segmentation()
        counts = np.bincount(seg[seg >= 0].ravel(), minlength=self.model.ngeom)
        camera = self.camera_pose()
        k = self.intrinsics()
        world_to_cam = np.linalg.inv(camera.matrix())
        out = []
        for i, obj in enumerate(self.scenario.objects):
            shape = self.library[obj.shape]
            body = self.data.body(f"obj{i}")
            pose = Pose(body.xpos.copy(), body.xquat.copy())
            for j, face in enumerate(shape.faces):
                geom = self.face_geom(i, j)
                pixels = int(counts[geom])
                if pixels == 0:
                    continue
                corners = pose.apply(face.corners())
                cam = corners @ world_to_cam[:3, :3].T + world_to_cam[:3, 3]
                normal = pose.apply(face.normal()[None])[0] - pose.position
                facing = float(np.dot(normal, camera.position - corners.mean(axis=0))) > 0
                in_range = (cam[:, 2] >= self.spec.min_range).all() and (
                    np.linalg.norm(cam, axis=1) <= self.spec.max_range
                ).all()
                if (cam[:, 2] > 1e-6).all():
                    uv = cam[:, :2] / cam[:, 2:] * [k.fx, k.fy] + [k.cx, k.cy]
                    inside = (
                        (uv >= 1).all()
                        and (uv[:, 0] <= k.width - 1).all()
                        and (uv[:, 1] <= k.height - 1).all()
                    )
                    unhidden = inside and _hidden_share(seg, uv, geom) <= max_hidden
                else:
                    unhidden = False
                complete = bool(facing and in_range and unhidden)
                out.append(FaceSighting(i, j, pixels, complete))
        return out

    def close(self) -> None:
        self._renderer.close()

    def __enter__(self) -> "SimulatedWorld":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ---- internals -------------------------------------------------------------------

    def _set_pose(self, pose: Pose2D) -> None:
        q = self.data.qpos
        q[self._qpos[0]], q[self._qpos[1]], q[self._qpos[2]] = pose.x, pose.y, pose.yaw
        mujoco.mj_forward(self.model, self.data)

    def _turn_to(self, yaw: float) -> None:
        here = self.pose()
        turn = abs(_wrap(yaw - here.yaw))
        self._time += turn / self.spec.turn_rate
        self._set_pose(Pose2D(here.x, here.y, yaw))
