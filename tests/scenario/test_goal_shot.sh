#!/usr/bin/env bash
# The goal-shot scenario: Player 9 projects its shot past the goalie and
# scores.
#   tests/scenario/test_goal_shot.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case goal_shot --scenario goal_shot
expect outcome=goal_l success=1 plans=goal_shot
check_clean
has_line "$dir/trace9.txt" "write(PLANNED GOAL SHOT.)"
has_line "$dir/trace9.txt" "send(nextSkill(9), goalShot)"
echo "PASS: $result"
