# The libFuzzer harnesses' common steps, sourced by tests/*/test_fuzz_*.sh:
# find clang (a SKIP line and success without it), build a harness when one
# of its sources is newer than it, run it bounded and report the inputs run.
# Each script sets `name` and `srcs` and calls these in order.

#   fuzz_setup BUILD_DIR: root, out (BUILD_DIR/fuzz) and cxx, or SKIP.
fuzz_setup() {
  cd "$(dirname "${BASH_SOURCE[1]}")/../.."
  root=$(pwd)
  build=${1:-build}
  case "$build" in /*) ;; *) build="$root/$build" ;; esac
  out="$build/fuzz"
  mkdir -p "$out"
  cxx=$(command -v clang++ || command -v clang++-14 || true)
  if [ -z "$cxx" ]; then
    echo "SKIP: clang++ not found (scripts/deps.sh installs clang); $name fuzz target not run"
    exit 0
  fi
}

#   fuzz_build BIN DEPS FLAGS...: compile srcs into BIN unless it is newer
#   than each of them and of the headers DEPS (a glob list).
fuzz_build() {
  local bin=$1 deps=$2
  shift 2
  local stale=0 s
  [ -x "$bin" ] || stale=1
  for s in "${srcs[@]}" $deps; do
    [ "$s" -nt "$bin" ] && stale=1
  done
  if [ "$stale" -eq 1 ]; then
    "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      "${srcs[@]}" "$@" -o "$bin"
  fi
}

#   fuzz_run LOG BIN ARGS...: run BIN in out with leak checks; on a problem
#   show the log's end and fail, else print how many inputs it ran.
fuzz_run() {
  local log=$1 bin=$2
  shift 2
  if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 "$bin" -timeout=5 -rss_limit_mb=1024 \
        -print_final_stats=1 "$@") >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzzer found a problem (log: $log)"
    exit 1
  fi
  local n
  n=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
  echo "ok: $n inputs without a crash"
}
