#!/usr/bin/python3
"""Compare a 3D run of Berkhoff, Booy & Radder's (1982) elliptic shoal with the
measured wave heights on its 8 sections.

  berkhoff.py RUN [--window T0 T1] [--data DIR] [--png FILE] [--json FILE]
  berkhoff.py --print-gauges      (the gauges of cases/paper/berkhoff.yaml, as YAML)
  berkhoff.py --selftest

Frame (src/fnpf3d/shoals.hpp, berkhoff_depth): origin at the shoal's centre, x
down-wave, y across. RUN/gauges.csv must hold the section gauges s<k>_<i>
(section_gauges() below, printed by --print-gauges): sections 1-5 across the
tank at x = 1, 3, 5, 7, 9 m, gauge i at y = -5 + 0.125 i (i = 0..80); sections
6, 7, 8 along it at y = -2, 0, +2 m, gauge i at x = 0.125 i (i = 0..88).

Wave height. The measured values (DATA/section*.dat, docs/data/berkhoff1982/
SOURCE.md) are amplitudes a = H/2 in mm, compared as H/H0 = a / 23.2 with
H0 = 0.0464 m. The model's H is the crest-to-trough height, the mean over the
whole periods of the window of max(eta) - min(eta) in each period (crest and
trough refined by a parabola through three samples, as wavemetrics does): it is
the zero-crossing height wherever a period has one crest, and it stays the
height where a strong second harmonic adds zero crossings (near the nodal lines
behind the shoal). That is the quantity the data are and the one the published
users of these files compute (FUNWAVE/NHWAVE's calcheight.m: the mean of
max - min over the last waves). The first harmonic 2|A_1| is reported too: behind
the shoal, where the waves are steep (H/h up to ~0.4), it is smaller than the
height by the harmonics' share, so it would bias the comparison low.

Per section: nRMS = sqrt(mean((model - data)^2)) / max(data), the model (H/H0)
interpolated linearly along the section to the measured points. Writes
RUN/berkhoff.png (8 panels: the model's line, its first harmonic dashed, the
measured points) and RUN/berkhoff.json unless --png/--json name other files.
Exit status: 0, or 1 on a missing or malformed run or data file.
"""

import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

import runio
import selfcheck
import wavemetrics

PERIOD = 1.0                  # s
H0 = 0.0464                   # m, the incident height (a0 = 23.2 mm)
A0_MM = 1000.0 * H0 / 2       # mm
SPACING = 0.125               # m, between a section's gauges
# section k: (along x or y, the fixed coordinate, first gauge, gauges)
SECTIONS = {1: ("y", 1.0, -5.0, 81), 2: ("y", 3.0, -5.0, 81), 3: ("y", 5.0, -5.0, 81),
            4: ("y", 7.0, -5.0, 81), 5: ("y", 9.0, -5.0, 81),
            6: ("x", -2.0, 0.0, 89), 7: ("x", 0.0, 0.0, 89), 8: ("x", 2.0, 0.0, 89)}


def default_data_dir():
    """docs/data/berkhoff1982 of this repository."""
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return os.path.join(repo, "docs", "data", "berkhoff1982")


def section_gauges():
    """All section gauges: list of (name, section, coordinate along it, x, y)."""
    out = []
    for k, (along, fixed, first, count) in SECTIONS.items():
        for i in range(count):
            s = round(first + SPACING * i, 6)
            x, y = (fixed, s) if along == "y" else (s, fixed)
            out.append(("s%d_%d" % (k, i), k, s, x, y))
    return out


def section_label(k):
    along, fixed, _, _ = SECTIONS[k]
    return "section %d, %s = %g m" % (k, "x" if along == "y" else "y", fixed)


def print_gauges():
    """The gauges as the case file lists them (one YAML flow map a line)."""
    rows = section_gauges()
    print("gauges:")
    for k in SECTIONS:
        print("  # %s, a gauge every %g m along %s" % (section_label(k), SPACING, SECTIONS[k][0]))
        for name, kk, s, x, y in rows:
            if kk == k:
                print("  - {name: %s, x: %g, y: %g}" % (name, x, y))


