:- use_module(library(plunit)).
:- use_module(library(time)).
:- use_module('../blackboard').
:- use_module(echo_body).

:- meta_predicate with_echo(+, +, 3).
with_echo(Tag, Extra, Goal) :-
    unique_bb_name(Tag, Name),
    start_echo(Name, Extra, Pid),
    setup_call_cleanup(
        bb_open(Name, BB),
        call(Goal, BB, Pid, Name),
        ( bb_close(BB), kill_echo(Pid, term) )).

%  Waits until at least N events arrived, in order.
wait_events(BB, N, Events) :- wait_events(BB, N, 50, Events).
wait_events(_, N, _, []) :- N =< 0, !.
wait_events(_, _, 0, []) :- !.
wait_events(BB, N, Tries, Events) :-
    bb_wait_event(BB, 0.1, Es),
    length(Es, K),
    N1 is N - K, T1 is Tries - 1,
    wait_events(BB, N1, T1, Rest),
    append(Es, Rest, Events).

:- begin_tests(blackboard_open).

test(missing_segment, error(existence_error(blackboard, '/icp_bb_plt_does_not_exist'))) :-
    bb_open('/icp_bb_plt_does_not_exist', _).

test(version_refused, [true(Kind-Msg == version_mismatch-true)]) :-
    unique_bb_name(ver, Name),
    start_echo(Name, ['--fake-layout-version', '42'], Pid),
    catch(bb_open(Name, _), error(blackboard_error(Kind, Name), context(_, Text)), true),
    kill_echo(Pid, term),
    (   sub_atom(Text, _, _, _, 'layout version 42 (written by the body'),
        sub_atom(Text, _, _, _, 'controller (foreign library) speaks layout version 5')
    ->  Msg = true
    ;   Msg = Text
    ).

test(one_controller_only) :-
    with_echo(busy, [], [_BB, _, Name]>>
              catch(bb_open(Name, _), error(permission_error(open, blackboard, Name), _), true)).

test(closed_handle_is_an_error) :-
    unique_bb_name(closed, Name),
    start_echo(Name, [], Pid),
    bb_open(Name, BB),
    bb_close(BB),
    bb_close(BB),
    catch(bb_world(BB, _), error(existence_error(blackboard, _), _), true),
    kill_echo(Pid, term).

:- end_tests(blackboard_open).

:- begin_tests(blackboard_world).

test(world_dict) :-
    with_echo(world, ['--period-ms', '5', '--unum', '9'], check_world).

check_world(BB, _, _) :-
        wait_events(BB, 3, _),
        bb_world(BB, W),
        assertion(W.cycle >= 1),
        C is float(W.cycle),
        assertion(W.ball.pos == [C, 0.0]),
        assertion(W.ball.vel == [1.0, 0.5]),
        assertion(W.self == 9),
        assertion(W.side == l),
        assertion(W.playmode == play_on),
        assertion(W.score == [1, 0]),
        assertion(W.body == attached),
        W.players = [Me, Opp],
        assertion(Me.id == 9), assertion(Me.kickable == true), assertion(Me.self == true),
        NC is -C, assertion(Me.pos == [NC, 1.0]),
        assertion(Opp.id == opp(5)), assertion(Opp.goalie == true),
        assertion(Opp.team == opp), assertion(Opp.pos == [10.0, -3.0]).

test(cycle_events_follow_the_world) :-
    with_echo(cycles, ['--period-ms', '2'], [BB, _, _]>>(
        wait_events(BB, 5, Es),
        include([E]>>(E = cycle(_)), Es, Cs),
        findall(C, member(cycle(C), Cs), Ns),
        assertion(msort(Ns, Ns)),
        length(Ns, L), assertion(L >= 5))).

:- end_tests(blackboard_world).

:- begin_tests(blackboard_queues).

test(done_with_tags_in_order) :-
    with_echo(order, [], [BB, _, _]>>(
        numlist(1, 200, Is),
        send_and_collect(BB, Is, Es),
        findall(T, member(done(_, T), Es), Tags),
        findall(step(I), member(I, Is), Want),
        assertion(Tags == Want),
        findall(Id, member(started(Id, _), Es), Started),
        assertion(Started == Is))).

