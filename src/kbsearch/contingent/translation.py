"""Compile a ground contingent problem into classical planning: the K-replanner's K(P).

After Bonet and Geffner (2011). Each literal L gets a knowledge fluent
``K L``. An action's precondition L becomes ``K L``; an effect C -> L
becomes ``K C -> K L`` and, where C may hold (no ``K not c`` for any c in
C), the loss of ``K not L``. A sensing action that observes p becomes two
*assumption* actions, each committing to one outcome: the plan is optimistic
and is repaired by replanning when an assumption is contradicted. The
initial belief's clauses over static atoms become *inference* actions
(unit resolution), so that knowledge follows from what was observed. A
disjunctive goal gets one *goal* action per disjunct, each making a fresh
fluent true, and the compiled goal is that fluent.
"""

import re
from dataclasses import dataclass
from functools import cached_property

from kbsearch.contingent import pddl
from kbsearch.contingent.grounding import GroundAction, GroundProblem, Literal

KFluent = Literal  # K (atom, value): the atom is known to have that value
Knowledge = frozenset[Literal]


@dataclass(frozen=True)
class KAction:
    """An action of the compiled problem.

    Attributes:
        kind: ``act`` (a domain action), ``assume`` (a sensing outcome),
            ``infer`` (unit resolution on a static clause) or ``goal`` (one
            disjunct of the goal holds; it changes nothing in the world).
        source: the ground action it comes from (None for ``infer`` and ``goal``).
        assumed: for ``assume``, the literal the plan commits to seeing.
    """

    name: str
    kind: str
    source: GroundAction | None
    assumed: Literal | None
    precondition: tuple[tuple[KFluent, bool], ...]  # (fluent, must hold?)
    effects: tuple[tuple[tuple[tuple[KFluent, bool], ...], KFluent, bool], ...]  # cond, f, add?
    cost: int


@dataclass(frozen=True)
class Translation:
    """The K(P) translation, and how a knowledge state moves on as its plan is carried out.

    :class:`kbsearch.contingent.worlds.WorldsTranslation` offers the same methods, so
    the online and offline planners take either.
    """

    problem: GroundProblem
    actions: tuple[KAction, ...]
    fluents: tuple[KFluent, ...]
    cost_scale: int  # compiled costs are round(cost * cost_scale)
    goal: tuple[KFluent, ...]  # of the compiled task

    def by_name(self) -> dict[str, KAction]:
        return {a.name: a for a in self.actions}

    @property
    def key(self) -> str:
        """What names the classical task (a K(P) translation is its only one)."""
        return self.problem.name

    def plan_key(self, knowledge: Knowledge) -> Knowledge:
        """What the plan from ``knowledge`` depends on: the task is always this one."""
        return knowledge

    @cached_property
    def touching(self) -> dict:
        """Each literal's static clauses that hold its negation: learning the literal
        may leave them one way to hold."""
        touching: dict = {}
        for clause in self.problem.clauses:
            if all(a in self.problem.static for a, _ in clause):
                for lit in clause:
                    touching.setdefault(negate(lit), []).append(clause)
        return touching

    def initial(self) -> Knowledge:
        return initial_knowledge(self)

    def classical(self, knowledge: Knowledge) -> tuple["Translation", Knowledge]:
        """The classical task to plan from ``knowledge``, and its initial state."""
        return self, knowledge

    def applicable(self, knowledge: Knowledge, step: KAction) -> bool:
        return holds(knowledge, step.precondition)

    def after(self, knowledge: Knowledge, step: KAction) -> Knowledge:
        """The knowledge after an ``act``, ``infer`` or ``goal`` step."""
        if step.kind == "goal":
            return knowledge
        after = progress(knowledge, step)
        return propagate(self, after, after - knowledge)

    def expects(self, knowledge: Knowledge, step: KAction) -> bool:
        """The outcome a sensing step's plan goes on with."""
        return step.assumed[1]

    def sensed(self, knowledge: Knowledge, step: KAction, value: bool) -> Knowledge:
        """The knowledge after a sensing step saw ``value``."""
        seen = (step.source.observe, value)
        return propagate(self, knowledge | {seen}, (seen,))

    def goal_known(self, knowledge: Knowledge) -> bool:
        return any(all(lit in knowledge for lit in d) for d in self.problem.goal)


