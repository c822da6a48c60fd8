:- module(icp_ctx,
          [ ctx_new/3,          % +Dom, +Options, -Ctx
            ctx_dom/2,          % +Ctx, -Dom
            ctx_mode/2,         % +Ctx, -online|offline
            ctx_with_mode/3,    % +Ctx0, +Mode, -Ctx
            ctx_opt/3,          % +Ctx, +Key, -Value
            ctx_sink/2,         % +Ctx, -Sink
            ctx_cache_lookup/3, % +Ctx, +Key, -Value
            ctx_cache_store/3,  % +Ctx, +Key, +Value
            ctx_cache_reset/1,  % +Ctx
            ctx_random/2,       % +Ctx, -Float
            ctx_with_deadline/3,% +Ctx0, +Time, -Ctx
            ctx_deadline/2,     % +Ctx, -Time
            ctx_projector/2     % +Ctx, -Closure
          ]).
:- use_module(library(option)).
:- use_module(library(error)).

/** <module> The run context: domain, mode, options, trace sink, cache

A context is a value `icx(Dom, Mode, Opts, Run)` passed to every predicate
of the interpreter; nothing is kept in global state. `Opts` is a dict of
options (see icp_context/3). `Run` is a small mutable record owned by one
run (the per-decision-step projection cache and the generator used to pick
`prob` branches on-line); it is changed with nb_setarg/3 and never shared
between runs.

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
%     - projector(Closure): called as `call(Closure, Ctx, State, C, P, Prob)`
%       to evaluate `pproj(C, P)` (default none: such an expression raises
%       an existence error)

ctx_new(Dom, Options, icx(Dom, Mode, Opts, run(Sink, cache([]), rng(Seed)))) :-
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
    must_be(boolean, Hist),
    Opts = _{horizon:H, prune:W, max_steps:MS, search_step:SS,
             evaluator:Ev, agent:Ag, max_idle:MI, idle_timeout:IT,
             max_actions:MA, deadline:none, history:Hist, wait_horizon:WH,
             projector:Pj}.

%!  ctx_dom(+Ctx, -Dom) is det.
ctx_dom(icx(Dom, _, _, _), Dom).
%!  ctx_mode(+Ctx, -Mode) is det.
ctx_mode(icx(_, Mode, _, _), Mode).
%!  ctx_with_mode(+Ctx0, +Mode, -Ctx) is det.
ctx_with_mode(icx(D, _, O, R), Mode, icx(D, Mode, O, R)).
%!  ctx_opt(+Ctx, +Key, -Value) is det.
ctx_opt(icx(_, _, O, _), K, V) :- get_dict(K, O, V).
%!  ctx_sink(+Ctx, -Sink) is det.
ctx_sink(icx(_, _, _, run(S, _, _)), S).

%!  ctx_cache_lookup(+Ctx, +Key, -Value) is semidet.
%
%   A projection result stored under a variant of Key in this decision step.
ctx_cache_lookup(icx(_, _, _, run(_, cache(L), _)), Key, V) :-
    member(K-V0, L), K =@= Key, !, V = V0.

%!  ctx_cache_store(+Ctx, +Key, +Value) is det.
ctx_cache_store(icx(_, _, _, run(_, C, _)), Key, V) :-
    C = cache(L),
    nb_setarg(1, C, [Key-V|L]).

%!  ctx_cache_reset(+Ctx) is det.
%
%   Start a new decision step: forget the cached projections.
ctx_cache_reset(icx(_, _, _, run(_, C, _))) :-
    nb_setarg(1, C, []).

%!  ctx_random(+Ctx, -X) is det.
%
%   The next number in [0,1) of the run's own generator: SplitMix64 (a
%   Weyl sequence started at the seed, each output mixed by two
%   multiply-xorshift rounds). The mixing is what makes the first draw of
%   nearby seeds (1, 2, ..., 42) independent; a plain multiplicative
%   generator started at the seed gives seed * 2.2e-5 first. The state is
%   the run's own (no global random state), so a seed reproduces a run.
ctx_random(icx(_, _, _, run(_, _, R)), X) :-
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
