"""SE(3): twists, the exponential by the minimal polynomial, the log, the adjoint and the Jacobians.

A twist is ``xi = (w, v)``, rotation first (scipy's exponential coordinates ``[rx, ry, rz, vx, vy, vz]``);
its 4x4 matrix is ``X = [[hat(w), v], [0, 0]]``.  The SO(3) method carries over: the characteristic
polynomial of ``X`` is ``lambda**2 (lambda**2 + theta**2)`` (:func:`characteristic_polynomial`), so
Cayley–Hamilton gives ``X**4 = -theta**2 X**2`` (:func:`minimal_polynomial_holds`); every power of ``X``
reduces to ``X``, ``X**2`` or ``X**3`` and the exponential series regroups into two identified series
(:func:`exp_coefficients`): ``exp(X) = I + X + (1 - cos t)/t**2 X**2 + (t - sin t)/t**3 X**3``.  Its
rotation block is Rodrigues' formula and its translation ``J_l(w) v`` with the SO(3) left Jacobian
(:func:`exp_blocks_hold`).

The kernels reuse the SO(3) steps as they are: ``exp_map``'s double-double half angle and quaternion
matrix (:mod:`.so3`), the Jacobians' coefficients and their Taylor branches (:mod:`.jacobians`), and
``log_map``'s steps, robust near ``theta = pi`` (:func:`.so3.log_kernel`).

The SE(3) left Jacobian ``sum ad(xi)**n/(n+1)!`` with ``ad(xi) = [[W, 0], [V, W]]`` (``W = hat(w)``,
``V = hat(v)``) is ``[[J_l(w), 0], [Q(w, v), J_l(w)]]``; ``Q`` is Barfoot's closed form
(:func:`barfoot_Q`), checked against the series order by order (:func:`barfoot_matches_series`), and
reduced with ``W V W = -(w.v) W`` and ``W**2 V + V W**2 = -t**2 V - (w.v) W`` to four terms
(:func:`reduced_Q`, :func:`reduced_matches_barfoot`), which is what the kernels compute.
"""
from __future__ import annotations

import functools
import math

import sympy as sp

from ..spec import ROTVEC_MAGNITUDE, ROTVEC_REASON, Finite, IsRotation
from . import jacobians as jac
from . import so3
from .kernel import Branch, Input, Kernel, Let, Pivot, kernel_factory
from .series import even_taylor
from .so3 import R_SYMBOLS, W, hat, k, t2, theta

V = sp.symbols("vx vy vz", real=True)
XI = (*W, *V)
T_SYMBOLS = sp.symbols("tx ty tz", real=True)
lam = sp.Symbol("lambda")
#: Twists beyond this magnitude in an entry are refused by the Jacobian kernels: their coupling block
#: multiplies three entries (``(w.v) hat(w)**2``), and its coefficients fall like ``theta**-4``.
JACOBIAN_MAGNITUDE = 1e50
#: Below this squared angle the coupling block's coefficients ``b``, ``e1`` and ``e3`` are their Taylor
#: polynomials (:func:`~.series.even_taylor`: exact to rounding at the threshold), not SO(3)'s ``t**2 = 1``:
#: ``e3 = (a - 3b)/t**2`` cancels to ``t**2/60``-ish and costs ~170 ulps at ``t = 1``, 17 at 2, 4.5 at 3
#: (float64 against 50 digits), which the coupling block's terms (up to ``t**3 |v|``) carry into Q.
SMALL_T2_Q = sp.Integer(9)
#: The inverse Jacobians' domain: ``|w| < 2 pi`` (the SO(3) inverse's first pole), checked by the API.
INVERSE_NORM_BOUND = jac.INVERSE_NORM_BOUND


# --- the twist matrix and its minimal polynomial --------------------------------------------------


def twist_hat(xi=XI) -> sp.Matrix:
    """``[[hat(w), v], [0, 0]]`` for ``xi = (w, v)``."""
    X = sp.zeros(4)
    X[:3, :3] = hat(xi[:3])
    X[:3, 3] = sp.Matrix(xi[3:])
    return X


