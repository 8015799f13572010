"""Reliability round three (issue 26): each class of input an adversarial battery found failing.

Every test draws the class (magnitudes, scales, shapes, thread counts) rather than the one value
quoted in the issue; the conftest runs each under ``np.errstate(all="raise")``, so none may depend
on the caller's floating-point error state either.
"""
from __future__ import annotations

import math
import threading
import tracemalloc

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotations as rot
from rotations import Rotation, Slerp, _threads
from rotations.generated import ops as gen_ops
from rotations.generated import quaternion as gen_quat
from rotations.generated import so3 as gen_so3
from rotations.spec import ROTVEC_MAGNITUDE

EPS = 2.0**-52
FEW = settings(max_examples=30, deadline=None)

component = st.one_of(st.floats(-1, 1, allow_nan=False), st.sampled_from([1e-300, -5e-324, 1e-160]))
finite_unit = st.tuples(*[component] * 3).filter(lambda v: max(map(abs, v)) > 0.05)


def _unit(v):
    v = np.asarray(v, dtype=float)
    with np.errstate(under="ignore"):  # the test's own arithmetic: a tiny component's square underflows
        return v / np.linalg.norm(v)


def _exact_orthogonality(R):
    """max |R R^T - I| in eps with 64-bit-mantissa products, so that the measure adds no error of its own."""
    L = np.asarray(R, dtype=np.longdouble)
    return float(np.abs(L @ np.swapaxes(L, -1, -2) - np.eye(3)).max()) / EPS


def _mp_quat(w, prec):
    """The exact (cos(t/2), sin(t/2) w/t) of a float vector w, t = |w| in ``prec`` bits."""
    with mpmath.workprec(prec):
        W = [mpmath.mpf(float(x)) for x in w]
        t = mpmath.sqrt(sum(x * x for x in W))
        return [mpmath.cos(t / 2)] + [mpmath.sin(t / 2) / t * x for x in W]


def _mp_matrix(q, prec):
    with mpmath.workprec(prec):
        w, x, y, z = q
        return np.array([
            [float(w * w + x * x - y * y - z * z), float(2 * (x * y - w * z)), float(2 * (x * z + w * y))],
            [float(2 * (x * y + w * z)), float(w * w - x * x + y * y - z * z), float(2 * (y * z - w * x))],
            [float(2 * (x * z - w * y)), float(2 * (y * z + w * x)), float(w * w - x * x - y * y + z * z)],
        ])  # fmt: skip


# --- 1. large rotation vectors -----------------------------------------------------------------

magnitude = st.floats(0.0, math.log10(ROTVEC_MAGNITUDE) - 1e-9)


@FEW
@given(finite_unit, magnitude, st.integers(0, 2**32 - 1))
def test_exp_map_is_exact_and_orthogonal_at_every_accepted_magnitude(v, k, seed):
    rng = np.random.default_rng(seed)
    w = rng.normal(size=(64, 3))
    w = w / np.abs(w).max(axis=1, keepdims=True) * 10.0**k * rng.uniform(0.5, 1.0, (64, 1))
    with np.errstate(under="ignore"):  # the test's own product
        w[0] = _unit(v) * 10.0**k  # and the drawn direction
    w = np.clip(w, -np.nextafter(ROTVEC_MAGNITUDE, 0), np.nextafter(ROTVEC_MAGNITUDE, 0))
    R, q = rot.exp_map(w), rot.rotvec_to_quat(w)
    assert _exact_orthogonality(R) <= 8
    assert float(np.abs((q.astype(np.longdouble) ** 2).sum(-1) - 1).max()) <= 4 * EPS
    for i in (0, 1, 2):  # against the exact exp: |w| < 2**54 needs 54 + 60 bits
        ref = _mp_quat(w[i], 200)
        assert np.abs(R[i] - _mp_matrix(ref, 200)).max() <= 4 * EPS, (w[i], k)
        np.testing.assert_array_equal(rot.exp_map(w[i]), R[i])  # the single path rounds alike
    m = Rotation.from_rotvec(w).as_matrix()
    np.testing.assert_array_equal(m, R)


