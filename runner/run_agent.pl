/*  One ICPGolog soccer agent: the interpreter running the soccer domain's
    top-level procedure on-line against a basic agent's blackboard.

    usage: swipl runner/run_agent.pl --unum N --blackboard NAME
                 [--trace FILE] [--json FILE] [--proc NAME]
                 [--domain FILE]... [--quiet] [--restart-grace S]

    The soccer domain (domain/soccer/soccer.pl) is loaded, then every
    --domain FILE in order into the same domain (icp_load_domain/3,
    option extend): a user's file may add procedures, declarations and
    models and override the domain's procedures (`proc`); any other name
    the domain already has is a clash, reported with the file and line.
    The procedure (--proc, a goal such as 'my_plan(2, 3)' is read as a
    term) is checked against the domain before the agent attaches to its
    blackboard, so a typo ends the agent at once.

    The human-readable trace (Figure 9 style) goes to --trace and, unless
    --quiet, to standard output; the JSON-lines trace to --json. The
    foreign library of the blackboard is found through ICP_BUILD_DIR
    (default build/). Exit status 0 when the run ended (done, blocked,
    lost: the body went away), 1 on an error (the domain or the procedure
    rejected, a run-time error: the message is on standard error), 2 on a
    bad command line.
*/
:- use_module(library(optparse)).
:- use_module(repeated_option).
:- use_module(library(option)).

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/..'], Root0),
   absolute_file_name(Root0, Root),
   assertz(icp_root(Root)),
   atomic_list_concat([Root, '/interpreter/prolog/icpgolog'], Icp),
   use_module(Icp),
   atomic_list_concat([Root, '/interpreter/prolog/icp_check'], Chk),
   use_module(Chk, [icp_check_program/3]),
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
      [opt(proc), type(term), default(soccer_agent), longflags([proc]),
       help('the procedure to run (a term: NAME or NAME(ARGS))')],
      [opt(domain), type(atom), default(''), longflags([domain]),
       help('a domain file loaded after the soccer domain (repeatable)')],
      [opt(quiet), type(boolean), default(false), longflags([quiet]),
       help('do not copy the trace to standard output')],
      [opt(restart_grace), type(term), default(0), longflags(['restart-grace']),
       help('seconds to wait for a body that died to be restarted (icp_agent --reconnect) before the run ends with lost(body_died)')],
      [opt(help), type(boolean), default(false), longflags([help]),
       help('show this help')]
    ]).

main(Argv0) :-
    opts_spec(Spec),
    repeated_option('--domain', Argv0, Argv, Domains),
    catch(opt_parse(Spec, Argv, Opts0, _), E, (print_message(error, E), halt(2))),
    Opts = [domains(Domains)|Opts0],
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
    (   Status = error(_) -> halt(1) ; halt(0) ).

run(U, BB, Opts, Status) :-
    icp_root(Root),
    atomic_list_concat([Root, '/domain/soccer/soccer.pl'], DomFile),
    option(domains(Exts), Opts),
    icp_load_domain(DomFile, Dom, [extend(Exts)]),
    option(proc(Proc), Opts),
    check_proc(Dom, Proc),
    option(trace(TraceFile), Opts),
    option(json(JsonFile), Opts),
    option(quiet(Quiet), Opts),
    open_optional(TraceFile, HumanFile),
    open_optional(JsonFile, Json),
    human_stream(Quiet, HumanFile, Human),
    trace_sink([human(Human), json(Json), agent(U)], Sink),
    icp_context(Dom, [agent(U), sink(Sink), max_idle(60)], Ctx),
    option(restart_grace(Grace), Opts),
    EnvOpts = [name(BB), agent(U), open_timeout(20), domain(Dom), restart_grace(Grace)],
    format(user_error, "run_agent ~w: ready, attaching to ~w~n", [U, BB]),
    flush_output(user_error),
    soccer_env:env_open(EnvOpts, H),
    Env = env(soccer_env, H),
    on_signal(term, _, stop_agent),
    on_signal(int, _, stop_agent),
    setup_call_cleanup(
        true,
        catch(icp_run(Ctx, Proc, Env, Status, _), stop_agent, Status = stopped),
        ( catch(soccer_env:env_close(H), _, true),
          trace_close(Sink),
          close_optional(HumanFile), close_optional(Json) )).

%   The procedure must be a program of the domain: checked before the
%   agent attaches, so that a typo ends it before the game starts.
check_proc(Dom, Proc) :-
    icp_check_program(Dom, Proc, Errors),
    (   Errors == []
    ->  true
    ;   throw(error(icp_program_invalid(Proc, Errors), _))
    ).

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
