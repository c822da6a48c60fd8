:- module(icp_check,
          [ icp_check_domain/3,         % +Dom, +File, -Errors
            icp_check_program/3,        % +Dom, +Program, -Errors
            icp_check_condition/3,      % +Dom, +Cond, -Errors
            load_errors//1              % +Errors
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(icp_syntax).
:- use_module(icp_domain).

/** <module> Load-time checks of a domain (docs/LANGUAGE.md section 8)

Every procedure body, definition, precondition and effect axiom is walked
with the grammar of icp_syntax: programs (docs/LANGUAGE.md section 3),
conditions and expressions (section 2). A term is rejected when it names an undeclared
fluent, action, procedure or definition, when a declared name is used with
the wrong arity, or when a construct is malformed (`if/1`, `prob/3` with a
probability outside [0,1], `pconc/1` without a list, ...), and when a
program would hang: `def`s that use themselves, procedures that call
themselves before any step (start_call/3), `while`/`star` loops whose body
can end without an action or a wait (silent_step/3). Every error is a
term

    load_error(File, Line, Where, Problem, Term)

where `Where` is e.g. `proc(try_pass/2)` or `poss(up/1)`, and is printed by
load_errors//1.

Atoms in expression position are constants unless declared as fluents or
definitions (`nil`, `pass_NORMAL`). A compound term in expression position
must be a fluent, a definition, a built-in function or a declared data
functor (`data_functor(opp/1)`).
*/

%!  icp_check_domain(+Dom, +File, -Errors) is det.

icp_check_domain(Dom, File, Errors) :-
    findall(E, domain_error_(Dom, File, E), Errors0),
    list_to_set(Errors0, Errors).

domain_error_(Dom, File, E) :-
    conflicting_decl(Dom, File, E).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, proc(H, B), File0, File, Line),
    (   \+ callable(H)
    ->  E = load_error(File, Line, proc(H), malformed(proc_head), H)
    ;   functor(H, N, A),
        duplicate_proc(Dom, N, A, Line, File, E0)
    ->  E = E0
    ;   functor(H, N, A),
        Ctx = c(Dom, File, Line, proc(N/A)),
        check_program(B, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, def(H, B), File0, File, Line),
    functor(H, N, A),
    Ctx = c(Dom, File, Line, def(N/A)),
    check_cond_or_expr(B, Ctx, E).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, poss(A, C), File0, File, Line),
    Ctx = c(Dom, File, Line, poss(A)),
    (   check_action_head(A, Ctx, E)
    ;   check_cond(C, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, causes_val(A, F, V, C), File0, File, Line),
    Ctx = c(Dom, File, Line, causes_val(A, F)),
    (   check_action_head(A, Ctx, E)
    ;   check_fluent_head(F, Ctx, E)
    ;   check_effect_value(F, V, Ctx, E)
    ;   check_cond(C, Ctx, E)
    ;   unbound_value(A-F-C, V, Vs),
        err(Ctx, unbound_value(Vs), V, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, senses(A, F), File0, File, Line),
    Ctx = c(Dom, File, Line, senses(A, F)),
    (   check_action_head(A, Ctx, E)
    ;   check_fluent_head(F, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, initial_val(F, V), File0, File, Line),
    Ctx = c(Dom, File, Line, initial_val(F)),
    (   check_fluent_head(F, Ctx, E)
    ;   check_expr(V, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, initial_ll(F, M), File0, File, Line),
    Ctx = c(Dom, File, Line, initial_ll(F)),
    (   check_fluent_head(F, Ctx, E)
    ;   nonvar(F), \+ dom_fluent_kind(Dom, F, cont),
        dom_fluent_kind(Dom, F, prim),
        E = load_error(File, Line, initial_ll(F), not_continuous(F), F)
    ;   compound(M), \+ is_list(M),
        check_model(M, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, ends_when(A, C), File0, File, Line),
    Ctx = c(Dom, File, Line, ends_when(A)),
    (   check_action_head(A, Ctx, E)
    ;   check_cond(C, Ctx, E)
    ).
domain_error_(Dom, File0, E) :-
    clause_of(Dom, actor(A, _), File0, File, Line),
    Ctx = c(Dom, File, Line, actor(A)),
    check_action_head(A, Ctx, E).
domain_error_(Dom, File, E) :-
    def_cycle(Dom, File, E).
domain_error_(Dom, File, E) :-
    proc_cycle(Dom, File, E).
domain_error_(Dom, File, E) :-
    dom_decl(Dom, action(prim), N, Ar),
    functor(T, N, Ar),
    \+ clause(Dom:poss(T, _), _),
    E = load_error(File, 0, prim_action(N/Ar), no_poss(N/Ar), T).

conflicting_decl(Dom, File, load_error(File, 0, declarations, conflict(N/A, K1, K2), N/A)) :-
    dom_decl(Dom, K1, N, A),
    dom_decl(Dom, K2, N, A),
    K1 @< K2,
    \+ ( K1 = data ; K2 = data ).

duplicate_proc(Dom, N, A, Line, File, load_error(File, Line, proc(N/A), duplicate(proc, N/A), N/A)) :-
    functor(H, N, A),
    findall(L, clause_of(Dom, proc(H, _), File, File, L), [First|_]),
    First \== Line.

%   Clauses of a hook that are facts (bodies cannot be checked statically;
%   declarations with a body are enumerated instead), with the file and
%   line they come from (File0 if the clause has no file: a domain
%   loaded from a string).
clause_of(Dom, Head, File0, File, Line) :-
    Head =.. [Name|Args],
    length(Args, Ar),
    functor(G, Name, Ar),
    predicate_property(Dom:G, number_of_clauses(_)),
    clause(Dom:Head, Body, Ref),
    (   Body == true
    ->  true
    ;   % a declaration with a body: check each solution
        catch(call(Dom:Body), _, fail)
    ),
    (   clause_property(Ref, line_count(Line)) -> true ; Line = 0 ),
    (   clause_property(Ref, file(F)) -> File = F ; File = File0 ).

%!  icp_check_program(+Dom, +Program, -Errors) is det.
icp_check_program(Dom, P, Errors) :-
    findall(E, check_program(P, c(Dom, program, 0, program), E), Errors).

%!  icp_check_condition(+Dom, +Cond, -Errors) is det.
icp_check_condition(Dom, C, Errors) :-
    findall(E, check_cond(C, c(Dom, condition, 0, condition), E), Errors).

err(c(_, File, Line, Where), Problem, Term, load_error(File, Line, Where, Problem, Term)).

%   check_program(+P, +Ctx, -Error) is nondet: enumerates errors.
check_program(P, _, _) :- var(P), !, fail.
check_program([], _, _) :- !, fail.
check_program([H|T], Ctx, E) :- !,
    (   is_list([H|T])
    ->  member(P, [H|T]), check_program(P, Ctx, E)
    ;   err(Ctx, malformed(sequence, not_a_list), [H|T], E)
    ).
check_program(P, Ctx, E) :-
    \+ callable(P), !,
    err(Ctx, malformed(program, not_callable), P, E).
check_program(P, Ctx, E) :-
    functor(P, N, A),
    (   construct(N, A)
    ->  check_construct(P, Ctx, E)
    ;   Ctx = c(Dom, _, _, _),
        (   dom_is_action(Dom, P)
        ->  P =.. [_|Args], member(X, Args), check_expr(X, Ctx, E)
        ;   dom_is_proc(Dom, P)
        ->  P =.. [_|Args], member(X, Args), check_argument(X, Ctx, E)
        ;   construct(N, _)
        ->  err(Ctx, malformed(N/A, wrong_arity), P, E)
        ;   other_arities(Dom, N, A, [action(_), proc], Decl)
        ->  err(Ctx, wrong_arity(N/A, Decl), P, E)
        ;   dom_kind(Dom, P, K)
        ->  err(Ctx, not_a_program(N/A, K), P, E)
        ;   err(Ctx, undeclared(action_or_procedure, N/A), P, E)
        )
    ).

other_arities(Dom, N, A, Kinds, Decl) :-
    findall(N/A2-K,
            ( member(K, Kinds), dom_decl(Dom, K, N, A2), A2 \== A ),
            Decl),
    Decl \== [].

check_construct(?(C), Ctx, E) :- !, check_cond(C, Ctx, E).
check_construct(if(C, P), Ctx, E) :- !, ( check_cond(C, Ctx, E) ; check_program(P, Ctx, E) ).
check_construct(if(C, P, Q), Ctx, E) :- !,
    ( check_cond(C, Ctx, E) ; check_program(P, Ctx, E) ; check_program(Q, Ctx, E) ).
check_construct(while(C, P), Ctx, E) :- !,
    (   check_cond(C, Ctx, E)
    ;   check_program(P, Ctx, E)
    ;   C \== false, silent_step(P, Ctx, []),
        err(Ctx, silent_loop(while/2), while(C, P), E)
    ).
check_construct(ndet(P, Q), Ctx, E) :- !, ( check_program(P, Ctx, E) ; check_program(Q, Ctx, E) ).
check_construct(pi(V, P), Ctx, E) :- !,
    (   \+ pi_var(V)
    ->  err(Ctx, malformed(pi, variable_expected), pi(V, P), E)
    ;   rename_atom_var(V, P, P1), check_program(P1, Ctx, E)
    ).
check_construct(pi(V, D, P), Ctx, E) :- !,
    (   \+ pi_var(V)
    ->  err(Ctx, malformed(pi, variable_expected), pi(V, D, P), E)
    ;   nonvar(D), \+ is_list(D)
    ->  err(Ctx, malformed(pi, domain_not_a_list), pi(V, D, P), E)
    ;   rename_atom_var(V, P, P1), check_program(P1, Ctx, E)
    ).
check_construct(star(P), Ctx, E) :- !,
    (   check_program(P, Ctx, E)
    ;   silent_step(P, Ctx, []),
        err(Ctx, silent_loop(star/1), star(P), E)
    ).
check_construct(waitFor(C), Ctx, E) :- !, check_cond(C, Ctx, E).
check_construct(withCtrl(C, P), Ctx, E) :- !, ( check_cond(C, Ctx, E) ; check_program(P, Ctx, E) ).
check_construct(abortIf(C, P), Ctx, E) :- !, ( check_cond(C, Ctx, E) ; check_program(P, Ctx, E) ).
check_construct(pconc(L), Ctx, E) :- !, check_program_list(pconc, L, Ctx, E).
check_construct(conc(L), Ctx, E) :- !, check_program_list(conc, L, Ctx, E).
check_construct(pconc(P, Q), Ctx, E) :- !, ( check_program(P, Ctx, E) ; check_program(Q, Ctx, E) ).
check_construct(conc(P, Q), Ctx, E) :- !, ( check_program(P, Ctx, E) ; check_program(Q, Ctx, E) ).
check_construct(prioritized_interrupts(L), Ctx, E) :- !,
    (   var(L) -> fail
    ;   \+ is_list(L)
    ->  err(Ctx, malformed(prioritized_interrupts, not_a_list), L, E)
    ;   member(I, L), check_interrupt(I, Ctx, E)
    ).
check_construct(prob(Pr, P, Q), Ctx, E) :- !,
    (   number(Pr), ( Pr < 0 ; Pr > 1 )
    ->  err(Ctx, malformed(prob, probability_out_of_range(Pr)), prob(Pr, P, Q), E)
    ;   not_numeric(Pr, Ctx)
    ->  err(Ctx, not_a_probability(Pr), prob(Pr, P, Q), E)
    ;   check_expr(Pr, Ctx, E)
    ;   check_program(P, Ctx, E)
    ;   check_program(Q, Ctx, E)
    ).
check_construct(search(P), Ctx, E) :- !, check_program(P, Ctx, E).
check_construct(print(_), _, _) :- !, fail.
check_construct(P, _, _) :- unhandled(check_construct/3, program, P).

check_program_list(Name, L, Ctx, E) :-
    (   var(L) -> fail
    ;   is_list(L) -> member(P, L), check_program(P, Ctx, E)
    ;   err(Ctx, malformed(Name, not_a_list), L, E)
    ).

check_interrupt(I, Ctx, E) :-
    (   var(I) -> fail
    ;   I = interrupt(C, P)
    ->  ( check_cond(C, Ctx, E) ; check_program(P, Ctx, E) )
    ;   I = interrupt(V, C, P)
    ->  (   \+ pi_var(V)
        ->  err(Ctx, malformed(interrupt, variable_expected), I, E)
        ;   rename_atom_var(V, C-P, C1-P1),
            ( check_cond(C1, Ctx, E) ; check_program(P1, Ctx, E) )
        )
    ;   err(Ctx, malformed(prioritized_interrupts, not_an_interrupt), I, E)
    ).

pi_var(V) :- var(V), !.
pi_var(V) :- atom(V).

rename_atom_var(V, T, T) :- var(V), !.
rename_atom_var(V, T0, T) :- icp_subst(V, _, T0, T).

%   The argument of a procedure call: an expression, or a program.
check_argument(X, Ctx, E) :-
    findall(E0, check_expr(X, Ctx, E0), Es),
    Es \== [],
    (   \+ check_program(X, Ctx, _)
    ->  fail
    ;   member(E, Es)
    ).

check_action_head(A, _, _) :- var(A), !, fail.
check_action_head(A, Ctx, E) :-
    Ctx = c(Dom, _, _, _),
    (   dom_is_action(Dom, A)
    ->  fail
    ;   callable(A), functor(A, N, Ar),
        other_arities(Dom, N, Ar, [action(_)], Decl)
    ->  err(Ctx, wrong_arity(N/Ar, Decl), A, E)
    ;   callable(A)
    ->  functor(A, N, Ar), err(Ctx, undeclared(action, N/Ar), A, E)
    ;   err(Ctx, malformed(action, not_callable), A, E)
    ).

check_fluent_head(F, _, _) :- var(F), !, fail.
check_fluent_head(F, Ctx, E) :-
    Ctx = c(Dom, _, _, _),
    (   dom_fluent_kind(Dom, F, _)
    ->  fail
    ;   callable(F), functor(F, N, Ar),
        other_arities(Dom, N, Ar, [fluent(_)], Decl)
    ->  err(Ctx, wrong_arity(N/Ar, Decl), F, E)
    ;   callable(F)
    ->  functor(F, N, Ar), err(Ctx, undeclared(fluent, N/Ar), F, E)
    ;   err(Ctx, malformed(fluent, not_callable), F, E)
    ).

check_effect_value(F, V, Ctx, E) :-
    Ctx = c(Dom, _, _, _),
    (   nonvar(F), dom_fluent_kind(Dom, F, cont),
        compound(V), \+ is_list(V)
    ->  check_model(V, Ctx, E)
    ;   check_expr(V, Ctx, E)
    ).

check_model(M, Ctx, E) :-
    Ctx = c(Dom, _, _, _),
    functor(M, N, A),
    (   model_functor(N, A)
    ->  M =.. [_|Args], member(X, Args), check_expr(X, Ctx, E)
    ;   predicate_property(Dom:ll_value(_, _, _), number_of_clauses(C)), C > 0
    ->  M =.. [_|Args], member(X, Args), check_expr(X, Ctx, E)
    ;   err(Ctx, unknown_model(N/A), M, E)
    ).

check_cond_or_expr(B, Ctx, E) :-
    (   is_condition(B)
    ->  check_cond(B, Ctx, E)
    ;   check_expr(B, Ctx, E)
    ).

%   check_cond(+C, +Ctx, -E) is nondet.
check_cond(C, _, _) :- var(C), !, fail.
check_cond(C, Ctx, E) :- is_list(C), !, member(X, C), check_cond(X, Ctx, E).
check_cond(C, Ctx, E) :-
    \+ callable(C), !,
    err(Ctx, malformed(condition, not_callable), C, E).
check_cond(C, Ctx, E) :-
    functor(C, N, A),
    (   cond_operator(N, A)
    ->  check_cond_op(C, Ctx, E)
    ;   Ctx = c(Dom, _, _, _),
        (   dom_fluent_kind(Dom, C, _)
        ->  C =.. [_|Args], member(X, Args), check_expr(X, Ctx, E)
        ;   dom_is_def(Dom, C)
        ->  C =.. [_|Args], member(X, Args), check_expr(X, Ctx, E)
        ;   cond_operator(N, _)
        ->  err(Ctx, malformed(N/A, wrong_arity), C, E)
        ;   other_arities(Dom, N, A, [fluent(_), def], Decl)
        ->  err(Ctx, wrong_arity(N/A, Decl), C, E)
        ;   dom_kind(Dom, C, K)
        ->  err(Ctx, not_a_condition(N/A, K), C, E)
        ;   err(Ctx, undeclared(fluent_or_condition, N/A), C, E)
        )
    ).

check_cond_op(true, _, _) :- !, fail.
check_cond_op(false, _, _) :- !, fail.
check_cond_op(and(L), Ctx, E) :- !, check_cond_list(and, L, Ctx, E).
check_cond_op(or(L), Ctx, E) :- !, check_cond_list(or, L, Ctx, E).
check_cond_op(and(A, B), Ctx, E) :- !, ( check_cond(A, Ctx, E) ; check_cond(B, Ctx, E) ).
check_cond_op(or(A, B), Ctx, E) :- !, ( check_cond(A, Ctx, E) ; check_cond(B, Ctx, E) ).
check_cond_op(neg(A), Ctx, E) :- !, check_cond(A, Ctx, E).
check_cond_op(not(A), Ctx, E) :- !, check_cond(A, Ctx, E).
check_cond_op(some(V, C), Ctx, E) :- !, check_quant(some(V, C), V, C, Ctx, E).
check_cond_op(all(V, C), Ctx, E) :- !, check_quant(all(V, C), V, C, Ctx, E).
check_cond_op(some(V, D, C), Ctx, E) :- !, check_quant_d(some(V, D, C), V, D, C, Ctx, E).
check_cond_op(all(V, D, C), Ctx, E) :- !, check_quant_d(all(V, D, C), V, D, C, Ctx, E).
check_cond_op(prolog(G), Ctx, E) :- !,
    Ctx = c(Dom, _, _, _),
    (   var(G) -> fail
    ;   \+ callable(G) -> err(Ctx, malformed(prolog, not_callable), G, E)
    ;   prolog_goal_undefined(Dom, G, U) -> err(Ctx, undefined_prolog(U), G, E)
    ).
check_cond_op(C, Ctx, E) :-
    comparison(C, Op, L, R), !,
    (   check_expr(L, Ctx, E)
    ;   check_expr(R, Ctx, E)
    ;   memberchk(Op, [<, =<, >, >=]),
        member(X, [L, R]),
        numeric_operand_error(X, Ctx, E)
    ).
check_cond_op(C, _, _) :- unhandled(check_cond_op/3, condition, C).

%   Variables of the value V of an effect that nothing binds: at run time
%   the fluent would get a fresh variable as its value.
unbound_value(Bound, V, Vs) :-
    term_variables(V, VV),
    term_variables(Bound, BV),
    free_vars(VV, BV, Vs),
    Vs \== [].

free_vars([], _, []).
free_vars([X|Xs], BV, Fs) :-
    (   member(Y, BV), X == Y -> Fs = Fs1 ; Fs = [X|Fs1] ),
    free_vars(Xs, BV, Fs1).

%   A probability that cannot evaluate to a number: a string, a list, an
%   atom that is not a fluent or a definition.
not_numeric(Pr, Ctx) :-
    (   string(Pr) -> true
    ;   is_list(Pr) -> true
    ;   atom(Pr), Ctx = c(Dom, _, _, _),
        \+ dom_fluent_kind(Dom, Pr, _), \+ dom_is_def(Dom, Pr)
    ).

%   An atom where a number is needed must be a fluent, a definition or now.
numeric_operand_error(X, Ctx, E) :-
    atom(X), X \== now,
    Ctx = c(Dom, _, _, _),
    \+ dom_fluent_kind(Dom, X, _),
    \+ dom_is_def(Dom, X),
    err(Ctx, not_a_number(X), X, E).

check_cond_list(Name, L, Ctx, E) :-
    (   is_list(L) -> member(X, L), check_cond(X, Ctx, E)
    ;   err(Ctx, malformed(Name, not_a_list), L, E)
    ).

check_quant(T, V, C, Ctx, E) :-
    (   \+ pi_var(V) -> err(Ctx, malformed(quantifier, variable_expected), T, E)
    ;   rename_atom_var(V, C, C1), check_cond(C1, Ctx, E)
    ).
check_quant_d(T, V, D, C, Ctx, E) :-
    (   \+ pi_var(V) -> err(Ctx, malformed(quantifier, variable_expected), T, E)
    ;   nonvar(D), \+ is_list(D) -> err(Ctx, malformed(quantifier, domain_not_a_list), T, E)
    ;   rename_atom_var(V, C, C1), check_cond(C1, Ctx, E)
    ).

prolog_goal_undefined(Dom, G, U) :-
    control_subgoal(G, S),
    callable(S),
    \+ control(S),
    \+ predicate_defined(Dom, S),
    functor(S, N, A),
    U = N/A, !.

control_subgoal(G, G) :- var(G), !, fail.
control_subgoal((A, B), S) :- !, ( control_subgoal(A, S) ; control_subgoal(B, S) ).
control_subgoal((A ; B), S) :- !, ( control_subgoal(A, S) ; control_subgoal(B, S) ).
control_subgoal((A -> B), S) :- !, ( control_subgoal(A, S) ; control_subgoal(B, S) ).
control_subgoal(\+ A, S) :- !, control_subgoal(A, S).
control_subgoal(G, G).

control(G) :- var(G).
control((_, _)). control((_ ; _)). control((_ -> _)). control(\+ _).
control(_:_).

predicate_defined(Dom, G) :-
    (   predicate_property(Dom:G, defined)
    ->  true
    ;   predicate_property(Dom:G, autoload(_))
    ->  true
    ;   functor(G, N, A), '$in_library'(N, A, _)
    ).

%   check_expr(+E, +Ctx, -Err) is nondet.
check_expr(E, _, _) :- var(E), !, fail.
check_expr(E, _, _) :- number(E), !, fail.
check_expr(E, _, _) :- string(E), !, fail.
check_expr(E, _, _) :- atom(E), !, fail.
check_expr(E, Ctx, Err) :- is_list(E), !, member(X, E), check_expr(X, Ctx, Err).
check_expr(E, Ctx, Err) :-
    compound(E),
    functor(E, N, A),
    Ctx = c(Dom, _, _, _),
    (   dom_fluent_kind(Dom, E, _)
    ->  E =.. [_|Args], member(X, Args), check_expr(X, Ctx, Err)
    ;   dom_is_def(Dom, E)
    ->  E =.. [_|Args], member(X, Args), check_expr(X, Ctx, Err)
    ;   dom_is_data(Dom, E)
    ->  E =.. [_|Args], member(X, Args), check_expr(X, Ctx, Err)
    ;   E = pproj(C, P)
    ->  ( check_cond(C, Ctx, Err) ; check_program(P, Ctx, Err) )
    ;   E = velocity(F)
    ->  (   callable(F), dom_fluent_kind(Dom, F, cont)
        ->  F =.. [_|Args], member(X, Args), check_expr(X, Ctx, Err)
        ;   var(F) -> fail
        ;   err(Ctx, not_continuous(F), E, Err)
        )
    ;   expr_function(N, A)
    ->  E =.. [_|Args],
        member(X, Args),
        (   check_expr(X, Ctx, Err)
        ;   numeric_operand_error(X, Ctx, Err)
        )
    ;   other_arities(Dom, N, A, [fluent(_), def, data], Decl)
    ->  err(Ctx, wrong_arity(N/A, Decl), E, Err)
    ;   err(Ctx, undeclared(fluent_or_function, N/A), E, Err)
    ).

% ---------------------------------------------------------------------------
% Programs that would hang: recursion without a step, loops without one.

%   silent_step(+P, +Ctx, +Seen) is semidet: P can end after one or more
%   tests or prints and no action, wait (other than waitFor(true)) or prob
%   choice. A loop over such a body repeats forever without time passing
%   (`while(true, ?(true))`). Seen: the procedures being expanded.
silent_step(P, _, _) :- var(P), !, fail.
silent_step([], _, _) :- !, fail.
silent_step([H|T], Ctx, Seen) :- !,
    (   silent_step(H, Ctx, Seen), silent_or_empty(T, Ctx, Seen)
    ->  true
    ;   nullable(H, Ctx, Seen), silent_step(T, Ctx, Seen)
    ).
silent_step(?(C), _, _) :- !, C \== false.
silent_step(waitFor(C), _, _) :- !, C == true.
silent_step(print(_), _, _) :- !.
silent_step(if(_, A, B), Ctx, Seen) :- !,
    ( silent_step(A, Ctx, Seen) -> true ; silent_step(B, Ctx, Seen) ).
silent_step(if(_, A), Ctx, Seen) :- !, silent_step(A, Ctx, Seen).
silent_step(while(C, P), Ctx, Seen) :- !, C \== false, silent_step(P, Ctx, Seen).
silent_step(ndet(A, B), Ctx, Seen) :- !,
    ( silent_step(A, Ctx, Seen) -> true ; silent_step(B, Ctx, Seen) ).
silent_step(pi(_, P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(pi(_, _, P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(star(P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(withCtrl(_, P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(abortIf(_, P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(search(P), Ctx, Seen) :- !, silent_step(P, Ctx, Seen).
silent_step(P, Ctx, Seen) :-
    proc_fact_body(P, Ctx, Seen, Body, Seen1), !,
    silent_step(Body, Ctx, Seen1).
silent_step(_, _, _) :- fail.        % actions, prob, conc, interrupts: steps or too complex

silent_or_empty(P, Ctx, Seen) :-
    ( nullable(P, Ctx, Seen) -> true ; silent_step(P, Ctx, Seen) ).

%   nullable(+P, +Ctx, +Seen): P can be final without any step.
nullable(P, _, _) :- var(P), !, fail.
nullable([], _, _) :- !.
nullable([H|T], Ctx, Seen) :- !, nullable(H, Ctx, Seen), nullable(T, Ctx, Seen).
nullable(if(_, A, B), Ctx, Seen) :- !, ( nullable(A, Ctx, Seen) -> true ; nullable(B, Ctx, Seen) ).
nullable(if(_, _), _, _) :- !.
nullable(while(_, _), _, _) :- !.
nullable(star(_), _, _) :- !.
nullable(ndet(A, B), Ctx, Seen) :- !, ( nullable(A, Ctx, Seen) -> true ; nullable(B, Ctx, Seen) ).
nullable(pi(_, P), Ctx, Seen) :- !, nullable(P, Ctx, Seen).
nullable(pi(_, _, P), Ctx, Seen) :- !, nullable(P, Ctx, Seen).
nullable(withCtrl(_, P), Ctx, Seen) :- !, nullable(P, Ctx, Seen).
nullable(abortIf(_, _), _, _) :- !.
nullable(search(P), Ctx, Seen) :- !, nullable(P, Ctx, Seen).
nullable(conc(A, B), Ctx, Seen) :- !, nullable(A, Ctx, Seen), nullable(B, Ctx, Seen).
nullable(pconc(A, B), Ctx, Seen) :- !, nullable(A, Ctx, Seen), nullable(B, Ctx, Seen).
nullable(conc(L), Ctx, Seen) :- !, is_list(L), forall(member(P, L), nullable(P, Ctx, Seen)).
nullable(pconc(L), Ctx, Seen) :- !, is_list(L), forall(member(P, L), nullable(P, Ctx, Seen)).
nullable(prioritized_interrupts(_), _, _) :- !.
nullable(P, Ctx, Seen) :-
    proc_fact_body(P, Ctx, Seen, Body, Seen1), !,
    nullable(Body, Ctx, Seen1).

%   The body of a procedure call given by a fact clause, not already being
%   expanded (a clause with a Prolog body is not followed).
proc_fact_body(P, c(Dom, _, _, _), Seen, Body, [N/A|Seen]) :-
    callable(P),
    dom_is_proc(Dom, P),
    functor(P, N, A),
    \+ memberchk(N/A, Seen),
    functor(H, N, A),
    clause(Dom:proc(H, Body0), true),
    H = P, !,
    Body = Body0.

%   start_call(+P, +Dom, -PI): procedure PI can be called by P before P
%   takes any step.
start_call(P, _, _) :- var(P), !, fail.
start_call([], _, _) :- !, fail.
start_call([H|T], Dom, PI) :- !,
    (   start_call(H, Dom, PI)
    ;   nullable(H, c(Dom, x, 0, x), []), start_call(T, Dom, PI)
    ).
start_call(P, Dom, PI) :-
    callable(P), functor(P, N, A),
    (   construct(N, A)
    ->  construct_start_call(P, Dom, PI)
    ;   dom_is_proc(Dom, P)
    ->  PI = N/A
    ).

construct_start_call(if(_, A, B), Dom, PI) :- ( start_call(A, Dom, PI) ; start_call(B, Dom, PI) ).
construct_start_call(if(_, A), Dom, PI) :- start_call(A, Dom, PI).
construct_start_call(while(_, P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(ndet(A, B), Dom, PI) :- ( start_call(A, Dom, PI) ; start_call(B, Dom, PI) ).
construct_start_call(conc(A, B), Dom, PI) :- ( start_call(A, Dom, PI) ; start_call(B, Dom, PI) ).
construct_start_call(pconc(A, B), Dom, PI) :- ( start_call(A, Dom, PI) ; start_call(B, Dom, PI) ).
construct_start_call(conc(L), Dom, PI) :- is_list(L), member(P, L), start_call(P, Dom, PI).
construct_start_call(pconc(L), Dom, PI) :- is_list(L), member(P, L), start_call(P, Dom, PI).
construct_start_call(pi(_, P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(pi(_, _, P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(star(P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(withCtrl(_, P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(abortIf(_, P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(search(P), Dom, PI) :- start_call(P, Dom, PI).
construct_start_call(prioritized_interrupts(L), Dom, PI) :-
    is_list(L), member(I, L), nonvar(I),
    ( I = interrupt(_, P) ; I = interrupt(_, _, P) ),
    start_call(P, Dom, PI).

%   Edges of the graph "Proc calls Proc2 before any step" from the fact
%   clauses of proc/2.
proc_edge(Dom, N/A, PI) :-
    functor(H, N, A),
    clause(Dom:proc(H, B), true),
    start_call(B, Dom, PI).

%   Edges "Def uses Def2": every def term inside the body.
def_edge(Dom, N/A, PI) :-
    functor(H, N, A),
    clause(Dom:def(H, B), true),
    def_subterm(B, T), callable(T),
    dom_is_def(Dom, T),
    functor(T, N2, A2), PI = N2/A2.

%   Subterms outside prolog/1 escapes (whose goals are Prolog, not defs).
def_subterm(B, _) :- var(B), !, fail.
def_subterm(prolog(_), _) :- !, fail.
def_subterm(B, B).
def_subterm(B, T) :- compound(B), arg(_, B, X), def_subterm(X, T).

proc_cycle(Dom, File, E) :-
    graph_cycle(Dom, proc, proc_edge, Cycle, Line, File),
    Cycle = [PI|_],
    cycle_text(Cycle, Text),
    E = load_error(File, Line, proc(PI), recursion_before_step(Text), PI).

def_cycle(Dom, File, E) :-
    graph_cycle(Dom, def, def_edge, Cycle, Line, File),
    Cycle = [PI|_],
    cycle_text(Cycle, Text),
    E = load_error(File, Line, def(PI), cyclic_def(Text), PI).

%   A cycle through a node of kind K, reported once: from its least node.
graph_cycle(Dom, K, Edge, [N/A|Path], Line, File) :-
    dom_decl(Dom, K, N, A),
    once(reach(Dom, Edge, N/A, N/A, [N/A], Path)),
    \+ ( member(Q, Path), Q @< N/A ),
    functor(H, N, A),
    Head =.. [K, H, _],
    (   clause(Dom:Head, true, Ref), clause_property(Ref, line_count(Line)) -> true
    ;   Line = 0
    ),
    (   nonvar(Ref), clause_property(Ref, file(F)) -> File = F ; true ).

reach(Dom, Edge, Start, From, Seen, Path) :-
    call(Edge, Dom, From, Next),
    (   Next == Start
    ->  Path = [Start]
    ;   \+ memberchk(Next, Seen),
        reach(Dom, Edge, Start, Next, [Next|Seen], Rest),
        Path = [Next|Rest]
    ).

cycle_text(Cycle, Text) :-
    maplist([PI, S]>>format(string(S), "~q", [PI]), Cycle, Ss),
    atomic_list_concat(Ss, ' -> ', Text).

%!  load_errors(+Errors)// is det.
load_errors([]) --> [].
load_errors([E|Es]) --> [nl], load_error(E), load_errors(Es).

load_error(load_error(File, Line, syntax, syntax_error(Msg), _)) --> !,
    [ '  ~w:~w: syntax error: ~w'-[File, Line, Msg] ].
load_error(load_error(File, Line, Where, Problem, Term)) -->
    [ '  ~w:~w: in ~p: '-[File, Line, Where] ],
    problem(Problem),
    [ ' in term ~q'-[Term] ].

problem(undeclared(What, N/A)) --> [ 'undeclared ~w ~q'-[What, N/A] ].
problem(wrong_arity(N/A, Decl)) -->
    { findall(D, member(D-_, Decl), Ds) },
    [ 'wrong arity: ~q used, declared as ~q'-[N/A, Ds] ].
problem(malformed(C, Why)) --> [ 'malformed construct ~q (~w)'-[C, Why] ].
problem(not_a_program(N/A, K)) --> [ '~q is a ~w, not an action or procedure'-[N/A, K] ].
problem(not_a_condition(N/A, K)) --> [ '~q is a ~w, not a fluent or condition'-[N/A, K] ].
problem(no_poss(N/A)) --> [ 'primitive action ~q has no poss/2 precondition'-[N/A] ].
problem(conflict(N/A, K1, K2)) --> [ '~q declared both as ~w and as ~w'-[N/A, K1, K2] ].
problem(duplicate(proc, N/A)) --> [ 'procedure ~q defined more than once'-[N/A] ].
problem(undefined_prolog(N/A)) --> [ 'undefined Prolog predicate ~q in prolog/1 escape'-[N/A] ].
problem(not_continuous(F)) --> [ '~q is not a cont_fluent'-[F] ].
problem(not_a_number(X)) --> [ 'undeclared fluent ~q (an atom used where a number is needed)'-[X] ].
problem(unknown_model(N/A)) --> [ 'unknown low-level model ~q (no ll_value/3 in the domain)'-[N/A] ].
problem(syntax_error(Msg)) --> [ 'syntax error: ~w'-[Msg] ].
problem(directive_not_allowed(D)) -->
    { findall(N/A, ( dom_directive(T), functor(T, N, A) ), Ok) },
    [ 'directive ~q refused: a domain may only use ~q and include/1'-[D, Ok] ].
problem(include_not_found(F)) --> [ 'included file ~q not found'-[F] ].
problem(expansion_hook(PI)) --> [ '~q clauses refused in a domain (they run while it is loaded)'-[PI] ].
problem(clause_for_other_module(PI)) --> [ 'clause for ~q refused: a domain defines predicates of its own module only'-[PI] ].
problem(unbound_value(Vs)) --> [ 'the value has unbound variables ~q (not bound by the action, the fluent or the condition)'-[Vs] ].
problem(not_a_probability(Pr)) --> [ 'probability ~q is not a number, a fluent or a definition'-[Pr] ].
problem(cyclic_def(Cycle)) --> [ 'definitions call themselves: ~w'-[Cycle] ], { true }.
problem(recursion_before_step(Cycle)) -->
    [ 'procedure calls itself before any action or test: ~w (it would never step)'-[Cycle] ].
problem(silent_loop(L)) -->
    [ 'the body of ~w can end without an action or a wait: the loop would repeat forever without time passing'-[L] ].
problem(clash(What, Earlier)) -->
    clash_text(What),
    [ ' (~w); a file loaded after the domain may add new names, effects on new fluents and new models, and override procedures (proc/2)'-[Earlier] ].
problem(P) --> [ '~q'-[P] ].

clash_text(declared(Kind, N/A)) -->
    { kind_text(Kind, K) }, [ '~q is already declared as a ~w'-[N/A, K] ].
clash_text(predicate(N/A)) --> [ 'Prolog predicate ~q is already defined'-[N/A] ].
clash_text(causes_val(A, F)) --> [ 'an effect of the domain''s action ~q on its fluent ~q'-[A, F] ].
clash_text(model(M)) --> [ 'low-level model ~q is already defined'-[M] ].
clash_text(W) --> { W =.. [P, PI] }, [ '~w of ~q, which the domain declares'-[P, PI] ].

kind_text(fluent(prim), fluent).
kind_text(fluent(cont), 'continuous fluent').
kind_text(action(prim), 'primitive action').
kind_text(action(exog), 'exogenous action').
kind_text(proc, procedure).
kind_text(def, definition).
kind_text(K, K).
