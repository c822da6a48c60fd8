:- module(icp_wait,
          [ earliest/4,          % +Ctx, +Cond, +State, -Time
            earliest_any/5,      % +Ctx, +Conds, +State, -Time, -Cond
            earliest_unheld/4,   % +Ctx, +Conds, +State, -Time
            poly_roots/4         % +Coeffs, +Lo, +Hi, -Roots
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(pairs)).
:- use_module(icp_syntax).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_models).
:- use_module(icp_state).
:- use_module(icp_eval).

/** <module> The earliest time a condition holds (docs/LANGUAGE.md section 4)

earliest/4 finds the least time `t > now` within the horizon at which a
condition holds under the current low-level models. The condition's
comparisons are classified by the models of the fluents they read:

- *polynomial* (linear models, `now`, constants): each side is turned into
  a polynomial in `t` (or the square root of one, for `dist/2` and
  `norm/1`), the comparison into a polynomial whose real roots are found
  exactly (closed form up to degree 2, isolation by the roots of the
  derivative and bisection above). The condition's truth is constant
  between roots, so it is checked at each root and just after it.
- *stepwise* (`decay/4`, user models with `ll_steps/3`): values change only
  at cycle boundaries, so the condition is checked at every boundary, in
  order; the search stops as soon as every decaying motion is at rest.
- *numeric* (any other user model): the condition is sampled every
  `search_step` time units to bracket the first change from false to true,
  which is then narrowed by bisection to 1e-10; between two samples where
  it is false, the margin of each comparison is checked for a peak inside
  the interval (golden-section search), so that short windows are found.

By default (option `wakeup(closed_form)`) the condition is first compiled
in the state (wake_plan/6): definitions expanded, everything that does
not change with time evaluated once, the continuous fluents replaced by
their models. The compiled condition is then checked only at the times
where one of its comparisons can change: the exact roots of the
polynomial ones, and, for a comparison over one decaying motion
`decay(P0, V0, T0, D)`, the cycles around the roots found in closed form
(the position is `P0 + V0 s` with `s = (1 - D^k)/(1 - D)`, so the
comparison is a polynomial in `s`, and `k = log(1 - s (1 - D)) / log D`);
comparisons over other stepwise models are checked at each of their own
boundaries. These are the times the boundary-by-boundary search (option
`wakeup(scan)`, search/7) would find the condition true at, and its
times are kept exactly (the first boundary after now, the end of the
scan when every decay is at rest, the points just after roots);
conditions it cannot compile (mixed or numeric comparisons, `prolog/1`,
quantifiers over time-dependent conditions) use that search.

Polynomial events and cycle boundaries combine: between two boundaries
the stepwise models are constant, so a comparison mixing them with linear
models (a decaying ball against a linearly moving opponent) is solved
exactly per segment. Only comparisons involving other user models fall
back to the numeric search. The returned time is one at which
the condition was verified to hold.
*/

%!  earliest(+Ctx, +C, +S, -T) is semidet.
%
%   T is the least time after now (within the horizon) at which C holds;
%   fails when C never holds before the horizon. If C holds now, T = now.

earliest(Ctx, C, S, T) :-
    (   ctx_opt(Ctx, wakeup, closed_form),
        wake_compile(Ctx, S, C, W)
    ->  earliest_w(Ctx, W, S, T)
    ;   earliest_scan(Ctx, C, S, T)
    ).

%   The search of the option wakeup(scan): cycle boundary by boundary.
earliest_scan(Ctx, C, S, T) :-
    state_now(S, Now),
    (   once(holds(Ctx, C, S))
    ->  T = Now
    ;   wake_end(Ctx, Now, End),
        End > Now,
        analyse(Ctx, S, Now, C, Info),
        search(Info, Ctx, C, S, Now, End, T)
    ).

%   The compiled condition's residual decides what holds now.
earliest_w(Ctx, W, S, T) :-
    W = w(C, R, _),
    state_now(S, Now),
    ctx_dom(Ctx, Dom),
    (   r_holds(R, Dom, Now)
    ->  T = Now
    ;   wake_end(Ctx, Now, End),
        End > Now,
        (   wake_plan(Ctx, S, W, Now, End, Plan)
        ->  wake_run(Plan, T)
        ;   analyse(Ctx, S, Now, C, Info),
            search(Info, Ctx, C, S, Now, End, T)
        )
    ).

%   The end of the search: the horizon, or the deadline of a projection.
wake_end(Ctx, Now, End) :-
    ctx_opt(Ctx, horizon, H),
    ctx_deadline(Ctx, DL),
    (   DL == none -> End is Now + H ; End is min(Now + H, DL) ).

%!  earliest_any(+Ctx, +Conds, +S, -T, -C) is semidet.
%
%   The earliest time any of Conds holds, and the first condition
%   (in list order) that holds then.
%   The disjunction is searched first: it stops at the first time any of
%   them holds, which bounds the exact search of each one (a condition that
%   never holds would otherwise be searched to the horizon). Each
%   condition is compiled once, for the disjunction and for itself.
earliest_any(Ctx, Conds, S, T, C) :-
    compile_all(Ctx, S, Conds, Es),
    earliest_any_e(Ctx, Conds, Es, S, T, C).

%!  earliest_unheld(+Ctx, +Conds, +S, -T) is semidet.
%
%   The earliest time any of the conditions of Conds that do not hold now
%   holds (earliest_any/5 of those; fails when all hold now). Each is
%   compiled once, to decide what holds now and to search.
earliest_unheld(Ctx, Conds0, S, T) :-
    compile_all(Ctx, S, Conds0, Es0),
    ctx_dom(Ctx, Dom),
    state_now(S, Now),
    unheld(Conds0, Es0, Ctx, Dom, S, Now, Conds, Es),
    Conds \== [],
    earliest_any_e(Ctx, Conds, Es, S, T, _).

unheld([], [], _, _, _, _, [], []).
unheld([C|Cs], [E|Es], Ctx, Dom, S, Now, Cs1, Es1) :-
    (   (   E = w(_, R, _) -> r_holds(R, Dom, Now) ; once(holds(Ctx, C, S)) )
    ->  Cs1 = Cs2, Es1 = Es2
    ;   Cs1 = [C|Cs2], Es1 = [E|Es2]
    ),
    unheld(Cs, Es, Ctx, Dom, S, Now, Cs2, Es2).

%   Each condition compiled (w/3), or itself when it is not (or when the
%   option wakeup(scan) is given).
compile_all(Ctx, S, Conds, Es) :-
    (   ctx_opt(Ctx, wakeup, closed_form)
    ->  maplist(compile_or_keep(Ctx, S), Conds, Es)
    ;   Es = Conds
    ).

compile_or_keep(Ctx, S, C, E) :-
    (   wake_compile(Ctx, S, C, W) -> E = W ; E = C ).

earliest_any_e(Ctx, Conds, Es, S, T, C) :-
    (   maplist(is_compiled, Es), wake_or(Conds, Es, WOr0)
    ->  WOr = WOr0
    ;   WOr = or(Conds)
    ),
    (   Conds = [_, _|_], earliest_e(Ctx, WOr, S, TOr)
    ->  ctx_deadline(Ctx, DL0),
        (   DL0 == none -> DL = TOr ; DL is min(DL0, TOr) ),
        ctx_with_deadline(Ctx, DL, Ctx1),
        findall(T0-I, ( nth1(I, Es, E0), earliest_e(Ctx1, E0, S, T0) ), Ts0),
        (   Ts0 == [] -> Ts = [TOr-0] ; Ts = Ts0 )
    ;   findall(T0-I, ( nth1(I, Es, E0), earliest_e(Ctx, E0, S, T0) ), Ts)
    ),
    Ts \== [],
    keysort(Ts, [T-I0|_]),
    (   I0 =:= 0
    ->  state_set_now(S, T, ST),
        once(( nth1(_, Conds, C), once(holds(Ctx, C, ST)) ))
    ;   nth1(I0, Conds, C)
    ).

