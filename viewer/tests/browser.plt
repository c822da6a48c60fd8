/*  The replay page in a real headless browser (Debian's chromium).
    Run: swipl tests/run_plunit.pl viewer/tests/browser.plt

    The page is generated from the fixture log and traces, opened at a
    cycle (URL fragment #cycle=N, keys pressed through #keys=...), and its
    DOM dumped after its script ran: the state it wrote (<pre id="state">)
    and the texts it shows are checked against the fixture.  A screenshot
    is decoded (viewer/prolog/icp_png.pl) and must show the team colours.
*/
:- use_module('../prolog/icp_headless').
:- use_module('../prolog/replay_cli').
:- use_module('../prolog/icp_png').
:- use_module(replay_fixture).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(thread)).

:- dynamic fixture_dir/1, dumped/3.

% One page for the whole file (generating it is cheap, the browser is not).
setup_page :-
    tmp_file(icp_browser, Dir),
    make_directory(Dir),
    directory_file_path(Dir, 'game.rcg', Rcg),
    directory_file_path(Dir, 'p2.jsonl', T2),
    directory_file_path(Dir, 'p3.jsonl', T3),
    directory_file_path(Dir, 'replay.html', Html),
    fixture_write_rcg(Rcg, []),
    fixture_write_trace(T2, p2),
    fixture_write_trace(T3, p3),
    replay_generate(Rcg, [T2, T3], [out(Html), quiet(true)]),
    asserta(fixture_dir(Dir)),
    % the pages of the tests, two browsers at a time (two cores)
    findall(F, page_fragment(F), Fragments),
    concurrent_maplist(prefetch, Fragments).

page_fragment('cycle=12&probe=3,15,36,500').
page_fragment('cycle=10&keys=ArrowRight,l,Shift+ArrowRight,End,ArrowLeft,j,Home,PageDown,PageUp,1,%2B,%2B,-,n,n,n,p,click:btn-fwd,click:btn-fwd,click:btn-back,click:btn-last,click:btn-first,scrub:25,click:toggle-1,click:btn-help,t').
page_fragment('cycle=36&zoom=3&hide=p3').
page_fragment('cycle=5&play=1').
page_fragment('cycle=20&play=1&speed=4').

% prefetch(+Fragment): the dump is kept; a failure shows in the test
% that opens the page (open_at/3 runs the browser again then).
prefetch(Fragment) :-
    catch(ignore(open_at(Fragment, _, _)), _, true).

cleanup_page :-
    retractall(dumped(_, _, _)),
    (   retract(fixture_dir(Dir))
    ->  delete_directory_and_contents(Dir)
    ;   true
    ).

page(Html) :-
    fixture_dir(Dir),
    directory_file_path(Dir, 'replay.html', Html).

% open_at(+Fragment, -State, -Dom): one browser run per fragment.
open_at(Fragment, State, Dom) :-
    dumped(Fragment, State, Dom),
    !.
open_at(Fragment, State, Dom) :-
    page(Html),
    file_url(Html, Fragment, Url),
    (   sub_atom(Fragment, _, _, _, 'play=1')
    ->  Opts = [virtual_time(1000)]       % 1 s of the page's (virtual) time
    ;   Opts = []
    ),
    chromium_dump_dom(Url, [window(900, 600)|Opts], Dom, Console),
    assertion(Console == []),             % no uncaught errors, no console output
    page_state(Dom, State),
    assertz(dumped(Fragment, State, Dom)).

% The first page: cycle 12 shown, the cycles 3, 15, 36 and 500 probed
% (drawn in turn by the page, their states kept) in the same browser run.
main_page(State, Dom) :-
    open_at('cycle=12&probe=3,15,36,500', State, Dom).

probed(Cycle, State) :-
    main_page(_, Dom),
    page_probes(Dom, States),
    member(State, States),
    State.probe =:= Cycle,
    !.

% element_text(+Dom, +Id, -Text): text of the element with that id.
element_text(Dom, Id, Text) :-
    format(string(Open), "id=\"~w\"", [Id]),
    once(sub_string(Dom, B, _, _, Open)),
    sub_string(Dom, B, _, 0, From),
    once(sub_string(From, G, 1, _, ">")),
    S is G + 1,
    once(sub_string(From, E, _, _, "</")),
    L is E - S,
    sub_string(From, S, L, _, Text).

player(State, Side, Unum, P) :-
    member(P, State.players),
    P.side == Side, P.unum =:= Unum,
    !.

near(A, B, Tol) :- abs(A - B) =< Tol.

drawn_where_it_is(State, Obj) :-
    Scale = State.scale,
    W = State.canvas.w, H = State.canvas.h,
    State.view.center = [CX, CY],
    EPX is W / 2 + (Obj.x - CX) * Scale,
    EPY is H / 2 + (Obj.y - CY) * Scale,
    Tol is 0.1 + 0.006 * Scale,          % px rounded to 0.1, centre to 0.01 m
    assertion(near(Obj.px, EPX, Tol)),
    assertion(near(Obj.py, EPY, Tol)).

