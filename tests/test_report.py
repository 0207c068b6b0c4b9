"""The sweep report, rebuilt from a fixture results file, and the oracle's lower bound."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from conftest import run_cli
from kbsearch.experiment.report import cells, markdown, paired_ratio
from kbsearch.mission.output import MissionResult
from kbsearch.resources import sim_dir


def _row(scenario, strategy, seed, outcome, time, replans=2, objects=2):
    return MissionResult.from_dict(
        _fields(scenario, strategy, seed, outcome, time, replans, objects)
    )


def _fields(scenario, strategy, seed, outcome, time, replans, objects):
    return {
        "scenario": f"sim/scenarios/paper/{scenario}.yaml",
        "strategy": strategy,
        "seed": seed,
        "objects": objects,
        "outcome": outcome,
        "mission_time_s": time,
        "time_limit_s": 1800.0,
        "replans": replans,
        "planning_s": 2.0,
        "perception_s": 1.0,
        "kb_s": 0.5,
        "motion_s": time - 3.5,
        "compute_share": 3.5 / time,
        "scenes_max": 4,
    }


ROWS = [
    _row("s1", "planned", 0, "found", 100.0, replans=1),
    _row("s1", "planned", 1, "found", 300.0, replans=3),
    _row("s1", "reactive", 0, "found", 200.0, replans=4),
    _row("s1", "reactive", 1, "timeout", 1800.0, replans=6),
    _row("s2", "planned", 0, "false_find", 50.0, objects=3),
    _row("s2", "reactive", 0, "found", 400.0, objects=3),
]


def test_the_table_counts_successes_and_means_over_them():
    table = {(c.scenario, c.strategy): c for c in cells(ROWS)}
    planned = table["s1", "planned"]
    assert (planned.trials, planned.found, planned.false_finds) == (2, 2, 0)
    assert planned.mean_time_s == 200.0 and planned.median_time_s == 200.0
    assert planned.mean_replans == 2.0
    reactive = table["s1", "reactive"]
    assert reactive.found == 1 and reactive.mean_time_s == 200.0
    assert reactive.weighted_time_s == pytest.approx((200.0 + 1800.0) / 2)
    wrong = table["s2", "planned"]
    assert wrong.found == 0 and wrong.false_finds == 1 and wrong.mean_time_s is None
    assert wrong.weighted_time_s == 1800.0  # a false find counts as the time limit
    assert wrong.objects == 3


def test_the_paired_ratio_uses_only_trials_both_found():
    p = paired_ratio(ROWS, "planned", "reactive", np.random.default_rng(0))
    assert p.pairs == 1  # only (s1, seed 0) was found by both
    assert p.ratio == pytest.approx(0.5) and p.low == p.high == pytest.approx(0.5)
    # every shared trial, failures at the limit: (100 + 300 + 1800) / (200 + 1800 + 400)
    assert p.weighted_ratio == pytest.approx(2200 / 2400)


def test_the_bootstrap_interval_brackets_the_ratio():
    rows = []
    for seed, (a, b) in enumerate([(100, 250), (120, 180), (300, 310), (90, 400), (200, 260)]):
        rows += [_row("s1", "planned", seed, "found", a), _row("s1", "reactive", seed, "found", b)]
    p = paired_ratio(rows, "planned", "reactive", np.random.default_rng(1))
    assert p.pairs == 5
    assert p.ratio == pytest.approx(810 / 1400)
    assert p.low < p.ratio < p.high < 1.0


def test_markdown_lists_every_cell_and_the_oracle():
    text = markdown(ROWS, {"s1": 20.0, "s2": None})
    assert "| s1 (2) | planned | 2/2 | 0 | 200.0 | 200.0 | 200.0 | 10.0x |" in text
    assert "| s2 (3) | planned | 0/1 | 1 | - |" in text
    assert "| planned / reactive | 1 | 0.50 |" in text
    assert "| s1 | 20.0 |" in text and "| s2 | - |" in text


def test_each_planned_strategy_is_paired_with_reactive_the_oracle_and_its_ablations():
    paper = [
        dataclasses.replace(r, strategy="planned-knowledge")
        for r in ROWS
        if r.strategy == "planned"
    ]
    slow = dataclasses.replace(paper[0], mission_time_s=250.0)  # s1 seed 0: 250 s against 200 s
    chosen = {"run": "plan", "hypotheses": 2, "plan_observations": 1, "plan_below_fixed": True}
    planned = [
        dataclasses.replace(r, plans=[{"observations": 1, "chosen": chosen}] * 2)
        for r in ROWS
        if r.strategy == "planned"
    ]
    rows = [r for r in ROWS if r.strategy == "reactive"] + planned + [slow, *paper[1:]]
    text = markdown(rows, {"s1": 20.0, "s2": None})
    assert "| planned / reactive | 1 | 0.50 |" in text
    assert "| planned-knowledge / reactive | 1 | 1.25 |" in text
    assert "| 1 of 1 |" in text  # planned-knowledge more than 10 % slower than reactive in s1
    assert "| planned / planned-knowledge | 2 |" in text
    assert "| planned | 2 | 10.00 |" in text  # 100 and 300 s against 20 s: median 10
    assert "| planned | 6 | 6 | 6 | 6 |" in text  # two rounds in each of three missions


def test_kbsearch_report_writes_tables_and_figures(tmp_path):
    results = tmp_path / "missions.jsonl"
    rows = [
        dict(r.as_dict(), scenario=str(sim_dir() / "scenarios" / "paper" / Path(r.scenario).name))
        for r in ROWS
    ]
    results.write_text("".join(json.dumps(r) + "\n" for r in rows) + '{"scenario": "s1", "str')
    done = run_cli("report", str(results), "--out", str(tmp_path / "report"), timeout=300)
    assert done.returncode == 0, done.stderr
    assert "| s1 (2) | planned | 2/2 |" in done.stdout
    assert "skipped a truncated" in done.stderr
    for name in ("report.md", "fig6.png", "growth.png"):
        assert (tmp_path / "report" / name).stat().st_size > 1000
    oracle = [line for line in done.stdout.splitlines() if line.startswith("| s1 |")]
    assert oracle and float(oracle[0].split("|")[2]) > 1.0


def test_kbsearch_report_on_a_missing_file_is_one_line_and_status_2(tmp_path):
    done = run_cli("report", str(tmp_path / "nothing.jsonl"))
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and "no such results file" in done.stderr


def test_the_oracle_view_of_s1_is_quick_and_reachable():
    """An all-knowing robot needs well under a minute in s1, from a pose it can reach,
    seeing the target's faces whole."""
    from kbsearch.experiment.truth import oracle_view
    from kbsearch.loading import open_scenario

    loaded = open_scenario(sim_dir() / "scenarios" / "paper" / "s1.yaml")
    view = oracle_view(loaded.scenario, loaded.library)
    assert view is not None
    assert 1.0 < view.time_s < 60.0
    assert view.faces and all(
        face.startswith(loaded.library["TargetBox"].iri) for face in view.faces
    )
    start = loaded.scenario.robot_start
    assert view.distance_m >= np.hypot(view.pose.x - start.x, view.pose.y - start.y) - 0.15


