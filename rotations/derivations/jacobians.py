"""Calculus on SO(3): the left and right Jacobians, their inverses, and the kinematics of rotations.

The Jacobians are reduced exactly as Rodrigues' formula is (:mod:`.so3`): ``J_l(w) = sum S**n/(n+1)!``
with ``S = hat(w)``; every power of ``S`` is reduced to ``S`` and ``S**2`` by Cayley–Hamilton
(``S**3 = -theta**2 S``, :func:`~.so3.power_coefficients`) and the two regrouped coefficient series
are identified by their general terms (:func:`~.series.sums_to`).  Every matrix identity of this
module is an identity in the commutative algebra spanned by ``I, S, S**2`` (:func:`ch_product`),
so SymPy proves it on three scalar functions of ``theta``; for ``w != 0`` the three matrices are
linearly independent, so the matrix identity follows.

Domain: ``J_l`` and ``J_r`` are entire in ``w``; their inverses have poles where ``sin(theta/2) = 0``,
the first at ``theta = 2 pi``.  The generated inverse kernels accept ``|w| < 2 pi`` only
(:class:`~rotations.spec.NormBelow`), the ball on which the closed form below is the inverse.
"""
from __future__ import annotations

import functools
import math

import sympy as sp

from ..spec import MAX_MAGNITUDE, Finite, NormBelow
from .euler import ANGLES, beta, euler_matrix, gamma, rot_y, rot_z
from .kernel import Branch, Input, Kernel, Let, kernel_factory
from .quaternion import hamilton
from .series import even_taylor, sums_to, trig_is_zero
from .so3 import W, half_angle_B, half_angle_quaternion_steps, hat, k, power_coefficients, power_general_terms, rodrigues_coefficients, t2, theta, vee

#: The coefficients ``(t - sin t)/t**3`` and ``(1 - (t/2) cot(t/2))/t**2`` are differences of two
#: nearly equal terms: computed from ``sin``/``cos`` they lose about ``log2(12/t**2)`` bits, which
#: at ``t**2 >= 1`` is at most 12 ulps of a coefficient whose matrix entries (coefficient times
#: ``|S**2| <= t**2``) are below 0.1, i.e. under one ulp of 1 on the entries.  Below this squared
#: angle both are their Taylor polynomials; :func:`~.series.even_taylor` picks as many terms as
#: exactness at ``t**2 = 1`` needs, by the same rule as for ``SMALL_T2``.
SMALL_T2_CANCEL = sp.Integer(1)
#: The inverses' domain: ``|w| < 2 pi`` (the first zero of ``sin(theta/2)``).
INVERSE_NORM_BOUND = 2 * math.pi


# --- the algebra spanned by I, S, S**2 (S = hat(w), theta = |w|) ---------------------------------


def ch_product(p, q) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(c0, c1, c2)`` with ``(p0 I + p1 S + p2 S**2)(q0 I + q1 S + q2 S**2) = c0 I + c1 S + c2 S**2``,
    each product ``S**(i+j)`` reduced by :func:`~.so3.power_coefficients` (Cayley–Hamilton)."""
    c = [sp.Integer(0)] * 3
    for i in range(3):
        for j in range(3):
            pq = p[i] * q[j]
            if i + j == 0:
                c[0] += pq
            else:
                an, bn = power_coefficients(i + j)
                c[1] += pq * an
                c[2] += pq * bn
    return tuple(sp.expand(ci) for ci in c)  # type: ignore[return-value]


def ch_matrix(c, w=W) -> sp.Matrix:
    """The matrix ``c0 I + c1 S + c2 S**2`` with ``S = hat(w)``."""
    S = hat(w)
    return c[0] * sp.eye(3) + c[1] * S + c[2] * S**2


def is_zero(e: sp.Expr) -> bool:
    """Whether SymPy proves ``e(theta) == 0``: exactly on the circle (:func:`~.series.trig_is_zero`, a
    fraction of a second), else ``simplify(expand_trig(e))``, also in the half angle (``theta = 2u``),
    where ``cot(theta/2)`` and ``cos(theta)`` meet (tens of seconds: only where the first says no)."""
    if trig_is_zero(e, (theta,)):
        return True
    u = sp.Symbol("u", positive=True)
    return sp.simplify(sp.expand_trig(e)) == 0 or sp.simplify(sp.expand_trig(e.subs(theta, 2 * u))) == 0


def ch_equal(p, q) -> bool:
    """Whether two elements of the algebra have the same coefficients."""
    return all(is_zero(a - b) for a, b in zip(p, q))


def exp_element() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``exp(S) = I + sin t/t S + (1 - cos t)/t**2 S**2`` (Rodrigues, :func:`~.so3.rodrigues_coefficients`)."""
    A, B = rodrigues_coefficients()
    return sp.Integer(1), A, B


