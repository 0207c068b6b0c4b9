"""Typed Python wrappers of the KB's public predicates.

Each function takes the :class:`KnowledgeBase` and plain values, and returns
NamedTuples with numpy fields; the relations themselves are in kb/prolog/.
"""

from typing import NamedTuple

import numpy as np

from kbsearch.geometry import Pose
from kbsearch.kb.gateway import KnowledgeBase
from kbsearch.kb.terms import Compound
from kbsearch.observations import ObservedFace
from kbsearch.shapes import Shape, ShapeFace, ShapeLibrary


class Disambiguation(NamedTuple):
    """The face that best tells the target apart, and where it is for each candidate."""

    face: str
    lacking: int  # (target candidate, distractor) pairs that lack the face
    placements: dict[str, Pose]  # target candidate IRI -> face frame in the world


def pose_term(pose: Pose) -> Compound:
    """Return the Prolog term pose([X,Y,Z],[W,QX,QY,QZ]) of a pose."""
    return Compound("pose", (list(map(float, pose.position)), list(map(float, pose.quaternion))))


def term_pose(term: Compound) -> Pose:
    """Return the Pose of a Prolog pose/2 term."""
    position, quaternion = term.args
    return Pose(np.array(position, dtype=float), np.array(quaternion, dtype=float))


def shapes(kb: KnowledgeBase) -> list[str]:
    """Return the IRIs of every shape in the library."""
    return [s["S"] for s in kb.ask("is_shape(S)")]


def shape_named(kb: KnowledgeBase, name: str) -> str | None:
    """Return the IRI of the shape labelled ``name``, or None."""
    solution = kb.ask_one("shape_name(S, %p)", name)
    return solution["S"] if solution else None


def shape_faces(kb: KnowledgeBase, shape: str) -> list[ShapeFace]:
    """Return the faces of a shape."""
    rows = kb.ask(
        "shape_face(%p, F), face_colour(F, C), face_size(F, W, H), face_placement(F, P)", shape
    )
    return [ShapeFace(r["F"], r["C"], r["W"], r["H"], term_pose(r["P"])) for r in rows]


def shape_library(kb: KnowledgeBase) -> ShapeLibrary:
    """Return every shape of the library, by name, as plain values."""
    rows = kb.ask("shape_name(S, N)")
    return {
        r["N"]: Shape(r["N"], r["S"], tuple(sorted(shape_faces(kb, r["S"]), key=lambda f: f.iri)))
        for r in rows
    }


def palette(kb: KnowledgeBase) -> dict[str, str]:
    """Return the palette: colour name -> '#rrggbb'."""
    return {r["C"]: r["H"] for r in kb.ask("colour_rgb(C, H)")}


def create_object(kb: KnowledgeBase, shape: str, pose: Pose) -> str:
    """Assert an ObjectInScene of ``shape`` at ``pose``; return its IRI."""
    return kb.tell("object_create(%p, %p, O)", shape, pose_term(pose))["O"]


def add_observed_face(kb: KnowledgeBase, face: ObservedFace) -> str:
    """Assert an ObservedFace; return its IRI."""
    options = [Compound("complete", (bool(face.complete),))]
    return kb.tell("observed_face_create(%p, %p, %p, F)", face.colour, face.corners, options)["F"]


def use_face(kb: KnowledgeBase, face: str, obj: str) -> None:
    """Record that object ``obj`` explains observed face ``face``."""
    kb.tell("observed_face_use(%p, %p)", face, obj)


def disambiguating_face(
    kb: KnowledgeBase, targets: list[str], distractors: list[str]
) -> Disambiguation | None:
    """Return the unobserved target face that the most distractors lack, or None."""
    ranked = disambiguating_faces(kb, targets, distractors)
    return ranked[0] if ranked else None


def disambiguating_faces(
    kb: KnowledgeBase, targets: list[str], distractors: list[str]
) -> list[Disambiguation]:
    """Every unobserved target face that some distractor lacks, the best first."""
    solution = kb.ask_one("disambiguating_faces(%p, %p, R)", targets, distractors)
    return [
        Disambiguation(
            str(face.args[0]),
            int(face.args[1]),
            {pair.args[0]: term_pose(pair.args[1]) for pair in face.args[2]},
        )
        for face in solution["R"]
    ]


def store_plan(kb: KnowledgeBase, plan: Compound) -> str:
    """Assert a search plan, a ``plan/5`` term (kb/prolog/plans.pl), as a kbs:Plan; return
    its IRI."""
    return kb.tell("plan_assert(%p, P)", plan)["P"]
