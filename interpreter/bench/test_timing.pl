:- module(test_timing,
          [ time_per_test/5             % +Ctx, +Cond, +State, -Seconds, -Value
          ]).
:- use_module('../prolog/icpgolog', [icp_holds/3]).

/** <module> CPU time of one condition test

Shared by the interpreter's progression benchmark and the projection
benchmarks of domain/bench, so both measure a test the same way.
*/

%!  time_per_test(+Ctx, +Cond, +State, -Seconds, -Value) is det.
%
%   Seconds is the average CPU time of one icp_holds/3 of Cond in State,
%   repeated for at least 0.2 s (at most 100,000 times); Value is `true`
%   or `false`, the test's answer.

time_per_test(Ctx, C, S, T, V) :-
    ( icp_holds(Ctx, C, S) -> V = true ; V = false ),
    statistics(cputime, T0),
    reps(Ctx, C, S, T0, 0, K, T1),
    T is (T1 - T0) / K.

reps(Ctx, C, S, T0, K0, K, T) :-
    ignore(icp_holds(Ctx, C, S)),
    K1 is K0 + 1,
    statistics(cputime, T1),
    (   ( T1 - T0 >= 0.2 ; K1 >= 100000 ) -> K = K1, T = T1
    ;   reps(Ctx, C, S, T0, K1, K, T)
    ).
