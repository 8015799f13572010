"""Operations of the :class:`rotations.Rotation` object: composition, action, interpolation, averaging, fitting.

Everything is built from the Hamilton product and ``q (0, v) q*`` of
:mod:`rotations.derivations.quaternion`:

* composition is the Hamilton product, renormalised and sign-fixed (``w >= 0``);
* ``apply`` is ``q (0, v) q* / |q|^2`` (and ``q* (0, v) q / |q|^2`` for the inverse), through ``R(q)``;
* interpolation is ``slerp(p, q; t) = p exp(t log(p* q))`` with the quaternion exp and log of
  :func:`quat_exp` / :func:`quat_log`, on the shorter arc;
* the averaging matrix ``M = w q q^T`` and Davenport's matrix ``K(B)`` (Wahba's problem) are read
  off quadratic forms: ``a . R(q) b = q^T K q`` where ``K`` is half the Hessian in ``q``;
* the polar factor ``U diag(1, 1, det(U V^T)) V^T`` of an SVD, Shoemake's uniform sampler and the
  shortest arc taking one vector onto another;
* the angle between two rotations given as quaternions, ``2 atan2(|vec d|, |d_w|)`` of ``d = p* q``
  (the public :func:`rotations.quat_angle_between`).

The eigen-solver and the SVD are NumPy's; every formula around them is generated from here.
"""
from __future__ import annotations

import sympy as sp
from sympy.algebras.quaternion import Quaternion

from ..spec import VECTOR_MAGNITUDE, Finite, NonZero, Rescaled
from .eft import dot_steps, fma, grid_split, sum_of_squares, unit_steps
from .kernel import Branch, CopySign1, Input, Kernel, Let, Maximum, kernel_factory
from .quaternion import P, Q, X, _signed_products, hamilton, rotate
from .series import even_taylor
from .so3 import SMALL_T2, t2, theta

A_VEC = sp.symbols("a0 a1 a2", real=True)
B_VEC = sp.symbols("b0 b1 b2", real=True)
B_SYMBOLS = sp.symbols("B00 B01 B02 B10 B11 B12 B20 B21 B22", real=True)
U_SYMBOLS = sp.symbols("u00 u01 u02 u10 u11 u12 u20 u21 u22", real=True)
V_SYMBOLS = sp.symbols("v00 v01 v02 v10 v11 v12 v20 v21 v22", real=True)
weight, tau = sp.symbols("wt tau", real=True)
#: The vectors a rotation acts on (quat_apply, quat_apply_inverse; Wahba's a and b): finite, entries
#: below VECTOR_MAGNITUDE, so that sums of a few products of them do not overflow.
_VECTOR = Input("v", (3,), X, (Finite(VECTOR_MAGNITUDE),))
#: Upper triangle of a symmetric 4x4 matrix, row by row: the 10 entries a kernel outputs.
UPPER4 = tuple((i, j) for i in range(4) for j in range(i, 4))


def conjugate(q=Q) -> tuple[sp.Expr, ...]:
    """``q* = (w, -x, -y, -z)``, the inverse of a unit quaternion."""
    c = Quaternion(*q).conjugate()
    return (c.a, c.b, c.c, c.d)


def quat_log(q=Q) -> tuple[sp.Expr, ...]:
    """``log q = (0, phi v / |v|)`` for a unit ``q = (cos phi, sin phi v/|v|)``, ``phi = atan2(|v|, w)``."""
    s = sp.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    phi = sp.atan2(s, q[0])
    return (sp.Integer(0), *(phi / s * c for c in q[1:]))


def quat_exp(u) -> tuple[sp.Expr, ...]:
    """``exp (0, u) = (cos |u|, sin |u| u / |u|)``: the unit quaternion of half-angle ``|u|``."""
    n = sp.sqrt(sum(c**2 for c in u))
    return (sp.cos(n), *(sp.sin(n) / n * c for c in u))


def slerp_formula(p=P, q=Q, t=tau) -> tuple[sp.Expr, ...]:
    """``p exp(t log(p* q))`` — the geodesic from ``p`` (``t = 0``) to ``q`` (``t = 1``), exactly."""
    d = hamilton(conjugate(p), q)
    u = [t * c for c in quat_log(d)[1:]]
    r = Quaternion(*p) * Quaternion(*quat_exp(u))
    return (r.a, r.b, r.c, r.d)


