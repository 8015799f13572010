import numpy as np
import pytest


@pytest.fixture(autouse=True)
def _raise_on_floating_point_events():
    """Every test runs under np.errstate(all="raise"): a kernel that divides by zero, takes a
    sqrt of a negative or overflows on any branch fails loudly."""
    with np.errstate(all="raise"):
        yield


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)
