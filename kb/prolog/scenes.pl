:- module(kb_scenes,
          [ is_scene/1,                 % ?Scene
            scene_object/2,             % ?Scene, ?Object
            scene_objects/2,            % +Scene, -Objects
            scene_count/1,              % -Count
            factor_ways_max/1,          % -Count
            belief_factor/1,            % ?Factor
            factor_alternative/2,       % ?Factor, ?Alternative
            factor_alternatives/2,      % +Factor, -Alternatives
            factor_assert/1,            % +Alternatives
            belief_object/1,            % ?Object
            certain_object/1,           % ?Object
            objects_share_a_scene/2,    % +ObjectA, +ObjectB
            scenes_without/2,           % +Objects, -Count
            scene_shape_objects/3,      % +Shape, -Objects, -Count
            belief_add_view/3,          % +Faces, +CameraPose, -Update
            scene_update/2,             % +ObservedFace, -Outcome
            scene_prune_view/3,         % +CameraPose, +ObservedFaces, -Pruned
            belief_replay/2,            % +ObservedFaces, -Unexplained
            target_location/2,          % +TargetShape, -Pose
            target_located/2            % +TargetShape, -Pose
          ]).

/** <module> Candidate scenes: the belief state (Algorithm 1 of the paper)

A Scene is one world consistent with every observation so far: a set of
ObjectInScene individuals, which scenes share. Each complete observed face
updates the scenes: every existing scene is combined with every candidate
for the face; a candidate that collides with nothing in the scene extends
it, one that coincides with an object of the same shape at about the same
pose, or that pose turned by a symmetry of the shape, merges with it (the
face is then used by that object), and any other collision drops the pair.
Candidates that are the same world for that reason are one candidate. When
no scene survives, the old scenes are kept and the face is recorded as
unexplained: the belief is never emptied. The unexplained face is kept as
evidence that weighs less each later view that sees its place consistently
(unexplained_face_weight/2).

After each view, a scene is deleted when a face seen in the view, complete
or not, lies on a face of one of its objects but has another colour, or
when it predicts that the camera must have seen a face completely (a
z-buffer, in Python) and no face of that colour was observed there.

The scenes are kept factored. Ambiguities in parts of the world that do
not touch (no object of one collides with or is an object of the other)
are independent, and their cross product is not written out: the belief
is a set of factors (kbs:BeliefFactor), each with the ways its part of
the world may be (kbs:PartialScene, a set of objects), and a scene is one
way of each factor. A face combines only the factors it touches; a view
prunes the ways of the factors it sees, and combines factors only when
what it saw ties them. After each change a factor is split again into the
independent parts its ways are a product of (independent_parts/2). So
is_scene/1 enumerates scene(Parts) terms, and scene_count/1 is the
product of the factors' sizes.

The number of ways of one factor is capped; past the cap the ways with
the most objects (the least economical explanations) are dropped and the
belief is marked as no longer exact. The target is then located only
where the faces seen near it allow no other world (target_located/2).

A view comes from Python as one call of belief_add_view/3, with its faces
as terms. The belief's options and flags are in kb_belief.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2, memberchk/2, append/3, nth1/3, numlist/3,
                                clumped/2]).
:- use_module(library(pairs), [pairs_keys/2, pairs_values/2, map_list_to_pairs/3,
                             group_pairs_by_key/2]).
:- use_module(library(ordsets), [ord_intersection/3, ord_subtract/3, ord_union/2, ord_union/3,
                               ord_memberchk/2, ord_disjoint/2]).
:- use_module(library(apply), [maplist/2, maplist/3, partition/4, exclude/3,
                              include/3, foldl/4]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(ontology, [kb_new_individual/2, kb_abox_graph/1, kb_message_text/2]).
:- use_module(poses, [point_distance/3]).
:- use_module(shapes, [face_colour/2, shape_reach/2, shapes_within_reach/4]).
:- use_module(objects, [object_create/3, object_shape/2, object_pose/2,
                        object_delete/1, object_face_centre/4]).
:- use_module(observations, [observed_face_create/4, observed_face_use/2,
                             observed_face_colour/2, observed_face_centre/3,
                             observed_face_size/3, observed_face_covers/3,
                             observed_faces_near/3, observed_face_complete/1,
                             face_used_by/2]).
:- use_module(matching, [face_candidate/2, same_pose/2, same_placement/3,
                         shape_contradicted/3]).
:- use_module(callbacks, [shapes_collide/4, objects_in_view/3, predicted_visible_faces/3]).
:- use_module(belief, [belief_option/1, belief_exact/0, belief_mark_inexact/0,
                       belief_mark_unexplained/1, unexplained_face/1,
                       belief_seen_consistently/1, belief_forget_unexplained/0]).

:- dynamic collision_memo/3.            % ObjectA, ObjectB, collide | apart | same
:- dynamic extent_term/4.               % Factor, X, Y, Reach: a disc round its objects

%   The memos of collisions and of factors' extents go with the ABox.
kb_belief:belief_reset_hook :-
    forget_memos.
kb_ontology:abox_reset_hook :-
    forget_memos.

forget_memos :-
    retractall(collision_memo(_, _, _)),
    retractall(extent_term(_, _, _, _)).

:- rdf_meta
    scene_object(?, r),
    belief_object(r),
    certain_object(r),
    objects_share_a_scene(r, r),
    scene_update(r, -),
    target_location(r, -),
    target_located(r, -).

%!  belief_factor(?Factor) is nondet.
%
%   Factor is a part of the belief: the factors in their standard order.

belief_factor(Factor) :-
    factors(Factors),
    member(Factor, Factors).

factors(Factors) :-
    findall(F, rdf(F, rdf:type, kbs:'BeliefFactor'), Factors0),
    sort(Factors0, Factors).

%!  factor_alternative(?Factor, ?Alternative) is nondet.
%
%   Alternative (a kbs:PartialScene) is one way Factor may be.

factor_alternative(Factor, Alternative) :-
    rdf(Factor, kbs:hasAlternative, Alternative).

%!  factor_alternatives(+Factor, -Alternatives) is det.
%
%   Alternatives are the object lists (each sorted) of the ways Factor
%   may be, sorted.

factor_alternatives(Factor, Alternatives) :-
    findall(Os, ( factor_alternative(Factor, A), partial_objects(A, Os) ), Alternatives0),
    sort(Alternatives0, Alternatives).

partial_objects(Alternative, Objects) :-
    findall(O, rdf(Alternative, kbs:containsObject, O), Objects0),
    sort(Objects0, Objects).

%!  is_scene(?Scene) is nondet.
%
%   Scene is one world the belief holds: scene(Parts), one alternative of
%   each factor, the factors in their standard order. There is no scene
%   while no face has been explained.

is_scene(scene(Parts)) :-
    factors(Factors),
    Factors \== [],
    maplist(factor_alternative, Factors, Parts).

%!  scene_object(?Scene, ?Object) is nondet.
%
%   Scene holds Object. With Scene unbound every scene is enumerated:
%   belief_object/1 asks whether some scene holds an object.

scene_object(Scene, Object) :-
    (   var(Scene)
    ->  is_scene(Scene)
    ;   true
    ),
    Scene = scene(Parts),
    member(Part, Parts),
    rdf(Part, kbs:containsObject, Object).

%!  scene_objects(+Scene, -Objects) is det.
%
%   Objects is the sorted list of the objects in Scene.

scene_objects(scene(Parts), Objects) :-
    findall(O, ( member(P, Parts), rdf(P, kbs:containsObject, O) ), Objects0),
    sort(Objects0, Objects).

%!  scene_count(-Count) is det.
%
%   Count is the number of scenes: the product of the factors' numbers
%   of alternatives, 0 while there is no factor.

scene_count(Count) :-
    factors(Factors),
    (   Factors == []
    ->  Count = 0
    ;   foldl(times_alternatives, Factors, 1, Count)
    ).

times_alternatives(Factor, N0, N) :-
    aggregate_all(count, factor_alternative(Factor, _), K),
    N is N0*K.

%!  factor_ways_max(-Count) is det.
%
%   Count is the number of ways of the largest factor (what the cap on
%   scenes bounds), 0 while there is no factor.

factor_ways_max(Count) :-
    (   aggregate_all(max(K), ( belief_factor(F), aggregate_all(count, factor_alternative(F, _), K) ),
                      Max)
    ->  Count = Max
    ;   Count = 0
    ).

%!  belief_object(?Object) is nondet.
%
%   Some scene holds Object.

belief_object(Object) :-
    (   var(Object)
    ->  rdf(Object, rdf:type, kbs:'ObjectInScene')
    ;   true
    ),
    once(rdf(_, kbs:containsObject, Object)).

%!  certain_object(?Object) is nondet.
%
%   Every scene holds Object.

certain_object(Object) :-
    belief_object(Object),
    object_factor(Object, Factor),
    forall(factor_alternative(Factor, A), rdf(A, kbs:containsObject, Object)).

object_factor(Object, Factor) :-
    once(( rdf(A, kbs:containsObject, Object), factor_alternative(Factor, A) )).

%!  objects_share_a_scene(+A, +B) is semidet.
%
%   Some scene holds both A and B.

objects_share_a_scene(A, B) :-
    object_factor(A, FA),
    object_factor(B, FB),
    (   FA \== FB
    ->  true
    ;   factor_alternative(FA, P),
        rdf(P, kbs:containsObject, A),
        rdf(P, kbs:containsObject, B)
    ->  true
    ).

%!  scenes_without(+Objects, -Count) is det.
%
%   Count scenes hold none of Objects.

scenes_without(Objects, Count) :-
    factors(Factors),
    (   Factors == []
    ->  Count = 0
    ;   foldl(times_alternatives_without(Objects), Factors, 1, Count)
    ).

times_alternatives_without(Objects, Factor, N0, N) :-
    aggregate_all(count,
                  ( factor_alternative(Factor, A),
                    \+ ( member(O, Objects), rdf(A, kbs:containsObject, O) ) ),
                  K),
    N is N0*K.

%!  scene_shape_objects(+Shape, -Objects, -Count) is nondet.
%
%   Count scenes hold exactly Objects (sorted) of Shape: each such set
%   once. Only the factors that may hold Shape are enumerated; the others
%   multiply Count.

scene_shape_objects(Shape, Objects, Count) :-
    factors(Factors),
    Factors \== [],
    partition(may_hold(Shape), Factors, Holding, Others),
    foldl(times_alternatives, Others, 1, Rest),
    foldl(shape_projection(Shape), Holding, []-1, Objects0-Count0),
    msort(Objects0, Objects),
    Count is Count0*Rest.

may_hold(Shape, Factor) :-
    factor_alternative(Factor, A),
    rdf(A, kbs:containsObject, O),
    object_shape(O, Shape),
    !.

%   Choose the objects of Shape in one alternative of Factor, with the
%   number of alternatives that hold just them.
shape_projection(Shape, Factor, Os0-N0, Os-N) :-
    findall(P,
            ( factor_alternative(Factor, A),
              findall(O, ( rdf(A, kbs:containsObject, O), object_shape(O, Shape) ), P0),
              sort(P0, P) ),
            Ps0),
    msort(Ps0, Ps),
    clumped(Ps, Counted),
    member(P-K, Counted),
    append(Os0, P, Os),
    N is N0*K.

%!  belief_add_view(+Faces, +CameraPose, -Update) is det.
%
%   Add the faces seen in one view and update the scenes: assert each
%   face, update the scenes with each complete one (Algorithm 1), then
%   prune the scenes by what the camera at CameraPose saw and did not see.
%   Faces is a list of face(Colour, Corners, Options), as
%   observed_face_create/4 takes them. Update is
%   view(Asserted, Refused, Unexplained, Pruned, Count): the observed face
%   individuals asserted, in order; the messages of the faces refused
%   (such as an unknown colour); how many complete faces no scene could
%   take in; the scenes pruned; and the scenes left.

belief_add_view(Faces, Camera, view(Asserted, Refused, Unexplained, Pruned, Count)) :-
    must_be(list, Faces),
    add_faces(Faces, Added, Refused),
    pairs_keys(Added, Asserted),
    aggregate_all(count, member(_-unexplained, Added), Unexplained),
    seen_consistently(Added),
    (   is_scene(_)
    ->  scene_prune_view(Camera, Asserted, Pruned)
    ;   Pruned = 0
    ),
    scene_count(Count).

%   add_faces(+Faces, -Added, -Refused): Added are Face-Outcome pairs, in order.
add_faces([], [], []).
add_faces([face(Colour, Corners, Options)|Faces], Added, Refused) :-
    catch(observed_face_create(Colour, Corners, Options, Face), error(Formal, Context), true),
    (   var(Formal)
    ->  scene_update(Face, Outcome),
        Added = [Face-Outcome|Added1],
        Refused = Refused1
    ;   kb_message_text(error(Formal, Context), Message),
        Added = Added1,
        Refused = [Message|Refused1]
    ),
    add_faces(Faces, Added1, Refused1).

%   seen_consistently(+Added): each face unexplained before this view
%   whose centre a complete face of the view lies over, a face the scenes
%   took in, had its place seen consistently once more.
seen_consistently(Added) :-
    pairs_keys(Added, Faces),
    belief_option(contradiction_tolerance(Tolerance)),
    findall(U, ( member(G-updated(_), Added),
                 covered_unexplained(G, Tolerance, U),
                 \+ memberchk(U, Faces) ),
            Us0),
    sort(Us0, Us),
    maplist(belief_seen_consistently, Us).

covered_unexplained(Face, Tolerance, Unexplained) :-
    observed_face_centre(Face, Centre, _),
    observed_face_size(Face, W, H),
    Radius is sqrt(W*W + H*H)/2 + Tolerance,
    observed_faces_near(Centre, Radius, Near),
    member(Unexplained, Near),
    unexplained_face(Unexplained),
    observed_face_centre(Unexplained, Point, _),
    observed_face_covers(Face, Point, Tolerance).

%!  belief_replay(+ObservedFaces, -Unexplained) is det.
%
%   Rebuild the scenes from scratch: forget every scene and object, then
%   update with ObservedFaces in the order given (the best supported
%   first). Unexplained is how many of them no scene could take in. Only
%   faces updated the scenes, not views: visibility pruning is not
%   replayed, so the rebuilt belief may hold more scenes than before.
%   This is how a belief wedged by one false face recovers: a face seen
%   complete many times goes before the one that contradicted it.

belief_replay(Faces, Unexplained) :-
    must_be(list, Faces),
    forall(belief_factor(F), factor_delete(F)),
    findall(O, rdf(O, rdf:type, kbs:'ObjectInScene'), Objects),
    maplist(object_forget, Objects),
    belief_forget_unexplained,
    forall(member(F, Faces), scene_update(F, _)),
    aggregate_all(count, ( member(F, Faces), unexplained_face(F) ), Unexplained).

%!  scene_update(+ObservedFace, -Outcome) is det.
%
%   Update the scenes with one observed face. Outcome is updated(Count),
%   unexplained (no scene could take the face in, or no shape matches
%   it), or ignored(incomplete).

scene_update(Face, Outcome) :-
    must_be(atom, Face),
    (   \+ observed_face_complete(Face)
    ->  Outcome = ignored(incomplete)
    ;   findall(C, face_candidate(Face, C), Candidates0),
        sort(Candidates0, Candidates1),
        distinct_candidates(Candidates1, Candidates),
        (   Candidates == []
        ->  belief_mark_unexplained(Face),
            Outcome = unexplained
        ;   update(Face, Candidates, Outcome)
        )
    ).

%   Of candidates that are the same world (a symmetric shape turned by one
%   of its symmetries), keep the first.
distinct_candidates([], []).
distinct_candidates([C|Cs], [C|Distinct]) :-
    C = candidate(Shape, _, Pose, _),
    exclude(same_world(Shape, Pose), Cs, Rest),
    distinct_candidates(Rest, Distinct).

same_world(Shape, Pose, candidate(Shape, _, Other, _)) :-
    same_placement(Shape, Pose, Other).

%   update(+Face, +Candidates, -Outcome): only the factors that hold an
%   object some candidate collides with or is are combined with the
%   candidates; the others stand as they are.
update(Face, Candidates, Outcome) :-
    maplist(candidate_object, Candidates, New),
    factors(Factors),
    include(touched_by(New), Factors, Touched),
    foldl(product_with, Touched, [[]], Merged),
    findall(Result,
            ( member(Objects, Merged),
              member(O, New),
              combine(relation, Objects, O, Result)
            ),
            Results),
    (   Results == []
    ->  belief_mark_unexplained(Face),
        forget_unused(New),
        Outcome = unexplained
    ;   forall(member(_-Users, Results), forall(member(U, Users), observed_face_use(Face, U))),
        pairs_keys_sorted(Results, Alternatives),
        maplist(factor_delete, Touched),
        factors_assert(Alternatives),
        forget_unused(New),
        scene_count(N),
        Outcome = updated(N)
    ).

touched_by(New, Factor) :-
    factor_extent(Factor, X, Y, Reach),
    member(C, New),
    object_shape(C, Shape),
    object_pose(C, pose([CX, CY|_], _)),
    shape_reach(Shape, R),
    (CX-X)**2 + (CY-Y)**2 =< (Reach+R+1.0e-6)**2,
    !,
    factor_objects(Factor, Objects),
    member(O, Objects),
    member(C1, New),
    relation(O, C1, Relation),
    Relation \== apart,
    !.

%   factor_extent(+Factor, -X, -Y, -Reach): every object of Factor, with its
%   reach, lies within Reach of (X, Y). A candidate farther than its own
%   reach beyond that is apart from all of them (shapes_within_reach/4),
%   so the factor's objects need not be walked.
factor_extent(Factor, X, Y, Reach) :-
    (   extent_term(Factor, X0, Y0, Reach0)
    ->  true
    ;   factor_objects(Factor, Objects),
        objects_extent(Objects, X0, Y0, Reach0),
        assertz(extent_term(Factor, X0, Y0, Reach0))
    ),
    X = X0, Y = Y0, Reach = Reach0.

objects_extent([], 0.0, 0.0, -1.0) :- !.
objects_extent(Objects, X, Y, Reach) :-
    findall(OX-OY-R,
            ( member(O, Objects),
              object_shape(O, Shape),
              object_pose(O, pose([OX, OY|_], _)),
              shape_reach(Shape, R)
            ),
            Discs),
    length(Discs, N),
    aggregate_all(sum(OX), member(OX-_-_, Discs), SX),
    aggregate_all(sum(OY), member(_-OY-_, Discs), SY),
    X is SX / N,
    Y is SY / N,
    aggregate_all(max(D), ( member(OX-OY-R, Discs), D is sqrt((OX-X)**2 + (OY-Y)**2) + R ),
                  Reach).

factor_objects(Factor, Objects) :-
    findall(O, ( factor_alternative(Factor, A), rdf(A, kbs:containsObject, O) ), Objects0),
    sort(Objects0, Objects).

%   The ways of the factors combined so far, combined with Factor's.
product_with(Factor, Products0, Products) :-
    factor_alternatives(Factor, Alternatives),
    findall(P, ( member(P0, Products0), member(A, Alternatives), ord_union(P0, A, P) ),
            Products).

candidate_object(candidate(Shape, _, Pose, _), Object) :-
    object_create(Shape, Pose, Object).

%   combine(:Relation, +SceneObjects, +Candidate, -NewObjects-Users): the
%   candidate extends the scene (apart from all), merges with the one object
%   it is the same as, or (any other collision) fails. call(Relation, Object,
%   Candidate, R) tells how two objects stand.
combine(Relation, Objects, Candidate, Result) :-
    partition(apart_from(Relation, Candidate), Objects, _, Touching),
    (   Touching == []
    ->  sort([Candidate|Objects], NewObjects),
        Result = NewObjects-[Candidate]
    ;   Touching = [Same],
        call(Relation, Same, Candidate, same)
    ->  Result = Objects-[Same]
    ;   fail
    ).

apart_from(Relation, Candidate, Object) :-
    call(Relation, Object, Candidate, apart).

%   relation(+Existing, +Candidate, ?Relation): of two objects, memoised.
relation(A, B, Relation) :-
    (   collision_memo(A, B, R0)
    ->  true
    ;   object_shape(A, SA), object_pose(A, PA),
        object_shape(B, SB), object_pose(B, PB),
        placed_relation(o(SA, PA), o(SB, PB), R0),
        assertz(collision_memo(A, B, R0))
    ),
    Relation = R0.

%   placed_relation(+ShapeAtPose, +ShapeAtPose, ?Relation): apart, same or collide.
placed_relation(o(SA, PA), o(SB, PB), Relation) :-
    (   SA == SB, same_placement(SA, PA, PB)
    ->  Relation = same
    ;   \+ shapes_within_reach(SA, PA, SB, PB)
    ->  Relation = apart
    ;   shapes_collide(SA, PA, SB, PB)
    ->  Relation = collide
    ;   Relation = apart
    ).

pairs_keys_sorted(Results, Alternatives) :-
    findall(Os, member(Os-_, Results), Alternatives0),
    sort(Alternatives0, Alternatives).

%!  factors_assert(+Alternatives) is det.
%
%   Assert the ways a part of the world may be (object lists, sorted) as
%   the fewest factors whose product they are (independent_parts/2),
%   each capped.

factors_assert(Alternatives) :-
    independent_parts(Alternatives, Parts),
    maplist(cap, Parts, Capped),
    maplist(factor_assert, Capped).

%!  factor_assert(+Alternatives) is det.
%
%   Assert one factor whose ways are Alternatives, lists of objects.

factor_assert(Alternatives) :-
    kb_abox_graph(G),
    kb_new_individual(kbs:'BeliefFactor', F),
    forall(member(Os, Alternatives),
           ( kb_new_individual(kbs:'PartialScene', A),
             rdf_assert(F, kbs:hasAlternative, A, G),
             forall(member(O, Os), rdf_assert(A, kbs:containsObject, O, G)) )).

factor_delete(Factor) :-
    forall(factor_alternative(Factor, A), rdf_retractall(A, _, _)),
    rdf_retractall(Factor, _, _),
    retractall(extent_term(Factor, _, _, _)).

%   independent_parts(+Alternatives, -Parts): Parts are lists of ways whose
%   product is Alternatives. Each object every way holds is a part of its
%   own. Two objects no way holds together must be in one part; a group of
%   objects so joined whose ways combine freely with the rest's is a part,
%   and the groups that are not make one part together.
independent_parts(Alternatives, Parts) :-
    Alternatives = [First|_],
    foldl(ord_intersection, Alternatives, First, Certain),
    maplist(certain_part, Certain, CertainParts),
    maplist(without(Certain), Alternatives, Uncertain0),
    sort(Uncertain0, Uncertain),
    exclusive_groups(Uncertain, Groups),
    split(Groups, Uncertain, Parts1),
    append(CertainParts, Parts1, Parts).

certain_part(Object, [[Object]]).

without(Objects, Way, Rest) :-
    ord_subtract(Way, Objects, Rest).

within(Objects, Way, Own) :-
    ord_intersection(Way, Objects, Own).

times_length(List, N0, N) :-
    length(List, L),
    N is N0*L.

%   exclusive_groups(+Alternatives, -Groups): the objects of Alternatives
%   in connected groups, two being joined when no way holds both.
exclusive_groups(Alternatives, Groups) :-
    findall(O-I, ( nth1(I, Alternatives, Way), member(O, Way) ), Pairs),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Holding),
    groups(Holding, Groups).

groups([], []).
groups([Held|Helds], [Group|Groups]) :-
    reach_group([Held], Helds, [], Group0, Rest),
    sort(Group0, Group),
    groups(Rest, Groups).

reach_group([], Rest, Group, Group, Rest).
reach_group([O-Ways|Queue], Helds, Group0, Group, Rest) :-
    partition(held_apart(Ways), Helds, Joined, Others),
    append(Queue, Joined, Queue1),
    reach_group(Queue1, Others, [O|Group0], Group, Rest).

held_apart(Ways, _-Others) :-
    ord_disjoint(Ways, Others).

split([], Alternatives, Parts) :-
    (   Alternatives == [[]]
    ->  Parts = []
    ;   Parts = [Alternatives]
    ).
split([Group|Groups], Alternatives, Parts) :-
    maplist(within(Group), Alternatives, Own0),
    sort(Own0, Own),
    maplist(without(Group), Alternatives, Rest0),
    sort(Rest0, Rest),
    length(Alternatives, N),
    length(Own, NOwn),
    length(Rest, NRest),
    (   N =:= NOwn*NRest
    ->  Parts = [Own|Parts1],
        split(Groups, Rest, Parts1)
    ;   split(Groups, Alternatives, Parts)
    ).

%   Remove candidate objects that no scene took in.
forget_unused(Objects) :-
    forall(( member(O, Objects), \+ belief_object(O) ),
           object_forget(O)).

object_forget(Object) :-
    object_delete(Object),
    rdf_retractall(_, kbs:usedBy, Object),
    retractall(collision_memo(Object, _, _)),
    retractall(collision_memo(_, Object, _)).

%   cap(+Alternatives0, -Alternatives): past max_scenes ways, keep those
%   with the fewest objects.
cap(Alternatives0, Alternatives) :-
    belief_option(max_scenes(Max)),
    length(Alternatives0, N),
    (   N =< Max
    ->  Alternatives = Alternatives0
    ;   map_list_to_pairs(length, Alternatives0, Pairs),
        msort(Pairs, Sorted),
        length(Keep, Max),
        append(Keep, _, Sorted),
        pairs_values(Keep, Alternatives1),
        sort(Alternatives1, Alternatives),
        belief_mark_inexact
    ).

%!  scene_prune_view(+CameraPose, +ObservedFaces, -Pruned) is det.
%
%   Delete each scene with an object that one of ObservedFaces (those of
%   this view, complete or not) contradicts, or that predicts a face the
%   camera at CameraPose must have seen completely, where none of
%   ObservedFaces of that colour was seen. Pruned is how many went.
%   If every scene would go, none is deleted.

scene_prune_view(Camera, Observed, Pruned) :-
    must_be(list, Observed),
    findall(o(O, Shape, Pose),
            ( belief_object(O), object_shape(O, Shape), object_pose(O, Pose) ),
            Objects),
    include(within_view_range(Camera), Objects, Near),
    objects_in_view(Camera, Near, InView0),
    sort(InView0, InView),
    %   Scenes that agree on the objects in view predict the same faces: a
    %   factor counts by the objects in view of each of its ways, and only
    %   the factors whose ways differ there are combined.
    factors(Factors),
    findall(F-Keys, ( member(F, Factors), factor_keys(F, InView, Keys) ), Keyed),
    partition(varying, Keyed, Varying, Fixed),
    findall(K, member(_-[K], Fixed), FixedKeys),
    ord_union(FixedKeys, Context),
    pairs_values(Varying, Choices),
    findall(Choice,
            ( maplist(member, Choice, Choices),
              ord_union([Context|Choice], Key),
              \+ ( Key \== [], group_contradicted(Camera, Key, Objects, Observed) ) ),
            Kept),
    (   Kept == []
    ->  Pruned = 0
    ;   pairs_values(Varying, VaryingKeys),
        foldl(times_length, VaryingKeys, 1, All),
        length(Kept, All)
    ->  Pruned = 0
    ;   scene_count(Before),
        pairs_keys(Varying, VaryingFactors),
        keep_choices(VaryingFactors, InView, Kept),
        scene_count(After),
        Pruned is Before - After
    ).

varying(_-[_, _|_]).

%   factor_keys(+Factor, +InView, -Keys): the distinct sets of objects in
%   view that the ways of Factor hold.
factor_keys(Factor, InView, Keys) :-
    findall(K, ( factor_alternative(Factor, A), partial_objects(A, Os),
                 ord_intersection(Os, InView, K) ),
            Keys0),
    sort(Keys0, Keys).

%   keep_choices(+Factors, +InView, +Kept): keep the ways of Factors whose
%   objects in view are one of the choices Kept. Where the choices kept are
%   a product, each factor keeps its own; else the factors become one.
keep_choices(Factors, InView, Kept) :-
    length(Factors, N),
    numlist(1, N, Is),
    maplist(kept_keys(Kept), Is, Owns),
    foldl(times_length, Owns, 1, Product),
    length(Kept, NKept),
    (   NKept =:= Product
    ->  maplist(keep_ways(InView), Factors, Owns)
    ;   foldl(product_with, Factors, [[]], Merged),
        include(kept_way(InView, Kept), Merged, Alternatives),
        maplist(factor_delete, Factors),
        factors_assert(Alternatives)
    ).

%   The keys the I-th factor has in the choices Kept.
kept_keys(Kept, I, Keys) :-
    findall(K, ( member(C, Kept), nth1(I, C, K) ), Keys0),
    sort(Keys0, Keys).

kept_way(InView, Kept, Objects) :-
    ord_intersection(Objects, InView, Key),
    memberchk_choice(Key, Kept).

%   Some choice of Kept is Key, once its parts are joined.
memberchk_choice(Key, Kept) :-
    member(Choice, Kept),
    ord_union(Choice, Key),
    !.

way_keeps(InView, Keys, Objects) :-
    ord_intersection(Objects, InView, Key),
    ord_memberchk(Key, Keys).

%   keep_ways(+InView, +Factor, +Keys): only the ways of Factor whose
%   objects in view are one of Keys stay; the factor is then asserted anew
%   as the factors its ways now make.
keep_ways(InView, Factor, Keys) :-
    factor_alternatives(Factor, Alternatives0),
    include(way_keeps(InView, Keys), Alternatives0, Alternatives),
    (   Alternatives == Alternatives0
    ->  true
    ;   factor_delete(Factor),
        factors_assert(Alternatives)
    ).

%   The object may be in view: it is not so far from the camera, in the floor
%   plane, that its bounding sphere (within its reach and a metre of height of
%   its origin) lies beyond the camera's range.
within_view_range(pose([CX, CY|_], _), o(_, Shape, pose([X, Y|_], _))) :-
    belief_option(view_range(Range)),
    shape_reach(Shape, Reach),
    (X-CX)**2 + (Y-CY)**2 =< (Range + 2*Reach + 1.0)**2.

group_contradicted(_Camera, Key, Objects, Observed) :-
    member(O, Key),
    memberchk(o(O, Shape, Pose), Objects),
    shape_contradicted(Shape, Pose, Observed),
    !.
group_contradicted(Camera, Key, Objects, Observed) :-
    findall(o(O, Shape, Pose), ( member(O, Key), memberchk(o(O, Shape, Pose), Objects) ), Posed),
    predicted_visible_faces(Camera, Posed, Predicted),
    member([O, F], Predicted),
    \+ face_seen(O, F, Observed),
    !.

face_seen(Object, Face, Observed) :-
    object_face_centre(Object, Face, Centre, _),
    face_colour(Face, Colour),
    member(Seen, Observed),
    observed_face_colour(Seen, Colour),
    observed_face_centre(Seen, SeenCentre, _),
    point_distance(Centre, SeenCentre, D),
    belief_option(seen_face_distance(Near)),
    D =< Near,
    !.

%!  target_location(+TargetShape, -Pose) is semidet.
%
%   Every scene holds an object of TargetShape at about Pose: the target
%   is located.

target_location(Shape, Pose) :-
    belief_factor(Factor),
    once(factor_alternative(Factor, First)),
    rdf(First, kbs:containsObject, O),
    object_shape(O, Shape),
    object_pose(O, Pose),
    forall(factor_alternative(Factor, A),
           ( rdf(A, kbs:containsObject, Other), object_shape(Other, Shape),
             object_pose(Other, P), same_pose(P, Pose) )),
    !.

%!  target_located(+TargetShape, -Pose) is semidet.
%
%   The target is located at Pose: every scene holds it there
%   (target_location/2), and either no scene was dropped by the cap or the
%   faces explained near Pose, on their own, allow no world without it
%   there (told_apart_near/2). Without one of the two, the scenes kept
%   agreeing proves nothing of those the cap dropped.

target_located(Shape, Pose) :-
    target_location(Shape, Pose),
    (   belief_exact
    ->  true
    ;   told_apart_near(Shape, Pose)
    ).

%!  told_apart_near(+Shape, +Pose) is semidet.
%
%   Every world that the complete faces explained near Pose allow puts
%   Shape at Pose. The faces are those the objects within reach of Shape
%   at Pose explain; each is matched anew against the library, with the
%   evidence of now, and the worlds are its candidates combined as
%   Algorithm 1 combines them (apart, the same, or a collision that drops
%   the pair). Faces farther off, and visibility, only rule worlds out, so
%   a scene the cap dropped holds Shape at Pose too. Fails, to be safe, past
%   max_scenes worlds.

told_apart_near(Shape, Pose) :-
    findall(F, near_face(Shape, Pose, F), Faces0),
    sort(Faces0, Faces),
    belief_option(max_scenes(Max)),
    foldl(local_update(Max), Faces, [[]], Worlds),
    Worlds \== [],
    forall(member(World, Worlds),
           ( member(o(Shape, P), World), same_placement(Shape, P, Pose) )).

near_face(Shape, Pose, Face) :-
    belief_object(O),
    object_shape(O, Other), object_pose(O, P),
    shapes_within_reach(Other, P, Shape, Pose),
    face_used_by(Face, O),
    observed_face_complete(Face).

local_update(Max, Face, Worlds0, Worlds) :-
    findall(C, face_candidate(Face, C), Candidates0),
    sort(Candidates0, Candidates1),
    distinct_candidates(Candidates1, Candidates),
    findall(World,
            ( member(World0, Worlds0),
              member(candidate(S, _, P, _), Candidates),
              combine(placed_relation, World0, o(S, P), World-_) ),
            Worlds1),
    sort(Worlds1, Worlds),
    length(Worlds, N),
    N =< Max.
