"""Missions: finding the target, repeatability, faults and interruptions, the outputs."""

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import ROOT, run_cli
from kbsearch.cli import STRATEGY_NAMES
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.mission import MissionConfig, run_mission
from kbsearch.mission.executive import STRATEGIES
from kbsearch.mission.output import WALL_CLOCK_FIELDS, MissionResult

# One TargetBox; from the start the robot sees its yellow right face and red front:
# only the target has both, so the first capture can settle it.
ONE_OBJECT = {
    "name": "one-object",
    "aoi": [9.0, 7.0],
    "robot": [6.3, 1.8, 2.385],
    "target": "TargetBox",
    "objects": [{"shape": "TargetBox", "pose": [4.5, 3.5, 0.0]}],
    "obstacles": [{"size": [2.0, 0.6, 1.0], "pose": [2.0, 6.0, 0.0]}],
}

# The target and a twin that shares its blue back, which the robot sees first.
TWINS = {
    **ONE_OBJECT,
    "name": "twins",
    "robot": [1.5, 3.5, 0.0],
    "objects": [
        {"shape": "TargetBox", "pose": [4.5, 3.5, 0.0]},
        {"shape": "TwinOrange", "pose": [7.5, 1.2, 1.5708]},
    ],
}


@pytest.fixture
def one_object(tmp_path):
    path = tmp_path / "one-object.yaml"
    path.write_text(yaml.safe_dump(ONE_OBJECT))
    return path


@pytest.mark.slow
@pytest.mark.parametrize("strategy", ["planned", "reactive", "frontier"])
def test_a_one_object_scenario_is_found(one_object, tmp_path, strategy):
    out = tmp_path / strategy
    result = run_mission(
        MissionConfig(
            one_object, strategy, seed=1, out=out, time_limit=300, pictures=strategy == "planned"
        )
    )
    assert result.outcome == "found", result.error
    found = result.target_found_at
    assert np.hypot(found[0] - 4.5, found[1] - 3.5) < 0.25
    # the target's faces are in view from the start: first seen at the first capture
    assert result.first_target_sight_s is not None
    assert 0.0 <= result.first_target_sight_s <= result.mission_time_s
    saved = json.loads((out / "result.json").read_text())
    for key in (
        "outcome",
        "mission_time_s",
        "motion_s",
        "planning_s",
        "perception_s",
        "kb_s",
        "replans",
        "scenes_max",
        "captures",
        "path_length_m",
        "unexplained",
        "unexplained_causes",
    ):
        assert key in saved
    assert len(saved["kb_ms_per_observation"]) in (0, 4)
    by_history = saved["kb_by_faces_seen"]  # every face observation in one bin
    assert sum(faces for faces, _ in by_history) == saved["observations"]
    if strategy == "planned":  # each planned round's compute, beside its plan
        assert len(saved["round_planning_s"]) == len(saved["plans"])
    assert (out / "events.log").read_text().strip()
    assert (out / "kb.ttl").stat().st_size > 0
    if strategy == "planned":
        assert (out / "map.png").read_bytes()[:4] == b"\x89PNG"
        assert (out / "mission.gif").read_bytes()[:3] == b"GIF"


@pytest.mark.slow
@pytest.mark.parametrize("strategy", ["planned-paper", "planned-knowledge", "planned-no-branch"])
def test_each_ablation_finds_the_target_in_the_twins(tmp_path, strategy):
    path = tmp_path / "twins.yaml"
    path.write_text(yaml.safe_dump(TWINS))
    result = run_mission(MissionConfig(path, strategy, 0, None, 300, False, pictures=False))
    assert result.outcome == "found", result.error
    assert result.plans
    if strategy == "planned-no-branch":
        assert all(p["observations"] == 0 for p in result.plans)
    if strategy == "planned-knowledge":  # each round ran the cheapest of three plans
        runs = {p["chosen"]["run"] for p in result.plans}
        assert runs <= {"plan", "fixed order", "looking tour"}


