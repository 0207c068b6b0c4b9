"""Why a face went unexplained: each one held against the true world, for the record.

The KB says which of its tests stopped a face's best match
(``face_rejection/2``); ground truth says what the face really was. This
module puts the two together into one cause per face. It reads the
scenario's true poses, so it serves diagnostics only: the mission never
sees what it finds.

The causes, in the order they are decided:

- ``no-true-face``: no true face of that colour lies under it (a wall, a
  container, two colours blended).
- ``merged``: it covers two true faces of its colour (neighbouring objects).
- ``partial``: taken as complete, but a side is shorter than the true face's.
- ``oversized``: a side is longer than the true face's (a fringe, a
  neighbour's edge).
- ``grazing``, ``pose-fit``: the right size, but its corners far off the
  truth, seen from more than 70 degrees off its normal or not.

A face that agrees with the truth is put down to the KB's test that stopped it:

- ``contradicted``: a face seen before, in another colour, lies on it.
- ``free-space``: the map saw the true object's space free.
- ``matching-miss``: no shape's face took it (size, fit, floor, AoI).
- ``belief``: a candidate passed every test, but every scene refused it: the
  scenes were already wrong (an earlier false face, a pruned truth).
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose, corner_error, pose_from_2d
from kbsearch.observations import ObservedFace
from kbsearch.tolerances import KB

CAUSES = (
    "no-true-face",
    "merged",
    "partial",
    "oversized",
    "grazing",
    "pose-fit",
    "contradicted",
    "free-space",
    "matching-miss",
    "belief",
)
ON_PLANE_M = 0.06  # a seen face's centre this near a true face's plane lies on it
GRAZING_DEG = 70.0
CORNERS_OFF_M = 0.04  # mean corner error beyond which the fit is off


@dataclass(frozen=True)
class TrueFace:
    """One face of a scenario's object, in the world."""

    shape: str
    face: str  # the library face's name, such as ``TargetBox_front``
    colour: str
    corners: np.ndarray  # (4, 3), counter-clockwise from outside

    @property
    def centre(self) -> np.ndarray:
        return self.corners.mean(axis=0)

    @property
    def normal(self) -> np.ndarray:
        n = np.cross(self.corners[1] - self.corners[0], self.corners[3] - self.corners[0])
        return n / np.linalg.norm(n)

    def local(self, points: np.ndarray) -> np.ndarray:
        """``points`` (n, 3) in the face's frame: along its width, its height, its normal."""
        u = self.corners[1] - self.corners[0]
        v = self.corners[3] - self.corners[0]
        axes = np.stack([u / np.linalg.norm(u), v / np.linalg.norm(v), self.normal])
        return (points - self.centre) @ axes.T

    @property
    def size(self) -> tuple[float, float]:
        return (
            float(np.linalg.norm(self.corners[1] - self.corners[0])),
            float(np.linalg.norm(self.corners[3] - self.corners[0])),
        )


def true_faces(objects, library) -> list[TrueFace]:
    """Every face of ``objects`` (a scenario's placed objects), in the world."""
    return [
        TrueFace(obj.shape, face.iri.rsplit("#", 1)[-1], face.colour, pose.apply(face.corners()))
        for obj in objects
        for pose in (pose_from_2d(obj.pose),)
        for face in library[obj.shape].faces
    ]


def _alike(seen: ObservedFace, truth: TrueFace) -> bool:
    """Whether ``seen`` has the colour of ``truth`` and faces its way."""
    return truth.colour == seen.colour and seen.normal @ truth.normal >= 0.9


def _under(seen: ObservedFace, truth: TrueFace) -> bool:
    """Whether ``seen`` lies on ``truth``: its plane and side, its centre inside it."""
    if not _alike(seen, truth):
        return False
    x, y, z = truth.local(seen.corners.mean(axis=0)[None])[0]
    w, h = truth.size
    return abs(z) <= ON_PLANE_M and abs(x) <= w / 2 + 0.05 and abs(y) <= h / 2 + 0.05


def _covered(seen: ObservedFace, truth: TrueFace) -> bool:
    """Whether ``seen`` reaches well into ``truth`` (a neighbour it may have merged)."""
    if not _alike(seen, truth):
        return False
    local = truth.local(seen.corners)
    if np.abs(local[:, 2]).max() > ON_PLANE_M:
        return False
    w, h = truth.size
    lo, hi = local[:, :2].min(axis=0), local[:, :2].max(axis=0)
    overlap = np.minimum(hi, [w / 2, h / 2]) - np.maximum(lo, [-w / 2, -h / 2])
    return bool((overlap > 0.1 * np.array([w, h])).all())


def diagnose(t: float, seen: ObservedFace, why: str, camera: Pose, faces: list[TrueFace]) -> dict:
    """One unexplained face: what the KB said, what the truth says, and its cause."""
    centre = seen.corners.mean(axis=0)
    to_camera = camera.position - centre
    distance = float(np.linalg.norm(to_camera))
    angle = float(np.degrees(np.arccos(np.clip(seen.normal @ to_camera / distance, -1, 1))))
    entry = {
        "t_s": round(t, 3),
        "colour": seen.colour,
        "corners": np.round(seen.corners, 3).tolist(),
        "kb_test": why,
        "range_m": round(distance, 3),
        "angle_deg": round(angle, 1),
        "true_face": None,
        "size_seen": [round(seen.width, 3), round(seen.height, 3)],
        "size_true": None,
        "corner_error_m": None,
    }
    under = [f for f in faces if _under(seen, f)]
    if not under:
        return entry | {"cause": "no-true-face"}
    truth = min(under, key=lambda f: np.linalg.norm(f.centre - centre))
    local = truth.local(seen.corners)[:, :2]
    extent = local.max(axis=0) - local.min(axis=0)  # along the true face's width, height
    w, h = truth.size
    error = corner_error(seen.corners, truth.corners)
    entry |= {
        "true_face": truth.face,
        "size_true": [round(w, 3), round(h, 3)],
        "corner_error_m": round(error, 3),
    }
    tolerance = KB["size_tolerance"]
    if sum(_covered(seen, f) for f in faces) > 1:
        cause = "merged"
    elif (extent < np.array([w, h]) - tolerance).any():
        cause = "partial"
    elif (extent > np.array([w, h]) + tolerance).any():
        cause = "oversized"
    elif error > CORNERS_OFF_M:
        cause = "grazing" if angle > GRAZING_DEG else "pose-fit"
    else:
        cause = {"contradicted": "contradicted", "free_space": "free-space", "passed": "belief"}
        cause = cause.get(why, "matching-miss")
    return entry | {"cause": cause}


def causes(entries: list[dict]) -> dict[str, int]:
    """How many entries have each cause, in the order of ``CAUSES``."""
    counts = {cause: 0 for cause in CAUSES}
    for entry in entries:
        counts[entry["cause"]] += 1
    return {cause: n for cause, n in counts.items() if n}
