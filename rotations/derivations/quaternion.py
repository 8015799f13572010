"""Unit quaternions ``q = (w, x, y, z)`` (scalar first): Hamilton product, ``q v q*``, conversions.

``quat_matrix`` is read off ``q (0, v) q*`` computed with :class:`sympy.algebras.Quaternion`,
written homogeneously (divided by ``|q|^2``) so that any non-zero ``q`` maps to a rotation.  The
way back uses the symmetric 4x4 matrix ``K(R) = 4 q q^T``: its largest diagonal entry gives the
best-conditioned column, which normalised is ``q`` (largest-pivot extraction).

Modified Rodrigues parameters are the stereographic projection of the unit sphere from ``-1``:
``p = v / (1 + w)`` (:func:`mrp_of`), ``|p| = tan(t/4)``, and back ``q = (1 - |p|^2, 2 p) / (1 + |p|^2)``
(:func:`quat_of_mrp`).  ``q`` and ``-q`` project to ``p`` and its *shadow* ``-p / |p|^2``; choosing
``w >= 0`` gives ``|p| <= 1`` (angle at most pi), as scipy does.
"""
from __future__ import annotations

import sympy as sp
from sympy.algebras.quaternion import Quaternion

from ..spec import MAX_MAGNITUDE, ROTVEC_MAGNITUDE, ROTVEC_REASON, Finite, IsRotation, NonZero, Rescaled
from .eft import angle_times_unit_steps, clamp_to_pi_steps, dot_steps, exact_sum, sqrt_dd, sum_of_squares, two_prod, two_sum
from .kernel import Branch, CopySign1, Input, Kernel, Let, Pivot, kernel_factory
from .series import even_taylor
from .so3 import R_SYMBOLS, SMALL_T2, Rm, W, half_angle_quaternion_steps, t2, theta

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


def _signed_products(component: sp.Expr):
    """``(sign, p_i, q_j)`` for each term ``+-p_i q_j`` of a Hamilton product component, in p's order."""
    out = []
    for term in sp.Add.make_args(component):
        coeff, rest = term.as_coeff_Mul()
        a, b = sorted(rest.args, key=lambda x: (str(x)[0] != "p", str(x)))
        out.append((int(coeff), a, b))
    return sorted(out, key=lambda t: (P.index(t[1]), Q.index(t[2])))


@kernel_factory
def multiply_kernel() -> Kernel:
    r = sp.symbols("r0 r1 r2 r3")
    return Kernel(
        name="quat_multiply",
        summary="Hamilton product p q (scalar first), each component a compensated dot product (one rounding).",
        inputs=(Input("p", (4,), P, (Finite(MAX_MAGNITUDE), NonZero())), Input("q", (4,), Q, (Finite(MAX_MAGNITUDE), NonZero()))),
        steps=tuple(st for i, comp in enumerate(hamilton()) for st in dot_steps(_signed_products(comp), r[i], f"h{i}")),
        outputs=(("r", (4,), r),),
    )


def matrix_steps(q=Q) -> tuple[tuple, tuple]:
    """Steps and the nine entries of ``R(q) = (q x q*) / |q|^2``: the quadratic forms of
    :func:`rotate`'s Jacobian times ``f = 1/|q|^2``, ``|q|^2`` in double-double.
    ``f = 1/(n2 + n2_lo) = (1/n2)(1 - n2_lo/n2)`` to first order, rounded once; nine products (nine
    divisions would round once less but cost twice the time)."""
    M = rotate(q, X).jacobian(X)
    sq, (n2, n2l) = sum_of_squares(q, "n")
    inv, f = sp.symbols("n_inv f")
    return (*sq, Let(inv, 1 / n2), Let(f, inv - inv * (n2l / n2))), tuple(f * mi for mi in M)


@kernel_factory
def to_matrix_kernel() -> Kernel:
    steps, entries = matrix_steps(Q)
    return Kernel(
        name="quat_to_matrix",
        summary="R(q) = (q x q*) / |q|^2 as a matrix, |q|^2 in double-double.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=steps,
        outputs=(("R", (3, 3), entries),),
    )


