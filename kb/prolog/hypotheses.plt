:- use_module(ontology, [kb_reset_abox/0]).
:- use_module(belief, [belief_reset/0]).
:- use_module(objects, [object_create/3]).
:- use_module(scenes, [belief_add_view/3, factor_assert/1]).
:- use_module(observations, [observed_face_create/4]).
:- use_module(shapes, [face_colour/2, face_corners/2, shape_face/2]).
:- use_module(poses, [pose2d_pose/2, pose_apply/3]).
:- use_module(callbacks, [callbacks_registered/0]).

/*  The belief over the target's place. Scenes built by hand test the
    weights; the faces seen through belief_add_view/3 need the Python
    callbacks, so those run in-process under pytest.
*/

fresh :-
    kb_reset_abox,
    belief_reset.

target(X, Y, Object) :-
    pose2d_pose(pose2d(X, Y, 0.0), Pose),
    object_create(shape:'TargetBox', Pose, Object).

%   The scenes, as the ways of one factor.
scenes(Scenes) :-
    maplist(msort, Scenes, Sorted),
    factor_assert(Sorted).

weights(Weights) :-
    findall(W, target_hypothesis(shape:'TargetBox', _, W), Weights0),
    maplist([W0, W1]>>(W1 is round(W0*1000)/1000.0), Weights0, Weights).

:- begin_tests(kb_hypotheses, [setup(fresh), cleanup(fresh)]).

test(with_no_scene_the_target_is_in_the_unexplored_floor_by_area,
     [ setup(fresh), Weights == [0.25, 0.75] ]) :-
    unexplored_set([region([1.5,1.5], 1.0), region([4.5,2.5], 3.0)]),
    weights(Weights).

test(a_region_seen_empty_loses_its_weight,
     [ setup(fresh), Weights == [1.0] ]) :-
    unexplored_set([region([1.5,1.5], 1.0), region([4.5,2.5], 3.0)]),
    unexplored_set([region([4.5,2.5], 3.0)]),
    weights(Weights).

test(the_regions_come_in_the_order_they_were_set,
     [ setup(fresh), Xs == Expected ]) :-
    numlist(1, 12, Ks),
    unexplored_set([region([1.5,1.5], 1.0)]),
    findall(region([X,1.0], 1.0), ( member(K, Ks), X is float(13 - K) ), Regions),
    unexplored_set(Regions),
    findall(X, member(region([X,_], _), Regions), Expected),
    findall(X, unexplored_region(_, [X,_], _), Xs).

test(each_scene_weighs_the_same,
     [ setup(fresh), Weights == [0.333, 0.333, 0.167, 0.167] ]) :-
    target(2.0, 3.0, A),
    target(5.0, 1.0, B),
    scenes([[A], [B], []]),
    unexplored_set([region([1.5,1.5], 2.0), region([4.5,2.5], 2.0)]),
    weights(Weights).

test(the_same_pose_in_two_scenes_is_one_candidate,
     [ setup(fresh), Weights == [1.0] ]) :-
    target(2.0, 3.0, A),
    target(2.02, 3.01, B),
    scenes([[A], [B]]),
    unexplored_set([region([1.5,1.5], 2.0)]),
    findall(W, target_hypothesis(shape:'TargetBox', W, _), [at(_)]),
    weights(Weights).

test(with_no_floor_unexplored_the_candidates_share_all,
     [ setup(fresh), Weights == [0.5, 0.5] ]) :-
    target(2.0, 3.0, A),
    target(5.0, 1.0, B),
    scenes([[A], [B], []]),
    unexplored_set([]),
    weights(Weights).

test(the_search_target_names_the_shape, [ setup(fresh), Weights == [1.0] ]) :-
    search_set_target(shape:'TargetBox'),
    search_set_target(shape:'TargetBox'),
    target(2.0, 3.0, A),
    scenes([[A]]),
    findall(W, target_hypothesis(_, W), Weights).

test(a_telling_face_seen_whole_leaves_one_hypothesis,
     [ condition(callbacks_registered), setup(fresh),
       Before-After == [0.333, 0.667]-[1.0] ]) :-
    %   The green side is TargetBox's, TwinOrange's and TwinBlueFront's: one
    %   scene of three holds the target, and two send it to the unseen floor.
    %   Only TargetBox has the yellow right side.
    unexplored_set([region([6.5,5.5], 2.0)]),
    seen('TargetBox', left, 2.0-3.0-0.0, Left),
    seen('TargetBox', front, 2.0-3.0-0.0, Front),
    seen('TargetBox', right, 2.0-3.0-0.0, Right),
    view([Left]),
    weights(Before),
    view([Front]),
    view([Right]),
    weights(After).

test(a_face_seen_in_part_on_an_object_of_some_scenes_is_explained_in_those,
     [ setup(fresh), Shares == [0.5, 1.0] ]) :-
    target(2.0, 3.0, A),
    scenes([[A], []]),
    seen('TargetBox', left, 2.0-3.0-0.0, face(Colour, Corners, _)),
    observed_face_create(Colour, Corners, [complete(false)], On),
    seen('TargetBox', left, 6.0-1.0-0.0, face(Colour, Elsewhere, _)),
    observed_face_create(Colour, Elsewhere, [complete(false)], Off),
    face_unexplained_share(On, S1),
    face_unexplained_share(Off, S2),
    Shares = [S1, S2].

%   The top of a box lies higher above its origin than the box reaches in
%   the floor plane: it is explained all the same.
test(a_face_seen_in_part_on_top_of_an_object_is_explained,
     [ setup(fresh), Share == 0.5 ]) :-
    target(2.0, 3.0, A),
    scenes([[A], []]),
    seen('TargetBox', top, 2.0-3.0-0.0, face(Colour, Corners, _)),
    observed_face_create(Colour, Corners, [complete(false)], On),
    face_unexplained_share(On, Share).

:- end_tests(kb_hypotheses).

%   A camera that looks out of the AoI: it sees no object, so visibility
%   prunes nothing.
view(Faces) :-
    belief_add_view(Faces, pose([0.5,0.5,0.55], [0.5,-0.5,-0.5,0.5]), _).

seen(Shape, Local, X-Y-Yaw, face(Colour, Corners, [complete(true)])) :-
    atomic_list_concat([Shape, '_', Local], Name),
    rdf_global_id(shape:Name, Face),
    rdf_global_id(shape:Shape, ShapeIRI),
    once(shape_face(ShapeIRI, Face)),
    face_colour(Face, Colour),
    face_corners(Face, Model),
    pose2d_pose(pose2d(X, Y, Yaw), Pose),
    maplist(pose_apply(Pose), Model, Corners).