is_compiled(w(_, _, _)).

earliest_e(Ctx, W, S, T) :-
    (   W = w(_, _, _) -> earliest_w(Ctx, W, S, T) ; earliest_scan(Ctx, W, S, T) ).

%   The disjunction of compiled conditions, as wc/6 compiles or(Conds).
wake_or(Conds, Ws, w(or(Conds), R, Items)) :-
    catch(shared_variables_check(Conds), wake_unsupported, fail),
    findall(R0, member(w(_, R0, _), Ws), Rs),
    r_fold(or, Rs, R),
    findall(I0, member(w(_, _, I0), Ws), Iss),
    append(Iss, Items).

% ---------------------------------------------------------------------------
% closed-form wake-up: compile the condition once, check it only where one
% of its comparisons can change

%   The compiled condition (wc/6) is a residual and a list of items:
%   step(Ph, Per, Model, Moving) for every stepwise model read (the
%   boundaries of the scan and its end when every decay rests), pcmp(C)
%   for every polynomial comparison (its exact roots) and
%   scmp(Models, Op, L, R) for a comparison over moving stepwise models
%   (closed form, or a scan of their own boundaries).

%   wake_compile(+Ctx, +S, +C, -W) is semidet: W = w(C, Residual, Items),
%   or failure when C has a part that is not compiled.
wake_compile(Ctx, S, C, w(C, R, Items)) :-
    catch(wc(Ctx, S, C, R, Items, []), E, wake_fallback(E)).

%   Errors of compiling are left to the search that would have met them.
wake_fallback(E) :-
    (   E = wake_unsupported -> fail
    ;   E = icp_numeric -> fail
    ;   E = icp_no_poly -> fail
    ;   E = error(_, _) -> fail
    ;   throw(E)
    ).

unsupported :- throw(wake_unsupported).

%   wc(+Ctx, +S, +C, -R, -Items, ?Tail): the residual of condition C:
%   true | false | and(Rs) | or(Rs) | not(R) | cmp(Op, L, R, C).
wc(_, _, C, _, _, _) :- var(C), !, unsupported.
wc(_, _, true, true, I, I) :- !.
wc(_, _, false, false, I, I) :- !.
wc(Ctx, S, and(A, B), R, I0, I) :- !, wc_list(Ctx, S, and, [A, B], R, I0, I).
wc(Ctx, S, and(L), R, I0, I) :- !, must_be(list, L), wc_list(Ctx, S, and, L, R, I0, I).
wc(Ctx, S, L, R, I0, I) :- is_list(L), !, wc_list(Ctx, S, and, L, R, I0, I).
wc(Ctx, S, or(A, B), R, I0, I) :- !, wc_list(Ctx, S, or, [A, B], R, I0, I).
wc(Ctx, S, or(L), R, I0, I) :- !, must_be(list, L), wc_list(Ctx, S, or, L, R, I0, I).
wc(Ctx, S, neg(C), R, I0, I) :- !, wc(Ctx, S, C, R0, I0, I), r_not(R0, R).
wc(Ctx, S, not(C), R, I0, I) :- !, wc(Ctx, S, C, R0, I0, I), r_not(R0, R).
wc(_, _, some(_, _), _, _, _) :- !, unsupported.
wc(_, _, all(_, _), _, _, _) :- !, unsupported.
wc(_, _, some(_, _, _), _, _, _) :- !, unsupported.
wc(_, _, all(_, _, _), _, _, _) :- !, unsupported.
wc(_, _, prolog(_), _, _, _) :- !, unsupported.
wc(Ctx, S, C, R, I0, I) :-
    comparison(C, Op, L, Rt), !,
    wx(Ctx, S, L, LR, [], K1),
    wx(Ctx, S, Rt, RR, K1, K),
    (   LR = k(Lv), RR = k(Rv)
    ->  ( compare_values(Op, Lv, Rv, C) -> R = true ; R = false )
    ;   R = cmp(Op, LR, RR, C)
    ),
    cmp_items(K, C, Op, LR, RR, I0, I).
wc(Ctx, S, C, R, I0, I) :-
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, C, Kind)
    ->  (   Kind == prim
        ->  ( once(holds(Ctx, C, S)) -> R = true ; R = false ), I0 = I
        ;   unsupported
        )
    ;   dom_is_def(Dom, C)
    ->  wx_def_instance(Ctx, S, C, T),
        (   Dom:def(T, Body) -> true ; unsupported ),
        wc(Ctx, S, Body, R, I0, I)
    ;   unsupported
    ).

%   The items of a comparison from the kinds of time dependence its sides
%   have: clock or linear models (polynomial), stepwise models, or both
%   (mixed: not compiled).
cmp_items(K, C, Op, LR, RR, I0, I) :-
    findall(step(Ph, Per, M, Mv), member(step(Ph, Per, M, Mv), K), Steps),
    (   ( memberchk(clock, K) ; memberchk(lin, K) )
    ->  (   Steps == [] -> I0 = [pcmp(C)|I] ; unsupported )
    ;   findall(M, member(step(_, _, M, moving), K), Moving0),
        sort(Moving0, Moving),
        (   Moving == []
        ->  Items = Steps
        ;   append(Steps, [scmp(Moving, Op, LR, RR)], Items)
        ),
        append(Items, I, I0)
    ).

wc_list(Ctx, S, Op, Cs, R, I0, I) :-
    shared_variables_check(Cs),
    wc_all(Cs, Ctx, S, Rs, I0, I),
    r_fold(Op, Rs, R).

wc_all([], _, _, [], I, I).
wc_all([C|Cs], Ctx, S, [R|Rs], I0, I) :-
    wc(Ctx, S, C, R, I0, I1),
    wc_all(Cs, Ctx, S, Rs, I1, I).

%   Parts evaluated separately must not pass bindings to each other.
shared_variables_check(Cs) :-
    (   ground(Cs) -> true
    ;   maplist(term_variables, Cs, Vss),
        append(Vss, Vs),
        length(Vs, N),
        sort(Vs, Set), length(Set, N)
    ->  true
    ;   unsupported
    ).

r_not(true, false) :- !.
r_not(false, true) :- !.
r_not(R, not(R)).

r_fold(and, Rs, R) :-
    (   memberchk(false, Rs) -> R = false
    ;   exclude(==(true), Rs, Rs1),
        ( Rs1 == [] -> R = true ; Rs1 = [R1] -> R = R1 ; R = and(Rs1) )
    ).
r_fold(or, Rs, R) :-
    (   memberchk(true, Rs) -> R = true
    ;   exclude(==(false), Rs, Rs1),
        ( Rs1 == [] -> R = false ; Rs1 = [R1] -> R = R1 ; R = or(Rs1) )
    ).

%   wx(+Ctx, +S, +E, -R, +K0, -K): the residual of expression E:
%   k(Value) | t (the clock) | m(Model) | l(Rs) | f(Name, Rs, E); K0-K
%   collects the time dependences met: clock, lin, step(Ph, Per, M, Moving).
wx(_, _, E, _, _, _) :- var(E), !, unsupported.
wx(_, _, E, k(E), K, K) :- number(E), !.
wx(_, _, E, k(E), K, K) :- string(E), !.
wx(_, _, now, t, K, [clock|K]) :- !.
wx(Ctx, S, E, R, K0, K) :- atom(E), !,
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, E, Kind)
    ->  wx_fluent(Kind, Ctx, S, E, R, K0, K)
    ;   dom_is_def(Dom, E)
    ->  (   Dom:def(E, Body) -> true ; unsupported ),
        wx_body(Ctx, S, Body, R, K0, K)
    ;   R = k(E), K = K0
    ).
