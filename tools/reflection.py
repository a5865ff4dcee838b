#!/usr/bin/python3
"""Incident and reflected waves from three (or more) gauges along a flume: the
least-squares method of Mansard & Funke (1980).

Reference: E. P. D. Mansard and E. R. Funke, "The measurement of incident and reflected
spectra using a least squares method", Proc. 17th Int. Conf. Coastal Engineering (ICCE),
Sydney, 1980, pp. 154-172.

Method. The gauge records are cut to the window [t0, t1] (shortened to a whole number of
periods of --period when given: a regular wave and its harmonics then fall on FFT bins,
without leakage; otherwise the whole window is used and a note says so). For every
Fourier component of frequency f in the band, k(f) solves the linear dispersion relation
omega^2 = g k tanh(k h) (Newton), and the gauges' complex amplitudes B_p at x_p are fitted
by least squares to an incident and a reflected wave,
    B_p = Z_I exp(-i k x_p) + Z_R exp(+i k x_p) + noise_p        (p = 1..N, N >= 2)
(eta ~ Re(B exp(i omega t)): the incident wave travels towards +x). For three gauges this
is Mansard & Funke's system; its normal equations have the determinant 2 D with
    D = 2 [sin^2(k x12) + sin^2(k x13) + sin^2(k x13 - k x12)],
which vanishes when all the spacings are multiples of half a wavelength: such a component
is singular. Each component's condition number is reported and those above
--max-condition (10) are left out, with a warning. Over the band,
    K_r = H_r / H_i = sqrt(sum |Z_R|^2 / sum |Z_I|^2),
with H_m0 = 4 sqrt(m0), m0 = sum |Z|^2 / 2, of the incident and the reflected spectra; for
a regular wave the heights at the peak bin, H = 2 |Z(f_p)|, and their ratio are given too.

Mansard & Funke's advice for the gauge triplet at the wavelength L of the peak:
x12 = L/10, L/6 < x13 < L/3, x13 not near L/5 nor 3L/10 (x12 the shorter spacing, x13 the
triplet's length). A warning names each criterion that is not met.

The band defaults to 0.5 f_p <= f < 2 f_p, f_p the peak of the gauges' mean spectrum (the
upper edge left out: the bound second harmonic of a regular wave sits there, and it is not
a free wave); --band/--fmin/--fmax set it (both ends included).

Gauge positions: --x, else the case YAML's gauges (--case), else RUN/summary.json.
The depth: --depth, else the case's water_depth, else summary.json's waves.depth.

usage: reflection.py RUN|gauges.csv --gauges G1,G2,G3 --depth D [--x X1 X2 X3] [--case YAML]
                     [--t0 T0] [--t1 T1] (or --window T0 T1) [--period T]
                     [--fmin F] [--fmax F] (or --band FMIN FMAX) [--max-condition 10]
                     [--json FILE] [--plot PNG]
       reflection.py --selftest
  e.g. reflection.py runs/cwr --gauges a,b,c --depth 0.4 --window 8.6 12 --period 1.2 \\
           --band 0.7 1.0 --json runs/cwr/reflection.json --plot runs/cwr/reflection.png
A gauge may be given by its name or by its column number (1 = the first after t).
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402
import selfcheck  # noqa: E402
import wavemetrics  # noqa: E402


def wavenumber(f, depth, gravity=wavemetrics.GRAVITY):
    """k of the linear dispersion relation omega^2 = g k tanh(k h) at frequency f (Newton,
    wavemetrics.dispersion_wavenumber)."""
    return wavemetrics.dispersion_wavenumber(1.0 / f, depth, gravity)


def design_matrix(k, x):
    """Columns exp(-i k x_p) (incident, towards +x) and exp(+i k x_p) (reflected)."""
    return np.column_stack([np.exp(-1j * k * x), np.exp(1j * k * x)])


def mansard_funke_d(k, x):
    """Mansard & Funke's D = 2 [sin^2(k x12) + sin^2(k x13) + sin^2(k x13 - k x12)] for three
    gauges; for N gauges the same quantity det(M^H M) / 2 = (N^2 - |sum_p exp(2 i k x_p)|^2) / 2
    (M^H M = [[N, S*], [S, N]], S = sum exp(2 i k x_p)). Zero: singular."""
    s = np.sum(np.exp(2j * k * np.asarray(x, float)))
    return 0.5 * (len(x) ** 2 - abs(s) ** 2)


def check_geometry(positions, wavelength):
    """Mansard & Funke's criteria for a triplet at wavelength L: list of violations (empty
    when met). x12 is the shorter of the two spacings, x13 the triplet's length (the
    method is symmetric in the direction of the flume)."""
    x = np.sort(np.asarray(positions, float))
    if x.size != 3:
        return ["the criteria are for three gauges (%d given): not checked" % x.size]
    L = float(wavelength)
    x12 = min(x[1] - x[0], x[2] - x[1]) / L
    x13 = (x[2] - x[0]) / L
    bad = []
    if not 0.05 <= x12 <= 0.15:  # "x12 = L/10"; half to one and a half times that
        bad.append("x12 = %.3f L, not about L/10" % x12)
    if not 1.0 / 6.0 < x13 < 1.0 / 3.0:
        bad.append("x13 = %.3f L, not between L/6 and L/3" % x13)
    for frac, name in ((0.2, "L/5"), (0.3, "3L/10")):
        if abs(x13 - frac) < 0.01:  # within a hundredth of a wavelength
            bad.append("x13 = %.3f L, too near %s" % (x13, name))
    return bad


def _gauge_spectra(t, records, window, period):
    """The records' one-sided complex amplitudes over the window: (t0, t1, freqs, [B_p])."""
    t = np.asarray(t, float)
    if window is None:  # every sample: n of them span n dt (the FFT's period)
        t0, t1 = float(t[0]), float(t[-1] + np.median(np.diff(t)))
    else:
        t0, t1 = window
    if period:
        t0, t1 = wavemetrics.whole_period_window((t0, t1), period)
    sel = (t >= t0 - 1e-9) & (t < t1 - 1e-9)
    ts = t[sel]
    n = ts.size
    if n < 8:
        raise ValueError("too few samples in [%.3f, %.3f] s" % (t0, t1))
    steps = np.diff(ts)
    dt = float(np.median(steps))
    if np.max(np.abs(steps - dt)) > 1e-3 * dt:
        raise ValueError("the samples are not evenly spaced in the window (FFT needs a uniform dt)")
    freqs = np.fft.rfftfreq(n, dt)
    spectra = []
    for eta in records:
        e = np.asarray(eta, float)[sel]
        if not np.all(np.isfinite(e)):
            raise ValueError("a gauge is dry (NaN) in the window")
        # eta = sum Re(B_m exp(i omega_m t)), B_m = 2 c_m / n (one-sided), phases at t = 0
        c = np.fft.rfft(e - e.mean())
        spectra.append(2.0 * c / n * np.exp(-1j * 2.0 * math.pi * freqs * ts[0]))
    return t0, t1, freqs, spectra


