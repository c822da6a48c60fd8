#!/usr/bin/env bash
# The icp_server command line contract: the start line, bad scenario files,
# a port in use, missing clients, the outcome file, scripted play-mode changes.
#   tests/sim/test_server_cli.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
server="$build/sim/icp_server"
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A bad scenario: exit 1 and a message naming the file and the problem.
printf '{"teams": {"left": {"players": [{"unum": 12}]}}}' > "$work/bad.json"
set +e
"$server" --scenario "$work/bad.json" --port 0 --trainer-port 0 >"$work/o1" 2>"$work/e1"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "bad scenario: exit $rc, expected 1"
grep -q "bad.json: teams.left.players\[0\].unum must be 1..11" "$work/e1" || fail "bad scenario message: $(cat "$work/e1")"

# Missing clients: exit 2, outcome missing_clients written.
set +e
"$server" --sync --scenario sim/scenarios/double_pass.json --port 0 --trainer-port 0 \
  --connect-timeout 300 --log-dir "$work/logs" --seed 5 >"$work/o2" 2>"$work/e2"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "missing clients: exit $rc, expected 2"
head -1 "$work/o2" | grep -Eq '^icp_server listening player=[0-9]+ trainer=[0-9]+$' || fail "start line: $(head -1 "$work/o2")"
grep -q '"outcome": "missing_clients"' "$work/logs/double_pass-5.json" || fail "no missing_clients outcome"
grep -q '"scenario": "double_pass"' "$work/logs/double_pass-5.json" || fail "outcome without scenario name"
grep -q '^icp_server outcome=missing_clients cycle=0' "$work/o2" || fail "no outcome line"

# A port in use: a clear error, exit 1.
"$server" --port 0 --trainer-port 0 --scenario sim/scenarios/bots_match.json > "$work/o3" 2>/dev/null &
pids+=($!)
for _ in $(seq 50); do [ -s "$work/o3" ] && break; sleep 0.1; done
port=$(sed -n 's/^icp_server listening player=\([0-9]*\) .*/\1/p' "$work/o3")
[ -n "$port" ] || fail "no start line from the first server"
set +e
"$server" --port "$port" --trainer-port 0 >"$work/o4" 2>"$work/e4"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "port in use: exit $rc, expected 1"
grep -q "bind 127.0.0.1:$port" "$work/e4" || fail "port in use message: $(cat "$work/e4")"

# --playmode-at: the server changes the play mode itself after that cycle
# (as a trainer's change_mode answered in it would); a bad one is refused.
"$server" --sync --scenario sim/scenarios/double_pass.json --port 0 --trainer-port 0 \
  --wait-clients 0 --max-cycles 4 --playmode-at 2:free_kick_r --log-dir "$work/pm" --log-name pm \
  >"$work/o5" 2>"$work/e5" || fail "--playmode-at run: $(cat "$work/e5")"
grep -A1 '"cycle": 2,' "$work/pm/pm.json" | grep -q '"mode": "free_kick_r"' \
  || fail "no free_kick_r at cycle 2: $(grep -A8 referee "$work/pm/pm.json")"
grep -q 'change_mode free_kick_r after cycle 2' "$work/e5" || fail "the change is not reported"
set +e
"$server" --port 0 --trainer-port 0 --playmode-at 5:no_such_mode >"$work/o6" 2>"$work/e6"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "bad --playmode-at: exit $rc, expected 1"
grep -q "bad play-mode change '5:no_such_mode'" "$work/e6" || fail "bad --playmode-at message: $(cat "$work/e6")"

# --help lists the interface options.
help=$("$server" --help)
for opt in --port --trainer-port --sync --scenario --seed --noise --log-dir --max-cycles --quiet --see --playmode-at; do
  grep -q -- "$opt" <<<"$help" || fail "--help does not list $opt"
done
echo "ok: start line, bad scenario, missing clients, port in use, --playmode-at, --help"
