"""The symbolic facts the kernels and chapters rest on."""
from __future__ import annotations

import sympy as sp

from rotations.derivations import axis_angle, euler, ops, quaternion, series, so3


def test_hat_vee_inverse_and_cross_product():
    v = sp.Matrix(sp.symbols("v0:3"))
    w = sp.Matrix(so3.W)
    assert so3.vee(so3.hat(so3.W)) == w
    assert sp.expand(so3.hat(so3.W) * v - w.cross(v)) == sp.zeros(3, 1)
    assert so3.hat(so3.W).T == -so3.hat(so3.W)


def test_characteristic_polynomial_and_cayley_hamilton():
    p = so3.characteristic_polynomial()
    t2 = sum(c**2 for c in so3.W)
    assert sp.expand(p.as_expr() - (so3.lam**3 + t2 * so3.lam)) == 0
    assert so3.cayley_hamilton() == sp.zeros(3)


def test_power_reduction_matches_direct_powers():
    S = so3.hat(so3.W)
    t2 = sum(c**2 for c in so3.W)
    for n in range(1, 9):
        a, b = so3.power_coefficients(n)
        a, b = (e.subs(so3.theta**2, t2) for e in (a, b))
        assert sp.expand(S**n - a * S - b * S**2) == sp.zeros(3), n
    assert so3.power_general_terms_hold()


def test_rodrigues_is_the_limit_of_the_series():
    A, B = so3.rodrigues_coefficients()
    assert A == sp.sin(so3.theta) / so3.theta
    assert sp.simplify(B - (1 - sp.cos(so3.theta)) / so3.theta**2) == 0
    # the truncated exponential series agrees with Rodrigues' Taylor expansion order by order
    w = [so3.theta, 0, 0]
    R = so3.rodrigues_from_series(w).subs(sp.sqrt(so3.theta**2), so3.theta)
    E = series.exp_series(so3.hat(w), 9)
    diff = (R - E).applyfunc(lambda e: sp.series(e, so3.theta, 0, 10).removeO())
    assert sp.simplify(diff) == sp.zeros(3)


def test_sums_to_rejects_a_wrong_series():
    k = sp.Symbol("k", integer=True, nonnegative=True)
    x = sp.Symbol("x")
    assert series.sums_to((-1) ** k * x ** (2 * k) / sp.factorial(2 * k), k, sp.cos(x))
    assert not series.sums_to((-1) ** k * x ** (2 * k) / sp.factorial(k), k, sp.cos(x))


def test_even_taylor_is_accurate_at_its_threshold():
    t, t2 = sp.symbols("t t2", positive=True)
    f = (1 - sp.cos(t)) / t**2
    poly = series.even_taylor(f, t, t2, sp.Rational(1, 10**4))
    x = sp.Rational(1, 10**2)
    err = abs(sp.N(poly.subs(t2, x**2) - f.subs(t, x), 60))
    assert err < sp.N(2**-55)


def test_euler_product_and_gimbal_lock():
    assert euler.product_equals_slide()
    assert euler.alpha_row() == sp.Matrix([[0, sp.cos(euler.alpha), -sp.sin(euler.alpha)]])
    d = sp.Symbol("d")
    for sign, combo in ((1, euler.alpha - euler.gamma), (-1, euler.alpha + euler.gamma)):
        locked = euler.gimbal_lock(sign)
        # substitute alpha = d + gamma (resp. d - gamma): gamma must drop out
        sub = locked.subs(euler.alpha, d + sign * euler.gamma)
        assert all(not sp.simplify(e).has(euler.gamma) for e in sub), combo


def test_axis_angle_forms_equal_rodrigues():
    assert axis_angle.equals_rodrigues()
    assert axis_angle.antisymmetric_identity() == sp.zeros(3)


def test_relative_rotation_of_two_quaternions():
    """quat_angle_between reads the angle off d = p* q: p* (p r) = |p|^2 r, and |d| = |p| |q|."""
    assert ops.relative_rotation_holds()
    # the identity can fail: without the conjugate, p (p r) is not |p|^2 r
    r = sp.symbols("r0 r1 r2 r3", real=True)
    n2 = sum(c**2 for c in quaternion.P)
    wrong = quaternion.hamilton(quaternion.P, quaternion.hamilton(quaternion.P, r))
    assert any(sp.expand(b - n2 * ri) != 0 for b, ri in zip(wrong, r))


def test_mrp_is_the_stereographic_projection():
    """q(p) is unit and inverts p(q), |p| = tan(t/4), the shadow -p/|p|^2 gives -q; +p/|p|^2 does not."""
    assert quaternion.mrp_round_trip_holds()
    assert not quaternion.mrp_round_trip_holds(shadow_sign=1)
    # the kernel's homogeneous form: p(c q) = p(q) for every c > 0 (no normalisation needed first)
    q = quaternion.Q
    c = sp.Symbol("c", positive=True)
    assert all(sp.simplify(a - b) == 0 for a, b in zip(quaternion.mrp_of(tuple(c * x for x in q)), quaternion.mrp_of(q)))


def test_quaternion_identities():
    assert quaternion.K_identity_holds()
    M = quaternion.quat_matrix()
    Mneg = quaternion.quat_matrix(tuple(-c for c in quaternion.Q))
    assert sp.simplify(M - Mneg) == sp.zeros(3)  # double cover
    # composition: R(p q) = R(p) R(q)
    pq = quaternion.hamilton()
    lhs = quaternion.quat_matrix(pq)
    rhs = quaternion.quat_matrix(quaternion.P) * M
    for i in range(3):
        for j in range(3):
            assert sp.expand(sp.fraction(sp.together(lhs[i, j] - rhs[i, j]))[0]) == 0, (i, j)


def test_geodesic_distance_identities():
    """What angle_between rests on: the skew part of R1^T R2 from D = R2 - R1 (any matrices), the
    chord |D|^2 = 4 (1 - cos t), tan(t/2) = (1 - cos t)/sin t, and the half-angle form's zero
    first-order sensitivity to perturbations normal to SO(3) (the trace form's is not zero)."""
    assert so3.relative_skew_identity()
    assert so3.relative_skew_identity(so3.Rm, so3.Rm.T)  # any two matrices, not only rotations
    assert so3.chordal_identity()
    assert so3.half_angle_distance_holds()
    t = so3.theta
    s = {n: sp.Symbol(n, real=True) for n in ("s00", "s11", "s22")}
    assert so3.normal_sensitivity("half_angle") == 0
    assert sp.simplify(so3.normal_sensitivity("trace") + sp.sin(t) * s["s22"] / 2) == 0
    assert sp.simplify(so3.normal_sensitivity("small_angle") - sp.sin(t) * (s["s00"] + s["s11"]) / 2) == 0
