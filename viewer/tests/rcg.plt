/*  Tests of the s-expression reader and the rcg game log parser.
    Run: swipl tests/run_plunit.pl viewer/tests/rcg.plt
*/
:- use_module('../prolog/icp_sexp').
:- use_module('../prolog/icp_rcg').
:- use_module(replay_fixture).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(zlib)).
:- use_module(library(readutil)).

fixture_game(Options, Game) :-
    tmp_file(fixture, Base),
    atom_concat(Base, '.rcg', File),
    fixture_write_rcg(File, Options),
    rcg_read_file(File, Game),
    delete_file(File).

frame_at(Game, T, Frame) :-
    member(Frame, Game.frames),
    Frame.t =:= T,
    !.

player_in(Frame, Side, Unum, P) :-
    member(P, Frame.players),
    P = [Side, Unum|_],
    !.

:- begin_tests(sexp).

test(tokens) :-
    sexp_parse(`(show 1 (pm 2) ((b) 0 -1.5e-05 +3 0x1f) "a \\" b" l)`, T),
    assertion(T == [show, 1, [pm, 2], [[b], 0, -1.5e-05, 3, 31], str("a \" b"), l]).
test(number_like_atoms) :-
    sexp_parse(`(1e 0x -. 12abc inf nan)`, T),
    assertion(T == ['1e', '0x', '-.', '12abc', inf, nan]).
test(several) :-
    sexp_parse_all(`(a) (b (c))  `, Ts),
    assertion(Ts == [[a], [b, [c]]]).
test(unbalanced_open, error(syntax_error(sexp(unbalanced_open)))) :-
    sexp_parse(`(show 1 ((b) 1 2)`, _).
test(unbalanced_close, error(syntax_error(sexp(unbalanced_close)))) :-
    sexp_parse(`(a))`, _).
test(unterminated_string, error(syntax_error(sexp(unterminated_string)))) :-
    sexp_parse(`(msg 1 "abc)`, _).

