"""The reference formulas, written once from the mathematics over a number context: :data:`MP50`
(50-digit mpmath, one input at a time: the ``mp_*`` references) and :data:`LD80` (the 80-bit long
double screen, a batch of rows at a time: the ``_ld_*`` references), with the error measures in eps.

A formula takes the context first and uses only its operations (``ctx.sin``, ``ctx.parts``,
``ctx.matmul``, ...) and Python's arithmetic; ``mp_exp = partial(exp_ref, MP50)`` and
``_ld_exp`` (which converts its float64 rows first) are the names the rest of the package calls.
Each context implements an operation with the very calls its references always made (mpmath's
matrix product, NumPy's ``np.sum`` for a norm, ...), so the values are the same to the last bit."""
from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import partial
from typing import Any, Protocol, cast

import mpmath  # type: ignore[import-untyped]
import numpy as np

from .. import conventions

mpmath.mp.dps = 50
mp = mpmath.mp
EPS = float(np.finfo(np.float64).eps)

# Screening precision: ``np.longdouble`` is the x87 80-bit format on x86-64 Linux (64-bit
# significand, ``np.finfo(np.longdouble).nmant == 63``); :func:`screening_precision` checks it.
# Its rounding (2**-64) is 1/4096 of float64's eps, so a screened error is right to about
# 0.001 eps -- enough to rank candidates; mpmath decides.
LD = np.longdouble
PI_LD = LD("3.14159265358979323846264338327950288")
#: Inputs within this distance of pi (angle) are ambiguous after rounding: there the antipodal
#: representative (-q, -axis, w - 2 pi w/|w|) is accepted too (64 eps, far above the few-eps
#: uncertainty of the rounded input's angle, far below any real error).
TOL_PI = 64 * EPS

# What a formula handles, by context: a number is an mpf (MP50) or an (n,) long-double array, one
# value per row (LD80); a vector a list of mpf or an (n, k) array; a matrix an mpmath matrix or an
# (n, 3, 3) array.  mpmath has no types to check them by, hence Any.
Num = Any
Vec = Any
Mat = Any
LDArray = np.ndarray[Any, np.dtype[np.longdouble]]
F64Array = np.ndarray[Any, np.dtype[np.float64]]


# ---------------------------------------------------------------------------------------------
# the two contexts
# ---------------------------------------------------------------------------------------------
class NumberContext(Protocol):
    """The operations the reference formulas are written in.  A number is one value (:data:`MP50`)
    or one value per row of a batch (:data:`LD80`); a comparison gives a bool or a bool per row,
    which only :meth:`where` consumes, so one formula serves both.  Plain Python numbers in a
    formula are exact constants of either."""

    pi: Num  # at the context's precision
    tol_pi: Num  # TOL_PI
    zero: Num

    def sqrt(self, x: Num, /) -> Num: ...
    def sin(self, x: Num, /) -> Num: ...
    def cos(self, x: Num, /) -> Num: ...
    def atan2(self, y: Num, x: Num, /) -> Num: ...
    def mod(self, x: Num, m: Num, /) -> Num: ...  # in [0, m)
    def signbit(self, x: Num, /) -> Any: ...
    # sqrt(x*x + y*y) as written: the references never called a library hypot
    def hypot(self, x: Num, y: Num) -> Num: ...
    # ``a`` where ``cond`` holds, else ``b``; a per-row ``cond`` picks whole rows of vectors and
    # matrices.  Both are evaluated, so their denominators are made safe with a where of their own.
    def where(self, cond: Any, a: Any, b: Any) -> Any: ...
    # A denominator whose zero rows are not used: a batch computes every row, so it gives 1 there;
    # one input at a time it is left to raise.
    def guard(self, t: Num) -> Num: ...
    def parts(self, v: Vec) -> Sequence[Num]: ...  # the components
    def vec(self, comps: Sequence[Any]) -> Vec: ...
    def tail(self, q: Vec) -> Vec: ...  # components 1.. (a quaternion's vector part)
    def norm(self, v: Vec) -> Num: ...
    def max_abs(self, v: Vec) -> Num: ...
    def scale(self, k: Num, v: Vec) -> Vec: ...  # k v
    # v a / s and (a / b)**2, each context in the rounding order its references have always had
    # (mpmath per component a x / s and a**2 / b**2; the batch one a / s per row, (a / b)**2)
    def ratio_scale(self, a: Num, s: Num, v: Vec) -> Vec: ...
    def sq_ratio(self, a: Num, b: Num) -> Num: ...
    def mat(self, rows: Sequence[Sequence[Any]]) -> Mat: ...
    def entry(self, M: Mat, i: int, j: int) -> Num: ...
    def eye(self) -> Mat: ...
    def matmul(self, A: Mat, B: Mat) -> Mat: ...
    def mscale(self, k: Num, M: Mat) -> Mat: ...  # k M
    def outer(self, v: Vec) -> Mat: ...  # v v^T


