#!/usr/bin/env bash
# Liveness with real processes: a Prolog controller (swipl) that drives
# icp_agent is killed with SIGKILL while moveToPos runs; the agent notices
# it at its next cycle and stops the ability.
#   tests/agent/test_controller_killed.sh BUILD_DIR
kill_signal=KILL
source "$(dirname "$0")/lib.sh" "${1:-build}" kill
start_server "$root/agent_cpp/tests/scenarios/move_to_pos.json"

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
