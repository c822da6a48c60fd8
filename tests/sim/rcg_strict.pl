% A strict reader of rcssserver's text game log (rcg versions 5 and 6),
% written from rcssserver 19's writer (src/dispsender.cpp,
% src/serializermonitor.cpp), independent of this project's writer (C++,
% sim/src/game_log.cpp) and of its viewer's tolerant reader: it accepts a
% log only when every line is one rcssserver writes and every (show ...)
% carries all 22 player slots, l 1..11 then r 1..11, in rcssserver's fields.
%
%   swipl tests/sim/rcg_strict.pl LOG.rcg     prints "rcg ok: N shows, version V"
%                                             or the first bad line; exit 0 / 1
:- initialization(main, main).

main([File]) :-
    read_file_to_codes(File, Codes, []),
    split_lines(Codes, Lines),
    (   catch(check_log(Lines, V, N), error(bad(Line, Why), _),
              ( format(user_error, "rcg bad: line ~w: ~w~n", [Line, Why]), halt(1) ))
    ->  format("rcg ok: ~w shows, version ~w~n", [N, V])
    ;   format(user_error, "rcg bad: no ULG header~n", []), halt(1)
    ).

split_lines(Codes, Lines) :-
    phrase(lines(Lines), Codes).
lines([L|Ls]) --> line(L), "\n", !, lines(Ls).
lines([L]) --> line(L), { L \== [] }, !.
lines([]) --> [].
line([C|Cs]) --> [C], { C \== 0'\n }, !, line(Cs).
line([]) --> [].

check_log([H|Rest], V, N) :-
    atom_codes(A, H),
    atom_concat('ULG', VA, A),
    atom_number(VA, V),
    memberchk(V, [5, 6]),
    check_lines(Rest, 2, V, 0, N).

check_lines([], _, _, N, N).
check_lines([L|Ls], K, V, N0, N) :-
    (   L == []
    ->  N1 = N0
    ;   (   phrase((ws, sexp(S), ws), L)
        ->  true
        ;   throw(error(bad(K, not_an_s_expression), _))
        ),
        (   check_item(S, V, Shows)
        ->  N1 is N0 + Shows
        ;   throw(error(bad(K, not_an_rcg_line), _))
        )
    ),
    K1 is K + 1,
    check_lines(Ls, K1, V, N1, N).

% The lines of rcssserver's log.
check_item([server_param|Ps], _, 0) :- pairs(Ps).
check_item([player_param|Ps], _, 0) :- pairs(Ps).
check_item([player_type|Ps], _, 0) :- pairs(Ps).
check_item([playmode, T, M], _, 0) :- integer(T), atom(M).
check_item([team, T, L, R, SL, SR], _, 0) :- integer(T), atom(L), atom(R), integer(SL), integer(SR).
check_item([team, T, L, R, SL, SR, PL, PR], _, 0) :-
    check_item([team, T, L, R, SL, SR], _, 0), integer(PL), integer(PR).
check_item([msg, T, B, str(_)], _, 0) :- integer(T), integer(B).
check_item([show, T|Items], V, 1) :-
    integer(T),
    show_head(V, Items, [Ball|Players]),
    Ball = [[b], X, Y, VX, VY], maplist(number, [X, Y, VX, VY]),
    slots(Players, Slots),
    findall(S-U, (member(S, [l, r]), between(1, 11, U)), Slots).

% v5 writes (pm N) (tm L R SL SR) first; v6 leaves them to playmode/team lines.
show_head(5, [[pm, PM], [tm, L, R, SL, SR]|Rest], Rest) :-
    integer(PM), atom(L), atom(R), integer(SL), integer(SR).
show_head(6, Rest, Rest).

slots([], []).
slots([P|Ps], [S-U|Ss]) :- player(P, S, U), slots(Ps, Ss).

% ((S U) TYPE STATE X Y VX VY BODY NECK [PX PY] (v h|l W) [(fp D A)]
%  (s STAMINA EFFORT RECOVERY [CAPACITY]) [(f S U)] (c C1 .. C11|C12))
player([[S, U], Type, State|Rest], S, U) :-
    memberchk(S, [l, r]), integer(U), integer(Type), state(State),
    length(Nums, 6), append(Nums, Rest1, Rest), maplist(number, Nums),
    (   Rest1 = [PX, PY|Rest2], number(PX), number(PY) -> true ; Rest2 = Rest1 ),
    Rest2 = [[v, Q, W]|Rest3], memberchk(Q, [h, l]), number(W),
    (   Rest3 = [[fp, D, A]|Rest4] -> number(D), number(A) ; Rest4 = Rest3 ),
    Rest4 = [[s|Stamina]|Rest5], length(Stamina, NS), memberchk(NS, [3, 4]),
    maplist(number, Stamina),
    (   Rest5 = [[f, FS, FU]|Rest6] -> memberchk(FS, [l, r]), integer(FU) ; Rest6 = Rest5 ),
    Rest6 = [[c|Counts]], length(Counts, NC), memberchk(NC, [11, 12]),
    maplist(integer, Counts).

state(0) :- !.
state(hex(_)).

pairs([]).
pairs([[Name, Value]|Ps]) :- atom(Name), ( number(Value) ; Value = str(_) ), !, pairs(Ps).

% S-expressions: lists, numbers, hex numbers (hex(N)), "strings" (str(S)), atoms.
sexp(L) --> "(", !, ws, items(L), ws, ")".
sexp(str(S)) --> "\"", !, string_chars(Cs), "\"", { string_codes(S, Cs) }.
sexp(T) --> token(Cs), { Cs \== [], token_term(Cs, T) }.
items([X|Xs]) --> sexp(X), !, ws, items(Xs).
items([]) --> [].
string_chars([C|Cs]) --> [C], { C \== 0'" }, !, string_chars(Cs).
string_chars([]) --> [].
token([C|Cs]) --> [C], { \+ memberchk(C, `() "\t\r`) }, !, token(Cs).
token([]) --> [].
ws --> [C], { memberchk(C, ` \t\r`) }, !, ws.
ws --> [].

token_term(Cs, hex(N)) :- Cs = [0'0, 0'x|H], H \== [], !, number_codes(N, [0'0, 0'x|H]).
token_term(Cs, N) :- catch(number_codes(N, Cs), _, fail), !.
token_term(Cs, A) :- atom_codes(A, Cs).
