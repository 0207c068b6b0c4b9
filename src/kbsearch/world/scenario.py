"""Scenarios: the area of interest, the robot's start, the target, objects and obstacles.

A scenario is a YAML file (documented in sim/scenarios/README.md), loaded
into frozen dataclasses and checked against the shape library. Every
refusal names the file, the entry and the reason.
"""

import reprlib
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
#: What a scenario may ask for (sim/scenarios/README.md says why)
MAX_AOI_M = 100.0  # each side: the voxel map of a 100 x 100 m AoI is about 0.4 GB
MAX_OBJECTS = 200
MAX_OBSTACLES = 1000
MAX_SHAPE_FILES = 20
MAX_SIZE_M = 20.0  # each side of a container
MAX_FILE_BYTES = 4 * 2**20
_SHOW = reprlib.Repr()  # Python 3.11's takes no arguments
_SHOW.maxlevel, _SHOW.maxlist, _SHOW.maxdict, _SHOW.maxstring, _SHOW.maxother = 2, 4, 4, 40, 40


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
    """Return the extra shape libraries a scenario names, to load into the KB first.

    Raises:
        ScenarioError: the file is not a scenario, or ``shapes`` is not a list of file names.
    """
    raw = _read_yaml(Path(path))
    if not isinstance(raw, dict):
        raise ScenarioError(f"{path}: file: expected a mapping of scenario keys")
    return tuple((Path(path).parent / f).resolve() for f in _shape_names(raw, str(path)))


def _shape_names(raw: dict, where: str) -> list[str]:
    files = raw.get("shapes", []) or []
    files = [files] if isinstance(files, str) else files
    if not isinstance(files, list) or not all(isinstance(f, str) and f for f in files):
        raise ScenarioError(f"{where}: shapes: expected a list of file names, found {show(files)}")
    if len(files) > MAX_SHAPE_FILES:
        raise ScenarioError(f"{where}: shapes: more than {MAX_SHAPE_FILES} files")
    return files


def show(value) -> str:
    """A value for an error message, cut short: never the whole of a large one."""
    return _SHOW.repr(value)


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
    if min(aoi) <= 0 or max(aoi) > MAX_AOI_M:
        fail("aoi", f"width and depth must be positive and at most {MAX_AOI_M:g} m")
    start = Pose2D(*_numbers(raw["robot"], 3, "robot", fail))
    target = raw["target"]
    if not isinstance(target, str):
        fail("target", f"expected a shape name, found {show(target)}")
    if target not in library:
        fail("target", f"unknown shape {show(target)}")
    if "name" in raw and not isinstance(raw["name"], str | int):
        fail("name", f"expected a name, found {show(raw['name'])}")
    seed = raw.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        fail("seed", f"expected a whole number from 0, found {show(seed)}")
    entries = {key: raw.get(key) or [] for key in ("objects", "obstacles")}
    for key, most in (("objects", MAX_OBJECTS), ("obstacles", MAX_OBSTACLES)):
        if not isinstance(entries[key], list):
            fail(key, f"expected a list, found {show(entries[key])}")
        if len(entries[key]) > most:
            fail(key, f"{len(entries[key])} entries, more than the {most} a scenario may hold")
    shapes = _shape_names(raw, where)
    objects, obstacles, boxes = [], [], []
    for i, entry in enumerate(entries["objects"]):
        name = f"objects[{i}]"
        _keys(entry, OBJECT_KEYS, name, fail)
        shape = entry.get("shape")
        if not isinstance(shape, str) or shape not in library:
            fail(name, f"unknown shape {show(shape)}")
        pose = Pose2D(*_numbers(entry.get("pose"), 3, f"{name}.pose", fail))
        objects.append(PlacedObject(shape, pose))
        boxes.append((name, object_footprint(library, shape, pose)))
    for i, entry in enumerate(entries["obstacles"]):
        name = f"obstacles[{i}]"
        _keys(entry, OBSTACLE_KEYS, name, fail)
        size = tuple(_numbers(entry.get("size"), 3, f"{name}.size", fail))
        if min(size) <= 0 or max(size) > MAX_SIZE_M:
            fail(name, f"size must be positive and at most {MAX_SIZE_M:g} m")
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
    base = path.parent if path else Path(".")
    return Scenario(
        str(raw.get("name", path.stem if path else "scenario")),
        path,
        seed,
        (aoi[0], aoi[1]),
        start,
        target,
        tuple(objects),
        tuple(obstacles),
        tuple((base / f).resolve() for f in shapes),
    )


def _read_yaml(path: Path):
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ScenarioError(f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB")
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ScenarioError(f"{path}: cannot read: {error.strerror or error}") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (not UTF-8)") from None
    try:
        return yaml.safe_load(text) or {}
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        at = f"line {mark.line + 1}" if mark else "file"
        raise ScenarioError(
            f"{path}: {at}: not valid YAML ({show(getattr(error, 'problem', None) or error)})"
        ) from None
    except RecursionError:
        raise ScenarioError(f"{path}: nested too deeply to be a scenario") from None


def _keys(entry, allowed, name, fail) -> None:
    if not isinstance(entry, dict):
        fail(name, f"expected a mapping, found {show(entry)}")
    for key in entry:
        if key not in allowed:
            fail(name, f"unknown key {show(key)} (expected {', '.join(sorted(allowed))})")


def _numbers(value, count: int, name: str, fail) -> list[float]:
    if (
        not isinstance(value, list | tuple)
        or len(value) != count
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
    ):
        fail(name, f"expected a list of {count} numbers, found {show(value)}")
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