wx(Ctx, S, E, R, K0, K) :- is_list(E), !,
    wx_args(E, Ctx, S, Rs, K0, K),
    (   all_const(Rs, Vs) -> R = k(Vs) ; R = l(Rs) ).
wx(Ctx, S, E, R, K0, K) :-
    compound(E),
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, E, Kind)
    ->  wx_def_instance(Ctx, S, E, F),
        (   ground(F) -> true ; unsupported ),
        wx_fluent(Kind, Ctx, S, F, R, K0, K)
    ;   dom_is_def(Dom, E)
    ->  wx_def_instance(Ctx, S, E, T),
        (   Dom:def(T, Body) -> true ; unsupported ),
        wx_body(Ctx, S, Body, R, K0, K)
    ;   dom_is_data(Dom, E)
    ->  wx_def_instance(Ctx, S, E, V),
        R = k(V), K = K0
    ;   E = pproj(_, _)
    ->  unsupported
    ;   E = velocity(_)
    ->  unsupported
    ;   functor(E, N, A), expr_function(N, A)
    ->  E =.. [N|As],
        wx_args(As, Ctx, S, Rs, K0, K),
        (   all_const(Rs, Vs)
        ->  apply_function(N, Vs, E, V), R = k(V)
        ;   R = f(N, Rs, E)
        )
    ;   unsupported
    ).

wx_args([], _, _, [], K, K).
wx_args([E|Es], Ctx, S, [R|Rs], K0, K) :-
    wx(Ctx, S, E, R, K0, K1),
    wx_args(Es, Ctx, S, Rs, K1, K).

all_const([], []).
all_const([k(V)|Rs], [V|Vs]) :- all_const(Rs, Vs).

%   A fluent, a definition or a data term with its arguments evaluated,
%   which must not change with time.
wx_def_instance(Ctx, S, E, T) :-
    E =.. [N|As],
    wx_args(As, Ctx, S, Rs, [], []),
    all_const(Rs, Vs),
    !,
    T =.. [N|Vs].
wx_def_instance(_, _, _, _) :- unsupported.

%   A definition's body in expression position: a condition body (whose
%   value is true or false) makes the old analysis numeric, so it is not
%   compiled either.
wx_body(Ctx, S, Body, R, K0, K) :-
    (   is_condition(Body) -> unsupported ; wx(Ctx, S, Body, R, K0, K) ).

wx_fluent(prim, Ctx, S, F, k(V), K, K) :-
    (   state_value(Ctx, S, F, V0) -> V = V0 ; unsupported ).
wx_fluent(cont, Ctx, S, F, R, K0, K) :-
    (   state_raw(Ctx, S, F, M) -> true ; unsupported ),
    ctx_dom(Ctx, Dom),
    ll_kind(Dom, M, Kind),
    wx_model(Kind, Dom, S, M, R, K0, K).

wx_model(static, Dom, S, M, k(V), K, K) :-
    state_now(S, Now), ll_value(Dom, M, Now, V).
wx_model(poly, _, _, M, m(M), K, [lin|K]).
wx_model(steps(Ph, Per), Dom, S, M, R, K0, [step(Ph, Per, M, Mv)|K0]) :-
    (   still_decay(M)
    ->  % V0 * (1 - D^k)/(1 - D) is zero at every k: the same value always
        state_now(S, Now), ll_value(Dom, M, Now, V), R = k(V), Mv = still
    ;   R = m(M), Mv = moving
    ).
wx_model(numeric, _, _, _, _, _, _) :- unsupported.

still_decay(decay(_, V0, T0, D)) :-
    number(T0), number(D), D >= 0, D < 1,
    zero_vec(V0).

zero_vec(V) :- number(V), !, V =:= 0.
zero_vec([X, Y]) :- number(X), number(Y), X =:= 0, Y =:= 0.

%   The residual at time T.
r_holds(true, _, _).
r_holds(and(Rs), Dom, T) :- r_all(Rs, Dom, T).
r_holds(or(Rs), Dom, T) :- r_any(Rs, Dom, T).
r_holds(not(R), Dom, T) :- \+ r_holds(R, Dom, T).
r_holds(cmp(Op, L, R, C), Dom, T) :-
    r_value(L, Dom, T, Lv),
    r_value(R, Dom, T, Rv),
    compare_values(Op, Lv, Rv, C), !.

r_all([], _, _).
r_all([R|Rs], Dom, T) :- r_holds(R, Dom, T), r_all(Rs, Dom, T).
r_any([R|Rs], Dom, T) :- ( r_holds(R, Dom, T) -> true ; r_any(Rs, Dom, T) ).

r_value(k(V), _, _, V).
r_value(t, _, T, T).
r_value(m(M), Dom, T, V) :- ll_value(Dom, M, T, V).
r_value(l(Rs), Dom, T, Vs) :- r_values(Rs, Dom, T, Vs).
r_value(f(N, Rs, E), Dom, T, V) :- r_values(Rs, Dom, T, Vs), apply_function(N, Vs, E, V).

r_values([], _, _, []).
r_values([R|Rs], Dom, T, [V|Vs]) :- r_value(R, Dom, T, V), r_values(Rs, Dom, T, Vs).

%   wake_plan(+Ctx, +S, +W, +Now, +End, -Plan) is semidet: the candidate
%   times of the compiled condition W, or failure (the scan then runs). The candidates are the times the scan
%   (segment_search/9) would check and at which the condition can have
%   changed: the polynomial roots and the points just after them, the
%   first boundary after now, and, up to the end of the scan (End, or the
%   boundary where every decay is at rest), the cycles around the closed-
%   form roots of each decaying comparison and every boundary of the
%   other stepwise comparisons (Scans, walked lazily).
wake_plan(Ctx, S, W, Now, End, Plan) :-
    catch(wake_plan_(Ctx, S, W, Now, End, Plan), E, wake_fallback(E)).

wake_plan_(Ctx, S, w(_, R, Items), Now, End, Plan) :-
    (   R == false
    ->  Plan = never
    ;   R == true
    ->  unsupported         % it held now: earliest_w/4 found that already
    ;   ctx_dom(Ctx, Dom),
        findall(x-M-Ph-Per, member(step(Ph, Per, M, _), Items), Steps0),
        sort(Steps0, Steps),
        rest_boundary(Steps, Ctx, S, Now, End, Rest),
        (   Rest == none -> Lim = End ; Lim is min(End, Rest) ),
        poly_candidates(Items, Ctx, S, Now, End, Steps, Rest, PC),
        (   Steps == [] -> BC = []
        ;   next_boundary(Steps, Now, B1), ( B1 =< End -> BC = [B1] ; BC = [] )
        ),
        (   few_boundaries(Steps, Now, Lim, 4)
        ->  step_scans(Items, Dom, Scans), SC = []
        ;   step_candidates(Items, Dom, Now, Lim, SC, Scans)
        ),
        append([PC, BC, SC], C0),
        sort(C0, Cands),
        Plan = plan(Cands, Scans, Lim, R, Dom, Now)
    ).

wake_run(never, _) :- !, fail.
wake_run(plan(Cands, Scans, Lim, R, Dom, Now), T) :-
    first_true(Cands, Scans, Lim, R, Dom, Now, T).

