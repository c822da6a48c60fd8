#!/usr/bin/env bash
# A body killed mid-scenario costs the run 3 cycles, not every cycle
# (issue 17 item 4): the double pass with player 3's basic agent killed by
# SIGKILL at cycle 3 and restarted at once with --reconnect. The restarted
# body's (reconnect ICP 3) is accepted once the dead client has let a
# cycle pass without (done) (before that the server refuses it: the player
# is its client's while it answers); player 3's ICPGolog agent
# (--restart-grace) rides out the restart and carries on. Checks: the run
# ends with an outcome, the server counted one reconnect, the controller
# saw the restart, went on deciding after it, and did not end with
# lost(body_died). (Dropping a client after 3 missed cycles:
# sim/tests/dead_client_test.cpp.)
#   tests/scenario/test_body_restart.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
name=body_restart
dir="$build/test-logs/scenario/$name"
log="$dir.log"
work=$(mktemp -d)
restarted_pid=
cleanup_restart() {
  [ -n "$restarted_pid" ] && kill -TERM "$restarted_pid" 2>/dev/null && wait "$restarted_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup_restart EXIT
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
# The double pass with a synch_timeout of 1 s: the dead body's 3 cycles cost 3 s.
sed 's/"synch_timeout_ms": 4000/"synch_timeout_ms": 1000/' "$root/sim/scenarios/double_pass.json" \
  >"$work/double_pass.json"
grep -q '"synch_timeout_ms": 1000' "$work/double_pass.json" || fail "scenario not rewritten"

bash "$root/scripts/run_scenario" --build "$build" --out "$dir" --scenario "$work/double_pass.json" \
  --seed 1 --noise off --timeout 90 --quiet --no-replay --restart-grace 30 >"$log" 2>&1 &
runner=$!

# Wait for cycle 3 of the game log, then kill player 3's body.
for _ in $(seq 600); do
  grep -q '^(show 3 ' "$dir/run.rcg" 2>/dev/null && break
  kill -0 "$runner" 2>/dev/null || break
  sleep 0.05
done
grep -q '^(show 3 ' "$dir/run.rcg" 2>/dev/null || { cat "$log"; fail "the run did not reach cycle 3"; }
id=$(cat "$dir/run_id")
body=$(pgrep -f "icp_agent .*--blackboard /${id}_3" | head -1)
[ -n "$body" ] || fail "no body of player 3"
kill -KILL "$body"
port=$(sed -n 's/^icp_server listening player=\([0-9]*\).*/\1/p' "$dir/server.out")
"$build/agent_cpp/icp_agent" --team ICP --unum 3 --port "$port" --blackboard "/${id}_3" --sync \
  --wait-controller-ms 3000 --reconnect >"$dir/agent3-restarted.out" 2>"$dir/agent3-restarted.err" &
restarted_pid=$!

# Bodies stop before their controllers, as the runner stops its own.
while kill -0 "$runner" 2>/dev/null && ! grep -q '^icp_server outcome=' "$dir/server.out"; do
  sleep 0.05
done
kill -TERM "$restarted_pid" 2>/dev/null; wait "$restarted_pid" 2>/dev/null; restarted_pid=
wait "$runner"
cat "$log"
result=$(grep '^RESULT ' "$log" | tail -1)
[ -n "$result" ] || fail "no RESULT line"
grep -q ' outcome=none\| outcome= ' <<<" $result " && fail "no outcome: $result"
grep -q 'no outcome within' "$log" && fail "the run did not end in time"
has_line "$dir/agent3-restarted.err" "reconnected as l 3"
has_line "$dir/run.json" '"reconnects": 1'
has_line "$dir/agent3-restarted.err" "server still holds player 3 for its old client"
# (the controller may see the new body before it notices the death: then
# there is no "waiting ... to restart" line, only the restart)
has_line "$dir/prolog3.err" "the basic agent restarted (generation 2)"
end3=$(grep '^run_agent 3: ' "$dir/prolog3.err" | grep -v 'ready, attaching' | tail -1)
echo "player 3's controller: $end3"
[ -n "$end3" ] || fail "player 3's controller did not end"
grep -q 'lost(body_died)' <<<"$end3" && fail "player 3's controller ended with: $end3"
# It went on deciding after the restart: an action of its trace at a cycle after the kill.
last=$(grep -o '"time":[0-9.]*' "$dir/trace3.jsonl" | tail -1 | cut -d: -f2)
echo "player 3's last traced time: $last"
awk -v t="$last" 'BEGIN { exit !(t > 8) }' || fail "player 3's trace ends at $last"
check_clean
echo "PASS: $result"
