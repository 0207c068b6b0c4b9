"""The Python gateway: typed asks and tells, callbacks, errors and the thread lock."""

import json
import threading
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kbsearch.errors import CallbackError, KbError
from kbsearch.kb import Compound, KnowledgeBase, PlString


def test_ask_returns_typed_values(kb):
    [row] = kb.ask("X = f(a, [1, 2.5], %p), Y = %p", PlString("text"), True)
    assert row["X"] == Compound("f", ("a", [1, 2.5], "text"))
    assert row["Y"] == "true"


@settings(max_examples=60, deadline=None)
@given(st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00")))
def test_any_atom_round_trips(text):
    kb = KnowledgeBase()
    assert kb.tell("atom_length(%p, N), X = %p", text, text) == {"N": len(text), "X": text}


def test_non_finite_numbers_are_refused(kb):
    with pytest.raises(ValueError, match="non-finite"):
        kb.ask("X = %p", float("nan"))


def test_prolog_error_names_goal_and_message(kb):
    with pytest.raises(KbError) as caught:
        kb.ask("atom_length(X, Y)")
    assert "atom_length(X, Y)" in str(caught.value)
    assert "not sufficiently instantiated" in caught.value.prolog_message


def test_failed_tell_is_an_error(kb):
    with pytest.raises(KbError, match="the goal failed"):
        kb.tell("member(x, [a, b])")


def test_pose_fit_callback_through_prolog(kb):
    model = [[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.4, 0.0], [0.0, 0.4, 0.0]]
    seen = [[x + 1.0, y + 2.0, z + 0.5] for x, y, z in model]
    row = kb.tell("pose_fit(%p, %p, P, R)", model, seen)
    position, quaternion = row["P"].args
    np.testing.assert_allclose(position, [1.0, 2.0, 0.5], atol=1e-9)
    np.testing.assert_allclose(np.abs(quaternion[0]), 1.0, atol=1e-9)
    assert row["R"] < 1e-9


def test_callback_exception_is_raised_after_the_query(kb):
    with pytest.raises(CallbackError) as caught:
        kb.ask("pose_fit([[0.0, 0.0, 0.0]], [[1.0, 0.0, 0.0]], P, R)")
    assert caught.value.callback == "py_pose_fit"
    assert "pose_fit(" in caught.value.goal
    assert isinstance(caught.value.__cause__, ValueError)


def test_callback_cannot_query_the_kb(kb):
    def nested(out):
        kb.ask("true")
        out.unify(1)

    kb.register("test_nested_query", 1, nested)
    with pytest.raises(CallbackError) as caught:
        kb.ask("kb_callbacks:test_nested_query(X)")
    assert isinstance(caught.value.__cause__, KbError)
    assert "cannot query the KB" in str(caught.value.__cause__)
    assert kb.holds("true")  # the gateway is usable afterwards


def test_ctrl_c_in_a_callback_is_a_keyboard_interrupt_after_the_query(kb):
    def interrupted(out):
        raise KeyboardInterrupt

    kb.register("test_interrupted", 1, interrupted)
    with pytest.raises(KeyboardInterrupt):
        kb.ask("kb_callbacks:test_interrupted(X)")
    assert kb.holds("true")


def test_queries_from_threads_are_serialised(kb):
    failures = []

    def worker(offset):
        try:
            for i in range(200):
                row = kb.tell("X is %p + %p", offset, i)
                if row["X"] != offset + i:
                    failures.append((offset, i, row))
        except Exception as error:  # noqa: BLE001 - collected for the assertion
            failures.append(error)

    threads = [threading.Thread(target=worker, args=(1000 * k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []


def test_syntax_error_in_goal(kb):
    """A goal that does not parse is one error, in the words Prolog would print."""
    with pytest.raises(KbError, match="Syntax error: Operator expected"):
        kb.ask("foo(")


def test_solutions_come_back_as_the_terms_prolog_holds(kb):
    """The solutions travel as JSON: atoms, strings, quotes, lists, compounds, unbound
    variables and floats (every digit, the infinite and NaN) come back as they are."""
    floats = [0.1, 1 / 3, -2.5e-300, 5e-324, 1.7976931348623157e308, 12345.678901234567]
    row = kb.ask_one(
        'X = f(%p, "a \\"string\\"", [], [a-1, g(_)], %p), I is inf, N is nan',
        'it\'s a\\n"quote"',
        floats,
    )
    assert row["X"] == Compound(
        "f",
        (
            'it\'s a\\n"quote"',
            'a "string"',
            [],
            [Compound("-", ("a", 1)), Compound("g", (None,))],
            floats,
        ),
    )
    assert row["I"] == float("inf") and row["N"] != row["N"]
    assert kb.ask("member(X, [1, 2])") == [{"X": 1}, {"X": 2}]


def test_a_reset_numbers_new_individuals_as_a_fresh_kb_does(kb):
    """Scenes and faces are ordered by IRI: a mission after another in the same process
    (a bench's worker) is the same mission only if the numbering starts again."""
    kb.reset()
    first = [kb.tell("kb_new_individual(kbs:'Scene', S)")["S"] for _ in range(3)]
    kb.reset()
    assert [kb.tell("kb_new_individual(kbs:'Scene', S)")["S"] for _ in range(3)] == first


def test_the_store_changes_only_as_goals_run(kb):
    """semweb's collector thread, which reorganises the store on the clock, is stopped,
    and the gateway collects the store's garbage before a goal, by the collector's rule."""
    before = kb.tell("rdf_statistics(gc(N, _, _, _))")["N"]
    kb.tell(
        "forall(between(1, 20000, I), ( atom_concat('http://kbsearch.org/test#g', I, S), "
        "rdf_assert(S, rdf:type, kbs:'Scene'), rdf_retractall(S, _, _) ))"
    )
    time.sleep(0.3)  # the collector, were it running, would wake up in 0.1 s
    assert not kb.holds(
        "thread_property(T, alias('__rdf_GC')), thread_property(T, status(running))"
    )
    assert kb.tell("rdf_statistics(gc(N, _, _, _))")["N"] > before


def test_the_stopped_collector_ends_without_a_word(kb):
    """The collector, stopped at start, can detach itself as it ends, and Prolog then warns
    that it died: a warning that broke the one-line error of a refused shape library. The
    message names the thread's goal, so the hook must too."""
    assert kb.holds(
        "user:message_hook(abnormal_thread_completion(rdf_gc_loop, exception('$aborted')), "
        "warning, [])"
    )


def test_json_text_gives_the_callbacks_every_float_back_exactly(kb):
    """The callbacks read long lists as JSON text (``json_text/2``), not a node at a time:
    each float must come back as the one Prolog held."""
    rng = np.random.default_rng(3)
    values = [*rng.normal(0, 10, 200), *rng.random(50) * 1e-9, 0.1, 1 / 3, 2.0, -0.0]
    rows = [["http://kbsearch.org/test#o1", "it's", list(values), [1, 0]]]
    text = kb.tell("kb_gateway:json_text(%p, J)", rows)["J"]
    assert json.loads(text) == rows
