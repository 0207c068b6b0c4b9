:- module(kb_shapes,
          [ shapes_load/1,              % +File
            shapes_load_default/0,

            is_shape/1,                 % ?Shape
            shape_name/2,               % ?Shape, ?Name
            shape_face/2,               % ?Shape, ?Face

            face_colour/2,              % ?Face, ?Colour
            face_size/3,                % ?Face, ?Width, ?Height
            face_placement/2,           % ?Face, -Pose
            face_corners/2,             % +Face, -Corners
            shape_reach/2,              % +Shape, -Radius
            shapes_within_reach/4,      % +ShapeA, +PoseA, +ShapeB, +PoseB

            is_colour/1,                % ?Colour
            colour_iri/2,               % ?Colour, ?IRI
            colour_rgb/2                % ?Colour, ?HexRGB
          ]).

/** <module> The shape library

A Shape is a rigid object type made of coloured rectangular ShapeFaces. A
face has a colour, a width and a height (metres) and a placement: the pose
of the face frame in the object frame, with x along the width, y along the
height and z the outward normal. Colours are the palette individuals of the
TBox and are named here by their label atom (`red`, `green`, ...).

Shape files are Turtle. shapes_load/1 checks a file before it is accepted,
so no shape without faces, face without a colour, face of unknown colour
or face of non-positive size reaches the rest of the KB. A face's size and
placement, and the palette's names, are read from their triples once and
kept as terms (the matching reads them thousands of times a rebuild);
loading a file, or resetting the ABox, which unloads the shapes a scenario
added, forgets them, and what is tabled of the shapes too.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(lists), [member/2, last/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(error), [must_be/2]).
:- use_module(ontology, [kb_number/3, kb_add_base_graph/1, kb_file_error/3]).
:- use_module(poses, [rdf_pose/2, pose_apply/3]).

:- multifile prolog:message//1.

:- dynamic size_term/3.                 % Face, Width, Height: read once
:- dynamic placement_term/2.            % Face, Pose: read once
:- dynamic colour_term/2.               % Colour, IRI: the palette, read once
:- dynamic colours_read/0.

kb_ontology:abox_reset_hook :-
    forget_face_terms.

forget_face_terms :-
    retractall(size_term(_, _, _)),
    retractall(placement_term(_, _)),
    retractall(colour_term(_, _)),
    retractall(colours_read),
    abolish_all_tables.                 % shape_reach/2 and kb_matching's shape_turn/2

:- rdf_meta
    is_shape(r),
    shape_face(r, r),
    face_colour(r, ?),
    face_size(r, ?, ?),
    face_placement(r, -),
    face_corners(r, -),
    colour_iri(?, r).

%!  shapes_load_default is det.
%
%   Load `owl/shapes.ttl`, the default library, as a base graph.

shapes_load_default :-
    absolute_file_name(kbsearch('owl/shapes.ttl'), File, [access(read)]),
    (   rdf_graph(File)
    ->  true
    ;   shapes_load(File),
        kb_add_base_graph(File)
    ).

%!  shapes_load(+File) is det.
%
%   Load a Turtle shape library into a graph named by its absolute path,
%   replacing what that graph held.
%
%   @error kb_shape_error(File, Shape, Reason) if a shape or face is
%          malformed; nothing of the file is kept then.
%   @error syntax_error(Message) with the file, line and column if the
%          file is not valid Turtle.

shapes_load(File0) :-
    must_be(text, File0),
    absolute_file_name(File0, File, [access(read)]),
    forget_face_terms,
    rdf_unload_graph(File),
    catch(rdf_load(File, [graph(File), format(turtle), silent(true),
                          on_error(error)]),
          Error0,
          ( rdf_unload_graph(File),
            kb_file_error(File, Error0, Error),
            throw(Error) )),
    (   library_problem(File, Shape, Reason)
    ->  rdf_unload_graph(File),
        throw(error(kb_shape_error(File, Shape, Reason), _))
    ;   true
    ).

library_problem(Graph, Shape, Reason) :-
    rdf(Shape, rdf:type, kbs:'Shape', Graph),
    shape_problem(Graph, Shape, Reason).

shape_problem(Graph, Shape, defined_twice(Other)) :-
    rdf(Shape, rdf:type, kbs:'Shape', Other),
    Other \== Graph.
shape_problem(_, Shape, no_faces) :-
    \+ rdf(Shape, kbs:hasFace, _).
shape_problem(_, Shape, Reason) :-
    rdf(Shape, kbs:hasFace, Face),
    face_problem(Face, Reason).

face_problem(Face, no_colour(Face)) :-
    \+ rdf(Face, kbs:hasColour, _).
face_problem(Face, unknown_colour(Face, Colour)) :-
    rdf(Face, kbs:hasColour, Colour),
    \+ rdf(Colour, rdf:type, kbs:'Colour').
face_problem(Face, bad_size(Face, Property)) :-
    member(Property, [width, height]),
    rdf_global_id(kbs:Property, P),
    \+ ( kb_number(Face, P, Size), Size > 0 ).
face_problem(Face, bad_placement(Face)) :-
    \+ ( rdf(Face, kbs:hasPlacement, Node),
         catch(rdf_pose(Node, _), _, fail) ).

%!  is_shape(?Shape) is nondet.
%
%   Shape is the IRI of a shape in the library.

is_shape(Shape) :-
    rdf(Shape, rdf:type, kbs:'Shape').

%!  shape_name(?Shape, ?Name) is nondet.
%
%   Name is the label of Shape, as an atom (`'TargetBox'`).

shape_name(Shape, Name) :-
    is_shape(Shape),
    rdf(Shape, rdfs:label, Label),
    literal_atom(Label, Name).

%!  shape_face(?Shape, ?Face) is nondet.
%
%   Face is one of the rectangular faces of Shape.

shape_face(Shape, Face) :-
    is_shape(Shape),
    rdf(Shape, kbs:hasFace, Face).

%!  face_colour(?Face, ?Colour) is nondet.
%
%   Face is painted Colour, a palette name such as `red`.

face_colour(Face, Colour) :-
    (   atom(Colour)
    ->  colour_iri(Colour, IRI)
    ;   true
    ),
    rdf(Face, kbs:hasColour, IRI),
    colour_iri(Colour, IRI).

%!  face_size(?Face, ?Width, ?Height) is nondet.
%
%   Face is Width by Height metres.

face_size(Face, Width, Height) :-
    var(Face),
    !,
    rdf(Face, rdf:type, kbs:'ShapeFace'),
    face_size_triples(Face, Width, Height).
face_size(Face, Width, Height) :-
    (   size_term(Face, Width0, Height0)
    ->  true
    ;   rdf(Face, rdf:type, kbs:'ShapeFace'),
        face_size_triples(Face, Width0, Height0)
    ->  assertz(size_term(Face, Width0, Height0))
    ),
    Width = Width0,
    Height = Height0.

face_size_triples(Face, Width, Height) :-
    kb_number(Face, kbs:width, Width),
    kb_number(Face, kbs:height, Height).

%!  face_placement(?Face, -Pose) is nondet.
%
%   Pose is the face frame in the object frame of its shape.

face_placement(Face, Pose) :-
    var(Face),
    !,
    rdf(Face, kbs:hasPlacement, Node),
    rdf_pose(Node, Pose).
face_placement(Face, Pose) :-
    (   placement_term(Face, Pose0)
    ->  true
    ;   rdf(Face, kbs:hasPlacement, Node),
        rdf_pose(Node, Pose0)
    ->  assertz(placement_term(Face, Pose0))
    ),
    Pose = Pose0.

%!  face_corners(+Face, -Corners) is det.
%
%   Corners are the four corners of Face in its shape's object frame,
%   counter-clockwise as seen from outside.

face_corners(Face, Corners) :-
    face_size(Face, W, H),
    face_placement(Face, Pose),
    X is W/2, Y is H/2, NX is -X, NY is -Y,
    maplist(pose_apply(Pose),
            [[NX,NY,0.0], [X,NY,0.0], [X,Y,0.0], [NX,Y,0.0]],
            Corners).

%!  shape_reach(+Shape, -Radius) is det.
%
%   Radius (m) of the smallest circle about the object frame's origin, in
%   the floor plane, that holds the whole shape: two shapes whose origins
%   lie farther apart than the sum of their reaches cannot touch.

:- table shape_reach/2.

shape_reach(Shape, Radius) :-
    aggregate_all(max(R),
                  ( shape_face(Shape, Face), face_corners(Face, Corners),
                    member([X, Y, _], Corners), R is sqrt(X*X + Y*Y) ),
                  Radius).

%!  shapes_within_reach(+ShapeA, +PoseA, +ShapeB, +PoseB) is semidet.
%
%   The two shapes at these poses may touch: their origins lie no farther
%   apart than the sum of their reaches.

shapes_within_reach(SA, pose([XA, YA|_], _), SB, pose([XB, YB|_], _)) :-
    shape_reach(SA, RA),
    shape_reach(SB, RB),
    (XA-XB)**2 + (YA-YB)**2 =< (RA+RB)**2.

%!  is_colour(?Colour) is nondet.
%
%   Colour is the name of a palette colour.

is_colour(Colour) :-
    colour_iri(Colour, _).

%!  colour_iri(?Colour, ?IRI) is nondet.
%
%   IRI is the kbs:Colour individual named Colour.

colour_iri(Colour, IRI) :-
    read_colours,
    colour_term(Colour, IRI).

read_colours :-
    colours_read,
    !.
read_colours :-
    forall(( rdf(IRI, rdf:type, kbs:'Colour'),
             rdf(IRI, rdfs:label, Label),
             literal_atom(Label, Colour)
           ),
           assertz(colour_term(Colour, IRI))),
    assertz(colours_read).

%!  colour_rgb(?Colour, ?HexRGB) is nondet.
%
%   HexRGB is the atom '#rrggbb' that Colour is painted with.

colour_rgb(Colour, HexRGB) :-
    colour_iri(Colour, IRI),
    rdf(IRI, kbs:hexRGB, Literal),
    literal_atom(Literal, HexRGB).

literal_atom(Literal, Atom) :-
    (   Literal = Value@_
    ->  true
    ;   Literal = Value^^_
    ),
    atom_string(Atom, Value).

prolog:message(error(kb_shape_error(File, Shape, Reason), _)) -->
    { local_name(Shape, Name) },
    [ '~w: shape ~w: '-[File, Name] ],
    shape_reason(Reason).

%   The part of an IRI after its last # or /, for messages.
local_name(IRI, Name) :-
    atomic_list_concat(Hashes, '#', IRI),
    last(Hashes, Tail),
    atomic_list_concat(Slashes, '/', Tail),
    last(Slashes, Local),
    (   Local == ''
    ->  Name = IRI
    ;   Name = Local
    ).

shape_reason(no_faces) --> [ 'it has no faces' ].
shape_reason(defined_twice(Other)) --> [ 'it is already defined in ~w'-[Other] ].
shape_reason(no_colour(Face)) --> { local_name(Face, F) }, [ 'face ~w has no colour'-[F] ].
shape_reason(unknown_colour(Face, Colour)) -->
    { local_name(Face, F), local_name(Colour, C) },
    [ 'face ~w has unknown colour ~w'-[F, C] ].
shape_reason(bad_size(Face, Property)) -->
    { local_name(Face, F) },
    [ 'face ~w has a missing, zero or negative ~w'-[F, Property] ].
shape_reason(bad_placement(Face)) -->
    { local_name(Face, F) },
    [ 'face ~w has no valid placement (seven numbers, non-zero quaternion)'-[F] ].