# --- the Jacobians ------------------------------------------------------------------------------


def jacobian_regrouped_series() -> tuple[sp.Expr, sp.Expr]:
    """General terms of the coefficients of ``S`` and ``S**2`` in ``sum_n S**n/(n+1)!``:
    ``S**(2k+1)/(2k+2)!`` and ``S**(2k+2)/(2k+3)!`` with :func:`~.so3.power_general_terms`."""
    odd, even = power_general_terms()
    return odd / sp.factorial(2 * k + 2), even / sp.factorial(2 * k + 3)


@functools.cache
def jacobian_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """Identify the regrouped series in closed form: ``((1 - cos t)/t**2, (t - sin t)/t**3)``.

    The first is Rodrigues' ``B``: the S-coefficient of ``J_l`` is the S**2-coefficient of ``exp``."""
    a_term, b_term = jacobian_regrouped_series()
    a, b = (1 - sp.cos(theta)) / theta**2, (theta - sp.sin(theta)) / theta**3
    if not (sums_to(a_term, k, a) and sums_to(b_term, k, b)):
        raise AssertionError("regrouped series do not sum to the Jacobian's coefficients")
    return a, b


def left_element() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``J_l = I + a S + b S**2``."""
    a, b = jacobian_coefficients()
    return sp.Integer(1), a, b


def right_element() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``J_r(w) = J_l(-w)``: ``hat(-w) = -S`` and ``theta`` is unchanged, so ``I - a S + b S**2``."""
    one, a, b = left_element()
    return one, -a, b


def left_jacobian(w=W) -> sp.Matrix:
    return ch_matrix(left_element(), w)


def right_jacobian(w=W) -> sp.Matrix:
    return ch_matrix(right_element(), w)


def inverse_element(J) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Solve ``J X = I`` for ``X = I + x S + y S**2`` in the algebra and simplify."""
    x, y = sp.symbols("x y")
    c = ch_product(J, (sp.Integer(1), x, y))
    sol = sp.solve([c[1], c[2]], [x, y], dict=True)
    if len(sol) != 1 or sp.simplify(c[0] - 1) != 0:
        raise AssertionError("J X = I has no unique solution of the form I + x S + y S**2")
    return sp.Integer(1), sp.simplify(sol[0][x]), sp.simplify(sol[0][y])


@functools.cache
def inverse_coefficient() -> sp.Expr:
    """The ``S**2`` coefficient of ``J_l^-1 = I - S/2 + c S**2`` in closed form,
    ``c = (1 - (t/2) cot(t/2))/t**2``, checked against the solved one and against ``J_r``'s."""
    c = (1 - theta / 2 * sp.cot(theta / 2)) / theta**2
    for J, half in ((left_element(), -sp.Rational(1, 2)), (right_element(), sp.Rational(1, 2))):
        _, x, y = inverse_element(J)
        if not (sp.simplify(x - half) == 0 and ch_equal((y,), (c,))):
            raise AssertionError("the solved inverse is not I -+ S/2 + c S**2")
    return c


def left_inverse_element():
    return sp.Integer(1), -sp.Rational(1, 2), inverse_coefficient()


def right_inverse_element():
    return sp.Integer(1), sp.Rational(1, 2), inverse_coefficient()


def inverses_hold() -> bool:
    """``J J^-1 = J^-1 J = I`` for both Jacobians, symbolically (in the algebra)."""
    one = (sp.Integer(1), sp.Integer(0), sp.Integer(0))
    pairs = ((left_element(), left_inverse_element()), (right_element(), right_inverse_element()))
    return all(ch_equal(ch_product(J, X), one) and ch_equal(ch_product(X, J), one) for J, X in pairs)


