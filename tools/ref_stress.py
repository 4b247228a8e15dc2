#!/usr/bin/env python3
"""High-precision reference values for the affine fiber-network stress (docs/MODEL.md §1-§4).

Independent of the Rust code: Python 3 + mpmath only.  Run from the repository root:

    nice -n 10 python3 tools/ref_stress.py

It writes tests/data/stress_reference.json and tests/data/uniaxial_reference.json.
The output is deterministic (no randomness, no timing in the files).

Model
-----
Fiber law (strain e): buckled e < 0: T = eta*e;  taut 0 <= e < eps*: T = e/(1-e/eps*)^2
(eps* = inf: T = e).  F = diag(l1, l2), l1 >= l2, m(a) = (l1 cos a, l2 sin a), e(a) = |m| - 1,
crossover cos^2 a0 = (1-l2^2)/(l1^2-l2^2) (a0 = pi/2 if l2 >= 1, a0 = 0 if l1 <= 1).
Reduced integrals over the reference angle a in [0, pi/2], p = 1 ("virial") or p = 2 ("unit"):
    I11 = int T(e) cos^2 a / |m|^p da,    I22 = int T(e) sin^2 a / |m|^p da,
    Sigma11 = (2/pi)(l1/l2) I11,          Sigma22 = (2/pi)(l2/l1) I22.
Uniaxial: l1 = lz given, lx = l2 solves I22(lz, lx) = 0 (equivalent to Sigma22 = 0), lx in (0,1).

Inputs
------
Every input is an IEEE double treated as exact (converted with mpf(float)): e1 = l1 - 1 and
either e2 = l2 - 1 or ln_l2 = ln(l2).  For the uniaxial cases with finite eps* the input is the
reduced stretch X and e1 is the double eps_star*X computed in Python float arithmetic (written to
the output as e1).  Inputs are written with repr() (round-trip exact).

Method
------
* Accurate strain: with A_i = e_i (2 + e_i) = l_i^2 - 1 (A2 = expm1(2 ln l2) when ln_l2 is the
  input), |m|^2 - 1 = A1 cos^2 a + A2 sin^2 a, e = (|m|^2 - 1)/(|m| + 1); |m|^2 itself is formed
  as the sum of the positive terms l1^2 cos^2 + l2^2 sin^2 (so l2 = exp(-1000) is not lost).
  On the taut side the lock distance d = eps* - e is formed without cancellation as
  d = (eps* - e1) + (l1^2 - l2^2) sin^2 a / (l1 + |m|), and T = e eps*^2 / d^2.
* The integral is split at the kink a0 (computed as atan2(sqrt(A1), sqrt(-A2)); its complement
  b0 = pi/2 - a0 directly as atan2(sqrt(-A2), sqrt(A1))).
  Taut side: variable a in [0, a0].  Complex singularity nearest to the interval: the lock pole at
  a = i*y, sinh^2 y = (eps* - e1)(1 + eps* + l1)/(l1^2 - l2^2) (y ~ sqrt(2 delta / l1)); when
  y < a0 the interval is cut geometrically a0, a0/r, a0/r^2, ... down to ~ y*1e-3, then 0.
  Buckled side: variable b = pi/2 - a in [0, b0] (cos^2 a = sin^2 b, sin^2 a = cos^2 b, both
  computed from b without cancellation).  Nearest singularity: the branch point |m| = 0 at
  b = i*atanh(l2/l1) (~ l2/l1); when it is below b0 the interval is cut geometrically b0, b0/r, ...
  down to ~ atanh(l2/l1)*1e-3, then 0.
* Each subinterval is integrated with Gauss-Legendre rules of 3*2^(m-1) nodes (mpmath's node
  generator), m increased until the extrapolated error estimate (mpmath's digit-doubling
  heuristic) of EVERY component is below 10^-(dps-2) relative to the interval's L1 norm of that
  component; all components (I11, I22, derivatives, energy) are integrated on the same nodes.
* Primary run: mp.dps = 40, ratio r = 10, Gauss-Legendre.  Validation run (every case): mp.dps = 60,
  ratio r = 4 (different cut points), Gauss-Legendre.  A third, tanh-sinh (dps 40, r = 10) run is
  made for the virial stress cases with ln(l2) > -100 (cross-check of the quadrature rule).
  digits_agreement = min over the reported quantities of -log10(|primary - validation|/|validation|)
  (capped at 40); the script asserts >= 30.  Reported strings are the primary values rounded to 25
  significant digits.
* Energy self-check (virial): W = (2/pi) int U(e(a)) da, U = eta e^2/2 (e<0),
  eps*^2 (u/(1-u) + ln(1-u)), u = e/eps* (e >= 0; e^2/2 for eps* = inf); at dps 70,
  Sigma11 = (dW/dl1)/l2 and Sigma22 = (dW/dl2)/l1 with dW/dl from a 4th-order central difference,
  step 1e-16 (in ln l2 for the ln_l2 inputs); asserted to 30 digits for a set of cases (all laws, all-taut, all-buckled, near lock,
  strong anisotropy).
* Uniaxial: solve I22(lz, exp(x)) = 0 for x = ln(lx) by safeguarded Newton (bracket kept, bisection
  fallback); dI22/dx is integrated alongside I22 (differentiation under the integral sign: the
  integrand is continuous at a0 since T(0) = 0, so the moving kink adds no boundary term).
  Stage 1 at dps 20 (until |dx| < 1e-14|x|), stage 2 at dps 40 (until the Newton step |dx| <
  1e-22|x|, the step is then taken: quadratic convergence leaves an error ~ dx^2), then a sign
  change of I22 is asserted at x(1 -+ 1e-30).  Validation: Newton again at dps 60 (ratio 4) from
  the dps-40 root (until |dx| < 1e-32|x|).
  Tangent modulus e_tangent = dSigma_zz/dlz along the equilibrium path by implicit differentiation
  with ANALYTIC partial derivatives integrated by the same quadrature (not finite differences):
      dSzz/dlz = dSzz/dl1 + dSzz/dx * dx/dlz,  dx/dlz = -(dI22/dl1)/(dI22/dx),
  Szz = (2/pi) l1 e^-x I11.  Checked (asserted to 25 digits, error relative to
  max(|partial|, |integral|)) against 4th-order central differences of the integrals at dps 60
  for several points, and for two cases against a central
  difference along the solved path (lx re-solved at lz +- h, +-2h, dps 60).
  Also asserted: (0.05, 0.3) at X = 0.999 gives lx = 1.122320911e-19 (10 digits, public value);
  material-linear small-stretch nu -> 1/3 and E -> 1/3.
* Output: "lx", "k", "sigma11", ... are null when the value is not a normal double
  (|v| > DBL_MAX or < DBL_MIN); the ln_ fields are always given.  ln_sigma11 = ln|Sigma11| and
  ln_abs_sigma22 = ln|Sigma22| with the signs in sign_sigma11 / sign_sigma22 (sign_sigma11 is an
  extra key: Sigma11 < 0 in the all-buckled case).  eps_star = null means eps* = inf.

Cases: as listed in the brief (see build_stress_cases / build_uniaxial_cases); the "unit" kernel
only where l2/l1 >= 1e-6.  No case was dropped: 188 stress records, 76 uniaxial records.
Runtime: about 8.5 min of CPU on one core (pure-Python mpmath backend); the most expensive case is
uniaxial (eta, eps*) = (0.05, 1.0) at X = 0.99999, where ln lx = -4933 and the buckled-side layer
needs ~2100 geometric decades (about 6 min of the total).
"""