def separate(t, records, positions, depth, window=None, period=None, band=None, max_condition=10.0):
    """The Mansard-Funke split of the records (a list of eta arrays on the time base t) at
    `positions` [m], water depth `depth` [m]. window (t0, t1) [s]; period [s]: the window is
    shortened to whole periods; band (fmin, fmax) [Hz], both included (default 0.5 f_p <= f
    < 2 f_p). Returns a dict: kr, hm0_incident, hm0_reflected (band), peak (f, L, heights
    and K_r at the peak bin), components (f, |Z_I|, |Z_R|, phases, condition, D), excluded
    (singular components), geometry (Mansard & Funke's criteria at the peak's wavelength),
    warnings and notes (strings)."""
    x = np.asarray(positions, float)
    if len(records) != len(x) or len(x) < 2:
        raise ValueError("need two or more gauges, one position each")
    if len(set(x.tolist())) < len(x):
        raise ValueError("two gauges at the same position")
    t0, t1, freqs, spectra = _gauge_spectra(t, records, window, period)
    df = freqs[1] - freqs[0]
    warnings, notes = [], []
    if not period:
        notes.append("no --period: the FFT over the whole window (%.3f s); a regular wave leaks "
                     "into the bins beside its own, so its peak-bin height is low (H_m0 less so)"
                     % (t1 - t0))
    power = np.mean([np.abs(B) ** 2 for B in spectra], axis=0)  # the gauges' mean spectrum
    power[0] = 0.0
    f_spec = float(freqs[int(np.argmax(power))])
    if band:
        lo, hi = band
        inside = (freqs > 0.0) & (freqs >= lo) & (freqs <= hi)
    else:
        lo, hi = 0.5 * f_spec, 2.0 * f_spec
        inside = (freqs > 0.0) & (freqs >= lo * (1 - 1e-9)) & (freqs < hi * (1 - 1e-9))
    if not np.any(inside):
        raise ValueError("no Fourier component in the band %.4g-%.4g Hz (df = %.4g Hz)" % (lo, hi, df))
    # the design frequency: the wave's own, else the gauges' peak in the band
    f_design = 1.0 / period if period else float(freqs[inside][int(np.argmax(power[inside]))])
    L_design = 2.0 * math.pi / wavenumber(f_design, depth)
    geometry = check_geometry(x, L_design) if x.size == 3 else []  # the criteria are for triplets
    if geometry:
        warnings.append("gauges poorly placed for f = %.4g Hz (L = %.4g m), Mansard & Funke: %s"
                        % (f_design, L_design, "; ".join(geometry)))
    comps, excluded = [], []
    SI = SR = 0.0
    for m in np.nonzero(inside)[0]:
        f = float(freqs[m])
        k = wavenumber(f, depth)
        M = design_matrix(k, x)
        cond = float(np.linalg.cond(M))
        D = float(mansard_funke_d(k, x))
        if cond > max_condition:
            # spacings near multiples of L/2: the incident and reflected columns coincide
            excluded.append({"f": f, "condition": cond, "D": D, "power": float(power[m])})
            continue
        b = np.array([s[m] for s in spectra])
        (zi, zr), *_ = np.linalg.lstsq(M, b, rcond=None)  # min sum_p |B_p - M_p (Z_I, Z_R)|^2
        comps.append({"f": f, "incident": float(abs(zi)), "reflected": float(abs(zr)), "condition": cond,
                      "D": D, "phase_incident": float(np.angle(zi)), "phase_reflected": float(np.angle(zr))})
        SI += abs(zi) ** 2
        SR += abs(zr) ** 2
    if excluded:
        lost = sum(e["power"] for e in excluded) / max(float(np.sum(power[inside])), 1e-300)
        fs = [e["f"] for e in excluded]
        warnings.append("%d of %d components singular (gauge spacings near multiples of half a wavelength, "
                        "condition > %g) at %.4g-%.4g Hz, left out: %.1f %% of the gauges' energy in the band"
                        % (len(excluded), int(np.sum(inside)), max_condition, min(fs), max(fs), 100.0 * lost))
        if any(abs(f - f_design) < 0.5 * df for f in fs):
            warnings.append("the peak component (%.4g Hz) is singular: the heights and K_r miss it" % f_design)
    if not comps or SI <= 0.0:
        raise ValueError("no well-conditioned component in the band")
    pk = max(comps, key=lambda c: c["incident"])
    peak = {"f": pk["f"], "wavelength": 2.0 * math.pi / wavenumber(pk["f"], depth),
            "H_incident": 2.0 * pk["incident"], "H_reflected": 2.0 * pk["reflected"],
            "kr": pk["reflected"] / pk["incident"] if pk["incident"] > 0.0 else float("nan"),
            "condition": pk["condition"], "D": pk["D"]}
    # m0 of each: sum of |Z|^2 / 2 (the variance of a component of amplitude |Z|); H_m0 = 4 sqrt(m0)
    return {"kr": math.sqrt(SR / SI), "hm0_incident": 4.0 * math.sqrt(SI / 2.0),
            "hm0_reflected": 4.0 * math.sqrt(SR / 2.0), "window": [t0, t1], "band": [float(lo), float(hi)],
            "df": float(df), "peak": peak,
            "geometry": {"f": f_design, "wavelength": L_design, "checked": bool(x.size == 3),
                         "violations": geometry},
            "components": comps, "excluded": excluded, "warnings": warnings, "notes": notes}


