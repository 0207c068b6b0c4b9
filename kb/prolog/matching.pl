:- module(kb_matching,
          [ face_candidate/2,           % +ObservedFace, -Candidate
            face_rejection/2,           % +ObservedFace, -Test
            shape_contradicted/3,       % +Shape, +Pose, +ObservedFaces
            observed_face_on/3,         % +ObservedFace, +Shape, +Pose
            same_pose/2,                % +PoseA, +PoseB
            same_placement/3,           % +Shape, +PoseA, +PoseB
            shape_turn/2                % +Shape, -Turn
          ]).

/** <module> Matching observed faces to shape faces

A complete ObservedFace matches a ShapeFace of the same colour and size.
Each match gives one candidate pose per corner correspondence that keeps
the visible side outward: two for a rectangle, four for a square. The pose
comes from the rigid fit of the face's corners (SVD, a Python callback); a
candidate is kept when the fit is tight, the object stands upright on the
floor, it lies inside the AoI, it does not fill space the map has seen
to be free, and no face seen so far contradicts it.

A seen face, complete or not, contradicts a shape at a pose when it lies
on one of the shape's faces (the same plane and side, its centre well
inside the face) but has another colour, unless the face's own colour
was seen there more often. Slivers narrower than twice the
contradiction tolerance say nothing: at a face's edge they are colour
fringes. This is positive evidence, unlike a
face predicted but not seen whole, so a face seen only in part may tell
two twins apart.

Candidates are terms candidate(Shape, Face, Pose, Residual), with Pose the
object frame in the world, snapped to the floor (yaw only).
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(lists), [member/2, nth0/3]).
:- use_module(library(apply), [foldl/4]).
:- use_module(shapes, [shape_face/2, face_colour/2, face_size/3, face_corners/2,
                        face_placement/2]).
:- use_module(poses, [pose_rotate/3, pose2d_pose/2, pose_apply/3, pose_compose/3,
                       point_distance/3, vector_dot/3]).
:- use_module(observations, [observed_face_complete/1, observed_face_colour/2,
                             observed_face_size/3, observed_face_corners/2,
                             observed_face_centre/3, observed_faces_near/3]).
:- use_module(callbacks, [pose_fit/4, free_space_overlap/3]).
:- use_module(belief, [belief_option/1]).

:- rdf_meta
    shape_contradicted(r, +, +),
    observed_face_on(r, r, +).
:- dynamic seen_plane_memo/5.           % Face, Colour, Centre, Normal, ShorterSide

option_(Name, Value) :-
    Option =.. [Name, Value],
    belief_option(Option).

%!  face_candidate(+ObservedFace, -Candidate) is nondet.
%
%   Candidate is a pose of a shape that explains the complete observed face.

face_candidate(Observed, Candidate) :-
    candidate_test(Observed, Candidate, passed).

%!  face_rejection(+ObservedFace, -Test) is det.
%
%   Why the complete ObservedFace has no candidate: the test that stopped
%   the match that came furthest. Test is one of size (no shape face has
%   its colour and size), fit (the corners fit no face tightly), floor
%   (the fitted object does not stand upright on the floor), aoi,
%   free_space (the map saw the object's space free), contradicted (a
%   face seen before lies on it in another colour), or passed: a candidate
%   passed every test, so the scenes refused it (it collides in each).

face_rejection(Observed, Test) :-
    findall(T, candidate_test(Observed, _, T), Tests),
    (   Tests == []
    ->  Test = size
    ;   foldl(further, Tests, fit, Test)
    ).

%   The tests a match goes through, in order.
tests([fit, floor, aoi, free_space, contradicted, passed]).

further(Test, Best, Further) :-
    tests(Tests),
    nth0(I, Tests, Test),
    nth0(J, Tests, Best),
    (   I > J
    ->  Further = Test
    ;   Further = Best
    ).

%   candidate_test(+Observed, -Candidate, -Outcome): one match of Observed to
%   a shape face of its colour and size, and the first test it fails, or
%   passed (then Candidate is bound).
candidate_test(Observed, candidate(Shape, Face, Pose, Residual), Outcome) :-
    observed_face_complete(Observed),
    observed_face_colour(Observed, Colour),
    observed_face_size(Observed, W, H),
    observed_face_corners(Observed, Seen),
    shape_face(Shape, Face),
    face_colour(Face, Colour),
    face_size(Face, FW, FH),
    correspondence(W, H, FW, FH, Shift),
    face_corners(Face, Model),
    shift(Model, Shift, Shifted),
    pose_fit(Shifted, Seen, Fitted, Residual),
    option_(residual_tolerance, MaxResidual),
    (   Residual > MaxResidual
    ->  Outcome = fit
    ;   on_floor(Fitted, Pose0)
    ->  placement_test(Shape, Pose0, Outcome),
        (   Outcome == passed
        ->  Pose = Pose0
        ;   true
        )
    ;   Outcome = floor
    ).

placement_test(Shape, Pose, Outcome) :-
    (   \+ inside_aoi(Shape, Pose)
    ->  Outcome = aoi
    ;   free_space_overlap(Shape, Pose, Free),
        option_(free_space_limit, MaxFree),
        Free > MaxFree
    ->  Outcome = free_space
    ;   Pose = pose(Position, _),
        contradiction_reach(Reach),
        observed_faces_near(Position, Reach, Faces),
        shape_contradicted(Shape, Pose, Faces)
    ->  Outcome = contradicted
    ;   Outcome = passed
    ).

%!  shape_contradicted(+Shape, +Pose, +ObservedFaces) is semidet.
%
%   One of ObservedFaces lies on a face of Shape at Pose but has another
%   colour, and the face's own colour was not seen on it more often than
%   the others were: the world there is not Shape in that pose. One false
%   face (a fringe of a neighbour's colour, say) does not outweigh the
%   face seen there again and again.

shape_contradicted(Shape, Pose, Observed) :-
    Pose = pose(Position, _),
    option_(contradiction_tolerance, Tol),
    member(Seen, Observed),
    seen_near(Seen, Position, Tol, Colour, Centre, Normal),
    shape_face(Shape, Face),
    face_colour(Face, Other),
    Other \== Colour,
    face_placement(Face, Placement),
    pose_compose(Pose, Placement, Frame),
    lies_on(Frame, Face, Centre, Normal, Tol),
    \+ seen_mostly(Position, Frame, Face, Other, Tol),
    !.

%!  observed_face_on(+ObservedFace, +Shape, +Pose) is semidet.
%
%   ObservedFace lies on a face of its own colour of Shape at Pose: an
%   object there explains it, whole or in part.

observed_face_on(Seen, Shape, Pose) :-
    option_(contradiction_tolerance, Tol),
    seen_plane(Seen, Colour, Centre, Normal, _),
    shape_face(Shape, Face),
    face_colour(Face, Colour),
    face_placement(Face, Placement),
    pose_compose(Pose, Placement, Frame),
    lies_on(Frame, Face, Centre, Normal, Tol),
    !.

%   Seen is no sliver (those at a face's edge are colour fringes) and its
%   centre lies within the contradiction's reach of Position.
seen_near(Seen, Position, Tol, Colour, Centre, Normal) :-
    seen_plane(Seen, Colour, Centre, Normal, Side),
    Side >= 2*Tol,
    point_distance(Position, Centre, Near),
    contradiction_reach(Reach),
    Near =< Reach.

%   Of the faces seen on Face (at Frame), more have its own Colour than not.
seen_mostly(Position, Frame, Face, Colour, Tol) :-
    contradiction_reach(Reach),
    observed_faces_near(Position, Reach, Near),
    foldl(count_on(Position, Frame, Face, Colour, Tol), Near, 0-0, Same-Other),
    Same > Other.

count_on(Position, Frame, Face, Colour, Tol, Seen, Same0-Other0, Same-Other) :-
    (   seen_near(Seen, Position, Tol, SeenColour, Centre, Normal),
        lies_on(Frame, Face, Centre, Normal, Tol)
    ->  (   SeenColour == Colour
        ->  Same is Same0 + 1, Other = Other0
        ;   Same = Same0, Other is Other0 + 1
        )
    ;   Same = Same0, Other = Other0
    ).

%   A seen face whose centre is farther than this (m) from a shape's origin
%   lies on none of its faces.
contradiction_reach(1.5).

seen_plane(Face, Colour, Centre, Normal, Side) :-
    (   seen_plane_memo(Face, Colour0, Centre0, Normal0, Side0)
    ->  true
    ;   observed_face_colour(Face, Colour0),
        observed_face_centre(Face, Centre0, Normal0),
        observed_face_size(Face, W, H),
        Side0 is min(W, H),
        assertz(seen_plane_memo(Face, Colour0, Centre0, Normal0, Side0))
    ),
    Colour = Colour0, Centre = Centre0, Normal = Normal0, Side = Side0.

%   Point, seen from the side of Normal, lies on the face at Frame, well inside it.
lies_on(pose([TX,TY,TZ], [W,X,Y,Z]), Face, [PX,PY,PZ], Normal, Tol) :-
    pose_rotate(pose([0.0,0.0,0.0], [W,X,Y,Z]), [0.0,0.0,1.0], Out),
    vector_dot(Out, Normal, Dot),
    Dot >= 0.9,
    IX is -X, IY is -Y, IZ is -Z,
    DX is PX-TX, DY is PY-TY, DZ is PZ-TZ,
    pose_rotate(pose([0.0,0.0,0.0], [W,IX,IY,IZ]), [DX,DY,DZ], [LX,LY,LZ]),
    abs(LZ) =< Tol,
    face_size(Face, FW, FH),
    abs(LX) =< FW/2 - Tol,
    abs(LY) =< FH/2 - Tol.

%   The memo of seen faces' planes goes with the ABox.
kb_belief:belief_reset_hook :-
    retractall(seen_plane_memo(_, _, _, _, _)).

%   Seen corner I goes with model corner (I + Shift) mod 4: shifts 0 and 2
%   keep width to width, 1 and 3 turn the face a quarter; a square allows all.
correspondence(W, H, FW, FH, Shift) :-
    option_(size_tolerance, Tol),
    (   abs(W-FW) =< Tol, abs(H-FH) =< Tol,
        member(Shift, [0, 2])
    ;   abs(W-FH) =< Tol, abs(H-FW) =< Tol,
        member(Shift, [1, 3])
    ).

shift(List, Shift, Shifted) :-
    findall(X, ( between(0, 3, I), J is (I + Shift) mod 4, nth0(J, List, X) ), Shifted).

on_floor(Fitted, Pose) :-
    pose_rotate(Fitted, [0.0, 0.0, 1.0], [_, _, Up]),
    option_(upright_tolerance, Tilt),
    Up >= cos(Tilt),
    Fitted = pose([X, Y, Z], _),
    option_(floor_tolerance, FloorTol),
    abs(Z) =< FloorTol,
    pose_rotate(Fitted, [1.0, 0.0, 0.0], [AX, AY, _]),
    Yaw is atan2(AY, AX),
    pose2d_pose(pose2d(X, Y, Yaw), Pose).

inside_aoi(Shape, Pose) :-
    option_(aoi, [W, H]),
    option_(aoi_margin, M),
    forall(( shape_face(Shape, Face), face_corners(Face, Corners), member(C, Corners) ),
           ( pose_apply(Pose, C, [X, Y, _]),
             X >= -M, X =< W + M, Y >= -M, Y =< H + M )).

%!  same_placement(+Shape, +PoseA, +PoseB) is semidet.
%
%   Shape at PoseA is the same world as Shape at PoseB: the same pose, or
%   the same pose turned by one of the shape's symmetries (a GreenCube
%   turned half round looks the same).

same_placement(_, A, B) :-
    same_pose(A, B),
    !.
same_placement(Shape, A, pose(P, [W, _, _, Z])) :-
    shape_turn(Shape, Turn),
    Yaw is 2*atan2(Z, W) + Turn,
    same_pose(A, pose(P, [cos(Yaw/2), 0.0, 0.0, sin(Yaw/2)])),
    !.

%!  shape_turn(+Shape, -Turn) is nondet.
%
%   Turning Shape by Turn (pi/2, pi or 3pi/2) about its vertical axis
%   puts a face of the same colour and size where each of its faces was.

:- table shape_turn/2.

shape_turn(Shape, Turn) :-
    member(Quarter, [1, 2, 3]),
    Turn is Quarter*pi/2,
    forall(shape_face(Shape, Face),
           ( face_frame(Face, Centre, Normal),
             turned(Turn, Centre, C1),
             turned(Turn, Normal, N1),
             face_colour(Face, Colour),
             face_size(Face, W, H),
             shape_face(Shape, Other),
             face_colour(Other, Colour),
             face_size(Other, OW, OH),
             abs(W-OW) + abs(H-OH) < 0.01,
             face_frame(Other, C2, N2),
             point_distance(C1, C2, D), D < 0.01,
             vector_dot(N1, N2, Dot), Dot > 0.99
           )).

%   The centre (the middle of a diagonal) and the outward unit normal of
%   Face, in its shape's object frame.
face_frame(Face, [CX, CY, CZ], [NX, NY, NZ]) :-
    face_corners(Face, [[AX, AY, AZ], [BX, BY, BZ], [EX, EY, EZ], [DX, DY, DZ]]),
    CX is (AX+EX)/2, CY is (AY+EY)/2, CZ is (AZ+EZ)/2,
    UX is BX-AX, UY is BY-AY, UZ is BZ-AZ,
    VX is DX-AX, VY is DY-AY, VZ is DZ-AZ,
    X is UY*VZ-UZ*VY, Y is UZ*VX-UX*VZ, Z is UX*VY-UY*VX,
    L is sqrt(X*X + Y*Y + Z*Z),
    NX is X/L, NY is Y/L, NZ is Z/L.

turned(Turn, [X, Y, Z], [TX, TY, Z]) :-
    TX is X*cos(Turn) - Y*sin(Turn),
    TY is X*sin(Turn) + Y*cos(Turn).

%!  same_pose(+PoseA, +PoseB) is semidet.
%
%   The two floor poses are within the configured position and yaw
%   tolerances.

same_pose(pose([XA, YA, _], [WA, _, _, ZA]), pose([XB, YB, _], [WB, _, _, ZB])) :-
    option_(same_position, D),
    option_(same_yaw, A),
    (XA-XB)**2 + (YA-YB)**2 =< D*D,
    YawA is 2*atan2(ZA, WA),
    YawB is 2*atan2(ZB, WB),
    Diff is abs(atan2(sin(YawA-YawB), cos(YawA-YawB))),
    Diff =< A.
