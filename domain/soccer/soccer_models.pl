:- module(soccer_models,
          [ soccer_param/2,             % ?Name, ?Value
            server_param/2,             % +Name, -Value
            use_server_params/1,        % +Params:dict
            vec_add/3,                  % +A, +B, -C
            vec_sub/3,                  % +A, +B, -C
            vec_scale/3,                % +K, +A, -C
            vec_norm/2,                 % +A, -Norm
            vec_dist/3,                 % +A, +B, -Dist
            vec_unit/2,                 % +A, -Unit
            vec_dir/2,                  % +A, -Degrees
            angle_off/3,                % +Degrees1, +Degrees2, -Off
            decay_at/4,                 % +DecayModel, +T, -Pos, -Vel
            dash_distance/2,            % +Cycles, -Metres
            run_at/3,                   % +RunModel, +T, -Pos
            run_cycles/2,               % +Metres, -Cycles
            run_by_at/3,                % +RunByModel, +T, -Pos
            dash_distance_v/3,          % +Cycles, +Speed0, -Metres
            dash_at/3,                  % +DashModel, +T, -Pos
            chase/7,                    % +Pos, +Vel, +Scale, +BallModel, +Start, -T, -BallPos
            cap_speed/2,                % +Vel, -Capped
            toward_goal/3,              % +From, +Metres, -Point
            opp_goal/1,                 % -Point
            race_win_probability/2,     % +Margin, -P
            kick_cycles/4,              % +Kicker, +Ball, +Target, -Cycles
            kick_cycles/6,              % +Kicker, +BodyDir, +Ball, +Target, +Speed, -Cycles
            kick_reach/4,               % +Kicker, +BodyDir, +Ball, -Speed
            pass_speed/3,               % +Dist, +EndSpeed, -Speed
            pass_velocity/4,            % +From, +To, +EndSpeed, -Vel
            pass_end_speed/2,           % ?Mode, ?EndSpeed
            ball_arrival/6,             % +BallModel, +Now, +Target, +Radius, -T, -Pos
            opponent_model/4,           % ?Model, -Reaction, -Reach, -Speed
            intercept_point/6,          % +Model, +OppPos, +BallModel, +Now, -T, -Pos
            intercept_point_after/6,    % +From, +Delay, +BallModel, +Now, -T, -Pos
            turn_around/4,              % +Vel, +Off, -Turns, -Drift
            segment_dist/4,             % +A, +B, +P, -Dist
            goal_target/3,              % +Ball, +Opponents, -Target
            goalie_guard_point/3,       % +Ball, +Target, -Point
            free_space/3,               % +OwnPos, +OppPos, -Pos
            free_space/5,               % +Ball, +Own, +Partner, +Opp, -Pos
            press_point/2,              % +Ball, -Point
            clamp_to_field/2            % +Pos, -Clamped
          ]).
:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

/** <module> Low-level models of the soccer server's motion

The numbers and closed forms the soccer domain (`soccer.pl`) uses to
predict what the server will do. Every prediction follows rcssserver's
per-cycle motion (docs/SIM.md, "Physics and referee"; the values of
`sim/`'s ServerParams):

  - the ball: after k whole cycles from a kick at `P0` with velocity `V0`
    it is at `P0 + V0 (1 - 0.94^k) / 0.06`; a ball that must arrive at
    distance `D` with speed `E` therefore needs the initial speed
    `E + 0.06 D` (the closed form of pass_speed/3);
  - a player dashing at full power from rest: acceleration 0.6 m/cycle²,
    decay 0.4, so the distance covered after `n` cycles is
    `n - (2/3)(1 - 0.4^n)` (dash_distance/2), settling at 1 m/cycle.

Positions are `[X,Y]` lists in metres, in the team's own coordinates (own
goal at x = -52.5, the opponent's goal at x = +52.5); times are server
cycles. All predicates take values and return values; the one input they
share is the server's parameters (server_param/2), which the body received
in `(server_param ...)` and the controller installs once, before the game
(use_server_params/1), so a scenario that changes the server's physics
changes every model with it. The numbers above are rcssserver's defaults.

@see soccer.pl for the domain that calls these from `prolog/1` escapes.
*/

%!  use_server_params(+Params:dict) is det.
%
%   Make Params (rcssserver names, e.g. `_{ball_decay: 0.9}`) the server's
%   parameters the models use; a name not in Params keeps rcssserver's
%   default. They are a fact of the run, fixed before the game starts,
%   read by nearly every model: a process-wide table rather than an
%   argument threaded through every model and every interpreter hook that
%   calls one.

:- dynamic server_param_in_force/2.

use_server_params(Params) :-
    must_be(dict, Params),
    findall(K-V, ( get_dict(K, Params, V), default_server_param(K, _) ), KVs),
    forall(member(_-V, KVs), must_be(number, V)),
    retractall(server_param_in_force(_, _)),
    forall(member(K-V, KVs), assertz(server_param_in_force(K, V))),
    refresh_params.

