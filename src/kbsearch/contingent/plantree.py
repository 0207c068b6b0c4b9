"""Offline contingent plans: the whole branching plan, validated, as JSON and Graphviz DOT.

The plan is a graph of nodes. An ``act`` node does one action and goes on;
an ``observe`` node senses an atom and branches on the outcome; a ``goal``
leaf is reached when the goal is known to hold; a ``replan`` leaf marks a
branch that could not be solved (or a budget that ran out), where an
executive must plan again. Each branch is solved from its own knowledge
state, and branches that reach the same knowledge share one sub-plan.
"""

import json
from dataclasses import asdict, dataclass, field

from kbsearch.contingent import execution
from kbsearch.contingent.online import Replanner
from kbsearch.contingent.translation import Knowledge, Translation
from kbsearch.errors import PlannerError, PlannerMissing


@dataclass
class PlanNode:
    id: int
    kind: str  # "act", "observe", "goal" or "replan"
    action: str = ""  # the ground action ("move p1-1 p2-1"), for act and observe
    atom: str = ""  # the sensed atom, for observe
    next: int | None = None  # act: the node that follows
    if_true: int | None = None  # observe: the branch when the atom holds
    if_false: int | None = None
    reason: str = ""  # replan: why
    disjunct: int = 0  # act and observe: which ground action of the name (GroundAction.disjunct)


@dataclass
class PlanTree:
    root: int
    nodes: dict[int, PlanNode] = field(default_factory=dict)
    planner_calls: int = 0
    planner_s: float = 0.0

    def count(self, kind: str) -> int:
        return sum(1 for n in self.nodes.values() if n.kind == kind)

    def to_json(self) -> str:
        return json.dumps(
            {
                "root": self.root,
                "planner_calls": self.planner_calls,
                "nodes": [asdict(n) for n in self.nodes.values()],
            },
            indent=1,
        )

    def to_dot(self) -> str:
        lines = ["digraph plan {", "  node [fontname=Helvetica, fontsize=10];"]
        shapes = {"act": "box", "observe": "diamond", "goal": "doublecircle", "replan": "octagon"}
        for n in self.nodes.values():
            label = {
                "act": n.action,
                "observe": f"{n.action}\\n{n.atom}?",
                "goal": "goal",
                "replan": f"replan\\n{n.reason[:40]}",
            }[n.kind].replace('"', "'")
            lines.append(f'  n{n.id} [shape={shapes[n.kind]}, label="{label}"];')
            if n.next is not None:
                lines.append(f"  n{n.id} -> n{n.next};")
            if n.if_true is not None:
                lines.append(f'  n{n.id} -> n{n.if_true} [label="yes"];')
            if n.if_false is not None:
                lines.append(f'  n{n.id} -> n{n.if_false} [label="no"];')
        lines.append("}")
        return "\n".join(lines) + "\n"


class _Builder:
    def __init__(self, translation: Translation, planner, max_calls: int, max_nodes: int):
        self.t = translation
        self.replanner = Replanner(translation, planner)
        self.max_calls, self.max_nodes = max_calls, max_nodes
        self.nodes: dict[int, PlanNode] = {}
        self.solved: dict[Knowledge, int] = {}
        self.open: set[tuple] = set()  # (knowledge, task) of the plans being followed
        self.goal = self.new("goal").id

    def new(self, kind: str, **fields) -> PlanNode:
        node = PlanNode(len(self.nodes), kind, **fields)
        self.nodes[node.id] = node
        return node

    def solve(self, knowledge: Knowledge) -> int:
        if self.t.goal_known(knowledge):
            return self.goal
        if knowledge in self.solved:
            return self.solved[knowledge]
        task = self.t.plan_key(knowledge)  # a failed plan may change the task
        if (knowledge, task) in self.open:
            return self.new("replan", reason="the plan returns to a state it started from").id
        if self.replanner.calls >= self.max_calls or len(self.nodes) >= self.max_nodes:
            return self.new("replan", reason="planner call or node budget spent").id
        try:
            plan = self.replanner.plan(knowledge)
        except PlannerMissing:
            raise
        except PlannerError as error:
            return self.new("replan", reason=str(error)).id
        self.open.add((knowledge, task))
        root = self.follow(knowledge, plan)
        self.open.discard((knowledge, task))
        self.solved[knowledge] = root
        return root

    def follow(self, knowledge: Knowledge, plan) -> int:
        """Turn the rest of a plan into nodes; return the first one."""
        first, last = None, None

        def link(node_id: int) -> int:
            nonlocal first
            if last is None:
                first = node_id
            else:
                self.nodes[last].next = node_id
            return first

        for i, step in enumerate(plan):
            if not self.t.applicable(knowledge, step):
                return link(self.solve(knowledge))
            if step.kind in ("infer", "goal"):
                knowledge = self.t.after(knowledge, step)
            elif step.kind == "act":
                node = self.new("act", action=step.source.name, disjunct=step.source.disjunct)
                link(node.id)
                last = node.id
                knowledge = self.t.after(knowledge, step)
            else:
                atom = step.source.observe
                node = self.new(
                    "observe",
                    action=step.source.name,
                    atom=str(atom),
                    disjunct=step.source.disjunct,
                )
                link(node.id)
                expected = self.t.expects(knowledge, step)
                assumed = self.t.sensed(knowledge, step, expected)
                other = self.t.sensed(knowledge, step, not expected)
                rest = self.follow(assumed, plan[i + 1 :])
                alternative = self.solve(other)
                node.if_true, node.if_false = (
                    (rest, alternative) if expected else (alternative, rest)
                )
                return first
            if self.t.goal_known(knowledge):
                break
        return link(self.solve(knowledge))


