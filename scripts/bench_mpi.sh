#!/usr/bin/env bash
# bench_mpi.sh: floes on 1 and 2 MPI ranks, with LAMMPS on 1 and 2 ranks in the same
# invocation (docs/results/mpi.md). Runs alternate (floes np1, floes np2, ..., LAMMPS np1,
# LAMMPS np2) so that the load of a shared machine falls on all of them alike; medians of
# --reps repetitions are printed with the load average.
#
#   scripts/bench_mpi.sh [--reps 3] [--floes build/src/driver/floes] [--radius 1.4]
#                        [--duration '10 s'] [--bonded-duration '2 min'] [--lammps-steps 3000]
#                        [--rx 5 --ry 2] [--dynamics decomposed|replicated]
#                        [--data data.jammed] [--work /tmp/floes_mpi_bench] [--no-lammps]
#                        [--cases "bonded hooke p1"] [--p1-steps N (default: --lammps-steps)]
#
# floes cases (the default scene, resized: --radius km gives the element count):
#   bonded: hopkins bonds with drag and Coriolis (P2-like: bonds, implicit drag half kicks)
#   hooke:  the same sheet with hooke contacts and no drag (P1-like: explicit kicks)
#   p1:     P1 itself: the LAMMPS peer's packing (data.jammed, replicated --rx x --ry), contact
#           law, time step and skin through `floes run` (configs/p1_packing.yaml, the element
#           file from scripts/p1_packing.py), --lammps-steps sub-steps: the problem LAMMPS runs
# All run with parallel.dynamics = --dynamics (decomposed: each rank advances its own
# elements with ghosts; replicated: every rank does every pair, drag kicks split).
# --radius 1.4 gives ~100k elements, 0.44 ~1M; LAMMPS --rx 10 --ry 10 gives 1M.
# LAMMPS: ../shared/peers/lammps in.bench (gran/hooke/history), rx × ry copies of the jammed
# 10k packing (data.jammed from the peer's in.prep; about 50 s to make when missing).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
reps=3; floes="$here/build/src/driver/floes"; radius=1.4; duration="10 s"; bduration="2 min"
dynamics=decomposed; cases="bonded hooke p1"; p1steps=""
lsteps=3000; rx=5; ry=2; data=""; work=/tmp/floes_mpi_bench; lammps=1
peer="$here/../shared/peers/lammps"; [ -d "$peer" ] || peer=/work/shared/peers/lammps
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps="$2"; shift 2 ;;
    --floes) floes="$2"; shift 2 ;;
    --radius) radius="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --bonded-duration) bduration="$2"; shift 2 ;;
    --dynamics) dynamics="$2"; shift 2 ;;
    --lammps-steps) lsteps="$2"; shift 2 ;;
    --rx) rx="$2"; shift 2 ;;
    --ry) ry="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --no-lammps) lammps=0; shift ;;
    --cases) cases="$2"; shift 2 ;;
    --p1-steps) p1steps="$2"; shift 2 ;;
    *) echo "bench_mpi.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$floes" ] || { echo "bench_mpi.sh: $floes not found (build first, or --floes PATH)" >&2; exit 2; }
mkdir -p "$work"
mpirun_n() { local n="$1"; shift; mpirun --allow-run-as-root --oversubscribe -np "$n" "$@"; }
if [ "$lammps" = 1 ] || [[ " $cases " == *" p1 "* ]]; then
  cp "$peer/in.bench" "$peer/in.prep" "$work/"
  if [ -n "$data" ] && ! [ "$data" -ef "$work/data.jammed" ]; then cp "$data" "$work/data.jammed"; fi
  if [ ! -s "$work/data.jammed" ]; then (cd "$work" && lmp -in in.prep -log log.prep -screen none); fi
fi
if [[ " $cases " == *" p1 "* ]]; then
  /usr/bin/python3 "$here/scripts/p1_packing.py" "$work/data.jammed" "$rx" "$ry" "$work/p1_packing.txt" > /dev/null
fi
scene="$here/configs/default.yaml"
common=(--set "packing.radius=$radius km" --set io.history.enabled=false
        --set restart.at_end=false --set thermo.model=none --set "parallel.dynamics=$dynamics")