% The fast path (the system's term reader) and the tokenizer agree on
% every line of a log, including hexadecimal states, exponents and names
% that Prolog would read as variables.
test(fast_path_agrees_with_the_tokenizer) :-
    tmp_file(fixture, F),
    fixture_write_rcg(F, [version(6)]),
    read_file_to_string(F, Text, []),
    delete_file(F),
    split_string(Text, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines1),
    Extra = [ "(show 7 (pm 3) (tm HELIOS2023 Opp_Team 1 0) ((b) 1e-05 -2.5E+01 0 0) ((l 1) 0 0x1f 0 0 0 0 0 0))",
              "(team 3 _x Zed 0 0)",
              "(a (b () c) ((d)))" ],
    append(Lines1, Extra, Lines),
    forall(( member(L, Lines), \+ sub_string(L, _, _, _, "\"") ),
           ( sexp_parse_line(L, Fast),
             string_codes(L, Cs),
             sexp_parse(Cs, Slow),
             assertion(Fast == Slow) )).

:- end_tests(sexp).

:- begin_tests(rcg).

test(playmode_table) :-
    assertion(rcg_playmode_name(1, before_kick_off)),
    assertion(rcg_playmode_name(3, play_on)),
    assertion(rcg_playmode_name(14, goal_l)),
    assertion(rcg_playmode_name(16, drop_ball)),
    assertion(\+ rcg_playmode_name(0, _)).

test(fixture_v5) :-
    fixture_game([], G),
    assertion(G.version == 5),
    length(G.frames, N),
    assertion(N == 41),
    assertion(G.stats.shows == 41),
    assertion(G.stats.skipped == 0),
    assertion(G.params.goal_width =:= 14.02),
    assertion(G.params.landmark_file == "~/.rcssserver-landmark.xml"),
    G.player_types = [Type0],
    assertion(Type0.player_size =:= 0.3).

test(ball_and_players_per_cycle, forall(member(T, [0, 1, 12, 35, 40]))) :-
    fixture_game([], G),
    frame_at(G, T, F),
    fixture_ball(T, BX, BY),
    F.ball = [X, Y, VX, VY],
    assertion(abs(X - BX) < 1e-4),
    assertion(abs(Y - BY) < 1e-4),
    assertion(VX =:= 0.75), assertion(VY =:= 0.1),
    forall(member(S-U, [l-2, l-3, r-1]),
           ( atom_string(S, SS),
             player_in(F, SS, U, P),
             P = [_, _, Type, _State, PX, PY|_],
             fixture_player(S, U, T, EX, EY),
             assertion(Type == 0),
             assertion(abs(PX - EX) < 1e-4),
             assertion(abs(PY - EY) < 1e-4) )).

test(goalie_state_is_hex) :-
    fixture_game([], G),
    frame_at(G, 5, F),
    player_in(F, "r", 1, P),
    nth0(3, P, State),
    assertion(State =:= 0x9),
    nth0(8, P, Body),
    assertion(Body =:= 180.0).

test(playmode_and_score) :-
    fixture_game([], G),
    forall(member(T, [0, 1, 20, 34, 35, 40]),
           ( frame_at(G, T, F),
             fixture_playmode(T, PM), atom_string(PM, PMS),
             assertion(F.pm == PMS) )),
    frame_at(G, 34, F34), assertion(F34.score == [0, 0]),
    frame_at(G, 35, F35), assertion(F35.score == [1, 0]),
    assertion(F35.teams == ["Alpha", "Beta"]).

test(v6_with_focus_point) :-
    fixture_game([version(6)], G),
    assertion(G.version == 6),
    length(G.frames, 41),
    frame_at(G, 12, F),
    fixture_ball(12, BX, _),
    F.ball = [X|_],
    assertion(abs(X - BX) < 1e-4).

test(wrapped_pm_tm_as_in_the_brief) :-
    fixture_game([pm_wrapped(true)], G),
    frame_at(G, 36, F),
    assertion(F.pm == "goal_l"),
    assertion(F.score == [1, 0]).

test(skips_and_counts_what_it_does_not_understand) :-
    fixture_game([junk(true)], G),
    length(G.frames, N),
    assertion(N == 41),
    assertion(G.stats.skipped == 3),
    assertion(G.stats.ignored == 1),
    G.stats.skipped_examples = [skip(L1, W1)|_],
    assertion(integer(L1)),
    assertion(W1 = syntax(_)).

% A show line as rcssserver 19 writes it: arm pointing, focus, counts.
test(rcssserver_style_line) :-
    rcg_parse_string("ULG5\n(playmode 0 before_kick_off)\n(team 0 HELIOS null 0 0)\n(show 3 (pm 4) (tm HELIOS null 0 0) ((b) 0 0 0 0) ((l 1) 0 0x9 -49 0 0 0 -0.0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 1 0 0 0 0 0 0)) ((l 2) 3 0x3 -10.5 2.25 0.1 -0.05 35.5 -20 -5.2 1.3 (v l 180) (s 7870.2 0.98 1 130590) (f l 1) (c 3 10 2 0 1 1 1 0 0 1 0)) ((r 1) 0 0 0 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0)))\n", G),
    G.frames = [F],
    assertion(F.t == 3),
    assertion(F.pm == "kick_off_l"),
    assertion(F.teams == ["HELIOS", ""]),
    player_in(F, "l", 2, P),
    assertion(P == ["l", 2, 3, 3, -10.5, 2.25, 0.1, -0.05, 35.5, -20]),
    player_in(F, "r", 1, R),
    nth0(3, R, RState),
    assertion(RState == 0).

test(show_without_pm_keeps_playmode_line) :-
    rcg_parse_string("ULG4\n(playmode 7 corner_kick_r)\n(show 7 ((b) 52.5 34 0 0))\n", G),
    G.frames = [F],
    assertion(F.pm == "corner_kick_r"),
    assertion(F.players == []).

test(truncated_last_line) :-
    rcg_parse_string("ULG5\n(show 1 (pm 3) ((b) 1 2 0 0))\n(show 2 (pm 3) ((b) 1.5 2", G),
    length(G.frames, 1),
    assertion(G.stats.skipped == 1).

test(show_without_ball_is_skipped) :-
    rcg_parse_string("ULG5\n(show 1 (pm 3) ((l 1) 0 0x1 0 0 0 0 0 0))\n", G),
    assertion(G.frames == []),
    G.stats.skipped_examples = [skip(2, Why)],
    assertion(Why == show_without_ball).

test(gzip_compressed_log) :-
    tmp_file(fixture, Base),
    atom_concat(Base, '.rcg', Plain),
    atom_concat(Plain, '.gz', Gz),
    fixture_write_rcg(Plain, []),
    read_file_to_codes(Plain, Codes, [type(binary)]),
    setup_call_cleanup(gzopen(Gz, write, Out, [type(binary)]),
                       maplist(put_byte(Out), Codes),
                       close(Out)),
    rcg_read_file(Gz, G),
    delete_file(Plain), delete_file(Gz),
    length(G.frames, N),
    assertion(N == 41),
    frame_at(G, 20, F),
    fixture_ball(20, BX, _),
    F.ball = [X|_],
    assertion(abs(X - BX) < 1e-4).

test(not_a_text_log, error(domain_error(rcg_header, _))) :-
    rcg_parse_string("(show 1 ((b) 0 0 0 0))\n", _).
test(binary_log, error(domain_error(rcg_header, _))) :-
    atom_codes(Bin, [0'U, 0'L, 0'G, 3, 0, 1, 2]),
    rcg_parse_string(Bin, _).
test(binary_log_file) :-
    tmp_file(bin, F),
    setup_call_cleanup(
        ( open(F, write, O, [type(binary)]), maplist(put_byte(O), [0'U, 0'L, 0'G, 3, 0, 2, 255, 254]), close(O) ),
        catch(rcg_read_file(F, _), E, true),
        delete_file(F)),
    assertion(E = error(domain_error(rcg_header, binary(3)), _)),
    message_to_codes(E, Msg),
    assertion(sub_atom(Msg, _, _, _, 'binary game log')).
test(missing_file, error(existence_error(source_sink, _))) :-
    rcg_read_file('/nonexistent/game.rcg', _).
test(header_error_names_the_file) :-
    tmp_file(notrcg, F),
    setup_call_cleanup(
        ( open(F, write, O), format(O, "hello~n", []), close(O) ),
        catch(rcg_read_file(F, _), E, true),
        delete_file(F)),
    assertion(E = error(domain_error(rcg_header, hello), context(_, F))),
    message_to_codes(E, Codes),
    assertion(sub_atom(Codes, _, _, _, 'not a text game log')).

message_to_codes(E, Atom) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(S), print_message_lines(current_output, '', Lines)),
    atom_string(Atom, S).

:- end_tests(rcg).
