#!/usr/bin/env bash
# The game log is a standard rcg (issue 16 item 1): every (show ...) carries
# all 22 player slots, as rcssserver writes them. Checked with a strict reader
# written from rcssserver's format (tests/sim/rcg_strict.pl, Prolog; the
# writer is C++), which must also accept rcssserver 19's own log
# (tests/sim/fixtures/rcssserver19.rcg, written by rcssserver 19.0.0).
#   tests/sim/test_rcg_all_slots.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
server="$build/sim/icp_server"
[ -x "$server" ] || { echo "test_rcg_all_slots: $server not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check() { swipl "$root/tests/sim/rcg_strict.pl" "$1"; }

out=$(check "$root/tests/sim/fixtures/rcssserver19.rcg")
[ "$out" = "rcg ok: 3 shows, version 6" ] || { echo "rcssserver's own log: $out" >&2; exit 1; }

# The double pass has 4 players of 22: the log still writes every slot.
timeout 30 "$server" --port 0 --trainer-port 0 --sync --scenario "$root/sim/scenarios/double_pass.json" \
  --log-dir "$work" --log-name game --max-cycles 30 --wait-clients 0 --noise off --quiet
out=$(check "$work/game.rcg")
shows=$(grep -c '^(show ' "$work/game.rcg")
[ "$out" = "rcg ok: $shows shows, version 5" ] && [ "$shows" -ge 5 ] \
  || { echo "our log: $out ($shows shows)" >&2; exit 1; }
echo "test_rcg_all_slots: ok ($shows shows of 22 slots; rcssserver's log accepted)"
