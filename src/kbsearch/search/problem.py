"""The contingent problem of the search (Section IV), as data and as PDDL.

Waypoints are the robot's pose and the inspection points; an edge is the
grid path between two of them, *open* in the scenes whose objects leave the
robot's footprint room along it. A *token* stands for a face that some
scenes have and others lack, as seen from a waypoint: it is seen in the
scenes that hold the face unoccluded there. Scenes that every edge and token
treats alike are one scene to the planner. :mod:`kbsearch.search.build`
makes the problem from the belief and the map; here it becomes the
object-search domain's contingent PDDL, handed to the planner as data, with
the true scene as the hidden state, and written to a file only as a record.
"""

import re
from dataclasses import dataclass

import numpy as np

from kbsearch.contingent import pddl, writer
from kbsearch.geometry import Pose2D

Scene = list[tuple[str, Pose2D]]  # (shape name, floor pose) of each object


@dataclass(frozen=True)
class Edge:
    name: str
    ends: tuple[int, int]  # waypoint indices
    path: tuple[Pose2D, ...]  # from the first end to the second
    seconds: float  # from the first end to the second
    seconds_back: float  # from the second end to the first
    open_in: frozenset[int]  # scene indices

    def seconds_from(self, start: int) -> float:
        """The travel time from the end ``start`` to the other."""
        return self.seconds if start == self.ends[0] else self.seconds_back


@dataclass(frozen=True)
class Token:
    name: str
    waypoint: int
    colour: str
    centre: np.ndarray  # world centre (m) of the face
    seen_in: frozenset[int]
    face: str = ""  # the shape face's IRI (of a scene that holds it)


@dataclass(frozen=True)
class SearchProblem:
    name: str
    waypoints: tuple[Pose2D, ...]  # 0 is the robot; the rest are inspection points
    edges: tuple[Edge, ...]
    tokens: tuple[Token, ...]
    scenes: int
    dropped: tuple[int, ...]  # inspection points left out: unreachable in some scene
    connecting: tuple[int, ...] = ()  # waypoints that are not inspection points
    # The belief's scenes that each of the problem's scenes stands for: scenes that no edge
    # and no token tells apart are one to the planner. Empty: one each.
    classes: tuple[tuple[int, ...], ...] = ()
    first: tuple[int, ...] = ()  # inspection points that see a target face: visited first
    # The places where some scenes hold the target, each with those scenes: with two or
    # more scenes and no place that all of them agree on, the goal may be met by knowing
    # the target's place (the knowledge goal) instead of by sensing every point.
    candidates: tuple[frozenset[int], ...] = ()
    # Each waypoint's chance that a look there locates the target (the belief over the
    # target's place, as inspection weighed it): tours then keep the expected time to
    # locate the target least, not their length. Empty: by length.
    chances: tuple[float, ...] = ()

    def weights(self) -> list[float]:
        """How many of the belief's scenes each of the problem's scenes stands for."""
        return [float(len(c)) for c in self.classes] or [1.0] * self.scenes

    def goal_points(self) -> list[int]:
        """The inspection points to sense: every waypoint but the robot's, the dropped
        and the connecting ones."""
        skip = set(self.dropped) | set(self.connecting)
        return [k for k in range(1, len(self.waypoints)) if k not in skip]

    def locates(self) -> bool:
        """Whether the goal has the knowledge disjunct: the target's place may be told."""
        return self.scenes > 1 and bool(self.candidates)

    def to_dict(self) -> dict:
        """The problem's geometry, for pictures and for readers of a mission's output."""
        return {
            "name": self.name,
            "scenes": self.scenes,
            "classes": [list(c) for c in self.classes],
            "waypoints": [list(map(float, w)) for w in self.waypoints],
            "dropped": list(self.dropped),
            "connecting": list(self.connecting),
            "first": list(self.first),
            "candidates": [sorted(c) for c in self.candidates],
            "edges": [
                {
                    "name": e.name,
                    "ends": list(e.ends),
                    "path": [[float(p.x), float(p.y)] for p in e.path],
                    "seconds": e.seconds,
                    "seconds_back": e.seconds_back,
                    "open_in": sorted(e.open_in),
                }
                for e in self.edges
            ],
            "tokens": [
                {
                    "name": t.name,
                    "waypoint": t.waypoint,
                    "colour": t.colour,
                    "centre": [float(c) for c in t.centre],
                    "seen_in": sorted(t.seen_in),
                    "face": t.face,
                }
                for t in self.tokens
            ],
        }


