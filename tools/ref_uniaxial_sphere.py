#!/usr/bin/env python3
"""High-precision reference values for traction-free uniaxial stretch of a 3D network
(docs/MODEL.md, "Three dimensions"): F = diag(lz, lx, lx), lx from sigma_xx = 0, i.e. the
transverse average J_t(lz, lx) = int_0^1 T(e) (1 - c^2)/|m| dc = 0 (virial kernel).  Python 3 +
mpmath; the averages are tools/ref_sphere.py's (imported), tanh-sinh at mp.dps = 30.  Run from
the repository root:

    nice -n 10 python3 tools/ref_uniaxial_sphere.py

It writes tests/data/uniaxial_sphere_reference.json.  lx by mpmath's findroot (secant, from the
bracket midpoint) on x = ln lx, the root checked by a sign change of J_t across x -+ 1e-20.
Outputs: lambda_x, nu = (1 - lx)/(lz - 1), sigma_zz = (lz/lx^2) J_a, and
S3 = <P2(cos theta~)> by quadrature of (3 lz^2 c^2/|m|^2 - 1)/2 over c (independent of the
closed form the library uses).  Inputs: the axial strain e1 as an IEEE double (for a reduced
stretch X: the double eps* X computed in Python float arithmetic).
"""
import json
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ref_sphere as rs  # noqa: E402

OUT = "tests/data/uniaxial_sphere_reference.json"

CASES = [
    ("paper_0.05_0.3", "reduced", 0.1),
    ("paper_0.05_0.3", "reduced", 0.5),
    ("paper_0.05_0.3", "reduced", 0.9),
    ("paper_0.05_0.3", "reduced", 0.99),
    ("paper_0.2_inf", "strain", 0.4),
    ("linear", "strain", 0.3),
    ("saenopy_mild", "strain", 0.2),
    ("saenopy_collagen", "strain", 0.1),
]


def main():
    mp.mp.dps = 30
    out = []
    for name, kind, v in CASES:
        law = rs.make(name)
        es = rs.LAWS[name][1][1] if rs.LAWS[name][0] is rs.paper else None
        e1 = es * v if kind == "reduced" else v
        ea = mp.mpf(e1)
        A = ea * (2 + ea)

        def jt(x):
            et = mp.expm1(x)
            return rs.inner(law, 1, (1 + ea) ** 2, mp.exp(2 * x), AB=(A, et * (2 + et)))[2]

        lo, hi = mp.mpf(-0.01), mp.mpf(0)
        while jt(lo) > 0:
            lo *= 2
        x = mp.findroot(jt, (lo, lo / 2 if jt(lo / 2) > 0 else lo * 0.9), solver="anderson")
        assert jt(x - mp.mpf("1e-20")) * jt(x + mp.mpf("1e-20")) < 0, (name, v)
        lx = mp.exp(x)
        r = rs.inner(law, 1, (1 + ea) ** 2, lx ** 2)
        lz = 1 + ea
        sig = lz / lx ** 2 * r[1]
        s3 = mp.quad(lambda c: (3 * lz ** 2 * c * c / (lz ** 2 * c * c + lx ** 2 * (1 - c * c)) - 1) / 2,
                     [0, 1])
        c = {"case": name, "input": kind, "value": repr(v), "e1": repr(e1),
             "lambda_x": rs.s(lx), "nu": rs.s(-mp.expm1(x) / ea), "sigma_zz": rs.s(sig),
             "s3": rs.s(s3)}
        c.update(rs.law_json(name))
        out.append(c)
        print(c, flush=True)
    with open(OUT, "w") as fh:
        json.dump({"source": "tools/ref_uniaxial_sphere.py (mpmath, dps 30)", "cases": out}, fh,
                  indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
