#!/usr/bin/env python3
"""High-precision reference values for the orientation averages over the sphere (3D) and for
saenopy's semi-affine fiber law in 2D and 3D.  Python 3 + mpmath only.  Run from the repository
root:

    nice -n 10 python3 tools/ref_sphere.py

It writes tests/data/sphere_reference.json (``--only-general`` recomputes the general cases of
an existing file, ``--only-stretches`` the cases given by stretches with a tiny one, method in
``thin``; ``--only-lock [k ...]`` the general cases with a transverse lock, GENERAL_LOCK,
integrated about the lock axis by sphere_about_lock).  Deterministic (no randomness, no timing in the file).

Model (docs/MODEL.md, "Three dimensions")
-----------------------------------------
Fiber directions n isotropic on the unit sphere (3D) or circle (2D); principal stretches l_i
(inputs: the strains e_i = l_i - 1 as IEEE doubles, taken exactly with mpf(float));
m = F n, |m|^2 = sum l_i^2 n_i^2, fiber strain e = |m| - 1.  Averages:
    W = <U(e)>,  I_i = <T(e) n_i^2 / |m|^p>  (p = 1 virial, p = 2 unit),  fb = <[e < 0]>.
3D: <.> = (1/4 pi) int dOmega; 2D: <.> = (2/pi) int_0^{pi/2} da.

Laws:
  paper(eta, eps*):  T = eta e (e < 0),  e/(1 - e/eps*)^2 (0 <= e < eps*);
                     U = eta e^2/2,  eps*^2 (u/(1-u) + ln(1-u)), u = e/eps*.
  saenopy(k, d0, lambda_s, ds): transcribed from saenopy/materials.py,
      SemiAffineFiberMaterial.force and .energy (rgerum/saenopy):
        e < 0:            T = k d0 exp(e/d0) - d0 k,
                          U = k d0^2 exp(e/d0) - k d0 e - k d0^2
        0 <= e < ls:      T = k e,  U = k e^2/2
        e >= ls:          T = k ls - ds k + ds k exp((e - ls)/ds)
                          U = -ls^2 k/2 + ds k ls - ds^2 k + ds^2 k exp((e - ls)/ds) - ds k e + ls k e

Method
------
Axisymmetric (l_b = l_c): c = cos(theta) from the axis, <.> = int_0^1 dc,
|m|^2 = l_a^2 c^2 + l_t^2 (1 - c^2).  mpmath's tanh-sinh quadrature (mp.quad) on the pieces
between the breakpoints 0, the crossover cone c0 (|m| = 1), the cone where e = lambda_s
(saenopy), 1, with extra geometric cuts 1 - (1 - c_top) 10^-j toward c = 1 near the lock and
10^-j toward c = 0 for a small transverse stretch.  General (three distinct stretches): about
the axis a whose l_a^2 - 1 differs in sign from the other two, n = (c, s cos phi, s sin phi),
l_phi^2 = l_b^2 cos^2 phi + l_c^2 sin^2 phi; the outer integral over phi in [0, pi/2] by mp.quad
with Gauss-Legendre (method='gauss-legendre'), each integrand value an inner tanh-sinh
integral.  2D: int over a in [0, pi/2], m = (l1 cos a, l2 sin a), split at the crossover and
the lambda_s angle.

A general deformation gradient F: C = F^T F by mpmath at the working precision, its eigen-
decomposition (mp.eigsy), S = Q diag(I_i) Q^T, P = F S, sigma = P F^T / det F.

Primary run mp.dps = 30; validation at mp.dps = 40 (2D and axisymmetric cases) with
Gauss-Legendre instead of tanh-sinh: the file records the number of agreeing digits per case
("digits"); the script asserts >= 20.
"""
import json
import mpmath as mp

OUT = "tests/data/sphere_reference.json"


def paper(eta, es):
    eta = mp.mpf(eta)
    es = None if es is None else mp.mpf(es)

    def T(e, taut):
        if not taut:
            return eta * e
        if es is None:
            return e
        return e / (1 - e / es) ** 2

    def U(e):
        if e < 0:
            return eta * e * e / 2
        if es is None:
            return e * e / 2
        u = e / es
        return es ** 2 * (u / (1 - u) + mp.log(1 - u))

    return {"T": T, "U": U, "kink": None, "lock": es}


