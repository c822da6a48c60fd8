:- module(icp_state,
          [ state_empty/1,        % -State
            state_init/5,         % +Evaluator, +KeepHistory, :Effect, +Pairs, -State
            state_now/2,          % +State, -Now
            state_set_now/3,      % +State0, +Now, -State
            state_at/3,           % +State0, +Time, -State
            state_raw/4,          % +Ctx, +State, +Fluent, -Raw
            state_value/4,        % +Ctx, +State, +Fluent, -Value
            state_value_at/5,     % +Ctx, +State, +Fluent, +Time, -Value
            state_set/5,          % +Ctx, +State0, +Fluent, +Raw, -State
            state_do/4,           % +State0, +Action, +Effects, -State
            state_keys/3,         % +Ctx, +State, -Fluents
            state_keys_matching/4,% +Ctx, +State, +Pattern, -Fluents
            state_history/2,      % +State, -History
            state_length/2,       % +State, -NumberOfActions
            state_models/3,       % +Ctx, +State, -Pairs
            state_evaluator/2,    % +State, -progression|regression
            state_agrees/2        % +State, +Expected
          ]).
:- use_module(library(assoc)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_models).

/** <module> The persistent state: fluent values, clock, history

A state is a value; this module is the only one that knows its term

    state(Mode, Values, Now, History, N)

- `Mode`: `prog` (progression) or `regr(Effect)` (regression, with the
  closure that computes an action's effect on a fluent);
- `Values`: an assoc from ground fluent terms to their raw values (for a
  continuous fluent, a model term with its start time embedded); under
  regression, the initial database;
- `Now`: the clock;
- `History`: the log, newest first: `do(A, T)`, `set(F, V, T)`, `time(T)`
  (`nolog` under progression with the option `history(false)`: constant
  memory for long runs);
- `N`: the number of actions executed.

Under progression (docs/LANGUAGE.md section 6) an action's effects are
computed in the state before it (by icp_progress, with icp_eval) and
applied at once with state_do/4; a lookup reads `Values` directly, so its
cost does not depend on the history length. Under regression `Values`
stays the initial database and every lookup goes back through `History`
(Reiter's regression of the successor-state axioms built from
`causes_val/4`): the newest action with an effect axiom for the fluent
whose condition holds in the situation just before it (decided by the
`Effect` closure, which evaluates in the state it is given, so again by
regression) gives the value; without one, the initial value. Its cost
grows with the history; it exists so that progression can be measured
against it and checked for agreement (interpreter/tests/regress.plt).

States are values: projection branches by simply keeping the old one.
The evaluator is a closure in the state rather than an import, so this
module stays below the evaluation layer (icp_eval) that reads it.
*/

:- meta_predicate state_init(+, +, 7, +, -).

%!  state_empty(-S) is det.
%
%   A progression state at time 0 with no values (to evaluate the initial
%   values in).

state_empty(state(prog, E, 0, [], 0)) :-
    empty_assoc(E).

%!  state_init(+Evaluator, +KeepHistory, :Effect, +Pairs, -S) is det.
%
%   The initial state at time 0 holding Pairs (`Fluent-Raw`, the first
%   pair of a fluent wins). Evaluator is `progression` or `regression`;
%   KeepHistory `false` keeps no log under progression. Under regression
%   Effect is called as `call(Effect, Ctx, F, F0, V0, C, StateBefore, Raw)`
%   for each effect axiom `causes_val(A, F0, V0, C)` of an action A of the
%   history whose head matches the ground fluent F: it succeeds with the
%   value Raw that the axiom gives F when it applies in StateBefore.

state_init(Ev, Keep, Effect, Pairs, state(Mode, Vals, 0, H0, 0)) :-
    must_be(oneof([progression, regression]), Ev),
    (   Ev == regression -> Mode = regr(Effect), H0 = []
    ;   Mode = prog, ( Keep == false -> H0 = nolog ; H0 = [] )
    ),
    empty_assoc(E),
    foldl(put_first, Pairs, E, Vals).

put_first(F-V, A0, A) :-
    (   get_assoc(F, A0, _) -> A = A0 ; put_assoc(F, A0, V, A) ).

%!  state_now(+S, -Now) is det.
state_now(state(_, _, Now, _, _), Now).

%!  state_set_now(+S0, +T, -S) is det.
%
%   Advance the clock (a `time(T)` entry in the history).
state_set_now(state(M, V, _, H0, N), T, state(M, V, T, H, N)) :-
    log(H0, time(T), H).

%!  state_at(+S0, +T, -S) is det.
%
%   S0 with its clock at T, without a history entry (for evaluating what
%   holds at T under the current models).
state_at(state(M, V, _, H, N), T, state(M, V, T, H, N)).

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
state_evaluator(state(regr(_), _, _, _, _), regression).

%!  state_raw(+Ctx, +S, +F, -Raw) is semidet.
%
%   The stored value of the ground fluent F (a model term for a
%   continuous fluent). Fails when F has no value.

state_raw(_, state(prog, Vals, _, _, _), F, Raw) :- !,
    get_assoc(F, Vals, Raw).
state_raw(Ctx, state(regr(Eff), Init, _, H, N), F, Raw) :-
    ctx_dom(Ctx, Dom),
    regress(H, Ctx, Dom, Eff, Init, N, F, Raw).

