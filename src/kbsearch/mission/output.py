"""A mission's record and where it is kept: its output folder, and the results file of a sweep.

:class:`MissionResult` is what one mission found and spent. A mission's
folder holds ``result.json`` and ``events.log`` (and the KB snapshot, the
round's PDDL and the pictures, which their own modules write); a sweep's
results file holds one result a line (JSON lines). Both are written here and
read back here, so a reader sees the same typed record that the mission made.
"""

import json
import logging
import os
import shutil
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from kbsearch.errors import KbsearchError
from kbsearch.files import write_text_atomically

_log = logging.getLogger(__name__)

OUTCOMES = ("found", "false_find", "timeout", "error")
FACES_SEEN_BINS = (0, 250, 500, 1000, 2000)  # starts of the bins of kb_by_faces_seen
#: the fields of a result that measure the wall clock, not the mission: they differ
#: between two runs of one mission, with or without compute counted
WALL_CLOCK_FIELDS = (
    "wall_s",
    "planning_s",
    "perception_s",
    "kb_s",
    "compute_share",
    "kb_ms_per_observation",
    "kb_by_faces_seen",
    "round_planning_s",
)
_REQUIRED = ("scenario", "strategy", "seed", "outcome", "mission_time_s")  # of a result


class ResultsError(KbsearchError):
    """A result that cannot be read: the file, the line and what is wrong."""


@dataclass(frozen=True, kw_only=True)
class MissionResult:
    """What one mission of a strategy in a scenario did.

    Times are seconds: ``mission_time_s`` is motion and dwell plus, when
    ``compute_counted``, the measured compute (``planning_s``, ``perception_s``,
    ``kb_s``); ``wall_s`` is the wall clock of the whole run.
    """

    scenario: str
    strategy: str
    seed: int
    objects: int | None = None
    outcome: str  # one of OUTCOMES
    error: str | None = None
    mission_time_s: float
    time_limit_s: float = 1800.0
    motion_s: float = 0.0
    dwell_s: float = 0.0
    planning_s: float = 0.0
    perception_s: float = 0.0
    kb_s: float = 0.0
    compute_counted: bool = True
    planner: str = "fd"
    max_scenes: int = 500  # the scene cap
    compute_share: float = 0.0
    replans: int = 0
    planner_calls: int = 0
    planner_fallbacks: int = 0
    scenes_max: int = 0
    scenes_final: int = 0
    #: the most ways one factor of the belief had: what the cap (max_scenes) bounds
    largest_factor_max: int = 0
    belief_exact: bool = True
    belief_rebuilds: int = 0
    captures: int = 0
    observations: int = 0
    unexplained_faces: int = 0
    #: the unexplained faces by cause (kbsearch.mission.unexplained: ground truth, for
    #: the report only)
    unexplained_causes: dict[str, int] = field(default_factory=dict)
    #: each unexplained face, its view and its cause
    unexplained: list[dict] | None = None
    #: KB time (ms) per face observation in each quarter of the mission's observations
    kb_ms_per_observation: list[float] = field(default_factory=list)
    #: the KB's [face observations, seconds] by the faces it held before them, in the bins
    #: that start at FACES_SEEN_BINS (KB time against the mission's length)
    kb_by_faces_seen: list[list[float]] = field(default_factory=list)
    path_length_m: float = 0.0
    blocked_moves: int = 0  # moves the bumper stopped
    #: mission time of the first detection of a face of the true target (ground truth,
    #: for the report only); None if none was seen
    first_target_sight_s: float | None = None
    target_truth: list[float] | None = None  # (x, y, yaw)
    target_found_at: list[float] | None = None
    scenes_over_time: list | None = None  # [(mission time, scenes)]; results files omit it
    plans: list[dict] = field(default_factory=list)  # each round's plan: size and cost
    #: the compute (s) of each round that was planned: its problem, its plan, their price
    round_planning_s: list[float] = field(default_factory=list)
    tails_shortened: int = 0
    #: each planned round's belief over the target's place: how many candidates, the
    #: weight on them and on unseen floor, that floor's area, and the weight on the
    #: hypothesis that holds the true target (ground truth, for the report only)
    target_belief: list[dict] = field(default_factory=list)
    wall_s: float = 0.0

    def as_dict(self) -> dict:
        """The result as a JSON object (without ``scenes_over_time`` and ``unexplained``
        when they are None)."""
        out = asdict(self)
        for key in ("scenes_over_time", "unexplained"):
            if out[key] is None:
                del out[key]
        return out

    @classmethod
    def from_dict(cls, data, where: str = "a result") -> "MissionResult":
        """Return the result a JSON object holds.

        Raises:
            ResultsError: not an object, a required field missing, or an unknown outcome.
        """
        if not isinstance(data, dict):
            raise ResultsError(f"{where}: expected a JSON object, found {type(data).__name__}")
        known = {f.name for f in fields(cls)}
        missing = [name for name in _REQUIRED if name not in data]
        if missing:
            raise ResultsError(f"{where}: no {', '.join(missing)}")
        if data["outcome"] not in OUTCOMES:
            raise ResultsError(f"{where}: unknown outcome {str(data['outcome'])[:40]!r}")
        return cls(**{k: v for k, v in data.items() if k in known})

    def summary_line(self) -> str:
        """One line for people: the outcome, the time and where it went."""
        return (
            f"{self.strategy} in {Path(self.scenario).stem} (seed {self.seed}): "
            f"{self.outcome} after {self.mission_time_s:.1f} s "
            f"({self.motion_s:.1f} s motion, {self.planning_s:.1f} s planning, "
            f"{self.perception_s:.1f} s perception, {self.kb_s:.1f} s KB), "
            f"{self.captures} captures, {self.replans} replans, "
            f"up to {self.scenes_max} scenes, {self.path_length_m:.1f} m"
        )