def saenopy(k, d0, ls, ds):
    k = mp.mpf(k)
    d0 = None if d0 is None else mp.mpf(d0)
    ls = None if ls is None else mp.mpf(ls)
    ds = None if ds is None else mp.mpf(ds)

    def T(e, taut):
        if not taut:
            if d0 is None:
                return k * e
            return k * d0 * mp.exp(e / d0) - d0 * k
        if ls is not None and e >= ls:
            return k * ls - ds * k + ds * k * mp.exp((e - ls) / ds)
        return k * e

    def U(e):
        if e < 0 and d0 is not None:
            return k * d0 ** 2 * mp.exp(e / d0) - k * d0 * e - k * d0 ** 2
        if ls is not None and e >= ls:
            return (-ls ** 2 * k / 2 + ds * k * ls - ds ** 2 * k
                    + ds ** 2 * k * mp.exp((e - ls) / ds) - ds * k * e + ls * k * e)
        return k * e * e / 2

    return {"T": T, "U": U, "kink": ls if (ls is not None and ls > 0) else None, "lock": None}


def quad(f, pts, gl):
    if gl:
        return mp.quad(f, pts, method="gauss-legendre")
    return mp.quad(f, pts)


def cuts(lo, hi, toward_hi, n):
    """Geometric cuts inside [lo, hi] toward one end."""
    out = []
    L = hi - lo
    for j in range(1, n + 1):
        d = L * mp.mpf(10) ** (-j)
        out.append(hi - d if toward_hi else lo + d)
    return out


def inner(law, p, la2, lt2, gl=False, AB=None):
    """[W, J_a, J_t, fb] of the axisymmetric integral over c in [0, 1] (AB: the exact
    l_a^2 - 1, l_t^2 - 1 when the strains are tiny)."""
    A, B = AB if AB else (la2 - 1, lt2 - 1)
    pts = [mp.mpf(0)]
    c0 = None
    if A >= 0 and B >= 0:
        is_taut, fb = (lambda c: True), mp.mpf(0)
    elif A <= 0 and B <= 0:
        is_taut, fb = (lambda c: False), mp.mpf(1)
    else:
        c0 = mp.sqrt(-B / (A - B))
        if A > 0:
            is_taut, fb = (lambda c: c > c0), c0
        else:
            is_taut, fb = (lambda c: c < c0), 1 - c0
    mids = []
    if c0 is not None:
        mids.append(c0)
    if law["kink"] is not None:
        S = (1 + law["kink"]) ** 2 - 1
        lo, hi = min(A, B), max(A, B)
        if lo < S < hi:
            cs = mp.sqrt((S - B) / (A - B))
            if 0 < cs < 1:
                mids.append(cs)
    mids.sort()
    pts += mids
    # Layers: the lock pole near the end of largest strain, the branch point near c = 0 for
    # a small transverse stretch.
    extra = []
    if law["lock"] is not None:
        top = mp.sqrt(max(la2, lt2)) - 1
        gap = (law["lock"] - top) / law["lock"]
        if gap < mp.mpf("0.1"):
            n = int(mp.ceil(-mp.log10(gap))) + 2
            if la2 >= lt2:
                extra += cuts(pts[-1], mp.mpf(1), True, n)
            else:
                extra += cuts(mp.mpf(0), pts[1] if len(pts) > 1 else mp.mpf(1), False, n)
    if lt2 < mp.mpf("0.01") * la2:
        r = mp.sqrt(lt2 / la2)
        n = int(mp.ceil(-mp.log10(r))) + 2
        extra += cuts(mp.mpf(0), pts[1] if len(pts) > 1 else mp.mpf(1), False, n)
    pts = sorted(set(pts + extra + [mp.mpf(1)]))

    memo = {}  # the three quadratures below share their nodes

    def parts(c):
        if c in memo:
            return memo[c]
        g = A * c * c + B * (1 - c * c)  # |m|^2 - 1 without cancellation
        m = mp.sqrt(1 + g)
        e = g / (m + 1)
        t = law["T"](e, is_taut(c))
        memo[c] = (law["U"](e), t / m ** p, m)
        return memo[c]

    W = quad(lambda c: parts(c)[0], pts, gl)
    Ja = quad(lambda c: parts(c)[1] * c * c, pts, gl)
    Jt = quad(lambda c: parts(c)[1] * (1 - c * c), pts, gl)
    return [W, Ja, Jt, fb]


