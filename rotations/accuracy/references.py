"""The reference formulas, written once from the mathematics: 50-digit mpmath (``mp_*``) and the
80-bit long double screen (``_ld_*``), with the error measures in eps."""
from __future__ import annotations

import mpmath
import numpy as np

from .. import conventions

mpmath.mp.dps = 50
mp = mpmath.mp
EPS = float(np.finfo(np.float64).eps)


# ---------------------------------------------------------------------------------------------
# mpmath references (written from the mathematics, not from the generated code)
# ---------------------------------------------------------------------------------------------
def _mpv(x):
    return [mp.mpf(float(v)) for v in np.ravel(x)]


def mp_hat(w):
    a, b, c = w
    z = mp.mpf(0)
    return mp.matrix([[z, -c, b], [c, z, -a], [-b, a, z]])


def mp_exp(w):
    """Rodrigues: I + sin(t)/t S + 2 sin(t/2)^2/t^2 S^2 (the half-angle form keeps tiny t exact)."""
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        A, B = mp.mpf(1), mp.mpf(1) / 2
    else:
        A, B = mp.sin(t) / t, 2 * mp.sin(t / 2) ** 2 / t**2
    S = mp_hat(w)
    return mp.eye(3) + A * S + B * (S * S)


def mp_log(R):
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


def mp_rx(a):
    c, s = mp.cos(a), mp.sin(a)
    return mp.matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def mp_ry(b):
    c, s = mp.cos(b), mp.sin(b)
    return mp.matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def mp_rz(g):
    c, s = mp.cos(g), mp.sin(g)
    return mp.matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def mp_euler(ang):
    a, b, g = ang
    return mp_rz(g) * mp_ry(b) * mp_rx(a)


def mp_axis_angle(axis, t):
    n = mp.sqrt(sum(x * x for x in axis))
    v = [x / n for x in axis]
    V = mp.matrix(v)
    return mp.cos(t) * mp.eye(3) + mp.sin(t) * mp_hat(v) + 2 * mp.sin(t / 2) ** 2 * (V * V.T)


def mp_qmul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return [
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    ]


def mp_quat_matrix(q):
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


def mp_rotvec_quat(w):
    """(cos t/2, sin(t/2)/t w); for t <= pi this already has w >= 0."""
    t = mp.sqrt(sum(x * x for x in w))
    k = mp.mpf(1) / 2 if t == 0 else mp.sin(t / 2) / t
    return [mp.cos(t / 2)] + [k * x for x in w]


def mp_quat_rotvec(q):
    """Rotation vector, |w| <= pi, of a (not necessarily unit) quaternion."""
    if q[0] < 0:
        q = [-c for c in q]
    s = mp.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    if s == 0:
        return [mp.mpf(0)] * 3
    t = 2 * mp.atan2(s, q[0])
    return [t * c / s for c in q[1:]]


def _flat(M):
    return [M[i, j] for i in range(3) for j in range(3)] if isinstance(M, mp.matrix) else list(M)


def _round(M):
    """float64 rounding of an exact matrix/vector, as an ndarray of the natural shape."""
    if isinstance(M, mp.matrix):
        return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])
    return np.array([float(x) for x in M])


def err_eps(out, ref):
    """max |out - ref| / eps, ``out`` float64 (any shape), ``ref`` mpmath (matrix or list)."""
    o = _mpv(out)
    r = _flat(ref)
    return float(max(abs(a - b) for a, b in zip(o, r)) / EPS)


def angle_err_eps(out, ref):
    """Like :func:`err_eps` for angles: differences are taken modulo 2 pi."""
    worst = mp.mpf(0)
    for a, b in zip(_mpv(out), ref):
        d = (a - b + mp.pi) % (2 * mp.pi) - mp.pi
        worst = max(worst, abs(d))
    return float(worst / EPS)


