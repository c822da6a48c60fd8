/*  The soccer domain at three granularities: the projection benchmarks of
    the ICPGolog paper's section 5 (Figure 10).

    This file includes the soccer domain (domain/soccer/soccer.pl) and adds
    what the finer models need. The four tasks (bench_tasks.pl) are written
    once, over the building blocks b_*(G, ...) below, whose granularity G
    is one of

      coarse  the soccer domain's own abilities: kickTo/directPass start a
              decaying ball motion (a continuous fluent), an opponent's run
              is one exogenous action with a run/4 model, moveToPos one
              action; waitFor jumps straight to the cycle where something
              happens;
      middle  the ball is still a continuous fluent (kicked with kickTo,
              passes too), but every moving
              player acts once per server cycle with dashToPoint(P, Pos)
              (turn if it faces away, else dash towards Pos), re-deciding
              its target every cycle; waitFor passes one cycle at a time;
      fine    no continuous change at all: the server's one-cycle commands
              kick(P, Power, Dir), dash(P, Power), turn(P, Moment), chosen
              by the program every cycle, and the server's own step
              serverCycle, which moves the ball and every player by one
              cycle of rcssserver's motion (pos += vel, vel *= decay). It
              runs as the lowest-priority process of a pconc, so it steps
              exactly when every player has issued its command for the
              cycle. Positions are constant(Pos) models set by serverCycle.

    Conventions as in soccer.pl: teammates are numbers, opponents opp(N),
    positions [X,Y] in metres, one time unit one server cycle. kick/3 takes
    an absolute direction in degrees (the server's is relative to the
    body: the basic agent converts); its power rate ignores the direction
    difference term of rcssserver (the ball lies in front of the kicker).
*/

:- include('../soccer/soccer.pl').

% ===========================================================================
% Fluents of the finer models

%  The cycle counter of the fine model (its clock: `now` stays put there).
prim_fluent(cyc).
initial_val(cyc, 0).

%  Velocities of the fine model (at middle and coarse they are part of the
%  continuous models).
prim_fluent(ballVel).
initial_val(ballVel, [0.0, 0.0]).
prim_fluent(playerVel(P)) :- player(P).
initial_val(playerVel(P), [0.0, 0.0]) :- player(P).

%  The time (middle: now, fine: cyc) of a player's last one-cycle command.
prim_fluent(actedAt(P)) :- player(P).
initial_val(actedAt(P), -1) :- player(P).

%  The objects serverCycle moves (set by the start state).
prim_fluent(benchMovers).
initial_val(benchMovers, []).

%  The fine model's plan has ended: the server process stops.
prim_fluent(planDone).
initial_val(planDone, false).

data_functor(chase/1).
data_functor(mark/1).

% ===========================================================================
% Actions of the finer models

