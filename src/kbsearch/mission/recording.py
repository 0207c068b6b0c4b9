"""A mission as an MCAP recording, and as a live Foxglove server: what it saw, believed, planned.

Written with foxglove-sdk in Foxglove's own schemas, so Foxglove (and any
MCAP reader) shows it as it is. Every message is stamped with mission time,
from 0, so the timeline is the mission's clock. The channels:

- ``/camera/color`` (CompressedImage, JPEG), ``/camera/depth`` (RawImage,
  16UC1 millimetres), ``/camera/calibration``: every capture and glance;
- ``/tf``: world to robot to camera, at each frame;
- ``/map``: the navigation grid (Grid: free, blocked, unknown) at each frame,
  and ``/map/voxels``, the occupied voxels (PointCloud), at each capture;
- ``/faces``: each observed face as a coloured quad, partial ones translucent;
- ``/scenes``: the belief's scenes whenever they change, entity ids
  ``scene-K/object-J``, each object drawn by its shape's faces;
- ``/plan`` and ``/inspection_points``: each round's edges, plan and points;
- ``/events``: every line of events.log (Log);
- ``/result``: the result, as JSON, once.

The file is written as ``mission.mcap.part`` and renamed when closed, so a
reader never opens half a file under the real name; an interrupted mission
still closes it. Recording is outside the mission's timed compute, so it
changes no figure of the mission.
"""

import functools
import io
import json
import logging
from pathlib import Path

import foxglove
import numpy as np
from foxglove import messages as fm
from foxglove.channels import (
    CameraCalibrationChannel,
    CompressedImageChannel,
    FrameTransformsChannel,
    GridChannel,
    LogChannel,
    PointCloudChannel,
    RawImageChannel,
    SceneUpdateChannel,
)
from PIL import Image

from kbsearch.errors import KbsearchError
from kbsearch.geometry import Pose2D, matrix_to_quaternion, pose_from_2d
from kbsearch.search.actions import Navigate, ObserveFace, action_named

FILE = "mission.mcap"
GRID_CELL = {"unknown": (0, 0, 0, 0), "free": (200, 230, 200, 90), "blocked": (60, 60, 60, 230)}
ROBOT_FRAME, CAMERA_FRAME, WORLD_FRAME = "robot", "camera", "world"


_log = logging.getLogger(__name__)


class RecordingError(KbsearchError):
    """A recording cannot be written or read, or its live server cannot start."""


def _guarded(method):
    """A recording method that, should it fail, stops the recording and not the mission."""

    @functools.wraps(method)
    def guarded(self, *args, **kwargs):
        if self.failed is not None:
            return None
        try:
            return method(self, *args, **kwargs)
        except Exception as error:  # noqa: BLE001 - the mission goes on without its recording
            self.failed = f"{type(error).__name__}: {error}"
            _log.warning("recording stopped: %s", self.failed)
            return None

    return guarded


class NoRecording:
    """What a mission records when it records nothing."""

    def __getattr__(self, name):
        return lambda *args, **kwargs: None


