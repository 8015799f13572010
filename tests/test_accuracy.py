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


#: Public functions not in this module's fixed stress set (``accuracy.measure``): the Euler-sequence
#: conversions (tests/test_euler_conventions.py) and the SO(3) calculus (tests/test_jacobians.py,
#: ``rotations.accuracy.calculus.measure``) have their own; the object API is tested against scipy in
#: tests/test_rotation.py and tests/test_rigid.py (RigidTransform against 50-digit mpmath's expm there too).
#: The adversarial search below covers every one of them (test_search_covers_every_public_function) but
#: RigidTransform, which has no search family yet (its parts, exp_map and the SO(3) Jacobians, have theirs).
MEASURED_ELSEWHERE = (
    "euler_to_quat", "quat_to_euler",
    "left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv", "euler_rates_matrix",
    "Rotation", "Slerp", "nearest_rotation", "RigidTransform",
    # SE(3): the search families (accuracy.families_se3) and tests/test_se3.py's fixed singular set, both paths
    "se3_hat", "se3_vee", "se3_exp", "se3_log", "se3_adjoint", "se3_left_jacobian", "se3_right_jacobian",
    "se3_left_jacobian_inv", "se3_right_jacobian_inv",
)  # fmt: skip
#: The Rotation operations that run kernels of their own (rotations/derivations/ops.py), searched as
#: families of these names; the other methods call the public functions (from_euler -> euler_to_quat,
#: as_euler -> quat_to_euler, as_matrix -> quat_to_matrix / exp_map, ...) or NumPy's eigen/SVD
#: solvers (mean, align_vectors, nearest_rotation), or are exact (inv) or not numeric (random, approx_equal).
ROTATION_OPERATIONS = ("Rotation.__mul__", "Rotation.apply", "Rotation.apply(inverse)", "Slerp", "Rotation.magnitude", "Rotation.from_quat")


@pytest.fixture(scope="module")
def measurements():
    return accuracy.measure()


def test_reference_is_far_more_accurate_than_float64():
    assert accuracy.self_check() < 1e-40


def test_every_function_and_path_is_measured(measurements):
    measured = {(m.function, m.path) for m in measurements}
    public = [n for n in rot.__all__ if n not in ("ATOL", "is_rotation", "vee") and n not in MEASURED_ELSEWHERE]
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


# ---------------------------------------------------------------------------------------------
# the adversarial search (issue 10): regression file and a small search
# ---------------------------------------------------------------------------------------------
SMALL_N, SMALL_SEED = 10_000, 20261215


@pytest.fixture(scope="module")
def small_search():
    with np.errstate(all="ignore"):
        return accuracy.search(SMALL_N, SMALL_SEED)


def _over(rows, pending: bool):
    """The rows (search results, or recheck tuples) of the functions in accuracy.ABOVE_LIMIT (``pending``) or of the others."""
    name = lambda r: r[0]["function"] if isinstance(r, tuple) else r.function  # noqa: E731
    return [r for r in rows if (name(r) in accuracy.ABOVE_LIMIT) == pending]


@pytest.fixture(scope="module")
def rechecked():
    with np.errstate(all="ignore"):
        return accuracy.recheck()


def test_search_covers_every_public_function():
    names = {f.function for f in accuracy.families()}
    public = {n for n in rot.__all__ if n not in ("ATOL", "is_rotation", "vee", "se3_vee", "Rotation", "Slerp", "nearest_rotation", "RigidTransform")}
    assert public | set(ROTATION_OPERATIONS) == names


def test_worst_cases_file_rechecked_in_mpmath(rechecked):
    """Every worst input the search ever confirmed (ours and scipy's) is within 4 eps on both paths."""
    functions = {c["function"] for c, _, _ in rechecked}
    assert functions >= {f.function for f in accuracy.families()}, "the regression file covers every function"
    bad = [(c["function"], c["quantity"], c["params"], b, s) for c, b, s in _over(rechecked, False) if max(b, s) > accuracy.LIMIT_EPS]
    assert not bad, "\n".join(f"{f} [{q}] batch {b:.2f} single {s:.2f} eps at {p}" for f, q, p, b, s in bad)


@pytest.mark.skipif(not accuracy.ABOVE_LIMIT, reason="accuracy.ABOVE_LIMIT is empty: every function is checked against 4 eps above")
@pytest.mark.xfail(strict=True, reason="accuracy.ABOVE_LIMIT: a fix pending outside this branch (remove the entry when it lands)")
def test_worst_cases_of_the_functions_above_the_limit(rechecked):
    rows = _over(rechecked, True)
    assert rows and all(max(b, s) <= accuracy.LIMIT_EPS for _, b, s in rows)


def test_small_search_within_four_eps(small_search):
    found, _ = small_search
    assert {(f.function, f.path) for f in found} == {(fam.function, p) for fam in accuracy.families() for p in ("batch", "single")}
    bad = [f for f in _over(found, False) if f.worst > accuracy.LIMIT_EPS]
    assert not bad, "\n" + accuracy.format_found(bad)
    assert all(f.tried >= SMALL_N for f in found)


