#!/usr/bin/python3
"""Capture-width ratio of an OWC run against the linear theory (tools/owc_linear.py).

  owc_capture.py RUN [RUN ...] [--window T0 T1] [--gauges r1,r2,r3,r4] [--chamber NAME]
                 [--draft 0.13] [--width 0.5] [--K 3200] [--rho 1000] [--g 9.81]
                 [--out FILE.csv] [--plot FILE.png]

For each run (cases/verification/owc_linear.yaml at one wave period):
  * the incident and reflected first harmonics at the gauges (least squares,
    tools/wavemetrics.py reflection_coefficient), over whole periods of the window;
  * the PTO's mean power W = <p_c q_pto> over the same periods (chamber.csv);
  * the capture-width ratio eta = W / W_inc, W_inc = rho g a_I^2 c_g / 2 with a_I the
    incident amplitude, and 1 - K_r^2 (what the flume does not get back: the PTO's power
    plus the losses at the lip);
beside the linear theory's eta and |R| at the run's kh with the same K (per metre width).
The period and depth come from the run's summary.json, the gauges' positions too.
Prints a table; --out writes it as CSV; --plot draws eta(kh) against the theory's curve.
Exit status 2 on missing or malformed run data.
"""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import owc_linear  # noqa: E402
import runio  # noqa: E402
import wavemetrics  # noqa: E402


def group_velocity(omega, k, depth):
    return 0.5 * (omega / k) * (1.0 + 2.0 * k * depth / math.sinh(2.0 * k * depth))


def capture(run, gauges, chamber, window, draft, width, K, rho, g):
    """One run's measured and theoretical capture: a dict."""
    summary = runio.read_summary(run)
    waves = summary.get("waves") or {}
    if "period" not in waves or "depth" not in waves:
        raise runio.RunDataError("%s: summary.json has no waves.period / waves.depth" % run)
    period, depth = float(waves["period"]), float(waves["depth"])
    positions = runio.gauge_positions(summary)
    missing = [n for n in gauges if n not in positions]
    if missing:
        raise runio.RunDataError("%s: no gauge %s in summary.json" % (run, ", ".join(missing)))
    rec = runio.read_gauges(run)
    k = wavemetrics.dispersion_wavenumber(period, depth, g)
    omega = 2.0 * math.pi / period
    split = wavemetrics.reflection_coefficient(rec.t, [rec[n] for n in gauges],
                                               [positions[n] for n in gauges], period, k, window)
    t0, t1 = split["window"]
    ch = runio.read_gauge_csv(os.path.join(run, "chamber.csv"))
    name = chamber or ch.names[0].rsplit(".", 1)[0]
    power = ch[name + ".power"]
    sel = (ch.t >= t0) & (ch.t <= t1)
    if np.count_nonzero(sel) < 2:
        raise runio.RunDataError("%s: chamber.csv has no samples in [%.2f, %.2f] s" % (run, t0, t1))
    w_mean = float(np.trapz(power[sel], ch.t[sel]) / (ch.t[sel][-1] - ch.t[sel][0]))
    a_inc = split["incident_amplitude"]
    w_inc = 0.5 * rho * g * a_inc * a_inc * group_velocity(omega, k, depth)
    theory = owc_linear.solve(depth, draft, width, omega, K, rho=rho, g=g)
    return {
        "run": run, "kh": k * depth, "period": period, "window": (t0, t1),
        "a_incident": a_inc, "kA": k * a_inc, "kr": split["kr"], "residual": split["relative_residual"],
        "power": w_mean, "power_incident": w_inc, "eta": w_mean / w_inc, "absorbed": 1.0 - split["kr"] ** 2,
        "eta_theory": theory["efficiency"], "r_theory": abs(theory["R"]),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--window", nargs=2, type=float, default=(10.0, 16.0), metavar=("T0", "T1"))
    ap.add_argument("--gauges", default="r1,r2,r3,r4")
    ap.add_argument("--chamber", default=None, help="default: the first in chamber.csv")
    ap.add_argument("--draft", type=float, default=0.13)
    ap.add_argument("--width", type=float, default=0.5)
    ap.add_argument("--K", type=float, default=3200.0, help="the run's linear PTO, Pa s/m^2")
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--out")
    ap.add_argument("--plot")
    a = ap.parse_args(argv)
    gauges = runio.parse_list(a.gauges)
    rows = []
    try:
        for run in a.runs:
            rows.append(capture(run, gauges, a.chamber, tuple(a.window), a.draft, a.width, a.K, a.rho, a.g))
    except (runio.RunDataError, ValueError, KeyError) as e:
        print("owc_capture.py: %s" % e, file=sys.stderr)
        return 2
    rows.sort(key=lambda r: r["kh"])
    head = ("kh", "T", "window", "kA", "Kr", "fit_resid", "W", "W_inc", "eta", "1-Kr^2", "eta_theory",
            "R_theory", "eta-eta_th")
    print("%7s %7s %13s %7s %7s %9s %9s %9s %7s %7s %10s %8s %10s" % head)
    for r in rows:
        print("%7.3f %7.4f %6.2f-%6.2f %7.4f %7.3f %9.2e %9.3f %9.3f %7.3f %7.3f %10.3f %8.3f %+10.3f"
              % (r["kh"], r["period"], r["window"][0], r["window"][1], r["kA"], r["kr"], r["residual"],
                 r["power"], r["power_incident"], r["eta"], r["absorbed"], r["eta_theory"], r["r_theory"],
                 r["eta"] - r["eta_theory"]))
    if a.out:
        with open(a.out, "w") as f:
            f.write("kh,period,t0,t1,kA,kr,fit_residual,power,power_incident,eta,absorbed,eta_theory,r_theory\n")
            for r in rows:
                f.write("%.6f,%.6f,%.3f,%.3f,%.6f,%.6f,%.3e,%.6e,%.6e,%.6f,%.6f,%.6f,%.6f\n"
                        % (r["kh"], r["period"], r["window"][0], r["window"][1], r["kA"], r["kr"],
                           r["residual"], r["power"], r["power_incident"], r["eta"], r["absorbed"],
                           r["eta_theory"], r["r_theory"]))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        depth = float(runio.read_summary(rows[0]["run"])["waves"]["depth"])
        kh = np.linspace(0.5 * min(r["kh"] for r in rows), 1.2 * max(r["kh"] for r in rows), 80)
        eta_th = [owc_linear.solve(depth, a.draft, a.width, owc_linear.omega_from_kh(x, depth, a.g), a.K,
                                   rho=a.rho, g=a.g)["efficiency"] for x in kh]
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(kh, eta_th, "-", label="linear theory (Evans & Porter), K = %g" % a.K)
        ax.plot([r["kh"] for r in rows], [r["eta"] for r in rows], "o", label="SPH: PTO power / incident flux")
        ax.plot([r["kh"] for r in rows], [r["absorbed"] for r in rows], "s", mfc="none",
                label="SPH: 1 - Kr^2")
        ax.set_xlabel("kh")
        ax.set_ylabel("capture-width ratio")
        ax.set_ylim(0, 1.1)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower center", fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
