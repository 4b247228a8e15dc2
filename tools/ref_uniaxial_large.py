"""Uniaxial references at large axial stretch (laws without a lock), for both kernels.

At large l1 the crossover angle a0 approaches pi/2 (cos a0 ~ 1/l1) and the branch point of |m|
at a = pi/2 + i atanh(l2/l1) comes within ~1/l1 of the taut interval [0, a0]; a quadrature that
does not grade its panels toward it loses digits from l1 ~ 30 on. This script is independent of
the code under test: mpmath at 40 digits, the reduced integral

    I_22(l1, l2) = int_0^{pi/2} T(e) sin^2 a / |m|^p da,   |m|^2 = l1^2 cos^2 a + l2^2 sin^2 a,

(p = 1 virial, p = 2 unit; T = e taut, eta e buckled) split at a0 and at breakpoints graded
geometrically toward a0 from both sides and toward pi/2, and the lateral root x = ln l2 of
I_22 = 0 by the secant method from the large-stretch asymptote, confirmed by a sign change. Each case is checked by recomputing I_22 at the root with twice the breakpoints.

Writes tests/data/uniaxial_large_reference.json.
Run: nice -n 10 python3 tools/ref_uniaxial_large.py   (from the repository root; a few minutes)
"""
import json
import os

import mpmath as mp

mp.mp.dps = 40


def integrals(eta, p, l1, l2, refine=1, only22=False):
    def tension(m):
        e = m - 1
        return e if e >= 0 else eta * e

    def f(a, w):
        c, s = mp.cos(a), mp.sin(a)
        m2 = l1 ** 2 * c ** 2 + l2 ** 2 * s ** 2
        m = mp.sqrt(m2)
        return tension(m) * w(c, s) / m ** p

    c0 = mp.sqrt((1 - l2 ** 2) / (l1 ** 2 - l2 ** 2)) if l2 < 1 else mp.mpf(1)
    a0 = mp.acos(c0)
    d = mp.pi / 2 - a0
    pts = {mp.mpf(0), a0, mp.pi / 2}
    for k in range(1, 60 * refine):
        t = a0 - (mp.pi / 2) * mp.mpf(2) ** (-mp.mpf(k) / refine)
        if 0 < t < a0:
            pts.add(t)
    for k in range(1, 12 * refine):
        pts.add(a0 + d * mp.mpf(2) ** (-mp.mpf(k) / refine))
    k = 1
    layer = l2 / l1
    while d * mp.mpf(10) ** (-mp.mpf(k) / refine) > layer * mp.mpf("1e-8"):
        pts.add(mp.pi / 2 - d * mp.mpf(10) ** (-mp.mpf(k) / refine))
        k += 1
    pts = sorted(pts)
    i22 = mp.quad(lambda a: f(a, lambda c, s: s * s), pts)
    if only22:
        return None, i22
    i11 = mp.quad(lambda a: f(a, lambda c, s: c * c), pts)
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
        if True:
                L1 = mp.mpf(l1)
                x = root(eta, p, L1)
                i11, i22 = integrals(eta, p, L1, mp.exp(x))
                _, i22b = integrals(eta, p, L1, mp.exp(x), refine=2, only22=True)
                h = mp.mpf("1e-12") * max(1, abs(x))
                slope = (integrals(eta, p, L1, mp.exp(x + h), only22=True)[1] - i22) / h
                err = abs(i22b / slope)
                assert err < mp.mpf("1e-25") * max(1, abs(x)), (kernel, eta, l1, err)
                ln_sigma = mp.log(2 / mp.pi) + mp.log(L1) - x + mp.log(i11)
                cases.append(dict(kernel=kernel, eta=float(eta), stretch=float(L1),
                                  ln_lambda_x=mp.nstr(x, 25), ln_sigma_zz=mp.nstr(ln_sigma, 25),
                                  root_check=mp.nstr(err, 3)))
                print(kernel, eta, l1, mp.nstr(x, 20), flush=True)
                write(cases)


def write(cases):
    doc = dict(source="tools/ref_uniaxial_large.py (mpmath dps 40, graded breakpoints, secant root confirmed by a sign change)",
               eps_star=None, cases=cases)
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "uniaxial_large_reference.json")
    with open(path, "w") as fh:
        json.dump(doc, fh, indent=1)
    print(len(cases), "cases written to", path, flush=True)


if __name__ == "__main__":
    main()