def slerp_endpoints_hold(p=(3, 1, -1, 1), q=(1, 2, 2, 4), digits: int = 60, end=None) -> bool:
    """:func:`slerp_formula` gives ``q`` at ``t = 1`` and tends to ``p`` as ``t -> 0`` (``t = 10^-40``;
    ``t = 0`` itself is the removable ``0/0`` of ``sin|u|/|u|``), to ``digits`` significant digits, on
    the unit quaternions made from the given integers (``p . q > 0``: the arc is the shorter one)."""
    p = [sp.Integer(c) / sp.sqrt(sum(sp.Integer(c) ** 2 for c in p)) for c in p]
    q = [sp.Integer(c) / sp.sqrt(sum(sp.Integer(c) ** 2 for c in q)) for c in q]
    f = slerp_formula(P, Q, tau)
    at = {**dict(zip(P, p)), **dict(zip(Q, q))}
    tol = sp.Float(10) ** (-digits + 25)
    if end is not None:  # compare the end point with another quaternion (to see the check fail)
        q = [sp.Integer(c) / sp.sqrt(sum(sp.Integer(c) ** 2 for c in end)) for c in end]
    for t, want in ((sp.Integer(1), q), (sp.Integer(10) ** -40, p)):
        got = [sp.N(c.subs(at).subs(tau, t), digits) for c in f]
        if any(abs(g - sp.N(w, digits)) > tol for g, w in zip(got, want)):
            return False
    return True


def quadratic_form_matrix(expr: sp.Expr, q=Q) -> sp.Matrix:
    """The symmetric ``K`` with ``expr == q^T K q`` for a form ``expr`` homogeneous of degree 2 in ``q``."""
    return sp.hessian(sp.expand(expr), q) / 2


def davenport_K(B=B_SYMBOLS) -> sp.Matrix:
    """Davenport's ``K`` with ``sum_i w_i a_i . R(q) b_i = q^T K q`` for unit ``q``, in terms of the
    attitude profile matrix ``B = sum_i w_i a_i b_i^T`` (row-major symbols ``B00 .. B22``).

    The gain ``a . (q (0, b) q*)`` is a quadratic form in ``q`` whose coefficients are bilinear in
    ``a`` and ``b``; each monomial ``a_j b_k`` is replaced by ``B_jk`` (the form is linear in the
    outer product, so the sum over observations is the form of the summed ``B``).
    """
    gain = sum(a * r for a, r in zip(A_VEC, rotate(Q, B_VEC)))
    K = quadratic_form_matrix(gain)
    outer = {A_VEC[j] * B_VEC[k]: B[3 * j + k] for j in range(3) for k in range(3)}

    def in_B(e):
        poly = sp.Poly(sp.expand(e), *A_VEC, *B_VEC)
        return sum((c * outer[sp.Mul(*(v**m for v, m in zip((*A_VEC, *B_VEC), mon)))] for mon, c in poly.terms()), sp.Integer(0))

    return K.applyfunc(in_B)


def davenport_identity_holds() -> bool:
    """``q^T K(a b^T) q == a . (q (0, b) q*)`` identically in ``q``, ``a``, ``b``."""
    K = davenport_K().subs({B_SYMBOLS[3 * j + k]: A_VEC[j] * B_VEC[k] for j in range(3) for k in range(3)})
    q = sp.Matrix(Q)
    gain = sum(a * r for a, r in zip(A_VEC, rotate(Q, B_VEC)))
    return sp.expand((q.T * K * q)[0, 0] - gain) == 0


#: Below this ``|1 - |h|^2|`` the composition corrects to first order; the next term, ``3 d^2/8``, is then
#: under 2**-61, and a product of unit quaternions is unit to a few eps (the other branch is a fallback).
FIRST_ORDER_TOL = sp.Rational(1, 2**30)


@kernel_factory
def compose_kernel() -> Kernel:
    """The plain Hamilton product ``h`` moved onto the unit sphere by ``h - h d/2``, ``d = |h|^2 - 1``
    from :func:`~rotations.derivations.eft.sum_of_squares` (``h/|h| = h (1 - d/2 + O(d^2))``): the
    correction is below an ulp, so each component rounds once after the product, and the product's
    rounding along ``h`` (which changes ``|h|``) is removed.  The search (issue 10) measured ``h/sqrt``
    (three more roundings) at 1.45-1.6 eps against ``pq/|pq|``, scipy's unnormalised product at
    1.12-1.21; compensated dot products and a double-double norm
    (:func:`~rotations.derivations.eft.unit_steps`) measured 0.5 eps but made the single-input path
    (interpreted Python) five times slower, 3.4 -> 18 us, above the speed floor."""
    h = sp.symbols("h0 h1 h2 h3")
    sg, off, dev, half, nrm = sp.symbols("h_sg h_off h_dev h_half h_norm")
    c, r = sp.symbols("hc0:4"), sp.symbols("r0:4")
    sq, (n2, n2l) = sum_of_squares(h, "hn")
    return Kernel(
        name="quat_compose",
        summary="r = +-(p q)/|p q|: the Hamilton product renormalised (to first order in |pq|^2 - 1), sign chosen so that w >= 0.",
        inputs=(("p", (4,), P), ("q", (4,), Q)),
        steps=(
            *(Let(s, e) for s, e in zip(h, hamilton())),
            Let(sg, CopySign1(h[0])),
            *sq,
            Let(off, n2 - 1),  # exact near 1 (Sterbenz), before the low part is added
            Let(dev, off + n2l),
            Let(half, dev / 2),
            *(Let(ci, half * hi) for ci, hi in zip(c, h)),
            Let(nrm, sg / sp.sqrt(n2)),
            Branch(r, sp.Abs(dev) <= FIRST_ORDER_TOL, tuple(sg * (hi - ci) for hi, ci in zip(h, c)), tuple(nrm * hi for hi in h)),
        ),
        outputs=(("r", (4,), r),),
    )


