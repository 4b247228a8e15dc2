"""A parameter sweep on Dask: 200 fiber laws x 20 uniaxial stretches.

Every `fibernet` object pickles (laws, models, results), and every method is safe to call from
worker processes, so a sweep is one `client.map` over models. Here the cluster is a
`LocalCluster` of worker processes on this machine; on a real cluster change the one line that
makes the client to `Client("tcp://scheduler-address:8786")`.

    python examples/dask_sweep.py            # prints a summary, checks against the serial sweep

The result is a dict of `(n_laws, n_stretches)` float64 arrays with the keys of
`fibernet uniaxial --json`, plus the laws' `eta` and `eps_star` and the reduced stretches `X`.
"""

import numpy as np

import fibernet


def laws(n_eta: int = 20, n_eps: int = 10) -> list:
    """`n_eta x n_eps` paper laws: `eta` log-spaced over [0.01, 1], `eps*` over [0.2, 1]."""
    return [
        fibernet.PaperLaw(float(eta), float(eps))
        for eta in np.geomspace(0.01, 1.0, n_eta)
        for eps in np.linspace(0.2, 1.0, n_eps)
    ]


def stretches(n: int = 20) -> np.ndarray:
    """`n` reduced stretches `X = (lz - 1)/eps*` over (0, 1), denser near both ends."""
    i = np.arange(1, n + 1)
    return np.sin(np.pi * (i - 0.5) / (2 * n)) ** 2


def assemble(models: list, reduced: np.ndarray, results: list) -> dict:
    """One `(n_laws, n_stretches)` array per key, from one `UniaxialPoint` of arrays per law."""
    out = {key: np.stack([r[key] for r in results]) for key in results[0].keys()}
    out["eta"] = np.array([m.law.eta for m in models])
    out["eps_star"] = np.array([m.law.eps_star for m in models])
    out["X"] = reduced
    return out


def serial(models: list, reduced: np.ndarray) -> dict:
    """The sweep in this process."""
    return assemble(models, reduced, [m.uniaxial(reduced=reduced) for m in models])


def distributed(client, models: list, reduced: np.ndarray) -> dict:
    """The sweep on a Dask cluster: one task per law (the model and the stretches are pickled
    to the worker, the `UniaxialPoint` of arrays pickled back)."""
    futures = client.map(fibernet.Model.uniaxial, models, reduced=reduced, pure=False)
    return assemble(models, reduced, client.gather(futures))


def main() -> None:
    from dask.distributed import Client, LocalCluster

    models = [fibernet.Model(law) for law in laws()]
    reduced = stretches()
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None)
    with cluster, Client(cluster) as client:  # a real cluster: Client("tcp://host:8786")
        result = distributed(client, models, reduced)
    reference = serial(models, reduced)
    same = all(np.array_equal(result[k], reference[k], equal_nan=True) for k in reference)
    nu = result["nu"]
    print(f"{nu.shape[0]} laws x {nu.shape[1]} stretches on {len(cluster.workers) or 2} workers")
    print(f"Poisson ratio from {nu.min():.4g} to {nu.max():.4g}; equal to the serial sweep: {same}")
    if not same:
        raise SystemExit("the distributed sweep differs from the serial one")


if __name__ == "__main__":
    main()
