:- module(icp_eval,
          [ holds/3,            % +Ctx, +Cond, +State
            eval_value/4,       % +Ctx, +State, +Expr, -Value
            eval_model/4,       % +Ctx, +State, +ModelTerm, -Model
            eval_action/4,      % +Ctx, +State, +Action, -GroundAction
            effects/4,          % +Ctx, +Action, +State, -Effects
            effect_of_clause/7, % +Ctx, +Fluent, +F0, +V0, +Cond, +State, -Raw
            expand_def/3,       % +Ctx, +Term, -Body
            compare_values/4,   % +Op, +Left, +Right, +Cond
            apply_function/4,   % +Name, +Args, +Expr, -Value
            escape_call/3,      % +Ctx, +State, :Goal
            install_escapes/1   % +Dom
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(icp_syntax).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_models).
:- use_module(icp_state).

/** <module> Conditions and expressions (docs/LANGUAGE.md section 2)

holds/3 decides a condition in a state, eval_value/4 evaluates an
expression. Both read fluents through icp_state (progression or
regression alike) at the state's clock `now`.

The expression `pproj(C, P)` is evaluated by the projection layer above
this one: the context carries it as a closure (ctx_projector/2, set by
icpgolog's icp_context/3), so this module does not import icp_project.

Resolution of a term in expression position, in this order: a declared
fluent (its arguments evaluated first), a definition `def/2` (arguments
evaluated first), a data functor (`data_functor/1`), a built-in function
(arithmetic, `dist/2`, `norm/1`, `dot/2`, `x_of/1`, `y_of/1`,
`velocity/1`, `pproj/2`), else, for an atom, the atom itself (a constant).

Numeric `=` and `\=` compare with a relative tolerance of 1e-9; the order
comparisons are exact. A relational fluent used as a condition with no
value is false (closed world); used as an expression it is an error. A
non-ground fluent term in a condition enumerates the fluents with a value
(this is how `pi(n, [?(on(n)), ...])` finds its bindings).

Inside `prolog(Goal)` and the domain's own predicates it calls,
`val(Expr, V)`, `now(T)` and `ll(F, Model)` read the state of the running
escape (a backtrackable global variable set for the duration of the call).
*/

%!  holds(+Ctx, +C, +S) is nondet.
%
%   C holds in S; may bind variables of C.

holds(_, C, _) :- var(C), !, instantiation_error(C).
holds(_, true, _) :- !.
holds(_, false, _) :- !, fail.
holds(Ctx, and(A, B), S) :- !, holds(Ctx, A, S), holds(Ctx, B, S).
holds(Ctx, and(L), S) :- !, holds_all(L, Ctx, S).
holds(Ctx, L, S) :- is_list(L), !, holds_all(L, Ctx, S).
holds(Ctx, or(A, B), S) :- !, ( holds(Ctx, A, S) ; holds(Ctx, B, S) ).
holds(Ctx, or(L), S) :- !, member(C, L), holds(Ctx, C, S).
holds(Ctx, neg(C), S) :- !, \+ holds(Ctx, C, S).
holds(Ctx, not(C), S) :- !, \+ holds(Ctx, C, S).
holds(Ctx, some(V, C), S) :- !, fresh(V, C, C1), holds(Ctx, C1, S).
holds(Ctx, some(V, D, C), S) :- !,
    eval_value(Ctx, S, D, Dv), must_be(list, Dv),
    member(X, Dv), bind_var(V, X, C, C1), holds(Ctx, C1, S).
holds(Ctx, all(V, C), S) :- !, \+ ( fresh(V, C, C1), \+ holds(Ctx, C1, S) ).
holds(Ctx, all(V, D, C), S) :- !,
    eval_value(Ctx, S, D, Dv), must_be(list, Dv),
    \+ ( member(X, Dv), bind_var(V, X, C, C1), \+ holds(Ctx, C1, S) ).
holds(Ctx, prolog(G), S) :- !, escape_call(Ctx, S, G).
holds(Ctx, C, S) :-
    comparison(C, Op, L, R), !,
    eval_value(Ctx, S, L, Lv),
    eval_value(Ctx, S, R, Rv),
    compare_values(Op, Lv, Rv, C).
holds(Ctx, C, S) :-
    ctx_dom(Ctx, Dom),
    (   callable(C), dom_expr_kind(Dom, C, K), K \== data
    ->  (   K = fluent(_)
        ->  fluent_holds(Ctx, S, C)
        ;   expand_def(Ctx, S, C, Body),
            holds(Ctx, Body, S)
        )
    ;   unhandled(holds/3, condition, C)
    ).

holds_all([], _, _).
holds_all([C|Cs], Ctx, S) :- holds(Ctx, C, S), holds_all(Cs, Ctx, S).

%!  compare_values(+Op, +L, +R, +C) is semidet.
%
%   The comparison C, `L Op R`, holds of the values L and R (the test of
%   holds/3; icp_wait's wake-up search applies it to values it computed).
compare_values(=, L, R, _) :- !,
    (   ( var(L) ; var(R) ) -> L = R
    ;   ground(L), ground(R) -> values_equal(L, R)
    ;   L = R
    ).
compare_values(\=, L, R, C) :- !,
    (   ground(L), ground(R) -> \+ values_equal(L, R)
    ;   instantiation_error(C)
    ).
compare_values(Op, L, R, C) :-
    (   number(L), number(R) -> true
    ;   ( var(L) ; var(R) ) -> instantiation_error(C)
    ;   type_error(number, C)
    ),
    compare_num(Op, L, R).

compare_num(<, L, R) :- L < R.
compare_num(=<, L, R) :- L =< R.
compare_num(>, L, R) :- L > R.
compare_num(>=, L, R) :- L >= R.

values_equal(L, R) :- number(L), number(R), !,
    abs(L - R) =< 1.0e-9 * max(1.0, max(abs(L), abs(R))).
values_equal([L|Ls], [R|Rs]) :- !, values_equal(L, R), values_equal(Ls, Rs).
values_equal(L, R) :- L == R.

fluent_holds(Ctx, S, F0) :-
    eval_args(Ctx, S, F0, F),
    (   ground(F)
    ->  (   state_value(Ctx, S, F, V) -> truth(V, F) ; fail )
    ;   state_keys_matching(Ctx, S, F, Keys),
        member(F, Keys),
        state_value(Ctx, S, F, V),
        truth(V, F)
    ).

truth(true, _) :- !.
truth(false, _) :- !, fail.
truth(V, F) :- type_error(boolean, F = V).

%   fresh(+V, +C0, -C): rename the quantified V (atom or variable) apart.
fresh(V, C0, C) :-
    (   var(V) -> icp_subst(V, _, C0, C)
    ;   atom(V) -> icp_subst(V, _, C0, C)
    ;   type_error(icp_variable, V)
    ).
bind_var(V, X, C0, C) :-
    (   var(V) -> icp_subst(V, X, C0, C)
    ;   icp_subst(V, X, C0, C)
    ).

%!  expand_def(+Ctx, +Term, -Body) is semidet.
%
%   The body of the definition Term (arguments not evaluated).
expand_def(Ctx, T, Body) :-
    ctx_dom(Ctx, Dom),
    Dom:def(T, Body), !.

expand_def(Ctx, S, T0, Body) :-
    eval_args(Ctx, S, T0, T),
    ctx_dom(Ctx, Dom),
    (   Dom:def(T, Body) -> true
    ;   existence_error(icp_def_instance, T)
    ).

eval_args(_, _, T, T) :- atom(T), !.
eval_args(Ctx, S, T0, T) :-
    T0 =.. [N|As0],
    maplist(eval_value(Ctx, S), As0, As),
    T =.. [N|As].

%!  eval_value(+Ctx, +S, +E, -V) is nondet.
%
%   The value of expression E in S (deterministic unless E contains a
%   non-ground fluent term).

eval_value(_, _, E, V) :- var(E), !, V = E.
eval_value(_, _, E, V) :- number(E), !, V = E.
eval_value(_, _, E, V) :- string(E), !, V = E.
eval_value(_, S, now, V) :- !, state_now(S, V).
eval_value(Ctx, S, E, V) :- atom(E), !,
    ctx_dom(Ctx, Dom),
    (   dom_expr_kind(Dom, E, K)
    ->  (   K = fluent(_)
        ->  fluent_value(Ctx, S, E, V)
        ;   K == def
        ->  expand_def(Ctx, E, Body), eval_body(Ctx, S, Body, V)
        ;   V = E
        )
    ;   V = E
    ).
eval_value(Ctx, S, E, V) :- is_list(E), !, maplist(eval_value(Ctx, S), E, V).
eval_value(Ctx, S, E, V) :-
    compound(E),
    ctx_dom(Ctx, Dom),
    (   dom_expr_kind(Dom, E, K) -> true ; K = none ),
    (   K = fluent(_)
    ->  eval_args(Ctx, S, E, F),
        fluent_value(Ctx, S, F, V)
    ;   K == def
    ->  expand_def(Ctx, S, E, Body),
        eval_body(Ctx, S, Body, V)
    ;   K == data
    ->  eval_args(Ctx, S, E, V)
    ;   E = pproj(C, P)
    ->  ctx_projector(Ctx, Pj),
        call(Pj, Ctx, S, C, P, V)
    ;   E = velocity(F)
    ->  velocity(Ctx, S, F, V)
    ;   functor(E, N, A), expr_function(N, A)
    ->  E =.. [N|As0],
        maplist(eval_value(Ctx, S), As0, As),
        apply_fn(N, As, E, V)
    ;   functor(E, N, A),
        existence_error(icp_function, N/A)
    ).

%   A def body in expression position may be a condition: its value is
%   then true or false.
eval_body(Ctx, S, Body, V) :-
    (   is_condition(Body)
    ->  ( holds(Ctx, Body, S) -> V = true ; V = false )
    ;   eval_value(Ctx, S, Body, V)
    ).

fluent_value(Ctx, S, F, V) :-
    (   ground(F)
    ->  (   state_value(Ctx, S, F, V0) -> V = V0
        ;   existence_error(icp_fluent_value, F)
        )
    ;   state_keys_matching(Ctx, S, F, Keys),
        member(F, Keys),
        state_value(Ctx, S, F, V)
    ).

velocity(Ctx, S, F0, V) :-
    ctx_dom(Ctx, Dom),
    eval_args(Ctx, S, F0, F),
    (   dom_fluent_kind(Dom, F, cont)
    ->  (   state_raw(Ctx, S, F, M) -> true
        ;   existence_error(icp_fluent_value, F)
        ),
        state_now(S, T),
        ll_velocity(Dom, M, T, V)
    ;   type_error(continuous_fluent, F)
    ).

%!  apply_function(+N, +Args, +E, -V) is det.
%
%   The built-in function N applied to the values Args (E the expression,
%   for error messages): what eval_value/4 does after evaluating E's
%   arguments.
apply_function(N, As, E, V) :- apply_fn(N, As, E, V).

apply_fn(+, [A, B], _, V) :- !, vec_add(A, B, V).
apply_fn(-, [A, B], _, V) :- !, vec_sub(A, B, V).
apply_fn(-, [A], _, V) :- !, vec_scale(A, -1, V).
apply_fn(*, [A, B], E, V) :- !,
    (   number(B) -> vec_scale(A, B, V)
    ;   number(A) -> vec_scale(B, A, V)
    ;   type_error(number, E)
    ).
apply_fn(/, [A, B], E, V) :- !,
    (   number(B), B =\= 0 -> R is 1/B, vec_scale(A, R, V)
    ;   number(B) -> throw(error(evaluation_error(zero_divisor), context(icp_expression, E)))
    ;   type_error(number, E)
    ).
apply_fn(dist, [A, B], _, V) :- !, vec_sub(A, B, D), vec_norm(D, V).
apply_fn(norm, [A], _, V) :- !, vec_norm(A, V).
apply_fn(dot, [A, B], _, V) :- !, vec_dot(A, B, V).
apply_fn(x_of, [[X, _]], _, X) :- !.
apply_fn(y_of, [[_, Y]], _, Y) :- !.
apply_fn(N, As, E, V) :-
    (   maplist(number, As)
    ->  G =.. [N|As],
        catch(V is G, Err, rethrow_eval(Err, E))
    ;   type_error(number, E)
    ).

rethrow_eval(error(Formal, _), E) :- throw(error(Formal, context(icp_expression, E))).

%!  eval_model(+Ctx, +S, +M0, -M) is det.
%
%   Evaluate the arguments of a model term (an effect's value for a
%   continuous fluent) in S: `linear(ball, V, now)` starts at the ball's
%   current position and the current time. A plain value V becomes
%   `constant(V)`.
eval_model(Ctx, S, M0, M) :-
    (   compound(M0), \+ is_list(M0)
    ->  M0 =.. [N|As0],
        maplist(eval_value(Ctx, S), As0, As),
        M =.. [N|As]
    ;   eval_value(Ctx, S, M0, V), M = constant(V)
    ).

%!  eval_action(+Ctx, +S, +A0, -A) is det.
%
%   Evaluate the arguments of an action (fluents and expressions in
%   argument position); A must be ground afterwards.
eval_action(Ctx, S, A0, A) :-
    (   atom(A0) -> A = A0
    ;   once(eval_args(Ctx, S, A0, A))
    ),
    (   ground(A) -> true
    ;   throw(error(instantiation_error, context(icp_action, A)))
    ).

%!  effects(+Ctx, +A, +S, -Effects) is det.
%
%   All effects of the ground action A in S, as Fluent-Raw pairs (first
%   matching causes_val/4 clause per fluent).
effects(Ctx, A, S, Effects) :-
    ctx_dom(Ctx, Dom),
    findall(F-Raw,
            ( Dom:causes_val(A, F0, V0, C),
              holds(Ctx, C, S),
              eval_args(Ctx, S, F0, F),
              (   ground(F) -> true
              ;   throw(error(instantiation_error, context(causes_val(A), F)))
              ),
              effect_raw(Ctx, Dom, S, F, V0, Raw)
            ),
            Effects0),
    first_per_key(Effects0, [], Effects).

first_per_key([], _, []).
first_per_key([F-V|T], Seen, Out) :-
    (   memberchk(F, Seen) -> Out = Out1
    ;   Out = [F-V|Out1]
    ),
    first_per_key(T, [F|Seen], Out1).

effect_raw(Ctx, Dom, S, F, V0, Raw) :-
    (   dom_fluent_kind(Dom, F, cont)
    ->  eval_model(Ctx, S, V0, Raw)
    ;   once(eval_value(Ctx, S, V0, Raw))
    ).

%!  effect_of_clause(+Ctx, +F, +F0, +V0, +C, +S, -Raw) is semidet.
%
%   The value Raw that the effect axiom `causes_val(_, F0, V0, C)` gives
%   the ground fluent F in S: C holds in S and F0, its arguments
%   evaluated, is F (the closure with which regression states look
%   values up, icp_state).
effect_of_clause(Ctx, F, F0, V0, C, S, Raw) :-
    holds(Ctx, C, S),
    eval_args(Ctx, S, F0, F1),
    F1 == F, !,
    ctx_dom(Ctx, Dom),
    effect_raw(Ctx, Dom, S, F, V0, Raw).

%!  escape_call(+Ctx, +S, +Goal) is nondet.
%
%   Call Goal in the domain's module with val/2, now/1 and ll/2 reading S
%   (prolog/1 escapes, proj_config/2).
escape_call(Ctx, S, G) :-
    ctx_dom(Ctx, Dom),
    (   nb_current(icp_escape, Old) -> true ; Old = none ),
    b_setval(icp_escape, esc(Ctx, S)),
    call(Dom:G),
    b_setval(icp_escape, Old).

:- public escape_val/2, escape_now/1, escape_ll/2.
escape_val(E, V) :-
    escape_ctx(Ctx, S),
    eval_value(Ctx, S, E, V).
escape_now(T) :-
    escape_ctx(_, S),
    state_now(S, T).
escape_ll(F, M) :-
    escape_ctx(Ctx, S),
    state_raw(Ctx, S, F, M).

%!  install_escapes(+Dom) is det.
%
%   Define `val/2`, `now/1` and `ll/2` in the domain module Dom (unless
%   the domain defines them itself), reading the state of the running
%   escape_call/3.

install_escapes(Dom) :-
    (   current_predicate(Dom:val/2) -> true
    ;   Dom:assertz((val(F, V) :- icp_eval:escape_val(F, V)))
    ),
    (   current_predicate(Dom:now/1) -> true
    ;   Dom:assertz((now(T) :- icp_eval:escape_now(T)))
    ),
    (   current_predicate(Dom:ll/2) -> true
    ;   Dom:assertz((ll(F, M) :- icp_eval:escape_ll(F, M)))
    ).

escape_ctx(Ctx, S) :-
    (   nb_current(icp_escape, esc(Ctx, S)) -> true
    ;   throw(error(existence_error(icp_escape_context, val/2), _))
    ).
