"""The contingent planner: translation, back ends, online and offline plans."""

import json
import os

import pytest

from conftest import run_cli
from kbsearch.contingent import execution, pddl
from kbsearch.contingent.grounding import ground
from kbsearch.contingent.online import run_online
from kbsearch.contingent.planners import FF, FastDownward, parse_ff_output
from kbsearch.contingent.plantree import build_plan_tree, validate
from kbsearch.contingent.reader import read_domain, read_problem
from kbsearch.contingent.replay import Simulator, replay_trace
from kbsearch.contingent.sas import SasTask
from kbsearch.contingent.solve import compile_problem
from kbsearch.contingent.translation import (
    initial_knowledge,
    translate,
    write_domain,
    write_problem,
)
from kbsearch.contingent.worlds import WorldsTranslation, needs_worlds
from kbsearch.errors import PlannerMissing, PlannerOutOfMemory, PlannerTimeout, PlannerUnsolvable

# Two rooms joined by a door that may be shut; the robot can look at the door.
TINY_DOMAIN = """(define (domain tiny)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (open) (adj ?a ?b - room))
  (:action look :parameters (?r - room) :precondition (at ?r) :observe (open))
  (:action go :parameters (?a ?b - room)
    :precondition (and (at ?a) (adj ?a ?b) (open))
    :effect (and (not (at ?a)) (at ?b)))
  (:action crawl :parameters (?a ?b - room)
    :precondition (and (at ?a) (adj ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 10))))
"""
TINY_PROBLEM = """(define (problem tiny-1) (:domain tiny)
  (:objects a b - room)
  (:init (at a) (adj a b) (unknown (open)))
  (:goal (at b)))
"""


def tiny(tmp_path, domain=TINY_DOMAIN, problem=TINY_PROBLEM):
    (tmp_path / "d.pddl").write_text(domain)
    (tmp_path / "p.pddl").write_text(problem)
    d = read_domain(tmp_path / "d.pddl")
    return ground(d, read_problem(tmp_path / "p.pddl", d))


@pytest.fixture(scope="module")
def load(own):
    """Read and ground one of the project's own instances ("family/name")."""

    def loader(instance: str):
        return _load(own / instance)

    return loader


@pytest.fixture(scope="module")
def simulator(own):
    """The independent replay of one of the project's own instances."""

    def make(instance: str):
        domain = read_domain(own / instance / "d.pddl")
        return Simulator(domain, read_problem(own / instance / "p.pddl", domain))

    return make


def _load(folder):
    domain = read_domain(folder / "d.pddl")
    hidden = folder / "hidden.pddl"
    problem = read_problem(folder / "p.pddl", domain, hidden if hidden.exists() else None)
    return ground(domain, problem)


def test_translation_of_the_tiny_problem(tmp_path):
    g = tiny(tmp_path)
    t = translate(g)
    by_kind = {}
    for a in t.actions:
        by_kind.setdefault(a.kind, []).append(a)
    # go a->b and crawl a->b survive grounding (adj is rigid); look a and look b sense.
    assert sorted(a.name for a in by_kind["act"]) == ["act_crawl_a_b", "act_go_a_b"]
    open_ = pddl.Atom("open")
    yes = next(a for a in by_kind["assume"] if a.name == "assume_look_a_yes")
    assert ((open_, True), False) in yes.precondition  # not yet known open
    assert ((open_, False), False) in yes.precondition  # nor known shut
    assert yes.effects == (((), (open_, True), True),)
    go = next(a for a in by_kind["act"] if a.name == "act_go_a_b")
    assert ((open_, True), True) in go.precondition
    at_b = pddl.Atom("at", ("b",))
    assert ((), (at_b, True), True) in go.effects and ((), (at_b, False), False) in go.effects
    assert {a.cost for a in by_kind["act"]} == {1, 10}
    knowledge = initial_knowledge(t)
    assert (pddl.Atom("at", ("a",)), True) in knowledge
    assert (at_b, False) in knowledge  # closed world
    assert (open_, True) not in knowledge and (open_, False) not in knowledge


def test_compiled_domain_has_no_quantifiers_or_axioms(load):
    text = write_domain(translate(load("diagnosis/diagnosis-4")))  # treat has a forall
    assert "forall" not in text and "exists" not in text and ":derived" not in text


def test_online_branches_on_the_door(tmp_path):
    t = translate(tiny(tmp_path))
    open_run = run_online(
        t, execution.HiddenState(t.problem, frozenset({pddl.Atom("open")})), FastDownward()
    )
    shut_run = run_online(t, execution.HiddenState(t.problem, frozenset()), FastDownward())
    assert open_run.solved and shut_run.solved
    assert open_run.trace[-1] == "go a b"
    assert shut_run.trace[-1] == "crawl a b" and shut_run.replans == 1


