#!/usr/bin/python3
"""Linear 2D hydrodynamics of a rectangular section, floating or fixed, in water of finite
depth, by matched eigenfunction expansions. Written from the physics for this project (no
code taken from elsewhere); a reference to check the SPH's floating bodies against.

Geometry (x horizontal, z up, still water z = 0, bed z = -h): a rectangle of half-width b
(beam B = 2b) and draft d < h centred at x = 0: walls x = +-b, -d < z < 0 and the bottom
z = -d, |x| < b. Gap depth H = h - d; s = z + h (0 at the bed). Time factor e^{-i w t};
phi = Re{Phi e^{-i w t}}, eta = (i w / g) Phi at z = 0, p = i w rho Phi (linear).
n is the normal out of the body into the water; the degrees of freedom j = 1, 3, 5 are
surge, heave and pitch with the generalized normals (pitch about (0, z_r))
  n_1 = n_x,  n_3 = n_z,  n_5 = (z - z_r) n_x - x n_z,
so theta > 0 turns the side x > 0 down (a point moves by (z - z_r) theta, -x theta).
The hydrodynamic coefficients are computed about the centre of the waterplane (0, 0) and
moved to (0, z_r) by n^r = T n^0, T = [[1,0,0],[0,1,0],[-z_r,0,1]]: A^r = T A T^t,
F^r = T F (z_r = 0, or z_G with --pitch-about cog).

Boundary-value problem, nu = w^2 / g:
  Laplace in the water; Phi_z = nu Phi on z = 0, |x| > b; Phi_z = 0 on z = -h;
  radiation (unit body velocity in mode j, Phi = phi_j):  d phi_j / dn = n_j on the body;
  diffraction (A_inc = 1 from x = -inf):  Phi_D = Phi_I + Phi_S, d Phi_D / dn = 0,
  Phi_I = I0 f_0(z) e^{ikx}, I0 = -i g / w;  Phi_S, phi_j outgoing as |x| -> inf.

Depth modes, outer (|x| > b): f_0 = cosh k s / cosh kh with w^2 = g k tanh kh and
f_n = cos k_n s with w^2 = -g k_n tan k_n h, (n - 1/2) pi < k_n h < n pi (n = 1..N);
kappa_0 = -i k, kappa_n = k_n; orthogonal on -h < z < 0 with norms N_n = int f_n^2 dz.
Inner (|x| < b, -h < z < -d): g_m = cos(lambda_m s), lambda_m = m pi / H (m = 0..M),
norms H (m = 0), H / 2.

The body is symmetric about x = 0: each problem is split into its even and odd parts in x
(heave and the even half of the diffraction; surge, pitch and the odd half) and solved on
x > 0 with
  x > b:    Phi = Phi_inc + sum_n c_n f_n(z) e^{-kappa_n (x - b)}       (outgoing)
  0<x<b:    Phi = phi_p + sum_m p_m g_m(z) X_m(x) / X_m(b),
            even: X_0 = 1, X_m = cosh lambda_m x;  odd: X_0 = x, X_m = sinh lambda_m x,
            D_m = X_m'(b) / X_m(b): even 0, lambda_m tanh lambda_m b; odd 1/b,
            lambda_m coth lambda_m b.
Phi_inc = I0 f_0 cos kx (even), i I0 f_0 sin kx (odd), 0 for radiation. The particular
solutions carry the bottom's condition -phi_z = n_j on z = -d (phi_z = 0 on the bed):
  heave  phi_p = (s^2 - x^2) / (2H),   pitch (about (0, 0))  phi_p = x (x^2 - 3 s^2) / (6H),
  surge and diffraction  phi_p = 0.
Matching at x = b, truncated to N + 1 outer and M + 1 inner modes (by default
M = round(N H / h), which makes the shortest outer and inner modes' lengths equal; --inner
sets M):
  (a) Phi_x from the right = [n_j on the wall, Phi_x from the left in the gap] on -h < z < 0,
      projected on the outer modes f_n (n = 0..N):
        -kappa_n N_n c_n - sum_m D_m G_mn p_m = int_gap [phi_p,x]_M f_n + int_wall n_j f_n
                                              - Phi_inc,x-part,  G_mn = int_gap g_m f_n;
  (b) Phi continuous in the gap -h < z < -d, projected on the inner modes g_m (m = 0..M):
        sum_n G_mn c_n - |g_m|^2 p_m = int_gap phi_p g_m - Phi_inc-part.
Galerkin on the outer modes for the velocity and on the inner modes for the potential:
each condition is projected on the set that is complete and orthogonal on the interval
where it holds (the velocity's on the whole depth, wall and gap; the potential's on the gap
only), so neither is imposed where it does not hold. The gap velocity seen from the left,
pitch's particular part (b^2 - s^2) / (2H) included, is taken as its inner-mode series
truncated at M, [.]_M in (a) (heave's, -b / H, is one mode already): the gap velocity's
trial functions are then the potential's test functions, the truncated problem keeps
Green's theorem, and the identities below hold for every N, M to rounding (checks 1-4, 7),
not only in the limit. All projections are closed forms (checked against quadrature, check 9). The
velocity at the corners (x = +-b, z = -d) is singular like r^{-1/3}: the truncated series
converge algebraically, not monotonically (check 6); M / N = H / h converges much faster
than M = N (the relative convergence of mode matching).

Forces, pressure p = i w rho Phi, F_i = -int_S p n_i ds = -i w rho P_i[Phi], P_i = int_S Phi n_i:
  P_1 = 2 int_wall Phi,  P_3 = -2 int_0^b Phi(x, -d) dx,
  P_5 = 2 (int_wall z Phi + int_0^b x Phi(x, -d) dx)        (odd, even, odd parts)
  radiation:  -rho P_i[phi_j] = A_ij + i B_ij / w   (force -A dV/dt - B V),
  exciting force per unit A_inc (wave from x = -inf): F_i = -i w rho P_i[Phi_D].
Far field: phi_j -> eta_j^+- (g / (i w)) f_0 e^{+-ikx} as x -> +-inf (eta_j^+- the radiated
amplitude per unit velocity, phase at x = 0); eta_j^- = +eta_j^+ (heave), -eta_j^+ (surge,
pitch). R, T: Phi_D -> I0 f_0 (e^{ikx} + R e^{-ikx}) as x -> -inf, I0 T f_0 e^{ikx} at +inf.

Identities checked (c_g group velocity; Green's theorem on the water):
  energy            |R|^2 + |T|^2 = 1;
  reciprocity       A_ij = A_ji, B_ij = B_ji;
  far-field damping B_ij = rho g c_g Re(eta_i^+ conj(eta_j^+) + eta_i^- conj(eta_j^-));
  Haskind           F_j(from -inf) = -2 rho g c_g eta_j^-  (exactly, phase included), so
                    B_jj = (|F_j(from -inf)|^2 + |F_j(from +inf)|^2) / (4 rho g c_g)
                         = |F_j|^2 / (2 rho g c_g) for this symmetric body,
                    (with int_{-h}^0 f_0^2 dz = w c_g / (g k); from Green's theorem on Phi_I
                    and phi_j: F_j = -i w rho int_S (Phi_I n_j - phi_j dPhi_I/dn) ds).

Checks (--check; h, B, d = 0.6, 0.4, 0.1 and 1, 1, 0.5 m): 1 energy; 2 reciprocity;
3 Haskind (complex, and B_ij from the forces); 4 B_ij from the radiated waves; 5 limits
w -> 0 (the free body follows the water: X3 -> A, X5 -> -i k A, X1 -> i A coth kh;
|F3| -> rho g B A; |F1| -> k g A (rho B d + A11); B33 -> rho B^2 sqrt(g/h) / 2, from the flux
b each side carries away as a long wave; |T| -> 1), the fixed body, and
A33 -> rho B^3 / (12 H) as B / H grows; 6 N against 2N; 7 energy with the motions and a
PTO; 8 a thin barrier (b = 1e-4 d) in deep water (kh = 8) against Ursell (1947),
|R| = pi I_1(Kd) / sqrt(pi^2 I_1(Kd)^2 + K_1(Kd)^2), K = w^2 / g; 9 the projections
against quadrature; 10 the same motion with the pitch axis at (0, 0) or (0, z_G).

Motions, about (0, z_r), mass m per metre (default rho B d: freely floating), centre of
gravity (0, z_G), moment of inertia I_G about it:
  M = [[m, 0, m e], [0, m, 0], [m e, 0, I_G + m e^2]],  e = z_G - z_r,
  C_33 = rho g B,  C_55 = rho g B^3 / 12 + rho g B d z_B - m g z_G,  z_B = -d / 2
       (= rho g (B^3/12 + B d (z_B - z_G)) at m = rho B d; the same about any point on
       x = 0, since the linear hydrostatic forces have no horizontal part), others 0;
  [-w^2 (M + A) - i w (B + B_pto) + C + K_moor + K_pto] X = F A_inc,
  X = (surge, heave, pitch) amplitudes; V = -i w X. With the PTO damping B_pto on one
  degree of freedom its mean power is P = B_pto w^2 |X_j|^2 / 2 and energy requires
  |R + sum V_j eta_j^-|^2 + |T + sum V_j eta_j^+|^2 + P / (rho g c_g A^2 / 2) = 1 (check 7).
Defaults: a body of height d (no freeboard) of uniform density: z_G = -d/2,
I_G = m (B^2 + d^2) / 12; with --height Hb (draft d, freeboard Hb - d): z_G = Hb/2 - d,
I_G = m (B^2 + Hb^2) / 12. --zg and --inertia override them.

Library
  wavenumbers(omega, h, N)                   k, k_1..k_N
  hydrodynamics(h, b, d, omega, modes)       A, B (3x3), F, R, T, eta^+-, c_g (about (0,0))
  move_reference(hd, z_r)                    the same about (0, z_r)
  body(h, b, d, mass, zg, inertia, height)   m, z_G, I_G and M, C about a reference point
  motions(hd, bd, ...)                       X, the PTO power, the waves leaving both sides

usage: body_linear.py [--depth H --beam B --draft D (0.6, 0.4, 0.1)]
       [--periods T1,T2,.. | --kh LO:HI:N]
       [--mass M] [--zg ZG] [--inertia IG] [--height HB] [--pitch-about waterplane|cog]
       [--pto-dof surge|heave|pitch --pto-damping BP [--pto-stiffness KP]]
       [--mooring K11,K33,K55] [--fixed] [--modes N] [--inner M] [--json FILE]
       [--plot FILE.png] [--check]
--check runs the self-checks on two geometries (the one given on the command line is not
used) and exits with 1 when one fails.
"""

