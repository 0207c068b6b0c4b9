:- begin_tests(kb_snapshot, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

:- use_module(library(semweb/rdf11)).
:- use_module(test_support, [write_temp_text/2]).
:- use_module(ontology, [kb_reset_abox/0]).

test(round_trip, After == Before) :-
    kb_reset_abox,
    rdf_global_id(shape:'GreenCube', S),
    object_create(S, pose([1.0,2.0,0.0],[1.0,0.0,0.0,0.0]), O),
    observed_face_create(green, [[0.0,0.0,0.0],[0.0,0.4,0.0],[0.0,0.4,0.4],[0.0,0.0,0.4]], [], F),
    observed_face_use(F, O),
    setof(rdf(A,B,C), snapshot_triple(A,B,C), Before),
    tmp_file(snapshot, File),
    snapshot_save(File),
    kb_reset_abox,
    \+ snapshot_triple(_, _, _),
    snapshot_load(File),
    setof(rdf(A,B,C), snapshot_triple(A,B,C), After).

test(base_graphs_are_left_out, fail) :-
    rdf_global_id(kbs:'Shape', Shape),
    snapshot_triple(_, rdf:type, Shape).

test(not_turtle, error(syntax_error(_), file(File, Line, _, _))) :-
    write_temp_text('<a> <b> <c> .\n<a> <b> "unterminated .\n', File),
    Line = 3,
    snapshot_load(File).

test(bad_file_adds_nothing, fail) :-
    kb_reset_abox,
    write_temp_text('<a> <b> <c> .\n<a> <b> "unterminated .\n', File),
    catch(snapshot_load(File), _, true),
    snapshot_triple(_, _, _).

:- end_tests(kb_snapshot).
