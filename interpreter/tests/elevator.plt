% Reiter's elevator: a classic Golog controller yields its well-known
% action sequence, on-line, planned with search, and with interrupts.
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).

:- begin_tests(elevator).

dom(Dom) :-
    source_file(icp_test_util:approx(_, _), F),
    file_directory_name(F, Dir),
    atom_concat(Dir, '/../../domain/examples/elevator.pl', File),
    icp_load_domain(File, Dom).

expected([down(3), turnoff(3), open, close, up(5), turnoff(5), open, close, down(0), open]).

test(online_control, [Status-Ex == done-Exp]) :-
    dom(D), expected(Exp),
    icp_run_sim(D, control, [], result(Status, _, Ex)).

test(online_search, [Status-Ex == done-Exp]) :-
    dom(D), expected(Exp),
    icp_run_sim(D, control_search, [], result(Status, _, Ex)).

test(online_interrupts, [Status-Ex == done-Exp]) :-
    dom(D), expected(Exp),
    icp_run_sim(D, control_interrupts, [], result(Status, _, Ex)).

test(offline_first_run, [Acts == Exp]) :-
    dom(D), expected(Exp),
    icp_context(D, [], Ctx),
    offline_acts(Ctx, control, Acts).

test(regression_evaluator_same_sequence, [Ex == Exp]) :-
    dom(D), expected(Exp),
    icp_run_sim(D, control, [evaluator(regression)], result(done, _, Ex)).

test(exogenous_calls, [Ex == [down(3), turnoff(3), open, close, up(5), turnoff(5), open, close,
                              down(2), turnoff(2), open, close, up(6), turnoff(6), open, close,
                              down(0), open]]) :-
    dom(D),
    icp_run_sim(D, control_online,
                [script([at(5, exog(reqElevator(2))), at(12, exog(reqElevator(6)))])],
                result(done, S, Ex)),
    icp_state:state_now(S, T),
    assertion(T =:= 30).

test(final_state_values) :-
    dom(D),
    icp_context(D, [], Ctx),
    icp_run_sim(D, control, [], result(done, S, _)),
    icp_eval(Ctx, S, currentFloor, F),
    assertion(F == 0),
    assertion(\+ icp_holds(Ctx, some(n, on(n)), S)).

:- end_tests(elevator).
