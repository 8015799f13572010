"""``Rotation``: an immutable, batch-shaped rotation object over the generated kernels.

Method names and semantics follow :class:`scipy.spatial.transform.Rotation` where the two overlap,
with one deliberate difference: **quaternions are scalar first** ``(w, x, y, z)`` everywhere, as in
the rest of this book.  ``from_quat`` / ``as_quat`` take ``scalar_first=True`` by default, where
scipy's default is ``scalar_first=False`` (``(x, y, z, w)``): pass ``scalar_first=False`` to read or
write scipy's default order.

A ``Rotation`` holds unit quaternions of shape ``batch + (4,)`` with ``w >= 0``; a single rotation
has ``batch == ()``.  Every formula applied to them (composition, action on vectors, slerp, the
averaging and Davenport matrices, the polar factor) is printed from
:mod:`rotations.derivations.ops`; only the eigen-solver and the SVD are NumPy's.

>>> import numpy as np
>>> from rotations import Rotation
>>> r = Rotation.from_rotvec([0.0, 0.0, np.pi / 2])
>>> np.round(r.apply([1.0, 0.0, 0.0]), 12)
array([0., 1., 0.])
>>> np.round((r * r).as_rotvec(), 12)
array([0.        , 0.        , 3.14159265])
"""
from __future__ import annotations

import functools
import math
import numbers
import warnings

import numpy as np

from . import _api, _trig, conventions
from ._jit import jit
from .functions import euler_to_quat, matrix_to_quat, quat_to_euler
from .generated import ops as _ops
from .generated import quaternion as _quat
from .generated import so3 as _so3
from .spec import ROTVEC_MAGNITUDE, ROTVEC_REASON

__all__ = ["Rotation", "Slerp", "nearest_rotation"]

_F64 = np.float64
#: Magnitude bound of rotation vectors and angles (their squares must not overflow).
_BIG = 1e150
#: Magnitude bound of vectors a rotation acts on (sums of a few products of them must not overflow).
_VEC_BIG = 1e300
#: Default tolerance of the rotation check of ``from_matrix`` (as in :func:`rotations.log_map`).
_ATOL = 1e-6


# --------------------------------------------------------------------------- argument checks


def _plain(x, size: int):
    """``x`` as a list of ``size`` floats when it is one plain single input (fast path), else None."""
    if type(x) is np.ndarray:
        return x.tolist() if x.dtype == _F64 and x.shape == (size,) else None
    if (type(x) is list or type(x) is tuple) and len(x) == size:
        for v in x:
            if not (type(v) is float or (type(v) is int and -(2**52) < v < 2**52)):
                return None
        return [float(v) for v in x]
    return None


def _within(vals, bound: float) -> bool:
    for v in vals:
        if not -bound < v < bound:  # NaN fails as well
            return False
    return True


@jit
def _copy_within(src, dst, bound):  # type: ignore[no-untyped-def]
    """``dst[:] = src`` (flat float64) and whether every ``|src[i]| < bound`` (NaN fails): one pass."""
    outside = 0
    for i in range(src.shape[0]):
        v = src[i]
        dst[i] = v
        outside += 0 if abs(v) < bound else 1  # a select, so that the loop vectorises
    return outside == 0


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


def _rotvecs_of(axis: np.ndarray, angle: np.ndarray, n: float) -> np.ndarray:
    """Rotation vectors ``unit axis * n angle`` (shapes ``(..., 3)`` and ``(...)``), every angle
    beyond ``2 pi`` reduced exactly (:func:`_reduced_angles`): accepted by ``from_rotvec``, whose
    bound (``ROTVEC_MAGNITUDE``) the product alone could exceed, and exact where the plain product
    would carry its rounding ``eps |n angle|`` into the rotation."""
    t = np.ascontiguousarray(angle, dtype=_F64).reshape(-1)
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


def _real(x, name: str, trailing: tuple[int, ...], bound: float = math.inf, *, copy: bool = False, why: str = "") -> np.ndarray:
    """``x`` as a float64 array of shape ``(...) + trailing`` with every ``|entry| < bound``, or raise.

    ``copy``: always a new C-contiguous array, owned by the caller, copied and checked in one
    compiled pass (an object that keeps its input must not share the caller's array)."""
    if isinstance(x, Rotation):
        raise TypeError(f"{name} must be a real numeric array, got {type(x).__name__}")
    # the functions' own conversion: masked arrays, ragged nesting, integers beyond int64, shapes
    arr = _api.as_real(x, name, trailing)
    if copy:
        out = np.empty(arr.shape)
        if _copy_within(np.ascontiguousarray(arr).reshape(-1), out.reshape(-1), bound):
            return out
    elif not arr.size or (-bound < arr.min() and arr.max() < bound):
        return arr
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} contains NaN or inf")
    raise ValueError(f"{name} has an entry of magnitude above {bound:g}" + (f" ({why})" if why else ""))


def _flag(x, name: str) -> bool:
    if not isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {x!r}")
    return bool(x)


def _tolerance(x, name: str) -> float:
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.ndarray)):
        raise TypeError(f"{name} must be a real number, got {type(x).__name__}")
    try:
        v = np.asarray(x, dtype=_F64)
    except OverflowError:  # an int beyond float's range (10**400)
        v = np.asarray(math.inf)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real number, got {type(x).__name__}") from None
    if v.shape != () or not math.isfinite(float(v)) or float(v) < 0:
        raise ValueError(f"{name} must be a finite non-negative number, got {_api.short_repr(x)}")
    return float(v)


def _weights(weights, name: str, batch: tuple[int, ...]) -> np.ndarray:
    """Non-negative finite weights of shape ``batch`` with a positive sum."""
    w = _real(weights, name, ())
    if w.shape != batch:
        raise ValueError(f"{name} must have shape {batch} (one per rotation/observation), got {w.shape}")
    if w.size and w.min() < 0:
        raise ValueError(f"{name} must be non-negative, got {float(w.min()):g}")
    if not w.size or not w.max() > 0:
        raise ValueError(f"{name} must not all be zero")
    return np.ascontiguousarray(w).reshape(-1)


