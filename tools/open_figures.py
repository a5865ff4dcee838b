#!/usr/bin/python3
"""Figures of the open-boundary verification runs: for each run the gauges'
eta/dx, the mass in the domain relative to its start, and (with probes) the time-mean u
profile over the last quarter of the run.

usage: open_figures.py --png FILE RUN_DIR [RUN_DIR ...] [--dx DX]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--png", required=True)
    ap.add_argument("--dx", type=float, default=0.025)
    a = ap.parse_args()
    fig, axes = plt.subplots(len(a.runs), 3, figsize=(15, 3.6 * len(a.runs)), squeeze=False)
    for r, run in enumerate(a.runs):
        name = runio.case_name(runio.read_summary(run)) or os.path.basename(run)
        g = runio.read_gauges(run)
        for n in g.names:
            axes[r][0].plot(g.t, g[n] / a.dx, lw=0.8, label=n)
        axes[r][0].set_ylabel("eta / dx")
        axes[r][0].set_title(name + ": gauges")
        e = np.genfromtxt(os.path.join(run, "energy.csv"), delimiter=",", names=True)
        axes[r][1].plot(e["t"], 100 * (e["mass"] / e["mass"][0] - 1), lw=0.8)
        axes[r][1].set_ylabel("mass change [%]")
        axes[r][1].set_title("water in the domain")
        probes = os.path.join(run, "probes.csv")
        if os.path.exists(probes):
            head = open(probes).readline().strip().split(",")
            d = np.loadtxt(probes, delimiter=",", skiprows=1, ndmin=2)
            last = d[:, 0] >= d[-1, 0] - 0.25 * (d[-1, 0] - d[0, 0])
            zs, us = [], []
            for i, h in enumerate(head):
                if h.endswith(".u"):
                    us.append(np.nanmean(d[last, i]))
                    zs.append(h[:-2])
            axes[r][2].barh(range(len(us)), us)
            axes[r][2].set_yticks(range(len(us)), zs)
            axes[r][2].set_xlabel("time-mean u [m/s]")
            axes[r][2].set_title("probes, last quarter of the run")
        for c in range(3):
            axes[r][c].grid(alpha=0.3)
            if c < 2:
                axes[r][c].set_xlabel("t [s]")
        axes[r][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print("wrote %s" % a.png)


if __name__ == "__main__":
    main()