import json
import math
import os
import sys
import time

import mpmath
from mpmath import mp, mpf

from mpmath.calculus.quadrature import GaussLegendre, TanhSinh

PRIMARY_DPS = 40
VALID_DPS = 60
ENERGY_DPS = 70
OUT_DIGITS = 25
MIN_AGREE = 30

_GL = GaussLegendre(mp)
_TS = TanhSinh(mp)
_std_cache = {}

DBL_MAX = mpf(sys.float_info.max)
DBL_MIN = mpf(sys.float_info.min)


# ----------------------------------------------------------------------------------------------
# quadrature: vector-valued Gauss-Legendre / tanh-sinh on subintervals
# ----------------------------------------------------------------------------------------------

def std_nodes(rule, degree):
    key = (rule, degree, mp.prec)
    nodes = _std_cache.get(key)
    if nodes is None:
        gen = _GL if rule == 'gl' else _TS
        raw = gen.calc_nodes(degree, mp.prec)
        nodes = [(+x, +w) for (x, w) in raw]  # round to working precision
        _std_cache[key] = nodes
    return nodes


def _est_err(vals, l1norm):
    """mpmath-style extrapolated relative error of the last value in vals."""
    if l1norm == 0:
        return mpf(0)
    d1 = abs(vals[-1] - vals[-2]) / l1norm
    if d1 == 0:
        return mpf(0)
    if len(vals) < 3:
        return d1
    d2 = abs(vals[-1] - vals[-3]) / l1norm
    if d2 == 0:
        return d1
    D1 = mpmath.log10(d1)
    D2 = mpmath.log10(d2)
    if D1 > -2 or D2 > -1:
        return d1
    return mpf(10) ** max(D1 * D1 / D2, 2 * D1)


