#!/usr/bin/env python3
"""Independent reference values of the spherical cell (docs/MODEL.md §11,
src/problems/cell/sphere.rs) for tests/sphere_cell.rs.  Python 3 + NumPy (+ mpmath for the
far-field exponent, from tools/ref_sphere_far_field.py).  Run from the repository root:

    nice -n 10 python3 tools/ref_sphere_cell.py

Independent of the library's route in every part:

* formulation: the equilibrium in nominal (first Piola) stresses in the reference radius,
  dP_r/dR + 2 (P_r - P_t)/R = 0, with P_i = l_i I_i for F = diag(lr, lt, lt) (the library
  integrates the Cauchy form d sigma_rr/dr + 2 (sigma_rr - sigma_tt)/r = 0);
* stress: I_a = int_0^1 T(e) c^2/|m| dc, I_t = int_0^1 T(e) (1 - c^2)/(2 |m|) dc by fixed
  80-point Gauss-Legendre on each side of the crossover cone (the library: adaptive panels);
* partial derivatives dP_r/dlr, dP_r/dlt by the complex step (the library: dual numbers);
* integrator: classical fixed-step RK4 in x = ln R at three step sizes, Richardson-extrapolated
  twice (orders 4 and 5; the library: adaptive Dormand-Prince 8 at rtol 1e-13); the last
  correction is printed as the error estimate;
* infinite medium: the amplitude A of the start u = -A R0^-n3, er = n3 A R0^-n3-1 at
  R0 = 1e4 (first order only) is found by the secant method so that u(Rc) = -uc at x = 0 (the
  library integrates one trajectory and places the cell by an event);
* finite sphere u(R_out) = 0: secant on the slope er(R_out) (the library: Newton with the
  variational equation).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ref_sphere_far_field as rff  # noqa: E402

XG, WG = np.polynomial.legendre.leggauss(80)


class Law:
    def __init__(self, eta, eps_star):
        self.eta, self.es = eta, eps_star

    def taut(self, e):
        if math.isinf(self.es):
            return e
        return e / (1 - e / self.es) ** 2

    def buckled(self, e):
        return self.eta * e


def piece(law, lo, hi, ea2, et2, taut):
    """int_lo^hi of [T c^2/|m|, T (1 - c^2)/(2|m|)] (complex-safe)."""
    c = 0.5 * (hi + lo) + 0.5 * (hi - lo) * XG
    w = 0.5 * (hi - lo) * WG
    g = et2 + (ea2 - et2) * c * c  # |m|^2 - 1
    m = np.sqrt(1 + g)
    e = g / (m + 1)
    t = law.taut(e) if taut else law.buckled(e)
    f = t / m
    return np.sum(w * f * c * c), np.sum(w * f * (1 - c * c)) / 2


def averages(law, er, et):
    ea2, et2 = er * (2 + er), et * (2 + et)
    a, t = complex(ea2).real, complex(et2).real
    if a > 0 > t:
        c0 = np.sqrt(-et2 / (ea2 - et2))
        b = piece(law, 0.0, c0, ea2, et2, False)
        u = piece(law, c0, 1.0, ea2, et2, True)
        return b[0] + u[0], b[1] + u[1]
    if a >= 0 and t >= 0:
        return piece(law, 0.0, 1.0, ea2, et2, True)
    if a <= 0 and t <= 0:
        return piece(law, 0.0, 1.0, ea2, et2, False)
    raise ValueError("radial fibers buckled: not met in a contracting cell")


def nominal(law, er, et):
    ia, it = averages(law, er, et)
    return (1 + er) * ia, (1 + et) * it


H = 1e-30


def rhs(law, y):
    ep, er = y
    pr, pt = nominal(law, er, ep)
    pr_lr = nominal(law, er + 1j * H, ep)[0].imag / H
    pr_lt = nominal(law, er, ep + 1j * H)[0].imag / H
    dep = er - ep
    der = (-2 * (pr.real - pt.real) - pr_lt * dep) / pr_lr
    return np.array([dep, der])


def rk4(law, x0, x1, y0, n):
    h = (x1 - x0) / n
    y = np.array(y0, dtype=float)
    for _ in range(n):
        k1 = rhs(law, y)
        k2 = rhs(law, y + 0.5 * h * k1)
        k3 = rhs(law, y + 0.5 * h * k2)
        k4 = rhs(law, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y


def secant(f, x0, x1, tol=1e-14):
    """Secant iteration; stops on a step below tol relative (the residual's rounding, ~1e-16,
    bounds what is reachable) or when the residual stops changing."""
    f0, f1 = f(x0), f(x1)
    for _ in range(30):
        if f1 == f0 or f1 == 0.0:
            return x1
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        x0, f0, x1 = x1, f1, x2
        if abs(x1 - x0) <= tol * abs(x1):
            return x1
        f1 = f(x1)
    raise RuntimeError("secant did not converge")


def sigma_rr(law, y):
    ep, er = y
    pr, _ = nominal(law, er, ep)
    return pr.real / (1 + ep) ** 2


def solve(law, load, outer, h, start):
    """(outputs, parameter): boundary lambda_r, traction, contraction, u at R = 2."""
    kind, val = load

    def cond(y):
        return (-y[0] - val) if kind == "contraction" else (sigma_rr(law, y) - val)

    if outer is None:
        n3 = float(rff.n3(law.eta)[0])
        x0 = math.log(1e4)
        n = max(4, round(x0 / h))

        def y_start(ln_a):
            eps = math.exp(ln_a) * 1e4 ** (-n3 - 1)
            return [-eps, n3 * eps]

        p = secant(lambda la: cond(rk4(law, x0, 0.0, y_start(la), n)), start, start + 1e-3)
        y0 = y_start(p)
        x_top = x0
    else:
        x0 = math.log(outer)
        n = max(4, round(x0 / h))
        p = secant(lambda sg: cond(rk4(law, x0, 0.0, [0.0, sg], n)), start, start * 1.001)
        y0 = [0.0, p]
        x_top = x0
    yc = rk4(law, x_top, 0.0, y0, n)
    n2 = max(4, round((x_top - math.log(2.0)) / h))
    y2 = rk4(law, x_top, math.log(2.0), y0, n2)
    return np.array([1 + yc[1], sigma_rr(law, yc), -yc[0], 2 * y2[0]]), p


CASES = [
    # name, eta, eps*, load, outer, start parameter (ln A, or er(R_out))
    ("paper_0.05_0.3_uc0.3_inf", 0.05, 0.3, ("contraction", 0.3), None, math.log(0.3)),
    ("paper_0.5_0.3_uc0.2_inf", 0.5, 0.3, ("contraction", 0.2), None, math.log(0.2)),
    ("linear_uc0.3_inf", 1.0, math.inf, ("contraction", 0.3), None, math.log(0.3)),
    ("paper_0.05_0.3_T0.05_inf", 0.05, 0.3, ("traction", 0.05), None, math.log(0.2)),
    ("paper_0.05_0.3_uc0.3_R10", 0.05, 0.3, ("contraction", 0.3), 10.0, 0.01),
    ("paper_0.5_inf_uc0.1_R5", 0.5, math.inf, ("contraction", 0.1), 5.0, 0.01),
]

if __name__ == "__main__":
    for name, eta, es, load, outer, start in CASES:
        law = Law(eta, es)
        res = []
        p = start
        for h in (0.02, 0.01, 0.005):
            r, p = solve(law, load, outer, h, p)
            res.append(r)
        r1 = (16 * res[1] - res[0]) / 15
        r2 = (16 * res[2] - res[1]) / 15
        best = (32 * r2 - r1) / 31
        err = np.max(np.abs(best - r2) / np.abs(best))
        print(f"{name}: lambda_r_c = {best[0]!r}, traction = {best[1]!r}, "
              f"contraction = {best[2]!r}, u(2) = {best[3]!r}  # est. rel. error {err:.1e}",
              flush=True)
