% Wake-ups that come from inside a program (docs/LANGUAGE.md section 4):
% an idle interrupt whose condition holds while its body cannot step yet is
% woken by the body's own wake-up conditions, in projection and on-line.
:- use_module('../prolog/icpgolog').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- begin_tests(interrupt_wakeups).

text("
prim_fluent(done). initial_val(done, false).
prim_fluent(due). initial_val(due, 2.5).
prim_fluent(count). initial_val(count, 0).
prim_action(act). poss(act, now >= 2.5).
causes_val(act, done, true, true).
prim_action(finish(_)). poss(finish(_), true).
causes_val(finish(_), done, true, true).
prim_action(tick). poss(tick, true).
causes_val(tick, count, count + 1, true).
").

dom(D) :- text(T), test_domain(wakeups_dom, T, D).

% the body's first action becomes possible at 2.5
poss_body(prioritized_interrupts([interrupt(neg(done), act)])).
% the body waits for the time the binding of the interrupt's variable names
wait_body(prioritized_interrupts(
              [interrupt(t, and(t = due, neg(done)), [waitFor(now >= t), finish(t)])])).

projected(P, Prob, Traces) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    icp_pproj_traces(Ctx, S, done, P, Prob, report(_, _, Ts)),
    maplist([trace(St, W, H, Acts, _), St-W-H-Acts]>>true, Ts, Traces).

online_sends(P, Status, Sends) :-
    dom(D),
    run_json(D, P, [], result(Status, _, _), Evs),
    include([E]>>get_dict(kind, E, "send"), Evs, Ss),
    maplist([E, T-A]>>(get_dict(time, E, T), get_dict(action, E, A)), Ss, Sends).

test(projection_waits_for_the_bodys_precondition,
     [Prob-Traces == 1.0-[final-1.0-true-[2.5-act]]]) :-
    poss_body(P), projected(P, Prob, Traces).
test(projection_waits_for_the_bodys_waitfor_under_the_binding,
     [Prob-Traces == 1.0-[final-1.0-true-[2.5-finish(2.5)]]]) :-
    wait_body(P), projected(P, Prob, Traces).
% on-line the predicted wake-up is asked of the environment: the action is
% taken at 2.5, not at the next idle poll (3.0)
test(online_acts_when_the_bodys_precondition_holds,
     [St-Sends == done-[2.5-"act"]]) :-
    poss_body(P), online_sends(P, St, Sends).
test(online_acts_when_the_bodys_waitfor_holds,
     [St-Sends == done-[2.5-"finish(2.5)"]]) :-
    wait_body(P), online_sends(P, St, Sends).
% a waiting higher interrupt lets a lower one run meanwhile
test(lower_interrupt_runs_while_the_higher_body_waits,
     [St-Sends == done-[0-"tick", 0-"tick", 2.5-"act"]]) :-
    online_sends(prioritized_interrupts([interrupt(neg(done), act),
                                         interrupt(count < 2, tick)]), St, Sends).
% the body's wake-up (2.5) counts only while the interrupt's condition
% holds; the condition's end (2) lets the interrupts be final
test(condition_ends_before_the_bodys_wakeup,
     [Prob-Traces == 0.0-[final-1.0-false-[2-tick]]]) :-
    projected([prioritized_interrupts([interrupt(now < 2, act)]), tick], Prob, Traces).

:- end_tests(interrupt_wakeups).
