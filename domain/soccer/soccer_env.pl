:- module(soccer_env,
          [ env_open/2,         % +Options, -Handle
            env_close/1,        % +Handle
            env_time/2,         % +Handle, -Now
            env_execute/3,      % +Handle, +Action, -Result
            env_wait/3          % +Handle, +Timeout, -Events
          ]).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(opponent_belief).
:- use_module(soccer_models, [use_server_params/1]).
:- use_module(soccer_world).
:- use_module(soccer_abilities).

/** <module> The soccer agent's environment: the blackboard, as the domain speaks it

An environment (the contract of interpreter/prolog/icp_env.pl,
docs/ENVIRONMENT.md) that wraps another one, by default the blackboard
environment of agent_cpp/ (`blackboard_env`, transport only), and adapts
it to the soccer domain (`soccer.pl`), using only the inner environment's
exported predicates:

  - the world and the body's happenings become the soccer fluents and
    exogenous actions (soccer_world.pl: `set(world, W)` becomes ballPos,
    playerPos(P), ...; `exog(ball_kicked(P))` becomes ballKicked(P), ...);
    the world the body already had when the controller attached comes
    first (blackboard_env reports it on the first wait);
  - the server's parameters the body received come with its world; the
    first full state installs them for the models
    (soccer_models:use_server_params/1);
  - with the option `domain(Dom)`, the domain's actions sent to the body
    are checked against the body's ability table when attaching
    (soccer_abilities.pl): a mismatch raises an error naming the ability;
  - the paper's pass modes (`pass_NORMAL`, `pass_SLOW`, `pass_FAST`) are
    given to the basic agent's directPass by its own names (`normal`,
    `slow`, `fast`);

  - a player that keeps the ball kicks it every cycle: `exog(ballKicked(P))`
    is passed on only when P is not the last kicker already reported.

  - after each world update, the belief about every opponent's behaviour
    (opponent_belief.pl) is updated from how it moved, and reported as
    `set(oppBelief(O), Belief)`: every teammate gets the same world, so
    the same belief.

Synchronous runs are lock-stepped by the body and the blackboard
environment underneath (docs/ARCHITECTURE.md section 3): the blackboard
environment reports the controller ready whenever the interpreter blocks,
and the body starts the abilities decided in a cycle in the next one.

The handle is `soccer_env(InnerModule, InnerHandle, State)`, State a
mutable record `st(ParamsInstalled, LastKicker, bel(LastObservation,
Beliefs))` changed with nb_setarg/3.
*/

%!  env_open(+Options, -Handle) is det.
%
%   Options: inner(Module) (default `blackboard_env`), domain(Dom) (check
%   the domain's body actions against the body's abilities: the inner
%   environment's `abilities(Required)` option), world_timeout(Seconds)
%   (how long the inner environment waits for the body's first full
%   state, default 10: blackboard_env's option), and the inner
%   environment's own options (agent(A), ...), passed on.

env_open(Options0, soccer_env(Inner, IH, st(false, none, bel(none, [])))) :-
    option(inner(Inner), Options0, blackboard_env),
    option(world_timeout(WT), Options0, 10),
    (   option(domain(Dom), Options0)
    ->  required_abilities(Dom, Required),
        Options = [abilities(Required), world_timeout(WT)|Options0]
    ;   Options = [world_timeout(WT)|Options0]
    ),
    Inner:env_open(Options, IH).

%!  env_close(+Handle) is det.
env_close(soccer_env(Inner, IH, _)) :-
    Inner:env_close(IH).

%!  env_time(+Handle, -Now) is det.
env_time(soccer_env(Inner, IH, _), Now) :-
    Inner:env_time(IH, Now).

%!  env_execute(+Handle, +Action, -Result) is det.
env_execute(soccer_env(Inner, IH, _), Action0, Result) :-
    body_action(Action0, Action),
    Inner:env_execute(IH, Action, Result).

%!  body_action(+Action, -BodyAction) is det.
%
%   The action as the basic agent names its parameters.
body_action(directPass(O, R, Mode0), directPass(O, R, Mode)) :-
    pass_mode(Mode0, Mode), !.
body_action(A0, A) :-
    compound(A0),
    compound_name_arguments(A0, N0, Args),
    body_name(N0, N), !,
    compound_name_arguments(A, N, Args).
body_action(A, A).

pass_mode(pass_NORMAL, normal).
pass_mode(pass_SLOW, slow).
pass_mode(pass_FAST, fast).

%!  env_wait(+Handle, +Timeout, -Events) is det.
env_wait(H, Timeout, Events) :-
    H = soccer_env(Inner, IH, St),
    Inner:env_wait(IH, Timeout, Events0),
    install_params(Events0, St),
    soccer_events(Events0, Events1),
    new_kicks(Events1, St, Events2),
    beliefs(Events2, St, Events).

%   The latest world in Events, as an observation, updates the beliefs;
%   their set/2 events follow the world's.
beliefs(Events, St, Out) :-
    (   world_observation(Events, Obs)
    ->  arg(3, St, Bel0),
        belief_observe(Bel0, Obs, Bel1),
        nb_setarg(3, St, Bel1),
        Bel1 = bel(_, B),
        findall(set(oppBelief(O), Bel), member(O-Bel, B), Sets),
        append(Events, Sets, Out)
    ;   Out = Events
    ).

%   The cycle is the world's own (the snapshot may be newer than the
%   batch's last time(C)).
world_observation(Events, Obs) :-
    reverse(Events, Rev),                      % the latest value of each
    memberchk(set(ballPos, decay(BP, BV, C, _)), Rev),
    findall(Id, member(set(playerPos(Id), _), Rev), Ids0),
    sort(Ids0, Ids),
    findall(p(Id, P, V, K),
            ( member(Id, Ids),
              memberchk(set(playerPos(Id), decay(P, V, _, _)), Rev),
              ( memberchk(set(kickable(Id), K0), Rev) -> K = K0 ; K = false ) ),
            Ps),
    Ps \== [],
    observation(C, ball(BP, BV), Ps, Obs).

%   A player dribbling or holding the ball kicks it every cycle; only a new
%   kicker is news for the domain (lastKicker).
new_kicks([], _, []).
new_kicks([E|Es], St, Out) :-
    (   E = exog(ballKicked(P))
    ->  (   arg(2, St, P)
        ->  Out = Out1
        ;   nb_setarg(2, St, P),
            Out = [E|Out1]
        )
    ;   Out = [E|Out1]
    ),
    new_kicks(Es, St, Out1).

%   The first full state (a world with players) carries the server's
%   parameters the body received: the models take the server's physics.
install_params(Events, St) :-
    (   arg(1, St, false),
        member(set(world, W), Events),
        is_dict(W),
        get_dict(players, W, Ps), Ps \== []
    ->  use_server_params(W.params),
        nb_setarg(1, St, true)
    ;   true
    ).