def integrate_interval(f, a, b, ncomp, rule, tol):
    half = (b - a) / 2
    mid = (a + b) / 2
    hist = [[] for _ in range(ncomp)]
    raw = [mpf(0)] * ncomp
    rawabs = [mpf(0)] * ncomp
    maxdeg = 10 if rule == 'gl' else 9
    for deg in range(1, maxdeg + 1):
        nodes = std_nodes(rule, deg)
        acc = [mpf(0)] * ncomp
        accabs = [mpf(0)] * ncomp
        for (x, w) in nodes:
            v = f(mid + half * x)
            for i in range(ncomp):
                t = w * v[i]
                acc[i] += t
                accabs[i] += abs(t)
        if rule == 'gl':
            S = [half * s for s in acc]
            L = [abs(half) * s for s in accabs]
        else:
            h = mpmath.ldexp(1, -deg)
            raw = [raw[i] + acc[i] for i in range(ncomp)]
            rawabs = [rawabs[i] + accabs[i] for i in range(ncomp)]
            S = [half * h * s for s in raw]
            L = [abs(half) * h * s for s in rawabs]
        ok = deg >= 2
        for i in range(ncomp):
            hist[i].append(S[i])
            if deg >= 2 and _est_err(hist[i], L[i]) > tol:
                ok = False
        if ok:
            return S
    raise RuntimeError("quadrature did not converge on [%s, %s]" % (mpmath.nstr(a, 8), mpmath.nstr(b, 8)))


def integrate(f, pts, ncomp, rule, tol):
    tot = [mpf(0)] * ncomp
    for j in range(len(pts) - 1):
        if pts[j + 1] == pts[j]:
            continue
        S = integrate_interval(f, pts[j], pts[j + 1], ncomp, rule, tol)
        for i in range(ncomp):
            tot[i] += S[i]
    return tot


def geom_points(hi, scale, ratio):
    """[0, ..., hi] cut geometrically from hi down to ~ scale*1e-3 if the singularity
    distance `scale` is below the interval length."""
    if scale is None or scale >= hi:
        return [mpf(0), hi]
    pts = [hi]
    p = hi
    floor = scale * mpf('1e-3')
    while p / ratio > floor:
        p = p / ratio
        pts.append(p)
    pts.append(mpf(0))
    pts.reverse()
    return pts


# ----------------------------------------------------------------------------------------------
# model
# ----------------------------------------------------------------------------------------------

class Law:
    def __init__(self, eta, eps_star):
        self.eta_f = eta
        self.eps_f = eps_star  # float or math.inf

    def mp(self):
        eta = mpf(self.eta_f)
        eps = None if math.isinf(self.eps_f) else mpf(self.eps_f)
        return eta, eps


class Geo:
    """F = diag(l1, l2); e1 mpf, and e2 mpf or x = ln l2 mpf."""

    def __init__(self, e1, e2=None, x=None):
        self.e1 = e1
        self.l1 = 1 + e1
        self.A1 = e1 * (2 + e1)
        if x is not None:
            self.x = x
            self.l2 = mpmath.exp(x)
            self.e2 = mpmath.expm1(x)
            self.A2 = mpmath.expm1(2 * x)
        else:
            self.e2 = e2
            self.l2 = 1 + e2
            self.A2 = e2 * (2 + e2)
            self.x = mpmath.log1p(e2)
        self.L1s = self.l1 * self.l1
        self.L2s = self.l2 * self.l2
        self.DA = self.A1 - self.A2  # l1^2 - l2^2
        assert self.DA >= 0
        if self.A1 <= 0:
            self.a0, self.b0 = mpf(0), mp.pi / 2
        elif self.A2 >= 0:
            self.a0, self.b0 = mp.pi / 2, mpf(0)
        else:
            sA1 = mpmath.sqrt(self.A1)
            sA2 = mpmath.sqrt(-self.A2)
            self.a0 = mpmath.atan2(sA1, sA2)
            self.b0 = mpmath.atan2(sA2, sA1)


def make_integrand(geo, law, p, side, comps):
    """comps: subset/ordering of 'i11','i22','d11_l1','d11_x','d22_l1','d22_x','w'."""
    eta, eps = law.mp()
    l1, L1s, L2s, A1, A2, DA = geo.l1, geo.L1s, geo.L2s, geo.A1, geo.A2, geo.DA
    D = None if eps is None else eps - geo.e1
    taut = side == 'taut'
    eps2 = None if eps is None else eps * eps
    need_d = any(c.startswith('d') for c in comps)
    need_w = 'w' in comps
    half = mpf(1) / 2
    cos_sin = mpmath.cos_sin

    def f(t):
        ct, st = cos_sin(t)
        if taut:
            c = ct * ct
            s = st * st
        else:
            c = st * st
            s = ct * ct
        M2 = L1s * c + L2s * s
        M = mpmath.sqrt(M2)
        e = (A1 * c + A2 * s) / (M + 1)
        if taut:
            if eps is None:
                T = e
                Tp = 1
                U = half * e * e if need_w else None
            else:
                d = D + DA * s / (l1 + M)
                T = e * eps2 / (d * d)
                Tp = (eps + e) * eps2 / (d * d * d)
                if need_w:
                    u = e / eps
                    U = eps2 * (e / d + mpmath.log1p(-u))
        else:
            T = eta * e
            Tp = eta
            U = half * eta * e * e if need_w else None
        invMp = 1 / M if p == 1 else 1 / M2
        base = T * invMp
        if need_d:
            q = (Tp - p * T / M) * invMp
            dM1 = l1 * c / M
            dMx = L2s * s / M
        out = []
        for cname in comps:
            if cname == 'i11':
                out.append(base * c)
            elif cname == 'i22':
                out.append(base * s)
            elif cname == 'd11_l1':
                out.append(c * q * dM1)
            elif cname == 'd11_x':
                out.append(c * q * dMx)
            elif cname == 'd22_l1':
                out.append(s * q * dM1)
            elif cname == 'd22_x':
                out.append(s * q * dMx)
            elif cname == 'w':
                out.append(U)
        return out

    return f