class _MPContext:
    """mpmath at ``mp.dps = 50``, one input: vectors are lists of mpf, matrices ``mp.matrix``."""

    pi = mp.pi  # mpmath's lazy constant: evaluated at the working precision of each use
    tol_pi = TOL_PI
    zero = mp.mpf(0)
    sqrt, sin, cos, atan2 = staticmethod(mp.sqrt), staticmethod(mp.sin), staticmethod(mp.cos), staticmethod(mp.atan2)

    def mod(self, x: Num, m: Num, /) -> Num:
        return x % m

    def signbit(self, x: Num, /) -> Any:
        return x < 0

    def hypot(self, x: Num, y: Num) -> Num:
        return mp.sqrt(x * x + y * y)

    def where(self, cond: Any, a: Any, b: Any) -> Any:
        return a if cond else b

    def guard(self, t: Num) -> Num:
        return t

    def parts(self, v: Vec) -> Sequence[Num]:
        return list(v)

    def vec(self, comps: Sequence[Any]) -> Vec:
        return list(comps)

    def tail(self, q: Vec) -> Vec:
        return list(q[1:])

    def norm(self, v: Vec) -> Num:
        return mp.sqrt(sum(x * x for x in v))

    def max_abs(self, v: Vec) -> Num:
        return max(abs(x) for x in v)

    def scale(self, k: Num, v: Vec) -> Vec:
        return [k * x for x in v]

    def ratio_scale(self, a: Num, s: Num, v: Vec) -> Vec:
        return [a * x / s for x in v]

    def sq_ratio(self, a: Num, b: Num) -> Num:
        return a**2 / b**2

    def mat(self, rows: Sequence[Sequence[Any]]) -> Mat:
        return mp.matrix([list(r) for r in rows])

    def entry(self, M: Mat, i: int, j: int) -> Num:
        return M[i, j]

    def eye(self) -> Mat:
        return mp.eye(3)

    def matmul(self, A: Mat, B: Mat) -> Mat:
        return A * B

    def mscale(self, k: Num, M: Mat) -> Mat:
        return k * M

    def outer(self, v: Vec) -> Mat:
        V = mp.matrix(list(v))
        return V * V.T


class _LDContext:
    """NumPy long double, a batch: numbers are (n,) arrays, vectors (n, k), matrices (n, 3, 3)."""

    pi = PI_LD
    tol_pi = LD(TOL_PI)
    zero = LD(0)
    sqrt, sin, cos, atan2, mod, signbit = np.sqrt, np.sin, np.cos, np.arctan2, np.mod, np.signbit

    def hypot(self, x: Num, y: Num) -> Num:
        return np.sqrt(x * x + y * y)

    def where(self, cond: Any, a: Any, b: Any) -> Any:
        c = np.asarray(cond)
        nd = max(np.ndim(a), np.ndim(b))
        return np.where(c.reshape(c.shape + (1,) * (nd - c.ndim)) if nd > c.ndim else c, a, b)

    def guard(self, t: Num) -> Num:
        return np.where(t > 0, t, LD(1))

    def parts(self, v: Vec) -> Sequence[Num]:
        return list(np.moveaxis(v, -1, 0))

    @staticmethod
    def _stack(entries: Sequence[Any]) -> Any:
        arrays = [e for e in entries if isinstance(e, np.ndarray)]
        dt = np.result_type(*arrays) if arrays else LD
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
        return np.stack([np.broadcast_to(np.asarray(e, dtype=dt), shape) for e in entries], axis=-1)

    def vec(self, comps: Sequence[Any]) -> Vec:
        return self._stack(comps)

    def tail(self, q: Vec) -> Vec:
        return q[..., 1:]

    def norm(self, v: Vec) -> Num:
        return np.sqrt(np.sum(v * v, axis=-1))

    def max_abs(self, v: Vec) -> Num:
        return np.abs(v).max(axis=-1)

    def scale(self, k: Num, v: Vec) -> Vec:
        return k[..., None] * v

    def ratio_scale(self, a: Num, s: Num, v: Vec) -> Vec:
        return (a / s)[..., None] * v

    def sq_ratio(self, a: Num, b: Num) -> Num:
        return (a / b) ** 2

    def mat(self, rows: Sequence[Sequence[Any]]) -> Mat:
        flat = self._stack([e for r in rows for e in r])
        return flat.reshape(flat.shape[:-1] + (len(rows), len(rows[0])))

    def entry(self, M: Mat, i: int, j: int) -> Num:
        return M[..., i, j]

    def eye(self) -> Mat:
        return np.eye(3, dtype=LD)

    def matmul(self, A: Mat, B: Mat) -> Mat:
        return A @ B

    def mscale(self, k: Num, M: Mat) -> Mat:
        return k[..., None, None] * M

    def outer(self, v: Vec) -> Mat:
        return v[..., :, None] * v[..., None, :]


