"""Unit quaternions ``q = (w, x, y, z)`` (scalar first): Hamilton product, ``q v q*``, conversions.

``quat_matrix`` is read off ``q (0, v) q*`` computed with :class:`sympy.algebras.Quaternion`,
written homogeneously (divided by ``|q|^2``) so that any non-zero ``q`` maps to a rotation.  The
way back uses the symmetric 4x4 matrix ``K(R) = 4 q q^T``: its largest diagonal entry gives the
best-conditioned column, which normalised is ``q`` (largest-pivot extraction).
"""
from __future__ import annotations

import sympy as sp
from sympy.algebras.quaternion import Quaternion

from ..spec import MAX_MAGNITUDE, Finite, IsRotation, NonZero, Rescaled
from .kernel import Branch, CopySign1, Input, Kernel, Let, Pivot, kernel_factory
from .series import even_taylor
from .so3 import R_SYMBOLS, SMALL_T2, Rm, W, t2, theta

Q = sp.symbols("qw qx qy qz", real=True)
P = sp.symbols("pw px py pz", real=True)
X = sp.symbols("x0 x1 x2", real=True)


def hamilton(p=P, q=Q) -> tuple[sp.Expr, ...]:
    """Components of the Hamilton product ``p q``."""
    r = Quaternion(*p) * Quaternion(*q)
    return tuple(sp.expand(c) for c in (r.a, r.b, r.c, r.d))


def rotate(q=Q, x=X) -> sp.Matrix:
    """The vector part of ``q (0, x) q*`` — quadratic in ``q``, linear in ``x``."""
    qq = Quaternion(*q)
    r = qq * Quaternion(0, *x) * qq.conjugate()
    return sp.expand(sp.Matrix([r.b, r.c, r.d]))


def quat_matrix(q=Q) -> sp.Matrix:
    """``R(q)`` with ``R x = q x q* / |q|^2``: the Jacobian of :func:`rotate`, made homogeneous."""
    M = rotate(q, X).jacobian(X)
    n2 = sum(c**2 for c in q)
    return M / n2


def K_matrix(R: sp.Matrix = Rm) -> sp.Matrix:
    """Symmetric 4x4 ``K`` with ``K(R(q)) = 4 q q^T`` for unit ``q``."""
    t = R.trace()
    return sp.Matrix(
        [
            [1 + t, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]],
            [R[2, 1] - R[1, 2], 1 + 2 * R[0, 0] - t, R[0, 1] + R[1, 0], R[0, 2] + R[2, 0]],
            [R[0, 2] - R[2, 0], R[0, 1] + R[1, 0], 1 + 2 * R[1, 1] - t, R[1, 2] + R[2, 1]],
            [R[1, 0] - R[0, 1], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1], 1 + 2 * R[2, 2] - t],
        ]
    )


def K_identity_holds() -> bool:
    """``K(R(q)) - 4 q q^T == 0`` on the unit sphere."""
    q = sp.Matrix(Q)
    unit = {Q[0] ** 2: 1 - Q[1] ** 2 - Q[2] ** 2 - Q[3] ** 2}
    R = sp.expand(rotate(Q, X).jacobian(X))  # R(q) for unit q
    D = sp.expand(K_matrix(R) - 4 * q * q.T)
    return sp.simplify(D.subs(unit)) == sp.zeros(4)


@kernel_factory
def multiply_kernel() -> Kernel:
    return Kernel(
        name="quat_multiply",
        summary="Hamilton product p q (scalar first).",
        inputs=(Input("p", (4,), P, (Finite(MAX_MAGNITUDE), NonZero())), Input("q", (4,), Q, (Finite(MAX_MAGNITUDE), NonZero()))),
        steps=(),
        outputs=(("r", (4,), hamilton()),),
    )


@kernel_factory
def to_matrix_kernel() -> Kernel:
    n2 = sp.Symbol("n2")
    M = rotate(Q, X).jacobian(X)
    return Kernel(
        name="quat_to_matrix",
        summary="R(q) = (q x q*) / |q|^2 as a matrix.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=(Let(n2, 1 / sum(c**2 for c in Q)),),
        outputs=(("R", (3, 3), tuple(n2 * e for e in M)),),
    )


@kernel_factory
def from_matrix_kernel() -> Kernel:
    K = K_matrix()
    col = sp.symbols("k0 k1 k2 k3")
    nrm = sp.Symbol("k_norm")
    return Kernel(
        name="matrix_to_quat",
        summary="q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=(
            Pivot(col, tuple(K[j, j] for j in range(4)), tuple(tuple(K[i, j] for i in range(4)) for j in range(4))),
            Let(nrm, CopySign1(col[0]) / sp.sqrt(sum(c**2 for c in col))),
        ),
        outputs=(("q", (4,), tuple(nrm * c for c in col)),),
    )


@kernel_factory
def from_rotvec_kernel() -> Kernel:
    """``q = (cos(t/2), sin(t/2)/t w)``, sign flipped so that ``w >= 0``."""
    A, sg = sp.symbols("A sg")
    half_sinc = sp.sin(theta / 2) / theta
    small = even_taylor(half_sinc, theta, t2, SMALL_T2)
    th = sp.sqrt(t2)
    return Kernel(
        name="rotvec_to_quat",
        summary="q = (cos(t/2), sin(t/2)/t w), t = |w|, with w >= 0.",
        inputs=(Input("w", (3,), W, (Finite(MAX_MAGNITUDE),)),),
        steps=(
            Let(t2, sum(c**2 for c in W)),
            Branch((A,), t2 < SMALL_T2, (small,), (half_sinc.subs(theta, th),), guard_else=((t2, sp.Integer(1)),)),
            Let(sg, CopySign1(sp.cos(th / 2))),
        ),
        outputs=(("q", (4,), (sg * sp.cos(th / 2), *(sg * A * c for c in W))),),
    )


@kernel_factory
def to_rotvec_kernel() -> Kernel:
    """``w = 2 atan2(|v|, |q_w|) / |v| * sign(q_w) v``: the rotation vector with ``|w| <= pi``."""
    sg, s, n, phi, p2, kk = sp.symbols("sg s n phi p2 k")
    small = even_taylor(theta / sp.sin(theta), theta, t2, SMALL_T2).subs(t2, p2)
    return Kernel(
        name="quat_to_rotvec",
        summary="w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=(
            Let(sg, CopySign1(Q[0])),
            Let(s, sp.sqrt(Q[1] ** 2 + Q[2] ** 2 + Q[3] ** 2)),
            Let(phi, sp.atan2(s, sp.Abs(Q[0]))),
            Let(p2, phi**2),
            # phi/sin(phi) = phi |q| / s, so for small phi: 2 phi / s = 2 (phi / sin phi) / |q|.
            Branch(
                (kk,), p2 < SMALL_T2, (2 * small / sp.sqrt(Q[0] ** 2 + s**2),), (2 * phi / s,), guard_else=((s, sp.Integer(1)),)
            ),
        ),
        outputs=(("w", (3,), tuple(sg * kk * c for c in Q[1:])),),
    )


KERNELS = (multiply_kernel, to_matrix_kernel, from_matrix_kernel, from_rotvec_kernel, to_rotvec_kernel)
