"""Benchmark of the belief state (``kbsearch bench belief``).

Objects are placed apart and each is seen by one ambiguous face: the green
side that three shapes share triples the scenes, the yellow side that two
share doubles them. The order below walks 3, 9, 27, 54, 108, 324, 972 and
1,944 scenes, so the updates "near 100" and "near 1,000" start from 108
and 972 scenes. The figure is the wall time of one more face observation
against the number of scenes it updates, callbacks included, the median
over a few repeats of the whole walk, how the scene count grows, and how
many queries (round trips to Prolog) one view takes.

A rebuild of the scenes (``belief_replay/2``) is timed the same way, on
beliefs of 8 to 64 objects apart, each seen by two faces: its cost per face
replayed should not grow with the evidence.
"""

import statistics
import time

import numpy as np

from kbsearch.geometry import Pose, Pose2D, matrix_to_quaternion, pose_from_2d
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.kb.belief import Belief
from kbsearch.observations import ObservedFace

SIDES = ("left", "left", "left", "right", "right", "left", "left", "right")
REPEATS = 3
REBUILD_OBJECTS = (8, 16, 32, 64)


def _camera(point, eye_xy) -> Pose:
    eye = np.array([*eye_xy, 0.55])
    forward = np.array(point, float) - eye
    forward[2] = 0
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0, 0, 1])
    return Pose(
        eye, matrix_to_quaternion(np.column_stack([right, np.cross(forward, right), forward]))
    )


def _side_face(library, side: str, x: float, y: float) -> tuple[ObservedFace, Pose]:
    """TargetBox's green left or yellow right side, posed at (x, y), and a camera 2 m in
    front of it."""
    face = next(f for f in library["TargetBox"].faces if f.iri.endswith("_" + side))
    corners = pose_from_2d(Pose2D(x, y, 0.0)).apply(face.corners())
    ahead = 2.0 if side == "left" else -2.0
    return ObservedFace.from_corners(face.colour, corners), _camera([x, y, 0.2], [x, y + ahead])


def _walk(kb: KnowledgeBase, library) -> list[dict]:
    kb.reset()
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0), max_scenes=5000)
    rows = []
    for k, side in enumerate(SIDES):
        x, y = 0.8 + 1.1 * (k % 7), 2.5 + 3.0 * (k // 7)
        face, camera = _side_face(library, side, x, y)
        before = belief.scene_count()
        asked = KnowledgeBase.query_count
        start = time.perf_counter()
        update = belief.add_view([face], camera)
        rows.append(
            {
                "objects": k + 1,
                "scenes_before": before,
                "scenes_after": update.scenes,
                "update_s": time.perf_counter() - start,
                "queries": KnowledgeBase.query_count - asked,
            }
        )
    return rows


def _rebuild(kb: KnowledgeBase, library, objects: int) -> float:
    """The wall time of replaying every face of a belief of ``objects`` objects apart,
    each seen by its green left and its yellow right side, in a 30 x 20 m AoI."""
    kb.reset()
    belief = Belief(kb, library, "TargetBox", (30.0, 20.0), max_scenes=5000)
    for k in range(objects):
        x, y = 0.8 + 1.1 * (k % 25), 1.5 + 3.0 * (k // 25)
        for side in ("left", "right"):
            face, camera = _side_face(library, side, x, y)
            belief.add_view([face], camera)
    faces = [r["F"] for r in belief.kb.ask("is_observed_face(F)")]
    start = time.perf_counter()
    belief.kb.tell("belief_replay(%p, _)", faces)  # with the belief's callbacks
    return time.perf_counter() - start


def run(out=None, repeats: int = REPEATS) -> dict:
    """Grow the belief object by object, `repeats` times; time each face update."""
    kb = KnowledgeBase()
    library = queries.shape_library(kb)
    walks = [_walk(kb, library) for _ in range(repeats)]
    rebuilds = [
        {
            "faces": 2 * n,
            "rebuild_s": statistics.median(_rebuild(kb, library, n) for _ in range(repeats)),
        }
        for n in REBUILD_OBJECTS
    ]
    kb.reset()
    rows = [
        {**same[0], "update_s": statistics.median(row["update_s"] for row in same)}
        for same in zip(*walks, strict=True)
    ]

    def at(n):
        row = min(rows, key=lambda r: abs(r["scenes_before"] - n))
        return row["update_s"], row["scenes_before"]

    t100, s100 = at(100)
    t1000, s1000 = at(1000)
    return {
        "update_s_near_100_scenes": t100,
        "scenes_near_100": s100,
        "update_s_near_1000_scenes": t1000,
        "scenes_near_1000": s1000,
        "queries_per_view": max(row["queries"] for row in rows),
        "rebuild_ms_per_face": {r["faces"]: 1000 * r["rebuild_s"] / r["faces"] for r in rebuilds},
        "repeats": repeats,
        "rows": rows,
        "rebuilds": rebuilds,
    }