def side_points(geo, law, side, ratio):
    eta, eps = law.mp()
    if side == 'taut':
        hi = geo.a0
        scale = None
        if eps is not None and geo.DA > 0:
            D = eps - geo.e1
            assert D > 0, "l1 >= 1 + eps*: locked"
            scale = mpmath.asinh(mpmath.sqrt(D * (1 + eps + geo.l1) / geo.DA))
    else:
        hi = geo.b0
        r = geo.l2 / geo.l1
        scale = mpmath.atanh(r) if r < 1 else None
    return geom_points(hi, scale, ratio)


def integrals(geo, law, p, comps, ratio=10, rule='gl', tol=None):
    if tol is None:
        tol = mpf(10) ** (-(mp.dps - 2))
    n = len(comps)
    tot = [mpf(0)] * n
    if geo.a0 > 0:
        f = make_integrand(geo, law, p, 'taut', comps)
        S = integrate(f, side_points(geo, law, 'taut', ratio), n, rule, tol)
        tot = [tot[i] + S[i] for i in range(n)]
    if geo.b0 > 0:
        f = make_integrand(geo, law, p, 'buckled', comps)
        S = integrate(f, side_points(geo, law, 'buckled', ratio), n, rule, tol)
        tot = [tot[i] + S[i] for i in range(n)]
    return dict(zip(comps, tot))


# ----------------------------------------------------------------------------------------------
# helpers
# ----------------------------------------------------------------------------------------------

def s25(v):
    return mpmath.nstr(v, OUT_DIGITS, strip_zeros=False, min_fixed=-4, max_fixed=6)


def as_double_str(v):
    """25-digit string if v is a normal double (or zero), else None."""
    if v == 0:
        return s25(v)
    if abs(v) > DBL_MAX or abs(v) < DBL_MIN:
        return None
    return s25(v)


def digits(a, b):
    if a == b:
        return 40.0
    if b == 0:
        return 0.0
    r = abs(a - b) / abs(b)
    return min(40.0, float(-mpmath.log10(r)))


def sgn(v):
    return 1 if v > 0 else (-1 if v < 0 else 0)


# ----------------------------------------------------------------------------------------------
# stress cases
# ----------------------------------------------------------------------------------------------

LAWS = [(0.05, 0.3), (1.0, math.inf), (0.2, 1.0), (0.05, math.inf)]
ORDINARY = [(0.1, -0.05), (0.25, -0.3), (0.01, -0.02), (1e-6, -3e-7), (1e-10, -2e-11),
            (0.29, -0.6), (0.05, 0.02), (-0.1, -0.2)]
EXTREME_E1 = [0.1, 0.29, 0.2999]
EXTREME_LN = [math.log(1e-3), math.log(1e-6), math.log(1e-12), math.log(1e-20), math.log(1e-30),
              -100.0, -1000.0]


def build_stress_cases():
    cases = []
    for (eta, eps) in LAWS:
        defs = []
        for (e1, e2) in ORDINARY:
            if e1 >= eps:
                continue
            defs.append((e1, e2, None))
        for e1 in EXTREME_E1:
            if e1 >= eps:
                continue
            for ln in EXTREME_LN:
                defs.append((e1, None, ln))
        if eps == 0.3:
            for k in range(2, 9):
                e1 = 0.3 * (1 - 10.0 ** (-k))
                for e2 in (-0.1, -0.5):
                    defs.append((e1, e2, None))
        for (e1, e2, ln) in defs:
            ln_ratio = (math.log1p(e2) if e2 is not None else ln) - math.log1p(e1)
            kernels = ['virial']
            if ln_ratio >= math.log(1e-6):
                kernels.append('unit')
            for kern in kernels:
                cases.append(dict(eta=eta, eps=eps, kernel=kern, e1=e1, e2=e2, ln_l2=ln))
    return cases


def make_geo(c):
    e1 = mpf(c['e1'])
    if c['e2'] is not None:
        return Geo(e1, e2=mpf(c['e2']))
    return Geo(e1, x=mpf(c['ln_l2']))


