#!/usr/bin/python3
"""The coupling region's settings against what they cost the wave (docs/coupling_guide.md).

  coupling_study.py OUT_DIR [--hywave build/hywave] [--jobs 2] [--only NAME,...] [--dx 0.02]
  coupling_study.py OUT_DIR --report [--png FILE] [--json FILE] [--pressure]

One flume, one setting changed at a time around a base: depth d = 0.4 m, linear waves of
height H and period T generated in the FNPF over 0-2.5 m; the coupling region [L_a, L_b]
from L_a = 4 m, of length c_L L (L the linear wavelength); the SPH from L_a on, with a
sponge from x_s = L_b + max(3 m, 2 T c_g) over max(2 m, L) and a wall at its end, dx =
0.02 m, Gaussian kernel, every other setting at its default; the FNPF from 0 m to the SPH's
end, with an absorbing zone from L_b + 1 m. The same flume without the SPH, its absorbing
zone from x_s, is the reference. The base: H = 0.06 m, T = 1.2 s (kh = 1.30, H/L = 0.031),
c_L = 1.0, coupling.beta = 3.5.

Per run (c_g the group velocity):
  - the downstream error, over [t_a, t_a + 4 T], t_a = T + x_3 / c_g + 2 T (x_3 the last
    downstream gauge: the steady wave has reached it): the first harmonic's amplitude a_1
    and phase at three SPH gauges 0.5, 1.0 and 1.5 m past L_b (least squares of mean +
    cos, sin at omega and 2 omega), against the reference's at the same points: mean
    (a_1 - a_1,ref) / a_1,ref in %, and the mean phase lag in degrees;
  - the reflection: K_r of Mansard & Funke's split (reflection.py), of the first harmonic
    (0.8-1.2 / T), of three FNPF gauges before the region, at L_a - 1.0, L_a - 0.8 and L_a - 0.45 m, over the window between
    the arrival of what L_b reflects (plus a period) and that of what the sponge reflects:
    [T + (2 L_b - x_r3) / c_g + T, T + (2 x_s - x_r1) / c_g]; the reference's over the
    same window (the generation zone's and the numerics' own);
  - the interface noise: open_interfaces.py's band noise at L_a and L_b against the
    interior band at L_b + 1 m, mean over the snapshots (four per period) from t_a on.

The runs go into OUT_DIR/<name>/ (coupled) and OUT_DIR/ref_<name>/ (reference), each
restartable: a run whose summary.json says completed is not run again. --report gathers
the metrics of every completed run into a table (and --json, --png).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import open_interfaces  # noqa: E402
import reflection  # noqa: E402
import runio  # noqa: E402
import wavemetrics  # noqa: E402

G = 9.81
DEPTH = 0.4
BASE = {"H": 0.06, "T": 1.2, "cL": 1.0, "beta": 3.5}
# one factor at a time around the base
STUDY = [
    ("base", {}),
    ("length_0.25", {"cL": 0.25}),
    ("length_0.5", {"cL": 0.5}),
    ("length_0.75", {"cL": 0.75}),
    ("length_1.5", {"cL": 1.5}),
    ("beta_2", {"beta": 2.0}),
    ("beta_5", {"beta": 5.0}),
    ("steep_0.03", {"H": 0.03}),
    ("steep_0.09", {"H": 0.09}),
    ("kh_T1.0", {"T": 1.0}),
    ("kh_T1.8", {"T": 1.8}),
    ("kh_T0.8", {"T": 0.8}),
    ("kh_T2.2", {"T": 2.2}),
    ("dx_0.04", {"dx": 0.04}),
    ("dx_0.0125", {"dx": 0.0125}),
]


def wavenumber(T, d=DEPTH):
    return wavemetrics.dispersion_wavenumber(T, d, G)


def group_velocity(T, d=DEPTH):
    k = wavenumber(T, d)
    c = 2 * math.pi / T / k
    return 0.5 * c * (1 + 2 * k * d / math.sinh(2 * k * d))


def snap(x, dx):
    return round(x / dx) * dx


def layout(p, dx):
    """The flume's stations for the parameters p (module docstring)."""
    T = p["T"]
    L, cg = 2 * math.pi / wavenumber(T), group_velocity(T)
    la = 4.0
    lb = la + max(2 * dx, snap(p["cL"] * L, dx))
    # the sponge far enough that the region's reflection is seen for two periods at the
    # gauges before the sponge's own returns
    sponge = snap(lb + max(3.0, 2 * T * cg), dx)
    sph_end = snap(sponge + max(2.0, L), dx)
    down = [lb + 0.5, lb + 1.0, lb + 1.5]
    refl = [la - 1.0, la - 0.8, la - 0.45]
    t_a = T + down[-1] / cg + 2 * T
    t_r0 = T + (2 * lb - refl[-1]) / cg + T
    t_r1 = T + (2 * sponge - refl[0]) / cg
    return {"L": L, "la": la, "lb": lb, "sponge": sponge, "sph_end": sph_end, "down": down, "refl": refl,
            "t_a": t_a, "t_end": max(t_a + 4 * T, t_r1), "reflection_window": (t_r0, t_r1)}