import argparse
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# the finite-depth modes k, k_1..k_N and omega(kh), as the OWC's theory has them
from owc_linear import depth_wavenumbers as wavenumbers  # noqa: E402
from owc_linear import omega_from_kh  # noqa: E402

RHO = 1000.0
GRAVITY = 9.81
DEFAULT_MODES = 200        # outer evanescent modes N
DOF = ("surge", "heave", "pitch")


class InputError(ValueError):
    pass


def check_geometry(h, b, d):
    if not (h > 0.0 and math.isfinite(h)):
        raise InputError("depth h = %g: must be > 0" % h)
    if not (b > 0.0 and math.isfinite(b)):
        raise InputError("beam B = %g: must be > 0" % (2.0 * b))
    if not 0.0 < d < h:
        raise InputError("draft d = %g: must satisfy 0 < d < h = %g" % (d, h))


# ---------------------------------------------------------------------------
# Dispersion

def group_velocity(omega, k, h):
    x2 = 2.0 * k * h
    return 0.5 * omega / k * (1.0 + (x2 / math.sinh(x2) if x2 < 700.0 else 0.0))


# ---------------------------------------------------------------------------
# Projections (closed forms)

def _cosh_ratio(x, kh):
    """cosh(x) / cosh(kh) and sinh(x) / cosh(kh) without overflow (0 <= x <= kh)."""
    e = np.exp(np.asarray(x, float) - kh) / (1.0 + math.exp(-2.0 * kh))
    f = np.exp(-2.0 * np.asarray(x, float))
    return e * (1.0 + f), e * (1.0 - f)


