"""Planning over the worlds of the belief, for problems whose hidden atoms change.

The K(P) translation knows a literal or does not. It loses what ties atoms
together, so it cannot plan for localize, where a move's effect depends on
where the robot is and the walls it senses depend on it too. Here the
belief is kept as the list of states it allows (localize13 has 103), and
each planner call compiles a classical task with one copy of the atoms per
world of a sample of them, as in K_{S0} with states as tags (Palacios and
Geffner) and SDR (Shani and Brafman):

- an action is applicable when its precondition holds in every live copy;
- copy 0 is the world the plan assumes: a sensing action kills every copy
  that disagrees with it, and a killed copy meets every precondition and
  goal from then on;
- the sample is the assumed world and up to :data:`SAMPLE` others, first
  any in which a plan from this belief failed, then any in which the goal
  does not hold. A plan is checked against the whole belief as it is
  carried out, and the executive replans where it breaks.
"""

from dataclasses import dataclass
from functools import lru_cache, partial
from typing import NamedTuple

from kbsearch.contingent import execution, pddl
from kbsearch.contingent.execution import State
from kbsearch.contingent.grounding import GroundProblem, Literal
from kbsearch.contingent.translation import (
    GOAL_REACHED,
    KAction,
    Knowledge,
    UniqueNames,
    cost_scale,
    goal_actions,
    negate,
)
from kbsearch.errors import PlannerError

MAX_WORLDS = 512  # a belief with more states is not listed
SAMPLE = 8  # worlds besides the assumed one in each compiled task
KEEP_TASKS = 16  # compiled tasks kept for reuse, the most recently used


def needs_worlds(problem: GroundProblem) -> bool:
    """Whether an effect depends on an uncertain atom: K(P) cannot track that."""
    return any(
        atom in problem.uncertain
        for action in problem.actions
        for effect in action.effects
        for atom, _ in effect.condition
    )


class Belief(NamedTuple):
    assumed: State  # the world the plan goes on in
    states: frozenset[State]  # every state the observations still allow


@dataclass(frozen=True)
class CopiesTask:
    """A classical task with one copy of every atom per world; see the module's text."""

    problem: GroundProblem
    actions: tuple[KAction, ...]
    fluents: tuple[Literal, ...]
    goal: tuple[Literal, ...]
    start: Knowledge
    key: tuple[State, ...]  # the sample it copies: the same key, the same task

    def by_name(self) -> dict[str, KAction]:
        return {a.name: a for a in self.actions}


