"""Unit tests of every public function: values, shapes, broadcasting, both code paths, bad input."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import rotations as rot

EPS = np.finfo(float).eps


def random_rotvecs(rng, n):
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return axes * rng.uniform(0, np.pi, size=(n, 1))


# ---------------------------------------------------------------- values against scipy
def test_exp_map_matches_scipy(rng):
    w = random_rotvecs(rng, 200)
    np.testing.assert_allclose(rot.exp_map(w), Rotation.from_rotvec(w).as_matrix(), atol=4 * EPS)


def test_log_map_inverts_exp(rng):
    w = random_rotvecs(rng, 200)
    np.testing.assert_allclose(rot.log_map(rot.exp_map(w)), w, atol=8 * EPS)


def test_euler_matches_scipy_extrinsic_xyz(rng):
    angles = rng.uniform(-np.pi, np.pi, size=(100, 3))
    angles[:, 1] /= 2
    R = Rotation.from_euler("xyz", angles).as_matrix()
    np.testing.assert_allclose(rot.euler_to_matrix(angles), R, atol=4 * EPS)
    np.testing.assert_allclose(rot.matrix_to_euler(R), angles, atol=1e-12)


def test_elementary_rotations():
    a = 0.3
    c, s = math.cos(a), math.sin(a)
    np.testing.assert_array_equal(rot.rot_x(a), [[1, 0, 0], [0, c, -s], [0, s, c]])
    np.testing.assert_array_equal(rot.rot_y(a), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    np.testing.assert_array_equal(rot.rot_z(a), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    np.testing.assert_allclose(rot.euler_to_matrix([0.1, 0.2, 0.3]), rot.rot_z(0.3) @ rot.rot_y(0.2) @ rot.rot_x(0.1), atol=4 * EPS)


def test_hat_vee():
    w = np.array([1.0, -2.0, 3.0])
    v = np.array([0.5, 0.25, -1.0])
    np.testing.assert_allclose(rot.hat(w) @ v, np.cross(w, v))
    np.testing.assert_array_equal(rot.vee(rot.hat(w)), w)
    assert rot.hat(np.zeros((2, 5, 3))).shape == (2, 5, 3, 3)


def test_quaternion_conversions_match_scipy(rng):
    q = rng.normal(size=(100, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = Rotation.from_quat(q, scalar_first=True).as_matrix()
    np.testing.assert_allclose(rot.quat_to_matrix(q), R, atol=4 * EPS)
    q_ours = rot.matrix_to_quat(R)
    assert np.all(q_ours[:, 0] >= 0)
    np.testing.assert_allclose(q_ours, q * np.sign(q[:, :1]), atol=4 * EPS)
    np.testing.assert_allclose(rot.quat_to_matrix(3.0 * q), R, atol=4 * EPS)  # homogeneous


def test_quat_multiply_is_composition(rng):
    p, q = rng.normal(size=(2, 50, 4))
    lhs = rot.quat_to_matrix(rot.quat_multiply(p, q))
    np.testing.assert_allclose(lhs, rot.quat_to_matrix(p) @ rot.quat_to_matrix(q), atol=1e-14)
    np.testing.assert_array_equal(rot.quat_multiply([0, 1.0, 0, 0], [0, 0, 1.0, 0]), [0, 0, 0, 1.0])  # i j = k


def test_rotvec_quat_round_trip(rng):
    w = random_rotvecs(rng, 100)
    q = rot.rotvec_to_quat(w)
    assert np.all(q[:, 0] >= 0)
    np.testing.assert_allclose(rot.quat_to_rotvec(q), w, atol=8 * EPS)
    np.testing.assert_allclose(rot.quat_to_matrix(q), rot.exp_map(w), atol=4 * EPS)


def test_axis_angle_round_trip(rng):
    w = random_rotvecs(rng, 100)
    angle = np.linalg.norm(w, axis=1)
    axis = w / angle[:, None]
    R = rot.axis_angle_to_matrix(5 * axis, angle)  # axis need not be unit
    np.testing.assert_allclose(R, rot.exp_map(w), atol=4 * EPS)
    axis2, angle2 = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(angle2, angle, atol=4 * EPS)
    np.testing.assert_allclose(axis2, axis, atol=1e-14)


def test_axis_angle_at_identity_and_pi():
    axis, angle = rot.matrix_to_axis_angle(np.eye(3))
    assert angle == 0.0 and np.linalg.norm(axis) == 1.0
    axis, angle = rot.matrix_to_axis_angle(np.diag([-1.0, 1.0, -1.0]))
    assert angle == pytest.approx(np.pi) and abs(axis[1]) == pytest.approx(1.0)


def test_is_rotation():
    assert rot.is_rotation(np.eye(3)) is True
    assert rot.is_rotation(np.diag([1.0, 1.0, -1.0])) is False
    assert rot.is_rotation(2 * np.eye(3)) is False
    assert rot.is_rotation(np.full((3, 3), np.nan)) is False
    batch = np.stack([np.eye(3), -np.eye(3), rot.exp_map([0.1, 0.2, 0.3])])
    np.testing.assert_array_equal(rot.is_rotation(batch), [True, False, True])
    near = np.eye(3) + 1e-7
    assert rot.is_rotation(near) and not rot.is_rotation(near, atol=1e-9)


# ---------------------------------------------------------------- shapes and both code paths
CASES = [
    ("hat", lambda r: (r.normal(size=3),)),
    ("exp_map", lambda r: (r.normal(size=3),)),
    ("log_map", lambda r: (rot.exp_map(r.normal(size=3)),)),
    ("rot_x", lambda r: (r.normal(),)),
    ("rot_y", lambda r: (r.normal(),)),
    ("rot_z", lambda r: (r.normal(),)),
    ("euler_to_matrix", lambda r: (r.normal(size=3),)),
    ("matrix_to_euler", lambda r: (rot.exp_map(r.normal(size=3)),)),
    ("axis_angle_to_matrix", lambda r: (r.normal(size=3), r.normal())),
    ("matrix_to_axis_angle", lambda r: (rot.exp_map(r.normal(size=3)),)),
    ("quat_to_matrix", lambda r: (r.normal(size=4),)),
    ("matrix_to_quat", lambda r: (rot.exp_map(r.normal(size=3)),)),
    ("quat_multiply", lambda r: (r.normal(size=4), r.normal(size=4))),
    ("rotvec_to_quat", lambda r: (r.normal(size=3),)),
    ("quat_to_rotvec", lambda r: (r.normal(size=4),)),
    ("quat_to_mrp", lambda r: (r.normal(size=4),)),
    ("mrp_to_quat", lambda r: (r.normal(size=3),)),
    ("angle_between", lambda r: (rot.exp_map(r.normal(size=3)), rot.exp_map(r.normal(size=3)))),
    ("quat_angle_between", lambda r: (r.normal(size=4), r.normal(size=4))),
    ("se3_hat", lambda r: (r.normal(size=6),)),
    ("se3_vee", lambda r: (rot.se3_hat(r.normal(size=6)),)),
    ("se3_exp", lambda r: (r.normal(size=6),)),
    ("se3_log", lambda r: (rot.se3_exp(r.normal(size=6)),)),
    ("se3_adjoint", lambda r: (rot.se3_exp(r.normal(size=6)),)),
    ("se3_left_jacobian", lambda r: (r.normal(size=6),)),
    ("se3_right_jacobian", lambda r: (r.normal(size=6),)),
    ("se3_left_jacobian_inv", lambda r: (r.normal(size=6),)),
    ("se3_right_jacobian_inv", lambda r: (r.normal(size=6),)),
]


def _as_tuple(x):
    return x if isinstance(x, tuple) else (x,)


@pytest.mark.parametrize("name,make", CASES, ids=[c[0] for c in CASES])
def test_single_and_batch_paths_agree(name, make, rng):
    fn = getattr(rot, name)
    singles = [make(rng) for _ in range(7)]
    outs = [_as_tuple(fn(*args)) for args in singles]
    batch_args = [np.stack([np.asarray(a[i]) for a in singles]).reshape((7,) + np.shape(singles[0][i])) for i in range(len(singles[0]))]
    batch = _as_tuple(fn(*batch_args))
    for k, b in enumerate(batch):
        single_stack = np.stack([np.asarray(o[k]) for o in outs])
        assert b.shape == single_stack.shape
        np.testing.assert_allclose(b, single_stack, rtol=0, atol=4 * EPS * max(1.0, float(np.abs(single_stack).max())))
    # leading dimensions broadcast and are preserved, including a 2-D batch and an empty batch
    grid = [np.broadcast_to(np.asarray(a), (2, 3) + np.shape(a)) for a in singles[0]]
    assert _as_tuple(fn(*grid))[0].shape[:2] == (2, 3)
    empty = [np.zeros((0,) + np.shape(a)) for a in singles[0]]
    if name in ("log_map", "matrix_to_euler", "matrix_to_axis_angle", "matrix_to_quat"):
        empty = [np.zeros((0, 3, 3))]
    assert _as_tuple(fn(*empty))[0].shape[0] == 0


def test_single_input_outputs_are_unbatched():
    assert rot.exp_map([0.1, 0.2, 0.3]).shape == (3, 3)
    assert rot.log_map(np.eye(3)).shape == (3,)
    axis, angle = rot.matrix_to_axis_angle(np.eye(3))
    assert axis.shape == (3,) and np.ndim(angle) == 0
    assert rot.matrix_to_quat(np.eye(3)).shape == (4,)


def test_broadcasting_two_arguments(rng):
    axes = rng.normal(size=(4, 1, 3))
    angles = rng.normal(size=(5,))
    assert rot.axis_angle_to_matrix(axes, angles).shape == (4, 5, 3, 3)
    assert rot.quat_multiply(rng.normal(size=(4, 1, 4)), rng.normal(size=(3, 4))).shape == (4, 3, 4)
    with pytest.raises(ValueError, match="broadcast"):
        rot.quat_multiply(rng.normal(size=(2, 4)), rng.normal(size=(3, 4)))


def test_inputs_are_not_modified(rng):
    R = rot.exp_map(rng.normal(size=(10, 3)))
    before = R.copy()
    rot.log_map(R), rot.matrix_to_quat(R), rot.matrix_to_euler(R), rot.matrix_to_axis_angle(R)
    np.testing.assert_array_equal(R, before)


def test_accepts_lists_ints_float32_and_non_contiguous(rng):
    np.testing.assert_allclose(rot.exp_map([0, 0, 1]), rot.exp_map(np.array([0.0, 0.0, 1.0])))
    w = rng.normal(size=(6, 3))
    np.testing.assert_allclose(rot.exp_map(w.astype(np.float32)), rot.exp_map(w.astype(np.float32).astype(float)))
    Rs = rot.exp_map(w)
    np.testing.assert_allclose(rot.log_map(Rs[::2]), rot.log_map(Rs)[::2])
    np.testing.assert_allclose(rot.log_map(np.swapaxes(np.swapaxes(Rs, 1, 2).copy(), 1, 2)), rot.log_map(Rs))


# ---------------------------------------------------------------- bad input
VECTOR_FUNCS = ["hat", "exp_map", "euler_to_matrix", "rotvec_to_quat", "mrp_to_quat"]
MATRIX_FUNCS = ["log_map", "matrix_to_euler", "matrix_to_axis_angle", "matrix_to_quat", "vee"]
QUAT_FUNCS = ["quat_to_matrix", "quat_to_rotvec", "quat_to_mrp"]
ANGLE_FUNCS = ["rot_x", "rot_y", "rot_z"]
#: Functions of two arguments: ``_call`` passes a valid second one.
PAIR_FUNCS = ["axis_angle_to_matrix", "quat_multiply", "angle_between", "quat_angle_between"]


def _call(name, x):
    fn = getattr(rot, name)
    if name == "axis_angle_to_matrix":
        return fn(x, 0.5)
    if name in ("quat_multiply", "quat_angle_between"):
        return fn(x, [1.0, 0, 0, 0])
    if name == "angle_between":
        return fn(x, np.eye(3))
    return fn(x)


BAD_SHAPES = {
    3: [(), (2,), (4,), (5, 2), (3, 4)],
    4: [(), (3,), (5,), (2, 3), (4, 3)],
    (3, 3): [(), (3,), (3, 4), (4, 3), (2, 3, 2), (9,)],
}


def _family(name):
    if name in QUAT_FUNCS + ["quat_multiply", "quat_angle_between"]:
        return 4
    return (3, 3) if name in MATRIX_FUNCS + ["angle_between"] else 3


@pytest.mark.parametrize("name", VECTOR_FUNCS + MATRIX_FUNCS + QUAT_FUNCS + PAIR_FUNCS)
@pytest.mark.parametrize("k", range(5))
def test_wrong_trailing_shape(name, k):
    shape = BAD_SHAPES[_family(name)][k]
    with pytest.raises(ValueError, match=r"must have shape"):
        _call(name, np.ones(shape))


@pytest.mark.parametrize("name", VECTOR_FUNCS + MATRIX_FUNCS + QUAT_FUNCS + ANGLE_FUNCS + PAIR_FUNCS)
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("batched", [False, True])
def test_non_finite(name, bad, batched):
    if name in MATRIX_FUNCS + ["angle_between"]:
        x = np.eye(3)
    elif name in QUAT_FUNCS + ["quat_multiply", "quat_angle_between"]:
        x = np.array([1.0, 0, 0, 0])
    elif name in ANGLE_FUNCS:
        x = np.array(0.5)
    else:
        x = np.array([0.1, 0.2, 0.3])
    x = x.copy()
    x.flat[-1] = bad
    if batched:
        x = np.stack([x, x])
    with pytest.raises(ValueError, match=r"NaN or inf"):
        _call(name, x)


@pytest.mark.parametrize("name", VECTOR_FUNCS + MATRIX_FUNCS + QUAT_FUNCS + ANGLE_FUNCS + PAIR_FUNCS)
@pytest.mark.parametrize("bad", ["abc", None, [["a", "b", "c"]], [1 + 2j, 0, 0], {"x": 1}])
def test_non_numeric_raises_type_error(name, bad):
    with pytest.raises(TypeError):
        _call(name, bad)


@pytest.mark.parametrize("name", MATRIX_FUNCS[:-1])
@pytest.mark.parametrize(
    "matrix,why",
    [
        (np.diag([1.0, 1.0, -1.0]), "det"),
        (-np.eye(3), "det"),
        (2 * np.eye(3), "exceeds atol"),
        (np.eye(3) + 1e-3, "exceeds atol"),
        (np.zeros((3, 3)), "det"),
    ],
)
@pytest.mark.parametrize("batched", [False, True])
def test_not_a_rotation(name, matrix, why, batched):
    x = np.stack([np.eye(3), matrix]) if batched else matrix
    with pytest.raises(ValueError, match=rf"R is not a rotation.*{why}"):
        getattr(rot, name)(x)


@pytest.mark.parametrize("name", MATRIX_FUNCS[:-1])
def test_rotation_tolerance_is_a_keyword(name):
    R = rot.exp_map([0.3, 0.2, 0.1]) + 1e-5
    with pytest.raises(ValueError, match="exceeds atol = 1e-06"):
        getattr(rot, name)(R)
    getattr(rot, name)(R, atol=1e-3)  # accepted with a looser tolerance
    getattr(rot, name)(R, atol=np.array(1e-3))  # a 0-d array is a number
    getattr(rot, name)(R, atol=np.float32(1e-3))
    with pytest.raises(ValueError, match="exceeds atol"):
        getattr(rot, name)(R, atol=np.array(1e-9))
    for bad_atol in (-1.0, np.nan, np.inf, np.array(-1.0)):
        with pytest.raises(ValueError, match="^atol must be a finite non-negative number"):
            getattr(rot, name)(np.eye(3), atol=bad_atol)
    for bad_atol in ("x", None, True, [1e-3], np.array([1e-3]), 1e-3j):
        with pytest.raises(TypeError, match="^atol must be a real number"):
            getattr(rot, name)(np.eye(3), atol=bad_atol)


@pytest.mark.parametrize("name", ["quat_to_matrix", "quat_to_rotvec", "quat_to_mrp", "quat_multiply", "quat_angle_between"])
@pytest.mark.parametrize("batched", [False, True])
def test_zero_quaternion(name, batched):
    q = np.zeros(4)
    if batched:
        q = np.stack([[1.0, 0, 0, 0], q])
    with pytest.raises(ValueError, match=r"q|p.*non-zero|must be non-zero"):
        _call(name, q)


@pytest.mark.parametrize("batched", [False, True])
def test_zero_axis(batched):
    axis = np.zeros((2, 3)) if batched else np.zeros(3)
    with pytest.raises(ValueError, match="axis must be non-zero"):
        rot.axis_angle_to_matrix(axis, 0.5)


def test_vee_rejects_non_skew():
    with pytest.raises(ValueError, match="S is not skew-symmetric"):
        rot.vee(np.eye(3))


def test_error_messages_name_the_argument():
    with pytest.raises(ValueError, match=r"^angles must have shape \(\.\.\., 3\), got \(2,\)$"):
        rot.euler_to_matrix([1.0, 2.0])
    with pytest.raises(ValueError, match=r"^w contains NaN or inf$"):
        rot.exp_map([0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match=r"^w contains NaN or inf \(at index \(1, 0\)\)$"):
        rot.exp_map([[[0.0, 0.0, 0.0]], [[0.0, np.nan, 0.0]]])
    with pytest.raises(ValueError, match=r"^q must be non-zero, got all zeros \(at index \(2,\)\)$"):
        rot.quat_to_matrix([[1.0, 0, 0, 0]] * 2 + [[0.0, 0, 0, 0]])
    with pytest.raises(TypeError, match=r"^q must hold real numbers"):
        rot.quat_to_matrix(["1", "0", "0", "0"])
    with pytest.raises(ValueError, match=r"index \(1,\)"):
        rot.log_map(np.stack([np.eye(3), 2 * np.eye(3)]))


def test_huge_rotation_vectors_are_rejected():
    with pytest.raises(ValueError, match="magnitude"):
        rot.exp_map([1e200, 0.0, 0.0])


def test_tiny_and_huge_quaternions_are_rescaled():
    q = np.array([np.cos(0.25), 0.0, 0.0, np.sin(0.25)])
    for scale in (1e-200, 1e200):
        np.testing.assert_allclose(rot.quat_to_matrix(scale * q), rot.rot_z(0.5), atol=4 * EPS)
        np.testing.assert_allclose(rot.quat_to_rotvec(scale * q), [0, 0, 0.5], atol=4 * EPS)


# ---------------------------------------------------------------- measured defects (issue 13)
def test_flat_list_of_nine_is_not_a_matrix():
    flat = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    for x in (flat, np.eye(3).ravel(), tuple(flat)):
        with pytest.raises(ValueError, match=r"^R must have shape \(\.\.\., 3, 3\), got \(9,\)$"):
            rot.log_map(x)


def test_list_of_row_arrays_of_the_wrong_shape_is_refused():
    rows = [np.array([[1.0, 0, 0]]), np.array([[0, 1.0, 0]]), np.array([[0, 0, 1.0]])]
    with pytest.raises(ValueError, match=r"^R must have shape \(\.\.\., 3, 3\), got \(3, 1, 3\)$"):
        rot.log_map(rows)
    # rows that are (3,) arrays are a matrix, on the fast path as on the array path
    np.testing.assert_array_equal(rot.log_map([r[0] for r in rows]), [0.0, 0.0, 0.0])


@pytest.mark.parametrize("name", ["rot_x", "rot_y", "rot_z"])
def test_a_list_of_angles_is_a_batch(name):
    fn = getattr(rot, name)
    assert fn([0.5]).shape == fn(np.array([0.5])).shape == (1, 3, 3)
    assert fn((0.5,)).shape == (1, 3, 3)
    np.testing.assert_array_equal(fn([0.5])[0], fn(0.5))
    assert fn(np.array(0.5)).shape == fn(0.5).shape == (3, 3)


def test_one_element_lists_follow_numpy_shapes():
    assert rot.axis_angle_to_matrix([0, 0, 1.0], [0.5]).shape == (1, 3, 3)
    assert rot.exp_map([[0.0, 0.0, 0.5]]).shape == (1, 3, 3)


@pytest.mark.parametrize(
    "name,value",
    [
        ("exp_map", [0.1, 0.2, 0.3]),
        ("log_map", np.eye(3)),
        ("rot_x", [0.1, 0.2]),
        ("quat_to_matrix", [1.0, 0, 0, 0]),
        ("vee", np.zeros((3, 3))),
        ("is_rotation", np.eye(3)),
    ],
)
def test_masked_arrays_are_refused_not_unmasked(name, value):
    masked = np.ma.masked_array(value, mask=np.zeros(np.shape(value), dtype=bool))
    arg = "angle" if name == "rot_x" else "S" if name == "vee" else "R" if name in ("log_map", "is_rotation") else "w" if name == "exp_map" else "q"
    with pytest.raises(TypeError, match=rf"^{arg} must not be a masked array"):
        getattr(rot, name)(masked)


def test_lists_of_masked_arrays_are_refused():
    rows = [np.ma.masked_array([1.0, 0, 0], mask=[0, 1, 0]), np.ma.masked_array([0, 1.0, 0]), np.ma.masked_array([0, 0, 1.0])]
    with pytest.raises(TypeError, match=r"^R must not be a masked array"):
        rot.log_map(rows)


def test_python_ints_beyond_int64():
    # left_jacobian takes rotation vectors up to 1e150 (exp_map only below 1e16: its own domain, tested
    # in tests/test_reliability3.py); the conversion of ints beyond int64 is the runner's, shared by both
    np.testing.assert_array_equal(rot.left_jacobian([10**20, 0, 0]), rot.left_jacobian([1e20, 0.0, 0.0]))
    assert rot.left_jacobian([[10**20, 0, 0], [0, 0, 0]]).shape == (2, 3, 3)
    with pytest.raises(ValueError, match=r"^w has an entry of magnitude above 1e\+150$"):
        rot.left_jacobian([10**200, 0, 0])
    with pytest.raises(ValueError, match=r"^w has an entry of magnitude above 1e\+16 "):
        rot.exp_map([10**20, 0, 0])
    with pytest.raises(ValueError, match=r"^w has an entry too large for a float$"):
        rot.exp_map([10**400, 0, 0])
    with pytest.raises(TypeError, match=r"^w must hold real numbers, got dtype object"):
        rot.exp_map([10**20, "0", 0])


# ---------------------------------------------------------------- every public function, bad input
def _public_functions():
    """The functions defined in rotations/__init__.py (the Rotation object's module tests its own)."""
    return [f for f in (getattr(rot, n) for n in rot.__all__) if callable(f) and getattr(f, "__module__", "") == "rotations"]


def _valid_args(fn):
    """Valid positional arguments of fn, by its parameter names."""
    vec, quat = [0.1, 0.2, 0.3], [1.0, 0, 0, 0]
    valid = {"w": vec, "angles": vec, "axis": vec, "angle": 0.5, "R": np.eye(3), "R1": np.eye(3), "R2": np.eye(3), "S": np.zeros((3, 3)), "p": quat, "q": quat,
             "xi": [0.1, 0.2, 0.3, 1.0, 2.0, 3.0], "T": np.eye(4), "X": np.zeros((4, 4))}
    import inspect

    params = [p for p in inspect.signature(fn).parameters.values() if p.default is inspect.Parameter.empty]
    if fn.__name__ == "mrp_to_quat":  # its p is modified Rodrigues parameters, not a quaternion
        valid["p"] = vec
    return [p.name for p in params], [valid[p.name] for p in params]


BAD_VALUES = [
    ("abc", TypeError),
    (None, TypeError),
    ([1 + 2j, 0, 0], TypeError),
    ({"x": 1}, TypeError),
    ([[1.0, 2.0], [3.0]], ValueError),  # ragged
    (np.ones((2, 5)), ValueError),
    (np.ma.masked_array([1.0, 0, 0]), TypeError),
]


@pytest.mark.parametrize("fn", _public_functions(), ids=lambda f: f.__name__)
@pytest.mark.parametrize("bad,exc", BAD_VALUES, ids=[f"bad{i}" for i in range(len(BAD_VALUES))])
def test_every_public_function_names_the_bad_argument(fn, bad, exc):
    names, args = _valid_args(fn)
    fn(*args)  # the valid call works
    for k, name in enumerate(names):
        if name == "angle" and isinstance(bad, np.ndarray) and not np.ma.isMaskedArray(bad):
            continue  # any real array is a batch of angles
        trial = list(args)
        trial[k] = bad
        with pytest.raises(exc, match=rf"^{name} "):
            fn(*trial)


def test_runner_argument_names_are_the_public_parameter_names():
    """The names in the kernel specs are the public functions' parameter names (and errors say them)."""
    import inspect

    from rotations import generated
    from rotations._api import RUNNERS

    kernels = {name for module in generated.MODULES for name in module.SIGNATURES}
    checked = 0
    for fn in _public_functions():
        if fn.__name__ not in kernels:  # vee, is_rotation, compositions of several kernels
            continue
        checked += 1
        runner = RUNNERS[fn.__name__]
        params = list(inspect.signature(fn).parameters)
        names = [a.name for a in runner.args]
        assert params[: len(names)] == names, fn.__name__  # options such as seq= may follow
        assert ("atol" in params) == runner.uses_atol, fn.__name__
    assert checked >= 15


def test_docstring_examples():
    import doctest

    result = doctest.testmod(rot, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 18 and result.failed == 0


# ---------------------------------------------------------------- angle_between (the geodesic distance)
def _naive_distance(R1, R2):
    return np.arccos(np.clip((np.trace(np.swapaxes(R1, -1, -2) @ R2, axis1=-2, axis2=-1) - 1) / 2, -1, 1))


def test_angle_between_matches_the_50_digit_reference(rng):
    """Against the accuracy module's mpmath reference (polar factors of the float64 inputs, 50 digits),
    at tiny angles and near pi where arccos((tr - 1)/2) loses half the digits, and at random ones."""
    import mpmath

    from rotations.accuracy import EPS as eps
    from rotations.accuracy import mp_distance

    base = rot.exp_map(rng.normal(size=(12, 3)))
    axes = rng.normal(size=(12, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.array([1e-300, 1e-12, 1e-8, 1e-4, 0.1, 0.5, 1.0, 2.0, 3.0, np.pi - 1e-6, np.pi - 1e-10, np.pi])
    R1, R2 = base, base @ rot.exp_map(angles[:, None] * axes)
    got = rot.angle_between(R1, R2)
    naive_err = 0.0
    for i in range(len(angles)):
        ref = mp_distance(mpmath.matrix(R1[i].tolist()), mpmath.matrix(R2[i].tolist()))
        assert abs(float(mpmath.mpf(float(got[i])) - ref)) <= 4 * eps, (angles[i], got[i], ref)
        naive_err = max(naive_err, abs(float(mpmath.mpf(float(_naive_distance(R1[i], R2[i]))) - ref)))
    assert naive_err > 1e3 * eps  # the naive formula does lose the digits on these inputs


def test_angle_between_matches_scipy(rng):
    from scipy.spatial.transform import Rotation

    R1, R2 = rot.exp_map(rng.normal(size=(50, 3))), rot.exp_map(rng.normal(size=(50, 3)))
    want = (Rotation.from_matrix(R1).inv() * Rotation.from_matrix(R2)).magnitude()
    np.testing.assert_allclose(rot.angle_between(R1, R2), want, rtol=0, atol=1e-14)


def test_angle_between_exact_values_and_symmetry(rng):
    eye = np.eye(3)
    assert rot.angle_between(eye, eye) == 0.0
    assert rot.angle_between(eye, rot.rot_x(np.pi)) == np.pi  # 2 fl(pi/2) = fl(pi)
    assert type(rot.angle_between(eye, eye)) is np.float64
    # an ulp off the identity on the diagonal (a normal, not tangent, direction) is no rotation at all
    near = eye.copy()
    near[0, 0] = 1 - 2**-53
    assert rot.angle_between(eye, near) == 0.0
    R1, R2 = rot.exp_map(rng.normal(size=(20, 3))), rot.exp_map(rng.normal(size=(20, 3)))
    np.testing.assert_allclose(rot.angle_between(R1, R2), rot.angle_between(R2, R1), rtol=0, atol=4 * EPS)


def test_quat_angle_between_matches_the_50_digit_reference(rng):
    """Against the accuracy module's mpmath reference (the exact angle of the float64 pairs), at
    every angle from 0 to pi and at scales where the squares of the products would over- or
    underflow; ``2 arccos(|p . q|)`` loses half the digits at the small angles."""
    import mpmath

    from rotations.accuracy import EPS as eps
    from rotations.accuracy.references import mp_quat_angle

    p = rot.rotvec_to_quat(rng.normal(size=(14, 3)))
    axes = rng.normal(size=(14, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.array([0.0, 1e-300, 1e-160, 1e-12, 1e-8, 1e-4, 0.1, 1.0, 2.0, 3.0, np.pi - 1e-6, np.pi - 1e-10, np.pi, 2.5])
    q = rot.quat_multiply(p, rot.rotvec_to_quat(angles[:, None] * axes))
    scales = np.array([1.0] * 10 + [1e150, 1e-150, 2.0**-1070, 1e300])  # rescaled exactly (a power of two) where out of range
    with np.errstate(under="ignore"):  # 2**-1070: subnormal inputs, exact as they are
        p_s, q_s = p * scales[:, None], q * scales[::-1, None]
    for a, b in ((p, q), (p_s, q_s), (q, -p)):
        got = rot.quat_angle_between(a, b)
        for i in range(len(angles)):
            ref = mp_quat_angle([mpmath.mpf(float(v)) for v in a[i]], [mpmath.mpf(float(v)) for v in b[i]])
            assert abs(float(mpmath.mpf(float(got[i])) - ref)) <= 4 * eps, (angles[i], got[i], ref)
    naive = 2 * np.arccos(np.clip(np.abs(np.sum(p * q, axis=1)), 0, 1))
    assert abs(naive[4] - 1e-8) > 1e3 * eps  # the naive formula does lose the digits here


def test_quat_angle_between_matches_scipy_and_angle_between(rng):
    from scipy.spatial.transform import Rotation

    p, q = rng.normal(size=(50, 4)), rng.normal(size=(50, 4))
    want = (Rotation.from_quat(p, scalar_first=True).inv() * Rotation.from_quat(q, scalar_first=True)).magnitude()
    np.testing.assert_allclose(rot.quat_angle_between(p, q), want, rtol=0, atol=1e-14)
    np.testing.assert_allclose(rot.quat_angle_between(p, q), rot.angle_between(rot.quat_to_matrix(p), rot.quat_to_matrix(q)), rtol=0, atol=1e-14)


def test_quat_angle_between_exact_values_sign_and_broadcasting(rng):
    one = np.array([1.0, 0, 0, 0])
    assert rot.quat_angle_between(one, one) == 0.0
    assert rot.quat_angle_between(one, -one) == 0.0  # q and -q are one rotation
    assert rot.quat_angle_between(one, [0, 1.0, 0, 0]) == np.pi  # 2 fl(pi/2) = fl(pi)
    assert rot.quat_angle_between(3.0 * one, [0, 0, 0, 1e-200]) == np.pi
    assert type(rot.quat_angle_between(one, one)) is np.float64
    p, q = rng.normal(size=(20, 4)), rng.normal(size=(20, 4))
    np.testing.assert_allclose(rot.quat_angle_between(p, q), rot.quat_angle_between(q, p), rtol=0, atol=4 * EPS)
    np.testing.assert_array_equal(rot.quat_angle_between(p, -q), rot.quat_angle_between(p, q))
    assert rot.quat_angle_between(rng.normal(size=(4, 1, 4)), rng.normal(size=(3, 4))).shape == (4, 3)


def test_angle_between_paths_are_bit_identical(rng):
    w = np.concatenate([rng.normal(size=(40, 3)), 1e-9 * rng.normal(size=(10, 3)), (np.pi - 1e-9) * np.eye(3)])
    R1 = rot.exp_map(rng.normal(size=(len(w), 3)))
    R2 = R1 @ rot.exp_map(w)
    batch = rot.angle_between(R1, R2)
    single = np.array([rot.angle_between(a, b) for a, b in zip(R1, R2)])
    lists = np.array([rot.angle_between(a.tolist(), b.tolist()) for a, b in zip(R1, R2)])
    np.testing.assert_array_equal(batch, single)
    np.testing.assert_array_equal(batch, lists)


def test_angle_between_broadcasts(rng):
    R1 = rot.exp_map(rng.normal(size=(4, 1, 3)))
    R2 = rot.exp_map(rng.normal(size=(5, 3)))
    out = rot.angle_between(R1, R2)
    assert out.shape == (4, 5)
    assert out[2, 3] == rot.angle_between(R1[2, 0], R2[3])
    assert rot.angle_between(np.eye(3), R2).shape == (5,)
    assert rot.angle_between(np.zeros((0, 3, 3)), np.eye(3)).shape == (0,)
    with pytest.raises(ValueError, match=r"^cannot broadcast R1 batch shape \(2,\) with R2 batch shape \(3,\)$"):
        rot.angle_between(np.stack([np.eye(3)] * 2), np.stack([np.eye(3)] * 3))


@pytest.mark.parametrize("which", ["R1", "R2"])
@pytest.mark.parametrize("batched", [False, True])
def test_angle_between_bad_input_names_the_argument(which, batched):
    good = np.stack([np.eye(3)] * 2) if batched else np.eye(3)
    at = r" \(at index \(1,\)\)" if batched else ""
    cases = [
        (np.diag([1.0, 1.0, -1.0]), ValueError, rf"^{which} is not a rotation: det = -1 \(a reflection or singular matrix\){at}$"),
        (2 * np.eye(3), ValueError, rf"^{which} is not a rotation: \|R R\^T - I\|_F = 5.2 exceeds atol = 1e-06{at}$"),
        (np.full((3, 3), np.nan), ValueError, rf"^{which} contains NaN or inf{at}$"),
    ]
    for bad, exc, msg in cases:
        x = np.stack([np.eye(3), bad]) if batched else bad
        args = (x, good) if which == "R1" else (good, x)
        with pytest.raises(exc, match=msg):
            rot.angle_between(*args)
    args = (np.ones(9), good) if which == "R1" else (good, np.ones(9))
    with pytest.raises(ValueError, match=rf"^{which} must have shape \(\.\.\., 3, 3\), got \(9,\)$"):
        rot.angle_between(*args)
    near = rot.rot_x(0.3) + 1e-5
    args = (near, good) if which == "R1" else (good, near)
    with pytest.raises(ValueError, match="exceeds atol = 1e-06"):
        rot.angle_between(*args)
    assert rot.angle_between(*args, atol=1e-3) == pytest.approx(0.3, abs=1e-4)
