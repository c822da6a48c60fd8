% Closed-form wake-up times (docs/LANGUAGE.md section 4, icp_wait:wake_plan/6)
% against the boundary-by-boundary scan (option wakeup(scan)): the same
% time, or both none, on linear, decaying and stepwise user models, a
% condition already true, one never true, one that becomes true exactly at
% a cycle boundary, and random ones; and the closed form checks far fewer
% times than the scan.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_wait').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).

:- begin_tests(wakeup).

text("
cont_fluent(ball). cont_fluent(mate). cont_fluent(opp). cont_fluent(runner).
prim_fluent(flag). prim_fluent(kickable(_)).
initial_val(flag, true).
initial_val(kickable(me), false).
% the soccer server's ball and a player standing (decay at rest)
initial_ll(ball, decay([0, 0], [2, 0], 0, 0.94)).
initial_ll(mate, decay([15, 0], [0.0, 0.0], 0, 0.4)).
% an opponent running along y at 0.5 per time unit
initial_ll(opp, linear([8, -6], [0, 0.5], 0)).
% a stepwise user model: stands for Delay cycles, then 0.8 m per cycle along x
initial_ll(runner, hop([20, 0.5], 2, 0)).
ll_value(hop([X0, Y0], Delay, T0), T, [X, Y0]) :-
    K is max(0, floor(T - T0 - Delay + 1.0e-9)), X is X0 - 0.8 * min(K, 12).
ll_steps(hop(_, Delay, T0), Ph, 1) :- Ph is T0 + Delay.
def(near(F, R), dist(ball, F) =< R).
def(gone, kickable(them(_))).
data_functor(them/1).
def(goal(L, W), and(x_of(ball) >= L, abs(y_of(ball)) =< W)).
").

ctxs(H, Ctx, Scan) :-
    text(T), test_domain(wakeup_dom, T, D),
    icp_context(D, [horizon(H)], Ctx),
    icp_context(D, [horizon(H), wakeup(scan)], Scan).

state_with(Ctx, Sets, S) :-
    icp_initial_state(Ctx, S0),
    foldl({Ctx}/[F-V, A, B]>>icp_set_fluent(Ctx, A, F, V, B), Sets, S0, S).

%   The wake-up time of C (none: never within the horizon) both ways.
both(C, Sets, Closed, Scanned) :-
    ctxs(200, Ctx, Scan),
    state_with(Ctx, Sets, S),
    ( earliest(Ctx, C, S, T1) -> Closed = T1 ; Closed = none ),
    ( earliest(Scan, C, S, T2) -> Scanned = T2 ; Scanned = none ).

same(C, Sets, T) :-
    both(C, Sets, T, T2),
    assertion(T == T2).

test(already_true_is_now) :-
    same(x_of(ball) >= -1, [], T), assertion(T == 0).

test(never_true_is_none) :-
    % the ball stops after 2 / 0.06 = 33.3 m
    same(dist(ball, [0, 0]) >= 40, [], T), assertion(T == none).

test(near_the_rest_point) :-
    same(x_of(ball) >= 33.3, [], T1), assertion(T1 =:= 112),
    % reached at cycle 260 or so, past the horizon of 200
    same(x_of(ball) >= 33.33333, [], T2), assertion(T2 == none).

test(past_the_rest_point) :-
    % the scan stops where every decay is at rest (a velocity below 1e-9,
    % cycle 347); the ball is 3e-10 m short of 33.333333333 only at
    % cycle 400: never, both ways, with a horizon of 1000
    ctxs(1000, Ctx, Scan), icp_initial_state(Ctx, S),
    C = (x_of(ball) >= 33.333333333),
    assertion(\+ earliest(Ctx, C, S, _)),
    assertion(\+ earliest(Scan, C, S, _)),
    earliest(Ctx, x_of(ball) >= 33.3333333, S, T1),
    earliest(Scan, x_of(ball) >= 33.3333333, S, T2),
    assertion(T1 == T2).

test(decay_crossing_cycle) :-
    % 2 (1 - 0.94^k) / 0.06 >= 20  <=>  k >= 14.8
    same(x_of(ball) >= 20, [], T), assertion(T =:= 15).

test(tie_at_a_cycle_boundary) :-
    % the threshold is the ball's position at cycle 9 exactly
    ctxs(200, Ctx, _), icp_initial_state(Ctx, S0), icp_eval(Ctx, S0, ball, _),
    F is (1 - 0.94**9) / (1 - 0.94), X is 0 + 2 * F,
    same(x_of(ball) >= X, [], T1), assertion(T1 =:= 9),
    same(x_of(ball) > X, [], T2), assertion(T2 =:= 10),
    % a clock root on the same boundary
    same(or(now >= 9, x_of(ball) > X), [], T3), assertion(T3 =:= 9),
    same(and(now >= 9, x_of(ball) >= X), [], T4), assertion(T4 =:= 9).

test(clock_and_linear_models) :-
    same(dist(opp, [8, 0]) =< 1, [], T1), assertion(abs(T1 - 10) < 1.0e-9),
    same(now > 7.5, [], T2), assertion(T2 > 7.5),
    same(or(now >= 30, dist(opp, ball) < 2), [], _).

test(stepwise_user_model) :-
    same(near(runner, 1.0), [], _),
    same(or([near(runner, 1.2), gone, now >= 60]), [], _),
    same(dist(runner, mate) < 3, [], T), assertion(number(T)).

test(discrete_parts_and_definitions) :-
    same(and(flag = true, dist(ball, [10, 0]) < 1), [], T1), assertion(number(T1)),
    same(and(flag = false, dist(ball, [10, 0]) < 1), [], T2), assertion(T2 == none),
    same(or(gone, neg(dist(ball, [0, 0]) < 25)), [], _),
    same(goal(30, 1), [ball-decay([0, 0], [1.9, 0.1], 0, 0.94)], _),
    same(near(mate, 1.0), [ball-decay([0, 0.5], [1.0, 0], 0, 0.94)], _).

test(decay_started_later_and_mid_cycle) :-
    same(x_of(ball) >= 12, [ball-decay([1, 0], [1.5, 0], 3.5, 0.94)], T1),
    assertion(T1 =:= 3.5 + 10),
    same(dist(ball, mate) =< 1, [ball-decay([0, 0], [1.6, 0], 2, 0.94)], _).

test(several_conditions_race) :-
    ctxs(200, Ctx, Scan), icp_initial_state(Ctx, S),
    Conds = [near(runner, 1.0), x_of(ball) >= 20, now >= 16, gone],
    earliest_any(Ctx, Conds, S, T1, C1),
    earliest_any(Scan, Conds, S, T2, C2),
    assertion(T1-C1 == T2-C2).

test(closed_form_checks_few_times) :-
    % the scan checks each of the 15 boundaries up to the crossing; the
    % closed form the first boundary and the cycles around the root
    ctxs(200, Ctx, _), icp_initial_state(Ctx, S),
    icp_wait:wake_compile(Ctx, S, x_of(ball) >= 20, W),
    icp_wait:wake_plan(Ctx, S, W, 0, 200, Plan),
    Plan = plan(Cands, Scans, _, _, _, _),
    assertion(Scans == []),
    length(Cands, N), assertion(N =< 5),
    assertion(memberchk(15, Cands)).

rand_cond(X, Y, R, C) :-
    random_between(1, 9, K),
    rand_cond(K, X, Y, R, C).
rand_cond(1, X, Y, R, dist(ball, [X, Y]) =< R).
rand_cond(2, X, _, _, x_of(ball) >= X).
rand_cond(3, X, Y, R, goal(X, R) ) :- _ = Y.
rand_cond(4, X, Y, R, or([dist(ball, [X, Y]) =< R, now >= 40])).
rand_cond(5, _, _, R, near(mate, R)).
rand_cond(6, _, _, R, or(near(runner, R), gone)).
rand_cond(7, X, Y, R, neg(dist(ball, [X, Y]) < R)).
rand_cond(8, X, Y, R, and(flag = true, dist(ball, [X, Y]) > R)).
rand_cond(9, X, _, R, or(near(opp, R), abs(y_of(ball)) >= X / 4)).

test(random_conditions_same_as_scan) :-
    set_random(seed(24)),
    forall(between(1, 150, _),
           (   random_between(-30, 30, VX0), random_between(-30, 30, VY0),
               VX is VX0 / 10, VY is VY0 / 10,
               random_between(-25, 25, X), random_between(-25, 25, Y),
               random_between(2, 30, R0), R is R0 / 4,
               random_between(0, 8, T04), T0 is T04 / 4,
               rand_cond(X, Y, R, C),
               Sets = [ball-decay([0, 0], [VX, VY], T0, 0.94)],
               both(C, Sets, T1, T2),
               (   T1 == T2 -> true
               ;   format(user_error, "~q from ~q: ~q against ~q~n", [C, Sets, T1, T2]),
                   fail
               )
           )).

:- end_tests(wakeup).
