#!/usr/bin/env python3
"""High-precision references for 3D stretch thinning near the lock (docs/MODEL.md §12):
F = diag(lz, 1, lx), y held, the paper's law with a stiff buckled branch (eta >= 0.5,
eps* = 0.3), where the collapse stretch lies within 1e-4 of the lock or beyond every double.
Python 3 + mpmath.  Run from the repository root:

    nice -n 10 python3 tools/ref_held_near_lock.py [--only NAME ...] [--resume]

It writes tests/data/held_near_lock.json (``--resume`` keeps the records already there,
``--only`` computes the named records only; each takes minutes).

Inputs are IEEE doubles: the axial strain e1 = eps* X (Python float arithmetic), whose gap to the
lock delta = eps* - e1 is exact in double (Sterbenz) and is the parameter here; lz = 1 + eps* -
delta in mpmath.

Collapsed average (lx -> 0).  About the x axis, n = (c, s cos phi, s sin phi), at lx = 0
|m| = s L(phi), L^2 = 1 + (lz^2 - 1) sin^2 phi, and with p = pi/2 - phi

    I_x(lz, 0) = (2/pi) int_0^{pi/2} dp (1/L) int_0^1 T(s L - 1) sqrt(1 - s^2) ds.

Near the lock the tension's double pole sits just beyond the corner (p, s) = (0, 1), where the
gap eps* - e = delta + (lz - L) + L (1 - s), lz - L = (lz^2 - 1) sin^2 p/(lz + L), is formed
from its non-negative parts (no cancellation), and T = e eps*^2/gap^2.  The inner integral by
tanh-sinh on [0, 1/L] (buckled) and [1/L, 1] (taut) with geometric cuts toward s = 1 down to the
local gap; the outer one by tanh-sinh on [0, pi/2] with geometric cuts toward p = 0 down to
sqrt(delta)/10.  (The library integrates the same form in (p, t') = (pi/2 - phi, pi/2 - t),
s = cos t', by adaptive Gauss-Legendre panels: a different variable and rule.)  The collapse is
the root delta_c of I_x = 0 in y = ln delta (mpmath's findroot, Anderson, from a bracket);
when I_x is still negative at the largest double below the lock the record says so ("none").

Held points near the lock: lx from I_x(lz, lx) = 0 with the 3D average about the stretch axis z
(as tools/ref_uniaxial_held.py: outer phi by Gauss-Legendre, inner c by tanh-sinh), here with
the lock gap formed as delta + (lz^2 - |m|^2)/(lz + |m|) and geometric cuts toward c = 1.

The collapse is located at mp.dps = 15, then polished at 20 and recomputed at 24 (the secant
method from the located root); the collapsed average itself (records "ix0", the kernel's limit
at a vanishing lx) at 24, recomputed at 30; the held points at 20, recomputed at 24; the
agreeing digits recorded (asserted >= 14: the tests ask 1e-12).  Each evaluation is logged to
stderr; one record takes 10-90 minutes on a 2-core machine.
"""
import json
import math
import os
import sys

import mpmath as mp

OUT = "tests/data/held_near_lock.json"
ES = 0.3

# (name, kind, eta, X): kind "collapse" (X unused) or "point" (reduced stretch X)
RECORDS = [
    ("collapse_0.5", "collapse", 0.5, None),
    ("collapse_0.9", "collapse", 0.9, None),
    ("collapse_1.0", "collapse", 1.0, None),
    ("ix0_0.5_0.99999", "ix0", 0.5, 0.99999),
    ("ix0_0.9_0.9999999", "ix0", 0.9, 0.9999999),
    ("point_0.5_0.999", "point", 0.5, 0.999),
    ("point_0.9_0.999", "point", 0.9, 0.999),
    ("point_0.9_0.99999", "point", 0.9, 0.99999),
    ("point_0.9_0.9999999", "point", 0.9, 0.9999999),
]


def cuts_toward(lo, hi, end, smallest):
    """Geometric cuts in [lo, hi] toward `end` (lo or hi) down to the width `smallest`."""
    out = []
    w = (hi - lo) / 10
    while w > smallest / 10:
        out.append(hi - w if end == hi else lo + w)
        w /= 10
    return out


def tension(eta, e, gap, taut):
    if not taut:
        return eta * e
    es = mp.mpf(ES)
    return e * es * es / (gap * gap)


def ix0(eta, delta):
    """I_x(lz, 0) at lz = 1 + eps* - delta (module docs); each value is logged to stderr."""
    v = ix0_value(eta, delta)
    print(f"  ix0 eta {eta} dps {mp.mp.dps} delta {mp.nstr(delta, 17)}: {mp.nstr(v, 17)}",
          file=sys.stderr, flush=True)
    return v