def test_the_command_line_names_every_strategy_and_no_other():
    assert set(STRATEGY_NAMES) == set(STRATEGIES)


@pytest.mark.slow
def test_the_same_seed_without_compute_time_gives_the_same_result(tmp_path):
    scenario = ROOT / "sim" / "scenarios" / "paper" / "s2.yaml"
    results = []
    for k in range(2):
        done = run_cli(
            "run",
            str(scenario),
            "--strategy",
            "reactive",
            "--seed",
            "3",
            "--time-limit",
            "90",
            "--no-compute-time",
            "--no-pictures",
            "--out",
            str(tmp_path / f"r{k}"),
            timeout=600,
        )
        assert done.returncode in (0, 1), done.stderr
        result = json.loads((tmp_path / f"r{k}" / "result.json").read_text())
        for key in WALL_CLOCK_FIELDS:
            result.pop(key)
        results.append(result)
    assert results[0] == results[1]
    assert results[0]["captures"] > 1


def _started_mission(out: Path) -> subprocess.Popen:
    """A long mission in its own process (frontier never finds s5's target), returned once
    its progress line shows it has made a capture."""
    process = subprocess.Popen(
        [sys.executable, "-m", "kbsearch", "run", str(ROOT / "sim/scenarios/paper/s5.yaml")]
        + ["--strategy", "frontier", "--no-pictures", "--progress", "--out", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    seen = b""
    deadline = time.monotonic() + 120
    while b"step" not in seen and time.monotonic() < deadline:
        seen += os.read(process.stderr.fileno(), 256)
    assert b"step" in seen, seen[-500:]
    return process


@pytest.mark.slow
@pytest.mark.parametrize(
    "signum, reason",
    [(signal.SIGINT, "interrupted by the user"), (signal.SIGTERM, "terminated (SIGTERM)")],
)
def test_a_signalled_mission_still_writes_its_result_and_log(tmp_path, signum, reason):
    out = tmp_path / "signalled"
    process = _started_mission(out)
    process.send_signal(signum)
    process.communicate(timeout=120)
    assert process.returncode == 1
    result = json.loads((out / "result.json").read_text())
    assert result["outcome"] == "error" and result["error"] == reason
    assert result["captures"] >= 1
    events = (out / "events.log").read_text().splitlines()
    assert events[-1].endswith(f"stopped: {reason}")
    assert not list(out.glob(".*.tmp"))


@pytest.mark.slow
def test_a_mission_stops_at_its_time_limit_within_a_step(tmp_path):
    result = run_mission(
        MissionConfig(
            ROOT / "sim/scenarios/paper/s5.yaml", "frontier", 0, None, 30.0, False, pictures=False
        )
    )
    assert result.outcome == "timeout"
    # A step is a 0.5 m piece of a move (1.7 s at 0.3 m/s) and its turn, or a capture.
    assert 30.0 <= result.mission_time_s < 30.0 + 0.5 / 0.3 + np.pi / 0.8 + 1.5


def test_a_reused_out_folder_is_refused_unless_forced(tmp_path):
    out = tmp_path / "out"
    (out / "pddl").mkdir(parents=True)
    for name in ("result.json", "map.png", "mission.gif"):
        (out / name).write_text("old")
    (out / "pddl" / "search-1.plan.json").write_text("{}")
    (out / "notes.txt").write_text("the user's own")
    refused = run_cli("run", str(ROOT / "sim/scenarios/paper/s1.yaml"), "--out", str(out))
    assert refused.returncode == 2 and "--force" in refused.stderr
    assert (out / "map.png").read_text() == "old"
    from kbsearch.mission.output import clear_mission

    clear_mission(out, force=True)
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]


def test_a_failing_part_ends_the_mission_with_a_written_failure(tmp_path):
    # The planned strategy with FF, which this machine does not have; the robot starts
    # facing away from the target, so the first round must call the planner.
    scenario = tmp_path / "away.yaml"
    scenario.write_text(yaml.safe_dump({**ONE_OBJECT, "robot": [6.3, 1.8, -0.756]}))
    env = {**os.environ, "PATH": str(tmp_path)}
    out = tmp_path / "failed"
    done = run_cli(
        "run",
        str(scenario),
        "--planner",
        "ff",
        "--no-pictures",
        "--out",
        str(out),
        "--time-limit",
        "60",
        env=env,
        timeout=300,
    )
    result = json.loads((out / "result.json").read_text())
    assert result["outcome"] == "error" and "no ff binary" in result["error"]
    assert done.returncode == 1 and "mission failed" in done.stderr


@pytest.mark.slow
def test_a_planner_that_crashes_mid_mission_leaves_the_round_to_the_greedy_choice(
    tmp_path, monkeypatch
):
    """The planned strategy with an ``ff`` on the PATH that crashes on every call: each
    round falls back to visiting its inspection points greedily (``_visit_greedily``),
    says so, and the mission goes on to find the target."""
    ff = tmp_path / "bin" / "ff"
    ff.parent.mkdir()
    ff.write_text("#!/bin/sh\necho 'Segmentation fault' >&2\nexit 139\n")
    ff.chmod(0o755)
    monkeypatch.setenv("PATH", f"{ff.parent}{os.pathsep}{os.environ['PATH']}")
    scenario = tmp_path / "away.yaml"  # facing away: the first round must call the planner
    scenario.write_text(yaml.safe_dump({**ONE_OBJECT, "robot": [6.3, 1.8, -0.756]}))
    out = tmp_path / "crashing"
    result = run_mission(
        MissionConfig(
            scenario, "planned", 0, out, 600, False, planner="ff", pictures=False, record=False
        )
    )
    assert result.outcome == "found", result.error
    assert result.planner_fallbacks >= 1
    events = (out / "events.log").read_text()
    assert "the planner failed (FF found no plan (status 139))" in events
    assert "the reactive choice instead" in events


@contextlib.contextmanager
def _mission_context(path, scenario: dict):
    """A mission's context in ``scenario`` (written to ``path``): the simulated world,
    an empty map and a belief of only the shape library, as a mission starts."""
    from kbsearch.kb.belief import Belief
    from kbsearch.kb.callbacks import GeometryContext
    from kbsearch.loading import open_scenario
    from kbsearch.mapping import VoxelMap
    from kbsearch.mission.context import MissionContext
    from kbsearch.perception import FaceDetector
    from kbsearch.robot import DEFAULT_ROBOT
    from kbsearch.world.sim import SimulatedWorld

    path.write_text(yaml.safe_dump(scenario))
    loaded = open_scenario(path)
    rng = np.random.default_rng(0)
    target = Pose2D(*scenario["objects"][0]["pose"])
    with SimulatedWorld(loaded.scenario, loaded.library, loaded.palette, rng) as world:
        voxels = VoxelMap(loaded.scenario.aoi)
        geometry = GeometryContext.of(loaded.library, voxels)
        belief = Belief(
            loaded.kb, loaded.library, "TargetBox", loaded.scenario.aoi, geometry=geometry
        )
        detector = FaceDetector(loaded.palette, rng)
        yield MissionContext(world, DEFAULT_ROBOT, belief, voxels, detector, target, 600, True, rng)


def test_a_blocked_move_is_reported_marks_the_map_and_forces_a_replan(tmp_path):
    from types import SimpleNamespace

    from kbsearch.mapping import OCCUPIED
    from kbsearch.mission.context import BACK_OUT_M
    from kbsearch.mission.environment import RobotEnvironment
    from kbsearch.mission.strategies import look_around
    from kbsearch.search.problem import SearchProblem

    corridor = {
        **ONE_OBJECT,  # a corridor 1 m wide, which a kerb across it closes
        "aoi": [9.0, 1.0],
        "robot": [1.0, 0.5, 0.0],
        "objects": [{"shape": "TargetBox", "pose": [8.3, 0.5, 1.5708]}],
        "obstacles": [{"size": [0.2, 1.0, 0.04], "pose": [2.3, 0.5, 0.0]}],
    }
    with _mission_context(tmp_path / "wall.yaml", corridor) as ctx:
        world, voxels = ctx.robot, ctx.voxels
        # The kerb is lower than what the map holds as an obstacle: only the bumper finds
        # it (the camera finds what is taller, and the robot goes round or stops before).
        # The move is a planned round's NAVIGATE; its failure ends the round, so that the
        # problem is built anew (a replan).
        problem = SearchProblem("blocked", (world.pose(), Pose2D(4.0, 0.5, 0.0)), (), (), 1, ())
        environment = RobotEnvironment(ctx, problem)
        move = SimpleNamespace(name="navigate e0 w0 w1", schema="navigate", args=("e0", "w0", "w1"))
        assert not environment.act(move)
        assert environment.finished() and ctx.record.replans == 1
        assert ctx.record.blocked_moves == 1
        assert world.pose().x < 2.2 - 0.15
        ahead = [[world.pose().x + 0.3, 0.5, 0.2]]
        assert voxels.state_at(np.array(ahead))[0] == OCCUPIED
        assert any("blocked" in e for e in ctx.record.events)
        # Walled in by what it felt, the robot looks around: first it backs out the way it
        # came, where its body fitted, and faces what it felt ...
        bumped, driven = world.pose(), ctx.record.path_length_m
        look_around(ctx)
        assert world.pose().x == pytest.approx(bumped.x - BACK_OUT_M, abs=0.01)
        assert abs(world.pose().yaw) < 0.05 and ctx.record.path_length_m > driven + 0.9
        assert voxels.felt.any() and "backing out" in ctx.record.events[-2]
        # ... and, shut in still with no bump since, it forgets what it felt.
        look_around(ctx)
        assert not voxels.felt.any()
        assert "forgot" in " ".join(ctx.record.events)


def test_the_way_back_follows_the_track_back_from_its_end_for_so_many_metres():
    from kbsearch.mission.context import way_back

    track = [Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0), Pose2D(1.0, 0.5, 1.0)]
    track.append(Pose2D(1.0, 0.5, 2.0))  # a turn where it stands: no way back of its own
    way = way_back(track, 0.8)
    assert [(p.x, p.y) for p in way] == [(1.0, 0.0), pytest.approx((0.7, 0.0))]
    assert way_back(track, 5.0)[-1] == Pose2D(0.0, 0.0, 0.0)
    assert way_back(track[:1], 1.0) == []