@kernel_factory
def from_matrix_kernel() -> Kernel:
    K = K_matrix()
    # Every entry of K as a double-double hi + lo: its sum of 2 or 4 entries of R rounded nowhere.
    steps, hl = [], {}
    for i in range(4):
        for j in range(i, 4):
            st, pair = exact_sum(_entry_terms(K[i, j]), f"K{i}{j}")
            steps += st
            hl[(i, j)] = hl[(j, i)] = pair
    hi, lo = sp.symbols("k0 k1 k2 k3"), sp.symbols("l0 l1 l2 l3")
    col = [x for pair in zip(hi, lo) for x in pair]
    steps.append(Pivot(tuple(col), tuple(hl[(j, j)][0] for j in range(4)), tuple(tuple(x for i in range(4) for x in hl[(i, j)]) for j in range(4))))
    # |K[:, j]| = n + n_lo; q_i = sg (hi_i + lo_i) / (n + n_lo) with one rounding.
    sq, (N, Nl) = sum_of_squares(hi, "kn")
    cross, Nl2 = sp.Symbol("kn_cross"), sp.Symbol("kn_lo2")
    rt, (n, nl) = sqrt_dd(N, Nl2, "kr")
    sg = sp.Symbol("sg")
    steps += [*sq, Let(cross, 2 * sum(h * lw for h, lw in zip(hi, lo))), Let(Nl2, Nl + cross), *rt, Let(sg, CopySign1(hi[0]))]
    q = sp.symbols("q0 q1 q2 q3")
    for i in range(4):
        e, r1, r2, r3, r4 = sp.symbols(f"e{i} r{i}_1 r{i}_2 r{i}_3 r{i}_4")
        dt, (d, de) = two_prod(e, n, f"kd{i}")
        steps += [Let(e, hi[i] / n), *dt, Let(r1, hi[i] - d), Let(r2, r1 - de), Let(r3, r2 + lo[i]), Let(r4, r3 - e * nl), Let(q[i], sg * (e + r4 / n))]
    return Kernel(
        name="matrix_to_quat",
        summary="q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0; K and the norm in double-double, one rounding.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=tuple(steps),
        outputs=(("q", (4,), q),),
    )


def _entry_terms(entry: sp.Expr):
    """The signed terms (``+-r_ij`` and the constant) of an entry of K, the constant first."""
    terms = list(sp.Add.make_args(sp.expand(entry)))
    terms.sort(key=lambda t: (not t.is_number, str(t)))
    assert sp.expand(sum(terms) - entry) == 0
    return terms


@kernel_factory
def from_rotvec_kernel() -> Kernel:
    """``q = (cos(t/2), sin(t/2)/t w)``, sign flipped so that ``w >= 0``; ``t = |w|`` as a
    double-double (:func:`~rotations.derivations.so3.half_angle_quaternion_steps`, shared with exp)."""
    sg = sp.Symbol("sg")
    steps, C, _, x = half_angle_quaternion_steps(W)
    return Kernel(
        name="rotvec_to_quat",
        summary="q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double, with w >= 0.",
        inputs=(Input("w", (3,), W, (Finite(ROTVEC_MAGNITUDE, ROTVEC_REASON),)),),
        steps=(*steps, Let(sg, CopySign1(C))),
        outputs=(("q", (4,), (sg * C, *(sg * xi for xi in x))),),
    )


