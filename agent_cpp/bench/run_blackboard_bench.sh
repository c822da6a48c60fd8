#!/usr/bin/env bash
# Blackboard round-trip benchmark (not a test): C++ and Prolog paths,
# 100,000 round trips each; writes docs/bench/blackboard.md.
#   bash agent_cpp/bench/run_blackboard_bench.sh BUILD_DIR [ROUNDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
rounds=${2:-100000}
cmake --build "$build" --target icp_blackboard icp_bb_echo icp_bb_bench -j2 >/dev/null
tmp=$(mktemp)
"$build/agent_cpp/icp_bb_bench" --rounds "$rounds" --out "$tmp"
ICP_BUILD_DIR="$build" swipl "$root/agent_cpp/bench/blackboard_roundtrip.pl" "$rounds" "$tmp"
rm -f "$tmp"
