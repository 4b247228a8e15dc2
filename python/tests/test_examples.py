"""The tour runs end to end with a non-interactive backend and writes its plots."""

import os
import pathlib
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def test_tour(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run(
        [sys.executable, str(EXAMPLES / "tour.py"), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr
    for name in ["uniaxial-sweep.png", "cell-fields.png", "n-eta.png"]:
        data = (tmp_path / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 10_000, name
    # As many panels as the repository's committed gallery (docs/figures), which
    # `fibernet figures` regenerates.
    gallery = EXAMPLES.parents[1] / "docs" / "figures"
    assert len(list((tmp_path / "figures").glob("*.svg"))) == len(list(gallery.glob("*.svg")))
    assert "nu(lz = 1.02): series" in r.stdout