def _moments(kappa, length, hyperbolic, kh=0.0):
    """int_0^L s^p c(kappa s) ds for p = 0, 1, 2; c = cos, or cosh / cosh(kh) (hyperbolic).
    kappa an array; Taylor series where kappa L < 1."""
    kappa = np.asarray(kappa, float)
    out = np.empty((3,) + kappa.shape)
    small = kappa * length < 1.0
    L = length
    if np.any(~small):
        q = kappa[~small]
        if hyperbolic:
            ch, sh = _cosh_ratio(q * L, kh)
            one = math.exp(-kh) * 2.0 / (1.0 + math.exp(-2.0 * kh))    # 1 / cosh kh
            out[0, ~small] = sh / q
            out[1, ~small] = L * sh / q - (ch - one) / q ** 2
            out[2, ~small] = L * L * sh / q - 2.0 * L * ch / q ** 2 + 2.0 * sh / q ** 3
        else:
            sn, cs = np.sin(q * L), np.cos(q * L)
            out[0, ~small] = sn / q
            out[1, ~small] = L * sn / q + (cs - 1.0) / q ** 2
            out[2, ~small] = L * L * sn / q + 2.0 * L * cs / q ** 2 - 2.0 * sn / q ** 3
    if np.any(small):
        q2 = (kappa[small] * L) ** 2 * (1.0 if hyperbolic else -1.0)
        scale = 2.0 / (math.exp(kh) + math.exp(-kh)) if hyperbolic else 1.0
        for p in range(3):
            term = np.full(q2.shape, 1.0)
            total = term / (p + 1.0)
            for j in range(1, 30):
                term = term * q2 / ((2 * j - 1) * (2 * j))
                total = total + term / (2 * j + p + 1.0)
            out[p, small] = total * L ** (p + 1) * scale
    return out


def projections(h, b, d, k, kn, modes_inner):
    """The matching's integrals for the outer modes n = 0..N (k; kn) and the inner m = 0..M:
    G[m, n] = int_gap g_m f_n, norms, wall integrals int_wall f_n, int_wall z f_n and the
    gap moment int_gap s^2 f_n."""
    H = h - d
    kh = k * h
    lam = math.pi * np.arange(modes_inner + 1) / H
    sign = (-1.0) ** np.arange(modes_inner + 1)
    nn = len(kn) + 1
    G = np.empty((modes_inner + 1, nn))
    # n = 0: int_0^H cos(lam s) cosh(k s) ds / cosh kh = (-1)^m k sinh(kH) / ((k^2 + lam^2) cosh kh)
    _, shH = _cosh_ratio(k * H, kh)
    G[:, 0] = sign * k * shH / (k * k + lam ** 2)
    # n >= 1: (H/2) [sinc((kn - lam) H) + sinc((kn + lam) H)]  (sinc x = sin x / x)
    a = kn[None, :]
    l = lam[:, None]
    G[:, 1:] = 0.5 * H * (np.sinc((a - l) * H / math.pi) + np.sinc((a + l) * H / math.pi))
    th = math.tanh(kh)
    norm = np.empty(nn)
    norm[0] = 0.5 * h * (1.0 - th * th) + th / (2.0 * k)
    norm[1:] = 0.5 * h + np.sin(2.0 * kn * h) / (4.0 * kn)
    mh0 = _moments(np.array([k]), h, True, kh)[:, 0]
    mH0 = _moments(np.array([k]), H, True, kh)[:, 0]
    mhn = _moments(kn, h, False)
    mHn = _moments(kn, H, False)
    mh = np.concatenate([mh0[:, None], mhn], axis=1)
    mH = np.concatenate([mH0[:, None], mHn], axis=1)
    wall0 = mh[0] - mH[0]                         # int_H^h f ds
    wall1 = (mh[1] - mH[1]) - h * wall0           # int_H^h (s - h) f ds = int_wall z f dz
    gap2 = mH[2]                                  # int_0^H s^2 f ds
    return dict(G=G, norm=norm, lam=lam, wall0=wall0, wall1=wall1, gap2=gap2, H=H)


# ---------------------------------------------------------------------------
# The even and odd problems on x > 0

def _solve_half(h, b, d, k, kn, pr, parity, rhs_list):
    """Solve the matching for the right-hand sides [(r1, r2, phi_p-name)], parity 'even' or
    'odd'. Returns c (N+1, nrhs), p (M+1, nrhs)."""
    G, norm, lam, H = pr["G"], pr["norm"], pr["lam"], pr["H"]
    nn, mm = G.shape[1], G.shape[0]
    kappa = np.concatenate([[-1j * k], kn])
    lb = lam * b
    D = np.empty(mm)
    if parity == "even":
        D[0] = 0.0
        D[1:] = lam[1:] * np.tanh(lb[1:])
    else:
        D[0] = 1.0 / b
        D[1:] = lam[1:] / np.tanh(lb[1:])
    gnorm = np.full(mm, 0.5 * H)
    gnorm[0] = H
    A = np.zeros((nn + mm, nn + mm), complex)
    A[:nn, :nn] = np.diag(-kappa * norm)
    A[:nn, nn:] = -(G * D[:, None]).T
    A[nn:, :nn] = G
    A[nn:, nn:] = np.diag(-gnorm)
    rhs = np.array([np.concatenate([r1, r2]) for r1, r2 in rhs_list]).T
    sol = np.linalg.solve(A, rhs)
    return sol[:nn], sol[nn:], D


