"""The mission sweep: a tiny suite, resuming, Dask, and a results file cut mid-line."""

import json

import pytest
import yaml

from conftest import run_cli
from kbsearch.errors import KbsearchError
from kbsearch.experiment import bench_missions
from kbsearch.mission.output import MissionResult, read_results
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
    assert len(rows) == 4 and {r.strategy for r in rows} == {"planned", "reactive"}
    assert {r.seed for r in rows} == {0}  # paired: the strategies share the seed
    again = run_cli(*args, "--resume", timeout=900)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["ran"] == 0
    assert len(read_results(tmp_path / "missions.jsonl")) == 4
    over = run_cli(*args, timeout=120)  # without --resume, nothing is overwritten
    assert over.returncode == 2 and "already holds 4 trials" in over.stderr
    assert len(read_results(tmp_path / "missions.jsonl")) == 4


def test_a_truncated_last_line_is_skipped(tmp_path, caplog):
    path = tmp_path / "missions.jsonl"
    row = {"scenario": "s1.yaml", "strategy": "planned", "seed": 0, "outcome": "found"}
    path.write_text(
        json.dumps({**row, "mission_time_s": 12.5}) + "\n" + '{"strategy": "reactive", "outc'
    )
    rows = read_results(path)
    assert rows == [MissionResult(**row, mission_time_s=12.5)]
    assert "missions.jsonl:2: skipped" in caplog.text


def test_a_line_that_holds_no_result_is_skipped_and_named(tmp_path, caplog):
    path = tmp_path / "missions.jsonl"
    path.write_text("{}\n[1, 2]\n")
    assert read_results(path) == []
    assert "missions.jsonl:1: no scenario" in caplog.text
    assert "missions.jsonl:2: expected a JSON object" in caplog.text


@pytest.mark.slow
def test_the_dask_path_runs_on_a_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump({**ONE_OBJECT, "name": "tiny", "robot": [6.3, 1.8, 2.385]}))
    suite = tmp_path / "suite.txt"
    suite.write_text(f"{path}\n")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        summary = bench_missions.run(
            tmp_path / "missions.jsonl",
            str(suite),
            ("reactive",),
            trials=1,
            time_limit=60,
            resume=False,
            scheduler=cluster.scheduler_address,
            progress=False,
        )
    assert summary["ran"] == 1
    (row,) = read_results(tmp_path / "missions.jsonl")
    assert row.strategy == "reactive" and row.outcome in {"found", "timeout"}
    assert row.mission_time_s > 0


def test_a_dask_cluster_with_threaded_workers_is_refused(tmp_path):
    distributed = pytest.importorskip("distributed")
    suite = tmp_path / "suite.txt"
    suite.write_text(f"{tmp_path / 'never-run.yaml'}\n")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        with pytest.raises(KbsearchError, match="--nthreads 1"):
            bench_missions.run(
                tmp_path / "missions.jsonl",
                str(suite),
                ("reactive",),
                scheduler=cluster.scheduler_address,
                progress=False,
            )


def test_resuming_after_a_cut_line_keeps_the_new_trials_apart(tmp_path):
    path = tmp_path / "missions.jsonl"
    row = {"scenario": "s1.yaml", "strategy": "planned", "seed": 0, "outcome": "found"}
    row |= {"mission_time_s": 10.0, "compute_share": 0.01}
    path.write_text(json.dumps(row) + '\n{"scenario": "s1.yaml", "strat')
    suite = tmp_path / "suite.txt"
    suite.write_text("")
    bench_missions.run(path, str(suite), ("planned",), resume=True, progress=False)
    with open(path, "a") as stream:
        stream.write(json.dumps({**row, "strategy": "reactive"}) + "\n")
    assert [r.strategy for r in read_results(path)] == ["planned", "reactive"]
