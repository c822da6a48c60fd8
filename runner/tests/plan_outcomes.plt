/*  The runner's judge of decisions (runner/plan_outcomes.pl) on game-log
    frames made by hand.
*/
:- use_module('../plan_outcomes').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

%   A frame: the ball and the players as `Side-Unum-[X, Y]`.
frame(T, Ball, Ps, frame{t: T, ball: Ball, players: Rows}) :-
    findall([S, U, 0, 1, X, Y, 0, 0, 0, 0], member(S-U-[X, Y], Ps), Rows).

%   A double pass from 2 to 3 and back: the first pass at 3 from cycle 4,
%   back at 2 at cycle 9; an opponent within reach of the ball at cycle 9
%   too when Contested, alone at cycle 7 (before the pass back) when Lost.
double_pass_frames(Case, Fs) :-
    findall(F, ( between(0, 9, T), dp_frame(Case, T, F) ), Fs).
dp_frame(Case, T, F) :-
    (   T < 4 -> Ball = [float(T), 0.0]
    ;   T < 7 -> Ball = [10.0, 0.0]
    ;   Ball = [12.0, 5.0]
    ),
    Base = ["l"-2-[12.5, 5.0], "l"-3-[10.5, 0.0]],
    (   Case == contested, T =:= 9 -> Ps = ["r"-5-[11.3, 5.4]|Base]
    ;   Case == lost, T =:= 7 -> Ps = ["r"-5-[12.2, 5.5]|Base0],
        Base0 = ["l"-2-[20.0, 5.0], "l"-3-[10.5, 0.0]]
    ;   T < 9 -> Ps = ["r"-5-[30.0, 0.0], "l"-2-[20.0, 5.0], "l"-3-[10.5, 0.0]]
    ;   Ps = ["r"-5-[30.0, 0.0]|Base]
    ),
    Ball = [BX, BY],
    frame(T, [BX, BY, 0, 0], Ps, F).

plan(K, T0, P, plan(2, K, T0, P, 2, 3, [])).

:- begin_tests(plan_outcomes).

test(double_pass_reached) :-
    double_pass_frames(clear, Fs), plan(double_pass, 0, 0.8, P),
    plan_outcomes([P], Fs, 9, Ds),
    assertion(Ds == [decision(double_pass, 0, 0.8, 1)]).

%   Both the ball holder and an opponent can kick the ball as it comes
%   back: the holder's, as the scenario's `controlled` end has it.
test(contested_frame_is_the_players) :-
    double_pass_frames(contested, Fs), plan(double_pass, 0, 0.8, P),
    plan_outcomes([P], Fs, 9, Ds),
    assertion(Ds == [decision(double_pass, 0, 0.8, 1)]).

test(opponent_alone_at_the_ball_fails_the_plan) :-
    double_pass_frames(lost, Fs), plan(double_pass, 0, 0.8, P),
    plan_outcomes([P], Fs, 9, Ds),
    assertion(Ds == [decision(double_pass, 0, 0.8, 0)]).

%   The next decision ends the window: the pass back after it is not this
%   plan's.
test(next_decision_ends_the_window) :-
    double_pass_frames(clear, Fs),
    plan(double_pass, 0, 0.8, P1), plan(direct_pass, 6, 0.9, P2),
    plan_outcomes([P1, P2], Fs, 9, Ds),
    assertion(Ds = [decision(double_pass, 0, 0.8, 0), decision(direct_pass, 6, 0.9, _)]).

%   A hold is judged over 6 cycles: the holder keeps the ball.
test(hold_kept) :-
    findall(F, ( between(0, 8, T),
                 frame(T, [0.5, 0.0, 0, 0], ["l"-2-[0.0, 0.0], "r"-5-[5.0, 0.0]], F) ), Fs),
    plan(hold, 0, 0.6, P),
    plan_outcomes([P], Fs, 8, Ds),
    assertion(Ds == [decision(hold, 0, 0.6, 1)]).

