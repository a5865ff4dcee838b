#!/usr/bin/python3
"""Compare a 3D run of Whalin's (1971) semicircular shoal with the measured harmonics.

  whalin.py RUN --period T [--window T0 T1] [--data DIR] [--png FILE] [--json FILE]
  whalin.py --selftest

RUN/gauges.csv must hold gauges along the tank's centreline (y = 3.048 m) named
c_<x>, x their position in m (c_5.0, c_12.3, ...; cases/paper/whalin_T*.yaml).
At each gauge the amplitudes of the first three harmonics of the period T are
fitted by least squares over an integer number of periods of the window
(wavemetrics.harmonic_amplitudes; default window: the last 5 periods), then
interpolated linearly in x to the measured points of DATA/T<T>_<n>.csv (Whalin's
measurements as digitised from Ricchiuto & Filippini 2014, docs/data/whalin1971/
SOURCE.md; the file's case number equals the period in seconds; T = 1 s has no
third harmonic). Per harmonic it prints the RMS difference over the measured
points inside the gauges' x range, that RMS over the measured peak, and the peak
amplitude and its position, model (over the gauges within the data's x range)
against data. Writes RUN/whalin.png (one panel per harmonic: the model's line,
the measured points) and RUN/whalin.json unless --png/--json name other files.
Exit status: 0, or 1 on a missing or malformed run or data file.
"""

import argparse
import json
import math
import os
import re
import sys
import tempfile

import numpy as np

import runio
import selfcheck
import wavemetrics

HARMONICS = 3
RAMP_CENTRELINE = (7.622, 15.242)          # m, the 1:25 ramp on the centreline
INCIDENT_AMPLITUDE = {1: 0.0195, 2: 0.0075, 3: 0.0068}   # m, Whalin's cases (A)
GAUGE_NAME = re.compile(r"^c_([-+]?\d+(?:\.\d*)?)$")


def default_data_dir():
    """docs/data/whalin1971 of this repository."""
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return os.path.join(repo, "docs", "data", "whalin1971")


def case_number(period):
    """Whalin's case for the period T (1, 2, 3 s): the data files' number."""
    case = int(round(period))
    if case not in INCIDENT_AMPLITUDE or abs(period - case) > 1e-9:
        raise runio.RunDataError("--period %g: Whalin's cases have T = 1, 2 or 3 s" % period)
    return case


def read_data(data_dir, period):
    """Measured amplitudes: dict harmonic -> (x [m], amplitude [m]) sorted by x, for the
    harmonics whose file exists (T = 1 s: 1 and 2)."""
    case = case_number(period)
    data = {}
    for m in range(1, HARMONICS + 1):
        path = os.path.join(data_dir, "T%d_%d.csv" % (case, m))
        if not os.path.isfile(path):
            continue
        try:
            d = np.loadtxt(path, delimiter=",", ndmin=2)
        except ValueError as e:
            raise runio.RunDataError("%s: cannot parse numbers (%s)" % (path, e))
        if d.shape[1] != 2 or d.shape[0] < 2:
            raise runio.RunDataError("%s: expected two columns, x and amplitude" % path)
        order = np.argsort(d[:, 0], kind="stable")
        data[m] = (d[order, 0], d[order, 1])
    if 1 not in data:
        raise runio.RunDataError("%s: no T%d_1.csv (the measured first harmonic)"
                                 % (data_dir, case))
    return data


def centreline_gauges(records):
    """The c_<x> gauges of a run: (x array sorted, names in that order)."""
    found = []
    for name in records.names:
        match = GAUGE_NAME.match(name)
        if match:
            found.append((float(match.group(1)), name))
    if len(found) < 2:
        raise runio.RunDataError("%s: fewer than two centreline gauges named c_<x> "
                                 "(columns: %s)" % (records.path, ", ".join(records.names)))
    found.sort()
    xs = np.array([x for x, _ in found])
    if np.any(np.diff(xs) <= 0):
        raise runio.RunDataError("%s: two c_<x> gauges at the same x" % records.path)
    return xs, [n for _, n in found]


def model_harmonics(records, names, period, window, harmonics=HARMONICS):
    """|A_m| of harmonics 1..harmonics at each gauge: array (gauges, harmonics)."""
    return np.array([[abs(a) for a in wavemetrics.harmonic_amplitudes(
        records.t, records[n], period, window, harmonics)] for n in names])


