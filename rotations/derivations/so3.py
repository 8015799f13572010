"""SO(3): hat/vee, Cayley–Hamilton, Rodrigues' formula, and the exp and log maps.

Rodrigues' formula is the *result* of :func:`rodrigues_from_series`: SymPy computes the
characteristic polynomial of ``hat(w)``, reduces every power of ``S`` to ``S`` and ``S**2`` and
identifies the two regrouped coefficient series by their general terms.
"""
from __future__ import annotations

import sympy as sp

from ..spec import ROTVEC_MAGNITUDE, ROTVEC_REASON, Finite, IsRotation
from .eft import angle_times_unit_steps, clamp_to_pi_steps, dot_steps, fma, sqrt_dd, sum_of_squares, two_sum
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


def half_angle_quaternion_steps(w=W):
    """Steps binding ``C = cos(t/2)`` and ``x = sin(t/2)/t w`` (the unit quaternion ``(C, x)`` of
    ``exp(hat(w))``), with ``t = |w|`` carried as a double-double (:mod:`.eft`): near ``t = pi``
    the rounding of ``|w|`` would otherwise enter every output in full.  The half angle is
    ``h + h_lo`` with ``h = fl(t)/2``; its sine and cosine come from the addition theorem,
    ``sin(h + h_lo) = sin h cos h_lo + cos h sin h_lo``, each factor reduced exactly (rotations._trig:
    Cody–Waite within ``_trig.LIMIT``, libm's Payne–Hanek beyond).  ``|h_lo| <= 2**-53 h`` is not small
    in absolute terms once ``t`` is large (``h_lo`` is about 1 at ``t = 1e16``), so a first-order
    correction ``sin h + h_lo cos h`` is no rotation there; the addition theorem is exact at every
    magnitude, and the result is ``exp`` of a vector within about 2**-100 relative of ``w`` (far below
    one ulp of the input, the problem's own conditioning at large ``t``).  Where ``h_lo**2`` is
    negligible, ``cos h_lo`` is 1 and ``sin h_lo`` is ``h_lo``, the first-order formula.  Below
    ``SMALL_T2`` both are their Taylor polynomials in ``t**2``.  Returns ``(steps, C, K, x)`` with
    ``K = sin(t/2)/t``."""
    C, K, T2g, T2lg, h, hl, s0, c0, s1, c1 = sp.symbols("C K t2_g t2_lg h h_lo s0 c0 s1 c1")
    sl, cl = sp.symbols("s_lo c_lo")
    x = sp.symbols("x0 x1 x2")
    sq, (hi, lo) = sum_of_squares(w, "n")
    rt, (r, rl) = sqrt_dd(T2g, T2lg, "t")
    half_sinc, half_cos = sp.sin(theta / 2) / theta, sp.cos(theta / 2)
    steps = [
        *sq,
        Let(t2, hi),
        # t2 < SMALL_T2 (w = 0 included) takes the Taylor side; the sqrt there sees 1.
        Branch((T2g, T2lg), t2 < SMALL_T2, (sp.Integer(1), sp.Integer(0)), (hi, lo)),
        *rt,
        Let(h, r / 2),
        Let(hl, rl / 2),
        Let(s0, sp.sin(h)),
        Let(c0, sp.cos(h)),
        Let(sl, sp.sin(hl)),
        Let(cl, sp.cos(hl)),
        # one rounding fewer with fma; where cos h_lo is 1 both are the first-order correction
        Let(s1, fma(s0, cl, c0 * sl)),
        Let(c1, fma(c0, cl, -(s0 * sl))),
        Branch(
            (K, C),
            t2 < SMALL_T2,
            (even_taylor(half_sinc, theta, t2, SMALL_T2), even_taylor(half_cos, theta, t2, SMALL_T2)),
            # sin(t/2)/(r + r_lo) = (s1 - s1 r_lo / r) / r to first order (|r_lo / r| <= 2**-53)
            ((s1 - s1 * rl / r) / r, c1),
        ),
        *(Let(xi, K * wi) for xi, wi in zip(x, w)),
    ]
    return steps, C, K, x


