/*  Benchmark (not a test): the cost of the first solution of searches and
    projections over unbounded loops (docs/LANGUAGE.md section 3, the
    off-line rule for sequences and iterative deepening), and whole on-line
    runs of search with the plan kept (replan(on_change), the default)
    against a search at every step (replan(every_step)).

        swipl interpreter/bench/search.pl [OUT.md]

    Prints the table and writes it to docs/bench/search.md (or OUT.md).
    Each case is run once, with a wall-clock budget of 20 s: a case that
    does not answer within it is reported as not finished (a benchmark
    never fails on time).
*/
:- initialization(main, main).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../prolog', Lib),
   asserta(user:file_search_path(icp, Lib)).
:- use_module(icp(icpgolog)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(time)).
:- use_module(library(memfile)).

domain_text("
prim_fluent(na). prim_fluent(nb).
prim_action(a). prim_action(b).
poss(a, true). poss(b, true).
causes_val(a, na, na + 1, true).
causes_val(b, nb, nb + 1, true).
initial_val(na, 0). initial_val(nb, 0).
exog_action(bump). causes_val(bump, na, na + 1, true).
").

budget(20.0).

%   case(Name, How, Program or pproj term)
case(star_then_test, offline, search([star(a), ?(na = 2)])).
case(star_then_test, online, search([star(a), ?(na = 2)])).
case(star_then_test, pproj, pproj(na = 2, [star(a), ?(na = 2)])).
case(two_concurrent_loops, offline, search([conc(star(a), star(b)), ?(and(na = 2, nb = 1))])).
case(two_concurrent_loops, online, search([conc(star(a), star(b)), ?(and(na = 2, nb = 1))])).
case(loop_after_loop, offline, search([star(a), star(b), ?(and(na = 1, nb = 3))])).

%   run_case(Name, Domain, Program, Script): whole on-line runs, each with
%   both values of the option replan
run_case(count_to_200, loops, search(while(na < 200, a)), []).
run_case(star_then_test_20, loops, search([star(a), ?(na = 20)]), []).
run_case(two_loops_3_3, loops, search([conc(star(a), star(b)), ?(and(na = 3, nb = 3))]), []).
run_case(ndet_loop_4_4, loops, search([star(ndet(a, b)), ?(and(na = 4, nb = 4))]), []).
run_case(exog_mid_plan, loops, search([a, waitFor(now >= 2), star(a), ?(na = 30)]), [at(2, exog(bump))]).
run_case(elevator, elevator, control_search, []).

main :-
    current_prolog_flag(argv, Argv),
    ( Argv = [Out|_] -> true ; Out = 'docs/bench/search.md' ),
    domain_text(T),
    icp_load_domain_string(T, Dom, [file('bench_loops.pl')]),
    findall(row(Name, How, P, R), ( case(Name, How, P), measure(Dom, How, P, R) ), Rows),
    table(Rows, Lines),
    forall(member(L, Lines), format("~s~n", [L])),
    prolog_load_context_dir(Dir),
    atom_concat(Dir, '/../../domain/examples/elevator.pl', ElevFile),
    icp_load_domain(ElevFile, Elev),
    findall(Row, ( run_case(Name, DN, P, Script),
                   member(Replan, [every_step, on_change]),
                   ( DN == loops -> D = Dom ; D = Elev ),
                   run_row(Name, D, P, Script, Replan, Row) ), RunRows),
    run_table(RunRows, RunLines),
    forall(member(L, RunLines), format("~s~n", [L])),
    setup_call_cleanup(open(Out, write, S),
                       ( header(S), forall(member(L, Lines), format(S, "~s~n", [L])), footer(S),
                         run_header(S), forall(member(L, RunLines), format(S, "~s~n", [L])),
                         run_footer(S, RunRows) ),
                       close(S)),
    format("table written to ~w~n", [Out]).

%   R is r(CpuSeconds, Inferences, Answer) or not_finished
measure(Dom, How, P, R) :-
    budget(B),
    garbage_collect,
    statistics(cputime, T0),
    statistics(inferences, I0),
    catch(call_with_time_limit(B, run(How, Dom, P, A)), time_limit_exceeded, A = '$timeout'),
    statistics(cputime, T1),
    statistics(inferences, I1),
    (   ( A == '$timeout' ; A = error(time_limit_exceeded)-_ )   % on-line, the run's error
    ->  R = not_finished
    ;   T is T1 - T0, I is I1 - I0, R = r(T, I, A)
    ).

prolog_load_context_dir(Dir) :-
    source_file(main, File), file_directory_name(File, Dir).

%   One whole on-line run, timed without a trace, then run again with a
%   JSON trace to count its searches (the trace's search events).
run_row(Name, Dom, P, Script, Replan, run(Name, P, Replan, R, NS)) :-
    Opts = [max_idle(1), replan(Replan), script(Script)],
    measure_goal(icp_run_sim(Dom, P, Opts, result(St, _, Ex)), St-Ex, R),
    (   R = r(_, _, _)
    ->  new_memory_file(MF),
        setup_call_cleanup(open_memory_file(MF, write, J),
                           icp_run_sim(Dom, P, [json(J)|Opts], _),
                           close(J)),
        memory_file_to_string(MF, Str),
        split_string(Str, "\n", "", Ls),
        aggregate_all(count, ( member(L, Ls), sub_string(L, _, _, _, "\"kind\":\"search\"") ), NS)
    ;   NS = '-'
    ).

measure_goal(G, A, R) :-
    budget(B),
    garbage_collect,
    statistics(cputime, T0),
    statistics(inferences, I0),
    catch(call_with_time_limit(B, G), time_limit_exceeded, A = '$timeout'),
    statistics(cputime, T1),
    statistics(inferences, I1),
    (   A == '$timeout' -> R = not_finished
    ;   T is T1 - T0, I is I1 - I0, R = r(T, I, A)
    ).

run_table(Rows, ["| case | program | replan | status-actions | searches | CPU (ms) | inferences |",
                 "|---|---|---|---|---:|---:|---:|" | Ls]) :-
    maplist(run_line, Rows, Ls).

run_line(run(Name, P, Replan, not_finished, _), L) :- !,
    budget(B),
    format(codes(L), "| ~w | `~q` | ~w | not finished in ~w s | - | - | - |", [Name, P, Replan, B]).
run_line(run(Name, P, Replan, r(T, I, St-Ex), NS), L) :-
    Ms is T * 1000,
    length(Ex, NA),
    format(codes(L), "| ~w | `~q` | ~w | ~q, ~d actions | ~w | ~1f | ~D |", [Name, P, Replan, St, NA, NS, Ms, I]).

run_header(S) :-
    format(S, "~n## Whole on-line runs: the plan kept or searched again at every step~n~n", []),
    format(S, "CPU time and inferences of one `icp_run_sim/4` run without a trace; searches: the `search`~n", []),
    format(S, "events of the same run with a JSON trace. `replan(on_change)` (the default) keeps the plan~n", []),
    format(S, "while the state is the one it expects; `replan(every_step)` searches again at every step~n", []),
    format(S, "(the behaviour before; docs/LANGUAGE.md section 3).~n~n", []).

run_footer(S, Rows) :-
    format(S, "~ncount_to_200 .. ndet_loop_4_4: the search domain above; exog_mid_plan: its exogenous `bump`~n", []),
    format(S, "(na + 1) arrives at 2 while the plan waits, so the kept plan is searched again once;~n", []),
    format(S, "elevator: `domain/examples/elevator.pl`, `control_search`.~n", []),
    (   forall(( member(run(N, _, every_step, r(_, _, A), _), Rows),
                 member(run(N, _, on_change, r(_, _, B), _), Rows) ), A == B)
    ->  format(S, "Both give the same status and actions in every case.~n", [])
    ;   format(S, "The status or the actions differ in some case.~n", [])
    ).

run(offline, Dom, P, Acts) :-
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S),
    (   once(icp_offline(Ctx, P, S, run(Steps, _)))
    ->  findall(X, member(act(X), Steps), Acts)
    ;   Acts = none
    ).
run(online, Dom, P, Status-Ex) :-
    icp_run_sim(Dom, P, [max_idle(1)], result(Status, _, Ex)).
run(pproj, Dom, pproj(C, P), Prob) :-
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S),
    icp_pproj(Ctx, S, C, P, Prob).