def stress_eval(c, dps, ratio, rule='gl'):
    with mp.workdps(dps):
        geo = make_geo(c)
        law = Law(c['eta'], c['eps'])
        p = 1 if c['kernel'] == 'virial' else 2
        I = integrals(geo, law, p, ['i11', 'i22'], ratio=ratio, rule=rule)
        i11, i22 = I['i11'], I['i22']
        lnpref = mpmath.log(2 / mp.pi)
        ln_l1 = mpmath.log1p(geo.e1)
        out = dict(i11=i11, i22=i22,
                   sigma11=(2 / mp.pi) * geo.l1 / geo.l2 * i11,
                   sigma22=(2 / mp.pi) * geo.l2 / geo.l1 * i22,
                   ln_sigma11=lnpref + ln_l1 - geo.x + mpmath.log(abs(i11)) if i11 != 0 else None,
                   ln_abs_sigma22=lnpref + geo.x - ln_l1 + mpmath.log(abs(i22)) if i22 != 0 else None)
        return out


def energy_W(law, e1, e2=None, x=None):
    geo = Geo(e1, e2=e2, x=x)
    r = integrals(geo, law, 1, ['w'], ratio=10)
    return 2 / mp.pi * r['w']


def central_diff(fun, x0, h):
    return (8 * (fun(x0 + h) - fun(x0 - h)) - (fun(x0 + 2 * h) - fun(x0 - 2 * h))) / (12 * h)


def energy_check(c):
    """Sigma11 = (dW/dl1)/l2, Sigma22 = (dW/dl2)/l1 at dps 70; returns digits."""
    with mp.workdps(ENERGY_DPS):
        law = Law(c['eta'], c['eps'])
        e1 = mpf(c['e1'])
        h = mpf('1e-16')
        if c['e2'] is not None:
            e2 = mpf(c['e2'])
            dW1 = central_diff(lambda t: energy_W(law, t, e2=e2), e1, h)
            dW2 = central_diff(lambda t: energy_W(law, e1, e2=t), e2, h)
            l2 = 1 + e2
        else:
            xx = mpf(c['ln_l2'])
            l2 = mpmath.exp(xx)
            dW1 = central_diff(lambda t: energy_W(law, t, x=xx), e1, h)
            # d/dl2 = (1/l2) d/dx ; step in x
            dW2 = central_diff(lambda t: energy_W(law, e1, x=t), xx, h) / l2
        l1 = 1 + e1
        S = stress_eval(c, ENERGY_DPS, 4)
        d1 = digits(dW1 / l2, S['sigma11'])
        d2 = digits(dW2 / l1, S['sigma22'])
        return min(d1, d2)


# ----------------------------------------------------------------------------------------------
# uniaxial
# ----------------------------------------------------------------------------------------------

UNI_LAWS = [(0.05, 0.3), (0.2, 0.3), (0.5, 1.0), (1.0, 0.3), (0.05, 1.0)]
UNI_X = [1e-6, 1e-3, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999, 0.9999, 0.99999]
UNI_INF = [(1.0, math.inf), (0.05, math.inf)]
UNI_E1 = [1e-6, 1e-3, 0.01, 0.1, 0.3, 0.5, 1.0, 2.0]


def build_uniaxial_cases():
    cases = []
    for (eta, eps) in UNI_LAWS:
        for X in UNI_X:
            cases.append(dict(eta=eta, eps=eps, reduced=X, e1=eps * X))
    for (eta, eps) in UNI_INF:
        for e1 in UNI_E1:
            cases.append(dict(eta=eta, eps=eps, reduced=None, e1=e1))
    return cases


def I22_and_slope(law, e1, x, ratio):
    geo = Geo(e1, x=x)
    r = integrals(geo, law, 1, ['i22', 'd22_x'], ratio=ratio)
    return r['i22'], r['d22_x']


def I22_only(law, e1, x, ratio):
    return integrals(Geo(e1, x=x), law, 1, ['i22'], ratio=ratio)['i22']


def newton_root(law, e1, x0, rtol, ratio, lo=None, hi=None, maxit=200):
    """Safeguarded Newton on g(x) = I22(lz, e^x), increasing in x; g(0) > 0."""
    if hi is None:
        hi = mpf(0)
    x = x0
    if x >= hi:
        x = hi - abs(e1) * mpf('0.5')
    for it in range(maxit):
        g, gp = I22_and_slope(law, e1, x, ratio)
        assert gp > 0
        if g > 0:
            hi = min(hi, x)
        elif g < 0:
            lo = x if lo is None else max(lo, x)
        else:
            return x
        xn = x - g / gp
        if abs(xn - x) <= rtol * abs(x):
            # converged; checked before the bracket test because a step below the working
            # resolution rounds xn onto x, which is a bracket end
            return xn
        if xn >= hi or (lo is not None and xn <= lo):
            if lo is not None:
                xn = (lo + hi) / 2
            else:  # overshoot to the right cannot happen without lo; guard anyway
                xn = 2 * x
        x = xn
    raise RuntimeError("Newton did not converge")


