% On-line search keeps its plan (docs/LANGUAGE.md section 3): the plan
% found is followed step by step while the state is the one it expects;
% an exogenous action, a world update or a sensing result that changes a
% value, or a plan step that is not a step of the program now (a prob
% drawn the other way), makes it search again. Searches are counted from
% the trace's `search` events; replan(every_step) is the old behaviour.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_trans').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../../domain/examples/elevator.pl', F),
   asserta(elevator_file(F)).

:- begin_tests(search_plan).

text("
prim_fluent(na). initial_val(na, 0).
prim_fluent(got). initial_val(got, none).
prim_fluent(light). initial_val(light, red).
prim_action(a). poss(a, true). causes_val(a, na, na + 1, true).
prim_action(b). poss(b, true). causes_val(b, got, b, true).
prim_action(c). poss(c, true). causes_val(c, got, c, true).
prim_action(look). poss(look, true). senses(look, light).
prim_action(stop). poss(stop, light = red). causes_val(stop, got, stop, true).
prim_action(go). poss(go, light = green). causes_val(go, got, go, true).
exog_action(bump). causes_val(bump, na, na + 1, true).
exog_action(noise).
proc(count_then_b, [while(na < 3, a), b]).
proc(wait_then_count, [a, waitFor(now >= 2), star(a), ?(na = 4)]).
proc(crossing, [look, ndet([?(light = red), stop], [?(light = green), go])]).
").

dom(D) :- text(T), test_domain(search_plan_dom, T, D).

%   Run P on-line: status, the actions sent with their times, and the
%   searches made (Reason-Steps, from the trace).
run(P, Opts, St, Sends, Searches) :-
    dom(D),
    run_json(D, P, [max_idle(2)|Opts], result(St, _, _), Evs),
    include([E]>>get_dict(kind, E, "send"), Evs, Ss),
    maplist([E, T-A]>>(get_dict(time, E, T), get_dict(action, E, A)), Ss, Sends),
    include([E]>>get_dict(kind, E, "search"), Evs, Qs),
    maplist([E, R-N]>>(get_dict(reason, E, R), get_dict(steps, E, N)), Qs, Searches).

deterministic(search(count_then_b)).
deterministic(search(wait_then_count)).
deterministic(search([a, waitFor(now >= 1.5), b, waitFor(now >= 3), a])).

% the same actions at the same times, whether the plan is kept or not
test(same_actions_as_replanning_every_step, [forall(deterministic(P)), Keep == Every]) :-
    run(P, [], St1, S1, _), Keep = St1-S1,
    run(P, [replan(every_step)], St2, S2, _), Every = St2-S2.
test(same_actions_elevator, [Keep == Every]) :-
    elevator_file(F), icp_load_domain(F, D),
    icp_run_sim(D, control_search, [], result(St1, _, Ex1)), Keep = St1-Ex1,
    icp_run_sim(D, control_search, [replan(every_step)], result(St2, _, Ex2)), Every = St2-Ex2.

% one search for the whole run instead of one per step
test(one_search_for_the_run,
     [St-Sends-Searches == done-[0-"a", 0-"a", 0-"a", 0-"b"]-["start"-4]]) :-
    run(search(count_then_b), [], St, Sends, Searches).
test(one_search_per_step_when_replanning_every_step,
     [St-Sends-Searches == done-[0-"a", 0-"a", 0-"a", 0-"b"]
                          -["every_step"-4, "every_step"-3, "every_step"-2, "every_step"-1]]) :-
    run(search(count_then_b), [replan(every_step)], St, Sends, Searches).
% the human trace has no line for a search (the paper's traces have none)
test(no_human_line_for_a_search,
     [Lines == ["send(a)", "send(a)", "send(a)", "send(b)", "END(done)", ""]]) :-
    dom(D),
    with_output_to(string(Out), icp_run_sim(D, search(count_then_b), [human(current_output)], _)),
    split_string(Out, "\n", "", Lines).
% a plan that waits: the wait is done in the world, the plan kept
test(plan_with_a_wait_kept,
     [St-Sends-Searches == done-[0-"a", 2-"a", 2-"a", 2-"a"]-["start"-6]]) :-
    run(search(wait_then_count), [], St, Sends, Searches).

% an exogenous action mid-plan (at 2, while the plan waits) changes na: a
% new plan, with one a fewer, reaches the goal
test(exogenous_action_replans,
     [St-Sends-Searches == done-[0-"a", 2-"a", 2-"a"]-["start"-6, "changed"-4]]) :-
    run(search(wait_then_count), [script([at(2, exog(bump))])], St, Sends, Searches).
% one that changes no value leaves the plan as it is
test(exogenous_action_without_effect_keeps_the_plan,
     [St-Sends-Searches == done-[0-"a", 2-"a", 2-"a", 2-"a"]-["start"-6]]) :-
    run(search(wait_then_count), [script([at(2, exog(noise))])], St, Sends, Searches).
% so does a world update to the value the plan expects; another one replans
test(world_update_replans_only_on_a_change,
     [R1-R2 == (done-["start"-6])-(done-["start"-6, "changed"-4])]) :-
    run(search(wait_then_count), [script([at(2, set(na, 1))])], St1, _, Q1), R1 = St1-Q1,
    run(search(wait_then_count), [script([at(2, set(na, 2))])], St2, _, Q2), R2 = St2-Q2.

% off-line the light stays red (the plan: look, stop); sensed green, the
% plan is searched again and goes
test(sensing_result_replans,
     [St-Sends-Searches == done-[0-"look", 0-"go"]-["start"-3, "changed"-2]]) :-
    run(search(crossing), [script([sense(look, green)])], St, Sends, Searches).
test(sensing_result_as_planned_keeps_the_plan,
     [St-Sends-Searches == done-[0-"look", 0-"stop"]-["start"-3]]) :-
    run(search(crossing), [script([sense(look, red)])], St, Sends, Searches).

% a prob is drawn in the world: the plan took the branch b; drawn the
% other way, the plan's next step is not a step of the program and the
% search again finds none: at 0, at the idle wake-ups 1 and 2, and once
% more at 2, where the world ends (before, the run failed without a status)
test(prob_drawn_as_planned, [St-Sends-Searches == done-[0-"b"]-["start"-3]]) :-
    run(search([prob(0.5, a, b), ?(got = b)]), [seed(1)], St, Sends, Searches).
test(prob_drawn_the_other_way_replans,
     [St-Sends-Searches == blocked-[]-["start"-3, "off_plan"-null, "off_plan"-null, "off_plan"-null,
                                     "off_plan"-null]]) :-
    run(search([prob(0.5, a, b), ?(got = b)]), [seed(3), script([end_time(2)])], St, Sends, Searches).
test(prob_drawn_the_other_way_every_step, [St-Sends == blocked-[]]) :-
    run(search([prob(0.5, a, b), ?(got = b)]), [seed(3), script([end_time(2)]), replan(every_step)],
        St, Sends, _).

% a step of a concurrent branch outside the search is a change too
test(concurrent_step_outside_the_search_replans,
     [St-Sends-Searches == done-[0-"a", 0-"c", 0-"a"]-["start"-3, "changed"-2]]) :-
    run(conc([waitFor(na = 1), c], search([a, a, ?(na = 2)])), [], St, Sends, Searches).

% under regression the plan is kept as well
test(regression_keeps_the_plan,
     [St-Sends-Searches == done-[0-"a", 0-"a", 0-"a", 0-"b"]-["start"-4]]) :-
    run(search(count_then_b), [evaluator(regression)], St, Sends, Searches).

% a plan that has ended on a program that is not final (the world's clock
% moved on, say) is searched again
test(plan_end_searches_again, [St-Reason == act(a)-"plan_end"]) :-
    dom(D),
    with_output_to(string(Out),
                   ( trace_sink([json(current_output)], Sink),
                     icp_context(D, [sink(Sink)], Ctx), icp_initial_state(Ctx, S),
                     once(trans(Ctx, '$plan'(a, S, []), S, '$plan'([], _, []), _, St)) )),
    atom_json_dict(Out, E, []),
    get_dict(reason, E, Reason).
% the kept plan is a program: final, wait_conditions and advance know it
test(plan_is_a_program, [Final-Conds-T == false-[now>=2]-2]) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    once(trans(Ctx, search(wait_then_count), S, P1, S1, act(a))),
    P1 = '$plan'(_, _, _),
    ( final(Ctx, P1, S1) -> Final = true ; Final = false ),
    wait_conditions(Ctx, P1, S1, Conds),
    \+ trans(Ctx, P1, S1, _, _, _),
    advance(Ctx, P1, S1, _, T).

:- end_tests(search_plan).