MP50: NumberContext = _MPContext()
LD80: NumberContext = _LDContext()


# ---------------------------------------------------------------------------------------------
# the formulas (written from the mathematics, not from the generated code)
# ---------------------------------------------------------------------------------------------
def hat_ref(ctx: NumberContext, w: Vec) -> Mat:
    """The skew matrix ``S`` with ``S x = w x x``."""
    a, b, c = ctx.parts(w)
    return ctx.mat([[0, -c, b], [c, 0, -a], [-b, a, 0]])


def exp_ref(ctx: NumberContext, w: Vec) -> Mat:
    """Rodrigues: I + sin(t)/t S + 2 sin(t/2)^2/t^2 S^2 (the half-angle form keeps tiny t exact;
    t = 0: A = 1, B = 1/2)."""
    t = ctx.norm(w)
    nz = t > 0
    safe = ctx.where(nz, t, 1)
    A = ctx.where(nz, ctx.sin(safe) / safe, 1)
    B = ctx.where(nz, 2 * ctx.sq_ratio(ctx.sin(safe / 2), safe), 0.5)
    S = hat_ref(ctx, w)
    return ctx.eye() + ctx.mscale(A, S) + ctx.mscale(B, ctx.matmul(S, S))


def principal_ref(ctx: NumberContext, w: Vec) -> Vec:
    """The principal rotation vector (|w| <= pi) of the rotation exp(w)."""
    t = ctx.norm(w)
    r = ctx.mod(t, 2 * ctx.pi)
    r = ctx.where(r > ctx.pi, r - 2 * ctx.pi, r)
    return ctx.ratio_scale(r, ctx.where(t > 0, t, 1), w)  # t = 0: r = 0, and w is 0 already


def near_pi_ref(ctx: NumberContext, wp: Vec) -> Any:
    """Whether ``|wp|`` is within :data:`TOL_PI` of pi."""
    return abs(ctx.norm(wp) - ctx.pi) <= ctx.tol_pi


def antipode_ref(ctx: NumberContext, wp: Vec) -> Vec:
    """``wp - 2 pi wp/|wp|``: the other rotation vector of the same rotation at angle pi."""
    t = ctx.guard(ctx.norm(wp))
    return ctx.vec([x - 2 * ctx.pi * x / t for x in ctx.parts(wp)])


def rot_ref(ctx: NumberContext, k: int, a: Num) -> Mat:
    """The rotation by ``a`` about coordinate axis ``k`` (0, 1, 2 = x, y, z)."""
    c, s = ctx.cos(a), ctx.sin(a)
    rows = (
        [[1, 0, 0], [0, c, -s], [0, s, c]],
        [[c, 0, s], [0, 1, 0], [-s, 0, c]],
        [[c, -s, 0], [s, c, 0], [0, 0, 1]],
    )[k]
    return ctx.mat(rows)


def unit_ref(ctx: NumberContext, v: Vec) -> Vec:
    """``v / |v|``."""
    n = ctx.norm(v)
    return ctx.vec([x / n for x in ctx.parts(v)])


def scaled_ref(ctx: NumberContext, v: Vec) -> Vec:
    """``v`` divided by its largest |component| (the 80-bit axis and quaternion references start from it)."""
    m = ctx.max_abs(v)
    return ctx.vec([x / m for x in ctx.parts(v)])


def neg_ref(ctx: NumberContext, v: Vec) -> Vec:
    """``-v``."""
    return ctx.vec([-x for x in ctx.parts(v)])


def w_nonneg_ref(ctx: NumberContext, q: Vec) -> Vec:
    """``q`` or ``-q``, whichever has ``w >= 0``."""
    return ctx.where(ctx.parts(q)[0] < 0, neg_ref(ctx, q), q)


def axis_angle_ref(ctx: NumberContext, v: Vec, t: Num) -> Mat:
    """cos t I + sin t S + 2 sin(t/2)^2 v v^T for the unit axis ``v``."""
    c, s, h = ctx.cos(t), ctx.sin(t), 2 * ctx.sin(t / 2) ** 2
    return ctx.mscale(c, ctx.eye()) + ctx.mscale(s, hat_ref(ctx, v)) + ctx.mscale(h, ctx.outer(v))


def qmul_ref(ctx: NumberContext, p: Vec, q: Vec) -> Vec:
    """The Hamilton product ``p q``."""
    pw, px, py, pz = ctx.parts(p)
    qw, qx, qy, qz = ctx.parts(q)
    return ctx.vec([
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    ])


