#!/usr/bin/python3
"""Compare the gauges of a coupled run with a reference run (the two-way checks).

  two_way_compare.py RUN REFERENCE --height H [--gauges g5,g6] [--window T0 T1]
                     [--png FILE] [--labels RUN,REFERENCE] [--json]

For each gauge both runs have (or those given), over the window (default: the last
third of the shorter record):
  mean H_k   mean crest-to-trough height in each run, and their difference / H
  max |d|    largest |eta_run - eta_ref| / H
  rms d      RMS of eta_run - eta_ref, / H
Used for: the partial standing wave in front of a wall seen in the FNPF region of a
coupled run against the FNPF-only run (within 5 % of H), and multi-rate against one-dt
stepping (within 0.5 % of H).
"""

import argparse
import json
import sys

import numpy as np

import runio
import wavemetrics


def compare(run, ref, height, names=None, window=None):
    a = runio.read_gauges(run)
    b = runio.read_gauges(ref)
    common = [n for n in a.names if n in b.names]
    if names:
        missing = [n for n in names if n not in common]
        if missing:
            raise runio.RunDataError("gauges %s are not in both runs (common: %s)"
                                     % (", ".join(missing), ", ".join(common)))
        common = names
    t_end = min(a.t[-1], b.t[-1])
    if window is None:
        window = (t_end * 2.0 / 3.0, t_end)
    rows = []
    for n in common:
        t = a.t[(a.t >= window[0]) & (a.t <= window[1])]
        ea = np.interp(t, a.t, a[n])
        eb = np.interp(t, b.t, b[n])
        ok = np.isfinite(ea) & np.isfinite(eb)
        d = ea[ok] - eb[ok]
        ha = wavemetrics.mean_wave_height(a.t, a[n], window)
        hb = wavemetrics.mean_wave_height(b.t, b[n], window)
        rows.append({"gauge": n, "height_run": ha, "height_ref": hb,
                     "height_diff": (ha - hb) / height,
                     "max_diff": float(np.max(np.abs(d))) / height if len(d) else float("nan"),
                     "rms_diff": float(np.sqrt(np.mean(d * d))) / height if len(d) else float("nan")})
    return {"window": list(window), "height": height, "gauges": rows}


def plot(run, ref, result, png, labels=("run", "reference")):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    a = runio.read_gauges(run)
    b = runio.read_gauges(ref)
    names = [r["gauge"] for r in result["gauges"]]
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 1.8 * len(names) + 0.6), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, n in zip(axes, names):
        ax.plot(b.t, b[n], "k-", lw=1.2, label=labels[1])
        ax.plot(a.t, a[n], "r--", lw=1.0, label=labels[0])
        ax.axvspan(*result["window"], color="0.92", zorder=0)
        ax.set_ylabel("%s  eta [m]" % n)
    axes[0].legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run")
    p.add_argument("reference")
    p.add_argument("--height", type=float, required=True, help="wave height H [m] (the scale)")
    p.add_argument("--gauges", type=lambda s: runio.parse_list(s), default=None)
    p.add_argument("--window", type=float, nargs=2, default=None)
    p.add_argument("--png", default=None)
    p.add_argument("--labels", type=lambda s: runio.parse_list(s), default=["run", "reference"],
                   help="the figure's legend: RUN,REFERENCE")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    try:
        res = compare(args.run, args.reference, args.height, args.gauges, args.window)
    except runio.RunDataError as e:
        print("two_way_compare: %s" % e, file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print("window %.2f-%.2f s, H = %g m" % (res["window"][0], res["window"][1], res["height"]))
        print("%-8s %10s %10s %9s %9s %9s" % ("gauge", "H run", "H ref", "dH/H", "max|d|/H", "rms d/H"))
        for r in res["gauges"]:
            print("%-8s %10.5f %10.5f %8.2f%% %8.2f%% %8.2f%%" % (
                r["gauge"], r["height_run"], r["height_ref"], 100 * r["height_diff"],
                100 * r["max_diff"], 100 * r["rms_diff"]))
    if args.png:
        if len(args.labels) != 2:
            p.error("--labels takes two names: RUN,REFERENCE")
        plot(args.run, args.reference, res, args.png, args.labels)
    return 0


if __name__ == "__main__":
    sys.exit(main())