def sphere(law, p, strains, gl=False):
    """[W, I_1, I_2, I_3, fb] for principal strains (any order)."""
    l2 = [(1 + mp.mpf(e)) ** 2 for e in strains]
    E = [x - 1 for x in l2]
    if E[1] == E[2]:
        ax = 0
    elif E[0] == E[2]:
        ax = 1
    elif E[0] == E[1]:
        ax = 2
    else:
        pos = [i for i in range(3) if E[i] > 0]
        neg = [i for i in range(3) if E[i] < 0]
        if len(pos) == 1 and neg:
            ax = pos[0]
        elif len(neg) == 1 and pos:
            ax = neg[0]
        else:
            ax = max(range(3), key=lambda i: E[i])
    b, c = [i for i in range(3) if i != ax]
    out = [None] * 5
    if E[b] == E[c]:
        W, Ja, Jt, fb = inner(law, p, l2[ax], l2[b], gl)
        out[0], out[4] = W, fb
        I = [None] * 3
        I[ax], I[b], I[c] = Ja, Jt / 2, Jt / 2
        return [W] + I + [fb]
    cache = {}

    def at(phi):
        key = phi
        if key not in cache:
            lt2 = l2[b] * mp.cos(phi) ** 2 + l2[c] * mp.sin(phi) ** 2
            cache[key] = inner(law, p, l2[ax], lt2, gl)
        return cache[key]

    twopi = 2 / mp.pi
    rng = [0, mp.pi / 2]
    # The kink cone (saenopy's lambda_s) opens at the phi where l_phi has the kink strain: the
    # outer integrand is not smooth there, so it is a breakpoint.
    if law["kink"] is not None:
        S = (1 + law["kink"]) ** 2 - 1
        if min(E[b], E[c]) < S < max(E[b], E[c]):
            rng = [0, mp.acos(mp.sqrt((S - E[c]) / (E[b] - E[c]))), mp.pi / 2]
    W = twopi * mp.quad(lambda f: at(f)[0], rng, method="gauss-legendre")
    Ia = twopi * mp.quad(lambda f: at(f)[1], rng, method="gauss-legendre")
    Ib = twopi * mp.quad(lambda f: at(f)[2] * mp.cos(f) ** 2, rng, method="gauss-legendre")
    Ic = twopi * mp.quad(lambda f: at(f)[2] * mp.sin(f) ** 2, rng, method="gauss-legendre")
    fb = twopi * mp.quad(lambda f: at(f)[3], rng, method="gauss-legendre")
    I = [None] * 3
    I[ax], I[b], I[c] = Ia, Ib, Ic
    return [W] + I + [fb]


def circle(law, p, strains, gl=False):
    """[W, I_1, I_2, fb] over the circle, 2D (I_i = (2/pi) int T n_i^2/|m|^p da)."""
    e1, e2 = [mp.mpf(e) for e in strains]
    swap = e1 < e2
    if swap:
        e1, e2 = e2, e1
    l1, l2 = 1 + e1, 1 + e2
    A, B = e1 * (2 + e1), e2 * (2 + e2)
    pts = [mp.mpf(0)]
    if A > 0 and B < 0:
        a0 = mp.atan2(mp.sqrt(A), mp.sqrt(-B))
    elif A <= 0:
        a0 = mp.mpf(0)
    else:
        a0 = mp.pi / 2
    if law["kink"] is not None:
        S = (1 + law["kink"]) ** 2 - 1
        if B < S < A:
            a_s = mp.atan2(mp.sqrt(A - S), mp.sqrt(S - B))
            if a_s < a0:
                pts.append(a_s)
    if 0 < a0 < mp.pi / 2:
        pts.append(a0)
    pts.append(mp.pi / 2)

    def parts(a):
        g = A * mp.cos(a) ** 2 + B * mp.sin(a) ** 2
        m = mp.sqrt(1 + g)
        e = g / (m + 1)
        t = law["T"](e, a < a0)
        return law["U"](e), t / m ** p

    k = 2 / mp.pi
    W = k * quad(lambda a: parts(a)[0], pts, gl)
    I1 = k * quad(lambda a: parts(a)[1] * mp.cos(a) ** 2, pts, gl)
    I2 = k * quad(lambda a: parts(a)[1] * mp.sin(a) ** 2, pts, gl)
    fb = 1 - 2 * a0 / mp.pi
    if swap:
        I1, I2 = I2, I1
    return [W, I1, I2, fb]


