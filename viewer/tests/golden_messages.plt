/*  The viewer's s-expression reader against the protocol library's golden
    server messages (protocol/tests/golden/server_messages.txt, which the
    C++ parser and printer are tested against too): every message parses,
    and its tokens, in order, are the message's own.
*/
:- use_module('../prolog/icp_sexp').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(dcg/basics)).

golden_file(F) :-
    source_file(golden_file(_), Here),
    file_directory_name(Here, Dir),
    atomic_list_concat([Dir, '/../../protocol/tests/golden/server_messages.txt'], F).

golden(Line) :-
    golden_file(F),
    read_file_to_string(F, S, []),
    split_string(S, "\n", "\r", Ls),
    member(Line, Ls), Line \== "".

%   The parsed term as a token list: '(' and ')' around lists.
term_tokens(T) --> { is_list(T) }, !, ['('], list_tokens(T), [')'].
term_tokens(str(S)) --> !, [str(S)].
term_tokens(X) --> [X].
list_tokens([]) --> [].
list_tokens([X|Xs]) --> term_tokens(X), list_tokens(Xs).

%   The message's tokens, read independently of icp_sexp.pl: parentheses,
%   quoted strings, and blank-separated words (numbers where they are).
line_tokens([T|Ts]) --> blanks, token(T), !, line_tokens(Ts).
line_tokens([]) --> blanks.
token('(') --> "(".
token(')') --> ")".
token(str(S)) --> "\"", string_without("\"", Cs), "\"", { string_codes(S, Cs) }.
token(W) --> word(Cs), { Cs \== [], ( catch(number_codes(W, Cs), _, fail) -> true ; atom_codes(W, Cs) ) }.
word([C|Cs]) --> [C], { \+ code_type(C, space), C \== 0'(, C \== 0'), C \== 0'" }, !, word(Cs).
word([]) --> [].

same_token(A, B) :- number(A), number(B), !, A =:= B.
same_token(A, A).

:- begin_tests(golden_server_messages).

test(every_golden_message_parses_to_its_tokens, [forall(golden(Line))]) :-
    sexp_parse_line(Line, Term),
    phrase(term_tokens(Term), Parsed),
    string_codes(Line, Codes),
    phrase(line_tokens(Expected), Codes),
    assertion(maplist(same_token, Parsed, Expected)).

test(golden_file_has_every_message_kind) :-
    findall(K, ( golden(L), sexp_parse_line(L, [K|_]) ), Ks0),
    sort(Ks0, Ks),
    assertion(subset([init, reconnect, think, hear, error, server_param, fullstate,
                      sense_body, score, see, ok], Ks)).

:- end_tests(golden_server_messages).