test(hold_lost) :-
    findall(F, ( between(0, 8, T),
                 (   T < 4 -> frame(T, [0.5, 0.0, 0, 0], ["l"-2-[0.0, 0.0], "r"-5-[5.0, 0.0]], F)
                 ;   frame(T, [3.0, 0.0, 0, 0], ["l"-2-[0.0, 0.0], "r"-5-[3.2, 0.0]], F)
                 ) ), Fs),
    plan(hold, 0, 0.6, P),
    plan_outcomes([P], Fs, 8, Ds),
    assertion(Ds == [decision(hold, 0, 0.6, 0)]).

%   A dribble: the ball kicked ahead and run onto; reached when the ball
%   holder has it again at the next decision, failed when an opponent
%   had it on the way.
dribble_frames(Case, Fs) :-
    findall(F, ( between(0, 6, T),
                 BX is min(3.0, 0.6 * T), PX is min(2.6, 0.45 * T),
                 (   Case == lost, T =:= 3 -> O = [1.9, 0.5] ; O = [8.0, 4.0] ),
                 frame(T, [BX, 0.0, 0, 0], ["l"-2-[PX, 0.0], "r"-5-O], F) ), Fs).

test(dribble_reached) :-
    dribble_frames(clear, Fs), plan(dribble, 0, 0.8, P1), plan(hold, 6, 0.9, P2),
    plan_outcomes([P1, P2], Fs, 6, [D|_]),
    assertion(D == decision(dribble, 0, 0.8, 1)).

test(dribble_lost) :-
    dribble_frames(lost, Fs), plan(dribble, 0, 0.8, P1), plan(hold, 6, 0.9, P2),
    plan_outcomes([P1, P2], Fs, 6, [D|_]),
    assertion(D == decision(dribble, 0, 0.8, 0)).

%   A hold decided the cycle before an opponent takes the ball (and the
%   run ends intercepted) was lost, not kept by an empty window.
test(hold_lost_the_next_cycle) :-
    frame(0, [0.5, 0.0, 0, 0], ["l"-2-[0.0, 0.0], "r"-5-[1.5, 0.0]], F0),
    frame(1, [0.9, 0.0, 0, 0], ["l"-2-[0.0, 0.0], "r"-5-[1.2, 0.0]], F1),
    plan(hold, 0, 0.0, P),
    plan_outcomes([P], [F0, F1], 1, Ds),
    assertion(Ds == [decision(hold, 0, 0.0, 0)]).

%   The run ends (its own goal reached, or the cycle limit) with the plan
%   half done and the ball still ours: neither reached nor failed.
test(plan_cut_off_by_the_end_of_the_run) :-
    double_pass_frames(clear, Fs0),
    include([F]>>(get_dict(t, F, T), T =< 5), Fs0, Fs),
    plan(double_pass, 0, 0.8, P),
    plan_outcomes([P], Fs, 5, Ds),
    assertion(Ds == [decision(double_pass, 0, 0.8, cut)]).

%   A user's plan (report.pl names it after its projected program) is
%   judged by its projection: the ball gets within 1 m of the end of its
%   projected path before an opponent has it.
test(user_plan_by_its_ball_path) :-
    double_pass_frames(clear, Fs),
    Paths = ["ball"-[[0, 0.0, 0.0], [4, 10.0, 0.0]], "3"-[[0, 10.5, 0.0], [4, 10.5, 0.0]]],
    plan_outcomes([plan(2, user_plan, 0, 0.9, 2, none, Paths)], Fs, 9, Ds),
    assertion(Ds == [decision(user_plan, 0, 0.9, 1)]),
    Far = ["ball"-[[0, 0.0, 0.0], [4, 30.0, 0.0]]],
    plan_outcomes([plan(2, user_plan, 0, 0.9, 2, none, Far)], Fs, 9, Ds2),
    assertion(Ds2 == [decision(user_plan, 0, 0.9, cut)]),
    double_pass_frames(lost, Fs3),
    Back = ["ball"-[[0, 0.0, 0.0], [9, 12.0, 5.0]]],
    plan_outcomes([plan(2, user_plan, 0, 0.9, 2, none, Back)], Fs3, 9, Ds3),
    assertion(Ds3 == [decision(user_plan, 0, 0.9, 0)]).

:- end_tests(plan_outcomes).
