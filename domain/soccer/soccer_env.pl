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

:- multifile prolog:message//1.
prolog:message(soccer_env(no_world_yet)) -->
    [ 'soccer_env: no full world state from the body yet; starting without it' ].

/** <module> The soccer agent's environment: the blackboard, as the domain speaks it

An environment (docs/ENVIRONMENT.md) that wraps another one, by default the
blackboard environment of agent_cpp/ (`blackboard_env`), and adapts it to
the soccer domain (`soccer.pl`):

  - the paper's pass modes (`pass_NORMAL`, `pass_SLOW`, `pass_FAST`) are
    given to the basic agent's directPass by its own names (`normal`,
    `slow`, `fast`);
  - the world the body already had when the controller attached (its
    events of those cycles went to no controller) is reported once, on the
    first wait: `time(C)`, `exog(changePlaymode(PM))` and the world updates
    of the latest snapshot;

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
mutable record `st(SnapshotSent, LastKicker, bel(LastObservation,
Beliefs))` changed with nb_setarg/3.
*/

%!  env_open(+Options, -Handle) is det.
%
%   Options: inner(Module) (default `blackboard_env`), world_timeout(Seconds)
%   (how long to wait for the body's first full state, default 10), and the
%   inner environment's own options (agent(A), ...), passed on.

env_open(Options, soccer_env(Inner, IH, st(false, none, bel(none, [])))) :-
    option(inner(Inner), Options, blackboard_env),
    Inner:env_open(Options, IH),
    option(world_timeout(WT), Options, 10),
    await_world(Inner, IH, WT).

%   The controller starts on the body's world, not before it: the program's
%   first step then sees the same world (play mode, positions) whichever
%   process happened to start first.
await_world(Inner, IH, Timeout) :-
    get_time(T0),
    Deadline is T0 + Timeout,
    await_world_(Inner, IH, Deadline).

await_world_(Inner, IH, Deadline) :-
    (   \+ snapshot_events(Inner, IH, _)
    ->  get_time(Now),
        (   Inner \== blackboard_env
        ->  true                                   % no body: nothing to wait for
        ;   Now >= Deadline
        ->  print_message(warning, soccer_env(no_world_yet))
        ;   sleep(0.01),
            await_world_(Inner, IH, Deadline)
        )
    ;   true
    ).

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
body_action(A, A).

pass_mode(pass_NORMAL, normal).
pass_mode(pass_SLOW, slow).
pass_mode(pass_FAST, fast).

%!  env_wait(+Handle, +Timeout, -Events) is det.
env_wait(H, Timeout, Events) :-
    H = soccer_env(Inner, IH, St),
    Inner:env_wait(IH, Timeout, Events0),
    initial_mode(H, Events0, Events1),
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

%   Until the first world update: the world the body already has, and the
%   server's parameters the body received (soccer_models:use_server_params/1). The
%   body's events from before this controller attached (the first cycles,
%   the first play mode) were meant for no controller; the snapshot gives
%   the same updates.
initial_mode(soccer_env(Inner, IH, St), Events0, Events) :-
    (   arg(1, St, false)
    ->  (   snapshot_events(Inner, IH, Snap)
        ->  nb_setarg(1, St, true),
            append(Snap, Events0, Events)
        ;   memberchk(time(_), Events0)
        ->  nb_setarg(1, St, true),
            Events = Events0
        ;   Events = Events0
        )
    ;   Events = Events0
    ).

snapshot_events(blackboard_env, bb_env(BB, _), [time(C)|Events]) :- !,
    catch(blackboard:bb_world(BB, W), _, fail),
    C = W.cycle,
    C >= 0,
    get_dict(players, W, Ps), Ps \== [],      % a full state has arrived
    use_server_params(W.params),               % the models take the server's physics
    (   get_dict(playmode, W, PM), PM \== unknown
    ->  Events = [exog(changePlaymode(PM))|Ups]
    ;   Events = Ups
    ),
    blackboard_env:world_updates(W, Ups, []).
snapshot_events(_, _, _) :- fail.
