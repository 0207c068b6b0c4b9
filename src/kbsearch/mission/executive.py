"""The executive: one mission of a strategy in a scenario, and everything it leaves behind.

A mission is a function of (scenario, strategy, seed): every random choice
draws from generators spawned from the seed. Its output folder holds
result.json, events.log, the KB snapshot (kb.ttl), the generated PDDL,
map.png and mission.gif. The result is written even when the mission
fails or is interrupted, and every file is written atomically.
"""

import multiprocessing
import signal
import sys
import tempfile
import threading
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kbsearch.contingent.planners import make_planner
from kbsearch.errors import KbsearchError
from kbsearch.kb.belief import Belief
from kbsearch.kb.callbacks import GeometryContext
from kbsearch.loading import open_scenario
from kbsearch.mapping import VoxelMap
from kbsearch.mission import strategies, unexplained
from kbsearch.mission.context import MissionContext, MissionOver, MissionStopped, StopRequest
from kbsearch.mission.output import FACES_SEEN_BINS, PDDL_FOLDER, MissionResult, write_mission
from kbsearch.mission.recording import NoRecording, Recording
from kbsearch.perception import FaceDetector
from kbsearch.robot import DEFAULT_ROBOT
from kbsearch.tolerances import NAVIGATION_MARGIN_M
from kbsearch.world.sim import SimulatedWorld

STRATEGIES = {
    "planned": strategies.planned,
    "planned-paper": strategies.planned_paper,
    "planned-knowledge": strategies.planned_knowledge,
    "planned-no-branch": strategies.planned_no_branch,
    "reactive": strategies.reactive,
    "frontier": strategies.frontier,
}


@dataclass(frozen=True)
class MissionConfig:
    scenario: Path
    strategy: str = "planned"
    seed: int = 0
    out: Path | None = None
    time_limit: float = 1800.0  # s of mission time
    count_compute: bool = True
    max_scenes: int = 500
    planner: str = "fd"
    progress: bool = False
    pictures: bool = True
    #: detect faces in the camera stream while moving, not only at captures
    observe_while_moving: bool = True
    record: bool = True  # write mission.mcap into ``out``
    live_port: int | None = None  # serve the recording's channels live on this port
    live_host: str = "127.0.0.1"


class Mission:
    """Runs one mission; ``result`` holds its figures afterwards."""

    def __init__(self, config: MissionConfig):
        if config.strategy not in STRATEGIES:
            raise KbsearchError(
                f"unknown strategy {config.strategy!r}; use one of {', '.join(STRATEGIES)}"
            )
        self.config = config
        self.result: MissionResult | None = None

    def run(self) -> MissionResult:
        c = self.config
        world_rng, detector_rng, strategy_rng = np.random.default_rng(c.seed).spawn(3)
        loaded = open_scenario(c.scenario)
        scenario = loaded.scenario
        planner = make_planner(c.planner)
        started = time.perf_counter()
        with SimulatedWorld(scenario, loaded.library, loaded.palette, world_rng) as world:
            voxels = VoxelMap(scenario.aoi)
            belief = Belief(
                loaded.kb,
                loaded.library,
                scenario.target,
                scenario.aoi,
                c.max_scenes,
                GeometryContext.of(loaded.library, voxels, world.intrinsics()),
            )
            ctx = MissionContext(
                world,
                DEFAULT_ROBOT,
                belief,
                voxels,
                FaceDetector(loaded.palette, detector_rng),
                scenario.target_object().pose,
                c.time_limit,
                c.count_compute,
                strategy_rng,
                _progress if c.progress else None,
                c.observe_while_moving,
                target_faces=_true_faces(scenario, loaded.library),
            )
            error = None
            with (
                tempfile.TemporaryDirectory(prefix="kbsearch-pddl-") as scratch,
                _recording(c, loaded) as recording,
            ):
                ctx.recording = recording
                pddl = (c.out / PDDL_FOLDER) if c.out is not None else Path(scratch)
                pddl.mkdir(parents=True, exist_ok=True)
                try:
                    with _signals_to(ctx.stop):
                        ctx.log(f"{c.strategy} mission in {scenario.name}, seed {c.seed}")
                        ctx.sense()
                        STRATEGIES[c.strategy](ctx, planner=planner, pddl=pddl)
                except MissionOver:
                    pass
                except MissionStopped as stopped:
                    error = str(stopped)
                except KeyboardInterrupt:
                    error = ctx.stop.reason or "interrupted by the user"
                except Exception as exc:  # noqa: BLE001 - any failure still writes a result
                    error = f"{type(exc).__name__}: {exc}"
                    ctx.log("error: " + "".join(traceback.format_exception_only(exc)).strip())
                self.result = self._result(ctx, error, time.perf_counter() - started, loaded)
                recording.scenes(ctx.mission_time(), ctx.belief.scenes())
                recording.result(ctx.mission_time(), self.result.as_dict())
            if c.out is not None:
                self._write(ctx, loaded)
        return self.result

    def _result(self, ctx: MissionContext, error: str | None, wall: float, loaded) -> MissionResult:
        r, c = ctx.record, self.config
        outcome = "error" if error else (ctx.outcome or "timeout")
        compute = ctx.compute_s()
        mission_time = ctx.mission_time()
        found = ctx.found_at
        faces = unexplained.true_faces(loaded.scenario.objects, loaded.library)
        diagnosed = [unexplained.diagnose(*entry, faces) for entry in r.rejected]
        return MissionResult(
            scenario=str(c.scenario),
            strategy=c.strategy,
            seed=c.seed,
            objects=len(loaded.scenario.objects),
            outcome=outcome,
            error=error,
            mission_time_s=mission_time,
            time_limit_s=c.time_limit,
            motion_s=r.motion_s,
            dwell_s=ctx.robot.clock() - r.motion_s,
            planning_s=r.planning_s,
            perception_s=r.perception_s,
            kb_s=r.kb_s,
            compute_counted=c.count_compute,
            planner=c.planner,
            max_scenes=c.max_scenes,
            compute_share=compute / mission_time if mission_time and c.count_compute else 0.0,
            replans=r.replans,
            planner_calls=r.planner_calls,
            planner_fallbacks=r.planner_fallbacks,
            scenes_max=r.scenes_max,
            scenes_final=ctx.belief.scene_count(),
            largest_factor_max=r.largest_factor_max,
            belief_exact=ctx.belief.exact(),
            belief_rebuilds=ctx.belief.revisions,
            captures=r.captures,
            observations=r.observations,
            unexplained_faces=r.unexplained,
            unexplained_causes=unexplained.causes(diagnosed),
            unexplained=diagnosed,
            kb_ms_per_observation=_per_quarter(r.kb_views),
            kb_by_faces_seen=_by_faces_seen(r.kb_views),
            path_length_m=r.path_length_m,
            blocked_moves=r.blocked_moves,
            first_target_sight_s=r.first_target_sight_s,
            target_truth=list(ctx.truth),
            target_found_at=list(found) if found else None,
            scenes_over_time=r.scenes_over_time,
            plans=r.plans,
            round_planning_s=[round(t, 4) for t in r.round_planning_s],
            tails_shortened=r.tails_shortened,
            target_belief=r.target_belief,
            wall_s=wall,
        )

    def _write(self, ctx: MissionContext, loaded) -> None:
        out = self.config.out
        write_mission(out, self.result, ctx.record.events)
        try:
            ctx.belief.update_unexplored()  # the snapshot's belief over the target's place
            ctx.belief.kb.save_snapshot(out / "kb.ttl")
        except KbsearchError as error:
            ctx.log(f"no snapshot: {error}")
        if self.config.pictures:
            from kbsearch.mission import pictures

            pictures.save_mission_map(
                out / "map.png",
                loaded.scenario,
                loaded.library,
                loaded.palette,
                ctx.voxels,
                ctx.record,
                ctx.belief.scenes(),
            )
            pictures.save_mission_gif(
                out / "mission.gif", loaded.scenario, loaded.library, loaded.palette, ctx.record
            )


