"""Disjunctive conditions, and the independent replay that checks a plan (``--validate``).

The disjunctive forms are in the project's own ``gates`` (K(P)) and ``vault``
(one copy per world) families; every plan is replayed in the PDDL by
:mod:`kbsearch.contingent.replay`, which shares nothing with the planner past
the reader. The negative controls show that the replay can fail.
"""

import json

import pytest

from kbsearch.contingent import pddl
from kbsearch.contingent.grounding import ground
from kbsearch.contingent.planners import FastDownward
from kbsearch.contingent.reader import read_domain, read_problem
from kbsearch.contingent.replay import Simulator, replay_trace, replay_tree
from kbsearch.contingent.solve import solve_files
from kbsearch.contingent.worlds import needs_worlds


def files(own, instance):
    folder = own / instance
    return folder / "d.pddl", folder / "p.pddl", folder / "hidden.pddl"


@pytest.mark.parametrize("mode", ["online", "offline"])
@pytest.mark.parametrize("instance", ["gates/gates-5", "gates/gates-9", "vault/vault-3"])
def test_every_disjunctive_form_is_planned_and_validated(own, tmp_path, instance, mode):
    summary = solve_files(
        *files(own, instance), mode=mode, planner=FastDownward(), out=tmp_path, check=True
    )
    assert summary.solved and summary.validated, summary.validation_failure
    assert summary.hidden_states == {"gates/gates-5": 2, "gates/gates-9": 8}.get(instance, 4)


def test_the_disjunctive_forms_are_ground_as_the_dialect_means(own):
    domain_file, problem_file, _ = files(own, "gates/gates-5")
    domain = read_domain(domain_file)
    problem = read_problem(problem_file, domain)
    g = ground(domain, problem)
    moves = [a for a in g.actions if a.schema == "move"]
    # (or (next ?a ?b) (next ?b ?a)) is rigid: both ways along the corridor, no other pair
    assert {a.args for a in moves} == {
        (a, b) for i in range(1, 5) for a, b in ((f"c{i}", f"c{i + 1}"), (f"c{i + 1}", f"c{i}"))
    }
    # (imply (gate c2) (or (left-open c2) (right-open c2))): one action per open lock
    into_gate = [a for a in moves if a.args == ("c1", "c2")]
    assert sorted(a.disjunct for a in into_gate) == [0, 1]
    assert {a.precondition for a in into_gate} == {
        ((pddl.Atom("at", ("c1",)), True), (pddl.Atom("left-open", ("c2",)), True)),
        ((pddl.Atom("at", ("c1",)), True), (pddl.Atom("right-open", ("c2",)), True)),
    }
    # (when (or (marked ?a) (gate ?a)) (marked ?b)): out of the gate unconditional
    out_of_gate = next(a for a in moves if a.args == ("c2", "c3"))
    assert any(
        e.condition == () and e.literal[0].predicate == "marked" for e in out_of_gate.effects
    )
    # (not (and (tired) (at ?g))): tired is rigid and false, so the conjunction drops out
    look_right = next(a for a in g.actions if a.name == "look-right c2")
    assert look_right.precondition == ((pddl.Atom("at", ("c1",)), True),)
    assert g.goal == (
        ((pddl.Atom("at", ("c5",)), True),),
        ((pddl.Atom("at", ("c4",)), True), (pddl.Atom("marked", ("c4",)), True)),
    )
    assert not needs_worlds(g)
    vault_domain, vault_problem, _ = files(own, "vault/vault-3")
    d = read_domain(vault_domain)
    assert needs_worlds(ground(d, read_problem(vault_problem, d)))


@pytest.fixture(scope="module")
def solved_run(own, tmp_path_factory):
    """An online run of gates-9 in its first hidden state, and the instance's simulator."""
    out = tmp_path_factory.mktemp("gates")
    domain_file, problem_file, hidden_file = files(own, "gates/gates-9")
    summary = solve_files(
        domain_file, problem_file, hidden_file, planner=FastDownward(), out=out, max_hidden=1
    )
    assert summary.solved
    domain = read_domain(domain_file)
    problem = read_problem(problem_file, domain, hidden_file)
    trace = json.loads((out / "runs.json").read_text())[0]["trace"]
    return Simulator(domain, problem), problem.hidden, trace


def test_the_replay_passes_the_run_in_its_own_hidden_state(solved_run):
    simulator, hidden, trace = solved_run
    verdict = replay_trace(simulator, hidden[0], trace)
    assert verdict.valid and verdict.steps == len(trace), verdict.failure


