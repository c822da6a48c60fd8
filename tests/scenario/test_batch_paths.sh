#!/usr/bin/env bash
# run_batch on a user's scenario file given relative to the caller's folder
# (one external player: the goal shot): the runs, the table and the
# report's text go where and say what they should: the scenario file by
# its path (not sim/scenarios/<path>.json.json), one agent (not "two"),
# the table under the scenario's own name.
#   tests/scenario/test_batch_paths.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
work="$build/test-logs/batch_paths"
rm -rf "$work"; mkdir -p "$work"
cp "$root/sim/scenarios/goal_shot.json" "$work/my_shot.json"
( cd "$work" && bash "$root/scripts/run_batch" --build "$build" -n 1 --noise off \
       --scenario my_shot.json --out runs --report table.md ) >"$work.log" 2>&1 ||
  { cat "$work.log"; fail "run_batch failed"; }
table="$work/table.md"
[ -f "$table" ] || { cat "$work.log"; fail "no table at $table"; }
[ -f "$work/runs/off/s1/summary.json" ] || fail "the run is not under $work/runs"
has_line "$table" "# my_shot over many seeds"
# (a file inside the repository is named from its root, as make test's
# build/ is; one outside it by its absolute path)
shown="$work/my_shot.json"
case "$shown" in "$root"/*) shown=${shown#"$root"/} ;; esac
has_line "$table" "the scenario \`$shown\` end to end"
has_line "$table" "one basic agent, one ICPGolog agent running \`soccer_agent\`), 1 seed without noise and 0 seeds with the server's noise"
grep -qF "sim/scenarios/" "$table" && fail "the table names sim/scenarios/: $(grep -F sim/scenarios/ "$table")"
grep -qE '^\| off \| 1 \| 1 \|' "$table" || { cat "$table"; fail "no successful run in the table"; }
# the shipped scenario by name is named by its path in the repository
swipl "$root/runner/batch_table.pl" --dir "$work/runs" --scenario double_pass \
      --scenario-file "$root/sim/scenarios/double_pass.json" --root "$root" -n 1 >"$work/named.md"
has_line "$work/named.md" "the scenario \`sim/scenarios/double_pass.json\` end to end (soccer server in synchronous mode, two basic agents, two ICPGolog agents running \`soccer_agent\`)"
# --help is the usage text only, on stdout, exit 0
bash "$root/scripts/run_batch" --help >"$work/help.txt" 2>"$work/help.err" || fail "run_batch --help failed"
[ -s "$work/help.err" ] && fail "run_batch --help wrote to stderr"
grep -qE 'set -uo|^caller=' "$work/help.txt" && fail "run_batch --help prints shell"
has_line "$work/help.txt" "--domain FILE"
echo "PASS: run_batch paths and texts"
