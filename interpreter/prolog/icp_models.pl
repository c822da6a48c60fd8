:- module(icp_models,
          [ ll_value/4,          % +Dom, +Model, +Time, -Value
            ll_velocity/4,       % +Dom, +Model, +Time, -Velocity
            ll_kind/3,           % +Dom, +Model, -Kind
            ll_start/2,          % +Model, -T0
            vec_add/3, vec_sub/3, vec_scale/3, vec_dot/3, vec_norm/2
          ]).
:- use_module(library(error)).
:- use_module(library(apply)).

/** <module> Low-level models of continuous fluents

A model term says how a continuous fluent changes with time from the moment
it was set (docs/LANGUAGE.md section 4, docs/ENVIRONMENT.md):

| term | value at time t |
|---|---|
| `constant(V)` | `V` |
| `linear(V0, Rate, T0)` | `V0 + Rate*(t - T0)`, scalar or `[X,Y]` |
| `decay(P0, V0, T0, D)` | after k = floor(t - T0) whole cycles: `P0 + V0 (1 - D^k)/(1 - D)` |

A domain adds models with clauses in its own module:

  - `ll_value(Model, T, Value)`: the value at time T (required);
  - `ll_velocity(Model, T, V)`: the rate of change (optional);
  - `ll_steps(Model, Phase, Period)`: the value changes only at times
    `Phase + k*Period` (optional; makes waitFor exact by checking those times).

ll_kind/3 classifies a model for the earliest-time search of icp_wait:
`static`, `poly` (linear), `steps(Phase, Period)` (decay, or ll_steps/3)
or `numeric` (any other user model).
*/

%!  ll_value(+Dom, +Model, +T, -V) is det.
%
%   The value of Model at time T. Raises existence_error(low_level_model, M)
%   for an unknown model and type errors for malformed arguments.

ll_value(_, constant(V), _, V) :- !.
ll_value(_, linear(V0, R, T0), T, V) :- !,
    must_be(number, T0),
    Dt is T - T0,
    vec_scale(R, Dt, D),
    vec_add(V0, D, V).
ll_value(_, decay(P0, V0, T0, Dd), T, P) :- !,
    decay_k(T0, T, K),
    decay_sum(Dd, K, F),
    vec_scale(V0, F, D),
    vec_add(P0, D, P).
ll_value(Dom, M, T, V) :-
    (   catch(Dom:ll_value(M, T, V0), E, model_error(M, E))
    ->  V = V0
    ;   existence_error(low_level_model, M)
    ).

model_error(M, E) :-
    throw(error(icp_model_failed(M, E), _)).

decay_k(T0, T, K) :-
    must_be(number, T0),
    K0 is floor(T - T0 + 1.0e-9),
    K is max(0, K0).

decay_sum(D, K, F) :-
    must_be(number, D),
    (   abs(1 - D) < 1.0e-12
    ->  F = K
    ;   F is (1 - D**K) / (1 - D)
    ).

%!  ll_velocity(+Dom, +Model, +T, -V) is det.
%
%   The rate of change of Model at T (per time unit); for decay the
%   velocity of the current cycle.

ll_velocity(_, constant(V), _, Z) :- !, zero_like(V, Z).
ll_velocity(_, linear(_, R, _), _, R) :- !.
ll_velocity(_, decay(_, V0, T0, D), T, V) :- !,
    decay_k(T0, T, K),
    F is D**K,
    vec_scale(V0, F, V).
ll_velocity(Dom, M, T, V) :-
    (   catch(Dom:ll_velocity(M, T, V0), _, fail)
    ->  V = V0
    ;   % numeric derivative of a user model
        H = 1.0e-6,
        ll_value(Dom, M, T, A),
        T1 is T + H,
        ll_value(Dom, M, T1, B),
        vec_sub(B, A, D),
        S is 1/H,
        vec_scale(D, S, V)
    ).

zero_like([_,_], [0.0, 0.0]) :- !.
zero_like(_, 0.0).

%!  ll_kind(+Dom, +Model, -Kind) is det.
ll_kind(_, constant(_), static) :- !.
ll_kind(_, linear(_, _, _), poly) :- !.
ll_kind(_, decay(_, _, T0, _), steps(T0, 1)) :- !.
ll_kind(Dom, M, steps(Ph, Per)) :-
    catch(Dom:ll_steps(M, Ph, Per), _, fail), !.
ll_kind(_, _, numeric).

%!  ll_start(+Model, -T0) is semidet.
ll_start(linear(_, _, T0), T0).
ll_start(decay(_, _, T0, _), T0).

%!  vec_add(+A, +B, -C) is det.
%
%   Sum of two numbers or two 2D vectors `[X,Y]`.
vec_add(A, B, C) :- number(A), number(B), !, C is A + B.
vec_add([A1,A2], [B1,B2], [C1,C2]) :- !, C1 is A1 + B1, C2 is A2 + B2.
vec_add(A, B, _) :- throw(error(type_error(compatible_numbers_or_vectors, A+B), _)).

%!  vec_sub(+A, +B, -C) is det.
vec_sub(A, B, C) :- number(A), number(B), !, C is A - B.
vec_sub([A1,A2], [B1,B2], [C1,C2]) :- !, C1 is A1 - B1, C2 is A2 - B2.
vec_sub(A, B, _) :- throw(error(type_error(compatible_numbers_or_vectors, A-B), _)).

%!  vec_scale(+V, +S, -W) is det.
%
%   V times the number S (V a number or a vector).
vec_scale(A, S, C) :- number(A), number(S), !, C is A * S.
vec_scale([A1,A2], S, [C1,C2]) :- number(S), !, C1 is A1*S, C2 is A2*S.
vec_scale(A, S, _) :- throw(error(type_error(number_or_vector, A*S), _)).

%!  vec_dot(+A, +B, -D) is det.
vec_dot([A1,A2], [B1,B2], D) :- !, D is A1*B1 + A2*B2.
vec_dot(A, B, D) :- number(A), number(B), !, D is A*B.
vec_dot(A, B, _) :- throw(error(type_error(vector, dot(A,B)), _)).

%!  vec_norm(+V, -N) is det.
vec_norm([X,Y], N) :- !, N is sqrt(X*X + Y*Y).
vec_norm(X, N) :- number(X), !, N is abs(X).
vec_norm(X, _) :- throw(error(type_error(vector, X), _)).

:- multifile prolog:message//1.
prolog:message(error(icp_model_failed(M, E), _)) -->
    [ 'low-level model ~q cannot be evaluated: '-[M] ],
    '$messages':translate_message(E).