@pytest.mark.parametrize("bad", [ROTVEC_MAGNITUDE, 3e16, 1e20, 1e100, 1e149])
def test_rotation_vectors_beyond_the_exact_domain_are_refused_naming_w(bad):
    for call in (rot.exp_map, rot.rotvec_to_quat, lambda w: Rotation.from_rotvec(w).as_quat()):
        for w in ([bad, 0.0, 0.0], [[0.1, 0.2, 0.3], [0.0, -bad, 1.0]]):
            with pytest.raises(ValueError, match=r"^w has an entry of magnitude above 1e\+16 \(rotation vectors are exact"):
                call(w)


@FEW
@given(finite_unit, st.floats(0.0, 149.9))
def test_jacobians_are_exact_at_every_accepted_magnitude(v, k):
    with np.errstate(under="ignore"):  # the test's own product
        w = _unit(v) * 10.0**k
    with mpmath.workprec(700):  # |w| up to 2**500: its angle modulo 2 pi needs 560 bits
        W = [mpmath.mpf(float(x)) for x in w]
        t = mpmath.sqrt(sum(x * x for x in W))
        a, b = (1 - mpmath.cos(t)) / t**2, (t - mpmath.sin(t)) / t**3
        S = mpmath.matrix([[0, -W[2], W[1]], [W[2], 0, -W[0]], [-W[1], W[0], 0]])
        refs = {f: np.array((mpmath.eye(3) + s * a * S + b * S * S).tolist(), dtype=float) for f, s in ((rot.left_jacobian, 1), (rot.right_jacobian, -1))}
    for f, ref in refs.items():
        assert np.abs(f(w) - ref).max() <= 4 * EPS
        assert np.abs(f(np.stack([w, w]))[1] - ref).max() <= 4 * EPS


def _mp_power_quat(axis, angle, n):
    """The exact quaternion of the rotation by n * angle (both floats, the product exact) about axis."""
    with mpmath.workprec(1300):
        h = mpmath.mpf(float(n)) * mpmath.mpf(float(angle)) / 2
        c, s = mpmath.cos(h), mpmath.sin(h)
        q = np.array([float(c)] + [float(s * mpmath.mpf(float(a))) for a in axis])
    return q if q[0] >= 0 else -q


@FEW
@given(finite_unit, st.floats(1e-3, 3.0), st.floats(-300.0, 300.0), st.booleans())
def test_power_is_a_rotation_and_exact_for_every_finite_product(v, angle, k, negative):
    n = (-1.0 if negative else 1.0) * 10.0**k
    with np.errstate(under="ignore"):  # the test's own product
        w = _unit(v) * angle
    r = Rotation.from_rotvec(w)
    axis, t = r.as_axis_angle()
    if not math.isfinite(n * t):
        with pytest.raises(ValueError, match="^n is too large"):
            r**n
        return
    q = (r**n).as_quat()
    assert abs(float((q.astype(np.longdouble) ** 2).sum()) - 1) <= 4 * EPS
    want = _mp_power_quat(axis, t, n)
    err = min(np.abs(q - want).max(), np.abs(q + want).max())
    assert err <= 8 * EPS, (n, t, q, want)
    qb = (Rotation.from_rotvec(np.stack([w] * 2)) ** n).as_quat()
    np.testing.assert_array_equal(qb[1], q)


@pytest.mark.parametrize("n", [math.nan, math.inf, -math.inf, 10**400])
def test_power_refuses_a_non_finite_exponent_naming_n(n):
    with pytest.raises(ValueError, match="^n must be finite"):
        Rotation.from_rotvec([0.1, 0.2, 0.3]) ** n