def twist_vee(X: sp.Matrix) -> sp.Matrix:
    """Inverse of :func:`twist_hat`: ``(vee(X[:3, :3]), X[:3, 3])``."""
    return sp.Matrix([*so3.vee(X[:3, :3]), *X[:3, 3]])


def characteristic_polynomial(xi=XI) -> sp.Poly:
    """``det(lambda I - X)``; block triangular, it is ``lambda`` times SO(3)'s: ``lambda**4 + theta**2 lambda**2``."""
    return twist_hat(xi).charpoly(lam)


def minimal_polynomial_holds(xi=XI) -> bool:
    """``X**4 + (w.w) X**2 = 0`` (Cayley–Hamilton with :func:`characteristic_polynomial`), and no
    polynomial of degree 3 in ``X`` with ``lambda**2 (lambda**2 + theta**2)``'s roots vanishes:
    ``X**3 + (w.w) X`` is not zero (``X`` has the eigenvalue 0 twice but one eigenvector block)."""
    X = twist_hat(xi)
    tt = sum(x * x for x in xi[:3])
    p = characteristic_polynomial(xi)
    ch = sp.expand(p.as_expr().subs(lam, 0) * sp.eye(4))
    for i, c in enumerate(p.all_coeffs()[:-1]):
        ch += sp.expand(c * X ** (4 - i))
    return bool(ch == sp.zeros(4) and sp.expand(p.as_expr() - (lam**4 + tt * lam**2)) == 0
                and sp.expand(X**3 + tt * X) != sp.zeros(4))


def power_general_terms() -> tuple[sp.Expr, sp.Expr]:
    """``X**(2k+2) = (-theta**2)**k X**2`` and ``X**(2k+3) = (-theta**2)**k X**3`` for ``k >= 0``
    (induction with ``X**4 = -theta**2 X**2``): the general terms of both coefficients."""
    return (-1) ** k * theta ** (2 * k), (-1) ** k * theta ** (2 * k)


@functools.cache
def exp_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """The regrouped series' closed forms ``(B, Cc) = ((1 - cos t)/t**2, (t - sin t)/t**3)``: the
    coefficients of ``X**2`` (``sum X**(2k+2)/(2k+2)!``) and ``X**3`` (``sum X**(2k+3)/(2k+3)!``)."""
    even, odd = power_general_terms()
    B, Cc = (1 - sp.cos(theta)) / theta**2, (theta - sp.sin(theta)) / theta**3
    if not (so3.sums_to(even / sp.factorial(2 * k + 2), k, B) and so3.sums_to(odd / sp.factorial(2 * k + 3), k, Cc)):
        raise AssertionError("the regrouped series do not sum to (1 - cos t)/t**2 and (t - sin t)/t**3")
    return B, Cc


def se3_exp_closed(xi=XI) -> sp.Matrix:
    """``I + X + B X**2 + Cc X**3`` with :func:`exp_coefficients`, ``theta = |w|``."""
    B, Cc = exp_coefficients()
    X = twist_hat(xi)
    return sp.eye(4) + X + B * X**2 + Cc * X**3


def exp_blocks_hold() -> bool:
    """The blocks of :func:`se3_exp_closed`: ``X**n = [[W**n, W**(n-1) v], [0, 0]]``, so the rotation block is
    ``I + W + B W**2 + Cc W**3 = I + (1 - theta**2 Cc) W + B W**2`` (``W**3 = -theta**2 W``), Rodrigues'
    ``I + sin t/t W + B W**2``; and the translation is ``v + B W v + Cc W**2 v = J_l(w) v``, whose
    coefficients are :func:`.jacobians.jacobian_coefficients` (checked on the expressions)."""
    B, Cc = exp_coefficients()
    A, B_rod = so3.rodrigues_coefficients()
    a, b = jac.jacobian_coefficients()
    X = twist_hat()
    for n in range(1, 6):
        Xn, Wn = X**n, hat(W) ** n
        if sp.expand(Xn[:3, :3] - Wn) != sp.zeros(3) or sp.expand(Xn[:3, 3] - hat(W) ** (n - 1) * sp.Matrix(V)) != sp.zeros(3, 1):
            return False
    return bool(jac.is_zero((1 - theta**2 * Cc) - A) and jac.is_zero(B - B_rod) and jac.is_zero(B - a) and jac.is_zero(Cc - b))