def test_a_move_with_no_way_ends_the_round_without_a_second_try(tmp_path):
    """A planned round's move is tried once more only after a bump, whose mark may open
    another way. Where the map holds no way at all (or closed it as often as a move
    re-routes), a second try drives the same search again (search07 seed 1 spent 23 s so,
    ending 4 m from where it began)."""
    from types import SimpleNamespace

    from kbsearch.mission.environment import RobotEnvironment
    from kbsearch.search.problem import SearchProblem

    walled = {
        **ONE_OBJECT,
        "aoi": [9.0, 2.0],
        "robot": [1.0, 1.0, 0.0],
        "objects": [{"shape": "TargetBox", "pose": [8.0, 1.0, 0.0]}],
        "obstacles": [],
    }
    with _mission_context(tmp_path / "walled.yaml", walled) as ctx:
        ctx.voxels.hits[40:42, :, 1:8] = 1  # a wall the map holds, across the whole AoI
        goal = Pose2D(6.0, 1.0, 0.0)
        problem = SearchProblem("walled", (ctx.robot.pose(), goal), (), (), 1, ())
        move = SimpleNamespace(name="navigate e0 w0 w1", schema="navigate", args=("e0", "w0", "w1"))
        environment = RobotEnvironment(ctx, problem)
        assert not environment.act(move) and environment.finished()
        assert sum("no path to" in e for e in ctx.record.events) == 1
        assert ctx.record.blocked_moves == 0