# ---------------------------------------------------------------------------------------------
# adversarial search
# ---------------------------------------------------------------------------------------------
# The stress set above is a list; the search below samples millions of inputs weighted toward
# every singular region, screens them against an 80-bit reference, refines the worst by a few
# ulps, and confirms the top candidates in 50-digit mpmath (the only figures it reports).
#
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


# -- 80-bit references ---------------------------------------------------------------------------
def _ld(x):
    return np.asarray(x).astype(LD)


def _ld_norm(v):
    return np.sqrt(np.sum(v * v, axis=-1))


def _ld_hat(w):
    z = np.zeros_like(w[..., 0])
    a, b, c = w[..., 0], w[..., 1], w[..., 2]
    return np.stack([z, -c, b, c, z, -a, -b, a, z], axis=-1).reshape(w.shape[:-1] + (3, 3))


def _ld_exp(w):
    """Rodrigues in 80 bits: I + sin t/t S + 2 sin^2(t/2)/t^2 S^2 (t = 0: A = 1, B = 1/2)."""
    w = _ld(w)
    t = _ld_norm(w)
    safe = np.where(t > 0, t, LD(1))
    A = np.where(t > 0, np.sin(safe) / safe, LD(1))
    B = np.where(t > 0, 2 * (np.sin(safe / 2) / safe) ** 2, LD(0.5))
    S = _ld_hat(w)
    return np.eye(3, dtype=LD) + A[:, None, None] * S + B[:, None, None] * (S @ S)


def _principal(w):
    """The principal rotation vector (|w| <= pi) of the rotation exp(w), in 80 bits."""
    w = _ld(w)
    t = _ld_norm(w)
    r = np.mod(t, 2 * PI_LD)
    r = np.where(r > PI_LD, r - 2 * PI_LD, r)
    return w * np.where(t > 0, r / np.where(t > 0, t, LD(1)), LD(1))[:, None]


def _ld_rx(a):
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([o, z, z, z, c, -s, z, s, c], -1).reshape(a.shape + (3, 3))


def _ld_ry(b):
    c, s, o, z = np.cos(b), np.sin(b), np.ones_like(b), np.zeros_like(b)
    return np.stack([c, z, s, z, o, z, -s, z, c], -1).reshape(b.shape + (3, 3))


def _ld_rz(g):
    c, s, o, z = np.cos(g), np.sin(g), np.ones_like(g), np.zeros_like(g)
    return np.stack([c, -s, z, s, c, z, z, z, o], -1).reshape(g.shape + (3, 3))


def _ld_euler(ang):
    ang = _ld(ang)
    return _ld_rz(ang[:, 2]) @ _ld_ry(ang[:, 1]) @ _ld_rx(ang[:, 0])


def _ld_axis_angle(axis, t):
    axis, t = _ld(axis), _ld(t)
    m = np.abs(axis).max(axis=1, keepdims=True)
    v = axis / m
    v = v / _ld_norm(v)[:, None]
    S = _ld_hat(v)
    c, s, h = np.cos(t), np.sin(t), 2 * np.sin(t / 2) ** 2
    return c[:, None, None] * np.eye(3, dtype=LD) + s[:, None, None] * S + h[:, None, None] * (v[:, :, None] * v[:, None, :])


def _ld_qmul(p, q):
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def _ld_quat_matrix(q):
    q = _ld(q)
    q = q / np.abs(q).max(axis=1, keepdims=True)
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
    return M.reshape(-1, 3, 3)


def _ld_rotvec_quat(w):
    """(cos t/2, sin(t/2)/t w), negated where cos t/2 < 0."""
    w = _ld(w)
    t = _ld_norm(w)
    safe = np.where(t > 0, t, LD(1))
    k = np.where(t > 0, np.sin(safe / 2) / safe, LD(0.5))
    q = np.concatenate([np.cos(t / 2)[:, None], k[:, None] * w], axis=1)
    return np.where(q[:, :1] < 0, -q, q)