# --- the adjoint ----------------------------------------------------------------------------------


def adjoint(R: sp.Matrix, t) -> sp.Matrix:
    """``Ad(T) = [[R, 0], [hat(t) R, R]]`` in the (w, v) order: ``T X T^-1 = twist_hat(Ad(T) xi)``."""
    A = sp.zeros(6)
    A[:3, :3] = R
    A[3:, 3:] = R
    A[3:, :3] = hat(t) * R
    return A


def adjoint_holds() -> bool:
    """``T twist_hat(xi) T^-1 = twist_hat(Ad(T) xi)`` for ``T = [[R, t], [0, 1]]``, ``R`` the Euler
    matrix (a rotation: ``R^-1 = R^T``, simplified by SymPy)."""
    from .euler import euler_matrix

    R = euler_matrix()
    t = sp.Matrix(T_SYMBOLS)
    T, Ti = sp.eye(4), sp.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    Ti[:3, :3], Ti[:3, 3] = R.T, -R.T * t
    lhs = T * twist_hat() * Ti
    rhs = twist_hat(tuple(adjoint(R, t) * sp.Matrix(XI)))
    return sp.simplify(lhs - rhs) == sp.zeros(4)


# --- the Jacobians: Barfoot's Q -------------------------------------------------------------------


def ad(xi=XI) -> sp.Matrix:
    """``ad(xi) = [[W, 0], [V, W]]`` in the (w, v) order: ``twist_hat(ad(xi) eta)`` is the commutator ``[X, Y]``."""
    A = sp.zeros(6)
    A[:3, :3] = A[3:, 3:] = hat(xi[:3])
    A[3:, :3] = hat(xi[3:])
    return A


def ad_holds() -> bool:
    """``[X, Y] = twist_hat(ad(xi) eta)`` for general twists ``xi`` and ``eta``."""
    eta = sp.symbols("e0:6", real=True)
    X, Y = twist_hat(XI), twist_hat(eta)
    return sp.expand(X * Y - Y * X - twist_hat(tuple(ad() * sp.Matrix(eta)))) == sp.zeros(4)


def series_Q(order: int, xi=XI) -> sp.Matrix:
    """The lower-left block of ``sum_{n=0}^{order} ad(xi)**n / (n+1)!``: ``sum_n sum_{k<n} W**k V W**(n-1-k)/(n+1)!``,
    read off the 6x6 powers themselves."""
    A = ad(xi)
    P, total = sp.eye(6), sp.zeros(6)
    for n in range(order + 1):
        total += P / sp.factorial(n + 1)
        P = P * A
    return sp.expand(total[3:, :3])


@functools.cache
def q_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Barfoot's three coefficients: ``(t - sin t)/t**3``, ``(t**2 + 2 cos t - 2)/(2 t**4)``, ``(2 t - 3 sin t + t cos t)/(2 t**5)``."""
    return ((theta - sp.sin(theta)) / theta**3, (theta**2 + 2 * sp.cos(theta) - 2) / (2 * theta**4),
            (2 * theta - 3 * sp.sin(theta) + theta * sp.cos(theta)) / (2 * theta**5))


def barfoot_Q(xi=XI, coefficients=None) -> sp.Matrix:
    """``Q = V/2 + c1 (W V + V W + W V W) + c2 (W**2 V + V W**2 - 3 W V W) + c3 (W V W**2 + W**2 V W)``
    (Barfoot, *State Estimation for Robotics*, eq. 7.86, in the (w, v) order: the lower-left block)."""
    c1, c2, c3 = coefficients or q_coefficients()
    Wm, Vm = hat(xi[:3]), hat(xi[3:])
    return (Vm / 2 + c1 * (Wm * Vm + Vm * Wm + Wm * Vm * Wm) + c2 * (Wm**2 * Vm + Vm * Wm**2 - 3 * Wm * Vm * Wm)
            + c3 * (Wm * Vm * Wm**2 + Wm**2 * Vm * Wm))


