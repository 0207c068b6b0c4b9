"""The true world a contingent plan runs in: hidden initial states and real action effects."""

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
