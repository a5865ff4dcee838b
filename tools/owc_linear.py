#!/usr/bin/python3
"""Linear 2D hydrodynamics of an oscillating water column (OWC) with a linear power
take-off, after Evans & Porter, "Hydrodynamic characteristics of an oscillating water
column device", Applied Ocean Research 17 (1995) 155-164.

Geometry (x horizontal, z up, still water z = 0, bed z = -h): a thin vertical lip at
x = 0 over -a < z < 0 (draft a), a chamber 0 < x < b closed by a full-depth wall at x = b,
the sea x < 0 with waves incident from x = -inf. The chamber's air has the uniform
pressure p = Re{P e^{-i w t}} on the chamber's free surface. Time factor e^{-i w t};
phi = Re{Phi e^{-i w t}}, eta = (i w / g) Phi at z = 0 outside.

Boundary-value problem, nu = w^2 / g:
  Phi_z - nu Phi = 0                     z = 0, x < 0
  Phi_z - nu Phi = i w P / (rho g)       z = 0, 0 < x < b   (g eta + phi_t = -p / rho)
  Phi_z = 0 on z = -h, Phi_x = 0 on the lip (x = 0, -a < z < 0) and on x = b.
Flux out of the air chamber (m^2/s, positive when the water rises):
  q = int_0^b Phi_z(x, 0) dx = int_{-h}^{-a} U(z) dz,   U(z) = Phi_x(0, z) in the gap.

Depth modes: f_0 = cosh k(z+h) / cosh kh with w^2 = g k tanh kh, f_n = cos k_n(z+h) with
w^2 = -g k_n tan k_n h (n = 1..N), norms N_n = int_{-h}^0 f_n^2 dz. With
U_n = int_gap U f_n dz,
  x < 0:      Phi = I0 f_0 e^{ikx} + (I0 - U_0/(i k N_0)) f_0 e^{-ikx}
                    + sum_n U_n/(k_n N_n) f_n e^{k_n x},        I0 = -i g A_inc / w,
  0 < x < b:  Phi = Phi_p + U_0 cos k(x-b) / (k sin kb N_0) f_0
                    - sum_n U_n cosh k_n(x-b) / (k_n sinh k_n b N_n) f_n,
              Phi_p = -i P / (rho w)   (uniform; it carries the pressure condition).
Continuity of Phi across the gap -h < z < -a gives the first-kind integral equation
  sum_{n>=0} D_n U_n f_n(z) / N_n = Phi_p - 2 I0 f_0(z),
  D_0 = (i - cot kb) / k,   D_n = (1 + coth k_n b) / k_n.
Near the edge of the (zero-thickness) lip Phi ~ r^{1/2}, so U ~ (distance to the edge)^{-1/2};
U is even about the bed. Galerkin: with t = (z+h)/d, d = h - a,
  U(z) = sum_{p=0}^{P-1} alpha_p u_p(z),   u_p = T_{2p}(t) / sqrt(1 - t^2)   (Chebyshev),
  F_{pn} = int_gap u_p f_n dz = (d/2) int_0^pi cos(2p th) cos(k_n d cos th) dth
         = (pi d / 2) (-1)^p J_{2p}(k_n d)    (cosh and I_{2p}(kd) / cosh kh for n = 0),
evaluated by the midpoint rule in th (spectrally accurate), and int_gap u_p dz = (pi d/2) d_p0.
Projecting the equation on u_q:
  sum_p M_qp alpha_p = Phi_p (pi d / 2) d_q0 - 2 I0 F_q0,   M_qp = sum_n D_n F_qn F_pn / N_n,
  q = (pi d / 2) alpha_0,   R = 1 - U_0 / (i k N_0 I0),   U_0 = sum_p alpha_p F_p0.
M is complex symmetric with Im M = F_0 F_0^T / (k N_0), so energy conservation and the
reciprocity below hold for every truncation (N, P); the series in n converges like N^{-4/3}.
At the chamber's sloshing frequencies, sin kb = 0, D_0 is infinite and U_0 = 0: no wave
radiates, so q_S = B = 0 and eta = 0 there; exactly at sin kb = 0, w is moved by a relative
1e-9.

Decomposition (linear in A_inc and P):
  q = q_S - (B - i A) P,   q_S: scattering (P = 0), B - i A = -q / P: radiation (A_inc = 0).
Haskind relation (Green's theorem on the scattering and radiation potentials; waves leave
only towards x = -inf):  B = |q_S / A_inc|^2 / (4 rho g c_g).
Power take-off p = K q (K in Pa s/m^2 per metre width):
  q = q_S / (1 + K (B - i A)),  W = K |q|^2 / 2 = K |q_S|^2 / (2 ((1 + K B)^2 + K^2 A^2)),
  W_inc = rho g A_inc^2 c_g / 2,  eta = W / W_inc  (capture-width ratio),  |R|^2 + eta = 1.
dW/dK = 0 gives 1 - K^2 (A^2 + B^2) = 0:
  K_opt = 1 / sqrt(A^2 + B^2),
  W_max = |q_S|^2 / (4 (B + sqrt(A^2 + B^2))) = (|q_S|^2 / (8 B)) 2 / (1 + sqrt(1 + (A/B)^2)),
  eta_max = 2 / (1 + sqrt(1 + (A/B)^2))   (by the Haskind relation; 1 where A = 0).

Library
  depth_wavenumbers(omega, h, modes)           k and k_1..k_N
  hydrodynamics(h, a, b, omega)                q_S, B, A, R_S, c_g, W_inc (per unit A_inc)
  solve(h, a, b, omega, K)                     q, P, R, W, eta with the PTO
  optimal_K(h, a, b, omega), max_efficiency(h, a, b, omega)
  omega_from_kh(kh, h)

usage: owc_linear.py --depth H --draft A --width B [--kh 0.4:2.5:22 | --kh v1,v2,...]
       [--K VALUE | --K opt] [--amplitude A] [--modes N] [--basis P] [--rho 1000] [--g 9.81]
       [--out FILE.csv] [--plot FILE.png] [--check]
--check runs the self-checks (convergence, energy, limits, Haskind, deep draft) on the
geometry instead of the table; exit code 1 when one fails.
"""

