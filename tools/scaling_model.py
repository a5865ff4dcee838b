#!/usr/bin/python3
"""A model of the SPH's step time over N MPI ranks, from measured runs (docs/parallel.md).

  scaling_model.py SERIAL PARALLEL [--ranks 8 48 256] [--alpha 2e-6] [--beta 5e9] [--json]

SERIAL: a run on one rank and one thread; PARALLEL: the same case on two ranks, one thread
each (its summary.json "mpi" and decomposition.csv). From them:
  c      seconds per particle and advection step on one rank (SERIAL's loop wall time over
         its particle-steps);
  phi    the strips' own cost per owned particle, as a fraction of c (the migration's and
         the halo formation's passes over the particles): the ranks' summed work (wall less
         waits) over c n steps, less 1, less the halo copies' share at kappa;
  kappa  what a halo copy costs its rank, in owned particles: assumed 1 (--kappa; a copy's
         pair lists, renormalisation and density gradient are formed as an owned
         particle's, its momentum and continuity are not: one run does not separate it
         from phi);
  I      the load imbalance, max / mean of the ranks' work per balancing window
         (decomposition.csv, the median over the run);
  R      halo refreshes per advection step (two per acoustic sub-step).
The step time of a strip of N ranks (interior ranks: two neighbours) is modelled as
  T(N) = I c ((1 + phi) n l / L + kappa 2 h)           compute: l the busiest strip's length
       + R 2 (alpha + 48 h / beta)                       refreshes: x, z, u, w, rho, p
       + 2 (alpha + 80 h / beta) + 5 alpha log2 N        halo formation, reductions
with h = W d / dx^2 the copies on one side (W the halo width, d the depth), alpha the
latency and beta the bandwidth of the network (assumed: --alpha, --beta; a node's shared
memory is faster), and the efficiency E(N) = c n / (N T(N)). Strips narrower than the halo
width W are not allowed (sph/decomposition.hpp), and the cuts keep out of an open end's
open zone and fits, the end walls, and the OWC's walls and chamber: the end ranks hold
those lengths whatever N, and the busiest rank sets the step.
The cases modelled: the paper's case 1 (SPH 15-40 m, d = 0.66 m, dx = 0.01, Gaussian kernel)
and the OWC (cases/paper/owc_coupled.yaml: SPH 18-27 m, d = 0.6 m, dx = 0.008, 84 256
particles), each with its own halo width 3 x 3h + 0.3 h (h = 1.33 dx, a flat bed).
"""

import argparse
import json
import math
import sys

import numpy as np


def load(run):
    try:
        with open(f"{run}/summary.json") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"scaling_model.py: cannot read {run}/summary.json: {e}")


