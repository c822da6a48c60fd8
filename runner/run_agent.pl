/*  One ICPGolog soccer agent: the interpreter running the soccer domain's
    top-level procedure on-line against a basic agent's blackboard.

    usage: swipl runner/run_agent.pl --unum N --blackboard NAME
                 [--trace FILE] [--json FILE] [--proc NAME]
                 [--quiet]

    The human-readable trace (Figure 9 style) goes to --trace and, unless
    --quiet, to standard output; the JSON-lines trace to --json. The
    foreign library of the blackboard is found through ICP_BUILD_DIR
    (default build/). Exit status 0 when the run ended (done, blocked,
    lost: the body went away), 1 on an error.
*/
:- use_module(library(optparse)).
:- use_module(library(option)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/..'], Root0),
   absolute_file_name(Root0, Root),
   assertz(icp_root(Root)),
   atomic_list_concat([Root, '/interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Root, '/agent_cpp/prolog/blackboard_env'], Bb),
   use_module(Bb, []),
   atomic_list_concat([Root, '/domain/soccer/soccer_env'], Se),
   use_module(Se, []).

:- initialization(main, main).

opts_spec(
    [ [opt(unum), type(integer), default(-1), longflags([unum]),
       help('uniform number of this agent (names it in the trace)')],
      [opt(blackboard), type(atom), default(''), longflags([blackboard]),
       help('shared-memory segment of the basic agent, e.g. /icp_bb_ICP_2')],
      [opt(trace), type(atom), default(''), longflags([trace]),
       help('file for the human-readable trace')],
      [opt(json), type(atom), default(''), longflags([json]),
       help('file for the JSON-lines trace')],
      [opt(proc), type(atom), default(soccer_agent), longflags([proc]),
       help('the procedure to run')],
      [opt(quiet), type(boolean), default(false), longflags([quiet]),
       help('do not copy the trace to standard output')],
      [opt(help), type(boolean), default(false), longflags([help]),
       help('show this help')]
    ]).

main(Argv) :-
    opts_spec(Spec),
    catch(opt_parse(Spec, Argv, Opts, _), E, (print_message(error, E), halt(2))),
    (   option(help(true), Opts)
    ->  opt_help(Spec, Help), format("~w", [Help]), halt(0)
    ;   true
    ),
    option(unum(U), Opts),
    option(blackboard(BB), Opts),
    (   U > 0, BB \== ''
    ->  true
    ;   format(user_error, "run_agent: --unum and --blackboard are required (see --help)~n", []),
        halt(2)
    ),
    catch(run(U, BB, Opts, Status), E2, (print_message(error, E2), halt(1))),
    format(user_error, "run_agent ~w: ~q~n", [U, Status]),
    halt(0).

run(U, BB, Opts, Status) :-
    icp_root(Root),
    atomic_list_concat([Root, '/domain/soccer/soccer.pl'], DomFile),
    icp_load_domain(DomFile, Dom),
    option(trace(TraceFile), Opts),
    option(json(JsonFile), Opts),
    option(quiet(Quiet), Opts),
    open_optional(TraceFile, HumanFile),
    open_optional(JsonFile, Json),
    human_stream(Quiet, HumanFile, Human),
    trace_sink([human(Human), json(Json), agent(U)], Sink),
    icp_context(Dom, [agent(U), sink(Sink), max_idle(60)], Ctx),
    EnvOpts = [name(BB), agent(U), open_timeout(20), domain(Dom)],
    format(user_error, "run_agent ~w: ready, attaching to ~w~n", [U, BB]),
    flush_output(user_error),
    soccer_env:env_open(EnvOpts, H),
    Env = env(soccer_env, H),
    on_signal(term, _, stop_agent),
    on_signal(int, _, stop_agent),
    option(proc(Proc), Opts),
    setup_call_cleanup(
        true,
        catch(icp_run(Ctx, Proc, Env, Status, _), stop_agent, Status = stopped),
        ( catch(soccer_env:env_close(H), _, true),
          trace_close(Sink),
          close_optional(HumanFile), close_optional(Json) )).

stop_agent(_Signal) :-
    throw(stop_agent).

open_optional('', none) :- !.
open_optional(File, S) :-
    open(File, write, S, [encoding(utf8), buffer(line)]).

close_optional(none) :- !.
close_optional(S) :- close(S).

%   The human trace: the file, standard output, or both (a tee stream).
human_stream(true, File, File) :- !.
human_stream(false, none, user_output) :- !.
human_stream(false, File, Tee) :-
    open_prolog_stream(run_agent_tee, write, Tee, []),
    set_stream(Tee, buffer(line)),
    nb_setval(run_agent_tee_file, File).

run_agent_tee:stream_write(_, Text) :-
    nb_getval(run_agent_tee_file, File),
    write(File, Text), flush_output(File),
    write(user_output, Text), flush_output(user_output).
run_agent_tee:stream_close(_).
