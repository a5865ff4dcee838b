#!/usr/bin/python3
"""Gauges of runs that differ in one setting (e.g. the SPH kernel), side by side against
theory: one panel per gauge, each run's eta(t), theory.csv dashed, and the mean
crest-to-trough height of each run in the legend.

  kernel_compare.py RUN1 [RUN2 ...] --labels A,B --gauges g20,g25 [--window T0 T1]
                    [--png FILE]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402
import wavemetrics  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", help="comma-separated, one per run (default: the directory names)")
    ap.add_argument("--gauges", required=True)
    ap.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"))
    ap.add_argument("--png", default="kernel_compare.png")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        sys.exit("kernel_compare.py: give one label per run")
    names = a.gauges.split(",")
    recs = [runio.read_gauges(r) for r in a.runs]
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 2.4 * len(names)), sharex=True, squeeze=False)
    for ax, n in zip(axes[:, 0], names):
        th = os.path.join(a.runs[0], "theory.csv")
        if os.path.exists(th):
            d = np.genfromtxt(th, delimiter=",", names=True)
            if n in d.dtype.names:
                ax.plot(d["t"], d[n], "k--", lw=1, label="theory")
        for rec, lab in zip(recs, labels):
            if n not in rec.eta:
                continue
            t, e = rec.t, rec.eta[n]
            H = wavemetrics.mean_wave_height(t, e, tuple(a.window)) if a.window else np.nan
            ax.plot(t, e, lw=1.2, label=f"{lab} (H {H:.4f} m)" if np.isfinite(H) else lab)
        if a.window:
            ax.set_xlim(a.window[0] - 2, a.window[1])
        ax.set_ylabel(f"eta at {n} [m]")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print(f"kernel_compare.py: wrote {a.png}")


if __name__ == "__main__":
    main()
