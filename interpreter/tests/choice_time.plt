% Time in nondeterministic choices (docs/LANGUAGE.md section 4): in
% projection and off-line search, each alternative of an ndet or a pi/3,
% and each branch of a conc, may let time pass to its own wake-up, and
% backtracking reaches it; projection, search and on-line search agree.
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- begin_tests(choice_time).

text("
prim_fluent(flag). initial_val(flag, 0).
prim_fluent(got). initial_val(got, none).
prim_fluent(locked). initial_val(locked, false).
prim_action(start). poss(start, true).
prim_action(b). poss(b, true). causes_val(b, got, b, true).
prim_action(c). poss(c, true). causes_val(c, got, c, true).
prim_action(lock). poss(lock, true). causes_val(lock, locked, true, true).
prim_action(mark(_)). poss(mark(_), true). causes_val(mark(X), got, X, true).
% the alternative that wakes first (at 1) fails; the other one (at 2) succeeds
proc(choice, ndet([waitFor(now >= 1), ?(flag = 2)], [waitFor(now >= 2), b])).
proc(choice_pi, pi(x, [1, 2], [waitFor(now >= x), mark(x), ?(got = 2)])).
% the branch that wakes first locks what the other one tests first (its
% lock must wait until the other branch has tested, at 2)
proc(race, conc([waitFor(now >= 1), lock], [waitFor(now >= 2), ?(neg(locked)), b])).
% the alternative that can step now fails; the waiting one succeeds
proc(choice_now, ndet([c, ?(flag = 2)], [waitFor(now >= 2), b])).
% both alternatives succeed: the earliest wake-up is still the first
proc(both_succeed, ndet([waitFor(now >= 2), b], [waitFor(now >= 1), c])).
").

dom(D) :- text(T), test_domain(choice_time_dom, T, D).

projected(C, P, Prob, Traces) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    icp_pproj_traces(Ctx, S, C, P, Prob, report(_, _, Ts)),
    maplist([trace(St, W, H, Acts, _), St-W-H-Acts]>>true, Ts, Traces).

%   The first off-line execution: its actions with their times.
offline_timed(P, Timed) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    once(icp_offline(Ctx, P, S, run(_, SF))),
    icp_state:state_history(SF, H),
    reverse(H, Old),
    findall(T-A, member(do(A, T), Old), Timed).

online_sends(P, Status, Sends) :-
    dom(D),
    run_json(D, P, [max_idle(3)], result(Status, _, _), Evs),
    include([E]>>get_dict(kind, E, "send"), Evs, Ss),
    maplist([E, T-A]>>(get_dict(time, E, T), get_dict(action, E, A)), Ss, Sends).

test(projection_ndet_waits_for_the_later_alternative,
     [Pr-Ts == 1.0-[final-1.0-true-[0-start, 2-b]]]) :-
    projected(got = b, [start, choice], Pr, Ts).
test(search_offline_executes_start, [Timed == [0-start, 2-b]]) :-
    offline_timed(search([start, choice]), Timed).
test(offline_execution_ndet, [Timed == [0-start, 2-b]]) :-
    offline_timed([start, choice], Timed).
test(search_online_agrees, [St-Sends == done-[0-"start", 2-"b"]]) :-
    online_sends(search([start, choice]), St, Sends).

test(projection_pi_waits_for_the_later_value,
     [Pr-Ts == 1.0-[final-1.0-true-[2-mark(2)]]]) :-
    projected(got = 2, choice_pi, Pr, Ts).
test(search_offline_pi_agrees, [Timed == [2-mark(2)]]) :-
    offline_timed(search(choice_pi), Timed).
test(search_online_pi_agrees, [St-Sends == done-[2-"mark(2)"]]) :-
    online_sends(search(choice_pi), St, Sends).

test(projection_conc_branch_waits_for_the_other,
     [Pr-Ts == 1.0-[final-1.0-true-[2-lock, 2-b]]]) :-
    projected(got = b, race, Pr, Ts).
test(search_offline_conc_agrees, [Timed == [2-lock, 2-b]]) :-
    offline_timed(search(race), Timed).
test(search_online_conc_agrees, [St-Sends == done-[2-"lock", 2-"b"]]) :-
    online_sends(search(race), St, Sends).

test(projection_waiting_alternative_after_one_that_steps_now,
     [Pr-Ts == 1.0-[final-1.0-true-[2-b]]]) :-
    projected(got = b, choice_now, Pr, Ts).
test(search_offline_waiting_alternative_agrees, [Timed == [2-b]]) :-
    offline_timed(search(choice_now), Timed).
test(search_online_waiting_alternative_agrees, [St-Sends == done-[2-"b"]]) :-
    online_sends(search(choice_now), St, Sends).

test(earliest_wakeup_first_in_projection, [Pr-Ts == 1.0-[final-1.0-true-[1-c]]]) :-
    projected(got = c, both_succeed, Pr, Ts).
test(earliest_wakeup_first_online, [St-Sends == done-[1-"c"]]) :-
    online_sends(both_succeed, St, Sends).

:- end_tests(choice_time).
