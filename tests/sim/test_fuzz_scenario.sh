#!/usr/bin/env bash
# Builds the libFuzzer harness of the server's scenario loader with clang
# (-fsanitize=fuzzer,address,undefined) into BUILD_DIR/fuzz/ and runs it for a
# bounded number of inputs (ICP_FUZZ_RUNS, default 10000, fixed seed) from the
# corpus in sim/tests/fuzz_corpus/scenario/ (sim/scenarios/*.json and the
# inputs that once crashed). Fails on any crash, leak, sanitizer report,
# exception other than ScenarioError or accepted scenario the server cannot run.
# Without clang it prints a SKIP line and passes.
#   tests/sim/test_fuzz_scenario.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
out="$build/fuzz"
runs=${ICP_FUZZ_RUNS:-10000}
cxx=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$cxx" ]; then
  echo "SKIP: clang++ not found (scripts/deps.sh installs clang); scenario fuzz target not run"
  exit 0
fi
mkdir -p "$out/scenario_corpus"

srcs=(sim/src/scenario.cpp protocol/src/param_table.cpp protocol/src/play_mode.cpp protocol/src/sexp.cpp protocol/src/number_format.cpp
      sim/tests/fuzz_scenario.cpp)
bin="$out/fuzz_scenario"
stale=0
[ -x "$bin" ] || stale=1
for s in "${srcs[@]}" sim/include/icp/sim/scenario.hpp protocol/include/icp/protocol/*.hpp; do
  [ "$s" -nt "$bin" ] && stale=1
done
if [ "$stale" -eq 1 ]; then
  "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -Isim/include -Iprotocol/include -I/usr/include/eigen3 "${srcs[@]}" -lfmt -o "$bin"
fi

# New inputs go to the build's corpus; the repository's is only read.
log="$out/fuzz_scenario.log"
if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 "$bin" -runs="$runs" -seed=17 -max_len=8192 \
      -timeout=5 -rss_limit_mb=1024 -dict="$root/sim/tests/fuzz_scenario.dict" \
      -print_final_stats=1 scenario_corpus "$root/sim/tests/fuzz_corpus/scenario" \
      "$root/sim/scenarios") >"$log" 2>&1; then
  tail -40 "$log"
  echo "fuzzer found a problem (log: $log)"
  exit 1
fi
n=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
echo "ok: $n inputs without a crash"
