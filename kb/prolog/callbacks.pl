:- module(kb_callbacks,
          [ pose_fit/4,                 % +ModelCorners, +ObservedCorners, -Pose, -Residual
            shapes_collide/4,           % +ShapeA, +PoseA, +ShapeB, +PoseB
            disc_collides/4,            % +Shape, +Pose, +Point, +Radius
            free_space_overlap/3,       % +Shape, +Pose, -Fraction
            predicted_visible_faces/3,  % +CameraPose, +Objects, -Faces
            objects_in_view/3,          % +CameraPose, +Objects, -InView
            callbacks_registered/0
          ]).

/** <module> The numeric callbacks that Python provides

Python registers its numeric routines as foreign predicates in this
module (kbsearch.kb.callbacks). The rest of the KB calls only the
documented wrappers below, never the foreign predicates themselves. Under
plain `swipl kb/kbsearch.pl` there are no callbacks, and a wrapper raises
an existence error that says how to get them.

A Python exception inside a callback cannot cross into Prolog: the
callback fails, and the Python gateway raises the recorded exception
after the query.
*/

:- use_module(library(error), [must_be/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(gateway, [json_text/2]).

:- multifile prolog:message//1.

%!  callbacks_registered is semidet.
%
%   True when Python has registered the numeric callbacks.

callbacks_registered :-
    current_predicate(kb_callbacks:py_pose_fit/4),
    current_predicate(kb_callbacks:py_collide/6).

%!  pose_fit(+ModelCorners, +ObservedCorners, -Pose, -Residual) is semidet.
%
%   Pose is the rigid transform, by SVD (Kabsch), that best maps the
%   points ModelCorners (object frame) onto ObservedCorners (world), and
%   Residual is the root-mean-square distance (m) left after it. Both
%   lists hold [X,Y,Z] points, in corresponding order.
%
%   @error existence_error(kbsearch_callback, py_pose_fit/4) without Python.

pose_fit(ModelCorners, ObservedCorners, pose([X,Y,Z], [W,QX,QY,QZ]), Residual) :-
    must_be(list, ModelCorners),
    must_be(list, ObservedCorners),
    require_callback(py_pose_fit/4),
    json_text(ModelCorners, Model),
    json_text(ObservedCorners, Observed),
    py_pose_fit(Model, Observed, Values, Residual),
    Values = [X,Y,Z,W,QX,QY,QZ].

%!  shapes_collide(+ShapeA, +PoseA, +ShapeB, +PoseB) is semidet.
%
%   The two shapes, at their world poses, overlap (python-fcl, on solids
%   built once per shape; touching is not overlapping).

shapes_collide(ShapeA, pose(PA, QA), ShapeB, pose(PB, QB)) :-
    require_callback(py_collide/6),
    py_collide(ShapeA, PA, QA, ShapeB, PB, QB).

%!  disc_collides(+Shape, +Pose, +Point, +Radius) is semidet.
%
%   A robot footprint of Radius (m) centred at Point = [X,Y] overlaps the
%   shape at Pose.

disc_collides(Shape, pose(P, Q), [X, Y], Radius) :-
    require_callback(py_disc_collides/6),
    py_disc_collides(Shape, P, Q, X, Y, Radius).

%!  free_space_overlap(+Shape, +Pose, -Fraction) is det.
%
%   Fraction (0..1) of the shape's volume at Pose that the voxel map has
%   seen to be free; 0 before there is a map.

free_space_overlap(Shape, pose(P, Q), Fraction) :-
    require_callback(py_free_overlap/4),
    py_free_overlap(Shape, P, Q, Fraction).

%!  predicted_visible_faces(+CameraPose, +Objects, -Faces) is det.
%
%   Faces is a list of [Object, Face] pairs: the faces that a camera at
%   CameraPose (OpenCV axes, world frame) must see completely, by a
%   z-buffer over all of Objects and the map's occupied voxels. Objects is
%   a list of o(Object, Shape, Pose).

predicted_visible_faces(pose(P, Q), Objects, Faces) :-
    require_callback(py_visible_faces/4),
    object_rows(Objects, Rows),
    py_visible_faces(P, Q, Rows, Faces).

%!  objects_in_view(+CameraPose, +Objects, -InView) is det.
%
%   InView lists those of Objects, o(Object, Shape, Pose) terms, that may
%   be in the view of a camera at CameraPose (a bounding-sphere test).

objects_in_view(pose(P, Q), Objects, InView) :-
    require_callback(py_in_view/4),
    object_rows(Objects, Rows),
    py_in_view(P, Q, Rows, InView).

%   object_rows(+Objects, -Json): the objects as [Object, Shape, P, Q]
%   rows, in JSON (a view holds many objects; see json_text/2).
object_rows(Objects, Json) :-
    maplist(object_row, Objects, Rows),
    json_text(Rows, Json).

object_row(o(Object, Shape, pose(P, Q)), [Object, Shape, P, Q]).

require_callback(Name/Arity) :-
    (   current_predicate(kb_callbacks:Name/Arity)
    ->  true
    ;   throw(error(existence_error(kbsearch_callback, Name/Arity), _))
    ).

prolog:message(error(existence_error(kbsearch_callback, PI), _)) -->
    [ 'The Python callback ~w is not registered: '-[PI],
      'start the KB with `kbsearch repl` rather than plain swipl' ].
