/*  Benchmark (not a test): blackboard round trip Prolog -> C++ -> Prolog.

    Starts icp_bb_echo (a C++ body on its own blackboard segment), then
    N times: bb_send/5 a `ping` command and bb_wait_event/3 until its
    `done` event is back. Both sides block on futexes; nothing spins.
    Prints median, p99, mean and max and writes docs/bench/blackboard.md.

    usage: ICP_BUILD_DIR=build swipl agent_cpp/bench/blackboard_roundtrip.pl [N] [CXX_RESULT_FILE]
*/
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module('../prolog/blackboard').
:- use_module('../prolog/tests/echo_body').

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    (   Argv = [NA|_] -> atom_number(NA, N) ; N = 100000 ),
    (   Argv = [_, CxxFile|_] -> true ; CxxFile = none ),
    unique_bb_name(bench, Name),
    start_echo(Name, [], Pid),
    bb_open(Name, BB),
    Warm is min(10000, N // 10),
    rounds(BB, Warm, _),
    garbage_collect,
    rounds(BB, N, Us),
    bb_close(BB),
    kill_echo(Pid, term),
    stats(Us, Stats),
    print_stats('Prolog -> C++ -> Prolog (bb_send/5 + bb_wait_event/3)', N, Stats),
    write_report(N, Stats, CxxFile).

rounds(_, 0, []) :- !.
rounds(BB, K, [Us|T]) :-
    get_time(T0),
    bb_send(BB, ping, [], ping, Id),
    await(BB, Id),
    get_time(T1),
    Us is (T1 - T0) * 1.0e6,
    K1 is K - 1,
    rounds(BB, K1, T).

await(BB, Id) :-
    bb_wait_event(BB, 1, Es),
    (   memberchk(done(Id, _), Es) -> true ; await(BB, Id) ).

stats(Us, stats(Median, P99, Mean, Max)) :-
    msort(Us, S),
    length(S, L),
    nth_percentile(S, L, 0.50, Median),
    nth_percentile(S, L, 0.99, P99),
    sum_list(S, Sum), Mean is Sum / L,
    last(S, Max).

nth_percentile(S, L, P, V) :-
    I is max(1, min(L, ceiling(P * L))),
    nth1(I, S, V).

print_stats(Title, N, stats(Md, P99, Mean, Max)) :-
    format("~w, ~D round trips~n", [Title, N]),
    format("  median ~2f us   p99 ~2f us   mean ~2f us   max ~1f us~n", [Md, P99, Mean, Max]).

write_report(N, stats(Md, P99, Mean, Max), CxxFile) :-
    source_file(main, Here),
    file_directory_name(Here, BenchDir),
    atomic_list_concat([BenchDir, '/../../docs/bench/blackboard.md'], Out0),
    absolute_file_name(Out0, Out),
    file_directory_name(Out, OutDir),
    make_directory_path(OutDir),
    get_time(Now), format_time(atom(Date), '%F %H:%M UTC', Now, posix),
    current_prolog_flag(version_data, swi(Ma, Mi, Pa, _)),
    format(atom(V), "~w.~w.~w", [Ma, Mi, Pa]),
    cpu_count(Cpus),
    load_average(Load),
    setup_call_cleanup(
        open(Out, write, S),
        ( format(S, "# Blackboard round trip~n~n", []),
          format(S, "Measured ~w on this machine (~w CPUs, load average ~w, SWI-Prolog ~w),~n",
                 [Date, Cpus, Load, V]),
          format(S, "~D round trips each after a warm-up.~n", [N]),
          format(S, "A round trip is: send a command, the C++ body (`icp_bb_echo`) takes it from the~n", []),
          format(S, "command queue and answers with an event, receive that event. Both sides block on~n", []),
          format(S, "futexes in shared memory (no spinning). Wall-clock times; other jobs shared the~n", []),
          format(S, "machine, so the tail is noisy.~n~n", []),
          format(S, "| path | median (us) | p99 (us) | mean (us) | max (us) |~n", []),
          format(S, "|---|---:|---:|---:|---:|~n", []),
          format(S, "| Prolog -> C++ -> Prolog (bb_send/5, bb_wait_event/3) | ~2f | ~2f | ~2f | ~1f |~n",
                 [Md, P99, Mean, Max]),
          cxx_row(S, CxxFile),
          format(S, "~nReproduce: `cmake --build BUILD --target icp_blackboard icp_bb_echo icp_bb_bench`, then~n", []),
          format(S, "`BUILD/agent_cpp/icp_bb_bench --rounds 100000 --out /tmp/cxx.txt` and~n", []),
          format(S, "`ICP_BUILD_DIR=BUILD swipl agent_cpp/bench/blackboard_roundtrip.pl 100000 /tmp/cxx.txt`~n", []),
          format(S, "(or `bash agent_cpp/bench/run_blackboard_bench.sh BUILD`).~n", [])
        ),
        close(S)),
    format("written ~w~n", [Out]).

cpu_count(N) :- catch(( current_prolog_flag(cpu_count, N) ), _, N = '?').

load_average(L) :-
    catch(( read_file_to_string('/proc/loadavg', S, []),
            split_string(S, " ", "", [L|_]) ), _, L = "?").

cxx_row(_, none) :- !.
cxx_row(S, File) :-
    exists_file(File), !,
    read_file_to_string(File, Row, []),
    format(S, "~w", [Row]).
cxx_row(_, _).
