"""Shared helpers: the `fibernet` command line (the reference the bindings are compared with).

The binary is `$FIBERNET_BIN`, or `target/release/fibernet` of the repository (built with
`cargo build --release --bin fibernet` if it is missing). The bindings and the binary run the
same Rust code, so every number must agree to the last bit.
"""

import json
import math
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def _binary() -> str:
    env = os.environ.get("FIBERNET_BIN")
    if env:
        return env
    path = REPO / "target" / "release" / "fibernet"
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--bin", "fibernet"], cwd=REPO, check=True
        )
    return str(path)


BIN = _binary()


def cli(*args):
    """Run the binary; returns (exit code, stdout, stderr)."""
    r = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def cli_json(*args):
    """The JSON document the binary prints for `args` (which must succeed)."""
    rc, out, err = cli(*args, "--json")
    assert rc == 0, err
    return json.loads(out)


def cli_error(*args):
    """The one-line message of a failing command, without its `error: ` prefix."""
    rc, out, err = cli(*args)
    assert rc == 2 and out == "", (rc, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: "), err
    return lines[0][len("error: ") :]


def _normal(x) -> bool:
    return isinstance(x, float) and math.isfinite(x) and abs(x) >= 2.2250738585072014e-308


def same(json_value, py_value, logged=False):
    """True when a JSON value and a Python value are the same double, bit for bit.

    JSON `null` stands for `None` (an absent value), for a value that is not finite (serde_json
    writes NaN and inf as `null`, e.g. `local_exponent` where `u = 0` at a fixed outer boundary),
    or, for a `logged` quantity (one with its logarithm beside it), for a value a double cannot
    hold normally (0 or subnormal).
    """
    if json_value is None:
        if py_value is None:
            return True
        x = float(py_value)
        return not math.isfinite(x) or (logged and not _normal(x))
    if py_value is None:
        return False
    return float(json_value).hex() == float(py_value).hex()


def assert_same_record(json_obj, record, logged=(), skip=()):
    """Every key of the JSON object equals the record's attribute, bit for bit."""
    for key, value in json_obj.items():
        if key in skip:
            continue
        got = getattr(record, key)
        assert same(value, got, key in logged), (key, value, got)


@pytest.fixture(scope="session")
def paper_model():
    import fibernet

    return fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
