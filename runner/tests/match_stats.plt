/*  scripts/match_stats's statistics on a hand-made game log
    (fixtures/passes.rcg), 31 cycles, left attacking +x:

      0        play_on, nobody has touched the ball
      1        l2 kicks (ball at x = -20, 2 m/cycle along x: no shot)
      4        l3 kicks   -> l2's kick: a completed pass (2 -> 3)
      10       l3 kicks   -> l3's kick at 4: a dribble (its own next touch)
      14       r2 kicks   -> l3's kick at 10: a failed pass (intercepted)
      16, 17   kick_in_l  -> r2's kick: a failed pass (out of play)
      18       l4 takes the kick-in
      22       l2 kicks at x = 40, 2.5 m/cycle towards the goal mouth
                          -> l4's kick-in: a completed pass; l2's: a shot on target
      27-30    goal_l, score 1:0

    play_on cycles: 0-15 and 18-26 (25); last touch left in 22 of them
    (1-13, 16-26 less the two kick-in cycles), right in 2 (14, 15): 91.7 %
    and 8.3 %. The ball: x = -20 in 0-9 (10 cycles, the left's third),
    0 or 10 in 10-21 less 16, 17 (10), 40 in 22-26 (5).
*/
:- use_module(library(plunit)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../match_stats'], M), use_module(M),
   atomic_list_concat([Dir, '/../../viewer/prolog/icp_rcg'], R), use_module(R),
   atomic_list_concat([Dir, '/fixtures/passes.rcg'], F),
   retractall(fixture(_)), assertz(fixture(F)).
:- dynamic fixture/1.

stats(Stats) :- fixture(F), rcg_read_file(F, G), match_stats(G, Stats).

team(S, T) :- stats(Stats), memberchk(S-T, Stats.teams).

:- begin_tests(match_stats).

test(passes_dribbles_and_failures) :-
    team(l, L),
    assertion(L.passes == 3), assertion(L.completed == 2), assertion(L.pass_pct =:= 66.7),
    assertion(L.dribbles == 1),
    team(r, R),
    assertion(R.passes == 1), assertion(R.completed == 0), assertion(R.pass_pct =:= 0).

test(shots_and_goals) :-
    team(l, L), assertion(L.shots == 1), assertion(L.on_target == 1), assertion(L.goals == 1),
    team(r, R), assertion(R.shots == 0), assertion(R.goals == 0).

test(possession_by_last_touch) :-
    stats(S), assertion(S.play_on == 25), assertion(S.cycles == 30),
    team(l, L), assertion(L.possession_pct =:= 91.7),
    team(r, R), assertion(R.possession_pct =:= 8.3).

test(ball_per_third_from_each_side) :-
    team(l, L),
    assertion(L.own_third_pct =:= 40), assertion(L.middle_pct =:= 40),
    assertion(L.opp_third_pct =:= 20),
    team(r, R), assertion(R.own_third_pct =:= 20), assertion(R.opp_third_pct =:= 40).

% Kicks of one player in consecutive cycles (a placing kick, then the
% kick) are one pass, not a dribble and a pass.
test(a_compound_kick_is_one_pass) :-
    frames([ 0-[], 1-[l-2], 2-[l-2], 6-[l-3], 9-[] ], Frames),
    G = game{params: _{}, frames: Frames},
    match_stats(G, Stats), memberchk(l-L, Stats.teams),
    assertion(L.passes == 1), assertion(L.completed == 1), assertion(L.dribbles == 0).

test(per_player) :-
    stats(S),
    assertion(memberchk((l-2)-player{goals: 1, shots: 1, on_target: 1, passes: 1, completed: 1,
                                     pass_pct: 100, dribbles: 0}, S.players)),
    assertion(memberchk((l-3)-player{goals: 0, shots: 0, on_target: 0, passes: 1, completed: 0,
                                     pass_pct: 0, dribbles: 1}, S.players)),
    assertion(memberchk((l-4)-player{goals: 0, shots: 0, on_target: 0, passes: 1, completed: 1,
                                     pass_pct: 100, dribbles: 0}, S.players)),
    assertion(memberchk((r-2)-player{goals: 0, shots: 0, on_target: 0, passes: 1, completed: 0,
                                     pass_pct: 0, dribbles: 0}, S.players)).

% Halves of 10 cycles (half_time 1 s of 100 ms): l2 -> l3 in the first, a
% goal of the right's r2 in the second after l3's pass to r2.
test(per_half) :-
    frames([ 0-[], 1-[l-2], 5-[l-3], 8-[], 12-[l-3], 15-[r-2], 20-[] ], Frames0),
    maplist(goal_at(19), Frames0, Frames),
    G = game{params: _{half_time: 1, simulator_step: 100}, frames: Frames},
    match_stats(G, Stats),
    assertion(Stats.half_cycles == 10),
    memberchk(1-H1, Stats.halves), memberchk(2-H2, Stats.halves),
    memberchk(l-L1, H1), memberchk(l-L2, H2), memberchk(r-R2, H2),
    assertion(L1.passes == 1), assertion(L1.completed == 1), assertion(L1.goals == 0),
    assertion(L2.passes == 1), assertion(L2.completed == 0),
    assertion(R2.goals == 1),
    assertion(memberchk((r-2)-P, Stats.players)), memberchk((r-2)-P, Stats.players),
    assertion(P.goals == 1).

test(csv_and_table) :-
    stats(S),
    stats_csv(S, players, CsvP),
    assertion(sub_string(CsvP, 0, _, _, "side,player,goals,shots,on_target,passes,completed,pass_pct,dribbles\nl,2,1,1,1,1,1,100,0\n")),
    stats_csv(S, teams, Csv),
    split_string(Csv, "\n", "", [Head, Row|_]),
    assertion(sub_string(Head, 0, _, _, "side,name,goals,shots,on_target,passes,completed,pass_pct")),
    assertion(sub_string(Row, 0, _, _, "l,Left,1,1,1,3,2,66.7,1,91.7,40,40,20")),
    stats_table(S, "## t", Md),
    assertion(sub_string(Md, _, _, _, "### Per player")),
    assertion(sub_string(Md, _, _, _, "| l | Left | 1 | 1 | 1 | 3 | 2 | 66.7 | 1 | 91.7 | 40 | 40 | 20 |")).

:- end_tests(match_stats).

% goal_at(+T, +Frame, -Frame): from cycle T on, goal_r.
goal_at(TG, F0, F) :- ( F0.t >= TG -> F = F0.put(pm, "goal_r") ; F = F0 ).

% frames(+[T-Kickers], -Frames): play_on frames, the ball resting at the
% centre, the listed players kicking in that cycle.
frames(Spec, Frames) :- maplist(frame, Spec, Frames).
frame(T-Kickers, frame{t: T, pm: "play_on", teams: ["A", "B"], score: [0, 0],
                       ball: [0, 0, 0, 0], players: Ps}) :-
    findall([SS, U, 0, St, 0, 0, 0, 0, 0, 0],
            ( member(S-U, [l-2, l-3, r-2]), atom_string(S, SS),
              ( memberchk(S-U, Kickers) -> St = 3 ; St = 1 ) ),
            Ps).