def quaternion_matrix_steps(C, x):
    """Steps and the 9 entries of the rotation matrix of the unit quaternion ``(C, x)``: off the
    diagonal ``2 (x_i x_j -+ C x_k)``, on it ``x_i**2 - x_j**2 - x_k**2 + C**2`` summed in that
    order (bound step by step, so that SymPy cannot reorder it).  The homogeneous diagonal, not
    ``1 - 2 (x_j**2 + x_k**2)``: near ``t = pi`` the latter doubles the rounding of the squares."""
    sq = sp.symbols("xx0 xx1 xx2")
    cc = sp.Symbol("cc")
    d = [sp.symbols(f"d{i}_1 d{i}_2 d{i}_3") for i in range(3)]
    steps = [*(Let(a, xi * xi) for a, xi in zip(sq, x)), Let(cc, C * C)]
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        steps += [Let(d[i][0], sq[i] - sq[j]), Let(d[i][1], d[i][0] - sq[k]), Let(d[i][2], d[i][1] + cc)]
    x0, x1, x2 = x
    R = (
        d[0][2], 2 * (x0 * x1 - C * x2), 2 * (x0 * x2 + C * x1),
        2 * (x0 * x1 + C * x2), d[1][2], 2 * (x1 * x2 - C * x0),
        2 * (x0 * x2 - C * x1), 2 * (x1 * x2 + C * x0), d[2][2],
    )  # fmt: skip
    return steps, R


def quaternion_matrix_holds() -> bool:
    """The entries of :func:`quaternion_matrix_steps` for ``(C, x) = (cos(t/2), sin(t/2)/t w)`` are
    Rodrigues' ``I + sin t/t S + (1 - cos t)/t**2 S**2``."""
    C, x = sp.cos(theta / 2), [sp.sin(theta / 2) / theta * wi for wi in W]
    steps, R = quaternion_matrix_steps(sp.Symbol("C"), sp.symbols("x0 x1 x2"))
    env = {sp.Symbol("C"): C, **dict(zip(sp.symbols("x0 x1 x2"), x))}
    for st in steps:
        env[st.target] = st.expr.xreplace(env)
    A, B = rodrigues_coefficients()
    rod = sp.eye(3) + A * hat(W) + B * hat(W) ** 2
    diff = (sp.Matrix(3, 3, [sp.sympify(e).xreplace(env) for e in R]) - rod).subs(w0**2 + w1**2 + w2**2, theta**2)
    diff = diff.subs(w0**2, theta**2 - w1**2 - w2**2)
    return all(sp.simplify(sp.expand_trig(sp.expand(e.subs(theta, 2 * sp.Symbol("u", positive=True))))) == 0 for e in diff)


