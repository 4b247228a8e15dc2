#!/usr/bin/env python3
"""Independent high-precision reference values for the small-strain, far-field and
small-stretch limits of the fiber-network model (docs/MODEL.md §4, §6, §7).

Writes tests/data/limits_reference.json.  Run from the repository root:

    nice -n 10 python3 tools/ref_limits.py

Pure Python 3 + mpmath 1.3.0; deterministic (no randomness, fixed grids).  Takes a few
minutes on one core.

What is computed, and how (no closed form of the Rust code is used; every integral is
a numerical quadrature of its defining integrand, split at the crossover angle a0):

1. Small-strain limits, eta grid {1, 0.9, ..., 1e-6} (inputs are the exact decimals).
   * nu_c: root of eq:nu0_transcendental,
         (1-eta)[A(a0) - nu B(a0)] + (eta pi/16)(1 - 3 nu) = 0,   nu = cot^2 a0,
     with A = int_0^a0 cos^2 sin^2, B = int_0^a0 sin^4 by mp.quad (Gauss-Legendre),
     solved for a0 (bisection to 1e-10, then secant to full precision, then a sign
     change of the residual around the root is checked).
     Validation (a): the linearised Sigma_xx written directly as the split integral
         int_0^a0 (cos^2 - nu sin^2) sin^2 + eta int_a0^{pi/2} (cos^2 - nu sin^2) sin^2,
     tanh-sinh quadrature, 20 more digits.
     Validation (b): the full finite-strain uniaxial problem (docs/MODEL.md §4) solved
     at lz - 1 = 1e-12, 1e-13, 1e-14, 1e-15 (dps 60) for eps* = 0.3 and eps* = inf,
     cubic Richardson (Lagrange) extrapolation to lz - 1 = 0.  Must agree with nu_c and
     must not depend on eps*.
   * alpha0_c = arctan(1/sqrt nu_c), fb_small = 1 - 2 alpha0_c/pi, rho_slope = nu_c - 1.
   * e0_zz: (i) linearised bilinear medium, E0 = C_zzzz - nu_c C_zzxx with the moduli
     C_ijkl(a0) = (2/pi)[int_0^a0 n_i n_j n_k n_l + eta int_a0^{pi/2} ...] by quadrature
     (also checks nu_c = C_xxzz / C_xxxx); (ii) E_zz = Sigma_zz/(lz-1) of the full
     problem, Richardson-extrapolated as above, for both eps*.
   * eta at which nu_c = 1 (a0 = pi/4): solved by secant on eta over the nested nu_c
     solver, and cross-checked against the linear-in-eta solution with A(pi/4), B(pi/4)
     by quadrature, and against (4 - pi)/(4 + pi) (derived here by hand).
2. Far-field exponent n(eta): root of tan^4(a0) C_rrrr(a0) - C_pppp(a0) = 0 with
   C_rrrr, C_pppp the bilinear fourth moments by quadrature; n = tan^2 a0.  Validation:
   written as n^2 C_rrrr(arctan sqrt n) - C_pppp(arctan sqrt n) = 0 and solved for n,
   tanh-sinh, 20 more digits.  alpha0_far = arctan(sqrt n), fb_far = 1 - 2 alpha0_far/pi.
3. nu_c and n at eta = 10^-k (k = 2..10) and 1 - eta = 10^-k (k = 1..6) (plus e0_zz),
   same solvers and validations; fits of the eta -> 0 corrections are printed and
   stored under "eta_small_fits".
4. Taylor coefficients (orders 0..6) about e = lz - 1 = 0 of nu(e), lambda_x(e),
   rho(e) = 1/((1+e) lambda_x) and E_zz(e) = Sigma_zz/e, for
   (eta, eps*) in {(0.05, 0.3), (0.5, 1.0), (1.0, inf), (0.2, inf), (1.0, 0.3)}.
   The full uniaxial problem (I22 = 0, integrand normalised by e so every quantity is
   O(1); |m|^2 - 1 = e1(2+e1)cos^2 + e2(2+e2)sin^2 with e1 = e, e2 = -e nu exact mpf;
   e(a) = (|m|^2-1)/(|m|+1); crossover from the same products) is solved at e_j = j h,
   j = 1..M, and the coefficients come from exact interpolation of the M points
   (Vandermonde in the integer node j, solved at twice the working precision).
     run A: dps 100, h = 1e-6, M = 16, Gauss-Legendre   (reported values)
     run B: dps  90, h = 4e-7, M = 14, tanh-sinh        (validation; "digits")
     run C: dps 100, h = 2e-6, nodes j = +-1..+-7 (the analytic continuation of the
            e > 0 formula to e < 0: central interpolation), Gauss-Legendre   (check)
   lambda_x, rho and E_zz are fitted from their own values; lambda_x and rho are also
   checked against the series composed from nu.  Order 0 must equal nu_c and e0_zz.

Extra diagnostics (also asserted):
   * eta -> 1 slopes d(nu_c, n, e0_zz)/d(1-eta) from 1 - eta = 1e-4..1e-6 against the
     hand-derived 1/(sqrt(3) pi), -4/(3 pi), sqrt(3)/(6 pi) - 1/9.
   * eta -> 0: nu_c = X^-2 [1 - (8/21) X^2 + (4/21) X^4 - (2/5) eta + ...],
     X^5 = 45 pi eta/32, and n = Y^2 [1 + (2/7) Y^2 - (65/147) Y^4 + (2/5) eta + ...],
     Y^5 = 15 pi eta/64 (NB: not (3 pi eta/16)^(2/5) as an earlier statement of the model said; the ratio
     tends to (5/4)^(2/5)).  Checked from eta = 1e-2..1e-10 and 1e-20..1e-40.
   * order-1 series probe ("series_order1_probe"): nu_1 = 0 for eps* = inf at every eta
     tried (0.05, 0.5, 1), and nu_1 eps*, (e_zz_1 - e_zz_1(inf)) eps* do not depend on
     eps* (0.3, 1, 3).  Material-linear (eta = 1, eps* = inf) coefficients are rational
     ("exact_rational"; e.g. nu = 1/3 - 2/81 e^2 + 1/81 e^3 - 5/729 e^4 + ...).

Every agreement is asserted (thresholds below) and the achieved digits are recorded:
"digits" = min over the validations listed above (relative; for the series a
coefficient that vanishes exactly is measured against 1e-20 and written as "0").
"checks_small_strain" lists every individual agreement.
"""
import json
import math
import os
import sys
import time
from fractions import Fraction

