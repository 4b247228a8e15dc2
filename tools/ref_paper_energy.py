"""Reference for the paper law's strain energy U(e) = integral_0^e T, T = e/(1 - e/eps*)^2 when
taut (docs/MODEL.md §1). Independent of the code under test: mpmath at 50 digits integrates the
tension itself (mp.quad of T over [0, e]), with no closed form and no series, at strains from
1e-12 eps* to 0.999 eps* (both sides of the code's switch from its series to the closed form at
u = e/eps* = 0.5, and every switch of its term count: 5e-3, 0.03, 0.1, 0.2, 0.35), for eps* = 1e-3, 0.3,
1 and 1e100 (the last checks that no eps*^2 overflows on the way). Each strain is the double
`u * eps*`, written in Python's shortest round-trip form and converted to mpmath exactly, so the
reference is the energy of the very double the test reads.

Writes tests/data/paper_energy_reference.json, read by tests/paper_energy.rs.
Run: python3 tools/ref_paper_energy.py   (from the repository root; a few seconds)
"""
import json
import os

import mpmath as mp

mp.mp.dps = 50

EPS_STAR = [1e-3, 0.3, 1.0, 1e100]
U = [1e-12, 1e-6, 1e-3, 4.9e-3, 5.1e-3, 0.0299, 0.0301, 0.05, 0.0999, 0.1001, 0.15, 0.1999,
     0.2001, 0.3, 0.3499, 0.3501, 0.4999, 0.5001, 0.7, 0.9, 0.999]


def energy(e, es):
    e, es = mp.mpf(e), mp.mpf(es)
    return mp.quad(lambda s: s / (1 - s / es) ** 2, [0, e / 2, e])


def main():
    rows = []
    for es in EPS_STAR:
        for u in U:
            e = u * es  # the double the test uses too
            rows.append({"eps_star": es, "e": e, "energy": mp.nstr(energy(e, es), 30)})
    out = os.path.join("tests", "data", "paper_energy_reference.json")
    with open(out, "w") as f:
        json.dump({"source": "tools/ref_paper_energy.py (mpmath quad of T, 50 digits)",
                   "rows": rows}, f, indent=1)
    print("wrote", out, len(rows), "rows")


if __name__ == "__main__":
    main()
