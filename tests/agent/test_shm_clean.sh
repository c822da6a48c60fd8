#!/usr/bin/env bash
# A killed body leaves its segment (issue 17 item 7): scripts/shm_clean lists
# it as stale beside a live body's (in use) and another user's (foreign),
# and with --remove removes only the stale one; a body started again on the
# name of a killed one takes its segment over (generation 2).
#   tests/agent/test_shm_clean.sh BUILD_DIR
kill_signal=KILL
source "$(dirname "$0")/lib.sh" "${1:-build}" shmclean
prefix="icp_bb_shmclean_$$_"
clean() { bash "$root/scripts/shm_clean" --prefix "$prefix" "$@"; }
trap 'cleanup; rm -f /dev/shm/${prefix}*' EXIT

body() {   # body NAME LOG: a body that waits 30 s for a controller, in the background
  "$build/agent_cpp/icp_agent" --team shm --unum 2 --port 9 --blackboard "/$prefix$1" \
    --await-controller 30 2>"$work/$2" &
  pids+=($!)
  for _ in $(seq 100); do
    [ -e "/dev/shm/$prefix$1" ] && grep -q "blackboard" "$work/$2" && return 0
    sleep 0.05
  done
  echo "body $1 did not create its blackboard"; cat "$work/$2"; exit 1
}

body killed killed.log
killed_pid=${pids[-1]}
body live live.log
kill -KILL "$killed_pid"
wait "$killed_pid" 2>/dev/null || true
[ -e "/dev/shm/${prefix}killed" ] || { echo "the killed body's segment is gone already"; exit 1; }
if [ "$(id -u)" -eq 0 ]; then   # another user's segment: only root can make one here
  : >"/dev/shm/${prefix}foreign"
  chown 65534 "/dev/shm/${prefix}foreign"
fi

clean >"$work/list.txt"
cat "$work/list.txt"
grep -q "^stale    /${prefix}killed  mapped by no process (--remove removes it)" "$work/list.txt"
grep -q "^in-use   /${prefix}live  mapped by ${pids[-1]}(icp_agent)" "$work/list.txt"
if [ "$(id -u)" -eq 0 ]; then
  grep -q "^foreign  /${prefix}foreign  owned by uid 65534" "$work/list.txt"
fi

clean --remove >"$work/remove.txt"
cat "$work/remove.txt"
grep -q "^stale    /${prefix}killed  mapped by no process: removed" "$work/remove.txt"
grep -q "1 stale segment(s) removed" "$work/remove.txt"
[ ! -e "/dev/shm/${prefix}killed" ] || { echo "the stale segment is still there"; exit 1; }
[ -e "/dev/shm/${prefix}live" ] || { echo "the live body's segment was removed"; exit 1; }
if [ "$(id -u)" -eq 0 ]; then
  [ -e "/dev/shm/${prefix}foreign" ] || { echo "another user's segment was removed"; exit 1; }
fi

# The next body on a killed body's name takes the segment over.
kill -KILL "${pids[-1]}"
wait "${pids[-1]}" 2>/dev/null || true
body live again.log
cat "$work/again.log"
grep -q "blackboard /${prefix}live (generation 2)" "$work/again.log"
echo "PASS"