table(Rows, ["| case | how | program | first solution | CPU (ms) | inferences |",
             "|---|---|---|---|---:|---:|" | Ls]) :-
    maplist(line, Rows, Ls).

line(row(Name, How, P, not_finished), L) :- !,
    budget(B),
    format(codes(L), "| ~w | ~w | `~q` | not finished in ~w s | - | - |", [Name, How, P, B]).
line(row(Name, How, P, r(T, I, A)), L) :-
    Ms is T * 1000,
    format(codes(L), "| ~w | ~w | `~q` | `~q` | ~1f | ~D |", [Name, How, P, A, Ms, I]).

header(S) :-
    format(S, "# Search and projection over loops: the cost of the first solution~n~n", []),
    format(S, "Written by `swipl interpreter/bench/search.pl` (`make bench`).~n", []),
    current_prolog_flag(version, V),
    Major is V // 10000, Minor is (V // 100) mod 100, Patch is V mod 100,
    format(S, "CPU time and inferences until the first answer, default options (max_steps 100000), SWI-Prolog ~w.~w.~w, 2 shared cores.~n~n",
           [Major, Minor, Patch]).

footer(S) :-
    format(S, "~noffline: the first execution of `icp_offline/4`; online: `icp_run_sim/4` (the plan kept, table below);~n", []),
    format(S, "pproj: `icp_pproj/5`. A case is stopped after 20 s of wall-clock time (not finished).~n", []),
    format(S, "Off-line, a sequence whose first element is final tries the rest first, and search deepens its~n", []),
    format(S, "bound on the number of steps (docs/LANGUAGE.md section 3). Before both (commit 6702c9d, same~n", []),
    format(S, "machine): `star_then_test` off-line not finished in 20 s, on-line 3688 ms (54 M inferences), pproj~n", []),
    format(S, "1568 ms (18 M inferences); `two_concurrent_loops` and `loop_after_loop` not finished in 20 s.~n", []).
