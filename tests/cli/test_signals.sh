#!/usr/bin/env bash
# SIGINT and SIGTERM end every icpgolog command within 1 s, the trace
# flushed (docs/INTERPRETER.md section 10): a run busy in a loop, a
# projection that forks for half a minute, a check stuck in a domain's
# declaration body.
set -euo pipefail
cd "$(dirname "$0")/../.."
icp=interpreter/icpgolog
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat >"$tmp/busy.pl" <<'DOM'
prim_action(a). poss(a, true).
prim_fluent(n). initial_val(n, 0).
causes_val(a, n, n + 1, true).
proc(busy, [a, spin]).
proc(spin, [?(n = 1), spin]).
proc(forks, while(true, [a, prob(0.5, a, a)])).
DOM
cat >"$tmp/stuck.pl" <<'DOM'
prim_fluent(x) :- repeat, fail.
DOM

# expect_signal SIGNAL EXITCODE -- command...: start it, let it get busy,
# send SIGNAL, and require it to end within 1 s with EXITCODE.
expect_signal() {
  local sig=$1 code=$2; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err" &
  local pid=$!
  sleep 1.5
  kill -0 "$pid" || { echo "FAIL: $* ended before the signal"; cat "$tmp/err"; exit 1; }
  local t0 t1 rc=0
  t0=$(date +%s%N)
  kill -s "$sig" "$pid"
  wait "$pid" || rc=$?
  t1=$(date +%s%N)
  local ms=$(( (t1 - t0) / 1000000 ))
  echo "$sig -> $* : exit $rc after $ms ms"
  [ "$rc" -eq "$code" ] || { echo "FAIL: exit $rc, expected $code"; cat "$tmp/err"; exit 1; }
  [ "$ms" -lt 1000 ] || { echo "FAIL: took $ms ms"; exit 1; }
  grep -q "icpgolog: interrupted (SIG" "$tmp/err" || { echo "FAIL: no message"; cat "$tmp/err"; exit 1; }
}

expect_signal TERM 143 -- $icp run "$tmp/busy.pl" busy --max-silent 1000000000 --trace-json "$tmp/trace.jsonl"
# the trace is flushed: the action before the loop, then the end
head -1 "$tmp/trace.jsonl" | grep -q '"action":"a"' || { echo "FAIL: trace not flushed"; cat "$tmp/trace.jsonl"; exit 1; }
tail -1 "$tmp/trace.jsonl" | grep -q '"kind":"end", "status":"interrupted(term)"' \
  || { echo "FAIL: no end line"; cat "$tmp/trace.jsonl"; exit 1; }
grep -q '^send(a)$' "$tmp/out" && grep -q '^END(interrupted(term))$' "$tmp/out" \
  || { echo "FAIL: human trace"; cat "$tmp/out"; exit 1; }

expect_signal INT 130 -- $icp run "$tmp/busy.pl" busy --max-silent 1000000000 --quiet
expect_signal TERM 143 -- $icp project "$tmp/busy.pl" 'pproj(true, forks)'
expect_signal INT 130 -- $icp project "$tmp/busy.pl" 'pproj(true, forks)'
expect_signal TERM 143 -- $icp check "$tmp/stuck.pl"
expect_signal INT 130 -- $icp check "$tmp/stuck.pl"
echo ok
