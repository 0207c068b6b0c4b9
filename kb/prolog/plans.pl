:- module(kb_plans,
          [ plan_assert/2,              % +PlanTerm, -Plan
            is_plan/1,                  % ?Plan
            latest_plan/1,              % -Plan
            plan_step/2,                % ?Plan, ?Step
            plan_first_step/2,          % ?Plan, ?Step
            step_kind/2,                % ?Step, ?Kind
            step_next/2,                % ?Step, ?Next
            step_branch/3,              % ?Step, ?Outcome, ?Next
            step_waypoint/2,            % ?Step, ?Waypoint
            waypoint_pose/2,            % ?Waypoint, -Pose2D
            plan_print/1                % +Plan
          ]).

/** <module> Search plans: the branching plans of the search, as the KB holds them

A Plan has PlanSteps: Navigate (fromWaypoint, toWaypoint, travelTime),
SenseViewCone (atWaypoint, an InspectionPoint), ObserveFace (atWaypoint,
observesFace: the ShapeFace looked for), and the leaves PlanGoal and
Replan. A step goes on by nextStep; an ObserveFace branches by ifSeen and
ifNotSeen. The plan records its expectedCost over the scenes and the
fixedOrderCost of visiting the same points in the best order without
looking. Python builds the plan and hands it over as one term
(plan_assert/2); the REPL reads it back:

    ?- latest_plan(P), plan_print(P).
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2, domain_error/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(ontology, [kb_new_individual/2, kb_assert_number/3, kb_number/3,
                         kb_abox_graph/1]).

:- rdf_meta
    is_plan(r),
    plan_step(r, r),
    plan_first_step(r, r),
    step_class(?, r),
    step_kind(r, r),
    step_next(r, r),
    step_branch(r, ?, r),
    step_waypoint(r, r),
    waypoint_pose(r, -),
    plan_print(r).

%!  plan_assert(+PlanTerm, -Plan) is det.
%
%   Assert a plan given as
%   plan(Waypoints, Root, Steps, ExpectedCost, FixedOrderCost), where
%
%     - Waypoints are waypoint(Id, X, Y, Yaw, Kind), Kind robot,
%       inspection or waypoint (a connecting one);
%     - Steps are navigate(Id, From, To, Seconds, Next), sense(Id, At,
%       Next), observe(Id, At, Face, IfSeen, IfNotSeen), goal(Id) and
%       replan(Id, Reason), linked by the Ids of steps and waypoints;
%     - the costs are seconds, or the atom inf.

plan_assert(plan(Waypoints, Root, Steps, Expected, Fixed), Plan) :-
    must_be(list, Waypoints),
    must_be(list, Steps),
    kb_new_individual(kbs:'Plan', Plan),
    maplist(waypoint_assert, Waypoints, WaypointPairs),
    maplist(step_individual(Plan), Steps, StepPairs),
    maplist(step_link(WaypointPairs, StepPairs), Steps),
    (   memberchk(Root-First, StepPairs)
    ->  rdf_assert(Plan, kbs:firstStep, First)
    ;   domain_error(plan_step, Root)
    ),
    cost_assert(Plan, kbs:expectedCost, Expected),
    cost_assert(Plan, kbs:fixedOrderCost, Fixed),
    aggregate_all(count, is_plan(_), N),
    kb_assert_number(Plan, kbs:sequence, N).

waypoint_assert(waypoint(Id, X, Y, Yaw, Kind), Id-Waypoint) :-
    (   Kind == inspection
    ->  kb_new_individual(kbs:'InspectionPoint', Waypoint)
    ;   kb_new_individual(kbs:'Waypoint', Waypoint)
    ),
    kb_new_individual(kbs:'Pose2D', Pose),
    kb_assert_number(Pose, kbs:x, X),
    kb_assert_number(Pose, kbs:y, Y),
    kb_assert_number(Pose, kbs:yaw, Yaw),
    kb_abox_graph(G),
    rdf_assert(Waypoint, kbs:hasPose2D, Pose, G).

step_individual(Plan, Step, Id-Individual) :-
    arg(1, Step, Id),
    functor(Step, Name, _),
    (   step_class(Name, Class)
    ->  kb_new_individual(Class, Individual)
    ;   domain_error(plan_step, Step)
    ),
    kb_abox_graph(G),
    rdf_assert(Plan, kbs:hasStep, Individual, G).

step_class(navigate, kbs:'Navigate').
step_class(sense,    kbs:'SenseViewCone').
step_class(observe,  kbs:'ObserveFace').
step_class(goal,     kbs:'PlanGoal').
step_class(replan,   kbs:'Replan').

step_link(Ws, Ss, Step) :-
    step_assert(Step, Ws, Ss).

step_assert(navigate(Id, From, To, Seconds, Next), Ws, Ss) :-
    step_of(Ss, Id, S),
    link(S, kbs:fromWaypoint, Ws, From),
    link(S, kbs:toWaypoint, Ws, To),
    kb_assert_number(S, kbs:travelTime, Seconds),
    link(S, kbs:nextStep, Ss, Next).
step_assert(sense(Id, At, Next), Ws, Ss) :-
    step_of(Ss, Id, S),
    link(S, kbs:atWaypoint, Ws, At),
    link(S, kbs:nextStep, Ss, Next).
step_assert(observe(Id, At, Face, IfSeen, IfNotSeen), Ws, Ss) :-
    step_of(Ss, Id, S),
    link(S, kbs:atWaypoint, Ws, At),
    kb_abox_graph(G),
    rdf_assert(S, kbs:observesFace, Face, G),
    link(S, kbs:ifSeen, Ss, IfSeen),
    link(S, kbs:ifNotSeen, Ss, IfNotSeen).
step_assert(goal(_), _, _).
step_assert(replan(Id, Reason), _, Ss) :-
    step_of(Ss, Id, S),
    text_to_string(Reason, Text),
    kb_abox_graph(G),
    rdf_assert(S, rdfs:comment, Text^^xsd:string, G).

step_of(Pairs, Id, Individual) :-
    memberchk(Id-Individual, Pairs).

link(Subject, Property, Pairs, Id) :-
    (   memberchk(Id-Object, Pairs)
    ->  kb_abox_graph(G),
        rdf_assert(Subject, Property, Object, G)
    ;   domain_error(plan_link, Id)
    ).

cost_assert(_, _, inf) :- !.
cost_assert(Plan, Property, Seconds) :-
    kb_assert_number(Plan, Property, Seconds).

%!  is_plan(?Plan) is nondet.

is_plan(Plan) :-
    rdf(Plan, rdf:type, kbs:'Plan').

%!  latest_plan(-Plan) is semidet.
%
%   The plan made last (the highest kbs:sequence).

latest_plan(Plan) :-
    aggregate_all(max(N, P), ( is_plan(P), kb_number(P, kbs:sequence, N) ), max(_, Plan)).

%!  plan_step(?Plan, ?Step) is nondet.

plan_step(Plan, Step) :-
    rdf(Plan, kbs:hasStep, Step).

%!  plan_first_step(?Plan, ?Step) is nondet.

plan_first_step(Plan, Step) :-
    rdf(Plan, kbs:firstStep, Step).

%!  step_kind(?Step, ?Kind) is nondet.
%
%   Kind is the step's class: kbs:'Navigate', kbs:'SenseViewCone',
%   kbs:'ObserveFace', kbs:'PlanGoal' or kbs:'Replan'.

step_kind(Step, Kind) :-
    step_class(_, Kind),
    rdf(Step, rdf:type, Kind).

%!  step_next(?Step, ?Next) is nondet.

step_next(Step, Next) :-
    rdf(Step, kbs:nextStep, Next).

%!  step_branch(?Step, ?Outcome, ?Next) is nondet.
%
%   The ObserveFace Step goes on to Next when its face is seen (Outcome
%   seen) or not (Outcome not_seen).

step_branch(Step, seen, Next) :-
    rdf(Step, kbs:ifSeen, Next).
step_branch(Step, not_seen, Next) :-
    rdf(Step, kbs:ifNotSeen, Next).

%!  step_waypoint(?Step, ?Waypoint) is nondet.
%
%   Where a sensing step is taken, or where a move ends.

step_waypoint(Step, Waypoint) :-
    (   rdf(Step, kbs:atWaypoint, Waypoint)
    ;   rdf(Step, kbs:toWaypoint, Waypoint)
    ).

%!  waypoint_pose(?Waypoint, -Pose2D) is nondet.

waypoint_pose(Waypoint, pose2d(X, Y, Yaw)) :-
    rdf(Waypoint, kbs:hasPose2D, Pose),
    kb_number(Pose, kbs:x, X),
    kb_number(Pose, kbs:y, Y),
    kb_number(Pose, kbs:yaw, Yaw).

%!  plan_print(+Plan) is det.
%
%   Print Plan as an indented tree, one step a line, branches below their
%   ObserveFace. A step reached twice is printed once and then referred to.

plan_print(Plan) :-
    (   kb_number(Plan, kbs:expectedCost, E)
    ->  format("expected travel ~1f s", [E])
    ;   format("expected travel: not every scene reaches the goal")
    ),
    (   kb_number(Plan, kbs:fixedOrderCost, F)
    ->  format(", best fixed order ~1f s~n", [F])
    ;   format(", no fixed order reaches every point~n")
    ),
    plan_first_step(Plan, First),
    print_steps(First, 1, [], _).

print_steps(Step, Indent, Seen, Seen) :-
    memberchk(Step, Seen),
    !,
    indent(Indent),
    format("(again: ~w)~n", [Step]).
print_steps(Step, Indent, Seen0, Seen) :-
    indent(Indent),
    describe(Step),
    nl,
    (   step_branch(Step, seen, Yes), step_branch(Step, not_seen, No)
    ->  Deeper is Indent + 1,
        indent(Indent), format("seen:~n"),
        print_steps(Yes, Deeper, [Step|Seen0], Seen1),
        indent(Indent), format("not seen:~n"),
        print_steps(No, Deeper, Seen1, Seen)
    ;   step_next(Step, Next)
    ->  print_steps(Next, Indent, [Step|Seen0], Seen)
    ;   Seen = [Step|Seen0]
    ).

indent(Indent) :-
    Spaces is 2*Indent,
    format("~*c", [Spaces, 0' ]).

describe(Step) :-
    rdf(Step, rdf:type, kbs:'Navigate'),
    !,
    rdf(Step, kbs:toWaypoint, To),
    waypoint_pose(To, pose2d(X, Y, _)),
    kb_number(Step, kbs:travelTime, T),
    format("navigate to (~2f, ~2f), ~1f s", [X, Y, T]).
describe(Step) :-
    rdf(Step, rdf:type, kbs:'SenseViewCone'),
    !,
    rdf(Step, kbs:atWaypoint, At),
    waypoint_pose(At, pose2d(X, Y, _)),
    format("sense the view cone at (~2f, ~2f)", [X, Y]).
describe(Step) :-
    rdf(Step, rdf:type, kbs:'ObserveFace'),
    !,
    rdf(Step, kbs:observesFace, Face),
    format("observe face ~w", [Face]).
describe(Step) :-
    rdf(Step, rdf:type, kbs:'PlanGoal'),
    !,
    format("done: every inspection point sensed").
describe(Step) :-
    rdf(Step, rdfs:comment, Reason^^xsd:string),
    format("replan (~w)", [Reason]).