@FEW
@given(finite_unit, st.floats(-300.0, 300.0), st.floats(-149.9, 149.9), st.booleans())
def test_from_axis_angle_takes_any_axis_length_and_any_angle(v, axis_exp, angle_exp, negative):
    with np.errstate(under="ignore"):  # the test's own scaling
        axis = np.array(v) * 10.0**axis_exp
    angle = (-1.0 if negative else 1.0) * 10.0**angle_exp
    want = rot.axis_angle_to_matrix(axis, angle)  # the kernel scales the axis and halves the exact angle
    got = Rotation.from_axis_angle(axis, angle).as_matrix()
    assert np.abs(got - want).max() <= 8 * EPS, (axis, angle)
    assert _exact_orthogonality(got) <= 8


# --- 2. the thread pool grown by concurrent calls ------------------------------------------------


@pytest.mark.parametrize("threads", [3, 8, 16])
def test_concurrent_calls_that_grow_the_pool(threads):
    before = rot.set_num_threads(threads)
    try:
        for _ in range(2):
            with _threads._lock:
                _threads._pool, _threads._pool_size = None, 0  # every caller sees the pool grow
            w = [np.full((rows, 3), 0.1 * (k + 1)) for k, rows in enumerate([16384, 24576, 32768, 49152, 65536] * 2)]
            errors, results = [], {}

            def call(k):
                try:
                    results[k] = rot.exp_map(w[k])
                except Exception as exc:  # noqa: BLE001 - any exception is the failure reported
                    errors.append(repr(exc))

            workers = [threading.Thread(target=call, args=(k,)) for k in range(len(w))]
            for t in workers:
                t.start()
            for t in workers:
                t.join()
            assert not errors, errors
            for k, x in enumerate(w):
                np.testing.assert_array_equal(results[k][-1], rot.exp_map(x[-1]))
    finally:
        rot.set_num_threads(before)


# --- 3, 4. align_vectors at extreme scales and near antiparallel ---------------------------------


@FEW
@given(st.floats(-290.0, 290.0), st.floats(-290.0, 290.0), st.floats(-300.0, 307.0), st.integers(0, 2**32 - 1))
def test_align_vectors_is_scale_invariant(ka, kb, kw, seed):
    rng = np.random.default_rng(seed)
    truth = Rotation.random(rng=rng)
    b = rng.uniform(-1, 1, size=(5, 3))
    a = truth.apply(b) + 1e-3 * rng.uniform(-1, 1, size=(5, 3))
    w = rng.uniform(0.5, 1.0, 5)
    r0, rssd0 = Rotation.align_vectors(a, b, weights=w)
    sa, sb, sw = 10.0**ka, 10.0**kb, 10.0**kw
    with np.errstate(under="ignore"):  # the test's own scaling
        a1, b1, w1 = a * sa, b * sb, w * sw
    r1, _ = Rotation.align_vectors(a1, b1, weights=w1)
    assert r1.approx_equal(r0, atol=1e-12)
    s = 2.0 ** round(min(ka, kb) * 3.3)  # the residual scales with one common factor of a and b
    _, rssd2 = Rotation.align_vectors(a * s, b * s, weights=w)
    assert rssd2 == pytest.approx(rssd0 * s, rel=1e-9)
    p1, _ = Rotation.align_vectors(a1[0], b1[0])  # a single pair: the shortest arc
    p0, _ = Rotation.align_vectors(a[0], b[0])
    assert p1.approx_equal(p0, atol=1e-14)


@pytest.mark.parametrize("scale", [5e-324, 1e-300, 1e-200, 1e-150, 1e-100, 1e100, 1e200, 9.9e299])
def test_align_vectors_identical_frames_at_any_scale(scale):
    r, rssd = Rotation.align_vectors(np.eye(3) * scale, np.eye(3) * scale)
    assert r.approx_equal(Rotation.identity(), atol=1e-15) and rssd <= 1e-15 * scale * 3
    r, rssd = Rotation.align_vectors([[scale, 0, 0]], [[0, scale, 0]])
    assert r.approx_equal(Rotation.from_rotvec([0, 0, -np.pi / 2]), atol=1e-15)


