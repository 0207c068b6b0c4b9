"""What the camera can see: which faces of a hypothesised scene it must see completely
(a z-buffer), and whether a face is whole in its view and clear of the map.

Faces are rasterised by dense point sampling into a low-resolution depth
buffer (a quarter of the camera's resolution by default), together with
the occupied voxels of the map as occluders. A face is *predicted* when all
of it lies well inside the image and the range, it faces the camera within
60 degrees, it is large enough to be detected (40 pixels across at full
resolution), and at most 3 % of its samples are hidden.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose, Pose2D, quaternion_to_matrix, ramps
from kbsearch.robot import Intrinsics, RobotSpec
from kbsearch.shapes import Shape, boxes_near, inside_boxes, posed_boxes


@dataclass(frozen=True)
class VisibilitySettings:
    scale: int = 4  # the z-buffer has 1/scale of the camera's pixels per side
    samples: int = 14  # per face side
    margin_px: float = 8.0  # full-resolution pixels kept clear of the image border
    min_across_px: float = 40.0
    max_angle_deg: float = 60.0
    depth_tolerance: float = 0.04  # m
    max_hidden: float = 0.03
    min_range: float = 0.5
    max_range: float = 4.3  # a little short of the camera's 4.5 m
    own_voxels: float = 0.15  # m: map voxels this near an object are its own, not occluders


def _project(points: np.ndarray, world_to_cam: np.ndarray, k: Intrinsics):
    cam = points @ world_to_cam[:3, :3].T + world_to_cam[:3, 3]
    z = cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = cam[:, :2] / z[:, None] * [k.fx, k.fy] + [k.cx, k.cy]
    return uv, z


class OccluderView:
    """The map's occupied voxels as one camera sees them, shared by the predictions of
    every scene from that camera: those within reach of a face it may predict, projected
    once, and for each object those that are its own (they must not hide its faces)."""

    def __init__(
        self,
        camera: Pose,
        intrinsics: Intrinsics,
        occupied: np.ndarray,
        settings: VisibilitySettings = VisibilitySettings(),
    ):
        self.camera, self.intrinsics, self.occupied = camera, intrinsics, occupied
        self.settings = settings
        # Only what lies within reach of a face that may be predicted can hide it: a face
        # is whole within max_range, and an occluder half a metre farther along the same
        # pixel's ray has the greater depth.
        self.reach = settings.max_range + 0.5
        off = occupied - camera.position
        self.points = occupied[np.einsum("ij,ij->i", off, off) <= self.reach**2]
        self.uv, self.z = _project(self.points, np.linalg.inv(camera.matrix()), intrinsics)
        self._own: dict[tuple, np.ndarray] = {}

    def __len__(self) -> int:
        return len(self.points)

    def made_for(self, camera: Pose, intrinsics: Intrinsics, occupied: np.ndarray) -> bool:
        """Whether this is the view of these very voxels by this camera."""
        return (
            occupied is self.occupied
            and intrinsics is self.intrinsics
            and np.array_equal(camera.position, self.camera.position)
            and np.array_equal(camera.quaternion, self.camera.quaternion)
        )

    def hiding(self, objects: list[tuple[Shape, Pose]]) -> np.ndarray:
        """(N,) which of the points may hide a face of ``objects``: all but their own."""
        own = np.zeros(len(self.points), bool)
        for shape, pose in objects:
            key = (shape.name, *pose.position, *pose.quaternion)
            if key not in self._own:
                # only a box within reach can hold one of the points
                boxes = posed_boxes([(shape, pose)], self.settings.own_voxels)
                near = boxes_near(boxes, self.camera.position, self.reach)
                self._own[key] = inside_boxes(self.points, near)
            own |= self._own[key]
        return ~own


def predicted_faces(
    camera: Pose,
    intrinsics: Intrinsics,
    objects: list[tuple[Shape, Pose]],
    occluders: np.ndarray | OccluderView | None = None,
    settings: VisibilitySettings = VisibilitySettings(),
) -> list[tuple[int, int]]:
    """Return (object index, face index) of every face the camera must see completely.

    Args:
        occluders: the map's occupied voxel centres, or an :class:`OccluderView` of them
            made for this camera and settings (to share among many calls).
    """
    s, k = settings, intrinsics
    world_to_cam = np.linalg.inv(camera.matrix())
    w, h = k.width // s.scale, k.height // s.scale
    zbuffer = np.full((h, w), np.inf)
    grid = (np.arange(s.samples) + 0.5) / s.samples
    uu, vv = (a.ravel()[None, :, None] for a in np.meshgrid(grid, grid))
    which = [(i, j) for i, (shape, _) in enumerate(objects) for j in range(len(shape.faces))]
    if which:  # every face's samples, projected and splatted at once
        posed = np.concatenate([_posed_corners(shape, pose) for shape, pose in objects])
        points = (
            posed[:, :1]
            + uu * (posed[:, 1] - posed[:, 0])[:, None]
            + vv * (posed[:, 3] - posed[:, 0])[:, None]
        )
        uv, z = _project(points.reshape(-1, 3), world_to_cam, k)
        _splat(zbuffer, uv / s.scale, z)
        n = points.shape[1]
        sampled = [
            (i, j, posed[f], uv[f * n : (f + 1) * n], z[f * n : (f + 1) * n])
            for f, (i, j) in enumerate(which)
        ]
    else:
        sampled = []
    if occluders is not None and len(occluders):
        view = occluders
        if not isinstance(view, OccluderView):
            view = OccluderView(camera, intrinsics, occluders, settings)
        hiding = view.hiding(objects)
        _splat(zbuffer, view.uv[hiding] / s.scale, view.z[hiding])
    # Faces plainly out of range or out of the image (by a pixel's slack, as the
    # projections are batched) are not in sight; the rest are tested one by one.
    if sampled:
        near = np.linalg.norm(posed - camera.position, axis=2).max(axis=1) <= s.max_range + 1e-6
        cuv, cz = _project(posed.reshape(-1, 3), world_to_cam, k)
        cuv, cz = cuv.reshape(-1, 4, 2), cz.reshape(-1, 4)
        with np.errstate(invalid="ignore"):
            inside = (
                (cz > s.min_range - 1e-6).all(axis=1)
                & (cuv >= s.margin_px - 1).all(axis=(1, 2))
                & (cuv[..., 0] <= k.width - s.margin_px + 1).all(axis=1)
                & (cuv[..., 1] <= k.height - s.margin_px + 1).all(axis=1)
            )
        sampled = [f for f, keep in zip(sampled, near & inside, strict=True) if keep]
    if not sampled:
        return []
    corners = np.stack([f[2] for f in sampled])
    uv, z = np.stack([f[3] for f in sampled]), np.stack([f[4] for f in sampled])
    px = np.clip((uv / s.scale).astype(int), [0, 0], [w - 1, h - 1])
    hidden = z > zbuffer[px[..., 1], px[..., 0]] + s.depth_tolerance
    seen = _in_sight(corners, world_to_cam, camera.position, k, s) & (
        hidden.mean(axis=1) <= s.max_hidden
    )
    return [f[:2] for f, keep in zip(sampled, seen, strict=True) if keep]


def _posed_corners(shape: Shape, pose: Pose) -> np.ndarray:
    """(F, 4, 3) the world corners of each of the shape's faces (``Pose.apply`` of each)."""
    rotation = quaternion_to_matrix(pose.quaternion).T
    return np.stack([corners @ rotation + pose.position for corners in shape.face_corners])


