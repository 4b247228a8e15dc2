#!/usr/bin/env python3
"""Independent high-precision reference for the near-lock law of uniaxial stretch (docs/MODEL.md §4, §7):

    ln lambda_x = -C delta^(-1/2) + D + o(1),   delta = 1 + eps* - lz -> 0,
    C = pi eps*^3 / (sqrt(2) eta (1 + eps*)^(3/2)).

Python 3 + mpmath only (imports the quadrature/geometry helpers of tools/ref_stress.py).  Run from
the repository root:

    nice -n 10 python3 tools/ref_near_lock.py

It writes tests/data/near_lock_reference.json.  Deterministic (no randomness, no timing in the
file).  Runtime: about 7.5 min wall / 6.4 min CPU on one core (each law ~1-1.5 min: 2 x 9
extrapolation solves at dps 70/80, up to ln lx ~ -1e9).  All "digits" fields are capped at 40
(achieved: 40 for every D comparison, i.e. >= 40 digits; records and solver cross-check >= 39).

Model
-----
Paper law: taut 0 <= e < eps*: T = e/(1 - e/eps*)^2; buckled e < 0: T = eta e.  Virial kernel.
Uniaxial: l1 = lz = 1 + e1, lx = l2 solves I22 = int_0^{pi/2} T(e(a)) sin^2 a / |m| da = 0,
m = (l1 cos a, l2 sin a), e = |m| - 1.  Inputs (eta, eps*) are IEEE doubles taken exactly
(mpf(float)), i.e. what the Rust code sees; the delta of the extrapolation is exact
(delta = eps* 10^-k in mpf, e1 = eps* - delta).

The constant D, as defined in src/asymptotic/near_lock.rs / docs/derivations/near-lock--paper.md
----------------------------------------------------------------------------------------------
    D = -(L/eta) K0 - L S0 + ln(4 c0/(1 + s0)) - (1 - s0) + ln L,
    L = 1 + eps*, c0 = 1/L = cos a0, s0 = sin a0, S0 = (pi/2 - a0)/2 + s0 c0/2,
    K0 = int_0^a0 [f0(a) - P/a^2] da - P/a0,  f0 = T(L cos a - 1) sin^2 a/(L cos a),
    P = 4 eps*^3 / L^3 (the double pole of f0 at a = 0).

Methods
-------
(a1) closed form, derived here: with eps* - e = L (1 - cos a) = 2 L sin^2(a/2),
     f0 = (eps*^2/L^3) (L - sec a) cot^2(a/2) = (eps*^2/L^3) [eps* cot^2(a/2) - 2 cos^2(a/2)/cos a],
     and finite-part integration (int cot^2(a/2) = -2 cot(a/2) - a, int (1 + sec a)/2 =
     (a + ln(sec a + tan a))/2) gives
        K0 = -(eps*^2/L^3) [2 tan a0 + L a0 + acosh L],   tan a0 = sqrt(eps*(2 + eps*)),
     so D = (eps*^2/(eta L^2)) [2 tan a0 + L a0 + acosh L] - L S0 + ln(4/(1 + s0)) - (1 - s0).
     Evaluated at dps 50.
(a2) the defining finite-part integral K0 by Gauss-Legendre quadrature (mpmath, dps 80, interval
     cut at a0/64, a0/16, a0/4, a0; the lock distance formed as 2 L sin^2(a/2), no 1 - cos a;
     GL nodes stay away from a = 0 so the pole subtraction loses < 15 of the 80 digits).
     Agreement (a1)/(a2) reported as digits_a1_a2.
(b)  independent of that derivation: the exact uniaxial problem I22(lz, lx) = 0 solved in mpmath
     (dps 70) for x = ln lx at delta = eps* 10^-k, k = 8..16, then ln lx + C delta^(-1/2)
     extrapolated to delta = 0 by polynomial (Lagrange) extrapolation in s = delta^(1/2)
     (the remainder is a power series in delta^(1/2): integer powers from the analytic
     l1-dependence, half-integer powers from the taut layer a ~ delta^(1/2); no logarithms).
     Extrapolations over k = 8..16 (9 points, reported) and k = 8..15 (8 points) and
     k = 9..16 are compared ("digits_b_internal").  The solve:
       taut side a in [0, a0]: ref_stress.py's integrand (paper law, lock distance formed
         without cancellation) and its Gauss-Legendre quadrature on intervals cut geometrically
         toward the lock pole at a ~ i sqrt(2 delta/l1);
       buckled side, exactly rewritten so that the cost does not grow with ln(1/lx):
         int_a0^{pi/2} eta e sin^2 a/|m| da = eta [S0(a0) - J],
         S0 = b0/2 + sin b0 cos b0/2 (b0 = pi/2 - a0),
         J = int_0^b0 cos^2 b / sqrt(l1^2 sin^2 b + l2^2 cos^2 b) db
           = (1/W) [U - int_0^U (1 - sqrt(1 - rho^2 sinh^2 u)) du],
         W = sqrt(l1^2 - l2^2), rho = l2/W, U = asinh(sin b0/rho)  (substitution
         sin b = rho sinh u; the remaining integral lives in u in [U - V, U], V = 1.15 dps + 6,
         integrated in v = U - u with Gauss-Legendre on cuts 0,1,2,4,...,64,V);
       secant iteration on x (I22 is affine in x up to O(lx^2)), stopped at |dx| < 1e-(dps-8)|x|;
       a sign change of I22 is asserted at x (1 -+ 1e-(dps-12)).
     Validation of this solver: at delta/eps* = 1e-3, 1e-4 (e1 = eps* - delta) the root is compared
     with ref_stress.py's own Newton solver (all-quadrature buckled side, geometric cuts toward
     |m| = 0; dps 40) -> "solver_crosscheck_digits" (relative digits of ln lx).  The whole (b)
     chain is repeated at dps 80 with cut ratio 4 ("digits_b_dps80").
Checkpoint (asserted): D(0.05, 0.3) = 3.1761339742 (10 digits, independent value quoted in the
brief); the Rust doc value 3.1761824968773764 is refuted (it differs by 4.85e-5: its K0 =
-0.13595903544036886 vs -0.13595716918349198 here, from 1 - cos a formed in double precision at
the smallest Gauss nodes next to the subtracted 1/a^2 pole).

Records for the Rust remainder test (eta = 0.05, eps* = 0.3): X = 1 - 10^-k (double), e1 = 0.3*X
(double product, as Rust's Stretch::Reduced), exact delta = eps* - e1 (mpf of the doubles),
ln lx at that e1 (dps 60, validated at dps 70 ratio 4), C delta^(-1/2), and the remainder
ln lx + C delta^(-1/2) - D, k = 3, 4, 5, 6.

JSON schema (values are decimal strings, 25 significant digits unless noted):
  source, dps_*: description;
  laws[]: {eta, eps_star (doubles as JSON numbers), C, D (= D_closed_form), D_closed_form,
           D_quadrature, D_extrapolated, K0, digits_a1_a2, digits_a1_b, digits_b_internal,
           digits_b_dps80, extrapolation: {k: [...], delta_over_eps_star: [...],
           remainder_at_k: [ln lx + C delta^-1/2 at each k]}};
  remainder_records[]: {eta, eps_star, reduced (X), delta_over_eps_star_nominal, e1, delta,
           ln_lx, C_delta_m_half, remainder (= ln lx + C delta^-1/2 - D), remainder_over_sqrt_delta,
           digits};
  solver_crosscheck[]: {eta, eps_star, delta_over_eps_star, ln_lx_this, ln_lx_ref_stress, digits};
  rust_doc_check: {D_rust_doc, K0_rust_doc, D_here, K0_here, difference}.
"""