import mpmath as mp

T_START = time.time()
mp.mp.dps = 60
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'tests', 'data', 'limits_reference.json')

SIG = 30          # significant digits written
DPS1 = 60         # small-strain / far-field primary precision
DPSV = 80         # their validation precision
MIN_DIGITS = 32   # required agreement for every written small-strain number


def log(*a):
    print('[%7.1fs]' % (time.time() - T_START), *a, flush=True)


def s(x, n=SIG):
    """x as a string of n significant digits.  The conversion is done at (at least)
    2 SIG + 20 digits so that a high-precision mpf is not rounded to the ambient
    precision first."""
    with mp.workdps(max(mp.mp.dps, 2 * SIG + 20)):
        return mp.nstr(x if isinstance(x, mp.mpf) else mp.mpf(x), n, strip_zeros=False)


ZERO_TOL = mp.mpf('1e-50')   # series coefficients below this are exact zeros (see log)


def sc(x):
    """Series coefficient as a string; exact zeros (|x| < ZERO_TOL) written as '0'."""
    return '0' if abs(x) < ZERO_TOL else s(x)


def digits(x, y, floor=0):
    """Number of agreeing significant digits of x and y (capped at mp.mp.dps).
    With floor > 0 the reference magnitude is max(|x|, |y|, floor), so that an exactly
    vanishing quantity gets the number of digits to which it vanishes below floor."""
    x, y = mp.mpf(x), mp.mpf(y)
    d = abs(x - y)
    ref = max(abs(x), abs(y), mp.mpf(floor))
    if d == 0:
        return float(mp.mp.dps)
    if ref == 0:
        return float(-mp.log10(d))
    return float(min(mp.mp.dps, -mp.log10(d / ref)))


def Q(f, a, b, meth):
    return mp.quad(f, [a, b], method=meth)


# --------------------------------------------------------------------------- roots
def secant(f, x0, x1, rtol=None, maxit=200):
    if rtol is None:
        rtol = mp.mpf(10) ** (-(mp.mp.dps - 6))
    f0, f1 = f(x0), f(x1)
    for _ in range(maxit):
        if f1 == 0:
            return x1
        if f1 == f0:
            break
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        if abs(x2 - x1) <= rtol * abs(x2):
            return x2
        x0, f0 = x1, f1
        x1, f1 = x2, f(x2)
    return x1


def check_sign_change(f, x, rel=None):
    if rel is None:
        rel = mp.mpf(10) ** (-int(0.75 * mp.mp.dps))
    lo, hi = f(x * (1 - rel)), f(x * (1 + rel))
    assert lo * hi <= 0, ('no sign change around root', x, lo, hi)


def root(f, lo, hi):
    """Bracketed root: bisection (at low precision) to rel. width 1e-10, then secant at
    the working precision from the bracket ends, then a sign-change check."""
    lo, hi = mp.mpf(lo), mp.mpf(hi)
    dps = mp.mp.dps
    with mp.workdps(25):
        flo, fhi = f(lo), f(hi)
        assert flo * fhi < 0, ('bad bracket', lo, hi, flo, fhi)
        a, b, fa = lo, hi, flo
        while b - a > mp.mpf('1e-10') * abs(b):
            c = (a + b) / 2
            fc = f(c)
            if fc == 0:
                a = b = c
                break
            if (fc < 0) == (fa < 0):
                a, fa = c, fc
            else:
                b = c
    with mp.workdps(dps):
        if a == b:
            b = a * (1 + mp.mpf('1e-12'))
        x = secant(f, mp.mpf(a), mp.mpf(b))
        assert lo < x < hi, ('root left the bracket', x, lo, hi)
        check_sign_change(f, x)
        return x


# ------------------------------------------------------ small-strain bilinear medium
def cs2(t):
    c = mp.cos(t)
    return c * c


def sn2(t):
    v = mp.sin(t)
    return v * v


def I_c4(a, b, meth):
    return Q(lambda t: cs2(t) ** 2, a, b, meth)


def I_s4(a, b, meth):
    return Q(lambda t: sn2(t) ** 2, a, b, meth)


def I_c2s2(a, b, meth):
    return Q(lambda t: cs2(t) * sn2(t), a, b, meth)


def nu_c_equation(eta, meth='gauss-legendre'):
    """eq:nu0_transcendental with A, B by quadrature; unknown a0."""
    eta = mp.mpf(eta)

    def f(a0):
        A = I_c2s2(0, a0, meth)
        B = I_s4(0, a0, meth)
        nu = 1 / mp.tan(a0) ** 2
        return (1 - eta) * (A - nu * B) + eta * mp.pi / 16 * (1 - 3 * nu)
    return f