def digits(a, b):
    d = 99
    for x, y in zip(a, b):
        if x == y:
            continue
        s = abs(y) if y != 0 else mp.mpf(1)
        d = min(d, float(-mp.log10(abs(x - y) / s)))
    return d


def s(x):
    return mp.nstr(x, 25, strip_zeros=False)


LAWS = {
    "paper_0.05_0.3": (paper, (0.05, 0.3)),
    "paper_0.2_inf": (paper, (0.2, None)),
    "linear": (paper, (1.0, None)),
    "saenopy_collagen": (saenopy, (1645.0, 0.0008, 0.0075, 0.033)),
    "saenopy_mild": (saenopy, (2.0, 0.05, 0.1, 0.2)),
    "saenopy_nobuckle": (saenopy, (1.0, None, 0.0, 0.5)),
}

AXI = [
    ("paper_0.05_0.3", 0.1, -0.05),
    ("paper_0.05_0.3", 0.25, -0.3),
    ("paper_0.05_0.3", 0.3 * (1 - 1e-6), -0.5),
    ("paper_0.05_0.3", 0.3 * (1 - 1e-3), -0.9),
    ("paper_0.05_0.3", -0.2, 0.15),
    ("paper_0.05_0.3", 0.2, 0.1),
    ("paper_0.05_0.3", -0.2, -0.1),
    ("paper_0.05_0.3", 1e-9, -3e-10),
    ("paper_0.2_inf", 2.0, -0.4),
    ("paper_0.2_inf", 0.5, -0.999),
    ("linear", 0.3, -0.1),
    ("saenopy_collagen", 0.05, -0.02),
    ("saenopy_collagen", 0.2, -0.1),
    ("saenopy_collagen", -0.05, 0.01),
    ("saenopy_mild", 0.3, -0.15),
    ("saenopy_nobuckle", 0.4, -0.2),
]

GENERAL = [
    ("paper_0.05_0.3", (0.15, -0.05, -0.2)),
    ("paper_0.05_0.3", (0.2, 0.1, -0.3)),
    ("paper_0.2_inf", (0.5, 0.1, -0.3)),
    ("saenopy_collagen", (0.1, -0.02, -0.05)),
    ("saenopy_mild", (0.25, 0.05, -0.2)),
]

