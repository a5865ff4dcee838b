#!/usr/bin/python3
"""Figures of the FNPF validation (docs/validation.md) from the runs of tools/validate.sh.

usage: validation_figures.py RUNS_DIR FIGURES_DIR
RUNS_DIR holds convergence.txt (hywave_convergence_standing_wave), and the run
directories sf/ (stream-function wave), flume/ (reflection) and case10/.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runio  # noqa: E402


def convergence(runs, figs):
    rows = []
    with open(os.path.join(runs, "convergence.txt")) as f:
        for line in f:
            p = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(p) == 5 and p[0].isdigit():
                rows.append([float(v) for v in p])
    a = np.array(rows)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for col, order in zip((2, 3, 4), (2, 4, 6)):
        ax.loglog(a[:, 0], np.abs(a[:, col]), "o-", label=f"order {order}")
        ref = np.abs(a[0, col]) * (a[:, 0] / a[0, 0]) ** (-order)
        ax.loglog(a[:, 0], ref, "k:", lw=0.8)
    ax.set_xlabel("points per wavelength (nz refined alike)")
    ax.set_ylabel("|T - T_linear| / T_linear")
    ax.set_title("Linear standing wave, kh = 1 (dotted: slopes 2, 4, 6)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "fnpf_standing_wave_convergence.png"), dpi=120)


def stream_function(runs, figs):
    d = os.path.join(runs, "sf")
    g, theory, summary = runio.read_gauges(d), runio.read_theory(d, True), runio.read_summary(d)
    t, sim, th = g.t, g["g0"], theory["g0"]
    H = float(summary["waves"]["height"])
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    a1.plot(t, sim, label="FNPF")
    a1.plot(t, th, "--", label="stream function (exact)")
    a1.set_ylabel("eta at x = 0 [m]")
    a1.legend(loc="upper right")
    a2.plot(t, (sim - th) / H * 100)
    a2.set_ylabel("(eta - exact) / H [%]")
    a2.set_xlabel("t [s]")
    a1.set_title(f"Stream-function wave, kh = 1, H/L = {H / (2 * np.pi):.4f}, periodic, 20 periods")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "fnpf_stream_function.png"), dpi=120)


def flume(runs, figs):
    d = os.path.join(runs, "flume")
    g = runio.read_gauges(d)
    pos = runio.gauge_positions(runio.read_summary(d))
    names = [n for n in g.names if n.startswith("r")]
    xs = [pos[n] for n in names]
    m = (g.t >= 28.0) & (g.t <= 40.0)
    H = [np.max(g[n][m]) - np.min(g[n][m]) for n in names]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(xs, H, "o-", ms=3, label="FNPF, crest-to-trough over 28-40 s")
    ax.axhline(0.1, color="k", ls="--", lw=0.8, label="H = 0.1 m")
    ax.set_ylim(0.08, 0.12)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("H [m]")
    ax.set_title("Wave height in front of the 5 m absorbing zone (35-40 m)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "fnpf_flume_envelope.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs")
    ap.add_argument("figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    convergence(a.runs, a.figures)
    stream_function(a.runs, a.figures)
    flume(a.runs, a.figures)
    print(f"wrote figures to {a.figures}")


if __name__ == "__main__":
    main()
