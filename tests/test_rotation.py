"""``rotations.Rotation`` / ``Slerp`` / ``nearest_rotation`` against scipy's (a reference only), property
tests, the distribution of ``Rotation.random``, and bad input."""
import math
import pickle
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import Slerp as SSlerp

import rotations as rot
from rotations import Rotation, Slerp, nearest_rotation

TOL = 1e-13


def sp_quat(r):
    """scipy's quaternions, scalar first, with w >= 0 (ours are canonical)."""
    q = r.as_quat(scalar_first=True)
    return np.where(q[..., :1] < 0, -q, q)


def random_pair(rng, n=7):
    q = rng.normal(size=(n, 4))
    return Rotation.from_quat(q), SR.from_quat(q, scalar_first=True)


# --------------------------------------------------------------------------- conversions vs scipy


def test_from_rotvec_as_everything_matches_scipy(rng):
    w = rng.normal(size=(6, 3)) * 2.0
    ours, theirs = Rotation.from_rotvec(w), SR.from_rotvec(w)
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=TOL)
    np.testing.assert_allclose(ours.as_quat(), sp_quat(theirs), atol=TOL)
    np.testing.assert_allclose(ours.as_rotvec(), theirs.as_rotvec(), atol=1e-12)
    np.testing.assert_allclose(ours.magnitude(), theirs.magnitude(), atol=TOL)
    for i in range(6):  # the single-input path
        np.testing.assert_allclose(Rotation.from_rotvec(w[i]).as_matrix(), theirs[i].as_matrix(), atol=TOL)
        np.testing.assert_allclose(Rotation.from_rotvec(list(w[i])).as_quat(), sp_quat(theirs[i]), atol=TOL)
    np.testing.assert_allclose(Rotation.from_rotvec(np.rad2deg(w), degrees=True).as_rotvec(degrees=True), theirs.as_rotvec(degrees=True), atol=1e-9)


def test_lazy_rotvec_batch_is_the_same_rotation(rng):
    w = rng.normal(size=(5, 3))
    r = Rotation.from_rotvec(w)
    R = r.as_matrix()  # through exp_map, before any quaternion exists
    np.testing.assert_allclose(R, rot.quat_to_matrix(r.as_quat()), atol=TOL)
    np.testing.assert_allclose(r.as_matrix(), R, atol=0)
    w[0] = 7.0  # the object owns its data
    np.testing.assert_allclose(r.as_matrix(), R, atol=0)


def test_lazy_rotvec_single_is_the_batch_row(rng):
    """A single rotation from a rotation vector is lazy too: its matrix is exp_map's (not the
    quaternion's), bit for bit the batch path's row, and it owns its data."""
    w = rng.normal(size=(7, 3)) * 2.0
    batch = Rotation.from_rotvec(w)
    for i in range(7):
        for wi in (w[i], list(w[i]), tuple(w[i])):
            one = Rotation.from_rotvec(wi)
            np.testing.assert_array_equal(one.as_matrix(), batch.as_matrix()[i])
            np.testing.assert_array_equal(one.as_matrix(), rot.exp_map(w[i]))
            np.testing.assert_array_equal(one.as_quat(), batch.as_quat()[i])
            np.testing.assert_array_equal(one.as_rotvec(), batch.as_rotvec()[i])
            assert one.shape == () and one.single
    # whatever was asked before (as_quat above), through indexing and pickling: exp_map's matrix
    np.testing.assert_array_equal(batch.as_matrix(), rot.exp_map(w))
    np.testing.assert_array_equal(batch[2].as_matrix(), rot.exp_map(w[2]))
    np.testing.assert_array_equal(batch[1:3].as_matrix(), rot.exp_map(w[1:3]))
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(batch)).as_matrix(), rot.exp_map(w))
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(batch[0])).as_quat(), batch.as_quat()[0])
    v = w[0].copy()
    one = Rotation.from_rotvec(v)
    v[0] = 7.0
    np.testing.assert_array_equal(one.as_matrix(), rot.exp_map(w[0]))
    with pytest.raises(TypeError, match="single rotation has no len"):
        len(one)


@pytest.mark.parametrize("first", [True, False])
def test_from_quat_scalar_first_flag(rng, first):
    q = rng.normal(size=(5, 4))
    ours = Rotation.from_quat(q, scalar_first=first)
    theirs = SR.from_quat(q, scalar_first=first)
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=TOL)
    out = ours.as_quat(scalar_first=first)
    ref = theirs.as_quat(scalar_first=first)
    w = 0 if first else 3
    np.testing.assert_allclose(out, ref * np.sign(ref[:, w : w + 1]), atol=TOL)
    assert np.all(ours.as_quat()[:, 0] >= 0)
    np.testing.assert_allclose(Rotation(q[0], scalar_first=first).as_matrix(), theirs[0].as_matrix(), atol=TOL)