def _clean(name: str) -> str:
    return re.sub(r"[^a-z0-9-]+", "-", name.lower()).strip("-") or "search"


def _atom(predicate: str, *args: str) -> pddl.Atom:
    return pddl.Atom(predicate, args)


def _tie(scene: int, atom: pddl.Atom, holds: bool) -> pddl.Or:
    """(or (not (scene sK)) ATOM): in scene K the atom holds (or, with ``holds`` false,
    does not)."""
    return pddl.Or((pddl.Not(_atom("scene", f"s{scene}")), atom if holds else pddl.Not(atom)))


def to_pddl(problem: SearchProblem) -> pddl.Problem:
    """Return the problem in the object-search domain's contingent PDDL, as data."""
    everywhere = range(problem.scenes)
    objects = {f"w{i}": "waypoint" for i in range(len(problem.waypoints))}
    objects |= {e.name: "edge" for e in problem.edges}
    objects |= {t.name: "token" for t in problem.tokens}
    objects |= {f"s{k}": "scene" for k in everywhere}
    objects |= {f"c{j}": "candidate" for j in range(len(problem.candidates))}
    goal = [f"w{k}" for k in problem.goal_points()]
    init: list[pddl.Formula] = [_atom("at", "w0")]
    init += [_atom("inspection-point", x) for x in goal]
    for e in problem.edges:
        i, j = e.ends
        a, b = f"w{i}", f"w{j}"
        init += [
            _atom("connects", e.name, a, b),
            _atom("connects", e.name, b, a),
            pddl.Assign(_atom("travel-time", e.name, a, b), float(f"{e.seconds_from(i):.2f}")),
            pddl.Assign(_atom("travel-time", e.name, b, a), float(f"{e.seconds_from(j):.2f}")),
        ]
        if len(e.open_in) == problem.scenes:
            init.append(_atom("open", e.name))
    init += [_atom("visible-from", t.name, f"w{t.waypoint}") for t in problem.tokens]
    if problem.scenes > 1:
        init.append(pddl.OneOf(tuple(_atom("scene", f"s{k}") for k in everywhere)))
        for e in problem.edges:
            if len(e.open_in) != problem.scenes:
                init += [_tie(k, _atom("open", e.name), k in e.open_in) for k in everywhere]
        for t in problem.tokens:
            init += [_tie(k, _atom("seen", t.name), k in t.seen_in) for k in everywhere]
        for j, holding in enumerate(problem.candidates):
            init += [_tie(k, _atom("target-at", f"c{j}"), k in holding) for k in everywhere]
    else:
        init.append(_atom("scene", "s0"))
    init.append(pddl.Assign(_atom("total-cost"), 0.0))
    sensed = pddl.And(tuple(_atom("sensed", x) for x in goal))
    return pddl.Problem(
        _clean(problem.name),
        "object-search",
        objects,
        tuple(init),
        pddl.Or((_atom("located"), sensed)) if problem.locates() else sensed,
        metric="minimize (total-cost)",
    )


def write_problem(problem: SearchProblem) -> str:
    """Return the problem as a contingent PDDL file, a record for people and other planners."""
    comments = [f"the search problem {problem.name}, written by kbsearch"]
    comments += [
        f"scene s{k} stands for the belief's scenes {' '.join(map(str, c))}"
        for k, c in enumerate(problem.classes)
        if len(c) > 1
    ]
    return writer.write_problem(to_pddl(problem), tuple(comments))