def read_data(data_dir):
    """Measured H/H0 per section: dict k -> (coordinate along the section, H/H0), sorted."""
    def load(name, columns):
        path = os.path.join(data_dir, name)
        if not os.path.isfile(path):
            raise runio.RunDataError("%s: measured file not found" % path)
        try:
            d = np.loadtxt(path, ndmin=2)
        except ValueError as e:
            raise runio.RunDataError("%s: cannot parse numbers (%s)" % (path, e))
        if d.shape[1] != columns or d.shape[0] < 2:
            raise runio.RunDataError("%s: expected %d columns" % (path, columns))
        return d
    data = {}
    for k in range(1, 6):
        d = load("section%d.dat" % k, 2)          # y [m], a [mm]
        data[k] = (d[:, 0], d[:, 1] / A0_MM)
    d = load("section678.dat", 4)                 # -x [m], a6, a7, a8 [mm]
    for j, k in enumerate((6, 7, 8)):
        data[k] = (-d[:, 0], d[:, j + 1] / A0_MM)
    for k, (s, r) in data.items():
        order = np.argsort(s, kind="stable")
        data[k] = (s[order], r[order])
    return data


def crest_trough_height(t, eta, period, window):
    """Mean over the whole periods of the window of max - min of eta in each period
    (extremes refined by wavemetrics' parabola through three samples)."""
    t = np.asarray(t, float)
    eta = np.asarray(eta, float)
    t0, t1 = wavemetrics.whole_period_window(window, period)
    n = int(round((t1 - t0) / period))
    heights = []
    for j in range(n):
        a, b = t0 + j * period, t0 + (j + 1) * period
        inside = np.flatnonzero((t >= a - 1e-9) & (t < b - 1e-9))
        if len(inside) < 4 or not np.all(np.isfinite(eta[inside])):
            continue
        i_max = inside[np.argmax(eta[inside])]
        i_min = inside[np.argmin(eta[inside])]
        heights.append(wavemetrics._parabola_extremum(t, eta, i_max)[1]
                       - wavemetrics._parabola_extremum(t, eta, i_min)[1])
    return float(np.mean(heights)) if heights else float("nan")


def model_sections(records, window):
    """Per section: coordinate along it, H/H0 (crest-to-trough), 2|A_1|/H0, for the
    section's gauges present in the run."""
    present = set(records.names)
    out = {}
    for name, k, s, x, y in section_gauges():
        if name not in present:
            continue
        eta = records[name]
        h = crest_trough_height(records.t, eta, PERIOD, window)
        a1 = abs(wavemetrics.first_harmonic_amplitude(records.t, eta, PERIOD, window))
        out.setdefault(k, ([], [], []))
        out[k][0].append(s)
        out[k][1].append(h / H0)
        out[k][2].append(2 * a1 / H0)
    if not out:
        raise runio.RunDataError("%s: no section gauges s<k>_<i> (berkhoff.py --print-gauges "
                                 "lists them)" % records.path)
    return {k: tuple(np.array(v) for v in val) for k, val in out.items()}


def nrms(s_model, r_model, s_data, r_data):
    """sqrt(mean((model - data)^2)) / max(data) over the measured points inside the
    model's range along the section; (nRMS, points used)."""
    inside = (s_data >= s_model[0] - 1e-9) & (s_data <= s_model[-1] + 1e-9)
    if np.count_nonzero(inside) == 0:
        return float("nan"), 0
    m = np.interp(s_data[inside], s_model, r_model)
    return (float(np.sqrt(np.mean((m - r_data[inside]) ** 2)) / np.max(r_data[inside])),
            int(np.count_nonzero(inside)))


def analyse(run_dir, window=None, data_dir=None):
    records = runio.read_gauges(run_dir)
    if window is None:
        window = wavemetrics.default_window(records.t, PERIOD)
    window = wavemetrics.whole_period_window(window, PERIOD)
    if window[0] < records.t[0] - 1e-9 or window[1] > records.t[-1] + 1e-9:
        raise runio.RunDataError("window [%.3f, %.3f] s lies outside the record [%.3f, %.3f] s"
                                 % (window[0], window[1], records.t[0], records.t[-1]))
    model = model_sections(records, window)
    data = read_data(data_dir or default_data_dir())
    result = {"run": os.path.abspath(run_dir), "period": PERIOD, "H0": H0,
              "window": [float(w) for w in window],
              "height": "crest-to-trough, mean of max - min per period", "sections": {}}
    for k in SECTIONS:
        if k not in model:
            continue
        s, r, r1 = model[k]
        sd, rd = data[k]
        e, n = nrms(s, r, sd, rd)
        e1, _ = nrms(s, r1, sd, rd)
        result["sections"][str(k)] = {
            "label": section_label(k), "along": SECTIONS[k][0], "points": n, "nrms": e,
            "nrms_first_harmonic": e1, "data_max": float(np.max(rd)),
            "model_max": float(np.max(r)), "coordinate": s.tolist(), "H_over_H0": r.tolist(),
            "first_harmonic_over_H0": r1.tolist(), "data_coordinate": sd.tolist(),
            "data_H_over_H0": rd.tolist()}
    values = [v["nrms"] for v in result["sections"].values()]
    result["mean_nrms"] = float(np.mean(values)) if values else float("nan")
    return result


