:- module(icp_cli,
          [ icp_main/1            % +Argv
          ]).
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(icpgolog).
:- use_module(icp_simenv, []).
:- use_module(icp_trace, [term_text/2]).
:- use_module(icp_version).
:- use_module(library(http/json)).
:- use_module(library(yall)).
:- use_module(library(apply)).

/** <module> The command line: icpgolog run | project | check

    icpgolog run DOMAIN PROC [--trace-json FILE] [--env sim[:SCRIPT]] [--agent A]
    icpgolog project DOMAIN 'pproj(C, P)' [--trace-json FILE]
    icpgolog check DOMAIN

Every command takes `--domain FILE` (repeatable): files loaded after
DOMAIN into the same domain, in order (icp_load_domain/3, option
`extend`: new procedures and models, overrides of procedures).

Exit status 0 on success (`run`: the program ended), 1 otherwise, 2 for
bad usage (a bad option value included), 130 / 143 when ended by SIGINT /
SIGTERM (the trace is flushed and ends with `END(interrupted(Signal))`).
*/

opt_spec([ [opt(help), type(boolean), default(false), shortflags([h]), longflags([help]),
            help('show this help and exit')],
            [opt(version), type(boolean), default(false), longflags([version]),
            help('print the version and exit')],
           [opt(trace_json), type(atom), default(''), longflags(['trace-json']),
            help('write the trace (run) or the projected traces (project) as JSON lines to FILE')],
           [opt(env), type(atom), default(sim), longflags([env]),
            help(['environment: sim, sim:SCRIPT (a file of simulated-world terms),',
                  'or a Prolog file exporting the environment interface'])],
           [opt(env_options), type(term), default([]), longflags(['env-options']),
            help('options list for env_open/2 of a Prolog environment file')],
           [opt(agent), type(term), default(none), longflags([agent]),
            help('the agent this interpreter acts for (default: all actions are own)')],
           [opt(evaluator), type(atom), default(progression), longflags([evaluator]),
            help('progression (default) or regression')],
           [opt(horizon), type(number), default(1000), longflags([horizon]),
            help('projection / waitFor horizon in time units (a positive number)')],
           [opt(max_idle), type(integer), default(30), longflags(['max-idle']),
            help('stop as blocked after this many empty waits in a row (at least 1)')],
           [opt(max_silent), type(integer), default(300000), longflags(['max-silent']),
            help('error after this many procedure expansions and tests in a row without an action or a passage of time')],
           [opt(proj_memory), type(integer), default(512), longflags(['proj-memory']),
            help('error when projection uses more than this many MB of Prolog stacks')],
           [opt(seed), type(integer), default(42), longflags([seed]),
            help('seed of the generator choosing prob branches on-line')],
           [opt(history), type(boolean), default(true), longflags([history]),
            help('keep the history log (false: constant memory under progression)')],
           [opt(quiet), type(boolean), default(false), shortflags([q]), longflags([quiet]),
            help('no human-readable trace on standard output')]
         ]).

usage_text :-
    format("usage: icpgolog run DOMAIN PROC [options]~n"),
    format("       icpgolog project DOMAIN 'pproj(C, P)' [options]~n"),
    format("       icpgolog check DOMAIN~n~n"),
    format("  run      execute procedure PROC of DOMAIN on-line and print its trace~n"),
    format("  project  evaluate a probabilistic projection from the initial state~n"),
    format("  check    load DOMAIN and run the load-time checks only~n~n").

%   optparse's own number types refuse 500 as a float: `number` takes both.
:- multifile optparse:parse_type/3.
optparse:parse_type(number, Cs, V) :- number_codes(V, Cs).

%   Option values the types do not rule out.
option_check(horizon, H, ( H > 0 ), 'a positive number').
option_check(max_idle, N, ( N >= 1 ), 'an integer of at least 1').
option_check(max_silent, N, ( N >= 1 ), 'an integer of at least 1').
option_check(proj_memory, N, ( N >= 1 ), 'an integer of at least 1 (megabytes)').

