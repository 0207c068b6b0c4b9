:- use_module(ontology, [kb_reset_abox/0]).

:- begin_tests(kb_objects, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

:- use_module(library(semweb/rdf11)).

test(create_and_read_back) :-
    rdf_global_id(shape:'TargetBox', S),
    pose2d_pose(pose2d(2.0, 3.0, 0.0), P),
    object_create(S, P, O),
    object_shape(O, S),
    object_pose(O, pose([X,Y,_], _)),
    abs(X-2.0) < 1.0e-9, abs(Y-3.0) < 1.0e-9.

test(an_object_made_again_under_a_name_given_out_again_has_its_new_pose) :-
    kb_reset_abox,
    rdf_global_id(shape:'TargetBox', S),
    pose2d_pose(pose2d(2.0, 3.0, 0.0), P1),
    object_create(S, P1, O1),
    object_pose(O1, pose([2.0|_], _)),
    kb_reset_abox,
    pose2d_pose(pose2d(5.0, 1.0, 0.0), P2),
    object_create(S, P2, O2),
    O2 == O1,
    object_pose(O2, pose([X|_], _)),
    X =:= 5.0,
    object_delete(O2),
    \+ object_pose(O2, _).

test(face_centre_in_world) :-
    rdf_global_id(shape:'TargetBox', S),
    rdf_global_id(shape:'TargetBox_front', F),
    pose2d_pose(pose2d(2.0, 3.0, pi/2), P),
    object_create(S, P, O),
    object_face_centre(O, F, [X,Y,Z], [NX,NY,NZ]),
    abs(X-2.0) < 1.0e-6, abs(Y-3.25) < 1.0e-6, abs(Z-0.2) < 1.0e-6,
    abs(NX) < 1.0e-6, abs(NY-1.0) < 1.0e-6, abs(NZ) < 1.0e-6.

test(corners_lie_on_the_face) :-
    rdf_global_id(shape:'StepL', S),
    pose2d_pose(pose2d(1.0, 1.0, 0.7), P),
    object_create(S, P, O),
    forall(object_face_corners(O, F, Corners),
           ( object_face_centre(O, F, C, N),
             forall(member(K, Corners),
                    ( K = [KX,KY,KZ], C = [CX,CY,CZ],
                      vector_dot([KX-CX,KY-CY,KZ-CZ], N, D0), D is D0,
                      abs(D) < 1.0e-9 )) )).

test(unknown_shape, error(existence_error(shape, nope))) :-
    object_create(nope, pose([0,0,0],[1,0,0,0]), _).

:- end_tests(kb_objects).