@kernel_factory
def inverse_kernel() -> Kernel:
    return Kernel(
        name="quat_inverse",
        summary="q* = (w, -x, -y, -z): the inverse of a unit quaternion (w >= 0 is kept).",
        inputs=(("q", (4,), Q),),
        steps=(),
        outputs=(("r", (4,), conjugate(Q)),),
    )


#: ``-g = 1/|q|^2 - 1`` in :func:`_rotated`.
NEG_SCALE = sp.Symbol("neg_g")


class _SplitSquares:
    """Signed sums of squares of ``q`` (the diagonal of ``J(q)``, the Jacobian of :func:`rotate`, and
    ``d = |q|^2 - 1``) as kernel steps, each an exact part ``E`` plus a small correction ``C``.

    Each component is :func:`~rotations.derivations.eft.grid_split` into ``h + l``.  For
    ``|q_k| <= 1`` the squares ``h_k^2`` and every sum and difference of them are multiples of
    ``2**-52`` below 2, hence exact, and ``q_k^2 - h_k^2 = l_k (h_k + q_k)`` is below ``2**-25``, so
    the roundings in ``C`` are near ``2**-78``: ``E + C`` is the sum to about ``2**-75``, and
    ``d = (E - 1) + C`` to about ``2**-100`` near the unit sphere (``E - 1`` is exact).  The terms are
    summed as a pairwise tree; a node shared by two sums (``w^2 + x^2`` in ``J_00`` and in ``d``) is
    bound once.  ``values`` maps every bound symbol to a polynomial in ``q`` and the grid halves
    ``h`` (``l = q - h``), which :func:`apply_kernel_holds` checks.
    """

    def __init__(self, q):
        self.q, self.steps, self.values, self._memo = q, [], {}, {}
        self.h, self.squares = [], []
        for k, a in enumerate(q):
            st, (h, lo) = grid_split(a, f"sp{k}")
            self.steps += st
            self.values.update({h: h, lo: a - h})
            self.h.append(h)
            self.squares.append((self.let(h * h, "sqE"), self.let(lo * (h + a), "sqC")))
        #: ``|q|^2`` as ``(E, C)``
        self.norm2 = E, C = self.signed_sum(sum(c**2 for c in q))
        self.d = self.let(self.let(E - 1, "n1_") + C, "d")

    def let(self, expr, prefix):
        """The symbol bound to ``expr`` (one rounding), bound now unless an earlier step did."""
        if expr not in self._memo:
            s = sp.Symbol(f"{prefix}{len(self._memo):02d}")
            self.steps.append(Let(s, expr))
            self.values[s] = sp.expand(expr.xreplace(self.values))
            self._memo[expr] = s
        return self._memo[expr]

    def signed_sum(self, form):
        """``(E, C)`` with ``E + C = form``, a sum of the squares ``q_k^2`` with coefficients +-1
        (the first +1), summed pairwise in the order of ``q``."""
        coef = sp.Poly(form, *self.q).as_dict()
        powers = [tuple(2 * (j == k) for j in range(len(self.q))) for k in range(len(self.q))]
        if set(coef) - set(powers) or not set(coef.values()) <= {1, -1} or coef.get(powers[0]) != 1:
            raise ValueError(f"{form} is not a signed sum of the squares starting with +{self.q[0]}**2")
        parts = [(coef[p], *self.squares[k]) for k, p in enumerate(powers) if p in coef]
        while len(parts) > 1:
            parts = [(s1, self.let(e1 + s1 * s2 * e2, "sE"), self.let(c1 + s1 * s2 * c2, "sC"))
                     for (s1, e1, c1), (s2, e2, c2) in zip(parts[::2], parts[1::2])]
        return parts[0][1:]


