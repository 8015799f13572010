"""rotations._trig: the kernels' sine and cosine, against 50-digit mpmath and against libm's range."""
import math

import mpmath
import numpy as np
import pytest

import rotations as rot
from rotations import _trig
from rotations._jit import jit
from rotations.generated import euler

#: Worst error measured over 4*10^5 arguments (seed 1 of the sampler below, 0.58 ulp); glibc's
#: correctly rounded sin/cos measure 0.51 on the same sample.
MAX_ULP = 0.6


@jit
def _batch(x, s, c):
    for i in range(x.shape[0]):
        s[i], c[i] = _trig.sincos_reduced(x[i])


def _arguments(rng, n):
    """Uniform on growing ranges, and next to multiples of pi/2 (where the reduction cancels)."""
    near = np.pi / 2 * rng.integers(-(2**19), 2**19, n) * (1 + rng.uniform(-1e-15, 1e-15, n))
    return np.concatenate([rng.uniform(-4, 4, n), rng.uniform(-1e3, 1e3, n), rng.uniform(-_trig.LIMIT, _trig.LIMIT, n), near,
                           rng.uniform(-1e-8, 1e-8, n)])


def _ulps(value, exact):
    return float(abs(mpmath.mpf(value) - exact)) / math.ulp(float(exact))


def test_sin_and_cos_within_0_6_ulp_of_mpmath(rng):
    mpmath.mp.dps = 50
    xs = _arguments(rng, 800)
    s, c = np.empty_like(xs), np.empty_like(xs)
    _batch(xs, s, c)
    worst = 0.0
    for x, sv, cv in zip(xs.tolist(), s.tolist(), c.tolist()):
        worst = max(worst, _ulps(sv, mpmath.sin(x)), _ulps(cv, mpmath.cos(x)))
    assert worst <= MAX_ULP


def test_scalar_and_batch_paths_give_the_same_bits(rng):
    xs = np.concatenate([_arguments(rng, 2000), [0.0, -0.0, _trig.LIMIT, -_trig.LIMIT, 5e-324]])
    s, c = np.empty_like(xs), np.empty_like(xs)
    _batch(xs, s, c)
    assert np.array_equal(s, [_trig.sin(x) for x in xs.tolist()])
    assert np.array_equal(c, [_trig.cos(x) for x in xs.tolist()])
    assert math.copysign(1.0, _trig.sin(-0.0)) == -1.0 and _trig.cos(-0.0) == 1.0


@pytest.mark.parametrize("x", [np.nextafter(_trig.LIMIT, np.inf), 1e6, -3e9, 1e150, -1e300, math.inf, -math.inf, math.nan])
def test_beyond_the_limit_the_values_are_libms(x):
    if math.isfinite(x):
        assert (_trig.sin(x), _trig.cos(x)) == (math.sin(x), math.cos(x))
    else:  # compiled libm: NaN (Python's math raises instead)
        assert math.isnan(_trig.sin(x)) and math.isnan(_trig.cos(x))
    assert all(math.isfinite(v) for v in _trig.sincos_reduced(x))  # garbage-free: the kernels redo these rows


def test_a_batch_kernel_redoes_rows_beyond_the_limit_with_libm(rng):
    """In one block, angles on both sides of LIMIT: the generated loop after sincos_reduced puts libm's
    values in the rows beyond it, and the batch path equals the single-input path on every row."""
    angles = rng.uniform(-2e6, 2e6, euler.BLOCK + 37)
    angles[::5] = rng.uniform(-1, 1, angles[::5].size)
    out = np.empty((angles.size, 9))
    euler.rot_z(angles, out)
    for a, row in zip(angles.tolist(), out):
        assert row.tolist() == list(euler.rot_z_scalar(a)[0])
        assert (row[0], row[3]) == (math.cos(a), math.sin(a)) or abs(a) <= _trig.LIMIT
    assert np.array_equal(rot.rot_z(angles), out.reshape(-1, 3, 3))
