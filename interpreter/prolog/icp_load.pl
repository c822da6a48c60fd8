:- module(icp_load,
          [ icp_load_domain/2,          % +File, -Dom
            icp_load_domain/3,          % +File, -Dom, +Options
            icp_load_domain_string/3    % +Text, -Dom, +Options
          ]).
:- use_module(library(option)).
:- use_module(icp_domain).
:- use_module(icp_check).
:- use_module(icp_eval, [install_escapes/1]).

/** <module> Loading a domain: read, index, add the escapes, check

What a user calls to load a domain (docs/LANGUAGE.md section 1): the file
is read into a module of its own and its declarations indexed
(icp_domain), `val/2`, `now/1` and `ll/2` are defined in it for its
`prolog/1` escapes and helper predicates (icp_eval), and the load-time
checks are run (icp_check, docs/LANGUAGE.md section 8). A domain with
errors is rejected with `error(icp_domain_invalid(File, Errors), _)`,
where every error names the file, the line, the procedure and the term.
*/

%!  icp_load_domain(+File, -Dom) is det.
%!  icp_load_domain(+File, -Dom, +Options) is det.
%
%   Load the domain File into a fresh module and check it. Options:
%     - module(M): the module name (default: the absolute path of File)
%     - check(Bool): run the load-time checks (default `true`)
%     - extend(Files): domain files loaded after File into the same
%       module, in order (a user's procedures and models beside a
%       shipped domain, dom_extend_file/4): each may add declarations,
%       procedures and models and override `proc` definitions; any other
%       name defined again is a clash, reported as
%       `error(icp_domain_invalid(ExtFile, Errors), _)`. Each override
%       is reported by print_message/2 (informational).
%
%   The checks run once, over the whole domain; their errors name the
%   file and line of each clause.

icp_load_domain(File, Dom) :-
    icp_load_domain(File, Dom, []).

icp_load_domain(File, Dom, Options) :-
    dom_load_file(File, Dom, Path, Options),
    option(extend(Exts), Options, []),
    (   Exts == []
    ->  true
    ;   install_escapes(Dom),
        forall(member(Ext, Exts),
               ( dom_extend_file(Dom, Ext, ExtPath, Overrides),
                 forall(member(O, Overrides),
                        print_message(informational, icp_domain_override(ExtPath, O))) ))
    ),
    finish(Dom, Path, Options).

%!  icp_load_domain_string(+Text, -Dom, +Options) is det.
%
%   Load a domain from a string (tests, generated domains). Options as
%   icp_load_domain/3 plus file(Name): the name used in messages and as
%   the default module name (default `string_domain`).

icp_load_domain_string(Text, Dom, Options) :-
    dom_load_string(Text, Dom, Options),
    option(file(Id), Options, string_domain),
    finish(Dom, Id, Options).

finish(Dom, File, Options) :-
    install_escapes(Dom),
    (   option(check(false), Options)
    ->  true
    ;   icp_check_domain(Dom, File, Errors),
        (   Errors == []
        ->  true
        ;   throw(error(icp_domain_invalid(File, Errors), _))
        )
    ).

:- multifile prolog:message//1.

prolog:message(icp_domain_override(File, override(N/A, Line, Earlier))) -->
    [ '~w:~w: procedure ~q overrides the one of ~w'-[File, Line, N/A, Earlier] ].
prolog:message(error(icp_domain_invalid(File, Errors), _)) -->
    { length(Errors, N) },
    [ 'ICPGolog domain ~w rejected: ~d error(s)'-[File, N] ],
    load_errors(Errors).