:- begin_tests(browser, [setup(setup_page), cleanup(cleanup_page)]).

test(chromium_is_installed) :-
    assertion(chromium_executable(_)).

test(state_at_cycle_12) :-
    main_page(S, Dom),
    assertion(S.timeline_marks == 16),     % send/project/print/wait/exog/end of both agents
    assertion(S.cycle == 12),
    assertion(S.frames == 41),
    assertion(S.playmode == "play_on"),
    assertion(S.score == [0, 0]),
    assertion(S.teams == ["Alpha", "Beta"]),
    fixture_ball(12, BX, BY),
    assertion(near(S.ball.x, BX, 1e-6)),
    assertion(near(S.ball.y, BY, 1e-6)),
    drawn_where_it_is(S, S.ball),
    length(S.players, 3),
    forall(member(Side-U, [l-2, l-3, r-1]),
           ( atom_string(Side, SS),
             player(S, SS, U, P),
             fixture_player(Side, U, 12, X, Y),
             assertion(near(P.x, X, 1e-6)),
             assertion(near(P.y, Y, 1e-6)),
             drawn_where_it_is(S, P) )),
    player(S, "r", 1, G),
    assertion(G.goalie == true),
    % what the page shows as text
    element_text(Dom, playmode, PMText),
    assertion(PMText == "play_on"),
    element_text(Dom, cycle, CText),
    assertion(CText == "12"),
    element_text(Dom, 'team-l', TL), assertion(TL == "Alpha"),
    element_text(Dom, 'score-l', SL), assertion(SL == "0").

test(overlays_at_cycle_12) :-
    main_page(S, Dom),
    O = S.overlays.p2,
    assertion(O.visible == true),
    assertion(O.player == "l2"),
    assertion(O.plan == "PLANNED DOUBLE PASS."),
    assertion(O.projection.prob =:= 0.9),
    assertion(O.projection.cond == "passSucceeds(2,3)"),
    O.sends = [Last|_],
    assertion(Last.action == "moveToPos(2,[-18.71,-1.88])"),
    assertion(Last.time == 12),
    maplist([P, Ob]>>get_dict(object, P, Ob), O.paths, Objects),
    msort(Objects, Sorted),
    assertion(Sorted == ["2", "ball"]),
    % projected against actual: the fixture's ball path is 1 m off at cycle 10
    member(BP, O.paths), BP.object == "ball", !,
    assertion(BP.error =:= 1.0),
    member(PP, O.paths), PP.object == "2", !,
    assertion(PP.error =:= 0),
    assertion(O.projection.program == "[directPass(2,3,normal),receivePass(3)]"),
    O3 = S.overlays.p3,
    O3.sends = [L3, P3|_],
    assertion(L3.action == "kickTo(3,[-18.71,-1.88],0.4)"),
    assertion(P3.action == "directPass(2,3,normal)"),
    assertion(P3.own == false),
    assertion(P3.actor == "2"),
    assertion(sub_string(Dom, _, _, _, "directPass(2,3,normal)  (for 2)")),
    assertion(sub_string(Dom, _, _, _, "P(passSucceeds(2,3)) = 0.900")).

test(before_any_projection) :-
    probed(3, S),
    assertion(S.cycle == 3),
    fixture_ball(3, BX, _),
    assertion(near(S.ball.x, BX, 1e-6)),
    O = S.overlays.p2,
    assertion(O.projection == null),
    assertion(O.plan == null),
    assertion(O.paths == []),
    O.sends = [Only],
    assertion(Only.action == "intercept(2)").

test(waiting_until_the_exogenous_action) :-
    probed(15, S15),
    assertion(S15.overlays.p2.waiting == "passReceived(2)"),
    probed(36, S36),
    assertion(S36.overlays.p2.waiting == null),
    assertion(S36.overlays.p2.paths == []),      % both ended more than 10 cycles ago
    assertion(S36.overlays.p2.end == "succeeded").

test(probes_leave_the_requested_cycle_shown) :-
    main_page(S, _),
    assertion(S.cycle == 12),
    probed(36, S36),
    assertion(S36.playmode == "goal_l"),
    assertion(S36.score == [1, 0]),
    probed(500, S500),                       % beyond the log: its last cycle
    assertion(S500.cycle == 40).

test(goal_and_score) :-
    open_at('cycle=36&zoom=3&hide=p3', S, Dom),
    assertion(S.playmode == "goal_l"),
    assertion(S.score == [1, 0]),
    element_text(Dom, playmode, PMText), assertion(PMText == "goal_l"),
    element_text(Dom, 'score-l', SL), assertion(SL == "1"),
    assertion(S.overlays.p2.end == "succeeded"),
    assertion(S.overlays.p2.visible == true),
    assertion(S.overlays.p3.visible == false).