def ref_name(name):
    return "ref_" + name


def case_text(name, p, dx, coupled):
    s = layout(p, dx)
    end = s["sph_end"]
    nx = int(round(end / 0.025)) + 1
    gauges = [("r%d" % i, x) for i, x in enumerate(s["refl"])] + [("d%d" % i, x) for i, x in enumerate(s["down"])]
    absorb = s["lb"] + 1.0 if coupled else s["sponge"]
    lines = [
        "name: %s" % name,
        "water_depth: %g" % DEPTH,
        "tank: {x_min: 0.0, x_max: %.6g}" % end,
        "time: {end: %.4f, dt: %s, cfl: 0.25}" % (s["t_end"], "auto" if coupled else "0.01"),
        "waves: {type: linear, height: %g, period: %g, x_ref: 0.0, ramp_time: %g}" % (p["H"], p["T"], p["T"]),
        "fnpf:",
        "  domains: [{x_min: 0.0, x_max: %.6g, nx: %d, nz: 8, sides: walls}]" % (end, nx),
        "  order: 6",
        "  relaxation_zones:",
        "    - {x_min: 0.0, x_max: 2.5, kind: generate}",
        "    - {x_min: %.6g, x_max: %.6g, kind: absorb}" % (absorb, end),
    ]
    if coupled:
        lines += [
            "  time_step: 0.01",
            "sph:",
            "  x_min: %.6g" % s["la"],
            "  x_max: %.6g" % end,
            "  dx: %g" % dx,
            "  kernel: gaussian",
            "  damping_zones: [{x_min: %.6g, x_max: %.6g}]" % (s["sponge"], end),
            "coupling:",
            "  source: fnpf",
            "  beta: %g" % p["beta"],
            "  regions: [{x_min: %.6g, x_max: %.6g}]" % (s["la"], s["lb"]),
        ]
    lines.append("gauges: [%s]" % ", ".join("{name: %s, x: %.6g}" % g for g in gauges))
    every = "fields_every: %.6g, " % (p["T"] / 4) if coupled else ""
    lines.append("output: {gauges_every: 0.01, %scheckpoint_wall: 5}" % every)
    return "\n".join(lines) + "\n"


def completed(run):
    try:
        return runio.read_summary(run).get("status") == "completed"
    except (runio.RunDataError, OSError, ValueError):
        return False


def start(hywave, case, run):
    """A run in the background (resumed when it has a checkpoint)."""
    os.makedirs(run, exist_ok=True)
    path = os.path.join(os.path.dirname(run), os.path.basename(run) + ".yaml")
    with open(path, "w") as f:
        f.write(case)
    resume = os.path.exists(os.path.join(run, "checkpoint", "state.bin"))
    cmd = [hywave, "run", path, "--out", run, "--threads", "1", "--quiet"] + (["--resume"] if resume else ["--force"])
    log = open(run + ".log", "a")
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)


