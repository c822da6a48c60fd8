#!/usr/bin/env bash
# The experiments (seeded runs end to end; `make experiments`, never part of
# make test): the fixed double pass without and with noise, and the
# randomized suite with the ranked choice (soccer_agent) and with the
# paper's Figure 3 selection (soccer_agent_figure3) for comparison. Tables
# are written under docs/bench/.
#   scripts/experiments.sh [BUILD_DIR]     (N=100 seeds each unless N is set)
set -uo pipefail
source "$(dirname "$0")/lib/cli.sh"
cli_standard_options "$0" "$@"
cli_build_dir_arg "$0" "$@"
cd "$(dirname "$0")/.."
build=${1:-build}
n=${N:-100}
status=0
run() { echo "== $1"; shift; "$@" || { echo "experiment failed: $*" >&2; status=1; }; }
run "double pass, fixed scenario" scripts/run_batch --build "$build" -n "$n" --out out/exp/fixed
run "randomized suite, ranked choice" scripts/run_batch --build "$build" -n "$n" --perturb 4 \
    --out out/exp/suite
run "randomized suite, Figure 3 selection" scripts/run_batch --build "$build" -n "$n" --perturb 4 \
    --proc soccer_agent_figure3 --out out/exp/suite_figure3 \
    --report docs/bench/double_pass_perturbed_figure3.md
exit $status
