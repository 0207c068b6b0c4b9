:- module(kb_callbacks,
          [ pose_fit/4,                 % +ModelCorners, +ObservedCorners, -Pose, -Residual
            callbacks_registered/0
          ]).

/** <module> The numeric callbacks that Python provides

Python registers its numeric routines as foreign predicates in this
module (kbsearch.kb.callbacks). The rest of the KB calls only the
documented wrappers below, never the foreign predicates themselves. Under
plain `swipl kb/kbsearch.pl` there are no callbacks, and a wrapper raises
an existence error that says how to get them.

A Python exception inside a callback cannot cross into Prolog: the
callback fails, and the Python gateway raises the recorded exception
after the query.
*/

:- use_module(library(error), [must_be/2]).

:- multifile prolog:message//1.

%!  callbacks_registered is semidet.
%
%   True when Python has registered the numeric callbacks.

callbacks_registered :-
    current_predicate(kb_callbacks:py_pose_fit/4).

%!  pose_fit(+ModelCorners, +ObservedCorners, -Pose, -Residual) is semidet.
%
%   Pose is the rigid transform, by SVD (Kabsch), that best maps the
%   points ModelCorners (object frame) onto ObservedCorners (world), and
%   Residual is the root-mean-square distance (m) left after it. Both
%   lists hold [X,Y,Z] points, in corresponding order.
%
%   @error existence_error(kbsearch_callback, py_pose_fit/4) without Python.

pose_fit(ModelCorners, ObservedCorners, pose([X,Y,Z], [W,QX,QY,QZ]), Residual) :-
    must_be(list, ModelCorners),
    must_be(list, ObservedCorners),
    require_callback(py_pose_fit/4),
    py_pose_fit(ModelCorners, ObservedCorners, Values, Residual),
    Values = [X,Y,Z,W,QX,QY,QZ].

require_callback(Name/Arity) :-
    (   current_predicate(kb_callbacks:Name/Arity)
    ->  true
    ;   throw(error(existence_error(kbsearch_callback, Name/Arity), _))
    ).

prolog:message(error(existence_error(kbsearch_callback, PI), _)) -->
    [ 'The Python callback ~w is not registered: '-[PI],
      'start the KB with `kbsearch repl` rather than plain swipl' ].