@FEW
@given(st.floats(-300.0, -1.0), st.sampled_from([0, 1, 2]), st.booleans())
def test_align_vectors_near_antiparallel_is_exact(k, axis, flip):
    d = 10.0**k
    e = np.eye(3)[axis]
    n = np.eye(3)[(axis + 1) % 3] * (-d if flip else d)
    a, b = e, -e + n  # exact floats: the rotation by pi - atan(d) about the normal b x a
    r, _ = Rotation.align_vectors(a, b)
    want = np.cross(n / d, e) * (math.pi - math.atan(d))  # the unit normal b x a / |b x a|
    assert np.abs(r.as_rotvec() - want).max() <= 4 * EPS * math.pi


# --- 6, 9, 13. argument checks -------------------------------------------------------------------

EULER_CALLS = {
    "euler_to_matrix": lambda d: rot.euler_to_matrix([0.1, 0.2, 0.3], degrees=d),
    "euler_to_matrix(zyz)": lambda d: rot.euler_to_matrix([0.1, 0.2, 0.3], "zyz", degrees=d),
    "matrix_to_euler": lambda d: rot.matrix_to_euler(np.eye(3), degrees=d),
    "matrix_to_euler(ZYX)": lambda d: rot.matrix_to_euler(np.eye(3), "ZYX", degrees=d),
    "euler_to_quat": lambda d: rot.euler_to_quat([0.1, 0.2, 0.3], degrees=d),
    "quat_to_euler": lambda d: rot.quat_to_euler([1.0, 0.0, 0.0, 0.0], degrees=d),
}


@pytest.mark.parametrize("name", list(EULER_CALLS))
@pytest.mark.parametrize("bad", ["False", "yes", [False], 1.0, 0, 1, None, np.array([True, False]), np.array(True)])
def test_degrees_must_be_true_or_false(name, bad):
    with pytest.raises(TypeError, match="^degrees must be True or False"):
        EULER_CALLS[name](bad)


@pytest.mark.parametrize("name", list(EULER_CALLS))
def test_degrees_accepts_bools(name):
    np.testing.assert_array_equal(EULER_CALLS[name](np.True_), EULER_CALLS[name](True))
    np.testing.assert_array_equal(EULER_CALLS[name](np.False_), EULER_CALLS[name](False))


ATOL_CALLS = [
    lambda t: rot.log_map(np.eye(3), atol=t),
    lambda t: rot.log_map(np.stack([np.eye(3)] * 2), atol=t),
    lambda t: rot.vee(np.zeros((3, 3)), atol=t),
    lambda t: rot.angle_between(np.eye(3), np.eye(3), atol=t),
    lambda t: rot.matrix_to_euler(np.eye(3), atol=t),
    lambda t: rot.matrix_to_euler(np.eye(3), "zxz", atol=t),
    lambda t: rot.matrix_to_axis_angle(np.eye(3), atol=t),
    lambda t: rot.matrix_to_quat(np.eye(3), atol=t),
    lambda t: rot.is_rotation(np.eye(3), atol=t),
    lambda t: Rotation.from_matrix(np.eye(3), atol=t),
    lambda t: Rotation.identity().approx_equal(Rotation.identity(), atol=t),
]


@FEW
@given(st.integers(309, 2000), st.sampled_from(range(len(ATOL_CALLS))), st.booleans())
def test_huge_integer_atol_is_refused_naming_atol(digits, k, negative):
    value = (-1 if negative else 1) * 10**digits
    with pytest.raises(ValueError, match="^atol must be a finite non-negative number"):
        ATOL_CALLS[k](value)


