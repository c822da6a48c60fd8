# The runners' process bookkeeping (sourced by scripts/run_scenario and
# scripts/run_match): every process a run starts goes into `pids` and every
# shared-memory segment it names into `shm_names`; `cleanup` stops the
# processes by their pids, newest first (TERM, then KILL after 2 s), and
# removes the segments left behind. Messages start with "$prog:".
pids=()
shm_names=()

stop_pid() {      # stop_pid PID: TERM, wait up to 2 s, then KILL
  local pid=$1 i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null
  for i in $(seq 1 20); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  echo "$prog: process $pid did not stop on SIGTERM, killed" >&2
}

cleanup() {
  local i n
  # in reverse order of starting: bodies, ICPGolog agents, server
  for (( i=${#pids[@]}-1; i>=0; i-- )); do stop_pid "${pids[$i]}"; done
  pids=()
  for n in ${shm_names[@]+"${shm_names[@]}"}; do
    if [ -e "/dev/shm/${n#/}" ]; then
      echo "$prog: shared-memory segment $n was left behind; removed" >&2
      rm -f "/dev/shm/${n#/}"
    fi
  done
  shm_names=()
}

# start_icp_server BIN OUT ARG...: starts BIN ARG... with its output in
# OUT/server.out and OUT/server.err and waits (until $deadline, seconds since
# the epoch) for its line "icp_server listening player=P trainer=T"; sets
# server_pid, player_port and trainer_port, or exits 1 saying why.
start_icp_server() {
  local bin=$1 out=$2 line
  shift 2
  "$bin" "$@" >"$out/server.out" 2>"$out/server.err" &
  server_pid=$!
  pids+=("$server_pid")
  player_port=
  trainer_port=
  while [ -z "$player_port" ]; do
    if ! kill -0 "$server_pid" 2>/dev/null; then
      echo "$prog: the server exited before listening:" >&2; cat "$out/server.err" >&2; exit 1
    fi
    line=$(grep -m1 'icp_server listening' "$out/server.out" 2>/dev/null || true)
    if [ -n "$line" ]; then
      player_port=$(sed -E 's/.*player=([0-9]+).*/\1/' <<<"$line")
      trainer_port=$(sed -E 's/.*trainer=([0-9]+).*/\1/' <<<"$line")
    fi
    [ "$(date +%s)" -lt "$deadline" ] || { echo "$prog: server did not start" >&2; exit 1; }
    sleep 0.05
  done
}