@kernel_factory
def exp_kernel() -> Kernel:
    steps, C, _, x = half_angle_quaternion_steps()
    msteps, R = quaternion_matrix_steps(C, x)
    return Kernel(
        name="exp_map",
        summary="R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double.",
        inputs=(Input("w", (3,), W, (Finite(ROTVEC_MAGNITUDE, ROTVEC_REASON),)),),
        steps=(*steps, *msteps),
        outputs=(("R", (3, 3), R),),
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
    c, cl, s, sl, th, thl, kk, sg, den = sp.symbols("c c_lo s s_lo theta_ theta_lo k sg den")
    a_expr = antisymmetric_part()
    small_k = even_taylor(theta / sp.sin(theta), theta, t2, SMALL_T2)
    pi_steps, _, _ = _near_pi_axis_steps(a_syms, c)
    p, pa = sp.symbols("p0 p1 p2"), sp.Symbol("p_a")
    w, w_raw, w_big = sp.symbols("w0 w1 w2"), sp.symbols("u0 u1 u2"), sp.symbols("wb0 wb1 wb2")
    v, vn, vnl = sp.symbols("v0 v1 v2"), sp.Symbol("v_n"), sp.Symbol("v_nlo")
    # cos(theta) = (tr R - 1)/2 as a double-double: the trace's three additions rounded nowhere.
    tr1, (t_a, e_a) = two_sum(Rm[0, 0], Rm[1, 1], "tra")
    tr2, (t_b, e_b) = two_sum(t_a, Rm[2, 2], "trb")
    tr3, (t_c, e_c) = two_sum(t_b, sp.Integer(-1), "trc")
    a_sq, (a_hi, a_lo) = sum_of_squares(a_syms, "an")
    a_g = sp.symbols("an_g an_lg")
    a_rt, (s_r, s_rl) = sqrt_dd(*a_g, "as")
    p_sq, (p_hi, p_lo) = sum_of_squares(p, "pn")
    p_g = sp.symbols("pn_g pn_lg")
    p_rt, (n_r, n_rl) = sqrt_dd(*p_g, "ps")
    one, zero = sp.Integer(1), sp.Integer(0)
    return Kernel(
        name="log_map",
        summary="w = theta v, theta = atan2(|vee(R - R^T)|/2, (tr R - 1)/2), v along vee(R - R^T) (near pi: the symmetric part's pivot column); |w| <= pi.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=(
            *(Let(ai, ei) for ai, ei in zip(a_syms, a_expr)),
            *tr1, *tr2, *tr3,
            Let(c, t_c / 2),
            Let(cl, (e_a + e_b + e_c) / 2),
            # |a| = s + s_lo (double-double; guarded where a = 0 or its squares underflow)
            *a_sq,
            Branch(a_g, a_hi > 0, (a_hi, a_lo), (one, zero)),
            *a_rt,
            Branch((s, sl), a_hi > 0, (s_r, s_rl), (zero, zero)),
            Let(th, sp.atan2(s, c)),
            # atan2(s + s_lo, c + c_lo) = theta + theta_lo to first order (s^2 + c^2 is about 1)
            Let(den, s * s + c * c),
            Let(thl, (c * sl - s * cl) / den),
            Let(t2, th**2),
            Let(kk, small_k),
            # Near pi the axis is the symmetric part's pivot column (sign from the antisymmetric part).
            pi_steps[0],
            *p_sq,
            Branch(p_g, p_hi > 0, (p_hi, p_lo), (one, zero)),
            *p_rt,
            Branch(
                (*v, vn, vnl, sg),
                c < NEAR_PI_COS,
                (*p, n_r, n_rl, CopySign1(pa)),
                (*a_syms, s_r, s_rl, one),
            ),
            # w = (theta + theta_lo) v / |v| with one final rounding (eft.angle_times_unit_steps).
            *angle_times_unit_steps(v, vn, vnl, th, thl, sg, w_big, "aw"),
            # Small theta: w = theta/sin(theta) a (Taylor).
            *(Branch((ui,), t2 < SMALL_T2, (kk * ai,), (wb,)) for ui, ai, wb in zip(w_raw, a_syms, w_big)),
            # |w| <= pi exactly, not only up to rounding.
            *clamp_to_pi_steps(w_raw, w, "cl"),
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


# --- the geodesic distance: the angle of R1^T R2 -------------------------------------------------
R2_SYMBOLS = sp.symbols("q00 q01 q02 q10 q11 q12 q20 q21 q22", real=True)
R2m = sp.Matrix(3, 3, R2_SYMBOLS)


def relative_skew_identity(R1: sp.Matrix = Rm, R2: sp.Matrix = R2m) -> bool:
    """``M - M^T = R1^T D - D^T R1`` for ``M = R1^T R2``, ``D = R2 - R1``: an identity of any two
    matrices (no orthogonality used).  So the antisymmetric part is a sum of products with ``D``,
    each of the size of the angle: no cancellation at small angles, where ``R1^T R2`` rounded first
    would leave only its absolute error of an eps (relative ``eps/theta``)."""
    D = R2 - R1
    M = R1.T * R2
    return sp.expand((M - M.T) - (R1.T * D - D.T * R1)) == sp.zeros(3)


def chordal_identity(t=theta) -> bool:
    """``|R2 - R1|_F^2 = |I - M|_F^2 = 4 (1 - cos t)`` for rotations with ``R1^T R2 = Rz(t)`` (every
    relative rotation is conjugate to one about z; the norm is invariant under both)."""
    Rz = sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])
    E = sp.eye(3) - Rz
    return sp.simplify(sum(e**2 for e in E) - 4 * (1 - sp.cos(t))) == 0


def half_angle_distance(chord2, skew_norm):
    """``t = 2 atan2(|D|_F^2, 2 |vee(M - M^T)|)``: ``tan(t/2) = (1 - cos t)/sin t`` with
    ``|D|_F^2 = 4 (1 - cos t)`` and ``|vee(M - M^T)| = 2 sin t``.  Both arguments are non-negative,
    so ``t`` is in ``[0, pi]``; ``t = pi`` gives ``2 fl(pi/2) = fl(pi)`` exactly."""
    return 2 * sp.atan2(chord2, 2 * skew_norm)