def ix0_value(eta, delta):
    eta, delta, es = mp.mpf(eta), mp.mpf(delta), mp.mpf(ES)
    lz = 1 + es - delta
    big = lz * lz - 1

    def outer(p):
        sp2 = mp.sin(p) ** 2
        L = mp.sqrt(1 + big * (1 - sp2))
        lz_l = big * sp2 / (lz + L)
        sc = 1 / L

        def f(s, taut):
            gap = delta + lz_l + L * (1 - s)
            e = es - gap if taut else s * L - 1
            return tension(eta, e, gap, taut) * mp.sqrt(1 - s * s)

        v = mp.quad(lambda s: f(s, False), [0, sc])
        g1 = delta + lz_l
        pts = [sc] + cuts_toward(sc, mp.mpf(1), mp.mpf(1), g1 / L) + [mp.mpf(1)]
        v += mp.quad(lambda s: f(s, True), sorted(pts))
        return v / L

    pts = [mp.mpf(0)] + cuts_toward(mp.mpf(0), mp.pi / 2, mp.mpf(0), mp.sqrt(delta) / 10)
    pts = sorted(set(pts + [mp.pi / 4, mp.pi / 2]))
    return 2 / mp.pi * mp.quad(outer, pts)


def collapse(eta, start=None):
    """delta_c with I_x(delta_c) = 0, or None when I_x < 0 at the last double below eps*.

    Without `start` the root is bracketed by decades in y = ln delta and solved (Anderson); with
    `start` (the root found at a lower precision) the secant method polishes it in a few steps.
    """
    e_last = math.nextafter(ES, 0.0)  # the largest double strain below the lock
    d_last = mp.mpf(ES) - mp.mpf(e_last)
    if start is not None:
        if start == "none":
            return None, e_last, ix0(eta, d_last)
        y0 = mp.log(mp.mpf(start))
        y = mp.findroot(lambda y: ix0(eta, mp.exp(y)), (y0, y0 + mp.mpf("1e-9")), solver="secant")
        return mp.exp(y), e_last, None
    if ix0(eta, d_last) < 0:
        return None, e_last, ix0(eta, d_last)
    # Bracket in y = ln delta by decades.
    hi_y = mp.log(mp.mpf(ES) * mp.mpf("1e-2"))
    assert ix0(eta, mp.exp(hi_y)) < 0
    lo_y = hi_y
    while ix0(eta, mp.exp(lo_y)) < 0:
        hi_y = lo_y
        lo_y -= mp.log(10)
    y = mp.findroot(lambda y: ix0(eta, mp.exp(y)), (lo_y, hi_y), solver="anderson")
    return mp.exp(y), e_last, None


def inner_held(eta, ea, delta, et_big, which):
    """[J_a, J_t, fb] (virial) of the axisymmetric inner integral about z, transverse
    l_t^2 = 1 + et_big, with the lock gap delta + (lz^2 - |m|^2)/(lz + |m|)."""
    eta, es = mp.mpf(eta), mp.mpf(ES)
    A = ea * (2 + ea)
    B = et_big
    lz = 1 + ea
    c0 = mp.sqrt(-B / (A - B))

    def parts(c, taut):
        g = A * c * c + B * (1 - c * c)
        m = mp.sqrt(1 + g)
        e = g / (m + 1)
        gap = delta + (A - B) * (1 - c * c) / (lz + m)
        t = tension(eta, e, gap, taut)
        return t / m

    out = []
    g_top = delta
    pts_t = sorted(set([c0] + cuts_toward(c0, mp.mpf(1), mp.mpf(1), g_top / (A - B)) + [mp.mpf(1)]))
    lt2 = 1 + B
    pts_b = [mp.mpf(0), c0]
    if lt2 < mp.mpf("0.01") * (1 + A):
        pts_b = sorted(set(pts_b + cuts_toward(mp.mpf(0), c0, mp.mpf(0), mp.sqrt(lt2 / (1 + A)))))
    for w in which:
        if w == "ja":
            wt = lambda c: c * c
        else:
            wt = lambda c: 1 - c * c
        v = mp.quad(lambda c: parts(c, False) * wt(c), pts_b)
        v += mp.quad(lambda c: parts(c, True) * wt(c), pts_t)
        out.append(v)
    return out, c0


def held_averages(eta, ea, delta, x, which):
    Ex = mp.expm1(2 * x)
    k = 2 / mp.pi
    cache = {}

    def at(phi):
        key = (phi, tuple(which))
        if key not in cache:
            cache[key] = inner_held(eta, ea, delta, Ex * mp.sin(phi) ** 2, which)
        return cache[key]

    res = {}
    gl = dict(method="gauss-legendre")
    if "jt" in which:
        res["ix"] = k * mp.quad(lambda f: at(f)[0][which.index("jt")] * mp.sin(f) ** 2,
                                [0, mp.pi / 2], **gl)
        res["iy"] = k * mp.quad(lambda f: at(f)[0][which.index("jt")] * mp.cos(f) ** 2,
                                [0, mp.pi / 2], **gl)
    if "ja" in which:
        res["iz"] = k * mp.quad(lambda f: at(f)[0][which.index("ja")], [0, mp.pi / 2], **gl)
        # fb = <[e < 0]> = 1 - (2/pi) int (1 - c0(phi)) dphi
        res["fb"] = 1 - k * mp.quad(lambda f: 1 - at(f)[1], [0, mp.pi / 2], **gl)
    return res