def uniaxial_outputs(law, e1, x, ratio):
    geo = Geo(e1, x=x)
    comps = ['i11', 'i22', 'd11_l1', 'd11_x', 'd22_l1', 'd22_x']
    r = integrals(geo, law, 1, comps, ratio=ratio)
    l1 = geo.l1
    two_pi = 2 / mp.pi
    emx = mpmath.exp(-x)
    szz = two_pi * l1 * emx * r['i11']
    dszz_l1 = two_pi * emx * (r['i11'] + l1 * r['d11_l1'])
    dszz_x = two_pi * l1 * emx * (-r['i11'] + r['d11_x'])
    dx_dl1 = -r['d22_l1'] / r['d22_x']
    et = dszz_l1 + dszz_x * dx_dl1
    ln_l1 = mpmath.log1p(e1)
    out = dict(ln_lx=x, lx=geo.l2, nu=-geo.e2 / e1, k=l1 * emx, ln_k=ln_l1 - x,
               alpha0=geo.a0, fb=1 - 2 * geo.a0 / mp.pi,
               sigma_zz=szz, ln_sigma_zz=mpmath.log(two_pi) + ln_l1 - x + mpmath.log(r['i11']),
               e_tangent=et, i22_at_root=r['i22'], dx_dl1=dx_dl1, raw=r)
    return out


def solve_uniaxial(law, e1f, xguess):
    """Returns (primary outputs at dps 40, validation outputs at dps 60, x_lowprec)."""
    with mp.workdps(20):
        e1 = mpf(e1f)
        g0, _ = I22_and_slope(law, e1, mpf(0), 10)
        assert g0 > 0
        x1 = newton_root(law, e1, mpf(xguess), mpf('1e-14'), 10)
    with mp.workdps(PRIMARY_DPS):
        e1 = mpf(e1f)
        x2 = newton_root(law, e1, +x1, mpf('1e-22'), 10)
        # sign change around the root
        ga = I22_only(law, e1, x2 * (1 + mpf('1e-30')), 10)  # x2 < 0: more negative
        gb = I22_only(law, e1, x2 * (1 - mpf('1e-30')), 10)
        assert ga < 0 < gb, "no sign change around the root"
        prim = uniaxial_outputs(law, e1, x2, 10)
    with mp.workdps(VALID_DPS):
        e1 = mpf(e1f)
        x3 = newton_root(law, e1, +x2, mpf('1e-32'), 4)
        val = uniaxial_outputs(law, e1, x3, 4)
    return prim, val, float(x1)


def check_partials(law, e1f, xf):
    """analytic partials vs 4th-order central differences (step 1e-12) at dps 60; returns min digits
    (error measured relative to max(|partial|, |integral|))."""
    with mp.workdps(VALID_DPS):
        e1 = mpf(e1f)
        x = mpf(xf)
        h = mpf('1e-12')
        comps = ['i11', 'i22', 'd11_l1', 'd11_x', 'd22_l1', 'd22_x']
        r = integrals(Geo(e1, x=x), law, 1, comps, ratio=4)
        f1 = lambda t: integrals(Geo(t, x=x), law, 1, ['i11', 'i22'], ratio=4)
        fx = lambda t: integrals(Geo(e1, x=t), law, 1, ['i11', 'i22'], ratio=4)
        res = []
        for fun, x0, suffix in ((f1, e1, 'l1'), (fx, x, 'x')):
            vals = {dd: fun(x0 + dd * h) for dd in (-2, -1, 1, 2)}
            for key in ('i11', 'i22'):
                fd = (8 * (vals[1][key] - vals[-1][key]) - (vals[2][key] - vals[-2][key])) / (12 * h)
                an = r['d' + key[1:] + '_' + suffix]
                # relative to max(|derivative|, |integral|): dI11/dx ~ l2^2-small near the lock,
                # finite differences cannot resolve it below the integral's own rounding
                scale = max(abs(an), abs(r[key]))
                res.append(min(40.0, float(-mpmath.log10(abs(fd - an) / scale))) if fd != an else 40.0)
        return min(res)


def check_path_tangent(law, e1f, x_root, et):
    """e_tangent vs a central difference of Sigma_zz along the solved path (dps 60)."""
    with mp.workdps(VALID_DPS):
        e1 = mpf(e1f)
        h = mpf('1e-10')
        szz = {}
        for dd in (-2, -1, 1, 2):
            ee = e1 + dd * h
            xr = newton_root(law, ee, mpf(x_root), mpf('1e-55'), 4)
            szz[dd] = uniaxial_outputs(law, ee, xr, 4)['sigma_zz']
        fd = (8 * (szz[1] - szz[-1]) - (szz[2] - szz[-2])) / (12 * h)
        return digits(fd, et)


# ----------------------------------------------------------------------------------------------
# main
# ----------------------------------------------------------------------------------------------