def test_scalar_first_is_the_default_and_differs_from_scipy():
    q = [0.0, 0.0, 0.0, 1.0]  # scalar first: a half turn about z; scipy's default reads the identity
    np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), np.diag([-1.0, -1.0, 1.0]), atol=TOL)
    np.testing.assert_allclose(SR.from_quat(q).as_matrix(), np.eye(3), atol=TOL)


def test_from_quat_extreme_magnitudes():
    for s in (1e-200, 1e200):
        ref = Rotation.from_quat([1.0, 2, 3, 4]).as_quat()
        np.testing.assert_allclose(Rotation.from_quat(np.array([[1.0, 2.0, 3.0, 4.0]]) * s).as_quat(), ref[None], atol=TOL)
        np.testing.assert_allclose(Rotation.from_quat([s, 2 * s, 3 * s, 4 * s]).as_quat(), ref, atol=TOL)


def test_from_matrix_matches_scipy_and_checks(rng):
    ours, theirs = random_pair(rng)
    R = theirs.as_matrix()
    np.testing.assert_allclose(Rotation.from_matrix(R).as_quat(), sp_quat(theirs), atol=TOL)
    np.testing.assert_allclose(Rotation.from_matrix(R[2]).as_quat(), sp_quat(theirs[2]), atol=TOL)
    with pytest.raises(ValueError, match="R is not a rotation"):
        Rotation.from_matrix(R[0] * 1.01)
    with pytest.raises(ValueError, match="R is not a rotation"):
        Rotation.from_matrix(np.diag([1.0, 1.0, -1.0]))
    noisy = R + 1e-3 * rng.normal(size=R.shape)
    np.testing.assert_allclose(Rotation.from_matrix(noisy, orthonormalize=True).as_matrix(), SR.from_matrix(noisy).as_matrix(), atol=1e-12)


EULER_SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "xyx", "zxz", "XYX", "ZYZ", "xy", "ZX"]


@pytest.mark.parametrize("seq", EULER_SEQS)
def test_from_euler_matches_scipy(rng, seq):
    a = rng.uniform(-3, 3, size=(5, len(seq)))
    np.testing.assert_allclose(Rotation.from_euler(seq, a).as_matrix(), SR.from_euler(seq, a).as_matrix(), atol=TOL)
    np.testing.assert_allclose(Rotation.from_euler(seq, a[0]).as_matrix(), SR.from_euler(seq, a[0]).as_matrix(), atol=TOL)
    np.testing.assert_allclose(
        Rotation.from_euler(seq, np.rad2deg(a), degrees=True).as_matrix(), SR.from_euler(seq, a).as_matrix(), atol=1e-12
    )


@pytest.mark.parametrize("seq", ["x", "Y", "z"])
def test_from_euler_one_axis(seq):
    t = np.array([0.1, -0.4, 2.0])
    ref = SR.from_euler(seq, t[:, None]).as_matrix()
    np.testing.assert_allclose(Rotation.from_euler(seq, t).as_matrix(), ref, atol=TOL)
    np.testing.assert_allclose(Rotation.from_euler(seq, t[:, None]).as_matrix(), ref, atol=TOL)
    assert Rotation.from_euler(seq, 0.3).single


@pytest.mark.parametrize("seq", EULER_SEQS[:12])
def test_as_euler_tait_bryan_matches_scipy(rng, seq):
    a = rng.uniform(-1.4, 1.4, size=(6, 3))  # away from gimbal lock: the angles are unique
    r = SR.from_euler(seq, a)
    ours = Rotation.from_quat(r.as_quat(scalar_first=True))
    np.testing.assert_allclose(ours.as_euler(seq), r.as_euler(seq), atol=1e-12)
    np.testing.assert_allclose(ours[0].as_euler(seq, degrees=True), r[0].as_euler(seq, degrees=True), atol=1e-10)
    R = Rotation.random(50, rng=1)  # anywhere, including near gimbal lock: the angles recompose R
    np.testing.assert_allclose(Rotation.from_euler(seq, R.as_euler(seq)).as_matrix(), R.as_matrix(), atol=1e-12)


@pytest.mark.parametrize("seq", ["zxz", "ZYZ", "xyx"])
def test_as_euler_proper_euler_matches_scipy(rng, seq):
    """Proper Euler sequences (issue 14): beta in [0, pi], the same angles as scipy away from the lock."""
    a = np.column_stack([rng.uniform(-3, 3, 6), rng.uniform(0.1, 3.0, 6), rng.uniform(-3, 3, 6)])
    r = SR.from_euler(seq, a)
    ours = Rotation.from_quat(r.as_quat(scalar_first=True))
    np.testing.assert_allclose(ours.as_euler(seq), r.as_euler(seq), atol=1e-12)
    with pytest.raises(ValueError, match="seq"):
        Rotation.identity().as_euler("zx")


