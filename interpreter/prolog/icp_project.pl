:- module(icp_project,
          [ pproj_value/5,       % +Ctx, +State, +Cond, +Prog, -Prob
            pproj/6,             % +Ctx, +Configs, +Cond, +Prog, -Prob, -Stats
            project_outcomes/5,  % +Ctx, +Configs, +Prog, -Outcomes, -Pruned
            pproj_traces/6,      % +Ctx, +State, +Cond, +Prog, -Prob, -Report
            initial_configs/3    % +Ctx, +State, -Configs
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(solution_sequences)).
:- use_module(library(aggregate)).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_state).
:- use_module(icp_eval).
:- use_module(icp_trans).
:- use_module(icp_trace).

/** <module> Probabilistic projection: pproj(C, P) (docs/LANGUAGE.md section 5)

`pproj(C, P)` simulates P off-line from the current state and returns the
probability that C holds when P ends. The off-line run uses the shared
transition semantics (icp_trans) and lets time pass with advance/5.

- Every `prob(Pr, P1, P2)` forks the run: both continuations are
  followed with weights `W*Pr` and `W*(1-Pr)`. A branch whose weight falls
  below the option `prune` (default 1e-6) is dropped; the dropped mass is
  reported as `pruned`.
- Nondeterminism (`ndet`, `pi`, `conc`, ...) is resolved by backtracking:
  the first alternative, in program order (waiting alternatives in the
  order of their wake-ups, icp_trans:offline_step/6), that completes is
  taken, where
  an alternative that reaches a `prob` fork completes if at least one
  trace below the fork does (at most 64 alternatives are tried per fork
  point; if none completes, the first one is kept and its traces fail).
- A trace that blocks for good, runs past the horizon (option `horizon`,
  counted from the start of the projection) or exceeds `max_steps`
  transitions does not satisfy C. A blocked trace that would wake up
  after the deadline (looking up to ten horizons from the start) has
  status `horizon` (cut off by the horizon), otherwise `blocked`.
- The starting point is a weighted set of initial configurations: the
  current state, or the configurations given by the domain's
  `proj_config(Weight, Updates)` (Updates a list of `Fluent = Expr`,
  evaluated in the current state); weights are normalised.
- On-line (not inside another projection or a `search`), identical
  projections in one decision step are answered from the step's cache,
  and every projection is reported to the trace (`project` event) with the
  number of initial configurations and of traces. If the domain declares
  `path_object(Object, Fluent)`, the paths of those fluents along the most
  probable successful trace are reported as `path` events.
*/

%!  pproj_value(+Ctx, +S, +C, +P, -Prob) is det.
%
%   The value of the expression pproj(C, P) in S: the projector of the
%   contexts that icpgolog's icp_context/3 makes (ctx_projector/2), which
%   is how icp_eval evaluates `pproj` without importing this module.
pproj_value(Ctx, S, C, P, Prob) :-
    ctx_mode(Ctx, Mode),
    state_now(S, Now),
    state_length(S, Len),
    Key = key(C, P, Now, Len),
    (   online_mode(Mode), ctx_cache_lookup(Ctx, Key, r(Prob, Stats, Best, Rep))
    ->  (   Mode == online_silent
        ->  true
        ;   Rep = rep(false)
        ->  nb_setarg(1, Rep, true),
            report(Ctx, Now, C, P, Prob, Stats, false),
            report_paths(Ctx, Best, Now)
        ;   report(Ctx, Now, C, P, Prob, Stats, true)
        )
    ;   initial_configs(Ctx, S, Configs),
        ctx_with_mode(Ctx, offline, Off),
        pproj_(Off, Configs, C, P, Prob, Stats, Best0),
        (   online_mode(Mode)
        ->  path_summary(Ctx, Best0, Best),
            (   Mode == online
            ->  ctx_cache_store(Ctx, Key, r(Prob, Stats, Best, rep(true))),
                report(Ctx, Now, C, P, Prob, Stats, false),
                report_paths(Ctx, Best, Now)
            ;   ctx_cache_store(Ctx, Key, r(Prob, Stats, Best, rep(false)))
            )
        ;   true
        )
    ).

online_mode(online).
online_mode(online_silent).