bad_option(Opts, Name, V, What) :-
    option_check(Name, V, Test, What),
    Opt =.. [Name, V],
    option(Opt, Opts),
    \+ call(Test).

%!  icp_main(+Argv) is det.
icp_main(Argv0) :-
    install_signal_handlers,
    opt_spec(Spec),
    domain_args(Argv0, Argv, Exts),
    catch(opt_parse(Spec, Argv, Opts0, Pos), E,
          ( print_message(error, E), halt(2) )),
    Opts = [extend(Exts)|Opts0],
    (   option(version(true), Opts)
    ->  icp_version(V), format("icpgolog ~w~n", [V]), halt(0)
    ;   true
    ),
    (   option(help(true), Opts)
    ->  usage_text, opt_help(Spec, Help), format("~w", [Help]),
        format("--domain FILE                  a domain file loaded after DOMAIN (repeatable)~n"),
        halt(0)
    ;   true
    ),
    (   bad_option(Opts, Name, V, What)
    ->  atomic_list_concat(Parts, '_', Name), atomic_list_concat(Parts, '-', Flag),
        format(user_error, "icpgolog: --~w must be ~w, got ~q~n", [Flag, What, V]),
        halt(2)
    ;   true
    ),
    catch(command(Pos, Opts, Code), Err,
          ( print_message(error, Err), Code = 1 )),
    halt(Code).

%   optparse keeps only the last of a repeated option: the --domain files
%   are taken out of the arguments first, in order.
domain_args([], [], []).
domain_args(['--domain', F|As], Bs, [F|Fs]) :- !, domain_args(As, Bs, Fs).
domain_args([A|As], Bs, [F|Fs]) :-
    atom_concat('--domain=', F, A), !, domain_args(As, Bs, Fs).
domain_args([A|As], [A|Bs], Fs) :- domain_args(As, Bs, Fs).

%   SIGINT and SIGTERM end every command at once, the trace flushed. A
%   signal handler cannot be given a value, so the trace of the running
%   command is the one global of the command line (icp_cli_trace).
install_signal_handlers :-
    nb_setval(icp_cli_trace, none),
    on_signal(int, _, icp_cli:interrupted),
    on_signal(term, _, icp_cli:interrupted).

interrupted(Sig) :-
    (   nb_current(icp_cli_trace, trace(Sink, J)), Sink \== none
    ->  catch(( trace_event(Sink, 0, end(interrupted(Sig))), trace_close(Sink),
                close_json(J) ), _, true)
    ;   true
    ),
    upcase_atom(Sig, SIG),
    format(user_error, "icpgolog: interrupted (SIG~w)~n", [SIG]),
    ( Sig == int -> Code = 130 ; Code = 143 ),
    halt(Code).

command([run, DomF, ProcText], Opts, Code) :- !,
    load(DomF, Opts, Dom),
    parse_term(ProcText, Proc),
    option(agent(Agent), Opts),
    (   option(quiet(true), Opts) -> H = none ; H = user_output ),
    option(trace_json(JF), Opts),
    open_json(JF, J),
    trace_sink([human(H), json(J), agent(Agent)], Sink),
    ctx_options(Opts, CtxOpts),
    icp_context(Dom, [sink(Sink), agent(Agent)|CtxOpts], Ctx),
    open_env(Opts, Agent, Env),
    Env = env(M, Handle),
    setup_call_cleanup(
        nb_setval(icp_cli_trace, trace(Sink, J)),
        icp_run(Ctx, Proc, Env, Status, _),
        ( nb_setval(icp_cli_trace, none),
          M:env_close(Handle), trace_close(Sink), close_json(J) )),
    ( Status == done -> Code = 0 ; Code = 1 ).