@pytest.mark.parametrize(
    "instance",
    [
        "doors/doors-5",
        "colorballs/colorballs-3-2",
        "wumpus/wumpus-7",
        "clog/clog-3",
        "localize/localize-3",
        "localize/localize-2",
    ],
)
def test_online_reaches_the_goal(load, simulator, instance):
    import numpy as np

    g = load(instance)
    t = compile_problem(g)
    hidden_states = list(g.hidden[:2]) or [
        s - g.known for s in execution.sample_initial_states(g, np.random.default_rng(3), 2)
    ]
    for hidden in hidden_states:
        run = run_online(t, execution.HiddenState(g, hidden), FastDownward())
        assert run.solved, run.reason
        verdict = replay_trace(simulator(instance), hidden, run.trace)
        assert verdict.valid and verdict.steps == run.steps, verdict.failure


@pytest.mark.parametrize(
    "instance, states",
    [("doors/doors-5", 25), ("clog/clog-3", 8), ("localize/localize-3", 8), ("wumpus/wumpus-7", 8)],
)
def test_offline_plan_validates_in_every_initial_state(load, instance, states):
    g = load(instance)
    t = compile_problem(g)
    tree = build_plan_tree(t, FastDownward())
    every = execution.all_initial_states(g, 1000)
    result = validate(tree, t, every)
    assert result.states == states and result.valid, result.failures[:3]
    assert tree.count("observe") > 0


def test_localize_needs_one_copy_per_world_and_doors_does_not(load):
    assert needs_worlds(load("localize/localize-3"))
    assert not needs_worlds(load("doors/doors-5"))
    t = compile_problem(load("localize/localize-3"))
    assert isinstance(t, WorldsTranslation) and len(t.worlds) == 8
    # K(P) alone cannot localize: it proves the task unsolvable.
    with pytest.raises(PlannerUnsolvable):
        k = translate(load("localize/localize-3"))
        FastDownward().solve_sas(SasTask(k).text(k.initial()))


def test_sensing_kills_the_worlds_that_disagree_and_moves_the_assumed_one(load):
    t = compile_problem(load("localize/localize-3"))
    actions = t.classical(t.initial())[0].by_name()
    belief = t.after(t.initial(), actions["act_check"])  # sets the walls around
    sense = actions["sense_sense-north"]
    expected = t.expects(belief, sense)
    kept = t.sensed(belief, sense, expected)
    other = t.sensed(belief, sense, not expected)
    assert kept.assumed == belief.assumed and other.assumed != belief.assumed
    assert len(kept.states) + len(other.states) == len(belief.states) == 8
    atom = sense.source.observe
    assert all((atom in s) != expected for s in other.states)


def test_hidden_states_are_drawn_from_the_clauses_where_none_are_listed(own):
    import numpy as np

    folder = own / "wumpus" / "wumpus-7"
    domain = read_domain(folder / "d.pddl")
    g = ground(domain, read_problem(folder / "p.pddl", domain))  # no hidden file
    states = execution.sample_initial_states(g, np.random.default_rng(0), 20)
    assert len(states) == 20 and len(set(states)) > 1
    for state in states:
        assert all(any((a in state) == v for a, v in clause) for clause in g.clauses)


def test_offline_tree_of_the_tiny_problem(tmp_path):
    t = translate(tiny(tmp_path))
    tree = build_plan_tree(t, FastDownward())
    root = tree.nodes[tree.root]
    assert root.kind == "observe" and root.atom == "(open)"
    assert tree.nodes[root.if_true].action == "go a b"
    assert tree.nodes[root.if_false].action == "crawl a b"
    assert "digraph" in tree.to_dot() and json.loads(tree.to_json())["root"] == tree.root


def test_unsolvable_problem(tmp_path):
    t = translate(tiny(tmp_path, TINY_DOMAIN, TINY_PROBLEM.replace("(adj a b)", "(adj b a)")))
    with pytest.raises(PlannerUnsolvable):
        FastDownward().solve(write_domain(t), write_problem(t, initial_knowledge(t)))


