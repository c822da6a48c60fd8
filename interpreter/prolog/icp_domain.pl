:- module(icp_domain,
          [ dom_load_file/4,            % +File, -Dom, -Path, +Options
            dom_extend_file/4,          % +Dom, +File, -Path, -Overrides
            dom_load_string/3,          % +Text, -Dom, +Options
            dom_kind/3,                 % +Dom, +Term, -Kind
            dom_decl/4,                 % ?Dom, ?Kind, ?Name, ?Arity
            dom_fluent_kind/3,          % +Dom, +Fluent, -prim|cont
            dom_expr_kind/3,            % +Dom, +Term, -Kind
            dom_is_action/2,            % +Dom, +Term
            dom_is_proc/2,              % +Dom, +Term
            dom_is_def/2,               % +Dom, +Term
            dom_is_data/2,              % +Dom, +Term
            dom_fluent_templates/2,     % +Dom, -Templates
            dom_hook/1,                 % ?Name/Arity
            dom_directive/1             % ?Directive
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(apply)).

/** <module> Domains: a domain file in its own module, and its declarations

A domain is a plain Prolog file of declarations (`prim_fluent/1`,
`causes_val/4`, `proc/2`, ...; see docs/LANGUAGE.md section 1). It is
loaded into a module of its own, so several domains live in one process
without clobbering each other. The module name is the domain value `Dom`
that every other part of the interpreter receives.

After loading, the declarations are indexed (name/arity of every fluent,
action, procedure and definition, stored as `'$icp_decl'/3` and, indexed by
name, `'$icp_kind'/3` facts inside the domain's module); the dom_*
predicates answer from that index. A syntax error anywhere in the file
rejects it with `error(icp_domain_invalid(File, Errors), _)` before any
clause is loaded; so does a directive that is not one of dom_directive/1
(`:- halt.`, `:- shell(...)`, `:- initialization(...)`), a
term_expansion/goal_expansion clause or a clause for another module.

This module only reads and indexes: the load-time checks (icp_check) and
the `val/2` escape of the evaluator (icp_eval) are added by icp_load,
whose icp_load_domain/3 is what users call.

@see icp_load, icp_check, docs/LANGUAGE.md for the declarations.
*/

%!  dom_hook(?PI) is nondet.
%
%   The predicates a domain may define. Undefined ones are declared dynamic
%   (so they simply fail).

dom_hook(prim_fluent/1).
dom_hook(cont_fluent/1).
dom_hook(prim_action/1).
dom_hook(exog_action/1).
dom_hook(senses/2).
dom_hook(poss/2).
dom_hook(causes_val/4).
dom_hook(initial_val/2).
dom_hook(initial_ll/2).
dom_hook(def/2).
dom_hook(proc/2).
dom_hook(actor/2).
dom_hook(ends_when/2).
dom_hook(player/1).
dom_hook(data_functor/1).
dom_hook(path_object/2).
dom_hook(proj_config/2).
dom_hook(ll_value/3).
dom_hook(ll_velocity/3).
dom_hook(ll_steps/3).

%!  dom_load_file(+File, -Dom, -Path, +Options) is det.
%
%   Load the domain File (absolute path Path) into a fresh module
%   (replacing what a module of that name held) and index its
%   declarations. Options:
%     - module(M): the module name (default: the absolute path)

dom_load_file(File0, Dom, File, Options) :-
    must_be(atom, File0),
    (   absolute_file_name(File0, File, [access(read), file_errors(fail),
                                         extensions(['',pl])])
    ->  true
    ;   existence_error(domain_file, File0)
    ),
    option(module(Dom), Options, File),
    prepare_module(Dom),
    setup_call_cleanup(open(File, read, In0),
                       syntax_check(In0, File, Dom),
                       close(In0)),
    catch(load_files(Dom:File, [silent(true), if(true)]),
          error(permission_error(load, source, _), _),
          load_copy(Dom, File)),
    finish_module(Dom).

%   Read every clause first: a syntax error rejects the domain (instead of
%   loading the rest of it).
syntax_check(In, File, Dom) :-
    findall(E, syntax_error_in(In, File, Dom, E), Errors),
    (   Errors == [] -> true
    ;   throw(error(icp_domain_invalid(File, Errors), _))
    ).

syntax_error_in(In, File, Dom, E) :-
    repeat,
    stream_property(In, position(Pos)),
    stream_position_data(line_count, Pos, Line0),
    catch(( read_term(In, T, [syntax_errors(error), module(Dom), term_position(TP)]),
            R = term(T) ),
          error(syntax_error(Msg), Ctx), R = error(Msg, Ctx)),
    (   R = term(end_of_file)
    ->  !, fail
    ;   R = term(T1), refused_term(T1, Why)
    ->  stream_position_data(line_count, TP, Line),
        (   ( T1 = (:- _) ; T1 = (?- _) ) -> Where = directive ; Where = clause ),
        E = load_error(File, Line, Where, Why, T1)
    ;   R = term((:- include(Inc)))
    ->  included_error(File, Inc, Dom, E)
    ;   R = term((:- op(P, Ty, Ns)))
    ->  catch(Dom:op(P, Ty, Ns), _, true), fail
    ;   R = error(Msg, Ctx)
    ->  error_line(Ctx, Line0, Line),
        E = load_error(File, Line, syntax, syntax_error(Msg), '')
    ;   fail
    ).

%   A domain is data to be checked, possibly written by someone else:
%   loading it must not run arbitrary goals. Directives are limited to
%   those that only declare (dom_directive/1); clauses that would run at
%   load time of later clauses (term and goal expansion) or that add to
%   other modules are refused too.
refused_term((:- D), directive_not_allowed(D)) :- D \= include(_), \+ allowed_directive(D).
refused_term((?- D), directive_not_allowed(D)) :- \+ allowed_directive(D).
refused_term((H :- _), Why) :- refused_head(H, Why).
refused_term((H --> _), Why) :- refused_head(H, Why).
refused_term(H, Why) :- H \= (:- _), H \= (?- _), H \= (_ :- _), refused_head(H, Why).

refused_head(H, _) :- var(H), !, fail.
refused_head(M:H, clause_for_other_module(M:PI)) :- !, head_pi(H, PI).
refused_head(H, expansion_hook(PI)) :-
    head_pi(H, PI),
    memberchk(PI, [term_expansion/2, term_expansion/4, goal_expansion/2, goal_expansion/4]).

head_pi(H, N/A) :- callable(H), !, functor(H, N, A).
head_pi(H, H).

allowed_directive(D) :- var(D), !, fail.
allowed_directive((A, B)) :- !, allowed_directive(A), allowed_directive(B).
allowed_directive(D) :- dom_directive(D).

%!  dom_directive(?Directive) is nondet.
%
%   The directives a domain file may contain (docs/LANGUAGE.md section 1):
%   loading modules and declaring predicates and operators. Besides
%   these, `:- include(File).` (alone) includes a file that is checked
%   like the domain itself.
dom_directive(use_module(_)).
dom_directive(use_module(_, _)).
dom_directive(ensure_loaded(_)).
dom_directive(op(_, _, _)).
dom_directive(discontiguous(_)).
dom_directive(dynamic(_)).
dom_directive(table(_)).

%   An included file is part of the domain: its terms are read and
%   checked the same way (relative to the including file).
included_error(File, Inc, Dom, E) :-
    (   atom(File), exists_file(File) -> file_directory_name(File, Dir)
    ;   working_directory(Dir, Dir)
    ),
    (   catch(absolute_file_name(Inc, Path, [relative_to(Dir), access(read),
                                             extensions(['', pl])]), _, fail)
    ->  setup_call_cleanup(open(Path, read, In),
                           syntax_error_in(In, Path, Dom, E),
                           close(In))
    ;   E = load_error(File, 0, directive, include_not_found(Inc), include(Inc))
    ).

error_line(Ctx, Default, Line) :-
    (   sub_term(stream(_, L, _, _), Ctx), integer(L) -> Line = L
    ;   sub_term(file(_, L, _, _), Ctx), integer(L) -> Line = L
    ;   Line = Default
    ).

%   The file is already loaded into another domain module (the same domain
%   for a second agent): load its text again under an id naming the module.
load_copy(Dom, File) :-
    format(atom(Id), '~w<~w>', [File, Dom]),
    setup_call_cleanup(
        open(File, read, In),
        load_files(Dom:Id, [stream(In), silent(true)]),
        close(In)).

%!  dom_extend_file(+Dom, +File, -Path, -Overrides) is det.
%
%   Load the domain file File (absolute path Path) into the module Dom,
%   which already holds a domain (dom_load_file/4), after what is there:
%   a user's procedures and models beside a shipped domain. The file may
%   add declarations, procedures, definitions, models and Prolog
%   predicates of its own, and effects (`causes_val`) of the domain's
%   actions on its own fluents; a `proc` whose name and arity the domain
%   already defines *overrides* it (the earlier clauses are removed).
%   Anything else the domain already has is a clash, and the file is
%   rejected before any of it is loaded, with
%   `error(icp_domain_invalid(Path, Errors), _)` whose errors are
%   `load_error(Path, Line, Where, clash(What, Earlier), Term)`: What is
%   e.g. `declared(fluent(cont), ballPos/0)`, `predicate(free_space/5)`
%   or `poss(directPass/3)`, Earlier the `File:Line` (or module) that
%   has it. Syntax errors and refused directives are reported as for
%   dom_load_file/4. Overrides is the list of
%   `override(N/A, Line, Earlier)` of the procedures replaced.

dom_extend_file(Dom, File0, File, Overrides) :-
    must_be(atom, File0),
    (   absolute_file_name(File0, File, [access(read), file_errors(fail),
                                         extensions(['',pl])])
    ->  true
    ;   existence_error(domain_file, File0)
    ),
    setup_call_cleanup(open(File, read, In0),
                       syntax_check(In0, File, Dom),
                       close(In0)),
    setup_call_cleanup(open(File, read, In1),
                       findall(T-L, file_term(In1, Dom, T, L), Terms),
                       close(In1)),
    findall(E, ( member(T-L, Terms), clash(Dom, File, T, L, E) ), Clashes0),
    sort(Clashes0, Clashes),
    (   Clashes == [] -> true
    ;   throw(error(icp_domain_invalid(File, Clashes), _))
    ),
    findall(override(N/A, L, Where),
            ( member(T-L, Terms), clause_head(T, proc(H, _)), callable(H),
              functor(H, N, A), dom_decl(Dom, proc, N, A),
              earlier_clause(Dom, proc(H, _), Where) ),
            Overrides0),
    sort(1, @<, Overrides0, Overrides),
    %  the hooks take clauses from several files; procedures are
    %  replaced clause by clause
    forall(dom_hook(PI), Dom:multifile(PI)),
    Dom:dynamic(proc/2),
    findall(Ref, ( member(override(N/A, _, _), Overrides), functor(H, N, A),
                   clause(Dom:proc(H, _), _, Ref) ),
            Replaced),
    catch(load_files(Dom:File, [silent(true), if(true)]),
          error(permission_error(load, source, _), _),
          load_copy(Dom, File)),
    maplist(erase, Replaced),
    finish_module(Dom).

file_term(In, Dom, T, Line) :-
    repeat,
    read_term(In, T0, [module(Dom), term_position(TP)]),
    (   T0 == end_of_file
    ->  !, fail
    ;   T = T0,
        stream_position_data(line_count, TP, Line)
    ).

clause_head((H :- _), H) :- !.
clause_head((H --> _), H2) :- !, callable(H), H =.. L0, append(L0, [_, _], L), H2 =.. L.
clause_head((:- _), _) :- !, fail.
clause_head((?- _), _) :- !, fail.
clause_head(H, H).

%   clash(+Dom, +File, +Term, +Line, -Error) is nondet.
clash(Dom, File, T, Line, load_error(File, Line, Where, clash(What, Earlier), H)) :-
    clause_head(T, H),
    callable(H),
    functor(H, HN, HA),
    (   dom_hook(HN/HA)
    ->  hook_clash(Dom, H, What, Earlier),
        (   arg(1, H, X), callable(X)
        ->  functor(X, XN, XA), Where =.. [HN, XN/XA]
        ;   Where = HN/HA
        )
    ;   local_predicate(Dom, H, Earlier),
        What = predicate(HN/HA),
        Where = clause
    ).

%   A declaration of a name the domain has: only proc over proc overrides.
hook_clash(Dom, H, declared(Kind, N/A), Earlier) :-
    decl_source(Kind0, H, T, _),
    callable(T), functor(T, N, A),
    dom_decl(Dom, Kind, N, A), Kind \== data,
    \+ ( Kind0 == proc, Kind == proc ),
    once(( decl_source(Kind, G, T1, _), functor(T1, N, A) )),
    (   earlier_clause(Dom, G, Earlier) -> true ; Earlier = Dom ).
hook_clash(Dom, H, Clash, Earlier) :-
    H =.. [P, X|_],
    memberchk(P, [poss, senses, ends_when, actor, initial_val, initial_ll]),
    callable(X), functor(X, N, A),
    (   dom_decl(Dom, action(_), N, A) ; dom_decl(Dom, fluent(_), N, A) ),
    functor(X1, N, A),
    H =.. [P, _|Rest], length(Rest, RL), length(Fresh, RL), H1 =.. [P, X1|Fresh],
    Clash =.. [P, N/A],
    (   earlier_clause(Dom, H1, Earlier) -> true ; earlier_decl(Dom, N, A, Earlier) ).
hook_clash(Dom, causes_val(Act, F, _, _), causes_val(N/A, FN/FA), Earlier) :-
    callable(Act), callable(F), functor(Act, N, A), functor(F, FN, FA),
    dom_decl(Dom, action(_), N, A), dom_decl(Dom, fluent(_), FN, FA),
    functor(F1, FN, FA),
    earlier_decl(Dom, FN, FA, Earlier0),
    (   earlier_clause(Dom, causes_val(_, F1, _, _), Earlier) -> true ; Earlier = Earlier0 ).
hook_clash(Dom, H, model(N/A), Earlier) :-
    H =.. [P, M|_],
    memberchk(P, [ll_value, ll_velocity, ll_steps]),
    callable(M), functor(M, N, A),
    functor(M1, N, A), H =.. [P|Args], length(Args, Ar), length(Args1, Ar),
    Args1 = [M1|_], H1 =.. [P|Args1],
    earlier_clause(Dom, H1, Earlier).

earlier_decl(Dom, N, A, Earlier) :-
    functor(T, N, A),
    once(( member(G, [prim_fluent(T), cont_fluent(T), prim_action(T), exog_action(T)]),
           earlier_clause(Dom, G, Earlier) )).

%   Where a clause of the domain for Head is: File:Line.
earlier_clause(Dom, Head, Where) :-
    catch(clause(Dom:Head, _, Ref), _, fail),
    !,
    (   clause_property(Ref, file(F)), clause_property(Ref, line_count(L))
    ->  format(atom(Where), '~w:~w', [F, L])
    ;   Where = Dom
    ).

%   A Prolog predicate the domain defines or imports from a user module
%   (a library's predicates may be redefined, as in any module).
local_predicate(Dom, H, Where) :-
    (   predicate_property(Dom:H, imported_from(M))
    ->  module_property(M, class(user)),
        pred_where(M:H, M, Where)
    ;   current_predicate(_, Dom:H),
        pred_where(Dom:H, Dom, Where)
    ).

pred_where(MH, M, Where) :-
    (   predicate_property(MH, file(F)), predicate_property(MH, line_count(L))
    ->  format(atom(Where), '~w:~w', [F, L])
    ;   Where = M
    ).

%!  dom_load_string(+Text, -Dom, +Options) is det.
%
%   Load a domain from a string (tests, generated domains). Options as
%   dom_load_file/3 plus file(Name): the name used in messages and as the
%   default module name (default `string_domain`).

dom_load_string(Text, Dom, Options) :-
    option(file(Id), Options, string_domain),
    option(module(Dom), Options, Id),
    prepare_module(Dom),
    setup_call_cleanup(open_string(Text, In0),
                       syntax_check(In0, Id, Dom),
                       close(In0)),
    setup_call_cleanup(
        open_string(Text, In),
        load_files(Dom:Id, [stream(In), silent(true)]),
        close(In)),
    finish_module(Dom).

prepare_module(Dom) :-
    (   current_module(Dom)
    ->  forall(source_file_property(F, load_context(Dom, _, _)),
               catch(unload_file(F), _, true)),
        forall(( current_predicate(Dom:P/N), functor(H, P, N),
                 \+ predicate_property(Dom:H, imported_from(_)) ),
               abolish_if_possible(Dom:P/N))
    ;   true
    ),
    set_module(Dom:base(user)),
    forall(dom_hook(PI), Dom:discontiguous(PI)),
    Dom:dynamic('$icp_decl'/3),
    Dom:dynamic('$icp_kind'/3),
    Dom:dynamic('$icp_ekind'/3).

abolish_if_possible(PI) :-
    catch(abolish(PI), _, true).

finish_module(Dom) :-
    forall(dom_hook(P/N),
           (   current_predicate(Dom:P/N) -> true
           ;   dynamic(Dom:P/N)
           )),
    retractall(Dom:'$icp_decl'(_, _, _)),
    retractall(Dom:'$icp_kind'(_, _, _)),
    retractall(Dom:'$icp_ekind'(_, _, _)),
    index_decls(Dom),
    forall(Dom:'$icp_decl'(K, N, A), assertz(Dom:'$icp_kind'(N, A, K))),
    forall(( Dom:'$icp_decl'(_, N, A), \+ Dom:'$icp_ekind'(N, A, _),
             expr_kind(Dom, N, A, K) ),
           assertz(Dom:'$icp_ekind'(N, A, K))).

%   What a name is in expression or condition position, by the order in
%   which the evaluator tries them: a fluent, a definition, a data term.
expr_kind(Dom, N, A, K) :-
    (   Dom:'$icp_decl'(fluent(FK), N, A) -> K = fluent(FK)
    ;   Dom:'$icp_decl'(def, N, A) -> K = def
    ;   Dom:'$icp_decl'(data, N, A) -> K = data
    ).

index_decls(Dom) :-
    forall(decl_source(Kind, Goal, T, Dom), index_kind(Dom, Kind, Goal, T)).

decl_source(fluent(prim), prim_fluent(T), T, _).
decl_source(fluent(cont), cont_fluent(T), T, _).
decl_source(action(prim), prim_action(T), T, _).
decl_source(action(exog), exog_action(T), T, _).
decl_source(proc, proc(T, _), T, _).
decl_source(def, def(T, _), T, _).

index_kind(Dom, Kind, Goal, T) :-
    forall(catch(Dom:Goal, _, fail),
           (   callable(T)
           ->  functor(T, N, A),
               (   Dom:'$icp_decl'(Kind, N, A) -> true
               ;   assertz(Dom:'$icp_decl'(Kind, N, A))
               )
           ;   true
           )),
    forall(catch(Dom:data_functor(N/A), _, fail),
           (   Dom:'$icp_decl'(data, N, A) -> true
           ;   assertz(Dom:'$icp_decl'(data, N, A))
           )).

%!  dom_decl(?Dom, ?Kind, ?Name, ?Arity) is nondet.
%
%   Kind is fluent(prim), fluent(cont), action(prim), action(exog), proc,
%   def or data.

dom_decl(Dom, Kind, N, A) :-
    Dom:'$icp_decl'(Kind, N, A).

%!  dom_kind(+Dom, +Term, -Kind) is semidet.
%
%   The declared kind of Term by its name and arity.

dom_kind(Dom, T, Kind) :-
    callable(T),
    functor(T, N, A),
    Dom:'$icp_kind'(N, A, Kind),
    !.

%!  dom_fluent_kind(+Dom, +F, -Kind) is semidet.
dom_fluent_kind(Dom, F, Kind) :-
    callable(F), functor(F, N, A),
    Dom:'$icp_kind'(N, A, fluent(Kind)), !.

%!  dom_expr_kind(+Dom, +T, -Kind) is semidet.
%
%   `fluent(prim)`, `fluent(cont)`, `def` or `data`: what the evaluator
%   takes T for, in its order (a fluent before a definition before a
%   data term), in one lookup instead of one per kind.
dom_expr_kind(Dom, T, Kind) :-
    functor(T, N, A),
    Dom:'$icp_ekind'(N, A, Kind), !.

%!  dom_is_action(+Dom, +T) is semidet.
dom_is_action(Dom, T) :-
    callable(T), functor(T, N, A),
    Dom:'$icp_kind'(N, A, action(_)), !.

%!  dom_is_proc(+Dom, +T) is semidet.
dom_is_proc(Dom, T) :-
    callable(T), functor(T, N, A),
    Dom:'$icp_kind'(N, A, proc), !.

%!  dom_is_def(+Dom, +T) is semidet.
dom_is_def(Dom, T) :-
    callable(T), functor(T, N, A),
    Dom:'$icp_kind'(N, A, def), !.

%!  dom_is_data(+Dom, +T) is semidet.
dom_is_data(Dom, T) :-
    callable(T), functor(T, N, A),
    Dom:'$icp_kind'(N, A, data), !.

%!  dom_fluent_templates(+Dom, -Fs) is det.
%
%   Every fluent term the domain declares (ground ones are enumerated from
%   declarations with bodies such as `prim_fluent(on(N)) :- member(N, ...)`).

dom_fluent_templates(Dom, Fs) :-
    findall(F, ( Dom:prim_fluent(F) ; Dom:cont_fluent(F) ), Fs).
