#!/usr/bin/python3
"""p2_plate.py: the P2 bonded plate (VERIFICATION.md P2) as a floes element file.

    scripts/p2_plate.py NRINGS FILE [--radius 5000] [--thickness 1] [--margin 50000]

A hexagonal plate of NRINGS rings of equal discs (radius R) around a central disc, on a
triangular lattice with spacing 2R (touching neighbours): 2 NRINGS + 1 horizontal rows
sqrt(3) R apart, row k (k = -NRINGS..NRINGS) holding 2 NRINGS + 1 - |k| discs 2R apart,
centred on the plate's axis; 3 NRINGS (NRINGS + 1) + 1 discs and 3 NRINGS (3 NRINGS + 1)
nearest-neighbour pairs (57 rings: 9,919 discs, 29,412 pairs; 182 rings: 99,919 and
298,662). The bottom row (k = -NRINGS, NRINGS + 1 discs) is `fixed`, all others `mobile`.
This is the plate of ../shared/peers/demsi/README.md (the lattice is written here from
that description).

The plate is centred in a box [0, Lx] x [0, Ly] that leaves `margin` of open water beyond
the outermost discs; the box (the grid extent the scene needs) is printed on stdout as
`domain Lx Ly` (m). Every element gets the column `area` = pi R^2 (its disc), so that the
mass (rho_i A h) and the air force (tau_a A) are those of a disc, as in DEMSI, and not of
its power-diagram cell (2 sqrt(3) R^2 inside the plate, cells clipped by the box at its
rim).
"""
import argparse
import math
import sys


def plate(nrings, radius):
    """Yield (x, y, fixed) relative to the plate centre."""
    h = math.sqrt(3.0) * radius
    for k in range(-nrings, nrings + 1):
        n = 2 * nrings + 1 - abs(k)
        for i in range(n):
            x = (2 * i - (n - 1)) * radius
            yield x, k * h, k == -nrings


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("nrings", type=int)
    ap.add_argument("file")
    ap.add_argument("--radius", type=float, default=5000.0, help="disc radius R (m)")
    ap.add_argument("--thickness", type=float, default=1.0, help="ice thickness (m)")
    ap.add_argument("--margin", type=float, default=50000.0,
                    help="open water beyond the outermost discs (m)")
    a = ap.parse_args(argv)
    if a.nrings < 1:
        ap.error("NRINGS must be >= 1")
    r = a.radius
    half_x = (2 * a.nrings + 1) * r + a.margin
    half_y = a.nrings * math.sqrt(3.0) * r + r + a.margin
    area = math.pi * r * r
    n = nfixed = 0
    with open(a.file, "w") as f:
        f.write(f"# P2 bonded plate: {a.nrings} rings, R = {r:g} m, h = {a.thickness:g} m, "
                f"domain [0, {2 * half_x:.17g}] x [0, {2 * half_y:.17g}] m\n")
        f.write("x y r thickness area kind\n")
        for x, y, fixed in plate(a.nrings, r):
            f.write(f"{x + half_x:.17g} {y + half_y:.17g} {r:.17g} {a.thickness:.17g} "
                    f"{area:.17g} {'fixed' if fixed else 'mobile'}\n")
            n += 1
            nfixed += fixed
    npairs = 3 * a.nrings * (3 * a.nrings + 1)
    assert n == 3 * a.nrings * (a.nrings + 1) + 1
    print(f"{a.file}: {n} discs ({nfixed} fixed), {npairs} nearest-neighbour pairs")
    print(f"domain {2 * half_x:.17g} {2 * half_y:.17g}")


if __name__ == "__main__":
    main(sys.argv[1:])
