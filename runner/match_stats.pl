:- module(match_stats,
          [ match_stats/2,        % +Game, -Stats
            stats_table/3,        % +Stats, +Header, -Markdown
            stats_csv/3           % +Stats, +Scope, -Csv
          ]).
/** <module> Match statistics from a game log (scripts/match_stats)

    swipl runner/match_stats.pl RUN.rcg|DIR [--csv FILE] [--md FILE]

Reads the game log (with DIR: DIR/run.rcg, and DIR/outcome.json of
scripts/run_match for the header; DIR/stats.md, DIR/stats.csv (teams),
DIR/stats_halves.csv and DIR/stats_players.csv are then written too) and
prints markdown tables: one row per team, per team and half, per player:

  - touches: a kick that reached the ball (state 0x2), a successful tackle
    (0x1000 without 0x2000) or a catch (0x10), in the cycle the server
    executed it; kicks of one player with no other touch between and at
    most 3 cycles apart are one (compound) kick;
  - a kick in play (in play_on or in the kicker's own restart) is a
    *shot* when the ball's undisturbed path (its decay, rcssserver's
    ball_decay) crosses the opponents' goal line within 2 m of the goal
    mouth, *on target* within the posts (and every kick after which the
    kicker's team scores before anyone touches the ball);
    otherwise a *pass*: *completed* when the next touch is a teammate's,
    *failed* when it is an opponent's or play stops first (ball out,
    offside, a foul, ...); the kicker's own next touch makes it a
    *dribble* (not a pass). A kick with nothing after it in the log counts
    for nothing;
  - possession: the share of the play_on cycles whose last touch was the
    team's;
  - ball location: the share of the play_on cycles the ball was in the
    team's own third (its goal's), the middle third, the opponents' third;
  - goals: the score of the last cycle; per half, the goals called in it;
    a player's, the goals its team scored with its kick the last touch.

Halves are `half_time` seconds of `simulator_step` ms each (the log's
server parameters; cycles 0 to N are the first half).
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(http/json)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../viewer/prolog/icp_rcg'], Rcg),
   use_module(Rcg).

:- initialization(main, main).

main(Argv) :-
    catch(run(Argv), E, (print_message(error, E), halt(1))),
    halt(0).

run(Argv) :-
    args(Argv, Target, Opts),
    (   exists_directory(Target)
    ->  atom_concat(Target, '/run.rcg', Log),
        atom_concat(Target, '/outcome.json', OutcomeFile),
        atom_concat(Target, '/stats.csv', DefCsv), atom_concat(Target, '/stats.md', DefMd)
    ;   Log = Target, OutcomeFile = '', DefCsv = '', DefMd = ''
    ),
    (   exists_file(Log) -> true
    ;   format(user_error, "match_stats: no game log ~w~n", [Log]), halt(2)
    ),
    rcg_read_file(Log, Game),
    match_stats(Game, Stats),
    header(OutcomeFile, Game, Header),
    stats_table(Stats, Header, Md),
    stats_csv(Stats, teams, Csv),
    stats_csv(Stats, halves, CsvH), stats_csv(Stats, players, CsvP),
    (   DefCsv == '' -> true
    ;   atom_concat(Target, '/stats_halves.csv', FH), write_if(FH, CsvH),
        atom_concat(Target, '/stats_players.csv', FP), write_if(FP, CsvP)
    ),
    option(csv(CsvFile), Opts, DefCsv),
    option(md(MdFile), Opts, DefMd),
    write_if(CsvFile, Csv),
    write_if(MdFile, Md),
    format("~s", [Md]).

args([], _, _) :- !, usage.
args(Argv, Target, Opts) :- args(Argv, Target0, [], Opts), nonvar(Target0), !, Target = Target0.
args(_, _, _) :- usage.
args([], _, Opts, Opts).
args(['--csv', F|T], X, O0, O) :- !, args(T, X, [csv(F)|O0], O).
args(['--md', F|T], X, O0, O) :- !, args(T, X, [md(F)|O0], O).
args([A|_], _, _, _) :- sub_atom(A, 0, _, _, '--'), !,
    format(user_error, "match_stats: unknown option ~w~n", [A]), usage.
args([A|T], A, O0, O) :- args(T, _, O0, O).

usage :-
    format(user_error, "usage: scripts/match_stats RUN.rcg|DIR [--csv FILE] [--md FILE]~n", []),
    halt(2).

write_if('', _) :- !.
write_if(File, Text) :-
    setup_call_cleanup(open(File, write, O), format(O, "~s", [Text]), close(O)).

% --- the statistics

%!  match_stats(+Game, -Stats) is det.
%
%   Stats = stats{cycles:N, play_on:N, half_cycles:N,
%                 teams:[l-TeamStats, r-TeamStats], halves:[H-[l-TS, r-TS]],
%                 players:[(Side-Unum)-PlayerStats]},
%   TeamStats a dict of name, goals, shots, on_target, passes, completed,
%   pass_pct, dribbles, possession_pct, own_third_pct, middle_pct,
%   opp_third_pct; PlayerStats of goals, shots, on_target, passes,
%   completed, pass_pct, dribbles.

match_stats(Game, Stats) :-
    Frames = Game.frames,
    param(Game, ball_decay, 0.94, Decay),
    param(Game, goal_width, 14.02, GoalWidth),
    touches(Frames, Touches),
    compound(Touches, Kicks),
    maplist(classify(Frames, Kicks, Decay, GoalWidth), Kicks, Verdicts),
    possession(Frames, Touches, PlayOn, Poss),
    thirds(Frames, Thirds),
    (   last(Frames, Last) -> Last.score = [SL, SR], Last.teams = [NL, NR], Cycles = Last.t
    ;   SL = 0, SR = 0, NL = "", NR = "", Cycles = 0
    ),
    team_stats(l, NL, SL, Verdicts, Poss, Thirds, TL),
    team_stats(r, NR, SR, Verdicts, Poss, Thirds, TR),
    goals(Frames, Goals),
    half_cycles(Game, HC),
    half_of(HC, Cycles, NHalves),
    findall(H-[l-HL, r-HR],
            ( between(1, NHalves, H),
              include(frame_in_half(HC, H), Frames, HFrames),
              include(verdict_in_half(HC, H), Verdicts, HVerdicts),
              possession(HFrames, Touches, _, HPoss), thirds(HFrames, HThirds),
              aggregate_all(count, ( member(goal(l, TG), Goals), half_of(HC, TG, H) ), GL),
              aggregate_all(count, ( member(goal(r, TG), Goals), half_of(HC, TG, H) ), GR),
              team_stats(l, NL, GL, HVerdicts, HPoss, HThirds, HL),
              team_stats(r, NR, GR, HVerdicts, HPoss, HThirds, HR) ),
            Halves),
    players(Verdicts, Kicks, Goals, Players),
    Stats = stats{cycles: Cycles, play_on: PlayOn, half_cycles: HC,
                  teams: [l-TL, r-TR], halves: Halves, players: Players}.

half_cycles(Game, HC) :-
    param(Game, half_time, 300, Secs), param(Game, simulator_step, 100, Ms),
    HC0 is round(Secs * 1000 / Ms),
    ( HC0 > 0 -> HC = HC0 ; HC = 3000 ).

half_of(HC, T, H) :- ( T =< HC -> H = 1 ; H is 1 + (T - 1) // HC ).

frame_in_half(HC, H, F) :- half_of(HC, F.t, H).
verdict_in_half(HC, H, verdict(_, _, T, _)) :- half_of(HC, T, H).

%   goal(Side, Half, Cycle): a cycle whose play mode becomes goal_Side.
goals(Frames, Goals) :-
    goals(Frames, "", Goals0),
    Goals = Goals0.
goals([], _, []).
goals([F|Fs], Prev, Goals) :-
    (   goal_mode(F.pm, S), \+ goal_mode(Prev, S)
    ->  Goals = [goal(S, F.t)|Rest]
    ;   Goals = Rest
    ),
    goals(Fs, F.pm, Rest).

goal_mode(PM, l) :- sub_string(PM, 0, _, _, "goal_l").
goal_mode(PM, r) :- sub_string(PM, 0, _, _, "goal_r").

%   Per player: its kicks' verdicts, and the goals its kick was the last touch of.
players(Verdicts, Kicks, Goals, Players) :-
    findall(S-U, member(verdict(S, U, _, _), Verdicts), Ks0), sort(Ks0, Ks),
    maplist(player_stats(Verdicts, Kicks, Goals), Ks, Players).

player_stats(Verdicts, Kicks, Goals, S-U, (S-U)-P) :-
    include(kick_by(S, U), Verdicts, Mine),
    kick_counts(Mine, player, C),
    aggregate_all(count, ( member(goal(S, TG), Goals), scorer(Kicks, TG, S-U) ), Scored),
    P = C.put(goals, Scored).

%   The shots, passes and dribbles among Verdicts, as the tables count
%   them, in a dict tagged Tag.
kick_counts(Verdicts, Tag, Tag{shots: Shots, on_target: OnTarget, passes: Passes,
                              completed: Completed, pass_pct: PassPct, dribbles: Dribbles}) :-
    count(verdict(_, _, _, shot(_)), Verdicts, Shots),
    count(verdict(_, _, _, shot(on_target)), Verdicts, OnTarget),
    count(verdict(_, _, _, pass(_)), Verdicts, Passes),
    count(verdict(_, _, _, pass(completed)), Verdicts, Completed),
    count(verdict(_, _, _, dribble), Verdicts, Dribbles),
    pct(Completed, Passes, PassPct).

kick_by(S, U, verdict(S1, U1, _, _)) :- S1 == S, U1 == U.
kick_side(S, verdict(S1, _, _, _)) :- S1 == S.

scorer(Kicks, TG, Who) :-
    findall(T-(S-U), ( member(kick(T, _, S, U, _, _), Kicks), T < TG ), Before),
    last(Before, _-Who).

param(Game, Name, Default, Value) :-
    (   get_dict(params, Game, P), is_dict(P), get_dict(Name, P, V), number(V)
    ->  Value = V
    ;   Value = Default
    ).

%   touch(T, Side, Unum, Kind, ModeBefore, Ball): every touch in cycle order.
touches(Frames, Touches) :-
    touches(Frames, "before_kick_off", Touches).
touches([], _, []).
touches([F|Fs], Prev, Touches) :-
    include(touching, F.players, Ps),
    maplist(touch_of(F, Prev), Ps, Here),
    append(Here, Rest, Touches),
    touches(Fs, F.pm, Rest).

touching([_, _, _, State|_]) :-
    integer(State),
    (   State /\ 0x2 =\= 0
    ;   State /\ 0x10 =\= 0
    ;   State /\ 0x1000 =\= 0, State /\ 0x2000 =:= 0
    ), !.

touch_of(F, Prev, [Side, Unum, _, State|_], touch(F.t, S, Unum, Kind, Prev, F.ball)) :-
    atom_string(S, Side),
    (   State /\ 0x2 =\= 0 -> Kind = kick
    ;   State /\ 0x10 =\= 0 -> Kind = catch
    ;   Kind = tackle
    ).

%   Kicks of one player with no other touch between, <= 3 cycles apart:
%   one kick(T0, T, Side, Unum, ModeBefore, Ball) (first cycle, last cycle, last ball).
compound([], []).
compound([touch(T, S, U, kick, M, B)|Ts], [kick(T, TL, S, U, M, BL)|Ks]) :- !,
    chain(Ts, S, U, T, B, TL, BL, Rest),
    compound(Rest, Ks).
compound([_|Ts], Ks) :- compound(Ts, Ks).

chain([touch(T, S, U, kick, _, B)|Ts], S, U, T0, _, TL, BL, Rest) :-
    T - T0 =< 3, !,
    chain(Ts, S, U, T, B, TL, BL, Rest).
chain(Ts, _, _, T, B, T, B, Ts).

in_play(S, Mode) :-
    (   Mode == "play_on" -> true
    ;   sub_string(Mode, _, 2, 0, Suffix), atom_string(S, Sd), string_concat("_", Sd, Suffix),
        \+ sub_string(Mode, 0, _, _, "goal_")
    ->  true
    ;   Mode == "goal_kick_l", S == l -> true     % not a goal: a restart
    ;   Mode == "goal_kick_r", S == r
    ).

%   verdict(Side, Unum, Cycle, What) with What one of shot(OnTarget),
%   pass(completed|failed), dribble, none; Cycle the kick's first.
classify(Frames, Kicks, Decay, GoalWidth, kick(T0, T, S, U, Mode, Ball), verdict(S, U, T0, What)) :-
    (   \+ in_play(S, Mode)
    ->  What = none
    ;   shot_line(S, Ball, Decay, GoalWidth, Shot), Shot \== none
    ->  What = shot(Shot)
    ;   next_event(Frames, Kicks, T0, T, Event),
        (   Event = scored(S) -> What = shot(on_target)
        ;   Event = touch(S, U) -> What = dribble
        ;   Event = touch(S, _) -> What = pass(completed)
        ;   Event = touch(_, _) -> What = pass(failed)
        ;   Event = stopped -> What = pass(failed)
        ;   Event = scored(_) -> What = pass(failed)
        ;   What = none
        )
    ).

%   on_target, wide (within 2 m of the mouth) or none: where the ball's
%   path, undisturbed, crosses the opponents' goal line.
shot_line(S, [X, Y, VX, VY], Decay, GoalWidth, Verdict) :-
    (   S == l -> Dir = 1 ; Dir = -1 ),
    GX is 52.5 * Dir,
    Reach is X + VX / (1 - Decay),
    (   Dir * VX > 0, Dir * Reach >= 52.5
    ->  YC is Y + VY * (GX - X) / VX,
        Half is GoalWidth / 2,
        (   abs(YC) =< Half -> Verdict = on_target
        ;   abs(YC) =< Half + 2 -> Verdict = wide
        ;   Verdict = none
        )
    ;   Verdict = none
    ).

%   What happens first after a kick (its first cycle T0, last T): the
%   next touch by anyone else or by the kicker (touch(Side, Unum)), a goal
%   (scored(Side)), play stopping (stopped), or nothing (end).
next_event(Frames, Kicks, _T0, T, Event) :-
    (   member(kick(K0, _, S2, U2, _, _), Kicks), K0 > T
    ->  NextT = K0, Next = touch(S2, U2)
    ;   NextT = inf, Next = end
    ),
    other_touch_before(Frames, T, NextT, Next, Event).

% A catch or tackle (not a kick) may come first, and so may the end of play.
other_touch_before(Frames, T, NextT, Next, Event) :-
    (   member(F, Frames), F.t > T, ( NextT == inf -> true ; F.t =< NextT ),
        frame_event(F, T, NextT, Next, E)
    ->  Event = E
    ;   Event = Next
    ).

frame_event(F, _, NextT, Next, E) :-
    include(touching, F.players, Ps), Ps \== [],
    \+ ( F.t == NextT ),
    !,
    Ps = [[Side, U|_]|_], atom_string(S, Side),
    ( Next = touch(S, U), F.t == NextT -> E = Next ; E = touch(S, U) ).
frame_event(F, _, NextT, Next, Next) :-
    F.t == NextT, !.
frame_event(F, _, _, _, E) :-
    F.pm \== "play_on",
    (   sub_string(F.pm, 0, _, _, "goal_l") -> E = scored(l)
    ;   sub_string(F.pm, 0, _, _, "goal_r") -> E = scored(r)
    ;   E = stopped
    ).

possession(Frames, Touches, PlayOn, l-L+r-R) :-
    possession(Frames, Touches, none, 0, 0, 0, PlayOn, L, R).
possession([], _, _, N, L, R, N, L, R).
possession([F|Fs], Touches, Last0, N0, L0, R0, N, L, R) :-
    T = F.t,
    last_touch(Touches, T, Last0, Last, Rest),
    (   F.pm == "play_on"
    ->  N1 is N0 + 1,
        (   Last == l -> L1 is L0 + 1, R1 = R0
        ;   Last == r -> R1 is R0 + 1, L1 = L0
        ;   L1 = L0, R1 = R0
        )
    ;   N1 = N0, L1 = L0, R1 = R0
    ),
    possession(Fs, Rest, Last, N1, L1, R1, N, L, R).

last_touch([touch(T1, S, _, _, _, _)|Ts], T, _, Last, Rest) :- T1 =< T, !,
    last_touch(Ts, T, S, Last, Rest).
last_touch(Ts, _, Last, Last, Ts).

thirds(Frames, thirds(Lo, Mid, Hi)) :-
    include([F]>>get_dict(pm, F, "play_on"), Frames, On),
    foldl(third, On, 0-0-0, Lo-Mid-Hi).

third(F, Lo0-M0-Hi0, Lo-M-Hi) :-
    F.ball = [X|_],
    (   X < -17.5 -> Lo is Lo0 + 1, M = M0, Hi = Hi0
    ;   X > 17.5 -> Hi is Hi0 + 1, M = M0, Lo = Lo0
    ;   M is M0 + 1, Lo = Lo0, Hi = Hi0
    ).

team_stats(S, Name, Goals, Verdicts, l-PL+r-PR, thirds(Lo, Mid, Hi), T) :-
    include(kick_side(S), Verdicts, Ours),
    kick_counts(Ours, counts, C),
    (   S == l -> Own = PL, Their = PR, OwnThird = Lo, OppThird = Hi
    ;   Own = PR, Their = PL, OwnThird = Hi, OppThird = Lo
    ),
    TotalPoss is Own + Their, pct(Own, TotalPoss, PossPct),
    N is Lo + Mid + Hi,
    pct(OwnThird, N, OwnPct), pct(Mid, N, MidPct), pct(OppThird, N, OppPct),
    T = team{name: Name, goals: Goals, shots: C.shots, on_target: C.on_target,
             passes: C.passes, completed: C.completed, pass_pct: C.pass_pct,
             dribbles: C.dribbles, possession_pct: PossPct,
             own_third_pct: OwnPct, middle_pct: MidPct, opp_third_pct: OppPct}.

count(Pattern, List, N) :-
    aggregate_all(count, (member(X, List), subsumes_term(Pattern, X)), N).

pct(_, 0, null) :- !.
pct(A, B, P) :- P is round(1000 * A / B) / 10.

% --- output

columns(teams, [name-"team", goals-"goals", shots-"shots", on_target-"on target",
                passes-"passes", completed-"completed", pass_pct-"pass %",
                dribbles-"dribbles", possession_pct-"possession %",
                own_third_pct-"ball in own third %", middle_pct-"middle third %",
                opp_third_pct-"opponents' third %"]).
columns(halves, [goals-"goals", shots-"shots", on_target-"on target", passes-"passes",
                 completed-"completed", pass_pct-"pass %", possession_pct-"possession %"]).
columns(players, [goals-"goals", shots-"shots", on_target-"on target", passes-"passes",
                  completed-"completed", pass_pct-"pass %", dribbles-"dribbles"]).

%   The rows of a scope: Key cells (side; side, half; side, unum) and the stats dict.
rows(teams, Stats, Rows) :- findall([S]-T, member(S-T, Stats.teams), Rows).
rows(halves, Stats, Rows) :-
    findall([S, H]-T, ( member(H-Ts, Stats.halves), member(S-T, Ts) ), Rows).
rows(players, Stats, Rows) :- findall([S, U]-P, member((S-U)-P, Stats.players), Rows).

key_titles(teams, ["side"]).
key_titles(halves, ["side", "half"]).
key_titles(players, ["side", "player"]).

table(Stats, Scope, Md) :-
    columns(Scope, Cols), pairs_values(Cols, Titles), pairs_keys(Cols, Keys),
    key_titles(Scope, KT), append(KT, Titles, AllTitles),
    joined(AllTitles, " | ", TitleRow),
    length(AllTitles, NT), length(Dashes, NT), maplist(=("---|"), Dashes), joined(Dashes, "", Rule),
    rows(Scope, Stats, Rows),
    findall(Row, ( member(KeyCells-T, Rows), maplist(cell(T), Keys, Cells),
                   append(KeyCells, Cells, All), joined(All, " | ", R),
                   format(string(Row), "| ~w |~n", [R]) ), RowTexts),
    joined(RowTexts, "", Body),
    format(string(Md), "| ~w |~n|~w~n~w", [TitleRow, Rule, Body]).

stats_table(Stats, Header, Md) :-
    table(Stats, teams, Teams), table(Stats, halves, Halves), table(Stats, players, Players),
    format(string(Md), "~w~n~n~w~n~w play_on cycles of ~w.~n~n### Per half (~w cycles)~n~n~w~n### Per player~n~n~w",
           [Header, Teams, Stats.play_on, Stats.cycles, Stats.half_cycles, Halves, Players]).

stats_csv(Stats, Scope, Csv) :-
    columns(Scope, Cols), pairs_keys(Cols, Keys),
    key_titles(Scope, KT0), maplist([K, A]>>atom_string(A, K), KT0, KT),
    append(KT, Keys, Head), joined(Head, ",", HeadRow),
    rows(Scope, Stats, Rows),
    findall(Row, ( member(KeyCells-T, Rows), maplist(cell(T), Keys, Cells),
                   append(KeyCells, Cells, All), joined(All, ",", R),
                   format(string(Row), "~w~n", [R]) ), RowTexts),
    joined(RowTexts, "", Body),
    format(string(Csv), "~w~n~w", [HeadRow, Body]).

cell(T, K, S) :- get_dict(K, T, V), ( V == null -> S = "-" ; format(string(S), "~w", [V]) ).

joined(Items, Sep, S) :- atomic_list_concat(Items, Sep, A), atom_string(A, S).

header(File, _Game, H) :-
    File \== '', exists_file(File),
    setup_call_cleanup(open(File, read, In), json_read_dict(In, O), close(In)),
    !,
    length(O.clients_died, ND),
    O.score = [SL, SR],
    format(string(H), "## ~w (~w) ~w : ~w ~w (~w), ~w cycles, seed ~w, noise ~w, ~w; ~w client(s) died",
           [O.left.team, O.left.spec, SL, SR, O.right.team, O.right.spec,
            O.cycles, O.seed, O.noise, O.mode, ND]).
header(_, Game, H) :-
    (   last(Game.frames, F), F.teams = [L, R]
    ->  format(string(H), "## ~w vs ~w", [L, R])
    ;   H = "## match"
    ).
