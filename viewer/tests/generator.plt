/*  Tests of the trace reader, the page generator and the icp_replay command line.
    Run: swipl tests/run_plunit.pl viewer/tests/generator.plt
*/
:- use_module('../prolog/agent_trace').
:- use_module('../prolog/icp_rcg').
:- use_module('../prolog/replay_html').
:- use_module('../prolog/replay_cli').
:- use_module(replay_fixture).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(http/json)).

viewer_dir(Dir) :-
    module_property(replay_fixture, file(F)),
    file_directory_name(F, TestDir),
    file_directory_name(TestDir, Dir).

script(Script) :-
    viewer_dir(Dir),
    directory_file_path(Dir, icp_replay, Script).

% A scratch directory with the fixture log and both traces.
with_fixture(Goal) :-
    tmp_file(icp_viewer, Dir),
    make_directory(Dir),
    directory_file_path(Dir, 'game.rcg', Rcg),
    directory_file_path(Dir, 'p2.jsonl', T2),
    directory_file_path(Dir, 'p3.jsonl', T3),
    fixture_write_rcg(Rcg, [junk(true)]),
    fixture_write_trace(T2, p2),
    fixture_write_trace(T3, p3),
    setup_call_cleanup(true,
                       call(Goal, Dir, Rcg, [T2, T3]),
                       delete_directory_and_contents(Dir)).

% run(+Args, -Status, -Out, -Err): the script as a separate process.
run(Args, Status, Out, Err) :-
    script(Script),
    process_create(Script, Args,
                   [stdout(pipe(O)), stderr(pipe(E)), process(Pid)]),
    read_string(O, _, Out), close(O),
    read_string(E, _, Err), close(E),
    process_wait(Pid, Status).

embedded_data(Html, Data) :-
    once(sub_string(Html, B, _, _, "<script type=\"application/json\" id=\"replay-data\">")),
    sub_string(Html, B, _, 0, From),
    once(sub_string(From, S0, _, _, ">")),
    S is S0 + 1,
    once(sub_string(From, E, _, _, "</script>")),
    L is E - S,
    sub_string(From, S, L, _, Json),
    atom_json_dict(Json, Data, [value_string_as(string)]).

page_check(Dir, Rcg, Traces) :-
    directory_file_path(Dir, 'out.html', Out),
    replay_generate(Rcg, Traces, [out(Out), quiet(true), title('A <b> & c')]),
    read_file_to_string(Out, Html, [encoding(utf8)]),
    % inlined sources, no markers left, nothing fetched
    assertion(sub_string(Html, _, _, _, "function overlayAt(")),
    assertion(sub_string(Html, _, _, _, "#scoreboard")),
    assertion(\+ sub_string(Html, _, _, _, "<!--ICP:")),
    assertion(\+ sub_string(Html, _, _, _, " src=")),
    assertion(\+ sub_string(Html, _, _, _, "<link")),
    assertion(\+ sub_string(Html, _, _, _, "http://")),
    assertion(\+ sub_string(Html, _, _, _, "https://")),
    assertion(sub_string(Html, _, _, _, "default-src 'none'")),
    assertion(sub_string(Html, _, _, _, "<title>A &lt;b&gt; &amp; c</title>")),
    embedded_data(Html, Data),
    assertion(Data.format == "icp-replay-1"),
    assertion(Data.source == "game.rcg"),
    length(Data.frames, NF),
    assertion(NF == 41),
    assertion(Data.stats.skipped == 3),
    assertion(Data.stats.trace_skipped == 2),
    assertion(Data.stats.trace_unknown_kinds == 2),
    dict_pairs(Data.traces, _, TP), pairs_keys(TP, Agents),
    assertion(Agents == [p2, p3]),
    nth0(12, Data.frames, F12),
    assertion(F12.t == 12),
    fixture_ball(12, BX, BY),
    F12.ball = [X, Y|_],
    assertion(abs(X - BX) < 1e-6), assertion(abs(Y - BY) < 1e-6).

