"""The compiled task in Fast Downward's own input format (SAS+, version 3).

The K(P) translation is already ground, so Fast Downward's Python
translator has nothing left to do but parse it again: on doors9 it took
0.29 s of a 0.30 s call, and the search 0.01 s. Writing the task straight
in the search's format skips it. Every knowledge fluent is a binary
variable: value 0 is ``Atom f``, value 1 is ``NegatedAtom f``.

What the translator did that matters is done here, for each initial state:
operators and effects that cannot fire from it (relaxed reachability),
goals that hold and cannot be undone, and effects that cannot help reach
the rest of the goal (backward relevance) are left out. Without that, h_FF
lost itself in one state of colorballs-05-4: a ball already trashed kept
every action on it relevant, and no plan came in 60 s, where the
translator's task of 198 operators, not 492, took 3 ms.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.contingent.translation import Knowledge, fluent_name


def _fact_text(fact: int) -> str:
    return f"{fact // 2} {fact % 2}"


@dataclass(frozen=True)
class _Operator:
    name: str
    prevail: tuple[int, ...]  # facts: 2 * variable + value (0 true, 1 false)
    effects: tuple[tuple[tuple[int, ...], int], ...]  # (condition facts, fact set)
    cost: int

    def opening(self) -> str:
        return "\n".join(
            ["begin_operator", self.name, str(len(self.prevail)), *map(_fact_text, self.prevail)]
        )

    def effect_lines(self) -> tuple[str, ...]:
        return tuple(
            " ".join([str(len(condition)), *map(_fact_text, condition), f"{f // 2} -1 {f % 2}"])
            for condition, f in self.effects
        )


class SasTask:
    """The SAS text of a compiled task, for any initial state of it."""

    def __init__(self, task):
        self.fluents = task.fluents
        index = {f: i for i, f in enumerate(self.fluents)}

        def fact(fluent, holds: bool) -> int:
            return 2 * index[fluent] + (0 if holds else 1)

        head = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric"]
        head.append(str(len(self.fluents)))
        for i, f in enumerate(self.fluents):
            name = fluent_name(f)
            head += ["begin_variable", f"var{i}", "-1", "2"]
            head += [f"Atom {name}()", f"NegatedAtom {name}()", "end_variable"]
        head.append("0")  # mutex groups
        self.head = "\n".join(head) + "\n"
        self.goal = tuple(sorted({fact(g, True) for g in task.goal}))
        operators = []
        for a in task.actions:
            # Effects fire on the state before the action, in order: deletes
            # first, so that an add wins over a delete, as in PDDL.
            effects = tuple(
                (tuple(fact(c, want) for c, want in cond), fact(f, add))
                for cond, f, add in sorted(a.effects, key=lambda e: e[2])
            )
            prevail = tuple(sorted({fact(f, want) for f, want in a.precondition}))
            operators.append(_Operator(a.name, prevail, effects, a.cost))
        self.operators = tuple(operators)
        self.index = _Index(self.operators, len(self.fluents))
        self.texts = [
            (op.opening(), op.effect_lines(), f"{op.cost}\nend_operator") for op in operators
        ]

    def text(self, knowledge: Knowledge) -> str:
        """Return the task starting from ``knowledge``, pruned for that start."""
        state = [0 if f in knowledge else 1 for f in self.fluents]
        index = self.index
        holds = bytearray(2 * len(state))  # fact -> whether the start has it
        for var, value in enumerate(state):
            holds[2 * var + value] = 1
        fired = index.reachable(holds)
        new = np.frombuffer(fired, np.uint8).astype(bool) & ~np.frombuffer(holds, bool)[index.facts]
        changing = set(index.variable[new].tolist())
        goal = [g for g in self.goal if g // 2 in changing or not holds[g]]
        kept = index.relevant(goal, fired, changing)
        body = ["begin_state", *map(str, state), "end_state", "begin_goal", str(len(goal))]
        body += [*map(_fact_text, goal), "end_goal", str(len(kept))]
        for i, effects in kept:
            opening, lines, closing = self.texts[i]
            body += [opening, str(len(effects)), *(lines[j] for j in effects), closing]
        body.append("0")  # axioms
        return self.head + "\n".join(body) + "\n"


class _Index:
    """The operators' effects numbered in one row, and who waits on which fact and who
    sets which variable: for pruning in linear time.

    Effect ``e`` is effect ``e - first[i]`` of operator ``owner[e]``, where
    ``first[i]`` is the number of the first effect of operator ``i``.
    """

    def __init__(self, operators, variables: int):
        self.operators, self.variables = operators, variables
        self.first, self.owner, self.fact, self.conditions = [], [], [], []
        self.prevails: list[int] = []  # operator -> how many facts its precondition has
        self.needs: list[tuple[int, ...]] = []  # effect -> the variables it needs set
        self.prevail: dict[int, list[int]] = {}  # fact -> operators it is a precondition of
        self.condition: dict[int, list[int]] = {}  # fact -> effects it conditions
        self.setting: dict[int, list[int]] = {}  # variable -> effects that set it
        for i, op in enumerate(operators):
            self.first.append(len(self.owner))
            prevail = set(op.prevail)
            self.prevails.append(len(prevail))
            for p in prevail:
                self.prevail.setdefault(p, []).append(i)
            for condition, f in op.effects:
                e = len(self.owner)
                self.owner.append(i)
                self.fact.append(f)
                self.conditions.append(len(set(condition)))
                self.needs.append(tuple({c // 2 for c in (*condition, *op.prevail)}))
                for c in set(condition):
                    self.condition.setdefault(c, []).append(e)
                self.setting.setdefault(f // 2, []).append(e)
        self.first.append(len(self.owner))
        self.facts = np.array(self.fact, dtype=np.int64)  # the list, for numpy's masks
        self.variable = self.facts // 2

    def reachable(self, holds: bytearray) -> bytearray:
        """Relaxed reachability from the facts that ``holds``: which effects can fire
        (their operator's precondition and their own condition can hold)."""
        first, fact = self.first, self.fact
        waiting_op, waiting_effect = self.prevails[:], self.conditions[:]
        opened, fired = bytearray(len(self.prevails)), bytearray(len(fact))
        reached = bytearray(len(holds))
        queue = [f for f in range(len(holds)) if holds[f]]

        def open_operator(i: int) -> None:
            opened[i] = 1
            for e in range(first[i], first[i + 1]):
                if waiting_effect[e] == 0:
                    fired[e] = 1
                    queue.append(fact[e])

        for i, count in enumerate(waiting_op):
            if count == 0:
                open_operator(i)
        while queue:
            f = queue.pop()
            if reached[f]:
                continue
            reached[f] = 1
            for i in self.prevail.get(f, ()):
                waiting_op[i] -= 1
                if waiting_op[i] == 0:
                    open_operator(i)
            for e in self.condition.get(f, ()):
                waiting_effect[e] -= 1
                if waiting_effect[e] == 0 and opened[self.owner[e]]:
                    fired[e] = 1
                    queue.append(fact[e])
        return fired

    def relevant(self, goal, fired: bytearray, changing: set[int]) -> list:
        """The operators with effects that can fire on variables that bear on the goal,
        each with those effects (by position), in order.

        A variable no effect can change keeps its value: a goal it meets needs
        nothing, and a condition on it needs nothing either.
        """
        relevant, queue = set(), [g // 2 for g in goal]
        while queue:
            var = queue.pop()
            if var in relevant:
                continue
            relevant.add(var)
            for e in self.setting.get(var, ()):
                if fired[e]:
                    queue += [v for v in self.needs[e] if v in changing]
        bears = np.zeros(self.variables, bool)
        bears[list(relevant)] = True
        kept: list[tuple[int, list[int]]] = []
        live = np.frombuffer(fired, np.uint8).astype(bool) & bears[self.variable]
        for e in np.flatnonzero(live).tolist():
            i = self.owner[e]
            if not kept or kept[-1][0] != i:
                kept.append((i, []))
            kept[-1][1].append(e - self.first[i])
        return kept
