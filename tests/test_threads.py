"""Large batches split across threads: bit-identical to one thread, for every public batch function.

A batch of more than ``CHUNK_ROWS`` rows is screened and computed a chunk at a time, and the
chunks are split into one part per thread (``rotations._api``).  Every public function is run at
sizes around those boundaries (odd sizes, one chunk +- 1, the split threshold +- 1) with one
thread, several threads, and unchunked, and the results must agree bit for bit; a bad row
anywhere is reported exactly as by the unchunked path.
"""
import numpy as np
import pytest

import rotations as rot
import rotations._api as api
import rotations._threads as threads


def _quats(rng, n):
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return q


def _matrices(rng, n):
    return rot.quat_to_matrix(_quats(rng, n))


def _rotvecs(rng, n):
    return rng.normal(size=(n, 3))


#: public function -> (inputs for n rows, keyword options).  Every function of rotations.__all__
#: that takes a batch (checked below).
CASES = {
    "hat": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "vee": (lambda rng, n: (rot.hat(_rotvecs(rng, n)),), {}),
    "exp_map": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "log_map": (lambda rng, n: (_matrices(rng, n),), {}),
    "rot_x": (lambda rng, n: (rng.normal(size=n),), {}),
    "rot_y": (lambda rng, n: (rng.normal(size=n),), {}),
    "rot_z": (lambda rng, n: (rng.normal(size=n),), {}),
    "euler_to_matrix": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "euler_to_matrix[ZYZ]": (lambda rng, n: (_rotvecs(rng, n), "ZYZ"), {}),
    "matrix_to_euler": (lambda rng, n: (_matrices(rng, n),), {}),
    "matrix_to_euler[zxz]": (lambda rng, n: (_matrices(rng, n), "zxz"), {}),
    "euler_to_quat": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "euler_to_quat[YXZ]": (lambda rng, n: (_rotvecs(rng, n), "YXZ"), {}),
    "quat_to_euler": (lambda rng, n: (_quats(rng, n),), {}),
    "quat_to_euler[xyx]": (lambda rng, n: (_quats(rng, n), "xyx"), {}),
    "axis_angle_to_matrix": (lambda rng, n: (_rotvecs(rng, n), rng.normal(size=n)), {}),
    "matrix_to_axis_angle": (lambda rng, n: (_matrices(rng, n),), {}),
    "quat_to_matrix": (lambda rng, n: (rng.normal(size=(n, 4)),), {}),
    "matrix_to_quat": (lambda rng, n: (_matrices(rng, n),), {}),
    "angle_between": (lambda rng, n: (_matrices(rng, n), _matrices(rng, n)), {}),
    "quat_multiply": (lambda rng, n: (rng.normal(size=(n, 4)), rng.normal(size=(n, 4))), {}),
    "quat_angle_between": (lambda rng, n: (rng.normal(size=(n, 4)), rng.normal(size=(n, 4))), {}),
    "rotvec_to_quat": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "quat_to_rotvec": (lambda rng, n: (rng.normal(size=(n, 4)),), {}),
    "quat_to_mrp": (lambda rng, n: (rng.normal(size=(n, 4)),), {}),
    "mrp_to_quat": (lambda rng, n: (rng.normal(size=(n, 3)),), {}),
    "left_jacobian": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "right_jacobian": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "left_jacobian_inv": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "right_jacobian_inv": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "euler_rates_matrix": (lambda rng, n: (_rotvecs(rng, n),), {}),
    "is_rotation": (lambda rng, n: (_matrices(rng, n),), {}),
    "nearest_rotation": (lambda rng, n: (rng.normal(size=(n, 3, 3)),), {}),
    "se3_hat": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
    "se3_vee": (lambda rng, n: (rot.se3_hat(rng.normal(size=(n, 6))),), {}),
    "se3_exp": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
    "se3_log": (lambda rng, n: (rot.se3_exp(rng.normal(size=(n, 6))),), {}),
    "se3_adjoint": (lambda rng, n: (rot.se3_exp(rng.normal(size=(n, 6))),), {}),
    "se3_left_jacobian": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
    "se3_right_jacobian": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
    "se3_left_jacobian_inv": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
    "se3_right_jacobian_inv": (lambda rng, n: (rng.normal(size=(n, 6)),), {}),
}
#: Not batch functions: a constant and the object API's classes (built on the functions above).
NOT_BATCH = {"ATOL", "Rotation", "Slerp", "RigidTransform"}


def _sizes():
    c, t = api.CHUNK_ROWS, api.THREAD_MIN_ROWS
    return sorted({1, 7, 511, 513, c - 1, c, c + 1, 2 * t - 1, 2 * t, 2 * t + 1, 3 * c + 5})


def _call(name, args):
    return getattr(rot, name.split("[")[0])(*args)


def _as_tuple(result):
    return tuple(np.asarray(r) for r in result) if isinstance(result, tuple) else (np.asarray(result),)


def _assert_same_bits(a, b, what):
    for x, y in zip(_as_tuple(a), _as_tuple(b), strict=True):
        assert x.shape == y.shape and x.dtype == y.dtype, what
        assert x.tobytes() == y.tobytes(), what


