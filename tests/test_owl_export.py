"""OWL export: rdflib parses it, owlready2 loads it, HermiT finds it consistent."""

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
