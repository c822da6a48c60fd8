:- module(replay_fixture,
          [ fixture_write_rcg/2,        % +File, +Options
            fixture_write_trace/2,      % +File, +Agent
            fixture_ball/3,             % +Cycle, -X, -Y
            fixture_player/5,           % +Side, +Unum, +Cycle, -X, -Y
            fixture_playmode/2,         % +Cycle, -Mode
            fixture_last_cycle/1        % -Cycle
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).

/** <module> A small game log and agent traces for the viewer's tests

A 40-cycle scene in rcssserver's text rcg format (version 5 by default):
left players 2 and 3 and the right goalie 1; before_kick_off at cycle 0,
play_on from cycle 1, goal_l at cycle 35 (score 1:0).  Every position is
a closed-form function of the cycle (fixture_ball/3,
fixture_player/5), so tests can check what the page shows.

Options of fixture_write_rcg/2: version(V) (5 or 6), pm_wrapped(Bool)
(write `((pm N))` as the task brief shows, instead of rcssserver's
`(pm N)`), junk(Bool) (add lines the reader must skip).
*/

fixture_last_cycle(40).

fixture_ball(T, X, Y) :-
    X is -30.0 + 0.75 * T,
    Y is -4.0 + 0.1 * T.

fixture_player(l, 2, T, X, Y) :- X is -31.0 + 0.5 * T, Y is -4.5.
fixture_player(l, 3, T, X, Y) :- X is -20.0 + 0.25 * T, Y is 8.0 - 0.2 * T.
fixture_player(r, 1, T, X, Y) :- X is 50.0 - 0.05 * T, Y is 0.0.

fixture_body(l, 2, T, B) :- B is -45.0 + 2 * T.
fixture_body(l, 3, _, 135.0).
fixture_body(r, 1, _, 180.0).

fixture_playmode(0, before_kick_off) :- !.
fixture_playmode(T, play_on) :- T < 35, !.
fixture_playmode(_, goal_l).

pm_id(before_kick_off, 1).
pm_id(play_on, 3).
pm_id(goal_l, 14).

score(T, 1) :- T >= 35, !.
score(_, 0).

%!  fixture_write_rcg(+File, +Options) is det.
%
%   Writes the scene to File.

fixture_write_rcg(File, Options) :-
    option(version(V), Options, 5),
    option(pm_wrapped(Wrapped), Options, false),
    option(junk(Junk), Options, false),
    setup_call_cleanup(
        open(File, write, Out),
        write_log(Out, V, Wrapped, Junk),
        close(Out)).

write_log(Out, V, Wrapped, Junk) :-
    format(Out, "ULG~d~n", [V]),
    format(Out, "(server_param (goal_width 14.02)(ball_size 0.085)(player_size 0.3)(kickable_margin 0.7)(landmark_file \"~~/.rcssserver-landmark.xml\"))~n", []),
    format(Out, "(player_param (player_types 18)(pt_max 1))~n", []),
    format(Out, "(player_type (id 0)(player_speed_max 1.05)(player_size 0.3)(kickable_margin 0.7))~n", []),
    fixture_last_cycle(Last),
    forall(between(0, Last, T), write_cycle(Out, V, Wrapped, Junk, T)).

write_cycle(Out, V, Wrapped, Junk, T) :-
    fixture_playmode(T, PM),
    score(T, SL),
    (   ( T =:= 0 ; T =:= 1 ; T =:= 35 )
    ->  format(Out, "(playmode ~d ~w)~n", [T, PM]),
        format(Out, "(team ~d Alpha Beta ~d 0)~n", [T, SL])
    ;   true
    ),
    (   Junk == true, T =:= 10
    ->  format(Out, "this line is not an s-expression~n", []),
        format(Out, "(show 10 ((b) 1 2~n", []),                 % cut short
        format(Out, "(team_graphic_l (0 0 \"8 8 1 1\"))~n", []),
        format(Out, "(some_future_line 10 42)~n", [])
    ;   true
    ),
    pm_id(PM, Id),
    (   Wrapped == true
    ->  format(atom(PmTm), "((pm ~d)) ((tm Alpha Beta ~d 0))", [Id, SL])
    ;   format(atom(PmTm), "(pm ~d) (tm Alpha Beta ~d 0)", [Id, SL])
    ),
    fixture_ball(T, BX, BY),
    format(Out, "(show ~d ~w ((b) ~4f ~4f 0.75 0.1)", [T, PmTm, BX, BY]),
    forall(member(S-U-State, [l-2-'0x1', l-3-'0x1', r-1-'0x9']),
           write_player(Out, V, T, S, U, State)),
    format(Out, ")~n", []).

write_player(Out, V, T, S, U, State) :-
    fixture_player(S, U, T, X, Y),
    fixture_body(S, U, T, B),
    (   V >= 6 -> Fp = " (fp 10 0)" ; Fp = "" ),
    format(Out, " ((~w ~d) 0 ~w ~4f ~4f 0 0 ~3f 0 (v h 90)~w (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))",
           [S, U, State, X, Y, B, Fp]).

%!  fixture_write_trace(+File, +Agent) is det.
%
%   Writes a JSON-lines trace of Agent (p2 or p3) in the interpreter's
%   format: a projection at cycle 5, a print, sends, a projected ball
%   path, a wait and an end.

fixture_write_trace(File, Agent) :-
    setup_call_cleanup(
        open(File, write, Out),
        forall(trace_line(Agent, L), format(Out, "~w~n", [L])),
        close(Out)).

trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":2,"kind":"send","action":"intercept(2)"}', [A]).
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":5,"kind":"project","cond":"passSucceeds(2,3)","program":"[directPass(2,3,normal),receivePass(3)]","prob":0.9,"cached":false,"configs":1,"traces":2,"pruned":0.0}', [A]).
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":5,"kind":"print","text":"PLANNED DOUBLE PASS."}', [A]).
trace_line(p2, '{"agent":"p2","time":5,"kind":"send","action":"directPass(2,3,normal)","actor":"2","own":true}').
trace_line(p3, '{"agent":"p3","time":5,"kind":"send","action":"directPass(2,3,normal)","actor":"2","own":false}').
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":5,"kind":"path","object":"ball","points":[[5,-26.25,-3.5],[10,-22.5,-2.0],[15,-18.75,-2.5]]}', [A]).
trace_line(p2, '{"agent":"p2","time":12,"kind":"send","action":"moveToPos(2,[-18.71,-1.88])"}').
trace_line(p2, '{"agent":"p2","time":12,"kind":"path","object":"2","points":[[12,-25.0,-4.5],[20,-18.71,-1.88]]}').
trace_line(p3, '{"agent":"p3","time":12,"kind":"send","action":"kickTo(3,[-18.71,-1.88],0.4)"}').
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":14,"kind":"wait","cond":"passReceived(2)"}', [A]).
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":16,"kind":"exog","action":"passReceived(2)"}', [A]).
trace_line(_, 'not json at all').
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":17,"kind":"future_kind","x":1}', [A]).
trace_line(A, L) :-
    format(atom(L), '{"agent":"~w","time":36,"kind":"end","status":"succeeded"}', [A]).