def test_axis_angle(rng):
    axis = rng.normal(size=(4, 3))
    angle = rng.uniform(-4, 4, size=4)
    ours = Rotation.from_axis_angle(axis, angle)
    ref = SR.from_rotvec(axis / np.linalg.norm(axis, axis=1, keepdims=True) * angle[:, None])
    np.testing.assert_allclose(ours.as_matrix(), ref.as_matrix(), atol=TOL)
    ax, t = ours.as_axis_angle()
    np.testing.assert_allclose(Rotation.from_axis_angle(ax, t).as_matrix(), ref.as_matrix(), atol=TOL)
    assert Rotation.from_axis_angle([0, 0, 1.0], [0.1, 0.2, 0.3]).shape == (3,)
    ax0, t0 = Rotation.identity().as_axis_angle()
    assert t0 == 0.0 and list(ax0) == [1.0, 0.0, 0.0]


# --------------------------------------------------------------------------- the group


def test_composition_matches_scipy(rng):
    (p, sp_), (q, sq) = random_pair(rng), random_pair(rng)
    np.testing.assert_allclose((p * q).as_matrix(), (sp_ * sq).as_matrix(), atol=TOL)
    np.testing.assert_allclose((p @ q).as_matrix(), (sp_ * sq).as_matrix(), atol=TOL)
    np.testing.assert_allclose((p[0] * q).as_matrix(), (sp_[0] * sq).as_matrix(), atol=TOL)
    np.testing.assert_allclose((p * q[1]).as_matrix(), (sp_ * sq[1]).as_matrix(), atol=TOL)
    np.testing.assert_allclose((p[2] * q[3]).as_matrix(), (sp_[2] * sq[3]).as_matrix(), atol=TOL)
    assert np.all((p * q).as_quat()[:, 0] >= 0)
    np.testing.assert_allclose(np.linalg.norm((p * q).as_quat(), axis=1), 1.0, atol=1e-15)


def test_composition_broadcasts_batch_shapes(rng):
    a = Rotation.random(3, rng=1)[:, None]  # (3, 1)
    b = Rotation.random(4, rng=2)  # (4,)
    c = a * b
    assert c.shape == (3, 4)
    np.testing.assert_allclose(c.as_matrix(), a.as_matrix() @ b.as_matrix(), atol=TOL)
    with pytest.raises(ValueError, match="broadcast"):
        Rotation.random(3, rng=1) * Rotation.random(4, rng=2)


def test_inv_and_power(rng):
    p, sp_ = random_pair(rng)
    np.testing.assert_allclose(p.inv().as_matrix(), sp_.inv().as_matrix(), atol=TOL)
    np.testing.assert_allclose(p[0].inv().as_matrix(), sp_[0].inv().as_matrix(), atol=TOL)
    np.testing.assert_allclose((p * p.inv()).magnitude(), 0.0, atol=1e-15)
    np.testing.assert_allclose((p**0.5 * p**0.5).as_matrix(), p.as_matrix(), atol=1e-12)
    np.testing.assert_allclose((p**2).as_matrix(), (sp_**2).as_matrix(), atol=1e-12)


def test_apply_matches_scipy(rng):
    p, sp_ = random_pair(rng)
    v = rng.normal(size=(7, 3))
    for inverse in (False, True):
        np.testing.assert_allclose(p.apply(v, inverse=inverse), sp_.apply(v, inverse=inverse), atol=1e-13)
        np.testing.assert_allclose(p[0].apply(v, inverse=inverse), sp_[0].apply(v, inverse=inverse), atol=1e-13)
        np.testing.assert_allclose(p.apply(v[0], inverse=inverse), sp_.apply(v[0], inverse=inverse), atol=1e-13)
        np.testing.assert_allclose(p[1].apply(v[1], inverse=inverse), sp_[1].apply(v[1], inverse=inverse), atol=1e-13)
        np.testing.assert_allclose(p[1].apply(list(v[1]), inverse=inverse), sp_[1].apply(v[1], inverse=inverse), atol=1e-13)
    assert p[0].apply(v[0]).shape == (3,)
    assert p.apply(np.zeros((2, 1, 3)))[0].shape == (7, 3)


def test_magnitude_and_approx_equal(rng):
    p, sp_ = random_pair(rng)
    np.testing.assert_allclose(p.magnitude(), sp_.magnitude(), atol=TOL)
    assert isinstance(p[0].magnitude(), float)
    minus = Rotation.from_quat(-p.as_quat())
    assert np.all(p.approx_equal(minus))
    small = Rotation.from_rotvec([1e-6, 0.0, 0.0])
    assert not p[0].approx_equal(small * p[0])
    assert p[0].approx_equal(small * p[0], atol=2e-6)
    assert p[0].approx_equal(small * p[0], atol=1e-4, degrees=True)
    np.testing.assert_array_equal(p.approx_equal(small * p, atol=5e-7), sp_.approx_equal(SR.from_rotvec([1e-6, 0, 0]) * sp_, atol=5e-7))