def nu_c_split(eta, meth='tanh-sinh'):
    """Linearised Sigma_xx as the split integral; unknown a0."""
    eta = mp.mpf(eta)

    def f(a0):
        nu = 1 / mp.tan(a0) ** 2
        g = lambda t: (cs2(t) - nu * sn2(t)) * sn2(t)
        return Q(g, 0, a0, meth) + eta * Q(g, a0, mp.pi / 2, meth)
    return f


def a0_lo_nu(eta):
    eta = float(eta)
    x0 = (45 * math.pi * eta / 32) ** 0.2
    return mp.mpf(min(x0 / 2, 0.1))


def solve_nu_c(eta, form='eq', meth=None):
    if form == 'eq':
        f = nu_c_equation(eta, meth or 'gauss-legendre')
    else:
        f = nu_c_split(eta, meth or 'tanh-sinh')
    a0 = root(f, a0_lo_nu(eta), mp.pi / 2 - mp.mpf('0.01'))
    return 1 / mp.tan(a0) ** 2, a0


def moduli(a0, eta, meth='gauss-legendre'):
    """Bilinear-medium moduli C_zzzz, C_zzxx, C_xxxx at crossover a0 (quadrature)."""
    eta = mp.mpf(eta)
    h = mp.pi / 2
    k = 2 / mp.pi
    czzzz = k * (I_c4(0, a0, meth) + eta * I_c4(a0, h, meth))
    czzxx = k * (I_c2s2(0, a0, meth) + eta * I_c2s2(a0, h, meth))
    cxxxx = k * (I_s4(0, a0, meth) + eta * I_s4(a0, h, meth))
    return czzzz, czzxx, cxxxx


def solve_n(eta, form='angle', meth=None):
    eta = mp.mpf(eta)
    h = mp.pi / 2
    if form == 'angle':
        meth = meth or 'gauss-legendre'

        def f(a0):
            crr = I_c4(0, a0, meth) + eta * I_c4(a0, h, meth)
            cpp = I_s4(0, a0, meth) + eta * I_s4(a0, h, meth)
            return mp.tan(a0) ** 4 * crr - cpp
        y = (15 * math.pi * float(eta) / 64) ** 0.2
        a0 = root(f, mp.mpf(min(y / 2, 0.1)), mp.pi / 4 + mp.mpf('0.1'))
        return mp.tan(a0) ** 2
    meth = meth or 'tanh-sinh'

    def g(n):
        a0 = mp.atan(mp.sqrt(n))
        crr = I_c4(0, a0, meth) + eta * I_c4(a0, h, meth)
        cpp = I_s4(0, a0, meth) + eta * I_s4(a0, h, meth)
        return n * n * crr - cpp
    y = (15 * math.pi * float(eta) / 64) ** 0.4
    return root(g, mp.mpf(min(y / 3, 0.01)), mp.mpf('1.2'))


# -------------------------------------------------------- full uniaxial problem
class Uniaxial:
    """Finite-strain uniaxial problem at lz = 1 + e, lx = 1 - e nu, all integrals
    divided by e (so that they are O(1) at any e)."""

    def __init__(self, eta, eps_star, meth):
        self.eta = mp.mpf(eta)
        self.inv_eps = mp.mpf(0) if eps_star is None else 1 / mp.mpf(eps_star)
        self.meth = meth

    def _parts(self, e, nu):
        eta, ie = self.eta, self.inv_eps
        c1 = 2 + e             # e1 (2 + e1) / e
        c2 = nu * (2 - e * nu)  # -e2 (2 + e2) / e
        cos2a0 = c2 / (c1 + c2)
        a0 = mp.acos(mp.sqrt(cos2a0))

        def kin(t):
            x = mp.cos(2 * t)
            ca2, sa2 = (1 + x) / 2, (1 - x) / 2
            qe = c1 * ca2 - c2 * sa2          # (|m|^2 - 1)/e
            m = mp.sqrt(1 + e * qe)
            efe = qe / (m + 1)                # fiber strain / e
            return ca2, sa2, m, efe

        def taut(t, w):
            ca2, sa2, m, efe = kin(t)
            d = 1 - e * efe * ie
            return (ca2 if w else sa2) * efe / (d * d) / m

        def buck(t, w):
            ca2, sa2, m, efe = kin(t)
            return (ca2 if w else sa2) * eta * efe / m
        return a0, taut, buck

    def I22e(self, e, nu):
        a0, taut, buck = self._parts(e, nu)
        return (Q(lambda t: taut(t, 0), 0, a0, self.meth)
                + Q(lambda t: buck(t, 0), a0, mp.pi / 2, self.meth))

    def I11e(self, e, nu):
        a0, taut, buck = self._parts(e, nu)
        return (Q(lambda t: taut(t, 1), 0, a0, self.meth)
                + Q(lambda t: buck(t, 1), a0, mp.pi / 2, self.meth))

    def solve(self, e, guess, dguess):
        e = mp.mpf(e)
        f = lambda nu: self.I22e(e, nu)
        nu = secant(f, mp.mpf(guess), mp.mpf(guess) + mp.mpf(dguess))
        check_sign_change(f, nu)
        lx = 1 - e * nu
        lz = 1 + e
        ezz = 2 / mp.pi * (lz / lx) * self.I11e(e, nu)
        rho = 1 / (lz * lx)
        return dict(nu=nu, lx=lx, rho=rho, ezz=ezz)


