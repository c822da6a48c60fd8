:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../blackboard_env').
:- use_module(echo_body).

:- meta_predicate with_env(+, +, 2).
with_env(Tag, Extra, Goal) :-
    unique_bb_name(Tag, Name),
    start_echo(Name, Extra, Pid),
    setup_call_cleanup(
        env_open([name(Name), agent(me)], H),
        call(Goal, H, Pid),
        ( env_close(H), kill_echo(Pid, term) )).

%  Collects events until one satisfies Stop (or 50 waits).
collect(H, Stop, Events) :- collect(H, Stop, 50, Events).
collect(_, _, 0, []) :- !.
collect(H, Stop, N, Events) :-
    env_wait(H, 0.1, Es),
    (   member(E, Es), call(Stop, E)
    ->  Events = Es
    ;   N1 is N - 1,
        collect(H, Stop, N1, Rest),
        append(Es, Rest, Events)
    ).

is_done(done(_)).
is_end(done(_)).
is_end(failed(_, _)).
is_lost(lost(_)).
is_time(time(_)).

:- begin_tests(blackboard_env).

test(open_needs_a_name, error(domain_error(blackboard_env_options(_), _))) :-
    env_open([agent(me)], _).

test(open_waits_for_the_body, true(Es == [done(dash(me, 20))])) :-
    unique_bb_name(late, Name),
    start_echo_later(Name, 0.3, Pid),
    env_open([name(Name), open_timeout(5)], H),
    env_execute(H, dash(me, 20), ok),
    collect(H, is_end, Es),
    env_close(H),
    kill_echo(Pid, term).

test(actions_end_with_the_action_term) :-
    with_env(exec, [], [H, _]>>(
        env_execute(H, kickTo(me, [10, 5.5], 0.5), R1),
        assertion(R1 == ok),
        collect(H, is_end, E1),
        assertion(E1 == [done(kickTo(me, [10, 5.5], 0.5))]),
        env_execute(H, directPass(me, 3, fast), ok),
        collect(H, is_end, E2),
        assertion(E2 == [done(directPass(me, 3, fast))]))).

test(unknown_and_bad_actions) :-
    with_env(bad, [], [H, _]>>(
        env_execute(H, fly(me, 3), R1),
        assertion(R1 == failed(unknown_ability(fly/2))),
        env_execute(H, kickTo(me, foo(1), 0.5), R2),
        assertion(R2 == failed(bad_arguments(kickTo(me, foo(1), 0.5)))),
        env_execute(H, moveToPos(me, [1, foo]), R3),
        assertion(R3 = failed(bad_arguments(_))))).

test(exogenous_events) :-
    with_env(exog, [], [H, _]>>(
        bb_send_events(H),
        collect(H, [E]>>(E = exog(ballKicked(_))), Es),
        exclude([E]>>(E = time(_) ; E = done(_)), Es, Es1),
        assertion(Es1 == [exog(changePlaymode(kick_off_own)), exog(passReceived(9)),
                          exog(ballKicked(opp(5)))]))).

test(world_updates_each_cycle) :-
    with_env(world, ['--period-ms', '5', '--unum', '4'], [H, _]>>(
        collect(H, is_time, Es),
        last_time_block(Es, C, Sets),
        Cf is float(C), NCf is -Cf,
        assertion(memberchk(set(ballPos, decay([Cf, 0.0], [1.0, 0.5], C, 0.94)), Sets)),
        assertion(memberchk(set(playerPos(4), decay([NCf, 1.0], [0.0, 0.0], C, 0.4)), Sets)),
        assertion(memberchk(set(playerDir(4), 90.0), Sets)),
        assertion(memberchk(set(kickable(4), true), Sets)),
        assertion(memberchk(set(ballOwner(4), true), Sets)),
        assertion(memberchk(set(playerPos(opp(5)), decay([10.0, -3.0], [0.2, 0.0], C, 0.4)), Sets)),
        assertion(memberchk(set(kickable(opp(5)), false), Sets)),
        assertion(memberchk(set(score, [1, 0]), Sets)),
        env_time(H, Now),
        assertion(Now >= C))).

test(timeout_without_events) :-
    with_env(quiet, [], [H, _]>>(env_wait(H, 0.05, Es), assertion(Es == []))).

test(body_lost_fails_running_actions) :-
    unique_bb_name(lost, Name),
    start_echo(Name, [], Pid),
    env_open([name(Name)], H),
    env_execute(H, hold_for_test(me), R0),
    assertion(R0 = failed(unknown_ability(_))),
    H = bb_env(BB, _),
    blackboard:bb_send(BB, hold, [], holding(me), _),
    sleep(0.1),
    kill_echo(Pid, kill),
    env_wait(H, 1, Es),
    assertion(Es == [failed(holding(me), body_lost), lost(body_died)]),
    env_execute(H, dash(me, 10), R),
    assertion(R == failed(body_lost)),
    env_close(H),
    atom_concat('/dev/shm', Name, File),   % a killed body leaves its segment
    (   exists_file(File) -> delete_file(File) ; true ).

:- end_tests(blackboard_env).

bb_send_events(bb_env(BB, _)) :-
    blackboard:bb_send(BB, events, [], _).

%  The world updates after the last time(C) of Es.
last_time_block(Es, C, Sets) :-
    reverse(Es, Rev),
    append(RevSets, [time(C)|_], Rev),
    !,
    reverse(RevSets, Sets).
