/*  The soccer controller and the basic agent agree on the abilities: the
    domain's actions sent to the body, with their argument types, are
    checked when the soccer environment attaches to a blackboard (here the
    icp_bb_echo body, which publishes the basic agent's ability table);
    a mismatch is an error naming the ability, raised before anything
    runs. Also: the soccer lines of the human trace.

    run: swipl tests/run_plunit.pl domain/tests/soccer_abilities.plt
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Dir, '/../soccer/soccer.pl'], Dom),
   absolute_file_name(Dom, DomAbs),
   assertz(soccer_file(DomAbs)),
   atomic_list_concat([Dir, '/../../agent_cpp/prolog/blackboard_env'], Bb),
   use_module(Bb, []),
   atomic_list_concat([Dir, '/../../agent_cpp/prolog/tests/echo_body'], Echo),
   use_module(Echo),
   atomic_list_concat([Dir, '/../soccer/soccer_env'], Env),
   use_module(Env, []),
   atomic_list_concat([Dir, '/../soccer/soccer_abilities'], Ab),
   use_module(Ab).

soccer(Dom) :-
    Dom = soccer_abilities_test,
    (   current_module(Dom), current_predicate(Dom:'$icp_decl'/3)
    ->  true
    ;   soccer_file(F), icp_load_domain(F, Dom, [module(Dom)])
    ).

%   A domain of its own: one action the body has no ability for, one with
%   an argument too many.
test_domain(Text, Dom) :-
    icp_load_domain_string(Text, Dom, [module(soccer_abilities_bad)]).

open_soccer_env(EchoArgs, Dom, Result) :-
    unique_bb_name(abil, Name),
    start_echo(Name, EchoArgs, Pid),
    setup_call_cleanup(
        true,
        catch(( soccer_env:env_open([name(Name), agent(2), domain(Dom), world_timeout(0)], H),
                soccer_env:env_close(H),
                Result = ok ),
              E, Result = E),
        kill_echo(Pid, term)).

message_text(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

:- begin_tests(soccer_abilities).

test(the_domains_body_actions) :-
    soccer(Dom),
    required_abilities(Dom, R),
    assertion(R == [ ability(directPass, [number, atom]),
                     ability(goalShot, []),
                     ability(holdBall, []),
                     ability(holdBall, [number]),
                     ability(holdBall, [number, point]),
                     ability(intercept, []),
                     ability(kickTo, [point, number]),
                     ability(moveToPos, [point]),
                     ability(receivePass, []) ]).

test(the_soccer_domain_agrees_with_the_body) :-
    soccer(Dom),
    open_soccer_env([], Dom, R),
    assertion(R == ok).

test(a_body_without_directPass_is_refused_naming_it) :-
    soccer(Dom),
    open_soccer_env(['--without-ability', directPass], Dom, E),
    assertion(E = error(ability_mismatch(directPass, not_in_body([number, atom])), _)),
    message_text(E, T),
    assertion(sub_string(T, _, _, _, "ability directPass")).

test(an_unknown_ability_is_refused_naming_it) :-
    test_domain("prim_action(fly(_, _)). poss(fly(_, _), true).", Dom),
    open_soccer_env([], Dom, E),
    assertion(E = error(ability_mismatch(fly, not_in_body([any])), _)).

test(a_wrong_arity_is_refused_naming_it) :-
    test_domain("prim_action(goalShot(_, _)). poss(goalShot(_, _), true).", Dom),
    open_soccer_env([], Dom, E),
    assertion(E = error(ability_mismatch(goalShot, arity([any], [[]])), _)),
    message_text(E, T),
    assertion(sub_string(T, _, _, _, "goalShot")).

test(bookkeeping_actions_are_not_abilities) :-
    test_domain("prim_action(note(_)). poss(note(_), true). actor(note(_), none).", Dom),
    required_abilities(Dom, R),
    assertion(R == []).

test(the_soccer_trace_lines) :-
    soccer(_),
    trace_sink([human(current_output)], Sink),
    with_output_to(string(S),
                   ( trace_event(Sink, 0, path(ball, [[0, 1.0, 2.0], [3, 10.344, 0.0]])),
                     trace_event(Sink, 0, path(3, [[0, 5.0, -1.5]])) )),
    assertion(S == "setBallProj([10.34,0.00],...)\nsetPlayerProj(3,[5.00,-1.50],...)\n").

:- end_tests(soccer_abilities).