def hydrodynamics(h, b, d, omega, modes=DEFAULT_MODES, inner=None, rho=RHO, g=GRAVITY):
    """The radiation and diffraction problems at frequency omega, about (0, 0).

    Returns a dict: omega, k, kh, c_g, A, B (3x3, order surge, heave, pitch; per metre
    width), F (3, complex, per unit incident amplitude from x = -inf), R, T, eta_plus,
    eta_minus (3, radiated amplitudes per unit velocity), modes, inner.
    """
    check_geometry(h, b, d)
    H = h - d
    if inner is None:
        inner = max(1, int(round(modes * H / h)))
    k, kn = wavenumbers(omega, h, modes, g)
    pr = projections(h, b, d, k, kn, inner)
    G, norm, lam, wall0, wall1 = (pr[x] for x in ("G", "norm", "lam", "wall0", "wall1"))
    nn, mm = G.shape[1], G.shape[0]
    sign = (-1.0) ** np.arange(mm)
    lam2 = np.where(lam > 0.0, lam, 1.0) ** 2
    i0 = -1j * g / omega
    kb = k * b
    zero_m = np.zeros(mm, complex)
    e0 = np.zeros(nn, complex)
    e0[0] = 1.0

    # even: heave, diffraction (even part)
    heave_r1 = -(b / H) * G[0].astype(complex)
    heave_r2 = np.where(np.arange(mm) == 0, H * H / 6.0 - b * b / 2.0, sign / lam2).astype(complex)
    v_e, dv_e = i0 * math.cos(kb), -i0 * k * math.sin(kb)
    diff_e = (-dv_e * norm[0] * e0, -v_e * G[:, 0].astype(complex))
    c_e, p_e, _ = _solve_half(h, b, d, k, kn, pr, "even", [(heave_r1, heave_r2), diff_e])
    # odd: surge, pitch about (0, 0), diffraction (odd part)
    surge = (wall0.astype(complex), zero_m)
    # the particular velocity on the gap, (b^2 - s^2) / (2H), by its inner-mode series
    gnorm = np.where(np.arange(mm) == 0, H, 0.5 * H)
    e_p = np.where(np.arange(mm) == 0, b * b / 2.0 - H * H / 6.0, -sign / lam2) / gnorm
    pitch_r1 = e_p @ G + wall1
    pitch_r2 = np.where(np.arange(mm) == 0, b ** 3 / 6.0 - b * H * H / 6.0, -b * sign / lam2)
    v_o, dv_o = 1j * i0 * math.sin(kb), 1j * i0 * k * math.cos(kb)
    diff_o = (-dv_o * norm[0] * e0, -v_o * G[:, 0].astype(complex))
    c_o, p_o, _ = _solve_half(h, b, d, k, kn, pr, "odd",
                                [surge, (pitch_r1.astype(complex), pitch_r2.astype(complex)),
                                 diff_o])

    lb = lam * b
    # int_0^b X_m / X_m(b) dx (even) and int_0^b x X_m / X_m(b) dx (odd)
    t_even = np.where(lam > 0.0, np.tanh(lb) / np.where(lam > 0, lam, 1.0), b)
    lamx = np.where(lam > 0.0, lam, 1.0)
    s_odd = np.where(lam > 0.0, b / (np.tanh(np.where(lam > 0, lb, 1.0)) * lamx) - 1.0 / lamx ** 2,
                     b * b / 3.0)

    def p3(c, p, part):
        return -2.0 * (part + (sign * t_even) @ p)

    def p1(c, v_inc):
        return 2.0 * (v_inc * wall0[0] + wall0 @ c)

    def p5(c, p, v_inc, part):
        return 2.0 * (v_inc * wall1[0] + wall1 @ c + part + (sign * s_odd) @ p)

    heave_part = 0.5 * H * b - b ** 3 / (6.0 * H)        # int_0^b phi_p(x, -d) dx
    pitch_part = b ** 5 / (30.0 * H) - H * b ** 3 / 6.0  # int_0^b x phi_p(x, -d) dx
    P = np.zeros((3, 3), complex)                        # P[i, j] = P_i[phi_j]
    P[1, 1] = p3(c_e[:, 0], p_e[:, 0], heave_part)
    P[0, 0] = p1(c_o[:, 0], 0.0)
    P[0, 2] = p1(c_o[:, 1], 0.0)
    P[2, 0] = p5(c_o[:, 0], p_o[:, 0], 0.0, 0.0)
    P[2, 2] = p5(c_o[:, 1], p_o[:, 1], 0.0, pitch_part)
    added = -rho * P.real
    damping = -rho * omega * P.imag
    pd = np.array([p1(c_o[:, 2], v_o), p3(c_e[:, 1], p_e[:, 1], 0.0),
                   p5(c_o[:, 2], p_o[:, 2], v_o, 0.0)])
    force = -1j * omega * rho * pd
    phase = np.exp(-1j * kb)
    refl = (c_e[0, 1] - c_o[0, 2]) * phase / i0
    trans = 1.0 + (c_e[0, 1] + c_o[0, 2]) * phase / i0
    cplus = np.array([c_o[0, 0], c_e[0, 0], c_o[0, 1]]) * phase
    eta_plus = 1j * omega / g * cplus
    eta_minus = eta_plus * np.array([-1.0, 1.0, -1.0])
    return dict(omega=omega, k=k, kh=k * h, c_g=group_velocity(omega, k, h), A=added,
                B=damping, F=force, R=refl, T=trans, eta_plus=eta_plus, eta_minus=eta_minus,
                modes=modes, inner=inner, rho=rho, g=g, h=h, b=b, d=d, z_ref=0.0)


def move_reference(hd, z_r):
    """hydrodynamics() about (0, z_r) instead of (0, 0) (pitch axis)."""
    t = np.eye(3)
    t[2, 0] = -(z_r - hd["z_ref"])
    out = dict(hd)
    out.update(A=t @ hd["A"] @ t.T, B=t @ hd["B"] @ t.T, F=t @ hd["F"],
               eta_plus=t @ hd["eta_plus"], eta_minus=t @ hd["eta_minus"], z_ref=z_r)
    return out


# ---------------------------------------------------------------------------
# The body and its motions

def body(h, b, d, mass=None, zg=None, inertia=None, height=None, z_ref=0.0, rho=RHO,
         g=GRAVITY):
    """Mass, centre of gravity, inertia (defaults in the module docstring) and the mass and
    hydrostatic matrices about (0, z_ref)."""
    beam = 2.0 * b
    m = rho * beam * d if mass is None else mass
    hb = d if height is None else height
    z_g = 0.5 * hb - d if zg is None else zg
    i_g = m * (beam ** 2 + hb ** 2) / 12.0 if inertia is None else inertia
    e = z_g - z_ref
    M = np.array([[m, 0.0, m * e], [0.0, m, 0.0], [m * e, 0.0, i_g + m * e * e]])
    C = np.zeros((3, 3))
    C[1, 1] = rho * g * beam
    C[2, 2] = rho * g * beam ** 3 / 12.0 + rho * g * beam * d * (-0.5 * d) - m * g * z_g
    return dict(mass=m, z_G=z_g, I_G=i_g, height=hb, M=M, C=C, z_ref=z_ref)


def motions(hd, bd, pto_dof=None, pto_damping=0.0, pto_stiffness=0.0, mooring=(0.0, 0.0, 0.0),
            fixed=False):
    """The response to a unit incident amplitude: X (surge m/m, heave m/m, pitch rad/m),
    the PTO's mean power per unit amplitude^2, the waves leaving to x = -inf (R_tot) and
    +inf (T_tot)."""
    if abs(hd["z_ref"] - bd["z_ref"]) > 1e-12:
        raise ValueError("hydrodynamics and body about different points")
    w = hd["omega"]
    bp = np.zeros((3, 3))
    kp = np.diag(np.asarray(mooring, float))
    if pto_dof is not None:
        j = DOF.index(pto_dof)
        bp[j, j] = pto_damping
        kp[j, j] += pto_stiffness
    if fixed:
        x = np.zeros(3, complex)
    else:
        z = -w * w * (bd["M"] + hd["A"]) - 1j * w * (hd["B"] + bp) + bd["C"] + kp
        x = np.linalg.solve(z, hd["F"])
    v = -1j * w * x
    power = 0.5 * float(np.real(np.conj(v) @ bp @ v))
    r_tot = hd["R"] + v @ hd["eta_minus"]
    t_tot = hd["T"] + v @ hd["eta_plus"]
    return dict(X=x, power=power, R_tot=r_tot, T_tot=t_tot,
                W_inc=0.5 * hd["rho"] * hd["g"] * hd["c_g"])