# bonded: the scene's own sub-step (~0.8 s at 1.4 km), a longer span for enough sub-steps;
# hooke: the sub-step capped (dynamics.max_substep) so that the packing stays put
bd=${bduration// /}; hd=${duration// /}
p1d=$(python3 -c "print(repr(${p1steps:-$lsteps} * 1.4e-4))")  # P1: sub-steps of 1.4e-4 s
declare -A extra=([bonded]="--set run.duration=$bd --set run.coupling_interval=$bd"
                  [hooke]="--set run.duration=$hd --set run.coupling_interval=$hd --set contact.model=hooke --set dynamics.ocean_drag=false --set contact.hooke.kn=1e7 --set dynamics.max_substep=0.016"
                  [p1]="--set run.duration=${p1d}s --set run.coupling_interval=${p1d}s --set packing.file=$work/p1_packing.txt --set grid.nx=$((10 * rx)) --set grid.ny=$((10 * ry))")
results="$work/results.txt"; : > "$results"
echo "# $(date -u) $(uptime) | $(nproc) CPUs | parallel.dynamics=$dynamics radius $radius km" | tee -a "$results"
for rep in $(seq 1 "$reps"); do
  for case in $cases; do
    for np in 1 2; do
      sc="$scene"; [ "$case" = p1 ] && sc="$here/configs/p1_packing.yaml"
      # shellcheck disable=SC2086
      out=$(mpirun_n "$np" "$floes" run "$sc" --out "$work/out" "${common[@]}" ${extra[$case]} 2>&1)
      n=$(sed -n 's/.*sub-steps, \([0-9]*\) elements.*/\1/p' <<< "$out")
      rate=$(sed -n 's/.* \([0-9.e+]*\) element-steps\/s.*/\1/p' <<< "$out")
      wall=$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' <<< "$out")
      echo "floes $case np$np rep$rep elements $n wall $wall s element-steps/s $rate load $(cut -d' ' -f1 /proc/loadavg)" | tee -a "$results"
      # the stages per rank (which rank waited for which), as a comment line
      if [ "$np" != 1 ]; then
        { grep 'per rank' <<< "$out" || true; } | sed 's/^/#   /' | tee -a "$results"
        # and how often the measured balance closed and reopened the window mid-step
        { sed -n 's/.* \([0-9]*\) rebalances; \([0-9]*\) windows opened.*/#   rebalances \1, windows opened \2/p' <<< "$out" || true; } | tee -a "$results"
      fi
    done
  done
  if [ "$lammps" = 1 ]; then
    for np in 1 2; do
      (cd "$work" && mpirun_n "$np" lmp -in in.bench -var rx "$rx" -var ry "$ry" -var nsteps "$lsteps" \
         -log "log.np$np.r$rep" -screen none)
      loop=$(sed -n 's/^Loop time of \([0-9.]*\) on.*/\1/p' "$work/log.np$np.r$rep")
      atoms=$(sed -n 's/^Loop time of .* with \([0-9]*\) atoms/\1/p' "$work/log.np$np.r$rep")
      rate=$(python3 -c "print(f'{$atoms * $lsteps / $loop:.4g}')")
      echo "lammps hooke np$np rep$rep elements $atoms wall $loop s element-steps/s $rate load $(cut -d' ' -f1 /proc/loadavg)" | tee -a "$results"
    done
  fi
done
python3 - "$results" <<'PY'
import sys, statistics as st, collections
rates = collections.defaultdict(list)
for line in open(sys.argv[1]):
    if line.startswith('#'): continue
    w = line.split()
    rates[(w[0], w[1], w[2])].append(float(w[10]))
print("\nmedians (element-steps/s) and 2-rank efficiency = rate(np2) / (2 rate(np1))")
for code, case in sorted({(a, b) for a, b, _ in rates}):
    r1 = st.median(rates[(code, case, 'np1')]); r2 = st.median(rates[(code, case, 'np2')])
    print(f"{code:7s} {case:7s} np1 {r1:10.4g}  np2 {r2:10.4g}  speed-up {r2 / r1:5.2f}  efficiency {r2 / (2 * r1):5.2f}")
# Per repetition (the np1 and np2 runs of one repetition are minutes apart), and, for each
# floes case, paired with LAMMPS's repetition: on a shared host single runs spread by far more
# than the gap measured, and the pairs are what the host's slow spells fall on alike.
eff = {}
for code, case in sorted({(a, b) for a, b, _ in rates}):
    e = [b / (2 * a) for a, b in zip(rates[(code, case, 'np1')], rates[(code, case, 'np2')])]
    eff[(code, case)] = e
    if e:
        print(f"{code:7s} {case:7s} efficiency per repetition {', '.join(f'{x:.2f}' for x in e)}"
              f"  median {st.median(e):.2f}")
lam = eff.get(('lammps', 'hooke'), [])
for (code, case), e in sorted(eff.items()):
    if code != 'floes' or not lam: continue
    d = [a - b for a, b in zip(e, lam)]
    if len(d) < 2: continue
    se = st.stdev(d) / len(d) ** 0.5
    ahead = sum(x > 0 for x in d)
    print(f"floes {case} - lammps, paired by repetition: {st.mean(d):+.3f} +- {se:.3f} "
          f"(mean +- standard error), floes ahead in {ahead} of {len(d)}")
PY
echo "# end $(date -u) $(uptime)"
