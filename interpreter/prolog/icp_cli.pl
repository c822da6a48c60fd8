:- module(icp_cli,
          [ icp_main/1            % +Argv
          ]).
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(icpgolog).
:- use_module(icp_simenv, []).

/** <module> The command line: icpgolog run | project | check

    icpgolog run DOMAIN PROC [--trace-json FILE] [--env sim[:SCRIPT]] [--agent A]
    icpgolog project DOMAIN 'pproj(C, P)'
    icpgolog check DOMAIN

Exit status 0 on success (`run`: the program ended), 1 otherwise, 2 for
bad usage.
*/

opt_spec([ [opt(help), type(boolean), default(false), shortflags([h]), longflags([help]),
            help('show this help and exit')],
           [opt(trace_json), type(atom), default(''), longflags(['trace-json']),
            help('write the trace as JSON lines to FILE')],
           [opt(env), type(atom), default(sim), longflags([env]),
            help(['environment: sim, sim:SCRIPT (a file of simulated-world terms),',
                  'or a Prolog file exporting the environment interface'])],
           [opt(env_options), type(term), default([]), longflags(['env-options']),
            help('options list for env_open/2 of a Prolog environment file')],
           [opt(agent), type(term), default(none), longflags([agent]),
            help('the agent this interpreter acts for (default: all actions are own)')],
           [opt(evaluator), type(atom), default(progression), longflags([evaluator]),
            help('progression (default) or regression')],
           [opt(horizon), type(float), default(1000.0), longflags([horizon]),
            help('projection / waitFor horizon in time units')],
           [opt(max_idle), type(integer), default(30), longflags(['max-idle']),
            help('stop as blocked after this many empty waits in a row')],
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

%!  icp_main(+Argv) is det.
icp_main(Argv) :-
    opt_spec(Spec),
    catch(opt_parse(Spec, Argv, Opts, Pos), E,
          ( print_message(error, E), halt(2) )),
    (   option(help(true), Opts)
    ->  usage_text, opt_help(Spec, Help), format("~w", [Help]), halt(0)
    ;   true
    ),
    catch(command(Pos, Opts, Code), Err,
          ( print_message(error, Err), Code = 1 )),
    halt(Code).

command([run, DomF, ProcText], Opts, Code) :- !,
    load(DomF, Dom),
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
        true,
        icp_run(Ctx, Proc, Env, Status, _),
        ( M:env_close(Handle), trace_close(Sink), close_json(J) )),
    ( Status == done -> Code = 0 ; Code = 1 ).
command([project, DomF, Text], Opts, 0) :- !,
    load(DomF, Dom),
    parse_term(Text, T),
    (   T = pproj(C, P) -> true
    ;   domain_error(pproj_term, T)
    ),
    ctx_options(Opts, CtxOpts),
    icp_context(Dom, CtxOpts, Ctx),
    icp_initial_state(Ctx, S),
    icp_pproj_stats(Ctx, S, C, P, Prob, stats(NC, NT, Pruned)),
    format("Prob. Proj. Test (# of initial configs: ~d, # of traces: ~d, pruned mass: ~g)~n",
           [NC, NT, Pruned]),
    format("~q = ~10g~n", [T, Prob]).
command([check, DomF], _, 0) :- !,
    load(DomF, _),
    format("~w: ok~n", [DomF]).
command(Pos, _, 2) :-
    format(user_error, "icpgolog: bad arguments ~q~n", [Pos]),
    usage_text.

load(DomF, Dom) :- icp_load_domain(DomF, Dom).

parse_term(Text, T) :-
    catch(term_string(T, Text), E,
          ( print_message(error, E), domain_error(prolog_term, Text) )).

ctx_options(Opts, [horizon(H), evaluator(E), max_idle(MI), seed(Seed), history(Hist)]) :-
    option(horizon(H), Opts),
    option(evaluator(E), Opts),
    option(max_idle(MI), Opts),
    option(seed(Seed), Opts),
    option(history(Hist), Opts).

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
