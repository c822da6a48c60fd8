#!/usr/bin/env bash
# Every script keeps the command-line conventions (scripts/lib/cli.sh):
# --version prints its name and the project's version, --help its usage, both
# on standard output with exit 0 and before the script does anything; a bad
# option is named on standard error with a non-zero exit, and a script that
# takes a build folder never runs with an option as one (bench.sh --help ran
# every benchmark with the folder "--help" and rewrote docs/bench).
#   tests/cli/test_script_conventions.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
version=$(sed -n 's/^project(icpgolog VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
touch "$tmp/stamp"
scripts=(run_scenario run_batch rcssserver_check shm_clean
         bench.sh experiments.sh demo.sh deps.sh run_match match_stats)
for s in "${scripts[@]}"; do
  out=$(timeout 20 bash "scripts/$s" --version 2>/dev/null) && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ "$out" = "$s $version" ] ||
    { echo "FAIL: $s --version: exit $rc, '$out' (want '$s $version')"; fail=1; }
  timeout 20 bash "scripts/$s" --help >"$tmp/help" 2>"$tmp/err" && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ -s "$tmp/help" ] && [ ! -s "$tmp/err" ] ||
    { echo "FAIL: $s --help: exit $rc, $(wc -l <"$tmp/help") lines on stdout"; fail=1; }
  timeout 20 bash "scripts/$s" --no-such-option >"$tmp/out" 2>"$tmp/err" && rc=0 || rc=$?
  [ "$rc" -ne 0 ] && [ -s "$tmp/err" ] ||
    { echo "FAIL: $s --no-such-option: exit $rc (want non-zero and a message on stderr)"; fail=1; }
done
# The Prolog command lines: a bad option is bad usage, exit 2 (docs/VIEWER.md,
# icpgolog --help).
for p in interpreter/icpgolog viewer/icp_replay; do
  name=$(basename "$p")
  out=$(timeout 60 "$p" --version 2>/dev/null) && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ "$out" = "$name $version" ] ||
    { echo "FAIL: $name --version: exit $rc, '$out' (want '$name $version')"; fail=1; }
  timeout 60 "$p" --help >"$tmp/help" 2>/dev/null && rc=0 || rc=$?
  [ "$rc" -eq 0 ] && [ -s "$tmp/help" ] || { echo "FAIL: $name --help: exit $rc"; fail=1; }
done
timeout 60 interpreter/icpgolog check --no-such-option >/dev/null 2>"$tmp/err" && rc=0 || rc=$?
[ "$rc" -eq 2 ] && [ -s "$tmp/err" ] || { echo "FAIL: icpgolog --no-such-option: exit $rc (want 2)"; fail=1; }
changed=$(find docs $( [ -d out ] && echo out ) -newer "$tmp/stamp" -type f 2>/dev/null | head -3 || true)
[ -z "$changed" ] || { echo "FAIL: the scripts wrote files: $changed"; fail=1; }
[ "$fail" -eq 0 ] && echo "ok: ${#scripts[@]} scripts and 2 Prolog command lines: --version, --help, a bad option refused, nothing written"
exit "$fail"
