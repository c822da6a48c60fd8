:- module(echo_body,
          [ start_echo/3,       % +Name, +ExtraArgs, -Pid
            start_echo_later/3, % +Name, +DelaySeconds, -Pid
            kill_echo/2,        % +Pid, +Signal
            unique_bb_name/2    % +Tag, -Name
          ]).

/** <module> Test helper: run icp_bb_echo as a separate process

icp_bb_echo is a real blackboard body without a soccer server (see
agent_cpp/app/bb_echo.cpp); the Prolog tests talk to it through the
foreign library.
*/

:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module('../blackboard').

echo_exe(Exe) :-
    blackboard:icp_blackboard_library(Lib),
    file_directory_name(Lib, Dir),
    atomic_list_concat([Dir, '/icp_bb_echo'], Exe).

%!  start_echo(+Name, +ExtraArgs, -Pid) is det.
%
%   Starts icp_bb_echo on segment Name and waits until it is ready.

start_echo(Name, Extra, Pid) :-
    echo_exe(Exe),
    process_create(Exe, ['--blackboard', Name | Extra],
                   [stdout(pipe(Out)), process(Pid)]),
    read_line_to_string(Out, Line),
    close(Out),
    (   sub_string(Line, 0, _, _, "icp_bb_echo ready")
    ->  true
    ;   process_wait(Pid, _),
        throw(error(echo_did_not_start(Line), _))
    ).

%!  start_echo_later(+Name, +Delay, -Pid) is det.
%
%   Starts icp_bb_echo on Name after Delay seconds, without waiting.

start_echo_later(Name, Delay, Pid) :-
    echo_exe(Exe),
    format(atom(Script), 'sleep ~w; exec "$0" --blackboard "$1"', [Delay]),
    process_create(path(sh), ['-c', Script, Exe, Name], [stdout(null), process(Pid)]).

%!  kill_echo(+Pid, +Signal) is det.

kill_echo(Pid, Signal) :-
    catch(process_kill(Pid, Signal), _, true),
    process_wait(Pid, _).

%!  unique_bb_name(+Tag, -Name) is det.

unique_bb_name(Tag, Name) :-
    current_prolog_flag(pid, P),
    flag(echo_body_names, N, N+1),
    format(atom(Name), '/icp_bb_plt_~w_~w_~w', [P, Tag, N]).
