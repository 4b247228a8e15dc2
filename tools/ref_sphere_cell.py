#!/usr/bin/env python3
"""Independent reference values of the spherical cell (docs/MODEL.md §11,
src/problems/cell/sphere.rs) for tests/sphere_cell.rs.  Python 3 + NumPy (+ mpmath for the
far-field exponent, from tools/ref_sphere_far_field.py).  Run from the repository root:

    nice -n 10 python3 tools/ref_sphere_cell.py [CASE ...]

Independent of the library's route in every part:

* formulation: the equilibrium in nominal (first Piola) stresses in the reference radius,
  dP_r/dR + 2 (P_r - P_t)/R = 0, with P_i = l_i I_i for F = diag(lr, lt, lt) (the library
  integrates the Cauchy form d sigma_rr/dr + 2 (sigma_rr - sigma_tt)/r = 0);
* stress: I_a = int_0^1 T(e) c^2/|m| dc, I_t = int_0^1 T(e) (1 - c^2)/(2 |m|) dc by fixed
  80-point Gauss-Legendre on each side of the crossover cone (the library: adaptive panels);
* partial derivatives dP_r/dlr, dP_r/dlt by the complex step (the library: dual numbers);
* integrator: classical RK4 in x = ln R on a graded mesh (uniform in xi, x = X (e^(2 xi) - 1)/(e^2 - 1),
  fine at the cell; for the bounded sphere x = X (xi - sin(2 pi xi)/(2 pi)), fine at both ends) at three step counts, Richardson-extrapolated twice (orders 4 and 5; the
  library: adaptive Dormand-Prince 8 at rtol 1e-13); the last correction is printed as the error
  estimate;
* far field: n3 from the equilibrium of the linearized stresses (the same quadrature, a secant
  root in n; not the septic), and the curvature h of the start er = n3 eps + h eps^2 from the
  invariance of that curve under the flow (a secant root in h at eps = 1e-4, 1e-5,
  extrapolated to 0);
* infinite medium: the amplitude of the start at R0 = 200 is found by the secant method so that
  u(Rc) = -uc at x = 0 (the library integrates one trajectory and places the cell by an event);
* finite sphere u(R_out) = 0: secant on the slope er(R_out) (the library: Newton with the
  variational equation).
"""
import math
import os
import sys
import numpy as np


XG, WG = np.polynomial.legendre.leggauss(40)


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
    # The branch by the signs of the real strains: at et = 0 exactly (the sphere's outer edge)
    # the cone sqrt(-et2/...) is not analytic in et, and the complex step must not see it.
    a, t = complex(er).real, complex(et).real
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
R0 = 200.0


def rhs(law, y):
    ep, er = y
    a = nominal(law, er + 1j * H, ep)
    b = nominal(law, er, ep + 1j * H)
    pr, pt = a[0].real, a[1].real
    pr_lr = a[0].imag / H
    pr_lt = b[0].imag / H
    dep = er - ep
    der = (-2 * (pr - pt) - pr_lt * dep) / pr_lr
    return np.array([dep, der])


GRADE = 2.0