def barfoot_matches_series(order: int = 6, coefficients=None) -> bool:
    """Scale ``w -> s w``: the coefficient of ``s**m`` in :func:`barfoot_Q` (each coefficient replaced by its
    Taylor series in ``theta = s |w|``) equals that of :func:`series_Q`, for ``m = 0 .. order - 1``:
    a polynomial identity in ``w`` and ``v`` at every order checked.  ``coefficients``: other closed forms
    to check in place of :func:`q_coefficients` (a test gives a wrong one, which must fail)."""
    s = sp.Symbol("s")
    tt = sum(x * x for x in W)
    coeffs = []
    for c in coefficients or q_coefficients():
        poly = sp.series(c, theta, 0, order + 1).removeO()
        coeffs.append(sp.expand(poly.subs(theta, s * sp.sqrt(tt))))
    scaled = tuple(s * x for x in W) + V
    closed = barfoot_Q(scaled, coeffs)
    ser = series_Q(order, scaled)
    for m in range(order):
        d = sp.expand(closed - ser).applyfunc(lambda e: sp.expand(e).coeff(s, m))
        if d != sp.zeros(3):
            return False
    return True


def reduced_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """``(a, b, e1, e3)`` of :func:`reduced_Q` from Barfoot's ``(c1, c2, c3)``: ``a = 1/2 - theta**2 c2``
    (which is ``(1 - cos t)/t**2``, J_l's ``a``), ``b = c1`` (J_l's ``b``), ``e1 = 2 c2 - c1``, ``e3 = -2 c3``."""
    c1, c2, c3 = q_coefficients()
    return sp.Rational(1, 2) - theta**2 * c2, c1, 2 * c2 - c1, -2 * c3


def reduced_Q(xi=XI, coefficients=None) -> sp.Matrix:
    """``Q = a V + b (W V + V W) + e1 (w.v) W + e3 (w.v) W**2``, with ``W V + V W = v w^T + w v^T - 2 (w.v) I``."""
    a, b, e1, e3 = coefficients or reduced_coefficients()
    w, v = sp.Matrix(xi[:3]), sp.Matrix(xi[3:])
    d = (w.T * v)[0]
    Wm = hat(xi[:3])
    return a * hat(xi[3:]) + b * (v * w.T + w * v.T - 2 * d * sp.eye(3)) + e1 * d * Wm + e3 * d * Wm**2


def reduced_matches_barfoot() -> bool:
    """:func:`reduced_Q` is :func:`barfoot_Q`: with the coefficients as free symbols (``theta**2`` as
    ``w.w``) the difference vanishes as a polynomial, from ``W V W = -(w.v) W``,
    ``W**2 V + V W**2 = -theta**2 V - (w.v) W`` and ``W V W**2 + W**2 V W = -2 (w.v) W**2``; and
    ``1/2 - theta**2 c2 = (1 - cos t)/t**2`` is a trigonometric identity."""
    c = sp.symbols("c1 c2 c3")
    tt = sum(x * x for x in W)
    red = reduced_Q(XI, (sp.Rational(1, 2) - tt * c[1], c[0], 2 * c[1] - c[0], -2 * c[2]))
    a, _ = jac.jacobian_coefficients()
    return sp.expand(barfoot_Q(XI, c) - red) == sp.zeros(3) and jac.is_zero(reduced_coefficients()[0] - a)


def inverse_blocks_hold() -> bool:
    """``[[J, 0], [Q, J]]^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]]`` for any invertible ``J`` (block elimination)."""
    J = sp.Matrix(3, 3, sp.symbols("j0:9"))
    Qm = sp.Matrix(3, 3, sp.symbols("q0:9"))
    Ji = J.inv()
    M, Mi = sp.zeros(6), sp.zeros(6)
    M[:3, :3] = M[3:, 3:] = J
    M[3:, :3] = Qm
    Mi[:3, :3] = Mi[3:, 3:] = Ji
    Mi[3:, :3] = -Ji * Qm * Ji
    return sp.simplify(M * Mi - sp.eye(6)) == sp.zeros(6)


# --- kernels --------------------------------------------------------------------------------------