def build_plan_tree(
    translation: Translation, planner, max_calls: int = 500, max_nodes: int = 20000
) -> PlanTree:
    """Build the branching plan from the initial belief."""
    builder = _Builder(translation, planner, max_calls, max_nodes)
    root = builder.solve(translation.initial())
    return PlanTree(root, builder.nodes, builder.replanner.calls, builder.replanner.seconds)


@dataclass(frozen=True)
class Validation:
    states: int
    failures: tuple[str, ...]  # one line per initial state where the plan fails

    @property
    def valid(self) -> bool:
        return not self.failures


def validate(tree: PlanTree, translation: Translation, states) -> Validation:
    """Run the plan in each full initial state; report where it fails."""
    problem = translation.problem
    index = {a.key: a for a in problem.actions}
    failures = []
    for number, state in enumerate(states):
        node = tree.nodes[tree.root]
        for _ in range(100000):
            if node.kind == "goal":
                if not execution.goal_holds(problem, state):
                    failures.append(f"state {number}: goal leaf reached, goal does not hold")
                break
            if node.kind == "replan":
                failures.append(f"state {number}: reached a replan leaf ({node.reason})")
                break
            action = index[node.action, node.disjunct]
            if node.kind == "act":
                if not execution.applicable(state, action):
                    failures.append(f"state {number}: {action.name} is not applicable")
                    break
                state = execution.apply(state, action)
                node = tree.nodes[node.next]
            else:
                node = tree.nodes[node.if_true if action.observe in state else node.if_false]
        else:
            failures.append(f"state {number}: the plan does not end")
    return Validation(len(states), tuple(failures))


@dataclass(frozen=True)
class TreeRun:
    """What running a plan tree in an environment did."""

    reached: str  # "goal", "replan" (a leaf marked for replanning), "failed" or "stopped"
    steps: int
    trace: tuple[str, ...]
    reason: str = ""


def run_tree(tree: PlanTree, translation: Translation, environment) -> TreeRun:
    """Carry out the plan in ``environment``, taking at each OBSERVE node the branch that
    the observation selects, until a leaf, a failed action, or the environment stops it.

    Args:
        environment: a :class:`kbsearch.contingent.execution.Environment`.
    """
    index = {a.key: a for a in translation.problem.actions}
    node, trace = tree.nodes[tree.root], []
    while True:
        if node.kind == "goal":
            return TreeRun("goal", len(trace), tuple(trace))
        if node.kind == "replan":
            return TreeRun("replan", len(trace), tuple(trace), node.reason)
        if environment.finished():
            return TreeRun("stopped", len(trace), tuple(trace))
        action = index[node.action, node.disjunct]
        if node.kind == "act":
            if not environment.act(action):
                trace.append(f"{action.name} -> failed")
                return TreeRun("failed", len(trace), tuple(trace), f"{action.name} failed")
            trace.append(action.name)
            node = tree.nodes[node.next]
        else:
            seen = environment.observe(action)
            trace.append(f"{action.name} -> {'yes' if seen else 'no'}")
            node = tree.nodes[node.if_true if seen else node.if_false]
