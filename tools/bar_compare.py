#!/usr/bin/python3
"""Compare a hywave submerged-bar run with the measured gauges 4-11.

  bar_compare.py DIR [--data DATA] [--png FILE] [--json FILE] [--label NAME]
                 [--other DIR2 --other-label NAME2] [--search-periods N]

The run's gauges.csv must have columns g4..g11 (x as in the data README).
Measured data (Beji & Battjes 1993 / Luth et al. 1994, case A, T = 2.02 s):
DATA/gauge-K.txt, columns t [s] and eta [cm]; default DATA is the repository's
../shared/data/luth1994_bar when it exists, else /work/shared/data/luth1994_bar.

The measured time origin is arbitrary, so ONE time shift s (simulated time =
measured time + s) is fitted on gauge 4, before the bar: the s minimising the
RMS difference between the measured samples and the simulated record
interpolated at t + s, on a 1 ms grid over one period (the RMS is periodic in
s for a steady wave train), with the shifted measured window placed as late as
the run allows so the wave train has settled. That shift is then used for all
gauges, so the phase changes along the bar are tested too. Per gauge:
    nRMS = RMS(sim - meas over the digitised samples) / (max - min of meas).
Each gauge is also scored with its own best shift ("nrms_own_shift"), which separates
its phase error from its shape. Writes a table to stdout, DIR/bar_compare.json and
DIR/bar_compare.png
(8 panels: measured dots, simulated line, the --other run dashed).
"""

import argparse
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")           # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import runio

PERIOD = 2.02                   # s, case A of the data README
GAUGE_X = {4: 10.5, 5: 12.5, 6: 13.5, 7: 14.5, 8: 15.7, 9: 17.3, 10: 19.0,
           11: 21.0}            # m from the paddle (data README table)
FALLBACK_DATA = "/work/shared/data/luth1994_bar"


def default_data_dir():
    """../shared/data/luth1994_bar next to this repository, else /work/..."""
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    beside = os.path.normpath(os.path.join(repo, "..", "shared", "data",
                                           "luth1994_bar"))
    return beside if os.path.isdir(beside) else FALLBACK_DATA


def read_measured(data_dir):
    """Measured records: dict K -> (t [s], eta [m]), sorted by time.

    The digitised files list their record twice (and the copies may differ by
    a final point), so samples are sorted and repeated times dropped.
    """
    measured = {}
    for k in GAUGE_X:
        path = os.path.join(data_dir, "gauge-%d.txt" % k)
        if not os.path.isfile(path):
            raise runio.RunDataError("%s: measured file not found" % path)
        data = np.loadtxt(path, ndmin=2)
        if data.shape[0] < 3 or data.shape[1] != 2:
            raise runio.RunDataError("%s: expected two columns, t and eta"
                                     % path)
        t, first = np.unique(data[:, 0], return_index=True)
        measured[k] = (t, data[first, 1] / 100.0)      # cm -> m
    return measured


def fit_time_shift(t_sim, eta_sim, t_meas, eta_meas, period=PERIOD,
                   search_periods=1.0, step=1e-3):
    """Shift s (sim time = measured time + s) minimising the RMS difference.

    Candidates: s on a ``step`` grid in [s_last - search_periods T, s_last],
    s_last putting the end of the measured window at the end of the run; the
    shifted window always lies inside the simulated record.
    Returns (s, rms at s).
    """
    s_last = t_sim[-1] - t_meas[-1]
    s_first = max(s_last - search_periods * period, t_sim[0] - t_meas[0])
    if s_first > s_last:
        raise runio.RunDataError(
            "the run (%.2f to %.2f s) is shorter than the measured window "
            "(%.2f s)" % (t_sim[0], t_sim[-1], t_meas[-1] - t_meas[0]))
    shifts = np.arange(s_last, s_first - 0.5 * step, -step)
    sim = np.interp(t_meas[None, :] + shifts[:, None], t_sim, eta_sim)
    rms = np.sqrt(np.mean((sim - eta_meas[None, :]) ** 2, axis=1))
    best = int(np.nanargmin(rms))
    return float(shifts[best]), float(rms[best])


def compare_run(run_dir, measured, search_periods=1.0):
    """Fit the shift on gauge 4 and compute nRMS at every gauge of a run."""
    sim = runio.read_gauges(run_dir)
    missing = ["g%d" % k for k in GAUGE_X if "g%d" % k not in sim]
    if missing:
        raise runio.RunDataError("%s: missing gauge column(s) %s (need g4..g11)"
                                 % (sim.path, ", ".join(missing)))
    t4, eta4 = measured[4]
    shift, _ = fit_time_shift(sim.t, sim["g4"], t4, eta4, PERIOD,
                              search_periods)
    gauges = []
    for k, x in GAUGE_X.items():
        t_meas, eta_meas = measured[k]
        eta_sim = np.interp(t_meas + shift, sim.t, sim["g%d" % k])
        height = float(np.max(eta_meas) - np.min(eta_meas))
        rms = float(np.sqrt(np.mean((eta_sim - eta_meas) ** 2)))
        # the same gauge with its own best shift: how much of the error is phase (a
        # record whose time origin differs from the others' scores its shape alone)
        own, rms_own = fit_time_shift(sim.t, sim["g%d" % k], t_meas, eta_meas, PERIOD,
                                      search_periods)
        gauges.append({"gauge": k, "name": "g%d" % k, "x": x,
                       "rms": rms, "height_measured": height,
                       "nrms": rms / height, "own_shift": own,
                       "nrms_own_shift": rms_own / height})
    return {"run": os.path.abspath(run_dir), "shift": shift,
            "mean_nrms": float(np.mean([g["nrms"] for g in gauges])),
            "gauges": gauges, "sim": sim}


