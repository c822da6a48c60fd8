#!/usr/bin/env bash
# The models take the server's parameters from the body: the double pass
# in a server whose ball decays faster (ball_decay 0.9 instead of 0.94),
# synchronous, seed 1, no noise. The projection's first pass rolls where
# the game log has the ball, cycle by cycle (with 0.94 in the models it is
# 1.3 m off), and the arrivals are projected to within one and two cycles.
#   tests/scenario/test_server_params.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
scenario="$build/test-logs/scenario/double_pass_decay_0.9.json"
mkdir -p "$(dirname "$scenario")"
sed 's/"params": {\([^}]*\)}/"params": {\1, "ball_decay": 0.9}/' \
    "$root/sim/scenarios/double_pass.json" >"$scenario"
grep -q '"ball_decay": 0.9' "$scenario" || fail "could not set ball_decay in $scenario"
run_case server_params --scenario "$scenario"
check_clean
grep -q ' plans=double_pass ' <<<"$result " || fail "no double pass chosen: $result"
err=$(swipl "$root/tests/scenario/ball_path_error.pl" "$dir/trace2.jsonl" "$dir/run.rcg" \
        project_double_pass 2 5) || fail "cannot compare the ball paths"
awk -v e="${err#max_error=}" 'BEGIN { exit !(e <= 0.05) }' \
  || fail "the projected first pass is $err m from the game log's ball"
line=$(grep -E '^  2 +double_pass +0 +first_pass' "$dir.log") || fail "no arrival line"
cycles=$(sed -E 's/.* (-?[0-9]+) cycles, .*/\1/' <<<"$line")
[ "${cycles#-}" -le 1 ] || fail "first pass arrival off by $cycles cycles"
# the pass back: held facing it, one kick, as projected (4 cycles late
# when the hold left the partner facing away and it took three kicks)
line=$(grep -E '^  2 +double_pass +0 +pass_back' "$dir.log") || fail "no pass back arrival line"
back=$(sed -E 's/.* (-?[0-9]+) cycles, .*/\1/' <<<"$line")
[ "${back#-}" -le 2 ] || fail "pass back arrival off by $back cycles"
echo "PASS: $err, arrivals off by $cycles and $back cycles ($result)"