def held_point(eta, X):
    e1 = ES * X
    ea = mp.mpf(e1)
    delta = mp.mpf(ES) - ea

    def ix(x):
        v = held_averages(eta, ea, delta, x, ["jt"])["ix"]
        print(f"  ix eta {eta} X {X} dps {mp.mp.dps} x {mp.nstr(x, 17)}: {mp.nstr(v, 17)}",
              file=sys.stderr, flush=True)
        return v

    dps = mp.mp.dps
    mp.mp.dps = 12
    lo = mp.mpf(-0.05)
    while ix(lo) > 0:
        lo *= 2
    x0 = mp.findroot(ix, (lo, lo / 2), solver="anderson")
    mp.mp.dps = dps
    x = mp.findroot(ix, (mp.mpf(x0), mp.mpf(x0) * (1 + mp.mpf("1e-9"))), solver="secant")
    d = mp.mpf(10) ** (-dps + 8)
    assert ix(x - d) * ix(x + d) < 0, (eta, X)
    r = held_averages(eta, ea, delta, x, ["ja", "jt"])
    lz, lx = 1 + ea, mp.exp(x)
    return e1, {"lambda_x": lx, "nu": -mp.expm1(x) / ea, "sigma_zz": lz * r["iz"] / lx,
                "sigma_yy": r["iy"] / (lz * lx), "fb": r["fb"]}


def s(x):
    return mp.nstr(x, 25, strip_zeros=False)


def compute(name, kind, eta, X):
    rec = {"name": name, "kind": kind, "eta": eta, "eps_star": ES}
    res = []
    # The held points (a 3D root) at 20 digits checked at 24 (the gap is formed exactly, so 20
    # digits leave the 1e-12 of the tests far behind); the collapse at 20 checked at 24.
    start = None
    if kind == "collapse":
        # Located at 15 digits (each evaluation of the collapsed average costs ~20 s), then
        # polished by the secant method at 20 and 24 digits.
        mp.mp.dps = 15
        d, _, _ = collapse(eta)
        start = "none" if d is None else mp.nstr(d, 15)
    for dps in {"point": (20, 24), "ix0": (24, 30)}.get(kind, (20, 24)):
        mp.mp.dps = dps
        if kind == "collapse":
            d, e_last, v = collapse(eta, start)
            if d is None:
                res.append({"ix0_at_last_double": v})
                rec["e_last"] = repr(e_last)
            else:
                res.append({"delta_c": d, "lz_c": 1 + mp.mpf(ES) - d,
                            "reduced_c": (mp.mpf(ES) - d) / mp.mpf(ES)})
        elif kind == "ix0":
            e1 = ES * X
            rec["X"] = X
            rec["e1"] = repr(e1)
            res.append({"ix0": ix0(eta, mp.mpf(ES) - mp.mpf(e1))})
        else:
            e1, vals = held_point(eta, X)
            rec["X"] = X
            rec["e1"] = repr(e1)
            res.append(vals)
    lo, hi = res
    digits = min(float(-mp.log10(abs(hi[k] / lo[k] - 1) + mp.mpf(10) ** -40)) for k in lo)
    assert digits >= 14, (name, digits)
    rec["dps"] = {"point": 20, "ix0": 24}.get(kind, 20)
    rec.update({k: s(v) for k, v in lo.items()})
    rec["digits"] = round(digits, 1)
    return rec


def main():
    args = sys.argv[1:]
    if "-h" in args or "--help" in args:
        print(__doc__)
        print("records:", " ".join(r[0] for r in RECORDS))
        return
    only = None
    if "--only" in args:
        only = [a for a in args[args.index("--only") + 1:] if not a.startswith("--")]
    out = []
    if ("--resume" in args or only) and os.path.exists(OUT):
        with open(OUT) as fh:
            out = json.load(fh)["records"]
    done = {r["name"] for r in out}
    for name, kind, eta, X in RECORDS:
        if only is not None and name not in only:
            continue
        if only is None and name in done:
            continue
        rec = compute(name, kind, eta, X)
        print(json.dumps(rec), flush=True)
        # Re-read, so that parallel --only runs do not overwrite each other.
        cur = []
        if os.path.exists(OUT):
            with open(OUT) as fh:
                cur = json.load(fh)["records"]
        cur = [r for r in cur if r["name"] != name] + [rec]
        order = [r[0] for r in RECORDS]
        cur.sort(key=lambda r: order.index(r["name"]))
        with open(OUT, "w") as fh:
            json.dump({"source": "tools/ref_held_near_lock.py (mpmath; each record's dps, checked at a higher one)",
                       "records": cur}, fh, indent=1)
            fh.write("\n")


if __name__ == "__main__":
    main()
