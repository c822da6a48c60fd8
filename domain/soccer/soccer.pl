/*  The soccer domain of the ICPGolog paper

    Dylla, Ferrein, Lakemeyer: "Specifying multirobot coordination in
    ICPGolog -- from simulation towards real robots", section 4.1 and
    Figures 2-7. The declarations and procedures follow the paper's
    figures; docs/DOMAIN.md says where and why they differ.

    A plain domain file for the interpreter (docs/INTERPRETER.md section 2):

        interpreter/icpgolog check domain/soccer/soccer.pl

    Names: teammates are their uniform numbers (2, 3), opponents opp(N);
    positions are [X,Y] in metres in the team's own coordinates (the
    opponent's goal at x = +52.5); one time unit is one server cycle.
    The world (docs/ENVIRONMENT.md) reports ballPos and playerPos(P) as
    decay/4 models, kickable(P), ballOwner(P), play-mode changes and the
    exogenous ballKicked(P) / passReceived(P).

    How an action takes time: an action is instantaneous; `ends_when(A, C)`
    makes the program wait until C holds after A, in projection (under the
    models below) and on-line (in the world, for the agent's own abilities
    and for a teammate's alike). Actions with `actor(A, none)` are the
    agent's own bookkeeping: never sent to the body, effects applied by
    every agent that runs them.
*/

:- use_module(soccer_models).
:- use_module(opponent_belief).
:- use_module(soccer_trace).         % the soccer lines of the human trace

% ===========================================================================
% Who plays

player(N) :- between(1, 11, N).
player(opp(N)) :- between(1, 11, N).

teammate(N) :- between(1, 11, N).
opponent(opp(N)) :- between(1, 11, N).

data_functor(opp/1).

% ===========================================================================
% Section 4.1: the declarations of the paper

%  (1) Does the agent see the ball?
prim_fluent(seeBall).
initial_val(seeBall, true).

%  (2)-(5) The server's play mode, changed by the exogenous changePlaymode
%  only when the mode is legal. modeChanges counts the changes (Figure 2's
%  branches use it to notice the next change).
prim_fluent(playmode).
initial_val(playmode, before_kick_off).
exog_action(changePlaymode(_PM)).
poss(changePlaymode(_), true).
causes_val(changePlaymode(PM), playmode, PM, legal(PM)).
causes_val(changePlaymode(PM), modeChanges, modeChanges + 1, legal(PM)).

def(legal(PM), prolog(legal_playmode(PM))).

prim_fluent(modeChanges).
initial_val(modeChanges, 0).
prim_fluent(modeChangesSeen).
initial_val(modeChangesSeen, 0).
prim_action(noteModeChange).
poss(noteModeChange, true).
causes_val(noteModeChange, modeChangesSeen, modeChanges, true).

%  (6)-(8) The pass partner. search_next_Passpartner(Own) gives the next
%  teammate that Own can see, nearest first, and nil after the last one
%  (Figure 4 loops over them). The paper declares it a sensing action of
%  Own; here every agent computes it from its own world model (the
%  teammate must find the same partner without being told), so it is a
%  bookkeeping action with a computed effect.
prim_fluent(passPartner).
initial_val(passPartner, nil).
prim_action(search_next_Passpartner(_Own)).
poss(search_next_Passpartner(_), true).
causes_val(search_next_Passpartner(Own), passPartner, P,
           prolog(next_pass_partner(Own, P))).
prim_action(initializePassPartner).
poss(initializePassPartner, true).
causes_val(initializePassPartner, passPartner, nil, true).

%  (9), (13), (14) The ball's position: continuous; the world reports it
%  every cycle as the server's decaying motion, kicks change it in
%  projection.
cont_fluent(ballPos).
initial_ll(ballPos, constant([0.0, 0.0])).

%  The players, as the world reports them.
cont_fluent(playerPos(P)) :- player(P).
prim_fluent(playerDir(P)) :- player(P).
prim_fluent(ballOwner(P)) :- player(P).
prim_fluent(kickable(P)) :- player(P).
prim_fluent(score).
initial_val(score, [0, 0]).

%  Who kicked the ball last: a pass is received from somebody else.
prim_fluent(lastKicker).
initial_val(lastKicker, nil).
exog_action(ballKicked(_P)).
poss(ballKicked(_), true).
causes_val(ballKicked(P), lastKicker, P, true).

exog_action(passReceived(_P)).
poss(passReceived(_), true).
causes_val(passReceived(P), kickable(P), true, true).

%  The opponent closest to the way of a pass to P: set for every teammate P
%  whenever the ball is kicked (the paper's closestOppToPass(P), used by the
%  opponent models of Figures 5 and 7 when the pass is under way).
prim_fluent(closestOppToPass(P)) :- teammate(P).
prim_fluent(closestOppToShot).
initial_val(closestOppToShot, nil).
prim_fluent(oppGoalie).
initial_val(oppGoalie, nil).