def lagrange_at_zero(xs, ys):
    tot = mp.mpf(0)
    for i, (xi, yi) in enumerate(zip(xs, ys)):
        w = mp.mpf(1)
        for j, xj in enumerate(xs):
            if j != i:
                w *= (0 - xj) / (xi - xj)
        tot += w * yi
    return tot


def full_limit(eta, eps_star, nu_guess, es=('1e-12', '1e-13', '1e-14', '1e-15')):
    U = Uniaxial(eta, eps_star, 'gauss-legendre')
    xs, nus, ezs = [], [], []
    for ev in es:
        r = U.solve(mp.mpf(ev), nu_guess, mp.mpf('1e-9'))
        xs.append(mp.mpf(ev))
        nus.append(r['nu'])
        ezs.append(r['ezz'])
    return lagrange_at_zero(xs, nus), lagrange_at_zero(xs, ezs)


# ------------------------------------------------------------------ part 1 + 2
ETA_GRID = ['1', '0.9', '0.5', '0.3', '0.2', '0.15', '0.1', '0.05', '0.02', '0.01',
            '1e-3', '1e-4', '1e-6']


def small_strain_entry(eta_str, with_full=True):
    eta = mp.mpf(eta_str)
    with mp.workdps(DPS1):
        eta = mp.mpf(eta_str)
        nu, a0 = solve_nu_c(eta, 'eq')
        czzzz, czzxx, cxxxx = moduli(a0, eta)
        e0 = czzzz - nu * czzxx
        n = solve_n(eta, 'angle')
    chk = {}
    with mp.workdps(DPSV):
        eta = mp.mpf(eta_str)
        nuv, a0v = solve_nu_c(eta, 'split')
        cz, cx, cxx = moduli(a0v, eta, 'tanh-sinh')
        e0v = cz - nuv * cx
        nv = solve_n(eta, 'n')
        chk['nu_c eq(GL,dps%d) vs split(TS,dps%d)' % (DPS1, DPSV)] = digits(nu, nuv)
        chk['e0 moduli dps%d vs dps%d' % (DPS1, DPSV)] = digits(e0, e0v)
        chk['nu_c vs C_xxzz/C_xxxx'] = digits(nu, czzxx / cxxxx)
        chk['n angle(GL) vs n(TS)'] = digits(n, nv)
    with mp.workdps(DPS1):
        if with_full:
            for es in (mp.mpf('0.3'), None):
                nuf, ezf = full_limit(eta_str, es, nu)
                tag = 'eps*=%s' % ('inf' if es is None else '0.3')
                chk['nu_c full limit ' + tag] = digits(nu, nuf)
                chk['e0 full limit ' + tag] = digits(e0, ezf)
        a0c = mp.atan(1 / mp.sqrt(nu))
        a0f = mp.atan(mp.sqrt(n))
        res = dict(nu_c=nu, alpha0_c=a0c, fb_small=1 - 2 * a0c / mp.pi,
                   rho_slope=nu - 1, e0_zz=e0, n=n, alpha0_far=a0f,
                   fb_far=1 - 2 * a0f / mp.pi)
    return res, chk


def part12():
    out = []
    allchk = {}
    for es in ETA_GRID:
        r, chk = small_strain_entry(es)
        dmin = min(chk.values())
        log('eta=%-6s nu_c=%s n=%s e0=%s  min digits %.1f' %
            (es, mp.nstr(r['nu_c'], 20), mp.nstr(r['n'], 20), mp.nstr(r['e0_zz'], 20), dmin))
        for k, v in chk.items():
            assert v >= MIN_DIGITS, (es, k, v)
        allchk[es] = chk
        entry = {'eta': float(es)}
        for k in ('nu_c', 'alpha0_c', 'fb_small', 'rho_slope', 'e0_zz', 'n',
                  'alpha0_far', 'fb_far'):
            entry[k] = s(r[k])
        entry['digits'] = round(dmin, 1)
        entry['_mp'] = r
        out.append(entry)
    # public checkpoints
    with mp.workdps(DPS1):
        e1 = out[0]['_mp']
        assert ETA_GRID[0] == '1'
        assert digits(e1['nu_c'], mp.mpf(1) / 3) >= 50, e1['nu_c']
        assert digits(e1['e0_zz'], mp.mpf(1) / 3) >= 50, e1['e0_zz']
        assert digits(e1['n'], 1) >= 50, e1['n']
        e05 = out[ETA_GRID.index('0.05')]['_mp']
        assert mp.nstr(e05['n'], 13) == '0.2825975479665', mp.nstr(e05['n'], 20)
        assert mp.nstr(e05['nu_c'], 13) == '1.519528867683', mp.nstr(e05['nu_c'], 20)
    log('public checkpoints nu_c(1)=E0(1)=1/3, n(1)=1, n(0.05), nu_c(0.05): OK')
    return out, allchk


def eta_nu1():
    """eta with nu_c(eta) = 1."""
    with mp.workdps(DPS1):
        g = lambda eta: solve_nu_c(eta, 'eq')[0] - 1
        e_sec = secant(g, mp.mpf('0.12'), mp.mpf('0.1202'))
        # linear-in-eta form at a0 = pi/4, A and B by tanh-sinh quadrature
        q = mp.pi / 4
        A = I_c2s2(0, q, 'tanh-sinh')
        B = I_s4(0, q, 'tanh-sinh')
        e_lin = (A - B) / (A - B + mp.pi / 8)
        e_cf = (4 - mp.pi) / (4 + mp.pi)
        d1, d2 = digits(e_sec, e_lin), digits(e_sec, e_cf)
        assert d1 >= 45 and d2 >= 45, (d1, d2)
        assert abs(e_sec - mp.mpf('0.1202')) < mp.mpf('5e-5')
        log('eta(nu_c=1) = %s  (agreement %.1f, %.1f digits; = (4-pi)/(4+pi))'
            % (mp.nstr(e_sec, 35), d1, d2))
        return e_sec, min(d1, d2)


