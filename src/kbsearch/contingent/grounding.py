"""Ground a contingent problem: actions over objects, the initial belief as clauses.

Rigid atoms (of predicates that no action changes and that nothing in
``:init`` leaves uncertain) are evaluated while grounding, so an action
whose rigid precondition is false is never built. ``forall`` is expanded
over the objects of its type, so the compiled task has no derived
predicates.
"""

import itertools
from dataclasses import dataclass
from typing import NoReturn

from kbsearch.contingent import pddl

Literal = tuple[pddl.Atom, bool]
Conjunction = tuple[Literal, ...]

MAX_DISJUNCTS = 256  # a ground condition with more is refused, not expanded


@dataclass(frozen=True)
class Effect:
    """``condition -> literal``: the literal holds after the action when the condition held."""

    condition: tuple[Literal, ...]
    literal: Literal


@dataclass(frozen=True)
class GroundAction:
    """One binding of an action schema.

    A binding whose precondition is a disjunction gives one ground action per
    disjunct, numbered by ``disjunct``: the same name, effects and observation,
    each with one way for the precondition to hold.
    """

    name: str  # "move p1-1 p2-1": the schema and its arguments, for plans and people
    precondition: Conjunction
    effects: tuple[Effect, ...]
    observe: pddl.Atom | None
    cost: float
    schema: str = ""  # "move": the domain's action
    args: tuple[str, ...] = ()  # ("p1-1", "p2-1"): its arguments, in parameter order
    disjunct: int = 0

    @property
    def key(self) -> tuple[str, int]:
        """What tells this ground action from every other of its problem."""
        return self.name, self.disjunct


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
        goal: the goal in disjunctive normal form; it holds when every
            literal of one of its conjunctions does.
        hidden: the true uncertain atoms of each listed hidden state.
        at: where the problem stands in its file, for errors.
    """

    name: str
    actions: tuple[GroundAction, ...]
    known: frozenset[pddl.Atom]
    uncertain: frozenset[pddl.Atom]
    clauses: tuple[tuple[Literal, ...], ...]
    static: frozenset[pddl.Atom]
    goal: tuple[Conjunction, ...]
    hidden: tuple[frozenset[pddl.Atom], ...]
    at: pddl.Where | None = None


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
        return sorted(o for o, t in self.objects.items() if self.domain.is_a(t, kind))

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

    def fail(self, formula, expected: str) -> NoReturn:
        found = type(formula).__name__.lower()
        at = getattr(formula, "at", None) or self.problem.at
        raise pddl.error(at, self.problem.name, expected, found)

    def disjuncts(self, formula, binding: dict, where: str) -> list[Conjunction]:
        """Ground a precondition, condition or goal in disjunctive normal form.

        Returns:
            the conjunctions of fluent literals of which one must hold: ``[()]``
            when the formula is true, ``[]`` when it is false (rigid atoms and
            equality are decided here). ``not`` is pushed inward, ``imply``
            becomes ``or``, ``forall`` and ``exists`` range over the objects.

        Raises:
            PddlError: a form that is not a condition, or more than
                :data:`MAX_DISJUNCTS` disjuncts.
        """
        return self.normal_form(formula, binding, True, where)

    def normal_form(self, formula, binding: dict, positive: bool, where: str):
        if isinstance(formula, pddl.Not):
            return self.normal_form(formula.arg, binding, not positive, where)
        if isinstance(formula, pddl.Atom):
            atom = self.substitute(formula, binding)
            value = self.truth(atom)
            if value is None:
                return [((atom, positive),)]
            return [()] if value == positive else []
        if isinstance(formula, pddl.Imply):
            either = pddl.Or((pddl.Not(formula.antecedent), formula.consequent), formula.at)
            return self.normal_form(either, binding, positive, where)
        if isinstance(formula, pddl.And | pddl.Or):
            every = isinstance(formula, pddl.And) == positive
            parts = [self.normal_form(f, binding, positive, where) for f in formula.args]
        elif isinstance(formula, pddl.Forall | pddl.Exists):
            every = isinstance(formula, pddl.Forall) == positive
            parts = [
                self.normal_form(formula.body, {**binding, **values}, positive, where)
                for values in self.bindings(formula.parameters)
            ]
        else:
            self.fail(formula, f"a condition in {where}")
        result = _conjoin(parts) if every else _disjoin(parts)
        if len(result) > MAX_DISJUNCTS:
            self.fail(formula, f"a condition of at most {MAX_DISJUNCTS} disjuncts in {where}")
        return result

    def effects(self, formula, binding: dict, condition: tuple, where: str):
        """Ground an effect into (conditional effects, cost).

        A ``when`` whose condition is a disjunction becomes one conditional
        effect per disjunct: the same effect, under each way the condition holds.
        """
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
            out = []
            for disjunct in self.disjuncts(formula.condition, binding, where):
                sub, _ = self.effects(formula.effect, binding, condition + disjunct, where)
                out += sub
            return out, 0.0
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
        self.fail(formula, f"an effect in {where}")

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
                preconditions = self.disjuncts(action.precondition, binding, where)
                if not preconditions:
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
                name = " ".join([action.name, *args])
                out += [
                    GroundAction(
                        name, pre, tuple(effects), observe, cost, action.name, args, number
                    )
                    for number, pre in enumerate(preconditions)
                ]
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
                self.fail(fact, "a fact, oneof, or or unknown in :init")
        known = {a for a in self.known if a not in uncertain}
        return frozenset(known), frozenset(uncertain), tuple(dict.fromkeys(clauses))

    def literal(self, formula) -> Literal:
        if isinstance(formula, pddl.Not) and isinstance(formula.arg, pddl.Atom):
            return (formula.arg, False)
        if isinstance(formula, pddl.Atom):
            return (formula, True)
        self.fail(formula, "a literal in a oneof or or clause")


def ground(domain: pddl.Domain, problem: pddl.Problem) -> GroundProblem:
    """Ground ``problem`` over ``domain``.

    Raises:
        PddlError: a construct outside the supported dialect, at the form
            that holds it.
    """
    g = _Grounder(domain, problem)
    actions = g.actions()
    known, uncertain, clauses = g.belief()
    goal = g.disjuncts(problem.goal, {}, ":goal") or [((pddl.Atom("goal-is-false"), True),)]
    changed = {e.literal[0] for a in actions for e in a.effects}
    static = frozenset(a for a in uncertain if a not in changed)
    return GroundProblem(
        problem.name,
        tuple(actions),
        known,
        uncertain,
        clauses,
        static,
        tuple(goal),
        problem.hidden,
        problem.at,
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


def _conjoin(parts: list[list[Conjunction]]) -> list[Conjunction]:
    """The normal form of a conjunction of normal forms: one pick from each, joined."""
    result: list[Conjunction] = [()]
    for part in parts:
        if not part:
            return []
        joined = [a + b for a in result for b in part]
        result = joined if len(joined) == 1 else _simplified(joined)
    return _simplified(result)


def _disjoin(parts: list[list[Conjunction]]) -> list[Conjunction]:
    result = _simplified(d for part in parts for d in part)
    return [()] if () in result else result


def _simplified(conjunctions) -> list[Conjunction]:
    """Each conjunction without repeats, those that contradict themselves dropped."""
    out = {}
    for conjunction in conjunctions:
        literals = dict.fromkeys(conjunction)
        if not any((atom, not value) in literals for atom, value in literals):
            out.setdefault(tuple(literals), None)
    return list(out)
