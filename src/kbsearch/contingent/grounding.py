"""Ground a contingent problem: actions over objects, the initial belief as clauses.

Rigid atoms (of predicates that no action changes and that nothing in
``:init`` leaves uncertain) are evaluated while grounding, so an action
whose rigid precondition is false is never built. ``forall`` is expanded
over the objects of its type, so the compiled task has no derived
predicates.
"""

import itertools
from dataclasses import dataclass

from kbsearch.contingent import pddl
from kbsearch.errors import PddlError

Literal = tuple[pddl.Atom, bool]


@dataclass(frozen=True)
class Effect:
    """``condition -> literal``: the literal holds after the action when the condition held."""

    condition: tuple[Literal, ...]
    literal: Literal


@dataclass(frozen=True)
class GroundAction:
    name: str  # "move p1-1 p2-1": the schema and its arguments, for plans and people
    precondition: tuple[Literal, ...]
    effects: tuple[Effect, ...]
    observe: pddl.Atom | None
    cost: float
    schema: str = ""  # "move": the domain's action
    args: tuple[str, ...] = ()  # ("p1-1", "p2-1"): its arguments, in parameter order


@dataclass(frozen=True)
class GroundProblem:
    """A ground contingent problem.

    Attributes:
        known: atoms known true initially; every other atom not in
            ``uncertain`` is known false.
        uncertain: atoms of which nothing is known initially.
        clauses: the initial belief's constraints over uncertain atoms, as
            disjunctions of literals (a oneof gives one clause and its
            pairwise exclusions).
        static: uncertain atoms that no action changes, so the clauses over
            them hold for ever.
        hidden: the true uncertain atoms of each listed hidden state.
    """

    name: str
    actions: tuple[GroundAction, ...]
    known: frozenset[pddl.Atom]
    uncertain: frozenset[pddl.Atom]
    clauses: tuple[tuple[Literal, ...], ...]
    static: frozenset[pddl.Atom]
    goal: tuple[Literal, ...]
    hidden: tuple[frozenset[pddl.Atom], ...]


