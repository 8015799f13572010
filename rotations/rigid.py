"""``RigidTransform``: an immutable, batch-shaped rigid motion (a pose, an element of SE(3)) over the generated kernels.

Method names and semantics follow :class:`scipy.spatial.transform.RigidTransform`, with the book's
conventions where the two differ: **dual quaternions are scalar first** in each half (``scalar_first=True``
by default; scipy's default is ``False``), a transform matrix whose rotation block is not a rotation within
``atol`` is refused (scipy orthonormalises it: pass ``orthonormalize=True``), and ``apply`` takes ``vectors``.

A ``RigidTransform`` holds a :class:`~rotations.Rotation` ``R`` and translations ``t`` of the same batch
shape; it maps ``x`` to ``R x + t``.  A façade: every formula is a runner of the package (the rotation's
own, :func:`rotations.left_jacobian`, :func:`rotations.left_jacobian_inv`), whose rules check and name
the arguments.  The SE(3) exponential of ``xi = (omega, v)`` (rotation first, as scipy's exponential
coordinates) is ``[[exp(omega), J_l(omega) v], [0, 1]]`` and its log ``(log R, J_l(log R)^-1 t)``.

>>> import numpy as np
>>> from rotations import RigidTransform, Rotation
>>> T = RigidTransform.from_components([1.0, 0.0, 0.0], Rotation.from_rotvec([0.0, 0.0, np.pi / 2]))
>>> np.round(T.apply([1.0, 0.0, 0.0]), 12)
array([1., 1., 0.])
>>> np.round((T * T.inv()).as_matrix(), 12)
array([[1., 0., 0., 0.],
       [0., 1., 0., 0.],
       [0., 0., 1., 0.],
       [0., 0., 0., 1.]])
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Iterator
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _api
from .functions import left_jacobian, left_jacobian_inv
from .rotation import Rotation, _from_rotvecs, _new
from .rotation_math import pow2_scaled
from .spec import ATOL, MAX_MAGNITUDE, VECTOR_MAGNITUDE, Arg, Finite, index_text

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    FloatArray = NDArray[np.float64]

__all__ = ["RigidTransform"]

#: The rotation block of a transform matrix: matrix_to_quat's rules (a rotation within atol), named as the caller wrote it.
_K = _api.Facade(block=("matrix_to_quat", ("matrix[..., :3, :3]",)))
#: Translations (and the entries they come from) below VECTOR_MAGNITUDE: ``Rotation.apply`` takes them.
_MATRIX = Arg("matrix", (4, 4), (Finite(VECTOR_MAGNITUDE),))
_TRANSLATION = Arg("translation", (3,), (Finite(VECTOR_MAGNITUDE),))
_EXP = Arg("exp_coords", (6,), (Finite(VECTOR_MAGNITUDE),))
_DUAL = Arg("dual_quat", (8,), (Finite(MAX_MAGNITUDE),))
_BOTTOM = np.array([0.0, 0.0, 0.0, 1.0])


def _make(r: Rotation, t: FloatArray) -> RigidTransform:
    """A RigidTransform of rotations ``r`` and translations ``t`` (owned: made read-only, not copied) of one batch shape."""
    T = object.__new__(RigidTransform)
    t.flags.writeable = False
    object.__setattr__(T, "_r", r)
    object.__setattr__(T, "_t", t)
    return T


def _broadcast_rotation(r: Rotation, batch: tuple[int, ...]) -> Rotation:
    """``r`` repeated to the batch shape ``batch`` (its rotation vectors kept, if it was built from them)."""
    if r.shape == batch:
        return r
    if r._rv is not None:
        return _from_rotvecs(np.array(np.broadcast_to(r._rv, batch + (3,))))
    return _new(np.array(np.broadcast_to(r._q, batch + (4,))))


def _matvec(M: FloatArray, v: FloatArray) -> FloatArray:
    """``M @ v`` over the batch: the three products of each row summed in order (no BLAS)."""
    with np.errstate(under="ignore"):  # products of tiny entries: negligible next to the others
        return M[..., 0] * v[..., 0, None] + M[..., 1] * v[..., 1, None] + M[..., 2] * v[..., 2, None]


def _vector_part_of_product(p: FloatArray, q: FloatArray) -> FloatArray:
    """The vector part of the Hamilton product ``p q`` of scalar-first quaternions."""
    with np.errstate(under="ignore"):
        return p[..., :1] * q[..., 1:] + q[..., :1] * p[..., 1:] + np.cross(p[..., 1:], q[..., 1:])


class RigidTransform:
    """Rigid motions ``x -> R x + t`` in 3D, single or batched: a :class:`~rotations.Rotation` and translations.

    Build one with the ``from_*`` class methods, :meth:`identity` or :meth:`concatenate`; the object is
    immutable and its batch shape is :attr:`shape` (``()`` for a single transform).  ``p * q`` (or
    ``p @ q``) is "first ``q``, then ``p``", the matrix product ``p.as_matrix() @ q.as_matrix()``, as in
    scipy; batch shapes broadcast.  ``RigidTransform(matrix)`` is :meth:`from_matrix`.

    .. note:: Dual quaternions are **scalar first** in each half by default (``scalar_first=True``);
       scipy's default is ``scalar_first=False``.

    Examples
    --------
    >>> T = RigidTransform.from_exp_coords([0.0, 0.0, np.pi / 2, 1.0, 0.0, 0.0])
    >>> np.round(T.as_matrix(), 12)
    array([[ 0.        , -1.        ,  0.        ,  0.63661977],
           [ 1.        ,  0.        ,  0.        ,  0.63661977],
           [ 0.        ,  0.        ,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  0.        ,  1.        ]])
    """

    __slots__ = ("_r", "_t")
    _r: Rotation
    _t: FloatArray

    def __init__(self, matrix: ArrayLike, *, orthonormalize: bool = False, atol: float = ATOL) -> None:
        T = RigidTransform.from_matrix(matrix, orthonormalize=orthonormalize, atol=atol)
        object.__setattr__(self, "_r", T._r)
        object.__setattr__(self, "_t", T._t)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("RigidTransform is immutable")

    def __delattr__(self, name: str) -> None:
        raise AttributeError("RigidTransform is immutable")

    def __reduce__(self) -> tuple[Any, tuple[Rotation, FloatArray]]:
        return (_make, (self._r, np.array(self._t)))

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_matrix(cls, matrix: ArrayLike, *, orthonormalize: bool = False, atol: float = ATOL) -> RigidTransform:
        """Transforms of 4x4 matrices ``[[R, t], [0, 1]]`` ``(..., 4, 4)``: the bottom row exactly
        ``(0, 0, 0, 1)``, finite entries below 1e300, and ``R`` a rotation within ``atol``
        (``|R R^T - I|_F <= atol``, ``det R > 0``, as :meth:`Rotation.from_matrix`) unless
        ``orthonormalize``: then ``R`` is projected onto the nearest rotation (scipy always projects).

        Examples
        --------
        >>> M = np.eye(4); M[:3, 3] = [1.0, 2.0, 3.0]
        >>> RigidTransform.from_matrix(M).translation
        array([1., 2., 3.])
        """
        m = _api.validated(matrix, _MATRIX)
        bad = ~(m[..., 3, :] == _BOTTOM).all(axis=-1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            where = index_text(i, bad.shape) if bad.ndim else ""
            row = m.reshape(-1, 4, 4)[i, 3]
            raise ValueError(f"matrix must have the bottom row (0, 0, 0, 1), got {np.array2string(row, separator=', ')}{where}")
        if _api.check_flag(orthonormalize, "orthonormalize"):
            r = Rotation.from_matrix(m[..., :3, :3], orthonormalize=True)
        else:
            r = _new(_K["block"](m[..., :3, :3], atol=atol))
        return _make(r, np.array(m[..., :3, 3]))

    @classmethod
    def from_rotation(cls, rotation: Rotation) -> RigidTransform:
        """Pure rotations (no translation), of the batch shape of ``rotation``.

        Examples
        --------
        >>> T = RigidTransform.from_rotation(Rotation.from_rotvec([0.0, 0.0, np.pi / 2]))
        >>> np.round(T.apply([1.0, 0.0, 0.0]), 12)
        array([0., 1., 0.])
        """
        if not isinstance(rotation, Rotation):
            raise TypeError(f"rotation must be a Rotation, got {type(rotation).__name__}")
        return _make(rotation, np.zeros(rotation.shape + (3,)))

    @classmethod
    def from_translation(cls, translation: ArrayLike) -> RigidTransform:
        """Pure translations by ``translation`` ``(..., 3)`` (finite, entries below 1e300).

        Examples
        --------
        >>> RigidTransform.from_translation([[1.0, 0, 0], [0, 2.0, 0]]).apply([0.0, 0.0, 1.0])
        array([[1., 0., 1.],
               [0., 2., 1.]])
        """
        t = _api.validated(translation, _TRANSLATION, copy=True)
        return _make(_identity_rotation(t.shape[:-1]), t)

    @classmethod
    def from_components(cls, translation: ArrayLike, rotation: Rotation) -> RigidTransform:
        """The rotation ``rotation`` followed by the translation ``translation`` ``(..., 3)``:
        ``x -> R x + t``; batch shapes broadcast.

        Examples
        --------
        >>> T = RigidTransform.from_components([0.0, 0.0, 1.0], Rotation.from_rotvec([0.0, 0.0, np.pi]))
        >>> np.round(T.apply([1.0, 0.0, 0.0]), 12)
        array([-1.,  0.,  1.])
        """
        if not isinstance(rotation, Rotation):
            raise TypeError(f"rotation must be a Rotation, got {type(rotation).__name__}")
        t = _api.validated(translation, _TRANSLATION, copy=True)
        batch = _api.broadcast_shapes([t.shape[:-1], rotation.shape], ["translation", "rotation"])
        if t.shape[:-1] != batch:
            t = np.array(np.broadcast_to(t, batch + (3,)))
        return _make(_broadcast_rotation(rotation, batch), t)

    @classmethod
    def from_exp_coords(cls, exp_coords: ArrayLike) -> RigidTransform:
        """The SE(3) exponential of ``exp_coords`` ``(..., 6)`` = ``(omega, v)``, rotation first
        (scipy's ``[rx, ry, rz, vx, vy, vz]``): ``R = exp(omega)`` (the rotation vector ``omega``,
        ``|omega_i| < 1e16``) and ``t = J_l(omega) v`` (:func:`rotations.left_jacobian`).

        Examples
        --------
        >>> RigidTransform.from_exp_coords([0.0, 0.0, 0.0, 4.0, -2.0, 3.0]).translation
        array([ 4., -2.,  3.])
        """
        x = _api.validated(exp_coords, _EXP)
        rotvec = _api.RUNNERS["rotvec_to_quat"].args[0]  # Rotation.from_rotvec's rules, named here
        w = _api.validated(x[..., :3], dataclasses.replace(rotvec, name="exp_coords[..., :3]"), copy=True)
        return _make(_from_rotvecs(w), _matvec(left_jacobian(w), x[..., 3:]))

    @classmethod
    def from_dual_quat(cls, dual_quat: ArrayLike, *, scalar_first: bool = True) -> RigidTransform:
        """Transforms of dual quaternions ``dual_quat`` ``(..., 8)``: the real part ``r`` (non-zero,
        normalised: the rotation) then the dual part ``d``, each **scalar first** by default
        (``scalar_first=False``: scipy's default order, each half ``(x, y, z, w)``).  The translation is
        ``2 vec(d r*) / |r|^2``: the part of ``d`` along ``r`` is ignored, as scipy's normalisation does.

        Examples
        --------
        >>> RigidTransform.from_dual_quat([1.0, 0, 0, 0, 0, 0.5, 1.0, 1.5]).translation
        array([1., 2., 3.])
        """
        x = _api.validated(dual_quat, _DUAL)
        if not _api.check_flag(scalar_first, "scalar_first"):
            x = x[..., [3, 0, 1, 2, 7, 4, 5, 6]]
        r, d = x[..., :4], x[..., 4:]
        zero = ~r.any(axis=-1)
        if zero.any():
            where = index_text(int(np.flatnonzero(zero)[0]), zero.shape) if zero.ndim else ""
            raise ValueError(f"dual_quat must have a non-zero real part (its first four entries), got all zeros{where}")
        # each row scaled by the power of two that brings its real part's largest entry into [0.5, 1) (exact)
        e = np.frexp(np.abs(r).max(axis=-1, keepdims=True))[1]
        with np.errstate(under="ignore"):  # tiny entries next to the largest: negligible
            rs, ds = np.ldexp(r, -e), np.ldexp(d, -e)
            conj = rs * np.array([1.0, -1.0, -1.0, -1.0])
            t = 2.0 * _vector_part_of_product(ds, conj) / np.einsum("...i,...i->...", rs, rs)[..., None]
        if not np.isfinite(t).all():
            raise ValueError("dual_quat has a translation beyond the largest float")
        return _make(Rotation.from_quat(r), t)

    @classmethod
    def identity(cls, num: int | None = None, *, shape: int | tuple[int, ...] | None = None) -> RigidTransform:
        """The identity: single if ``num`` and ``shape`` are None, else ``num`` copies (or of batch shape ``shape``).

        Examples
        --------
        >>> RigidTransform.identity(2).shape
        (2,)
        """
        if num is not None and shape is not None:
            raise ValueError("give at most one of num and shape")
        if shape is None:
            batch: tuple[int, ...] = () if num is None else (_api.check_count(num, "num"),)
        else:
            dims = (shape,) if not isinstance(shape, tuple) else shape
            batch = tuple(_api.check_count(s, "shape") for s in dims)
        return _make(_identity_rotation(batch), np.zeros(batch + (3,)))

    @classmethod
    def concatenate(cls, transforms: RigidTransform | Iterable[RigidTransform]) -> RigidTransform:
        """One batch of the given transforms in order (single transforms count as batches of one).

        Examples
        --------
        >>> len(RigidTransform.concatenate([RigidTransform.identity(), RigidTransform.identity(2)]))
        3
        """
        items = [transforms] if isinstance(transforms, RigidTransform) else transforms
        if isinstance(items, (str, bytes)) or not hasattr(items, "__iter__"):
            raise TypeError(f"transforms must be a sequence of RigidTransform objects, got {type(items).__name__}")
        items = list(items)
        if not all(isinstance(T, RigidTransform) for T in items):
            raise TypeError("transforms must be a sequence of RigidTransform objects")
        if not items:
            raise ValueError("transforms must not be empty")
        parts = [T._t[None] if T.single else T._t for T in items]
        try:
            t = np.concatenate(parts, axis=0)
        except ValueError:
            raise ValueError("transforms must have the same batch shape after their first axis, got " + ", ".join(str(p.shape[:-1]) for p in parts)) from None
        return _make(Rotation.concatenate([T._r for T in items]), t)

    # ------------------------------------------------------------------ conversions

    def as_matrix(self) -> FloatArray:
        """The 4x4 matrices ``[[R, t], [0, 1]]`` ``(..., 4, 4)``.

        Examples
        --------
        >>> RigidTransform.from_translation([1.0, 2.0, 3.0]).as_matrix()[:3, 3]
        array([1., 2., 3.])
        """
        out = np.zeros(self.shape + (4, 4))
        out[..., :3, :3] = self._r.as_matrix()
        out[..., :3, 3] = self._t
        out[..., 3, 3] = 1.0
        return out

    def as_components(self) -> tuple[FloatArray, Rotation]:
        """``(translation, rotation)``, in scipy's order: ``x -> rotation.apply(x) + translation``.

        Examples
        --------
        >>> t, r = RigidTransform.from_translation([1.0, 2.0, 3.0]).as_components()
        >>> t, r.as_quat()
        (array([1., 2., 3.]), array([1., 0., 0., 0.]))
        """
        return self.translation, self._r

    def as_exp_coords(self) -> FloatArray:
        """The SE(3) log ``(omega, v)`` ``(..., 6)``: ``omega = log R`` (``|omega|`` in ``[0, pi]``, as
        :meth:`Rotation.as_rotvec`) and ``v = J_l(omega)^-1 t`` (:func:`rotations.left_jacobian_inv`).

        Examples
        --------
        >>> xi = [0.1, -0.2, 0.3, 1.0, 2.0, 3.0]
        >>> bool(np.allclose(RigidTransform.from_exp_coords(xi).as_exp_coords(), xi, rtol=0, atol=1e-15))
        True
        """
        w = self._r.as_rotvec()
        return np.concatenate([w, _matvec(left_jacobian_inv(w), self._t)], axis=-1)

    def as_dual_quat(self, *, scalar_first: bool = True) -> FloatArray:
        """Unit dual quaternions ``(..., 8)``: the real part ``r`` (the rotation's quaternion, ``w >= 0``)
        then the dual part ``d = (0, t) r / 2``, each **scalar first** unless ``scalar_first=False``
        (scipy's default order; scipy's own default is ``False``, ours ``True``).

        Examples
        --------
        >>> RigidTransform.from_translation([1.0, 2.0, 3.0]).as_dual_quat()
        array([1. , 0. , 0. , 0. , 0. , 0.5, 1. , 1.5])
        """
        q = self._r.as_quat()
        t = self._t
        d = np.empty(q.shape)
        with np.errstate(under="ignore"):  # products of tiny entries: negligible next to the others
            d[..., 0] = 0.0 - 0.5 * np.einsum("...i,...i->...", t, q[..., 1:])  # +0, not -0, for no translation
            d[..., 1:] = 0.5 * (q[..., :1] * t + np.cross(t, q[..., 1:]))
        out = np.concatenate([q, d], axis=-1)
        return out if _api.check_flag(scalar_first, "scalar_first") else out[..., [1, 2, 3, 0, 5, 6, 7, 4]]

    @property
    def rotation(self) -> Rotation:
        """The rotations ``R`` (a :class:`~rotations.Rotation`, immutable: shared, not copied)."""
        return self._r

    @property
    def translation(self) -> FloatArray:
        """The translations ``t`` ``(..., 3)`` (a new array)."""
        return np.array(self._t)

    # ------------------------------------------------------------------ the group

    def __mul__(self, other: object) -> RigidTransform:
        """``self * other``: first ``other``, then ``self``, ``(R1 R2, R1 t2 + t1)`` (batch shapes broadcast)."""
        if not isinstance(other, RigidTransform):
            return NotImplemented
        return _make(self._r * other._r, self._r.apply(other._t) + self._t)

    __matmul__ = __mul__

    def __pow__(self, n: float) -> RigidTransform:
        """The ``n``-th power (any real ``n``): ``exp(n log T)``, scipy's screw interpolation from the
        identity (``n = 0``: the identity, ``1``: ``self``, ``-1``: :meth:`inv`, exactly).  The rotation
        is :meth:`Rotation.__pow__` (``n`` times the angle, reduced exactly), the translation
        ``J_l(n omega) n v``; integer powers equal repeated products."""
        p = _api.check_real(n, "n")
        if p == 0.0:
            return RigidTransform.identity(shape=self.shape)
        if p == 1.0:
            return self
        if p == -1.0:
            return self.inv()
        xi = self.as_exp_coords()
        with np.errstate(all="ignore"):  # compared below
            nxi = xi * p
        if not (np.abs(nxi[..., :3]) < MAX_MAGNITUDE).all() or not (np.abs(nxi[..., 3:]) < VECTOR_MAGNITUDE).all():
            raise ValueError(f"n is too large: n = {p:g} times the exponential coordinates is beyond {MAX_MAGNITUDE:g} (rotation) or {VECTOR_MAGNITUDE:g}")
        return _make(self._r**p, _matvec(left_jacobian(nxi[..., :3]), nxi[..., 3:]))

    def inv(self) -> RigidTransform:
        """The inverse transforms ``(R^-1, -R^-1 t)``.

        Examples
        --------
        >>> T = RigidTransform.from_exp_coords([0.1, 0.2, 0.3, 1.0, 2.0, 3.0])
        >>> bool(np.allclose((T * T.inv()).as_matrix(), np.eye(4), rtol=0, atol=1e-15))
        True
        """
        r = self._r.inv()
        return _make(r, -r.apply(self._t))

    def apply(self, vectors: ArrayLike, inverse: bool = False) -> FloatArray:
        """``R v + t`` of the ``vectors`` ``(..., 3)`` (finite, entries below 1e300; ``R^-1 (v - t)`` if
        ``inverse``): of the broadcast batch shape of the transforms and the vectors.

        Examples
        --------
        >>> RigidTransform.from_translation([1.0, 0.0, 0.0]).apply([[0.0, 0, 0], [1.0, 1, 1]], inverse=True)
        array([[-1.,  0.,  0.],
               [ 0.,  1.,  1.]])
        """
        if inverse is True or (inverse is not False and _api.check_flag(inverse, "inverse")):
            return self._r.apply(vectors, inverse=True) - self._r.apply(self._t, inverse=True)
        return self._r.apply(vectors) + self._t

    def mean(self, weights: ArrayLike | None = None) -> RigidTransform:
        """The mean of the rotations (:meth:`Rotation.mean`, the chordal L2 mean) and of the
        translations (weighted by ``weights`` of the batch shape: non-negative, finite, not all zero),
        as scipy's ``mean`` over every axis.  A single transform is its own mean.

        Examples
        --------
        >>> RigidTransform.from_translation([[0.0, 0, 0], [2.0, 4.0, 0]]).mean().translation
        array([1., 2., 0.])
        """
        if self.shape and math.prod(self.shape) == 0:
            raise ValueError("mean of an empty RigidTransform")
        r = self._r.mean(weights)  # checks the weights
        if self.single:
            return self
        t = self._t.reshape(-1, 3)
        if weights is None:
            return _make(r, t.mean(axis=0))
        w = pow2_scaled(_api.check_weights(weights, "weights", self.shape))[0]
        return _make(r, (w[:, None] * t).sum(axis=0) / w.sum())

    def approx_equal(self, other: RigidTransform, atol: float | None = None, *, rotation_atol: float | None = None, degrees: bool = False) -> Any:
        """Whether ``self`` and ``other`` have translations within ``atol`` (Euclidean distance, default
        1e-8) and rotations within ``rotation_atol`` (:meth:`Rotation.approx_equal`: the angle of
        ``other.rotation * self.rotation.inv()``, default 1e-8 rad, degrees if ``degrees``); batch shapes
        broadcast.  scipy's ``RigidTransform`` has no ``approx_equal``.

        Examples
        --------
        >>> T = RigidTransform.from_translation([1.0, 0.0, 0.0])
        >>> T.approx_equal(RigidTransform.from_translation([1.0, 1e-10, 0.0]))
        True
        """
        if not isinstance(other, RigidTransform):
            raise TypeError(f"other must be a RigidTransform, got {type(other).__name__}")
        tol = 1e-8 if atol is None else _api.check_atol(atol)
        same_r = self._r.approx_equal(other._r, rotation_atol, degrees=degrees)
        with np.errstate(over="ignore", invalid="ignore"):  # a distance beyond the floats is not within tol
            d = self._t - other._t
            near = np.sqrt(np.einsum("...i,...i->...", d, d)) <= tol
        ok = same_r & near
        return bool(ok) if np.ndim(ok) == 0 else ok

    # ------------------------------------------------------------------ batch behaviour

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape: ``()`` for a single transform."""
        return self._t.shape[:-1]

    @property
    def single(self) -> bool:
        """Whether this is a single transform (not a batch)."""
        return self._t.ndim == 1

    def __len__(self) -> int:
        if self.single:
            raise TypeError("a single transform has no len()")
        return self.shape[0]

    def __getitem__(self, index: Any) -> RigidTransform:
        if self.single:
            raise TypeError("a single transform is not subscriptable")
        r = self._r[index]  # checks the index
        rows = np.arange(math.prod(self.shape)).reshape(self.shape)[index]
        return _make(r, self._t.reshape(-1, 3)[rows])

    def __iter__(self) -> Iterator[RigidTransform]:
        if self.single:
            raise TypeError("a single transform is not iterable")
        return (self[k] for k in range(self.shape[0]))  # not a generator function: iter() itself raises

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"RigidTransform.from_matrix({np.array2string(self.as_matrix(), separator=', ', precision=6)})"


def _identity_rotation(batch: tuple[int, ...]) -> Rotation:
    q = np.zeros(batch + (4,))
    q[..., 0] = 1.0
    return _new(q)