@pytest.mark.parametrize("rng", [True, False, np.True_])
def test_random_refuses_a_bool_seed(rng):
    with pytest.raises(TypeError, match="^rng must be"):
        Rotation.random(rng=rng)


@given(st.integers(max_value=-1))
def test_random_refuses_a_negative_seed_naming_rng(seed):
    with pytest.raises(ValueError, match="^rng must be a non-negative int seed"):
        Rotation.random(2, rng=seed)


@pytest.mark.parametrize("bad", [None, 1, 2.5, object()])
def test_concatenate_refuses_a_non_sequence_naming_rotations(bad):
    with pytest.raises(TypeError, match="^rotations must be a sequence of Rotation objects"):
        Rotation.concatenate(bad)


# --- 7, 11. weights of any magnitude, and the caller's errstate -------------------------------


@FEW
@given(st.floats(-323.0, 308.25), st.integers(0, 2**32 - 1))
def test_mean_does_not_depend_on_the_weights_scale(k, seed):
    rng = np.random.default_rng(seed)
    r = Rotation.from_rotvec(rng.normal(size=(6, 3)) * 0.3)
    w = rng.uniform(0.25, 1.0, 6)
    want = r.mean(weights=w)
    with np.errstate(all="ignore"):  # the test's own scaling
        scaled = np.minimum(w * 10.0**k, np.finfo(float).max)
    if not scaled.max() > 0:
        return
    got = r.mean(weights=scaled)
    # the weights' own rounding at the scale (subnormals keep few bits): compare to the rounded weights
    assert got.approx_equal(r.mean(weights=scaled / scaled.max()), atol=1e-14)
    if scaled.min() > 1e-300:
        assert got.approx_equal(want, atol=1e-12)


@pytest.mark.parametrize("w", [[5e-324, 5e-324], [np.finfo(float).max] * 2, [1e308, 1e308], [np.finfo(float).max, 5e-324]])
def test_mean_with_extreme_weights(w):
    r = Rotation.from_rotvec([[0.0, 0, 0.1], [0.0, 0, 0.3]])
    want = 0.2 if w[0] == w[1] else 0.1
    assert r.mean(weights=w).approx_equal(Rotation.from_rotvec([0, 0, want]), atol=1e-12)


@FEW
@given(st.floats(300.0, 308.25), st.floats(0.0, 1.0))
def test_slerp_when_the_key_span_overflows(k, f):
    top = min(10.0**k, np.finfo(float).max)
    keys = Rotation.from_rotvec([[0.0, 0, 0], [0.0, 0, 1.0]])
    s = Slerp([-top, top], keys)
    np.testing.assert_allclose(s(0.0).as_rotvec(), [0, 0, 0.5], atol=4 * EPS)
    t = -top + f * top * 2 if f < 0.5 else top - (1 - f) * top * 2
    assert np.abs(s(t).as_rotvec() - [0, 0, f]).max() <= 1e-12
    assert np.abs(s(np.array([t, 0.0, top])).as_rotvec()[:, 2] - [f, 0.5, 1.0]).max() <= 1e-12


@FEW
@given(st.floats(-300.0, 300.0), st.integers(0, 2**32 - 1))
def test_nearest_rotation_is_scale_invariant(k, seed):
    """At any magnitude the polar factor is that of the same matrix brought near 1 by an exact power
    of two, bit for bit (the scaling before the SVD is exact).  Not within a few eps of the polar
    factor of M itself: M * 10**k rounds M's entries, which moves the polar factor by their rounding
    times the matrix's conditioning (2.3e-15 at k = 27.5, seed 4344)."""
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(4, 3, 3)) + 2 * np.eye(3)
    X = M * 10.0**k
    want = rot.nearest_rotation(np.ldexp(X, -round(k * math.log2(10))))
    np.testing.assert_array_equal(rot.nearest_rotation(X), want)
    np.testing.assert_array_equal(rot.nearest_rotation(X[0]), want[0])
    q = Rotation.from_matrix(X, orthonormalize=True)
    assert q.approx_equal(Rotation.from_matrix(want), atol=1e-14).all()