def _renamed(steps, prefix: str):
    """The steps with every symbol they bind renamed ``prefix + name`` (and its later uses): SO(3) steps
    spliced after other SO(3) steps that bind the same names (``t2``, ``c_lo``, ...)."""
    m: dict = {}

    def sub(e):
        return sp.sympify(e).xreplace(m)

    def new(targets):
        for s in targets:
            m[s] = sp.Symbol(prefix + s.name)
        return tuple(m[s] for s in targets)

    out: list = []
    for st in steps:
        if isinstance(st, Let):
            e = sub(st.expr)
            out.append(Let(new((st.target,))[0], e))
        elif isinstance(st, Branch):
            cond, then, other = sub(st.cond), tuple(sub(e) for e in st.then), tuple(sub(e) for e in st.otherwise)
            gt = tuple((sub(a), sub(b)) for a, b in st.guard_then)
            ge = tuple((sub(a), sub(b)) for a, b in st.guard_else)
            out.append(Branch(new(st.targets), cond, then, other, guard_then=gt, guard_else=ge))
        elif isinstance(st, Pivot):
            keys, opts = tuple(sub(e) for e in st.keys), tuple(tuple(sub(e) for e in o) for o in st.options)
            out.append(Pivot(new(st.targets), keys, opts))
        else:  # pragma: no cover
            raise TypeError(st)
    return out, m


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _on_copy(br: Branch, copy: sp.Symbol) -> list:
    """``br`` reading ``copy = t2`` instead of ``t2``: the generator names a guarded value after the
    symbol it guards, so two branches guarding ``t2`` itself would bind one name twice."""
    sub = {t2: copy}
    return [Let(copy, t2), Branch(br.targets, br.cond.xreplace(sub), tuple(e.xreplace(sub) for e in br.then),
                                  tuple(e.xreplace(sub) for e in br.otherwise),
                                  guard_then=tuple((a.xreplace(sub), b) for a, b in br.guard_then),
                                  guard_else=tuple((a.xreplace(sub), b) for a, b in br.guard_else))]


def _small(fs, closed, names) -> Branch:
    """``names = fs`` above ``t2 = SMALL_T2_Q``, their Taylor polynomials (:func:`~.series.even_taylor`, Horner form) below."""
    polys = tuple(sp.horner(even_taylor(c, theta, t2, SMALL_T2_Q), t2) for c in closed)
    return Branch(sp.symbols(names), t2 < SMALL_T2_Q, polys, tuple(fs),
                  guard_then=((t2, sp.Integer(0)),), guard_else=((t2, sp.Integer(1)),))


def _coefficient_steps(inverse: bool):
    """Steps binding ``t2``, ``K``, ``C`` (exp_map's), J_l's ``a`` and ``b`` (the SO(3) kernel's own steps),
    ``e1``, ``e3`` of :func:`reduced_Q` and, for the inverses, the SO(3) inverse's ``c``."""
    steps, C, K = jac._half_angle_steps()
    fwd = jac.left_jacobian_kernel().steps
    a, b = sp.symbols("a b")
    if not (isinstance(fwd[-2], Let) and fwd[-2].target == a and isinstance(fwd[-1], Branch) and fwd[-1].targets == (b,)):
        raise AssertionError("left_jacobian's last steps are no longer a and b")
    _, _, e1_closed, e3_closed = reduced_coefficients()
    # e1 = 2 c2 - c1 = 2 K (C - 2 K)/t2 (= -2 a c, c the SO(3) inverse's coefficient; written without c's
    # poles) and e3 = -2 c3 = (a - 3b)/t2, checked on the closed forms.  Not (1 - 2a)/t2 - b: for large
    # t both terms are about 1/t2 and their difference 1/t**3, which (w.v) hat(w) multiplies by t**2 |v|.
    ja, jb = jac.jacobian_coefficients()
    Kc, Cc = sp.sin(theta / 2) / theta, sp.cos(theta / 2)
    if not (jac.is_zero(e1_closed - 2 * Kc * (Cc - 2 * Kc) / theta**2) and jac.is_zero(e3_closed - (ja - 3 * jb) / theta**2)):
        raise AssertionError("e1 != 2 K (C - 2 K)/t2 or e3 != (a - 3b)/t2")
    # bq: J_l's b once more, Taylor below SMALL_T2_Q (above it SO(3)'s b is the same closed form)
    bq, amb = sp.symbols("bq amb")
    steps = [*steps, fwd[-2], fwd[-1],
             *_on_copy(_small((b, 2 * K * (C - 2 * K) / t2, (a - 3 * b) / t2), (jb, e1_closed, e3_closed), "bq e1 e3"), sp.Symbol("t2_q")),
             Let(amb, a - bq)]
    if inverse:
        cb = jac.left_jacobian_inv_kernel().steps[-1]
        if not (isinstance(cb, Branch) and cb.targets == (sp.Symbol("c"),)):
            raise AssertionError("left_jacobian_inv's last step is no longer c")
        steps += _on_copy(cb, sp.Symbol("t2_c"))
    return steps


