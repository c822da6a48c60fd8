# Helpers of the agent's end-to-end script tests (sourced): sets $root,
# $build, $work (a temporary folder) and $bb (a blackboard name from PREFIX),
# and on exit kills every pid in $pids with $kill_signal (default TERM),
# removes $work and the segment.  start_server SCENARIO.json starts
# icp_server in sync mode without noise and sets $port.
#   source lib.sh BUILD_DIR PREFIX
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
bb="/icp_bb_${2}_$$"
pids=()
kill_signal=${kill_signal:-TERM}
cleanup() {
  for p in "${pids[@]}"; do kill -s "$kill_signal" "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
  rm -f "/dev/shm$bb"
}
trap cleanup EXIT

start_server() {
  "$build/sim/icp_server" --port 0 --trainer-port 0 --sync --noise off --seed 1 --quiet \
    --scenario "$1" >"$work/server.out" 2>"$work/server.err" &
  pids+=($!)
  port=""
  for _ in $(seq 100); do
    port=$(sed -n 's/^icp_server listening player=\([0-9]*\).*/\1/p' "$work/server.out")
    [ -n "$port" ] && break
    sleep 0.05
  done
  [ -n "$port" ] || { echo "server did not start"; cat "$work/server.err"; exit 1; }
}
