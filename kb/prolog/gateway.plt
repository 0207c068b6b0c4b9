:- begin_tests(kb_gateway).

test(solutions_in_json) :-
    gateway_json("member(X-Y, [a-1, \"s\"-f(_, [], 0.5)])", Json),
    Json == "[[\"X\",\"Y\"],[\"none\",\"a\",1],[\"none\",\"s\",{\"f\":[null,[],0.5]}]]".

test(quotes_escaped) :-
    gateway_json("X = 'it''s \\\\ \"quoted\"'", Json),
    Json == "[[\"X\"],[\"none\",\"it's \\\\ \\\"quoted\\\"\"]]".

test(special_floats) :-
    gateway_json("X is inf, Y is -inf, Z is nan", Json),
    Json == "[[\"X\",\"Y\",\"Z\"],[\"none\",Infinity,-Infinity,NaN]]".

test(no_solution) :-
    gateway_json("fail", Json),
    Json == "[[]]".

test(error_as_text) :-
    gateway_json("X is 1/0", Json),
    sub_string(Json, 0, _, _, "[[\"X\"],[\"//2: Arithmetic: evaluation error").

test(syntax_error_as_text) :-
    gateway_json("foo(", Json),
    sub_string(Json, 0, _, _, "[[],[\"Syntax error: ").

:- end_tests(kb_gateway).
