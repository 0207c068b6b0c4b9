"""The shape library through the Python wrappers, and its refusals."""

import numpy as np
import pytest

from kbsearch.errors import ShapeLibraryError
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.kb import queries
from kbsearch.observations import ObservedFace

PREFIXES = """@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix kbs: <http://kbsearch.org/ontology#> .
@prefix x: <http://example.org/extra#> .
"""
FACE = """x:F a kbs:ShapeFace ; kbs:hasColour kbs:Red ; kbs:width {w} ; kbs:height 0.4e0 ;
    kbs:hasPlacement x:P .
x:P a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .
"""


def test_faces_are_typed_and_placed(kb):
    box = queries.shape_named(kb, "TargetBox")
    faces = {f.iri.rsplit("_", 1)[1]: f for f in queries.shape_faces(kb, box)}
    assert set(faces) == {"front", "back", "left", "right", "top"}
    front = faces["front"]
    assert (front.colour, front.width, front.height) == ("red", 0.3, 0.4)
    np.testing.assert_allclose(front.placement.position, [0.25, 0.0, 0.2])


def test_scenario_shapes_are_added(kb, tmp_path):
    extra = tmp_path / "extra.ttl"
    extra.write_text(
        PREFIXES
        + 'x:Plank a kbs:Shape ; rdfs:label "Plank" ; kbs:hasFace x:F .\n'
        + FACE.format(w="0.9e0")
    )
    kb.load_shapes(extra)
    assert queries.shape_named(kb, "Plank") is not None


def test_zero_width_is_refused_naming_file_shape_and_reason(kb, tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text(PREFIXES + "x:Plank a kbs:Shape ; kbs:hasFace x:F .\n" + FACE.format(w="0.0e0"))
    with pytest.raises(ShapeLibraryError) as caught:
        kb.load_shapes(bad)
    message = str(caught.value)
    assert str(bad) in message and "shape Plank" in message and "width" in message
    assert queries.shape_named(kb, "Plank") is None


def test_disambiguating_face_for_the_twin(kb):
    box = queries.shape_named(kb, "TargetBox")
    twin = queries.shape_named(kb, "TwinOrange")
    pose = pose_from_2d(Pose2D(3.0, 2.0, 0.0))
    target = queries.create_object(kb, box, pose)
    distractor = queries.create_object(kb, twin, pose)
    front = [
        [3.25, -0.15 + 2, 0.0],
        [3.25, 0.15 + 2, 0.0],
        [3.25, 0.15 + 2, 0.4],
        [3.25, -0.15 + 2, 0.4],
    ]
    seen = queries.add_observed_face(kb, ObservedFace.from_corners("red", front))
    for obj in (target, distractor):
        queries.use_face(kb, seen, obj)
    answer = queries.disambiguating_face(kb, [target], [distractor])
    assert answer.face.endswith("TargetBox_right")
    assert answer.lacking == 1
    np.testing.assert_allclose(answer.placements[target].position, [3.0, 1.85, 0.2], atol=1e-9)


def test_no_disambiguating_face_without_distractors(kb):
    box = queries.shape_named(kb, "TargetBox")
    target = queries.create_object(kb, box, pose_from_2d(Pose2D(3.0, 2.0, 0.0)))
    assert queries.disambiguating_face(kb, [target], []) is None


def test_only_the_green_cube_looks_the_same_turned_half_round(kb):
    turns = {
        name: [
            round(r["T"], 3) for r in kb.ask(f"rdf_global_id(shape:'{name}', S), shape_turn(S, T)")
        ]
        for name in ("GreenCube", "TargetBox", "TwinBlueFront", "LongCrate")
    }
    assert turns == {"GreenCube": [3.142], "TargetBox": [], "TwinBlueFront": [], "LongCrate": []}


def test_points_in_posed_boxes_are_those_every_box_tests_at_once():
    """``inside_boxes`` tests each box on the points within its reach only; the answer
    is that of testing every point in every box, on the boxes' sides too."""
    from kbsearch.geometry import quaternion_to_matrix
    from kbsearch.shapes import inside_boxes

    rng = np.random.default_rng(7)
    for _ in range(100):
        k = int(rng.integers(1, 30))
        lo, hi = -rng.uniform(0.05, 0.6, (k, 3)), rng.uniform(0.05, 0.6, (k, 3))
        yaws = rng.uniform(-np.pi, np.pi, k)
        rotation = np.array(
            [quaternion_to_matrix([np.cos(a / 2), 0, 0, np.sin(a / 2)]) for a in yaws]
        )
        position = np.column_stack([rng.uniform(0, 5, (k, 2)), rng.uniform(0, 0.5, k)])
        cells = np.argwhere(rng.random((50, 40)) < 0.5)
        points = np.column_stack([(cells + 0.5) * 0.1, np.full(len(cells), 0.15)])
        sides = position + np.einsum(
            "kde,ke->kd", rotation, np.column_stack([lo[:, 0], hi[:, 1], lo[:, 2]])
        )
        points = np.vstack([points, sides])
        local = np.einsum("knd,kde->kne", points[None] - position[:, None], rotation)
        every = ((local >= lo[:, None]) & (local <= hi[:, None])).all(axis=2).any(axis=0)
        assert (inside_boxes(points, (lo, hi, rotation, position)) == every).all()