# ---------------------------------------------------------------------------
# Input

def read_case_gauges(path):
    """The gauges' positions and the water depth of a case YAML, without a YAML library:
    ({name: x}, depth or None). Reads `gauges:` as a flow list [{name: a, x: 1.0}, ...] or
    as block items (`- {name: a, x: 1.0}` or `- name: a` / `  x: 1.0`)."""
    with open(path) as f:
        lines = f.read().splitlines()
    depth, text, grab = None, [], False
    for line in lines:
        code = line.split("#", 1)[0].rstrip()
        m = re.match(r"water_depth:\s*([-+0-9.eE]+)\s*$", code)
        if m:
            depth = float(m.group(1))
        if re.match(r"gauges:", code):
            grab = True
            text.append(code[len("gauges:"):])
            continue
        if grab:
            if code and not code[0].isspace() and not code.startswith("-"):
                grab = False  # the next top-level key
            else:
                text.append(code)
    positions = {}
    body = "\n".join(text)
    for item in re.split(r"\{|\n\s*-", body):
        name = re.search(r"name:\s*['\"]?([^,'\"}\s]+)", item)
        xv = re.search(r"(?<![A-Za-z_])x:\s*([-+0-9.eE]+)", item)
        if name and xv:
            positions[name.group(1)] = float(xv.group(1))
    return positions, depth


