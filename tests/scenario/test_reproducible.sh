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
# The traces up to the outcome (after it, the agents run on until stopped),
# without the waits (whether an agent blocks once more before the first
# world arrives depends on process scheduling): every event with its cycle,
# i.e. the same decisions, projections and actions at the same cycles. The
# body hands a cycle's events over in one batch and ends the cycle only
# when its agent has dealt with all of them, so nothing here depends on
# which process was faster.
upto() { awk -v end="$end" '/"kind":"wait"/ { next } match($0, /"time":[0-9.]+/) { t = substr($0, RSTART+7, RLENGTH-7) + 0; if (t < end) print }' "$1"; }
for p in 2 3; do
  [ "$(upto "$a/trace$p.jsonl" | wc -l)" -gt 10 ] || fail "player $p's trace is too short"
  diff <(upto "$a/trace$p.jsonl") <(upto "$b/trace$p.jsonl") >/dev/null \
    || { diff <(upto "$a/trace$p.jsonl") <(upto "$b/trace$p.jsonl") | head -6; fail "player $p's traces differ before cycle $end"; }
done
echo "PASS: identical game logs and traces ($(wc -l <"$a/run.rcg") log lines)"
