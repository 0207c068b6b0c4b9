:- use_module(ontology, [kb_reset_abox/0]).
:- use_module(belief, [belief_reset/0]).

:- begin_tests(kb_matching, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

%   Half of TargetBox's front (red, at x = 0.25, facing +x), as seen from +x.
half_front(X, [[X,-0.15,0.0], [X,0.0,0.0], [X,0.0,0.4], [X,-0.15,0.4]]).

origin(pose([0.0,0.0,0.0], [1.0,0.0,0.0,0.0])).

%   A new ABox, with no faces seen: nothing indexed or remembered of earlier ones.
fresh :-
    kb_reset_abox,
    belief_reset.

seen(Colour, Corners, Face) :-
    observed_face_create(Colour, Corners, [complete(false)], Face).

test(other_colour_on_a_face_contradicts) :-
    half_front(0.25, C),
    seen(yellow, C, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

test(same_colour_agrees, fail) :-
    half_front(0.25, C),
    seen(red, C, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

test(seen_from_behind_says_nothing, fail) :-
    half_front(0.25, C),
    reverse(C, Behind),
    seen(yellow, Behind, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

test(off_the_plane_says_nothing, fail) :-
    half_front(0.45, C),
    seen(yellow, C, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

test(another_pose_is_not_contradicted, fail) :-
    half_front(0.25, C),
    seen(yellow, C, F),
    shape_contradicted(shape:'TargetBox', pose([2.0,0.0,0.0], [1.0,0.0,0.0,0.0]), [F]).

test(a_face_seen_again_and_again_outweighs_another_colour, [setup(fresh), fail]) :-
    half_front(0.25, C),
    seen(red, C, _), seen(red, C, _),
    seen(yellow, C, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

test(as_often_each_colour_still_contradicts, [setup(fresh)]) :-
    half_front(0.25, C),
    seen(red, C, _),
    seen(yellow, C, F),
    origin(Pose),
    shape_contradicted(shape:'TargetBox', Pose, [F]).

:- end_tests(kb_matching).
