#!/usr/bin/env python3
"""Plot the D7 (uniaxial tension) and D8 (biaxial compression) curves into docs/results/.

Usage: scripts/plot_bonds_results.py [RESULTS_DIR]

The CSV files are written by the tests test_d7_tension and test_d8_biaxial (in their working
directory, or in $FLOES_RESULTS_DIR). To refresh docs/results:

    FLOES_RESULTS_DIR=$PWD/docs/results build/tests/physics/bonded/test_d7_tension
    FLOES_RESULTS_DIR=$PWD/docs/results build/tests/physics/bonded/test_d8_biaxial
    scripts/plot_bonds_results.py docs/results
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    header, rows, comments = None, [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line[1:].strip())
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append([float(v) for v in line.split(",")])
    cols = {h: [r[k] for r in rows] for k, h in enumerate(header)}
    return cols, comments


def plot_d7(d):
    path = os.path.join(d, "d7_tension.csv")
    cols, comments = read_csv(path)
    est = float(comments[-1].split("estimate")[-1].split()[0])
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot([e * 1e3 for e in cols["strain"]], [s / 1e3 for s in cols["stress_Pa"]], "k-", lw=1.2,
            label="floes (hopkins bonds)")
    ax.axhline(est / 1e3, color="tab:red", ls="--", lw=1, label=f"lattice estimate {est/1e3:.0f} kPa")
    ax.set_xlabel("axial strain (1e-3)")
    ax.set_ylabel("stress (kPa)")
    ax.set_title("D7 uniaxial tension of a bonded hexagonal plate")
    ax2 = ax.twinx()
    ax2.plot([e * 1e3 for e in cols["strain"]], cols["intact_bonds"], color="tab:blue", lw=0.8, alpha=0.6)
    ax2.set_ylabel("intact bonds", color="tab:blue")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = os.path.join(d, "d7_tension.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


def plot_d8(d):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    mu = 0.22
    theory = math.tan(math.pi / 3) * math.tan(math.pi / 3 + math.atan(mu))
    for name, label, style in (("d8_biaxial.csv", "rotation locked (asserted)", "k-"),
                               ("d8_biaxial_free_rotation.csv", "rotation free", "b-")):
        path = os.path.join(d, name)
        if not os.path.exists(path):
            continue
        cols, _ = read_csv(path)
        ax.plot([e * 1e3 for e in cols["axial_strain"]], cols["sigma1_over_sigma3"], style, lw=1.2, label=label)
    ax.axhline(theory, color="tab:red", ls="--", lw=1, label=f"tan60 tan(60+atan 0.22) = {theory:.2f}")
    ax.axhspan(0.95 * theory, 1.05 * theory, color="tab:red", alpha=0.1, label="5 % band")
    ax.axhline(3.0, color="gray", ls=":", lw=1, label="frictionless tan²60 = 3")
    ax.set_xlabel("axial strain (1e-3)")
    ax.set_ylabel("σ1 / σ3")
    ax.set_title("D8 biaxial compression, hexagonal packing, μ = 0.22")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    out = os.path.join(d, "d8_biaxial.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    d = sys.argv[1] if len(sys.argv) > 1 else "docs/results"
    plot_d7(d)
    plot_d8(d)
