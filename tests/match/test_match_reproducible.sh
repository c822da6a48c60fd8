#!/usr/bin/env bash
# A synchronous match is a function of its inputs: two runs of a 4-4-2
# against a 4-3-3 (22 formation bodies), 300 cycles, seed 7, the server's
# noise on, give byte-identical game logs.
#   tests/match/test_match_reproducible.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for i in 1 2; do
  "$root/scripts/run_match" --left formation:"$root/agent_cpp/formations/442.json" \
    --right formation:"$root/agent_cpp/formations/433.json" --half-cycles 150 --halves 2 \
    --seed 7 --noise on --build "$build" --out "$work/m$i" --quiet
done
[ "$(grep -c '^(show ' "$work/m1/run.rcg")" -eq 301 ]
grep -q '"kicks": [1-9]' "$work/m1/run.json"   # the ball was played
cmp "$work/m1/run.rcg" "$work/m2/run.rcg"
echo ok
