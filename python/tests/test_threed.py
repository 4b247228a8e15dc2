"""Three dimensions and saenopy's law from Python, against the command line's JSON to the last
bit (the same Rust code), plus shapes, pickling and refusals."""

import pickle

import numpy as np
import pytest

import fibernet
from conftest import assert_same_record, cli_error, cli_json, same

SAENOPY = ["--law", "saenopy", "--k", "1645", "--d0", "0.0008", "--lambda-s", "0.0075", "--ds", "0.033"]


def collagen():
    return fibernet.SaenopyLaw(1645, 0.0008, 0.0075, 0.033)


def flatten(xs):
    """A nested JSON list's numbers (and nulls), in order."""
    if isinstance(xs, list):
        return [y for x in xs for y in flatten(x)]
    return [xs]


def assert_same_nested(ref, got):
    got = np.asarray(got)
    assert np.asarray(ref, dtype=np.float64).shape == got.shape
    for r, g in zip(flatten(ref), got.ravel()):
        assert same(r, float(g)), (r, g)


def assert_same_state(ref, got):
    for key, value in ref.items():
        v = getattr(got, key)
        if isinstance(value, list):
            assert_same_nested(value, v)
        elif key == "dim":
            assert v == value
        else:
            assert same(value, v), (key, value, v)


@pytest.mark.parametrize(
    "flags,law",
    [
        (["--eta", "0.05", "--eps-star", "0.3"], lambda: fibernet.PaperLaw(0.05, 0.3)),
        (SAENOPY, collagen),
        (["--law", "linear"], lambda: fibernet.LinearLaw()),
    ],
)
@pytest.mark.parametrize(
    "dim,f",
    [
        (2, [[1.1, 0.2], [-0.05, 0.95]]),
        (3, [[1.05, 0.1, 0.0], [0.0, 0.98, 0.02], [0.01, 0.0, 1.01]]),
    ],
)
def test_stress_state_equals_the_cli(flags, law, dim, f):
    text = ";".join(",".join(repr(x) for x in row) for row in f)
    ref = cli_json("stress", *flags, "--dim", str(dim), "--deformation", text)
    got = fibernet.Model(law()).stress_state(f)
    assert set(ref) == set(got.keys())
    assert_same_state(ref, got)
    assert got.piola.shape == (dim, dim) and got.piola.dtype == np.float64
    assert isinstance(got.energy, float)


def test_stress_state_of_a_stack_equals_each_matrix():
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    rng = np.random.default_rng(3)
    stack = np.eye(3) + 0.05 * rng.standard_normal((2, 4, 3, 3))
    got = model.stress_state(stack)
    assert got.energy.shape == (2, 4) and got.cauchy.shape == (2, 4, 3, 3)
    assert got.principal_stretches.shape == (2, 4, 3)
    for i in range(2):
        for j in range(4):
            one = model.stress_state(stack[i, j])
            assert one.energy == got.energy[i, j]
            assert np.array_equal(one.cauchy, got.cauchy[i, j])


@pytest.mark.parametrize("dim", [2, 3])
def test_piola_tangent_equals_the_cli_and_differences(dim):
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    # Principal strains clear of 0 (where P is less smooth and differences need tiny steps).
    f = np.array([[1.12, 0.05, 0.02], [0.03, 0.9, -0.04], [0.01, 0.02, 0.85]])[:dim, :dim]
    text = ";".join(",".join(repr(float(x)) for x in row) for row in f)
    ref = cli_json("stress", "--eta", "0.05", "--eps-star", "0.3", "--dim", str(dim),
                   "--deformation", text, "--tangent")
    got = model.piola_tangent(f)
    assert got.shape == (dim,) * 4 and got.dtype == np.float64
    assert np.array_equal(got, np.array(ref["tangent"]))
    # Central differences of P (numpy, independent of the dual numbers).
    h = 1e-5
    for k in range(dim):
        for L in range(dim):
            d = np.zeros((dim, dim))
            d[k, L] = h
            fd = (model.stress_state(f + d).piola - model.stress_state(f - d).piola) / (2 * h)
            assert np.max(np.abs(fd - got[:, :, k, L])) < 1e-7 * np.max(np.abs(got))
    # A stack: each entry equals its matrix.
    stack = np.stack([f, f.T @ f])
    many = model.piola_tangent(stack)
    assert many.shape == (2,) + (dim,) * 4
    assert np.array_equal(many[1], model.piola_tangent(stack[1]))


