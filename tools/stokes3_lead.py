#!/usr/bin/python3
"""Crest lead of a steep regular wave over Stokes-2 theory from third-order dispersion.

  stokes3_lead.py --height H --period T --depth d --x0 X0 X [X ...]

At a fixed period, third-order Stokes theory (Stokes' first definition of the phase speed)
has  omega^2 = g k tanh(kd) [1 + (kA)^2 (9 - 10 s^2 + 9 s^4) / (8 s^4)],  s = tanh(kd),
A = H/2, while Stokes-2 keeps the linear k. A wave that leaves a generation zone at X0 with
Stokes-2's phase then runs ahead of Stokes-2 by (k2 - k3)(X - X0)/omega seconds at X.
Used in docs/validation/regular_cases_coupled.md (case 6) and fnpf_regular_case10.md (case 10).
"""
import argparse
import math


def solve(f, k):
    for _ in range(100):
        h = 1e-7 * k
        step = f(k) / ((f(k + h) - f(k - h)) / (2 * h))
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--height", type=float, required=True, help="wave height H [m]")
    ap.add_argument("--period", type=float, required=True, help="wave period T [s]")
    ap.add_argument("--depth", type=float, required=True, help="water depth d [m]")
    ap.add_argument("--x0", type=float, required=True, help="where the wave leaves the generation zone [m]")
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("x", type=float, nargs="+", help="gauge positions [m]")
    a = ap.parse_args()
    w, g, d, A = 2 * math.pi / a.period, a.g, a.depth, 0.5 * a.height
    k2 = solve(lambda k: g * k * math.tanh(k * d) - w * w, w * w / g + 1.0)

    def third(k):
        s = math.tanh(k * d)
        return g * k * s * (1 + (k * A) ** 2 * (9 - 10 * s ** 2 + 9 * s ** 4) / (8 * s ** 4)) - w * w

    k3 = solve(third, k2)
    print("k (Stokes-2, linear) %.5f 1/m, k (third order) %.5f 1/m" % (k2, k3))
    for x in a.x:
        print("x = %6.2f m: crest lead over Stokes-2 %.4f s" % (x, (k2 - k3) * (x - a.x0) / w))


if __name__ == "__main__":
    main()
