#!/usr/bin/env bash
# `floes run --restart FILE` (R1 through the command line): the restart scene run for 1 day
# in one go and as 12 h + --restart + 12 h writes byte-identical final restart files;
# a missing restart file and one from another grid are one clear error naming the file, exit 2.
set -u
floes="$1"
scene="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL $1"; fail=1; else echo "ok $1"; fi; }

"$floes" run "$scene" -q --out "$work/whole" --set run.duration="1 day"
"$floes" run "$scene" -q --out "$work/first" --set run.duration="12 hour"
"$floes" run "$scene" -q --out "$work/second" --set run.duration="1 day" \
  --restart "$work/first/floes_restart.2000-03-01-43200.nc"
check continued_exactly \
  "cmp '$work/whole/floes_restart.2000-03-02-00000.nc' '$work/second/floes_restart.2000-03-02-00000.nc'"

err=$("$floes" run "$scene" -q --out "$work/x" --restart "$work/none.nc" 2>&1); rc=$?
check missing_file "[ $rc -eq 2 ] && [[ \"\$err\" == *'$work/none.nc: restart file not found'* ]]"

err=$("$floes" run "$scene" -q --out "$work/y" --set grid.nx=3 \
  --restart "$work/first/floes_restart.2000-03-01-43200.nc" 2>&1); rc=$?
check other_grid "[ $rc -eq 2 ] && [[ \"\$err\" == *'floes_restart.2000-03-01-43200.nc: cannot restart from this file: restart written for a different configuration'* ]]"
exit $fail