@pytest.mark.parametrize("kind", ["shear", "extension"])
@pytest.mark.parametrize("dim", [2, 3])
def test_rheometer_equals_the_cli(kind, dim):
    gamma = 0.05 if kind == "shear" else 1.05
    ref = cli_json(kind, *SAENOPY, "--dim", str(dim), "--gamma", repr(gamma))
    model = fibernet.Model(collagen())
    got = getattr(model, kind)(gamma, dim=dim)
    assert set(ref) == set(got.keys())
    assert_same_state(ref, got)
    # An array of gamma: each entry equals the single point.
    gs = np.array([gamma, 2 * gamma - (kind == "extension")])
    many = getattr(model, kind)(gs, dim=dim)
    assert many.dw_dgamma.shape == (2,) and many.cauchy.shape == (2, dim, dim)
    assert many.dw_dgamma[0] == got.dw_dgamma


@pytest.mark.parametrize(
    "flags,kwargs",
    [(["--reduced", "0.5"], {"reduced": 0.5}), (["--reduced", "0.99"], {"reduced": 0.99})],
)
def test_uniaxial_3d_equals_the_cli(flags, kwargs):
    ref = cli_json("uniaxial", "--dim", "3", "--eta", "0.05", "--eps-star", "0.3", *flags)
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).uniaxial(dim=3, **kwargs)
    assert set(ref) == set(got.keys())
    assert_same_record(ref, got, logged={"lambda_x", "k", "rho", "sigma_zz", "e_zz", "e_tangent"})


def test_sweep_3d_equals_the_cli():
    ref = cli_json("uniaxial", "--dim", "3", "--eta", "0.05", "--eps-star", "0.3", "--sweep", "7")
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).sweep(7, dim=3)
    points = ref["points"] if isinstance(ref, dict) else ref
    assert len(points) == 7 and got.nu.shape == (7,)
    for i, p in enumerate(points):
        for key, value in p.items():
            assert same(value, getattr(got, key)[i]), (key, i)


def test_saenopy_uniaxial_3d_equals_the_cli():
    ref = cli_json("uniaxial", *SAENOPY, "--dim", "3", "--stretch", "1.05")
    got = fibernet.Model(collagen()).uniaxial(stretch=1.05, dim=3)
    assert_same_record(ref, got)


def test_saenopy_law_values_pickles_and_repr():
    law = collagen()
    assert law.k == 1645 and law.d0 == 0.0008 and law.lambda_s == 0.0075 and law.ds == 0.033
    assert law.eta == 1.0 and law.eps_star == np.inf
    # T = k e between 0 and lambda_s; deep in compression T -> -k d0.
    assert law.tension(0.005) == 1645 * 0.005
    assert abs(law.tension(-0.5) / (-1645 * 0.0008) - 1) < 1e-15
    assert law.energy(np.array([0.0, 0.001])).shape == (2,)
    assert pickle.loads(pickle.dumps(law)) == law
    linear = fibernet.SaenopyLaw(2.0)
    assert linear.d0 is None and pickle.loads(pickle.dumps(linear)) == linear
    assert repr(law) == "SaenopyLaw(k=1645.0, d0=0.0008, lambda_s=0.0075, ds=0.033)"
    model = fibernet.Model(law)
    assert pickle.loads(pickle.dumps(model)) == model
    assert isinstance(model.law, fibernet.SaenopyLaw)
    assert repr(model).startswith("Model(SaenopyLaw(k=1645.0")


@pytest.mark.parametrize(
    "args,call",
    [
        (["--law", "saenopy", "--k", "-1"], lambda: fibernet.SaenopyLaw(-1.0)),
        (
            ["--law", "saenopy", "--k", "1", "--lambda-s", "0.1"],
            lambda: fibernet.SaenopyLaw(1.0, lambda_s=0.1),
        ),
        (
            ["--law", "saenopy", "--k", "1", "--d0", "0"],
            lambda: fibernet.SaenopyLaw(1.0, d0=0.0),
        ),
    ],
)
def test_saenopy_law_errors_equal_the_cli(args, call):
    message = cli_error("stress", *args, "--deformation", "1,0;0,1")
    with pytest.raises(fibernet.FiberError) as e:
        call()
    assert str(e.value) == message


