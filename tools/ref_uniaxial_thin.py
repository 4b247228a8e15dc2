#!/usr/bin/env python3
"""High-precision references for traction-free 3D uniaxial stretch near the lock, where the
lateral stretch lx falls below 1e-12 (docs/MODEL.md §11, "The 3D lock": lx ~ delta^gamma,
gamma = 2 eps*^3/(eta (1 + eps*)^2), delta = eps* - e1).  F = diag(lz, lx, lx), lx from the
traction-free sides J_t(lz, lx) = int_0^1 T(e) (1 - c^2)/|m| dc = 0 (virial kernel, the paper's
law).  Python 3 + mpmath.  Run from the repository root:

    nice -n 10 python3 tools/ref_uniaxial_thin.py [--only NAME ...]

It writes tests/data/uniaxial_thin_reference.json.

Method (independent of the kernel's, which integrates in c and continues the buckled branch in
closed form):
  * c = a sinh(t), a = lx/k, k = sqrt(lz^2 - lx^2), so that |m| = lx cosh(t) and dc/|m| = dt/k:
    the layer of width lx/lz at c = 0 becomes the interval [0, asinh(1/a)] of length about
    ln(2 lz/lx); cuts at the crossover (lx cosh t = 1) and at every unit of t (as
    tools/ref_sphere.py's axi_thin);
  * the lock: the gap eps* - e = delta + (lz^2 - lx^2)(1 - c^2)/(lz + |m|) from its exact parts
    (the input strain e1 is an IEEE double, delta = eps* - e1 exact in double and in mpmath),
    and geometric cuts toward t_max (c = 1) down to a tenth of the layer width delta/lz;
  * tanh-sinh (mp.quad) on every piece;
  * lx from J_t = 0 in x = ln lx: bracketed by decades, then mpmath's findroot (Anderson); the
    root checked by a sign change of J_t across x -+ 1e-(dps-8).
Outputs: lambda_x, ln_lambda_x, nu = (1 - lx)/(lz - 1), sigma_zz = lz J_a/lx^2 (Cauchy),
s3 = <P2(cos theta~)> = 1 - (3/2) <sin^2 theta~> with sin^2 theta~ = lx^2 (1 - c^2)/|m|^2
integrated in t (no cancellation), fb = a sinh(t0) (the buckled fraction: c below the
crossover).

At mp.dps = 30, recomputed at 36 (a gap below 1e-12: 40 and 46); the agreeing digits are
recorded (asserted >= 14).
"""
import json
import os
import sys

import mpmath as mp

OUT = "tests/data/uniaxial_thin_reference.json"
ES = 0.3

# (name, eta, k): reduced stretch X = 1 - 10^-k, the axial strain the double eps* X
RECORDS = [
    ("paper_0.01_k6", 0.01, 6),
    ("paper_0.01_k10", 0.01, 10),
    ("paper_0.01_k14", 0.01, 14),
    ("paper_0.05_k14", 0.05, 14),
]


def averages(eta, delta, x, which=("jt",)):
    """{J_a, J_t, s3, fb} at lz = 1 + eps* - delta, lx = exp(x)."""
    eta, es = mp.mpf(eta), mp.mpf(ES)
    lz, lx = 1 + es - delta, mp.exp(x)
    k2 = lz * lz - lx * lx
    k = mp.sqrt(k2)
    a = lx / k
    tmax = mp.asinh(1 / a)
    t0 = mp.acosh(1 / lx)
    pts = set([mp.mpf(j) for j in range(int(tmax) + 1)] + [t0, tmax])
    # The lock layer at c = 1 (t = tmax): width about delta/lz in t.
    w = (tmax - t0) / 10
    while w > delta / lz / 100:
        pts.add(tmax - w)
        w /= 10
    pts = sorted(p for p in pts if p <= tmax)

    def T(t):
        c = a * mp.sinh(t)
        m = lx * mp.cosh(t)
        if t <= t0:
            return eta * (m - 1), c
        one_c2 = 1 - c * c
        gap = delta + k2 * one_c2 / (lz + m)
        e = es - gap
        return e * es * es / (gap * gap), c

    out = {}
    if "jt" in which:
        out["jt"] = mp.quad(lambda t: (lambda v: v[0] * (1 - v[1] ** 2))(T(t)), pts) / k
    if "ja" in which:
        out["ja"] = mp.quad(lambda t: (lambda v: v[0] * v[1] ** 2)(T(t)), pts) / k
        # <sin^2 theta~> = int_0^1 lx^2 (1 - c^2)/|m|^2 dc = int lx^2 (1 - c^2)/(k |m|) dt.
        sin2 = mp.quad(lambda t: lx * (1 - (a * mp.sinh(t)) ** 2) / (k * mp.cosh(t)), pts)
        out["s3"] = 1 - mp.mpf(3) / 2 * sin2
        out["fb"] = a * mp.sinh(t0)
    return out