def print_table(result):
    print("Berkhoff elliptic shoal (T = 1 s, H0 = %.4f m), window [%.3f, %.3f] s"
          % (H0, result["window"][0], result["window"][1]))
    print("| section | points | nRMS (H) | nRMS (first harmonic) | max H/H0 model | max H/H0 data |")
    print("|---|---|---|---|---|---|")
    for k, v in result["sections"].items():
        print("| %s | %d | %.3f | %.3f | %.2f | %.2f |" % (v["label"], v["points"], v["nrms"],
                                                       v["nrms_first_harmonic"], v["model_max"],
                                                       v["data_max"]))
    print("mean nRMS (H) over the sections: %.3f" % result["mean_nrms"])


def plot(result, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 2, figsize=(11, 11))
    for k, ax in zip(SECTIONS, axes.T.ravel()):
        v = result["sections"].get(str(k))
        ax.set_title(section_label(k), fontsize=10)
        ax.grid(alpha=0.3)
        ax.set_ylabel("H / H0")
        ax.set_xlabel("%s [m]" % SECTIONS[k][0])
        if v is None:
            ax.text(0.5, 0.5, "no gauges", transform=ax.transAxes, ha="center")
            continue
        ax.plot(v["coordinate"], v["H_over_H0"], "-", color="C0", lw=1.4, label="model H")
        ax.plot(v["coordinate"], v["first_harmonic_over_H0"], "--", color="C1", lw=1.0,
                label="model 2|A1|")
        ax.plot(v["data_coordinate"], v["data_H_over_H0"], "o", ms=3.5, color="k",
                label="measured")
        ax.text(0.02, 0.92, "nRMS %.3f" % v["nrms"], transform=ax.transAxes, fontsize=9)
        ax.set_ylim(bottom=0)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper right", ncol=3, fontsize="small")
    fig.suptitle("Berkhoff elliptic shoal, t = %.0f-%.0f s" % tuple(result["window"]), x=0.3)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------
# Self-test

CHECKS = selfcheck.Checks(60)
_check = CHECKS.true


def _ratio(k, s):
    """The synthetic H/H0 along section k: piecewise linear, kinks on gauges."""
    centre = 0.5 if SECTIONS[k][0] == "y" else 5.0
    return 0.6 + 0.2 * k / 8 + 1.4 * np.maximum(0.0, 1.0 - np.abs(np.asarray(s) - centre) / 2.0)


