#!/usr/bin/env bash
# bench_ab.sh: two floes binaries on the same case, alternating run by run (A, B, A, B, ...),
# so that a shared machine's slow spells fall on both alike (docs/results/mpi.md, the A/B
# comparisons). Prints one line per run (wall time of the run loop; per-rank forces and halo
# waits from the run summary), then the medians and the per-pair ratio B / A.
#
#   scripts/bench_ab.sh --a OLD/floes --b NEW/floes [--case p2|bonded|p1] [--np 2]
#                       [--pairs 5] [--rings 57] [--steps 22000] [--radius 0.44]
#                       [--duration '1 min'] [--work /tmp/floes_ab]
#
# cases:
#   p2:     DEMSI's bonded plate (configs/p2_plate.yaml) of --rings rings (57: 9,919 discs,
#           182: 99,919), --steps sub-steps of 0.4 s (the command of scripts/bench_p2_mpi.sh)
#   bonded: the default scene at --radius km (0.44: 1M elements), hopkins, --duration
#           (the bonded case of scripts/bench_mpi.sh)
#   p1:     P1 at 1M, 300 sub-steps; --work must hold p1_packing.txt from
#           scripts/bench_mpi.sh --rx 10 --ry 10 --cases p1 --work DIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
a=""; b=""; case_=p2; np=2; pairs=5; rings=57; steps=22000; radius=0.44; duration="1 min"
work=/tmp/floes_ab
while [ $# -gt 0 ]; do
  case "$1" in
    --a) a="$2"; shift 2 ;;
    --b) b="$2"; shift 2 ;;
    --case) case_="$2"; shift 2 ;;
    --np) np="$2"; shift 2 ;;
    --pairs) pairs="$2"; shift 2 ;;
    --rings) rings="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --radius) radius="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    *) echo "bench_ab.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
for bin in "$a" "$b"; do
  if [ -z "$bin" ] || [ ! -x "$bin" ]; then
    echo "bench_ab.sh: give two floes binaries: --a PATH --b PATH" >&2; exit 2
  fi
done
mkdir -p "$work"
case "$case_" in
  p2)
    scene="$here/configs/p2_plate.yaml"
    file="$work/p2_plate_$rings.txt"
    gen=$(/usr/bin/python3 "$here/scripts/p2_plate.py" "$rings" "$file")
    read -r _ lx ly < <(grep '^domain' <<< "$gen")
    dx=20000
    nx=$(/usr/bin/python3 -c "import math; print(math.ceil($lx / $dx))")
    ny=$(/usr/bin/python3 -c "import math; print(math.ceil($ly / $dx))")
    dur=$(/usr/bin/python3 -c "print(f'{$steps * 0.4:g}')")
    opts=(--set "packing.file=$file" --set "grid.nx=$nx" --set "grid.ny=$ny" --set "grid.dx=$dx"
          --set "grid.dy=$dx" --set "run.duration=${dur}s" --set "run.coupling_interval=${dur}s") ;;
  bonded)
    scene="$here/configs/default.yaml"
    opts=(--set "packing.radius=$radius km" --set io.history.enabled=false
          --set restart.at_end=false --set thermo.model=none --set parallel.dynamics=decomposed
          --set "run.duration=$duration" --set "run.coupling_interval=$duration") ;;
  p1)
    [ -s "$work/p1_packing.txt" ] || { echo "bench_ab.sh: $work/p1_packing.txt missing: run scripts/bench_mpi.sh --rx 10 --ry 10 --cases p1 --work $work first" >&2; exit 2; }
    scene="$here/configs/p1_packing.yaml"
    opts=(--set "packing.radius=0.44 km" --set io.history.enabled=false --set restart.at_end=false
          --set thermo.model=none --set parallel.dynamics=decomposed --set run.duration=0.042s
          --set run.coupling_interval=0.042s --set "packing.file=$work/p1_packing.txt"
          --set grid.nx=100 --set grid.ny=100) ;;
  *) echo "bench_ab.sh: unknown case $case_ (p2, bonded or p1)" >&2; exit 2 ;;
esac
results="$work/ab.txt"; : > "$results"
echo "# $(date -u) $(uptime) | case $case_ np $np | A $a | B $b" | tee -a "$results"
for p in $(seq 1 "$pairs"); do
  for which in A B; do
    bin="$a"; [ "$which" = B ] && bin="$b"
    out=$(mpirun --allow-run-as-root --oversubscribe -np "$np" "$bin" run "$scene" \
            --out "$work/out$which" "${opts[@]}" 2>&1) || { echo "$out" >&2; exit 1; }
    wall=$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' <<< "$out")
    # (one rank: no per-rank line)
    stages=$( (grep 'per rank' <<< "$out" || true) | head -1 | sed -E 's/.*forces ([0-9.]+) s \(rank [0-9]+\) - ([0-9.]+) s.*halo messages and waits ([0-9.]+) s \(rank [0-9]+\) - ([0-9.]+) s.*/forces \1 \2 halo \3 \4/')
    echo "$which pair $p wall $wall ${stages:-}" | tee -a "$results"
  done
done
/usr/bin/python3 - "$results" <<'PY'
import sys, statistics as st
runs = {'A': [], 'B': []}
for line in open(sys.argv[1]):
    w = line.split()
    if not w or w[0] not in runs: continue
    runs[w[0]].append(w)
for k, v in runs.items():
    wall = st.median(float(w[4]) for w in v)
    extra = ''
    if len(v[0]) >= 11:
        extra = (f"  forces (larger rank) {st.median(float(w[7]) for w in v):.2f} s"
                 f"  halo waits (larger rank) {st.median(float(w[10]) for w in v):.2f} s")
    print(f"{k}: median wall {wall:.2f} s{extra}")
r = [float(b[4]) / float(a[4]) for a, b in zip(runs['A'], runs['B'])]
print(f"B / A per pair: median {st.median(r):.3f}, B faster in {sum(x < 1 for x in r)} of {len(r)}")
PY
