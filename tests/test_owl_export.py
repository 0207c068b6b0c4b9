"""OWL export: rdflib parses it, owlready2 loads it, HermiT finds it consistent."""

import numpy as np
import owlready2
import pytest
import rdflib
from rdflib.namespace import OWL, RDF

from conftest import run_cli
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.kb import queries
from kbsearch.owl import export_owl

KBS = rdflib.Namespace("http://kbsearch.org/ontology#")
CLASSES = [
    "Shape",
    "ShapeFace",
    "Colour",
    "ObservedFace",
    "ObjectInScene",
    "Scene",
    "BeliefFactor",
    "PartialScene",
    "Pose",
    "Pose2D",
    "InspectionPoint",
    "Waypoint",
    "View",
    "Plan",
    "Navigate",
    "SenseViewCone",
    "ObserveFace",
]


def hermit_consistent(path) -> bool:
    world = owlready2.World()
    ontology = world.get_ontology(path.as_uri()).load()
    try:
        with ontology:
            owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)
    except owlready2.OwlReadyInconsistentOntologyError:
        return False
    return True


def test_cli_turtle_export_has_every_class():
    done = run_cli("export-owl", "--format", "turtle")
    assert done.returncode == 0, done.stderr
    graph = rdflib.Graph().parse(data=done.stdout, format="turtle")
    for name in CLASSES:
        assert (KBS[name], RDF.type, OWL.Class) in graph, name


def test_export_with_instances_is_consistent_for_hermit(kb, tmp_path):
    box = queries.shape_named(kb, "TargetBox")
    queries.create_object(kb, box, pose_from_2d(Pose2D(1.0, 2.0, 0.3)))
    out = tmp_path / "kb.owl"
    export_owl(kb, "xml", out)
    graph = rdflib.Graph().parse(out, format="xml")
    assert (None, RDF.type, KBS.ObjectInScene) in graph
    assert hermit_consistent(out)


def test_hermit_catches_an_inconsistent_abox(kb, tmp_path):
    # The control: a Shape that is also a Scene breaks the disjointness axiom.
    box = queries.shape_named(kb, "TargetBox")
    kb.tell("kb_abox_graph(G), rdf_assert(%p, rdf:type, kbs:'Scene', G)", box)
    out = tmp_path / "bad.owl"
    export_owl(kb, "xml", out)
    assert not hermit_consistent(out)


def test_unwritable_export_exits_2_and_leaves_nothing(tmp_path):
    target = tmp_path / "no-such-dir" / "kb.owl"
    done = run_cli("export-owl", "--out", str(target))
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "cannot write" in done.stderr
    assert not target.parent.exists()


def test_export_from_a_snapshot(kb, tmp_path):
    box = queries.shape_named(kb, "GreenCube")
    obj = queries.create_object(kb, box, pose_from_2d(Pose2D(4.0, 2.0, 0.0)))
    kb.save_snapshot(tmp_path / "kb.ttl")
    out = tmp_path / "kb.ttl.owl"
    done = run_cli("export-owl", "--load", str(tmp_path / "kb.ttl"), "--out", str(out))
    assert done.returncode == 0, done.stderr
    graph = rdflib.Graph().parse(out, format="xml")
    assert (rdflib.URIRef(obj), RDF.type, KBS.ObjectInScene) in graph
    assert list(tmp_path.glob(".*.tmp")) == []


@pytest.mark.parametrize("fmt", ["xml", "turtle"])
def test_export_reparses(kb, fmt):
    text = export_owl(kb, fmt)
    assert len(rdflib.Graph().parse(data=text, format=fmt)) > 500


@pytest.mark.parametrize("fmt", ["xml", "turtle"])
def test_the_export_of_a_snapshot_is_exactly_the_kb(kb, tmp_path, fmt):
    """Load, export, parse, compare: the file holds the KB's triples and no others."""
    from rdflib.compare import isomorphic

    from kbsearch.observations import ObservedFace
    from kbsearch.owl import ontology_graph

    box = queries.shape_named(kb, "TargetBox")
    obj = queries.create_object(kb, box, pose_from_2d(Pose2D(1.0, 2.0, 0.3)))
    corners = np.array([[1.0, 1.0, 0.0], [1.5, 1.0, 0.0], [1.5, 1.0, 0.4], [1.0, 1.0, 0.4]])
    face = queries.add_observed_face(kb, ObservedFace.from_corners("red", corners, False))
    queries.use_face(kb, face, obj)
    kb.save_snapshot(tmp_path / "kb.ttl")
    kb.reset()
    kb.load_snapshot(tmp_path / "kb.ttl")
    exported = rdflib.Graph().parse(data=export_owl(kb, fmt), format=fmt)
    assert isomorphic(exported, ontology_graph(kb))
    assert len(exported) == len(kb.ask("rdf_db:rdf(_, _, _)"))


def test_an_ill_typed_literal_in_a_snapshot_is_refused_with_its_line(kb, tmp_path):
    """Turtle text in an xsd:double used to be written unquoted by the export, which then
    held a triple that was never in the KB."""
    snapshot = tmp_path / "kb.ttl"
    snapshot.write_text(
        "@prefix kbs: <http://kbsearch.org/ontology#> .\n"
        "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
        '<http://kbsearch.org/abox#P_1> kbs:x "1.0 . <http://a> <http://b> <http://c>"'
        "^^xsd:double .\n"
    )
    done = run_cli("export-owl", "--load", str(snapshot), "--format", "turtle")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.strip().splitlines() == [
        f"kbsearch: error: cannot load snapshot: {snapshot}:3: the literal "
        '"1.0 . <http://a> <http://b> <http://c>" is not an xsd:double'
    ]
