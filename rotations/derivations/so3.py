"""SO(3): hat/vee, Cayley–Hamilton, Rodrigues' formula, and the exp and log maps.

Rodrigues' formula is the *result* of :func:`rodrigues_from_series`: SymPy computes the
characteristic polynomial of ``hat(w)``, reduces every power of ``S`` to ``S`` and ``S**2`` and
identifies the two regrouped coefficient series by their general terms.
"""
from __future__ import annotations

import sympy as sp

from ..spec import MAX_MAGNITUDE, Finite, IsRotation
from .kernel import Branch, CopySign1, Input, Kernel, Let, Pivot, kernel_factory
from .series import even_taylor, sums_to

w0, w1, w2 = W = sp.symbols("w0 w1 w2", real=True)
theta = sp.Symbol("theta", nonnegative=True)
t2 = sp.Symbol("t2", nonnegative=True)  # theta**2
lam = sp.Symbol("lambda")
k = sp.Symbol("k", integer=True, nonnegative=True)
R_SYMBOLS = sp.symbols("r00 r01 r02 r10 r11 r12 r20 r21 r22", real=True)
Rm = sp.Matrix(3, 3, R_SYMBOLS)

#: Below these squared arguments the exact coefficient is replaced by its Taylor polynomial.
SMALL_T2 = sp.Rational(1, 10**8)
#: Below this cosine the log map takes its axis from the symmetric part: it balances the
#: antisymmetric branch's error factor ``1/sin(theta)`` against the pivoted symmetric branch's
#: ``sqrt(3)/(1 - cos(theta))`` (the pivot column has norm at least ``(1 - cos theta)/sqrt(3)``);
#: both are ``2/sqrt(3)`` at ``theta = 2*pi/3``.
NEAR_PI_COS = sp.Rational(-1, 2)


def hat(w) -> sp.Matrix:
    """The skew-symmetric matrix ``[w]x`` with ``hat(w) * v == w.cross(v)``."""
    a, b, c = w
    return sp.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])


def vee(S: sp.Matrix) -> sp.Matrix:
    """Inverse of :func:`hat`: the vector of a skew-symmetric matrix."""
    return sp.Matrix([S[2, 1], S[0, 2], S[1, 0]])


def characteristic_polynomial(w=W) -> sp.Poly:
    """``det(lambda*I - hat(w))``; it equals ``lambda**3 + theta**2 * lambda``."""
    return sp.Matrix(hat(w)).charpoly(lam)


def cayley_hamilton(w=W) -> sp.Matrix:
    """``S**3 + (w.w) S``, which Cayley–Hamilton says is the zero matrix."""
    S = hat(w)
    p = characteristic_polynomial(w)
    coeffs = p.all_coeffs()  # [1, 0, w.w, 0]
    return sp.expand(sum((c * S ** (3 - i) for i, c in enumerate(coeffs[:-1])), sp.zeros(3)) + coeffs[-1] * sp.eye(3))


def power_coefficients(n: int) -> tuple[sp.Expr, sp.Expr]:
    """``(a_n, b_n)`` with ``S**n = a_n S + b_n S**2`` for ``n >= 1``, from ``S**3 = -theta**2 S``."""
    a, b = sp.Integer(1), sp.Integer(0)
    for _ in range(n - 1):
        # S^(m+1) = a S^2 + b S^3 = -theta^2 b S + a S^2
        a, b = -(theta**2) * b, a
    return sp.expand(a), sp.expand(b)


def power_general_terms() -> tuple[sp.Expr, sp.Expr]:
    """General terms: ``S**(2k+1) = odd(k) S`` and ``S**(2k+2) = even(k) S**2``."""
    return (-1) ** k * theta ** (2 * k), (-1) ** k * theta ** (2 * k)


def power_general_terms_hold() -> bool:
    """Induction on k: the general terms satisfy the recurrence of :func:`power_coefficients`."""
    odd, even = power_general_terms()
    base = odd.subs(k, 0) == 1 and even.subs(k, 0) == 1
    step = sp.simplify(odd.subs(k, k + 1) + theta**2 * odd) == 0 and sp.simplify(even.subs(k, k + 1) + theta**2 * even) == 0
    return bool(base and step)


def regrouped_series() -> tuple[sp.Expr, sp.Expr]:
    """General terms of the coefficients of ``S`` and ``S**2`` in ``sum S**n / n!``."""
    odd, even = power_general_terms()
    return odd / sp.factorial(2 * k + 1), even / sp.factorial(2 * k + 2)


def rodrigues_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """Identify the regrouped series in closed form: ``(sin t / t, (1 - cos t) / t**2)``."""
    A_term, B_term = regrouped_series()
    A, B = sp.sin(theta) / theta, (1 - sp.cos(theta)) / theta**2
    if not (sums_to(A_term, k, A) and sums_to(B_term, k, B)):
        raise AssertionError("regrouped series do not sum to Rodrigues' coefficients")
    return A, B


def rodrigues_from_series(w=W) -> sp.Matrix:
    """``exp(hat(w)) = I + A S + B S**2`` with the identified coefficients, ``theta = |w|``."""
    A, B = rodrigues_coefficients()
    S = hat(w)
    return sp.eye(3) + A * S + B * S**2


def half_angle_B() -> sp.Expr:
    """``(1 - cos t)/t**2`` rewritten as ``(sin(t/2)/(t/2))**2 / 2``: no cancellation for small t."""
    _, B = rodrigues_coefficients()
    half = (sp.sin(theta / 2) / (theta / 2)) ** 2 / 2
    assert sp.simplify(sp.expand_trig(B - half)) == 0 or sp.simplify((B - half).rewrite(sp.exp)) == 0
    return half


