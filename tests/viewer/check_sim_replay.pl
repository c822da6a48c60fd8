/*  Used by test_replay_of_sim_log.sh:
        swipl tests/viewer/check_sim_replay.pl REPLAY.html OUTCOME.json
    Opens the replay in headless Chromium at the outcome's cycle and checks
    that the page shows the ball and the players where the server's outcome
    JSON says they ended, and the outcome's play mode.  Exit 0 if so.
*/
:- use_module('../../viewer/prolog/icp_headless').
:- use_module(library(http/json)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Html, OutcomeFile]),
    setup_call_cleanup(open(OutcomeFile, read, In),
                       json_read_dict(In, Outcome, [value_string_as(string)]),
                       close(In)),
    Cycle = Outcome.cycle,
    format(atom(Frag), 'cycle=~d', [Cycle]),
    file_url(Html, Frag, Url),
    chromium_dump_dom(Url, [window(900, 600)], Dom),
    page_state(Dom, S),
    check(S.cycle =:= Cycle, cycle(S.cycle, Cycle)),
    check(S.playmode == Outcome.play_mode, playmode(S.playmode, Outcome.play_mode)),
    Outcome.ball = [BX, BY],
    check(( abs(S.ball.x - BX) < 1e-3, abs(S.ball.y - BY) < 1e-3 ), ball(S.ball, BX, BY)),
    include(connected, Outcome.players, Enabled),
    maplist(check_player(S), Enabled),
    length(Enabled, N),
    length(S.players, NShown),
    check(N =:= NShown, players_shown(NShown, N)),
    format("replay of the sim log: cycle ~w, ~w, ball and ~d players as the server reports~n",
           [Cycle, S.playmode, N]).

connected(P) :-
    get_dict(connected, P, true).

check_player(S, P) :-
    P.pos = [X, Y],
    (   member(Q, S.players), Q.side == P.side, Q.unum =:= P.unum
    ->  check(( abs(Q.x - X) < 1e-3, abs(Q.y - Y) < 1e-3 ), player(P.side, P.unum, Q.x, Q.y, X, Y))
    ;   check(fail, player_missing(P.side, P.unum))
    ).

check(Goal, What) :-
    (   call(Goal)
    ->  true
    ;   format(user_error, "check failed: ~q~n", [What]),
        halt(1)
    ).
