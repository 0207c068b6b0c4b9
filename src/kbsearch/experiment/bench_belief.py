"""Benchmark of the belief state (``kbsearch bench belief``).

Objects are placed apart and each is seen by one ambiguous face (a green
side shared by three shapes), so the scenes triple with each object. The
figure is the wall time of one more face observation against the number
of scenes it updates, callbacks included, and how the scene count grows.
"""

import time

import numpy as np

from kbsearch.belief import Belief
from kbsearch.geometry import Pose, Pose2D, matrix_to_quaternion, pose_from_2d
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.observations import ObservedFace


def _camera(point, eye_xy) -> Pose:
    eye = np.array([*eye_xy, 0.55])
    forward = np.array(point, float) - eye
    forward[2] = 0
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0, 0, 1])
    return Pose(
        eye, matrix_to_quaternion(np.column_stack([right, np.cross(forward, right), forward]))
    )


def _left_face(library, x: float, y: float) -> tuple[ObservedFace, Pose]:
    face = next(f for f in library["TargetBox"].faces if f.iri.endswith("_left"))
    corners = pose_from_2d(Pose2D(x, y, 0.0)).apply(face.corners())
    return ObservedFace.from_corners(face.colour, corners), _camera([x, y, 0.2], [x, y + 2.0])


def run(out=None, max_objects: int = 7) -> dict:
    """Grow the belief object by object; time each face update."""
    kb = KnowledgeBase()
    kb.reset()
    library = queries.shape_library(kb)
    belief = Belief(kb, library, "TargetBox", (9.0, 7.0), max_scenes=5000)
    rows = []
    for k in range(max_objects):
        x, y = 0.8 + 1.1 * (k % 7), 1.2 + 2.5 * (k // 7)
        face, camera = _left_face(library, x, y)
        before = belief.scene_count()
        start = time.perf_counter()
        update = belief.add_view([face], camera)
        rows.append(
            {
                "objects": k + 1,
                "scenes_before": before,
                "scenes_after": update.scenes,
                "update_s": time.perf_counter() - start,
            }
        )
    kb.reset()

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
        "rows": rows,
    }
