#!/usr/bin/python3
"""Dam break (cases/verification/sph_dam_break.yaml): the surge front x_f(t) from the
particle fields and the pressure on the far wall from probes.csv, in the usual
dimensionless form x_f/H, t sqrt(g/H), p/(rho g H). Writes a PNG.

usage: sph_dam_break.py RUN_DIR [--png FILE] [--height H] [--bed Z]
"""
import argparse
import csv
import glob
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_vtu_fluid(path):
    s = open(path).read()
    pts = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", s, re.S).group(1)
    xyz = np.array(pts.split(), float).reshape(-1, 3)
    kind = np.array(re.search(r'Name="kind" format="ascii">(.*?)</DataArray>', s, re.S).group(1).split(), float)
    return xyz[kind == 0, 0], xyz[kind == 0, 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--png")
    ap.add_argument("--height", type=float, default=1.0, help="column height H [m]")
    ap.add_argument("--bed", type=float, default=-1.0, help="bed elevation [m]")
    a = ap.parse_args()
    g, H = 9.81, a.height
    pvd = open(os.path.join(a.run, "fields", "sph.pvd")).read()
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)
    t_front, x_front = [], []
    for t, f in entries:
        x, z = read_vtu_fluid(os.path.join(a.run, "fields", f))
        near_bed = z < a.bed + 0.1 * H
        t_front.append(float(t) * np.sqrt(g / H))
        x_front.append(x[near_bed].max() / H)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(t_front, x_front, "o-", label="hywave SPH")
    a1.set_xlabel("t (g/H)^1/2")
    a1.set_ylabel("x_front / H")
    a1.set_xlim(0, 3)
    a1.grid(alpha=0.3)
    a1.legend()
    probes = os.path.join(a.run, "probes.csv")
    if os.path.isfile(probes):
        rows = list(csv.reader(open(probes)))
        head, data = rows[0], np.array(rows[1:], float)
        col = [i for i, h in enumerate(head) if h.endswith(".p")][0]
        a2.plot(data[:, 0] * np.sqrt(g / H), data[:, col] / (1000 * g * H), lw=0.8)
        a2.set_xlabel("t (g/H)^1/2")
        a2.set_ylabel(f"{head[col]} / (rho g H)")
        a2.grid(alpha=0.3)
    fig.suptitle("Dam break, H x 2H column in a 5.366 H tank")
    fig.tight_layout()
    out = a.png or os.path.join(a.run, "dam_break.png")
    fig.savefig(out, dpi=120)
    for t, x in zip(t_front, x_front):
        if t <= 3.0:
            print(f"t* = {t:5.2f}  x_front/H = {x:6.3f}")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
