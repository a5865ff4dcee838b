#!/usr/bin/python3
"""Smoothness at the open boundary's interfaces (the paper's Figs. 9-10).

  open_interfaces.py RUN_DIR --interfaces X1,X2[,...] --interior X --h H [--depth D]
                     [--time T] [--png FILE] [--json]
  open_interfaces.py RUN_DIR ... --periods T0,T

Pressure noise of a particle: p_i minus its kernel average with the hydrostatic carry,
  <p>_i = sum_j W_ij V_j (p_j + rho_j g (z_j - z_i)) / sum_j W_ij V_j    (j != i, water),
with the Gaussian kernel of the run's h (support 3h): zero for a smooth (locally linear)
field, so it measures the particle-to-particle disorder. The noise of a band is the RMS over
the water particles with |x - X| < 3h and more than 3h from the bed and the surface; it is
also given for the band's open particles (set by the boundary from the MLS nodes) and its
integrated ones (fluid and relaxation: what the solver moves) apart.
The script prints each interface band's noise and its ratio to the interior band at
--interior, from the snapshot nearest to --time (default: the last), and with --png draws
p - p_hydrostatic, u and w around each interface (kind boundaries marked).
With --periods T0,T it reads every snapshot from T0 on instead and prints, per wave period
T, each band's peak and mean noise over the period's snapshots (the noise is phase-locked:
one snapshot per period sees one phase; write fields a few times per period).
"""
import argparse
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402

G = 9.81


def fields_and_times(run):
    """The run's fields/sph_*.vtu in order, and the times sph.pvd gives them (empty
    without sph.pvd)."""
    files = sorted(glob.glob(os.path.join(run, "fields", "sph_*.vtu")))
    if not files:
        raise runio.RunDataError("%s: no fields/sph_*.vtu" % run)
    pvd = os.path.join(run, "fields", "sph.pvd")
    times = [float(t) for t in re.findall(r'timestep="([^"]+)"', open(pvd).read())] if os.path.exists(pvd) else []
    return files, times


def snapshot(run, time):
    files, times = fields_and_times(run)
    if time is None or not times or len(times) != len(files):
        return files[-1], (times[-1] if times else float("nan"))
    k = int(np.argmin(np.abs(np.array(times) - time)))
    return files[k], times[k]


OPEN = 2  # sph::Kind::open: set by the boundary, not integrated


def band_noise(d, x0, h, depth, kinds="all"):
    """RMS pressure noise of the band's particles: kinds "all", "open" (the open zone's,
    set from the MLS nodes) or "integrated" (fluid and relaxation, which the solver moves)."""
    water = d["kind"] != 1
    x, z, p, rho = d["x"][water], d["z"][water], d["p"][water], d["rho"][water]
    kind = d["kind"][water]
    vol = np.ones_like(rho)  # V_j = m_j / rho_j: dx^2 within the 1 % compression
    sup = 3.0 * h
    top = np.max(z[np.abs(x - x0) < sup]) if np.any(np.abs(x - x0) < sup) else 0.0
    in_band = (np.abs(x - x0) < sup) & (z > -depth + sup) & (z < top - sup)
    if kinds == "open":
        in_band &= kind == OPEN
    elif kinds == "integrated":
        in_band &= kind != OPEN
    band = np.nonzero(in_band)[0]
    near = np.nonzero(np.abs(x - x0) < 2 * sup)[0]
    noise = []
    for i in band:
        j = near[near != i]
        r2 = (x[j] - x[i]) ** 2 + (z[j] - z[i]) ** 2
        k = r2 < sup * sup
        w = (np.exp(-r2[k] / (h * h)) - np.exp(-9.0)) * vol[j][k]
        avg = np.sum(w * (p[j][k] + rho[j][k] * G * (z[j][k] - z[i]))) / np.sum(w)
        noise.append(p[i] - avg)
    noise = np.array(noise)
    return float(np.sqrt(np.mean(noise ** 2))) if noise.size else float("nan"), int(noise.size)


def snapshots(run):
    """All (path, time) of the run's fields, in order."""
    files, times = fields_and_times(run)
    if len(times) != len(files):
        raise runio.RunDataError("%s: fields/sph.pvd does not list every fields/sph_*.vtu" % run)
    return list(zip(files, times))


def period_noise(run, xs, interior, h, depth, t0, period):
    """Band noise of every snapshot from t0 on, by wave period: a list of (t_start, array
    of shape (snapshots, 1 + len(xs))), the interior's column first."""
    rows = {}
    for path, t in snapshots(run):
        if t < t0 - 1e-6:
            continue
        k = int(np.floor((t - t0) / period + 1e-6))
        d = runio.read_vtu(path)
        rows.setdefault(k, []).append([band_noise(d, x, h, depth)[0] for x in [interior] + xs])
    if not rows:
        raise runio.RunDataError("%s: no snapshot from t = %g s on" % (run, t0))
    return [(t0 + k * period, np.array(rows[k])) for k in sorted(rows)]


