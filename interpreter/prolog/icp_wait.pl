:- module(icp_wait,
          [ earliest/4,          % +Ctx, +Cond, +State, -Time
            earliest_any/5,      % +Ctx, +Conds, +State, -Time, -Cond
            poly_roots/4         % +Coeffs, +Lo, +Hi, -Roots
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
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
    state_now(S, Now),
    (   once(holds(Ctx, C, S))
    ->  T = Now
    ;   ctx_opt(Ctx, horizon, H),
        ctx_deadline(Ctx, DL),
        (   DL == none -> End is Now + H ; End is min(Now + H, DL) ),
        End > Now,
        analyse(Ctx, S, Now, C, Info),
        search(Info, Ctx, C, S, Now, End, T)
    ).

%!  earliest_any(+Ctx, +Conds, +S, -T, -C) is semidet.
%
%   The earliest time any of Conds holds, and the first condition
%   (in list order) that holds then.
%   The disjunction is searched first: it stops at the first time any of
%   them holds, which bounds the exact search of each one (a condition that
%   never holds would otherwise be searched to the horizon).
earliest_any(Ctx, Conds, S, T, C) :-
    (   Conds = [_, _|_], earliest(Ctx, or(Conds), S, TOr)
    ->  ctx_deadline(Ctx, DL0),
        (   DL0 == none -> DL = TOr ; DL is min(DL0, TOr) ),
        ctx_with_deadline(Ctx, DL, Ctx1),
        findall(T0-I, ( nth1(I, Conds, C0), earliest(Ctx1, C0, S, T0) ), Ts0),
        (   Ts0 == [] -> Ts = [TOr-0] ; Ts = Ts0 )
    ;   findall(T0-I, ( nth1(I, Conds, C0), earliest(Ctx, C0, S, T0) ), Ts)
    ),
    Ts \== [],
    keysort(Ts, [T-I0|_]),
    (   I0 =:= 0
    ->  state_set_now(S, T, ST),
        once(( nth1(_, Conds, C), once(holds(Ctx, C, ST)) ))
    ;   nth1(I0, Conds, C)
    ).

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
pscale(A, K, B) :- maplist({K}/[X, Y]>>(Y is X*K), A, B).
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
    include({Lo, Hi}/[X]>>(X > Lo, X =< Hi), R0, R1),
    sort(R1, Roots).

trim(C0, C) :-
    reverse(C0, R0),
    max_abs(C0, M),
    Eps is 1.0e-14 * max(M, 1.0e-300),
    drop_small(R0, Eps, R),
    reverse(R, C).

max_abs(L, M) :- foldl([X, A0, A]>>(A is max(A0, abs(X))), L, 0, M).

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

peval(C, X, V) :- foldl([Ci, A0-P0, A-P]>>(A is A0 + Ci*P0, P is P0*X), C, 0-1, V-_).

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
