:- module(icp_png,
          [ png_read_file/2,            % +File, -Image
            png_read_file/3,            % +File, -Image, +Options
            png_colour_stats/2,         % +Image, -Stats
            png_count_colour/3          % +Image, +RGB, -Count
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(zlib)).
:- use_module(library(memfile)).

/** <module> Decoding PNG screenshots, to tell a drawn page from a blank one

Enough of PNG (ISO/IEC 15948) to read what a browser's screenshot writes:
8-bit greyscale, RGB, grey+alpha or RGBA, not interlaced.  The chunks are
read, the IDAT data inflated with library(zlib), and every scanline
unfiltered (filters None, Sub, Up, Average and Paeth).  Other images are
refused with a domain_error naming what is not supported.

The decoded image is `png(Width, Height, Pixels)` where Pixels is a list
of rows (all of them, or every K-th with the option row_step(K)), each a list of `RGB` integers (`R<<16 \/ G<<8 \/ B`, alpha
dropped).
*/

%!  png_read_file(+File, -Image) is det.
%!  png_read_file(+File, -Image, +Options) is det.
%
%   Image is the decoded PNG file File.  Option row_step(K) keeps only
%   every K-th row (from the first) in Image, for statistics of large
%   images: the rows are inflated and unfiltered one at a time, so memory
%   stays proportional to the rows kept.

png_read_file(File, Image) :-
    png_read_file(File, Image, []).

png_read_file(File, png(W, H, Rows), Options) :-
    read_file_bytes(File, Bytes),
    (   Bytes = [137, 80, 78, 71, 13, 10, 26, 10|Chunks0]
    ->  true
    ;   domain_error(png_file, File)
    ),
    chunks(Chunks0, Chunks),
    (   memberchk(chunk("IHDR", Hdr), Chunks)
    ->  true
    ;   existence_error(png_chunk, "IHDR")
    ),
    Hdr = [W3, W2, W1, W0, H3, H2, H1, H0, Depth, ColourType, _Compr, _Filter, Interlace|_],
    W is W3<<24 \/ W2<<16 \/ W1<<8 \/ W0,
    H is H3<<24 \/ H2<<16 \/ H1<<8 \/ H0,
    must_support(Depth =:= 8, bit_depth(Depth)),
    must_support(Interlace =:= 0, interlace(Interlace)),
    (   channels(ColourType, Bpp)
    ->  true
    ;   domain_error(png_colour_type, ColourType)
    ),
    findall(D, member(chunk("IDAT", D), Chunks), Ds),
    append(Ds, Zipped),
    (   memberchk(row_step(Step), Options) -> true ; Step = 1 ),
    Stride is W * Bpp,
    zeros(Stride, Prev0),
    with_inflated(Zipped, In,
                  rows(H, In, 0, Step, Stride, Bpp, ColourType, Prev0, Rows)).

must_support(Cond, What) :-
    (   call(Cond)
    ->  true
    ;   domain_error(supported_png, What)
    ).

channels(0, 1).
channels(2, 3).
channels(4, 2).
channels(6, 4).

read_file_bytes(File, Bytes) :-
    setup_call_cleanup(
        open(File, read, In, [type(binary)]),
        read_stream_to_codes(In, Bytes),
        close(In)).

chunks([], []).
chunks([L3, L2, L1, L0, T1, T2, T3, T4|Rest0], [chunk(Type, Data)|Chunks]) :-
    Len is L3<<24 \/ L2<<16 \/ L1<<8 \/ L0,
    string_codes(Type, [T1, T2, T3, T4]),
    length(Data, Len),
    append(Data, [_, _, _, _|Rest], Rest0),
    !,
    (   Type == "IEND"
    ->  Chunks = []
    ;   chunks(Rest, Chunks)
    ).
chunks(_, _) :-
    syntax_error(png(truncated_chunk)).

% with_inflated(+Bytes, -In, :Goal): Goal reads the inflated Bytes from In.
:- meta_predicate with_inflated(+, -, 0).
with_inflated(Bytes, In, Goal) :-
    setup_call_cleanup(
        new_memory_file(MF),
        ( setup_call_cleanup(
              open_memory_file(MF, write, Out, [encoding(octet)]),
              maplist(put_byte(Out), Bytes),
              close(Out)),
          setup_call_cleanup(
              open_memory_file(MF, read, In0, [encoding(octet)]),
              setup_call_cleanup(
                  zopen(In0, In, [format(deflate), close_parent(false)]),
                  ( set_stream(In, type(binary)),
                    call(Goal) ),
                  close(In)),
              close(In0))
        ),
        free_memory_file(MF)).

zeros(N, Zs) :-
    length(Zs, N),
    maplist(=(0), Zs).

% rows(+Left, +In, +Index, +Step, +Stride, +Bpp, +ColourType, +Prev, -Rows)
rows(0, _, _, _, _, _, _, _, []) :- !.
rows(N, In, I, Step, Stride, Bpp, CT, Prev, Rows) :-
    get_byte(In, F),
    length(Line, Stride),
    maplist(get_byte(In), Line),
    (   F >= 0, last(Line, B), B >= 0
    ->  true
    ;   syntax_error(png(truncated_image_data))
    ),
    unfilter(F, Line, Prev, Bpp, Cur),
    (   I mod Step =:= 0
    ->  pixels(CT, Cur, Row),
        Rows = [Row|Rows1]
    ;   Rows = Rows1
    ),
    N1 is N - 1,
    I1 is I + 1,
    rows(N1, In, I1, Step, Stride, Bpp, CT, Cur, Rows1).

% unfilter(+Filter, +Line, +PrevRow, +Bpp, -Row)
unfilter(F, Line, Prev, Bpp, Cur) :-
    zeros(Bpp, Z),
    append(Z, Cur, Left),                 % Left[i] = Cur[i-Bpp]
    append(Z, Prev, UpLeft),              % UpLeft[i] = Prev[i-Bpp]
    (   filter(F, Line, Left, Prev, UpLeft, Cur)
    ->  true
    ;   domain_error(png_filter, F)
    ).

filter(0, Line, _, _, _, Line).
filter(1, Line, Left, _, _, Cur) :- sub_f(Line, Left, Cur).
filter(2, Line, _, Up, _, Cur) :- up_f(Line, Up, Cur).
filter(3, Line, Left, Up, _, Cur) :- avg_f(Line, Left, Up, Cur).
filter(4, Line, Left, Up, UL, Cur) :- paeth_f(Line, Left, Up, UL, Cur).

sub_f([], _, []).
sub_f([X|Xs], [A|As], [C|Cs]) :- C is (X + A) /\ 255, sub_f(Xs, As, Cs).

up_f([], _, []).
up_f([X|Xs], [B|Bs], [C|Cs]) :- C is (X + B) /\ 255, up_f(Xs, Bs, Cs).

avg_f([], _, _, []).
avg_f([X|Xs], [A|As], [B|Bs], [C|Cs]) :-
    C is (X + (A + B) >> 1) /\ 255,
    avg_f(Xs, As, Bs, Cs).

paeth_f([], _, _, _, []).
paeth_f([X|Xs], [A|As], [B|Bs], [U|Us], [C|Cs]) :-
    P is A + B - U,
    PA is abs(P - A), PB is abs(P - B), PC is abs(P - U),
    (   PA =< PB, PA =< PC -> Pr = A
    ;   PB =< PC -> Pr = B
    ;   Pr = U
    ),
    C is (X + Pr) /\ 255,
    paeth_f(Xs, As, Bs, Us, Cs).

pixels(2, [R, G, B|T], [P|Ps]) :- !, P is R<<16 \/ G<<8 \/ B, pixels(2, T, Ps).
pixels(6, [R, G, B, _|T], [P|Ps]) :- !, P is R<<16 \/ G<<8 \/ B, pixels(6, T, Ps).
pixels(0, [Y|T], [P|Ps]) :- !, P is Y<<16 \/ Y<<8 \/ Y, pixels(0, T, Ps).
pixels(4, [Y, _|T], [P|Ps]) :- !, P is Y<<16 \/ Y<<8 \/ Y, pixels(4, T, Ps).
pixels(_, [], []).

%!  png_colour_stats(+Image, -Stats) is det.
%
%   Stats = stats{width:W, height:H, colours:N, dominant:RGB,
%   dominant_share:Fraction}: the number of distinct colours and the
%   most frequent one with its share of the pixels (of the rows decoded,
%   see png_read_file/3).  A blank (one-colour)
%   page has colours 1 and dominant_share 1.0.

png_colour_stats(png(W, H, Rows), stats{width:W, height:H, colours:N,
                                       dominant:Dom, dominant_share:Share}) :-
    append(Rows, All),
    length(All, Total),
    msort(All, Sorted),
    runs(Sorted, Runs),
    length(Runs, N),
    (   Runs == []
    ->  Dom = 0, Share = 0.0
    ;   transpose_pairs(Runs, ByCount),
        last(ByCount, Max-Dom),
        Share is Max / Total
    ).

runs([], []).
runs([X|Xs], [X-N|Rs]) :-
    same(Xs, X, 1, N, Rest),
    runs(Rest, Rs).

same([Y|Ys], X, N0, N, Rest) :-
    Y == X,
    !,
    N1 is N0 + 1,
    same(Ys, X, N1, N, Rest).
same(Rest, _, N, N, Rest).

%!  png_count_colour(+Image, +RGB, -Count) is det.
%
%   Count is the number of pixels of exactly the colour RGB (an integer
%   `0xRRGGBB`).

png_count_colour(png(_, _, Rows), RGB, Count) :-
    foldl(count_in_row(RGB), Rows, 0, Count).

count_in_row(RGB, Row, C0, C) :-
    foldl(count_px(RGB), Row, C0, C).

count_px(RGB, P, C0, C) :-
    (   P =:= RGB -> C is C0 + 1 ; C = C0 ).