def metrics(run, ref, p, dx):
    s = layout(p, dx)
    window = (s["t_a"], s["t_a"] + 4 * p["T"])
    rc, rr = runio.read_gauges(run), runio.read_gauges(ref)
    errs, lags = [], []
    for i in range(3):
        g = "d%d" % i
        a = wavemetrics.first_harmonic_amplitude(rc.t, rc.eta[g], p["T"], window, harmonics=2)
        b = wavemetrics.first_harmonic_amplitude(rr.t, rr.eta[g], p["T"], window, harmonics=2)
        errs.append(100.0 * (abs(a) - abs(b)) / abs(b))
        lags.append(math.degrees(math.remainder(np.angle(a) - np.angle(b), 2 * math.pi)))
    names = ["r0", "r1", "r2"]
    rw = s["reflection_window"]
    band = (0.8 / p["T"], 1.2 / p["T"])  # the first harmonic (the free and bound second ones beat)
    kr = reflection.separate(rc.t, [rc.eta[g] for g in names], s["refl"], DEPTH, rw, p["T"], band)["kr"]
    kr_ref = reflection.separate(rr.t, [rr.eta[g] for g in names], s["refl"], DEPTH, rw, p["T"], band)["kr"]
    h = 1.33 * dx
    table = open_interfaces.period_noise(run, [s["la"], s["lb"]], s["lb"] + 1.0, h, DEPTH, s["t_a"], p["T"])
    v = np.concatenate([v for _, v in table])
    return {"L": s["L"], "kh": wavenumber(p["T"]) * DEPTH, "dx": dx, "H_over_dx": p["H"] / dx, "steepness": p["H"] / s["L"],
            "length_over_L": (s["lb"] - s["la"]) / s["L"], "beta": p["beta"], "H": p["H"], "T": p["T"],
            "error_a1_percent": float(np.mean(errs)), "error_a1_each": errs, "phase_lag_deg": float(np.mean(lags)),
            "kr": kr, "kr_reference": kr_ref, "noise_interior_pa": float(v[:, 0].mean()),
            "noise_la": float(v[:, 1].mean() / v[:, 0].mean()), "noise_lb": float(v[:, 2].mean() / v[:, 0].mean()),
            "window": list(window), "reflection_window": list(rw)}


def interface_pressure(run, p, dx, t0=6.0, bands=((-6, -3), (-3, 0), (0, 3), (3, 6))):
    """The time mean of p - rho0 g (z_top + dx/2 - z) in bands of columns (in dx from L_a),
    over the snapshots from t0 on: z_top the mean of the band's columns' top particles, the
    particles more than 3h from the bed and the surface (docs/coupling_guide.md)."""
    s = layout(p, dx)
    h = 1.33 * dx
    sums = {b: [] for b in bands}
    for path, t in open_interfaces.snapshots(run):
        if t < t0 - 1e-9:
            continue
        d = runio.read_vtu(path)
        x, z, pr, water = d["x"], d["z"], d["p"], d["kind"] != 1
        col = np.floor((x - s["la"]) / dx).astype(int)
        for b in bands:
            tops = [z[water & (col == c)].max() for c in range(*b) if (water & (col == c)).any()]
            if not tops:
                continue
            top = float(np.mean(tops)) + 0.5 * dx
            deep = water & (col >= b[0]) & (col < b[1]) & (z < top - 3 * h) & (z > -DEPTH + 3 * h)
            sums[b].append(float(np.mean(pr[deep] - 1000.0 * G * (top - z[deep]))))
    return {"%d..%d dx" % b: (float(np.mean(v)) if v else float("nan")) for b, v in sums.items()}


def points(only):
    out = []
    for name, change in STUDY:
        if only and name not in only:
            continue
        p = dict(BASE)
        p.update(change)
        out.append((name, p))
    return out


