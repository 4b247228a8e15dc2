"""Symbolic derivation of the far-field curvature h (docs/derivations/far-field.md, steps 12-16).

The decaying solutions of the cell problem lie on the invariant curve eps_r = n eps + h eps^2,
eps = -eps_phi, of the autonomous system (s = ln R)

    d eps_phi/ds = eps_r - eps_phi,
    d eps_r/ds   = [ -l_r (S_rr - S_pp)/l_p - (dS_rr/dl_p)(eps_r - eps_phi) ] / (dS_rr/dl_r),

and invariance gives G'(0) = -(3n + 2) h for G(t) = (d eps_r/ds)/t on (eps_phi, eps_r) =
(-t, n t + h t^2). This script expands the stress of the kernel (exponent p: 1 virial, 2 unit)
and of the law T = e (1 + tau e) taut, eta e buckled to second order in the strains, with the
moments M_jk = (2/pi)[int_0^a0 + eta int_a0^pi/2] cos^2j sin^2k (N_jk: taut part only) as
symbols and the crossover shifted to first order (tan^2 a = E1/(-E2)), solves for h, and
simplifies with n^2 M_20 = M_02 (eq:ff_beta), cos^2 a0 = 1/(1+n). It prints

    h = [(1 + 2p) W - 2 tau W_t + (3n - 1)(n + 1) M_11 - 6 n^2 (n + 1) M_20] / (2 (3n + 1) M_20),

W = M_03 + M_12 - n(3n+2) M_21 + n^2(2n+1) M_30 = < L^2 (1 + 2 n cos^2 a) >, L = n cos^2 - sin^2
(and W_t the same with N), the closed form of int_0^a0 L^2 (1 + 2n cos^2 a) da, the value at
eta = 1 and the leading term as eta -> 0. The library's closed form
(src/analytic/far_field.rs, `curvature`) is this result; tests/far_field_curvature.rs checks it
against the dual-number expansion of the full kernel at 392 laws.

Run: python3 tools/derive_far_field_h.py   (sympy; about a minute)
"""
import sympy as sp

t, h, n, eta, tau, p = sp.symbols("t h n eta tau p", real=True)
e1, e2 = sp.symbols("e1 e2", real=True)
c0, s0, a1 = sp.symbols("c0 s0 alpha1", real=True)
M = {jk: sp.Symbol("M%d%d" % jk) for jk in [(2, 0), (1, 1), (0, 2), (3, 0), (2, 1), (1, 2), (0, 3)]}
N = {jk: sp.Symbol("N%d%d" % jk) for jk in [(3, 0), (2, 1), (1, 2), (0, 3)]}


def shifted(j, k):
    # M_jk at the crossover a0 + alpha1 t: d M_jk/d a0 = (2/pi)(1 - eta) cos^2j sin^2k at a0.
    return M[(j, k)] + a1 * t * sp.Rational(2) / sp.pi * (1 - eta) * c0 ** (2 * j) * s0 ** (2 * k)


def stress(e1, e2):
    # T |m|^-p = k [L + Q/2 + (tau - 1/2 - p) L^2] with X = |m|^2 - 1 = 2L + Q,
    # L = e1 c^2 + e2 s^2, Q = e1^2 c^2 + e2^2 s^2; prefactors (l1/l2)^{+-1}.
    g = sp.Rational(1, 2) + p
    Lc = e1 * shifted(2, 0) + e2 * shifted(1, 1)
    Ls = e1 * shifted(1, 1) + e2 * shifted(0, 2)
    Qc = e1 ** 2 * M[(2, 0)] + e2 ** 2 * M[(1, 1)]
    Qs = e1 ** 2 * M[(1, 1)] + e2 ** 2 * M[(0, 2)]
    L2c = e1 ** 2 * M[(3, 0)] + 2 * e1 * e2 * M[(2, 1)] + e2 ** 2 * M[(1, 2)]
    L2s = e1 ** 2 * M[(2, 1)] + 2 * e1 * e2 * M[(1, 2)] + e2 ** 2 * M[(0, 3)]
    N2c = e1 ** 2 * N[(3, 0)] + 2 * e1 * e2 * N[(2, 1)] + e2 ** 2 * N[(1, 2)]
    N2s = e1 ** 2 * N[(2, 1)] + 2 * e1 * e2 * N[(1, 2)] + e2 ** 2 * N[(0, 3)]
    s_rr = (1 + e1 - e2) * Lc + Qc / 2 - g * L2c + tau * N2c
    s_pp = (1 - e1 + e2) * Ls + Qs / 2 - g * L2s + tau * N2s
    return s_rr, s_pp


