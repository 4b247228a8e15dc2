"""Shapes and dtypes of the vectorised entry points, the record protocol, pickling, the GIL,
and the type stubs against the module."""

import ast
import pathlib
import pickle
import threading

import numpy as np
import pytest

import fibernet

PAPER = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))


def test_scalars_give_floats_arrays_give_float64_of_the_broadcast_shape():
    p = PAPER.uniaxial(reduced=0.5)
    assert type(p.nu) is float
    # A 0-d array counts as a number, an int as a float.
    assert type(PAPER.uniaxial(reduced=np.float64(0.5)).nu) is float
    a = PAPER.uniaxial(reduced=[0.1, 0.2, 0.3])
    assert a.nu.shape == (3,) and a.nu.dtype == np.float64
    b = PAPER.uniaxial(reduced=np.full((2, 3, 1), 0.4, dtype=np.float32))
    assert b.k.shape == (2, 3, 1) and b.k.dtype == np.float64
    e = PAPER.uniaxial(reduced=np.array([], dtype=float))
    assert e.nu.shape == (0,)


def test_broadcasting_laws():
    lim = fibernet.limits(np.array([0.01, 0.1, 1.0])[:, None], np.array([0.3, np.inf]))
    assert lim.n.shape == (3, 2) and lim.nu_lock.dtype == np.float64
    # n depends on eta only; the lock values on eps* only.
    assert np.array_equal(lim.n[:, 0], lim.n[:, 1])
    assert np.isnan(lim.nu_lock[:, 1]).all() and np.allclose(lim.nu_lock[:, 0], 1 / 0.3)
    one = fibernet.limits(0.05, 0.3)
    assert type(one.n) is float and one.nu_lock == PAPER.limits().nu_lock
    assert fibernet.limits(0.05).nu_lock is None
    ff = fibernet.far_field([0.05, 0.5], kernel="unit")
    assert ff.n.shape == (2,)
    assert ff.n[0] == fibernet.Model(fibernet.PaperLaw(0.05), kernel="unit").far_field().n


def test_vectorised_equals_pointwise():
    xs = np.linspace(0.05, 0.95, 7)
    a = PAPER.uniaxial(reduced=xs)
    for i, x in enumerate(xs):
        p = PAPER.uniaxial(reduced=float(x))
        for k in p.keys():
            assert getattr(a, k)[i] == getattr(p, k), k
    s11, s22 = PAPER.stress([1.1, 1.2], 0.9)
    assert s11.shape == (2,) and (s11[1], s22[1]) == PAPER.stress(1.2, 0.9)
    t = PAPER.law.tension(np.array([[-0.1, 0.0], [0.1, 0.2]]))
    assert t.shape == (2, 2) and t[0, 0] == -0.05 * 0.1
    assert fibernet.LinearLaw().energy(2.0) == 2.0


def test_sweep_and_series_lengths():
    s = PAPER.sweep(25)
    assert all(getattr(s, k).shape == (25,) for k in s.keys())
    assert np.all(np.diff(s.stretch) > 0) and s.stretch[-1] < 1.3
    assert PAPER.series(11).nu.shape == (12,)


def test_cell_fields_shapes():
    c = PAPER.cell(contraction=0.3, points=9)
    assert all(getattr(c.fields, k).shape == (9,) for k in c.fields.keys())
    f = c.fields_at(np.array([[1.0, 2.0], [5.0, 10.0]]))
    # r comes back as exp(ln R) (the library samples in ln R): equal to rounding.
    assert f.u.shape == (2, 2) and abs(f.r[1, 1] - 10.0) < 1e-14 * 10
    g = c.fields_at(3.0)
    assert type(g.u) is float
    # The first sample (R = Rc, from the dense output) equals the boundary value to rounding.
    assert c.boundary.r == 1.0 and abs(c.fields.k[0] / c.k_c - 1) < 1e-13
    curve = PAPER.traction_curve([[0.1], [0.2]])
    assert curve.traction.shape == (2, 1)
    one = PAPER.traction_curve(0.2)
    assert type(one.traction) is float and one.traction == curve.traction[1, 0]
    disc = PAPER.cell(contraction=0.3, outer=55)
    assert disc.n is None and disc.amplitude is None and abs(disc.fields.r[-1] - 55.0) < 1e-12


def test_record_protocol():
    p = PAPER.uniaxial(reduced=0.5)
    assert p["nu"] == p.nu and "nu" in p and "bogus" not in p
    assert list(p) == p.keys() and len(p) == len(p.keys())
    assert p.to_dict() == dict(p.items())
    assert p.keys()[:4] == ["stretch", "reduced", "lambda_x", "ln_lambda_x"]
    with pytest.raises(KeyError):
        p["bogus"]
    with pytest.raises(AttributeError):
        p.nu = 1.0  # frozen
    assert repr(p).startswith("UniaxialPoint(stretch=")
    assert fibernet.UniaxialPoint[float] is fibernet.UniaxialPoint
    assert PAPER.cell(contraction=0.2, points=3)["fields"].r.shape == (3,)


