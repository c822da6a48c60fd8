/*  Benchmark (not a test): the cost of one test after N executed actions,
    under progression and under regression (docs/LANGUAGE.md section 6).

        swipl interpreter/bench/progression.pl [OUT.md]

    Prints the table and writes it to docs/bench/progression.md (or OUT.md).
    Two tests on the same history:
      - simple:      count >= 0, where every action's effect on count is
                     unconditional (regression walks the history: O(N));
      - conditional: flag(1) = false, where toggle's effect on flag(1)
                     depends on flag(1) and on count (regression re-enters
                     the history at every affecting action: grows much
                     faster than N).
    Regression is capped: a test that takes longer than the budget (10 s)
    is stopped (wall-clock budget 10 s), not run again for larger N, and the table says so.
*/
:- initialization(main, main).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../prolog', Lib),
   asserta(user:file_search_path(icp, Lib)).
:- use_module(icp(icpgolog)).
:- use_module(icp(icp_state)).
:- use_module(test_timing).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(time)).

domain_text("
prim_fluent(count). prim_fluent(flag(N)) :- between(1, 10, N).
prim_action(tick). prim_action(toggle(N)) :- between(1, 10, N).
poss(tick, true). poss(toggle(_), true).
causes_val(tick, count, count + 1, true).
causes_val(toggle(N), flag(N), true, and(flag(N) = false, count >= 0)).
causes_val(toggle(N), flag(N), false, and(flag(N) = true, count >= 0)).
initial_val(count, 0).
initial_val(flag(N), false) :- between(1, 10, N).
").

test(simple, count >= 0).
test(conditional, flag(1) = false).

budget(10.0).

main :-
    current_prolog_flag(argv, Argv),
    ( Argv = [Out|_] -> true ; Out = 'docs/bench/progression.md' ),
    domain_text(T),
    icp_load_domain_string(T, Dom, [file('bench_counter.pl')]),
    icp_context(Dom, [], P),
    icp_context(Dom, [evaluator(regression)], R),
    Ns = [10, 1000, 100000],
    foldl(measure_n(P, R), Ns, []-[], Rows0-_),
    reverse(Rows0, Rows1),
    findall(Row, ( test(Name, _), member(Row, Rows1), Row = row(Name, _, _, _, _) ), Rows),
    table(Rows, Lines),
    forall(member(L, Lines), format("~s~n", [L])),
    setup_call_cleanup(open(Out, write, S),
                       ( header(S), forall(member(L, Lines), format(S, "~s~n", [L])), footer(S) ),
                       close(S)),
    format("table written to ~w~n", [Out]).

%   the history: every 10th action is toggle(1), the others tick/toggle(2..)
history(N, As) :-
    numlist(1, N, Is),
    maplist([I, A]>>( I mod 10 =:= 0 -> A = toggle(1)
                    ; I mod 3 =:= 0 -> K is 2 + I mod 9, A = toggle(K)
                    ; A = tick ), Is, As).

build(Ctx, N, S) :-
    history(N, As),
    icp_initial_state(Ctx, S0),
    foldl([A, X0, X]>>icp_progress(Ctx, X0, A, X), As, S0, S).

%   measure every test after N actions; Capped lists the tests whose
%   regression already exceeded the budget at a smaller N
measure_n(P, R, N, Rows0-Capped0, Rows-Capped) :-
    build(P, N, SP),
    build(R, N, SR),
    findall(Name-C, test(Name, C), Tests),
    foldl(measure(P, R, SP, SR, N), Tests, Rows0-Capped0, Rows-Capped).

measure(P, R, SP, SR, N, Name-C, Rows0-Capped0, [row(Name, N, TP, TR, Note)|Rows0]-Capped) :-
    time_per_test(P, C, SP, TP, VP),
    budget(B),
    (   memberchk(Name, Capped0)
    ->  TR = capped, Capped = Capped0,
        format(atom(Note), "regression capped (over ~w s per test at a smaller N)", [B])
    ;   catch(call_with_time_limit(B, time_per_test(R, C, SR, TR0, VR)), time_limit_exceeded,
              TR0 = capped),
        (   TR0 == capped
        ->  TR = capped, Capped = [Name|Capped0],
            format(atom(Note), "regression capped (one test took over ~w s)", [B])
        ;   TR = TR0, Capped = Capped0,
            ( VP == VR -> Note = '' ; Note = 'ANSWERS DIFFER' )
        )
    ).


table(Rows, ["| test | N actions | progression (µs/test) | regression (µs/test) | note |",
             "|---|---:|---:|---:|---|" | Ls]) :-
    maplist(line, Rows, Ls).

line(row(Name, N, TP, TR, Note), L) :-
    TPu is TP * 1.0e6,
    (   TR == capped -> TRs = "capped"
    ;   TRu is TR * 1.0e6, format(string(TRs), "~1f", [TRu])
    ),
    format(codes(L), "| ~w | ~D | ~2f | ~s | ~w |", [Name, N, TPu, TRs, Note]).

header(S) :-
    format(S, "# Progression vs regression: the cost of one test~n~n", []),
    format(S, "Written by `swipl interpreter/bench/progression.pl` (`make bench`).~n", []),
    current_prolog_flag(version, V),
    Major is V // 10000, Minor is (V // 100) mod 100, Patch is V mod 100,
    format(S, "CPU time of one test after N executed actions (SWI-Prolog ~w.~w.~w, 2 shared cores).~n~n",
           [Major, Minor, Patch]).

footer(S) :-
    format(S, "~nsimple: `count >= 0` (tick's effect on count is unconditional).~n", []),
    format(S, "conditional: `flag(1) = false` (toggle's effects on flag(N) are conditional on flag(N) and count).~n", []),
    format(S, "Progression reads the current values (an assoc): its cost does not grow with N.~n", []),
    format(S, "Regression goes back through the history; a test that takes longer than 10 s (wall clock) is~n", []),
    format(S, "stopped and not run again for larger N (capped).~n", []).