def test_where_no_one_view_tells_the_target_apart_the_oracle_takes_two():
    """s8: each view of the target shows one face, and no one face tells it from every
    distractor; two captures do, and their faces together tell it apart."""
    from kbsearch.experiment.truth import _tells_apart, oracle_view
    from kbsearch.loading import open_scenario

    loaded = open_scenario(sim_dir() / "scenarios" / "paper" / "s8.yaml")
    view = oracle_view(loaded.scenario, loaded.library)
    assert view is not None and view.via is not None
    target = loaded.scenario.target_object()
    faces = [f for f in loaded.library[target.shape].faces if f.iri in view.faces]
    distractors = [
        loaded.library[o.shape] for o in loaded.scenario.objects if o.shape != target.shape
    ]
    assert _tells_apart(faces, distractors) and len(faces) >= 2
    assert all(not _tells_apart([f], distractors) for f in faces)
    legs = np.hypot(view.via.x - view.pose.x, view.via.y - view.pose.y)
    assert view.distance_m >= legs - 0.15
    assert view.time_s >= view.distance_m / 0.3  # at the robot's 0.3 m/s


def test_a_telling_face_against_a_container_makes_the_target_undiscernible():
    """TwinBlueFront differs from the target only in its front. With the front 0.35 m
    from a container, no view tells the two apart; turned to the open floor, one does."""
    from kbsearch.experiment.truth import undiscernible_from
    from kbsearch.loading import open_scenario
    from kbsearch.world.scenario import check_scenario

    loaded = open_scenario(sim_dir() / "scenarios" / "paper" / "s1.yaml")
    raw = {
        "aoi": [9.0, 7.0],
        "robot": [1.0, 1.0, 0.0],
        "target": "TargetBox",
        "objects": [{"shape": "TargetBox", "pose": [4.5, 3.0, 0.0]}],  # front faces +x
        "obstacles": [{"size": [0.6, 3.0, 1.0], "pose": [5.4, 3.0, 0.0]}],
    }
    blocked = check_scenario(raw, loaded.library)
    assert "TwinBlueFront" in undiscernible_from(blocked, loaded.library)
    raw["objects"][0]["pose"][2] = np.pi  # the front to the open floor
    assert undiscernible_from(check_scenario(raw, loaded.library), loaded.library) == []