def test_the_replay_catches_a_dropped_action(solved_run):
    simulator, hidden, trace = solved_run
    drop = next(i for i, step in enumerate(trace) if step.startswith("move"))
    verdict = replay_trace(simulator, hidden[0], trace[:drop] + trace[drop + 1 :])
    assert not verdict.valid
    assert "precondition does not hold" in verdict.failure or "goal" in verdict.failure


def test_the_replay_catches_a_flipped_observation(solved_run):
    simulator, hidden, trace = solved_run
    i = next(i for i, step in enumerate(trace) if "->" in step)
    flipped = trace[i].replace("yes", "NO").replace("no", "yes").replace("NO", "no")
    verdict = replay_trace(simulator, hidden[0], [*trace[:i], flipped, *trace[i + 1 :]])
    assert not verdict.valid and verdict.steps == i + 1
    assert verdict.failure.startswith(f"step {i + 1} ({flipped}): it saw")


def test_the_replay_catches_the_wrong_hidden_state(solved_run):
    simulator, hidden, trace = solved_run
    other = next(h for h in hidden if h != hidden[0])
    assert not replay_trace(simulator, other, trace).valid
    broken = hidden[0] | {pddl.Atom("right-open", ("c2",)), pddl.Atom("left-open", ("c2",))}
    verdict = replay_trace(simulator, broken, trace)
    assert not verdict.valid and "breaks (oneof" in verdict.failure
    certain = hidden[0] | {pddl.Atom("at", ("c3",))}
    assert "does not leave open" in replay_trace(simulator, certain, trace).failure


def test_the_replay_of_an_offline_tree_follows_each_branch(own, tmp_path):
    domain_file, problem_file, hidden_file = files(own, "doors/doors-5")
    summary = solve_files(
        domain_file, problem_file, hidden_file, mode="offline", planner=FastDownward(), out=tmp_path
    )
    assert summary.solved
    domain = read_domain(domain_file)
    problem = read_problem(problem_file, domain, hidden_file)
    simulator, tree = Simulator(domain, problem), json.loads((tmp_path / "plan.json").read_text())
    assert all(replay_tree(simulator, h, tree).valid for h in problem.hidden)
    # the first observation's branches swapped: a door taken for open where it is not
    observe = next(n for n in tree["nodes"] if n["kind"] == "observe")
    observe["if_true"], observe["if_false"] = observe["if_false"], observe["if_true"]
    verdicts = [replay_tree(simulator, h, tree) for h in problem.hidden]
    assert any("precondition does not hold" in v.failure for v in verdicts)


def test_validation_reports_a_planner_fault(own, monkeypatch):
    """A fault in the planner's bookkeeping (here: a run that loses its first move) is
    caught by the replay, though the planner says solved."""
    from kbsearch.contingent import online

    real = online.run_online

    def skipping(*args, **kwargs):
        run = real(*args, **kwargs)
        run.trace.remove(next(step for step in run.trace if step.startswith("move")))
        return run

    monkeypatch.setattr("kbsearch.contingent.solve.run_online", skipping)
    domain_file, problem_file, hidden_file = files(own, "gates/gates-9")
    summary = solve_files(
        domain_file, problem_file, hidden_file, planner=FastDownward(), max_hidden=2, check=True
    )
    assert summary.solved and summary.validated is False
    assert summary.validation_failure.startswith("hidden state 0: step ")


def test_a_treatment_that_can_kill_is_given_only_once_the_illness_is_known(own, tmp_path):
    """medical: a treatment given blind kills in every world but one. The worlds planner
    must not doom a world it has not ruled out, and its compiled task must not grow with
    the square of the illnesses (each test once copied every goal literal per world)."""
    summary = solve_files(
        *files(own, "medical/medical-8"), planner=FastDownward(), out=tmp_path, check=True
    )
    assert summary.solved and summary.validated, summary.validation_failure
    for run in json.loads((tmp_path / "runs.json").read_text()):
        treated = [step for step in run["trace"] if step.startswith("treat")]
        assert len(treated) == 1
        ill = treated[0].split()[1]
        assert f"test {ill} -> yes" in run["trace"] or all(
            f"test i{k} -> no" in run["trace"] for k in range(1, 9) if f"i{k}" != ill
        )
    small = (tmp_path / "compiled-domain.pddl").stat().st_size
    from kbsearch.contingent.families import write_instance

    big = write_instance(tmp_path / "big", "medical", 32, max_hidden=1)
    solve_files(big / "d.pddl", big / "p.pddl", planner=FastDownward(), max_hidden=1, out=big)
    assert (big / "compiled-domain.pddl").stat().st_size < 6 * small  # 4 x the illnesses