def quat_angle_ref(ctx: NumberContext, p: Vec, q: Vec) -> Num:
    """``2 atan2(|vec d|, |d_w|)`` of ``d = p* q``: the angle of the rotation from ``p`` to ``q`` (any
    non-zero ``p``, ``q``: ``d`` is that rotation times ``|p| |q|``)."""
    pw, px, py, pz = ctx.parts(p)
    d = qmul_ref(ctx, ctx.vec([pw, -px, -py, -pz]), q)
    return 2 * ctx.atan2(ctx.norm(ctx.tail(d)), abs(ctx.parts(d)[0]))


def rotvec_quat_ref(ctx: NumberContext, w: Vec) -> Vec:
    """(cos t/2, sin(t/2)/t w); for t <= pi this already has w >= 0."""
    t = ctx.norm(w)
    nz = t > 0
    safe = ctx.where(nz, t, 1)
    k = ctx.where(nz, ctx.sin(safe / 2) / safe, 0.5)
    return ctx.vec([ctx.cos(t / 2), *ctx.parts(ctx.scale(k, w))])


def quat_rotvec_ref(ctx: NumberContext, q: Vec) -> Vec:
    """2 atan2(|v|, |q_w|)/|v| sign(q_w) v: the rotation vector, |w| <= pi, of a (not necessarily
    unit) quaternion."""
    qw = ctx.parts(q)[0]
    v = ctx.tail(q)
    sg = ctx.where(ctx.signbit(qw), -1, 1)
    s = ctx.norm(v)
    nz = s > 0
    # v = 0: any finite factor gives the zero vector; sg * 2 keeps the signs of its zeros as before
    num = sg * ctx.where(nz, 2 * ctx.atan2(s, abs(qw)), 2)
    return ctx.ratio_scale(num, ctx.where(nz, s, 1), v)


def quat_mrp_ref(ctx: NumberContext, q: Vec) -> Vec:
    """Modified Rodrigues parameters ``sg v / (|q| + |q_w|)`` (``sg = -1`` where ``q_w < 0``): the
    stereographic projection of ``q / |q|`` with ``|p| <= 1``, of a (not necessarily unit) quaternion."""
    qw = ctx.parts(q)[0]
    sg = ctx.where(qw < 0, -1, 1)
    return ctx.ratio_scale(sg, ctx.norm(q) + abs(qw), ctx.tail(q))


def mrp_quat_ref(ctx: NumberContext, p: Vec) -> Vec:
    """The unit quaternion ``(1 - |p|^2, 2 p) / (1 + |p|^2)`` of modified Rodrigues parameters, ``w >= 0``."""
    s = sum(x * x for x in ctx.parts(p))
    d = 1 + s
    return w_nonneg_ref(ctx, ctx.vec([(1 - s) / d, *(2 * x / d for x in ctx.parts(p))]))


def euler_seq_ref(ctx: NumberContext, seq: str, ang: Vec) -> Mat:
    """The exact matrix of Euler angles: extrinsic 'ijk' is R_k(c) R_j(b) R_i(a), intrinsic 'IJK' is
    R_I(a) R_J(b) R_K(c) (rotations about fixed vs moving axes, scipy's definition)."""
    m = [rot_ref(ctx, _AXIS[c.lower()], a) for c, a in zip(seq, ctx.parts(ang))]
    mm = ctx.matmul
    return mm(mm(m[0], m[1]), m[2]) if seq.isupper() else mm(mm(m[2], m[1]), m[0])


def euler_seq_quat_ref(ctx: NumberContext, seq: str, ang: Vec) -> Vec:
    """The same product of elementary quaternions (cos a/2, sin a/2 e_axis), sign chosen w >= 0."""
    el = []
    for c, a in zip(seq, ctx.parts(ang)):
        e = [ctx.cos(a / 2), ctx.zero, ctx.zero, ctx.zero]
        e[1 + _AXIS[c.lower()]] = ctx.sin(a / 2)
        el.append(ctx.vec(e))
    q = qmul_ref(ctx, qmul_ref(ctx, el[0], el[1]), el[2]) if seq.isupper() else qmul_ref(ctx, qmul_ref(ctx, el[2], el[1]), el[0])
    return w_nonneg_ref(ctx, q)


def euler_angles_ref(ctx: NumberContext, seq: str, R: Mat) -> Vec:
    """The Euler angles (Tait-Bryan beta in [-pi/2, pi/2], proper in [0, pi]) of a rotation matrix."""
    rows = [[ctx.entry(R, r, c) for c in range(3)] for r in range(3)]
    return ctx.vec(_extract(rows, seq, ctx.atan2, ctx.hypot))


