#!/usr/bin/env bash
# The paper's double pass (Figure 8) end to end, synchronous, seed 1, no
# noise: Player 2 passes to Player 3, runs behind the opponent, gets the
# ball back. Both ICPGolog agents chose the same plan without talking.
#   tests/scenario/test_double_pass.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case double_pass --scenario double_pass
expect outcome=controlled success=1 agree=1 plans=double_pass
check_clean
for p in 2 3; do
  has_line "$dir/trace$p.txt" "write(PLANNED DOUBLE PASS.)"
  has_line "$dir/trace$p.txt" "send(nextSkill(2), [directPass,[3,pass_NORMAL]])"
  has_line "$dir/trace$p.txt" "send(nextSkill(3), receivePass)"
  has_line "$dir/trace$p.txt" "send(setTrySucceeded(true))"
  # the play mode at attach is reported once (the snapshot and the body's
  # own event of it came in the same batch)
  n=$(grep -c '^exog(changePlaymode(play_on))$' "$dir/trace$p.txt")
  [ "$n" -eq 1 ] || fail "player $p's trace reports play_on $n times"
  # the game's end is the end of the run, not the loss of the body
  end=$(tail -1 "$dir/trace$p.txt")
  [ "$end" = "END(over(time_over))" ] || fail "player $p's agent ended with $end"
done
# what an agent only follows for its teammate is marked as the teammate's
grep -qxF 'send(nextSkill(3), receivePass)   (for 3)' "$dir/trace2.txt" || fail "player 2's trace does not mark 3's receivePass"
grep -qxF 'send(nextSkill(3), receivePass)' "$dir/trace3.txt" || fail "player 3's own receivePass is marked"
# the same plan, step by step: the six skills of the double pass both agents
# attribute to each player (what they decide after the outcome, while the
# run is being stopped, depends on when each one is stopped)
plan() { grep -F 'nextSkill' "$1" | sed 's/   (for [0-9]*)$//' | head -6; }
[ "$(plan "$dir/trace2.txt" | wc -l)" -eq 6 ] || fail "player 2's plan has fewer than six skills"
diff <(plan "$dir/trace2.txt") <(plan "$dir/trace3.txt") || fail "the agents' plans differ"
# each agent executed only its own part
grep -q '"action":"kickTo(3' "$dir/trace3.jsonl" || fail "player 3 did not play the ball back"
grep '"kind":"send"' "$dir/trace2.jsonl" | grep -q '"action":"kickTo(3.*"own":true' && fail "player 2 sent player 3's kick"
# the console says in one plain line what was played and what became of it
grep -qxF '  double pass 2 -> 3 -> 2, cycles 0-29: succeeded (ball controlled by 2)' "$dir.log" ||
  fail "no plain line for the double pass: $(grep -A2 '^PLAYED:' "$dir.log")"
# the projection predicted the first pass's arrival to within a cycle
line=$(grep -E '^  2 +double_pass +0 +first_pass' "$dir.log") || fail "no arrival line"
err=$(sed -E 's/.* (-?[0-9]+) cycles, .*/\1/' <<<"$line")
[ "${err#-}" -le 1 ] || fail "first pass arrival off by $err cycles"
echo "PASS: $result"
