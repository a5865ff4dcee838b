#!/usr/bin/python3
"""The SPH strips' load balancing under mpirun (docs/parallel.md).

  load_balance.py RUN [--png FILE] [--json]

From RUN/decomposition.csv (one row per load balancing: t, the cuts, each rank's work in
seconds since the last balancing and its particles): the strip boundaries over time and
each rank's work per balancing window, with the imbalance max(work) / mean(work) per
window. Prints the imbalance's median and largest value over the run and over its second
half, and the cuts' range; with --png a figure of the cuts (top) and the ranks' work
(bottom) over time. Exit status 2 on missing or malformed run data.
"""

import argparse
import json
import sys

import numpy as np


def read(run):
    path = f"{run}/decomposition.csv"
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        sys.exit(f"load_balance.py: cannot read {path}: {e}")
    if data.shape[0] < 2:
        sys.exit(f"load_balance.py: {path} has fewer than two balancings")
    col = {n: k for k, n in enumerate(header)}
    cuts = [n for n in header if n.startswith("cut_")]
    work = [n for n in header if n.startswith("work_")]
    parts = [n for n in header if n.startswith("particles_")]
    if not work or len(parts) != len(work) or len(cuts) != len(work) - 1:
        sys.exit(f"load_balance.py: {path}: unexpected columns {header}")
    t = data[:, col["t"]]
    C = data[:, [col[n] for n in cuts]]
    W = data[:, [col[n] for n in work]]
    N = data[:, [col[n] for n in parts]]
    return t, C, W, N


def summary(t, C, W, N):
    imb = W.max(axis=1) / np.maximum(W.mean(axis=1), 1e-300)
    half = t >= t[0] + 0.5 * (t[-1] - t[0])
    return {
        "ranks": W.shape[1],
        "balancings": len(t),
        "imbalance_median": float(np.median(imb[1:])),  # (the first window: the start's cuts)
        "imbalance_max": float(imb[1:].max()),
        "imbalance_median_second_half": float(np.median(imb[half])),
        "cuts_first": C[0].tolist(),
        "cuts_last": C[-1].tolist(),
        "cuts_min": C.min(axis=0).tolist(),
        "cuts_max": C.max(axis=0).tolist(),
        "particles_last": N[-1].tolist(),
    }


def figure(t, C, W, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for k in range(C.shape[1]):
        a.plot(t, C[:, k], label=f"cut {k + 1}")
    a.set_ylabel("strip boundary x [m]")
    a.legend(loc="best")
    a.grid(alpha=0.3)
    for r in range(W.shape[1]):
        b.plot(t, W[:, r], label=f"rank {r}")
    b.set_ylabel("work per window [s]")
    b.set_xlabel("t [s]")
    b.legend(loc="best")
    b.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--png")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    t, C, W, N = read(a.run)
    s = summary(t, C, W, N)
    if a.json:
        print(json.dumps(s, indent=1))
    else:
        print(f"{s['ranks']} ranks, {s['balancings']} balancings")
        print(f"imbalance max/mean work: median {s['imbalance_median']:.3f}, largest {s['imbalance_max']:.3f}, "
              f"median over the second half {s['imbalance_median_second_half']:.3f}")
        for k in range(C.shape[1]):
            print(f"cut {k + 1}: {s['cuts_first'][k]:.3f} m at the first balancing, {s['cuts_last'][k]:.3f} m at the "
                  f"last, range {s['cuts_min'][k]:.3f}-{s['cuts_max'][k]:.3f} m")
    if a.png:
        figure(t, C, W, a.png)


if __name__ == "__main__":
    main()
