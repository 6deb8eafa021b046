#!/usr/bin/python3
"""scripts/deformation_stats.py (the history-file form of src/io/deformation.hpp) on analytic
velocity fields: pure divergence, pure shear, rigid rotation (zero deformation), to round-off,
with cells without ice; the statistics of known values; and the `history` command on a small
history-like netCDF file (siu, siv, x, y, time). Exit 77 (skipped) without numpy/netCDF4.

Usage: test_deformation_stats.py SOURCE_DIR
"""
import importlib.util
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import netCDF4
except ImportError as e:  # pragma: no cover
    print("skipped: %s" % e)
    sys.exit(77)

src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../..")
script = os.path.join(src, "scripts", "deformation_stats.py")
spec = importlib.util.spec_from_file_location("deformation_stats", script)
ds = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ds)

nx, ny, dx, dy = 12, 9, 8e3, 6e3
X, Y = np.meshgrid((np.arange(nx) + 0.5) * dx + 3e5, (np.arange(ny) + 0.5) * dy - 2e5)
holes = np.zeros((ny, nx), bool)
holes[:, 5] = True
holes[4, 9] = True
holes[:2, :2] = True
failures = []


def check(name, u, v, d_exact, s_exact):
    for with_holes in (False, True):
        uu, vv = u.copy(), v.copy()
        if with_holes:
            uu[holes] = np.nan
            vv[holes] = np.nan
        tol = 64 * np.finfo(float).eps * np.nanmax(np.hypot(uu, vv)) / min(dx, dy)
        D, S, E = ds.strain_rates(uu, vv, dx, dy)
        ok = np.isfinite(uu)
        if not np.all(np.isfinite(E[ok])) or np.any(np.isfinite(E[~ok])):
            failures.append("%s: strain rate defined on the wrong cells" % name)
        for what, got, want in (("D", D, d_exact), ("S", S, s_exact), ("eps", E, math.hypot(d_exact, s_exact))):
            err = np.nanmax(np.abs(got[ok] - want))
            if not err <= tol:
                failures.append("%s%s: %s off by %.3e (tol %.3e)" % (name, " with holes" if with_holes else "", what, err, tol))


a, w = 3e-6, 1.458e-4
check("pure divergence", a * X, a * Y, 2 * a, 0.0)
check("pure shear", a * Y, a * X, 0.0, 2 * a)
check("pure shear (axes)", a * X, -a * Y, 0.0, 2 * a)
check("rigid rotation", 0.3 - w * Y, -0.1 + w * X, 0.0, 0.0)
check("rotation + divergence + shear", -w * Y + a * X + 0.5 * a * Y, w * X + a * Y + 0.5 * a * X, 2 * a, a)

eps = np.array([0.01, 0.02, 0.05, 0.05, 0.08, 0.1, 0.2, 0.4, 0.8, np.nan, 0.15])
s = ds.statistics(0.6 * eps, 0.8 * eps, eps, lkf=0.1, tail_min=0.1)
want_alpha = 1 + 5 / sum(math.log(q / 0.1) for q in (0.1, 0.2, 0.4, 0.8, 0.15))
if s["cells"] != 10 or abs(s["lkf_fraction"] - 0.4) > 1e-15 or s["tail_cells"] != 5 or \
        abs(s["tail_exponent"] - want_alpha) > 1e-14 or abs(s["mean_total"] - np.nansum(eps) / 10) > 1e-15:
    failures.append("statistics: %s (alpha wanted %.15g)" % (s, want_alpha))

# history command: two records of u = g (y - ym) / 2, v = g (x - xm) / 2, g = 1e-6 s-1: S = g =
# 0.0864 day-1 in every cell with ice (none above 0.1 day-1; all in the tail from 0.02 day-1,
# alpha = 1 + 1 / ln(0.0864 / 0.02)).
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "h.nc")
    with netCDF4.Dataset(path, "w") as f:
        f.createDimension("time", None)
        f.createDimension("y", ny)
        f.createDimension("x", nx)
        f.createVariable("time", "f8", ("time",))[:] = [21600.0, 43200.0]
        f.createVariable("x", "f8", ("x",))[:] = X[0]
        f.createVariable("y", "f8", ("y",))[:] = Y[:, 0]
        su = f.createVariable("siu", "f4", ("time", "y", "x"), fill_value=1e20)
        sv = f.createVariable("siv", "f4", ("time", "y", "x"), fill_value=1e20)
        g = 1e-6
        U = np.ma.masked_array(0.5 * g * (Y - Y.mean()), holes)
        V = np.ma.masked_array(0.5 * g * (X - X.mean()), holes)
        su[0], sv[0], su[1], sv[1] = U, V, U, V
    out = subprocess.run([sys.executable, script, "history", path, "--records", "0:2"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        failures.append("history: exit %d: %s" % (out.returncode, out.stderr))
    else:
        vals = out.stdout.strip().splitlines()[-1].split(",")
        cells, mean, lkf, alpha = int(vals[3]), float(vals[4]), float(vals[7]), float(vals[9])
        n_ice = 2 * int((~holes).sum())
        # float storage: relative round-off ~1e-7 of the velocity over the differences
        if cells != n_ice or abs(mean - 0.0864) > 1e-5 or lkf != 0.0 or \
                abs(alpha - (1 + 1 / math.log(0.0864 / 0.02))) > 1e-3:
            failures.append("history: %s (cells wanted %d)" % (out.stdout, n_ice))
    bad = subprocess.run([sys.executable, script, "history", path, "--records", "0:5"],
                         capture_output=True, text=True)
    if bad.returncode == 0 or "has records 0..1" not in bad.stderr:
        failures.append("history --records 0:5 on 2 records: exit %d, %s" % (bad.returncode, bad.stderr))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("deformation_stats.py: analytic fields to round-off, statistics, history command: ok")
