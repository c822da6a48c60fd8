:- module(icp_rcg,
          [ rcg_read_file/2,            % +File, -Game
            rcg_read_stream/2,          % +Stream, -Game
            rcg_parse_string/2,         % +Text, -Game
            rcg_playmode_name/2         % ?Id, ?Name
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(zlib)).
:- use_module(icp_sexp).

/** <module> Reading rcssserver's text game logs (rcg versions 4, 5 and 6)

A text game log starts with a line `ULG4`, `ULG5` or `ULG6`, then has one
s-expression per line:

    (server_param (goal_width 14.02) ...)   server parameters
    (player_param ...)                      heterogeneous player parameters
    (player_type (id 0) (player_size 0.3) ...)
    (playmode 1 play_on)                    play mode change at cycle 1
    (team 1 NameL NameR 0 0)                team names and score
    (msg 1 1 "text")                        a message board line
    (show 1 (pm 3) (tm NameL NameR 0 0)
            ((b) X Y VX VY)
            ((l 1) TYPE STATE X Y VX VY BODY NECK [PX PY]
                   (v h 90) [(fp D A)] (s ...) [(f l 2)] (c ...))
            ...)                            one cycle of the game

(`(pm N)` and `(tm ...)` are written by rcssserver's monitor serializer;
logs of other writers leave them out and rely on the `playmode` and
`team` lines; a doubly wrapped `((pm N))` is accepted too.)  STATE is a
bit set written in hex (`0x1` standing, `0x2` kicking, `0x8` goalie;
`0` a disabled player).  Angles are degrees, positions metres, y down.

A log compressed with gzip (`.rcg.gz`) is read as well.

The reader is tolerant: a line it does not understand is skipped and
counted (with the first few line numbers and reasons kept), so a log cut
short by a killed server still replays up to its last complete cycle.
Known lines that the viewer does not use (`team_graphic_l`, `draw`, ...)
are counted as ignored.

The result is a dict:

    game{version:V, params:ServerParams, player_param:PP,
         player_types:[Dict], frames:[Frame], messages:[Msg],
         stats:stats{lines:N, shows:N, skipped:N, ignored:N,
                     skipped_examples:[skip(Line, Reason)]}}

    Frame = frame{t:T, pm:PlayMode, teams:[L,R], score:[SL,SR],
                  ball:[X,Y,VX,VY],
                  players:[[Side,Unum,Type,State,X,Y,VX,VY,Body,Neck]]}

with strings for names and modes (ready for library(http/json)).

@see icp_sexp.pl for the token syntax.
*/

:- multifile prolog:message//1.

prolog:message(error(domain_error(rcg_header, binary(V)), context(_, File))) -->
    !,
    [ '~w: a binary game log (rcg version ~w); only the text versions 4, 5 and 6 are read (rcgconvert converts)'-
      [File, V] ].
prolog:message(error(domain_error(rcg_header, Found), context(_, File))) -->
    [ '~w: not a text game log (rcg version 4, 5 or 6): first line is ~q'-
      [File, Found] ].

%!  rcg_read_file(+File, -Game) is det.
%
%   Game is the parsed content of the text game log File.  Throws
%   existence_error(source_sink, File) if it cannot be opened and
%   domain_error(rcg_header, Line) if it is not a text rcg.

rcg_read_file(File, Game) :-
    must_be(ground, File),
    binary_header_check(File),
    setup_call_cleanup(
        open_log(File, [encoding(utf8)], In),
        catch(rcg_read_stream(In, Game),
              error(domain_error(rcg_header, H), _),
              throw(error(domain_error(rcg_header, H), context(rcg_read_file/2, File)))),
        close(In)).

% open_log(+File, +Options, -Stream): a gzip-compressed log (rcssserver
% writes them with --server::game_log_compression) is read through zlib.
open_log(File, Options, In) :-
    (   gzipped(File)
    ->  gzopen(File, read, In, Options)
    ;   open(File, read, In, Options)
    ).

gzipped(File) :-
    setup_call_cleanup(
        open(File, read, In, [type(binary)]),
        ( get_byte(In, B1), get_byte(In, B2) ),
        close(In)),
    B1 == 0x1f, B2 == 0x8b.

% A binary log (versions 1-3) starts with "ULG" and a byte 1..3: say so
% before reading it as text.
binary_header_check(File) :-
    setup_call_cleanup(
        open_log(File, [type(binary)], In),
        ( length(Bytes, 4), maplist(get_byte(In), Bytes) ),
        close(In)),
    (   Bytes = [0'U, 0'L, 0'G, V], V >= 1, V =< 3
    ->  throw(error(domain_error(rcg_header, binary(V)), context(rcg_read_file/2, File)))
    ;   true
    ).

%!  rcg_parse_string(+Text, -Game) is det.
%
%   Like rcg_read_file/2 on the text of a log (a string or atom).

rcg_parse_string(Text, Game) :-
    setup_call_cleanup(
        open_string(Text, In),
        rcg_read_stream(In, Game),
        close(In)).

%!  rcg_read_stream(+In, -Game) is det.
%
%   Reads a text game log from the stream In up to its end.

rcg_read_stream(In, Game) :-
    header(In, Version),
    State0 = st(before_kick_off, ["", ""], [0, 0]),
    Acc0 = acc([], [], _{}, _{}, [], 0, 0, 0, []),
    lines(In, 2, State0, Acc0, Acc, Lines),
    Acc = acc(FramesR, TypesR, Params, PlayerParam, MsgsR, Shows, Skipped, Ignored, ExR),
    reverse(FramesR, Frames),
    reverse(TypesR, Types),
    reverse(MsgsR, Msgs),
    reverse(ExR, Examples),
    Game = game{version:Version, params:Params, player_param:PlayerParam,
                player_types:Types, frames:Frames, messages:Msgs,
                stats:stats{lines:Lines, shows:Shows, skipped:Skipped,
                            ignored:Ignored, skipped_examples:Examples}}.

header(In, Version) :-
    read_line_to_codes(In, Line0),
    (   Line0 == end_of_file
    ->  domain_error(rcg_header, end_of_file)
    ;   strip_blanks(Line0, Line),
        (   Line = [0'U, 0'L, 0'G, D],
            code_type(D, digit(Version)),
            memberchk(Version, [4, 5, 6])
        ->  true
        ;   length(Line, Len), Len > 40
        ->  length(Prefix, 40), append(Prefix, _, Line),
            atom_codes(A, Prefix),
            domain_error(rcg_header, A)
        ;   atom_codes(A, Line),
            domain_error(rcg_header, A)
        )
    ).

strip_blanks(Codes, Stripped) :-
    atom_codes(A, Codes),
    normalize_space(codes(Stripped), A).

% The accumulator: acc(FramesRev, TypesRev, ServerParams, PlayerParam,
% MessagesRev, Shows, Skipped, Ignored, SkipExamplesRev).
% lines(+In, +LineNo, +State, +Acc0, -Acc, -LineCount)
lines(In, N, State0, Acc0, Acc, Count) :-
    read_line_to_string(In, Codes),
    (   Codes == end_of_file
    ->  Acc = Acc0, Count is N - 1
    ;   line(Codes, N, State0, State, Acc0, Acc1),
        N1 is N + 1,
        lines(In, N1, State, Acc1, Acc, Count)
    ).

line(Codes, N, State0, State, Acc0, Acc) :-
    (   split_string(Codes, "", " \t\r\n", [""])
    ->  State = State0, Acc = Acc0
    ;   catch(sexp_parse_line(Codes, Term), error(syntax_error(sexp(Why)), _), (Term = bad(Why)))
    ->  (   Term = bad(Why)
        ->  State = State0, skip(N, syntax(Why), Acc0, Acc)
        ;   catch(item(Term, State0, State, Acc0, Acc), error(rcg_item(Why), _),
                  ( State = State0, skip(N, Why, Acc0, Acc) ))
        ->  true
        ;   State = State0,
            skip(N, not_understood, Acc0, Acc)
        )
    ).

skip(N, Why, acc(F, T, P, PP, M, S, Sk0, I, Ex0),
             acc(F, T, P, PP, M, S, Sk, I, Ex)) :-
    Sk is Sk0 + 1,
    length(Ex0, K),
    (   K < 10
    ->  Ex = [skip(N, Why)|Ex0]
    ;   Ex = Ex0
    ).

bad_item(Why) :-
    throw(error(rcg_item(Why), _)).

% item(+Term, +State0, -State, +Acc0, -Acc): one line of the log.
item([show, T|Items], State0, State, Acc0, Acc) :-
    !,
    must_number(T, show_time),
    show_items(Items, State0, State, none, Ball, [], PlayersR),
    (   Ball == none
    ->  bad_item(show_without_ball)
    ;   true
    ),
    reverse(PlayersR, Players),
    State = st(PM, Teams, Score),
    atom_string(PM, PMS),
    Frame = frame{t:T, pm:PMS, teams:Teams, score:Score, ball:Ball, players:Players},
    Acc0 = acc(F, Ty, P, PP, M, S0, Sk, I, Ex),
    S is S0 + 1,
    Acc = acc([Frame|F], Ty, P, PP, M, S, Sk, I, Ex).
item([playmode, T, Mode], st(_, Teams, Score), st(Mode, Teams, Score), Acc, Acc) :-
    !,
    must_number(T, playmode_time),
    must_be_atom(Mode, playmode).
item([team, T, L, R, SL, SR|_], st(PM, _, _), st(PM, Teams, [SL, SR]), Acc, Acc) :-
    !,
    must_number(T, team_time),
    must_number(SL, score), must_number(SR, score),
    team_names(L, R, Teams).
item([server_param|Pairs], S, S, acc(F, T, P0, PP, M, Sh, Sk, I, Ex),
                                 acc(F, T, P, PP, M, Sh, Sk, I, Ex)) :-
    !,
    pairs_dict(Pairs, P0, P).
item([player_param|Pairs], S, S, acc(F, T, P, PP0, M, Sh, Sk, I, Ex),
                                  acc(F, T, P, PP, M, Sh, Sk, I, Ex)) :-
    !,
    pairs_dict(Pairs, PP0, PP).
item([player_type|Pairs], S, S, acc(F, T0, P, PP, M, Sh, Sk, I, Ex),
                                 acc(F, [Type|T0], P, PP, M, Sh, Sk, I, Ex)) :-
    !,
    pairs_dict(Pairs, _{}, Type).
item([msg, T, _Board, str(Text)|_], S, S, acc(F, Ty, P, PP, M0, Sh, Sk, I, Ex),
                                           acc(F, Ty, P, PP, [Msg|M0], Sh, Sk, I, Ex)) :-
    !,
    must_number(T, msg_time),
    Msg = _{t:T, text:Text}.
item([Head|_], S, S, acc(F, T, P, PP, M, Sh, Sk, I0, Ex),
                     acc(F, T, P, PP, M, Sh, Sk, I, Ex)) :-
    ignored_head(Head),
    !,
    I is I0 + 1.

ignored_head(team_graphic_l).
ignored_head(team_graphic_r).
ignored_head(draw).
ignored_head(clear).

team_names(L, R, [LS, RS]) :-
    team_name(L, LS),
    team_name(R, RS).

team_name(null, "") :- !.
team_name(str(S), S) :- !.
team_name(A, S) :-
    (   atomic(A)
    ->  atom_string(A, S)
    ;   bad_item(team_name)
    ).

% show_items(+Items, +State0, -State, +Ball0, -Ball, +Ps0, -Ps)
show_items([], S, S, B, B, Ps, Ps).
show_items([Item|Items], S0, S, B0, B, Ps0, Ps) :-
    show_item(Item, S0, S1, B0, B1, Ps0, Ps1),
    show_items(Items, S1, S, B1, B, Ps1, Ps).

show_item([[H|T]], S0, S, B0, B, Ps0, Ps) :-       % ((pm N)), ((tm ...))
    memberchk(H, [pm, tm]),
    !,
    show_item([H|T], S0, S, B0, B, Ps0, Ps).
show_item([pm, Id], st(_, Teams, Score), st(PM, Teams, Score), B, B, Ps, Ps) :-
    !,
    (   rcg_playmode_name(Id, PM)
    ->  true
    ;   bad_item(playmode_id(Id))
    ).
show_item([tm, L, R, SL, SR|_], st(PM, _, _), st(PM, Teams, [SL, SR]), B, B, Ps, Ps) :-
    !,
    must_number(SL, score), must_number(SR, score),
    team_names(L, R, Teams).
show_item([[b]|Nums], S, S, _, Ball, Ps, Ps) :-
    !,
    (   Nums = [X, Y, VX, VY|_], maplist(number, [X, Y, VX, VY])
    ->  Ball = [X, Y, VX, VY]
    ;   Nums = [X, Y], number(X), number(Y)
    ->  Ball = [X, Y, 0, 0]
    ;   bad_item(ball)
    ).
show_item([[Side, Unum]|Rest], S, S, B, B, Ps, [P|Ps]) :-
    memberchk(Side, [l, r]),
    !,
    must_number(Unum, unum),
    leading_numbers(Rest, Nums),
    (   Nums = [Type, State, X, Y, VX, VY, Body, Neck|_]
    ->  true
    ;   Nums = [Type, State, X, Y, Body, Neck]
    ->  VX = 0, VY = 0
    ;   bad_item(player(Side, Unum))
    ),
    atom_string(Side, SideS),
    P = [SideS, Unum, Type, State, X, Y, VX, VY, Body, Neck].
show_item(_, S, S, B, B, Ps, Ps).                 % (v ..), counts, unknown extras

leading_numbers([X|Xs], [X|Ns]) :-
    number(X),
    !,
    leading_numbers(Xs, Ns).
leading_numbers(_, []).

must_number(X, What) :-
    (   number(X)
    ->  true
    ;   bad_item(expected_number(What))
    ).

must_be_atom(X, What) :-
    (   atom(X)
    ->  true
    ;   bad_item(expected_name(What))
    ).

% pairs_dict(+Pairs, +Dict0, -Dict): (name value) pairs, unknown shapes skipped.
pairs_dict([], D, D).
pairs_dict([Pair|Pairs], D0, D) :-
    (   Pair = [Name, Value], atom(Name), param_value(Value, V)
    ->  put_dict(Name, D0, V, D1)
    ;   D1 = D0
    ),
    pairs_dict(Pairs, D1, D).

param_value(N, N) :- number(N), !.
param_value(str(S), S) :- !.
param_value(A, S) :- atom(A), atom_string(A, S).

%!  rcg_playmode_name(?Id, ?Name) is nondet.
%
%   Name is the play mode with the number Id in rcssserver's table
%   (`PLAYMODE_STRINGS`, the numbers written as `(pm Id)`).

rcg_playmode_name(Id, Name) :-
    playmodes(Names),
    nth0(Id, Names, Name),
    Name \== ''.

playmodes([ '', before_kick_off, time_over, play_on, kick_off_l, kick_off_r,
            kick_in_l, kick_in_r, free_kick_l, free_kick_r, corner_kick_l,
            corner_kick_r, goal_kick_l, goal_kick_r, goal_l, goal_r,
            drop_ball, offside_l, offside_r, penalty_kick_l, penalty_kick_r,
            first_half_over, pause, human_judge, foul_charge_l,
            foul_charge_r, foul_push_l, foul_push_r, foul_multiple_attack_l,
            foul_multiple_attack_r, foul_ballout_l, foul_ballout_r,
            back_pass_l, back_pass_r, free_kick_fault_l, free_kick_fault_r,
            catch_fault_l, catch_fault_r, indirect_free_kick_l,
            indirect_free_kick_r, penalty_setup_l, penalty_setup_r,
            penalty_ready_l, penalty_ready_r, penalty_taken_l,
            penalty_taken_r, penalty_miss_l, penalty_miss_r,
            penalty_score_l, penalty_score_r, illegal_defense_l,
            illegal_defense_r, penalty_onfield_l, penalty_onfield_r,
            penalty_foul_l, penalty_foul_r, goalie_catch_ball_l,
            goalie_catch_ball_r
          ]).
