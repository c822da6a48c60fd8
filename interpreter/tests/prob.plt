% Probabilistic projection (docs/LANGUAGE.md section 5): exact enumeration of
% prob branches, the paper's Figure 7 opponent models, pruning, weighted
% initial configurations, the cache and the statistics in the trace.
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_project').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

:- begin_tests(prob).

text("
player(2). player(3).
cont_fluent(ballPos). cont_fluent(oppPos).
prim_fluent(intercepted). prim_fluent(owner). prim_fluent(x).
prim_action(directPass(_, _)). prim_action(receivePass(_)).
prim_action(oppRun(_)). prim_action(opp_intercepts). prim_action(opp_misses).
prim_action(setx(_)).
poss(directPass(P, _), owner = P). poss(receivePass(_), true).
poss(oppRun(_), true). poss(opp_intercepts, true). poss(opp_misses, true).
poss(setx(_), true).
causes_val(directPass(_, _), ballPos, decay(ballPos, [2, 0], now, 0.94), true).
causes_val(directPass(_, _), owner, nobody, true).
causes_val(oppRun(V), oppPos, linear(oppPos, V, now), true).
causes_val(opp_intercepts, intercepted, true, true).
causes_val(opp_intercepts, ballPos, constant(ballPos), true).
causes_val(receivePass(P), owner, P, true).
causes_val(setx(V), x, V, true).
initial_val(intercepted, false). initial_val(owner, 2). initial_val(x, 0).
initial_ll(ballPos, constant([0, 0])).
initial_ll(oppPos, constant([10, 3])).
def(receiverPos, [20, 0]).
def(ball_near_receiver, dist(ballPos, receiverPos) < 1).
def(ball_near_opp, dist(ballPos, oppPos) < 1).

% discrete opponent models
proc(ip1, prob(0.8, opp_intercepts, opp_misses)).
proc(ip2, prob(0.2, opp_intercepts, opp_misses)).
proc(prob_ip, prob(0.7, ip1, ip2)).

% Figure 7: a direct pass raced against an opponent running to the pass-way
proc(intercept_direct_pass(V),
     [ oppRun(V),
       waitFor(or(ball_near_opp, ball_near_receiver)),
       if(ball_near_opp, opp_intercepts) ]).
proc(fast, intercept_direct_pass([0, -0.5])).
proc(slow, intercept_direct_pass([0, -0.1])).
proc(model1, prob(0.9, fast, slow)).
proc(model2, prob(0.25, fast, slow)).
proc(prob_intercept_direct_pass, prob(0.7, model1, model2)).
proc(try_direct_pass(Own, Target),
     [ directPass(Own, Target),
       pconc(prob_intercept_direct_pass,
             [ waitFor(or(ball_near_receiver, intercepted)),
               if(neg(intercepted), receivePass(Target)) ]) ]).
").

ctx(Ctx) :- ctx([], Ctx).
ctx(Opts, Ctx) :-
    text(T), test_domain(prob_dom, T, D), icp_context(D, Opts, Ctx).

pp(C, P, Prob, Stats) :-
    ctx(Ctx), icp_initial_state(Ctx, S), icp_pproj_stats(Ctx, S, C, P, Prob, Stats).

test(nested_discrete_models_exact) :-
    pp(neg(intercepted), prob_ip, Prob, stats(1, 4, Pruned)),
    assertion(abs(Prob - (0.7*0.2 + 0.3*0.8)) < 1.0e-12),
    assertion(Pruned =:= 0).

test(trace_probabilities_sum_to_one) :-
    ctx(Ctx), icp_initial_state(Ctx, S),
    project_outcomes(Ctx, [1.0-S], [prob_ip, prob(0.1, setx(1), prob(0.5, setx(2), setx(3)))],
                     Outs, Pruned),
    length(Outs, N), assertion(N =:= 12),
    foldl([out(_, W, _, _), A0, A]>>(A is A0 + W), Outs, 0.0, Sum),
    assertion(abs(Sum + Pruned - 1) < 1.0e-9).

test(figure7_direct_pass_against_opponent_models) :-
    % fast opponent intercepts at cycle 6, slow one is too late: the ball
    % reaches the receiver at cycle 14; P(slow) = 0.7*0.1 + 0.3*0.75
    pp(owner = 3, try_direct_pass(2, 3), Prob, stats(1, 4, _)),
    assertion(abs(Prob - 0.295) < 1.0e-9).

test(figure7_intercept_time) :-
    ctx(Ctx), icp_initial_state(Ctx, S),
    project_outcomes(Ctx, [1.0-S], [directPass(2, 3), fast], [out(final, 1.0, SF, _)], 0.0),
    icp_eval(Ctx, SF, now, T),
    assertion(abs(T - 6) < 1.0e-6),
    assertion(icp_holds(Ctx, intercepted = true, SF)).

test(pruning_reports_mass) :-
    ctx([prune(1.0e-3)], Ctx), icp_initial_state(Ctx, S),
    icp_pproj_stats(Ctx, S, x = 2, prob(1.0e-4, setx(1), setx(2)), Prob, stats(1, 1, Pruned)),
    assertion(abs(Prob - (1 - 1.0e-4)) < 1.0e-12),
    assertion(abs(Pruned - 1.0e-4) < 1.0e-15).

test(blocked_trace_does_not_satisfy) :-
    pp(true, prob(0.4, [?(false)], setx(1)), Prob, stats(1, 2, _)),
    assertion(abs(Prob - 0.6) < 1.0e-12).

test(horizon_counts_from_projection_start) :-
    ctx([horizon(10)], Ctx), icp_initial_state(Ctx, S),
    icp_pproj_stats(Ctx, S, x = 1, [waitFor(now >= 6), waitFor(now >= 12), setx(1)], P1, _),
    assertion(P1 =:= 0),
    icp_pproj_stats(Ctx, S, x = 1, [waitFor(now >= 6), waitFor(now >= 9), setx(1)], P2, _),
    assertion(P2 =:= 1).

test(ndet_first_alternative_that_completes) :-
    pp(x = 2, ndet([setx(1), ?(x = 5)], setx(2)), Prob, _),
    assertion(Prob =:= 1.0).

test(ndet_alternative_whose_forks_all_block_is_skipped) :-
    pp(x = 2, ndet([prob(0.5, setx(1), setx(3)), ?(false)], setx(2)), Prob, stats(1, 1, _)),
    assertion(Prob =:= 1.0).

test(ndet_alternative_completing_in_some_branches_is_kept) :-
    pp(true, ndet([prob(0.25, setx(1), setx(3)), ?(x = 1)], setx(2)), Prob, stats(1, 2, _)),
    assertion(Prob =:= 0.25).

test(weighted_initial_configurations) :-
    text(T0),
    string_concat(T0, "proj_config(1, [x = 1]). proj_config(3, [x = 2]).", T),
    test_domain(prob_cfg_dom, T, D), icp_context(D, [], Ctx),
    icp_initial_state(Ctx, S),
    icp_pproj_stats(Ctx, S, x = 2, [], Prob, stats(NC, NT, _)),
    assertion(NC =:= 2), assertion(NT =:= 2),
    assertion(abs(Prob - 0.75) < 1.0e-12).

test(initial_configurations_from_the_current_state) :-
    % proj_config/2 may read the current state with val/2
    text(T0),
    string_concat(T0, "proj_config(0.5, [x = V]) :- val(x, X), V is X + 1.
                       proj_config(0.5, [x = V]) :- val(x, X), V is X - 1.", T),
    test_domain(prob_cfg_dom2, T, D), icp_context(D, [], Ctx),
    icp_initial_state(Ctx, S),
    icp_pproj_stats(Ctx, S, x = 1, [], Prob, stats(2, 2, _)),
    assertion(abs(Prob - 0.5) < 1.0e-12).

test(pproj_as_expression_and_cache_in_trace) :-
    ctx(Ctx), icp_ctx:ctx_dom(Ctx, D),
    Test = pproj(neg(intercepted), prob_ip),
    run_json(D, [if(Test > 0.3, if(Test > 0.3, setx(1))), if(Test > 0.3, setx(2))],
             [], result(done, _, Ex), Evs),
    assertion(Ex == [setx(1), setx(2)]),
    include([E]>>get_dict(kind, E, "project"), Evs, Ps),
    maplist([E, C]>>get_dict(cached, E, C), Ps, Cached),
    % every evaluation is reported; within one decision step (the final
    % check, then the transition, of two identical tests) only the first
    % one projects, the others come from the cache; the next step projects
    % again
    assertion(Cached == [false, true, true, true, false, true]),
    Ps = [P1|_],
    assertion(P1.configs == 1), assertion(P1.traces == 4),
    assertion(abs(P1.prob - 0.38) < 1.0e-12).

test(human_trace_lines) :-
    ctx(Ctx), icp_ctx:ctx_dom(Ctx, D),
    Test = pproj(neg(intercepted), prob_ip),
    with_output_to(string(Out),
                   icp_run_sim(D, [if(Test > 0.3, if(Test > 0.3, setx(1)))],
                               [human(current_output)], _)),
    split_string(Out, "\n", "", Lines),
    assertion(Lines = ["Prob. Proj. Test pproj(neg(intercepted),prob_ip) = 0.3800 (# of initial configs: 1, # of traces: 4)",
                       "Prob. Proj. Test pproj(neg(intercepted),prob_ip) = 0.3800 (cached result)",
                       "Prob. Proj. Test pproj(neg(intercepted),prob_ip) = 0.3800 (cached result)",
                       "Prob. Proj. Test pproj(neg(intercepted),prob_ip) = 0.3800 (cached result)",
                       "send(setx(1))", "END(done)", ""]).

test(example_pass_race_domain) :-
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atom_concat(Dir, '/../../domain/examples/pass_race.pl', File),
    icp_load_domain(File, D),
    icp_context(D, [], Ctx), icp_initial_state(Ctx, S),
    icp_pproj(Ctx, S, owner = 3, try_direct_pass(2, 3), P),
    assertion(abs(P - 0.295) < 1.0e-9),
    icp_run_sim(D, decide(2, 3), [agent(2)], result(done, _, Ex)),
    assertion(Ex == [directPass(2, 3)]).

:- end_tests(prob).

% On-line prob: the generator is seeded through a mixing step, so the
% first draw of small seeds (1, 2, ..., 42) is not close to 0.
:- begin_tests(online_prob_seeding).

branch_domain(D) :-
    test_domain('branches.pl', "
prim_action(a). prim_action(b). prim_action(c).
poss(a, true). poss(b, true). poss(c, true).
proc(choose, prob(0.3, a, prob(0.5, b, c))).
", D).

first_action(D, Seed, A) :-
    icp_run_sim(D, choose, [seed(Seed)], result(done, _, [A])).

test(branch_frequencies_over_10000_seeds) :-
    branch_domain(D),
    findall(A, ( between(1, 10000, Seed), first_action(D, Seed, A) ), As),
    aggregate_all(count, member(a, As), Na),
    aggregate_all(count, member(b, As), Nb),
    aggregate_all(count, member(c, As), Nc),
    assertion(Na + Nb + Nc =:= 10000),
    assertion(abs(Na / 10000 - 0.30) =< 0.02),
    assertion(abs(Nb / 10000 - 0.35) =< 0.02),
    assertion(abs(Nc / 10000 - 0.35) =< 0.02).

test(small_seeds_do_not_all_take_the_first_branch) :-
    branch_domain(D),
    findall(A, ( between(1, 1000, Seed), first_action(D, Seed, A) ), As),
    assertion(memberchk(b, As)), assertion(memberchk(c, As)),
    first_action(D, 42, A42),
    assertion(A42 == b).

test(a_seed_reproduces_its_run) :-
    branch_domain(D),
    findall(A, ( between(1, 20, Seed), first_action(D, Seed, A) ), As1),
    findall(A, ( between(1, 20, Seed), first_action(D, Seed, A) ), As2),
    assertion(As1 == As2).

:- end_tests(online_prob_seeding).
