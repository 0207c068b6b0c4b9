:- module(kb_objects,
          [ object_create/3,            % +Shape, +Pose, -Object
            is_object/1,                % ?Object
            object_shape/2,             % ?Object, ?Shape
            object_pose/2,              % ?Object, -Pose
            object_delete/1,            % +Object
            object_face_frame/3,        % +Object, ?Face, -WorldPose
            object_face_corners/3,      % +Object, ?Face, -Corners
            object_face_centre/4        % +Object, ?Face, -Centre, -Normal
          ]).

/** <module> Hypothesised objects

An ObjectInScene is a Shape at a 6D pose in the world. Scenes (see
kb_scenes) hold such objects; the same object individual can be shared by
several scenes. The relations here place an object's faces in the world.
An object's pose never changes, so it is read from its triples once and
kept as a term (the matching reads poses hundreds of times a face).
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2]).
:- use_module(ontology, [kb_new_individual/2, kb_abox_graph/1]).
:- use_module(poses, [pose_compose/3, pose_apply/3, pose_rotate/3,
                         rdf_pose/2, rdf_assert_pose/2]).
:- use_module(shapes, [is_shape/1, shape_face/2, face_placement/2,
                          face_corners/2]).

:- dynamic pose_term/2.                % Object, Pose: its pose, read once

%   The poses kept as terms go with the ABox.
kb_ontology:abox_reset_hook :-
    retractall(pose_term(_, _)).

:- rdf_meta
    object_create(r, +, -),
    object_delete(r),
    object_shape(r, r),
    object_face_frame(r, r, -),
    object_face_corners(r, r, -),
    object_face_centre(r, r, -, -).

%!  object_create(+Shape, +Pose, -Object) is det.
%
%   Assert a new ObjectInScene of Shape at Pose (object frame in the
%   world).
%
%   @error existence_error(shape, Shape) if Shape is not in the library.

object_create(Shape, Pose, Object) :-
    must_be(atom, Shape),
    (   is_shape(Shape)
    ->  true
    ;   throw(error(existence_error(shape, Shape), object_create/3))
    ),
    kb_abox_graph(Graph),
    kb_new_individual(kbs:'ObjectInScene', Object),
    rdf_assert(Object, kbs:hasShape, Shape, Graph),
    rdf_assert_pose(Pose, Node),
    rdf_assert(Object, kbs:hasPose, Node, Graph).

%!  is_object(?Object) is nondet.

is_object(Object) :-
    rdf(Object, rdf:type, kbs:'ObjectInScene').

%!  object_shape(?Object, ?Shape) is nondet.

object_shape(Object, Shape) :-
    rdf(Object, kbs:hasShape, Shape),
    rdf(Object, rdf:type, kbs:'ObjectInScene').

%!  object_pose(?Object, -Pose) is nondet.
%
%   Pose is the object frame of Object in the world.

object_pose(Object, Pose) :-
    rdf(Object, rdf:type, kbs:'ObjectInScene'),
    (   pose_term(Object, Pose0)
    ->  true
    ;   rdf(Object, kbs:hasPose, Node),
        rdf_pose(Node, Pose0),
        assertz(pose_term(Object, Pose0))
    ),
    Pose = Pose0.

%!  object_delete(+Object) is det.
%
%   Remove Object, its pose and every triple about it.

object_delete(Object) :-
    (   rdf(Object, kbs:hasPose, Pose)
    ->  rdf_retractall(Pose, _, _)
    ;   true
    ),
    rdf_retractall(Object, _, _),
    retractall(pose_term(Object, _)).

%!  object_face_frame(+Object, ?Face, -WorldPose) is nondet.
%
%   WorldPose is the frame of Face of Object's shape in the world.

object_face_frame(Object, Face, WorldPose) :-
    object_shape(Object, Shape),
    object_pose(Object, ObjectPose),
    shape_face(Shape, Face),
    face_placement(Face, FacePose),
    pose_compose(ObjectPose, FacePose, WorldPose).

%!  object_face_corners(+Object, ?Face, -Corners) is nondet.
%
%   Corners are the world corners of Face of Object, counter-clockwise as
%   seen from outside.

object_face_corners(Object, Face, Corners) :-
    object_shape(Object, Shape),
    object_pose(Object, ObjectPose),
    shape_face(Shape, Face),
    face_corners(Face, Local),
    maplist(pose_apply(ObjectPose), Local, Corners).

%!  object_face_centre(+Object, ?Face, -Centre, -Normal) is nondet.
%
%   Centre and outward unit Normal of Face of Object, in the world.

object_face_centre(Object, Face, Centre, Normal) :-
    object_face_frame(Object, Face, Frame),
    Frame = pose(Centre, _),
    pose_rotate(Frame, [0.0, 0.0, 1.0], Normal).
