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
name="scenario"
srcs=(sim/src/scenario.cpp protocol/src/param_table.cpp protocol/src/play_mode.cpp protocol/src/sexp.cpp
      protocol/src/number_format.cpp sim/tests/fuzz_scenario.cpp)
source "$(dirname "$0")/../fuzz_lib.sh"
fuzz_setup "${1:-build}"
runs=${ICP_FUZZ_RUNS:-10000}
mkdir -p "$out/scenario_corpus"
bin="$out/fuzz_scenario"
fuzz_build "$bin" "sim/include/icp/sim/scenario.hpp protocol/include/icp/protocol/*.hpp" \
  -Isim/include -Iprotocol/include -I/usr/include/eigen3 -lfmt

# New inputs go to the build's corpus; the repository's is only read.
fuzz_run "$out/fuzz_scenario.log" "$bin" -runs="$runs" -seed=17 -max_len=8192 \
  -dict="$root/sim/tests/fuzz_scenario.dict" scenario_corpus "$root/sim/tests/fuzz_corpus/scenario" \
  "$root/sim/scenarios"