% Keys pressed after opening at cycle 10, then the buttons, the scrub bar
% and an agent's checkbox clicked; the page records the cycle after each.
test(keyboard_buttons_scrub_bar_checkbox) :-
    open_at('cycle=10&keys=ArrowRight,l,Shift+ArrowRight,End,ArrowLeft,j,Home,PageDown,PageUp,1,%2B,%2B,-,n,n,n,p,click:btn-fwd,click:btn-fwd,click:btn-back,click:btn-last,click:btn-first,scrub:25,click:toggle-1,click:btn-help,t', S, Dom),
    % n / p: next / previous cycle with an event of a visible agent
    % (p2 hidden by key 1; p3's events are at 2, 5, 12, 14, 16, 36)
    S.keys_trace = Trace,
    length(KeyPart, 17), append(KeyPart, ClickPart, Trace),
    assertion(KeyPart == [11, 12, 22, 40, 39, 38, 0, 40, 0, 0, 0, 0, 0, 2, 5, 12, 5]),
    assertion(ClickPart == [6, 7, 6, 40, 0, 25, 25, 25, 25]),
    assertion(S.view.player_trails == true),        % key t
    assertion(S.cycle == 25),
    fixture_ball(25, BX, _),
    assertion(near(S.ball.x, BX, 1e-6)),
    assertion(S.overlays.p2.visible == false),      % key 1
    assertion(S.overlays.p3.visible == false),      % its checkbox
    assertion(S.timeline_marks == 0),
    assertion(S.speed =:= 2),                       % +, +, -
    element_text(Dom, cycle, C), assertion(C == "25"),
    assertion(\+ sub_string(Dom, _, _, _, "<div id=\"help\" hidden")).

% With p3 hidden, the timeline marks only p2's eight events.
test(timeline_follows_the_hidden_agents) :-
    open_at('cycle=36&zoom=3&hide=p3', S, _),
    assertion(S.timeline_marks == 8).

test(zoom_follows_the_ball) :-
    main_page(S1, _),
    open_at('cycle=36&zoom=3&hide=p3', S, _),
    assertion(S.view.zoom =:= 3),
    assertion(S.view.follow == true),
    % three times the scale at which the field and its surround fit the canvas
    FitScale is min(S.canvas.w / 115, S.canvas.h / 78),
    assertion(near(S.scale, 3 * FitScale, 0.001)),
    assertion(S1.view.zoom =:= 1),
    assertion(near(S.ball.px, S.canvas.w / 2, 0.2)),
    assertion(near(S.ball.py, S.canvas.h / 2, 0.2)),
    fixture_ball(36, BX, BY),
    S.view.center = [CX, CY],
    assertion(near(CX, BX, 0.01)),
    assertion(near(CY, BY, 0.01)),
    player(S, "l", 2, P),
    drawn_where_it_is(S, P).

% Playing: one cycle per 100 ms of (virtual) time at speed 1, four at 4.
test(play_advances_one_cycle_per_100ms) :-
    open_at('cycle=5&play=1', S, _),
    assertion(S.playing == true),
    assertion(S.play_started.frame == 5),
    % the page's (virtual) clock since playing started, against the cycles played
    Played is S.cycle - 5,
    Due is floor(S.play_started.ms_ago / 100),
    assertion(Played >= 5),
    Lag is Due - Played,                     % the clock is read again after drawing
    assertion(between(0, 1, Lag)).
test(play_at_speed_4_stops_at_the_end) :-
    open_at('cycle=20&play=1&speed=4', S, _),
    assertion(S.cycle == 40),
    assertion(S.playing == false).

test(snapshot_is_not_blank) :-
    page(Html),
    fixture_dir(Dir),
    directory_file_path(Dir, 'c12.png', Png),
    replay_snapshot(Html, Png, [cycle(12), width(640), height(420), quiet(true)]),
    png_read_file(Png, Image),
    Image = png(W, H, _),
    assertion(W == 640), assertion(H == 420),
    png_colour_stats(Image, Stats),
    assertion(Stats.colours > 50),
    assertion(Stats.dominant_share < 0.8),
    % the fill colours of the page's players and ball (viewer.js COLOURS)
    png_count_colour(Image, 0xffd21f, Yellow),
    png_count_colour(Image, 0xc77dff, Goalie),
    png_count_colour(Image, 0xffffff, Ball),
    png_count_colour(Image, 0xf4f4f4, Lines),
    assertion(Yellow > 40),
    assertion(Goalie > 20),
    assertion(Ball > 15),
    assertion(Lines > 100).

test(blank_page_is_detected) :-
    fixture_dir(Dir),
    directory_file_path(Dir, 'blank.html', Blank),
    directory_file_path(Dir, 'blank.png', Png),
    setup_call_cleanup(open(Blank, write, O),
                       format(O, "<html><body style='background:#fff'></body></html>~n", []),
                       close(O)),
    catch(replay_snapshot(Blank, Png, [width(200), height(120), quiet(true)]), E, true),
    assertion(nonvar(E)),
    assertion(E = error(replay(blank_snapshot(_, _)), _)).

:- end_tests(browser).
