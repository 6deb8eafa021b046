#!/usr/bin/python3
"""Log-log work-precision plots (error vs wall time) from docs/results/wp_*.csv.

Usage: scripts/wp_plot.py [RESULTS_DIR]   (default docs/results). Writes wp_<case>.png.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def col(rows, name):
    return [float(r[name]) for r in rows]


def annotate(ax, xs, ys, labels):
    for x, y, t in zip(xs, ys, labels):
        ax.annotate(t, (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)


def floor(v, eps=1e-16):
    return [max(x, eps) for x in v]


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "docs/results"
    machine = ""
    mp = os.path.join(d, "wp_machine.txt")
    if os.path.exists(mp):
        machine = open(mp).read().splitlines()[1].replace("cpu: ", "")

    # D1 free drift
    rows = read(os.path.join(d, "wp_free_drift.csv"))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    t = col(rows, "wall_s_median")
    ax.loglog(t, floor(col(rows, "position_rel_error")), "o-", label="position after 1 day (vs RK4 reference)")
    ax.loglog(t, floor(col(rows, "speed_rel_error")), "s--", label="steady drift speed (vs PHYSICS §3)")
    annotate(ax, t, floor(col(rows, "position_rel_error")), ["%g s" % float(r["max_substep_s"]) for r in rows])
    ax.axhline(5e-3, color="grey", lw=0.8, ls=":", label="D1 tolerance 0.5 %")
    ax.set_xlabel("wall time, s (1024 elements, 1 day; median of runs)")
    ax.set_ylabel("relative error")
    ax.set_title("D1 free drift: sub-step sweep (dynamics.max_substep)")
    ax.legend(fontsize=8)
    ax.text(0.01, 0.01, machine, transform=ax.transAxes, fontsize=6, color="grey")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "wp_free_drift.png"), dpi=120)
    plt.close(fig)

    # D2 two discs
    rows = read(os.path.join(d, "wp_two_discs.csv"))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    t = col(rows, "wall_s_median")
    ax.loglog(t, col(rows, "restitution_mean_rel_error"), "o-", label="restitution e, mean over 256 pairs")
    ax.loglog(t, col(rows, "restitution_max_rel_error"), "o:", color="C0", alpha=0.6, label="restitution e, worst pair")
    ax.loglog(t, col(rows, "contact_time_mean_rel_error"), "s-", label="contact time t_c, mean")
    annotate(ax, t, col(rows, "restitution_mean_rel_error"), ["cfl %g" % float(r["cfl"]) for r in rows])
    ax.axhline(1e-2, color="grey", lw=0.8, ls=":", label="D2 tolerance 1 %")
    ax.set_xlabel("wall time, s (512 elements, 300 s; median of runs)")
    ax.set_ylabel("relative error")
    ax.set_title("D2 two-disc collision (hooke, zeta = 0.3): dynamics.cfl sweep")
    ax.legend(fontsize=8)
    ax.text(0.01, 0.01, machine, transform=ax.transAxes, fontsize=6, color="grey")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "wp_two_discs.png"), dpi=120)
    plt.close(fig)

    # T1 Stefan
    rows = read(os.path.join(d, "wp_stefan.csv"))
    k = [r for r in rows if r["case"] == "stefan_kernel"]
    m = [r for r in rows if r["case"] == "stefan_model"]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    lab = lambda dt: ("%g h" % (dt / 3600) if dt < 86400 else "%g d" % (dt / 86400))
    ax.loglog(col(k, "wall_s_median"), col(k, "rel_error"), "o-",
              label="column kernel, fixed T_s, 1000 columns (vs Stefan law)")
    annotate(ax, col(k, "wall_s_median"), col(k, "rel_error"), [lab(float(r["dt_s"])) for r in k])
    ax.loglog(col(m, "wall_s_median"), col(m, "rel_error"), "s--",
              label="stefan scene via Model, 1 column (vs its 5-min run)")
    ax.axhline(1e-3, color="grey", lw=0.8, ls=":", label="T1 tolerance 0.1 %")
    ax.set_xlabel("wall time, s (100 days; median of runs)")
    ax.set_ylabel("relative error of h(100 d)")
    ax.set_title("T1 Stefan growth: thermodynamic step (coupling interval) sweep")
    ax.legend(fontsize=8)
    ax.text(0.01, 0.01, machine, transform=ax.transAxes, fontsize=6, color="grey")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "wp_stefan.png"), dpi=120)
    plt.close(fig)
    # D10 box test (optional: scripts/work_precision.sh --with-d10)
    bp = os.path.join(d, "wp_box_cyclone.csv")
    if os.path.exists(bp):
        rows = read(bp)
        fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
        for ax, case, key, title in (
            (axs[0], "box_cyclone_radius", "radius_m", "element radius (cfl 0.15), ref. r = 2.83 km"),
            (axs[1], "box_cyclone_cfl", "cfl", "dynamics.cfl (r = 8 km), ref. cfl 0.01"),
        ):
            rr = [r for r in rows if r["case"] == case][:-1]  # drop the reference itself
            t = col(rr, "wall_s")
            for name, lab, mk in (("siconc_rel_l2", "siconc", "o-"), ("sivol_rel_l2", "sivol", "s-"),
                                  ("sispeed_rel_l2", "ice speed", "^--")):
                ax.loglog(t, col(rr, name), mk, label=lab)
            fmt = (lambda r: "r %.1f km" % (float(r[key]) / 1e3)) if key == "radius_m" else (lambda r: "cfl %g" % float(r[key]))
            annotate(ax, t, col(rr, "siconc_rel_l2"), [fmt(r) for r in rr])
            ax.set_xlabel("wall time, s (2 days; single runs)")
            ax.set_ylabel("relative L2 error on the 8 km grid at day 2")
            ax.set_title("D10 box test: " + title, fontsize=9)
            ax.legend(fontsize=8)
            ax.text(0.01, 0.01, machine, transform=ax.transAxes, fontsize=6, color="grey")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "wp_box_cyclone.png"), dpi=120)
        plt.close(fig)
    # D4 bonded pair
    bp = os.path.join(d, "wp_bonded_pair.csv")
    if os.path.exists(bp):
        rows = read(bp)
        fig, ax = plt.subplots(figsize=(6, 4.5))
        t = col(rows, "wall_s_median")
        ax.loglog(t, floor(col(rows, "stretch_max_rel_error")), "o-",
                  label="elastic stretch = force / (k_n L), worst over 5 periods")
        ax.loglog(t, floor(col(rows, "exit_speed_rel_error")), "s-", label="exit speed after the break")
        ax.loglog(t, floor(col(rows, "t_fail_rel_error")), "^--",
                  label="break time (bounded by one sub-step)")
        annotate(ax, t, floor(col(rows, "stretch_max_rel_error")), ["cfl %g" % float(r["cfl"]) for r in rows])
        ax.axhline(1e-3, color="grey", lw=0.8, ls=":", label="D4 force tolerance 0.1 %")
        ax.set_xlabel("wall time, s (one pair, tension to failure; median of runs)")
        ax.set_ylabel("relative error vs the closed form")
        ax.set_title("D4 bonded pair through the Model: dynamics.cfl sweep")
        ax.legend(fontsize=8)
        ax.text(0.01, 0.01, machine, transform=ax.transAxes, fontsize=6, color="grey")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "wp_bonded_pair.png"), dpi=120)
        plt.close(fig)

    # arctic_basin (optional: scripts/work_precision.sh --with-arctic)
    ap = os.path.join(d, "wp_arctic_basin.csv")
    if os.path.exists(ap):
        rows = read(ap)
        amach = machine
        amp = os.path.join(d, "wp_arctic_machine.txt")
        if os.path.exists(amp):
            amach = open(amp).read().splitlines()[1].replace("cpu: ", "")
        fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
        for ax, field, title in ((axs[0], "siconc", "siconc"), (axs[1], "sithick", "sithick")):
            for case, mk, lab, fmt in (
                ("arctic_radius", "o-", "element radius (cfl 0.15)", lambda r: "%.1f km" % (float(r["radius_m"]) / 1e3)),
                ("arctic_cfl", "s-", "cfl (r = 25 km)", lambda r: "cfl %g" % float(r["cfl"])),
                ("arctic_E", "^-", "modulus E (r = 25 km)", lambda r: "E %.0e" % float(r["E_Pa"])),
            ):
                rr = [r for r in rows if r["case"] == case]
                if not rr:
                    continue
                x = col(rr, "sypd_cpu" if "sypd_cpu" in rr[0] else "sypd")
                y = floor(col(rr, field + "_rel_l2"))
                ax.loglog(x, y, mk, label=lab)
                annotate(ax, x, y, [fmt(r) for r in rr])
            ax.axhline(5e-2, color="grey", lw=0.8, ls=":", label="5 %")
            ax.axhline(1e-2, color="grey", lw=0.8, ls="--", label="1 %")
            days = rows[0]["days"]
            ax.set_xlabel("simulated years per day per core (CPU time of the run; single runs)")
            ax.set_ylabel("relative L2 error of %s on the 50 km grid at day %s" % (title, days))
            ax.set_title("arctic_basin vs the finest run (r = 17.7 km, cfl 0.15)", fontsize=9)
            ax.legend(fontsize=8)
            ax.text(0.01, 0.01, amach, transform=ax.transAxes, fontsize=6, color="grey")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "wp_arctic_basin.png"), dpi=120)
        plt.close(fig)
    # arctic_basin grid-error norms (scripts/work_precision.sh --with-arctic-norms)
    npth = os.path.join(d, "wp_arctic_norms.csv")
    if os.path.exists(npth):
        arctic_norms_plot(read(npth), os.path.join(d, "wp_arctic_norms.png"))
    print("wrote the wp_*.png plots in", d)


def arctic_norms_plot(rows, out):
    """Error against SYPD per core for three choices of the norm, against r = 12.5 km."""
    def sypd(r):
        return (float(r["day"]) / 365.0) / (float(r["run_cpu_s"]) / 86400.0)

    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    norms = (
        ("inst", "all", "o-", "all ocean cells, day 4 instantaneous (former norm)"),
        ("inst", "interior", "s-", "interior cells, day 4 instantaneous"),
        ("mean", "interior", "^-", "interior cells, 4-day mean (documented norm)"),
    )
    for ax, field in ((axs[0], "siconc"), (axs[1], "sithick")):
        for norm, cells, mk, lab in norms:
            rr = [r for r in rows if r["pair"].startswith("radius") and r["norm"] == norm
                  and r["cells"] == cells and r["grid_km"] == "50" and r["day"] != "0"]
            if not rr:
                continue
            x = [sypd(r) for r in rr]
            y = floor(col(rr, field + "_rel_l2"))
            line = ax.loglog(x, y, mk, label=lab)[0]
            if norm == "mean":
                annotate(ax, x, y, ["%.1f km" % (float(r["run"][1:].rstrip("p")) / 1e3)
                                    for r in rr])
            fl = [r for r in rows if r["pair"] == "floor25" and r["norm"] == norm
                  and r["cells"] == cells and r["grid_km"] == "50" and r["day"] != "0"]
            if fl:
                ax.axhline(float(fl[0][field + "_rel_l2"]), color=line.get_color(), lw=0.8,
                           ls="-.", alpha=0.7)
        ax.axhline(5e-2, color="grey", lw=0.8, ls=":", label="5 %")
        ax.axhline(1e-2, color="grey", lw=0.8, ls="--", label="1 %")
        ax.set_xlabel("simulated years per day per core (CPU time of the 4-day run)")
        ax.set_ylabel("relative L2 error of %s on the 50 km grid" % field)
        ax.set_title("arctic_basin vs r = 12.5 km (dash-dot: two 25 km runs, wind +1e-4)",
                     fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