def rk4(law, x0, x1, y0, n, both=False):
    """RK4 from x0 to x1 in n steps uniform in xi, x = x1 + (x0 - x1) g(xi), xi from 1 to 0:
    g(xi) = (e^(GRADE xi) - 1)/(e^GRADE - 1) (the steps shrink toward x1), or with `both`
    g(xi) = xi - sin(2 pi xi)/(2 pi), whose steps shrink toward both ends: the bounded
    sphere starts at ep = 0, where the crossover cone opens as sqrt(-ep) and the right-hand
    side is not smooth in x; in xi it is (dx/dxi vanishes to second order there)."""
    d = x0 - x1
    k = d / math.expm1(GRADE)
    if both:
        f = lambda xi, y: rhs(law, y) * (d * (1 - math.cos(2 * math.pi * xi)))
    else:
        f = lambda xi, y: rhs(law, y) * (k * GRADE * math.exp(GRADE * xi))
    h = -1.0 / n
    y = np.array(y0, dtype=float)
    xi = 1.0
    for _ in range(n):
        k1 = f(xi, y)
        k2 = f(xi + 0.5 * h, y + 0.5 * h * k1)
        k3 = f(xi + 0.5 * h, y + 0.5 * h * k2)
        k4 = f(xi + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        xi += h
    return y


def far_exponent(law):
    """n3 from (1 - n) sigma_rr - 2 sigma_tt = 0 for the strain (n, -1, -1) (scaled by 1e-14,
    where the geometric nonlinearity is below the rounding)."""
    def g(n):
        t = 1e-14
        ia, it = averages(Law(law.eta, math.inf), n * t, -t)
        return ((1 - n) * ia - 4 * it / 2).real / t

    return secant(g, 1.5, 1.6)


def far_curvature(law, n3):
    """h with der/ds(flow) = (n3 + 2 h t)(d eps/ds) on (ep, er) = (-t, n3 t + h t^2), solved at
    t = 1e-4 and 1e-5 (error O(t)) and extrapolated to t = 0."""
    def at(t):
        def f(h):
            y = np.array([-t, n3 * t + h * t * t])
            dep, der = rhs(law, y)
            return (der + (n3 + 2 * h * t) * dep) / (t * t)

        return secant(f, 0.0, 0.1)

    return (10 * at(1e-5) - at(1e-4)) / 9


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
        n3, hc = law.far
        x0 = math.log(R0)
        n = max(4, round(x0 / h))

        def y_start(ln_a):
            eps = math.exp(ln_a) * R0 ** (-n3 - 1)
            return [-eps, n3 * eps + hc * eps * eps]

        p = secant(lambda la: cond(rk4(law, x0, 0.0, y_start(la), n)), start, start + 1e-3)
        y0 = y_start(p)
        x_top = x0
    else:
        x0 = math.log(outer)
        n = max(4, round(x0 / h))
        p = secant(lambda sg: cond(rk4(law, x0, 0.0, [0.0, sg], n, True)), start, start * 1.001)
        y0 = [0.0, p]
        x_top = x0
    both = outer is not None
    yc = rk4(law, x_top, 0.0, y0, n, both)
    n2 = max(4, round((x_top - math.log(2.0)) / h))
    # u at R = 2: the same kind of mesh toward ln 2.
    y2 = rk4(law, x_top, math.log(2.0), y0, n2, both)
    return np.array([1 + yc[1], sigma_rr(law, yc), -yc[0], 2 * y2[0]]), p


CASES = [
    # name, eta, eps*, load, outer, start parameter (ln A, or er(R_out))
    ("paper_0.05_0.3_uc0.3_inf", 0.05, 0.3, ("contraction", 0.3), None, math.log(0.3)),
    ("paper_0.5_0.3_uc0.2_inf", 0.5, 0.3, ("contraction", 0.2), None, math.log(0.2)),
    ("linear_uc0.3_inf", 1.0, math.inf, ("contraction", 0.3), None, math.log(0.3)),
    ("paper_0.05_0.3_T0.05_inf", 0.05, 0.3, ("traction", 0.05), None, math.log(0.2)),
    ("paper_0.05_0.3_uc0.3_R10", 0.05, 0.3, ("contraction", 0.3), 10.0, None),
    ("paper_0.5_inf_uc0.1_R5", 0.5, math.inf, ("contraction", 0.1), 5.0, None),
]

if __name__ == "__main__":
    only = sys.argv[1:]
    for name, eta, es, load, outer, start in CASES:
        if only and name not in only:
            continue
        law = Law(eta, es)
        n3 = far_exponent(law)
        if outer is None:
            law.far = (n3, far_curvature(law, n3))
        else:
            # The linear annulus u = a R^-n3 + b R^(n3-1) with u(R_out) = 0, u(1) = -uc.
            g = 2 * n3 - 1
            start = g * load[1] * outer ** (-n3 - 1) / -math.expm1(-g * math.log(outer))
        res = []
        p = start
        # The step levels: FINE=1 halves them (a check of the extrapolated values).
        levels = (0.02, 0.01, 0.005)
        if os.environ.get("FINE") == "1":
            levels = tuple(x / 2 for x in levels)
        for h in levels:
            r, p = solve(law, load, outer, h, p)
            res.append(r)
        r1 = (16 * res[1] - res[0]) / 15
        r2 = (16 * res[2] - res[1]) / 15
        best = (32 * r2 - r1) / 31
        err = np.max(np.abs(best - r2) / np.abs(best))
        print(f"{name}: lambda_r_c = {best[0]!r}, traction = {best[1]!r}, "
              f"contraction = {best[2]!r}, u(2) = {best[3]!r}  # est. rel. error {err:.1e}",
              flush=True)
