"""Supplementary stress references at large stretch for laws without a lock.

The material-linear and bilinear laws admit any stretch; at large l1 the branch point of |m| at
a = pi/2 + i atanh(l2/l1) approaches the taut interval [0, a0]. This script evaluates the reduced
integrals and stresses there with the machinery of tools/ref_stress.py (mpmath, geometric
subdivision, dps 40, validated at dps 60 with other cut points) and writes
tests/data/stress_large_reference.json in the same format.

Run: nice -n 10 python3 tools/ref_stress_large.py   (from the repository root)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import ref_stress as rs  # noqa: E402

LAWS = [(1.0, float("inf")), (0.05, float("inf")), (0.5, float("inf"))]
DEFS = [(e1, e2, None) for e1 in (1.0, 2.0, 4.0, 9.0) for e2 in (-0.3, -0.6, -0.9)]
DEFS += [(e1, None, ln) for e1 in (2.0, 9.0) for ln in (-5.0, -20.0)]


def main():
    out = []
    for eta, eps in LAWS:
        for e1, e2, ln in DEFS:
            for kern in ("virial", "unit"):
                c = dict(eta=eta, eps=eps, kernel=kern, e1=e1, e2=e2, ln_l2=ln)
                a = rs.stress_eval(c, 40, 10)
                b = rs.stress_eval(c, 60, 7)
                d = min(rs.digits(a["i11"], b["i11"]), rs.digits(a["i22"], b["i22"]))
                assert d > 30, (c, d)
                out.append(dict(eta=eta, eps_star=None, kernel=kern, e1=e1, e2=e2, ln_l2=ln,
                                i11=rs.s25(a["i11"]), i22=rs.s25(a["i22"]),
                                sigma11=rs.s25(a["sigma11"]), sigma22=rs.s25(a["sigma22"]),
                                digits_agreement=float(d)))
    doc = dict(source="tools/ref_stress_large.py (imports tools/ref_stress.py; mpmath dps 40, validated at dps 60)",
               dps=40, cases=out)
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "stress_large_reference.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
    print(len(out), "cases written to", path)


if __name__ == "__main__":
    main()
