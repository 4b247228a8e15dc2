"""The Dask example on a two-worker local cluster equals the serial sweep, bit for bit."""

import importlib.util
import pathlib

import numpy as np
import pytest

distributed = pytest.importorskip("dask.distributed")

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def _example():
    spec = importlib.util.spec_from_file_location("dask_sweep", EXAMPLES / "dask_sweep.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_two_worker_cluster_equals_serial():
    ex = _example()
    import fibernet

    models = [fibernet.Model(law) for law in ex.laws()]  # 200 laws
    reduced = ex.stretches()  # 20 stretches
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        got = ex.distributed(client, models, reduced)
    ref = ex.serial(models, reduced)
    assert got["nu"].shape == (200, 20) and got["nu"].dtype == np.float64
    assert set(got) == set(ref)
    for key in ref:
        assert np.array_equal(got[key], ref[key], equal_nan=True), key
    # The serial sweep itself is the point-by-point solve.
    p = models[37].uniaxial(reduced=float(reduced[5]))
    assert ref["nu"][37, 5] == p.nu and ref["eta"][37] == models[37].law.eta