class WorldsTranslation:
    """The belief as a list of states, and the copies tasks its planner calls get."""

    def __init__(self, problem: GroundProblem):
        worlds = execution.all_initial_states(problem, MAX_WORLDS)
        if worlds is None:
            raise PlannerError(
                f"{problem.name}: its effects depend on hidden atoms, and its belief has over "
                f"{MAX_WORLDS} states to list"
            )
        if not worlds:
            raise PlannerError(f"{problem.name}: the initial belief allows no state")
        self.problem, self.worlds = problem, worlds
        atoms = {lit[0] for a in problem.actions for lit in a.precondition}
        atoms |= {
            lit[0] for a in problem.actions for e in a.effects for lit in (*e.condition, e.literal)
        }
        atoms |= {a.observe for a in problem.actions if a.observe is not None}
        goal = {lit for disjunct in problem.goal for lit in disjunct}
        atoms |= {lit[0] for lit in goal} | problem.known | problem.uncertain
        self.atoms = tuple(sorted(atoms, key=str))
        preconditions = {lit for a in problem.actions for lit in a.precondition}
        self.needed = tuple(sorted(goal | preconditions, key=str))
        self.settable = frozenset(e.literal for a in problem.actions for e in a.effects)
        # Goal literals that no action can restore: a world where one is lost is doomed.
        # (A disjunctive goal can be kept by another disjunct: no literal is lasting then.)
        single = problem.goal[0] if len(problem.goal) == 1 else ()
        self.lasting = tuple(lit for lit in single if lit not in self.settable)
        self.tasks: dict[tuple[State, ...], CopiesTask] = {}
        self.failed: dict[Belief, list[State]] = {}  # where a plan from a belief broke

    # ---- the belief -------------------------------------------------------------------

    def initial(self) -> Belief:
        states = frozenset(self.worlds)
        return Belief(min(states, key=_order), states)

    def applicable(self, belief: Belief, step: KAction) -> bool:
        """Whether the step can be taken in every state of the belief, and dooms none
        of them (loses a goal literal that no action restores)."""
        if step.kind == "goal":
            return self.goal_known(belief)
        broken = [s for s in belief.states if not execution.applicable(s, step.source)]
        broken += [
            s
            for s in belief.states
            if s not in broken
            and not self.doomed(s)
            and self.doomed(execution.apply(s, step.source))
        ]
        if broken:
            self.failed.setdefault(belief, []).append(min(broken, key=_order))
        return not broken

    def doomed(self, state: State) -> bool:
        return any((atom in state) != value for atom, value in self.lasting)

    def after(self, belief: Belief, step: KAction) -> Belief:
        if step.kind == "goal":
            return belief
        action = step.source
        return Belief(
            execution.apply(belief.assumed, action),
            frozenset(execution.apply(s, action) for s in belief.states),
        )

    def expects(self, belief: Belief, step: KAction) -> bool:
        return step.source.observe in belief.assumed

    def sensed(self, belief: Belief, step: KAction, value: bool) -> Belief:
        atom = step.source.observe
        states = frozenset(s for s in belief.states if (atom in s) == value)
        if not states:
            raise PlannerError(f"no state of the belief allows {'' if value else 'not '}{atom}")
        assumed = belief.assumed if belief.assumed in states else min(states, key=_order)
        return Belief(assumed, states)

    def goal_known(self, belief: Belief) -> bool:
        return all(execution.goal_holds(self.problem, s) for s in belief.states)

    # ---- the classical task ----------------------------------------------------------

    def classical(self, belief: Belief) -> tuple[CopiesTask, Knowledge]:
        """The copies task for the sample of ``belief``, and its initial state."""
        key = self.plan_key(belief)
        task = self.tasks.pop(key, None) or _copies_task(self, key)
        self.tasks[key] = task  # the most recent last
        while len(self.tasks) > KEEP_TASKS:
            del self.tasks[next(iter(self.tasks))]
        return task, task.start

    def plan_key(self, belief: Belief) -> tuple[State, ...]:
        """The sample of ``belief`` that its task copies: the same sample, the same plan."""
        ordered = sorted(belief.states, key=_order)
        unmet = [s for s in ordered if not execution.goal_holds(self.problem, s)]
        stride = max(1, len(ordered) // SAMPLE)
        sample = [belief.assumed]
        for state in (*self.failed.get(belief, ()), *unmet[::stride], *unmet, *ordered[::stride]):
            if len(sample) > SAMPLE:
                break
            if state not in sample:
                sample.append(state)
        return tuple(sample)


def _order(state: State) -> tuple[str, ...]:
    return tuple(sorted(map(str, state)))


def _tagged(literal: Literal, copy: int) -> Literal:
    return (_copy_of(literal[0], copy), literal[1])


@lru_cache(maxsize=1 << 16)
def _copy_of(atom: pddl.Atom, copy: int) -> pddl.Atom:
    return pddl.Atom(atom.predicate, (*atom.args, f"world{copy}"))


def _dead(copy: int) -> Literal:
    return (pddl.Atom("dead-world", (f"world{copy}",)), True)


def _copies_task(t: WorldsTranslation, sample: tuple[State, ...]) -> CopiesTask:
    """Copy 0 is ``sample[0]``, the assumed world; copy i + 1 is ``sample[i]``.

    What cannot change is left out: a literal true in a copy's start that no
    effect can make false is not asked for in that copy's preconditions, goal
    or kill, and an effect whose condition can never hold there is not
    written. Without this the task grows with the square of the problem
    (medical's tests each kill a copy by setting its every goal literal).
    """
    copies = range(len(sample) + 1)
    states = (sample[0], *sample)
    names, scale = UniqueNames(), cost_scale(t.problem)

    # the literals of each copy that hold from its start to any end
    fixed = [
        {(a, a in state) for a in t.atoms} - {negate(lit) for lit in t.settable} for state in states
    ]

    def tagged(literals, i: int) -> tuple:
        return tuple((_tagged(lit, i), True) for lit in literals if lit not in fixed[i])

    kills = {i: [_dead(i), *(f for f, _ in tagged(t.needed, i))] for i in copies[1:]}
    lasting = {i: tagged(t.lasting, i) for i in copies[1:]}  # a doomed copy is never let off
    actions = []
    for action in t.problem.actions:
        pre = tuple(f for i in copies for f in tagged(action.precondition, i))
        effects = []
        if action.observe is not None:
            for i in copies[1:]:
                for value in (True, False):
                    disagree = (
                        (_tagged((action.observe, value), 0), True),
                        (_tagged((action.observe, not value), i), True),
                        *lasting[i],
                    )
                    effects += [(disagree, f, True) for f in kills[i]]
            kind, name = "assume", f"sense {action.name}"
        else:
            for i in copies:
                alive = ((_dead(i), False),) if i else ()
                for effect in action.effects:
                    if any(negate(c) in fixed[i] for c in effect.condition):
                        continue  # it cannot fire in this copy
                    condition = tagged(effect.condition, i)
                    effects.append((condition, _tagged(effect.literal, i), True))
                    effects.append((condition + alive, _tagged(negate(effect.literal), i), False))
            kind, name = "act", f"act {action.name}"
        cost = round(action.cost * scale)
        actions.append(KAction(names.new(name), kind, action, None, pre, tuple(effects), cost))
    fluents = [_tagged((atom, v), i) for i in copies for atom in t.atoms for v in (True, False)]
    fluents += [_dead(i) for i in copies[1:]]
    if len(t.problem.goal) == 1:
        goal = tuple(f for i in copies for f, _ in tagged(t.problem.goal[0], i))
    else:  # each copy reaches one of the goal's disjuncts
        goal = tuple(_tagged((GOAL_REACHED, True), i) for i in copies)
        for i in copies:
            actions += goal_actions(t.problem.goal, names, goal[i], partial(_tagged, copy=i))
        fluents += goal
    start = frozenset(
        _tagged((atom, atom in state), i) for i, state in enumerate(states) for atom in t.atoms
    )
    return CopiesTask(t.problem, tuple(actions), tuple(fluents), goal, start, sample)