def _rotated(q, inverse: bool) -> tuple[tuple, tuple]:
    """Steps and the components of ``R(q) v`` (``R(q)^T v`` if ``inverse``), ``R(q) = J(q)/|q|^2``
    with ``J`` the Jacobian of :func:`rotate` (nine quadratic forms in ``q``), as
    ``u = s (1 - g)``, ``s = J v``, ``g = 1 - 1/|q|^2 = d/|q|^2``, ``d = |q|^2 - 1``.  A stored
    quaternion is unit to within an eps, so there ``g s`` is below an ulp of ``s`` and the accuracy
    rests on ``d`` (the identity holds for every ``q``, but for ``|q|^2 > 2`` the addition of ``-g s``,
    ``g -> 1``, cancels: on 20,000 random inputs against an 80-bit reference, 2.4 eps or less for
    ``|q|^2`` from ``10**-4`` to 2, 4.6 at 4, 124 at 100; only stored quaternions reach this kernel):

    * ``d`` and the diagonal of ``J`` (signed sums of squares) come from :class:`_SplitSquares`,
      an exact part plus a correction below ``2**-24``, so ``d`` is exact to about ``2**-100`` and
      each diagonal entry rounds once;
    * an off-diagonal entry ``2 q_a q_b +- 2 q_c q_d`` rounds three times;
    * per component, ``s = (a + b) + c`` (``a, b, c`` the three products of a row) and
      ``u = (a + b) + (c - g s)``: the correction joins the last product before the last addition,
      instead of a rounding of its own (of ``s - g s``) or a correction of each entry.

    Plain products and sums, no error-free transformation.  The search (issue 10, three seeds of ``10**6``
    inputs) measured the expanded ``q (0, v) q*`` (eight products per component, ``|q| = 1``
    assumed) at up to 4.1 eps against ``R(q/|q|) v``; the rounded entries of ``J`` times a rounded
    ``1/|q|^2`` at 2.4 to 2.8 (scipy 2.3 to 2.8; 2.48 against 2.28 on seed 3; with ``|q|^2`` in
    double-double as well the single-input path, interpreted Python, was twice as slow); this form
    at 1.60-1.68 (the inverse 1.66-1.83); with the correction on each entry instead 1.69-1.77, for a
    fifth more time per row of a batch; with the off-diagonals exact as well (their products split
    the same way) 1.63 on seed 3, for half as much again per row and 40 % more per single call."""
    s = _SplitSquares(q)
    ng = NEG_SCALE  # -g: the correction is then one product and one addition
    s.steps.append(Let(ng, -s.d / sum(s.norm2)))  # |q|^2 = E + C, not 1 + d: accurate for small q too
    m = sp.symbols("m0:9")
    for mi, e in zip(m, rotate(q, X).jacobian(X)):
        coef = sp.Poly(e, *q).as_dict()
        if all(max(p) == 2 for p in coef):  # a diagonal entry
            E, C = s.signed_sum(e)
            s.steps.append(Let(mi, E + C))
            continue
        # positive term first, so that no negation is needed
        (p1, c1), (p2, c2) = sorted(coef.items(), key=lambda t: (-t[1], t[0]))
        if len(coef) != 2 or abs(c1) != 2 or abs(c2) != 2 or c1 < 0:
            raise ValueError(f"{e}: not 2 q_a q_b +- 2 q_c q_d")
        a, b = (s.let(2 * sp.Mul(*(x**k for x, k in zip(q, p))), "p") for p in (p1, p2))
        s.steps.append(Let(mi, a + sp.sign(c1 * c2) * b))
    Mr = sp.Matrix(3, 3, m)
    if inverse:
        Mr = Mr.T
    out = []
    for i in range(3):
        ab, c, k = sp.symbols(f"ab{i} c{i} ck{i}")
        s.steps += [Let(ab, Mr[i, 0] * X[0] + Mr[i, 1] * X[1]), Let(c, Mr[i, 2] * X[2]), Let(k, c + ng * (ab + c))]
        out.append(ab + k)
    return tuple(s.steps), tuple(out)


