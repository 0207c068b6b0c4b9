"""The contingent PDDL reader, on every instance of the project's own families and on
malformed files (the CLG benchmarks are read by ``kbsearch bench planner``)."""

from pathlib import Path

import pytest

from kbsearch.contingent import pddl
from kbsearch.contingent.families import SMALL
from kbsearch.contingent.reader import read_domain, read_hidden, read_problem
from kbsearch.errors import PddlError

INSTANCES = ["/".join([spec[0], "-".join(map(str, spec))]) for spec in SMALL]

DOMAIN = """(define (domain tiny)
  (:requirements :strips :typing)
  (:types pos)
  (:predicates (at ?p - pos) (open ?p - pos) (adj ?a ?b - pos))
  (:action move
    :parameters (?a - pos ?b - pos)
    :precondition (and (at ?a) (adj ?a ?b) (open ?b))
    :effect (and (not (at ?a)) (at ?b)))
  (:action look
    :parameters (?p - pos)
    :precondition (at ?p)
    :observe (open ?p)))
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_every_family_has_instances(own):
    assert {p.parent.parent.name for p in own.glob("*/*/p.pddl")} == {
        "doors",
        "localize",
        "colorballs",
        "wumpus",
        "clog",
        "diagnosis",
        "medical",
        "gates",
        "vault",
    }
    assert len(list(own.glob("*/*/p.pddl"))) == len(INSTANCES)


@pytest.mark.parametrize("name", INSTANCES)
def test_every_instance_reads(own, name):
    instance = own / name
    domain = read_domain(instance / "d.pddl")
    assert domain.actions
    hidden = instance / "hidden.pddl"
    problem = read_problem(instance / "p.pddl", domain, hidden if hidden.exists() else None)
    texts = [
        (instance / f).read_text() for f in ("p.pddl", "hidden.pddl") if (instance / f).exists()
    ]
    assert len(problem.hidden) == sum(t.lower().count("(:hidden") for t in texts)
    assert problem.goal != pddl.TRUE
    uncertain = [f for f in problem.init if isinstance(f, pddl.OneOf | pddl.Or | pddl.Unknown)]
    assert uncertain, "a contingent problem has something unknown initially"


def test_sensing_and_conditional_effects_are_read(own):
    domain = read_domain(own / "colorballs" / "colorballs-3-2" / "d.pddl")
    actions = {a.name: a for a in domain.actions}
    assert actions["inspect"].observe == pddl.Atom("colour", ("?b", "?k"))
    assert domain.types == {"cell": "object", "ball": "object", "colour": "object"}
    localize = read_domain(own / "localize" / "localize-3" / "d.pddl")
    check = next(a for a in localize.actions if a.name == "check")
    assert all(isinstance(e, pddl.When) for e in check.effect.args[1:])


def test_oneof_and_hidden_states(own):
    folder = own / "doors" / "doors-5"
    domain = read_domain(folder / "d.pddl")
    problem = read_problem(folder / "p.pddl", domain, folder / "hidden.pddl")
    assert pddl.Atom("at", ("p1-1",)) in problem.init
    assert any(isinstance(f, pddl.OneOf) for f in problem.init)
    assert len(problem.hidden) == 25
    assert problem.hidden[0] == {
        pddl.Atom("passable", ("p2-1",)),
        pddl.Atom("passable", ("p4-1",)),
    }


def test_costs_are_read(tmp_path):
    d = write(
        tmp_path,
        "d.pddl",
        DOMAIN.replace(
            "(:action move",
            "(:functions (total-cost) - number (dist ?a ?b - pos) - number)\n  (:action move",
        ).replace("(at ?b)))", "(at ?b) (increase (total-cost) (dist ?a ?b))))"),
    )
    domain = read_domain(d)
    move = next(a for a in domain.actions if a.name == "move")
    assert (
        pddl.Increase(pddl.Atom("total-cost"), pddl.Atom("dist", ("?a", "?b"))) in move.effect.args
    )
    assert set(domain.functions) == {"total-cost", "dist"}


@pytest.mark.parametrize(
    "text, line, column, expected",
    [
        (
            DOMAIN.replace("(:types pos)", "(:types pos"),
            3,
            3,
            "')' to close this list",
        ),
        (DOMAIN.replace("(define (domain tiny)", "(define (problem tiny)"), 1, 9, "(domain NAME)"),
        (DOMAIN.replace(":observe", ":observes"), 12, 5, "one of :parameters"),
        (DOMAIN.replace("(:types pos)", "(:typez pos)"), 3, 4, "one of :requirements"),
        (
            DOMAIN.replace("(open ?b))\n", "(opne ?b))\n"),
            7,
            44,
            "a declared predicate in action move",
        ),
        (DOMAIN.replace("(at ?p)\n", "(at ?p ?p)\n"), 11, 19, "1 arguments of at in action look"),
        (DOMAIN + ")", 13, 1, "end of file"),
        ("", 1, 1, "'('"),
    ],
)
def test_malformed_domains(tmp_path, text, line, column, expected):
    with pytest.raises(PddlError) as caught:
        read_domain(write(tmp_path, "d.pddl", text))
    error = caught.value
    assert (error.line, error.column) == (line, column), str(error)
    assert error.expected.startswith(expected), str(error)
    assert str(error).startswith(f"{tmp_path / 'd.pddl'}:{line}:{column}: expected ")


def test_problem_with_undeclared_object(tmp_path):
    domain = read_domain(write(tmp_path, "d.pddl", DOMAIN))
    p = write(
        tmp_path,
        "p.pddl",
        "(define (problem p) (:domain tiny) (:objects a - pos)\n"
        "(:init (at a) (unknown (open b))) (:goal (at a)))",
    )
    with pytest.raises(PddlError, match="expected a parameter, constant or object in :init"):
        read_problem(p, domain)


def test_missing_file(tmp_path):
    with pytest.raises(PddlError, match="expected a readable file"):
        read_domain(tmp_path / "nope.pddl")


def test_hidden_file_alone(own):
    states = read_hidden(own / "wumpus" / "wumpus-7" / "hidden.pddl")
    assert len(states) == 8 and all(isinstance(s, frozenset) for s in states)


def test_the_writer_is_the_readers_other_half(tmp_path):
    """Every form the reader knows, written and read again, is the same domain and problem."""
    from kbsearch.contingent.writer import write_domain, write_problem

    domain_text = """(define (domain every-form)
      (:requirements :strips :typing :conditional-effects :action-costs)
      (:types room - place place)
      (:constants hall - room)
      (:predicates (at ?r - room) (lit ?r - room) (door ?a - room ?b - room) (done))
      (:functions (steps) - number (total-cost) - number)
      (:action walk
        :parameters (?a - room ?b - room)
        :precondition (and (at ?a) (or (door ?a ?b) (door ?b ?a)) (not (at ?b)))
        :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 2.5)
                     (when (and (lit ?b) (imply (lit ?a) (at hall))) (done))
                     (forall (?c - room) (when (door ?b ?c) (lit ?c)))))
      (:action look
        :parameters (?r - room)
        :precondition (and (at ?r) (exists (?c - room) (door ?r ?c)))
        :observe (lit ?r)))"""
    (tmp_path / "d.pddl").write_text(domain_text)
    domain = read_domain(tmp_path / "d.pddl")
    (tmp_path / "d2.pddl").write_text(write_domain(domain))
    assert read_domain(tmp_path / "d2.pddl") == domain
    (tmp_path / "p.pddl").write_text(
        """(define (problem every-init) (:domain every-form)
        (:objects kitchen attic - room)
        (:init (at hall) (door hall kitchen) (unknown (lit attic)) (= (steps) 3)
               (oneof (lit hall) (lit kitchen)) (or (not (lit hall)) (door kitchen attic)))
        (:goal (and (done) (not (at hall))))
        (:hidden (lit hall) (door kitchen attic))
        (:metric minimize (total-cost)))"""
    )
    problem = read_problem(tmp_path / "p.pddl", domain)
    assert problem.metric == "minimize (total-cost)"
    (tmp_path / "p2.pddl").write_text(write_problem(problem, ("a comment",)))
    assert read_problem(tmp_path / "p2.pddl", domain) == problem


# ---- every class of error names the file, line and column of the form at fault ----------

PROBLEM = """(define (problem tiny-1) (:domain tiny)
  (:objects a b - pos)
  (:init (at a) (adj a b)
    (oneof (open a) (open b)))
  (:goal (at b)))
