#!/usr/bin/env python3
"""DOCSTRING_PLACEHOLDER"""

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


class Problem:
    def __init__(self, eta, eps_star, kernel, uc, outer, L=None, N=64, qdeg=5):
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
        self.s, self.x, self.D, self.Df = cheb(N, self.L)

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

    def point(self, E, R):
        """Spectral interpolation of ep and d ep/ds at R (R/Rc), then the exact local stress."""
        s = mpmath.log(mpf(R))
        xe = 1 - 2 * s / self.L
        dE = matvec(self.D, E)
        ep = bary_interp(self.x, E, xe)
        dep = bary_interp(self.x, dE, xe)
        er = ep + dep
        Srr, Spp = local_stress(self.law, self.p, er, ep, self.qdeg, partials=False)
        lr = 1 + er
        lp = 1 + ep
        return {'u': ep * mpf(R), 'lambda_r': lr, 'k': lr / lp, 'sigma_rr': Srr, 'sigma_pp': Spp,
                'ep': ep, 'er': er}
