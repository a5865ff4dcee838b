#!/usr/bin/python3
"""Checks of a run with open relaxation boundaries, from its outputs.

  open_metrics.py DIR --depth D --dx DX [--current U] [--after T] [--json]

Prints:
  ledger      summary.json mass.relative_error = (final - initial - net_inflow) / initial
  mass drift  largest |M(t) - M(0)| / M(0) of the water in the domain (energy.csv)
  particles   min / max of the particle count (energy.csv)
  max speed   summary.json sph.max_speed (at the end) / sqrt(g d)
  surface     largest |eta| over the gauges after --after (default 1 s), in units of dx
  FNPF        coupled runs (fields/fnpf_*.vtu present): the largest |eta| over the FNPF's
              nodes in every snapshot, and over the gauges named by --fnpf-gauges (those
              the FNPF reads: outside the SPH domain), in m
  profile     with --current U: the time mean of the probes' u over the last quarter of
              the run, each against U, excluding probes named *bed* (the bottom boundary
              layer)
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def read_csv(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    return {k: d[k] for k in d.dtype.names}


def fnpf_snapshot_max(run):
    """Largest |eta| over every FNPF node of every fields/fnpf_*.vtu (all pieces); None
    when the run has no FNPF snapshots."""
    import glob
    files = sorted(glob.glob(os.path.join(run, "fields", "fnpf_*.vtu")))
    if not files:
        return None
    worst = 0.0
    for f in files:
        eta = runio.read_vtu(f).get("eta")
        if eta is None:
            raise runio.RunDataError("%s: no eta point data" % f)
        if eta.size:
            worst = max(worst, float(np.max(np.abs(eta))))
    return worst, len(files)


def metrics(run, depth, dx, current=None, after=1.0, g=9.81, fnpf_gauges=()):
    s = runio.read_summary(run)
    out = {"status": s.get("status"), "simulated_time": s.get("simulated_time")}
    out["ledger_relative_error"] = s["mass"]["relative_error"]
    e = read_csv(os.path.join(run, "energy.csv"))
    if "mass" in e:
        m = e["mass"]
        out["mass_drift"] = float(np.max(np.abs(m - m[0])) / m[0])
        out["particles_min"] = int(e["particles"].min())
        out["particles_max"] = int(e["particles"].max())
    out["max_speed_over_sqrt_gd"] = s["sph"]["max_speed"] / math.sqrt(g * depth)
    rec = runio.read_gauges(run)
    late = rec.t >= after
    eta_max = 0.0
    for name, eta in rec.eta.items():
        v = eta[late]
        v = v[np.isfinite(v)]
        if v.size:
            eta_max = max(eta_max, float(np.max(np.abs(v))))
    out["surface_max_abs_over_dx"] = eta_max / dx
    snap = fnpf_snapshot_max(run)
    if snap is not None:
        out["fnpf_nodes_max_abs_eta"], out["fnpf_snapshots"] = snap
    for name in fnpf_gauges:
        if name not in rec.eta:
            raise ValueError("no gauge %r in %s/gauges.csv" % (name, run))
        out.setdefault("fnpf_gauges_max_abs_eta", {})[name] = float(np.nanmax(np.abs(rec.eta[name])))
    probes = os.path.join(run, "probes.csv")
    if current is not None and os.path.exists(probes):
        with open(probes) as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(probes, delimiter=",", skiprows=1, ndmin=2)
        tp = data[:, 0]
        last = tp >= tp[-1] - 0.25 * (tp[-1] - tp[0])
        prof, worst = {}, 0.0
        for col, name in enumerate(header):
            if not name.endswith(".u"):
                continue
            n = name[:-2]
            u = float(np.nanmean(data[last, col]))
            prof[n] = u
            if "bed" not in n:
                worst = max(worst, abs(u - current) / abs(current))
        out["profile_u"] = prof
        out["profile_max_rel_dev"] = worst
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--depth", type=float, required=True)
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--current", type=float)
    ap.add_argument("--after", type=float, default=1.0)
    ap.add_argument("--fnpf-gauges", default="", help="comma-separated gauges the FNPF reads")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    try:
        m = metrics(a.run, a.depth, a.dx, a.current, a.after,
                    fnpf_gauges=runio.parse_list(a.fnpf_gauges) if a.fnpf_gauges else ())
    except (OSError, KeyError, ValueError, runio.RunDataError) as err:
        sys.exit("open_metrics: error: %s" % err)
    if a.json:
        print(json.dumps(m, indent=2))
        return
    print("run %s: %s to t = %.2f s" % (a.run, m["status"], m["simulated_time"]))
    print("  ledger error        %.2e" % m["ledger_relative_error"])
    if "mass_drift" in m:
        print("  mass drift          %.3f %%" % (100 * m["mass_drift"]))
        print("  particles           %d .. %d" % (m["particles_min"], m["particles_max"]))
    print("  max speed           %.3f %% of sqrt(g d)" % (100 * m["max_speed_over_sqrt_gd"]))
    print("  surface max |eta|   %.3f dx (after t = %g s)" % (m["surface_max_abs_over_dx"], a.after))
    if "fnpf_nodes_max_abs_eta" in m:
        print("  FNPF max |eta|      %.2e m (all nodes, %d snapshots)"
              % (m["fnpf_nodes_max_abs_eta"], m["fnpf_snapshots"]))
    for n, v in m.get("fnpf_gauges_max_abs_eta", {}).items():
        print("  FNPF gauge %-8s %.2e m (whole record)" % (n, v))
    if "profile_u" in m:
        for n, u in m["profile_u"].items():
            print("  u at %-12s %.4f m/s" % (n, u))
        print("  profile deviation   %.2f %% of U (bed probe excluded)" % (100 * m["profile_max_rel_dev"]))


if __name__ == "__main__":
    main()