@pytest.fixture
def restore_threads():
    before = rot.get_num_threads()
    yield
    rot.set_num_threads(before)


def test_every_batch_function_is_covered():
    assert {name.split("[")[0] for name in CASES} == set(rot.__all__) - NOT_BATCH


@pytest.mark.parametrize("name", CASES)
def test_bit_identical_across_thread_counts(name, restore_threads, monkeypatch):
    make, _ = CASES[name]
    for n in _sizes():
        args = make(np.random.default_rng(n), n)
        rot.set_num_threads(1)
        one = _call(name, args)
        for k in (2, 3):
            rot.set_num_threads(k)
            _assert_same_bits(one, _call(name, args), f"{name}, n = {n}, {k} threads vs 1")
        with monkeypatch.context() as m:  # unchunked: the path every batch took before chunking
            m.setattr(api, "CHUNK_ROWS", 10**12)
            _assert_same_bits(one, _call(name, args), f"{name}, n = {n}, unchunked vs chunked")


@pytest.mark.parametrize("name", ["exp_map", "log_map", "quat_multiply", "matrix_to_euler[zxz]", "quat_to_euler"])
def test_many_small_parts(name, restore_threads, monkeypatch):
    """More parts than cores, each of a few blocks: still the bits of one thread."""
    make, _ = CASES[name]
    monkeypatch.setattr(api, "CHUNK_ROWS", 512)
    monkeypatch.setattr(api, "THREAD_MIN_ROWS", 512)
    args = make(np.random.default_rng(3), 5 * 512 + 77)
    rot.set_num_threads(1)
    one = _call(name, args)
    for k in (2, 4, 7):
        rot.set_num_threads(k)
        _assert_same_bits(one, _call(name, args), f"{name}, {k} threads")


def test_part_bounds():
    c, t = api.CHUNK_ROWS, api.THREAD_MIN_ROWS
    before = rot.set_num_threads(2)
    try:
        assert api.part_bounds(2 * t - 1) == [0, 2 * t - 1]  # below the threshold: one part
        bounds = api.part_bounds(10**6)
        assert bounds[0] == 0 and bounds[-1] == 10**6 and len(bounds) == 3
        assert all(b % c == 0 for b in bounds[:-1])  # chunk boundaries: no kernel block moves
        rot.set_num_threads(1)
        assert api.part_bounds(10**6) == [0, 10**6]
    finally:
        rot.set_num_threads(before)


@pytest.mark.parametrize("threads_", [1, 2])
@pytest.mark.parametrize(
    "name, spoil, message",
    [
        ("exp_map", lambda a: a[0].__setitem__((-1, 1), np.nan), "w contains NaN or inf"),
        ("log_map", lambda a: a[0].__setitem__((-1, 0, 0), 2.0), "R is not a rotation"),
        ("matrix_to_quat", lambda a: a[0].__setitem__((-1, 2, 2), np.inf), "R contains NaN or inf"),
        ("quat_multiply", lambda a: a[1].__setitem__(-1, 0.0), "q must be non-zero"),
        ("left_jacobian_inv", lambda a: a[0].__setitem__(-1, [7.0, 0.0, 0.0]), "w must have norm below"),
    ],
)
def test_bad_row_reported_as_unchunked(name, spoil, message, threads_, restore_threads, monkeypatch):
    """A bad row in the last part, and one more in an earlier chunk: the first is named, as without chunks."""
    make, _ = CASES[name]
    n = 2 * api.THREAD_MIN_ROWS + 3 * api.CHUNK_ROWS + 11
    args = make(np.random.default_rng(1), n)
    spoil(args)
    rot.set_num_threads(threads_)
    with pytest.raises(ValueError, match=message) as chunked:
        _call(name, args)
    assert f"(at index ({n - 1},))" in str(chunked.value)
    early = [np.array(a, copy=True) for a in args]
    for a, b in zip(early, args):
        a[api.CHUNK_ROWS + 5] = b[-1]
    with pytest.raises(ValueError) as chunked:
        _call(name, early)
    with monkeypatch.context() as m:
        m.setattr(api, "CHUNK_ROWS", 10**12)
        with pytest.raises(ValueError) as whole:
            _call(name, early)
    assert str(chunked.value) == str(whole.value) and f"(at index ({api.CHUNK_ROWS + 5},))" in str(whole.value)


def test_set_num_threads_checks_and_returns_previous(restore_threads):
    rot.set_num_threads(3)
    assert rot.set_num_threads(np.int64(2)) == 3 and rot.get_num_threads() == 2
    with pytest.raises(ValueError, match="n must be at least 1"):
        rot.set_num_threads(0)
    with pytest.raises(TypeError, match="n must be an integer"):
        rot.set_num_threads(2.0)
    with pytest.raises(TypeError, match="n must be an integer"):
        rot.set_num_threads(True)
    assert rot.get_num_threads() == 2


def test_environment_variable(monkeypatch):
    monkeypatch.setenv(threads.ENV, "3")
    assert threads._from_env() == 3
    monkeypatch.delenv(threads.ENV)
    assert threads._from_env() == threads._cpus()
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv(threads.ENV, bad)
        with pytest.warns(RuntimeWarning, match=threads.ENV):
            assert threads._from_env() == threads._cpus()
