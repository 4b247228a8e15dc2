"""Reference values of Carlson's R_F and R_D (mpmath elliprf/elliprd at 40 digits).

Used by the unit tests of src/numeric/quadrature.rs. Run: python3 tools/ref_special.py
"""
from mpmath import mp, elliprf, elliprd, mpf

mp.dps = 40
CASES_RF = [(1, 2, 0), (2, 3, 4), (0, 1e-40, 1)]
CASES_RD = [(2, 3, 4), (0, 2, 1), (1e-30, 1, 1e-30)]
for c in CASES_RF:
    print("RF", c, mp.nstr(elliprf(*[mpf(v) for v in c]), 25))
for c in CASES_RD:
    print("RD", c, mp.nstr(elliprd(*[mpf(v) for v in c]), 25))
