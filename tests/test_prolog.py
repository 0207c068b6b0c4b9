"""The plunit suites beside each KB module, run in-process and under plain swipl."""

import subprocess

from kbsearch import resources


def test_plunit_suites_pass_under_plain_swipl():
    done = subprocess.run(
        ["swipl", "-g", "kb_test_all", "-t", "halt", str(resources.kb_dir() / "tests.pl")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert "tests passed" in done.stderr


def test_plain_swipl_loads_the_kb_for_browsing():
    done = subprocess.run(
        [
            "swipl",
            "-g",
            "aggregate_all(count, is_shape(_), N), write(N), nl",
            "-t",
            "halt",
            str(resources.kb_entry()),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert int(done.stdout.strip()) >= 8
    assert done.stderr == ""


def test_plunit_suites_pass_with_python_callbacks(kb):
    """With a mission's geometry, the suites that need the pose fit and the collision test
    (Algorithm 1) run too."""
    from kbsearch.kb import queries
    from kbsearch.kb.callbacks import GeometryContext

    mission = kb.with_geometry(GeometryContext.of(queries.shape_library(kb)))
    mission.consult(resources.kb_dir() / "tests.pl")
    assert mission.holds("kb_test_all")


def test_the_kbs_default_tolerances_are_the_table_in_python():
    from kbsearch.tolerances import KB

    done = subprocess.run(
        ["swipl", "-g", "forall(belief_option(O), (print(O), nl))", "-t", "halt"]
        + [str(resources.kb_entry())],
        capture_output=True,
        text=True,
        timeout=60,
    )
    defaults = {}
    for line in done.stdout.split():
        name, value = line.rstrip(")").split("(", 1)
        defaults[name] = value
    assert {name: float(defaults[name]) for name in KB} == KB
