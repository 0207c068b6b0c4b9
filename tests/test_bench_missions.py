"""The mission sweep: a tiny suite, resuming, Dask, and a results file cut mid-line."""

import json
import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, run_cli
from kbsearch.errors import KbsearchError
from kbsearch.experiment import bench_missions
from kbsearch.mission.output import MissionResult, read_results
from test_mission import ONE_OBJECT


def _tiny_suite(tmp_path, yaws) -> Path:
    """A suite file of one-object scenarios, the robot starting at each of ``yaws``."""
    files = []
    for k, yaw in enumerate(yaws):
        path = tmp_path / f"tiny{k}.yaml"
        path.write_text(
            yaml.safe_dump({**ONE_OBJECT, "name": f"tiny{k}", "robot": [6.3, 1.8, yaw]})
        )
        files.append(str(path))
    suite = tmp_path / "suite.txt"
    suite.write_text("\n".join(files) + "\n")
    return suite


@pytest.mark.slow
def test_a_tiny_suite_runs_and_resume_does_no_work(tmp_path):
    suite = _tiny_suite(tmp_path, (2.385, -0.756))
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


def _workers(pid: int) -> list[int]:
    """The pool workers of the sweep ``pid`` (not multiprocessing's resource tracker)."""
    path = Path(f"/proc/{pid}/task/{pid}/children")
    children = [int(c) for c in path.read_text().split()] if path.exists() else []
    return [c for c in children if b"spawn_main" in _cmdline(c)]


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def _s1_sweep(tmp_path, *options: str, **popen) -> tuple[subprocess.Popen, list[int]]:
    """A sweep of s1's missions (a few seconds each) in two workers, with both started
    and into their first trials: the process and its workers."""
    suite = tmp_path / "suite.txt"
    suite.write_text(f"{ROOT / 'sim/scenarios/paper/s1.yaml'}\n")
    process = subprocess.Popen(
        [sys.executable, "-m", "kbsearch", "bench", "missions", "--suite", str(suite)]
        + ["--jobs", "2", "--out", str(tmp_path), *options],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **popen,
    )
    deadline = time.monotonic() + 60
    while len(_workers(process.pid)) < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    workers = _workers(process.pid)
    assert workers, "the sweep started no worker"
    time.sleep(1.0)  # let the workers take their trials
    return process, workers


@pytest.mark.slow
def test_a_sweep_survives_a_worker_killed_with_sigkill(tmp_path):
    """kill -9 of a pool child used to abort the sweep with BrokenProcessPool; now the
    trials it took down run again, and the file holds one line for each trial."""
    process, workers = _s1_sweep(
        tmp_path, "--strategies", "reactive", "--trials", "3", "--time-limit", "120"
    )
    os.kill(workers[0], signal.SIGKILL)
    out, err = process.communicate(timeout=300)
    assert process.returncode == 0, err[-2000:]
    rows = read_results(tmp_path / "missions.jsonl")
    assert sorted(r.seed for r in rows) == [0, 1, 2]
    assert all(r.outcome != "error" for r in rows), [r.error for r in rows]


def _signals_in_a_mission() -> tuple:
    from kbsearch.mission.context import StopRequest
    from kbsearch.mission.executive import _signals_to

    with _signals_to(StopRequest()):
        return signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)


def test_a_pool_worker_leaves_its_signals_to_the_pool():
    """A worker that took SIGTERM as a request to stop at the mission's next step lived
    on after its pool broke, and the sweep waited for it for ever (CI, after a kill -9)."""
    with ProcessPoolExecutor(1, initializer=bench_missions._ignore_ctrl_c) as pool:
        ctrl_c, term = pool.submit(_signals_in_a_mission).result()
    assert ctrl_c == signal.SIG_IGN and term == signal.SIG_DFL


def _ctrl_c_as_at_a_terminal() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.slow
def test_ctrl_c_ends_a_sweep_at_once_and_records_no_trial_cut_short(tmp_path):
    process, _ = _s1_sweep(
        tmp_path,
        *("--strategies", "reactive,planned", "--trials", "2"),
        start_new_session=True,  # its own process group, as at a terminal
        # and Ctrl-C not ignored, as it is in a job a script put in the background
        preexec_fn=_ctrl_c_as_at_a_terminal,
    )
    os.killpg(process.pid, signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130, err[-2000:]
    rows = read_results(tmp_path / "missions.jsonl")
    assert all(r.outcome != "error" for r in rows), [r.error for r in rows]
    assert len(rows) < 4


@pytest.mark.slow
def test_sigterm_ends_a_sweep_and_its_workers_and_keeps_what_it_finished(tmp_path):
    """A terminated sweep left its workers running trials for no one."""
    process, workers = _s1_sweep(tmp_path, "--strategies", "reactive", "--trials", "4")
    process.terminate()
    process.communicate(timeout=60)
    assert process.returncode == 128 + signal.SIGTERM
    deadline = time.monotonic() + 30
    while any(Path(f"/proc/{w}").exists() for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [w for w in workers if _cmdline(w)], "a worker outlived its sweep"
    assert all(r.outcome != "error" for r in read_results(tmp_path / "missions.jsonl"))


def test_resuming_with_other_options_is_refused_and_says_which(tmp_path):
    path = tmp_path / "missions.jsonl"
    row = {"scenario": "s1.yaml", "strategy": "planned", "seed": 0, "outcome": "found"}
    path.write_text(json.dumps({**row, "mission_time_s": 10.0, "time_limit_s": 1800.0}) + "\n")
    suite = tmp_path / "suite.txt"
    suite.write_text("")
    with pytest.raises(KbsearchError, match="--time-limit 60.0"):
        bench_missions.run(path, str(suite), ("planned",), time_limit=60.0, progress=False)
    with pytest.raises(KbsearchError, match="--max-scenes 50"):
        bench_missions.run(path, str(suite), ("planned",), max_scenes=50, progress=False)


def test_a_bad_scenario_in_a_suite_is_an_error_trial_and_the_rest_run(tmp_path):
    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump({**ONE_OBJECT, "name": "good"}))
    bad = tmp_path / "bad.yaml"
    bad.write_text("- not a scenario\n")
    suite = tmp_path / "suite.txt"
    suite.write_text(f"{bad}\n{good}\n")
    bench_missions.run(
        tmp_path / "missions.jsonl",
        str(suite),
        ("reactive",),
        jobs=1,
        time_limit=120,
        resume=False,
        progress=False,
    )
    rows = {Path(r.scenario).name: r for r in read_results(tmp_path / "missions.jsonl")}
    assert rows["bad.yaml"].outcome == "error" and "expected a mapping" in rows["bad.yaml"].error
    assert rows["good.yaml"].outcome in {"found", "timeout"}


def test_the_progress_bar_shows_on_a_terminal_only():
    import io

    from kbsearch.experiment.bench_missions import Progress
    from kbsearch.mission.output import MissionResult

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    def result(outcome: str) -> MissionResult:
        return MissionResult(
            scenario="s", strategy="planned", seed=0, objects=1, outcome=outcome,
            error=None, mission_time_s=1.0, time_limit_s=10.0,
        )  # fmt: skip

    piped, terminal = io.StringIO(), Terminal()
    for stream in (piped, terminal):
        bar = Progress(3, stream)
        for outcome in ("found", "timeout", "found"):
            bar.update(result(outcome))
    assert piped.getvalue() == ""
    assert "3/3" in terminal.getvalue() and "found=2" in terminal.getvalue()
    assert "failed=1" in terminal.getvalue()