import argparse
import math
import sys

import numpy as np

RHO = 1000.0
GRAVITY = 9.81
DEFAULT_MODES = 400        # evanescent depth modes N
DEFAULT_BASIS = 8          # Galerkin functions P
GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)


class GeometryError(ValueError):
    pass


def check_geometry(h, a, b):
    if not (h > 0.0 and math.isfinite(h)):
        raise GeometryError("depth h = %g: must be > 0" % h)
    if not 0.0 < a < h:
        raise GeometryError("draft a = %g: must satisfy 0 < a < h = %g" % (a, h))
    if not (b > 0.0 and math.isfinite(b)):
        raise GeometryError("chamber width b = %g: must be > 0" % b)


def omega_from_kh(kh, h, g=GRAVITY):
    k = kh / h
    return math.sqrt(g * k * math.tanh(kh))


def depth_wavenumbers(omega, h, modes, g=GRAVITY):
    """k (w^2 = g k tanh kh) and k_1..k_N (w^2 = -g k_n tan k_n h, (n-1/2) pi < k_n h < n pi)."""
    c = omega * omega * h / g
    x = math.sqrt(c) if c < 1.0 else c
    for _ in range(100):
        t = math.tanh(x)
        dx = (x * t - c) / (t + x * (1.0 - t * t))
        x -= dx
        if abs(dx) <= 1e-15 * x:
            break
    n = np.arange(1, modes + 1, dtype=float)
    lo, hi = (n - 0.5) * math.pi, n * math.pi

    def f(y):  # y sin y + c cos y = 0  <=>  y tan y = -c
        return y * np.sin(y) + c * np.cos(y)

    flo = f(lo)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        left = np.sign(fm) == np.sign(flo)
        lo, flo, hi = np.where(left, mid, lo), np.where(left, fm, flo), np.where(left, hi, mid)
    y = 0.5 * (lo + hi)
    for _ in range(2):
        y -= f(y) / (np.sin(y) * (1.0 - c) + y * np.cos(y))
    return x / h, y / h


