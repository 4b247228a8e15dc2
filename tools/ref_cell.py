#!/usr/bin/env python3
"""Independent high-precision reference for the contracting-cell boundary-value problem (docs/MODEL.md §5, §6).

Python 3 + mpmath (+ numpy for the float64 Newton Jacobian only).  Run from the repository root:

    nice -n 10 python3 tools/ref_cell.py

It writes tests/data/cell_reference.json.  Deterministic (no randomness, no timing in the file).
Runtime: about 5 minutes on one core (4m40s CPU; 5m wall on a shared 2-core machine).

Model
-----
Fiber law: buckled e < 0: T = eta e; taut 0 <= e < eps*: T = e/(1 - e/eps*)^2 (eps* = inf: T = e).
F = diag(lr, lp), angles a from the radial direction, m = (lr cos a, lp sin a),
|m|^2 - 1 = er(2+er) cos^2 a + ep(2+ep) sin^2 a (er = lr - 1, ep = lp - 1), e = (|m|^2-1)/(|m|+1).
    Sigma_rr = (2/pi)(lr/lp) int_0^{pi/2} T(e) cos^2 a/|m|^p da,
    Sigma_pp = (2/pi)(lp/lr) int_0^{pi/2} T(e) sin^2 a/|m|^p da,
p = 1 "virial" (default, docs/MODEL.md §3), p = 2 "unit".  Equilibrium (eq:cell_ode) in s = ln(R/Rc):
    (1/lr) dSigma_rr/ds + (Sigma_rr - Sigma_pp)/lp = 0,   ep = u/R,  er = ep + d ep/ds.
BCs: ep(0) = -uc.  Infinite sheet: Robin condition d ep/ds = -(n+1) ep at s = L = ln R_L, with
n from tan^2 a0 = n, n^2 = C_pppp(a0)/C_rrrr(a0) (closed-form fourth moments, mpmath findroot;
n(0.05) = 0.28259754796652728130, n(1) = 1).  Bounded disc: ep(ln R_out) = 0, R_out = 55.
Inputs (eta, eps*, uc) are IEEE doubles taken exactly (mpf(float)), i.e. what the Rust code sees;
hence u(Rc) = -0.29999999999999998890 for uc = 0.3.

Method (different from the Rust code's inward Runge-Kutta shooting)
--------------------------------------------------------------------
* Global Chebyshev-Gauss-Lobatto collocation: unknowns ep at the N+1 nodes; er from the spectral
  derivative; Sigma_rr, Sigma_pp evaluated at every node; dSigma_rr/ds is the spectral derivative
  of the nodal Sigma_rr values.  Equations: the ODE at the N-1 interior nodes + the two BCs.
* Newton on all nodal unknowns at once: residual in mpmath at mp.dps = 30; the correction is
  solved with a float64 Jacobian assembled by the chain rule from ANALYTIC partials dSigma/d(er, ep)
  (differentiation under the integral; no boundary term at a0 since T(0) = 0).  This is Newton
  with iterative refinement: it converges to the dps-30 root (stop when max|dE| < 1e-26, full
  step; typically 5-8 iterations).  Start: ep = -uc exp(-(n+1)s) (infinite) or the annulus-like
  power law -uc (e^{-(n+1)s} - e^{-(n+1)S})/(1 - e^{-(n+1)S}) (disc); when n uc > eps*/2 (the
  guess would sit at the lock, e.g. eta = 1, eps* = 0.3, n = 1) continuation in uc (uc/2, uc).
* Infinite sheet: s in [0, L] mapped linearly, N = 192, R_L = 1e10 (L = 23.03).
* Bounded disc: the solution is NOT analytic at the wall.  With ep -> 0- and er > 0 the buckled
  wedge closes (a0 -> pi/2, width ~ sqrt(-ep)), so Sigma(er, ep) = analytic + (-ep)^{3/2} x analytic
  (for eta != 1), and u has a (R_out - R)^{5/2} term (in s: half-integer powers of S - s).  Plain
  Chebyshev in s then converges only algebraically (~N^-6: at N = 192, k_c to 16 digits but the
  stresses near the wall to 10 digits).  Primary method: the wall map s = S (xi + xi^2 - xi^3),
  xi = (1 - x)/2, S - s = S (1 - xi)^2 (1 + xi), which makes the solution polynomial-like in xi;
  d/ds = (1/s'(xi)) d/dxi at interior nodes and d^2/dxi^2 / s''(1) (l'Hopital) at the wall node.
  Spectral convergence is restored (N = 64 already agrees with N = 128 to 22+ digits).  N = 128.
* Local stress: Gauss-Legendre (mpmath nodes) with 48 nodes on each side of the kink a0
  (validated with 96); far-field strains ~1e-16 are handled by the accurate |m|^2 - 1 above.
* Output fields at R/Rc in {1, 2, 5, 10, 30, 100} (disc: {1, 2, 5, 10, 30, 55}): ep and d ep/ds
  are interpolated spectrally (barycentric, in the collocation coordinate), then u = ep R,
  lambda_r = 1 + er, k = lr/lp and the exact local Sigma_rr, Sigma_pp at the interpolated strains.
  Strings carry 22 significant digits; "digits" says how many are meaningful.

Far-field truncation error (infinite sheet)
-------------------------------------------
The Robin condition is exact for the small-strain (degree-1 homogeneous) far field; its error at
R_L is the nonlinear correction delta ~ ep(R_L)^2 ~ R_L^-2(n+1).  The linearised far field has the
modes ep ~ R^-(n+1) and R^(n-1) (u ~ R^(+-n)); delta excites the second with amplitude
delta R_L^(1-n), so the error in k_c scales like R_L^-(3n+1).  Measured for eta = 0.05
(n = 0.2826, 3n+1 = 1.848): k_c(R_L) - k_c(inf) = 1.16e-9 (1e4), 1.64e-11 (1e5), 2.3e-13 (1e6),
4.7e-17 (1e8), i.e. exactly a factor 10^1.848 = 70.4 per decade.  At R_L = 1e10 the error is
~1e-20 for eta = 0.05 and smaller for larger eta.
Note: the public 11-digit checkpoint k_c = 1.51869942209 (eta 0.05, eps* 0.3, uc 0.3) is what one
gets with the far field truncated at R_L = 1e5 (1.5186994220909, reproduced here and asserted);
the converged infinite-sheet value is 1.518699422074452, 1.64e-11 lower (1.1e-11 relative).

Validation (every case, re-solved from the interpolated primary solution)
--------------------------------------------------------------------------
Infinite: N = 160 (same L); R_L = 1e8 with N = 160; R_L = 1e12 with N = 232; 96 quadrature
nodes per side.  Disc: N = 96, N = 160, 96 quadrature nodes; plus a cross-check (not counted)
with plain Chebyshev in s, N = 192 (no wall map).  "digits" = -log10 of the largest relative
change of k_c over the counted variants, "digits_all_outputs" the same over k_c, lambda_r_c,
traction and all fields (capped at 25).  This is conservative: it includes variants coarser
than the primary (R_L = 1e8 limits the eta = 0.05 cases to 16.5 digits, its own truncation
error being 4.7e-17).  Achieved (k_c digits / all outputs):
    virial (0.05, 0.3, 0.3) 16.5/14.1   (1, 0.3, 0.3) 25/19.5   (1, inf, 0.3) 23.6/19.9
           (0.05, 0.3, 0.1) 17.3/14.6   (0.2, 1, 0.5) 17.2/14.4 (0.5, inf, 0.05) 25/24.7
    unit   (0.05, 0.3, 0.3) 16.6/14.2   (1, 0.3, 0.3) 25/20.2   (1, inf, 0.3) 21.3/17.6
    disc 55 virial (0.05, 0.3, 0.3) 25/25 (no-map cross-check 15.7 for k_c)
                   (1, inf, 0.3) 25/23.7  (no-map cross-check 25)
Self-checks (asserted): virial stress = energy derivative, Sigma_rr = (dW/dlr)/lp and
Sigma_pp = (dW/dlp)/lr, and the analytic partials against central differences (both kernels),
worst 7.5e-21 relative; the local stress also matches tests/data/stress_reference.json
(tools/ref_stress.py, independent quadrature) to ~1e-25 (checked during development).
Asserted checkpoints: n(0.05) = 0.2826; k_c = 1.5187, 1.6419, 1.8205 (virial, docs/MODEL.md §8);
lambda_r_c = 1.2743 (virial, material linear); the 11-digit value above; unit kernel:
lambda_r_c = 1.07 (eta 0.05) and 1.33 (material linear), k_c = 1.52, 1.66, 1.91.  (The paper's
k(Rc) = 1.53 and 1.90 are lambda_r rounded to 1.07/1.33 divided by 0.7; the unrounded unit-kernel
values are 1.5240 and 1.9057.)

Cases: all those of the brief; none dropped.
"""

