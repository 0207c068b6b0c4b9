"""Benchmark of the KB gateway: round trips, callbacks, disambiguation, snapshots, export.

Run with ``kbsearch bench kb``. Figures are medians of repeated timings on
this machine; no test asserts them.
"""

import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.observations import ObservedFace
from kbsearch.owl import export_owl


def _median_seconds(run: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _populate(kb: KnowledgeBase, count: int) -> tuple[list[str], list[str]]:
    """Assert ``count`` target candidates and as many twin distractors, with a seen front."""
    box = queries.shape_named(kb, "TargetBox")
    twin = queries.shape_named(kb, "TwinOrange")
    targets, distractors = [], []
    for i in range(count):
        pose = pose_from_2d(Pose2D(1.0 + 0.6 * i, 2.0, 0.0))
        targets.append(queries.create_object(kb, box, pose))
        distractors.append(queries.create_object(kb, twin, pose))
        x = 1.25 + 0.6 * i
        front = [[x, 1.85, 0.0], [x, 2.15, 0.0], [x, 2.15, 0.4], [x, 1.85, 0.4]]
        seen = queries.add_observed_face(kb, ObservedFace.from_corners("red", front))
        queries.use_face(kb, seen, targets[-1])
        queries.use_face(kb, seen, distractors[-1])
    return targets, distractors


def run(out=None, repeats: int = 5) -> dict:
    """Measure the KB and return its figures."""
    kb = KnowledgeBase()
    kb.reset()
    n_queries, n_callbacks = 2000, 2000
    model = [[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.4, 0.0], [0.0, 0.4, 0.0]]
    seen = [[x + 1.0, y, z] for x, y, z in model]
    round_trip = _median_seconds(
        lambda: [kb.tell("X is %p + 1", i) for i in range(n_queries)], repeats
    )
    callbacks = _median_seconds(
        lambda: kb.tell(
            "forall(between(1, %p, _), pose_fit(%p, %p, _, _))", n_callbacks, model, seen
        ),
        repeats,
    )
    targets, distractors = _populate(kb, 10)
    disambiguate = _median_seconds(
        lambda: queries.disambiguating_face(kb, targets, distractors), repeats
    )
    with tempfile.TemporaryDirectory() as tmp:
        snapshot = Path(tmp) / "kb.ttl"
        save = _median_seconds(lambda: kb.save_snapshot(snapshot), repeats)
        load = _median_seconds(lambda: kb.load_snapshot(snapshot), repeats)
    export = _median_seconds(lambda: export_owl(kb, "xml"), repeats)
    triples = len(kb.ask("snapshot_triple(_, _, _)"))
    kb.reset()
    return {
        "gateway_round_trip_ms": 1000 * round_trip / n_queries,
        "pose_fit_callbacks_per_s": n_callbacks / callbacks,
        "disambiguating_face_10_targets_10_distractors_ms": 1000 * disambiguate,
        "snapshot_triples": triples,
        "snapshot_save_ms": 1000 * save,
        "snapshot_load_ms": 1000 * load,
        "owl_export_xml_ms": 1000 * export,
        "repeats": repeats,
    }
