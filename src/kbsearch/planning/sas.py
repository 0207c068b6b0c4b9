"""The compiled task in Fast Downward's own input format (SAS+, version 3).

The K(P) translation is already ground, so Fast Downward's Python
translator has nothing left to do but parse it again: on doors9 it took
0.29 s of a 0.30 s call, and the search 0.01 s. Writing the task straight
in the search's format skips it. Every knowledge fluent is a binary
variable: value 0 is ``Atom f``, value 1 is ``NegatedAtom f``.

Only the initial state differs between the calls on one translation, so
the variables, the goal and the operators are written once.
"""

from kbsearch.planning.translation import Knowledge, fluent_name


class SasTask:
    """The SAS text of a translation, for any knowledge state."""

    def __init__(self, translation):
        self.fluents = translation.fluents
        index = {f: i for i, f in enumerate(self.fluents)}

        def fact(fluent, holds: bool) -> str:
            return f"{index[fluent]} {0 if holds else 1}"

        head = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric"]
        head.append(str(len(self.fluents)))
        for i, f in enumerate(self.fluents):
            name = fluent_name(f)
            head += ["begin_variable", f"var{i}", "-1", "2"]
            head += [f"Atom {name}()", f"NegatedAtom {name}()", "end_variable"]
        head.append("0")  # mutex groups
        self.head = "\n".join(head) + "\n"
        goal = sorted({fact(g, True) for g in translation.goal})
        body = ["begin_goal", str(len(goal)), *goal, "end_goal", str(len(translation.actions))]
        for a in translation.actions:
            prevail = sorted({fact(f, want) for f, want in a.precondition})
            # Effects fire on the state before the action, in order: deletes
            # first, so that an add wins over a delete, as in PDDL.
            effects = []
            for cond, f, add in sorted(a.effects, key=lambda e: e[2]):
                conditions = [fact(c, want) for c, want in cond]
                effects.append(" ".join([str(len(conditions)), *conditions, str(index[f]), "-1"]))
                effects[-1] += f" {0 if add else 1}"
            body += ["begin_operator", a.name, str(len(prevail)), *prevail]
            body += [str(len(effects)), *effects, str(a.cost), "end_operator"]
        body.append("0")  # axioms
        self.tail = "\n".join(body) + "\n"

    def text(self, knowledge: Knowledge) -> str:
        """Return the whole task, starting from ``knowledge``."""
        state = "\n".join("0" if f in knowledge else "1" for f in self.fluents)
        return f"{self.head}begin_state\n{state}\nend_state\n{self.tail}"
