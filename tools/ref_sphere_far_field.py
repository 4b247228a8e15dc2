#!/usr/bin/env python3
"""High-precision reference values of the spherical cell's far-field exponent n3(eta)
(docs/MODEL.md §11, src/analytic/sphere_far_field.rs), by a route independent of the septic
the library solves.  Python 3 + mpmath, mp.dps = 40.  Run from the repository root:

    nice -n 10 python3 tools/ref_sphere_far_field.py

For a trial exponent n the far-field strain is diag(er, et, et) = (n, -1, -1) per unit |u|/R
(u = -A R^-n).  A fiber at the polar angle theta from the radial axis has the strain
e = n cos^2 theta - sin^2 theta; its crossover angle theta0 is found by mpmath.findroot on
e(theta) = 0 (not from a formula), the tension is e (taut, e > 0) or eta e (buckled), and the
stresses are averages over the sphere by tanh-sinh quadrature in theta with the weight
sin theta (the phi average of cos^2 phi is 1/2):

    sigma_rr = int_0^{pi/2} T cos^2 theta sin theta dtheta,
    sigma_tt = int_0^{pi/2} T (sin^2 theta / 2) sin theta dtheta.

Both scale as R^-(n+1), so the equilibrium d sigma_rr/dR + 2 (sigma_rr - sigma_tt)/R = 0 is
g(n) = (1 - n) sigma_rr - 2 sigma_tt = 0, solved for n by mpmath.findroot (Anderson, on the
bracket [0.5, 2.5]).  Printed: eta, n3, fb_far = cos theta0, and the limit n3(0) (from
eta = 1e-30, where the O(eta) term is below the digits printed).
"""
import mpmath as mp

mp.mp.dps = 40


def stresses(n, eta):
    e = lambda t: n * mp.cos(t) ** 2 - mp.sin(t) ** 2
    t0 = mp.findroot(e, mp.atan(mp.sqrt(n)) * mp.mpf("0.9") + mp.mpf("0.01"))
    taut = lambda t, w: e(t) * w(t) * mp.sin(t)
    wr = lambda t: mp.cos(t) ** 2
    wt = lambda t: mp.sin(t) ** 2 / 2
    srr = mp.quad(lambda t: taut(t, wr), [0, t0]) + eta * mp.quad(lambda t: taut(t, wr), [t0, mp.pi / 2])
    stt = mp.quad(lambda t: taut(t, wt), [0, t0]) + eta * mp.quad(lambda t: taut(t, wt), [t0, mp.pi / 2])
    return srr, stt, t0


def n3(eta):
    eta = mp.mpf(eta)
    g = lambda n: (1 - n) * stresses(n, eta)[0] - 2 * stresses(n, eta)[1]
    n = mp.findroot(g, (mp.mpf("0.5"), mp.mpf("2.5")), solver="anderson")
    return n, mp.cos(stresses(n, eta)[2])


if __name__ == "__main__":
    for eta in ["1", "0.99", "0.9", "0.5", "0.3", "0.1", "0.05", "0.01", "1e-3", "1e-6", "1e-30"]:
        n, fb = n3(eta)
        print(f"eta = {eta:>6}: n3 = {mp.nstr(n, 20)}, fb_far = {mp.nstr(fb, 20)}")
