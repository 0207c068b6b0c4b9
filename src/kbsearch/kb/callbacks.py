"""The numerics Prolog calls: registered as foreign predicates in ``kb_callbacks``.

Each callback takes pyswip terms and unifies its output arguments; it never
queries Prolog. The gateway wraps each one so that an exception is recorded
and raised in Python after the query instead of being swallowed. The Prolog
wrappers with their documentation are in kb/prolog/callbacks.pl.

The geometry callbacks read a :class:`GeometryContext`: the shape library,
its FCL solids, the voxel map and the camera model of the mission. Prolog is
one per process and so are its registered callbacks; each query sets the
context of the KB handle that runs it, and the callbacks read that one.
"""

import json
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pyswip.easy import Atom

from kbsearch.collision import ShapeCollider, shape_columns
from kbsearch.geometry import Pose, quaternion_to_matrix, rigid_fit
from kbsearch.robot import DEFAULT_ROBOT, Intrinsics
from kbsearch.shapes import Shape
from kbsearch.tolerances import KB
from kbsearch.visibility import OccluderView, in_view_cone, predicted_faces


@dataclass(frozen=True)
class GeometryContext:
    """What the geometry callbacks need: the shapes by IRI, their FCL solids, the voxel
    map (None before any) and the camera model. A mission builds one and hands it to its
    KB handle (:meth:`KnowledgeBase.with_geometry`)."""

    shapes: dict[str, Shape] = field(default_factory=dict)
    collider: ShapeCollider | None = None
    voxels: object | None = None  # a kbsearch.mapping.VoxelMap
    intrinsics: Intrinsics = field(default_factory=DEFAULT_ROBOT.intrinsics)

    @classmethod
    def of(cls, library: dict[str, Shape], voxels=None, intrinsics: Intrinsics | None = None):
        """The context of a shape library (by name), a map and a camera (default: the
        default robot's)."""
        shapes = {shape.iri: shape for shape in library.values()}
        return cls(shapes, ShapeCollider(shapes), voxels, intrinsics or DEFAULT_ROBOT.intrinsics())


def _text(term) -> str:
    return term.value if isinstance(term, Atom) else str(term)


def _rows(text) -> list:
    """The rows of a JSON text that Prolog wrote (``json_text/2``)."""
    return json.loads(text.decode() if isinstance(text, bytes) else str(text))


def _pose(position, quaternion) -> Pose:
    return Pose(np.asarray(position, dtype=float), np.asarray(quaternion, dtype=float))


def py_pose_fit(model, observed, pose_out, residual_out) -> bool:
    """Fit a rigid pose by SVD; unify [X,Y,Z,QW,QX,QY,QZ] and the RMS residual (m)
    (``model`` and ``observed``: lists of [X,Y,Z] points, in JSON)."""
    fit = rigid_fit(np.asarray(_rows(model), dtype=float), np.asarray(_rows(observed), dtype=float))
    pose_out.unify([float(v) for v in (*fit.pose.position, *fit.pose.quaternion)])
    residual_out.unify(float(fit.residual))
    return True


def make_callbacks(current: Callable[[], GeometryContext]) -> dict:
    """Return name -> (function, arity) of every callback; each reads the geometry of the
    query it serves from ``current()``."""

    last_view: list[OccluderView] = []  # the last camera's: a view asks for many scenes'

    def occluders_from(context: GeometryContext, camera: Pose) -> OccluderView:
        """The map's occupied voxels as ``camera`` sees them, made once per view."""
        occupied = context.voxels.occupied_centres()
        if not (last_view and last_view[0].made_for(camera, context.intrinsics, occupied)):
            last_view[:] = [OccluderView(camera, context.intrinsics, occupied)]
        return last_view[0]

    def py_collide(shape_a, position_a, quaternion_a, shape_b, position_b, quaternion_b):
        """Succeed when the two posed shapes overlap (FCL)."""
        return current().collider.collide(
            _text(shape_a),
            _pose(position_a, quaternion_a),
            _text(shape_b),
            _pose(position_b, quaternion_b),
        )

    def py_disc_collides(shape, position, quaternion, x, y, radius):
        """Succeed when a robot disc of ``radius`` at (x, y) overlaps the posed shape."""
        return current().collider.disc_collides(
            _text(shape), _pose(position, quaternion), np.array([float(x), float(y)]), float(radius)
        )

    def py_free_overlap(shape, position, quaternion, fraction_out):
        """Unify the share of the shape's volume that the map has seen to be free."""
        context = current()
        voxels = context.voxels
        if voxels is None:
            fraction_out.unify(0.0)
            return True
        pose = _pose(position, quaternion)
        columns = shape_columns(context.shapes[_text(shape)])
        rotation = quaternion_to_matrix(pose.quaternion)
        fraction_out.unify(voxels.free_share(columns, rotation, pose.position))
        return True

    def py_visible_faces(position, quaternion, objects, faces_out):
        """Unify [[Object, Face], ...]: the faces the camera at the pose must see whole
        (``objects``: [Object, Shape, P, Q] rows, in JSON)."""
        context, camera = current(), _pose(position, quaternion)
        posed, names = [], []
        for obj, shape, obj_position, obj_quaternion in _rows(objects):
            s = context.shapes[shape]
            posed.append((s, _pose(obj_position, obj_quaternion)))
            names.append((obj, s))
        occluders = None
        if context.voxels is not None:
            occluders = occluders_from(context, camera)
        seen = predicted_faces(camera, context.intrinsics, posed, occluders)
        faces_out.unify([[Atom(names[i][0]), Atom(names[i][1].faces[j].iri)] for i, j in seen])
        return True

    def py_in_view(position, quaternion, objects, out):
        """Unify the list of those objects that may be in the camera's view (``objects``:
        [Object, Shape, P, Q] rows, in JSON)."""
        context, camera = current(), _pose(position, quaternion)
        inside = []
        for obj, shape, obj_position, obj_quaternion in _rows(objects):
            s = context.shapes[shape]
            pose = _pose(obj_position, obj_quaternion)
            if in_view_cone(camera, context.intrinsics, s, pose, KB["view_range"]):
                inside.append(Atom(obj))
        out.unify(inside)
        return True

    return {
        "py_in_view": (py_in_view, 4),
        "py_pose_fit": (py_pose_fit, 4),
        "py_collide": (py_collide, 6),
        "py_disc_collides": (py_disc_collides, 6),
        "py_free_overlap": (py_free_overlap, 4),
        "py_visible_faces": (py_visible_faces, 4),
    }
