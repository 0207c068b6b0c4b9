:- module(kb_snapshot,
          [ snapshot_save/1,            % +File
            snapshot_load/1,            % +File
            snapshot_triple/3,          % ?S, ?P, ?O
            store_save/1                % +File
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
:- use_module(ontology, [kb_base_graph/1, kb_abox_graph/1, kb_file_error/3]).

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

%!  store_save(+File) is det.
%
%   Write every triple of the store, base graphs included, to File as
%   Turtle; this is what the OWL export reads.

store_save(File) :-
    must_be(text, File),
    rdf_save_turtle(File, [silent(true)]).

%!  snapshot_load(+File) is det.
%
%   Add the triples of the Turtle snapshot File to the ABox graph.
%
%   @error syntax_error(Message) with the line, if File is not Turtle;
%          nothing is added then.

snapshot_load(File) :-
    must_be(text, File),
    catch(rdf_read_turtle(File, Triples, [on_error(error)]),
          Error0,
          ( kb_file_error(File, Error0, Error), throw(Error) )),
    kb_abox_graph(Graph),
    forall(member(rdf(S, P, O), Triples),
           rdf_db:rdf_assert(S, P, O, Graph)).