def test_a_wall_the_camera_maps_on_the_way_is_gone_round_without_a_bump(tmp_path):
    """The straight way to the goal crosses a wall the map does not hold yet. The camera
    maps it as the robot drives, the way ahead closes, and the robot plans anew from
    where it stands: round the wall's end, no bump (search21 seed 0 bumped 18 times)."""
    room = {
        **ONE_OBJECT,
        "aoi": [6.0, 4.0],
        "robot": [1.0, 2.0, 0.0],
        "objects": [{"shape": "TargetBox", "pose": [5.5, 3.5, 0.0]}],
        "obstacles": [{"size": [0.2, 1.2, 1.0], "pose": [3.0, 2.0, 0.0]}],  # y 1.4 to 2.6 m
    }
    with _mission_context(tmp_path / "room.yaml", room) as ctx:
        assert not ctx.voxels.obstacles().any()
        assert ctx.go_to(Pose2D(5.0, 2.0, 0.0))
        assert ctx.record.blocked_moves == 0
        assert any(abs(p.y - 2.0) > 0.8 for p in ctx.record.track)  # round one end
        assert np.hypot(ctx.robot.pose().x - 5.0, ctx.robot.pose().y - 2.0) < 0.05


def test_a_target_candidate_the_plan_did_not_know_ends_the_round(tmp_path):
    """The round's plan was made before the target could be anywhere; a capture that
    shows the twins' shared blue back (the target may be there) ends it."""
    from kbsearch.mission.environment import RobotEnvironment
    from kbsearch.search.problem import SearchProblem

    with _mission_context(tmp_path / "twins.yaml", TWINS) as ctx:
        problem = SearchProblem("before", (ctx.robot.pose(), Pose2D(4.0, 6.0, 0.0)), (), (), 1, ())
        environment = RobotEnvironment(ctx, problem)
        assert not environment.finished()
        ctx.sense()
        assert ctx.outcome is None and ctx.belief.target_candidates()
        assert environment.finished()
        assert any("which the round's plan did not know" in e for e in ctx.record.events)
        assert not RobotEnvironment(ctx, problem).finished()  # a new round knows it


