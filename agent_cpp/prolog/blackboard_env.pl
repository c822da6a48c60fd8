:- module(blackboard_env,
          [ env_open/2,         % +Options, -Handle
            env_close/1,        % +Handle
            env_time/2,         % +Handle, -Now
            env_execute/3,      % +Handle, +Action, -Result
            env_wait/3,         % +Handle, +Timeout, -Events
            env_accepts/3,      % +Handle, +Action, -Result
            env_abilities/2     % +Handle, -Abilities
          ]).

/** <module> The blackboard environment: transport to and from the basic agent

Implements the environment contract (interpreter/prolog/icp_env.pl,
docs/ENVIRONMENT.md) on the shared-memory blackboard of one basic agent
(`icp_agent`, agent_cpp/). It is transport only and speaks no domain's
words:

  - commands out: an own action `Ability(Own, Args...)` becomes a command to
    the body (Own, the actor, is not transmitted); it is checked against
    the ability table the body publishes (bb_abilities/2), so an unknown
    ability or arguments of the wrong types fail at once; its end comes
    back as `done(Action)` or `failed(Action, Reason)` with the very term
    that was sent;
  - world in: once a server cycle `time(Cycle)` and, for the latest cycle
    of a batch, `set(world, World)` with the world dict of bb_world/2;
    the body's happenings as exogenous actions named as the body names
    them: `exog(playmode(PM))`, `exog(pass_received(P))`,
    `exog(ball_kicked(P))`; the first wait also reports the world the body
    had when the controller attached (the events of earlier cycles were
    meant for no controller): `time(C)`, `exog(playmode(PM))`,
    `set(world, World)`;
  - liveness: a body that dies or exits gives `lost(body_died)` /
    `lost(body_exited)`, after `failed(Action, body_lost)` for each ability
    still running; a body that exits after it reported the server's
    `time_over` (the end of the game; not passed on as a play mode) gives
    `over(time_over)`; a restarted body gives `failed(Action, body_restarted)`.
    With `restart_grace(S)` a body that died is waited for S seconds:
    one restarted on the segment within them (`icp_agent --reconnect`)
    is no loss, and the controller carries on.

A domain's environment (domain/soccer/soccer_env.pl) wraps this one and
turns the world and the body's names into its fluents and actions.

Time is the server cycle. env_wait/3 takes its timeout in seconds of wall
time (a cycle is 0.1 s in real-time mode).

The handle is opaque to callers (use the exported predicates); it owns a
blob of library(blackboard), which belongs to the opening thread.

@see blackboard.pl for the predicates underneath, docs/AGENT.md.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(blackboard).

%!  env_open(+Options, -Handle) is det.
%
%   Attaches to the blackboard of a running basic agent. Options:
%
%     - name(Name): the segment, e.g. `'/icp_bb_icp_2'`; or
%     - team(Team) and unum(N): the agent's default name `/icp_bb_Team_N`
%     - open_timeout(Seconds): keep retrying while the segment does not
%       exist yet (default 10)
%     - world_timeout(Seconds): wait until the body has published its
%       first full state (a world with players), at most that long
%       (default 0); the controller then starts on the body's world
%       whichever process started first (a warning when it times out)
%     - abilities(Required): the abilities the controller will send, a
%       list of `ability(Name, Types)` (Types without the actor: `number`,
%       `point`, `atom`, or `any` where the controller does not say). Each
%       must be in the body's table with that many parameters of those
%       types, else the blackboard is closed again and
%       `error(ability_mismatch(Name, Problem), _)` is raised, Problem
%       `not_in_body(Types)`, `arity(Types, BodySignatures)` or
%       `types(Types, BodySignatures)`.
%     - restart_grace(Seconds): when the body dies (not when it exits),
%       wait that long for a body restarted on the same segment before
%       reporting `lost(body_died)` (default 0: at once). The failures of
%       what was running are reported as they happen; a restart within the
%       grace is only a message.
%
%   Other options are ignored. Raises the errors of bb_open/2 (existence,
%   permission, version mismatch).

env_open(Options, bb_env(BB, Sigs, st(false, Grace, false))) :-
    must_be(list, Options),
    option(restart_grace(Grace), Options, 0),
    must_be(nonneg, Grace),
    bb_name(Options, Name),
    option(open_timeout(T), Options, 10),
    must_be(nonneg, T),
    get_time(Now),
    Deadline is Now + T,
    open_retry(Name, Deadline, BB),
    bb_abilities(BB, Table),
    signatures(Table, Sigs),
    (   option(abilities(Required), Options)
    ->  catch(check_abilities(Required, Table), E,
              ( bb_close(BB), throw(E) ))
    ;   true
    ),
    option(world_timeout(WT), Options, 0),
    must_be(nonneg, WT),
    (   WT > 0
    ->  get_time(T1),
        WorldDeadline is T1 + WT,
        await_world(BB, WorldDeadline)
    ;   true
    ).

%   The controller starts on the body's world, not before it: the program's
%   first step then sees the same world (play mode, positions) whichever
%   process happened to start first.
await_world(BB, Deadline) :-
    (   full_world(BB)
    ->  true
    ;   get_time(Now),
        Now >= Deadline
    ->  print_message(warning, blackboard_env(no_world_yet))
    ;   sleep(0.01),
        await_world(BB, Deadline)
    ).

full_world(BB) :-
    catch(bb_world(BB, W), _, fail),
    W.cycle >= 0,
    get_dict(players, W, Ps), Ps \== [].


bb_name(Options, Name) :-
    option(name(Name0), Options),
    !,
    must_be(atomic, Name0),
    atom_string(Name, Name0).
bb_name(Options, Name) :-
    option(team(Team), Options),
    option(unum(N), Options),
    !,
    must_be(atomic, Team),
    must_be(positive_integer, N),
    format(atom(Name), '/icp_bb_~w_~w', [Team, N]).
bb_name(Options, _) :-
    domain_error(blackboard_env_options(name_or_team_and_unum), Options).

open_retry(Name, Deadline, BB) :-
    catch(bb_open(Name, BB), E, true),
    (   var(E)
    ->  true
    ;   retryable(E),
        get_time(Now), Now < Deadline
    ->  sleep(0.05),
        open_retry(Name, Deadline, BB)
    ;   throw(E)
    ).

retryable(error(existence_error(blackboard, _), _)).
retryable(error(blackboard_error(not_ready, _), _)).

%   The table grouped for env_execute/3: sig(Name, NParams, [Types...]).
signatures(Table, Sigs) :-
    findall(Name-Types, member(ability(Name, Types, _), Table), Pairs),
    findall(sig(N, K, Ts),
            ( bagof(Types, ( member(N-Types, Pairs), length(Types, K) ), Ts0),
              sort(Ts0, Ts) ),
            Sigs).

%!  check_abilities(+Required, +Table) is det.
%
%   Every required `ability(Name, Types)` has a row in the body's table
%   with matching types (`any` matches every type).
check_abilities(Required, Table) :-
    must_be(list, Required),
    maplist(check_ability(Table), Required).

check_ability(Table, ability(Name, Types)) :-
    !,
    findall(Ts, member(ability(Name, Ts, _), Table), BodySigs),
    length(Types, K),
    (   BodySigs == []
    ->  mismatch(Name, not_in_body(Types))
    ;   \+ ( member(Ts, BodySigs), length(Ts, K) )
    ->  mismatch(Name, arity(Types, BodySigs))
    ;   member(Ts, BodySigs), maplist(type_matches, Types, Ts)
    ->  true
    ;   mismatch(Name, types(Types, BodySigs))
    ).
check_ability(_, R) :-
    type_error(ability_requirement, R).

type_matches(any, _) :- !.
type_matches(T, T).

mismatch(Name, Problem) :-
    throw(error(ability_mismatch(Name, Problem), _)).

%!  env_abilities(+Handle, -Abilities) is det.
%
%   The body's ability table as bb_abilities/2 gives it.
env_abilities(bb_env(BB, _, _), Abilities) :-
    bb_abilities(BB, Abilities).

%!  env_close(+Handle) is det.
%
%   Detaches from the blackboard (the body stops its running ability).
%   Idempotent.

env_close(bb_env(BB, _, _)) :-
    bb_close(BB).

%!  env_time(+Handle, -Now) is det.
%
%   The server cycle of the latest world snapshot (0 before the first).

env_time(bb_env(BB, _, _), Now) :-
    bb_world(BB, W),
    Now is max(0, W.cycle).

%!  env_accepts(+Handle, +Action, -Result) is det.
%
%   What env_execute/3 would make of Action without sending it: `ok`, or
%   `failed(unknown_ability(Name/Arity))` (the body has no ability Name
%   with Arity - 1 parameters) or `failed(bad_arguments(Action))` (it has,
%   but not of those types).

env_accepts(bb_env(_, Sigs, _), Action, Result) :-
    (   command(Sigs, Action, failed(R)) -> Result = failed(R) ; Result = ok ).

%!  env_execute(+Handle, +Action, -Result) is det.
%
%   Sends own action Action to the body. Result is `ok`, or `failed(Reason)`
%   with Reason one of `unknown_ability(Name/Arity)`,
%   `bad_arguments(Action)` (env_accepts/3), `body_lost`,
%   `command_queue_full`.

env_execute(bb_env(BB, Sigs, _), Action, Result) :-
    command(Sigs, Action, C),
    (   C = send(Name, Params)
    ->  catch(( bb_send(BB, Name, Params, Action, _Id), Result = ok ),
              E, send_error(E, Result))
    ;   Result = C
    ).

%   command(+Sigs, +Action, -Command): `send(Name, Params)` when the body
%   takes Action, else the failure.
command(Sigs, Action, Command) :-
    (   compound(Action)
    ->  compound_name_arguments(Action, Name, [_Own|Args]),
        length(Args, K),
        (   memberchk(sig(Name, K, TypeLists), Sigs)
        ->  (   maplist(ability_param, Args, Params, Types),
                memberchk(Types, TypeLists)
            ->  Command = send(Name, Params)
            ;   Command = failed(bad_arguments(Action))
            )
        ;   compound_name_arity(Action, Name, Arity),
            Command = failed(unknown_ability(Name/Arity))
        )
    ;   callable(Action)
    ->  functor(Action, Name, Arity),
        Command = failed(unknown_ability(Name/Arity))
    ;   type_error(callable, Action)
    ).

ability_param(X, X, number) :- number(X), !.
ability_param(X, X, atom) :- atom(X), !.
ability_param([X, Y], [X, Y], point) :- number(X), number(Y).

send_error(error(blackboard_error(body_lost, _), _), failed(body_lost)) :- !.
send_error(error(resource_error(blackboard_command_queue), _), failed(command_queue_full)) :- !.
send_error(E, _) :- throw(E).

%!  env_wait(+Handle, +Timeout, -Events) is det.
%
%   Blocks at most Timeout seconds until at least one event is available
%   and returns all pending events in arrival order (`[]` on timeout).
%   Before it blocks (Timeout > 0: the interpreter has nothing to do until
%   the next event) it reports the controller ready with bb_ready/1, so
%   that a body in synchronous lockstep ends the cycle.

env_wait(bb_env(BB, _, St), Timeout, Events) :-
    (   Timeout == inf -> Timeout1 = 1.0e9 ; must_be(number, Timeout), Timeout1 = Timeout ),
    get_time(Now),
    Deadline is Now + max(0, Timeout1),
    wait_loop(BB, Deadline, Events0),
    arg(2, St, Grace),
    ride_out_restart(Events0, BB, Grace, Events1),
    attach_snapshot(BB, St, Events1, Events2),
    game_over(St, Events2, Events).

%   The body reports the server's time_over (the game is over; the body
%   exits when the server falls silent). The controller goes on as before
%   (its plan's last steps are still taken), and the body's exit is then
%   the end of the game, `over(time_over)`, not the loss of the body.
game_over(St, Events0, Events) :-
    (   selectchk(exog(playmode(time_over)), Events0, Events1)
    ->  nb_setarg(3, St, true)
    ;   Events1 = Events0
    ),
    (   arg(3, St, true)
    ->  maplist([E0, E]>>( E0 == lost(body_exited) -> E = over(time_over) ; E = E0 ), Events1, Events)
    ;   Events = Events1
    ).

%   A body that died may be restarted on its segment (by a supervisor, or
%   the runner): within the grace its death is not the end of the run.
ride_out_restart(Events0, BB, Grace, Events) :-
    Grace > 0,
    selectchk(lost(body_died), Events0, Rest),
    !,
    print_message(warning, blackboard_env(awaiting_restart(Grace))),
    get_time(Now),
    Deadline is Now + Grace,
    (   await_restart(BB, Deadline, After)
    ->  append(Rest, After, Events)
    ;   append(Rest, [lost(body_died)], Events)
    ).
ride_out_restart(Events, _, _, Events).

%   Raw events until the restart, translated; fails at the deadline.
await_restart(BB, Deadline, Events) :-
    get_time(Now),
    Left is Deadline - Now,
    Left > 0,
    Slice is min(Left, 0.1),
    bb_wait_event(BB, Slice, Raw),
    (   memberchk(restarted(_), Raw)
    ->  exclude(==(lost(body_died)), Raw, Raw1),
        translate(Raw1, BB, Events)
    ;   await_restart(BB, Deadline, Events)
    ).

wait_loop(BB, Deadline, Events) :-
    get_time(Now),
    Left is max(0, Deadline - Now),
    (   Left > 0 -> bb_ready(BB) ; true ),
    bb_wait_event(BB, Left, Raw),
    translate(Raw, BB, Events0),
    (   Events0 == [], Raw \== [], Left > 0
    ->  wait_loop(BB, Deadline, Events)
    ;   Events = Events0
    ).

%   Until the first cycle: the world the body already has. Its events
%   from before this controller attached went to no controller; the
%   snapshot stands in for them.
attach_snapshot(BB, St, Events0, Events) :-
    (   arg(1, St, false)
    ->  (   snapshot_events(BB, Snap0)
        ->  nb_setarg(1, St, true),
            % the body's own event of the same play mode may be in this
            % batch too: the mode is reported once
            exclude({Events0}/[E]>>( E = exog(playmode(_)), memberchk(E, Events0) ), Snap0, Snap),
            append(Snap, Events0, Events)
        ;   memberchk(time(_), Events0)
        ->  nb_setarg(1, St, true),
            Events = Events0
        ;   Events = Events0
        )
    ;   Events = Events0
    ).

snapshot_events(BB, [time(C)|Events]) :-
    catch(bb_world(BB, W), _, fail),
    C = W.cycle,
    C >= 0,
    get_dict(players, W, Ps), Ps \== [],      % a full state has arrived
    (   get_dict(playmode, W, PM), PM \== unknown
    ->  Events = [exog(playmode(PM)), set(world, W)]
    ;   Events = [set(world, W)]
    ).

%!  translate(+Raw, +BB, -Events) is det.
%
%   Blackboard events to environment events. Only the last cycle event of
%   a batch carries the world (the snapshot is the latest one).

translate(Raw, BB, Events) :-
    last_cycle(Raw, Last),
    foldl(translate_one(BB, Last), Raw, Events, []).

last_cycle(Raw, Last) :-
    (   last_cycle_(Raw, C) -> Last = C ; Last = none ).
last_cycle_(Raw, C) :-
    reverse(Raw, Rev),
    memberchk(cycle(C), Rev).

translate_one(_, _, started(_, _)) --> !.
translate_one(_, _, done(_, Action)) --> !, [done(Action)].
translate_one(_, _, failed(_, Action, Reason)) --> !, [failed(Action, Reason)].
translate_one(_, _, playmode(PM)) --> !, [exog(playmode(PM))].
translate_one(_, _, pass_received(P)) --> !, [exog(pass_received(P))].
translate_one(_, _, ball_kicked(P)) --> !, [exog(ball_kicked(P))].
translate_one(BB, Last, cycle(C)) --> !,
    [time(C)],
    (   { C == Last },
        { bb_world(BB, W) },
        { W.cycle >= 0 }
    ->  [set(world, W)]
    ;   []
    ).
translate_one(_, _, lost(R)) --> !, [lost(R)].
translate_one(_, _, overflow(Q, N)) --> !,
    { print_message(warning, blackboard_env(overflow(Q, N))) }.
translate_one(_, _, restarted(G)) --> !,
    { print_message(informational, blackboard_env(restarted(G))) }.
translate_one(_, _, E) -->
    { print_message(warning, blackboard_env(unknown_event(E))) }.

:- multifile prolog:message//1, prolog:error_message//1.

prolog:message(blackboard_env(overflow(Q, N))) -->
    [ 'blackboard: ~D ~w were lost because the queue was full'-[N, Q] ].
prolog:message(blackboard_env(awaiting_restart(S))) -->
    [ 'blackboard: the basic agent died; waiting ~w s for it to restart'-[S] ].
prolog:message(blackboard_env(restarted(G))) -->
    [ 'blackboard: the basic agent restarted (generation ~w)'-[G] ].
prolog:message(blackboard_env(no_world_yet)) -->
    [ 'blackboard: no full world state from the body yet; starting without it' ].
prolog:message(blackboard_env(unknown_event(E))) -->
    [ 'blackboard: ignoring unknown event ~q'-[E] ].
prolog:error_message(ability_mismatch(Name, Problem)) -->
    [ 'controller and body disagree on ability ~w: '-[Name] ],
    mismatch_text(Name, Problem).

mismatch_text(Name, not_in_body(Types)) -->
    { sig_text(Name, Types, S) },
    [ 'the controller sends ~w, the body has no ability of that name'-[S] ].
mismatch_text(Name, arity(Types, BodySigs)) -->
    { length(Types, K), sigs_text(Name, BodySigs, B) },
    [ 'the controller sends it with ~d parameter(s), the body takes ~w'-[K, B] ].
mismatch_text(Name, types(Types, BodySigs)) -->
    { sig_text(Name, Types, S), sigs_text(Name, BodySigs, B) },
    [ 'the controller sends ~w, the body takes ~w'-[S, B] ].

sig_text(Name, Types, S) :-
    atomic_list_concat(Types, ', ', Ts),
    format(atom(S), '~w(~w)', [Name, Ts]).

sigs_text(Name, Sigs, S) :-
    maplist(sig_text(Name), Sigs, Ss),
    atomic_list_concat(Ss, ' or ', S).