def compare_harmonic(x_model, amp_model, x_data, amp_data):
    """One harmonic: the model interpolated to the measured x (those inside the gauges'
    range), the RMS difference, and both peaks."""
    inside = (x_data >= x_model[0]) & (x_data <= x_model[-1])
    if not np.any(inside):
        raise runio.RunDataError("no measured point lies within the gauges' x range "
                                 "[%.3f, %.3f] m" % (x_model[0], x_model[-1]))
    xd, ad = x_data[inside], amp_data[inside]
    am = np.interp(xd, x_model, amp_model)
    rms = float(np.sqrt(np.mean((am - ad) ** 2)))
    i_data = int(np.argmax(ad))
    span = (x_model >= xd[0]) & (x_model <= xd[-1])   # the model's peak where data exist
    if not np.any(span):
        span = np.ones_like(x_model, bool)
    i_model = int(np.flatnonzero(span)[np.argmax(amp_model[span])])
    return {"points": int(len(xd)), "points_outside": int(np.count_nonzero(~inside)),
            "rms": rms, "rms_over_peak": rms / float(ad[i_data]),
            "model_peak": float(amp_model[i_model]), "model_peak_x": float(x_model[i_model]),
            "data_peak": float(ad[i_data]), "data_peak_x": float(xd[i_data]),
            "x_data": xd.tolist(), "data": ad.tolist(), "model_at_data": am.tolist()}


def analyse(run_dir, period, window=None, data_dir=None):
    """The whole comparison of a run: a dict (see main for the fields)."""
    records = runio.read_gauges(run_dir)
    xs, names = centreline_gauges(records)
    if window is None:
        window = wavemetrics.default_window(records.t, period)
    window = wavemetrics.whole_period_window(window, period)
    if window[0] < records.t[0] - 1e-9 or window[1] > records.t[-1] + 1e-9:
        raise runio.RunDataError("window [%.3f, %.3f] s lies outside the record [%.3f, %.3f] s"
                                 % (window[0], window[1], records.t[0], records.t[-1]))
    amps = model_harmonics(records, names, period, window)
    data = read_data(data_dir or default_data_dir(), period)
    result = {"run": os.path.abspath(run_dir), "period": float(period),
              "case": case_number(period), "window": [float(w) for w in window],
              "periods": int(round((window[1] - window[0]) / period)),
              "gauges": names, "x": xs.tolist(),
              "amplitudes": {str(m): amps[:, m - 1].tolist() for m in range(1, HARMONICS + 1)},
              "harmonics": {}}
    for m in range(1, HARMONICS + 1):
        if m in data:
            result["harmonics"][str(m)] = compare_harmonic(xs, amps[:, m - 1], *data[m])
    # the incident wave: the first harmonic up-wave of the ramp's toe, against Whalin's A
    before = xs < RAMP_CENTRELINE[0]
    result["incident_nominal"] = INCIDENT_AMPLITUDE[case_number(period)]
    result["incident_model_mean"] = float(np.mean(amps[before, 0])) if np.any(before) else None
    return result


def print_table(result):
    print("Whalin case %d (T = %g s), window [%.3f, %.3f] s (%d periods), %d gauges x = %.2f..%.2f m"
          % (result["case"], result["period"], result["window"][0], result["window"][1],
             result["periods"], len(result["x"]), result["x"][0], result["x"][-1]))
    if result["incident_model_mean"] is not None:
        print("incident first harmonic (mean of the gauges before x = %.3f m): %.5f m; A = %.4f m"
              % (RAMP_CENTRELINE[0], result["incident_model_mean"], result["incident_nominal"]))
    print("| harmonic | points | RMS [m] | RMS / data peak | model peak [m] | at x [m] "
          "| data peak [m] | at x [m] |")
    print("|---|---|---|---|---|---|---|---|")
    for m in range(1, HARMONICS + 1):
        h = result["harmonics"].get(str(m))
        if h is None:
            amp = np.array(result["amplitudes"][str(m)])
            i = int(np.argmax(amp))
            print("| %d | no data | | | %.5f | %.2f | | |" % (m, amp[i], result["x"][i]))
            continue
        print("| %d | %d | %.5f | %.3f | %.5f | %.2f | %.5f | %.2f |"
              % (m, h["points"], h["rms"], h["rms_over_peak"], h["model_peak"],
                 h["model_peak_x"], h["data_peak"], h["data_peak_x"]))


