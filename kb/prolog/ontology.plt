:- use_module(ontology, [kb_reset_abox/0]).

:- begin_tests(kb_ontology, [setup(kb_reset_abox), cleanup(kb_reset_abox)]).

:- use_module(library(semweb/rdf11)).

test(new_individuals_are_distinct, true(A \== B)) :-
    kb_new_individual(kbs:'Scene', A),
    kb_new_individual(kbs:'Scene', B).

test(new_individual_is_typed) :-
    kb_new_individual(kbs:'Scene', S),
    rdf(S, rdf:type, kbs:'Scene').

test(individuals_are_numbered_in_the_order_made, true(N1 > N0)) :-
    kb_new_individual(kbs:'ObservedFace', A),
    kb_new_individual(kbs:'Scene', B),
    kb_individual_number(A, N0),
    kb_individual_number(B, N1).

test(an_individual_not_made_numbered_has_no_number, fail) :-
    kb_individual_number(kbi:'Search', _).

test(instance_of_superclass) :-
    kb_new_individual(kbs:'InspectionPoint', P),
    kb_instance_of(P, kbs:'Waypoint').

test(number_round_trip, X =:= 1.5) :-
    kb_new_individual(kbs:'Pose2D', P),
    kb_assert_number(P, kbs:x, 1.5),
    kb_number(P, kbs:x, X).

test(reset_keeps_base_graphs, nondet) :-
    kb_new_individual(kbs:'Scene', S),
    kb_reset_abox,
    \+ rdf(S, _, _),
    rdf(kbs:'Scene', rdf:type, owl:'Class'),
    kb_shapes:is_shape(_).

test(tbox_has_every_class) :-
    forall(member(C, ['Shape','ShapeFace','Colour','ObservedFace','ObjectInScene',
                      'Scene','Pose','Pose2D','InspectionPoint','Waypoint','View',
                      'Plan','Navigate','SenseViewCone','ObserveFace']),
           ( rdf_global_id(kbs:C, IRI), rdf(IRI, rdf:type, owl:'Class') )).

:- end_tests(kb_ontology).