# ------------------------------------------------------------------------ part 3
def part3():
    small, near1 = [], []
    mind = 99.0
    for k in range(2, 11):
        es = '1e-%d' % k
        with mp.workdps(DPS1):
            nu, a0 = solve_nu_c(mp.mpf(es), 'eq')
            n = solve_n(mp.mpf(es), 'angle')
        with mp.workdps(DPSV):
            nuv, _ = solve_nu_c(mp.mpf(es), 'split')
            nv = solve_n(mp.mpf(es), 'n')
            d = min(digits(nu, nuv), digits(n, nv))
        assert d >= MIN_DIGITS, (es, d)
        mind = min(mind, d)
        small.append({'eta': float(es), 'nu_c': s(nu), 'n': s(n), 'digits': round(d, 1),
                      '_mp': (mp.mpf(es), nu, n)})
    for k in range(1, 7):
        with mp.workdps(DPS1):
            eta = 1 - mp.mpf(10) ** (-k)
            nu, a0 = solve_nu_c(eta, 'eq')
            cz, cx, cxx = moduli(a0, eta)
            e0 = cz - nu * cx
            n = solve_n(eta, 'angle')
        with mp.workdps(DPSV):
            eta = 1 - mp.mpf(10) ** (-k)
            nuv, a0v = solve_nu_c(eta, 'split')
            czv, cxv, _ = moduli(a0v, eta, 'tanh-sinh')
            nv = solve_n(eta, 'n')
            d = min(digits(nu, nuv), digits(n, nv), digits(e0, czv - nuv * cxv))
        assert d >= MIN_DIGITS, (k, d)
        mind = min(mind, d)
        near1.append({'one_minus_eta': float('1e-%d' % k), 'nu_c': s(nu), 'n': s(n),
                      'e0_zz': s(e0), 'digits': round(d, 1),
                      '_mp': (mp.mpf(10) ** (-k), nu, n, e0)})
    log('part 3 done, min digits %.1f' % mind)
    return small, near1


def fits(small, near1):
    """Asymptotic-law diagnostics (printed and stored)."""
    res = {}
    with mp.workdps(DPS1):
        rows = []
        for ent in small:
            eta, nu, n = ent['_mp']
            X2 = (45 * mp.pi * eta / 32) ** (mp.mpf(2) / 5)   # nu_c ~ 1/X2
            Y2s = (3 * mp.pi * eta / 16) ** (mp.mpf(2) / 5)   # law quoted in an earlier statement of the model
            Y2 = (15 * mp.pi * eta / 64) ** (mp.mpf(2) / 5)   # law derived here
            rows.append((eta, nu * X2 - 1, n / Y2s - 1, n / Y2 - 1, X2, Y2))
        slopes = []
        for r0, r1 in zip(rows, rows[1:]):
            sl = lambda i: (mp.log(abs(r1[i])) - mp.log(abs(r0[i]))) / (mp.log(r1[0]) - mp.log(r0[0]))
            slopes.append((float(r1[0]), float(sl(1)), float(sl(2)), float(sl(3))))
        log('eta->0:  eta, nu_c*X^2-1, n/(3pi eta/16)^.4-1, n/(15pi eta/64)^.4-1,'
            ' (nu_c*X^2-1)/X^2, (n/Y^2-1)/Y^2')
        for r in rows:
            log('   %-7.0e %s %s %s %s %s' % (float(r[0]), mp.nstr(r[1], 12), mp.nstr(r[2], 12),
                                             mp.nstr(r[3], 12), mp.nstr(r[1] / r[4], 12),
                                             mp.nstr(r[3] / r[5], 12)))
        log('   local log-log slopes (eta, nu-corr, n-corr[(3 pi eta/16)^(2/5) law], n-corr[derived law]):')
        for sl in slopes:
            log('   %-7.0e %.6f %.6f %.6f' % sl)
        c_nu = (rows[-1][1] / rows[-1][4])
        c_n = (rows[-1][3] / rows[-1][5])
        assert abs(c_nu + mp.mpf(8) / 21) < mp.mpf('1e-3') and abs(c_n - mp.mpf(2) / 7) < mp.mpf('1e-3')
        log('   second-order coefficient estimates ((r/X^2 - c)/X^2 with c = -8/21, 2/7):')
        for r in rows[-4:]:
            log('   %-7.0e nu: %s   n: %s' % (float(r[0]),
                mp.nstr((r[1] / r[4] + mp.mpf(8) / 21) / r[4], 10),
                mp.nstr((r[3] / r[5] - mp.mpf(2) / 7) / r[5], 10)))
        res['nu_c'] = {
            'law': 'nu_c = X^-2 (1 + c X^2 + ...), X^5 = 45 pi eta/32',
            'correction_exponent_in_eta': slopes[-1][1],
            'c_at_eta_1e-10': s(c_nu, 12), 'c_derived': '-8/21',
            'coefficient_of_eta^(2/5)': s(c_nu * (45 * mp.pi / 32) ** (mp.mpf(2) / 5), 12)}
        res['n'] = {
            'law': 'n = Y^2 (1 + c Y^2 + ...), Y^5 = 15 pi eta/64',
            'ratio_to_(3 pi eta/16)^(2/5)_at_eta_1e-10': s(rows[-1][2] + 1, 12),
            '(5/4)^(2/5)': s((mp.mpf(5) / 4) ** (mp.mpf(2) / 5), 12),
            'correction_exponent_in_eta': slopes[-1][3],
            'c_at_eta_1e-10': s(c_n, 12), 'c_derived': '2/7',
            'coefficient_of_eta^(2/5)': s(c_n * (15 * mp.pi / 64) ** (mp.mpf(2) / 5), 12)}
        # eta -> 1
        # difference quotients at 1 - eta = 1e-4, 1e-5, 1e-6, extrapolated (quadratic) to 0
        pts = [ent['_mp'] for ent in near1[-3:]]
        ds = [p[0] for p in pts]
        third = mp.mpf(1) / 3
        snu = lagrange_at_zero(ds, [(p[1] - third) / p[0] for p in pts])
        sn = lagrange_at_zero(ds, [(p[2] - 1) / p[0] for p in pts])
        se = lagrange_at_zero(ds, [(p[3] - third) / p[0] for p in pts])
        cf = {'nu_c': 1 / (mp.sqrt(3) * mp.pi), 'n': -4 / (3 * mp.pi),
              'e0_zz': mp.sqrt(3) / (6 * mp.pi) - mp.mpf(1) / 9}
        res['eta_near_1_slopes'] = {}
        for key, val in (('nu_c', snu), ('n', sn), ('e0_zz', se)):
            dd = digits(val, cf[key])
            log('eta->1: d%s/d(1-eta) = %s   hand-derived %s  (%.1f digits)'
                % (key, mp.nstr(val, 20), mp.nstr(cf[key], 20), dd))
            assert dd > 15, (key, dd)
            res['eta_near_1_slopes'][key] = s(val, 20)
        res['eta_near_1_slopes']['derived'] = {
            'nu_c': '1/(sqrt(3) pi)', 'n': '-4/(3 pi)', 'e0_zz': 'sqrt(3)/(6 pi) - 1/9'}
    return res


