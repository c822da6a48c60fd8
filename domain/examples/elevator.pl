% Reiter's elevator controller, as in the Golog paper (Levesque, Reiter,
% Lesperance, Lin, Scherl: "GOLOG: A Logic Programming Language for
% Dynamic Domains", JLP 31, 1997) and Reiter's "Knowledge in Action".
%
% The elevator is at floor 4; the call buttons of floors 3 and 5 are on.
% control yields the well-known sequence
%   down(3), turnoff(3), open, close, up(5), turnoff(5), open, close,
%   down(0), open.

floor(N) :- between(0, 6, N).

prim_fluent(currentFloor).
prim_fluent(on(N)) :- floor(N).

prim_action(up(N)) :- floor(N).
prim_action(down(N)) :- floor(N).
prim_action(turnoff(N)) :- floor(N).
prim_action(open).
prim_action(close).

% a call button pressed by someone in the building
exog_action(reqElevator(N)) :- floor(N).

poss(up(N), currentFloor < N).
poss(down(N), currentFloor > N).
poss(turnoff(N), on(N)).
poss(open, true).
poss(close, true).
poss(reqElevator(_), true).

causes_val(up(N), currentFloor, N, true).
causes_val(down(N), currentFloor, N, true).
causes_val(turnoff(N), on(N), false, true).
causes_val(reqElevator(N), on(N), true, true).

initial_val(currentFloor, 4).
initial_val(on(N), V) :- floor(N), ( memberchk(N, [3, 5]) -> V = true ; V = false ).

def(nextFloor(N), on(N)).

proc(goFloor(N), ndet(?(currentFloor = N), ndet(up(N), down(N)))).
proc(serve(N), [goFloor(N), turnoff(N), open, close]).
proc(serveAfloor, pi(n, [?(nextFloor(n)), serve(n)])).
proc(park, if(currentFloor = 0, open, [down(0), open])).

% the Golog paper's controller
proc(control, [while(some(n, on(n)), serveAfloor), park]).

% the same, planned off-line first (IndiGolog's search)
proc(control_search, search(control)).

% IndiGolog style: interrupts, highest priority first; ends when none fires
proc(control_interrupts,
     prioritized_interrupts(
         [ interrupt(n, on(n), serve(n)),
           interrupt(neg(currentFloor = 0), park)
         ])).

% serves call buttons pressed (exogenously) until time 30, then parks
proc(control_online,
     [ while(now < 30,
             ndet(serveAfloor,
                  waitFor(or(some(n, on(n)), now >= 30)))),
       park ]).