def test_a_look_that_was_to_see_a_face_whole_and_did_not_ends_the_round(tmp_path):
    """A point chosen to see a target face whole may not see it (search02 seed 3: a
    container the map did not hold yet hid it, and the robot drove 85 s more of its tour
    with half the belief on the candidate). A look from such a point that leaves the
    target's candidates as they were, and saw none of its faces whole, is kept: later
    rounds do not count views beside it as seeing the face. It ends the round unless the
    points left hold a greater chance. A look that sees the face whole, and a look from
    another point, go on."""
    from dataclasses import replace
    from types import SimpleNamespace

    from kbsearch.mission.environment import RobotEnvironment
    from kbsearch.search.inspection import inspection_points
    from kbsearch.search.problem import SearchProblem

    with _mission_context(tmp_path / "twins.yaml", TWINS) as ctx:
        whole = tuple(f.corners for f in ctx.sense() if f.complete)  # the twins' blue back
        assert whole and ctx.outcome is None and ctx.belief.target_candidates()
        here = ctx.robot.pose()
        problem = SearchProblem("looks", (here, here), (), (), 1, ())
        look = SimpleNamespace(name="sense-view-cone w1", schema="sense-view-cone", args=("w1",))
        seeing = RobotEnvironment(ctx, problem, telling={1: whole})  # it sees them whole
        assert seeing.act(look) and not seeing.finished() and not ctx.failed_looks
        ctx.turn_to(np.pi)  # now it looks away from them
        here = ctx.robot.pose()
        other = RobotEnvironment(ctx, problem, telling={2: whole})  # not this point's faces
        assert other.act(look) and not other.finished() and not ctx.failed_looks
        environment = RobotEnvironment(ctx, problem, telling={1: whole})
        assert environment.act(look) and environment.finished()
        assert "left the target's candidates as they were: replan" in ctx.record.events[-1]
        assert ctx.failed_looks == [(here, whole)]
        # Where the points left hold more than the look did, the round goes on with them.
        more_left = replace(problem, waypoints=(here, here, here), chances=(0.0, 0.2, 0.3))
        environment = RobotEnvironment(ctx, more_left, telling={1: whole})
        assert environment.act(look) and not environment.finished()
        assert len(ctx.failed_looks) == 2

        def telling_near_here(failed):
            points = inspection_points(
                np.random.default_rng(1), ctx.voxels, here, targets=whole, failed=failed
            )
            return [
                p
                for p in points
                if p.telling and np.hypot(p.pose.x - here.x, p.pose.y - here.y) < 1
            ]

        assert telling_near_here(())
        assert not telling_near_here(ctx.failed_looks)


