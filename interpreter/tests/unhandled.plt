% Every construct and condition operator of the grammar (icp_syntax) has a
% clause in each predicate that dispatches on it; a term that reaches the
% last clause (a construct forgotten there, or a term that is no part of
% the grammar or the domain) raises an error naming it instead of failing.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_syntax').
:- use_module('../prolog/icp_trans').
:- use_module('../prolog/icp_wait').
:- use_module('../prolog/icp_check').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).

dom(D) :-
    test_domain(unhandled, "
prim_fluent(f). initial_val(f, 0).
cont_fluent(x). initial_ll(x, linear(0, 1, 0)).
prim_action(a). poss(a, true). causes_val(a, f, f + 1, true).
", D).

ctx(C, S) :-
    dom(D),
    icp_context(D, [horizon(10), mode(offline)], C),
    icp_initial_state(C, S).

%   One well-formed instance of every construct.
program_example(?(true)).
program_example(if(true, a)).
program_example(if(true, a, a)).
program_example(while(f < 1, a)).
program_example(ndet(a, a)).
program_example(pi(v, ?(v = 1))).
program_example(pi(v, [1, 2], ?(v = 1))).
program_example(star(a)).
program_example(waitFor(x > 5)).
program_example(withCtrl(true, a)).
program_example(abortIf(f > 5, a)).
program_example(pconc([a, a])).
program_example(pconc(a, a)).
program_example(conc([a, a])).
program_example(conc(a, a)).
program_example(prioritized_interrupts([interrupt(f < 1, a)])).
program_example(prob(0.5, a, a)).
program_example(search(a)).
program_example(print("x")).

%   One well-formed instance of every condition operator.
condition_example(true).
condition_example(false).
condition_example(and(x > 5, f < 9)).
condition_example(and([x > 5])).
condition_example(or(x > 5, x > 6)).
condition_example(or([x > 5])).
condition_example(neg(x < 5)).
condition_example(not(x < 5)).
condition_example(some(v, and(v = 6, x > v))).
condition_example(some(v, [6, 7], x > v)).
condition_example(all(v, and(v = 6, x > v))).
condition_example(all(v, [6, 7], x > v)).
condition_example(x = 6).
condition_example(x \= 0).
condition_example(x < -1).
condition_example(x =< -1).
condition_example(x > 6).
condition_example(x >= 6).
condition_example(prolog(fail)).

message_to_codes(E, Lines, Tail) :-
    '$messages':translate_message(E, Lines, Tail).

no_unhandled(Goal) :-
    catch(( findall(x, Goal, _) ), E, true),
    (   var(E) -> true
    ;   format(user_error, "~q raised ~q~n", [Goal, E]), fail
    ).

:- begin_tests(grammar_coverage).

test(every_construct_has_an_example) :-
    forall(construct(N, A),
           ( functor(T, N, A), once(program_example(T)) )),
    forall(program_example(T),
           ( functor(T, N, A), construct(N, A) )).

test(every_condition_operator_has_an_example) :-
    forall(cond_operator(N, A),
           ( functor(T, N, A), once(condition_example(T)) )),
    forall(condition_example(T),
           ( functor(T, N, A), cond_operator(N, A) )).

test(every_construct_is_handled_by_trans_final_wait_and_checks) :-
    ctx(C, S), icp_ctx:ctx_dom(C, D),
    forall(program_example(P),
           ( no_unhandled(trans(C, P, S, _, _, _)),
             no_unhandled(final(C, P, S)),
             no_unhandled(wait_conditions(C, P, S, _)),
             no_unhandled(advance(C, P, S, _, _)),
             no_unhandled(offline_step(C, P, S, _, _, _)),
             icp_check_program(D, P, Es), Es == [] )).

test(every_condition_operator_is_handled_by_holds_earliest_and_checks) :-
    ctx(C, S), icp_ctx:ctx_dom(C, D),
    forall(condition_example(Cond),
           ( no_unhandled(icp_holds(C, Cond, S)),
             no_unhandled(earliest(C, Cond, S, _)),
             no_unhandled(icp_wait:margin(C, S, Cond, _)),
             icp_check_condition(D, Cond, Es), Es == [] )).

:- end_tests(grammar_coverage).

:- begin_tests(fall_through).

test(unhandled_construct_names_it_and_the_predicate,
     error(icp_unhandled_construct(wait_conditions/4, withCtrl/2))) :-
    unhandled(wait_conditions/4, program, withCtrl(true, a)).

test(unhandled_condition_operator,
     error(icp_unhandled_construct(cond_event/6, some/3))) :-
    unhandled(cond_event/6, condition, some(v, [1], true)).

test(unhandled_message_names_the_construct) :-
    message_to_codes(error(icp_unhandled_construct(final/3, pconc/2), _), Lines, []),
    with_output_to(string(Msg), print_message_lines(current_output, '', Lines)),
    assertion(sub_string(Msg, _, _, _, "pconc/2")),
    assertion(sub_string(Msg, _, _, _, "final/3")).

test(unknown_program_in_trans, error(existence_error(icp_program, mystery/1))) :-
    ctx(C, S), trans(C, mystery(1), S, _, _, _).

test(unknown_program_in_final, error(existence_error(icp_program, mystery/1))) :-
    ctx(C, S), final(C, mystery(1), S).

test(unknown_program_in_wait_conditions, error(existence_error(icp_program, mystery/1))) :-
    ctx(C, S), wait_conditions(C, conc(waitFor(x > 5), mystery(1)), S, _).

test(unknown_program_term_is_a_type_error, error(type_error(icp_program, 42))) :-
    ctx(C, S), wait_conditions(C, 42, S, _).

test(malformed_interrupt_in_final, error(type_error(icp_interrupt, foo))) :-
    ctx(C, S), final(C, prioritized_interrupts([foo]), S).

test(malformed_interrupt_in_wait_conditions, error(type_error(icp_interrupt, foo))) :-
    ctx(C, S), wait_conditions(C, prioritized_interrupts([foo]), S, _).

% f > 5 never holds (f is discrete and stays 0): before, the search found
% no event in `mystery` and failed as if the condition never held.
test(unknown_condition_in_the_time_advance,
     error(existence_error(icp_condition, mystery/0))) :-
    ctx(C, S), advance(C, waitFor(and(f > 5, mystery)), S, _, _).

test(unknown_condition_in_earliest, error(existence_error(icp_condition, mystery/1))) :-
    ctx(C, S), earliest(C, or(f > 5, mystery(1)), S, _).

test(unknown_condition_in_holds, error(existence_error(icp_condition, mystery/0))) :-
    ctx(C, S), icp_holds(C, mystery, S).

:- end_tests(fall_through).
