#!/usr/bin/env bash
# Benchmark P3 (VERIFICATION.md; docs/results/p3.md): simulated years per day (SYPD) of
# configs/arctic_basin.yaml with all physics (Hopkins bonds, ridging, drag, Coriolis, tilt,
# thermodynamics with the slab ocean, frazil, lateral melt, remap, daily history output),
# and the share of the time per part.
#
#   scripts/bench_p3.sh                      # 25 km elements, 10 days from 1 January
#   scripts/bench_p3.sh --days 5 --radius 50000 --build build-scenes
#
# Options:
#   --days N      simulated days per run                               [10]
#   --radius M    element radius in m (packing and new elements)     [25000]
#   --start DATE  run.start                                            [2000-01-01]
#   --build DIR   build directory with floes and scene_run   [$FLOES_BUILD_DIR or build-scenes]
#   --no-parts    only the all-physics run (no variants)
#
# What it runs (one core each, one after the other):
#  1. `floes run` with all physics and daily history: the SYPD a user gets, and the Model's
#     stage times (its run summary); on 2 ranks too when floes is built with MPI.
#  2. scene_run variants of the same scene without output, to split the time per part:
#     all on; no initial bonds (pairs only); no ocean drag; no thermodynamics; contact none.
#     pairs = (no bonds) forces time; bonds = all-on forces - pairs; drag = all-on integrate
#     - no-drag integrate; thermo, remap and neighbours from the stage timers; output = the
#     floes run's wall time minus scene_run's all-on wall time.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DAYS=10
RADIUS=25000
START=2000-01-01
BUILD="${FLOES_BUILD_DIR:-$ROOT/build-scenes}"
PARTS=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --days) DAYS="$2"; shift 2 ;;
    --radius) RADIUS="$2"; shift 2 ;;
    --start) START="$2"; shift 2 ;;
    --build) BUILD="$2"; shift 2 ;;
    --no-parts) PARTS=0; shift ;;
    *) echo "bench_p3: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
FLOES="$BUILD/src/driver/floes"
RUN="$BUILD/tests/bench/work_precision/scene_run"
[[ -x "$FLOES" && -x "$RUN" ]] || {
  echo "bench_p3: $FLOES or $RUN missing; run: make -C $BUILD floes scene_run" >&2; exit 2; }
CFG="$ROOT/configs/arctic_basin.yaml"
WORK="$(mktemp -d /tmp/floes_p3.XXXXXX)"
SETS=(--set "run.start=$START" --set "packing.radius=$RADIUS"
      --set "thermo.new_element_radius=$RADIUS")
echo "bench_p3: arctic_basin, element radius $RADIUS m, $DAYS days from $START; $(nproc) vCPU, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "bench_p3: commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown), work dir $WORK"

# 1. The user's run: floes run with daily history output.
"$FLOES" run "$CFG" "${SETS[@]}" --set "run.duration=$DAYS day" --set restart.at_end=false \
  --out "$WORK/out1" > "$WORK/floes1.log" 2>&1 || { cat "$WORK/floes1.log"; exit 1; }
grep -E "coupling steps|wall time|model time" "$WORK/floes1.log" | sed 's/^floes: /  1 rank: /'
if ldd "$FLOES" 2>/dev/null | grep -q libmpi; then
  mpirun --oversubscribe --allow-run-as-root -np 2 "$FLOES" run "$CFG" "${SETS[@]}" \
    --set "run.duration=$DAYS day" --set restart.at_end=false --out "$WORK/out2" \
    > "$WORK/floes2.log" 2>&1 && grep -E "wall time" "$WORK/floes2.log" | sed 's/^floes: /  2 ranks: /' \
    || { echo "  2 ranks: failed:"; tail -3 "$WORK/floes2.log"; }
else
  echo "  2 ranks: floes is not built with MPI (no libmpi in ldd $FLOES): not measured"
fi
[[ $PARTS -eq 1 ]] || exit 0

# 2. Variants without output: the time per part.
variant() {  # name, extra --set arguments...
  local name="$1"; shift
  "$RUN" "$CFG" "${SETS[@]}" "$@" --days "$DAYS" > "$WORK/$name.csv" 2> "$WORK/$name.log" \
    || { echo "bench_p3: variant $name failed:"; cat "$WORK/$name.log"; return 1; }
}
variant all || exit 1
variant nobonds --set contact.hopkins.initial_bonds=none || exit 1
variant nodrag --set dynamics.ocean_drag=false || exit 1
variant nothermo --set thermo.model=none || exit 1
# Without contacts nothing stops ice drifting onto land, and the remap then stops the run
# (arctic_basin within days): that variant is reported when it finishes, not needed for the
# shares.
variant nocontact --set contact.model=none || { echo "bench_p3: (contact none skipped)"; rm -f "$WORK/nocontact.csv"; }
FLOES_WALL="$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' "$WORK/floes1.log")"
/usr/bin/python3 - "$WORK" "$DAYS" "$FLOES_WALL" <<'EOF'
import csv, sys
work, days, floes_wall = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
def last(name):
    rows = list(csv.DictReader(open(f"{work}/{name}.csv")))
    return {k: float(v) for k, v in rows[-1].items()}
import os
a, nb, nd, nt = (last(n) for n in ("all", "nobonds", "nodrag", "nothermo"))
nc = last("nocontact") if os.path.exists(f"{work}/nocontact.csv") else None
sypd = lambda r: days / 365.0 / (r["wall_s"] / 86400.0)
print(f"  scene_run (no output): elements {int(a['elements'])}, sub-steps {int(a['substeps'])}, "
      f"wall {a['wall_s']:.1f} s, {sypd(a):.1f} SYPD")
for n, r in (("no bonds", nb), ("no ocean drag", nd), ("thermo none", nt), ("contact none", nc)):
    if r is None:
        continue
    print(f"    variant {n:14s}: wall {r['wall_s']:7.2f} s, {sypd(r):7.1f} SYPD, "
          f"sub-steps {int(r['substeps'])}, elements {int(r['elements'])}")
total = floes_wall
# Upper bound for the pairs: in the no-bonds variant every touching pair is a contact.
pairs = min(nb["t_forces"] * a["substeps"] / max(nb["substeps"], 1), a["t_forces"])
bonds = max(a["t_forces"] - pairs, 0.0)
drag = max(a["t_integrate"] - nd["t_integrate"] * a["substeps"] / max(nd["substeps"], 1), 0.0)
parts = [
    ("pairs (unbonded contacts, ridging, walls, wind force)", pairs),
    ("bonds (Hopkins bonds, failure)", bonds),
    ("drag + Coriolis (implicit kick)", drag),
    ("integration without drag (kicks, drift, guard)", a["t_integrate"] - drag),
    ("neighbour lists", a["t_neighbors"]),
    ("thermodynamics (columns, slab ocean, frazil, new elements)", a["t_thermo"]),
    ("remap + export", a["t_remap"] + a["t_export"]),
    ("forcing (wind and current sampling) + import", a["t_forcing"] + a["t_import"]),
    ("output (history, bond breaks) + set-up", max(floes_wall - a["wall_s"], 0.0)),
]
print(f"  share of the floes run's {total:.1f} s wall time (1 rank):")
for n, t in parts:
    print(f"    {n:60s} {t:8.2f} s  {100 * t / total:5.1f} %")
EOF
