:- use_module(ontology, [kb_reset_abox/0]).
:- use_module(belief, [belief_reset/0, belief_configure/1, belief_option/1,
                       belief_exact/0, unexplained_face/1]).
:- use_module(observations, [face_used_by/2, is_observed_face/1]).
:- use_module(shapes, [face_corners/2, shape_face/2]).
:- use_module(poses, [pose2d_pose/2, pose_apply/3]).
:- use_module(callbacks, [callbacks_registered/0]).

/*  Algorithm 1, one view at a time, through belief_add_view/3. The tests
    that match faces to shapes need the pose fit and the collision test,
    which only Python provides: they run in-process under pytest.
*/

fresh :-
    kb_reset_abox,
    belief_reset.

%   A camera at (0.5, 0.5) that looks out of the AoI (towards -x): it sees
%   no object, so visibility prunes nothing.
away(pose([0.5,0.5,0.55], [0.5,-0.5,-0.5,0.5])).

%   The world corners of Shape's Face (its local name) with the object at
%   (X, Y, Yaw).
seen(Shape, Local, X-Y-Yaw, Options, face(Colour, Corners, Options)) :-
    once(seen_(Shape, Local, X-Y-Yaw, Colour, Corners)).

seen_(Shape, Local, X-Y-Yaw, Colour, Corners) :-
    atom_concat(Shape, '_', Prefix),
    atom_concat(Prefix, Local, Name),
    rdf_global_id(shape:Name, Face),
    rdf_global_id(shape:Shape, ShapeIRI),
    shape_face(ShapeIRI, Face),
    face_colour(Face, Colour),
    face_corners(Face, Model),
    pose2d_pose(pose2d(X, Y, Yaw), Pose),
    maplist(pose_apply(Pose), Model, Corners).

view(Faces, Update) :-
    away(Camera),
    belief_add_view(Faces, Camera, Update0),
    Update = Update0.

:- begin_tests(kb_scenes, [setup(fresh), cleanup(fresh)]).

test(a_face_of_an_unknown_colour_is_refused_and_the_others_kept,
     [ setup(fresh), Asserted-Refused == 1-1 ]) :-
    Corners = [[1.0,1.0,0.0], [1.5,1.0,0.0], [1.5,1.0,0.4], [1.0,1.0,0.4]],
    view([ face(ultraviolet, Corners, [complete(false)]),
           face(red, Corners, [complete(false)]) ],
         view(Faces, Messages, 0, 0, 0)),
    length(Faces, Asserted),
    length(Messages, Refused).

test(faces_seen_in_part_make_no_scene, [ setup(fresh), N == 0 ]) :-
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(false)], F),
    view([F], view([_], [], 0, 0, N)).

test(a_shared_face_gives_one_scene_per_shape,
     [ condition(callbacks_registered), setup(fresh), N == 3 ]) :-
    %   TargetBox's green side is also TwinOrange's and TwinBlueFront's.
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], F),
    view([F], view([_], [], 0, _, N)).

test(the_same_face_again_joins_the_object_it_is_of,
     [ condition(callbacks_registered), setup(fresh), Users == 3 ]) :-
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], F),
    view([F], view(_, _, 0, _, 3)),
    view([F], view([Second], _, 0, _, 3)),
    aggregate_all(count, face_used_by(Second, _), Users).

test(a_telling_face_leaves_one_scene,
     [ condition(callbacks_registered), setup(fresh), Located == yes ]) :-
    %   TwinOrange shares the red front too; only TargetBox has the yellow right.
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], Left),
    seen('TargetBox', front, 2.0-3.0-0.0, [complete(true)], Front),
    seen('TargetBox', right, 2.0-3.0-0.0, [complete(true)], Right),
    view([Left], _),
    view([Front], view(_, _, 0, _, 2)),
    view([Right], view(_, _, 0, _, 1)),
    (   target_location(shape:'TargetBox', _)
    ->  Located = yes
    ;   Located = no
    ).

test(a_face_no_shape_has_is_unexplained_and_keeps_the_scenes,
     [ condition(callbacks_registered), setup(fresh), N == 3 ]) :-
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], F),
    view([F], _),
    Odd = [[6.0,1.0,0.0], [6.9,1.0,0.0], [6.9,1.0,0.1], [6.0,1.0,0.1]],
    view([face(red, Odd, [complete(true)])], view([Seen], [], 1, _, N)),
    unexplained_face(Seen).

test(two_objects_in_one_place_are_no_scene,
     [ condition(callbacks_registered), setup(fresh), N == 3 ]) :-
    %   A second TargetBox half a width beside the first overlaps it in every
    %   scene: no scene takes it in.
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], F),
    seen('TargetBox', left, 2.25-3.0-0.0, [complete(true)], G),
    view([F], _),
    view([G], view(_, _, 1, _, N)).