# ------------------------------------------------------------------------ part 4
SERIES = [('0.05', '0.3'), ('0.5', '1.0'), ('1.0', None), ('0.2', None), ('1.0', '0.3')]
NORD = 7
SERIES_FLOOR = mp.mpf('1e-20')   # digits of an exactly vanishing coefficient: below 1e-20


def fit_coeffs(ts, ys, h, nord):
    """Exact polynomial interpolation through (t_j h, y_j); returns coefficients 0..nord-1."""
    M = len(ts)
    with mp.workdps(2 * mp.mp.dps):
        V = mp.matrix(M, M)
        for i, t in enumerate(ts):
            for k in range(M):
                V[i, k] = mp.mpf(t) ** k
        d = mp.lu_solve(V, mp.matrix([mp.mpf(y) for y in ys]))
        h = mp.mpf(h)
        return [d[k] / h ** k for k in range(nord)]


def series_run(eta, eps_star, dps, h, nodes, meth, nu0):
    with mp.workdps(dps):
        U = Uniaxial(mp.mpf(eta), None if eps_star is None else mp.mpf(eps_star), meth)
        h = mp.mpf(h)
        sols = {}
        order = sorted(nodes, key=lambda j: abs(j))
        done_t, done_nu = [0], [mp.mpf(nu0)]
        for j in order:
            # guess by polynomial extrapolation through previous points
            g = mp.mpf(0)
            pts = list(zip(done_t, done_nu))[-8:]
            for i, (ti, yi) in enumerate(pts):
                w = mp.mpf(1)
                for k2, (tk, _) in enumerate(pts):
                    if k2 != i:
                        w *= mp.mpf(j - tk) / (ti - tk)
                g += w * yi
            dg = mp.mpf(10) ** (-min(40, 6 + 6 * len(pts)))
            sols[j] = U.solve(j * h, g, dg)
            done_t.append(j)
            done_nu.append(sols[j]['nu'])
        ts = sorted(nodes)
        out = {}
        for key in ('nu', 'lx', 'rho', 'ezz'):
            out[key] = fit_coeffs(ts, [sols[t][key] for t in ts], h, NORD)
        return out


def compose(nu_c):
    """lambda_x and rho coefficients implied by the nu coefficients."""
    lx = [mp.mpf(1)] + [-c for c in nu_c[:NORD - 1]]
    # 1/((1+e) lx): series of 1/lx then multiply by 1/(1+e)
    inv = [mp.mpf(0)] * NORD
    inv[0] = 1 / lx[0]
    for k in range(1, NORD):
        inv[k] = -sum(lx[i] * inv[k - i] for i in range(1, k + 1)) / lx[0]
    rho = [sum(inv[i] * (-1) ** (k - i) for i in range(k + 1)) for k in range(NORD)]
    return lx, rho


def identify_rational(x, maxden=10 ** 8):
    fr = Fraction(mp.nstr(x, 60)).limit_denominator(maxden)
    return fr, digits(x, mp.mpf(fr.numerator) / fr.denominator, SERIES_FLOOR)


