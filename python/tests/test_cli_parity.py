"""Every binding against the command line's JSON for the same inputs, to the last bit."""

import numpy as np
import pytest

import fibernet
from conftest import assert_same_record, cli, cli_json, same

# Quantities that can leave the double range near the lock (JSON null, logarithm beside).
LOGGED = {"lambda_x", "k", "rho", "sigma_zz", "e_zz", "e_tangent"}

LAWS = [
    # (CLI flags, Python law)
    (["--eta", "0.05", "--eps-star", "0.3"], lambda: fibernet.PaperLaw(0.05, 0.3)),
    (["--eta", "0.2", "--eps-star", "1"], lambda: fibernet.PaperLaw(0.2, 1.0)),
    (["--eta", "1e-3", "--eps-star", "inf"], lambda: fibernet.PaperLaw(1e-3)),
    (["--eta", "1"], lambda: fibernet.PaperLaw(1.0)),
    (["--law", "linear"], lambda: fibernet.PaperLaw.material_linear()),
]


@pytest.mark.parametrize("flags,law", LAWS)
def test_limits(flags, law):
    ref = cli_json("limits", *flags)
    got = fibernet.Model(law()).limits()
    assert_same_record(ref, got)
    # Keys absent from the JSON (no lock) are None in Python.
    for key in set(got.keys()) - set(ref):
        assert getattr(got, key) is None, key


def test_limits_vectorised_over_laws():
    etas = np.array([[1e-6, 0.01, 0.05], [0.2, 0.5, 1.0]])
    eps = np.array([0.3, 1.0, np.inf])
    got = fibernet.limits(etas, eps)
    assert got.n.shape == (2, 3) and got.n.dtype == np.float64
    for i in range(2):
        for j in range(3):
            e_flag = "inf" if np.isinf(eps[j]) else repr(float(eps[j]))
            ref = cli_json("limits", "--eta", repr(float(etas[i, j])), "--eps-star", e_flag)
            for key, value in ref.items():
                assert same(value, getattr(got, key)[i, j]), (key, i, j)
            if "nu_lock" not in ref:
                assert np.isnan(got.nu_lock[i, j]) and np.isnan(got.eps_star[i, j])


@pytest.mark.parametrize("kernel", ["virial", "unit"])
@pytest.mark.parametrize(
    "flags,kwargs",
    [
        (["--reduced", "0.5"], {"reduced": 0.5}),
        (["--reduced", "0.999"], {"reduced": 0.999}),
        (["--reduced", "0.99999"], {"reduced": 0.99999}),
        (["--reduced", "1e-6"], {"reduced": 1e-6}),
        (["--stretch", "1.15"], {"stretch": 1.15}),
    ],
)
def test_uniaxial_point(kernel, flags, kwargs):
    ref = cli_json("uniaxial", "--eta", "0.05", "--eps-star", "0.3", "--kernel", kernel, *flags)
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3), kernel=kernel)
    got = model.uniaxial(**kwargs)
    assert set(ref) == set(got.keys())
    assert_same_record(ref, got, logged=LOGGED)
    assert all(isinstance(getattr(got, k), float) for k in got.keys())


def test_uniaxial_near_lock_has_nulls_and_exact_logs():
    ref = cli_json("uniaxial", "--eta", "0.05", "--eps-star", "0.3", "--reduced", "0.99999")
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).uniaxial(reduced=0.99999)
    # This case is a real test of the null rule: lx ~ 1e-202 is normal, so use a deeper one.
    assert same(ref["ln_lambda_x"], got.ln_lambda_x)
    deep = cli_json("uniaxial", "--eta", "0.05", "--eps-star", "0.3", "--reduced", "0.9999999999")
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).uniaxial(reduced=0.9999999999)
    assert deep["lambda_x"] is None and got.lambda_x == 0.0
    assert deep["k"] is None and got.k == np.inf
    assert_same_record(deep, got, logged=LOGGED)


def test_uniaxial_without_lock_has_no_reduced():
    ref = cli_json("uniaxial", "--eta", "0.1", "--stretch", "1.4")
    got = fibernet.Model(fibernet.PaperLaw(0.1)).uniaxial(stretch=1.4)
    assert ref["reduced"] is None and got.reduced is None
    assert_same_record(ref, got, logged=LOGGED)


def test_uniaxial_array_matches_points():
    xs = np.array([[0.1, 0.5, 0.9], [0.99, 0.999, 0.3]])
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
    got = model.uniaxial(reduced=xs)
    assert got.nu.shape == xs.shape and got.nu.dtype == np.float64
    for idx in np.ndindex(xs.shape):
        ref = cli_json("uniaxial", "--eta", "0.05", "--eps-star", "0.3", "--reduced", repr(float(xs[idx])))
        for key, value in ref.items():
            assert same(value, getattr(got, key)[idx], key in LOGGED), (key, idx)


@pytest.mark.parametrize(
    "flags,law,kwargs",
    [
        (["--eta", "0.05", "--eps-star", "0.3"], lambda: fibernet.PaperLaw(0.05, 0.3), {}),
        (["--eta", "0.5", "--eps-star", "0.3", "--kernel", "unit"], None, {}),
        (["--eta", "0.05", "--max-strain", "0.5"], lambda: fibernet.PaperLaw(0.05), {"max_strain": 0.5}),
        (["--law", "linear", "--max-strain", "2"], lambda: fibernet.LinearLaw(), {"max_strain": 2.0}),
        (["--eta", "0.05", "--eps-star", "0.3", "--max-strain", "0.2"], lambda: fibernet.PaperLaw(0.05, 0.3), {"max_strain": 0.2}),
    ],
)
def test_sweep(flags, law, kwargs):
    ref = cli_json("uniaxial", *flags, "--sweep", "60")["points"]
    if law is None:
        model = fibernet.Model(fibernet.PaperLaw(0.5, 0.3), kernel="unit")
    else:
        model = fibernet.Model(law())
    got = model.sweep(60, **kwargs)
    assert got.nu.shape == (60,)
    for i, point in enumerate(ref):
        for key, value in point.items():
            g = getattr(got, key)[i]
            if value is None and key == "reduced":
                assert np.isnan(g)
            else:
                assert same(value, g, key in LOGGED), (key, i, value, g)