"""


def _error(action) -> PddlError:
    with pytest.raises(PddlError) as caught:
        action()
    return caught.value


def _place(error: PddlError, path: Path, line: int, column: int) -> None:
    assert (error.source, error.line, error.column) == (str(path), line, column), str(error)
    assert str(error).startswith(f"{path}:{line}:{column}: expected ")


def test_an_unclosed_oneof_is_reported_where_it_opens(tmp_path):
    text = PROBLEM.replace("(oneof (open a) (open b)))", "(oneof (open a) (open b)\n    (adj b a))")
    path = write(tmp_path, "p.pddl", text)
    _place(_error(lambda: read_problem(path)), path, 4, 5)


def test_lists_nested_too_deep_and_bytes_that_are_not_text(tmp_path):
    from kbsearch.contingent.sexpr import MAX_DEPTH

    deep = write(tmp_path, "deep.pddl", "(define\n  " + "(" * MAX_DEPTH + ")" * MAX_DEPTH + ")")
    _place(_error(lambda: read_domain(deep)), deep, 2, 3 + MAX_DEPTH - 1)
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"(define (domain x)\n  (:types \xff))")
    _place(_error(lambda: read_domain(binary)), binary, 2, 11)


def test_an_undeclared_predicate_in_a_problem_is_reported_at_the_atom(tmp_path):
    domain = read_domain(write(tmp_path, "d.pddl", DOMAIN))
    path = write(tmp_path, "p.pddl", PROBLEM.replace("(at b)))", "(and (at b) (near b))))"))
    _place(_error(lambda: read_problem(path, domain)), path, 5, 22)
    two = write(tmp_path, "two.pddl", PROBLEM.replace("(at b)))", "(at b) (at a)))"))
    _place(_error(lambda: read_problem(two, domain)), two, 5, 17)


@pytest.mark.parametrize(
    "old, new, line, column, expected",
    [
        # a form that is not a condition, in a precondition
        (
            "(and (at ?a) (adj",
            "(and (when (at ?a) (at ?b)) (adj",
            7,
            24,
            "a condition in action move",
        ),
        # a disjunction where an effect belongs
        ("(at ?b)))\n", "(or (at ?b) (at ?a))))\n", 8, 32, "an effect in action move"),
    ],
)
def test_the_grounder_reports_the_form_at_fault(tmp_path, old, new, line, column, expected):
    from kbsearch.contingent.grounding import ground

    path = write(tmp_path, "d.pddl", DOMAIN.replace(old, new))
    domain = read_domain(path)
    problem = read_problem(write(tmp_path, "p.pddl", PROBLEM), domain)
    error = _error(lambda: ground(domain, problem))
    _place(error, path, line, column)
    assert error.expected == expected


def test_the_grounder_refuses_a_condition_too_wide_to_expand(tmp_path):
    from kbsearch.contingent.grounding import MAX_DISJUNCTS, ground

    wide = "(forall (?c - pos) (or (open ?c) (at ?c)))"  # 2 ** 9 disjuncts over 9 cells
    path = write(tmp_path, "d.pddl", DOMAIN.replace("(and (at ?a) (adj", f"(and {wide} (adj"))
    domain = read_domain(path)
    cells = " ".join(f"c{i}" for i in range(7))
    nine = PROBLEM.replace("(:objects a b - pos)", f"(:objects a b {cells} - pos)")
    problem = read_problem(write(tmp_path, "p.pddl", nine), domain)
    error = _error(lambda: ground(domain, problem))
    assert error.expected.startswith(f"a condition of at most {MAX_DISJUNCTS} disjuncts")
    _place(error, path, 7, 24)


def test_a_oneof_of_a_non_literal_is_reported_at_it(tmp_path):
    from kbsearch.contingent.grounding import ground

    domain = read_domain(write(tmp_path, "d.pddl", DOMAIN))
    path = write(
        tmp_path, "p.pddl", PROBLEM.replace("(oneof (open a)", "(oneof (and (open a) (at b))")
    )
    problem = read_problem(path, domain)
    _place(_error(lambda: ground(domain, problem)), path, 4, 12)


def test_a_bad_hidden_state_is_reported_in_the_hidden_file(tmp_path):
    from kbsearch.contingent import execution
    from kbsearch.contingent.grounding import ground

    domain = read_domain(write(tmp_path, "d.pddl", DOMAIN))
    hidden = write(
        tmp_path, "hidden.pddl", "(define (problem tiny-1)\n  (:hidden (open a) (at b)))"
    )
    problem = read_problem(write(tmp_path, "p.pddl", PROBLEM), domain, hidden)
    g = ground(domain, problem)
    error = _error(lambda: execution.initial_state(g, g.hidden[0]))
    _place(error, hidden, 2, 21)
    assert error.expected == "hidden atoms that :init leaves uncertain"
    both = write(tmp_path, "both.pddl", "(define (problem tiny-1)\n  (:hidden (open a) (open b)))")
    g = ground(domain, read_problem(tmp_path / "p.pddl", domain, both))
    error = _error(lambda: execution.initial_state(g, g.hidden[0]))
    _place(error, both, 2, 12)
    assert error.expected == "a hidden state allowed by :init"
