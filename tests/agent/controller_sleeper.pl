/*  Used by test_controller_killed.sh: attaches to a basic agent, starts a
    long moveToPos, follows five cycles, prints "ready" and sleeps (to be
    killed with SIGKILL).

    usage: swipl controller_sleeper.pl BLACKBOARD
*/
:- use_module('../../agent_cpp/prolog/blackboard_env').
:- initialization(main, main).

main :-
    current_prolog_flag(argv, [BB]),
    env_open([name(BB), agent(me), open_timeout(10)], H),
    env_execute(H, moveToPos(me, [45.0, 30.0]), ok),
    cycles(H, 5),
    format("ready~n"), flush_output,
    sleep(60).

cycles(_, 0) :- !.
cycles(H, N) :-
    env_wait(H, 1, Es),
    (   memberchk(time(_), Es) -> N1 is N - 1 ; N1 = N ),
    cycles(H, N1).