def inverse_poles() -> sp.Set:
    """Where ``c`` has a pole for ``theta > 0``: the zeros of ``sin(theta/2)``, i.e. ``2 pi n``, n >= 1."""
    _, den = sp.fraction(sp.together(inverse_coefficient().rewrite(sp.sin)))
    zeros = sp.solveset(sp.sin(theta / 2), theta, sp.Interval.open(0, 8 * sp.pi))
    if not all(den.subs(theta, z) == 0 for z in zeros):
        raise AssertionError("the denominator does not vanish at the zeros of sin(theta/2)")
    return zeros


def left_is_exp_times_right() -> bool:
    """``J_l(w) = exp(S) J_r(w)``."""
    return ch_equal(ch_product(exp_element(), right_element()), left_element())


def jacobian_taylor(f: sp.Expr) -> sp.Expr:
    """The small-angle branch of a coefficient ``f(theta)``: its Taylor polynomial in ``t2 = theta**2``
    below :data:`SMALL_T2_CANCEL` (:func:`~.series.even_taylor`), in Horner form: its nine to eleven
    terms then cost one multiply-add each and no ``pow``."""
    return sp.horner(even_taylor(f, theta, t2, SMALL_T2_CANCEL), t2)


def perturbation_holds(jacobian=None) -> bool:
    """``d/de exp(w + e d)|_{e=0} = hat(J_l(w) d) exp(w)``: ``exp(w + d) = exp(J_l(w) d) exp(w) + O(|d|**2)``.

    Checked at ``w = theta e_z`` with a general ``d``: both sides are equivariant
    (``exp(Q w) = Q exp(w) Q^T`` and ``J_l(Q w) = Q J_l(w) Q^T`` for rotations ``Q``, since
    ``hat(Q w) = Q hat(w) Q^T``), so the identity at ``theta e_z`` is the identity at every ``w`` of norm ``theta``."""
    e = sp.Symbol("e", real=True)
    d = sp.symbols("d0 d1 d2", real=True)
    t = sp.Symbol("t", positive=True)
    A, B = rodrigues_coefficients()

    def rodrigues(v):
        n = sp.sqrt(sum(vi**2 for vi in v))
        S = hat(v)
        return sp.eye(3) + A.subs(theta, n) * S + B.subs(theta, n) * S**2

    w = (0, 0, t)
    moved = rodrigues([wi + e * di for wi, di in zip(w, d)])
    lhs = moved.diff(e).subs(e, 0)
    J = (jacobian or left_jacobian)(w).subs(theta, t)
    rhs = hat(J * sp.Matrix(d)) * rodrigues(w)
    return all(is_zero(x.subs(t, theta)) for x in lhs - rhs)


# --- kinematics ---------------------------------------------------------------------------------

tt = sp.Symbol("t", real=True)


