:- module(soccer_trace, []).

/** <module> The soccer lines of the human-readable trace

The interpreter's trace printer (interpreter/prolog/icp_trace.pl) asks
the hook icp_trace:trace_line_hook/2 for domain-specific lines. The
soccer domain prints a projected path as the paper's Figure 9 does:
`setBallProj([X,Y],...)` for the ball, `setPlayerProj(P,[X,Y],...)` for
a player, with the path's end point. Loaded by soccer.pl, so every run of
the soccer domain prints them.
*/

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../interpreter/prolog/icp_trace'], Trace),
   use_module(Trace, []).

:- multifile icp_trace:trace_line_hook/2.

icp_trace:trace_line_hook(path(Obj, Points), Line) :-
    last(Points, [_, X, Y]),
    (   Obj == ball
    ->  format(string(Line), "setBallProj([~2f,~2f],...)", [X, Y])
    ;   format(string(Line), "setPlayerProj(~q,[~2f,~2f],...)", [Obj, X, Y])
    ).
