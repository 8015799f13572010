import functools
import os

import numpy as np
import pytest
from hypothesis import settings

from rotations import generated  # noqa: F401  (the modules wrapped below)

# Property tests draw new examples on every run, so a contributor's runs keep exploring; CI (CI=true)
# draws the same examples every time, so that a green run is reproducible and a red one is a change,
# not a new draw. A failure prints the example to rerun.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI") == "true":
    settings.load_profile("ci")

#: Batches up to this many rows are also run through the kernel's Python source (see below).
INTERPRETED_ROWS = 256


def _checked(name, kernel, n_inputs, n_outputs):
    """``kernel`` (compiled), plus, on small batches, its printed source run by the interpreter.

    Compiled code does not report floating-point events to ``np.errstate``, and the compiler may
    legally compute a guarded division on every row and discard the unguarded results (so the
    hardware flags say nothing either).  The source as printed is what the guards are written
    for: run as Python over NumPy scalars under ``np.errstate(all="raise")``, a division by zero,
    a sqrt of a negative or an overflow on any row, on either side of any branch, raises.  Its
    outputs must equal the compiled ones bit for bit: the compiler does not change the rounding.
    The interpreted run writes into NaN-filled outputs, so an element it skipped cannot pass, and
    its count of rows failing the printed screen must be the compiled one.  It runs on batches whose
    every row passes the screen: a failing row's outputs are meaningless (the API discards them).
    """
    source = kernel.py_func

    @functools.wraps(kernel)  # keeps __module__ and __name__, by which the API finds *_scalar
    def run(*args):
        result = kernel(*args)
        n = args[0].shape[0]
        if n <= INTERPRETED_ROWS and result == 0:
            arrays = n_inputs + n_outputs
            copies = [np.array(a, copy=True) for a in args[:n_inputs]]
            copies += [np.full_like(a, np.nan) for a in args[n_inputs:arrays]]
            with np.errstate(all="raise", under="ignore"):
                try:
                    count = source(*copies, *args[arrays:])
                except (FloatingPointError, ZeroDivisionError, ValueError, OverflowError) as exc:
                    raise FloatingPointError(f"generated kernel {name}, run as Python: {exc!r}") from exc
            assert count == 0, f"{name}: the interpreted screen failed {count} rows the compiled one passed"
            for compiled, interpreted in zip(args, copies):
                np.testing.assert_array_equal(compiled, interpreted, err_msg=f"{name}: compiled and interpreted outputs differ")
        return result

    return run


@pytest.fixture(autouse=True, scope="session")
def _kernels_checked_as_printed():
    # The generated SIGNATURES are printed from the kernels' specs, and `codegen --check` (test_codegen)
    # proves them current: reading them costs nothing, where building every kernel's SymPy spec again
    # cost each pytest worker most of a minute.
    mp = pytest.MonkeyPatch()
    for mod in generated.MODULES:
        module = mod.__name__.rsplit(".", 1)[1]
        for name, sig in mod.SIGNATURES.items():
            mp.setattr(mod, name, _checked(f"{module}.{name}", getattr(mod, name), len(sig.inputs), len(sig.outputs)))
    yield
    mp.undo()


@pytest.fixture(autouse=True)
def _raise_on_floating_point_events():
    """Every test runs under np.errstate(all="raise"): the single-input path, the validation and
    every NumPy step fail loudly on a floating-point event."""
    with np.errstate(all="raise"):
        yield


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)
