% Every "LANGUAGE.md section N" and "ARCHITECTURE.md section N" in the
% interpreter's sources, tests and docs (and in the README) names a
% section that docs/LANGUAGE.md or docs/ARCHITECTURE.md really has.
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(pcre)).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../..', Root0),
   absolute_file_name(Root0, Root, [file_type(directory)]),
   asserta(repo_root(Root)).

%   The files whose references this test guards.
guarded_file(F) :-
    repo_root(R),
    (   member(Sub, ['interpreter/prolog', 'interpreter/tests', 'interpreter/bench']),
        atomic_list_concat([R, '/', Sub], D),
        directory_files(D, Fs),
        member(B, Fs),
        file_name_extension(_, Ext, B), memberchk(Ext, [pl, plt]),
        atomic_list_concat([D, '/', B], F)
    ;   atomic_list_concat([R, '/docs'], D),
        directory_files(D, Fs),
        member(B, Fs),
        file_name_extension(_, md, B),
        atomic_list_concat([D, '/', B], F)
    ;   atomic_list_concat([R, '/README.md'], F)
    ).

%   reference(-File, -Doc, -Section): "Doc.md section N" (also as a
%   Markdown link "[Doc.md](Doc.md) section N") in File.
reference(F, Doc, N) :-
    guarded_file(F),
    read_file_to_string(F, Text0, []),
    split_string(Text0, "\n", "", Lines0),
    maplist([L0, L]>>split_string(L0, "", " %", [L]), Lines0, Lines),
    atomic_list_concat(Lines, ' ', Text),
    re_foldl([M, A0, [D-S|A0]]>>( get_dict(doc, M, D), get_dict(sec, M, S) ),
                  "(?<doc>LANGUAGE|ARCHITECTURE)\\.md(?:\\]\\([^)]*\\))?\\s+section\\s+(?<sec>\\d+)",
                  Text, [], Refs, []),
    member(D0-S0, Refs),
    atom_string(Doc, D0),
    number_string(N, S0).

has_section(Doc, N) :-
    repo_root(R),
    atomic_list_concat([R, '/docs/', Doc, '.md'], F),
    read_file_to_string(F, Text, []),
    format(string(H), "\n## ~d. ", [N]),
    sub_string(Text, _, _, _, H).

:- begin_tests(doc_refs).

test(both_documents_exist) :-
    assertion(has_section('LANGUAGE', 1)),
    assertion(has_section('ARCHITECTURE', 1)).

test(references_are_found) :-
    findall(x, reference(_, _, _), L),
    length(L, N),
    assertion(N > 10).

test(every_section_reference_exists, Missing == []) :-
    findall(F-Doc-N, ( reference(F, Doc, N), \+ has_section(Doc, N) ), Missing0),
    sort(Missing0, Missing),
    forall(member(M, Missing), format(user_error, "no such section: ~q~n", [M])).

:- end_tests(doc_refs).
