:- module(repeated_option,
          [ repeated_option/4           % +Flag, +Argv0, -Argv, -Values
          ]).

/** <module> A command-line option that may be given more than once

library(optparse) keeps only the last of a repeated option; the runner's
`--domain FILE` is repeatable and its files load in the order given, so
its values are taken out of the arguments before optparse sees them.
*/

%!  repeated_option(+Flag, +Argv0, -Argv, -Values) is det.
%
%   Values are the values of Flag (e.g. `'--domain'`) in Argv0, in order,
%   given as `Flag Value` or `Flag=Value`; Argv is Argv0 without them.

repeated_option(_, [], [], []).
repeated_option(Flag, [Flag, V|As], Bs, [V|Vs]) :- !,
    repeated_option(Flag, As, Bs, Vs).
repeated_option(Flag, [A|As], Bs, [V|Vs]) :-
    atom(A),
    atom_concat(Flag, '=', Prefix),
    atom_concat(Prefix, V, A), !,
    repeated_option(Flag, As, Bs, Vs).
repeated_option(Flag, [A|As], [A|Bs], Vs) :-
    repeated_option(Flag, As, Bs, Vs).