F_CASES = [
    ("paper_0.2_0.5", (paper, (0.2, 0.5)),
     [[1.1, 0.2, 0.05], [0.0, 0.95, 0.1], [0.03, 0.0, 1.02]]),
    ("saenopy_collagen", LAWS["saenopy_collagen"],
     [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
    ("paper_0.2_0.5", (paper, (0.2, 0.5)), [[1.05, 0.3], [0.02, 0.9]]),
    ("saenopy_mild", LAWS["saenopy_mild"], [[1.0, 0.25], [0.0, 1.0]]),
]

CIRCLE = [
    ("saenopy_collagen", (0.05, -0.02)),
    ("saenopy_collagen", (0.2, -0.1)),
    ("saenopy_collagen", (-0.05, 0.01)),
    ("saenopy_mild", (0.3, -0.15)),
    ("saenopy_nobuckle", (0.4, -0.2)),
    ("saenopy_mild", (1e-9, -3e-10)),
]


def make(name):
    f, args = LAWS[name]
    return f(*args)


def law_json(name, spec=None):
    f, args = spec if spec else LAWS[name]
    if f is paper:
        return {"law": "paper", "eta": args[0], "eps_star": "inf" if args[1] is None else args[1]}
    return {"law": "saenopy", "k": args[0], "d0": args[1], "lambda_s": args[2], "ds": args[3]}


def only_general():
    """Recompute the 'general' cases of an existing file (after a change of their method)."""
    with open(OUT) as fh:
        data = json.load(fh)
    mp.mp.dps = 30
    out = []
    for c in data["cases"]:
        if c["kind"] != "general":
            out.append(c)
    for name, st in GENERAL:
        law = make(name)
        r = sphere(law, 1, st)
        c = {"kind": "general", "kernel": "virial", "strains": [repr(x) for x in st],
             "energy": s(r[0]), "i": [s(x) for x in r[1:4]], "fb": s(r[4])}
        c.update(law_json(name))
        out.append(c)
        print(c, flush=True)
    data["cases"] = out
    with open(OUT, "w") as fh:
        json.dump(data, fh, indent=1)
        fh.write("\n")


def main():
    cases = []
    for kernel, p in (("virial", 1), ("unit", 2)):
        for name, ea, et in AXI:
            law = make(name)
            mp.mp.dps = 30
            AB = lambda: (mp.mpf(ea) * (2 + mp.mpf(ea)), mp.mpf(et) * (2 + mp.mpf(et)))
            r = inner(law, p, (1 + mp.mpf(ea)) ** 2, (1 + mp.mpf(et)) ** 2, AB=AB())
            mp.mp.dps = 40
            v = inner(law, p, (1 + mp.mpf(ea)) ** 2, (1 + mp.mpf(et)) ** 2, gl=True, AB=AB())
            d = digits(r, v)
            assert d >= 20, (name, ea, et, d)
            c = {"kind": "axisymmetric", "kernel": kernel, "ea": repr(ea), "et": repr(et),
                 "energy": s(r[0]), "i_axis": s(r[1]), "i_trans": s(r[2] / 2), "fb": s(r[3]),
                 "digits": round(d, 1)}
            c.update(law_json(name))
            cases.append(c)
            print(c, flush=True)
    mp.mp.dps = 30
    for name, st in GENERAL:
        law = make(name)
        r = sphere(law, 1, st)
        c = {"kind": "general", "kernel": "virial", "strains": [repr(x) for x in st],
             "energy": s(r[0]), "i": [s(x) for x in r[1:4]], "fb": s(r[4])}
        c.update(law_json(name))
        cases.append(c)
        print(c, flush=True)
    for name, st in CIRCLE:
        law = make(name)
        mp.mp.dps = 30
        r = circle(law, 1, st)
        mp.mp.dps = 40
        v = circle(law, 1, st, gl=True)
        d = digits(r, v)
        assert d >= 20, (name, st, d)
        c = {"kind": "circle", "kernel": "virial", "strains": [repr(x) for x in st],
             "energy": s(r[0]), "i": [s(x) for x in r[1:3]], "fb": s(r[3]),
             "digits": round(d, 1)}
        c.update(law_json(name))
        cases.append(c)
        print(c, flush=True)
    mp.mp.dps = 30
    for name, spec, F in F_CASES:
        law = spec[0](*spec[1])
        n = len(F)
        Fm = mp.matrix([[mp.mpf(x) for x in row] for row in F])
        C = Fm.T * Fm
        ev, Q = mp.eigsy(C)
        strains = [mp.sqrt(ev[i]) - 1 for i in range(n)]
        if n == 3:
            r = sphere(law, 1, strains)
            W, I, fb = r[0], r[1:4], r[4]
        else:
            r = circle(law, 1, strains)
            W, I, fb = r[0], r[1:3], r[3]
        S = Q * mp.diag(I) * Q.T
        P = Fm * S
        J = mp.det(Fm)
        sig = P * Fm.T / J
        c = {"kind": "gradient", "kernel": "virial", "deformation": [[repr(x) for x in row] for row in F],
             "energy": s(W), "fb": s(fb),
             "piola": [[s(P[i, j]) for j in range(n)] for i in range(n)],
             "cauchy": [[s(sig[i, j]) for j in range(n)] for i in range(n)]}
        c.update(law_json(name, spec))
        cases.append(c)
        print(c, flush=True)
    with open(OUT, "w") as fh:
        json.dump({"source": "tools/ref_sphere.py (mpmath, dps 30; validation dps 40)",
                   "cases": cases}, fh, indent=1)
        fh.write("\n")


def sphere_about_lock(law, p, strains):
    """[W, I_0, I_1, I_2, fb] for principal strains whose largest one is near the lock, integrated
    about that stretch's axis (the kernel takes the axis of the odd sign, so its lock is
    transverse and pinches its outer integral; here the pole sits in the inner integral near
    c = 1 for every phi, where inner() cuts toward it).  The outer integrand is not smooth where
    l_phi = 1 (the crossover cone appears): a breakpoint, with tanh-sinh on both sides."""
    l2 = [(1 + mp.mpf(e)) ** 2 for e in strains]
    ax = max(range(3), key=lambda i: l2[i])
    b, c = [i for i in range(3) if i != ax]
    cache = {}

    def at(phi):
        if phi not in cache:
            lt2 = l2[b] * mp.cos(phi) ** 2 + l2[c] * mp.sin(phi) ** 2
            cache[phi] = inner(law, p, l2[ax], lt2)
        return cache[phi]

    rng = [mp.mpf(0)]
    Eb, Ec = l2[b] - 1, l2[c] - 1
    if Eb * Ec < 0:
        rng.append(mp.acos(mp.sqrt(-Ec / (Eb - Ec))))
    rng.append(mp.pi / 2)
    k = 2 / mp.pi
    W = k * mp.quad(lambda f: at(f)[0], rng)
    Ia = k * mp.quad(lambda f: at(f)[1], rng)
    Ib = k * mp.quad(lambda f: at(f)[2] * mp.cos(f) ** 2, rng)
    Ic = k * mp.quad(lambda f: at(f)[2] * mp.sin(f) ** 2, rng)
    fb = k * mp.quad(lambda f: at(f)[3], rng)
    I = [None] * 3
    I[ax], I[b], I[c] = Ia, Ib, Ic
    return [W] + I + [fb]


# Three distinct principal strains, the largest near the lock and the kernel's axis the negative
# one: its lock is transverse (the graded phi panels of kernel/sphere.rs).  (law, kernel, strains)
GENERAL_LOCK = [
    ("paper_0.05_0.3", "virial", (0.3 * (1 - 1e-3), 0.1, -0.2)),
    ("paper_0.05_0.3", "virial", (0.3 * (1 - 1e-6), 0.05, -0.3)),
    ("paper_0.05_0.3", "virial", (0.3 * (1 - 1e-9), 0.2, -0.1)),
    ("paper_0.05_0.3", "virial", (0.29, 0.3 * (1 - 1e-6), -0.2)),
    ("paper_0.05_0.3", "unit", (0.3 * (1 - 1e-6), 0.1, -0.2)),
]


def lock_case(k):
    """Case k of GENERAL_LOCK as a JSON record.  The tension's 1 - e/eps* loses the digits of the
    relative gap g = 1 - e_max/eps* (the reference forms it by subtraction), so the case runs at
    dps 16 + ceil(-log10 g) and 20 + ceil(-log10 g), records the second and the agreeing digits
    (asserted >= 14).  (The stored case 0 came from an earlier rule: dps 20 checked at 24, the
    20-digit value recorded, 18.2 agreeing digits.)"""
    name, kernel, st = GENERAL_LOCK[k]
    law = make(name)
    p = 1 if kernel == "virial" else 2
    lost = int(mp.ceil(-mp.log10(1 - mp.mpf(max(st)) / law["lock"])))
    res = []
    precisions = (16 + lost, 20 + lost)
    for dps in precisions:
        mp.mp.dps = dps
        res.append(sphere_about_lock(law, p, st))
    d = digits(res[0], res[1])
    assert d >= 14, (name, st, d)
    r, dps = res[1], precisions[1]
    c = {"kind": "general", "kernel": kernel, "strains": [repr(x) for x in st],
         "method": "about the lock axis, tanh-sinh in phi split at l_phi = 1", "dps": dps,
         "energy": s(r[0]), "i": [s(x) for x in r[1:4]], "fb": s(r[4]), "digits": round(d, 1)}
    c.update(law_json(name))
    return c


def only_lock(ks):
    """``--only-lock [k ...]``: compute GENERAL_LOCK cases (all without k) and store them in the
    file (re-read before writing, so parallel runs on distinct k do not overwrite each other)."""
    for k in ks:
        c = lock_case(k)
        print(json.dumps(c), flush=True)
        with open(OUT) as fh:
            data = json.load(fh)
        data["cases"] = [x for x in data["cases"]
                         if not (x.get("method", "").startswith("about the lock")
                                 and x["strains"] == c["strains"] and x["kernel"] == c["kernel"])]
        data["cases"].append(c)
        with open(OUT, "w") as fh:
            json.dump(data, fh, indent=1)
            fh.write("\n")


def thin(law, stretches):
    """[W, I_0, I_1, I_2, fb] (virial) for principal stretches (l_0, l_1, l_2) with l_2 the smallest
    (a tiny one allowed: the inputs are stretches, not strains), about the axis 2.  Independent of
    the kernel's method: n = (s cos phi, s sin phi, c) about axis 2, l_phi^2 = l_0^2 cos^2 phi +
    l_1^2 sin^2 phi, and c = cs sin(psi), cs = l_phi/sqrt(l_phi^2 - l_2^2), which makes
    |m| = l_phi cos(psi) and dc/|m| = (cs/l_phi) dpsi: the 1/|m| point singularity at the axis is
    gone, the integrand is analytic in psi between 0, the kink cos(psi_k) = 1/l_phi and
    psi_max (cos psi_max = l_2/l_phi).  tanh-sinh in psi and in phi, phi split where l_phi = 1."""
    l0, l1, l2 = [mp.mpf(x) for x in stretches]

    def at(phi):
        lp2 = l0 ** 2 * mp.cos(phi) ** 2 + l1 ** 2 * mp.sin(phi) ** 2
        lp = mp.sqrt(lp2)
        L = lp2 - l2 ** 2
        cs = lp / mp.sqrt(L)
        pmax = mp.atan2(mp.sqrt(L), l2)
        pts = [mp.mpf(0)]
        if lp > 1:
            pts.append(mp.acos(1 / lp))
        pts.append(pmax)

        def parts(psi):
            m = lp * mp.cos(psi)
            e = m - 1
            t = law["T"](e, e >= 0)
            s2 = mp.sin(psi) ** 2
            return law["U"](e) * cs * mp.cos(psi), t * cs ** 3 / lp * s2, t * cs / lp * (1 - cs ** 2 * s2)

        W = mp.quad(lambda x: parts(x)[0], pts)
        Ja = mp.quad(lambda x: parts(x)[1], pts)
        Jt = mp.quad(lambda x: parts(x)[2], pts)
        # buckled where l_phi cos psi < 1: c > c_k = cs sin psi_k
        fb = 1 - cs * mp.sqrt(1 - 1 / lp2) if lp > 1 else mp.mpf(1)
        return [W, Ja, Jt, fb]

    cache = {}

    def f(phi):
        if phi not in cache:
            cache[phi] = at(phi)
        return cache[phi]

    rng = [mp.mpf(0)]
    if (l0 - 1) * (l1 - 1) < 0:
        rng.append(mp.acos(mp.sqrt((1 - l1 ** 2) / (l0 ** 2 - l1 ** 2))))
    rng.append(mp.pi / 2)
    k = 2 / mp.pi
    W = k * mp.quad(lambda x: f(x)[0], rng)
    I2 = k * mp.quad(lambda x: f(x)[1], rng)
    I0 = k * mp.quad(lambda x: f(x)[2] * mp.cos(x) ** 2, rng)
    I1 = k * mp.quad(lambda x: f(x)[2] * mp.sin(x) ** 2, rng)
    fb = k * mp.quad(lambda x: f(x)[3], rng)
    return [W, I0, I1, I2, fb]


def axi_thin(law, lz, lx, gl=False):
    """[W, J_a, J_t, fb] (virial) of diag(lz, lx, lx) with a tiny lx: c = a sinh(t),
    a = lx/k, k = sqrt(lz^2 - lx^2), so |m| = lx cosh(t) and dc/|m| = dt/k (the layer of width
    lx/lz at c = 0 becomes the interval [0, asinh(1/a)] of length ln(2 lz/lx)); cut at the
    crossover (lx cosh t = 1) and every unit of t."""
    lz, lx = mp.mpf(lz), mp.mpf(lx)
    k = mp.sqrt(lz ** 2 - lx ** 2)
    a = lx / k
    tmax = mp.asinh(1 / a)
    t0 = mp.acosh(1 / lx)
    pts = sorted(set([mp.mpf(j) for j in range(int(tmax) + 1)] + [t0, tmax]))
    pts = [x for x in pts if x <= tmax]

    def parts(t):
        c = a * mp.sinh(t)
        m = lx * mp.cosh(t)
        e = m - 1
        tt = law["T"](e, t > t0)
        return law["U"](e) * a * mp.cosh(t), tt * c * c / k, tt * (1 - c * c) / k

    W = quad(lambda t: parts(t)[0], pts, gl)
    Ja = quad(lambda t: parts(t)[1], pts, gl)
    Jt = quad(lambda t: parts(t)[2], pts, gl)
    return [W, Ja, Jt, a * mp.sinh(t0)]


# Principal stretches with a tiny one (stretch thinning with y held, F = diag(lz, 1, lx), and
# others), the paper's law; the kernel's principal_stretches.  The last stretch is the tiny one.
STRETCHES = [
    # (law, stretches, validated at dps 24)
    ("paper_0.05_0.3", (1.272, 1.0, 1e-3), True),
    ("paper_0.05_0.3", (1.272, 1.0, 1e-8), False),
    ("paper_0.05_0.3", (1.272, 1.0, 1e-200), False),
    ("paper_0.05_0.3", (1.0 + 0.3 * 0.999, 1.0, 1e-8), False),
    ("paper_0.05_0.3", (1.272, 0.9, 1e-8), False),
]
# The free uniaxial case F = diag(lz, lx, lx) at a tiny lx (axisymmetric, log-divergent I_x).
STRETCHES_AXI = [
    ("paper_0.05_0.3", 1.272, 1e-6),
    ("paper_0.05_0.3", 1.272, 1e-12),
    ("paper_0.05_0.3", 1.272, 1e-200),
    ("paper_0.05_0.3", 1.0 + 0.3 * 0.999, 1e-8),
]


def stretch_case(k):
    """Case k of STRETCHES then STRETCHES_AXI, as a JSON record (thin: dps 20, validated at 24
    where flagged; the axisymmetric ones by axi_thin, tanh-sinh at 30 validated by Gauss-Legendre at 40).
    The 1e-12 tests need far fewer digits than 20; thin's nested tanh-sinh takes minutes."""
    if k < len(STRETCHES):
        name, st, check = STRETCHES[k]
        law = make(name)
        mp.mp.dps = 20
        r = thin(law, st)
        c = {"kind": "stretches", "kernel": "virial", "stretches": [repr(x) for x in st],
             "energy": s(r[0]), "i": [s(x) for x in r[1:4]], "fb": s(r[4]), "dps": 20}
        if check:
            mp.mp.dps = 24
            d = digits(r, thin(law, st))
            assert d >= 17, (name, st, d)
            c["digits"] = round(d, 1)
    else:
        name, lz, lx = STRETCHES_AXI[k - len(STRETCHES)]
        law = make(name)
        res = []
        for dps, gl in ((30, False), (40, True)):
            mp.mp.dps = dps
            res.append(axi_thin(law, lz, lx, gl=gl))
        r, v = res
        d = digits(r, v)
        assert d >= 16, (name, lz, lx, d)
        c = {"kind": "stretches", "kernel": "virial", "stretches": [repr(lz), repr(lx), repr(lx)],
             "energy": s(r[0]), "i": [s(r[1]), s(r[2] / 2), s(r[2] / 2)], "fb": s(r[3]),
             "digits": round(d, 1)}
    c.update(law_json(name))
    return c


def only_stretches(ks=None):
    """Recompute the 'stretches' cases of an existing file (``--only-stretches [k ...]``: only
    cases k, printed, for running them in parallel; ``--merge FILE...`` stores such outputs)."""
    n = len(STRETCHES) + len(STRETCHES_AXI)
    recs = [stretch_case(k) for k in (ks if ks is not None else range(n))]
    if ks is not None:
        for c in recs:
            print(json.dumps(c), flush=True)
        return
    merge(recs)


def merge(recs):
    with open(OUT) as fh:
        data = json.load(fh)
    data["cases"] = [c for c in data["cases"] if c["kind"] != "stretches"] + recs
    with open(OUT, "w") as fh:
        json.dump(data, fh, indent=1)
        fh.write("\n")

if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--only-general"]:
        only_general()
    elif sys.argv[1:2] == ["--only-stretches"]:
        only_stretches([int(k) for k in sys.argv[2:]] if sys.argv[2:] else None)
    elif sys.argv[1:2] == ["--only-lock"]:
        only_lock([int(k) for k in sys.argv[2:]] if sys.argv[2:] else range(len(GENERAL_LOCK)))
    elif sys.argv[1:2] == ["--merge"]:
        recs = []
        for fn in sys.argv[2:]:
            with open(fn) as fh:
                recs += [json.loads(x) for x in fh if x.startswith("{")]
        merge(recs)
    else:
        main()
