#!/usr/bin/env bash
# make demo: the paper's double pass (Dylla et al., Figures 8 and 9) end to
# end in our soccer server, in synchronous mode (seed 1, no noise):
# the server, a basic agent and an ICPGolog agent for each of Players 2
# and 3, the traces of both agents side by side with the server cycle,
# projected vs actual ball arrivals, and the game log and HTML replay.
#   scripts/demo.sh [BUILD_DIR]        (default build; built by make demo)
set -euo pipefail
source "$(dirname "$0")/lib/cli.sh"
cli_standard_options "$0" "$@"
cli_build_dir_arg "$0" "$@"
cd "$(dirname "$0")/.."
build=${1:-build}
echo "== the double pass: scripts/run_scenario --build $build --scenario double_pass --seed 1 --noise off --out out/demo"
bash scripts/run_scenario --build "$build" --scenario double_pass --seed 1 --noise off --out out/demo
echo
echo "Open out/demo/replay.html in a browser to watch it (press space to play)."
echo "More: scripts/run_scenario --help (direct_pass, goal_shot, --noise on, --playmode-at 12:free_kick_r),"
echo "      scripts/run_batch (success rates over many seeds), docs/DOMAIN.md."
