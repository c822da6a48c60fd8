#!/usr/bin/env bash
# icp_agent --formation: a bad formation file is refused before the game
# with exit 1 and a message naming the file, the key and the reason; a good
# one is read and named in the log (the body then plays by it: docs/AGENT.md,
# "Formation play"; played in a match by tests/match/test_run_match.sh).
#   tests/agent/test_formation_option.sh BUILD_DIR
source "$(dirname "$0")/lib.sh" "${1:-build}" formopt
agent="$build/agent_cpp/icp_agent"

sed 's/"kick_off": \[\[-50, 0\]/"kick_off": [[-50, 40]/' "$root/agent_cpp/formations/442.json" >"$work/bad.json"
set +e
"$agent" --team f --unum 2 --port 9 --blackboard "$bb" --formation "$work/bad.json" 2>"$work/bad.err"
rc=$?
set -e
cat "$work/bad.err"
[ "$rc" -eq 1 ] || { echo "exit $rc, expected 1"; exit 1; }
grep -q "bad.json: kick_off\[0\]: y = 40 is off the field" "$work/bad.err"

# A good file: read and named; there is no server at port 9, so it is then stopped.
"$agent" --team f --unum 2 --port 9 --blackboard "$bb" \
  --formation "$root/agent_cpp/formations/433.json" 2>"$work/good.err" &
pids+=($!)
for _ in $(seq 100); do
  grep -q "formation 4-3-3 (" "$work/good.err" && break
  sleep 0.05
done
cat "$work/good.err"
grep -q "formation 4-3-3 (" "$work/good.err"
! grep -q "off the field" "$work/good.err"
echo ok
