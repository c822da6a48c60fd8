#!/usr/bin/env bash
# An ICPGolog agent that ends with an error ends the run at once: a typo in
# --proc, and a user's domain file that clashes with the soccer domain. In
# both cases run_scenario prints the agent's message itself and exits 1,
# long before its --timeout, and leaves no process or shared memory behind.
# An agent that ends without an error leaves the run to the server.
#   tests/scenario/test_agent_error.sh BUILD_DIR
source "$(dirname "$0")/lib.sh"
base="$build/test-logs/scenario"
mkdir -p "$base"

run_failing() {   # run_failing NAME run_scenario-options...: sets $dir, $log, $rc, $secs
  local name=$1; shift
  dir="$base/$name"; log="$dir.log"
  local t0; t0=$(date +%s)
  # --out relative to the folder run_scenario is called from
  ( cd "$base" && bash "$root/scripts/run_scenario" --build "$build" --out "$name" --seed 1 \
       --noise off --timeout 60 --quiet --no-replay "$@" ) >"$log" 2>&1
  rc=$?
  [ -f "$dir/run_id" ] || fail "$name: --out $name did not go to $dir"
  secs=$(( $(date +%s) - t0 ))
  cat "$log"
  [ "$rc" -ne 0 ] || fail "$name: exit status 0"
  [ "$secs" -lt 20 ] || fail "$name: took ${secs}s (the --timeout is 60 s)"
  grep -q '^RESULT ' "$log" && fail "$name: a RESULT line although the agent failed"
  check_clean
}

run_failing agent_error_typo --scenario direct_pass --proc triangle_agnet
has_line "$log" "run_scenario: ICPGolog agent 2 ended with an error (exit 1):"   # before the game: exit status
has_line "$log" "undeclared action_or_procedure triangle_agnet/0"

clash="$base/agent_error_clash.pl"
printf '%% mine\nproc(my_plan, holdBall(2)).\ncont_fluent(ballPos).\n' >"$clash"
run_failing agent_error_clash --scenario direct_pass --domain "$clash" --proc my_plan
has_line "$log" "ended with an error ("
has_line "$log" "$clash:3: in cont_fluent(ballPos/0): ballPos/0 is already declared as a continuous fluent ($root/domain/soccer/soccer.pl:"

printf 'proc(my_plan, [?(prolog(atom_length(_, _))), holdBall(2)]).\n' >"$clash"
run_failing agent_error_runtime --scenario direct_pass --domain "$clash" --proc my_plan
has_line "$log" "ended with an error ("
has_line "$log" "atom_length"

# a missing domain file is refused before anything starts
bash "$root/scripts/run_scenario" --build "$build" --out "$base/agent_error_missing" --quiet \
     --domain "$base/no_such_file.pl" >"$base/agent_error_missing.log" 2>&1
[ $? -eq 2 ] || fail "missing domain file: exit status not 2"
has_line "$base/agent_error_missing.log" "run_scenario: domain file $base/no_such_file.pl not found"
# an agent that ends without an error (done after its one kick) does not end
# the run: the server's outcome does
run_case agent_done_early --scenario direct_pass --proc '[directPass(2, 3, pass_NORMAL)]' --lockstep-timeout 300
expect outcome=controlled success=1
has_line "$dir/prolog2.err" "run_agent 2: done"
grep -q "ended with an error" "$dir.log" && fail "an agent that ended with done was taken for an error"
check_clean
echo "PASS: a typo, a clash and a run-time error end the run at once; a missing domain file is refused"