def apply_kernel_holds(inverse: bool = False, kernel=None) -> bool:
    """The steps of :func:`_rotated` (or ``kernel``, a pair ``(steps, outputs)``) compute what they
    claim, identically in ``q``, ``v``, the grid halves ``h`` and ``g``: each exact part on the
    diagonal is a polynomial in ``h`` alone (so exact in floating point) and with its correction the
    entry of ``J``; the outputs are ``(1 - g) J v`` (``(1 - g) J^T v`` if ``inverse``); and ``-g``
    is bound to ``1/|q|^2 - 1``."""
    s = _SplitSquares(Q)
    J = rotate(Q, X).jacobian(X)
    for k in range(3):
        E, C = s.signed_sum(J[k, k])
        if not s.values[E].free_symbols <= set(s.h) or sp.expand(s.values[E] + s.values[C] - J[k, k]) != 0:
            return False
    steps, outputs = kernel or _rotated(Q, inverse)
    vals = {}
    for st in steps:  # the grid halves and the scale stay symbols
        vals[st.target] = st.target if st.target in s.h or st.target == NEG_SCALE else sp.expand(st.expr.xreplace(vals))
    want = (1 + NEG_SCALE) * (J.T if inverse else J) * sp.Matrix(X)
    if any(sp.expand(o.xreplace(vals) - w) != 0 for o, w in zip(outputs, want)):
        return False
    scale = next(st.expr for st in steps if st.target == NEG_SCALE).xreplace(vals)
    return sp.simplify(scale - (1 / sum(c**2 for c in Q) - 1)) == 0


@kernel_factory
def apply_kernel() -> Kernel:
    steps, u = _rotated(Q, inverse=False)
    return Kernel(
        name="quat_apply",
        summary="v' = R(q) v = q (0, v) q* / |q|^2 (the vector rotated by q; |q|^2 - 1 exact, the scale joining the last product).",
        inputs=(("q", (4,), Q), _VECTOR),
        steps=steps,
        outputs=(("u", (3,), u),),
    )


@kernel_factory
def apply_inverse_kernel() -> Kernel:
    steps, u = _rotated(Q, inverse=True)
    return Kernel(
        name="quat_apply_inverse",
        summary="v' = R(q)^T v = q* (0, v) q / |q|^2 (the vector rotated by the inverse of q; as quat_apply).",
        inputs=(("q", (4,), Q), _VECTOR),
        steps=steps,
        outputs=(("u", (3,), u),),
    )


@kernel_factory
def slerp_kernel() -> Kernel:
    """:func:`slerp_formula` with the arc made the shorter one (``d = +-p* q``, ``d_w >= 0``), the
    quaternion log's ``phi / |v|`` and the exp's ``sin|u| / |u|`` on Taylor branches at 0."""
    d = sp.symbols("d0 d1 d2 d3")
    sg, s, phi, p2, kk, a, a2, sa = sp.symbols("sg s phi p2 k a a2 sa")
    e = sp.symbols("e0 e1 e2 e3")
    h = sp.symbols("h0 h1 h2 h3")
    nrm = sp.Symbol("h_norm")
    phi_over_sin = even_taylor(theta / sp.sin(theta), theta, t2, SMALL_T2).subs(t2, p2)
    sinc = even_taylor(sp.sin(theta) / theta, theta, t2, SMALL_T2).subs(t2, a2)
    return Kernel(
        name="quat_slerp",
        summary="p exp(t log(+-p* q)) on the shorter arc, renormalised with w >= 0.",
        inputs=(("p", (4,), P), ("q", (4,), Q), ("t", (), (tau,))),
        steps=(
            *(Let(x, c) for x, c in zip(d, hamilton(conjugate(P), Q))),
            Let(sg, CopySign1(d[0])),
            Let(s, sp.sqrt(d[1] ** 2 + d[2] ** 2 + d[3] ** 2)),
            Let(phi, sp.atan2(s, sp.Abs(d[0]))),
            Let(p2, phi**2),
            # log: phi/s = (phi/sin phi)/|d| since s = |d| sin phi; the series below 1e-8.
            Branch((kk,), p2 < SMALL_T2, (phi_over_sin / sp.sqrt(d[0] ** 2 + s**2),), (phi / s,), guard_else=((s, sp.Integer(1)),)),
            Let(a, tau * phi),
            Let(a2, a**2),
            # exp of (0, u), u = t k sg d_v, |u| = |t| phi = |a|: sin|u|/|u| = sin(a)/a.
            Branch((sa,), a2 < SMALL_T2, (sinc,), (sp.sin(a) / a,), guard_else=((a, sp.Integer(1)),)),
            Let(e[0], sp.cos(a)),
            *(Let(x, sa * tau * kk * sg * c) for x, c in zip(e[1:], d[1:])),
            *(Let(x, c) for x, c in zip(h, hamilton(P, e))),
            Let(nrm, CopySign1(h[0]) / sp.sqrt(sum(c**2 for c in h))),
        ),
        outputs=(("r", (4,), tuple(nrm * c for c in h)),),
    )


@kernel_factory
def magnitude_kernel() -> Kernel:
    return Kernel(
        name="quat_magnitude",
        summary="Rotation angle 2 atan2(|v|, |w|) in [0, pi] of a quaternion (w, v).",
        inputs=(("q", (4,), Q),),
        steps=(),
        outputs=(("angle", (), (2 * sp.atan2(sp.sqrt(Q[1] ** 2 + Q[2] ** 2 + Q[3] ** 2), sp.Abs(Q[0])),)),),
    )


