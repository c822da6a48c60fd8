#!/usr/bin/env bash
# The projection benchmarks and the report (called by scripts/bench.sh, i.e. `make bench`).
#   domain/bench/run.sh BUILD_DIR [bench_main.pl options, e.g. --quick]
# Runs interpreter/bench/progression.pl first if scripts/bench.sh has not
# written docs/bench/progression.md yet, then domain/bench/bench_main.pl
# (docs/bench/projection.md and .dat files), then domain/bench/report.pl
# (docs/BENCHMARKS.md and the PNG plots under docs/bench/).
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
shift || true
export ICP_ROOT=$(pwd) ICP_BUILD_DIR=$(pwd)/$build
mkdir -p docs/bench
status=0
if [ -f interpreter/bench/progression.pl ] && [ ! -f docs/bench/progression.md ]; then
  echo "-- progression vs regression (interpreter/bench/progression.pl)"
  swipl interpreter/bench/progression.pl docs/bench/progression.md || status=1
fi
echo "-- projection benchmarks (domain/bench/bench_main.pl)"
start=$(date +%s)
swipl domain/bench/bench_main.pl --out docs/bench "$@" || status=1
echo "-- projection benchmarks took $(( $(date +%s) - start )) s"
echo "-- report (domain/bench/report.pl)"
swipl domain/bench/report.pl --bench docs/bench --out docs/BENCHMARKS.md || status=1
exit $status