def half_angle_A() -> sp.Expr:
    """``sin(t)/t`` rewritten as ``sin(t/2)/(t/2) * cos(t/2)``: with :func:`half_angle_B`, both
    coefficients need the sine and cosine of one argument, ``t/2`` (two libm calls that share
    their range reduction branch, where ``sin t`` and ``sin(t/2)`` would not)."""
    A, _ = rodrigues_coefficients()
    half = sp.sin(theta / 2) / (theta / 2) * sp.cos(theta / 2)
    assert sp.simplify(sp.expand_trig(sp.expand_trig(A - half))) == 0
    return half


def _in_t2(expr: sp.Expr) -> sp.Expr:
    return expr.subs(theta, sp.sqrt(t2))


@kernel_factory
def exp_kernel() -> Kernel:
    A, B = half_angle_A(), half_angle_B()
    a, b = sp.symbols("A B")
    small_A = even_taylor(A, theta, t2, SMALL_T2)
    small_B = even_taylor(B, theta, t2, SMALL_T2)
    S = hat(W)
    R = sp.eye(3) + a * S + b * S**2
    return Kernel(
        name="exp_map",
        summary="Rodrigues: R = I + A(t) S + B(t) S^2, S = hat(w), t = |w|.",
        inputs=(Input("w", (3,), W, (Finite(MAX_MAGNITUDE),)),),
        steps=(
            Let(t2, w0**2 + w1**2 + w2**2),
            Branch((a, b), t2 < SMALL_T2, (small_A, small_B), (_in_t2(A), _in_t2(B)), guard_else=((t2, sp.Integer(1)),)),
        ),
        outputs=(("R", (3, 3), tuple(R)),),
    )


def antisymmetric_part(R: sp.Matrix = Rm) -> sp.Matrix:
    """``vee(R - R^T) / 2``, which is ``sin(theta) v`` for a rotation about unit ``v``."""
    return vee(R - R.T) / 2


def cos_from_trace(R: sp.Matrix = Rm) -> sp.Expr:
    """``(tr R - 1) / 2 = cos(theta)``."""
    return (R.trace() - 1) / 2


def symmetric_part(R: sp.Matrix, c) -> sp.Matrix:
    """``(R + R^T)/2 - cos(theta) I = (1 - cos(theta)) v v^T``: the axis near ``theta = pi``."""
    return (R + R.T) / 2 - c * sp.eye(3)


def _near_pi_axis_steps(a_syms, c) -> tuple[list, tuple, sp.Symbol]:
    """Steps choosing the largest diagonal of the symmetric part; returns (steps, unit-axis exprs, the
    pivot column's norm symbol, which the caller guards)."""
    Bs = symmetric_part(Rm, c)
    p = sp.symbols("p0 p1 p2")
    pa, nrm = sp.symbols("p_a p_norm")
    steps = [
        Pivot(
            (*p, pa),
            (Bs[0, 0], Bs[1, 1], Bs[2, 2]),
            tuple((Bs[0, j], Bs[1, j], Bs[2, j], a_syms[j]) for j in range(3)),
        ),
        Let(nrm, sp.sqrt(p[0] ** 2 + p[1] ** 2 + p[2] ** 2)),
    ]
    axis = tuple(CopySign1(pa) * pi / nrm for pi in p)
    return steps, axis, nrm


@kernel_factory
def log_kernel() -> Kernel:
    a_syms = sp.symbols("a0 a1 a2")
    c, s, th, kk = sp.symbols("c s theta_ k")
    a_expr = antisymmetric_part()
    small_k = even_taylor(theta / sp.sin(theta), theta, t2, SMALL_T2)
    pi_steps, axis, nrm = _near_pi_axis_steps(a_syms, c)
    w = sp.symbols("w0 w1 w2")
    return Kernel(
        name="log_map",
        summary="w = theta/sin(theta) * vee(R - R^T)/2; near pi the axis comes from (R + R^T)/2 - cos(theta) I.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=(
            *(Let(ai, ei) for ai, ei in zip(a_syms, a_expr)),
            Let(c, cos_from_trace()),
            Let(s, sp.sqrt(sum(ai**2 for ai in a_syms))),
            Let(th, sp.atan2(s, c)),
            Let(t2, th**2),
            # k = theta/sin(theta) is used only off the near-pi branch; guard s = 0 at theta = pi too.
            Branch((kk,), sp.Or(t2 < SMALL_T2, c < NEAR_PI_COS), (small_k,), (th / s,), guard_else=((s, sp.Integer(1)),)),
            *pi_steps,
            Branch(w, c < NEAR_PI_COS, tuple(th * ax for ax in axis), tuple(kk * ai for ai in a_syms), guard_then=((nrm, sp.Integer(1)),)),
        ),
        outputs=(("w", (3,), w),),
    )


@kernel_factory
def residual_kernel() -> Kernel:
    """Frobenius norm of ``R R^T - I`` and ``det R``: what :func:`rotations.is_rotation` tests."""
    E = Rm * Rm.T - sp.eye(3)
    err = sp.sqrt(sum(E[i, j] ** 2 for i in range(3) for j in range(3)))
    return Kernel(
        name="rotation_residual",
        summary="(|R R^T - I|_F, det R)",
        inputs=(Input("R", (3, 3), R_SYMBOLS),),
        steps=(),
        outputs=(("err", (), (err,)), ("det", (), (Rm.det(),))),
    )


@kernel_factory
def hat_kernel() -> Kernel:
    return Kernel(
        name="hat",
        summary="[w]x, the skew-symmetric matrix with hat(w) v = w x v.",
        inputs=(Input("w", (3,), W),),
        steps=(),
        outputs=(("S", (3, 3), tuple(hat(W))),),
    )


KERNELS = (hat_kernel, exp_kernel, log_kernel, residual_kernel)
