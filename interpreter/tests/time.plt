% Time and continuous change (docs/LANGUAGE.md section 4): exact earliest times
% for linear and per-cycle decaying motion, numeric search for user
% models, racing waits, withCtrl interruption at the exact time.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_wait').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).

:- begin_tests(time).

text("
cont_fluent(pos(a)). cont_fluent(pos(b)). cont_fluent(ball). cont_fluent(player).
cont_fluent(osc). cont_fluent(chaser).
initial_ll(chaser, linear([12, 8], [0, -1], 0)).
prim_fluent(count).
prim_action(mark(_)). prim_action(kick(_)). prim_action(tick).
poss(mark(_), true). poss(kick(_), true). poss(tick, true).
causes_val(kick(V), ball, decay(ball, V, now, 0.94), true).
causes_val(tick, count, count + 1, true).
initial_val(count, 0).
% a moves along x at speed 1, b from [10,3] to the left at speed 1
initial_ll(pos(a), linear([0, 0], [1, 0], 0)).
initial_ll(pos(b), linear([10, 3], [-1, 0], 0)).
% the soccer server's ball: 2 m/cycle, decay 0.94; a player dashing: 1 m/cycle, decay 0.4
initial_ll(ball, decay([0, 0], [2, 0], 0, 0.94)).
initial_ll(player, decay([0, 0], [1, 0], 0, 0.4)).
% a user model: x = 5 sin(t/3)
initial_ll(osc, wave(5, 3)).
ll_value(wave(A, P), T, V) :- V is A * sin(T / P).
").

ctx(Ctx) :- text(T), test_domain(time_dom, T, D), icp_context(D, [horizon(100)], Ctx).

earliest_of(C, T) :-
    ctx(Ctx), icp_initial_state(Ctx, S), earliest(Ctx, C, S, T).

test(linear_meeting_time_exact) :-
    % |[10-2t, 3]| =< 4  <=>  t >= (10 - sqrt 7)/2
    earliest_of(dist(pos(a), pos(b)) =< 4, T),
    Exp is (10 - sqrt(7)) / 2,
    assertion(abs(T - Exp) < 1.0e-6).

test(linear_meeting_in_program) :-
    ctx(Ctx),
    timed_steps(Ctx, [waitFor(dist(pos(a), pos(b)) < 4), mark(met)], [T-mark(met)], final(_)),
    Exp is (10 - sqrt(7)) / 2,
    assertion(abs(T - Exp) < 1.0e-6).

test(linear_crossing_time) :-
    earliest_of(x_of(pos(a)) >= x_of(pos(b)), T),
    assertion(abs(T - 5) < 1.0e-9).

test(clock_condition) :-
    earliest_of(now >= 7.25, T), assertion(abs(T - 7.25) < 1.0e-9).

test(decaying_ball_reaches_distance_at_computed_cycle) :-
    % x_k = 2 (1 - 0.94^k) / 0.06 >= 20  <=>  k >= ln 0.4 / ln 0.94 = 14.8
    earliest_of(dist(ball, [0, 0]) >= 20, T),
    K is ceiling(log(0.4) / log(0.94)),
    assertion(K =:= 15),
    assertion(T =:= K).

test(decaying_ball_never_reaches, [fail]) :-
    % the ball stops at 2/0.06 = 33.3 m
    earliest_of(dist(ball, [0, 0]) >= 34, _).

test(decaying_player_cycle) :-
    % player: 1 + 0.4 + 0.16 + 0.064 = 1.624 after 4 cycles
    earliest_of(x_of(player) >= 1.6, T), assertion(T =:= 4).

test(kick_starts_new_decay_motion) :-
    ctx(Ctx),
    timed_steps(Ctx, [waitFor(now >= 3), kick([0, 1]), waitFor(y_of(ball) >= 1.9), mark(y)],
                Steps, final(_)),
    % the ball was at x = 2(1-0.94^3)/0.06 when kicked at t=3; y = 1, 1.94 after 2 cycles
    assertion(Steps = [3-kick([0, 1]), 5-mark(y)]).

test(decaying_ball_against_linear_chaser_exact) :-
    % the ball rests at x7 = 2(1-0.94^7)/0.06 during cycle 7; the chaser
    % comes down x = 12 and gets within 1 m inside that cycle
    ctx(Ctx), icp_initial_state(Ctx, S),
    Cond = (dist(ball, chaser) < 1),
    icp_wait:analyse(Ctx, S, 0, Cond, info(_, Steps, Mixed, Numeric)),
    assertion(Numeric == false), assertion(Mixed \== []), assertion(Steps \== []),
    earliest(Ctx, Cond, S, T),
    X7 is 2*(1 - 0.94**7)/0.06,
    Exp is 8 - sqrt(1 - (12 - X7)**2),
    assertion(abs(T - Exp) < 1.0e-8).

test(user_model_numeric_search) :-
    % 5 sin(t/3) >= 2.5  <=>  t >= 3 asin(0.5) = pi/2
    earliest_of(osc >= 2.5, T),
    assertion(abs(T - pi/2) < 1.0e-6).

test(user_model_short_window_between_samples) :-
    % 5 sin(t/3) >= 4.99 only for t in 3 (pi/2 -+ acos(0.998)): a window of
    % 0.38 time units, between two samples 2 units apart
    text(T0), test_domain(time_dom_coarse, T0, D),
    icp_context(D, [horizon(100), search_step(2.0)], Ctx),
    icp_initial_state(Ctx, S),
    earliest(Ctx, osc >= 4.99, S, T),
    Exp is 3 * asin(0.998),
    assertion(abs(T - Exp) < 1.0e-6).

test(concurrent_waits_race_earliest_wins) :-
    ctx(Ctx),
    timed_steps(Ctx, conc([waitFor(x_of(pos(a)) >= 7), mark(a)],
                          [waitFor(x_of(pos(b)) =< 4), mark(b)]),
                Steps, final(_)),
    Steps = [T1-mark(b), T2-mark(a)],
    assertion(abs(T1 - 6) < 1.0e-9), assertion(abs(T2 - 7) < 1.0e-9).

test(withctrl_interrupted_at_exact_time) :-
    ctx(Ctx),
    Cond = (x_of(pos(a)) < 5),
    timed_steps(Ctx,
                pconc(withCtrl(Cond, [waitFor(x_of(pos(a)) >= 3), mark(inside),
                                      waitFor(x_of(pos(a)) >= 8), mark(too_late)]),
                      [waitFor(neg(Cond)), mark(interrupted)]),
                Steps, End),
    Steps = [T1-mark(inside), T2-mark(interrupted)],
    assertion(abs(T1 - 3) < 1.0e-9),
    assertion(abs(T2 - 5) < 1.0e-9),
    assertion(End = blocked(_)).

test(withctrl_blocks_actions_when_false) :-
    ctx(Ctx),
    timed_steps(Ctx, withCtrl(count > 0, tick), [], blocked(_)).

test(withctrl_resumes_when_true_again) :-
    ctx(Ctx),
    % osc > 0 on (0, 3pi), false on (3pi, 6pi), true again after 6pi
    timed_steps(Ctx, [waitFor(now >= 10), withCtrl(osc > 0, tick)], Steps, final(_)),
    Steps = [T-tick],
    assertion(abs(T - 6*pi) < 1.0e-6).

test(wait_beyond_horizon_blocks) :-
    ctx(Ctx),
    timed_steps(Ctx, [waitFor(now >= 500), tick], [], blocked(_)).

test(poly_roots_quadratic) :-
    poly_roots([2, -3, 1], 0, 10, R),   % (x-1)(x-2)
    assertion(R = [1.0, 1.5, 2.0]).

test(poly_roots_cubic) :-
    poly_roots([-6, 11, -6, 1], 0, 10, R0),   % (x-1)(x-2)(x-3)
    include([X]>>( abs(X - 1) < 1.0e-9 ; abs(X - 2) < 1.0e-9 ; abs(X - 3) < 1.0e-9 ), R0, R),
    length(R, 3).

% randomised: the earliest time against closed forms / brute force
rand_domain(Ctx, PA, VA, PB, VB, Ball, BallV) :-
    format(string(T),
           "cont_fluent(a). cont_fluent(b). cont_fluent(ball).~n\
initial_ll(a, linear(~q, ~q, 0)). initial_ll(b, linear(~q, ~q, 0)).~n\
initial_ll(ball, decay(~q, ~q, 0, 0.94)).~n", [PA, VA, PB, VB, Ball, BallV]),
    test_domain(time_rand_dom, T, D),
    icp_context(D, [horizon(200)], Ctx).

rand_vec(Lo, Hi, [X, Y]) :- random_between(Lo, Hi, X0), random_between(Lo, Hi, Y0),
    X is X0 / 4, Y is Y0 / 4.

%   closed form: least t > 0 with |dP + dV t| =< R (dP outside the circle)
meeting(DP, DV, R, T) :-
    DP = [PX, PY], DV = [VX, VY],
    A is VX*VX + VY*VY, B is 2*(PX*VX + PY*VY), C is PX*PX + PY*PY - R*R,
    A > 0, Disc is B*B - 4*A*C, Disc >= 0,
    T is (-B - sqrt(Disc)) / (2*A), T > 0, T =< 200.

test(random_linear_meetings_exact, [nondet]) :-
    set_random(seed(7)),
    forall(between(1, 40, _),
           (   rand_vec(-40, 40, PA), rand_vec(-8, 8, VA), rand_vec(-8, 8, VB),
               % B is placed so that the two pass within about 1 m at time Tm
               random_between(4, 200, Tm4), Tm is Tm4 / 4,
               rand_vec(-4, 4, E),
               PA = [AX, AY], VA = [AVX, AVY], VB = [BVX, BVY], E = [EX, EY],
               BX is AX + (AVX - BVX) * Tm + EX, BY is AY + (AVY - BVY) * Tm + EY,
               PB = [BX, BY],
               rand_domain(Ctx, PA, VA, PB, VB, [0, 0], [0, 0]),
               icp_initial_state(Ctx, S),
               R = 1.5,
               maplist([X, Y, Z]>>(Z is X - Y), PA, PB, DP),
               maplist([X, Y, Z]>>(Z is X - Y), VA, VB, DV),
               (   DP = [DX, DY], DX*DX + DY*DY =< R*R
               ->  true
               ;   meeting(DP, DV, R, Exp)
               ->  earliest(Ctx, dist(a, b) =< R, S, T),
                   assertion(abs(T - Exp) < 1.0e-6)
               ;   assertion(\+ earliest(Ctx, dist(a, b) =< R, S, _))
               )
           )).

test(random_decay_targets_exact_cycle, [nondet]) :-
    set_random(seed(11)),
    forall(between(1, 40, _),
           (   rand_vec(-12, 12, V0),
               random_between(1, 120, D10), Dist is D10 / 2,
               rand_domain(Ctx, [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], V0),
               icp_initial_state(Ctx, S),
               % brute force over whole cycles
               (   between(1, 200, K),
                   F is (1 - 0.94**K) / 0.06,
                   V0 = [VX, VY], X is VX*F, Y is VY*F,
                   sqrt(X*X + Y*Y) >= Dist
               ->  earliest(Ctx, dist(ball, [0, 0]) >= Dist, S, T),
                   assertion(T =:= K)
               ;   assertion(\+ earliest(Ctx, dist(ball, [0, 0]) >= Dist, S, _))
               )
           )).

:- end_tests(time).
