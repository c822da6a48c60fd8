:- module(icp_state,
          [ state_initial/2,      % +Ctx, -State
            state_now/2,          % +State, -Now
            state_set_now/3,      % +State0, +Now, -State
            state_raw/4,          % +Ctx, +State, +Fluent, -Raw
            state_value/4,        % +Ctx, +State, +Fluent, -Value
            state_value_at/5,     % +Ctx, +State, +Fluent, +Time, -Value
            state_set/5,          % +Ctx, +State0, +Fluent, +Raw, -State
            state_keys/3,         % +Ctx, +State, -Fluents
            state_history/2,      % +State, -History
            state_length/2,       % +State, -NumberOfActions
            state_models/3,       % +Ctx, +State, -Pairs
            progress/4,           % +Ctx, +State0, +Action, -State
            state_evaluator/2     % +State, -progression|regression
          ]).
:- use_module(library(assoc)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_models).
:- use_module(icp_eval).
:- use_module(icp_regress).

/** <module> The persistent state and set-based progression

A state is a value

    state(Mode, Values, Now, History, N)

- `Values`: an assoc from ground fluent terms to their raw values (for a
  continuous fluent, a model term with its start time embedded);
- `Now`: the clock;
- `History`: the log, newest first: `do(A, T)`, `set(F, V, T)`, `time(T)`
  (`nolog` under progression with the option `history(false)`: constant
  memory for long runs);
- `N`: the number of actions executed.

Under `progression` (LANGUAGE.md section 6) an action's effects are all
computed in the state before it and applied at once (progress/4), and tests
read `Values` directly: their cost does not depend on the history length.
Under `regression` (`Mode = regr`) `Values` stays the initial database and
every lookup regresses over `History` (icp_regress). States are values:
projection branches by simply keeping the old one.
*/

%!  state_initial(+Ctx, -State) is det.
%
%   The initial state from the domain's initial_val/2 and initial_ll/2.

state_initial(Ctx, state(Mode, Vals, 0, H0, 0)) :-
    ctx_dom(Ctx, Dom),
    ctx_opt(Ctx, evaluator, Ev),
    ctx_opt(Ctx, history, Keep),
    (   Ev == regression -> Mode = regr, H0 = []
    ;   Mode = prog, ( Keep == false -> H0 = nolog ; H0 = [] )
    ),
    empty_assoc(E),
    S0 = state(prog, E, 0, [], 0),
    findall(F-V, initial_pair(Ctx, Dom, S0, F, V), Pairs),
    foldl(put_first, Pairs, E, Vals).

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

put_first(F-V, A0, A) :-
    (   get_assoc(F, A0, _) -> A = A0 ; put_assoc(F, A0, V, A) ).

model_term(M) :- compound(M), \+ is_list(M).

%!  state_now(+S, -Now) is det.
state_now(state(_, _, Now, _, _), Now).

%!  state_set_now(+S0, +T, -S) is det.
%
%   Advance the clock (a `time(T)` entry in the history).
state_set_now(state(M, V, _, H0, N), T, state(M, V, T, H, N)) :-
    log(H0, time(T), H).

%   The history is a list, or `nolog` under the option history(false).
log(nolog, _, nolog) :- !.
log(H, E, [E|H]).

%!  state_history(+S, -H) is det.
state_history(state(_, _, _, H0, _), H) :-
    ( H0 == nolog -> H = [] ; H = H0 ).
%!  state_length(+S, -N) is det.
state_length(state(_, _, _, _, N), N).
%!  state_evaluator(+S, -E) is det.
state_evaluator(state(prog, _, _, _, _), progression).
state_evaluator(state(regr, _, _, _, _), regression).

%!  state_raw(+Ctx, +S, +F, -Raw) is semidet.
%
%   The stored value of the ground fluent F (a model term for a
%   continuous fluent). Fails when F has no value.

state_raw(_, state(prog, Vals, _, _, _), F, Raw) :- !,
    get_assoc(F, Vals, Raw).
state_raw(Ctx, S, F, Raw) :-
    regress_raw(Ctx, S, F, Raw).

%!  state_value(+Ctx, +S, +F, -V) is semidet.
%
%   The value of fluent F now: the stored value, or the model's value at
%   the current time for a continuous fluent.

state_value(Ctx, S, F, V) :-
    state_now(S, T),
    state_value_at(Ctx, S, F, T, V).

%!  state_value_at(+Ctx, +S, +F, +T, -V) is semidet.
state_value_at(Ctx, S, F, T, V) :-
    state_raw(Ctx, S, F, Raw),
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, F, cont)
    ->  ll_value(Dom, Raw, T, V)
    ;   V = Raw
    ).

%!  state_set(+Ctx, +S0, +F, +Raw, -S) is det.
%
%   Set fluent F (a world update or a sensing result).
state_set(_, state(M, Vals0, T, H0, N), F, Raw, state(M, Vals, T, H, N)) :-
    log(H0, set(F, Raw, T), H),
    (   M == prog -> put_assoc(F, Vals0, Raw, Vals) ; Vals = Vals0 ).

%!  state_keys(+Ctx, +S, -Fs) is det.
%
%   The fluents that may have a value in S (for enumerating a non-ground
%   fluent term).
state_keys(_, state(prog, Vals, _, _, _), Fs) :- !,
    assoc_to_keys(Vals, Fs).
state_keys(Ctx, state(regr, Vals, _, H, _), Fs) :-
    ctx_dom(Ctx, Dom),
    assoc_to_keys(Vals, F0),
    findall(F, ( member(set(F, _, _), H) ), F1),
    findall(F, ( dom_fluent_templates(Dom, Ts), member(F, Ts), ground(F) ), F2),
    append([F0, F1, F2], F3),
    sort(F3, Fs).

%!  state_models(+Ctx, +S, -Pairs) is det.
%
%   Every continuous fluent with a value, as Fluent-Model.
state_models(Ctx, S, Pairs) :-
    ctx_dom(Ctx, Dom),
    state_keys(Ctx, S, Fs),
    findall(F-M, ( member(F, Fs), dom_fluent_kind(Dom, F, cont),
                   state_raw(Ctx, S, F, M) ), Pairs).

%!  progress(+Ctx, +S0, +A, -S) is det.
%
%   Set-based progression: every effect of the ground action A is computed
%   in S0 and all are applied at once.

progress(Ctx, state(prog, Vals0, T, H0, N0), A, state(prog, Vals, T, H, N)) :- !,
    effects(Ctx, A, state(prog, Vals0, T, H0, N0), Effects),
    log(H0, do(A, T), H),
    foldl(put_effect, Effects, Vals0, Vals),
    N is N0 + 1.
progress(_, state(regr, Vals, T, H, N0), A, state(regr, Vals, T, [do(A, T)|H], N)) :-
    N is N0 + 1.

put_effect(F-V, A0, A) :- put_assoc(F, A0, V, A).
