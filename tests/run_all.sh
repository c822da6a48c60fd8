#!/usr/bin/env bash
# Runs every test of the project and ends with one line: `N passed, N failed`.
#   tests/run_all.sh BUILD_DIR [prolog|cpp|scripts]   (default: all)
# Prolog: every *.plt under interpreter/, domain/, agent_cpp/, sim/, viewer/, runner/ and tests/, one swipl process each.
# C++: every ctest test of BUILD_DIR.  Scripts: every tests/**/test_*.sh (one test each).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build}
only=${2:-all}
export ICP_ROOT="$root"
# BUILD_DIR relative to the project, or absolute (make test BUILD_DIR=/tmp/b)
case "$build" in
  /*) build_abs=$build ;;
  *) build_abs=$root/$build ;;
esac
export ICP_BUILD_DIR="$build_abs"
logdir="$build_abs/test-logs"
mkdir -p "$logdir"

passed=0
failed=0
failures=()

run_prolog() {
  local files
  mapfile -t files < <(find interpreter domain agent_cpp sim viewer runner tests -name '*.plt' 2>/dev/null | sort)
  for f in "${files[@]}"; do
    local log="$logdir/$(echo "$f" | tr '/' '_').log"
    timeout 600 swipl "$root/tests/run_plunit.pl" "$f" >"$log" 2>&1
    local rc=$?
    local line p=0 fl=0
    line=$(grep '^plunit-summary:' "$log" | tail -1)
    if [ -n "$line" ]; then
      read -r _ p fl <<<"$line"
    fi
    if [ $rc -ne 0 ] && [ "$fl" -eq 0 ]; then fl=1; fi
    passed=$((passed + p)); failed=$((failed + fl))
    printf '%-60s %4d passed %4d failed\n' "$f" "$p" "$fl"
    if [ "$fl" -ne 0 ]; then
      failures+=("$f (log: $log)")
      grep -v '^plunit-summary:' "$log" | tail -40 | sed 's/^/    /'
    fi
  done
}

run_cpp() {
  local log="$logdir/ctest.log"
  ctest --test-dir "$build" --output-on-failure -j 2 --timeout 300 >"$log" 2>&1
  local rc=$?
  local line p=0 fl=0 total=0
  line=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  if [ -n "$line" ]; then
    fl=$(sed -E 's/.*passed, ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
    total=$(sed -E 's/.*failed out of ([0-9]+).*/\1/' <<<"$line")
    p=$((total - fl))
  elif grep -q 'No tests were found' "$log"; then
    p=0
  elif [ $rc -ne 0 ]; then
    fl=1
  fi
  passed=$((passed + p)); failed=$((failed + fl))
  printf '%-60s %4d passed %4d failed\n' "ctest ($build)" "$p" "$fl"
  if [ "$fl" -ne 0 ]; then
    failures+=("ctest (log: $log)")
    grep -E 'Failed|\*\*\*|FAILED|Error' "$log" | head -40 | sed 's/^/    /'
  fi
}

run_scripts() {
  local files
  mapfile -t files < <(find tests -name 'test_*.sh' 2>/dev/null | sort)
  for f in "${files[@]}"; do
    local log="$logdir/$(echo "$f" | tr '/' '_').log"
    timeout 600 bash "$f" "$build" >"$log" 2>&1
    local rc=$?
    if [ $rc -eq 0 ]; then
      passed=$((passed + 1)); printf '%-60s %4d passed %4d failed\n' "$f" 1 0
    else
      failed=$((failed + 1)); printf '%-60s %4d passed %4d failed\n' "$f" 0 1
      failures+=("$f (log: $log)")
      tail -30 "$log" | sed 's/^/    /'
    fi
  done
}

case "$only" in
  prolog) run_prolog ;;
  cpp) run_cpp ;;
  scripts) run_scripts ;;
  *) run_cpp; run_prolog; run_scripts ;;
esac

if [ ${#failures[@]} -gt 0 ]; then
  echo "failing:"
  printf '  %s\n' "${failures[@]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