def jl_as_projection_holds() -> bool:
    """``J_l = I + a S + b S**2 = (sin t/t) I + a S + b w w^T``: ``S**2 = w w^T - t**2 I`` and
    ``1 - t**2 b = sin t/t``."""
    a, b = jac.jacobian_coefficients()
    S = hat(W)
    w = sp.Matrix(W)
    tt = sum(x * x for x in W)
    if sp.expand(S**2 - (w * w.T - tt * sp.eye(3))) != sp.zeros(3):
        return False
    return jac.is_zero(1 - theta**2 * b - sp.sin(theta) / theta)


def diagonal_Q(i: int, coefficients=None) -> sp.Expr:
    """``Q[i, i] = -(a - b) (w_j v_j + w_k v_k) + e3 w_i (w x (w x v))_i``: :func:`reduced_Q`'s diagonal,
    ``-2 b (w_j v_j + w_k v_k) + e3 (w.v) (w_i**2 - t**2)``, regrouped with ``e3 t**2 = a - 3 b``.  Its two terms
    do not cancel where ``v`` is along ``w`` (then ``w x v`` is small), where ``2 b`` and ``e3 t**2`` did."""
    a, b, e3 = coefficients or sp.symbols("a bq e3")
    j, k2 = (i + 1) % 3, (i + 2) % 3
    u = _cross(W, _cross(W, V))
    return -(a - b) * (W[j] * V[j] + W[k2] * V[k2]) + e3 * W[i] * u[i]


def diagonal_holds() -> bool:
    """:func:`diagonal_Q` equals :func:`reduced_Q`'s diagonal for coefficients with ``a = 3 b + e3 (w.w)``."""
    b, e3 = sp.symbols("b e3")
    tt = sum(x * x for x in W)
    a = 3 * b + e3 * tt
    Q = reduced_Q(XI, (a, b, sp.Symbol("e1"), e3))
    return all(sp.expand(Q[i, i] - diagonal_Q(i, (a, b, e3))) == 0 for i in range(3))


def _q_entries(sign: int, d) -> list[sp.Expr]:
    """:func:`reduced_Q` of ``sign * xi`` (``J_r(xi) = J_l(-xi)``: odd terms change sign), row-major, with ``d = w.v``
    bound; its diagonal is :func:`diagonal_Q` (even in ``xi``: the same for both signs)."""
    a, b, e1, e3, amb = sp.symbols("a bq e1 e3 amb")
    f1, f3 = sp.symbols("f1 f3")
    if not diagonal_holds():
        raise AssertionError("diagonal_Q is not reduced_Q's diagonal")
    S2 = hat(W) ** 2
    WV = sp.expand(hat(W) * hat(V) + hat(V) * hat(W))
    Q = sp.Matrix(sign * a * hat(V) + b * WV + sign * f1 * hat(W) + f3 * S2)
    wv, uu = sp.symbols("qc0:3"), sp.symbols("qu0:3")
    steps = [Let(f1, e1 * d), Let(f3, e3 * d), *(Let(x, e) for x, e in zip(wv, _cross(W, V))), *(Let(x, e) for x, e in zip(uu, _cross(W, wv)))]
    for i in range(3):
        j, k2 = (i + 1) % 3, (i + 2) % 3
        Q[i, i] = -amb * (W[j] * V[j] + W[k2] * V[k2]) + e3 * W[i] * uu[i]
    return steps, list(Q)


