"""Benchmark of the mission recording (``kbsearch bench recording``).

The paper suite's s8, planned, seed 0, run with and without its recording,
alternately, ``repeats`` times each, compute time counted (as a user runs
it): the recording's share of the mission's wall time, the file's size, and
its channels read back.
"""

import statistics
import tempfile
from pathlib import Path

from kbsearch.mission.executive import MissionConfig, run_mission
from kbsearch.mission.playback import describe, log_times
from kbsearch.resources import sim_dir


def run(out: Path | None = None, repeats: int = 3, scenario: Path | None = None) -> dict:
    scenario = scenario or sim_dir() / "scenarios" / "paper" / "s8.yaml"
    walls: dict[bool, list[float]] = {True: [], False: []}
    with tempfile.TemporaryDirectory(prefix="kbsearch-bench-recording-") as scratch:
        for k in range(repeats):
            for record in (True, False):
                folder = Path(scratch) / f"{k}-{record}"
                result = run_mission(
                    MissionConfig(scenario, "planned", 0, folder, pictures=False, record=record)
                )
                walls[record].append(result.wall_s)
                if record:
                    recorded = folder
        info = describe(recorded)
        times = log_times(recorded)
        size = (recorded / "mission.mcap").stat().st_size
    with_record, without = statistics.median(walls[True]), statistics.median(walls[False])
    return {
        "scenario": str(scenario),
        "repeats": repeats,
        "wall_with_recording_s": with_record,
        "wall_without_s": without,
        "walls_with_s": walls[True],
        "walls_without_s": walls[False],
        "overhead_share": (with_record - without) / without,
        "file_mb": size / 1e6,
        "messages": info["messages"],
        "channels": {topic: c["messages"] for topic, c in info["channels"].items()},
        "timestamps_in_order": times == sorted(times),
    }
