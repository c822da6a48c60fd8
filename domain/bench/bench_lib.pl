:- module(bench_lib,
          [ bench_domain/1,          % -Dom
            bench_task/4,            % ?Task, -StartName, -Options, -Expected
            bench_granularity/1,     % ?G
            bench_start_state/4,     % +Dom, +G, +StartName, -Ctx-State
            bench_project_task/5,    % +Ctx, +State, +Task, +G, -Results
            bench_best/2,            % +Results, -BestOption
            bench_pass_options/2,    % +N, -StartName
            bench_start_facts/2      % ?StartName, -Facts
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icp_state'], St),
   use_module(St, [state_set/5, state_length/2]),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icp_project'], Pr),
   use_module(Pr, [project_outcomes/5]),
   atomic_list_concat([Dir, '/bench_domain.pl'], Dom),
   absolute_file_name(Dom, DomAbs),
   assertz(bench_domain_file(DomAbs)).
:- use_module(library(yall)).

/** <module> The projection benchmarks of Figure 10: tasks and start states

The four tasks of the paper's section 5, each a set of options projected
with pproj from a fixed start state, at the granularities `fine`,
`middle`, `coarse` (bench_domain.pl). The driver (bench_main.pl) times
them; the smoke test (tests/smoke.plt) checks their outcomes.

A start state is a list of facts at cycle 0, players and ball at rest:
`ball = Pos`, `player(P) = Pos`, `kickable(P) = Bool`. Every player faces
the ball. bench_start_state/4 turns them into a state of the granularity:
decay/4 models at rest for middle and coarse, constant/1 positions plus
zero velocities for fine.
*/

%!  bench_domain(-Dom) is det.
%
%   The benchmark domain, loaded once per process into module
%   `bench_soccer`.
bench_domain(Dom) :-
    Dom = bench_soccer,
    (   current_module(Dom), current_predicate(Dom:'$icp_decl'/3)
    ->  true
    ;   bench_domain_file(F),
        icp_load_domain(F, Dom, [module(Dom)])
    ).

%!  bench_granularity(?G) is nondet.
bench_granularity(fine).
bench_granularity(middle).
bench_granularity(coarse).

%!  bench_task(?Task, -Start, -Options, -Expected) is nondet.
%
%   Options is a list of `Option-Cond-Program(G)` (Program a term with
%   the variable G for the granularity), Expected the option the
%   projections must find best.
bench_task(goal_shot, goal_chance,
           [ left-goal_reached-bench_goal_shot(G, 2, [52.5, 6.41]),
             right-goal_reached-bench_goal_shot(G, 2, [52.5, -6.41]) ]-G,
           right).
bench_task(direct_pass, pass_chance,
           [ 3-has_ball(3)-bench_direct_pass(G, 2, 3),
             4-has_ball(4)-bench_direct_pass(G, 2, 4) ]-G,
           4).
bench_task(double_pass, double_pass_chance,
           [ 3-has_ball(2)-bench_double_pass(G, 2, 3),
             4-has_ball(2)-bench_double_pass(G, 2, 4) ]-G,
           3).
bench_task(direct_pass_po, pass_chance_po,
           [ 3-has_ball(3)-bench_direct_pass_po(G, 2, 3),
             4-has_ball(4)-bench_direct_pass_po(G, 2, 4) ]-G,
           4).

%!  bench_start_facts(?Name, -Facts) is nondet.
%
%   goal_chance: player 2 with the ball 14 m before the goal, the goalie
%   near the left (+y) post, a defender on the left side of the way.
%   pass_chance: player 2 with the ball, teammate 3 ahead with an
%   opponent on the pass way, teammate 4 free to the side.
%   pass_chance_po: the same with the opponent 1.3 m beside the way, so
%   that whether it gets the ball depends on its behaviour.
%   double_pass_chance: the paper's Figure 8 situation (an opponent right
%   in front of player 2) with a second partner 4 whose way back to the
%   free position is covered by opp(2).
bench_start_facts(goal_chance,
                  [ ball = [38.6, 0.0], player(2) = [38.0, 0.0],
                    player(3) = [30.0, -10.0],
                    player(opp(1)) = [51.0, 2.5], player(opp(2)) = [45.0, 4.0],
                    kickable(2) = true ]).
bench_start_facts(pass_chance,
                  [ ball = [0.5, 0.0], player(2) = [0.0, 0.0],
                    player(3) = [15.0, 0.0], player(4) = [2.0, -14.0],
                    player(opp(1)) = [7.5, 0.3],
                    kickable(2) = true ]).
bench_start_facts(pass_chance_po, Facts) :-
    bench_start_facts(pass_chance, F0),
    select(player(opp(1)) = _, F0, player(opp(1)) = [7.5, 1.3], Facts).
bench_start_facts(double_pass_chance,
                  [ ball = [-27.6, -2.33], player(2) = [-28.34, -2.33],
                    player(3) = [-18.0, -9.0], player(4) = [-22.0, 8.0],
                    player(opp(1)) = [-24.5, -2.0], player(opp(2)) = [-19.5, 3.0],
                    kickable(2) = true ]).
%   figure8: the paper's Figure 8 (player 2 with the ball, the opponent
%   right in front of it, player 3 free to the side), the start state of
%   the soccer domain's own double pass: used for the play_soccer
%   decision latency.
bench_start_facts(figure8,
                  [ ball = [-27.6, -2.33], player(2) = [-28.34, -2.33],
                    player(3) = [-23.27, -11.44], player(opp(1)) = [-24.5, -2.0],
                    kickable(2) = true ]).
