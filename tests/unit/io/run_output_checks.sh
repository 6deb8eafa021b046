#!/bin/sh
# Writes a sample history through the real path and checks it with check_output.py
# (xarray), ncdump -h and cdo sinfo. Exit 77 (skipped) only when a tool is missing.
# usage: run_output_checks.sh WRITE_SAMPLE_HISTORY SOURCE_DIR
set -u
prog=$1
src=$2
out=sample_output
rm -rf "$out" sample_output.log
"$prog" "$out" > sample_output.log || { cat sample_output.log; echo "write_sample_history failed"; exit 1; }
cat sample_output.log
# The element total as the program summed it (the elements do not move in the sample).
element_area=$(awk '/^element_ice_area_m2/ {print $2}' sample_output.log)
hist=$out/floes_history.nc
elem=$out/floes_elements.nc
[ -f "$hist" ] || { echo "missing $hist"; exit 1; }
[ ! -e "$hist.tmp" ] || { echo "temporary file $hist.tmp left behind"; exit 1; }
skipped=""
if /usr/bin/python3 -c "import xarray" 2>/dev/null; then
  /usr/bin/python3 "$src/scripts/check_output.py" "$hist" --elements "$elem" \
    --element-area "$element_area" || exit 1
  if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    /usr/bin/python3 "$src/scripts/plot_fields.py" "$hist" --var siconc --out "$out" || exit 1
    [ -s "$out/floes_history_siconc.png" ] && [ -s "$out/floes_history_series.png" ] ||
      { echo "plot_fields.py did not write its PNGs"; exit 1; }
  else
    skipped="$skipped python3-matplotlib"
  fi
else
  skipped="$skipped python3-xarray"
fi
if command -v ncdump >/dev/null 2>&1; then
  ncdump -h "$hist" > "$out/ncdump.txt" || { echo "ncdump -h $hist failed"; exit 1; }
  ncdump -h "$elem" > /dev/null || { echo "ncdump -h $elem failed"; exit 1; }
else
  skipped="$skipped ncdump(netcdf-bin)"
fi
if command -v cdo >/dev/null 2>&1; then
  cdo sinfo "$hist" > "$out/cdo_sinfo.txt" 2>&1 || { cat "$out/cdo_sinfo.txt"; echo "cdo sinfo failed"; exit 1; }
  if grep -qiE "warning|error" "$out/cdo_sinfo.txt"; then
    cat "$out/cdo_sinfo.txt"; echo "cdo sinfo complained"; exit 1
  fi
else
  skipped="$skipped cdo"
fi
if [ -n "$skipped" ]; then
  echo "SKIPPED checks, tools not installed:$skipped"
  exit 77
fi
echo "output checks passed"
