:- module(kb_test_support,
          [ write_temp_turtle/2,        % +Text, -File
            write_temp_text/2,          % +Text, -File
            with_abox/1                 % :Goal
          ]).

/** <module> Helpers for the plunit suites

Like KnowRob's begin_rdf_tests: suites start and end with an empty ABox,
and fixture libraries are written to temporary Turtle files.
*/

:- use_module(library(semweb/rdf11), [rdf_register_prefix/2]).

:- rdf_register_prefix(t, 'http://kbsearch.org/test#').
:- use_module(ontology, [kb_reset_abox/0]).

:- meta_predicate with_abox(0).

%!  write_temp_turtle(+Text, -File) is det.
%
%   Write the Turtle Text, after the kbsearch prefixes, to a new temporary
%   file.

write_temp_turtle(Text, File) :-
    tmp_file_stream(text, File, Out),
    format(Out, '@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .~n', []),
    format(Out, '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .~n', []),
    format(Out, '@prefix kbs: <http://kbsearch.org/ontology#> .~n', []),
    format(Out, '@prefix t: <http://kbsearch.org/test#> .~n', []),
    format(Out, '~w~n', [Text]),
    close(Out).

%!  write_temp_text(+Text, -File) is det.
%
%   Write Text as it is to a new temporary file.

write_temp_text(Text, File) :-
    tmp_file_stream(text, File, Out),
    format(Out, '~w', [Text]),
    close(Out).

%!  with_abox(:Goal) is semidet.
%
%   Run Goal between two resets of the ABox.

with_abox(Goal) :-
    setup_call_cleanup(kb_reset_abox, Goal, kb_reset_abox).
