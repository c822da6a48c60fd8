/*  Runs the plunit tests of one .plt file and prints a machine-readable
    summary line, so tests/run_all.sh can add Prolog and C++ counts.

    usage: swipl tests/run_plunit.pl FILE.plt
*/
:- use_module(library(plunit)).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [File]),
    set_test_options([silent(false)]),
    catch(load_files(File, []), E,
          ( print_message(error, E), report(0, 1), halt(1) )),
    (   catch(run_tests, E2, (print_message(error, E2), fail))
    ->  true
    ;   true
    ),
    plunit:test_summary(_, S),
    Failed is S.failed + S.failed_assertions + S.sto,
    report(S.passed, Failed),
    (   Failed =:= 0 -> halt(0) ; halt(1) ).

report(Passed, Failed) :-
    format("plunit-summary: ~d ~d~n", [Passed, Failed]).
