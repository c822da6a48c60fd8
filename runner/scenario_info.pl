/*  Prints what the scenario runner needs to know of a scenario file:

        swipl runner/scenario_info.pl FILE.json
        team=NAME players=2,3 cycle_limit=300

    NAME is the left team's name (ICP when the scenario leaves it open),
    players the uniform numbers of the left team's external players.
*/
:- use_module(library(http/json)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- initialization(main, main).

main([File]) :- !,
    catch(info(File), E, (print_message(error, E), halt(1))),
    halt(0).
main(_) :-
    format(user_error, "usage: swipl scenario_info.pl FILE.json~n", []),
    halt(2).

info(File) :-
    setup_call_cleanup(open(File, read, In), json_read_dict(In, D), close(In)),
    Left = D.teams.left,
    (   get_dict(name, Left, N), N \== null -> Team = N ; Team = "ICP" ),
    include(external, Left.players, Ext),
    maplist(unum, Ext, Us),
    atomic_list_concat(Us, ',', UsA),
    (   get_dict(cycle_limit, D, CL) -> true ; CL = 0 ),
    format("team=~w players=~w cycle_limit=~w~n", [Team, UsA, CL]).

external(P) :- get_dict(control, P, "external").

unum(P, U) :- get_dict(unum, P, U).