def run_all(a):
    jobs = []
    for name, p in points(a.only):
        ref = os.path.join(a.out, ref_name(name))
        if not completed(ref):
            jobs.append((ref, case_text(ref_name(name), p, p.get("dx", a.dx), False)))
        run = os.path.join(a.out, name)
        if not completed(run):
            jobs.append((run, case_text("coupling_" + name, p, p.get("dx", a.dx), True)))
    running = []
    while jobs or running:
        while jobs and len(running) < a.jobs:
            run, case = jobs.pop(0)
            print("start %s" % run, flush=True)
            running.append((run, start(a.hywave, case, run), time.time()))
        time.sleep(2)
        for item in list(running):
            run, proc, t0 = item
            if proc.poll() is not None:
                print("done %s: exit %d, %.0f s" % (run, proc.returncode, time.time() - t0), flush=True)
                running.remove(item)
    return 0


def report(a):
    rows = []
    for name, p in points(a.only):
        run, ref = os.path.join(a.out, name), os.path.join(a.out, ref_name(name))
        if not (completed(run) and completed(ref)):
            print("%s: not completed" % name)
            continue
        m = metrics(run, ref, p, p.get("dx", a.dx))
        if a.pressure:
            m["interface_pressure_pa"] = interface_pressure(run, p, p.get("dx", a.dx))
        m["name"] = name
        rows.append(m)
    print("| run | kh | H/L | H/dx | length / L | beta | a_1 past L_b | phase | K_r (reference) | noise L_a / L_b |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for m in rows:
        print("| %s | %.2f | %.3f | %.1f | %.2f | %g | %+.2f %% | %+.1f deg | %.2f %% (%.2f %%) | %.1f / %.1f x |"
              % (m["name"], m["kh"], m["steepness"], m["H_over_dx"], m["length_over_L"], m["beta"], m["error_a1_percent"],
                 m["phase_lag_deg"], 100 * m["kr"], 100 * m["kr_reference"], m["noise_la"], m["noise_lb"]))
    if a.pressure:
        print("\ntime-mean p - rho0 g (z_top + dx/2 - z) [Pa] in bands of 3 dx about L_a (t >= 6 s)")
        for m in rows:
            print("%-12s " % m["name"] + "  ".join("%s: %+.1f" % kv for kv in m["interface_pressure_pa"].items()))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    if a.png and rows:
        figure(rows, a.png)
    return 0


def figure(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    def family(*prefixes):
        return lambda m: m["name"] == "base" or m["name"].startswith(prefixes)
    groups = [("length_over_L", "region length / L", family("length_")),
              ("beta", "coupling.beta", family("beta_")),
              ("steepness", "H / L", family("steep_")),
              ("kh", "kh", family("kh_")),
              ("H_over_dx", "H / dx", family("dx_"))]
    fig, axes = plt.subplots(3, len(groups), figsize=(16, 8), sharey="row")
    for c, (key, label, keep) in enumerate(groups):
        sel = sorted((m for m in rows if keep(m)), key=lambda m: m[key])
        xs = [m[key] for m in sel]
        axes[0, c].plot(xs, [m["error_a1_percent"] for m in sel], "o-")
        axes[1, c].plot(xs, [100 * m["kr"] for m in sel], "o-", label="coupled")
        axes[1, c].plot(xs, [100 * m["kr_reference"] for m in sel], "s--", label="FNPF only")
        axes[2, c].plot(xs, [m["noise_la"] for m in sel], "o-", label="L_a")
        axes[2, c].plot(xs, [m["noise_lb"] for m in sel], "s-", label="L_b")
        axes[2, c].set_xlabel(label)
    axes[0, 0].set_ylabel("a_1 past L_b against FNPF only [%]")
    axes[1, 0].set_ylabel("K_r before the region [%]")
    axes[2, 0].set_ylabel("interface noise / interior")
    axes[1, 0].legend()
    axes[2, 0].legend()
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--hywave", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "hywave"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated run names (default: all)")
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--report", action="store_true")
    ap.add_argument("--json", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--pressure", action="store_true", help="with --report: the interface's time-mean pressure")
    a = ap.parse_args()
    a.only = [s for s in a.only.split(",") if s]
    os.makedirs(a.out, exist_ok=True)
    return report(a) if a.report else run_all(a)


if __name__ == "__main__":
    sys.exit(main())