def selftest():
    """Synthetic gauges eta = a1 cos(psi) + a2 cos(2 psi), a2 = 0.15 a1 (crest and trough at
    psi = 0, pi: H = 2 a1 exactly) with a1 = H0/2 _ratio(k, s), the phase psi varying
    with x so that the samples meet the crests at every offset."""
    import subprocess
    omega, k_wave = 2 * math.pi / PERIOD, 4.2
    t = np.arange(0.0, 30.0 + 1e-9, 0.025)
    ramp = np.clip(t / 5.0, 0.0, 1.0)
    columns = {}
    for name, k, s, x, y in section_gauges():
        a1 = H0 / 2 * float(_ratio(k, s))
        psi = omega * t - k_wave * x - 0.3 * y
        columns[name] = ramp * (a1 * np.cos(psi) + 0.15 * a1 * np.cos(2 * psi) + 0.002)
    with tempfile.TemporaryDirectory() as work:
        run = os.path.join(work, "run")
        selfcheck.write_csv(os.path.join(run, "gauges.csv"), t, columns)
        names = list(columns)
        _check("672 section gauges, 8 sections", len(names) == 672
               and len({n.split("_")[0] for n in names}) == 8)
        res = analyse(run, (20.0, 28.0))
        worst_h, worst_a1 = 0.0, 0.0
        for key, v in res["sections"].items():
            truth = _ratio(int(key), v["coordinate"])
            worst_h = max(worst_h, float(np.max(np.abs(np.array(v["H_over_H0"]) - truth) / truth)))
            worst_a1 = max(worst_a1, float(np.max(np.abs(np.array(v["first_harmonic_over_H0"]) - truth))))
        _check("crest-to-trough H/H0 within 1e-4 (relative)", worst_h < 1e-4, "max %.2e" % worst_h)
        _check("first harmonic 2|A1|/H0 within 1e-9", worst_a1 < 1e-9, "max %.2e" % worst_a1)
        data = read_data(default_data_dir())
        _check("data: 28, 28, 28, 27, 28 points on sections 1-5, 23 on 6-8",
               [len(data[k][0]) for k in SECTIONS] == [28, 28, 28, 27, 28, 23, 23, 23])
        _check("data: section 3's peak 50.81 mm = 2.19 H0 at y = -0.25",
               abs(np.max(data[3][1]) - 50.81 / 23.2) < 1e-12 and data[3][0][np.argmax(data[3][1])] == -0.25)
        _check("data: sections 3 and 7 meet at (5, 0), both 46.86 mm",
               data[3][1][data[3][0] == 0.0][0] == data[7][1][data[7][0] == 5.0][0])
        worst = 0.0
        for k in SECTIONS:
            sd, rd = data[k]
            inside = (sd >= SECTIONS[k][2]) & (sd <= SECTIONS[k][2] + SPACING * (SECTIONS[k][3] - 1))
            expected = math.sqrt(float(np.mean((_ratio(k, sd[inside]) - rd[inside]) ** 2))) / np.max(rd[inside])
            worst = max(worst, abs(res["sections"][str(k)]["nrms"] - expected))
        _check("nRMS per section as computed from the known ratio (1e-4)", worst < 1e-4, "max diff %.2e" % worst)
        png, js = os.path.join(work, "b.png"), os.path.join(work, "b.json")
        tool = os.path.abspath(__file__)
        proc = subprocess.run([sys.executable, tool, run, "--window", "20", "28", "--png", png, "--json", js],
                              capture_output=True, text=True)
        _check("command line exits 0, writes the figure and JSON",
               proc.returncode == 0 and os.path.getsize(png) > 10000 and os.path.isfile(js),
               proc.stderr.strip()[-200:])
        _check("the table has a row per section", proc.stdout.count("\n| section ") == 9)  # the header and 8 rows
        proc = subprocess.run([sys.executable, tool, "--print-gauges"], capture_output=True, text=True)
        _check("--print-gauges lists the 672 gauges", proc.stdout.count("{name: s") == 672)
        proc = subprocess.run([sys.executable, tool, os.path.join(work, "none")], capture_output=True, text=True)
        _check("a missing run exits 1", proc.returncode == 1 and "berkhoff: error" in proc.stderr,
               proc.stderr.strip())
        # one section only: the others are left out, not an error
        part = os.path.join(work, "part")
        selfcheck.write_csv(os.path.join(part, "gauges.csv"), t, {n: columns[n] for n in names if n.startswith("s7_")})
        res7 = analyse(part, (20.0, 28.0))
        _check("a run with section 7 only compares section 7", list(res7["sections"]) == ["7"])
    return CHECKS.summary("berkhoff.py")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", nargs="?", help="run directory with gauges.csv")
    parser.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"),
                        help="analysis window [s], shortened to whole periods "
                        "(default: the last %d periods)" % wavemetrics.DEFAULT_WINDOW_PERIODS)
    parser.add_argument("--data", help="folder of section*.dat (default: docs/data/berkhoff1982)")
    parser.add_argument("--png", help="figure (default RUN/berkhoff.png)")
    parser.add_argument("--json", help="results (default RUN/berkhoff.json)")
    parser.add_argument("--print-gauges", action="store_true", help="the case file's gauges, as YAML")
    parser.add_argument("--selftest", action="store_true", help="check the tool on synthetic gauges")
    args = parser.parse_args(argv)
    if args.selftest:
        return selftest()
    if args.print_gauges:
        print_gauges()
        return 0
    if not args.run:
        parser.error("give RUN (or --print-gauges, --selftest)")
    try:
        result = analyse(args.run, tuple(args.window) if args.window else None, args.data)
        print_table(result)
        png = args.png or os.path.join(args.run, "berkhoff.png")
        js = args.json or os.path.join(args.run, "berkhoff.json")
        plot(result, png)
        with open(js, "w") as f:
            json.dump(result, f, indent=1)
        print("wrote %s, %s" % (png, js))
    except (runio.RunDataError, ValueError, OSError) as e:
        print("berkhoff: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