import json
import math
import os
import sys
import time

import mpmath
from mpmath import mp, mpf

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import ref_stress as RS  # noqa: E402  (quadrature helpers and the paper-law taut integrand)

OUT = os.path.join(HERE, '..', 'tests', 'data', 'near_lock_reference.json')
LAWS = [(0.05, 0.3), (0.5, 0.3), (0.05, 1.0), (1.0, 0.3), (0.2, 2.0)]
K_EXTRAP = list(range(8, 17))
DPS_B = 70
DPS_B_VAL = 80
SIG = 25
T0 = time.time()


def log(*a):
    print('[%7.1fs]' % (time.time() - T0), *a, flush=True)


def s(x, n=SIG):
    return mpmath.nstr(x, n, strip_zeros=False, min_fixed=-5, max_fixed=8)


def digits(a, b, cap=40.0):
    if a == b:
        return cap
    ref = max(abs(a), abs(b))
    return float(min(cap, -mpmath.log10(abs(a - b) / ref)))


# ------------------------------------------------------------------------------------ (a)
def C_coef(eta, es):
    eta, es = mpf(eta), mpf(es)
    L = 1 + es
    return mp.pi * es ** 3 / (mpmath.sqrt(2) * eta * L ** mpf(1.5))


def D_closed(eta, es):
    eta, es = mpf(eta), mpf(es)
    L = 1 + es
    ta = mpmath.sqrt(es * (2 + es))
    a0 = mpmath.atan(ta)
    s0 = ta / L
    c0 = 1 / L
    K0 = -(es ** 2 / L ** 3) * (2 * ta + L * a0 + mpmath.acosh(L))
    S0 = (mp.pi / 2 - a0) / 2 + s0 * c0 / 2
    D = -(L / eta) * K0 - L * S0 + mpmath.log(4 * c0 / (1 + s0)) - (1 - s0) + mpmath.log(L)
    return D, K0


