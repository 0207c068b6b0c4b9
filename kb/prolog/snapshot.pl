:- module(kb_snapshot,
          [ snapshot_save/1,            % +File
            snapshot_load/1,            % +File
            snapshot_triple/3           % ?S, ?P, ?O
          ]).

/** <module> Snapshots of a mission's KB

A snapshot is a Turtle file of every triple that is not in a base graph
(the TBox and the default shape library): the mission's instances and any
shapes its scenario added. Loading one reads triples only; nothing in the
file is run.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(semweb/turtle), [rdf_save_turtle/2, rdf_read_turtle/3]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2, nth1/3]).
:- use_module(library(readutil), [read_file_to_string/3]).
:- use_module(library(sgml), [xsd_number_string/2]).

:- multifile prolog:message//1.
:- use_module(ontology, [kb_base_graph/1, kb_abox_graph/1, kb_file_error/3]).
:- use_module(observations, [observed_faces_index/0]).

%!  snapshot_triple(?S, ?P, ?O) is nondet.
%
%   S P O is a triple that a snapshot holds.

snapshot_triple(S, P, O) :-
    rdf_graph(Graph),
    \+ kb_base_graph(Graph),
    rdf(S, P, O, Graph).

%!  snapshot_save(+File) is det.
%
%   Write the snapshot triples to File as Turtle.

snapshot_save(File) :-
    must_be(text, File),
    Tmp = kbsearch_snapshot_out,
    rdf_unload_graph(Tmp),
    setup_call_cleanup(
        forall(snapshot_triple(S, P, O), rdf_assert(S, P, O, Tmp)),
        rdf_save_turtle(File, [graph(Tmp), silent(true)]),
        rdf_unload_graph(Tmp)).

%!  snapshot_load(+File) is det.
%
%   Add the triples of the Turtle snapshot File to the ABox graph.
%
%   @error syntax_error(Message) with the line, if File is not Turtle;
%          nothing is added then.
%   @error kb_snapshot_error(File, Line, ill_typed(Text, Datatype)) if a
%          literal's text is not of its datatype (such as Turtle text in an
%          xsd:double, which an export would write as triples); nothing is
%          added then.

snapshot_load(File) :-
    must_be(text, File),
    catch(rdf_read_turtle(File, Triples, [on_error(error)]),
          Error0,
          ( kb_file_error(File, Error0, Error), throw(Error) )),
    (   member(rdf(_, _, literal(type(Type, Lexical))), Triples),
        \+ well_typed(Type, Lexical)
    ->  text_line(File, Lexical, Line),
        throw(error(kb_snapshot_error(File, Line, ill_typed(Lexical, Type)), _))
    ;   true
    ),
    kb_abox_graph(Graph),
    forall(member(rdf(S, P, O), Triples),
           rdf_db:rdf_assert(S, P, O, Graph)),
    observed_faces_index.

%   The datatypes the KB writes, and what their text must be.
well_typed(Type, Lexical) :-
    (   numeric_type(Type)
    ->  atom_string(Lexical, Text),
        catch(xsd_number_string(_, Text), _, fail)
    ;   rdf_equal(Type, xsd:boolean)
    ->  memberchk(Lexical, [true, false, '1', '0'])
    ;   true
    ).

numeric_type(Type) :-
    member(Local, [double, float, decimal, integer, int, long, nonNegativeInteger]),
    rdf_global_id(xsd:Local, Type),
    !.

%   The first line of File that holds Text (1 when none does).
text_line(File, Text, Line) :-
    read_file_to_string(File, Content, []),
    split_string(Content, "\n", "", Lines),
    atom_string(Text, Needle),
    (   nth1(Line, Lines, L),
        sub_string(L, _, _, _, Needle)
    ->  true
    ;   Line = 1
    ).

prolog:message(error(kb_snapshot_error(File, Line, ill_typed(Text, Type)), _)) -->
    { (   atom_length(Text, N), N > 40
      ->  sub_atom(Text, 0, 40, _, Start), atom_concat(Start, '...', Short)
      ;   Short = Text
      ),
      (   rdf_global_id(xsd:Local, Type) -> true ; Local = Type ) },
    [ '~w:~d: the literal "~w" is not an xsd:~w'-[File, Line, Short, Local] ].