def test_mean_matches_scipy(rng):
    p, sp_ = random_pair(rng, 9)
    np.testing.assert_allclose(p.mean().as_matrix(), sp_.mean().as_matrix(), atol=1e-12)
    w = rng.random(9)
    np.testing.assert_allclose(p.mean(w).as_matrix(), sp_.mean(w).as_matrix(), atol=1e-12)
    one = p[0]
    assert one.mean() is one and one.mean(weights=2.0) is one
    # more rows than one block of the accumulation
    big = Rotation.from_rotvec(0.2 * rng.normal(size=(40_000, 3)))
    np.testing.assert_allclose(big.mean().as_matrix(), SR.from_quat(big.as_quat(), scalar_first=True).mean().as_matrix(), atol=1e-12)


@pytest.mark.parametrize("n", [2, 5000, 40_000])
def test_unweighted_mean_is_the_weighted_mean_at_unit_weights(rng, n):
    """``mean()`` sums the terms of q q^T without weights (quat_mean_matrix_unweighted): the same
    rotation, bit for bit, as ``mean(weights=ones)``, over one block and several (multiplying by
    1 is exact, and the terms are summed in the same order)."""
    q = rng.normal(size=(n, 4)) * 10.0 ** rng.uniform(-100, 100, (n, 1))
    r = Rotation.from_quat(q)
    np.testing.assert_array_equal(r.mean().as_quat(), r.mean(weights=np.ones(n)).as_quat())
    grid = Rotation.from_quat(q.reshape(2, n // 2, 4))  # a 2-D batch: its rows in C order
    np.testing.assert_array_equal(grid.mean().as_quat(), r.mean().as_quat())


@pytest.mark.parametrize("n", [1, 3000, 250_001])
def test_sums_over_rows_are_within_their_error_bound(rng, n):
    """The Rotation object's sums over rows (the mean's q q^T, align_vectors' profile matrix; the
    kernels' summed paths: blocks of SUM_BLOCK rows added in registers, then the blocks pairwise)
    are within (SUM_BLOCK + 16 + log2 n) roundings of sum |t| of the exact sum (math.fsum of the
    batch path's terms): the bound of a sequential sum within a block plus NumPy's pairwise sum."""
    from rotations import _api
    from rotations.generated import ops

    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    a, b, w = rng.normal(size=(n, 3)), rng.normal(size=(n, 3)), rng.random(n)
    cases = [(ops.quat_mean_matrix_unweighted, [q], 10), (ops.quat_mean_matrix, [q, w], 10), (ops.attitude_profile, [a, b, w], 9)]
    for kernel, ins, k in cases:
        terms = np.empty((n, k))
        assert kernel(*ins, terms) == 0
        got = _api.summed(kernel.__name__, *ins)  # the summed path (<name>_sums) the object runs
        exact = np.array([math.fsum(terms[:, c].tolist()) for c in range(k)])
        bound = (ops.SUM_BLOCK + 16 + math.log2(n)) * 2.0**-53 * np.abs(terms).sum(axis=0)
        assert np.all(np.abs(got - exact) <= bound), (kernel.__name__, np.max(np.abs(got - exact) / bound))


def test_eigen_solver_is_numpys_eigh(rng):
    """The averaging and Davenport matrices go to LAPACK without np.linalg.eigh's wrapper: the
    same eigenvalues and eigenvectors, bit for bit."""
    from rotations import rotation_math

    for _ in range(20):
        A = rng.normal(size=(4, 4))
        M = A @ A.T
        vals, vecs = rotation_math.eigh(M)
        ref = np.linalg.eigh(M)
        np.testing.assert_array_equal(vals, ref.eigenvalues)
        np.testing.assert_array_equal(vecs, ref.eigenvectors)


def test_mean_is_sign_invariant_and_symmetric():
    center = Rotation.from_rotvec([0.3, -0.2, 0.5])
    offsets = Rotation.from_rotvec([[0.1, 0, 0], [-0.1, 0, 0], [0, 0.2, 0], [0, -0.2, 0]])
    r = center * offsets
    flipped = Rotation.from_quat(r.as_quat() * np.array([[1], [-1], [1], [-1]]))
    assert center.approx_equal(r.mean(), atol=1e-12)
    assert center.approx_equal(flipped.mean(), atol=1e-12)


def test_align_vectors_matches_scipy(rng):
    b = rng.normal(size=(8, 3))
    truth = Rotation.random(rng=3)
    a = truth.apply(b) + 0.01 * rng.normal(size=(8, 3))
    w = rng.random(8)
    for weights in (None, w):
        ours, rssd = Rotation.align_vectors(a, b, weights)
        theirs, rssd_sp = SR.align_vectors(a, b, weights)
        np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=1e-12)
        assert rssd == pytest.approx(rssd_sp, rel=1e-10)
        # b is rotated onto a, and rssd is the residual of exactly that
        ww = np.ones(8) if weights is None else w
        assert rssd == pytest.approx(math.sqrt(np.sum(ww * np.sum((a - ours.apply(b)) ** 2, axis=1))), rel=1e-12)
    exact, r0 = Rotation.align_vectors(truth.apply(b), b)
    assert exact.approx_equal(truth, atol=1e-12) and r0 < 1e-12


def test_align_vectors_single_pair_and_degenerate(rng):
    a, b = rng.normal(size=3), rng.normal(size=3)
    ours, rssd = Rotation.align_vectors(a, b)
    theirs, rssd_sp = SR.align_vectors(a, b)
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=1e-12)
    assert rssd == pytest.approx(rssd_sp, rel=1e-10)
    flip, _ = Rotation.align_vectors([1.0, 0, 0], [-2.0, 0, 0])  # antiparallel: some half turn
    np.testing.assert_allclose(flip.apply([-1.0, 0, 0]), [1.0, 0, 0], atol=1e-15)
    with pytest.warns(UserWarning, match="not unique"):
        Rotation.align_vectors([[1.0, 0, 0], [2.0, 0, 0]], [[0, 1.0, 0], [0, 3.0, 0]])


