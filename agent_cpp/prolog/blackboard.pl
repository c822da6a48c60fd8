:- module(blackboard,
          [ bb_open/2,          % +Name, -BB
            bb_close/1,         % +BB
            bb_world/2,         % +BB, -World:dict
            bb_send/4,          % +BB, +Ability, +Params, -Id
            bb_send/5,          % +BB, +Ability, +Params, +Tag, -Id
            bb_wait_event/3,    % +BB, +Timeout, -Events
            bb_ready/1,         % +BB
            bb_alive/1,         % +BB
            bb_status/2,        % +BB, -Status:dict
            bb_abilities/2,     % +BB, -Abilities
            icp_blackboard_library/1 % -Path
          ]).

/** <module> The blackboard shared with the basic agent

Prolog's side of the shared-memory blackboard of one player: the world
model written by the basic agent (`icp_agent`) once a server cycle, a
command queue to it and an event queue from it. The predicates are defined
in the foreign library `libicp_blackboard.so` of the build directory
(environment variable `ICP_BUILD_DIR`, default `build/` under the
repository root).

A handle is a blob `<icp_blackboard>(...)`; it belongs to the thread that
opened it (the body watches that thread's liveness mutex), so open, use and
close it from one thread. Closing is idempotent; a handle that is garbage
collected is closed.

Events returned by bb_wait_event/3, in arrival order:

  - started(Id, Tag), done(Id, Tag), failed(Id, Tag, Reason)
    for an ability sent with bb_send/4,5 (Tag is the term given to bb_send/5,
    or `Ability(Params...)`; Reason an atom)
  - playmode(PM), pass_received(P), ball_kicked(P)
    (P a teammate's uniform number or opp(N))
  - cycle(C): the body published the world of server cycle C
  - overflow(events, N): N events were lost because the queue was full
  - restarted(Generation): a new body took over; every ability still running
    was reported failed(Id, Tag, body_restarted) just before
  - lost(body_died) or lost(body_exited): the body is gone; running abilities
    are reported failed(Id, Tag, body_lost) once, lost/1 on every call

@see docs/AGENT.md for the segment layout and the ability contracts.
*/

:- use_module(library(error)).

%!  icp_blackboard_library(-Path) is det.
%
%   Path of the foreign library without extension:
%   `$ICP_BUILD_DIR/agent_cpp/libicp_blackboard`, with ICP_BUILD_DIR taken
%   relative to the working directory, default `build/` under the
%   repository root.

icp_blackboard_library(Path) :-
    (   getenv('ICP_BUILD_DIR', Dir0), Dir0 \== ''
    ->  absolute_file_name(Dir0, Dir)
    ;   source_file(blackboard:icp_blackboard_library(_), Here),
        file_directory_name(Here, PrologDir),
        atomic_list_concat([PrologDir, '/../../build'], Dir1),
        absolute_file_name(Dir1, Dir)
    ),
    atomic_list_concat([Dir, '/agent_cpp/libicp_blackboard'], Path).

load_icp_blackboard :-
    icp_blackboard_library(Path),
    file_name_extension(Path, so, File),
    (   exists_file(File)
    ->  use_foreign_library(File, install_icp_blackboard)
    ;   existence_error(foreign_library, File)
    ).

:- initialization(load_icp_blackboard, now).

%!  bb_open(+Name, -BB) is det.
%
%   Attaches to the blackboard segment Name (e.g. `'/icp_bb_l_2'`) as its
%   only controller. Errors: existence_error(blackboard, Name) if there is
%   none, permission_error(open, blackboard, Name) if another controller is
%   attached, blackboard_error(version_mismatch, Name) when the segment was
%   written by a body of another layout (the message names both versions).

%!  bb_close(+BB) is det.
%
%   Detaches; the body then stops its running ability. Idempotent.

%!  bb_world(+BB, -World:dict) is det.
%
%   The latest world snapshot, never torn: a dict with keys `cycle`
%   (-1 before the first), `side` (l/r), `unum`, `playmode`, `score`
%   ([Own,Opp]), `ball` (`_{pos:[X,Y], vel:[VX,VY], valid:Bool}`),
%   `players` (list of dicts with `id`, `unum`, `team` (own/opp), `pos`,
%   `vel`, `body`, `neck`, `goalie`, `kickable`, `ball_owner`, `stamina`,
%   `self`), `self` (own id or `none`), `last_kicker`, `body`
%   (attached/absent/died) and `generation`. Positions in metres in the
%   own team's frame (own goal at x = -52.5), velocities in metres per
%   cycle, directions in degrees.

%!  bb_send(+BB, +Ability, +Params, -Id) is det.
%!  bb_send(+BB, +Ability, +Params, +Tag, -Id) is det.
%
%   Queues ability Ability with Params (at most 6; each a number, an atom
%   or a point [X,Y]) and returns its fresh Id. Tag (a copy is kept) comes
%   back in its started/done/failed events. Raises
%   resource_error(blackboard_command_queue) when the queue is full and
%   blackboard_error(body_lost, Name) when the body is not attached.

%!  bb_wait_event(+BB, +Timeout, -Events) is det.
%
%   Blocks at most Timeout seconds until at least one event is pending
%   and returns all pending events (`[]` on timeout). Waits on a futex in
%   slices of 20 ms, handling Prolog signals in between.

%!  bb_ready(+BB) is det.
%
%   Tells the body that every event bb_wait_event/3 has returned so far has
%   been dealt with and the commands decided on them are queued. A body in
%   synchronous lockstep (`icp_agent --wait-controller-ms`) answers the
%   server's (think) with (done) only after this report for the cycle's
%   events; the commands then start in the next cycle. Call it when the
%   controller has nothing more to do until the next event.

%!  bb_alive(+BB) is semidet.
%
%   True if the body holds the blackboard (noticed at once after it dies).

%!  bb_abilities(+BB, -Abilities:list) is det.
%
%   The body's ability table, one `ability(Name, Types, Ends)` per
%   signature in the body's order: Types a list of `number`, `point`,
%   `atom`; Ends a word saying how the ability ends (`sent`, `ball_away`,
%   ...; docs/AGENT.md). An ability with optional parameters has a row
%   per signature.

%!  bb_status(+BB, -Status:dict) is det.
%
%   `_{body:State, generation:G, pid:P, controller_generation:C,
%   running:N, event_overflows:O, name:Name}`.

:- multifile prolog:error_message//1.

prolog:error_message(blackboard_error(Kind, Name)) -->
    [ 'Blackboard ~q: ~w'-[Name, Kind] ].