def _gap_projections(kd_prop, kh, kd_even, basis):
    """F_p0 (propagating, divided by cosh kh) and F_pn / d without the factor d."""
    xmax = float(kd_even[-1]) if len(kd_even) else 1.0
    m = int(math.ceil(basis + 0.5 * xmax + 6.0 * xmax ** (1.0 / 3.0) + 24))
    theta = (np.arange(m) + 0.5) * math.pi / m
    ct = np.cos(theta)
    cheb = np.cos(np.outer(2.0 * np.arange(basis), theta)) * (0.5 * math.pi / m)
    prop = (np.exp(kd_prop * ct - kh) + np.exp(-kd_prop * ct - kh)) / (1.0 + math.exp(-2.0 * kh))
    f0 = cheb @ prop
    fn = np.empty((basis, len(kd_even)))
    for s in range(0, len(kd_even), 512):
        fn[:, s:s + 512] = cheb @ np.cos(np.outer(kd_even[s:s + 512], ct)).T
    return f0, fn


def hydrodynamics(h, a, b, omega, modes=DEFAULT_MODES, basis=DEFAULT_BASIS, rho=RHO, g=GRAVITY):
    """Scattering and radiation per unit incident amplitude and unit chamber pressure.

    Returns a dict: omega, k, kh, c_g, W_inc (per A_inc = 1), q_S (m/s per m of amplitude),
    B, A (m^2/s per Pa: q = q_S - (B - i A) P), R_S (reflection with P = 0), dR_dP
    (R = R_S + P dR_dP, per unit amplitude), modes, basis.
    """
    check_geometry(h, a, b)
    k, kn = depth_wavenumbers(omega, h, modes, g)
    if abs(math.sin(k * b)) < 1e-9:
        omega *= 1.0 + 1e-9
        k, kn = depth_wavenumbers(omega, h, modes, g)
    kh = k * h
    d = h - a
    th = math.tanh(kh)
    norm0 = 0.5 * h * (1.0 - th * th) + th / (2.0 * k)
    normn = 0.5 * h * (1.0 + np.sin(2.0 * kn * h) / (2.0 * kn * h))
    d0 = (1j - math.cos(k * b) / math.sin(k * b)) / k
    dn = (1.0 + 1.0 / np.tanh(kn * b)) / kn
    f0, fn = _gap_projections(k * d, kh, kn * d, basis)
    f0, fn = d * f0, d * fn
    matrix = (d0 / norm0) * np.outer(f0, f0) + (fn * (dn / normn)) @ fn.T
    incident = -1j * g / omega             # I0 for A_inc = 1
    uniform = -1j / (rho * omega)          # Phi_p for P = 1
    gap = 0.5 * math.pi * d                # int_gap u_0 dz
    rhs = np.zeros((basis, 2), complex)
    rhs[:, 0] = -2.0 * incident * f0
    rhs[0, 1] = uniform * gap
    alpha = np.linalg.solve(matrix, rhs)
    q = gap * alpha[0]
    refl = -(f0 @ alpha) / (1j * k * norm0 * incident)
    x2 = 2.0 * kh
    cg = 0.5 * omega / k * (1.0 + (x2 / math.sinh(x2) if x2 < 700.0 else 0.0))
    return dict(omega=omega, k=k, kh=kh, c_g=cg, W_inc=0.5 * rho * g * cg, q_S=q[0],
                B=-q[1].real, A=q[1].imag, R_S=1.0 + refl[0], dR_dP=refl[1],
                modes=modes, basis=basis, rho=rho, g=g)


def with_pto(hd, K, amplitude=1.0):
    """The coupled response of hydrodynamics() to p = K q (K >= 0, inf: sealed chamber)."""
    z = hd["B"] - 1j * hd["A"]
    if math.isinf(K):
        q, p, w = 0.0 * hd["q_S"], hd["q_S"] / z, 0.0
    else:
        q = hd["q_S"] / (1.0 + K * z)
        p = K * q
        w = 0.5 * K * abs(q) ** 2
    refl = hd["R_S"] + p * hd["dR_dP"]
    zabs = abs(z)
    k_opt = 1.0 / zabs
    w_max = abs(hd["q_S"]) ** 2 / (4.0 * (hd["B"] + zabs))
    out = dict(hd)
    out.update(K=K, amplitude=amplitude, q=q * amplitude, P=p * amplitude, R=refl,
               W=w * amplitude ** 2, W_inc=hd["W_inc"] * amplitude ** 2,
               efficiency=w / hd["W_inc"], K_opt=k_opt, efficiency_max=w_max / hd["W_inc"])
    return out


