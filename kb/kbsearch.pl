/*  kbsearch knowledge base

    The one file that Python consults, and that `swipl kb/kbsearch.pl` loads
    for browsing. It loads the modules in a fixed order, then the TBox
    (owl/kbsearch.owl) and the shape library (owl/shapes.ttl) into the
    semweb store. The numeric callbacks (pose fit, collision, visibility)
    exist only when Python has registered them (`kbsearch repl`).
*/

:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(kbsearch, Dir)).

:- use_module(library(semweb/rdf11)).
:- use_module(kbsearch(prolog/ontology)).
:- use_module(kbsearch(prolog/poses)).
:- use_module(kbsearch(prolog/shapes)).
:- use_module(kbsearch(prolog/objects)).
:- use_module(kbsearch(prolog/observations)).
:- use_module(kbsearch(prolog/belief)).
:- use_module(kbsearch(prolog/disambiguation)).
:- use_module(kbsearch(prolog/matching)).
:- use_module(kbsearch(prolog/scenes)).
:- use_module(kbsearch(prolog/hypotheses)).
:- use_module(kbsearch(prolog/plans)).
:- use_module(kbsearch(prolog/callbacks)).
:- use_module(kbsearch(prolog/snapshot)).
:- use_module(kbsearch(prolog/gateway)).

:- initialization((kb_load_tbox, shapes_load_default), now).
