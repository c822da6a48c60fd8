% Programs that must not hang silently (docs/LANGUAGE.md section 8): the
% load-time checks of recursion and loops without a step, the directive
% whitelist, load-time value checks, and the run-time budgets.
:- use_module('../prolog/icpgolog').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

base("prim_action(a). poss(a, true).
prim_fluent(n). initial_val(n, 0).
cont_fluent(pos). initial_ll(pos, constant([0, 0])).
").

%   The errors of a domain made of base/1 and Text, as File:Line: Message.
rejected(Name, Text, Lines) :-
    base(B), string_concat(B, Text, T),
    catch(( icp_load_domain_string(T, _, [file(Name)]), Errors = [] ),
          error(icp_domain_invalid(_, Errors), _), true),
    once(maplist(error_line, Errors, Lines)).

error_line(E, Line) :-
    phrase(icp_check:load_errors([E]), [nl|L]),
    message_line(L, Line).
message_line(L, S) :-
    with_output_to(string(S0), print_message_lines(current_output, '', L)),
    split_string(S0, "", " \n", [S]).

repo_file(Rel, Abs) :-
    source_file(icpgolog:icp_initial_state(_, _), Src),
    file_directory_name(Src, Dir),
    atomic_list_concat([Dir, '/../../', Rel], Abs).

:- begin_tests(hang_checks).

test(cyclic_defs) :-
    rejected('c.pl', "def(d1, d2 > 0).\ndef(d2, d1 + 1).\n", L),
    assertion(L == ["c.pl:4: in def(d1/0): definitions call themselves: d1/0 -> d2/0 -> d1/0 in term d1/0"]).

test(direct_recursion_before_a_step) :-
    rejected('r.pl', "proc(self, self).\n", L),
    assertion(L == ["r.pl:4: in proc(self/0): procedure calls itself before any action or test: self/0 -> self/0 (it would never step) in term self/0"]).

test(indirect_recursion_before_a_step) :-
    rejected('r2.pl', "proc(p, [q, a]).\nproc(q, if(n > 0, a, [[], p])).\n", L),
    assertion(L == ["r2.pl:4: in proc(p/0): procedure calls itself before any action or test: p/0 -> q/0 -> p/0 (it would never step) in term p/0"]).

test(recursion_after_an_action_or_test_is_fine) :-
    rejected('ok.pl', "proc(p, [a, p]).\nproc(q, [?(n = 0), q]).\nproc(w, while(n < 3, [?(true), a])).\nproc(v, while(true, waitFor(n > 0))).\n", L),
    assertion(L == []).

test(loop_without_a_step_that_acts) :-
    rejected('l.pl', "proc(busy, while(true, ?(true))).\nproc(busy2, star([print(x), if(n > 0, a)])).\n", L),
    assertion(L == ["l.pl:4: in proc(busy/0): the body of while/2 can end without an action or a wait: the loop would repeat forever without time passing in term while(true,?(true))",
                    "l.pl:5: in proc(busy2/0): the body of star/1 can end without an action or a wait: the loop would repeat forever without time passing in term star([print(x),if(n>0,a)])"]).

test(shipped_domains_check_clean) :-
    forall(member(F, ['domain/soccer/soccer.pl', 'domain/examples/elevator.pl',
                      'domain/examples/pass_race.pl']),
           ( repo_file(F, Abs), icp_load_domain(Abs, _) )).

:- end_tests(hang_checks).

:- begin_tests(directive_whitelist).

test(halt_and_shell_refused_before_loading) :-
    tmp_file(marker, M),
    format(string(T), ":- halt(0).\n:- shell('touch ~w').\n:- use_module(library(lists)).\n:- dynamic(seen/1).\n", [M]),
    rejected('d.pl', T, L),
    assertion(\+ exists_file(M)),
    format(string(Shell), "d.pl:5: in directive: directive shell('touch ~w') refused: a domain may only use [use_module/1,use_module/2,ensure_loaded/1,op/3,(discontiguous)/1,(dynamic)/1,(table)/1] and include/1 in term :-shell('touch ~w')", [M, M]),
    assertion(L == ["d.pl:4: in directive: directive halt(0) refused: a domain may only use [use_module/1,use_module/2,ensure_loaded/1,op/3,(discontiguous)/1,(dynamic)/1,(table)/1] and include/1 in term :-halt(0)",
                    Shell]).

test(expansion_hooks_and_foreign_clauses_refused) :-
    rejected('e.pl', "term_expansion(x, y).\nuser:portray(x).\n", L),
    assertion(L == ["e.pl:4: in clause: term_expansion/2 clauses refused in a domain (they run while it is loaded) in term term_expansion(x,y)",
                    "e.pl:5: in clause: clause for user:portray/1 refused: a domain defines predicates of its own module only in term user:portray(x)"]).

test(included_file_is_checked_too) :-
    tmp_file_stream(text, Inc, S), format(S, "prim_action(b). poss(b, true).~n:- halt.~n", []), close(S),
    format(string(T), ":- include('~w').\nproc(p, b).\n", [Inc]),
    rejected('i.pl', T, L),
    format(string(Want), "~w:2: in directive: directive halt refused: a domain may only use [use_module/1,use_module/2,ensure_loaded/1,op/3,(discontiguous)/1,(dynamic)/1,(table)/1] and include/1 in term :-halt", [Inc]),
    assertion(L == [Want]),
    tmp_file_stream(text, Inc2, S2), format(S2, "prim_action(b). poss(b, true).~n", []), close(S2),
    format(string(T2), ":- include('~w').\nproc(p, b).\n", [Inc2]),
    rejected('i2.pl', T2, L2),
    delete_file(Inc), delete_file(Inc2),
    assertion(L2 == []).

:- end_tests(directive_whitelist).

:- begin_tests(load_time_values).

test(unbound_variable_in_effect_value) :-
    rejected('u.pl', "causes_val(a, n, _, true).\n", L),
    L = [Line],
    assertion(sub_string(Line, 0, _, _, "u.pl:4: in causes_val(a,n): the value has unbound variables [")).

test(variable_bound_by_the_condition_is_fine) :-
    rejected('u2.pl', "prim_action(set(_)). poss(set(_), true).\ncauses_val(set(X), n, X, true).\ncauses_val(a, n, V, V = 3).\n", L),
    assertion(L == []).

test(unknown_model_in_initial_ll) :-
    rejected('m.pl', "cont_fluent(q). initial_ll(q, spline(1, 2)).\n", L),
    assertion(L == ["m.pl:4: in initial_ll(q): unknown low-level model spline/2 (no ll_value/3 in the domain) in term spline(1,2)"]).

test(non_numeric_probability) :-
    rejected('p.pl', "proc(p, prob(abc, a, a)).\nproc(q, prob(\"x\", a, a)).\nproc(r, prob(n, a, a)).\n", L),
    assertion(L == ["p.pl:4: in proc(p/0): probability abc is not a number, a fluent or a definition in term prob(abc,a,a)",
                    "p.pl:5: in proc(q/0): probability \"x\" is not a number, a fluent or a definition in term prob(\"x\",a,a)"]).

:- end_tests(load_time_values).

:- begin_tests(budgets).

unchecked(Text, D) :-
    base(B), string_concat(B, Text, T),
    icp_load_domain_string(T, D, [file('b.pl'), check(false)]).

test(online_test_loop_ends_with_budget_error) :-
    unchecked("proc(loop, [?(n = 0), loop]).\n", D),
    with_output_to(string(_),
        icp_run_sim(D, loop, [max_silent(1000)], result(St, _, Ex))),
    assertion(Ex == []),
    assertion(St = error(error(icp_budget(silent_steps, 1000, loop/0), _))).

test(projected_recursion_ends_with_budget_error,
     [throws(error(icp_budget(silent_steps, 5000, self/0), _))]) :-
    unchecked("proc(self, self).\n", D),
    icp_context(D, [max_silent(5000)], C), icp_initial_state(C, S),
    icp_pproj(C, S, true, [a, self], _).

test(left_recursion_ends_with_budget_error_not_out_of_memory,
     [throws(error(icp_budget(silent_steps, 300000, rec/0), _))]) :-
    unchecked("proc(rec, [rec, a]).\n", D),
    icp_context(D, [], C), icp_initial_state(C, S),
    icp_pproj(C, S, true, rec, _).

test(actions_reset_the_budget) :-
    unchecked("causes_val(a, n, n + 1, true).\nproc(count, while(n < 50, [?(true), a])).\n", D),
    icp_run_sim(D, count, [max_silent(10)], result(St, _, Ex)),
    assertion(St == done), length(Ex, 50).

test(waiting_online_resets_the_budget) :-
    unchecked("exog_action(bump). causes_val(bump, n, 1, true).\nproc(w, [waitFor(n > 0), a]).\n", D),
    icp_run_sim(D, w, [max_silent(3), script([at(20, exog(bump))])], result(St, S, Ex)),
    assertion(St == done), assertion(Ex == [a]),
    icp_context(D, [], C), icp_eval(C, S, now, T), assertion(T =:= 20).

test(projection_memory_budget,
     [throws(error(icp_budget(memory, 30, forks/0), _))]) :-
    unchecked("causes_val(a, n, n + 1, true).\nproc(forks, while(true, [a, prob(0.5, a, a)])).\n", D),
    icp_context(D, [proj_memory(30), prune(0.0), max_steps(40)], C),
    icp_initial_state(C, S),
    icp_pproj(C, S, true, forks, _).

:- end_tests(budgets).
