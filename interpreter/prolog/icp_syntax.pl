:- module(icp_syntax,
          [ construct/2,                % ?Name, ?Arity
            cond_operator/2,            % ?Name, ?Arity
            comparison/4,               % +Cond, -Op, -Left, -Right
            expr_function/2,            % ?Name, ?Arity
            model_functor/2,            % ?Name, ?Arity
            is_condition/1,             % +Term
            model_term/1,               % +Term
            icp_subst/4,                % +X, +Y, +Term0, -Term
            unhandled/3                 % +Where, +Grammar, +Term
          ]).
:- use_module(library(error)).
:- use_module(library(apply)).

/** <module> The grammar of programs, conditions and expressions

The leaf of the interpreter's module graph: it imports no other module of
the interpreter, and every layer above may use it (the checker, the
evaluator, the earliest-time search, the transition semantics). It says
which terms are program constructs (docs/LANGUAGE.md section 3), which are
condition operators and built-in functions of expressions (section 2) and
which are the library's low-level models (section 4), and it provides the substitution used for quantified and
`pi` variables.

A predicate that dispatches on the constructs or the condition operators
ends with a clause calling unhandled/3: a term of the grammar that reaches
that clause was forgotten there, and the error names the construct and
the predicate (instead of a silent failure).

@see docs/LANGUAGE.md for what each construct means,
     icp_check for the load-time checks built on this grammar.
*/

%!  construct(?Name, ?Arity) is nondet.
%
%   The program constructs. Anything else in program position is a
%   primitive or exogenous action or a procedure call of the domain.

construct(?, 1).
construct(if, 2).
construct(if, 3).
construct(while, 2).
construct(ndet, 2).
construct(pi, 2).
construct(pi, 3).
construct(star, 1).
construct(waitFor, 1).
construct(withCtrl, 2).
construct(abortIf, 2).
construct(pconc, 1).
construct(pconc, 2).
construct(conc, 1).
construct(conc, 2).
construct(prioritized_interrupts, 1).
construct(prob, 3).
construct(search, 1).
construct(print, 1).

%!  cond_operator(?Name, ?Arity) is nondet.
%
%   The operators of conditions (a plain list is a conjunction too).
%   Anything else in condition position is a boolean fluent or a `def`.

cond_operator(true, 0).
cond_operator(false, 0).
cond_operator(and, 2).
cond_operator(and, 1).
cond_operator(or, 2).
cond_operator(or, 1).
cond_operator(neg, 1).
cond_operator(not, 1).
cond_operator(some, 2).
cond_operator(some, 3).
cond_operator(all, 2).
cond_operator(all, 3).
cond_operator(=, 2).
cond_operator(\=, 2).
cond_operator(<, 2).
cond_operator(=<, 2).
cond_operator(>, 2).
cond_operator(>=, 2).
cond_operator(prolog, 1).

%!  comparison(+Cond, -Op, -Left, -Right) is semidet.
%
%   Cond is one of the six comparisons `Left Op Right`.

comparison(A = B, =, A, B).
comparison(A \= B, \=, A, B).
comparison(A < B, <, A, B).
comparison(A =< B, =<, A, B).
comparison(A > B, >, A, B).
comparison(A >= B, >=, A, B).

%!  expr_function(?Name, ?Arity) is nondet.
%
%   The built-in functions of expressions.

expr_function(+, 2).
expr_function(-, 2).
expr_function(-, 1).
expr_function(*, 2).
expr_function(/, 2).
expr_function(min, 2).
expr_function(max, 2).
expr_function(abs, 1).
expr_function(sqrt, 1).
expr_function(sin, 1).
expr_function(cos, 1).
expr_function(tan, 1).
expr_function(atan2, 2).
expr_function(exp, 1).
expr_function(log, 1).
expr_function(**, 2).
expr_function(^, 2).
expr_function(floor, 1).
expr_function(ceiling, 1).
expr_function(round, 1).
expr_function(mod, 2).
expr_function(dist, 2).
expr_function(norm, 1).
expr_function(dot, 2).
expr_function(x_of, 1).
expr_function(y_of, 1).
expr_function(velocity, 1).
expr_function(pproj, 2).

%!  model_functor(?Name, ?Arity) is nondet.
%
%   The low-level models the library ships (icp_models).

model_functor(constant, 1).
model_functor(linear, 3).
model_functor(decay, 4).

%!  is_condition(+T) is semidet.
%
%   T is built with a condition operator (so it is not an expression).

is_condition(B) :-
    callable(B),
    functor(B, N, A),
    cond_operator(N, A), !.

%!  model_term(+T) is semidet.
%
%   T is a model term (a compound that is not a list): the value of a
%   continuous fluent that is not a plain value.

model_term(M) :- compound(M), \+ is_list(M).

%!  icp_subst(+X, +Y, +T0, -T) is det.
%
%   Replace every occurrence of X (compared with ==) in T0 by Y.

icp_subst(X, Y, T0, T) :-
    (   T0 == X
    ->  T = Y
    ;   compound(T0)
    ->  compound_name_arguments(T0, F, As0),
        subst_args(As0, X, Y, As, Changed),
        (   Changed == true -> compound_name_arguments(T, F, As) ; T = T0 )
    ;   T = T0
    ).

%   A part in which X does not occur is kept as it is, not rebuilt (a
%   pi's body is substituted at every step).
subst_args([], _, _, [], _).
subst_args([A|As], X, Y, [B|Bs], Changed) :-
    icp_subst(X, Y, A, B),
    (   A == B -> true ; Changed = true ),
    subst_args(As, X, Y, Bs, Changed).

%!  unhandled(+Where, +Grammar, +Term) is det.
%
%   The last clause of a predicate that dispatches on the grammar
%   (`Grammar` is `program` or `condition`); always raises:
%
%     - `error(icp_unhandled_construct(Where, Name/Arity), _)` when Term
%       is a construct (a condition operator) of the grammar: Where
%       forgot it;
%     - `existence_error(icp_program, Name/Arity)` (`icp_condition`) when
%       Term is callable but no part of the grammar or the domain;
%     - `type_error(icp_program, Term)` (`icp_condition`) otherwise.

unhandled(Where, Grammar, T) :-
    must_be(oneof([program, condition]), Grammar),
    (   var(T)
    ->  instantiation_error(T)
    ;   callable(T)
    ->  functor(T, N, A),
        (   of_grammar(Grammar, N, A)
        ->  throw(error(icp_unhandled_construct(Where, N/A), _))
        ;   atom_concat(icp_, Grammar, Type),
            existence_error(Type, N/A)
        )
    ;   atom_concat(icp_, Grammar, Type),
        type_error(Type, T)
    ).

of_grammar(program, N, A) :- construct(N, A).
of_grammar(condition, N, A) :- cond_operator(N, A).

:- multifile prolog:message//1.

prolog:message(error(icp_unhandled_construct(Where, N/A), _)) -->
    [ 'ICPGolog internal error: construct ~q has no clause in ~w'-[N/A, Where] ].