%   The newest entry that gives F a value: a world update of F, or an
%   action with an effect axiom for F (a causes_val/4 clause whose head
%   matches) that applies in the state before it (the Effect closure
%   decides, clause by clause, in order).
regress([], _, _, _, Init, _, F, Raw) :-
    get_assoc(F, Init, Raw).
regress([E|H], Ctx, Dom, Eff, Init, N, F, Raw) :-
    (   E = set(F1, V, _), F1 == F
    ->  Raw = V
    ;   E = do(A, T),
        N1 is N - 1,
        Dom:causes_val(A, F0, V0, C),
        \+ F0 \= F,
        call(Eff, Ctx, F, F0, V0, C, state(regr(Eff), Init, T, H, N1), Raw0)
    ->  Raw = Raw0
    ;   E = do(_, _)
    ->  N1 is N - 1,
        regress(H, Ctx, Dom, Eff, Init, N1, F, Raw)
    ;   regress(H, Ctx, Dom, Eff, Init, N, F, Raw)
    ).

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
state_keys(Ctx, state(regr(_), Vals, _, H, _), Fs) :-
    ctx_dom(Ctx, Dom),
    assoc_to_keys(Vals, F0),
    findall(F, ( member(set(F, _, _), H) ), F1),
    findall(F, ( dom_fluent_templates(Dom, Ts), member(F, Ts), ground(F) ), F2),
    append([F0, F1, F2], F3),
    sort(F3, Fs).

%!  state_keys_matching(+Ctx, +S, +F, -Fs) is det.
%
%   The fluents of state_keys/3 that unify with the compound F, in the
%   same (standard) order. Under progression only the part of the value
%   tree whose keys have F's name and arity is visited (a condition like
%   `kickable(opp(_))` is tested often; listing every key cost a tenth of
%   a projection).
state_keys_matching(_, state(prog, Vals, _, _, _), F, Fs) :-
    compound(F), !,
    compound_name_arity(F, N, A),
    keys_matching(Vals, A-N, F, Fs, []).
state_keys_matching(Ctx, S, F, Fs) :-
    state_keys(Ctx, S, Ks),
    include(unifiable_key(F), Ks, Fs).

unifiable_key(F, K) :- \+ K \= F.

%   In-order walk of library(assoc)'s t(K, V, Balance, L, R) tree, keys in
%   standard order: a compound sorts after every atomic term, then by
%   arity and name.
keys_matching(t, _, _, Fs, Fs).
keys_matching(t(K, _, _, L, R), AN, F, Fs0, Fs) :-
    (   compound(K)
    ->  compound_name_arity(K, KN, KA),
        compare(O, KA-KN, AN)
    ;   O = (<)
    ),
    (   O == (<)
    ->  keys_matching(R, AN, F, Fs0, Fs)
    ;   O == (>)
    ->  keys_matching(L, AN, F, Fs0, Fs)
    ;   keys_matching(L, AN, F, Fs0, Fs1),
        (   \+ K \= F -> Fs1 = [K|Fs2] ; Fs1 = Fs2 ),
        keys_matching(R, AN, F, Fs2, Fs)
    ).

%!  state_models(+Ctx, +S, -Pairs) is det.
%
%   Every continuous fluent with a value, as Fluent-Model.
state_models(Ctx, S, Pairs) :-
    ctx_dom(Ctx, Dom),
    state_keys(Ctx, S, Fs),
    findall(F-M, ( member(F, Fs), dom_fluent_kind(Dom, F, cont),
                   state_raw(Ctx, S, F, M) ), Pairs).

%!  state_do(+S0, +A, +Effects, -S) is det.
%
%   The state after the ground action A, whose effects (`Fluent-Raw`
%   pairs, computed in S0) are Effects: all applied at once under
%   progression; under regression only the history grows (Effects is
%   ignored: pass `[]`).

state_do(state(prog, Vals0, T, H0, N0), A, Effects, state(prog, Vals, T, H, N)) :- !,
    log(H0, do(A, T), H),
    foldl(put_effect, Effects, Vals0, Vals),
    N is N0 + 1.
state_do(state(regr(E), Vals, T, H, N0), A, _, state(regr(E), Vals, T, [do(A, T)|H], N)) :-
    N is N0 + 1.

put_effect(F-V, A0, A) :- put_assoc(F, A0, V, A).

%!  state_agrees(+S, +Expected) is semidet.
%
%   S holds what Expected holds, whatever their clocks: the same fluent
%   values under progression; under regression (where the values are
%   the history) the same actions and world updates. On-line search keeps
%   its plan while the state is the one the plan expects (icp_trans):
%   an exogenous action, a world update or a sensing result that changed
%   a value makes them disagree; the clock moving on does not.
state_agrees(state(prog, V1, _, _, _), state(prog, V2, _, _, _)) :- !,
    (   V1 == V2
    ->  true
    ;   assoc_to_list(V1, L1),      % same content, another tree shape
        assoc_to_list(V2, L2),
        L1 == L2
    ).
state_agrees(state(regr(_), I1, _, H1, N), state(regr(_), I2, _, H2, N)) :-
    I1 == I2,
    exclude(is_time_entry, H1, E1),
    exclude(is_time_entry, H2, E2),
    E1 == E2.

is_time_entry(time(_)).
