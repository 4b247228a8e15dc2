#!/usr/bin/env python3
"""High-precision reference values for stretch thinning of a 3D network with one lateral
direction held (docs/MODEL.md, "Three dimensions", stretch thinning): F = diag(lz, 1, lx) with
lz prescribed along z, the stretch along y held at 1, and lx from the zero normal stress
sigma_xx = 0, i.e. I_x = <T(e) n_x^2/|m|> = 0 (virial kernel).  Python 3 + mpmath; the
axisymmetric inner integral is tools/ref_sphere.py's (imported, tanh-sinh).  Run from the
repository root:

    nice -n 10 python3 tools/ref_uniaxial_held.py

It writes tests/data/uniaxial_held_reference.json.

Method (independent of the library's): the sphere about the stretch axis z,
n = (c, s cos phi, s sin phi) with components (z, y, x), so that
|m|^2 = lz^2 c^2 + l_phi^2 (1 - c^2), l_phi^2 = cos^2 phi + lx^2 sin^2 phi; the outer integral
over phi in [0, pi/2] by mpmath's Gauss-Legendre (the integrand is analytic there: the cone's
c0 is proportional to sin phi), the inner ones by tanh-sinh split at the cone (the library instead takes the held direction y as
its axis and splits the outer range where a meridian changes from taut to buckled).
I_z = (2/pi) int J_a dphi, I_y = (2/pi) int J_t cos^2 phi dphi, I_x = (2/pi) int J_t sin^2 phi
dphi.  lx by mpmath's findroot (Anderson) on x = ln lx from a bracket, the root checked by a
sign change of I_x across x -+ 1e-15.  Outputs: lambda_x, nu = (1 - lx)/(lz - 1),
sigma_zz = lz I_z/lx, sigma_yy = I_y/(lz lx) (the stress that holds y), fb, and
S3 = <P2(cos theta~)> by a 2D quadrature of (3 lz^2 c^2/|m|^2 - 1)/2 (independent of the
library's Carlson form).  mp.dps = 20 (the tests ask 1e-10); the first case is repeated at
mp.dps = 26 and the agreeing digits recorded.  The root is found first at 12 digits (Anderson
from a bracket), then refined by the secant method at the working precision.
"""
import json
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ref_sphere as rs  # noqa: E402

OUT = "tests/data/uniaxial_held_reference.json"

CASES = [
    ("paper_0.05_0.3", "reduced", 0.1),
    ("paper_0.05_0.3", "reduced", 0.5),
    ("paper_0.05_0.3", "reduced", 0.9),
    ("linear", "strain", 0.3),
    ("paper_0.2_inf", "strain", 0.4),
]


def inner_jt(law, la2, A, B):
    """J_t = int_0^1 T(e) (1 - c^2)/|m| dc alone (the root's integrand), split at the cone."""
    if A >= 0 and B >= 0:
        pts, taut = [0, 1], (lambda c: True)
    elif A <= 0 and B <= 0:
        pts, taut = [0, 1], (lambda c: False)
    else:
        c0 = mp.sqrt(-B / (A - B))
        pts = [0, c0, 1]
        taut = (lambda c: c > c0) if A > 0 else (lambda c: c < c0)

    def f(c):
        g = A * c * c + B * (1 - c * c)
        m = mp.sqrt(1 + g)
        return law["T"](g / (m + 1), taut(c)) / m * (1 - c * c)

    return mp.quad(f, pts)


def ix_only(law, ea, x):
    la2 = (1 + ea) ** 2
    A = ea * (2 + ea)
    Ex = mp.expm1(2 * x)
    return 2 / mp.pi * mp.quad(lambda f: inner_jt(law, la2, A, Ex * mp.sin(f) ** 2)
                               * mp.sin(f) ** 2, [0, mp.pi / 2], method="gauss-legendre")


def averages(law, ea, x, which):
    """The (2/pi) phi averages of the inner integrals for F = diag(1 + ea, 1, exp(x))."""
    la2 = (1 + ea) ** 2
    A = ea * (2 + ea)
    Ex = mp.expm1(2 * x)  # lx^2 - 1

    cache = {}

    def at(phi):
        if phi not in cache:
            et_big = Ex * mp.sin(phi) ** 2
            cache[phi] = rs.inner(law, 1, la2, 1 + et_big, AB=(A, et_big))
        return cache[phi]

    k = 2 / mp.pi
    out = {}
    if "ix" in which:
        out["ix"] = ix_only(law, ea, x)
    if "all" in which:
        out["iz"] = k * mp.quad(lambda f: at(f)[1], [0, mp.pi / 2], method="gauss-legendre")
        out["iy"] = k * mp.quad(lambda f: at(f)[2] * mp.cos(f) ** 2, [0, mp.pi / 2], method="gauss-legendre")
        out["fb"] = k * mp.quad(lambda f: at(f)[3], [0, mp.pi / 2], method="gauss-legendre")
    return out


def solve(name, kind, v):
    law = rs.make(name)
    es = rs.LAWS[name][1][1] if rs.LAWS[name][0] is rs.paper else None
    e1 = es * v if kind == "reduced" else v
    ea = mp.mpf(e1)

    def ix(x):
        return ix_only(law, ea, x)

    # A first root at 12 digits, then the secant from it at the working precision.
    dps = mp.mp.dps
    mp.mp.dps = 12
    lo = mp.mpf(-0.01)
    while ix(lo) > 0:
        lo *= 2
    x0 = mp.findroot(ix, (lo, lo / 2), solver="anderson")
    mp.mp.dps = dps
    x = mp.findroot(ix, (mp.mpf(x0), mp.mpf(x0) * (1 + mp.mpf("1e-9"))), solver="secant")
    d = mp.mpf("1e-15")
    assert ix(x - d) * ix(x + d) < 0, (name, v)
    r = averages(law, ea, x, ["all"])
    lz, lx = 1 + ea, mp.exp(x)
    s3 = mp.quad(lambda c, f: (3 * lz ** 2 * c * c
                               / (lz ** 2 * c * c + (mp.cos(f) ** 2 + lx ** 2 * mp.sin(f) ** 2)
                                  * (1 - c * c)) - 1) / 2,
                 [0, 1], [0, mp.pi / 2]) * 2 / mp.pi
    return e1, {"lambda_x": lx, "nu": -mp.expm1(x) / ea, "sigma_zz": lz * r["iz"] / lx,
                "sigma_yy": r["iy"] / (lz * lx), "fb": r["fb"], "s3": s3}


def main():
    out = []
    for i, (name, kind, v) in enumerate(CASES):
        mp.mp.dps = 20
        e1, vals = solve(name, kind, v)
        c = {"case": name, "input": kind, "value": repr(v), "e1": repr(e1)}
        c.update({k: rs.s(val) for k, val in vals.items()})
        if i == 0:
            mp.mp.dps = 26
            _, hi = solve(name, kind, v)
            c["digits"] = float(min(-mp.log10(abs(hi[k] / vals[k] - 1) + mp.mpf(10) ** -30)
                                    for k in vals))
            assert c["digits"] >= 14, c
        c.update(rs.law_json(name))
        out.append(c)
        print(c, flush=True)
    with open(OUT, "w") as fh:
        json.dump({"source": "tools/ref_uniaxial_held.py (mpmath, dps 20)", "cases": out}, fh,
                  indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
