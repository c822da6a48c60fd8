/*  The soccer domain in the interpreter's simulated environment: it loads
    and passes the load-time checks; projections from the paper's Figure 8
    situation give the expected plan and probabilities; the on-line double
    pass of both agents; the 0.7/0.3 opponent models; a play-mode change
    interrupts the plan.

    run: swipl tests/run_plunit.pl domain/tests/soccer_domain.plt
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../soccer/soccer.pl'], Dom),
   absolute_file_name(Dom, DomAbs),
   assertz(soccer_file(DomAbs)),
   atomic_list_concat([Dir, '/soccer_fixtures.pl'], Fix),
   use_module(Fix).

%   The domain is loaded once per process (module soccer_domain_test).
soccer(Dom) :-
    Dom = soccer_domain_test,
    (   current_module(Dom), current_predicate(Dom:'$icp_decl'/3)
    ->  true
    ;   soccer_file(F), icp_load_domain(F, Dom, [module(Dom)])
    ).

%   A state from a list of Fluent = Raw updates on top of the initial one.
state_of(Updates, Ctx, S) :-
    soccer(Dom),
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S0),
    foldl(set_update(Ctx), Updates, S0, S).

set_update(Ctx, F = V, S0, S) :- icp_state:state_set(Ctx, S0, F, V, S).

proj(World, Cond, Prog, Prob, Stats) :-
    world_updates(World, Ups),
    state_of(Ups, Ctx, S),
    icp_pproj_stats(Ctx, S, Cond, Prog, Prob, Stats).

%   Run Prog on-line as agent Ag against the simulated world; Trace is the
%   human-readable trace as a list of lines.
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

:- begin_tests(soccer_load).

test(loads_and_checks) :-
    soccer(Dom),
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S),
    icp_eval(Ctx, S, playmode, PM),
    assertion(PM == before_kick_off).

test(figures_procedures_present) :-
    soccer(Dom),
    forall(member(P, [soccer_agent, play_soccer, try_double_passes(_),
                      try_double_pass(_, _), execute_double_pass(_, _),
                      try_direct_pass(_, _), prob_intercept_direct_pass(_, _),
                      try_goal_shot(_)]),
           assertion(icp_domain:dom_is_proc(Dom, P))).

test(illegal_playmode_ignored) :-
    state_of([], Ctx, S0),
    icp_progress(Ctx, S0, changePlaymode(play_on), S1),
    icp_progress(Ctx, S1, changePlaymode(no_such_mode), S2),
    icp_eval(Ctx, S2, playmode, PM),
    assertion(PM == play_on).

%   The server's infringement modes are play modes too: an offside stops
%   play as a kick-in does (withCtrl(playmode = play_on, ...)).
test(infringement_playmodes_known) :-
    state_of([], Ctx, S0),
    forall(member(PM, [offside_own, foul_charge_opp, back_pass_own, free_kick_fault_opp,
                       catch_fault_own, indirect_free_kick_opp]),
           ( icp_progress(Ctx, S0, changePlaymode(PM), S1),
             icp_eval(Ctx, S1, playmode, V),
             assertion(V == PM) )).

:- end_tests(soccer_load).

:- begin_tests(soccer_projection).

test(double_pass_figure8, [true(Prob =:= 1.0)]) :-
    proj(figure8, has_ball(2), try_double_pass(2, 3), Prob, stats(1, 1, _)).

test(direct_pass_figure8, [true(Prob =:= 1.0)]) :-
    proj(figure8, has_ball(3), try_direct_pass(2, 3), Prob, stats(1, 2, _)).

%   An opponent 2 m beside the pass way: the sophisticated model (0.7)
%   intercepts, the slow one (0.3) does not.
test(opponent_models_07_03, [true(abs(Prob - 0.3) < 1.0e-9)]) :-
    proj(side_opponent(2.0), has_ball(3), try_direct_pass(2, 3), Prob, stats(1, 2, _)).

test(opponent_models_both_intercept, [true(Prob =:= 0.0)]) :-
    proj(side_opponent(0.0), has_ball(3), try_direct_pass(2, 3), Prob, _).

test(opponent_models_none_intercepts, [true(Prob =:= 1.0)]) :-
    proj(side_opponent(9.0), has_ball(3), try_direct_pass(2, 3), Prob, _).

%   A second opponent standing at the free position: the pass back fails.
test(double_pass_blocked, [true(Prob =:= 0.0)]) :-
    proj(figure8_blocked, has_ball(2), try_double_pass(2, 3), Prob, _).

%   The first pass reaches Player 3 at cycle 6; it holds the ball until
%   Player 2 is near the free position and passes back at 18; Player 2,
%   running, needs two turns to face the ball (the server's inertia) and
%   has it at 29 (at 27 when it was projected to turn like a standing
%   player).
test(projected_arrival_times) :-
    world_updates(figure8, Ups),
    state_of(Ups, Ctx, S),
    once(icp_offline(Ctx, try_double_pass(2, 3), S, run(Steps, SF))),
    once(nth1(I1, Steps, act(holdBall(3, _)))), I0 is I1 - 2,
    nth1(I0, Steps, time(TFirst)),
    once(nth1(I2, Steps, act(kickTo(3, _, _)))), I3 is I2 - 1,
    nth1(I3, Steps, time(TBack)),
    icp_eval(Ctx, SF, now, TEnd),
    assertion(TFirst =:= 6),
    assertion(TBack =:= 18),
    assertion(TEnd =:= 29),
    icp_eval(Ctx, SF, dist(ballPos, playerPos(2)), D),
    assertion(D =< 1.0).

:- end_tests(soccer_projection).

:- begin_tests(soccer_online).

test(ball_holder_plans_double_pass) :-
    online(2, figure8, [], play_soccer, Status, Executed, Lines),
    assertion(Status == done),
    assertion(Executed = [directPass(2, 3, pass_NORMAL), moveToPos(2, _), receivePass(2)]),
    assertion(has_line(Lines, "write(PLANNED DOUBLE PASS.)")),
    assertion(has_line(Lines, " (cached result)")),
    assertion(has_line(Lines, "Prob. Proj. Test pproj(")),
    assertion(has_line(Lines, "send(nextSkill(3), receivePass)")).

test(partner_plans_same_double_pass) :-
    online(2, figure8, [], play_soccer, _, Ex2, L2),
    online(3, figure8, [], play_soccer, Status, Ex3, L3),
    assertion(Status == done),
    assertion(Ex3 = [receivePass(3), holdBall(3, 100, Free), kickTo(3, Free, 0.8)]),
    assertion(memberchk(moveToPos(2, Free), Ex2)),
    skill_lines(L2, S2),
    skill_lines(L3, S3),
    assertion(S2 == S3).

%   The skills an agent's trace shows, whether its own or followed for a
%   teammate (marked "(for P)").
skill_lines(Lines, Skills) :-
    include([L]>>sub_string(L, _, _, _, "nextSkill"), Lines, Ls),
    maplist([L, K]>>( sub_string(L, B, _, _, "   (for ") -> sub_string(L, 0, B, _, K) ; K = L ), Ls, Skills).

%   A pass on its way belongs to its receiver: 3 goes for it, not 2, who
%   is nearer (an aborted plan left the pass to nobody).
test(rolling_pass_is_the_receivers) :-
    online(3, pass_under_way, [], pi(O, [?(ball_holder(O)), intercept(O)]), Status, Executed, _),
    assertion(Status == done),
    assertion(Executed == [intercept(3)]).

%   While 2 holds the ball, 3, whose lane is blocked, runs to an open
%   point within 4 m, and neither agent waits for it to get there; with
%   the lane open (the opponent 9 m beside it) 3 stays.
test(support_run_gets_open) :-
    online(3, lane_blocked, [], support_run(2), Status, Executed, _),
    assertion(Status == done),
    Executed = [getOpen(3, [X, Y])],
    assertion(abs(Y) > 1.0),
    assertion(sqrt((X - 15)**2 + Y**2) =< 4.0 + 1.0e-9),
    online(2, lane_blocked, [], support_run(2), Status2, Executed2, _),
    assertion(Status2 == done),
    assertion(Executed2 == []),
    online(3, side_opponent(9.0), [], support_run(2), _, Executed3, _),
    assertion(Executed3 == []).

%   The paper's selection (Figure 3): the gate and thresholds; play_soccer
%   ranks instead (prediction.plt, direct_pass_when_blocked).
test(direct_pass_when_double_pass_blocked) :-
    online(2, figure8_blocked, [], play_soccer_figure3, Status, Executed, Lines),
    assertion(Status == done),
    assertion(Executed == [directPass(2, 3, pass_NORMAL)]),
    assertion(has_line(Lines, "write(PLANNED DIRECT PASS.)")),
    assertion(\+ has_line(Lines, "DOUBLE PASS")).

test(goal_shot_near_goal) :-
    online(2, goal_chance, [], play_soccer, Status, Executed, Lines),
    assertion(Status == done),
    assertion(Executed == [goalShot(2)]),
    assertion(has_line(Lines, "write(PLANNED GOAL SHOT.)")).

%   The referee stops play while the first pass is under way: the play_on
%   branch of soccer_agent is cut off, the ball holder never runs for the
%   pass back's reception, and the interruption branch takes over.
test(playmode_change_interrupts) :-
    online(2, figure8, [at(0, exog(changePlaymode(play_on))),
                        at(4, exog(changePlaymode(free_kick_opp))),
                        end_time(40)],
           soccer_agent, _, Executed, Lines),
    assertion(memberchk(directPass(2, 3, pass_NORMAL), Executed)),
    assertion(\+ memberchk(receivePass(2), Executed)),
    assertion(has_line(Lines, "exog(changePlaymode(free_kick_opp))")),
    assertion(has_line(Lines, "write(PLAY INTERRUPTED BY THE REFEREE.)")).

:- end_tests(soccer_online).