def test_a_look_that_sees_a_candidate_and_makes_it_likelier_ends_the_round(tmp_path):
    """A round's points are weighed by the chances of the target's candidates as the
    round began (search06 seed 2: a look told two of three shapes apart, and the robot
    drove 90 s more of a tour chosen for the three). A look that sees a candidate and
    makes it likelier ends the round; one that leaves the chances as they were, does not
    see the candidate, or only rules a candidate out, goes on."""
    from types import SimpleNamespace

    from kbsearch.mission.environment import RobotEnvironment
    from kbsearch.search.problem import SearchProblem

    look = SimpleNamespace(name="sense-view-cone w1", schema="sense-view-cone", args=("w1",))

    def first_look(ctx) -> tuple[RobotEnvironment, float]:
        """The blue back seen, the round's environment and the candidate's chance."""
        ctx.sense()
        hypotheses, _ = ctx.weigh_target_places()  # the unseen floor holds the rest
        (candidate,) = [h for h in hypotheses if h.where == "candidate"]
        assert 0 < candidate.weight < 1
        problem = SearchProblem("looks", (ctx.robot.pose(), ctx.robot.pose()), (), (), 1, ())
        again = RobotEnvironment(ctx, problem, by_belief=True)
        assert again.act(look) and not again.finished()  # the same view: the same chances
        return RobotEnvironment(ctx, problem, by_belief=True), candidate.weight

    with _mission_context(tmp_path / "twins.yaml", TWINS) as ctx:
        environment, before = first_look(ctx)
        assert ctx.go_to(Pose2D(4.5, 5.6, -np.pi / 2))  # to see the left face they share
        unseen = RobotEnvironment(ctx, environment.problem, by_belief=True)
        unseen.weights = environment.weights  # as if the look had seen none of its faces
        paper = RobotEnvironment(ctx, environment.problem)  # a round not weighed so
        assert environment.act(look) and environment.finished() and ctx.outcome is None
        (after,) = [h for h in ctx.belief.target_hypotheses() if h.where == "candidate"]
        assert after.weight > before
        assert ctx.record.events[-1].endswith(
            f"saw a target candidate and made it likelier ({before:.2f} at (4.50, 3.50) to "
            f"{after.weight:.2f} at (4.50, 3.50)): replan"
        )
        unseen._after_look(1, seen=[])
        assert not unseen.finished()
        paper._after_look(1, seen=ctx.sense())
        assert not paper.finished()
    twin_first = {  # the twin shows its blue back first; the target is behind the robot
        **TWINS,
        "objects": [
            {"shape": "TargetBox", "pose": [0.6, 0.6, 0.0]},
            {"shape": "TwinOrange", "pose": [4.5, 3.5, 0.0]},
        ],
    }
    with _mission_context(tmp_path / "twin-first.yaml", twin_first) as ctx:
        environment, _ = first_look(ctx)
        assert ctx.go_to(Pose2D(4.5, 2.0, np.pi / 2))  # to see the twin's orange right face
        assert environment.act(look) and not environment.finished()
        assert ctx.belief.target_candidates() == []


