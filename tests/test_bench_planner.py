"""The planner benchmark's plan lengths, on an instance of the project's own (the CLG
benchmarks are left out by name, so the test needs nothing beside the clone)."""

from kbsearch.contingent.families import FAMILIES
from kbsearch.experiment import bench_planner


def test_wumpus_lengths_are_measured_over_the_first_five_and_every_listed_state():
    listed = len(FAMILIES["wumpus"](7)[2])
    figures = bench_planner.run(out=None, jobs=1, names=["wumpus-7"])
    first = figures["wumpus_steps_first_five"]["wumpus-7"]
    every = figures["wumpus_steps_every_listed_state"]["wumpus-7"]
    assert listed > 5
    assert first["solved"] and every["solved"]
    assert every["hidden_states"] == listed
    # the first five states' runs are among every state's, and each takes a step at least
    assert 5 <= first["steps"] < every["steps"]