def print_period_table(table, xs, interior, t0, period):
    print("band noise per period T = %g s from t = %g s: peak / mean [Pa] (snapshots)" % (period, t0))
    print("%-20s" % "period" + "".join("%18s" % ("interior %g" % interior if c == 0 else "x = %g" % x)
                                       for c, x in enumerate([interior] + xs)))
    for ts, v in table:
        print("%-20s" % ("%.2f-%.2f s (%d)" % (ts, ts + period, len(v)))
              + "".join("%18s" % ("%.1f / %.1f" % (v[:, c].max(), v[:, c].mean())) for c in range(v.shape[1])))
    v = np.concatenate([v for _, v in table])
    print("%-20s" % "all" + "".join("%18s" % ("%.1f / %.2f" % (v[:, c].max(), v[:, c].mean()))
                                    for c in range(v.shape[1])))
    print("mean ratio to the interior: " + ", ".join("x = %g: %.2f" % (x, v[:, c + 1].mean() / v[:, 0].mean())
                                                     for c, x in enumerate(xs)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--interfaces", required=True)
    ap.add_argument("--interior", type=float, required=True)
    ap.add_argument("--h", type=float, required=True)
    ap.add_argument("--depth", type=float, default=0.66)
    ap.add_argument("--time", type=float)
    ap.add_argument("--png")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--periods", help="T0,T: per-period peak and mean from T0 (all snapshots)")
    a = ap.parse_args()
    if a.periods:
        try:
            t0, period = runio.parse_list(a.periods, float)
            if not period > 0:
                raise ValueError("--periods T0,T: T must be positive")
            xs = runio.parse_list(a.interfaces, float)
            table = period_noise(a.run, xs, a.interior, a.h, a.depth, t0, period)
            print_period_table(table, xs, a.interior, t0, period)
        except (OSError, KeyError, ValueError, runio.RunDataError) as err:
            sys.exit("open_interfaces: error: %s" % err)
        return
    try:
        path, t = snapshot(a.run, a.time)
        d = runio.read_vtu(path)
        xs = runio.parse_list(a.interfaces, float)
        ref, nref = band_noise(d, a.interior, a.h, a.depth)
        res = {"snapshot": path, "time": t, "interior": {"x": a.interior, "rms_Pa": ref, "n": nref},
               "interfaces": []}
        for x0 in xs:
            v, n = band_noise(d, x0, a.h, a.depth)
            vi, ni = band_noise(d, x0, a.h, a.depth, "integrated")
            vo, no = band_noise(d, x0, a.h, a.depth, "open")
            res["interfaces"].append({"x": x0, "rms_Pa": v, "n": n, "ratio": v / ref,
                                      "integrated": {"rms_Pa": vi, "n": ni, "ratio": vi / ref},
                                      "open": {"rms_Pa": vo, "n": no, "ratio": vo / ref}})
    except (OSError, KeyError, ValueError, runio.RunDataError) as err:
        sys.exit("open_interfaces: error: %s" % err)
    if a.json:
        print(json.dumps(res, indent=2))
    else:
        print("%s (t = %.2f s): interior band at x = %g: pressure noise %.2f Pa (%d particles)"
              % (path, t, a.interior, ref, nref))
        for r in res["interfaces"]:
            print("  interface x = %g: %.2f Pa (%d particles), %.2f x the interior"
                  % (r["x"], r["rms_Pa"], r["n"], r["ratio"]))
            for k in ("integrated", "open"):
                if r[k]["n"]:
                    print("    its %s particles: %.2f Pa (%d), %.2f x" % (k, r[k]["rms_Pa"], r[k]["n"], r[k]["ratio"]))
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        water = d["kind"] != 1
        fig, axes = plt.subplots(3, len(xs), figsize=(5.5 * len(xs), 7.5), squeeze=False)
        fields = [("p - p_hyd [Pa]", d["p"] - 1000.0 * G * (-d["z"])), ("u [m/s]", d["u"]), ("w [m/s]", d["w"])]
        for c, x0 in enumerate(xs):
            sel = water & (np.abs(d["x"] - x0) < 0.6)
            for r, (label, f) in enumerate(fields):
                ax = axes[r][c]
                sc = ax.scatter(d["x"][sel], d["z"][sel], c=f[sel], s=4, cmap="coolwarm")
                ax.axvline(x0, color="k", lw=0.8)
                fig.colorbar(sc, ax=ax, label=label)
                ax.set_aspect("equal")
                if r == 0:
                    ax.set_title("interface x = %g m, t = %.2f s" % (x0, t))
                if r == 2:
                    ax.set_xlabel("x [m]")
                ax.set_ylabel("z [m]")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print("wrote %s" % a.png)


if __name__ == "__main__":
    main()
