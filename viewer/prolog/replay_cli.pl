:- module(replay_cli,
          [ replay_main/1,              % +Argv
            replay_generate/3,          % +RcgFile, +TraceFiles, +Options
            replay_snapshot/3,          % +HtmlFile, +PngFile, +Options
            replay_state/3              % +HtmlFile, +Options, -State
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(optparse)).
:- use_module(library(http/json)).
:- use_module(icp_rcg).
:- use_module(agent_trace).
:- use_module(replay_html).
:- use_module(icp_headless).
:- use_module(icp_png).
:- use_module('../../interpreter/prolog/icp_version').

/** <module> The command line of icp_replay

    icp_replay LOG.rcg [--trace FILE.jsonl]... -o OUT.html [--title TEXT]
                       [--from CYCLE] [--to CYCLE]
    icp_replay snapshot OUT.html --cycle N -o OUT.png [--width W] [--height H]
                        [--full] [--hide AGENTS] [--zoom Z [--center X,Y]]
    icp_replay state OUT.html [--cycle N] [--keys K1,K2] [--hide AGENTS]
    icp_replay dir RUN_DIR [-o OUT.html] [--from CYCLE] [--to CYCLE]

The first form writes the replay page and prints one line:
`replay: OUT.html (N frames, cycles A-B, K agents, S lines skipped)`.
`snapshot` writes a PNG of the page at a cycle (the field only, unless
`--full`) and prints its size and number of colours; `state` prints the
page's state at a cycle as JSON (what the browser tests read).  `dir`
replays a scenario run's directory: its one `.rcg` with every `.jsonl`
trace in it, to `RUN_DIR/replay.html` unless `-o` says otherwise.
Exit status 0 on success, 1 on bad input (with a message), 2 on usage
errors.
*/

:- multifile prolog:message//1.

prolog:message(replay(usage(Msg))) -->
    [ '~w (try --help)'-[Msg] ].
prolog:message(replay(blank_snapshot(File, Stats))) -->
    [ '~w looks blank: ~w colour(s), the most frequent covers ~2f% of it'-
      [File, Stats.colours, Pct] ],
    { Pct is Stats.dominant_share * 100 }.

%!  replay_main(+Argv) is det.
%
%   Runs the command line Argv (a list of atoms) and halts.

replay_main(Argv) :-
    catch(run(Argv), E, (report(E), halt(1))),
    halt(0).

report(usage(Msg)) :-
    !,
    print_message(error, replay(usage(Msg))),
    halt(2).
report(E) :-
    print_message(error, E).

run(Argv) :-
    (   Argv == []
    ->  throw(usage('no game log given'))
    ;   ( memberchk('--help', Argv) ; memberchk('-h', Argv) )
    ->  help
    ;   memberchk('--version', Argv)
    ->  icp_version(V), format("icp_replay ~w~n", [V])
    ;   Argv = [snapshot|Rest]
    ->  snapshot_cmd(Rest)
    ;   Argv = [state|Rest]
    ->  state_cmd(Rest)
    ;   Argv = [dir|Rest]
    ->  dir_cmd(Rest)
    ;   generate_cmd(Argv)
    ).

generate_spec([ [opt(out), type(atom), default(''), shortflags([o]), longflags([output]),
                 help('the HTML file to write')],
                [opt(trace), type(atom), default(''), shortflags([t]), longflags([trace]),
                 help('an agent trace (JSON lines); may be given several times')],
                [opt(title), type(atom), default(''), longflags([title]),
                 help('the page title (default: the team names)')],
                [opt(from), type(integer), default(-1), longflags([from]),
                 help('keep only the cycles from this one on')],
                [opt(to), type(integer), default(-1), longflags([to]),
                 help('keep only the cycles up to this one')] ]).

view_spec([ [opt(out), type(atom), default(''), shortflags([o]), longflags([output]),
             help('snapshot: the PNG file to write')],
            [opt(cycle), type(integer), default(-1), shortflags([c]), longflags([cycle]),
             help('the cycle to show (default: the first)')],
            [opt(width), type(integer), default(1050), longflags([width]),
             help('snapshot: width in pixels')],
            [opt(height), type(integer), default(700), longflags([height]),
             help('snapshot: height in pixels')],
            [opt(full), type(boolean), default(false), longflags([full]),
             help('snapshot: the whole page (score, controls, agent panel), not only the field')],
            [opt(hide), type(atom), default(''), longflags([hide]),
             help('agents whose overlays are hidden (comma-separated, or all)')],
            [opt(zoom), type(atom), default('1'), longflags([zoom]),
             help('zoom factor (1: the whole field)')],
            [opt(center), type(atom), default(''), longflags([center]),
             help('with --zoom: the field point X,Y (metres) at the centre; default: follow the ball')],
            [opt(trails), type(boolean), default(false), longflags([trails]),
             help('draw the players\' trails of their last ten cycles')],
            [opt(keys), type(atom), default(''), longflags([keys]),
             help('state: keys pressed after loading (comma-separated key names)')] ]).

help :-
    generate_spec(GS), view_spec(VS),
    opt_help(GS, GH), opt_help(VS, VH),
    format("icp_replay: replay viewer for soccer game logs (rcg v4-v6) and ICPGolog agent traces~n~n"),
    format("usage:~n"),
    format("  icp_replay LOG.rcg [--trace FILE.jsonl]... -o OUT.html~n"),
    format("  icp_replay snapshot OUT.html --cycle N -o OUT.png [--width W --height H] [--full] [--zoom Z [--center X,Y]]~n"),
    format("  icp_replay state OUT.html [--cycle N] [--keys K1,K2]~n"),
    format("  icp_replay dir RUN_DIR [-o OUT.html]   (the run's .rcg and all its .jsonl traces; default RUN_DIR/replay.html)~n~n"),
    format("writing a replay:~n~w~n", [GH]),
    format("snapshot and state:~n~w~n", [VH]),
    format("The page: space play/pause, arrows step, shift+arrows 10, +/- speed, 1-9 toggle an agent's overlay, ? help.~n"),
    format("It opens at #cycle=N&hide=A,B&view=field when the URL has that fragment.~n").

% ------------------------------------------------------------ generate

generate_cmd(Argv) :-
    take_traces(Argv, Traces, Argv1),
    generate_spec(Spec),
    parse(Spec, Argv1, Opts, Pos),
    (   Pos = [Rcg]
    ->  true
    ;   Pos == []
    ->  throw(usage('no game log given'))
    ;   throw(usage('one game log expected'))
    ),
    option(out(Out), Opts),
    (   Out == ''
    ->  throw(usage('no output file given (-o OUT.html)'))
    ;   true
    ),
    option(title(Title), Opts),
    (   Title == '' -> TOpts = [] ; TOpts = [title(Title)] ),
    window_options(Opts, WOpts),
    append(TOpts, WOpts, GOpts),
    replay_generate(Rcg, Traces, [out(Out)|GOpts]).

window_options(Opts, WOpts) :-
    findall(W,
            (   option(from(F), Opts), F >= 0, W = from(F)
            ;   option(to(T), Opts), T >= 0, W = to(T)
            ),
            WOpts).

dir_cmd(Argv) :-
    generate_spec(Spec),
    parse(Spec, Argv, Opts, Pos),
    (   Pos = [Dir]
    ->  true
    ;   throw(usage('one run directory expected'))
    ),
    (   exists_directory(Dir)
    ->  true
    ;   existence_error(directory, Dir)
    ),
    directory_files(Dir, Names0),
    msort(Names0, Names),
    include([N]>>file_name_extension(_, rcg, N), Names, Rcgs),
    include([N]>>file_name_extension(_, jsonl, N), Names, Traces0),
    (   Rcgs = [Rcg0]
    ->  true
    ;   Rcgs == []
    ->  existence_error(game_log, Dir)
    ;   domain_error(one_game_log, Rcgs)
    ),
    directory_file_path(Dir, Rcg0, Rcg),
    maplist(directory_file_path(Dir), Traces0, Traces),
    option(out(Out0), Opts),
    (   Out0 == ''
    ->  directory_file_path(Dir, 'replay.html', Out)
    ;   Out = Out0
    ),
    window_options(Opts, WOpts),
    replay_generate(Rcg, Traces, [out(Out)|WOpts]).

% --trace F / --trace=F / -t F may repeat: collect them before optparse.
take_traces([], [], []).
take_traces([A|As], Ts, Rest) :-
    (   memberchk(A, ['--trace', '-t'])
    ->  (   As = [F|As1]
        ->  Ts = [F|Ts1], take_traces(As1, Ts1, Rest)
        ;   throw(usage('--trace needs a file'))
        )
    ;   atom_concat('--trace=', F, A)
    ->  Ts = [F|Ts1], take_traces(As, Ts1, Rest)
    ;   Rest = [A|Rest1], take_traces(As, Ts, Rest1)
    ).

parse(Spec, Argv, Opts, Pos) :-
    catch(opt_parse(Spec, Argv, Opts, Pos), E,
          ( print_message(error, E), throw(usage('bad command line')) )).

%!  replay_generate(+RcgFile, +TraceFiles, +Options) is det.
%
%   Writes the replay page of RcgFile with the traces TraceFiles to
%   option out(File); prints a one-line summary.  Options: out(File),
%   title(Text), quiet(true) (no summary), from(Cycle) and to(Cycle)
%   (keep only the frames of those cycles; the traces are kept whole, so
%   a plan made before the window is still shown in it).

replay_generate(Rcg, TraceFiles, Options) :-
    option(out(Out), Options),
    rcg_read_file(Rcg, Game0),
    window(Game0, Options, Game),
    maplist(trace_read_file, TraceFiles, Traces),
    trace_merge(Traces, ByAgent),
    foldl(trace_counts, Traces, 0-0, TStats),
    file_base_name(Rcg, Base),
    replay_data(Game, ByAgent, [source(Base), trace_stats(TStats)], Data),
    replay_html(Data, Options, Html),
    replay_write_file(Out, Html),
    (   option(quiet(true), Options)
    ->  true
    ;   summary(Out, Game, ByAgent, TStats)
    ).

window(Game0, Options, Game) :-
    option(from(From), Options, -inf),
    option(to(To), Options, inf),
    include(in_window(From, To), Game0.frames, Frames),
    Game = Game0.put(frames, Frames).

in_window(From, To, Frame) :-
    T = Frame.t,
    T >= From,
    T =< To.

trace_counts(T, S0-U0, S-U) :-
    S is S0 + T.skipped,
    U is U0 + T.unknown_kinds.

summary(Out, Game, ByAgent, TS-TU) :-
    Frames = Game.frames,
    length(Frames, N),
    (   Frames = [F|_], last(Frames, L)
    ->  format(atom(Range), 'cycles ~w-~w', [F.t, L.t])
    ;   Range = 'no cycles'
    ),
    dict_keys(ByAgent, Agents),
    length(Agents, NA),
    S = Game.stats,
    format("replay: ~w (~d frames, ~w, ~d agents, ~d rcg lines skipped, ~d ignored, ~d trace lines skipped, ~d of unknown kinds)~n",
           [Out, N, Range, NA, S.skipped, S.ignored, TS, TU]),
    (   S.skipped_examples = [_|_]
    ->  forall(member(skip(Line, Why), S.skipped_examples),
               format(user_error, "  skipped rcg line ~d: ~q~n", [Line, Why]))
    ;   true
    ).

dict_keys(D, Ks) :-
    dict_pairs(D, _, Ps),
    pairs_keys(Ps, Ks).

% ------------------------------------------------------------ view

view_args(Argv, Html, Opts) :-
    view_spec(Spec),
    parse(Spec, Argv, Opts, Pos),
    (   Pos = [Html]
    ->  true
    ;   throw(usage('one replay page (HTML file) expected'))
    ).

fragment(Opts, View, Fragment) :-
    option(cycle(C), Opts, -1),
    option(hide(Hide), Opts, ''),
    option(keys(Keys), Opts, ''),
    option(zoom(Zoom0), Opts, 1),
    (   number(Zoom0) -> Zoom = Zoom0
    ;   atom_number(Zoom0, Zoom), Zoom >= 1 -> true
    ;   throw(usage('--zoom needs a number >= 1'))
    ),
    option(center(Center), Opts, ''),
    findall(P,
            (   C >= 0, format(atom(P), 'cycle=~d', [C])
            ;   Zoom =\= 1.0, format(atom(P), 'zoom=~w', [Zoom])
            ;   Center \== '', format(atom(P), 'center=~w', [Center])
            ;   option(trails(true), Opts), P = 'trails=1'
            ;   Hide \== '', format(atom(P), 'hide=~w', [Hide])
            ;   View == field, P = 'view=field'
            ;   Keys \== '', format(atom(P), 'keys=~w', [Keys])
            ),
            Parts),
    atomic_list_concat(Parts, '&', Fragment).

snapshot_cmd(Argv) :-
    view_args(Argv, Html, Opts),
    option(out(Png), Opts),
    (   Png == ''
    ->  throw(usage('no output file given (-o OUT.png)'))
    ;   true
    ),
    replay_snapshot(Html, Png, Opts).

%!  replay_snapshot(+HtmlFile, +PngFile, +Options) is det.
%
%   Writes a PNG screenshot of the replay page HtmlFile at option
%   cycle(N) to PngFile.  Options: cycle(N), width(W), height(H),
%   full(Bool) (the whole page rather than the field), hide(Agents),
%   zoom(Z) and center('X,Y') (default: centred on the ball),
%   quiet(true).  Throws if the screenshot is blank (one colour covering
%   more than 99% of it).

replay_snapshot(Html, Png, Opts) :-
    option(width(W), Opts, 1050),
    option(height(H), Opts, 700),
    (   option(full(true), Opts) -> View = full ; View = field ),
    fragment(Opts, View, Fragment),
    file_url(Html, Fragment, Url),
    chromium_screenshot(Url, Png, [window(W, H)]),
    Step is max(1, H // 150),                 % about 150 rows suffice to tell blank
    png_read_file(Png, Image, [row_step(Step)]),
    png_colour_stats(Image, Stats),
    (   ( Stats.colours < 3 ; Stats.dominant_share > 0.99 )
    ->  throw(error(replay(blank_snapshot(Png, Stats)), _))
    ;   true
    ),
    (   option(quiet(true), Opts)
    ->  true
    ;   Image = png(_, _, Rows),
        length(Rows, NRows),
        format("snapshot: ~w (~dx~d, ~d colours in ~d of its ~d rows)~n",
               [Png, Stats.width, Stats.height, Stats.colours, NRows, Stats.height])
    ).

prolog:message(error(replay(blank_snapshot(File, Stats)), _)) -->
    prolog:message(replay(blank_snapshot(File, Stats))).

state_cmd(Argv) :-
    view_args(Argv, Html, Opts),
    replay_state(Html, Opts, State),
    json_write_dict(current_output, State, [width(0)]),
    nl.

%!  replay_state(+HtmlFile, +Options, -State) is det.
%
%   State is the page's state (the dict of its `<pre id="state">`) after
%   opening HtmlFile in headless Chromium at option cycle(N), after the
%   keys of option keys(K1,K2,...) were pressed.  Options also:
%   hide(Agents), width(W), height(H).

replay_state(Html, Opts, State) :-
    option(width(W), Opts, 1050),
    option(height(H), Opts, 700),
    fragment(Opts, full, Fragment),
    file_url(Html, Fragment, Url),
    chromium_dump_dom(Url, [window(W, H)], Dom),
    page_state(Dom, State).