def part4(nu_c_of, e0_of):
    res = []
    notes = {}
    for eta, es in SERIES:
        tag = '(eta=%s, eps*=%s)' % (eta, es or 'inf')
        nu0 = nu_c_of(eta)
        A = series_run(eta, es, 100, '1e-6', list(range(1, 17)), 'gauss-legendre', nu0)
        B = series_run(eta, es, 90, '4e-7', list(range(1, 15)), 'tanh-sinh', nu0)
        C = series_run(eta, es, 100, '2e-6', [j for j in range(-7, 8) if j], 'gauss-legendre', nu0)
        with mp.workdps(100):
            F = SERIES_FLOOR
            dig = {key: [digits(a, b, F) for a, b in zip(A[key], B[key])] for key in A}
            digC = {key: [digits(a, c, F) for a, c in zip(A[key], C[key])] for key in A}
            lxc, rhoc = compose(A['nu'])
            dlx = [digits(a, b, F) for a, b in zip(A['lx'], lxc)]
            drho = [digits(a, b, F) for a, b in zip(A['rho'], rhoc)]
            d0nu = digits(A['nu'][0], nu_c_of(eta))
            d0e = digits(A['ezz'][0], e0_of(eta))
        log(tag)
        for key in A:
            log('   %-4s %s' % (key, ' '.join(mp.nstr(c, 16) for c in A[key])))
            log('        digits A/B ' + ' '.join('%.1f' % v for v in dig[key])
                + ' | A/C ' + ' '.join('%.1f' % v for v in digC[key]))
        log('   composed-vs-fitted lx ' + ' '.join('%.1f' % v for v in dlx)
            + ' rho ' + ' '.join('%.1f' % v for v in drho))
        log('   order 0: nu vs nu_c %.1f digits, ezz vs e0_zz %.1f digits' % (d0nu, d0e))
        for key in A:
            for k in range(NORD):
                assert min(dig[key][k], digC[key][k]) >= MIN_DIGITS, (tag, key, k, dig[key][k], digC[key][k])
        assert min(dlx) >= MIN_DIGITS and min(drho) >= MIN_DIGITS
        assert d0nu >= 40 and d0e >= 40, (d0nu, d0e)
        ent = {'eta': float(eta), 'eps_star': None if es is None else float(es),
               'nu': [sc(c) for c in A['nu']], 'lambda_x': [sc(c) for c in A['lx']],
               'rho': [sc(c) for c in A['rho']], 'e_zz': [sc(c) for c in A['ezz']],
               'digits': [round(min(a, b), 1) for a, b in zip(dig['nu'], digC['nu'])],
               'digits_e_zz': [round(min(a, b), 1) for a, b in zip(dig['ezz'], digC['ezz'])],
               'digits_lambda_x': [round(min(a, b), 1) for a, b in zip(dig['lx'], digC['lx'])],
               'digits_rho': [round(min(a, b), 1) for a, b in zip(dig['rho'], digC['rho'])]}
        if eta == '1.0' and es is None:
            with mp.workdps(100):
                rat = {}
                for key in ('nu', 'lx', 'rho', 'ezz'):
                    rr = [identify_rational(c) for c in A[key]]
                    rat[key] = [str(fr) for fr, d in rr]
                    log('   rational %s: %s  (match digits %s)' % (
                        key, ', '.join(str(fr) for fr, d in rr),
                        ', '.join('%.0f' % d for fr, d in rr)))
                    assert all(d >= MIN_DIGITS for fr, d in rr), (key, rr)
                ent['exact_rational'] = rat
        res.append(ent)
        res[-1]['_mp'] = A
    return res


def tiny_eta_coeffs():
    """Second and third correction terms of the eta -> 0 laws, from nu_c and n at
    eta = 1e-20 ... 1e-40 (dps 80), extrapolated polynomially in X (resp. Y) to 0:
        nu_c X^2 = 1 - (8/21) X^2 + c2 X^4 + c3 X^5 + ...,  X^5 = 45 pi eta/32
        n / Y^2  = 1 + (2/7) Y^2 + d2 Y^4 + d3 Y^5 + ...,   Y^5 = 15 pi eta/64"""
    with mp.workdps(80):
        Xs, r1, Ys, r2 = [], [], [], []
        for k in (20, 24, 28, 32, 36, 40):
            eta = mp.mpf(10) ** (-k)
            nu, _ = solve_nu_c(eta, 'eq')
            n = solve_n(eta, 'angle')
            X = (45 * mp.pi * eta / 32) ** (mp.mpf(1) / 5)
            Y = (15 * mp.pi * eta / 64) ** (mp.mpf(1) / 5)
            Xs.append(X)
            r1.append((nu * X ** 2 - 1 + mp.mpf(8) / 21 * X ** 2) / X ** 4)
            Ys.append(Y)
            r2.append((n / Y ** 2 - 1 - mp.mpf(2) / 7 * Y ** 2) / Y ** 4)
        c2, d2 = lagrange_at_zero(Xs, r1), lagrange_at_zero(Ys, r2)
        c2b, d2b = lagrange_at_zero(Xs[1:], r1[1:]), lagrange_at_zero(Ys[1:], r2[1:])
        assert digits(c2, c2b) > 15 and digits(d2, d2b) > 15
        c3 = lagrange_at_zero(Xs[:-1], [(r - c2) / X for r, X in zip(r1, Xs)][:-1])
        d3 = lagrange_at_zero(Ys[:-1], [(r - d2) / Y for r, Y in zip(r2, Ys)][:-1])
        # c3 X^5 = c3 (45 pi/32) eta, d3 Y^5 = d3 (15 pi/64) eta
        e_nu, e_n = c3 * 45 * mp.pi / 32, d3 * 15 * mp.pi / 64
        dc, dd = digits(c2, mp.mpf(4) / 21), digits(d2, -mp.mpf(65) / 147)
        log('eta->0 next terms: c2 = %s (4/21: %.1f digits), d2 = %s (-65/147: %.1f digits);'
            ' eta-terms: nu_c X^2 ~ %s eta, n/Y^2 ~ %s eta (~ -+2/5)'
            % (mp.nstr(c2, 20), dc, mp.nstr(d2, 20), dd, mp.nstr(e_nu, 6), mp.nstr(e_n, 6)))
        assert dc > 15 and dd > 15
        assert abs(e_nu + mp.mpf(2) / 5) < mp.mpf('1e-3') and abs(e_n - mp.mpf(2) / 5) < mp.mpf('1e-3')
        return {'nu_c_X2_c2': s(c2, 20), 'nu_c_X2_c2_exact': '4/21',
                'nu_c_X2_eta_coefficient_estimate': s(e_nu, 6),
                'n_over_Y2_d2': s(d2, 20), 'n_over_Y2_d2_exact': '-65/147',
                'n_over_Y2_eta_coefficient_estimate': s(e_n, 6),
                'summary': 'nu_c = X^-2 [1 - (8/21) X^2 + (4/21) X^4 - (2/5) eta + ...], '
                           'n = Y^2 [1 + (2/7) Y^2 - (65/147) Y^4 + (2/5) eta + ...], '
                           'X^5 = 45 pi eta/32, Y^5 = 15 pi eta/64 '
                           '(the law (3 pi eta/16)^(2/5) for n is off by the factor '
                           '(5/4)^(2/5))'}


