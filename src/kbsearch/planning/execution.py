"""The true world a contingent plan runs in: hidden initial states and real action effects.

An :class:`Environment` carries out ground actions and answers sensing
actions; :class:`HiddenState` is one that simulates a hidden initial state,
as the contingent benchmarks do. A mission's robot is another.
"""

from typing import Protocol

import numpy as np

from kbsearch.errors import PddlError
from kbsearch.planning import pddl
from kbsearch.planning.grounding import GroundAction, GroundProblem, Literal

State = frozenset[pddl.Atom]


def initial_state(problem: GroundProblem, hidden: frozenset[pddl.Atom]) -> State:
    """Return the full initial state of a hidden state: the known atoms plus its true ones.

    Raises:
        PddlError: the hidden state names an atom that is not uncertain, or
            breaks a clause of the initial belief.
    """
    stray = sorted(str(a) for a in hidden if a not in problem.uncertain)
    if stray:
        raise PddlError(
            problem.name, 0, 0, "hidden atoms that :init leaves uncertain", ", ".join(stray[:3])
        )
    state = frozenset(problem.known | hidden)
    broken = [c for c in problem.clauses if not any(_true(state, lit) for lit in c)]
    if broken:
        raise PddlError(
            problem.name,
            0,
            0,
            "a hidden state allowed by :init",
            f"one that breaks {_clause_text(broken[0])}",
        )
    return state


def sample_initial_states(
    problem: GroundProblem, rng: np.random.Generator, count: int, tries: int = 200
) -> list[State]:
    """Draw up to ``count`` initial states allowed by the belief, by rejection sampling."""
    atoms = sorted(problem.uncertain, key=str)
    exactly_one = [c for c in problem.clauses if len(c) > 2 and all(v for _, v in c)]
    samples: list[State] = []
    for _ in range(count):
        for _ in range(tries):
            true = {a for a in atoms if rng.random() < 0.5}
            for clause in exactly_one:  # draw oneof groups directly: rejection would starve
                members = [a for a, _ in clause]
                true -= set(members)
                true.add(members[int(rng.integers(len(members)))])
            state = frozenset(problem.known | true)
            if all(any(_true(state, lit) for lit in c) for c in problem.clauses):
                samples.append(state)
                break
    return samples


def applicable(state: State, action: GroundAction) -> bool:
    return all(_true(state, lit) for lit in action.precondition)


def apply(state: State, action: GroundAction) -> State:
    """Apply an action's effects in a state (adds win over deletes, as in PDDL)."""
    adds, deletes = set(), set()
    for effect in action.effects:
        if all(_true(state, lit) for lit in effect.condition):
            atom, positive = effect.literal
            (adds if positive else deletes).add(atom)
    return frozenset((state - deletes) | adds)


def goal_holds(problem: GroundProblem, state: State) -> bool:
    return all(_true(state, lit) for lit in problem.goal)


def _true(state: State, literal: Literal) -> bool:
    atom, positive = literal
    return (atom in state) == positive


def _clause_text(clause) -> str:
    return "(or " + " ".join(str(a) if v else f"(not {a})" for a, v in clause) + ")"


class Environment(Protocol):
    def act(self, action: GroundAction) -> bool:
        """Carry out an action; False when it failed (the executive then replans)."""
        ...

    def observe(self, action: GroundAction) -> bool:
        """Carry out a sensing action; return whether its atom holds."""
        ...

    def finished(self) -> bool:
        """Whether the task is done whatever the plan says (a mission found its target)."""
        ...


class HiddenState:
    """A simulated world in one hidden initial state."""

    def __init__(self, problem: GroundProblem, hidden: frozenset[pddl.Atom]):
        self.problem = problem
        self.state = initial_state(problem, hidden)

    def act(self, action: GroundAction) -> bool:
        if not applicable(self.state, action):
            raise RuntimeError(f"unsound plan: {action.name} is not applicable")
        self.state = apply(self.state, action)
        return True

    def observe(self, action: GroundAction) -> bool:
        return action.observe in self.state

    def finished(self) -> bool:
        return False
