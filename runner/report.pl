/*  The report of one scenario run (called by scripts/run_scenario).

    usage: swipl runner/report.pl --dir DIR [--players 2,3]
                 [--scenario NAME] [--quiet true] [--replay false]
                 [--status N]

    Reads DIR/run.json (the server's outcome), DIR/run.rcg (the game log)
    and every agent's DIR/traceN.txt / traceN.jsonl, and prints:

      - the outcome;
      - both agents' traces in the style of the paper's Figure 9, each line
        prefixed with the server cycle;
      - for every plan an agent executed: the projected and the actual
        cycle and position of each ball arrival (the first pass at the
        partner, the pass back at the ball holder, the shot on the goal
        line), and the difference; for a plan of a user's procedures
        (found from the trace: a fresh projection, then an ability sent
        under it; generic_plans/3), the same for the end of every ball
        and player path its projection gave;
      - whether the agents chose the same plans;
      - where the game log and the replay (viewer/icp_replay) are.

    It writes the same numbers to DIR/summary.json (for scripts/run_batch)
    and ends with one machine-readable line:

      RESULT outcome=O success=0|1 cycles=N agree=0|1|- plans=P dir=DIR
*/
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(process)).
:- use_module(plan_outcomes).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/..'], R0),
   absolute_file_name(R0, Root),
   assertz(root_dir(Root)),
   atomic_list_concat([Root, '/viewer/prolog/icp_rcg'], Rcg),
   atom_concat(Rcg, '.pl', RcgFile),
   (   exists_file(RcgFile) -> use_module(Rcg) ; true ).

:- initialization(main, main).

