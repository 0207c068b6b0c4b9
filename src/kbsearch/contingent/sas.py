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
        self.index = _Index(self.operators)
        self.texts = [
            (op.opening(), op.effect_lines(), f"{op.cost}\nend_operator") for op in operators
        ]

    def text(self, knowledge: Knowledge) -> str:
        """Return the task starting from ``knowledge``, pruned for that start."""
        state = [0 if f in knowledge else 1 for f in self.fluents]
        init = {2 * i + v for i, v in enumerate(state)}
        fired = _reachable(self.operators, self.index, init)
        changing = {
            f // 2
            for i, effects in fired.items()
            for j in effects
            if (f := self.operators[i].effects[j][1]) not in init
        }
        goal = [g for g in self.goal if g // 2 in changing or g not in init]
        kept = _relevant(self.operators, self.index, goal, fired, changing)
        body = ["begin_state", *map(str, state), "end_state", "begin_goal", str(len(goal))]
        body += [*map(_fact_text, goal), "end_goal", str(len(kept))]
        for i, effects in kept:
            opening, lines, closing = self.texts[i]
            body += [opening, str(len(effects)), *(lines[j] for j in effects), closing]
        body.append("0")  # axioms
        return self.head + "\n".join(body) + "\n"


class _Index:
    """Who waits on which fact, and who sets which variable: for linear-time pruning."""

    def __init__(self, operators):
        self.prevail: dict[int, list[int]] = {}  # fact -> operators it is a precondition of
        self.condition: dict[int, list[tuple[int, int]]] = {}  # fact -> effects it conditions
        self.setting: dict[int, list[tuple[int, int]]] = {}  # variable -> effects that set it
        for i, op in enumerate(operators):
            for p in op.prevail:
                self.prevail.setdefault(p, []).append(i)
            for j, (condition, f) in enumerate(op.effects):
                for c in condition:
                    self.condition.setdefault(c, []).append((i, j))
                self.setting.setdefault(f // 2, []).append((i, j))


def _reachable(operators, index: _Index, init: set[int]) -> dict[int, list[int]]:
    """Relaxed reachability from ``init``: each operator that can fire, with the effects
    (by position) whose conditions can hold."""
    waiting_op = [len(op.prevail) for op in operators]
    waiting_effect = {
        (i, j): len(set(condition))
        for i, op in enumerate(operators)
        for j, (condition, _) in enumerate(op.effects)
    }
    reached: set[int] = set()
    fired: dict[int, list[int]] = {}
    queue = list(init)

    def fire(i: int, j: int) -> None:
        fired[i].append(j)
        queue.append(operators[i].effects[j][1])

    def open_operator(i: int) -> None:
        fired[i] = []
        for j in range(len(operators[i].effects)):
            if waiting_effect[i, j] == 0:
                fire(i, j)

    for i, count in enumerate(waiting_op):
        if count == 0:
            open_operator(i)
    while queue:
        f = queue.pop()
        if f in reached:
            continue
        reached.add(f)
        for i in index.prevail.get(f, ()):
            waiting_op[i] -= 1
            if waiting_op[i] == 0:
                open_operator(i)
        for i, j in index.condition.get(f, ()):
            waiting_effect[i, j] -= 1
            if waiting_effect[i, j] == 0 and i in fired:
                fire(i, j)
    return fired


def _relevant(operators, index: _Index, goal, fired, changing: set[int]) -> list:
    """The fired operators, each with its effects (by position) on variables that
    bear on the goal.

    A variable no effect can change keeps its value: a goal it meets needs
    nothing, and a condition on it needs nothing either.
    """
    live = {(i, j) for i, effects in fired.items() for j in effects}
    relevant, queue = set(), [g // 2 for g in goal]
    while queue:
        var = queue.pop()
        if var in relevant:
            continue
        relevant.add(var)
        for i, j in index.setting.get(var, ()):
            if (i, j) in live:
                op = operators[i]
                queue += [c // 2 for c in (*op.effects[j][0], *op.prevail) if c // 2 in changing]
    kept = []
    for i in sorted(fired):
        op = operators[i]
        effects = [j for j in sorted(fired[i]) if op.effects[j][1] // 2 in relevant]
        if effects:
            kept.append((i, effects))
    return kept