test(default_tag_and_failure) :-
    with_echo(fail, [], [BB, _, _]>>(
        bb_send(BB, fail, [3, far], Id),
        wait_events(BB, 2, Es),
        assertion(Es == [started(Id, fail(3, far)), failed(Id, fail(3, far), asked_to_fail)]))).

test(bad_parameter, error(type_error(ability_parameter, foo(1)))) :-
    with_echo(badp, [], [BB, _, _]>>bb_send(BB, dash, [foo(1)], _)).

test(timeout_returns_empty) :-
    with_echo(timeout, [], [BB, _, _]>>(
        bb_wait_event(BB, 0.05, Es),
        assertion(Es == []))).

test(overflow_reported) :-
    with_echo(flood, [], [BB, _, _]>>(
        bb_send(BB, flood, [400], _),
        overflows_reach(BB, 146, 100),
        bb_wait_event(BB, 0.5, Es),
        assertion(memberchk(overflow(events, _), Es)),
        memberchk(overflow(events, N), Es),
        length(Es, L),
        % 256 queued (2 ability events + 254 cycles), the rest counted.
        assertion(N =:= 402 - 256),
        assertion(L =:= 257))).

test(wait_handles_signals, throws(time_limit_exceeded)) :-
    with_echo(signal, [], [BB, _, _]>>call_with_time_limit(0.2, bb_wait_event(BB, 30, _))).

:- end_tests(blackboard_queues).

:- begin_tests(blackboard_liveness).

test(body_killed) :-
    unique_bb_name(kill, Name),
    start_echo(Name, [], Pid),
    bb_open(Name, BB),
    assertion(bb_alive(BB)),
    bb_send(BB, hold, [], Id),
    wait_events(BB, 1, [started(Id, hold)]),
    kill_echo(Pid, kill),
    assertion(\+ bb_alive(BB)),
    bb_wait_event(BB, 1, Es),
    assertion(Es == [failed(Id, hold, body_lost), lost(body_died)]),
    bb_wait_event(BB, 1, Es2),
    assertion(Es2 == [lost(body_died)]),
    catch(bb_send(BB, dash, [1], _), error(blackboard_error(body_lost, _), _), true),
    bb_close(BB),
    catch(blackboard_unlink(Name), _, true).

test(body_exits) :-
    unique_bb_name(exit, Name),
    start_echo(Name, [], Pid),
    bb_open(Name, BB),
    kill_echo(Pid, term),
    bb_wait_event(BB, 1, Es),
    assertion(Es == [lost(body_exited)]),
    bb_close(BB).

test(body_restarted) :-
    unique_bb_name(restart, Name),
    start_echo(Name, [], Pid),
    bb_open(Name, BB),
    bb_send(BB, hold, [], Id),
    wait_events(BB, 1, _),
    kill_echo(Pid, kill),
    start_echo(Name, [], Pid2),
    assertion(bb_alive(BB)),
    bb_wait_event(BB, 1, Es),
    assertion(Es == [failed(Id, hold, body_restarted), restarted(2)]),
    bb_status(BB, S),
    assertion(S.generation == 2),
    bb_send(BB, dash, [10], Id2),
    wait_events(BB, 2, Es2),
    assertion(Es2 == [started(Id2, dash(10)), done(Id2, dash(10))]),
    bb_close(BB),
    kill_echo(Pid2, term).

:- end_tests(blackboard_liveness).

%  Waits (at most Tries times 50 ms) until the body counted N overflows.
overflows_reach(BB, N, Tries) :-
    bb_status(BB, S),
    (   S.event_overflows >= N
    ->  true
    ;   Tries > 0
    ->  sleep(0.05), T1 is Tries - 1, overflows_reach(BB, N, T1)
    ;   true
    ).

%  Sends in batches of 20 (the event queue holds 256) and collects the events.
send_and_collect(_, [], []) :- !.
send_and_collect(BB, Is, Es) :-
    length(Is, L), N is min(20, L), length(Batch, N), append(Batch, Rest, Is),
    forall(member(I, Batch), (bb_send(BB, kickTo, [[I, 2.5], 0.5], step(I), Id), assertion(Id == I))),
    N2 is 2*N, wait_events(BB, N2, Es1),
    send_and_collect(BB, Rest, Es2),
    append(Es1, Es2, Es).

blackboard_unlink(Name) :-
    atom_concat('/dev/shm', Name, File),
    (   exists_file(File) -> delete_file(File) ; true ).
