#!/usr/bin/env python3
"""Independent high-precision reference values for a pluggable fiber law, applied to the
exponential-stiffening law (docs/MODEL.md §1-§7 with another law):

    taut  e >= 0:  T(e) = e0 (exp(e/e0) - 1),   T'(e) = exp(e/e0)
    buckled e < 0: T(e) = eta e,                T'(e) = eta          (no lock)

(eta, e0) in {(0.05, 0.2), (0.3, 0.5)}, given as IEEE doubles taken exactly (mpf(float)).

Python 3 + mpmath (+ numpy, only for the float64 Newton Jacobian of the cell collocation, via
tools/ref_cell.py).  Run from the repository root:

    nice -n 10 python3 tools/ref_exp_law.py

It writes tests/data/exp_law_reference.json.  Deterministic (no randomness, no timing in the
file).  Runtime: about 7 min on one core (uniaxial 17 s, series 90 s, far field 10 s, cell
5 min).  Achieved digits: uniaxial >= 39.3 (cap 40); series coefficients reported >= 45;
n 39.7, h 35.4 (A/B), h vs collocation 11.9-15.8; cell k_c 17-25 (see "digits" per case).

The law is pluggable: a Law object is built from two Python functions taut(e) -> (T, T') and
buckled(e) -> (T, T') (mpf in, mpf out, accurate to the working precision; T(0) = 0); nothing
below depends on the form of T except through these two functions (see make_exp_law).  The
small-strain stiffness ratio eta_eff = T'(0-)/T'(0+) is read off the functions.

Stress (docs/MODEL.md §3): F = diag(l1, l2), m = (l1 cos a, l2 sin a), e = |m| - 1 formed as
(|m|^2 - 1)/(|m| + 1) with |m|^2 - 1 = e1(2+e1) cos^2 a + e2(2+e2) sin^2 a;
I11 = int_0^{pi/2} T cos^2 a/|m|^p da, I22 = ... sin^2 a ..., Sigma11 = (2/pi)(l1/l2) I11,
Sigma22 = (2/pi)(l2/l1) I22, p = 1 virial (default), p = 2 unit kernel; split at the crossover a0.

1. Uniaxial (docs/MODEL.md §4), lz in {1.01, 1.1, 1.3, 1.6, 2.0} (doubles; e1 = lz - 1 exactly), both
   kernels: x = ln lx solves I22 = 0 by safeguarded Newton (dI22/dx integrated alongside,
   differentiation under the integral), stage dps 20 -> dps 40, sign change of I22 asserted
   around the root.  Quadrature: Gauss-Legendre, adaptive in the degree (3 2^(m-1) nodes,
   mpmath's digit-doubling error estimate, tol 10^-(dps-2)) on each side of a0; the buckled side
   in b = pi/2 - a, cut geometrically (ratio 10) toward b = 0 when the branch point |m| = 0 at
   b = i atanh(lx/lz) is closer than the interval length (ref_stress.py's scheme).  Validation:
   Newton again at dps 60 with the taut side in 3 pieces instead of 2 and buckled cut ratio 4
   (different nodes).  Outputs lambda_x, Sigma_zz, nu = (1 - lx)/(lz - 1).
   Cross-check (not counted): the local stress at the root by tools/ref_cell.py's independent
   local_stress (192 Gauss nodes per side, a-variable on both sides; 18+ digits asserted).
2. Small-stretch series (virial), about lz = 1 (ref_limits.py's method): the uniaxial problem in
   scaled form (all integrals divided by e = lz - 1, lx = 1 - e nu, T(e efe)/e evaluated through
   the law function) solved for nu at e_j = j h, then exact polynomial interpolation in j
   (Vandermonde at twice the precision):
      run A: dps 100, h = 1e-6, j = 1..16 (reported);  run B: dps 90, h = 4e-7, j = 1..14;
      run C: dps 100, h = 2e-6, j = +-1..+-7 (analytic continuation to e < 0: taut law applied
      where (|m|^2-1)/e > 0).
   nu = sum_k nu_k e^k (k = 0..4 reported, 0..6 computed), lambda_x = 1 + sum_k c_k e^k
   (c_1..c_5, fitted from the lambda_x values themselves; checked c_k = -nu_{k-1}).
   Also Sigma_zz/e (e_zz_k, k = 0..4) from the same solves.
   Sanity checks: nu_0 equals the PAPER law's nu_c at the same eta (the bilinear small-strain
   medium, stiffnesses 1 and eta): ref_limits.py's solver of eq:nu0_transcendental at the same
   double eta (digits reported), and tests/data/limits_reference.json where eta is on its grid
   (that file uses the exact decimal eta, so agreement only to ~1e-16 is expected).
3. Far field (docs/MODEL.md §5-§6; src/asymptotic/far_field.rs): in s = ln(R/Rc), ep = u/R, er = lr - 1,
   d ep/ds = er - ep and
       d er/ds = [-(lr/lp)(Sigma_rr - Sigma_pp) - dSigma_rr/dlp (er - ep)] / dSigma_rr/dlr.
   The decaying solutions lie on the invariant curve er = n eps + h eps^2 + O(eps^3),
   eps = -ep.  With G(t) = (d er/ds)/t on (ep, er) = (-t, n t + h t^2), invariance gives
   G(0) = -n(n+1) and G'(0) = -(3n+2) h, and G'(0) = G_0'(0) + beta h is affine in h, so
   h = -G_0'(0)/(beta + 3n + 2)   (exactly the far_field.rs definition).
   Here: G(t) is evaluated exactly in mpmath from the scaled strains (er = t q1, ep = t q2; the
   stresses divided by t, the partials by differentiation under the integral), at t_j = j tau,
   j = 1..M, and G(0), G'(0) come from exact polynomial interpolation:
      run A: dps 60, tau = 1e-4, M = 14 (reported);  run B: dps 70, tau = 3e-5, M = 12.
   n: (i) root of n^2 C_rrrr(a0) - C_pppp(a0) = 0, tan^2 a0 = n (ref_limits.solve_n at eta_eff,
   bilinear moduli by quadrature); (ii) independently, root of G(t0; n, h=0) + n(n+1) = 0 with
   the full-law kernel at t0 = 1e-40 (dps 60; O(t0) error).  Both reported, with digits.
   Cross-check of h (independent of the series): the infinite-sheet collocation solutions of
   item 4 give q(R) = (er - n eps)/eps^2 at R/Rc = 30, 100, 300, 1000, 3000, extrapolated
   (Lagrange in eps) to eps = 0 -> "h_from_collocation" (digits ~10-13, limited by the
   collocation's absolute accuracy ~1e-26 divided by eps^2).
   Also asserted: G_A'(0) at h = 2 equals G_0'(0) + 2 beta (affinity).
4. Contracting cell (docs/MODEL.md §5), virial: tools/ref_cell.py's Chebyshev-Lobatto collocation in
   s = ln(R/Rc) (Newton on all nodal ep at dps 30, float64 Jacobian, mp residual; Robin far-field
   condition d ep/ds = -(n+1) ep at R_L), with ref_cell's Law replaced by the pluggable law.
   Infinite sheet, uc in {0.05, 0.2}: primary N = 192, R_L = 1e10, 48 Gauss nodes/side;
   validation N = 160; (R_L = 1e8, N = 160); (R_L = 1e12, N = 232); 96 nodes/side.  Bounded disc
   R_out = 55, uc = 0.2, (eta, e0) = (0.05, 0.2): wall map, N = 128; validation N = 96, N = 160,
   96 nodes/side.  "digits" = -log10 max relative change of k_c over the variants,
   "digits_all_outputs" the same over every reported output (capped at 25), as in ref_cell.py.
   Outputs: k_c = lambda_r/lambda_phi at Rc, lambda_r(Rc), Sigma_rr(Rc) ("traction"), and
   u/Rc, lambda_r, k, Sigma_rr, Sigma_pp at R/Rc = 2, 5, 10.

JSON schema: see the "schema" entry written into the file (and the reply of the session that
wrote this script).  Strings carry 25 significant digits (cell: 22, as ref_cell.py).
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
import ref_stress as RS   # noqa: E402  quadrature helpers (law-independent parts only)
import ref_limits as RL   # noqa: E402  nu_c / n of the bilinear medium, interpolation helpers
import ref_cell as RC     # noqa: E402  collocation machinery (law passed in duck-typed)

mp.dps = 30
OUT = os.path.join(HERE, '..', 'tests', 'data', 'exp_law_reference.json')
LIMITS = os.path.join(HERE, '..', 'tests', 'data', 'limits_reference.json')
T0 = time.time()
SIG = 25

PARAMS = [(0.05, 0.2), (0.3, 0.5)]
LZ = [1.01, 1.1, 1.3, 1.6, 2.0]


def log(*a):
    print('[%7.1fs]' % (time.time() - T0), *a, flush=True)


def s(x, n=SIG):
    with mp.workdps(max(mp.dps, n + 20)):
        return mpmath.nstr(x, n, strip_zeros=False, min_fixed=-5, max_fixed=8)


def digits(a, b, cap=40.0, floor=0):
    a, b = mpf(a), mpf(b)
    if a == b:
        return cap
    ref = max(abs(a), abs(b), mpf(floor))
    return float(min(cap, -mpmath.log10(abs(a - b) / ref)))


# ----------------------------------------------------------------------------------------------
# pluggable law
# ----------------------------------------------------------------------------------------------

class Law:
    """Fiber law from two functions taut(e) -> (T, T'), buckled(e) -> (T, T').

    Duck-typed for tools/ref_cell.py (T_dT, eps = None: no lock, eta = eta_eff)."""

    def __init__(self, name, params, taut, buckled):
        self.name = name
        self.params = params
        self.taut = taut
        self.buckled = buckled
        self.eps = None
        with mp.workdps(60):
            # T'(0-)/T'(0+): both branches evaluated (as analytic functions) at e = 0
            self.eta = self.buckled(mpf(0))[1] / self.taut(mpf(0))[1]

    def T_dT(self, e):
        return self.taut(e) if e >= 0 else self.buckled(e)


def make_exp_law(eta, e0):
    eta_m = mpf(eta)    # doubles are exact in mpf at any precision
    e0_m = mpf(e0)

    def taut(e):
        z = e / e0_m
        return e0_m * mpmath.expm1(z), mpmath.exp(z)

    def buckled(e):
        return eta_m * e, eta_m

    return Law('exponential', {'eta': eta, 'e0': e0}, taut, buckled)


# ----------------------------------------------------------------------------------------------
# 1. uniaxial at finite stretch
# ----------------------------------------------------------------------------------------------

def side_integrand(geo, law, p, side, comps):
    l1, L1s, L2s, A1, A2 = geo.l1, geo.L1s, geo.L2s, geo.A1, geo.A2
    taut = side == 'taut'
    fun = law.taut if taut else law.buckled

    def f(t):
        ct, st = mpmath.cos_sin(t)
        if taut:
            c, sn = ct * ct, st * st
        else:
            c, sn = st * st, ct * ct
        M2 = L1s * c + L2s * sn
        M = mpmath.sqrt(M2)
        e = (A1 * c + A2 * sn) / (M + 1)
        T, Tp = fun(e)
        inv = 1 / M if p == 1 else 1 / M2
        base = T * inv
        out = []
        for cn in comps:
            if cn == 'i11':
                out.append(base * c)
            elif cn == 'i22':
                out.append(base * sn)
            elif cn == 'd22_x':   # d/dx, x = ln l2: d|m|/dx = l2^2 sin^2/|m|
                out.append(sn * (Tp - p * T / M) * inv * L2s * sn / M)
        return out
    return f


def uni_integrals(law, p, e1, x, comps, pieces):
    geo = RS.Geo(e1, x=x)
    tol = mpf(10) ** (-(mp.dps - 2))
    tot = [mpf(0)] * len(comps)
    for side, hi in (('taut', geo.a0), ('buckled', geo.b0)):
        if hi == 0:
            continue
        f = side_integrand(geo, law, p, side, comps)
        pts = [hi * j / pieces for j in range(pieces + 1)]
        if side == 'buckled':
            # branch point |m| = 0 at b = i atanh(l2/l1): geometric cuts toward b = 0
            r = geo.l2 / geo.l1
            pts = RS.geom_points(hi, mpmath.atanh(r), 10 if pieces == 2 else 4)
        S = RS.integrate(f, pts, len(comps), 'gl', tol)
        tot = [tot[i] + S[i] for i in range(len(comps))]
    return geo, dict(zip(comps, tot))


def newton_x(law, p, e1, x0, rtol, pieces, maxit=100):
    lo, hi = None, mpf(0)
    x = x0
    for _ in range(maxit):
        _, r = uni_integrals(law, p, e1, x, ['i22', 'd22_x'], pieces)
        g, gp = r['i22'], r['d22_x']
        assert gp > 0
        if g > 0:
            hi = min(hi, x)
        elif g < 0:
            lo = x if lo is None else max(lo, x)
        else:
            return x
        xn = x - g / gp
        if abs(xn - x) <= rtol * abs(x):
            return xn
        if xn >= hi or (lo is not None and xn <= lo):
            xn = (lo + hi) / 2 if lo is not None else 2 * x
        x = xn
    raise RuntimeError('Newton did not converge')


def uni_outputs(law, p, e1, x, pieces):
    geo, r = uni_integrals(law, p, e1, x, ['i11', 'i22'], pieces)
    szz = 2 / mp.pi * geo.l1 / geo.l2 * r['i11']
    return dict(ln_lx=x, lx=geo.l2, nu=-geo.e2 / e1, sigma_zz=szz, k=geo.l1 / geo.l2,
                alpha0=geo.a0, i22=r['i22'])


def uniaxial_point(law, p, lz):
    with mp.workdps(20):
        e1 = mpf(lz) - 1
        x1 = newton_x(law, p, e1, -0.4 * e1, mpf('1e-14'), 2)
    with mp.workdps(40):
        e1 = mpf(lz) - 1
        x2 = newton_x(law, p, e1, +x1, mpf('1e-34'), 2)
        ga = uni_integrals(law, p, e1, x2 * (1 + mpf('1e-32')), ['i22'], 2)[1]['i22']
        gb = uni_integrals(law, p, e1, x2 * (1 - mpf('1e-32')), ['i22'], 2)[1]['i22']
        assert ga < 0 < gb, 'no sign change around the root'
        P = uni_outputs(law, p, e1, x2, 2)
    with mp.workdps(60):
        e1 = mpf(lz) - 1
        x3 = newton_x(law, p, e1, +x2, mpf('1e-54'), 3)
        V = uni_outputs(law, p, e1, x3, 3)
    with mp.workdps(30):   # cross-check by ref_cell.py's local stress (not counted)
        xs = P['lx'] - 1
        Srr, Spp = RC.local_stress(law, p, mpf(lz) - 1, xs, 7, partials=False)
        dcc = digits(Srr, P['sigma_zz'], cap=30)
        scale = abs(Srr)
        dpp = min(30.0, float(-mpmath.log10(abs(Spp) / scale + mpf(10) ** -40)))
    return P, V, dcc, dpp


def part1(laws):
    out = []
    dmin = 99.0
    for law in laws:
        for kernel, p in (('virial', 1), ('unit', 2)):
            for lz in LZ:
                t1 = time.time()
                P, V, dcc, dpp = uniaxial_point(law, p, lz)
                with mp.workdps(60):
                    dg = min(digits(P[k], V[k]) for k in ('ln_lx', 'lx', 'nu', 'sigma_zz'))
                assert dg >= 32, dg
                assert dcc >= 18 and dpp >= 18, (dcc, dpp)
                dmin = min(dmin, dg)
                with mp.workdps(40):
                    out.append({'eta': law.params['eta'], 'e0': law.params['e0'], 'kernel': kernel,
                                'lz': lz, 'e1': float(mpf(lz) - 1),
                                'lambda_x': s(P['lx']), 'ln_lambda_x': s(P['ln_lx']),
                                'nu': s(P['nu']), 'sigma_zz': s(P['sigma_zz']), 'k': s(P['k']),
                                'alpha0': s(P['alpha0']),
                                'digits': round(dg, 1), 'digits_crosscheck_ref_cell': round(min(dcc, dpp), 1)})
                log('uniax eta=%g e0=%g %-6s lz=%r: lx=%s nu=%s Szz=%s  (%.1f digits; ref_cell %.1f) %.1fs'
                    % (law.params['eta'], law.params['e0'], kernel, lz, mpmath.nstr(P['lx'], 20),
                       mpmath.nstr(P['nu'], 15), mpmath.nstr(P['sigma_zz'], 15), dg,
                       min(dcc, dpp), time.time() - t1))
    return out, dmin


# ----------------------------------------------------------------------------------------------
# 2. small-stretch series
# ----------------------------------------------------------------------------------------------

class Scaled:
    """Uniaxial problem at lz = 1 + e, lx = 1 - e nu, integrals divided by e (virial)."""

    def __init__(self, law, rule):
        self.law = law
        self.rule = rule

    def ints(self, e, nu, comps):
        law = self.law
        c1 = 2 + e                 # e1 (2 + e1)/e
        c2 = nu * (2 - e * nu)     # -e2 (2 + e2)/e
        a0 = mpmath.atan2(mpmath.sqrt(c1), mpmath.sqrt(c2))

        def mk(fun):
            def f(t):
                ct, st = mpmath.cos_sin(t)
                ca2, sa2 = ct * ct, st * st
                qe = c1 * ca2 - c2 * sa2
                m = mpmath.sqrt(1 + e * qe)
                efe = qe / (m + 1)
                Te = fun(e * efe)[0] / e
                g = Te / m
                return [g * sa2 if cn == 'i22' else g * ca2 for cn in comps]
            return f
        tol = mpf(10) ** (-(mp.dps - 3))
        A = RS.integrate(mk(law.taut), [mpf(0), a0 / 2, a0], len(comps), self.rule, tol)
        B = RS.integrate(mk(law.buckled), [a0, (a0 + mp.pi / 2) / 2, mp.pi / 2], len(comps),
                         self.rule, tol)
        return [A[i] + B[i] for i in range(len(comps))]

    def solve(self, e, guess, dguess):
        f = lambda nu: self.ints(e, nu, ['i22'])[0]
        nu = RL.secant(f, mpf(guess), mpf(guess) + mpf(dguess))
        RL.check_sign_change(f, nu)
        lx = 1 - e * nu
        ezz = 2 / mp.pi * ((1 + e) / lx) * self.ints(e, nu, ['i11'])[0]
        return dict(nu=nu, lx=lx, ezz=ezz)


NORD = 7


def series_run(law, dps, h, nodes, rule, nu0):
    with mp.workdps(dps):
        U = Scaled(law, rule)
        h = mpf(h)
        sols = {}
        done_t, done_nu = [0], [mpf(nu0)]
        for j in sorted(nodes, key=abs):
            g = mpf(0)
            pts = list(zip(done_t, done_nu))[-8:]
            for i, (ti, yi) in enumerate(pts):
                w = mpf(1)
                for k2, (tk, _) in enumerate(pts):
                    if k2 != i:
                        w *= mpf(j - tk) / (ti - tk)
                g += w * yi
            dg = mpf(10) ** (-min(40, 6 + 6 * len(pts)))
            sols[j] = U.solve(j * h, g, dg)
            done_t.append(j)
            done_nu.append(sols[j]['nu'])
        ts = sorted(nodes)
        return {key: RL.fit_coeffs(ts, [sols[t][key] for t in ts], h, NORD)
                for key in ('nu', 'lx', 'ezz')}


def part2(laws):
    lim = json.load(open(LIMITS))
    grid = {e['eta']: e for e in lim['small_strain']}
    out = []
    for law in laws:
        t1 = time.time()
        eta = law.params['eta']
        with mp.workdps(60):
            nu_c_paper, _ = RL.solve_nu_c(mpf(eta), 'eq')
        A = series_run(law, 100, '1e-6', list(range(1, 17)), 'gl', nu_c_paper)
        B = series_run(law, 90, '4e-7', list(range(1, 15)), 'ts', nu_c_paper)
        C = series_run(law, 100, '2e-6', [j for j in range(-7, 8) if j], 'gl', nu_c_paper)
        F = mpf('1e-20')
        with mp.workdps(100):
            dig = {k: [min(digits(a, b, 60, F), digits(a, c, 60, F))
                       for a, b, c in zip(A[k], B[k], C[k])] for k in A}
            dlx = [digits(A['lx'][k], -A['nu'][k - 1], 60, F) for k in range(1, NORD)]
            d0 = digits(A['nu'][0], nu_c_paper, 60)
            dfile = digits(A['nu'][0], mpf(grid[eta]['nu_c'])) if eta in grid else None
        log('series eta=%g e0=%g  (%.0fs)' % (eta, law.params['e0'], time.time() - t1))
        for k in A:
            log('   %-3s %s' % (k, ' '.join(mpmath.nstr(c, 14) for c in A[k])))
            log('       digits ' + ' '.join('%.1f' % v for v in dig[k]))
        log('   nu_0 vs paper-law nu_c(eta) %.1f digits; vs limits_reference.json %s; '
            'c_k vs -nu_(k-1) %.1f' % (d0, 'n/a' if dfile is None else '%.1f' % dfile, min(dlx)))
        assert d0 >= 40, d0
        for k in ('nu', 'lx', 'ezz'):
            assert min(dig[k][:6]) >= 30, (k, dig[k])
        assert min(dlx) >= 30
        out.append({'eta': eta, 'e0': law.params['e0'], 'kernel': 'virial',
                    'nu': [s(c) for c in A['nu'][:5]],
                    'lambda_x': [s(c) for c in A['lx'][1:6]],
                    'e_zz': [s(c) for c in A['ezz'][:5]],
                    'digits_nu': [round(v, 1) for v in dig['nu'][:5]],
                    'digits_lambda_x': [round(v, 1) for v in dig['lx'][1:6]],
                    'digits_e_zz': [round(v, 1) for v in dig['ezz'][:5]],
                    'nu_c_paper_law_same_eta': s(nu_c_paper),
                    'digits_nu0_vs_paper_nu_c': round(d0, 1),
                    'nu_c_limits_reference_json': None if dfile is None else grid[eta]['nu_c'],
                    'digits_nu0_vs_limits_reference_json': None if dfile is None else round(dfile, 1),
                    'digits_lambda_x_vs_minus_nu': round(min(dlx), 1)})
    return out


# ----------------------------------------------------------------------------------------------
# 3. far field: n and h
# ----------------------------------------------------------------------------------------------

def G_of_t(law, t, n, h, rule='gl'):
    """G(t) = (d er/ds)/t on (ep, er) = (-t, n t + h t^2), from scaled strains (module docs)."""
    q1 = n + h * t      # er/t
    q2 = mpf(-1)        # ep/t
    lr = 1 + t * q1
    lp = 1 + t * q2
    A = q1 * (2 + t * q1)       # er(2+er)/t > 0
    B = q2 * (2 + t * q2)       # ep(2+ep)/t < 0
    a0 = mpmath.atan2(mpmath.sqrt(A), mpmath.sqrt(-B))

    def mk(fun):
        def f(a):
            ca, sa = mpmath.cos_sin(a)
            c2, s2 = ca * ca, sa * sa
            qe = A * c2 + B * s2            # (|m|^2 - 1)/t
            m = mpmath.sqrt(1 + t * qe)
            efe = qe / (m + 1)              # e/t
            T, Tp = fun(t * efe)
            Tt = T / t                      # T/t
            g1 = Tt / m                     # (T/|m|)/t
            k = (Tp - t * Tt / m) / m / m   # (T' - T/|m|)/|m| / |m|
            return [g1 * c2, g1 * s2, k * lr * c2 * c2, k * lp * s2 * c2]
        return f
    tol = mpf(10) ** (-(mp.dps - 3))
    P = RS.integrate(mk(law.taut), [mpf(0), a0 / 2, a0], 4, rule, tol)
    Q = RS.integrate(mk(law.buckled), [a0, (a0 + mp.pi / 2) / 2, mp.pi / 2], 4, rule, tol)
    I1s, I2s, I1x, I1y = [P[i] + Q[i] for i in range(4)]
    f2 = 2 / mp.pi
    srr_t = f2 * lr / lp * I1s
    spp_t = f2 * lp / lr * I2s
    srr_lr = f2 * (t * I1s / lp + lr / lp * I1x)
    srr_lp = f2 * (-lr / (lp * lp) * t * I1s + lr / lp * I1y)
    return (-(lr * (srr_t - spp_t)) / lp - srr_lp * (q1 - q2)) / srr_lr


def G_series(law, n, h, dps, tau, M, rule):
    with mp.workdps(dps):
        tau = mpf(tau)
        ts = list(range(1, M + 1))
        ys = [G_of_t(law, j * tau, n, mpf(h), rule) for j in ts]
        c = RL.fit_coeffs(ts, ys, tau, 2)
        return c[0], c[1]


def n_from_kernel(law, n_guess):
    with mp.workdps(60):
        t0 = mpf(10) ** -40
        f = lambda n: G_of_t(law, t0, n, mpf(0)) + n * (n + 1)
        return RL.secant(f, mpf(n_guess) * (1 - mpf('1e-8')), mpf(n_guess) * (1 + mpf('1e-8')),
                         rtol=mpf(10) ** -50)


def part3(law):
    t1 = time.time()
    eta = law.params['eta']
    with mp.workdps(60):
        eta_eff = +law.eta
        n_mod = RL.solve_n(eta_eff, 'angle')
    n_ker = n_from_kernel(law, n_mod)
    with mp.workdps(60):
        dn = digits(n_mod, n_ker, 60)
    assert dn >= 35, dn
    res = {}
    for tag, (dps, tau, M) in (('A', (60, '1e-4', 14)), ('B', (70, '3e-5', 12))):
        with mp.workdps(dps):
            n = +n_mod
            g0, d0 = G_series(law, n, 0, dps, tau, M, 'gl')
            g1, d1 = G_series(law, n, 1, dps, tau, M, 'gl')
            beta = d1 - d0
            h = -d0 / (beta + 3 * n + 2)
            res[tag] = dict(n=n, g0=g0, g0b=g1, d0=d0, beta=beta, h=h)
            if tag == 'A':
                _, d2 = G_series(law, n, 2, dps, tau, M, 'gl')
                daff = digits(d2, d0 + 2 * beta, 60)
    with mp.workdps(60):
        A, B = res['A'], res['B']
        n = A['n']
        dh = digits(A['h'], B['h'], 60)
        dg0 = min(digits(A['g0'], -n * (n + 1), 60), digits(A['g0b'], -n * (n + 1), 60))
    log('far field eta=%g e0=%g: n (moduli) = %s, n (kernel) %.1f digits; G(0) = -n(n+1) %.1f '
        'digits; h = %s (A/B %.1f digits; affinity %.1f)  %.0fs'
        % (eta, law.params['e0'], mpmath.nstr(n, 25), dn, dg0, mpmath.nstr(A['h'], 25), dh, daff,
           time.time() - t1))
    assert dh >= 30 and dg0 >= 30 and daff >= 30
    return {'n': A['n'], 'n_kernel': n_ker, 'digits_n': dn, 'h': A['h'], 'digits_h': dh,
            'g0': A['g0'], 'dG0': A['d0'], 'beta': A['beta'], 'digits_g0': dg0,
            'digits_affine': daff}


# ----------------------------------------------------------------------------------------------
# 4. contracting cell (ref_cell.py's collocation with the pluggable law)
# ----------------------------------------------------------------------------------------------

class LawProblem(RC.Problem):
    def __init__(self, law, n, uc, outer, L=None, N=64, qdeg=5, wallmap=True):
        RC.Problem.__init__(self, float(law.params['eta']), None, 'virial', uc, outer, L=L, N=N,
                            qdeg=qdeg, wallmap=wallmap)
        self.law = law       # replaces ref_cell's paper law
        self.n = +n          # far-field exponent of this law (eta_eff), part 3


R_OUT = [2, 5, 10]
R_H = [30, 100, 300, 1000, 3000]
PRIMARY_INF = ('primary', 192, 10, 5, False)
VARIANTS_INF = [('N=160', 160, 10, 5, False), ('R_L=1e8,N=160', 160, 8, 5, False),
                ('R_L=1e12,N=232', 232, 12, 5, False), ('qdeg=6 (96 nodes/side)', 192, 10, 6, False)]
PRIMARY_DISC = ('primary', 128, None, 5, True)
VARIANTS_DISC = [('N=96', 96, None, 5, True), ('N=160', 160, None, 5, True),
                 ('qdeg=6 (96 nodes/side)', 128, None, 6, True)]


def make_cell(law, n, uc, outer, N, LR, qdeg, wallmap):
    L = None if outer is not None else mpmath.log(mpf(10) ** LR)
    return LawProblem(law, n, uc, outer, L=L, N=N, qdeg=qdeg, wallmap=wallmap)


def cell_case(law, n, uc, outer):
    t0 = time.time()
    prim = PRIMARY_DISC if outer is not None else PRIMARY_INF
    variants = VARIANTS_DISC if outer is not None else VARIANTS_INF
    with mp.workdps(RC.DPS):
        P = make_cell(law, n, uc, outer, *prim[1:])
        E = P.solve_cold()
        o = RC.outputs(P, E, R_OUT)
        log('  cell eta=%g e0=%g uc=%r outer=%r primary: k_c = %s lambda_r_c = %s traction = %s (%.0fs)'
            % (law.params['eta'], law.params['e0'], uc, outer, mpmath.nstr(o['k_c'], 20),
               mpmath.nstr(o['lambda_r_c'], 20), mpmath.nstr(o['traction'], 20), time.time() - t0))
        worst_k = mpf(0)
        worst_all = mpf(0)
        rep = []
        for (label, N, LR, q, wm) in variants:
            t1 = time.time()
            Q = make_cell(law, n, uc, outer, N, LR, q, wm)
            EQ = Q.solve(E0=Q.interp_from(P, E))
            oq = RC.outputs(Q, EQ, R_OUT)
            rk = RC.rel(o['k_c'], oq['k_c'])
            ra = max(RC.rel(a[1], b[1]) for a, b in zip(RC.flat(o), RC.flat(oq)))
            worst_k = max(worst_k, rk)
            worst_all = max(worst_all, ra)
            rep.append({'variant': label, 'k_c': RC.s_(oq['k_c']),
                        'digits_k_c': round(RC.digits_of(rk), 2), 'digits_all': round(RC.digits_of(ra), 2)})
            log('    %-24s k_c = %s digits(k_c) %.1f digits(all) %.1f (%.0fs)'
                % (label, mpmath.nstr(oq['k_c'], 20), RC.digits_of(rk), RC.digits_of(ra),
                   time.time() - t1))
        hq = None
        if outer is None:    # far-field curvature from the collocation solution
            nn = P.n
            xs, qs = [], []
            for R in R_H:
                v = P.point(E, R)
                eps = -v['ep']
                xs.append(eps)
                qs.append((v['er'] - nn * eps) / (eps * eps))
            hq = RL.lagrange_at_zero(xs, qs)
        res = {'eta': law.params['eta'], 'e0': law.params['e0'], 'kernel': 'virial',
               'contraction': uc, 'outer': outer,
               'k_c': RC.s_(o['k_c']), 'lambda_r_c': RC.s_(o['lambda_r_c']),
               'traction': RC.s_(o['traction']),
               'fields': {'r': [float(R) for R in R_OUT]}}
        for key, lst in o['fields'].items():
            res['fields'][key] = [RC.s_(v) for v in lst]
        res['digits'] = round(RC.digits_of(worst_k), 2)
        res['digits_all_outputs'] = round(RC.digits_of(worst_all), 2)
        res['discretisation'] = {'N': prim[1], 'R_L': None if prim[2] is None else float(10 ** prim[2]),
                                 'wall_map': prim[4], 'gauss_nodes_per_side': 3 * 2 ** (prim[3] - 1),
                                 'dps': RC.DPS}
        res['validation'] = rep
    return res, hq


# ----------------------------------------------------------------------------------------------

SCHEMA = {
    'laws[]': 'one entry per (eta, e0); eta, e0 are the IEEE doubles of the law',
    'laws[].uniaxial[]': 'kernel (virial p=1 | unit p=2), lz (double), e1 = lz - 1 (exact), '
                         'lambda_x (root of Sigma_xx = 0, 0 < lx < 1), ln_lambda_x, '
                         'nu = (1 - lx)/(lz - 1), sigma_zz = Sigma_zz (MODEL.md §3 normalization), '
                         'k = lz/lx, alpha0 = crossover angle, digits (dps 40 vs dps 60, other '
                         'nodes), digits_crosscheck_ref_cell (stress at the root by ref_cell.local_stress)',
    'laws[].series': 'virial; nu[k] = nu_k, k = 0..4 (nu = sum nu_k (lz-1)^k, nu_0 = nu_c); '
                     'lambda_x[k-1] = c_k, k = 1..5 (lambda_x = 1 + sum c_k (lz-1)^k); '
                     'e_zz[k] = coefficient k of Sigma_zz/(lz-1); digits_* per coefficient '
                     '(min over runs B and C vs A); nu_c_paper_law_same_eta and the digits of nu_0 '
                     'against it (sanity check: nu_c depends only on eta)',
    'laws[].far_field': 'n (far-field exponent, bilinear moduli root), n_kernel (root of '
                        'G(0) = -n(n+1) with the full-law kernel), digits_n; h (curvature of the '
                        'invariant curve er = n eps + h eps^2, eps = -u/R, far_field.rs definition), '
                        'digits_h (run A vs run B), G0 = G(0) at h=0, dG0 = G_0\'(0), beta = dG\'(0)/dh, '
                        'h_from_collocation (independent cross-check from the cell solutions) and '
                        'its digits against h, density_excess_coeff2 = n^2 - n + 1 - h, '
                        'anisotropy_excess_coeff2 = h + n + 1',
    'laws[].cell[]': 'virial; contraction = uc/Rc, outer = null (infinite sheet) or R_out/Rc; '
                     'k_c = lambda_r/lambda_phi at Rc, lambda_r_c, traction = Sigma_rr(Rc); '
                     'fields at r = R/Rc in fields.r: u (= u/Rc, negative: inward), lambda_r, k, '
                     'sigma_rr, sigma_pp; digits (k_c), digits_all_outputs, validation variants',
}


def main():
    laws = [make_exp_law(*pp) for pp in PARAMS]
    for law in laws:
        assert law.eta == mpf(law.params['eta'])
    log('part 1: uniaxial')
    uni, umin = part1(laws)
    log('part 2: series')
    ser = part2(laws)
    log('part 3: far field')
    ff = [part3(law) for law in laws]
    log('part 4: cell')
    cells = []
    hcol = []
    for law, f in zip(laws, ff):
        lst = []
        hs = []
        for uc in (0.05, 0.2):
            r, hq = cell_case(law, f['n'], uc, None)
            lst.append(r)
            hs.append(hq)
        if law.params == {'eta': 0.05, 'e0': 0.2}:
            r, _ = cell_case(law, f['n'], 0.2, 55.0)
            lst.append(r)
        cells.append(lst)
        with mp.workdps(30):
            dhs = [digits(hq, f['h'], 30) for hq in hs]
        log('  h from collocation: %s (uc 0.05: %.1f digits, uc 0.2: %.1f digits vs series h)'
            % (', '.join(mpmath.nstr(hq, 15) for hq in hs), dhs[0], dhs[1]))
        assert min(dhs) >= 7, dhs
        hcol.append((hs, dhs))
    for law, f in zip(laws, ff):
        n = f['n']
        assert abs(RC.far_field_n(law.params['eta']) - n) < mpf('1e-25')

    entries = []
    for i, law in enumerate(laws):
        f = ff[i]
        hs, dhs = hcol[i]
        with mp.workdps(60):
            far = {'n': s(f['n']), 'n_kernel': s(f['n_kernel']), 'digits_n': round(f['digits_n'], 1),
                   'h': s(f['h']), 'digits_h': round(f['digits_h'], 1),
                   'G0': s(f['g0']), 'dG0': s(f['dG0']), 'beta': s(f['beta']),
                   'digits_G0_vs_minus_n_n_plus_1': round(f['digits_g0'], 1),
                   'h_from_collocation': [s(hq, 15) for hq in hs],
                   'h_from_collocation_uc': [0.05, 0.2],
                   'digits_h_collocation': [round(d, 1) for d in dhs],
                   'density_excess_coeff2': s(f['n'] ** 2 - f['n'] + 1 - f['h']),
                   'anisotropy_excess_coeff2': s(f['h'] + f['n'] + 1)}
        entries.append({'law': 'exponential: taut T = e0 (exp(e/e0) - 1), buckled T = eta e',
                        'eta': law.params['eta'], 'e0': law.params['e0'],
                        'uniaxial': [u for u in uni if u['eta'] == law.params['eta']
                                     and u['e0'] == law.params['e0']],
                        'series': ser[i], 'far_field': far, 'cell': cells[i]})
    data = {
        'source': 'tools/ref_exp_law.py (Python %s, mpmath %s): pluggable-law mpmath reference '
                  '(uniaxial Newton in ln lx with split Gauss-Legendre; series by exact '
                  'interpolation of scaled solves; far-field curvature from the exact G(t) '
                  'interpolated at t -> 0; cell by ref_cell.py collocation); see the docstring'
                  % (sys.version.split()[0], mpmath.__version__),
        'dps': {'uniaxial': 40, 'uniaxial_validation': 60, 'series': 100, 'far_field': 60,
                'cell': RC.DPS},
        'min_digits_uniaxial': round(umin, 1),
        'schema': SCHEMA,
        'laws': entries,
    }
    with open(OUT, 'w') as fh:
        json.dump(data, fh, indent=1)
        fh.write('\n')
    log('wrote', os.path.normpath(OUT))


if __name__ == '__main__':
    main()
