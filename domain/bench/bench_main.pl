/*  The projection benchmarks (not a test): the paper's Figure 10 at three
    granularities, the growth with the number of pass options, the
    decision latency of play_soccer, and progression against regression
    on a soccer history.

        swipl domain/bench/bench_main.pl [--runs N] [--warmup K]
              [--latency-runs N] [--out DIR] [--quick]

    Writes DIR/projection.md (the tables), DIR/granularity.dat,
    DIR/pass_options.dat and DIR/history.dat (gnuplot data) and prints a
    progress line per measurement to standard error. DIR defaults to
    docs/bench. --quick: 3 runs, few options (for trying it out).

    Times are the CPU time of this Prolog thread (statistics/2
    `cputime`), so other processes on the machine disturb them little;
    the decision latency is given as wall time as well.
*/
:- use_module(library(optparse)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(readutil)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/bench_lib'], Lib),
   use_module(Lib),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icp_state'], St),
   use_module(St, [state_set/5]),
   atomic_list_concat([Dir, '/../../interpreter/bench/test_timing'], Tm),
   use_module(Tm).
:- use_module(library(yall)).

:- initialization(main, main).

opts_spec(
    [ [opt(runs), type(integer), default(30), longflags([runs]),
       help('timed runs per measurement (after the warm-up)')],
      [opt(warmup), type(integer), default(3), longflags([warmup]),
       help('untimed warm-up runs per measurement')],
      [opt(latency_runs), type(integer), default(200), longflags(['latency-runs']),
       help('timed play_soccer decisions')],
      [opt(out), type(atom), default('docs/bench'), longflags([out]),
       help('directory for projection.md and the .dat files')],
      [opt(quick), type(boolean), default(false), longflags([quick]),
       help('a short run (the smoke test): 2 runs, 1..2 pass options, small histories')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    opt_parse(Spec, Argv, Opts0, _),
    (   option(quick(true), Opts0)
    ->  Opts = [runs(2), warmup(0), latency_runs(5), max_options(2),
                histories([10, 100])|Opts0]
    ;   Opts = [max_options(10), histories([10, 100, 1000, 10000, 100000])|Opts0]
    ),
    option(out(Out), Opts),
    make_directory_path(Out),
    bench_domain(Dom),
    figure10(Dom, Opts, Fig),
    wake_compare(Dom, Opts, Wake),
    growth(Dom, Opts, Growth),
    latency(Dom, Opts, Lat),
    history(Dom, Opts, Hist),
    write_md(Out, Opts, Fig, Wake, Growth, Lat, Hist),
    write_dat(Out, Fig, Growth, Hist),
    atomic_list_concat([Out, '/projection.md'], Md),
    read_file_to_string(Md, Text, []),
    format("~s", [Text]),
    progress("projection tables written to ~w/projection.md", [Out]).

progress(Fmt, Args) :-
    format(user_error, Fmt, Args), nl(user_error), flush_output(user_error).

% ---------------------------------------------------------------------------
% timing

%   time_runs(:Goal, +Warmup, +Runs, +Label, -Times): CPU seconds of each run.
time_runs(Goal, Warmup, Runs, Label, Times) :-
    forall(between(1, Warmup, _), once(Goal)),
    numlist(1, Runs, Is),
    maplist(timed_run(Goal, Runs, Label), Is, Times).

timed_run(Goal, Runs, Label, I, T) :-
    (   ( I =:= 1 ; I mod 10 =:= 0 ; I =:= Runs )
    ->  format(user_error, "\r  ~w: run ~d/~d   ", [Label, I, Runs]),
        flush_output(user_error)
    ;   true
    ),
    garbage_collect,
    statistics(cputime, T0),
    once(Goal),
    statistics(cputime, T1),
    T is T1 - T0,
    (   I =:= Runs -> nl(user_error) ; true ).

percentile(Xs, P, V) :-
    msort(Xs, S),
    length(S, N),
    K is max(1, min(N, ceiling(P * N))),
    nth1(K, S, V).

median(Xs, M) :- percentile(Xs, 0.5, M).

% ---------------------------------------------------------------------------
% Figure 10

%   The paper's Figure 10 as legible in the seed text: only the row of
%   DirectPassWithPO survives (actions per plan, seconds).
paper(direct_pass_po, fine, 95, 7.22).
paper(direct_pass_po, middle, 42, 2.95).
paper(direct_pass_po, coarse, 41, 0.67).

figure10(Dom, Opts, Rows) :-
    rows_per_case('', Opts, figure10_row(Dom), Rows).

%   A row for every task at every granularity, by Make (called with the
%   task, the granularity, the warm-up and timed runs), with a progress line
%   for each, What before the task's name.
rows_per_case(What, Opts, Make, Rows) :-
    option(runs(R), Opts), option(warmup(W), Opts),
    findall(T-G, ( bench_task(T, _, _, _), bench_granularity(G) ), Cases),
    length(Cases, NC),
    findall(Row, ( nth1(I, Cases, T-G),
                   progress("[~d/~d] ~w~w ~w", [I, NC, What, T, G]),
                   call(Make, T, G, W, R, Row) ), Rows).

figure10_row(Dom, T, G, W, R, row(T, G, NOpts, AvgActs, NTraces, Med, P90, Best, Exp, Probs)) :-
    bench_task(T, Start, _, Exp),
    bench_start_state(Dom, G, Start, Ctx-S),
    bench_project_task(Ctx, S, T, G, Res),
    bench_best(Res, Best),
    length(Res, NOpts),
    foldl(count_actions, Res, 0-0, SumA-NTraces),
    AvgActs is SumA / NTraces,
    maplist([opt(O, P, _, _), O-P]>>true, Res, Probs),
    format(atom(Label), "~w ~w", [T, G]),
    time_runs(project_all(Ctx, S, T, G), W, R, Label, Times),
    median(Times, Med),
    percentile(Times, 0.9, P90).

count_actions(opt(_, _, NT, As), A0-N0, A-N) :-
    sum_list(As, SA),
    A is A0 + SA,
    N is N0 + NT.

%   The timed work: every option's pproj, as the decision needs it.
project_all(Ctx, S, T, G) :-
    bench_task(T, _, Options-G, _),
    forall(member(_-C-P, Options), icp_pproj_stats(Ctx, S, C, P, _, _)).

% ---------------------------------------------------------------------------
% the wake-up search: closed form (the default) against the scan of every
% cycle boundary (option wakeup(scan)), in the same run, runs alternating

wake_compare(Dom, Opts, Rows) :-
    rows_per_case('wake-up: closed form against scan, ', Opts, wake_row(Dom), Rows).

wake_row(Dom, T, G, W, R, wake(T, G, ScanMed, ClosedMed, Same)) :-
    bench_task(T, Start, _, _),
    bench_start_state(Dom, G, Start, Ctx-S),
    icp_ctx:ctx_with_option(Ctx, wakeup, scan, Scan),
    task_probs(Ctx, S, T, G, P1),
    task_probs(Scan, S, T, G, P2),
    ( P1 == P2 -> Same = yes ; Same = no ),
    forall(between(1, W, _), ( project_all(Ctx, S, T, G), project_all(Scan, S, T, G) )),
    numlist(1, R, Is),
    maplist(wake_pair(Ctx, Scan, S, T, G), Is, Pairs),
    pairs_keys_values(Pairs, Closed, Scanned),
    median(Closed, ClosedMed),
    median(Scanned, ScanMed).

wake_pair(Ctx, Scan, S, T, G, _, C-Sc) :-
    cpu_of(project_all(Ctx, S, T, G), C),
    cpu_of(project_all(Scan, S, T, G), Sc).

cpu_of(Goal, T) :-
    garbage_collect,
    statistics(cputime, T0),
    once(Goal),
    statistics(cputime, T1),
    T is T1 - T0.

%   Every option's probability and trace statistics.
task_probs(Ctx, S, T, G, Ps) :-
    bench_task(T, _, Options-G, _),
    findall(O-P-St, ( member(O-C-Pr, Options), icp_pproj_stats(Ctx, S, C, Pr, P, St) ), Ps).

% ---------------------------------------------------------------------------
% growth with the number of pass options (DirectPass, 1..10 partners)

growth(Dom, Opts, Rows) :-
    option(runs(R0), Opts), option(warmup(W), Opts), option(max_options(Max), Opts),
    R is max(3, R0 // 2),
    findall(N-G, ( between(1, Max, N), bench_granularity(G) ), Cases),
    length(Cases, NC),
    findall(growth(G, N, Med, Probs),
            ( nth1(I, Cases, N-G),
              progress("[~d/~d] direct_pass with ~d pass option(s), ~w", [I, NC, N, G]),
              growth_case(Dom, N, G, W, R, Med, Probs) ),
            Rows).

growth_case(Dom, N, G, W, R, Med, Probs) :-
    bench_pass_options(N, Start),
    bench_start_state(Dom, G, Start, Ctx-S),
    Last is N + 2,
    numlist(3, Last, Mates),
    maplist({G}/[T, T-has_ball(T)-bench_direct_pass(G, 2, T)]>>true, Mates, Options),
    findall(T-P, ( member(T-C-Pr, Options), icp_pproj_stats(Ctx, S, C, Pr, P, _) ), Probs),
    format(atom(Label), "~d options ~w", [N, G]),
    time_runs(forall(member(_-C-Pr, Options), icp_pproj_stats(Ctx, S, C, Pr, _, _)), W, R, Label, Times),
    median(Times, Med).

% ---------------------------------------------------------------------------
% decision latency: play_soccer on-line from the double-pass start state,
% up to the first action sent to the body

%   One row per agent: the ball holder 2, and its partner 3, which runs
%   the same decision from the ball holder's view.
latency(Dom, Opts, Rows) :-
    findall(Row, ( member(Ag, [2, 3]), latency(Dom, Opts, Ag, Row) ), Rows).

latency(Dom, Opts, Ag, lat(Ag, Action, Status, CpuMed, CpuP99, WallMed, WallP99, N)) :-
    option(latency_runs(N), Opts), option(warmup(W), Opts),
    progress("play_soccer decision latency of player ~w (~d runs)", [Ag, N]),
    bench_start_facts(figure8, Facts),
    script(Facts, Script),
    decide(Dom, Ag, Script, Status, Action),
    forall(between(1, W, _), decide(Dom, Ag, Script, _, _)),
    numlist(1, N, Is),
    maplist(timed_decision(Dom, Ag, Script, N), Is, Pairs),
    pairs_keys_values(Pairs, Cpu, Wall),
    median(Cpu, CpuMed), percentile(Cpu, 0.99, CpuP99),
    median(Wall, WallMed), percentile(Wall, 0.99, WallP99).

timed_decision(Dom, Ag, Script, N, I, C-Wl) :-
    (   ( I =:= 1 ; I mod 50 =:= 0 ; I =:= N )
    ->  format(user_error, "\r  play_soccer: decision ~d/~d   ", [I, N]),
        flush_output(user_error)
    ;   true
    ),
    garbage_collect,
    statistics(cputime, C0), get_time(W0),
    decide(Dom, Ag, Script, _, _),
    statistics(cputime, C1), get_time(W1),
    C is C1 - C0, Wl is W1 - W0,
    (   I =:= N -> nl(user_error) ; true ).

%   The world at cycle 0 as the simulated environment's script; the first
%   action sent ends the run (the body answers it with failed).
script(Facts, [end_time(60), outcome(_, failed(bench_decided)) | Events]) :-
    foldl(script_event, Facts, Events, []).

script_event(ball = P, [at(0, set(ballPos, decay(P, [0.0, 0.0], 0, 0.94)))|R], R).
script_event(player(X) = P, [at(0, set(playerPos(X), decay(P, [0.0, 0.0], 0, 0.4)))|R], R).
script_event(kickable(X) = B, [at(0, set(kickable(X), B))|R], R).

decide(Dom, Ag, Script, Status, Action) :-
    icp_run_sim(Dom, play_soccer, [agent(Ag), script([at(0, set(playmode, play_on))|Script]),
                                   max_idle(2)],
                result(Status0, _, Exec)),
    (   Status0 = failed(A, bench_decided) -> Status = decided, Action = A
    ;   Status = Status0, ( Exec = [Action|_] -> true ; Action = none )
    ).

% ---------------------------------------------------------------------------
% progression against regression on a soccer history

%   One test (the double pass's condition has_ball(2), and trySucceeded =
%   false) after N executed actions of the soccer domain, with a world
%   update of the ball every 10 actions. Regression is capped: a size whose
%   cost extrapolated linearly from the previous one exceeds the budget is
%   not measured.
history(Dom, Opts, Rows) :-
    option(histories(Ns), Opts),
    icp_context(Dom, [], P),
    icp_context(Dom, [evaluator(regression)], R),
    length(Ns, NN),
    foldl(history_row(Dom, P, R, NN), Ns, 1-none, _),
    findall(H, retract(hist_row(H)), Rows).

:- dynamic hist_row/1.

hist_budget(2.0).

hist_test(and(has_ball(2), trySucceeded = false)).

history_row(Dom, P, R, NN, N, I-Prev, I1-Cur) :-
    I1 is I + 1,
    progress("[~d/~d] progression vs regression after ~D actions", [I, NN, N]),
    hist_test(C),
    hist_state(Dom, P, N, SP),
    time_per_test(P, C, SP, TP, VP),
    hist_budget(B),
    (   Prev = prev(N0, TR0), number(TR0), Est is TR0 * N / N0, Est > B
    ->  TR = capped(Est), Agree = na
    ;   hist_state(Dom, R, N, SR),
        time_per_test(R, C, SR, TR, VR),
        ( VP == VR -> Agree = yes ; Agree = no )
    ),
    ( TR = capped(_) -> Cur = prev(N, none) ; Cur = prev(N, TR) ),
    assertz(hist_row(hist(N, TP, TR, Agree))).

hist_state(_Dom, Ctx, N, S) :-
    bench_start_facts(double_pass_chance, Facts),
    icp_initial_state(Ctx, S0),
    foldl(hist_fact(Ctx), Facts, S0, S1),
    state_set(Ctx, S1, playmode, play_on, S2),
    hist_actions(N, Ctx, S2, S).

hist_fact(Ctx, ball = P, S0, S) :- !, state_set(Ctx, S0, ballPos, decay(P, [0.0, 0.0], 0, 0.94), S).
hist_fact(Ctx, player(X) = P, S0, S) :- !, state_set(Ctx, S0, playerPos(X), decay(P, [0.0, 0.0], 0, 0.4), S).
hist_fact(Ctx, F = V, S0, S) :- state_set(Ctx, S0, F, V, S).

%   The bookkeeping actions of Figures 2-4, in turn.
hist_action(0, initializePassPartner).
hist_action(1, search_next_Passpartner(2)).
hist_action(2, setTrySucceeded(false)).
hist_action(3, startTimer).
hist_action(4, noteModeChange).

hist_actions(N, Ctx, S0, S) :- hist_actions(0, N, Ctx, S0, S).
hist_actions(I, N, _, S, S) :- I >= N, !.
hist_actions(I, N, Ctx, S0, S) :-
    K is I mod 5,
    hist_action(K, A),
    icp_progress(Ctx, S0, A, S1),
    (   I mod 10 =:= 9
    ->  X is -27.6 + 0.001 * I,
        state_set(Ctx, S1, ballPos, decay([X, -2.33], [0.0, 0.0], 0, 0.94), S2)
    ;   S2 = S1
    ),
    I1 is I + 1,
    hist_actions(I1, N, Ctx, S2, S).


% ---------------------------------------------------------------------------
% output

write_md(Out, Opts, Fig, Wake, Growth, Lat, Hist) :-
    atomic_list_concat([Out, '/projection.md'], File),
    setup_call_cleanup(open(File, write, S),
                       md(S, Opts, Fig, Wake, Growth, Lat, Hist),
                       close(S)).

md(S, Opts, Fig, Wake, Growth, Lat, Hist) :-
    option(runs(R), Opts), option(warmup(W), Opts),
    format(S, "# Projection benchmarks (domain/bench)~n~n", []),
    format(S, "Written by `swipl domain/bench/bench_main.pl` (`make bench`).~n~n", []),
    format(S, "## Projection at three granularities (the paper's Figure 10)~n~n", []),
    format(S, "Each task projects all its options with `pproj` from a fixed start state ", []),
    format(S, "(domain/bench/bench_lib.pl) and picks the most probable one. ", []),
    format(S, "Time: CPU time of projecting all options once; median and 90th percentile ", []),
    format(S, "of ~d runs after ~d warm-up runs. Actions: the average number of actions ", [R, W]),
    format(S, "of a projected trace, the simulated world's included (serverCycle, the opponents' runs and interceptions; all options, all `prob` branches). ", []),
    format(S, "Paper: Figure 10 of the ICPGolog paper (2003 hardware, a whole decision), ", []),
    format(S, "legible only for DirectPassWithPO; ratio = paper time / our median.~n~n", []),
    format(S, "| task | granularity | options | traces | actions / plan | median (ms) | p90 (ms) | probabilities | best (expected) | paper actions | paper time (s) | ratio |~n", []),
    format(S, "|---|---|---:|---:|---:|---:|---:|---|---|---:|---:|---:|~n", []),
    forall(member(Row, Fig), fig_line(S, Row)),
    fig_notes(S, Fig),
    wake_md(S, R, Wake),
    format(S, "~n## Growth with the number of pass options (DirectPass)~n~n", []),
    format(S, "Player 2 with the ball, N teammates on a half circle of 15 m, two opponents; ", []),
    format(S, "median CPU time of projecting a direct pass to each of them.~n~n", []),
    format(S, "| pass options | fine (ms) | middle (ms) | coarse (ms) | per option: fine / middle / coarse (ms) |~n", []),
    format(S, "|---:|---:|---:|---:|---|~n", []),
    findall(N, member(growth(_, N, _, _), Growth), Ns0), sort(Ns0, Ns),
    forall(member(N, Ns), growth_line(S, Growth, N)),
    growth_fit(S, Growth),
    Lat = [lat(_, _, _, _, _, _, _, LN)|_],
    format(S, "~n## Decision latency: play_soccer from the double-pass start state~n~n", []),
    format(S, "Start state: the paper's Figure 8 (bench_lib.pl `figure8`), where the soccer domain's own tests expect the double pass. ", []),
    format(S, "The soccer domain's `play_soccer` run on-line against the simulated environment ", []),
    format(S, "by the ball holder (player 2) and by its partner (player 3, which computes the ", []),
    format(S, "decision from the ball holder's view), from the world update at cycle 0 to the first ", []),
    format(S, "action the agent sends to its body (~d runs each, median and 99th percentile).~n~n", [LN]),
    format(S, "| agent | outcome | first action sent | CPU median (ms) | CPU p99 (ms) | wall median (ms) | wall p99 (ms) |~n", []),
    format(S, "|---|---|---|---:|---:|---:|---:|~n", []),
    forall(member(lat(Ag, A, St, CM, CP, WM, WP, _), Lat),
           (   ms(CM, CMs), ms(CP, CPs), ms(WM, WMs), ms(WP, WPs),
               format(S, "| ~w | ~w | `~q` | ~w | ~w | ~w | ~w |~n", [Ag, St, A, CMs, CPs, WMs, WPs])
           )),
    format(S, "~n## Progression against regression on a soccer history~n~n", []),
    hist_test(C),
    format(S, "CPU time of one test `~q` after N executed actions of the soccer domain ", [C]),
    format(S, "(the bookkeeping actions of Figures 2-4 in turn, a ball update every 10 actions). ", []),
    hist_budget(B),
    format(S, "Regression is not run where its cost, extrapolated linearly, exceeds ~w s per test.~n~n", [B]),
    format(S, "| N actions | progression (µs/test) | regression (µs/test) | same answer |~n", []),
    format(S, "|---:|---:|---:|---|~n", []),
    forall(member(H, Hist), hist_line(S, H)).

%   What the table says, computed from it.
fig_notes(S, Fig) :-
    format(S, "~nGranularities: fine = the server's one-cycle kick/dash/turn commands and an explicit ", []),
    format(S, "serverCycle, no continuous fluents; middle = one dashToPoint per moving player and cycle, ", []),
    format(S, "the ball a continuous fluent kicked with kickTo; coarse = the soccer domain's abilities (directPass, kickTo, ", []),
    format(S, "moveToPos, one run per opponent) with continuous fluents and waitFor (domain/bench/bench_domain.pl).~n~n", []),
    forall(bench_task(T, _, _, _),
           (   memberchk(row(T, fine, _, AF, _, MF, _, _, _, _), Fig),
               memberchk(row(T, middle, _, AM, _, MM, _, _, _, _), Fig),
               memberchk(row(T, coarse, _, AC, _, MC, _, _, _, _), Fig)
           ->  RF is MF / MC, RM is MM / MC, QF is AF / AC, QM is AM / AC,
               format(S, "- ~w: fine takes ~2f x and middle ~2f x the coarse time, with ~1f x and ~1f x its actions per plan.~n",
                      [T, RF, RM, QF, QM])
           ;   true
           )),
    findall(T, bench_task(T, _, _, _), Ts),
    (   forall(member(T, Ts), faster(Fig, T, coarse, fine)),
        forall(member(T, Ts), faster(Fig, T, coarse, middle))
    ->  format(S, "~nReading: coarse is the cheapest for every task, as in the paper. ", [])
    ;   format(S, "~nReading: coarse is not the cheapest for every task here. ", [])
    ),
    (   forall(member(T, Ts), faster(Fig, T, fine, middle))
    ->  format(S, "Unlike the paper, middle costs more than fine here although its plans have fewer actions: ", []),
        format(S, "a middle plan lets time pass with waitFor once per cycle, and each time the interpreter ", []),
        format(S, "compiles every waiting condition of every concurrent branch and searches its earliest time ", []),
        format(S, "(in closed form: the table after this one), while a fine step is a plain discrete update. ", []),
        format(S, "The paper's interpreter paid mostly per action; this one pays per waitFor.~n~n", [])
    ;   format(S, "The paper's order fine > middle > coarse does not hold for every task here.~n~n", [])
    ),
    format(S, "The paper's numbers: Figure 10 is garbled in the seed text. The only row that can be read ", []),
    format(S, "whole is DirectPassWithPO: fine 95 actions per plan and 7.22 s, middle 42 and 2.95 s, coarse 41 ", []),
    format(S, "and 0.67 s (the numbers follow the labels fine / middle / coarse under the column heads ", []),
    format(S, "`average no of actions / plan` and `time [s]`). A fragment `time [s] 101 middle 80 38` belongs ", []),
    format(S, "to one of the other rows but cannot be assigned to a task or column, so those rows are n/a.~n", []).

%   The wake-up search before and after, measured in this run.
wake_md(S, R, Wake) :-
    format(S, "~n## The wake-up search: closed form against the cycle-by-cycle scan~n~n", []),
    format(S, "The Figure 10 projections above with the default wake-up search (`wakeup(closed_form)`: each waiting condition ", []),
    format(S, "compiled once per state and checked only where one of its comparisons can change, from exact roots and, ", []),
    format(S, "for a decaying ball, logarithms) and with the search it replaced (`wakeup(scan)`: every cycle boundary in turn), ", []),
    format(S, "in this run, the two alternating; median CPU time of ~d runs each. Same: every option's probability and ", [R]),
    format(S, "trace statistics (traces, mass, horizon cuts) are identical.~n~n", []),
    format(S, "| projection | scan (ms) | closed form (ms) | scan / closed form | same |~n", []),
    format(S, "|---|---:|---:|---:|---|~n", []),
    forall(member(wake(T, G, Sc, Cl, Same), Wake),
           (   ms(Sc, ScS), ms(Cl, ClS),
               ( Cl > 0 -> Q is Sc / Cl, format(atom(QS), "~2f", [Q]) ; QS = '-' ),
               format(S, "| ~w ~w | ~w | ~w | ~w | ~w |~n", [T, G, ScS, ClS, QS, Same])
           )).

%   faster(+Fig, +T, +G1, +G2): G1's median time is below G2's for task T.
faster(Fig, T, G1, G2) :-
    memberchk(row(T, G1, _, _, _, M1, _, _, _, _), Fig),
    memberchk(row(T, G2, _, _, _, M2, _, _, _, _), Fig),
    M1 < M2.

ms(T, S) :- X is T * 1000, format(atom(S), "~3f", [X]).

fig_line(S, row(T, G, NO, AA, NT, Med, P90, Best, Exp, Probs)) :-
    ms(Med, MedS), ms(P90, P90S),
    maplist([O-P, A]>>format(atom(A), "~w: ~2f", [O, P]), Probs, PAs),
    atomic_list_concat(PAs, ', ', PS),
    (   Best == Exp -> BS = Best ; format(atom(BS), "~w (EXPECTED ~w)", [Best, Exp]) ),
    (   paper(T, G, PA, PT)
    ->  Ratio is PT / Med, format(atom(PAS), "~d", [PA]), format(atom(PTS), "~2f", [PT]),
        format(atom(RS), "~0f", [Ratio])
    ;   PAS = 'n/a', PTS = 'n/a', RS = '-'
    ),
    format(S, "| ~w | ~w | ~d | ~d | ~1f | ~w | ~w | ~w | ~w | ~w | ~w | ~w |~n",
           [T, G, NO, NT, AA, MedS, P90S, PS, BS, PAS, PTS, RS]).

growth_line(S, Growth, N) :-
    findall(G-M, member(growth(G, N, M, _), Growth), GMs),
    maplist(growth_cell(GMs), [fine, middle, coarse], [F, Mi, C]),
    maplist(per_option_cell(GMs, N), [fine, middle, coarse], [PF, PM, PC]),
    format(S, "| ~d | ~w | ~w | ~w | ~w / ~w / ~w |~n", [N, F, Mi, C, PF, PM, PC]).

per_option_cell(GMs, N, G, Cell) :-
    (   memberchk(G-T, GMs) -> PO is T / N, ms(PO, Cell) ; Cell = '-' ).

growth_cell(GMs, G, Cell) :-
    (   memberchk(G-T, GMs) -> ms(T, Cell) ; Cell = '-' ).

%   A least-squares line through the coarse and fine medians.
growth_fit(S, Growth) :-
    format(S, "~n", []),
    forall(member(G, [fine, middle, coarse]),
           (   findall(N-M, member(growth(G, N, M, _), Growth), Pts),
               Pts = [_, _|_]
           ->  fit(Pts, A, B, R2),
               A1 is A * 1000, B1 is B * 1000,
               format(S, "~w: time ≈ ~3f ms + ~3f ms × options (r² = ~3f).~n", [G, A1, B1, R2])
           ;   true
           )).

fit(Pts, A, B, R2) :-
    length(Pts, N),
    foldl(fit_sums, Pts, sx(0, 0, 0, 0, 0), sx(SX, SY, SXX, SXY, SYY)),
    D is N * SXX - SX * SX,
    B is (N * SXY - SX * SY) / D,
    A is (SY - B * SX) / N,
    Num is (N * SXY - SX * SY) ** 2,
    Den is D * (N * SYY - SY * SY),
    ( Den > 0 -> R2 is Num / Den ; R2 = 1.0 ).

fit_sums(X-Y, sx(SX0, SY0, SXX0, SXY0, SYY0), sx(SX, SY, SXX, SXY, SYY)) :-
    SX is SX0 + X, SY is SY0 + Y,
    SXX is SXX0 + X*X, SXY is SXY0 + X*Y, SYY is SYY0 + Y*Y.

hist_line(S, hist(N, TP, TR, Agree)) :-
    TPu is TP * 1.0e6,
    (   TR = capped(E) -> format(atom(TRs), "capped (extrapolated ~3g s)", [E])
    ;   TRu is TR * 1.0e6, format(atom(TRs), "~1f", [TRu])
    ),
    format(S, "| ~D | ~2f | ~w | ~w |~n", [N, TPu, TRs, Agree]).

write_dat(Out, Fig, Growth, Hist) :-
    atomic_list_concat([Out, '/granularity.dat'], F1),
    setup_call_cleanup(open(F1, write, S1), gran_dat(S1, Fig), close(S1)),
    atomic_list_concat([Out, '/pass_options.dat'], F2),
    setup_call_cleanup(open(F2, write, S2), growth_dat(S2, Growth), close(S2)),
    atomic_list_concat([Out, '/history.dat'], F3),
    setup_call_cleanup(open(F3, write, S3), hist_dat(S3, Hist), close(S3)).

gran_dat(S, Fig) :-
    format(S, "# task fine_ms middle_ms coarse_ms (median per task)~n", []),
    forall(bench_task(T, _, _, _),
           ( maplist(fig_ms(Fig, T), [fine, middle, coarse], [A, B, C]),
             format(S, "~w ~6f ~6f ~6f~n", [T, A, B, C]) )).

fig_ms(Fig, T, G, Ms) :-
    (   memberchk(row(T, G, _, _, _, Med, _, _, _, _), Fig) -> Ms is Med * 1000 ; Ms = 0 ).

growth_dat(S, Growth) :-
    format(S, "# options fine_ms middle_ms coarse_ms~n", []),
    findall(N, member(growth(_, N, _, _), Growth), Ns0),
    sort(Ns0, Ns),
    forall(member(N, Ns),
           ( maplist(growth_ms(Growth, N), [fine, middle, coarse], [A, B, C]),
             format(S, "~d ~6f ~6f ~6f~n", [N, A, B, C]) )).

growth_ms(Growth, N, G, Ms) :-
    (   memberchk(growth(G, N, Med, _), Growth) -> Ms is Med * 1000 ; Ms = 0 ).

hist_dat(S, Hist) :-
    format(S, "# actions progression_us regression_us (NaN: not run, capped)~n", []),
    forall(member(hist(N, TP, TR, _), Hist),
           (   TPu is TP * 1.0e6,
               (   TR = capped(_) -> TRs = 'NaN'
               ;   TRu is TR * 1.0e6, format(atom(TRs), "~6f", [TRu])
               ),
               format(S, "~d ~6f ~w~n", [N, TPu, TRs]) )).