report(Ctx, Now, C, P, Prob, stats(NC, NT, Pruned), Cached) :-
    ctx_sink(Ctx, Sink),
    trace_event(Sink, Now, project(C, P, Prob, Cached, NC, NT, Pruned)).

%!  pproj(+Ctx, +Configs, +C, +P, -Prob, -Stats) is det.
%
%   Projection from explicit weighted configurations `W-State`. Stats is
%   `stats(Configs, Traces, PrunedMass)`.
pproj(Ctx0, Configs, C, P, Prob, Stats) :-
    ctx_with_mode(Ctx0, offline, Ctx),
    pproj_(Ctx, Configs, C, P, Prob, Stats, _).

%!  pproj_traces(+Ctx, +S, +C, +P, -Prob, -Report) is det.
%
%   The projection pproj(C, P) from S with every trace: Report is
%   `report(stats(Configs, Traces, Pruned), Cut, Traces)` where Cut is the
%   number of traces cut off by the horizon and every trace is
%   `trace(Status, Weight, Holds, Actions, Paths)`: Status `final`,
%   `blocked`, `horizon` or `limit`; Holds whether C holds at its end
%   (`false` unless final); Actions a list of `Time-Action` (`none` when
%   the state keeps no history); Paths a list of `Object-Points` of the
%   domain's path_object/2 declarations.
pproj_traces(Ctx0, S, C, P, Prob, report(Stats, Cut, Traces)) :-
    initial_configs(Ctx0, S, Configs),
    ctx_with_mode(Ctx0, offline, Ctx1),
    ctx_with_option(Ctx1, classify_stuck, true, Ctx),
    with_horizon(Ctx, S, CtxD),
    project_outcomes(CtxD, Configs, P, Outs, Pruned),
    length(Configs, NC),
    length(Outs, NT),
    Stats = stats(NC, NT, Pruned),
    satisfied(Outs, CtxD, C, Sat),
    sum_weights(Sat, Prob),
    aggregate_all(count, member(out(horizon, _, _, _), Outs), Cut),
    maplist(trace_report(CtxD, C, S), Outs, Traces).

trace_report(Ctx, C, S0, Out, trace(St, W, Holds, Acts, Paths)) :-
    Out = out(St, W, SF, _),
    (   St == final, once(holds(Ctx, C, SF)) -> Holds = true ; Holds = false ),
    trace_actions(S0, SF, Acts),
    path_summary(Ctx, Out, Paths).

trace_actions(S0, SF, Acts) :-
    state_history(S0, H0),
    state_history(SF, HF),
    state_length(S0, N0),
    state_length(SF, NF),
    (   \+ ( HF == [], NF > N0 )
    ->  length(H0, L0), length(HF, LF), K is LF - L0,
        length(New, K), append(New, _, HF),
        reverse(New, Old),
        findall(T-A, member(do(A, T), Old), Acts)
    ;   Acts = none
    ).

pproj_(Ctx0, Configs, C, P, Prob, stats(NC, NT, Pruned), Best) :-
    length(Configs, NC),
    Configs = [_-S0|_],
    with_horizon(Ctx0, S0, Ctx),
    project_outcomes(Ctx, Configs, P, Outs, Pruned),
    length(Outs, NT),
    satisfied(Outs, Ctx, C, Sat),
    sum_weights(Sat, Prob),
    best_trace(Sat, Best).

%   The projection's deadline: the horizon from the state's time on.
with_horizon(Ctx0, S, Ctx) :-
    state_now(S, Now),
    ctx_opt(Ctx0, horizon, H),
    Deadline is Now + H,
    ctx_with_deadline(Ctx0, Deadline, Ctx).

satisfied([], _, _, []).
satisfied([O|Os], Ctx, C, Sat) :-
    (   O = out(final, _, S, _), once(holds(Ctx, C, S))
    ->  Sat = [O|Sat1]
    ;   Sat = Sat1
    ),
    satisfied(Os, Ctx, C, Sat1).

sum_weights(Os, W) :- foldl([out(_, Wi, _, _), A0, A]>>(A is A0 + Wi), Os, 0.0, W).

best_trace([], none).
best_trace([O|Os], Best) :-
    foldl([out(St, W, S, H), B0, B]>>( B0 = out(_, W0, _, _), W > W0 -> B = out(St, W, S, H) ; B = B0 ),
          Os, O, Best).

