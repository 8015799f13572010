"""scipy parity (issue 30): modified Rodrigues parameters, scalar-last quaternions, ``as_quat(canonical=)``,
``from_matrix(assume_valid=)``, item assignment, ``reduce`` and ``create_group``, each against scipy's
``Rotation`` (values to 1e-12, quaternions compared with ``w >= 0``), bad input refused naming the argument,
and the caller's arrays never modified."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S

import rotations as rot
from rotations import Rotation
from rotations.accuracy.references import mp, mp_mrp_quat, mp_quat_mrp

EPS = np.finfo(float).eps
GROUPS = ["I", "O", "T", "C1", "C2", "C5", "D1", "D2", "D3", "D8"]


def _canon(q):
    """Scalar-first quaternions with ``w >= 0`` (scipy keeps either sign)."""
    q = np.asarray(q, dtype=float)
    return np.where(q[..., :1] < 0, -q, q)


def _same_rotations(a, b, tol=1e-12):
    np.testing.assert_allclose(a.as_matrix(), b.as_matrix(), atol=tol, rtol=0)


@pytest.fixture
def quats():
    q = np.random.default_rng(30).normal(size=(200, 4))
    q[:10, 0] = 0.0  # half turns: w = 0, where the sign of the MRP is a choice
    q[10:20, 0] = 1e-9
    q[20:30, 0] *= -1
    return q


# ------------------------------------------------------------------ modified Rodrigues parameters
def test_as_mrp_matches_scipy(quats):
    ours, theirs = Rotation.from_quat(quats).as_mrp(), S.from_quat(quats, scalar_first=True).as_mrp()
    ok = quats[:, 0] != 0
    np.testing.assert_allclose(ours[ok], theirs[ok], atol=1e-12, rtol=0)
    # at w = 0 both signs are the half turn (|p| = 1): the rotations agree
    _same_rotations(Rotation.from_mrp(ours), S.from_mrp(theirs))
    assert np.all(np.linalg.norm(ours, axis=1) <= 1 + 2 * EPS)
    np.testing.assert_allclose(rot.quat_to_mrp(quats)[ok], ours[ok], atol=2 * EPS, rtol=0)  # unnormalised q: the same p
    np.testing.assert_allclose(rot.quat_to_mrp(-quats[ok]), ours[ok], atol=2 * EPS, rtol=0)  # q and -q


def test_from_mrp_matches_scipy_including_shadows():
    rng = np.random.default_rng(1)
    p = rng.normal(size=(300, 3)) * 10.0 ** rng.uniform(-8, 8, (300, 1))
    _same_rotations(Rotation.from_mrp(p), S.from_mrp(p))
    np.testing.assert_allclose(Rotation.from_mrp(p).as_quat(), _canon(S.from_mrp(p).as_quat(scalar_first=True)), atol=1e-12, rtol=0)
    shadow = -p / np.sum(p * p, axis=1, keepdims=True)
    np.testing.assert_allclose(rot.mrp_to_quat(shadow), rot.mrp_to_quat(p), atol=4 * EPS, rtol=0)
    # the round trip lands on the representative with |p| <= 1
    back = Rotation.from_mrp(p).as_mrp()
    small = np.linalg.norm(p, axis=1) <= 1
    np.testing.assert_allclose(back[small], p[small], atol=1e-12, rtol=1e-12)
    np.testing.assert_allclose(back[~small], shadow[~small], atol=1e-12, rtol=1e-12)


def test_mrp_shapes_and_single_path_bits():
    p = np.random.default_rng(2).normal(size=(4, 5, 3))
    r = Rotation.from_mrp(p)
    assert r.shape == (4, 5) and r.as_mrp().shape == (4, 5, 3)
    assert Rotation.from_mrp(p[0, 0]).single and Rotation.from_mrp(p[0, 0]).as_mrp().shape == (3,)
    flat = p.reshape(-1, 3)
    np.testing.assert_array_equal(np.array([rot.mrp_to_quat(x) for x in flat]), rot.mrp_to_quat(flat))
    q = rot.mrp_to_quat(flat)
    np.testing.assert_array_equal(np.array([rot.quat_to_mrp(x) for x in q]), rot.quat_to_mrp(q))


MRP_STRESS = [[0.0, 0.0, 1.0], [1 - 2**-52, 0.0, 0.0], [0.6, 0.8 * (1 + 2**-52), 0.0], [3e-200, 0, 0], [1e149, -2e148, 5e147], [0.3, -0.4, 1e-3]]


@pytest.mark.parametrize("p", MRP_STRESS)
def test_mrp_to_quat_within_four_eps_of_mpmath(p):
    ref = mp_mrp_quat([mp.mpf(x) for x in p])
    out = rot.mrp_to_quat(p)
    err = min(max(abs(mp.mpf(float(a)) - b) for a, b in zip(out, r)) for r in (ref, [-x for x in ref])) / EPS
    assert err <= 4, err


@pytest.mark.parametrize("q", [[1.0, 0, 0, 0], [-1.0, 0, 0, 0], [0.0, 0.0, 0.0, 1.0], [1e-9, 1.0, -2.0, 3.0], [-0.5, 0.5, 0.5, 0.5], [3e120, 1e120, 0, 2e119]])
def test_quat_to_mrp_within_four_eps_of_mpmath(q):
    ref = mp_quat_mrp([mp.mpf(x) for x in q])
    err = max(abs(mp.mpf(float(a)) - b) for a, b in zip(rot.quat_to_mrp(q), ref)) / EPS
    assert err <= 4, err


@pytest.mark.parametrize("bad,match", [
    ([0.0, 1.0], "mrp must have shape"), ([np.nan, 0, 0], "mrp"), ([2e150, 0, 0], "mrp has an entry of magnitude"), ("abc", "mrp"),
])  # fmt: skip
def test_from_mrp_refuses_bad_input_naming_mrp(bad, match):
    with pytest.raises((ValueError, TypeError), match=match):
        Rotation.from_mrp(bad)


def test_mrp_functions_refuse_naming_their_argument():
    with pytest.raises(ValueError, match="^p "):
        rot.mrp_to_quat([[0.0, 0, 0], [np.inf, 0, 0]])
    with pytest.raises(ValueError, match="^q "):
        rot.quat_to_mrp([0.0, 0, 0, 0])


# ------------------------------------------------------------------ quaternion layouts
def test_scalar_first_flag_round_trips_with_scipy(quats):
    ours = Rotation.from_quat(quats[:, [1, 2, 3, 0]], scalar_first=False)
    theirs = S.from_quat(quats[:, [1, 2, 3, 0]])
    _same_rotations(ours, theirs)
    np.testing.assert_allclose(ours.as_quat(scalar_first=False), _canon(theirs.as_quat(scalar_first=True))[:, [1, 2, 3, 0]], atol=1e-12, rtol=0)
    np.testing.assert_allclose(ours.as_quat(), Rotation.from_quat(quats).as_quat(), atol=0, rtol=0)


def test_as_quat_canonical_matches_scipy(quats):
    r = Rotation.from_quat(quats)
    for sf in (True, False):
        np.testing.assert_allclose(r.as_quat(canonical=True, scalar_first=sf), S.from_quat(quats, scalar_first=True).as_quat(canonical=True, scalar_first=sf),
                                   atol=1e-12, rtol=0)
    # the tie at w = 0: the first non-zero of x, y, z is positive
    q = Rotation.from_quat([[0.0, 0.0, -1.0, 2.0], [0.0, -3.0, 1.0, 0.0]]).as_quat(canonical=True)
    assert q[0, 2] > 0 and q[1, 1] > 0
    np.testing.assert_array_equal(Rotation.from_quat([0.0, 0.0, -1.0, 2.0]).as_quat(canonical=False), -q[0] + 0.0)


def test_quaternion_flags_refuse_non_booleans():
    for kw in ({"scalar_first": "no"}, {"canonical": 2}):
        with pytest.raises((TypeError, ValueError), match=next(iter(kw))):
            Rotation.identity().as_quat(**kw)
    with pytest.raises((TypeError, ValueError), match="scalar_first"):
        Rotation.from_quat([1.0, 0, 0, 0], scalar_first=None)


# ------------------------------------------------------------------ from_matrix(assume_valid=True)
def test_from_matrix_assume_valid_matches_scipy():
    M = S.random(50, rng=3).as_matrix()
    ours = Rotation.from_matrix(M, assume_valid=True)
    _same_rotations(ours, S.from_matrix(M, assume_valid=True))
    np.testing.assert_array_equal(ours.as_quat(), Rotation.from_matrix(M).as_quat())
    # no orthogonality check: a slightly off matrix is taken as given (the default refuses it)
    off = M[0] * (1 + 1e-3)
    Rotation.from_matrix(off, assume_valid=True)
    with pytest.raises(ValueError, match="R is not a rotation"):
        Rotation.from_matrix(off)


@pytest.mark.parametrize("bad,match", [(np.eye(4), "R must have shape"), (np.full((3, 3), np.nan), "R"), (np.ones(3), "R must have shape")])
def test_from_matrix_assume_valid_still_refuses_shapes_and_non_finite(bad, match):
    with pytest.raises(ValueError, match=match):
        Rotation.from_matrix(bad, assume_valid=True)
    with pytest.raises((TypeError, ValueError), match="assume_valid"):
        Rotation.from_matrix(np.eye(3), assume_valid="yes")


# ------------------------------------------------------------------ item assignment
@pytest.mark.parametrize("index", [1, -1, slice(1, 3), slice(None, None, 2), np.array([0, 3]), np.array([True, False, True, False, True])])
def test_setitem_matches_scipy(index):
    q = np.random.default_rng(4).normal(size=(5, 4))
    ours, theirs = Rotation.from_quat(q), S.from_quat(q, scalar_first=True)
    n = len(np.arange(5)[index]) if not isinstance(index, int) else None
    v = np.random.default_rng(5).normal(size=(4,) if n is None else (n, 4))
    ours[index] = Rotation.from_quat(v)
    theirs[index] = S.from_quat(v, scalar_first=True)
    _same_rotations(ours, theirs)
    assert ours.shape == (5,)
    np.testing.assert_array_equal(ours.as_quat(), _canon(ours.as_quat()))  # still canonical


def test_setitem_broadcasts_a_single_value_and_keeps_other_objects():
    r = Rotation.random(6, rng=1)
    before = r.as_quat()
    view = r[1:4]  # an earlier slice keeps its values
    from_rv = Rotation.from_rotvec(np.zeros((3, 3)))
    from_rv[0] = Rotation.from_rotvec([0.0, 0.0, 1.0])  # built from rotation vectors: as_matrix follows the assignment
    np.testing.assert_allclose(from_rv.as_matrix()[0], rot.exp_map([0.0, 0.0, 1.0]), atol=1e-15)
    r[1:4] = Rotation.identity()
    np.testing.assert_array_equal(r.as_quat()[1:4], np.tile([1.0, 0, 0, 0], (3, 1)))
    np.testing.assert_array_equal(view.as_quat(), before[1:4])
    np.testing.assert_array_equal(r.as_quat()[[0, 4, 5]], before[[0, 4, 5]])


def test_setitem_after_slerp_leaves_its_keys():
    keys = Rotation.from_rotvec([[0.0, 0, 0], [0.0, 0, 1.0]])
    s = rot.Slerp([0.0, 1.0], keys)
    keys[1] = Rotation.identity()
    np.testing.assert_allclose(s(0.5).as_rotvec(), [0.0, 0.0, 0.5], atol=1e-15)


def test_setitem_refusals():
    r = Rotation.random(3, rng=2)
    with pytest.raises(TypeError, match="Single rotation is not subscriptable"):
        Rotation.identity()[0] = Rotation.identity()
    with pytest.raises(TypeError, match="value must be a Rotation object"):
        r[0] = np.array([1.0, 0, 0, 0])
    with pytest.raises(ValueError, match="value"):
        r[0:2] = Rotation.random(3, rng=3)
    with pytest.raises(TypeError, match="index"):
        r["a"] = Rotation.identity()
    with pytest.raises(IndexError):
        r[7] = Rotation.identity()
    with pytest.raises(AttributeError):
        r._qc = None


# ------------------------------------------------------------------ create_group
@pytest.mark.parametrize("group", GROUPS)
@pytest.mark.parametrize("axis", ["X", "y", "Z"])
def test_create_group_matches_scipy(group, axis):
    ours, theirs = Rotation.create_group(group, axis), S.create_group(group, axis)
    assert ours.shape == theirs.shape
    np.testing.assert_allclose(ours.as_quat(), _canon(theirs.as_quat(scalar_first=True)), atol=1e-12, rtol=0)
    # closed under composition: every product is an element
    prod = (ours[:, None] * ours[None, :]).as_matrix().reshape(-1, 1, 9)
    assert np.abs(prod - ours.as_matrix().reshape(1, -1, 9)).max(axis=2).min(axis=1).max() < 1e-12


@pytest.mark.parametrize("group,axis,match", [
    (1, "Z", "`group` argument must be a string"), ("X", "Z", "`group` must be one of"), ("C0", "Z", "Group order must be positive.*`group`"),
    ("D", "Z", "`group` must be one of"), ("C-2", "Z", "`group` must be one of"), ("T", "w", "`axis` must be one of"), ("O", 2, "`axis` must be one of"),
])  # fmt: skip
def test_create_group_refusals(group, axis, match):
    with pytest.raises(ValueError, match=match):
        Rotation.create_group(group, axis)
    with pytest.raises(ValueError, match=match.split(".*")[0]):  # scipy refuses them too, in the same words
        S.create_group(group, axis)


# ------------------------------------------------------------------ reduce
@pytest.mark.parametrize("left,right", [("O", None), (None, "T"), ("I", None), ("C3", "D2"), ("I", "D3"), ("C4", "C4")])
def test_reduce_matches_scipy(left, right, quats):
    p, sp_ = Rotation.from_quat(quats), S.from_quat(quats, scalar_first=True)
    ol, orr = (None if g is None else Rotation.create_group(g) for g in (left, right))
    sl, sr = (None if g is None else S.create_group(g) for g in (left, right))
    ours, li, ri = p.reduce(ol, orr, return_indices=True)
    theirs, sli, sri = sp_.reduce(sl, sr, return_indices=True)
    # the smallest angle is the same; where no two pairs tie, so are the pair and the rotation
    np.testing.assert_allclose(ours.magnitude(), theirs.magnitude(), atol=1e-12, rtol=0)
    assert (li is None) == (left is None) and (ri is None) == (right is None)
    lq = np.ones(len(quats), int) if li is None else li
    sq = np.ones(len(quats), int) if sli is None else sli
    rq = np.ones(len(quats), int) if ri is None else ri
    srq = np.ones(len(quats), int) if sri is None else sri
    same = (lq == sq) & (rq == srq)
    _same_rotations(ours[same], S.from_quat(theirs.as_quat()[same]))
    if left in (None, "O", "I") and right in (None, "T"):  # one group: generic p has no ties
        assert same.all()
    # the indices give the reduced rotation
    if li is not None and ri is not None:
        _same_rotations(ol[li] * p * orr[ri], ours)


def test_reduce_single_and_identities():
    p = Rotation.from_rotvec([0.0, 0.0, 1.7])
    assert p.reduce() is p
    r, li, ri = p.reduce(Rotation.create_group("C4"), return_indices=True)
    rs, sli, _ = S.from_rotvec([0.0, 0.0, 1.7]).reduce(S.create_group("C4"), return_indices=True)
    assert r.single and ri is None and li.shape == sli.shape == (1,) and li[0] == sli[0] == 3
    _same_rotations(r, rs)
    assert Rotation.identity(3).reduce(return_indices=True)[1:] == (None, None)
    with pytest.raises(TypeError, match="left must be a Rotation"):
        p.reduce(left=np.eye(4))
    with pytest.raises((TypeError, ValueError), match="return_indices"):
        p.reduce(Rotation.create_group("C2"), return_indices="yes")


# ------------------------------------------------------------------ inputs are not modified
def test_inputs_not_modified(quats):
    p = np.random.default_rng(6).normal(size=(10, 3))
    M = S.random(10, rng=6).as_matrix()
    for arr, call in ((p, lambda a: Rotation.from_mrp(a)), (p, rot.mrp_to_quat), (quats, rot.quat_to_mrp),
                      (quats, lambda a: Rotation.from_quat(a, scalar_first=False)), (M, lambda a: Rotation.from_matrix(a, assume_valid=True))):
        before = arr.copy()
        call(arr)
        np.testing.assert_array_equal(arr, before)
    g = Rotation.create_group("O")
    gq = g.as_quat()
    r = Rotation.from_quat(quats)
    rq = r.as_quat()
    r.reduce(g, g)
    np.testing.assert_array_equal(g.as_quat(), gq)
    np.testing.assert_array_equal(r.as_quat(), rq)
    v = Rotation.random(2, rng=1)
    vq = v.as_quat()
    r[:2] = v
    np.testing.assert_array_equal(v.as_quat(), vq)


def test_groups_docstring_examples():
    import doctest

    import rotations.groups

    result = doctest.testmod(rotations.groups, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 1 and result.failed == 0