def test_forall_precondition_is_grounded_away_within_a_small_memory_limit(tmp_path):
    # Fast Downward turns forall preconditions into derived predicates and can
    # blow up in memory on them; grounding must expand them first.
    objects = " ".join(f"c{i}" for i in range(60))
    domain = (
        TINY_DOMAIN.replace("(adj ?a ?b - room))", "(adj ?a ?b - room) (clean ?c - cell))")
        .replace("(:types room)", "(:types room cell)")
        .replace(
            "(and (at ?a) (adj ?a ?b) (open))",
            "(and (at ?a) (adj ?a ?b) (open) (forall (?c - cell) (clean ?c)))",
        )
    )
    domain = domain.replace(
        "(:action crawl",
        "(:action wipe :parameters (?c - cell) :effect (clean ?c))\n  (:action crawl",
    )
    problem = TINY_PROBLEM.replace(
        "(:objects a b - room)", f"(:objects a b - room {objects} - cell)"
    )
    t = translate(tiny(tmp_path, domain, problem))
    run = run_online(
        t,
        execution.HiddenState(t.problem, frozenset({pddl.Atom("open")})),
        FastDownward(memory_limit_mb=512),
    )
    assert run.solved, run.reason
    assert "forall" not in write_domain(t)


def test_missing_ff_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(PlannerMissing, match="no ff binary"):
        FF().solve("(define (domain d))", "(define (problem p))")


def test_cli_missing_planner_exits_2(own, tmp_path):
    folder = own / "doors" / "doors-5"
    done = run_cli(
        "plan",
        str(folder / "d.pddl"),
        str(folder / "p.pddl"),
        "--planner",
        "ff",
        env={**os.environ, "PATH": str(tmp_path)},
    )
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "no ff binary" in done.stderr


def test_ff_output_is_read():
    stdout = """ff: parsing domain file
ff: found legal plan as follows

step    0: ASSUME_LOOK_A_YES
        1: ACT_GO_A_B

time spent:    0.00 seconds instantiating 4 easy, 0 hard action templates
"""
    assert parse_ff_output(stdout, 0) == ("assume_look_a_yes", "act_go_a_b")
    with pytest.raises(PlannerUnsolvable):
        parse_ff_output("ff: goal can be simplified to FALSE. No plan will solve it", 0)


def test_cli_json_summary(own):
    folder = own / "colorballs" / "colorballs-3-2"
    done = run_cli(
        "plan",
        str(folder / "d.pddl"),
        str(folder / "p.pddl"),
        "--hidden",
        str(folder / "hidden.pddl"),
        "--max-hidden",
        "2",
        "--json",
        "--validate",
    )
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["solved"] is True and summary["hidden_states"] == 2
    assert summary["validated"] is True and summary["validation_failure"] == ""
    assert set(summary) == {
        "solved",
        "mode",
        "hidden_states",
        "steps",
        "replans",
        "planner_calls",
        "plan_nodes",
        "time_s",
        "planner_s",
        "validated",
        "validation_failure",
    }


def test_fast_downward_reads_the_task_in_its_own_format_as_it_reads_pddl(tmp_path):
    t = translate(tiny(tmp_path))
    knowledge = initial_knowledge(t) | {(pddl.Atom("open"), True)}
    planner = FastDownward()
    via_pddl = planner.solve(write_domain(t), write_problem(t, knowledge)).actions
    via_sas = planner.solve_sas(SasTask(t).text(knowledge)).actions
    assert via_pddl == via_sas == ("act_go_a_b",)
    shut = initial_knowledge(t) | {(pddl.Atom("open"), False)}
    assert planner.solve_sas(SasTask(t).text(shut)).actions == ("act_crawl_a_b",)


def test_an_add_wins_over_a_delete_in_the_sas_task(tmp_path):
    # The same action adds and deletes (at b): PDDL says it holds after.
    domain = TINY_DOMAIN.replace(
        "(and (not (at ?a)) (at ?b)))", "(and (not (at ?a)) (not (at ?b)) (at ?b)))"
    )
    t = translate(tiny(tmp_path, domain))
    knowledge = initial_knowledge(t) | {(pddl.Atom("open"), True)}
    assert FastDownward().solve_sas(SasTask(t).text(knowledge)).actions == ("act_go_a_b",)