def half_angle_distance_holds(t=theta) -> bool:
    """:func:`half_angle_distance` of ``4 (1 - cos t)`` and ``2 sin t`` is ``t`` on ``(0, pi)``:
    ``tan`` of half of it is ``(1 - cos t)/sin t = tan(t/2)`` (both half-angles in ``(0, pi/2)``)."""
    tan_half = (4 * (1 - sp.cos(t))) / (2 * (2 * sp.sin(t)))
    return sp.simplify(sp.expand_trig(tan_half.subs(t, 2 * sp.Symbol("u", positive=True)))
                       - sp.tan(sp.Symbol("u", positive=True))) == 0


def _rz(t):
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])


def small_angle_distance(chord2, skew_norm):
    """``t = atan2(|vee(M - M^T)|, 2 - |D|_F^2 / 2)`` (``= atan2(2 sin t, 2 cos t)``), the form used
    at small angles: there :func:`half_angle_distance` divides the chord's square by the skew
    part, and an input that is a rotation only up to rounding gives ``D`` a component normal to
    SO(3) that the skew part does not see (``R2 = R1`` but for one ulp on the diagonal would give
    ``2 atan2(ulp**2, 0) = pi``).  Here that component enters only through ``cos t``, at second order."""
    return sp.atan2(skew_norm, 2 - chord2 / 2)


#: Below this ``|D|_F^2 = 8 sin(t/2)**2`` (``t`` about 0.18) the distance is :func:`small_angle_distance`.
#: The half-angle form's error from a normal component ``N`` is about ``|N|^2/t``, below an eps for
#: ``t`` well above 1e-15; the small-angle form's is about ``t |N| / 2``: both are far below an eps here.
SMALL_CHORD2 = sp.Rational(1, 4)


def _rz(t):
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])


def normal_sensitivity(formula: str, t=theta) -> sp.Expr:
    """First-order change of a distance formula when ``R2 = Rz(t)`` becomes ``Rz(t) (I + e S)``, ``S``
    symmetric (the directions normal to SO(3): an input that is a rotation only up to rounding), with
    ``R1 = I``, for ``t`` in ``(0, pi)``.  ``formula``: ``"half_angle"`` (:func:`half_angle_distance`),
    ``"small_angle"`` (:func:`small_angle_distance`) or ``"trace"`` (``atan2(|vee(M - M^T)|/2, (tr M - 1)/2)``).
    The half-angle form's is 0: its gradient lies in the tangent space, so it measures the angle of
    the nearest rotation to first order and the inputs' rounding off SO(3) does not enter; the
    trace form's is ``-sin(t) S_zz / 2``, the small-angle form's ``sin(t) (S_xx + S_yy)/2``: both
    vanish with ``t``."""
    e = sp.Symbol("e", real=True)
    S = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"s{min(i, j)}{max(i, j)}", real=True))
    M = _rz(t) * (sp.eye(3) + e * S)
    skew = sp.sqrt(sum(x**2 for x in vee(M - M.T)))
    chord2 = sum(x**2 for x in M - sp.eye(3))
    if formula == "half_angle":
        f = half_angle_distance(chord2, skew)
    elif formula == "small_angle":
        f = small_angle_distance(chord2, skew)
    elif formula == "trace":
        f = sp.atan2(skew / 2, (M.trace() - 1) / 2)
    else:
        raise ValueError(f"formula must be 'half_angle', 'small_angle' or 'trace', got {formula!r}")
    d = sp.diff(f, e).subs(e, 0)
    u = sp.Symbol("u", positive=True)  # t = 2u with u in (0, pi/2): sin t > 0
    return sp.simplify(sp.expand_trig(sp.simplify(d.subs(t, 2 * u)).subs(sp.Abs(sp.sin(2 * u)), sp.sin(2 * u)))).subs(u, t / 2)


def _skew_terms(R1: sp.Matrix, d: sp.Matrix):
    """``vee(R1^T d - d^T R1)`` as three lists of ``(sign, r, d)``: six products per component."""
    out = []
    for comp in vee(R1.T * d - d.T * R1):
        terms = []
        for t in sp.Add.make_args(sp.expand(comp)):
            c, rest = t.as_coeff_Mul()
            r, dd_ = sorted(rest.args, key=lambda x: x in set(d))  # (entry of R1, entry of d)
            terms.append((int(c), r, dd_))
        out.append(terms)
    return out


