:- module(kb_ontology,
          [ kb_load_tbox/0,
            kb_add_base_graph/1,        % +Graph
            kb_base_graph/1,            % ?Graph
            kb_abox_graph/1,            % -Graph
            kb_reset_abox/0,
            kb_new_individual/2,        % +Class, -Individual
            kb_individual_number/2,     % +Individual, -Number
            kb_instance_of/2,           % ?Individual, ?Class
            kb_number/3,                % +Subject, +Property, -Number
            kb_assert_number/3,         % +Subject, +Property, +Number
            kb_file_error/3,            % +File, +Error0, -Error
            kb_message_text/2           % +Exception, -Text
          ]).

/** <module> The kbsearch ontology in the semweb store

The TBox (`owl/kbsearch.owl`) and the default shape library
(`owl/shapes.ttl`) form the _base_ graphs, loaded once. Everything a
mission adds (observed faces, objects, scenes, plans) goes into the ABox
graph, which kb_reset_abox/0 empties. Shapes that a scenario adds are
loaded into a graph of their own by shapes_load/1.

Prefixes: `kbs` (the TBox), `shape` (the shape library) and `kbi` (ABox
individuals).
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(semweb/rdfs), [rdfs_individual_of/2]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [last/2]).

:- rdf_register_prefix(kbs, 'http://kbsearch.org/ontology#').
:- rdf_register_prefix(shape, 'http://kbsearch.org/shapes#').
:- rdf_register_prefix(kbi, 'http://kbsearch.org/abox#').

:- rdf_meta
    kb_new_individual(r, -),
    kb_instance_of(r, r),
    kb_number(r, r, -),
    kb_assert_number(r, r, +).

:- dynamic base_graph/1.

%!  kb_load_tbox is det.
%
%   Load the TBox into the graph `kbsearch_tbox`, once.

kb_load_tbox :-
    base_graph(kbsearch_tbox),
    !.
kb_load_tbox :-
    absolute_file_name(kbsearch('owl/kbsearch.owl'), TBox, [access(read)]),
    rdf_load(TBox, [graph(kbsearch_tbox), format(xml), silent(true)]),
    kb_add_base_graph(kbsearch_tbox).

%!  kb_add_base_graph(+Graph) is det.
%
%   Mark Graph as part of the KB itself rather than of a mission.

kb_add_base_graph(Graph) :-
    must_be(atom, Graph),
    (   base_graph(Graph)
    ->  true
    ;   assertz(base_graph(Graph))
    ).

%!  kb_base_graph(?Graph) is nondet.
%
%   Graph was loaded with the KB itself (the TBox and the default shapes);
%   snapshots leave these graphs out.

kb_base_graph(Graph) :-
    base_graph(Graph).

%!  kb_abox_graph(-Graph) is det.
%
%   The graph that mission instances are asserted into.

kb_abox_graph(kbsearch_abox).

%!  kb_reset_abox is det.
%
%   Remove every triple that is not in a base graph: the mission's
%   instances and any shapes a scenario added. The numbering of new
%   individuals starts again, as in a fresh process: scenes and faces are
%   ordered by IRI, so a mission after another in the same process would
%   otherwise not be the same mission. What modules memoise of the
%   individuals goes too (abox_reset_hook/0).

kb_reset_abox :-
    forall(( rdf_graph(Graph), \+ base_graph(Graph) ),
           rdf_unload_graph(Graph)),
    flag(kb_individual, _, 0),
    forall(abox_reset_hook, true).

%!  abox_reset_hook is nondet.
%
%   Multifile: each clause forgets what a module memoises of the ABox's
%   individuals, whose names kb_reset_abox/0 gives out again.

:- multifile abox_reset_hook/0.

%!  kb_new_individual(+Class, -Individual) is det.
%
%   Create a fresh IRI in the `kbi` namespace, named after Class, and
%   assert that it is an instance of Class in the ABox graph.

kb_new_individual(Class, Individual) :-
    must_be(atom, Class),
    rdf_global_id(_:Local, Class),
    kb_abox_graph(Graph),
    repeat,
        flag(kb_individual, N, N+1),
        format(atom(Name), '~w_~d', [Local, N]),
        rdf_global_id(kbi:Name, Individual),
        \+ rdf(Individual, _, _),
    !,
    rdf_assert(Individual, rdf:type, Class, Graph).

%!  kb_individual_number(+Individual, -Number) is semidet.
%
%   Number is the sequence number that kb_new_individual/2 gave
%   Individual: individuals are numbered in the order they were made.
%   The store enumerates them in an order of its own, which need not be
%   that one, nor the same in two runs.

kb_individual_number(Individual, Number) :-
    rdf_global_id(kbi:Name, Individual),
    atomic_list_concat(Parts, '_', Name),
    last(Parts, Digits),
    atom_number(Digits, Number),
    integer(Number).

%!  kb_instance_of(?Individual, ?Class) is nondet.
%
%   Individual is an instance of Class, or of a subclass of it.

kb_instance_of(Individual, Class) :-
    rdfs_individual_of(Individual, Class).

%!  kb_number(+Subject, +Property, -Number) is semidet.
%
%   Subject has a numeric literal for Property, an IRI or a prefixed
%   name such as kbs:x.

kb_number(Subject, Property0, Number) :-
    rdf_global_id(Property0, Property),
    rdf(Subject, Property, Literal),
    literal_number(Literal, Number).

literal_number(Value^^_, Number) :-
    number(Value),
    !,
    Number = Value.
literal_number(Value^^_, Number) :-
    string(Value),
    catch(number_string(Number, Value), _, fail).

%!  kb_assert_number(+Subject, +Property, +Number) is det.
%
%   Assert Number as an xsd:double literal in the ABox graph.

kb_assert_number(Subject, Property0, Number) :-
    rdf_global_id(Property0, Property),
    must_be(number, Number),
    Double is float(Number),
    kb_abox_graph(Graph),
    rdf_assert(Subject, Property, Double^^xsd:double, Graph).

%!  kb_file_error(+File, +Error0, -Error) is det.
%
%   Error is Error0 with a parser's stream context replaced by the file
%   name, so that its message reads `File:Line:Column: Syntax error: ...`.

kb_file_error(File, error(Formal, stream(_, Line, LinePos, CharNo)),
              error(Formal, file(File, Line, LinePos, CharNo))) :-
    !.
kb_file_error(_, Error, Error).

%!  kb_message_text(+Exception, -Text) is det.
%
%   Text is the message Prolog would print for Exception, on one line.

kb_message_text(Exception, Text) :-
    (   catch(phrase(prolog:translate_message(Exception), Lines), _, fail)
    ->  true
    ;   Lines = ['~q'-[Exception]]
    ),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n ", [Text]).
