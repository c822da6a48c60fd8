#!/usr/bin/env bash
# End to end, all real processes: icp_server (sync, noise off) <-UDP-> icp_agent
# <-shm-> blackboard_env.pl in swipl. goalShot scores from 20 m; the goal comes
# back as exog(changePlaymode(goal_own)) and set(score, [1, 0]); stopping the
# agent with SIGTERM removes its segment and the controller reports lost(body_exited).
#   tests/agent/test_env_goal_shot.sh BUILD_DIR
source "$(dirname "$0")/lib.sh" "${1:-build}" e2e
start_server "$root/agent_cpp/tests/scenarios/goal_shot.json"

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
