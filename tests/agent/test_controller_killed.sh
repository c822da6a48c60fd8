#!/usr/bin/env bash
# Liveness with real processes: a Prolog controller (swipl) that drives
# icp_agent is killed with SIGKILL while moveToPos runs; the agent notices
# it at its next cycle and stops the ability.
#   tests/agent/test_controller_killed.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
bb="/icp_bb_kill_$$"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
  rm -f "/dev/shm$bb"
}
trap cleanup EXIT

"$build/sim/icp_server" --port 0 --trainer-port 0 --sync --noise off --seed 1 --quiet \
  --scenario "$root/agent_cpp/tests/scenarios/move_to_pos.json" >"$work/server.out" 2>"$work/server.err" &
pids+=($!)
port=""
for _ in $(seq 100); do
  port=$(sed -n 's/^icp_server listening player=\([0-9]*\).*/\1/p' "$work/server.out")
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "server did not start"; exit 1; }

"$build/agent_cpp/icp_agent" --team kill --unum 7 --port "$port" --sync --blackboard "$bb" \
  --await-controller 10 --wait-controller-ms 300 --log-level debug 2>"$work/agent.log" &
pids+=($!)

ICP_BUILD_DIR="$build" swipl "$root/tests/agent/controller_sleeper.pl" "$bb" >"$work/ctl.out" 2>&1 &
cpid=$!
pids+=($cpid)
for _ in $(seq 200); do
  grep -q ready "$work/ctl.out" && break
  sleep 0.05
done
grep -q ready "$work/ctl.out" || { echo "controller did not get ready"; cat "$work/ctl.out" "$work/agent.log"; exit 1; }
kill -9 "$cpid"
for _ in $(seq 100); do
  grep -q "its controller is gone" "$work/agent.log" && break
  sleep 0.05
done
cat "$work/agent.log" | grep -E "controller|moveToPos" || true
grep -q "controller died" "$work/agent.log"
grep -q "stopping moveToPos: its controller is gone" "$work/agent.log"
# The ability was still running when the controller died (no done before it).
! grep -q "moveToPos done" "$work/agent.log"
