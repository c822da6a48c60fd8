/*  The synchronous lockstep seen from Prolog: a real body (icp_agent
    --sync --wait-controller-ms) against a stand-in for the server (a UDP
    socket of this test). The body answers (think) with (done) only once
    blackboard_env has reported the controller ready, which it does when the
    interpreter blocks (env_wait/3 with a timeout > 0), not when it polls;
    what the controller decided on a cycle starts in the next one.

    run: swipl tests/run_plunit.pl agent_cpp/prolog/tests/lockstep.plt
*/
:- use_module(library(plunit)).
:- use_module(library(socket)).
:- use_module(library(process)).
:- use_module(library(time)).
:- use_module(library(lists)).
:- use_module('../blackboard_env').
:- use_module(echo_body, [unique_bb_name/2]).

agent_exe(Exe) :-
    blackboard:icp_blackboard_library(Lib),
    file_directory_name(Lib, Dir),
    atomic_list_concat([Dir, '/icp_agent'], Exe).

%   with_body(:Goal): Goal(Server, Peer, H) with a body connected to the
%   socket Server (its address Peer) and blackboard_env handle H on it.
:- meta_predicate with_body(3).
with_body(Goal) :-
    udp_socket(S),
    tcp_bind(S, ip(127,0,0,1):Port),
    unique_bb_name(lockstep, Name),
    agent_exe(Exe),
    format(atom(PortA), '~w', [Port]),
    process_create(Exe, ['--team', lockstep, '--unum', '2', '--port', PortA,
                         '--blackboard', Name, '--sync', '--await-controller', '10',
                         '--wait-controller-ms', '3000', '--log-level', warn],
                   [stderr(null), process(Pid)]),
    setup_call_cleanup(
        env_open([name(Name), agent(me), open_timeout(10)], H),
        ( accept_init(S, Peer), call(Goal, S, Peer, H) ),
        ( env_close(H),
          catch(process_kill(Pid), _, true),
          process_wait(Pid, _, [timeout(5)]),
          tcp_close_socket(S) )).

accept_init(S, Peer) :-
    receive(S, 5, Text, Peer),
    assertion(sub_string(Text, 0, _, _, "(init")),
    udp_send(S, "(init l 2 play_on)", Peer, []).

%   receive(+S, +Timeout, -Text, -From): the next datagram without its
%   trailing NUL, or Text = timeout.
receive(S, Timeout, Text, From) :-
    catch(call_with_time_limit(Timeout, udp_receive(S, Raw, From, [as(string)])),
          time_limit_exceeded, Raw = timeout),
    (   Raw == timeout -> Text = timeout ; split_string(Raw, "", "\u0000", [Text]) ).

cycle(S, Peer, C) :-
    format(string(FS), "(fullstate ~w (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0) \c
                        (arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0) \c
                        ((p l 2 0) -5 0 0 0 0 0 (stamina 8000 1 1 130600)))", [C]),
    udp_send(S, FS, Peer, []),
    udp_send(S, "(think)", Peer, []).

%   What the body sends within Timeout seconds, up to and with "(done)".
sent_within(S, Timeout, Texts) :-
    get_time(T0),
    Deadline is T0 + Timeout,
    sent_until(S, Deadline, Texts).
sent_until(S, Deadline, Texts) :-
    get_time(Now),
    Left is Deadline - Now,
    (   Left =< 0
    ->  Texts = []
    ;   receive(S, Left, Text, _),
        (   Text == timeout -> Texts = []
        ;   Text == "(done)" -> Texts = [Text]
        ;   Texts = [Text|Rest], sent_until(S, Deadline, Rest)
        )
    ).

starts(Prefix, Texts) :- member(T, Texts), sub_string(T, 0, _, _, Prefix), !.

:- begin_tests(lockstep).

test(done_only_when_the_interpreter_blocks) :-
    with_body([S, Peer, H]>>(
        cycle(S, Peer, 0),
        sent_within(S, 0.3, Sent0),
        assertion(\+ memberchk("(done)", Sent0)),
        env_wait(H, 0, Es),                   % a poll: not a report
        assertion(memberchk(time(0), Es)),
        sent_within(S, 0.3, Sent1),
        assertion(\+ memberchk("(done)", Sent1)),
        get_time(T0),
        env_wait(H, 0.2, _),                  % blocks: reports first
        sent_within(S, 2, Sent2),
        get_time(T1),
        assertion(memberchk("(done)", Sent2)),
        assertion(T1 - T0 < 1.5))).           % the body's timeout is 3 s

test(a_cycles_decision_starts_in_the_next_cycle) :-
    with_body([S, Peer, H]>>(
        cycle(S, Peer, 0),
        sent_within(S, 0.2, _),
        env_wait(H, 0, _),
        env_execute(H, dash(me, 50), ok),
        env_wait(H, 0.2, _),
        sent_within(S, 2, Sent0),
        assertion(Sent0 == ["(done)"]),       % no dash in the cycle it was decided in
        cycle(S, Peer, 1),
        sent_within(S, 0.3, Sent1),
        assertion(starts("(dash 50", Sent1)),
        assertion(\+ memberchk("(done)", Sent1)),
        env_wait(H, 1, Es),                   % the cycle, and the dash's end
        assertion(memberchk(time(1), Es)),
        assertion(memberchk(done(dash(me, 50)), Es)),
        env_wait(H, 0.2, _),
        sent_within(S, 2, Sent2),
        assertion(memberchk("(done)", Sent2)))).

:- end_tests(lockstep).