def _ld_quat_rotvec(q):
    """2 atan2(|v|, |q_w|)/|v| sign(q_w) v: |w| <= pi."""
    q = _ld(q)
    q = q / np.abs(q).max(axis=1, keepdims=True)
    sg = np.where(np.signbit(q[:, 0]), LD(-1), LD(1))
    s = _ld_norm(q[:, 1:])
    safe = np.where(s > 0, s, LD(1))
    k = np.where(s > 0, 2 * np.arctan2(s, np.abs(q[:, 0])) / safe, 2 / np.abs(q[:, 0]))
    return (sg * k)[:, None] * q[:, 1:]


def _abs_err(out, ref):
    """max |out - ref| / eps per row (out float64, ref longdouble), rows flattened."""
    n = out.shape[0]
    return (np.abs(_ld(out).reshape(n, -1) - ref.reshape(n, -1)).max(axis=1) / LD(EPS)).astype(np.float64)


def _angle_err(out, ref):
    n = out.shape[0]
    d = _ld(out).reshape(n, -1) - ref.reshape(n, -1)
    d = np.mod(d + PI_LD, 2 * PI_LD) - PI_LD
    return (np.abs(d).max(axis=1) / LD(EPS)).astype(np.float64)


def _near_pi(w_principal):
    return np.abs(_ld_norm(w_principal) - PI_LD) <= LD(TOL_PI)


def _antipode(wp):
    t = _ld_norm(wp)
    return wp - (2 * PI_LD * wp / np.where(t > 0, t, LD(1))[:, None])


# -- 50-digit references for one input (from the mathematics: see the section above) -------------
def _mp_principal(w):
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        return list(w)
    r = t % (2 * mp.pi)
    if r > mp.pi:
        r -= 2 * mp.pi
    return [x * r / t for x in w]


def _mp_near_pi(wp):
    return abs(mp.sqrt(sum(x * x for x in wp)) - mp.pi) <= TOL_PI


def _mp_err(out, refs):
    return min(err_eps(out, r) for r in refs)


def _mp_neg(v):
    return [-x for x in v]


def _mp_antipode(wp):
    t = mp.sqrt(sum(x * x for x in wp))
    return [x - 2 * mp.pi * x / t for x in wp]


def _mp_scaled(q):
    m = max(abs(x) for x in q)
    return [x / m for x in q]


def _mp_unit_quat_rotvec(q):
    return mp_quat_rotvec(_mp_scaled(q))


def _ld_polar(R):
    """The nearest rotation to nearly orthogonal matrices: two Newton-Schulz steps
    ``Q (3 I - Q^T Q)/2`` (quadratic: an eps-sized defect becomes 1e-32, below 80-bit rounding)."""
    Q = _ld(R)
    for _ in range(2):
        Q = Q @ (3 * np.eye(3, dtype=LD) - np.swapaxes(Q, -1, -2) @ Q) / 2
    return Q


def _ld_distance(R1, R2):
    """The angle of ``P1^T P2`` for the polar factors, in 80 bits: ``2 atan2(|D|^2, 2 |vee(P1^T D - D^T P1)|)``
    with ``D = P2 - P1`` (for exact rotations every formula agrees; this one keeps the digits at 0 and pi)."""
    P1, P2 = _ld_polar(R1), _ld_polar(R2)
    D = P2 - P1
    X = np.swapaxes(P1, -1, -2) @ D
    X = X - np.swapaxes(X, -1, -2)
    a = np.stack([X[:, 2, 1], X[:, 0, 2], X[:, 1, 0]], axis=-1)
    return 2 * np.arctan2(np.sum(D * D, axis=(1, 2)), 2 * _ld_norm(a))


def mp_polar(R):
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


def mp_distance(R1, R2):
    """Geodesic distance between the rotations nearest to ``R1`` and ``R2``: ``atan2(|a|, c)`` for
    ``M = P1^T P2``, ``a = vee(M - M^T)/2``, ``c = (tr M - 1)/2`` (exact rotations to 45 digits)."""
    M = mp_polar(R1).T * mp_polar(R2)
    a = [(M[2, 1] - M[1, 2]) / 2, (M[0, 2] - M[2, 0]) / 2, (M[1, 0] - M[0, 1]) / 2]
    return mp.atan2(mp.sqrt(sum(x * x for x in a)), (M[0, 0] + M[1, 1] + M[2, 2] - 1) / 2)