#: A quaternion whose ``|q|^2`` is within this (1 eps) of 1 is returned as it is (sign aside), off
#: ``q/|q|`` by at most ``|1 - |q|^2|/2 <= 0.5`` eps: so normalising is idempotent
#: (``from_quat(r.as_quat())`` gives ``r``'s quaternion back, bit for bit), since a correctly rounded
#: unit quaternion has ``|1 - |q|^2| <= 1`` eps (each component within 2**-53 relative).
UNIT_TOL = sp.Float(2.0**-52)


@kernel_factory
def normalize_kernel() -> Kernel:
    """``q/|q|`` with about one rounding per component (:func:`~rotations.derivations.eft.unit_steps`);
    the search measured ``q * (1/sqrt(sum q^2))`` at 1.28 eps, scipy's ``q / norm(q)`` at 1.25-1.38.
    Within :data:`UNIT_TOL` of unit length ``q`` is kept (idempotence, at most 0.5 eps off)."""
    r, u = sp.symbols("r0 r1 r2 r3"), sp.symbols("u0 u1 u2 u3")
    sg, off, dev = sp.symbols("sg n2_off n2_dev")
    steps, (n2, n2l) = unit_steps(Q, u, sg, "u")
    return Kernel(
        name="quat_normalize",
        summary="q/|q| with the sign chosen so that w >= 0 (the canonical unit quaternion), |q| in double-double; q kept if |q|^2 is within 1 eps of 1.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),  # as every quaternion input (quat_to_matrix)
        steps=(
            Let(sg, CopySign1(Q[0])),
            *steps,
            Let(off, n2 - 1),  # exact near 1 (Sterbenz), before the low part is added
            Let(dev, off + n2l),
            Branch(r, sp.Abs(dev) <= UNIT_TOL, tuple(sg * c for c in Q), u),
        ),
        outputs=(("r", (4,), r),),
    )


@kernel_factory
def mean_matrix_kernel() -> Kernel:
    """One observation's share of ``M = sum_i w_i q_i q_i^T``, whose top eigenvector is the chordal mean
    (it maximises ``sum_i w_i (q . q_i)^2``, i.e. minimises the summed squared chordal distances)."""
    q = sp.Matrix(Q)
    M = weight * q * q.T
    return Kernel(
        name="quat_mean_matrix",
        summary="Upper triangle (row by row) of w q q^T, the averaging matrix's term of one rotation.",
        inputs=(("q", (4,), Q), ("weight", (), (weight,))),
        steps=(),
        outputs=(("m", (10,), tuple(M[i, j] for i, j in UPPER4)),),
        summed=True,
    )


@kernel_factory
def mean_matrix_unweighted_kernel() -> Kernel:
    """:func:`mean_matrix_kernel` at ``w = 1``, for the unweighted mean: no array of ones to fill and
    read (a fifth of what the sum reads).  Derived from the weighted kernel by substitution, so the
    two cannot drift apart; multiplying by 1 is exact, so each term equals the weighted kernel's at
    ``w = 1`` bit for bit."""
    weighted = mean_matrix_kernel()
    (q_input, _weight_input), ((m, shape, terms),) = weighted.inputs, weighted.outputs
    return Kernel(
        name="quat_mean_matrix_unweighted",
        summary="Upper triangle (row by row) of q q^T, the unweighted averaging matrix's term of one rotation.",
        inputs=(q_input,),
        steps=weighted.steps,
        outputs=((m, shape, tuple(term.subs(weight, 1) for term in terms)),),
        summed=weighted.summed,
    )


@kernel_factory
def profile_kernel() -> Kernel:
    return Kernel(
        name="attitude_profile",
        summary="w a b^T, one observation's term of Wahba's attitude profile matrix B (row-major).",
        inputs=(Input("a", (3,), A_VEC, _VECTOR.rules), Input("b", (3,), B_VEC, _VECTOR.rules), ("weight", (), (weight,))),
        steps=(),
        outputs=(("B", (3, 3), tuple(weight * x * y for x in A_VEC for y in B_VEC)),),
        summed=True,
    )


@kernel_factory
def davenport_kernel() -> Kernel:
    K = davenport_K()
    return Kernel(
        name="davenport_matrix",
        summary="Upper triangle (row by row) of Davenport's K(B): sum_i w_i a_i . R(q) b_i = q^T K q.",
        inputs=(("B", (3, 3), B_SYMBOLS),),
        steps=(),
        outputs=(("K", (10,), tuple(K[i, j] for i, j in UPPER4)),),
    )