import json
import math
import sys
import time

import numpy as np
import mpmath
from mpmath import mp, mpf
from mpmath.calculus.quadrature import GaussLegendre

DPS = 30
mp.dps = DPS

_GL = GaussLegendre(mp)
_gl_cache = {}


def gl_nodes(degree):
    """Gauss-Legendre nodes/weights on [-1, 1], 3*2^(degree-1) points, at the working precision."""
    key = (degree, mp.prec)
    if key not in _gl_cache:
        _gl_cache[key] = [(+x, +w) for (x, w) in _GL.calc_nodes(degree, mp.prec)]
    return _gl_cache[key]


# ----------------------------------------------------------------------------------------------
# fiber law and local stress
# ----------------------------------------------------------------------------------------------

class Law:
    def __init__(self, eta, eps_star):
        self.eta_f = eta
        self.eps_f = eps_star  # None = inf
        self.eta = mpf(eta)
        self.eps = None if eps_star is None else mpf(eps_star)

    def T_dT(self, e):
        if e < 0:
            return self.eta * e, self.eta
        if self.eps is None:
            return e, mpf(1)
        u = e / self.eps
        d = 1 - u
        return e / (d * d), (1 + u) / (d * d * d)


def local_stress(law, p, x, y, qdeg, partials=True):
    """Sigma_rr, Sigma_pp at strains x = lr - 1, y = lp - 1 (and their partials in x, y).

    p = 1: virial kernel T m_i m_j/|m|;  p = 2: unit kernel T m_i m_j/|m|^2.
    Integrals over the reference angle a in [0, pi/2], split at the crossover a0.
    """
    lr = 1 + x
    lp = 1 + y
    A = x * (2 + x)
    B = y * (2 + y)
    if A > 0 and B < 0:
        a0 = mpmath.atan2(mpmath.sqrt(A), mpmath.sqrt(-B))
        pieces = [(mpf(0), a0), (a0, mp.pi / 2)]
    elif A < 0 and B > 0:
        a0 = mpmath.atan2(mpmath.sqrt(-A), mpmath.sqrt(B))
        pieces = [(mpf(0), a0), (a0, mp.pi / 2)]
    else:
        pieces = [(mpf(0), mp.pi / 2)]
    I1 = I2 = I1x = I1y = I2x = I2y = mpf(0)
    nodes = gl_nodes(qdeg)
    for (lo, hi) in pieces:
        h = (hi - lo) / 2
        c = (hi + lo) / 2
        for (t, w) in nodes:
            a = c + h * t
            ca, sa = mpmath.cos_sin(a)
            c2 = ca * ca
            s2 = sa * sa
            q = A * c2 + B * s2          # |m|^2 - 1, accurate
            m = mpmath.sqrt(1 + q)
            e = q / (m + 1)
            T, dT = law.T_dT(e)
            mp_ = m if p == 1 else m * m
            g = T / mp_
            wh = w * h
            I1 += wh * g * c2
            I2 += wh * g * s2
            if partials:
                # d/dx of T(e)/|m|^p = (T' - p T/|m|)/|m|^p * d|m|/dx,  d|m|/dx = lr c2/|m|
                k = (dT - p * T / m) / mp_ / m
                kx = wh * k * lr * c2
                ky = wh * k * lp * s2
                I1x += kx * c2
                I1y += ky * c2
                I2x += kx * s2
                I2y += ky * s2
    f = 2 / mp.pi
    Srr = f * lr / lp * I1
    Spp = f * lp / lr * I2
    if not partials:
        return Srr, Spp
    Srr_x = f * (I1 / lp + lr / lp * I1x)
    Srr_y = f * (-lr / (lp * lp) * I1 + lr / lp * I1y)
    Spp_x = f * (-lp / (lr * lr) * I2 + lp / lr * I2x)
    Spp_y = f * (I2 / lr + lp / lr * I2y)
    return Srr, Spp, Srr_x, Srr_y, Spp_x, Spp_y