def measured(serial, parallel, kappa):
    s, p = load(serial), load(parallel)
    if s["mpi"]["ranks"] != 1 or p["mpi"]["ranks"] < 2 or "per_rank" not in p["mpi"]:
        sys.exit("scaling_model.py: SERIAL must be a one-rank run and PARALLEL a run on several ranks")
    steps = s["steps"]
    c = s["wall_seconds"] / (s["particles"]["mean"] * steps)
    pr = p["mpi"]["per_rank"]
    try:
        bal = np.loadtxt(f"{parallel}/decomposition.csv", delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        sys.exit(f"scaling_model.py: cannot read {parallel}/decomposition.csv: {e}")
    N = p["mpi"]["ranks"]
    work = bal[:, N:2 * N]
    parts = bal[:, 2 * N:3 * N]
    imb = work.max(axis=1) / work.mean(axis=1)
    I = float(np.median(imb[1:])) if len(imb) > 1 else float(imb[0])
    # the ranks' summed work against the serial run's, less the halo copies' share
    wall = p["wall_seconds"]
    n = p["particles"]["mean"]
    work = sum(wall - w for w in pr["wait_seconds"])
    phi = work / (c * n * p["steps"]) - 1.0 - kappa * sum(pr["halo_copies_mean"]) / n
    return {
        "c": c,
        "phi": phi,
        "kappa": kappa,
        "imbalance": I,
        "refreshes_per_step": float(np.mean(pr["refreshes_per_step"])),
        "wait_share": [pr["wait_seconds"][r] / wall for r in range(N)],
        "speedup_measured": s["wall_seconds"] / wall * (p["steps"] / steps),
        "halo_copies": pr["halo_copies_mean"],
        "refresh_bytes_per_step": pr["refresh_bytes_per_step"],
        "messages_per_step": pr["messages_per_step"],
    }


# forced: the lengths at the two ends that the cuts keep out of (an open end's open zone and
# interface fits, an end wall, the OWC's walls and chamber: Flume::distribute), whose
# particles their end ranks hold whatever N
CASES = {
    "case 1 (dx 0.01)": {"L": 25.0, "d": 0.66, "dx": 0.01, "n": 25.0 * 0.66 / 0.01**2, "forced": [0.32, 0.20]},
    "OWC (dx 0.008)": {"L": 9.0, "d": 0.6, "dx": 0.008, "n": 84256, "forced": [0.26, 1.04]},
}


def model(m, case, N, alpha, beta):
    h_len = 1.33 * case["dx"]
    W = 3 * 3 * h_len + 0.3 * h_len  # three Gaussian supports and the skin (a flat bed)
    L, (a, b) = case["L"], case["forced"]
    if N > 1 and (L - a - b) / max(N - 2, 1) < W:
        return {"N": N, "possible": False, "strip": L / N, "halo_width": W}
    side = W * case["d"] / case["dx"] ** 2 if N > 1 else 0.0
    n = case["n"]
    # the busiest rank: an end rank holds at least its forced length
    busiest = max(L / N, a, b) if N > 2 else L / N
    compute = m["imbalance"] * m["c"] * ((1 + m["phi"]) * n * busiest / L + m["kappa"] * 2 * side) if N > 1 else m["c"] * n
    refresh = m["refreshes_per_step"] * 2 * (alpha + 48 * side / beta) if N > 1 else 0.0
    other = (2 * (alpha + 80 * side / beta) + 5 * alpha * math.log2(N)) if N > 1 else 0.0
    T = compute + refresh + other
    return {"N": N, "possible": True, "strip": case["L"] / N, "halo_width": W, "halo_per_side": side,
            "step_seconds": T, "compute": compute, "communication": refresh + other,
            "efficiency": m["c"] * n / (N * T), "busiest_strip": busiest}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("serial")
    ap.add_argument("parallel")
    ap.add_argument("--ranks", type=int, nargs="+", default=[8, 48, 256])
    ap.add_argument("--alpha", type=float, default=2e-6, help="latency [s] (InfiniBand: 1-2 us)")
    ap.add_argument("--beta", type=float, default=5e9, help="bandwidth [B/s] (EDR InfiniBand: 12e9)")
    ap.add_argument("--kappa", type=float, default=1.0, help="a halo copy's cost in owned particles")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    m = measured(a.serial, a.parallel, a.kappa)
    out = {"measured": m, "alpha": a.alpha, "beta": a.beta, "cases": {}}
    for name, case in CASES.items():
        out["cases"][name] = [model(m, case, N, a.alpha, a.beta) for N in [1] + a.ranks]
    if a.json:
        print(json.dumps(out, indent=1))
        return
    print(f"measured: c = {m['c']:.3e} s per particle-step, phi = {m['phi']:.3f} (kappa = {m['kappa']:.2f} assumed), imbalance = "
          f"{m['imbalance']:.3f}, {m['refreshes_per_step']:.1f} refreshes per step, waits "
          + ", ".join(f"{100 * w:.1f} %" for w in m["wait_share"])
          + f" of the loop, speed-up {m['speedup_measured']:.2f}")
    print(f"assumed: latency {a.alpha * 1e6:.1f} us, bandwidth {a.beta / 1e9:.1f} GB/s")
    for name, rows in out["cases"].items():
        c = CASES[name]
        print(f"{name}: {c['n']:.0f} particles, halo width {rows[0]['halo_width']:.3f} m, ends kept whole "
              f"{c['forced'][0]:.2f} and {c['forced'][1]:.2f} m of {c['L']:.0f} m")
        for r in rows[1:]:
            if not r["possible"]:
                print(f"  N = {r['N']:4d}: strips {r['strip']:.3f} m narrower than the halo: not possible")
                continue
            print(f"  N = {r['N']:4d}: strip {r['strip']:.3f} m (busiest {r['busiest_strip']:.3f} m), "
                  f"{r['halo_per_side']:.0f} copies per side, step "
                  f"{1e3 * r['step_seconds']:.2f} ms ({1e3 * r['communication']:.3f} ms messages), "
                  f"efficiency {100 * r['efficiency']:.0f} %")


if __name__ == "__main__":
    main()