# ---------------------------------------------------------------------------
# Table

COLUMNS = [("T", "s"), ("omega", "rad/s"), ("kh", "-"),
           ("A11", "kg/m"), ("A33", "kg/m"), ("A55", "kg m"), ("A15", "kg"),
           ("B11", "kg/(m s)"), ("B33", "kg/(m s)"), ("B55", "kg m/s"), ("B15", "kg/s"),
           ("|F1|", "N/m^2"), ("|F3|", "N/m^2"), ("|F5|", "N/m"), ("|R|", "-"), ("|T|", "-"),
           ("|X1|/A", "-"), ("|X3|/A", "-"), ("|X5|/kA", "-"), ("|R_m|", "-"), ("|T_m|", "-"),
           ("P_pto", "W/m^3")]


def table_row(hd, mo):
    A, B, F, X = hd["A"], hd["B"], hd["F"], mo["X"]
    return [2.0 * math.pi / hd["omega"], hd["omega"], hd["kh"], A[0, 0], A[1, 1], A[2, 2],
            A[0, 2], B[0, 0], B[1, 1], B[2, 2], B[0, 2], abs(F[0]), abs(F[1]), abs(F[2]),
            abs(hd["R"]), abs(hd["T"]), abs(X[0]), abs(X[1]), abs(X[2]) / hd["k"],
            abs(mo["R_tot"]), abs(mo["T_tot"]), mo["power"]]


def print_table(rows, out=sys.stdout):
    print("  ".join("%10s" % c for c, _ in COLUMNS), file=out)
    print("  ".join("%10s" % u for _, u in COLUMNS), file=out)
    for r in rows:
        print("  ".join("%10.4g" % v for v in r), file=out)


def _cx(z):
    return [float(np.real(z)), float(np.imag(z))]


def json_record(hd, mo):
    return dict(T=2.0 * math.pi / hd["omega"], omega=hd["omega"], k=hd["k"], kh=hd["kh"],
                c_g=hd["c_g"], A=hd["A"].tolist(), B=hd["B"].tolist(),
                F=[_cx(f) for f in hd["F"]], R=_cx(hd["R"]), T_coef=_cx(hd["T"]),
                eta_plus=[_cx(e) for e in hd["eta_plus"]],
                eta_minus=[_cx(e) for e in hd["eta_minus"]],
                X=[_cx(x) for x in mo["X"]], P_pto=mo["power"], R_tot=_cx(mo["R_tot"]),
                T_tot=_cx(mo["T_tot"]))


# ---------------------------------------------------------------------------
# Self-checks

def bessel_i1_k1(x):
    """I_1(x) = (1/pi) int_0^pi e^{x cos t} cos t dt, K_1(x) = int_0^inf e^{-x cosh t} cosh t dt
    (trapezoid rules on periodic / rapidly decaying integrands: spectrally accurate)."""
    t = (np.arange(400) + 0.5) * math.pi / 400
    i1 = float(np.mean(np.exp(x * np.cos(t)) * np.cos(t)))
    u = np.linspace(0.0, 12.0, 4801)
    f = np.exp(-x * np.cosh(u)) * np.cosh(u)
    k1 = float((u[1] - u[0]) * (f.sum() - 0.5 * f[0] - 0.5 * f[-1]))
    return i1, k1


def _quadrature_projections(h, b, d, k, kn, inner):
    """The same integrals as projections() by Gauss-Legendre quadrature (check 9)."""
    H = h - d
    x, w = np.polynomial.legendre.leggauss(400)

    def on(lo, hi):
        return 0.5 * (hi - lo) * x + 0.5 * (hi + lo), 0.5 * (hi - lo) * w

    def f(s):
        out = np.empty((len(kn) + 1, len(s)))
        out[0] = np.cosh(k * s) / math.cosh(k * h)
        out[1:] = np.cos(np.outer(kn, s))
        return out

    lam = math.pi * np.arange(inner + 1) / H
    # the gap split into pieces so that 400 points resolve the oscillation
    pieces = max(1, int(math.ceil((kn[-1] + lam[-1]) * H / 100.0)))
    G = np.zeros((inner + 1, len(kn) + 1))
    gap2 = np.zeros(len(kn) + 1)
    for j in range(pieces):
        s, ws = on(H * j / pieces, H * (j + 1) / pieces)
        fs = f(s)
        G += (np.cos(np.outer(lam, s)) * ws) @ fs.T
        gap2 += fs @ (ws * s * s)
    pieces = max(1, int(math.ceil(kn[-1] * d / 100.0)))
    wall0 = np.zeros(len(kn) + 1)
    wall1 = np.zeros(len(kn) + 1)
    for j in range(pieces):
        s, ws = on(H + d * j / pieces, H + d * (j + 1) / pieces)
        fs = f(s)
        wall0 += fs @ ws
        wall1 += fs @ (ws * (s - h))
    return dict(G=G, wall0=wall0, wall1=wall1, gap2=gap2)