bench_start_facts(pass_options(N), Facts) :-
    numlist(1, N, Is),
    foldl(option_mate, Is, Mates, []),
    Facts = [ ball = [0.5, 0.0], player(2) = [0.0, 0.0],
              player(opp(1)) = [9.0, 3.0], player(opp(2)) = [6.0, -9.0],
              kickable(2) = true | Mates ].

%   Teammate I+2 of N on a half circle of 15 m in front of player 2.
option_mate(I, [player(T) = [X, Y]|R], R) :-
    T is I + 2,
    A is -80 + (I - 1) * 17.7,
    X is 15 * cos(A * pi / 180),
    Y is 15 * sin(A * pi / 180).

%!  bench_pass_options(+N, -Start) is det.
%
%   The start state with N pass partners (3 .. N+2) for the growth
%   measurement.
bench_pass_options(N, pass_options(N)).

%!  bench_start_state(+Dom, +G, +Name, -CtxState) is det.
bench_start_state(Dom, G, Name, Ctx-S) :-
    once(bench_start_facts(Name, Facts)),
    icp_context(Dom, [], Ctx),
    icp_initial_state(Ctx, S0),
    memberchk(ball = Ball, Facts),
    findall(P, member(player(P) = _, Facts), Players),
    foldl(start_update(G, Ctx, Ball), Facts, S0, S1),
    state_set(Ctx, S1, playmode, play_on, S2),
    state_set(Ctx, S2, benchMovers, Players, S).

start_update(G, Ctx, _, ball = P, S0, S) :- !,
    pos_model(G, P, 0.94, M),
    state_set(Ctx, S0, ballPos, M, S).
start_update(G, Ctx, Ball, player(X) = P, S0, S) :- !,
    pos_model(G, P, 0.4, M),
    state_set(Ctx, S0, playerPos(X), M, S1),
    Ball = [BX, BY], P = [PX, PY],
    Dir is atan2(BY - PY, BX - PX) * 180 / pi,
    state_set(Ctx, S1, playerDir(X), Dir, S).
start_update(_, Ctx, _, F = V, S0, S) :-
    state_set(Ctx, S0, F, V, S).

pos_model(fine, P, _, constant(P)) :- !.
pos_model(_, P, D, decay(P, [0.0, 0.0], 0, D)).

%!  bench_project_task(+Ctx, +S, +Task, +G, -Results) is det.
%
%   Project every option of Task at granularity G from S. Results is a
%   list of `opt(Option, Prob, Traces, Actions)`, Actions the number of
%   actions of each projected trace (a list).
bench_project_task(Ctx, S, Task, G, Results) :-
    once(bench_task(Task, _, Options-G, _)),
    maplist(project_option(Ctx, S), Options, Results).

project_option(Ctx, S, Opt-Cond-Prog, opt(Opt, Prob, NT, Acts)) :-
    icp_pproj_stats(Ctx, S, Cond, Prog, Prob, stats(_, NT, _)),
    trace_actions(Ctx, S, Prog, Acts).

%   The number of actions of every projected trace (a second projection
%   of the same program: not timed by the driver).
trace_actions(Ctx, S, Prog, Acts) :-
    state_length(S, N0),
    icp_ctx:ctx_with_mode(Ctx, offline, Off),
    project_outcomes(Off, [1.0-S], Prog, Outs, _),
    maplist({N0}/[out(_, _, SF, _), A]>>(state_length(SF, N), A is N - N0), Outs, Acts).

%!  bench_best(+Results, -Option) is det.
%
%   The option with the highest probability (the first of equals).
bench_best(Results, Best) :-
    foldl([opt(O, P, _, _), B0-P0, B-P1]>>( P > P0 -> B = O, P1 = P ; B = B0, P1 = P0 ),
          Results, none-(-1.0), Best-_).
