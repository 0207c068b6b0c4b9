:- module(kb_observations,
          [ observed_face_create/4,     % +Colour, +Corners, +Options, -Face
            is_observed_face/1,         % ?Face
            observed_face_colour/2,     % ?Face, ?Colour
            observed_face_corners/2,    % ?Face, -Corners
            observed_face_size/3,       % ?Face, -Width, -Height
            observed_face_complete/1,   % ?Face
            observed_face_centre/3,     % +Face, -Centre, -Normal
            observed_face_covers/3,     % +Face, +Point, +Tolerance
            observed_face_use/2,        % +Face, +Object
            face_used_by/2,             % ?Face, ?Object
            observed_faces_near/3,      % +Point, +Radius, -Faces
            observed_faces_index/0
          ]).

/** <module> Observed faces

An ObservedFace is a coloured rectangle that perception found in one view:
four world corners (metres), counter-clockwise as seen from the visible
side, its size, and whether all four edges were seen. An object that
explains an observed face is recorded with kbs:usedBy.

The corners are kept as a term beside the store, where matching reads
them; the store holds them as a literal (twelve numbers in one string) for
snapshots and the OWL export, read again only for a face loaded from a
snapshot. Faces are indexed by place, a grid of 1 m cells on the floor, so
that the faces near a point are found without walking every face seen.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2, domain_error/2]).
:- use_module(library(lists), [append/2, member/2]).
:- use_module(library(apply), [foldl/4, maplist/3]).
:- use_module(library(option), [option/2, option/3]).
:- use_module(ontology, [kb_new_individual/2, kb_abox_graph/1,
                            kb_number/3, kb_assert_number/3]).
:- use_module(poses, [point_distance/3, vector_dot/3, vector_subtract/3]).
:- use_module(shapes, [colour_iri/2]).

:- use_module(belief, []).

:- rdf_meta
    is_observed_face(r),
    observed_face_colour(r, ?),
    observed_face_corners(r, -),
    observed_face_size(r, -, -),
    observed_face_complete(r),
    observed_face_centre(r, -, -),
    observed_face_covers(r, +, +),
    observed_face_use(r, r),
    face_used_by(r, r).

:- dynamic corners_term/3.              % Face, Literal text, Corners
:- dynamic face_place/3.                % CellX, CellY, Face: the cell of its centre

%   The corners kept as terms and the place index go with the ABox.
kb_belief:belief_reset_hook :-
    retractall(corners_term(_, _, _)),
    retractall(face_place(_, _, _)).

%!  observed_face_create(+Colour, +Corners, +Options, -Face) is det.
%
%   Assert an ObservedFace. Options:
%
%     - complete(+Boolean): all four edges were seen (default `true`)
%     - view(+View): the View individual it was seen from
%
%   Width and height are taken from the corners.
%
%   @error existence_error(colour, Colour) if Colour is not in the palette.
%   @error domain_error(four_corners, Corners) unless Corners is four
%          [X,Y,Z] lists of numbers.

observed_face_create(Colour, Corners, Options, Face) :-
    must_be(atom, Colour),
    (   colour_iri(Colour, ColourIRI)
    ->  true
    ;   throw(error(existence_error(colour, Colour), observed_face_create/4))
    ),
    check_corners(Corners),
    option(complete(Complete), Options, true),
    must_be(boolean, Complete),
    kb_abox_graph(Graph),
    kb_new_individual(kbs:'ObservedFace', Face),
    rdf_assert(Face, kbs:hasColour, ColourIRI, Graph),
    corners_text(Corners, Text),
    rdf_assert(Face, kbs:corners, Text^^xsd:string, Graph),
    retractall(corners_term(Face, _, _)),
    assertz(corners_term(Face, Text, Corners)),
    rdf_assert(Face, kbs:complete, Complete^^xsd:boolean, Graph),
    index_face(Face),
    corners_size(Corners, Width, Height),
    kb_assert_number(Face, kbs:width, Width),
    kb_assert_number(Face, kbs:height, Height),
    (   option(view(View), Options)
    ->  rdf_assert(Face, kbs:observedFrom, View, Graph)
    ;   true
    ).

check_corners(Corners) :-
    (   is_list(Corners),
        length(Corners, 4),
        forall(member(C, Corners),
               ( is_list(C), length(C, 3), forall(member(V, C), number(V)) ))
    ->  true
    ;   domain_error(four_corners, Corners)
    ).

corners_text(Corners, Text) :-
    append(Corners, Numbers),
    atomic_list_concat(Numbers, ' ', Atom),
    atom_string(Atom, Text).

corners_size([A,B,_,D], Width, Height) :-
    point_distance(A, B, Width),
    point_distance(A, D, Height).

%!  is_observed_face(?Face) is nondet.

is_observed_face(Face) :-
    rdf(Face, rdf:type, kbs:'ObservedFace').

%!  observed_face_colour(?Face, ?Colour) is nondet.

observed_face_colour(Face, Colour) :-
    is_observed_face(Face),
    rdf(Face, kbs:hasColour, IRI),
    colour_iri(Colour, IRI).

%!  observed_face_corners(?Face, -Corners) is nondet.
%
%   Corners are the four world corners of Face.

observed_face_corners(Face, Corners) :-
    is_observed_face(Face),
    rdf(Face, kbs:corners, Text^^_),
    (   corners_term(Face, Text, Corners0)
    ->  true
    ;   split_string(Text, " ", " ", Parts),        % a face from a snapshot
        maplist(number_string, Numbers, Parts),
        triples(Numbers, Corners0),
        retractall(corners_term(Face, _, _)),
        assertz(corners_term(Face, Text, Corners0))
    ),
    Corners = Corners0.

triples([], []).
triples([X,Y,Z|Numbers], [[X,Y,Z]|Points]) :-
    triples(Numbers, Points).

%!  observed_face_size(?Face, -Width, -Height) is nondet.

observed_face_size(Face, Width, Height) :-
    is_observed_face(Face),
    kb_number(Face, kbs:width, Width),
    kb_number(Face, kbs:height, Height).

%!  observed_face_complete(?Face) is nondet.
%
%   All four edges of Face were seen.

observed_face_complete(Face) :-
    rdf(Face, kbs:complete, true^^xsd:boolean).

%!  observed_face_centre(+Face, -Centre, -Normal) is semidet.
%
%   Centre of Face and its unit Normal towards the side it was seen from
%   (the corners run counter-clockwise as seen from there).

observed_face_centre(Face, Centre, Normal) :-
    observed_face_corners(Face, Corners),
    Corners = [A,B,_,D],
    foldl(add_quarter, Corners, [0.0,0.0,0.0], Centre),
    A = [AX,AY,AZ], B = [BX,BY,BZ], D = [DX,DY,DZ],
    UX is BX-AX, UY is BY-AY, UZ is BZ-AZ,
    VX is DX-AX, VY is DY-AY, VZ is DZ-AZ,
    NX is UY*VZ - UZ*VY, NY is UZ*VX - UX*VZ, NZ is UX*VY - UY*VX,
    N is sqrt(NX*NX + NY*NY + NZ*NZ),
    N > 1.0e-12,
    NX1 is NX/N, NY1 is NY/N, NZ1 is NZ/N,
    Normal = [NX1,NY1,NZ1].

add_quarter([X,Y,Z], [X0,Y0,Z0], [X1,Y1,Z1]) :-
    X1 is X0 + X/4, Y1 is Y0 + Y/4, Z1 is Z0 + Z/4.

%!  observed_face_covers(+Face, +Point, +Tolerance) is semidet.
%
%   Point lies on the rectangle of Face: within Tolerance (m) of its
%   plane, and at most Tolerance beyond its edges.

observed_face_covers(Face, Point, Tolerance) :-
    observed_face_corners(Face, [A,B,_,D]),
    observed_face_centre(Face, _, Normal),
    vector_subtract(Point, A, P),
    vector_dot(P, Normal, Off),
    abs(Off) =< Tolerance,
    within_edge(P, A, B, Tolerance),
    within_edge(P, A, D, Tolerance).

%   within_edge(+P, +A, +B, +Tolerance): P (from A) projects onto the edge
%   from A to B, or at most Tolerance past either end.
within_edge(P, A, B, Tolerance) :-
    vector_subtract(B, A, U),
    vector_dot(U, U, L2),
    L2 > 0,
    vector_dot(P, U, S0),
    S is S0/sqrt(L2),
    S >= -Tolerance,
    S =< sqrt(L2) + Tolerance.

%!  observed_faces_near(+Point, +Radius, -Faces) is det.
%
%   Faces holds every observed face whose centre lies within Radius (m) of
%   Point in the floor plane, and maybe others near them: those of the
%   index's cells that the disc touches. Callers test the distance.

observed_faces_near([X, Y|_], Radius, Faces) :-
    cell(X - Radius, CX0), cell(X + Radius, CX1),
    cell(Y - Radius, CY0), cell(Y + Radius, CY1),
    findall(Face,
            ( between(CX0, CX1, CX), between(CY0, CY1, CY), face_place(CX, CY, Face) ),
            Faces).

%!  observed_faces_index is det.
%
%   Index by place every observed face not yet indexed, such as those a
%   snapshot brought in.

observed_faces_index :-
    forall(( is_observed_face(Face), \+ face_place(_, _, Face) ),
           index_face(Face)).

index_face(Face) :-
    (   observed_face_centre(Face, [X, Y, _], _)
    ->  cell(X, CX), cell(Y, CY),
        assertz(face_place(CX, CY, Face))
    ;   true
    ).

cell(Coordinate, Cell) :-
    Cell is floor(Coordinate).

%!  observed_face_use(+Face, +Object) is det.
%
%   Record that Object explains Face (kbs:usedBy).

observed_face_use(Face, Object) :-
    kb_abox_graph(Graph),
    rdf_assert(Face, kbs:usedBy, Object, Graph).

%!  face_used_by(?Face, ?Object) is nondet.
%
%   Observed Face is explained by Object.

face_used_by(Face, Object) :-
    rdf(Face, kbs:usedBy, Object).