%   The next candidate after Cur: the next listed one or the next boundary
%   of a scanned model (up to Lim), whichever comes first.
first_true(Cands0, Scans, Lim, R, Dom, Cur, T) :-
    drop_upto(Cands0, Cur, Cands),
    (   Scans == [] -> B = 1.0e300
    ;   next_boundary(Scans, Cur, B0), ( B0 =< Lim -> B = B0 ; B = 1.0e300 )
    ),
    (   Cands = [N0|Rest], N0 =< B -> N = N0, Cands1 = Rest
    ;   B < 1.0e300 -> N = B, Cands1 = Cands
    ),
    (   r_holds(R, Dom, N)
    ->  T = N
    ;   first_true(Cands1, Scans, Lim, R, Dom, N, T)
    ).

drop_upto([X|Xs], Cur, L) :- X =< Cur, !, drop_upto(Xs, Cur, L).
drop_upto(L, _, L).

%   The roots of the polynomial comparisons, exactly as analyse/5 finds
%   them, and the point just after each (after/4 with the gap to the next
%   root or to the end of its segment, as first_holding/6 has it).
poly_candidates(Items, Ctx, S, Now, End, Steps, Rest, Cands) :-
    ctx_opt(Ctx, horizon, H),
    findall(X, ( member(pcmp(C), Items),
                 comparison(C, _, L, R),
                 texpr(Ctx, S, Now, strict, L, TL),
                 texpr(Ctx, S, Now, strict, R, TR),
                 cmp_roots(TL, TR, H, Rs),
                 member(X, Rs) ), Taus0),
    sort(Taus0, Taus),
    findall(X, ( member(Tau, Taus), X is Now + Tau, X =< End ), Ts0),
    sort(Ts0, Ts),
    after_points(Ts, End, Steps, Rest, As),
    append(Ts, As, Cands).

after_points([], _, _, _, []).
after_points([R|Rs], End, Steps, Rest, As) :-
    segment_end(R, End, Steps, Rest, B),
    (   after(R, Rs, B, R1) -> As = [R1|As1] ; As = As1 ),
    after_points(Rs, End, Steps, Rest, As1).

%   The end of the scan's segment that holds R: its first boundary at or
%   after R, or End once every decay is at rest.
segment_end(R, End, Steps, Rest, B) :-
    (   Steps == [] -> B = End
    ;   Rest \== none, R > Rest -> B = End
    ;   Start is R - 1.0e-6,
        boundary_at_or_after(Steps, Start, R, B0),
        B is min(B0, End)
    ).

boundary_at_or_after(Steps, T, R, B) :-
    next_boundary(Steps, T, B0),
    (   B0 < R -> boundary_at_or_after(Steps, B0, R, B) ; B = B0 ).

%   The boundary at which the scan stops because every decay is at rest
%   (at_rest/4, checked at each boundary after the condition), or none
%   (a stepwise model that is no decay, or no rest before End).
rest_boundary([], _, _, _, _, none) :- !.
rest_boundary(Steps, Ctx, S, Now, End, Rest) :-
    (   forall(member(_-M-_-_, Steps), rest_estimate(M, _))
    ->  foldl(max_rest_estimate, Steps, Now, Est),
        (   Est - 3 > End
        ->  Rest = none
        ;   next_boundary(Steps, Now, B1),
            rest_from(Steps, Ctx, S, B1, End, Est, Rest)
        )
    ;   Rest = none
    ).

%   The velocity norm |V0| |D|^k is non-increasing, so the first boundary
%   at rest is found from the estimate: go back while the one before
%   rests too, then forward to the first that rests.
rest_from(Steps, Ctx, S, B1, End, Est, Rest) :-
    Back is max(B1, Est - 3),
    (   Back =:= B1 -> Start = B1
    ;   Prev is Back - 1.0e-6, next_boundary(Steps, Prev, Start0),
        (   Start0 > B1, at_rest(Ctx, Steps, S, Start0)
        ->  Est1 is Est - 8, rest_from_back(Steps, Ctx, S, B1, End, Est1, Start)
        ;   Start = Start0
        )
    ),
    rest_forward(Steps, Ctx, S, Start, End, Rest).

rest_from_back(Steps, Ctx, S, B1, End, Est, Start) :-
    Back is max(B1, Est),
    (   Back =:= B1 -> Start = B1
    ;   Prev is Back - 1.0e-6, next_boundary(Steps, Prev, S0),
        (   S0 > B1, at_rest(Ctx, Steps, S, S0)
        ->  Est1 is Est - 8, rest_from_back(Steps, Ctx, S, B1, End, Est1, Start)
        ;   Start = S0
        )
    ).

rest_forward(Steps, Ctx, S, B, End, Rest) :-
    (   B > End -> Rest = none
    ;   at_rest(Ctx, Steps, S, B) -> Rest = B
    ;   next_boundary(Steps, B, B1),
        rest_forward(Steps, Ctx, S, B1, End, Rest)
    ).

max_rest_estimate(_-M-_-_, A0, A) :- rest_estimate(M, E), A is max(A0, E).

%   When a decay's velocity norm falls below 1e-9 (at_rest/4), roughly;
%   fails for a model that never rests so.
rest_estimate(decay(_, V0, T0, D), E) :-
    number(T0), number(D),
    vec_norm(V0, N),
    (   N < 1.0e-9 -> E = T0
    ;   D =:= 0 -> E is T0 + 1
    ;   abs(D) < 1 -> E is T0 + log(1.0e-9 / N) / log(abs(D))
    ).

%   At most N boundaries up to Lim: checking each is cheaper than
%   finding the roots (a wait for the next cycle).
few_boundaries(Steps, Now, Lim, N) :-
    Steps \== [],
    next_boundary(Steps, Now, B),
    (   B > Lim -> true
    ;   N > 1, N1 is N - 1, few_boundaries(Steps, B, Lim, N1)
    ).

%   Every boundary of every moving model of a stepwise comparison.
step_scans(Items, Dom, Scans) :-
    findall(x-M-Ph-Per, ( member(scmp(Ms, _, _, _), Items), member(M, Ms),
                          ll_kind(Dom, M, steps(Ph, Per)) ), Scans0),
    sort(Scans0, Scans).

%   The candidates of the stepwise comparisons up to Lim: closed form for
%   a comparison over one decaying motion, else every boundary of its
%   moving models (Scans).
step_candidates(Items, Dom, Now, Lim, Cands, Scans) :-
    findall(C-Sc, ( member(scmp(Ms, Op, L, R), Items),
                    step_cmp(Ms, Op, L, R, Dom, Now, Lim, C, Sc) ), Ps),
    pairs_keys_values(Ps, Cs, Ss),
    append(Cs, Cands),
    append(Ss, Scans0),
    sort(Scans0, Scans).

step_cmp([M], Op, L, R, _, Now, Lim, Cands, []) :-
    M = decay(_, _, T0, D),
    number(D), D > 0, D < 1, number(T0),
    memberchk(Op, [<, =<, >, >=]),
    decay_roots(M, L, R, Ss), !,
    findall(X, ( member(Sr, Ss),
                 Arg is 1 - Sr * (1 - D),
                 Arg > 0,
                 Kr is log(Arg) / log(D),
                 Kr < 1.0e15,
                 K0 is floor(Kr),
                 between(-1, 2, Dk),
                 K is K0 + Dk, K >= 1,
                 X is T0 + K,
                 X > Now, X =< Lim ), Cands).
