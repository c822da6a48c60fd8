/*  Smoke test of the projection benchmarks: every task at every
    granularity projects once to the expected outcome, the granularities
    differ as designed, and the driver and the report generator run end
    to end in their quick mode (no timing is asserted).

    run: swipl tests/run_plunit.pl domain/bench/tests/smoke.plt
*/
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../bench_lib'], Lib),
   use_module(Lib),
   atomic_list_concat([Dir, '/../../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../../..'], Root0),
   absolute_file_name(Root0, Root),
   assertz(bench_root(Root)).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).

%   The projections of Task at G, computed once per process.
:- dynamic cached/3.
results(Task, G, Res) :-
    (   cached(Task, G, Res0)
    ->  Res = Res0
    ;   bench_domain(Dom),
        bench_task(Task, Start, _, _),
        bench_start_state(Dom, G, Start, Ctx-S),
        bench_project_task(Ctx, S, Task, G, Res0),
        assertz(cached(Task, G, Res0)),
        Res = Res0
    ).

prob(Task, G, Opt, P) :-
    results(Task, G, Res),
    memberchk(opt(Opt, P, _, _), Res).

avg_actions(Task, G, Avg) :-
    results(Task, G, Res),
    foldl([opt(_, _, _, As), A0, A]>>(sum_list(As, SA), A is A0 + SA), Res, 0, Sum),
    foldl([opt(_, _, NT, _), N0, N]>>(N is N0 + NT), Res, 0, NTr),
    Avg is Sum / NTr.

close_to(X, Y) :- abs(X - Y) < 1.0e-9.

:- begin_tests(bench_tasks).

test(every_task_sane, [forall((bench_task(T, _, _, _), bench_granularity(G)))]) :-
    results(T, G, Res),
    assertion(Res = [_, _]),
    forall(member(opt(_, P, NT, As), Res),
           (   assertion((P >= 0.0, P =< 1.0)),
               assertion(length(As, NT)),
               assertion(NT >= 1),
               forall(member(A, As), assertion(A > 0))
           )).

test(expected_best, [forall((bench_task(T, _, _, Exp), bench_granularity(G)))]) :-
    results(T, G, Res),
    bench_best(Res, Best),
    assertion(Best == Exp).

%   The expected option is clearly better: the start states are chosen so
%   that moving any player by 1 m keeps these outcomes.
test(clear_choice, [forall((bench_task(T, _, _, Exp), bench_granularity(G)))]) :-
    results(T, G, Res),
    forall(member(opt(O, P, _, _), Res),
           (   O == Exp -> assertion(P >= 0.9) ; assertion(P =< 0.6) )).

test(deterministic_tasks_one_trace,
     [forall((member(T, [goal_shot, direct_pass, double_pass]), bench_granularity(G)))]) :-
    results(T, G, Res),
    forall(member(opt(_, P, NT, _), Res),
           (   assertion(NT == 1),
               assertion((close_to(P, 0.0) ; close_to(P, 1.0))) )).

%   Four behaviours of the opponent beside the way to 3: some of them get
%   the ball, some do not.
test(direct_pass_po_four_behaviours, [forall(bench_granularity(G))]) :-
    results(direct_pass_po, G, Res),
    forall(member(opt(_, _, NT, _), Res), assertion(NT == 4)),
    prob(direct_pass_po, G, 3, P3),
    assertion((P3 > 0.0, P3 < 1.0)).

test(finer_plans_have_more_actions, [forall(bench_task(T, _, _, _))]) :-
    avg_actions(T, fine, F), avg_actions(T, middle, M), avg_actions(T, coarse, C),
    assertion(F > M),
    assertion(M > C).

%   The teammate computes the double pass from the ball holder's view:
%   its projections (agent 3) are the ball holder's (agent 2).
test(double_pass_teammate_view) :-
    bench_domain(Dom),
    bench_start_state(Dom, coarse, double_pass_chance, _-S),
    icp_context(Dom, [agent(3)], Ctx3),
    bench_project_task(Ctx3, S, double_pass, coarse, Res3),
    results(double_pass, coarse, Res2),
    maplist([opt(O, P, _, _), O-P]>>true, Res3, V3),
    maplist([opt(O, P, _, _), O-P]>>true, Res2, V2),
    assertion(V3 == V2).