@pytest.mark.skipif(not accuracy.ABOVE_LIMIT, reason="accuracy.ABOVE_LIMIT is empty: every function is checked against 4 eps above")
@pytest.mark.xfail(strict=True, reason="accuracy.ABOVE_LIMIT: a fix pending outside this branch (remove the entry when it lands)")
def test_small_search_of_the_functions_above_the_limit(small_search):
    found, _ = small_search
    rows = _over(found, True)
    assert rows and all(f.worst <= accuracy.LIMIT_EPS for f in rows)


def test_small_search_no_worse_than_scipy(small_search):
    found, _ = small_search
    compared = [f for f in found if not math.isnan(f.scipy_worst)]
    assert len(compared) >= 44  # scipy has 20 of the 28 functions and operations searched (22 quantities)
    worse = [f for f in compared if f.worst > f.scipy_worst and f.function not in accuracy.WORSE_THAN_SCIPY]
    assert not worse, "\n" + accuracy.format_found(worse)


#: Searches (N, seed) on which a function was found worse than scipy's worst, one per accuracy.WORSE_THAN_SCIPY
#: entry and one per function fixed since: such a function may be worse on one large search only, which the
#: small search cannot show.  Rotation.apply was at 2.48 eps against scipy's 2.28 here (below scipy on seeds 1
#: and 2 and on the small search) until its kernel took |q|^2 - 1 exactly; this search now guards the fix.
WITNESS_SEARCHES = {"Rotation.apply": (1_000_000, 3)}


def test_every_function_worse_than_scipy_has_a_witness_search():
    assert set(accuracy.WORSE_THAN_SCIPY) <= set(WITNESS_SEARCHES)


def _witness_rows(names):
    rows = []
    with np.errstate(all="ignore"):
        for name in names:
            n, seed = WITNESS_SEARCHES[name]
            rows += accuracy.search(n, seed, names=[name], paths=("batch",))[0]
    return rows


def test_witness_searches_no_worse_than_scipy():
    names = [name for name in WITNESS_SEARCHES if name not in accuracy.WORSE_THAN_SCIPY]
    rows = _witness_rows(names)
    assert {f.function for f in rows} == set(names) and all(f.tried >= WITNESS_SEARCHES[f.function][0] for f in rows)
    worse = [f for f in rows if not f.worst <= f.scipy_worst]
    assert not worse, "\n" + accuracy.format_found(worse)


@pytest.mark.skipif(not accuracy.WORSE_THAN_SCIPY, reason="accuracy.WORSE_THAN_SCIPY is empty: every witness search is checked above")
@pytest.mark.xfail(strict=True, reason="accuracy.WORSE_THAN_SCIPY: a fix pending outside this branch (remove the entry when it lands)")
def test_witness_searches_of_the_functions_worse_than_scipy():
    rows = _witness_rows(list(accuracy.WORSE_THAN_SCIPY))
    assert rows and all(f.worst <= f.scipy_worst for f in rows)


def test_range_guarantees_on_the_search_samples(small_search):
    """|log_map| <= pi and |quat_to_rotvec| <= pi (exactly, in mpmath), matrix_to_axis_angle's angle
    in [0, pi], matrix_to_quat's w >= 0, on every sampled input of both paths."""
    _, violations = small_search
    assert set(violations) >= {"log_map", "quat_to_rotvec", "matrix_to_axis_angle", "matrix_to_quat"}
    assert not any(violations.values()), violations


def test_search_samples_the_singular_regions():
    rng = np.random.default_rng(0)
    t = accuracy.sample_angles(rng, 100_000)
    assert (t == 0).any() and (t == math.pi).any()
    assert ((math.pi - t > 0) & (math.pi - t < 1e-15)).any() and ((t - math.pi > 0) & (t - math.pi < 1e-15)).any()
    assert ((t > 0) & (t < 1e-300)).any()
    ax = accuracy.sample_axes(rng, 100_000)
    srt = np.sort(np.abs(ax), axis=1)
    assert ((srt[:, 1] > 0) & (srt[:, 1] < 1e-300)).any()  # nearly aligned, subnormal-scale components
    b = accuracy.sample_euler(rng, 100_000)[:, 1]
    assert (np.abs(b) == math.pi / 2).any() and ((math.pi / 2 - np.abs(b) > 0) & (math.pi / 2 - np.abs(b) < 1e-15)).any()
    q = accuracy.sample_quats(rng, 100_000)
    assert (q[:, 0] == 0).any() and (np.abs(q).max(axis=1) > 1e250).any() and (np.abs(q).max(axis=1) < 1e-250).any()


def test_search_screening_is_80_bit_and_finds_a_planted_error():
    assert "80-bit" in accuracy.screening_precision()
    fam = next(f for f in accuracy.families() if f.function == "exp_map")
    naive = accuracy.Family("naive exp", lambda w: np.asarray(rot.exp_map(w)) + 8 * EPS * (np.abs(np.asarray(w)).sum(axis=-1) > 3)[..., None, None],
                            fam.sample, fam.build, fam.quantities)
    with np.errstate(all="ignore"):
        found, _ = accuracy.search_family(naive, 2000, 1, paths=("batch",), with_scipy=False)
    assert found[0].worst > 7.5
