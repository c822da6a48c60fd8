% On-line execution (docs/LANGUAGE.md section 7): exogenous play-mode changes
% switching withCtrl branches (the paper's Figure 2 top level), several
% agents (own actions only, teammates' effects, ends_when), sensing,
% failures and a lost body.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_simenv').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

:- begin_tests(online).

text("
player(2). player(3).
prim_fluent(playmode). prim_fluent(owner). prim_fluent(expecting).
prim_fluent(partner).
exog_action(changePlaymode(_)).
exog_action(passReceived(_)).
prim_action(move(_)). prim_action(kick(_)).
prim_action(pass(_, _)). prim_action(receive(_)). prim_action(shoot(_)).
prim_action(searchPartner(_)).
prim_action(note). poss(note, true). actor(note, none).
exog_action(heat). prim_fluent(temp). initial_val(temp, 0). causes_val(heat, temp, temp + 1, true).
prim_fluent(notes). initial_val(notes, 0). causes_val(note, notes, notes + 1, true).
poss(move(_), true). poss(kick(_), true).
poss(pass(P, _), owner = P). poss(receive(_), true). poss(shoot(P), owner = P).
poss(searchPartner(_), true).
senses(searchPartner(_), partner).
causes_val(changePlaymode(PM), playmode, PM, legal(PM)).
causes_val(pass(_, Q), expecting, Q, true).
causes_val(passReceived(P), owner, P, true).
def(legal(PM), prolog(memberchk(PM, [before_kick_off, play_on, free_kick_own]))).
ends_when(receive(Q), owner = Q).
initial_val(playmode, before_kick_off). initial_val(owner, 2).
initial_val(expecting, nobody). initial_val(partner, nil).

proc(place_on_field(Own),
     while(true, pi(t, [?(t = now), move(Own), waitFor(now >= t + 1)]))).
proc(play_soccer(Own), [kick(Own), waitFor(false)]).
% Figure 2: the top level
proc(soccer_agent(Own),
     pconc([ withCtrl(playmode = before_kick_off, place_on_field(Own)),
             withCtrl(playmode = play_on, play_soccer(Own)) ])).
proc(double(Own), [pass(Own, 3), receive(3), shoot(3)]).
proc(find_partner(Own), [searchPartner(Own), ?(neg(partner = nil)), pass(Own, partner)]).
").

dom(D) :- text(T), test_domain(online_dom, T, D).

sends(Evs, Sends) :-
    include([E]>>get_dict(kind, E, "send"), Evs, Ss),
    maplist([E, T-A-O]>>(get_dict(time, E, T), get_dict(action, E, A), get_dict(own, E, O)), Ss, Sends).

test(figure2_playmode_change_switches_withctrl_branch) :-
    dom(D),
    run_json(D, soccer_agent(2),
             [agent(2), max_idle(2), script([at(3.5, exog(changePlaymode(play_on))), end_time(10)])],
             result(Status, _, Ex), Evs),
    assertion(Status == blocked),
    assertion(Ex == [move(2), move(2), move(2), move(2), kick(2)]),
    sends(Evs, Sends),
    assertion(Sends == [0-"move(2)"-true, 1-"move(2)"-true, 2-"move(2)"-true,
                        3-"move(2)"-true, 3.5-"kick(2)"-true]).

test(figure2_playmode_switch_in_projection) :-
    % off-line, a modelled play-mode change cuts one withCtrl branch off and
    % lets the next one run
    dom(D), icp_context(D, [], Ctx),
    timed_steps(Ctx,
                pconc([ withCtrl(playmode = before_kick_off,
                                 [waitFor(now >= 2), move(2), waitFor(now >= 10), move(2)]),
                        withCtrl(playmode = play_on, kick(2)),
                        [waitFor(now >= 5), changePlaymode(play_on)] ]),
                Steps, End),
    pairs_keys_values(Steps, Times, Acts),
    assertion(Acts == [move(2), changePlaymode(play_on), kick(2)]),
    assertion(maplist([T, E]>>(abs(T - E) < 1.0e-9), Times, [2, 5, 5])),
    assertion(End = blocked(_)).

test(illegal_playmode_is_ignored_by_condition) :-
    dom(D),
    icp_run_sim(D, soccer_agent(2),
                [max_idle(2), script([at(1.5, exog(changePlaymode(bogus))), end_time(3)])],
                result(_, S, Ex)),
    icp_context(D, [], Ctx),
    icp_eval(Ctx, S, playmode, PM),
    assertion(PM == before_kick_off),
    assertion(\+ memberchk(kick(2), Ex)).

test(agent_sends_only_own_actions_and_waits_for_teammate) :-
    dom(D),
    run_json(D, double(2), [agent(2), script([at(4, exog(passReceived(3)))])],
             result(done, _, Ex), Evs),
    assertion(Ex == [pass(2, 3)]),
    sends(Evs, Sends),
    assertion(Sends == [0-"pass(2,3)"-true, 0-"receive(3)"-false, 4-"shoot(3)"-false]),
    include([E]>>get_dict(kind, E, "wait"), Evs, Waits),
    assertion(Waits = [_]).

test(teammate_view_of_the_same_plan) :-
    dom(D),
    icp_run_sim(D, double(2), [agent(3), script([at(4, exog(passReceived(3)))])],
                result(done, S, Ex)),
    assertion(Ex == [receive(3), shoot(3)]),
    icp_context(D, [], Ctx),
    % the teammate's pass was not sent, its expected effect was applied
    icp_eval(Ctx, S, expecting, E), assertion(E == 3).

test(sensing_action_sets_fluent) :-
    dom(D),
    icp_run_sim(D, find_partner(2), [agent(2), script([sense(searchPartner(2), 3)])],
                result(done, _, Ex)),
    assertion(Ex == [searchPartner(2), pass(2, 3)]).

test(sensing_in_json_trace) :-
    dom(D),
    run_json(D, find_partner(2), [script([sense(searchPartner(_), 3)])], _, Evs),
    include([E]>>get_dict(kind, E, "sense"), Evs, [S]),
    assertion(S.value == "3").

test(failed_action_stops_with_reason, [St == failed(pass(2, 3), blocked_by_opponent)]) :-
    dom(D),
    icp_run_sim(D, double(2), [agent(2), script([outcome(pass(2, 3), failed(blocked_by_opponent))])],
                result(St, _, _)).

test(lost_body_stops, [St == lost(body_gone)]) :-
    dom(D),
    icp_run_sim(D, soccer_agent(2), [script([at(2.5, lost(body_gone))])], result(St, _, _)).

test(world_updates_in_arrival_order) :-
    dom(D),
    icp_run_sim(D, [waitFor(owner = 3), kick(2)],
                [script([at(1, set(owner, 3)), at(1, set(owner, 2)), at(2, set(owner, 3))])],
                result(done, S, _)),
    icp_eval_now(D, S, T),
    assertion(T =:= 2).

icp_eval_now(D, S, T) :- icp_context(D, [], C), icp_eval(C, S, now, T).

test(two_identical_exogenous_events_are_two_events) :-
    dom(D),
    icp_run_sim(D, [waitFor(temp >= 2), kick(2)],
                [script([at(1, exog(heat)), at(1, exog(heat)), at(3, exog(heat))])],
                result(done, S, _)),
    icp_context(D, [], C), icp_eval(C, S, [temp, now], V),
    assertion(V == [2, 1]).

test(wait_horizon_limits_prediction) :-
    % beyond the wait horizon the simulated clock moves by idle_timeout steps
    dom(D),
    run_json(D, [waitFor(now >= 7.5), kick(2)], [wait_horizon(2), idle_timeout(1)], result(done, _, _), Evs),
    last(Evs, End), assertion(End.time =:= 7.5),
    run_json(D, [waitFor(now >= 7.5), kick(2)], [], result(done, _, _), Evs2),
    last(Evs2, End2), assertion(End2.time =:= 7.5).

test(bad_event_is_ignored_with_warning) :-
    dom(D),
    icp_run_sim(D, [waitFor(owner = 3), kick(2)],
                [script([at(1, exog(noSuchAction)), at(2, set(owner, 3))])],
                result(done, _, Ex)),
    assertion(Ex == [kick(2)]).

test(bookkeeping_action_never_sent) :-
    dom(D),
    icp_run_sim(D, [note, kick(2), note], [], result(done, S, Ex)),
    assertion(Ex == [kick(2)]),
    icp_context(D, [], Ctx), icp_eval(Ctx, S, notes, N), assertion(N =:= 2).

test(simenv_interface) :-
    env_open([script([at(2, exog(a)), at(2, exog(a)), at(5, set(f, 1)), end_time(8)])], H),
    env_wait(H, 0, E0), assertion(E0 == []),
    env_wait(H, 10, E1), assertion(E1 == [time(2), exog(a), exog(a)]),
    env_wait(H, 1, E2), assertion(E2 == [time(3)]),
    env_wait(H, 10, E3), assertion(E3 == [time(5), set(f, 1)]),
    env_wait(H, 10, E4), assertion(E4 == [time(8)]),
    env_wait(H, 10, E5), assertion(E5 == []),
    env_time(H, T), assertion(T =:= 8),
    env_execute(H, kick, R), assertion(R == ok),
    sim_executed(H, X), assertion(X == [kick]).

:- end_tests(online).
