:- module(icp_env,
          [ env_predicate/1,     % ?Name/Arity
            env_optional_predicate/1, % ?Name/Arity
            env_event/1,         % +Event
            env_result/1,        % +Result
            env_check_module/1   % +Module
          ]).
:- use_module(library(error)).

/** <module> The environment contract: what an environment module implements

The interpreter runs a program on-line against an environment given as a
value `env(Module, Handle)` (icp_online). Module exports these predicates
(docs/ENVIRONMENT.md):

  - env_open(+Options, -Handle): connect or set up. Options is a list; an
    environment ignores the options it does not know, so that a wrapping
    environment can pass its own on.
  - env_close(+Handle): release everything; idempotent.
  - env_time(+Handle, -Now): the world's current time, a number.
  - env_execute(+Handle, +Action, -Result): start the agent's own ground
    primitive action. Result is `ok`, `sensed(Value)` or `failed(Reason)`;
    a durative action's end comes later as an event.
  - env_wait(+Handle, +Timeout, -Events): block at most Timeout (a number
    >= 0 or `inf`) until at least one event is available and return every
    pending event in arrival order; `[]` when nothing happened.

Optional, for environments that can answer them (env_optional_predicate/1):

  - env_accepts(+Handle, +Action, -Result): what env_execute/3 would make
    of Action, without starting it (`ok` or `failed(Reason)`);
  - env_abilities(+Handle, -Abilities): the abilities the body executes.

The events (env_event/1) are `exog(A)`, `set(F, V)`, `time(T)`,
`done(A)`, `failed(A, Reason)` and `lost(Reason)`. What the names inside
them mean is the business of the environment and the domain, not of the
interpreter: the blackboard environment, for one, reports its world as
`set(world, Dict)`, which the soccer environment turns into the soccer
fluents.

Implemented by icp_simenv (scripted, for tests and examples) and
agent_cpp/prolog/blackboard_env.pl (the basic agent's blackboard);
tests/env/env_contract.plt runs one suite against both.
*/

%!  env_predicate(?PI) is nondet.
%
%   The predicates (Name/Arity) every environment module exports.
env_predicate(env_open/2).
env_predicate(env_close/1).
env_predicate(env_time/2).
env_predicate(env_execute/3).
env_predicate(env_wait/3).

%!  env_optional_predicate(?PI) is nondet.
%
%   The predicates an environment module may export; a caller checks with
%   predicate_property/2 before calling one.
env_optional_predicate(env_accepts/3).
env_optional_predicate(env_abilities/2).

%!  env_event(+Event) is semidet.
%
%   Event is one of the contract's event forms.
env_event(E) :- var(E), !, fail.
env_event(exog(A)) :- callable(A).
env_event(set(F, _)) :- callable(F).
env_event(time(T)) :- number(T).
env_event(done(A)) :- callable(A).
env_event(failed(A, _)) :- callable(A).
env_event(lost(_)).

%!  env_result(+Result) is semidet.
%
%   Result is a result env_execute/3 may give.
env_result(R) :- var(R), !, fail.
env_result(ok).
env_result(sensed(_)).
env_result(failed(_)).

%!  env_check_module(+Module) is det.
%
%   Raises existence_error(environment_predicate, Module:Name/Arity) for
%   the first contract predicate Module does not define.
env_check_module(M) :-
    must_be(atom, M),
    forall(env_predicate(N/A),
           (   functor(H, N, A),
               predicate_property(M:H, defined)
           ->  true
           ;   existence_error(environment_predicate, M:N/A)
           )).
