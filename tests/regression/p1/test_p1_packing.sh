#!/usr/bin/env bash
# P1 through `floes run` (configs/p1_packing.yaml, scripts/p1_packing.py): a small LAMMPS data
# file (atom_style sphere) replicated 2 x 1 becomes elements with LAMMPS's masses,
# m = rho 4/3 pi r^3, disc inertia m r^2 / 2, the file's radii and positions shifted by the
# box, and velocities with zero momentum and KE = (N - 1) T; the scene runs its sub-steps of
# 1.4e-4 s with the LAMMPS contact law.
#   test_p1_packing.sh FLOES SOURCE_DIR
set -euo pipefail
floes="$1"; src="$2"
py=/usr/bin/python3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat > "$work/data.small" <<'DATA'
LAMMPS data file via write_data (a test packing)

4 atoms
1 atom types

0 4 xlo xhi
0 4 ylo yhi
-0.5 0.5 zlo zhi

Atoms # sphere

1 1 0.9 2.1 0.5 0.5 0 0 0 0
2 1 1.0 1.9 1.45 0.6 0 0 0 0
3 1 1.1 1.8 2.9 2.5 0 0 0 0
4 1 0.95 2.0 1.0 3.2 0 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 0 0 0 0
3 0 0 0 0 0 0
4 0 0 0 0 0 0
DATA
box=$("$py" "$src/scripts/p1_packing.py" "$work/data.small" 2 1 "$work/p1.txt" --T 0.1)
[ "$box" = "box 0 8 0 4 discs 8" ] || { echo "FAIL: p1_packing.py printed '$box'"; exit 1; }
"$floes" run "$src/configs/p1_packing.yaml" --out "$work/out" --set "packing.file=$work/p1.txt" \
  --set grid.nx=2 --set grid.ny=1 --set grid.dx=4m --set grid.dy=4m \
  --set 'run.duration=0.0014 s' --set 'run.coupling_interval=0.0014 s' --set restart.at_end=true \
  > "$work/log" 2>&1 || { cat "$work/log"; echo "FAIL: floes run"; exit 1; }
grep -q "10 sub-steps, 8 elements" "$work/log" || { cat "$work/log"; echo "FAIL: sub-steps"; exit 1; }
"$py" - "$work/p1.txt" "$work"/out/floes_restart.*.nc <<'PY'
import sys
import numpy as np
import netCDF4
rows = np.loadtxt(sys.argv[1], skiprows=2)
x, y, r, h, area, vx, vy = rows.T
rho = np.tile([2.1, 1.9, 1.8, 2.0], 2)
d = np.tile([0.9, 1.0, 1.1, 0.95], 2)
m_lammps = rho * 4.0 / 3.0 * np.pi * (d / 2) ** 3
ok = True
def check(name, got, want, tol):
    global ok
    err = np.max(np.abs(got - want) / np.abs(want))
    print(f"{name}: max relative error {err:.2e} (tolerance {tol:g})")
    ok = ok and err <= tol
check("radius", r, d / 2, 1e-15)
check("x", x, np.tile([0.5, 1.45, 2.9, 1.0], 2) + np.repeat([0.0, 4.0], 4), 1e-15)
m_file = 917.0 * area * h
check("mass from the file's area and thickness", m_file, m_lammps, 1e-14)
mom = np.abs([np.sum(m_lammps * vx), np.sum(m_lammps * vy)]).max()
ke = 0.5 * np.sum(m_lammps * (vx ** 2 + vy ** 2))
print(f"momentum {mom:.2e}, KE {ke:.15g} (want (N - 1) T = 0.7)")
ok = ok and mom < 1e-15 and abs(ke - 0.7) < 1e-14
with netCDF4.Dataset(sys.argv[2]) as nc:
    ids = nc["element.id"][:]
    order = np.argsort(ids)
    m = np.asarray(nc["element.mass"][:])[order]
    inertia = np.asarray(nc["element.inertia"][:])[order]
    rr = np.asarray(nc["element.radius"][:])[order]
# element ids follow the file's lines
check("mass in the model", m, m_lammps, 1e-14)
check("inertia in the model (disc)", inertia, 0.5 * m_lammps * (d / 2) ** 2, 1e-14)
check("radius in the model", rr, d / 2, 1e-15)
sys.exit(0 if ok else 1)
PY
echo PASS