command([project, DomF, Text], Opts, 0) :- !,
    load(DomF, Opts, Dom),
    parse_term(Text, T),
    (   T = pproj(C, P) -> true
    ;   domain_error(pproj_term, T)
    ),
    ctx_options(Opts, CtxOpts),
    icp_context(Dom, CtxOpts, Ctx),
    icp_initial_state(Ctx, S),
    catch(icp_pproj_traces(Ctx, S, C, P, Prob, report(stats(NC, NT, Pruned), Cut, Traces)),
          E0, ( icp_run_error(Ctx, projection(P), E0, E), throw(E) )),
    format("Prob. Proj. Test (# of initial configs: ~d, # of traces: ~d, pruned mass: ~g)~n",
           [NC, NT, Pruned]),
    format("traces cut off by the horizon: ~d of ~d~n", [Cut, NT]),
    (   NT > 0, Cut =:= NT
    ->  option(horizon(Hz), Opts),
        format(user_error, "Warning: the horizon (~w) cut off every trace: try a larger --horizon~n", [Hz])
    ;   true
    ),
    format("~q = ~10g~n", [T, Prob]),
    option(trace_json(JF), Opts),
    (   JF == '' -> true
    ;   setup_call_cleanup(open(JF, write, Out),
                           write_traces(Out, C, P, Prob, NC, NT, Pruned, Cut, Traces),
                           close(Out))
    ).
command([check, DomF], Opts, 0) :- !,
    load(DomF, Opts, _),
    option(extend(Exts), Opts),
    atomic_list_concat([DomF|Exts], ' + ', Text),
    format("~w: ok~n", [Text]).
command(Pos, _, 2) :-
    format(user_error, "icpgolog: bad arguments ~q~n", [Pos]),
    usage_text.

load(DomF, Opts, Dom) :-
    option(extend(Exts), Opts),
    icp_load_domain(DomF, Dom, [extend(Exts)]).

parse_term(Text, T) :-
    catch(term_string(T, Text), E,
          ( print_message(error, E), domain_error(prolog_term, Text) )).

ctx_options(Opts, [horizon(H), evaluator(E), max_idle(MI), seed(Seed), history(Hist),
                   max_silent(MS), proj_memory(PM)]) :-
    option(horizon(H), Opts),
    option(evaluator(E), Opts),
    option(max_idle(MI), Opts),
    option(seed(Seed), Opts),
    option(history(Hist), Opts),
    option(max_silent(MS), Opts),
    option(proj_memory(PM), Opts).

%   The projected traces as JSON lines: one `projected_trace` per trace,
%   then one `projection` summary (docs/INTERPRETER.md section 10).
write_traces(Out, C, P, Prob, NC, NT, Pruned, Cut, Traces) :-
    forall(nth1(I, Traces, trace(St, W, Holds, Acts, Paths)),
           ( acts_json(Acts, AJ),
             maplist([Obj-Pts, _{object:OT, points:Pts}]>>term_text(Obj, OT), Paths, PJ),
             json_write_dict(Out, _{kind:projected_trace, index:I, status:St, prob:W,
                                   holds:Holds, actions:AJ, paths:PJ}, [width(0)]),
             nl(Out) )),
    term_text(C, CT), term_text(P, PT),
    json_write_dict(Out, _{kind:projection, cond:CT, program:PT, prob:Prob, configs:NC,
                          traces:NT, pruned:Pruned, cut_by_horizon:Cut}, [width(0)]),
    nl(Out).

acts_json(none, null) :- !.
acts_json(Acts, J) :-
    maplist([T-A, _{time:T, action:AT}]>>term_text(A, AT), Acts, J).

open_json('', none) :- !.
open_json(F, S) :- open(F, write, S).
close_json(none) :- !.
close_json(S) :- close(S).

open_env(Opts, Agent, env(M, H)) :-
    option(env(E), Opts),
    (   E == sim
    ->  M = icp_simenv, icp_simenv:env_open([], H)
    ;   atom_concat('sim:', Script, E)
    ->  M = icp_simenv, icp_simenv:env_open([script_file(Script)], H)
    ;   exists_file(E)
    ->  use_module(E),
        module_property(M, file(F)), absolute_file_name(E, F), !,
        option(env_options(EO), Opts),
        ( Agent == none -> EO1 = EO ; EO1 = [agent(Agent)|EO] ),
        M:env_open(EO1, H)
    ;   domain_error(environment, E)
    ).
