% The command line's options and `project` output (docs/INTERPRETER.md
% section 10): integer values of number options, refused values, the
% projected traces as JSON lines, traces cut off by the horizon.
:- use_module('../prolog/icpgolog').
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(aggregate)).

repo_file(Rel, Abs) :-
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atomic_list_concat([Dir, '/../../', Rel], Abs).

%   cli(+Args, -Code, -Out, -Err): run interpreter/icpgolog.
cli(Args, Code, Out, Err) :-
    repo_file('interpreter/icpgolog', Exe),
    process_create(path(swipl), [Exe|Args],
                   [stdout(pipe(O)), stderr(pipe(E)), process(Pid)]),
    read_string(O, _, Out), close(O),
    read_string(E, _, Err), close(E),
    process_wait(Pid, exit(Code)).

json_lines(File, Dicts) :-
    read_file_to_string(File, Str, []),
    split_string(Str, "\n", "", Lines0), exclude(==(""), Lines0, Lines),
    maplist([L, D]>>atom_json_dict(L, D, []), Lines, Dicts).

:- begin_tests(cli).

test(integer_horizon_accepted) :-
    repo_file('domain/examples/elevator.pl', Dom),
    cli([project, Dom, 'pproj(currentFloor = 0, control)', '--horizon', '500'], Code, Out, _),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "pproj(currentFloor=0,control) = 1")).

test(float_horizon_accepted) :-
    repo_file('domain/examples/elevator.pl', Dom),
    cli([project, Dom, 'pproj(currentFloor = 0, control)', '--horizon', '500.5'], Code, _, _),
    assertion(Code =:= 0).

test(negative_max_idle_refused) :-
    repo_file('domain/examples/elevator.pl', Dom),
    cli([run, Dom, control, '--max-idle', '-5'], Code, Out, Err),
    assertion(Code =:= 2), assertion(Out == ""),
    assertion(Err == "icpgolog: --max-idle must be an integer of at least 1, got -5\n").

test(zero_horizon_refused) :-
    repo_file('domain/examples/elevator.pl', Dom),
    cli([run, Dom, control, '--horizon', '0'], Code, _, Err),
    assertion(Code =:= 2),
    assertion(Err == "icpgolog: --horizon must be a positive number, got 0\n").

test(project_writes_traces_json) :-
    repo_file('domain/examples/pass_race.pl', Dom),
    tmp_file(traces, J),
    cli([project, Dom, 'pproj(owner = 3, try_direct_pass(2, 3))', '--trace-json', J],
        Code, Out, _),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "traces cut off by the horizon: 0 of 4\n")),
    json_lines(J, Ds), delete_file(J),
    length(Ds, 5),
    once(append(Traces, [Sum], Ds)),
    assertion(Sum.kind == "projection"), assertion(Sum.traces =:= 4),
    assertion(abs(Sum.prob - 0.295) < 1.0e-9), assertion(Sum.cut_by_horizon =:= 0),
    forall(member(T, Traces), assertion(get_dict(kind, T, "projected_trace"))),
    aggregate_all(sum(W), ( member(T, Traces), get_dict(prob, T, W) ), Total),
    assertion(abs(Total - 1) < 1.0e-9),
    aggregate_all(sum(W), ( member(T, Traces), get_dict(holds, T, true), get_dict(prob, T, W) ), PGood),
    assertion(abs(PGood - 0.295) < 1.0e-9),
    Traces = [T1|_],
    assertion(T1.status == "final"),
    T1.actions = [A1|_],
    assertion(A1.action == "directPass(2,3)"), assertion(A1.time =:= 0),
    findall(O, ( member(P, T1.paths), get_dict(object, P, O) ), Objs),
    assertion(Objs == ["ball", "opp(1)"]).

test(horizon_cutting_every_trace_is_a_warning) :-
    repo_file('domain/examples/pass_race.pl', Dom),
    tmp_file(traces, J),
    cli([project, Dom, 'pproj(owner = 3, try_direct_pass(2, 3))', '--horizon', '2',
         '--trace-json', J], Code, Out, Err),
    assertion(Code =:= 0),
    assertion(sub_string(Out, _, _, _, "traces cut off by the horizon: 4 of 4\n")),
    assertion(sub_string(Err, _, _, _, "Warning: the horizon (2) cut off every trace")),
    json_lines(J, Ds), delete_file(J),
    findall(S, ( member(D, Ds), D.kind == "projected_trace", S = D.status ), Ss),
    assertion(Ss == ["horizon", "horizon", "horizon", "horizon"]).

