"""Axis–angle: ``R = cos(t) I + sin(t) [v]x + (1 - cos(t)) v v^T`` for a unit axis ``v``.

The slides write the matrix out entry by entry; :func:`slide_matrix` is that matrix and
:func:`equals_rodrigues` proves it, and the outer-product form, equal to Rodrigues' formula with
``S = t [v]x``.  Back from ``R``: ``R - R^T = 2 sin(t) [v]x`` gives the axis except near
``t = pi``, where the symmetric part ``(R + R^T)/2 - cos(t) I = (1 - cos t) v v^T`` does.
"""
from __future__ import annotations

import sympy as sp

from ..spec import MAX_MAGNITUDE, Finite, IsRotation, NonZero
from .kernel import Branch, Input, Kernel, Let, Maximum, kernel_factory
from .so3 import (
    NEAR_PI_COS,
    R_SYMBOLS,
    _near_pi_axis_steps,
    antisymmetric_part,
    cos_from_trace,
    half_angle_B,
    hat,
    quaternion_matrix_steps,
    rodrigues_from_series,
    theta,
)

u0, u1, u2 = U = sp.symbols("u0 u1 u2", real=True)
v0, v1, v2 = V = sp.symbols("v0 v1 v2", real=True)
t = sp.Symbol("t", real=True)  # the angle


def outer_form(v=V, t=theta) -> sp.Matrix:
    """``cos t I + sin t [v]x + (1 - cos t) v v^T``."""
    v = sp.Matrix(v)
    return sp.cos(t) * sp.eye(3) + sp.sin(t) * hat(v) + (1 - sp.cos(t)) * v * v.T