class Recording:
    """A mission's channels, written to ``folder/mission.mcap`` and, if asked, served live.

    Args:
        folder: where the file goes; None to serve live only.
        clearance: what the navigation grid keeps from anything occupied (m): the
            robot's radius and margin, as the mission navigates.
        live_port: serve the channels over Foxglove's WebSocket protocol on this
            port (0: any free one); None for no server.
        host: the server's address; loopback unless the user asks otherwise.
    """

    def __init__(
        self,
        folder: Path | None,
        palette: dict[str, str],
        library,
        clearance: float,
        live_port: int | None = None,
        host: str = "127.0.0.1",
    ):
        self.palette, self.library, self.clearance = palette, library, clearance
        self.context = foxglove.Context()
        self.path = Path(folder) / FILE if folder is not None else None
        self.writer = self.server = None
        if self.path is not None:
            self.part = self.path.with_name(FILE + ".part")
            try:
                self.part.unlink(missing_ok=True)
                self.writer = foxglove.open_mcap(self.part, context=self.context)
            except Exception as error:  # noqa: BLE001 - the SDK's errors are its own types
                raise RecordingError(f"cannot write {self.path}: {error}") from None
        if live_port is not None:
            try:
                self.server = foxglove.start_server(
                    name="kbsearch", host=host, port=live_port, context=self.context
                )
            except Exception as error:  # noqa: BLE001
                if self.writer is not None:
                    self.writer.close()
                    self.part.unlink(missing_ok=True)
                raise RecordingError(f"cannot serve live on {host}:{live_port}: {error}") from None
        c = self.context
        self.color = CompressedImageChannel("/camera/color", context=c)
        self.depth = RawImageChannel("/camera/depth", context=c)
        self.calibration = CameraCalibrationChannel("/camera/calibration", context=c)
        self.tf = FrameTransformsChannel("/tf", context=c)
        self.grid = GridChannel("/map", context=c)
        self.voxels = PointCloudChannel("/map/voxels", context=c)
        self.faces_channel = SceneUpdateChannel("/faces", context=c)
        self.scenes_channel = SceneUpdateChannel("/scenes", context=c)
        self.plan_channel = SceneUpdateChannel("/plan", context=c)
        self.points_channel = SceneUpdateChannel("/inspection_points", context=c)
        self.events = LogChannel("/events", context=c)
        self.result_channel = foxglove.Channel(
            "/result",
            message_encoding="json",
            schema=foxglove.Schema(
                name="kbsearch.MissionResult",
                encoding="jsonschema",
                data=json.dumps({"title": "kbsearch mission result", "type": "object"}).encode(),
            ),
            context=c,
        )
        self.face_count = 0
        self.last_scenes = None
        self.object_faces: dict[tuple[str, Pose2D], list] = {}  # made by _object_faces
        self.failed: str | None = None  # why the recording stopped, if it did

    @property
    def port(self) -> int | None:
        return self.server.port if self.server is not None else None

    # ---- what the robot saw ---------------------------------------------------------

    @_guarded
    def frame(self, t: float, frame, robot: Pose2D, voxels, capture: bool) -> None:
        """A capture or a glance: the images, the frames and the map as they are now."""
        stamp, ns = _stamp(t), _ns(t)
        height, width = frame.depth.shape
        self.color.log(_jpeg(stamp, frame.rgb), log_time=ns)
        millimetres = np.nan_to_num(frame.depth * 1000.0, nan=0.0).clip(0, 65535)
        self.depth.log(  # raw: the file's chunks are compressed (zstd) off this thread
            fm.RawImage(
                timestamp=stamp,
                frame_id=CAMERA_FRAME,
                width=width,
                height=height,
                encoding="16UC1",
                step=2 * width,
                data=millimetres.astype("<u2").tobytes(),
            ),
            log_time=ns,
        )
        k = frame.intrinsics
        self.calibration.log(
            fm.CameraCalibration(
                timestamp=stamp,
                frame_id=CAMERA_FRAME,
                width=width,
                height=height,
                distortion_model="plumb_bob",
                D=[0.0] * 5,
                K=[k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
                R=[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                P=[k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0],
            ),
            log_time=ns,
        )
        base = pose_from_2d(robot)
        to_camera = np.linalg.inv(base.matrix()) @ frame.camera.matrix()
        self.tf.log(
            fm.FrameTransforms(
                transforms=[
                    _transform(stamp, WORLD_FRAME, ROBOT_FRAME, base.matrix()),
                    _transform(stamp, ROBOT_FRAME, CAMERA_FRAME, to_camera),
                ]
            ),
            log_time=ns,
        )
        self.grid.log(self._grid(stamp, voxels), log_time=ns)
        if capture:
            self.voxels.log(self._voxels(stamp, voxels), log_time=ns)

    def _grid(self, stamp, voxels) -> fm.Grid:
        passable, known = voxels.navigation_grid(self.clearance), voxels.known_floor()
        cells = np.empty(passable.shape + (4,), np.uint8)
        cells[...] = GRID_CELL["unknown"]
        cells[known & passable] = GRID_CELL["free"]
        cells[~passable] = GRID_CELL["blocked"]
        rows = np.ascontiguousarray(cells.transpose(1, 0, 2))  # row y, column x
        return fm.Grid(
            timestamp=stamp,
            frame_id=WORLD_FRAME,
            pose=_no_transform(),
            column_count=passable.shape[0],
            cell_size=fm.Vector2(x=voxels.resolution, y=voxels.resolution),
            row_stride=passable.shape[0] * 4,
            cell_stride=4,
            fields=[
                fm.PackedElementField(name=n, offset=i, type=fm.PackedElementFieldNumericType.Uint8)
                for i, n in enumerate(("red", "green", "blue", "alpha"))
            ],
            data=rows.tobytes(),
        )

    def _voxels(self, stamp, voxels) -> fm.PointCloud:
        points = voxels.occupied_centres().astype(np.float32)
        return fm.PointCloud(
            timestamp=stamp,
            frame_id=WORLD_FRAME,
            pose=_no_transform(),
            point_stride=12,
            fields=[
                fm.PackedElementField(
                    name=n, offset=4 * i, type=fm.PackedElementFieldNumericType.Float32
                )
                for i, n in enumerate("xyz")
            ],
            data=points.tobytes(),
        )

    @_guarded
    def faces(self, t: float, faces) -> None:
        """The faces of one view, each a quad in its colour (partial ones translucent)."""
        if not faces:
            return
        stamp, entities = _stamp(t), []
        for face in faces:
            self.face_count += 1
            alpha = 1.0 if face.complete else 0.35
            entities.append(
                _entity(
                    stamp,
                    f"face-{self.face_count}",
                    {"colour": face.colour, "complete": str(face.complete).lower()},
                    triangles=[_quad(face.corners, self._colour(face.colour, alpha))],
                )
            )
        self.faces_channel.log(fm.SceneUpdate(entities=entities), log_time=_ns(t))

    # ---- what it believed and planned ---------------------------------------------------

    @_guarded
    def scenes(self, t: float, scenes: list[list[tuple[str, Pose2D]]]) -> None:
        """The belief's scenes, when they differ from the last ones recorded."""
        if scenes == self.last_scenes:
            return
        self.last_scenes = scenes
        stamp, entities = _stamp(t), []
        for k, scene in enumerate(scenes):
            for j, (shape_name, pose) in enumerate(scene):
                entities.append(
                    _entity(
                        stamp,
                        f"scene-{k}/object-{j}",
                        {"scene": str(k), "shape": shape_name},
                        triangles=self._object_faces(shape_name, pose),
                    )
                )
        deletion = fm.SceneEntityDeletion(timestamp=stamp, type=fm.SceneEntityDeletionType.All)
        self.scenes_channel.log(
            fm.SceneUpdate(deletions=[deletion], entities=entities), log_time=_ns(t)
        )

    def _object_faces(self, shape_name: str, pose: Pose2D) -> list:
        """The faces of an object of the scenes, as triangles: made once for each object,
        which the scenes share and which does not move."""
        key = (shape_name, pose)
        if key not in self.object_faces:
            placed, shape = pose_from_2d(pose), self.library[shape_name]
            self.object_faces[key] = [
                _quad(placed.apply(corners), self._colour(face.colour, 0.8))
                for face, corners in zip(shape.faces, shape.face_corners, strict=True)
            ]
        return self.object_faces[key]

    @_guarded
    def plan(self, t: float, number: int, problem, tree) -> None:
        """A round's edges, the plan's moves and observations, and its inspection points."""
        stamp = _stamp(t)
        edges = {e.name: e for e in problem.edges}
        lines = [_line(e.path, 0.01, fm.Color(r=0.5, g=0.5, b=0.5, a=0.6)) for e in problem.edges]
        texts, observes = [], 0
        for node in tree.nodes.values():
            if node.kind not in ("act", "observe"):
                continue
            action = action_named(node.action)
            if isinstance(action, Navigate) and action.edge in edges:
                path = edges[action.edge].path
                lines.append(_line(path, 0.04, fm.Color(r=0.1, g=0.4, b=0.9, a=1.0)))
            elif isinstance(action, ObserveFace):
                observes += 1
                at = problem.waypoints[action.waypoint]
                texts.append(_text(at, f"observe {action.token}?", 0.6))
        for k, w in enumerate(problem.waypoints):
            texts.append(_text(w, f"w{k}", 0.3))
        entity = _entity(
            stamp,
            "plan",
            {"round": str(number), "steps": str(len(tree.nodes)), "observations": str(observes)},
            lines=lines,
            texts=texts,
        )
        self.plan_channel.log(fm.SceneUpdate(entities=[entity]), log_time=_ns(t))
        goal = set(problem.goal_points())
        spheres = [
            fm.SpherePrimitive(
                pose=_pose(pose_from_2d(w, 0.3).matrix()),
                size=fm.Vector3(x=0.2, y=0.2, z=0.2),
                color=fm.Color(r=1.0, g=0.6, b=0.0, a=0.9),
            )
            for k, w in enumerate(problem.waypoints)
            if k in goal
        ]
        points = _entity(stamp, "inspection-points", {}, spheres=spheres)
        self.points_channel.log(fm.SceneUpdate(entities=[points]), log_time=_ns(t))

    @_guarded
    def event(self, t: float, line: str) -> None:
        self.events.log(
            fm.Log(timestamp=_stamp(t), level=fm.LogLevel.Info, message=line, name="mission"),
            log_time=_ns(t),
        )

    @_guarded
    def result(self, t: float, result: dict) -> None:
        self.result_channel.log(json.dumps(result).encode(), log_time=_ns(t))

    def close(self) -> None:
        """Finish the file (renamed into place) and stop the server. A file that cannot
        be finished (a full disk) is left as ``mission.mcap.part``, with a warning: the
        mission's own results are written all the same."""
        writer, server, self.writer, self.server = self.writer, self.server, None, None
        try:
            if writer is not None:
                writer.close()
                self.part.replace(self.path)
        except Exception as error:  # noqa: BLE001 - the SDK's errors are its own types
            _log.warning("recording not finished: %s: %s", type(error).__name__, error)
        finally:
            if server is not None:
                server.stop()

    def _colour(self, name: str, alpha: float) -> fm.Color:
        hex_colour = self.palette.get(name, "#888888").lstrip("#")
        r, g, b = (int(hex_colour[i : i + 2], 16) / 255 for i in (0, 2, 4))
        return fm.Color(r=r, g=g, b=b, a=alpha)


def _ns(t: float) -> int:
    return max(0, round(t * 1e9))


def _stamp(t: float) -> fm.Timestamp:
    ns = _ns(t)
    return fm.Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def _entity(stamp, name: str, metadata: dict[str, str], **primitives) -> fm.SceneEntity:
    """An entity of the world frame, kept until replaced, with its metadata as pairs."""
    return fm.SceneEntity(
        timestamp=stamp,
        frame_id=WORLD_FRAME,
        id=name,
        metadata=[fm.KeyValuePair(key=k, value=v) for k, v in metadata.items()],
        **primitives,
    )


def _jpeg(stamp, rgb: np.ndarray) -> fm.CompressedImage:
    buffer = io.BytesIO()
    Image.fromarray(rgb).save(buffer, format="JPEG", quality=90)
    return fm.CompressedImage(
        timestamp=stamp, frame_id=CAMERA_FRAME, data=buffer.getvalue(), format="jpeg"
    )


@functools.cache
def _no_transform() -> fm.Pose:
    """The identity pose, of primitives given in their entity's frame."""
    return _pose(np.eye(4))


def _pose(matrix: np.ndarray) -> fm.Pose:
    position, orientation = _parts(matrix)
    return fm.Pose(position=position, orientation=orientation)


def _parts(matrix: np.ndarray) -> tuple[fm.Vector3, fm.Quaternion]:
    """The translation and rotation of a 4 x 4 transform."""
    w, x, y, z = (float(v) for v in matrix_to_quaternion(matrix[:3, :3]))
    t = matrix[:3, 3]
    return (
        fm.Vector3(x=float(t[0]), y=float(t[1]), z=float(t[2])),
        fm.Quaternion(x=x, y=y, z=z, w=w),
    )


def _transform(stamp, parent: str, child: str, matrix: np.ndarray) -> fm.FrameTransform:
    translation, rotation = _parts(matrix)
    return fm.FrameTransform(
        timestamp=stamp,
        parent_frame_id=parent,
        child_frame_id=child,
        translation=translation,
        rotation=rotation,
    )


def _quad(corners: np.ndarray, colour: fm.Color) -> fm.TriangleListPrimitive:
    a, b, c, d = (fm.Point3(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in corners)
    return fm.TriangleListPrimitive(pose=_no_transform(), points=[a, b, c, a, c, d], color=colour)


def _line(path, thickness: float, colour: fm.Color) -> fm.LinePrimitive:
    return fm.LinePrimitive(
        type=fm.LinePrimitiveLineType.LineStrip,
        pose=_no_transform(),
        thickness=thickness,
        scale_invariant=False,
        points=[fm.Point3(x=float(p.x), y=float(p.y), z=0.02) for p in path],
        color=colour,
    )


def _text(at: Pose2D, text: str, z: float) -> fm.TextPrimitive:
    return fm.TextPrimitive(
        pose=_pose(pose_from_2d(Pose2D(at.x, at.y, 0.0), z).matrix()),
        billboard=True,
        font_size=14.0,
        scale_invariant=True,
        color=fm.Color(r=1.0, g=1.0, b=1.0, a=1.0),
        text=text,
    )