def fnum(v):
    return None if v is None else (None if (isinstance(v, float) and math.isinf(v)) else v)


def run_stress(log):
    cases = build_stress_cases()
    out = []
    min_agree = 99.0
    for n, c in enumerate(cases):
        t0 = time.time()
        P = stress_eval(c, PRIMARY_DPS, 10)
        V = stress_eval(c, VALID_DPS, 4)
        keys = ['i11', 'i22']
        dg = min(digits(P[k], V[k]) for k in keys)
        dg = min(dg, digits(P['ln_sigma11'], V['ln_sigma11']),
                 digits(P['ln_abs_sigma22'], V['ln_abs_sigma22']))
        if c['kernel'] == 'virial' and (c['ln_l2'] is None or c['ln_l2'] > -100):
            Tq = stress_eval(c, PRIMARY_DPS, 10, rule='ts')
            dg = min(dg, min(digits(Tq[k], V[k]) for k in keys))
        assert dg >= MIN_AGREE, (c, dg)
        min_agree = min(min_agree, dg)
        rec = dict(eta=c['eta'], eps_star=fnum(c['eps']), kernel=c['kernel'], e1=c['e1'],
                   e2=c['e2'], ln_l2=c['ln_l2'],
                   i11=s25(P['i11']), i22=s25(P['i22']),
                   sigma11=as_double_str(P['sigma11']), sigma22=as_double_str(P['sigma22']),
                   ln_sigma11=s25(P['ln_sigma11']),
                   ln_abs_sigma22=None if P['ln_abs_sigma22'] is None else s25(P['ln_abs_sigma22']),
                   sign_sigma11=sgn(P['sigma11']), sign_sigma22=sgn(P['sigma22']),
                   digits_agreement=round(dg, 1))
        out.append(rec)
        log("stress %3d/%d %-6s eta=%g eps=%g e1=%r e2=%r ln=%r  i11=%s i22=%s  agree=%.1f  %.1fs" % (
            n + 1, len(cases), c['kernel'], c['eta'], c['eps'], c['e1'], c['e2'], c['ln_l2'],
            mpmath.nstr(P['i11'], 8), mpmath.nstr(P['i22'], 8), dg, time.time() - t0))
    return out, min_agree


ENERGY_CASES = [
    dict(eta=0.05, eps=0.3, e1=0.1, e2=-0.05, ln_l2=None),
    dict(eta=0.05, eps=0.3, e1=0.25, e2=-0.3, ln_l2=None),
    dict(eta=0.05, eps=0.3, e1=0.3 * (1 - 1e-4), e2=-0.5, ln_l2=None),
    dict(eta=0.05, eps=0.3, e1=0.29, e2=None, ln_l2=math.log(1e-6)),
    dict(eta=1.0, eps=math.inf, e1=0.05, e2=0.02, ln_l2=None),
    dict(eta=1.0, eps=math.inf, e1=-0.1, e2=-0.2, ln_l2=None),
    dict(eta=0.2, eps=1.0, e1=0.29, e2=-0.6, ln_l2=None),
    dict(eta=0.2, eps=1.0, e1=1e-6, e2=-3e-7, ln_l2=None),
    dict(eta=0.05, eps=math.inf, e1=0.01, e2=-0.02, ln_l2=None),
    dict(eta=0.05, eps=math.inf, e1=0.2999, e2=None, ln_l2=math.log(1e-12)),
]


def run_energy(log):
    res = []
    for c in ENERGY_CASES:
        c = dict(c, kernel='virial')
        t0 = time.time()
        d = energy_check(c)
        log("energy check eta=%g eps=%g e1=%r e2=%r ln=%r: %.1f digits (%.1fs)" % (
            c['eta'], c['eps'], c['e1'], c['e2'], c['ln_l2'], d, time.time() - t0))
        assert d >= MIN_AGREE, (c, d)
        res.append(d)
    return min(res)


