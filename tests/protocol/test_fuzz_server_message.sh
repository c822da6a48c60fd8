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
name="server message"
srcs=(protocol/src/sexp.cpp protocol/src/number_format.cpp protocol/src/play_mode.cpp
      protocol/src/param_table.cpp protocol/src/server_message_parser.cpp
      protocol/src/server_message_printer.cpp protocol/src/observation_parser.cpp
      agent_cpp/src/world_model.cpp protocol/tests/fuzz_server_message.cpp)
source "$(dirname "$0")/../fuzz_lib.sh"
fuzz_setup "${1:-build}"
runs=${ICP_FUZZ_RUNS:-10000}
mkdir -p "$out/server_message_corpus" "$out/server_message_seeds"
bin="$out/fuzz_server_message"
fuzz_build "$bin" "protocol/include/icp/protocol/*.hpp protocol/src/*.hpp agent_cpp/include/icp/agent/*.hpp" \
  -Iprotocol/include -Iagent_cpp/include -I/usr/include/eigen3 -lfmt

# Seeds: every golden message alone, and all of them as one session.
i=0
while IFS= read -r line; do
  printf '%s' "$line" > "$out/server_message_seeds/golden$i"
  i=$((i + 1))
done < protocol/tests/golden/server_messages.txt
cp protocol/tests/golden/server_messages.txt "$out/server_message_seeds/session"

fuzz_run "$out/fuzz_server_message.log" "$bin" -runs="$runs" -seed=17 -max_len=4096 \
  server_message_corpus server_message_seeds "$root/protocol/tests/fuzz_corpus/server_message"
