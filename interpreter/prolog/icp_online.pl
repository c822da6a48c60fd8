:- module(icp_online,
          [ icp_run/5,           % +Ctx, +Prog, +Env, -Status, -State
            icp_run/6,           % +Ctx, +Prog, +Env, +State0, -Status, -State
            apply_event/5,       % +Ctx, +Event, +State0, -State, -Stop
            own_action/3         % +Ctx, +Action, -Actor
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(icp_syntax).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_state).
:- use_module(icp_progress).
:- use_module(icp_trans).
:- use_module(icp_trace).
:- use_module(icp_env, [env_check_module/1]).
:- use_module(icp_check, [icp_check_program/3, load_errors//1]).

/** <module> On-line execution against an environment (docs/LANGUAGE.md section 7)

IndiGolog-style: every transition found is committed at once (a test is
a step of its own, a failure later is not undone; `search/1` gives
lookahead, and keeps the plan it found while the state is the one the plan
expects: icp_trans). Between two steps every pending event of the environment is
taken in, in arrival order (exogenous actions with their effects, world
updates `set(F, V)`, the clock `time(T)`).

The environment is a value `env(Module, Handle)`; Module exports the
predicates of the environment contract (icp_env, docs/ENVIRONMENT.md:
icp_simenv, the soccer environment over the blackboard, ...).

Several agents: with the option `agent(Me)`, an action whose actor (the
domain's `actor(A, Agent)`, else the first argument of A when the domain
declares it a `player/1`) is another agent, or `none` (bookkeeping: the
domain's `actor(A, none)`), is not sent: its expected
effects are applied and, if the domain declares `ends_when(A, C)`, the
program waits until C holds. Own actions are sent with env_execute/3; a
sensing action's returned value becomes the value of its fluent.

When the program is blocked, the interpreter computes from its models the
earliest time a waited-for condition would hold and asks the environment
to wait that long (otherwise the option `idle_timeout`); after `max_idle`
consecutive empty waits it stops with status `blocked`.

Status: `done` (the program is final), `blocked`, `failed(A, Reason)`,
`lost(Reason)`, `over(Reason)` (the environment ended the run, e.g. the
game is over), `limit(N)` (option `max_actions`), or `error(E)` for a
run-time error (printed with print_message/2; the returned state is the
one in which the failing step was tried).
*/

%!  icp_run(+Ctx, +P, +Env, -Status, -State) is det.
%!  icp_run(+Ctx, +P, +Env, +State0, -Status, -State) is det.
%
%   Run P on-line from the initial state (with the environment's clock) or
%   from State0. P is checked first like a procedure body (an undeclared
%   action or procedure gives `error(icp_program_invalid(P, Errors))`).
icp_run(Ctx, P, Env, Status, S) :-
    state_initial(Ctx, S0),
    Env = env(M, H),
    M:env_time(H, T0),
    state_at(S0, T0, S1),
    icp_run(Ctx, P, Env, S1, Status, S).

icp_run(Ctx, P, Env, S0, Status, S) :-
    must_be(compound, Env),
    Env = env(M, _),
    env_check_module(M),
    ctx_dom(Ctx, Dom),
    icp_check_program(Dom, P, Errors),
    (   Errors == []
    ->  loop(Ctx, P, Env, S0, 0, 0, false, Status, S)
    ;   E = error(icp_program_invalid(P, Errors), _),
        print_message(error, E),
        Status = error(E), S = S0
    ),
    state_now(S, T),
    ctx_sink(Ctx, Sink),
    trace_event(Sink, T, end(Status)).

loop(Ctx, P, Env, S0, NA, Idle, Waiting, Status, S) :-
    Env = env(M, H),
    M:env_wait(H, 0, Events),
    apply_events(Events, Ctx, S0, S1, Stop),
    ctx_cache_reset(Ctx),
    catch(iteration(Ctx, P, Env, S1, Stop, NA, Idle, Waiting, Next), E,
          ( run_error(Ctx, P, E, E1),
            print_message(error, E1), Next = stop(error(E), S1) )),
    (   Next = next(P1, S2, NA1, Idle1, Waiting1)
    ->  loop(Ctx, P1, Env, S2, NA1, Idle1, Waiting1, Status, S)
    ;   Next = stop(Status, S)
    ).

%   One iteration: stop(Status, State) or next(P, State, NA, Idle, Waiting).
%   A run-time error ends the run with the state the iteration started in.
iteration(Ctx, P, Env, S1, Stop, NA, Idle, Waiting, Next) :-
    ctx_opt(Ctx, max_actions, MaxA),
    (   Stop \== none
    ->  Next = stop(Stop, S1)
    ;   NA >= MaxA
    ->  Next = stop(limit(NA), S1)
    ;   final(Ctx, P, S1)
    ->  Next = stop(done, S1)
    ;   once(trans(Ctx, P, S1, P1, S2, Step))
    ->  step(Step, Ctx, Env, S1, S2, S3, NA, NA1, Stop2),
        (   Stop2 \== none
        ->  Next = stop(Stop2, S3)
        ;   Next = next(P1, S3, NA1, 0, false)
        )
    ;   blocked(Ctx, P, Env, S1, NA, Idle, Waiting, Next)
    ).

blocked(Ctx, P, Env, S1, NA, Idle, Waiting, Next) :-
    Env = env(M, H),
    state_now(S1, Now),
    ctx_with_mode(Ctx, online_silent, Quiet),
    (   Waiting == false
    ->  wait_conditions(Quiet, P, S1, Conds),
        ctx_sink(Ctx, Sink),
        trace_event(Sink, Now, wait(Conds))
    ;   true
    ),
    ctx_with_mode(Ctx, offline, Off0),
    ctx_opt(Ctx, wait_horizon, WH),
    (   WH == none -> Off = Off0
    ;   Deadline is Now + WH, ctx_with_deadline(Off0, Deadline, Off)
    ),
    (   catch(advance(Off, P, S1, _, T), E, unless_unhandled(E))
    ->  Timeout is T - Now
    ;   ctx_opt(Ctx, idle_timeout, Timeout)
    ),
    M:env_wait(H, Timeout, Events),
    ctx_silent_reset(Ctx),          % the world's time passed while waiting
    (   Events == []
    ->  Idle1 is Idle + 1,
        ctx_opt(Ctx, max_idle, MaxIdle),
        (   Idle1 >= MaxIdle
        ->  Next = stop(blocked, S1)
        ;   Next = next(P, S1, NA, Idle1, true)
        )
    ;   apply_events(Events, Ctx, S1, S2, Stop),
        (   Stop \== none
        ->  Next = stop(Stop, S2)
        ;   Next = next(P, S2, NA, 0, true)
        )
    ).

step(act(A), Ctx, Env, _S1, S2, S3, NA, NA1, Stop) :- !,
    NA1 is NA + 1,
    own_action(Ctx, A, Actor),
    ctx_opt(Ctx, agent, Me),
    (   \+ is_exog(Ctx, A),
        \+ bookkeeping(Ctx, A),
        ( Me == none ; Actor == Me )
    ->  Own = true ; Own = false
    ),
    state_now(S2, T),
    ctx_sink(Ctx, Sink),
    trace_event(Sink, T, send(A, Actor, Own)),
    (   Own == true
    ->  Env = env(M, H),
        M:env_execute(H, A, Result),
        result(Result, Ctx, A, S2, S3, Stop)
    ;   S3 = S2, Stop = none
    ).
step(print(Text), Ctx, _, _, S2, S2, NA, NA, none) :- !,
    state_now(S2, T),
    ctx_sink(Ctx, Sink),
    trace_event(Sink, T, print(Text)).
step(prob(Pr, Sel), Ctx, _, _, S2, S2, NA, NA, none) :- !,
    ctx_random(Ctx, X),
    ( X < Pr -> Sel = left ; Sel = right ).
step(test(_), _, _, _, S2, S2, NA, NA, none) :- !.
step(St, _, _, _, _, _, _, _, _) :- domain_error(icp_step, St).

%   A prediction that raises (a fluent without a value at a future time,
%   ...) gives no wake-up time; a construct that the time advance forgot
%   is an error of the interpreter and is not hidden.
unless_unhandled(E) :-
    (   E = error(icp_unhandled_construct(_, _), _) -> throw(E) ; fail ).

%   actor(A, none): nobody's action (the agent's own bookkeeping): its
%   effects are applied, it is never sent.
bookkeeping(Ctx, A) :-
    ctx_dom(Ctx, Dom),
    catch(Dom:actor(A, Ag), _, fail), !,
    Ag == none.

is_exog(Ctx, A) :-
    ctx_dom(Ctx, Dom),
    dom_kind(Dom, A, action(exog)).

result(ok, _, _, S, S, none) :- !.
result(sensed(V), Ctx, A, S0, S, none) :- !,
    ctx_dom(Ctx, Dom),
    (   Dom:senses(A, F)
    ->  (   dom_fluent_kind(Dom, F, cont), \+ model_term(V)
        ->  Raw = constant(V) ; Raw = V
        ),
        state_set(Ctx, S0, F, Raw, S),
        state_now(S, T),
        ctx_sink(Ctx, Sink),
        trace_event(Sink, T, sense(A, V))
    ;   S = S0
    ).
result(failed(R), _, A, S, S, failed(A, R)) :- !.
result(R, _, A, S, S, failed(A, bad_result(R))).

%!  own_action(+Ctx, +A, -Actor) is det.
%
%   The actor of A: actor/2 of the domain, else the first argument when
%   it is a player/1, else the agent itself (option agent, or none).
own_action(Ctx, A, Actor) :-
    ctx_dom(Ctx, Dom),
    ctx_opt(Ctx, agent, Me),
    (   catch(Dom:actor(A, Ag), _, fail)
    ->  Actor = Ag
    ;   compound(A), arg(1, A, X), catch(Dom:player(X), _, fail)
    ->  Actor = X
    ;   Actor = Me
    ).

apply_events([], _, S, S, none).
apply_events([E|Es], Ctx, S0, S, Stop) :-
    apply_event(Ctx, E, S0, S1, Stop0),
    (   Stop0 \== none
    ->  S = S1, Stop = Stop0
    ;   apply_events(Es, Ctx, S1, S, Stop)
    ).

%!  apply_event(+Ctx, +E, +S0, -S, -Stop) is det.
%
%   Take in one event of the environment. Stop is `none`, `lost(Reason)`
%   or `over(Reason)`. An event naming an undeclared action or fluent is
%   reported as a warning and ignored.
apply_event(Ctx, E, S0, S, Stop) :-
    catch(apply_event_(Ctx, E, S0, S, Stop), Err,
          ( print_message(warning, error(icp_bad_event(E, Err), _)),
            S = S0, Stop = none )).

apply_event_(Ctx, exog(A), S0, S, none) :- !,
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A) -> true
    ;   existence_error(icp_exog_action, A)
    ),
    progress(Ctx, S0, A, S),
    state_now(S, T),
    ctx_sink(Ctx, Sink),
    trace_event(Sink, T, exog(A)).
apply_event_(Ctx, set(F, V), S0, S, none) :- !,
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, F, Kind) -> true
    ;   existence_error(icp_fluent, F)
    ),
    (   Kind == cont, \+ model_term(V) -> Raw = constant(V) ; Raw = V ),
    state_set(Ctx, S0, F, Raw, S).
