#!/usr/bin/python3
"""Pneumatic chamber at a constant pressure (cases/verification/sph_chamber_constant.yaml):
the level outside (a gauge) minus the chamber's mean level (chamber.csv), averaged over
the second half of the run, against P / (rho g), P the chamber's pressure at the end.

usage: sph_chamber.py RUN_DIR [--outside GAUGE] [--chamber NAME] [--rho0 1000] [--g 9.81]
       [--from T]  (average from t = T instead of the second half)
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--outside", default="outside")
    ap.add_argument("--chamber", default=None, help="default: the first")
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--from", dest="t_from", type=float, default=None)
    a = ap.parse_args()
    try:
        rec = runio.read_gauges(a.run)
        out = rec[a.outside]
        ch = runio.read_gauge_csv(os.path.join(a.run, "chamber.csv"))
        name = a.chamber or ch.names[0].rsplit(".", 1)[0]
        level = ch[name + ".level"]
        pressure = ch[name + ".pressure"]
    except runio.RunDataError as e:
        print("sph_chamber.py: %s" % e, file=sys.stderr)
        return 2
    t = rec.t
    if len(t) != len(ch.t) or np.max(np.abs(t - ch.t)) > 1e-9:
        print("sph_chamber.py: gauges.csv and chamber.csv have other times", file=sys.stderr)
        return 2
    t0 = a.t_from if a.t_from is not None else 0.5 * t[-1]
    w = t >= t0
    diff = out[w] - level[w]
    target = pressure[-1] / (a.rho0 * a.g)
    print("%s: P = %.1f Pa, P/(rho g) = %.5f m" % (name, pressure[-1], target))
    print("%s: over t = %.2f-%.2f s: outside - chamber level = %.5f m (%+.2f %% of P/(rho g); "
          "std %.5f m), outside %+.5f m, chamber %+.5f m"
          % (name, t[w][0], t[-1], diff.mean(), 100.0 * (diff.mean() / target - 1.0), diff.std(),
             out[w].mean(), level[w].mean()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
