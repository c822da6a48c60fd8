# Helpers of the scenario tests (sourced): run_case NAME [run_scenario options...]
# runs one scenario in synchronous mode without noise (seed 1 unless given),
# keeps its output in BUILD_DIR/test-logs/scenario/NAME and sets $dir and
# $result (the RESULT line). check_clean verifies that the run left no
# process and no shared-memory segment behind.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
fail() { echo "FAIL: $*"; exit 1; }
for bin in sim/icp_server agent_cpp/icp_agent agent_cpp/libicp_blackboard.so; do
  [ -e "$build/$bin" ] || fail "$build/$bin is missing (build first)"
done
run_case() {
  local name=$1; shift
  dir="$build/test-logs/scenario/$name"
  local log="$dir.log"
  mkdir -p "$(dirname "$dir")"
  bash "$root/scripts/run_scenario" --build "$build" --out "$dir" --seed 1 --noise off \
       --timeout 90 --quiet --no-replay "$@" >"$log" 2>&1
  local rc=$?
  cat "$log"
  result=$(grep '^RESULT ' "$log" | tail -1)
  [ -n "$result" ] || fail "$name: no RESULT line (run_scenario exit $rc)"
}
expect() {   # expect KEY=VALUE ... against $result
  local kv
  for kv in "$@"; do
    grep -q " $kv " <<<" $result " || fail "expected $kv in: $result"
  done
}
check_clean() {
  local id
  id=$(cat "$dir/run_id")
  if ls /dev/shm 2>/dev/null | grep -q "^${id}_"; then fail "shared memory of run $id left behind"; fi
  if pgrep -f "$id" >/dev/null 2>&1; then fail "processes of run $id still running"; fi
  if pgrep -f -- "--out $dir" >/dev/null 2>&1; then fail "processes of $dir still running"; fi
}
has_line() {  # has_line FILE TEXT
  grep -qF -- "$2" "$1" || fail "$1 lacks: $2"
}