domain_file(Text, F) :-
    tmp_file_stream(text, F0, Out), close(Out), delete_file(F0),
    atom_concat(F0, '.pl', F),
    setup_call_cleanup(open(F, write, S), write(S, Text), close(S)).

rt_domain("prim_action(a). poss(a, true).
prim_fluent(n). initial_val(n, 0).
cont_fluent(pos). initial_ll(pos, constant([0, 0])).
proc(p, [a, inner]).
proc(inner, [?(prolog(atom_length(_, _))), a]).
proc(q, [a, ?(pos > 1)]).
prim_action(mv(_)). poss(mv(_), true).
prim_fluent(m).
proc(nf, [a, ?(m > 1)]).
proc(ng, pi(x, [a, mv(x)])).
").

test(runtime_error_names_procedure_and_construct) :-
    rt_domain(T), domain_file(T, F),
    cli([run, F, p], Code, Out, Err),
    cli([run, F, q], Code2, _, Err2),
    cli([project, F, 'pproj(true, p)'], Code3, _, Err3),
    delete_file(F),
    assertion(Code =:= 1), assertion(Out == "send(a)\nEND(error)\n"),
    assertion(sub_string(Err, 0, _, _, "ERROR: ICPGolog run-time error in procedure inner/0 at ?(prolog(atom_length(_")),
    assertion(sub_string(Err, _, _, 0, ": Arguments are not sufficiently instantiated\n")),
    assertion(\+ sub_string(Err, _, _, _, "atom_length/2:")),
    assertion(Code2 =:= 1),
    assertion(Err2 == "ERROR: ICPGolog run-time error in procedure q/0 at ?(pos>1): Type error: `number' expected, found `pos>1' (a compound)\n"),
    assertion(Code3 =:= 1),
    assertion(Err3 == "ERROR: ICPGolog run-time error in procedure inner/0 at projection(p): Arguments are not sufficiently instantiated\n").

% a fluent without a value and an action that is not ground are named too
test(runtime_error_names_fluent_and_action) :-
    rt_domain(T), domain_file(T, F),
    cli([run, F, nf], Code, _, Err),
    cli([run, F, ng], Code2, _, Err2),
    delete_file(F),
    assertion(Code =:= 1),
    assertion(Err == "ERROR: ICPGolog run-time error in procedure nf/0 at ?(m>1): icp_fluent_value `m' does not exist\n"),
    assertion(Code2 =:= 1),
    assertion(sub_string(Err2, 0, _, _, "ERROR: ICPGolog run-time error in procedure ng/0 at mv(_")),
    assertion(sub_string(Err2, _, _, _, "Arguments are not sufficiently instantiated (mv(_")).

test(max_silent_option) :-
    domain_file("prim_action(a). poss(a, true). prim_fluent(n). initial_val(n, 0).\nproc(loop, [?(n = 0), loop]).\n", F),
    cli([run, F, loop, '--max-silent', '1000'], Code, _, Err),
    delete_file(F),
    assertion(Code =:= 1),
    assertion(Err == "ERROR: ICPGolog: more than 1,000 transitions without an action or a passage of time (option max_silent) while expanding procedure loop/0: the program would not end\n").

test(domain_files_extend_the_domain) :-
    repo_file('domain/examples/elevator.pl', Dom),
    tmp_file_stream(text, F1, S1),
    format(S1, "proc(park, [down(0), open, close]).~nproc(shut, close).~n", []), close(S1),
    tmp_file_stream(text, F2, S2), format(S2, "proc(twice, [shut, shut]).~n", []), close(S2),
    cli([check, Dom, '--domain', F1, '--domain', F2], Code, Out, Err),
    assertion(Code =:= 0),
    format(string(Ok), "~w + ~w + ~w: ok~n", [Dom, F1, F2]),
    assertion(Out == Ok),
    assertion(sub_string(Err, _, _, _, "procedure park/0 overrides the one of")),
    cli([run, Dom, twice, '--domain', F1, '--domain', F2], Code2, Out2, _),
    assertion(Code2 =:= 0),
    assertion(sub_string(Out2, _, _, _, "close")).

test(domain_file_clash_exit_1) :-
    repo_file('domain/examples/elevator.pl', Dom),
    tmp_file_stream(text, F, S), format(S, "prim_action(open).~n", []), close(S),
    cli([check, Dom, '--domain', F], Code, Out, Err),
    assertion(Code =:= 1), assertion(Out == ""),
    format(string(Msg), "~w:1: in prim_action(open/0): open/0 is already declared as a primitive action", [F]),
    assertion(sub_string(Err, _, _, _, Msg)).

:- end_tests(cli).
