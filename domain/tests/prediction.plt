/*  The projection that predicts: the belief about an opponent's behaviour
    from its observed motion, the projections against the behaviours it
    may show, the race for the ball, the ranked choice of a plan, and the
    monitor that abandons a plan that no longer works.

    run: swipl tests/run_plunit.pl domain/tests/prediction.plt
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(pairs)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../soccer/soccer.pl'], Dom),
   absolute_file_name(Dom, DomAbs),
   assertz(soccer_file(DomAbs)),
   atomic_list_concat([Dir, '/soccer_fixtures.pl'], Fix),
   use_module(Fix),
   atomic_list_concat([Dir, '/../soccer/opponent_belief'], Bel),
   use_module(Bel),
   atomic_list_concat([Dir, '/../soccer/soccer_models'], Mod),
   use_module(Mod).

soccer(Dom) :-
    Dom = prediction_test,
    (   current_module(Dom), current_predicate(Dom:'$icp_decl'/3)
    ->  true
    ;   soccer_file(F), icp_load_domain(F, Dom, [module(Dom)])
    ).

state_of(Updates, Ctx, S) :-
    soccer(Dom),
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S0),
    foldl(set_update(Ctx), Updates, S0, S).

set_update(Ctx, F = V, S0, S) :- icp_state:state_set(Ctx, S0, F, V, S).

%   A projection in a fixture world, the opponents' beliefs given.
proj(World, Beliefs, Cond, Prog, Prob, Stats) :-
    world_updates(World, Ups),
    findall(oppBelief(O) = B, member(O-B, Beliefs), BUps),
    append(Ups, BUps, All),
    state_of(All, Ctx, S),
    icp_pproj_stats(Ctx, S, Cond, Prog, Prob, Stats).

% ---------------------------------------------------------------------------
% The belief: an opponent moved by the server's dash towards the point of
% behaviour B, cycle after cycle; after a few cycles B is the likeliest.

%   The fixture of Figure 8: Player 2 holds the ball, the opponent 4 m in
%   front of it, Player 3 to the side.
start_obs(obs(0, ball([-27.6, -2.33], [0.0, 0.0]),
              [ p(2, [-28.34, -2.33], [0.0, 0.0], true),
                p(3, [-23.27, -11.44], [0.0, 0.0], false),
                p(opp(1), [-22.5, -2.0], [0.0, 0.0], false) ])).

%   The opponent dashes at full power towards B's point (or stays when it
%   is there), with the server's velocity decay 0.4.
move(B, obs(C0, Ball, Ps0), obs(C, Ball, Ps)) :-
    C is C0 + 1,
    behaviour_target(B, obs(C0, Ball, Ps0), opp(1), T),
    select(p(opp(1), P0, V0, K), Ps0, Rest),
    vec_sub(T, P0, D), vec_norm(D, Dist),
    (   Dist =< 0.5 -> A = [0.0, 0.0]
    ;   vec_unit(D, U), Pw is 0.006 * max(10.0, min(100.0, Dist * 50.0)), vec_scale(Pw, U, A)
    ),
    vec_add(V0, A, V1), vec_add(P0, V1, P1), vec_scale(0.4, V1, V2),
    Ps = [p(opp(1), P1, V2, K)|Rest].

belief_after(B, N, Bel) :-
    once(belief_after_(B, N, Bel)).
belief_after_(B, N, Bel) :-
    start_obs(O0),
    belief_step(none, O0, [], B0),
    length(L, N),
    foldl({B}/[_, O-Bs0, O1-Bs1]>>( move(B, O, O1), belief_step(O, O1, Bs0, Bs1) ),
          L, O0-B0, _-Bs),
    memberchk(opp(1)-Bel, Bs).

likeliest(Bel, B) :-
    transpose_pairs(Bel, T), sort(1, @>=, T, [_-B|_]).

:- begin_tests(opponent_belief).

test(prior_sums_to_one) :-
    prior_belief(P), pairs_values(P, Ws), sum_list(Ws, S),
    assertion(abs(S - 1) < 1.0e-9),
    assertion(length(P, 8)).

%   (Marking the ball holder and going for the ball it holds look alike
%   from the front: the belief tells them apart only when the holder moves.)
test(recognised_after_four_cycles, [forall(member(B, [intercept, press, block, drop, mark(3)]))]) :-
    belief_after(B, 4, Bel),
    likeliest(Bel, L),
    assertion(L == B),
    memberchk(B-W, Bel),
    assertion(W > 0.3).

%   A player that does not move: standing, or already where it presses.
test(standing_opponent, [true(memberchk(L, [stand, press]))]) :-
    belief_after(stand, 4, Bel),
    once(likeliest(Bel, L)).

%   The mixing with the prior keeps every behaviour possible.
test(no_behaviour_ruled_out) :-
    once(belief_after(intercept, 10, Bel)),
    forall(member(_-W, Bel), assertion(W > 0.001)).

%   The body reports cycle 0 once or many times before the kick-off, as the
%   processes happen to be scheduled: the belief is the same.
test(same_cycle_observed_again_changes_nothing) :-
    start_obs(O0),
    belief_observe(bel(none, []), O0, S1),
    belief_observe(S1, O0, S2),
    belief_observe(S2, O0, S3),
    assertion(S3 == S1),
    once(move(intercept, O0, O1)),
    belief_observe(S1, O1, bel(_, B1)),
    belief_observe(S3, O1, bel(_, B3)),
    assertion(B1 == B3),
    prior_belief(P), S1 = bel(_, [opp(1)-P1]),
    assertion(P1 == P),
    assertion(B1 \== [opp(1)-P]).

%   A move over several cycles is not weighed as one cycle's dash.
test(gap_in_cycles_not_weighed) :-
    start_obs(O0),
    belief_observe(bel(none, []), O0, S0),
    once(( move(intercept, O0, O1), move(intercept, O1, O2) )),
    belief_observe(S0, O2, bel(O, B)),
    assertion(O == O2),
    S0 = bel(_, B0),
    assertion(B == B0).

:- end_tests(opponent_belief).

% ---------------------------------------------------------------------------
% The projections against the behaviours

:- begin_tests(predicting_projection).

test(race_probability_logistic) :-
    race_win_probability(0, P0), assertion(abs(P0 - 0.5) < 1.0e-9),
    race_win_probability(2, P2), assertion(P2 > 0.9),
    race_win_probability(-2, Pm), assertion(abs(Pm - (1 - P2)) < 1.0e-9).

%   Figure 8: the double pass beats a presser, but not an interceptor that
%   goes for the ball at once; under the prior it is in between. Each kick
%   goes as projected with kick_reliability (0.92 from a ball at rest on
%   the side of the target): two kicks.
reliability(R) :- soccer_param(kick_reliability, R).

test(double_pass_against_presser) :-
    proj(figure8, [opp(1)-[press-1.0]], keeps_ball(2), project_double_pass(2, 3), P, _),
    reliability(R),
    assertion(abs(P - R*R) < 1.0e-9).

test(double_pass_against_interceptor, [true(P =:= 0.0)]) :-
    proj(figure8, [opp(1)-[intercept-1.0]], keeps_ball(2), project_double_pass(2, 3), P, _).

%   The prior: six behaviours in play, two of which (the interceptors) win:
%   the partner holds the ball towards the free position, where it rests,
%   and they close in (a ball kept away and kicked about, holdBall/2,
%   would stall them).
test(double_pass_under_prior) :-
    proj(figure8, [], keeps_ball(2), project_double_pass(2, 3), P, _),
    reliability(R),
    assertion(abs(P - R*R*4/6) < 1.0e-6).

%   An interceptor closes in on a hold at one of three speeds (fast 0.75
%   in 40 % of the runs, 0.55 in 35 %, else 0.3: soccer_models,
%   held_ball_approach_*): 2 m off the ball it is there within the hold's
%   horizon, 5.5 m off it is not, 4 m off only its fast runs are; in
%   Figure 8, 3.1 m off, only its slow runs are not there. The belief's
%   intercept target is the held ball either way.
test(interceptor_slowed_by_a_hold) :-
    forall(member(D-P, [2.0-0.0, 4.0-0.6, 5.5-1.0]),
           ( proj(holder_faced(D), [opp(1)-[intercept-1.0]], keeps_ball(2), project_hold(2), P1, _),
             assertion(abs(P1 - P) < 1.0e-9) )),
    proj(figure8, [opp(1)-[intercept-1.0]], keeps_ball(2), project_hold(2), P8, _),
    assertion(abs(P8 - 0.25) < 1.0e-9),
    start_obs(obs(C, ball(B, _), Ps)),
    behaviour_target(intercept, obs(C, ball(B, [0.1, 0.05]), Ps), opp(1), T1),
    assertion(T1 == B),
    behaviour_target(intercept, obs(C, ball(B, [0.0, 0.0]), Ps), opp(1), T2),
    assertion(T2 == B).

%   The belief weights the behaviours: 70 % presser, 30 % interceptor.
test(double_pass_weighted_by_belief) :-
    proj(figure8, [opp(1)-[press-0.7, intercept-0.3]], keeps_ball(2),
         project_double_pass(2, 3), P, _),
    reliability(R),
    assertion(abs(P - 0.7*R*R) < 1.0e-6).

%   A second opponent at the free position is in play too: the traces
%   multiply, and the pass back is lost whatever the first one does.
test(second_opponent_in_play) :-
    proj(figure8_blocked, [opp(1)-[press-1.0], opp(2)-[stand-1.0]], keeps_ball(2),
         project_double_pass(2, 3), P, _),
    assertion(P =:= 0.0),
    proj(figure8, [], keeps_ball(2), project_double_pass(2, 3), _, stats(1, N1, _)),
    proj(figure8_blocked, [], keeps_ball(2), project_double_pass(2, 3), _, stats(1, N2, _)),
    assertion(N2 > N1).

%   An opponent 4 m beside the receiver of a direct pass: a close race,
%   both sides of which are projected (the kick's failure is the third
%   trace).
test(close_race_forks) :-
    proj(near_receiver, [opp(1)-[intercept-1.0]], keeps_ball(3),
         project_direct_pass(2, 3), P, stats(1, 3, _)),
    reliability(R),
    assertion(P > 0.1), assertion(P < R - 0.1).

test(far_opponent_not_in_play) :-
    proj(side_opponent(9.0), [opp(1)-[intercept-1.0]], keeps_ball(3),
         project_direct_pass(2, 3), P, _),
    reliability(R),
    assertion(abs(P - R) < 1.0e-9).

%   The server's turn: a player at rest faces any point in one turn, a
%   runner at full speed (0.4 m/cycle after the decay) needs three to face
%   back (60, 100, then the last 20 degrees) and drifts on meanwhile.
test(turn_around_at_speed) :-
    turn_around([0.0, 0.0], 170, K0, D0),
    assertion(K0 == 1), assertion(D0 == [0.0, 0.0]),
    turn_around([0.4, 0.0], 180, K1, [DX, DY]),
    assertion(K1 == 3),
    assertion(abs(DX - 0.624) < 1.0e-9), assertion(DY =:= 0.0),
    turn_around([0.4, 0.0], 50, K2, _), assertion(K2 == 1),
    turn_around([0.4, 0.0], 5, K3, _), assertion(K3 == 0).

%   A pass back over the holder's shoulder needs a placing kick first
%   (two kicks, 0.92 * 0.9): an interceptor 2.5 m beyond the ball runs at
%   it meanwhile and gets there first, as in the suite's runs 18, 36 and
%   56 (projected at 0.83 when it stood still until the kick); 4 m away it
%   does not.
behind_pass(D, P) :-
    world_updates(holder_faced(D), Ups0),
    select(playerPos(3) = _, Ups0, Ups1),
    state_of([ playerPos(3) = decay([-15.0, 0.0], [0.0, 0.0], 0, 0.4),
               oppBelief(opp(1)) = [intercept-1.0] | Ups1 ], Ctx, S),
    icp_pproj_stats(Ctx, S, keeps_ball(3), project_direct_pass(2, 3), P, _).

test(interceptor_runs_through_the_placing_kick) :-
    behind_pass(2.5, P1),
    assertion(P1 =:= 0.0),
    behind_pass(4.0, P2),
    reliability(R),
    assertion(abs(P2 - R*0.9) < 1.0e-9).

%   The suite's run 41: the partner holds the ball while the double
%   pass's runner gets near the free position; an opponent stands 70 %
%   of the way along the pass back. Projected as turning like a standing
%   player, the runner met the ball before it (0.92, the kick's
%   reliability); running away from the ball it turns back in three
%   cycles, and the ball reaches the opponent first, as it did in the run.
runner_world(OppPos, [ playmode = play_on,
                       ballPos = decay([-9.5, -2.1], [0.0, 0.0], 0, 0.94),
                       playerPos(2) = decay([-1.3, 8.8], [0.36, 0.12], 0, 0.4),
                       playerDir(2) = 18.4,
                       playerPos(3) = decay([-10.0, -2.6], [0.0, 0.0], 0, 0.4),
                       playerPos(opp(5)) = decay(OppPos, [0.0, 0.0], 0, 0.4),
                       kickable(3) = true, passPartner = 3, freePos = [0.32, 9.28],
                       oppBelief(opp(5)) = [stand-1.0] ]).

test(runner_turns_back_for_the_pass_back) :-
    runner_world([-2.63, 5.87], Ups),
    state_of(Ups, Ctx, S),
    icp_pproj_stats(Ctx, S, keeps_ball(2), rest_double_pass(2), P, _),
    assertion(P =:= 0.0),
    runner_world([-8.0, 8.0], Far),
    state_of(Far, Ctx2, S2),
    icp_pproj_stats(Ctx2, S2, keeps_ball(2), rest_double_pass(2), P2, _),
    reliability(R),
    assertion(abs(P2 - R) < 1.0e-9).

:- end_tests(predicting_projection).

% ---------------------------------------------------------------------------
% The choice and the monitor, on-line in the simulated environment

online(Ag, World, Extra, Prog, Status, Executed, Lines) :-
    soccer(Dom),
    world_script(World, Script0),
    append(Script0, Extra, Script),
    with_output_to(string(Text),
                   icp_run_sim(Dom, Prog, [agent(Ag), script(Script), human(current_output),
                                           max_idle(5)],
                               result(Status, _, Executed))),
    split_string(Text, "\n", "", Lines).

has_line(Lines, Sub) :- member(L, Lines), sub_string(L, _, _, _, Sub), !.

:- begin_tests(ranked_choice).

%   (The simulated environment does not move the opponent as a presser
%   would; the complete double pass against one is tests/scenario's.)
test(double_pass_against_known_presser) :-
    online(2, figure8, [at(0, set(oppBelief(opp(1)), [press-1.0]))], play_soccer,
           _, Executed, Lines),
    assertion(Executed = [directPass(2, 3, pass_NORMAL), moveToPos(2, _)|_]),
    assertion(has_line(Lines, "choosePlan(double_pass,0.8464)")),   % 0.92 per kick
    assertion(has_line(Lines, "PLANNED DOUBLE PASS.")).

%   Against an opponent that goes for the ball the double pass is
%   worthless; the direct pass to the free partner is certain. The passer
%   then goes: it runs into the space behind the opponent (ahead of it).
test(direct_pass_against_known_interceptor) :-
    online(2, figure8, [at(0, set(oppBelief(opp(1)), [intercept-1.0]))], play_soccer,
           Status, Executed, Lines),
    assertion(Status == done),
    Executed = [directPass(2, 3, pass_NORMAL), getOpen(2, [X, _])],
    assertion(X > -24.5),                       % past the opponent, at x = -24.5
    assertion(has_line(Lines, "PLANNED DIRECT PASS.")).

%   Not knowing the opponents, with the double pass blocked (under the
%   prior, 0.17) and the direct pass certain: the direct pass.
test(direct_pass_when_blocked) :-
    online(2, figure8_blocked, [], play_soccer, Status, Executed, Lines),
    assertion(Status == done),
    assertion(Executed = [directPass(2, 3, pass_NORMAL)|_]),
    assertion(has_line(Lines, "PLANNED DIRECT PASS.")),
    assertion(\+ has_line(Lines, "PLANNED DOUBLE PASS.")).

%   Every pass is lost and keeping the ball is not: the ball holder keeps
%   it (and a pass that is sure to fail is never chosen).
test(hold_when_every_pass_fails) :-
    online(2, figure8, [at(0, set(oppBelief(opp(1)), [intercept-1.0])),
                        at(0, set(oppBelief(opp(2)), [intercept-1.0])),
                        at(0, set(playerPos(opp(2)), decay([-25.0, -9.5], [0.0, 0.0], 0, 0.4)))],
           play_soccer, _, Executed, Lines),
    assertion(Executed = [holdBall(2, 3)|_]),
    assertion(has_line(Lines, "PLANNED HOLD.")).

%   Three interceptors: 7.6 m in front of the ball holder, 9 m beside it
%   and on the way to the partner, after four holds in a row. No pass
%   keeps the ball, and another hold is worth little (a stalemate must
%   end); a dribble away from them keeps it (dribble_targets/3). (Nearer,
%   5.5 m in front, the interceptor runs at the ball through the
%   dribble's placing kick and wins the slow ball.)
test(dribble_when_trapped) :-
    online(2, figure8, [at(0, set(holdsInRow, 4)),
                        at(0, set(oppBelief(opp(1)), [intercept-1.0])),
                        at(0, set(playerPos(opp(1)), decay([-20.0, -2.33], [0.0, 0.0], 0, 0.4))),
                        at(0, set(oppBelief(opp(2)), [intercept-1.0])),
                        at(0, set(playerPos(opp(2)), decay([-27.6, 6.67], [0.0, 0.0], 0, 0.4))),
                        at(0, set(oppBelief(opp(3)), [intercept-1.0])),
                        at(0, set(playerPos(opp(3)), decay([-24.0, -9.0], [0.0, 0.0], 0, 0.4)))],
           play_soccer, _, Executed, Lines),
    assertion(has_line(Lines, "PLANNED DRIBBLE.")),
    Executed = [dribbleKick(2, [X, _], End), intercept(2)|_],
    assertion(End =:= 0.3),
    assertion(X < -27.6).                       % away from them: back

%   The opponent turns out to mark the partner while it holds the ball: the
%   monitor's next projection of the rest falls below 0.3 and the double
%   pass is abandoned before the pass back.
test(monitor_abandons_plan) :-
    online(3, figure8, [ at(0, set(oppBelief(opp(1)), [press-1.0])),
                         at(8, set(oppBelief(opp(1)), [mark(3)-1.0])) ],
           play_soccer, Status, Executed, Lines),
    assertion(Status == done),
    assertion(has_line(Lines, "PLANNED DOUBLE PASS.")),
    assertion(has_line(Lines, "PLAN ABORTED.")),
    assertion(\+ memberchk(kickTo(3, _, _), Executed)).

:- end_tests(ranked_choice).

% ---------------------------------------------------------------------------
% The server's parameters: installed from the body, every model follows.

:- begin_tests(server_params, [cleanup(use_server_params(_{}))]).

test(defaults_are_rcssserver_s) :-
    use_server_params(_{}),
    soccer_param(ball_decay, D), assertion(D =:= 0.94),
    soccer_param(kickable_distance, K), assertion(abs(K - 1.085) < 1e-9),
    soccer_param(player_accel, A), assertion(abs(A - 0.6) < 1e-9).

test(models_follow_installed_params) :-
    use_server_params(_{ball_decay: 0.9, kickable_margin: 0.8, pitch_length: 100.0}),
    soccer_param(kickable_distance, K), assertion(abs(K - 1.185) < 1e-9),
    pass_speed(10.0, 1.0, S), assertion(abs(S - 2.0) < 1e-9),
    decay_at(decay([0.0, 0.0], [1.0, 0.0], 0, 0.9), 2, [X, _], _),
    assertion(abs(X - 1.9) < 1e-9),
    opp_goal(G), assertion(G == [50.0, 0.0]),
    use_server_params(_{}),
    soccer_param(ball_decay, D), assertion(D =:= 0.94).

test(unknown_names_ignored_non_numbers_refused, [error(type_error(number, fast))]) :-
    use_server_params(_{synch_mode: 1, ball_decay: fast}).

:- end_tests(server_params).

% ---------------------------------------------------------------------------
% The kick model: how many kicks the body needs for a wanted speed.

:- begin_tests(kick_model).

%   The ball 0.7 m straight ahead: 2.7 x (1 - 0.25 x 0.315/0.7) = 2.40.
test(reach_straight_ahead) :-
    kick_reach([0.0, 0.0], 0.0, [0.7, 0.0], S),
    assertion(abs(S - 2.39625) < 1e-6).

%   The same ball behind a player facing away: 2.7 x 0.6375 = 1.72.
test(reach_behind) :-
    kick_reach([0.0, 0.0], 180.0, [0.7, 0.0], S),
    assertion(abs(S - 1.72125) < 1e-6).

%   A pass back of 16 m at 0.8 m/cycle needs 1.76 m/cycle: one kick for a
%   player facing it with the ball on that side, a placing kick first for
%   one facing away, three kicks for a speed not even a placed ball allows.
test(kicks_for_speed) :-
    kick_cycles([0.0, 0.0], 180.0, [-0.7, 0.0], [-16.0, 0.0], 1.76, K1),
    assertion(K1 == 1),
    kick_cycles([0.0, 0.0], 0.0, [-0.7, 0.0], [-16.0, 0.0], 1.76, K2),
    assertion(K2 == 2),
    kick_cycles([0.0, 0.0], 0.0, [-0.7, 0.0], [-16.0, 0.0], 2.9, K3),
    assertion(K3 == 3),
    kick_cycles([0.0, 0.0], none, [0.7, 0.0], [16.0, 0.0], 1.5, K4),
    assertion(K4 == 1).

:- end_tests(kick_model).