def _pow2_scaled(x: np.ndarray) -> tuple[np.ndarray, int]:
    """``(x 2**-e, e)`` with the largest ``|entry|`` of the result in ``[0.5, 1)`` (``e = 0`` for all
    zeros): exact for every entry that stays normal; the smallest may lose bits to underflow,
    negligible next to the largest whatever the caller's errstate."""
    top = float(np.abs(x).max()) if x.size else 0.0
    if top == 0.0:
        return x, 0
    e = math.frexp(top)[1]
    with np.errstate(all="ignore"):
        return np.ldexp(x, -e), e


# --------------------------------------------------------------------------- kernel runners


@functools.cache  # a single rotation's call looks it up every time
def _scalar(name: str):
    """The generated kernel ``name``'s single-input function compiled (floats in, one tuple of floats
    per output): the functions' single path, the interpreter's floats (tests/test_fused.py) in a
    fraction of its time (a kernel with a sine, cosine or arctangent calls rotations._trig's
    compiled functions, which the interpreter reaches only through their dispatchers)."""
    return _api.RUNNERS[name].scalar


def _rows(a: np.ndarray, k: int) -> np.ndarray:
    return a.reshape(-1, k) if k else a.reshape(-1)


def _call(kernel, ins, batch: tuple[int, ...], out: tuple[int, ...]) -> np.ndarray:
    """Run a batch kernel on inputs already of batch shape ``batch``; one output of shape ``batch + out``."""
    if len(batch) + len(out) > _api.MAX_DIMS:
        raise ValueError(f"the rotations' {len(batch)} batch dimensions leave no room for the output's {len(out)}: "
                         f"a NumPy array has at most {_api.MAX_DIMS}")
    n = math.prod(batch)
    res = np.empty(batch + out)
    # one compiled type per kernel whatever the inputs' layout (rotations._api.run_rows); on this
    # thread, as the object's operations always ran
    _api.run_rows(kernel, list(ins), [res.reshape((n, math.prod(out)) if out else (n,))], threads=False)
    return res


def _broadcast(arrays, names, trailing):
    """Broadcast the batch dimensions of ``arrays``; returns the ``(n, k)`` rows and the batch shape."""
    batches = [a.shape[: a.ndim - len(t)] for a, t in zip(arrays, trailing)]
    if any(b != batches[0] for b in batches):
        batch = _api.broadcast_shapes(batches, names)
        arrays = [np.broadcast_to(a, batch + t) for a, t in zip(arrays, trailing)]
    else:
        batch = batches[0]
    return [_rows(a, math.prod(t)) for a, t in zip(arrays, trailing)], batch


def _sum_rows(sums, ins, k: int) -> np.ndarray:
    """``sum_i kernel(row i)`` of a summed kernel with one output of ``k`` entries, from its summed
    path ``sums`` (``<name>_sums``, rotations.codegen.emit.render_sums): the terms are added in
    registers over blocks of ``SUM_BLOCK`` rows, and the blocks' partial sums pairwise (NumPy)."""
    return _api.sum_rows(sums, ins, k, _ops.SUM_BLOCK).sum(axis=1)


