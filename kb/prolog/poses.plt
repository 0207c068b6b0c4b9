:- begin_tests(kb_poses).

close_to(Xs, Ys) :-
    maplist([X,Y]>>(abs(X-Y) < 1.0e-9), Xs, Ys).

test(identity_compose) :-
    I = pose([0.0,0.0,0.0], [1.0,0.0,0.0,0.0]),
    A = pose([1.0,2.0,3.0], [0.5,0.5,0.5,0.5]),
    pose_compose(I, A, pose(P, Q)),
    close_to(P, [1.0,2.0,3.0]),
    close_to(Q, [0.5,0.5,0.5,0.5]).

test(quarter_turn_about_z) :-
    pose2d_pose(pose2d(1.0, 0.0, pi/2), Pose),
    pose_apply(Pose, [1.0, 0.0, 0.0], P),
    close_to(P, [1.0, 1.0, 0.0]).

test(compose_then_apply_is_apply_twice) :-
    pose2d_pose(pose2d(1.0, 2.0, 0.3), A),
    B = pose([0.2,-0.1,0.4], [0.5,0.5,0.5,0.5]),
    pose_compose(A, B, AB),
    pose_apply(AB, [0.3, 0.2, 0.1], P1),
    pose_apply(B, [0.3, 0.2, 0.1], Q),
    pose_apply(A, Q, P2),
    close_to(P1, P2).

test(rotate_ignores_translation) :-
    pose_rotate(pose([5.0,5.0,5.0], [1.0,0.0,0.0,0.0]), [0.0,0.0,1.0], V),
    close_to(V, [0.0,0.0,1.0]).

test(zero_quaternion, error(domain_error(unit_quaternion, _))) :-
    pose_compose(pose([0,0,0],[0,0,0,0]), pose([0,0,0],[0,0,0,0]), _).

:- end_tests(kb_poses).
