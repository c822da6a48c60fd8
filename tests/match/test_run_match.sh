#!/usr/bin/env bash
# scripts/run_match, a short synchronous match: a 4-4-2 of 11 formation
# bodies against the server's bots, 2 halves of 150 cycles, seed 1, noise
# off. It must end at time_over after 300 cycles with a non-empty outcome
# (score, every body stopped by the runner with status 0), a game log with
# all 22 players on the field in every cycle, no process and no segment
# left, and the replay and scripts/match_stats must read it.
#   tests/match/test_run_match.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/m"

"$root/scripts/run_match" --left formation:"$root/agent_cpp/formations/442.json" --right bots \
  --half-cycles 150 --halves 2 --sync --seed 1 --noise off --replay --build "$build" --out "$out" >"$work/stdout" 2>"$work/stderr" \
  || { echo "run_match failed:"; cat "$work/stdout" "$work/stderr"; exit 1; }
cat "$work/stdout"
last=$(tail -1 "$work/stdout")
[[ "$last" =~ ^MATCH\ score=[0-9]+:[0-9]+\ cycles=300\ outcome=time_over\ died=0\ dir= ]] \
  || { echo "unexpected last line: $last"; exit 1; }
grep -q '^score L442 [0-9]* : [0-9]* BotsR after 300 cycles (time_over)' "$work/stdout"

# the outcome: score, cycles, 11 clients each stopped with status 0
o="$work/outcome"
tr -d ' \n\t' <"$out/outcome.json" >"$o"   # one line without blanks
grep -q '"score":\[[0-9]*,[0-9]*\]' "$o"
grep -q '"cycles":300,' "$o"
grep -q '"server_outcome":"time_over"' "$o"
[ "$(grep -o '"ended":"stopped","exit":0,' "$o" | wc -l)" -eq 11 ] \
  || { echo "not 11 clients stopped with status 0"; cat "$out/outcome.json"; exit 1; }
grep -q '"clients_died":\[\]' "$o"
# each body's peak memory, measured before it was stopped (the issue's target: <= 30 MiB)
grep -o '"peak_rss_mib":[0-9.]*' "$o" | cut -d: -f2 | awk '$1 > 0 && $1 <= 30 { n++ } END { if (n != 11) { print n " of 11 bodies with a peak memory in (0, 30] MiB"; exit 1 } }'

# the game log: cycles 0..300, every one with 22 players, none of them off (state 0)
rcg="$out/run.rcg"
[ "$(grep -c '^(show ' "$rcg")" -eq 301 ] || { echo "not 301 cycles in the log"; exit 1; }
awk '/^\(show /{ n = gsub(/\(\([lr] [0-9]+\) [0-9]+ 0x[0-9a-f]+ /, "&"); off = gsub(/\(\([lr] [0-9]+\) [0-9]+ 0 /, "&");
       if (n != 22 || off != 0) { print "cycle " $2 ": " n " players on the field, " off " off"; bad = 1 } }
     END { exit bad }' "$rcg"

# everything stopped: no body alive, no segment of the run left
while read -r side unum pid; do
  if kill -0 "$pid" 2>/dev/null; then echo "body $side $unum (pid $pid) still runs"; exit 1; fi
done <"$out/clients.pids"
for bb in $(grep -ho 'blackboard /[^ ]*' "$out"/agent_*.err | cut -d' ' -f2); do
  [ ! -e "/dev/shm$bb" ] || { echo "segment $bb left behind"; exit 1; }
done

# the replay of the whole log
grep -q "^replay $out/replay.html" "$work/stdout"
grep -q 'frames' "$out/replay.html"

# the statistics of the match: both teams, possession adding up to 100 %, per half and player
"$root/scripts/match_stats" "$out" >"$work/stats.md"
cat "$work/stats.md"
grep -q '^| l | L442 | ' "$work/stats.md"
grep -q '^| r | BotsR | ' "$work/stats.md"
[ "$(wc -l <"$out/stats_halves.csv")" -eq 5 ] || { echo "not 4 rows per side and half"; cat "$out/stats_halves.csv"; exit 1; }
head -1 "$out/stats_players.csv" | grep -q '^side,player,goals,shots,on_target,passes,completed,pass_pct,dribbles$'
awk -F, 'NR > 1 && $10 != "-" { s += $10 } END { if (s < 99.8 || s > 100.2) { print "possession sums to " s; exit 1 } }' "$out/stats.csv"
echo ok