def slerp_ref(ctx: NumberContext, p: Vec, q: Vec, t: Num, other_arc: bool = False) -> tuple[Vec, Any]:
    """p exp(t log(p* q)) for the unit p, q of the keys, on the shorter arc (d = +-p* q with d_w >= 0;
    ``other_arc``: d_w <= 0): log d = (0, phi u), phi = atan2(|d_v|, d_w), u = d_v/|d_v|;
    exp(t log d) = (cos t phi, sin t phi u).  Also: whether |d_w| <= 64 eps (both arcs accepted)."""
    p, q = unit_ref(ctx, p), unit_ref(ctx, q)
    pw, px, py, pz = ctx.parts(p)
    d = qmul_ref(ctx, ctx.vec([pw, -px, -py, -pz]), q)
    d = ctx.where((ctx.parts(d)[0] < 0) != other_arc, neg_ref(ctx, d), d)
    dw, dv = ctx.parts(d)[0], ctx.tail(d)
    s = ctx.norm(dv)
    phi = ctx.atan2(s, dw)
    nz = s > 0
    ev = ctx.ratio_scale(ctx.where(nz, ctx.sin(t * phi), 0), ctx.where(nz, s, 1), dv)
    return qmul_ref(ctx, p, ctx.vec([ctx.cos(t * phi), *ctx.parts(ev)])), abs(dw) <= ctx.tol_pi


# ---------------------------------------------------------------------------------------------
# mpmath references, one input (50 digits)
# ---------------------------------------------------------------------------------------------
def _mpv(x: Any) -> list[Any]:
    return [mp.mpf(float(v)) for v in np.ravel(x)]


mp_hat = partial(hat_ref, MP50)
mp_exp = partial(exp_ref, MP50)
mp_rx = partial(rot_ref, MP50, 0)
mp_ry = partial(rot_ref, MP50, 1)
mp_rz = partial(rot_ref, MP50, 2)
mp_qmul = partial(qmul_ref, MP50)
mp_quat_angle = partial(quat_angle_ref, MP50)
mp_rotvec_quat = partial(rotvec_quat_ref, MP50)
mp_euler_seq = partial(euler_seq_ref, MP50)
mp_euler_seq_quat = partial(euler_seq_quat_ref, MP50)
mp_slerp = partial(slerp_ref, MP50)
_mp_principal = partial(principal_ref, MP50)
_mp_near_pi = partial(near_pi_ref, MP50)
_mp_antipode = partial(antipode_ref, MP50)
_mp_neg = partial(neg_ref, MP50)
_mp_scaled = partial(scaled_ref, MP50)
_mp_unit = partial(unit_ref, MP50)


def mp_euler(ang: Vec) -> Mat:
    """Rz(g) Ry(b) Rx(a) (the default sequence 'xyz')."""
    return euler_seq_ref(MP50, "xyz", ang)


def mp_axis_angle(axis: Vec, t: Num) -> Mat:
    """The rotation about ``axis / |axis|`` by ``t``."""
    return axis_angle_ref(MP50, unit_ref(MP50, axis), t)


def mp_quat_rotvec(q: Vec) -> Vec:
    """Rotation vector, |w| <= pi, of a (not necessarily unit) quaternion."""
    return quat_rotvec_ref(MP50, q)


def mp_quat_mrp(q: Vec) -> Vec:
    """Modified Rodrigues parameters (``|p| <= 1``) of a (not necessarily unit) quaternion."""
    return quat_mrp_ref(MP50, q)


def mp_mrp_quat(p: Vec) -> Vec:
    """The unit quaternion (``w >= 0``) of modified Rodrigues parameters."""
    return mrp_quat_ref(MP50, p)


def _mp_unit_quat_rotvec(q: Vec) -> Vec:
    return quat_rotvec_ref(MP50, scaled_ref(MP50, q))


def mp_euler_angles(seq: str, R: Mat) -> Vec:
    """The exact Euler angles (Tait-Bryan beta in [-pi/2, pi/2], proper in [0, pi]) of an exact R."""
    return euler_angles_ref(MP50, seq, R)