def toggles_task(n: int) -> str:
    """A SAS task with 2**n states and no plan that h_FF cannot see through: ``y`` is
    made while x0 is false, x0 destroys it, and the goal needs both."""
    lines = ["begin_version", "3", "end_version", "begin_metric", "0", "end_metric"]
    lines.append(str(n + 2))
    for i in range(n + 2):
        lines += ["begin_variable", f"var{i}", "-1", "2", f"Atom v{i}()", f"NegatedAtom v{i}()"]
        lines.append("end_variable")
    y, goal = n, n + 1
    lines += ["0", "begin_state", *(["1"] * (n + 2)), "end_state"]
    lines += ["begin_goal", "1", f"{goal} 0", "end_goal", str(2 * n + 2)]
    for i in range(n):
        kill = f"\n0 {y} -1 1" if i == 0 else ""
        lines += ["begin_operator", f"on{i}", "0", "2" if i == 0 else "1", f"0 {i} 1 0{kill}"]
        lines += ["1", "end_operator"]
        lines += ["begin_operator", f"off{i}", "0", "1", f"0 {i} 0 1", "1", "end_operator"]
    lines += ["begin_operator", "make", "1", "0 1", "1", f"0 {y} -1 0", "1", "end_operator"]
    lines += ["begin_operator", "win", "2", "0 0", f"{y} 0", "1", f"0 {goal} -1 0", "1"]
    lines += ["end_operator", "0"]
    return "\n".join(lines) + "\n"


def test_sas_task_leaves_out_what_cannot_fire(tmp_path):
    t = translate(tiny(tmp_path))
    shut = initial_knowledge(t) | {(pddl.Atom("open"), False)}
    text = SasTask(t).text(shut)
    assert "act_crawl_a_b" in text and "act_go_a_b" not in text
    assert "assume_look_a_yes" not in text  # the door is known shut


def test_search_out_of_memory_is_its_own_error():
    with pytest.raises(PlannerOutOfMemory):
        FastDownward(memory_limit_mb=200).solve_sas(toggles_task(40))


def test_search_out_of_time_is_its_own_error():
    with pytest.raises(PlannerTimeout):
        FastDownward(time_limit=1, memory_limit_mb=4096).solve_sas(toggles_task(40))


def test_ehc_that_runs_out_of_its_second_hands_over_to_gbfs(tmp_path):
    """EHC has EHC_SECONDS of CPU; when it times out, a second Fast Downward run does
    GBFS alone. Here EHC is made to time out at once; GBFS (real) plans."""
    from kbsearch.contingent.planners import FF_SEARCH

    class StallingEhc(FastDownward):
        def __init__(self, time_limit):
            super().__init__(time_limit)
            self.searches = []

        def _run(self, command, files, stdin=None, seconds=None):
            self.searches.append(command[-1])
            if command[-1] == FF_SEARCH:
                raise PlannerTimeout("EHC wandered a plateau")
            return super()._run(command, files, stdin, seconds)

    t = translate(tiny(tmp_path))
    knowledge = initial_knowledge(t) | {(pddl.Atom("open"), True)}
    planner = StallingEhc(time_limit=10)
    plan = planner.solve_sas(SasTask(t).text(knowledge)).actions
    assert plan in (("act_go_a_b",), ("act_crawl_a_b",))  # GBFS does not weigh costs
    assert planner.searches == [FF_SEARCH, "lazy_greedy([hff], preferred=[hff])"]


def test_unit_propagation_follows_a_chain_from_what_was_learnt():
    from kbsearch.contingent.grounding import GroundProblem
    from kbsearch.contingent.translation import propagate

    a, b, c = (pddl.Atom(n) for n in "abc")
    clauses = (((a, False), (b, True)), ((b, False), (c, True)))  # a -> b -> c
    g = GroundProblem(
        "chain",
        (),
        frozenset(),
        frozenset({a, b, c}),
        clauses,
        frozenset({a, b, c}),
        (((c, True),),),
        (),
    )
    t = translate(g)
    learnt = frozenset({(a, True)})
    assert (c, True) in propagate(t, learnt, learnt)
    assert (c, True) in propagate(t, learnt)
    assert propagate(t, frozenset({(c, False)})) >= {(b, False), (a, False)}


def test_online_runs_in_two_processes_reach_the_goal_in_every_hidden_state(load, own):
    """Hidden states shared out among forked processes: each run comes back, in order,
    as it would in one process (the runs are deterministic: the same trace each)."""
    from kbsearch.contingent.solve import run_hidden_states

    problem = load("doors/doors-5")
    states = problem.hidden[:6]
    t = compile_problem(problem)
    one = run_hidden_states(t, problem, states, FastDownward(), jobs=1)
    two = run_hidden_states(compile_problem(problem), problem, states, FastDownward(), jobs=2)
    assert all(r.solved for r in one + two)
    assert [r.trace for r in two] == [r.trace for r in one]
    done = run_cli(
        "plan",
        str(own / "doors" / "doors-5" / "d.pddl"),
        str(own / "doors" / "doors-5" / "p.pddl"),
        "--max-hidden",
        "4",
        "--jobs",
        "2",
        "--json",
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["hidden_states"] == 4
