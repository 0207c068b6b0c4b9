:- module(kb_hypotheses,
          [ search_set_target/1,        % +Shape
            search_target/1,            % ?Shape
            unexplored_set/1,           % +Regions
            unexplored_region/3,        % ?Region, -Centre, -Area
            target_hypothesis/2,        % -Where, -Weight
            target_hypothesis/3,        % +Shape, -Where, -Weight
            face_unexplained_share/2    % +ObservedFace, -Share
          ]).

/** <module> Where the target may be: its candidates and the floor not yet seen

The belief over the target's place weighs two kinds of hypothesis. One is a
candidate pose, at(Pose): the target's pose in the scenes that hold it,
poses that are the same pose (same_pose/2) taken together. The other is a
region of floor where the target could stand unseen, unexplored(Region),
which Python computes from the voxel map (kbsearch.mapping.unexplored) and
sets here with unexplored_set/1.

Every scene weighs the same (no scene at all is the one empty world). A
scene that holds the target gives its weight to the target's pose there; a
scene that does not says the target stands where nothing has been seen, and
its weight is spread over the unexplored regions by their area: the prior of
the target's place is uniform per unit of floor where it could stand
unseen. Weights sum to 1. When no floor is left unexplored, the weight of
the scenes without the target has nowhere to go, and the candidates' weights
are normalised among themselves. No hypothesis has weight 0. A region seen empty loses its area, so its
weight; a face that tells the target apart leaves one scene, so one
hypothesis.

The search's target and the regions are ABox individuals (kbs:Search,
kbs:UnexploredRegion), so a snapshot keeps them and target_hypothesis/2
answers under `kbsearch repl --load`.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2, append/3, sum_list/2]).
:- use_module(library(apply), [foldl/4, maplist/3]).
:- use_module(library(pairs), [pairs_values/2, group_pairs_by_key/2]).
:- use_module(ontology,
              [ kb_abox_graph/1, kb_number/3, kb_assert_number/3,
                kb_individual_number/2
              ]).
:- use_module(objects, [is_object/1, object_shape/2, object_pose/2]).
:- use_module(observations, [observed_face_centre/3]).
:- use_module(matching, [same_pose/2, observed_face_on/3]).
:- use_module(scenes, [scene_count/1, scene_shape_objects/3, scenes_without/2]).
:- use_module(shapes, [shape_reach/2]).

:- rdf_meta
    face_unexplained_share(r, -),
    search_set_target(r),
    search_target(r),
    unexplored_region(r, -, -),
    target_hypothesis(r, -, -).

%!  search_set_target(+Shape) is det.
%
%   The mission searches for an object of Shape; forgets an earlier
%   search's target.

search_set_target(Shape) :-
    must_be(atom, Shape),
    forall(rdf(Search, rdf:type, kbs:'Search'), rdf_retractall(Search, _, _)),
    kb_abox_graph(G),
    rdf_global_id(kbi:'Search', Search),
    rdf_assert(Search, rdf:type, kbs:'Search', G),
    rdf_assert(Search, kbs:searchesFor, Shape, G).

%!  search_target(?Shape) is semidet.

search_target(Shape) :-
    rdf(Search, rdf:type, kbs:'Search'),
    rdf(Search, kbs:searchesFor, Shape),
    !.

%!  unexplored_set(+Regions) is det.
%
%   Replace the unexplored regions by Regions, a list of
%   region([X,Y], Area): the centre (m) of the floor where the target
%   could stand unseen in one square, and its area (m^2).

unexplored_set(Regions) :-
    must_be(list, Regions),
    forall(rdf(R, rdf:type, kbs:'UnexploredRegion'), rdf_retractall(R, _, _)),
    kb_abox_graph(G),
    foldl(region_assert(G), Regions, 1, _).

%   The regions are named by their place in the list, not by the counter of
%   kb_new_individual/2: they are set again each round, and the names of the
%   other individuals stay as they would be without them.
region_assert(G, region([X, Y], Area), K, K1) :-
    K1 is K + 1,
    format(atom(Name), 'UnexploredRegion_~d', [K]),
    rdf_global_id(kbi:Name, R),
    rdf_assert(R, rdf:type, kbs:'UnexploredRegion', G),
    kb_assert_number(R, kbs:x, X),
    kb_assert_number(R, kbs:y, Y),
    kb_assert_number(R, kbs:standableArea, Area).

%!  unexplored_region(?Region, -Centre, -Area) is nondet.
%
%   Region is floor not yet seen where the target could stand, around
%   Centre = [X,Y], with Area m^2 of such floor. The regions come in the
%   order of the list unexplored_set/1 was given, whatever the store's.

unexplored_region(Region, [X, Y], Area) :-
    (   var(Region)
    ->  findall(K-R,
                ( rdf(R, rdf:type, kbs:'UnexploredRegion'),
                  kb_individual_number(R, K)
                ),
                Regions),
        keysort(Regions, InOrder),
        member(_-Region, InOrder)
    ;   rdf(Region, rdf:type, kbs:'UnexploredRegion')
    ),
    kb_number(Region, kbs:x, X),
    kb_number(Region, kbs:y, Y),
    kb_number(Region, kbs:standableArea, Area).

%!  target_hypothesis(-Where, -Weight) is nondet.
%
%   target_hypothesis/3 for the shape the search looks for.

target_hypothesis(Where, Weight) :-
    search_target(Shape),
    target_hypothesis(Shape, Where, Weight).

%!  target_hypothesis(+Shape, -Where, -Weight) is nondet.
%
%   The object of Shape is at Where with probability Weight: Where is
%   at(Pose), a candidate pose, or unexplored(Region). Candidates come
%   first, the heaviest first; then the regions, in their order.

target_hypothesis(Shape, Where, Weight) :-
    hypotheses(Shape, Hypotheses),
    member(Where-Weight, Hypotheses).

hypotheses(Shape, Hypotheses) :-
    findall(Os-N, scene_shape_objects(Shape, Os, N), Groups0),
    (   Groups0 == []
    ->  Groups = [[]-1]                 % no scene: the one empty world
    ;   Groups = Groups0
    ),
    foldl(group_share, Groups, []-0, Shares-Elsewhere),
    msort(Shares, Sorted),
    group_pairs_by_key(Sorted, ByObject),
    foldl(add_candidate, ByObject, [], Candidates0),
    findall(unexplored(R)-A, unexplored_region(R, _, A), Regions0),
    pairs_values(Regions0, Areas),
    sum_list(Areas, Area),
    pairs_values(Candidates0, CandidateWeights),
    sum_list(CandidateWeights, Located),
    (   Area > 0,
        Elsewhere > 0
    ->  Total is Located + Elsewhere,
        maplist(region_weight(Elsewhere/Area), Regions0, Regions)
    ;   Total = Located,
        Regions = []
    ),
    Total > 0,
    sort(2, @>=, Candidates0, Candidates1),
    maplist(at_weight, Candidates1, Candidates),
    append(Candidates, Regions, Hypotheses0),
    maplist(normalise(Total), Hypotheses0, Hypotheses).

%   group_share(+Objects-Count, +Shares0-Elsewhere0, -Shares-Elsewhere):
%   each of the Count scenes that hold just Objects of the target's shape
%   gives its weight of 1 to them, shared among them, or, when it holds
%   none, to the floor not yet seen.
group_share(Os-N, Shares0-Elsewhere0, Shares-Elsewhere) :-
    length(Os, K),
    (   K =:= 0
    ->  Shares = Shares0,
        Elsewhere is Elsewhere0 + N
    ;   W is N/K,
        foldl(add_share(W), Os, Shares0, Shares),
        Elsewhere = Elsewhere0
    ).

add_share(W, O, Shares, [O-W|Shares]).

%   add_candidate(+Object-Weights, +Candidates0, -Candidates): the object's
%   weight goes to the candidate pose it is the same pose as, or to a new one.
add_candidate(O-Ws, Candidates0, Candidates) :-
    sum_list(Ws, W),
    object_pose(O, Pose),
    (   select_same(Pose, Candidates0, P-W0, Rest)
    ->  W1 is W0 + W,
        Candidates = [P-W1|Rest]
    ;   Candidates = [Pose-W|Candidates0]
    ).

select_same(Pose, [P-W|Rest], P-W, Rest) :-
    same_pose(P, Pose),
    !.
select_same(Pose, [C|Cs], Found, [C|Rest]) :-
    select_same(Pose, Cs, Found, Rest).

region_weight(Elsewhere/Area, Where-A, Where-W) :-
    W is Elsewhere * A / Area.

at_weight(Pose-W, at(Pose)-W).

normalise(Total, Where-W0, Where-W) :-
    W is float(W0 / Total).

%!  face_unexplained_share(+ObservedFace, -Share) is det.
%
%   Share (0..1) of the scenes in which no object lies under ObservedFace
%   with a face of its colour (observed_face_on/3): where a face seen in
%   part still says that some object not yet known stands there. 1 with
%   no scene.

face_unexplained_share(Seen, Share) :-
    observed_face_centre(Seen, [X, Y, _], _),
    findall(O, ( is_object(O), object_shape(O, Shape), object_pose(O, Pose),
                 Pose = pose([OX, OY, _], _),
                 shape_reach(Shape, Reach),     % a reach in the floor plane
                 (X-OX)**2 + (Y-OY)**2 =< Reach**2,
                 observed_face_on(Seen, Shape, Pose) ),
            Explaining),
    scene_count(N),
    (   N =:= 0
    ->  Share = 1.0
    ;   scenes_without(Explaining, Unexplained),
        Share is float(Unexplained / N)
    ).