def K0_quadrature(es):
    es = mpf(es)
    L = 1 + es
    a0 = mpmath.acos(1 / L)
    P = 4 * es ** 3 / L ** 3

    def f(a):
        sa2 = mpmath.sin(a / 2)
        gap = 2 * L * sa2 * sa2            # eps* - e = L (1 - cos a), no cancellation
        c = mpmath.cos(a)
        e = L * c - 1
        T = e * es * es / (gap * gap)
        sa = mpmath.sin(a)
        return T * sa * sa / (L * c) - P / (a * a)
    pts = [mpf(0), a0 / 64, a0 / 16, a0 / 4, a0]
    return mpmath.quad(f, pts, method='gauss-legendre') - P / a0


def D_from_K0(eta, es, K0):
    eta, es = mpf(eta), mpf(es)
    L = 1 + es
    a0 = mpmath.acos(1 / L)
    s0 = mpmath.sin(a0)
    c0 = 1 / L
    S0 = (mp.pi / 2 - a0) / 2 + s0 * c0 / 2
    return -(L / eta) * K0 - L * S0 + mpmath.log(4 * c0 / (1 + s0)) - (1 - s0) + mpmath.log(L)


# ------------------------------------------------------------------------------------ (b)
def buckled_I22(geo, eta, ratio):
    """eta * int_a0^{pi/2} e sin^2 a/|m| da, exact rewriting (module docs)."""
    b0 = geo.b0
    if b0 == 0:
        return mpf(0)
    sb, cb = mpmath.sin(b0), mpmath.cos(b0)
    S0 = b0 / 2 + sb * cb / 2
    W = mpmath.sqrt(geo.DA)
    rho = geo.l2 / W
    U = mpmath.asinh(sb / rho)
    shU = mpmath.sinh(U)
    sb2 = sb * sb

    def g(v):
        r = mpmath.sinh(U - v) / shU
        y = sb2 * r * r
        return [y / (1 + mpmath.sqrt(1 - y))]

    # integrand ~ sin^2 b0 e^(-2v): negligible beyond v = dps ln(10)/2 + 6
    vmax = min(U, mpf(int(mp.dps * 1.1513 + 6)))
    cuts = [mpf(0)]
    c = mpf(1)
    while c < vmax:
        cuts.append(c)
        c *= 2 if ratio == 10 else mpf(1.5)
    cuts.append(vmax)
    tol = mpf(10) ** (-(mp.dps - 2))
    rest = RS.integrate(g, cuts, 1, 'gl', tol)[0]
    J = (U - rest) / W
    return eta * (S0 - J)


def taut_I22(geo, law, ratio):
    if geo.a0 == 0:
        return mpf(0)
    f = RS.make_integrand(geo, law, 1, 'taut', ['i22'])
    tol = mpf(10) ** (-(mp.dps - 2))
    return RS.integrate(f, RS.side_points(geo, law, 'taut', ratio), 1, 'gl', tol)[0]


def I22(law, e1, x, ratio):
    geo = RS.Geo(e1, x=x)
    eta = mpf(law.eta_f)
    return taut_I22(geo, law, ratio) + buckled_I22(geo, eta, ratio)


