"""Tours of the inspection points, and search plans whose tails take the cheapest one.

FF's search weighs no costs, so the order in which a plan visits the points
after its last observation is seldom the cheapest. There the scenes still
possible are known, and so are the edges open in all of them: the cheapest
tour through the points left is found by trying every order over shortest
paths (a round has five points, so 120 orders at most). Points that see a
target face whole go first: the mission ends as soon as the target is
located, so what may settle it is worth more than a shorter tour. Where the
problem gives each point its chance of locating the target, the tour is
the one whose expected time to locate it is least instead. The tail of the
plan is replaced by that tour; what comes before the last observation is
kept as the planner made it.
"""

import itertools
import math
from dataclasses import dataclass

from kbsearch.contingent.plantree import PlanNode, PlanTree
from kbsearch.search.actions import Locate, Navigate, ObserveFace, SenseViewCone, action_named
from kbsearch.search.problem import SearchProblem

EXACT_ORDERS_UP_TO = 7  # points; past this, the tour is the nearest point next


@dataclass(frozen=True)
class Tour:
    seconds: float
    legs: tuple[tuple[int, tuple[tuple[str, int, int], ...]], ...]  # (point, its moves)

    def steps(self) -> list[str]:
        """The tour as ground actions of the object-search domain."""
        out = []
        for point, moves in self.legs:
            out += [Navigate(e, a, b).name for e, a, b in moves]
            out.append(SenseViewCone(point).name)
        return out


def shortest_tour(
    problem: SearchProblem, start: int, points, scenes: frozenset[int], first=()
) -> Tour | None:
    """The cheapest tour from waypoint ``start`` through ``points``, over the edges open in
    every one of ``scenes``, that visits the points in ``first`` before the others; None
    when some point cannot be reached that way."""
    n = len(problem.waypoints)
    dist = [[math.inf] * n for _ in range(n)]
    hop: list[list[tuple[str, int] | None]] = [[None] * n for _ in range(n)]
    for i in range(n):
        dist[i][i] = 0.0
    for e in problem.edges:
        if scenes <= e.open_in:
            for a, b in (e.ends, e.ends[::-1]):
                if e.seconds_from(a) < dist[a][b]:
                    dist[a][b], hop[a][b] = e.seconds_from(a), (e.name, b)
    for k in range(n):  # Floyd-Warshall, keeping the first move of each shortest path
        for i in range(n):
            for j in range(n):
                if dist[i][k] + dist[k][j] < dist[i][j]:
                    dist[i][j] = dist[i][k] + dist[k][j]
                    hop[i][j] = hop[i][k]
    points = list(points)
    if any(math.isinf(dist[start][p]) for p in points):
        return None
    if not points:
        return Tour(0.0, ())
    early = [p for p in points if p in first]
    late = [p for p in points if p not in first]
    if len(points) <= EXACT_ORDERS_UP_TO:
        orders = (
            a + b for a in itertools.permutations(early) for b in itertools.permutations(late)
        )
    else:
        head = _nearest_first(dist, start, early)
        orders = [head + _nearest_first(dist, head[-1] if head else start, late)]
    chances = problem.chances

    def cost(order) -> float:
        """The tour's length; with chances, the expected time to locate the target: each
        leg counts as often as the target is still to be found when it is driven."""
        legs = [dist[a][b] for a, b in zip((start, *order), order, strict=False)]
        if not chances:
            return sum(legs)
        left, total = 1.0, 0.0
        for leg, p in zip(legs, order, strict=True):
            total += left * leg
            left = max(0.0, left - chances[p])
        return total + 1e-9 * sum(legs)  # among equals, the shorter

    _, stops = min((cost(o), o) for o in orders)
    seconds = sum(dist[a][b] for a, b in zip((start, *stops), stops, strict=False))
    legs, here = [], start
    for p in stops:
        moves = []
        while here != p:
            edge, there = hop[here][p]
            moves.append((edge, here, there))
            here = there
        legs.append((p, tuple(moves)))
    return Tour(seconds, tuple(legs))


class _Nodes:
    """The nodes of a plan being built, numbered as they are made."""

    def __init__(self) -> None:
        self.nodes: dict[int, PlanNode] = {}

    def new(self, kind: str, **fields) -> int:
        node = PlanNode(len(self.nodes), kind, **fields)
        self.nodes[node.id] = node
        return node.id

    def chain(self, actions: list[str], then: int) -> int:
        """Act nodes that do ``actions`` in turn and go on to node ``then``: the first."""
        for name in reversed(actions):
            then = self.new("act", action=name, next=then)
        return then


def fixed_tour(problem: SearchProblem) -> Tour | None:
    """The best fixed order: the cheapest tour from the robot through every inspection
    point kept, over the edges open in every scene, the problem's ``first`` points
    first; None where there is no such tour (only observing can reach every point)."""
    everywhere = frozenset(range(problem.scenes))
    return shortest_tour(problem, 0, problem.goal_points(), everywhere, problem.first)


