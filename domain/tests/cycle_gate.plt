/*  The cycle gate against a stand-in for the server's trainer port: it
    answers (think) with (done) only once every agent reported idle at
    that cycle, changes the play mode when asked, and passes a silent
    agent over after its timeout.

    run: swipl tests/run_plunit.pl domain/tests/cycle_gate.plt
*/
:- use_module(library(plunit)).
:- use_module(library(socket)).
:- use_module(library(time)).
:- use_module(library(process)).
:- use_module(library(readutil)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../soccer/cycle_gate.pl'], G),
   assertz(gate_file(G)).

%   start_gate(+Extra, -Server, -GatePort, -Pid, -Out): a UDP socket playing
%   the server, and the gate connected to it.
start_gate(Extra, S, GatePort, Pid, Out) :-
    udp_socket(S),
    tcp_bind(S, ip(127,0,0,1):TP),
    gate_file(G),
    append([G, '--trainer-port', TP, '--agents', '2,3'], Extra, Args),
    process_create(path(swipl), Args, [stdout(pipe(Out)), stderr(null), process(Pid)]),
    read_line_to_string(Out, Line),
    split_string(Line, "=", "", [_, PS]),
    number_string(GatePort, PS),
    recv(S, 5, Init),
    assertion(Init == "(init (version 15))").

stop_gate(S, Pid, Out) :-
    catch(process_kill(Pid), _, true),
    catch(process_wait(Pid, _, [timeout(5)]), _, true),
    close(Out, [force(true)]),
    tcp_close_socket(S).

recv(S, Timeout, Text) :-
    catch(call_with_time_limit(Timeout, udp_receive(S, Text, _, [as(string)])),
          time_limit_exceeded, Text = timeout).

idle(S, GatePort, Agent, Cycle) :-
    format(string(M), "~q.~n", [idle(Agent, Cycle)]),
    udp_send(S, M, ip(127,0,0,1):GatePort, []).

think(S, GatePort) :- udp_send(S, "(think)", ip(127,0,0,1):GatePort, []).

:- begin_tests(cycle_gate).

test(done_only_when_every_agent_is_idle) :-
    start_gate([], S, GP, Pid, Out),
    think(S, GP),
    idle(S, GP, 2, 0),
    recv(S, 0.3, R1),
    assertion(R1 == timeout),
    idle(S, GP, 3, 0),
    recv(S, 5, R2),
    assertion(R2 == "(done)"),
    think(S, GP),                       % cycle 1: old reports do not count
    recv(S, 0.3, R3),
    assertion(R3 == timeout),
    idle(S, GP, 3, 1), idle(S, GP, 2, 1),
    recv(S, 5, R4),
    assertion(R4 == "(done)"),
    stop_gate(S, Pid, Out).

test(play_mode_change_after_a_cycle) :-
    start_gate(['--at', '1:free_kick_r'], S, GP, Pid, Out),
    think(S, GP), idle(S, GP, 2, 0), idle(S, GP, 3, 0),
    recv(S, 5, "(done)"),
    think(S, GP), idle(S, GP, 2, 1), idle(S, GP, 3, 1),
    recv(S, 5, M1), recv(S, 5, M2),
    assertion(M1 == "(change_mode free_kick_r)"),
    assertion(M2 == "(done)"),
    stop_gate(S, Pid, Out).

test(silent_agent_passed_over) :-
    start_gate(['--timeout', '200'], S, GP, Pid, Out),
    idle(S, GP, 2, 0),
    think(S, GP),
    recv(S, 5, R),
    assertion(R == "(done)"),
    stop_gate(S, Pid, Out).

:- end_tests(cycle_gate).
