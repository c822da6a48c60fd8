:- module(icp_version,
          [ icp_version/1               % -Version:atom
          ]).
:- use_module(library(readutil)).

/** <module> The project's version, for the command lines' --version

The version is the one CMakeLists.txt's `project(icpgolog VERSION ...)`
declares, which the C++ binaries report too, so every program of the
project answers `--version` with the same number.
*/

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../CMakeLists.txt'], F),
   asserta(cmake_file(F)).

%!  icp_version(-Version:atom) is det.
%
%   The project's version, `unknown` when CMakeLists.txt is not where the
%   repository keeps it.

icp_version(V) :-
    cmake_file(F),
    (   exists_file(F),
        read_file_to_string(F, Text, []),
        sub_string(Text, B, _, _, "project(icpgolog VERSION "),
        S is B + 25,
        sub_string(Text, S, _, 0, Rest),
        split_string(Rest, " )", "", [V0|_])
    ->  atom_string(V, V0)
    ;   V = unknown
    ).