@kernel_factory
def residual_kernel() -> Kernel:
    r = rotate(Q, B_VEC)
    return Kernel(
        name="align_residual",
        summary="w |a - q (0, b) q*|^2 for a unit q: one observation's squared alignment error.",
        inputs=(("q", (4,), Q), ("a", (3,), A_VEC), ("b", (3,), B_VEC), ("weight", (), (weight,))),
        steps=(),
        outputs=(("e", (), (weight * sum((x - y) ** 2 for x, y in zip(A_VEC, r)),)),),
        summed=True,
    )


@kernel_factory
def polar_kernel() -> Kernel:
    """The rotation nearest (Frobenius) to ``M = U S V^T``: ``U diag(1, 1, d) V^T``, ``d = sign det(U V^T)``."""
    U, Vt = sp.Matrix(3, 3, U_SYMBOLS), sp.Matrix(3, 3, V_SYMBOLS)
    d = sp.Symbol("d")
    R = U * sp.diag(1, 1, d) * Vt
    return Kernel(
        name="polar_rotation",
        summary="U diag(1, 1, d) Vt with d = sign(det U det Vt): the nearest rotation to U S Vt.",
        inputs=(("U", (3, 3), U_SYMBOLS), ("Vt", (3, 3), V_SYMBOLS)),
        steps=(Let(d, CopySign1(U.det() * Vt.det())),),
        outputs=(("R", (3, 3), tuple(sp.expand(e) for e in R)),),
    )


@kernel_factory
def uniform_kernel() -> Kernel:
    """Shoemake's subgroup algorithm: three uniforms on ``[0, 1)`` give a Haar-uniform unit quaternion."""
    u = sp.symbols("u1 u2 u3", real=True)
    r1, r2, sg = sp.symbols("r1 r2 sg")
    c = (r1 * sp.sin(2 * sp.pi * u[1]), r1 * sp.cos(2 * sp.pi * u[1]), r2 * sp.sin(2 * sp.pi * u[2]), r2 * sp.cos(2 * sp.pi * u[2]))
    return Kernel(
        name="uniform_quat",
        summary="Shoemake: (sqrt(1-u1) sin 2pi u2, sqrt(1-u1) cos 2pi u2, sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3), w >= 0.",
        inputs=(("u", (3,), u),),
        steps=(Let(r1, sp.sqrt(1 - u[0])), Let(r2, sp.sqrt(u[0])), Let(sg, CopySign1(sp.sin(2 * sp.pi * u[1])))),
        outputs=(("q", (4,), tuple(sg * x for x in c)),),
    )


@kernel_factory
def shortest_arc_kernel() -> Kernel:
    """``(|a||b| + a . b, b x a) = 2 |a||b| cos(t/2) (cos(t/2), sin(t/2) n)``: the rotation by the angle
    ``t`` between ``b`` and ``a`` about their common normal ``n``, not normalised (zero when ``b = -a``)."""
    a, b = sp.Matrix(A_VEC), sp.Matrix(B_VEC)
    c = b.cross(a)
    nab, dab, den, cc, h0 = sp.symbols("n_ab d_ab den c_c h0")
    cs = sp.symbols("c0 c1 c2")
    # b x a by Kahan's difference of products (w = r s, e = w - r s and f = p q - w each by one fma):
    # within 1.5 ulp of each component even where the products cancel (b near -a or near a), where
    # the plain difference leaves an absolute error of eps |a||b|, an error of eps / delta in the axis.
    cross_steps = []
    for i, ci in enumerate(cs):
        j, k = (i + 1) % 3, (i + 2) % 3
        p_, q_, r_, s_ = B_VEC[j], A_VEC[k], B_VEC[k], A_VEC[j]  # c_i = b_j a_k - b_k a_j
        wv, ev, fv = sp.symbols(f"c{i}_w c{i}_e c{i}_f")
        cross_steps += [Let(wv, r_ * s_), Let(ev, fma(-r_, s_, wv)), Let(fv, fma(p_, q_, -wv)), Let(ci, fv + ev)]
        if sp.expand((p_ * q_ - r_ * s_) - c[i]) != 0:
            raise AssertionError("cross product component")
    # |a|^2 |b|^2 - (a.b)^2 = |a x b|^2 (Lagrange's identity): for a.b < 0 the scalar part is
    # |b x a|^2 / (|a||b| - a.b), where |a||b| + a.b would cancel near b = -a and leave an absolute
    # error of about eps |a||b| in a part of size |a||b| delta^2 / 2: an error of delta in the rotation.
    if sp.expand(a.dot(a) * b.dot(b) - a.dot(b) ** 2 - c.dot(c)) != 0:
        raise AssertionError("Lagrange's identity")
    return Kernel(
        name="shortest_arc",
        summary="(|a||b| + a.b, b x a) (|b x a|^2 / (|a||b| - a.b) for a.b < 0): the unnormalised quaternion of the shortest rotation taking b onto a.",
        inputs=(("a", (3,), A_VEC), ("b", (3,), B_VEC)),
        steps=(
            *cross_steps,
            Let(nab, sp.sqrt(a.dot(a)) * sp.sqrt(b.dot(b))),
            Let(dab, a.dot(b)),
            # |a||b| + |a.b| >= |a||b| > 0 for non-zero a, b: no zero on either side
            Let(den, nab + sp.Abs(dab)),
            Let(cc, sum(ci * ci for ci in cs)),
            Branch((h0,), dab < 0, (cc / den,), (nab + dab,), guard_then=((den, sp.Integer(1)),)),
        ),
        outputs=(("h", (4,), (h0, *cs)),),
    )