def in_sight(
    camera: Pose,
    intrinsics: Intrinsics,
    corners: np.ndarray,
    settings: VisibilitySettings = VisibilitySettings(),
) -> bool:
    """Whether the camera would see a face with these world corners completely if nothing
    hid it: well inside the image and the range, facing the camera, large enough to detect."""
    world_to_cam = np.linalg.inv(camera.matrix())
    return bool(_in_sight(corners[None], world_to_cam, camera.position, intrinsics, settings)[0])


def in_range(
    eye: np.ndarray, corners: np.ndarray, settings: VisibilitySettings = VisibilitySettings()
) -> np.ndarray:
    """(F,) whether each face of (F, 4, 3) world ``corners`` may be in range of a camera at
    ``eye``, whatever its heading: the faces :func:`in_sight` may see, and a hair more."""
    return np.linalg.norm(corners - eye, axis=2).max(axis=1) <= settings.max_range + 1e-6


def _in_sight(corners, world_to_cam, eye, k: Intrinsics, s: VisibilitySettings) -> np.ndarray:
    """(F,) :func:`in_sight` of each face of (F, 4, 3) world ``corners``."""
    cuv, cz = _project(corners.reshape(-1, 3), world_to_cam, k)
    cuv, cz = cuv.reshape(-1, 4, 2), cz.reshape(-1, 4)
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 3] - corners[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    view = eye - corners.mean(axis=1)
    across = np.minimum(
        np.linalg.norm(cuv[:, 1] - cuv[:, 0], axis=1), np.linalg.norm(cuv[:, 3] - cuv[:, 0], axis=1)
    )
    with np.errstate(invalid="ignore"):
        return (
            (cz >= s.min_range).all(axis=1)
            & (np.linalg.norm(corners - eye, axis=2) <= s.max_range).all(axis=1)
            & (cuv >= s.margin_px).all(axis=(1, 2))
            & (cuv[..., 0] <= k.width - s.margin_px).all(axis=1)
            & (cuv[..., 1] <= k.height - s.margin_px).all(axis=1)
            & (
                np.einsum("fd,fd->f", normal, view)
                >= np.cos(np.radians(s.max_angle_deg)) * np.linalg.norm(view, axis=1)
            )
            & (across >= s.min_across_px)
        )


def in_view_cone(
    camera: Pose, intrinsics: Intrinsics, shape: Shape, pose: Pose, max_range: float = 4.5
) -> bool:
    """Whether any part of a posed shape may be in the camera's view (a bounding-sphere test)."""
    lo, hi = shape.bounds()
    centre = pose.apply(((lo + hi) / 2)[None])[0]
    radius = float(np.linalg.norm(hi - lo) / 2)
    world_to_cam = np.linalg.inv(camera.matrix())
    x, y, z = world_to_cam[:3, :3] @ centre + world_to_cam[:3, 3]
    if z < -radius or np.linalg.norm([x, y, z]) > max_range + radius:
        return False
    k = intrinsics
    half_w = np.arctan2(k.width / 2, k.fx)
    half_h = np.arctan2(k.height / 2, k.fy)
    slack_w = np.arcsin(min(1.0, radius / max(np.hypot(x, z), 1e-6)))
    slack_h = np.arcsin(min(1.0, radius / max(np.hypot(y, z), 1e-6)))
    return abs(np.arctan2(x, z)) <= half_w + slack_w and abs(np.arctan2(y, z)) <= half_h + slack_h


def _splat(zbuffer: np.ndarray, uv: np.ndarray, z: np.ndarray) -> None:
    h, w = zbuffer.shape
    ok = (z > 0.05) & np.isfinite(uv).all(axis=1)
    px = uv[ok].astype(int)
    inside = (px[:, 0] >= 0) & (px[:, 0] < w) & (px[:, 1] >= 0) & (px[:, 1] < h)
    px, depth = px[inside], z[ok][inside]
    np.minimum.at(zbuffer, (px[:, 1], px[:, 0]), depth)


def clear_view(
    pose: Pose2D,
    corners: np.ndarray,
    spec: RobotSpec,
    occupied: np.ndarray | None,
    resolution: float,
    near_face: float = 0.15,
) -> bool:
    """Whether nothing the map holds stands between the camera and the face's corners
    (:func:`clear_views` from one pose)."""
    xy = np.array([[pose.x, pose.y]])
    return bool(clear_views(xy, corners, spec, occupied, resolution, near_face)[0])


def clear_views(
    xy: np.ndarray,
    corners: np.ndarray,
    spec: RobotSpec,
    occupied: np.ndarray | None,
    resolution: float,
    near_face: float = 0.15,
) -> np.ndarray:
    """(N,) whether nothing the map holds stands between a camera at floor point ``xy[i]``
    and the face's corners and centre.

    The floor hides nothing, and neither do occupied voxels within ``near_face`` of the
    face (in front of it or behind, over the face grown by as much): they are the face's
    own object, and seen obliquely, a ray to a far corner runs close along the face.
    """
    clear = np.ones(len(xy), bool)
    if occupied is None or not len(xy):
        return clear
    origin, u, v = corners[0], corners[1] - corners[0], corners[3] - corners[0]
    normal = np.cross(u, v)
    normal /= np.linalg.norm(normal)
    # Every pose's rays to the corners and the centre, sampled every half voxel, at once:
    # is any sample blocked?
    eyes = np.column_stack([xy, np.full(len(xy), spec.camera_height)])
    targets = np.vstack([corners, corners.mean(axis=0)])
    span = (targets[None] - eyes[:, None]).reshape(-1, 3)  # (pose, target) pairs
    counts = (np.sqrt(np.einsum("ij,ij->i", span, span)) / (resolution / 2)).astype(int)
    counts[counts < 2] = 0
    if not counts.any():
        return clear
    pair = np.repeat(np.arange(len(span)), counts)
    step = ramps(counts)
    t = step * (1.0 / np.maximum(counts[pair] - 1, 1))  # np.linspace(0, 1, n) of each ray
    t[np.cumsum(counts)[counts > 0] - 1] = 1.0
    samples = eyes[pair // len(targets)] + t[:, None] * span[pair]
    index = (samples / resolution).astype(int)
    owner = pair // len(targets)
    # Layer 0 is the floor, which rays to a face's lower corners graze.
    kept = ((index >= 0) & (index < occupied.shape)).all(axis=1) & (index[:, 2] > 0)
    index, owner = index[kept], owner[kept]
    hit = occupied[tuple(index.T)]  # of these, the face's own voxels hide nothing
    index, owner = index[hit], owner[hit]
    offset = (index + 0.5) * resolution - origin
    a = offset @ u / np.dot(u, u)
    b = offset @ v / np.dot(v, v)
    grow_u, grow_v = near_face / np.linalg.norm(u), near_face / np.linalg.norm(v)
    own = (
        (np.abs(offset @ normal) <= near_face)
        & (a >= -grow_u)
        & (a <= 1 + grow_u)
        & (b >= -grow_v)
        & (b <= 1 + grow_v)
    )
    clear[owner[~own]] = False
    return clear


SEES_WHOLE_MARGIN_DEG = 3.0
SEES_WHOLE_MAX_ANGLE_DEG = 60.0


def _half_angles(spec: RobotSpec, margin_deg: float) -> tuple[float, float]:
    """The camera's horizontal and vertical half angles of view, less ``margin_deg``."""
    half_v = np.radians(spec.fov_vertical_deg / 2 - margin_deg)
    half_h = np.arctan(
        np.tan(np.radians(spec.fov_vertical_deg / 2)) * spec.width / spec.height_px
    ) - np.radians(margin_deg)
    return half_h, half_v


def sees_whole_from(
    xy: np.ndarray,
    yaws: np.ndarray,
    corners: np.ndarray,
    spec: RobotSpec,
    margin_deg: float = SEES_WHOLE_MARGIN_DEG,
    max_angle_deg: float = SEES_WHOLE_MAX_ANGLE_DEG,
) -> np.ndarray:
    """(N,) whether a camera at floor point ``xy[i]`` facing ``yaws[i]`` would see the face
    with these world corners whole: every corner at least 0.9 m ahead and in range, inside
    the field of view less ``margin_deg``, and the face turned at most ``max_angle_deg``
    from the camera."""
    eye = np.column_stack([xy, np.full(len(xy), spec.camera_height)])
    rel = corners[None] - eye[:, None]  # (N, 4, 3)
    c, s = np.cos(yaws)[:, None], np.sin(yaws)[:, None]
    forward = rel[..., 0] * c + rel[..., 1] * s
    left = -rel[..., 0] * s + rel[..., 1] * c
    half_h, half_v = _half_angles(spec, margin_deg)
    normal = np.cross(corners[1] - corners[0], corners[3] - corners[0])
    view = eye - corners.mean(axis=0)
    facing = view @ normal >= np.cos(np.radians(max_angle_deg)) * np.linalg.norm(
        normal
    ) * np.linalg.norm(view, axis=1)
    return (
        (forward >= 0.9).all(axis=1)
        & (np.linalg.norm(rel, axis=2) <= spec.max_range - 0.6).all(axis=1)
        & (np.abs(np.arctan2(left, forward)) <= half_h).all(axis=1)
        & (np.abs(np.arctan2(rel[..., 2], forward)) <= half_v).all(axis=1)
        & facing
    )


def sees_whole(
    pose: Pose2D,
    corners: np.ndarray,
    spec: RobotSpec,
    margin_deg: float = SEES_WHOLE_MARGIN_DEG,
    max_angle_deg: float = SEES_WHOLE_MAX_ANGLE_DEG,
) -> bool:
    """Whether a camera at ``pose`` would see the face with these world corners whole
    (:func:`sees_whole_from` one pose)."""
    xy, yaw = np.array([[pose.x, pose.y]]), np.array([pose.yaw])
    return bool(sees_whole_from(xy, yaw, corners, spec, margin_deg, max_angle_deg)[0])
