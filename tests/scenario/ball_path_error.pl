/*  The largest distance between the ball's path as the chosen plan's
    projection predicted it and the ball in the game log, over the cycles
    From..To:
        swipl tests/scenario/ball_path_error.pl TRACE.jsonl RUN.rcg PROGRAM FROM TO
    prints `max_error=E` (metres). PROGRAM is the projected program's name
    (e.g. project_double_pass); its first projection is the one taken.
*/
:- use_module(library(http/json)).
:- use_module(library(readutil)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module('../../viewer/prolog/icp_rcg').
:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Trace, Log, Program, From0, To0]),
    atom_number(From0, From), atom_number(To0, To),
    projected_ball(Trace, Program, Path),
    rcg_read_file(Log, Game),
    findall(E, ( between(From, To, T),
                 memberchk([T, PX, PY], Path),
                 member(F, Game.frames), F.t =:= T,
                 F.ball = [BX, BY|_],
                 E is sqrt((PX-BX)**2 + (PY-BY)**2) ), Es),
    length(Es, N),
    Expected is To - From + 1,
    (   N =:= Expected
    ->  max_list(Es, Max), format("max_error=~4f~n", [Max])
    ;   format(user_error, "only ~d of ~d cycles found~n", [N, Expected]), halt(1)
    ).

%   The ball path after the first projection of Program.
projected_ball(File, Program, Path) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines),
    include([L]>>(L \== ""), Lines, Lines1),
    maplist([L, D]>>atom_json_dict(L, D, []), Lines1, Events),
    append(_, [P|Rest], Events),
    get_dict(kind, P, "project"),
    sub_string(P.program, 0, _, _, Program),
    !,
    member(E, Rest),
    get_dict(kind, E, "path"), E.object == "ball",
    !,
    Path = E.points.
