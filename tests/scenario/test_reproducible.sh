#!/usr/bin/env bash
# Two runs of the double pass with the same seed (sync, no noise) give the
# same game log byte for byte: the cycle gate keeps the server in step
# with both ICPGolog agents, whatever the machine's load.
#   tests/scenario/test_reproducible.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
run_case reproducible_a --scenario double_pass
a="$dir"
run_case reproducible_b --scenario double_pass
b="$dir"
cmp "$a/run.rcg" "$b/run.rcg" || fail "the two game logs differ"
for p in 2 3; do
  diff <(cut -c1-400 "$a/trace$p.jsonl") <(cut -c1-400 "$b/trace$p.jsonl") >/dev/null \
    || fail "player $p's traces differ"
done
echo "PASS: identical game logs and traces ($(wc -l <"$a/run.rcg") log lines)"
