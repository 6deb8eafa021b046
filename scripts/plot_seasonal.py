#!/usr/bin/env python3
"""Plot the T2 seasonal cycle (Semtner/Fletcher forcing) from the CSV files that the test
test_thermo_seasonal_cycle writes in its working directory.

usage: plot_seasonal.py BUILD_TEST_DIR OUT_DIR
  reads  BUILD_TEST_DIR/t2_seasonal.csv (last year, daily) and t2_years.csv (yearly summary)
  writes OUT_DIR/t2_seasonal.png, OUT_DIR/t2_seasonal.csv, OUT_DIR/t2_years.csv
"""
import csv
import shutil
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    src, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    d = read(src / "t2_seasonal.csv")
    y = read(src / "t2_years.csv")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(d["day"], d["ice_thickness_m"], label="ice thickness")
    ax[0].plot(d["day"], d["snow_depth_m"], label="snow depth")
    ax[0].set_xlabel("day of year (year 50)")
    ax[0].set_ylabel("m")
    ax[0].set_title("Zero-layer column, Semtner/Fletcher forcing")
    ax[0].legend()
    ax[1].plot(y["year"], y["mean_m"], label="annual mean")
    ax[1].plot(y["year"], y["max_m"], label="annual max")
    ax[1].plot(y["year"], y["min_m"], label="annual min")
    ax[1].set_xlabel("year")
    ax[1].set_ylabel("ice thickness (m)")
    ax[1].set_title("Approach to the periodic state")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(out / "t2_seasonal.png", dpi=110)
    shutil.copy(src / "t2_seasonal.csv", out / "t2_seasonal.csv")
    shutil.copy(src / "t2_years.csv", out / "t2_years.csv")


if __name__ == "__main__":
    main()