# ---- a mission's folder ----------------------------------------------------------------

#: What a mission writes into its folder; clearing a folder removes these and nothing else.
MISSION_FILES = ("result.json", "events.log", "kb.ttl", "map.png", "mission.gif", "mission.mcap")
#: The sub-folder of each round's problem (PDDL) and plan (JSON, DOT)
PDDL_FOLDER = "pddl"


def clear_mission(out: Path, force: bool = False) -> None:
    """Make ``out`` ready for a new mission: refuse one that holds a mission, unless
    ``force``, and then remove that mission's files, so nothing of it is left beside
    the new one.

    Raises:
        ResultsError: ``out`` holds a mission and ``force`` is false, or is not a folder.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ResultsError(f"{out}: not a folder")
    held = [name for name in (*MISSION_FILES, PDDL_FOLDER) if (out / name).exists()]
    if not held:
        return
    if not force:
        raise ResultsError(
            f"{out} holds a mission ({', '.join(held)}): pass --force to replace it, "
            "or choose another --out"
        )
    for name in MISSION_FILES:
        (out / name).unlink(missing_ok=True)
    if (out / PDDL_FOLDER).is_dir():
        shutil.rmtree(out / PDDL_FOLDER)


def write_mission(out: Path, result: MissionResult, events: list[str]) -> None:
    """Write ``result.json`` and ``events.log`` into a mission's folder, atomically."""
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomically(out / "result.json", json.dumps(result.as_dict(), indent=1) + "\n")
    write_text_atomically(out / "events.log", "\n".join(events) + "\n")


def read_mission(out: Path) -> tuple[MissionResult, list[str]]:
    """Read a mission's folder: its result and its event lines.

    Raises:
        ResultsError: the folder holds no result, or one that cannot be read.
    """
    path = Path(out) / "result.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ResultsError(f"{out}: no result.json; give a mission's --out folder") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ResultsError(f"{path}: cannot be read: {error}") from None
    result = MissionResult.from_dict(data, str(path))
    log = Path(out) / "events.log"
    events = log.read_text(encoding="utf-8").splitlines() if log.is_file() else []
    return result, events


# ---- a sweep's results file --------------------------------------------------------------


def append_result(stream, result: MissionResult) -> None:
    """Append one result to an open results file, as one line, and make it durable."""
    stream.write(json.dumps(result.as_dict()) + "\n")
    stream.flush()
    os.fsync(stream.fileno())


def read_results(path: Path, skipped: list[str] | None = None) -> list[MissionResult]:
    """Read a JSON lines results file; skip lines that do not parse or do not hold a
    result, such as a last line cut short by a machine that died mid-write.

    Args:
        skipped: where to say what was skipped, a line each; by default it is logged.
    """
    rows, problems = [], []
    path = Path(path)
    if not path.exists():
        return rows
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except UnicodeDecodeError:
        raise ResultsError(f"{path}: not a results file (not UTF-8 text)") from None
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rows.append(MissionResult.from_dict(json.loads(line), f"{path}:{number}"))
        except json.JSONDecodeError:
            problems.append(f"{path}:{number}: skipped a truncated or broken line")
        except (ResultsError, TypeError) as error:
            problems.append(f"skipped {error}")
    if skipped is None:
        for problem in problems:
            _log.warning("%s", problem)
    else:
        skipped += problems
    return rows
