:- module(plan_outcomes,
          [ plan_outcomes/4,            % +Plans, +Frames, +End, -Decisions
            controls/2,                 % +Frame, +Player
            opp_controls/1,             % +Frame
            frame_ball/3,               % +Frame, -X, -Y
            frame_player/4              % +Frame, +Player, -X, -Y
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

/** <module> What became of a plan, judged from the game log

The runner's judge of every decision (report.pl, the suite's calibration
in batch_table.pl): a plan `plan(Agent, Kind, Time, Prob, Own, Partner,
Paths)` reached its goal when the game log's frames (viewer/prolog/icp_rcg.pl,
`frame{t, ball:[X,Y|_], players:[[Side, Unum, _, _, X, Y|_], ...]}`) show
it before an opponent had the ball and before the next decision: the
partner, then the ball holder, controls the ball (double pass); the
partner controls it (direct pass); the ball holder has it again when the
next decision is made (dribble); the ball crosses the goal line between
the posts (shot); any other plan (a user's procedure, found by report.pl
from its projection), the ball reaches the end of its projected path; no opponent had the ball for 6 cycles and the ball holder
still has it then (hold: the domain projects a hold over the decision
after it, hold_horizon; a pass decided in between ends the hold's
window).
A player controls the ball within its kickable distance; a frame in which
the plan's player and an opponent both can kick it is the player's, as
the scenario's end conditions have it (`controlled` is checked before
`intercepted`).
*/

%!  plan_outcomes(+Plans, +Frames, +End, -Decisions) is det.
%
%   Decisions are `decision(Kind, Time, Prob, Success)`, one per plan, each
%   judged up to the next plan or End: Success 1 or 0, or `cut` when the
%   run ended (End) before the plan could reach its goal and no opponent
%   had had the ball (the scenario's own goal reached half-way through a
%   plan, the cycle limit): such a plan is neither a success nor a failure.

plan_outcomes([], _, _, []).
plan_outcomes([plan(_, K, T0, Pr, Own, Partner, Paths)|Ps], Frames, End, [decision(K, T0, Pr, S)|Ds]) :-
    (   K == hold
    ->  hold_until(Ps, T0, End, Until, Cut),   % the domain's hold_horizon
        window(Frames, T0, 0, Until, W),
        (   \+ ( member(F, W), opp_controls(F) ),
            ( Cut == true -> true ; last(W, FL) -> controls(FL, Own) ; true )
        ->  S = 1 ; S = 0 )
    ;   (   Ps = [plan(_, _, T1, _, _, _, _)|_] -> Until = T1 ; Until = End ),
        window(Frames, T0, 1, Until, W),
        (   plan_reached(K, Own, Partner, Paths, W) -> S = 1
        ;   Ps == [], \+ ( member(F, W), opp_controls(F) ) -> S = cut
        ;   S = 0
        )
    ),
    plan_outcomes(Ps, Frames, End, Ds).

%   The frames after T0 + Lag up to Until. A pass's kick leaves the foot a
%   cycle after the decision (Lag 1); a hold has no kick to wait for (Lag
%   0: an opponent that takes the ball the next cycle, ending the run,
%   took it from the hold).
window(Frames, T0, Lag, Until, W) :-
    include({T0, Lag, Until}/[F]>>(get_dict(t, F, T), T > T0 + Lag, T =< Until), Frames, W).

%   The soccer domain's plans by their goals; any other plan (a user's,
%   named after its projected program) by its projection: the ball comes
%   within 1 m of the end of its projected path before an opponent has it
%   (a plan without a ball path: the last player path's end, reached by
%   that player).
plan_reached(K, Own, Partner, _, W) :-
    memberchk(K, [double_pass, direct_pass, goal_shot, dribble]), !,
    plan_reached(K, Own, Partner, W).
plan_reached(_, _, _, Paths, W) :-
    (   member(O-Pts, Paths), atom_string(ball, O)
    ->  Who = ball
    ;   last(Paths, O-Pts), catch(term_string(Who, O), _, fail), integer(Who)
    ),
    last(Pts, [_, X, Y]),
    member(F, W),
    (   opp_controls(F) -> !, fail
    ;   ( Who == ball -> frame_ball(F, AX, AY) ; frame_player(F, Who, AX, AY) ),
        sqrt((AX-X)**2 + (AY-Y)**2) =< 1.0
    ->  !
    ).

plan_reached(double_pass, Own, Partner, W) :-
    first_control(W, [Partner], Rest), Rest = [_|_],
    first_control(Rest, [Own], _).
plan_reached(direct_pass, _, Partner, W) :-
    first_control(W, [Partner], _).
plan_reached(dribble, Own, _, W) :-
    \+ ( member(F, W), opp_controls(F) ),
    last(W, FL), controls(FL, Own).
plan_reached(goal_shot, _, _, W) :-
    member(F, W),
    (   opp_controls(F) -> !, fail
    ;   frame_ball(F, X, Y), X >= 52.5, abs(Y) =< 7.01 -> !
    ).
%   A hold is judged over the 6 cycles it was projected over, through the
%   holds that follow it; a pass or shot decided in between cuts it (Cut =
%   true: from then on the ball is that plan's).
hold_until(Ps, T0, End, Until, Cut) :-
    H is min(End, T0 + 6),
    (   member(plan(_, K, T1, _, _, _, _), Ps), K \== hold
    ->  ( T1 < H -> Until = T1, Cut = true ; Until = H, Cut = false )
    ;   Until = H, Cut = false
    ).

%   The frames from the first at which one of Ps controls the ball, if no
%   opponent controlled it before. A frame in which both can kick it is
%   the player's, as the scenario's end conditions have it (`controlled`
%   is checked before `intercepted`).
first_control([F|Fs], Ps, Rest) :-
    (   member(P, Ps), controls(F, P) -> Rest = [F|Fs]
    ;   opp_controls(F) -> fail
    ;   first_control(Fs, Ps, Rest)
    ).

controls(F, P) :-
    frame_ball(F, X, Y), frame_player(F, P, PX, PY),
    sqrt((X-PX)**2 + (Y-PY)**2) =< 1.085.

opp_controls(F) :-
    frame_ball(F, X, Y),
    member([S, _, _, _, PX, PY|_], F.players),
    ( S == "r" ; S == r ),
    sqrt((X-PX)**2 + (Y-PY)**2) =< 1.2, !.


frame_ball(F, X, Y) :- F.ball = [X, Y|_].
frame_player(F, P, X, Y) :-
    (   P = opp(N) -> Side = "r" ; N = P, Side = "l" ),
    member([S, N, _, _, X, Y|_], F.players),
    ( S == Side -> true ; atom_string(SA, S), atom_string(SA, Side) ), !.

