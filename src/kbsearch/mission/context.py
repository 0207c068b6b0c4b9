"""What every strategy uses: sensing and belief updates, moving, the clock, and the record.

Mission time is the robot's simulated motion and dwell time plus the
measured compute time (planning, perception and mapping, KB updates),
unless compute time is left out for exact repeatability.
"""

import itertools
import signal
import time
from dataclasses import dataclass, field

import numpy as np

from kbsearch.geometry import Pose2D
from kbsearch.grid import facing_on, line_free, path_length, plan_path, to_cell
from kbsearch.kb.belief import Belief, TargetHypothesis
from kbsearch.mapping import VoxelMap
from kbsearch.mapping.unexplored import REGION_M
from kbsearch.mission.recording import NoRecording
from kbsearch.perception import FaceDetector
from kbsearch.robot import FollowResult, RobotSpec
from kbsearch.tolerances import NAVIGATION_MARGIN_M, SEEN_AS_TOKEN_M


class MissionOver(Exception):
    """Raised inside a strategy when the mission has ended (found, false find, timeout)."""


class MissionStopped(Exception):
    """Raised inside a strategy when the mission was asked to stop (SIGINT, SIGTERM), or
    cannot go on (the robot wedged)."""


WEDGED_AFTER = 50  # moves in a row blocked before the robot moved: it cannot get free
REROUTES = 4  # new paths in one move, each time the map closes the way ahead
BACK_OUT_M = 1.0  # how far back along its track a robot shut in by its bumper drives


def way_back(track: list[Pose2D], metres: float) -> list[Pose2D]:
    """The positions along ``track`` back from its end, for ``metres`` at most (the last
    piece cut short there); yaws are left 0."""
    way, left, last = [], metres, track[-1]
    for pose in reversed(track[:-1]):
        step = float(np.hypot(pose.x - last.x, pose.y - last.y))
        if step < 1e-3:
            continue
        t = min(1.0, left / step)
        last = Pose2D(last.x + (pose.x - last.x) * t, last.y + (pose.y - last.y) * t, 0.0)
        way.append(last)
        left -= step * t
        if left <= 1e-9:
            break
    return way


class StopRequest:
    """A request from outside to end the mission at its next step: a signal handler.

    The handler only takes note, so no signal lands inside Prolog or a callback;
    the mission stops at its next capture, move piece or round, and writes its
    result. A second signal of the same run is not waited for: it interrupts.
    """

    REASONS = {signal.SIGINT: "interrupted by the user", signal.SIGTERM: "terminated (SIGTERM)"}

    def __init__(self) -> None:
        self.reason: str | None = None

    def __call__(self, signum, frame) -> None:
        if self.reason is not None:
            raise KeyboardInterrupt
        self.reason = self.REASONS.get(signum, f"signal {signum}")


@dataclass
class Record:
    """Everything a mission did, for its result, log and pictures."""

    captures: int = 0
    replans: int = 0
    planner_calls: int = 0
    planner_fallbacks: int = 0
    motion_s: float = 0.0
    planning_s: float = 0.0
    perception_s: float = 0.0
    kb_s: float = 0.0
    path_length_m: float = 0.0
    blocked_moves: int = 0
    first_target_sight_s: float | None = None
    scenes_max: int = 0
    largest_factor_max: int = 0
    events: list[str] = field(default_factory=list)
    scenes_over_time: list[tuple[float, int]] = field(default_factory=list)
    track: list[Pose2D] = field(default_factory=list)
    views: list[Pose2D] = field(default_factory=list)
    thumbnails: list[np.ndarray] = field(default_factory=list)
    observations: int = 0
    unexplained: int = 0
    #: each unexplained face: (mission time, the face, why the KB refused it, camera pose)
    rejected: list[tuple] = field(default_factory=list)
    kb_views: list[tuple[int, float]] = field(default_factory=list)  # (faces, KB s) a view
    plans: list[dict] = field(default_factory=list)  # each round's plan: size and cost
    round_planning_s: list[float] = field(default_factory=list)  # each planned round's
    tails_shortened: int = 0  # rounds whose plan took a cheaper tour after its last observation
    target_belief: list[dict] = field(default_factory=list)  # each round's, summed up


