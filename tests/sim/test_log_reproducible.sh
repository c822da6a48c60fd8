#!/usr/bin/env bash
# The same scenario and seed give a byte-identical game log and outcome twice
# (noise on, 22 bots, sync mode); another seed gives another log. A run
# stopped by SIGTERM leaves a complete log and an outcome "interrupted".
#   tests/sim/test_log_reproducible.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
server="$build/sim/icp_server"
scenario=sim/scenarios/bots_match.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # seed dir
  "$server" --sync --port 0 --trainer-port 0 --scenario "$scenario" --seed "$1" --noise on \
    --max-cycles 400 --log-dir "$2" --log-name match --quiet > "$2.out"
}
run 42 "$work/a"
run 42 "$work/b"
run 43 "$work/c"

head -1 "$work/a/match.rcg" | grep -qx ULG5 || { echo "log does not start with ULG5"; exit 1; }
shows=$(grep -c '^(show ' "$work/a/match.rcg")
[ "$shows" -eq 401 ] || { echo "expected 401 show lines (cycles 0..400), got $shows"; exit 1; }
cmp "$work/a/match.rcg" "$work/b/match.rcg" || { echo "same seed, different logs"; exit 1; }
cmp <(grep -v "\"log\"" "$work/a/match.json") <(grep -v "\"log\"" "$work/b/match.json") || { echo "same seed, different outcomes"; exit 1; }
if cmp -s "$work/a/match.rcg" "$work/c/match.rcg"; then echo "different seeds, same log"; exit 1; fi
grep -q '"outcome": "cycle_limit"' "$work/a/match.json" || { echo "outcome not cycle_limit"; cat "$work/a/match.json"; exit 1; }
# The bots played: someone kicked and the ball moved from the centre spot.
grep -q '(playmode 1 kick_off_l)' "$work/a/match.rcg" || { echo "no kick-off in the log"; exit 1; }
grep -q '(playmode [0-9]* play_on)' "$work/a/match.rcg" || { echo "the kick-off was never taken"; exit 1; }

# SIGTERM in real-time mode: complete lines, outcome interrupted.
"$server" --port 0 --trainer-port 0 --scenario "$scenario" --seed 1 --log-dir "$work/d" \
  --log-name rt --quiet > "$work/d.out" &
pid=$!
sleep 1.0
kill -TERM "$pid"
wait "$pid" || true
[ -s "$work/d/rt.rcg" ] || { echo "no log after SIGTERM"; exit 1; }
tail -c 1 "$work/d/rt.rcg" | od -An -c | grep -q '\\n' || { echo "log does not end with a newline"; exit 1; }
tail -1 "$work/d/rt.rcg" | grep -q '^(show [0-9]* (pm .*)$' || { echo "last log line incomplete"; exit 1; }
rt_shows=$(grep -c '^(show ' "$work/d/rt.rcg")
[ "$rt_shows" -ge 5 ] || { echo "real time: only $rt_shows cycles in 1 s"; exit 1; }
grep -q '"outcome": "interrupted"' "$work/d/rt.json" || { echo "no interrupted outcome"; exit 1; }
echo "ok: identical logs for seed 42 ($shows cycles), different for 43; SIGTERM after $rt_shows cycles"
