:- module(icp_headless,
          [ chromium_executable/1,      % -Path
            chromium_dump_dom/3,        % +Url, +Options, -Dom
            chromium_dump_dom/4,        % +Url, +Options, -Dom, -Console
            chromium_screenshot/3,      % +Url, +PngFile, +Options
            file_url/3,                 % +File, +Fragment, -Url
            page_state/2,               % +Dom, -State
            page_probes/2               % +Dom, -States
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(uri)).
:- use_module(library(http/json)).

/** <module> Running the replay page in headless Chromium

Debian's `chromium` (or the program named by the environment variable
`ICP_CHROMIUM`) is started with

    --headless --no-sandbox --disable-gpu --disable-background-networking

and a fresh profile directory that is removed afterwards, either to print
the page's DOM after its scripts ran (`--dump-dom`) or to write a PNG
screenshot (`--screenshot`).  Each run is bounded by a timeout
(default 60 s); a browser that does not finish is killed (only the
process started here) and an error is thrown.
*/

:- multifile prolog:message//1.

prolog:message(headless(no_chromium)) -->
    [ 'no chromium found: install Debian\'s chromium (make deps) or set ICP_CHROMIUM' ].
prolog:message(error(headless(failed(Exe, Status, Tail)), _)) -->
    [ '~w exited with ~q; its last output:~n~s'-[Exe, Status, Tail] ].
prolog:message(error(headless(timeout(Exe, Secs)), _)) -->
    [ '~w did not finish within ~w s and was stopped'-[Exe, Secs] ].
prolog:message(error(headless(no_state(Id)), _)) -->
    [ 'the page has no <pre id="~w"> with JSON: not a replay page, or its script failed'-[Id] ].

%!  chromium_executable(-Path) is semidet.
%
%   Path is the browser to run: $ICP_CHROMIUM, else the first of
%   chromium, chromium-browser, google-chrome on the PATH.

chromium_executable(Path) :-
    (   getenv('ICP_CHROMIUM', P), P \== ''
    ->  Path = P
    ;   member(Name, [chromium, 'chromium-browser', 'google-chrome', 'google-chrome-stable']),
        absolute_file_name(path(Name), Path, [access(execute), file_errors(fail)])
    ->  true
    ).

%!  file_url(+File, +Fragment, -Url) is det.
%
%   Url is the file:// URL of File with the fragment Fragment
%   (without `#`; '' for none).

file_url(File, Fragment, Url) :-
    absolute_file_name(File, Abs, [access(read)]),
    uri_file_name(Url0, Abs),
    (   Fragment == ''
    ->  Url = Url0
    ;   atomic_list_concat([Url0, '#', Fragment], Url)
    ).

%!  chromium_dump_dom(+Url, +Options, -Dom) is det.
%
%   Dom (a string) is the serialized DOM of Url after its scripts ran.
%   Options: window(W, H) (default 1000 x 720), timeout(Seconds),
%   virtual_time(Ms): let the page's timers run for Ms milliseconds of
%   the browser's virtual time first (deterministic, not wall-clock).

chromium_dump_dom(Url, Options, Dom) :-
    chromium_dump_dom(Url, Options, Dom, _).

%!  chromium_dump_dom(+Url, +Options, -Dom, -Console) is det.
%
%   As chromium_dump_dom/3; Console is the list of messages the page
%   wrote to its console (uncaught errors included), as strings.

chromium_dump_dom(Url, Options, Dom, Console) :-
    run_chromium(['--dump-dom', Url], Options, Dom, ErrText),
    split_string(ErrText, "\n", "", Lines),
    include(console_line, Lines, Console).

console_line(Line) :-
    sub_string(Line, _, _, _, ":CONSOLE").

%!  chromium_screenshot(+Url, +PngFile, +Options) is det.
%
%   Writes a PNG screenshot of Url to PngFile.  Options as for
%   chromium_dump_dom/3.

chromium_screenshot(Url, Png, Options) :-
    absolute_file_name(Png, Abs),
    (   exists_file(Abs) -> delete_file(Abs) ; true ),
    format(atom(Shot), '--screenshot=~w', [Abs]),
    run_chromium([Shot, Url], Options, _, _),
    (   exists_file(Abs)
    ->  true
    ;   existence_error(screenshot, Abs)
    ).

run_chromium(Args, Options, Stdout, ErrText) :-
    (   chromium_executable(Exe)
    ->  true
    ;   throw(error(headless(no_chromium), _))
    ),
    option(window(W, H), Options, window(1000, 720)),
    option(timeout(Timeout), Options, 60),
    tmp_file(icp_chromium, Profile),
    make_directory(Profile),
    directory_file_path(Profile, 'stderr.log', ErrLog),
    format(atom(Size), '--window-size=~w,~w', [W, H]),
    format(atom(Prof), '--user-data-dir=~w', [Profile]),
    Flags = [ '--headless', '--no-sandbox', '--disable-gpu',
              '--disable-background-networking', '--no-first-run',
              '--disable-extensions', '--disable-sync', '--mute-audio',
              '--hide-scrollbars', '--disable-dev-shm-usage',
              '--force-device-scale-factor=1', '--enable-logging=stderr', '--v=0',
              Size, Prof ],
    (   option(virtual_time(VT), Options)
    ->  format(atom(VTA), '--virtual-time-budget=~d', [VT]),
        Flags1 = [VTA|Flags]
    ;   Flags1 = Flags
    ),
    append(Flags1, Args, AllArgs),
    setup_call_cleanup(
        open(ErrLog, write, Err),
        run_process(Exe, AllArgs, Err, Timeout, Status, Stdout),
        close(Err)),
    read_file_to_string(ErrLog, ErrText, []),
    catch(delete_directory_and_contents(Profile), _, true),
    (   Status == exit(0)
    ->  true
    ;   Status == timeout
    ->  throw(error(headless(timeout(Exe, Timeout)), _))
    ;   tail_lines(ErrText, 8, Tail),
        throw(error(headless(failed(Exe, Status, Tail)), _))
    ).

run_process(Exe, Args, Err, Timeout, Status, Stdout) :-
    process_create(Exe, Args,
                   [ stdin(null), stdout(pipe(Out)), stderr(stream(Err)),
                     process(Pid) ]),
    set_stream(Out, encoding(utf8)),
    call_cleanup(read_string(Out, _, Stdout), close(Out)),
    (   process_wait(Pid, St, [timeout(Timeout)]),
        St \== timeout
    ->  Status = St
    ;   catch(process_kill(Pid, kill), _, true),
        process_wait(Pid, _, [timeout(5)]),
        Status = timeout
    ).

tail_lines(Text, N, Tail) :-
    split_string(Text, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    length(Lines, Len),
    Skip is max(0, Len - N),
    length(Prefix, Skip),
    append(Prefix, Last, Lines),
    atomic_list_concat(Last, '\n', A),
    atom_codes(A, Tail).

%!  page_state(+Dom, -State) is det.
%
%   State is the dict the replay page wrote as JSON into its
%   `<pre id="state">` element, read from a dumped DOM.

page_state(Dom, State) :-
    page_json(Dom, state, State).

%!  page_probes(+Dom, -States) is det.
%
%   States is the list of states the page kept in `<pre id="probes">`
%   for the cycles of its `#probe=C1,C2,...` fragment.

page_probes(Dom, States) :-
    page_json(Dom, probes, States).

page_json(Dom, Id, Value) :-
    format(string(Open), "<pre id=\"~w\"", [Id]),
    (   once(sub_string(Dom, B0, _, _, Open)),
        sub_string(Dom, B0, _, 0, From),
        once(sub_string(From, G, 1, _, ">")),
        S is G + 1,
        once(sub_string(From, E, _, _, "</pre>")),
        E > S,
        Len is E - S,
        sub_string(From, S, Len, _, Escaped),
        unescape_html(Escaped, Json),
        catch(atom_json_dict(Json, Value0, [value_string_as(string)]), _, fail)
    ->  Value = Value0
    ;   throw(error(headless(no_state(Id)), _))
    ).

unescape_html(In, Out) :-
    foldl(replace, ["&lt;"-"<", "&gt;"-">", "&quot;"-"\"", "&#39;"-"'", "&nbsp;"-" ", "&amp;"-"&"], In, Out).

replace(From-To, In, Out) :-
    split_string_on(In, From, Parts),
    atomic_list_concat(Parts, To, A),
    atom_string(A, Out).

split_string_on(S, Sep, Parts) :-
    (   sub_string(S, B, L, A, Sep)
    ->  sub_string(S, 0, B, _, P),
        sub_string(S, _, A, 0, Rest0),
        _ = L,
        split_string_on(Rest0, Sep, Ps),
        Parts = [P|Ps]
    ;   Parts = [S]
    ).
