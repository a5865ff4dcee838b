#!/usr/bin/python3
"""The decay rate that the SPH's viscous term alone gives a linear standing wave: the
scheme's own dissipation model, evaluated on its particle lattice.

The wave of cases/verification/sph_standing_wave.yaml, eta = A cos(k x) cos(omega t) in a
tank of length L = pi / k and depth d, has the velocity of linear theory
  u = A omega cosh(k (z + d)) / sinh(k d) sin(k x) sin(omega t),
  w = -A omega sinh(k (z + d)) / sinh(k d) cos(k x) sin(omega t).
The still lattice (spacing dx, volumes dx^2, z < 0, walls and bed without ghosts: the
budget's water pairs) is given this velocity, and the viscous term's power
  P = 1/2 sum_i sum_j V_i V_j q_ij |F_ij| (u_ji . r_ji)     (sph/dissipation.hpp)
with q_ij of sph/rhs.hpp (artificial or riemann) is averaged over a period. With the wave's
energy E_w = rho g A^2 L / 4 the amplitude decays at gamma = -<P> / (2 E_w). For the
artificial viscosity this is the lattice's counterpart of 2 nu k^2, nu = alpha h c0 / 8;
for the riemann viscosity, quadratic in the approach speed, P grows as A^3 and gamma as A.

usage: sph_dissipation_model.py [--dx 0.01] [--amplitude 0.04] [--viscosity artificial|riemann]
                                [--alpha 0.01] [--limiter 3] [--c0 auto] [--kernel gaussian]
"""
import argparse
import math
import sys

import numpy as np


def kernel_F(r2, h, kernel):
    """W'(r)/r (<= 0) and the support radius."""
    if kernel == "gaussian":
        norm = 1.0 / (math.pi * h * h * (1.0 - 10.0 * math.exp(-9.0)))
        F = np.where(r2 < 9.0 * h * h, -2.0 / (h * h) * norm * np.exp(-r2 / (h * h)), 0.0)
        return F, 3.0 * h
    norm = 7.0 / (4.0 * math.pi * h * h)
    q = np.sqrt(r2) / h
    F = np.where(q < 2.0, norm * (-5.0) * q * (1.0 - 0.5 * q) ** 3 / (h * h) / np.maximum(q, 1e-12), 0.0)
    return F, 2.0 * h


def model(dx, A, viscosity, alpha, limiter, c0, kernel, depth=0.5, length=1.0, rho0=1000.0, g=9.81,
          h_over_dx=1.33, samples=24):
    k = math.pi / length
    omega = math.sqrt(g * k * math.tanh(k * depth))
    h = h_over_dx * dx
    if c0 is None:
        c0 = 10.0 * math.sqrt(g * depth)
    nx, nz = int(round(length / dx)), int(round(depth / dx))
    X, Z = np.meshgrid((np.arange(nx) + 0.5) * dx, -depth + (np.arange(nz) + 0.5) * dx, indexing="ij")
    x, z = X.ravel(), Z.ravel()
    V = dx * dx
    _, support = kernel_F(np.zeros(1), h, kernel)
    m = int(math.ceil(support / dx))
    offsets = [(a, b) for a in range(-m, m + 1) for b in range(-m, m + 1)
               if (a or b) and (a * a + b * b) * dx * dx < support * support]
    idx = np.arange(nx * nz).reshape(nx, nz)
    I, J, RX, RZ = [], [], [], []
    for a, b in offsets:  # pairs of the lattice (i -> j = i + offset)
        i0, i1 = max(0, -a), min(nx, nx - a)
        k0, k1 = max(0, -b), min(nz, nz - b)
        if i0 >= i1 or k0 >= k1:
            continue
        src = idx[i0:i1, k0:k1].ravel()
        dst = idx[i0 + a:i1 + a, k0 + b:k1 + b].ravel()
        I.append(src), J.append(dst)
        RX.append(np.full(src.size, a * dx)), RZ.append(np.full(src.size, b * dx))
    I, J, RX, RZ = map(np.concatenate, (I, J, RX, RZ))
    r2 = RX * RX + RZ * RZ
    F, _ = kernel_F(r2, h, kernel)
    absF = -F
    cu = A * omega * np.cosh(k * (z + depth)) / math.sinh(k * depth) * np.sin(k * x)
    cw = -A * omega * np.sinh(k * (z + depth)) / math.sinh(k * depth) * np.cos(k * x)
    ur_amp = (cu[J] - cu[I]) * RX + (cw[J] - cw[I]) * RZ  # u_ji . r_ji at sin(omega t) = 1
    powers = []
    for s in (np.arange(samples) + 0.5) / samples * math.pi:  # omega t over half a period
        ur = ur_amp * math.sin(s)
        if viscosity == "artificial":
            q = -alpha * h * c0 * rho0 * ur / r2
        else:
            dU = np.maximum(-ur / np.sqrt(r2), 0.0)
            q = rho0 * np.minimum(limiter * dU, c0) * dU  # 2 rho_i rho_j / (rho_i + rho_j) = rho0
        powers.append(0.5 * np.sum(V * V * q * absF * ur))
    P = float(np.mean(powers))
    E_w = rho0 * g * A * A * length / 4.0
    return {"gamma": -P / (2.0 * E_w), "power": P, "wave_energy": E_w, "omega": omega,
            "nu_theory_gamma": 2.0 * (alpha * h * c0 / 8.0) * k * k, "c0": c0}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=0.01)
    ap.add_argument("--amplitude", type=float, default=0.04)
    ap.add_argument("--viscosity", choices=["artificial", "riemann"], default="riemann")
    ap.add_argument("--alpha", type=float, default=0.01)
    ap.add_argument("--limiter", type=float, default=3.0)
    ap.add_argument("--c0", type=float, default=None)
    ap.add_argument("--kernel", choices=["gaussian", "wendland_c2"], default="gaussian")
    a = ap.parse_args()
    r = model(a.dx, a.amplitude, a.viscosity, a.alpha, a.limiter, a.c0, a.kernel)
    print("%s viscosity, dx = %g, A = %g: the lattice's decay rate gamma = %.5f /s "
          "(c0 = %.3f m/s; 2 nu k^2 of the artificial viscosity: %.5f /s)"
          % (a.viscosity, a.dx, a.amplitude, r["gamma"], r["c0"], r["nu_theory_gamma"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
