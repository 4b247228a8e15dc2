"""Uniaxial references at large axial stretch (laws without a lock), for both kernels.

At large l1 the crossover angle a0 approaches pi/2 (cos a0 ~ 1/l1) and the branch point of |m|
at a = pi/2 + i atanh(l2/l1) comes within ~1/l1 of the taut interval [0, a0]; a quadrature in the
angle that does not grade its panels toward it loses digits from l1 ~ 30 on. This script is
independent of the code under test (which grades Gauss-Legendre panels in the angle and uses
Carlson's R_D on the buckled side): mpmath at 40 digits, the reduced integrals

    I_ij(l1, l2) = int_0^{pi/2} T(e) w_ij(a) / |m|^p da,   |m|^2 = l1^2 cos^2 a + l2^2 sin^2 a,

(w_22 = sin^2 a, w_11 = cos^2 a; p = 1 virial, p = 2 unit; T = e taut, eta e buckled) written in
the variable u of

    b = pi/2 - a,   tan b = r sinh u,   r = l2/l1,

in which the branch point is gone: with q = 1 + r^2 sinh^2 u,

    sin^2 a = 1/q,   cos^2 a = r^2 sinh^2 u/q,   |m| = l2 cosh u / sqrt(q),   da = -r cosh u du/q,

every factor is an entire function of u on the real line, the whole quarter turn is u in
[0, inf), the crossover a0 is at u0 = asinh(cot(a0)/r) (a kink, a breakpoint), and the only
other feature, the turn of q at r sinh u = 1, gets breakpoints around u = asinh(1/r). (The
earlier version of this script integrated in the angle with ~150 geometric breakpoints and took
hours for the virial kernel at l1 = 100, whose l2 is e^-157.)

The lateral root x = ln l2 of I_22 = 0 is found by the secant method from the large-stretch
asymptote and confirmed by a sign change; each case is checked by recomputing I_22 at the root
at 60 digits with every panel halved.

Writes tests/data/uniaxial_large_reference.json.
Run: nice -n 10 python3 tools/ref_uniaxial_large.py   (from the repository root; about a minute)
"""
import json
import os

import mpmath as mp

mp.mp.dps = 40


def integrals(eta, p, l1, l2, refine=1, only22=False):
    """(I_11, I_22) in the u variable (see the module docstring)."""
    r = l2 / l1

    def parts(u):
        sh = mp.sinh(u)
        q = 1 + (r * sh) ** 2
        m = l2 * mp.cosh(u) / mp.sqrt(q)
        e = m - 1
        t = e if e >= 0 else eta * e
        jac = r * mp.cosh(u) / q
        base = t / m ** p * jac / q
        return base, base * (r * sh) ** 2

    c0sq = (1 - l2 ** 2) / (l1 ** 2 - l2 ** 2)  # cos^2 a0 (eq:astar)
    cot0 = mp.sqrt(c0sq / (1 - c0sq))
    u0 = mp.asinh(cot0 / r)
    u1 = mp.asinh(1 / r)
    pts = {mp.mpf(0), u0}
    # [0, u0]: the buckled fibers; the integrand is smooth, a few panels of O(1) to O(10) width.
    n = int(8 * refine)
    for k in range(1, n):
        pts.add(u0 * mp.mpf(k) / n)
    # around the turn of q and on toward the tail (e^{-2u} or faster)
    for k in range(-6 * refine, 12 * refine + 1):
        t = u1 + mp.mpf(k) / (2 * refine)
        if t > 0:
            pts.add(t)
    pts = sorted(pts)
    pts.append(mp.inf)
    i22 = mp.quad(lambda u: parts(u)[0], pts)
    if only22:
        return None, i22
    i11 = mp.quad(lambda u: parts(u)[1], pts)
    return i11, i22


def root(eta, p, l1):
    """The root x = ln l2 of I_22 = 0 by the secant method, started from the large-stretch
    asymptote x ~ -pi l1/(4 eta) (virial; the buckled cone |cos a| < 1/l1 holds fibers of tension
    ~ -eta ln(1/l2)/l1 against the O(1) taut ones) or x ~ -2 (unit), and confirmed by a sign
    change of I_22 across [x (1 - 1e-25), x (1 + 1e-25)]."""
    g = lambda x: integrals(eta, p, l1, mp.exp(x), only22=True)[1]
    x0 = -mp.pi * l1 / (4 * eta) if p == 1 else mp.mpf(-2)
    x = mp.findroot(g, (x0, x0 * (1 + mp.mpf("1e-3"))), solver="secant", tol=mp.mpf("1e-36"), maxsteps=80, verify=False)
    d = abs(x) * mp.mpf("1e-25")
    assert g(x - d) * g(x + d) < 0, ("no sign change at the root", p, eta, l1)
    return x


CASES = [("unit", "0.5", "1000"), ("virial", "0.5", "30"), ("unit", "0.05", "100"), ("virial", "0.5", "100")]


def main():
    cases = []
    for kernel, eta_s, l1 in CASES:
        p = 1 if kernel == "virial" else 2
        eta = mp.mpf(eta_s)
        L1 = mp.mpf(l1)
        x = root(eta, p, L1)
        i11, i22 = integrals(eta, p, L1, mp.exp(x))
        with mp.workdps(60):
            _, i22b = integrals(eta, p, L1, mp.exp(x), refine=2, only22=True)
            h = mp.mpf("1e-20") * max(1, abs(x))
            slope = (integrals(eta, p, L1, mp.exp(x + h), refine=2, only22=True)[1] - i22b) / h
            err = abs(i22b / slope)
        assert err < mp.mpf("1e-25") * max(1, abs(x)), (kernel, eta, l1, err)
        ln_sigma = mp.log(2 / mp.pi) + mp.log(L1) - x + mp.log(i11)
        cases.append(dict(kernel=kernel, eta=float(eta), stretch=float(L1),
                          ln_lambda_x=mp.nstr(x, 25), ln_sigma_zz=mp.nstr(ln_sigma, 25),
                          root_check=mp.nstr(err, 3)))
        print(kernel, eta, l1, mp.nstr(x, 20), mp.nstr(err, 3), flush=True)
    write(cases)


def write(cases):
    doc = dict(source="tools/ref_uniaxial_large.py (mpmath dps 40, integrals in u with tan(pi/2 - a) = (l2/l1) sinh u, "
                      "secant root confirmed by a sign change and by a 60-digit recomputation)",
               eps_star=None, cases=cases)
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "uniaxial_large_reference.json")
    with open(path, "w") as fh:
        json.dump(doc, fh, indent=1)
    print(len(cases), "cases written to", path, flush=True)


if __name__ == "__main__":
    main()
