"""Tours of the inspection points, and plans whose tails take the cheapest one."""

from dataclasses import replace

import numpy as np

from kbsearch.contingent.plantree import PlanNode, PlanTree, validate
from kbsearch.geometry import Pose2D
from kbsearch.search.cost import plan_cost, scene_state
from kbsearch.search.problem import Edge, SearchProblem, Token
from kbsearch.search.round import compile_problem, search_domain
from kbsearch.search.tours import shorten_tails, shortest_tour

TWO_PLACES = (frozenset({0}), frozenset({1}))


def _line_problem(scenes: int = 1, tokens=()) -> SearchProblem:
    """Four waypoints on a line, 1 s apart, each pair joined directly."""
    waypoints = tuple(Pose2D(float(x), 0.0, 0.0) for x in range(4))
    everywhere = frozenset(range(scenes))
    edges, n = [], 0
    for i in range(4):
        for j in range(i + 1, 4):
            edges.append(
                Edge(f"e{n}", (i, j), (waypoints[j],), float(j - i), float(j - i), everywhere)
            )
            n += 1
    return SearchProblem("line", waypoints, tuple(edges), tuple(tokens), scenes, ())


def _translation(problem, tmp_path):
    return compile_problem(problem, search_domain())


def _chain(actions: list[str]) -> PlanTree:
    nodes = {0: PlanNode(0, "goal")}
    next_id = 0
    for name in reversed(actions):
        node = PlanNode(len(nodes), "act", action=name, next=next_id)
        nodes[node.id] = node
        next_id = node.id
    return PlanTree(next_id, nodes)


def _edge(problem, a, b) -> str:
    return next(e.name for e in problem.edges if set(e.ends) == {a, b})


def test_the_shortest_tour_goes_along_the_line_after_the_telling_points():
    problem = _line_problem()
    tour = shortest_tour(problem, 0, [3, 1, 2], frozenset({0}))
    assert tour.seconds == 3.0
    assert [point for point, _ in tour.legs] == [1, 2, 3]
    telling = shortest_tour(problem, 0, [3, 1, 2], frozenset({0}), first=(3,))
    assert [point for point, _ in telling.legs] == [3, 2, 1] and telling.seconds == 5.0
    closed = SearchProblem("closed", problem.waypoints, (), (), 1, ())
    assert shortest_tour(closed, 0, [1], frozenset({0})) is None


def test_with_chances_the_tour_keeps_the_expected_time_to_locate_least():
    """Points 1, 2, 3 lie 1, 2 and 3 s out on a line. With chances 0.05, 0.05 and 0.9,
    the tour along it expects 1 + 0.95 + 0.9 = 2.85 s, the far point first (3, 2, 1)
    3 + 0.1 + 0.05 = 3.15 s: along the line. From point 2, with 0.9 at point 3 and 0.05
    at point 1, the two orders are 3 s long, and point 3 first expects 1 + 0.1 * 2 =
    1.2 s against 1 + 0.95 * 2 = 2.9 s."""
    problem = _line_problem()
    along = replace(problem, chances=(0.0, 0.05, 0.05, 0.9))
    tour = shortest_tour(along, 0, [1, 2, 3], frozenset({0}))
    assert [point for point, _ in tour.legs] == [1, 2, 3] and tour.seconds == 3.0
    away = replace(problem, chances=(0.0, 0.05, 0.0, 0.9))
    tour = shortest_tour(away, 2, [1, 3], frozenset({0}))
    assert [point for point, _ in tour.legs] == [3, 1] and tour.seconds == 3.0
    plain = shortest_tour(problem, 2, [1, 3], frozenset({0}))
    assert plain.seconds == 3.0  # by length the two orders tie


def test_a_zigzag_tail_is_replaced_by_the_cheapest_tour(tmp_path):
    problem = _line_problem()
    translation = _translation(problem, tmp_path)
    zigzag = _chain(
        [
            f"navigate {_edge(problem, 0, 3)} w0 w3",
            "sense-view-cone w3",
            f"navigate {_edge(problem, 3, 1)} w3 w1",
            "sense-view-cone w1",
            f"navigate {_edge(problem, 1, 2)} w1 w2",
            "sense-view-cone w2",
        ]
    )
    assert plan_cost(zigzag, translation, problem).expected_s == 6.0
    shorter = shorten_tails(zigzag, problem)
    cost = plan_cost(shorter, translation, problem)
    assert cost.expected_s == 3.0 == cost.fixed_order_s
    assert validate(shorter, translation, [scene_state(problem, translation, 0)]).valid


