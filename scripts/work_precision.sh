#!/usr/bin/env bash
# Work–precision sweeps of the cases with exact answers (VERIFICATION.md D1, D2, D4, T1):
# error against the exact answer vs wall time (median of 3 runs), one CSV and one log-log
# PNG per case in docs/results/ (wp_free_drift, wp_two_discs, wp_bonded_pair, wp_stefan),
# and the machine line in docs/results/wp_machine.txt for docs/results/wp_README.md.
#
# Usage: scripts/work_precision.sh [--with-d10] [--with-arctic] [BUILD_DIR] [REPEAT]
#        (default build-wp, 3)
# Needs the wp_bench target: make -C BUILD_DIR wp_bench. Takes about a minute; --with-d10
# adds the D10 box-test sweeps (wp_box_cyclone.csv/png, single runs, ~2 CPU-minutes);
# --with-arctic the arctic_basin sweeps against the finest run (wp_arctic_basin.csv/png and
# wp_arctic_machine.txt, 4 simulated days per run, single runs, ~15 CPU-minutes);
# --with-arctic-norms the arctic_basin grid-error analysis (arctic_fields runs at 50, 35.4,
# 25, 17.7 and 12.5 km elements, two perturbed runs for the noise floor, cfl 0.5 at 35 and
# 25 km; scripts/wp_arctic_analysis.py -> wp_arctic_norms.csv/png and
# wp_arctic_norms_machine.txt; needs the arctic_fields target; ~4 CPU-minutes).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
d10=0
arctic=0
norms=0
while [[ "${1:-}" == --with-* ]]; do
  case "$1" in
    --with-d10) d10=1 ;;
    --with-arctic) arctic=1 ;;
    --with-arctic-norms) norms=1 ;;
    *) echo "work_precision.sh: unknown option $1 (--with-d10, --with-arctic, --with-arctic-norms)" >&2; exit 2 ;;
  esac
  shift
done
build="${1:-$root/build-wp}"
repeat="${2:-3}"
bench="$build/tests/bench/work_precision/wp_bench"
out="$root/docs/results"
[[ -x "$bench" ]] || { echo "work_precision.sh: $bench not found; run: make -C $build wp_bench" >&2; exit 1; }
mkdir -p "$out"
for c in free_drift two_discs bonded_pair stefan; do
  echo "== $c" >&2
  "$bench" "$c" --repeat "$repeat" > "$out/wp_$c.csv"
done
if [[ $d10 -eq 1 ]]; then
  echo "== box_cyclone" >&2
  "$bench" box_cyclone > "$out/wp_box_cyclone.csv"
fi
if [[ $arctic -eq 1 ]]; then
  echo "== arctic_basin" >&2
  "$bench" arctic_basin --config "$root/configs/arctic_basin.yaml" --days 4 \
    > "$out/wp_arctic_basin.csv"
  {
    echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
    echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) vCPU"
    echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  } > "$out/wp_arctic_machine.txt"
fi
if [[ $norms -eq 1 ]]; then
  echo "== arctic_basin norms" >&2
  fields="$build/tests/bench/work_precision/arctic_fields"
  cfg="$root/configs/arctic_basin.yaml"
  tmp="$(mktemp -d)"
  for r in 50000 35355 25000 17678 12500; do
    "$fields" "$cfg" --radius $r --days 4 > "$tmp/r$r.txt"
  done
  "$fields" "$cfg" --radius 25000 --days 4 --set forcing.wind.speed_scale=15.0015 > "$tmp/r25000p.txt"
  "$fields" "$cfg" --radius 17678 --days 4 --set forcing.wind.speed_scale=15.0015 > "$tmp/r17678p.txt"
  "$fields" "$cfg" --radius 25000 --days 4 --set dynamics.cfl=0.5 > "$tmp/r25000c5.txt"
  "$fields" "$cfg" --radius 35355 --days 4 --set dynamics.cfl=0.5 > "$tmp/r35355c5.txt"
  /usr/bin/python3 "$root/scripts/wp_arctic_analysis.py" "$tmp" "$out/wp_arctic_norms.csv" \
    radius50:r50000:r12500 radius35:r35355:r12500 radius25:r25000:r12500 \
    radius17:r17678:r12500 cfl05_r35:r35355c5:r12500 cfl05_r25:r25000c5:r12500 \
    r25_vs_r17:r25000:r17678 floor25:r25000p:r25000 floor17:r17678p:r17678 > /dev/null
  {
    echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
    echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) vCPU"
    echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  } > "$out/wp_arctic_norms_machine.txt"
  rm -rf "$tmp"
fi
{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) vCPU"
  echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "repeat: $repeat (medians)"
} > "$out/wp_machine.txt"
/usr/bin/python3 "$root/scripts/wp_plot.py" "$out"
