#!/usr/bin/python3
"""The wave height's decay along an SPH flume (cases/verification/sph_progressive_flume.yaml).

Two measures over a window:
  heights   the mean zero-up-crossing height at each gauge and a least-squares fit of
            ln H against x, as the percent of H lost per metre. A wave partly reflected
            downstream (the sponge) modulates H along x with half its wavelength, and with
            gauges a metre apart the fit follows the modulation as much as the decay.
  split     the first harmonic's complex amplitude A_n at each gauge x_n (whole periods,
            wavemetrics.first_harmonic_amplitude) fitted by least squares to an incident
            and a reflected wave that decay alike,
                A_n = a_I exp(-(gamma + i k) x_n) + a_R exp(+(gamma + i k) x_n),
            a_I, a_R complex, gamma and k by a search: the incident wave's amplitude decay
            100 gamma percent per metre, free of the reflection (the default measure).

usage: sph_wave_decay.py RUN [--window 10 20] [--period 2] [--depth 0.66] [--json FILE]
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402
import wavemetrics  # noqa: E402


def decay(run, window):
    rec = runio.read_gauges(run)
    summary = runio.read_summary(run)
    xs = {g["name"]: g["x"] for g in summary.get("gauges", [])}
    pts = []
    for name in rec.names:
        if name not in xs:
            continue
        H = wavemetrics.mean_wave_height(rec.t, rec.eta[name], window)
        if np.isfinite(H):
            pts.append((xs[name], H))
    if len(pts) < 2:
        raise runio.RunDataError("%s: fewer than two gauges with waves in the window" % run)
    x = np.array([p[0] for p in pts])
    H = np.array([p[1] for p in pts])
    slope, icpt = np.polyfit(x, np.log(H), 1)
    return {"x": x.tolist(), "H": H.tolist(), "decay_percent_per_m": -100.0 * slope,
            "H_fit_at_first": float(np.exp(icpt + slope * x[0]))}


def split(run, window, period, depth):
    rec = runio.read_gauges(run)
    summary = runio.read_summary(run)
    xs = {g["name"]: g["x"] for g in summary.get("gauges", [])}
    names = [n for n in rec.names if n in xs]
    if len(names) < 4:
        raise runio.RunDataError("%s: the split needs four or more gauges" % run)
    x = np.array([xs[n] for n in names])
    A = np.array([wavemetrics.first_harmonic_amplitude(rec.t, rec.eta[n], period, window) for n in names])
    k0 = wavemetrics.dispersion_wavenumber(period, depth)

    def fit(gamma, k):
        kk = gamma + 1j * k
        M = np.column_stack([np.exp(-kk * x), np.exp(kk * x)])
        coef, *_ = np.linalg.lstsq(M, A, rcond=None)
        return float(np.linalg.norm(M @ coef - A)), coef

    best = None
    for k in k0 * np.linspace(0.9, 1.1, 81):
        for gamma in np.linspace(-0.05, 0.05, 201):
            r, coef = fit(gamma, k)
            if best is None or r < best[0]:
                best = (r, gamma, k, coef)
    r, gamma, k, coef = best
    for _ in range(3):  # refine on a finer grid around the best
        dg, dk = 5e-4, 2.5e-3 * k0
        for kk in np.linspace(k - dk, k + dk, 21):
            for gg in np.linspace(gamma - dg, gamma + dg, 21):
                rr, cc = fit(gg, kk)
                if rr < r:
                    r, gamma, k, coef = rr, gg, kk, cc
    a_I, a_R = coef
    return {"x": x.tolist(), "gamma_per_m": float(gamma), "decay_percent_per_m": 100.0 * float(gamma),
            "k": float(k), "k_linear": float(k0), "incident_amplitude_at_0": float(abs(a_I)),
            "kr": float(abs(a_R) / abs(a_I)), "relative_residual": r / float(np.linalg.norm(A))}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--window", type=float, nargs=2, default=[10.0, 20.0])
    ap.add_argument("--period", type=float, default=2.0)
    ap.add_argument("--depth", type=float, default=0.66)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    try:
        out = {"heights": decay(a.run, tuple(a.window)),
               "split": split(a.run, tuple(a.window), a.period, a.depth)}
    except (runio.RunDataError, OSError, KeyError, ValueError) as e:
        print("sph_wave_decay.py: %s" % e, file=sys.stderr)
        return 2
    hs = out["heights"]
    for x, H in zip(hs["x"], hs["H"]):
        print("x = %6.2f m  H = %.5f m" % (x, H))
    print("heights: decay %.3f %% per metre (ln H fitted over %d gauges)" % (hs["decay_percent_per_m"], len(hs["x"])))
    sp = out["split"]
    print("split: incident first harmonic decays %.3f %% per metre; k = %.4f 1/m (linear %.4f), "
          "Kr = %.3f, residual %.3f" % (sp["decay_percent_per_m"], sp["k"], sp["k_linear"], sp["kr"],
                                        sp["relative_residual"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
