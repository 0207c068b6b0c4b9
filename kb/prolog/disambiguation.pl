:- module(kb_disambiguation,
          [ disambiguating_face/4,      % +Targets, +Distractors, -Face, -Placements
            disambiguating_face/5,      % +Targets, +Distractors, -Face, -Lacking, -Placements
            disambiguating_faces/3,     % +Targets, +Distractors, -Ranked
            face_observed_on/2,         % +Object, ?Face
            object_lacks_face/3         % +Distractor, +Object, +Face
          ]).

/** <module> The face that best tells the target apart

Given the candidate target objects (all of the target's shape, in one or
more poses) and the candidate distractors around them, the best
disambiguating face is the unobserved face of the target that the most
distractors lack (Section II.3 of the paper). The best face may be one
no camera can see (it faces a wall), so the others that some distractor
lacks are ranked after it. A distractor _lacks_ a face
of a target candidate when it has no face of the same colour and size in
the same place in the world, facing the same way. Seeing that face, or
seeing that it is not there, removes those distractors.

Only a _rival_ of a candidate counts: a distractor that stands where the
candidate stands (within reach of it) and that no scene holds beside it,
so that one of the two explains what was seen there. A distractor
elsewhere lacks every face of the candidate, and seeing one tells it
nothing; a face that only such distractors lack tells nothing either.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(poses, [point_distance/3, vector_dot/3]).
:- use_module(shapes, [face_colour/2, face_size/3, shapes_within_reach/4]).
:- use_module(scenes, [objects_share_a_scene/2]).
:- use_module(objects, [object_shape/2, object_pose/2, object_face_frame/3,
                           object_face_centre/4]).
:- use_module(observations, [face_used_by/2, observed_face_colour/2,
                                observed_face_centre/3]).

%   Two faces are in the same place when their centres are this close (m),
%   the cosine between their normals is at least this, and their sides
%   differ by at most this (m).
tolerance(position, 0.10).
tolerance(normal_cosine, 0.90).
tolerance(size, 0.05).

:- rdf_meta
    disambiguating_face(t, t, r, -),
    disambiguating_face(t, t, r, -, -),
    disambiguating_faces(t, t, -),
    face_observed_on(r, r),
    object_lacks_face(r, r, r).

%!  disambiguating_face(+Targets, +Distractors, -Face, -Placements) is semidet.
%!  disambiguating_face(+Targets, +Distractors, -Face, -Lacking, -Placements) is semidet.
%
%   Face is the shape face of the target that best tells the target apart:
%   unobserved on the target candidates, and lacked by the most
%   (candidate, distractor) pairs, Lacking in all. Ties go to the larger
%   face. Placements is a list Target-Pose, the world frame of Face for
%   each target candidate on which it is unobserved. Fails when no
%   unobserved face is lacked by any distractor.
%
%   @arg Targets     ObjectInScene individuals, all of one shape
%   @arg Distractors ObjectInScene individuals of other shapes
%   @error domain_error(one_target_shape, Targets) if Targets is empty or
%          mixes shapes.

disambiguating_face(Targets, Distractors, Face, Placements) :-
    disambiguating_face(Targets, Distractors, Face, _, Placements).

disambiguating_face(Targets, Distractors, Face, Lacking, Placements) :-
    disambiguating_faces(Targets, Distractors, [face(Face, Lacking, Placements)|_]).

%!  disambiguating_faces(+Targets, +Distractors, -Ranked) is det.
%
%   Ranked is a list face(Face, Lacking, Placements), the best first as
%   disambiguating_face/5 chooses, of every unobserved face of the target
%   that some distractor lacks. Empty when there is none.

disambiguating_faces(Targets, Distractors, Ranked) :-
    must_be(list(atom), Targets),
    must_be(list(atom), Distractors),
    target_shape(Targets, Shape),
    findall(T-D, ( member(T, Targets), member(D, Distractors), rival(T, D) ), Rivals),
    findall(score(Lacking, Area, Face),
            ( face_score(Shape, Rivals, Face, Lacking, Area),
              Lacking > 0
            ),
            Scores),
    sort(0, @>=, Scores, Best),
    findall(face(Face, Lacking, Placements),
            ( member(score(Lacking, _, Face), Best),
              face_placements(Targets, Rivals, Face, Placements)
            ),
            Ranked).

%   The targets on which Face is unobserved and lacked by a rival.
face_placements(Targets, Rivals, Face, Placements) :-
    findall(T-Pose,
            ( member(T, Targets),
              \+ face_observed_on(T, Face),
              once(( member(T-D, Rivals), object_lacks_face(D, T, Face) )),
              object_face_frame(T, Face, Pose)
            ),
            Placements).

%!  rival(+Target, +Distractor) is semidet.
%
%   Distractor stands within reach of Target, and no scene holds both.

rival(Target, Distractor) :-
    object_shape(Target, ST), object_pose(Target, PT),
    object_shape(Distractor, SD), object_pose(Distractor, PD),
    shapes_within_reach(ST, PT, SD, PD),
    \+ objects_share_a_scene(Target, Distractor).

target_shape(Targets, Shape) :-
    (   Targets = [First|_],
        object_shape(First, Shape),
        forall(member(T, Targets), object_shape(T, Shape))
    ->  true
    ;   throw(error(domain_error(one_target_shape, Targets), disambiguating_face/5))
    ).

face_score(Shape, Rivals, Face, Lacking, Area) :-
    kb_shapes:shape_face(Shape, Face),
    face_size(Face, W, H),
    Area is W*H,
    aggregate_all(count,
                  ( member(T-D, Rivals),
                    \+ face_observed_on(T, Face),
                    object_lacks_face(D, T, Face)
                  ),
                  Lacking).

%!  face_observed_on(+Object, ?Face) is nondet.
%
%   Face of Object's shape is explained by an observed face used by
%   Object: same colour, in the same place.

face_observed_on(Object, Face) :-
    object_face_centre(Object, Face, Centre, Normal),
    face_colour(Face, Colour),
    face_used_by(Observed, Object),
    observed_face_colour(Observed, Colour),
    observed_face_centre(Observed, Seen, SeenNormal),
    same_place(Centre, Normal, Seen, SeenNormal),
    !.

%!  object_lacks_face(+Distractor, +Object, +Face) is semidet.
%
%   Distractor has no face like Face of Object (same colour and size) in
%   the place that Face of Object has in the world.

object_lacks_face(Distractor, Object, Face) :-
    object_face_centre(Object, Face, Centre, Normal),
    face_colour(Face, Colour),
    face_size(Face, W, H),
    \+ ( object_face_centre(Distractor, Other, OtherCentre, OtherNormal),
         face_colour(Other, Colour),
         face_size(Other, OW, OH),
         same_size(W, H, OW, OH),
         same_place(Centre, Normal, OtherCentre, OtherNormal)
       ).

same_size(W, H, OW, OH) :-
    tolerance(size, Tol),
    (   abs(W-OW) =< Tol, abs(H-OH) =< Tol
    ->  true
    ;   abs(W-OH) =< Tol, abs(H-OW) =< Tol
    ).

same_place(Centre, Normal, OtherCentre, OtherNormal) :-
    tolerance(position, PosTol),
    tolerance(normal_cosine, CosTol),
    point_distance(Centre, OtherCentre, D),
    D =< PosTol,
    vector_dot(Normal, OtherNormal, Cos),
    Cos >= CosTol.
