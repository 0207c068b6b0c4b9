:- module(kb_gateway,
          [ gateway_call/2              % :Goal, -Error
          ]).

/** <module> Calls from Python

Python runs every goal through gateway_call/2, so that a Prolog error
arrives in Python as the text Prolog would print, not as a raw term.
*/

:- meta_predicate gateway_call(0, -).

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
    ;   message_text(Exception, Error)
    ).

message_text(Exception, Text) :-
    (   catch(phrase(prolog:translate_message(Exception), Lines), _, fail)
    ->  true
    ;   Lines = ['~q'-[Exception]]
    ),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n ", [Text]).
