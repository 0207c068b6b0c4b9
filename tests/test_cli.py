"""The command line: the REPL, and one-line errors with exit status 2."""

from conftest import ROOT, run_cli
from kbsearch.kb import queries


def test_repl_prints_every_shape(kb):
    done = run_cli("repl", stdin="forall(is_shape(S), (write(S), nl)).\n")
    assert done.returncode == 0, done.stderr
    printed = {line for line in done.stdout.splitlines() if line.startswith("http")}
    assert printed == set(queries.shapes(kb))


def test_repl_has_the_python_callbacks():
    done = run_cli(
        "repl",
        stdin="pose_fit([[0,0,0],[1,0,0],[0,1,0]], [[1,0,0],[2,0,0],[1,1,0]], "
        "pose(P, _), R), write(P), nl.\n",
    )
    assert done.returncode == 0, done.stderr
    assert "[1.0,0.0,0.0]" in done.stdout.replace(" ", "")


def test_repl_loads_a_snapshot(kb, tmp_path):
    box = queries.shape_named(kb, "TallPillar")
    from kbsearch.geometry import Pose2D, pose_from_2d

    obj = queries.create_object(kb, box, pose_from_2d(Pose2D(1.0, 1.0, 0.0)))
    kb.save_snapshot(tmp_path / "kb.ttl")
    done = run_cli(
        "repl",
        "--load",
        str(tmp_path / "kb.ttl"),
        stdin="forall(object_shape(O, _), (write(O), nl)).\n",
    )
    assert done.returncode == 0, done.stderr
    assert obj in done.stdout


def test_bad_snapshot_is_one_line_and_status_2(tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text("this is not turtle\n")
    done = run_cli("repl", "--load", str(bad), stdin="halt.\n")
    assert done.returncode == 2
    assert done.stderr.startswith("kbsearch: error: cannot load snapshot")
    assert done.stderr.count("\n") == 1
    assert "Traceback" not in done.stderr


def test_a_refused_shape_library_exits_2_every_time(tmp_path):
    """semweb's collector, busy with the refused library's triples, used to crash the process
    as pyswip cleaned Prolog up at exit (a segfault in about half the runs)."""
    (tmp_path / "odd.ttl").write_text(
        "@prefix kbs: <http://kbsearch.org/ontology#> .\n"
        "@prefix shape: <http://kbsearch.org/shapes#> .\n"
        "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
        'shape:Odd a kbs:Shape ; rdfs:label "Odd" ; kbs:hasFace shape:Odd_front .\n'
        "shape:Odd_front a kbs:ShapeFace ; kbs:width 0.3 ; kbs:height 0.4 .\n"
    )
    scenario = (ROOT / "sim/scenarios/paper/s1.yaml").read_text() + "shapes: [odd.ttl]\n"
    (tmp_path / "s.yaml").write_text(scenario)
    for _ in range(20):
        done = run_cli(
            "render", str(tmp_path / "s.yaml"), "--top", "--out", str(tmp_path / "m.png")
        )
        assert done.returncode == 2, done.stderr
        assert done.stderr.splitlines() == [
            f"kbsearch: error: {tmp_path / 'odd.ttl'}: shape Odd: face Odd_front has no colour"
        ]
