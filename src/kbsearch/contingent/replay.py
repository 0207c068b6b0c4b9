"""Check a contingent plan the way VAL checks a classical one: replay it in the PDDL.

This is a second, separate reading of the semantics. It works on the lifted
domain and problem as read (:mod:`kbsearch.contingent.pddl`), not on the
grounder's actions, the knowledge fluents or the planner's beliefs, so a
fault in those shows up here as a plan that fails. A plan is replayed in one
hidden initial state:

- the initial state is ``:init``'s facts, with its uncertain atoms (those of
  ``oneof``, ``or`` and ``unknown``) true exactly where the hidden state says;
  the hidden state must keep every ``oneof`` and ``or`` of ``:init``;
- each step names an action and its arguments, which must be objects of the
  parameters' types; its precondition must hold, and its effects are applied
  (``when`` and ``forall`` evaluated in the state before; adds win over deletes);
- a sensing step's recorded outcome must be what its ``:observe`` atom is;
- after the last step, the goal must hold.

Online runs give traces (``move a b``, ``sense a -> yes``); offline plans give
a tree (``plan.json``), replayed along the branch each observation selects.
"""

import itertools
from dataclasses import dataclass

from kbsearch.contingent import pddl

State = frozenset[pddl.Atom]
MAX_STEPS = 100_000  # a tree walk longer than this is a plan that does not end


@dataclass(frozen=True)
class Verdict:
    """The replay of one plan in one hidden state."""

    valid: bool
    steps: int  # steps replayed (up to and including the one that failed)
    failure: str = ""  # the first failing step and why, empty when valid


class _Failed(Exception):
    pass


class Simulator:
    """The PDDL semantics of one domain and problem, over states of ground atoms."""

    def __init__(self, domain: pddl.Domain, problem: pddl.Problem):
        self.domain, self.problem = domain, problem
        self.objects = {**domain.constants, **problem.objects}
        self.actions = {a.name: a for a in domain.actions}
        self.facts = {f for f in problem.init if isinstance(f, pddl.Atom)}
        self.constraints = [f for f in problem.init if isinstance(f, pddl.OneOf | pddl.Or)]
        self.uncertain = {
            a for f in problem.init if isinstance(f, pddl.OneOf | pddl.Or | pddl.Unknown)
            for a in pddl.atoms(f)
        }  # fmt: skip

    # ---- states --------------------------------------------------------------------

    def initial(self, hidden) -> State:
        """The initial state of a hidden state (its true uncertain atoms).

        Raises:
            _Failed: the hidden state names a certain atom or breaks ``:init``.
        """
        stray = sorted(str(a) for a in hidden if a not in self.uncertain)
        if stray:
            raise _Failed(f"the hidden state sets {stray[0]}, which :init does not leave open")
        state = frozenset((self.facts - self.uncertain) | set(hidden))
        for constraint in self.constraints:
            true = sum(self.holds(f, state, {}) for f in constraint.args)
            if true == 0 or (isinstance(constraint, pddl.OneOf) and true > 1):
                kind = "oneof" if isinstance(constraint, pddl.OneOf) else "or"
                shown = " ".join(map(_text, constraint.args))
                raise _Failed(f"the hidden state breaks ({kind} {shown}) of :init")
        return state

    def holds(self, formula, state: State, binding: dict) -> bool:
        if isinstance(formula, pddl.Atom):
            atom = _bind(formula, binding)
            if atom.predicate == "=":
                return atom.args[0] == atom.args[1]
            return atom in state
        if isinstance(formula, pddl.Not):
            return not self.holds(formula.arg, state, binding)
        if isinstance(formula, pddl.And):
            return all(self.holds(f, state, binding) for f in formula.args)
        if isinstance(formula, pddl.Or):
            return any(self.holds(f, state, binding) for f in formula.args)
        if isinstance(formula, pddl.Imply):
            return not self.holds(formula.antecedent, state, binding) or self.holds(
                formula.consequent, state, binding
            )
        if isinstance(formula, pddl.Forall):
            return all(self.holds(formula.body, state, b) for b in self.extend(formula, binding))
        if isinstance(formula, pddl.Exists):
            return any(self.holds(formula.body, state, b) for b in self.extend(formula, binding))
        raise _Failed(f"{type(formula).__name__.lower()} is not a condition")

    def extend(self, quantified, binding: dict):
        names = [p for p, _ in quantified.parameters]
        pools = [self.of_type(t) for _, t in quantified.parameters]
        for values in itertools.product(*pools):
            yield {**binding, **dict(zip(names, values, strict=True))}

    def of_type(self, kind: str) -> list[str]:
        return sorted(o for o, t in self.objects.items() if self.domain.is_a(t, kind))

    def apply(self, effect, state: State, binding: dict) -> State:
        adds, deletes = set(), set()
        self.collect(effect, state, binding, adds, deletes)
        return frozenset((state - deletes) | adds)

    def collect(self, effect, state: State, binding: dict, adds: set, deletes: set) -> None:
        if isinstance(effect, pddl.And):
            for part in effect.args:
                self.collect(part, state, binding, adds, deletes)
        elif isinstance(effect, pddl.Forall):
            for b in self.extend(effect, binding):
                self.collect(effect.body, state, b, adds, deletes)
        elif isinstance(effect, pddl.When):
            if self.holds(effect.condition, state, binding):
                self.collect(effect.effect, state, binding, adds, deletes)
        elif isinstance(effect, pddl.Not) and isinstance(effect.arg, pddl.Atom):
            deletes.add(_bind(effect.arg, binding))
        elif isinstance(effect, pddl.Atom):
            adds.add(_bind(effect, binding))
        elif not isinstance(effect, pddl.Increase):
            raise _Failed(f"{type(effect).__name__.lower()} is not an effect")

    # ---- steps -----------------------------------------------------------------------

    def step(self, text: str, state: State, outcome: str | None) -> State:
        """Replay one step (``NAME ARG...``) that saw ``outcome`` ("yes", "no" or None)."""
        name, *args = text.split()
        action = self.actions.get(name)
        if action is None:
            raise _Failed(f"{name} is no action of the domain")
        if len(args) != len(action.parameters):
            raise _Failed(f"{name} takes {len(action.parameters)} arguments, not {len(args)}")
        binding = {}
        for (variable, kind), value in zip(action.parameters, args, strict=True):
            if value not in self.objects or not self.domain.is_a(self.objects[value], kind):
                raise _Failed(f"{value} is no object of type {kind}")
            binding[variable] = value
        if not self.holds(action.precondition, state, binding):
            raise _Failed("its precondition does not hold")
        if action.observe is not None:
            if outcome not in ("yes", "no"):
                raise _Failed("a sensing action without its outcome")
            seen = _bind(action.observe, binding) in state
            if seen != (outcome == "yes"):
                raise _Failed(f"it saw {outcome}, but {_bind(action.observe, binding)} is {seen}")
        elif outcome is not None:
            raise _Failed(f"it {outcome}, but the action senses nothing")
        return self.apply(action.effect, state, binding)

    def goal_holds(self, state: State) -> bool:
        return self.holds(self.problem.goal, state, {})


