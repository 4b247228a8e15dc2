"""Reference for the eta -> 0 law of the small-strain modulus E0_zz (topic `eta-laws`).

Solves eq:nu0_transcendental, (1-eta) A(a) + pi eta/16 = nu [(1-eta) B(a) + 3 pi eta/16] with
nu = cot^2 a, at 60 digits (mpmath), forms E0_zz = (2/pi)[(1-eta)(C(a) - nu A(a)) + (pi eta/16)(3 - nu)]
(docs/NUMERICS.md section 4) and checks the law E0_zz = (4 a*/(3 pi)) (1 - 10 a*^2/21 + O(a*^4)),
a*^5 = 45 pi eta/32: prints (E0/(4a*/(3pi)) - 1)/a*^2, which must tend to -10/21 = -0.476190...,
with a remainder O(a*^2), and E0 at a few eta for tests.

Run: python3 tools/ref_e0_small_eta.py
"""
from mpmath import mp, mpf, pi, sin, cos, cot, findroot, quad

mp.dps = 60


def moments(a):
    A = quad(lambda t: cos(t) ** 2 * sin(t) ** 2, [0, a])
    B = quad(lambda t: sin(t) ** 4, [0, a])
    C = quad(lambda t: cos(t) ** 4, [0, a])
    return A, B, C


def e0(eta):
    eta = mpf(eta)
    astar = (45 * pi * eta / 32) ** (mpf(1) / 5)

    def f(a):
        A, B, _ = moments(a)
        nu = cot(a) ** 2
        return (1 - eta) * A + pi * eta / 16 - nu * ((1 - eta) * B + 3 * pi * eta / 16)

    a = findroot(f, astar * (1 - astar ** 2 / 7))
    A, B, C = moments(a)
    nu = cot(a) ** 2
    e = 2 / pi * ((1 - eta) * (C - nu * A) + pi * eta / 16 * (3 - nu))
    return e, astar


if __name__ == "__main__":
    print("eta, E0_zz, astar, (E0/(4a*/(3pi)) - 1)/a*^2 [-> -10/21 = %s]" % mp.nstr(mpf(-10) / 21, 12))
    for eta in ["1e-12", "1e-10", "1e-8", "1e-6", "1e-4"]:
        e, a = e0(eta)
        lead = 4 * a / (3 * pi)
        print(eta, mp.nstr(e, 20), mp.nstr(a, 12), mp.nstr((e / lead - 1) / a ** 2, 12))
