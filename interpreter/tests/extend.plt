% Domain files loaded after a domain (icp_load_domain/3, option extend;
% run_agent --domain): new names and models are added, a proc of the same
% name and arity overrides the domain's, anything else the domain has is a
% clash that rejects the file, naming it, the line and where the earlier
% definition is.
:- use_module('../prolog/icpgolog').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

elevator(F) :-
    source_file(elevator(_), Here), file_directory_name(Here, Dir),
    atomic_list_concat([Dir, '/../../domain/examples/elevator.pl'], F0),
    absolute_file_name(F0, F).

%   ext_file(+Text, -File): Text written to a fresh temporary file.
ext_file(Text, File) :-
    tmp_file_stream(text, File, S), write(S, Text), close(S).

load_ext(Texts, Dom) :-
    elevator(El),
    maplist(ext_file, Texts, Files),
    icp_load_domain(El, Dom, [module(icp_extend_test), extend(Files)]).

%   clash(+Text, -Errors, -File): the errors rejecting Text as an extension.
clash(Text, Errors, File) :-
    elevator(El),
    ext_file(Text, File),
    catch(( icp_load_domain(El, _, [module(icp_extend_test), extend([File])]), Errors = none ),
          error(icp_domain_invalid(F, Errors0), _),
          ( F == File -> Errors = Errors0 ; Errors = other(F, Errors0) )).

message_text(E, Text) :-
    message_to_codes(E, [], Codes), atom_codes(Text, Codes).
message_to_codes(E, _, Codes) :-
    once(prolog:message(E, Lines, [])),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

:- begin_tests(extend).

test(new_procedure_and_override) :-
    load_ext(["prim_fluent(served).\n\c
               initial_val(served, 0).\nprim_action(count).\nposs(count, true).\n\c
               causes_val(count, served, served + 1, true).\n\c
               proc(serve(N), [goFloor(N), turnoff(N), count, open, close]).\n",
              "proc(control_counted, [control, ?(served = 2)]).\n"], Dom),
    findall(B, Dom:proc(serve(_), B), Bodies),
    assertion(Bodies = [[goFloor(_), turnoff(_), count, open, close]]),
    icp_run_sim(Dom, control_counted, [], result(Status, _, Executed)),
    assertion(Status == done),
    assertion(Executed == [down(3), turnoff(3), count, open, close, up(5), turnoff(5),
                             count, open, close, down(0), open]).

test(files_in_order, [true(B == [open])]) :-
    load_ext(["proc(park2, [open, close]).\n", "proc(park2, [open]).\n"], Dom),
    Dom:proc(park2, B).

test(reload_without_extension_restores) :-
    load_ext(["proc(park, open).\nproc(extra, open).\n"], _),
    elevator(El),
    icp_load_domain(El, Dom, [module(icp_extend_test)]),
    assertion(\+ catch(Dom:proc(extra, _), _, fail)),
    findall(B, Dom:proc(park, B), Bs),
    assertion(Bs = [if(currentFloor = 0, open, [down(0), open])]).

test(clash_fluent) :-
    clash("% my file\nprim_fluent(currentFloor).\n", Errors, File),
    elevator(El),
    assertion(Errors = [load_error(File, 2, prim_fluent(currentFloor/0),
                                   clash(declared(fluent(prim), currentFloor/0), Where), _)]),
    atom_concat(El, ':12', Where).

test(clash_kinds) :-
    clash("proc(up(_), open).\ndef(nextFloor(_), true).\nfloor(7).\nposs(open, false).\n\c
           causes_val(open, currentFloor, 0, true).\nactor(close, me).\n\c
           causes_val(open, served, 1, true).\n", Errors, File),
    findall(L-W, member(load_error(File, L, _, clash(W, _), _), Errors), LWs),
    assertion(LWs == [1-declared(action(prim), up/1), 2-declared(def, nextFloor/1),
                      3-predicate(floor/1), 4-poss(open/0),
                      5-causes_val(open/0, currentFloor/0), 6-actor(close/0)]),
    % the earlier clause is named: poss(open, true) of the elevator
    elevator(El), atom_concat(El, ':27', PossAt),
    assertion(memberchk(load_error(File, 4, poss(open/0), clash(poss(open/0), PossAt), _), Errors)).

test(clash_rejects_whole_file) :-
    clash("proc(fresh, open).\nprim_fluent(currentFloor).\n", Errors, _),
    assertion(Errors = [_]),
    elevator(El),
    icp_load_domain(El, Dom, [module(icp_extend_test)]),
    assertion(\+ catch(Dom:proc(fresh, _), _, fail)).

test(clash_message) :-
    clash("prim_fluent(on(_)).\n", Errors, File),
    message_text(error(icp_domain_invalid(File, Errors), _), Text),
    format(atom(Head), '~w:1: in prim_fluent(on/1): on/1 is already declared as a fluent', [File]),
    assertion(sub_atom(Text, _, _, _, Head)),
    elevator(El),
    atom_concat(El, ':13', Where),
    assertion(sub_atom(Text, _, _, _, Where)),
    assertion(sub_atom(Text, _, _, _, 'override procedures (proc/2)')).

test(error_in_extension_names_its_file_and_line) :-
    elevator(El), ext_file("\nproc(bad_plan, [open, nosuch]).\n", File),
    catch(icp_load_domain(El, _, [module(icp_extend_test), extend([File])]),
          error(icp_domain_invalid(_, Errors), _), true),
    assertion(Errors = [load_error(File, 2, proc(bad_plan/0),
                                   undeclared(action_or_procedure, nosuch/0), nosuch)]).

test(override_that_breaks_a_caller_is_checked) :-
    % control's loop would no longer step: the checks see the whole domain
    elevator(El), ext_file("proc(serveAfloor, ?(true)).\n", File),
    catch(icp_load_domain(El, _, [module(icp_extend_test), extend([File])]),
          error(icp_domain_invalid(_, Errors), _), true),
    assertion(memberchk(load_error(El, _, proc(control/0), silent_loop(_), _), Errors)).

:- end_tests(extend).
