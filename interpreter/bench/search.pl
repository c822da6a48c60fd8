/*  Benchmark (not a test): the cost of the first solution of searches and
    projections over unbounded loops (docs/LANGUAGE.md section 3, the
    off-line rule for sequences and iterative deepening).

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

domain_text("
prim_fluent(na). prim_fluent(nb).
prim_action(a). prim_action(b).
poss(a, true). poss(b, true).
causes_val(a, na, na + 1, true).
causes_val(b, nb, nb + 1, true).
initial_val(na, 0). initial_val(nb, 0).
").

budget(20.0).

%   case(Name, How, Program or pproj term)
case(star_then_test, offline, search([star(a), ?(na = 2)])).
case(star_then_test, online, search([star(a), ?(na = 2)])).
case(star_then_test, pproj, pproj(na = 2, [star(a), ?(na = 2)])).
case(two_concurrent_loops, offline, search([conc(star(a), star(b)), ?(and(na = 2, nb = 1))])).
case(two_concurrent_loops, online, search([conc(star(a), star(b)), ?(and(na = 2, nb = 1))])).
case(loop_after_loop, offline, search([star(a), star(b), ?(and(na = 1, nb = 3))])).

main :-
    current_prolog_flag(argv, Argv),
    ( Argv = [Out|_] -> true ; Out = 'docs/bench/search.md' ),
    domain_text(T),
    icp_load_domain_string(T, Dom, [file('bench_loops.pl')]),
    findall(row(Name, How, P, R), ( case(Name, How, P), measure(Dom, How, P, R) ), Rows),
    table(Rows, Lines),
    forall(member(L, Lines), format("~s~n", [L])),
    setup_call_cleanup(open(Out, write, S),
                       ( header(S), forall(member(L, Lines), format(S, "~s~n", [L])), footer(S) ),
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
    format(S, "~noffline: the first execution of `icp_offline/4`; online: `icp_run_sim/4` (search re-planned at every step);~n", []),
    format(S, "pproj: `icp_pproj/5`. A case is stopped after 20 s of wall-clock time (not finished).~n", []),
    format(S, "Off-line, a sequence whose first element is final tries the rest first, and search deepens its~n", []),
    format(S, "bound on the number of steps (docs/LANGUAGE.md section 3). Before both (commit 6702c9d, same~n", []),
    format(S, "machine): `star_then_test` off-line not finished in 20 s, on-line 3688 ms (54 M inferences), pproj~n", []),
    format(S, "1568 ms (18 M inferences); `two_concurrent_loops` and `loop_after_loop` not finished in 20 s.~n", []).
