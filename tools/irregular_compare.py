#!/usr/bin/python3
"""An irregular-wave gauge against the linear-theory record of the same sea.

  irregular_compare.py DIR --gauge g15 [--window T0 T1] [--png FILE] [--json]

DIR/gauges.csv and DIR/theory.csv (written when the case has waves:) share the time
base. Over the window (default: the second half of the record) the tool reports
  Hs       4 x the standard deviation of eta, for the run and for the theory, and
           their ratio (within 5 % is the target);
  r        the correlation coefficient of the two records at zero lag;
  r_max    the largest correlation over lags within --max-lag, and that lag (> 0: the
           run is late; a phase speed error shows as a lag: nonlinear waves run faster
           than linear ones);
  spectra  one-sided variance spectra (Hann window), drawn in the figure.
"""

import argparse
import json
import sys

import matplotlib
matplotlib.use("Agg")           # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import runio


def spectrum(t, eta):
    """One-sided variance density S(f) [m^2 s] of a uniformly sampled record."""
    dt = float(np.median(np.diff(t)))
    x = eta - eta.mean()
    w = np.hanning(len(x))
    X = np.fft.rfft(x * w)
    f = np.fft.rfftfreq(len(x), dt)
    S = 2.0 * np.abs(X) ** 2 * dt / np.sum(w ** 2)
    return f, S


def compare(run_dir, gauge, window=None, max_lag=None):
    g = runio.read_gauges(run_dir)
    th = runio.read_theory(run_dir, required=True)
    t = np.asarray(g.t)
    if window is None:
        window = (t[0] + 0.5 * (t[-1] - t[0]), t[-1])
    m = (t >= window[0]) & (t <= window[1])
    if m.sum() < 16:
        raise runio.RunDataError("%s: fewer than 16 samples in the window %s" % (run_dir, window))
    eta = np.asarray(g[gauge])[m]
    ref = np.interp(t[m], np.asarray(th.t), np.asarray(th[gauge]))
    if not np.all(np.isfinite(eta)):
        raise runio.RunDataError("%s: gauge %s is dry or NaN in the window" % (run_dir, gauge))
    hs_run, hs_ref = 4.0 * eta.std(), 4.0 * ref.std()
    a, b = eta - eta.mean(), ref - ref.mean()
    r0 = float(np.dot(a, b) / np.sqrt(np.dot(a, a) * np.dot(b, b)))
    dt = float(np.median(np.diff(t[m])))
    lags = int(round((max_lag or 0.5) / dt))
    best, best_lag = r0, 0
    for L in range(-lags, lags + 1):
        if L == 0:
            continue
        x, y = (a[L:], b[:-L]) if L > 0 else (a[:L], b[-L:])
        r = float(np.dot(x, y) / np.sqrt(np.dot(x, x) * np.dot(y, y)))
        if r > best:
            best, best_lag = r, L
    return {
        "gauge": gauge, "window": [float(window[0]), float(window[1])],
        "hs_run": float(hs_run), "hs_theory": float(hs_ref),
        "hs_ratio": float(hs_run / hs_ref), "r": r0,
        "r_max": best, "lag_s": best_lag * dt,
    }, (t[m], eta, ref)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    p.add_argument("dir")
    p.add_argument("--gauge", required=True)
    p.add_argument("--window", nargs=2, type=float)
    p.add_argument("--max-lag", type=float, default=0.5, help="s (default 0.5)")
    p.add_argument("--png")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    args = p.parse_args(argv)
    try:
        res, (t, eta, ref) = compare(args.dir, args.gauge, args.window, args.max_lag)
    except runio.RunDataError as e:
        print("irregular_compare: %s" % e, file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print("gauge %s, window %.1f-%.1f s" % (args.gauge, *res["window"]))
        print("Hs run %.4f m, theory %.4f m, ratio %.3f" % (res["hs_run"], res["hs_theory"],
                                                          res["hs_ratio"]))
        print("correlation r = %.3f at zero lag, %.3f at lag %+.3f s"
              % (res["r"], res["r_max"], res["lag_s"]))
    png = args.png or "%s/irregular_%s.png" % (args.dir, args.gauge)
    fig, ax = plt.subplots(2, 1, figsize=(9, 6))
    ax[0].plot(t, ref, "k-", lw=1, label="linear theory")
    ax[0].plot(t, eta, "r-", lw=1, label="hywave")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("eta at %s [m]" % args.gauge)
    ax[0].legend(loc="upper right")
    ax[0].set_title("Hs ratio %.3f, r = %.3f" % (res["hs_ratio"], res["r"]))
    for y, style, lab in ((ref, "k-", "linear theory"), (eta, "r-", "hywave")):
        f, S = spectrum(t, y)
        ax[1].plot(f, S, style, lw=1, label=lab)
    ax[1].set_xlim(0, 2.0)
    ax[1].set_xlabel("f [Hz]")
    ax[1].set_ylabel("S(f) [m$^2$ s]")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("figure: %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
