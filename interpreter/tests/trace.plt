% The trace: Figure 9 style human-readable lines and the JSON-lines format
% the replay viewer reads (docs/INTERPRETER.md).
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(http/json)).

text("
player(2). player(3).
cont_fluent(ball).
prim_fluent(owner).
prim_action(kick(_)). prim_action(directPass(_, _, _)). prim_action(intercept(_)).
poss(kick(_), true). poss(directPass(_, _, _), true). poss(intercept(_), true).
exog_action(changePlaymode(_)).
causes_val(kick(_), ball, decay(ball, [2, 0], now, 0.94), true).
causes_val(directPass(_, R, _), owner, R, true).
initial_ll(ball, constant([0, 0])).
initial_val(owner, 2).
path_object(ball, ball).
proc(plan(Own), [kick(Own), waitFor(dist(ball, [0, 0]) >= 10)]).
proc(main(Own),
     [ intercept(Own),
       if(pproj(true, plan(Own)) > 0.5,
          [print('PLANNED PASS.'), directPass(Own, 3, pass_NORMAL)]) ]).
").

dom(D) :- text(T), test_domain(trace_dom, T, D).

test_lines(Opts, Lines) :-
    dom(D),
    with_output_to(string(Out), icp_run_sim(D, main(2), [human(current_output)|Opts], _)),
    split_string(Out, "\n", "", Lines).

:- multifile icp_trace:trace_line_hook/2.
icp_trace:trace_line_hook(print(hooked(X)), Line) :- format(string(Line), "HOOKED ~w", [X]).
icp_trace:trace_line_hook(print(broken), _) :- throw(error(hook_broke, _)).

:- begin_tests(trace).

%   A domain's hook gives its own line; a failing or raising hook leaves
%   the generic one.
test(domain_hook_lines) :-
    trace_sink([human(current_output)], Sink),
    with_output_to(string(S),
                   ( trace_event(Sink, 0, print(hooked(1))),
                     trace_event(Sink, 0, print(plain)),
                     trace_event(Sink, 0, print(broken)) )),
    assertion(S == "HOOKED 1\nwrite(plain)\nwrite(broken)\n").

%   An action the agent only follows for a teammate says whose it is.
test(teammates_action_marked) :-
    trace_sink([human(current_output)], Sink),
    with_output_to(string(S),
                   ( trace_event(Sink, 0, send(receivePass(3), 3, false)),
                     trace_event(Sink, 0, send(intercept(2), 2, true)) )),
    assertion(S == "send(nextSkill(3), receivePass)   (for 3)\nsend(nextSkill(2), intercept)\n").

test(figure9_human_lines) :-
    test_lines([agent(2)], Lines),
    assertion(Lines == ["send(nextSkill(2), intercept)",
                        "Prob. Proj. Test pproj(true,plan(2)) = 1.0000 (# of initial configs: 1, # of traces: 1)",
                        "path(ball,[10.34,0.00],...)",
                        "Prob. Proj. Test pproj(true,plan(2)) = 1.0000 (cached result)",
                        "write(PLANNED PASS.)",
                        "send(nextSkill(2), [directPass,[3,pass_NORMAL]])",
                        "END(done)", ""]).

test(json_lines_common_fields) :-
    dom(D),
    run_json(D, main(2), [agent(2), script([at(0, exog(changePlaymode(play_on)))])], _, Evs),
    forall(member(E, Evs),
           ( assertion(get_dict(agent, E, "2")),
             get_dict(time, E, T), assertion(number(T)),
             get_dict(kind, E, K), assertion(string(K)) )),
    maplist([E, K]>>get_dict(kind, E, K), Evs, Kinds),
    assertion(Kinds == ["exog", "send", "project", "path", "project", "print", "send", "end"]).

test(json_agent_null_without_agent) :-
    dom(D),
    run_json(D, main(2), [], _, [E|_]),
    assertion(get_dict(agent, E, null)).

test(json_per_kind_fields) :-
    dom(D),
    run_json(D, main(2), [agent(2)], _, Evs),
    Evs = [Send, Proj, Path, Cached, Print, Pass, End],
    assertion(Send.action == "intercept(2)"), assertion(Send.own == true),
    assertion(Send.actor == "2"),
    assertion(Proj.cond == "true"), assertion(Proj.prob =:= 1.0),
    assertion(Proj.cached == false), assertion(Proj.configs == 1),
    assertion(Proj.traces == 1), assertion(Proj.pruned =:= 0),
    assertion(Cached.cached == true),
    assertion(Print.text == "PLANNED PASS."),
    assertion(Pass.action == "directPass(2,3,pass_NORMAL)"),
    assertion(End.status == "done"),
    assertion(Path.object == "ball"),
    Points = Path.points,
    % one point per cycle of the projected ball motion, until the wait ends at cycle 6
    length(Points, 7),
    Points = [[T0, X0, Y0]|_], assertion(T0+abs(X0)+abs(Y0) =:= 0),
    last(Points, [T6, X6, _]),
    assertion(T6 =:= 6),
    assertion(abs(X6 - 2*(1 - 0.94**6)/0.06) < 1.0e-9).

test(wait_and_exog_events) :-
    dom(D),
    run_json(D, [waitFor(owner = 3), kick(2)],
             [script([at(2, exog(changePlaymode(play_on))), at(4, set(owner, 3))])],
             result(done, _, _), Evs),
    maplist([E, K-T]>>(get_dict(kind, E, K), get_dict(time, E, T)), Evs, KT),
    assertion(KT == ["wait"-0, "exog"-2, "send"-4, "end"-4]),
    Evs = [W, X|_],
    assertion(W.cond == "[owner=3]"),
    assertion(X.action == "changePlaymode(play_on)").

repo_file(Rel, Abs) :-
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atomic_list_concat([Dir, '/../../', Rel], Abs).

cli(Args, Code, Out) :-
    repo_file('interpreter/icpgolog', Exe),
    process_create(path(swipl), [Exe|Args], [stdout(pipe(O)), stderr(null), process(Pid)]),
    read_string(O, _, Out), close(O),
    process_wait(Pid, exit(Code)).

test(cli_run_writes_json_lines) :-
    repo_file('domain/examples/elevator.pl', Dom),
    repo_file('domain/examples/elevator_calls.script', Script),
    tmp_file(trace, J),
    atom_concat('sim:', Script, Env),
    cli([run, Dom, control_online, '--env', Env, '--trace-json', J], Code, Out),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "WAITING FOR EXOGENOUS ACTIONS...")),
    read_file_to_string(J, Str, []), delete_file(J),
    split_string(Str, "\n", "", Lines0), exclude(==(""), Lines0, Lines),
    maplist([L, D]>>atom_json_dict(L, D, []), Lines, Evs),
    include([E]>>get_dict(kind, E, "send"), Evs, Sends),
    length(Sends, 18),
    last(Evs, End),
    assertion(End.kind == "end"), assertion(End.status == "done"), assertion(End.time =:= 30).

