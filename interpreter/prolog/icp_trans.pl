:- module(icp_trans,
          [ trans/6,            % +Ctx, +Prog, +State, -Prog1, -State1, -Step
            final/3,            % +Ctx, +Prog, +State
            wait_conditions/4,  % +Ctx, +Prog, +State, -Conds
            advance/5,          % +Ctx, +Prog, +State, -State1, -Time
            offline_step/6,     % +Ctx, +Prog, +State, -Prog1, -State1, -Step
            possible/3,         % +Ctx, +Action, +State
            run_error/4         % +Ctx, +Prog, +Error0, -Error
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(icp_syntax).
:- use_module(icp_ctx).
:- use_module(icp_domain).
:- use_module(icp_state).
:- use_module(icp_eval).
:- use_module(icp_progress).
:- use_module(icp_wait).
:- use_module(icp_trace, [trace_event/3]).
:- use_module(library(aggregate)).

/** <module> The transition semantics of every construct (docs/LANGUAGE.md section 3)

One single-step semantics in the style of ConGolog's Trans and Final,
shared by on-line execution (icp_online) and off-line projection
(icp_project) and lookahead (`search/1`).

    trans(+Ctx, +P, +S, -P1, -S1, -Step)

Step labels what happened: `act(A)` (a primitive or exogenous action A,
ground, with its expected effects already applied by progression in S1),
`test(C)` (a test or a satisfied waitFor), `print(T)`, and `prob(Pr, Sel)`:
a probabilistic choice whose continuation P1 contains `'$sel'(Sel, P1, P2)`;
the caller binds Sel to `left` (probability Pr) or `right`.

trans/6 never lets time pass: a `waitFor(C)` whose condition is false is
blocked. When a whole program is blocked, advance/5 moves the clock to the
earliest time at which one of the conditions that could unblock it
(wait_conditions/4: waiting conditions, the condition of a blocked
`withCtrl`, interrupt conditions, preconditions of blocked actions, a
flipping `if`/`while` condition) holds; this is how concurrent waits race
and how a withCtrl branch is cut off at the first time its condition
fails. On-line, the environment's clock plays that role. Off-line,
offline_step/6 adds, on backtracking, the time in choices: an `ndet` or
`pi/3` alternative that cannot step now may be chosen ahead so that time
passes to its own wake-up, and a `conc` branch may be held back until the
other one's wake-up.

`if` and `while` conditions are not steps of their own (ConGolog); `?(C)`
is. A sequence whose first element is final steps that element first
on-line (committed execution) and the rest first off-line (projection and
search find short executions of loops first); `search/1` deepens its
bound on the number of steps and, on-line, keeps the plan it found
(`'$plan'/3`) while the state is the one the plan expects. `pconc(P1, P2)` lets P2 step only when P1 has no transition; it is final
when both are. Procedure arguments are passed by name (IndiGolog); action
arguments are evaluated when the action is executed.

trans/6, final/3 and wait_conditions/4 each have one clause per construct
of icp_syntax; a construct that reaches the last clause of one of them
(forgotten there) raises `icp_unhandled_construct(Predicate, Name/Arity)`,
and a term that is neither a construct nor an action or procedure of the
domain raises `existence_error(icp_program, Name/Arity)`.
*/

%!  trans(+Ctx, +P, +S, -P1, -S1, -Step) is nondet.

trans(_, P, _, _, _, _) :- var(P), !, instantiation_error(P).
trans(_, [], _, _, _, _) :- !, fail.
trans(Ctx, [P|Ps], S, P1, S1, St) :- !,
    (   ctx_mode(Ctx, offline),
        ctx_dom(Ctx, Dom),
        final_with_steps(P, Dom, 0)
    ->  % off-line, a final first element is skipped first: a loop ends as
        % soon as the rest can go on, instead of running to max_steps first
        (   final(Ctx, P, S), trans(Ctx, Ps, S, P1, S1, St)
        ;   trans(Ctx, P, S, Q, S1, St), seq(Q, Ps, P1)
        )
    ;   (   trans(Ctx, P, S, Q, S1, St), seq(Q, Ps, P1)
        ;   final(Ctx, P, S), trans(Ctx, Ps, S, P1, S1, St)
        )
    ).
trans(Ctx, ?(C), S, [], S, test(C)) :- !, ctx_silent_step(Ctx, none), holds(Ctx, C, S).
trans(Ctx, waitFor(C), S, [], S, test(C)) :- !, ctx_silent_step(Ctx, none), once(holds(Ctx, C, S)).
trans(Ctx, if(C, A, B), S, P1, S1, St) :- !,
    (   once(holds(Ctx, C, S)) -> trans(Ctx, A, S, P1, S1, St)
    ;   trans(Ctx, B, S, P1, S1, St)
    ).
trans(Ctx, if(C, A), S, P1, S1, St) :- !, trans(Ctx, if(C, A, []), S, P1, S1, St).
trans(Ctx, while(C, P), S, P1, S1, St) :- !,
    once(holds(Ctx, C, S)),
    trans(Ctx, P, S, Q, S1, St),
    seq(Q, [while(C, P)], P1).
trans(Ctx, ndet(A, B), S, P1, S1, St) :- !,
    (   trans(Ctx, A, S, P1, S1, St) ; trans(Ctx, B, S, P1, S1, St) ).
trans(Ctx, pi(V, P), S, P1, S1, St) :- !,
    pi_variable(V),
    icp_subst(V, _, P, P0),
    trans(Ctx, P0, S, P1, S1, St).
trans(Ctx, pi(V, D, P), S, P1, S1, St) :- !,
    pi_variable(V),
    domain_values(Ctx, S, D, Vs),
    member(X, Vs),
    icp_subst(V, X, P, P0),
    trans(Ctx, P0, S, P1, S1, St).
trans(Ctx, star(P), S, P1, S1, St) :- !,
    trans(Ctx, P, S, Q, S1, St),
    seq(Q, [star(P)], P1).
trans(Ctx, withCtrl(C, P), S, withCtrl(C, P1), S1, St) :- !,
    once(holds(Ctx, C, S)),
    trans(Ctx, P, S, P1, S1, St).
trans(Ctx, abortIf(C, P), S, abortIf(C, P1), S1, St) :- !,
    \+ holds(Ctx, C, S),
    trans(Ctx, P, S, P1, S1, St).
trans(Ctx, pconc(L), S, P1, S1, St) :- !,
    nest(pconc, L, P), trans(Ctx, P, S, P1, S1, St).
trans(Ctx, conc(L), S, P1, S1, St) :- !,
    nest(conc, L, P), trans(Ctx, P, S, P1, S1, St).
trans(Ctx, pconc(A, B), S, P1, S1, St) :- !,
    (   trans(Ctx, A, S, A1, S1, St)
    *-> P1 = pconc(A1, B)
    ;   trans(Ctx, B, S, B1, S1, St),
        P1 = pconc(A, B1)
    ).
trans(Ctx, conc(A, B), S, P1, S1, St) :- !,
    (   trans(Ctx, A, S, A1, S1, St), P1 = conc(A1, B)
    ;   trans(Ctx, B, S, B1, S1, St), P1 = conc(A, B1)
    ).
trans(Ctx, prioritized_interrupts(L), S, P1, S1, St) :- !,
    must_be(list, L),
    maplist([I, idle(I)]>>true, L, Cs),
    trans(Ctx, '$pi'(Cs), S, P1, S1, St).
trans(Ctx, '$pi'(Cs), S, '$pi'(Cs1), S1, St) :- !,
    trans_comps(Cs, Ctx, S, Cs1, S1, St).
trans(Ctx, prob(Pr0, A, B), S, '$sel'(Sel, A, B), S, prob(Pr, Sel)) :- !,
    once(eval_value(Ctx, S, Pr0, Pr)),
    (   number(Pr), Pr >= 0, Pr =< 1 -> true
    ;   throw(error(domain_error(probability, Pr), context(prob/3, Pr0)))
    ).
trans(Ctx, '$sel'(Sel, A, B), S, P1, S1, St) :- !,
    (   Sel == left -> trans(Ctx, A, S, P1, S1, St)
    ;   Sel == right -> trans(Ctx, B, S, P1, S1, St)
    ;   instantiation_error(Sel)
    ).
trans(Ctx, search(P), S, P1, S1, St) :- !,
    (   ctx_mode(Ctx, offline)
    ->  % a lookahead inside a lookahead or a projection: no world to follow
        search_step(Ctx, P, S, Q, S1, St, _, _),
        P1 = search(Q)
    ;   online_search(Ctx, start, P, S, P1, S1, St)
    ).
trans(Ctx, '$plan'(P, Exp, Path), S, P1, S1, St) :- !,
    (   \+ state_agrees(S, Exp)
    ->  online_search(Ctx, changed, P, S, P1, S1, St)
    ;   follow_plan(Path, Ctx, P, P, S, P1, S1, St)
    ).
trans(_, print(T), S, [], S, print(T)) :- !.
trans(Ctx, A, S, P1, S1, St) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A)
    ->  trans_action(Ctx, A, S, P1, S1, St)
    ;   dom_is_proc(Dom, A)
    ->  ctx_silent_step(Ctx, A),
        proc_body(Dom, A, Body),
        trans(Ctx, Body, S, P1, S1, St)
    ;   unhandled(trans/6, program, A)
    ).

