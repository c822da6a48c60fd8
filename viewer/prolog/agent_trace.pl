:- module(agent_trace,
          [ trace_read_file/2,          % +File, -Trace
            trace_parse_string/2,       % +Text, -Trace
            trace_parse_string/3,       % +Text, +DefaultAgent, -Trace
            trace_merge/2,              % +Traces, -ByAgent
            trace_kind/1                % ?Kind
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).

/** <module> Reading the ICPGolog agents' JSON-lines traces

The interpreter writes one JSON object per line:

    {"agent":"p2", "time":17, "kind":"send", "action":"directPass(2,3,normal)"}

with `agent` (a name; null or missing: the trace file's base name, so
`out/trace2.jsonl` is agent `trace2`), `time` (the server cycle the event belongs to),
`kind` and, per kind:

| kind    | fields |
|---------|--------|
| send    | action: the ability sent; optional actor (who performs it) and own (false: planned for a teammate, not executed here) |
| project | cond, prob, cached, configs, traces, pruned, optional program: a probabilistic projection test |
| wait    | cond: the agent waits for an exogenous action or condition |
| exog    | action: an exogenous action arrived |
| sense   | action, value |
| print   | text |
| path    | object ("ball" or a player), points [[Time,X,Y],...]: a projected path (setBallProj / setPlayerProj) |
| end     | status |

Events of other kinds, and lines that are not such objects, are skipped
and counted.  The result of a read is

    trace{events:[Event], skipped:N, unknown_kinds:N}

where each Event is the line's dict with `agent` turned into a string.
*/

%!  trace_kind(?Kind) is nondet.
%
%   Kind (an atom) is a kind of trace event the viewer shows.

trace_kind(send).
trace_kind(project).
trace_kind(wait).
trace_kind(exog).
trace_kind(sense).
trace_kind(print).
trace_kind(path).
trace_kind(end).

%!  trace_read_file(+File, -Trace) is det.
%
%   Trace holds the events of the JSON-lines file File, in file order.

trace_read_file(File, Trace) :-
    file_base_name(File, Base),
    file_name_extension(Name, _, Base),
    atom_string(Name, Default),
    setup_call_cleanup(
        open(File, read, In, [encoding(utf8)]),
        trace_read_stream(In, Default, Trace),
        close(In)).

%!  trace_parse_string(+Text, -Trace) is det.
%!  trace_parse_string(+Text, +DefaultAgent, -Trace) is det.
%
%   Like trace_read_file/2 on a string of JSON lines; events without an
%   agent belong to DefaultAgent (default "agent").

trace_parse_string(Text, Trace) :-
    trace_parse_string(Text, "agent", Trace).

trace_parse_string(Text, Default, Trace) :-
    setup_call_cleanup(
        open_string(Text, In),
        trace_read_stream(In, Default, Trace),
        close(In)).

trace_read_stream(In, Default, trace{events:Events, skipped:Skipped, unknown_kinds:Unknown}) :-
    read_events(In, Default, [], EventsR, 0, Skipped, 0, Unknown),
    reverse(EventsR, Events).

read_events(In, Def, Es0, Es, S0, S, U0, U) :-
    read_line_to_string(In, Line),
    (   Line == end_of_file
    ->  Es = Es0, S = S0, U = U0
    ;   split_string(Line, "", " \t\r", [""])
    ->  read_events(In, Def, Es0, Es, S0, S, U0, U)
    ;   catch(atom_json_dict(Line, Dict, [value_string_as(string)]), _, fail),
        is_dict(Dict)
    ->  (   event(Dict, Def, Event)
        ->  read_events(In, Def, [Event|Es0], Es, S0, S, U0, U)
        ;   known_shape(Dict, Known),
            Known == false
        ->  U1 is U0 + 1,
            read_events(In, Def, Es0, Es, S0, S, U1, U)
        ;   S1 is S0 + 1,
            read_events(In, Def, Es0, Es, S1, S, U0, U)
        )
    ;   S1 is S0 + 1,
        read_events(In, Def, Es0, Es, S1, S, U0, U)
    ).

% known_shape(+Dict, -KnownKind): has agent, time and kind; KnownKind
% tells whether the kind is one the viewer shows (then the event was
% malformed) or not (an unknown kind, ignored).
known_shape(Dict, Known) :-
    get_dict(time, Dict, T), number(T),
    get_dict(kind, Dict, K),
    (   text_atom(K, Kind), trace_kind(Kind)
    ->  Known = true
    ;   Known = false
    ).

event(Dict0, Default, Event) :-
    (   get_dict(agent, Dict0, A), A \== null
    ->  agent_name(A, Agent)
    ;   Agent = Default
    ),
    get_dict(time, Dict0, T), number(T),
    get_dict(kind, Dict0, K), text_atom(K, Kind),
    trace_kind(Kind),
    valid(Kind, Dict0),
    put_dict(agent, Dict0, Agent, Dict1),
    atom_string(Kind, KindS),
    put_dict(kind, Dict1, KindS, Event).

agent_name(A, S) :-
    (   string(A) -> S = A
    ;   atomic(A) -> format(string(S), "~w", [A])
    ).

text_atom(S, A) :-
    (   string(S) -> atom_string(A, S)
    ;   atom(S) -> A = S
    ).

% valid(+Kind, +Dict): the fields the viewer draws are usable.
valid(path, D) :-
    !,
    get_dict(points, D, Ps),
    is_list(Ps),
    maplist(path_point, Ps).
valid(_, _).

path_point([T, X, Y|_]) :-
    number(T), number(X), number(Y).

%!  trace_merge(+Traces, -ByAgent) is det.
%
%   ByAgent is a dict from agent name to that agent's events of all
%   Traces (trace{} dicts), sorted by time, file order kept among events
%   of the same time.

trace_merge(Traces, ByAgent) :-
    foldl(trace_events, Traces, [], EventsR),
    reverse(EventsR, Events0),
    findall(Agent-E,
            ( member(E, Events0), get_dict(agent, E, AgentS), atom_string(Agent, AgentS) ),
            Pairs0),
    msort_by_agent(Pairs0, Groups),
    foldl(add_group, Groups, _{}, ByAgent).

trace_events(Trace, Acc0, Acc) :-
    get_dict(events, Trace, Es),
    reverse(Es, Rs),
    append(Rs, Acc0, Acc).

msort_by_agent(Pairs, Groups) :-
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups).

add_group(Agent-Events, D0, D) :-
    map_list_to_pairs(event_time, Events, Timed),
    keysort(Timed, SortedTimed),
    pairs_values(SortedTimed, Sorted),
    put_dict(Agent, D0, Sorted, D).

event_time(E, T) :-
    get_dict(time, E, T).