def solve_x(law, e1, x0, ratio):
    """Secant on x = ln lx (I22 increasing in x, affine up to O(lx^2))."""
    eta = mpf(law.eta_f)
    l1 = 1 + e1
    xa = mpf(x0)
    fa = I22(law, e1, xa, ratio)
    xb = xa - fa * l1 / eta          # slope ~ eta/l1
    fb = I22(law, e1, xb, ratio)
    rtol = mpf(10) ** (-(mp.dps - 8))
    for _ in range(60):
        if fb == fa:
            break
        xn = xb - fb * (xb - xa) / (fb - fa)
        xa, fa = xb, fb
        xb = xn
        fb = I22(law, e1, xb, ratio)
        if abs(xb - xa) <= rtol * abs(xb):
            break
    else:
        raise RuntimeError('secant did not converge')
    rel = mpf(10) ** (-(mp.dps - 12))
    lo = I22(law, e1, xb * (1 + rel), ratio)   # xb < 0: more negative
    hi = I22(law, e1, xb * (1 - rel), ratio)
    assert lo < 0 < hi, ('no sign change', mpmath.nstr(xb, 20), lo, hi)
    return xb


def lagrange_at_zero(xs, ys):
    tot = mpf(0)
    for i, (xi, yi) in enumerate(zip(xs, ys)):
        w = mpf(1)
        for j, xj in enumerate(xs):
            if j != i:
                w *= xj / (xj - xi)
        tot += w * yi
    return tot


def extrapolate(eta, es, dps, ratio):
    with mp.workdps(dps):
        law = RS.Law(eta, es)
        esm = mpf(es)
        C = C_coef(eta, es)
        rem, ss = [], []
        xprev = None
        for k in K_EXTRAP:
            delta = esm * mpf(10) ** (-k)
            e1 = esm - delta
            guess = -C / mpmath.sqrt(delta) if xprev is None else xprev
            x = solve_x(law, e1, guess, ratio)
            xprev = x + C / mpmath.sqrt(delta) - C / mpmath.sqrt(delta / 10)
            rem.append(x + C / mpmath.sqrt(delta))
            ss.append(mpmath.sqrt(delta))
        D9 = lagrange_at_zero(ss, rem)
        D8a = lagrange_at_zero(ss[:-1], rem[:-1])
        D8b = lagrange_at_zero(ss[1:], rem[1:])
        return D9, min(digits(D9, D8a), digits(D9, D8b)), rem