step_cmp(Ms, _, _, _, Dom, _, _, [], Scans) :-
    findall(x-M-Ph-Per, ( member(M, Ms), ll_kind(Dom, M, steps(Ph, Per)) ), Scans).

%   The values of s = (1 - D^k)/(1 - D) where the comparison L op R over
%   the decaying M (position P0 + V0 s) can change: the real roots of the
%   comparison as a polynomial in s (each side may be one of several
%   polynomials where abs, min or max choose, with their switch points).
decay_roots(M, L, R, Ss) :-
    M = decay(_, _, _, D),
    Hs is 1 / (1 - D) + 1,
    s_forms(L, M, FL, [], K1),
    s_forms(R, M, FR, K1, Kinks),
    length(FL, NL), length(FR, NR), NL * NR =< 16,
    catch(findall(X, ( member(TL, FL), member(TR, FR),
                       cmp_roots(TL, TR, Hs, Xs), member(X, Xs) ), Xs1),
          icp_no_poly, fail),
    findall(X, ( member(P, Kinks), poly_roots(P, 0, Hs, Xs), member(X, Xs) ), Xs2),
    append(Xs1, Xs2, Ss).

%   s_forms(+R, +M, -Forms, +Kinks0, -Kinks): the residual R as polynomials
%   in s (p(Coeffs) or v(PX, PY), as texpr/6 has them); fails when R is
%   not one.
s_forms(k(V), _, [F], K, K) :- const(V, F), F \= k(_).
s_forms(m(M1), M, [F], K, K) :-
    M1 == M, M = decay(P0, V0, _, _),
    (   number(P0), number(V0) -> F = p([P0, V0])
    ;   P0 = [X0, Y0], V0 = [VX, VY] -> F = v([X0, VX], [Y0, VY])
    ).
s_forms(l([A, B]), M, Fs, K0, K) :-
    s_forms(A, M, FA, K0, K1), s_forms(B, M, FB, K1, K),
    findall(v(PA, PB), ( member(p(PA), FA), member(p(PB), FB) ), Fs),
    Fs \== [].
s_forms(f(abs, [A], _), M, Fs, K0, K) :- !,
    s_forms(A, M, FA, K0, K1),
    forall(member(F, FA), F = p(_)),
    findall(F, ( member(p(P), FA), ( F = p(P) ; pscale(P, -1, N), F = p(N) ) ), Fs),
    findall(P, member(p(P), FA), Ps),
    append(Ps, K1, K).
s_forms(f(N, [A, B], _), M, Fs, K0, K) :-
    memberchk(N, [min, max]), !,
    s_forms(A, M, FA, K0, K1), s_forms(B, M, FB, K1, K2),
    forall(member(F, FA), F = p(_)), forall(member(F, FB), F = p(_)),
    append(FA, FB, Fs),
    findall(P, ( member(p(PA), FA), member(p(PB), FB), psub(PA, PB, P) ), Ps),
    append(Ps, K2, K).
s_forms(f(N, As, _), M, Fs, K0, K) :-
    length(As, Ar), poly_fn(N, Ar),
    s_forms_args(As, M, FAs, K0, K),
    findall(Ts, maplist(member_of, FAs, Ts), Combos),
    length(Combos, NC), NC =< 16,
    catch(tfn_all(Combos, N, Fs), icp_no_poly, fail).

member_of(L, X) :- member(X, L).

tfn_all([], _, []).
tfn_all([Ts|Tss], N, [T|Fs]) :- tfn(N, Ts, T), tfn_all(Tss, N, Fs).

s_forms_args([], _, [], K, K).
s_forms_args([A|As], M, [F|Fs], K0, K) :-
    s_forms(A, M, F, K0, K1),
    s_forms_args(As, M, Fs, K1, K).

% ---------------------------------------------------------------------------
% analysis: info(PolyEvents, StepModels, Numeric)

analyse(Ctx, S, Now, C, info(Events, Steps, Mixed, Numeric)) :-
    ctx_opt(Ctx, horizon, H),
    catch(( findall(Ev, cond_event(Ctx, S, Now, H, C, Ev), Evs),
            partition_events(Evs, Roots, Steps0, Mixed0, Num) ),
          icp_numeric, ( Roots = [], Steps0 = [], Mixed0 = [], Num = true )),
    sort(Roots, Events),
    sort(Steps0, Steps),
    list_to_set(Mixed0, Mixed),
    Numeric = Num.

partition_events(Evs, Roots, Steps, Mixed, Num) :-
    findall(R, member(root(R), Evs), Roots),
    findall(M, member(steps(M), Evs), Steps),
    findall(L-R, member(mixed(L, R), Evs), Mixed),
    (   memberchk(numeric, Evs) -> Num = true ; Num = false ).

%   cond_event(+Ctx, +S, +Now, +H, +C, -Event) is nondet:
%   root(Tau) | steps(F-Model) | numeric
cond_event(_, _, _, _, C, _) :- var(C), !, throw(icp_numeric).
cond_event(_, _, _, _, true, _) :- !, fail.
cond_event(_, _, _, _, false, _) :- !, fail.
cond_event(Ctx, S, Now, H, and(A, B), E) :- !,
    ( cond_event(Ctx, S, Now, H, A, E) ; cond_event(Ctx, S, Now, H, B, E) ).
cond_event(Ctx, S, Now, H, or(A, B), E) :- !,
    ( cond_event(Ctx, S, Now, H, A, E) ; cond_event(Ctx, S, Now, H, B, E) ).
cond_event(Ctx, S, Now, H, and(L), E) :- !, member(C, L), cond_event(Ctx, S, Now, H, C, E).
cond_event(Ctx, S, Now, H, or(L), E) :- !, member(C, L), cond_event(Ctx, S, Now, H, C, E).
cond_event(Ctx, S, Now, H, L, E) :- is_list(L), !, member(C, L), cond_event(Ctx, S, Now, H, C, E).
cond_event(Ctx, S, Now, H, neg(C), E) :- !, cond_event(Ctx, S, Now, H, C, E).
cond_event(Ctx, S, Now, H, not(C), E) :- !, cond_event(Ctx, S, Now, H, C, E).
cond_event(Ctx, S, Now, H, some(V, D, C), E) :- !,
    eval_value(Ctx, S, D, Dv),
    member(X, Dv), icp_subst(V, X, C, C1),
    cond_event(Ctx, S, Now, H, C1, E).
cond_event(Ctx, S, Now, H, all(V, D, C), E) :- !,
    cond_event(Ctx, S, Now, H, some(V, D, C), E).
cond_event(_, _, _, _, some(_, _), _) :- !, throw(icp_numeric).
cond_event(_, _, _, _, all(_, _), _) :- !, throw(icp_numeric).
cond_event(_, _, _, _, prolog(_), _) :- !, throw(icp_numeric).
cond_event(Ctx, S, Now, H, C, E) :-
    comparison(C, Op, L, R), !,
    comparison_event(Ctx, S, Now, H, Op, L, R, E).
cond_event(Ctx, S, Now, H, C, E) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_def(Dom, C)
    ->  def_body(Ctx, S, C, B),
        cond_event(Ctx, S, Now, H, B, E)
    ;   dom_fluent_kind(Dom, C, Kind)
    ->  (   Kind == cont -> throw(icp_numeric)
        ;   fail      % a discrete fluent does not change with time
        )
    ;   unhandled(cond_event/6, condition, C)
    ).

def_body(Ctx, S, T0, B) :-
    (   atom(T0) -> T = T0
    ;   T0 =.. [N|As0], maplist(eval1(Ctx, S), As0, As), T =.. [N|As]
    ),
    ctx_dom(Ctx, Dom),
    (   Dom:def(T, B) -> true ; throw(icp_numeric) ).

