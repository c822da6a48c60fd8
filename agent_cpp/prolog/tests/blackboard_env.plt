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
        env_execute(H, dash(me), R0),
        assertion(R0 == failed(unknown_ability(dash/1))),
        env_execute(H, kickTo(me, 3, 0.5), R4),
        assertion(R4 == failed(bad_arguments(kickTo(me, 3, 0.5)))),
        env_accepts(H, directPass(me, 3, fast), A1),
        assertion(A1 == ok),
        env_accepts(H, directPass(me, 3, [1, 2]), A2),
        assertion(A2 == failed(bad_arguments(directPass(me, 3, [1, 2])))),
        env_execute(H, kickTo(me, foo(1), 0.5), R2),
        assertion(R2 == failed(bad_arguments(kickTo(me, foo(1), 0.5)))),
        env_execute(H, moveToPos(me, [1, foo]), R3),
        assertion(R3 = failed(bad_arguments(_))))).

%   The body's happenings under the body's own names (no domain's words).
test(exogenous_events) :-
    with_env(exog, [], [H, _]>>(
        bb_send_events(H),
        collect(H, [E]>>(E = exog(ball_kicked(_))), Es),
        exclude([E]>>(E = time(_) ; E = done(_)), Es, Es1),
        assertion(Es1 == [exog(playmode(kick_off_own)), exog(pass_received(9)),
                          exog(ball_kicked(opp(5)))]))).

%   Once a cycle the world as one update: set(world, Dict) after time(C).
test(world_each_cycle) :-
    with_env(world, ['--period-ms', '5', '--unum', '4'], [H, _]>>(
        collect(H, [E]>>(E = set(world, _)), Es),
        last_time_block(Es, C, Sets),
        assertion(last(Sets, set(world, _))),
        last(Sets, set(world, W)),
        get_dict(cycle, W, WC),
        assertion(WC == C),
        get_dict(ball, W, Ball), get_dict(vel, Ball, Vel),
        assertion(Vel == [1.0, 0.5]),
        get_dict(params, W, Ps), get_dict(ball_decay, Ps, BD),
        assertion(BD =:= 0.94),
        env_time(H, Now),
        assertion(Now >= C))).

%   The first wait after attaching reports the world the body already had.
test(first_wait_reports_the_world_at_attach) :-
    unique_bb_name(snap, Name),
    start_echo(Name, ['--period-ms', '5'], Pid),
    sleep(0.1),
    setup_call_cleanup(
        env_open([name(Name)], H),
        ( env_wait(H, 0.5, Es),
          assertion(Es = [time(_), exog(playmode(play_on)), set(world, _)|_]) ),
        ( env_close(H), kill_echo(Pid, term) )).

test(the_bodys_ability_table) :-
    with_env(table, [], [H, _]>>(
        env_abilities(H, T),
        assertion(memberchk(ability(directPass, [number, atom], ball_away), T)),
        assertion(memberchk(ability(directPass, [number], ball_away), T)),
        assertion(memberchk(ability(kick, [number, number], sent), T)),
        assertion(memberchk(ability(intercept, [], ball_kickable), T)))).

test(attach_checks_the_controllers_abilities) :-
    unique_bb_name(check, Name),
    start_echo(Name, [], Pid),
    setup_call_cleanup(
        true,
        ( env_open([name(Name), abilities([ability(kickTo, [point, number]),
                                           ability(directPass, [number, any]),
                                           ability(intercept, [])])], H),
          env_close(H),
          catch(env_open([name(Name), abilities([ability(fly, [number])])], _), E1, true),
          assertion(E1 = error(ability_mismatch(fly, not_in_body([number])), _)),
          message_text(E1, T1),
          assertion(sub_string(T1, _, _, _, "ability fly")),
          catch(env_open([name(Name), abilities([ability(goalShot, [number])])], _), E2, true),
          assertion(E2 = error(ability_mismatch(goalShot, arity([number], [[]])), _)),
          catch(env_open([name(Name), abilities([ability(kickTo, [number, number])])], _), E3, true),
          assertion(E3 = error(ability_mismatch(kickTo, types([number, number], _)), _)),
          message_text(E3, T3),
          assertion(sub_string(T3, _, _, _, "kickTo(number, number)")),
          % a refused controller has let the blackboard go
          env_open([name(Name)], H2),
          env_close(H2) ),
        kill_echo(Pid, term)).

test(timeout_without_events) :-
    with_env(quiet, [], [H, _]>>(env_wait(H, 0.05, Es), assertion(Es == []))).

test(body_lost_fails_running_actions) :-
    unique_bb_name(lost, Name),
    start_echo(Name, [], Pid),
    env_open([name(Name)], H),
    env_execute(H, hold_for_test(me), R0),
    assertion(R0 = failed(unknown_ability(_))),
    handle_blackboard(H, BB),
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

%   White box, for the echo body's test commands that are not abilities.
handle_blackboard(H, BB) :- arg(1, H, BB).

bb_send_events(H) :-
    handle_blackboard(H, BB),
    blackboard:bb_send(BB, events, [], _).

message_text(E, Text) :-
    message_to_codes(E, Text).

message_to_codes(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

%  The world updates after the last time(C) of Es.
last_time_block(Es, C, Sets) :-
    reverse(Es, Rev),
    append(RevSets, [time(C)|_], Rev),
    !,
    reverse(RevSets, Sets).
