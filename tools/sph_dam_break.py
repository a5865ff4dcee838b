#!/usr/bin/python3
"""Dam break (cases/verification/sph_dam_break.yaml): the surge front x_f(t) from the
particle fields, the pressure on the far wall from probes.csv and the total energy from
energy.csv, for one or several runs (resolutions), in the usual dimensionless form
x_f/H, t sqrt(g/H), p/(rho g H), E/(rho g H^3). Writes a PNG; prints the front positions
and the energy statistics (samples where the total rises, the largest rise).

usage: sph_dam_break.py RUN_DIR [RUN_DIR ...] [--png FILE] [--height H] [--bed Z]
The front's reference line is the shallow-water (Ritter) front x0 + 2 sqrt(g H) t, the
upper bound that a real column approaches only after its first instants.
"""
import argparse
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def front(run, bed, H, g):
    pvd = open(os.path.join(run, "fields", "sph.pvd")).read()
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)
    t_front, x_front = [], []
    for t, f in entries:
        d = runio.read_vtu(os.path.join(run, "fields", f))
        water = d["kind"] != 1
        near_bed = water & (d["z"] < bed + 0.1 * H)
        t_front.append(float(t) * np.sqrt(g / H))
        x_front.append(d["x"][near_bed].max() / H)
    return np.array(t_front), np.array(x_front)


def label(run):
    try:
        s = json.load(open(os.path.join(run, "summary.json")))
        n = s["particles"]["initial"]
        return "%s (%d particles)" % (os.path.basename(os.path.normpath(run)), n)
    except (OSError, KeyError, ValueError):
        return os.path.basename(os.path.normpath(run))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--png")
    ap.add_argument("--height", type=float, default=1.0, help="column height H [m]")
    ap.add_argument("--bed", type=float, default=-1.0, help="bed elevation [m]")
    a = ap.parse_args()
    g, H, rho = 9.81, a.height, 1000.0
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4))
    for run in a.runs:
        lab = label(run)
        tf, xf = front(run, a.bed, H, g)
        a1.plot(tf, xf, "o-", ms=3, label=lab)
        for t, x in zip(tf, xf):
            if t <= 3.0:
                print(f"{lab}: t* = {t:5.2f}  x_front/H = {x:6.3f}")
        probes = os.path.join(run, "probes.csv")
        if os.path.isfile(probes):
            rows = list(csv.reader(open(probes)))
            head, data = rows[0], np.array(rows[1:], float)
            col = [i for i, h in enumerate(head) if h.endswith(".p")][0]
            a2.plot(data[:, 0] * np.sqrt(g / H), data[:, col] / (rho * g * H), lw=0.8, label=lab)
            a2.set_ylabel(f"{head[col]} / (rho g H)")
        e = np.genfromtxt(os.path.join(run, "energy.csv"), delimiter=",", names=True)
        E = e["total"]
        dE = np.diff(E)
        rises = dE > 0
        print(f"{lab}: energy falls by {E[0] - E[-1]:.1f} J/m; rises in {rises.sum()} of "
              f"{dE.size} samples, largest {dE.max() if rises.any() else 0.0:.3g} J/m")
        a3.plot(e["t"] * np.sqrt(g / H), (E - E[0]) / (rho * g * H ** 3), lw=0.8, label=lab)
    tt = np.linspace(0, 3, 50)
    a1.plot(tt, 2.0 + 2.0 * tt, "k--", lw=0.8, label="shallow water (Ritter)")
    a1.set_xlabel("t (g/H)^1/2")
    a1.set_ylabel("x_front / H")
    a1.set_xlim(0, 3)
    a1.set_ylim(2, 5.5)
    a2.set_xlabel("t (g/H)^1/2")
    a3.set_xlabel("t (g/H)^1/2")
    a3.set_ylabel("(E - E0) / (rho g H^3)")
    for ax in (a1, a2, a3):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Dam break, H x 2H column in a 5.366 H tank")
    fig.tight_layout()
    out = a.png or os.path.join(a.runs[0], "dam_break.png")
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