def _block(J3, Q3) -> tuple[sp.Expr, ...]:
    """``[[J, 0], [Q, J]]`` row-major from two row-major 3x3 lists."""
    z = sp.Integer(0)
    rows = []
    for i in range(3):
        rows += [*J3[3 * i:3 * i + 3], z, z, z]
    for i in range(3):
        rows += [*Q3[3 * i:3 * i + 3], *J3[3 * i:3 * i + 3]]
    return tuple(rows)


@kernel_factory
def hat_kernel() -> Kernel:
    return Kernel(
        name="se3_hat",
        summary="[[hat(w), v], [0, 0]] for the twist xi = (w, v).",
        inputs=(Input("xi", (6,), XI),),
        steps=(),
        outputs=(("X", (4, 4), tuple(twist_hat())),),
    )


@kernel_factory
def exp_kernel() -> Kernel:
    if not (minimal_polynomial_holds() and exp_blocks_hold()):
        raise AssertionError("X**4 != -theta**2 X**2, or the blocks of exp(X) are not Rodrigues and J_l(w) v")
    steps, C, K, x = so3.half_angle_quaternion_steps()
    msteps, R = so3.quaternion_matrix_steps(C, x)
    fwd = jac.left_jacobian_kernel().steps
    a, b = sp.symbols("a b")
    if not jl_as_projection_holds():
        raise AssertionError("J_l != (sin t/t) I + a S + b w w^T")
    wv, dv, sa = sp.symbols("wv0:3"), sp.Symbol("dwv"), sp.Symbol("sinc")
    # J_l v = (sin t/t) v + a w x v + b (w.v) w, sin t/t = 2 K C: near pi, v + b S^2 v would cancel
    tvec = [sa * vi + a * ci + b * dv * wi for vi, ci, wi in zip(V, wv, W)]
    z, one = sp.Integer(0), sp.Integer(1)
    out = (*R[0:3], tvec[0], *R[3:6], tvec[1], *R[6:9], tvec[2], z, z, z, one)
    return Kernel(
        name="se3_exp",
        summary="[[R, t], [0, 1]]: R = exp_map(w) (its half-angle quaternion), t = J_l(w) v = (sin t/t) v + a w x v + b (w.v) w with left_jacobian's a, b.",
        inputs=(Input("xi", (6,), XI, (Finite(ROTVEC_MAGNITUDE, ROTVEC_REASON),)),),
        steps=(*steps, *msteps, fwd[-2], fwd[-1], Let(sa, 2 * K * C),
               *(Let(s, e) for s, e in zip(wv, _cross(W, V))),
               Let(dv, sum(wi * vi for wi, vi in zip(W, V)))),
        outputs=(("T", (4, 4), out),),
    )


@kernel_factory
def log_rt_kernel() -> Kernel:
    """``w = log_map(R)`` (its steps, robust near pi), then ``v = J_l(w)^-1 t = t - w x t / 2 + c w x (w x t)``
    with the SO(3) inverse's ``c`` (its steps, renamed: they bind names log_map's steps bind too)."""
    lg = so3.log_kernel()
    (_, _, wout), = lg.outputs
    if not all(isinstance(wi, sp.Symbol) for wi in wout):
        raise AssertionError("log_map's outputs are no longer bound symbols")
    # the inverse Jacobian's coefficient of the computed w, as left_jacobian_inv computes it of its input
    hsteps, _, _, x = so3.half_angle_quaternion_steps(wout)
    hsteps = [s for s in hsteps if not (isinstance(s, Let) and s.target in x)]
    cstep = jac.left_jacobian_inv_kernel().steps[-1]
    jsteps, m = _renamed([*hsteps, cstep], "j_")
    c = m[sp.Symbol("c")]
    wt, wwt = sp.symbols("wt0:3"), sp.symbols("wwt0:3")
    v = [ti - ci / 2 + c * ei for ti, ci, ei in zip(T_SYMBOLS, wt, wwt)]
    return Kernel(
        name="se3_log_rt",
        summary="xi = (w, v): w = log_map(R) (|w| <= pi), v = J_l(w)^-1 t = t - w x t/2 + c w x (w x t) with left_jacobian_inv's c.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())), Input("t", (3,), T_SYMBOLS)),
        steps=(*lg.steps, *jsteps,
               *(Let(s, e) for s, e in zip(wt, _cross(wout, T_SYMBOLS))),
               *(Let(s, e) for s, e in zip(wwt, _cross(wout, wt)))),
        outputs=(("xi", (6,), (*wout, *v)),),
    )


