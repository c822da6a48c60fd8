/*  A seeded variant of the double-pass situation (scripts/run_batch --perturb).

    usage: swipl runner/perturb_scenario.pl --seed N --perturb METRES
                 --out FILE [--base FILE]

    Reads the base scenario (default sim/scenarios/double_pass.json) and
    writes a variant of it, the same for the same seed:

      - the ball holder (left 2, with the ball at its feet), its partner
        (left 3) and the opponent in front (right 5) each moved by at most
        METRES, uniformly in the disc;
      - the opponent's behaviour drawn from the server's bot types: the
        shipped pressing interceptor, an interceptor that does not press,
        a marker of the ball holder, a blocker of the ball–goal line, one
        that drops into the space behind it, one that stands;
      - 0, 1 or 2 extra opponents near the receiving area or the space
        behind, each with a behaviour of its own;
      - end conditions for a suite: a goal, or the ball holder controlling
        the ball again after its partner had it at least 5 m ahead of where
        it started (a double pass, outcome `controlled`), end the run well;
        an opponent with the ball, the ball out of play, or the cycle limit
        (150) end it otherwise. What else a run achieved (a completed direct
        pass, the ball kept) report.pl reads from the game log;
      - the synchronous server waits up to 4 s a cycle for the agents
        (the bodies' lockstep, 3 s): a run does not depend on how fast
        the machine deliberates (decision latency is a benchmark).

    The description field says what was drawn.
*/
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(http/json)).

:- initialization(main, main).

main(Argv) :-
    Spec = [ [opt(seed), type(integer), default(1), longflags([seed])],
             [opt(perturb), type(atom), default('4'), longflags([perturb])],
             [opt(out), type(atom), default(''), longflags([out])],
             [opt(base), type(atom), default(''), longflags([base])] ],
    catch(opt_parse(Spec, Argv, Opts, _), E, (print_message(error, E), halt(2))),
    option(seed(Seed), Opts), option(perturb(MA), Opts), atom_number(MA, M),
    option(out(Out), Opts), option(base(Base0), Opts),
    (   Out == '' -> format(user_error, "perturb_scenario: --out is required~n", []), halt(2) ; true ),
    (   Base0 == '' -> root_file('sim/scenarios/double_pass.json', Base) ; Base = Base0 ),
    setup_call_cleanup(open(Base, read, In), json_read_dict(In, S0), close(In)),
    variant(S0, Seed, M, S),
    setup_call_cleanup(open(Out, write, O),
                       ( json_write_dict(O, S, [width(100)]), nl(O) ),
                       close(O)),
    halt(0).

root_file(Rel, Abs) :-
    source_file(main(_), F), file_directory_name(F, D),
    atomic_list_concat([D, '/../', Rel], A0),
    absolute_file_name(A0, Abs).

