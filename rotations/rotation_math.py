"""The numerics the ``Rotation`` object adds to the generated kernels: NumPy's eigen-solver and SVD
around them, scaling by powers of two, and the exact reduction of ``n`` times an angle.

Every formula is a generated kernel (:mod:`rotations.derivations.ops`), reached through the same
runners as the public functions (:mod:`rotations._api`); its inputs' checks are theirs.

>>> import numpy as np
>>> nearest_rotation(np.diag([2.0, 1.0, 0.5]))
array([[1., 0., 0.],
       [0., 1., 0.],
       [0., 0., 1.]])
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from . import _api, _trig
from ._jit import jit
from .spec import MAX_MAGNITUDE, Arg, Finite

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    FloatArray = NDArray[np.float64]

__all__ = ["nearest_rotation"]

#: The kernels run here, on the caller's thread (their inputs are made here: the kernels' own rules).
_K = _api.Facade(
    normalize=("quat_normalize", None), shortest_arc=("shortest_arc", None), davenport=("davenport_matrix", None),
    polar=("polar_rotation", None), compose=("quat_compose", (Arg("p", (4,), ()), Arg("q", (4,), ()))),
    # an elementary rotation of from_euler: an angle below MAX_MAGNITUDE, as the Euler kernels take
    elementary=("rotvec_to_quat", (Arg("w", (3,), (Finite(MAX_MAGNITUDE),)),)),
)


@jit
def _reduced_angles(t, n, out):  # type: ignore[no-untyped-def]
    """``out[i]``: the angle ``n t[i]`` (its exact value ``p + e``, ``p = fl(n t)``, ``e`` by fma)
    reduced to ``(-2 pi, 2 pi]`` as ``2 atan2(sin(h), cos(h))`` of the half angle ``h = p/2 + e/2``,
    whose sine and cosine come from the addition theorem with each part reduced exactly
    (:mod:`rotations._trig`, libm's Payne-Hanek beyond its range): the rotation by ``n t[i]``."""
    for i in range(t.shape[0]):
        p = n * t[i]
        e = _trig.fma(n, t[i], -p)
        h, hl = 0.5 * p, 0.5 * e
        s0, c0, s1, c1 = _trig.sin(h), _trig.cos(h), _trig.sin(hl), _trig.cos(hl)
        out[i] = 2.0 * _trig.atan2(s0 * c1 + c0 * s1, c0 * c1 - s0 * s1)


def rotvecs_of(axis: FloatArray, angle: FloatArray, n: float) -> FloatArray:
    """Rotation vectors ``unit axis * n angle`` (shapes ``(..., 3)`` and ``(...)``), every angle
    beyond ``2 pi`` reduced exactly (:func:`_reduced_angles`): accepted by ``from_rotvec``, whose
    bound (``ROTVEC_MAGNITUDE``) the product alone could exceed, and exact where the plain product
    would carry its rounding ``eps |n angle|`` into the rotation."""
    t = np.ascontiguousarray(angle, dtype=np.float64).reshape(-1)
    with np.errstate(all="ignore"):  # compared below; |n t| beyond the floats is refused
        nt = t * n
    if not np.isfinite(nt).all():
        raise ValueError(f"n is too large: n = {n:g} times a rotation angle is beyond the largest float")
    big = np.abs(nt) > 2 * math.pi
    if big.any():
        red = np.empty(int(big.sum()))
        _reduced_angles(np.ascontiguousarray(t[big]), float(n), red)
        nt[big] = red
    with np.errstate(all="ignore"):  # a component of a tiny rotation vector may underflow
        return axis * nt.reshape(np.shape(angle))[..., None]


def elementary_composed(a: FloatArray, axes: tuple[int, ...], intrinsic: bool) -> FloatArray:
    """The unit quaternions of rotations by the angles ``a`` (``(..., len(axes))``, checked) about the
    coordinate axes ``axes``, composed: ``R_last ... R_first`` (extrinsic), ``R_first ... R_last``
    (intrinsic).  The Euler sequences of one or two axes."""
    batch = a.shape[:-1]
    elementary = []
    for k, ax in enumerate(axes):
        w = np.zeros(batch + (3,))
        w[..., ax] = a[..., k]
        elementary.append(_K["elementary"].own(w))
    order = elementary if intrinsic else elementary[::-1]
    q = order[0]
    for e in order[1:]:
        q = _K["compose"].own(q, e)
    return cast("FloatArray", q)


def unit_axes(ax: FloatArray) -> FloatArray:
    """Non-zero axes ``(..., 3)`` of any finite length as unit vectors: ``|axis|`` of the axis scaled by
    a power of two to a largest entry in ``[0.5, 1)`` (exact), whose squares neither overflow
    (``|axis| >= 1e155``) nor underflow (``|axis| <= 1e-160``)."""
    m = np.abs(ax).max(axis=-1, keepdims=True)
    with np.errstate(all="ignore"):  # entries far below the largest underflow, harmlessly
        u = np.ldexp(ax, -np.frexp(m)[1])
        return cast("FloatArray", u / np.sqrt(np.einsum("...i,...i->...", u, u))[..., None])


def pow2_scaled(x: FloatArray) -> tuple[FloatArray, int]:
    """``(x 2**-e, e)`` with the largest ``|entry|`` of the result in ``[0.5, 1)`` (``e = 0`` for all
    zeros): exact for every entry that stays normal; the smallest may lose bits to underflow,
    negligible next to the largest whatever the caller's errstate."""
    top = float(np.abs(x).max()) if x.size else 0.0
    if top == 0.0:
        return x, 0
    e = math.frexp(top)[1]
    with np.errstate(all="ignore"):
        return np.ldexp(x, -e), e


#: Position in the row-by-row upper triangle (ops.UPPER4) of each entry of a symmetric 4x4 matrix.
_SYM4 = np.array([[min(i, j) * 4 - min(i, j) * (min(i, j) - 1) // 2 + abs(i - j) for j in range(4)] for i in range(4)])


def symmetric4(upper: FloatArray) -> FloatArray:
    """The symmetric 4x4 matrix from its upper triangle listed row by row (10 entries)."""
    return cast("FloatArray", upper[_SYM4])


_eigh_lo: Any
try:  # NumPy's symmetric eigen-solver itself (LAPACK's syevd), the gufunc that np.linalg.eigh wraps
    from numpy.linalg._umath_linalg import eigh_lo as _eigh_lo
except ImportError:  # pragma: no cover - a NumPy that moved it: the public wrapper
    _eigh_lo = None


def _no_convergence(err: str, flag: int) -> None:
    raise np.linalg.LinAlgError("Eigenvalues did not converge")


def eigh(M: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``np.linalg.eigh(M)`` of one real symmetric ``M``: ascending eigenvalues and the eigenvectors
    as columns.  The gufunc under the same floating-point settings as ``eigh``; on a 4x4 matrix
    ``eigh``'s own checks and conversions (for any dtype, stacks, complex input) cost more than
    the solver, and ``M`` here is always a float64 4x4 array."""
    if _eigh_lo is None:  # pragma: no cover
        return cast("tuple[FloatArray, FloatArray]", tuple(np.linalg.eigh(M)))
    with np.errstate(call=_no_convergence, invalid="call", over="ignore", divide="ignore", under="ignore"):
        return cast("tuple[FloatArray, FloatArray]", _eigh_lo(M, signature="d->dd"))


def unit_quat(v: FloatArray) -> FloatArray:
    """``v / |v|`` of a non-zero 4-vector, canonical (``w >= 0``): the ``quat_normalize`` kernel."""
    return cast("FloatArray", _K["normalize"](np.ascontiguousarray(v)))


def top_eigenvector(M: FloatArray) -> FloatArray:
    """Unit eigenvector of the largest eigenvalue of a symmetric 4x4 ``M``, canonical (``w >= 0``)."""
    return unit_quat(eigh(M)[1][:, -1])


def aligned(a: ArrayLike, b: ArrayLike, weights: ArrayLike | None) -> tuple[FloatArray, float, bool]:
    """``Rotation.align_vectors``' solve: :func:`wahba` on the vectors ``a``, ``b`` (``(N, 3)`` or
    ``(3,)``, checked by attitude_profile's declared rules) and the weights ``(N,)``, checked."""
    a_arg, b_arg = _api.RUNNERS["attitude_profile"].args[:2]
    A, B = _api.validated(a, a_arg), _api.validated(b, b_arg)
    for arr, name in ((A, "a"), (B, "b")):
        if arr.ndim > 2:
            raise ValueError(f"{name} must have shape (N, 3) or (3,), got {arr.shape}")
    if A.shape != B.shape:
        raise ValueError(f"a and b must have the same shape, got {A.shape} and {B.shape}")
    A2, B2 = np.ascontiguousarray(A).reshape(-1, 3), np.ascontiguousarray(B).reshape(-1, 3)
    n = A2.shape[0]
    if n == 0:
        raise ValueError("a and b must hold at least one vector")
    return wahba(A2, B2, None if weights is None else _api.check_weights(weights, "weights", (n,)))


def chordal_mean(q: FloatArray, weights: ArrayLike | None) -> FloatArray:
    """``Rotation.mean``'s solve: the unit canonical quaternion maximising ``sum_i w_i (q . q_i)^2``
    over the unit quaternions ``q`` ``(..., 4)`` (the weights, of their batch shape, checked);
    ``q`` itself for a single one."""
    # weights scaled by a power of two to a largest weight in [0.5, 1): the weighted sums neither
    # overflow (weights near the largest float) nor lose their bits to underflow (subnormal
    # weights), and the mean does not depend on a common factor of the weights
    w = None if weights is None else pow2_scaled(_api.check_weights(weights, "weights", q.shape[:-1]))[0]
    if q.ndim == 1:  # given weights were checked all the same
        return q
    if not q.shape[0]:
        raise ValueError("mean of an empty Rotation")
    if w is None:  # the terms at w = 1, bit for bit, without an array of ones to read
        return top_eigenvector(symmetric4(_api.summed("quat_mean_matrix_unweighted", q)))
    return top_eigenvector(symmetric4(_api.summed("quat_mean_matrix", q, w)))


def wahba(A: FloatArray, B: FloatArray, weights: FloatArray | None) -> tuple[FloatArray, float, bool]:
    """Wahba's problem on the ``(n, 3)`` vectors ``A``, ``B`` (checked; weights checked, or None for
    ones): the unit canonical quaternion of the rotation best taking ``B`` onto ``A``, the root sum
    squared distance, and whether the rotation is unique.  Davenport's q-method for ``n > 1`` (the
    top eigenvector of ``K(B)``, ``B = sum_i w_i a_i b_i^T``), the shortest arc for one pair."""
    n = A.shape[0]
    if weights is None:
        w, ew = np.broadcast_to(1.0, (n,)), 0
    else:
        w, ew = pow2_scaled(weights)
    # The rotation does not change when a, b and the weights are each scaled by a positive
    # factor: scaled by powers of two (exact) to largest entries in [0.5, 1), the products and
    # sums below neither overflow (|v| up to 1e300, weights up to the largest float) nor
    # underflow (|v| down to the smallest subnormal)
    As, _ = pow2_scaled(A)
    Bs, _ = pow2_scaled(B)
    unique = True
    if n == 1:
        q = shortest_arc(As[0], Bs[0])
    else:
        K = symmetric4(_K["davenport"](_api.summed("attitude_profile", As, Bs, w).reshape(3, 3)))
        vals, vecs = eigh(K)
        unique = not vals[3] - vals[2] <= 1e-10 * max(abs(vals[3]), abs(vals[0]), np.finfo(float).tiny)
        q = unit_quat(vecs[:, -1])
    # the residual is not invariant: a and b scaled by one common power of two 2**-e (a vector
    # much shorter than the longest may underflow, negligible in the sum), scaled back after
    AB, e = pow2_scaled(np.concatenate([A, B]))
    qs = np.broadcast_to(q, (n, 4))
    ss = max(float(_api.summed("align_residual", qs, AB[:n], AB[n:], w)[0]), 0.0)
    # rssd = sqrt(ss 2**ew) 2**e: the odd power of two of ew inside the square root
    rssd = math.sqrt(ss * (2.0 if ew % 2 else 1.0))
    try:
        rssd = math.ldexp(rssd, e + ew // 2)
    except OverflowError:  # beyond the largest float
        rssd = math.inf
    return q, rssd, unique


def shortest_arc(a: FloatArray, b: FloatArray) -> FloatArray:
    """The unit canonical quaternion of the shortest rotation taking ``b`` onto ``a`` (both non-zero)."""
    if not (a.any() and b.any()):
        raise ValueError("a and b must be non-zero vectors to align a single pair")
    h = cast("FloatArray", _K["shortest_arc"](np.ascontiguousarray(a), np.ascontiguousarray(b)))
    # The kernel's b x a is within 1.5 ulp of each component (Kahan's difference of products), so
    # it is zero only where b is exactly antiparallel to a (h = 0; b parallel to a has h_w > 0):
    # then any half turn about a normal of b.  Anything else, however close, has its own axis.
    if not h.any():
        n = np.cross(b, np.eye(3)[int(np.argmin(np.abs(b)))])
        h = np.concatenate(([0.0], n))
    h, _ = pow2_scaled(h)  # |h|^2 neither under- nor overflows (h can be as small as |a||b| 1e-300)
    return unit_quat(h)


_M = Arg("M", (3, 3))


def nearest_rotation(M: ArrayLike) -> FloatArray:
    """The rotation matrix nearest to ``M`` in the Frobenius norm: ``U diag(1, 1, det(U V^T)) V^T``.

    ``M = U S V^T`` is NumPy's SVD; the determinant fix makes the polar factor a rotation when
    ``det M <= 0``.  The answer is unique when ``M`` has rank at least 2 (and, for ``det M < 0``,
    distinct two smallest singular values).

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Finite matrices of any magnitude (each is scaled by a power of two before the SVD), of
        rank at least 2 (singular values ``s1 >= s2 >= s3`` with ``s2 > 8 eps s1``).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If a matrix has rank below 2: no unique nearest rotation.

    Examples
    --------
    >>> R = nearest_rotation(np.diag([2.0, 1.0, 0.5]))
    >>> R
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    A = _api.validated(M, _M)
    # The polar factor of c M is that of M for every c > 0: each matrix scaled by a power of two to
    # a largest entry in [0.5, 1) (exact) before the SVD, whose products would overflow from about
    # 1e150 and underflow from about 1e-150 (a FloatingPointError under the caller's errstate)
    with np.errstate(all="ignore"):
        top = np.abs(A).max(axis=(-2, -1))
        e = np.frexp(top)[1]
        U, s, Vt = np.linalg.svd(np.ldexp(A, -e[..., None, None]))
    low = ~(s[..., 1] > 8 * np.finfo(float).eps * s[..., 0])
    if np.any(low):
        i = tuple(int(j) for j in np.argwhere(low)[0]) if low.ndim else ()
        with np.errstate(all="ignore"):
            sv = np.ldexp(s[i], e[i])
        raise ValueError(
            f"M has rank below 2 (singular values {np.array2string(sv, precision=3)}"
            + (f" at index {i}" if i else "")
            + "): it has no unique nearest rotation"
        )
    out: Any = _K["polar"](U, Vt)
    return cast("FloatArray", out)
