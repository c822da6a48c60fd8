#!/usr/bin/env bash
# Cross-part test: the soccer server's game log, replayed in a real browser,
# shows what the server says happened.
#   tests/viewer/test_replay_of_sim_log.sh [BUILD_DIR]
# Runs sim/icp_server (from BUILD_DIR) on the double-pass scenario with no
# clients (the opponent bot runs, the external players stay disabled), writes
# the replay with viewer/icp_replay, opens it in headless Chromium at the
# outcome cycle, and compares the ball and every enabled player with the
# server's own outcome JSON (an independent writer).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
server="$build/sim/icp_server"
if [ ! -x "$server" ]; then
  echo "test_replay_of_sim_log: $server not found (build the project first: make build)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timeout 30 "$server" --port 0 --trainer-port 0 --sync --scenario "$root/sim/scenarios/double_pass.json" \
  --log-dir "$work" --log-name game --max-cycles 40 --wait-clients 0 --noise off --quiet
test -s "$work/game.rcg" && test -s "$work/game.json"
"$root/viewer/icp_replay" "$work/game.rcg" -o "$work/replay.html"
swipl "$root/tests/viewer/check_sim_replay.pl" "$work/replay.html" "$work/game.json"