%!  server_param(+Name, -Value) is semidet.
%
%   The server's parameter Name in force: installed by use_server_params/1
%   or rcssserver's default.

server_param(Name, V) :-
    (   server_param_in_force(Name, V0)
    ->  V = V0
    ;   default_server_param(Name, V)
    ).

default_server_param(ball_decay, 0.94).
default_server_param(player_decay, 0.4).
default_server_param(ball_size, 0.085).
default_server_param(player_size, 0.3).
default_server_param(kickable_margin, 0.7).
default_server_param(ball_speed_max, 3.0).
default_server_param(ball_accel_max, 2.7).
default_server_param(kick_power_rate, 0.027).
default_server_param(max_power, 100.0).
default_server_param(player_speed_max, 1.05).
default_server_param(player_accel_max, 1.0).
default_server_param(dash_power_rate, 0.006).
default_server_param(inertia_moment, 5.0).
default_server_param(maxmoment, 180.0).
default_server_param(max_dash_power, 100.0).
default_server_param(catchable_area_l, 1.2).
default_server_param(pitch_length, 105.0).
default_server_param(pitch_width, 68.0).
default_server_param(goal_width, 14.02).

%!  soccer_param(?Name, ?Value) is nondet.
%
%   The quantities the models use: the server's parameters and what
%   follows from them, and the domain's own constants. They are computed
%   once from the parameters in force (derived_param/2) and looked up by
%   name: the models ask for them some hundred thousand times a decision.

:- dynamic param_in_force/2.

soccer_param(Name, V) :- param_in_force(Name, V).

refresh_params :-
    retractall(param_in_force(_, _)),
    forall(derived_param(N, V), assertz(param_in_force(N, V))).

:- initialization(refresh_params).

derived_param(ball_decay, V) :- server_param(ball_decay, V).
derived_param(player_decay, V) :- server_param(player_decay, V).
derived_param(ball_speed_max, V) :- server_param(ball_speed_max, V).
derived_param(ball_accel_max, V) :- server_param(ball_accel_max, V).
derived_param(player_speed_max, V) :- server_param(player_speed_max, V).
derived_param(player_accel, V) :-           % a full-power dash
    server_param(max_dash_power, P), server_param(dash_power_rate, R),
    server_param(player_accel_max, M),
    V is min(M, P * R).
derived_param(dash_power_rate, V) :- server_param(dash_power_rate, V).
derived_param(inertia_moment, V) :- server_param(inertia_moment, V).
derived_param(max_moment, V) :- server_param(maxmoment, V).
derived_param(kickable_distance, V) :-
    server_param(player_size, P), server_param(ball_size, B), server_param(kickable_margin, K),
    V is P + B + K.
derived_param(pitch_half_length, V) :- server_param(pitch_length, L), V is L / 2.
derived_param(pitch_half_width, V) :- server_param(pitch_width, W), V is W / 2.
derived_param(goal_half_width, V) :- server_param(goal_width, W), V is W / 2.
derived_param(max_kick_speed, V) :- server_param(ball_speed_max, V).   % the basic agent kicks up to it
derived_param(shot_speed, V) :-             % a goal shot: a placing kick, then the shot
    server_param(ball_speed_max, M), V is 0.85 * M.
derived_param(shot_delay, 3).               % cycles from the decision to the shot
derived_param(catch_reach, V) :-            % a goalie catches within 0.95 catchable_area_l
    server_param(catchable_area_l, L), V is 0.95 * L.
derived_param(goalie_guard_radius, 2.0).    % the goalie guards 2 m in front of its goal
derived_param(kick_delay, 1).               % cycles from the decision to the kick
derived_param(return_end_speed, 0.8).       % Figure 5: kickTo(..., freePos, 0.8)
derived_param(return_lead, 4.0).            % pass back when Own is this near freePos
derived_param(press_distance, 5.0).         % an opponent presses the ball holder at 5 m
derived_param(hold_distance, V) :-          % holdBall: midway in the kickable area
    server_param(player_size, P), server_param(ball_size, B),
    derived_param(kickable_distance, K),
    V is (P + B + K) / 2.
derived_param(kick_reliability, 0.92).      % a kick goes as projected (soccer.pl: kick_reliability/3)
derived_param(race_bias, 0.0).              % race_win_probability/2: a tie is even
derived_param(race_scale, 0.8).             % ... and one cycle of margin is 78 %
derived_param(support_reach, 4.0).          % a teammate gets open within 4 m while the ball is held
derived_param(support_gain, 1.0).           % ... if its lane gains 1 m of clearance
derived_param(held_ball_approach, 0.4).     % m/cycle an interceptor closes in on a ball kicked
                                            % about: it turns after it, then dashes (the suite's
                                            % logs: median 0.38-0.50 from 1.2-10 m, 275 cycles)