def fixed_order_plan(problem: SearchProblem) -> PlanTree | None:
    """The best fixed order as a plan with no observation; None where there is none."""
    tour = fixed_tour(problem)
    if tour is None:
        return None
    plan = _Nodes()
    return PlanTree(plan.chain(tour.steps(), plan.new("goal")), plan.nodes)


def looking_tour_plan(problem: SearchProblem) -> PlanTree:
    """The best tour with a look at each face token it passes.

    Where the target's place may be told, each token seen from a waypoint the tour
    reaches, that splits the scenes still possible, is observed there; a branch whose
    looks tell the place locates the target and ends, and the others tour the points
    left over the edges open in their own scenes. Looking costs no travel, and each
    step follows the best tour of its branch's scenes, so where those tours are exact
    (:data:`EXACT_ORDERS_UP_TO`) its travel is not above the best fixed order's in any
    scene."""
    looks: dict[int, list] = {}
    for t in problem.tokens if problem.locates() else ():
        looks.setdefault(t.waypoint, []).append(t)
    plan = _Nodes()
    new = plan.new

    def told(scenes: frozenset[int]) -> int | None:
        return next((j for j, c in enumerate(problem.candidates) if scenes <= c), None)

    def after_look(at: int, left: frozenset[int], scenes: frozenset[int], looked) -> int:
        place = told(scenes)
        if place is not None:
            return new("act", action=Locate(place).name, next=new("goal"))
        return plan_from(at, left, scenes, looked)

    def plan_from(at: int, left: frozenset[int], scenes: frozenset[int], looked) -> int:
        for t in looks.get(at, ()):
            yes, no = scenes & t.seen_in, scenes - t.seen_in
            if t.name not in looked and yes and no:
                looked = looked | {t.name}
                return new(
                    "observe",
                    action=ObserveFace(t.name, at).name,
                    atom=f"seen {t.name}",
                    if_true=after_look(at, left, yes, looked),
                    if_false=after_look(at, left, no, looked),
                )
        if not left:
            return new("goal")
        tour = shortest_tour(problem, at, sorted(left), scenes, problem.first)
        if tour is None:
            return new("replan", reason="no way to the points left in these scenes")
        point, moves = tour.legs[0]
        then = plan_from(point, left - {point}, scenes, looked)
        steps = [Navigate(edge, a, b).name for edge, a, b in moves] + [SenseViewCone(point).name]
        return plan.chain(steps, then)

    everywhere = frozenset(range(problem.scenes))
    root = plan_from(0, frozenset(problem.goal_points()), everywhere, frozenset())
    return PlanTree(root, plan.nodes)


def _nearest_first(dist, start: int, points: list[int]) -> tuple[int, ...]:
    order, here, left = [], start, set(points)
    while left:
        here = min(left, key=lambda p: (dist[here][p], p))
        order.append(here)
        left.remove(here)
    return tuple(order)


def shorten_tails(tree: PlanTree, problem: SearchProblem) -> PlanTree:
    """The plan with each tail after its last observation replaced by the cheapest tour
    through the points left, the problem's ``first`` points first. Shared sub-plans are
    unfolded, since each branch knows its own scenes."""
    tokens = {t.name: t for t in problem.tokens}
    goal_points = set(problem.goal_points())
    plan = _Nodes()
    new = plan.new

    def tail(node_id: int) -> bool:
        """Whether only act nodes lie between here and a goal leaf, and none locates the
        target (a branch that knows the target's place has no points left to visit)."""
        node = tree.nodes[node_id]
        while node.kind == "act":
            if isinstance(action_named(node.action), Locate):
                return False
            node = tree.nodes[node.next]
        return node.kind == "goal"

    def walk(node_id: int, at: int, sensed: frozenset[int], scenes: frozenset[int]) -> int:
        node = tree.nodes[node_id]
        if node.kind == "goal":
            return new("goal")
        if node.kind == "replan":
            return new("replan", reason=node.reason)
        if node.kind == "observe":
            token = tokens[action_named(node.action).token]
            yes = walk(node.if_true, at, sensed, scenes & token.seen_in)
            no = walk(node.if_false, at, sensed, scenes - token.seen_in)
            return new("observe", action=node.action, atom=node.atom, if_true=yes, if_false=no)
        if tail(node_id):
            tour = shortest_tour(problem, at, sorted(goal_points - sensed), scenes, problem.first)
            if tour is not None:
                return plan.chain(tour.steps(), new("goal"))
        action = action_named(node.action)
        if isinstance(action, Navigate):
            at = action.end
        elif isinstance(action, SenseViewCone):
            sensed |= {action.waypoint}
        return new("act", action=node.action, next=walk(node.next, at, sensed, scenes))

    root = walk(tree.root, 0, frozenset(), frozenset(range(problem.scenes)))
    return PlanTree(root, plan.nodes, tree.planner_calls, tree.planner_s)
