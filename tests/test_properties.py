"""Hypothesis property tests: group structure and round trips, singular regions included."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotations as rot

EPS = np.finfo(float).eps
settings.register_profile("ci", max_examples=150, deadline=None, derandomize=True)
settings.load_profile("ci")

@pytest.fixture(autouse=True)
def _raise_on_floating_point_events():
    """Overrides conftest's: the reference arithmetic here (numpy.testing included) underflows
    harmlessly on inputs like 1e-300 (as the kernels' printed source does, which conftest runs with
    underflow ignored too); every other floating-point event still raises."""
    with np.errstate(all="raise", under="ignore"):
        yield


def _unit(v):
    n = math.hypot(*v)
    return np.array([c / n for c in v])


def _scale(v, t):
    return np.array([float(c) * t for c in v])


unit = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).filter(lambda v: math.hypot(*v) > 1e-3).map(_unit)
# angles concentrated at the singular points 0 and pi as well as spread over [0, pi]
special = st.sampled_from([0.0, 1e-300, 1e-16, 1e-8, 1e-4, 1.0, 3.0, np.pi - 1e-6, np.pi - 1e-12, np.pi])
angle = st.one_of(special, st.floats(0, np.pi), st.floats(0, 1e-6), st.floats(np.pi - 1e-6, np.pi))
rotvec = st.builds(_scale, unit, angle)
quat = st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda q: math.hypot(*q) > 1e-3).map(np.asarray)
half_pi = np.pi / 2
beta = st.one_of(st.sampled_from([half_pi, -half_pi, half_pi - 1e-8, -half_pi + 1e-12, 0.0]), st.floats(-half_pi, half_pi))
euler = st.tuples(st.floats(-np.pi, np.pi), beta, st.floats(-np.pi, np.pi)).map(np.asarray)


def assert_rotation(R, tol=8 * EPS):
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=tol)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=tol)


@given(rotvec)
def test_exp_is_a_rotation_and_log_inverts_it(w):
    R = rot.exp_map(w)
    assert_rotation(R)
    w2 = rot.log_map(R)
    assert math.hypot(*w2) <= np.pi
    np.testing.assert_allclose(rot.exp_map(w2), R, atol=8 * EPS)
    if math.hypot(*w) < np.pi - 1e-6:  # below pi the logarithm is unique
        np.testing.assert_allclose(w2, w, atol=8 * EPS)


@given(euler)
def test_euler_round_trip_recomposes_even_at_gimbal_lock(angles):
    R = rot.euler_to_matrix(angles)
    assert_rotation(R)
    a2 = rot.matrix_to_euler(R)
    assert -half_pi <= a2[1] <= half_pi
    np.testing.assert_allclose(rot.euler_to_matrix(a2), R, atol=8 * EPS)


@given(quat)
def test_quaternion_round_trip(q):
    R = rot.quat_to_matrix(q)
    assert_rotation(R)
    q2 = rot.matrix_to_quat(R)
    assert q2[0] >= 0 and abs(math.hypot(*q2) - 1) < 4 * EPS
    qn = q / math.hypot(*q)
    qn = qn if qn[0] > 0 else -qn
    if abs(qn[0]) > 1e-6:
        np.testing.assert_allclose(q2, qn, atol=8 * EPS)
    np.testing.assert_allclose(rot.quat_to_matrix(q2), R, atol=8 * EPS)


@given(quat, quat)
def test_quat_multiply_matches_matrix_product(p, q):
    lhs = rot.quat_to_matrix(rot.quat_multiply(p, q))
    np.testing.assert_allclose(lhs, rot.quat_to_matrix(p) @ rot.quat_to_matrix(q), atol=16 * EPS)


@given(rotvec)
def test_rotvec_quat_matrix_commute(w):
    np.testing.assert_allclose(rot.quat_to_matrix(rot.rotvec_to_quat(w)), rot.exp_map(w), atol=8 * EPS)
    np.testing.assert_allclose(rot.exp_map(rot.quat_to_rotvec(rot.rotvec_to_quat(w))), rot.exp_map(w), atol=8 * EPS)


@given(unit, angle)
def test_axis_angle_round_trip(v, t):
    R = rot.axis_angle_to_matrix(v, t)
    assert_rotation(R)
    np.testing.assert_allclose(R, rot.exp_map(_scale(v, t)), atol=8 * EPS)
    axis, t2 = rot.matrix_to_axis_angle(R)
    assert 0 <= t2 <= np.pi and abs(math.hypot(*axis) - 1) < 4 * EPS
    np.testing.assert_allclose(rot.axis_angle_to_matrix(axis, t2), R, atol=8 * EPS)


@given(st.lists(rotvec, min_size=1, max_size=20))
def test_batch_equals_loop(ws):
    W = np.stack(ws)
    R = rot.exp_map(W)
    np.testing.assert_allclose(R, np.stack([rot.exp_map(w) for w in ws]), atol=4 * EPS)
    np.testing.assert_allclose(rot.log_map(R), np.stack([rot.log_map(r) for r in R]), atol=8 * EPS)
    np.testing.assert_allclose(rot.matrix_to_quat(R), np.stack([rot.matrix_to_quat(r) for r in R]), atol=4 * EPS)
    np.testing.assert_allclose(rot.matrix_to_euler(R), np.stack([rot.matrix_to_euler(r) for r in R]), atol=8 * EPS)


@given(rotvec, rotvec)
def test_exp_of_sum_for_parallel_vectors(w, _):
    # commuting exponents: exp(a w) exp(b w) = exp((a + b) w)
    np.testing.assert_allclose(rot.exp_map(0.25 * w) @ rot.exp_map(0.75 * w), rot.exp_map(w), atol=8 * EPS)
    np.testing.assert_allclose(rot.exp_map(w).T, rot.exp_map(-w), atol=4 * EPS)
