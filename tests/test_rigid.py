"""``rotations.RigidTransform`` against scipy's ``RigidTransform`` (a reference only): every method on random
batches, single transforms and broadcast shapes, the exponential coordinates near the identity and near a
half turn, dual quaternions both orders, powers; bad input, inputs left alone, outputs not aliased, pickling."""
import copy
import math
import pickle

import numpy as np
import pytest
from scipy.spatial.transform import RigidTransform as ST
from scipy.spatial.transform import Rotation as SR

import rotations as rot
from rotations import RigidTransform, Rotation

TOL = 1e-12


def close(ours, theirs, tol=TOL):
    """Agreement to ``tol`` relative to the larger of 1 and the largest entry."""
    theirs = np.asarray(theirs)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=tol * max(1.0, float(np.abs(theirs).max(initial=0.0))))
    assert np.shape(ours) == theirs.shape


def pair(rng, shape=(7,), scale=3.0):
    """The same random transforms as ours and scipy's (from the same quaternions and translations)."""
    q = rng.normal(size=shape + (4,))
    t = rng.normal(size=shape + (3,)) * scale
    return (RigidTransform.from_components(t, Rotation.from_quat(q)),
            ST.from_components(t, SR.from_quat(q, scalar_first=True)))


def canonical_dual(dq):
    """Dual quaternions (scalar first) with the real part's w >= 0 (the double cover's one sign)."""
    return np.where(dq[..., :1] < 0, -dq, dq)


