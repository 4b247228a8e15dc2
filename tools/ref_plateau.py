"""Reference for the far-field plateau of the tangent moduli (docs/derivations/cell-ode.md, step 4):
far from a contracting cell, for eta < 1,

    C_rr - C_pp -> (1 - eta) sin(2 a0)/pi = 2 (1 - eta) sqrt(n) / (pi (1 + n)),   tan^2 a0 = n,

where C_rr = dSigma_rr/dlambda_r, C_pp = dSigma_pp/dlambda_phi (eq:tangent_moduli) and n is the
far-field exponent (eq:ff_ac_beta, eq:ff_beta). Independent of the code under test: mpmath at 40
digits;
  * a0 from the far-field condition sin^4 a C_rrrr(a) - cos^4 a C_pppp(a) = 0 with the moments
    written as mpmath quadratures of cos^4, sin^4 (no closed forms);
  * the stress Sigma_11 = (2/pi)(l1/l2) int_0^{pi/2} T(e) cos^2 a |m|^-p da, Sigma_22 likewise
    with (l2/l1) sin^2 a (p = 1 virial, p = 2 unit), split at its crossover, with
    |m|^2 - 1 = e1 (2 + e1) cos^2 a + e2 (2 + e2) sin^2 a formed from the strains;
  * the moduli by central differences of step 1e-12 eps in the strain (error O(1e-24));
on the far-field ray (lambda_r, lambda_phi) = (1 + n eps, 1 - eps) at eps = 1e-4, 1e-5, 1e-6,
1e-7, 1e-8, so that the approach to the plateau (its rate, O(eps)) is in the data too.

Writes tests/data/plateau_reference.json, read by tests/reference_plateau.rs.
Run: nice -n 10 python3 tools/ref_plateau.py   (from the repository root; about a minute)
"""
import json
import os

import mpmath as mp

mp.mp.dps = 40

LAWS = [("0.05", "0.3"), ("0.3", "inf"), ("0.7", "0.3"), ("1", "inf")]
KERNELS = [("virial", 1), ("unit", 2)]
EPS = ["1e-4", "1e-5", "1e-6", "1e-7", "1e-8"]


def far_crossover(eta):
    m4c = lambda a: mp.quad(lambda t: mp.cos(t) ** 4, [0, a])
    m4s = lambda a: mp.quad(lambda t: mp.sin(t) ** 4, [0, a])
    full = 3 * mp.pi / 16
    crr = lambda a: (m4c(a) + eta * (full - m4c(a)))
    cpp = lambda a: (m4s(a) + eta * (full - m4s(a)))
    f = lambda a: mp.sin(a) ** 4 * crr(a) - mp.cos(a) ** 4 * cpp(a)
    return mp.findroot(f, (mp.mpf("0.05"), mp.pi / 4 + mp.mpf("1e-3")), solver="anderson")


def tension(eta, eps_star, e):
    if e < 0:
        return eta * e
    if eps_star is None:
        return e
    return e / (1 - e / eps_star) ** 2


def stress(eta, eps_star, p, e1, e2, comp):
    l1, l2 = 1 + e1, 1 + e2
    E1, E2 = e1 * (2 + e1), e2 * (2 + e2)

    def integrand(a, w):
        c2, s2 = mp.cos(a) ** 2, mp.sin(a) ** 2
        x = E1 * c2 + E2 * s2
        m = mp.sqrt(1 + x)
        e = x / (m + 1)
        return tension(eta, eps_star, e) * (c2 if w == 1 else s2) / m ** p

    a0 = mp.atan(mp.sqrt(E1 / (-E2)))
    pre = l1 / l2 if comp == 1 else l2 / l1
    return 2 / mp.pi * pre * mp.quad(lambda a: integrand(a, comp), [0, a0, mp.pi / 2])


def moduli(eta, eps_star, p, er, ep):
    d = abs(ep) * mp.mpf("1e-12")
    crr = (stress(eta, eps_star, p, er + d, ep, 1) - stress(eta, eps_star, p, er - d, ep, 1)) / (2 * d)
    cpp = (stress(eta, eps_star, p, er, ep + d, 2) - stress(eta, eps_star, p, er, ep - d, 2)) / (2 * d)
    return crr, cpp


def main():
    cases = []
    for eta_s, es_s in LAWS:
        eta = mp.mpf(eta_s)
        eps_star = None if es_s == "inf" else mp.mpf(es_s)
        a0 = far_crossover(eta)
        n = mp.tan(a0) ** 2
        plateau = (1 - eta) * mp.sin(2 * a0) / mp.pi
        assert abs(plateau - 2 * (1 - eta) * mp.sqrt(n) / (mp.pi * (1 + n))) < mp.mpf("1e-35")
        for kname, p in KERNELS:
            rows = []
            for eps_s in EPS:
                eps = mp.mpf(eps_s)
                crr, cpp = moduli(eta, eps_star, p, n * eps, -eps)
                rows.append(dict(eps=eps_s, c_rr=mp.nstr(crr, 25), c_pp=mp.nstr(cpp, 25),
                                 diff=mp.nstr(crr - cpp, 25)))
                print(kname, eta_s, es_s, eps_s, mp.nstr(crr - cpp - plateau, 6), flush=True)
            cases.append(dict(kernel=kname, eta=eta_s, eps_star=es_s, n=mp.nstr(n, 25),
                              alpha0=mp.nstr(a0, 25), plateau=mp.nstr(plateau, 25), ray=rows))
    doc = dict(source="tools/ref_plateau.py (mpmath dps 40: far-field crossover from quadrature moments, "
                      "tangent moduli by central differences of the stress quadrature on the ray (1 + n eps, 1 - eps))",
               cases=cases)
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "plateau_reference.json")
    with open(path, "w") as fh:
        json.dump(doc, fh, indent=1)
    print(len(cases), "cases written to", path)


if __name__ == "__main__":
    main()