def test_nearest_rotation(rng):
    M = rng.normal(size=(20, 3, 3))
    R = nearest_rotation(M)
    pos = np.linalg.det(M) > 0  # scipy projects those too (and refuses det <= 0)
    np.testing.assert_allclose(R[pos], SR.from_matrix(M[pos]).as_matrix(), atol=1e-12)
    assert np.all(rot.is_rotation(R, atol=1e-12))
    # it is the nearest: no random rotation is closer in the Frobenius norm
    others = Rotation.random(2000, rng=4).as_matrix()
    for k in [*np.flatnonzero(pos)[:2], *np.flatnonzero(~pos)[:2]]:
        d = np.linalg.norm(M[k] - R[k])
        assert np.all(np.linalg.norm(others - M[k], axis=(1, 2)) >= d - 1e-12)
    np.testing.assert_allclose(nearest_rotation(np.diag([3.0, 2.0, -1.0])), np.eye(3), atol=TOL)  # the det fix
    np.testing.assert_allclose(nearest_rotation(np.diag([1.0, 1.0, 0.0])), np.eye(3), atol=TOL)  # rank 2 is fine
    with pytest.raises(ValueError, match="M has rank below 2"):
        nearest_rotation(np.outer([1.0, 2, 3], [0.0, 1, 1]))
    with pytest.raises(ValueError, match=r"M has rank below 2.*index \(1,\)"):
        nearest_rotation(np.stack([np.eye(3), np.zeros((3, 3))]))


def test_slerp_matches_scipy(rng):
    keys_o, keys_s = random_pair(rng, 5)
    times = [0.0, 0.5, 2.0, 2.5, 4.0]
    t = np.concatenate([np.linspace(0, 4, 33), times])
    np.testing.assert_allclose(Slerp(times, keys_o)(t).as_matrix(), SSlerp(times, keys_s)(t).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(Slerp(times, keys_o)(1.3).as_matrix(), SSlerp(times, keys_s)(1.3).as_matrix(), atol=1e-12)
    assert Slerp(times, keys_o)(1.3).single


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-3, 3), min_size=3, max_size=3),
    st.lists(st.floats(-3, 3), min_size=3, max_size=3),
    st.floats(0, 1),
)
def test_slerp_is_the_geodesic(w0, w1, t):
    """Constant speed along the shorter arc: angle(p, s(t)) = t angle(p, q) and angle(s(t), q) = (1 - t) angle(p, q)."""
    p, q = Rotation.from_rotvec(w0), Rotation.from_rotvec(w1)
    s = Slerp([0.0, 1.0], Rotation.concatenate([p, q]))(t)
    total = (p.inv() * q).magnitude()
    assert (p.inv() * s).magnitude() == pytest.approx(t * total, abs=1e-9)
    assert (s.inv() * q).magnitude() == pytest.approx((1 - t) * total, abs=1e-9)


@settings(max_examples=80, deadline=None)
@given(
    st.lists(st.floats(-1, 1).map(lambda v: v if abs(v) > 1e-100 else 0.0), min_size=12, max_size=12).filter(
        lambda x: min(max(abs(v) for v in x[k : k + 4]) for k in (0, 4, 8)) > 1e-3
    )
)
def test_group_properties(x):
    q = np.reshape(x, (3, 4))
    a, b, c = (Rotation.from_quat(row) for row in q)
    np.testing.assert_allclose(((a * b) * c).as_matrix(), (a * (b * c)).as_matrix(), atol=1e-14)
    np.testing.assert_allclose((a * b).as_matrix(), a.as_matrix() @ b.as_matrix(), atol=1e-14)
    v = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(a.apply(v), a.as_matrix() @ v, atol=1e-14)
    np.testing.assert_allclose(a.apply(a.apply(v), inverse=True), v, atol=1e-14)
    np.testing.assert_allclose(Rotation.from_rotvec(a.as_rotvec()).as_matrix(), a.as_matrix(), atol=1e-14)


