"""A tour of fibernet in Python: the README's tour, problem by problem, with Matplotlib plots.

Runs as a script (``python examples/tour.py [--out DIR]``, writing PNGs and the paper's SVG
figures into DIR, default ``tour-output``) and converts to a notebook (the ``# %%`` cells are
jupytext's percent format: ``jupytext --to notebook tour.py``). CI runs it with the
non-interactive backend ``MPLBACKEND=Agg``.
"""

# %%
import argparse
import pathlib

import matplotlib

if __name__ == "__main__" and matplotlib.get_backend().lower() not in ("agg", "pdf", "svg"):
    # As a script nothing is shown: the plots are written to files.
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import fibernet

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="tour-output", help="folder for the plots")
args, _ = parser.parse_known_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## One law, one model
# The paper's law: buckled fibers are `eta = 0.05` times softer, taut fibers stiffen toward the
# limiting strain `eps* = 0.3`. A `Model` holds the law and the stress kernel.

# %%
law = fibernet.PaperLaw(0.05, 0.3)
model = fibernet.Model(law)  # kernel="virial"; "unit" reproduces the paper's quoted cell values
print(model)

# %% [markdown]
# ## Closed-form limits (`fibernet limits`)

# %%
limits = model.limits()
for key, value in limits.items():
    print(f"{key:>10}  {value}")

# %% [markdown]
# ## Uniaxial stretch (`fibernet uniaxial`)
# Near the lock `lambda_x` falls below `1e-300`; its logarithm stays exact.

# %%
p = model.uniaxial(reduced=0.999)
print(f"X = 0.999: lambda_x = {p.lambda_x:.6e}, nu = {p.nu:.6f}, k = {p.k:.6e}")
deep = model.uniaxial(reduced=1 - 1e-10)
print(f"X = 1 - 1e-10: lambda_x = {deep.lambda_x}, ln lambda_x = {deep.ln_lambda_x:.6f}")

sweep = model.sweep(200)
fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
axes[0].plot(sweep.reduced, sweep.nu)
axes[0].axhline(limits.nu_c, ls=":", c="gray", label=r"$\nu_c$")
axes[0].axhline(limits.nu_lock, ls="--", c="gray", label=r"$1/\epsilon^*$")
axes[0].set(xlabel=r"$(\lambda_z - 1)/\epsilon^*$", ylabel=r"Poisson ratio $\nu$")
axes[0].legend()
axes[1].plot(sweep.reduced, sweep.s, label="S")
axes[1].plot(sweep.reduced, sweep.fb, label=r"$f_b$")
axes[1].set(xlabel=r"$(\lambda_z - 1)/\epsilon^*$", ylabel="order, buckled fraction")
axes[1].legend()
axes[2].semilogy(sweep.s, sweep.e_tangent)
axes[2].set(xlabel="nematic order S", ylabel=r"tangent modulus $d\Sigma_{zz}/d\lambda_z$")
fig.tight_layout()
fig.savefig(out / "uniaxial-sweep.png", dpi=100)

# %% [markdown]
# ## Small-stretch series (`fibernet series`)

# %%
series = model.series(8)
e = 0.02
approx = np.polyval(series.nu[::-1], e)
exact = model.uniaxial(strain=e).nu
print(f"nu(lz = 1.02): series {approx:.12f}, solve {exact:.12f}")

# %% [markdown]
# ## The contracting cell (`fibernet cell`)
# A cell contracting by `uc/Rc = 0.3` in an infinite sheet, and in a disc fixed at `55 Rc`.

# %%
cell = model.cell(contraction=0.3, points=80)
disc = model.cell(contraction=0.3, outer=55, points=80)
print(f"k(Rc) = {cell.k_c}, traction = {cell.traction}, far-field n = {cell.n}")

fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
r = cell.fields.r
axes[0].loglog(r, np.abs(cell.fields.u), label="infinite sheet")
axes[0].loglog(disc.fields.r[:-1], np.abs(disc.fields.u[:-1]), label=r"disc, $55 R_c$")
axes[0].loglog(r, cell.amplitude * r ** -cell.n, ":", c="gray", label=r"$A R^{-n}$")
axes[0].set(xlabel=r"$R/R_c$", ylabel=r"$|u|/R_c$")
axes[0].legend()
axes[1].semilogx(r, cell.fields.k, label="k")
axes[1].semilogx(r, cell.fields.s, label="S")
axes[1].set(xlabel=r"$R/R_c$", ylabel="anisotropy, order")
axes[1].legend()
fig.tight_layout()
fig.savefig(out / "cell-fields.png", dpi=100)

curve = model.traction_curve(np.linspace(0.01, 0.3, 20))
print(f"traction at uc/Rc = 0.3 from the curve: {curve.traction[-1]}")

# %% [markdown]
# ## The far-field exponent over laws (vectorised)

# %%
etas = np.geomspace(1e-4, 1.0, 120)
n = fibernet.limits(etas).n
fig, ax = plt.subplots(figsize=(4.5, 3.5))
ax.semilogx(etas, n)
ax.set(xlabel=r"$\eta$", ylabel=r"far-field exponent $n(\eta)$")
fig.tight_layout()
fig.savefig(out / "n-eta.png", dpi=100)

# %% [markdown]
# ## Derivations and the paper's figures (`fibernet derive`, `fibernet figures`)

# %%
print(list(fibernet.topics()))
doc = model.derive("far-field")
print(doc.splitlines()[0])
written = fibernet.figures(out / "figures")
print(f"{len(written)} SVG panels in {out / 'figures'}")
plt.close("all")
