/*  The cycle gate: lock-steps a synchronous soccer server with the
    ICPGolog agents, and plays the referee on request.

    usage: swipl domain/soccer/cycle_gate.pl --trainer-port P --agents 2,3
                 [--at CYCLE:MODE,...] [--timeout MS]

    In synchronous mode the server (sim/) starts the next cycle as soon as
    every client has sent (done); a trainer that has sent (init) counts as
    a client. The basic agents answer at once, so without the gate the
    server would run ahead of the ICPGolog agents while they deliberate,
    and runs would depend on the machine's speed. The gate connects as the
    trainer and answers the server's (think) for cycle C only when every
    agent has reported `idle(Agent, Cycle).` with Cycle >= C on the gate's
    UDP port (soccer_env.pl sends it whenever its interpreter blocks). An
    agent that stays silent for --timeout ms (default 1000) is passed over
    for that cycle and counted as late.

    --at C:MODE changes the play mode (the trainer's change_mode) after
    cycle C, e.g. `--at 12:free_kick_l`.

    Prints `cycle_gate listening port=PORT` once ready, and at the end
    `cycle_gate cycles=N late=L`.
*/
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(socket)).
:- use_module(library(time)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- initialization(main, main).

opts_spec(
    [ [opt(trainer_port), type(integer), default(0), longflags(['trainer-port']),
       help('the server\'s trainer UDP port')],
      [opt(agents), type(atom), default('2,3'), longflags([agents]),
       help('the agents that must be idle, comma-separated uniform numbers')],
      [opt(at), type(atom), default(''), longflags([at]),
       help('play-mode changes CYCLE:MODE,...')],
      [opt(timeout), type(integer), default(1000), longflags([timeout]),
       help('ms to wait for a silent agent before passing it over')],
      [opt(first), type(integer), default(0), longflags(['first-cycle']),
       help('the server cycle of the first (think)')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    opt_parse(Spec, Argv, Opts, _),
    option(trainer_port(TP), Opts),
    (   TP > 0 -> true
    ;   format(user_error, "cycle_gate: --trainer-port is required~n", []), halt(2)
    ),
    option(agents(AgentsA), Opts),
    atomic_list_concat(AgentParts, ',', AgentsA),
    maplist([A, N]>>atom_number(A, N), AgentParts, Agents),
    option(at(AtA), Opts),
    parse_changes(AtA, Changes),
    option(timeout(TMs), Opts),
    option(first(First), Opts),
    Timeout is TMs / 1000.0,
    udp_socket(S),
    tcp_bind(S, ip(127,0,0,1):Port),
    Server = ip(127,0,0,1):TP,
    udp_send(S, "(init (version 15))", Server, []),
    format("cycle_gate listening port=~w~n", [Port]),
    flush_output,
    on_signal(term, _, gate_stop),
    on_signal(int, _, gate_stop),
    G = gate(S, Server, Agents, Changes, Timeout),
    empty_idle(Agents, Idle),
    St0 = st(0, First, Idle, 0, 0),
    nb_setval(gate_state, St0),
    catch(loop(G, St0), gate_stop, true),
    nb_getval(gate_state, St),
    print_stats(St),
    halt(0).

print_stats(st(_, _, _, R, L)) :-
    format("cycle_gate cycles=~w late=~w~n", [R, L]),
    flush_output.

gate_stop(_Signal) :- throw(gate_stop).

parse_changes('', []) :- !.
parse_changes(A, Changes) :-
    atomic_list_concat(Parts, ',', A),
    maplist(parse_change, Parts, Changes).

parse_change(P, C-M) :-
    atomic_list_concat([CA, M], ':', P),
    atom_number(CA, C).

empty_idle(Agents, Idle) :- maplist([A, A-(-1)]>>true, Agents, Idle).

%   st(Thinks, First, Idle, Released, Late): Thinks is the number of
%   (think) messages received, First the server cycle of the first one
%   (the server steps one cycle per (think) after that), Idle the latest
%   idle cycle of every agent, Released the thinks answered, Late those
%   answered without every agent.
loop(G, St0) :-
    G = gate(S, _, _, _, _),
    St0 = st(K, _, _, R, _),
    (   K > R
    ->  % a think is pending: wait for the agents (or the timeout)
        arg(5, G, Timeout),
        receive(S, Timeout, Msg)
    ;   receive(S, 10.0, Msg)
    ),
    (   Msg == timeout, K =< R
    ->  true                                % the server is gone
    ;   handle(Msg, G, St0, St1),
        release(G, St1, St2),
        nb_setval(gate_state, St2),
        loop(G, St2)
    ).

receive(S, Timeout, Msg) :-
    catch(call_with_time_limit(Timeout, udp_receive(S, Data, _From, [as(string)])),
          time_limit_exceeded, Data = timeout),
    (   Data == timeout -> Msg = timeout ; Msg = text(Data) ).

handle(timeout, G, st(K, F, Idle, _, L), st(K, F, Idle, R1, L1)) :- !,
    % the agents are late: answer anyway
    send_done(G, K, F),
    R1 = K, L1 is L + 1.
handle(text(T), _, st(K, F, I, R, L), st(K1, F, I, R, L)) :-
    sub_string(T, 0, _, _, "(think"), !,
    K1 is K + 1.
handle(text(T), _, st(K, F, I0, R, L), st(K, F, I, R, L)) :-
    catch(term_string(idle(A, C), T), _, fail),
    integer(C), C >= 0, !,
    (   selectchk(A-C0, I0, I1) -> C1 is max(C0, C), I = [A-C1|I1] ; I = I0 ).
handle(_, _, St, St).

%   Answer the pending think once every agent is idle at its cycle.
release(G, St0, St) :-
    St0 = st(K, F, Idle, R, L),
    (   K > R,
        Target is F + K - 1,
        forall(member(_-C, Idle), C >= Target)
    ->  send_done(G, K, F),
        St = st(K, F, Idle, K, L)
    ;   St = St0
    ).

send_done(gate(S, Server, _, Changes, _), K, F) :-
    Cycle is F + K - 1,
    forall(member(Cycle-M, Changes),
           ( format(string(Cm), "(change_mode ~w)", [M]),
             udp_send(S, Cm, Server, []),
             format("cycle_gate change_mode ~w after cycle ~w~n", [M, Cycle]),
             flush_output )),
    udp_send(S, "(done)", Server, []).