def test_the_plans_are_counted_against_the_fixed_order():
    def plan(expected, planner, fixed, observations=0):
        return {
            "expected_s": expected,
            "planner_expected_s": planner,
            "fixed_order_s": fixed,
            "observations": observations,
        }

    plans = [plan(40.0, 55.0, 40.0), plan(30.0, 30.0, 35.0, 1), plan(50.0, 60.0, 45.0, 2)]
    row = dataclasses.replace(_row("s1", "planned", 2, "found", 100.0), plans=plans)
    text = markdown([row])
    assert "| 3 | 2 | 1 | 1 | 2 |" in text  # rounds, observing, dearer, cheaper, planner's


def test_the_report_says_where_the_time_went():
    from dataclasses import replace

    rows = [
        replace(ROWS[0], first_target_sight_s=40.0, blocked_moves=2, path_length_m=10.0),
        replace(ROWS[1], first_target_sight_s=60.0, blocked_moves=0, path_length_m=30.0),
        replace(ROWS[4], first_target_sight_s=None),  # a false find: no sight, no locating
    ]
    text = markdown(rows, {"s1": 20.0})
    # first sight 50 s on average; then 60 and 240 s to locate: 150 s
    assert "| s1 | planned | 50.0 | 150.0 | 1.0 | 20.0 | 20.0 |" in text
    assert "| s2 | planned | - | - | 0.0 | 0.0 | - |" in text


def test_the_report_says_how_the_belief_held_up():
    """Per strategy: the unexplained share and causes, trials with a rebuild, the largest
    scene count, trials at the cap, how the KB's time per observation grew, and rounds."""
    from dataclasses import replace

    rows = [
        replace(
            ROWS[0],
            observations=300,
            unexplained_faces=3,
            unexplained_causes={"partial": 2, "belief": 1},
            belief_rebuilds=1,
            scenes_max=40,
            largest_factor_max=12,
            kb_ms_per_observation=[10.0, 11.0, 12.0, 15.0],
            kb_by_faces_seen=[[250, 2.5], [50, 1.0], [0, 0.0], [0, 0.0], [0, 0.0]],
            round_planning_s=[0.5, 1.5],
        ),
        replace(
            ROWS[1],
            observations=100,
            unexplained_faces=1,
            unexplained_causes={"partial": 1},
            belief_exact=False,
            kb_ms_per_observation=[10.0, 10.0, 10.0, 25.0],
            kb_by_faces_seen=[[100, 1.5], [0, 0.0], [0, 0.0], [0, 0.0], [0, 0.0]],
            round_planning_s=[0.7],
        ),
    ]
    text = markdown(rows)
    assert (
        "| planned | 400 | 4 (1.0 %) | 1/2 | 1 | 40 | 12 | 1 | 2.00 (2.50) | 0.70 (1.50) "
        "| partial 3, belief 1 |" in text
    )
    # pooled: 4 s over 350 faces in the first bin, 1 s over 50 in the second
    assert "| planned | 11.4 (350) | 20.0 (50) | - | - | - |" in text
