#!/usr/bin/python3
"""SPH standing wave (cases/verification/sph_standing_wave.yaml): the period at each gauge
from its zero up-crossings, against linear theory omega^2 = g k tanh(k d), and the
amplitude's decay rate (a log-linear fit of the half crest-to-trough heights over periods
2 to 8), against 2 nu k^2 for the artificial viscosity nu = alpha h c0 / 8 alone. With
two gauges placed symmetrically about the tank's middle, also the first mode itself,
(eta_1 - eta_2) / 2: the mode is antisymmetric about the middle and the bound second
harmonic (amplitude ~ k A^2, symmetric) cancels, which at each gauge alone shifts the
up-crossings as the wave decays and so lengthens the apparent period at one end and
shortens it at the other.

usage: sph_standing_wave.py RUN_DIR [--wavelength 2] [--depth 0.5] [--alpha 0.01]
                            [--h-over-dx 1.33] [--dx 0.01]
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def crossings(t, eta):
    """Times of the zero up-crossings of eta - its mean (linear interpolation)."""
    e = eta - np.nanmean(eta)
    out = []
    for k in range(1, len(e)):
        if e[k - 1] < 0.0 <= e[k]:
            out.append(t[k - 1] + (t[k] - t[k - 1]) * (-e[k - 1]) / (e[k] - e[k - 1]))
    return np.array(out)


def period_and_decay(t, eta, periods=8):
    """Mean period of the up-crossings, and the decay rate of a log-linear fit of the half
    crest-to-trough heights over periods 2 to `periods` (nan with fewer than 3)."""
    tc = crossings(t, eta)
    if len(tc) < 3:
        return float("nan"), float("nan"), 0
    T = float(np.mean(np.diff(tc)))
    amps, times = [], []
    for p in range(1, min(periods, len(tc) - 1)):
        sel = (t >= tc[p]) & (t < tc[p + 1])
        amps.append(0.5 * (np.nanmax(eta[sel]) - np.nanmin(eta[sel])))
        times.append(0.5 * (tc[p] + tc[p + 1]))
    rate = -np.polyfit(times, np.log(amps), 1)[0] if len(amps) > 2 else float("nan")
    return T, float(rate), len(amps) + 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--wavelength", type=float, default=2.0)
    ap.add_argument("--depth", type=float, default=0.5)
    ap.add_argument("--alpha", type=float, default=0.01)
    ap.add_argument("--h-over-dx", type=float, default=1.33)
    ap.add_argument("--dx", type=float, default=0.01)
    a = ap.parse_args()
    g = 9.81
    try:
        rec = runio.read_gauges(a.run)
        c0 = runio.read_summary(a.run)["sph"]["c0"]
    except (runio.RunDataError, KeyError) as e:
        print("sph_standing_wave.py: %s: %s" % (a.run, e), file=sys.stderr)
        return 2
    t, cols = rec.t, rec.eta
    k = 2.0 * math.pi / a.wavelength
    T_lin = 2.0 * math.pi / math.sqrt(g * k * math.tanh(k * a.depth))
    h = a.h_over_dx * a.dx
    nu = a.alpha * h * c0 / 8.0
    decay_visc = 2.0 * nu * k * k
    print("linear theory: T = %.4f s; viscous decay 2 nu k^2 = %.4f /s (nu = %.3g m^2/s)"
          % (T_lin, decay_visc, nu))
    series = list(cols.items())
    if len(series) == 2:
        series.append(("first mode (%s - %s)/2" % (series[0][0], series[1][0]),
                       0.5 * (series[0][1] - series[1][1])))
    for name, eta in series:
        T, rate, last = period_and_decay(t, eta)
        if not math.isfinite(T):
            print("%s: fewer than 3 up-crossings" % name)
            continue
        print("%s: T = %.4f s (%+.3f %% of theory), decay %.4f /s = %.2f x the viscous prediction "
              "(periods 2-%d)" % (name, T, 100.0 * (T / T_lin - 1.0), rate, rate / decay_visc, last))
    return 0


if __name__ == "__main__":
    sys.exit(main())