def test_refusals():
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    with pytest.raises(fibernet.FiberError, match="2 x 2 or 3 x 3"):
        model.stress_state(np.eye(4))
    with pytest.raises(fibernet.FiberError, match="2 x 2 or 3 x 3"):
        model.stress_state([1.0, 2.0])
    with pytest.raises(fibernet.FiberError, match="det F > 0"):
        model.stress_state([[1.0, 0.0], [0.0, -1.0]])
    with pytest.raises(fibernet.FiberError):
        model.stress_state([[np.nan, 0.0], [0.0, 1.0]])
    with pytest.raises(fibernet.FiberError, match="possible values: 2, 3"):
        model.uniaxial(reduced=0.5, dim=4)
    with pytest.raises(fibernet.FiberError):
        model.extension(-1.0, dim=3)
    # The lock: a fiber strain at or beyond eps* is refused, never a NaN.
    with pytest.raises(fibernet.FiberError):
        model.stress_state([[1.4, 0.0], [0.0, 1.0]])
    # saenopy's law is refused where the command line refuses it (derivations, networks).
    saen = fibernet.Model(collagen())
    message = cli_error("derive", "far-field", *SAENOPY)
    with pytest.raises(fibernet.FiberError) as e:
        saen.derive("far-field")
    assert str(e.value) == message
    net = fibernet.generate(width=8, height=8, z=8, seed=1)
    with pytest.raises(fibernet.FiberError) as e:
        saen.network_uniaxial(net, max_stretch=1.01, steps=1)
    assert str(e.value) == message


@pytest.mark.parametrize(
    "flags,law",
    [
        (["--eta", "0.05", "--eps-star", "0.3"], lambda: fibernet.PaperLaw(0.05, 0.3)),
        (["--eta", "0.5"], lambda: fibernet.PaperLaw(0.5)),
        (["--law", "linear"], lambda: fibernet.LinearLaw()),
        (SAENOPY, collagen),
    ],
)
def test_limits_3d_equals_the_cli(flags, law):
    ref = cli_json("limits", "--dim", "3", *flags)
    got = fibernet.Model(law()).limits(dim=3)
    assert isinstance(got, fibernet.SphereLimits)
    assert_same_record(ref, got)
    for key in set(got.keys()) - set(ref):
        assert getattr(got, key) is None, key


@pytest.mark.parametrize(
    "flags,kwargs",
    [
        (["--contraction", "0.3"], {"contraction": 0.3}),
        (["--contraction", "0.2", "--outer", "10"], {"contraction": 0.2, "outer": 10.0}),
        (["--traction", "0.05"], {"traction": 0.05}),
    ],
)
def test_spherical_cell_equals_the_cli(flags, kwargs):
    ref = cli_json("cell", "--dim", "3", "--eta", "0.05", "--eps-star", "0.3", *flags)
    cell = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).cell(dim=3, **kwargs)
    assert cell.dim == 3 and cell.keys() == list(ref)
    for key, value in ref.items():
        if key == "fields":
            assert list(value) == cell.fields.keys()
            for f, column in value.items():
                assert_same_nested(column, getattr(cell.fields, f))
        else:
            assert same(value, cell[key]), key
    assert cell.s3_c == cell.s_c == cell["s3_c"]
    again = pickle.loads(pickle.dumps(cell))
    assert again.dim == 3 and again.traction == cell.traction
    at = cell.fields_at([1.5, 2.0])
    assert isinstance(at, fibernet.SphereCellFields) and at.s3.shape == (2,)


@pytest.mark.parametrize("reduced", ["0.3", "0.8"])
def test_stretch_thinning_equals_the_cli(reduced):
    flags = ["--eta", "0.05", "--eps-star", "0.3", "--dim", "3", "--lateral", "held"]
    ref = cli_json("uniaxial", *flags, "--reduced", reduced)
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    got = model.uniaxial(reduced=float(reduced), dim=3, lateral="held")
    assert isinstance(got, fibernet.HeldPoint) and got.lambda_y == 1.0
    assert set(ref) == set(got.keys())
    assert_same_record(ref, got)
    many = model.uniaxial(reduced=[float(reduced)], dim=3, lateral="held")
    assert many.sigma_yy.shape == (1,) and many.sigma_yy[0] == got.sigma_yy


