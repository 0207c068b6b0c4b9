"""`kbsearch bench` writes its figures to a results file (the figures are not asserted)."""

import json

from conftest import run_cli


def test_bench_kb_writes_a_results_file(tmp_path):
    done = run_cli("bench", "kb", "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    document = json.loads((tmp_path / "bench-kb.json").read_text())
    assert document["benchmark"] == "kb"
    figures = document["figures"]
    assert figures["snapshot_triples"] > 0
    assert all(figures[k] > 0 for k in ("gateway_round_trip_ms", "pose_fit_callbacks_per_s"))
