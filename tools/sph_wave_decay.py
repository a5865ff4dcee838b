#!/usr/bin/python3
"""The wave height's decay along an SPH flume (cases/verification/sph_progressive_flume.yaml):
the mean zero-up-crossing height at each gauge over a window, and a least-squares fit of
ln H against x, reported as the percent of H lost per metre.

usage: sph_wave_decay.py RUN [--window 10 14] [--json FILE]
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--window", type=float, nargs=2, default=[10.0, 14.0])
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    try:
        out = decay(a.run, tuple(a.window))
    except (runio.RunDataError, OSError, KeyError) as e:
        print("sph_wave_decay.py: %s" % e, file=sys.stderr)
        return 2
    for x, H in zip(out["x"], out["H"]):
        print("x = %6.2f m  H = %.5f m" % (x, H))
    print("height decay %.3f %% per metre (fit over %d gauges)" % (out["decay_percent_per_m"], len(out["x"])))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
