:- module(icp_simenv,
          [ env_open/2,          % +Options, -Handle
            env_close/1,         % +Handle
            env_time/2,          % +Handle, -Now
            env_execute/3,       % +Handle, +Action, -Result
            env_wait/3,          % +Handle, +Timeout, -Events
            sim_executed/2,      % +Handle, -Actions
            sim_load_script/2    % +File, -Terms
          ]).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(library(readutil)).

/** <module> The pure-Prolog simulated environment

Implements the environment interface of docs/ENVIRONMENT.md for tests,
benchmarks and examples. The world is a script:

| script term | meaning |
|---|---|
| `at(T, Event)` | at time T the world reports Event: `exog(A)`, `set(F, V)`, `done(A)`, `failed(A, R)`, `lost(R)` |
| `sense(Pattern, Value)` | the next executed action unifying with Pattern returns `sensed(Value)` (each consumed once, in order) |
| `outcome(Pattern, Result)` | the next executed action unifying with Pattern returns Result (`ok`, `failed(Reason)`, `sensed(V)`) |
| `start_time(T)` | the initial clock (default 0) |
| `end_time(T)` | the clock does not go past T (default 1000) |

Its clock moves only in env_wait/3: to the next scripted event or by the
timeout, whichever is earlier (the interpreter passes the time until its
models predict a waited-for condition, so waits end at the exact time).
When nothing is scripted any more and the timeout is infinite, or the
clock is at `end_time`, env_wait/3 returns `[]` at once.

The handle is a mutable record owned by the caller (changed with
nb_setarg/3; the log of executed actions is a chain of cells appended in
constant time), so the interface needs no global state.
*/

%!  env_open(+Options, -Handle) is det.
%
%   Options: script(Terms), script_file(File) (a file of script terms),
%   agent(A) (recorded only).
env_open(Options, H) :-
    H = sim(Now, Events, Senses, Outcomes, Log, End, Log),
    Log = cell(start, nil),
    option(script(S0), Options, []),
    (   option(script_file(F), Options)
    ->  sim_load_script(F, S1)
    ;   S1 = []
    ),
    append(S0, S1, Script),
    maplist(check_script_term, Script),
    (   memberchk(start_time(Now), Script) -> true ; Now = 0 ),
    (   memberchk(end_time(End), Script) -> true ; End = 1000 ),
    findall(T-E, member(at(T, E), Script), Ev0),
    keysort(Ev0, Events),
    findall(P-V, member(sense(P, V), Script), Senses),
    findall(P-R, member(outcome(P, R), Script), Outcomes).

check_script_term(T) :-
    (   script_term(T) -> true
    ;   domain_error(icp_sim_script_term, T)
    ).

script_term(at(T, E)) :- number(T), nonvar(E).
script_term(sense(_, _)).
script_term(outcome(_, _)).
script_term(start_time(T)) :- number(T).
script_term(end_time(T)) :- number(T).

%!  sim_load_script(+File, -Terms) is det.
sim_load_script(File, Terms) :-
    setup_call_cleanup(open(File, read, In),
                       read_terms(In, Terms),
                       close(In)).

read_terms(In, Ts) :-
    read_term(In, T, []),
    (   T == end_of_file -> Ts = []
    ;   Ts = [T|Ts1], read_terms(In, Ts1)
    ).

%!  env_close(+H) is det.
env_close(_).

%!  env_time(+H, -Now) is det.
env_time(sim(Now, _, _, _, _, _, _), Now).

%!  sim_executed(+H, -Actions) is det.
%
%   The actions executed so far, oldest first.
sim_executed(sim(_, _, _, _, cell(_, Next), _, _), Actions) :-
    cells(Next, Actions).

cells(nil, []).
cells(cell(A, Next), [A|As]) :- cells(Next, As).

%   The log is a chain of cells; appending sets the tail of the last cell
%   (a small copy) and links the handle's last-cell pointer to it: O(1).
log_append(H, A) :-
    arg(7, H, Last),
    nb_setarg(2, Last, cell(A, nil)),
    arg(2, Last, New),
    nb_linkarg(7, H, New).

%!  env_execute(+H, +A, -Result) is det.
env_execute(H, A, Result) :-
    must_be(ground, A),
    H = sim(_, _, Senses, Outcomes, _, _, _),
    log_append(H, A),
    (   take(A, Outcomes, R, Outcomes1)
    ->  nb_setarg(4, H, Outcomes1), Result = R
    ;   take(A, Senses, V, Senses1)
    ->  nb_setarg(3, H, Senses1), Result = sensed(V)
    ;   Result = ok
    ).

take(A, [P-V|T], V1, T) :- \+ A \= P, !, copy_term(P-V, A-V1).
take(A, [X|T], V, [X|T1]) :- take(A, T, V, T1).

%!  env_wait(+H, +Timeout, -Events) is det.
env_wait(H, Timeout, Events) :-
    H = sim(Now, Pending, _, _, _, End, _),
    (   due(Pending, Now, Due, Rest), Due \== []
    ->  nb_setarg(2, H, Rest), Events = Due
    ;   Timeout =:= 0
    ->  Events = []
    ;   (   Timeout == inf -> Target = 1.0e300 ; Target is Now + Timeout ),
        (   Pending = [Tn-_|_], Tn =< Target, Tn =< End
        ->  T1 is max(Now, Tn),
            nb_setarg(1, H, T1),
            due(Pending, T1, Due, Rest),
            nb_setarg(2, H, Rest),
            Events = [time(T1)|Due]
        ;   Target < 1.0e300, Now < End
        ->  T1 is min(Target, End),
            nb_setarg(1, H, T1),
            Events = [time(T1)]
        ;   Events = []
        )
    ).

due([T-E|R], Now, [E|Es], Rest) :- T =< Now, !, due(R, Now, Es, Rest).
due(R, _, [], R).
