% A direct pass raced against an opponent, with the paper's probabilistic
% opponent models (Figure 7 of the ICPGolog paper, simplified to one
% receiver and one opponent). Time is in server cycles.
%
% The ball is kicked from [0,0] towards the receiver at [20,0] with the
% soccer server's per-cycle decay (2 m in the first cycle, 0.94 per cycle);
% the opponent starts at [10,3] and runs straight to the pass-way, fast
% (0.5 m/cycle: it gets the ball at cycle 6) or slowly (0.1 m/cycle: the
% ball reaches the receiver at cycle 14). The opponent plays the
% sophisticated model1 with probability 0.7, model2 otherwise; model1 is
% fast with probability 0.9, model2 with probability 0.25. So
%
%   pproj(owner = 3, try_direct_pass(2, 3)) = 0.7*0.1 + 0.3*0.75 = 0.295
%
%   interpreter/icpgolog project domain/examples/pass_race.pl \
%       'pproj(owner = 3, try_direct_pass(2, 3))'
%   interpreter/icpgolog run domain/examples/pass_race.pl decide(2, 3)

player(2). player(3).
cont_fluent(ballPos). cont_fluent(oppPos).
prim_fluent(intercepted). prim_fluent(owner).
prim_action(directPass(_, _)). prim_action(receivePass(_)). prim_action(holdBall(_)).
exog_action(oppRun(_)). exog_action(opp_intercepts).
poss(directPass(P, _), owner = P). poss(receivePass(_), true). poss(holdBall(_), true).
causes_val(directPass(_, _), ballPos, decay(ballPos, [2, 0], now, 0.94), true).
causes_val(directPass(_, _), owner, nobody, true).
causes_val(oppRun(V), oppPos, linear(oppPos, V, now), true).
causes_val(opp_intercepts, intercepted, true, true).
causes_val(opp_intercepts, ballPos, constant(ballPos), true).
causes_val(receivePass(P), owner, P, true).
initial_val(intercepted, false). initial_val(owner, 2).
initial_ll(ballPos, constant([0, 0])).
initial_ll(oppPos, constant([10, 3])).
path_object(ball, ballPos).
path_object(opp(1), oppPos).
data_functor(opp/1).

def(receiverPos, [20, 0]).
def(ball_near_receiver, dist(ballPos, receiverPos) < 1).
def(ball_near_opp, dist(ballPos, oppPos) < 1).

% the opponent's models (used in projection only)
proc(intercept_direct_pass(V),
     [ oppRun(V),
       waitFor(or(ball_near_opp, ball_near_receiver)),
       if(ball_near_opp, opp_intercepts) ]).
proc(fast, intercept_direct_pass([0, -0.5])).
proc(slow, intercept_direct_pass([0, -0.1])).
proc(model1, prob(0.9, fast, slow)).
proc(model2, prob(0.25, fast, slow)).
proc(prob_intercept_direct_pass, prob(0.7, model1, model2)).

% Figure 7
proc(try_direct_pass(Own, Target),
     [ directPass(Own, Target),
       pconc(prob_intercept_direct_pass,
             [ waitFor(or(ball_near_receiver, intercepted)),
               if(neg(intercepted), receivePass(Target)) ]) ]).

% pass only if the projection promises success often enough
proc(decide(Own, Target),
     if(pproj(owner = Target, try_direct_pass(Own, Target)) >= 0.25,
        [ print('PLANNED DIRECT PASS.'), directPass(Own, Target) ],
        [ print('KEEPING THE BALL.'), holdBall(Own) ])).
