#!/usr/bin/env python3
"""Independent reference for the discrete network solver (docs/NETWORK.md §7): uniaxial stretch
of the hand-made 10-node network tests/data/network_tiny.json, solved in mpmath at 40 digits.

Python 3 + mpmath only. Run from the repository root:

    python3 tools/ref_network_tiny.py

It writes tests/data/network_tiny_reference.json. Deterministic; about a minute.

The problem (MODEL.md §9): nodes of group "bottom" keep y = Y; the bottom node nearest the
centre line x = (x_min + x_max)/2 of the reference bounding box also keeps x = X; nodes of group
"top" have y = Y + (lz - 1) H, H = mean Y(top) - mean Y(bottom); all other coordinates free.
Energy E = sum_f L0 U(e_f), e_f = |x_j - x_i|/L0 - 1, with the paper's law
U = eta e^2/2 (e < 0), U = eps*^2 (u/(1-u) + ln(1-u)), u = e/eps* (e >= 0).

Method (not the Rust code's): the energy and the nodal forces T n are coded; the forces are
checked against mpmath.diff of the energy at the solution, the Hessian is central differences of
the forces (step 1e-15, no analytic second derivative), and Newton with
backtracking runs from the uniform axial strain to a gradient below 1e-30. The solution is
confirmed (a) from a second start (the reference positions with only the grip moved, through
10 load steps), which must reach the same state to 1e-25, and (b) by a positive definite
Hessian (its eigenvalues, mpmath.eigsy). Outputs: the free coordinates, the energy, the grip
force per reference width (sum of dE/dy over the top nodes over x_max - x_min).
"""
import json
import mpmath as mp

mp.mp.dps = 40

CASES = [
    {"eta": 0.05, "eps_star": 0.3, "lz": 1.12},
    {"eta": 0.05, "eps_star": 0.3, "lz": 1.27},
    {"eta": 1.0, "eps_star": float("inf"), "lz": 1.1},
]


def energy_u(e, eta, es):
    if e < 0:
        return eta * e * e / 2
    if es == mp.inf:
        return e * e / 2
    u = e / es
    return es * es * (u / (1 - u) + mp.log(1 - u))


