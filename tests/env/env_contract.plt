/*  The environment contract (interpreter/prolog/icp_env.pl,
    docs/ENVIRONMENT.md): one suite, run against every environment that
    implements it: the simulated environment (icp_simenv, a script) and the
    blackboard environment (blackboard_env, on a real blackboard with the
    icp_bb_echo body of agent_cpp/prolog/tests).

    A fixture opens an environment in one of three situations:
      active  the world moves and `dash(me, 20)` ends with done/1 by itself
      quiet   nothing will happen
      lost    the body goes away once Kill is called

    run: swipl tests/run_plunit.pl tests/env/env_contract.plt
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../interpreter/prolog/icp_env').
:- use_module('../../interpreter/prolog/icp_simenv', []).
:- use_module('../../agent_cpp/prolog/blackboard_env', []).
:- use_module('../../agent_cpp/prolog/tests/echo_body').

environment(sim).
environment(blackboard).

%!  fixture(+Env, +Situation, -Module, -Handle, -Kill, -Cleanup) is det.
fixture(sim, Situation, icp_simenv, H, true, icp_simenv:env_close(H)) :-
    sim_script(Situation, Script),
    icp_simenv:env_open([agent(me), script(Script)], H).
fixture(blackboard, Situation, blackboard_env, H, Kill, Cleanup) :-
    unique_bb_name(contract, Name),
    echo_args(Situation, Args),
    start_echo(Name, Args, Pid),
    blackboard_env:env_open([name(Name), agent(me)], H),
    Kill = kill_echo(Pid, kill),
    Cleanup = ( blackboard_env:env_close(H),
                catch(kill_echo(Pid, term), _, true),     % the lost fixture killed it already
                remove_segment(Name) ).

sim_script(active, [ at(0.5, set(x, 1)), at(1, done(dash(me, 20))),
                     at(1.5, exog(ping)), end_time(5) ]).
sim_script(quiet, [end_time(0)]).
sim_script(lost, [at(1, lost(body_died))]).

echo_args(active, ['--period-ms', '5']).
echo_args(quiet, []).
echo_args(lost, []).

remove_segment(Name) :-
    atom_concat('/dev/shm', Name, File),
    (   exists_file(File) -> catch(delete_file(File), _, true) ; true ).

:- meta_predicate with_fixture(+, +, 3).
with_fixture(Env, Situation, Goal) :-
    fixture(Env, Situation, M, H, Kill, Cleanup),
    setup_call_cleanup(true, call(Goal, M, H, Kill), Cleanup).

%  Waits (0.1 each, at most 60 times) until an event satisfies Stop.
collect(M, H, Stop, Events) :- collect(M, H, Stop, 60, Events).
collect(_, _, _, 0, []) :- !.
collect(M, H, Stop, N, Events) :-
    M:env_wait(H, 0.1, Es),
    (   member(E, Es), call(Stop, E)
    ->  Events = Es
    ;   N1 is N - 1,
        collect(M, H, Stop, N1, Rest),
        append(Es, Rest, Events)
    ).

is_done(done(_)).
is_lost(lost(_)).
never(_) :- fail.

:- begin_tests(env_contract).

test(exports_the_contract, [forall(environment(Env))]) :-
    with_fixture(Env, quiet, [M, _, _]>>(
        env_check_module(M),
        forall(env_predicate(N/A), ( functor(G, N, A), assertion(predicate_property(M:G, exported)) )))).

test(an_ability_ends_with_the_term_sent, [forall(environment(Env))]) :-
    with_fixture(Env, active, [M, H, _]>>(
        M:env_execute(H, dash(me, 20), R),
        assertion(R == ok),
        collect(M, H, is_done, Es),
        assertion(memberchk(done(dash(me, 20)), Es)))).

test(every_event_and_result_is_of_the_contract, [forall(environment(Env))]) :-
    with_fixture(Env, active, [M, H, _]>>(
        M:env_execute(H, dash(me, 20), R1),
        M:env_execute(H, no_such_ability(me, 1), R2),
        assertion(env_result(R1)),
        assertion(env_result(R2)),
        collect(M, H, never, 15, Es),
        assertion(Es \== []),
        forall(member(E, Es), assertion(env_event(E))))).

%   env_time/2 never goes back; time(T) events are numbers up to it (an
%   environment may report a cycle again, the interpreter keeps the latest).
test(time_is_a_number_that_never_goes_back, [forall(environment(Env))]) :-
    with_fixture(Env, active, [M, H, _]>>(
        M:env_time(H, T0),
        assertion(number(T0)),
        collect(M, H, never, 15, Es),
        M:env_time(H, T1),
        assertion(T1 >= T0),
        findall(T, member(time(T), Es), Ts),
        assertion(Ts \== []),
        max_list(Ts, TMax),
        assertion(T1 >= TMax))).

test(quiet_world_waits_give_nothing, [forall(environment(Env))]) :-
    with_fixture(Env, quiet, [M, H, _]>>(
        get_time(W0),
        M:env_wait(H, 0.05, Es),
        get_time(W1),
        assertion(Es == []),
        assertion(W1 - W0 < 1.0),
        M:env_wait(H, 0, Es0),
        assertion(Es0 == []))).

test(a_lost_body_is_reported, [forall(environment(Env))]) :-
    with_fixture(Env, lost, [M, H, Kill]>>(
        call(Kill),
        collect(M, H, is_lost, Es),
        assertion(memberchk(lost(_), Es)))).

test(close_is_idempotent, [forall(environment(Env))]) :-
    fixture(Env, quiet, M, H, _, Cleanup),
    M:env_close(H),
    M:env_close(H),
    call(Cleanup).

test(a_module_without_the_contract_is_named,
     error(existence_error(environment_predicate, lists:env_open/2))) :-
    env_check_module(lists).

:- end_tests(env_contract).
