"""Euler angles as on the slides: ``R = Rz(gamma) Ry(beta) Rx(alpha)``, angles ``(alpha, beta, gamma)``.

Extraction takes ``beta = atan2(-R31, sqrt(R11**2 + R21**2))`` (never ``asin``) and
``gamma = atan2(R21, R11)``; ``alpha`` is then read from ``Rz(gamma)^T R = Ry(beta) Rx(alpha)``,
whose middle row is ``(0, cos alpha, -sin alpha)`` whatever ``beta`` is.  So at and near gimbal
lock, where ``gamma`` is ill-determined, ``alpha`` absorbs the error and the angles still recompose
``R`` to rounding.
"""
from __future__ import annotations

import sympy as sp

from ..spec import MAX_MAGNITUDE, Finite, IsRotation
from .kernel import Branch, Input, Kernel, Let, kernel_factory
from .so3 import R_SYMBOLS, Rm

alpha, beta, gamma = ANGLES = sp.symbols("alpha beta gamma", real=True)


def rot_x(a) -> sp.Matrix:
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def rot_y(b) -> sp.Matrix:
    return sp.Matrix([[sp.cos(b), 0, sp.sin(b)], [0, 1, 0], [-sp.sin(b), 0, sp.cos(b)]])


def rot_z(g) -> sp.Matrix:
    return sp.Matrix([[sp.cos(g), -sp.sin(g), 0], [sp.sin(g), sp.cos(g), 0], [0, 0, 1]])


def euler_matrix(a=alpha, b=beta, g=gamma) -> sp.Matrix:
    """``Rz(g) Ry(b) Rx(a)``."""
    return rot_z(g) * rot_y(b) * rot_x(a)


def slide_matrix(a=alpha, b=beta, g=gamma) -> sp.Matrix:
    """The 3x3 matrix as printed on the slides (c = cos, s = sin)."""
    ca, sa, cb, sb, cg, sg = sp.cos(a), sp.sin(a), sp.cos(b), sp.sin(b), sp.cos(g), sp.sin(g)
    return sp.Matrix(
        [
            [cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg],
            [cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg],
            [-sb, sa * cb, ca * cb],
        ]
    )


def product_equals_slide() -> bool:
    return sp.simplify(euler_matrix() - slide_matrix()) == sp.zeros(3)


def alpha_row() -> sp.Matrix:
    """Middle row of ``Rz(gamma)^T R`` for ``R = euler_matrix()``: ``(0, cos alpha, -sin alpha)``."""
    return sp.simplify((rot_z(gamma).T * euler_matrix())[1, :])


def gimbal_lock(sign: int) -> sp.Matrix:
    """``R`` at ``beta = sign * pi/2``: it depends on ``alpha - gamma`` (+) or ``alpha + gamma`` (-) only."""
    return sp.simplify(euler_matrix(alpha, sign * sp.pi / 2, gamma))


@kernel_factory
def to_matrix_kernel() -> Kernel:
    return Kernel(
        name="euler_to_matrix",
        summary="R = Rz(gamma) Ry(beta) Rx(alpha).",
        inputs=(Input("angles", (3,), ANGLES, (Finite(MAX_MAGNITUDE),)),),
        steps=(),
        outputs=(("R", (3, 3), tuple(euler_matrix())),),
    )


@kernel_factory
def from_matrix_kernel() -> Kernel:
    h, sg, cg = sp.symbols("h s_g c_g")
    r = Rm
    # alpha from the middle row of Rz(gamma)^T R = (0, cos a, -sin a), with (cg, sg) = (r00, r10)/h.
    row = (rot_z(gamma).T * r)[1, :].subs({sp.cos(gamma): cg, sp.sin(gamma): sg})
    return Kernel(
        name="matrix_to_euler",
        summary="(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2].",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=(
            Let(h, sp.sqrt(r[0, 0] ** 2 + r[1, 0] ** 2)),
            # h == 0 only at exact gimbal lock: choose gamma = 0 there.
            Branch((cg, sg), sp.Gt(h, 0), (r[0, 0] / h, r[1, 0] / h), (sp.Integer(1), sp.Integer(0)), guard_then=((h, sp.Integer(1)),)),
        ),
        outputs=(("angles", (3,), (sp.atan2(-row[2], row[1]), sp.atan2(-r[2, 0], h), sp.atan2(sg, cg))),),
    )


def _elementary(axis: str, rot) -> Kernel:
    a = sp.Symbol("a", real=True)
    return Kernel(
        name=f"rot_{axis}",
        summary=f"The elementary rotation R{axis}(a) about {axis.upper()}.",
        inputs=(Input("angle", (), (a,), (Finite(MAX_MAGNITUDE),)),),
        steps=(),
        outputs=(("R", (3, 3), tuple(rot(a))),),
    )


@kernel_factory
def rot_x_kernel() -> Kernel:
    return _elementary("x", rot_x)


@kernel_factory
def rot_y_kernel() -> Kernel:
    return _elementary("y", rot_y)


@kernel_factory
def rot_z_kernel() -> Kernel:
    return _elementary("z", rot_z)


KERNELS = (rot_x_kernel, rot_y_kernel, rot_z_kernel, to_matrix_kernel, from_matrix_kernel)
