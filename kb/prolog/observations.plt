:- use_module(ontology, [kb_reset_abox/0]).

:- begin_tests(kb_observations, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

square([[0.0,0.0,0.0], [0.0,0.3,0.0], [0.0,0.3,0.4], [0.0,0.0,0.4]]).

test(size_from_corners) :-
    square(C),
    observed_face_create(red, C, [], F),
    observed_face_size(F, W, H),
    abs(W-0.3) < 1.0e-9, abs(H-0.4) < 1.0e-9.

test(corners_round_trip, C2 == C) :-
    square(C),
    observed_face_create(red, C, [complete(false)], F),
    observed_face_corners(F, C2),
    \+ observed_face_complete(F).

test(centre_and_normal) :-
    square(C),
    observed_face_create(blue, C, [], F),
    observed_face_centre(F, [X,Y,Z], [NX,NY,NZ]),
    abs(X) < 1.0e-9, abs(Y-0.15) < 1.0e-9, abs(Z-0.2) < 1.0e-9,
    abs(NX-1.0) < 1.0e-9, abs(NY) < 1.0e-9, abs(NZ) < 1.0e-9.

test(colour, Colour == green) :-
    square(C),
    observed_face_create(green, C, [], F),
    observed_face_colour(F, Colour).

test(unknown_colour, error(existence_error(colour, chartreuse))) :-
    square(C),
    observed_face_create(chartreuse, C, [], _).

test(three_corners, error(domain_error(four_corners, _))) :-
    observed_face_create(red, [[0,0,0],[1,0,0],[1,1,0]], [], _).

test(used_by) :-
    square(C),
    observed_face_create(red, C, [], F),
    observed_face_use(F, some_object),
    face_used_by(F, some_object).

test(covers) :-
    square(C),
    observed_face_create(red, C, [], F),
    observed_face_covers(F, [0.02, 0.15, 0.2], 0.05),      % on it, just in front
    observed_face_covers(F, [0.0, 0.33, 0.42], 0.05),      % past a corner, within reach
    \+ observed_face_covers(F, [0.1, 0.15, 0.2], 0.05),    % off its plane
    \+ observed_face_covers(F, [0.0, 0.4, 0.2], 0.05).     % beside it

:- end_tests(kb_observations).