# ----------------------------------------------------------------------------------------------
# far-field exponent
# ----------------------------------------------------------------------------------------------

def far_field_n(eta):
    eta = mpf(eta)

    def c4(a):  # int_0^a cos^4
        return 3 * a / 8 + mpmath.sin(2 * a) / 4 + mpmath.sin(4 * a) / 32

    def s4(a):  # int_0^a sin^4
        return 3 * a / 8 - mpmath.sin(2 * a) / 4 + mpmath.sin(4 * a) / 32

    def F(n):
        a0 = mpmath.atan(mpmath.sqrt(n))
        h = mp.pi / 2
        Crr = c4(a0) + eta * (c4(h) - c4(a0))
        Cpp = s4(a0) + eta * (s4(h) - s4(a0))
        return n * n * Crr - Cpp

    # F(0) < 0 < F(1) for eta <= 1 (F(1) = 0 at eta = 1); bracket-safe root
    if eta == 1:
        return mpf(1)
    return mpmath.findroot(F, (mpf('1e-6'), mpf(1)), solver='anderson')


# ----------------------------------------------------------------------------------------------
# Chebyshev collocation in s = ln(R/Rc) on [0, L]
# ----------------------------------------------------------------------------------------------

_cheb_cache = {}


def cheb(N, L):
    """Chebyshev-Gauss-Lobatto nodes s_j = L (1 - cos(pi j/N))/2 (s_0 = 0, s_N = L) and the
    differentiation matrix d/ds (mp matrix as list of lists, and a float64 copy)."""
    key = (N, str(L), mp.prec)
    if key in _cheb_cache:
        return _cheb_cache[key]
    x = [mpmath.cos(mp.pi * j / N) for j in range(N + 1)]
    x[0] = mpf(1)
    x[N] = mpf(-1)
    if N % 2 == 0:
        x[N // 2] = mpf(0)
    c = [(2 if j in (0, N) else 1) * (-1) ** j for j in range(N + 1)]
    D = [[mpf(0)] * (N + 1) for _ in range(N + 1)]
    for i in range(N + 1):
        for j in range(N + 1):
            if i != j:
                D[i][j] = mpf(c[i]) / c[j] / (x[i] - x[j])
    for i in range(N + 1):  # negative-sum trick for the diagonal
        D[i][i] = -mpmath.fsum(D[i][j] for j in range(N + 1) if j != i)
    scale = -2 / L  # ds = -(L/2) dx
    Ds = [[scale * D[i][j] for j in range(N + 1)] for i in range(N + 1)]
    s = [L * (1 - xi) / 2 for xi in x]
    Df = np.array([[float(v) for v in row] for row in Ds])
    out = (s, x, Ds, Df)
    _cheb_cache[key] = out
    return out


def matvec(D, v):
    return [mpmath.fdot(row, v) for row in D]


def bary_interp(x, fvals, xe):
    """Barycentric interpolation on Chebyshev-Lobatto points x (weights (-1)^j, halved at ends)."""
    N = len(x) - 1
    num = mpf(0)
    den = mpf(0)
    for j in range(N + 1):
        w = mpf((-1) ** j) * (mpf(1) / 2 if j in (0, N) else 1)
        d = xe - x[j]
        if d == 0:
            return fvals[j]
        t = w / d
        num += t * fvals[j]
        den += t
    return num / den


def cheb_wall(N, S):
    """Collocation for the bounded disc on s in [0, S] with the wall map
        s = S (xi + xi^2 - xi^3),  xi = (1 - x)/2 in [0, 1],  S - s = S (1 - xi)^2 (1 + xi),
    (ds/dxi = S at the cell, 0 at the wall), so that the half-integer powers (S - s)^(k/2) of
    the solution at the wall become polynomial in xi.  d/ds = (1/s'(xi)) d/dxi at xi < 1; at the
    wall node d/ds = (d^2/dxi^2)/s''(1), s''(1) = -4S (l'Hopital; the solution has d/dxi = 0 there)."""
    key = ('wall', N, str(S), mp.prec)
    if key in _cheb_cache:
        return _cheb_cache[key]
    _, x, Ds_lin, _ = cheb(N, mpf(1))      # d/dxi for xi = s/1 in [0, 1] (xi = (1 - x)/2)
    xi = [(1 - v) / 2 for v in x]
    D2 = [matvec(Ds_lin, [Ds_lin[k][j] for k in range(N + 1)]) for j in range(N + 1)]  # columns
    Ds = []
    for i in range(N + 1):
        if i < N:
            sp = S * (1 - xi[i]) * (1 + 3 * xi[i])
            Ds.append([Ds_lin[i][j] / sp for j in range(N + 1)])
        else:
            Ds.append([D2[j][N] / (-4 * S) for j in range(N + 1)])
    s = [S * (v + v * v - v * v * v) for v in xi]
    s[N] = +S
    Df = np.array([[float(v) for v in row] for row in Ds])
    out = (s, x, Ds, Df)
    _cheb_cache[key] = out
    return out


class Problem:
    def __init__(self, eta, eps_star, kernel, uc, outer, L=None, N=64, qdeg=5, wallmap=True):
        self.law = Law(eta, eps_star)
        self.p = 1 if kernel == 'virial' else 2
        self.uc = mpf(uc)
        self.outer = outer
        self.n = far_field_n(eta)
        if outer is None:
            self.L = mpf(L)
        else:
            self.L = mpmath.log(mpf(outer))
        self.N = N
        self.qdeg = qdeg
        self.wallmap = wallmap and outer is not None
        if self.wallmap:
            self.s, self.x, self.D, self.Df = cheb_wall(N, self.L)
        else:
            self.s, self.x, self.D, self.Df = cheb(N, self.L)

    def x_of_s(self, s):
        """Chebyshev coordinate x in [-1, 1] of the point s."""
        if not self.wallmap:
            return 1 - 2 * s / self.L
        t = s / self.L
        if t >= 1:
            return mpf(-1)
        # 1 - t = e^2 (2 - e), e = 1 - xi: fixed point e = sqrt((1 - t)/(2 - e)) (contraction)
        e = mpmath.sqrt((1 - t) / 2)
        for _ in range(400):
            e_new = mpmath.sqrt((1 - t) / (2 - e))
            if abs(e_new - e) <= mpf(10) ** (-mp.dps - 3):
                break
            e = e_new
        e = e_new
        assert abs(e * e * (2 - e) - (1 - t)) < mpf(10) ** (-mp.dps + 3)
        return 2 * e - 1

    def initial_guess(self):
        beta = self.n + 1
        if self.outer is None:
            return [-self.uc * mpmath.exp(-beta * s) for s in self.s]
        c = mpmath.exp(-beta * self.L)
        return [-self.uc * (mpmath.exp(-beta * s) - c) / (1 - c) for s in self.s]

    def fields(self, E):
        dE = matvec(self.D, E)
        X = [E[j] + dE[j] for j in range(len(E))]
        return dE, X

    def admissible(self, E):
        dE, X = self.fields(E)
        for j in range(len(E)):
            if not (E[j] > -1 and X[j] > -1):
                return False
            if self.law.eps is not None and (X[j] >= self.law.eps or E[j] >= self.law.eps):
                return False
        return True

    def residual(self, E, jac=True):
        N = self.N
        D = self.D
        dE, X = self.fields(E)
        loc = [local_stress(self.law, self.p, X[j], E[j], self.qdeg, partials=jac)
               for j in range(N + 1)]
        Srr = [v[0] for v in loc]
        Spp = [v[1] for v in loc]
        dS = matvec(D, Srr)
        F = [mpf(0)] * (N + 1)
        F[0] = E[0] + self.uc
        for i in range(1, N):
            F[i] = dS[i] / (1 + X[i]) + (Srr[i] - Spp[i]) / (1 + E[i])
        if self.outer is None:
            F[N] = dE[N] + (self.n + 1) * E[N]
        else:
            F[N] = E[N]
        if not jac:
            return F, None
        # float64 Jacobian (used only for the Newton correction; the residual is mp)
        Df = self.Df
        I = np.eye(N + 1)
        a = np.array([float(v[2]) for v in loc])
        b = np.array([float(v[3]) for v in loc])
        c = np.array([float(v[4]) for v in loc])
        d = np.array([float(v[5]) for v in loc])
        lr = np.array([float(1 + v) for v in X])
        lp = np.array([float(1 + v) for v in E])
        dSf = np.array([float(v) for v in dS])
        dif = np.array([float(Srr[j] - Spp[j]) for j in range(N + 1)])
        IpD = I + Df
        Ms = a[:, None] * IpD + np.diag(b)
        Mp = c[:, None] * IpD + np.diag(d)
        J = (Df @ Ms) / lr[:, None] - (dSf / lr ** 2)[:, None] * IpD \
            + (Ms - Mp) / lp[:, None] - np.diag(dif / lp ** 2)
        J[0, :] = 0
        J[0, 0] = 1
        if self.outer is None:
            J[N, :] = Df[N, :]
            J[N, N] += float(self.n + 1)
        else:
            J[N, :] = 0
            J[N, N] = 1
        return F, J

    def solve(self, E0=None, tol=mpf('1e-26'), maxit=60, log=None):
        E = list(E0) if E0 is not None else self.initial_guess()
        for it in range(maxit):
            F, J = self.residual(E)
            rhs = np.array([float(v) for v in F])
            delta = np.linalg.solve(J, -rhs)
            step = mpf(1)
            while True:
                En = [E[j] + step * mpf(float(delta[j])) for j in range(len(E))]
                if self.admissible(En):
                    break
                step /= 2
                if step < mpf('1e-6'):
                    raise RuntimeError('Newton step rejected')
            dmax = max(abs(float(v)) for v in delta) * float(step)
            E = En
            if log:
                log('    it %2d  |F| %.3e  |dE| %.3e  step %g' % (
                    it, max(abs(float(v)) for v in F), dmax, float(step)))
            if dmax < tol and step == 1:
                self.E = E
                return E
        raise RuntimeError('Newton did not converge')

    def solve_cold(self, log=None):
        """Newton from the power-law (or annulus-like) guess; if that guess comes closer than
        eps*/2 to the lock at the cell, continue in the contraction uc/m, 2uc/m, ..., uc."""
        uc = self.uc
        m = 1
        while self.law.eps is not None and self.n * uc / m > self.law.eps / 2:
            m *= 2
        E = None
        try:
            for j in range(1, m + 1):
                self.uc = uc * j / m
                if E is None:
                    E = self.initial_guess()
                else:
                    E = [v * mpf(j) / (j - 1) for v in E]
                if log and m > 1:
                    log('   continuation uc = %s' % mpmath.nstr(self.uc, 6))
                E = self.solve(E0=E, log=log)
        finally:
            self.uc = uc
        return E

    def interp_from(self, other, E_other):
        """Initial guess on this grid from another converged solution (spectral interpolation)."""
        out = []
        for s in self.s:
            if s <= other.L:
                out.append(bary_interp(other.x, E_other, other.x_of_s(s)))
            else:  # beyond the other domain (infinite sheet): continue with the power law
                out.append(E_other[-1] * mpmath.exp(-(other.n + 1) * (s - other.L)))
        return out

    def point(self, E, R):
        """Spectral interpolation of ep and d ep/ds at R (R/Rc), then the exact local stress."""
        s = mpmath.log(mpf(R))
        xe = self.x_of_s(s)
        dE = matvec(self.D, E)
        ep = bary_interp(self.x, E, xe)
        dep = bary_interp(self.x, dE, xe)
        er = ep + dep
        Srr, Spp = local_stress(self.law, self.p, er, ep, self.qdeg, partials=False)
        lr = 1 + er
        lp = 1 + ep
        return {'u': ep * mpf(R), 'lambda_r': lr, 'k': lr / lp, 'sigma_rr': Srr, 'sigma_pp': Spp,
                'ep': ep, 'er': er}


# ----------------------------------------------------------------------------------------------
# driver
# ----------------------------------------------------------------------------------------------

R_INF = [1, 2, 5, 10, 30, 100]
R_DISC = [1, 2, 5, 10, 30, 55]

# (eta, eps_star (None = inf), kernel, contraction uc/Rc, outer (None = infinite sheet))
CASES = [
    (0.05, 0.3, 'virial', 0.3, None),
    (1.0, 0.3, 'virial', 0.3, None),
    (1.0, None, 'virial', 0.3, None),
    (0.05, 0.3, 'virial', 0.1, None),
    (0.2, 1.0, 'virial', 0.5, None),
    (0.5, None, 'virial', 0.05, None),
    (0.05, 0.3, 'unit', 0.3, None),
    (1.0, 0.3, 'unit', 0.3, None),
    (1.0, None, 'unit', 0.3, None),
    (0.05, 0.3, 'virial', 0.3, 55.0),
    (1.0, None, 'virial', 0.3, 55.0),
]

# primary discretisation and the validation variants: (label, N, log10(R_L), qdeg, wallmap)
PRIMARY_INF = ('primary', 192, 10, 5, False)
VARIANTS_INF = [('N=160', 160, 10, 5, False),
                ('R_L=1e8,N=160', 160, 8, 5, False),
                ('R_L=1e12,N=232', 232, 12, 5, False),
                ('qdeg=6 (96 nodes/side)', 192, 10, 6, False)]
PRIMARY_DISC = ('primary', 128, None, 5, True)
VARIANTS_DISC = [('N=96', 96, None, 5, True),
                 ('N=160', 160, None, 5, True),
                 ('qdeg=6 (96 nodes/side)', 128, None, 6, True)]
# cross-check only (not in 'digits'): plain Chebyshev in s, no wall map (algebraic convergence)
CROSS_DISC = ('no wall map, N=192', 192, None, 5, False)
OUT_DIGITS = 22
DIGITS_CAP = 25


def make_problem(case, N, LR, qdeg, wallmap=False):
    eta, eps, kernel, uc, outer = case
    L = None if outer is not None else mpmath.log(mpf(10) ** LR)
    return Problem(eta, eps, kernel, uc, outer, L=L, N=N, qdeg=qdeg, wallmap=wallmap)


def outputs(P, E, radii):
    c = P.point(E, 1)
    out = {'k_c': c['k'], 'lambda_r_c': c['lambda_r'], 'traction': c['sigma_rr'], 'fields': {}}
    for key in ('u', 'lambda_r', 'k', 'sigma_rr', 'sigma_pp'):
        out['fields'][key] = []
    for R in radii:
        v = P.point(E, R)
        for key in out['fields']:
            out['fields'][key].append(v[key])
    return out


def flat(o):
    vals = [('k_c', o['k_c']), ('lambda_r_c', o['lambda_r_c']), ('traction', o['traction'])]
    for key, lst in o['fields'].items():
        for i, v in enumerate(lst):
            vals.append(('%s[%d]' % (key, i), v))
    return vals


def rel(a, b):
    if a == b:
        return mpf(0)
    return abs(a - b) / max(abs(a), abs(b))


def digits_of(r):
    if r == 0:
        return float(DIGITS_CAP)
    return min(float(DIGITS_CAP), float(-mpmath.log10(r)))


def s_(v):
    return mpmath.nstr(v, OUT_DIGITS, strip_zeros=False)


def run_case(case, log):
    eta, eps, kernel, uc, outer = case
    radii = R_DISC if outer is not None else R_INF
    prim = PRIMARY_DISC if outer is not None else PRIMARY_INF
    variants = VARIANTS_DISC if outer is not None else VARIANTS_INF
    t0 = time.time()
    P = make_problem(case, *prim[1:])
    assert P.wallmap == prim[4]
    E = P.solve_cold()
    o = outputs(P, E, radii)
    log('  %-24s k_c = %s  lambda_r_c = %s  traction = %s  (%.0fs)' % (
        prim[0], mpmath.nstr(o['k_c'], 20), mpmath.nstr(o['lambda_r_c'], 20),
        mpmath.nstr(o['traction'], 20), time.time() - t0))
    worst_k = mpf(0)
    worst_all = mpf(0)
    var_report = []
    cross = [CROSS_DISC] if outer is not None else []
    for (label, N, LR, q, wm) in variants + cross:
        t1 = time.time()
        Q = make_problem(case, N, LR, q, wm)
        EQ = Q.solve(E0=Q.interp_from(P, E))
        oq = outputs(Q, EQ, radii)
        rk = rel(o['k_c'], oq['k_c'])
        ra = max(rel(a[1], b[1]) for a, b in zip(flat(o), flat(oq)))
        is_cross = (label, N, LR, q, wm) in cross
        if not is_cross:
            worst_k = max(worst_k, rk)
            worst_all = max(worst_all, ra)
        var_report.append({'variant': label + (' [cross-check, not in digits]' if is_cross else ''),
                           'k_c': s_(oq['k_c']), 'digits_k_c': round(digits_of(rk), 2),
                           'digits_all': round(digits_of(ra), 2)})
        log('  %-24s k_c = %s  digits(k_c) %.1f  digits(all outputs) %.1f  (%.0fs)' % (
            label, mpmath.nstr(oq['k_c'], 20), digits_of(rk), digits_of(ra), time.time() - t1))
    res = {
        'eta': eta, 'eps_star': eps, 'kernel': kernel, 'outer': outer, 'contraction': uc,
        'k_c': s_(o['k_c']), 'lambda_r_c': s_(o['lambda_r_c']), 'traction': s_(o['traction']),
    }
    if outer is None:
        res['n'] = s_(P.n)
    res['fields'] = {'r': [float(R) for R in radii]}
    for key, lst in o['fields'].items():
        res['fields'][key] = [s_(v) for v in lst]
    res['digits'] = round(digits_of(worst_k), 2)
    res['digits_all_outputs'] = round(digits_of(worst_all), 2)
    res['discretisation'] = {'N': prim[1], 'R_L': None if prim[2] is None else float(10 ** prim[2]),
                             'wall_map': prim[4],
                             'gauss_nodes_per_side': 3 * 2 ** (prim[3] - 1), 'dps': DPS}
    res['validation'] = var_report
    return res, P, E, o


def energy_W(law, x, y, qdeg):
    """W = (2/pi) int_0^{pi/2} U(e(a)) da (per reference area), split at a0."""
    A = x * (2 + x)
    B = y * (2 + y)
    pieces = [(mpf(0), mp.pi / 2)]
    if A * B < 0:
        a0 = mpmath.atan2(mpmath.sqrt(abs(A)), mpmath.sqrt(abs(B)))
        pieces = [(mpf(0), a0), (a0, mp.pi / 2)]
    W = mpf(0)
    for (lo, hi) in pieces:
        h = (hi - lo) / 2
        c = (hi + lo) / 2
        for (t, w) in gl_nodes(qdeg):
            ca, sa = mpmath.cos_sin(c + h * t)
            q = A * ca * ca + B * sa * sa
            e = q / (mpmath.sqrt(1 + q) + 1)
            if e < 0:
                U = law.eta * e * e / 2
            elif law.eps is None:
                U = e * e / 2
            else:
                u = e / law.eps
                U = law.eps ** 2 * (u / (1 - u) + mpmath.log(1 - u))
            W += w * h * U
    return 2 / mp.pi * W


def energy_check(log):
    """Virial stress = energy derivative: Sigma_rr = (dW/dlr)/lp, Sigma_pp = (dW/dlp)/lr (4th-order
    central differences, step 1e-6 min(|x|, |y|), dps 30: truncation ~1e-24, rounding ~1e-24); analytic partials
    of local_stress against central differences as well."""
    worst = mpf(0)
    for (eta, eps) in ((0.05, 0.3), (1.0, 0.3), (1.0, None), (0.2, 1.0), (0.5, None)):
        law = Law(eta, eps)
        for (x, y) in (('0.1', '-0.2'), ('0.25', '-0.45'), ('1e-3', '-2e-3'), ('0.02', '0.01')):
            x = mpf(x)
            y = mpf(y)
            h = mpf('1e-6') * min(abs(x), abs(y))
            if law.eps is not None and x >= law.eps:
                continue

            def d4(f, v):
                return (-f(v + 2 * h) + 8 * f(v + h) - 8 * f(v - h) + f(v - 2 * h)) / (12 * h)
            S = local_stress(law, 1, x, y, 6)
            Wx = d4(lambda v: energy_W(law, v, y, 6), x)
            Wy = d4(lambda v: energy_W(law, x, v, 6), y)
            worst = max(worst, rel(S[0], Wx / (1 + y)), rel(S[1], Wy / (1 + x)))
            for p in (1, 2):
                S = local_stress(law, p, x, y, 6)
                fx = [d4(lambda v: local_stress(law, p, v, y, 6, False)[i], x) for i in (0, 1)]
                fy = [d4(lambda v: local_stress(law, p, x, v, 6, False)[i], y) for i in (0, 1)]
                scale = max(abs(v) for v in S[2:])
                for (an, fd) in zip((S[2], S[4], S[3], S[5]), fx + fy):
                    worst = max(worst, abs(an - fd) / scale)
    log('energy / partial-derivative self-check: worst relative difference %s' % mpmath.nstr(worst, 3))
    assert worst < mpf('1e-18')


def main():
    t_start = time.time()

    def log(msg):
        print(msg, flush=True)

    log('ref_cell.py: mp.dps = %d' % DPS)
    n05 = far_field_n(0.05)
    log('n(0.05) = %s   n(1) = %s' % (mpmath.nstr(n05, 20), mpmath.nstr(far_field_n(1.0), 20)))
    assert abs(n05 - mpf('0.2826')) < mpf('5e-5')
    energy_check(log)
    results = []
    extra = {}
    for case in CASES:
        log('case eta=%r eps*=%r kernel=%s uc=%r outer=%r' % (case[0], case[1], case[2], case[3], case[4]))
        res, P, E, o = run_case(case, log)
        results.append(res)
        if case == (0.05, 0.3, 'virial', 0.3, None):
            # the public 11-digit checkpoint corresponds to a far field truncated at R = 1e5
            t1 = time.time()
            Q = make_problem(case, 112, 5, 5)
            EQ = Q.solve(E0=Q.interp_from(P, E))
            kq = Q.point(EQ, 1)['k']
            extra['k_c_truncated_R_L_1e5'] = s_(kq)
            log('  %-24s k_c = %s  (truncated far field, R_L = 1e5; %.0fs)' % (
                'R_L=1e5,N=112', mpmath.nstr(kq, 20), time.time() - t1))
            res['k_c_far_field_truncated_at_1e5'] = s_(kq)

    # ---- checkpoints ----------------------------------------------------------------------
    def get(eta, eps, kernel, uc, outer):
        for r in results:
            if (r['eta'], r['eps_star'], r['kernel'], r['contraction'], r['outer']) == (eta, eps, kernel, uc, outer):
                return r
        raise KeyError

    kc = lambda *c: mpf(get(*c)['k_c'])
    lrc = lambda *c: mpf(get(*c)['lambda_r_c'])
    assert round(float(kc(0.05, 0.3, 'virial', 0.3, None)), 4) == 1.5187
    assert round(float(kc(1.0, 0.3, 'virial', 0.3, None)), 4) == 1.6419
    assert round(float(kc(1.0, None, 'virial', 0.3, None)), 4) == 1.8205
    assert round(float(lrc(1.0, None, 'virial', 0.3, None)), 4) == 1.2743
    # 11-digit checkpoint: reproduced exactly by the R_L = 1e5 truncation; the converged
    # infinite-sheet value lies 1.6e-11 below it (truncation error of the checkpoint itself).
    k11 = mpf('1.51869942209')
    assert abs(mpf(extra['k_c_truncated_R_L_1e5']) - k11) < mpf('5e-12')
    assert abs(kc(0.05, 0.3, 'virial', 0.3, None) - k11) < mpf('2e-11')
    assert round(float(lrc(0.05, 0.3, 'unit', 0.3, None)), 2) == 1.07
    assert round(float(lrc(1.0, None, 'unit', 0.3, None)), 2) == 1.33
    assert round(float(kc(0.05, 0.3, 'unit', 0.3, None)), 2) == 1.52
    assert round(float(kc(1.0, 0.3, 'unit', 0.3, None)), 2) == 1.66
    assert round(float(kc(1.0, None, 'unit', 0.3, None)), 2) == 1.91
    for r in results:
        assert r['digits'] >= 14, r
        assert r['digits_all_outputs'] >= 12, r
        for v in r['validation']:
            if 'cross-check' in v['variant']:
                assert v['digits_k_c'] >= 13, r
    log('checkpoints OK')

    doc = {
        'source': ('tools/ref_cell.py (Python %s, mpmath %s, numpy %s): Chebyshev-Lobatto collocation in '
                   's = ln(R/Rc), Newton on all nodal values of lp - 1 at mp.dps = %d (float64 Jacobian, '
                   'mp residual); infinite sheet truncated at R_L = 1e10 with the Robin far-field condition '
                   'd ep/ds = -(n+1) ep; stress by Gauss-Legendre split at a0; validated by varying N, R_L '
                   'and the quadrature; see the script docstring'
                   % (sys.version.split()[0], mpmath.__version__, np.__version__, DPS)),
        'cases': results,
    }
    with open('tests/data/cell_reference.json', 'w') as f:
        json.dump(doc, f, indent=1)
        f.write('\n')
    log('wrote tests/data/cell_reference.json  (total %.0fs)' % (time.time() - t_start))


if __name__ == '__main__':
    main()