def test_nearest_rotation_states_its_domain_and_refuses_rank_one_at_any_scale():
    for s in (1e-300, 1.0, 1e300):
        with pytest.raises(ValueError, match="^M has rank below 2"):
            rot.nearest_rotation(np.diag([1.0, 0.0, 0.0]) * s)


# --- 12. more than 32 batch dimensions ---------------------------------------------------------


@given(st.integers(33, 62))
@settings(max_examples=10, deadline=None)
def test_many_batch_dimensions_broadcast(ndim):
    a = np.zeros((1,) * (ndim - 1) + (4,))
    a[..., 0] = 1.0
    b = np.broadcast_to(np.array([0.0, 1.0, 0.0, 0.0]), (2,) + (1,) * (ndim - 2) + (4,))
    out = rot.quat_multiply(a, b)
    assert out.shape == (2,) + (1,) * (ndim - 2) + (4,)
    np.testing.assert_array_equal(out.reshape(-1, 4), [[0.0, 1.0, 0.0, 0.0]] * 2)
    r = Rotation.from_quat(a) * Rotation.from_quat(np.ascontiguousarray(b))
    assert r.shape == out.shape[:-1]


@pytest.mark.parametrize("ndim", [33, 40])
def test_batch_shapes_that_do_not_broadcast_name_the_arguments(ndim):
    with pytest.raises(ValueError, match="^cannot broadcast p batch shape .* with q batch shape"):
        rot.quat_multiply(np.ones((2,) + (1,) * ndim + (4,)), np.ones((3,) + (1,) * ndim + (4,)))


@pytest.mark.parametrize("call", [rot.exp_map, rot.hat, rot.left_jacobian, lambda w: Rotation.from_rotvec(w).as_matrix()])
def test_outputs_beyond_numpys_dimension_limit_name_the_argument(call):
    assert call(np.zeros((1,) * 62 + (3,))).ndim == 64
    with pytest.raises(ValueError, match="^(w has 63 batch dimensions|the rotations' 63 batch dimensions)"):
        call(np.zeros((1,) * 63 + (3,)))
    assert rot.rotvec_to_quat(np.zeros((1,) * 63 + (3,))).ndim == 64  # (..., 4) fits


# --- 14. one compiled signature per kernel, whatever the input's layout ---------------------------


def _layouts(x):
    ro = x.copy()
    ro.flags.writeable = False
    big = np.zeros(x.shape[:-1] + (x.shape[-1] + 1,))
    big[..., 1:] = x
    return {
        "C": x, "F": np.asfortranarray(x), "reversed": x[::-1], "read-only": ro, "strided": big[..., 1:],
        "every other row": np.repeat(x, 2, axis=0)[::2], "broadcast": np.broadcast_to(x[:1], x.shape),
    }  # fmt: skip


def _dispatcher(f):
    while not hasattr(f, "signatures"):  # the conftest wraps each kernel (a numba dispatcher has __wrapped__ too)
        f = f.__wrapped__
    return f


