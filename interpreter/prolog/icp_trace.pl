:- module(icp_trace,
          [ trace_sink/2,        % +Options, -Sink
            trace_event/3,       % +Sink, +Time, +Event
            trace_close/1,       % +Sink
            term_text/2          % +Term, -String
          ]).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).

/** <module> The execution trace: human-readable lines and JSON lines

A sink is a value `sink(Human, Json, Agent)`: `Human` and `Json` are
streams chosen by the caller (or `none`), Agent the agent name (or
`none`). Nothing is printed from the core of the interpreter except
through a sink.

Events (Prolog terms given to trace_event/3):

| event | human line (like the paper's Figure 9) |
|---|---|
| `send(A, Actor, Own)` | `send(nextSkill(2), [directPass, [3, pass_NORMAL]])`; an action of another agent's (`Own` false), followed but not sent: `send(nextSkill(3), receivePass)   (for 3)` |
| `project(C, P, Prob, Cached, NConfigs, NTraces, Pruned)` | `Prob. Proj. Test pproj(owner=3,try_direct_pass(2,3)) = 0.2950 (# of initial configs: 1, # of traces: 4)` or `Prob. Proj. Test pproj(owner=3,try_direct_pass(2,3)) = 0.2950 (cached result)`: what was projected (as written, cut to 160 characters with `...`; the JSON line has it whole), then the figures of the paper's Figure 9 |
| `wait(Conds)` | `WAITING FOR EXOGENOUS ACTIONS...` |
| `exog(A)` | `exog(changePlaymode(play_on))` |
| `sense(A, V)` | `sensed(A, V)` |
| `print(T)` | `write(T)` |
| `path(Obj, Points)` | `path(ball,[X,Y],...)` (the end point; the soccer domain prints `setBallProj([X,Y],...)`) |
| `search(Reason, Steps)` | none (JSON only): an on-line search, why (`start`, `changed`, `off_plan`, `plan_end`, `every_step`) and the steps of the plan found (`none`) |
| `end(Status)` | `END(Status)` (`END(error)` for a run-time error, whose message is printed apart) |

A domain prints lines of its own through the hook trace_line_hook/2
(domain/soccer/soccer_trace.pl gives the paper's `setBallProj` lines).

The JSON lines (one object per line, see docs/INTERPRETER.md) carry
`agent` (string or null), `time` (number) and `kind`, plus per kind:
send {action, actor, own}, project {cond, prob, cached, configs, traces,
pruned}, wait {cond}, exog {action}, sense {action, value}, print {text},
path {object, points: [[t,x,y],...]}, search {reason, steps (null: no
plan)}, end {status}.
*/

:- multifile trace_line_hook/2.

%!  trace_line_hook(+Event, -Line) is semidet.
%
%   Domain hook (multifile): the human-readable line (a string, no
%   newline) of Event, in place of the generic one. The first solution
%   counts; a hook that fails or raises leaves the generic line.

%!  trace_sink(+Options, -Sink) is det.
%
%   Options: human(Stream), json(Stream), agent(A); missing ones are `none`.
trace_sink(Options, sink(H, J, A)) :-
    option(human(H), Options, none),
    option(json(J), Options, none),
    option(agent(A), Options, none).

%!  trace_close(+Sink) is det.
%
%   Flush the sink's streams (closing is the owner's business).
trace_close(none) :- !.
trace_close(sink(H, J, _)) :-
    ( H == none -> true ; flush_output(H) ),
    ( J == none -> true ; flush_output(J) ).

%!  trace_event(+Sink, +Time, +Event) is det.
trace_event(none, _, _) :- !.
trace_event(sink(H, J, A), T, E) :-
    (   H == none -> true
    ;   catch(human(H, A, E), Err, print_message(warning, Err))
    ),
    (   J == none -> true
    ;   catch(json(J, A, T, E), Err2, print_message(warning, Err2))
    ).

human(Out, _, E) :-
    catch(trace_line_hook(E, Line), _, fail),
    !,
    format(Out, "~w~n", [Line]).
human(Out, _, send(A, Actor, Own)) :- !,
    skill_term(A, Actor, Skill),
    (   Actor == none
    ->  format(Out, "send(~q)~n", [A])
    ;   Own == false
    ->  % a teammate's action, followed in this agent's program, not sent
        format(Out, "send(nextSkill(~q), ~q)   (for ~q)~n", [Actor, Skill, Actor])
    ;   format(Out, "send(nextSkill(~q), ~q)~n", [Actor, Skill])
    ).
