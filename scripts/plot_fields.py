#!/usr/bin/python3
"""Maps of a floes history field over time, with land shown, and time series of the global
ice area and volume.

usage: plot_fields.py FILE [--var siconc] [--time all|last|0,3,7] [--max-panels 6]
                      [--out DIR] [--each]

Writes (names printed on stdout):
  DIR/<file stem>_<var>.png     panels of the field at the chosen records (land grey)
  DIR/<file stem>_<var>_tK.png  one map per record with --each
  DIR/<file stem>_series.png    siarean (1e6 km2) and sivoln (1e3 km3) against time
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

CMAPS = {"siconc": "Blues_r", "sithick": "viridis", "sivol": "viridis", "simass": "viridis",
         "sispeed": "magma", "sidivvel": "RdBu_r", "siu": "RdBu_r", "siv": "RdBu_r"}


def pick_times(spec, n):
    if spec == "all":
        return list(range(n))
    if spec == "last":
        return [n - 1]
    out = []
    for part in spec.split(","):
        k = int(part)
        if k < 0:
            k += n
        if not 0 <= k < n:
            sys.exit(f"--time: record {part} is outside 0..{n - 1}")
        out.append(k)
    return out


def time_label(ds, k):
    t = ds["time"].values[k]
    if hasattr(t, "strftime"):  # cftime dates (noleap, 360_day calendars)
        return t.strftime("%Y-%m-%d %H:%M")
    try:
        return np.datetime_as_string(t, unit="h").replace("T", " ") + ":00"
    except (TypeError, ValueError):
        return str(t)


def time_axis(ds):
    """Values to plot against and an axis label: dates, or days since the first record for
    calendars numpy cannot hold (cftime objects)."""
    t = ds["time"].values
    if np.issubdtype(t.dtype, np.datetime64):
        return t, None
    if t.size and hasattr(t[0], "strftime"):
        days = np.array([(x - t[0]).total_seconds() / 86400.0 for x in t])
        return days, f"days since {t[0].strftime('%Y-%m-%d %H:%M')} ({t[0].calendar})"
    return t, "time"


def draw_map(ax, ds, var, k, vmin, vmax):
    x = ds["x"].values / 1e3
    y = ds["y"].values / 1e3
    field = ds[var].isel(time=k).values
    land = (ds["mask"].values == 0) if "mask" in ds else np.zeros(field.shape, bool)
    if land.any():
        ax.pcolormesh(x, y, np.where(land, 1.0, np.nan), cmap="Greys", vmin=0, vmax=1.6,
                      shading="nearest")
    cmap = plt.get_cmap(CMAPS.get(var, "viridis")).copy()
    cmap.set_bad(alpha=0.0)
    im = ax.pcolormesh(x, y, np.ma.masked_invalid(field), cmap=cmap, vmin=vmin, vmax=vmax,
                       shading="nearest")
    if land.any():
        ax.contour(x, y, land.astype(float), levels=[0.5], colors="k", linewidths=0.6)
    ax.set_aspect("equal")
    ax.set_title(time_label(ds, k), fontsize=9)
    ax.set_xlabel("x (km)")
    if ax.get_subplotspec().is_first_col():
        ax.set_ylabel("y (km)")
    return im


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--var", default="siconc")
    ap.add_argument("--time", default="all", help="all, last, or comma-separated record indices")
    ap.add_argument("--max-panels", type=int, default=6)
    ap.add_argument("--out", default=None, help="output folder (default: next to FILE)")
    ap.add_argument("--each", action="store_true", help="also one PNG per record")
    a = ap.parse_args()

    ds = xr.open_dataset(a.file)
    if a.var not in ds:
        fields = [v for v in ds.data_vars if ds[v].dims == ("time", "y", "x")]
        sys.exit(f"{a.file}: no variable '{a.var}'; the maps can show: {', '.join(fields)}")
    out = a.out or os.path.dirname(os.path.abspath(a.file))
    os.makedirs(out, exist_ok=True)
    stem = os.path.splitext(os.path.basename(a.file))[0]
    n = ds.sizes["time"]
    times = pick_times(a.time, n)
    if len(times) > a.max_panels:  # spread the panels over the chosen records
        idx = np.linspace(0, len(times) - 1, a.max_panels).round().astype(int)
        times = [times[i] for i in idx]
    v = ds[a.var]
    vals = v.isel(time=times).values
    vmin, vmax = float(np.nanmin(vals)), float(np.nanmax(vals))
    if a.var == "siconc":
        vmin, vmax = 0.0, 100.0
    if a.var in ("sidivvel", "siu", "siv"):
        m = max(abs(vmin), abs(vmax))
        vmin, vmax = -m, m
    units = v.attrs.get("units", "")
    written = []

    ncol = min(3, len(times))
    nrow = int(np.ceil(len(times) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol + 0.8, 3.8 * nrow), squeeze=False)
    im = None
    for ax, k in zip(axes.flat, times):
        im = draw_map(ax, ds, a.var, k, vmin, vmax)
    for ax in list(axes.flat)[len(times):]:
        ax.set_visible(False)
    fig.colorbar(im, ax=axes.ravel().tolist(), label=f"{a.var} ({units})", shrink=0.85)
    fig.suptitle(f"{v.attrs.get('long_name', a.var)} — {ds.attrs.get('title', '')}", fontsize=10)
    path = os.path.join(out, f"{stem}_{a.var}.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)

    if a.each:
        for k in times:
            fig, ax = plt.subplots(figsize=(5.6, 4.6))
            im = draw_map(ax, ds, a.var, k, vmin, vmax)
            fig.colorbar(im, ax=ax, label=f"{a.var} ({units})")
            path = os.path.join(out, f"{stem}_{a.var}_t{k}.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            written.append(path)

    series = [s for s in ("siarean", "siareas", "sivoln", "sivols", "siextentn") if s in ds]
    if series and n > 0:
        fig, ax1 = plt.subplots(figsize=(7, 3.6))
        t, tlabel = time_axis(ds)
        for s in [s for s in series if s.startswith("siarea") or s.startswith("siext")]:
            ax1.plot(t, ds[s].values, marker="o", ms=3, label=f"{s} ({ds[s].attrs.get('units')})")
        ax1.set_ylabel("area (1e6 km2)")
        ax2 = ax1.twinx()
        for s in [s for s in series if s.startswith("sivol")]:
            ax2.plot(t, ds[s].values, "--", color="C3", marker="s", ms=3,
                     label=f"{s} ({ds[s].attrs.get('units')})")
        ax2.set_ylabel("volume (1e3 km3)")
        h1, l1 = ax1.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax1.legend(h1 + h2, l1 + l2, fontsize=8, loc="best")
        ax1.set_title("global sea-ice area and volume", fontsize=10)
        if tlabel:
            ax1.set_xlabel(tlabel)
        else:
            fig.autofmt_xdate()
        fig.tight_layout()
        path = os.path.join(out, f"{stem}_series.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
