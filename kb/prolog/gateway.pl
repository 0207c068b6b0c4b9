:- module(kb_gateway,
          [ gateway_call/2,             % :Goal, -Error
            gateway_stop_threads/0
          ]).

/** <module> Calls from Python

Python runs every goal through gateway_call/2, so that a Prolog error
arrives in Python as the text Prolog would print, not as a raw term.
*/

:- use_module(ontology, [kb_message_text/2]).

:- meta_predicate gateway_call(0, -).

:- dynamic stopping/0.
:- multifile user:message_hook/3.

%   The threads stopped as the process exits end without a word.
user:message_hook(abnormal_thread_completion(_, exception(_)), warning, _) :-
    stopping.

%!  gateway_call(:Goal, -Error) is nondet.
%
%   Expand Goal as the toplevel would (so prefixed names such as
%   kbs:'Scene' work), then call it. If it raises an exception, succeed
%   once with Error bound to the message text; otherwise Error is `none`
%   on each solution.

gateway_call(Goal, Error) :-
    catch(( expand_goal(Goal, Expanded),
            call(Expanded),
            Error = none
          ),
          Exception, true),
    (   var(Exception)
    ->  true
    ;   kb_message_text(Exception, Error)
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