@kernel_factory
def to_rotvec_kernel() -> Kernel:
    """``w = 2 atan2(|v|, |q_w|) / |v| * sign(q_w) v``: the rotation vector with ``|w| <= pi``."""
    sg, s, n, phi, phi1, p2, kk, S2g, S2lg, sl, se, sle = sp.symbols("sg s n phi phi1 p2 k s2_g s2_lg s_lo s_e s_elo")
    phi2, phi2l = sp.symbols("phi2 phi2_lo")
    small = even_taylor(theta / sp.sin(theta), theta, t2, SMALL_T2).subs(t2, p2)
    sq, (S2, S2l) = sum_of_squares(Q[1:], "n")
    rt, (s, sl) = sqrt_dd(S2g, S2lg, "s")
    w_raw, w, w_big = sp.symbols("u0 u1 u2"), sp.symbols("w0 w1 w2"), sp.symbols("wb0 wb1 wb2")
    return Kernel(
        name="quat_to_rotvec",
        summary="w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v, |v| in double-double, |w| <= pi exactly.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=(
            Let(sg, CopySign1(Q[0])),
            # |v| = s + s_lo (double-double): near |w| = pi its rounding would enter w in full.
            *sq,
            Branch((S2g, S2lg), S2 > 0, (S2, S2l), (sp.Integer(1), sp.Integer(0))),
            *rt,
            # |v| where its square underflows (or v = 0) is 0 here, not the guard's 1.
            Branch((se, sle), S2 > 0, (s, sl), (sp.Integer(0), sp.Integer(0))),
            Let(phi, sp.atan2(se, sp.Abs(Q[0]))),
            # atan2(s + s_lo, |q_w|) = phi + phi_lo to first order in s_lo (|q|^2 > 0: rescaled input)
            Let(phi1, sp.Abs(Q[0]) * sle / (Q[0] ** 2 + S2)),
            Let(p2, phi**2),
            # Small phi: phi/sin(phi) = phi |q| / s, so 2 phi / s = 2 (phi / sin phi) / |q|.
            Let(kk, 2 * small / sp.sqrt(Q[0] ** 2 + S2)),
            # Else w_i = 2 (phi + phi_lo) (v_i / |v|) with v_i / |v| = e_i + e_lo_i (double-double),
            # summed so that only the final addition rounds: the error is atan2's and that one rounding.
            Let(phi2, 2 * phi),
            Let(phi2l, 2 * phi1),
            *angle_times_unit_steps(Q[1:], s, sl, phi2, phi2l, sg, w_big, "aq"),
            *(Branch((ui,), p2 < SMALL_T2, (sg * kk * c,), (wb,)) for ui, c, wb in zip(w_raw, Q[1:], w_big)),
            *clamp_to_pi_steps(w_raw, w, "cl"),
        ),
        outputs=(("w", (3,), w),),
    )


M = sp.symbols("m0 m1 m2", real=True)


def mrp_of(q=Q, norm=None) -> tuple[sp.Expr, ...]:
    """``p = v / (|q| + w)``: the stereographic projection of ``q / |q|`` from ``(-1, 0, 0, 0)`` onto the
    plane ``w = 0``, written homogeneously (any non-zero ``q``; ``|q| + w > 0`` unless ``q / |q| = -1``).
    ``norm``: ``|q|`` where it is known (1 on the unit sphere)."""
    n = sp.sqrt(sum(c**2 for c in q)) if norm is None else norm
    return tuple(c / (n + q[0]) for c in q[1:])


def quat_of_mrp(p=M) -> tuple[sp.Expr, ...]:
    """``q = (1 - |p|^2, 2 p) / (1 + |p|^2)``: the inverse projection, a unit quaternion for every ``p``."""
    s = sum(c**2 for c in p)
    return ((1 - s) / (1 + s), *(2 * c / (1 + s) for c in p))


def mrp_round_trip_holds(shadow_sign: int = -1) -> bool:
    """:func:`quat_of_mrp` is a unit quaternion and inverts :func:`mrp_of`; ``|p| = tan(t/4)`` for
    ``q = (cos(t/2), sin(t/2), 0, 0)``; the shadow ``-p / |p|^2`` gives ``-q`` (``shadow_sign=+1``
    asks whether ``+p / |p|^2`` does, which fails: the check can fail)."""
    q = quat_of_mrp(M)
    if sp.simplify(sum(c**2 for c in q) - 1) != 0:
        return False
    if any(sp.simplify(b - m) != 0 for b, m in zip(mrp_of(q, norm=1), M)):
        return False
    s = sum(c**2 for c in M)
    shadow = quat_of_mrp(tuple(shadow_sign * c / s for c in M))
    if any(sp.simplify(a + b) != 0 for a, b in zip(shadow, q)):
        return False
    t = sp.Symbol("t", positive=True)
    p = mrp_of((sp.cos(t / 2), sp.sin(t / 2), sp.Integer(0), sp.Integer(0)), norm=1)[0]
    return sp.simplify((p - sp.tan(t / 4)).rewrite(sp.tan)) == 0


