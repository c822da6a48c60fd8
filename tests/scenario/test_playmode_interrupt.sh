#!/usr/bin/env bash
# A play-mode change interrupts the plan: while Player 3 holds the ball
# waiting for Player 2 (cycle 12), the referee (the trainer) gives the
# opponents a free kick. The play_on branch of soccer_agent (Figure 2) is
# cut off in both agents; the pass back is never played.
#   tests/scenario/test_playmode_interrupt.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case playmode_interrupt --scenario double_pass --playmode-at 12:free_kick_r
expect outcome=ball_out agree=1 plans=double_pass
check_clean
for p in 2 3; do
  has_line "$dir/trace$p.txt" "write(PLANNED DOUBLE PASS.)"
  has_line "$dir/trace$p.txt" "exog(changePlaymode(free_kick_opp))"
  has_line "$dir/trace$p.txt" "write(PLAY INTERRUPTED BY THE REFEREE.)"
  grep -qF "[kickTo," "$dir/trace$p.txt" && fail "player $p still played the pass back"
  grep -qF "setPassFinished" "$dir/trace$p.txt" && fail "player $p finished the plan"
done
echo "PASS: $result"
