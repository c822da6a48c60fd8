% abortIf(C, P): a running program given up when C becomes true, at the
% exact time, in projection and on-line; and racing waits of which some
% never hold (the earliest one is found without searching the others to
% the horizon).
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).

:- begin_tests(monitoring).

text("
cont_fluent(pos(a)).
initial_ll(pos(a), linear([0, 0], [1, 0], 0)).
prim_fluent(aborted). initial_val(aborted, false).
prim_fluent(count). initial_val(count, 0).
prim_action(mark(_)). poss(mark(_), true).
prim_action(abort). poss(abort, true).
causes_val(abort, aborted, true, true).
prim_action(tick). poss(tick, true).
causes_val(tick, count, count + 1, true).
").

ctx(Ctx) :- text(T), test_domain(monitoring_dom, T, D), icp_context(D, [horizon(100)], Ctx).

%   A monitor of higher priority gives the plan up at x = 4: the plan's
%   step at x = 3 happens, the one at x = 8 never, and the whole program
%   ends (abortIf is final once its condition holds).
test(abort_cuts_off_at_exact_time) :-
    ctx(Ctx),
    timed_steps(Ctx,
                [ pconc([waitFor(x_of(pos(a)) >= 4), abort],
                        abortIf(aborted = true,
                                [ waitFor(x_of(pos(a)) >= 3), mark(early),
                                  waitFor(x_of(pos(a)) >= 8), mark(late) ])),
                  mark(after) ],
                Steps, End),
    Steps = [T1-mark(early), T2-abort, T3-mark(after)],
    assertion(abs(T1 - 3) < 1.0e-9),
    assertion(abs(T2 - 4) < 1.0e-9),
    assertion(abs(T3 - 4) < 1.0e-9),
    assertion(End = final(_)).

test(not_aborted_runs_to_the_end) :-
    ctx(Ctx),
    timed_steps(Ctx, abortIf(aborted = true, [waitFor(x_of(pos(a)) >= 2), mark(done)]),
                [T-mark(done)], final(_)),
    assertion(abs(T - 2) < 1.0e-9).

test(already_aborted_is_final, [true(A == [])]) :-
    ctx(Ctx),
    offline_acts(Ctx, [abort, abortIf(aborted = true, [tick, mark(never)])], [abort|A]).

test(abort_in_projection, [true(P =:= 0.0)]) :-
    ctx(Ctx),
    icp_initial_state(Ctx, S),
    icp_pproj(Ctx, S, count = 1,
              pconc([waitFor(x_of(pos(a)) >= 1), abort],
                    abortIf(aborted = true, [waitFor(x_of(pos(a)) >= 2), tick])),
              P).

test(abort_checked_at_load) :-
    text(T0),
    string_concat(T0, "proc(bad, abortIf(nosuch > 1, mark(x))).\n", T),
    catch(( test_domain(monitoring_bad, T, _), Err = none ), E, Err = E),
    assertion(Err \== none).

%   Three racing waits, one of which never holds: the earliest of the
%   others wins, exactly.
test(racing_waits_one_never_true) :-
    ctx(Ctx),
    timed_steps(Ctx, conc([ [waitFor(count > 5), mark(never)],
                            [waitFor(x_of(pos(a)) >= 7.5), mark(b)],
                            [waitFor(x_of(pos(a)) >= 2.25), mark(a)] ]),
                Steps, End),
    Steps = [T1-mark(a), T2-mark(b)|_],
    assertion(abs(T1 - 2.25) < 1.0e-9),
    assertion(abs(T2 - 7.5) < 1.0e-9),
    assertion(End = blocked(_)).

:- end_tests(monitoring).