def test_linear_law_is_the_material_linear_paper_law():
    # The CLI's `--law linear` is PaperLaw.material_linear(); LinearLaw() is a second
    # implementation of the same law: equal to rounding (not necessarily to the bit).
    a = fibernet.Model(fibernet.LinearLaw()).sweep(30, max_strain=1.0)
    b = fibernet.Model(fibernet.PaperLaw.material_linear()).sweep(30, max_strain=1.0)
    np.testing.assert_allclose(a.nu, b.nu, rtol=1e-13)
    np.testing.assert_allclose(a.sigma_zz, b.sigma_zz, rtol=1e-13)


@pytest.mark.parametrize("flags,law", LAWS[:3])
def test_series(flags, law):
    ref = cli_json("series", *flags, "--order", "8")
    got = fibernet.Model(law()).series(8)
    for key, coeffs in ref.items():
        arr = getattr(got, key)
        assert arr.shape == (9,) and arr.dtype == np.float64
        assert all(same(a, b) for a, b in zip(coeffs, arr)), key


CELLS = [
    (["--contraction", "0.3", "--points", "40"], {"contraction": 0.3, "points": 40}, "virial"),
    (["--contraction", "0.3", "--outer", "55"], {"contraction": 0.3, "outer": 55.0}, "virial"),
    (["--traction", "0.02", "--points", "7", "--r-max", "30"], {"traction": 0.02, "points": 7, "r_max": 30.0}, "virial"),
    (["--contraction", "0.2"], {"contraction": 0.2}, "unit"),
    (["--contraction", "0.1", "--far-start", "1e6", "--points", "3"], {"contraction": 0.1, "far_start": 1e6, "points": 3}, "virial"),
]


@pytest.mark.parametrize("flags,kwargs,kernel", CELLS)
def test_cell(flags, kwargs, kernel):
    ref = cli_json("cell", "--eta", "0.05", "--eps-star", "0.3", "--kernel", kernel, *flags)
    model = fibernet.Model(fibernet.PaperLaw(0.05, 0.3), kernel=kernel)
    got = model.cell(**kwargs)
    assert set(ref) == set(got.keys())
    assert_same_record(ref, got, skip={"fields"})
    for key, values in ref["fields"].items():
        arr = getattr(got.fields, key)
        assert arr.shape == (len(values),) and arr.dtype == np.float64
        assert all(same(a, b) for a, b in zip(values, arr)), key
    # to_dict mirrors the JSON document.
    assert set(got.to_dict()["fields"]) == set(ref["fields"])


def test_cell_fields_at_equals_sampled_fields(paper_model):
    cell = paper_model.cell(contraction=0.3, points=12)
    again = cell.fields_at(cell.fields.r)
    for key in cell.fields.keys():
        assert np.array_equal(getattr(cell.fields, key), getattr(again, key)), key


def test_traction_curve():
    ref = cli_json("cell", "--eta", "0.05", "--eps-star", "0.3", "--curve", "6")["points"]
    us = 0.3 * np.arange(1, 7) / 6
    got = fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).traction_curve(us)
    assert got.traction.shape == (6,)
    for i, point in enumerate(ref):
        for key, value in point.items():
            if key == "fields":
                continue
            assert same(value, getattr(got, key)[i]), (key, i)


@pytest.mark.parametrize("topic", list(fibernet.topics()))
def test_derive(topic):
    rc, out, err = cli("derive", topic, "--eta", "0.05", "--eps-star", "0.3")
    assert rc == 0, err
    assert fibernet.Model(fibernet.PaperLaw(0.05, 0.3)).derive(topic) == out


def test_derive_unit_kernel():
    rc, out, _ = cli("derive", "far-field", "--eta", "0.2", "--eps-star", "0.5", "--kernel", "unit")
    assert rc == 0
    assert fibernet.Model(fibernet.PaperLaw(0.2, 0.5), kernel="unit").derive("far-field") == out


def test_topics_match_list():
    rc, out, _ = cli("derive", "--list")
    assert rc == 0
    listed = [line.split()[0] for line in out.splitlines()]
    assert listed == list(fibernet.topics())
    for line in out.splitlines():
        name = line.split()[0]
        assert line[len(name) :].strip() == fibernet.topics()[name].strip()


def test_figures(tmp_path):
    rc, out, err = cli("figures", "--out", tmp_path / "cli")
    assert rc == 0, err
    written = fibernet.figures(tmp_path / "py")
    assert [f.file for f in written] == [line.rsplit("/", 1)[1] for line in out.splitlines()]
    for f in written:
        assert (tmp_path / "py" / f.file).read_bytes() == (tmp_path / "cli" / f.file).read_bytes(), f.file
        assert f.series > 0 and f.title
        assert str(f.path).endswith(f.file)


def test_stress_matches_uniaxial_equilibrium(paper_model):
    # Not a CLI command: the lateral stress vanishes at the uniaxial solution (x = lz, y = lx),
    # and Sigma_zz is the point's sigma_zz, bit for bit (the same kernel call).
    p = paper_model.uniaxial(reduced=0.5)
    s_zz, s_xx = paper_model.stress(p.stretch, p.lambda_x)
    assert abs(s_xx) < 1e-15
    assert abs(s_zz / p.sigma_zz - 1) < 1e-14