%!  project_outcomes(+Ctx, +Configs, +P, -Outcomes, -Pruned) is det.
%
%   Every trace of P from the weighted configurations: a list of
%   `out(Status, Weight, FinalState, States)` with Status `final`,
%   `blocked` or `limit`, and the total weight of the pruned branches.
%   States are the states along the trace, newest first.
project_outcomes(Ctx, Configs, P, Outs, Pruned) :-
    ctx_opt(Ctx, prune, Min),
    foldl(config_outcomes(Ctx, P, Min), Configs, []-0.0, Outs0-Pruned),
    reverse(Outs0, Outs).

config_outcomes(Ctx, P, Min, W-S, Acc0, Acc) :-
    proj(Ctx, P, S, W, Min, [S], Acc0, Acc).

proj(Ctx, P, S, W, Min, Path, Outs0-Pr0, Acc) :-
    (   W < Min
    ->  Pr is Pr0 + W, Acc = Outs0-Pr
    ;   ctx_opt(Ctx, max_steps, Max),
        First = first(none),
        (   limit(64, run_to_fork(Ctx, P, S, 0, Max, Path, R)),
            outcome(R, Ctx, W, Min, []-0.0, Sub),
            (   completes(R, Sub)
            ->  true
            ;   keep_first(First, Sub),     % copied only when it is needed
                fail
            )
        ->  true
        ;   arg(1, First, Sub0), Sub0 \== none
        ->  Sub = Sub0
        ;   stuck_outcome(Ctx, P, S, 0, Max, Path, W, Out),
            Sub = [Out]-0.0
        ),
        Sub = Outs1-Pr1,
        append(Outs1, Outs0, Outs),
        Pr is Pr0 + Pr1,
        Acc = Outs-Pr
    ).

%   The outcomes of the first alternative, kept for when none completes
%   (computing them again doubled the work at every level of forks).
keep_first(First, Sub) :-
    (   arg(1, First, none) -> nb_setarg(1, First, Sub) ; true ).

%   A choice completes if the run reaches the end of the program, or a
%   fork below which at least one trace does.
completes(final(_, _), _).
completes(fork(_, _, _, _, _), Outs-_) :- memberchk(out(final, _, _, _), Outs).

outcome(final(S, Path), _, W, _, Outs-Pr, [out(final, W, S, Path)|Outs]-Pr).
outcome(blocked(S, Path), _, W, _, Outs-Pr, [out(blocked, W, S, Path)|Outs]-Pr).
outcome(limit(S, Path), _, W, _, Outs-Pr, [out(limit, W, S, Path)|Outs]-Pr).
outcome(horizon(S, Path), _, W, _, Outs-Pr, [out(horizon, W, S, Path)|Outs]-Pr).
outcome(fork(Pr, Sel, P1, S1, Path), Ctx, W, Min, Acc0, Acc) :-
    copy_term(Sel-P1, left-PL),
    copy_term(Sel-P1, right-PR),
    WL is W * Pr,
    WR is W * (1 - Pr),
    proj(Ctx, PL, S1, WL, Min, Path, Acc0, Acc1),
    proj(Ctx, PR, S1, WR, Min, Path, Acc1, Acc).

run_to_fork(Ctx, P, S, N, Max, Path, R) :-
    ctx_memory_check(Ctx),
    (   N >= Max
    ->  R = limit(S, Path)
    ;   final(Ctx, P, S)
    ->  R = final(S, Path)
    ;   offline_step(Ctx, P, S, P1, S1, St),
        (   St = prob(Pr, Sel)
        ->  R = fork(Pr, Sel, P1, S1, Path)
        ;   N1 is N + 1,
            extend_path(St, S1, Path, Path1),
            run_to_fork(Ctx, P1, S1, N1, Max, Path1, R)
        )
    ).

%   No alternative of P gets anywhere: follow the first one (program
%   order) to where it stops, to report that state and why it stopped: a
%   wake-up after the deadline (up to ten horizons from the start) is a
%   trace cut off by the horizon, no wake-up at all a trace blocked for good.
%   Only a report of the traces (pproj_traces/6) tells the two apart: the
%   search for the wake-up was a quarter of a soccer decision's time, and
%   the probability counts both alike.
stuck_outcome(Ctx, P, S, N, Max, Path, W, Out) :-
    (   N >= Max
    ->  Out = out(limit, W, S, Path)
    ;   once(offline_step(Ctx, P, S, P1, S1, St)), St \= prob(_, _)
    ->  N1 is N + 1,
        extend_path(St, S1, Path, Path1),
        stuck_outcome(Ctx, P1, S1, N1, Max, Path1, W, Out)
    ;   ctx_opt(Ctx, classify_stuck, true),      % only when reporting traces
        cut_by_horizon(Ctx, P, S)
    ->  Out = out(horizon, W, S, Path)
    ;   Out = out(blocked, W, S, Path)
    ).

