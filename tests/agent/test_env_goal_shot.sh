#!/usr/bin/env bash
# End to end, all real processes: icp_server (sync, noise off) <-UDP-> icp_agent
# <-shm-> blackboard_env.pl in swipl. goalShot scores from 20 m; the goal comes
# back as exog(changePlaymode(goal_own)) and set(score, [1, 0]); stopping the
# agent with SIGTERM removes its segment and the controller reports lost(body_exited).
#   tests/agent/test_env_goal_shot.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
bb="/icp_bb_e2e_$$"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
  rm -f "/dev/shm$bb"
}
trap cleanup EXIT

"$build/sim/icp_server" --port 0 --trainer-port 0 --sync --noise off --seed 1 --quiet \
  --scenario "$root/agent_cpp/tests/scenarios/goal_shot.json" >"$work/server.out" 2>"$work/server.err" &
pids+=($!)
port=""
for _ in $(seq 100); do
  port=$(sed -n 's/^icp_server listening player=\([0-9]*\).*/\1/p' "$work/server.out")
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "server did not start"; cat "$work/server.err"; exit 1; }

"$build/agent_cpp/icp_agent" --team e2e --unum 9 --port "$port" --sync --blackboard "$bb" \
  --await-controller 10 --wait-controller-ms 2000 --log-level info 2>"$work/agent.log" &
apid=$!
pids+=($apid)

if ! ICP_BUILD_DIR="$build" swipl "$root/tests/agent/goal_shot_env.pl" "$bb" "$apid"; then
  echo "--- agent log"; cat "$work/agent.log"
  exit 1
fi
wait "$apid"
echo "agent exit status $?"
grep -q "blackboard $bb" "$work/agent.log"
