:- module(kb_belief,
          [ belief_configure/1,         % +Options
            belief_option/1,            % ?Option
            belief_reset/0,
            belief_exact/0,
            belief_mark_inexact/0,
            unexplained_face/1,         % ?ObservedFace
            unexplained_face_weight/2,  % ?ObservedFace, -Weight
            belief_mark_unexplained/1,  % +ObservedFace
            belief_seen_consistently/1, % +ObservedFace
            belief_forget_unexplained/0
          ]).

/** <module> The belief's options, flags and reset

The options of the belief (its tolerances, the AoI and the cap on the
number of scenes), the two flags it keeps beside the scenes (whether a
scene was ever dropped by the cap, and which complete faces no scene could
take in, each with how often its place was seen consistently since: two
triples of the ABox), and the reset that forgets them. The modules that match faces
and update the scenes read their options here, and add what they memoise
to the reset with the hook belief_reset_hook/0.

The tolerances' defaults are the table in `kbsearch.tolerances`; a test
holds the two to the same values.
*/

:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2]).

:- use_module(library(semweb/rdf11)).
:- use_module(ontology, [kb_abox_graph/1]).

:- rdf_meta
    unexplained_face(r),
    unexplained_face_weight(r, -),
    belief_mark_unexplained(r),
    belief_seen_consistently(r).

:- dynamic option_value/2.
:- dynamic inexact/0.

%!  belief_reset_hook is nondet.
%
%   Multifile: each clause forgets one memo that goes with the ABox.

:- multifile belief_reset_hook/0.

%   Defaults; belief_configure/1 changes them.
default(size_tolerance, 0.05).          % m, observed against shape face sides
default(residual_tolerance, 0.04).      % m, RMS of the corner fit
default(upright_tolerance, 0.2).        % rad, tilt of the fitted object
default(floor_tolerance, 0.08).         % m, height of the fitted object frame
default(free_space_limit, 0.25).        % share of a candidate the map saw free
default(same_position, 0.12).           % m, two poses are the same pose
default(same_yaw, 0.26).                % rad (15 degrees)
default(aoi, [9.0, 7.0]).               % m
default(aoi_margin, 0.1).               % m
default(max_scenes, 500).
default(contradiction_tolerance, 0.05). % m, off a shape face's plane; in from its edges
default(seen_face_distance, 0.25).      % m, a predicted face counts as seen this near
default(view_range, 4.5).               % m, the camera's depth range

%!  belief_configure(+Options) is det.
%
%   Set options of the belief: aoi([W,H]), max_scenes(N), and the
%   tolerances named in default/2 (size_tolerance(M), ...).
%
%   @error domain_error(belief_option, Option) for an option not known.

belief_configure(Options) :-
    must_be(list, Options),
    forall(member(Option, Options),
           ( Option =.. [Name, Value],
             (   default(Name, _)
             ->  retractall(option_value(Name, _)),
                 assertz(option_value(Name, Value))
             ;   throw(error(domain_error(belief_option, Option), belief_configure/1))
             ) )).

%!  belief_option(?Option) is nondet.
%
%   Option is Name(Value), as configured or by default.

belief_option(Option) :-
    (   compound(Option)
    ->  compound_name_arity(Option, Name, 1)     % one option asked: no choice left
    ;   true
    ),
    default(Name, Default),
    (   option_value(Name, Value0)
    ->  true
    ;   Value0 = Default
    ),
    Option =.. [Name, Value0].

%!  belief_reset is det.
%
%   Forget the belief's flags and every memo that goes with the ABox
%   (the scenes themselves go with the ABox). Options are kept.

belief_reset :-
    retractall(inexact),
    rdf_retractall(_, kbs:unexplained, _),
    rdf_retractall(_, kbs:consistentViews, _),
    forall(belief_reset_hook, true).

%!  belief_exact is semidet.
%
%   No scene has been dropped by the cap.

belief_exact :-
    \+ inexact.

%!  belief_mark_inexact is det.
%
%   Record that the cap dropped scenes.

belief_mark_inexact :-
    (   inexact
    ->  true
    ;   assertz(inexact)
    ).

%!  unexplained_face(?ObservedFace) is nondet.
%
%   A complete observed face that no scene could take in. The mark is a
%   triple of the ABox (kbs:unexplained), so a snapshot keeps it.

unexplained_face(Face) :-
    rdf(Face, kbs:unexplained, true^^xsd:boolean).

%!  unexplained_face_weight(?ObservedFace, -Weight) is nondet.
%
%   An unexplained face weighs 1/(1+K) as evidence, K the later views
%   that saw its place consistently (kbs:consistentViews,
%   belief_seen_consistently/1): a complete face that the scenes took in
%   lay over it, or the camera saw through it (Python tells that, from the
%   map). A face seen again and again, and unexplained each time, keeps
%   its weight; one whose place the belief explains whenever it is seen
%   again fades.

unexplained_face_weight(Face, Weight) :-
    unexplained_face(Face),
    consistent_views(Face, K),
    Weight is 1/(1+K).

consistent_views(Face, K) :-
    (   rdf(Face, kbs:consistentViews, K0^^xsd:integer)
    ->  K = K0
    ;   K = 0
    ).

%!  belief_seen_consistently(+ObservedFace) is det.
%
%   Record that one more view saw the place of the unexplained
%   ObservedFace consistently with the scenes.

belief_seen_consistently(Face) :-
    consistent_views(Face, K0),
    K is K0 + 1,
    kb_abox_graph(Graph),
    rdf_retractall(Face, kbs:consistentViews, _),
    rdf_assert(Face, kbs:consistentViews, K^^xsd:integer, Graph).

%!  belief_mark_unexplained(+ObservedFace) is det.

belief_mark_unexplained(Face) :-
    kb_abox_graph(Graph),
    rdf_assert(Face, kbs:unexplained, true^^xsd:boolean, Graph).

%!  belief_forget_unexplained is det.
%
%   Forget which faces were unexplained and that the cap dropped scenes:
%   the scenes are about to be rebuilt. How often each face's place was
%   seen consistently is kept: it is evidence, not belief.

belief_forget_unexplained :-
    rdf_retractall(_, kbs:unexplained, _),
    retractall(inexact).
