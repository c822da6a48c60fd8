#!/usr/bin/env bash
# The randomized double-pass suite in small (make experiments runs 100
# seeds): two seeded variants end to end, the table with its calibration
# section and Brier score is written, and every decision the report read
# from the traces carries a projected probability and a judgement (0, 1,
# or "cut": cut off by the end of the run). No success rate is
# asserted: that is the experiment's.
source "$(dirname "$0")/lib.sh"
out="$build/test-logs/suite"
rm -rf "$out"
mkdir -p "$out"
bash "$root/scripts/run_batch" --build "$build" -n 2 --perturb 4 --out "$out" \
     --report "$out/table.md" >"$out.log" 2>&1 || { cat "$out.log"; fail "run_batch failed"; }
table="$out/table.md"
has_line "$table" "## Calibration"
has_line "$table" "Brier score:"
grep -qE '^\| 2 \| [0-9]+ \(' "$table" || fail "no summary row for 2 runs in $table"
for s in 1 2; do
  [ -f "$out/on/variant$s.json" ] || fail "variant $s was not written"
  sum="$out/on/s$s/summary.json"
  [ -f "$sum" ] || fail "run $s has no summary"
  swipl -g "use_module(library(http/json)), open('$sum', read, In), json_read_dict(In, D), close(In),
            get_dict(decisions, D, Ds), Ds = [_|_],
            forall(member(X, Ds), ( get_dict(prob, X, P), number(P), P >= -1.0e-9, P =< 1 + 1.0e-9,
                                    get_dict(success, X, S), ( memberchk(S, [0, 1]) -> true ; atom_string(cut, S) ) )),
            halt(0)" -t 'halt(1)' || fail "run $s: no decisions with probabilities in $sum"
done
# the same seed gives the same variant
bash -c "swipl '$root/runner/perturb_scenario.pl' --seed 1 --perturb 4 --out '$out/again.json'"
cmp -s "$out/again.json" "$out/on/variant1.json" || fail "variant 1 is not reproducible"
echo "PASS: suite smoke ($(grep -c . "$table") table lines)"
