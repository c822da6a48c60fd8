:- module(icpgolog,
          [ icp_load_domain/2,       % +File, -Dom
            icp_load_domain/3,       % +File, -Dom, +Options
            icp_load_domain_string/3,% +Text, -Dom, +Options
            icp_context/3,           % +Dom, +Options, -Ctx
            icp_initial_state/2,     % +Ctx, -State
            icp_holds/3,             % +Ctx, +Cond, +State
            icp_eval/4,              % +Ctx, +State, +Expr, -Value
            icp_progress/4,          % +Ctx, +State0, +Action, -State
            icp_set_fluent/5,        % +Ctx, +State0, +Fluent, +Value, -State
            icp_pproj/5,             % +Ctx, +State, +Cond, +Prog, -Prob
            icp_pproj_stats/6,       % +Ctx, +State, +Cond, +Prog, -Prob, -Stats
            icp_pproj_traces/6,      % +Ctx, +State, +Cond, +Prog, -Prob, -Report
            icp_run/5,               % +Ctx, +Prog, +Env, -Status, -State
            icp_run/6,               % +Ctx, +Prog, +Env, +State0, -Status, -State
            icp_offline/4,           % +Ctx, +Prog, +State, -Run
            icp_run_error/4,         % +Ctx, +Prog, +Error0, -Error
            icp_run_sim/4,           % +Dom, +Prog, +Options, -Result
            trace_sink/2,            % +Options, -Sink
            trace_event/3,           % +Sink, +Time, +Event
            trace_close/1            % +Sink
          ]).
:- use_module(icp_syntax, [model_term/1]).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_load).
:- use_module(icp_state).
:- use_module(icp_eval).
:- use_module(icp_progress).
:- use_module(icp_trans).
:- use_module(icp_project).
:- use_module(icp_trace).
:- use_module(icp_online).
:- use_module(icp_simenv, []).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(solution_sequences)).

/** <module> ICPGolog: the interpreter's public interface

Load this module to use the interpreter from Prolog:

    ?- icp_load_domain('domain/examples/elevator.pl', Dom),
       icp_run_sim(Dom, control, [human(user_output)], R).

The top of the interpreter's module layers (docs/ARCHITECTURE.md
section 4): it imports the layers below and re-exports what users need;
only the command line (icp_cli) sits above it.

@see docs/INTERPRETER.md for the user's guide, docs/LANGUAGE.md for the
     language.
*/

%!  icp_context(+Dom, +Options, -Ctx) is det.
%
%   The run context for the domain Dom (the options of ctx_new/3 in
%   icp_ctx: horizon, prune, evaluator, agent, sink, seed, ...), with
%   projection as the evaluator of `pproj(C, P)` expressions.
icp_context(Dom, Options, Ctx) :-
    append(Options, [projector(icp_project:pproj_value)], Options1),
    ctx_new(Dom, Options1, Ctx).

%!  icp_initial_state(+Ctx, -S) is det.
icp_initial_state(Ctx, S) :- state_initial(Ctx, S).

%!  icp_holds(+Ctx, +C, +S) is semidet.
icp_holds(Ctx, C, S) :- once(holds(Ctx, C, S)).

%!  icp_eval(+Ctx, +S, +E, -V) is det.
icp_eval(Ctx, S, E, V) :- once(eval_value(Ctx, S, E, V)).

%!  icp_progress(+Ctx, +S0, +A, -S) is det.
%
%   The state after the ground action A (progression or regression, as
%   the state was made).
icp_progress(Ctx, S0, A, S) :- progress(Ctx, S0, A, S).

%!  icp_set_fluent(+Ctx, +S0, +F, +V, -S) is det.
%
%   Set fluent F to the value V, as a world update does (for a continuous
%   fluent, V is a model term; a plain value becomes `constant(V)`).
icp_set_fluent(Ctx, S0, F, V, S) :-
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, F, Kind) -> true
    ;   existence_error(icp_fluent, F)
    ),
    (   Kind == cont, \+ model_term(V) -> Raw = constant(V) ; Raw = V ),
    state_set(Ctx, S0, F, Raw, S).

%!  icp_pproj(+Ctx, +S, +C, +P, -Prob) is det.
icp_pproj(Ctx, S, C, P, Prob) :- pproj_value(Ctx, S, C, P, Prob).

%!  icp_pproj_stats(+Ctx, +S, +C, +P, -Prob, -Stats) is det.
%
%   Stats is `stats(Configs, Traces, Pruned)`.
icp_pproj_stats(Ctx, S, C, P, Prob, Stats) :-
    initial_configs(Ctx, S, Configs),
    pproj(Ctx, Configs, C, P, Prob, Stats).

%!  icp_pproj_traces(+Ctx, +S, +C, +P, -Prob, -Report) is det.
%
%   The projection with its traces: Report is `report(Stats, Cut,
%   Traces)`, Cut the number of traces cut off by the horizon, each trace
%   `trace(Status, Weight, Holds, Actions, Paths)` (icp_project's
%   pproj_traces/6).
icp_pproj_traces(Ctx, S, C, P, Prob, Report) :- pproj_traces(Ctx, S, C, P, Prob, Report).

%!  icp_run_error(+Ctx, +P, +E0, -E) is det.
%
%   The run-time error E0 raised while running or projecting P, as an
%   error naming the procedure and the construct (icp_trans:run_error/4).
icp_run_error(Ctx, P, E0, E) :- run_error(Ctx, P, E0, E).

%!  icp_offline(+Ctx, +P, +S, -Run) is nondet.
%
%   An off-line execution of P from S to a final configuration (time
%   passes with waitFor; prob branches are alternatives here); each
%   distinct execution (sequence of steps) is returned once. Run is
%   `run(Steps, FinalState)`, Steps the list of `act(A)`/`time(T)`/...
%   labels in order.
icp_offline(Ctx0, P, S, run(Steps, SF)) :-
    ctx_with_mode(Ctx0, offline, Ctx),
    ctx_opt(Ctx, max_steps, Max),
    distinct(Steps, offline(Ctx, P, S, 0, Max, Steps, SF)).

offline(Ctx, P, S, N, Max, Steps, SF) :-
    N < Max,
    (   final(Ctx, P, S), Steps = [], SF = S
    ;   offline_step(Ctx, P, S, P1, S1, St),
        (   St = prob(_, Sel) -> ( Sel = left ; Sel = right ) ; true ),
        N1 is N + 1,
        (   St = test(_) -> Steps = Steps1 ; Steps = [St|Steps1] ),
        offline(Ctx, P1, S1, N1, Max, Steps1, SF)
    ).

%!  icp_run_sim(+Dom, +P, +Options, -Result) is det.
%
%   Run P on-line against the simulated environment. Options: those of
%   icp_context/3, `script(Terms)` for the simulated world, `human(Stream)`
%   and `json(Stream)` for the trace. Result is
%   `result(Status, State, Executed)`, Executed the actions sent.
icp_run_sim(Dom, P, Options, result(Status, S, Executed)) :-
    option(agent(Ag), Options, none),
    trace_sink([agent(Ag)|Options], Sink),
    icp_context(Dom, [sink(Sink)|Options], Ctx),
    option(script(Script), Options, []),
    icp_simenv:env_open([script(Script)], H),
    icp_run(Ctx, P, env(icp_simenv, H), Status, S),
    icp_simenv:sim_executed(H, Executed),
    trace_close(Sink).