def _pick_gauges(rec, spec):
    """Gauge names from a comma list of names or column numbers (1 = the first after t)."""
    if spec is None:
        if len(rec.names) == 3:
            return list(rec.names)
        raise runio.RunDataError("%s: %d gauges, give --gauges" % (rec.path, len(rec.names)))
    names = []
    for item in runio.parse_list(spec):
        if item in rec.names:
            names.append(item)
        elif item.isdigit() and 1 <= int(item) <= len(rec.names):
            names.append(rec.names[int(item) - 1])
        else:
            raise runio.RunDataError("%s: no gauge '%s' (columns: %s)" % (rec.path, item, ", ".join(rec.names)))
    return names


def plot_spectra(out, path, title=""):
    """PNG of the incident and reflected spectral densities S(f) = |Z|^2 / (2 df)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = out["components"]
    f = np.array([e["f"] for e in c])
    si = np.array([e["incident"] for e in c]) ** 2 / (2.0 * out["df"])
    sr = np.array([e["reflected"] for e in c]) ** 2 / (2.0 * out["df"])
    fig, ax = plt.subplots(figsize=(7, 4))
    style = "o-" if len(f) < 40 else "-"
    ax.plot(f, si, style, ms=3, label="incident, H_m0 = %.4g m" % out["hm0_incident"])
    ax.plot(f, sr, style, ms=3, label="reflected, H_m0 = %.4g m" % out["hm0_reflected"])
    if out["excluded"]:
        ax.plot([e["f"] for e in out["excluded"]], [0.0] * len(out["excluded"]), "kx",
                label="singular, left out")
    ax.axvspan(out["band"][0], out["band"][1], color="0.92", zorder=0)
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("S(f) [m$^2$/Hz]")
    ax.set_title("%sK_r = %.4f (Mansard & Funke)" % (title + ": " if title else "", out["kr"]))
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def report(out):
    """The printed summary (the first line as before: 'window ..., N components: Kr = ...')."""
    p = out["peak"]
    lines = ["window %.3f-%.3f s, %d components: Kr = %.4f, incident Hm0 = %.5f m, reflected Hm0 = %.5f m"
             % (out["window"][0], out["window"][1], len(out["components"]), out["kr"], out["hm0_incident"],
                out["hm0_reflected"]),
             "band %.4g-%.4g Hz (df %.4g Hz); peak f = %.4g Hz (L = %.4g m, condition %.2f): H_i = %.5f m, "
             "H_r = %.5f m, Kr = %.4f" % (out["band"][0], out["band"][1], out["df"], p["f"], p["wavelength"],
                                          p["condition"], p["H_incident"], p["H_reflected"], p["kr"])]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", nargs="?", help="run directory (its gauges.csv) or a gauge CSV")
    ap.add_argument("--gauges", help="comma-separated gauge names or column numbers, two or more "
                    "(default: the file's gauges when it has three)")
    ap.add_argument("--x", type=float, nargs="+", help="the gauges' positions [m], in --gauges order")
    ap.add_argument("--case", help="case YAML giving the gauges' positions (and water_depth)")
    ap.add_argument("--depth", type=float, help="water depth [m]")
    ap.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"), default=None)
    ap.add_argument("--t0", type=float, help="window start [s] (default: the record's)")
    ap.add_argument("--t1", type=float, help="window end [s] (default: the record's)")
    ap.add_argument("--period", type=float, default=None, help="regular wave: cut the window to whole periods")
    ap.add_argument("--band", type=float, nargs=2, metavar=("FMIN", "FMAX"), default=None)
    ap.add_argument("--fmin", type=float, help="band's lower edge [Hz] (default 0.5 f_p)")
    ap.add_argument("--fmax", type=float, help="band's upper edge [Hz] (default 2 f_p, excluded)")
    ap.add_argument("--max-condition", type=float, default=10.0,
                    help="leave out components whose fit is worse conditioned (default 10)")
    ap.add_argument("--json", default=None, help="write the results here")
    ap.add_argument("--plot", default=None, help="PNG of the incident and reflected spectra")
    ap.add_argument("--selftest", action="store_true", help="check the tool on synthetic gauges")
    a = ap.parse_args(argv)
    if a.selftest:
        return selftest()
    if not a.run:
        ap.error("give RUN (or --selftest)")
    try:
        csv = a.run if os.path.isfile(a.run) else os.path.join(a.run, "gauges.csv")
        run_dir = os.path.dirname(csv) or "."
        rec = runio.read_gauge_csv(csv)
        names = _pick_gauges(rec, a.gauges)
        summary = runio.read_summary(run_dir)
        case_x, case_depth = read_case_gauges(a.case) if a.case else ({}, None)
        if a.x:
            if len(a.x) != len(names):
                raise ValueError("%d positions (--x) for %d gauges" % (len(a.x), len(names)))
            xs = dict(zip(names, a.x))
        else:
            xs = case_x if a.case else runio.gauge_positions(summary)
            missing = [g for g in names if g not in xs]
            if missing:
                raise runio.RunDataError("%s: no position for gauge %s (give --x)"
                                         % (a.case or os.path.join(run_dir, "summary.json"), ", ".join(missing)))
        depth = a.depth or case_depth or (summary.get("waves") or {}).get("depth")
        if not depth:
            raise ValueError("no water depth: give --depth")
        window = tuple(a.window) if a.window else None
        if a.t0 is not None or a.t1 is not None:
            window = (rec.t[0] if a.t0 is None else a.t0, rec.t[-1] if a.t1 is None else a.t1)
        band = tuple(a.band) if a.band else None
        if a.fmin is not None or a.fmax is not None:
            if a.fmin is None or a.fmax is None:
                raise ValueError("give both --fmin and --fmax")
            band = (a.fmin, a.fmax)
        out = separate(rec.t, [rec.eta[g] for g in names], [xs[g] for g in names], float(depth),
                       window, a.period, band, a.max_condition)
    except (runio.RunDataError, OSError, KeyError, ValueError) as e:
        print("reflection.py: %s" % e, file=sys.stderr)
        return 2
    out["gauges"] = [{"name": g, "x": xs[g]} for g in names]
    out["depth"] = float(depth)
    print(report(out))
    for w in out["warnings"]:
        print("reflection.py: warning: %s" % w, file=sys.stderr)
    for n in out["notes"]:
        print("reflection.py: note: %s" % n, file=sys.stderr)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    if a.plot:
        plot_spectra(out, a.plot, os.path.basename(os.path.normpath(run_dir)))
    return 0


# ---------------------------------------------------------------------------
# Self-test

CHECKS = selfcheck.Checks(58, digits=6)
_check, _check_true = CHECKS.near, CHECKS.true


def _records(t, xs, depth, waves, rng, noise):
    """eta at each x of free waves (f, a_incident, kr, phase, reflection phase), incident
    towards +x: a cos(w t - k x + p) + kr a cos(w t + k x + p + q), plus white noise."""
    out = []
    for x in xs:
        e = noise * rng.standard_normal(t.size)
        for f, a, kr, p, q in waves:
            k, w = wavenumber(f, depth), 2.0 * math.pi * f
            e += a * np.cos(w * t - k * x + p) + kr * a * np.cos(w * t + k * x + p + q)
        out.append(e)
    return out


def selftest():
    """Synthetic gauges with known incident and reflected waves: regular waves reflected at
    0, 20 and 50 % (with phase shifts, one with a bound second harmonic), an irregular sea
    of a few components, all with noise; poorly placed triplets flagged; the command line."""
    import subprocess
    import tempfile
    rng = np.random.default_rng(1980)
    depth, T, a = 0.5, 1.5, 0.03
    L = 2.0 * math.pi / wavenumber(1.0 / T, depth)
    xs = [4.0, 4.0 + L / 10.0, 4.0 + L / 4.0]  # Mansard & Funke: x12 = L/10, L/6 < x13 = L/4 < L/3
    t = np.arange(0.0, 80.0, 0.02)
    noise = 0.0003  # 1 % of the amplitude, white
    print("-- regular waves, T %.1f s, d %.1f m, L %.3f m, a %.3f m, noise %.4f m" % (T, depth, L, a, noise))
    _check_true("the triplet meets Mansard & Funke's criteria", not check_geometry(xs, L),
                "x12 = %.3f L, x13 = %.3f L" % ((xs[1] - xs[0]) / L, (xs[2] - xs[0]) / L))
    for kr, q in ((0.0, 0.0), (0.2, 1.1), (0.5, 2.6)):
        recs = _records(t, xs, depth, [(1.0 / T, a, kr, 0.4, q)], rng, noise)
        if kr == 0.2:  # a bound second harmonic (travels with the primary): outside the default band
            recs = [e + 0.1 * a * np.cos(2.0 * (2.0 * math.pi / T * t - wavenumber(1.0 / T, depth) * x))
                    for e, x in zip(recs, xs)]
        out = separate(t, recs, xs, depth, window=(10.3, 79.0), period=T)
        p = out["peak"]
        _check("Kr %.1f: band K_r" % kr, out["kr"], kr, 0.005)
        _check("Kr %.1f: peak-bin K_r" % kr, p["kr"], kr, 0.005)
        _check("Kr %.1f: H_i at the peak bin [m]" % kr, p["H_incident"], 2.0 * a, 0.005 * 2.0 * a)
        _check("Kr %.1f: H_r at the peak bin [m]" % kr, p["H_reflected"], 2.0 * a * kr, 0.005 * 2.0 * a)
        _check("Kr %.1f: incident H_m0 = 2 sqrt(2) a [m]" % kr, out["hm0_incident"], 2.0 * math.sqrt(2.0) * a,
               0.005 * 2.0 * math.sqrt(2.0) * a)
        _check_true("Kr %.1f: peak at 1/T, no warning" % kr, abs(p["f"] - 1.0 / T) < 1e-9 and not out["warnings"],
                    "; ".join(out["warnings"]))
    _check_true("window cut to whole periods", abs((out["window"][1] - out["window"][0]) / T
                                                   - round((out["window"][1] - out["window"][0]) / T)) < 1e-9,
                "%.3f-%.3f s" % tuple(out["window"]))

    print("-- irregular sea, 7 components on the FFT grid, K_r 0.2-0.4")
    tw = 64.0  # the window: df = 1/64 Hz, the components on its bins
    ti = np.arange(0.0, tw, 0.02)
    fs = (np.arange(7) * 3 + 36) / tw  # 0.5625 to 0.84 Hz
    amps = a * np.exp(-((fs - 1.0 / T) / 0.15) ** 2)
    krs = np.linspace(0.2, 0.4, fs.size)
    waves = [(f, am, k_, rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)) for f, am, k_ in zip(fs, amps, krs)]
    recs = _records(ti, xs, depth, waves, rng, noise)
    out = separate(ti, recs, xs, depth)
    kr_true = math.sqrt(np.sum((krs * amps) ** 2) / np.sum(amps ** 2))
    hm0 = 4.0 * math.sqrt(np.sum(amps ** 2) / 2.0)
    _check("irregular: band K_r", out["kr"], kr_true, 0.005)
    _check("irregular: incident H_m0 [m]", out["hm0_incident"], hm0, 0.005 * hm0)
    _check("irregular: reflected H_m0 [m]", out["hm0_reflected"], kr_true * hm0, 0.005 * hm0)
    worst = max(abs(c["incident"] - am) for c in out["components"] for f, am in zip(fs, amps)
                if abs(c["f"] - f) < 0.25 / tw)
    _check("irregular: worst component |Z_I| error [m]", worst, 0.0, 0.005 * a)
    _check_true("irregular: a note on the whole-window FFT", len(out["notes"]) == 1, out["notes"][0][:60])
    _check_true("irregular: default band 0.5-2 f_p, no warning", not out["warnings"] and
                abs(out["band"][0] - 0.5 * out["peak"]["f"]) < 1e-9, "%.4f-%.4f Hz; %s"
                % (out["band"][0], out["band"][1], "; ".join(out["warnings"])))

    print("-- poorly placed triplets")
    bad = [4.0, 4.0 + L / 2.0, 4.0 + L]  # both spacings multiples of L/2: the peak is singular
    recs = _records(t, bad, depth, [(1.0 / T, a, 0.2, 0.4, 1.1)], rng, noise)
    out = separate(t, recs, bad, depth, window=(10.3, 79.0), period=T)
    w = " | ".join(out["warnings"])
    _check_true("x12 = L/2, x13 = L: criteria flagged", "poorly placed" in w and "not about L/10" in w
                and "not between L/6 and L/3" in w, w[:120])
    at_peak = [e for e in out["excluded"] if abs(e["f"] - 1.0 / T) < 1e-6]
    _check_true("x12 = L/2, x13 = L: the peak component singular, left out", "peak component" in w and at_peak,
                "condition %.3g, D %.2g" % (at_peak[0]["condition"], at_peak[0]["D"]) if at_peak else w[:120])
    for label, ys, key in (("x13 = L/5", [4.0, 4.0 + L / 10, 4.0 + L / 5], "too near L/5"),
                           ("x13 = 3L/10", [4.0, 4.0 + L / 10, 4.0 + 0.3 * L], "too near 3L/10"),
                           ("x13 = 0.45 L", [4.0, 4.0 + L / 10, 4.0 + 0.45 * L], "not between"),
                           ("x12 = L/40", [4.0, 4.0 + L / 40, 4.0 + L / 4], "not about L/10")):
        v = check_geometry(ys, L)
        _check_true("%s flagged" % label, any(key in s for s in v), "; ".join(v))
    _check("D of M&F = det(M^H M)/2 at x12 = L/10, x13 = L/4",
           mansard_funke_d(2 * math.pi / L, xs),
           2 * (math.sin(0.2 * math.pi) ** 2 + math.sin(0.5 * math.pi) ** 2 + math.sin(0.3 * math.pi) ** 2), 1e-12)

    print("-- the command line")
    with tempfile.TemporaryDirectory() as work:
        run = os.path.join(work, "run")
        recs = _records(t, xs, depth, [(1.0 / T, a, 0.2, 0.4, 1.1)], rng, noise)
        # an unrelated gauge first
        selfcheck.write_csv(os.path.join(run, "gauges.csv"), t, dict(zip(["other", "a", "b", "c"], [np.zeros_like(t)] + recs)),
                            fmt="%.9g")
        with open(os.path.join(run, "summary.json"), "w") as f:
            json.dump({"gauges": [{"name": n, "x": x} for n, x in zip("abc", xs)],
                       "waves": {"depth": depth, "period": T}}, f)
        case = os.path.join(work, "case.yaml")
        with open(case, "w") as f:
            f.write("name: c\nwater_depth: %g\ngauges:\n  - {name: a, x: %.9g}\n  - name: b\n    x: %.9g\n"
                    "  - {name: c, x: %.9g}\noutput: {gauges_every: 0.02}\n" % (depth, xs[0], xs[1], xs[2]))
        _check_true("the case YAML's gauges read", read_case_gauges(case) ==
                    ({"a": float("%.9g" % xs[0]), "b": float("%.9g" % xs[1]), "c": float("%.9g" % xs[2])}, depth))
        js, png = os.path.join(work, "r.json"), os.path.join(work, "r.png")
        tool = os.path.abspath(__file__)
        runs = (([run, "--gauges", "a,b,c", "--period", T, "--t0", 10.3, "--t1", 79.0, "--json", js, "--plot", png],
                 "summary.json's x, --t0/--t1, JSON, PNG"),
                ([os.path.join(run, "gauges.csv"), "--gauges", "2,3,4", "--x"] + xs + ["--depth", depth, "--period", T,
                  "--window", 10.3, 79.0], "a CSV, columns by number, --x"),
                ([run, "--gauges", "a,b,c", "--case", case, "--period", T, "--fmin", 0.5, "--fmax", 0.8],
                 "--case, --fmin/--fmax"))
        for args, label in runs:
            proc = subprocess.run([sys.executable, tool] + [str(v) for v in args], capture_output=True, text=True)
            m = re.search(r"Kr = ([0-9.]+), incident", proc.stdout)
            _check_true("CLI (%s) runs" % label, proc.returncode == 0 and m is not None, proc.stderr.strip()[-200:])
            if m:
                _check("CLI (%s): K_r" % label, float(m.group(1)), 0.2, 0.005)
        if os.path.isfile(js):
            with open(js) as f:
                saved = json.load(f)
            _check("JSON: peak H_i [m]", saved["peak"]["H_incident"], 2.0 * a, 0.005 * 2.0 * a)
            _check_true("PNG written", os.path.isfile(png) and os.path.getsize(png) > 10000, png)
        proc = subprocess.run([sys.executable, tool, run, "--gauges", "a,b,zz"], capture_output=True, text=True)
        _check_true("an unknown gauge exits 2 naming it", proc.returncode == 2 and "zz" in proc.stderr,
                    proc.stderr.strip())
        proc = subprocess.run([sys.executable, tool, run, "--gauges", "a,b,c", "--x", "1", "1.1", "1.5",
                               "--period", str(T)], capture_output=True, text=True)
        _check_true("a poor triplet (--x) warns on stderr", proc.returncode == 0 and "poorly placed" in proc.stderr,
                    proc.stderr.strip()[:120])
    return CHECKS.summary("reflection.py")


if __name__ == "__main__":
    sys.exit(main())