def main():
    s_rr, s_pp = stress(e1, e2)
    d_r, d_p = sp.diff(s_rr, e1), sp.diff(s_rr, e2)
    on_curve = {e1: n * t + h * t ** 2, e2: -t}

    def trunc(x, order):
        return sp.series(sp.expand(x.subs(on_curve)), t, 0, order).removeO()

    lr, lp = 1 + n * t + h * t ** 2, 1 - t
    num = -lr * (trunc(s_rr, 3) - trunc(s_pp, 3)) / lp - trunc(d_p, 2) * ((n + 1) * t + h * t ** 2)
    G = sp.series(num / trunc(d_r, 2) / t, t, 0, 2).removeO()
    G0 = sp.simplify(G.coeff(t, 0))
    print("G(0) =", G0, "  (= -n(n+1) iff n^2 M20 = M02: eq:ff_beta)")
    # tan^2 a = E1/(-E2) = n + (h + n(n+1)/2) t + ...; d tan^2 a/da = 2 sqrt(n)(1+n) at a0.
    G1 = sp.expand(G.coeff(t, 1).subs(a1, (h + n * (n + 1) / 2) / (2 * sp.sqrt(n) * (1 + n))))
    hs = sp.solve(sp.Eq(G1, -(3 * n + 2) * h), h)[0]
    hs = sp.factor(sp.simplify(hs.subs({M[(0, 2)]: n ** 2 * M[(2, 0)], c0: 1 / sp.sqrt(1 + n),
                                         s0: sp.sqrt(n) / sp.sqrt(1 + n)})))
    print("h =", hs)
    W = M[(0, 3)] + M[(1, 2)] - n * (3 * n + 2) * M[(2, 1)] + n ** 2 * (2 * n + 1) * M[(3, 0)]
    Wt = W.subs({M[k]: N[k] for k in N})
    claim = ((1 + 2 * p) * W - 2 * tau * Wt + (3 * n - 1) * (n + 1) * M[(1, 1)]
             - 6 * n ** 2 * (n + 1) * M[(2, 0)]) / (2 * (3 * n + 1) * M[(2, 0)])
    assert sp.simplify(hs - claim) == 0
    print("   = [(1 + 2p) W - 2 tau W_t + (3n-1)(n+1) M11 - 6 n^2 (n+1) M20] / (2 (3n+1) M20)")
    # W is the moment of L^2 (1 + 2 n c^2): expand and compare monomials.
    c, s = sp.symbols("c s")
    poly = sp.expand((n * c ** 2 - s ** 2) ** 2 * (1 + 2 * n * c ** 2))
    poly = sp.expand(poly.subs(s ** 4, (1 - c ** 2) * s ** 2).subs(s ** 2, 1 - c ** 2))
    wpoly = sp.expand((W.subs({M[(0, 3)]: (1 - c ** 2) ** 3, M[(1, 2)]: c ** 2 * (1 - c ** 2) ** 2,
                                M[(2, 1)]: c ** 4 * (1 - c ** 2), M[(3, 0)]: c ** 6})))
    assert sp.expand(poly - wpoly) == 0
    print("W = < (n cos^2 a - sin^2 a)^2 (1 + 2 n cos^2 a) >")
    a = sp.symbols("a", positive=True)
    f = (n * sp.cos(a) ** 2 - sp.sin(a) ** 2) ** 2 * (1 + 2 * n * sp.cos(a) ** 2)
    w = sp.integrate(sp.expand(sp.expand_trig(f)), (a, 0, a))
    al0 = sp.atan(sp.sqrt(n))
    wt = sp.simplify(w.subs(a, al0))
    wt_claim = (5 * n ** 3 + n ** 2 - n + 3) * al0 / 8 + sp.sqrt(n) * (15 * n ** 3 + 13 * n ** 2 - 3 * n - 9) / (24 * (n + 1))
    assert sp.simplify(wt - wt_claim) == 0
    print("w_t = int_0^a0 ... = (5n^3 + n^2 - n + 3) a0/8 + sqrt(n)(15n^3 + 13n^2 - 3n - 9)/(24(n+1))")
    wtot = sp.factor(sp.simplify(w.subs(a, sp.pi / 2)))
    print("w_t + w_b = int_0^pi/2 ... =", wtot)
    # eta = 1: n = 1, a0 = pi/4, M_jk the full quadrant moments (2/pi) int_0^pi/2.
    quad = lambda j, k: sp.Rational(2) / sp.pi * sp.integrate(sp.cos(a) ** (2 * j) * sp.sin(a) ** (2 * k), (a, 0, sp.pi / 2))
    vals = {M[jk]: quad(*jk) for jk in M}
    vals.update({N[jk]: sp.Rational(2) / sp.pi * sp.integrate(sp.cos(a) ** (2 * jk[0]) * sp.sin(a) ** (2 * jk[1]), (a, 0, sp.pi / 4)) for jk in N})
    h1 = sp.simplify(claim.subs(vals).subs(n, 1))
    print("eta = 1: h =", sp.expand(h1), "  (virial, no stiffening: p = 1, tau = 0 ->", h1.subs({p: 1, tau: 0}), ")")
    assert sp.simplify(h1 - ((2 * p - 3) / sp.Integer(3) - 2 * tau / 3 * (sp.Rational(1, 2) + 2 / (3 * sp.pi)))) == 0
    # eta -> 0: a0 -> 0, eta = O(a0^5) (eq:ff_beta); M20 ~ (2/pi) a0, M11 ~ (2/pi) a0^3/3, W = O(a0^5).
    x = sp.symbols("x", positive=True)
    lead = sp.limit(((3 * x ** 2 - 1) * (x ** 2 + 1) * (2 / sp.pi) * x ** 3 / 3) / (2 * (3 * x ** 2 + 1) * (2 / sp.pi) * x) / x ** 2, x, 0)
    print("eta -> 0: h/n ->", lead)


if __name__ == "__main__":
    main()