def test_stretch_thinning_sweep_equals_the_cli():
    flags = ["--eta", "0.05", "--eps-star", "0.3", "--dim", "3", "--lateral", "held"]
    ref = cli_json("uniaxial", *flags, "--sweep", "4", "--max-strain", "0.2")
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).sweep(4, max_strain=0.2, dim=3, lateral="held")
    points = ref["points"]
    assert len(points) == 4 and got.sigma_yy.shape == (4,)
    for i, p in enumerate(points):
        for key, value in p.items():
            assert same(value, getattr(got, key)[i]), (key, i)


def test_held_collapse_and_the_default_held_sweep():
    # tests/data/held_collapse.json (tools/ref_held_collapse.py, mpmath): lz_c = 1.2729105428376287
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    c = model.held_collapse()
    assert abs(c["stretch"] / 1.272910542837628669069532 - 1) < 1e-14
    assert abs(c["reduced"] - 0.9097018094587622638975023) < 1e-13
    assert fibernet.Model(fibernet.PaperLaw(0.05, 0.3), kernel="unit").held_collapse() is None
    # Beyond it: the command line's one-line refusal, kind HeldCollapse.
    with pytest.raises(fibernet.FiberError, match="collapse stretch") as e:
        model.uniaxial(reduced=0.95, dim=3, lateral="held")
    assert e.value.kind == "HeldCollapse"
    # The default held sweep ends below lz_c and equals the command line's.
    flags = ["--eta", "0.05", "--eps-star", "0.3", "--dim", "3", "--lateral", "held"]
    ref = cli_json("uniaxial", *flags, "--sweep", "5")
    got = model.sweep(5, dim=3, lateral="held")
    assert got.stretch[-1] < c["stretch"]
    for i, p in enumerate(ref["points"]):
        for key, value in p.items():
            assert same(value, getattr(got, key)[i]), (key, i)


@pytest.mark.parametrize("flags,law", [
    (["--eta", "0.05", "--eps-star", "0.3"], lambda: fibernet.PaperLaw(0.05, 0.3)),
    (["--law", "linear"], lambda: fibernet.LinearLaw()),
])
def test_series_3d_equals_the_cli(flags, law):
    ref = cli_json("series", *flags, "--dim", "3", "--order", "5")
    got = fibernet.Model(law()).series(5, dim=3)
    for key in ("nu", "lambda_x", "rho", "e_zz"):
        assert_same_nested(ref[key], getattr(got, key))


def test_held_refusals():
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    message = cli_error("uniaxial", "--eta", "0.05", "--eps-star", "0.3", "--lateral", "held", "--reduced", "0.5")
    with pytest.raises(fibernet.FiberError) as e:
        model.uniaxial(reduced=0.5, lateral="held")
    assert str(e.value) == message
    with pytest.raises(fibernet.FiberError, match="possible values: free, held"):
        model.uniaxial(reduced=0.5, dim=3, lateral="fixed")


def test_spherical_traction_curve_equals_the_cli():
    ref = cli_json("cell", "--dim", "3", "--eta", "0.05", "--eps-star", "0.3", "--curve", "4")["points"]
    us = 0.3 * np.arange(1, 5) / 4
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    got = model.traction_curve(us, dim=3)
    assert isinstance(got, fibernet.SphereCellCurve) and got.traction.shape == (4,)
    assert got.keys() == [k for k in ref[0] if k != "fields"]
    for i, point in enumerate(ref):
        for key, value in point.items():
            if key != "fields":
                assert same(value, getattr(got, key)[i]), (key, i)
    # One number: floats, equal to the spherical cell at that contraction.
    one = model.traction_curve(0.15, dim=3)
    cell = model.cell(contraction=0.15, dim=3)
    assert isinstance(one.traction, float) and one.s3_c == cell.s3_c
    assert abs(one.traction - cell.traction) <= 1e-9 * cell.traction
    assert pickle.loads(pickle.dumps(got)).s3_c.tolist() == got.s3_c.tolist()
    with pytest.raises(fibernet.FiberError, match="dim"):
        model.traction_curve(0.1, dim=4)