# --------------------------------------------------------------------------- batch behaviour


def test_identity_indexing_len_concatenate():
    r = Rotation.random(6, rng=5)
    assert len(r) == 6 and r.shape == (6,) and not r.single
    assert r[2].single and r[1:4].shape == (3,) and r[[0, 5]].shape == (2,)
    np.testing.assert_array_equal(r[-1].as_quat(), r.as_quat()[-1])
    np.testing.assert_array_equal(Rotation.concatenate([r[:2], r[2], r[3:]]).as_quat(), r.as_quat())
    assert [x.single for x in r] == [True] * 6
    np.testing.assert_array_equal(Rotation.identity(3).as_matrix(), np.broadcast_to(np.eye(3), (3, 3, 3)))
    assert Rotation.identity().single
    with pytest.raises(TypeError, match="no len"):
        len(r[0])
    with pytest.raises(TypeError, match="not subscriptable"):
        r[0][0]
    with pytest.raises(IndexError):
        r[6]
    grid = Rotation.random(12, rng=1)
    g = Rotation.from_quat(grid.as_quat().reshape(3, 4, 4))
    assert g.shape == (3, 4) and g[1, 2].single and g[:, 1].shape == (3,)
    np.testing.assert_array_equal(g[1, 2].as_quat(), grid[6].as_quat())


def test_immutable_and_picklable():
    r = Rotation.random(3, rng=0)
    with pytest.raises(AttributeError):
        r.foo = 1
    with pytest.raises(ValueError):
        r._q[0, 0] = 2.0  # read-only storage
    q = r.as_quat()
    q[0, 0] = 5.0  # as_quat is a copy
    assert r.as_quat()[0, 0] != 5.0
    back = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(back.as_quat(), r.as_quat())


@pytest.mark.parametrize("degrees", [False, True])
def test_from_rotvec_owns_its_vectors(degrees):
    """The batch keeps its rotation vectors (as_matrix is exp_map of them): a copy, checked as it is
    made, that a change to the caller's array, even a non-contiguous one, does not reach."""
    base = np.random.default_rng(5).normal(size=(6, 4))
    w = base[:, 1:]  # a strided view
    r = Rotation.from_rotvec(w, degrees=degrees)
    R = r.as_matrix()
    w[:] = 0.0
    np.testing.assert_array_equal(r.as_matrix(), R)
    assert not np.array_equal(R, np.broadcast_to(np.eye(3), R.shape))
    for bad, message in ((np.nan, "contains NaN or inf"), (1e17 * (57.3 if degrees else 1), "magnitude above 1e+16")):
        w[2, 1] = bad
        with pytest.raises(ValueError, match=re.escape(message)):
            Rotation.from_rotvec(w, degrees=degrees)


# --------------------------------------------------------------------------- Rotation.random is uniform

N_SAMPLES = 20_000
ALPHA = 0.01


def angle_cdf(t):
    """CDF of the angle of a Haar-uniform rotation: density (1 - cos t)/pi on [0, pi]."""
    return (t - np.sin(t)) / np.pi


def uniformity_pvalues(R):
    """KS p-values: the angle against (t - sin t)/pi; the axis's z-component against U(-1, 1)
    (Archimedes: uniform on the sphere) and its azimuth against U(-pi, pi); and a chi-square test of
    the axis over the 8 octants (equal areas)."""
    w = R.as_rotvec()
    t = np.sqrt(np.sum(w * w, axis=1))
    axis = w / t[:, None]
    octant = (axis[:, 0] > 0) * 4 + (axis[:, 1] > 0) * 2 + (axis[:, 2] > 0)
    counts = np.bincount(octant, minlength=8)
    return {
        "angle": stats.kstest(t, angle_cdf),
        "axis z": stats.kstest(axis[:, 2], stats.uniform(-1, 2).cdf),
        "azimuth": stats.kstest(np.arctan2(axis[:, 1], axis[:, 0]), stats.uniform(-np.pi, 2 * np.pi).cdf),
        "octants": stats.chisquare(counts),
    }


def test_random_is_uniform_on_so3():
    res = uniformity_pvalues(Rotation.random(N_SAMPLES, rng=20261215))
    for name, r in res.items():
        assert r.pvalue > ALPHA, (name, r)


def nonuniform_samplers(rng):
    """Common mistakes: a rotation vector uniform in the ball of radius pi; Euler angles uniform in a box;
    a normalised quaternion uniform in the cube [-1, 1]^4."""
    ball = rng.normal(size=(N_SAMPLES, 3))
    ball *= np.pi * rng.random(N_SAMPLES)[:, None] ** (1 / 3) / np.linalg.norm(ball, axis=1, keepdims=True)
    yield "rotvec in a ball", Rotation.from_rotvec(ball)
    box = rng.uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi], size=(N_SAMPLES, 3))
    yield "Euler angles in a box", Rotation.from_euler("xyz", box)
    yield "quaternion in a cube", Rotation.from_quat(rng.uniform(-1, 1, size=(N_SAMPLES, 4)))


