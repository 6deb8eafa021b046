#!/usr/bin/python3
"""Seasonal cycle of arctic_basin from arctic_seasons CSVs (docs/results/arctic_seasons.md).

Usage: scripts/plot_arctic_seasons.py OUT.png LABEL=FILE.csv [LABEL=FILE.csv ...]
Plots the monthly mean ice extent, area, volume and mean thickness, and the slab-ocean
heat terms of the first file, against the month of the run.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out = sys.argv[1]
    runs = []
    for arg in sys.argv[2:]:
        label, path = arg.split("=", 1)
        with open(path) as f:
            runs.append((label, list(csv.DictReader(f))))
    fig, axs = plt.subplots(2, 2, figsize=(11, 7))
    for label, rows in runs:
        t = [(int(r["year"]) - 1) * 12 + int(r["month"]) - 0.5 for r in rows]
        g = lambda k, s=1.0: [float(r[k]) * s for r in rows]  # noqa: E731
        axs[0, 0].plot(t, g("extent_mean", 1e-12), "-", label=label + ": extent (siconc >= 0.15)")
        axs[0, 0].plot(t, g("area_mean", 1e-12), "--", label=label + ": ice area")
        axs[0, 1].plot(t, g("volume_mean", 1e-12), "-o", ms=3, label=label)
        axs[1, 0].plot(t, g("thickness_mean"), "-o", ms=3, label=label)
    label, rows = runs[0]
    t = [(int(r["year"]) - 1) * 12 + int(r["month"]) - 0.5 for r in rows]
    for k, lab in (("q_open", "open-water surface"), ("q_ice", "from the ice (< 0: basal + lateral melt)"),
                   ("q_frazil", "frazil latent heat"), ("q_storage", "heat content change")):
        axs[1, 1].plot(t, [float(r[k]) for r in rows], "-", label=lab)
    axs[0, 0].set_ylabel("10^6 km2")
    axs[0, 1].set_ylabel("mean ice volume, 10^3 km3")
    axs[1, 0].set_ylabel("mean thickness (volume / area), m")
    axs[1, 1].set_ylabel("W m-2 per m2 of ocean (%s)" % label)
    axs[1, 1].axhline(0, color="grey", lw=0.6)
    for ax in axs.flat:
        ax.set_xlabel("month of the run (from 1 January)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("arctic_basin, 50 km elements: monthly means (arctic_seasons)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
