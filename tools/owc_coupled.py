#!/usr/bin/python3
"""The coupled OWC run (cases/paper/owc_coupled.yaml): the paper's Figs. 22, 23 and 25.

  owc_coupled.py RUN [--without RUN_OFF] [--window T0 T1] [--period T] [--field-time 22]
                 [--png PREFIX] [--json]

From RUN (coupling.surface_particles: true, the default):
  * the chamber's level (chamber.csv <chamber>.level, and the gauges inside it) and its air
    pressure: mean, and the mean wave height (crest minus trough) per period over the
    window (Fig. 22);
  * the PTO's mean power p_c q over the window;
  * the forces on each structure (structures.csv): mean and largest |fx|, |fz|;
  * the SPH's mass ledger (sph_ledger.csv): the largest residual of
    mass = mass_0 + mass_in - mass_out, and the relaxation zone's surface particles' share;
  * with --png: PREFIX_fig22.png (levels and pressure), PREFIX_forces.png, and
    PREFIX_fig23.png (p - p_hydrostatic, u, w of the snapshot nearest --field-time).
With --without RUN_OFF (the same case with coupling.surface_particles: false): the paper's
E_m and E_M, eqs. (37)-(38),
  E_m = (m_with - m_without) / m_with,   E_M = (M_with - M_without) / M_with,
with m the SPH water's mass and M its horizontal momentum (sph_ledger.csv), their values
at the largest |E_m| and |E_M| (the paper: -0.69 % and -3.88 %, both at 29.69 s), and
PREFIX_fig25.png. E_M divides by a momentum that passes through zero with the waves: the
largest |M_with - M_without| over the largest |M_with| is given beside it.
Exit status 2 on missing or malformed run data.
"""

import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def read_csv(run, name):
    """DIR/name as a dict of columns (header names)."""
    path = os.path.join(run, name)
    if not os.path.isfile(path):
        raise runio.RunDataError("%s: file not found" % path)
    with open(path) as f:
        cols = [c.strip() for c in f.readline().strip().split(",")]
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as e:
        raise runio.RunDataError("%s: cannot parse numbers (%s)" % (path, e))
    if data.shape[0] == 0 or data.shape[1] != len(cols):
        raise runio.RunDataError("%s: no rows, or rows that do not match the header" % path)
    return {c: data[:, i] for i, c in enumerate(cols)}


def wave_height(t, y, t0, t1, period):
    """Mean crest-to-trough height over the whole periods of [t0, t1]."""
    n = int((t1 - t0) / period + 1e-9)
    if n < 1:
        raise runio.RunDataError("window [%g, %g] s holds no whole period of %g s" % (t0, t1, period))
    hs = []
    for k in range(n):
        m = (t >= t0 + k * period) & (t < t0 + (k + 1) * period)
        if m.sum() > 2:
            hs.append(y[m].max() - y[m].min())
    return float(np.mean(hs)), n


def analyse(run, window, period):
    out = {"run": run}
    ch = read_csv(run, "chamber.csv")
    t = ch["t"]
    names = sorted({c.split(".")[0] for c in ch if c != "t"})
    win = (t >= window[0]) & (t <= window[1])
    if win.sum() < 3:
        raise runio.RunDataError("%s: chamber.csv has no rows in the window %s (ends at t = %g s)"
                                 % (run, window, t[-1]))
    for n in names:
        lv, p, pw = ch[n + ".level"], ch[n + ".pressure"], ch[n + ".power"]
        H, nper = wave_height(t, lv, window[0], window[1], period)
        Hp, _ = wave_height(t, p, window[0], window[1], period)
        out[n] = {"level_mean": float(lv[win].mean()), "level_height": H,
                  "pressure_mean": float(p[win].mean()), "pressure_range": Hp,
                  "power_mean": float(pw[win].mean()), "periods": nper}
    g = runio.read_gauges(run)
    gw = (g.t >= window[0]) & (g.t <= window[1])
    out["gauges"] = {}
    for n in g.names:
        y = g[n]
        if np.isnan(y[gw]).any():
            continue
        out["gauges"][n] = wave_height(g.t, y, window[0], window[1], period)[0]
    st = read_csv(run, "structures.csv")
    sw = (st["t"] >= window[0]) & (st["t"] <= window[1])
    out["structures"] = {}
    for b in sorted({c.split(".")[0] for c in st if c != "t"}):
        fx, fz = st[b + ".fx"], st[b + ".fz"]
        out["structures"][b] = {"fx_mean": float(fx[sw].mean()), "fx_max": float(np.abs(fx[sw]).max()),
                                "fz_mean": float(fz[sw].mean()), "fz_max": float(np.abs(fz[sw]).max())}
    lg = read_csv(run, "sph_ledger.csv")
    out["ledger"] = {"residual_max": float(np.abs(lg["residual"]).max()),
                     "mass_0": float(lg["mass"][0] - lg["mass_in"][0] + lg["mass_out"][0]),
                     "mass_in": float(lg["mass_in"][-1]), "mass_out": float(lg["mass_out"][-1]),
                     "surface_mass_in": float(lg["surface_mass_in"][-1]),
                     "surface_mass_out": float(lg["surface_mass_out"][-1])}
    s = runio.read_summary(run)
    out["wall_seconds"] = s.get("wall_seconds")
    out["threads"] = s.get("threads")
    return out, ch, g, st, lg