def test_uniformity_test_rejects_nonuniform_samplers():
    rng = np.random.default_rng(7)
    for name, R in nonuniform_samplers(rng):
        res = uniformity_pvalues(R)
        assert min(r.pvalue for r in res.values()) < ALPHA, (name, res)


def test_random_rng_and_shapes():
    np.testing.assert_array_equal(Rotation.random(4, rng=3).as_quat(), Rotation.random(4, rng=np.random.default_rng(3)).as_quat())
    assert Rotation.random().single and Rotation.random(0).shape == (0,)
    assert np.all(Rotation.random(100, rng=1).as_quat()[:, 0] >= 0)


# --------------------------------------------------------------------------- bad input


BAD = [
    (lambda: Rotation.from_rotvec([1.0, 2.0]), ValueError, "w must have shape"),
    (lambda: Rotation.from_rotvec([np.nan, 0, 0]), ValueError, "w contains NaN"),
    (lambda: Rotation.from_rotvec(np.array([[1e200, 0, 0]])), ValueError, "w has an entry"),
    (lambda: Rotation.from_rotvec("abc"), TypeError, "w must be"),
    (lambda: Rotation.from_rotvec([0, 0, 1.0], degrees="yes"), TypeError, "degrees"),
    (lambda: Rotation.from_rotvec(np.ma.masked_array([1.0, 2, 3], [0, 1, 0])), TypeError, "w must not be a masked array"),
    (lambda: Rotation.from_quat([0.0, 0, 0, 0]), ValueError, "q must be non-zero"),
    (lambda: Rotation.from_quat(np.zeros((2, 4))), ValueError, "q must be non-zero"),
    (lambda: Rotation.from_quat([1.0, 0, 0]), ValueError, "q must have shape"),
    (lambda: Rotation.from_quat([1.0, 0, 0, np.inf]), ValueError, "q contains NaN or inf"),
    (lambda: Rotation.from_quat([1, 0, 0, 0], scalar_first=1), TypeError, "scalar_first"),
    (lambda: Rotation.from_quat([True, False, False, False]), TypeError, "q must hold real numbers"),
    (lambda: Rotation.from_matrix(np.eye(4)), ValueError, "R must have shape"),
    (lambda: Rotation.from_matrix(np.eye(3), atol="x"), TypeError, "atol"),
    (lambda: Rotation.from_matrix(np.eye(3), atol=-1.0), ValueError, "atol"),
    (lambda: Rotation.from_matrix(np.eye(3), orthonormalize=None), TypeError, "orthonormalize"),
    (lambda: Rotation.from_matrix(np.zeros((3, 3)), orthonormalize=True), ValueError, "M has rank below 2"),
    (lambda: Rotation.from_euler("xyw", [0, 0, 0]), ValueError, "seq"),
    (lambda: Rotation.from_euler("xYz", [0, 0, 0]), ValueError, "seq"),
    (lambda: Rotation.from_euler("xxy", [0, 0, 0]), ValueError, "seq"),
    (lambda: Rotation.from_euler(3, [0, 0, 0]), TypeError, "seq"),
    (lambda: Rotation.from_euler("xyz", [0, 0]), ValueError, "angles must have shape"),
    (lambda: Rotation.from_axis_angle([0, 0, 0], 1.0), ValueError, "axis must be non-zero"),
    (lambda: Rotation.from_axis_angle(np.ones((2, 3)), np.ones(3)), ValueError, "cannot broadcast axis"),
    (lambda: Rotation.identity(-1), ValueError, "num"),
    (lambda: Rotation.identity(2.0), TypeError, "num"),
    (lambda: Rotation.random(2, rng="seed"), TypeError, "rng"),
    (lambda: Rotation.concatenate([Rotation.identity(), 3]), TypeError, "rotations"),
    (lambda: Rotation.concatenate([]), ValueError, "rotations"),
    (lambda: Rotation.identity(2).apply([1.0, 2.0]), ValueError, "vectors must have shape"),
    (lambda: Rotation.identity(2).apply(np.ones((3, 3))), ValueError, "cannot broadcast rotations"),
    (lambda: Rotation.identity().apply([1.0, np.nan, 0]), ValueError, "vectors contains NaN"),
    (lambda: Rotation.identity().apply([1.0, 0, 0], inverse="no"), TypeError, "inverse"),
    (lambda: Rotation.identity() * 2, TypeError, "unsupported operand"),
    (lambda: Rotation.identity() ** "2", TypeError, "n must be"),
    (lambda: Rotation.identity().approx_equal(np.eye(3)), TypeError, "other"),
    (lambda: Rotation.identity().approx_equal(Rotation.identity(), atol=-1.0), ValueError, "atol"),
    (lambda: Rotation.identity(3).mean(weights=[1.0, 2.0]), ValueError, "weights must have shape"),
    (lambda: Rotation.identity(2).mean(weights=[1.0, -2.0]), ValueError, "weights must be non-negative"),
    (lambda: Rotation.identity(2).mean(weights=[0.0, 0.0]), ValueError, "weights must not all be zero"),
    (lambda: Rotation.identity(2).mean(weights=[1.0, np.inf]), ValueError, "weights contains NaN or inf"),
    (lambda: Rotation.identity(0).mean(), ValueError, "empty"),
    # a single rotation is its own mean, but weights given to it are still checked
    (lambda: Rotation.identity().mean(weights=-1.0), ValueError, "weights must be non-negative"),
    (lambda: Rotation.identity().mean(weights=[1.0]), ValueError, "weights must have shape"),
    (lambda: Rotation.align_vectors(np.ones((3, 3)), np.ones((2, 3))), ValueError, "a and b must have the same shape"),
    (lambda: Rotation.align_vectors(np.ones((2, 2)), np.ones((2, 2))), ValueError, "a must have shape"),
    (lambda: Rotation.align_vectors(np.ones((2, 2, 3)), np.ones((2, 2, 3))), ValueError, "a must have shape"),
    (lambda: Rotation.align_vectors(np.eye(3), np.eye(3), weights=[1.0, 1.0]), ValueError, "weights must have shape"),
    (lambda: Rotation.align_vectors(np.eye(3), np.eye(3), weights=[1.0, np.inf, 1.0]), ValueError, "weights contains NaN or inf"),
    (lambda: Rotation.align_vectors([0.0, 0, 0], [1.0, 0, 0]), ValueError, "non-zero"),
    (lambda: Rotation.align_vectors(np.eye(3), "b"), TypeError, "b must be"),
    (lambda: nearest_rotation(np.ones((2, 2))), ValueError, "M must have shape"),
    (lambda: nearest_rotation([[np.nan] * 3] * 3), ValueError, "M contains NaN"),
    (lambda: Slerp([0.0, 1.0], Rotation.identity()), ValueError, "rotations must be a 1-d batch"),
    (lambda: Slerp([0.0, 1.0], np.eye(3)), TypeError, "rotations must be a Rotation"),
    (lambda: Slerp([0.0, 1.0, 2.0], Rotation.identity(2)), ValueError, "times must have shape"),
    (lambda: Slerp([1.0, 0.0], Rotation.identity(2)), ValueError, "times must be strictly increasing"),
    (lambda: Slerp([0.0], Rotation.identity(1)), ValueError, "at least 2"),
    (lambda: Slerp([0.0, 1.0], Rotation.identity(2))(1.5), ValueError, "times must lie within"),
    (lambda: Slerp([0.0, 1.0], Rotation.identity(2))("a"), TypeError, "times must be"),
    (lambda: Rotation.identity().as_euler("xy"), ValueError, "seq"),
    (lambda: Rotation.identity().as_quat(scalar_first="no"), TypeError, "scalar_first"),
]


