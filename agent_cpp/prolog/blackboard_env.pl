:- module(blackboard_env,
          [ env_open/2,         % +Options, -Handle
            env_close/1,        % +Handle
            env_time/2,         % +Handle, -Now
            env_execute/3,      % +Handle, +Action, -Result
            env_wait/3,         % +Handle, +Timeout, -Events
            soccer_ability/2,   % ?Name, ?Arity
            world_updates//1    % +WorldDict
          ]).

/** <module> The blackboard environment: the interpreter on the basic agent

Implements the environment interface of docs/ENVIRONMENT.md on the
shared-memory blackboard of one basic agent (`icp_agent`, agent_cpp/):

  - an own action `Ability(Own, Args...)` becomes a command to the body,
    Own is not transmitted; its end comes back as `done(Action)` or
    `failed(Action, Reason)` with the very action term that was sent;
  - body events become exogenous actions: `exog(changePlaymode(PM))`,
    `exog(passReceived(P))`, `exog(ballKicked(P))`;
  - once a server cycle the world model becomes `time(Cycle)` followed by
    `set(F, V)` updates: `ballPos`, `playerPos(P)` (decay models),
    `playerDir(P)`, `kickable(P)`, `ballOwner(P)` for every player seen and
    `score`; P is a teammate's number or `opp(N)`;
  - a body that dies or exits gives `lost(body_died)` / `lost(body_exited)`,
    after `failed(Action, body_lost)` for each ability still running; a
    restarted body gives `failed(Action, body_restarted)` for those.

Time is the server cycle. env_wait/3 takes its timeout in seconds of wall
time (a cycle is 0.1 s in real-time mode).

The handle is `bb_env(BB, Agent)`; BB is a blob of library(blackboard),
owned by the opening thread.

@see blackboard.pl for the predicates underneath, docs/AGENT.md.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(apply)).
:- use_module(blackboard).

%!  soccer_ability(?Name, ?Arity) is nondet.
%
%   The abilities of the basic agent and the arity of their action terms
%   (actor included), as in docs/ENVIRONMENT.md; `moveToPos/3` adds a
%   tolerance, `holdBall/2` a number of cycles, `holdBall/3` the point of the
%   next kick.

soccer_ability(intercept, 1).
soccer_ability(directPass, 3).
soccer_ability(directPass, 2).
soccer_ability(kickTo, 3).
soccer_ability(kickTo, 2).
soccer_ability(moveToPos, 2).
soccer_ability(moveToPos, 3).
soccer_ability(receivePass, 1).
soccer_ability(goalShot, 1).
soccer_ability(dribble, 2).
soccer_ability(holdBall, 1).
soccer_ability(holdBall, 2).
soccer_ability(holdBall, 3).
soccer_ability(turnToPoint, 2).
soccer_ability(dashToPoint, 2).
soccer_ability(kickToPoint, 3).
soccer_ability(kick, 3).
soccer_ability(dash, 2).
soccer_ability(turn, 2).
soccer_ability(move, 3).
soccer_ability(stop, 1).

%!  env_open(+Options, -Handle) is det.
%
%   Attaches to the blackboard of a running basic agent. Options:
%
%     - name(Name): the segment, e.g. `'/icp_bb_icp_2'`; or
%     - team(Team) and unum(N): the agent's default name `/icp_bb_Team_N`
%     - agent(A): the interpreter's name for this agent (kept in the handle)
%     - open_timeout(Seconds): keep retrying while the segment does not
%       exist yet (default 10)
%
%   Raises the errors of bb_open/2 (existence, permission, version mismatch).

env_open(Options, bb_env(BB, Agent)) :-
    must_be(list, Options),
    bb_name(Options, Name),
    option(agent(Agent), Options, self),
    option(open_timeout(T), Options, 10),
    must_be(nonneg, T),
    get_time(Now),
    Deadline is Now + T,
    open_retry(Name, Deadline, BB).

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

%!  env_close(+Handle) is det.
%
%   Detaches from the blackboard (the body stops its running ability).
%   Idempotent.

env_close(bb_env(BB, _)) :-
    bb_close(BB).

%!  env_time(+Handle, -Now) is det.
%
%   The server cycle of the latest world snapshot (0 before the first).

env_time(bb_env(BB, _), Now) :-
    bb_world(BB, W),
    Now is max(0, W.cycle).

%!  env_execute(+Handle, +Action, -Result) is det.
%
%   Sends own action Action (an ability of soccer_ability/2) to the body.
%   Result is `ok`, or `failed(Reason)` with Reason one of
%   `unknown_ability(Name/Arity)`, `bad_arguments(Action)`, `body_lost`,
%   `command_queue_full`.

env_execute(bb_env(BB, _), Action, Result) :-
    (   compound(Action),
        compound_name_arity(Action, Name, Arity),
        soccer_ability(Name, Arity)
    ->  Action =.. [Name, _Own | Args],
        (   maplist(ability_param, Args, Params)
        ->  catch(( bb_send(BB, Name, Params, Action, _Id), Result = ok ),
                  E, send_error(E, Result))
        ;   Result = failed(bad_arguments(Action))
        )
    ;   callable(Action)
    ->  functor(Action, Name, Arity),
        Result = failed(unknown_ability(Name/Arity))
    ;   type_error(callable, Action)
    ).

ability_param(X, X) :- number(X), !.
ability_param(X, X) :- atom(X), !.
ability_param([X, Y], [X, Y]) :- number(X), number(Y).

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

env_wait(bb_env(BB, _), Timeout, Events) :-
    must_be(number, Timeout),
    get_time(Now),
    Deadline is Now + max(0, Timeout),
    wait_loop(BB, Deadline, Events).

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

%!  translate(+Raw, +BB, -Events) is det.
%
%   Blackboard events to environment events. Only the last cycle event of
%   a batch carries the world updates (the snapshot is the latest one).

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
translate_one(_, _, playmode(PM)) --> !, [exog(changePlaymode(PM))].
translate_one(_, _, pass_received(P)) --> !, [exog(passReceived(P))].
translate_one(_, _, ball_kicked(P)) --> !, [exog(ballKicked(P))].
translate_one(BB, Last, cycle(C)) --> !,
    [time(C)],
    (   { C == Last }
    ->  { bb_world(BB, W) },
        world_updates(W)
    ;   []
    ).
translate_one(_, _, lost(R)) --> !, [lost(R)].
translate_one(_, _, overflow(Q, N)) --> !,
    { print_message(warning, blackboard_env(overflow(Q, N))) }.
translate_one(_, _, restarted(G)) --> !,
    { print_message(informational, blackboard_env(restarted(G))) }.
translate_one(_, _, E) -->
    { print_message(warning, blackboard_env(unknown_event(E))) }.

%!  world_updates(+World:dict)// is det.
%
%   The `set(F, V)` events of one world snapshot of bb_world/2 (nothing
%   before the first full state).

world_updates(W) -->
    { W.cycle >= 0 },
    !,
    { C = W.cycle,
      BD = W.params.ball_decay,
      PD = W.params.player_decay },
    (   { W.ball.valid == true }
    ->  [ set(ballPos, decay(W.ball.pos, W.ball.vel, C, BD)) ]
    ;   []
    ),
    player_updates(W.players, C, PD),
    [ set(score, W.score) ].
world_updates(_) --> [].

player_updates([], _, _) --> [].
player_updates([P|Ps], C, PD) -->
    { Id = P.id },
    [ set(playerPos(Id), decay(P.pos, P.vel, C, PD)),
      set(playerDir(Id), P.body),
      set(kickable(Id), P.kickable),
      set(ballOwner(Id), P.ball_owner)
    ],
    player_updates(Ps, C, PD).

:- multifile prolog:message//1.

prolog:message(blackboard_env(overflow(Q, N))) -->
    [ 'blackboard: ~D ~w were lost because the queue was full'-[N, Q] ].
prolog:message(blackboard_env(restarted(G))) -->
    [ 'blackboard: the basic agent restarted (generation ~w)'-[G] ].
prolog:message(blackboard_env(unknown_event(E))) -->
    [ 'blackboard: ignoring unknown event ~q'-[E] ].