def replay_trace(simulator: Simulator, hidden, trace) -> Verdict:
    """Replay an online run's trace (``NAME ARG...`` or ``NAME ARG... -> OUTCOME``)."""
    steps = 0
    try:
        state = simulator.initial(hidden)
        for steps, entry in enumerate(trace, start=1):
            text, _, outcome = entry.partition(" -> ")
            try:
                state = simulator.step(text, state, outcome or None)
            except _Failed as failed:
                raise _Failed(f"step {steps} ({entry}): {failed}") from None
    except _Failed as failed:
        return Verdict(False, steps, str(failed))
    if not simulator.goal_holds(state):
        return Verdict(False, steps, "the goal does not hold after the last step")
    return Verdict(True, steps)


def replay_tree(simulator: Simulator, hidden, tree: dict) -> Verdict:
    """Replay an offline plan (the ``plan.json`` form) along the branches ``hidden`` selects.

    Each observe node's branch is chosen by the atom's truth in the replayed
    state, and the replayed step records that outcome, so a node whose atom
    is not its action's observation fails.
    """
    nodes = {n["id"]: n for n in tree["nodes"]}
    node, steps = nodes[tree["root"]], 0
    try:
        state = simulator.initial(hidden)
        while node["kind"] in ("act", "observe"):
            steps += 1
            if steps > MAX_STEPS:
                raise _Failed(f"the plan does not end within {MAX_STEPS} steps")
            entry = node["action"]
            try:
                if node["kind"] == "act":
                    state = simulator.step(entry, state, None)
                    node = nodes[node["next"]]
                    continue
                seen = _atom(node["atom"]) in state
                state = simulator.step(entry, state, "yes" if seen else "no")
                if _atom(node["atom"]) != _observed(simulator, entry):
                    raise _Failed(f"it branches on {node['atom']}, which the action does not sense")
            except _Failed as failed:
                raise _Failed(f"step {steps} ({entry}): {failed}") from None
            node = nodes[node["if_true"] if seen else node["if_false"]]
    except _Failed as failed:
        return Verdict(False, steps, str(failed))
    if node["kind"] != "goal":
        return Verdict(
            False, steps, f"a {node['kind']} leaf: {node.get('reason', '')}".rstrip(": ")
        )
    if not simulator.goal_holds(state):
        return Verdict(False, steps, "a goal leaf, but the goal does not hold")
    return Verdict(True, steps)


def _observed(simulator: Simulator, text: str) -> pddl.Atom:
    name, *args = text.split()
    action = simulator.actions[name]
    binding = {v: a for (v, _), a in zip(action.parameters, args, strict=True)}
    return _bind(action.observe, binding)


def _bind(atom: pddl.Atom, binding: dict) -> pddl.Atom:
    return pddl.Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def _atom(text: str) -> pddl.Atom:
    """``(p a b)`` as an atom."""
    name, *args = text.strip("()").split()
    return pddl.Atom(name, tuple(args))


def _text(formula) -> str:
    if isinstance(formula, pddl.Not):
        return f"(not {_text(formula.arg)})"
    return str(formula) if isinstance(formula, pddl.Atom) else type(formula).__name__.lower()
