#!/usr/bin/env bash
# Builds the libFuzzer harness of the body's server-message reader (protocol
# parser, printer and the basic agent's world model) with clang
# (-fsanitize=fuzzer,address,undefined) into BUILD_DIR/fuzz/ and runs it for a
# bounded number of inputs (ICP_FUZZ_RUNS, default 10000, fixed seed), seeded
# from protocol/tests/golden/server_messages.txt and
# protocol/tests/fuzz_corpus/server_message/. Fails on any crash, leak,
# sanitizer report or print/parse mismatch. Without clang it prints a SKIP
# line and passes.
#   tests/protocol/test_fuzz_server_message.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
out="$build/fuzz"
runs=${ICP_FUZZ_RUNS:-10000}
cxx=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$cxx" ]; then
  echo "SKIP: clang++ not found (scripts/deps.sh installs clang); server message fuzz target not run"
  exit 0
fi
mkdir -p "$out/server_message_corpus" "$out/server_message_seeds"

srcs=(protocol/src/sexp.cpp protocol/src/number_format.cpp protocol/src/play_mode.cpp
      protocol/src/param_table.cpp protocol/src/server_message_parser.cpp
      protocol/src/server_message_printer.cpp protocol/src/observation_parser.cpp
      agent_cpp/src/world_model.cpp protocol/tests/fuzz_server_message.cpp)
bin="$out/fuzz_server_message"
stale=0
[ -x "$bin" ] || stale=1
for s in "${srcs[@]}" protocol/include/icp/protocol/*.hpp protocol/src/*.hpp \
         agent_cpp/include/icp/agent/*.hpp; do
  [ "$s" -nt "$bin" ] && stale=1
done
if [ "$stale" -eq 1 ]; then
  "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -Iprotocol/include -Iagent_cpp/include -I/usr/include/eigen3 "${srcs[@]}" -lfmt -o "$bin"
fi

# Seeds: every golden message alone, and all of them as one session.
i=0
while IFS= read -r line; do
  printf '%s' "$line" > "$out/server_message_seeds/golden$i"
  i=$((i + 1))
done < protocol/tests/golden/server_messages.txt
cp protocol/tests/golden/server_messages.txt "$out/server_message_seeds/session"

log="$out/fuzz_server_message.log"
if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 "$bin" -runs="$runs" -seed=17 -max_len=4096 \
      -timeout=5 -rss_limit_mb=1024 -print_final_stats=1 server_message_corpus \
      server_message_seeds "$root/protocol/tests/fuzz_corpus/server_message") >"$log" 2>&1; then
  tail -40 "$log"
  echo "fuzzer found a problem (log: $log)"
  exit 1
fi
n=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
echo "ok: $n inputs without a crash"