human(Out, _, project(C, P, Prob, true, _, _, _)) :- !,
    projected_text(C, P, What),
    format(Out, "Prob. Proj. Test ~w = ~4f (cached result)~n", [What, Prob]).
human(Out, _, project(C, P, Prob, false, NC, NT, Pruned)) :- !,
    projected_text(C, P, What),
    (   Pruned > 0
    ->  format(Out, "Prob. Proj. Test ~w = ~4f (# of initial configs: ~d, # of traces: ~d, pruned mass: ~g)~n",
               [What, Prob, NC, NT, Pruned])
    ;   format(Out, "Prob. Proj. Test ~w = ~4f (# of initial configs: ~d, # of traces: ~d)~n",
               [What, Prob, NC, NT])
    ).
human(Out, _, wait(_)) :- !,
    format(Out, "WAITING FOR EXOGENOUS ACTIONS...~n", []).
human(Out, _, exog(A)) :- !, format(Out, "exog(~q)~n", [A]).
human(Out, _, sense(A, V)) :- !, format(Out, "sensed(~q, ~q)~n", [A, V]).
human(Out, _, print(T)) :- !,
    text_of(T, S), format(Out, "write(~w)~n", [S]).
human(Out, _, path(Obj, Points)) :- !,
    last(Points, [_, X, Y]),
    format(Out, "path(~q,[~2f,~2f],...)~n", [Obj, X, Y]).
human(_, _, search(_, _)) :- !.    % not a line of the paper's traces
human(Out, _, end(error(_))) :- !, format(Out, "END(error)~n", []).
human(Out, _, end(St)) :- !, format(Out, "END(~q)~n", [St]).
human(Out, _, E) :- format(Out, "~q~n", [E]).

%   What a projection projected, as the JSON trace writes it
%   (`pproj(Cond,Program)`), cut to 160 characters.
projected_text(C, P, Text) :-
    term_text(pproj(C, P), S),
    string_length(S, N),
    (   N =< 160
    ->  Text = S
    ;   sub_string(S, 0, 157, _, S0), string_concat(S0, "...", Text)
    ).

%   The paper's skill notation: the actor (first argument) is not shown.
skill_term(A, Actor, Skill) :-
    (   compound(A), A =.. [N, First|Rest], First == Actor
    ->  ( Rest == [] -> Skill = N ; Skill = [N, Rest] )
    ;   Skill = A
    ).

text_of(T, S) :- string(T), !, S = T.
text_of(T, S) :- atom(T), !, atom_string(T, S).
text_of(T, S) :- term_text(T, S).

%!  term_text(+T, -S) is det.
%
%   The text of a term as written (quoted, operators kept).
term_text(T, S) :-
    format(string(S), "~q", [T]).

json(Out, Agent, T, E) :-
    event_dict(E, Kind, D0),
    agent_json(Agent, AJ),
    time_json(T, TJ),
    put_dict(_{agent:AJ, time:TJ, kind:Kind}, D0, D),
    json_write_dict(Out, D, [width(0)]),
    nl(Out).

agent_json(none, null) :- !.
agent_json(A, S) :- term_text_plain(A, S).

term_text_plain(A, S) :- atom(A), !, atom_string(A, S).
term_text_plain(A, S) :- term_text(A, S).

time_json(T, T) :- number(T), !.
time_json(_, 0).

event_dict(send(A, Actor, Own), send, _{action:AT, actor:ActJ, own:Own}) :- !,
    term_text(A, AT), agent_json(Actor, ActJ).
event_dict(project(C, P, Prob, Cached, NC, NT, Pruned), project,
           _{cond:CT, program:PT, prob:Prob, cached:Cached, configs:NC,
             traces:NT, pruned:Pruned}) :- !,
    term_text(C, CT), term_text(P, PT).
event_dict(wait(Conds), wait, _{cond:CT}) :- !, term_text(Conds, CT).
event_dict(exog(A), exog, _{action:AT}) :- !, term_text(A, AT).
event_dict(sense(A, V), sense, _{action:AT, value:VT}) :- !,
    term_text(A, AT), term_text(V, VT).
event_dict(print(T), print, _{text:S}) :- !, text_of(T, S).
event_dict(path(Obj, Points), path, _{object:OT, points:Points}) :- !,
    term_text_plain(Obj, OT).
event_dict(search(R, N), search, _{reason:R, steps:NJ}) :- !,
    ( N == none -> NJ = null ; NJ = N ).
event_dict(end(St), end, _{status:ST}) :- !, term_text(St, ST).
event_dict(E, other, _{event:ET}) :- term_text(E, ET).
