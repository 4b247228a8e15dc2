"""Bad input: `fibernet.FiberError` (a `ValueError`) with the command line's one-line message;
panics become `RuntimeError`, never an abort."""

import math
import subprocess
import sys

import numpy as np
import pytest

import fibernet
from conftest import cli_error

PAPER = fibernet.Model(fibernet.PaperLaw(0.05, 0.3))
BILINEAR = fibernet.Model(fibernet.PaperLaw(0.05))

# (CLI arguments, the same request in Python, the variant's name). Each of these reaches the
# library (or the CLI's own checks after parsing) in the binary, so the messages must be equal.
PARITY = [
    ("uniaxial --eta 0.05 --reduced 0.5", lambda: BILINEAR.uniaxial(reduced=0.5), "ReducedOutOfRange"),
    ("uniaxial --eta 0.05 --eps-star 0.3 --stretch 1.5", lambda: PAPER.uniaxial(stretch=1.5), "StretchOutOfRange"),
    ("uniaxial --eta 0.05 --eps-star 1e300 --stretch 1e300",
     lambda: fibernet.Model(fibernet.PaperLaw(0.05, 1e300)).uniaxial(stretch=1e300), "StretchOutOfRange"),
    ("uniaxial --eta 0.05 --eps-star 0.3 --sweep 10 --max-strain 0.5",
     lambda: PAPER.sweep(10, max_strain=0.5), "OutOfRange"),
    ("uniaxial --eta 0.05 --sweep 10", lambda: BILINEAR.sweep(10), "Argument"),
    ("series --eta 1e-300 --order 24",
     lambda: fibernet.Model(fibernet.PaperLaw(1e-300)).series(24), "OutOfRange"),
    ("cell --eta 0.05 --eps-star 0.3 --contraction 0.3 --outer 55 --r-max 60",
     lambda: PAPER.cell(contraction=0.3, outer=55, r_max=60), "Argument"),
    ("cell --eta 0.05 --eps-star 0.3 --contraction 0.3 --r-max 20000",
     lambda: PAPER.cell(contraction=0.3, r_max=20000), "Argument"),
    ("derive nosuch --eta 0.05 --eps-star 0.3", lambda: PAPER.derive("nosuch"), "Argument"),
]


@pytest.mark.parametrize("args,call,kind", PARITY, ids=[p[0] for p in PARITY])
def test_message_equals_the_cli(args, call, kind):
    expected = cli_error(*args.split())
    with pytest.raises(fibernet.FiberError) as info:
        call()
    assert str(info.value) == expected
    assert info.value.kind == kind
    assert isinstance(info.value, ValueError)


# Inputs the CLI refuses in its argument parser (clap's own wording there); the bindings give the
# library's message for the same error, in the same form as the rest.
@pytest.mark.parametrize(
    "call,message,kind",
    [
        (lambda: fibernet.PaperLaw(1.5, 0.3), "--eta must be in (0, 1], got 1.5", "EtaOutOfRange"),
        (lambda: fibernet.PaperLaw(math.nan), "--eta must be in (0, 1], got NaN", "EtaOutOfRange"),
        (lambda: fibernet.PaperLaw(0.5, -1.0), "--eps-star must be > 0 (or inf), got -1", "EpsStarOutOfRange"),
        (lambda: fibernet.PaperLaw.bilinear(0.0), "--eta must be in (0, 1], got 0", "EtaOutOfRange"),
        (lambda: PAPER.uniaxial(reduced=1.0), "--reduced must be in (0, 1) and needs a finite --eps-star, got 1", "ReducedOutOfRange"),
        (lambda: PAPER.sweep(0), "--sweep must be in 1.., got 0", "OutOfRange"),
        (lambda: PAPER.cell(contraction=1.2), "--contraction must be in (0, 1), got 1.2", "OutOfRange"),
        (lambda: PAPER.cell(traction=-1.0), "--traction must be in (0, inf), got -1", "OutOfRange"),
        (lambda: PAPER.cell(contraction=0.3, outer=0.5, r_max=0.5), "--outer must be in (1, inf), got 0.5", "OutOfRange"),
        (lambda: PAPER.law.tension(0.3), "a fiber reaches its lock: stretch 1.3 at or beyond 1 + eps* = 1.3", "BeyondLock"),
    ],
)
def test_library_messages(call, message, kind):
    with pytest.raises(fibernet.FiberError) as info:
        call()
    assert str(info.value) == message
    assert info.value.kind == kind


def test_bad_element_of_an_array_names_it():
    with pytest.raises(ValueError, match=r"^--reduced must be in \(0, 1\) and needs a finite --eps-star, got 1.5$"):
        PAPER.uniaxial(reduced=np.array([0.5, 1.5, 0.7]))


def test_argument_errors():
    with pytest.raises(fibernet.FiberError, match="exactly one of stretch=, reduced=, strain="):
        PAPER.uniaxial(stretch=1.1, reduced=0.5)
    with pytest.raises(fibernet.FiberError, match="exactly one of stretch=, reduced=, strain="):
        PAPER.uniaxial()
    with pytest.raises(fibernet.FiberError, match="exactly one of contraction=, traction="):
        PAPER.cell()
    with pytest.raises(fibernet.FiberError, match=r"invalid value 'viral' for 'kernel' \[possible values: virial, unit\]"):
        fibernet.Model(fibernet.PaperLaw(0.05), kernel="viral")
    with pytest.raises(fibernet.FiberError, match="cannot be broadcast together"):
        fibernet.limits(np.ones(3) * 0.5, np.ones(4))
    with pytest.raises(TypeError, match="law must be a fibernet.PaperLaw, fibernet.LinearLaw or fibernet.SaenopyLaw, got str"):
        fibernet.Model("paper")
    with pytest.raises(TypeError, match="reduced must be a number or an array of numbers"):
        PAPER.uniaxial(reduced="half")


def test_series_order_zero_is_refused():
    with pytest.raises(fibernet.FiberError):
        PAPER.series(0)


def test_fields_outside_the_solved_domain():
    cell = PAPER.cell(contraction=0.3, points=0)
    with pytest.raises(fibernet.FiberError) as info:
        cell.fields_at([2.0, 1e9])
    assert info.value.kind == "OutOfRange"


@pytest.mark.parametrize("detach", [False, True])
def test_a_panic_is_a_runtime_error(detach):
    with pytest.raises(RuntimeError, match=r"^internal error \(a Rust panic\): boom; please report it$"):
        fibernet._core._panic("boom", detach)
    # The interpreter goes on, and the module still works.
    assert PAPER.limits().nu_c > 1


def test_a_panic_does_not_abort_the_interpreter():
    # In a fresh process: the exit code is Python's, not SIGABRT's.
    code = (
        "import fibernet\n"
        "try:\n    fibernet._core._panic('boom', True)\n"
        "except RuntimeError:\n    print('caught')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "caught", r.stderr
