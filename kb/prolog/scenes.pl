:- module(kb_scenes,
          [ is_scene/1,                 % ?Scene
            scene_object/2,             % ?Scene, ?Object
            scene_objects/2,            % +Scene, -Objects
            scene_count/1,              % -Count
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
Candidates that are the same world for that reason are one candidate. When no scene survives, the old scenes are kept
and the face is recorded as unexplained: the belief is never emptied.

After each view, a scene is deleted when a face seen in the view, complete
or not, lies on a face of one of its objects but has another colour, or
when it predicts that the camera must have seen a face completely (a
z-buffer, in Python) and no face of that colour was observed there. The number of scenes is capped; past the cap
the scenes with the most objects (the least economical explanations) are
dropped and the belief is marked as no longer exact. The target is then
located only where the faces seen near it allow no other world
(target_located/2).

A view comes from Python as one call of belief_add_view/3, with its faces
as terms. The belief's options and flags are in kb_belief.
*/

:- use_module(library(semweb/rdf11)).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(pairs), [group_pairs_by_key/2, pairs_keys/2]).
:- use_module(library(ordsets), [ord_intersection/3]).
:- use_module(library(apply), [maplist/2, maplist/3, partition/4, exclude/3, include/3,
                              foldl/4]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(ontology, [kb_new_individual/2, kb_abox_graph/1, kb_message_text/2]).
:- use_module(poses, [point_distance/3]).
:- use_module(shapes, [face_colour/2, shape_reach/2, shapes_within_reach/4]).
:- use_module(objects, [object_create/3, object_shape/2, object_pose/2,
                        object_face_centre/4]).
:- use_module(observations, [observed_face_create/4, observed_face_use/2,
                             observed_face_colour/2, observed_face_centre/3,
                             observed_face_complete/1, face_used_by/2]).
:- use_module(matching, [face_candidate/2, same_pose/2, same_placement/3,
                         shape_contradicted/3]).
:- use_module(callbacks, [shapes_collide/4, objects_in_view/3, predicted_visible_faces/3]).
:- use_module(belief, [belief_option/1, belief_exact/0, belief_mark_inexact/0,
                       belief_mark_unexplained/1, unexplained_face/1,
                       belief_forget_unexplained/0]).

:- dynamic collision_memo/3.            % ObjectA, ObjectB, collide | apart | same

%   The memo of collisions goes with the ABox.
kb_belief:belief_reset_hook :-
    retractall(collision_memo(_, _, _)).

:- rdf_meta
    is_scene(r),
    scene_object(r, r),
    scene_objects(r, -),
    scene_update(r, -),
    target_location(r, -),
    target_located(r, -).

%!  is_scene(?Scene) is nondet.

is_scene(Scene) :-
    rdf(Scene, rdf:type, kbs:'Scene').

%!  scene_object(?Scene, ?Object) is nondet.

scene_object(Scene, Object) :-
    rdf(Scene, kbs:containsObject, Object).

%!  scene_objects(+Scene, -Objects) is det.
%
%   Objects is the sorted list of the objects in Scene.

scene_objects(Scene, Objects) :-
    findall(O, scene_object(Scene, O), Objects0),
    sort(Objects0, Objects).

%!  scene_count(-Count) is det.

scene_count(Count) :-
    aggregate_all(count, is_scene(_), Count).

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
    forall(is_scene(S), scene_delete(S)),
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

update(Face, Candidates, Outcome) :-
    maplist(candidate_object, Candidates, New),
    findall(S-Os, ( is_scene(S), scene_objects(S, Os) ), Existing),
    (   Existing == []
    ->  findall([O]-[O], member(O, New), Results)
    ;   findall(Result,
                ( member(_-Objects, Existing),
                  member(O, New),
                  combine(relation, Objects, O, Result)
                ),
                Results)
    ),
    (   Results == []
    ->  belief_mark_unexplained(Face),
        forget_unused(New),
        Outcome = unexplained
    ;   forall(member(_-Users, Results), forall(member(U, Users), observed_face_use(Face, U))),
        pairs_keys_sorted(Results, Scenes),
        forall(member(S-_, Existing), scene_delete(S)),
        maplist(scene_assert, Scenes),
        cap,
        forget_unused(New),
        scene_count(N),
        Outcome = updated(N)
    ).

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

pairs_keys_sorted(Results, Scenes) :-
    findall(Os, member(Os-_, Results), Scenes0),
    sort(Scenes0, Scenes).

scene_assert(Objects) :-
    kb_abox_graph(G),
    kb_new_individual(kbs:'Scene', S),
    forall(member(O, Objects), rdf_assert(S, kbs:containsObject, O, G)).

scene_delete(Scene) :-
    rdf_retractall(Scene, _, _).

%   Remove candidate objects that no scene took in.
forget_unused(Objects) :-
    forall(( member(O, Objects), \+ scene_object(_, O) ),
           object_forget(O)).

object_forget(Object) :-
    (   rdf(Object, kbs:hasPose, Pose)
    ->  rdf_retractall(Pose, _, _)
    ;   true
    ),
    rdf_retractall(Object, _, _),
    rdf_retractall(_, kbs:usedBy, Object),
    retractall(collision_memo(Object, _, _)),
    retractall(collision_memo(_, Object, _)).

%   Past max_scenes, keep the scenes with the fewest objects.
cap :-
    belief_option(max_scenes(Max)),
    scene_count(N),
    (   N =< Max
    ->  true
    ;   findall(K-S, ( is_scene(S), aggregate_all(count, scene_object(S, _), K) ), Pairs),
        msort(Pairs, Sorted),
        length(Keep, Max),
        append(Keep, Drop, Sorted),
        forall(member(_-S, Drop), scene_delete(S)),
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
            ( setof(O1, S1^scene_object(S1, O1), All), member(O, All),
              object_shape(O, Shape), object_pose(O, Pose) ),
            Objects),
    include(within_view_range(Camera), Objects, Near),
    objects_in_view(Camera, Near, InView0),
    sort(InView0, InView),
    %   Scenes that agree on the objects in view predict the same faces.
    findall(Key-S, ( is_scene(S), scene_objects(S, Os), ord_intersection(Os, InView, Key) ),
            Keyed),
    keysort(Keyed, Sorted),
    group_pairs_by_key(Sorted, Groups),
    findall(S, ( member(Key-Members, Groups),
                 Key \== [],
                 group_contradicted(Camera, Key, Objects, Observed),
                 member(S, Members) ),
            Doomed),
    length(Keyed, N),
    length(Doomed, Pruned0),
    (   Pruned0 < N
    ->  maplist(scene_delete, Doomed),
        Pruned = Pruned0
    ;   Pruned = 0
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
    is_scene(First),
    !,
    scene_object(First, O),
    object_shape(O, Shape),
    object_pose(O, Pose),
    forall(is_scene(S),
           ( scene_object(S, Other), object_shape(Other, Shape),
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
    setof(O, S^scene_object(S, O), Objects),
    member(O, Objects),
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
