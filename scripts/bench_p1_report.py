#!/usr/bin/env python3
"""Summarise a scripts/bench_p1.sh run: floes and LAMMPS element-steps per second side by side.

Reads WORK/logs/log.lammps.SIZE.rR (LAMMPS logs) and WORK/logs/floes.SIZE.rR.txt (bench_p1
output), prints a Markdown table of the medians over repetitions and the ratio, and optionally
writes every run as CSV. "cpu" columns divide by the CPU time the process actually got
(LAMMPS's "%CPU use" line, bench_p1's process CPU clock), which shows how much of a wall-clock
difference is the shared machine.
"""
import argparse
import csv
import os
import re
import statistics
import sys

SIZE_N = {"10k": 10000, "100k": 100000, "1M": 1000000}


def parse_lammps(path):
    text = open(path).read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        raise SystemExit(f"{path}: no 'Loop time' line (did LAMMPS fail? see the log)")
    loop, steps, n = float(m.group(1)), int(m.group(3)), int(m.group(4))
    cpu = re.search(r"([0-9.]+)% CPU use", text)
    builds = re.search(r"Neighbor list builds = (\d+)", text)
    thermo = re.findall(r"^\s+(\d+)\s+(\d+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s*$", text, re.M)
    pair = re.search(r"^Pair\s*\|.*\|\s*([0-9.]+)\s*$", text, re.M)
    return {
        "n": n, "steps": steps, "loop_s": loop,
        "cpu_frac": float(cpu.group(1)) / 100 if cpu else float("nan"),
        "builds": int(builds.group(1)) if builds else -1,
        "ke_end": float(thermo[-1][2]) if thermo else float("nan"),
        "contacts": float(thermo[-1][3]) if thermo else float("nan"),
        "pair_pct": float(pair.group(1)) if pair else float("nan"),
    }


def parse_floes(path):
    text = open(path).read()
    m = re.search(r"N=(\d+) steps=(\d+) loop=([0-9.eE+-]+) s cpu=([0-9.]+)% .*builds=(\d+) "
                  r"pairs/elem=([0-9.]+) contacts/elem=([0-9.]+) KE ([0-9.eE+-]+) -> ([0-9.eE+-]+)", text)
    if not m:
        raise SystemExit(f"{path}: no result line (did bench_p1 fail? see the file)")
    prof = re.search(r"profile: kick\+drift ([0-9.]+)%\s+rebuild check ([0-9.]+)%\s+contact ([0-9.]+)%\s+rebuild ([0-9.]+)%", text)
    return {
        "n": int(m.group(1)), "steps": int(m.group(2)), "loop_s": float(m.group(3)),
        "cpu_frac": float(m.group(4)) / 100, "builds": int(m.group(5)),
        "contacts": float(m.group(7)), "ke_end": float(m.group(9)),
        "profile": prof.groups() if prof else None,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--logs", required=True)
    ap.add_argument("--sizes", nargs="+", default=["10k", "100k", "1M"])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--csv")
    a = ap.parse_args()

    rows = []
    for size in a.sizes:
        for r in range(1, a.reps + 1):
            for code, fname, parse in (("floes", f"floes.{size}.r{r}.txt", parse_floes),
                                       ("lammps", f"log.lammps.{size}.r{r}", parse_lammps)):
                path = os.path.join(a.logs, fname)
                if not os.path.exists(path):
                    continue
                d = parse(path)
                d.update(code=code, size=size, rep=r)
                d["rate"] = d["n"] * d["steps"] / d["loop_s"]
                d["rate_cpu"] = d["rate"] / d["cpu_frac"] if d["cpu_frac"] > 0 else float("nan")
                rows.append(d)

    print()
    print("| N | steps | reps | floes Melement-steps/s (median) | LAMMPS Mparticle-steps/s (median) "
          "| ratio of medians | per-rep ratios | floes / LAMMPS per CPU-second | CPU share floes / LAMMPS |")
    print("|---|---|---|---|---|---|---|---|---|")
    for size in a.sizes:
        f = [d for d in rows if d["size"] == size and d["code"] == "floes"]
        l = [d for d in rows if d["size"] == size and d["code"] == "lammps"]
        if not f:
            continue
        fm = statistics.median(d["rate"] for d in f) / 1e6
        fc = statistics.median(d["rate_cpu"] for d in f) / 1e6
        fs = statistics.median(d["cpu_frac"] for d in f)
        if l:
            lm = statistics.median(d["rate"] for d in l) / 1e6
            lc = statistics.median(d["rate_cpu"] for d in l) / 1e6
            ls = statistics.median(d["cpu_frac"] for d in l)
            per = ", ".join(f"{x['rate'] / y['rate']:.2f}" for x in f for y in l if x["rep"] == y["rep"])
            print(f"| {SIZE_N[size]} | {f[0]['steps']} | {len(f)} | {fm:.2f} | {lm:.2f} | **{fm / lm:.2f}** "
                  f"| {per} | {fc:.2f} / {lc:.2f} = {fc / lc:.2f} | {fs:.0%} / {ls:.0%} |")
        else:
            print(f"| {SIZE_N[size]} | {f[0]['steps']} | {len(f)} | {fm:.2f} | - | - | - | {fc:.2f} / - | {fs:.0%} / - |")
    print()
    print("| N | code | rep | loop s | CPU share | element-steps/s | builds | contacts/elem at end | KE at end | time split |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for d in rows:
        split = ""
        if d["code"] == "floes" and d.get("profile"):
            p = d["profile"]
            split = f"kick+drift {p[0]}%, check {p[1]}%, contact {p[2]}%, rebuild {p[3]}%"
        elif d["code"] == "lammps":
            split = f"Pair {d['pair_pct']}%"
        print(f"| {d['n']} | {d['code']} | {d['rep']} | {d['loop_s']:.3f} | {d['cpu_frac']:.0%} | "
              f"{d['rate']:.4g} | {d['builds']} | {d['contacts']:.4f} | {d['ke_end']:.4g} | {split} |")
    if a.csv:
        keys = ["size", "n", "code", "rep", "steps", "loop_s", "cpu_frac", "rate", "rate_cpu", "builds",
                "contacts", "ke_end"]
        with open(a.csv, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
            w.writeheader()
            for d in rows:
                w.writerow(d)
        print(f"\nwrote {a.csv}", file=sys.stderr)


if __name__ == "__main__":
    main()
