:- module(soccer_world,
          [ soccer_events/2,    % +TransportEvents, -SoccerEvents
            world_updates//1    % +WorldDict
          ]).
:- use_module(library(apply)).

/** <module> The soccer vocabulary of the world the basic agent reports

The blackboard environment (agent_cpp/prolog/blackboard_env.pl) reports
the body's world as `set(world, Dict)` and the body's happenings under
the body's own names. This module says what they are in the soccer
domain (soccer.pl, docs/ENVIRONMENT.md "The soccer environment's
vocabulary"):

| transport event | soccer events |
|---|---|
| `exog(playmode(PM))` | `exog(changePlaymode(PM))` |
| `exog(pass_received(P))` | `exog(passReceived(P))` |
| `exog(ball_kicked(P))` | `exog(ballKicked(P))` |
| `set(world, W)` | `set(ballPos, decay(P, V, C, BallDecay))`, per player `set(playerPos(P), decay(..., PlayerDecay))`, `set(playerDir(P), D)`, `set(kickable(P), B)`, `set(ballOwner(P), B)`, then `set(score, [Own, Opp])` |

Every other event is passed on unchanged.
*/

%!  soccer_events(+Events, -SoccerEvents) is det.
soccer_events(Events, Out) :-
    foldl(soccer_event, Events, Out, []).

soccer_event(exog(playmode(PM))) --> !, [exog(changePlaymode(PM))].
soccer_event(exog(pass_received(P))) --> !, [exog(passReceived(P))].
soccer_event(exog(ball_kicked(P))) --> !, [exog(ballKicked(P))].
soccer_event(set(world, W)) --> { is_dict(W) }, !, world_updates(W).
soccer_event(E) --> [E].

%!  world_updates(+World:dict)// is det.
%
%   The `set(F, V)` events of one world snapshot of bb_world/2 (nothing
%   before the first full state).
world_updates(W) -->
    { W.cycle >= 0 },
    !,
    { C = W.cycle,
      BD = W.params.ball_decay,
      PD = W.params.player_decay },
    (   { W.ball.valid == true }
    ->  [ set(ballPos, decay(W.ball.pos, W.ball.vel, C, BD)) ]
    ;   []
    ),
    player_updates(W.players, C, PD),
    [ set(score, W.score) ].
world_updates(_) --> [].

player_updates([], _, _) --> [].
player_updates([P|Ps], C, PD) -->
    { Id = P.id },
    [ set(playerPos(Id), decay(P.pos, P.vel, C, PD)),
      set(playerDir(Id), P.body),
      set(kickable(Id), P.kickable),
      set(ballOwner(Id), P.ball_owner)
    ],
    player_updates(Ps, C, PD).
