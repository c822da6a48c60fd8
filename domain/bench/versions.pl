/*  Two versions of the interpreter measured in one run (issue 24: ratios
    within one run, the machine being shared): DirectPassWithPO at the
    three granularities (bench_main.pl's Figure 10 work) and the
    play_soccer decision of players 2 and 3 (its decision latency), each
    version in its own swipl process, the versions alternating round by
    round.

        swipl domain/bench/versions.pl --before DIR --after DIR
              [--before-label L] [--after-label L]
              [--rounds R] [--runs N] [--latency-runs M] [--out FILE]

    DIR: a checkout (its domain/bench and interpreter are loaded). FILE
    (default docs/bench/versions.md) gets the table; every CPU time of
    both versions is pooled over the rounds, median and 99th percentile.
*/
:- use_module(library(optparse)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(process)).
:- use_module(library(readutil)).

:- initialization(main, main).

opts_spec(
    [ [opt(before), type(atom), default(''), longflags([before]), help('the old checkout')],
      [opt(after), type(atom), default(''), longflags([after]), help('the new checkout')],
      [opt(before_label), type(atom), default(''), longflags(['before-label']),
       help('how the table names the old checkout (default: its path and commit)')],
      [opt(after_label), type(atom), default(''), longflags(['after-label']),
       help('how the table names the new checkout')],
      [opt(rounds), type(integer), default(3), longflags([rounds]), help('rounds (both versions each)')],
      [opt(runs), type(integer), default(10), longflags([runs]), help('projections per round')],
      [opt(latency_runs), type(integer), default(30), longflags(['latency-runs']),
       help('decisions per agent and round')],
      [opt(out), type(atom), default('docs/bench/versions.md'), longflags([out]), help('the table')],
      [opt(measure), type(atom), default(''), longflags([measure]),
       help('(internal) measure the checkout DIR and print the times')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    opt_parse(Spec, Argv, Opts, _),
    option(measure(M), Opts),
    (   M \== ''
    ->  measure(M, Opts)
    ;   compare_versions(Opts)
    ).

% ---------------------------------------------------------------------------
% one version, in its own process

measure(Root0, Opts) :-
    absolute_file_name(Root0, Root),
    atomic_list_concat([Root, '/domain/bench/bench_lib'], Lib),
    atomic_list_concat([Root, '/interpreter/prolog/icpgolog'], Icp),
    use_module(user:Lib),
    use_module(user:Icp),
    option(runs(N), Opts),
    option(latency_runs(L), Opts),
    bench_lib:bench_domain(Dom),
    forall(member(G, [coarse, middle, fine]),
           (   po_times(Dom, G, N, Ts), print_term_line(t(po(G), Ts)) )),
    forall(member(Ag, [2, 3]),
           (   decision_times(Dom, Ag, L, Ts), print_term_line(t(decision(Ag), Ts)) )).

print_term_line(T) :- writeq(T), write('.'), nl, flush_output.

po_times(Dom, G, N, Ts) :-
    bench_lib:bench_task(direct_pass_po, Start, Options-G, _),
    bench_lib:bench_start_state(Dom, G, Start, Ctx-S),
    W = (forall(member(_-C-P, Options), icpgolog:icp_pproj_stats(Ctx, S, C, P, _, _))),
    once(W), once(W),
    findall(T, ( between(1, N, _), cpu(W, T) ), Ts).

decision_times(Dom, Ag, N, Ts) :-
    once(bench_lib:bench_start_facts(figure8, Facts)),
    foldl(script_event, Facts, Events, []),
    Script = [at(0, set(playmode, play_on)), end_time(60),
              outcome(_, failed(bench_decided)) | Events],
    W = icpgolog:icp_run_sim(Dom, play_soccer, [agent(Ag), script(Script), max_idle(2)], _),
    once(W), once(W),
    findall(T, ( between(1, N, _), cpu(W, T) ), Ts).

script_event(ball = P, [at(0, set(ballPos, decay(P, [0.0, 0.0], 0, 0.94)))|R], R).
script_event(player(X) = P, [at(0, set(playerPos(X), decay(P, [0.0, 0.0], 0, 0.4)))|R], R).
script_event(kickable(X) = B, [at(0, set(kickable(X), B))|R], R).

cpu(Goal, T) :-
    garbage_collect,
    statistics(cputime, T0),
    once(Goal),
    statistics(cputime, T1),
    T is T1 - T0.

% ---------------------------------------------------------------------------
% both, alternating

compare_versions(Opts) :-
    option(before(B0), Opts), option(after(A0), Opts),
    (   ( B0 == '' ; A0 == '' ) -> format(user_error, "give --before DIR and --after DIR~n", []), halt(2) ; true ),
    absolute_file_name(B0, B), absolute_file_name(A0, A),
    option(rounds(R), Opts),
    numlist(1, R, Rs),
    foldl(round(Opts, B, A), Rs, []-[], BTs-ATs),
    option(out(Out), Opts),
    setup_call_cleanup(open(Out, write, S), table(S, Opts, B, A, BTs, ATs), close(S)),
    read_file_to_string(Out, Text, []),
    format("~s", [Text]).

round(Opts, B, A, I, BT0-AT0, BT-AT) :-
    format(user_error, "round ~d: before~n", [I]),
    run_measure(Opts, B, Bs),
    format(user_error, "round ~d: after~n", [I]),
    run_measure(Opts, A, As),
    append(BT0, Bs, BT), append(AT0, As, AT).

run_measure(Opts, Root, Terms) :-
    source_file(compare_versions(_), Me),
    option(runs(N), Opts), option(latency_runs(L), Opts),
    format(atom(NA), "~d", [N]), format(atom(LA), "~d", [L]),
    process_create(path(swipl), [Me, '--measure', Root, '--runs', NA, '--latency-runs', LA],
                   [stdout(pipe(Out)), process(Pid)]),
    read_string(Out, _, Str), close(Out),
    process_wait(Pid, exit(0)),
    term_string(_, "x"),
    split_string(Str, "\n", "", Lines),
    findall(T, ( member(Ln, Lines), Ln \== "", term_string(T0, Ln), T0 = t(_, _), T = T0 ), Terms).

table(S, Opts, B, A, BTs, ATs) :-
    option(rounds(R), Opts), option(runs(N), Opts), option(latency_runs(L), Opts),
    option(before_label(BL), Opts), option(after_label(AL), Opts),
    ( BL == '' -> git_rev(B, BR) ; BR = BL ),
    ( AL == '' -> git_rev(A, AR) ; AR = AL ),
    format(S, "## Before and after, in one run~n~n", []),
    format(S, "Written by `swipl domain/bench/versions.pl --before ~w --after ~w` (~w rounds, each: both versions in turn, ", [BR, AR, R]),
    format(S, "each in its own process; ~d projections and ~d decisions per agent and round). ", [N, L]),
    format(S, "CPU time; the times of the rounds pooled. DirectPassWithPO: both options projected (bench_main.pl's Figure 10 work). ", []),
    format(S, "Decision: play_soccer from the Figure 8 start state up to the first action sent (bench_main.pl's decision latency).~n~n", []),
    format(S, "| measurement | before median (ms) | after median (ms) | before p99 (ms) | after p99 (ms) | before / after (median) |~n", []),
    format(S, "|---|---:|---:|---:|---:|---:|~n", []),
    forall(member(K, [po(coarse), po(middle), po(fine), decision(2), decision(3)]),
           (   pooled(K, BTs, BX), pooled(K, ATs, AX),
               stats(BX, BM, BP), stats(AX, AM, AP),
               Q is BM / AM,
               label(K, Lab),
               maplist(ms, [BM, AM, BP, AP], [S1, S2, S3, S4]),
               format(S, "| ~w | ~w | ~w | ~w | ~w | ~2f |~n", [Lab, S1, S2, S3, S4, Q])
           )).

label(po(G), L) :- format(atom(L), "DirectPassWithPO ~w", [G]).
label(decision(Ag), L) :- format(atom(L), "play_soccer decision, player ~w", [Ag]).

pooled(K, Ts, X) :- findall(T, ( member(t(K, L), Ts), member(T, L) ), X).

stats(X, M, P) :-
    msort(X, S), length(S, N),
    KM is max(1, ceiling(0.5 * N)), nth1(KM, S, M),
    KP is max(1, min(N, ceiling(0.99 * N))), nth1(KP, S, P).

ms(T, S) :- X is T * 1000, format(atom(S), "~3f", [X]).

git_rev(Dir, Rev) :-
    catch(( process_create(path(git), ['-C', Dir, 'rev-parse', '--short', 'HEAD'],
                           [stdout(pipe(O)), stderr(null), process(P)]),
            read_line_to_string(O, L), close(O), process_wait(P, exit(0)),
            string(L), atom_string(Rev0, L) ), _, fail),
    !,
    format(atom(Rev), "~w (~w)", [Dir, Rev0]).
git_rev(Dir, Dir).