def run_uniaxial(log):
    cases = build_uniaxial_cases()
    out = []
    min_agree = 99.0
    prev = {}
    roots = {}
    for n, c in enumerate(cases):
        t0 = time.time()
        law = Law(c['eta'], c['eps'])
        key = (c['eta'], c['eps'])
        if key in prev:
            pe1, px = prev[key]
            if math.isinf(c['eps']) or c['e1'] < 0.9 * c['eps']:
                guess = px * c['e1'] / pe1
            else:
                guess = px * math.sqrt((c['eps'] - pe1) / (c['eps'] - c['e1']))
        else:
            guess = -0.5 * c['e1']
        P, V, xlow = solve_uniaxial(law, c['e1'], guess)
        prev[key] = (c['e1'], xlow)
        roots[(key, c['e1'])] = (xlow, P)
        qk = ['ln_lx', 'nu', 'ln_k', 'alpha0', 'fb', 'ln_sigma_zz', 'e_tangent', 'sigma_zz']
        dg = min(digits(P[k], V[k]) for k in qk)
        assert dg >= MIN_AGREE, (c, dg, [(k, digits(P[k], V[k])) for k in qk])
        min_agree = min(min_agree, dg)
        et = P['e_tangent']
        rec = dict(eta=c['eta'], eps_star=fnum(c['eps']), kernel='virial', reduced=c['reduced'],
                   e1=c['e1'], ln_lx=s25(P['ln_lx']), lx=as_double_str(P['lx']), nu=s25(P['nu']),
                   k=as_double_str(P['k']), ln_k=s25(P['ln_k']), alpha0=s25(P['alpha0']),
                   fb=s25(P['fb']), sigma_zz=as_double_str(P['sigma_zz']),
                   ln_sigma_zz=s25(P['ln_sigma_zz']), e_tangent=as_double_str(et),
                   ln_e_tangent=s25(mpmath.log(et)) if et > 0 else None,
                   digits_agreement=round(dg, 1))
        out.append(rec)
        log("uniax %2d/%d eta=%g eps=%g X=%r e1=%r  ln_lx=%s nu=%s Et=%s agree=%.1f %.1fs" % (
            n + 1, len(cases), c['eta'], c['eps'], c['reduced'], c['e1'],
            mpmath.nstr(P['ln_lx'], 12), mpmath.nstr(P['nu'], 10), mpmath.nstr(et, 10), dg,
            time.time() - t0))
        # public value
        if c['eta'] == 0.05 and c['eps'] == 0.3 and c['reduced'] == 0.999:
            lx = P['lx']
            assert abs(lx / mpf('1.122320911e-19') - 1) < mpf('5e-10'), mpmath.nstr(lx, 15)
            log("public check lx(0.05,0.3,X=0.999) = %s OK" % mpmath.nstr(lx, 15))
        if c['eta'] == 1.0 and math.isinf(c['eps']) and c['e1'] == 1e-6:
            assert abs(P['nu'] - mpf(1) / 3) < mpf('1e-5'), P['nu']
            assert abs(P['e_tangent'] - mpf(1) / 3) < mpf('1e-5'), P['e_tangent']
            log("material-linear small stretch: nu = %s, E_t = %s" % (
                mpmath.nstr(P['nu'], 12), mpmath.nstr(P['e_tangent'], 12)))
    return out, min_agree, roots


def main():
    t_start = time.time()
    root = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
    outdir = os.path.join(root, 'tests', 'data')
    os.makedirs(outdir, exist_ok=True)

    def log(msg):
        print("[%7.1fs] %s" % (time.time() - t_start, msg), flush=True)

    emin = run_energy(log)
    uni, umin, roots = run_uniaxial(log)

    # derivative checks for the tangent modulus
    pmins = []
    for (key, e1) in [((0.05, 0.3), 0.3 * 0.5), ((0.05, 0.3), 0.3 * 0.999), ((1.0, math.inf), 0.1),
                      ((0.5, 1.0), 1.0 * 0.9)]:
        xlow, P = roots[(key, e1)]
        d = check_partials(Law(*key), e1, xlow)
        log("partials check %r e1=%r: %.1f digits" % (key, e1, d))
        assert d >= 25, d
        pmins.append(d)
    for (key, e1) in [((0.05, 0.3), 0.3 * 0.5), ((1.0, math.inf), 0.1)]:
        xlow, P = roots[(key, e1)]
        d = check_path_tangent(Law(*key), e1, xlow, P['e_tangent'])
        log("path tangent check %r e1=%r: %.1f digits" % (key, e1, d))
        assert d >= 25, d
        pmins.append(d)

    stress, smin = run_stress(log)

    src = ("tools/ref_stress.py (Python %s, mpmath %s): Gauss-Legendre on geometrically cut "
           "subintervals, split at the crossover a0, dps %d; validated against dps %d with "
           "different cut points (and tanh-sinh for most virial stress cases); see the script's "
           "docstring" % (sys.version.split()[0], mpmath.__version__, PRIMARY_DPS, VALID_DPS))
    with open(os.path.join(outdir, 'stress_reference.json'), 'w') as fh:
        json.dump(dict(source=src, dps=PRIMARY_DPS, validation_dps=VALID_DPS,
                       min_digits_agreement=round(smin, 1), cases=stress), fh, indent=1)
        fh.write('\n')
    with open(os.path.join(outdir, 'uniaxial_reference.json'), 'w') as fh:
        json.dump(dict(source=src, dps=PRIMARY_DPS, validation_dps=VALID_DPS,
                       min_digits_agreement=round(umin, 1),
                       tangent="implicit differentiation, analytic partials integrated by quadrature",
                       cases=uni), fh, indent=1)
        fh.write('\n')
    log("done: stress min agreement %.1f digits, uniaxial %.1f, energy %.1f, derivative checks %.1f"
        % (smin, umin, emin, min(pmins)))


if __name__ == '__main__':
    main()