class MissionContext:
    """The robot, the senses and the belief of one mission, and its record."""

    def __init__(
        self,
        robot,
        spec: RobotSpec,
        belief: Belief,
        voxels: VoxelMap,
        detector: FaceDetector,
        target_truth: Pose2D,
        time_limit: float,
        count_compute: bool,
        rng: np.random.Generator,
        progress=None,
        observe_while_moving: bool = True,
        stop: StopRequest | None = None,
        target_faces: tuple = (),
    ):
        self.robot, self.spec, self.belief, self.voxels = robot, spec, belief, voxels
        self.detector, self.truth, self.time_limit = detector, target_truth, time_limit
        self.count_compute, self.rng, self.progress = count_compute, rng, progress
        self.observe_while_moving = observe_while_moving
        self.stop = stop or StopRequest()
        #: the true target's faces as (colour, centre): ground truth for the record only
        self.target_faces = target_faces
        #: a kbsearch.mission.recording.Recording (the executive's), or one that records nothing
        self.recording = NoRecording()
        self.record = Record()
        self.record.track.append(robot.pose())
        self.outcome: str | None = None
        self.found_at: Pose2D | None = None
        #: looks that were to see target faces whole and left the candidates as they were:
        #: where the robot stood, and the faces' (4, 3) corners
        self.failed_looks: list[tuple[Pose2D, tuple[np.ndarray, ...]]] = []
        self._stuck = 0  # moves in a row blocked before the robot moved
        self._backed_out_at = -1  # the blocked moves counted when the robot last backed out

    # ---- time ------------------------------------------------------------------------

    def compute_s(self) -> float:
        r = self.record
        return r.planning_s + r.perception_s + r.kb_s

    def mission_time(self) -> float:
        return self.robot.clock() + (self.compute_s() if self.count_compute else 0.0)

    def log(self, text: str) -> None:
        t = self.mission_time()
        line = f"{t:8.1f} s  {text}"
        self.record.events.append(line)
        self.recording.event(t, line)

    def check_time(self) -> None:
        """End the mission if it has, if its time is up, or if it was asked to stop."""
        if self.stop.reason is not None:
            self.log(f"stopped: {self.stop.reason}")
            raise MissionStopped(self.stop.reason)
        if self.outcome is None and self.mission_time() >= self.time_limit:
            self.outcome = "timeout"
            self.log("time limit reached")
        if self.outcome is not None:
            raise MissionOver(self.outcome)

    # ---- sensing -----------------------------------------------------------------------

    def sense(self) -> list:
        """Capture, detect faces, integrate the map, update the KB; check for the target."""
        self.check_time()
        r = self.record
        frame = self.robot.capture()
        start = time.perf_counter()
        faces = self.detector.detect(frame)
        self.voxels.integrate(frame)
        r.perception_s += time.perf_counter() - start
        self._note_target_sight(faces)
        update = self._update_belief(faces, frame.camera)
        r.captures += 1
        pose = self.robot.pose()
        self._record_view(frame, pose, faces, update, capture=True)
        r.views.append(pose)
        r.thumbnails.append(frame.rgb[::4, ::4].copy())
        self.log(
            f"capture {r.captures} at ({pose.x:.2f}, {pose.y:.2f}): {len(faces)} faces "
            f"({sum(f.complete for f in faces)} complete), {update.scenes} scenes, "
            f"{update.pruned} pruned"
        )
        if self.progress:
            self.progress(self)
        self.check_target()
        return faces

    def _note_target_sight(self, faces) -> None:
        """Note when a face of the true target is first detected (for the record: the
        mission never sees ground truth)."""
        if self.record.first_target_sight_s is not None:
            return
        for face in faces:
            centre = face.corners.mean(axis=0)
            if any(
                colour == face.colour and np.linalg.norm(centre - c) <= SEEN_AS_TOKEN_M
                for colour, c in self.target_faces
            ):
                self.record.first_target_sight_s = self.mission_time()
                return

    def check_target(self) -> None:
        """End the mission when the target is located (:meth:`Belief.target_location`):
        while the cap has dropped scenes, those kept agreeing is not enough."""
        start = time.perf_counter()
        located = self.belief.target_location()
        self.record.kb_s += time.perf_counter() - start
        if located is None:
            return
        self.found_at = located
        off, turn = self._off_truth(located.x, located.y, located.yaw)
        self.outcome = "found" if self._is_truth(off, turn) else "false_find"
        self.log(
            f"target located at ({located.x:.2f}, {located.y:.2f}): {self.outcome} "
            f"({off:.2f} m, {np.degrees(turn):.0f} deg from the truth)"
        )
        raise MissionOver(self.outcome)

    def weigh_target_places(self) -> tuple[list[TargetHypothesis], np.ndarray | None]:
        """The belief over the target's place, by the map as it is now, and the floor
        cells where the target could stand unseen; summed up in the record: the weight
        on the candidates and on unseen floor, and (ground truth, for the record only)
        on the hypothesis that holds the true target."""
        start = time.perf_counter()
        hiding = self.belief.update_unexplored()
        hypotheses = self.belief.target_hypotheses()
        self.record.kb_s += time.perf_counter() - start
        candidates = [h for h in hypotheses if h.where == "candidate"]
        regions = [h for h in hypotheses if h.where == "unexplored"]
        self.record.target_belief.append(
            {
                "time_s": round(self.mission_time(), 3),
                "candidates": len(candidates),
                "candidate_weight": round(sum(h.weight for h in candidates), 4),
                "unexplored_weight": round(sum(h.weight for h in regions), 4),
                "unexplored_m2": round(sum(h.area for h in regions), 2),
                "truth_weight": round(sum(h.weight for h in hypotheses if self._holds_truth(h)), 4),
            }
        )
        return hypotheses, hiding

    def _holds_truth(self, h: TargetHypothesis) -> bool:
        t = self.truth
        if h.where == "unexplored":
            return np.floor(h.x / REGION_M) == np.floor(t.x / REGION_M) and np.floor(
                h.y / REGION_M
            ) == np.floor(t.y / REGION_M)
        return bool(self._is_truth(*self._off_truth(h.x, h.y, h.yaw)))

    def _off_truth(self, x: float, y: float, yaw: float) -> tuple[float, float]:
        """How far (m) and how much turned (rad) a floor pose is from the true target's."""
        t = self.truth
        return float(np.hypot(x - t.x, y - t.y)), abs(
            float(np.arctan2(np.sin(yaw - t.yaw), np.cos(yaw - t.yaw)))
        )

    @staticmethod
    def _is_truth(off: float, turn: float) -> bool:
        """Whether a pose that far off and turned is the true target's (found, not false)."""
        return off <= 0.25 and turn <= np.radians(15)

    # ---- moving ------------------------------------------------------------------------

    def go_to(self, goal: Pose2D) -> bool:
        """Drive to ``goal`` through the navigation grid; False when no path or blocked.
        When what the camera maps on the way closes the path ahead, the robot stops and
        plans anew from where it stands, up to ``REROUTES`` times."""
        self.check_time()
        for _ in range(REROUTES + 1):
            start = time.perf_counter()
            grid = self.voxels.navigation_grid(self.spec.radius + NAVIGATION_MARGIN_M)
            here = self.robot.pose()
            # out of an obstacle's margin the way the robot came: where no obstacle stands
            path = plan_path(grid, here, goal, self.voxels.resolution, ~self.voxels.obstacles())
            self.record.planning_s += time.perf_counter() - start
            if path is None:
                self.log(f"no path to ({goal.x:.2f}, {goal.y:.2f})")
                return False
            result = self._drive(path, open_then=grid)
            if not result.closed_ahead:
                return self._moved(here, goal, result)
        self.log(f"the way to ({goal.x:.2f}, {goal.y:.2f}) closed ahead {REROUTES + 1} times")
        return False

    def _moved(self, here: Pose2D, goal: Pose2D, result) -> bool:
        """Note how a move from ``here`` ended: a bump marks the map."""
        self._stuck = self._stuck + 1 if not result.completed and result.distance < 1e-3 else 0
        if self._stuck >= WEDGED_AFTER:
            # Each such move takes no time, so the mission would never reach its limit.
            raise MissionStopped(
                f"the robot is wedged at ({here.x:.2f}, {here.y:.2f}): {self._stuck} moves "
                "in a row were blocked before it moved"
            )
        if not result.completed:
            self.record.blocked_moves += 1
            ahead = self.spec.radius + 0.12
            p = result.pose
            self.voxels.mark_obstacle(
                p.x + ahead * np.cos(p.yaw), p.y + ahead * np.sin(p.yaw), radius=0.06
            )
            self.log(
                f"move to ({goal.x:.2f}, {goal.y:.2f}) blocked at "
                f"({p.x:.2f}, {p.y:.2f}); the bumper marks the map"
            )
        return result.completed

    def back_out(self) -> bool:
        """Drive back the way the robot came, along its own track, where its body fitted,
        for up to ``BACK_OUT_M``; then face where it was and look. Once after each bump:
        False when the robot has backed out since, or has no track behind it."""
        r = self.record
        if self._backed_out_at == r.blocked_moves:
            return False
        self._backed_out_at = r.blocked_moves
        here = self.robot.pose()
        way = way_back(r.track, BACK_OUT_M)
        if not way:
            return False
        end = way[-1]
        way[-1] = Pose2D(end.x, end.y, np.arctan2(here.y - end.y, here.x - end.x))
        self.log(f"backing out {path_length(here, way):.2f} m the way the robot came")
        self.check_time()
        self._moved(here, way[-1], self._drive(facing_on(way)))
        self.sense()
        return True

    def _drive(self, path: list[Pose2D], open_then=None):
        """:meth:`follow_mapping`, with the time and the distance it drove recorded."""
        before = self.robot.clock()
        try:
            result = self.follow_mapping(path, open_then=open_then)
        finally:
            self.record.motion_s += self.robot.clock() - before
        self.record.path_length_m += result.distance
        return result

    def follow_mapping(self, path: list[Pose2D], every: float = 0.5, open_then=None):
        """Follow ``path`` in pieces of at most ``every`` metres, mapping from the stream.
        The mission's time is checked before each piece: a move is cut short at the limit.
        Given ``open_then``, the navigation grid the path was planned on, the robot stops
        (``closed_ahead``) where the map now closes a cell of the way ahead it left open."""
        pieces, here = [], self.robot.pose()
        for goal in path:
            n = max(1, int(np.ceil(np.hypot(goal.x - here.x, goal.y - here.y) / every)))
            heading = np.arctan2(goal.y - here.y, goal.x - here.x)
            for k in range(1, n):
                pieces.append(
                    Pose2D(
                        here.x + (goal.x - here.x) * k / n,
                        here.y + (goal.y - here.y) * k / n,
                        heading,
                    )
                )
            pieces.append(goal)
            here = goal
        distance = 0.0
        try:
            for index, piece in enumerate(pieces):
                if index:
                    self.check_time()
                result = self.robot.follow([piece])
                distance += result.distance
                if result.completed:  # a blocked piece ends pressed against what stopped it
                    self.voxels.mark_travelled(self.record.track[-1], self.robot.pose())
                self.record.track.append(self.robot.pose())
                self.glance()
                ahead = pieces[index:] if result.completed and open_then is not None else []
                if len(ahead) > 1 and self._closed_ahead(ahead, open_then):
                    return FollowResult(False, self.robot.pose(), None, distance, closed_ahead=True)
                if not result.completed:
                    failed = (
                        next(i for i, p in enumerate(path) if p == piece)
                        if piece in path
                        else index
                    )
                    return FollowResult(False, result.pose, failed, distance)
        except (MissionOver, MissionStopped):  # ended mid-move: the way driven still counts
            self.record.path_length_m += distance
            raise
        return FollowResult(True, self.robot.pose(), None, distance)

    def _closed_ahead(self, pieces: list[Pose2D], open_then: np.ndarray) -> bool:
        """Whether the map now closes a cell on the way through ``pieces`` (from the one
        reached) that was open in ``open_then``. Its time is planning's: the robot checks
        its way as it drives."""
        start = time.perf_counter()
        try:
            cells = [to_cell(p.x, p.y, self.voxels.resolution) for p in pieces]
            # the grid only where the lines between the pieces go
            x0, y0 = np.maximum(np.min(cells, axis=0), 0)
            x1, y1 = np.minimum(np.max(cells, axis=0) + 1, open_then.shape)
            box = ((int(x0), int(x1)), (int(y0), int(y1)))
            now = self.voxels.navigation_grid(self.spec.radius + NAVIGATION_MARGIN_M, cells=box)
            closed = np.zeros_like(open_then)
            closed[x0:x1, y0:y1] = open_then[x0:x1, y0:y1] & ~now
            if not closed.any():
                return False
            return any(not line_free(~closed, a, b) for a, b in itertools.pairwise(cells))
        finally:
            self.record.planning_s += time.perf_counter() - start

    def glance(self) -> None:
        """Take a frame from the camera's stream while moving: map it and, when
        ``observe_while_moving``, detect faces in it too (no stop, no dwell)."""
        frame = self.robot.scan()
        start = time.perf_counter()
        self.voxels.integrate(frame)
        faces = self.detector.detect(frame) if self.observe_while_moving else []
        self.record.perception_s += time.perf_counter() - start
        self._note_target_sight(faces)
        if any(f.complete for f in faces):
            update = self._update_belief(faces, frame.camera)
            self._record_view(frame, self.robot.pose(), faces, update, capture=False)
            self.check_target()
        else:  # faces the KB was not given are not the mission's
            self._record_view(frame, self.robot.pose(), [], None, capture=False)

    def _update_belief(self, faces, camera):
        """Give the belief one view's faces, and record what it did."""
        r = self.record
        rebuilds = self.belief.revisions
        update = self.belief.add_view(faces, camera)
        r.kb_s += update.seconds
        if self.belief.revisions > rebuilds:
            self.log("a face seen again and again was unexplained: the scenes were rebuilt")
        t = self.mission_time()
        r.observations += update.faces
        r.unexplained += update.unexplained
        r.rejected += [(t, face, why, camera) for face, why in update.rejected]
        r.kb_views.append((update.faces, update.seconds))
        r.scenes_max = max(r.scenes_max, update.scenes)
        r.largest_factor_max = max(r.largest_factor_max, update.largest_factor)
        r.scenes_over_time.append((t, update.scenes))
        return update

    def _record_view(self, frame, pose: Pose2D, faces, update, capture: bool) -> None:
        """Give the recording a view: its frame, the map, its faces and, when the view
        changed the belief, the scenes."""
        if isinstance(self.recording, NoRecording):
            return
        t = self.mission_time()
        self.recording.frame(t, frame, pose, self.voxels, capture)
        self.recording.faces(t, faces)
        if update is not None:
            self.recording.scenes(t, self.belief.scenes())

    def turn_to(self, yaw: float) -> None:
        here = self.robot.pose()
        before = self.robot.clock()
        self.robot.follow([Pose2D(here.x, here.y, yaw)])
        self.record.motion_s += self.robot.clock() - before
