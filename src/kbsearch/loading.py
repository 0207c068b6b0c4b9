"""Open a scenario: load its own shapes into the KB, then read and check it.

Returns the plain values the world needs, taken from the one shape library.
"""

from dataclasses import dataclass
from pathlib import Path

from kbsearch.kb import KnowledgeBase, queries
from kbsearch.robot import DEFAULT_ROBOT, RobotSpec
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import Scenario, load_scenario, shape_files


@dataclass(frozen=True)
class Loaded:
    kb: KnowledgeBase
    scenario: Scenario
    library: ShapeLibrary
    palette: dict[str, str]


def open_scenario(path: Path, robot: RobotSpec = DEFAULT_ROBOT) -> Loaded:
    """Reset the KB, add the scenario's shapes, and load the scenario.

    Raises:
        ScenarioError, ShapeLibraryError: with the file and the reason.
    """
    kb = KnowledgeBase()
    kb.reset()
    for extra in shape_files(Path(path)):
        kb.load_shapes(extra)
    library = queries.shape_library(kb)
    return Loaded(kb, load_scenario(Path(path), library, robot), library, queries.palette(kb))