# -- Euler sequences (all 24), Rotation-object operations, the calculus kernels ------------------
#: The 24 sequences of :func:`rotations.euler_to_matrix` and friends; the search's parameter
#: ``seq`` is an index into this tuple (a float, so that the refinement can perturb it harmlessly:
#: it is rounded back).  Index 0 is the default ``'xyz'``.
EULER_SEQS = conventions.DEFAULT_FIRST
_AXIS = conventions.AXIS_INDEX


def _seq_index(params):
    """The sequence index of every row (a missing ``seq``, as in the first regression entries: 'xyz')."""
    s = params.get("seq")
    n = params["angles"].shape[0] if "angles" in params else params["q"].shape[0]
    return np.zeros(n, dtype=int) if s is None else np.rint(np.asarray(s, dtype=float)).astype(int)


def _parity(i, j, k):
    return 1 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


_is_proper = conventions.is_proper


def _extrinsic(seq):
    """(extrinsic axes (i, j, k), reversed?) — intrinsic 'IJK' with (a, b, c) is extrinsic 'kji' with (c, b, a)."""
    ax = tuple(_AXIS[c.lower()] for c in seq)
    return (ax[::-1], True) if seq.isupper() else (ax, False)


def mp_euler_seq(seq, ang):
    """The exact matrix of Euler angles: extrinsic 'ijk' is R_k(c) R_j(b) R_i(a), intrinsic 'IJK' is
    R_I(a) R_J(b) R_K(c) (rotations about fixed vs moving axes, scipy's definition)."""
    el = (mp_rx, mp_ry, mp_rz)
    m = [el[_AXIS[c.lower()]](a) for c, a in zip(seq, ang)]
    return m[0] * m[1] * m[2] if seq.isupper() else m[2] * m[1] * m[0]


