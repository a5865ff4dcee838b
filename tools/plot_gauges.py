#!/usr/bin/python3
"""Plot the surface elevation at the gauges of a hywave run.

  plot_gauges.py DIR [--png FILE] [--gauges g1,g2] [--tmin T] [--tmax T]

One panel per gauge (at most 8: the first 8 columns of gauges.csv, or those
chosen with --gauges): numerical eta (solid) and, when DIR/theory.csv exists,
the case's wave theory (dashed). Writes DIR/gauges.png unless --png is given.
Exits 1 with a message when gauges.csv is missing, empty or lacks a gauge.
"""

import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")           # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import runio

MAX_PANELS = 8


def plot_gauges(run_dir, png=None, gauges=None, tmin=None, tmax=None):
    """Draw the panels and save the figure; returns the PNG path."""
    num = runio.read_gauges(run_dir)
    theory = runio.read_theory(run_dir)
    names = gauges if gauges else num.names[:MAX_PANELS]
    for name in names:
        num[name]               # raises a clear error for an unknown gauge
    if len(names) > MAX_PANELS:
        print("plot_gauges: plotting the first %d of %d gauges"
              % (MAX_PANELS, len(names)), file=sys.stderr)
        names = names[:MAX_PANELS]

    lo = num.t[0] if tmin is None else tmin
    hi = num.t[-1] if tmax is None else tmax
    shown = (num.t >= lo) & (num.t <= hi)
    if not np.any(shown):
        raise runio.RunDataError("no samples in [%g, %g] s (record spans "
                                 "%g to %g s)" % (lo, hi, num.t[0], num.t[-1]))

    fig, axes = plt.subplots(len(names), 1, sharex=True, squeeze=False,
                             figsize=(10, 1.9 * len(names) + 1.0))
    for ax, name in zip(axes[:, 0], names):
        ax.plot(num.t[shown], num[name][shown], "-", color="C0", lw=1.2,
                label="numerical")
        if theory is not None and name in theory:
            keep = (theory.t >= lo) & (theory.t <= hi)
            ax.plot(theory.t[keep], theory[name][keep], "--", color="C3",
                    lw=1.0, label="theory")
        ax.set_ylabel(r"$\eta$ at %s [m]" % name)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize="small")
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 0].set_xlim(lo, hi)

    title = runio.case_name(runio.read_summary(run_dir))
    title = "%s: surface elevation" % title if title else "surface elevation"
    fig.suptitle(title)
    fig.tight_layout()
    png = png or os.path.join(run_dir, "gauges.png")
    fig.savefig(png, dpi=120)
    plt.close(fig)
    return png


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Plot eta(t) at the gauges of a hywave run directory, "
        "with theory.csv dashed when present.")
    parser.add_argument("dir", help="run directory with gauges.csv")
    parser.add_argument("--png", help="output image (default DIR/gauges.png)")
    parser.add_argument("--gauges", help="comma-separated gauge names "
                        "(default: the first %d)" % MAX_PANELS)
    parser.add_argument("--tmin", type=float, help="start of the time axis [s]")
    parser.add_argument("--tmax", type=float, help="end of the time axis [s]")
    args = parser.parse_args(argv)
    try:
        png = plot_gauges(args.dir, args.png,
                          runio.parse_list(args.gauges) if args.gauges else None,
                          args.tmin, args.tmax)
    except runio.RunDataError as e:
        print("plot_gauges: error: %s" % e, file=sys.stderr)
        return 1
    print("wrote %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
