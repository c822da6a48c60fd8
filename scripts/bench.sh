#!/usr/bin/env bash
# Runs every benchmark the project has and writes their tables under docs/bench/.
#   scripts/bench.sh BUILD_DIR
set -uo pipefail
source "$(dirname "$0")/lib/cli.sh"
cli_standard_options "$0" "$@"
cli_build_dir_arg "$0" "$@"
cd "$(dirname "$0")/.."
build=${1:-build}
export ICP_ROOT=$(pwd) ICP_BUILD_DIR=$(pwd)/$build
mkdir -p docs/bench
status=0
run() {
  echo "== $1"
  shift
  "$@" || { echo "benchmark failed: $*" >&2; status=1; }
}
[ -f interpreter/bench/progression.pl ] && run "progression vs regression" swipl interpreter/bench/progression.pl
[ -f interpreter/bench/search.pl ] && run "search over loops (first solution)" swipl interpreter/bench/search.pl docs/bench/search.md
[ -x "$build/sim/icp_sim_bench" ] && run "soccer server cycles per second" "$build/sim/icp_sim_bench" --out docs/bench/sim.md
[ -f agent_cpp/bench/run.sh ] && run "blackboard round trip" bash agent_cpp/bench/run.sh "$build"
[ ! -f agent_cpp/bench/run.sh ] && [ -f agent_cpp/bench/run_blackboard_bench.sh ] && run "blackboard round trip" bash agent_cpp/bench/run_blackboard_bench.sh "$build"
[ -f domain/bench/run.sh ] && run "projection (Figure 10)" bash domain/bench/run.sh "$build"
echo "tables written under docs/bench/"
exit $status
