% Search and projection over unbounded loops (docs/LANGUAGE.md section 3):
% off-line a final first element of a sequence is skipped first, and
% search deepens its bound on the number of steps, so short executions are
% found at once. Inference limits (not times) keep the tests deterministic.
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- begin_tests(search_loops).

text("
prim_fluent(na). prim_fluent(nb).
prim_action(a). prim_action(b).
poss(a, true). poss(b, true).
causes_val(a, na, na + 1, true).
causes_val(b, nb, nb + 1, true).
initial_val(na, 0). initial_val(nb, 0).
proc(loop_a, star(a)).
").

dom(D) :- text(T), test_domain(search_loops_dom, T, D).

%   G succeeds within a budget of inferences (before: max_steps first)
cheap(G) :-
    call_with_inference_limit(G, 2000000, R),
    assertion(R \== inference_limit_exceeded).

offline(P, Acts) :-
    dom(D), icp_context(D, [], Ctx), offline_acts(Ctx, P, Acts).
online(P, St-Ex) :-
    dom(D), icp_run_sim(D, P, [max_idle(1)], result(St, _, Ex)).

loop_then_test(search([star(a), ?(na = 2)])).
two_loops(search([conc(star(a), star(b)), ?(and(na = 2, nb = 1))])).

test(search_loop_then_test_offline, [A == [a, a]]) :-
    loop_then_test(P), cheap(offline(P, A)).
test(search_loop_then_test_online, [R == done-[a, a]]) :-
    loop_then_test(P), cheap(online(P, R)).
test(projection_loop_then_test, [Pr-Ts == 1.0-[final-1.0-true-[0-a, 0-a]]]) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    cheap(icp_pproj_traces(Ctx, S, na = 2, [star(a), ?(na = 2)], Pr, report(_, _, Ts0))),
    maplist([trace(St, W, H, Acts, _), St-W-H-Acts]>>true, Ts0, Ts).
test(search_two_concurrent_loops_offline, [A == [a, a, b]]) :-
    two_loops(P), cheap(offline(P, A)).
test(search_two_concurrent_loops_online, [R == done-[a, a, b]]) :-
    two_loops(P), cheap(online(P, R)).
test(search_loop_after_loop, [A == [a, b, b, b]]) :-
    cheap(offline(search([star(a), star(b), ?(and(na = 1, nb = 3))]), A)).
% a loop behind a procedure call is seen through its body
test(projection_loop_in_a_procedure, [Pr == 1.0]) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    cheap(icp_pproj(Ctx, S, na = 0, [loop_a, ?(na = 0)], Pr)).
% without any execution the search ends once every branch has ended
test(search_without_execution_blocks, [R == blocked-[]]) :-
    cheap(online(search([ndet(a, [b, b]), ?(na = 5)]), R)).
% the on-line rule is unchanged: the loop's own step comes first (and,
% without search, is committed: the test after it is never reached)
test(online_loop_body_first, [St-Ex == limit(3)-[a, a, a]]) :-
    dom(D), icp_run_sim(D, [star(a), ?(na = 2)], [max_actions(3)], result(St, _, Ex)).

:- end_tests(search_loops).