def test_each_branch_after_an_observation_tours_the_edges_of_its_own_scenes(tmp_path):
    """A short cut from w0 to w3 is open in scene 1 only; a token seen only in scene 1
    tells the scenes apart. After the observation, scene 1's branch takes the short cut,
    scene 0's goes along the line."""
    token = Token("t0", 0, "red", np.zeros(3), frozenset({1}))
    line = _line_problem(scenes=2, tokens=[token])
    direct = _edge(line, 0, 3)
    edges = tuple(
        Edge(e.name, e.ends, e.path, 0.5, 0.5, frozenset({1})) if e.name == direct else e
        for e in line.edges
    )
    problem = SearchProblem("branch", line.waypoints, edges, (token,), 2, ())
    translation = _translation(problem, tmp_path)
    # The same roundabout tail on both branches: w1, then w3, then w2.
    tail = [
        f"navigate {_edge(problem, 0, 1)} w0 w1",
        "sense-view-cone w1",
        f"navigate {_edge(problem, 1, 3)} w1 w3",
        "sense-view-cone w3",
        f"navigate {_edge(problem, 3, 2)} w3 w2",
        "sense-view-cone w2",
    ]
    yes, no = _chain(tail), _chain(tail)
    nodes = dict(yes.nodes)
    offset = len(nodes)
    for node in no.nodes.values():
        nodes[node.id + offset] = PlanNode(
            node.id + offset,
            node.kind,
            node.action,
            next=None if node.next is None else node.next + offset,
        )
    root = PlanNode(
        len(nodes), "observe", "observe-face t0 w0", "seen t0", None, yes.root, no.root + offset
    )
    nodes[root.id] = root
    tree = PlanTree(root.id, nodes)
    states = [scene_state(problem, translation, k) for k in range(2)]
    assert validate(tree, translation, states).valid
    assert plan_cost(tree, translation, problem).per_scene_s == (4.0, 4.0)
    shorter = shorten_tails(tree, problem)
    assert validate(shorter, translation, states).valid
    assert plan_cost(shorter, translation, problem).per_scene_s == (3.0, 2.5)


def test_the_knowledge_goal_branches_where_a_look_tells_the_target_and_pays(tmp_path):
    """Two scenes put the target at two places; a face seen from w1, in scene 0 only,
    tells them apart. Knowing the place is the goal, so the plan drives 1 s to w1, looks
    and ends either way: 1 s expected, against the 3 s of the tour of every point."""
    from kbsearch.contingent.planners import make_planner
    from kbsearch.search.round import plan_tree, price

    token = Token("t0", 1, "red", np.zeros(3), frozenset({0}))
    line = _line_problem(scenes=2, tokens=[token])
    problem = replace(line, candidates=TWO_PLACES)  # the target at one place in each scene
    translation = _translation(problem, tmp_path)
    planner_tree, tree = plan_tree(translation, problem, make_planner("fd"))
    plan = price(planner_tree, tree, translation, problem)
    assert tree.count("observe") == 1
    assert plan.cost.per_scene_s == (1.0, 1.0) and plan.cost.expected_s == 1.0
    assert plan.cost.fixed_order_s == 3.0
    states = [scene_state(problem, translation, k) for k in range(2)]
    assert validate(tree, translation, states).valid
    # The paper's goal, every point sensed (no candidates), leaves the look nothing to save.
    translation = _translation(line, tmp_path)
    planner_tree, tree = plan_tree(translation, line, make_planner("fd"))
    assert price(planner_tree, tree, translation, line).cost.expected_s == 3.0


def test_the_looking_tour_looks_where_it_passes_and_ends_when_the_place_is_told(tmp_path):
    """The token is seen from w2, on the way along the line: the tour senses w1 and w2,
    looks, and ends either way at 2 s, where the fixed order takes 3 s in both scenes."""
    from kbsearch.search.tours import looking_tour_plan

    token = Token("t0", 2, "red", np.zeros(3), frozenset({0}))
    line = _line_problem(scenes=2, tokens=[token])
    problem = replace(line, candidates=TWO_PLACES)  # the target at one place in each scene
    translation = _translation(problem, tmp_path)
    tree = looking_tour_plan(problem)
    assert tree.count("observe") == 1
    cost = plan_cost(tree, translation, problem)
    assert cost.per_scene_s == (2.0, 2.0) and cost.fixed_order_s == 3.0
    states = [scene_state(problem, translation, k) for k in range(2)]
    assert validate(tree, translation, states).valid
    # No place to tell (no candidates): the looking tour is the fixed order.
    tree = looking_tour_plan(line)
    assert tree.count("observe") == 0
    assert plan_cost(tree, _translation(line, tmp_path), line).per_scene_s == (3.0, 3.0)