def mp_log(R: Mat) -> Vec:
    """Rotation vector of an (exact) rotation matrix: atan2 for the angle, the antisymmetric part
    for the axis, the symmetric part near pi.  Used to cross-check the reference itself."""
    a = [(R[2, 1] - R[1, 2]) / 2, (R[0, 2] - R[2, 0]) / 2, (R[1, 0] - R[0, 1]) / 2]
    c = (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2
    s = mp.sqrt(sum(x * x for x in a))
    t = mp.atan2(s, c)
    if s == 0 and c > 0:
        return [mp.mpf(0)] * 3
    if c > -0.5:
        return [t / s * x for x in a]
    P = [[(R[i, j] + R[j, i]) / 2 - (c if i == j else 0) for j in range(3)] for i in range(3)]
    k = max(range(3), key=lambda i: P[i][i])
    col = [P[i][k] for i in range(3)]
    n = mp.sqrt(sum(x * x for x in col))
    sg = -1 if a[k] < 0 else 1
    return [sg * t * x / n for x in col]


# The 80-bit screen expands q x q* into the usual polynomial of a max-scaled q (below); the
# reference keeps the Hamilton product, the definition itself.  They round differently, so each
# stays the formula it is.
def mp_quat_matrix(q: Vec) -> Mat:
    """The matrix of x -> q (0, x) q* / |q|^2, column by column from the Hamilton product."""
    n2 = sum(c * c for c in q)
    conj = [q[0], -q[1], -q[2], -q[3]]
    cols = []
    for e in range(3):
        x = [mp.mpf(0)] * 4
        x[e + 1] = mp.mpf(1)
        r = mp_qmul(mp_qmul(q, x), conj)
        cols.append([r[1] / n2, r[2] / n2, r[3] / n2])
    return mp.matrix([[cols[j][i] for j in range(3)] for i in range(3)])


def _flat(M: Any) -> list[Any]:
    return [M[i, j] for i in range(3) for j in range(3)] if isinstance(M, mp.matrix) else list(M)


def _round(M: Any) -> F64Array:
    """float64 rounding of an exact matrix/vector, as an ndarray of the natural shape."""
    if isinstance(M, mp.matrix):
        return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])
    return np.array([float(x) for x in M])


def err_eps(out: Any, ref: Any) -> float:
    """max |out - ref| / eps, ``out`` float64 (any shape), ``ref`` mpmath (matrix or list)."""
    o = _mpv(out)
    r = _flat(ref)
    return float(max(abs(a - b) for a, b in zip(o, r)) / EPS)


def _wrap_angle(ctx: NumberContext, d: Num) -> Num:
    """``d`` taken to ``[-pi, pi)``."""
    return ctx.mod(d + ctx.pi, 2 * ctx.pi) - ctx.pi


def angle_err_eps(out: Any, ref: Any) -> float:
    """Like :func:`err_eps` for angles: differences are taken modulo 2 pi."""
    worst = mp.mpf(0)
    for a, b in zip(_mpv(out), ref):
        worst = max(worst, abs(_wrap_angle(MP50, a - b)))
    return float(worst / EPS)


def _mp_err(out: Any, refs: Sequence[Any]) -> float:
    return min(err_eps(out, r) for r in refs)


def mp_polar(R: Any) -> Mat:
    """The rotation nearest (Frobenius) to a nearly orthogonal ``R``: Newton's ``Q <- (Q + Q^-T)/2``
    until it moves by less than 1e-45 (quadratic convergence: three or four steps from an eps)."""
    Q = mp.matrix(R)
    for _ in range(12):
        N = (Q + mp.inverse(Q).T) / 2
        done = max(abs(x) for x in _flat(N - Q)) < mp.mpf(10) ** -45
        Q = N
        if done:
            break
    return Q


def mp_distance(R1: Any, R2: Any) -> Num:
    """Geodesic distance between the rotations nearest to ``R1`` and ``R2``: ``atan2(|a|, c)`` for
    ``M = P1^T P2``, ``a = vee(M - M^T)/2``, ``c = (tr M - 1)/2`` (exact rotations to 45 digits)."""
    M = mp_polar(R1).T * mp_polar(R2)
    a = [(M[2, 1] - M[1, 2]) / 2, (M[0, 2] - M[2, 0]) / 2, (M[1, 0] - M[0, 1]) / 2]
    return mp.atan2(mp.sqrt(sum(x * x for x in a)), (M[0, 0] + M[1, 1] + M[2, 2] - 1) / 2)


def _mp_canon_refs(q: Vec) -> list[Vec]:
    """[q] with w >= 0, and -q too where |q_w| <= 64 eps (the sign is decided by a rounded w)."""
    q = w_nonneg_ref(MP50, q)
    return [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q]


# ---------------------------------------------------------------------------------------------
# 80-bit references for the adversarial search, a batch of rows
# ---------------------------------------------------------------------------------------------
# The stress set is a list; the search samples millions of inputs weighted toward every singular
# region, screens them against these, refines the worst by a few ulps, and confirms the top
# candidates in 50-digit mpmath (the only figures it reports).


def _ld(x: Any) -> LDArray:
    return np.asarray(x).astype(LD)


_ld_norm = LD80.norm
_ld_hat = partial(hat_ref, LD80)
_ld_qmul = partial(qmul_ref, LD80)
_ld_quat_angle = partial(quat_angle_ref, LD80)
_ld_rx = partial(rot_ref, LD80, 0)
_ld_ry = partial(rot_ref, LD80, 1)
_ld_rz = partial(rot_ref, LD80, 2)
_ld_rot_axis = partial(rot_ref, LD80)
_near_pi = partial(near_pi_ref, LD80)
_antipode = partial(antipode_ref, LD80)