#: Position in the row-by-row upper triangle (ops.UPPER4) of each entry of a symmetric 4x4 matrix.
_SYM4 = np.array([[min(i, j) * 4 - min(i, j) * (min(i, j) - 1) // 2 + abs(i - j) for j in range(4)] for i in range(4)])


def _symmetric4(upper: np.ndarray) -> np.ndarray:
    """The symmetric 4x4 matrix from its upper triangle listed row by row (10 entries)."""
    return upper[_SYM4]


try:  # NumPy's symmetric eigen-solver itself (LAPACK's syevd), the gufunc that np.linalg.eigh wraps
    from numpy.linalg._umath_linalg import eigh_lo as _eigh_lo
except ImportError:  # pragma: no cover - a NumPy that moved it: the public wrapper
    _eigh_lo = None


def _no_convergence(err: str, flag: int) -> None:
    raise np.linalg.LinAlgError("Eigenvalues did not converge")


def _eigh(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.linalg.eigh(M)`` of one real symmetric ``M``: ascending eigenvalues and the eigenvectors
    as columns.  The gufunc under the same floating-point settings as ``eigh``; on a 4x4 matrix
    ``eigh``'s own checks and conversions (for any dtype, stacks, complex input) cost more than
    the solver, and ``M`` here is always a float64 4x4 array."""
    if _eigh_lo is None:  # pragma: no cover
        return np.linalg.eigh(M)
    with np.errstate(call=_no_convergence, invalid="call", over="ignore", divide="ignore", under="ignore"):
        return _eigh_lo(M, signature="d->dd")


def _top_eigenvector(M: np.ndarray) -> np.ndarray:
    """Unit eigenvector of the largest eigenvalue of a symmetric 4x4 ``M``, canonical (``w >= 0``)."""
    _, vecs = _eigh(M)
    return np.array(_scalar("quat_normalize")(*vecs[:, -1].tolist())[0])


# --------------------------------------------------------------------------- the object


def _new(q: np.ndarray) -> Rotation:
    """A Rotation around unit canonical quaternions ``q`` (trusted; made read-only, not copied)."""
    r = object.__new__(Rotation)
    q.flags.writeable = False
    object.__setattr__(r, "_qc", q)
    object.__setattr__(r, "_rv", None)
    return r


def _from_rotvecs(w: np.ndarray) -> Rotation:
    """Rotations (single or a batch) of validated rotation vectors ``w`` (owned, not shared with the
    caller) whose quaternions are computed on first use: ``as_matrix`` of it is then one kernel
    (``exp_map``), on one rotation as on a batch."""
    r = object.__new__(Rotation)
    w.flags.writeable = False
    object.__setattr__(r, "_qc", None)
    object.__setattr__(r, "_rv", w)
    return r


class Rotation:
    """Rotations in 3D, single or batched, stored as unit quaternions ``(w, x, y, z)`` with ``w >= 0``.

    Build one with the ``from_*`` class methods, :meth:`identity`, :meth:`random`, :meth:`align_vectors`
    or :meth:`concatenate`.  The object is immutable; its batch shape is :attr:`shape` (``()`` for a
    single rotation).  ``p * q`` (or ``p @ q``) is the composition "first ``q``, then ``p``", as in
    scipy; batch shapes broadcast.

    .. note:: Quaternions are **scalar first** by default (``scalar_first=True`` in :meth:`from_quat`,
       :meth:`as_quat` and the constructor). scipy's default is scalar last: pass
       ``scalar_first=False`` for scipy's order.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, not necessarily unit (each is normalised), non-zero; see :meth:`from_quat`.
    scalar_first : bool, default True
        Whether ``q`` is ``(w, x, y, z)`` (True) or ``(x, y, z, w)`` (False, scipy's default).

    Examples
    --------
    >>> r = Rotation([1.0, 0.0, 0.0, 1.0])       # 90 degrees about z, scalar first
    >>> np.round(r.as_matrix(), 12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """

    # _qc: the unit quaternions, or None until first use when built from rotation vectors _rv (kept:
    # as_matrix of such a rotation is exp_map of its vector, whatever was asked of it before)
    __slots__ = ("_qc", "_rv")

    def __init__(self, q, *, scalar_first=True):
        object.__setattr__(self, "_qc", Rotation.from_quat(q, scalar_first=scalar_first)._q)
        object.__setattr__(self, "_rv", None)

    @property
    def _q(self) -> np.ndarray:
        q = self._qc
        if q is None:
            w = self._rv
            q = _call(_quat.rotvec_to_quat, [_rows(w, 3)], w.shape[:-1], (4,))
            q.flags.writeable = False
            object.__setattr__(self, "_qc", q)
        return q

    def __setattr__(self, name, value):
        raise AttributeError("Rotation is immutable")

    def __delattr__(self, name):
        raise AttributeError("Rotation is immutable")

    def __reduce__(self):
        if self._rv is not None:
            return (_from_rotvecs, (np.array(self._rv),))
        return (_new, (np.array(self._q),))

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_quat(cls, q, *, scalar_first=True) -> Rotation:
        """Rotations of quaternions ``q`` (normalised; ``q`` and ``-q`` give the same rotation).

        Parameters
        ----------
        q : array_like, shape (..., 4)
            Non-zero quaternions, **scalar first** ``(w, x, y, z)`` by default.
        scalar_first : bool, default True
            ``False`` reads ``(x, y, z, w)``, **scipy's default order** (scipy's own default is
            ``scalar_first=False``; ours is ``True``).

        Returns
        -------
        Rotation
            Single for ``q`` of shape ``(4,)``, else of batch shape ``q.shape[:-1]``.

        Examples
        --------
        >>> np.round(Rotation.from_quat([0.0, 0.0, 0.0, 2.0]).as_quat(), 12)
        array([0., 0., 0., 1.])
        >>> Rotation.from_quat([0.0, 0.0, 1.0, 0.0], scalar_first=False).as_quat()  # scipy's order: z = 1
        array([0., 0., 0., 1.])
        """
        first = _flag(scalar_first, "scalar_first")
        vals = _plain(q, 4)
        if vals is not None and _within(vals, 1e150) and max(abs(v) for v in vals) >= 1e-150:
            if not first:
                vals = vals[3:] + vals[:3]
            return _new(np.array(_ops.quat_normalize_scalar(*vals)[0]))
        a = _real(q, "q", (4,))
        if not first:
            a = a[..., [3, 0, 1, 2]]
        m = np.abs(a).max(axis=-1, keepdims=True)
        if a.size and not m.min() > 0:
            i = tuple(int(j) for j in np.argwhere(m[..., 0] == 0)[0]) if a.ndim > 1 else ()
            raise ValueError("q must be non-zero, got an all-zero quaternion" + (f" at index {i}" if i else ""))
        if a.size and not (1e-150 <= m.min() and m.max() <= 1e150):  # |q|^2 would under- or overflow
            a = np.ldexp(a, -np.frexp(m)[1])  # by a power of two: exact (a / m rounds every component)
        batch = a.shape[:-1]
        return _new(_call(_ops.quat_normalize, [_rows(a, 4)], batch, (4,)))

    @classmethod
    def from_rotvec(cls, w, *, degrees=False) -> Rotation:
        """Rotations of rotation vectors ``w`` (axis times angle).

        Parameters
        ----------
        w : array_like, shape (..., 3)
            Rotation vectors, radians (degrees if ``degrees``), ``|w_i| < 1e16`` (as
            :func:`rotations.exp_map`; :meth:`from_axis_angle` takes any angle below 1e150).
        degrees : bool, default False

        Examples
        --------
        >>> np.round(Rotation.from_rotvec([0.0, 0.0, 90.0], degrees=True).as_quat(), 12)
        array([0.70710678, 0.        , 0.        , 0.70710678])
        """
        if degrees is False:
            vals = _plain(w, 3)
            if vals is not None and _within(vals, ROTVEC_MAGNITUDE):
                return _from_rotvecs(np.array(vals))
        if not _flag(degrees, "degrees"):
            return _from_rotvecs(_real(w, "w", (3,), ROTVEC_MAGNITUDE, copy=True, why=ROTVEC_REASON))
        with np.errstate(all="ignore"):  # a tiny angle in radians may underflow
            rad = np.deg2rad(_real(w, "w", (3,)))
        return _from_rotvecs(_real(rad, "w (in radians)", (3,), ROTVEC_MAGNITUDE, copy=True, why=ROTVEC_REASON))

    @classmethod
    def from_matrix(cls, R, *, orthonormalize=False, atol=_ATOL) -> Rotation:
        """Rotations of rotation matrices ``R``.

        Parameters
        ----------
        R : array_like, shape (..., 3, 3)
            Rotation matrices: ``|R R^T - I|_F <= atol`` and ``det R > 0``, unless ``orthonormalize``.
        orthonormalize : bool, default False
            Project each matrix onto the nearest rotation first (:func:`nearest_rotation`), so that
            any matrix of rank at least 2 is accepted.  (scipy's ``from_matrix`` always projects;
            ours refuses a non-rotation unless asked.)
        atol : float, default 1e-6
            Tolerance of the rotation check (ignored when ``orthonormalize``).

        Examples
        --------
        >>> noisy = np.eye(3) + 1e-3 * np.arange(9.0).reshape(3, 3)
        >>> r = Rotation.from_matrix(noisy, orthonormalize=True)
        >>> bool(np.allclose(r.as_matrix(), nearest_rotation(noisy)))
        True
        """
        if _flag(orthonormalize, "orthonormalize"):
            M = nearest_rotation(R)
            batch = M.shape[:-2]
            return _new(_call(_quat.matrix_to_quat, [_rows(M, 9)], batch, (4,)))
        atol = _tolerance(atol, "atol")
        if type(R) is np.ndarray and R.dtype == _F64 and R.shape == (3, 3):
            vals = R.ravel().tolist()
            if _within(vals, math.inf):
                (err,), (det,) = _so3.rotation_residual_scalar(*vals)
                if err <= atol and det > 0:
                    return _new(np.array(_quat.matrix_to_quat_scalar(*vals)[0]))
        return _new(np.asarray(matrix_to_quat(R, atol=atol)))

    @classmethod
    def from_euler(cls, seq, angles, *, degrees=False) -> Rotation:
        """Rotations from Euler angles about the axes of ``seq`` (scipy's spelling).

        Parameters
        ----------
        seq : str
            One to three axes from ``'xyz'`` (extrinsic, lowercase: about the fixed axes) or from
            ``'XYZ'`` (intrinsic, uppercase: about the moving axes), no axis twice in a row.  The
            book's convention ``R = Rz(gamma) Ry(beta) Rx(alpha)`` is ``'xyz'``.
        angles : array_like, shape (..., len(seq))
            Angles in radians (degrees if ``degrees``).  For one axis, shape ``(...)`` too.
        degrees : bool, default False

        Examples
        --------
        >>> r = Rotation.from_euler("xyz", [0.1, 0.2, 0.3])
        >>> bool(np.allclose(r.as_matrix(), Rotation.from_euler("ZYX", [0.3, 0.2, 0.1]).as_matrix()))
        True
        """
        axes, intrinsic = conventions.parse_axes(seq)
        deg = _flag(degrees, "degrees")
        if len(axes) == 1:  # angles (...) or (..., 1)
            a = _real(angles, "angles", (), _BIG)
            a = (a if a.ndim and a.shape[-1] == 1 and a.ndim >= 2 else a[..., None])
        else:
            a = _real(angles, "angles", (len(axes),), _BIG)
        if deg:
            with np.errstate(all="ignore"):  # a tiny angle in radians may underflow
                a = np.deg2rad(a)
        if len(axes) == 3:  # each of the 24 conventions: one generated kernel straight to q (issue 14)
            return _new(np.asarray(euler_to_quat(a, seq)))
        batch = a.shape[:-1]
        elementary = []
        for k, ax in enumerate(axes):
            w = np.zeros(batch + (3,))
            w[..., ax] = a[..., k]
            elementary.append(_call(_quat.rotvec_to_quat, [_rows(w, 3)], batch, (4,)))
        # extrinsic: R = R_last ... R_first; intrinsic: R = R_first ... R_last
        order = elementary if intrinsic else elementary[::-1]
        q = order[0]
        for e in order[1:]:
            q = _call(_ops.quat_compose, [_rows(q, 4), _rows(e, 4)], batch, (4,))
        return _new(q)

    @classmethod
    def from_axis_angle(cls, axis, angle) -> Rotation:
        """Rotations by ``angle`` about ``axis`` (non-zero, any finite length, need not be unit);
        batch shapes broadcast.  ``|angle| < 1e150``, reduced modulo 2 pi exactly.

        Examples
        --------
        >>> np.round(Rotation.from_axis_angle([0, 0, 2.0], np.pi / 2).as_rotvec(), 12)
        array([0.        , 0.        , 1.57079633])
        """
        ax = _real(axis, "axis", (3,), math.inf)
        t = _real(angle, "angle", (), _BIG)
        batch = _api.broadcast_shapes([ax.shape[:-1], t.shape], ["axis", "angle"])
        m = np.abs(ax).max(axis=-1, keepdims=True)
        if ax.size and not m.min() > 0:
            i = tuple(int(j) for j in np.argwhere(m[..., 0] == 0)[0]) if ax.ndim > 1 else ()
            raise ValueError("axis must be non-zero, got an all-zero axis" + (f" at index {i}" if i else ""))
        # |axis| from the axis scaled by a power of two to a largest entry in [0.5, 1): exact, and
        # its squares neither overflow (|axis| >= 1e155) nor underflow (|axis| <= 1e-160)
        with np.errstate(all="ignore"):  # entries far below the largest underflow, harmlessly
            u = np.ldexp(ax, -np.frexp(m)[1])
            u = u / np.sqrt(np.einsum("...i,...i->...", u, u))[..., None]
        return cls.from_rotvec(np.broadcast_to(_rotvecs_of(u, t, 1.0), batch + (3,)))

    @classmethod
    def identity(cls, num=None) -> Rotation:
        """The identity: single if ``num`` is None, else ``num`` copies (batch shape ``(num,)``).

        Examples
        --------
        >>> Rotation.identity(2).as_quat()
        array([[1., 0., 0., 0.],
               [1., 0., 0., 0.]])
        """
        batch = () if num is None else (_count(num, "num"),)
        q = np.zeros(batch + (4,))
        q[..., 0] = 1.0
        return _new(q)

    @classmethod
    def random(cls, num=None, rng=None) -> Rotation:
        """Rotations drawn uniformly (Haar measure) on SO(3) by Shoemake's method.

        Parameters
        ----------
        num : int or None
            None for a single rotation, else the number of rotations.
        rng : None, int or numpy.random.Generator
            Seed or generator (``numpy.random.default_rng(rng)``).

        Notes
        -----
        The angle ``t`` of a uniform rotation has density ``(1 - cos t) / pi`` on ``[0, pi]`` and its
        axis is uniform on the sphere; ``tests/test_rotation.py`` tests both.

        Examples
        --------
        >>> Rotation.random(3, rng=0).shape
        (3,)
        """
        batch = () if num is None else (_count(num, "num"),)
        if isinstance(rng, (bool, np.bool_)) or (rng is not None and not isinstance(rng, (numbers.Integral, np.random.Generator, np.random.SeedSequence))):
            raise TypeError(f"rng must be None, an int seed or a numpy.random.Generator, got {type(rng).__name__}")
        if isinstance(rng, numbers.Integral) and rng < 0:
            raise ValueError(f"rng must be a non-negative int seed, got {_api.short_repr(rng)}")
        u = np.random.default_rng(rng).random(batch + (3,))
        return _new(_call(_ops.uniform_quat, [_rows(u, 3)], batch, (4,)))

    @classmethod
    def concatenate(cls, rotations) -> Rotation:
        """One batch of the given rotations in order (single rotations count as batches of one).

        Examples
        --------
        >>> len(Rotation.concatenate([Rotation.identity(), Rotation.random(2, rng=1)]))
        3
        """
        if isinstance(rotations, Rotation):
            rotations = [rotations]
        if isinstance(rotations, (str, bytes)) or not hasattr(rotations, "__iter__"):
            raise TypeError(f"rotations must be a sequence of Rotation objects, got {type(rotations).__name__}")
        rotations = list(rotations)
        if not all(isinstance(r, Rotation) for r in rotations):
            raise TypeError("rotations must be a sequence of Rotation objects")
        if not rotations:
            raise ValueError("rotations must not be empty")
        parts = [r._q[None] if r._q.ndim == 1 else r._q for r in rotations]
        try:
            return _new(np.concatenate(parts, axis=0))
        except ValueError:
            raise ValueError("rotations must have the same batch shape after their first axis, got " + ", ".join(str(p.shape[:-1]) for p in parts)) from None

    @classmethod
    def align_vectors(cls, a, b, weights=None) -> tuple[Rotation, float]:
        """The rotation ``R`` that best takes the vectors ``b`` onto ``a`` (Wahba's problem), and its residual.

        ``R`` minimises ``sum_i w_i |a_i - R b_i|^2`` (scipy's semantics: the result maps ``b`` to
        ``a``, ``R.apply(b) ~ a``), by Davenport's q-method: the top eigenvector of the 4x4 matrix
        ``K(B)``, ``B = sum_i w_i a_i b_i^T``.  Vector lengths act as weights (normalise them to weigh
        directions only).  A single pair gives the shortest-arc rotation, as in scipy.

        Parameters
        ----------
        a, b : array_like, shape (N, 3) or (3,)
            Corresponding vectors in the two frames.
        weights : array_like, shape (N,), optional
            Non-negative, finite, not all zero (scipy's one infinite weight is not supported).

        Returns
        -------
        rotation : Rotation
            Single.
        rssd : float
            ``sqrt(sum_i w_i |a_i - R b_i|^2)``, scipy's "root sum squared distance"; divide by
            ``sqrt(sum_i w_i)`` for the (weighted) RMS residual.

        Warns
        -----
        UserWarning
            When the rotation is not unique (all vectors parallel, or a degenerate eigenvalue).

        Examples
        --------
        >>> b = np.eye(3)
        >>> a = Rotation.from_rotvec([0.0, 0.0, 0.5]).apply(b)
        >>> r, rssd = Rotation.align_vectors(a, b)
        >>> r.approx_equal(Rotation.from_rotvec([0.0, 0.0, 0.5])), rssd < 1e-12
        (True, True)
        """
        A = _real(a, "a", (3,), _VEC_BIG)
        B = _real(b, "b", (3,), _VEC_BIG)
        for arr, name in ((A, "a"), (B, "b")):
            if arr.ndim > 2:
                raise ValueError(f"{name} must have shape (N, 3) or (3,), got {arr.shape}")
        if A.shape != B.shape:
            raise ValueError(f"a and b must have the same shape, got {A.shape} and {B.shape}")
        A2, B2 = np.ascontiguousarray(A).reshape(-1, 3), np.ascontiguousarray(B).reshape(-1, 3)
        n = A2.shape[0]
        if n == 0:
            raise ValueError("a and b must hold at least one vector")
        if weights is None:
            w, ew = np.broadcast_to(1.0, (n,)), 0
        else:
            w, ew = _pow2_scaled(_weights(weights, "weights", (n,)))
        # The rotation does not change when a, b and the weights are each scaled by a positive
        # factor: scaled by powers of two (exact) to largest entries in [0.5, 1), the products and
        # sums below neither overflow (|v| up to 1e300, weights up to the largest float) nor
        # underflow (|v| down to the smallest subnormal)
        As, _ = _pow2_scaled(A2)
        Bs, _ = _pow2_scaled(B2)
        if n == 1:
            q = _shortest_arc(As[0], Bs[0])
        else:
            Bm = _sum_rows(_ops.attitude_profile_sums, [As, Bs, w], 9)
            K = _symmetric4(np.array(_ops.davenport_matrix_scalar(*Bm.tolist())[0]))
            vals, vecs = _eigh(K)
            if vals[3] - vals[2] <= 1e-10 * max(abs(vals[3]), abs(vals[0]), np.finfo(float).tiny):
                warnings.warn("align_vectors: the optimal rotation is not unique (e.g. all vectors parallel)", UserWarning, stacklevel=2)
            q = np.array(_ops.quat_normalize_scalar(*vecs[:, -1].tolist())[0])
        # the residual is not invariant: a and b scaled by one common power of two 2**-e (a vector
        # much shorter than the longest may underflow, negligible in the sum), scaled back after
        AB, e = _pow2_scaled(np.concatenate([A2, B2]))
        qs = np.broadcast_to(q, (n, 4))
        ss = max(float(_sum_rows(_ops.align_residual_sums, [qs, AB[:n], AB[n:], w], 1)[0]), 0.0)
        # rssd = sqrt(ss 2**ew) 2**e: the odd power of two of ew inside the square root
        rssd = math.sqrt(ss * (2.0 if ew % 2 else 1.0))
        try:
            rssd = math.ldexp(rssd, e + ew // 2)
        except OverflowError:  # beyond the largest float
            rssd = math.inf
        return _new(q), rssd

    # ------------------------------------------------------------------ conversions

    def as_quat(self, *, scalar_first=True) -> np.ndarray:
        """Unit quaternions ``(..., 4)`` with ``w >= 0``, **scalar first** unless ``scalar_first=False``
        (scipy's default order ``(x, y, z, w)``; note scipy's default is ``False``, ours ``True``).

        Examples
        --------
        >>> Rotation.identity().as_quat(scalar_first=False)
        array([0., 0., 0., 1.])
        """
        if _flag(scalar_first, "scalar_first"):
            return np.array(self._q)
        return self._q[..., [1, 2, 3, 0]]

    def as_matrix(self) -> np.ndarray:
        """Rotation matrices ``(..., 3, 3)``.

        Examples
        --------
        >>> Rotation.identity().as_matrix()
        array([[1., 0., 0.],
               [0., 1., 0.],
               [0., 0., 1.]])
        """
        w = self._rv
        if w is not None:  # built from rotation vectors: Rodrigues' formula on them directly, always
            if w.ndim == 1:  # exp_map's compiled single path (w was validated when built)
                return np.array(_scalar("exp_map")(*w.tolist())[0]).reshape(3, 3)
            return _call(_so3.exp_map, [_rows(w, 3)], w.shape[:-1], (3, 3))
        q = self._qc
        if q.ndim == 1:
            return np.array(_quat.quat_to_matrix_scalar(*q.tolist())[0]).reshape(3, 3)
        return _call(_quat.quat_to_matrix, [_rows(q, 4)], q.shape[:-1], (3, 3))

    def as_rotvec(self, *, degrees=False) -> np.ndarray:
        """Rotation vectors ``(..., 3)`` with ``|w|`` in ``[0, pi]`` (degrees if ``degrees``).

        Examples
        --------
        >>> Rotation.from_rotvec([0.0, 0.0, 0.5]).as_rotvec()
        array([0. , 0. , 0.5])
        """
        q = self._q
        if q.ndim == 1:
            w = np.array(_scalar("quat_to_rotvec")(*q.tolist())[0])
        else:
            w = _call(_quat.quat_to_rotvec, [_rows(q, 4)], q.shape[:-1], (3,))
        return np.rad2deg(w) if _flag(degrees, "degrees") else w

    def as_euler(self, seq, *, degrees=False) -> np.ndarray:
        """Euler angles ``(..., 3)`` about the axes of ``seq`` (see :meth:`from_euler`).

        Any of the 24 three-axis conventions (:func:`rotations.quat_to_euler`, straight from the
        quaternion): the middle angle is in ``[-pi/2, pi/2]`` (Tait–Bryan, three different axes) or
        ``[0, pi]`` (proper Euler, ``'zxz'``, ...), the others in ``[-pi, pi]``; at gimbal lock the
        angle of the last rotation about a fixed axis is 0 (the third for lowercase ``seq``).

        Examples
        --------
        >>> np.round(Rotation.from_euler("zyx", [0.3, 0.2, 0.1]).as_euler("zyx"), 12)
        array([0.3, 0.2, 0.1])
        """
        axes, _ = conventions.parse_axes(seq)
        if len(axes) != 3:
            raise ValueError(f"seq must have three axes for as_euler, got {seq!r}")
        return np.asarray(quat_to_euler(self._q, seq, degrees=_flag(degrees, "degrees")))

    def as_axis_angle(self) -> tuple[np.ndarray, np.ndarray]:
        """Unit axes ``(..., 3)`` and angles ``(...)`` in ``[0, pi]``; the identity gets axis ``(1, 0, 0)``.

        Examples
        --------
        >>> axis, angle = Rotation.from_rotvec([0.0, 0.5, 0.0]).as_axis_angle()
        >>> axis, float(angle)
        (array([0., 1., 0.]), 0.5)
        """
        w = self.as_rotvec()
        t = self.magnitude()
        tt = np.asarray(t)[..., None]
        with np.errstate(all="ignore"):  # a tiny angle's quotient may underflow: not the caller's event
            axis = np.where(tt > 0, w / np.where(tt > 0, tt, 1.0), np.array([1.0, 0.0, 0.0]))
        return axis, t

    # ------------------------------------------------------------------ the group

    def __mul__(self, other) -> Rotation:
        """``self * other``: first ``other``, then ``self`` (batch shapes broadcast)."""
        if not isinstance(other, Rotation):
            return NotImplemented
        p, q = self._q, other._q
        if p.ndim == 1 and q.ndim == 1:
            return _new(np.array(_ops.quat_compose_scalar(*p.tolist(), *q.tolist())[0]))
        (pr, qr), batch = _broadcast([p, q], ["self", "other"], [(4,), (4,)])
        return _new(_call(_ops.quat_compose, [pr, qr], batch, (4,)))

    __matmul__ = __mul__

    def __pow__(self, n) -> Rotation:
        """The ``n``-th power (any finite ``n`` with ``n`` times the angle a finite float): the rotation
        by ``n`` times the angle about the same axis, the product reduced modulo 2 pi exactly."""
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, numbers.Real):
            raise TypeError(f"n must be a real number, got {type(n).__name__}")
        try:
            p = float(n)
        except OverflowError:  # an int beyond float's range
            p = math.inf
        if not math.isfinite(p):
            raise ValueError(f"n must be finite, got {_api.short_repr(n)}")
        axis, angle = self.as_axis_angle()
        return Rotation.from_rotvec(_rotvecs_of(axis, angle, p))

    def inv(self) -> Rotation:
        """The inverse rotations (conjugate quaternions; ``w >= 0`` is kept).

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.1, 0.2, 0.3])
        >>> bool(np.allclose((r * r.inv()).as_quat(), [1, 0, 0, 0]))
        True
        """
        q = self._q
        if q.ndim == 1:
            w, x, y, z = q.tolist()
            return _new(np.array((w, -x, -y, -z)))
        return _new(_call(_ops.quat_inverse, [_rows(q, 4)], q.shape[:-1], (4,)))

    def apply(self, vectors, inverse=False) -> np.ndarray:
        """The vectors rotated, ``q (0, v) q*`` (``q* (0, v) q`` if ``inverse``); batch shapes broadcast.

        Parameters
        ----------
        vectors : array_like, shape (..., 3)
            Finite, ``|v_i| < 1e300``.
        inverse : bool, default False

        Returns
        -------
        ndarray, shape (..., 3)
            Of the broadcast batch shape of the rotations and the vectors (``(3,)`` for one of each).

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.0, 0.0, np.pi / 2])
        >>> np.round(r.apply([[1.0, 0, 0], [0, 1.0, 0]]), 12)
        array([[ 0.,  1.,  0.],
               [-1.,  0.,  0.]])
        """
        q = self._q
        inv = inverse is True or (inverse is not False and _flag(inverse, "inverse"))
        if q.ndim == 1:
            vals = _plain(vectors, 3)
            if vals is not None and _within(vals, _VEC_BIG):
                fn = _ops.quat_apply_inverse_scalar if inv else _ops.quat_apply_scalar
                return np.array(fn(*q.tolist(), *vals)[0])
        v = _real(vectors, "vectors", (3,), _VEC_BIG)
        (qr, vr), batch = _broadcast([q, v], ["rotations", "vectors"], [(4,), (3,)])
        return _call(_ops.quat_apply_inverse if inv else _ops.quat_apply, [qr, vr], batch, (3,))

    def magnitude(self):
        """Rotation angles in ``[0, pi]``: a float for a single rotation, else an array of the batch shape.

        Examples
        --------
        >>> round(Rotation.from_rotvec([0.0, 0.3, 0.4]).magnitude(), 12)
        0.5
        """
        q = self._q
        if q.ndim == 1:
            return _scalar("quat_magnitude")(*q.tolist())[0][0]
        return _call(_ops.quat_magnitude, [_rows(q, 4)], q.shape[:-1], ())

    def approx_equal(self, other, atol=None, *, degrees=False):
        """Whether ``self`` and ``other`` differ by a rotation of angle below ``atol`` (default 1e-8 rad).

        The angle is that of ``other * self.inv()``, as in scipy.  Batch shapes broadcast.

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.1, 0.2, 0.3])
        >>> r.approx_equal(Rotation.from_quat(-r.as_quat()))
        True
        """
        if not isinstance(other, Rotation):
            raise TypeError(f"other must be a Rotation, got {type(other).__name__}")
        deg = _flag(degrees, "degrees")
        tol = 1e-8 if atol is None else _tolerance(atol, "atol")
        if deg and atol is not None:
            tol = math.radians(tol)
        angle = (other * self.inv()).magnitude()
        return bool(angle < tol) if np.ndim(angle) == 0 else angle < tol

    def mean(self, weights=None) -> Rotation:
        """The chordal L2 mean: the rotation maximising ``sum_i w_i (q . q_i)^2``.

        It is the top eigenvector of ``M = sum_i w_i q_i q_i^T`` (the quaternion eigenvector method
        of Markley et al.), which minimises the weighted sum of squared chordal distances
        ``|R - R_i|_F^2``; it does not depend on the signs of the ``q_i``.  A single rotation is its
        own mean.

        Parameters
        ----------
        weights : array_like of the batch shape, optional
            Non-negative, finite, not all zero.

        Examples
        --------
        >>> r = Rotation.from_rotvec([[0.0, 0, 0.1], [0.0, 0, 0.3]])
        >>> r.mean().approx_equal(Rotation.from_rotvec([0.0, 0.0, 0.2]))
        True
        """
        q = self._q
        # weights scaled by a power of two to a largest weight in [0.5, 1): the weighted sums neither
        # overflow (weights near the largest float) nor lose their bits to underflow (subnormal
        # weights), and the mean does not depend on a common factor of the weights
        w = None if weights is None else _pow2_scaled(_weights(weights, "weights", q.shape[:-1]))[0]
        if q.ndim == 1:  # given weights were checked all the same
            return self
        if not q.shape[0]:
            raise ValueError("mean of an empty Rotation")
        if w is None:  # the terms at w = 1, bit for bit, without an array of ones to read
            M = _symmetric4(_sum_rows(_ops.quat_mean_matrix_unweighted_sums, [_rows(q, 4)], 10))
        else:
            M = _symmetric4(_sum_rows(_ops.quat_mean_matrix_sums, [_rows(q, 4), w], 10))
        return _new(_top_eigenvector(M))

    # ------------------------------------------------------------------ batch behaviour

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape: ``()`` for a single rotation."""
        return (self._rv if self._qc is None else self._qc).shape[:-1]

    @property
    def single(self) -> bool:
        """Whether this is a single rotation (not a batch)."""
        return self.shape == ()

    def __len__(self) -> int:
        shape = self.shape
        if not shape:
            raise TypeError("a single rotation has no len()")
        return shape[0]

    def __getitem__(self, index) -> Rotation:
        q = self._q
        if q.ndim == 1:
            raise TypeError("a single rotation is not subscriptable")
        if isinstance(index, Rotation) or isinstance(index, (str, bytes)):
            raise TypeError(f"index must be an integer, slice or array index, got {type(index).__name__}")
        rows = np.arange(math.prod(self.shape)).reshape(self.shape)[index]
        if self._rv is not None:  # the rows keep their rotation vectors (and so their matrices)
            return _from_rotvecs(self._rv.reshape(-1, 3)[rows])
        return _new(q.reshape(-1, 4)[rows])

    def __iter__(self):
        if self.single:
            raise TypeError("a single rotation is not iterable")
        for k in range(self.shape[0]):
            yield self[k]

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"Rotation.from_quat({np.array2string(self._q, separator=', ', precision=6)})"


def _count(num, name: str) -> int:
    if isinstance(num, (bool, np.bool_)) or not isinstance(num, numbers.Integral):
        raise TypeError(f"{name} must be None or a non-negative integer, got {type(num).__name__}")
    if num < 0:
        raise ValueError(f"{name} must be non-negative, got {num}")
    return int(num)


def _shortest_arc(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The unit canonical quaternion of the shortest rotation taking ``b`` onto ``a`` (both non-zero)."""
    if not (a.any() and b.any()):
        raise ValueError("a and b must be non-zero vectors to align a single pair")
    h = np.array(_ops.shortest_arc_scalar(*a.tolist(), *b.tolist())[0])
    # The kernel's b x a is within 1.5 ulp of each component (Kahan's difference of products), so
    # it is zero only where b is exactly antiparallel to a (h = 0; b parallel to a has h_w > 0):
    # then any half turn about a normal of b.  Anything else, however close, has its own axis.
    if not h.any():
        n = np.cross(b, np.eye(3)[int(np.argmin(np.abs(b)))])
        h = np.concatenate(([0.0], n))
    h, _ = _pow2_scaled(h)  # |h|^2 neither under- nor overflows (h can be as small as |a||b| 1e-300)
    return np.array(_ops.quat_normalize_scalar(*h.tolist())[0])


def nearest_rotation(M) -> np.ndarray:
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
    A = _real(M, "M", (3, 3), math.inf)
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
    batch = A.shape[:-2]
    if not batch:
        return np.array(_ops.polar_rotation_scalar(*U.ravel().tolist(), *Vt.ravel().tolist())[0]).reshape(3, 3)
    return _call(_ops.polar_rotation, [_rows(U, 9), _rows(Vt, 9)], batch, (3, 3))


class Slerp:
    """Spherical linear interpolation: along the geodesic (constant angular speed) between key rotations.

    Between keys ``i`` and ``i + 1`` the result is ``p exp(t log(p* q))`` on the shorter arc, with
    ``t = (time - times[i]) / (times[i+1] - times[i])`` (scipy's ``Slerp``).

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing, finite key times, ``N >= 2``.
    rotations : Rotation
        ``N`` key rotations (batch shape ``(N,)``).

    Examples
    --------
    >>> keys = Rotation.from_rotvec([[0.0, 0, 0], [0.0, 0, 1.0]])
    >>> np.round(Slerp([0.0, 1.0], keys)([0.25, 0.5]).as_rotvec(), 12)
    array([[0.  , 0.  , 0.25],
           [0.  , 0.  , 0.5 ]])
    """

    __slots__ = ("times", "rotations")

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError(f"rotations must be a Rotation, got {type(rotations).__name__}")
        if rotations.single or rotations._q.ndim != 2:
            raise ValueError(f"rotations must be a 1-d batch of key rotations, got shape {rotations.shape}")
        t = _real(times, "times", ())
        if t.ndim != 1 or t.shape[0] != rotations.shape[0]:
            raise ValueError(f"times must have shape ({rotations.shape[0]},), one per key rotation, got {t.shape}")
        if t.shape[0] < 2:
            raise ValueError("times must hold at least 2 key times")
        if not np.all(t[1:] > t[:-1]):  # not np.diff: the difference of keys +-1e308 overflows
            raise ValueError("times must be strictly increasing")
        self.times = np.array(t)
        self.times.flags.writeable = False
        self.rotations = rotations

    def __call__(self, times) -> Rotation:
        """The interpolated rotations at ``times`` (within ``[times[0], times[-1]]``); single for a scalar."""
        t = _real(times, "times", ())
        k = self.times
        if t.size and (t.min() < k[0] or t.max() > k[-1]):
            raise ValueError(f"times must lie within [{k[0]:g}, {k[-1]:g}], the key times' range")
        idx = np.clip(np.searchsorted(k, t, side="right") - 1, 0, k.shape[0] - 2)
        k0, k1 = k[idx], k[idx + 1]
        with np.errstate(all="ignore"):  # a fraction may underflow: not the caller's event
            if max(-k[0], k[-1]) < 2.0**1023:  # then no difference below overflows (|k| < 2^1023)
                frac = (t - k0) / (k1 - k0)
            else:
                # halved first, exactly (a key this large is a normal number): t - k0 <= k1 - k0 < 2^1024.
                # A time halved into the subnormals loses a bit, negligible next to the span's 2^1023
                frac = (t * 0.5 - k0 * 0.5) / (k1 * 0.5 - k0 * 0.5)
        q = self.rotations._q
        batch = t.shape
        if not batch:
            i = int(idx)
            return _new(np.array(_scalar("quat_slerp")(*q[i].tolist(), *q[i + 1].tolist(), float(frac))[0]))
        p0, p1 = q[idx.reshape(-1)], q[idx.reshape(-1) + 1]
        return _new(_call(_ops.quat_slerp, [p0, p1, frac.reshape(-1)], batch, (4,)))