@kernel_factory
def adjoint_rt_kernel() -> Kernel:
    # adjoint_holds() (15 s of SymPy) is checked in tests/test_se3.py, not on every generation
    return Kernel(
        name="se3_adjoint_rt",
        summary="Ad(T) = [[R, 0], [hat(t) R, R]] in the (w, v) order.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())), Input("t", (3,), T_SYMBOLS)),
        steps=(),
        outputs=(("Ad", (6, 6), tuple(adjoint(so3.Rm, T_SYMBOLS))),),
    )


def _jacobian_kernel(name: str, sign: int) -> Kernel:
    d = sp.Symbol("dwv")
    qsteps, Q = _q_entries(sign, d)
    a, b = sp.symbols("a b")
    J = list(jac.ch_matrix((sp.Integer(1), sign * a, b)))
    side = "J_l" if sign > 0 else "J_r(xi) = J_l(-xi)"
    return Kernel(
        name=name,
        summary=f"{side} = [[J, 0], [Q, J]]: J the SO(3) one, Q = {'' if sign > 0 else '-'}a V + b (W V + V W) "
                f"{'+' if sign > 0 else '-'} e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1.",
        inputs=(Input("xi", (6,), XI, (Finite(JACOBIAN_MAGNITUDE),)),),
        steps=(*_coefficient_steps(False), Let(d, sum(wi * vi for wi, vi in zip(W, V))), *qsteps),
        outputs=(("J", (6, 6), _block(J, Q)),),
    )


def _inverse_kernel(name: str, sign: int) -> Kernel:
    d = sp.Symbol("dwv")
    qsteps, Q = _q_entries(sign, d)
    c = sp.Symbol("c")
    Ji = list(jac.ch_matrix((sp.Integer(1), -sign * sp.Rational(1, 2), c)))
    jn = sp.symbols("ji0:9")
    qn = sp.symbols("qq0:9")
    pn = sp.symbols("pq0:9")
    mn = sp.symbols("mq0:9")
    Jm, Qm, Pm = sp.Matrix(3, 3, jn), sp.Matrix(3, 3, qn), sp.Matrix(3, 3, pn)
    P = Qm * Jm
    M = Jm * Pm
    side = "J_l^-1" if sign > 0 else "J_r^-1"
    return Kernel(
        name=name,
        summary=f"{side} = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as "
                f"se3_{'left' if sign > 0 else 'right'}_jacobian's; |w| < 2 pi (checked by the API).",
        inputs=(Input("xi", (6,), XI, (Finite(JACOBIAN_MAGNITUDE),)),),
        steps=(*_coefficient_steps(True), Let(d, sum(wi * vi for wi, vi in zip(W, V))), *qsteps,
               *(Let(s, e) for s, e in zip(jn, Ji)), *(Let(s, e) for s, e in zip(qn, Q)),
               *(Let(s, e) for s, e in zip(pn, P)), *(Let(s, -e) for s, e in zip(mn, M))),
        outputs=(("J", (6, 6), _block(jn, mn)),),
    )


@kernel_factory
def left_jacobian_kernel() -> Kernel:
    return _jacobian_kernel("se3_left_jacobian", +1)


@kernel_factory
def right_jacobian_kernel() -> Kernel:
    return _jacobian_kernel("se3_right_jacobian", -1)


@kernel_factory
def left_jacobian_inv_kernel() -> Kernel:
    return _inverse_kernel("se3_left_jacobian_inv", +1)


@kernel_factory
def right_jacobian_inv_kernel() -> Kernel:
    return _inverse_kernel("se3_right_jacobian_inv", -1)


KERNELS = (hat_kernel, exp_kernel, log_rt_kernel, adjoint_rt_kernel, left_jacobian_kernel, right_jacobian_kernel,
           left_jacobian_inv_kernel, right_jacobian_inv_kernel)

assert math.isclose(INVERSE_NORM_BOUND, 2 * math.pi)
