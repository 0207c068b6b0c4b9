:- use_module(ontology, [kb_reset_abox/0]).
:- use_module(scenes, [factor_assert/1]).

:- begin_tests(kb_disambiguation, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

:- use_module(library(semweb/rdf11)).

place(Shape, X, Y, Yaw, Object) :-
    rdf_global_id(shape:Shape, S),
    pose2d_pose(pose2d(X, Y, Yaw), P),
    object_create(S, P, Object).

%   The red front of a TargetBox at (2, 3), seen and used by every
%   candidate that has a red face there.
seen_front(Objects) :-
    rdf_global_id(shape:'TargetBox_front', F),
    Objects = [T|_],
    object_face_corners(T, F, Corners),
    observed_face_create(red, Corners, [], Seen),
    forall(member(O, Objects), observed_face_use(Seen, O)).

test(right_face_tells_twins_and_posts_apart, [Face, Lacking] == [Right, 2]) :-
    rdf_global_id(shape:'TargetBox_right', Right),
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinOrange', 2.0, 3.0, 0.0, D1),
    place('RedPost', 2.1, 3.0, 0.0, D2),      % fronts coincide at x = 2.25
    seen_front([T, D1, D2]),
    disambiguating_face([T], [D1, D2], Face, Lacking, _).

test(placement_is_in_the_world) :-
    rdf_global_id(shape:'TargetBox_right', Right),
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinOrange', 2.0, 3.0, 0.0, D1),
    disambiguating_face([T], [D1], Right, [T-pose([X,Y,Z], _)]),
    abs(X-2.0) < 1.0e-6, abs(Y-2.85) < 1.0e-6, abs(Z-0.2) < 1.0e-6.

test(observed_face_is_not_chosen, fail) :-
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinBlueFront', 2.0, 3.0, 0.0, D),
    seen_front([T]),
    disambiguating_face([T], [D], _, _).

test(unobserved_front_tells_blue_twin_apart, Face == Front) :-
    rdf_global_id(shape:'TargetBox_front', Front),
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinBlueFront', 2.0, 3.0, 0.0, D),
    disambiguating_face([T], [D], Face, _).

test(each_target_pose_counts_the_rivals_that_stand_there, Lacking == 2) :-
    place('TargetBox', 2.0, 3.0, 0.0, T1),
    place('TargetBox', 4.0, 3.0, pi, T2),
    place('TwinOrange', 2.0, 3.0, 0.0, D1),
    place('TwinOrange', 4.0, 3.0, pi, D2),
    disambiguating_face([T1, T2], [D1, D2], _, Lacking, Placements),
    length(Placements, 2).

test(a_distractor_elsewhere_tells_nothing, Ranked == []) :-
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinOrange', 6.0, 3.0, 0.0, D),
    disambiguating_faces([T], [D], Ranked).

%   The blue twin's rival stands where the target stands, and the orange
%   one beside it in the same scene: only the front (red, where the blue
%   twin's is blue) tells them apart, and only on that target.
test(a_neighbour_in_the_same_scene_is_no_rival, Ranked == [face(Front, 1, [T-Pose])]) :-
    rdf_global_id(shape:'TargetBox_front', Front),
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinBlueFront', 2.0, 3.0, 0.0, Blue),
    place('TwinOrange', 2.0, 3.5, 0.0, Orange),
    msort([T, Orange], S1),
    msort([Blue, Orange], S2),
    factor_assert([S1, S2]),
    object_face_frame(T, Front, Pose),
    disambiguating_faces([T], [Blue, Orange], Ranked).

test(faces_ranked_best_first) :-
    rdf_global_id(shape:'TargetBox_right', Right),
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('TwinOrange', 2.0, 3.0, 0.0, D1),
    place('RedPost', 2.1, 3.0, 0.0, D2),
    seen_front([T, D1, D2]),
    disambiguating_faces([T], [D1, D2], Ranked),
    Ranked = [face(Right, 2, [T-_]), face(Next, N, _)|_],
    Next \== Right,
    N >= 1, N =< 2,
    findall(L, member(face(_, L, _), Ranked), Ls),
    msort(Ls, Ascending),
    reverse(Ascending, Ls).

test(no_face_lacked_ranks_none, Ranked == []) :-
    place('TargetBox', 2.0, 3.0, 0.0, T),
    disambiguating_faces([T], [], Ranked).

test(mixed_target_shapes, error(domain_error(one_target_shape, _))) :-
    place('TargetBox', 2.0, 3.0, 0.0, T),
    place('RedPost', 2.0, 3.0, 0.0, D),
    disambiguating_face([T, D], [], _, _).

:- end_tests(kb_disambiguation).
