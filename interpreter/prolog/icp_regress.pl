:- module(icp_regress,
          [ regress_raw/4          % +Ctx, +State, +Fluent, -Raw
          ]).
:- use_module(library(assoc)).
:- use_module(icp_eval).

/** <module> Regression: fluent values from the initial state and the history

The evaluator selected with `evaluator(regression)`: a state keeps the
initial database and the history `[do(A,T) | set(F,V,T) | time(T) ...]`
(newest first), and the value of a fluent is found by going back through
the history (Reiter's regression of successor-state axioms built from
`causes_val/4`): the newest action that affects the fluent, with its
condition evaluated (again by regression) in the situation just before
it, gives the value; without one, the initial value. Its cost grows with
the history; it exists so that progression can be measured against it
and checked for agreement (interpreter/tests/regress.plt).
*/

%!  regress_raw(+Ctx, +State, +F, -Raw) is semidet.
regress_raw(Ctx, state(regr, Init, _, H, N), F, Raw) :-
    regress(H, Ctx, Init, N, F, Raw).

regress([], _, Init, _, F, Raw) :-
    get_assoc(F, Init, Raw).
regress([E|H], Ctx, Init, N, F, Raw) :-
    (   E = set(F1, V, _), F1 == F
    ->  Raw = V
    ;   E = do(A, T),
        N1 is N - 1,
        effect_value(Ctx, A, F, state(regr, Init, T, H, N1), Raw0)
    ->  Raw = Raw0
    ;   E = do(_, _)
    ->  N1 is N - 1,
        regress(H, Ctx, Init, N1, F, Raw)
    ;   regress(H, Ctx, Init, N, F, Raw)
    ).
