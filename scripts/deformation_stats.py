#!/usr/bin/python3
"""Sea-ice deformation statistics (VERIFICATION.md D10; docs/results/wp_README.md, D10).

The same definitions as src/io/deformation.hpp, on the cell-centred ice velocity of a
history file (siu, siv; time means weighted by the ice fraction):

    e11 = du/dx, e22 = dv/dy, e12 = (du/dy + dv/dx) / 2       centred differences over the two
                                                              neighbours, one-sided beside a
                                                              cell without ice; a cell with no
                                                              neighbour with ice along x or y
                                                              has no strain rate
    divergence D = e11 + e22
    shear      S = sqrt((e11 - e22)^2 + 4 e12^2)              (maximum shear strain rate)
    total    eps = sqrt(D^2 + S^2)                            all in day-1

    mean total deformation <eps>, LKF area fraction (share of cells with eps > eps_lkf,
    0.1 day-1), PDF tail exponent alpha of p(eps) ~ eps^-alpha for eps >= eps_min (0.02 day-1)
    by maximum likelihood: alpha = 1 + n / sum ln(eps / eps_min) (Clauset et al. 2009).

Usage:
  scripts/deformation_stats.py history FILE [--record -1 | --records 4:8] [--lkf 0.1]
                                [--tail-min 0.02] [--fields OUT.csv]
        prints the statistics of one record (default the last) of a floes history file, or of
        the cells of several records together (--records FIRST:END, as wp_bench box_cyclone
        does for the 4 six-hour records of day 2)
  scripts/deformation_stats.py plot [RESULTS_DIR] [--dump DIR]
        docs/results/wp_box_cyclone.csv (wp_bench box_cyclone) -> d10_deformation.png (errors
        of the statistics against the finest run vs wall time, log-log, with the spread of the
        runs of the reference setting that differ by a 1e-6 perturbation); with --dump DIR (the
        fields written by wp_bench box_cyclone --dump DIR) also d10_deformation_pdf.png (the
        PDFs of eps of the radius sweep)
"""
import argparse
import csv
import glob
import math
import os
import sys

import numpy as np

DAY = 86400.0


def strain_rates(u, v, dx, dy):
    """D, S, eps (same units as u/dx) of cell-centred u, v [ny, nx]; NaN marks no ice."""
    ok = np.isfinite(u) & np.isfinite(v)
    ny, nx = u.shape
    D = np.full(u.shape, np.nan)
    S = np.full(u.shape, np.nan)
    for j in range(ny):
        for i in range(nx):
            if not ok[j, i]:
                continue
            l = i > 0 and ok[j, i - 1]
            r = i + 1 < nx and ok[j, i + 1]
            b = j > 0 and ok[j - 1, i]
            t = j + 1 < ny and ok[j + 1, i]
            if not (l or r) or not (b or t):
                continue
            il, ir = (i - 1 if l else i), (i + 1 if r else i)
            jb, jt = (j - 1 if b else j), (j + 1 if t else j)
            wx = (int(l) + int(r)) * dx
            wy = (int(b) + int(t)) * dy
            dudx = (u[j, ir] - u[j, il]) / wx
            dvdx = (v[j, ir] - v[j, il]) / wx
            dudy = (u[jt, i] - u[jb, i]) / wy
            dvdy = (v[jt, i] - v[jb, i]) / wy
            e12 = 0.5 * (dudy + dvdx)
            D[j, i] = dudx + dvdy
            S[j, i] = math.sqrt((dudx - dvdy) ** 2 + 4.0 * e12 * e12)
    return D, S, np.sqrt(D * D + S * S)


def statistics(D, S, eps, lkf=0.1, tail_min=0.02):
    """Statistics of fields in day-1; thresholds in day-1."""
    m = np.isfinite(eps)
    e = eps[m]
    tail = e[e >= tail_min]
    sl = np.log(tail / tail_min).sum()
    return {
        "cells": int(m.sum()),
        "mean_total": float(e.mean()),
        "mean_divergence": float(D[m].mean()),
        "mean_shear": float(S[m].mean()),
        "lkf_fraction": float((e > lkf).mean()),
        "tail_cells": int(tail.size),
        "tail_exponent": float(1.0 + tail.size / sl) if tail.size >= 2 and sl > 0 else float("nan"),
    }


