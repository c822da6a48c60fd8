/*  End-to-end check used by test_env_goal_shot.sh: the soccer agent's
    environment (domain/soccer/soccer_env.pl over the transport
    agent_cpp/prolog/blackboard_env.pl) on a real basic agent in the
    project's soccer server.

    usage: swipl goal_shot_env.pl BLACKBOARD AGENT_PID
*/
:- use_module(library(process)).
:- use_module(library(lists)).
:- use_module('../../agent_cpp/prolog/blackboard_env', []).
:- use_module('../../domain/soccer/soccer_env').

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [BB, PidA]),
    atom_number(PidA, Pid),
    env_open([name(BB), agent(me), open_timeout(10)], H),
    env_execute(H, goalShot(me), R),
    check(R == ok, execute(R)),
    events_until(H, goal_and_done, 200, Es),
    check(memberchk(done(goalShot(me)), Es), no_done(Es)),
    check(memberchk(exog(changePlaymode(goal_own)), Es), no_goal),
    check(memberchk(exog(ballKicked(9)), Es), no_kick),
    events_until(H, score_1_0, 50, _),
    env_time(H, T),
    format("goal scored; cycle ~w~n", [T]),
    catch(process_kill(Pid, term), _, true),   % it may have ended at time_over already
    events_until(H, lost, 100, Lost),
    check(memberchk(lost(body_exited), Lost), no_lost(Lost)),
    env_close(H),
    atom_concat('/dev/shm', BB, File),
    check(\+ exists_file(File), segment_left(File)),
    format("body exit reported, segment removed~n").

goal_and_done(Es) :-
    memberchk(done(goalShot(me)), Es),
    memberchk(exog(changePlaymode(goal_own)), Es).
score_1_0(Es) :- memberchk(set(score, [1, 0]), Es).
lost(Es) :- memberchk(lost(_), Es).

%  Waits (at most N times 1 s) until Stop holds for everything seen so far.
events_until(H, Stop, N, Es) :- events_until(H, Stop, N, [], Es).
events_until(_, Stop, _, Acc, Acc) :- call(Stop, Acc), !.
events_until(_, _, 0, Acc, _) :- !,
    length(Acc, L), format(user_error, "gave up after ~w events~n", [L]), halt(1).
events_until(H, Stop, N, Acc, Es) :-
    env_wait(H, 1, New),
    append(Acc, New, Acc1),
    N1 is N - 1,
    events_until(H, Stop, N1, Acc1, Es).

check(G, _) :- call(G), !.
check(_, What) :- format(user_error, "FAILED: ~q~n", [What]), halt(1).
