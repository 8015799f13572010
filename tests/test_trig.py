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


# --- the arctangent ------------------------------------------------------------------------------

#: Worst error of atan2_reduced over the sample below (seed 1: 0.5000 ulp; glibc's atan2 0.5006 on
#: the same pairs): the value is rounded once from about twice the working precision.
MAX_ATAN_ULP = 0.502


@jit
def _atan2_batch(y, x, out):
    for i in range(y.shape[0]):
        out[i] = _trig.atan2_reduced(y[i], x[i])


def _pairs(rng, n):
    """Every octant, |y| ~ |x| (the swap), ratios next to each table point k/16, tiny and huge ratios."""
    sign = lambda: rng.choice([-1.0, 1.0], n)  # noqa: E731
    x = rng.normal(size=n)
    near_k = x * (rng.integers(0, 17, n) / 16 * (1 + rng.uniform(-1e-13, 1e-13, n)) + rng.choice([0.0, 1 / 32, -1 / 32], n))
    ys = [rng.normal(size=n), x * (1 + rng.uniform(-1e-15, 1e-15, n)) * sign(), near_k, x * rng.uniform(-1e-9, 1e-9, n),
          x * 10.0 ** rng.uniform(-300, 300, n), sign() * 10.0 ** rng.uniform(-280, 280, n)]
    xs = [rng.normal(size=n), x, x, x, x, sign() * 10.0 ** rng.uniform(-280, 280, n)]
    y, x = np.concatenate(ys), np.concatenate(xs)
    swap = rng.random(y.size) < 0.5  # both orders: |y| > |x| takes pi/2 - atan
    return np.where(swap, x, y), np.where(swap, y, x)


def test_atan2_within_half_an_ulp_of_mpmath(rng):
    mpmath.mp.dps = 50
    y, x = _pairs(rng, 700)
    out = np.empty_like(y)
    _atan2_batch(y, x, out)
    worst = 0.0
    for yv, xv, v in zip(y.tolist(), x.tolist(), out.tolist()):
        if _trig.atan2_in_range(yv, xv) and yv != 0:  # (mpmath has no -0: atan2(-0, x < 0) is -pi, as libm's)
            exact = mpmath.atan2(yv, xv)
            worst = max(worst, _ulps(v, exact) if exact != 0 else abs(v) / 5e-324)
    assert worst <= MAX_ATAN_ULP


def test_atan_table_is_atan_of_sixteenths():
    mpmath.mp.dps = 50
    for k in range(17):
        exact = mpmath.atan(mpmath.mpf(k) / 16)
        assert _trig._ATAN_HI[k] == float(exact) and _trig._ATAN_LO[k] == float(exact - mpmath.mpf(_trig._ATAN_HI[k]))


def test_atan2_scalar_and_batch_paths_give_the_same_bits_and_libms_special_values(rng):
    y, x = _pairs(rng, 500)
    out = np.empty_like(y)
    _atan2_batch(y, x, out)
    assert np.array_equal(out, [_trig.atan2(a, b) for a, b in zip(y.tolist(), x.tolist())])
    assert [_trig.atan(v) for v in x.tolist()] == [_trig.atan2(v, 1.0) for v in x.tolist()]
    zeros = (0.0, -0.0)
    specials = [(a, b) for a in zeros for b in zeros] + [(1.0, -0.0), (-1.0, 0.0), (0.0, -1.0), (-0.0, -1.0), (-0.0, 2.0),
                                                         (math.inf, math.inf), (-math.inf, -3.0), (2.0, math.inf), (1e-320, 1.0),
                                                         (1e300, 1e-300), (5e-324, 5e-324), (1e295, -1e295)]
    for a, b in specials:
        ours, libm = _trig.atan2(a, b), math.atan2(a, b)
        assert ours == libm and math.copysign(1.0, ours) == math.copysign(1.0, libm), (a, b)
    assert math.isnan(_trig.atan2(math.nan, 1.0)) and math.isnan(_trig.atan(math.nan))
    assert _trig.atan(math.inf) == math.atan(math.inf) and _trig.atan(-0.0) == 0.0 and math.copysign(1.0, _trig.atan(-0.0)) < 0


def test_a_batch_kernel_redoes_rows_outside_the_arctangent_range_with_libm(rng):
    """A printed kernel with atan2 and atan of its inputs: the rows whose arguments are outside
    atan2_in_range (zeros, 1e300) get libm's values, listed and redone after the arithmetic loop."""
    import sympy as sp
    from test_codegen import _compiled

    from rotations.codegen.emit import render_kernel
    from rotations.derivations.kernel import Kernel

    a, b = sp.symbols("a b")
    kernel = Kernel(name="angles", summary="test kernel", inputs=(("v", (2,), (a, b)),), steps=(),
                    outputs=(("out", (2,), (sp.atan2(a, b), sp.atan(a))),))
    text = render_kernel(kernel)
    assert "redo_b[n_redo] = j" in text and "math.atan2(a, b)" in text and "math.atan(a)" in text
    namespace = _compiled(text)
    v = rng.normal(size=(euler.BLOCK + 40, 2))
    v[::7] = [0.0, -0.0]
    v[3::11] = [1e300, -1e300]
    v[5::13, 0] = 1e-300
    out = np.empty_like(v)
    assert namespace["angles"](v, out) == 0
    for (p, q), row in zip(v.tolist(), out.tolist()):
        assert row == [math.atan2(p, q) if not _trig.atan2_in_range(p, q) else _trig.atan2(p, q), _trig.atan(p)]
        assert row == list(namespace["angles_scalar"](p, q)[0])


@jit
def _fma_batch(a, b, c, out):
    for i in range(a.shape[0]):
        out[i] = _trig.fma(a[i], b[i], c[i])


def _fma_exact(a: float, b: float, c: float) -> float:
    """``a b + c`` rounded once, from exact rationals (``float(Fraction)`` rounds correctly)."""
    from fractions import Fraction

    exact = Fraction(a) * Fraction(b) + Fraction(c)
    return float(exact) if exact else (a * b + c)  # an exact zero: IEEE's sign rule, as a*b + c gives it


def test_fma_rounds_once_on_the_vectorised_path_and_from_python(rng):
    """Every operand scale, subnormal products and the kernels' own use (c = -fl(a b)): the compiled
    loop and the interpreted call agree with the exact value, bit for bit."""
    n = 4000
    a = rng.normal(size=n) * 2.0 ** rng.integers(-500, 480, n)
    b = rng.normal(size=n) * 2.0 ** rng.integers(-500, 480, n)
    c = np.where(rng.random(n) < 0.5, -(a * b), rng.normal(size=n) * np.abs(a * b) * 2.0 ** rng.integers(-60, 40, n))
    c[:50] = 0.0
    out = np.empty(n)
    _fma_batch(a, b, c, out)
    exact = np.array([_fma_exact(x, y, z) for x, y, z in zip(a.tolist(), b.tolist(), c.tolist())])
    assert np.isfinite(exact).all()
    assert out.tobytes() == exact.tobytes()
    assert [_trig.fma(x, y, z) for x, y, z in zip(a[:300].tolist(), b[:300].tolist(), c[:300].tolist())] == exact[:300].tolist()
    # the error term is exact where Dekker's product is: p + e == a b
    p = 0.1 * 0.3
    e = _trig.fma(0.1, 0.3, -p)
    from fractions import Fraction

    assert Fraction(p) + Fraction(e) == Fraction(0.1) * Fraction(0.3) and e != 0
