"""Scenarios: the area of interest, the robot's start, the target, objects and obstacles.

A scenario is a YAML file (documented in sim/scenarios/README.md), loaded
into frozen dataclasses and checked against the shape library. Every
refusal names the file, the entry and the reason.
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from kbsearch.errors import ScenarioError
from kbsearch.geometry import Pose2D
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary

TOP_KEYS = {"name", "seed", "aoi", "robot", "target", "objects", "obstacles", "shapes"}
OBJECT_KEYS = {"shape", "pose"}
OBSTACLE_KEYS = {"size", "pose"}
TOUCH = 1e-3  # m: rectangles may touch (containers form corridors) but not overlap


@dataclass(frozen=True)
class PlacedObject:
    shape: str
    pose: Pose2D


@dataclass(frozen=True)
class Obstacle:
    """A plain grey container: a box of ``size`` (x, y, z metres) standing at ``pose``."""

    size: tuple[float, float, float]
    pose: Pose2D


@dataclass(frozen=True)
class Scenario:
    name: str
    path: Path | None
    seed: int
    aoi: tuple[float, float]  # width along x, depth along y (m), from (0, 0)
    robot_start: Pose2D
    target: str
    objects: tuple[PlacedObject, ...]
    obstacles: tuple[Obstacle, ...]
    shape_files: tuple[Path, ...] = ()

    def target_object(self) -> PlacedObject:
        return next(o for o in self.objects if o.shape == self.target)


def shape_files(path: Path) -> tuple[Path, ...]:
    """Return the extra shape libraries a scenario names, to load into the KB first."""
    raw = _read_yaml(Path(path))
    files = raw.get("shapes", []) or []
    files = [files] if isinstance(files, str) else files
    return tuple((Path(path).parent / f).resolve() for f in files)


def load_scenario(path: Path, library: ShapeLibrary, robot: RobotSpec = DEFAULT_ROBOT) -> Scenario:
    """Read and check a scenario file.

    Raises:
        ScenarioError: naming the file, the entry and the reason.
    """
    path = Path(path)
    raw = _read_yaml(path)
    return check_scenario(raw, library, robot, path)


def check_scenario(
    raw: dict, library: ShapeLibrary, robot: RobotSpec = DEFAULT_ROBOT, path: Path | None = None
) -> Scenario:
    """Check a scenario given as the dict its YAML holds."""
    where = str(path) if path else "<scenario>"

    def fail(entry: str, reason: str):
        raise ScenarioError(f"{where}: {entry}: {reason}")

    if not isinstance(raw, dict):
        fail("file", "expected a mapping of scenario keys")
    for key in raw:
        if key not in TOP_KEYS:
            fail(str(key), f"unknown key (expected one of {', '.join(sorted(TOP_KEYS))})")
    for key in ("aoi", "robot", "target", "objects"):
        if key not in raw:
            fail(key, "missing")
    aoi = _numbers(raw["aoi"], 2, "aoi", fail)
    if min(aoi) <= 0:
        fail("aoi", "width and depth must be positive")
    start = Pose2D(*_numbers(raw["robot"], 3, "robot", fail))
    target = raw["target"]
    if target not in library:
        fail("target", f"unknown shape {target!r}")
    objects, obstacles, boxes = [], [], []
    for i, entry in enumerate(raw.get("objects") or []):
        name = f"objects[{i}]"
        _keys(entry, OBJECT_KEYS, name, fail)
        shape = entry.get("shape")
        if shape not in library:
            fail(name, f"unknown shape {shape!r}")
        pose = Pose2D(*_numbers(entry.get("pose"), 3, f"{name}.pose", fail))
        objects.append(PlacedObject(shape, pose))
        boxes.append((name, object_footprint(library, shape, pose)))
    for i, entry in enumerate(raw.get("obstacles") or []):
        name = f"obstacles[{i}]"
        _keys(entry, OBSTACLE_KEYS, name, fail)
        size = tuple(_numbers(entry.get("size"), 3, f"{name}.size", fail))
        if min(size) <= 0:
            fail(name, "size must be positive")
        pose = Pose2D(*_numbers(entry.get("pose"), 3, f"{name}.pose", fail))
        obstacles.append(Obstacle(size, pose))
        boxes.append((name, obstacle_footprint(size, pose)))
    targets = sum(o.shape == target for o in objects)
    if targets != 1:
        fail("objects", f"expected exactly one {target} (the target), found {targets}")
    for name, corners in boxes:
        if (
            (corners < -TOUCH).any()
            or (corners[:, 0] > aoi[0] + TOUCH).any()
            or (corners[:, 1] > aoi[1] + TOUCH).any()
        ):
            fail(name, f"lies outside the AoI (0..{aoi[0]:g} x 0..{aoi[1]:g} m)")
    for i, (a, ca) in enumerate(boxes):
        for b, cb in boxes[i + 1 :]:
            if rectangles_overlap(ca, cb):
                fail(a, f"overlaps {b}")
    centre = np.array([start.x, start.y])
    if not (
        robot.radius <= start.x <= aoi[0] - robot.radius
        and robot.radius <= start.y <= aoi[1] - robot.radius
    ):
        fail("robot", "the start is outside the AoI or against its wall")
    for name, corners in boxes:
        if point_rectangle_distance(centre, corners) < robot.radius:
            fail("robot", f"the start is inside {name}")
    shapes = raw.get("shapes", []) or []
    shapes = [shapes] if isinstance(shapes, str) else shapes
    base = path.parent if path else Path(".")
    return Scenario(
        str(raw.get("name", path.stem if path else "scenario")),
        path,
        int(raw.get("seed", 0)),
        (aoi[0], aoi[1]),
        start,
        target,
        tuple(objects),
        tuple(obstacles),
        tuple((base / f).resolve() for f in shapes),
    )


def _read_yaml(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ScenarioError(f"{path}: cannot read: {error.strerror}") from None
    try:
        return yaml.safe_load(text) or {}
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        at = f"line {mark.line + 1}" if mark else "file"
        raise ScenarioError(
            f"{path}: {at}: not valid YAML ({getattr(error, 'problem', error)})"
        ) from None


def _keys(entry, allowed, name, fail) -> None:
    if not isinstance(entry, dict):
        fail(name, "expected a mapping")
    for key in entry:
        if key not in allowed:
            fail(name, f"unknown key {key!r} (expected {', '.join(sorted(allowed))})")


def _numbers(value, count: int, name: str, fail) -> list[float]:
    if (
        not isinstance(value, list | tuple)
        or len(value) != count
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
    ):
        fail(name, f"expected a list of {count} numbers, found {value!r}")
    if not all(np.isfinite(v) for v in value):
        fail(name, "numbers must be finite")
    return [float(v) for v in value]


def object_footprint(
    library: ShapeLibrary, shape: str, pose: Pose2D, grow: float = 0.0
) -> np.ndarray:
    """Return the (4, 2) world floor rectangle of an object, grown by ``grow`` metres."""
    corners = library[shape].footprint() + np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * grow
    return _place(corners, pose)


def obstacle_footprint(size, pose: Pose2D, grow: float = 0.0) -> np.ndarray:
    """Return the (4, 2) world floor rectangle of a container, grown by ``grow`` metres."""
    sx, sy = size[0] / 2 + grow, size[1] / 2 + grow
    return _place(np.array([[-sx, -sy], [sx, -sy], [sx, sy], [-sx, sy]]), pose)


def _place(corners: np.ndarray, pose: Pose2D) -> np.ndarray:
    c, s = np.cos(pose.yaw), np.sin(pose.yaw)
    return corners @ np.array([[c, s], [-s, c]]) + np.array([pose.x, pose.y])


def rectangles_overlap(a: np.ndarray, b: np.ndarray, touch: float = TOUCH) -> bool:
    """Whether two convex quadrilaterals (4, 2) overlap by more than ``touch`` (separating axes)."""
    for poly in (a, b):
        for i in range(4):
            edge = poly[(i + 1) % 4] - poly[i]
            axis = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() + touch or pb.max() <= pa.min() + touch:
                return False
    return True


def point_rectangle_distance(point: np.ndarray, corners: np.ndarray) -> float:
    """Distance from a point to a convex quadrilateral (0 inside)."""
    inside = True
    best = np.inf
    for i in range(4):
        p, q = corners[i], corners[(i + 1) % 4]
        edge = q - p
        t = np.clip(np.dot(point - p, edge) / np.dot(edge, edge), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(point - (p + t * edge))))
        cross = edge[0] * (point - p)[1] - edge[1] * (point - p)[0]
        inside &= cross >= 0
    return 0.0 if inside else best
