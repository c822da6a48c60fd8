:- module(icp_sexp,
          [ sexp_parse/2,               % +Codes, -Term
            sexp_parse_all/2,           % +Codes, -Terms
            sexp_parse_line/2           % +String, -Term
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

%!  sexp_parse_line(+Line, -Term) is det.
%
%   Like sexp_parse/2 on a string.  A line without quotes (most of a game
%   log) is split into words by library code first, which is several
%   times faster than reading it code by code.

sexp_parse_line(Line, Term) :-
    must_be(string, Line),
    (   sub_string(Line, _, _, _, "\"")
    ->  string_codes(Line, Codes),
        sexp_parse(Codes, Term)
    ;   fast_read(Line, Term0)
    ->  Term = Term0
    ;   split_string(Line, " \t\r\n", " \t\r\n", Words),
        foldl(word_tokens, Words, Tokens, []),
        items(Tokens, Terms, Rest),
        (   Rest \== []
        ->  syntax_error(sexp(unbalanced_close))
        ;   Terms = [Term]
        ->  true
        ;   Terms == []
        ->  syntax_error(sexp(empty))
        ;   syntax_error(sexp(trailing_input))
        )
    ).

% fast_read(+Line, -Term): the line rewritten as a Prolog list and read
% by the system's term reader (`(a (b 1))` is read as `[a,[b,1]]`;
% capitalised names come back as variables and are bound to their names).
% Fails unless the result is made of lists, atoms and numbers only, so
% anything unusual goes through the tokenizer below.
fast_read(Line, Term) :-
    split_string(Line, " \t\r\n", " \t\r\n", Words0),
    exclude(==(""), Words0, Words),
    atomic_list_concat(Words, ',', A0),
    atomic_list_concat(Os, '(', A0),
    atomic_list_concat(Os, '[', A1),
    atomic_list_concat(Cs, ')', A1),
    atomic_list_concat(Cs, ']', A2),
    sub_atom(A2, 0, 1, _, '['),
    catch(term_string(T, A2, [variable_names(Bs), syntax_errors(quiet)]), _, fail),
    maplist(bind_name, Bs),
    plain(T),
    Term = T.

bind_name(Name = Var) :-
    (   var(Var) -> Var = Name ; true ).

plain(T) :-
    (   is_list(T)
    ->  maplist(plain, T)
    ;   ( integer(T) ; float(T) )
    ->  true
    ;   atom(T), T \== []
    ).

word_tokens("", Ts, Ts) :- !.
word_tokens(W, [tok(V)|Ts], Ts) :-
    split_string(W, "()", "", [_]),
    !,
    word_value(W, V).
word_tokens(W, Ts0, Ts) :-
    string_codes(W, Cs),
    code_tokens(Cs, Ts0, Ts).

code_tokens([], Ts, Ts).
code_tokens([C|Cs], Ts0, Ts) :-
    (   C == 0'(
    ->  Ts0 = [open|Ts1], code_tokens(Cs, Ts1, Ts)
    ;   C == 0')
    ->  Ts0 = [close|Ts1], code_tokens(Cs, Ts1, Ts)
    ;   bare([C|Cs], TCodes, Rest),
        token_value(TCodes, V),
        Ts0 = [tok(V)|Ts1],
        code_tokens(Rest, Ts1, Ts)
    ).

% word_value(+Word, -Value): as token_value/2, for a string.
word_value(W, V) :-
    (   string_code(1, W, C),
        ( code_type(C, digit) ; C == 0'- ; C == 0'+ ),
        split_string(W, "", "0123456789.+-eExabcdefABCDEF", [""]),
        string_codes(W, Cs),
        numeric(Cs)
    ->  number_string(V, W)
    ;   atom_string(V, W)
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