def solve(h, a, b, omega, K, amplitude=1.0, modes=DEFAULT_MODES, basis=DEFAULT_BASIS,
          rho=RHO, g=GRAVITY):
    """The OWC at frequency omega with the linear PTO p = K q: a dict with hydrodynamics()'s
    entries and K, q, P (complex amplitudes for A_inc = amplitude), R, W, W_inc,
    efficiency = W / W_inc, K_opt, efficiency_max."""
    return with_pto(hydrodynamics(h, a, b, omega, modes, basis, rho, g), K, amplitude)


def optimal_K(h, a, b, omega, modes=DEFAULT_MODES, basis=DEFAULT_BASIS, rho=RHO, g=GRAVITY):
    hd = hydrodynamics(h, a, b, omega, modes, basis, rho, g)
    return 1.0 / math.hypot(hd["A"], hd["B"])


def max_efficiency(h, a, b, omega, modes=DEFAULT_MODES, basis=DEFAULT_BASIS, rho=RHO, g=GRAVITY):
    hd = hydrodynamics(h, a, b, omega, modes, basis, rho, g)
    return with_pto(hd, 0.0)["efficiency_max"]


def golden_max(f, lo, hi, tol=1e-10):
    """Maximum of a unimodal f on [lo, hi] by golden-section search: (x, f(x))."""
    x1, x2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
    f1, f2 = f(x1), f(x2)
    while hi - lo > tol * max(1.0, abs(lo) + abs(hi)):
        if f1 < f2:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + GOLDEN * (hi - lo)
            f2 = f(x2)
        else:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - GOLDEN * (hi - lo)
            f1 = f(x1)
    x = 0.5 * (lo + hi)
    return x, f(x)


def brute_force_max(hd):
    """max over K of with_pto(hd, K)['efficiency'], without the K_opt formula: a log grid of
    K over rho w [1e-5, 1e5], then golden-section search in log K. Returns (K, eta)."""
    scale = hd["rho"] * hd["omega"]
    logs = np.linspace(math.log(1e-5), math.log(1e5), 2001)
    eff = [with_pto(hd, scale * math.exp(s))["efficiency"] for s in logs]
    i = int(np.clip(np.argmax(eff), 1, len(logs) - 2))
    s, e = golden_max(lambda s: with_pto(hd, scale * math.exp(s))["efficiency"],
                      logs[i - 1], logs[i + 1], 1e-12)
    return scale * math.exp(s), e


def sweep(h, a, b, khs, K, amplitude=1.0, modes=DEFAULT_MODES, basis=DEFAULT_BASIS,
          rho=RHO, g=GRAVITY):
    """solve() at each kh; K a number or 'opt' (K_opt at each frequency)."""
    rows = []
    for kh in khs:
        hd = hydrodynamics(h, a, b, omega_from_kh(kh, h, g), modes, basis, rho, g)
        kk = with_pto(hd, 0.0)["K_opt"] if K == "opt" else K
        rows.append(with_pto(hd, kk, amplitude))
    return rows


def efficiency_peak(h, a, b, khs, effs, K, modes=DEFAULT_MODES, basis=DEFAULT_BASIS,
                    rho=RHO, g=GRAVITY):
    """kh of the maximum of eta(kh) (golden search between the sampled neighbours of the
    largest sample; the sample itself at an end of the range): (kh, eta, refined)."""
    i = int(np.argmax(effs))
    if i == 0 or i == len(khs) - 1:
        return khs[i], effs[i], False

    def eff(kh):
        r = sweep(h, a, b, [kh], K, 1.0, modes, basis, rho, g)[0]
        return r["efficiency"]

    kh, e = golden_max(eff, khs[i - 1], khs[i + 1], 1e-7)
    return kh, e, True


