#!/usr/bin/env bash
# scripts/run_match refuses bad options before starting anything (exit 2,
# a message naming the option and the problem), and a bad formation file
# with the body's message naming the file, the key and the reason (exit 1).
#   tests/match/test_run_match_usage.sh BUILD_DIR
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
f442="$root/agent_cpp/formations/442.json"
fail=0
expect() {   # expect STATUS MESSAGE ARGS...
  local want=$1 msg=$2 rc
  shift 2
  "$root/scripts/run_match" --build "$build" --out "$work/m" "$@" >"$work/out" 2>"$work/err"
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qF -- "$msg" "$work/err"; then
    echo "run_match $*: exit $rc (want $want), stderr:"; cat "$work/err"; echo "(want: $msg)"; fail=1
  fi
}
expect 2 "--left SPEC is required" --right bots
expect 2 "--left: 'bogus' is not a side (formation:FILE or bots)" --left bogus --right bots
expect 2 "an ICPGolog side is not implemented yet" --left icpgolog --right bots
expect 2 "formation file /nonexistent/f.json not found" --left formation:/nonexistent/f.json --right bots
expect 2 "--half-cycles must be a positive integer, not '0'" --left bots --right bots --half-cycles 0
expect 2 "--halves must be a positive integer, not 'two'" --left bots --right bots --halves two
expect 2 "--noise must be on or off, not 'maybe'" --left bots --right bots --noise maybe
expect 2 "--seed must be a non-negative integer, not '-1'" --left bots --right bots --seed -1
expect 2 "unknown option '--lefty'" --lefty bots
sed 's/"samples"/"sampels"/' "$f442" >"$work/bad.json"
expect 1 "bad.json: unknown key 'sampels'" --left formation:"$work/bad.json" --right bots --half-cycles 10 --halves 1
[ "$fail" -eq 0 ] && echo ok
