/*  The match runner's two JSON jobs (scripts/run_match):

        swipl runner/match_setup.pl scenario --bots FILE --out FILE
              --half-cycles N --halves N
              --left bots|formation --left-file F --left-team NAME
              --right bots|formation --right-file F --right-team NAME

    writes the match's scenario: a `bots` side is the side of FILE (the
    built-in bots of sim/scenarios/bots_match.json, player by player), a
    `formation` side is 11 external slots (1 the goalie) standing at the
    formation file's kick-off positions; halves of N cycles, the kick-off
    at cycle 1, no end but time_over.

        swipl runner/match_setup.pl outcome --dir DIR --meta FILE --clients FILE

    writes DIR/outcome.json from the server's outcome (DIR/run.json), the
    run's settings (META: key=value lines) and one line per client of
    CLIENTS (side unum pid ended exit cycle cpu_seconds peak_rss_mib), and prints
    `score L:R cycles N`.
*/
:- use_module(library(optparse)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).
:- use_module(library(readutil)).

:- initialization(main, main).

main([scenario|Argv]) :- !,
    Spec = [ [opt(bots), type(atom), default(''), longflags([bots])],
             [opt(out), type(atom), default(''), longflags([out])],
             [opt(half), type(integer), default(3000), longflags(['half-cycles'])],
             [opt(halves), type(integer), default(2), longflags([halves])],
             [opt(left), type(atom), default(bots), longflags([left])],
             [opt(left_file), type(atom), default(''), longflags(['left-file'])],
             [opt(left_team), type(atom), default(''), longflags(['left-team'])],
             [opt(right), type(atom), default(bots), longflags([right])],
             [opt(right_file), type(atom), default(''), longflags(['right-file'])],
             [opt(right_team), type(atom), default(''), longflags(['right-team'])] ],
    opt_parse(Spec, Argv, Opts, _),
    catch(write_scenario(Opts), E, (print_message(error, E), halt(1))),
    halt(0).
main([outcome|Argv]) :- !,
    Spec = [ [opt(dir), type(atom), default(''), longflags([dir])],
             [opt(meta), type(atom), default(''), longflags([meta])],
             [opt(clients), type(atom), default(''), longflags([clients])] ],
    opt_parse(Spec, Argv, Opts, _),
    catch(write_outcome(Opts), E, (print_message(error, E), halt(1))),
    halt(0).
main(_) :-
    format(user_error, "usage: swipl runner/match_setup.pl scenario|outcome OPTIONS (see the file)~n", []),
    halt(2).

read_json(File, D) :-
    setup_call_cleanup(open(File, read, In), json_read_dict(In, D), close(In)).

% --- the scenario

write_scenario(Opts) :-
    option(bots(BotsFile), Opts), option(out(Out), Opts),
    option(half(Half), Opts), option(halves(Halves), Opts),
    read_json(BotsFile, Bots),
    side_team(left, l, Opts, Bots, Left),
    side_team(right, r, Opts, Bots, Right),
    format(string(Desc), "a match of ~w halves of ~w cycles (scripts/run_match)", [Halves, Half]),
    S = _{name: "match", description: Desc, play_mode: "before_kick_off",
          auto_kick_off: 1, ball: _{pos: [0, 0]},
          params: _{half_time_cycles: Half, nr_normal_halfs: Halves},
          teams: _{left: Left, right: Right}, end: []},
    setup_call_cleanup(open(Out, write, O),
                       json_write_dict(O, S, [width(100)]), close(O)).

side_team(Side, S, Opts, Bots, Team) :-
    atom_concat(Side, '_file', FK), atom_concat(Side, '_team', TK),
    OK =.. [Side, Kind], option(OK, Opts),
    OF =.. [FK, File], option(OF, Opts),
    OT =.. [TK, Name], option(OT, Opts),
    (   Kind == bots
    ->  Team0 = Bots.teams.Side,
        (   Name == '' -> Team = Team0 ; atom_string(Name, NS), Team = Team0.put(name, NS) )
    ;   Kind == formation
    ->  kick_off_positions(File, Ps),
        numlist(1, 11, Us),
        maplist(external_slot(S, Ps), Us, Players),
        atom_string(Name, NS),
        Team = _{name: NS, players: Players}
    ;   domain_error(side_kind, Kind)
    ).