%  (10)-(12) The direct pass: possible for the ball holder to a teammate it
%  sees. The ball starts to roll towards the recipient (the server's
%  decaying motion, arriving with the speed of the pass mode). Who owns the
%  ball afterwards (the paper's `not(passIntercepted(X,Y))`) is decided
%  where the ball is received or intercepted: receivePass and the
%  opponent models race for it.
prim_action(directPass(_Sender, _Recipient, _Mode)).
poss(directPass(X, Y, _), and(isBallKickable(X), seePlayer(Y))).
causes_val(directPass(X, Y, Mode), ballPos, decay(ballPos, V, now + D, Dec),
           prolog((pass_kick(X, Y, Mode, V, D), soccer_param(ball_decay, Dec)))).
causes_val(directPass(X, _, _), kickable(X), false, true).
causes_val(directPass(X, _, _), ballOwner(X), false, true).
causes_val(directPass(X, _, _), lastKicker, X, true).
causes_val(directPass(_, _, _), closestOppToPass(T), O, prolog(closest_opp_to_pass(T, O))).
ends_when(directPass(X, Y, _), or(ball_left(X), ball_far(Y))).

%  The other abilities of the basic agent used here.
prim_action(kickTo(_P, _Pos, _EndSpeed)).
poss(kickTo(P, _, _), isBallKickable(P)).
%  The ball of a kickTo and of a dribble's kick (dribbleKick): the body's
%  kickTo either way.
causes_val(A, ballPos, decay(ballPos, V, now + D, Dec),
           prolog((kick_to(P, Pos, End, V, D), soccer_param(ball_decay, Dec)))) :-
    body_kick(A, P, Pos, End).
causes_val(A, kickable(P), false, true) :- body_kick(A, P, _, _).
causes_val(A, ballOwner(P), false, true) :- body_kick(A, P, _, _).
causes_val(A, lastKicker, P, true) :- body_kick(A, P, _, _).
causes_val(kickTo(_, _, _), closestOppToPass(T), O, prolog(closest_opp_to_pass(T, O))).
body_kick(kickTo(P, Pos, End), P, Pos, End).
body_kick(dribbleKick(P, Pos, End), P, Pos, End).
ends_when(kickTo(P, _, _), ball_left(P)).

prim_action(goalShot(_P)).
poss(goalShot(P), isBallKickable(P)).
causes_val(goalShot(_), ballPos, decay(ballPos, V, now + D, Dec),
           prolog((goal_shot_kick(V, D), soccer_param(ball_decay, Dec)))).
causes_val(goalShot(P), kickable(P), false, true).
causes_val(goalShot(P), ballOwner(P), false, true).
causes_val(goalShot(P), lastKicker, P, true).
causes_val(goalShot(_), closestOppToShot, O, prolog(closest_opp_to_shot(O))).
causes_val(goalShot(_), oppGoalie, G, prolog(goalie(G))).
ends_when(goalShot(P), ball_left(P)).

prim_action(moveToPos(_P, _Pos)).
poss(moveToPos(_, _), true).
causes_val(moveToPos(P, Pos), playerPos(P), run(S, Pos, D, now),
           prolog(run_start(P, Pos, D, S))).
causes_val(moveToPos(P, Pos), playerDir(P), Dir, prolog(facing(P, Pos, Dir))).
ends_when(moveToPos(P, Pos),
          or([dist(playerPos(P), Pos) =< 1.0, ball_near_player(P), kickable(P), ball_lost])).

%  getOpen(P, Pos): P runs towards Pos, where a pass can reach it, while a
%  teammate holds the ball; nobody waits for it to get there (the body
%  runs until its next ability), so the hold's decision loop goes on.
prim_action(getOpen(_P, _Pos)).
poss(getOpen(_, _), true).
causes_val(getOpen(P, Pos), playerPos(P), run(S, Pos, D, now),
           prolog(run_start(P, Pos, D, S))).
causes_val(getOpen(P, Pos), playerDir(P), Dir, prolog(facing(P, Pos, Dir))).
ends_when(getOpen(_, _), true).

prim_action(receivePass(_P)).
poss(receivePass(_), true).
causes_val(receivePass(P), playerPos(P), M,
           and(neg(lastKicker = P), prolog(receive_run(P, M)))).
ends_when(receivePass(P), or([ball_near_player(P), kickable(P), ball_far(P)])).

prim_action(intercept(_P)).
poss(intercept(_), true).
causes_val(intercept(P), playerPos(P), run(S, Pos, D, now),
           prolog(intercept_run(P, Pos, D, S))).
causes_val(intercept(P), playerDir(P), Dir,
           prolog((own_intercept_point(P, Pos), facing(P, Pos, Dir)))).
ends_when(intercept(P), or([kickable(P), dist(ballPos, playerPos(P)) =< 1.0, ball_lost])).

prim_action(holdBall(_P)).
poss(holdBall(P), isBallKickable(P)).
%  holdBall(P, Cycles): keep the ball at the feet (until the next ability).
prim_action(holdBall(_P, _Cycles)).
poss(holdBall(P, _), isBallKickable(P)).
causes_val(holdBall(_, _), ballPos, constant(ballPos), true).
%  The body keeps that ball away from the nearest opponent, placing it
%  anew every cycle: an interceptor that re-aims at it stands off
%  (opp_move/5). Held towards a point (holdBall/3) it comes to rest there
%  and the player turns to face it: the interceptor closes in.
prim_fluent(ballKickedAbout).
initial_val(ballKickedAbout, false).
causes_val(holdBall(_, _), ballKickedAbout, true, true).
causes_val(holdBall(_, _, _), ballKickedAbout, false, true).
%  holdBall(P, Cycles, Toward): keep it on the side of the next kick, to
%  Toward (the basic agent's holdBall with a point), where one kick sends
%  it there.
prim_action(holdBall(_P, _Cycles, _Toward)).
poss(holdBall(P, _, _), isBallKickable(P)).
causes_val(holdBall(P, _, Toward), ballPos, constant(Pos), prolog(held_ball_pos(P, Toward, Pos))).
causes_val(holdBall(P, _, _), playerPos(P), constant(playerPos(P)), true).
causes_val(holdBall(P, _, _), kickable(P), true, true).
%  ... and turns the player to face Toward (the body's hold does, while no
%  opponent is near), so the next kick there has the most power.
causes_val(holdBall(P, _, Toward), playerDir(P), Dir, prolog(facing(P, Toward, Dir))).
causes_val(holdBall(_, _, _), playPhase, playPhase + 1, true).

%  look_for_free_space(Own, Partner) sets freePos: a free point behind the
%  opponent closest to Own, where Own can receive the pass back.
prim_fluent(freePos).
initial_val(freePos, nil).
prim_action(look_for_free_space(_Own, _Partner)).
poss(look_for_free_space(_, _), true).
causes_val(look_for_free_space(Own, Partner), freePos, Pos,
           prolog(free_position(Own, Partner, Pos))).

%  Bookkeeping of Figures 4 and 6.
prim_fluent(trySucceeded).
initial_val(trySucceeded, false).
prim_action(setTrySucceeded(_B)).
poss(setTrySucceeded(_), true).
causes_val(setTrySucceeded(B), trySucceeded, B, true).

prim_fluent(passFinished).
initial_val(passFinished, false).
prim_action(setPassFinished).
poss(setPassFinished, true).
causes_val(setPassFinished, passFinished, true, true).

%  A timer for wait(N) (Figure 2's `wait(1)`).
prim_fluent(timer).
initial_val(timer, 0).
prim_action(startTimer).
poss(startTimer, true).
causes_val(startTimer, timer, now, true).

%  The agent's own bookkeeping: not sent to the body.
actor(initializePassPartner, none).
actor(search_next_Passpartner(_), none).
actor(look_for_free_space(_, _), none).
actor(setTrySucceeded(_), none).
actor(setPassFinished, none).
actor(startTimer, none).
actor(noteModeChange, none).

% ===========================================================================
% What the world does in the models of Figures 5 and 7: only projections
% execute these (the receiver stops the ball, an opponent runs for it and
% takes it).

exog_action(oppIntercept(_Opp, _Model)).
poss(oppIntercept(_, _), true).
causes_val(oppIntercept(O, M), playerPos(O), run(playerPos(O), Pos, D, now),
           prolog(opp_intercept_run(O, M, Pos, D))).

exog_action(oppGuard(_Goalie)).
poss(oppGuard(_), true).
causes_val(oppGuard(G), playerPos(G), run(playerPos(G), Pos, 1, now),
           prolog(goalie_guard_run(Pos))).

exog_action(oppPress(_Opp)).
poss(oppPress(_), true).
causes_val(oppPress(O), playerPos(O), run(playerPos(O), Pos, 1, now),
           prolog(press_run(Pos))).

exog_action(interceptBall(_Opp)).
poss(interceptBall(_), true).
causes_val(interceptBall(O), kickable(O), true, true).
causes_val(interceptBall(O), ballOwner(O), true, true).
causes_val(interceptBall(_), ballPos, constant(ballPos), true).

% ===========================================================================
% Low-level model of a running player (a user model, docs/INTERPRETER.md
% section 5):
% run(P0, Target, Delay, T0) stands at P0 for Delay cycles (turning), then
% runs at full dash towards Target and stops there (soccer_models:run_at/3).
% Positions change only at whole cycles, so waitFor is exact on it.

ll_value(run(P0, Target, Delay, T0), T, Pos) :-
    run_at(run(P0, Target, Delay, T0), T, Pos).
ll_steps(run(_, _, Delay, T0), Phase, 1) :-
    Phase is T0 + Delay.

%  The paths the trace reports for the chosen projection (the paper's
%  setBallProj / setPlayerProj lines of Figure 9).
path_object(ball, ballPos).
path_object(P, playerPos(P)) :- player(P).

% ===========================================================================
% Definitions: conditions and expressions

def(isBallKickable(P), or(kickable(P), ball_near_player(P))).
def(has_ball(P), isBallKickable(P)).
def(seePlayer(P), prolog(sees_player(P))).

%  The ball is within stopping distance of P and came from somebody else.
def(ball_near_player(P), and(dist(ballPos, playerPos(P)) =< 1.0, lastKicker \= P)).
%  The ball has left the kicker P.
def(ball_left(P), dist(ballPos, playerPos(P)) > 2.0).
%  The ball is gone for P: an opponent has it, or it is far away.
def(ball_far(P), or(ball_lost, dist(ballPos, playerPos(P)) > 40)).
def(ball_lost, kickable(opp(_))).

%  The opponent models of Figure 7 reach the ball within reach(Model).
def(reach(1), R) :- soccer_param(kickable_distance, R).
def(reach(2), 0.8).
def(opp_reaches_ball(O, M), dist(ballPos, playerPos(O)) =< reach(M)).
def(goalie_reaches_ball(G), dist(ballPos, playerPos(G)) =< R) :-
    soccer_param(catch_reach, R).

%  Figure 8(c): the ball holder is near the free position.
def(near_free_position(P), dist(playerPos(P), freePos) =< 4.0).

%  The shot: the ball crosses the goal line between the posts.
def(goal_reached, and(x_of(ballPos) >= L, abs(y_of(ballPos)) =< W)) :-
    soccer_param(pitch_half_length, L), soccer_param(goal_half_width, W).
def(oppGoal, G) :- opp_goal(G).
def(shooting_range(P), dist(playerPos(P), oppGoal) =< 30).

%  The teammate that plays the ball: the one who has it, else the one that
%  gets there first. Both agents compute it from their own world model.
def(ball_holder(P), prolog(ball_holder(P))).

%  Section 4.1: "In a double pass situation an opponent is staying right
%  before our agent": within 8 m ahead, less than 30 degrees off the way to
%  the goal.
def(opponent_in_front(P), prolog(opponent_ahead(P))).

%  The referee has stopped the play.
def(play_stopped, and(neg(playmode = play_on), neg(playmode = before_kick_off))).

% ===========================================================================
% The procedures of Figures 2-7

%  Figure 2: the top level. One withCtrl branch per play mode, run by
%  prioritized concurrency; a branch is cut off as soon as its play mode
%  ends and another one takes over.
proc(soccer_agent,
     pconc([ withCtrl(playmode = before_kick_off, while(true, place_on_field)),
             withCtrl(playmode = play_on, while(true, play_soccer)),
             withCtrl(play_stopped, while(true, play_interrupted)) ])).

proc(place_on_field, wait(1)).

proc(play_interrupted,
     [ noteModeChange,
       print('PLAY INTERRUPTED BY THE REFEREE.'),
       waitFor(modeChanges > modeChangesSeen) ]).

proc(wait(N), [startTimer, waitFor(now >= timer + N)]).

%  Figure 3: selecting a behaviour. The first try that succeeds is
%  executed, the later ones are skipped. Own is the ball holder: both the
%  ball holder and its teammates run this from the ball holder's view.
%  The paper's selection, kept for comparison (run_scenario --proc
%  soccer_agent_figure3): a geometric gate decides whether double passes
%  are projected at all, and a fixed threshold decides each plan.
%  play_soccer (below) ranks every candidate by its projected success.
proc(play_soccer_figure3,
     pi(Own, [ ?(ball_holder(Own)),
               if(neg(has_ball(Own)), intercept(Own)),
               setTrySucceeded(false),
               try_goal_shot(Own),
               if(and(trySucceeded = false, opponent_in_front(Own)),
                  try_double_passes(Own)),
               if(trySucceeded = false, try_direct_passes(Own)),
               if(trySucceeded = false, keep_ball(Own)) ])).

proc(soccer_agent_figure3,
     pconc([ withCtrl(playmode = before_kick_off, while(true, place_on_field)),
             withCtrl(playmode = play_on, while(true, play_soccer_figure3)),
             withCtrl(play_stopped, while(true, play_interrupted)) ])).

proc(keep_ball(Own), [ if(has_ball(Own), holdBall(Own)), wait(1) ]).

%  Figure 4: evaluating double passes with each pass partner in turn.
proc(try_double_passes(Own),
     [ initializePassPartner,
       search_next_Passpartner(Own),
       while(and(neg(passPartner = nil), trySucceeded = false),
             if(pproj(has_ball(Own), try_double_pass(Own, passPartner)) >= 0.9,
                [ print('PLANNED DOUBLE PASS.'),
                  execute_double_pass(Own, passPartner) ],
                search_next_Passpartner(Own))) ]).

%  Figure 5: projecting one double pass, the opponent closest to each pass
%  way trying to intercept it. As section 4.2 describes it (Figure 8(b),
%  (c)), the partner holds the ball until the ball holder is near the free
%  position, and only then passes it back; the ball holder receives it
%  where it meets the ball.
proc(try_double_pass(Own, TargetPlayer),
     [ look_for_free_space(Own, TargetPlayer),
       directPass(Own, TargetPlayer, pass_NORMAL),
       pconc([ pconc(receivePass(TargetPlayer),
                     intercept_direct_pass(closestOppToPass(TargetPlayer), TargetPlayer)),
               if(isBallKickable(TargetPlayer),
                  [ holdBall(TargetPlayer, 100),
                    waitFor(or(near_free_position(Own), ball_lost)),
                    kickTo(TargetPlayer, freePos, 0.8),
                    pconc(receivePass(Own),
                          intercept_direct_pass(closestOppToPass(Own), Own)) ]) ],
             moveToPos(Own, freePos)) ]).

%  Figure 6: executing the double pass. Each agent performs only its own
%  actions and waits (ends_when) for the world to show its teammate's. The
%  steps are those of the projection (Figure 5): the ball holder runs to the
%  free position while the first pass is under way, which the paper's
%  strictly sequential Figure 6 does only after the pass back.
proc(execute_double_pass(Own, _TargetPlayer),
     [ look_for_free_space(Own, passPartner),
       directPass(Own, passPartner, pass_NORMAL),
       pconc([ receivePass(passPartner),
               holdBall(passPartner, 100),
               waitFor(or(near_free_position(Own), ball_lost)),
               kickTo(passPartner, freePos, 0.8),
               receivePass(Own) ],
             moveToPos(Own, freePos)),
       setPassFinished,
       setTrySucceeded(true) ]).

%  Figure 7: projecting a direct pass with the two opponent models, the
%  sophisticated one with probability 0.7.
proc(try_direct_pass(Own, TargetPlayer),
     [ directPass(Own, TargetPlayer, pass_NORMAL),
       pconc(prob_intercept_direct_pass(closestOppToPass(TargetPlayer), TargetPlayer),
             [ receivePass(TargetPlayer),
               waitFor(or(ball_near_player(TargetPlayer), ball_far(TargetPlayer))) ]) ]).

proc(prob_intercept_direct_pass(Opp, TargetPlayer),
     prob(0.7, intercept_direct_pass1(Opp, TargetPlayer),
               intercept_direct_pass2(Opp, TargetPlayer))).

%  Direct passes to each partner in turn, as Figure 4 does for double
%  passes; a pass is played when it arrives with probability 0.6 or more.
proc(try_direct_passes(Own),
     [ initializePassPartner,
       search_next_Passpartner(Own),
       while(and(neg(passPartner = nil), trySucceeded = false),
             if(pproj(has_ball(passPartner), try_direct_pass(Own, passPartner)) >= 0.6,
                [ print('PLANNED DIRECT PASS.'),
                  execute_direct_pass(Own, passPartner) ],
                search_next_Passpartner(Own))) ]).

proc(execute_direct_pass(Own, _TargetPlayer),
     [ directPass(Own, passPartner, pass_NORMAL),
       receivePass(passPartner),
       setPassFinished,
       setTrySucceeded(true) ]).

%  The goal shot: shoot when the ball gets into the goal past the opponent
%  closest to the shot's way with probability 0.9 or more.
proc(try_goal_shot(Own),
     if(and(shooting_range(Own), pproj(goal_reached, project_goal_shot(Own)) >= 0.9),
        [ print('PLANNED GOAL SHOT.'),
          goalShot(Own),
          setTrySucceeded(true) ])).

proc(project_goal_shot(Own),
     [ goalShot(Own),
       pconc([ goalie_guards(oppGoalie),
               intercept_direct_pass1(closestOppToShot, Own),
               waitFor(or(goal_reached, ball_lost)) ]) ]).

%  The goalie guards its goal: it moves to the point in front of the goal
%  on the line to the ball and catches what comes within reach.
proc(goalie_guards(Goalie),
     if(neg(Goalie = nil),
        [ oppGuard(Goalie),
          waitFor(or([goalie_reaches_ball(Goalie), goal_reached, ball_lost])),
          if(and(goalie_reaches_ball(Goalie), neg(goal_reached)),
             interceptBall(Goalie)) ])).

%  The opponent models (Figure 7): the opponent runs to where it can first
%  reach the ball, and takes it if it gets there before the receiver.
%  Model 1 is the sophisticated interceptor, model 2 the slow one
%  (soccer_models:opponent_model/4).
proc(intercept_direct_pass(Opp, TargetPlayer),
     intercept_direct_pass1(Opp, TargetPlayer)).
proc(intercept_direct_pass1(Opp, TargetPlayer),
     opponent_intercepts(Opp, TargetPlayer, 1)).
proc(intercept_direct_pass2(Opp, TargetPlayer),
     opponent_intercepts(Opp, TargetPlayer, 2)).

proc(opponent_intercepts(Opp, TargetPlayer, Model),
     if(neg(Opp = nil),
        [ oppIntercept(Opp, Model),
          waitFor(or([ opp_reaches_ball(Opp, Model),
                       ball_near_player(TargetPlayer),
                       goal_reached,
                       ball_lost ])),
          if(and(opp_reaches_ball(Opp, Model), neg(ball_near_player(TargetPlayer))),
             interceptBall(Opp),
             if(ball_near_player(TargetPlayer), oppPress(Opp))) ])).

% ===========================================================================
% Prolog helpers of the escapes (val/2, ll/2 and now/1 read the state)

legal_playmode(PM) :- atom(PM), legal_pm(PM), !.

legal_pm(PM) :- memberchk(PM, [before_kick_off, play_on, time_over, drop_ball, first_half_over]).
legal_pm(PM) :-
    sub_atom(PM, B, 4, 0, Side), memberchk(Side, ['_own', '_opp']),
    sub_atom(PM, 0, B, _, Mode), sided_pm(Mode).

%  The modes for one side: own = ours (our kick-off, or ours committed the
%  server's infringement: offside, fouls, back pass, free-kick and catch
%  faults).
sided_pm(M) :-
    memberchk(M, [kick_off, kick_in, free_kick, corner_kick, goal_kick, goal,
                  offside, foul_charge, back_pass, free_kick_fault, catch_fault,
                  indirect_free_kick]).

known_pos(P, Pos) :- catch(val(playerPos(P), Pos), _, fail), is_list(Pos).

sees_player(P) :- known_pos(P, _).

next_pass_partner(Own, Next) :-
    val(passPartner, Current),
    (   known_pos(Own, OwnPos)
    ->  findall(D-T, ( teammate(T), T \== Own, known_pos(T, TPos),
                       vec_dist(OwnPos, TPos, D) ), Ps0),
        keysort(Ps0, Ps),
        pairs_values(Ps, Ts)
    ;   Ts = []
    ),
    (   Current == nil
    ->  ( Ts = [Next|_] -> true ; Next = nil )
    ;   append(_, [Current|Rest], Ts)
    ->  ( Rest = [Next|_] -> true ; Next = nil )
    ;   Next = nil
    ).

%   The teammate who has the ball or, while it rolls, gets to it first (a
%   pass on its way is the receiver's, not the kicker's whom it just
%   left), else the one nearest to it.
ball_holder(P) :-
    val(ballPos, Ball),
    findall(D-T, ( teammate(T), known_pos(T, TPos), vec_dist(Ball, TPos, D) ), L0),
    keysort(L0, L),
    (   member(_-P0, L), catch(val(kickable(P0), true), _, fail)
    ->  P = P0
    ;   first_to_ball(L, P0)
    ->  P = P0
    ;   L = [_-P0|_]
    ->  P = P0
    ),
    !.

first_to_ball(ByDist, P) :-
    catch(ll(ballPos, Ball0), _, fail),
    ball_model(Ball0, Ball),
    now(Now),
    decay_at(Ball, Now + 1, _, V),
    vec_norm(V, S),
    S >= 0.3,
    findall(T-P0, ( member(_-P0, ByDist), known_pos(P0, From),
                    intercept_point(own, From, Ball, Now, T, _) ), Ts),
    keysort(Ts, [_-P|_]).

pass_kick(P, Y, Mode, V, Delay) :-
    val(ballPos, B),
    rest_pos(Y, To),
    pass_end_speed(Mode, End),
    pass_velocity(B, To, End, V),
    soccer_param(kick_delay, D0),
    kicks(P, B, To, V, K),
    D1 is D0 + K - 1,
    rolling_extra(D1, Delay).

%   The kicks the body needs (soccer_models:kick_cycles/6): a placing kick
%   first when the ball is behind the kicker or one kick from where it lies
%   cannot give it the speed.
kicks(P, B, To, V, K) :-
    (   known_pos(P, PP)
    ->  vec_norm(V, S),
        body_dir(P, Dir),
        kick_cycles(PP, Dir, B, To, S, K)
    ;   K = 1
    ).

body_dir(P, Dir) :-
    (   catch(val(playerDir(P), D), _, fail), number(D) -> Dir = D ; Dir = none ).

%   kick_reliability(+P, +Target, -Pr): how likely the basic agent's kick
%   by P sends the ball as projected, under the server's kick and ball
%   noise and the body's kicking: 0.92 (Target a point or the teammate it
%   goes to), times 0.9 when the ball lies behind the kicker. (A ball still
%   rolling costs a cycle, rolling_extra/2, not reliability: such passes,
%   projected at 0.83 with a factor 0.9 for it, were reached in 95 % of
%   the suite's runs.)
kick_reliability(P, Target, Pr) :-
    (   integer(Target) -> rest_pos(Target, To) ; To = Target ),
    val(ballPos, B),
    soccer_param(kick_reliability, R0),
    (   known_pos(P, PP), is_list(To), kick_cycles(PP, B, To, 2) -> Pr is R0 * 0.9 ; Pr = R0 ).

%   A ball still rolling (a pass just received) is stopped first: one
%   cycle more before the kick.
rolling_extra(D0, D) :-
    (   catch(ll(ballPos, M), _, fail), M = decay(_, _, _, _),
        now(Now), decay_at(M, Now, _, V), vec_norm(V, S), S >= 0.3
    ->  D is D0 + 1
    ;   D = D0
    ).

%   The basic agent's kickTo: one kick when the ball lies on the side of
%   the target (within 90 degrees of it, seen from the kicker) and one kick
%   can give it the speed, else a placing kick first (kicks/5).
kick_to(P, Pos, End, V, Delay) :-
    val(ballPos, B),
    pass_velocity(B, Pos, End, V),
    soccer_param(kick_delay, D0),
    kicks(P, B, Pos, V, K),
    D1 is D0 + K - 1,
    rolling_extra(D1, Delay).

facing(P, Toward, Dir) :-
    known_pos(P, From),
    vec_sub(Toward, From, D),
    vec_dir(D, Dir).

%   Where holdBall(P, _, Toward) keeps the ball: half-way out of the
%   kickable area towards Toward.
held_ball_pos(P, Toward, Pos) :-
    known_pos(P, PP),
    vec_sub(Toward, PP, D),
    vec_unit(D, U),
    soccer_param(hold_distance, R),
    vec_scale(R, U, Off),
    vec_add(PP, Off, Pos).

goal_shot_kick(V, Delay) :-
    val(ballPos, B),
    shot_target(Target),
    soccer_param(shot_speed, S),
    vec_sub(Target, B, D),
    vec_unit(D, U),
    vec_scale(S, U, V),
    soccer_param(shot_delay, Delay).

closest_opponent(P, Opp) :-
    known_pos(P, Pos),
    closest_opp_to_point(Pos, Opp).

closest_opp_to_point(Pos, Opp) :-
    findall(D-O, ( opponent(O), known_pos(O, OP), vec_dist(Pos, OP, D) ), L),
    keysort(L, [_-Opp|_]).

%   closest_opp_to_pass(?T, -Opp): for each teammate T that is seen, the
%   opponent closest to the way of the ball to T (nil if none is seen).
closest_opp_to_pass(T, Opp) :-
    val(ballPos, From),
    teammate(T),
    known_dest(T, To),
    closest_opp_to_segment(From, To, Opp).

%   Where P will be: the end of its run, or where it is.
known_dest(P, Pos) :-
    known_pos(P, Pos0),
    (   catch(ll(playerPos(P), M), _, fail),
        ( M = run(_, Target, _, _) ; M = dash(_, _, Target, _, _) ; M = run_by(_, Target, _, _)
        ; M = creep(_, Target, _, _) )
    ->  Pos = Target
    ;   Pos = Pos0
    ).

%   Where P is and how fast it moves now (the velocity the server would
%   report: after this cycle's decay).
known_motion(P, Pos, Vel) :-
    known_pos(P, Pos),
    now(Now),
    (   catch(ll(playerPos(P), M), _, fail), M = decay(_, _, _, _)
    ->  decay_at(M, Now, _, Vel)
    ;   catch(ll(playerPos(P), _), _, fail), Now >= 1,
        Prev is Now - 1,
        catch(val_at(playerPos(P), Prev, P1), _, fail)
    ->  vec_sub(Pos, P1, Move),
        soccer_param(player_decay, D),
        vec_scale(D, Move, Vel)
    ;   Vel = [0.0, 0.0]
    ).

%   The value of a continuous fluent at time T under its model now.
val_at(F, T, V) :-
    ll(F, M),
    model_value(M, T, V).

%   The value at T of the motion models a player's position can have.
model_value(M, T, V) :- M = decay(_, _, _, _), !, decay_at(M, T, V, _).
model_value(M, T, V) :- M = run(_, _, _, _), !, run_at(M, T, V).
model_value(M, T, V) :- M = dash(_, _, _, _, _), !, dash_at(M, T, V).
model_value(M, T, V) :- M = run_by(_, _, _, _), !, run_by_at(M, T, V).
model_value(M, T, V) :- M = creep(_, _, _, _), !, creep_at(M, T, V).
model_value(constant(V), _, V).

%   The opponent's dash to Target: at once if it already moves that way,
%   else after Delay cycles of turning.
dash_model(O, Target, Delay0, Now, dash(P0, Along, Target, Delay, Now)) :-
    known_motion(O, P0, Vel),
    vec_sub(Target, P0, To),
    vec_unit(To, [UX, UY]),
    Vel = [VX, VY],
    Along0 is VX*UX + VY*UY,
    (   Along0 >= 0.2 -> Delay = 0, Along = Along0 ; Delay = Delay0, Along = 0.0 ).

opponent_ahead(P) :-
    known_pos(P, [X, Y]),
    opponent(O), known_pos(O, [OX, OY]),
    DX is OX - X, DX > 0, DX =< 8,
    abs(OY - Y) =< DX * 0.577,
    !.

%   The field opponent (not the goalie) closest to the shot's way.
closest_opp_to_shot(Opp) :-
    val(ballPos, From),
    shot_target(Target),
    (   goalie(G) -> true ; G = nil ),
    findall(D-O, ( opponent(O), O \== G, known_pos(O, OP),
                   segment_dist(From, Target, OP, D) ), L),
    (   keysort(L, [_-Opp0|_]) -> Opp = Opp0 ; Opp = nil ).

closest_opp_to_segment(From, To, Opp) :-
    findall(D-O, ( opponent(O), known_pos(O, OP), segment_dist(From, To, OP, D) ), L),
    (   keysort(L, [_-Opp0|_]) -> Opp = Opp0 ; Opp = nil ).

%   The opponents' goalie: the opponent nearest the goal centre, if it is
%   in its penalty area (the world does not say who the goalie is).
goalie(G) :-
    opp_goal(Goal),
    closest_opp_to_point(Goal, G0),
    known_pos(G0, [X, Y]),
    X >= 36.0, abs(Y) =< 20.16,
    !,
    G = G0.
goalie(nil).

%   The point of the goal the basic agent's goalShot aims at.
shot_target(Target) :-
    val(ballPos, B),
    (   goalie(G) -> true ; G = nil ),
    findall(P-Gl, ( opponent(O), known_pos(O, P),
                    ( O == G -> Gl = true ; Gl = false ) ), Opps),
    goal_target(B, Opps, Target).

press_run(Pos) :-
    val(ballPos, B),
    press_point(B, Pos).

goalie_guard_run(Pos) :-
    val(ballPos, B),
    shot_target(T),
    goalie_guard_point(B, T, Pos).

%   run_start(+P, +Toward, -Delay, -Start): when and from where one of
%   ours starts to run towards Toward. The body acts on a command the cycle
%   after it is sent, carrying on meanwhile, and turns first when Toward is
%   not ahead, at the server's inertia (soccer_models:turn_around/4): a
%   player at rest turns in one cycle, a runner turning back needs three
%   and drifts on about 1.6 m. (Projected from where it stood, a double
%   pass's runner received the pass back 3 cycles too early: the suite's
%   logs show the real one moving back towards the ball 5 cycles after the
%   kick, where the projection had it running after 1.)
run_start(P, Toward, Delay, Start) :-
    (   known_motion(P, Pos, Vel)
    ->  (   catch(val(playerDir(P), Dir), _, fail), number(Dir),
            vec_dist(Toward, Pos, Dist), Dist > 0.5
        ->  vec_sub(Toward, Pos, To),
            vec_dir(To, A),
            angle_off(A, Dir, Off)
        ;   Off = 0
        ),
        (   Off > 10
        ->  carry_on(Vel, Move, Vel1),
            turn_around(Vel1, Off, K, Drift),
            Delay is 1 + K,
            vec_add(Pos, Move, P1),
            vec_add(P1, Drift, Start)
        ;   Delay = 1, Start = Pos
        )
    ;   Delay = 1, Start = playerPos(P)
    ).

%   The cycle before the body acts on a new command: a runner (0.3 m/cycle
%   or more after the decay) dashes on at its speed, anything else coasts.
carry_on(Vel, Move, Vel1) :-
    soccer_param(player_decay, D),
    vec_norm(Vel, S),
    (   S >= 0.3
    ->  vec_scale(1 / D, Vel, Move), Vel1 = Vel
    ;   Move = Vel, vec_scale(D, Vel, Vel1)
    ).

%   intercept_run(+P, -Pos, -Delay, -Start): intercept/1's run: where P
%   meets the ball when it starts to run as run_start/4 lets it.
intercept_run(P, Pos, Delay, Start) :-
    own_intercept_point(P, Pos0),
    run_start(P, Pos0, Delay, Start),
    own_intercept_after(Start, Delay, Pos).

%   Where P comes to rest if it does nothing (the basic agent passes there).
rest_pos(P, Pos) :-
    (   catch(ll(playerPos(P), decay(P0, V0, _, D)), _, fail)
    ->  K is 1/(1 - D),
        vec_scale(K, V0, Off),
        vec_add(P0, Off, Pos)
    ;   known_pos(P, Pos)
    ).

%   free_position(+Own, +Partner, -Pos): look_for_free_space.
free_position(Own, Partner, Pos) :-
    known_pos(Own, OwnPos),
    val(ballPos, Ball),
    (   closest_opponent(Own, Opp), known_pos(Opp, OppPos)
    ->  (   rest_pos(Partner, PPos),
            free_space(Ball, OwnPos, PPos, OppPos, Pos0)
        ->  Pos = Pos0
        ;   free_space(OwnPos, OppPos, Pos)
        )
    ;   vec_add(OwnPos, [8.0, 0.0], P0), clamp_to_field(P0, Pos)
    ).

own_intercept_point(P, Pos) :-
    known_pos(P, From),
    ll(ballPos, Ball),
    now(Now),
    (   ball_model(Ball, Model), intercept_point(own, From, Model, Now, _, Pos0)
    ->  Pos = Pos0
    ;   val(ballPos, Pos)
    ).

%   Where one of ours starting from From, Delay cycles from now, meets the
%   ball.
own_intercept_after(From, Delay, Pos) :-
    ll(ballPos, Ball),
    now(Now),
    (   ball_model(Ball, Model), intercept_point_after(From, Delay, Model, Now, _, Pos0)
    ->  Pos = Pos0
    ;   val(ballPos, Pos)
    ).

opp_intercept_run(O, M, Pos, Delay) :-
    known_pos(O, From),
    ll(ballPos, Ball),
    now(Now),
    opponent_model(M, Delay, _, _),
    (   ball_model(Ball, Model), intercept_point(M, From, Model, Now, _, Pos0)
    ->  Pos = Pos0
    ;   Pos = From
    ).

ball_model(decay(P0, V0, T0, D), decay(P0, V0, T0, D)).
ball_model(constant(P), decay(P, [0.0, 0.0], 0, D)) :- soccer_param(ball_decay, D).

%  Executes the double pass without projecting it first (for experiments:
%  run_scenario --proc force_double_pass).
proc(force_double_pass,
     withCtrl(playmode = play_on,
        pi(Own, [ ?(ball_holder(Own)),
                  if(neg(has_ball(Own)), intercept(Own)),
                  initializePassPartner,
                  search_next_Passpartner(Own),
                  print('FORCED DOUBLE PASS.'),
                  execute_double_pass(Own, passPartner),
                  while(true, wait(1)) ]))).

% ===========================================================================
% A projection that predicts
%
% The plans of Figures 4-7 project one deterministic opponent: the one
% closest to each pass, as the shipped pressing bot. Below, every opponent
% that can reach the ball's ways is projected with the behaviours it may
% show (opponent_belief.pl), weighted by what the world has shown of it so
% far; the race for a rolling ball forks when it is close, with the
% probability that the server's noise turns it; play_soccer ranks every
% candidate plan by its projected success, and a running plan is
% re-projected every few cycles and abandoned when it no longer works.
% docs/DOMAIN.md, "Projection that predicts", gives the models and the
% numbers.

data_functor(mark/1).

%  The belief about each opponent's behaviour, reported by the world every
%  cycle (soccer_env.pl); the prior where the world has reported none.
prim_fluent(oppBelief(O)) :- opponent(O).

%  In projection: the behaviour an opponent is projected with, and the
%  phase of the play (a count of the plan's actions that change where the
%  ball or a player goes) it last reacted to.
prim_fluent(oppBehaviour(O)) :- opponent(O).
prim_fluent(oppPhase(O)) :- opponent(O).
initial_val(oppPhase(O), 0) :- opponent(O).
prim_fluent(playPhase).
initial_val(playPhase, 0).
prim_fluent(planDone).
initial_val(planDone, false).
%  The opponents a projection plays against (nil for none), nearest first.
prim_fluent(oppInPlay(I)) :- between(1, 3, I).
initial_val(oppInPlay(I), nil) :- between(1, 3, I).
%  Who the ball in flight is meant for.
prim_fluent(passTarget).
initial_val(passTarget, nil).

causes_val(directPass(_, Y, _), passTarget, Y, true).
causes_val(kickTo(_, Pos, _), passTarget, R, prolog(receiver_at(Pos, R))).
causes_val(directPass(_, _, _), playPhase, playPhase + 1, true).
causes_val(kickTo(_, _, _), playPhase, playPhase + 1, true).
causes_val(goalShot(_), playPhase, playPhase + 1, true).
causes_val(holdBall(_, _), playPhase, playPhase + 1, true).
causes_val(moveToPos(_, _), playPhase, playPhase + 1, true).
causes_val(interceptBall(_), playPhase, playPhase + 1, true).
causes_val(receivePass(_), playPhase, playPhase + 1, true).

prim_action(startProjection(_Kind, _Own, _Partner)).
poss(startProjection(_, _, _), true).
causes_val(startProjection(_, _, _), planDone, false, true).
causes_val(startProjection(K, Own, Partner), oppInPlay(I), O,
           prolog(opp_in_play(K, Own, Partner, I, O))).
prim_action(setPlanDone).
poss(setPlanDone, true).
causes_val(setPlanDone, planDone, true, true).
actor(startProjection(_, _, _), none).
actor(setPlanDone, none).

exog_action(setBehaviour(_Opp, _Behaviour)).
poss(setBehaviour(_, _), true).
causes_val(setBehaviour(O, B), oppBehaviour(O), B, true).

%  oppMove(O, Variant): the opponent heads where its behaviour takes it in
%  the present situation; Variant (nominal, early, late) is the side of a
%  close race for a rolling ball it is projected on, TOpp and TRec the
%  cycles at which it and the receiver reach the ball (race_prob/4; -1:
%  none).
exog_action(oppMove(_Opp, _Variant, _TOpp, _TRec)).
poss(oppMove(_, _, _, _), true).
causes_val(oppMove(O, V, TO, TR), playerPos(O), M, prolog(opp_move(O, V, TO, TR, M))).
causes_val(oppMove(O, _, _, _), oppPhase(O), playPhase, true).
%  On the losing side of a race the opponent gets to the ball only after
%  the receiver (its way may cross the ball's before that).
prim_fluent(oppEarliest(O)) :- opponent(O).
initial_val(oppEarliest(O), 0) :- opponent(O).
causes_val(oppMove(O, late, _, TR), oppEarliest(O), TR + 1, true).
causes_val(oppMove(O, V, _, _), oppEarliest(O), 0, neg(V = late)).

%  run_by(P0, Target, T0, TArr): from P0 at T0 to Target at TArr, in equal
%  steps at whole cycles (the two sides of a close race).
%  dash(P0, Speed0, Target, Delay, T0): a moving player that dashes
%  towards Target (soccer_models:dash_at/3); opponents run so in the
%  projection, with the velocity the world reports.
ll_value(dash(P0, V0, Target, Delay, T0), T, Pos) :-
    dash_at(dash(P0, V0, Target, Delay, T0), T, Pos).
ll_steps(dash(_, _, _, Delay, T0), Phase, 1) :-
    Phase is T0 + Delay.

ll_value(run_by(P0, Target, T0, TArr), T, Pos) :-
    run_by_at(run_by(P0, Target, T0, TArr), T, Pos).
ll_steps(run_by(_, _, T0, _), T0, 1).

%  creep(P0, Target, T0, TArr): from P0 at T0 to Target at TArr, in equal
%  steps every cycle from T0 on (an interceptor closing in on a held ball).
ll_value(creep(P0, Target, T0, TArr), T, Pos) :-
    creep_at(creep(P0, Target, T0, TArr), T, Pos).
ll_steps(creep(_, _, T0, _), T0, 1).

def(opp_has_reach(O), dist(ballPos, playerPos(O)) =< R) :-
    soccer_param(kickable_distance, R).

%  The goals of the plans: the ball with the player that should have it,
%  and no opponent with it.
def(keeps_ball(P), and([has_ball(P), neg(ball_lost), kickMissed = false])).

%  The opponents of a projection, each as one of its likely behaviours.
proc(opponents_play,
     pconc([ opponent_plays(oppInPlay(1)),
             opponent_plays(oppInPlay(2)),
             opponent_plays(oppInPlay(3)) ])).

proc(opponent_plays(Opp),
     pi(O, [ ?(O = Opp), if(neg(O = nil), opponent_among(O, 1)) ])).

%  The I-th likeliest behaviour of O with its probability given that none
%  of the likelier ones is O's (1 for the last one considered).
proc(opponent_among(O, I),
     pi(B, pi(W, pi(J, [ ?(prolog(behaviour_choice(O, I, B, W))),
                         ?(J = I + 1),
                         if(W >= 1.0, opponent_as(O, B),
                            prob(W, opponent_as(O, B), opponent_among(O, J))) ])))).

%  An opponent of behaviour B reacts to every new phase of the play, and
%  takes the ball when it gets within reach of it first.
proc(opponent_as(O, B),
     [ setBehaviour(O, B),
       while(and(neg(ball_lost), planDone = false),
             [ opponent_moves(O),
               waitFor(or([ and(opp_has_reach(O), now >= oppEarliest(O)), ball_lost,
                            planDone = true, playPhase > oppPhase(O) ])),
               if(and([opp_has_reach(O), now >= oppEarliest(O), neg(ball_lost), planDone = false]),
                  interceptBall(O)) ]) ]).

%  A close race for a rolling ball forks: with probability P the server's
%  noise lets the opponent win it (soccer_models:race_win_probability/2).
%  An interceptor closing in on a held ball forks too: with probability C
%  it runs at it fast (soccer_models: held_ball_approach_fast), else with
%  probability M at a middling speed, else slowly.
proc(opponent_moves(O),
     pi(TO, pi(TR, pi(P, pi(C, pi(M,
        [ ?(prolog(race_prob(O, TO, TR, P))),
          ?(prolog(creep_prob(O, C, M))),
          if(P >= 0, prob(P, oppMove(O, early, TO, TR), oppMove(O, late, TO, TR)),
          if(C >= 0, prob(C, oppMove(O, fast, TO, TR),
                          prob(M, oppMove(O, mid, TO, TR), oppMove(O, slow, TO, TR))),
             oppMove(O, nominal, TO, TR))) ])))))).

%  The candidate plans, projected against the opponents in play.
%  A kick goes where it is meant to with the probability of
%  kick_reliability/3; the branch where it does not is not followed (it
%  counts as a failed plan).
proc(kick_executes(P, Target),
     pi(K, pi(T, pi(Pr, [ ?(K = P), ?(T = Target),
                          ?(prolog(kick_reliability(K, T, Pr))),
                          prob(Pr, [], missKick) ])))).

%  In projection: the kick went wrong; the plan's steps are given up
%  (abortIf in the projections) and the plan has failed.
prim_fluent(kickMissed).
initial_val(kickMissed, false).
exog_action(missKick).
poss(missKick, true).
causes_val(missKick, kickMissed, true, true).
causes_val(missKick, planDone, true, true).
causes_val(startProjection(_, _, _), kickMissed, false, true).

proc(project_double_pass(Own, Partner),
     [ look_for_free_space(Own, Partner),
       startProjection(double_pass, Own, Partner),
       pconc(abortIf(kickMissed = true,
                     [ kick_executes(Own, Partner),
                       directPass(Own, Partner, pass_NORMAL),
                       double_pass_rest(Own, Partner),
                       setPlanDone ]),
             opponents_play) ]).

%  From the first pass under way on: the partner receives it, holds the
%  ball until the ball holder nears the free position, and passes it back.
proc(double_pass_rest(Own, Partner),
     pconc([ if(neg(isBallKickable(Partner)), receivePass(Partner)),
             if(and(isBallKickable(Partner), neg(ball_lost)),
                [ holdBall(Partner, 100, freePos),
                  waitFor(or(near_free_position(Own), ball_lost)),
                  if(neg(ball_lost), [ kick_executes(Partner, freePos),
                                       kickTo(Partner, freePos, 0.8), receivePass(Own) ]) ]) ],
           moveToPos(Own, freePos))).

proc(project_direct_pass(Own, Partner),
     [ startProjection(direct_pass, Own, Partner),
       pconc(abortIf(kickMissed = true,
                     [ kick_executes(Own, Partner),
                       directPass(Own, Partner, pass_NORMAL),
                       receivePass(Partner),
                       setPlanDone ]),
             opponents_play) ]).

%  A dribble: the ball holder kicks the ball ahead of itself towards
%  dribbleTarget, slow enough to run onto it (dribble_end_speed), and
%  intercepts it again as soon as it is out of reach (the body's kickTo is
%  done when the kick is made, not when the ball is far); it is the
%  receiver of its own kick.
prim_fluent(dribbleTarget).
initial_val(dribbleTarget, nil).
prim_action(setDribbleTarget(_T)).
poss(setDribbleTarget(_), true).
causes_val(setDribbleTarget(T), dribbleTarget, T, true).
actor(setDribbleTarget(_), none).
%  The dribble's kick: the body's kickTo (soccer_abilities:body_name/2),
%  over as soon as the ball is out of the kicker's reach, so that the
%  kicker runs after it at once (a kickTo is over when the ball is 2 m
%  away: a ball dribbled backwards was lost while the kicker waited).
prim_action(dribbleKick(_P, _Pos, _EndSpeed)).
poss(dribbleKick(P, _, _), isBallKickable(P)).
causes_val(dribbleKick(P, _, _), passTarget, P, true).
causes_val(dribbleKick(_, _, _), playPhase, playPhase + 1, true).
ends_when(dribbleKick(P, _, _), dist(ballPos, playerPos(P)) > dribble_release).
%  Once the ball has left its kicker, the kicker may have it again.
prim_action(clearLastKicker).
poss(clearLastKicker, true).
causes_val(clearLastKicker, lastKicker, nil, true).
actor(clearLastKicker, none).

proc(project_dribble(Own),
     [ startProjection(dribble, Own, nil),
       pconc(abortIf(kickMissed = true,
                     [ kick_executes(Own, dribbleTarget),
                       dribbleKick(Own, dribbleTarget, dribble_end_speed),
                       clearLastKicker,
                       intercept(Own),
                       setPlanDone ]),
             opponents_play) ]).

def(dribble_end_speed, V) :- soccer_param(dribble_end_speed, V).
def(dribble_release, V) :- soccer_param(kickable_distance, K), V is K + 0.1.

%  Keeping the ball through the hold (hold_cycles) and the decision after
%  it (hold_horizon): a hold is worth it only if the ball is still safe
%  when the next decision has to be made.
proc(project_hold(Own),
     [ startProjection(hold, Own, nil),
       pconc([ holdBall(Own, 100),
               startTimer,
               waitFor(or(now >= timer + hold_horizon, ball_lost)),
               setPlanDone ],
             opponents_play) ]).

def(hold_cycles, 3).
def(hold_horizon, 6).

%  The rest of a running plan, projected from where it stands now.
proc(rest_double_pass(Own),
     if(isBallKickable(Own),
        project_double_pass(Own, passPartner),
        [ startProjection(double_pass, Own, passPartner),
          pconc(abortIf(kickMissed = true,
                        [ if(and(lastKicker = passPartner, neg(isBallKickable(passPartner))),
                             receivePass(Own),
                             double_pass_rest(Own, passPartner)),
                          setPlanDone ]),
                opponents_play) ])).

proc(rest_direct_pass(Own),
     if(isBallKickable(Own),
        project_direct_pass(Own, passPartner),
        [ startProjection(direct_pass, Own, passPartner),
          pconc([ if(neg(isBallKickable(passPartner)), receivePass(passPartner)),
                  setPlanDone ],
                opponents_play) ])).

% ---------------------------------------------------------------------------
% Ranking: every candidate is projected, the best one is executed

prim_fluent(bestKind).
initial_val(bestKind, hold).
prim_fluent(bestPartner).
initial_val(bestPartner, nil).
prim_fluent(bestValue).
initial_val(bestValue, 0).
prim_fluent(holdsInRow).
initial_val(holdsInRow, 0).

prim_action(resetRanking).
poss(resetRanking, true).
causes_val(resetRanking, bestKind, hold, true).
causes_val(resetRanking, bestValue, -1, true).
causes_val(resetRanking, bestPartner, nil, true).

%  notePlan(Kind, Partner, Value): a candidate and its projected success;
%  it becomes the best when it beats the best so far by the rules of
%  better_plan/2.
prim_action(notePlan(_Kind, _Partner, _Value)).
poss(notePlan(_, _, _), true).
causes_val(notePlan(K, _, V), bestKind, K, prolog(better_plan(K, V))).
causes_val(notePlan(K, P, V), bestPartner, P, prolog(better_plan(K, V))).
causes_val(notePlan(K, _, V), bestValue, V, prolog(better_plan(K, V))).

%  choosePlan(Kind, Value): the decision, as the trace shows it.
prim_action(choosePlan(_Kind, _Value)).
poss(choosePlan(_, _), true).
causes_val(choosePlan(hold, _), holdsInRow, holdsInRow + 1, true).
causes_val(choosePlan(K, _), holdsInRow, 0, neg(K = hold)).

prim_action(setPassPartner(_P)).
poss(setPassPartner(_), true).
causes_val(setPassPartner(P), passPartner, P, true).

actor(resetRanking, none).
actor(notePlan(_, _, _), none).
actor(choosePlan(_, _), none).
actor(setPassPartner(_), none).

%  The selection: the shot, the double passes, the direct passes and
%  keeping the ball, each projected against every opponent in play, the
%  one worth most executed (better_plan/2).
proc(play_soccer,
     pi(Own, [ ?(ball_holder(Own)),
               if(neg(has_ball(Own)), intercept(Own)),
               rank_plans(Own),
               execute_best(Own) ])).

proc(rank_plans(Own),
     [ resetRanking,
       if(shooting_range(Own),
          notePlan(goal_shot, nil, pproj(goal_reached, project_goal_shot(Own)))),
       initializePassPartner,
       search_next_Passpartner(Own),
       while(neg(passPartner = nil),
             [ notePlan(double_pass, passPartner,
                        pproj(keeps_ball(Own), project_double_pass(Own, passPartner))),
               search_next_Passpartner(Own) ]),
       initializePassPartner,
       search_next_Passpartner(Own),
       while(neg(passPartner = nil),
             [ notePlan(direct_pass, passPartner,
                        pproj(keeps_ball(passPartner), project_direct_pass(Own, passPartner))),
               search_next_Passpartner(Own) ]),
       notePlan(hold, nil, pproj(keeps_ball(Own), project_hold(Own))),
       rank_dribbles(Own) ]).

%  The dribbles towards the (at most two) most open directions
%  (dribble_targets/3), projected only when one could beat the best so
%  far (dribble_may_win: a dribble is worth at most plan_value(dribble)).
proc(rank_dribbles(Own),
     pi(T1, pi(T2,
        [ ?(prolog(dribble_targets(Own, T1, T2))),
          if(and(neg(T1 = nil), prolog(dribble_may_win)),
             [ setDribbleTarget(T1),
               notePlan(dribble, dribbleTarget, pproj(keeps_ball(Own), project_dribble(Own))) ]),
          if(and(neg(T2 = nil), prolog(dribble_may_win)),
             [ setDribbleTarget(T2),
               notePlan(dribble, dribbleTarget, pproj(keeps_ball(Own), project_dribble(Own))) ]) ]))).

proc(execute_best(Own),
     [ choosePlan(bestKind, bestValue),
       if(bestKind = goal_shot,
          [ print('PLANNED GOAL SHOT.'), goalShot(Own), setTrySucceeded(true) ],
       if(bestKind = double_pass,
          [ print('PLANNED DOUBLE PASS.'), setPassPartner(bestPartner),
            execute_double_pass_monitored(Own) ],
       if(bestKind = direct_pass,
          [ print('PLANNED DIRECT PASS.'), setPassPartner(bestPartner),
            execute_direct_pass_monitored(Own) ],
       if(bestKind = dribble,
          [ print('PLANNED DRIBBLE.'), setDribbleTarget(bestPartner),
            dribbleKick(Own, dribbleTarget, dribble_end_speed), intercept(Own) ],
          [ print('PLANNED HOLD.'), support_run(Own), keep_ball_for(Own, hold_cycles) ])))) ]).

%  While the ball is held, a teammate whose pass lane is crowded moves to
%  where it is open (support_point/3); both agents compute the same point.
proc(support_run(Own),
     pi(P, pi(Pos, [ ?(prolog(support_point(Own, P, Pos))),
                     if(neg(P = nil), getOpen(P, Pos)) ]))).

proc(keep_ball_for(Own, N), [ if(has_ball(Own), holdBall(Own, N)), wait(N) ]).

% ---------------------------------------------------------------------------
% Execution monitoring: a running plan is re-projected every
% monitor_period cycles; below abort_below, or past its deadline, it is
% abandoned, and play_soccer decides again. Both agents project the same
% world at the same cycles, so both abandon it together.

prim_fluent(planRunning).
initial_val(planRunning, false).
prim_fluent(planAborted).
initial_val(planAborted, false).
prim_fluent(monitorNext).
initial_val(monitorNext, 0).
prim_fluent(planDeadline).
initial_val(planDeadline, 0).

def(monitor_period, 3).
def(abort_below, 0.3).

prim_action(startPlan(_Cycles)).
poss(startPlan(_), true).
causes_val(startPlan(_), planRunning, true, true).
causes_val(startPlan(_), planAborted, false, true).
causes_val(startPlan(_), monitorNext, now + monitor_period, true).
causes_val(startPlan(C), planDeadline, now + C, true).
prim_action(endPlan).
poss(endPlan, true).
causes_val(endPlan, planRunning, false, true).
prim_action(abortPlan).
poss(abortPlan, true).
causes_val(abortPlan, planAborted, true, true).
causes_val(abortPlan, planRunning, false, true).
prim_action(nextCheck).
poss(nextCheck, true).
causes_val(nextCheck, monitorNext, now + monitor_period, true).
actor(startPlan(_), none).
actor(endPlan, none).
actor(abortPlan, none).
actor(nextCheck, none).

proc(execute_double_pass_monitored(Own),
     [ look_for_free_space(Own, passPartner),
       startPlan(45),
       pconc(monitor_plan(Own, double_pass),
             abortIf(planAborted = true,
                     [ directPass(Own, passPartner, pass_NORMAL),
                       pconc([ receivePass(passPartner),
                               holdBall(passPartner, 100, freePos),
                               waitFor(or(near_free_position(Own), ball_lost)),
                               kickTo(passPartner, freePos, 0.8),
                               receivePass(Own) ],
                             moveToPos(Own, freePos)),
                       setPassFinished,
                       setTrySucceeded(true),
                       endPlan ])) ]).

%  The monitor of a running plan of Kind: every monitor_period cycles the
%  projected success of its rest (rest_success).
proc(monitor_plan(Own, Kind),
     while(planRunning = true,
           [ waitFor(or(now >= monitorNext, planRunning = false)),
             if(planRunning = true,
                if(or(now > planDeadline, rest_success(Own, Kind) < abort_below),
                   [ print('PLAN ABORTED.'), abortPlan ],
                   nextCheck)) ])).

def(rest_success(Own, double_pass), pproj(keeps_ball(Own), rest_double_pass(Own))).
def(rest_success(Own, direct_pass), pproj(keeps_ball(passPartner), rest_direct_pass(Own))).

%  Pass and go: once the ball is on its way the passer runs into the free
%  space behind the opponent nearest it (the double pass's free position),
%  not waited for, so that the receiver can decide to pass it back there.
proc(execute_direct_pass_monitored(Own),
     [ startPlan(30),
       pconc(monitor_plan(Own, direct_pass),
             abortIf(planAborted = true,
                     [ directPass(Own, passPartner, pass_NORMAL),
                       look_for_free_space(Own, passPartner),
                       getOpen(Own, freePos),
                       receivePass(passPartner),
                       setPassFinished,
                       setTrySucceeded(true),
                       endPlan ])) ]).


% ---------------------------------------------------------------------------
% Prolog helpers of the predicting projection

%   better_plan(+Kind, +Value): the candidate beats the best so far. Each
%   candidate is worth its projected success times what reaching its goal
%   is worth (plan_value/2): a shot 1; a double pass 1 when it takes the
%   ball past an opponent in front of the ball holder (the paper's gate,
%   here only a filter on what the plan is worth), else 0.55 (a slower way
%   to what a direct pass gets); a direct pass 0.6; keeping the ball 0.45
%   to 0.55 (more the less is known of the nearest opponent: a wait to see
%   what it does is worth it while the passes are uncertain) less 0.1 for
%   every hold in a row before (so a stalemate ends); a dribble 0.4 (a
%   way out when the ball can be neither passed nor held, worth less than
%   a safe pass or a fresh hold). A pass, shot or dribble projected below
%   0.1 is never chosen. Ties go to the candidate projected first.
better_plan(K, V) :-
    number(V),
    ( K == hold -> true ; V >= 0.1 ),          % never a pass that is sure to fail
    val(bestKind, BK),
    val(bestValue, BV),
    plan_value(K, VK),
    (   BV < 0
    ->  true
    ;   plan_value(BK, VB),
        V * VK > BV * VB + 1.0e-9
    ).

dribble_may_win :-
    val(bestValue, BV),
    (   BV < 0
    ->  true
    ;   val(bestKind, BK), plan_value(BK, VB), plan_value(dribble, VD),
        BV * VB < VD
    ).

plan_value(goal_shot, 1.0).
plan_value(double_pass, V) :-
    (   ball_holder(Own), opponent_ahead(Own) -> V = 1.0 ; V = 0.55 ).
plan_value(direct_pass, 0.6).
plan_value(dribble, 0.4).
plan_value(hold, V) :-
    val(holdsInRow, H),
    hold_uncertainty(U),
    V is max(0.0, 0.45 + 0.1*U - 0.1*H).

%   How little is known of the opponent nearest the ball: the entropy of
%   its belief, as a share of the prior's (1: nothing is known yet).
hold_uncertainty(U) :-
    val(ballPos, B),
    (   closest_opp_to_point(B, O)
    ->  (   catch(val(oppBelief(O), Bel), _, fail), is_list(Bel) -> true ; prior_belief(Bel) ),
        prior_belief(Prior),
        entropy(Bel, E), entropy(Prior, E0),
        U is min(1.0, E / E0)
    ;   U = 0.0
    ).

entropy(Ps, E) :-
    foldl([_-P, E0, E1]>>( P > 0 -> E1 is E0 - P*log(P) ; E1 = E0 ), Ps, 0.0, E).

%   dribble_targets(+Own, -T1, -T2): the points dribble_length ahead of
%   the ball in the two of eight directions (forward first, then turning
%   away from it by 45 degrees at a time) whose way (from 2 m on: every
%   way starts at the ball) is the farthest from every opponent, at least
%   dribble_clearance; nil where there are fewer.
%   Points off the field (1 m inside its lines) are left out.
dribble_targets(Own, T1, T2) :-
    val(ballPos, [BX, BY]),
    known_pos(Own, _),
    soccer_param(dribble_length, L),
    soccer_param(dribble_clearance, C),
    soccer_param(pitch_half_length, HL), soccer_param(pitch_half_width, HW),
    findall(NegD-I-[X, Y],
            ( nth0(I, [0, 45, -45, 90, -90, 135, -135, 180], A),
              X is BX + L * cos(A * pi / 180), Y is BY + L * sin(A * pi / 180),
              abs(X) =< HL - 1.0, abs(Y) =< HW - 1.0,
              X1 is BX + 2.0 * cos(A * pi / 180), Y1 is BY + 2.0 * sin(A * pi / 180),
              way_clearance([X1, Y1], [X, Y], D), D >= C,
              NegD is -D ),
            Ts0),
    keysort(Ts0, Ts),
    (   Ts = [_-_-P1|Rest] -> T1 = P1 ; T1 = nil, Rest = [] ),
    (   Rest = [_-_-P2|_] -> T2 = P2 ; T2 = nil ).

%   How far the nearest opponent is from the way from A to B.
way_clearance(A, B, D) :-
    findall(D0, ( opponent(O), known_pos(O, OP), segment_dist(A, B, OP, D0) ), Ds),
    (   Ds == [] -> D = 1000.0 ; min_list(Ds, D) ).

%   support_point(+Own, -P, -Pos): the teammate P of ball holder Own that
%   gets open and where: of the points up to support_reach from P (and
%   P's own), the one whose lane from the ball is farthest from every
%   opponent (each opponent's distance to the lane, and a third more to
%   the point itself, so that a lane is not bought with a point next to
%   one), a little more forward the better; P moves only if that gains
%   support_gain metres of clearance. P = nil when no teammate moves.
support_point(Own, P, Pos) :-
    val(ballPos, Ball),
    soccer_param(support_reach, R),
    soccer_param(support_gain, Gain),
    findall(Gn-T-C,
            ( teammate(T), T \== Own, known_pos(T, TP),
              lane_clearance(Ball, TP, Here),
              best_support(Ball, TP, R, C, There),
              Gn is There - Here, Gn >= Gain ),
            Gs),
    (   sort(1, @>=, Gs, [_-P0-C0|_]) -> P = P0, Pos = C0 ; P = nil, Pos = nil ).

best_support(Ball, TP, R, Best, Score) :-
    findall(S-C,
            ( support_candidate(TP, R, C),
              lane_clearance(Ball, C, L),
              C = [X, _], TP = [X0, _],
              S is L + 0.05 * (X - X0) ),
            SCs),
    max_member(Score-Best, SCs).

support_candidate(TP, _, TP).
support_candidate(TP, R, C) :-
    member(F, [0.5, 1.0]),
    between(0, 7, K),
    A is K * pi / 4,
    D is F * R,
    vec_add(TP, [D * cos(A), D * sin(A)], C0),
    clamp_to_field(C0, C).

%   How far the nearest opponent is from the lane Ball-C (and from C, a
%   third more), at most 5 m: a lane that clear is open.
lane_clearance(Ball, C, L) :-
    findall(D, ( opponent(O), known_pos(O, OP),
                 segment_dist(Ball, C, OP, D1), vec_dist(C, OP, D2),
                 D is min(D1, D2 / 1.33) ), Ds),
    min_list([5.0|Ds], L).

%   The teammate who will be nearest Pos (the receiver of a kick there).
receiver_at(Pos, R) :-
    findall(D-T, ( teammate(T), known_dest(T, TP), vec_dist(Pos, TP, D) ), L),
    keysort(L, [_-R|_]), !.
receiver_at(_, nil).

%   opp_in_play(+Kind, +Own, +Partner, +I, -Opp): the I-th nearest of the
%   opponents that can reach the ways of the plan's ball and players
%   within the plan (nil if fewer): within 12 m of them (a player runs
%   about 12 m while a pass is under way and held), the goalie only when
%   it is that near.
opp_in_play(Kind, Own, Partner, I, Opp) :-
    plan_ways(Kind, Own, Partner, Ways),
    findall(D-O, ( opponent(O), known_pos(O, P),
                   ways_dist(Ways, P, D), D =< 12.0 ), L0),
    keysort(L0, L),
    between(1, 3, I),
    (   nth1(I, L, _-Opp0) -> Opp = Opp0 ; Opp = nil ).

plan_ways(Kind, Own, Partner, Ways) :-
    val(ballPos, B),
    (   Kind == hold
    ->  Ways = [B-B]
    ;   Kind == dribble
    ->  val(dribbleTarget, T),
        Ways = [B-T]
    ;   rest_pos(Partner, PP),
        (   Kind == double_pass, val(freePos, F), is_list(F)
        ->  known_pos(Own, OP),
            Ways = [B-PP, PP-F, OP-F]
        ;   Ways = [B-PP]
        )
    ).

ways_dist(Ways, P, D) :-
    findall(D0, ( member(A-Bp, Ways), segment_dist(A, Bp, P, D0) ), Ds),
    min_list(Ds, D).

%   behaviour_choice(+O, +I, -B, -W): the I-th of the behaviours O is
%   projected with, and the probability of it given that O shows none of
%   the ones before it (1 for the last). The behaviours are the likeliest
%   ones of O's belief (the prior if the world has reported none), each with
%   at least 8 % of the belief, at most 6 for the opponent nearest the
%   plan, 3 for the second, 2 for the third (the traces multiply), their
%   weights renormalised.
behaviour_choice(O, I, B, W) :-
    projected_behaviours(O, Ps),
    nth1(I, Ps, B-P),
    length(Ps, N),
    (   I =:= N
    ->  W = 1.0
    ;   I0 is I - 1, length(Before, I0), append(Before, _, Ps),
        pairs_values(Before, BWs), sum_list(BWs, S),
        W is min(1.0, P / max(1.0e-9, 1 - S))
    ).

projected_behaviours(O, Ps) :-
    (   catch(val(oppBelief(O), Bel), _, fail), is_list(Bel)
    ->  true
    ;   prior_belief(Bel)
    ),
    (   between(1, 3, R), val(oppInPlay(R), O0), O0 == O -> true ; R = 3 ),
    nth1(R, [6, 3, 2], Max),
    transpose_pairs(Bel, ByW0),
    sort(1, @>=, ByW0, ByW),
    include([Wt-_]>>(Wt >= 0.08), ByW, Likely0),
    (   Likely0 == [] -> ByW = [Top|_], Likely1 = [Top] ; Likely1 = Likely0 ),
    length(Likely1, NL), K is min(Max, NL),
    length(Top, K), append(Top, _, Likely1),
    pairs_keys(Top, Ws), sum_list(Ws, S),
    findall(B-P, ( member(Wt-B, Top), P is Wt / S ), Ps).

intercepting(intercept).
intercepting(intercept_late).
intercepting(press).

%   race_prob(+O, -TOpp, -TRec, -P): the cycles at which O, chasing the
%   rolling ball by its behaviour, and the ball's receiver first reach it
%   (-1: O does not go for it or never gets there; the receiver is not
%   running for it yet), and the probability that O wins a close race; P
%   is -1 when there is no such race (one side is certain, or one of them
%   is not in it). Computed once per move and passed to oppMove/4.
race_prob(O, TOpp, TRec, P) :-
    (   chase_time(O, T1) -> TOpp = T1 ; TOpp = -1 ),
    now(Now),
    (   TOpp >= 0,
        rolling_ball(Now, Ball, _),
        val(passTarget, R), R \== nil, teammate(R),
        receiver_arrival(R, Ball, Now, T2)
    ->  TRec = T2,
        race_win_probability(TRec - TOpp, P0),
        (   P0 > 0.03, P0 < 0.97 -> P = P0 ; P = -1 )
    ;   TRec = -1, P = -1
    ).

%   chase_time(+O, -TOpp): when O, going for the rolling ball, reaches it.
chase_time(O, TOpp) :-
    val(oppBehaviour(O), B),
    intercepting(B),
    now(Now),
    rolling_ball(Now, Ball, Start),
    chase_start(B, Now, Start, From),
    known_motion(O, OP, OV),
    chase_scale(B, Scale),
    chase(OP, OV, Scale, Ball, From, TOpp, _).

%   An interceptor runs at the ball while it is still to be kicked (the
%   kicker's placing kick, the cycle of the kick), and may get to it
%   first; a presser waits at its distance for the kick. (Projected as
%   standing still until the kick, interceptors 2-4 m from a holder took
%   the ball during the placing kick of passes projected at 0.83.)
chase_start(press, _, Start, Start) :- !.
chase_start(_, Now, _, Now).

%   How hard a behaviour chases the ball (chase/7's share of full dash).
chase_scale(intercept_late, 0.8) :- !.
chase_scale(_, 1.0).

%   The first cycle at which the ball comes within 1 m of receiver R on the
%   run the projection has it on (receivePass's; fails while R is not
%   running for the ball yet: the race is decided when it is).
receiver_arrival(R, Ball, Now, T) :-
    catch(ll(playerPos(R), M), _, fail),
    ( M = run(_, _, _, _) ; M = dash(_, _, _, _, _) ),
    T0 is ceiling(Now - 1.0e-9),
    Tmax is T0 + 60,
    (   between(T0, Tmax, T),
        decay_at(Ball, T, BP, _),
        model_value(M, T, RP),
        vec_dist(BP, RP, D),
        D =< 1.0
    ->  true
    ;   T = 1000
    ).


%   A teammate receiving a pass runs to where it meets the ball, from the
%   velocity it has (no cycle lost when it already runs that way).
receive_run(P, M) :-
    own_intercept_point(P, Pos),
    now(Now),
    dash_model(P, Pos, 1, Now, M0),
    (   M0 = dash(_, _, _, 0, _)
    ->  M = M0
    ;   run_start(P, Pos, D, S),
        is_list(S)
    ->  own_intercept_after(S, D, Pos1),
        M = dash(S, 0.0, Pos1, D, Now)
    ;   M = M0
    ).

%   The ball is rolling, or kicked to roll from Start on (a kick the player
%   decided now is made a cycle later; players react to it from then).
rolling_ball(Now, Ball, Start) :-
    ll(ballPos, Ball0),
    ball_model(Ball0, Ball),
    Ball = decay(_, _, T0, _),
    Start is max(Now, T0),
    decay_at(Ball, Start + 1, _, V),
    vec_norm(V, S),
    S >= 0.3.

%   opp_move(+O, +Variant, +TOpp, +TRec, -Model): where O runs, by its
%   behaviour and, for a rolling ball it goes for, the side of the race.
opp_move(O, Variant, TOpp, TRec, Model) :-
    known_pos(O, P0),
    now(Now),
    val(oppBehaviour(O), B),
    (   intercepting(B), rolling_ball(Now, Ball, Start)
    ->  chase_start(B, Now, Start, From),
        intercept_run(P0, Ball, From, Variant, TOpp, TRec, Model)
    ;   intercepting(B)
    ->  val(ballPos, BP),
        (   B \== press, held_ball(BP)
        ->  creep_model(P0, BP, Now, Variant, Model)    % slowed by the ball kicked about
        ;   (   B == press, ours_at_ball(BP)
            ->  press_point(BP, Target)
            ;   Target = BP
            ),
            ( B == intercept_late -> Delay = 3 ; Delay = 1 ),
            dash_model(O, Target, Delay, Now, Model)
        )
    ;   projected_obs(Now, O, Obs),
        behaviour_target(B, Obs, O, Target),
        dash_model(O, Target, 1, Now, Model)
    ).

%   It arrives where the ball is at TOpp (nominal), a cycle before the
%   receiver (early) or after it (late); it stays when it never gets there.
intercept_run(P0, Ball, Start, Variant, TOpp, TRec, Model) :-
    (   TOpp < 0
    ->  Model = run(P0, P0, 1, Start)
    ;   (   Variant == early, TRec >= 0
        ->  TArr is max(ceiling(Start) + 1, min(TOpp, TRec - 1))
        ;   Variant == late, TRec >= 0
        ->  TArr is max(TOpp, TRec + 1)
        ;   TArr = TOpp
        ),
        decay_at(Ball, TArr, Target, _),
        Model = run_by(P0, Target, Start, TArr)
    ).

%   creep_prob(+O, -C, -M): the probability that interceptor O runs fast
%   at the ball one of ours holds, and that it runs at the middling speed
%   if not (C = -1 when O is not closing in on a held ball).
creep_prob(O, C, M) :-
    (   val(oppBehaviour(O), B), intercepting(B), B \== press,
        now(Now), \+ rolling_ball(Now, _, _),
        val(ballPos, BP), held_ball(BP)
    ->  soccer_param(held_ball_fast_share, C),
        soccer_param(held_ball_mid_share, M0),
        M is M0 / (1 - C)
    ;   C = -1, M = -1
    ).

%   An interceptor re-aiming at a ball kicked about turns after it every
%   few cycles and closes in at held_ball_approach (fast, middling or slow, the
%   side of creep_prob/2 projected), not at full speed. It stops at the
%   edge of its reach, which it gets to at TArr.
creep_model(P0, BP, Now, Variant, creep(P0, Target, Now, TArr)) :-
    creep_rate(Variant, V),
    soccer_param(kickable_distance, R),
    vec_sub(P0, BP, Away),
    vec_norm(Away, D),
    (   D > R
    ->  vec_unit(Away, U), Edge is 0.9 * R, vec_scale(Edge, U, Off), vec_add(BP, Off, Target),
        TArr is Now + max(1, ceiling((D - Edge) / V))
    ;   Target = P0, TArr is Now + 1
    ).

creep_at(creep(P0, Target, T0, TArr), T, Pos) :-
    K is max(0, floor(T - T0 + 1.0e-9)),
    F is min(1.0, K / max(1, TArr - T0)),
    vec_sub(Target, P0, V),
    vec_scale(F, V, D),
    vec_add(P0, D, Pos).

creep_rate(fast, V) :- !, soccer_param(held_ball_approach_fast, V).
creep_rate(mid, V) :- !, soccer_param(held_ball_approach_mid, V).
creep_rate(slow, V) :- !, soccer_param(held_ball_approach_slow, V).
creep_rate(_, V) :- soccer_param(held_ball_approach, V).

%   One of ours holds the ball with holdBall/2, whose ball the body kicks
%   about every cycle; an interceptor re-aiming at it turns after it
%   instead of running straight at it (opponent_belief.pl, `intercept`).
held_ball(BP) :-
    catch(ll(ballPos, constant(_)), _, fail),
    catch(val(ballKickedAbout, true), _, fail),
    ours_at_ball(BP).

%   One of ours is at the ball.
ours_at_ball(BP) :-
    soccer_param(kickable_distance, R),
    teammate(T), known_pos(T, TP), vec_dist(BP, TP, D), D =< R, !.

%   The projected situation as opponent O sees it: the ball where it comes
%   to rest, every other player where its run ends, O where it is.
projected_obs(Now, O, obs(Now, ball(Rest, [0.0, 0.0]), Ps)) :-
    ll(ballPos, Ball0),
    ball_model(Ball0, Ball),
    decay_at(Ball, 1000000, Rest, _),
    findall(p(P, Pos, [0.0, 0.0], false),
            ( player(P), ( P == O -> known_pos(P, Pos) ; known_dest(P, Pos) ) ), Ps).