def compare(lg_on, lg_off):
    """E_m, E_M (37)-(38) on the common times."""
    t = lg_on["t"]
    n = min(len(t), len(lg_off["t"]))
    if n < 2 or np.abs(t[:n] - lg_off["t"][:n]).max() > 1e-6:
        raise runio.RunDataError("the two runs' sph_ledger.csv rows are not at the same times")
    t = t[:n]
    m1, m0 = lg_on["mass"][:n], lg_off["mass"][:n]
    M1, M0 = lg_on["momentum_x"][:n], lg_off["momentum_x"][:n]
    Em = (m1 - m0) / m1
    with np.errstate(divide="ignore", invalid="ignore"):
        EM = (M1 - M0) / M1
    im = int(np.argmax(np.abs(Em)))
    iM = int(np.nanargmax(np.abs(np.where(np.isfinite(EM), EM, 0))))
    return {"t": t, "Em": Em, "EM": EM,
            "Em_extreme": float(Em[im]), "Em_time": float(t[im]),
            "EM_extreme": float(EM[iM]), "EM_time": float(t[iM]),
            "dM_over_Mmax": float(np.abs(M1 - M0).max() / np.abs(M1).max())}


def plot(prefix, run, ch, g, st, cmp_, lg_on, lg_off, field_time):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = sorted({c.split(".")[0] for c in ch if c != "t"})
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for n in names:
        ax[0].plot(ch["t"], ch[n + ".level"], "k", lw=1.2, label=n + " level (chamber mean)")
        ax[1].plot(ch["t"], ch[n + ".pressure"], "k", lw=1.2)
    for gn, style in (("ru1", "C0--"), ("ru2", "C1:")):
        if gn in g:
            ax[0].plot(g.t, g[gn], style, lw=1, label=gn)
    ax[0].set_ylabel("surface in the chamber [m]")
    ax[0].legend(fontsize=8, loc="upper left")
    ax[1].set_ylabel("air pressure p_c [Pa]")
    ax[1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(prefix + "_fig22.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for b in sorted({c.split(".")[0] for c in st if c != "t"}):
        ax[0].plot(st["t"], st[b + ".fx"], lw=1, label=b)
        ax[1].plot(st["t"], st[b + ".fz"], lw=1, label=b)
    ax[0].set_ylabel("fx [N/m]")
    ax[1].set_ylabel("fz [N/m]")
    ax[1].set_xlabel("t [s]")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "_forces.png", dpi=120)
    plt.close(fig)

    files = sorted(f for f in os.listdir(os.path.join(run, "fields")) if f.startswith("sph_") and f.endswith(".vtu"))
    times = pvd_times(run)
    if files and times:
        k = int(np.argmin([abs(tt - field_time) for tt in times[:len(files)]]))
        d = runio.read_vtu(os.path.join(run, "fields", files[k]))
        water = d["kind"] != 1  # all but the ghosts (sph::Kind)
        x, z = d["x"][water], d["z"][water]
        ph = d["p"][water] - 1000.0 * 9.81 * (-z)
        fig, ax = plt.subplots(3, 1, figsize=(11, 6.5), sharex=True)
        for a, v, lab, cm in ((ax[0], ph, "p + rho0 g z [Pa]", "RdBu_r"), (ax[1], d["u"][water], "u [m/s]", "RdBu_r"),
                              (ax[2], d["w"][water], "w [m/s]", "RdBu_r")):
            lim = np.percentile(np.abs(v), 99)
            sc = a.scatter(x, z, c=v, s=0.6, cmap=cm, vmin=-lim, vmax=lim, rasterized=True)
            fig.colorbar(sc, ax=a, label=lab, pad=0.01)
            a.set_ylabel("z [m]")
            for xi in (18.0, 20.5):
                a.axvline(xi, color="k", lw=0.5, ls="--")
        ax[0].set_title("t = %.2f s (dashed: the coupling region)" % times[k])
        ax[2].set_xlabel("x [m]")
        fig.tight_layout()
        fig.savefig(prefix + "_fig23.png", dpi=120)
        plt.close(fig)

    if cmp_ is not None:
        fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        n = len(cmp_["t"])
        ax[0].plot(lg_on["t"][:n], lg_on["mass"][:n], label="with surface particles")
        ax[0].plot(lg_off["t"][:n], lg_off["mass"][:n], "--", label="without")
        ax[0].set_ylabel("m_all [kg/m]")
        ax[0].legend(fontsize=8)
        ax[1].plot(lg_on["t"][:n], lg_on["momentum_x"][:n])
        ax[1].plot(lg_off["t"][:n], lg_off["momentum_x"][:n], "--")
        ax[1].set_ylabel("M_all [kg m/s per m]")
        ax[2].plot(cmp_["t"], 100 * cmp_["Em"], label="E_m")
        ax[2].set_ylabel("E_m [%]")
        ax[2].set_xlabel("t [s]")
        fig.tight_layout()
        fig.savefig(prefix + "_fig25.png", dpi=120)
        plt.close(fig)


def pvd_times(run):
    import re
    path = os.path.join(run, "fields", "sph.pvd")
    if not os.path.isfile(path):
        return []
    return [float(m) for m in re.findall(r'timestep="([^"]+)"', open(path).read())]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--without", help="the run with coupling.surface_particles: false")
    ap.add_argument("--window", nargs=2, type=float, default=[19.8, 30.0])
    ap.add_argument("--period", type=float, default=None, help="wave period (default: summary.json)")
    ap.add_argument("--field-time", type=float, default=22.0)
    ap.add_argument("--png")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    try:
        period = a.period
        if period is None:
            period = runio.read_summary(a.run).get("waves", {}).get("period")
        if not period:
            raise runio.RunDataError("%s: no wave period in summary.json: give --period" % a.run)
        res, ch, g, st, lg = analyse(a.run, a.window, period)
        cmp_, lg_off = None, None
        if a.without:
            res_off, _, _, _, lg_off = analyse(a.without, a.window, period)
            cmp_ = compare(lg, lg_off)
            res["without"] = res_off
            res["E"] = {k: v for k, v in cmp_.items() if not isinstance(v, np.ndarray)}
        if a.png:
            plot(a.png, a.run, ch, g, st, cmp_, lg, lg_off, a.field_time)
    except runio.RunDataError as e:
        print("owc_coupled.py: %s" % e, file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps(res, indent=1))
        return 0
    print("window %.2f-%.2f s, period %.3g s" % (a.window[0], a.window[1], period))
    for r in [res] + ([res["without"]] if a.without else []):
        print("run %s (wall %s s, threads %s)" % (r["run"], r["wall_seconds"], r["threads"]))
        for k, v in r.items():
            if isinstance(v, dict) and "level_height" in v:
                print("  chamber %s: level mean %.4f m, height %.4f m; pressure mean %.1f Pa, range %.1f Pa; "
                      "power %.3f W/m (%d periods)" % (k, v["level_mean"], v["level_height"], v["pressure_mean"],
                                                      v["pressure_range"], v["power_mean"], v["periods"]))
        print("  gauges' wave heights: " + ", ".join("%s %.4f" % kv for kv in r["gauges"].items()))
        for b, f in r["structures"].items():
            print("  %s: fx mean %.1f, |fx| max %.1f, fz mean %.1f, |fz| max %.1f N/m"
                  % (b, f["fx_mean"], f["fx_max"], f["fz_mean"], f["fz_max"]))
        L = r["ledger"]
        print("  ledger: residual max %.2e; in %.2f, out %.2f kg/m (surface particles %.2f in, %.2f out) of %.1f"
              % (L["residual_max"], L["mass_in"], L["mass_out"], L["surface_mass_in"], L["surface_mass_out"],
                 L["mass_0"]))
    if a.without:
        E = res["E"]
        print("E_m extreme %.3f %% at %.2f s; E_M extreme %.3f %% at %.2f s; max|dM| / max|M| %.3f %%"
              % (100 * E["Em_extreme"], E["Em_time"], 100 * E["EM_extreme"], E["EM_time"],
                 100 * E["dM_over_Mmax"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