def _ld_exp(w: Any) -> LDArray:
    """Rodrigues in 80 bits: I + sin t/t S + 2 sin^2(t/2)/t^2 S^2 (t = 0: A = 1, B = 1/2)."""
    return cast(LDArray, exp_ref(LD80, _ld(w)))


def _principal(w: Any) -> LDArray:
    """The principal rotation vector (|w| <= pi) of the rotation exp(w), in 80 bits."""
    return cast(LDArray, principal_ref(LD80, _ld(w)))


def _ld_euler(ang: Any) -> LDArray:
    return cast(LDArray, euler_seq_ref(LD80, "xyz", _ld(ang)))


def _ld_axis_angle(axis: Any, t: Any) -> LDArray:
    return cast(LDArray, axis_angle_ref(LD80, unit_ref(LD80, scaled_ref(LD80, _ld(axis))), _ld(t)))


def _ld_quat_matrix(q: Any) -> LDArray:
    q = scaled_ref(LD80, _ld(q))
    w, x, y, z = np.moveaxis(q, -1, 0)
    n2 = w * w + x * x + y * y + z * z
    M = np.stack(
        [
            w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z,
        ],
        axis=-1,
    ) / n2[:, None]
    return cast(LDArray, M.reshape(-1, 3, 3))


def _ld_rotvec_quat(w: Any) -> LDArray:
    """(cos t/2, sin(t/2)/t w), negated where cos t/2 < 0."""
    return cast(LDArray, w_nonneg_ref(LD80, rotvec_quat_ref(LD80, _ld(w))))


def _ld_quat_rotvec(q: Any) -> LDArray:
    """2 atan2(|v|, |q_w|)/|v| sign(q_w) v: |w| <= pi."""
    return cast(LDArray, quat_rotvec_ref(LD80, scaled_ref(LD80, _ld(q))))


def _ld_quat_mrp(q: Any) -> LDArray:
    """80-bit :func:`mp_quat_mrp` of the max-scaled ``q``."""
    return cast(LDArray, quat_mrp_ref(LD80, scaled_ref(LD80, _ld(q))))


def _ld_mrp_quat(p: Any) -> LDArray:
    """80-bit :func:`mp_mrp_quat`."""
    return cast(LDArray, mrp_quat_ref(LD80, _ld(p)))


def _abs_err(out: Any, ref: Any) -> F64Array:
    """max |out - ref| / eps per row (out float64, ref longdouble), rows flattened."""
    n = out.shape[0]
    return cast(F64Array, (np.abs(_ld(out).reshape(n, -1) - ref.reshape(n, -1)).max(axis=1) / LD(EPS)).astype(np.float64))


def _angle_err(out: Any, ref: Any) -> F64Array:
    n = out.shape[0]
    d = _wrap_angle(LD80, _ld(out).reshape(n, -1) - ref.reshape(n, -1))
    return cast(F64Array, (np.abs(d).max(axis=1) / LD(EPS)).astype(np.float64))


def _ld_polar(R: Any) -> LDArray:
    """The nearest rotation to nearly orthogonal matrices: two Newton-Schulz steps
    ``Q (3 I - Q^T Q)/2`` (quadratic: an eps-sized defect becomes 1e-32, below 80-bit rounding)."""
    Q = _ld(R)
    for _ in range(2):
        Q = Q @ (3 * np.eye(3, dtype=LD) - np.swapaxes(Q, -1, -2) @ Q) / 2
    return Q


# Not mp_distance's formula: in 80 bits, atan2 of the trace loses the digits at 0 and pi that
# this one keeps; the 50-digit reference has digits to spare.
def _ld_distance(R1: Any, R2: Any) -> LDArray:
    """The angle of ``P1^T P2`` for the polar factors, in 80 bits: ``2 atan2(|D|^2, 2 |vee(P1^T D - D^T P1)|)``
    with ``D = P2 - P1`` (for exact rotations every formula agrees; this one keeps the digits at 0 and pi)."""
    P1, P2 = _ld_polar(R1), _ld_polar(R2)
    D = P2 - P1
    X = np.swapaxes(P1, -1, -2) @ D
    X = X - np.swapaxes(X, -1, -2)
    a = np.stack([X[:, 2, 1], X[:, 0, 2], X[:, 1, 0]], axis=-1)
    return cast(LDArray, 2 * np.arctan2(np.sum(D * D, axis=(1, 2)), 2 * _ld_norm(a)))


def _ld_euler_seq1(seq: str, ang: Any) -> LDArray:
    return cast(LDArray, euler_seq_ref(LD80, seq, _ld(ang)))