%   final_with_steps(+P, +Dom, +Depth): P may be final and have a step
%   at once, judged from its form alone (no condition is evaluated; a
%   procedure's body is looked at). Only then does the order of a
%   sequence's two alternatives matter; checking final/3 first at every
%   step cost the fine-grained projections a third more time.
final_with_steps(P, _, _) :- var(P), !.
final_with_steps(_, _, D) :- D > 20, !.
final_with_steps([], _, _) :- !, fail.
final_with_steps(?(_), _, _) :- !, fail.
final_with_steps(waitFor(_), _, _) :- !, fail.
final_with_steps(print(_), _, _) :- !, fail.
final_with_steps(prob(_, _, _), _, _) :- !, fail.
final_with_steps(star(_), _, _) :- !.
final_with_steps(while(_, P), Dom, D) :- !, may_be_final(P, Dom, D).
final_with_steps(if(_, A, B), Dom, D) :- !,
    ( final_with_steps(A, Dom, D) -> true ; final_with_steps(B, Dom, D) ).
final_with_steps(if(_, A), Dom, D) :- !, final_with_steps(A, Dom, D).
final_with_steps([P|Ps], Dom, D) :- !,
    may_be_final(P, Dom, D), may_be_final(Ps, Dom, D),
    ( final_with_steps(P, Dom, D) -> true ; final_with_steps(Ps, Dom, D) ).
final_with_steps(ndet(A, B), Dom, D) :- !,
    ( may_be_final(A, Dom, D) -> true ; may_be_final(B, Dom, D) ).
final_with_steps(conc(A, B), Dom, D) :- !, final_with_steps([A, B], Dom, D).
final_with_steps(pconc(A, B), Dom, D) :- !, final_with_steps([A, B], Dom, D).
final_with_steps(conc(L), Dom, D) :- !, is_list(L), final_with_steps(L, Dom, D).
final_with_steps(pconc(L), Dom, D) :- !, is_list(L), final_with_steps(L, Dom, D).
final_with_steps(pi(_, P), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps(pi(_, _, P), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps(withCtrl(_, P), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps(abortIf(_, P), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps(search(P), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps('$plan'(P, _, _), Dom, D) :- !, final_with_steps(P, Dom, D).
final_with_steps('$sel'(_, A, B), Dom, D) :- !, final_with_steps(ndet(A, B), Dom, D).
final_with_steps('$pi'(_), _, _) :- !.
final_with_steps(P, Dom, D) :- proc_form(P, Dom, D, final_with_steps).

may_be_final(P, _, _) :- var(P), !.
may_be_final(_, _, D) :- D > 20, !.
may_be_final([], _, _) :- !.
may_be_final([P|Ps], Dom, D) :- !, may_be_final(P, Dom, D), may_be_final(Ps, Dom, D).
may_be_final(?(_), _, _) :- !, fail.
may_be_final(waitFor(_), _, _) :- !, fail.
may_be_final(print(_), _, _) :- !, fail.
may_be_final(prob(_, _, _), _, _) :- !, fail.
may_be_final(if(_, A, B), Dom, D) :- !,
    ( may_be_final(A, Dom, D) -> true ; may_be_final(B, Dom, D) ).
may_be_final(ndet(A, B), Dom, D) :- !, may_be_final(if(true, A, B), Dom, D).
may_be_final(conc(A, B), Dom, D) :- !, may_be_final([A, B], Dom, D).
may_be_final(pconc(A, B), Dom, D) :- !, may_be_final([A, B], Dom, D).
may_be_final(conc(L), Dom, D) :- !, is_list(L), may_be_final(L, Dom, D).
may_be_final(pconc(L), Dom, D) :- !, is_list(L), may_be_final(L, Dom, D).
may_be_final(pi(_, P), Dom, D) :- !, may_be_final(P, Dom, D).
may_be_final(pi(_, _, P), Dom, D) :- !, may_be_final(P, Dom, D).
may_be_final(withCtrl(_, P), Dom, D) :- !, may_be_final(P, Dom, D).
may_be_final(search(P), Dom, D) :- !, may_be_final(P, Dom, D).
may_be_final('$plan'(P, _, _), Dom, D) :- !, may_be_final(P, Dom, D).
may_be_final('$sel'(_, A, B), Dom, D) :- !, may_be_final(ndet(A, B), Dom, D).
may_be_final(P, _, _) :-
    (   compound(P) ; atom(P) ), functor(P, N, A),
    memberchk(N/A, [star/1, while/2, if/2, abortIf/2, prioritized_interrupts/1, '$pi'/1]),
    !.
may_be_final(P, Dom, D) :- proc_form(P, Dom, D, may_be_final).

%   An action is never final and has no inner step; a procedure is judged
%   by its body; anything else (malformed) is left to trans/6 and final/3.
proc_form(P, Dom, D, Pred) :-
    (   dom_is_action(Dom, P)
    ->  fail
    ;   dom_is_proc(Dom, P), catch(Dom:proc(P, Body), _, fail)
    ->  D1 is D + 1,
        call(Pred, Body, Dom, D1)
    ;   true
    ).

pi_variable(V) :-
    (   var(V) -> true
    ;   atom(V) -> true
    ;   type_error(icp_variable, V)
    ).

seq(Q, Ps, P) :-
    (   Q == [] -> P = Ps
    ;   Ps == [] -> P = Q
    ;   P = [Q|Ps]
    ).

nest(_, [], []) :- !.
nest(_, [P], P) :- !.
nest(K, [P|Ps], T) :- !, nest(K, Ps, R), T =.. [K, P, R].
nest(K, L, _) :- type_error(list, K-L).

domain_values(Ctx, S, D, Vs) :-
    once(eval_value(Ctx, S, D, Vs)),
    must_be(list, Vs).

proc_body(Dom, A, Body) :-
    (   Dom:proc(A, Body) -> true
    ;   functor(A, N, Ar), existence_error(icp_procedure_instance, N/Ar)
    ).

trans_action(Ctx, A0, S, P1, S1, act(A)) :-
    eval_action(Ctx, S, A0, A),
    possible(Ctx, A, S),
    progress(Ctx, S, A, S1),
    ctx_silent_reset(Ctx),
    ctx_dom(Ctx, Dom),
    (   Dom:ends_when(A, C) -> P1 = waitFor(C) ; P1 = [] ).

%!  possible(+Ctx, +A, +S) is semidet.
%
%   The ground action A is possible in S (an exogenous action without a
%   poss/2 clause is always possible).
possible(Ctx, A, S) :-
    ctx_dom(Ctx, Dom),
    (   clause(Dom:poss(A, _), _)
    ->  Dom:poss(A, C), once(holds(Ctx, C, S)), !
    ;   dom_kind(Dom, A, action(exog))
    ).

trans_comps([C|Cs], Ctx, S, Out, S1, St) :-
    (   trans_comp(C, Ctx, S, C1, S1, St)
    *-> Out = [C1|Cs]
    ;   trans_comps(Cs, Ctx, S, Out1, S1, St),
        Out = [C|Out1]
    ).

trans_comp(idle(I), Ctx, S, run(Q, I), S1, St) :-
    interrupt_parts(I, C, P),
    holds(Ctx, C, S),
    trans(Ctx, P, S, Q, S1, St).
trans_comp(run(B, I), Ctx, S, C1, S1, St) :-
    (   trans(Ctx, B, S, B1, S1, St)
    *-> C1 = run(B1, I)
    ;   final(Ctx, B, S),
        trans_comp(idle(I), Ctx, S, C1, S1, St)
    ).

interrupt_parts(interrupt(C, P), C, P) :- !.
interrupt_parts(interrupt(V, C0, P0), C, P) :- !,
    icp_subst(V, X, C0-P0, C-P), var(X).
interrupt_parts(I, _, _) :- type_error(icp_interrupt, I).

interrupt_cond(interrupt(C, _), C) :- !.
interrupt_cond(interrupt(V, C, _), some(V, C)) :- !.
interrupt_cond(I, _) :- type_error(icp_interrupt, I).

bind_prob(prob(_, Sel), _) :- !, ( Sel = left ; Sel = right ).
bind_prob(_, _).

%   On-line search (docs/LANGUAGE.md section 3): search P from S and take
%   the first step of the plan found. With the option replan(on_change)
%   the rest of the plan is kept, as IndiGolog's followpath does:
%   '$plan'(Rest, Expected, Path) is the program left, the state the plan
%   expects after this step and the plan's further entries
%   e(Step, Program, State). Every search is reported to the trace
%   (`search(Reason, Steps)`, Steps the plan's number of steps or `none`),
%   which is how tests and benchmarks count them.
online_search(Ctx, Reason0, P, S, P1, S1, St) :-
    ctx_opt(Ctx, replan, Replan),
    ( Replan == every_step -> Reason = every_step ; Reason = Reason0 ),
    ctx_with_mode(Ctx, offline, Off),
    (   search_step(Off, P, S, _, S2, _, Path, World)
    ->  World = world(Q, St),       % a prob step's branch is drawn on-line
        S1 = S2,
        plan_steps(Path, N),
        searched(Ctx, S, Reason, N),
        (   Replan == every_step
        ->  P1 = search(Q)
        ;   P1 = '$plan'(Q, S2, Path)
        )
    ;   searched(Ctx, S, Reason, none),
        fail
    ).

searched(Ctx, S, Reason, N) :-
    (   ctx_mode(Ctx, online)
    ->  ctx_sink(Ctx, Sink),
        state_now(S, T),
        trace_event(Sink, T, search(Reason, N))
    ;   true
    ).

%   The number of steps of a plan: its first step and its further
%   entries that are steps (not passages of time).
plan_steps(Path, N) :-
    aggregate_all(count, ( member(e(St, _, _), Path), St \= time(_) ), N0),
    N is N0 + 1.

%   Follow a plan whose expected state holds: a passage of time in it
%   waits in the world (no transition now) until its time has come, and
%   then its program is taken on (a choice it resolved ahead included);
%   a step is taken if the program has that step now, leading to the
%   planned program. Otherwise (the plan's step is not a step of the
%   program now: a prob drawn the other way, a test that no longer holds
%   at the world's clock) or when the plan is over and the program is
%   not final, search again, from P0, the program before the passages of
%   time just taken on (not committed to the choices they resolved).
follow_plan([], Ctx, P0, _, S, P1, S1, St) :-
    online_search(Ctx, plan_end, P0, S, P1, S1, St).
follow_plan([e(time(T), P2, _)|Path], Ctx, P0, _, S, P1, S1, St) :- !,
    time_has_come(S, T),
    follow_plan(Path, Ctx, P0, P2, S, P1, S1, St).
follow_plan([e(St0, P2, S2)|Path], Ctx, P0, P, S, P1, S1, St) :-
    ctx_with_mode(Ctx, offline, Off),   % the order the plan was found in
    (   trans(Off, P, S, Q, S3, St),
        planned(St, St0, Q, P2)
    ->  P1 = '$plan'(Q, S2, Path), S1 = S3
    ;   online_search(Ctx, off_plan, P0, S, P1, S1, St)
    ).

%   A prob step matches whatever the branch (it is drawn after this, in
%   the world: the next step tells whether it is the planned one); other
%   steps bind what the plan bound.
planned(prob(Pr, Sel), St0, Q, P2) :- !,
    \+ \+ ( prob(Pr, Sel) = St0, Q = P2 ).
planned(St, St, P2, P2).

%   The clock has reached T (up to rounding: the environment is asked
%   to wait T - now).
time_has_come(S, T) :-
    state_now(S, Now),
    Now >= T - 1.0e-9 * max(1.0, abs(T)).

%!  search_step(+Ctx, +P, +S, -P1, -S1, -Step, -Path, -World) is semidet.
%
%   The first step of P (in the off-line order) after which an off-line
%   execution of the rest completes, by iterative deepening on the number
%   of steps (bounds 2, 4, 8, ..., max_steps), so the step of a short
%   execution is found first: a depth-first search bounded by max_steps
%   only dove into the first unbounded loop (two concurrent loops and a
%   test: exponential in max_steps), and a step that leads nowhere was
%   explored to that depth before the next one was tried. A bound is
%   deepened only if some branch was cut off by it (Cut), so a search
%   without any execution ends once every branch has ended. Path is the
%   rest of the execution found (e(Step, Program, State) after each
%   further step or passage of time); World is world(P1', Step') with a
%   prob step's selector left unbound in both, for the world to draw
%   (the plan's own choice is in P1 and Step).
search_step(Ctx, P, S, P1, S1, St, Path, World) :-
    ctx_opt(Ctx, max_steps, Max),
    B is min(2, Max),
    search_step(Ctx, P, S, B, Max, P1, S1, St, Path, World).

search_step(Ctx, P, S, B, Max, P1, S1, St, Path, World) :-
    Cut = cut(false),
    (   trans(Ctx, P, S, Q, S2, St0),
        unbound_draw(St0, Q, World0),
        bind_prob(St0, Q),
        completes_within(Ctx, Q, S2, 1, B, Cut, Path0)
    ->  P1 = Q, S1 = S2, St = St0, Path = Path0, World = World0
    ;   arg(1, Cut, true),
        B < Max
    ->  B1 is min(Max, B * 2),
        search_step(Ctx, P, S, B1, Max, P1, S1, St, Path, World)
    ).

unbound_draw(prob(Pr, Sel), Q, world(Q1, prob(Pr, Sel1))) :- var(Sel), !,
    icp_subst(Sel, Sel1, Q, Q1).
unbound_draw(St, Q, world(Q, St)).

completes_within(Ctx, P, S, N, B, Cut, Path) :-
    (   N >= B
    ->  nb_setarg(1, Cut, true),
        fail
    ;   ctx_memory_check(Ctx),
        (   final(Ctx, P, S)
        ->  Path = []
        ;   offline_step(Ctx, P, S, P1, S1, St),
            bind_prob(St, P1),
            N1 is N + 1,
            Path = [e(St, P1, S1)|Path1],
            completes_within(Ctx, P1, S1, N1, B, Cut, Path1)
        )
    ).

%!  offline_step(+Ctx, +P, +S, -P1, -S1, -Step) is nondet.
%
%   A transition, or, if there is none, the passage of time to the
%   earliest moment something can happen (`Step = time(T)`). Then, on
%   backtracking, time in choices (docs/LANGUAGE.md section 4): an
%   alternative of an `ndet` or a `pi/3`, blocked now, is chosen ahead of
%   its first step and time passes to the resolved program's earliest
%   wake-up; a branch of a `conc` is held back until the wake-up of the
%   other, blocked one. These delays are tried in the order of their
%   times, after the earliest wake-up (or now, if there were
%   transitions): only the earliest wake-up used to be tried, so an
%   alternative that would succeed after waiting longer never was.
offline_step(Ctx, P, S, P1, S1, St) :-
    (   trans(Ctx, P, S, P1, S1, St)
    *-> true
    ;   advance(Ctx, P, S, S2, T),
        (   P1 = P, S1 = S2, St = time(T)
        ;   choice_delay(Ctx, P, S, T, P1, S1, St)
        )
    ).
offline_step(Ctx, P, S, P1, S1, St) :-
    ctx_dom(Ctx, Dom),
    has_choice(P, Dom, 0),          % from its form: most programs have none
    once(trans(Ctx, P, S, _, _, _)),   % the transitions above were tried
    state_now(S, Now),
    choice_delay(Ctx, P, S, Now, P1, S1, St).

choice_delay(Ctx, P, S, Min, P1, S1, time(T)) :-
    ctx_dom(Ctx, Dom),
    has_choice(P, Dom, 0),
    findall(T0-(Q-S0),
            ( resolve_choice(P, Ctx, S, 0, Q),
              advance(Ctx, Q, S, S0, T0),
              T0 > Min ),
            Ds0),
    keysort(Ds0, Ds),                    % stable: program order among equal times
    member(T-(P1-S1), Ds).

%   has_choice(+P, +Dom, +Depth): an ndet, a pi/3 or a conc occurs in P
%   or in the bodies of the procedures it calls (no condition evaluated).
has_choice(P, _, _) :- var(P), !, fail.
has_choice(_, _, D) :- D > 20, !.
has_choice(ndet(_, _), _, _) :- !.
has_choice(pi(_, _, _), _, _) :- !.
has_choice(conc(_, _), _, _) :- !.
has_choice(conc(_), _, _) :- !.
has_choice('$plan'(_, _, _), _, _) :- !, fail.    % its own lookahead (and states)
has_choice(P, Dom, D) :-
    (   atom(P) ; compound(P) ),
    (   dom_is_action(Dom, P)
    ->  fail
    ;   dom_is_proc(Dom, P)
    ->  catch(Dom:proc(P, Body), _, fail),
        D1 is D + 1,
        has_choice(Body, Dom, D1)
    ;   compound(P),
        \+ P = ?(_), \+ P = waitFor(_), \+ P = print(_),
        arg(_, P, A),
        has_choice(A, Dom, D)
    ),
    !.

%   resolve_choice(+P, +Ctx, +S, +Depth, -Q): P with one choice at its
%   front resolved ahead of its first step: an alternative of an ndet or
%   pi/3 that has no transition now, or a conc branch held back
%   (withCtrl(now >= T, B)) until T, the wake-up of the other branch that
%   has no transition now. Prioritized constructs (pconc's order,
%   interrupts) are left alone, but choices inside pconc's parts count.
resolve_choice(P, _, _, _, _) :- var(P), !, fail.
resolve_choice(_, _, _, D, _) :- D > 60, !, fail.
resolve_choice([], _, _, _, _) :- !, fail.
resolve_choice([P|Ps], Ctx, S, D, Q) :- !,
    (   resolve_choice(P, Ctx, S, D, P1), Q = [P1|Ps]
    ;   final(Ctx, P, S), resolve_choice(Ps, Ctx, S, D, Q)
    ).
resolve_choice(ndet(A, B), Ctx, S, _, Q) :- !,
    ( Q = A ; Q = B ),
    \+ trans(Ctx, Q, S, _, _, _).
resolve_choice(pi(V, Dm, P), Ctx, S, _, Q) :- !,
    pi_variable(V),
    domain_values(Ctx, S, Dm, Vs),
    member(X, Vs),
    icp_subst(V, X, P, Q),
    \+ trans(Ctx, Q, S, _, _, _).
resolve_choice(pi(V, P), Ctx, S, D, Q) :- !,
    pi_variable(V),
    icp_subst(V, _, P, P0),
    resolve_choice(P0, Ctx, S, D, Q).
resolve_choice(conc(L), Ctx, S, D, Q) :- !, nest(conc, L, P), resolve_choice(P, Ctx, S, D, Q).
resolve_choice(pconc(L), Ctx, S, D, Q) :- !, nest(pconc, L, P), resolve_choice(P, Ctx, S, D, Q).
resolve_choice(conc(A, B), Ctx, S, D, Q) :- !,
    (   resolve_choice(A, Ctx, S, D, A1), Q = conc(A1, B)
    ;   resolve_choice(B, Ctx, S, D, B1), Q = conc(A, B1)
    ;   hold_back(A, B, Ctx, S, A1), Q = conc(A1, B)
    ;   hold_back(B, A, Ctx, S, B1), Q = conc(A, B1)
    ).
resolve_choice(pconc(A, B), Ctx, S, D, Q) :- !,
    (   resolve_choice(A, Ctx, S, D, A1), Q = pconc(A1, B)
    ;   resolve_choice(B, Ctx, S, D, B1), Q = pconc(A, B1)
    ).
resolve_choice(withCtrl(C, P), Ctx, S, D, withCtrl(C, Q)) :- !, resolve_choice(P, Ctx, S, D, Q).
resolve_choice(abortIf(C, P), Ctx, S, D, abortIf(C, Q)) :- !, resolve_choice(P, Ctx, S, D, Q).
resolve_choice(if(C, A, B), Ctx, S, D, Q) :- !,
    (   once(holds(Ctx, C, S))
    ->  resolve_choice(A, Ctx, S, D, A1), Q = if(C, A1, B)
    ;   resolve_choice(B, Ctx, S, D, B1), Q = if(C, A, B1)
    ).
resolve_choice(if(C, A), Ctx, S, D, Q) :- !, resolve_choice(if(C, A, []), Ctx, S, D, Q).
%   one iteration resolved; its condition is still checked at its first step
resolve_choice(while(C, P), Ctx, S, D, if(C, [Q, while(C, P)], [])) :- !,
    once(holds(Ctx, C, S)),
    resolve_choice(P, Ctx, S, D, Q).
resolve_choice(star(P), Ctx, S, D, [Q, star(P)]) :- !, resolve_choice(P, Ctx, S, D, Q).
resolve_choice('$sel'(Sel, A, B), Ctx, S, D, Q) :- !,
    (   Sel == left -> resolve_choice(A, Ctx, S, D, Q) ; resolve_choice(B, Ctx, S, D, Q) ).
resolve_choice(?(_), _, _, _, _) :- !, fail.
resolve_choice(waitFor(_), _, _, _, _) :- !, fail.
resolve_choice(print(_), _, _, _, _) :- !, fail.
resolve_choice(prob(_, _, _), _, _, _, _) :- !, fail.
resolve_choice(search(_), _, _, _, _) :- !, fail.          % its own lookahead
resolve_choice('$plan'(_, _, _), _, _, _, _) :- !, fail.
resolve_choice(prioritized_interrupts(_), _, _, _, _) :- !, fail.
resolve_choice('$pi'(_), _, _, _, _) :- !, fail.
resolve_choice(A, Ctx, S, D, Q) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A)
    ->  fail
    ;   dom_is_proc(Dom, A)
    ->  proc_body(Dom, A, Body),
        D1 is D + 1,
        resolve_choice(Body, Ctx, S, D1, Q)
    ;   unhandled(resolve_choice/5, program, A)
    ).

%   B held back until T, the wake-up of Other, which cannot step now; only
%   when B could step before T (else holding it back changes nothing).
hold_back(B, Other, Ctx, S, withCtrl(now >= T, B)) :-
    \+ trans(Ctx, Other, S, _, _, _),
    advance(Ctx, Other, S, _, T),
    (   trans(Ctx, B, S, _, _, _) -> true
    ;   advance(Ctx, B, S, _, TB), TB < T
    ).

%!  final(+Ctx, +P, +S) is semidet.

final(_, P, _) :- var(P), !, instantiation_error(P).
final(_, [], _) :- !.
final(Ctx, [P|Ps], S) :- !, final(Ctx, P, S), final(Ctx, Ps, S).
final(_, ?(_), _) :- !, fail.
final(_, waitFor(_), _) :- !, fail.
final(Ctx, if(C, A, B), S) :- !,
    (   once(holds(Ctx, C, S)) -> final(Ctx, A, S) ; final(Ctx, B, S) ).
final(Ctx, if(C, A), S) :- !, final(Ctx, if(C, A, []), S).
final(Ctx, while(C, P), S) :- !,
    (   \+ holds(Ctx, C, S) -> true ; final(Ctx, P, S) ).
final(Ctx, ndet(A, B), S) :- !, ( final(Ctx, A, S) -> true ; final(Ctx, B, S) ).
final(Ctx, pi(V, P), S) :- !, icp_subst(V, _, P, P0), final(Ctx, P0, S), !.
final(Ctx, pi(V, D, P), S) :- !,
    domain_values(Ctx, S, D, Vs),
    member(X, Vs), icp_subst(V, X, P, P0), final(Ctx, P0, S), !.
final(_, star(_), _) :- !.
final(Ctx, withCtrl(_, P), S) :- !, final(Ctx, P, S).
final(Ctx, abortIf(C, P), S) :- !, ( once(holds(Ctx, C, S)) -> true ; final(Ctx, P, S) ).
final(Ctx, pconc(L), S) :- !, nest(pconc, L, P), final(Ctx, P, S).
final(Ctx, conc(L), S) :- !, nest(conc, L, P), final(Ctx, P, S).
final(Ctx, pconc(A, B), S) :- !, final(Ctx, A, S), final(Ctx, B, S).
final(Ctx, conc(A, B), S) :- !, final(Ctx, A, S), final(Ctx, B, S).
final(Ctx, prioritized_interrupts(L), S) :- !,
    maplist([I, idle(I)]>>true, L, Cs),
    final(Ctx, '$pi'(Cs), S).
final(Ctx, '$pi'(Cs), S) :- !,
    forall(member(C, Cs), comp_final(C, Ctx, S)).
final(_, prob(_, _, _), _) :- !, fail.
final(Ctx, '$sel'(Sel, A, B), S) :- !,
    (   Sel == left -> final(Ctx, A, S) ; final(Ctx, B, S) ).
final(Ctx, search(P), S) :- !, final(Ctx, P, S).
final(Ctx, '$plan'(P, _, _), S) :- !, final(Ctx, P, S).
final(_, print(_), _) :- !, fail.
final(Ctx, A, S) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A)
    ->  fail
    ;   dom_is_proc(Dom, A)
    ->  ctx_silent_step(Ctx, A),
        proc_body(Dom, A, Body),
        final(Ctx, Body, S)
    ;   unhandled(final/3, program, A)
    ).

comp_final(idle(I), Ctx, S) :-
    interrupt_cond(I, C),
    \+ holds(Ctx, C, S).
comp_final(run(B, I), Ctx, S) :-
    final(Ctx, B, S),
    comp_final(idle(I), Ctx, S).

%!  wait_conditions(+Ctx, +P, +S, -Conds) is det.
%
%   The conditions whose becoming true could unblock P.
wait_conditions(Ctx, P, S, Conds) :-
    findall(C, wait_cond(P, Ctx, S, 0, C), Conds0),
    list_to_set_variant(Conds0, Conds).

list_to_set_variant([], []).
list_to_set_variant([C|Cs], [C|R]) :-
    exclude(=@=(C), Cs, Cs1),
    list_to_set_variant(Cs1, R).

wait_cond(P, _, _, _, _) :- var(P), !, fail.
wait_cond(_, _, _, D, _) :- D > 60, !, fail.
wait_cond([], _, _, _, _) :- !, fail.
wait_cond([P|Ps], Ctx, S, D, C) :- !,
    (   wait_cond(P, Ctx, S, D, C)
    ;   final(Ctx, P, S), wait_cond(Ps, Ctx, S, D, C)
    ).
wait_cond(waitFor(C), _, _, _, C) :- !.
wait_cond(?(_), _, _, _, _) :- !, fail.
wait_cond(print(_), _, _, _, _) :- !, fail.
wait_cond(prob(_, _, _), _, _, _, _) :- !, fail.
wait_cond(if(C, A, B), Ctx, S, D, W) :- !,
    (   once(holds(Ctx, C, S))
    ->  ( wait_cond(A, Ctx, S, D, W) ; W = neg(C) )
    ;   ( wait_cond(B, Ctx, S, D, W) ; W = C )
    ).
wait_cond(if(C, A), Ctx, S, D, W) :- !, wait_cond(if(C, A, []), Ctx, S, D, W).
wait_cond(while(C, P), Ctx, S, D, W) :- !,
    once(holds(Ctx, C, S)),
    ( wait_cond(P, Ctx, S, D, W) ; W = neg(C) ).
wait_cond(withCtrl(C, P), Ctx, S, D, W) :- !,
    (   once(holds(Ctx, C, S))
    ->  wait_cond(P, Ctx, S, D, W0), W = and(C, W0)
    ;   W = C
    ).
wait_cond(abortIf(C, P), Ctx, S, D, W) :- !,
    \+ holds(Ctx, C, S),
    ( wait_cond(P, Ctx, S, D, W) ; W = C ).
wait_cond(ndet(A, B), Ctx, S, D, W) :- !,
    ( wait_cond(A, Ctx, S, D, W) ; wait_cond(B, Ctx, S, D, W) ).
wait_cond(conc(A, B), Ctx, S, D, W) :- !,
    ( wait_cond(A, Ctx, S, D, W) ; wait_cond(B, Ctx, S, D, W) ).
wait_cond(pconc(A, B), Ctx, S, D, W) :- !,
    ( wait_cond(A, Ctx, S, D, W) ; wait_cond(B, Ctx, S, D, W) ).
wait_cond(pconc(L), Ctx, S, D, W) :- !, nest(pconc, L, P), wait_cond(P, Ctx, S, D, W).
wait_cond(conc(L), Ctx, S, D, W) :- !, nest(conc, L, P), wait_cond(P, Ctx, S, D, W).
wait_cond(pi(V, P), Ctx, S, D, W) :- !, icp_subst(V, _, P, P0), wait_cond(P0, Ctx, S, D, W).
wait_cond(pi(V, Dm, P), Ctx, S, D, W) :- !,
    domain_values(Ctx, S, Dm, Vs), member(X, Vs),
    icp_subst(V, X, P, P0), wait_cond(P0, Ctx, S, D, W).
wait_cond(star(P), Ctx, S, D, W) :- !, wait_cond(P, Ctx, S, D, W).
wait_cond(search(P), Ctx, S, D, W) :- !, wait_cond(P, Ctx, S, D, W).
%   A plan that waits until T wakes up when its program would (T is the
%   earliest of those, or a later one a choice waits for: woken earlier,
%   it waits again)
wait_cond('$plan'(P, _, _), Ctx, S, D, W) :- !, wait_cond(P, Ctx, S, D, W).
wait_cond('$sel'(Sel, A, B), Ctx, S, D, W) :- !,
    (   Sel == left -> wait_cond(A, Ctx, S, D, W) ; wait_cond(B, Ctx, S, D, W) ).
wait_cond(prioritized_interrupts(L), Ctx, S, D, W) :- !,
    maplist([I, idle(I)]>>true, L, Cs),
    wait_cond('$pi'(Cs), Ctx, S, D, W).
wait_cond('$pi'(Cs), Ctx, S, D, W) :- !,
    member(C, Cs),
    (   C = idle(I) -> idle_wait_cond(I, Ctx, S, D, W)
    ;   C = run(B, I),
        (   wait_cond(B, Ctx, S, D, W)
        ;   final(Ctx, B, S), idle_wait_cond(I, Ctx, S, D, W)
        )
    ).
wait_cond(A, Ctx, S, D, W) :-
    ctx_dom(Ctx, Dom),
    (   dom_is_action(Dom, A)
    ->  catch(eval_action(Ctx, S, A, Ag), _, fail),
        clause(Dom:poss(Ag, _), _),
        Dom:poss(Ag, W), !
    ;   dom_is_proc(Dom, A)
    ->  proc_body(Dom, A, Body),
        D1 is D + 1,
        wait_cond(Body, Ctx, S, D1, W)
    ;   unhandled(wait_conditions/4, program, A)
    ).

%   An idle interrupt waits for its condition; when the condition holds
%   but the body cannot step yet, for the body's own wake-ups under each
%   binding that makes the condition true, conjoined with it (the
%   interrupt fires only while its condition holds), and for the
%   condition to end (the interrupts may then be final). Without them
%   such an interrupt had no wake-up at all: blocked for good in
%   projection, polled on-line.
idle_wait_cond(I, Ctx, S, D, W) :-
    interrupt_cond(I, C0),
    (   \+ holds(Ctx, C0, S)
    ->  W = C0
    ;   (   W = neg(C0)
        ;   interrupt_parts(I, C, P),
            holds(Ctx, C, S),
            wait_cond(P, Ctx, S, D, W0),
            W = and(C, W0)
        )
    ).

%!  advance(+Ctx, +P, +S, -S1, -T) is semidet.
%
%   Let time pass to the earliest T > now at which a currently false
%   condition of wait_conditions/4 holds. Fails if there is none within
%   the horizon (the program is blocked for good).
advance(Ctx, P, S, S1, T) :-
    wait_conditions(Ctx, P, S, Conds),
    earliest_unheld(Ctx, Conds, S, T),
    state_now(S, Now),
    T > Now,
    ctx_silent_reset(Ctx),
    state_set_now(S, T, S1).

%!  run_error(+Ctx, +P, +E0, -E) is det.
%
%   The run-time error E0, raised while P was stepped or projected, as an
%   error naming the procedure expanded last and the construct, action or
%   condition at the front of P: `icp_run_error(Proc, Focus, Formal,
%   Message)`. A Prolog error's context (`=../2`, `atom_length/2`) is
%   dropped: it names a predicate of the interpreter or of a prolog/1
%   escape, not where the program is. Errors that already say where they
%   come from (budgets, rejected programs) are kept.
run_error(_, _, E, E) :-
    E = error(Formal, _), nonvar(Formal),
    ( Formal = icp_budget(_, _, _) ; Formal = icp_program_invalid(_, _)
    ; Formal = icp_run_error(_, _, _, _) ; Formal = icp_domain_invalid(_, _) ), !.
run_error(Ctx, P, E0, error(icp_run_error(Proc, Focus, Formal, Msg), _)) :-
    ctx_current_proc(Ctx, Proc),
    ctx_dom(Ctx, Dom),
    catch(front(Dom, P, 0, Focus), _, Focus = P),
    (   E0 = error(Formal, Context)
    ->  (   nonvar(Context), Context = context(_, M), nonvar(M) -> Msg = M ; Msg = none )
    ;   Formal = E0, Msg = none
    ).

%   The front of a program: the first thing it would step (through
%   procedure calls), with the programs inside it shortened to `...`.
front(Dom, P, D, F) :-
    focus(P, F0),
    (   D < 20, callable(F0), dom_is_proc(Dom, F0), Dom:proc(F0, Body)
    ->  D1 is D + 1, front(Dom, Body, D1, F)
    ;   F = F0
    ).

focus(P, P) :- var(P), !.
focus(projection(P), projection(P)) :- !.
focus([H|_], F) :- !, focus(H, F).
focus(conc(A, _), F) :- !, focus(A, F).
focus(pconc(A, _), F) :- !, focus(A, F).
focus(conc([A|_]), F) :- !, focus(A, F).
focus(pconc([A|_]), F) :- !, focus(A, F).
focus('$sel'(_, A, _), F) :- !, focus(A, F).
focus(search(P), F) :- !, focus(P, F).
focus('$plan'(P, _, _), F) :- !, focus(P, F).
focus('$pi'(_), prioritized_interrupts('...')) :- !.
focus(if(C, _, _), if(C, '...', '...')) :- !.
focus(if(C, _), if(C, '...')) :- !.
focus(while(C, _), while(C, '...')) :- !.
focus(withCtrl(C, P), withCtrl(C, F)) :- !, focus(P, F).
focus(abortIf(C, P), abortIf(C, F)) :- !, focus(P, F).
focus(ndet(_, _), ndet('...', '...')) :- !.
focus(star(_), star('...')) :- !.
focus(pi(V, _), pi(V, '...')) :- !.
focus(pi(V, D, _), pi(V, D, '...')) :- !.
focus(prob(Pr, _, _), prob(Pr, '...', '...')) :- !.
focus(prioritized_interrupts(_), prioritized_interrupts('...')) :- !.
focus(P, P).

:- multifile prolog:message//1.

prolog:message(error(icp_run_error(Proc, Focus, Formal, Msg), _)) -->
    [ 'ICPGolog run-time error in procedure ~q at ~q: '-[Proc, Focus] ],
    '$messages':translate_message(error(Formal, _)),
    (   { Msg == none } -> [] ; [ ' (~w)'-[Msg] ] ).