def plot(result, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(HARMONICS, 1, sharex=True, figsize=(8, 8.5))
    x = np.array(result["x"])
    for m, ax in zip(range(1, HARMONICS + 1), axes):
        ax.axvspan(*RAMP_CENTRELINE, color="0.92", zorder=0)
        ax.plot(x, result["amplitudes"][str(m)], "-", color="C0", lw=1.4, label="model")
        h = result["harmonics"].get(str(m))
        if h is not None:
            ax.plot(h["x_data"], h["data"], "o", ms=4, color="k",
                    label="Whalin (1971), digitised")
            ax.set_title("harmonic %d: RMS %.2g m (%.0f %% of the measured peak)"
                         % (m, h["rms"], 100 * h["rms_over_peak"]), fontsize=10)
        else:
            ax.set_title("harmonic %d: not measured" % m, fontsize=10)
        ax.set_ylabel("amplitude [m]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small", loc="upper left")
    axes[-1].set_xlabel("x along the centreline [m] (grey: the 1:25 ramp)")
    fig.suptitle("Whalin semicircular shoal, T = %g s, t = %.1f-%.1f s"
                 % (result["period"], result["window"][0], result["window"][1]))
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------
# Self-test

CHECKS = selfcheck.Checks(58)
_check = CHECKS.true


def _tent(x, base, top, centre, half_width):
    """Piecewise linear in x (kinks at centre and centre +- half_width)."""
    return base + (top - base) * np.maximum(0.0, 1.0 - np.abs(x - centre) / half_width)


def _write_run(run_dir, t, columns):
    selfcheck.write_csv(os.path.join(run_dir, "gauges.csv"), t, columns)


def selftest():
    """Synthetic centreline gauges with known harmonic amplitudes, piecewise linear in x
    with their kinks on gauges, so that the interpolation to the data is exact too."""
    import subprocess
    period, omega = 2.0, math.pi
    xs = np.round(np.arange(5.0, 23.0 + 1e-9, 0.1), 1)
    known = {1: _tent(xs, 0.0070, 0.0120, 20.0, 8.0),
             2: _tent(xs, 0.0005, 0.0060, 18.0, 5.0),
             3: _tent(xs, 0.0001, 0.0020, 19.0, 3.0)}
    t = np.arange(0.0, 30.0 + 1e-9, 0.04)
    ramp = np.clip(t / 6.0, 0.0, 1.0)             # 1 over the window
    columns = {}
    for i, x in enumerate(xs):
        eta = 0.0004 * np.ones_like(t)             # a set-down-like mean
        for m in (1, 2, 3):
            eta += known[m][i] * np.cos(m * (omega * t - 1.6 * x) + 0.3 * m)
        columns["c_%.1f" % x] = ramp * eta
    columns["s1_0"] = np.zeros_like(t)             # another gauge: ignored
    with tempfile.TemporaryDirectory() as work:
        run = os.path.join(work, "run")
        _write_run(run, t, columns)
        window = (20.3, 30.0)                       # not whole periods: trimmed to 4
        res = analyse(run, period, window)
        _check("window trimmed to whole periods", res["window"] == [20.3, 28.3] and res["periods"] == 4,
               str(res["window"]))
        _check("181 centreline gauges, sorted", len(res["x"]) == 181 and res["x"][0] == 5.0)
        for m in (1, 2, 3):
            err = float(np.max(np.abs(np.array(res["amplitudes"][str(m)]) - known[m])))
            _check("harmonic %d recovered within 1e-6 m" % m, err < 1e-6, "max error %.2e m" % err)
        data = read_data(default_data_dir(), period)
        for m in (1, 2, 3):
            xd, ad = data[m]
            inside = (xd >= 5.0) & (xd <= 23.0)
            # the known amplitude at the measured x, from the tent itself (not interpolated)
            truth = _tent(xd[inside], *{1: (0.0070, 0.0120, 20.0, 8.0), 2: (0.0005, 0.0060, 18.0, 5.0),
                                        3: (0.0001, 0.0020, 19.0, 3.0)}[m])
            rms = math.sqrt(float(np.mean((truth - ad[inside]) ** 2)))
            h = res["harmonics"][str(m)]
            _check("harmonic %d: RMS against the data within 1e-6 m" % m, abs(h["rms"] - rms) < 1e-6,
                   "%.6f vs %.6f m" % (h["rms"], rms))
            _check("harmonic %d: data peak = the file's maximum" % m,
                   h["data_peak"] == float(np.max(ad[inside])), "%.5f m" % h["data_peak"])
        h1 = res["harmonics"]["1"]
        _check("model peak of harmonic 1: 0.012 m at x = 20.0", abs(h1["model_peak"] - 0.012) < 1e-6
               and h1["model_peak_x"] == 20.0, "%.6f m at %.2f" % (h1["model_peak"], h1["model_peak_x"]))
        # the command line
        png, js = os.path.join(work, "w.png"), os.path.join(work, "w.json")
        tool = os.path.abspath(__file__)
        proc = subprocess.run([sys.executable, tool, run, "--period", "2", "--window", "20.3", "30",
                               "--png", png, "--json", js], capture_output=True, text=True)
        _check("command line exits 0, writes the figure and JSON",
               proc.returncode == 0 and os.path.getsize(png) > 10000 and os.path.isfile(js),
               proc.stderr.strip()[-200:])
        if os.path.isfile(js):
            with open(js) as f:
                saved = json.load(f)
            _check("JSON holds the table's numbers",
                   abs(saved["harmonics"]["2"]["rms"] - res["harmonics"]["2"]["rms"]) < 1e-15)
        _check("the table has a row per harmonic", proc.stdout.count("\n| ") == 4, "")
        # T = 1 s: no third harmonic in the data; a period without data; a missing run
        res1 = analyse(run, 1.0, (20.0, 28.0))
        _check("T = 1 s: harmonics 1 and 2 compared, 3 reported only",
               sorted(res1["harmonics"]) == ["1", "2"] and len(res1["amplitudes"]["3"]) == 181)
        for args, label in (([run, "--period", "1.5"], "a period without data exits 1"),
                            ([os.path.join(work, "none"), "--period", "2"], "a missing run exits 1")):
            proc = subprocess.run([sys.executable, tool] + args, capture_output=True, text=True)
            _check(label, proc.returncode == 1 and "whalin: error" in proc.stderr, proc.stderr.strip())
        empty = os.path.join(work, "no_centreline")
        _write_run(empty, t, {"g1": np.zeros_like(t)})
        proc = subprocess.run([sys.executable, tool, empty, "--period", "2"], capture_output=True, text=True)
        _check("a run without c_<x> gauges exits 1", proc.returncode == 1, proc.stderr.strip())
    return CHECKS.summary("whalin.py")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", nargs="?", help="run directory with gauges.csv")
    parser.add_argument("--period", type=float, help="wave period T [s]: 1, 2 or 3")
    parser.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"),
                        help="analysis window [s], shortened to whole periods "
                        "(default: the last %d periods)" % wavemetrics.DEFAULT_WINDOW_PERIODS)
    parser.add_argument("--data", help="folder of T<T>_<n>.csv (default: docs/data/whalin1971)")
    parser.add_argument("--png", help="figure (default RUN/whalin.png)")
    parser.add_argument("--json", help="results (default RUN/whalin.json)")
    parser.add_argument("--selftest", action="store_true", help="check the tool on synthetic gauges")
    args = parser.parse_args(argv)
    if args.selftest:
        return selftest()
    if not args.run or args.period is None:
        parser.error("give RUN and --period T (or --selftest)")
    try:
        result = analyse(args.run, args.period, tuple(args.window) if args.window else None, args.data)
        print_table(result)
        png = args.png or os.path.join(args.run, "whalin.png")
        js = args.json or os.path.join(args.run, "whalin.json")
        plot(result, png)
        with open(js, "w") as f:
            json.dump(result, f, indent=1)
        print("wrote %s, %s" % (png, js))
    except (runio.RunDataError, ValueError, OSError) as e:
        print("whalin: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
