#!/usr/bin/env bash
# bench_p2_mpi.sh: P2, DEMSI's bonded Hopkins plate (configs/p2_plate.yaml), through the floes
# driver on 1 and 2 MPI ranks (docs/results/mpi_p2.md). Runs alternate (10k np1, 10k np2,
# 100k np1, 100k np2, ...) so that the load of a shared machine falls on all of them alike;
# medians of --reps repetitions are printed with the 2-rank speed-up and efficiency and the
# ratio to DEMSI's figures on this machine.
#
#   scripts/bench_p2_mpi.sh [--reps 3] [--floes build-p2m/src/driver/floes]
#                           [--steps-10k 22000] [--steps-100k 2500] [--quick]
#                           [--sizes '57 182'] [--work /tmp/floes_p2_bench]
#
# Sizes are plate rings: 57 rings = 9,919 discs, 182 rings = 99,919 (scripts/p2_plate.py).
# Steps: DEMSI's counts by default (22,000 at 9,919 discs, 2,500 at 99,919; dt = 0.4 s);
# --quick: 2,000 and 250. The grid is sized to each plate (20 km cells, 50 km of open water
# around it).
# DEMSI (../shared/peers/demsi/README.md, gran/hopkins all bonded, measured on this machine on
# 2026-12-12, median of 3): 9,919 discs 6.62 M element-steps/s on 1 rank, 10.12 M on 2;
# 99,919 discs 6.04 M and 11.94 M.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
reps=3; floes="$here/build-p2m/src/driver/floes"; s10k=22000; s100k=2500; sizes="57 182"
work=/tmp/floes_p2_bench
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps="$2"; shift 2 ;;
    --floes) floes="$2"; shift 2 ;;
    --steps-10k) s10k="$2"; shift 2 ;;
    --steps-100k) s100k="$2"; shift 2 ;;
    --quick) s10k=2000; s100k=250; shift ;;
    --sizes) sizes="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    *) echo "bench_p2_mpi.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$floes" ] || { echo "bench_p2_mpi.sh: $floes not found (build first, or --floes PATH)" >&2; exit 2; }
mkdir -p "$work"
mpirun_n() { local n="$1"; shift; mpirun --allow-run-as-root --oversubscribe -np "$n" "$@"; }
scene="$here/configs/p2_plate.yaml"
dx=20000
declare -A args
for rings in $sizes; do
  file="$work/p2_plate_$rings.txt"
  gen=$(/usr/bin/python3 "$here/scripts/p2_plate.py" "$rings" "$file")
  read -r _ lx ly < <(grep '^domain' <<< "$gen")
  nx=$(/usr/bin/python3 -c "import math; print(math.ceil($lx / $dx))")
  ny=$(/usr/bin/python3 -c "import math; print(math.ceil($ly / $dx))")
  case "$rings" in 57) steps=$s10k ;; 182) steps=$s100k ;; *) steps=$s100k ;; esac
  dur=$(/usr/bin/python3 -c "print(f'{$steps * 0.4:g}')")
  args[$rings]="--set packing.file=$file --set grid.nx=$nx --set grid.ny=$ny --set grid.dx=$dx --set grid.dy=$dx --set run.duration=${dur}s --set run.coupling_interval=${dur}s"
  echo "# $rings rings: $(head -1 <<< "$gen"); grid $nx x $ny cells of $dx m; $steps steps of 0.4 s"
done
results="$work/results.txt"; : > "$results"
echo "# $(date -u) $(uptime) | $(nproc) CPUs | $(git -C "$here" rev-parse --short HEAD)$(git -C "$here" diff --quiet HEAD -- src || echo ' (src modified)')" | tee -a "$results"
for rep in $(seq 1 "$reps"); do
  for rings in $sizes; do
    for np in 1 2; do
      # shellcheck disable=SC2086
      out=$(mpirun_n "$np" "$floes" run "$scene" --out "$work/out" ${args[$rings]} 2>&1) || {
        echo "$out" >&2; exit 1; }
      sub=$(sed -n 's/.* \([0-9]*\) sub-steps, \([0-9]*\) elements.*/\1/p' <<< "$out")
      n=$(sed -n 's/.*sub-steps, \([0-9]*\) elements.*/\1/p' <<< "$out")
      rate=$(sed -n 's/.* \([0-9.e+]*\) element-steps\/s.*/\1/p' <<< "$out")
      wall=$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' <<< "$out")
      breaks=$(($(wc -l < "$work/out/floes_bond_breaks.csv") - 2))
      echo "floes p2 np$np rep$rep elements $n wall $wall s element-steps/s $rate sub-steps $sub breaks $breaks load $(cut -d' ' -f1 /proc/loadavg)" | tee -a "$results"
      if [ "$np" = 2 ]; then
        grep 'per rank (least - most)' <<< "$out" | sed 's/^/#   /' | tee -a "$results"
      fi
    done
  done
done
python3 - "$results" <<'PY'
import sys, statistics as st, collections
demsi = {9919: (6.62e6, 10.12e6), 99919: (6.04e6, 11.94e6)}
rates = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    if not line.startswith('floes '): continue
    w = line.split()
    rates[(int(w[5]), w[2])][w[3]] = float(w[10])
print("\nmedians (element-steps/s), 2-rank speed-up rate(np2) / rate(np1) and efficiency = speed-up / 2;"
      "\nratio to DEMSI gran/hopkins all bonded on this machine (2026-12-12: 6.62/10.12 M at 9,919, 6.04/11.94 M at 99,919)")
for n in sorted({k[0] for k in rates}):
    r1 = rates[(n, 'np1')]; r2 = rates[(n, 'np2')]
    m1 = st.median(r1.values()); m2 = st.median(r2.values())
    per = ' '.join(f"{r2[k] / r1[k]:.2f}" for k in sorted(r1) if k in r2)
    line = f"{n:6d} elements  np1 {m1:10.4g}  np2 {m2:10.4g}  speed-up {m2 / m1:5.2f} (per rep {per})  efficiency {m2 / (2 * m1):5.2f}"
    if n in demsi:
        d1, d2 = demsi[n]
        line += f"  vs DEMSI np1 {m1 / d1:5.2f}x  np2 {m2 / d2:5.2f}x"
    print(line)
PY
echo "# end $(date -u) $(uptime)"
