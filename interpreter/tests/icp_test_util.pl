:- module(icp_test_util,
          [ test_domain/3,        % +Name, +Text, -Dom
            offline_acts/3,       % +Ctx, +Prog, -Acts
            all_offline_acts/3,   % +Ctx, +Prog, -ListOfActs
            timed_steps/4,        % +Ctx, +Prog, -TimedActs, -End
            run_json/5,           % +Dom, +Prog, +Options, -Result, -Events
            approx/2              % +A, +B
          ]).
/** <module> Helpers shared by the interpreter's plunit tests */
:- use_module('../prolog/icpgolog').
:- use_module('../prolog/icp_trans').
:- use_module('../prolog/icp_state').
:- use_module(library(http/json)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  test_domain(+Name, +Text, -Dom) is det.
test_domain(Name, Text, Dom) :-
    icp_load_domain_string(Text, Dom, [file(Name)]).

%!  offline_acts(+Ctx, +P, -Acts) is semidet.
%   The actions of the first off-line execution of P from the initial state.
offline_acts(Ctx, P, Acts) :-
    icp_initial_state(Ctx, S),
    once(icp_offline(Ctx, P, S, run(Steps, _))),
    findall(A, member(act(A), Steps), Acts).

%!  all_offline_acts(+Ctx, +P, -L) is det.
all_offline_acts(Ctx, P, L) :-
    icp_initial_state(Ctx, S),
    findall(Acts, ( icp_offline(Ctx, P, S, run(Steps, _)),
                    findall(A, member(act(A), Steps), Acts) ), L).

%!  timed_steps(+Ctx, +P, -Timed, -End) is det.
%   Run P off-line, committing to the first transition each time, until
%   it is final or blocked: Timed is a list of Time-Action, End is
%   final(T) or blocked(T).
timed_steps(Ctx0, P, Timed, End) :-
    icp_context_offline(Ctx0, Ctx),
    icp_initial_state(Ctx, S),
    timed(Ctx, P, S, 0, Timed, End).

icp_context_offline(Ctx0, Ctx) :- icp_ctx:ctx_with_mode(Ctx0, offline, Ctx).

timed(Ctx, P, S, N, Timed, End) :-
    state_now(S, T),
    (   N > 10000 -> Timed = [], End = limit(T)
    ;   final(Ctx, P, S) -> Timed = [], End = final(T)
    ;   once(offline_step(Ctx, P, S, P1, S1, St))
    ->  (   St = act(A) -> state_now(S1, T1), Timed = [T1-A|Rest]
        ;   Timed = Rest
        ),
        N1 is N + 1,
        timed(Ctx, P1, S1, N1, Rest, End)
    ;   Timed = [], End = blocked(T)
    ).

%!  run_json(+Dom, +P, +Options, -Result, -Events) is det.
%   Run P on-line in the simulated environment, capturing the JSON trace
%   as a list of dicts.
run_json(Dom, P, Options, Result, Events) :-
    new_memory_file(MF),
    open_memory_file(MF, write, Out),
    icp_run_sim(Dom, P, [json(Out)|Options], Result),
    close(Out),
    memory_file_to_string(MF, Str),
    split_string(Str, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    maplist([L, D]>>atom_json_dict(L, D, []), Lines, Events).

%!  approx(+A, +B) is semidet.
approx(A, B) :- abs(A - B) =< 1.0e-6.