def main():
    res_laws = []
    for (eta, es) in LAWS:
        t1 = time.time()
        with mp.workdps(50):
            Dc, K0c = D_closed(eta, es)
            C = C_coef(eta, es)
        with mp.workdps(80):
            K0q = K0_quadrature(es)
            Dq = D_from_K0(eta, es, K0q)
        with mp.workdps(50):
            d12 = digits(Dc, Dq)
        Db, db_int, rem = extrapolate(eta, es, DPS_B, 10)
        Dv, _, _ = extrapolate(eta, es, DPS_B_VAL, 4)
        with mp.workdps(50):
            d1b = digits(Dc, Db)
            dbv = digits(Db, Dv)
        log('eta=%g eps*=%g  C=%s  D closed=%s  quad=%s (%.1f)  extrap=%s (%.1f; internal %.1f,'
            ' dps80 %.1f)  %.0fs' % (eta, es, mpmath.nstr(C, 15), mpmath.nstr(Dc, 25),
                                     mpmath.nstr(Dq, 12), d12, mpmath.nstr(Db, 25), d1b, db_int,
                                     dbv, time.time() - t1))
        assert d12 >= 35, d12
        assert d1b >= 25, d1b
        res_laws.append({
            'eta': eta, 'eps_star': es, 'C': s(C), 'D': s(Dc), 'D_closed_form': s(Dc),
            'D_quadrature': s(Dq), 'D_extrapolated': s(Db), 'K0': s(K0c),
            'digits_a1_a2': round(d12, 1), 'digits_a1_b': round(d1b, 1),
            'digits_b_internal': round(db_int, 1), 'digits_b_dps80': round(dbv, 1),
            'extrapolation': {'k': K_EXTRAP,
                              'delta_over_eps_star': ['1e-%d' % k for k in K_EXTRAP],
                              'remainder_at_k': [s(r) for r in rem]}})
        if (eta, es) == (0.05, 0.3):
            assert mpmath.nstr(Dc, 11) == '3.1761339742', mpmath.nstr(Dc, 15)
            D05 = Dc
            K005 = K0c

    # remainder records at the double inputs a Rust test uses
    recs = []
    eta, es = 0.05, 0.3
    law = RS.Law(eta, es)
    for k in (3, 4, 5, 6):
        X = 1.0 - 10.0 ** (-k)
        e1f = es * X
        vals = []
        for (dps, ratio) in ((60, 10), (70, 4)):
            with mp.workdps(dps):
                e1 = mpf(e1f)
                delta = mpf(es) - e1
                C = C_coef(eta, es)
                x = solve_x(law, e1, -C / mpmath.sqrt(delta), ratio)
                vals.append((x, delta, C))
        with mp.workdps(60):
            (x, delta, C), (xv, _, _) = vals
            cd = C / mpmath.sqrt(delta)
            r = x + cd - D05
            dg = digits(x, xv)
            recs.append({'eta': eta, 'eps_star': es, 'reduced': X,
                         'delta_over_eps_star_nominal': '1e-%d' % k, 'e1': e1f, 'delta': s(delta),
                         'ln_lx': s(x), 'C_delta_m_half': s(cd), 'remainder': s(r),
                         'remainder_over_sqrt_delta': s(r / mpmath.sqrt(delta)),
                         'digits': round(dg, 1)})
            log('record X=1-1e-%d e1=%r ln lx=%s remainder=%s  rem/sqrt(delta)=%s (%.1f digits)'
                % (k, e1f, mpmath.nstr(x, 25), mpmath.nstr(r, 12),
                   mpmath.nstr(r / mpmath.sqrt(delta), 12), dg))
            assert dg >= 30

    # cross-check of the solver against ref_stress.py's Newton (all-quadrature buckled side)
    cross = []
    for (eta, es) in ((0.05, 0.3), (1.0, 0.3), (0.2, 2.0)):
        for k in (3, 4):
            with mp.workdps(40):
                law = RS.Law(eta, es)
                esm = mpf(es)
                delta = esm * mpf(10) ** (-k)
                e1 = esm - delta
                C = C_coef(eta, es)
                x_this = solve_x(law, e1, -C / mpmath.sqrt(delta), 10)
                x_rs = RS.newton_root(law, e1, x_this * (1 + mpf('1e-6')), mpf('1e-30'), 10)
                dg = digits(x_this, x_rs)
            log('solver cross-check eta=%g eps*=%g delta/eps*=1e-%d: %s vs ref_stress %s (%.1f digits)'
                % (eta, es, k, mpmath.nstr(x_this, 20), mpmath.nstr(x_rs, 20), dg))
            assert dg >= 30
            cross.append({'eta': eta, 'eps_star': es, 'delta_over_eps_star': '1e-%d' % k,
                          'ln_lx_this': s(x_this), 'ln_lx_ref_stress': s(x_rs), 'digits': round(dg, 1)})

    with mp.workdps(50):
        Drust = mpf('3.1761824968773764')
        K0rust = mpf('-0.13595903544036886')
        doc_check = {'D_rust_doc': '3.1761824968773764', 'K0_rust_doc': '-0.13595903544036886',
                     'D_here': s(D05), 'K0_here': s(K005), 'difference_D': s(Drust - D05, 6),
                     'difference_K0': s(K0rust - K005, 6),
                     'note': 'docs/derivations/near-lock--paper.md step 3/5 values at eta=0.05, '
                             'eps*=0.3; the formula for D is right, the double-precision '
                             'quadrature of K0 is not (1 - cos a near the subtracted pole)'}

    data = {
        'source': 'tools/ref_near_lock.py (Python %s, mpmath %s): D from a closed form derived '
                  'here, from the finite-part K0 integral by quadrature, and from the '
                  'extrapolation of exact mpmath uniaxial solves (see the script docstring)'
                  % (sys.version.split()[0], mpmath.__version__),
        'definition': 'ln lambda_x = -C delta^(-1/2) + D + o(1), delta = 1 + eps* - lz, virial kernel, '
                      'paper law T = e/(1-e/eps*)^2 (taut), eta e (buckled); inputs exact doubles',
        'dps_closed_form': 50, 'dps_quadrature': 80, 'dps_extrapolation': DPS_B,
        'dps_extrapolation_validation': DPS_B_VAL,
        'laws': res_laws,
        'remainder_records': recs,
        'solver_crosscheck': cross,
        'rust_doc_check': doc_check,
    }
    with open(OUT, 'w') as fh:
        json.dump(data, fh, indent=1)
        fh.write('\n')
    log('wrote', os.path.normpath(OUT))


if __name__ == '__main__':
    main()
