:- begin_tests(kb_callbacks).

test(without_python, [ condition(\+ callbacks_registered),
                       error(existence_error(kbsearch_callback, py_pose_fit/4)) ]) :-
    pose_fit([[0,0,0]], [[0,0,0]], _, _).

test(pose_fit_recovers_a_translation,
     [ condition(callbacks_registered), true(R < 1.0e-9) ]) :-
    Model = [[0.0,0.0,0.0], [1.0,0.0,0.0], [1.0,1.0,0.0], [0.0,1.0,0.0]],
    maplist([[X,Y,Z],[X1,Y1,Z]]>>(X1 is X+2.0, Y1 is Y+3.0), Model, Seen),
    pose_fit(Model, Seen, pose([PX,PY,PZ], [W,_,_,_]), R),
    abs(PX-2.0) < 1.0e-9, abs(PY-3.0) < 1.0e-9, abs(PZ) < 1.0e-9,
    abs(abs(W)-1.0) < 1.0e-9.

:- end_tests(kb_callbacks).