test(the_cap_drops_scenes_and_says_so,
     [ condition(callbacks_registered), setup(fresh),
       cleanup(belief_configure([max_scenes(500)])) ]) :-
    belief_configure([max_scenes(2)]),
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], F),
    view([F], view(_, _, 0, _, 2)),
    \+ belief_exact.

test(reset_forgets_the_flags, [ condition(callbacks_registered), setup(fresh) ]) :-
    Odd = [[6.0,1.0,0.0], [6.9,1.0,0.0], [6.9,1.0,0.1], [6.0,1.0,0.1]],
    view([face(red, Odd, [complete(true)])], view(_, _, 1, _, _)),
    belief_reset,
    \+ unexplained_face(_),
    belief_exact.

test(ways_that_combine_freely_are_separate_factors,
     Parts == [[[a]], [[b1], [b2]], [[c1], [c2], [c3]]]) :-
    findall(Way, ( member(B, [b1, b2]), member(C, [c1, c2, c3]), sort([a, B, C], Way) ),
            Ways0),
    sort(Ways0, Ways),
    independent_parts(Ways, Parts).

test(ways_that_are_tied_stay_one_factor, Parts == [[[b1, c1], [b2, c2]]]) :-
    independent_parts([[b1, c1], [b2, c2]], Parts).

test(a_factors_extent_holds_each_of_its_objects_with_its_reach, [setup(fresh)]) :-
    rdf_global_id(shape:'TargetBox', Box),
    rdf_global_id(shape:'StepL', Step),
    maplist([S0-X0-Y0, O0]>>( pose2d_pose(pose2d(X0, Y0, 0.3), P0), object_create(S0, P0, O0) ),
            [Box-1.0-1.0, Step-4.0-2.0, Box-2.0-5.0], Objects),
    factor_assert([Objects]),
    belief_factor(F),
    factor_extent(F, X, Y, Reach),
    forall(( member(O, Objects), object_shape(O, S), object_pose(O, pose([OX, OY|_], _)) ),
           ( shape_reach(S, R), sqrt((OX-X)**2 + (OY-Y)**2) + R =< Reach + 1.0e-9 )),
    Reach < 5.0,
    factor_delete(F),
    \+ extent_term(F, _, _, _).

%   Two factors of two ways each, over objects a1, a2 and b1, b2 (every one
%   in view); the ways of the belief after keep_choices/3 keeps Kept.
kept_ways(Kept, Ways) :-
    fresh,
    maplist([L, I]>>rdf_global_id(kbi:L, I), [a1, a2, b1, b2], [A1, A2, B1, B2]),
    factor_assert([[A1], [A2]]),
    factor_assert([[B1], [B2]]),
    object_factor(A1, FA),
    object_factor(B1, FB),
    msort([A1, A2, B1, B2], InView),
    maplist([C0, C]>>maplist([L0, [O0]]>>rdf_global_id(kbi:L0, O0), C0, C), Kept, Choices),
    keep_choices([FA, FB], InView, Choices),
    findall(W, ( belief_factor(F), factor_alternatives(F, W0),
                 maplist([Os, Ls]>>maplist([O1, L1]>>rdf_global_id(kbi:L1, O1), Os, Ls), W0, W) ),
            Ways0),
    msort(Ways0, Ways).

test(a_view_that_ties_two_factors_makes_them_one,
     Ways == [[[a1, b1], [a2, b2]]]) :-
    kept_ways([[a1, b1], [a2, b2]], Ways).

test(a_view_that_prunes_each_factor_on_its_own_keeps_them_apart,
     Ways == [[[a1]], [[b1], [b2]]]) :-
    kept_ways([[a1, b1], [a1, b2]], Ways).

test(places_apart_are_factors_and_a_telling_face_settles_its_own,
     [ condition(callbacks_registered), setup(fresh), Counts == [9-2, 3-2] ]) :-
    seen('TargetBox', left, 2.0-3.0-0.0, [complete(true)], A),
    seen('TargetBox', left, 6.0-3.0-0.0, [complete(true)], B),
    seen('TargetBox', front, 2.0-3.0-0.0, [complete(true)], Front),
    seen('TargetBox', right, 2.0-3.0-0.0, [complete(true)], Right),
    view([A], _),
    view([B], view(_, _, 0, _, N1)),
    aggregate_all(count, belief_factor(_), F1),
    aggregate_all(count, is_scene(_), N1),
    view([Front], _),
    view([Right], view(_, _, 0, _, N2)),
    aggregate_all(count, belief_factor(_), F2),
    Counts = [N1-F1, N2-F2].

test(an_unknown_option_is_refused, error(domain_error(belief_option, wobble(1)))) :-
    belief_configure([wobble(1)]).

test(every_option_has_a_value, Missing == []) :-
    findall(Name, ( member(Name, [size_tolerance, same_position, max_scenes,
                                  seen_face_distance, aoi]),
                    Option =.. [Name, _],
                    \+ belief_option(Option) ),
            Missing).

:- end_tests(kb_scenes).