def run_checks(geometries, modes, rho=RHO, g=GRAVITY, out=sys.stdout):
    results = []
    t0 = time.time()

    def report(name, ok, text):
        results.append(ok)
        print("%-4s %-44s %s" % ("ok" if ok else "FAIL", name, text), file=out)
        out.flush()

    periods = {}
    hyd = {}
    for (h, beam, d) in geometries:
        b = 0.5 * beam
        khs = (0.3, 0.7, 1.0, 1.5, 2.5, 4.0)
        hyd[(h, beam, d)] = [hydrodynamics(h, b, d, omega_from_kh(kh, h, g), modes, None, rho, g)
                             for kh in khs]
        periods[(h, beam, d)] = khs
    label = "; ".join("h %g B %g d %g" % gm for gm in geometries)
    all_hd = [x for v in hyd.values() for x in v]

    # 1. energy of the diffraction problem
    err = max(abs(abs(x["R"]) ** 2 + abs(x["T"]) ** 2 - 1.0) for x in all_hd)
    report("1 energy |R|^2 + |T|^2 = 1", err < 1e-6,
           "max |..-1| = %.1e (%s; kh 0.3..4, 6 each)" % (err, label))

    # 2. reciprocity
    ea = max(abs(x["A"][0, 2] - x["A"][2, 0]) / math.sqrt(x["A"][0, 0] * x["A"][2, 2])
             for x in all_hd)
    eb = max(abs(x["B"][0, 2] - x["B"][2, 0]) / math.sqrt(x["B"][0, 0] * x["B"][2, 2])
             for x in all_hd)
    report("2 symmetry A15 = A51, B15 = B51", ea < 1e-6 and eb < 1e-6,
           "max |A15-A51|/sqrt(A11 A55) = %.1e, B: %.1e" % (ea, eb))

    # 3. Haskind
    eh = ehb = 0.0
    for x in all_hd:
        fh = -2.0 * rho * g * x["c_g"] * x["eta_minus"]
        eh = max(eh, float(np.max(np.abs(x["F"] - fh) / np.abs(fh))))
        fplus = x["F"] * np.array([-1.0, 1.0, -1.0])   # waves from +inf, by the symmetry
        bh = (np.abs(x["F"]) ** 2 + np.abs(fplus) ** 2) / (4.0 * rho * g * x["c_g"])
        ehb = max(ehb, float(np.max(np.abs(np.diag(x["B"]) / bh - 1.0))))
        b15 = np.real(x["F"][0] * np.conj(x["F"][2]) + fplus[0] * np.conj(fplus[2])) / (
            4.0 * rho * g * x["c_g"])
        ehb = max(ehb, abs(x["B"][0, 2] - b15) / math.sqrt(x["B"][0, 0] * x["B"][2, 2]))
    report("3 Haskind F_j = -2 rho g c_g eta_j^-", eh < 1e-6,
           "max rel. error (complex) %.1e" % eh)
    report("3 Haskind B_ij = sum F_i F_j* / (4 rho g c_g)", ehb < 1e-6,
           "max rel. error %.1e (B11, B33, B55, B15)" % ehb)

    # 4. far-field damping
    ef = 0.0
    for x in all_hd:
        ep, em = x["eta_plus"], x["eta_minus"]
        bf = rho * g * x["c_g"] * np.real(np.outer(ep, np.conj(ep)) + np.outer(em, np.conj(em)))
        scale = np.sqrt(np.outer(np.diag(x["B"]), np.diag(x["B"])))
        for (i, j) in ((0, 0), (1, 1), (2, 2), (0, 2), (2, 0)):
            ef = max(ef, abs(x["B"][i, j] - bf[i, j]) / scale[i, j])
        ef = max(ef, abs(bf[0, 1]) / scale[0, 1], abs(bf[1, 2]) / scale[1, 2])
    report("4 B_ij = rho g c_g Re sum eta_i eta_j*", ef < 1e-6, "max rel. error %.1e" % ef)

    # 5. limits. w -> 0: the freely floating body follows the water (X3 -> A, the pitch
    # -> the surface slope, X5 -> -i k A, surge -> the surface particle excursion
    # i A coth kh); F3 -> rho g B A; F1 -> -i k g A (rho B d + A11) (long-wave force on the
    # displaced and the added mass); B33 -> rho B^2 sqrt(g/h) / 2 (each side carries the
    # flux b as a long wave, eta = b / sqrt(g h) per unit velocity, check 4's formula);
    # |T| -> 1. The forces in magnitude (their phase at x = 0 is O(kh)), the motions complex.
    h, beam, d = geometries[0]
    b = 0.5 * beam
    text = []
    ok = True
    errs = []
    for kh in (0.02, 0.005):
        hd = hydrodynamics(h, b, d, omega_from_kh(kh, h, g), modes, None, rho, g)
        x = motions(hd, body(h, b, d, rho=rho, g=g))["X"]
        k = hd["k"]
        e = [abs(abs(hd["F"][1]) / (rho * g * beam) - 1.0),
             abs(abs(hd["F"][0]) / (k * g * (rho * beam * d + hd["A"][0, 0])) - 1.0),
             abs(x[1] - 1.0), abs(x[2] / (-1j * k) - 1.0), abs(x[0] * math.tanh(kh) / 1j - 1.0),
             abs(hd["B"][1, 1] / (0.5 * rho * beam ** 2 * math.sqrt(g / h)) - 1.0),
             1.0 - abs(hd["T"])]
        errs.append(e)
        ok = ok and max(e) < kh * kh
        text.append("kh %g: %s" % (kh, " ".join("%.0e" % v for v in e)))
    ok = ok and all(errs[1][i] < errs[0][i] for i in range(len(errs[0])))
    report("5 w -> 0 limits (error < kh^2)", ok,
           "F3, F1, X3, X5, X1, B33, |T|: " + "; ".join(text))
    hd = hyd[geometries[0]][2]
    bd = body(h, b, d, rho=rho, g=g)
    fx = motions(hd, bd, fixed=True)
    st = motions(hd, bd, mooring=(1e14, 1e14, 1e14))
    err = max(abs(st["R_tot"] - hd["R"]), abs(st["T_tot"] - hd["T"]))
    report("5 fixed body: X = 0; stiff mooring -> fixed", float(np.max(np.abs(fx["X"]))) == 0.0
           and float(np.max(np.abs(st["X"]))) < 1e-9 and err < 1e-9,
           "kh = 1: K = 1e14: max |X| %.1e, |R_tot - R|, |T_tot - T| %.1e"
           % (float(np.max(np.abs(st["X"]))), err))
    ratios = []
    hh, dd = 1.0, 0.5
    for beam2 in (2.0, 8.0, 32.0):
        hd = hydrodynamics(hh, 0.5 * beam2, dd, omega_from_kh(1e-3, hh, g), modes, None, rho, g)
        ratios.append(hd["A"][1, 1] / (rho * beam2 ** 3 / (12.0 * (hh - dd))))
    dev = [abs(r - 1.0) for r in ratios]
    report("5 w -> 0: A33 -> rho B^3 / (12 (h - d)) (B >> h)",
           dev[0] > dev[1] > dev[2] and dev[2] < 0.1,
           "h 1, d 0.5, kh 1e-3: A33 / (rho B^3/(12 H)) = %s at B = 2, 8, 32"
           % " / ".join("%.4f" % r for r in ratios))

    # 6. convergence
    text = []
    worst = 0.0
    for (h, beam, d) in geometries:
        for kh in (0.5, 1.5):
            w = omega_from_kh(kh, h, g)
            vals = [hydrodynamics(h, 0.5 * beam, d, w, n, None, rho, g) for n in (modes, 2 * modes)]
            ch = []
            for key in ("A", "B"):
                m0, m1 = vals[0][key], vals[1][key]
                scale = np.sqrt(np.outer(np.diag(m1), np.diag(m1)))
                for (i, j) in ((0, 0), (1, 1), (2, 2), (0, 2)):
                    ch.append(abs(m1[i, j] - m0[i, j]) / scale[i, j])
            f0, f1 = vals[0]["F"], vals[1]["F"]
            ch.extend(np.abs(f1 - f0) / np.abs(f1))
            ch.append(abs(vals[1]["R"] - vals[0]["R"]))
            ch.append(abs(vals[1]["T"] - vals[0]["T"]))
            worst = max(worst, max(ch))
            text.append("%g/%g/%g kh %g: %.1e" % (h, beam, d, kh, max(ch)))
    report("6 modes N = %d vs 2N: max rel. change" % modes, worst < 1e-3, "; ".join(text))

    # 7. energy with the motions and a heave PTO
    err = 0.0
    for (h, beam, d) in geometries:
        b = 0.5 * beam
        bd = body(h, b, d, rho=rho, g=g)
        for x in hyd[(h, beam, d)]:
            for dof, bpto in (("heave", 0.0), ("heave", 0.5 * x["B"][1, 1]),
                              ("pitch", 2.0 * x["B"][2, 2])):
                mo = motions(x, bd, dof, bpto, 0.0, (0.0, 0.0, 0.0))
                e = abs(mo["R_tot"]) ** 2 + abs(mo["T_tot"]) ** 2 + mo["power"] / mo["W_inc"]
                err = max(err, abs(e - 1.0))
    report("7 |R_tot|^2 + |T_tot|^2 + P/W_inc = 1", err < 1e-6,
           "free body, PTO 0 / B33/2 on heave / 2 B55 on pitch: max |..-1| = %.1e" % err)

    # 8. thin barrier, deep water: Ursell (1947), |R| = pi I_1(Kd) / sqrt(pi^2 I_1^2 + K_1^2)
    text = []
    worst = 0.0
    for kd in (0.5, 1.0, 2.0):
        kk = kd                                   # d = 1
        hh = 8.0 / kk
        w = math.sqrt(g * kk * math.tanh(kk * hh))
        hd = hydrodynamics(hh, 1e-4, 1.0, w, int(round(20 * hh)), None, rho, g)
        i1, k1 = bessel_i1_k1(kd)
        r_u = math.pi * i1 / math.hypot(math.pi * i1, k1)
        worst = max(worst, abs(abs(hd["R"]) - r_u))
        text.append("Kd %g: %.5f vs %.5f" % (kd, abs(hd["R"]), r_u))
    report("8 thin barrier b = 1e-4 d, kh = 8: Ursell", worst < 1e-3, "|R| " + "; ".join(text))

    # 9. the projections against quadrature
    err = 0.0
    for (h, beam, d) in geometries:
        w = omega_from_kh(1.0, h, g)
        k, kn = wavenumbers(w, h, 60, g)
        inner = int(round(60 * (h - d) / h))
        a = projections(h, 0.5 * beam, d, k, kn, inner)
        q = _quadrature_projections(h, 0.5 * beam, d, k, kn, inner)
        for key in ("G", "wall0", "wall1", "gap2"):
            err = max(err, float(np.max(np.abs(a[key] - q[key]))) / h ** 2)
    report("9 projections = quadrature", err < 1e-10, "max |diff| / h^2 = %.1e" % err)

    # 10. the pitch axis: about (0, 0) or (0, z_G), the same motion
    err = 0.0
    for (h, beam, d) in geometries:
        b = 0.5 * beam
        b0 = body(h, b, d, rho=rho, g=g, height=3.0 * d)
        bg = body(h, b, d, rho=rho, g=g, height=3.0 * d, z_ref=b0["z_G"])
        for x in hyd[(h, beam, d)]:
            x0 = motions(x, b0)["X"]
            xg = motions(move_reference(x, bg["z_ref"]), bg)["X"]
            back = np.array([xg[0] - bg["z_ref"] * xg[2], xg[1], xg[2]])
            err = max(err, float(np.max(np.abs(back - x0) / np.max(np.abs(x0)))))
    report("10 pitch about (0, 0) or (0, z_G): same motion", err < 1e-9,
           "height 3d (z_G = d/2), pitch and surge at the two points: max rel. diff %.1e" % err)
    print("%d of %d checks passed (%.1f s)" % (sum(results), len(results), time.time() - t0),
          file=out)
    return all(results)