def _quotient_steps(num, D, Dl, sign, out, prefix: str, num_lo=None):
    """``out = sign * (num + num_lo) / (D + Dl)`` with one rounding: the quotient ``e = num / D``
    corrected by its exact residual ``(num - e D - e Dl + num_lo) / D`` (:func:`two_prod`)."""
    e, r1, r2, r3, r4 = sp.symbols(f"{prefix}_e {prefix}_r1 {prefix}_r2 {prefix}_r3 {prefix}_r4")
    dt, (d, de) = two_prod(e, D, f"{prefix}d")
    steps = [Let(e, num / D), *dt, Let(r1, num - d), Let(r2, r1 - de), Let(r3, r2 - e * Dl)]
    if num_lo is not None:
        steps.append(Let(r4, r3 + num_lo))
        r3 = r4
    return [*steps, Let(out, sign * (e + r3 / D))]


@kernel_factory
def to_mrp_kernel() -> Kernel:
    """``p = sg v / (|q| + |w|)``, ``sg`` the sign of ``w`` (so ``|p| <= 1``).  The denominator is a sum of
    two non-negative terms: no cancellation anywhere.  ``|q|`` and ``|q| + |w|`` in double-double, each
    component one rounding.  ``sg`` is read off the sign bit: a negative ``w`` that the input's rescaling
    underflowed to ``-0.0`` keeps its sign (``+v/|q|`` would be the shadow, ``|p| > 1`` in exact terms);
    at ``w = -0.0`` itself scipy's ``as_mrp`` gives ``+v/|q|``, the other ``|p| = 1`` representative of
    the same half turn."""
    sg, aw = sp.symbols("sg aw")
    sq, (N, Nl) = sum_of_squares(Q, "mn")
    rt, (n, nl) = sqrt_dd(N, Nl, "mr")
    st, (D, De) = two_sum(n, aw, "md")
    Dl = sp.Symbol("md_lo")
    p = sp.symbols("p0 p1 p2")
    steps = [Let(sg, CopySign1(Q[0])), Let(aw, sp.Abs(Q[0])), *sq, *rt, *st, Let(Dl, De + nl)]
    for i in range(3):
        steps += _quotient_steps(Q[i + 1], D, Dl, sg, p[i], f"mq{i}")
    return Kernel(
        name="quat_to_mrp",
        summary="p = v / (|q| + |w|) sign(w) (the sign bit): modified Rodrigues parameters with |p| <= 1, |q| + |w| in double-double.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=tuple(steps),
        outputs=(("p", (3,), p),),
    )


@kernel_factory
def from_mrp_kernel() -> Kernel:
    """``q = +-(1 - |p|^2, 2 p) / (1 + |p|^2)``, sign chosen so that ``w >= 0`` (the shadow ``|p| > 1``
    gives ``-q``).  ``|p|^2`` in double-double, so that ``1 - |p|^2`` near ``|p| = 1`` keeps its digits
    (``1 - S`` is exact there by Sterbenz), and ``w`` is the quotient of two double-doubles rounded once:
    for large ``|p|`` a numerator rounded on its own would put ``w`` an ulp above 1."""
    sq, (S, Sl) = sum_of_squares(M, "ms")
    negS, A_lo, Nw, sg, w = sp.symbols("ms_neg mw_lo mw_num sg mw")
    st, (D, De) = two_sum(sp.Integer(1), S, "mden")
    Dl = sp.Symbol("mden_lo")
    at, (A, Ae) = two_sum(sp.Integer(1), negS, "mnum")
    steps = [*sq, *st, Let(Dl, De + Sl), Let(negS, -S), *at, Let(A_lo, Ae - Sl), Let(Nw, A + A_lo),
             Branch((sg,), Nw < 0, (sp.Integer(-1),), (sp.Integer(1),)),
             *_quotient_steps(A, D, Dl, sg, w, "mw", num_lo=A_lo)]
    q = sp.symbols("q1 q2 q3")
    for i in range(3):
        t = sp.Symbol(f"mt{i}")
        steps += [Let(t, 2 * M[i]), *_quotient_steps(t, D, Dl, sg, q[i], f"mx{i}")]
    return Kernel(
        name="mrp_to_quat",
        summary="q = (1 - |p|^2, 2 p) / (1 + |p|^2), sign chosen so that w >= 0; |p|^2 in double-double.",
        inputs=(Input("p", (3,), M, (Finite(MAX_MAGNITUDE),)),),
        steps=tuple(steps),
        outputs=(("q", (4,), (w, *q)),),
    )


KERNELS = (multiply_kernel, to_matrix_kernel, from_matrix_kernel, from_rotvec_kernel, to_rotvec_kernel, to_mrp_kernel, from_mrp_kernel)