@pytest.mark.slow
def test_the_planned_run_sees_the_telling_faces_before_it_settles(tmp_path):
    """From the start the robot sees only the target's blue back, which the twins share.
    It must see, whole or in part, the yellow right face (TwinOrange has orange there)
    and the red front (TwinBlueFront has blue) before the KB settles on the target; its
    plans are kept."""
    from kbsearch.kb import KnowledgeBase

    path = tmp_path / "twins.yaml"
    path.write_text(yaml.safe_dump(TWINS))
    out = tmp_path / "run"
    result = run_mission(MissionConfig(path, "planned", seed=2, out=out, time_limit=900))
    assert result.outcome == "found", result.error
    assert result.plans, "no round was planned"
    kb = KnowledgeBase()
    kb.load_snapshot(out / "kb.ttl")
    rows = kb.ask("is_observed_face(F), observed_face_colour(F, C), observed_face_centre(F, P, _)")
    seen = {(r["C"], round(r["P"][0], 1), round(r["P"][1], 1)) for r in rows}
    near = lambda colour, x, y: any(  # noqa: E731
        c == colour and abs(px - x) < 0.15 and abs(py - y) < 0.15 for c, px, py in seen
    )
    assert near("yellow", 4.5, 3.35) and near("red", 4.75, 3.5)
    assert kb.ask_one("latest_plan(P), plan_first_step(P, _)") is not None
    drawn = run_cli("draw-plan", str(out), "--out", str(tmp_path / "plan.png"), timeout=120)
    assert drawn.returncode == 0, drawn.stderr
    assert (tmp_path / "plan.png").read_bytes()[:4] == b"\x89PNG"
    missing = run_cli("draw-plan", str(tmp_path / "nowhere"))
    assert missing.returncode == 2 and "no result.json" in missing.stderr


def test_a_mission_folder_reads_back_as_the_result_and_events_it_was_written_with(tmp_path):
    from kbsearch.mission.output import ResultsError, read_mission, write_mission

    result = MissionResult(
        scenario="sim/scenarios/paper/s1.yaml",
        strategy="planned",
        seed=3,
        objects=2,
        outcome="found",
        mission_time_s=123.5,
        target_truth=[1.0, 2.0, 0.5],
        target_found_at=[1.01, 2.0, 0.5],
        scenes_over_time=[[0.0, 1], [50.0, 3]],
        plans=[{"round": 1, "steps": 7, "expected_s": 30.0}],
    )
    write_mission(tmp_path / "m", result, ["     0.0 s  start", "     1.0 s  capture 1"])
    assert read_mission(tmp_path / "m") == (result, ["     0.0 s  start", "     1.0 s  capture 1"])
    (tmp_path / "m" / "result.json").write_text('{"scenario": "s1.yaml", "outcome": "lost"}')
    with pytest.raises(ResultsError, match="no strategy, seed, mission_time_s"):
        read_mission(tmp_path / "m")
    with pytest.raises(ResultsError, match="no result.json"):
        read_mission(tmp_path / "none")