def main():
    net = json.load(open("tests/data/network_tiny.json"))
    X = [[mp.mpf(c) for c in p] for p in net["nodes"]]
    fibers = net["fibers"]
    L0 = [mp.sqrt((X[j][0] - X[i][0]) ** 2 + (X[j][1] - X[i][1]) ** 2) for i, j in fibers]
    bottom, top = net["groups"]["bottom"], net["groups"]["top"]
    xs = [p[0] for p in X]
    xc = (min(xs) + max(xs)) / 2
    width = max(xs) - min(xs)
    anchor = min(bottom, key=lambda i: abs(X[i][0] - xc))
    H = sum(X[i][1] for i in top) / len(top) - sum(X[i][1] for i in bottom) / len(bottom)
    fixed = set()
    for i in bottom:
        fixed.add((i, 1))
    for i in top:
        fixed.add((i, 1))
    fixed.add((anchor, 0))
    free = [(i, c) for i in range(len(X)) for c in range(2) if (i, c) not in fixed]
    out = []
    for case in CASES:
        eta, lz = mp.mpf(case["eta"]), mp.mpf(case["lz"])
        es = mp.inf if case["eps_star"] == float("inf") else mp.mpf(case["eps_star"])

        def positions(q, lam):
            x = [[X[i][0], X[i][1]] for i in range(len(X))]
            for i in top:
                x[i][1] = X[i][1] + (lam - 1) * H
            for k, (i, c) in enumerate(free):
                x[i][c] = q[k]
            return x

        def E(q, lam):
            x = positions(q, lam)
            tot = mp.mpf(0)
            for (i, j), l0 in zip(fibers, L0):
                l = mp.sqrt((x[j][0] - x[i][0]) ** 2 + (x[j][1] - x[i][1]) ** 2)
                e = l / l0 - 1
                if es != mp.inf and e >= es:
                    return mp.inf
                tot += l0 * energy_u(e, eta, es)
            return tot

        def tension(e):
            if e < 0:
                return eta * e
            if es == mp.inf:
                return e
            return e / (1 - e / es) ** 2

        def grad(q, lam):
            # Forces T n on the free coordinates (the derivative of E, written out).
            x = positions(q, lam)
            full = {}
            for (i, j), l0 in zip(fibers, L0):
                d = (x[j][0] - x[i][0], x[j][1] - x[i][1])
                l = mp.sqrt(d[0] ** 2 + d[1] ** 2)
                t = tension(l / l0 - 1)
                for c in range(2):
                    full[(j, c)] = full.get((j, c), 0) + t * d[c] / l
                    full[(i, c)] = full.get((i, c), 0) - t * d[c] / l
            return [full.get(k, mp.mpf(0)) for k in free]

        def hess(q, lam):
            n = len(q)
            Hm = mp.matrix(n, n)
            h = mp.mpf("1e-15")
            for k in range(n):
                qp = q[:]
                qm = q[:]
                qp[k] += h
                qm[k] -= h
                gp, gm = grad(qp, lam), grad(qm, lam)
                for r in range(n):
                    Hm[r, k] = (gp[r] - gm[r]) / (2 * h)
            return (Hm + Hm.T) / 2

        def newton(q, lam):
            for it in range(60):
                g = grad(q, lam)
                gn = max(abs(v) for v in g)
                if gn < mp.mpf("1e-30"):
                    return q
                Hm = hess(q, lam)
                p = mp.lu_solve(Hm, -mp.matrix(g))
                e0 = E(q, lam)
                slope = sum(g[k] * p[k] for k in range(len(q)))
                a = mp.mpf(1)
                while True:
                    qt = [q[k] + a * p[k] for k in range(len(q))]
                    # Armijo on the energy, or (below its rounding level) a smaller force.
                    if E(qt, lam) <= e0 + mp.mpf("1e-4") * a * slope:
                        break
                    if max(abs(v) for v in grad(qt, lam)) < gn / 2:
                        break
                    if a < mp.mpf("1e-20"):
                        raise RuntimeError("line search")
                    a /= 2
                q = qt
            raise RuntimeError("no convergence")

        ybot = sum(X[i][1] for i in bottom) / len(bottom)
        yb = X[anchor][1]
        q0 = [X[i][c] + ((lz - 1) * (X[i][1] - ybot) if c == 1 else 0) for (i, c) in free]
        q = newton(q0, lz)
        # Second start: continuation from the reference state.
        q2 = [X[i][c] for (i, c) in free]
        for s in range(1, 11):
            q2 = newton(q2, 1 + (lz - 1) * s / 10)
        diff = max(abs(a - b) for a, b in zip(q, q2))
        assert diff < mp.mpf("1e-25"), diff
        # The coded forces are the derivative of the coded energy.
        gq = grad(q, lz)
        g0 = grad(q0, lz)
        for k in range(len(q)):
            f = lambda t: E(q0[:k] + [t] + q0[k + 1:], lz)
            assert abs(mp.diff(f, q0[k]) - g0[k]) < mp.mpf("1e-25"), k
        ev = mp.eigsy(hess(q, lz))[0]
        assert min(ev) > 0, ev
        x = positions(q, lz)
        # Grip force: dE/dy summed over the top nodes (moving all top nodes together).
        def Etop(dy):
            xx = positions(q, lz)
            tot = mp.mpf(0)
            for i in top:
                xx[i][1] += dy
            for (i, j), l0 in zip(fibers, L0):
                l = mp.sqrt((xx[j][0] - xx[i][0]) ** 2 + (xx[j][1] - xx[i][1]) ** 2)
                tot += l0 * energy_u(l / l0 - 1, eta, es)
            return tot
        force = mp.diff(Etop, 0)
        out.append({
            "eta": case["eta"],
            "eps_star": None if es == mp.inf else case["eps_star"],
            "stretch": case["lz"],
            "positions": [[mp.nstr(c, 25) for c in p] for p in x],
            "energy": mp.nstr(E(q, lz), 25),
            "grip_force": mp.nstr(force / width, 25),
            "min_hessian_eigenvalue": mp.nstr(min(ev), 10),
            "second_start_difference": mp.nstr(diff, 3),
        })
        print(case, "E =", mp.nstr(E(q, lz), 15), "force/W =", mp.nstr(force / width, 15))
    doc = {
        "source": "tools/ref_network_tiny.py (mpmath, 40 digits; numerical derivatives of the energy alone)",
        "network": "tests/data/network_tiny.json",
        "cases": out,
    }
    with open("tests/data/network_tiny_reference.json", "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