def cmd_history(a):
    import netCDF4

    with netCDF4.Dataset(a.file) as ds:
        for name in ("siu", "siv", "x", "y"):
            if name not in ds.variables:
                sys.exit("deformation_stats.py: %s has no variable '%s'; the history needs the ice "
                         "velocity (io.history.fields with siu and siv, or all fields)" % (a.file, name))
        nrec = ds.variables["siu"].shape[0]
        if nrec == 0:
            sys.exit("deformation_stats.py: %s has no records" % a.file)
        if a.records:
            try:
                lo, hi = (int(q) for q in a.records.split(":"))
            except ValueError:
                sys.exit("deformation_stats.py: --records %s: give FIRST:END (END excluded), e.g. 4:8"
                         % a.records)
            recs = list(range(lo if lo >= 0 else nrec + lo, hi if hi > 0 else nrec + hi))
        else:
            recs = [a.record if a.record >= 0 else nrec + a.record]
        if not recs or not all(0 <= k < nrec for k in recs):
            sys.exit("deformation_stats.py: %s has records 0..%d; asked for %s"
                     % (a.file, nrec - 1, a.records or a.record))
        x = ds.variables["x"][:]
        y = ds.variables["y"][:]
        dx = float(x[1] - x[0]) if x.size > 1 else 1.0
        dy = float(y[1] - y[0]) if y.size > 1 else 1.0
        fields = []
        for k in recs:
            u = np.ma.filled(ds.variables["siu"][k].astype(float), np.nan)
            v = np.ma.filled(ds.variables["siv"][k].astype(float), np.nan)
            fields.append(strain_rates(u * DAY, v * DAY, dx, dy))  # day-1
        times = [float(ds.variables["time"][k]) for k in recs] if "time" in ds.variables else []
    if a.fields:
        with open(a.fields, "w") as f:
            f.write("record,i,j,divergence_per_day,shear_per_day,total_per_day\n")
            for k, (D, S, eps) in zip(recs, fields):
                for j, i in zip(*np.nonzero(np.isfinite(eps))):
                    f.write("%d,%d,%d,%.9e,%.9e,%.9e\n" % (k, i, j, D[j, i], S[j, i], eps[j, i]))
    D, S, eps = (np.concatenate([q[n].ravel() for q in fields]) for n in range(3))
    s = statistics(D, S, eps, a.lkf, a.tail_min)
    print("file,records,time_end,cells,mean_total_per_day,mean_div_per_day,mean_shear_per_day,"
          "lkf_fraction,tail_cells,tail_exponent")
    print("%s,%s,%g,%d,%.6e,%.6e,%.6e,%.6e,%d,%.6e" % (
        a.file, " ".join(str(k) for k in recs), times[-1] if times else float("nan"), s["cells"],
        s["mean_total"], s["mean_divergence"], s["mean_shear"], s["lkf_fraction"], s["tail_cells"],
        s["tail_exponent"]))


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def cmd_plot(a):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = a.results
    rows = read_csv(os.path.join(d, "wp_box_cyclone.csv"))
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    cols = [("def_mean_rel_err", "mean total deformation", "o-"),
            ("lkf_fraction_rel_err", "LKF area fraction (> 0.1 day$^{-1}$)", "s-"),
            ("tail_exponent_rel_err", "PDF tail exponent", "^-"),
            ("def_total_rel_l2", "total-deformation field (rel. L2)", "x:")]
    for ax, sweep, lab in ((axs[0], "box_cyclone_radius", "element radius (cfl 0.15)"),
                           (axs[1], "box_cyclone_cfl", "cfl (r = 8 km)")):
        rs = [r for r in rows if r["case"] == sweep][:-1]  # the last row is the reference
        if not rs:
            continue
        t = [float(r["wall_s"]) for r in rs]
        ref = [r for r in rows if r["case"] == sweep][-1]
        spread = [r for r in rows if r["case"].startswith("box_cyclone_spread_") and
                  r["radius_m"] == ref["radius_m"] and r["cfl"] == ref["cfl"]][:-1]
        for c, name, style in cols:
            line, = ax.loglog(t, [max(float(r[c]), 1e-4) for r in rs], style, label=name)
            if spread:  # the largest difference between perturbed runs of the reference setting
                ax.axhline(max(float(r[c]) for r in spread), color=line.get_color(), lw=0.8, ls="--")
        for r, tt in zip(rs, t):
            txt = ("r %.2f km" % (float(r["radius_m"]) / 1e3)) if sweep.endswith("radius") else \
                ("cfl %g" % float(r["cfl"]))
            ax.annotate(txt, (tt, max(float(r["def_mean_rel_err"]), 1e-4)), textcoords="offset points",
                        xytext=(4, 3), fontsize=7)
        ax.set_xlabel("wall time, s (2 days; dashed: spread of perturbed reference runs)")
        ax.set_ylabel("relative error vs the finest run")
        ax.set_title("D10 box cyclone, deformation statistics: " + lab, fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "d10_deformation.png"), dpi=120)
    plt.close(fig)
    print("wrote", os.path.join(d, "d10_deformation.png"))
    if not a.dump:
        return
    files = sorted(glob.glob(os.path.join(a.dump, "d10_box_cyclone_radius_r*_cfl*.csv")),
                   key=lambda p: -int(p.split("_r")[-1].split("_")[0]))
    if not files:
        sys.exit("deformation_stats.py: no d10_box_cyclone_radius_*.csv in %s" % a.dump)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    bins = np.logspace(-3, 1, 25)
    for p in files:
        e = np.array([float(r["total_per_day"]) for r in read_csv(p)])
        h, edges = np.histogram(e, bins=bins)
        pdf = h / (e.size * np.diff(edges))
        c = np.sqrt(edges[1:] * edges[:-1])
        r = int(p.split("_r")[-1].split("_")[0])
        tail = e[e >= 0.02]
        alpha = 1 + tail.size / np.log(tail / 0.02).sum() if tail.size >= 2 else float("nan")
        ax.loglog(c[h > 0], pdf[h > 0], "o-", ms=3, label="r = %.2f km (alpha = %.2f)" % (r / 1e3, alpha))
    ax.axvline(0.1, color="grey", lw=0.8, ls=":", label="0.1 day$^{-1}$ (LKF threshold)")
    ax.axvline(0.02, color="grey", lw=0.8, ls="--", label="0.02 day$^{-1}$ (tail start)")
    ax.set_xlabel("total deformation, day$^{-1}$ (6-hour mean velocity, 8 km grid, day 2)")
    ax.set_ylabel("PDF, day")
    ax.set_title("D10 box cyclone: PDF of total deformation", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "d10_deformation_pdf.png"), dpi=120)
    plt.close(fig)
    print("wrote", os.path.join(d, "d10_deformation_pdf.png"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    h = sub.add_parser("history", help="statistics of one record of a history file")
    h.add_argument("file")
    h.add_argument("--record", type=int, default=-1, help="record index (default -1: the last)")
    h.add_argument("--records", help="FIRST:END, the records pooled (END excluded; negative from the "
                   "end): the box test's day 2 of 6-hourly records is 4:8")
    h.add_argument("--fields", help="also write the D, S, eps fields (day-1) to this CSV")
    h.add_argument("--lkf", type=float, default=0.1, help="LKF threshold, day-1 (default 0.1)")
    h.add_argument("--tail-min", type=float, default=0.02, help="tail start eps_min, day-1 (default 0.02)")
    p = sub.add_parser("plot", help="plots from wp_box_cyclone.csv")
    p.add_argument("results", nargs="?", default="docs/results")
    p.add_argument("--dump", help="folder of wp_bench box_cyclone --dump fields")
    a = ap.parse_args()
    if a.cmd == "history":
        if a.tail_min <= 0 or a.lkf < 0:
            sys.exit("deformation_stats.py: --tail-min must be > 0 and --lkf >= 0 (day-1)")
        cmd_history(a)
    else:
        cmd_plot(a)


if __name__ == "__main__":
    main()
