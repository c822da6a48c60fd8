:- module(soccer_fixtures,
          [ world/2,            % ?Name, -Facts
            world_updates/2,    % +Name, -Updates
            world_script/2      % +Name, -Script
          ]).
:- use_module(library(apply)).

/** <module> Start situations for the soccer domain's tests

Each world is a list of `Fluent = Value` facts as the world model reports
them at cycle 0 (players and ball at rest). world_updates/2 gives them as
state updates (for projections), world_script/2 as the simulated
environment's script (for on-line runs).
*/

%!  world(?Name, -Facts) is nondet.
%
%   figure8: the paper's Figure 8/9 situation: Player 2 with the ball, the
%   opponent right in front of it, Player 3 free to the side.

world(figure8,
      [ ball = [-27.6, -2.33],
        player(2) = [-28.34, -2.33],
        player(3) = [-23.27, -11.44],
        player(opp(1)) = [-24.5, -2.0],
        kickable(2) = true ]).
%   figure8 with a second opponent standing on the free position behind
%   the first one.
world(figure8_blocked,
      [ ball = [-27.6, -2.33],
        player(2) = [-28.34, -2.33],
        player(3) = [-23.27, -11.44],
        player(opp(1)) = [-24.5, -2.0],
        player(opp(2)) = [-17.5, -2.5],
        kickable(2) = true ]).
%   A 15 m pass along the x axis with one opponent D metres beside the
%   middle of the pass way.
world(side_opponent(D),
      [ ball = [0.5, 0.0],
        player(2) = [0.0, 0.0],
        player(3) = [15.0, 0.0],
        player(opp(1)) = [7.0, D],
        kickable(2) = true ]).
%   The same pass with the opponent 4 m beside the receiver: the race for
%   the ball is close.
world(near_receiver,
      [ ball = [0.5, 0.0],
        player(2) = [0.0, 0.0],
        player(3) = [15.0, 0.0],
        player(opp(1)) = [14.0, 4.0],
        kickable(2) = true ]).
%   A 15 m pass along the x axis with an opponent standing in its lane.
world(lane_blocked,
      [ ball = [0.5, 0.0],
        player(2) = [0.0, 0.0],
        player(3) = [15.0, 0.0],
        player(opp(1)) = [7.5, 0.3],
        kickable(2) = true ]).
%   A pass from 2 on its way to 3, 1.5 m out: 2 is nearer the ball, 3
%   gets to it first.
world(pass_under_way,
      [ ball_moving = [1.5, 0.0]-[1.5, 0.0],
        player(2) = [0.0, 0.0],
        player(3) = [15.0, 0.0],
        player(opp(1)) = [7.0, 20.0] ]).
%   Player 2 holds the ball, one opponent D metres in front of it.
world(holder_faced(D),
      [ ball = [0.5, 0.0],
        player(2) = [0.0, 0.0],
        player(3) = [0.0, -15.0],
        player(opp(1)) = [X, 0.0],
        kickable(2) = true ]) :-
    X is 0.5 + D.
%   Player 2 with the ball 14 m in front of the goal, the goalie near the
%   left post.
world(goal_chance,
      [ ball = [38.6, 0.0],
        player(2) = [38.0, 0.0],
        player(3) = [30.0, -10.0],
        player(opp(1)) = [51.5, 3.0],
        kickable(2) = true ]).

%!  world_updates(+Name, -Updates) is det.
world_updates(Name, [playmode = play_on|Ups]) :-
    world(Name, Facts),
    maplist(update, Facts, Ups).

update(ball = P, ballPos = decay(P, [0.0, 0.0], 0, 0.94)).
update(ball_moving = P-V, ballPos = decay(P, V, 0, 0.94)).
update(player(X) = P, playerPos(X) = decay(P, [0.0, 0.0], 0, 0.4)).
update(kickable(X) = B, kickable(X) = B).

%!  world_script(+Name, -Script) is det.
world_script(Name, [end_time(60)|Script]) :-
    world_updates(Name, Ups),
    maplist([F = V, at(0, set(F, V))]>>true, Ups, Script).