def test_while_the_cap_has_dropped_scenes_only_faces_that_tell_the_target_apart_locate_it(
    tmp_path,
):
    """TargetBox's green left side, which three shapes share, with room for one scene:
    the cap keeps one and drops the others. The scene kept puts the target there, but the
    belief is no longer exact and the faces near it allow the twins as well, so the
    mission goes on; so it does after the right side, which TwinBlueFront shares too. The
    red front then leaves no world without the target there: it is located, though the
    cap has dropped scenes. With room for all, the three sides leave one scene, exact,
    and the target is located."""
    from kbsearch.kb.belief import Belief
    from kbsearch.mission.context import MissionOver
    from kbsearch.observations import ObservedFace

    scenario = {
        "aoi": [9.0, 7.0],
        "robot": [1.0, 1.0, 0.0],
        "target": "TargetBox",
        "objects": [{"shape": "TargetBox", "pose": [4.5, 3.5, 0.0]}],
        "obstacles": [],
    }

    def side(library, name):
        face = next(f for f in library["TargetBox"].faces if f.iri.endswith("_" + name))
        corners = pose_from_2d(Pose2D(4.5, 3.5, 0.0)).apply(face.corners())
        return ObservedFace.from_corners(face.colour, corners)

    with _mission_context(tmp_path / "one.yaml", scenario) as ctx:
        old, camera = ctx.belief, ctx.robot.camera_pose()
        ctx.belief = belief = Belief(old.kb, old.library, "TargetBox", (9.0, 7.0), 1, old.geometry)
        for name in ("left", "right"):
            belief.add_view([side(old.library, name)], camera)
            assert belief.kb.holds("target_location(%p, _)", belief.target_iri)
            assert not belief.exact() and belief.target_location() is None
            ctx.check_target()  # goes on
            assert ctx.outcome is None
        belief.add_view([side(old.library, "front")], camera)
        assert not belief.exact()
        with pytest.raises(MissionOver):
            ctx.check_target()
        assert ctx.outcome == "found"
    with _mission_context(tmp_path / "two.yaml", scenario) as ctx:
        camera = ctx.robot.camera_pose()
        for name in ("left", "right", "front"):
            ctx.belief.add_view([side(ctx.belief.library, name)], camera)
        assert ctx.belief.exact() and ctx.belief.scene_count() == 1
        with pytest.raises(MissionOver):
            ctx.check_target()
        assert ctx.outcome == "found"


def test_a_robot_touching_an_object_drives_away_from_it_but_not_into_it(tmp_path):
    box = {**ONE_OBJECT, "objects": [{"shape": "TargetBox", "pose": [3.0, 3.0, 0.0]}]}
    with _mission_context(tmp_path / "touching.yaml", box) as ctx:
        robot = ctx.robot
        robot._set_pose(Pose2D(3.0, 3.0 - 0.32, 0.0))  # its body 1 cm in the box's side
        assert robot.in_contact()
        into = robot.follow([Pose2D(3.0, 3.5, 0.0)])
        assert not into.completed and into.distance < 1e-3
        away = robot.follow([Pose2D(3.0, 1.5, 0.0)])
        assert away.completed and not robot.in_contact()
        back = robot.follow([Pose2D(3.0, 3.0 - 0.32, 0.0)])  # out of it, not back in
        assert not back.completed and not robot.in_contact()


def test_a_wedged_robot_ends_the_mission_instead_of_trying_for_ever(tmp_path):
    """A robot whose body is in a box's side, with its goal beyond the box, is blocked
    before it moves (it may not go deeper), and once it faces its goal such a move takes
    no time: where the bumper's marks do not close the way (here they are forgotten), the
    mission would never reach its limit."""
    from kbsearch.mission.context import WEDGED_AFTER, MissionStopped

    box = {**ONE_OBJECT, "objects": [{"shape": "TargetBox", "pose": [3.0, 3.0, 0.0]}]}
    with _mission_context(tmp_path / "wedged.yaml", box) as ctx:
        ctx.robot._set_pose(Pose2D(3.0, 3.0 - 0.25, np.pi / 2))  # its body in the box's side
        assert ctx.robot.in_contact()
        clock = []
        with pytest.raises(MissionStopped, match="wedged"):
            for _ in range(WEDGED_AFTER + 5):
                ctx.voxels.forget_felt()
                ctx.go_to(Pose2D(3.0, 3.6, np.pi / 2))
                clock.append(ctx.robot.clock())
        assert clock[-1] == clock[0]  # no move took any time
        assert ctx.record.blocked_moves == WEDGED_AFTER - 1
