:- module(opponent_belief,
          [ behaviour/1,                % ?Behaviour
            behaviour_prior/2,          % ?Behaviour, -Weight
            prior_belief/1,             % -Belief
            observation/4,              % +Cycle, +Ball, +Players, -Obs
            belief_step/4,              % +Obs0, +Obs, +Beliefs0, -Beliefs
            belief_observe/3,           % +State0, +Obs, -State
            behaviour_target/4,         % +Behaviour, +Obs, +Opp, -Target
            behaviour_likelihood/5      % +Behaviour, +Obs0, +Obs, +Opp, -Likelihood
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(soccer_models).

/** <module> What an opponent is doing: a Bayesian estimate of its behaviour

An opponent shows one of a few behaviours (the server's bot types, and
what a real team's defenders do):

  | behaviour        | the opponent ...                                      |
  |------------------|-------------------------------------------------------|
  | `intercept`      | runs to where it first reaches the ball, at once,     |
  |                  | re-aiming every cycle (a ball one of ours keeps       |
  |                  | kicking about while holding it slows it down)         |
  | `intercept_late` | the same, reacting late and slower                    |
  | `press`          | intercepts a rolling ball; while one of ours holds    |
  |                  | the ball, waits 5 m in front of it towards its goal   |
  | `mark(P)`        | stays 2 m from our player P towards its goal          |
  | `block`          | stands on the line from the ball to its goal, 4 m out |
  | `stand`          | stays where it is                                     |
  | `drop`           | drops back towards its goal, into the space behind    |

Each behaviour names the point the opponent heads for in a situation
(behaviour_target/4). Every cycle the world shows how each opponent moved;
the likelihood of that move under a behaviour compares it with a run
towards the behaviour's point (behaviour_likelihood/5), and the belief, a
weight per behaviour, is updated by Bayes' rule and mixed with the prior
(a small share, so that an opponent that changes its behaviour is followed):

    w'(b) ∝ (1 - ε) w(b) L(b) + ε prior(b),     ε = 0.03

All teammates see the same world, so they hold the same belief without
talking. The belief is what the projection's opponent models are weighted
by (soccer.pl, `opponent_plays`).

Observations are `obs(Cycle, ball(Pos, Vel), Players)`, Players a list of
`p(Id, Pos, Vel, Kickable)`; positions in the team's own coordinates (the
opponents defend the goal at x = +52.5).
*/

%!  behaviour(?B) is nondet.
%
%   The behaviours of the model, in the order of the belief lists.

behaviour(intercept).
behaviour(intercept_late).
behaviour(press).
behaviour(mark(2)).
behaviour(mark(3)).
behaviour(block).
behaviour(stand).
behaviour(drop).

%!  behaviour_prior(?B, -W) is nondet.
%
%   The prior: every behaviour alike, marking split between the two
%   players that could be marked.

behaviour_prior(mark(_), 0.5) :- !.
behaviour_prior(B, 1.0) :- behaviour(B).

%!  prior_belief(-Belief) is det.
%
%   The normalised prior as `Behaviour-Weight` pairs.

prior_belief(Belief) :-
    findall(B-W, ( behaviour(B), behaviour_prior(B, W) ), Ps),
    normalise(Ps, Belief).

mixing(0.03).
sigma_move(0.15).                    % metres per cycle: the server's player noise and more
likelihood_floor(0.02).              % no single cycle rules a behaviour out

%!  observation(+Cycle, +Ball, +Players, -Obs) is det.
observation(C, Ball, Players, obs(C, Ball, Players)).

%!  belief_step(+Obs0, +Obs, +Beliefs0, -Beliefs) is det.
%
%   Beliefs are `Opp-Belief` pairs for the opponents of Obs; an opponent
%   without a belief starts from the prior. Obs0 = `none` (no earlier
%   observation) leaves the beliefs as they are.

%!  belief_observe(+State0, +Obs, -State) is det.
%
%   State is `bel(LastObs, Beliefs)`, `bel(none, [])` before the first
%   observation. Beliefs are updated only by a move of exactly one cycle:
%   an observation of the cycle already seen (the body reports a cycle
%   more than once while the game has not started, and how often depends
%   on process scheduling) only replaces the last observation, and after a
%   gap the move of several cycles is not weighed (the likelihood is for
%   one cycle's dash), so the belief depends on the game alone.

belief_observe(bel(Obs0, B0), Obs, bel(Obs, B)) :-
    (   Obs0 = obs(C0, _, _),
        Obs = obs(C, _, _),
        C =:= C0 + 1
    ->  belief_step(Obs0, Obs, B0, B)
    ;   belief_step(none, Obs, B0, B)
    ).

belief_step(none, obs(_, _, Ps), B0, B) :- !,
    findall(O-Bel, ( member(p(O, _, _, _), Ps), O = opp(_),
                     ( memberchk(O-Bel, B0) -> true ; prior_belief(Bel) ) ), B).
belief_step(Obs0, Obs, B0, B) :-
    Obs = obs(_, _, Ps),
    findall(O-Bel, ( member(p(O, _, _, _), Ps), O = opp(_),
                     ( memberchk(O-Bel0, B0) -> true ; prior_belief(Bel0) ),
                     update(Obs0, Obs, O, Bel0, Bel) ), B).

update(Obs0, Obs, O, Bel0, Bel) :-
    (   player_in(Obs0, O, _, _)
    ->  likelihood_floor(F),
        findall(Bh-W, ( member(Bh-W0, Bel0),
                        behaviour_likelihood(Bh, Obs0, Obs, O, L),
                        W is W0 * max(F, L) ), Post0),
        normalise(Post0, Post),
        mixing(E),
        prior_belief(Prior),
        maplist({E}/[Bh-W, Bh-P, Bh-M]>>(M is (1 - E)*W + E*P), Post, Prior, Bel)
    ;   Bel = Bel0
    ).

normalise(Ps, Norm) :-
    pairs_values(Ps, Ws),
    sum_list(Ws, S),
    maplist({S}/[K-W, K-N]>>(N is W / S), Ps, Norm).

player_in(obs(_, _, Ps), O, Pos, Vel) :-
    memberchk(p(O, Pos, Vel, _), Ps).

%!  behaviour_likelihood(+B, +Obs0, +Obs, +Opp, -L) is det.
%
%   How likely the move of Opp from Obs0 to Obs is under behaviour B. The
%   server moves a player by its velocity plus the acceleration of this
%   cycle's dash; a player that heads for B's point dashes towards it
%   (rcssserver's dash: 0.006 per power unit, power falling off within 2 m
%   as the bots brake) or, when it must turn first, only drifts on. The
%   likelihood is a Gaussian (sigma_move) of the difference between the
%   observed move and the dash, or a third of it for the turn; a player
%   at its point (within 0.5 m) only drifts.

behaviour_likelihood(B, Obs0, Obs, O, L) :-
    Obs0 = obs(C0, _, _), Obs = obs(C, _, _),
    player_in(Obs0, O, P0, V0),
    player_in(Obs, O, P1, _),
    DT is max(1, C - C0),
    vec_sub(P1, P0, D0),
    vec_scale(1/DT, D0, D),
    behaviour_target(B, Obs0, O, Target),
    vec_sub(Target, P0, ToT),
    vec_norm(ToT, Dist),
    sigma_move(Sig),
    gauss(D, V0, Sig, LDrift),
    (   Dist =< 0.5
    ->  L = LDrift
    ;   dash_rate(B, Rate),
        A is Rate * max(10.0, min(100.0, Dist * 50.0)),
        vec_unit(ToT, U),
        vec_scale(A, U, Acc),
        vec_add(V0, Acc, Pred0),
        cap_speed(Pred0, Pred),
        gauss(D, Pred, Sig, LDash),
        L is max(LDash, LDrift / 3)
    ).

%   The server's dash_power_rate; the late interceptor runs at 80 %.
dash_rate(B, R) :-
    soccer_param(dash_power_rate, R0),
    (   B == intercept_late -> R is 0.8 * R0 ; R = R0 ).

gauss(X, Mu, Sig, L) :-
    vec_dist(X, Mu, E),
    L is exp(-(E*E) / (2*Sig*Sig)).

%!  behaviour_target(+B, +Obs, +Opp, -Target) is det.
%
%   The point Opp heads for under behaviour B in the situation Obs.

behaviour_target(B, Obs, O, Target) :-
    player_in(Obs, O, Pos, _),
    Obs = obs(_, ball(BPos, BVel), _),
    target_(B, Obs, O, Pos, BPos, BVel, Target).

target_(intercept, Obs, _, Pos, BPos, BVel, T) :- intercept_target(Obs, Pos, BPos, BVel, 1.0, T).
target_(intercept_late, Obs, _, Pos, BPos, BVel, T) :- intercept_target(Obs, Pos, BPos, BVel, 0.8, T).
target_(press, Obs, _, Pos, BPos, BVel, T) :-
    (   ours_hold(Obs, BVel)
    ->  press_point(BPos, T)
    ;   intercept_target(Obs, Pos, BPos, BVel, 1.0, T)
    ).
target_(mark(P), Obs, _, Pos, _, _, T) :-
    (   player_in(Obs, P, MPos, _)
    ->  toward_goal(MPos, 2.0, T)
    ;   T = Pos
    ).
target_(block, _, _, _, BPos, _, T) :- toward_goal(BPos, 4.0, T).
target_(stand, _, _, Pos, _, _, Pos).
target_(drop, _, _, Pos, _, _, T) :-
    vec_add(Pos, [10.0, 0.0], T0),
    clamp_to_field(T0, T).

%   One of ours has a slow ball at its feet.
ours_hold(obs(_, _, Ps), BVel) :-
    vec_norm(BVel, S), S < 0.3,
    member(p(P, _, _, true), Ps), integer(P), !.

%   Where an interceptor running at Scale of full speed first reaches the
%   ball (the ball itself when it is slow and one of ours holds it; a ball
%   kept kicked about slows it, turning after it, but it still closes in:
%   soccer.pl, creep_model/5).
intercept_target(Obs, Pos, BPos, BVel, Scale, T) :-
    (   ours_hold(Obs, BVel)
    ->  T = BPos
    ;   soccer_param(ball_decay, Dec),
        (   intercept_reach(Pos, decay(BPos, BVel, 0, Dec), Scale, T0)
        ->  T = T0
        ;   decay_at(decay(BPos, BVel, 0, Dec), 60, T, _)
        )
    ).

intercept_reach(Pos, Ball, Scale, T) :-
    between(1, 60, K),
    decay_at(Ball, K, BP, _),
    vec_dist(Pos, BP, D),
    D - 0.9 =< Scale * K,
    !,
    T = BP.
