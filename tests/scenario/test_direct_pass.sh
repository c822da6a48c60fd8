#!/usr/bin/env bash
# The direct-pass scenario: no opponent right in front, so no double pass;
# Player 2 passes to Player 3, who controls the ball.
#   tests/scenario/test_direct_pass.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case direct_pass --scenario direct_pass
expect outcome=controlled success=1 agree=1 plans=direct_pass
check_clean
for p in 2 3; do
  has_line "$dir/trace$p.txt" "write(PLANNED DIRECT PASS.)"
  grep -qF "PLANNED DOUBLE PASS" "$dir/trace$p.txt" && fail "player $p planned a double pass"
done
echo "PASS: $result"