eval1(Ctx, S, E, V) :- once(eval_value(Ctx, S, E, V)).

comparison_event(Ctx, S, Now, H, _Op, L, R, E) :-
    deps(Ctx, S, L-R, Deps),
    (   Deps == []
    ->  fail
    ;   catch(( texpr(Ctx, S, Now, strict, L, TL), texpr(Ctx, S, Now, strict, R, TR) ),
              icp_no_poly, fail)
    ->  cmp_roots(TL, TR, H, Roots),
        member(X, Roots), E = root(X)
    ;   forall(member(D, Deps), D = steps(_))
    ->  member(steps(M), Deps), E = steps(M)
    ;   \+ memberchk(numeric, Deps),
        catch(( texpr(Ctx, S, Now, frozen, L, TL), texpr(Ctx, S, Now, frozen, R, TR),
                cmp_roots(TL, TR, H, _) ),
              icp_no_poly, fail)
    ->  (   E = mixed(L, R)
        ;   member(steps(M), Deps), E = steps(M)
        )
    ;   E = numeric
    ).

%   deps(+Ctx, +S, +Expr, -Deps): time dependences of an expression:
%   clock | steps(F-Model) | poly(F) | numeric
deps(Ctx, S, E, Deps) :-
    findall(D, dep(Ctx, S, E, D), Ds),
    sort(Ds, Deps).

dep(_, _, E, _) :- var(E), !, throw(icp_numeric).
dep(_, _, E, _) :- number(E), !, fail.
dep(_, _, E, _) :- string(E), !, fail.
dep(_, _, now, clock) :- !.
dep(Ctx, S, L, D) :- is_list(L), !, member(X, L), dep(Ctx, S, X, D).
dep(Ctx, S, E, D) :-
    callable(E),
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, E, Kind)
    ->  (   E =.. [_|As], member(A, As), dep(Ctx, S, A, D)
        ;   Kind == cont,
            (   atom(E) -> F = E
            ;   E =.. [N|As0], maplist(eval1(Ctx, S), As0, As1), F =.. [N|As1]
            ),
            (   ground(F) -> true ; throw(icp_numeric) ),
            (   state_raw(Ctx, S, F, M)
            ->  ll_kind(Dom, M, K),
                model_dep(K, F-M, D)
            ;   fail
            )
        )
    ;   dom_is_def(Dom, E)
    ->  (   E =.. [_|As], member(A, As), dep(Ctx, S, A, D)
        ;   def_body(Ctx, S, E, B), body_dep(Ctx, S, B, D)
        )
    ;   E = pproj(_, _)
    ->  throw(icp_numeric)
    ;   compound(E)
    ->  E =.. [_|As], member(A, As), dep(Ctx, S, A, D)
    ).

body_dep(Ctx, S, B, D) :-
    (   is_condition(B) -> throw(icp_numeric) ; dep(Ctx, S, B, D) ).

model_dep(static, _, _) :- !, fail.
model_dep(poly, FM, poly(FM)) :- !.
model_dep(steps(Ph, Per), FM, steps(FM-Ph-Per)) :- !.
model_dep(numeric, _, numeric).

% ---------------------------------------------------------------------------
% polynomial translation: p(Coeffs) in tau = t - Now, v(PX, PY), sq(P), k(V)

texpr(_, _, _, _, E, _) :- var(E), !, throw(icp_no_poly).
texpr(_, _, _, _, E, p([E])) :- number(E), !.
texpr(_, _, Now, _, now, p([Now, 1])) :- !.
texpr(Ctx, S, Now, Frz, [A, B], v(PA, PB)) :- !,
    texpr(Ctx, S, Now, Frz, A, TA), scalar(TA, PA),
    texpr(Ctx, S, Now, Frz, B, TB), scalar(TB, PB).
texpr(Ctx, S, Now, Frz, E, T) :-
    callable(E),
    ctx_dom(Ctx, Dom),
    (   dom_fluent_kind(Dom, E, Kind)
    ->  (   atom(E) -> F = E
        ;   E =.. [N|As0], maplist(eval1(Ctx, S), As0, As1), F =.. [N|As1]
        ),
        (   Kind == cont
        ->  (   state_raw(Ctx, S, F, M) -> true ; throw(icp_no_poly) ),
            model_poly(Dom, M, Now, Frz, T)
        ;   once(eval_value(Ctx, S, F, V)), const(V, T)
        )
    ;   dom_is_def(Dom, E)
    ->  def_body(Ctx, S, E, B),
        (   is_condition(B) -> throw(icp_no_poly) ; true ),
        texpr(Ctx, S, Now, Frz, B, T)
    ;   E =.. [Fn|As], length(As, Ar), poly_fn(Fn, Ar)
    ->  maplist(texpr(Ctx, S, Now, Frz), As, Ts),
        tfn(Fn, Ts, T)
    ;   deps(Ctx, S, E, [])
    ->  once(eval_value(Ctx, S, E, V)), const(V, T)
    ;   throw(icp_no_poly)
    ).

model_poly(_, constant(V), _, _, T) :- !, const(V, T).
model_poly(_, linear(V0, R, T0), Now, _, T) :- !,
    Dt is Now - T0,
    vec_scale(R, Dt, D), vec_add(V0, D, V1),
    (   number(V1) -> T = p([V1, R])
    ;   V1 = [X, Y], R = [RX, RY] -> T = v([X, RX], [Y, RY])
    ;   throw(icp_no_poly)
    ).
model_poly(Dom, M, Now, frozen, T) :-
    ll_kind(Dom, M, steps(_, _)), !,
    ll_value(Dom, M, Now, V),
    const(V, T).
model_poly(_, _, _, _, _) :- throw(icp_no_poly).

const(V, p([V])) :- number(V), !.
const([X, Y], v([X], [Y])) :- number(X), number(Y), !.
const(V, k(V)).

scalar(p(P), P) :- !.
scalar(_, _) :- throw(icp_no_poly).

poly_fn(+, 2). poly_fn(-, 2). poly_fn(-, 1). poly_fn(*, 2). poly_fn(/, 2).
poly_fn(dist, 2). poly_fn(norm, 1). poly_fn(sqrt, 1). poly_fn(dot, 2).
poly_fn(x_of, 1). poly_fn(y_of, 1).

tfn(+, [p(A), p(B)], p(C)) :- !, padd(A, B, C).
tfn(+, [v(A1, A2), v(B1, B2)], v(C1, C2)) :- !, padd(A1, B1, C1), padd(A2, B2, C2).
tfn(-, [p(A), p(B)], p(C)) :- !, psub(A, B, C).
tfn(-, [v(A1, A2), v(B1, B2)], v(C1, C2)) :- !, psub(A1, B1, C1), psub(A2, B2, C2).
tfn(-, [p(A)], p(C)) :- !, pscale(A, -1, C).
tfn(-, [v(A1, A2)], v(C1, C2)) :- !, pscale(A1, -1, C1), pscale(A2, -1, C2).
tfn(*, [p(A), p(B)], p(C)) :- !, pmul(A, B, C).
tfn(*, [p(A), v(B1, B2)], v(C1, C2)) :- !, pmul(A, B1, C1), pmul(A, B2, C2).
tfn(*, [v(B1, B2), p(A)], v(C1, C2)) :- !, pmul(A, B1, C1), pmul(A, B2, C2).
tfn(/, [X, p([D])], T) :- number(D), D =\= 0, !, R is 1/D, tfn(*, [X, p([R])], T).
tfn(dist, [A, B], sq(P)) :- !, tfn(-, [A, B], v(X, Y)), pmul(X, X, XX), pmul(Y, Y, YY), padd(XX, YY, P).
tfn(norm, [v(X, Y)], sq(P)) :- !, pmul(X, X, XX), pmul(Y, Y, YY), padd(XX, YY, P).
tfn(norm, [p(X)], sq(P)) :- !, pmul(X, X, P).
tfn(sqrt, [p(X)], sq(X)) :- !.
tfn(dot, [v(A1, A2), v(B1, B2)], p(P)) :- !, pmul(A1, B1, P1), pmul(A2, B2, P2), padd(P1, P2, P).
tfn(x_of, [v(X, _)], p(X)) :- !.
tfn(y_of, [v(_, Y)], p(Y)) :- !.
tfn(_, _, _) :- throw(icp_no_poly).

