"""Every public function within 4 eps of a 50-digit mpmath reference over the stress set.

The stress set and the references live in :mod:`rotations.accuracy` (also the chapter "Verified
numerics" and ``python -m rotations.accuracy``); these tests hold the package to them.
"""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

import rotations as rot
from rotations import accuracy

EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def measurements():
    return accuracy.measure()


def test_reference_is_far_more_accurate_than_float64():
    assert accuracy.self_check() < 1e-40


def test_every_function_and_path_is_measured(measurements):
    measured = {(m.function, m.path) for m in measurements}
    public = [n for n in rot.__all__ if n not in ("ATOL", "is_rotation", "vee")]
    for name in public:
        for path in ("batch", "single"):
            assert (name, path) in measured, (name, path)


def test_within_four_eps_everywhere(measurements):
    bad = accuracy.failures(measurements, limit=4.0)
    report = "\n".join(f"{m.function} [{m.quantity}, {m.path}] {e:.2f} eps at {m.cases[i].label}" for m, i, e in bad)
    assert not bad, report


def test_stress_set_contains_the_singular_points(measurements):
    labels = {c.label for m in measurements for c in m.cases}
    for needle in ("theta=0,", "theta=1e-300", "theta=1e-16", "theta=pi-1e-12", "theta=pi,", "theta=1e-3-1e-12", "theta=1e-3+1e-12"):
        assert any(needle in lab for lab in labels), needle
    euler = next(m for m in measurements if m.function == "matrix_to_euler" and m.quantity == "recomposition")
    betas = {float(c.args[0][2, 0]) for c in euler.cases}
    assert -1.0 in betas and 1.0 in betas  # R31 = -sin(beta) = -+1: beta = +-pi/2 exactly


@pytest.mark.parametrize("beta", [math.pi / 2, -math.pi / 2, math.pi / 2 - 1e-9, -math.pi / 2 + 1e-7, math.pi / 2 - 1e-5])
def test_gimbal_lock_recomposition(beta, rng):
    angles = np.column_stack([rng.uniform(-np.pi, np.pi, 50), np.full(50, beta), rng.uniform(-np.pi, np.pi, 50)])
    R = rot.euler_to_matrix(angles)
    back = rot.euler_to_matrix(rot.matrix_to_euler(R))
    assert np.abs(back - R).max() <= 4 * EPS
    for i in range(0, 50, 10):  # and on the single-input path
        assert np.abs(rot.euler_to_matrix(rot.matrix_to_euler(R[i])) - R[i]).max() <= 4 * EPS


def test_the_measure_can_fail():
    """The slides' naive (1 - cos t)/t^2 is far off at t = 1e-8: the error measure sees it."""
    t = 1e-8
    naive_B = (1 - math.cos(t)) / t**2
    with mpmath.workdps(50):
        exact = (1 - mpmath.cos(mpmath.mpf(t))) / mpmath.mpf(t) ** 2
    assert accuracy.err_eps(np.array([naive_B]), [exact]) > 1e6