@pytest.mark.parametrize("call, exc, message", BAD, ids=[f"bad{i}" for i in range(len(BAD))])
def test_bad_input(call, exc, message):
    with pytest.raises(exc, match=message):
        call()


def test_object_inputs_are_converted_as_the_functions_convert_them():
    # exact integers beyond int64 (dtype object in NumPy), nested lists of arrays: the functions' rules
    assert np.array_equal(Rotation.from_axis_angle([10**20, 0, 0], 1.0).as_rotvec(), Rotation.from_axis_angle([1e20, 0.0, 0.0], 1.0).as_rotvec())
    with pytest.raises(ValueError, match=r"magnitude above 1e\+16"):  # rotation vectors: exp_map's domain
        Rotation.from_rotvec([10**20, 0, 0])
    with pytest.raises(ValueError, match="too large for a float"):
        Rotation.from_rotvec([10**400, 0, 0])
    for flat_or_nested in ([1.0, 0, 0, 0, 1, 0, 0, 0, 1], [np.eye(3)[i : i + 1] for i in range(3)]):
        with pytest.raises(ValueError, match=r"must have shape \(\.\.\., 3, 3\)"):
            Rotation.from_matrix(flat_or_nested)


# --------------------------------------------------------------------------- docstrings and derivations


def test_docstring_examples():
    import doctest

    import rotations.rotation
    import rotations.slerp

    result = doctest.testmod(rotations.rotation, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 30 and result.failed == 0
    result = doctest.testmod(rotations.slerp, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 2 and result.failed == 0


def test_derivations_of_the_object_kernels():
    from rotations.derivations import ops

    assert ops.davenport_identity_holds()
    assert ops.slerp_endpoints_hold()
    assert not ops.slerp_endpoints_hold(end=(1, 2, 2, 5))  # the check can fail
    assert ops.apply_kernel_holds() and ops.apply_kernel_holds(inverse=True)
    assert not ops.apply_kernel_holds(kernel=ops._rotated(ops.Q, inverse=True))  # R^T v is not R v
