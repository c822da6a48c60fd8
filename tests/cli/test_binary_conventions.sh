#!/usr/bin/env bash
# Every C++ binary keeps the command-line conventions
# (protocol/include/icp/protocol/command_line.hpp): --version prints its name
# and the project's version on standard output, --help prints on standard
# output, both exit 0; an unknown option is named on standard error and
# exits 1.
#   tests/cli/test_binary_conventions.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
version=$(sed -n 's/^project(icpgolog VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
for b in sim/icp_server sim/icp_trainer sim/icp_fill_slots sim/icp_sim_bench \
         agent_cpp/icp_agent agent_cpp/icp_bb_echo agent_cpp/icp_bb_bench; do
  bin="$build/$b"
  name=$(basename "$b")
  [ -x "$bin" ] || { echo "FAIL: $bin not built"; fail=1; continue; }
  out=$("$bin" --version 2>/dev/null) && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ "$out" = "$name $version" ] ||
    { echo "FAIL: $name --version: exit $rc, '$out' (want '$name $version')"; fail=1; }
  "$bin" --help >"$tmp/help" 2>/dev/null && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ -s "$tmp/help" ] || { echo "FAIL: $name --help: exit $rc"; fail=1; }
  "$bin" --no-such-option >"$tmp/out" 2>"$tmp/err" && rc=0 || rc=$?
  [ "$rc" -eq 1 ] && [ -s "$tmp/err" ] ||
    { echo "FAIL: $name --no-such-option: exit $rc (want 1 and a message on stderr)"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "ok: 7 binaries: --version, --help, a bad option exits 1"
exit "$fail"