def mp_euler_seq_quat(seq, ang):
    """The same product of elementary quaternions (cos a/2, sin a/2 e_axis), sign chosen w >= 0."""
    el = []
    for c, a in zip(seq, ang):
        e = [mp.cos(a / 2), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
        e[1 + _AXIS[c.lower()]] = mp.sin(a / 2)
        el.append(e)
    q = mp_qmul(mp_qmul(el[0], el[1]), el[2]) if seq.isupper() else mp_qmul(mp_qmul(el[2], el[1]), el[0])
    return _mp_neg(q) if q[0] < 0 else q


def _extract(R, seq, atan2, hypot):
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


def mp_euler_angles(seq, R):
    """The exact Euler angles (Tait-Bryan beta in [-pi/2, pi/2], proper in [0, pi]) of an exact R."""
    rows = [[R[r, c] for c in range(3)] for r in range(3)]
    return _extract(rows, seq, mp.atan2, lambda x, y: mp.sqrt(x * x + y * y))


def _ld_rot_axis(k, a):
    return (_ld_rx, _ld_ry, _ld_rz)[k](a)


def _ld_euler_seq1(seq, ang):
    ang = _ld(ang)
    m = [_ld_rot_axis(_AXIS[c.lower()], ang[:, n]) for n, c in enumerate(seq)]
    return m[0] @ m[1] @ m[2] if seq.isupper() else m[2] @ m[1] @ m[0]


def _ld_euler_seq_quat1(seq, ang):
    ang = _ld(ang)
    el = []
    for n, c in enumerate(seq):
        e = np.zeros((ang.shape[0], 4), dtype=LD)
        e[:, 0] = np.cos(ang[:, n] / 2)
        e[:, 1 + _AXIS[c.lower()]] = np.sin(ang[:, n] / 2)
        el.append(e)
    q = _ld_qmul(_ld_qmul(el[0], el[1]), el[2]) if seq.isupper() else _ld_qmul(_ld_qmul(el[2], el[1]), el[0])
    return np.where(q[:, :1] < 0, -q, q)


def _ld_euler_angles1(seq, R):
    rows = [[R[:, r, c] for c in range(3)] for r in range(3)]
    return np.stack(_extract(rows, seq, np.arctan2, lambda x, y: np.sqrt(x * x + y * y)), axis=-1)


def _by_seq(idx, f, *arrays, shape, dtype=LD):
    """``f(seq, *rows_of_that_seq)`` for every sequence present, assembled in row order."""
    out = np.empty((idx.shape[0],) + shape, dtype=dtype)
    for k in np.unique(idx):
        m = idx == k
        out[m] = f(EULER_SEQS[k], *(a[m] for a in arrays))
    return out


def _mp_unit(q):
    n = mp.sqrt(sum(x * x for x in q))
    return [x / n for x in q]


def _mp_canon_refs(q):
    """[q] with w >= 0, and -q too where |q_w| <= 64 eps (the sign is decided by a rounded w)."""
    q = _mp_neg(q) if q[0] < 0 else q
    return [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q]


def _ld_canon_err(out, ref):
    ref = np.where(ref[:, :1] < 0, -ref, ref)
    e = _abs_err(out, ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(out[alt], -ref[alt]))
    return e


def _ld_unit(q):
    q = _ld(q)
    return q / _ld_norm(q)[:, None]


def _apply_ref_ld(q, v, inverse):
    M = _ld_quat_matrix(q)
    if inverse:
        M = np.swapaxes(M, -1, -2)
    return (M @ _ld(v)[:, :, None])[:, :, 0]


def _ld_slerp(p, q, t, other_arc=False):
    """80-bit :func:`mp_slerp`; ``other_arc``: along -d instead (the longer arc)."""
    p, q, t = _ld_unit(p), _ld_unit(q), _ld(t)
    d = _ld_qmul(p * np.array([1, -1, -1, -1], dtype=LD), q)
    flip = (d[:, 0] < 0) != other_arc
    d[flip] = -d[flip]
    s = _ld_norm(d[:, 1:])
    phi = np.arctan2(s, d[:, 0])
    safe = np.where(s > 0, s, LD(1))
    e = np.concatenate([np.cos(t * phi)[:, None], (np.where(s > 0, np.sin(t * phi) / safe, LD(0)))[:, None] * d[:, 1:]], axis=1)
    return _ld_qmul(p, e), np.abs(d[:, 0]) <= LD(TOL_PI)


def mp_slerp(p, q, t, other_arc=False):
    """p exp(t log(p* q)) for the unit p, q of the keys, on the shorter arc (d = +-p* q with d_w >= 0;
    ``other_arc``: d_w <= 0): log d = (0, phi u), phi = atan2(|d_v|, d_w), u = d_v/|d_v|;
    exp(t log d) = (cos t phi, sin t phi u).  Also: whether |d_w| <= 64 eps (both arcs accepted)."""
    p, q = _mp_unit(p), _mp_unit(q)
    d = mp_qmul([p[0], -p[1], -p[2], -p[3]], q)
    if (d[0] < 0) != other_arc:
        d = _mp_neg(d)
    s = mp.sqrt(d[1] ** 2 + d[2] ** 2 + d[3] ** 2)
    phi = mp.atan2(s, d[0])
    e = [mp.cos(t * phi)] + ([mp.sin(t * phi) * x / s for x in d[1:]] if s != 0 else [mp.mpf(0)] * 3)
    return mp_qmul(p, e), abs(d[0]) <= TOL_PI


def _pow2_scaled(q):
    """``q`` times the power of two that brings its largest component into [0.5, 1): exact, and it
    spares scipy the norm's overflow and underflow (it rejects such quaternions as zero)."""
    _, e = np.frexp(np.abs(q).max(axis=-1, keepdims=True))
    return np.ldexp(q, -e)