def _true_faces(scenario, library) -> tuple:
    """The true target's faces, (colour, centre) in the world: ground truth for the record."""
    return tuple(
        (f.colour, f.centre) for f in unexplained.true_faces([scenario.target_object()], library)
    )


def _per_quarter(views: list[tuple[int, float]]) -> list[float]:
    """KB milliseconds per face observation in each quarter of a mission's observations,
    from each view's (faces, KB seconds); empty when it observed fewer than four faces."""
    faces = np.array([n for n, _ in views], float)
    if faces.sum() < 4:
        return []
    seconds = np.array([s for _, s in views])
    quarter = np.minimum((4 * (np.cumsum(faces) - faces) / faces.sum()).astype(int), 3)
    return [
        round(1000 * seconds[quarter == q].sum() / max(faces[quarter == q].sum(), 1), 3)
        for q in range(4)
    ]


def _by_faces_seen(views: list[tuple[int, float]]) -> list[list[float]]:
    """Each view's faces and KB seconds summed by how many faces the KB held before it,
    in the bins that start at ``FACES_SEEN_BINS``: [faces, seconds] per bin."""
    faces = np.array([n for n, _ in views], int)
    seconds = np.array([s for _, s in views])
    before = np.cumsum(faces) - faces
    which = np.searchsorted(FACES_SEEN_BINS, before, side="right") - 1
    return [
        [int(faces[which == b].sum()), round(float(seconds[which == b].sum()), 4)]
        for b in range(len(FACES_SEEN_BINS))
    ]


@contextmanager
def _recording(config: MissionConfig, loaded):
    """The mission's recording (mission.mcap in its folder, and the live server if asked
    for), closed however the mission ends; one that records nothing if neither is."""
    folder = config.out if config.record else None
    if folder is None and config.live_port is None:
        yield NoRecording()
        return
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
    recording = Recording(
        folder,
        loaded.palette,
        loaded.library,
        DEFAULT_ROBOT.radius + NAVIGATION_MARGIN_M,  # the grid the mission navigates by
        config.live_port,
        config.live_host,
    )
    if recording.port is not None:
        print(
            f"kbsearch: live on ws://{config.live_host}:{recording.port} "
            "(in Foxglove: Open connection, Foxglove WebSocket)",
            file=sys.stderr,
        )
    try:
        yield recording
    finally:
        recording.close()


@contextmanager
def _signals_to(stop: StopRequest):
    """Send SIGINT and SIGTERM to ``stop`` for the mission's run, in a program's main
    thread and process only. Elsewhere signals are not this mission's: a Dask worker's
    thread shares them, and a pool worker's SIGTERM is its pool ending it, which must
    not wait for the mission's next step."""
    if (
        threading.current_thread() is not threading.main_thread()
        or multiprocessing.parent_process() is not None
    ):
        yield
        return
    previous = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def _progress(ctx: MissionContext) -> None:
    r = ctx.record
    print(
        f"\rstep {r.captures:4d}  mission time {ctx.mission_time():7.1f} s  "
        f"scenes {ctx.belief.scene_count():4d}  replans {r.replans:3d}",
        end="",
        file=sys.stderr,
        flush=True,
    )


def run_mission(config: MissionConfig) -> MissionResult:
    """Run one mission and return its result (also written to ``config.out``)."""
    return Mission(config).run()
