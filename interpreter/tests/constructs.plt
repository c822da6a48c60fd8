% Every construct of docs/LANGUAGE.md section 3 on its own, and the interplays
% of pconc (priority, termination), search, interrupts and print.
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).

:- begin_tests(constructs).

text("
prim_fluent(n). prim_fluent(flag). prim_fluent(last). prim_fluent(seen).
prim_action(a). prim_action(b). prim_action(c). prim_action(inc).
prim_action(set(_)). prim_action(look).
poss(a, true). poss(b, true). poss(c, true). poss(inc, n < 10).
poss(set(_), true). poss(look, true).
senses(look, seen).
causes_val(inc, n, n + 1, true).
causes_val(set(X), flag, X, true).
causes_val(a, last, a, true).
causes_val(b, last, b, true).
causes_val(c, last, c, true).
initial_val(n, 0). initial_val(flag, false). initial_val(last, none).
initial_val(seen, nothing).
def(small, n < 2).
def(plus(X, Y), X + Y).
proc(twice(P), [P, P]).
proc(count_to(K), while(n < K, inc)).
proc(rec(0), []).
proc(rec(K), [inc, rec(K1)]) :- K > 0, K1 is K - 1.
").

ctx(Ctx) :-
    text(T), test_domain(constructs_dom, T, D), icp_context(D, [], Ctx).

acts(P, A) :- ctx(C), offline_acts(C, P, A).
all(P, L) :- ctx(C), all_offline_acts(C, P, L).

test(action) :- acts(a, [a]).
test(sequence) :- acts([a, [b, c], []], [a, b, c]).
test(empty) :- acts([], []).
test(test_true) :- acts([?(n = 0), a], [a]).
test(test_false, [fail]) :- acts([?(n = 1), a], _).
test(if_then) :- acts(if(n = 0, a, b), [a]).
test(if_else) :- acts([inc, if(n = 0, a, b)], [inc, b]).
test(if_one_armed) :- acts([inc, if(n = 0, a), c], [inc, c]).
test(while) :- acts(while(n < 3, inc), [inc, inc, inc]).
test(while_def_condition) :- acts(while(small, inc), [inc, inc]).
test(ndet_all, [L == [[a], [b]]]) :- all(ndet(a, b), L).
test(each_distinct_execution_once, [L == [[a]]]) :- all(ndet(a, a), L).
test(each_distinct_interleaving_once, [L == [[a, a]]]) :- all(conc(a, a), L).
test(ndet_backtracks_to_complete) :- acts([ndet(a, b), ?(last = b)], [b]).
test(pi_domain, [L == [[set(2)], [set(3)]]]) :- all(pi(X, [1, 2, 3], [?(X > 1), set(X)]), L).
test(pi_atom_variable, [L == [[set(1)], [set(2)]]]) :- all(pi(v, [1, 2], set(v)), L).
test(pi_bound_by_test) :- acts([inc, pi(X, [?(X = n), set(X)])], [inc, set(1)]).
test(pi_in_loop_fresh_each_iteration) :-
    acts(while(n < 2, pi(x, [?(x = n), set(x), inc])), [set(0), inc, set(1), inc]).
test(star) :- acts([star(inc), ?(n = 2)], [inc, inc]).
test(star_zero_or_more) :- all([star(inc), a], L), length(L, 11), assertion(memberchk([a], L)).
% off-line a final first element is skipped first (the loop ends as soon
% as the rest can go on); on-line its own step comes first
test(star_rest_first_offline) :- acts([star(inc), a], [a]).
test(star_body_first_online, [St-Ex == done-[inc, inc, inc, inc, inc, inc, inc, inc, inc, inc, a]]) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    icp_run_sim(D, [star(inc), a], [], result(St, _, Ex)).
test(conc_interleavings, [L == [[a, b], [b, a]]]) :- all(conc(a, b), L).
test(conc_list) :- all(conc([a, b, c]), L), length(L, 6).
test(pconc_priority_high_first) :- acts(pconc([a, b], [c]), [a, b, c]).
test(pconc_low_runs_while_high_blocked) :-
    acts(pconc([waitFor(flag = true), a], [b, set(true), c]), [b, set(true), a, c]).
test(pconc_ends_only_when_both_end) :-
    acts([pconc(a, [b, c]), ?(last = c)], [a, b, c]).
test(pconc_list) :- acts(pconc([a, b, c]), [a, b, c]).
test(procedure_call) :- acts(twice(inc), [inc, inc]).
test(procedure_with_argument) :- acts(count_to(2), [inc, inc]).
test(recursive_procedure) :- acts(rec(3), [inc, inc, inc]).
test(precondition_blocks, [fail]) :- acts([count_to(10), inc], _).
test(def_expression) :- acts([inc, ?(plus(n, 2) = 3), a], [inc, a]).
test(prioritized_interrupts) :-
    acts(prioritized_interrupts([interrupt(n < 2, inc), interrupt(flag = false, set(true))]),
         [inc, inc, set(true)]).
test(interrupt_with_variable) :-
    acts(prioritized_interrupts([interrupt(x, and(x = n, x < 2), [set(x), inc])]),
         [set(0), inc, set(1), inc]).
test(search_offline) :- acts(search([ndet(a, b), ?(last = b)]), [b]).
test(some_all) :-
    ctx(C), icp_initial_state(C, S),
    assertion(icp_holds(C, some(x, [1, 2, 3], x > 2), S)),
    assertion(\+ icp_holds(C, all(x, [1, 2, 3], x > 2), S)),
    assertion(icp_holds(C, all(x, [1, 2, 3], x > 0), S)),
    assertion(icp_holds(C, and([n = 0, neg(flag = true), or(false, true)]), S)).
test(vectors) :-
    ctx(C), icp_initial_state(C, S),
    icp_eval(C, S, [1, 2] + [3, 4] * 2, V), assertion(V == [7, 10]),
    icp_eval(C, S, dist([0, 0], [3, 4]), D), assertion(D =:= 5),
    icp_eval(C, S, norm([3, 4]) - dot([1, 0], [2, 5]), N), assertion(N =:= 3),
    icp_eval(C, S, x_of([7, 8]) + y_of([7, 8]), XY), assertion(XY =:= 15).
test(prolog_escape) :-
    ctx(C), icp_initial_state(C, S),
    assertion(icp_holds(C, prolog((val(n, X), X =:= 0)), S)).

% on-line: committed steps, search lookahead, print, sensing
test(online_commits_without_search, [St-Ex == blocked-[a]]) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    icp_run_sim(D, [ndet(a, b), ?(last = b)], [max_idle(1)], result(St, _, Ex)).
test(online_search_lookahead, [St-Ex == done-[b]]) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    icp_run_sim(D, search([ndet(a, b), ?(last = b)]), [], result(St, _, Ex)).
test(long_online_run_in_constant_stack) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    icp_run_sim(D, while(true, [a, b]), [max_actions(20000)], result(St, S, _)),
    assertion(St == limit(20000)),
    icp_state:state_length(S, N), assertion(N =:= 20000).

test(print_in_trace) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    run_json(D, [print("hello"), a], [], result(done, _, _), Evs),
    Evs = [E1, E2|_],
    assertion(E1.kind == "print"), assertion(E1.text == "hello"),
    assertion(E2.kind == "send"), assertion(E2.action == "a").
test(sensing_sets_fluent) :-
    ctx(C), icp_ctx:ctx_dom(C, D),
    icp_run_sim(D, [look, ?(seen = 42), a], [script([sense(look, 42)])],
                result(St, S, Ex)),
    assertion(St == done), assertion(Ex == [look, a]),
    icp_eval(C, S, seen, V), assertion(V == 42).

:- end_tests(constructs).