def plot_comparison(measured, runs, png):
    """8 panels: measured dots, each run's record mapped to measured time."""
    fig, axes = plt.subplots(4, 2, sharex=True, figsize=(11, 10))
    styles = [dict(ls="-", color="C0", lw=1.3), dict(ls="--", color="C3",
                                                      lw=1.2)]
    for ax, k in zip(axes.T.ravel(), GAUGE_X):     # gauges down the columns
        t_meas, eta_meas = measured[k]
        lo, hi = t_meas[0], t_meas[-1]
        for result, style in zip(runs, styles):
            sim = result["sim"]
            ts = sim.t - result["shift"]
            keep = (ts >= lo) & (ts <= hi)
            ax.plot(ts[keep], sim["g%d" % k][keep], label=result["label"],
                    **style)
        ax.plot(t_meas, eta_meas, "o", ms=3.5, color="k", label="measured")
        ax.set_title("gauge %d, x = %.1f m" % (k, GAUGE_X[k]), fontsize=10)
        ax.set_ylabel(r"$\eta$ [m]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t (measured time base) [s]")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper right", ncol=len(labels),
               fontsize="small")
    fig.suptitle("Submerged bar (T = %.2f s): simulated vs measured" % PERIOD,
                 x=0.3)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(png, dpi=120)
    plt.close(fig)


def _public(result):
    """The JSON-serialisable part of a compare_run result."""
    return {key: value for key, value in result.items() if key != "sim"}


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Compare a hywave bar run (gauges g4..g11) with the "
        "measured Luth et al. (1994) records: one time shift fitted on gauge "
        "4, normalised RMS error per gauge, table, JSON and figure.")
    parser.add_argument("dir", help="run directory with gauges.csv")
    parser.add_argument("--data", default=default_data_dir(),
                        help="measured data folder (default %(default)s)")
    parser.add_argument("--png", help="figure (default DIR/bar_compare.png)")
    parser.add_argument("--json", help="results (default DIR/bar_compare.json)")
    parser.add_argument("--label", default="simulation",
                        help="legend name of the run")
    parser.add_argument("--other", help="second run directory to overlay")
    parser.add_argument("--other-label", default="other",
                        help="legend name of the second run")
    parser.add_argument("--search-periods", type=float, default=1.0,
                        help="periods of shift searched back from the end "
                        "of the run (default 1)")
    args = parser.parse_args(argv)
    try:
        measured = read_measured(args.data)
        runs = [compare_run(args.dir, measured, args.search_periods)]
        runs[0]["label"] = args.label
        if args.other:
            runs.append(compare_run(args.other, measured, args.search_periods))
            runs[1]["label"] = args.other_label
    except runio.RunDataError as e:
        print("bar_compare: error: %s" % e, file=sys.stderr)
        return 1

    header = "%-6s %7s" % ("gauge", "x [m]")
    header += "".join(" %14s" % ("nRMS %s" % r["label"])[:14] for r in runs)
    print(header)
    for i, k in enumerate(GAUGE_X):
        print("%-6d %7.1f" % (k, GAUGE_X[k])
              + "".join(" %13.2f%%" % (100 * r["gauges"][i]["nrms"])
                        for r in runs))
    print("%-14s" % "mean" + "".join(" %13.2f%%" % (100 * r["mean_nrms"])
                                     for r in runs))
    print("each gauge with its own best shift (nRMS):")
    for i, k in enumerate(GAUGE_X):
        print("%-6d %7.1f" % (k, GAUGE_X[k])
              + "".join(" %13.2f%%" % (100 * r["gauges"][i]["nrms_own_shift"])
                        for r in runs))
    print("time shift (sim = measured + s): "
          + ", ".join("%s %.3f s" % (r["label"], r["shift"]) for r in runs))

    json_path = args.json or os.path.join(args.dir, "bar_compare.json")
    report = dict(_public(runs[0]), data=os.path.abspath(args.data),
                  period=PERIOD)
    if len(runs) > 1:
        report["other"] = _public(runs[1])
    with open(json_path, "w") as f:
        json.dump(report, f, indent=2)
    png = args.png or os.path.join(args.dir, "bar_compare.png")
    plot_comparison(measured, runs, png)
    print("wrote %s and %s" % (json_path, png))
    return 0


if __name__ == "__main__":
    sys.exit(main())
