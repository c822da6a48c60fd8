/*  Behaviour check for speed work (not a test, not a benchmark): the
    play_soccer decisions and the Figure 10 projections of the bench
    start states, written as text so that two versions of the interpreter
    can be compared.

        swipl domain/bench/decision_check.pl [--root DIR] --out FILE
        swipl domain/bench/decision_check.pl [--root DIR] --compare FILE

    DIR (default: this checkout) is the project whose interpreter and
    domain are loaded, so the same script checks an older checkout:
    write FILE with `--root OLD`, then compare with the new one. Each
    decision is play_soccer run on-line against the simulated
    environment (as bench_main.pl's latency) by the ball holder 2 and its
    partner 3 from every start state of bench_lib.pl, up to the first
    action sent; its whole JSON trace is kept (every projection with its
    probability, configurations, traces and pruned mass, the paths, what
    was sent). Each projection is every option of every Figure 10 task at
    every granularity with its probability and trace statistics.
    --compare prints the entries that differ and exits 1 if any does.
*/
:- use_module(library(optparse)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(readutil)).

:- initialization(main, main).

opts_spec(
    [ [opt(root), type(atom), default(''), longflags([root]),
       help('the checkout to load (default: this one)')],
      [opt(out), type(atom), default(''), longflags([out]),
       help('write the entries to this file')],
      [opt(compare), type(atom), default(''), longflags([compare]),
       help('compare the entries with this file')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    opt_parse(Spec, Argv, Opts, _),
    option(root(Root0), Opts),
    root_dir(Root0, Root),
    atomic_list_concat([Root, '/domain/bench/bench_lib'], Lib),
    atomic_list_concat([Root, '/interpreter/prolog/icpgolog'], Icp),
    use_module(user:Lib),
    use_module(user:Icp),
    entries(Es),
    option(out(Out), Opts),
    option(compare(Cmp), Opts),
    (   Out \== ''
    ->  setup_call_cleanup(open(Out, write, S),
                           forall(member(E, Es), ( writeq(S, E), write(S, '.\n') )),
                           close(S)),
        length(Es, N),
        format("~d entries written to ~w~n", [N, Out])
    ;   Cmp \== ''
    ->  read_file_to_terms(Cmp, Old, []),
        compare_entries(Old, Es, Bad),
        length(Es, N),
        (   Bad =:= 0
        ->  format("all ~d entries identical to ~w~n", [N, Cmp])
        ;   format("~d of ~d entries differ from ~w~n", [Bad, N, Cmp]),
            halt(1)
        )
    ;   format(user_error, "give --out FILE or --compare FILE~n", []),
        halt(2)
    ).

:- dynamic here/1.
:- prolog_load_context(directory, D), assertz(here(D)).

%   The checkout to load: --root, or the one this file is in.

root_dir('', Root) :- !, here(D), atomic_list_concat([D, '/../..'], R0),
    absolute_file_name(R0, Root).
root_dir(R0, Root) :- absolute_file_name(R0, Root).

entries(Es) :-
    bench_lib:bench_domain(Dom),
    findall(E, decision_entry(Dom, E), Ds),
    findall(E, projection_entry(Dom, E), Ps),
    append(Ds, Ps, Es).

decision_entry(Dom, decision(Start, Ag, Status, Action, Lines)) :-
    member(Start, [figure8, pass_chance, pass_chance_po, double_pass_chance, goal_chance]),
    once(bench_lib:bench_start_facts(Start, Facts)),
    member(Ag, [2, 3]),
    script(Facts, Script),
    with_output_to(string(Json),
                   ( current_output(Out),
                     decide(Dom, Ag, Out, Script, Status, Action) )),
    split_string(Json, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines).

projection_entry(Dom, projection(T, G, Res)) :-
    bench_lib:bench_task(T, Start, _, _),
    bench_lib:bench_granularity(G),
    bench_lib:bench_start_state(Dom, G, Start, Ctx-S),
    bench_lib:bench_task(T, _, Options-G, _),
    findall(O-P-St, ( member(O-C-Pr, Options),
                      icpgolog:icp_pproj_stats(Ctx, S, C, Pr, P, St) ), Res).

%   As bench_main.pl's decision latency: the world at cycle 0, the first
%   action sent ends the run.
script(Facts, [end_time(60), outcome(_, failed(bench_decided)) | Events]) :-
    foldl(script_event, Facts, Events, []).

script_event(ball = P, [at(0, set(ballPos, decay(P, [0.0, 0.0], 0, 0.94)))|R], R).
script_event(player(X) = P, [at(0, set(playerPos(X), decay(P, [0.0, 0.0], 0, 0.4)))|R], R).
script_event(kickable(X) = B, [at(0, set(kickable(X), B))|R], R).

decide(Dom, Ag, Out, Script, Status, Action) :-
    icpgolog:icp_run_sim(Dom, play_soccer,
                         [agent(Ag), json(Out),
                          script([at(0, set(playmode, play_on))|Script]), max_idle(2)],
                         result(Status0, _, Exec)),
    (   Status0 = failed(A, bench_decided) -> Status = decided, Action = A
    ;   Status = Status0, ( Exec = [Action|_] -> true ; Action = none )
    ).

compare_entries(Old, New, Bad) :-
    length(Old, NO), length(New, NN),
    (   NO =\= NN -> format("~d entries before, ~d now~n", [NO, NN]) ; true ),
    foldl(compare_entry, Old, New, 0, Bad0),
    ( NO =\= NN -> Bad is Bad0 + 1 ; Bad = Bad0 ).

compare_entry(O, N, B0, B) :-
    (   O =@= N
    ->  B = B0
    ;   entry_name(N, Name),
        format("differs: ~w~n", [Name]),
        B is B0 + 1
    ).

entry_name(decision(St, Ag, _, _, _), decision(St, Ag)).
entry_name(projection(T, G, _), projection(T, G)).
