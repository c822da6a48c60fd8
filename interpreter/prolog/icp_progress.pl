:- module(icp_progress,
          [ state_initial/2,      % +Ctx, -State
            progress/4            % +Ctx, +State0, +Action, -State
          ]).
:- use_module(library(error)).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_syntax).
:- use_module(icp_state).
:- use_module(icp_eval).

/** <module> Successor states: the initial state and progression

The layer above evaluation that makes new states: state_initial/2 from
the domain's `initial_val/2` and `initial_ll/2`, and progress/4, the
state after an action (docs/LANGUAGE.md section 6). Under progression
every effect of the action is computed in the state before it
(effects/4 of icp_eval) and all are applied at once; under regression
the action is only logged, and the state carries icp_eval's
effect_of_clause/7 as the closure that its lookups regress with
(icp_state).
*/

%!  state_initial(+Ctx, -State) is det.
%
%   The initial state of the context's domain, under the context's
%   `evaluator` and `history` options. Every solution of `initial_val/2`
%   and `initial_ll/2` counts (the fluent must then be ground); the first
%   value of a fluent wins. The values are evaluated in an empty state at
%   time 0.

state_initial(Ctx, S) :-
    ctx_dom(Ctx, Dom),
    ctx_opt(Ctx, evaluator, Ev),
    ctx_opt(Ctx, history, Keep),
    state_empty(S0),
    findall(F-V, initial_pair(Ctx, Dom, S0, F, V), Pairs),
    state_init(Ev, Keep, icp_eval:effect_of_clause, Pairs, S).

initial_pair(Ctx, Dom, S0, F, Raw) :-
    catch(Dom:initial_val(F, V0), Err, (print_message(error, Err), fail)),
    ground_fluent(initial_val, F),
    eval_value(Ctx, S0, V0, V),
    (   dom_fluent_kind(Dom, F, cont), \+ model_term(V)
    ->  Raw = constant(V)
    ;   Raw = V
    ).
initial_pair(Ctx, Dom, S0, F, Raw) :-
    catch(Dom:initial_ll(F, M0), Err, (print_message(error, Err), fail)),
    ground_fluent(initial_ll, F),
    eval_model(Ctx, S0, M0, Raw).

ground_fluent(_, F) :- ground(F), !.
ground_fluent(Where, F) :-
    throw(error(instantiation_error, context(Where, F))).

%!  progress(+Ctx, +S0, +A, -S) is det.
%
%   The state after the ground action A. Under progression every effect
%   of A is computed in S0 and all are applied at once.

progress(Ctx, S0, A, S) :-
    (   state_evaluator(S0, progression)
    ->  effects(Ctx, A, S0, Effects)
    ;   Effects = []
    ),
    state_do(S0, A, Effects, S).
