:- use_module(library(plunit)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../repeated_option'], M),
   use_module(M).

:- begin_tests(repeated_option).

test(taken_out_in_order) :-
    repeated_option('--domain', ['--unum', '2', '--domain', 'a.pl', '--domain=b.pl', '--proc', p],
                    Argv, Values),
    assertion(Values == ['a.pl', 'b.pl']),
    assertion(Argv == ['--unum', '2', '--proc', p]).

test(none_given) :-
    repeated_option('--domain', ['--domains', x], Argv, Values),
    assertion(Values == []),
    assertion(Argv == ['--domains', x]).

:- end_tests(repeated_option).
