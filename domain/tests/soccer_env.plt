/*  soccer_env (the soccer agent's environment adapter) around the
    interpreter's simulated environment: pass modes, repeated kicks, the
    beliefs about the opponents; around the blackboard environment (the
    icp_bb_echo body): the body's world and happenings in the soccer
    domain's words.

    run: swipl tests/run_plunit.pl domain/tests/soccer_env.plt
*/
:- use_module(library(plunit)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icp_simenv'], Sim),
   use_module(Sim),
   atomic_list_concat([Dir, '/../soccer/soccer_env'], Env),
   use_module(Env, []),
   atomic_list_concat([Dir, '/../../agent_cpp/prolog/blackboard_env'], Bb),
   use_module(Bb, []),
   atomic_list_concat([Dir, '/../../agent_cpp/prolog/tests/echo_body'], Echo),
   use_module(Echo).

open_env(Script, Extra, H) :-
    soccer_env:env_open([inner(icp_simenv), agent(2), script(Script)|Extra], H).

inner_handle(soccer_env(_, IH, _), IH).

executed(H, As) :- inner_handle(H, IH), icp_simenv:sim_executed(IH, As).

:- begin_tests(soccer_env).

test(pass_mode_named_for_the_body) :-
    open_env([], [], H),
    soccer_env:env_execute(H, directPass(2, 3, pass_NORMAL), R),
    assertion(R == ok),
    executed(H, As),
    assertion(As == [directPass(2, 3, normal)]).

test(other_actions_unchanged) :-
    open_env([], [], H),
    soccer_env:env_execute(H, kickTo(2, [1.0, 2.0], 0.8), ok),
    executed(H, [kickTo(2, [1.0, 2.0], 0.8)]).

test(repeated_kicks_reported_once) :-
    open_env([ at(1, exog(ballKicked(3))), at(2, exog(ballKicked(3))),
               at(3, exog(ballKicked(2))), at(4, exog(ballKicked(3))) ], [], H),
    findall(K, ( between(1, 4, _), soccer_env:env_wait(H, 1, Es),
                 member(exog(ballKicked(K)), Es) ), Ks),
    assertion(Ks == [3, 2, 3]).

%   Two world updates in which the opponent runs straight at the ball the
%   ball holder has: the second one carries the belief about it, which
%   has moved from the prior towards going for the ball.
test(opponent_belief_follows_the_world) :-
    World = [ set(ballPos, decay([0.5, 0.0], [0.0, 0.0], C, 0.94)),
              set(playerPos(2), decay([0.0, 0.0], [0.0, 0.0], C, 0.4)),
              set(kickable(2), true),
              set(playerPos(opp(1)), decay(P, V, C, 0.4)) ],
    findall(at(C, E), ( member(C-P-V, [1-[6.0, 0.0]-[0.0, 0.0], 2-[5.4, 0.0]-[-0.24, 0.0]]),
                        member(E, World) ), Script),
    open_env(Script, [], H),
    soccer_env:env_wait(H, 1, E1),
    soccer_env:env_wait(H, 1, E2),
    assertion(memberchk(set(oppBelief(opp(1)), _), E1)),
    memberchk(set(oppBelief(opp(1)), B), E2),
    opponent_belief:prior_belief(Prior),
    memberchk(intercept-W, B), memberchk(intercept-W0, Prior),
    assertion(W > W0),
    memberchk(stand-S, B), memberchk(stand-S0, Prior),
    assertion(S < S0).

%   The body's world (set(world, W) from the transport) as the soccer
%   fluents, the body's happenings as the domain's exogenous actions.
test(the_bodys_world_in_soccer_words) :-
    unique_bb_name(soccer, Name),
    start_echo(Name, ['--period-ms', '5', '--unum', '4'], Pid),
    setup_call_cleanup(
        soccer_env:env_open([name(Name), agent(4)], H),
        ( bb_collect(H, [E]>>(E = set(score, _)), 60, Es),
          last_world(Es, C, Sets),
          Cf is float(C), NCf is -Cf,
          assertion(memberchk(set(ballPos, decay([Cf, 0.0], [1.0, 0.5], C, 0.94)), Sets)),
          assertion(memberchk(set(playerPos(4), decay([NCf, 1.0], [0.0, 0.0], C, 0.4)), Sets)),
          assertion(memberchk(set(playerDir(4), 90.0), Sets)),
          assertion(memberchk(set(kickable(4), true), Sets)),
          assertion(memberchk(set(ballOwner(4), true), Sets)),
          assertion(memberchk(set(playerPos(opp(5)), decay([10.0, -3.0], [0.2, 0.0], C, 0.4)), Sets)),
          assertion(memberchk(set(kickable(opp(5)), false), Sets)),
          assertion(memberchk(set(score, [1, 0]), Sets)),
          assertion(\+ memberchk(set(world, _), Es)),
          soccer_env:env_execute(H, kickTo(4, [1.0, 2.0], 0.5), ok),
          bb_collect(H, [E2]>>(E2 = done(_)), 60, Es2),
          assertion(memberchk(done(kickTo(4, [1.0, 2.0], 0.5)), Es2)) ),
        ( soccer_env:env_close(H), kill_echo(Pid, term) )).

test(the_bodys_happenings_as_exogenous_actions) :-
    soccer_world:soccer_events([exog(playmode(kick_off_own)), exog(pass_received(9)),
                                exog(ball_kicked(opp(5))), time(3), exog(other)], Es),
    assertion(Es == [exog(changePlaymode(kick_off_own)), exog(passReceived(9)),
                     exog(ballKicked(opp(5))), time(3), exog(other)]).

:- end_tests(soccer_env).

bb_collect(_, _, 0, []) :- !.
bb_collect(H, Stop, N, Events) :-
    soccer_env:env_wait(H, 0.1, Es),
    (   member(E, Es), call(Stop, E)
    ->  Events = Es
    ;   N1 is N - 1,
        bb_collect(H, Stop, N1, Rest),
        append(Es, Rest, Events)
    ).

%   The updates after the last time(C) of Es.
last_world(Es, C, Sets) :-
    reverse(Es, Rev),
    append(RevSets, [time(C)|_], Rev),
    !,
    reverse(RevSets, Sets).