def point(eta, X):
    e1 = ES * X
    delta = mp.mpf(ES) - mp.mpf(e1)

    def jt(x):
        return averages(eta, delta, x)["jt"]

    hi = mp.log(mp.mpf("1e-3"))
    assert jt(hi) > 0, (eta, X)
    lo = hi - mp.log(10)
    while jt(lo) > 0:
        hi = lo
        lo -= mp.log(10)
    x = mp.findroot(jt, (lo, hi), solver="anderson")
    # 1 - c^2 near c = 1 carries an absolute rounding 10^-dps, relative 10^-dps/delta to the
    # gap: the root is known to about that in x.
    d = max(mp.mpf(10) ** (8 - mp.mp.dps), mp.mpf(10) ** (2 - mp.mp.dps) / delta)
    assert jt(x - d) < 0 < jt(x + d), (eta, X, d)
    r = averages(eta, delta, x, ("ja",))
    lz, lx = 1 + mp.mpf(ES) - delta, mp.exp(x)
    return e1, {"lambda_x": lx, "ln_lambda_x": x, "nu": -mp.expm1(x) / (lz - 1),
                "sigma_zz": lz * r["ja"] / lx ** 2, "s3": r["s3"], "fb": r["fb"]}


def s(x):
    return mp.nstr(x, 25, strip_zeros=False)


def compute(name, eta, k):
    X = 1 - 10.0 ** -k
    res = []
    # 30 digits checked at 36; a gap below 1e-12 costs its digits near c = 1 (the rounding of
    # 1 - c^2): 40 checked at 46.
    precisions = (30, 36) if ES * 10.0 ** -k >= 1e-12 else (40, 46)
    for dps in precisions:
        mp.mp.dps = dps
        e1, vals = point(eta, X)
        res.append(vals)
    lo, hi = res
    digits = min(float(-mp.log10(abs(hi[q] / lo[q] - 1) + mp.mpf(10) ** -40)) for q in lo)
    assert digits >= 14, (name, digits)
    rec = {"name": name, "law": "paper", "eta": eta, "eps_star": ES, "input": "reduced",
           "value": repr(X), "e1": repr(e1), "dps": precisions[0]}
    rec.update({q: s(v) for q, v in lo.items()})
    rec["digits"] = round(digits, 1)
    return rec


def main():
    args = sys.argv[1:]
    if "-h" in args or "--help" in args:
        print(__doc__)
        print("records:", " ".join(r[0] for r in RECORDS))
        return
    only = args[args.index("--only") + 1:] if "--only" in args else None
    for name, eta, k in RECORDS:
        if only is not None and name not in only:
            continue
        rec = compute(name, eta, k)
        print(json.dumps(rec), flush=True)
        cur = []
        if os.path.exists(OUT):
            with open(OUT) as fh:
                cur = json.load(fh)["records"]
        cur = [r for r in cur if r["name"] != name] + [rec]
        order = [r[0] for r in RECORDS]
        cur.sort(key=lambda r: order.index(r["name"]))
        with open(OUT, "w") as fh:
            json.dump({"source": "tools/ref_uniaxial_thin.py (mpmath, each record's dps, checked 6 digits higher)",
                       "records": cur}, fh, indent=1)
            fh.write("\n")


if __name__ == "__main__":
    main()