% The formation's kick-off positions; the agents check the file itself and
% refuse a bad one with its key (docs/AGENT.md), so a file whose kick_off
% cannot be read leaves the slots where the server parks them.
kick_off_positions(File, Ps) :-
    catch(( read_json(File, F), is_list(F.kick_off), length(F.kick_off, 11),
            maplist(is_point, F.kick_off) -> Ps = F.kick_off ; Ps = none ),
          _, Ps = none).

is_point([X, Y]) :- number(X), number(Y).

external_slot(S, Ps, U, Slot) :-
    (   U =:= 1 -> Goalie = true ; Goalie = false ),
    Slot0 = _{unum: U, control: "external", goalie: Goalie},
    (   Ps == none
    ->  Slot = Slot0
    ;   nth1(U, Ps, [X, Y]),
        % a right team's own frame is the field turned by 180 degrees
        (   S == l -> GX = X, GY = Y, Body = 0 ; GX is -X, GY is -Y, Body = 180 ),
        Slot = Slot0.put(_{pos: [GX, GY], body: Body})
    ).

% --- the outcome

write_outcome(Opts) :-
    option(dir(Dir), Opts), option(meta(MetaFile), Opts), option(clients(CFile), Opts),
    atom_concat(Dir, '/run.json', ServerFile),
    (   exists_file(ServerFile)
    ->  read_json(ServerFile, Server)
    ;   Server = _{outcome: "no_outcome", cycle: 0, score: [0, 0]}
    ),
    meta(MetaFile, Meta),
    clients(CFile, Clients),
    include(died, Clients, Died),
    (   get_dict(dropped_clients, Server, Dropped) -> true ; Dropped = 0 ),
    Out = _{ left: _{spec: Meta.left_spec, team: Meta.left_team},
             right: _{spec: Meta.right_spec, team: Meta.right_team},
             seed: Meta.seed, noise: Meta.noise, mode: Meta.mode,
             halves: Meta.halves, half_cycles: Meta.half_cycles,
             score: Server.score, cycles: Server.cycle,
             server_outcome: Server.outcome,
             dropped_clients: Dropped,
             clients: Clients, clients_died: Died,
             wall_seconds: Meta.wall_seconds, cpu_seconds:
                 _{server: Meta.cpu_server, clients: Meta.cpu_clients},
             peak_rss_mib_max: Meta.peak_rss_mib_max,
             status: Meta.status,
             rcg: "run.rcg", server_outcome_file: "run.json" },
    atom_concat(Dir, '/outcome.json', OutFile),
    setup_call_cleanup(open(OutFile, write, O),
                       json_write_dict(O, Out, [width(100)]), close(O)),
    Server.score = [L, R],
    format("score ~w:~w cycles ~w~n", [L, R, Server.cycle]).

died(C) :- get_dict(ended, C, "died").

meta(File, Meta) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines),
    foldl(meta_line, Lines, _{}, Meta).

meta_line(Line, M0, M) :-
    (   sub_string(Line, B, 1, _, "=")
    ->  sub_string(Line, 0, B, _, K), B1 is B + 1, sub_string(Line, B1, _, 0, V0),
        atom_string(Key, K), value(V0, V), M = M0.put(Key, V)
    ;   M = M0
    ).

value(S, V) :- ( number_string(N, S) -> V = N ; V = S ).

clients(File, Clients) :-
    (   exists_file(File)
    ->  read_file_to_string(File, Text, []),
        split_string(Text, "\n", " ", Lines0),
        exclude(==(""), Lines0, Lines),
        maplist(client, Lines, Clients)
    ;   Clients = []
    ).

% side unum pid ended exit cycle cpu_seconds peak_rss_mib ("-": not known)
client(Line, C) :-
    split_string(Line, " ", "", [S, U, P, E, X, Cy, Cpu, Rss]),
    number_string(Un, U), number_string(Pid, P), value(X, Exit),
    (   Cy == "-" -> Cycle = null ; value(Cy, Cycle) ),
    (   Cpu == "-" -> CpuS = null ; value(Cpu, CpuS) ),
    (   Rss == "-" -> RssM = null ; value(Rss, RssM) ),
    C = _{side: S, unum: Un, pid: Pid, ended: E, exit: Exit, cycle: Cycle, cpu_seconds: CpuS,
          peak_rss_mib: RssM}.
