#!/usr/bin/python3
"""Hydrostatic tank (cases/verification/sph_hydrostatic.yaml): the pressure of the bed
layer carried to the bed, p_i + rho_i g (z_i - z_bed), against rho0 g d, from the last
(or a given) particle field of each run. Prints its mean, smallest and largest deviation
in % of rho0 g d, and the largest within 0.1 d of each side wall (the corners); and the
same against the weakly compressible column's own bed pressure c0^2 rho0 (exp(g d / c0^2)
- 1) = rho0 g d (1 + g d / 2 c0^2 + ...), c0 from summary.json.

usage: sph_hydrostatic.py RUN_DIR [RUN_DIR ...] [--depth D] [--rho0 R] [--g G] [--field N]
"""
import argparse
import glob
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def bed_pressure(run, depth, rho0, g, field=None):
    files = sorted(glob.glob(os.path.join(run, "fields", "sph_*.vtu")))
    if not files:
        raise runio.RunDataError("%s: no fields/sph_*.vtu" % run)
    d = runio.read_vtu(files[-1] if field is None else files[field])
    water = d["kind"] != 1
    z_bed = -depth
    # the start lattice's lowest row is dx/2 above the bed: the bed layer is the water
    # within dx of the bed
    d0 = runio.read_vtu(files[0])
    dx = 2.0 * (d0["z"][d0["kind"] != 1].min() - z_bed)
    layer = water & (d["z"] < z_bed + dx)
    x = d["x"][layer]
    p_bed = d["p"][layer] + d["rho"][layer] * g * (d["z"][layer] - z_bed)
    dev = 100.0 * (p_bed / (rho0 * g * depth) - 1.0)
    order = np.argsort(x)
    return x[order], dev[order]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--depth", type=float, default=0.5)
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--field", type=int, default=None, help="field index (default: the last)")
    a = ap.parse_args()
    for run in a.runs:
        try:
            x, dev = bed_pressure(run, a.depth, a.rho0, a.g, a.field)
        except runio.RunDataError as e:
            print("sph_hydrostatic.py: %s" % e, file=sys.stderr)
            return 2
        corner = (x < x.min() + 0.1 * a.depth) | (x > x.max() - 0.1 * a.depth)
        c0 = json.load(open(os.path.join(run, "summary.json")))["sph"]["c0"]
        ratio = c0 * c0 / (a.g * a.depth) * (np.exp(a.g * a.depth / (c0 * c0)) - 1.0)
        dev_c = 100.0 * ((1.0 + dev / 100.0) / ratio - 1.0)
        print("%s: bed layer %d particles, p_bed - rho0 g d: mean %+.3f %%, %+.3f to %+.3f %%, "
              "corners (within %.2f m of a wall) up to %+.3f %%"
              % (run, len(x), dev.mean(), dev.min(), dev.max(), 0.1 * a.depth,
                 dev[corner][np.argmax(np.abs(dev[corner]))]))
        print("%s: against the compressible column's own (%+.3f %% of rho0 g d): mean %+.3f %%, "
              "%+.3f to %+.3f %%" % (run, 100.0 * (ratio - 1.0), dev_c.mean(), dev_c.min(), dev_c.max()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