def relative_rotation_holds() -> bool:
    """``p* (p r) = |p|^2 r``: for a unit ``p`` and ``q = p r``, ``d = p* q`` is the rotation ``r`` from
    ``p`` to ``q``, ``(cos(theta/2), sin(theta/2) v)``, whose angle is ``2 atan2(|vec d|, |d_w|)``; for
    any non-zero ``p``, ``q``, ``d`` is that rotation times ``|p| |q|`` (``|d|^2 = |p|^2 |q|^2``), which
    the atan2 does not see."""
    r = sp.symbols("r0 r1 r2 r3", real=True)
    back = hamilton(conjugate(P), hamilton(P, r))
    n2 = sum(c**2 for c in P)
    d = hamilton(conjugate(P), Q)
    norms = sp.expand(sum(c**2 for c in d) - n2 * sum(c**2 for c in Q))
    return all(sp.expand(b - n2 * ri) == 0 for b, ri in zip(back, r)) and norms == 0


@kernel_factory
def angle_between_kernel() -> Kernel:
    """``theta = 2 atan2(|vec d|, |d_w|)`` for ``d = p* q`` (each component a compensated dot product,
    one rounding): no cancellation is left after ``d``, so the angle is accurate at 0 and at pi.  The
    atan2's arguments are divided by the larger of ``|d_w|`` and ``max |vec d|``, so that no square
    over- or underflows and the quotient stays finite, for any non-zero (rescaled) quaternions."""
    d = sp.symbols("d0 d1 d2 d3")
    u = sp.symbols("u1 u2 u3")
    aw, mv, nv, num, den, ang = sp.symbols("aw mv nv num den ang")
    steps = [st for i, comp in enumerate(hamilton(conjugate(P), Q)) for st in dot_steps(_signed_products(comp), d[i], f"h{i}")]
    steps += [
        Let(aw, sp.Abs(d[0])),
        Let(mv, Maximum(Maximum(sp.Abs(d[1]), sp.Abs(d[2])), sp.Abs(d[3]))),
        # the vector part over its largest component (zero where it is zero): its norm in [1, sqrt 3]
        Branch(u, mv > 0, tuple(di / mv for di in d[1:]), (sp.Integer(0),) * 3, guard_then=((mv, sp.Integer(1)),)),
        Let(nv, sp.sqrt(sum(ui**2 for ui in u))),
        # atan2(nv mv, aw) with both arguments divided by the larger of mv and aw (at least one is > 0)
        Branch((num, den), aw > mv, (nv * (mv / aw), sp.Integer(1)), (nv, aw / mv),
               guard_then=((aw, sp.Integer(1)),), guard_else=((aw, sp.Integer(0)), (mv, sp.Integer(1)))),
        Let(ang, 2 * sp.atan2(num, den)),
    ]
    return Kernel(
        name="quat_angle_between",
        summary="theta = 2 atan2(|vec d|, |d_w|), d = p* q (one rounding per component): the angle in [0, pi] of the rotation from p to q.",
        inputs=(Input("p", (4,), P, (Rescaled(), Finite(), NonZero())), Input("q", (4,), Q, (Rescaled(), Finite(), NonZero()))),
        steps=tuple(steps),
        outputs=(("angle", (), (ang,)),),
    )


KERNELS = (
    compose_kernel,
    inverse_kernel,
    apply_kernel,
    apply_inverse_kernel,
    slerp_kernel,
    magnitude_kernel,
    normalize_kernel,
    mean_matrix_kernel,
    mean_matrix_unweighted_kernel,
    profile_kernel,
    davenport_kernel,
    residual_kernel,
    polar_kernel,
    uniform_kernel,
    shortest_arc_kernel,
    angle_between_kernel,
)