def exp_of_scaled_element(s=tt) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``exp(s S)`` in the algebra: Rodrigues at angle ``s theta`` about the same axis."""
    A, B = rodrigues_coefficients()
    return sp.Integer(1), s * A.subs(theta, s * theta), s**2 * B.subs(theta, s * theta)


def spatial_kinematics_holds() -> bool:
    """``R(t) = exp(t S) R0`` solves ``R' = [w]x R`` (spatial angular velocity, constant ``w``):
    ``d/dt exp(t S) = S exp(t S)``.  So for constant ``w`` the exact solution is ``exp(t hat(w)) R0``."""
    E = exp_of_scaled_element()
    dE = tuple(sp.diff(c, tt) for c in E)
    return ch_equal(dE, ch_product((0, 1, 0), E))


def body_kinematics_holds() -> bool:
    """``R(t) = R0 exp(t S)`` solves ``R' = R [w]x`` (body angular velocity): ``exp(t S) S = d/dt exp(t S)``;
    and the two velocities are related by ``[R^T w]x = R^T [w]x R`` (checked for ``R`` = the Euler matrix)."""
    E = exp_of_scaled_element()
    dE = tuple(sp.diff(c, tt) for c in E)
    R = euler_matrix()
    adjoint = sp.simplify(R.T * hat(W) * R - hat(R.T * sp.Matrix(W)))
    return ch_equal(dE, ch_product(E, (0, 1, 0))) and adjoint == sp.zeros(3)


def quaternion_kinematics_holds() -> bool:
    """``q(t) = (cos(t theta/2), sin(t theta/2)/theta w)`` (the quaternion of ``exp(t S)``) solves
    ``q' = 1/2 q (x) (0, w)``, Hamilton product (:func:`~.quaternion.hamilton`); ``w`` is the body
    angular velocity, and ``q0 (x) q(t)`` solves it too (left multiplication commutes with d/dt)."""
    n = sp.sqrt(sum(wi**2 for wi in W))
    q = (sp.cos(tt * n / 2), *(sp.sin(tt * n / 2) / n * wi for wi in W))
    rhs = hamilton(q, (0, *W))
    return all(sp.simplify(sp.diff(qi, tt) - ri / 2) == 0 for qi, ri in zip(q, rhs))


@functools.cache
def euler_rates_matrix() -> sp.Matrix:
    """``E(alpha, beta, gamma)`` with ``w = E (alpha', beta', gamma')`` for ``R = Rz(gamma) Ry(beta) Rx(alpha)``
    and ``[w]x = R' R^T`` (spatial angular velocity), read off ``vee(R' R^T)`` and checked against
    the column form ``(Rz Ry e_x, Rz e_y, e_z)``."""
    rates = sp.symbols("alpha_dot beta_dot gamma_dot", real=True)
    f = [sp.Function(n)(tt) for n in ("a", "b", "g")]
    R = euler_matrix(*f)
    w = vee(R.diff(tt) * R.T)
    subs = {**{fi.diff(tt): ri for fi, ri in zip(f, rates)}, **dict(zip(f, ANGLES))}
    w = sp.simplify(w.subs(subs))
    E = w.jacobian(rates)
    ex, ey, ez = (sp.eye(3)[:, i] for i in range(3))
    cols = sp.Matrix.hstack(rot_z(gamma) * rot_y(beta) * ex, rot_z(gamma) * ey, ez)
    if sp.simplify(E - cols) != sp.zeros(3):
        raise AssertionError("vee(R' R^T) is not (Rz Ry e_x, Rz e_y, e_z) times the rates")
    return sp.simplify(E)


def euler_body_rates_matrix() -> sp.Matrix:
    """``E_b = R^T E`` with ``w_body = E_b (alpha', beta', gamma')``: ``(e_x, Rx^T e_y, Rx^T Ry^T e_z)``."""
    return sp.simplify(euler_matrix().T * euler_rates_matrix())


def euler_rates_singularity() -> tuple[sp.Expr, sp.Set]:
    """``det E = cos(beta)`` and the betas where it vanishes in ``[-pi, pi]``: gimbal lock, ``beta = +-pi/2``,
    where the rates cannot be recovered from ``w`` (:func:`euler_rates_inverse` has ``1/cos(beta)``)."""
    det = sp.simplify(euler_rates_matrix().det())
    return det, sp.solveset(det, beta, sp.Interval(-sp.pi, sp.pi))


def euler_rates_inverse() -> sp.Matrix:
    """``E^-1``: the rates from a spatial angular velocity, with ``1/cos(beta)`` in every entry that is not trivial."""
    return sp.simplify(euler_rates_matrix().inv())


# --- kernels ------------------------------------------------------------------------------------


def _half_angle_steps():
    """Steps binding ``t2 = |w|**2``, ``C = cos(t/2)`` and ``K = sin(t/2)/t`` exactly as ``exp_map``
    computes them (:func:`~.so3.half_angle_quaternion_steps`), without its quaternion vector."""
    steps, C, K, x = half_angle_quaternion_steps()
    return [s for s in steps if not (isinstance(s, Let) and s.target in x)], C, K


def _matrix_outputs(c0, c1, c2) -> tuple[sp.Expr, ...]:
    """Entries of ``c0 I + c1 S + c2 S**2``; ``S**2 = w w^T - t**2 I`` has diagonal ``-(w_j**2 + w_k**2)``
    (SymPy's ``hat(w)**2``), which never cancels."""
    return tuple(ch_matrix((c0, c1, c2)))


def _jacobian_kernel(name: str, sign: int) -> Kernel:
    steps, C, K = _half_angle_steps()
    a, b = sp.symbols("a b")
    _, b_closed = jacobian_coefficients()
    if not is_zero(half_angle_B() - 2 * (sp.sin(theta / 2) / theta) ** 2):
        raise AssertionError("(1 - cos t)/t**2 != 2 (sin(t/2)/t)**2")
    side = "J_l = I + a S + b S^2" if sign > 0 else "J_r = I - a S + b S^2"
    return Kernel(
        name=name,
        summary=f"{side}, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1).",
        inputs=(Input("w", (3,), W, (Finite(MAX_MAGNITUDE),)),),
        steps=(
            *steps,
            # (1 - cos t)/t^2 as the squared half-angle sinc: no cancellation.
            Let(a, 2 * K * K),
            # 2 K C = sin(t)/t; the difference cancels for small t: Taylor there.
            # each side guarded: the Taylor polynomial's t2**8 overflows on the untaken side from |w| ~ 1e38
            Branch((b,), t2 < SMALL_T2_CANCEL, (jacobian_taylor(b_closed),), ((1 - 2 * K * C) / t2,),
                   guard_then=((t2, sp.Integer(0)),), guard_else=((t2, sp.Integer(1)),)),
        ),
        outputs=(("J", (3, 3), _matrix_outputs(sp.Integer(1), sign * a, b)),),
    )


def _inverse_kernel(name: str, sign: int) -> Kernel:
    steps, C, K = _half_angle_steps()
    c = sp.Symbol("c")
    c_closed = inverse_coefficient()
    # (t/2) cot(t/2) = cos(t/2) / (2 sin(t/2)/t) = C/(2K)
    if not is_zero(c_closed - (1 - sp.cos(theta / 2) / (2 * sp.sin(theta / 2) / theta)) / theta**2):
        raise AssertionError("c != (1 - C/(2K))/t**2")
    side = "J_l^-1 = I - S/2 + c S^2" if sign < 0 else "J_r^-1 = I + S/2 + c S^2"
    return Kernel(
        name=name,
        summary=f"{side}, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi.",
        inputs=(Input("w", (3,), W, (Finite(MAX_MAGNITUDE), NormBelow(INVERSE_NORM_BOUND))),),
        steps=(
            *steps,
            # K > 0 on |w| < 2 pi (the rule); the difference 2K - C cancels for small t: Taylor there.
            Branch((c,), t2 < SMALL_T2_CANCEL, (jacobian_taylor(c_closed),), ((2 * K - C) / (2 * K * t2),),
                   guard_then=((t2, sp.Integer(0)),), guard_else=((t2, sp.Integer(1)),)),
        ),
        outputs=(("J", (3, 3), _matrix_outputs(sp.Integer(1), sign * sp.Rational(1, 2), c)),),
    )


@kernel_factory
def left_jacobian_kernel() -> Kernel:
    return _jacobian_kernel("left_jacobian", +1)


@kernel_factory
def right_jacobian_kernel() -> Kernel:
    return _jacobian_kernel("right_jacobian", -1)


@kernel_factory
def left_jacobian_inv_kernel() -> Kernel:
    return _inverse_kernel("left_jacobian_inv", -1)


@kernel_factory
def right_jacobian_inv_kernel() -> Kernel:
    return _inverse_kernel("right_jacobian_inv", +1)


@kernel_factory
def euler_rates_kernel() -> Kernel:
    return Kernel(
        name="euler_rates_matrix",
        summary="E with w = E (alpha', beta', gamma') for R = Rz(gamma) Ry(beta) Rx(alpha), [w]x = R' R^T; det E = cos(beta).",
        inputs=(Input("angles", (3,), ANGLES, (Finite(MAX_MAGNITUDE),)),),
        steps=(),
        outputs=(("E", (3, 3), tuple(euler_rates_matrix())),),
    )


KERNELS = (left_jacobian_kernel, right_jacobian_kernel, left_jacobian_inv_kernel, right_jacobian_inv_kernel, euler_rates_kernel)

