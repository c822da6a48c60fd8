% The lookups that projection repeats at every step, made cheaper without
% changing what they answer (issue 24): one declaration lookup per term in
% expression position (dom_expr_kind/3), the fluents matching a non-ground
% term without listing every key (state_keys_matching/4), a substitution
% that keeps the parts it does not change (icp_subst/4).
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_domain').
:- use_module('../prolog/icp_state').
:- use_module('../prolog/icp_syntax').
:- use_module(icp_test_util).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- begin_tests(speed).

text("
prim_fluent(on(N)) :- member(N, [3, 1, 2]).
prim_fluent(kickable(P)) :- member(P, [me, opp(1), opp(2), them(x)]).
prim_fluent(count). prim_fluent(a). prim_fluent(z).
cont_fluent(ball).
initial_val(on(N), false) :- member(N, [3, 1, 2]).
initial_val(kickable(P), false) :- member(P, [me, opp(1), opp(2), them(x)]).
initial_val(count, 0). initial_val(a, 1). initial_val(z, 2).
initial_ll(ball, constant([0, 0])).
def(ready, count > 0).
def(near(P), kickable(P)).
data_functor(opp/1).
data_functor(them/1).
prim_action(tick). poss(tick, true).
causes_val(tick, count, count + 1, true).
causes_val(tick, kickable(opp(2)), true, true).
").

dom(D) :- text(T), test_domain(speed_dom, T, D).

test(expression_kind_of_each_declaration) :-
    dom(D),
    assertion(dom_expr_kind(D, count, fluent(prim))),
    assertion(dom_expr_kind(D, on(7), fluent(prim))),
    assertion(dom_expr_kind(D, ball, fluent(cont))),
    assertion(dom_expr_kind(D, ready, def)),
    assertion(dom_expr_kind(D, near(me), def)),
    assertion(dom_expr_kind(D, opp(1), data)),
    assertion(\+ dom_expr_kind(D, tick, _)),
    assertion(\+ dom_expr_kind(D, nothing, _)).

test(matching_keys_are_the_filtered_keys_in_order) :-
    dom(D), icp_context(D, [], Ctx), icp_initial_state(Ctx, S0),
    icp_progress(Ctx, S0, tick, S),
    forall(member(F, [on(_), kickable(_), kickable(opp(_)), kickable(them(_)),
                      kickable(opp(3)), count(_), nothing(_, _)]),
           (   state_keys(Ctx, S, Ks),
               include([K]>>( \+ K \= F ), Ks, Want),
               state_keys_matching(Ctx, S, F, Got),
               assertion(Got == Want)
           )),
    state_keys_matching(Ctx, S, kickable(opp(_)), Opps),
    assertion(Opps == [kickable(opp(1)), kickable(opp(2))]),
    assertion(icp_holds(Ctx, kickable(opp(_)), S)),
    assertion(\+ icp_holds(Ctx, kickable(opp(_)), S0)).

test(substitution_keeps_what_it_does_not_change) :-
    T0 = [a(x, [b, c(d)]), while(n < 3, [e, f(y)])],
    icp_subst(z, 1, T0, T1),
    assertion(same_term(T0, T1)),
    icp_subst(y, 1, T0, T2),
    assertion(T2 == [a(x, [b, c(d)]), while(n < 3, [e, f(1)])]),
    T2 = [A2|_], T0 = [A0|_],
    assertion(same_term(A0, A2)),
    icp_subst(V, 2, g(V, h(V), k), T3),
    assertion(T3 == g(2, h(2), k)).

:- end_tests(speed).
