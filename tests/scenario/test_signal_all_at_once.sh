#!/usr/bin/env bash
# Every process of a run stopped at the same moment (issue 17 item 5):
# stopping all agent processes at once made SWI-Prolog agents crash with
# SIGSEGV while exiting (the blackboard foreign library's teardown). 20
# times: the server, two basic agents and two ICPGolog agents of the double
# pass, started as the runner starts them, get one SIGTERM each from a
# single kill(1) at a moment that moves through the run (while the agents
# load, attach, wait for their world, play); every ICPGolog agent must exit
# by itself (no signal death, no crash report, no SIGKILL needed) and every
# other process too.
#   tests/scenario/test_signal_all_at_once.sh BUILD_DIR [ROUNDS]
# (SIGNAL=INT|KILL|... another signal, SIGNAL_STEP=S the moment's step, 0.27 s.)
source "$(dirname "$0")/lib.sh"
rounds=${2:-20}
work=$(mktemp -d)
all=()
cleanup_all() {
  for p in "${all[@]}"; do kill -KILL "$p" 2>/dev/null; done
  rm -rf "$work"
  rm -f /dev/shm/icpsig$$_*
}
trap cleanup_all EXIT
export ICP_BUILD_DIR="$build"
scenario="$root/sim/scenarios/double_pass.json"
crashes=0
start=$(date +%s)
for r in $(seq 1 "$rounds"); do
  dir="$work/r$r"
  mkdir -p "$dir"
  pids=()
  "$build/sim/icp_server" --port 0 --trainer-port 0 --sync --scenario "$scenario" --noise off \
    --quiet >"$dir/server.out" 2>"$dir/server.err" &
  pids+=($!)
  port=
  for _ in $(seq 100); do
    port=$(sed -n 's/^icp_server listening player=\([0-9]*\).*/\1/p' "$dir/server.out")
    [ -n "$port" ] && break
    sleep 0.02
  done
  [ -n "$port" ] || fail "round $r: the server did not start"
  for u in 2 3; do
    swipl "$root/runner/run_agent.pl" --unum "$u" --blackboard "/icpsig$$_${r}_$u" --quiet \
      >"$dir/prolog$u.out" 2>"$dir/prolog$u.err" &
    pids+=($!)
  done
  for u in 2 3; do
    "$build/agent_cpp/icp_agent" --team ICP --unum "$u" --port "$port" \
      --blackboard "/icpsig$$_${r}_$u" --sync --await-controller 10 --wait-controller-ms 3000 \
      >"$dir/agent$u.out" 2>"$dir/agent$u.err" &
    pids+=($!)
  done
  all+=("${pids[@]}")
  # The moment moves through the run: 0.05 s (loading) .. about 2.5 s (playing).
  sleep "$(awk -v r="$r" -v s="${SIGNAL_STEP:-0.27}" 'BEGIN { printf "%.2f", 0.05 + (r % 10) * s }')"
  kill -"${SIGNAL:-TERM}" "${pids[@]}" 2>/dev/null
  k=0
  for p in "${pids[@]}"; do
    # wait at most 5 s for each, then it is a hang
    for _ in $(seq 250); do kill -0 "$p" 2>/dev/null || break; sleep 0.02; done
    if kill -0 "$p" 2>/dev/null; then
      echo "round $r: process $p (#$k) did not stop on SIGTERM"
      kill -KILL "$p" 2>/dev/null
      crashes=$((crashes + 1))
    fi
    wait "$p" 2>/dev/null
    rc=$?
    # a process killed by a signal other than the TERM we sent: crash (the
    # server's own status on SIGTERM is 130, outcome interrupted)
    if [ "$rc" -gt 128 ] && [ "$rc" -ne 143 ] && { [ "$k" -ne 0 ] || [ "$rc" -ne 130 ]; }; then
      echo "round $r: process #$k exited with status $rc (signal $((rc - 128)))"
      crashes=$((crashes + 1))
    fi
    k=$((k + 1))
  done
  for u in 2 3; do
    if grep -qiE 'SIGSEGV|signal 11|segv|segmentation|C-stack|crashed' "$dir/prolog$u.err"; then
      echo "round $r: ICPGolog agent $u crashed:"
      head -20 "$dir/prolog$u.err"
      crashes=$((crashes + 1))
    fi
  done
  rm -f /dev/shm/icpsig$$_${r}_*
done
echo "$rounds rounds in $(( $(date +%s) - start )) s, $crashes crash(es) or hang(s)"
[ "$crashes" -eq 0 ] || fail "$crashes crash(es) or hang(s) in $rounds rounds"
echo "PASS: $rounds rounds, every process stopped cleanly"
