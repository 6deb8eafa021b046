#!/usr/bin/python3
"""P1 through `floes run`: the LAMMPS peer's jammed packing as a floes element file.

    /usr/bin/python3 scripts/p1_packing.py data.jammed RX RY OUT [--T 0.1] [--seed 5873411]

Reads the data file that ../shared/peers/lammps/in.prep writes (atom_style sphere: id type
diameter density x y z ...), replicates it RX x RY times as in.bench's `replicate`, and writes
OUT with the columns x y r thickness area vx vy:
  - area = pi r^2 and thickness = (4/3) rho r / rho_i, so that floes' mass rho_i A h equals
    LAMMPS's rho (4/3) pi r^3 for every disc (rho_i = 917 kg m-3, PHYSICS.md);
  - velocities random with zero total momentum and the kinetic energy of LAMMPS
    `velocity all create T` in 2D, KE = (N - 1) T (the same distribution, not the same numbers).
Prints the periodic box "box XLO XHI YLO YHI" that the grid must span (configs/p1_packing.yaml).
"""
import argparse
import sys

import numpy as np

RHO_ICE = 917.0


def read_data(path):
    with open(path) as f:
        lines = f.read().splitlines()
    natoms = None
    box = {}
    atoms = None
    for k, line in enumerate(lines):
        if line.endswith(" atoms"):
            natoms = int(line.split()[0])
        for ax in ("x", "y"):
            if line.endswith(f"{ax}lo {ax}hi"):
                lo, hi = line.split()[:2]
                box[ax] = (float(lo), float(hi))
        if line.startswith("Atoms"):
            if "sphere" not in line:
                sys.exit(f"{path}: the Atoms section is not atom_style sphere")
            rows = [l.split() for l in lines[k + 2:k + 2 + natoms]]
            atoms = np.array([[float(v) for v in r[2:6]] for r in rows])  # d rho x y
    if natoms is None or atoms is None or len(atoms) != natoms or set(box) != {"x", "y"}:
        sys.exit(f"{path}: not a LAMMPS data file with atoms, a box and an Atoms section")
    return atoms, box


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data")
    ap.add_argument("rx", type=int)
    ap.add_argument("ry", type=int)
    ap.add_argument("out")
    ap.add_argument("--T", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=5873411)
    a = ap.parse_args()
    atoms, box = read_data(a.data)
    (xlo, xhi), (ylo, yhi) = box["x"], box["y"]
    lx, ly = xhi - xlo, yhi - ylo
    parts = []
    for iy in range(a.ry):
        for ix in range(a.rx):
            c = atoms.copy()
            c[:, 2] += ix * lx
            c[:, 3] += iy * ly
            parts.append(c)
    p = np.concatenate(parts)
    d, rho, x, y = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    r = 0.5 * d
    m = rho * 4.0 / 3.0 * np.pi * r**3
    rng = np.random.default_rng(a.seed)
    v = rng.uniform(-0.5, 0.5, size=(len(p), 2))
    v -= (m[:, None] * v).sum(axis=0) / m.sum()
    ke = 0.5 * (m[:, None] * v**2).sum()
    v *= np.sqrt((len(p) - 1) * a.T / ke)
    with open(a.out, "w") as f:
        f.write(f"# {a.data} replicated {a.rx} x {a.ry}: {len(p)} discs (scripts/p1_packing.py)\n")
        f.write("x y r thickness area vx vy\n")
        for k in range(len(p)):
            f.write(f"{x[k]:.17g} {y[k]:.17g} {r[k]:.17g} {rho[k] * 4.0 / 3.0 * r[k] / RHO_ICE:.17g} "
                    f"{np.pi * r[k]**2:.17g} {v[k, 0]:.17g} {v[k, 1]:.17g}\n")
    print(f"box {xlo:.17g} {xlo + a.rx * lx:.17g} {ylo:.17g} {ylo + a.ry * ly:.17g} discs {len(p)}")


if __name__ == "__main__":
    main()
