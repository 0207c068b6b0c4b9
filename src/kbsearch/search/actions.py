"""The object-search domain's actions as typed values.

The domain (planning/pddl/object-search/domain.pddl) has four actions; a
ground action's name is its schema and arguments, as the contingent
planner's grounding writes it ("navigate e3 w0 w2"). This module is the one
place that reads or writes those names: the rest of the search, the mission
and the KB see :class:`Navigate`, :class:`SenseViewCone`, :class:`ObserveFace`
and :class:`Locate`.
"""

from dataclasses import dataclass

from kbsearch.errors import PlannerError


def _number(name: str) -> int:
    """The number of an object of the problem: w3 is 3, c1 is 1."""
    return int(name[1:])


@dataclass(frozen=True)
class Navigate:
    """Drive along ``edge`` from waypoint ``start`` to waypoint ``end`` (indices)."""

    edge: str
    start: int
    end: int

    @property
    def name(self) -> str:
        return f"navigate {self.edge} w{self.start} w{self.end}"


@dataclass(frozen=True)
class SenseViewCone:
    """Capture at inspection point ``waypoint``."""

    waypoint: int

    @property
    def name(self) -> str:
        return f"sense-view-cone w{self.waypoint}"


@dataclass(frozen=True)
class ObserveFace:
    """Look from ``waypoint`` for the face that ``token`` stands for, and branch on it."""

    token: str
    waypoint: int

    @property
    def name(self) -> str:
        return f"observe-face {self.token} w{self.waypoint}"


@dataclass(frozen=True)
class Locate:
    """Take the target to be at candidate place ``candidate``: the plan knows it is there."""

    candidate: int

    @property
    def name(self) -> str:
        return f"locate c{self.candidate}"


SearchAction = Navigate | SenseViewCone | ObserveFace | Locate


def search_action(schema: str, args) -> SearchAction:
    """Return the typed action of a ground object-search action.

    Raises:
        PlannerError: the action is not one of the domain's.
    """
    if schema == "navigate" and len(args) == 3:
        return Navigate(args[0], _number(args[1]), _number(args[2]))
    if schema == "sense-view-cone" and len(args) == 1:
        return SenseViewCone(_number(args[0]))
    if schema == "observe-face" and len(args) == 2:
        return ObserveFace(args[0], _number(args[1]))
    if schema == "locate" and len(args) == 1:
        return Locate(_number(args[0]))
    raise PlannerError(f"the search plan has an unknown action {' '.join([schema, *args])!r}")


def action_named(name: str) -> SearchAction:
    """Return the typed action of a ground action's name (a plan node's ``action``)."""
    schema, *args = name.split()
    return search_action(schema, args)