class _Grounder:
    def __init__(self, domain: pddl.Domain, problem: pddl.Problem):
        self.domain, self.problem = domain, problem
        self.objects = {**domain.constants, **problem.objects}
        self.functions = {f.fluent: f.value for f in problem.init if isinstance(f, pddl.Assign)}
        changed = {a.predicate for act in domain.actions for a in pddl.effect_atoms(act.effect)}
        self.changed = changed
        uncertain_predicates = {
            a.predicate
            for f in problem.init
            if not isinstance(f, pddl.Atom | pddl.Assign)
            for a in pddl.atoms(f)
        }
        self.rigid = set(domain.predicates) - changed - uncertain_predicates
        self.known = {f for f in problem.init if isinstance(f, pddl.Atom)}

    def of_type(self, kind: str) -> list[str]:
        if kind.startswith("either-"):
            return sorted({o for k in kind[7:].split("-") for o in self.of_type(k)})
        return sorted(o for o, t in self.objects.items() if self.is_subtype(t, kind))

    def is_subtype(self, kind: str, ancestor: str) -> bool:
        seen = set()
        while kind not in seen:
            if kind == ancestor or ancestor == "object":
                return True
            seen.add(kind)
            kind = self.domain.types.get(kind, "object")
        return False

    # ---- formulas under a binding ---------------------------------------------

    def substitute(self, atom: pddl.Atom, binding: dict) -> pddl.Atom:
        return pddl.Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))

    def truth(self, atom: pddl.Atom) -> bool | None:
        """True or False for equality and rigid atoms; None for fluents."""
        if atom.predicate == "=":
            return atom.args[0] == atom.args[1]
        if atom.predicate in self.rigid:
            return atom in self.known
        return None

    def conjunction(self, formula, binding: dict, where: str) -> list[Literal] | None:
        """Ground a precondition or condition into fluent literals; None if it is false."""
        if isinstance(formula, pddl.And):
            out = []
            for part in formula.args:
                sub = self.conjunction(part, binding, where)
                if sub is None:
                    return None
                out += sub
            return out
        if isinstance(formula, pddl.Forall):
            out = []
            for values in self.bindings(formula.parameters):
                sub = self.conjunction(formula.body, {**binding, **values}, where)
                if sub is None:
                    return None
                out += sub
            return out
        positive = True
        if isinstance(formula, pddl.Not):
            formula, positive = formula.arg, False
        if isinstance(formula, pddl.Atom):
            atom = self.substitute(formula, binding)
            value = self.truth(atom)
            if value is None:
                return [(atom, positive)]
            return [] if value == positive else None
        raise PddlError(
            self.problem.name,
            0,
            0,
            f"a conjunction of literals in {where}",
            type(formula).__name__.lower(),
        )

    def effects(self, formula, binding: dict, condition: tuple, where: str):
        """Ground an effect into (conditional effects, cost)."""
        if isinstance(formula, pddl.And):
            out, cost = [], 0.0
            for part in formula.args:
                sub, c = self.effects(part, binding, condition, where)
                out += sub
                cost += c
            return out, cost
        if isinstance(formula, pddl.Forall):
            out = []
            for values in self.bindings(formula.parameters):
                sub, _ = self.effects(formula.body, {**binding, **values}, condition, where)
                out += sub
            return out, 0.0
        if isinstance(formula, pddl.When):
            cond = self.conjunction(formula.condition, binding, where)
            if cond is None:
                return [], 0.0
            return self.effects(formula.effect, binding, condition + tuple(cond), where)
        if isinstance(formula, pddl.Increase):
            amount = formula.amount
            if isinstance(amount, pddl.Atom):
                amount = self.functions.get(self.substitute(amount, binding), 0.0)
            return [], float(amount)
        positive = True
        if isinstance(formula, pddl.Not):
            formula, positive = formula.arg, False
        if isinstance(formula, pddl.Atom):
            return [Effect(condition, (self.substitute(formula, binding), positive))], 0.0
        raise PddlError(
            self.problem.name, 0, 0, f"an effect in {where}", type(formula).__name__.lower()
        )

    def bindings(self, parameters):
        names = [p for p, _ in parameters]
        for values in itertools.product(*(self.of_type(t) for _, t in parameters)):
            yield dict(zip(names, values, strict=True))

    # ---- actions ---------------------------------------------------------------

    def actions(self) -> list[GroundAction]:
        out = []
        for action in self.domain.actions:
            for binding in self.action_bindings(action):
                where = f"action {action.name}"
                pre = self.conjunction(action.precondition, binding, where)
                if pre is None:
                    continue
                effects, cost = self.effects(action.effect, binding, (), where)
                observe = self.substitute(action.observe, binding) if action.observe else None
                if observe is not None and self.truth(observe) is not None:
                    observe = None  # sensing a rigid atom tells nothing
                if observe is None and not effects:
                    continue
                args = tuple(binding[p] for p, _ in action.parameters)
                if not _has_increase(action.effect):
                    cost = 1.0  # no action costs: every action costs one
                out.append(
                    GroundAction(
                        " ".join([action.name, *args]),
                        tuple(dict.fromkeys(pre)),
                        tuple(effects),
                        observe,
                        cost,
                        action.name,
                        args,
                    )
                )
        return out

    def action_bindings(self, action: pddl.Action):
        """Bind parameters one by one, checking each rigid literal as soon as it is bound."""
        params = list(action.parameters)
        checks = [a for a in _top_literals(action.precondition) if self.truth_kind(a[0])]

        def extend(i: int, binding: dict):
            if i == len(params):
                yield dict(binding)
                return
            name, kind = params[i]
            ready = [
                (atom, pos)
                for atom, pos in checks
                if name in atom.args
                and all(a in binding or a == name or not a.startswith("?") for a in atom.args)
            ]
            for value in self.of_type(kind):
                binding[name] = value
                if all(self.truth(self.substitute(atom, binding)) == pos for atom, pos in ready):
                    yield from extend(i + 1, binding)
            binding.pop(name, None)

        yield from extend(0, {})

    def truth_kind(self, atom: pddl.Atom) -> bool:
        return atom.predicate == "=" or atom.predicate in self.rigid

    # ---- the initial belief ------------------------------------------------------

    def belief(self):
        uncertain, clauses = set(), []
        for fact in self.problem.init:
            if isinstance(fact, pddl.Atom | pddl.Assign):
                continue
            if isinstance(fact, pddl.Unknown):
                uncertain.add(fact.atom)
            elif isinstance(fact, pddl.OneOf):
                lits = [self.literal(f) for f in fact.args]
                clauses.append(tuple(lits))
                clauses += [
                    ((a, not pa), (b, not pb))
                    for (a, pa), (b, pb) in itertools.combinations(lits, 2)
                ]
                uncertain |= {a for a, _ in lits}
            elif isinstance(fact, pddl.Or):
                lits = [self.literal(f) for f in fact.args]
                clauses.append(tuple(lits))
                uncertain |= {a for a, _ in lits}
            elif isinstance(fact, pddl.Not):
                continue  # closed world already makes it false
            else:
                raise PddlError(
                    self.problem.name,
                    0,
                    0,
                    "a fact, oneof, or or unknown in :init",
                    type(fact).__name__.lower(),
                )
        known = {a for a in self.known if a not in uncertain}
        return frozenset(known), frozenset(uncertain), tuple(dict.fromkeys(clauses))

    def literal(self, formula) -> Literal:
        if isinstance(formula, pddl.Not) and isinstance(formula.arg, pddl.Atom):
            return (formula.arg, False)
        if isinstance(formula, pddl.Atom):
            return (formula, True)
        raise PddlError(
            self.problem.name,
            0,
            0,
            "a literal in a oneof or or clause",
            type(formula).__name__.lower(),
        )


def ground(domain: pddl.Domain, problem: pddl.Problem) -> GroundProblem:
    """Ground ``problem`` over ``domain``.

    Raises:
        PddlError: a construct outside the supported dialect, such as a
            disjunctive precondition.
    """
    g = _Grounder(domain, problem)
    actions = g.actions()
    known, uncertain, clauses = g.belief()
    goal = g.conjunction(problem.goal, {}, ":goal")
    if goal is None:
        goal = [(pddl.Atom("goal-is-false"), True)]
    changed = {e.literal[0] for a in actions for e in a.effects}
    static = frozenset(a for a in uncertain if a not in changed)
    return GroundProblem(
        problem.name, tuple(actions), known, uncertain, clauses, static, tuple(goal), problem.hidden
    )


def _top_literals(formula) -> list[Literal]:
    if isinstance(formula, pddl.And):
        return [lit for part in formula.args for lit in _top_literals(part)]
    if isinstance(formula, pddl.Not) and isinstance(formula.arg, pddl.Atom):
        return [(formula.arg, False)]
    if isinstance(formula, pddl.Atom):
        return [(formula, True)]
    return []


def _has_increase(formula) -> bool:
    if isinstance(formula, pddl.Increase):
        return True
    if isinstance(formula, pddl.And):
        return any(_has_increase(f) for f in formula.args)
    if isinstance(formula, pddl.Forall | pddl.When):
        return _has_increase(formula.body if isinstance(formula, pddl.Forall) else formula.effect)
    return False