%  middle: one cycle of running towards Pos (UvA Trilearn's dashToPoint).
prim_action(dashToPoint(_P, _Pos)).
poss(dashToPoint(_, _), true).
causes_val(dashToPoint(P, Pos), playerPos(P), M, prolog(bench_mid_dash(P, Pos, M, _))).
causes_val(dashToPoint(P, Pos), playerDir(P), D, prolog(bench_mid_dash(P, Pos, _, D))).
causes_val(dashToPoint(P, _), actedAt(P), now, true).

%  fine: the soccer server's commands, valid for one cycle each.
prim_action(kick(_P, _Power, _Dir)).
poss(kick(P, _, _), isBallKickable(P)).
causes_val(kick(P, Pw, Dir), ballVel, V, prolog(bench_kick_vel(P, Pw, Dir, V))).
causes_val(kick(P, _, _), kickable(P), false, true).
causes_val(kick(P, _, _), ballOwner(P), false, true).
causes_val(kick(P, _, _), lastKicker, P, true).
causes_val(kick(P, _, _), actedAt(P), cyc, true).

prim_action(dash(_P, _Power)).
poss(dash(_, _), true).
causes_val(dash(P, Pw), playerVel(P), V, prolog(bench_dash_vel(P, Pw, V))).
causes_val(dash(P, _), actedAt(P), cyc, true).

prim_action(turn(_P, _Moment)).
poss(turn(_, _), true).
causes_val(turn(P, M), playerDir(P), D, prolog(bench_turn_dir(P, M, D))).
causes_val(turn(P, _), actedAt(P), cyc, true).

%  fine: the server's simulation step (an exogenous action of the world).
exog_action(serverCycle).
poss(serverCycle, true).
causes_val(serverCycle, ballPos, constant(Pos), prolog(bench_ball_step(Pos, _))).
causes_val(serverCycle, ballVel, V, prolog(bench_ball_step(_, V))).
causes_val(serverCycle, playerPos(P), constant(Pos), prolog(bench_player_step(P, Pos, _))).
causes_val(serverCycle, playerVel(P), V, prolog(bench_player_step(P, _, V))).
causes_val(serverCycle, cyc, cyc + 1, true).

%  An opponent taking the ball stops it (the fine model's velocity too).
causes_val(interceptBall(_), ballVel, [0.0, 0.0], true).

%  coarse: an opponent's whole run, one action with a run/4 model.
exog_action(oppRun(_Opp, _Mode)).
poss(oppRun(_, _), true).
causes_val(oppRun(O, Mode), playerPos(O), run(playerPos(O), Pos, D, now),
           prolog(bench_coarse_run(O, Mode, Pos, D))).

%  The free position of the double pass, computed here (not by the soccer
%  domain's look_for_free_space, which follows the basic agent and may
%  change): 7 m beyond the opponent closest to Own, towards the
%  opponent's goal, on Own's lane pushed away from that opponent by half
%  their lateral offset.
prim_action(benchFreeSpace(_Own)).
poss(benchFreeSpace(_), true).
causes_val(benchFreeSpace(Own), freePos, Pos, prolog(bench_free_pos(Own, Pos))).
actor(benchFreeSpace(_), none).

%  coarse: the opponent gives up its run where it is (the finer models
%  stop issuing dashes instead).
exog_action(oppHalt(_Opp)).
poss(oppHalt(_), true).
causes_val(oppHalt(O), playerPos(O), decay(playerPos(O), [0.0, 0.0], now, 0.4), true).

prim_action(endPlan).
poss(endPlan, true).
causes_val(endPlan, planDone, true, true).
actor(endPlan, none).

% ===========================================================================
% Definitions

def(b_clock(fine), cyc).
def(b_clock(middle), now).
def(b_clock(coarse), now).

%  The player has issued its command of this cycle and the cycle is over.
def(b_tick(fine, P), cyc > actedAt(P)).
def(b_tick(middle, P), now >= actedAt(P) + 1).

%  No projection looks further than 80 cycles.
def(b_timeout(G), b_clock(G) >= 80).

%  A chasing opponent stops: it reaches the ball, the receiver gets it, the
%  ball is in the goal or someone else has it.
def(b_stop(G, O, Recv, M),
    or([opp_reaches_ball(O, M), ball_near_player(Recv), goal_reached,
        ball_lost, b_timeout(G)])).

def(b_arrived(G, P, Pos),
    or([dist(playerPos(P), Pos) =< 1.0, ball_near_player(P), ball_lost,
        b_timeout(G)])).

def(b_received(G, P), or([ball_near_player(P), ball_far(P), b_timeout(G)])).

% ===========================================================================
% Building blocks, one per granularity

%  Procedures have one clause each: the granularity is chosen by if(G = ...)
%  (G is a constant atom, so the test is a cheap comparison).

%  The world around a plan: at fine the server steps whenever every other
%  process waits for the next cycle.
proc(b_world(G, Main),
     if(G = fine,
        pconc([Main, endPlan], while(and(planDone = false, cyc < 80), serverCycle)),
        Main)).

%  A kick of the ball to Target, arriving with speed End.
proc(b_kick(G, P, Target, End),
     if(G = fine,
        pi(Pw, pi(Dir, [ ?(prolog(bench_kick_params(P, Target, End, Pw, Dir))),
                         kick(P, Pw, Dir) ])),
        kickTo(P, Target, End))).

%  A direct pass to teammate T: the ability directPass at coarse, a kick
%  to T's position arriving at 1 m/cycle (pass_NORMAL's speed) below.
proc(b_pass(G, P, T),
     if(G = coarse,
        directPass(P, T, pass_NORMAL),
        b_kick(G, P, playerPos(T), 1.0))).

%  Waiting for a pass: the receiver stands still until the ball is at its
%  feet or gone.
proc(b_receive(G, P), waitFor(b_received(G, P))).

%  An opponent O behaving by Mode (chase(M): intercept with the model M of
%  Figure 7; mark(T): run to the receiver T; stay) until it reaches the ball
%  or the pass is over; it takes the ball if it reaches it first. M gives
%  its reach. coarse: the whole run is one action; middle and fine: one
%  command per cycle towards a target recomputed every cycle.
proc(b_opponent(G, O, Mode, Recv, M),
     if(neg(O = nil),
        [ if(Mode = stay,
             waitFor(b_stop(G, O, Recv, M)),
             if(G = coarse,
                [ oppRun(O, Mode), waitFor(b_stop(G, O, Recv, M)),
                  if(neg(opp_reaches_ball(O, M)), oppHalt(O)) ],
                [ b_react(G, O, Mode, Recv, M),
                  while(neg(b_stop(G, O, Recv, M)),
                        [ b_step(G, O, Mode), waitFor(b_tick(G, O)) ]) ])),
          b_take(O, Recv, M) ])).

proc(b_take(O, Recv, M),
     if(and([opp_reaches_ball(O, M), neg(ball_near_player(Recv)),
             neg(goal_reached), neg(ball_lost)]),
        interceptBall(O))).

%  The slow model reacts three cycles late.
proc(b_react(G, O, Mode, Recv, M),
     if(Mode = chase(2),
        pi(T0, [ ?(prolog(bench_clock(G, T0))),
                 waitFor(or(b_clock(G) >= T0 + 3, b_stop(G, O, Recv, M))) ]))).

%  One cycle of an opponent's run: the target is recomputed every cycle.
%  (The loops wait for the next cycle only, b_tick, and test their end
%  condition at the cycle boundary: waiting for or(b_tick, b_stop) would
%  make every cycle search ahead for b_stop's earliest time.)
proc(b_step(G, O, Mode),
     pi(Pos, [ ?(prolog(bench_target(O, Mode, Pos))), b_move(G, O, Pos) ])).

proc(b_move(G, P, Pos),
     if(G = middle,
        dashToPoint(P, Pos),
        if(prolog(bench_facing(P, Pos)),
           pi(Pw, [ ?(prolog(bench_dash_power(P, Pos, Pw))), dash(P, Pw) ]),
           pi(Mo, [ ?(prolog(bench_turn_moment(P, Pos, Mo))), turn(P, Mo) ])))).

%  A teammate running to Pos (the ball holder to the free position).
proc(b_run(G, P, Pos),
     if(G = coarse,
        moveToPos(P, Pos),
        while(neg(b_arrived(G, P, Pos)),
              [ b_move(G, P, Pos), waitFor(b_tick(G, P)) ]))).

% ===========================================================================
% Prolog helpers of the escapes

bench_clock(G, T) :- val(b_clock(G), T).

%   Position and velocity of the ball and of a player now, whatever the
%   granularity's representation.
bench_ball_kin(Pos, Vel) :-
    ll(ballPos, M),
    bench_kin(M, ballVel, Pos, Vel).

bench_player_kin(P, Pos, Vel) :-
    ll(playerPos(P), M),
    bench_kin(M, playerVel(P), Pos, Vel).

bench_kin(decay(P0, V0, T0, D), _, Pos, Vel) :- !,
    now(T),
    decay_at(decay(P0, V0, T0, D), T, Pos, Vel).
bench_kin(constant(Pos), VelF, Pos, Vel) :- !,
    ( catch(val(VelF, Vel0), _, fail) -> Vel = Vel0 ; Vel = [0.0, 0.0] ).
bench_kin(M, _, Pos, [0.0, 0.0]) :-
    now(T),
    run_at(M, T, Pos).

bench_angle([X, Y], Deg) :- Deg is atan2(Y, X) * 180 / pi.

bench_norm_angle(A0, A) :-
    A1 is A0 - 360 * round(A0 / 360),
    A = A1.

%   The point an opponent runs to in this cycle.
bench_target(O, chase(M), Pos) :- !,
    bench_player_kin(O, OPos, _),
    bench_ball_kin(BPos, BVel),
    opponent_model(M, _, Reach, _),
    findall(B, ( between(1, 60, K),
                 decay_at(decay(BPos, BVel, 0, 0.94), K, B, _) ), Path),
    bench_in_field(Path, InField),
    (   nth1(K, InField, Ball),
        dash_distance(K, Run),
        vec_dist(OPos, Ball, D),
        D =< Reach + Run
    ->  Pos = Ball
    ;   last([BPos|InField], Pos)
    ).
bench_target(_, mark(T), Pos) :-
    bench_player_kin(T, TPos, _),
    bench_ball_kin(BPos, _),
    vec_sub(BPos, TPos, D),
    vec_unit(D, U),
    vec_add(TPos, U, Pos).

%   The ball's path up to where it leaves the field (nobody runs behind
%   the goal line for it).
bench_in_field([], []).
bench_in_field([[X, Y]|Ps], In) :-
    (   abs(X) =< 52.5, abs(Y) =< 34.0
    ->  In = [[X, Y]|In1], bench_in_field(Ps, In1)
    ;   In = []
    ).

%   coarse: the whole run of the opponent, as the soccer domain's
%   opponent models compute it.
bench_coarse_run(O, chase(M), Pos, D) :- !,
    opp_intercept_run(O, M, Pos, D).
bench_coarse_run(O, mark(T), Pos, 1) :-
    bench_target(O, mark(T), Pos).

%   middle: dashToPoint turns when the player faces more than 10 degrees
%   away from Pos, else dashes at full power towards it (less when Pos
%   is nearer than one dash).
bench_mid_dash(P, Pos0, decay(P0, V1, T, 0.4), Dir) :-
    val(Pos0, Pos),
    now(T),
    bench_player_kin(P, P0, V0),
    vec_sub(Pos, P0, Way),
    bench_angle(Way, Want),
    ( catch(val(playerDir(P), Dir0), _, fail), number(Dir0) -> true ; Dir0 = Want ),
    bench_norm_angle(Want - Dir0, Diff),
    (   abs(Diff) > 10
    ->  V1 = V0, Dir = Want
    ;   vec_norm(Way, L),
        A is min(0.6, L),
        vec_unit(Way, U),
        vec_scale(A, U, Acc),
        vec_add(V0, Acc, V1),
        Dir = Want
    ).

%   fine: the commands' effects.
bench_facing(P, Pos0) :-
    val(Pos0, Pos),
    bench_player_kin(P, P0, _),
    vec_sub(Pos, P0, Way),
    (   vec_norm(Way, L), L < 0.5
    ->  true
    ;   bench_angle(Way, Want),
        val(playerDir(P), Dir),
        bench_norm_angle(Want - Dir, Diff),
        abs(Diff) =< 10
    ).

bench_dash_power(P, Pos0, Pw) :-
    val(Pos0, Pos),
    bench_player_kin(P, P0, _),
    vec_dist(Pos, P0, L),
    Pw is min(100.0, L / 0.006).

bench_turn_moment(P, Pos0, M) :-
    val(Pos0, Pos),
    bench_player_kin(P, P0, V),
    vec_sub(Pos, P0, Way),
    bench_angle(Way, Want),
    val(playerDir(P), Dir),
    bench_norm_angle(Want - Dir, Diff),
    vec_norm(V, Speed),
    M is max(-180.0, min(180.0, Diff * (1 + 5 * Speed))).

bench_turn_dir(P, M, Dir) :-
    val(playerDir(P), Dir0),
    bench_player_kin(P, _, V),
    vec_norm(V, Speed),
    bench_norm_angle(Dir0 + M / (1 + 5 * Speed), Dir).

bench_dash_vel(P, Pw, V) :-
    bench_player_kin(P, _, V0),
    val(playerDir(P), Dir),
    A is Pw * 0.006,
    R is Dir * pi / 180,
    AX is A * cos(R), AY is A * sin(R),
    vec_add(V0, [AX, AY], V).

%   The kick power rate at the ball's distance from the kicker.
bench_kick_eff(P, Eff) :-
    bench_player_kin(P, PPos, _),
    bench_ball_kin(BPos, _),
    vec_dist(PPos, BPos, D),
    Edge is max(0.0, D - 0.385),
    Eff is max(0.1, 1 - 0.25 * Edge / 0.7).

bench_kick_params(P, Target0, End, Pw, Dir) :-
    val(Target0, Target),
    bench_ball_kin(BPos, BVel),
    pass_velocity(BPos, Target, End, Want),
    vec_sub(Want, BVel, Delta),
    vec_norm(Delta, Need),
    bench_kick_eff(P, Eff),
    Pw is min(100.0, Need / (0.027 * Eff)),
    bench_angle(Delta, Dir).

bench_kick_vel(P, Pw, Dir, V) :-
    bench_ball_kin(_, V0),
    bench_kick_eff(P, Eff),
    S is Pw * 0.027 * Eff,
    R is Dir * pi / 180,
    KX is S * cos(R), KY is S * sin(R),
    vec_add(V0, [KX, KY], V1),
    vec_norm(V1, N),
    (   N > 3.0 -> vec_scale(3.0 / N, V1, V) ; V = V1 ).

bench_ball_step(Pos, Vel) :-
    bench_ball_kin(P0, V0),
    vec_add(P0, V0, Pos),
    vec_scale(0.94, V0, Vel).

bench_player_step(P, Pos, Vel) :-
    val(benchMovers, Ms),
    member(P, Ms),
    bench_player_kin(P, P0, V0),
    vec_add(P0, V0, Pos),
    vec_scale(0.4, V0, Vel).

%   The opponent closest to the way of the ball to Target (nil if none).
bench_way_opp(Target0, Opp) :-
    val(Target0, Target),
    bench_ball_kin(From, _),
    closest_opp_to_segment(From, Target, Opp).

bench_way_opp_to_player(T, Opp) :-
    bench_way_opp(playerPos(T), Opp).

bench_free_pos(Own, Pos) :-
    bench_player_kin(Own, [OX, OY], _),
    findall(D-P, ( opponent(O), known_pos(O, P), vec_dist([OX, OY], P, D) ), L),
    (   keysort(L, [_-[PX, PY]|_])
    ->  X is max(OX, PX) + 7.0,
        Y is OY + 0.5 * (OY - PY)
    ;   X is OX + 8.0, Y = OY
    ),
    clamp_to_field([X, Y], Pos).

%   A shot at Corner: the goalie and the field opponent closest to the
%   ball's path.
bench_shot_opps(Corner, G, O) :-
    goalie(G),
    bench_ball_kin(From, _),
    findall(D-X, ( opponent(X), X \== G, known_pos(X, XP),
                   segment_dist(From, Corner, XP, D) ), L),
    (   keysort(L, [_-O0|_]) -> O = O0 ; O = nil ).

% ===========================================================================
% The four tasks of Figure 10, one option each (the driver projects every
% option of a task and picks the most probable)

%  GoalShot: a shot at Corner while the goalie and the opponent closest to
%  the ball's path are simulated concurrently. Success: goal_reached.
proc(bench_goal_shot(G, Own, Corner),
     b_world(G, [ b_kick(G, Own, Corner, 1.4),
                  pi(K, pi(O, [ ?(prolog(bench_shot_opps(Corner, K, O))),
                                pconc([ b_opponent(G, K, chase(1), Own, 1),
                                        b_opponent(G, O, chase(1), Own, 1),
                                        waitFor(or([goal_reached, ball_lost,
                                                    b_timeout(G)])) ]) ])) ])).

%  DirectPass: a direct pass to T with the opponent closest to the pass
%  way trying to reach it. Success: has_ball(T).
proc(bench_direct_pass(G, Own, T),
     b_world(G, [ pi(O, [ ?(prolog(bench_way_opp_to_player(T, O))),
                          b_pass(G, Own, T),
                          pconc(b_opponent(G, O, chase(1), T, 1),
                                b_receive(G, T)) ]) ])).

%  DirectPassWithPO: the same with the opponent choosing among four
%  behaviours: intercept (model 1, 0.4), intercept late and slow (model 2,
%  0.3), run to the receiver (0.2), stay (0.1).
proc(bench_direct_pass_po(G, Own, T),
     b_world(G, [ pi(O, [ ?(prolog(bench_way_opp_to_player(T, O))),
                          b_pass(G, Own, T),
                          pconc(b_po_opponent(G, O, T), b_receive(G, T)) ]) ])).

proc(b_po_opponent(G, O, T),
     prob(0.4, b_opponent(G, O, chase(1), T, 1),
          prob(0.5, b_opponent(G, O, chase(2), T, 2),
               prob(0.6666666666666666, b_opponent(G, O, mark(T), T, 1),
                    b_opponent(G, O, stay, T, 1))))).

%  DoublePass with partner T (Figure 5): Own passes to T and runs to the
%  free position, T plays the ball back there; the opponent closest to
%  each pass way intercepts. Both players compute this from the ball
%  holder's view (Own). Success: has_ball(Own).
proc(bench_double_pass(G, Own, T),
     b_world(G, [ benchFreeSpace(Own),
                  pi(O1, [ ?(prolog(bench_way_opp_to_player(T, O1))),
                           b_pass(G, Own, T),
                           pconc([ pconc(b_receive(G, T),
                                         b_opponent(G, O1, chase(1), T, 1)),
                                   if(isBallKickable(T),
                                      [ b_kick(G, T, freePos, 0.8),
                                        pi(O2, [ ?(prolog(bench_way_opp(freePos, O2))),
                                                 b_opponent(G, O2, chase(1), Own, 1) ]) ]) ],
                                 [ b_run(G, Own, freePos),
                                   b_receive(G, Own) ]) ]) ])).