def _ld_euler_seq_quat1(seq: str, ang: Any) -> LDArray:
    return cast(LDArray, euler_seq_quat_ref(LD80, seq, _ld(ang)))


def _ld_euler_angles1(seq: str, R: Any) -> LDArray:
    return cast(LDArray, euler_angles_ref(LD80, seq, R))


def _ld_canon_err(out: Any, ref: Any) -> F64Array:
    ref = w_nonneg_ref(LD80, ref)
    e = _abs_err(out, ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(out[alt], -ref[alt]))
    return e


def _ld_unit(q: Any) -> LDArray:
    return cast(LDArray, unit_ref(LD80, _ld(q)))


def _apply_ref_ld(q: Any, v: Any, inverse: bool) -> LDArray:
    M = _ld_quat_matrix(q)
    if inverse:
        M = np.swapaxes(M, -1, -2)
    return (M @ _ld(v)[:, :, None])[:, :, 0]


def _ld_slerp(p: Any, q: Any, t: Any, other_arc: bool = False) -> tuple[LDArray, Any]:
    """80-bit :func:`mp_slerp`; ``other_arc``: along -d instead (the longer arc)."""
    return slerp_ref(LD80, _ld(p), _ld(q), _ld(t), other_arc)


def _pow2_scaled(q: Any) -> Any:
    """``q`` times the power of two that brings its largest component into [0.5, 1): exact, and it
    spares scipy the norm's overflow and underflow (it rejects such quaternions as zero)."""
    _, e = np.frexp(np.abs(q).max(axis=-1, keepdims=True))
    return np.ldexp(q, -e)


# ---------------------------------------------------------------------------------------------
# Euler sequences (all 24)
# ---------------------------------------------------------------------------------------------
#: The 24 sequences of :func:`rotations.euler_to_matrix` and friends; the search's parameter
#: ``seq`` is an index into this tuple (a float, so that the refinement can perturb it harmlessly:
#: it is rounded back).  Index 0 is the default ``'xyz'``.
EULER_SEQS = conventions.DEFAULT_FIRST
_AXIS = conventions.AXIS_INDEX


def _seq_index(params: dict[str, Any]) -> Any:
    """The sequence index of every row (a missing ``seq``, as in the first regression entries: 'xyz')."""
    s = params.get("seq")
    n = params["angles"].shape[0] if "angles" in params else params["q"].shape[0]
    return np.zeros(n, dtype=int) if s is None else np.rint(np.asarray(s, dtype=float)).astype(int)


def _parity(i: int, j: int, k: int) -> int:
    return 1 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


_is_proper = conventions.is_proper


def _extrinsic(seq: str) -> tuple[tuple[int, ...], bool]:
    """(extrinsic axes (i, j, k), reversed?) — intrinsic 'IJK' with (a, b, c) is extrinsic 'kji' with (c, b, a)."""
    ax = tuple(_AXIS[c.lower()] for c in seq)
    return (ax[::-1], True) if seq.isupper() else (ax, False)


def _extract(R: Any, seq: str, atan2: Callable[[Any, Any], Any], hypot: Callable[[Any, Any], Any]) -> list[Any]:
    """Euler angles of a rotation matrix (any R[i][j] indexable), from column i and row k (Tait-Bryan)
    or row i (proper) of R = R_k(g) R_j(b) R_i(a), p the parity of (i, j, k):
    Tait-Bryan: column i = (cos b cos g, p cos b sin g, -p sin b), row k = (-p sin b, p cos b sin a, cos b cos a)
    at (i, j, k); proper (i, j, i), k the third axis: column i = (cos b, sin b sin g, -p sin b cos g),
    row i = (cos b, sin b sin a, p sin b cos a)."""
    (i, j, k), rev = _extrinsic(seq)
    if i == k:
        k = 3 - i - j
        p = _parity(i, j, k)
        b = atan2(hypot(R[j][i], R[k][i]), R[i][i])
        g = atan2(R[j][i], -p * R[k][i])
        a = atan2(R[i][j], p * R[i][k])
    else:
        p = _parity(i, j, k)
        b = atan2(-p * R[k][i], hypot(R[i][i], R[j][i]))
        g = atan2(p * R[j][i], R[i][i])
        a = atan2(p * R[k][j], R[k][k])
    return [g, b, a] if rev else [a, b, g]


def _by_seq(idx: Any, f: Callable[..., Any], *arrays: Any, shape: tuple[int, ...], dtype: Any = LD) -> Any:
    """``f(seq, *rows_of_that_seq)`` for every sequence present, assembled in row order."""
    out = np.empty((idx.shape[0],) + shape, dtype=dtype)
    for k in np.unique(idx):
        m = idx == k
        out[m] = f(EULER_SEQS[k], *(a[m] for a in arrays))
    return out