test(cli_project) :-
    repo_file('domain/examples/elevator.pl', Dom),
    cli([project, Dom, 'pproj(currentFloor = 0, control)'], Code, Out),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "pproj(currentFloor=0,control) = 1")).

test(cli_help) :-
    cli(['--help'], Code, Out),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "usage: icpgolog run DOMAIN PROC")).

%   The text line of a projection says what was projected, as the JSON
%   line does: whole up to 160 characters, then cut with "...".
test(projection_line_names_condition_and_program) :-
    trace_sink([human(current_output)], Sink),
    numlist(1, 40, Ns), maplist([N, a(N)]>>true, Ns, Long),
    with_output_to(string(S),
                   ( trace_event(Sink, 0, project(owner = 3, try_direct_pass(2, 3), 0.295, false, 1, 4, 0)),
                     trace_event(Sink, 0, project(owner = 3, try_direct_pass(2, 3), 0.295, true, 1, 4, 0)),
                     trace_event(Sink, 0, project(true, p, 0.5, false, 2, 8, 0.001)),
                     trace_event(Sink, 0, project(done, Long, 1.0, true, 1, 1, 0)) )),
    split_string(S, "\n", "", [L1, L2, L3, L4, ""]),
    assertion(L1 == "Prob. Proj. Test pproj(owner=3,try_direct_pass(2,3)) = 0.2950 (# of initial configs: 1, # of traces: 4)"),
    assertion(L2 == "Prob. Proj. Test pproj(owner=3,try_direct_pass(2,3)) = 0.2950 (cached result)"),
    assertion(L3 == "Prob. Proj. Test pproj(true,p) = 0.5000 (# of initial configs: 2, # of traces: 8, pruned mass: 0.001)"),
    assertion(sub_string(L4, 0, _, _, "Prob. Proj. Test pproj(done,[a(1),a(2),")),
    assertion(sub_string(L4, _, _, 0, "... = 1.0000 (cached result)")),
    string_length(L4, N4),
    assertion(N4 =:= 17 + 160 + 25).

:- end_tests(trace).
