#!/usr/bin/python3
"""Fixed structure in still water (cases/verification/sph_submerged_body.yaml): the force
on the body from structures.csv, averaged over the second half of the record, against the
buoyancy g * (mass of the water it displaces). The displaced water is the weakly
compressible column's, rho0 exp(g (0 - z) / c0^2) below z = 0 (c0 from summary.json);
rho0 g A is printed beside it. Also the water particles found inside the body in the last
field (fields/sph_*.vtu). With --standing the body stands on the bed
(cases/verification/sph_standing_wall.yaml): no water presses on its edges along the bed
(those at its lowest z), so the expected fz is the buoyancy less the column's pressure
there times their length, p_bed = c0^2 rho0 (exp(g (0 - z_bed) / c0^2) - 1).

usage: sph_structure.py RUN_DIR --polygon "x,z x,z ..." [--name NAME] [--standing]
                        [--rho0 1000] [--g 9.81]
"""
import argparse
import glob
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def inside(poly, x, z):
    """Crossing-number test of the points (x, z) against the closed polygon."""
    res = np.zeros(x.shape, dtype=bool)
    n = len(poly)
    for k in range(n):
        (x1, z1), (x2, z2) = poly[k], poly[(k + 1) % n]
        crosses = (z1 > z) != (z2 > z)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = (x2 - x1) * (z - z1) / (z2 - z1) + x1
        res ^= crosses & (x < xc)
    return res


def displaced_mass(poly, rho0, g, c0, cells=800):
    """The mass of the column's water over the polygon's part below z = 0 (midpoint rule)."""
    xs = [p[0] for p in poly]
    zs = [p[1] for p in poly]
    x = np.linspace(min(xs), max(xs), cells + 1)
    z = np.linspace(min(zs), min(max(zs), 0.0), cells + 1)
    xm, zm = np.meshgrid(0.5 * (x[1:] + x[:-1]), 0.5 * (z[1:] + z[:-1]))
    dA = (x[1] - x[0]) * (z[1] - z[0])
    w = inside(poly, xm.ravel(), zm.ravel())
    rho = rho0 * np.exp(g * (0.0 - zm.ravel()) / c0 ** 2)
    return float(np.sum(rho[w]) * dA), float(np.sum(w) * dA)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--polygon", required=True, help='"x,z x,z ...", counter-clockwise')
    ap.add_argument("--name", default=None, help="the structure (default: the first)")
    ap.add_argument("--standing", action="store_true", help="the body stands on the bed")
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    a = ap.parse_args()
    poly = [tuple(float(v) for v in p.split(",")) for p in a.polygon.split()]
    try:
        rec = runio.read_gauge_csv(os.path.join(a.run, "structures.csv"))
        name = a.name or rec.names[0].rsplit(".", 1)[0]
        series = {k: rec["%s.%s" % (name, k)] for k in ("fx", "fz", "my")}
        c0 = json.load(open(os.path.join(a.run, "summary.json")))["sph"]["c0"]
    except (runio.RunDataError, ValueError, KeyError, OSError) as e:
        print("sph_structure.py: %s" % e, file=sys.stderr)
        return 2
    t = rec.t
    late = t >= 0.5 * t[-1]
    mass, area = displaced_mass(poly, a.rho0, a.g, c0)
    B = a.g * mass
    if a.standing:
        z_bed = min(p[1] for p in poly)
        foot = sum(abs(poly[(k + 1) % len(poly)][0] - poly[k][0]) for k in range(len(poly))
                   if poly[k][1] == z_bed and poly[(k + 1) % len(poly)][1] == z_bed)
        p_bed = c0 ** 2 * a.rho0 * (np.exp(a.g * (0.0 - z_bed) / c0 ** 2) - 1.0)
        print("%s: stands on the bed (z = %g m) along %.4f m: buoyancy %.3f N/m less p_bed %.1f Pa times it"
              % (name, z_bed, foot, B, p_bed))
        B -= p_bed * foot
    fx, fz, my = (series[k][late] for k in ("fx", "fz", "my"))
    print("%s: buoyancy g m = %.3f N/m (rho0 g A = %.3f N/m, A = %.5f m^2)"
          % (name, B, a.rho0 * a.g * area, area))
    print("%s: over t = %.2f-%.2f s: fz %.3f N/m against %.3f (%+.3f %%; std %.3f), "
          "fx %.4f N/m (%.3f %%), my %.5f N m/m"
          % (name, t[late][0], t[-1], fz.mean(), B, 100.0 * (fz.mean() / B - 1.0), fz.std(),
             fx.mean(), 100.0 * abs(fx.mean()) / B, my.mean()))
    files = sorted(glob.glob(os.path.join(a.run, "fields", "sph_*.vtu")))
    if files:
        d = runio.read_vtu(files[-1])
        water = d["kind"] != 1
        n_in = int(np.sum(inside(poly, d["x"][water], d["z"][water])))
        print("%s: water particles inside the body in %s: %d" % (name, os.path.basename(files[-1]), n_in))
    return 0


if __name__ == "__main__":
    sys.exit(main())
