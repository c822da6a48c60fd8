:- module(sexp,
          [ sexp_parse/2,               % +Codes, -Term
            sexp_parse_all/2            % +Codes, -Terms
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).

/** <module> S-expressions of the RoboCup soccer server's text protocols

The text game log (rcg v4-v6) and the server's messages are
s-expressions: parenthesised lists of tokens separated by blanks.  A
token is read as

  - a number, when it is written like one in C or C++ output: an optional
    sign, digits, an optional fraction and exponent (`-3`, `0.5`,
    `1e-05`), or a hexadecimal integer (`0x1f`, the player state);
  - a string `str(S)`, when it is double-quoted (`"hello \" there"`);
  - an atom otherwise (`show`, `l`, `play_on`, `null`).

A list is a Prolog list.  Nothing else is interpreted: `(show 1 (pm 2))`
is `[show, 1, [pm, 2]]`.

Syntax errors are `syntax_error(sexp(What))` terms from library(error),
thrown by sexp_parse/2.
*/

%!  sexp_parse(+Codes, -Term) is det.
%
%   Term is the single s-expression of Codes (blanks around it allowed).
%   Throws syntax_error(sexp(What)) if Codes are not exactly one
%   s-expression.

sexp_parse(Codes, Term) :-
    sexp_parse_all(Codes, Terms),
    (   Terms = [Term]
    ->  true
    ;   Terms == []
    ->  syntax_error(sexp(empty))
    ;   syntax_error(sexp(trailing_input))
    ).

%!  sexp_parse_all(+Codes, -Terms) is det.
%
%   Terms are all top-level s-expressions of Codes, in order.

sexp_parse_all(Codes, Terms) :-
    must_be(codes, Codes),
    tokens(Codes, Tokens),
    items(Tokens, Terms, Rest),
    (   Rest == []
    ->  true
    ;   syntax_error(sexp(unbalanced_close))
    ).

% items(+Tokens, -Items, -Rest): read items until a ')' or the end.
items([], [], []).
items([close|T], [], [close|T]).
items([open|T0], [List|Items], Rest) :-
    items(T0, List, T1),
    (   T1 = [close|T2]
    ->  true
    ;   syntax_error(sexp(unbalanced_open))
    ),
    items(T2, Items, Rest).
items([tok(X)|T0], [X|Items], Rest) :-
    items(T0, Items, Rest).

%   tokens(+Codes, -Tokens): open, close, tok(Value).

tokens([], []).
tokens([C|Cs], Tokens) :-
    (   blank(C)
    ->  tokens(Cs, Tokens)
    ;   C == 0'(
    ->  Tokens = [open|Ts], tokens(Cs, Ts)
    ;   C == 0')
    ->  Tokens = [close|Ts], tokens(Cs, Ts)
    ;   C == 0'"
    ->  quoted(Cs, SCodes, Rest),
        string_codes(S, SCodes),
        Tokens = [tok(str(S))|Ts],
        tokens(Rest, Ts)
    ;   bare([C|Cs], TCodes, Rest),
        token_value(TCodes, V),
        Tokens = [tok(V)|Ts],
        tokens(Rest, Ts)
    ).

blank(C) :- C =< 0' .

quoted([], _, _) :-
    syntax_error(sexp(unterminated_string)).
quoted([0'\\, C|Cs], [C|S], Rest) :-
    !,
    quoted(Cs, S, Rest).
quoted([0'"|Rest], [], Rest) :- !.
quoted([C|Cs], [C|S], Rest) :-
    quoted(Cs, S, Rest).

bare([], [], []).
bare([C|Cs], T, Rest) :-
    (   ( blank(C) ; C == 0'( ; C == 0') ; C == 0'" )
    ->  T = [], Rest = [C|Cs]
    ;   T = [C|T1],
        bare(Cs, T1, Rest)
    ).

token_value(Codes, V) :-
    (   numeric(Codes)
    ->  number_codes(V, Codes)
    ;   atom_codes(V, Codes)
    ).

% numeric(+Codes): written as C/C++ streams write numbers.
numeric(Codes) :-
    phrase(number_syntax, Codes).

number_syntax --> "0x", !, hex_digit, hex_digits.
number_syntax --> sign, digit, digits, fraction, exponent.

sign --> "-", !.
sign --> "+", !.
sign --> [].

fraction --> ".", !, digit, digits.
fraction --> [].

exponent --> ( "e" ; "E" ), !, sign, digit, digits.
exponent --> [].

digits --> digit, !, digits.
digits --> [].

digit --> [C], { code_type(C, digit) }.

hex_digits --> hex_digit, !, hex_digits.
hex_digits --> [].

hex_digit --> [C], { code_type(C, xdigit(_)) }.
