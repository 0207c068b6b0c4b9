"""Score face detection against ground truth (``kbsearch bench perception``).

Poses are drawn at random from the free floor of the paper's scenarios,
looking at random headings, with depth noise on. A ground-truth face counts
when it is fully visible (:meth:`SimulatedWorld.visible_faces`) and at least
30 pixels across: its image, a quadrilateral, is 30 pixels wide in its
narrowest direction (a top face seen at a grazing angle has long edges in
the image but is a thin sliver). A complete detection is correct when its
corners lie within 10 cm of a true face of its colour (after the best cyclic
shift); recall is the share of counted true faces that a correct complete
detection found.
"""

import statistics
import time
from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose2D, corner_error, pose_from_2d, width_across
from kbsearch.loading import open_scenario
from kbsearch.mapping import VoxelMap
from kbsearch.perception import FaceDetector
from kbsearch.resources import sim_dir
from kbsearch.world.sim import SimulatedWorld

MIN_ACROSS_PX = 30
MATCH_M = 0.10


@dataclass
class Tally:
    detections: int = 0  # complete detections
    correct: int = 0
    false_faces: int = 0  # complete detections far from every object face
    counted_truth: int = 0
    found_truth: int = 0
    frames: int = 0

    def __post_init__(self):
        self.corner_errors: list[tuple[float, float]] = []  # (distance to camera, error)
        self.detect_ms: list[float] = []


def _truth_faces(world: SimulatedWorld):
    """(colour, world corners, complete, across_px) of every face the camera sees."""
    k = world.intrinsics()
    to_cam = np.linalg.inv(world.camera_pose().matrix())
    out = []
    for s in world.visible_faces():
        obj = world.scenario.objects[s.object_index]
        face = world.library[obj.shape].faces[s.face_index]
        corners = pose_from_2d(obj.pose).apply(face.corners())
        cam = corners @ to_cam[:3, :3].T + to_cam[:3, 3]
        uv = cam[:, :2] / np.maximum(cam[:, 2:], 1e-6) * [k.fx, k.fy]
        across = width_across(uv)
        out.append((face.colour, corners, s.complete, float(across)))
    return out


def _all_face_centres(world: SimulatedWorld) -> np.ndarray:
    return np.array(
        [
            pose_from_2d(o.pose).apply(f.corners()).mean(axis=0)
            for o in world.scenario.objects
            for f in world.library[o.shape].faces
        ]
    )


def score_world(
    world: SimulatedWorld,
    detector: FaceDetector,
    rng: np.random.Generator,
    poses: int,
    tally: Tally,
) -> None:
    """Capture at ``poses`` random free poses and add the results to ``tally``."""
    w, h = world.scenario.aoi
    centres = _all_face_centres(world)
    done = 0
    while done < poses:
        pose = Pose2D(
            float(rng.uniform(0.3, w - 0.3)),
            float(rng.uniform(0.3, h - 0.3)),
            float(rng.uniform(-np.pi, np.pi)),
        )
        world.teleport(pose)
        if world.in_contact():
            continue
        done += 1
        frame = world.capture()
        start = time.perf_counter()
        faces = detector.detect(frame)
        tally.detect_ms.append(1000 * (time.perf_counter() - start))
        truth = _truth_faces(world)
        tally.frames += 1
        for face in (f for f in faces if f.complete):
            tally.detections += 1
            errors = [corner_error(face.corners, c) for col, c, _, _ in truth if col == face.colour]
            if errors and min(errors) <= MATCH_M:
                tally.correct += 1
                distance = float(np.linalg.norm(face.corners.mean(axis=0) - frame.camera.position))
                tally.corner_errors.append((distance, min(errors)))
            if np.min(np.linalg.norm(centres - face.corners.mean(axis=0), axis=1)) > 0.3:
                tally.false_faces += 1
        for colour, corners, complete, across in truth:
            if complete and across >= MIN_ACROSS_PX:
                tally.counted_truth += 1
                if any(
                    f.complete
                    and f.colour == colour
                    and corner_error(f.corners, corners) <= MATCH_M
                    for f in faces
                ):
                    tally.found_truth += 1


def figures(tally: Tally) -> dict:
    at_2m = [e for d, e in tally.corner_errors if 1.5 <= d <= 2.5]
    return {
        "frames": tally.frames,
        "complete_detections": tally.detections,
        "precision": tally.correct / tally.detections if tally.detections else None,
        "recall": tally.found_truth / tally.counted_truth if tally.counted_truth else None,
        "counted_true_faces": tally.counted_truth,
        "false_faces_off_objects": tally.false_faces,
        "median_corner_error_m": statistics.median(e for _, e in tally.corner_errors)
        if tally.corner_errors
        else None,
        "median_corner_error_at_2m_m": statistics.median(at_2m) if at_2m else None,
        "detect_ms_median": statistics.median(tally.detect_ms) if tally.detect_ms else None,
        "detect_ms_p95": float(np.percentile(tally.detect_ms, 95)) if tally.detect_ms else None,
    }


def integrate_ms(world: SimulatedWorld, rng: np.random.Generator, frames: int = 40) -> float:
    """Median time (ms) to integrate one frame into a fresh voxel map."""
    voxels = VoxelMap(world.scenario.aoi)
    w, h = world.scenario.aoi
    times = []
    while len(times) < frames:
        world.teleport(
            Pose2D(
                float(rng.uniform(0.3, w - 0.3)),
                float(rng.uniform(0.3, h - 0.3)),
                float(rng.uniform(-np.pi, np.pi)),
            )
        )
        if world.in_contact():
            continue
        frame = world.capture()
        start = time.perf_counter()
        voxels.integrate(frame)
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times)


def run(out=None, poses_per_scenario: int = 400, seed: int = 0) -> dict:
    """Score detection over the eight paper scenarios, and time voxel integration."""
    rng = np.random.default_rng(seed)
    tally = Tally()
    for number in range(1, 9):
        loaded = open_scenario(sim_dir() / "scenarios" / "paper" / f"s{number}.yaml")
        detector = FaceDetector(loaded.palette, rng)
        with SimulatedWorld(loaded.scenario, loaded.library, loaded.palette, rng) as world:
            score_world(world, detector, rng, poses_per_scenario, tally)
            if number == 4:
                integration = integrate_ms(world, rng)
    return {
        **figures(tally),
        "voxel_integrate_ms_median": integration,
        "poses_per_scenario": poses_per_scenario,
    }
