#!/usr/bin/env bash
# Usage: test_cli.sh FLOES_EXECUTABLE SOURCE_DIR. Each case checks the exit code and the message.
set -u
floes="$1"
src="${2:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

# expect_error NAME EXPECTED_TEXT ARGS...: the command must exit non-zero and print the text.
expect_error() {
  local name="$1" text="$2"
  shift 2
  local out rc
  out="$("$floes" "$@" 2>&1)"
  rc=$?
  if [[ $rc -ne 0 && "$out" == *"$text"* ]]; then
    passed=$((passed + 1))
  else
    echo "FAIL $name: rc=$rc, expected '$text' in: $out"
    failed=$((failed + 1))
  fi
}
expect_ok() {
  local name="$1" text="$2"
  shift 2
  local out rc
  out="$("$floes" "$@" 2>&1)"
  rc=$?
  if [[ $rc -eq 0 && "$out" == *"$text"* ]]; then
    passed=$((passed + 1))
  else
    echo "FAIL $name: rc=$rc, expected success with '$text' in: $out"
    failed=$((failed + 1))
  fi
}

printf 'run:\n  duration: 2 day\ndynamics:\n  cfll: 0.1\n' > "$work/unknown.yaml"
expect_error unknown_key "unknown.yaml:4: unknown key 'dynamics.cfll'; did you mean 'dynamics.cfl'?" \
  validate "$work/unknown.yaml"

printf 'run:\n  coupling_interval: often\n' > "$work/type.yaml"
expect_error wrong_type "type.yaml:2: key 'run.coupling_interval' expects a number in s, got 'often'" \
  validate "$work/type.yaml"

printf 'dynamics:\n  cfl: 3\n' > "$work/range.yaml"
expect_error out_of_range "range.yaml:2: key 'dynamics.cfl' = 3 is out of range [0.001, 0.5]" \
  validate "$work/range.yaml"

printf 'run:\n  duration: 3 kg\n' > "$work/units.yaml"
expect_error wrong_units "units.yaml:2: key 'run.duration': unit 'kg' cannot be converted to 's'" \
  validate "$work/units.yaml"

printf 'run: [1, 2\n' > "$work/bad.yaml"
expect_error malformed "bad.yaml:2: malformed YAML" validate "$work/bad.yaml"

expect_error missing_file "cannot open the configuration file" validate "$work/nope.yaml"
printf 'run:\n  duration: 1 day\n' > "$work/ok.yaml"
expect_error bad_set "--set run.duratin: unknown key 'run.duratin'; did you mean 'run.duration'" \
  validate "$work/ok.yaml" --set run.duratin=1
expect_ok good_set "valid" validate "$work/ok.yaml" --set "run.duration=2 day"

printf 'run:\n  duration: 90 minute\n  coupling_interval: 1 hour\n' > "$work/whole.yaml"
expect_error not_whole "key 'run.duration': must be a whole number of run.coupling_interval" \
  run "$work/whole.yaml" --out "$work/out_whole" --quiet
[[ -e "$work/out_whole/history.nc" ]] && { echo "FAIL not_whole: output written"; failed=$((failed + 1)); }

expect_ok describe "dynamics.cfl  (double)" describe
expect_ok version "floes " --version
"$floes" default-scene > "$work/default.yaml"
expect_ok default_valid "valid" validate "$work/default.yaml"

# A bonded pair pulled apart: the tension break is written to the bond-break file, with the
# two element ids, and the file is complete (no temporary name left).
if [[ -n "$src" ]]; then
  "$floes" run "$src/configs/bonded_pair.yaml" --out "$work/bp" --quiet
  if grep -q "^0\.[0-9]*,[0-9.e+]*,[0-9.e+]*,tension,0,1$" "$work/bp/floes_bond_breaks.csv" 2>/dev/null &&
     [[ ! -e "$work/bp/floes_bond_breaks.csv.tmp" ]]; then
    passed=$((passed + 1))
  else
    echo "FAIL bond_breaks: no tension break of bond 0-1 in $work/bp/floes_bond_breaks.csv"
    cat "$work/bp/floes_bond_breaks.csv" 2>/dev/null
    failed=$((failed + 1))
  fi
fi

echo "cli: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