opts_spec(
    [ [opt(dir), type(atom), default(''), longflags([dir]), help('the run directory')],
      [opt(players), type(atom), default(''), longflags([players]), help('uniform numbers')],
      [opt(scenario), type(atom), default(''), longflags([scenario]), help('scenario name')],
      [opt(quiet), type(atom), default(false), longflags([quiet]), help('summary only (1/true)')],
      [opt(replay), type(atom), default(true), longflags([replay]), help('write the HTML replay (1/true)')],
      [opt(status), type(integer), default(0), longflags([status]), help('exit status of the run')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    opt_parse(Spec, Argv, Opts, _),
    option(dir(Dir), Opts),
    (   Dir \== '' -> true ; format(user_error, "report: --dir is required~n", []), halt(2) ),
    catch(report(Dir, Opts, Code), E, (print_message(error, E), Code = 1)),
    halt(Code).

truthy(A) :- memberchk(A, [true, '1', yes, on]).

report(Dir, Opts, Code) :-
    option(players(PA), Opts),
    players(Dir, PA, Players),
    option(quiet(QA), Opts),
    ( truthy(QA) -> Quiet = true ; Quiet = false ),
    option(status(Status), Opts),
    outcome(Dir, Outcome),
    Name = Outcome.get(outcome, none),
    Cycle = Outcome.get(cycle, 0),
    format("~nOUTCOME: ~w at cycle ~w (scenario ~w, seed ~w)~n",
           [Name, Cycle, Outcome.get(scenario, '?'), Outcome.get(seed, '?')]),
    maplist(agent_trace(Dir), Players, Traces),
    (   Quiet == true -> true
    ;   Traces = [T1, T2], timed(T1, _), timed(T2, _)
    ->  print_side_by_side(T1, T2)
    ;   maplist(print_trace(Dir), Traces)
    ),
    game_frames(Dir, Frames),
    findall(A, ( member(T, Traces), plan_arrivals(T, Frames, Cycle, A0), member(A, A0) ), Arrivals),
    print_arrivals(Arrivals),
    agreement(Traces, Cycle, Agree, PlanText),
    format("~nPLANS: ~w~n", [PlanText]),
    success(Name, Success),
    option(replay(RA), Opts),
    (   truthy(RA) -> replay(Dir, Replay) ; Replay = none ),
    log_path(Dir, Log),
    format("~nGame log: ~w~n", [Log]),
    (   Replay == none -> true ; format("Replay:   ~w~n", [Replay]) ),
    format("Traces:   ~w/trace<N>.txt, ~w/trace<N>.jsonl~n", [Dir, Dir]),
    decisions(Traces, Frames, Cycle, Played, Decisions),
    (   stale_end(Name, Cycle, Decisions) -> Stale = 1 ; Stale = 0 ),
    print_plays(Played, Decisions, Cycle),
    print_decisions(Decisions),
    write_summary(Dir, Name, Cycle, Success, Agree, PlanText, Arrivals, Decisions, Stale),
    format("RESULT outcome=~w success=~w cycles=~w agree=~w plans=~w dir=~w~n",
           [Name, Success, Cycle, Agree, PlanText, Dir]),
    (   Status =:= 0, Name \== none -> Code = 0 ; Code = 1 ).

players(_, PA, Ps) :- PA \== '', !,
    atomic_list_concat(As, ',', PA),
    maplist([A, N]>>atom_number(A, N), As, Ps).
players(Dir, _, Ps) :-
    directory_files(Dir, Fs),
    findall(N, ( member(F, Fs), atom_concat(trace, R, F), atom_concat(NA, '.jsonl', R),
                 atom_number(NA, N) ), Ps0),
    sort(Ps0, Ps).

outcome(Dir, D) :-
    atom_concat(Dir, '/run.json', F),
    (   exists_file(F)
    ->  setup_call_cleanup(open(F, read, In), json_read_dict(In, D), close(In))
    ;   D = _{}
    ).

success(Name, 1) :- memberchk(Name, ["controlled", "goal", "goal_l"]), !.
success(Name, 1) :- atom(Name), memberchk(Name, [controlled, goal, goal_l]), !.
success(_, 0).

log_path(Dir, Log) :- atom_concat(Dir, '/run.rcg', Log).

% ---------------------------------------------------------------------------
% traces

%   trace(Player, Lines, Events): the human lines and the JSON events.
agent_trace(Dir, P, trace(P, Lines, Events)) :-
    format(atom(TF), '~w/trace~w.txt', [Dir, P]),
    format(atom(JF), '~w/trace~w.jsonl', [Dir, P]),
    read_lines(TF, Lines),
    read_lines(JF, JLines),
    convlist([L, E]>>catch(atom_json_dict(L, E, []), _, fail), JLines, Events).

read_lines(F, Lines) :-
    (   exists_file(F)
    ->  read_file_to_string(F, S, []),
        split_string(S, "\n", "", L0),
        exclude(==(""), L0, Lines)
    ;   Lines = []
    ).

print_trace(_, trace(P, Lines, Events)) :-
    format("~n---- Player ~w ----~n", [P]),
    length(Lines, NL), length(Events, NE),
    (   NL =:= NE
    ->  forall(nth1(I, Lines, L), ( nth1(I, Events, E), T = E.get(time, 0),
                                    format("~t~w~6| ~w~n", [T, L]) ))
    ;   forall(member(L, Lines), format("       ~w~n", [L]))
    ).

%   The trace lines with their cycles, if the two files match line by line.
timed(trace(_, Lines, Events), Timed) :-
    length(Lines, N), length(Events, N), N > 0,
    maplist(timed_line, Lines, Events, Timed).

timed_line(L, E, T-L) :- get_dict(time, E, T), !.
timed_line(L, _, 0-L).

%   Two agents' traces in two columns, aligned by cycle, as in Figure 9.
print_side_by_side(T1, T2) :-
    T1 = trace(P1, _, _), T2 = trace(P2, _, _),
    timed(T1, L1), timed(T2, L2),
    W = 70,
    format(string(H1), "Player ~w", [P1]),
    format(string(H2), "Player ~w", [P2]),
    C is W + 8,
    format("~n cycle  ~w~t~*|  ~w~n", [H1, C, H2]),
    W2 is 2*W + 10,
    format(" -----  ~`-t~*|  ~`-t~*|~n", [C, W2]),
    findall(T, ( member(T-_, L1) ; member(T-_, L2) ), Ts0),
    sort(Ts0, Ts),
    forall(member(T, Ts),
           ( findall(L, member(T-L, L1), A),
             findall(L, member(T-L, L2), B),
             pad_rows(A, B, Rows),
             forall(nth1(I, Rows, X-Y),
                    ( ( I =:= 1 -> format(string(TS), "~t~w~5|", [T]) ; TS = "     " ),
                      clip(X, W, XC), clip(Y, W, YC),
                      format(" ~w  ~w~t~*|  ~w~n", [TS, XC, C, YC]) )) )).

pad_rows([], [], []) :- !.
pad_rows([], [Y|Ys], [""-Y|R]) :- !, pad_rows([], Ys, R).
pad_rows([X|Xs], [], [X-""|R]) :- !, pad_rows(Xs, [], R).
pad_rows([X|Xs], [Y|Ys], [X-Y|R]) :- pad_rows(Xs, Ys, R).

clip(S, W, C) :-
    string_length(S, N),
    (   N =< W -> C = S ; W1 is W - 3, sub_string(S, 0, W1, _, C0), string_concat(C0, "...", C) ).

% ---------------------------------------------------------------------------
% plans and their arrivals

%   plan(Agent, Kind, Time, Prob, Own, Partner, Paths)
%   The soccer domain announces its plans (PLANNED lines, choosePlan): the
%   projection of such a plan is the last one before its PLANNED line or,
%   where the domain ranks its candidates (notePlan(Kind, Partner, Prob)
%   after each projection), the one noted for the chosen kind. The plans
%   of other procedures (a user's) are found from the trace itself:
%   generic_plans/3, which leaves the projections of the announced plans
%   alone (announced_projection/1), so a trace of the soccer domain's own
%   procedures has the announced plans only.
plans(trace(P, _, Events), Plans) :-
    (   announces_plans(Events)
    ->  plans_(Events, P, none, [], [], Announced),
        generic_plans(Events, P, Others),
        append(Announced, Others, All),
        sort(3, @=<, All, Plans)
    ;   generic_plans(Events, P, Plans)
    ).

announces_plans(Events) :-
    member(E, Events),
    (   E.get(kind) == "print", plan_kind(E.text, _)
    ;   E.get(kind) == "send", sub_string(E.action, 0, _, _, "choosePlan(")
    ), !.

plans_([], _, _, _, _, []).
plans_([E|Es], P, Proj, Paths, Noted, Plans) :-
    Kind = E.get(kind),
    (   Kind == "project", E.get(cached) == false
    ->  plans_(Es, P, proj(E.time, E.prob), [], Noted, Plans)
    ;   Kind == "send", noted_kind(E.action, NK)
    ->  plans_(Es, P, Proj, Paths, [NK-Paths|Noted], Plans)
    ;   Kind == "send", sub_string(E.action, 0, _, _, "resetRanking")
    ->  plans_(Es, P, Proj, Paths, [], Plans)
    ;   Kind == "send", chosen_prob(E.action, Pr)
    ->  plans_(Es, P, proj(E.time, Pr), Paths, Noted, Plans)
    ;   Kind == "path"
    ->  plans_(Es, P, Proj, [E.object-E.points|Paths], Noted, Plans)
    ;   Kind == "print", plan_kind(E.text, PK)
    ->  plan_actors(Es, PK, Own, Partner),
        (   Proj = proj(_, Prob) -> true ; Prob = 0 ),
        (   memberchk(PK-NP, Noted) -> PlanPaths = NP ; PlanPaths = Paths ),
        Plans = [plan(P, PK, E.time, Prob, Own, Partner, PlanPaths)|More],
        plans_(Es, P, Proj, Paths, Noted, More)
    ;   plans_(Es, P, Proj, Paths, Noted, Plans)
    ).

%!  generic_plans(+Events, +Agent, -Plans) is det.
%
%   The plans of a trace whatever its procedures are called: a fresh
%   projection (a `project` record, not cached) followed, before the next
%   fresh projection of another program, by an ability sent to a body (an
%   action with an actor: the agent's own or a teammate's it follows).
%   The plan's kind is the name of the projected program
%   (`pproj(C, user_pass(2, 3))`: `user_pass`), its probability the
%   projection's, its paths the ones the projection reported, its Own the
%   actor of the first ability. A projection whose test rejected the
%   program, followed by other abilities, is counted too: the trace does
%   not say which branch the test chose.
generic_plans([], _, []).
generic_plans([E|Es], P, Plans) :-
    (   E.get(kind) == "project", E.get(cached) == false,
        plan_program(E, Kind),
        \+ announced_projection(Kind),
        projection_rest(Es, E, Paths, Actor, Rest),
        Actor \== none
    ->  Plans = [plan(P, Kind, E.time, E.prob, Actor, none, Paths)|More],
        generic_plans(Rest, P, More)
    ;   generic_plans(Es, P, Plans)
    ).

%   The soccer domain's projections of the plans it announces itself (and
%   of Figure 3's, which keeps the ball without a PLANNED line after
%   rejecting them: not a plan of its own), and the monitor's projections
%   of the rest of a running plan.
announced_projection(K) :-
    memberchk(K, [project_double_pass, project_direct_pass, project_hold, project_dribble,
                  project_goal_shot, rest_double_pass, rest_direct_pass,
                  try_double_pass, try_direct_pass]).

plan_program(E, Kind) :-
    catch(term_string(T, E.program), _, fail),
    (   callable(T) -> functor(T, Kind, _) ; Kind = program ).

%   The paths reported for projection E and the actor of the first ability
%   sent under it (none if another program is projected first); Rest the
%   events after that ability.
projection_rest([], _, [], none, []).
projection_rest([E|Es], Proj, Paths, Actor, Rest) :-
    Kind = E.get(kind),
    (   Kind == "path"
    ->  Paths = [E.object-E.points|Paths1],
        projection_rest(Es, Proj, Paths1, Actor, Rest)
    ;   Kind == "project",
        \+ ( E.cond == Proj.cond, E.program == Proj.program )
    ->  Paths = [], Actor = none, Rest = [E|Es]
    ;   Kind == "send", E.get(actor) \== null
    ->  Paths = [], Actor0 = E.actor,
        ( atom_number(Actor0, A) -> Actor = A ; atom_string(Actor, Actor0) ),
        Rest = Es
    ;   projection_rest(Es, Proj, Paths, Actor, Rest)
    ).

noted_kind(Action, K) :-
    sub_string(Action, 0, _, _, "notePlan("),
    catch(term_string(notePlan(K, _, _), Action), _, fail),
    atom(K).

plan_kind("PLANNED DOUBLE PASS.", double_pass).
plan_kind("PLANNED DIRECT PASS.", direct_pass).
plan_kind("PLANNED GOAL SHOT.", goal_shot).
plan_kind("PLANNED HOLD.", hold).
plan_kind("PLANNED DRIBBLE.", dribble).

%   The domain's choosePlan(Plan, Prob) names the projected probability of
%   the plan it chose (ranked choice); older traces have only pproj events.
chosen_prob(Action, Prob) :-
    sub_string(Action, 0, _, _, "choosePlan("),
    catch(term_string(choosePlan(_, Prob0), Action), _, fail),
    number(Prob0),
    Prob = Prob0.

%   Own and Partner from the first pass or shot sent after the plan.
plan_actors(Es, Kind, Own, Partner) :-
    member(E, Es), E.get(kind) == "send",
    term_string(A, E.action),
    (   A = directPass(Own, Partner, _), memberchk(Kind, [double_pass, direct_pass])
    ;   A = goalShot(Own), Kind == goal_shot, Partner = none
    ;   A = holdBall(Own, _), Kind == hold, Partner = none
    ;   A = holdBall(Own), Kind == hold, Partner = none
    ;   A = dribbleKick(Own, _, _), Kind == dribble, Partner = none
    ),
    !.
plan_actors(_, _, none, none).

%   The arrivals of the plans chosen before the run ended.
plan_arrivals(Trace, Frames, End, Arrivals) :-
    plans(Trace, Plans),
    findall(A, ( member(Plan, Plans), arg(3, Plan, T0), T0 < End,
                 plan_leg(Plan, Frames, A) ), Arrivals).

%   arrival(Agent, Kind, PlanTime, Leg, Projected, Actual): Projected and
%   Actual are at(T, X, Y) or none.
plan_leg(plan(Ag, double_pass, T0, _, Own, Partner, Paths), Frames,
         arrival(Ag, double_pass, T0, Leg, Proj, Act)) :-
    (   Leg = first_pass,
        proj_meeting(Paths, Partner, T0, Proj),
        act_meeting(Frames, Partner, T0, Act)
    ;   Leg = pass_back,
        proj_end(Paths, Proj),
        (   act_meeting(Frames, Partner, T0, at(T1, _, _)),
            act_left(Frames, Partner, T1, T2),
            act_meeting(Frames, Own, T2, Act0)
        ->  Act = Act0
        ;   Act = none
        )
    ).
plan_leg(plan(Ag, direct_pass, T0, _, _, Partner, Paths), Frames,
         arrival(Ag, direct_pass, T0, pass, Proj, Act)) :-
    proj_end(Paths, Proj),
    act_meeting(Frames, Partner, T0, Act).
plan_leg(plan(Ag, goal_shot, T0, _, _, _, Paths), Frames,
         arrival(Ag, goal_shot, T0, shot, Proj, Act)) :-
    proj_end(Paths, Proj),
    act_goal_line(Frames, T0, Act).

%   Any other plan: every path the projection gave that goes more than
%   1 m, its projected end against the first frame after the plan was
%   chosen at which the object (the ball, a player) is within 1 m of that
%   point.
plan_leg(plan(Ag, K, T0, _, _, _, Paths), Frames, arrival(Ag, K, T0, Leg, Proj, Act)) :-
    \+ memberchk(K, [double_pass, direct_pass, goal_shot, hold]),
    member(Obj-Pts, Paths),
    Pts = [[_, X0, Y0]|_], last(Pts, [T, X, Y]),
    sqrt((X-X0)**2 + (Y-Y0)**2) > 1.0,     % it goes somewhere
    Proj = at(T, X, Y),
    path_leg(Obj, Who, Leg),
    act_reached(Frames, Who, T0, X, Y, Act).

%   The object of a path: `ball` or a player's number (opp(N) for an
%   opponent), and the leg's name in the table.
path_leg(Obj, Who, Leg) :-
    (   atom_string(ball, Obj) -> Who = ball, Leg = ball
    ;   catch(term_string(T, Obj), _, fail), ( integer(T) ; T = opp(_) )
    ->  Who = T, format(atom(Leg), 'player ~w', [T])
    ;   Who = none, atom_string(Leg, Obj)
    ).

act_reached(Frames, Who, T0, X, Y, Act) :-
    (   Who \== none,
        member(F, Frames), F.t > T0,
        (   Who == ball -> frame_ball(F, AX, AY) ; frame_player(F, Who, AX, AY) ),
        sqrt((AX-X)**2 + (AY-Y)**2) =< 1.0
    ->  Act = at(F.t, AX, AY)
    ;   Act = none
    ).

object_key(P, K) :- format(string(K), "~w", [P]).

path_of(Paths, Obj, Pts) :-
    object_key(Obj, K),
    member(O-Pts, Paths),
    ( O == K -> true ; atom_string(OA, O), OA == Obj ), !.

proj_end(Paths, Proj) :-
    (   path_of(Paths, ball, Pts), last(Pts, [T, X, Y])
    ->  Proj = at(T, X, Y)
    ;   Proj = none
    ).

%   The first projected cycle after T0 + 1 at which the ball is within 1 m
%   of P (both on their projected paths).
proj_meeting(Paths, P, T0, Proj) :-
    (   path_of(Paths, ball, BP), path_of(Paths, P, PP),
        member([T, X, Y], BP), T > T0 + 1,
        point_at(PP, T, [PX, PY]),
        sqrt((X-PX)**2 + (Y-PY)**2) =< 1.0
    ->  Proj = at(T, X, Y)
    ;   Proj = none
    ).

point_at(Pts, T, [X, Y]) :-
    (   member([T, X, Y], Pts) -> true
    ;   last(Pts, [TL, X, Y]), T >= TL
    ).

% ---------------------------------------------------------------------------
% the game log

game_frames(Dir, Frames) :-
    log_path(Dir, Log),
    (   exists_file(Log), current_predicate(icp_rcg:rcg_read_file/2)
    ->  catch(( icp_rcg:rcg_read_file(Log, G), Frames = G.frames ), _, Frames = [])
    ;   Frames = []
    ).

%   The first cycle after T0 + 1 at which the ball is within 1 m of P.
act_meeting(Frames, P, T0, Act) :-
    (   member(F, Frames), F.t > T0 + 1,
        frame_ball(F, X, Y), frame_player(F, P, PX, PY),
        sqrt((X-PX)**2 + (Y-PY)**2) =< 1.0
    ->  Act = at(F.t, X, Y)
    ;   Act = none
    ).

%   The first cycle after T1 at which the ball is more than 2 m from P.
act_left(Frames, P, T1, T2) :-
    member(F, Frames), F.t > T1,
    frame_ball(F, X, Y), frame_player(F, P, PX, PY),
    sqrt((X-PX)**2 + (Y-PY)**2) > 2.0, !,
    T2 = F.t.

act_goal_line(Frames, T0, Act) :-
    (   member(F, Frames), F.t > T0, frame_ball(F, X, Y), X >= 52.5
    ->  Act = at(F.t, X, Y)
    ;   Act = none
    ).

print_arrivals([]) :- !,
    format("~nBALL ARRIVALS: no plan was executed~n", []).
print_arrivals(As) :-
    format("~nBALL ARRIVALS, projected (when the plan was chosen) vs actual (game log):~n", []),
    format("  agent plan         chosen leg            projected              actual                 error~n", []),
    forall(member(arrival(Ag, K, T0, Leg, P, A), As),
           ( fmt_at(P, PS), fmt_at(A, AS), error_text(P, A, ES),
             format("  ~w~t~8|~w ~t~21|~w~t~28|~w ~t~42|~w~t~65|~w~t~88|~w~n",
                    [Ag, K, T0, Leg, PS, AS, ES]) )).

fmt_at(none, "-") :- !.
fmt_at(at(T, X, Y), S) :- format(string(S), "~w (~2f,~2f)", [T, X, Y]).

error_text(at(T1, X1, Y1), at(T2, X2, Y2), S) :- !,
    DT is T2 - T1, D is sqrt((X2-X1)**2 + (Y2-Y1)**2),
    format(string(S), "~w cycles, ~2f m", [DT, D]).
error_text(_, _, "-").

% ---------------------------------------------------------------------------
% decisions and what became of them

%!  decisions(+Traces, +Frames, +End, -Plans, -Decisions) is det.
%
%   The plans of the first agent that made any (both agents decide from
%   the ball holder's view, so one agent's plans are the team's), each
%   judged from the game log by plan_outcomes/4.
decisions(Traces, Frames, End, Ps, Ds) :-
    (   member(T, Traces), plans(T, Ps0), Ps0 \== []
    ->  include({End}/[P]>>(arg(3, P, T0), T0 < End), Ps0, Ps)
    ;   Ps = []
    ),
    plan_outcomes(Ps, Frames, End, Ds).

%   One plain line per plan played: who plays the ball to whom, over which
%   cycles (up to the next decision or the end of the run), and what became
%   of it, as plan_outcomes/4 judged it.
print_plays([], _, _) :- !.
print_plays(Ps, Ds, End) :-
    format("~nPLAYED:~n", []),
    print_plays_(Ps, Ds, End).

print_plays_([], _, _).
print_plays_([plan(_, K, T0, _, Own, Partner, _)|Ps], [decision(_, _, _, S)|Ds], End) :-
    (   Ps = [plan(_, _, T1, _, _, _, _)|_] -> Until = T1 ; Until = End ),
    play_text(K, Own, Partner, What),
    play_result(K, S, Own, Partner, Result),
    format("  ~w, cycles ~w-~w: ~w~n", [What, T0, Until, Result]),
    print_plays_(Ps, Ds, End).

play_text(double_pass, O, P, T) :- !, format(atom(T), "double pass ~w -> ~w -> ~w", [O, P, O]).
play_text(direct_pass, O, P, T) :- !, format(atom(T), "direct pass ~w -> ~w", [O, P]).
play_text(goal_shot, O, _, T) :- !, format(atom(T), "goal shot by ~w", [O]).
play_text(K, O, _, T) :- format(atom(T), "~w by ~w", [K, O]).   % hold, dribble, a user's plan

play_result(_, cut, _, _, 'cut off by the end of the run') :- !.
play_result(_, 0, _, _, failed) :- !.
play_result(double_pass, 1, O, _, R) :- !, format(atom(R), "succeeded (ball controlled by ~w)", [O]).
play_result(direct_pass, 1, _, P, R) :- !, format(atom(R), "succeeded (ball controlled by ~w)", [P]).
play_result(hold, 1, O, _, R) :- !, format(atom(R), "succeeded (ball kept by ~w)", [O]).
play_result(dribble, 1, O, _, R) :- !, format(atom(R), "succeeded (ball controlled by ~w)", [O]).
play_result(goal_shot, 1, _, _, 'succeeded (goal)') :- !.
play_result(_, 1, _, _, succeeded).

decision_json(decision(K, T, P, S), _{plan:K, t:T, prob:P, success:S}).

%   A run that ended at the cycle limit with no decision in its last 20
%   cycles: the agents were stuck.
stale_end("cycle_limit", End, Ds) :- !,
    \+ ( member(decision(_, T, _, _), Ds), T >= End - 20 ).
stale_end(cycle_limit, End, Ds) :- !, stale_end("cycle_limit", End, Ds).

% ---------------------------------------------------------------------------
% agreement of the agents' plans

%   The plans chosen before the run ended, the same for every agent? A plan
%   made in the last two cycles, which the other agent may not have had
%   the world to make yet, is left out.
agreement(Traces, End, Agree, Text) :-
    Last is End - 2,
    maplist({Last}/[T, Ps]>>( plans(T, Pl),
                       findall(K-Tm, ( member(plan(_, K, Tm, _, _, _, _), Pl), Tm < Last ), Ps) ),
            Traces, PlanLists),
    maplist([L, Ks]>>pairs_keys(L, Ks), PlanLists, KindLists),
    (   KindLists = [K1|_], K1 \== []
    ->  atomic_list_concat(K1, '+', Text)
    ;   Text = none
    ),
    (   Traces = [_, _|_]
    ->  (   KindLists = [First|Rest], maplist(==(First), Rest),
            times_close(PlanLists)
        ->  Agree = 1 ; Agree = 0 )
    ;   Agree = '-'
    ).

times_close([L1, L2|Ls]) :- !,
    maplist([_-T1, _-T2]>>(abs(T1 - T2) =< 1), L1, L2),
    times_close([L2|Ls]).
times_close(_).

% ---------------------------------------------------------------------------
% replay and summary

replay(Dir, Out) :-
    root_dir(Root),
    atom_concat(Root, '/viewer/icp_replay', Tool),
    format(atom(Out), '~w/replay.html', [Dir]),
    (   exists_file(Tool)
    ->  catch(( process_create(Tool, [dir, Dir, '-o', Out],
                               [stdout(null), stderr(null), process(Pid)]),
                process_wait(Pid, exit(0)) ), _, fail),
        exists_file(Out)
    ->  true
    ;   Out = none
    ).

print_decisions([]) :- !.
print_decisions(Ds) :-
    format("~nDECISIONS (projected probability of the chosen plan, reached?):~n", []),
    forall(member(decision(K, T, P, S), Ds),
           ( ( S == 1 -> R = yes ; S == cut -> R = 'cut off by the end' ; R = no ),
             format("  cycle ~w~t~12|~w~t~26|~3f  ~w~n", [T, K, P, R]) )).

write_summary(Dir, Name, Cycle, Success, Agree, Plans, Arrivals, Decisions, Stale) :-
    maplist(arrival_json, Arrivals, AJ),
    maplist(decision_json, Decisions, DJ),
    format(atom(F), '~w/summary.json', [Dir]),
    (   Agree == '-' -> AgreeJ = null ; AgreeJ = Agree ),
    D = _{outcome:Name, cycle:Cycle, success:Success, agree:AgreeJ,
          plans:Plans, arrivals:AJ, decisions:DJ, stale_end:Stale},
    setup_call_cleanup(open(F, write, Out),
                       json_write_dict(Out, D, [width(0)]),
                       close(Out)).

arrival_json(arrival(Ag, K, T0, Leg, P, A), _{agent:Ag, plan:K, chosen:T0, leg:Leg,
                                              projected:PJ, actual:AJ}) :-
    at_json(P, PJ), at_json(A, AJ).

at_json(none, null).
at_json(at(T, X, Y), _{t:T, x:X, y:Y}).
