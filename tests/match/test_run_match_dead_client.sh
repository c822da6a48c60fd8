#!/usr/bin/env bash
# scripts/run_match goes on without a body that dies: one half of 1000
# synchronous cycles, a 4-3-3 against the bots; once the log has reached
# cycle 50 the body l 5 is killed (SIGKILL). The match must still end at
# time_over after 1000 cycles, and the outcome must report l 5 as died
# with status 137 at a cycle >= 50 and the server as having dropped it.
#   tests/match/test_run_match_dead_client.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
runner=
trap '[ -z "$runner" ] || kill "$runner" 2>/dev/null || true; rm -rf "$work"' EXIT
out="$work/m"

"$root/scripts/run_match" --left formation:"$root/agent_cpp/formations/433.json" --right bots \
  --half-cycles 1000 --halves 1 --seed 3 --noise off --build "$build" --out "$out" \
  >"$work/stdout" 2>"$work/stderr" &
runner=$!
# the log grows one cycle at a time; the runner is held by the server's
# synchronous wait, so the match cannot end before the kill lands
cycle=0
until [ "$cycle" -ge 50 ]; do
  kill -0 "$runner" 2>/dev/null || { echo "run_match ended early:"; cat "$work/stdout" "$work/stderr"; exit 1; }
  cycle=$(grep -o '^(show [0-9]*' "$out/run.rcg" 2>/dev/null | tail -1 | cut -d' ' -f2 || true)
  cycle=${cycle:-0}
  sleep 0.02
done
pid=$(awk '$1 == "l" && $2 == 5 { print $3 }' "$out/clients.pids")
kill -KILL "$pid"
rc=0
wait "$runner" || rc=$?
runner=
cat "$work/stdout" "$work/stderr"
[ "$rc" -eq 0 ] || { echo "run_match exit $rc"; exit 1; }
tail -1 "$work/stdout" | grep -q '^MATCH score=[0-9]*:[0-9]* cycles=1000 outcome=time_over died=1 '
grep -q 'the body l 5 exited with status 137 at cycle [0-9]*; the match goes on without it' "$work/stderr"
died=$(awk '$1 == "l" && $2 == 5' "$out/clients.tsv")
read -r _ _ _ ended status at _ <<<"$died"
[ "$ended" = died ] && [ "$status" -eq 137 ] && [ "$at" -ge 50 ] && [ "$at" -lt 1000 ] \
  || { echo "l 5 in the outcome: $died"; exit 1; }
grep -q '"dropped_clients": *1' "$out/outcome.json"
tr -d ' \n' <"$out/outcome.json" | grep -q '"clients_died":\[{"cpu_seconds":null,"cycle":[0-9]*,"ended":"died","exit":137,"peak_rss_mib":null,"pid":[0-9]*,"side":"l","unum":5}\]'
echo ok
