#!/usr/bin/env bash
# Builds the libFuzzer harness of the protocol library's command parsers with clang
# (-fsanitize=fuzzer,address,undefined) into BUILD_DIR/fuzz/ and runs it for a
# bounded time (ICP_FUZZ_SECONDS, default 20). Fails on any crash, sanitizer
# report or round-trip mismatch. Without clang it prints a SKIP line and passes.
#   tests/protocol/test_fuzz_command_parser.sh BUILD_DIR
set -euo pipefail
name="command parser"
srcs=(protocol/src/sexp.cpp protocol/src/number_format.cpp protocol/src/play_mode.cpp
      protocol/src/command_parser.cpp protocol/src/command_printer.cpp protocol/src/command_limits.cpp
      protocol/tests/fuzz_command_parser.cpp)
source "$(dirname "$0")/../fuzz_lib.sh"
fuzz_setup "${1:-build}"
seconds=${ICP_FUZZ_SECONDS:-20}
mkdir -p "$out/corpus"
bin="$out/fuzz_command_parser"
fuzz_build "$bin" "protocol/include/icp/protocol/*.hpp" -Iprotocol/include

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

fuzz_run "$out/fuzz.log" "$bin" -max_total_time="$seconds" -max_len=512 \
  -dict="$root/protocol/tests/fuzz_command_parser.dict" corpus