derived_param(held_ball_approach_fast, 0.75). % ... its runs over a hold's 6 cycles, in three
derived_param(held_ball_approach_mid, 0.55). % speeds: fast (a ball held still: it runs straight
derived_param(held_ball_approach_slow, 0.3). % in), middling, slow (re-aiming after a ball kicked
derived_param(held_ball_fast_share, 0.4).   % about), their shares fitted to the holds three
derived_param(held_ball_mid_share, 0.35).   % suites kept with an interceptor 2-8 m off (165
                                            % holds: kept 21 % from 2-3.5 m, 47 % from 3.5-4.5,
                                            % 76 % from 4.5-5, 91 % from 5-6; the model: 0-25,
                                            % 25-60, 60-100, 100)
derived_param(dribble_length, 7.0).         % a dribble's kick aims 7 m ahead of the ball,
derived_param(dribble_end_speed, 0.3).      % to arrive slowly (the holder runs onto it
                                            % after about 3 m, as the body's dribble does),
derived_param(dribble_clearance, 2.0).      % on a way 2 m clear of every opponent

%!  opp_goal(-Point) is det.
%
%   The centre of the goal the opponents defend.

opp_goal([X, 0.0]) :- soccer_param(pitch_half_length, X).

%   vector helpers ------------------------------------------------------

%!  vec_add(+A, +B, -C) is det.
%!  vec_sub(+A, +B, -C) is det.
%!  vec_scale(+K, +A, -C) is det.
%!  vec_norm(+A, -Norm) is det.
%!  vec_dist(+A, +B, -Dist) is det.
%
%   2D vector arithmetic on `[X,Y]` lists.

vec_add([X1,Y1], [X2,Y2], [X,Y]) :- X is X1+X2, Y is Y1+Y2.
vec_sub([X1,Y1], [X2,Y2], [X,Y]) :- X is X1-X2, Y is Y1-Y2.
vec_scale(K, [X1,Y1], [X,Y]) :- X is K*X1, Y is K*Y1.
vec_norm([X,Y], N) :- N is sqrt(X*X+Y*Y).
vec_dist(A, B, D) :- vec_sub(A, B, V), vec_norm(V, D).

%!  segment_dist(+A, +B, +P, -Dist) is det.
%
%   Distance of point P from the segment A-B.

segment_dist(A, B, P, D) :-
    vec_sub(B, A, AB),
    vec_sub(P, A, AP),
    AB = [X1,Y1], AP = [X2,Y2],
    L2 is X1*X1 + Y1*Y1,
    (   L2 < 1.0e-12
    ->  vec_norm(AP, D)
    ;   T is max(0.0, min(1.0, (X1*X2 + Y1*Y2)/L2)),
        vec_scale(T, AB, Off),
        vec_add(A, Off, Q),
        vec_dist(P, Q, D)
    ).

%!  vec_dir(+A, -Degrees) is det.
%
%   The direction of A in degrees, (-180, 180], as the server measures a
%   body direction.

vec_dir([X, Y], D) :- D is atan2(Y, X) * 180 / pi.

%!  angle_off(+A, +B, -Off) is det.
%
%   How far the directions A and B (degrees) lie apart, in [0, 180].

angle_off(A, B, Off) :-
    D is A - B,
    Off is abs(D - 360 * round(D / 360)).

%!  vec_unit(+A, -Unit) is det.
%
%   A scaled to length 1; `[0,0]` stays `[0,0]`.

vec_unit(A, U) :-
    vec_norm(A, N),
    (   N < 1.0e-9
    ->  U = [0.0, 0.0]
    ;   K is 1/N, vec_scale(K, A, U)
    ).

%   ball -----------------------------------------------------------------

%!  decay_at(+Model, +T, -Pos, -Vel) is det.
%
%   Position and velocity at time T of `decay(P0, V0, T0, D)`: after
%   k = floor(T - T0) whole cycles (none before T0).

decay_at(decay(P0, V0, T0, D), T, Pos, Vel) :-
    K is max(0, floor(T - T0 + 1.0e-9)),
    DK is D**K,
    F is (1 - DK)/(1 - D),
    vec_scale(F, V0, Off),
    vec_add(P0, Off, Pos),
    vec_scale(DK, V0, Vel).

%!  pass_speed(+Dist, +EndSpeed, -Speed) is det.
%
%   The initial speed of a ball that covers Dist metres and arrives with
%   EndSpeed m/cycle: the decay model gives Speed - EndSpeed = 0.06 Dist.
%   Capped at the speed one kick gives (max_kick_speed).

pass_speed(Dist, End, Speed) :-
    soccer_param(ball_decay, D),
    soccer_param(max_kick_speed, Max),
    Speed is min(Max, End + (1-D)*Dist).

%!  pass_velocity(+From, +To, +EndSpeed, -Vel) is det.
%
%   The kick velocity from From towards To that arrives with EndSpeed.

pass_velocity(From, To, End, Vel) :-
    vec_sub(To, From, V),
    vec_norm(V, Dist),
    pass_speed(Dist, End, S),
    vec_unit(V, U),
    vec_scale(S, U, Vel).

%!  pass_end_speed(?Mode, ?EndSpeed) is nondet.
%
%   The speed (m/cycle) at which a pass of this mode arrives: the modes of
%   the basic agent's directPass.

pass_end_speed(pass_NORMAL, 1.0).
pass_end_speed(pass_FAST, 1.6).
pass_end_speed(pass_SLOW, 0.6).

%!  ball_arrival(+BallModel, +Now, +Target, +Radius, -T, -Pos) is semidet.
%
%   The first cycle T >= Now at which the ball of BallModel is within
%   Radius of Target, and the ball's position then. Fails when the ball
%   stops (or 200 cycles pass) before.

ball_arrival(Model, Now, Target, Radius, T, Pos) :-
    T0 is ceiling(Now - 1.0e-9),
    Tmax is T0 + 200,
    between(T0, Tmax, T),
    decay_at(Model, T, Pos, _),
    vec_dist(Pos, Target, Dist),
    Dist =< Radius,
    !.

%   players ---------------------------------------------------------------

%!  dash_distance(+Cycles, -Metres) is det.
%
%   Distance a player covers in Cycles cycles of dash 100 from rest:
%   the per-cycle movement is 1 - 0.4^i, so the sum is
%   n - (2/3)(1 - 0.4^n).

dash_distance(N, 0.0) :- N =< 0, !.
dash_distance(N, M) :-
    soccer_param(player_decay, D),
    soccer_param(player_accel, A),
    Vmax is A/(1-D),                       % 1.0 m/cycle
    M is Vmax*(N - D*(1 - D**N)/(1-D)).

%!  run_cycles(+Metres, -Cycles) is det.
%
%   The number of whole cycles a player needs to run Metres from rest.

run_cycles(M, 0) :- M =< 1.0e-9, !.
run_cycles(M, N) :-
    N0 is max(1, ceiling(M)),
    run_cycles_(N0, M, N).

run_cycles_(N, M, N) :- dash_distance(N, D), D >= M - 1.0e-9, !.
run_cycles_(N0, M, N) :- N1 is N0+1, run_cycles_(N1, M, N).

%!  run_at(+Model, +T, -Pos) is det.
%
%   Position at time T of `run(P0, Target, Delay, T0)`: a player at P0 that
%   starts to run at full speed towards Target at time T0 + Delay (after
%   turning) and stops there.

run_at(run(P0, Target, Delay, T0), T, Pos) :-
    dash_at(dash(P0, 0.0, Target, Delay, T0), T, Pos).

%!  turn_around(+Vel, +Off, -Turns, -Drift) is det.
%
%   The turns the server needs for a player moving with Vel (as the server
%   reports it, after this cycle's decay) to face a point Off degrees away
%   from its body, and how far it moves on meanwhile. A turn turns by at
%   most `maxmoment / (1 + inertia_moment * speed)` degrees while the
%   velocity decays, so a runner at full speed (0.4 m/cycle after decay)
%   needs three turns to face back, 60, 100 and the last 20 degrees, and
%   drifts on 0.6 m; a player at rest needs one. Within 10 degrees no turn
%   is needed (run_at/3's runs start from such a heading).

turn_around(Vel, Off, Turns, Drift) :-
    soccer_param(player_decay, D),
    soccer_param(inertia_moment, I),
    soccer_param(max_moment, M),
    turn_around_(Off, Vel, D, I, M, 0, Turns, [0.0, 0.0], Drift).

turn_around_(Off, _, _, _, _, K, K, Drift, Drift) :-
    ( Off =< 10 ; K >= 6 ), !.
turn_around_(Off, V, D, I, M, K0, K, Drift0, Drift) :-
    vec_norm(V, S),
    Off1 is Off - M / (1 + I * S),
    vec_add(Drift0, V, Drift1),
    vec_scale(D, V, V1),
    K1 is K0 + 1,
    turn_around_(Off1, V1, D, I, M, K1, K, Drift1, Drift).

%!  dash_distance_v(+Cycles, +Speed0, -Metres) is det.
%
%   Distance a player covers in Cycles cycles of dash 100 towards a point
%   when its velocity towards it is Speed0 now (as the server reports it,
%   after this cycle's decay): the movement of cycle k is
%   1 - (0.4 - Speed0) 0.4^(k-1) / 0.6 (Speed0 + 0.6 in the first), so
%   the sum is n - (0.4 - Speed0)(1 - 0.4^n)/0.6. From rest this is
%   dash_distance/2.

dash_distance_v(N, _, 0.0) :- N =< 0, !.
dash_distance_v(N, V0, M) :-
    soccer_param(player_decay, D),
    soccer_param(player_accel, A),
    Vmax is A/(1-D),
    U is min(D*Vmax, V0),
    M is Vmax*N - (D*Vmax - U)*(1 - D**N)/(1 - D).

%!  dash_at(+Model, +T, -Pos) is det.
%
%   Position at time T of `dash(P0, Speed0, Target, Delay, T0)`: a player
%   at P0 moving towards Target at Speed0 (its reported velocity's part in
%   that direction) that dashes at full power towards Target from T0 +
%   Delay on (it turns first when Delay is 1) and stops there.

dash_at(dash(P0, V0, Target, Delay, T0), T, Pos) :-
    N is max(0, floor(T - T0 - Delay + 1.0e-9)),
    (   ( Delay > 0 ; V0 =:= 0 )
    ->  dash_distance(N, M)                  % from rest (after turning)
    ;   dash_distance_v(N, V0, M)
    ),
    dash_to(P0, Target, M, Pos).

dash_to(P0, Target, M, Pos) :-
    vec_sub(Target, P0, V),
    vec_norm(V, Dist),
    (   M >= Dist
    ->  Pos = Target
    ;   vec_unit(V, Un),
        vec_scale(M, Un, Off),
        vec_add(P0, Off, Pos)
    ).

%!  chase(+Pos, +Vel, +Scale, +Ball, +Start, -T, -BallPos) is semidet.
%
%   The first cycle T at which a player chasing the ball as the server's
%   intercepting bots do comes within the kickable distance of it, and
%   where the ball is then. Such a player re-aims every cycle at the first
%   point of the ball's way it believes it can reach running at 95 % of
%   the maximal speed at once (less a cycle to turn when the point is more
%   than 20 degrees off), and moves by the server's dash (Scale of full
%   power) and decay. It turns instead of dashing when its body points
%   more than 8 degrees (or the angle of 0.3 m at the point) away from the
%   point; it faces the way it moves, or the ball when it stands.
%   Optimistic aims make it slower than an optimal interceptor
%   (intercept_point/6). Fails after 40 cycles.

chase(P0, V0, Scale, Ball, Start, T, Pos) :-
    T0 is ceiling(Start - 1.0e-9),
    decay_at(Ball, T0, B0, _),
    (   vec_norm(V0, S0), S0 >= 0.1 -> vec_unit(V0, Dir0)
    ;   vec_sub(B0, P0, ToB), vec_unit(ToB, Dir0)
    ),
    chase_(0, T0, 1, P0, V0, Dir0, Scale, Ball, T, Pos).

chase_(K, T0, J0, P, V, Dir, Scale, Ball, T, Pos) :-
    K =< 40,
    Tk is T0 + K,
    decay_at(Ball, Tk, B, _),
    soccer_param(kickable_distance, R),
    (   vec_dist(P, B, D), D =< R
    ->  T = Tk, Pos = B
    ;   chase_aim(P, V, Ball, Tk, J0, J, Aim),
        vec_sub(Aim, P, To),
        vec_norm(To, DA),
        vec_unit(To, U),
        (   off_heading(Dir, U, DA)
        ->  Acc = [0.0, 0.0], Dir1 = U                 % a turn: no dash this cycle
        ;   soccer_param(player_accel, A0), A is A0 * Scale, vec_scale(A, U, Acc), Dir1 = U
        ),
        vec_add(V, Acc, V1a),
        cap_speed(V1a, V1),
        vec_add(P, V1, P1),
        soccer_param(player_decay, Dec),
        vec_scale(Dec, V1, V2),
        K1 is K + 1,
        J1 is max(1, J - 2),                 % the aim moves little from cycle to cycle
        chase_(K1, T0, J1, P1, V2, Dir1, Scale, Ball, T, Pos)
    ).

%   The body is off the way to a point at distance D (go_to_point's rule).
off_heading([DX, DY], [UX, UY], D) :-
    D > 0.3,
    Cos is max(-1.0, min(1.0, DX*UX + DY*UY)),
    Angle is acos(Cos) * 180 / pi,
    Allowed is max(8.0, atan2(0.3, D) * 180 / pi),
    Angle > Allowed.

%   A player moving slower than 0.1 m/cycle is taken to face its point.
turn_needed(V, [UX, UY]) :-
    vec_norm(V, S), S >= 0.1,
    V = [VX, VY],
    Cos is (VX*UX + VY*UY) / S,
    Cos < cos(20 * pi / 180).

chase_aim(P, V, Ball, Tk, J0, J, Aim) :-
    soccer_param(kickable_distance, R),
    soccer_param(player_speed_max, Speed),
    (   between(J0, 60, J),
        Tj is Tk + J,
        decay_at(Ball, Tj, B, _),
        vec_sub(B, P, To),
        vec_norm(To, D),
        vec_unit(To, U),
        ( turn_needed(V, U), D > 0.8*R -> Turn = 1 ; Turn = 0 ),
        max(0.0, D - 0.8*R) =< (J - Turn) * Speed * 0.95
    ->  Aim = B
    ;   J = 60, decay_at(Ball, Tk + 60, Aim, _)
    ).

%!  cap_speed(+Vel, -Capped) is det.
%
%   Vel capped at the player's maximal speed (player_speed_max).

cap_speed(V, C) :-
    soccer_param(player_speed_max, Max),
    vec_norm(V, N),
    (   N > Max -> K is Max / N, vec_scale(K, V, C) ; C = V ).

%!  run_by_at(+Model, +T, -Pos) is det.
%
%   Position at time T of `run_by(P0, Target, T0, TArr)`: at Target at
%   TArr, in equal steps at whole cycles from P0, setting off at T0 or, if
%   it needs less than the time until TArr at 1 m/cycle, as late as that
%   allows (so a late runner does not cross the ball's way early).

run_by_at(run_by(P0, Target, T0, TArr), T, Pos) :-
    vec_sub(Target, P0, V),
    vec_norm(V, Dist),
    Start is max(T0, TArr - max(1, ceiling(Dist))),   % late: it sets off late
    K is max(0, floor(T - Start + 1.0e-9)),
    N is max(1, TArr - Start),
    F is min(1.0, K / N),
    vec_scale(F, V, Off),
    vec_add(P0, Off, Pos).

%!  race_win_probability(+Margin, -P) is det.
%
%   The probability that an opponent whose model reaches a rolling ball
%   Margin cycles before its receiver (negative: after) gets it first,
%   under the server's noise: a logistic in the margin,
%   1 / (1 + exp(-(Margin - race_bias) / race_scale)). A tie is even.

race_win_probability(Margin0, P) :-
    Margin is Margin0,
    soccer_param(race_bias, B),
    soccer_param(race_scale, S),
    P is 1 / (1 + exp(-(Margin - B) / S)).

%!  kick_cycles(+Kicker, +Ball, +Target, -Cycles) is det.
%
%   The kicks the basic agent's kickTo needs to send the ball at Ball to
%   Target: one when the ball lies within 90 degrees of the target's
%   direction seen from the kicker (it leaves without touching the
%   player), two (a placing kick first) when it lies behind.

kick_cycles(Kicker, Ball, Target, K) :-
    vec_sub(Ball, Kicker, A),
    vec_sub(Target, Kicker, B),
    A = [AX, AY], B = [BX, BY],
    (   AX*BX + AY*BY >= 0 -> K = 1 ; K = 2 ).

%!  kick_cycles(+Kicker, +BodyDir, +Ball, +Target, +Speed, -Cycles) is det.
%
%   kick_cycles/4 for a kick that must give the ball Speed: when one kick
%   from where the ball lies cannot (kick_reach/4), the body places the
%   ball in front of the player first, and when not even a kick from there
%   can, it kicks a third time. BodyDir is the kicker's body direction in
%   degrees, or `none` when unknown (taken as 90 degrees off the ball).

kick_cycles(Kicker, Dir, Ball, Target, Speed, K) :-
    kick_cycles(Kicker, Ball, Target, K0),
    kick_reach(Kicker, Dir, Ball, Reach),
    (   Speed =< Reach + 1.0e-9
    ->  K = K0
    ;   placed_reach(Reach2),
        (   Speed =< Reach2 + 1.0e-9 -> K is max(K0, 2) ; K = 3 )
    ).

%!  kick_reach(+Kicker, +BodyDir, +Ball, -Speed) is det.
%
%   The largest speed one kick gives a ball at rest at Ball: rcssserver's
%   effective kick power, less the farther the ball is from the player's
%   edge and the farther it lies off the body direction.

kick_reach(Kicker, Dir, Ball, Speed) :-
    vec_sub(Ball, Kicker, Rel),
    vec_norm(Rel, Dist),
    (   Dir == none
    ->  Off = 90.0
    ;   vec_dir(Rel, A),
        angle_off(A, Dir, Off)
    ),
    kick_speed(Dist, Off, Speed).

%   A ball placed just in front of the player (0.1 m from its edge, the
%   body's placing kick) kicked straight ahead.
placed_reach(Speed) :-
    server_param(player_size, P), server_param(ball_size, B),
    kick_speed(P + B + 0.1, 0.0, Speed).

kick_speed(Dist, Off, Speed) :-
    server_param(player_size, P), server_param(ball_size, B),
    server_param(kickable_margin, M), server_param(kick_power_rate, R),
    server_param(max_power, Pow), server_param(ball_accel_max, AMax),
    Edge is max(0.0, Dist - P - B),
    Factor is max(0.0, 1 - 0.25 * Off / 180 - 0.25 * Edge / M),
    Speed is min(AMax, Pow * R * Factor).

%!  opponent_model(?Model, -Reaction, -Reach, -SpeedScale) is nondet.
%
%   The two opponent models of the paper's Figure 7. `1` is the
%   pessimistic one: the opponent reacts at once (one cycle to turn), runs
%   at full speed to the best interception point and controls the ball
%   within the kickable distance. `2` is the optimistic one: it reacts
%   three cycles late, runs at 80 % and must come within 0.8 m. `own` is
%   a teammate's receivePass (one cycle to react, stops the ball within
%   1 m).

opponent_model(1, 1, Reach, 1.0) :- soccer_param(kickable_distance, Reach).
opponent_model(2, 3, 0.8, 0.8).
opponent_model(own, 1, 1.0, 1.0).           % a teammate receiving a pass

%!  intercept_point(+Model, +OppPos, +BallModel, +Now, -T, -Pos) is semidet.
%
%   The first cycle T >= Now at which an opponent of Model starting at
%   OppPos at time Now can reach the ball, and the ball's position Pos
%   then. Fails when it cannot within 60 cycles or before the ball stops.

intercept_point(Model, OppPos, Ball, Now, T, Pos) :-
    opponent_model(Model, Reaction, Reach, Scale),
    intercept_point_(OppPos, Reaction, Reach, Scale, Ball, Now, T, Pos).

%!  intercept_point_after(+From, +Delay, +BallModel, +Now, -T, -Pos) is semidet.
%
%   intercept_point/6 for a teammate receiving a pass (`own`) that starts
%   to run from From only Delay cycles after Now (it turns first).

intercept_point_after(From, Delay, Ball, Now, T, Pos) :-
    opponent_model(own, _, Reach, Scale),
    intercept_point_(From, Delay, Reach, Scale, Ball, Now, T, Pos).

intercept_point_(OppPos, Reaction, Reach, Scale, Ball, Now, T, Pos) :-
    T0 is ceiling(Now - 1.0e-9),
    Tmax is T0 + 60,
    between(T0, Tmax, T),
    decay_at(Ball, T, Pos, Vel),
    N is T - Now - Reaction,
    dash_distance(N, Run),
    vec_dist(OppPos, Pos, Dist),
    Dist =< Reach + Scale*Run,
    !,
    _ = Vel.

%!  goal_target(+Ball, +Opponents, -Target) is det.
%
%   Where a goal shot from Ball aims: the point of the goal line (0.6 m
%   inside the posts, every 0.25 m) that leaves the opponents the least
%   chance to reach the ball, scored as the basic agent's goalShot does.
%   Opponents is a list of `Pos-Goalie` pairs (Goalie `true`/`false`).

goal_target(Ball, Opps, Target) :-
    soccer_param(goal_half_width, W),
    soccer_param(pitch_half_length, GX),
    Half is W - 0.6,
    N is round(2*Half/0.25),
    findall(S-T, ( between(0, N, I),
                   Y is -Half + 0.25*I,
                   T = [GX, Y],
                   shot_score(Ball, T, Opps, S0),
                   S is -S0 ), Scored),
    keysort(Scored, [Best-_|_]),
    findall(A-T, ( member(S1-T, Scored), abs(S1 - Best) =< 1.0e-9,
                   T = [_, Y1], A is abs(Y1) ), ByAbs),
    keysort(ByAbs, [_-Target|_]).

shot_score(Ball, T, Opps, Score) :-
    vec_sub(T, Ball, D),
    vec_norm(D, Len),
    vec_unit(D, U),
    foldl(opp_margin(Ball, U, Len), Opps, 1.0e6, Score).

opp_margin(Ball, U, Len, Pos-Goalie, S0, S) :-
    vec_sub(Pos, Ball, R),
    R = [RX,RY], U = [UX,UY],
    Along is max(0.0, min(Len, RX*UX + RY*UY)),
    vec_scale(Along, U, A),
    vec_add(Ball, A, Q),
    vec_dist(Pos, Q, Off),
    soccer_param(ball_decay, Dec),
    soccer_param(ball_speed_max, Max),
    V is Max*0.9,
    Frac is Along*(1 - Dec)/V,
    (   Frac < 1.0 -> Cycles is log(1.0 - Frac)/log(Dec) ; Cycles = 1.0e9 ),
    (   Goalie == true -> R0 = 2.0 ; soccer_param(kickable_distance, R0) ),
    Reach is R0 + Cycles,
    S is min(S0, Off - Reach).

%!  goalie_guard_point(+Ball, +Target, -Point) is det.
%
%   Where the goalie moves to stop a shot from Ball at Target: its
%   line-guarding policy (2 m in front of the goal centre, on the line to
%   the ball) applied to the ball 3 m before it reaches the goal line.

goalie_guard_point(Ball, Target, Point) :-
    soccer_param(goalie_guard_radius, R),
    opp_goal(G),
    vec_sub(Target, Ball, Path),
    vec_unit(Path, U),
    vec_scale(-3.0, U, Back),
    vec_add(Target, Back, B3),
    vec_sub(B3, G, D0),
    vec_unit(D0, D),
    vec_scale(R, D, Off),
    vec_add(G, Off, Point).

%   free space --------------------------------------------------------------

%!  free_space(+Ball, +OwnPos, +PartnerPos, +OppPos, -Pos) is semidet.
%
%   look_for_free_space for a double pass: the point behind the opponent
%   where the ball holder at OwnPos should receive the pass back. The
%   candidates lie 3 to 13 m beyond the opponent, up to 10 m to either
%   side; each is judged with the models the projection uses: the first
%   pass (kicked next cycle, arriving with 1.0 m/cycle) is received where
%   the partner meets the ball; the opponent, unable to intercept it,
%   presses the partner (press_point/2); the partner holds the ball until
%   the ball holder, running to the point from the third cycle on, is
%   within 4 m of it (Figure 8(c)), then passes it back (0.8 m/cycle at
%   the point). A candidate is safe when the ball holder can get the ball
%   at least two cycles before the opponent; the safest (margin capped at
%   4 cycles), then the one farthest forward, wins. Fails when the first
%   pass is intercepted or no candidate is safe.

free_space(Ball, Own, Partner, Opp, Pos) :-
    pass_end_speed(pass_NORMAL, E1),
    soccer_param(kick_delay, KD),
    pass_velocity(Ball, Partner, E1, V1),
    soccer_param(ball_decay, Dec),
    M1 = decay(Ball, V1, KD, Dec),
    intercept_point(own, Partner, M1, 0, T1, R1),
    \+ ( intercept_point(1, Opp, M1, 0, TI, _), TI =< T1 ),
    press_point(R1, O1),
    Opp = [OX, _], Own = [_, OwnY],
    findall(S-C, ( between(0, 5, I), X is OX + 3 + 2*I,
                   between(-5, 5, J), Y is OwnY + 2*J,
                   clamp_to_field([X, Y], C),
                   candidate_score(C, R1, T1, Own, O1, S) ), Scored),
    Scored \== [],
    keysort(Scored, [_-Pos|_]).

candidate_score(C, R1, T1, Own, O1, Score) :-
    soccer_param(return_end_speed, E2),
    soccer_param(kick_delay, KD),
    soccer_param(return_lead, Lead),
    Run = run(Own, C, 3, 0),
    near_time(Run, C, Lead, T1, TNear),
    T2 is max(T1 + 2, TNear) + KD,
    pass_velocity(R1, C, E2, V2),
    soccer_param(ball_decay, Dec),
    M2 = decay(R1, V2, T2, Dec),
    run_at(Run, T2, OwnAt),
    intercept_point(own, OwnAt, M2, T2, TOwn, _),
    (   intercept_point(1, O1, M2, T2, TOpp, _) -> true ; TOpp = 1000 ),
    Margin is min(4, TOpp - TOwn),
    Margin >= 2,
    C = [X, _],
    Score is -(Margin * 100 + X).

%   The first cycle from T0 on at which the runner is within Lead of C.
near_time(Run, C, Lead, T0, T) :-
    Tmax is T0 + 60,
    between(T0, Tmax, T),
    run_at(Run, T, P),
    vec_dist(P, C, D),
    D =< Lead,
    !.

%!  press_point(+Ball, -Point) is det.
%
%   Where an opponent that cannot win the ball waits for the ball holder:
%   press_distance (5 m) in front of the ball towards the goal it defends
%   (x = +52.5), as the server's intercepting bot does.

press_point(Ball, Point) :-
    soccer_param(press_distance, R),
    toward_goal(Ball, R, Point).

%!  toward_goal(+From, +Metres, -Point) is det.
%
%   The point Metres from From on the way to the goal the opponents
%   defend (x = +52.5).

toward_goal(From, D, T) :-
    opp_goal(G),
    vec_sub(G, From, V),
    vec_unit(V, U),
    vec_scale(D, U, Off),
    vec_add(From, Off, T).

%!  free_space(+OwnPos, +OppPos, -Pos) is det.
%
%   look_for_free_space: a point in the free region behind the opponent,
%   where the ball holder at OwnPos can receive the pass back. It lies
%   7 m beyond the opponent towards the opponent's goal, on the ball
%   holder's lane pushed away from the opponent's by half their lateral
%   offset, clamped into the field.

free_space([OX,OY], [PX,PY], Pos) :-
    X is max(OX, PX) + 7.0,
    Y is OY + 0.5*(OY - PY),
    clamp_to_field([X,Y], Pos).

%!  clamp_to_field(+Pos, -Clamped) is det.
%
%   Pos moved 2 m inside the field lines if it lies beyond.

clamp_to_field([X0,Y0], [X,Y]) :-
    soccer_param(pitch_half_length, L),
    soccer_param(pitch_half_width, W),
    X is max(-L+2, min(L-2, X0)),
    Y is max(-W+2, min(W-2, Y0)).
