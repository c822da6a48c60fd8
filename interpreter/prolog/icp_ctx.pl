:- module(icp_ctx,
          [ ctx_new/3,          % +Dom, +Options, -Ctx
            ctx_dom/2,          % +Ctx, -Dom
            ctx_mode/2,         % +Ctx, -online|offline
            ctx_with_mode/3,    % +Ctx0, +Mode, -Ctx
            ctx_opt/3,          % +Ctx, +Key, -Value
            ctx_with_option/4,  % +Ctx0, +Key, +Value, -Ctx
            ctx_sink/2,         % +Ctx, -Sink
            ctx_cache_lookup/3, % +Ctx, +Key, -Value
            ctx_cache_store/3,  % +Ctx, +Key, +Value
            ctx_cache_reset/1,  % +Ctx
            ctx_random/2,       % +Ctx, -Float
            ctx_with_deadline/3,% +Ctx0, +Time, -Ctx
            ctx_deadline/2,     % +Ctx, -Time
            ctx_projector/2,    % +Ctx, -Closure
            ctx_silent_step/2,  % +Ctx, +ProcOrNone
            ctx_silent_reset/1, % +Ctx
            ctx_memory_check/1, % +Ctx
            ctx_current_proc/2  % +Ctx, -NameArity
          ]).
:- use_module(library(option)).
:- use_module(library(error)).

/** <module> The run context: domain, mode, options, trace sink, cache

A context is a value `icx(Dom, Mode, Opts, Run)` passed to every predicate
of the interpreter; nothing is kept in global state. `Opts` is a dict of
options (see icp_context/3). `Run` is a small mutable record owned by one
run (the per-decision-step projection cache, the generator used to pick
`prob` branches on-line, and the budget count of silent transitions with
the last procedure expanded); it is changed with nb_setarg/3 and never
shared between runs.

The context also carries the closure that evaluates `pproj(C, P)`
expressions (option `projector`): evaluation (icp_eval) sits below
projection (icp_project) in the module layers, so it receives the
projector as a value instead of importing it. icpgolog's icp_context/3
fills it in.
*/

%!  ctx_new(+Dom, +Options, -Ctx) is det.
%
%   Options (all optional):
%     - horizon(H): how far (time units) projection and waitFor look ahead (1000)
%     - prune(W): projection drops branches of weight below W (1.0e-6)
%     - max_steps(N): transitions per projected trace (100000)
%     - search_step(D): sample spacing of the numeric earliest-time search (0.25)
%     - evaluator(E): `progression` (default) or `regression`
%     - agent(A): the agent this interpreter acts for (default none: all actions are own)
%     - sink(S): the trace sink (icp_trace; default none)
%     - seed(N): seed of the generator that picks prob branches on-line (42)
%     - mode(M): online or offline (online)
%     - history(Bool): keep the history log under progression (true);
%       `false` keeps memory constant in long runs (regression always keeps it)
%     - max_idle(N), idle_timeout(T), max_actions(N): see icp_online
%     - wait_horizon(H): on-line, how far ahead the wake-up time of a blocked
%       program is predicted (default: the horizon); a real environment that
%       reports every cycle needs little
%     - max_silent(N): at most N procedure expansions and tests in a row
%       without an action or a passage of time (300000); more is an error
%       naming the procedure being expanded (a program that would hang)
%     - proj_memory(MB): projection and search stop with an error naming the
%       procedure being expanded when the Prolog stacks use more than MB
%       megabytes (512; the default stack limit is 1024)
%     - replan(R): on-line `search/1` keeps the plan it found while the
%       state is the one the plan expects (`on_change`, the default), or
%       searches again at every step (`every_step`: the old behaviour, kept
%       to measure against)
%     - wakeup(W): how the earliest time of a waiting condition is found:
%       `closed_form` (the default: the condition is compiled once and
%       checked only at the times where one of its comparisons can change,
%       from exact roots and, for per-cycle decay, logarithms) or `scan`
%       (every cycle boundary in turn: the old search, kept to measure and
%       test against); both give the same times (interpreter/tests/wakeup.plt)
%     - projector(Closure): called as `call(Closure, Ctx, State, C, P, Prob)`
%       to evaluate `pproj(C, P)` (default none: such an expression raises
%       an existence error)

