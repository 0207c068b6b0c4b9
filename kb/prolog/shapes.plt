:- use_module(ontology, [kb_reset_abox/0]).

:- begin_tests(kb_shapes, [cleanup(kb_reset_abox)]).

:- use_module(library(semweb/rdf11)).
:- use_module(test_support, [write_temp_turtle/2]).

good_face('t:F a kbs:ShapeFace ; kbs:hasColour kbs:Red ; kbs:width 0.3e0 ; kbs:height 0.4e0 ;
    kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .').

load_error(Text, Reason) :-
    write_temp_turtle(Text, File),
    catch(shapes_load(File), error(kb_shape_error(_, _, Reason), _), true),
    \+ rdf_graph(File).

test(at_least_eight_shapes, true(N >= 8)) :-
    aggregate_all(count, is_shape(_), N).

test(every_shape_has_faces) :-
    forall(is_shape(S), shape_face(S, _)).

test(red_faces, Names == ['RedPost','StepL','TallPillar','TargetBox','TwinOrange']) :-
    setof(N, S^F^(shape_face(S, F), face_colour(F, red), shape_name(S, N)), Names).

test(a_shape_that_is_not_a_box, true(N > 5)) :-
    shape_name(S, 'StepL'),
    aggregate_all(count, shape_face(S, _), N).

test(square_faces_exist) :-
    face_size(_, W, H),
    abs(W-H) < 1.0e-9,
    !.

test(colour_and_size_on_several_shapes) :-
    setof(C-W-H, F^(face_colour(F, C), face_size(F, W, H)), Kinds),
    member(C-W-H, Kinds),
    aggregate_all(count, ( shape_face(_, F), face_colour(F, C), face_size(F, W, H) ), N),
    N >= 3,
    !.

test(front_face_corners) :-
    rdf_global_id(shape:'TargetBox_front', F),
    face_corners(F, [A,_,C,_]),
    A = [AX,AY,AZ], C = [CX,CY,CZ],
    abs(AX-0.25) < 1.0e-6, abs(AY+0.15) < 1.0e-6, abs(AZ) < 1.0e-6,
    abs(CX-0.25) < 1.0e-6, abs(CY-0.15) < 1.0e-6, abs(CZ-0.4) < 1.0e-6.

test(colour_rgb, [nondet, Hex == '#d62728']) :-
    colour_rgb(red, Hex).

test(a_face_read_again_after_its_file_changes_has_its_new_size_and_reach) :-
    Face = 't:F a kbs:ShapeFace ; kbs:hasColour kbs:Red ; kbs:width ~w ; kbs:height 0.4e0 ;
    kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z ~w ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .',
    Shape = 't:Extra a kbs:Shape ; rdfs:label "Extra" ; kbs:hasFace t:F .~n',
    atom_concat(Shape, Face, Template),
    format(atom(Before), Template, ['0.3e0', '0.2e0']),
    format(atom(After), Template, ['0.5e0', '0.1e0']),
    write_temp_turtle(Before, File),
    write_temp_turtle(After, Changed),
    shapes_load(File),
    shape_name(S, 'Extra'),
    shape_face(S, F),
    face_size(F, 0.3, 0.4),
    face_placement(F, pose([_, _, 0.2], _)),
    shape_reach(S, Reach0),
    read_file_to_string(Changed, Text, []),
    setup_call_cleanup(open(File, write, Out), write(Out, Text), close(Out)),
    shapes_load(File),
    face_size(F, W, _),
    face_placement(F, pose([_, _, Z], _)),
    shape_reach(S, Reach),
    kb_reset_abox,
    W =:= 0.5,
    Z =:= 0.1,
    abs(Reach0 - 0.25) < 1.0e-9,
    abs(Reach - sqrt(0.25**2 + 0.2**2)) < 1.0e-9.

test(scenario_library_adds_shape) :-
    good_face(F),
    format(atom(T), 't:Extra a kbs:Shape ; rdfs:label "Extra" ; kbs:hasFace t:F .~n~w', [F]),
    write_temp_turtle(T, File),
    shapes_load(File),
    shape_name(S, 'Extra'),
    shape_face(S, _),
    kb_reset_abox,
    \+ shape_name(_, 'Extra').

test(no_faces, R == no_faces) :-
    load_error('t:Empty a kbs:Shape ; rdfs:label "Empty" .', R).

test(no_colour, R = no_colour(_)) :-
    load_error('t:S a kbs:Shape ; kbs:hasFace t:F .
t:F a kbs:ShapeFace ; kbs:width 0.3e0 ; kbs:height 0.4e0 ; kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .', R).

test(unknown_colour, R = unknown_colour(_, _)) :-
    load_error('t:S a kbs:Shape ; kbs:hasFace t:F .
t:F a kbs:ShapeFace ; kbs:hasColour kbs:Chartreuse ; kbs:width 0.3e0 ; kbs:height 0.4e0 ;
    kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .', R).

test(zero_width, R == bad_size(F, width)) :-
    rdf_global_id(t:'F', F),
    load_error('t:S a kbs:Shape ; kbs:hasFace t:F .
t:F a kbs:ShapeFace ; kbs:hasColour kbs:Red ; kbs:width 0.0e0 ; kbs:height 0.4e0 ;
    kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .', R).

test(negative_height, R == bad_size(F, height)) :-
    rdf_global_id(t:'F', F),
    load_error('t:S a kbs:Shape ; kbs:hasFace t:F .
t:F a kbs:ShapeFace ; kbs:hasColour kbs:Red ; kbs:width 0.3e0 ; kbs:height -0.4e0 ;
    kbs:hasPlacement t:FP .
t:FP a kbs:Pose ; kbs:x 0.0e0 ; kbs:y 0.0e0 ; kbs:z 0.2e0 ;
    kbs:qw 1.0e0 ; kbs:qx 0.0e0 ; kbs:qy 0.0e0 ; kbs:qz 0.0e0 .', R).

test(shape_defined_twice, R = defined_twice(_)) :-
    good_face(F),
    format(atom(T), '<http://kbsearch.org/shapes#TargetBox> a kbs:Shape ; kbs:hasFace t:F .~n~w', [F]),
    load_error(T, R).

test(message_names_file_shape_and_reason, nondet) :-
    write_temp_turtle('t:Empty a kbs:Shape .', File),
    catch(shapes_load(File), E, true),
    message_to_string(E, S),
    sub_string(S, _, _, _, File),
    sub_string(S, _, _, _, "shape Empty"),
    sub_string(S, _, _, _, "no faces").

test(syntax_error, error(syntax_error(_), _)) :-
    write_temp_turtle('t:S a kbs:Shape ; kbs:hasFace "unterminated .', File),
    shapes_load(File).

message_to_string(E, S) :-
    phrase(prolog:translate_message(E), Lines),
    with_output_to(string(S), print_message_lines(current_output, '', Lines)).

:- end_tests(kb_shapes).
