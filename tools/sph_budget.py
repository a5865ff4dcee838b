#!/usr/bin/python3
"""The SPH's dissipation budget (output.budget: true; sph/dissipation.hpp): what each term
of the right-hand side takes from the water's energy, over a time window.

Reads RUN/sph_budget.csv (the work of each term since t = 0, J/m) and RUN/energy.csv (the
water's kinetic, potential and compressible energy). Over [t0, t1] it prints, per term,
the mean power P and, as an amplitude decay rate, gamma = -P / (2 E_w): a wave of energy
E_w decays as exp(-gamma t) in amplitude when dE/dt = -2 gamma E_w. E_w is the wave's
energy, taken as twice the mean kinetic energy over the window (equipartition; the window
should hold whole periods). The residual is what the terms do not account for: the
change of the total energy less their works (the time integration, the frozen
configuration of the dual scheme, damping zones, the wave maker's stroke). With --period, also the
energy each term removes per period, as a fraction of E_w.

usage: sph_budget.py RUN [--window T0 T1] [--period T] [--json FILE]
"""
import argparse
import json
import os
import sys

import numpy as np

TERMS = [("viscous", "artificial viscosity, water pairs"),
         ("viscous_walls", "artificial viscosity, wall pairs"),
         ("delta", "delta-term, water pairs"),
         ("delta_walls", "delta-term, wall pairs"),
         ("pressure", "pressure, water pairs (exchange: ~0)"),
         ("pressure_walls", "pressure, the walls' work"),
         ("air", "a chamber's air load"),
         ("viscous_structures", "artificial viscosity, structure pairs"),
         ("delta_structures", "delta-term, structure pairs"),
         ("pressure_structures", "pressure, the structures' work")]


def read_csv(path):
    if not os.path.exists(path):
        raise FileNotFoundError("%s: missing (run the case with output.budget: true)" % path)
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] < 2:
        raise ValueError("%s: fewer than two rows" % path)
    return {h: data[:, k] for k, h in enumerate(header)}


def at(t, y, t0):
    return float(np.interp(t0, t, y))


def budget(run, t0, t1, period=None):
    b = read_csv(os.path.join(run, "sph_budget.csv"))
    e = read_csv(os.path.join(run, "energy.csv"))
    tb, te = b["t"], e["t"]
    t0 = max(t0, tb[0], te[0])
    t1 = min(t1, tb[-1], te[-1])
    if not t1 > t0:
        raise ValueError("the window [%g, %g] holds no samples" % (t0, t1))
    span = t1 - t0
    sel = (te >= t0) & (te <= t1)
    E_w = 2.0 * float(np.mean(e["kinetic"][sel]))
    out = {"window": [t0, t1], "wave_energy": E_w, "terms": {}}
    total_work = 0.0
    for key, _ in TERMS:
        if key not in b:
            continue
        W = at(tb, b[key], t1) - at(tb, b[key], t0)
        total_work += W
        out["terms"][key] = W
    dE = at(te, e["total"], t1) - at(te, e["total"], t0)
    out["terms"]["residual"] = dE - total_work
    out["energy_change"] = dE
    rows = []
    for key, W in out["terms"].items():
        P = W / span
        gamma = -P / (2.0 * E_w) if E_w > 0 else float("nan")
        per_period = (-W / span * period / E_w) if period and E_w > 0 else float("nan")
        rows.append((key, P, gamma, per_period))
    P = dE / span
    rows.append(("total (dE/dt)", P, -P / (2.0 * E_w) if E_w > 0 else float("nan"),
                 (-P * period / E_w) if period and E_w > 0 else float("nan")))
    out["rows"] = [{"term": r[0], "power": r[1], "decay_rate": r[2], "per_period": r[3]} for r in rows]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--window", type=float, nargs=2, default=[0.0, float("inf")])
    ap.add_argument("--period", type=float, default=None)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    try:
        out = budget(a.run, a.window[0], a.window[1], a.period)
    except (OSError, ValueError, KeyError) as err:
        print("sph_budget.py: %s" % err, file=sys.stderr)
        return 2
    print("window %.3f-%.3f s, wave energy E_w = %.4g J/m, energy change %.4g J/m"
          % (out["window"][0], out["window"][1], out["wave_energy"], out["energy_change"]))
    print("%-16s %12s %14s %14s" % ("term", "power W/m", "gamma 1/s", "dE/E_w per T"))
    for r in out["rows"]:
        print("%-16s %12.4e %14.5f %14.5f" % (r["term"], r["power"], r["decay_rate"], r["per_period"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