# ---------------------------------------------------------------------------

def parse_list(text, name):
    try:
        if ":" in text:
            lo, hi, n = text.split(":")
            values = list(np.linspace(float(lo), float(hi), int(n)))
        else:
            values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("%r: expected LO:HI:N or v1,v2,..." % text)
    if not values or min(values) <= 0.0 or not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError("%r: %s must be finite and > 0" % (text, name))
    return values


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--depth", type=float, default=0.6, help="water depth h [m] (0.6)")
    ap.add_argument("--beam", type=float, default=0.4, help="beam B = 2b [m] (0.4)")
    ap.add_argument("--draft", type=float, default=0.1, help="draft d [m], 0 < d < h (0.1)")
    ap.add_argument("--periods", type=lambda s: parse_list(s, "periods"),
                    help="wave periods [s], v1,v2,... or LO:HI:N")
    ap.add_argument("--kh", type=lambda s: parse_list(s, "kh"), help="kh values instead")
    ap.add_argument("--mass", type=float, help="mass per metre [kg/m] (rho B d)")
    ap.add_argument("--zg", type=float, help="z of the centre of gravity [m] (height/2 - d)")
    ap.add_argument("--inertia", type=float,
                    help="moment of inertia about the CoG [kg m] (m (B^2 + height^2)/12)")
    ap.add_argument("--height", type=float, help="body height for the defaults [m] (d)")
    ap.add_argument("--pitch-about", choices=("waterplane", "cog"), default="waterplane",
                    help="pitch axis and reference point: (0, 0) or (0, z_G)")
    ap.add_argument("--pto-dof", choices=DOF, help="degree of freedom of a linear PTO")
    ap.add_argument("--pto-damping", type=float, default=0.0, help="PTO damping [SI per m]")
    ap.add_argument("--pto-stiffness", type=float, default=0.0, help="PTO stiffness [SI per m]")
    ap.add_argument("--mooring", default="0,0,0", help="K11,K33,K55 mooring stiffness")
    ap.add_argument("--fixed", action="store_true", help="body held fixed (X = 0)")
    ap.add_argument("--modes", type=int, default=DEFAULT_MODES, help="outer evanescent modes N")
    ap.add_argument("--inner", type=int, help="inner modes M (round(N (h-d)/h))")
    ap.add_argument("--rho", type=float, default=RHO)
    ap.add_argument("--g", type=float, default=GRAVITY)
    ap.add_argument("--json", help="write the table (complex values as [re, im]) to FILE")
    ap.add_argument("--plot", help="PNG of A33, B33, |F3| and the RAOs against the period")
    ap.add_argument("--check", action="store_true", help="run the self-checks instead")
    args = ap.parse_args(argv)
    if args.modes < 4 or (args.inner is not None and args.inner < 1):
        ap.error("--modes must be >= 4 and --inner >= 1")
    if not (args.rho > 0.0 and args.g > 0.0):
        ap.error("--rho and --g must be > 0")
    if args.check:
        geometries = [(0.6, 0.4, 0.1), (1.0, 1.0, 0.5)]
        return 0 if run_checks(geometries, args.modes, args.rho, args.g) else 1
    h, beam, d = args.depth, args.beam, args.draft
    b = 0.5 * beam
    try:
        check_geometry(h, b, d)
        mooring = [float(v) for v in args.mooring.split(",")]
        if len(mooring) != 3:
            raise InputError("--mooring: three values K11,K33,K55")
    except (InputError, ValueError) as e:
        ap.error(str(e))
    for name, v in (("--mass", args.mass), ("--inertia", args.inertia)):
        if v is not None and not (v > 0.0 and math.isfinite(v)):
            ap.error("%s = %g: must be > 0" % (name, v))
    if args.height is not None and not (args.height >= d and math.isfinite(args.height)):
        ap.error("--height = %g: must be >= the draft %g" % (args.height, d))
    if args.zg is not None and not math.isfinite(args.zg):
        ap.error("--zg must be finite")
    if not (args.pto_damping >= 0.0 and math.isfinite(args.pto_stiffness)) or not all(
            map(math.isfinite, mooring)):
        ap.error("--pto-damping must be >= 0; stiffnesses finite")
    if args.pto_dof is None and (args.pto_damping or args.pto_stiffness):
        ap.error("--pto-damping/--pto-stiffness need --pto-dof")
    if args.kh:
        omegas = [omega_from_kh(kh, h, args.g) for kh in args.kh]
    else:
        periods = args.periods or [0.8, 1.0, 1.2, 1.5, 2.0]
        omegas = [2.0 * math.pi / t for t in periods]
    bd0 = body(h, b, d, args.mass, args.zg, args.inertia, args.height, 0.0, args.rho, args.g)
    z_ref = bd0["z_G"] if args.pitch_about == "cog" else 0.0
    bd = body(h, b, d, args.mass, args.zg, args.inertia, args.height, z_ref, args.rho, args.g)
    rows, records = [], []
    for w in omegas:
        hd = move_reference(hydrodynamics(h, b, d, w, args.modes, args.inner, args.rho, args.g),
                            z_ref)
        mo = motions(hd, bd, args.pto_dof, args.pto_damping, args.pto_stiffness, mooring,
                     args.fixed)
        rows.append(table_row(hd, mo))
        records.append(json_record(hd, mo))
    print("rectangle h = %g m, B = %g m, d = %g m; m = %g kg/m, z_G = %g m, I_G = %g kg m, "
          "C33 = %g N/m^2, C55 = %g N; pitch about (0, %g); N = %d outer modes, M = %d inner"
          % (h, beam, d, bd["mass"], bd["z_G"], bd["I_G"], bd["C"][1, 1], bd["C"][2, 2], z_ref,
             args.modes, hd["inner"]))
    if args.pto_dof:
        print("PTO on %s: damping %g, stiffness %g" % (args.pto_dof, args.pto_damping,
                                                       args.pto_stiffness))
    if any(mooring) or args.fixed:
        print("mooring K = %s%s" % (mooring, ", body fixed" if args.fixed else ""))
    print("per metre width, per unit incident amplitude A (wave from x = -inf); X5 in rad, "
          "k the wavenumber; R, T of the fixed body, R_m, T_m with its motion")
    print_table(rows)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(dict(depth=h, beam=beam, draft=d, mass=bd["mass"], z_G=bd["z_G"],
                           I_G=bd["I_G"], C33=bd["C"][1, 1], C55=bd["C"][2, 2], z_ref=z_ref,
                           modes=args.modes, inner=hd["inner"], rho=args.rho, g=args.g,
                           pto=dict(dof=args.pto_dof, damping=args.pto_damping,
                                    stiffness=args.pto_stiffness),
                           mooring=mooring, fixed=args.fixed,
                           order=list(DOF), rows=records), f, indent=1)
    if args.plot:
        plot(args.plot, rows, h, beam, d)
    return 0


def plot(path, rows, h, beam, d):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = [c for c, _ in COLUMNS]
    col = {c: np.array([r[i] for r in rows]) for i, c in enumerate(names)}
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(col["T"], col["A33"] / (RHO * beam * d), "o-", label="A33 / (rho B d)")
    ax[0].plot(col["T"], col["B33"] / (RHO * beam * d * col["omega"]), "s-",
               label="B33 / (rho B d w)")
    ax[0].plot(col["T"], col["|R|"], "^-", label="|R| (fixed)")
    ax[1].plot(col["T"], col["|X1|/A"], "o-", label="|X1|/A")
    ax[1].plot(col["T"], col["|X3|/A"], "s-", label="|X3|/A")
    ax[1].plot(col["T"], col["|X5|/kA"], "^-", label="|X5|/(kA)")
    for a in ax:
        a.set_xlabel("T [s]")
        a.grid(True, alpha=0.3)
        a.legend()
    fig.suptitle("rectangle, linear theory: h = %g m, B = %g m, d = %g m" % (h, beam, d))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
