"""Benchmark of the simulated world (``kbsearch bench world``): capture and motion times."""

import dataclasses
import statistics
import time

import numpy as np

from kbsearch.geometry import Pose2D
from kbsearch.loading import open_scenario
from kbsearch.resources import sim_dir
from kbsearch.robot import DEFAULT_ROBOT
from kbsearch.world.sim import SimulatedWorld


def _capture_ms(loaded, width: int, height: int, captures: int) -> float:
    spec = dataclasses.replace(DEFAULT_ROBOT, width=width, height_px=height)
    with SimulatedWorld(
        loaded.scenario, loaded.library, loaded.palette, np.random.default_rng(0), spec
    ) as world:
        world.capture()  # warm up the renderer
        times = []
        for i in range(captures):
            world.teleport(Pose2D(1.0, 1.0 + 0.05 * (i % 20), 0.3 * i))
            start = time.perf_counter()
            world.capture()
            times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def run(out=None, captures: int = 60) -> dict:
    """Measure the world on the paper's scenario s4."""
    loaded = open_scenario(sim_dir() / "scenarios" / "paper" / "s4.yaml")
    figures = {
        "capture_320x240_ms": _capture_ms(loaded, 320, 240, captures),
        "capture_640x480_ms": _capture_ms(loaded, 640, 480, captures),
    }
    with SimulatedWorld(
        loaded.scenario, loaded.library, loaded.palette, np.random.default_rng(0)
    ) as world:
        world.teleport(Pose2D(0.5, 0.5, 0.0))
        path = [Pose2D(0.5 + 0.5 * k, 0.5, 0.0) for k in range(1, 17)]
        start = time.perf_counter()
        result = world.follow(path)
        seconds = time.perf_counter() - start
    figures["follow_ms_per_m"] = 1000 * seconds / max(result.distance, 1e-9)
    figures["follow_metres"] = result.distance
    figures["captures"] = captures
    return figures
