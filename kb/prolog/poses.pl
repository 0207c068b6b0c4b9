:- module(kb_poses,
          [ pose_compose/3,             % +A, +B, -AB
            pose_apply/3,               % +Pose, +Point, -Transformed
            pose_rotate/3,              % +Pose, +Vector, -Rotated
            pose2d_pose/2,              % +Pose2D, -Pose
            rdf_pose/2,                 % +Node, -Pose
            rdf_assert_pose/2,          % +Pose, -Node
            point_distance/3,           % +P, +Q, -Distance
            vector_dot/3,               % +U, +V, -Dot
            vector_subtract/3           % +U, +V, -Difference
          ]).

/** <module> Rigid poses

A 6D pose is the term pose([X,Y,Z], [W,QX,QY,QZ]): a position in metres
and a unit quaternion, as MuJoCo writes it. A pose maps points of its own
frame into the parent frame. A floor pose is pose2d(X, Y, Yaw), with Yaw in
radians counter-clockwise about z. This is the light arithmetic the
relations need; the heavy numerics (pose fits) are Python callbacks.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [domain_error/2]).
:- use_module(ontology, [kb_number/3, kb_new_individual/2, kb_assert_number/3]).

%!  pose_compose(+A, +B, -AB) is det.
%
%   AB maps points of B's frame through B and then A: AB = A * B.

pose_compose(pose(PA, QA), pose(PB, QB), pose(P, Q)) :-
    quaternion_rotate(QA, PB, RB),
    vector_add(PA, RB, P),
    quaternion_multiply(QA, QB, Q0),
    quaternion_normalise(Q0, Q).

%!  pose_apply(+Pose, +Point, -Transformed) is det.
%
%   Transformed is Point, given in Pose's frame, in the parent frame.

pose_apply(pose(P, Q), Point, Transformed) :-
    quaternion_rotate(Q, Point, R),
    vector_add(P, R, Transformed).

%!  pose_rotate(+Pose, +Vector, -Rotated) is det.
%
%   Rotated is the direction Vector turned by Pose's rotation only.

pose_rotate(pose(_, Q), Vector, Rotated) :-
    quaternion_rotate(Q, Vector, Rotated).

%!  pose2d_pose(+Pose2D, -Pose) is det.
%
%   The 6D pose of an object standing on the floor at Pose2D.

pose2d_pose(pose2d(X, Y, Yaw), pose([X0, Y0, 0.0], [W, 0.0, 0.0, Z])) :-
    X0 is float(X),
    Y0 is float(Y),
    W is cos(Yaw/2),
    Z is sin(Yaw/2).

%!  rdf_pose(+Node, -Pose) is semidet.
%
%   Node is a kbs:Pose with all seven numbers; Pose is normalised.

rdf_pose(Node, pose([X,Y,Z], Q)) :-
    kb_number(Node, kbs:x, X),
    kb_number(Node, kbs:y, Y),
    kb_number(Node, kbs:z, Z),
    kb_number(Node, kbs:qw, W),
    kb_number(Node, kbs:qx, QX),
    kb_number(Node, kbs:qy, QY),
    kb_number(Node, kbs:qz, QZ),
    quaternion_normalise([W,QX,QY,QZ], Q).

%!  rdf_assert_pose(+Pose, -Node) is det.
%
%   Assert Pose as a new kbs:Pose individual in the ABox.

rdf_assert_pose(pose([X,Y,Z], [W,QX,QY,QZ]), Node) :-
    kb_new_individual(kbs:'Pose', Node),
    kb_assert_number(Node, kbs:x, X),
    kb_assert_number(Node, kbs:y, Y),
    kb_assert_number(Node, kbs:z, Z),
    kb_assert_number(Node, kbs:qw, W),
    kb_assert_number(Node, kbs:qx, QX),
    kb_assert_number(Node, kbs:qy, QY),
    kb_assert_number(Node, kbs:qz, QZ).

%!  point_distance(+P, +Q, -Distance) is det.

point_distance([X1,Y1,Z1], [X2,Y2,Z2], D) :-
    D is sqrt((X1-X2)**2 + (Y1-Y2)**2 + (Z1-Z2)**2).

%!  vector_dot(+U, +V, -Dot) is det.

vector_dot([X1,Y1,Z1], [X2,Y2,Z2], D) :-
    D is X1*X2 + Y1*Y2 + Z1*Z2.

vector_add([X1,Y1,Z1], [X2,Y2,Z2], [X,Y,Z]) :-
    X is X1+X2, Y is Y1+Y2, Z is Z1+Z2.

%!  vector_subtract(+U, +V, -Difference) is det.

vector_subtract([X1,Y1,Z1], [X2,Y2,Z2], [X,Y,Z]) :-
    X is X1-X2, Y is Y1-Y2, Z is Z1-Z2.

quaternion_multiply([W1,X1,Y1,Z1], [W2,X2,Y2,Z2], [W,X,Y,Z]) :-
    W is W1*W2 - X1*X2 - Y1*Y2 - Z1*Z2,
    X is W1*X2 + X1*W2 + Y1*Z2 - Z1*Y2,
    Y is W1*Y2 - X1*Z2 + Y1*W2 + Z1*X2,
    Z is W1*Z2 + X1*Y2 - Y1*X2 + Z1*W2.

quaternion_normalise([W,X,Y,Z], [W1,X1,Y1,Z1]) :-
    N is sqrt(W*W + X*X + Y*Y + Z*Z),
    (   N < 1.0e-9
    ->  domain_error(unit_quaternion, [W,X,Y,Z])
    ;   W1 is W/N, X1 is X/N, Y1 is Y/N, Z1 is Z/N
    ).

%   v' = v + 2w(u x v) + 2u x (u x v), with q = (w, u).
quaternion_rotate([W,QX,QY,QZ], [VX,VY,VZ], [RX,RY,RZ]) :-
    TX is 2*(QY*VZ - QZ*VY),
    TY is 2*(QZ*VX - QX*VZ),
    TZ is 2*(QX*VY - QY*VX),
    RX is VX + W*TX + (QY*TZ - QZ*TY),
    RY is VY + W*TY + (QZ*TX - QX*TZ),
    RZ is VZ + W*TZ + (QX*TY - QY*TX).
