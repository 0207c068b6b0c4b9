:- use_module(ontology, [kb_reset_abox/0]).

:- begin_tests(kb_plans, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

%   From the robot (w0) to an inspection point (w1), look for a face: if it
%   is seen, go on to w2 and sense; if not, replan.
small(plan([ waypoint(w0, 0.5, 0.5, 0.0, robot),
             waypoint(w1, 2.0, 0.5, 0.0, inspection),
             waypoint(w2, 2.0, 3.0, 1.57, inspection) ],
           n0,
           [ navigate(n0, w0, w1, 5.0, n1),
             sense(n1, w1, n2),
             observe(n2, w1, 'http://kbsearch.org/shapes#TargetBox_right', n3, n6),
             navigate(n3, w1, w2, 8.3, n4),
             sense(n4, w2, n5),
             goal(n5),
             replan(n6, "the face was not seen") ],
           21.6, inf)).

test(steps_and_kinds) :-
    small(T),
    plan_assert(T, P),
    aggregate_all(count, plan_step(P, _), 7),
    plan_first_step(P, First),
    step_kind(First, kbs:'Navigate'),
    step_next(First, Sense),
    step_kind(Sense, kbs:'SenseViewCone').

test(branches, [nondet]) :-
    small(T),
    plan_assert(T, P),
    plan_step(P, Observe),
    step_kind(Observe, kbs:'ObserveFace'),
    step_branch(Observe, seen, Yes),
    step_kind(Yes, kbs:'Navigate'),
    step_branch(Observe, not_seen, No),
    step_kind(No, kbs:'Replan').

test(waypoints_have_poses, [nondet]) :-
    small(T),
    plan_assert(T, P),
    plan_first_step(P, First),
    step_waypoint(First, W),
    rdf(W, rdf:type, kbs:'InspectionPoint'),
    waypoint_pose(W, pose2d(X, Y, _)),
    abs(X-2.0) < 1.0e-9, abs(Y-0.5) < 1.0e-9.

test(latest_plan_is_the_last_made) :-
    small(T),
    plan_assert(T, _),
    plan_assert(T, Second),
    latest_plan(Latest),
    Latest == Second.

test(print_shows_the_branches, [nondet]) :-
    small(T),
    plan_assert(T, P),
    with_output_to(string(S), plan_print(P)),
    sub_string(S, _, _, _, "expected travel 21.6 s, no fixed order"),
    sub_string(S, _, _, _, "  seen:"),
    sub_string(S, _, _, _, "replan (the face was not seen)").

test(dangling_link, error(domain_error(plan_link, n9))) :-
    plan_assert(plan([waypoint(w0, 0.0, 0.0, 0.0, robot)], n0,
                     [sense(n0, w0, n9)], 0.0, 0.0), _).

:- end_tests(kb_plans).