#: the fluent a goal action makes true (its name is no PDDL name, so no domain's)
GOAL_REACHED = pddl.Atom("kbsearch goal reached")


def goal_actions(disjuncts, names: "UniqueNames", reached: Literal, tag=lambda lit: lit):
    """One ``goal`` action per disjunct of the goal, each making ``reached`` true."""
    return [
        KAction(
            names.new(f"goal {number}"),
            "goal",
            None,
            None,
            tuple((tag(lit), True) for lit in disjunct),
            (((), reached, True),),
            0,
        )
        for number, disjunct in enumerate(disjuncts)
    ]


def negate(literal: Literal) -> Literal:
    return (literal[0], not literal[1])


def cost_scale(problem: GroundProblem) -> int:
    """Compiled costs are whole numbers: 1 when the problem's are, else 100 (cents)."""
    return 1 if all(float(a.cost).is_integer() for a in problem.actions) else 100


def translate(problem: GroundProblem) -> Translation:
    """Return the K(P) translation of a ground contingent problem."""
    scale = cost_scale(problem)
    names = UniqueNames()
    actions: list[KAction] = []
    for action in problem.actions:
        pre = tuple((lit, True) for lit in action.precondition)
        cost = round(action.cost * scale)
        if action.observe is not None:
            p = action.observe
            unknown = (((p, True), False), ((p, False), False))
            for value in (True, False):
                name = names.new(f"assume {action.name} {'yes' if value else 'no'}")
                actions.append(
                    KAction(
                        name,
                        "assume",
                        action,
                        (p, value),
                        pre + unknown,
                        (((), (p, value), True),),
                        cost,
                    )
                )
            continue
        effects = []
        for effect in action.effects:
            known = tuple((c, True) for c in effect.condition)
            possible = tuple((negate(c), False) for c in effect.condition)
            effects.append((known, effect.literal, True))
            effects.append((possible, negate(effect.literal), False))
        actions.append(
            KAction(names.new(f"act {action.name}"), "act", action, None, pre, tuple(effects), cost)
        )
    for clause in problem.clauses:
        if not all(atom in problem.static for atom, _ in clause):
            continue
        for i, lit in enumerate(clause):
            rest = tuple((negate(other), True) for j, other in enumerate(clause) if j != i)
            name = names.new(f"infer {_literal_text(lit)}")
            actions.append(
                KAction(name, "infer", None, lit, rest + ((lit, False),), (((), lit, True),), 0)
            )
    if len(problem.goal) == 1:
        goal = problem.goal[0]
    else:
        goal = ((GOAL_REACHED, True),)
        actions += goal_actions(problem.goal, names, goal[0])
    fluents = set(goal)
    for a in actions:
        fluents |= {f for f, _ in a.precondition}
        for cond, f, _ in a.effects:
            fluents |= {c for c, _ in cond} | {f}
    return Translation(
        problem, tuple(actions), tuple(sorted(fluents, key=_literal_text)), scale, goal
    )


# ---- knowledge ------------------------------------------------------------------------


def initial_knowledge(t: Translation) -> Knowledge:
    """What is known at the start: the known atoms, closed world, and what the clauses imply."""
    p = t.problem
    known = {(a, True) for a in p.known}
    known |= {(a, False) for a, _ in t.fluents if a not in p.known and a not in p.uncertain}
    return propagate(t, frozenset(known))