ctx_new(Dom, Options, icx(Dom, Mode, Opts, run(Sink, cache([]), rng(Seed), budget(0, none)))) :-
    option(mode(Mode), Options, online),
    option(sink(Sink), Options, none),
    option(seed(Seed0), Options, 42),
    must_be(integer, Seed0),
    Seed is Seed0 /\ 0xFFFFFFFFFFFFFFFF,
    option(horizon(H), Options, 1000),
    option(prune(W), Options, 1.0e-6),
    option(max_steps(MS), Options, 100000),
    option(search_step(SS), Options, 0.25),
    option(evaluator(Ev), Options, progression),
    must_be(oneof([progression, regression]), Ev),
    option(agent(Ag), Options, none),
    option(max_idle(MI), Options, 30),
    option(idle_timeout(IT), Options, 1.0),
    option(max_actions(MA), Options, 1000000),
    option(history(Hist), Options, true),
    option(wait_horizon(WH), Options, none),
    option(projector(Pj), Options, none),
    option(max_silent(MSil), Options, 300000),
    option(proj_memory(PM), Options, 512),
    option(replan(RP), Options, on_change),
    must_be(oneof([on_change, every_step]), RP),
    option(wakeup(WK), Options, closed_form),
    must_be(oneof([closed_form, scan]), WK),
    must_be(boolean, Hist),
    must_be(positive_integer, MSil),
    must_be(positive_integer, PM),
    Opts = _{horizon:H, prune:W, max_steps:MS, search_step:SS,
             evaluator:Ev, agent:Ag, max_idle:MI, idle_timeout:IT,
             max_actions:MA, deadline:none, history:Hist, wait_horizon:WH,
             projector:Pj, max_silent:MSil, proj_memory:PM, replan:RP,
             wakeup:WK}.

%!  ctx_dom(+Ctx, -Dom) is det.
ctx_dom(icx(Dom, _, _, _), Dom).
%!  ctx_mode(+Ctx, -Mode) is det.
ctx_mode(icx(_, Mode, _, _), Mode).
%!  ctx_with_mode(+Ctx0, +Mode, -Ctx) is det.
ctx_with_mode(icx(D, _, O, R), Mode, icx(D, Mode, O, R)).
%!  ctx_opt(+Ctx, +Key, -Value) is det.
ctx_opt(icx(_, _, O, _), K, V) :- get_dict(K, O, V).
%!  ctx_with_option(+Ctx0, +Key, +Value, -Ctx) is det.
%
%   Ctx0 with one option changed (the run record stays shared).
ctx_with_option(icx(D, M, O0, R), K, V, icx(D, M, O, R)) :- put_dict(K, O0, V, O).
%!  ctx_sink(+Ctx, -Sink) is det.
ctx_sink(icx(_, _, _, run(S, _, _, _)), S).

%!  ctx_cache_lookup(+Ctx, +Key, -Value) is semidet.
%
%   A projection result stored under a variant of Key in this decision step.
ctx_cache_lookup(icx(_, _, _, run(_, cache(L), _, _)), Key, V) :-
    member(K-V0, L), K =@= Key, !, V = V0.

%!  ctx_cache_store(+Ctx, +Key, +Value) is det.
ctx_cache_store(icx(_, _, _, run(_, C, _, _)), Key, V) :-
    C = cache(L),
    nb_setarg(1, C, [Key-V|L]).

%!  ctx_cache_reset(+Ctx) is det.
%
%   Start a new decision step: forget the cached projections.
ctx_cache_reset(icx(_, _, _, run(_, C, _, _))) :-
    nb_setarg(1, C, []).

%!  ctx_random(+Ctx, -X) is det.
%
%   The next number in [0,1) of the run's own generator: SplitMix64 (a
%   Weyl sequence started at the seed, each output mixed by two
%   multiply-xorshift rounds). The mixing is what makes the first draw of
%   nearby seeds (1, 2, ..., 42) independent; a plain multiplicative
%   generator started at the seed gives seed * 2.2e-5 first. The state is
%   the run's own (no global random state), so a seed reproduces a run.
ctx_random(icx(_, _, _, run(_, _, R, _)), X) :-
    R = rng(S0),
    S is (S0 + 0x9E3779B97F4A7C15) /\ 0xFFFFFFFFFFFFFFFF,
    nb_setarg(1, R, S),
    splitmix_mix(S, Z),
    X is (Z >> 11) / 9007199254740992.0.