def _equal(a, b):
    for k in a.keys():
        x, y = a[k], b[k]
        if isinstance(x, np.ndarray):
            assert np.array_equal(x, y, equal_nan=True), k
        elif hasattr(x, "keys"):
            _equal(x, y)
        else:
            assert x == y or (x != x and y != y), k


@pytest.mark.parametrize(
    "obj",
    [
        fibernet.PaperLaw(0.05, 0.3),
        fibernet.PaperLaw(0.2),
        fibernet.LinearLaw(),
        PAPER,
        fibernet.Model(fibernet.LinearLaw(), kernel="unit"),
    ],
    ids=repr,
)
def test_pickle_laws_and_models(obj):
    again = pickle.loads(pickle.dumps(obj))
    assert again == obj and type(again) is type(obj) and repr(again) == repr(obj)


def test_pickle_results():
    for r in [
        PAPER.uniaxial(reduced=0.5),
        PAPER.sweep(10),
        PAPER.limits(),
        PAPER.series(4),
        PAPER.far_field(),
        PAPER.near_lock(),
        PAPER.traction_curve([0.1, 0.2]),
    ]:
        again = pickle.loads(pickle.dumps(r))
        assert type(again) is type(r)
        _equal(r, again)
    c = PAPER.cell(contraction=0.3, outer=55, points=6)
    again = pickle.loads(pickle.dumps(c))
    assert type(again) is fibernet.Cell and again.model == PAPER
    _equal(c, again)
    assert again.fields_at(7.0).u == c.fields_at(7.0).u


def test_long_solves_release_the_gil():
    # While a worker thread is inside a long sweep, the main thread must keep running Python. A
    # call that held the GIL would let it run only at the edges of the call (a few iterations).
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    started, done = threading.Event(), threading.Event()

    def work():
        started.set()
        model.sweep(3000)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    count = 0
    while not done.is_set():
        count += 1
    t.join()
    assert count > 10_000, count


STUBS = pathlib.Path(fibernet.__file__).with_name("_core.pyi")


def _stub_tree():
    return ast.parse(STUBS.read_text())


def test_stubs_cover_the_module():
    tree = _stub_tree()
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    names |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    runtime = {n for n in dir(fibernet._core) if not n.startswith("__") or n == "__version__"}
    missing = runtime - names
    assert not missing, f"not in _core.pyi: {missing}"
    extra = {n for n in names if not n.startswith("_Record")} - runtime - {"F64", "T", "Kernel"}
    assert not extra, f"in _core.pyi but not in the module: {extra}"
    assert set(fibernet.__all__) <= runtime


def test_stub_members_exist():
    tree = _stub_tree()
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef) and not n.name.startswith("_")):
        obj = getattr(fibernet, cls.name)
        for item in cls.body:
            if isinstance(item, ast.FunctionDef) and not item.name.startswith("__"):
                assert hasattr(obj, item.name), (cls.name, item.name)
            if isinstance(item, ast.AnnAssign) and cls.name != "FiberError":
                assert hasattr(obj, item.target.id), (cls.name, item.target.id)
        # And every public runtime member is in the stub (or in _Record).
        stubbed = {i.name for i in cls.body if isinstance(i, ast.FunctionDef)}
        stubbed |= {i.target.id for i in cls.body if isinstance(i, ast.AnnAssign)}
        stubbed |= {"keys", "values", "items", "to_dict"}
        public = {m for m in dir(obj) if not m.startswith("_")}
        if cls.name not in ("FiberError",):
            assert public <= stubbed, (cls.name, public - stubbed)


def test_docstrings_carry_the_math():
    assert "Sigma_xx(lz, lx) = 0" in fibernet.Model.uniaxial.__doc__
    assert "eq:cell_ode" in fibernet.Model.cell.__doc__
    assert "1 - e/eps*" in fibernet.PaperLaw.__doc__
    for name in fibernet.__all__:
        obj = getattr(fibernet, name)
        if callable(obj):
            assert obj.__doc__, name


def test_errors_pickle_for_worker_processes():
    # A task that fails on a worker sends its exception back pickled.
    try:
        fibernet.PaperLaw(2.0)
    except fibernet.FiberError as e:
        again = pickle.loads(pickle.dumps(e))
        assert type(again) is fibernet.FiberError and str(again) == str(e)
        assert again.kind == "EtaOutOfRange"
    else:
        raise AssertionError("PaperLaw(2.0) must raise")