padd([], B, B) :- !.
padd(A, [], A) :- !.
padd([A|As], [B|Bs], [C|Cs]) :- C is A + B, padd(As, Bs, Cs).
psub(A, B, C) :- pscale(B, -1, NB), padd(A, NB, C).
%   (Plain recursion, not yall lambdas: these run in every wake-up and an
%   interpreted lambda copies itself at each call.)
pscale([], _, []).
pscale([X|Xs], K, [Y|Ys]) :- Y is X*K, pscale(Xs, K, Ys).
pmul([], _, []) :- !.
pmul([A|As], B, C) :-
    pscale(B, A, AB),
    pmul(As, B, R),
    (   R == [] -> C = AB ; padd(AB, [0|R], C) ).

%   cmp_roots(+L, +R, +H, -Taus): candidate event times in (0, H].
cmp_roots(k(_), _, _, []) :- !.
cmp_roots(_, k(_), _, []) :- !.
cmp_roots(p(A), p(B), H, R) :- !, psub(A, B, F), poly_roots(F, 0, H, R).
cmp_roots(sq(P), p(Q), H, R) :- !, sq_roots(P, Q, H, R).
cmp_roots(p(Q), sq(P), H, R) :- !, sq_roots(P, Q, H, R).
cmp_roots(sq(A), sq(B), H, R) :- !, psub(A, B, F), poly_roots(F, 0, H, R).
cmp_roots(v(A1, A2), v(B1, B2), H, R) :- !,
    psub(A1, B1, F1), psub(A2, B2, F2),
    poly_roots(F1, 0, H, R1), poly_roots(F2, 0, H, R2),
    append(R1, R2, R).
cmp_roots(_, _, _, _) :- throw(icp_no_poly).

sq_roots(P, Q, H, R) :-
    pmul(Q, Q, QQ), psub(P, QQ, F),
    poly_roots(F, 0, H, R1),
    poly_roots(Q, 0, H, R2),
    append(R1, R2, R).

%!  poly_roots(+Coeffs, +Lo, +Hi, -Roots) is det.
%
%   The real roots in (Lo, Hi] of the polynomial sum(Coeffs[i] * x^i),
%   plus the critical points of degree-2 polynomials (touching zeros).
poly_roots(C0, Lo, Hi, Roots) :-
    trim(C0, C),
    length(C, N),
    Deg is N - 1,
    roots_deg(Deg, C, Lo, Hi, R0),
    in_range(R0, Lo, Hi, R1),
    sort(R1, Roots).

trim(C0, C) :-
    reverse(C0, R0),
    max_abs(C0, M),
    Eps is 1.0e-14 * max(M, 1.0e-300),
    drop_small(R0, Eps, R),
    reverse(R, C).

max_abs(L, M) :- max_abs(L, 0, M).
max_abs([], M, M).
max_abs([X|Xs], A0, M) :- A is max(A0, abs(X)), max_abs(Xs, A, M).

in_range([], _, _, []).
in_range([X|Xs], Lo, Hi, R) :-
    (   X > Lo, X =< Hi -> R = [X|R1] ; R = R1 ),
    in_range(Xs, Lo, Hi, R1).

drop_small([X|Xs], Eps, R) :- abs(X) =< Eps, !, drop_small(Xs, Eps, R).
drop_small(L, _, L).

roots_deg(D, _, _, _, []) :- D =< 0, !.
roots_deg(1, [C0, C1], _, _, [X]) :- !, X is -C0 / C1.
roots_deg(2, [C, B, A], _, _, R) :- !,
    Disc is B*B - 4*A*C,
    V is -B / (2*A),
    (   Disc < 0
    ->  R = [V]
    ;   SD is sqrt(Disc),
        (   B >= 0 -> Q is -(B + SD)/2 ; Q is -(B - SD)/2 ),
        (   Q =:= 0
        ->  R = [0.0, V]
        ;   X1 is Q / A, X2 is C / Q, R = [X1, X2, V]
        )
    ).
roots_deg(_, C, Lo, Hi, R) :-
    deriv(C, DC),
    poly_roots(DC, Lo, Hi, Crit),
    append([[Lo], Crit, [Hi]], Pts),
    findall(X, ( nextto(A, B, Pts), bisect_root(C, A, B, X) ), R1),
    append(R1, Crit, R).

deriv([_|Cs], D) :- deriv(Cs, 1, D).
deriv([], _, []).
deriv([C|Cs], I, [D|Ds]) :- D is C*I, I1 is I + 1, deriv(Cs, I1, Ds).

peval(C, X, V) :- peval(C, X, 0, 1, V).
peval([], _, A, _, A).
peval([Ci|Cs], X, A0, P0, V) :- A is A0 + Ci*P0, P is P0*X, peval(Cs, X, A, P, V).

bisect_root(C, A, B, X) :-
    peval(C, A, FA), peval(C, B, FB),
    (   FA =:= 0 -> X = A
    ;   FB =:= 0 -> X = B
    ;   FA * FB < 0 -> bisect(C, A, B, FA, 100, X)
    ).

bisect(_, A, B, _, 0, X) :- !, X is (A + B)/2.
bisect(C, A, B, FA, N, X) :-
    M is (A + B)/2,
    (   ( M =:= A ; M =:= B ) -> X = M
    ;   peval(C, M, FM),
        N1 is N - 1,
        (   FM =:= 0 -> X = M
        ;   FA * FM < 0 -> bisect(C, A, M, FA, N1, X)
        ;   bisect(C, M, B, FM, N1, X)
        )
    ).

% ---------------------------------------------------------------------------
% search

search(info(_, _, _, true), Ctx, C, S, Now, End, T) :- !,
    numeric_search(Ctx, C, S, Now, End, T).
search(info(Roots, Steps, Mixed, false), Ctx, C, S, Now, End, T) :-
    maplist({Now}/[R, X]>>(X is Now + R), Roots, Times),
    segment_search(Times, Steps, Mixed, Ctx, C, S, Now, End, T).

%   Walk time segment by segment: a segment ends at the next cycle boundary
%   of a stepwise model (or at the horizon). Within it the stepwise models
%   are constant, so the candidate times are the polynomial events and the
%   roots of the mixed comparisons with those models frozen.
segment_search(Times, Steps, Mixed, Ctx, C, S, T0, End, T) :-
    next_boundary(Steps, T0, B0),
    B is min(B0, End),
    seg_roots(Mixed, Ctx, S, T0, B, MR),
    include({T0, B}/[X]>>(X > T0, X =< B), Times, TS),
    append(TS, MR, C0),
    sort(C0, Cands),
    (   first_holding(Cands, B, Ctx, C, S, T1)
    ->  T = T1
    ;   B0 =< End
    ->  (   holds_at(Ctx, C, S, B0)
        ->  T = B0
        ;   at_rest(Ctx, Steps, S, B0)
        ->  Times1 = Times,
            segment_search(Times1, [], Mixed, Ctx, C, S, B0, End, T)
        ;   segment_search(Times, Steps, Mixed, Ctx, C, S, B0, End, T)
        )
    ).