cli_generate(Dir, Rcg, [T2, T3]) :-
    directory_file_path(Dir, 'cli.html', Out),
    run([Rcg, '--trace', T2, '--trace', T3, '-o', Out], S, StdOut, Err),
    assertion(S == exit(0)),
    assertion(exists_file(Out)),
    assertion(sub_string(StdOut, _, _, _, "41 frames, cycles 0-40, 2 agents, 3 rcg lines skipped")),
    assertion(sub_string(Err, _, _, _, "skipped rcg line")),
    read_file_to_string(Out, Html, []),
    embedded_data(Html, Data),
    dict_pairs(Data.traces, _, TP), length(TP, 2).

window_check(Dir, Rcg, Traces) :-
    directory_file_path(Dir, 'w.html', Out),
    replay_generate(Rcg, Traces, [out(Out), quiet(true), from(10), to(20)]),
    read_file_to_string(Out, Html, []),
    embedded_data(Html, Data),
    maplist([F, T]>>get_dict(t, F, T), Data.frames, Ts),
    numlist(10, 20, Expected),
    assertion(Ts == Expected),
    length(Data.traces.p2, NE),
    assertion(NE == 10).                  % the trace is kept whole

run_directory_check(Dir, _, _) :-
    run([dir, Dir], S, Out, _),
    assertion(S == exit(0)),
    directory_file_path(Dir, 'replay.html', Html),
    assertion(exists_file(Html)),
    assertion(sub_string(Out, _, _, _, "2 agents")),
    read_file_to_string(Html, Text, []),
    embedded_data(Text, Data),
    dict_pairs(Data.traces, _, TP), pairs_keys(TP, Agents),
    assertion(Agents == [p2, p3]).

kind_time(E, K-T) :-
    get_dict(kind, E, K),
    get_dict(time, E, T).

:- begin_tests(agent_trace).

test(read_and_count) :-
    tmp_file(tr, F),
    fixture_write_trace(F, p2),
    trace_read_file(F, T),
    delete_file(F),
    length(T.events, N),
    assertion(N == 10),
    assertion(T.skipped == 1),
    assertion(T.unknown_kinds == 1),
    T.events = [E1|_],
    assertion(E1.agent == "p2"),
    assertion(E1.kind == "send"),
    assertion(E1.action == "intercept(2)").

test(bad_path_is_skipped) :-
    trace_parse_string("{\"agent\":\"a\",\"time\":1,\"kind\":\"path\",\"object\":\"ball\",\"points\":[[1,\"x\",2]]}\n{\"agent\":7,\"time\":2,\"kind\":\"print\",\"text\":\"hi\"}\n\n", T),
    T.events = [E],
    assertion(E.agent == "7"),
    assertion(T.skipped == 1).

test(agent_from_the_file_name) :-
    tmp_file(tr, Dir), make_directory(Dir),
    directory_file_path(Dir, 'trace2.jsonl', F),
    setup_call_cleanup(
        ( open(F, write, O),
          format(O, "{\"agent\":null,\"time\":3,\"kind\":\"print\",\"text\":\"a\"}~n{\"time\":4,\"kind\":\"end\",\"status\":\"ok\"}~n", []),
          close(O) ),
        trace_read_file(F, T),
        delete_directory_and_contents(Dir)),
    maplist([E, A]>>get_dict(agent, E, A), T.events, Agents),
    assertion(Agents == ["trace2", "trace2"]).

test(merge_sorts_by_time_stably) :-
    trace_parse_string("{\"agent\":\"a\",\"time\":5,\"kind\":\"print\",\"text\":\"x\"}\n{\"agent\":\"b\",\"time\":1,\"kind\":\"print\",\"text\":\"y\"}\n", T1),
    trace_parse_string("{\"agent\":\"a\",\"time\":2,\"kind\":\"send\",\"action\":\"s1\"}\n{\"agent\":\"a\",\"time\":5,\"kind\":\"send\",\"action\":\"s2\"}\n", T2),
    trace_merge([T1, T2], By),
    dict_pairs(By, _, Pairs),
    pairs_keys(Pairs, Agents),
    assertion(Agents == [a, b]),
    maplist(kind_time, By.a, Seq),
    assertion(Seq == ["send"-2, "print"-5, "send"-5]).

:- end_tests(agent_trace).

