% Progression and regression answer the same queries (docs/LANGUAGE.md section
% 6): random action sequences, with conditional and simultaneous effects,
% continuous fluents and the passage of time.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_state').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).

text("
lamp(N) :- member(N, [1, 2, 3]).
prim_fluent(a). prim_fluent(b). prim_fluent(c). prim_fluent(light(N)) :- lamp(N).
cont_fluent(p).
prim_action(inc). prim_action(dbl). prim_action(swap). prim_action(toggle(N)) :- lamp(N).
prim_action(push(_)). prim_action(reset_if_big).
poss(inc, true). poss(dbl, true). poss(swap, true). poss(toggle(_), true).
poss(push(_), true). poss(reset_if_big, true).
causes_val(inc, a, a + 1, true).
causes_val(dbl, b, b * 2, a > b).
causes_val(dbl, b, b + 1, a =< b).
causes_val(swap, a, b, true).
causes_val(swap, b, a, true).
causes_val(toggle(N), light(N), false, light(N) = true).
causes_val(toggle(N), light(N), true, light(N) = false).
causes_val(toggle(N), c, c + N, light(N) = false).
causes_val(push(V), p, linear(p, V, now), true).
causes_val(reset_if_big, a, 0, a > 5).
initial_val(a, 1). initial_val(b, 2). initial_val(c, 0).
initial_val(light(N), false) :- lamp(N).
initial_ll(p, linear(0, 0, 0)).
proc(gamble, prob(0.3, inc, [inc, inc])).
").

:- begin_tests(regression).

contexts(P, R) :-
    text(T), test_domain(regress_dom, T, D),
    icp_context(D, [], P),
    icp_context(D, [evaluator(regression)], R).

random_event(E) :-
    random_between(1, 9, K),
    event(K, E).
event(1, act(inc)).
event(2, act(dbl)).
event(3, act(swap)).
event(4, act(toggle(N))) :- random_between(1, 3, N).
event(5, act(push(V))) :- random_between(-3, 3, V).
event(6, act(reset_if_big)).
event(7, time(D)) :- random_between(1, 4, D).
event(8, act(inc)).
event(9, act(toggle(2))).

apply(Ctx, act(A), S0, S) :- icp_progress(Ctx, S0, A, S).
apply(_, time(D), S0, S) :- state_now(S0, T0), T is T0 + D, state_set_now(S0, T, S).

queries([ a, b, c, light(1), light(2), light(3), p, now,
          a + b * c, some(n, [1, 2, 3], light(n) = true), all(n, [1, 2, 3], light(n) = true),
          p > 2, and(a > b, neg(light(2))), velocity(p),
          pproj(a > 3, gamble) ]).

answer(Ctx, S, Q, V) :-
    (   catch(icp_eval(Ctx, S, Q, V0), _, fail) -> V = V0
    ;   icp_holds(Ctx, Q, S) -> V = true
    ;   V = false
    ).

agree(P, R, SP, SR) :-
    queries(Qs),
    forall(member(Q, Qs),
           (   answer(P, SP, Q, VP), answer(R, SR, Q, VR),
               (   same(VP, VR) -> true
               ;   format(user_error, "disagree on ~q: ~q vs ~q~n", [Q, VP, VR]), fail
               )
           )).

same(A, B) :- number(A), number(B), !, abs(A - B) =< 1.0e-9.
same(A, B) :- A == B.

run_sequence(Seed, Len) :-
    set_random(seed(Seed)),
    contexts(P, R),
    icp_initial_state(P, SP0), icp_initial_state(R, SR0),
    length(Es, Len), maplist(random_event, Es),
    foldl([E, SP1-SR1, SP2-SR2]>>( apply(P, E, SP1, SP2), apply(R, E, SR1, SR2),
                                    agree(P, R, SP2, SR2) ),
          Es, SP0-SR0, _).

test(evaluators_differ_in_representation) :-
    contexts(P, R),
    icp_initial_state(P, SP), icp_initial_state(R, SR),
    state_evaluator(SP, EP), state_evaluator(SR, ER),
    assertion(EP-ER == progression-regression).

test(random_sequences_agree, [forall(between(1, 25, Seed)), nondet]) :-
    run_sequence(Seed, 30).

test(simultaneous_effects_computed_before_action) :-
    contexts(P, R),
    forall(member(C, [P, R]),
           (   icp_initial_state(C, S0),
               icp_progress(C, S0, swap, S1),
               icp_eval(C, S1, [a, b], V),
               assertion(V == [2, 1])
           )).

test(progression_state_independent_of_history_length) :-
    % the values are read from the assoc, whatever the history
    contexts(P, _),
    icp_initial_state(P, S0),
    numlist(1, 2000, L),
    foldl([_, A0, A]>>icp_progress(P, A0, toggle(1), A), L, S0, S),
    state_length(S, N), assertion(N =:= 2000),
    icp_eval(P, S, c, C), assertion(C =:= 1000),
    icp_eval(P, S, light(1), V), assertion(V == false).

test(progression_without_history_log) :-
    text(T), test_domain(regress_dom3, T, D),
    icp_context(D, [history(false)], C), icp_context(D, [], C2),
    icp_initial_state(C, S0), icp_initial_state(C2, S20),
    foldl([A, X0, X]>>icp_progress(C, X0, A, X), [inc, dbl, toggle(2), swap], S0, S),
    foldl([A, X0, X]>>icp_progress(C2, X0, A, X), [inc, dbl, toggle(2), swap], S20, S2),
    state_history(S, H), assertion(H == []),
    state_history(S2, H2), length(H2, 4),
    agree(C, C2, S, S2).

test(online_run_agrees) :-
    text(T), test_domain(regress_dom2, T, D),
    Prog = [inc, dbl, toggle(3), waitFor(now >= 2), push(2), waitFor(p >= 5), swap, reset_if_big],
    icp_run_sim(D, Prog, [], result(done, SP, E1)),
    icp_run_sim(D, Prog, [evaluator(regression)], result(done, SR, E2)),
    assertion(E1 == E2),
    icp_context(D, [], P), icp_context(D, [evaluator(regression)], R),
    agree(P, R, SP, SR),
    icp_eval(P, SP, now, Now), assertion(abs(Now - 4.5) < 1.0e-9).

:- end_tests(regression).
