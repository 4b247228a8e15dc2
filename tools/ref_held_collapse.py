#!/usr/bin/env python3
"""High-precision reference values of the collapse stretch of 3D stretch thinning
(docs/MODEL.md §12): F = diag(lz, 1, lx) with y held, lx from I_x = <T(e) n_x^2/|m|> = 0 (virial
kernel).  Python 3 + mpmath; the laws are tools/ref_sphere.py's (imported).  Run from the
repository root:

    nice -n 10 python3 tools/ref_held_collapse.py

It writes tests/data/held_collapse.json (``--resume`` keeps the cases already there).  The
paper's law at eta = 0.5, eps* = 0.3 is not a case: its collapse, if any, lies within 1e-4 of
the lock (the limit diverges there only logarithmically), where neither quadrature resolves it.

As lx -> 0 the virial average I_x has a finite limit (its integrand T n_x^2/|m| has an
integrable 1/|m| point singularity on the sphere at the x axis).  About the x axis,
n = (n_x, n_y, n_z) = (c, s cos phi, s sin phi), s = sqrt(1 - c^2), and at lx = 0
|m| = s L(phi), L(phi)^2 = cos^2 phi + lz^2 sin^2 phi; with c dc = -s ds,

    I_x(lz, 0) = (2/pi) int_0^{pi/2} dphi (1/L) int_0^1 T(s L - 1) sqrt(1 - s^2) ds,

the inner integral split at the crossover s = 1/L (buckled below, taut above).  The collapse
stretch lz_c is the root of I_x(lz_c, 0) = 0: beyond it no lx > 0 balances the normal stress.
For linear fibers (T = e) the inner integral is L/3 - pi/4 and the phi average is Gauss's
arithmetic-geometric mean: I_x(lz, 0) = 1/3 - pi/(4 AGM(1, lz)), so AGM(1, lz_c) = 3 pi/4; the
script checks the quadrature against that closed form.

Independent check of the limit itself (a different parametrization): for the first case, the
full 3D average of tools/ref_uniaxial_held.py (about the z axis, lx > 0) at lz = lz_c and
lx = 1e-6, 2e-6, extrapolated linearly to lx = 0, must vanish.

mp.dps = 30 (the tests ask 1e-13); each root is recomputed at mp.dps = 40 and the agreeing
digits recorded (asserted >= 25).
"""
import json
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ref_sphere as rs  # noqa: E402

OUT = "tests/data/held_collapse.json"

# (name, law constructor, arguments, the law's JSON for the test)
CASES = [
    ("paper_0.05_0.3", rs.paper, (0.05, 0.3), {"law": "paper", "eta": 0.05, "eps_star": 0.3}),
    ("paper_0.01_0.3", rs.paper, (0.01, 0.3), {"law": "paper", "eta": 0.01, "eps_star": 0.3}),
    ("paper_0.2_inf", rs.paper, (0.2, None), {"law": "paper", "eta": 0.2, "eps_star": None}),
    ("linear", rs.paper, (1.0, None), {"law": "linear"}),
    ("saenopy_mild", rs.saenopy, (2.0, 0.05, 0.1, 0.2),
     {"law": "saenopy", "k": 2.0, "d0": 0.05, "lambda_s": 0.1, "ds": 0.2}),
]


def ix0(law, lz):
    """I_x(lz, lx = 0) by the (s, phi) form of the module docs (tanh-sinh)."""
    def inner(phi):
        L = mp.sqrt(1 + (lz ** 2 - 1) * mp.sin(phi) ** 2)  # >= 1

        def f(s, taut):
            return law["T"](s * L - 1, taut) * mp.sqrt(max(1 - s * s, 0))

        sc = min(1 / L, mp.mpf(1))
        v = mp.quad(lambda s: f(s, False), [0, sc])
        if sc < 1:
            pts = [sc, 1]
            kink = law.get("kink")
            if kink is not None and sc < (1 + kink) / L < 1:
                pts = [sc, (1 + kink) / L, 1]
            v += mp.quad(lambda s: f(s, True), pts)
        return v / L

    return 2 / mp.pi * mp.quad(inner, [0, mp.pi / 4, mp.pi / 2])


def collapse(law, lock, start=None):
    """The root of ix0: a bracket by bisection at 15 digits, then Anderson at the working
    precision (or the secant from a given start)."""
    if start is not None:
        return mp.findroot(lambda z: ix0(law, z), (start, start * (1 + mp.mpf("1e-12"))),
                           solver="secant")
    dps = mp.mp.dps
    mp.mp.dps = 15
    lo = mp.mpf(1) + mp.mpf("1e-6")
    hi = (1 + lock) * (1 - mp.mpf("1e-9")) if lock else mp.mpf(2)
    while lock is None and ix0(law, hi) < 0:
        hi *= 2
    assert ix0(law, lo) < 0 < ix0(law, hi)
    for _ in range(30):
        mid = (lo + hi) / 2
        if ix0(law, mid) < 0:
            lo = mid
        else:
            hi = mid
        if hi - lo < mp.mpf("1e-4"):
            break
    mp.mp.dps = dps
    return mp.findroot(lambda z: ix0(law, z), (mp.mpf(lo), mp.mpf(hi)), solver="anderson")


def main():
    # --resume keeps the cases already in the file (each costs minutes at 30 and 40 digits).
    out = []
    if "--resume" in sys.argv and os.path.exists(OUT):
        with open(OUT) as fh:
            out = json.load(fh)["cases"]
    done = {c["case"] for c in out}
    for i, (name, make, args, law_json) in enumerate(CASES):
        if name in done:
            continue
        law = make(*args)
        lock = law["lock"]
        mp.mp.dps = 30
        lzc = collapse(law, lock)
        mp.mp.dps = 40
        hi = collapse(make(*args), lock, start=lzc)
        digits = float(-mp.log10(abs(hi / lzc - 1) + mp.mpf(10) ** -45))
        assert digits >= 25, (name, digits)
        mp.mp.dps = 30
        c = {"case": name, "lz_c": rs.s(lzc), "digits": digits}
        if lock is not None:
            c["reduced_c"] = rs.s((lzc - 1) / lock)
        if name == "linear":
            agm = mp.findroot(lambda z: mp.agm(1, z) - 3 * mp.pi / 4, lzc)
            c["agm_lz_c"] = rs.s(agm)
            assert abs(agm / lzc - 1) < mp.mpf("1e-25"), (agm, lzc)
        c.update(law_json)
        out.append(c)
        print(c, flush=True)
        write(out)
    # The limit by the 3D average about z (tools/ref_uniaxial_held.py) at lx = 1e-6, 2e-6,
    # extrapolated linearly to lx = 0, at the first case's collapse stretch: it must vanish.
    import ref_uniaxial_held as rh
    mp.mp.dps = 20
    law = CASES[0][1](*CASES[0][2])
    ea = mp.mpf(out[0]["lz_c"]) - 1
    f1 = rh.ix_only(law, ea, mp.log(mp.mpf("1e-6")))
    f2 = rh.ix_only(law, ea, mp.log(mp.mpf("2e-6")))
    out[0]["check_3d_ix_at_1e-6"] = rs.s(f1)
    out[0]["check_3d_extrapolated_ix"] = rs.s(2 * f1 - f2)
    print(out[0], flush=True)
    assert abs(2 * f1 - f2) < mp.mpf("1e-3") * abs(f1 - f2), (f1, f2)
    write(out)


def write(out):
    with open(OUT, "w") as fh:
        json.dump({"source": "tools/ref_held_collapse.py (mpmath, dps 30, checked at 40)",
                   "cases": out}, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
