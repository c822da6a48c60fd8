:- module(replay_html,
          [ replay_data/4,              % +Game, +ByAgent, +Options, -Data
            replay_html/3,              % +Data, +Options, -Html
            replay_write_file/2,        % +File, +Html
            replay_field/2,             % +ServerParams, -Field
            replay_web_dir/1            % -Dir
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).

/** <module> The self-contained replay page

A replay is one HTML file: the template `viewer/web/index.html` with the
style sheet `viewer/web/viewer.css` and the script `viewer/web/viewer.js`
inlined, and the replay data embedded as JSON in
`<script type="application/json" id="replay-data">`.  The page needs no
network (its Content-Security-Policy forbids any).

The data (format `icp-replay-1`):

    {"format":"icp-replay-1", "source":LogName, "version":RcgVersion,
     "field":{...metres...}, "player_types":[{"player_size":...}|null...],
     "frames":[{"t":T,"pm":Mode,"teams":[L,R],"score":[SL,SR],
                "ball":[X,Y,VX,VY],
                "players":[[Side,Unum,Type,State,X,Y,VX,VY,Body,Neck]...]}...],
     "messages":[{"t":T,"text":S}...],
     "traces":{Agent:[Event...]...},
     "stats":{"lines":N,"shows":N,"skipped":N,"ignored":N,
              "trace_skipped":N,"trace_unknown_kinds":N}}
*/

%!  replay_web_dir(-Dir) is det.
%
%   Dir is the directory of the page's source files (`viewer/web`).

replay_web_dir(Dir) :-
    module_property(replay_html, file(File)),
    file_directory_name(File, PrologDir),
    file_directory_name(PrologDir, ViewerDir),
    directory_file_path(ViewerDir, web, Dir).

%!  replay_field(+ServerParams, -Field) is det.
%
%   Field holds the dimensions of the field in metres: the rcssserver
%   defaults (105 x 68, goal 14.02 x 2.44, penalty area 16.5 x 40.32,
%   ...), with the values of ServerParams (a dict of `server_param`)
%   where it has them (`goal_width`, `ball_size`, `player_size`,
%   `kickable_margin`, and `pitch_length`/`pitch_width` if a writer adds
%   them).

replay_field(Params, Field) :-
    Defaults = field{ length:105.0, width:68.0, goal_width:14.02,
                      goal_depth:2.44, penalty_area_length:16.5,
                      penalty_area_width:40.32, goal_area_length:5.5,
                      goal_area_width:18.32, penalty_spot_dist:11.0,
                      center_circle_r:9.15, corner_arc_r:1.0,
                      goal_post_r:0.06, ball_size:0.085, player_size:0.3,
                      kickable_margin:0.7 },
    Overrides = [ pitch_length-length, pitch_width-width,
                  goal_width-goal_width, ball_size-ball_size,
                  player_size-player_size, kickable_margin-kickable_margin,
                  goal_depth-goal_depth ],
    foldl(override(Params), Overrides, Defaults, Field).

override(Params, Key-FieldKey, F0, F) :-
    (   get_dict(Key, Params, V), number(V), V > 0
    ->  put_dict(FieldKey, F0, V, F)
    ;   F = F0
    ).

%!  replay_data(+Game, +ByAgent, +Options, -Data) is det.
%
%   Data is the dict embedded in the page for the parsed log Game (from
%   rcg_read_file/2) and the agents' events ByAgent (from trace_merge/2).
%   Options: source(Name) names the log; trace_stats(Skipped-Unknown).

replay_data(Game, ByAgent, Options, Data) :-
    option(source(Source), Options, ""),
    option(trace_stats(TSkipped-TUnknown), Options, 0-0),
    atom_string(Source, SourceS),
    Params = Game.params,
    replay_field(Params, Field),
    player_types(Game.player_types, Types),
    Stats0 = Game.stats,
    Data = _{ format:"icp-replay-1", source:SourceS, version:Game.version,
              field:Field, player_types:Types, frames:Game.frames,
              messages:Game.messages, traces:ByAgent,
              stats:_{ lines:Stats0.lines, shows:Stats0.shows,
                       skipped:Stats0.skipped, ignored:Stats0.ignored,
                       trace_skipped:TSkipped,
                       trace_unknown_kinds:TUnknown } }.

% player_types(+Dicts, -List): List[Id] is type Id (null where none).
player_types(Dicts, List) :-
    findall(Id-D, ( member(D, Dicts), get_dict(id, D, Id), integer(Id), Id >= 0, Id < 1000 ), Pairs),
    (   Pairs == []
    ->  List = []
    ;   pairs_keys(Pairs, Ids),
        max_list(Ids, Max),
        numlist(0, Max, All),
        maplist(type_or_null(Pairs), All, List)
    ).

type_or_null(Pairs, Id, T) :-
    (   memberchk(Id-D, Pairs)
    ->  T = D
    ;   T = null
    ).

%!  replay_html(+Data, +Options, -Html) is det.
%
%   Html (a string) is the page for Data.  Options: title(Text).

replay_html(Data, Options, Html) :-
    replay_web_dir(Dir),
    web_file(Dir, 'index.html', Template),
    web_file(Dir, 'viewer.css', Css),
    web_file(Dir, 'viewer.js', Js),
    default_title(Data, Title0),
    option(title(Title), Options, Title0),
    html_text(Title, TitleEsc),
    with_output_to(string(Json0), json_write_dict(current_output, Data, [width(0)])),
    script_safe(Json0, Json),
    fill(Template, "<!--ICP:TITLE-->", TitleEsc, H1),
    fill(H1, "<!--ICP:CSS-->", Css, H2),
    fill(H2, "<!--ICP:JS-->", Js, H3),
    fill(H3, "<!--ICP:DATA-->", Json, Html).

web_file(Dir, Name, Text) :-
    directory_file_path(Dir, Name, Path),
    read_file_to_string(Path, Text, [encoding(utf8)]).

default_title(Data, Title) :-
    (   Data.frames = [F|_], F.teams = [L, R], L \== ""
    ->  format(string(Title), "ICPGolog replay: ~w vs ~w", [L, R])
    ;   format(string(Title), "ICPGolog replay: ~w", [Data.source])
    ).

% fill(+Text, +Marker, +Value, -Result): replace the one Marker.
fill(Text, Marker, Value, Result) :-
    (   sub_string(Text, B, _, A, Marker)
    ->  sub_string(Text, 0, B, _, Before),
        sub_string(Text, _, A, 0, After),
        string_concat(Before, Value, R0),
        string_concat(R0, After, Result)
    ;   existence_error(template_marker, Marker)
    ).

% script_safe(+Json, -Safe): no "<" inside the <script> element ("<" only
% occurs inside JSON strings, where \u003c is the same character).
script_safe(Json, Safe) :-
    split_string(Json, "<", "", Parts),
    atomic_list_concat(Parts, '\\u003c', A),
    atom_string(A, Safe).

html_text(Text, Escaped) :-
    format(string(S), "~w", [Text]),
    string_codes(S, Cs),
    foldl(esc, Cs, Parts, []),
    atomic_list_concat(Parts, A0),
    atom_string(A0, Escaped).

:- det(esc/3).
esc(0'<, ['&lt;'|T], T) :- !.
esc(0'>, ['&gt;'|T], T) :- !.
esc(0'&, ['&amp;'|T], T) :- !.
esc(C, [A|T], T) :- char_code(A, C).

%!  replay_write_file(+File, +Html) is det.
%
%   Writes Html to File (UTF-8), creating or replacing it.

replay_write_file(File, Html) :-
    setup_call_cleanup(
        open(File, write, Out, [encoding(utf8)]),
        write(Out, Html),
        close(Out)).
