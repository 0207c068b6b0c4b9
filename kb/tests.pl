/*  The plunit entry point: load the KB and the .plt file beside each of
    its modules, and run them all.

        swipl -g kb_test_all -t halt kb/tests.pl

    pytest runs the same suites in-process, with the Python callbacks
    registered (tests/test_prolog.py).
*/

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/kbsearch.pl', KB),
   ensure_loaded(KB).
:- use_module(library(plunit)).

%!  kb_test_all is semidet.
%
%   Run every plunit suite of the KB; fail if any test fails.

kb_test_all :-
    kb_load_tests,
    run_tests.

%!  kb_load_tests is det.
%
%   Load the .plt file beside each KB module into that module, so that a
%   suite sees the module's own predicates.

kb_load_tests :-
    absolute_file_name(kbsearch(prolog), Dir, [file_type(directory)]),
    forall(( module_property(Module, file(File)),
             file_directory_name(File, Dir),
             file_name_extension(Base, pl, File),
             file_name_extension(Base, plt, Tests),
             exists_file(Tests)
           ),
           load_files(Module:Tests, [if(not_loaded)])).
