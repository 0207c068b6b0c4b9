"""A translation for contingent problems whose hidden atoms change: one copy per world.

The K(P) translation knows a literal or does not. It loses what ties atoms
together, so it cannot plan for localize, where a move's effect depends on
where the robot is and the walls it senses depend on it too. Here, as in
Palacios and Geffner's K_{S0} with the belief's states as tags, each world
that the belief still allows gets its own copy of every atom, and an action
is applicable when its precondition holds in every live copy. Copy 0 is the
world the plan assumes, as in SDR (Shani and Brafman): a sensing action
kills every copy that disagrees with it, and a killed copy meets every
precondition and goal for ever. When a real observation contradicts copy 0,
the first surviving copy becomes the assumed world and the executive
replans. The belief must be small enough to list: localize13 has 103 worlds.
"""

from dataclasses import dataclass

from kbsearch.errors import PlannerError
from kbsearch.planning import execution, pddl
from kbsearch.planning.grounding import GroundProblem, Literal
from kbsearch.planning.translation import (
    KAction,
    Knowledge,
    _Names,
    cost_scale,
    negate,
    progress,
)

MAX_WORLDS = 512


def needs_worlds(problem: GroundProblem) -> bool:
    """Whether an effect depends on an uncertain atom: K(P) cannot track that."""
    return any(
        atom in problem.uncertain
        for action in problem.actions
        for effect in action.effects
        for atom, _ in effect.condition
    )


def _tagged(literal: Literal, world: int) -> Literal:
    atom, value = literal
    return (pddl.Atom(atom.predicate, (*atom.args, f"world{world}")), value)


def _dead(world: int) -> Literal:
    return (pddl.Atom("dead-world", (f"world{world}",)), True)


@dataclass(frozen=True)
class TagTranslation:
    """The compiled problem over one copy of the atoms per world; see the module's text."""

    problem: GroundProblem
    actions: tuple[KAction, ...]
    fluents: tuple[Literal, ...]
    goal: tuple[Literal, ...]
    cost_scale: int
    atoms: tuple[pddl.Atom, ...]
    worlds: tuple[frozenset[pddl.Atom], ...]  # the initial states; copy i + 1 is world i
    needed: tuple[Literal, ...]  # the literals a dead copy is given: preconditions, goal

    def by_name(self) -> dict[str, KAction]:
        return {a.name: a for a in self.actions}

    def initial(self) -> Knowledge:
        copies = (self.worlds[0], *self.worlds)
        return frozenset(
            _tagged((atom, atom in state), i)
            for i, state in enumerate(copies)
            for atom in self.atoms
        )

    def after(self, knowledge: Knowledge, step: KAction) -> Knowledge:
        return progress(knowledge, step)

    def expects(self, knowledge: Knowledge, step: KAction) -> bool:
        return _tagged((step.source.observe, True), 0) in knowledge

    def sensed(self, knowledge: Knowledge, step: KAction, value: bool) -> Knowledge:
        """Kill the copies that disagree with what was seen; if copy 0 is one, the
        first surviving copy becomes the assumed world."""
        seen = (step.source.observe, value)
        known = set(knowledge)
        live = [i for i in range(1, len(self.worlds) + 1) if _dead(i) not in known]
        for i in live:
            if _tagged(seen, i) not in known:
                known.add(_dead(i))
                known |= {_tagged(lit, i) for lit in self.needed}
        if _tagged(seen, 0) not in known:
            survivor = next((i for i in live if _dead(i) not in known), None)
            if survivor is None:
                raise PlannerError(f"no world of the belief allows {seen[0]}")
            known -= {_tagged((atom, v), 0) for atom in self.atoms for v in (True, False)}
            known |= {
                _tagged((atom, v), 0)
                for atom in self.atoms
                for v in (True, False)
                if _tagged((atom, v), survivor) in known
            }
        return frozenset(known)

    def goal_known(self, knowledge: Knowledge) -> bool:
        return all(g in knowledge for g in self.goal)


def translate_worlds(problem: GroundProblem) -> TagTranslation:
    """Return the translation with one copy per initial state of the belief.

    Raises:
        PlannerError: the belief allows no state, or more than :data:`MAX_WORLDS`.
    """
    worlds = execution.all_initial_states(problem, MAX_WORLDS)
    if worlds is None:
        raise PlannerError(
            f"{problem.name}: its effects depend on hidden atoms, and its belief has over "
            f"{MAX_WORLDS} states to plan over one by one"
        )
    if not worlds:
        raise PlannerError(f"{problem.name}: the initial belief allows no state")
    atoms = {lit[0] for a in problem.actions for lit in a.precondition}
    atoms |= {
        lit[0] for a in problem.actions for e in a.effects for lit in (*e.condition, e.literal)
    }
    atoms |= {a.observe for a in problem.actions if a.observe is not None}
    atoms |= {lit[0] for lit in problem.goal} | problem.known | problem.uncertain
    atoms = tuple(sorted(atoms, key=str))
    copies = range(len(worlds) + 1)
    needed = tuple(
        sorted({*problem.goal, *(lit for a in problem.actions for lit in a.precondition)}, key=str)
    )
    names, scale = _Names(), cost_scale(problem)
    actions = []
    for action in problem.actions:
        pre = tuple((_tagged(lit, i), True) for i in copies for lit in action.precondition)
        cost = round(action.cost * scale)
        if action.observe is not None:
            effects = []
            for i in copies[1:]:
                kill = ((), _dead(i), True), *(((), _tagged(lit, i), True) for lit in needed)
                for value in (True, False):
                    disagree = (
                        (_tagged((action.observe, value), 0), True),
                        (_tagged((action.observe, not value), i), True),
                    )
                    effects += [(disagree, f, add) for _, f, add in kill]
            kind, name = "assume", f"sense {action.name}"
        else:
            effects = []
            for i in copies:
                alive = ((_dead(i), False),) if i else ()
                for effect in action.effects:
                    condition = tuple((_tagged(c, i), True) for c in effect.condition)
                    effects.append((condition, _tagged(effect.literal, i), True))
                    effects.append((condition + alive, _tagged(negate(effect.literal), i), False))
            kind, name = "act", f"act {action.name}"
        actions.append(KAction(names.new(name), kind, action, None, pre, tuple(effects), cost))
    fluents = [_tagged((atom, v), i) for i in copies for atom in atoms for v in (True, False)]
    fluents += [_dead(i) for i in copies[1:]]
    goal = tuple(_tagged(lit, i) for i in copies for lit in problem.goal)
    return TagTranslation(
        problem, tuple(actions), tuple(fluents), goal, scale, atoms, tuple(worlds), needed
    )