%   fine has no continuous change: the ball is a constant model, moved by
%   serverCycle, and the clock stays; middle lets time pass with waitFor.
test(fine_steps_the_server, [nondet]) :-
    bench_domain(Dom),
    bench_start_state(Dom, fine, pass_chance, Ctx-S),
    icp_offline(Ctx, bench_direct_pass(fine, 2, 4), S, run(Steps, SF)),
    !,
    aggregate_all(count, member(act(serverCycle), Steps), NC),
    icp_eval(Ctx, SF, cyc, Cyc),
    icp_eval(Ctx, SF, now, Now),
    icp_state:state_raw(Ctx, SF, ballPos, M),
    assertion(NC =:= Cyc),
    assertion(Cyc > 5),
    assertion(Now =:= 0),
    assertion(M = constant(_)).

test(middle_passes_time, [nondet]) :-
    bench_domain(Dom),
    bench_start_state(Dom, middle, pass_chance, Ctx-S),
    icp_offline(Ctx, bench_direct_pass(middle, 2, 4), S, run(Steps, SF)),
    !,
    assertion(memberchk(act(dashToPoint(opp(1), _)), Steps)),
    icp_eval(Ctx, SF, now, Now),
    assertion(Now > 5).


%   The fine model moves things as the server does: a kicked ball after
%   k serverCycles is where soccer_models' decay formula puts it, a player
%   dashing at full power has covered dash_distance/2.
test(fine_ball_motion, [nondet]) :-
    bench_domain(Dom),
    bench_start_state(Dom, fine, pass_chance, Ctx-S0),
    icp_offline(Ctx, [b_kick(fine, 2, [15.0, 0.0], 1.0)], S0, run(_, S1)), !,
    icp_eval(Ctx, S1, ballVel, V),
    icp_offline(Ctx, while(cyc < 8, serverCycle), S1, run(_, S2)), !,
    icp_eval(Ctx, S2, ballPos, Pos),
    soccer_models:decay_at(decay([0.5, 0.0], V, 0, 0.94), 8, Want, _),
    soccer_models:vec_dist(Pos, Want, D),
    assertion(D < 1.0e-9).

test(fine_dash_motion, [nondet]) :-
    bench_domain(Dom),
    bench_start_state(Dom, fine, pass_chance, Ctx-S0),
    icp_eval(Ctx, S0, playerPos(opp(1)), P0),
    icp_offline(Ctx, while(cyc < 5, [dash(opp(1), 100), serverCycle]), S0, run(_, S1)), !,
    icp_eval(Ctx, S1, playerPos(opp(1)), P1),
    soccer_models:vec_dist(P0, P1, D),
    soccer_models:dash_distance(5, Want),
    assertion(abs(D - Want) < 1.0e-9).

:- end_tests(bench_tasks).

:- begin_tests(bench_driver).

%   bench_main.pl --quick and report.pl end to end, into a temporary
%   directory.
test(driver_and_report) :-
    bench_root(Root),
    tmp_file(bench, Tmp),
    make_directory_path(Tmp),
    directory_file_path(Root, 'domain/bench/bench_main.pl', Main),
    directory_file_path(Root, 'domain/bench/report.pl', Report),
    run_swipl([Main, '--quick', '--out', Tmp], S1),
    assertion(S1 == exit(0)),
    directory_file_path(Tmp, 'projection.md', Md),
    read_file_to_string(Md, Text, []),
    split_string(Text, "\n", "", Lines),
    include([L]>>sub_string(L, 0, _, _, "| "), Lines, Rows),
    findall(L, ( member(L, Rows), bench_task(T, _, _, _), format(string(P), "| ~w |", [T]),
                 sub_string(L, 0, _, _, P) ), TaskRows),
    assertion(length(TaskRows, 12)),
    assertion(( member(L, Lines), sub_string(L, 0, _, _, "| 2 | ") )),
    assertion(( member(L, Lines), sub_string(L, 0, _, _, "| 100 | ") )),
    directory_file_path(Tmp, 'BENCHMARKS.md', Out),
    run_swipl([Report, '--bench', Tmp, '--out', Out, '--no-plots'], S2),
    assertion(S2 == exit(0)),
    read_file_to_string(Out, R, []),
    assertion(sub_string(R, 0, _, _, "# Benchmarks")),
    assertion(sub_string(R, _, _, _, "| CPU |")),
    assertion(sub_string(R, _, _, _, "Decision latency")),
    delete_directory_and_contents(Tmp).

run_swipl(Args, Status) :-
    bench_root(Root),
    process_create(path(swipl), Args,
                   [cwd(Root), stdout(null), stderr(null), process(Pid)]),
    process_wait(Pid, Status).

:- end_tests(bench_driver).
