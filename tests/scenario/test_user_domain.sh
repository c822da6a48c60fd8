#!/usr/bin/env bash
# A user's domain file, written here, run end to end with --domain (sync,
# seed 1, no noise): it overrides the soccer domain's play_soccer with a
# plan of its own (a new procedure user_pass, a new fluent and a new
# bookkeeping action), which both agents run in the direct-pass scenario:
# Player 2 passes to Player 3 without projecting, Player 3 controls the
# ball. The file is given relative to the folder the runner is called from.
# The report finds the user's plan from the trace (projected vs actual, the
# decision), alone and beside the soccer domain's own plans.
#   tests/scenario/test_user_domain.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
work="$build/test-logs/scenario/user_domain_files"
rm -rf "$work"; mkdir -p "$work"
cat >"$work/my_plays.pl" <<'PL'
%  A user's plan: pass to Player 3 once, then keep the ball.
prim_fluent(userPasses).
initial_val(userPasses, 0).
prim_action(countUserPass).
poss(countUserPass, true).
actor(countUserPass, none).
causes_val(countUserPass, userPasses, userPasses + 1, true).

%  the plan, projected before it is played (the soccer domain's models)
proc(user_plan(Own, To), [directPass(Own, To, pass_NORMAL), receivePass(To)]).
proc(user_pass(Own, To), [print('USER PASS.'), countUserPass, user_plan(Own, To)]).

%  overrides the soccer domain's play_soccer (soccer_agent runs it in play_on)
proc(play_soccer,
     pi(Own, [ ?(ball_holder(Own)),
               if(neg(has_ball(Own)), intercept(Own)),
               if(and(userPasses = 0, neg(Own = 3)),
                  if(pproj(has_ball(3), user_plan(Own, 3)) >= 0.5,
                     user_pass(Own, 3), keep_ball(Own)),
                  keep_ball(Own)) ])).
PL
cp "$root/sim/scenarios/direct_pass.json" "$work/my_direct_pass.json"
# called from the folder of the files, with a relative --domain and --scenario
cd "$work"
run_case user_domain --scenario my_direct_pass.json --domain my_plays.pl
cd "$root"
expect outcome=controlled success=1 agree=1 plans=user_plan
check_clean
# the report found the user's plan from the trace: projected vs actual for
# the ball and the receiver (synchronous, no noise: the ball arrives at
# the projected cycle and point)
for p in 2 3; do
  grep -qE "^  $p +user_plan +0 +ball +7 \(-11\.70,-4\.44\) +7 \(-11\.70,-4\.44\) +0 cycles, 0\.00 m" "$dir.log" ||
    fail "no ball arrival line of player $p's user_plan"
  grep -qE "^  $p +user_plan +0 +player 3 +7 " "$dir.log" || fail "no arrival line of player 3's path"
done
grep -qE "^  cycle 0 +user_plan +1\.000 +yes" "$dir.log" || fail "no decision line for user_plan"
swipl -g "use_module(library(http/json)), open('$dir/summary.json', read, In), json_read_dict(In, D), close(In),
          get_dict(plans, D, Pl), atom_string(user_plan, Pl),
          get_dict(decisions, D, [X]), get_dict(plan, X, XP), atom_string(user_plan, XP),
          get_dict(success, X, 1), get_dict(arrivals, D, As), member(A, As),
          get_dict(leg, A, L), atom_string(ball, L), get_dict(projected, A, PJ), get_dict(actual, A, AJ),
          get_dict(t, PJ, T), get_dict(t, AJ, T), halt(0)" -t 'halt(1)' ||
  fail "summary.json lacks the user's plan"
for p in 2 3; do
  has_line "$dir/trace$p.txt" "write(USER PASS.)"
  has_line "$dir/prolog$p.err" "procedure play_soccer/0 overrides the one of $root/domain/soccer/soccer.pl:"
  grep -qF "PLANNED DIRECT PASS" "$dir/trace$p.txt" && fail "player $p ran the domain's play_soccer"
  grep -qF '"action":"directPass(2,3,pass_NORMAL)"' "$dir/trace$p.jsonl" ||
    fail "player $p: no directPass(2,3,pass_NORMAL) in its JSON trace"
done
has_line "$dir/trace2.txt" "send(nextSkill(2), [directPass,[3,pass_NORMAL]])"
has_line "$dir/trace3.txt" "send(nextSkill(3), holdBall)"
first=$result

# the same plan first, then the soccer domain's ranked choice (rank_plans,
# execute_best) in the double-pass scenario: the report has the user's plan
# and the domain's announced ones, in the order they were chosen
cat >"$work/my_mix.pl" <<'PL'
prim_fluent(userPasses).
initial_val(userPasses, 0).
prim_action(countUserPass).
poss(countUserPass, true).
actor(countUserPass, none).
causes_val(countUserPass, userPasses, userPasses + 1, true).
proc(user_plan(Own, To), [directPass(Own, To, pass_NORMAL), receivePass(To)]).
proc(user_pass(Own, To), [print('USER PASS.'), countUserPass, user_plan(Own, To)]).
proc(play_soccer,
     pi(Own, [ ?(ball_holder(Own)),
               if(neg(has_ball(Own)), intercept(Own)),
               if(and(userPasses = 0, neg(Own = 3)),
                  if(pproj(has_ball(3), user_plan(Own, 3)) >= 0.5,
                     user_pass(Own, 3), [rank_plans(Own), execute_best(Own)]),
                  [rank_plans(Own), execute_best(Own)]) ])).
PL
run_case user_domain_mixed --scenario double_pass --domain "$work/my_mix.pl"
expect agree=1
grep -qE ' plans=user_plan\+[a-z_+]*(direct_pass|double_pass)' <<<"$result" ||
  fail "the user's plan then the domain's: $result"
grep -qE "^  2 +user_plan +0 +ball +7 " "$dir.log" || fail "no ball arrival line of the user's plan"
grep -qE "^  2 +(direct_pass|double_pass) +[1-9][0-9]* +(pass|first_pass) " "$dir.log" ||
  fail "no arrival line of the domain's plan after the user's"
grep -qE "^  cycle 0 +user_plan +1\.000 +yes" "$dir.log" || fail "no decision line for user_plan"
check_clean
echo "PASS: $first; $result"