cut_by_horizon(Ctx, P, S) :-
    ctx_deadline(Ctx, DL),
    number(DL),
    ctx_opt(Ctx, horizon, H),
    state_now(S, Now),
    Beyond is DL - Now + 9 * H,
    ctx_with_deadline(Ctx, none, Ctx0),
    ctx_with_option(Ctx0, horizon, Beyond, Ctx1),
    catch(advance(Ctx1, P, S, _, T), _, fail),
    T >= DL.

extend_path(act(_), S, Path, [S|Path]) :- !.
extend_path(time(_), S, Path, [S|Path]) :- !.
extend_path(test(_), _, Path, Path) :- !.
extend_path(print(_), _, Path, Path) :- !.
extend_path(St, _, _, _) :- domain_error(icp_step, St).

%!  initial_configs(+Ctx, +S, -Configs) is det.
%
%   The weighted initial configurations for a projection from S.
initial_configs(Ctx, S, Configs) :-
    findall(W-Ups,
            catch(escape_call(Ctx, S, proj_config(W, Ups)), E,
                  ( print_message(warning, E), fail )),
            Raw),
    (   Raw == []
    ->  Configs = [1.0-S]
    ;   foldl([W-_, A0, A]>>(A is A0 + W), Raw, 0.0, Total),
        Total > 0,
        maplist(config_state(Ctx, S, Total), Raw, Configs)
    ).

config_state(Ctx, S, Total, W-Ups, Wn-S1) :-
    Wn is W / Total,
    ctx_dom(Ctx, Dom),
    foldl(config_update(Ctx, Dom, S), Ups, S, S1).

config_update(Ctx, Dom, S0, F = E, S1, S2) :-
    (   dom_fluent_kind(Dom, F, cont) -> eval_model(Ctx, S0, E, Raw)
    ;   once(eval_value(Ctx, S0, E, Raw))
    ),
    state_set(Ctx, S1, F, Raw, S2).

% paths of the declared objects along the best trace: a list Obj-Points
path_summary(_, none, []) :- !.
path_summary(Ctx, out(_, _, _, Path0), Paths) :-
    ctx_dom(Ctx, Dom),
    reverse(Path0, Path),
    findall(Obj-Points,
            ( catch(Dom:path_object(Obj, F), _, fail),
              path_points(Ctx, F, Path, Points),
              Points \== [] ),
            Paths).

report_paths(Ctx, Paths, Now) :-
    ctx_sink(Ctx, Sink),
    forall(member(Obj-Points, Paths),
           trace_event(Sink, Now, path(Obj, Points))).

path_points(Ctx, F, States, Points) :-
    findall([T, X, Y], path_point(Ctx, F, States, T, X, Y), Points0),
    dedup_times(Points0, Points).

path_point(Ctx, F, States, T, X, Y) :-
    nextto_or_last(States, S, Next),
    state_now(S, T0),
    (   Next == none -> T1 = T0 ; state_now(Next, T1) ),
    K is min(200, floor(T1 - T0)),
    (   T = T0 ; between(1, K, I), T is T0 + I, T < T1 ),
    catch(state_value_at(Ctx, S, F, T, [X, Y]), _, fail).
path_point(Ctx, F, States, T, X, Y) :-
    last(States, S),
    state_now(S, T),
    catch(state_value_at(Ctx, S, F, T, [X, Y]), _, fail).

nextto_or_last([S, N|_], S, N).
nextto_or_last([_|T], S, N) :- T = [_|_], nextto_or_last(T, S, N).

dedup_times([], []).
dedup_times([P], [P]) :- !.
dedup_times([[T|_], [T|B]|R], Out) :- !, dedup_times([[T|B]|R], Out).
dedup_times([P|R], [P|Out]) :- dedup_times(R, Out).