%!  variant(+Base:dict, +Seed, +Metres, -Scenario:dict) is det.
variant(S0, Seed, M, S) :-
    set_random(seed(Seed)),
    Left0 = S0.teams.left.players,
    Right0 = S0.teams.right.players,
    member(H0, Left0), H0.unum == 2,
    member(P0, Left0), P0.unum == 3,
    member(O0, Right0), O0.unum == 5,
    exclude([X]>>get_dict(unum, X, 5), Right0, Keep),
    jitter(M, H0.pos, HPos),
    jitter(M, P0.pos, PPos),
    jitter(M, O0.pos, OPos),
    S0.ball.pos = [BX0, BY0], H0.pos = [HX0, HY0],
    HPos = [HX, HY],
    BX is HX + (BX0 - HX0), BY is HY + (BY0 - HY0),
    H = H0.put(pos, HPos),
    P = P0.put(pos, PPos),
    behaviour(OPos, HPos, PPos, OBot, OName),
    O = O0.put(_{pos:OPos, bot:OBot}),
    random_between(0, 2, NExtra),
    findall(I, between(1, NExtra, I), Is),
    maplist(extra_opponent(HPos, PPos, OPos), Is, Extras, ENames),
    append([Keep, [O], Extras], Right),
    Min is HX + 5.0,
    End = [ _{type:goal},
            _{type:controlled, player:[l, 2], after_touch_by:[l, 3],
              region:_{x_min:Min}, outcome:controlled},
            _{type:intercepted, team:r, outcome:intercepted},
            _{type:play_mode,
              modes:[kick_in_l, kick_in_r, corner_kick_l, corner_kick_r,
                     goal_kick_l, goal_kick_r, free_kick_r],
              outcome:ball_out} ],
    ( ENames == [] -> EN = none ; atomic_list_concat(ENames, ', ', EN) ),
    format(string(Desc),
           "Variant ~w of ~w (players moved by at most ~w m): opponent 5 ~w; extra opponents: ~w.",
           [Seed, S0.name, M, OName, EN]),
    format(string(Name), "~w_p~w", [S0.name, Seed]),
    Params0 = S0.get(params, _{}),
    S = S0.put(_{name:Name, description:Desc, cycle_limit:150,
                 params:Params0.put(synch_timeout_ms, 4000),
                 ball:_{pos:[BX, BY], vel:[0.0, 0.0]}, end:End})
          .put(teams/left/players, [H, P])
          .put(teams/right/players, Right).

%   A point uniformly in the disc of radius M around [X, Y].
jitter(M, [X0, Y0], [X, Y]) :-
    R is M * sqrt(random_float),
    A is 2 * pi * random_float,
    X is X0 + R * cos(A), Y is Y0 + R * sin(A).

%!  behaviour(+OppPos, +Holder, +Partner, -Bot, -Description) is det.
%
%   One of the server's bot types, all equally likely.
behaviour(OPos, _, _, Bot, Name) :-
    random_between(1, 6, K),
    behaviour_(K, OPos, Bot, Name).

behaviour_(1, _, _{type:intercept, press_distance:5.0, kick_to:[-52.5, 0.0]},
           "intercepts, presses at 5 m").
behaviour_(2, _, _{type:intercept, kick_to:[-52.5, 0.0]}, "intercepts at once").
behaviour_(3, _, _{type:mark, player:[l, 2], distance:2.0}, "marks the ball holder").
behaviour_(4, _, _{type:block, point:[52.5, 0.0], distance:4.0, from:ball},
           "blocks the ball-goal line at 4 m").
behaviour_(5, [X, Y], _{type:goto, target:[TX, Y]}, Name) :-
    TX is X + 10.0,
    format(string(Name), "drops into the space behind (to x = ~1f)", [TX]).
behaviour_(6, _, _{type:stand}, "stands").

%   An extra opponent near the partner (the receiving area) or in the space
%   behind the first opponent, intercepting, pressing, marking the partner
%   or blocking.
extra_opponent(_, [PX, PY], [OX, OY], I, Slot, Name) :-
    random_between(1, 2, Where),
    (   Where =:= 1
    ->  DX is 3 + 4 * random_float, DY is 6 * random_float - 3,
        X is PX + DX, Y is PY + DY, WN = "near the partner"
    ;   DX is 6 + 6 * random_float, DY is 8 * random_float - 4,
        X is OX + DX, Y is OY + DY, WN = "behind"
    ),
    random_between(1, 4, K),
    extra_bot(K, Bot, BN),
    U is 5 + I,
    Slot = _{unum:U, control:bot, bot:Bot, pos:[X, Y], body:180},
    format(string(Name), "~w ~w (~1f, ~1f) ~w", [U, WN, X, Y, BN]).

extra_bot(1, _{type:intercept, press_distance:5.0, kick_to:[-52.5, 0.0]}, "intercepts, presses").
extra_bot(2, _{type:intercept, kick_to:[-52.5, 0.0]}, "intercepts").
extra_bot(3, _{type:mark, player:[l, 3], distance:2.0}, "marks the partner").
extra_bot(4, _{type:block, point:[52.5, 0.0], distance:6.0, from:ball}, "blocks at 6 m").