COLUMNS = ["kh", "omega", "T", "k", "qS_per_A", "B", "A", "K_opt", "K", "eta", "R", "eta_max",
           "W"]
UNITS = ["-", "rad/s", "s", "1/m", "m/s", "m^2/(s Pa)", "m^2/(s Pa)", "Pa s/m^2", "Pa s/m^2",
         "-", "-", "-", "W/m"]


def row_values(r):
    return [r["kh"], r["omega"], 2.0 * math.pi / r["omega"], r["k"], abs(r["q_S"]), r["B"],
            r["A"], r["K_opt"], r["K"], r["efficiency"], abs(r["R"]), r["efficiency_max"],
            r["W"]]


def print_table(rows, out=sys.stdout):
    print("  ".join("%11s" % c for c in COLUMNS), file=out)
    print("  ".join("%11s" % u for u in UNITS), file=out)
    for r in rows:
        print("  ".join("%11.5g" % v for v in row_values(r)), file=out)


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in row_values(r)) + "\n")


def plot(path, rows, K, h, a, b):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    kh = [r["kh"] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    label = "eta at K_opt(kh)" if K == "opt" else "eta at K = %g Pa s/m^2" % K
    ax.plot(kh, [r["efficiency"] for r in rows], "o-", label=label)
    if K != "opt":
        ax.plot(kh, [r["efficiency_max"] for r in rows], "--", label="eta_max (K = K_opt)")
    ax.plot(kh, [abs(r["R"]) for r in rows], ":", label="|R|")
    ax.set_xlabel("kh")
    ax.set_ylabel("capture-width ratio")
    ax.set_ylim(0.0, 1.05)
    ax.set_title("OWC, linear theory: h = %g m, a = %g m, b = %g m" % (h, a, b))
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------
# Self-checks

def run_checks(h, a, b, modes, basis, rho, g):
    results = []

    def report(name, ok, text):
        results.append(ok)
        print("%-4s %-34s %s" % ("ok" if ok else "FAIL", name, text))

    def hyd(hh, aa, bb, kh, n=modes, p=basis):
        return hydrodynamics(hh, aa, bb, omega_from_kh(kh, hh, g), n, p, rho, g)

    # 1. Convergence at kh = 1 (K fixed at the finest resolution's K_opt and at 0.3 K_opt)
    fine = with_pto(hyd(h, a, b, 1.0, 4 * modes), 0.0)
    for factor in (1.0, 0.3):
        kk = factor * fine["K_opt"]
        vals = [with_pto(hyd(h, a, b, 1.0, n), kk) for n in (modes, 2 * modes, 4 * modes)]
        de = max(abs(vals[i + 1]["efficiency"] - vals[i]["efficiency"]) for i in range(2))
        dr = max(abs(abs(vals[i + 1]["R"]) - abs(vals[i]["R"])) for i in range(2))
        report("1 modes N, 2N, 4N (kh = 1)", de < 1e-3 and dr < 1e-3,
               "K = %.4g: eta %s, |R| %s; max change %.1e, %.1e"
               % (kk, "/".join("%.6f" % v["efficiency"] for v in vals),
                  "/".join("%.6f" % abs(v["R"]) for v in vals), de, dr))
    vals = [with_pto(hyd(h, a, b, 1.0, 4 * modes, p), fine["K_opt"])
            for p in (max(1, basis // 2), basis, 2 * basis)]
    de = max(abs(vals[i + 1]["efficiency"] - vals[i]["efficiency"]) for i in range(2))
    dr = max(abs(abs(vals[i + 1]["R"]) - abs(vals[i]["R"])) for i in range(2))
    report("1 basis P/2, P, 2P (kh = 1, 4N)", de < 1e-3 and dr < 1e-3,
           "eta %s; max change %.1e (|R| %.1e)"
           % ("/".join("%.7f" % v["efficiency"] for v in vals), de, dr))

    # 2. Energy: |R|^2 + eta = 1; 4. Haskind B = |q_S|^2 / (4 rho g c_g); eta_max formula
    geometries = [(h, a, b), (1.0, 0.4, 0.3), (1.0, 0.1, 2.0)]
    err_e = err_h = err_m = err_k = 0.0
    for (hh, aa, bb) in geometries:
        for kh in (0.3, 0.7, 1.0, 1.7, 2.4, 4.0):
            hd = hyd(hh, aa, bb, kh)
            ref = with_pto(hd, 0.0)
            for factor in (0.1, 0.5, 1.0, 3.0, 30.0):
                r = with_pto(hd, factor * ref["K_opt"])
                err_e = max(err_e, abs(abs(r["R"]) ** 2 + r["efficiency"] - 1.0))
            haskind = abs(hd["q_S"]) ** 2 / (4.0 * rho * g * hd["c_g"])
            err_h = max(err_h, abs(hd["B"] / haskind - 1.0))
            kb, eb = brute_force_max(hd)
            err_m = max(err_m, abs(eb - ref["efficiency_max"]),
                        abs(ref["efficiency_max"] - 2.0 / (1.0 + math.hypot(1.0, hd["A"] / hd["B"]))))
            err_k = max(err_k, abs(kb / ref["K_opt"] - 1.0))
    report("2 energy |R|^2 + eta = 1", err_e < 1e-6,
           "max |..-1| = %.1e (3 geometries x 6 kh x 5 K)" % err_e)
    report("4 Haskind B = |q_S|^2/(4 rho g c_g)", err_h < 1e-6, "max rel. error %.1e" % err_h)
    report("4 eta_max formula vs brute force", err_m < 1e-6 and err_k < 1e-3,
           "max |eta diff| %.1e, K_opt rel. diff %.1e" % (err_m, err_k))

    # 3. Limits K -> inf and K = 0
    err_r = eff = 0.0
    for kh in (0.5, 1.0, 2.0):
        hd = hyd(h, a, b, kh)
        for kk in (0.0, 1e12, math.inf):
            r = with_pto(hd, kk)
            err_r = max(err_r, abs(abs(r["R"]) - 1.0))
            eff = max(eff, r["efficiency"])
    report("3 K = 0, 1e12, inf: |R| = 1, eta = 0", err_r < 1e-6 and eff < 1e-6,
           "max ||R|-1| = %.1e, max eta = %.1e" % (err_r, eff))
    # quasi-static chamber (w -> 0, k max(b, h) = 0.01): the level follows -P / (rho g),
    # q = i w b P / (rho g)
    kh = 0.01 * h / max(b, h)
    hd = hyd(h, a, b, kh)
    static = hd["omega"] * b / (rho * g)
    report("3 w -> 0: A = w b / (rho g)", abs(hd["A"] / static - 1.0) < 1e-3,
           "kh = %.3g: A / (w b / (rho g)) - 1 = %.1e, B / A = %.1e"
           % (kh, hd["A"] / static - 1.0, hd["B"] / hd["A"]))

    # 5. Deep draft: a -> h closes the chamber. The gap acts as a slit whose inertance grows
    #    like ln(h / (h - a)), so q_S ~ 1 / ln(h / (h - a)) -> 0 slowly (once the open
    #    chamber's resonance, which falls with the gap, is below the frequency). Checked at
    #    kh = 1 for h - a = h 10^-m, m = 3, 4, 5 (modes ~ 20 h / (pi (h - a)) resolve the
    #    gap): q_S, eta at a fixed K and eta_max decrease, and 1 / |q_S| grows by equal
    #    steps per decade (within 25 %).
    text, qs, em, ek = [], [], [], []
    k_fixed = with_pto(hyd(h, 0.5 * h, b, 1.0), 0.0)["K_opt"]
    for m in (3, 4, 5):
        gap = h * 10.0 ** -m
        n = max(modes, int(math.ceil(20.0 * h / (math.pi * gap))))
        r = with_pto(hyd(h, h - gap, b, 1.0, n), k_fixed)
        qs.append(abs(r["q_S"]))
        ek.append(r["efficiency"])
        em.append(r["efficiency_max"])
        text.append("%.0e:%.3g/%.3g/%.3g" % (gap / h, qs[-1], ek[-1], em[-1]))
    steps = [1.0 / qs[1] - 1.0 / qs[0], 1.0 / qs[2] - 1.0 / qs[1]]
    ok = (all(x[0] > x[1] > x[2] for x in (qs, ek, em)) and steps[0] > 0.0
          and abs(steps[1] / steps[0] - 1.0) < 0.25)
    report("5 a -> h: q_S, eta -> 0 (kh = 1)", ok,
           "(h-a)/h: |q_S|/eta(K=%.4g)/eta_max  %s; 1/|q_S| steps %.3f, %.3f"
           % (k_fixed, "  ".join(text), steps[0], steps[1]))
    print("%d of %d checks passed" % (sum(results), len(results)))
    return all(results)


# ---------------------------------------------------------------------------

def parse_kh(text):
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) not in (2, 3):
                raise ValueError
            lo, hi = float(parts[0]), float(parts[1])
            n = int(parts[2]) if len(parts) == 3 else 22
            if n < 1 or hi < lo:
                raise ValueError
            values = list(np.linspace(lo, hi, n)) if n > 1 else [lo]
        else:
            values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("%r: expected LO:HI[:N] or v1,v2,..." % text)
    if not values or min(values) <= 0.0 or not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError("%r: kh values must be finite and > 0" % text)
    return values


def parse_K(text):
    if text == "opt":
        return "opt"
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r: expected a number >= 0 or 'opt'" % text)
    if not value >= 0.0:
        raise argparse.ArgumentTypeError("%r: K must be >= 0" % text)
    return value


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--depth", type=float, required=True, help="water depth h [m]")
    ap.add_argument("--draft", type=float, required=True, help="lip draft a [m], 0 < a < h")
    ap.add_argument("--width", type=float, required=True, help="chamber width b [m]")
    ap.add_argument("--kh", type=parse_kh, default=parse_kh("0.4:2.5:22"),
                    help="LO:HI[:N] (N points, default 22) or v1,v2,...")
    ap.add_argument("--K", type=parse_K, default="opt",
                    help="linear PTO coefficient [Pa s/m^2 per metre width], or 'opt' (default)")
    ap.add_argument("--amplitude", type=float, default=1.0, help="incident amplitude [m] for W")
    ap.add_argument("--modes", type=int, default=DEFAULT_MODES, help="evanescent depth modes N")
    ap.add_argument("--basis", type=int, default=DEFAULT_BASIS, help="Galerkin functions P")
    ap.add_argument("--rho", type=float, default=RHO)
    ap.add_argument("--g", type=float, default=GRAVITY)
    ap.add_argument("--out", help="CSV file of the table")
    ap.add_argument("--plot", help="PNG of eta(kh)")
    ap.add_argument("--check", action="store_true", help="run the self-checks instead")
    args = ap.parse_args(argv)
    h, a, b = args.depth, args.draft, args.width
    try:
        check_geometry(h, a, b)
    except GeometryError as e:
        ap.error(str(e))
    if args.modes < 1 or args.basis < 1:
        ap.error("--modes and --basis must be >= 1")
    if not (args.rho > 0.0 and args.g > 0.0 and args.amplitude > 0.0):
        ap.error("--rho, --g and --amplitude must be > 0")
    if args.check:
        return 0 if run_checks(h, a, b, args.modes, args.basis, args.rho, args.g) else 1

    khs = args.kh
    rows = sweep(h, a, b, khs, args.K, args.amplitude, args.modes, args.basis, args.rho, args.g)
    print("OWC h = %g m, a = %g m, b = %g m, rho = %g, g = %g, A_inc = %g m, K = %s, "
          "N = %d modes, P = %d functions" % (h, a, b, args.rho, args.g, args.amplitude,
                                              args.K, args.modes, args.basis))
    print_table(rows)
    if len(khs) > 2:
        kh, e, refined = efficiency_peak(h, a, b, khs, [r["efficiency"] for r in rows], args.K,
                                         args.modes, args.basis, args.rho, args.g)
        print("eta peak%s: kh = %.5f (T = %.4f s), eta = %.5f"
              % ("" if refined else " (at the end of the range)", kh,
                 2.0 * math.pi / omega_from_kh(kh, h, args.g), e))
    if args.out:
        write_csv(args.out, rows)
    if args.plot:
        plot(args.plot, rows, args.K, h, a, b)
    return 0


if __name__ == "__main__":
    sys.exit(main())
