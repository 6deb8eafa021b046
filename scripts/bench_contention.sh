#!/usr/bin/env bash
# Memory-system contention on P1 at 1M: one 1-rank run alone on core 0, against two
# independent 1-rank runs at once (cores 0 and 1), for floes and for LAMMPS, alternating.
# If two independent runs slow each other down, a 2-rank run cannot reach an efficiency of
# 1 on this machine whatever its communication does. Each repetition then runs floes on 2
# ranks, whose wall time compares with half the pair's (and its forces per rank with half a
# pair run's forces: the run summary's stage shares).
#
#   scripts/bench_contention.sh [--floes PATH] [--work DIR] [--reps 3]
#
# DIR must hold what scripts/bench_mpi.sh --rx 10 --ry 10 --cases p1 left there: the LAMMPS
# inputs, data.jammed and the 1M p1_packing.txt. Prints one line per run: wall seconds
# (floes's run, LAMMPS's loop time), and for floes the forces seconds.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
floes="$here/build/src/driver/floes"; work=/tmp/floes_mpi_bench; reps=3
while [ $# -gt 0 ]; do
  case "$1" in
    --floes) floes="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    *) echo "bench_contention.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$floes" ] || { echo "bench_contention.sh: $floes not found (build first, or --floes PATH)" >&2; exit 2; }
for f in p1_packing.txt data.jammed in.bench; do
  [ -s "$work/$f" ] || { echo "bench_contention.sh: $work/$f missing: run scripts/bench_mpi.sh --rx 10 --ry 10 --cases p1 --work $work first" >&2; exit 2; }
done
opts=(--set "packing.radius=0.44 km" --set io.history.enabled=false --set restart.at_end=false
      --set thermo.model=none --set run.duration=0.042s --set run.coupling_interval=0.042s
      --set "packing.file=$work/p1_packing.txt" --set grid.nx=100 --set grid.ny=100)
# wall seconds, and the forces' seconds from the summary (1 rank: share of the model time;
# 2 ranks: the per-rank spread)
summary() {
  sed -n -e 's/.*wall time \([0-9.]*\) s.*/\1/p' \
    -e 's/.*model time \([0-9.]*\) s:.*forces \([0-9.]*\) %.*/forces \1 s x \2 %/p' \
    -e 's/.*per rank (least - most): forces \([^,]*\),.*/forces \1/p' | tr '\n' ' '
}
fl() {
  taskset -c "$1" "$floes" run "$here/configs/p1_packing.yaml" --out "$work/out$1" "${opts[@]}" 2>&1 |
    summary
}
lm() {
  (cd "$work" && taskset -c "$1" lmp -in in.bench -var rx 10 -var ry 10 -var nsteps 300 \
     -log "log.c$1" -screen none && sed -n 's/^Loop time of \([0-9.]*\) on.*/\1/p' "log.c$1")
}
echo "# $(date -u) $(uptime) | $(nproc) CPUs | $floes"
for _ in $(seq 1 "$reps"); do
  for code in fl lm; do
    name=floes; [ "$code" = lm ] && name=lammps
    echo "$name alone core0 $($code 0)"
    $code 0 > "$work/contend.0" & $code 1 > "$work/contend.1"; wait
    echo "$name pair core0 $(cat "$work/contend.0") core1 $(cat "$work/contend.1")"
  done
  echo "floes np2 $(mpirun --allow-run-as-root --oversubscribe -np 2 "$floes" run \
    "$here/configs/p1_packing.yaml" --out "$work/out" "${opts[@]}" 2>&1 | summary)"
done