@kernel_factory
def distance_kernel() -> Kernel:
    """:func:`half_angle_distance` of ``|D|_F^2`` and ``|vee(R1^T D - D^T R1)|``, ``D = R2 - R1``
    (:func:`relative_skew_identity`, :func:`chordal_identity`, :func:`normal_sensitivity`), and
    :func:`small_angle_distance` below :data:`SMALL_CHORD2`.

    Every quantity is carried in double-double (:mod:`.eft`): ``D = R2 - R1`` exactly
    (``two_sum``), the skew part's six products per component exactly (``two_prod``, Dot2), ``|D|^2``
    and the skew part's norm as double-double sums of squares and square root; ``atan2`` of the
    high parts is corrected to first order in the low parts.  The plain-arithmetic version
    measured 3.3 eps at 10**6 (seed 2; scipy 3.27): the roundings of ``D``, of the six-term sums and
    of the norms each cost about an eps near ``theta = 2 pi/3``."""
    R1, R2 = Rm, R2m
    d = sp.Matrix(3, 3, sp.symbols("dh0:9"))
    dl = sp.symbols("dl0:9")
    a = sp.symbols("da0:3")
    one, zero = sp.Integer(1), sp.Integer(0)
    steps: list = []
    for i, (qi, ri) in enumerate(zip(R2, R1)):
        neg = sp.Symbol(f"dn{i}")
        st, (hi, lo) = two_sum(qi, neg, f"dd{i}")
        steps += [Let(neg, -ri), *st, Let(d[i], hi), Let(dl[i], lo)]
    low = dict(zip(d, dl))
    for k, terms in enumerate(_skew_terms(R1, d)):
        steps += dot_steps(terms, a[k], f"ap{k}", low=[sign * r * low[dd_] for sign, r, dd_ in terms])
    # |D|^2 = sum (dh + dl)^2 = sum dh^2 + 2 sum dh dl (+ dl^2, below 2**-100 of it)
    csq, (c_hi, c_lo0) = sum_of_squares(tuple(d), "ch")
    c_lo = sp.Symbol("ch_lo2")
    steps += [*csq, Let(c_lo, c_lo0 + 2 * sp.Add(*(x * y for x, y in zip(d, dl)), evaluate=False))]
    # |a| = s + s_lo in double-double (guarded where a = 0 or its squares underflow)
    asq, (a_hi, a_lo) = sum_of_squares(a, "an")
    a_g = sp.symbols("an_g an_lg")
    art, (s_r, s_rl) = sqrt_dd(*a_g, "as")
    s_, sl = sp.symbols("sk sk_lo")
    steps += [*asq, Branch(a_g, a_hi > 0, (a_hi, a_lo), (one, zero)), *art, Branch((s_, sl), a_hi > 0, (s_r, s_rl), (zero, zero))]
    # atan2(y + y_lo, x + x_lo) = atan2(y, x) + (x y_lo - y x_lo)/(x^2 + y^2) to first order
    y, yl, x, xl, t0, den, ang = sp.symbols("at_y at_ylo at_x at_xlo at_t0 at_den d_angle")
    small = c_hi < SMALL_CHORD2
    # small angles: atan2(|a|, 2 - |D|^2/2); otherwise 2 atan2(|D|^2, 2 |a|)
    steps += [
        Branch((y, yl, x, xl), small, (s_, sl, 2 - c_hi / 2, -c_lo / 2), (c_hi, c_lo, 2 * s_, 2 * sl)),
        Let(t0, sp.atan2(y, x)),
        Let(den, x * x + y * y),
        # den >= 1/16 on both sides: x is about 2 on the small-angle one, y = |D|^2 >= 1/4 on the other
        Branch((ang,), small, (t0 + (x * yl - y * xl) / den,), (2 * (t0 + (x * yl - y * xl) / den),)),
    ]
    return Kernel(
        name="angle_between",
        summary="theta = 2 atan2(|D|_F^2, 2 |vee(R1^T D - D^T R1)|), D = R2 - R1 (below |D|_F^2 = 1/4: "
        "atan2(|vee(...)|, 2 - |D|_F^2/2)), in double-double: the angle in [0, pi] of R1^T R2.",
        inputs=(Input("R1", (3, 3), R_SYMBOLS, (Finite(), IsRotation())), Input("R2", (3, 3), R2_SYMBOLS, (Finite(), IsRotation()))),
        steps=tuple(steps),
        outputs=(("angle", (), (ang,)),),
    )


KERNELS = (hat_kernel, exp_kernel, log_kernel, residual_kernel, distance_kernel)