splitmix_mix(S, Z) :-
    Z1 is ((S xor (S >> 30)) * 0xBF58476D1CE4E5B9) /\ 0xFFFFFFFFFFFFFFFF,
    Z2 is ((Z1 xor (Z1 >> 27)) * 0x94D049BB133111EB) /\ 0xFFFFFFFFFFFFFFFF,
    Z is Z2 xor (Z2 >> 31).

%!  ctx_with_deadline(+Ctx0, +T, -Ctx) is det.
%
%   Ctx0 with an absolute time limit: a projection started at `now` does
%   not look past `now + horizon`, however many waits it contains.
ctx_with_deadline(icx(D, M, O0, R), T, icx(D, M, O, R)) :-
    put_dict(deadline, O0, T, O).

%!  ctx_deadline(+Ctx, -T) is det.
%
%   The absolute time limit, or `none`.
ctx_deadline(icx(_, _, O, _), T) :- get_dict(deadline, O, T).

%!  ctx_projector(+Ctx, -Closure) is det.
%
%   The closure that evaluates `pproj(C, P)`; raises
%   `existence_error(icp_projector, pproj/2)` when the context has none.
ctx_projector(icx(_, _, O, _), P) :-
    get_dict(projector, O, P0),
    (   P0 == none -> existence_error(icp_projector, pproj/2) ; P = P0 ).

%!  ctx_silent_step(+Ctx, +Proc) is det.
%
%   Count one transition without an action or a passage of time (a
%   procedure expansion or a test); Proc is the procedure call being
%   expanded, or `none`. More than the option `max_silent` in a row raise
%   `icp_budget(silent_steps, Max, N/A)`, N/A the procedure expanded last:
%   a program that would recurse or loop forever without acting ends with
%   an error instead of hanging.
ctx_silent_step(icx(_, _, O, run(_, _, _, B)), Proc) :-
    B = budget(N0, _),
    N is N0 + 1,
    nb_setarg(1, B, N),
    (   Proc == none -> true
    ;   functor(Proc, Name, Ar),
        (   arg(2, B, Name/Ar) -> true      % the same procedure: no copy
        ;   nb_setarg(2, B, Name/Ar)
        )
    ),
    (   N > O.max_silent
    ->  arg(2, B, Last),
        nb_setarg(1, B, 0),
        throw(error(icp_budget(silent_steps, O.max_silent, Last), _))
    ;   true
    ).

%!  ctx_silent_reset(+Ctx) is det.
%
%   An action was taken or time passed: the silent count starts again.
ctx_silent_reset(icx(_, _, _, run(_, _, _, B))) :-
    (   arg(1, B, 0) -> true ; nb_setarg(1, B, 0) ).

%!  ctx_memory_check(+Ctx) is det.
%
%   Raise `icp_budget(memory, MB, N/A)` when the Prolog stacks use more
%   than the option `proj_memory` (megabytes): a projection that forks or
%   grows without bound ends with an error naming the procedure expanded
%   last, before the process runs out of memory.
ctx_memory_check(icx(_, _, O, run(_, _, _, B))) :-
    stacks_used(Used),
    Max is O.proj_memory * 1048576,
    (   Used > Max,
        garbage_collect,            % what is used, not garbage not yet collected
        stacks_used(Used1),
        Used1 > Max
    ->  arg(2, B, Last),
        throw(error(icp_budget(memory, O.proj_memory, Last), _))
    ;   true
    ).

%   In use, not allocated: the stacks of an earlier deep recursion stay
%   allocated.
stacks_used(U) :-
    statistics(globalused, G),
    statistics(localused, L),
    statistics(trailused, T),
    U is G + L + T.

%!  ctx_current_proc(+Ctx, -PI) is det.
%
%   The procedure (Name/Arity) expanded last in this run, or `none`.
ctx_current_proc(icx(_, _, _, run(_, _, _, budget(_, P))), P).

:- multifile prolog:message//1.

prolog:message(error(icp_budget(silent_steps, Max, Proc), _)) -->
    [ 'ICPGolog: more than ~D transitions without an action or a passage of time (option max_silent) while expanding procedure ~q: the program would not end'-[Max, Proc] ].
prolog:message(error(icp_budget(memory, MB, Proc), _)) -->
    [ 'ICPGolog: projection used more than ~d MB (option proj_memory) while expanding procedure ~q'-[MB, Proc] ].
