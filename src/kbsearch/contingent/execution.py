"""The true world a contingent plan runs in: hidden initial states and real action effects.

An :class:`Environment` carries out ground actions and answers sensing
actions; :class:`HiddenState` is one that simulates a hidden initial state,
as the contingent benchmarks do. A mission's robot is another.
"""

import itertools
from typing import Protocol

import numpy as np

from kbsearch.contingent import pddl
from kbsearch.contingent.grounding import GroundAction, GroundProblem, Literal

State = frozenset[pddl.Atom]


def initial_state(problem: GroundProblem, hidden: frozenset[pddl.Atom]) -> State:
    """Return the full initial state of a hidden state: the known atoms plus its true ones.

    Raises:
        PddlError: the hidden state names an atom that is not uncertain, or
            breaks a clause of the initial belief.
    """
    stray = sorted((a for a in hidden if a not in problem.uncertain), key=_place)
    if stray:
        raise pddl.error(
            stray[0].at or problem.at,
            problem.name,
            "hidden atoms that :init leaves uncertain",
            ", ".join(map(str, stray[:3])),
        )
    state = frozenset(problem.known | hidden)
    broken = [c for c in problem.clauses if not any(_true(state, lit) for lit in c)]
    if broken:
        first = min(hidden, key=_place, default=None)
        raise pddl.error(
            (first.at if first is not None else None) or problem.at,
            problem.name,
            "a hidden state allowed by :init",
            f"one that breaks {_clause_text(broken[0])}",
        )
    return state


def _place(atom: pddl.Atom) -> tuple:
    """Atoms in the order they stand in their file (those of no file last)."""
    at = atom.at
    return (0, at.source, at.line, at.column) if at else (1, "", 0, 0)


def sample_initial_states(
    problem: GroundProblem, rng: np.random.Generator, count: int
) -> list[State]:
    """Draw ``count`` initial states allowed by the belief (none if it allows none).

    Each is a model of the belief's clauses found by a search that takes the
    atoms in a random order and tries a random value first, with unit
    propagation: every allowed state can come out, though not uniformly.
    Rejection sampling starved on wumpus07's 280 clauses.
    """
    atoms = sorted(problem.uncertain, key=str)
    samples: list[State] = []
    for _ in range(count):
        order = [atoms[i] for i in rng.permutation(len(atoms))]
        first = {atom: bool(rng.random() < 0.5) for atom in atoms}
        model = next(_models(problem.clauses, order, first, {}), None)
        if model is None:
            break
        samples.append(_state(problem, model))
    return samples


def all_initial_states(problem: GroundProblem, limit: int) -> list[State] | None:
    """Return every initial state the belief allows, or None when there are over ``limit``."""
    atoms = sorted(problem.uncertain, key=str)
    models = _models(problem.clauses, atoms, dict.fromkeys(atoms, True), {})
    found = [_state(problem, m) for m in itertools.islice(models, limit + 1)]
    return found if len(found) <= limit else None


def _state(problem: GroundProblem, model: dict) -> State:
    return frozenset(problem.known | {a for a, v in model.items() if v})


def _models(clauses, order, first, values: dict):
    """Yield the models of ``clauses`` that extend ``values``, by DPLL: atoms taken in
    ``order``, each tried with its ``first`` value first, with unit propagation."""
    values = _unit_propagate(clauses, dict(values))
    if values is None:
        return
    atom = next((a for a in order if a not in values), None)
    if atom is None:
        yield values
        return
    for value in (first[atom], not first[atom]):
        yield from _models(clauses, order, first, {**values, atom: value})


def _unit_propagate(clauses, values: dict) -> dict | None:
    changed = True
    while changed:
        changed = False
        for clause in clauses:
            open_ = []
            for atom, positive in clause:
                if atom not in values:
                    open_.append((atom, positive))
                elif values[atom] == positive:
                    break
            else:
                if not open_:
                    return None
                if len(open_) == 1:
                    values[open_[0][0]] = open_[0][1]
                    changed = True
    return values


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
    return any(all(_true(state, lit) for lit in disjunct) for disjunct in problem.goal)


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