seg_roots([], _, _, _, _, []) :- !.
seg_roots(Mixed, Ctx, S, T0, B, Roots) :-
    state_at(S, T0, S0),
    H is B - T0,
    findall(X, ( member(L-R, Mixed),
                 catch(( texpr(Ctx, S0, T0, frozen, L, TL),
                         texpr(Ctx, S0, T0, frozen, R, TR),
                         cmp_roots(TL, TR, H, Rs) ), icp_no_poly, fail),
                 member(Tau, Rs),
                 X is T0 + Tau,
                 X < B ),
            Roots).

first_holding([R|Rs], B, Ctx, C, S, T) :-
    (   holds_at(Ctx, C, S, R)
    ->  T = R
    ;   after(R, Rs, B, R1), holds_at(Ctx, C, S, R1)
    ->  T = R1
    ;   first_holding(Rs, B, Ctx, C, S, T)
    ).


after(R, Rs, B, R1) :-
    D0 is 1.0e-9 * (1 + abs(R)),
    (   Rs = [N|_] -> Gap is min(N, B) - R ; Gap is B - R ),
    (   Gap >= 1.0e300 -> D = D0
    ;   D is min(D0, Gap/2)
    ),
    D > 0,
    R1 is R + D.

next_boundary([], _, 1.0e300).
next_boundary([S|Ss], T, B) :-
    foldl(model_next(T), [S|Ss], 1.0e300, B).

model_next(T, _-_-Ph-Per, B0, B) :-
    K is ceiling((T - Ph) / Per + 1.0e-9),
    B1 is Ph + K * Per,
    (   B1 =< T -> B2 is B1 + Per ; B2 = B1 ),
    B is min(B0, B2).

%   Every decaying model has (practically) stopped: nothing changes any more.
at_rest(Ctx, Steps, _S, T) :-
    ctx_dom(Ctx, Dom),
    forall(member(_-M-_-_, Steps),
           ( M = decay(_, _, _, _),
             ll_velocity(Dom, M, T, V),
             vec_norm(V, N), N < 1.0e-9 )).

holds_at(Ctx, C, S, T) :-
    state_at(S, T, S1),
    once(holds(Ctx, C, S1)).

%   Numeric search: bracket the first false->true change on a grid, then
%   bisect. Between two samples where the condition is false, a margin of
%   one of its comparisons (how far it is from being true) that peaks
%   inside the interval is maximised by golden-section search, so that a
%   window shorter than the grid step is found too.
numeric_search(Ctx, C, S, Now, End, T) :-
    ctx_opt(Ctx, search_step, H0),
    H is max(H0, (End - Now) / 4000),
    findall(M, margin(Ctx, S, C, M), Ms0),
    list_to_set(Ms0, Ms),
    numeric_grid(Ctx, C, S, Ms, Now, H, End, T).

numeric_grid(Ctx, C, S, Ms, A, H, End, T) :-
    A < End,
    B is min(End, A + H),
    (   holds_at(Ctx, C, S, B)
    ->  bisect_time(Ctx, C, S, A, B, 80, T)
    ;   member(M, Ms),
        interior_peak(Ctx, S, M, A, B, P),
        holds_at(Ctx, C, S, P)
    ->  bisect_time(Ctx, C, S, A, P, 80, T)
    ;   numeric_grid(Ctx, C, S, Ms, B, H, End, T)
    ).

%   margin(+Ctx, +S, +C, -Margin): Margin = m(Op, L, R) for a comparison of
%   C (through and/or/neg and definitions).
margin(_, _, C, _) :- var(C), !, fail.
margin(Ctx, S, and(A, B), M) :- !, ( margin(Ctx, S, A, M) ; margin(Ctx, S, B, M) ).
margin(Ctx, S, or(A, B), M) :- !, ( margin(Ctx, S, A, M) ; margin(Ctx, S, B, M) ).
margin(Ctx, S, and(L), M) :- !, is_list(L), member(C, L), margin(Ctx, S, C, M).
margin(Ctx, S, or(L), M) :- !, is_list(L), member(C, L), margin(Ctx, S, C, M).
margin(Ctx, S, L, M) :- is_list(L), !, member(C, L), margin(Ctx, S, C, M).
margin(Ctx, S, neg(C), M) :- !, margin(Ctx, S, C, M0), negate(M0, M).
margin(Ctx, S, not(C), M) :- !, margin(Ctx, S, C, M0), negate(M0, M).
margin(_, _, C, m(Op, L, R)) :- comparison(C, Op, L, R), !, Op \== (\=).
margin(_, _, C, _) :- no_margin(C), !, fail.
margin(Ctx, S, C, M) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_def(Dom, C)
    ->  catch(def_body(Ctx, S, C, B), icp_numeric, fail),
        margin(Ctx, S, B, M)
    ;   dom_fluent_kind(Dom, C, _)
    ->  fail                  % a boolean fluent has no margin
    ;   unhandled(margin/4, condition, C)
    ).

%   Condition operators without a numeric margin.
no_margin(true).
no_margin(false).
no_margin(some(_, _)).
no_margin(some(_, _, _)).
no_margin(all(_, _)).
no_margin(all(_, _, _)).
no_margin(prolog(_)).

negate(m(<, L, R), m(>=, L, R)).
negate(m(=<, L, R), m(>, L, R)).
negate(m(>, L, R), m(=<, L, R)).
negate(m(>=, L, R), m(<, L, R)).
negate(m(=, L, R), m(=, L, R)).

%   The signed margin at T: positive where the comparison holds.
margin_at(Ctx, S, m(Op, L, R), T, V) :-
    state_at(S, T, St),
    catch(( once(eval_value(Ctx, St, L, Lv)), once(eval_value(Ctx, St, R, Rv)) ), _, fail),
    number(Lv), number(Rv),
    (   memberchk(Op, [<, =<]) -> V is Rv - Lv
    ;   memberchk(Op, [>, >=]) -> V is Lv - Rv
    ;   V is -abs(Lv - Rv)
    ).

interior_peak(Ctx, S, M, A, B, P) :-
    Mid is (A + B) / 2,
    margin_at(Ctx, S, M, A, VA),
    margin_at(Ctx, S, M, Mid, VM),
    margin_at(Ctx, S, M, B, VB),
    VM > VA, VM > VB,
    golden(Ctx, S, M, A, B, 40, P).

golden(_, _, _, A, B, 0, P) :- !, P is (A + B) / 2.
golden(Ctx, S, M, A, B, N, P) :-
    G is (sqrt(5) - 1) / 2,
    X1 is B - G * (B - A),
    X2 is A + G * (B - A),
    margin_at(Ctx, S, M, X1, V1),
    margin_at(Ctx, S, M, X2, V2),
    N1 is N - 1,
    (   V1 >= V2 -> golden(Ctx, S, M, A, X2, N1, P)
    ;   golden(Ctx, S, M, X1, B, N1, P)
    ).

bisect_time(_, _, _, A, B, N, B) :- ( N =:= 0 ; B - A < 1.0e-10 ), !.
bisect_time(Ctx, C, S, A, B, N, T) :-
    M is (A + B) / 2,
    N1 is N - 1,
    (   holds_at(Ctx, C, S, M)
    ->  bisect_time(Ctx, C, S, A, M, N1, T)
    ;   bisect_time(Ctx, C, S, M, B, N1, T)
    ).
