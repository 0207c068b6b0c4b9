"""The mission sweep: a tiny suite, resuming, and a results file cut mid-line."""

import json

import pytest
import yaml

from conftest import run_cli
from kbsearch.experiment.bench_missions import read_results
from test_mission import ONE_OBJECT


@pytest.mark.slow
def test_a_tiny_suite_runs_and_resume_does_no_work(tmp_path):
    files = []
    for k, yaw in enumerate((2.385, -0.756)):
        path = tmp_path / f"tiny{k}.yaml"
        path.write_text(
            yaml.safe_dump({**ONE_OBJECT, "name": f"tiny{k}", "robot": [6.3, 1.8, yaw]})
        )
        files.append(str(path))
    suite = tmp_path / "suite.txt"
    suite.write_text("\n".join(files) + "\n")
    args = [
        "bench",
        "missions",
        "--suite",
        str(suite),
        "--strategies",
        "planned,reactive",
        "--trials",
        "1",
        "--jobs",
        "2",
        "--time-limit",
        "60",
        "--out",
        str(tmp_path),
    ]
    first = run_cli(*args, timeout=900)
    assert first.returncode == 0, first.stderr
    assert json.loads(first.stdout)["ran"] == 4
    rows = read_results(tmp_path / "missions.jsonl")
    assert len(rows) == 4 and {r["strategy"] for r in rows} == {"planned", "reactive"}
    assert {r["seed"] for r in rows} == {0}  # paired: the strategies share the seed
    again = run_cli(*args, timeout=900)
    assert json.loads(again.stdout)["ran"] == 0
    assert len(read_results(tmp_path / "missions.jsonl")) == 4


def test_a_truncated_last_line_is_skipped(tmp_path, caplog):
    path = tmp_path / "missions.jsonl"
    path.write_text(
        json.dumps({"strategy": "planned", "outcome": "found"})
        + "\n"
        + '{"strategy": "reactive", "outc'
    )
    rows = read_results(path)
    assert rows == [{"strategy": "planned", "outcome": "found"}]
    assert "missions.jsonl:2: skipped" in caplog.text
