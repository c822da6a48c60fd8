% Load-time checks (docs/LANGUAGE.md section 8): malformed domains and programs
% are rejected when loaded, with the file, the procedure and the term.
:- use_module('../prolog/icpgolog').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).

base("
prim_fluent(n). prim_fluent(on(_)). cont_fluent(pos).
prim_action(a). prim_action(b). prim_action(mv(_)).
exog_action(bump).
poss(a, true). poss(b, true). poss(mv(_), true).
causes_val(mv(X), n, X, true).
initial_val(n, 0).
initial_ll(pos, constant([0, 0])).
proc(ok, [a, b, mv(n + 1)]).
").

%   bad(Name, Clauses, ExpectedMessagePart, ExpectedTermPart)
bad(undeclared_action,       "proc(p, [a, foo]).",                  "undeclared action_or_procedure foo/0", "foo").
bad(undeclared_proc_call,    "proc(p, helper(1)).",                 "undeclared action_or_procedure helper/1", "helper(1)").
bad(action_wrong_arity,      "proc(p, mv(1, 2)).",                  "wrong arity: mv/2 used, declared as [mv/1]", "mv(1,2)").
bad(proc_wrong_arity,        "proc(p, ok(1)).",                     "wrong arity: ok/1 used, declared as [ok/0]", "ok(1)").
bad(undeclared_fluent_atom,  "proc(p, ?(speed > 3)).",              "undeclared fluent speed", "speed").
bad(undeclared_fluent_term,  "proc(p, ?(speedOf(me) > 3)).",        "undeclared fluent_or_function speedOf/1", "speedOf(me)").
bad(undeclared_condition,    "proc(p, ?(ready)).",                  "undeclared fluent_or_condition ready/0", "ready").
bad(fluent_wrong_arity,      "proc(p, ?(on(1, 2))).",               "wrong arity: on/2 used, declared as [on/1]", "on(1,2)").
bad(if_one_argument,         "proc(p, if(true)).",                  "malformed construct if/1", "if(true)").
bad(while_three_arguments,   "proc(p, while(true, a, b)).",         "malformed construct while/3", "while(true,a,b)").
bad(prob_out_of_range,       "proc(p, prob(1.5, a, b)).",           "probability_out_of_range(1.5)", "prob(1.5,a,b)").
bad(pconc_not_a_list,        "proc(p, pconc(a)).",                  "malformed construct pconc (not_a_list)", "a").
bad(pi_not_a_variable,       "proc(p, pi(f(x), a)).",               "malformed construct pi (variable_expected)", "pi(f(x),a)").
bad(pi_domain_not_a_list,    "proc(p, pi(X, foo, mv(X))).",         "malformed construct pi (domain_not_a_list)", "foo").
bad(interrupt_malformed,     "proc(p, prioritized_interrupts([a])).", "not_an_interrupt", "a").
bad(sequence_not_a_list,     "proc(p, [a|b]).",                     "malformed construct sequence (not_a_list)", "[a|b]").
bad(condition_wrong_arity,   "proc(p, waitFor(and(n > 1, n < 3, true))).", "malformed construct and/3", "and(").
bad(fluent_as_program,       "proc(p, [a, n]).",                    "n/0 is a fluent(prim), not an action or procedure", "n").
bad(poss_undeclared_action,  "poss(jump, true).",                   "undeclared action jump/0", "jump").
bad(effect_undeclared_fluent,"causes_val(a, height, 1, true).",     "undeclared fluent height/0", "height").
bad(effect_undeclared_action,"causes_val(fly, n, 1, true).",        "undeclared action fly/0", "fly").
bad(effect_unknown_model,    "causes_val(b, pos, spline(1, 2), true).", "unknown low-level model spline/2", "spline(1,2)").
bad(no_poss,                 "prim_action(c).",                     "primitive action c/0 has no poss/2 precondition", "c").
bad(conflicting_decl,        "prim_fluent(a).",                     "declared both as", "a").
bad(duplicate_proc,          "proc(ok, [b]).",                      "procedure ok/0 defined more than once", "ok").
bad(undefined_prolog_goal,   "proc(p, ?(prolog(no_such_pred(1)))).", "undefined Prolog predicate no_such_pred/1", "no_such_pred(1)").
bad(initial_undeclared,      "initial_val(speed, 3).",              "undeclared fluent speed/0", "speed").
bad(senses_undeclared,       "senses(a, partner).",                 "undeclared fluent partner/0", "partner").
bad(def_undeclared,          "def(fast, speedOf(me) > 3).",         "undeclared fluent_or_function speedOf/1", "speedOf(me)").
bad(quantifier_not_var,      "proc(p, ?(some(f(x), true))).",       "variable_expected", "some(f(x),true)").
bad(initial_ll_discrete,     "initial_ll(n, constant(1)).",         "n is not a cont_fluent", "n").
bad(ends_when_undeclared,    "ends_when(run, true).",               "undeclared action run/0", "run").
bad(velocity_of_discrete,    "proc(p, ?(velocity(n) > 1)).",        "n is not a cont_fluent", "velocity(n)").
bad(syntax_error,            "proc(p, [a, ).",                      "syntax error", "cannot_start_term").
bad(pproj_bad_program,       "proc(p, ?(pproj(true, [a, zap]) > 0.5)).", "undeclared action_or_procedure zap/0", "zap").

:- begin_tests(load_checks).

reject(Name, Clauses, Errors, Msg) :-
    base(B),
    string_concat(B, Clauses, T),
    atom_concat(Name, '.pl', File),
    catch(( icp_load_domain_string(T, _, [file(File)]), Errors = none ),
          error(icp_domain_invalid(F, Errors), Ctx), true),
    Errors \== none,
    assertion(F == File),
    message_to_codes(error(icp_domain_invalid(F, Errors), Ctx), Msg).

message_to_codes(E, S) :-
    message_to_codes(E, [], Codes), string_codes(S, Codes).
message_to_codes(E, _, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

test(base_domain_is_accepted) :-
    base(B), icp_load_domain_string(B, D, [file('base.pl')]),
    assertion(D == 'base.pl').

test(at_least_twenty_cases) :-
    aggregate_all(count, bad(_, _, _, _), N), assertion(N >= 20).

test(rejected, [forall(bad(Name, Clauses, Part, TermPart))]) :-
    (   reject(Name, Clauses, _, Msg)
    ->  true
    ;   format(user_error, "~w was not rejected~n", [Name]), fail
    ),
    atom_concat(Name, '.pl', File),
    assertion(sub_string(Msg, _, _, _, File)),      % the file
    assertion(sub_string(Msg, _, _, _, Part)),      % the problem
    assertion(sub_string(Msg, _, _, _, TermPart)).  % the term

test(error_names_procedure_and_line) :-
    reject(undeclared_action, "\nproc(p, [a, foo]).", [load_error(F, Line, Where, P, T)], Msg),
    assertion(F == 'undeclared_action.pl'),
    assertion(Line =:= 11),
    assertion(Where == proc(p/0)),
    assertion(P == undeclared(action_or_procedure, foo/0)),
    assertion(T == foo),
    assertion(sub_string(Msg, _, _, _, "undeclared_action.pl:11: in proc(p/0)")).

test(all_errors_reported) :-
    reject(many, "proc(p, [foo, bar(1)]). poss(jump, true).", Errors, _),
    length(Errors, N), assertion(N =:= 3).

test(domains_do_not_clobber_each_other) :-
    icp_load_domain_string("prim_fluent(x). initial_val(x, 1).", D1, [file('one.pl')]),
    icp_load_domain_string("prim_fluent(x). initial_val(x, 2).", D2, [file('two.pl')]),
    icp_context(D1, [], C1), icp_context(D2, [], C2),
    icp_initial_state(C1, S1), icp_initial_state(C2, S2),
    icp_eval(C1, S1, x, V1), icp_eval(C2, S2, x, V2),
    assertion(V1-V2 == 1-2).

test(same_file_in_two_modules) :-
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atom_concat(Dir, '/../../domain/examples/elevator.pl', File),
    icp_load_domain(File, D1, [module(elevator_agent_a)]),
    icp_load_domain(File, D2, [module(elevator_agent_b)]),
    icp_run_sim(D1, control, [], result(done, _, E1)),
    icp_run_sim(D2, control, [], result(done, _, E2)),
    assertion(E1 == E2), assertion(D1 \== D2).

test(reload_replaces_domain) :-
    icp_load_domain_string("prim_fluent(x). initial_val(x, 1).", D, [file('re.pl')]),
    icp_load_domain_string("prim_fluent(y). initial_val(y, 5).", D, [file('re.pl')]),
    icp_context(D, [], C), icp_initial_state(C, S),
    icp_eval(C, S, y, V), assertion(V == 5),
    assertion(\+ icp_domain:dom_decl(D, fluent(_), x, 0)).

% run-time errors name their culprit
test(nonground_action_error, [throws(error(instantiation_error, context(icp_action, mv(_))))]) :-
    base(B), icp_load_domain_string(B, D, [file('rt1.pl')]),
    icp_context(D, [], C), icp_initial_state(C, S),
    icp_eval:eval_action(C, S, mv(_), _).

test(wrong_type_error, [throws(error(type_error(number, _), _))]) :-
    base(B), icp_load_domain_string(B, D, [file('rt2.pl')]),
    icp_context(D, [], C), icp_initial_state(C, S),
    icp_holds(C, pos > 1, S).

test(model_error, [throws(error(existence_error(low_level_model, spline(1)), _))]) :-
    icp_load_domain_string("cont_fluent(p). initial_ll(p, spline(1)). ll_value(other, _, 0).",
                           D, [file('rt3.pl')]),
    icp_context(D, [], C), icp_initial_state(C, S),
    icp_eval(C, S, p, _).

test(online_error_becomes_status) :-
    base(B), icp_load_domain_string(B, D, [file('rt4.pl')]),
    with_output_to(string(_),
                   icp_run_sim(D, [a, ?(pos > 1)], [], result(St, _, Ex))),
    assertion(Ex == [a]),
    assertion(St = error(error(type_error(number, _), _))).

test(cli_check_rejects_bad_file) :-
    tmp_file_stream(text, F, Out),
    format(Out, "prim_action(a).~nproc(p, [a, foo]).~n", []), close(Out),
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atom_concat(Dir, '/../icpgolog', Exe),
    process_create(path(swipl), [Exe, check, F], [stderr(pipe(E)), stdout(null), process(Pid)]),
    read_string(E, _, Err), close(E),
    process_wait(Pid, exit(Code)),
    delete_file(F),
    assertion(Code =:= 1),
    assertion(sub_string(Err, _, _, _, "undeclared action_or_procedure foo/0")),
    assertion(sub_string(Err, _, _, _, "no poss/2")).

:- end_tests(load_checks).