def propagate(t: Translation, knowledge: Knowledge, new=None) -> Knowledge:
    """Close ``knowledge`` under unit resolution on the clauses over static atoms.

    Args:
        new: the literals learnt since ``knowledge`` was last closed (only the
            clauses they touch are looked at); None to look at every clause.
    """
    known = set(knowledge)
    touching = t.touching
    if new is None:
        queue = [c for clauses in touching.values() for c in clauses]
    else:
        queue = [c for lit in new for c in touching.get(lit, ())]
    while queue:
        clause = queue.pop()
        open_ = [lit for lit in clause if negate(lit) not in known]
        if len(open_) == 1 and open_[0] not in known:
            known.add(open_[0])
            queue += touching.get(open_[0], ())
    return frozenset(known)


def holds(knowledge: Knowledge, condition) -> bool:
    """Whether every (fluent, must-hold) pair is satisfied by ``knowledge``."""
    return all((f in knowledge) == want for f, want in condition)


def progress(knowledge: Knowledge, action: KAction) -> Knowledge:
    """Apply a compiled action to a knowledge state (adds win over deletes, as in PDDL)."""
    adds, deletes = set(), set()
    for cond, fluent, add in action.effects:
        if holds(knowledge, cond):
            (adds if add else deletes).add(fluent)
    return frozenset((knowledge - deletes) | adds)


# ---- PDDL ----------------------------------------------------------------------------


def fluent_name(fluent: KFluent) -> str:
    atom, value = fluent
    return _clean(("k-" if value else "kn-") + "_".join((atom.predicate, *atom.args)))


def write_domain(t) -> str:
    """Return the compiled domain as classical PDDL (STRIPS, negative preconditions,
    conditional effects and action costs; no quantifiers, so no derived predicates)."""
    lines = [
        f"; K(P) translation of {t.problem.name}, written by kbsearch",
        f"(define (domain kp-{_clean(t.problem.name)})",
        "  (:requirements :strips :negative-preconditions :conditional-effects :action-costs)",
        "  (:predicates",
        *(f"    ({fluent_name(f)})" for f in t.fluents),
        "  )",
        "  (:functions (total-cost) - number)",
    ]
    for a in t.actions:
        pre = " ".join(_condition(f, want) for f, want in a.precondition)
        effects = []
        for cond, f, add in a.effects:
            lit = f"({fluent_name(f)})" if add else f"(not ({fluent_name(f)}))"
            effects.append(
                f"(when (and {' '.join(_condition(c, w) for c, w in cond)}) {lit})" if cond else lit
            )
        effects.append(f"(increase (total-cost) {a.cost})")
        lines += [
            f"  (:action {a.name}",
            "    :parameters ()",
            f"    :precondition (and {pre})",
            f"    :effect (and {' '.join(effects)}))",
        ]
    lines.append(")")
    return "\n".join(lines) + "\n"


def write_problem(t, knowledge: Knowledge) -> str:
    """Return the compiled problem that starts from ``knowledge``."""
    init = sorted(fluent_name(f) for f in knowledge if f in set(t.fluents))
    goal = " ".join(f"({fluent_name(g)})" for g in t.goal)
    return (
        "\n".join(
            [
                f"(define (problem kp-{_clean(t.problem.name)})",
                f"  (:domain kp-{_clean(t.problem.name)})",
                "  (:init",
                *(f"    ({f})" for f in init),
                "    (= (total-cost) 0))",
                f"  (:goal (and {goal}))",
                "  (:metric minimize (total-cost)))",
            ]
        )
        + "\n"
    )


def _condition(fluent: KFluent, want: bool) -> str:
    return f"({fluent_name(fluent)})" if want else f"(not ({fluent_name(fluent)}))"


def _literal_text(lit: Literal) -> str:
    atom, value = lit
    return ("" if value else "not ") + "_".join((atom.predicate, *atom.args))


def _clean(text: str) -> str:
    name = re.sub(r"[^a-z0-9_-]+", "_", text.lower()).strip("_-")
    return name if name[:1].isalpha() else "x" + name


class UniqueNames:
    """Unique PDDL names for compiled actions."""

    def __init__(self):
        self.used: set[str] = set()

    def new(self, text: str) -> str:
        base = _clean(text)
        name, n = base, 1
        while name in self.used:
            n += 1
            name = f"{base}-{n}"
        self.used.add(name)
        return name
