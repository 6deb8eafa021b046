#!/usr/bin/python3
"""Grid-error analysis of arctic_basin (issue 8; docs/results/wp_README.md, arctic_basin).

Reads the field files of `arctic_fields` runs (tests/bench/work_precision/arctic_fields.cpp)
and writes, for each compared pair of runs, the relative L2 error of siconc and sithick
under several choices of the norm:
  - inst:  the instantaneous fields at the end of day D (the norm of wp_bench arctic_basin);
  - day:   the day-D daily mean;
  - meanN: the mean over days 1..D (a D-day time mean);
  - each on the 50 km grid (g1) and on coarser analysis grids of 2 x 2 (100 km, g2) and
    4 x 4 (200 km, g4) cells (area-weighted siconc, volume / ice area for sithick);
  - over all ocean cells and over the interior cells (no land among the 8 neighbours: the
    coast cells' ice cover depends on how discs of the element size fill a cut cell);
  - and the share of the squared siconc error in coast cells and at the ice edge (cells
    where either run has 0.15 < siconc < 0.85), on the 50 km grid.
relative L2 = sqrt(sum (a - b)^2 / sum b^2) over the ocean cells (unweighted, as
wp_bench), b the reference.

  scripts/wp_arctic_analysis.py DIR OUT.csv  PAIR...   PAIR = name:run:reference
e.g. scripts/wp_arctic_analysis.py /tmp/f out.csv r25000:r25000:r17678 floor:r17678p:r17678
"""
import sys

import numpy as np


def load(path):
    with open(path) as f:
        head = f.readline().split()
        n = int(head[1])
        ij = np.zeros((n, 2), dtype=int)
        area = np.zeros(n)
        for k in range(n):
            a = f.readline().split()
            ij[k] = int(a[0]), int(a[1])
            area[k] = float(a[2])
        rec = {}
        cost = None
        for line in f:
            a = line.split()
            if a[0] == "cost":
                cost = [float(x) for x in a[1:]]
                continue
            rec[(a[0], int(a[1]), a[2])] = np.array([float(x) for x in a[3:]])
    return {"ij": ij, "area": area, "rec": rec, "cost": cost}


def thick(area, vol):
    """sithick: ice volume / ice area (m), 0 where there is no ice."""
    out = np.zeros_like(area)
    m = area > 0
    out[m] = vol[m] / area[m]
    return out


def coarse(run, x, mask, b):
    """Mean of a per-cell-area field x over b x b blocks of the cells in mask (area weights)."""
    ij = run["ij"][mask] // b
    key = ij[:, 0] * 100000 + ij[:, 1]
    _, inv = np.unique(key, return_inverse=True)
    a = run["area"][mask]
    return np.bincount(inv, weights=x[mask] * a) / np.bincount(inv, weights=a)


def rel(a, b):
    return float(np.sqrt(np.sum((a - b) ** 2) / np.sum(b ** 2)))


def fields(run, kind, days):
    """siconc, ice area per cell area (uncapped; siconc where not recorded), volume per area."""
    def get(k, d, what):
        rec = run["rec"]
        return rec[(k, d, what)] if (k, d, what) in rec else rec[(k, d, "conc")]
    if kind in ("inst", "day"):
        k = "inst" if kind == "inst" else "mean"
        return get(k, days, "conc"), get(k, days, "area"), get(k, days, "vol")
    out = []
    for what in ("conc", "area", "vol"):
        out.append(sum(get("mean", d, what) for d in range(1, days + 1)) / days)
    return tuple(out)


def coast_mask(run):
    ij = run["ij"]
    ocean = set(map(tuple, ij))
    m = np.zeros(len(ij), dtype=bool)
    for k, (i, j) in enumerate(ij):
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                if (i + di, j + dj) not in ocean:
                    m[k] = True
    return m


def main():
    d, out = sys.argv[1], sys.argv[2]
    runs = {}
    rows = []
    for pair in sys.argv[3:]:
        name, a, b = pair.split(":")
        for r in (a, b):
            if r not in runs:
                runs[r] = load(f"{d}/{r}.txt")
        ra, rb = runs[a], runs[b]
        days = max(k[1] for k in ra["rec"])
        coast = coast_mask(rb)
        for kind, dd in (("inst", 0), ("inst", days), ("day", days), ("mean", days)):
            ca, aa, va = fields(ra, kind, dd)
            cb, ab, vb = fields(rb, kind, dd)
            for mask_name, mask in (("all", np.ones_like(coast)), ("interior", ~coast)):
                for blk in (1, 2, 4):
                    sub = lambda run, x: coarse(run, x, mask, blk)
                    xa, xb = sub(ra, ca), sub(rb, cb)
                    aa_, ab_ = sub(ra, aa), sub(rb, ab)
                    ya, yb = sub(ra, va), sub(rb, vb)
                    row = {
                        "siconc_rel_l2": rel(xa, xb),
                        "sithick_rel_l2": rel(thick(aa_, ya), thick(ab_, yb)),
                        "sivol_rel_l2": rel(ya, yb),
                        "coast_share": float("nan"), "edge_share": float("nan"),
                    }
                    if blk == 1 and mask_name == "all":
                        e2 = (ca - cb) ** 2
                        edge = ((ca > 0.15) & (ca < 0.85)) | ((cb > 0.15) & (cb < 0.85))
                        tot = e2.sum()
                        row["coast_share"] = float(e2[coast].sum() / tot) if tot > 0 else 0.0
                        row["edge_share"] = float(e2[edge].sum() / tot) if tot > 0 else 0.0
                    rows.append((name, a, b, kind, dd, mask_name, 50 * blk, row))
    cols = ["siconc_rel_l2", "sithick_rel_l2", "sivol_rel_l2", "coast_share", "edge_share"]
    with open(out, "w") as f:
        f.write("pair,run,reference,norm,day,cells,grid_km," + ",".join(cols)
                + ",run_cpu_s,run_substeps,run_elements,reference_cpu_s\n")
        for name, a, b, kind, dd, mname, g, row in rows:
            c = runs[a]["cost"] or [float("nan")] * 4
            cr = runs[b]["cost"] or [float("nan")] * 4
            f.write(f"{name},{a},{b},{kind},{dd},{mname},{g},"
                    + ",".join(f"{row[k]:.5g}" for k in cols)
                    + f",{c[1]:.2f},{c[2]:.0f},{c[3]:.0f},{cr[1]:.2f}\n")
    print(open(out).read())


if __name__ == "__main__":
    main()