def probe_order1(nu_c_of):
    """Order-1 coefficients for several eps* at fixed eta (run A settings, M = 12):
    nu_1 vanishes for eps* = inf and nu_1 * eps* does not depend on eps*."""
    out = []
    for eta in ('0.05', '0.5', '1.0'):
        row = {'eta': float(eta)}
        vals = {}
        for es in (None, '0.3', '1.0', '3.0'):
            r = series_run(eta, es, 80, '1e-6', list(range(1, 13)), 'gauss-legendre',
                           nu_c_of(eta))
            vals[es] = (r['nu'][1], r['ezz'][1])
        with mp.workdps(80):
            nu1inf, ez1inf = vals[None]
            assert abs(nu1inf) < ZERO_TOL, nu1inf
            ks = [vals[es][0] * mp.mpf(es) for es in ('0.3', '1.0', '3.0')]
            kz = [(vals[es][1] - ez1inf) * mp.mpf(es) for es in ('0.3', '1.0', '3.0')]
            dk = min(digits(ks[0], k) for k in ks[1:])
            dz = min(digits(kz[0], k) for k in kz[1:])
            assert dk >= MIN_DIGITS and dz >= MIN_DIGITS, (dk, dz)
            row.update({'nu_1_eps_inf': '0', 'nu_1_eps_inf_abs_bound': mp.nstr(abs(nu1inf) + mp.mpf('1e-80'), 3),
                        'nu_1_times_eps_star': s(ks[0]), 'e_zz_1_eps_inf': s(ez1inf),
                        'e_zz_1_minus_inf_times_eps_star': s(kz[0]),
                        'digits': round(min(dk, dz), 1)})
        log('order-1 probe eta=%s: nu_1(inf) = %s, nu_1*eps* = %s, e_zz_1 = %s + %s/eps* (%.1f digits)'
            % (eta, mp.nstr(nu1inf, 3), mp.nstr(ks[0], 20), mp.nstr(ez1inf, 20),
               mp.nstr(kz[0], 20), min(dk, dz)))
        out.append(row)
    return out


def main():
    log('part 1+2: small-strain limits and far-field exponent')
    ss, chks = part12()
    e1, d1 = eta_nu1()
    log('part 3: eta -> 0, eta -> 1')
    small, near1 = part3()
    fit = fits(small, near1)
    fit['higher_order'] = tiny_eta_coeffs()
    nu_c_of = {}
    e0_of = {}
    for ent in ss:
        nu_c_of[ent['eta']] = ent['_mp']['nu_c']
        e0_of[ent['eta']] = ent['_mp']['e0_zz']
    log('part 4: small-stretch Taylor coefficients')
    ser = part4(lambda eta: nu_c_of[float(eta)], lambda eta: e0_of[float(eta)])
    probe = probe_order1(lambda eta: nu_c_of[float(eta)])
    for lst in (ss, small, near1, ser):
        for ent in lst:
            ent.pop('_mp', None)
    data = {
        'source': 'tools/ref_limits.py (Python %s, mpmath %s): quadrature of the defining '
                  'integrals split at the crossover, root finding with sign-change check, '
                  'validated by a second formulation/quadrature/precision and by the '
                  'Richardson limit of the full finite-strain uniaxial problem; series by '
                  'exact interpolation of full-problem solutions at e = j h (see the '
                  'script docstring). eta inputs are exact decimals; 30 significant digits.'
                  % (sys.version.split()[0], mp.__version__),
        'dps': DPS1,
        'dps_validation': DPSV,
        'dps_series': 100,
        'small_strain': ss,
        'eta_nu_c_equals_1': s(e1),
        'eta_nu_c_equals_1_closed_form': '(4 - pi)/(4 + pi)',
        'eta_small': small,
        'eta_near_1': near1,
        'eta_small_fits': fit,
        'series': ser,
        'series_order1_probe': probe,
        'checks_small_strain': chks,
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, 'w') as fh:
        json.dump(data, fh, indent=1)
        fh.write('\n')
    log('wrote', os.path.normpath(OUT))


if __name__ == '__main__':
    main()
