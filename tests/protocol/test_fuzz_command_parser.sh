#!/usr/bin/env bash
# Builds the libFuzzer harness of the protocol library's command parsers with clang
# (-fsanitize=fuzzer,address,undefined) into BUILD_DIR/fuzz/ and runs it for a
# bounded time (ICP_FUZZ_SECONDS, default 20). Fails on any crash, sanitizer
# report or round-trip mismatch.
#   tests/protocol/test_fuzz_command_parser.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
out="$build/fuzz"
seconds=${ICP_FUZZ_SECONDS:-20}
mkdir -p "$out/corpus"
cxx=$(command -v clang++ || command -v clang++-14 || true)
[ -n "$cxx" ] || { echo "clang++ not found (scripts/deps.sh installs clang)"; exit 1; }

srcs=(protocol/src/sexp.cpp protocol/src/number_format.cpp protocol/src/play_mode.cpp
      protocol/src/command_parser.cpp protocol/src/command_printer.cpp protocol/src/command_limits.cpp
      protocol/tests/fuzz_command_parser.cpp)
bin="$out/fuzz_command_parser"
stale=0
[ -x "$bin" ] || stale=1
for s in "${srcs[@]}" protocol/include/icp/protocol/*.hpp; do
  [ "$s" -nt "$bin" ] && stale=1
done
if [ "$stale" -eq 1 ]; then
  "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -Iprotocol/include "${srcs[@]}" -o "$bin"
fi

# Seed corpus: what clients really send.
i=0
for s in '(init ICPGolog (version 15))' '(init Opp (version 19) (goalie))' '(dash 100 -45)(turn_neck 10)(done)' \
         '(kick 80 30)' '(move -10 5)' '(say "pass")' '(catch -20)' '(change_view wide high)' \
         '(reconnect ICP 3)' '(move (player ICP 2) -30 -3 90 0 0)' '(move (ball) 0 0 0 1 1)' \
         '(change_mode kick_in_r)' '(look)' '(turn 30)(fly)' '(move 1e308 -1)' \
         '(move (ball) 0 0 0 1e300 -1e300)'; do
  printf '%s' "$s" > "$out/corpus/seed$i"
  i=$((i + 1))
done

log="$out/fuzz.log"
if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 "$bin" -max_total_time="$seconds" -max_len=512 \
      -timeout=5 -rss_limit_mb=1024 -dict="$root/protocol/tests/fuzz_command_parser.dict" \
      -print_final_stats=1 corpus) >"$log" 2>&1; then
  tail -40 "$log"
  echo "fuzzer found a problem (log: $log)"
  exit 1
fi
runs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
echo "ok: $runs inputs in ${seconds}s without a crash"