apply_event_(Ctx, time(T), S0, S, none) :- !,
    state_now(S0, Now),
    (   T > Now -> ctx_silent_reset(Ctx), state_set_now(S0, T, S) ; S = S0 ).
apply_event_(Ctx, done(A), S0, S, none) :- !, optional_exog(Ctx, done(A), S0, S).
apply_event_(Ctx, failed(A, R), S0, S, none) :- !, optional_exog(Ctx, failed(A, R), S0, S).
apply_event_(_, lost(R), S, S, lost(R)) :- !.
apply_event_(_, over(R), S, S, over(R)) :- !.
apply_event_(_, E, _, _, _) :- domain_error(icp_environment_event, E).

%   done/1 and failed/2 are applied as exogenous actions when the domain
%   declares them so; otherwise they are only noted.
optional_exog(Ctx, A, S0, S) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A) -> progress(Ctx, S0, A, S) ; S = S0 ).

:- multifile prolog:message//1.
prolog:message(error(icp_program_invalid(P, Errors), _)) -->
    { length(Errors, N) },
    [ 'ICPGolog program ~q rejected: ~d error(s)'-[P, N] ],
    load_errors(Errors).
prolog:message(error(icp_bad_event(E, Err), _)) -->
    [ 'ignored environment event ~q: '-[E] ],
    '$messages':translate_message(Err).