@pytest.mark.parametrize("rows", [5, 20000])
def test_every_layout_runs_one_compiled_signature(rows, rng):
    w = rng.normal(size=(rows, 3))
    q = rot.rotvec_to_quat(w)
    R = rot.exp_map(w)
    kernels = [
        _dispatcher(k)
        for k in (gen_so3.exp_map, gen_quat.quat_multiply, gen_quat.quat_to_matrix, gen_so3.rotation_residual, gen_ops.quat_apply, gen_ops.quat_compose)
    ]
    rot.quat_multiply(q, q), rot.quat_to_matrix(q), rot.is_rotation(R), Rotation.from_quat(q).apply(w), Rotation.from_quat(q) * Rotation.from_quat(q)
    before = [set(k.signatures) for k in kernels]
    for name, x in _layouts(w).items():
        np.testing.assert_array_equal(rot.exp_map(x), rot.exp_map(np.array(x)), err_msg=name)
    for name, x in _layouts(q).items():
        np.testing.assert_array_equal(rot.quat_multiply(x, q), rot.quat_multiply(np.array(x), q), err_msg=name)
        np.testing.assert_array_equal(rot.quat_to_matrix(x), rot.quat_to_matrix(np.array(x)), err_msg=name)
        np.testing.assert_array_equal(Rotation.from_quat(x).apply(w), Rotation.from_quat(np.array(x)).apply(w), err_msg=name)
        p = Rotation.from_quat(q)
        np.testing.assert_array_equal((p * Rotation.from_quat(x)).as_quat(), (p * Rotation.from_quat(np.array(x))).as_quat())
    for name, x in _layouts(R.reshape(rows, 9)).items():
        if x.flags.c_contiguous or name == "broadcast":
            m = x.reshape(x.shape[:-1] + (3, 3))
        else:  # the same layout as (..., 3, 3): rows of 3 within each 9
            m = np.lib.stride_tricks.as_strided(x, x.shape[:-1] + (3, 3), x.strides[:-1] + (3 * x.strides[-1], x.strides[-1]))
        np.testing.assert_array_equal(rot.is_rotation(m), rot.is_rotation(np.array(m)), err_msg=name)
    for k, seen in zip(kernels, before):
        assert set(k.signatures) == seen, (k.__name__, set(k.signatures) - seen)
        assert len(seen) >= 1


@pytest.mark.filterwarnings("ignore:align_vectors. the optimal rotation is not unique")  # the broadcast layout: one vector
def test_align_and_mean_sums_run_one_compiled_signature(rng):
    a, b = rng.normal(size=(3000, 3)), rng.normal(size=(3000, 3))
    sums = [_dispatcher(k) for k in (gen_ops.attitude_profile_sums, gen_ops.align_residual_sums, gen_ops.quat_mean_matrix_sums)]
    r0 = Rotation.align_vectors(a, b)
    r1 = Rotation.align_vectors(a, b, weights=np.ones(3000))
    Rotation.from_rotvec(a).mean(weights=np.ones(3000))
    before = [set(k.signatures) for k in sums]
    for name, x in _layouts(a).items():
        for weights in (None, np.ones(3000)[::-1], np.broadcast_to(2.0, (3000,))):
            got, want = Rotation.align_vectors(x, b, weights=weights), Rotation.align_vectors(np.array(x), b, weights=weights)
            np.testing.assert_array_equal(got[0].as_quat(), want[0].as_quat(), err_msg=name)
            assert got[1] == want[1], name
        np.testing.assert_array_equal(Rotation.from_rotvec(x).mean(weights=np.ones(3000)[::2].repeat(2)).as_quat(),
                                      Rotation.from_rotvec(np.array(x)).mean(weights=np.ones(3000)).as_quat())
    assert r0[1] >= 0 and r1[1] >= 0
    assert [set(k.signatures) for k in sums] == before


# --- 15. is_rotation needs only its output ------------------------------------------------------


def test_is_rotation_does_not_copy_its_input(rng):
    n = 200_000
    R = np.ascontiguousarray(np.broadcast_to(np.eye(3), (n, 3, 3)))
    R[7] = np.nan
    R[8, 1, 2] = np.inf
    R[9] *= -1
    rot.is_rotation(R[:10])  # compiled
    tracemalloc.start()
    try:
        ok = rot.is_rotation(R)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert not ok[7] and not ok[8] and not ok[9] and ok[10:].all() and ok[:7].all()
    # the bool answer and the residual and determinant it is computed from: 17 bytes a row, where a
    # masked copy of the input alone is 72 (and NumPy's finiteness mask 9 more)
    assert peak <= 20 * n + 65536, peak
