"""SE(3): the derivation's identities, the references against independent mpmath computations, the
kernels against the references (8 eps of max(1, |entries|)), scipy's RigidTransform, and bad input."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest

import rotations as rot
from rotations.accuracy import calculus, families_se3
from rotations.accuracy import references as refs

EPS = np.finfo(np.float64).eps
TOL = 8.0
#: The singular and special angles of the brief: exactly 0, tiny, both Taylor thresholds, near pi.
THETAS = (0.0, 1e-300, 1e-12, 1e-7, 1e-4, 0.5, 1.0 - 1e-12, 1.0 + 1e-12, 2.0, math.pi / 2, math.pi - 1e-7, math.pi)


def _axes(rng, n):
    a = rng.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def _twists(rng, thetas=THETAS, per=3):
    """Twists at every angle of ``thetas`` (random axes and translations of magnitude 1e-3 .. 1e3),
    plus pure translations and pure rotations."""
    rows = []
    for t in thetas:
        for ax in _axes(rng, per):
            rows.append(np.concatenate([t * ax, rng.normal(size=3) * 10 ** rng.uniform(-3, 3)]))
    rows += [np.concatenate([np.zeros(3), rng.normal(size=3) * 10 ** rng.uniform(-3, 3)]) for _ in range(4)]
    rows += [np.concatenate([0.7 * ax, np.zeros(3)]) for ax in _axes(rng, 2)]
    return np.array(rows)


def _mpv(x):
    return [mp.mpf(float(v)) for v in np.ravel(x)]


def _scaled(out, ref) -> float:
    return families_se3._scaled_mp_err(out, ref)


# ------------------------------------------------------------------- the derivation (SymPy)
@pytest.mark.parametrize("identity", ["minimal_polynomial_holds", "exp_blocks_hold", "ad_holds", "barfoot_matches_series",
                                      "reduced_matches_barfoot", "inverse_blocks_hold", "adjoint_holds",
                                      "diagonal_holds", "jl_as_projection_holds"])
def test_derivation_identities(identity):
    from rotations.derivations import se3

    assert getattr(se3, identity)()


def test_barfoot_check_can_fail():
    """The series check is not vacuous: a wrong sign of c2 or c3 (misprints of transcriptions) fails it."""
    from rotations.derivations import se3

    c1, c2, c3 = se3.q_coefficients()
    assert not se3.barfoot_matches_series(5, (c1, -c2, c3))
    assert not se3.barfoot_matches_series(6, (c1, c2, -c3))


def test_taylor_branches_are_exact_to_rounding_at_their_threshold():
    """The coupling block's Taylor polynomials (below t**2 = SMALL_T2_Q) against their closed forms in
    50 digits at the threshold and inside: within a quarter of the unit roundoff, relative."""
    import sympy as sp

    from rotations.derivations import jacobians as jac
    from rotations.derivations import se3

    _, _, e1, e3 = se3.reduced_coefficients()
    _, b = jac.jacobian_coefficients()
    for f in (b, e1, e3):
        poly = sp.horner(se3.even_taylor(f, se3.theta, se3.t2, se3.SMALL_T2_Q), se3.t2)
        for x in ("9", "4", "1", "0.01"):
            t = sp.sqrt(sp.Rational(x))
            exact = sp.N(f.subs(se3.theta, t), 50)
            approx = sp.N(poly.subs(se3.t2, sp.Rational(x)), 50)
            assert abs((approx - exact) / exact) < 2.0**-55, (f, x)


# ------------------------------------------------------------------- the references (mpmath, independent checks)
def test_exp_reference_is_the_matrix_exponential(rng):
    for xi in _twists(rng, (1e-3, 0.5, 2.0, math.pi - 1e-3, 3.5), per=1):
        w, v = _mpv(xi[:3]), _mpv(xi[3:])
        X = mp.zeros(4, 4)
        S = refs.mp_hat(w)
        for i in range(3):
            for j in range(3):
                X[i, j] = S[i, j]
            X[i, 3] = v[i]
        E = mp.expm(X)
        ref = families_se3.mp_se3_exp(w, v)
        assert max(abs(E[i, j] - ref[i, j]) for i in range(4) for j in range(4)) < mp.mpf(10) ** -40


def test_log_reference_is_the_matrix_logarithm(rng):
    """The log's reference, ``(w, J_l(w)^-1 t)`` of the exact transform, is ``mpmath.logm``'s twist below pi."""
    for xi in _twists(rng, (1e-3, 0.5, 2.0, 3.0), per=1)[:4]:
        T = families_se3.mp_se3_exp(_mpv(xi[:3]), _mpv(xi[3:]))
        L = mp.logm(T)
        twist = [L[2, 1], L[0, 2], L[1, 0], L[0, 3], L[1, 3], L[2, 3]]
        w = refs._mp_principal(_mpv(xi[:3]))
        v = calculus.mp_jacobian(w, "left", inverse=True) * mp.matrix([T[i, 3] for i in range(3)])
        assert max(abs(a - b) for a, b in zip(twist, [*w, *v])) < mp.mpf(10) ** -35


def _ad_series(w, v, terms=80):
    A = mp.zeros(6, 6)
    W, V = refs.mp_hat(w), refs.mp_hat(v)
    for i in range(3):
        for j in range(3):
            A[i, j] = A[i + 3, j + 3] = W[i, j]
            A[i + 3, j] = V[i, j]
    total, P = mp.zeros(6, 6), mp.eye(6)
    for n in range(terms):
        total += P / mp.factorial(n + 1)
        P = P * A
    return total


def test_jacobian_reference_is_the_series(rng):
    with mp.workdps(60):
        for xi in _twists(rng, (1e-3, 0.5, 1.0, 2.0, math.pi - 1e-3, 4.0), per=1):
            w, v = _mpv(xi[:3]), _mpv(xi[3:])
            ref = families_se3.mp_se3_jacobian(w, v, "left")
            ser = _ad_series(w, v)
            scale = max(1, max(abs(x) for x in ser))
            assert max(abs(ref[i, j] - ser[i, j]) for i in range(6) for j in range(6)) / scale < mp.mpf(10) ** -40


def test_left_jacobian_is_the_derivative_of_exp():
    """High-precision finite difference: ``exp(xi + e d) exp(xi)^-1 = I + e se3_hat(J_l(xi) d) + O(e**2)``."""
    xi, d = [0.3, -0.2, 0.9, 1.0, 2.0, -0.5], [0.1, 0.4, -0.3, 0.7, -0.2, 0.5]
    with mp.workdps(80):
        def expm(x):
            X = mp.zeros(4, 4)
            S = refs.mp_hat(x[:3])
            for i in range(3):
                for j in range(3):
                    X[i, j] = S[i, j]
                X[i, 3] = x[3 + i]
            return mp.expm(X)

        e = mp.mpf(10) ** -30
        x, dd = _mpv(xi), _mpv(d)
        D = (expm([a + e * b for a, b in zip(x, dd)]) * mp.inverse(expm(x)) - mp.eye(4)) / e
        fd = [D[2, 1], D[0, 2], D[1, 0], D[0, 3], D[1, 3], D[2, 3]]
    J = rot.se3_left_jacobian(xi)
    assert np.allclose(J @ np.array(d), [float(f) for f in fd], rtol=0, atol=1e-14)
    Jr = rot.se3_right_jacobian(xi)
    with mp.workdps(80):
        D = (mp.inverse(expm(x)) * expm([a + e * b for a, b in zip(x, dd)]) - mp.eye(4)) / e
        fd = [D[2, 1], D[0, 2], D[1, 0], D[0, 3], D[1, 3], D[2, 3]]
    assert np.allclose(Jr @ np.array(d), [float(f) for f in fd], rtol=0, atol=1e-14)


# ------------------------------------------------------------------- the kernels against the references
def test_hat_and_vee(rng):
    xi = _twists(rng)
    X = rot.se3_hat(xi)
    assert X.shape == xi.shape[:-1] + (4, 4)
    np.testing.assert_array_equal(X[..., :3, :3], rot.hat(xi[..., :3]))
    np.testing.assert_array_equal(X[..., :3, 3], xi[..., 3:])
    np.testing.assert_array_equal(X[..., 3, :], 0.0)
    np.testing.assert_array_equal(rot.se3_vee(X), xi)
    np.testing.assert_array_equal(rot.se3_vee(X[0]), xi[0])


def _check_paths(fn, batch, *extra):
    """Batch equals one call per row, bit for bit (the single path is a separate compiled function)."""
    out = fn(batch)
    for i in range(len(batch)):
        np.testing.assert_array_equal(out[i], fn(batch[i]), err_msg=f"{fn.__name__} row {i}")
    return out


def test_exp_against_mpmath(rng):
    xi = _twists(rng)
    T = _check_paths(rot.se3_exp, xi)
    worst = max(_scaled(T[i], families_se3.mp_se3_exp(_mpv(x[:3]), _mpv(x[3:]))) for i, x in enumerate(xi))
    assert worst <= TOL, worst


def test_exp_at_zero_is_exact():
    np.testing.assert_array_equal(rot.se3_exp(np.zeros(6)), np.eye(4))
    T = rot.se3_exp([0.0, 0.0, 0.0, 1.0, -2.0, 3.0])
    np.testing.assert_array_equal(T[:3, :3], np.eye(3))
    np.testing.assert_array_equal(T[:3, 3], [1.0, -2.0, 3.0])


def test_log_against_mpmath(rng):
    xi = _twists(rng, THETAS[:-1])  # below pi: one logarithm
    Ts = np.array([refs._round(families_se3.mp_se3_exp(_mpv(x[:3]), _mpv(x[3:]))) for x in xi])
    out = _check_paths(rot.se3_log, Ts)
    for i, x in enumerate(xi):
        p = {"w": x[:3], "v": x[3:]}
        assert families_se3._log_mp((Ts[i],), p, (out[i],)) <= TOL, (x, out[i])


def test_log_at_pi_returns_either_twin(rng):
    for ax in _axes(rng, 4):
        x = np.concatenate([math.pi * ax, rng.normal(size=3)])
        T = refs._round(families_se3.mp_se3_exp(_mpv(x[:3]), _mpv(x[3:])))
        out = rot.se3_log(T)
        assert families_se3._log_mp((T,), {"w": x[:3], "v": x[3:]}, (out,)) <= TOL
        assert np.abs(np.linalg.norm(out[:3]) - math.pi) < 1e-15 * 8


def test_log_exact_cases():
    T = np.eye(4)
    T[:3, 3] = [1.0, -2.0, 3.0]
    np.testing.assert_array_equal(rot.se3_log(T), [0.0, 0.0, 0.0, 1.0, -2.0, 3.0])
    np.testing.assert_array_equal(rot.se3_log(np.eye(4)), np.zeros(6))


def test_round_trip(rng):
    xi = _twists(rng, THETAS[:-2])
    back = rot.se3_log(rot.se3_exp(xi))
    scale = np.maximum(1, np.abs(xi).max(axis=1))
    assert (np.abs(back - xi).max(axis=1) / scale).max() < 64 * EPS
    T = rot.se3_exp(xi)
    assert np.abs(rot.se3_exp(rot.se3_log(T)) - T).max() / np.abs(T).max() < 64 * EPS


def test_adjoint(rng):
    xi = _twists(rng)
    T = rot.se3_exp(xi)
    A = _check_paths(rot.se3_adjoint, T)
    for i in range(len(T)):
        assert _scaled(A[i], families_se3._mp_adjoint_of(T[i])) <= TOL
    # T se3_hat(eta) T^-1 = se3_hat(Ad(T) eta)
    eta = rng.normal(size=6)
    for i in range(0, len(T), 5):
        with np.errstate(under="ignore"):  # NumPy's own products of the tiny angles' entries
            lhs = T[i] @ rot.se3_hat(eta) @ np.linalg.inv(T[i])
            rhs = rot.se3_hat(A[i] @ eta)
        assert np.allclose(lhs, rhs, rtol=1e-12, atol=1e-12 * np.abs(lhs).max())


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("inverse", [False, True])
def test_jacobians_against_mpmath(rng, side, inverse):
    name = f"se3_{side}_jacobian" + ("_inv" if inverse else "")
    fn = getattr(rot, name)
    extra = (4.0, 4.5) if inverse else (4.0, 2 * math.pi, 20.0, 87.0)  # inverses: families_se3.INVERSE_NOTE
    xi = _twists(rng, THETAS + extra)
    out = _check_paths(fn, xi)
    worst = 0.0
    for i, x in enumerate(xi):
        ref = families_se3.mp_se3_jacobian(_mpv(x[:3]), _mpv(x[3:]), side, inverse)
        worst = max(worst, _scaled(out[i], ref))
    assert worst <= TOL, (name, worst)


def test_jacobian_relations(rng):
    xi = _twists(rng, (0.0, 1e-7, 0.5, 2.0, 3.0))
    L, Rj = rot.se3_left_jacobian(xi), rot.se3_right_jacobian(xi)
    # J_r(xi) = J_l(-xi): the same formula with the odd terms' signs flipped, summed in another order
    scale = np.maximum(1, np.abs(L).max(axis=(-1, -2)))[:, None, None]
    assert (np.abs(Rj - rot.se3_left_jacobian(-xi)) / scale).max() <= 4 * EPS
    # the SO(3) blocks are the SO(3) kernels' (the same steps; the generator's common subexpressions may
    # round one product differently)
    assert np.abs(L[..., :3, :3] - rot.left_jacobian(xi[..., :3])).max() <= 2 * EPS
    np.testing.assert_array_equal(L[..., :3, 3:], 0.0)
    # J_l(xi) = Ad(exp(xi)) J_r(xi)
    assert np.allclose(L, rot.se3_adjoint(rot.se3_exp(xi)) @ Rj, rtol=0, atol=1e-12 * max(1, np.abs(L).max()))
    Li = rot.se3_left_jacobian_inv(xi)
    assert np.allclose(Li @ L, np.eye(6), rtol=0, atol=1e-11 * max(1, np.abs(Li).max()))
    assert np.abs(Li[..., :3, :3] - rot.left_jacobian_inv(xi[..., :3])).max() <= 2 * EPS * max(1, np.abs(Li).max())
    Ri = rot.se3_right_jacobian_inv(xi)
    scale = np.maximum(1, np.abs(Ri).max(axis=(-1, -2)))[:, None, None]
    assert (np.abs(Ri - rot.se3_left_jacobian_inv(-xi)) / scale).max() <= 4 * EPS


# ------------------------------------------------------------------- scipy's RigidTransform
def test_against_scipy(rng):
    from scipy.spatial.transform import RigidTransform

    xi = _twists(rng, (1e-7, 1e-4, 0.5, 2.0, 3.0))
    ours = rot.se3_exp(xi)
    theirs = RigidTransform.from_exp_coords(xi).as_matrix()
    assert np.allclose(ours, theirs, rtol=0, atol=1e-13 * np.abs(ours).max())
    back = RigidTransform.from_matrix(ours).as_exp_coords()
    assert np.allclose(rot.se3_log(ours), back, rtol=0, atol=1e-11 * np.abs(xi).max())


# ------------------------------------------------------------------- shapes and bad input
def test_shapes_and_broadcasting(rng):
    xi = rng.normal(size=(2, 3, 6))
    assert rot.se3_exp(xi).shape == (2, 3, 4, 4)
    assert rot.se3_log(rot.se3_exp(xi)).shape == (2, 3, 6)
    assert rot.se3_adjoint(rot.se3_exp(xi)).shape == (2, 3, 6, 6)
    for name in ("se3_left_jacobian", "se3_right_jacobian", "se3_left_jacobian_inv", "se3_right_jacobian_inv"):
        assert getattr(rot, name)(xi).shape == (2, 3, 6, 6)
        assert getattr(rot, name)(np.zeros((0, 6))).shape == (0, 6, 6)
    assert rot.se3_exp(np.zeros((0, 6))).shape == (0, 4, 4)
    assert rot.se3_log(np.zeros((0, 4, 4))).shape == (0, 6)
    assert rot.se3_exp(xi[0, 0].tolist()).shape == (4, 4)


TWIST_FUNCS = ["se3_hat", "se3_exp", "se3_left_jacobian", "se3_right_jacobian", "se3_left_jacobian_inv", "se3_right_jacobian_inv"]


@pytest.mark.parametrize("name", TWIST_FUNCS)
def test_bad_twists(name):
    fn = getattr(rot, name)
    with pytest.raises(ValueError, match="xi"):
        fn(np.zeros(5))
    with pytest.raises(ValueError, match="xi"):
        fn(np.zeros((3, 4, 4)))
    for bad in (np.nan, np.inf):
        x = np.zeros(6)
        x[4] = bad
        with pytest.raises(ValueError, match="xi"):
            fn(x)
        with pytest.raises(ValueError, match=r"xi.*\(at index \(1,\)\)"):
            fn(np.stack([np.zeros(6), x]))
    x = np.zeros(6)
    x[0] = np.nan
    with pytest.raises(ValueError, match="xi"):
        fn(x)
    with pytest.raises(TypeError, match="xi"):
        fn("abc")


@pytest.mark.parametrize("name", ["se3_left_jacobian_inv", "se3_right_jacobian_inv"])
def test_inverse_domain(name):
    fn = getattr(rot, name)
    with pytest.raises(ValueError, match=r"xi\[\.\.\., :3\] must have norm below"):
        fn([0.0, 0.0, 2 * math.pi, 1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"xi\[\.\.\., :3\].*\(at index \(1,\)\)"):
        fn([[0.0] * 6, [7.0, 0.0, 0.0, 0.0, 0.0, 0.0]])
    fn([0.0, 0.0, 2 * math.pi * (1 - 1e-15), 1e3, 0.0, 0.0])  # inside: no error, no floating-point event


@pytest.mark.parametrize("name", ["se3_log", "se3_adjoint"])
def test_bad_transforms(name):
    fn = getattr(rot, name)
    with pytest.raises(ValueError, match="T"):
        fn(np.eye(3))
    T = np.eye(4)
    T[3, 0] = 1e-300
    with pytest.raises(ValueError, match=r"T must have the bottom row \(0, 0, 0, 1\)"):
        fn(T)
    with pytest.raises(ValueError, match=r"T must have the bottom row.*\(at index \(1,\)\)"):
        fn(np.stack([np.eye(4), T]))
    T = np.eye(4)
    T[3, 3] = 2.0
    with pytest.raises(ValueError, match="bottom row"):
        fn(T)
    T = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match=r"T\[\.\.\., :3, :3\] is not a rotation: det"):
        fn(T)
    T = np.eye(4)
    T[0, 1] = 1e-3
    with pytest.raises(ValueError, match=r"T\[\.\.\., :3, :3\] is not a rotation"):
        fn(T)
    fn(T, atol=1e-2)
    with pytest.raises(ValueError, match=r"T\[\.\.\., :3, :3\] is not a rotation.*\(at index \(1,\)\)"):
        fn(np.stack([np.eye(4), np.diag([1.0, 1.0, -1.0, 1.0])]))
    T = np.eye(4)
    T[1, 3] = np.nan
    with pytest.raises(ValueError, match="T contains NaN"):
        fn(T)
    with pytest.raises(ValueError, match="atol"):
        fn(np.eye(4), atol=-1.0)
    with pytest.raises(TypeError, match="T"):
        fn("abc")


def test_bad_vee():
    X = rot.se3_hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    Y = X.copy()
    Y[3, 3] = 1.0
    with pytest.raises(ValueError, match="X must have a zero bottom row"):
        rot.se3_vee(Y)
    Y = X.copy()
    Y[0, 0] = 1.0
    with pytest.raises(ValueError, match=r"X\[\.\.\., :3, :3\] is not skew-symmetric"):
        rot.se3_vee(Y)
    with pytest.raises(ValueError, match="X"):
        rot.se3_vee(np.zeros((3, 3)))
    Y = X.copy()
    Y[0, 3] = np.inf
    with pytest.raises(ValueError, match="X contains NaN or inf"):
        rot.se3_vee(Y)


def test_nothing_modified(rng):
    xi = rng.normal(size=(5, 6))
    keep = xi.copy()
    T = rot.se3_exp(xi)
    Tk = T.copy()
    rot.se3_log(T), rot.se3_adjoint(T), rot.se3_left_jacobian_inv(xi)
    np.testing.assert_array_equal(xi, keep)
    np.testing.assert_array_equal(T, Tk)


def test_calculus_reference_is_reused():
    """The SO(3) blocks of the references are the SO(3) ones (one reference per formula)."""
    w = _mpv([0.3, -0.2, 0.9])
    J = families_se3.mp_se3_jacobian(w, _mpv([1, 2, 3]), "left")
    Jl = calculus.mp_jacobian(w, "left")
    assert all(J[i, j] == Jl[i, j] for i in range(3) for j in range(3))