def slide_matrix(v=V, t=theta) -> sp.Matrix:
    """The explicit matrix of the slides, written with the unit axis ``v`` and ``C = 1 - cos t``."""
    x, y, z = v
    c, s = sp.cos(t), sp.sin(t)
    C = 1 - c
    return sp.Matrix(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


def unit_axis_substitution(v=V):
    """``v0**2 -> 1 - v1**2 - v2**2``: how ``|v| = 1`` enters a symbolic comparison."""
    return {v[0] ** 2: 1 - v[1] ** 2 - v[2] ** 2}


def equals_rodrigues(v=V) -> bool:
    """Outer-product form == slide matrix == Rodrigues ``exp(t [v]x)`` for ``|v| = 1``."""
    rod = rodrigues_from_series([theta * vi for vi in v]).subs(sp.sqrt(theta**2 * (v[0] ** 2 + v[1] ** 2 + v[2] ** 2)), theta)
    one = unit_axis_substitution(v)

    def zero(M):
        return sp.simplify(sp.expand(M).subs(one)) == sp.zeros(3)

    return zero(outer_form(v) - slide_matrix(v)) and zero(outer_form(v) - rod)


def antisymmetric_identity(v=V) -> sp.Matrix:
    """``R - R^T - 2 sin(t) [v]x`` for the outer-product ``R``: identically zero."""
    R = outer_form(v)
    return sp.simplify(R - R.T - 2 * sp.sin(theta) * hat(v))


def half_angle_coefficients(t=t):
    """``(cos t, sin t, 1 - cos t)`` in the sine ``S`` and cosine ``C`` of ``t/2``:
    ``(1 - 2 S**2, 2 S C, 2 S**2)``, each identity checked.

    ``1 - cos t = 2 S**2`` is free of cancellation at small ``t``; and one argument, ``t/2``, for
    both libm calls is what makes the batch kernel fast (see :mod:`rotations.codegen.emit`)."""
    S, C = sp.sin(t / 2), sp.cos(t / 2)
    B = half_angle_B().subs(theta, t)  # (1 - cos t)/t**2
    h = sp.simplify(t**2 * B)
    forms = (1 - h, 2 * S * C, h)
    x = sp.Symbol("x", real=True)  # t = 2x: expand_trig writes cos(2x), sin(2x) in cos(x), sin(x)
    for direct, half in zip((sp.cos(t), sp.sin(t), 1 - sp.cos(t)), forms):
        assert sp.simplify(sp.expand_trig((direct - half).subs(t, 2 * x))) == 0
    return forms


@kernel_factory
def to_matrix_kernel() -> Kernel:
    m, g, sh, ch = sp.symbols("m g sh ch")
    uh = sp.symbols("uh0 uh1 uh2")
    x = sp.symbols("x0 x1 x2")
    n = sp.Symbol("n")
    msteps, R = quaternion_matrix_steps(ch, x)
    return Kernel(
        name="axis_angle_to_matrix",
        summary="R(q) of the unit quaternion q = (cos(t/2), sin(t/2) v), v = axis/|axis|.",
        inputs=(Input("axis", (3,), U, (Finite(), NonZero())), Input("angle", (), (t,), (Finite(MAX_MAGNITUDE),))),
        steps=(
            # Scale by the largest component first, so |axis| neither overflows nor underflows.
            Let(m, Maximum(Maximum(sp.Abs(u0), sp.Abs(u1)), sp.Abs(u2))),
            *(Let(a, b / m) for a, b in zip(uh, U)),
            # |uh| >= 1: no guard needed; x = sin(t/2) uh / |uh|.
            Let(n, sp.sqrt(sum(a * a for a in uh))),
            Let(sh, sp.sin(t / 2)),
            Let(ch, sp.cos(t / 2)),
            Let(g, sh / n),
            *(Let(xi, g * a) for xi, a in zip(x, uh)),
            # The same matrix as cos t I + sin t [v]x + (1 - cos t) v v^T (quaternion_matrix_holds),
            # with the homogeneous diagonal, which keeps its accuracy near t = pi.
            *msteps,
        ),
        outputs=(("R", (3, 3), R),),
    )


@kernel_factory
def from_matrix_kernel() -> Kernel:
    a_syms = sp.symbols("a0 a1 a2")
    c, m, sh, s, th = sp.symbols("c m s_hat s theta_")
    ax = sp.symbols("e0 e1 e2")
    pi_steps, axis_pi, nrm = _near_pi_axis_steps(a_syms, c)
    # UnevaluatedExpr keeps (a/m)**2 from being rewritten as a**2/m**2, which would underflow.
    scaled = [sp.UnevaluatedExpr(ai / m) for ai in a_syms]
    return Kernel(
        name="matrix_to_axis_angle",
        summary="Unit axis from vee(R - R^T) (from the symmetric part near pi) and t = atan2(|vee|/2, (tr R - 1)/2).",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=(
            *(Let(ai, ei) for ai, ei in zip(a_syms, antisymmetric_part())),
            Let(c, cos_from_trace()),
            Let(m, Maximum(Maximum(sp.Abs(a_syms[0]), sp.Abs(a_syms[1])), sp.Abs(a_syms[2]))),
            # At the identity (m == 0) every axis is right; report e_x.
            Branch(
                (*ax, s),
                sp.Gt(m, 0),
                (*(e / sp.sqrt(sum(x**2 for x in scaled)) for e in scaled), m * sp.sqrt(sum(x**2 for x in scaled))),
                (sp.Integer(1), sp.Integer(0), sp.Integer(0), sp.Integer(0)),
                guard_then=((m, sp.Integer(1)), (a_syms[0], sp.Integer(1))),  # a = (1, 0, 0) where a = 0
            ),
            Let(th, sp.atan2(s, c)),
            *pi_steps,
            Branch(V, c < NEAR_PI_COS, axis_pi, ax, guard_then=((nrm, sp.Integer(1)),)),
        ),
        outputs=(("axis", (3,), V), ("angle", (), (th,))),
    )


KERNELS = (to_matrix_kernel, from_matrix_kernel)
