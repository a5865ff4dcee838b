#!/usr/bin/python3
"""Incident and reflected waves from three (or more) gauges along a flume: the
least-squares method of Mansard & Funke (1980, Proc. 17th ICCE, 154-172).

For every Fourier component of frequency f in the band, with k(f) from the linear
dispersion relation, the gauges' complex amplitudes B_p at x_p are fitted by least squares
to an incident and a reflected wave,
    B_p = Z_I exp(-i k x_p) + Z_R exp(+i k x_p)        (p = 1..N, N >= 2)
(eta ~ Re(B exp(i omega t)): the incident wave travels towards +x). Over the band,
    K_r = sqrt(sum |Z_R|^2 / sum |Z_I|^2),
and the incident and reflected spectra give H_m0 = 4 sqrt(m0) of each. A component whose
gauge spacings are all near a multiple of half its wavelength is singular; the fit's
condition number is reported per component and components above --max-condition (10) are
left out (Mansard & Funke's advice for three gauges: x2 - x1 about L/10, L/6 < x3 - x1 <
L/3, x3 - x1 not near L/5 or 3L/10).

The window is cut to whole periods of --period when given (a regular wave: no leakage
between harmonics); otherwise the plain FFT over the window, as for irregular records of
many peak periods.

usage: reflection.py RUN --gauges G1,G2,G3 --depth D [--window T0 T1] [--period T]
                     [--band FMIN FMAX] [--max-condition 10] [--json FILE]
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402
import wavemetrics  # noqa: E402


def wavenumber(f, depth):
    return wavemetrics.dispersion_wavenumber(1.0 / f, depth)


def separate(t, records, positions, depth, window=None, period=None, band=None, max_condition=10.0):
    """The Mansard-Funke split of the records (a list of eta arrays on the time base t) at
    `positions`. Returns a dict with K_r, the incident and reflected H_m0, and per
    component f, |Z_I|, |Z_R|, the condition number."""
    t = np.asarray(t, float)
    x = np.asarray(positions, float)
    if len(records) != len(x) or len(x) < 2:
        raise ValueError("need two or more gauges, one position each")
    t0, t1 = (float(t[0]), float(t[-1])) if window is None else window
    if period:
        t0, t1 = wavemetrics.whole_period_window((t0, t1), period)
    sel = (t >= t0 - 1e-9) & (t < t1 - 1e-9)
    ts = t[sel]
    n = ts.size
    if n < 8:
        raise ValueError("too few samples in [%.3f, %.3f] s" % (t0, t1))
    dt = float(np.median(np.diff(ts)))
    spectra = []
    for eta in records:
        e = np.asarray(eta, float)[sel]
        if not np.all(np.isfinite(e)):
            raise ValueError("a gauge is dry (NaN) in the window")
        # eta = sum Re(B_m exp(i omega_m t)), B_m = 2 c_m / n (one-sided), phases at t = 0
        c = np.fft.rfft(e - e.mean())
        B = 2.0 * c / n * np.exp(-1j * 2.0 * math.pi * np.fft.rfftfreq(n, dt) * ts[0])
        spectra.append(B)
    freqs = np.fft.rfftfreq(n, dt)
    df = freqs[1] - freqs[0]
    lo, hi = band if band else (df, freqs[-1])
    comps = []
    SI = SR = 0.0
    for m, f in enumerate(freqs):
        if f <= 0.0 or f < lo or f > hi:
            continue
        k = wavenumber(f, depth)
        M = np.column_stack([np.exp(-1j * k * x), np.exp(1j * k * x)])
        cond = float(np.linalg.cond(M))
        if cond > max_condition:
            continue
        b = np.array([s[m] for s in spectra])
        (zi, zr), *_ = np.linalg.lstsq(M, b, rcond=None)
        comps.append({"f": float(f), "incident": float(abs(zi)), "reflected": float(abs(zr)), "condition": cond,
                      "phase_incident": float(np.angle(zi)), "phase_reflected": float(np.angle(zr))})
        SI += abs(zi) ** 2
        SR += abs(zr) ** 2
    if not comps or SI <= 0.0:
        raise ValueError("no well-conditioned component in the band")
    # m0 of each: sum of |Z|^2 / 2 (the variance of a component of amplitude |Z|)
    return {"kr": math.sqrt(SR / SI), "hm0_incident": 4.0 * math.sqrt(SI / 2.0),
            "hm0_reflected": 4.0 * math.sqrt(SR / 2.0), "window": [t0, t1], "components": comps}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--gauges", required=True, help="comma-separated gauge names, at least two")
    ap.add_argument("--depth", type=float, required=True)
    ap.add_argument("--window", type=float, nargs=2, default=None)
    ap.add_argument("--period", type=float, default=None)
    ap.add_argument("--band", type=float, nargs=2, default=None)
    ap.add_argument("--max-condition", type=float, default=10.0)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    try:
        rec = runio.read_gauges(a.run)
        xs = {g["name"]: g["x"] for g in runio.read_summary(a.run).get("gauges", [])}
        names = a.gauges.split(",")
        missing = [g for g in names if g not in rec.names or g not in xs]
        if missing:
            raise runio.RunDataError("%s: no gauge (or no position in summary.json) named %s"
                                     % (a.run, ", ".join(missing)))
        out = separate(rec.t, [rec.eta[g] for g in names], [xs[g] for g in names], a.depth,
                       tuple(a.window) if a.window else None, a.period,
                       tuple(a.band) if a.band else None, a.max_condition)
    except (runio.RunDataError, OSError, KeyError, ValueError) as e:
        print("reflection.py: %s" % e, file=sys.stderr)
        return 2
    print("window %.3f-%.3f s, %d components: Kr = %.4f, incident Hm0 = %.5f m, reflected Hm0 = %.5f m"
          % (out["window"][0], out["window"][1], len(out["components"]), out["kr"], out["hm0_incident"],
             out["hm0_reflected"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
