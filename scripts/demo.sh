#!/usr/bin/env bash
# make demo: runs a classic Golog controller (Reiter's elevator) on-line
# through the ICPGolog command line against the simulated environment and
# prints its trace (human-readable, then the JSON lines).
#   scripts/demo.sh [BUILD_DIR]   (the build dir is not needed yet)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== icpgolog run domain/examples/elevator.pl control_online (call buttons at t=5 and t=12)"
interpreter/icpgolog run domain/examples/elevator.pl control_online \
  --env sim:domain/examples/elevator_calls.script --trace-json "$out/trace.jsonl"
echo
echo "== JSON-lines trace"
cat "$out/trace.jsonl"
echo
echo "== icpgolog project domain/examples/elevator.pl 'pproj(currentFloor = 0, control)'"
interpreter/icpgolog project domain/examples/elevator.pl 'pproj(currentFloor = 0, control)'
