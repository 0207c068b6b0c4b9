:- module(kb_gateway,
          [ gateway_call/2,             % :Goal, -Error
            gateway_json/2,             % +GoalText, -Json
            json_text/2,                % +Term, -Json
            gateway_stop_threads/0,
            gateway_keep_store_still/0
          ]).

/** <module> Calls from Python

Python runs every goal through gateway_call/2, so that a Prolog error
arrives in Python as the text Prolog would print, not as a raw term. It
gets the solutions from gateway_json/2, as one string of JSON: pyswip
converts a term to Python a node at a time, five times slower than this
module writes it (281 ms against 52 ms for a list of 1,000 regions).
*/

:- use_module(ontology, [kb_message_text/2]).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(http/json), []).

:- meta_predicate gateway_call(0, -).

:- dynamic stopping/0.
:- multifile user:message_hook/3.

:- dynamic collector_stopped/0.

%   The threads stopped as the process exits end without a word, and so
%   does the store's collector when gateway_keep_store_still/0 stops it.
user:message_hook(abnormal_thread_completion(_, exception(_)), warning, _) :-
    stopping.
%   The message names the thread's goal (rdf_gc_loop), not its alias.
user:message_hook(abnormal_thread_completion(Goal, exception('$aborted')), warning, _) :-
    collector_stopped,
    strip_module(Goal, _, rdf_gc_loop).

%!  gateway_call(:Goal, -Error) is nondet.
%
%   Expand Goal as the toplevel would (so prefixed names such as
%   kbs:'Scene' work), then call it. If it raises an exception, succeed
%   once with Error bound to the message text; otherwise Error is `none`
%   on each solution.

gateway_call(Goal, Error) :-
    collect_garbage,
    catch(( expand_goal(Goal, Expanded),
            call(Expanded),
            Error = none
          ),
          Exception, true),
    (   var(Exception)
    ->  true
    ;   kb_message_text(Exception, Error)
    ).

%!  gateway_json(+GoalText, -Json) is det.
%
%   Json is a string holding a JSON array: the names of GoalText's
%   variables, then for each solution of GoalText as gateway_call/2
%   runs it the error (`none`) and their values. A syntax error in
%   GoalText is the error of the one solution, with no names. In
%   JSON, a number is itself (inf and nan are Infinity and NaN), an
%   atom or a string is a string, a list is an array, a variable is
%   null, and any other compound is an object of one member, its name
%   to the array of its arguments.

gateway_json(GoalText, Json) :-
    catch(term_string(Goal, GoalText, [variable_names(Bindings)]), Exception, true),
    (   var(Exception)
    ->  maplist(binding, Bindings, Names, Vars),
        findall([Error|Vars], gateway_call(Goal, Error), Rows)
    ;   Names = [],
        kb_message_text(Exception, Error),
        Rows = [[Error]]
    ),
    json_text([Names|Rows], Json).

binding(Name=Var, Name, Var).

%!  json_text(+Term, -Json:string) is det.
%
%   Json is Term in JSON, as gateway_json/2 writes values. The callbacks
%   hand Python long lists so: pyswip converts a term a node at a time,
%   six times slower (12 ms against 2 for 20 objects of a view).

json_text(Term, Json) :-
    with_output_to(string(Json), json_value(Term)).

json_value(Term) :-
    var(Term),
    !,
    write(null).
json_value(Term) :-
    float(Term),
    !,
    (   float_class(Term, nan)
    ->  write('NaN')
    ;   float_class(Term, infinite)
    ->  (   Term > 0 -> write('Infinity') ; write('-Infinity') )
    ;   write(Term)
    ).
json_value(Term) :-
    number(Term),
    !,
    write(Term).
json_value(Term) :-
    is_list(Term),
    !,
    write('['),
    json_values(Term),
    write(']').
json_value(Term) :-
    (   atom(Term)
    ;   string(Term)
    ),
    !,
    json:json_write_string(current_output, Term).
json_value(Term) :-
    compound(Term),
    !,
    compound_name_arguments(Term, Name, Arguments),
    write('{'),
    json:json_write_string(current_output, Name),
    write(':['),
    json_values(Arguments),
    write(']}').
json_value(Term) :-
    term_string(String, Term),
    json:json_write_string(current_output, String).

json_values([]).
json_values([H|T]) :-
    json_value(H),
    (   T == []
    ->  true
    ;   write(','),
        json_values(T)
    ).

%!  gateway_keep_store_still is det.
%
%   Stop semweb's collector thread (`__rdf_GC`). It reorganises the store
%   on the clock, every 0.1 s of wall time, and the order in which the
%   store gives triples changes with it: a mission would not be the same
%   twice. Instead gateway_call/2 collects the garbage before each goal, by
%   the collector's own rule, so the store changes only as the goals run.

gateway_keep_store_still :-
    (   collector_stopped
    ->  true
    ;   assertz(collector_stopped),
        % semweb starts the collector when the store first holds garbage.
        rdf_assert(kb_gateway, kb_gateway, garbage),
        rdf_retractall(kb_gateway, kb_gateway, garbage),
        stop_collector(50)
    ).

%   stop_collector(+Tries): stop the collector once it runs, looking for
%   it up to Tries times, 20 ms apart. semweb starts it once: stopped,
%   it was not started again by 200,000 assertions and 66,666
%   retractions in our tests.
stop_collector(Tries) :-
    (   catch(thread_property(Collector, alias('__rdf_GC')), _, fail)
    ->  catch(thread_signal(Collector, abort), _, true),
        wait_for_threads([Collector], 50)
    ;   Tries > 0
    ->  sleep(0.02),
        Left is Tries - 1,
        stop_collector(Left)
    ;   true
    ).

%   collect_garbage: what the collector thread does each time it wakes up
%   (rdf_db's consider_gc/1 and one pass of rdf_gc/1, both its own).
collect_garbage :-
    (   collector_stopped,
        rdf_db:consider_gc(0)
    ->  rdf_db:rdf_gc(_)
    ;   true
    ).

%!  gateway_stop_threads is det.
%
%   Stop every thread but this one, such as semweb's garbage collector
%   (`__rdf_GC`), and wait for them to end. Python calls it as its process
%   exits, before pyswip cleans Prolog up: a collector still at work then
%   (after a graph was unloaded, as when a shape library is refused) makes
%   that cleanup crash.

gateway_stop_threads :-
    assertz(stopping),
    thread_self(Me),
    findall(T, ( thread_property(T, status(running)), T \== Me, T \== main ), Threads),
    forall(member(T, Threads), catch(thread_signal(T, abort), _, true)),
    wait_for_threads(Threads, 50).

wait_for_threads(Threads, Tries) :-
    (   Tries =:= 0
    ->  true
    ;   \+ ( member(T, Threads), catch(thread_property(T, status(running)), _, fail) )
    ->  true
    ;   sleep(0.02),
        Left is Tries - 1,
        wait_for_threads(Threads, Left)
    ).