def special_rotvecs():
    """Rotation vectors near the identity (each side of scipy's 1e-3 Taylor switch) and near a half turn."""
    axes = np.array([[1.0, 0, 0], [0, 0, 1.0], [1.0, 2.0, -2.0], [0.3, -0.4, 1.2]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = [0.0, 1e-300, 1e-12, 1e-8, 1e-5, 9.99e-4, 1e-3, 1.001e-3, 0.1, 1.0, 3.0, math.pi - 1e-6, math.pi - 1e-9, math.pi - 1e-14]
    return np.concatenate([a * axes for a in angles])


# --------------------------------------------------------------------------- constructors and conversions vs scipy


@pytest.mark.parametrize("shape", [(), (7,), (2, 3)])
def test_components_matrix_and_back_match_scipy(rng, shape):
    ours, theirs = pair(rng, shape)
    close(ours.as_matrix(), theirs.as_matrix())
    assert ours.shape == theirs.shape and ours.single == theirs.single
    close(ours.translation, theirs.translation)
    close(ours.rotation.as_matrix(), theirs.rotation.as_matrix())
    t, r = ours.as_components()
    t2, r2 = theirs.as_components()
    close(t, t2)
    close(r.as_matrix(), r2.as_matrix())
    M = theirs.as_matrix()
    close(RigidTransform.from_matrix(M).as_matrix(), ST.from_matrix(M).as_matrix())
    close(RigidTransform(M).as_matrix(), M)


def test_from_rotation_and_translation_match_scipy(rng):
    q = rng.normal(size=(5, 4))
    close(RigidTransform.from_rotation(Rotation.from_quat(q)).as_matrix(), ST.from_rotation(SR.from_quat(q, scalar_first=True)).as_matrix())
    close(RigidTransform.from_rotation(Rotation.from_quat(q[0])).as_matrix(), ST.from_rotation(SR.from_quat(q[0], scalar_first=True)).as_matrix())
    t = rng.normal(size=(2, 5, 3))
    close(RigidTransform.from_translation(t).as_matrix(), ST.from_translation(t).as_matrix())
    close(RigidTransform.from_translation(t[0, 0]).as_matrix(), ST.from_translation(t[0, 0]).as_matrix())
    close(RigidTransform.from_translation([1, 2, 3]).translation, [1.0, 2.0, 3.0])  # integers are converted


def test_from_components_broadcasts_as_scipy(rng):
    t = rng.normal(size=(4, 1, 3))
    q = rng.normal(size=(5, 4))
    ours = RigidTransform.from_components(t, Rotation.from_quat(q))
    theirs = ST.from_components(t, SR.from_quat(q, scalar_first=True))
    assert ours.shape == (4, 5)
    close(ours.as_matrix(), theirs.as_matrix())
    lazy = RigidTransform.from_components(t, Rotation.from_rotvec(rng.normal(size=3)))  # a rotation vector, repeated
    assert lazy.shape == (4, 1)
    with pytest.raises(ValueError, match="translation batch shape .* rotation batch shape"):
        RigidTransform.from_components(rng.normal(size=(3, 3)), Rotation.from_quat(q))


@pytest.mark.parametrize("shape", [(), (9,), (3, 2)])
def test_exp_coords_match_scipy_on_random_input(rng, shape):
    xi = rng.normal(size=shape + (6,)) * np.array([1.5, 1.5, 1.5, 4, 4, 4])
    ours, theirs = RigidTransform.from_exp_coords(xi), ST.from_exp_coords(xi)
    close(ours.as_matrix(), theirs.as_matrix())
    close(ours.as_exp_coords(), theirs.as_exp_coords())
    close(ours.as_exp_coords(), np.where(np.linalg.norm(xi[..., :3], axis=-1, keepdims=True) <= np.pi, xi, ours.as_exp_coords()))


def test_exp_coords_near_the_identity_and_a_half_turn_match_scipy(rng):
    w = special_rotvecs()
    v = rng.normal(size=w.shape) * 2
    xi = np.concatenate([w, v], axis=1)
    ours = RigidTransform.from_exp_coords(xi)
    with np.errstate(under="ignore"):  # scipy's squares of the tiny angles underflow
        theirs = ST.from_exp_coords(xi)
        their_log = ST.from_matrix(ours.as_matrix()).as_exp_coords()
    close(ours.as_matrix(), theirs.as_matrix())
    back = ours.as_exp_coords()
    close(back, xi, 1e-11)  # the log undoes the exponential (|w| < pi: the principal one)
    close(back, their_log)
    for i in range(0, len(xi), 5):  # the single path
        close(RigidTransform.from_exp_coords(xi[i]).as_matrix(), theirs[i].as_matrix())
        close(RigidTransform.from_exp_coords(xi[i]).as_exp_coords(), xi[i], 1e-11)
    with np.errstate(all="raise"):  # no floating-point event on any branch
        RigidTransform.from_exp_coords(xi).as_exp_coords()


def test_exp_coords_of_an_exact_half_turn_and_pure_translations():
    T = RigidTransform.from_components([1.0, 2.0, 3.0], Rotation.from_quat([0.0, 0.0, 0.0, 1.0]))
    xi = T.as_exp_coords()
    assert abs(np.linalg.norm(xi[:3]) - np.pi) < 1e-15
    close(RigidTransform.from_exp_coords(xi).as_matrix(), T.as_matrix())  # either sign of the half turn is a log
    close(ST.from_exp_coords(xi).as_matrix(), T.as_matrix())
    P = RigidTransform.from_translation([[0.0, 0, 0], [1e-300, 0, 0], [4.3, -2, 3.4]])
    np.testing.assert_array_equal(P.as_exp_coords()[:, 3:], P.translation)
    np.testing.assert_array_equal(P.as_exp_coords()[:, :3], 0.0)
    np.testing.assert_array_equal(RigidTransform.from_exp_coords(np.zeros(6)).as_matrix(), np.eye(4))


def test_dual_quaternions_round_trip_and_match_scipy_in_both_orders(rng):
    ours, theirs = pair(rng, (8,))
    dq = ours.as_dual_quat()
    close(dq, canonical_dual(theirs.as_dual_quat(scalar_first=True)))
    last = ours.as_dual_quat(scalar_first=False)
    np.testing.assert_array_equal(last, dq[:, [1, 2, 3, 0, 5, 6, 7, 4]])
    assert np.all(dq[:, 0] >= 0)
    close(np.linalg.norm(dq[:, :4], axis=1), np.ones(8), 1e-15)
    close(np.einsum("ij,ij->i", dq[:, :4], dq[:, 4:]), np.zeros(8), 1e-14)  # unit: the dual part is orthogonal to the real part
    close(RigidTransform.from_dual_quat(dq).as_matrix(), ours.as_matrix())
    close(RigidTransform.from_dual_quat(last, scalar_first=False).as_matrix(), ours.as_matrix())
    close(RigidTransform.from_dual_quat(-dq).as_matrix(), ours.as_matrix())  # the double cover
    close(RigidTransform.from_dual_quat(dq[3]).as_matrix(), ours[3].as_matrix())
    # non-unit dual quaternions: normalised as scipy normalises them
    raw = rng.normal(size=(6, 8)) * 3
    close(RigidTransform.from_dual_quat(raw).as_matrix(), ST.from_dual_quat(raw, scalar_first=True).as_matrix())
    close(RigidTransform.from_dual_quat(raw, scalar_first=False).as_matrix(), ST.from_dual_quat(raw).as_matrix())
    scaled = RigidTransform.from_dual_quat(np.ldexp(raw, 400))  # the scale of the real part cancels, even near overflow
    close(scaled.as_matrix(), RigidTransform.from_dual_quat(raw).as_matrix())


# --------------------------------------------------------------------------- the group vs scipy


def test_apply_matches_scipy_with_broadcasting(rng):
    ours, theirs = pair(rng, (5, 1))
    v = rng.normal(size=(4, 3)) * 10
    for inverse in (False, True):
        close(ours.apply(v, inverse=inverse), theirs.apply(v, inverse=inverse))
        close(ours[0, 0].apply(v[0], inverse), ST.from_matrix(theirs.as_matrix()[0, 0]).apply(v[0], inverse))
        close(ours[:, 0].apply(v[:1], inverse), ST.from_matrix(theirs.as_matrix()[:, 0]).apply(v[:1], inverse))
    assert ours.apply(v).shape == (5, 4, 3)
    close(ours.apply(ours.apply(v), inverse=True), np.broadcast_to(v, (5, 4, 3)))
    with pytest.raises(ValueError, match="vectors"):
        ours.apply(np.ones(4))
    with pytest.raises(TypeError, match="inverse"):
        ours.apply(v, inverse="yes")


def test_composition_and_inverse_match_scipy(rng):
    a, sa = pair(rng, (6,))
    b, sb = pair(rng, (6,))
    close((a * b).as_matrix(), (sa * sb).as_matrix())
    close((a @ b).as_matrix(), a.as_matrix() @ b.as_matrix())
    close((a[2] * b).as_matrix(), (sa[2] * sb).as_matrix())
    close((a[2] * b[1]).as_matrix(), (sa[2] * sb[1]).as_matrix())
    assert (a[2] * b[1]).single
    c, sc = pair(rng, (4, 1))
    close((c * a).as_matrix(), (sc * sa).as_matrix())
    assert (c * a).shape == (4, 6)
    close(a.inv().as_matrix(), sa.inv().as_matrix())
    close(a[0].inv().as_matrix(), sa[0].inv().as_matrix())
    close((a * a.inv()).as_matrix(), np.broadcast_to(np.eye(4), (6, 4, 4)))
    with pytest.raises(ValueError, match="cannot broadcast"):
        a * pair(rng, (4,))[0]
    with pytest.raises(TypeError):
        a * Rotation.identity()


def scipy_pow(S, n):
    """``S ** n`` as scipy defines it, ``from_exp_coords(n * as_exp_coords())`` (scipy 1.17's compiled
    ``__pow__`` is up to 5e-7 off that, and off mpmath's expm(n logm T), for non-integer |n| > 1)."""
    with np.errstate(under="ignore"):  # scipy's squares of tiny angles underflow
        return S**n if n in (0, 1, -1) else ST.from_exp_coords(n * S.as_exp_coords())


@pytest.mark.parametrize("n", [0, 1, -1, 2, 3, -2, 5, 0.5, -0.5, 0.25, 2.7, -1.3, 1e-9])
def test_powers_match_scipy(rng, n):
    ours, theirs = pair(rng, (6,))
    close((ours**n).as_matrix(), scipy_pow(theirs, n).as_matrix(), 1e-11)
    close((ours[1] ** n).as_matrix(), scipy_pow(theirs[1], n).as_matrix(), 1e-11)
    if abs(n) <= 1 or float(n).is_integer():  # scipy's own __pow__ where it is accurate
        close((ours**n).as_matrix(), (theirs**n).as_matrix(), 1e-11)
    if float(n).is_integer():  # integer powers: repeated products
        k = abs(int(n))
        base = ours if n >= 0 else ours.inv()
        prod = RigidTransform.identity(6)
        for _ in range(k):
            prod = prod * base
        close((ours**n).as_matrix(), prod.as_matrix(), 1e-11)


def test_powers_near_the_identity_and_a_half_turn(rng):
    w = special_rotvecs()
    xi = np.concatenate([w, rng.normal(size=w.shape)], axis=1)
    T = RigidTransform.from_exp_coords(xi)
    for n in (0.5, 2.0, -0.7):
        with np.errstate(under="ignore"):  # scipy's squares of the tiny angles underflow
            theirs = scipy_pow(ST.from_exp_coords(xi), n).as_matrix()
        close((T**n).as_matrix(), theirs, 1e-11)
    np.testing.assert_array_equal((T**0).as_matrix(), np.broadcast_to(np.eye(4), (len(xi), 4, 4)))
    assert (T**1) is T
    with pytest.raises(ValueError, match="n must be finite"):
        T ** math.nan
    with pytest.raises(TypeError, match="n must be a real number"):
        T ** "2"
    with pytest.raises(ValueError, match="n is too large"):
        T[-1] ** 1e300


def test_identity_concatenate_indexing_and_iteration(rng):
    assert RigidTransform.identity().single
    np.testing.assert_array_equal(RigidTransform.identity(3).as_matrix(), ST.identity(3).as_matrix())
    np.testing.assert_array_equal(RigidTransform.identity(shape=(2, 3)).as_matrix(), ST.identity(shape=(2, 3)).as_matrix())
    np.testing.assert_array_equal(RigidTransform.identity(shape=2).as_matrix(), ST.identity(shape=2).as_matrix())
    assert RigidTransform.identity(0).shape == (0,)
    with pytest.raises(ValueError, match="at most one"):
        RigidTransform.identity(2, shape=2)
    with pytest.raises(ValueError, match="num must be non-negative"):
        RigidTransform.identity(-1)
    a, sa = pair(rng, (4,))
    b, sb = pair(rng, ())
    cat = RigidTransform.concatenate([a, b, a[1:3]])
    close(cat.as_matrix(), ST.concatenate([sa, sb, sa[1:3]]).as_matrix())
    assert len(cat) == 7 and RigidTransform.concatenate(a).shape == (4,)
    with pytest.raises(TypeError, match="RigidTransform"):
        RigidTransform.concatenate([a, Rotation.identity()])
    with pytest.raises(ValueError, match="must not be empty"):
        RigidTransform.concatenate([])
    for index in (0, -1, slice(1, 3), [2, 0], np.array([True, False, True, False])):
        close(a[index].as_matrix(), sa[index].as_matrix())
    c, sc = pair(rng, (3, 4))
    for index in ((1, 2), 1, (slice(None), 0), (Ellipsis, 1), (np.array([0, 2]), slice(1, 3))):
        # NumPy's indexing: scipy 1.17 reads a tuple index as an index array along the first axis
        close(c[index].as_matrix(), sc.as_matrix()[(index if isinstance(index, tuple) else (index,)) + (slice(None),) * 2])
    close(np.array([T.as_matrix() for T in a]), sa.as_matrix())
    assert len(a) == 4
    for bad in (len, iter, lambda T: T[0]):
        with pytest.raises(TypeError, match="single transform"):
            bad(b)
    with pytest.raises(IndexError):
        a[4]


def test_mean_matches_scipy(rng):
    ours, theirs = pair(rng, (9,), scale=0.5)
    close(ours.mean().as_matrix(), theirs.mean().as_matrix())
    w = rng.random(9)
    close(ours.mean(w).as_matrix(), theirs.mean(w).as_matrix())
    grid, sgrid = pair(rng, (3, 4))
    close(grid.mean().as_matrix(), sgrid.mean().as_matrix())
    w2 = rng.random((3, 4))
    close(grid.mean(w2).as_matrix(), sgrid.mean(w2).as_matrix())
    one = ours[0]
    assert one.mean() is one
    with pytest.raises(ValueError, match="weights must have shape"):
        ours.mean(np.ones(3))
    with pytest.raises(ValueError, match="weights must be non-negative"):
        ours.mean(-w)
    with pytest.raises(ValueError, match="empty RigidTransform"):
        RigidTransform.identity(0).mean()


def test_approx_equal(rng):
    T, _ = pair(rng, (5,))
    nudged = RigidTransform.from_translation([1e-10, 0.0, 0.0]) * T * RigidTransform.from_rotation(Rotation.from_rotvec([0.0, 1e-10, 0.0]))
    assert np.all(T.approx_equal(nudged))
    assert not np.any(T.approx_equal(RigidTransform.from_translation([1e-6, 0.0, 0.0]) * T))
    assert not np.any(T.approx_equal(T * RigidTransform.from_rotation(Rotation.from_rotvec([0.0, 1e-6, 0.0]))))
    assert np.all(T.approx_equal(RigidTransform.from_translation([1e-6, 0.0, 0.0]) * T, atol=1e-5))
    turned = T * RigidTransform.from_rotation(Rotation.from_rotvec([0.0, 1e-6, 0.0]))
    assert np.all(T.approx_equal(turned, atol=1e-5, rotation_atol=1e-5))
    assert np.all(T.approx_equal(turned, atol=1e-5, rotation_atol=1e-3, degrees=True))
    assert T[0].approx_equal(T[0]) is True
    assert T.approx_equal(T[0]).tolist() == [True, False, False, False, False]
    with pytest.raises(TypeError, match="other must be a RigidTransform"):
        T.approx_equal(T.rotation)
    with pytest.raises(ValueError, match="atol"):
        T.approx_equal(T, -1.0)


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(("call", "error", "message"), [
    (lambda: RigidTransform.from_matrix(np.eye(3)), ValueError, r"matrix must have shape \(\.\.\., 4, 4\)"),
    (lambda: RigidTransform.from_matrix(np.ones((2, 4, 3))), ValueError, r"matrix must have shape"),
    (lambda: RigidTransform.from_matrix("eye"), TypeError, "matrix"),
    (lambda: RigidTransform.from_matrix(np.full((4, 4), np.nan)), ValueError, "matrix contains NaN or inf"),
    (lambda: RigidTransform.from_matrix(np.diag([1.0, 1, 1, 2])), ValueError, r"matrix must have the bottom row \(0, 0, 0, 1\)"),
    (lambda: RigidTransform.from_matrix(np.stack([np.eye(4), np.eye(4) + np.eye(4, k=-3)])), ValueError, r"bottom row .*at index \(1,\)"),
    (lambda: RigidTransform.from_matrix(np.diag([1.0, 1, -1, 1])), ValueError, r"matrix\[\.\.\., :3, :3\] is not a rotation: det"),
    (lambda: RigidTransform.from_matrix(np.diag([1.0, 1, 1.01, 1])), ValueError, r"matrix\[\.\.\., :3, :3\] is not a rotation: .* exceeds atol"),
    (lambda: RigidTransform.from_matrix(np.stack([np.eye(4), np.diag([1.0, 1, 1.01, 1])])), ValueError, r"is not a rotation.*index"),
    (lambda: RigidTransform.from_matrix(np.eye(4), atol=-1.0), ValueError, "atol"),
    (lambda: RigidTransform.from_matrix(np.eye(4), orthonormalize="no"), TypeError, "orthonormalize"),
    (lambda: RigidTransform.from_translation([1.0, 2.0]), ValueError, r"translation must have shape \(\.\.\., 3\)"),
    (lambda: RigidTransform.from_translation([1.0, np.inf, 2.0]), ValueError, "translation contains NaN or inf"),
    (lambda: RigidTransform.from_translation([1.0, 1e301, 2.0]), ValueError, "translation has an entry of magnitude above"),
    (lambda: RigidTransform.from_components([1.0, np.nan, 0], Rotation.identity()), ValueError, "translation contains NaN"),
    (lambda: RigidTransform.from_components([1.0, 0, 0], np.eye(3)), TypeError, "rotation must be a Rotation"),
    (lambda: RigidTransform.from_rotation(np.eye(3)), TypeError, "rotation must be a Rotation"),
    (lambda: RigidTransform.from_exp_coords(np.ones(5)), ValueError, r"exp_coords must have shape \(\.\.\., 6\)"),
    (lambda: RigidTransform.from_exp_coords([0, 0, np.nan, 1, 2, 3]), ValueError, "exp_coords contains NaN or inf"),
    (lambda: RigidTransform.from_exp_coords([0, 0, 1e17, 1, 2, 3]), ValueError, r"exp_coords\[\.\.\., :3\] has an entry of magnitude above 1e\+16"),
    (lambda: RigidTransform.from_dual_quat(np.ones(7)), ValueError, r"dual_quat must have shape \(\.\.\., 8\)"),
    (lambda: RigidTransform.from_dual_quat([1.0, 0, 0, 0, 0, np.nan, 0, 0]), ValueError, "dual_quat contains NaN or inf"),
    (lambda: RigidTransform.from_dual_quat([0.0, 0, 0, 0, 1, 2, 3, 4]), ValueError, "dual_quat must have a non-zero real part"),
    (lambda: RigidTransform.from_dual_quat(np.zeros((2, 8))), ValueError, r"non-zero real part .*at index \(0,\)"),
    (lambda: RigidTransform.from_dual_quat(np.zeros(8)), ValueError, "non-zero real part"),
    (lambda: RigidTransform.from_dual_quat(np.eye(8)[0], scalar_first=1), TypeError, "scalar_first"),
    (lambda: RigidTransform.identity().as_dual_quat(scalar_first=None), TypeError, "scalar_first"),
])
def test_bad_input_is_refused_naming_the_argument(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_matrices_within_atol_or_orthonormalized_are_accepted(rng):
    M = ST.from_exp_coords(rng.normal(size=6)).as_matrix()
    noisy = M.copy()
    noisy[:3, :3] += 1e-8 * rng.normal(size=(3, 3))
    # within atol: the rotation block's quaternion (matrix_to_quat), near the nearest rotation to the noise's order,
    # as scipy's own quaternion step is (neither is the exact projection)
    close(RigidTransform.from_matrix(noisy).as_matrix(), ST.from_matrix(noisy).as_matrix(), 1e-7)
    exact = rot.nearest_rotation(noisy[:3, :3])
    close(RigidTransform.from_matrix(noisy, orthonormalize=True).as_matrix()[:3, :3], exact)
    very = M.copy()
    very[:3, :3] *= 1.1
    with pytest.raises(ValueError, match="not a rotation"):
        RigidTransform.from_matrix(very)
    close(RigidTransform.from_matrix(very, orthonormalize=True).as_matrix(), ST.from_matrix(very).as_matrix())
    close(RigidTransform.from_matrix(very, orthonormalize=True).as_matrix(), M)


# --------------------------------------------------------------------------- ownership, immutability, pickling


def test_inputs_are_not_modified_and_not_kept(rng):
    M = ST.from_exp_coords(rng.normal(size=(3, 6))).as_matrix()
    xi, t, dq = rng.normal(size=(3, 6)), rng.normal(size=(3, 3)), rng.normal(size=(3, 8))
    v = rng.normal(size=(3, 3))
    saved = [a.copy() for a in (M, xi, t, dq, v)]
    made = [RigidTransform.from_matrix(M), RigidTransform.from_exp_coords(xi), RigidTransform.from_translation(t),
            RigidTransform.from_components(t, Rotation.identity()), RigidTransform.from_dual_quat(dq),
            RigidTransform.from_dual_quat(dq, scalar_first=False)]
    before = [T.as_matrix() for T in made]
    for T in made:
        T.apply(v), T.apply(v, inverse=True)
    for a, b in zip((M, xi, t, dq, v), saved):
        np.testing.assert_array_equal(a, b)
        assert a.flags.writeable
    for a in (M, xi, t, dq):
        a[...] = 7.0  # the objects own their data
    for T, m in zip(made, before):
        np.testing.assert_array_equal(T.as_matrix(), m)


def test_outputs_are_new_arrays(rng):
    T = pair(rng, (3,))[0]
    m0 = T.as_matrix()
    outs = (T.as_matrix(), T.translation, T.as_components()[0], T.as_exp_coords(), T.as_dual_quat(), T.as_dual_quat(scalar_first=False))
    for out in outs + (T.apply(np.zeros(3)), T.apply(np.zeros(3), inverse=True)):
        out[...] = 5.0
    np.testing.assert_array_equal(T.as_matrix(), m0)
    P = RigidTransform.from_translation(np.ones(3))
    P.translation[0] = 3.0
    np.testing.assert_array_equal(P.translation, np.ones(3))


def test_immutable_pickled_and_copied(rng):
    T = pair(rng, (4,))[0]
    lazy = RigidTransform.from_exp_coords(rng.normal(size=(2, 6)))
    for obj in (T, T[1], lazy, lazy[0]):
        for back in (pickle.loads(pickle.dumps(obj)), copy.copy(obj), copy.deepcopy(obj)):
            assert isinstance(back, RigidTransform) and back.shape == obj.shape
            np.testing.assert_array_equal(back.as_matrix(), obj.as_matrix())
    with pytest.raises(AttributeError, match="immutable"):
        T._t = np.zeros(3)
    with pytest.raises(AttributeError, match="immutable"):
        del T._r
    assert repr(T[0]).startswith("RigidTransform.from_matrix(")
    assert bool(RigidTransform.identity(0)) is True
    assert rot.RigidTransform is RigidTransform


def test_docstring_examples():
    import doctest

    import rotations.rigid

    result = doctest.testmod(rotations.rigid, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 25 and result.failed == 0


# --------------------------------------------------------------------------- accuracy against 50-digit mpmath

EPS = np.finfo(float).eps


def _mp_twist_exp(xi):
    import mpmath as mp

    w, v = [mp.mpf(float(x)) for x in xi[:3]], [mp.mpf(float(x)) for x in xi[3:]]
    X = mp.matrix([[0, -w[2], w[1], v[0]], [w[2], 0, -w[0], v[1]], [-w[1], w[0], 0, v[2]], [0, 0, 0, 0]])
    return np.array(mp.expm(X).tolist(), dtype=float)


def _mp_log(q, t):
    """(omega, J_l(omega)^-1 t) of the unit quaternion q (w >= 0) and translation t, in 50 digits."""
    import mpmath as mp

    qw, qv = mp.mpf(float(q[0])), [mp.mpf(float(x)) for x in q[1:]]
    s = mp.sqrt(sum(x * x for x in qv))
    if s == 0:
        return np.concatenate([np.zeros(3), t])
    theta = 2 * mp.atan2(s, qw)
    w = [theta * x / s for x in qv]
    S = mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    c = (1 - (theta / 2) * mp.cot(theta / 2)) / theta**2
    J = mp.eye(3) - S / 2 + c * S * S
    v = J * mp.matrix([mp.mpf(float(x)) for x in t])
    return np.array([float(x) for x in w] + [float(v[i]) for i in range(3)])


def test_exp_and_log_within_eight_eps_of_mpmath(rng):
    import mpmath as mp

    with mp.workdps(50):
        w = special_rotvecs()[::3]
        xi = np.concatenate([w, rng.normal(size=w.shape) * 3], axis=1)
        for x in np.concatenate([xi, rng.normal(size=(6, 6)) * 2]):
            ref = _mp_twist_exp(x)
            err = np.abs(RigidTransform.from_exp_coords(x).as_matrix() - ref).max() / max(1.0, np.abs(ref).max())
            assert err <= 8 * EPS, (x, err / EPS)
        # the log of random transforms and of those near the identity and a half turn
        T = RigidTransform.concatenate([pair(rng, (12,))[0], RigidTransform.from_exp_coords(xi)])
        q, t, back = T.rotation.as_quat(), T.translation, T.as_exp_coords()
        for i in range(len(T)):
            ref = _mp_log(q[i], t[i])
            assert np.abs(back[i] - ref).max() / max(1.0, np.abs(ref).max()) <= 8 * EPS
