#!/usr/bin/env bash
# `mpirun -np 2 floes ...` as users meet it: a bad key stops every rank with exit code 2 and
# one message (from rank 0); a good run prints one summary that names the rank count, and
# only rank 0 writes files.
set -u
floes="$1"; mpiexec="$2"; scene="$3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok $1"; else echo "FAIL $1"; fail=1; fi; }
run2() { "$mpiexec" --oversubscribe --allow-run-as-root -np 2 "$@"; }

out=$(run2 "$floes" run "$scene" --set no.such.key=1 --out "$work/bad" 2>&1); rc=$?
check bad_key_exit_2 "[ $rc -eq 2 ]"
check bad_key_one_message "[ \$(grep -c \"unknown key 'no.such.key'\" <<< \"\$out\") -eq 1 ]"
check bad_key_nothing_written "[ ! -e '$work/bad/floes_history.nc' ]"

out=$(run2 "$floes" run "$scene" --set run.duration='12 hour' --out "$work/good" 2>&1); rc=$?
check good_exit_0 "[ $rc -eq 0 ]"
check one_summary "[ \$(grep -c 'coupling steps' <<< \"\$out\") -eq 1 ]"
check names_ranks "grep -q '2 MPI ranks' <<< \"\$out\""
check history_written "[ -s '$work/good/floes_history.nc' ]"
check no_temporary_files "[ -z \"\$(ls '$work/good' | grep -e '\.tmp$')\" ]"
# --trace-balance: a line per balance check, as many marked "rebalance" as the summary
# counts; on one rank a note that there are none, and the run goes on.
out=$(run2 "$floes" run "$scene" --set run.duration='12 hour' --out "$work/trace" --trace-balance 2>&1); rc=$?
check trace_exit_0 "[ $rc -eq 0 ]"
check trace_lines "[ \$(grep -c '^floes: balance check, step ' <<< \"\$out\") -gt 0 ]"
n_reb=$(sed -n 's/.* \([0-9]*\) rebalances;.*/\1/p' <<< "$out")
check trace_rebalances_counted "[ \$(grep -c ': rebalance$' <<< \"\$out\") -eq '${n_reb:-x}' ]"
out=$("$floes" run "$scene" --set run.duration='12 hour' --out "$work/trace1" --trace-balance 2>&1); rc=$?
check trace_serial_exit_0 "[ $rc -eq 0 ]"
check trace_serial_note "grep -q 'has no balance checks' <<< \"\$out\""
exit $fail
