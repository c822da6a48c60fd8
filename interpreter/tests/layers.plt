% The interpreter's module graph is a DAG with layers (docs/ARCHITECTURE.md
% section 4): read every `:- use_module` of interpreter/prolog and fail on
% a cycle (printing it), on an import that goes up a layer, on a
% module-qualified call that hides an import, and on a module other than
% icp_state that knows the state term.
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ugraphs)).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../prolog', Lib),
   absolute_file_name(Lib, Abs, [file_type(directory)]),
   asserta(prolog_dir(Abs)).

%   layer(Module, Layer, Name): the layers, lowest first. A module of
%   interpreter/prolog that is not listed fails the test `every_module_has_a_layer`.
layer(icp_syntax,   0, syntax).
layer(icp_ctx,      0, syntax).
layer(icp_models,   0, syntax).
layer(icp_trace,    0, syntax).
layer(icp_simenv,   0, syntax).
layer(icp_env,      0, syntax).
layer(icp_version,  0, syntax).       % only reads CMakeLists.txt
layer(icp_domain,   1, domain).
layer(icp_state,    2, state).
layer(icp_check,    2, checks).
layer(icp_eval,     3, evaluation).
layer(icp_progress, 4, progression).
layer(icp_load,     4, loading).
layer(icp_wait,     5, waiting).
layer(icp_trans,    6, transitions).
layer(icp_project,  7, projection).
layer(icp_online,   8, online).
layer(icpgolog,     9, api).
layer(icp_cli,     10, cli).

%!  source_module(-Module, -File) is nondet.
source_module(M, File) :-
    prolog_dir(Dir),
    directory_files(Dir, Fs),
    member(F, Fs),
    file_name_extension(M, pl, F),
    atomic_list_concat([Dir, '/', F], File).

%!  file_terms(+File, -Terms) is det.
file_terms(File, Terms) :-
    setup_call_cleanup(open(File, read, In),
                       read_all(In, Terms),
                       close(In)).

read_all(In, Terms) :-
    read_term(In, T, []),
    (   T == end_of_file -> Terms = []
    ;   Terms = [T|Rest], read_all(In, Rest)
    ).

%!  imports(+Module, -Imported) is det.
%
%   The interpreter modules that the `:- use_module` (and `reexport`)
%   directives of Module load.
imports(M, Is) :-
    once(source_module(M, File)),
    file_terms(File, Ts),
    findall(I, ( member((:- D), Ts), directive_spec(D, Spec), local_module(Spec, I) ), Is0),
    sort(Is0, Is).

directive_spec(use_module(S), S).
directive_spec(use_module(S, _), S).
directive_spec(reexport(S), S).
directive_spec(reexport(S, _), S).

local_module(Spec, M) :-
    atom(Spec),
    file_base_name(Spec, B),
    file_name_extension(M, _, B),
    source_module(M, _).

import_graph(G) :-
    findall(M-Is, ( source_module(M, _), imports(M, Is) ), G0),
    vertices_edges_to_ugraph([], [], E),
    foldl([M-Is, G1, G2]>>( findall(M-I, member(I, Is), Es),
                             add_vertices(G1, [M], G3), add_edges(G3, Es, G2) ),
          G0, E, G).

%!  cycle(+Graph, -Cycle) is semidet.
%
%   A path [M1, ..., Mn, M1] along the edges of Graph.
cycle(G, Cycle) :-
    vertices(G, Vs),
    member(V, Vs),
    path(G, V, V, [V], Rev),
    !,
    reverse(Rev, Cycle).

path(G, From, To, Seen, Path) :-
    neighbours(From, G, Ns),
    member(N, Ns),
    (   N == To
    ->  Path = [To|Seen]
    ;   \+ memberchk(N, Seen),
        path(G, N, To, [N|Seen], Path)
    ).

%   Every Module:Goal term in the clauses of a module, with an interpreter
%   module other than the module itself.
qualified_call(M, Q) :-
    source_module(M, File),
    file_terms(File, Ts),
    member(T, Ts),
    sub_term(Q:_, T),
    atom(Q), Q \== M,
    source_module(Q, _).

:- begin_tests(layers).

test(no_import_cycle) :-
    import_graph(G),
    (   cycle(G, C)
    ->  atomic_list_concat(C, ' -> ', Text),
        format(user_error, "import cycle: ~w~n", [Text]),
        fail
    ;   true
    ).

test(every_module_has_a_layer, Missing == []) :-
    findall(M, ( source_module(M, _), \+ layer(M, _, _) ), Missing).

test(imports_go_down_a_layer, Up == []) :-
    findall((M-L1)->(I-L2),
            ( source_module(M, _), imports(M, Is), member(I, Is),
              layer(M, L1, _), layer(I, L2, _), L2 >= L1 ),
            Up),
    forall(member(U, Up), format(user_error, "import not downward: ~q~n", [U])).

test(qualified_calls_follow_imports, Hidden == []) :-
    import_graph(G),
    transitive_closure(G, C),
    findall(M->Q,
            ( qualified_call(M, Q),
              neighbours(M, C, Reach), \+ memberchk(Q, Reach) ),
            Hidden0),
    sort(Hidden0, Hidden),
    forall(member(H, Hidden), format(user_error, "qualified call not imported: ~q~n", [H])).

test(only_icp_state_knows_the_state_term, Knowers == []) :-
    findall(M,
            ( source_module(M, File), M \== icp_state,
              file_terms(File, Ts),
              once(( member(T, Ts), sub_term(S, T), compound(S),
                     compound_name_arity(S, state, 5) )) ),
            Knowers).

test(the_syntax_module_is_a_leaf, Is == []) :-
    imports(icp_syntax, Is).

test(a_cycle_is_found_and_printed, C == [a, b, c, a]) :-
    vertices_edges_to_ugraph([], [a-b, b-c, c-a, c-d], G),
    cycle(G, C).

:- end_tests(layers).