:- begin_tests(replay_html).

test(field_defaults_and_overrides) :-
    replay_field(_{}, F0),
    assertion(F0.length =:= 105), assertion(F0.width =:= 68),
    assertion(F0.goal_width =:= 14.02),
    assertion(F0.penalty_area_length =:= 16.5),
    assertion(F0.penalty_area_width =:= 40.32),
    replay_field(_{goal_width:20.0, pitch_length:100, ball_size:"x"}, F1),
    assertion(F1.goal_width =:= 20.0),
    assertion(F1.length =:= 100),
    assertion(F1.ball_size =:= 0.085).

test(page_is_self_contained, [setup(true)]) :-
    with_fixture(page_check).

test(script_text_cannot_close_the_data_element) :-
    replay_field(_{}, Field),
    Data = _{format:"icp-replay-1", source:"x", version:5, field:Field, player_types:[],
             frames:[], messages:[_{t:1, text:"</script><script>alert(1)</script>"}],
             traces:_{}, stats:_{}},
    replay_html(Data, [], Html),
    embedded_data(Html, Back),
    Back.messages = [M],
    assertion(M.text == "</script><script>alert(1)</script>"),
    aggregate_all(count, sub_string(Html, _, _, _, "</script>"), N),
    assertion(N == 2).

:- end_tests(replay_html).

:- begin_tests(icp_replay_cli).

test(help) :-
    run(['--help'], S, Out, _),
    assertion(S == exit(0)),
    assertion(sub_string(Out, _, _, _, "icp_replay LOG.rcg [--trace FILE.jsonl]... -o OUT.html")),
    assertion(sub_string(Out, _, _, _, "snapshot OUT.html --cycle N -o OUT.png")).

test(generate) :-
    with_fixture(cli_generate).

test(through_a_symlink) :-
    with_fixture([Dir, Rcg, _]>>(
        script(Script),
        directory_file_path(Dir, 'linked_replay', Link),
        link_file(Script, Link, symbolic),
        directory_file_path(Dir, 'l.html', Out),
        process_create(Link, [Rcg, '-o', Out], [stdout(null), stderr(null), process(Pid)]),
        process_wait(Pid, S),
        assertion(S == exit(0)),
        assertion(exists_file(Out)) )).

test(cycle_window) :-
    with_fixture(window_check).

test(run_directory) :-
    with_fixture(run_directory_check).

test(run_directory_without_a_log) :-
    tmp_file(empty_run, Dir),
    make_directory(Dir),
    run([dir, Dir], S, _, Err),
    delete_directory_and_contents(Dir),
    assertion(S == exit(1)),
    assertion(sub_string(Err, _, _, _, "game_log")).

%   Without arguments: a usage error on standard error, exit 2, as the
%   docs say (it printed the help and exited 0).
test(no_arguments_is_a_usage_error) :-
    run([], S, Out, Err),
    assertion(S == exit(2)),
    assertion(Out == ""),
    assertion(sub_string(Err, _, _, _, "no game log given")).

test(no_output_is_a_usage_error) :-
    with_fixture([_, Rcg, _]>>(
        run([Rcg], S, _, Err),
        assertion(S == exit(2)),
        assertion(sub_string(Err, _, _, _, "no output file")) )).

test(not_a_log_is_an_error_naming_it) :-
    tmp_file(notalog, F),
    setup_call_cleanup(
        ( open(F, write, O), format(O, "{\"hello\": 1}~n", []), close(O) ),
        run([F, '-o', '/tmp/never_written.html'], S, _, Err),
        delete_file(F)),
    assertion(S == exit(1)),
    assertion(sub_string(Err, _, _, _, "not a text game log")).

test(missing_trace_file) :-
    with_fixture([Dir, Rcg, _]>>(
        directory_file_path(Dir, 'x.html', Out),
        run([Rcg, '--trace=/nonexistent/t.jsonl', '-o', Out], S, _, Err),
        assertion(S == exit(1)),
        assertion(sub_string(Err, _, _, _, "/nonexistent/t.jsonl")),
        assertion(\+ exists_file(Out)) )).

:- end_tests(icp_replay_cli).
