"""Calculus on SO(3): the Jacobian and Euler-rate kernels against 50-digit mpmath, against mpmath's
numerical derivatives of exp and log, their identities at the singular points, the derivation's
symbolic proofs, and bad input."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotations as rot
from rotations import accuracy as acc
from rotations.accuracy import calculus as calc
from rotations.derivations import jacobians as jd

EPS = np.finfo(float).eps
TWO_PI = 2 * math.pi
JACOBIANS = ("left_jacobian", "right_jacobian")
INVERSES = ("left_jacobian_inv", "right_jacobian_inv")


@pytest.fixture(autouse=True)
def _raise_on_floating_point_events():
    """Overrides conftest's like test_properties: NumPy reference arithmetic on 1e-300 inputs
    underflows harmlessly; every other floating-point event raises."""
    with np.errstate(all="raise", under="ignore"):
        yield


# --- accuracy against mpmath -------------------------------------------------------------------


@pytest.fixture(scope="module")
def measurements():
    return calc.measure()


def test_reference_is_far_more_accurate_than_float64():
    assert calc.self_check() < 1e-40


def test_every_kernel_and_path_is_measured(measurements):
    measured = {(m.function, m.path) for m in measurements}
    assert measured == {(f, p) for f in calc.FUNCTIONS for p in ("batch", "single")}


def test_within_four_eps_everywhere(measurements):
    bad = acc.failures(measurements, limit=4.0)
    report = "\n".join(f"{m.function} [{m.quantity}, {m.path}] {e:.2f} eps at {m.cases[i].label}" for m, i, e in bad)
    assert not bad, report


def test_stress_set_contains_the_thresholds_and_singular_points(measurements):
    labels = {c.label.split(",")[0] for m in measurements for c in m.cases}
    # 0, exp's Taylor threshold t**2 = 1e-8, the Jacobians' t**2 = 1, pi, toward 2 pi
    for needle in ("theta=0", "theta=1e-300", "theta=1e-4", "theta=1-1e-12", "theta=1+1e-12", "theta=pi", "theta=2pi-1e-9"):
        assert needle in labels, needle
    inv = next(m for m in measurements if m.function == "left_jacobian_inv")
    assert max(c.theta for c in inv.cases) < TWO_PI  # outside the domain is refused, not measured


# --- against mpmath's numerical derivatives of exp and log -------------------------------------


def _mp_exp(w):
    return acc.mp_exp([mp.mpf(x) for x in w])


def _mp_vee(M):
    return [M[2, 1], M[0, 2], M[1, 0]]


def _column(f, i):
    """``d/dh f(h e_i)`` at 0, every entry of the 3-vector ``f``, by mpmath.diff."""
    return [mp.diff(lambda h, j=j: f([h if k == i else mp.mpf(0) for k in range(3)])[j], 0) for j in range(3)]


POINTS = [np.array(v) for v in ([1e-6, -2e-6, 3e-6], [0.3, -0.2, 0.1], [0.6, 0.7, -0.2], [1.1, -2.0, 1.3], [0.0, 0.0, math.pi - 1e-3])]


@pytest.mark.parametrize("w", POINTS, ids=lambda w: f"|w|={math.sqrt(math.fsum(x * x for x in w)):.3g}")
def test_jacobians_are_the_derivatives_of_exp(w):
    """Column i of J_l is ``vee(d exp(w + h e_i)/dh exp(w)^T)``; of J_r, ``vee(exp(w)^T d exp(w + h e_i)/dh)``."""
    R = _mp_exp(w)
    wm = [mp.mpf(x) for x in w]
    for name, f in (
        ("left_jacobian", lambda d: _mp_vee(acc.mp_exp([a + b for a, b in zip(wm, d)]) * R.T)),
        ("right_jacobian", lambda d: _mp_vee(R.T * acc.mp_exp([a + b for a, b in zip(wm, d)]))),
    ):
        ref = mp.matrix(3, 3)
        for i in range(3):
            for j, v in enumerate(_column(f, i)):
                ref[j, i] = v
        assert acc.err_eps(getattr(rot, name)(w), ref) <= 4, name


@pytest.mark.parametrize("w", POINTS, ids=lambda w: f"|w|={math.sqrt(math.fsum(x * x for x in w)):.3g}")
def test_inverse_jacobians_are_the_derivatives_of_log(w):
    """``log(exp(d) exp(w)) = w + J_l^-1(w) d + O(d^2)`` and ``log(exp(w) exp(d)) = w + J_r^-1(w) d + O(d^2)``."""
    R = _mp_exp(w)
    for name, f in (
        ("left_jacobian_inv", lambda d: acc.mp_log(acc.mp_exp(d) * R)),
        ("right_jacobian_inv", lambda d: acc.mp_log(R * acc.mp_exp(d))),
    ):
        ref = mp.matrix(3, 3)
        for i in range(3):
            for j, v in enumerate(_column(f, i)):
                ref[j, i] = v
        assert calc.scaled_err_eps(getattr(rot, name)(w), ref) <= 4, name


def test_euler_rates_matrix_is_the_derivative_of_euler_to_matrix():
    """``vee(R' R^T) = E (alpha', beta', gamma')``: column i by mpmath.diff of ``R(angles + h e_i)``."""
    rng = np.random.default_rng(3)
    for ang in [*rng.uniform(-3, 3, (4, 3)), np.array([0.4, math.pi / 2, -1.0])]:
        am = [mp.mpf(x) for x in ang]
        R = acc.mp_euler(am)
        ref = mp.matrix(3, 3)
        for i in range(3):
            dR = mp.matrix(3, 3)
            for r in range(3):
                for c in range(3):
                    dR[r, c] = mp.diff(lambda h, r=r, c=c: acc.mp_euler([a + (h if k == i else 0) for k, a in enumerate(am)])[r, c], 0)
            for j, v in enumerate(_mp_vee(dR * R.T)):
                ref[j, i] = v
        assert acc.err_eps(rot.euler_rates_matrix(ang), ref) <= 4


def test_euler_rates_matrix_is_singular_exactly_at_gimbal_lock():
    E = rot.euler_rates_matrix(np.array([[0.3, math.pi / 2, -1.2], [0.3, -math.pi / 2, 2.0], [0.3, 0.2, -1.2]]))
    dets = [float(mp.det(mp.matrix(e.tolist()))) for e in E]
    assert abs(dets[0]) <= EPS and abs(dets[1]) <= EPS  # cos(fl(pi/2)) = 6e-17
    assert dets[2] == pytest.approx(math.cos(0.2), abs=4 * EPS)


# --- identities at the singular points (hypothesis) --------------------------------------------

settings.register_profile("jacobians", max_examples=120, deadline=None, derandomize=True)


def _unit(v):
    n = math.sqrt(math.fsum(c * c for c in v))
    return np.array([c / n for c in v])


unit = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).filter(lambda v: math.hypot(*v) > 1e-3).map(_unit)
# 0, the two Taylor thresholds (t**2 = 1e-8 and 1) from both sides, pi, and toward 2 pi
special = st.sampled_from(
    [0.0, 1e-300, 1e-16, 1e-4 * (1 - 1e-12), 1e-4 * (1 + 1e-12), 1 - 1e-12, 1.0, 1 + 1e-12, math.pi - 1e-9, math.pi, 2 * math.pi - 1e-6, 2 * math.pi - 1e-12]
)
angle = st.one_of(special, st.floats(0, 2 * math.pi - 1e-3), st.floats(0.999, 1.001), st.floats(0, 1e-3))
rotvec = st.builds(lambda u, t: u * t, unit, angle).filter(lambda w: math.fsum(x * x for x in w) < TWO_PI**2)


def _scale(M) -> float:
    return max(1.0, float(np.abs(M).max()))


@settings(settings.get_profile("jacobians"))
@given(rotvec)
def test_jacobian_times_inverse_is_identity(w):
    for J, Ji in ((rot.left_jacobian(w), rot.left_jacobian_inv(w)), (rot.right_jacobian(w), rot.right_jacobian_inv(w))):
        tol = 24 * EPS * _scale(Ji)
        assert np.abs(J @ Ji - np.eye(3)).max() <= tol
        assert np.abs(Ji @ J - np.eye(3)).max() <= tol


@settings(settings.get_profile("jacobians"))
@given(rotvec)
def test_left_is_exp_times_right_and_the_symmetries(w):
    Jl, Jr = rot.left_jacobian(w), rot.right_jacobian(w)
    assert np.abs(rot.exp_map(w) @ Jr - Jl).max() <= 12 * EPS
    # J_r(w) = J_l(-w) = J_l(w)^T, and likewise for the inverses: same lines, same rounding
    np.testing.assert_array_equal(Jr, rot.left_jacobian(-w))
    np.testing.assert_array_equal(Jr, Jl.T)
    np.testing.assert_array_equal(rot.right_jacobian_inv(w), rot.left_jacobian_inv(-w))
    np.testing.assert_array_equal(rot.right_jacobian_inv(w), rot.left_jacobian_inv(w).T)


@settings(settings.get_profile("jacobians"))
@given(st.lists(rotvec, min_size=1, max_size=6))
def test_batch_and_single_paths_agree_bit_for_bit(ws):
    batch = np.array(ws)
    for name in (*JACOBIANS, *INVERSES):
        f = getattr(rot, name)
        out = f(batch)
        assert out.shape == (len(ws), 3, 3)
        for w, o in zip(ws, out):
            np.testing.assert_array_equal(o, f(w))
            np.testing.assert_array_equal(o, f([float(x) for x in w]))


@pytest.mark.parametrize("name", [*JACOBIANS, *INVERSES])
def test_small_angle_branch_meets_the_closed_form(name):
    """Across t**2 = 1 (the Taylor threshold) and t**2 = 1e-8 (exp's), consecutive floats give
    outputs within a few eps of each other: neither branch switch jumps."""
    f = getattr(rot, name)
    for t, threshold in ((1.0, 1.0), (1e-4, 1e-8)):
        lo, hi = np.nextafter(np.nextafter(t, 0), 0), np.nextafter(np.nextafter(t, 2), 2)
        assert lo * lo < threshold <= hi * hi  # one on each side of the branch
        below, above = f([lo, 0.0, 0.0]), f([hi, 0.0, 0.0])
        assert np.abs(below - above).max() <= 4 * EPS


def test_first_order_perturbation_has_slope_two():
    """``|log(exp(w + d) exp(-w)) - J_l(w) d| = O(|d|^2)``: the error falls 100x per 10x step."""
    w = np.array([0.7, -1.1, 0.4])
    d = np.array([0.3, 0.5, -0.2])
    Jl = rot.left_jacobian(w)
    errs = []
    for h in (1e-2, 1e-3, 1e-4):
        e = rot.log_map(rot.exp_map(w + h * d) @ rot.exp_map(w).T) - Jl @ (h * d)
        errs.append(math.sqrt(math.fsum(x * x for x in e)))
    assert 60 < errs[0] / errs[1] < 160 and 60 < errs[1] / errs[2] < 160


def test_constant_velocity_integration_is_exact_through_exp():
    """``R(t) = exp(t hat(w)) R0`` for constant spatial ``w``: n steps of ``exp(dt hat(w))`` land on
    ``exp(T hat(w)) R0`` to rounding, while explicit Euler ``R += dt hat(w) R`` drifts off SO(3)."""
    w, R0, T, n = np.array([0.3, -0.4, 1.2]), rot.euler_to_matrix([0.1, 0.2, 0.3]), 2.0, 200
    step = rot.exp_map(w * (T / n))
    R, E = R0.copy(), R0.copy()
    for _ in range(n):
        R = step @ R
        E = E + (T / n) * rot.hat(w) @ E
    exact = rot.exp_map(w * T) @ R0
    # the product of n exact steps: only rounding, which accumulates like n eps
    assert np.abs(R - exact).max() < 2 * n * EPS
    assert np.abs(R.T @ R - np.eye(3)).max() < 2 * n * EPS
    assert np.abs(E.T @ E - np.eye(3)).max() > 1e-3  # Euler's drift off the group: O(T dt |w|^2)


# --- the derivation's symbolic proofs ----------------------------------------------------------


def test_coefficients_are_identified_from_the_series():
    sp, th = jd.sp, jd.theta
    a, b = jd.jacobian_coefficients()
    assert jd.is_zero(a - (1 - sp.cos(th)) / th**2) and jd.is_zero(b - (th - sp.sin(th)) / th**3)
    assert jd.is_zero(a - jd.rodrigues_coefficients()[1])  # J_l's S-coefficient is exp's S**2-coefficient
    assert not jd.is_zero(b - a)  # is_zero can say no


def test_symbolic_identities():
    assert jd.inverses_hold()
    assert jd.left_is_exp_times_right()
    assert jd.spatial_kinematics_holds()
    assert jd.body_kinematics_holds()
    assert jd.quaternion_kinematics_holds()


def test_perturbation_formula_and_a_wrong_jacobian_fails_it():
    assert jd.perturbation_holds()
    assert not jd.perturbation_holds(jd.right_jacobian)


def test_inverse_poles_and_gimbal_lock():
    sp = jd.sp
    assert jd.inverse_poles() == sp.FiniteSet(2 * sp.pi, 4 * sp.pi, 6 * sp.pi)
    det, lock = jd.euler_rates_singularity()
    assert det == sp.cos(jd.beta) and lock == sp.FiniteSet(-sp.pi / 2, sp.pi / 2)


def test_taylor_branches_come_from_sympy_series():
    """The printed small-angle polynomials are the series of the closed forms, to the order even_taylor chose."""
    sp = jd.sp
    _, b = jd.jacobian_coefficients()
    for f in (b, jd.inverse_coefficient()):
        poly = sp.expand(jd.jacobian_taylor(f))
        n = sp.degree(poly, jd.t2)
        ref = sp.series(f, jd.theta, 0, 2 * n + 2).removeO().subs(jd.theta, sp.sqrt(jd.t2))
        assert sp.expand(poly - ref) == 0 and n >= 8


# --- bad input ---------------------------------------------------------------------------------


@pytest.mark.parametrize("name", [*JACOBIANS, *INVERSES])
def test_bad_rotation_vectors_are_refused_naming_w(name):
    f = getattr(rot, name)
    for bad, err in (([1.0, float("nan"), 0.0], ValueError), ([1.0, 2.0], ValueError), (np.zeros((4, 2)), ValueError), ("abc", TypeError)):
        with pytest.raises(err, match="w"):
            f(bad)
    with pytest.raises(ValueError, match=r"w contains NaN or inf \(at index \(1,\)\)"):
        f(np.array([[0.1, 0.2, 0.3], [np.inf, 0.0, 0.0]]))


@pytest.mark.parametrize("name", INVERSES)
def test_inverses_refuse_outside_their_domain(name):
    f = getattr(rot, name)
    for w in ([TWO_PI, 0.0, 0.0], [0.0, 4.0, 5.0], [10.0, 0.0, 0.0]):
        with pytest.raises(ValueError, match=r"w must have norm below 6\.28318"):
            f(w)
        with pytest.raises(ValueError, match=r"w must have norm below .*\(at index \(1,\)\)"):
            f(np.array([[0.1, 0.2, 0.3], w]))
    J = f([np.nextafter(TWO_PI, 0), 0.0, 0.0])  # the largest float below 2 pi: huge, finite
    assert np.isfinite(J).all() and np.abs(J).max() > 1e14


@pytest.mark.parametrize("name", JACOBIANS)
def test_forward_jacobians_accept_any_angle(name):
    f = getattr(rot, name)
    J = f(np.array([[20.0, -3.0, 1.0], [0.0, 0.0, TWO_PI]]))
    assert np.isfinite(J).all()
    with pytest.raises(ValueError, match="w has an entry of magnitude above"):
        f([1e200, 0.0, 0.0])


def test_euler_rates_matrix_refuses_bad_angles():
    with pytest.raises(ValueError, match="angles contains NaN"):
        rot.euler_rates_matrix([0.0, float("nan"), 0.0])
    with pytest.raises(ValueError, match="angles must have shape"):
        rot.euler_rates_matrix([0.0, 1.0])
    with pytest.raises(TypeError, match="angles"):
        rot.euler_rates_matrix(None)


def test_the_exact_zero_test_proves_identities_and_refuses_non_identities():
    """is_zero's fast path (series.trig_is_zero: reduction modulo S**2 + C**2 - 1 in the half angle) proves the chapter's
    identities, including ones with cot(theta/2), and says no to an expression that is not zero."""
    sp, th = jd.sp, jd.theta
    assert jd.trig_is_zero(sp.sin(th) - 2 * sp.sin(th / 2) * sp.cos(th / 2), (th,))
    assert jd.trig_is_zero(sp.cot(th / 2) * (1 - sp.cos(th)) - sp.sin(th), (th,))
    assert not jd.trig_is_zero(sp.cot(th / 2) * (1 - sp.cos(th)) - sp.cos(th), (th,))
    assert not jd.trig_is_zero(sp.sin(th) ** 2 - th, (th,))
