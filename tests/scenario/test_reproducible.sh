#!/usr/bin/env bash
# Two runs of the double pass with the same seed (sync, no noise) give the
# same game log byte for byte: the bodies' lockstep keeps the server in
# step with both ICPGolog agents, whatever the machine's load.
#   tests/scenario/test_reproducible.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case reproducible_a --scenario double_pass
a="$dir"
run_case reproducible_b --scenario double_pass
b="$dir"
cmp "$a/run.rcg" "$b/run.rcg" || fail "the two game logs differ"
end=$(sed -E 's/.* cycles=([0-9]+) .*/\1/' <<<"$result")
end=$((end - 2))   # the last cycles are cut off by the end of the run
# the traces up to the outcome (after it, the agents run on until stopped),
# without the waits: whether an agent blocks once more before a world update
# arrives depends on process scheduling, what it decides and sends does not
# Every event before the end, without its cycle: the same decisions, projections
# and actions in the same order. (The cycle at which an agent notices a
# teammate's ability has ended may differ by one between runs with identical
# game logs: it depends on whether the body's event for it arrives before or
# after the agent has reported the cycle done.)
upto() { awk -v end="$end" '/"kind":"wait"/ { next } match($0, /"time":[0-9.]+/) { t = substr($0, RSTART+7, RLENGTH-7) + 0; if (t < end) { sub(/, "time":[0-9.]+/, ""); print } }' "$1"; }
for p in 2 3; do
  [ "$(upto "$a/trace$p.jsonl" | wc -l)" -gt 10 ] || fail "player $p's trace is too short"
  diff <(upto "$a/trace$p.jsonl") <(upto "$b/trace$p.jsonl") >/dev/null \
    || fail "player $p's traces differ before cycle $end"
done
echo "PASS: identical game logs and traces ($(wc -l <"$a/run.rcg") log lines)"
