/*  Cross-part test: the interpreter's JSON-lines trace writer
    (interpreter/prolog/icp_trace.pl) and the viewer's reader
    (viewer/prolog/agent_trace.pl) agree on every kind of event.
    Run: swipl tests/run_plunit.pl tests/viewer/trace_contract.plt
*/
:- use_module('../../interpreter/prolog/icp_trace').
:- use_module('../../viewer/prolog/agent_trace').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

written(Agent, Events, Text) :-
    with_output_to(string(Text),
                   ( current_output(Out),
                     trace_sink([json(Out), agent(Agent)], Sink),
                     forall(member(T-E, Events), trace_event(Sink, T, E)),
                     trace_close(Sink) )).

kind_of(E, K) :- get_dict(kind, E, K).

:- begin_tests(trace_contract).

test(every_kind_is_read) :-
    written(p2,
            [ 3-send(directPass(2, 3, normal), 2, true),
              3-project(passSucceeds(2, 3), [directPass(2, 3, normal)], 0.9, false, 1, 2, 0.0),
              4-wait([passReceived(3)]),
              5-exog(passReceived(3)),
              5-sense(ballPos, [1.0, 2.0]),
              6-print('PLANNED DOUBLE PASS.'),
              6-path(ball, [[6, -27.5, -3.88], [9, -23.27, -11.44]]),
              7-path(2, [[7, -20.0, 3.0], [12, -18.71, -1.88]]),
              9-end(succeeded) ],
            Text),
    trace_parse_string(Text, "fallback", T),
    assertion(T.skipped == 0),
    assertion(T.unknown_kinds == 0),
    maplist(kind_of, T.events, Kinds),
    assertion(Kinds == ["send", "project", "wait", "exog", "sense", "print", "path", "path", "end"]),
    T.events = [Send, Proj, _, _, _, Print, Ball, Player, End],
    assertion(Send.agent == "p2"),
    assertion(Send.time == 3),
    assertion(Send.action == "directPass(2,3,normal)"),
    assertion(Send.own == true),
    assertion(Proj.prob =:= 0.9),
    assertion(Proj.cond == "passSucceeds(2,3)"),
    assertion(Print.text == "PLANNED DOUBLE PASS."),
    assertion(Ball.object == "ball"),
    assertion(Ball.points == [[6, -27.5, -3.88], [9, -23.27, -11.44]]),
    assertion(Player.object == "2"),
    assertion(End.status == "succeeded").

test(no_agent_name_uses_the_default) :-
    written(none, [1-print(hello)], Text),
    trace_parse_string(Text, "trace3", T),
    T.events = [E],
    assertion(E.agent == "trace3").

:- end_tests(trace_contract).
