"""KB snapshots: Turtle round trips, refusals with line numbers, no code run."""

import pytest

from kbsearch.errors import SnapshotError
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.kb import queries
from kbsearch.observations import ObservedFace


def snapshot_triples(kb):
    return {(r["S"], r["P"], repr(r["O"])) for r in kb.ask("snapshot_triple(S, P, O)")}


def fill_abox(kb):
    box = queries.shape_named(kb, "TargetBox")
    obj = queries.create_object(kb, box, pose_from_2d(Pose2D(2.0, 3.0, 0.5)))
    corners = [[2.0, 3.0, 0.0], [2.3, 3.0, 0.0], [2.3, 3.0, 0.4], [2.0, 3.0, 0.4]]
    face = queries.add_observed_face(kb, ObservedFace.from_corners("red", corners, False))
    queries.use_face(kb, face, obj)


def test_snapshot_round_trip_gives_the_same_triples(kb, tmp_path):
    fill_abox(kb)
    before = snapshot_triples(kb)
    assert len(before) == 18  # object 3, its pose 8, the observed face 7
    kb.save_snapshot(tmp_path / "kb.ttl")
    kb.reset()
    assert snapshot_triples(kb) == set()
    kb.load_snapshot(tmp_path / "kb.ttl")
    assert snapshot_triples(kb) == before


def test_invalid_turtle_is_refused_with_its_line(kb, tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text('<a> <b> <c> .\n<a> <b> <d> .\n<a> <b> "open .\n')
    with pytest.raises(SnapshotError, match=r"bad\.ttl:4"):
        kb.load_snapshot(bad)
    assert snapshot_triples(kb) == set()


def test_snapshot_never_runs_code(kb, tmp_path):
    marker = tmp_path / "ran"
    evil = tmp_path / "evil.ttl"
    evil.write_text(f":- initialization(shell('touch {marker}')).\n")
    with pytest.raises(SnapshotError):
        kb.load_snapshot(evil)
    assert not marker.exists()


def test_missing_snapshot(kb, tmp_path):
    with pytest.raises(SnapshotError, match="no snapshot file"):
        kb.load_snapshot(tmp_path / "nope.ttl")


def test_unwritable_snapshot_leaves_nothing(kb, tmp_path):
    target = tmp_path / "missing-dir" / "kb.ttl"
    with pytest.raises(SnapshotError, match="cannot write"):
        kb.save_snapshot(target)
    assert not target.parent.exists()


def test_the_belief_over_the_targets_place_survives_a_snapshot(kb, tmp_path):
    box = queries.shape_named(kb, "TargetBox")
    kb.tell("search_set_target(%p)", box)
    kb.tell("unexplored_set([region([1.5, 2.5], 0.8), region([6.5, 4.5], 0.2)])")
    query = "findall(W-P, target_hypothesis(W, P), H)"
    before = kb.tell(query)["H"]
    assert len(before) == 2
    kb.save_snapshot(tmp_path / "kb.ttl")
    kb.reset()
    assert kb.tell(query)["H"] == []
    kb.load_snapshot(tmp_path / "kb.ttl")
    assert kb.tell(query)["H"] == before
