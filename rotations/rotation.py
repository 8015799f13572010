"""``Rotation``: a batch-shaped rotation object over the generated kernels (its attributes fixed, its items assignable as in scipy).

Method names and semantics follow :class:`scipy.spatial.transform.Rotation` where the two overlap,
with one deliberate difference: **quaternions are scalar first** ``(w, x, y, z)`` everywhere, as in
the rest of this book (``scalar_first=True`` by default; pass ``scalar_first=False`` for scipy's
default order ``(x, y, z, w)``).

A ``Rotation`` holds unit quaternions ``batch + (4,)``, ``w >= 0`` (``batch == ()``: single).  Every formula
applied to them is printed from :mod:`rotations.derivations.ops`; only the eigen-solver and the SVD are NumPy's
(:mod:`rotations.rotation_math`).  A façade: each operation is a runner of :mod:`rotations._api`, whose rules
(:mod:`rotations.spec`, declared with the kernels) check and name its arguments.  ``Slerp``: :mod:`rotations.slerp`.

>>> import numpy as np
>>> from rotations import Rotation
>>> r = Rotation.from_rotvec([0.0, 0.0, np.pi / 2])
>>> np.round(r.apply([1.0, 0.0, 0.0]), 12)
array([0., 1., 0.])
>>> np.round((r * r).as_rotvec(), 12)
array([0.        , 0.        , 3.14159265])
"""
from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from . import _api, conventions, groups
from .functions import euler_to_quat, matrix_to_quat, quat_to_euler
from .rotation_math import aligned, chordal_mean, elementary_composed, nearest_rotation, rotvecs_of, unit_axes
from .spec import ATOL, Arg, Finite

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    FloatArray = NDArray[np.float64]

__all__ = ["Rotation", "nearest_rotation"]

# The object's operations (rotations._api.Declared): generated kernels, each input with the rules its derivation
# declares (None), renamed (a name), or the object's own unit quaternions (no rules: the kernel's own screen only).
_VECTORS = (Arg("rotations", (4,), ()), "vectors")
_K = _api.Facade(
    normalize=("quat_normalize", None), to_quat=("rotvec_to_quat", None), matrix=("quat_to_matrix", None),
    exp=("exp_map", None), rotvec=("quat_to_rotvec", None), magnitude=("quat_magnitude", None),
    compose=("quat_compose", (Arg("self", (4,), ()), Arg("other", (4,), ()))), inverse=("quat_inverse", None),
    apply=("quat_apply", _VECTORS), apply_inverse=("quat_apply_inverse", _VECTORS), uniform=("uniform_quat", None),
    axis_angle=("axis_angle_to_matrix", None), from_mrp=("mrp_to_quat", ("mrp",)), mrp=("quat_to_mrp", None),
    # assume_valid: the matrices' shape and finiteness only (the kernel's largest pivot needs no more to run)
    trusted_matrix=("matrix_to_quat", (Arg("R", (3, 3), (Finite(),)),)),
)


def _new(q: FloatArray) -> Rotation:
    """A Rotation around unit canonical quaternions ``q`` (trusted; made read-only, not copied)."""
    r = object.__new__(Rotation)
    q.flags.writeable = False
    object.__setattr__(r, "_qc", q)
    object.__setattr__(r, "_rv", None)
    return r


def _from_rotvecs(w: FloatArray) -> Rotation:
    """Rotations of checked rotation vectors ``w`` (owned, not the caller's), their quaternions computed
    on first use: ``as_matrix`` is then one kernel (``exp_map``), on one rotation as on a batch."""
    r = object.__new__(Rotation)
    w.flags.writeable = False
    object.__setattr__(r, "_qc", None)
    object.__setattr__(r, "_rv", w)
    return r


class Rotation:
    """Rotations in 3D, single or batched, stored as unit quaternions ``(w, x, y, z)`` with ``w >= 0``.

    Build one with the ``from_*`` class methods, :meth:`identity`, :meth:`random`, :meth:`align_vectors`,
    :meth:`create_group` or :meth:`concatenate`.  Its attributes cannot be set, but a batch's items can
    (``r[i] = other``, as in scipy).  Its batch shape is :attr:`shape` (``()`` for a single rotation).
    ``p * q`` (or ``p @ q``) is the composition "first ``q``, then ``p``", as in scipy; batch shapes broadcast.

    ``Rotation(q, scalar_first=True)`` is :meth:`from_quat` (non-zero quaternions ``(..., 4)``, normalised).

    .. note:: Quaternions are **scalar first** by default (``scalar_first=True`` in :meth:`from_quat`,
       :meth:`as_quat` and the constructor); pass ``scalar_first=False`` for scipy's default order.

    Examples
    --------
    >>> r = Rotation([1.0, 0.0, 0.0, 1.0])       # 90 degrees about z, scalar first
    >>> np.round(r.as_matrix(), 12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """

    # _qc: the unit quaternions, None until first use if built from rotation vectors _rv (kept: as_matrix is their exp_map)
    __slots__ = ("_qc", "_rv")
    _qc: FloatArray | None
    _rv: FloatArray | None

    def __init__(self, q: ArrayLike, *, scalar_first: bool = True) -> None:
        object.__setattr__(self, "_qc", Rotation.from_quat(q, scalar_first=scalar_first)._q)
        object.__setattr__(self, "_rv", None)

    @property
    def _q(self) -> FloatArray:
        q = self._qc
        if q is None:
            q = _K["to_quat"].own(cast("FloatArray", self._rv))
            q.flags.writeable = False
            object.__setattr__(self, "_qc", q)
        return q

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Rotation is immutable")

    def __delattr__(self, name: str) -> None:
        raise AttributeError("Rotation is immutable")

    def __reduce__(self) -> tuple[Any, tuple[FloatArray]]:
        if self._rv is not None:
            return (_from_rotvecs, (np.array(self._rv),))
        return (_new, (np.array(self._q),))

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_quat(cls, q: ArrayLike, *, scalar_first: bool = True) -> Rotation:
        """Rotations of non-zero quaternions ``q`` ``(..., 4)``, normalised (``q`` and ``-q`` give the
        same rotation); single for ``q`` of shape ``(4,)``, else of batch shape ``q.shape[:-1]``.

        **Scalar first** ``(w, x, y, z)`` by default; ``scalar_first=False`` reads ``(x, y, z, w)``,
        scipy's default order (scipy's own default is ``scalar_first=False``; ours is ``True``).

        Examples
        --------
        >>> np.round(Rotation.from_quat([0.0, 0.0, 0.0, 2.0]).as_quat(), 12)
        array([0., 0., 0., 1.])
        >>> Rotation.from_quat([0.0, 0.0, 1.0, 0.0], scalar_first=False).as_quat()  # scipy's order: z = 1
        array([0., 0., 0., 1.])
        """
        if not _api.check_flag(scalar_first, "scalar_first"):
            q = _api.as_real(q, "q", (4,))[..., [3, 0, 1, 2]]
        return _new(_K["normalize"](q))

    @classmethod
    def from_rotvec(cls, w: ArrayLike, *, degrees: bool = False) -> Rotation:
        """Rotations of rotation vectors ``w`` ``(..., 3)`` (axis times angle; radians, degrees if ``degrees``),
        ``|w_i| < 1e16`` as :func:`rotations.exp_map` (:meth:`from_axis_angle` takes any angle below 1e150).

        Examples
        --------
        >>> np.round(Rotation.from_rotvec([0.0, 0.0, 90.0], degrees=True).as_quat(), 12)
        array([0.70710678, 0.        , 0.        , 0.70710678])
        """
        arg = _K["to_quat"].args[0]  # the rotation vectors' rules, as rotvec_to_quat declares them
        if degrees is False or not _api.check_flag(degrees, "degrees"):
            return _from_rotvecs(_api.validated(w, arg, copy=True))
        with np.errstate(all="ignore"):  # a tiny angle in radians may underflow
            rad = np.deg2rad(_api.validated(w, Arg(arg.name, arg.shape)))
        return _from_rotvecs(_api.validated(rad, dataclasses.replace(arg, name="w (in radians)")))  # new: not copied

    @classmethod
    def from_matrix(cls, R: ArrayLike, *, orthonormalize: bool = False, atol: float = ATOL, assume_valid: bool = False) -> Rotation:
        """Rotations of rotation matrices ``R`` ``(..., 3, 3)``: ``|R R^T - I|_F <= atol`` (default 1e-6)
        and ``det R > 0``, unless ``orthonormalize``: then each matrix of rank at least 2 is projected
        onto the nearest rotation first (:func:`nearest_rotation`; scipy's ``from_matrix`` always
        projects, ours refuses a non-rotation unless asked) and ``atol`` is ignored.  ``assume_valid``
        (scipy's flag, for callers who know ``R`` are rotations): no check but shape and finiteness;
        a matrix that is not a rotation then gives an unspecified unit quaternion.

        Examples
        --------
        >>> noisy = np.eye(3) + 1e-3 * np.arange(9.0).reshape(3, 3)
        >>> r = Rotation.from_matrix(noisy, orthonormalize=True)
        >>> bool(np.allclose(r.as_matrix(), nearest_rotation(noisy)))
        True
        """
        if _api.check_flag(assume_valid, "assume_valid"):
            return _new(_K["trusted_matrix"](R))
        if _api.check_flag(orthonormalize, "orthonormalize"):
            return _new(matrix_to_quat(nearest_rotation(R)))
        return _new(matrix_to_quat(R, atol=atol))

    @classmethod
    def from_euler(cls, seq: str, angles: ArrayLike, *, degrees: bool = False) -> Rotation:
        """Rotations by ``angles`` ``(..., len(seq))`` (radians, degrees if ``degrees``; for one axis
        ``(...)`` too) about the axes of ``seq``: one to three of ``'xyz'`` (extrinsic: the fixed axes)
        or of ``'XYZ'`` (intrinsic: the moving axes), no axis twice in a row (scipy's spelling).  The
        book's convention ``R = Rz(gamma) Ry(beta) Rx(alpha)`` is ``'xyz'``.

        Examples
        --------
        >>> r = Rotation.from_euler("xyz", [0.1, 0.2, 0.3])
        >>> bool(np.allclose(r.as_matrix(), Rotation.from_euler("ZYX", [0.3, 0.2, 0.1]).as_matrix()))
        True
        """
        axes, intrinsic = conventions.parse_axes(seq)
        deg = _api.check_flag(degrees, "degrees")
        arg = _api.RUNNERS["euler_to_quat_xyz"].args[0]  # the Euler kernels' rules (|angle| < 1e150), checked as given
        if len(axes) == 3:  # each of the 24 conventions: one generated kernel straight to q (issue 14)
            return _new(euler_to_quat(_api.validated(angles, arg) if deg else angles, seq, degrees=deg))
        if len(axes) == 1:  # angles (...) or (..., 1)
            a = _api.validated(angles, dataclasses.replace(arg, shape=()))
            a = a if a.ndim and a.shape[-1] == 1 and a.ndim >= 2 else a[..., None]
        else:
            a = _api.validated(angles, dataclasses.replace(arg, shape=(2,)))
        if deg:
            with np.errstate(all="ignore"):  # a tiny angle in radians may underflow
                a = np.deg2rad(a)
        return _new(elementary_composed(a, axes, intrinsic))

    @classmethod
    def from_mrp(cls, mrp: ArrayLike) -> Rotation:
        """Rotations of modified Rodrigues parameters ``mrp`` ``(..., 3)`` (:func:`rotations.mrp_to_quat`:
        ``tan(t/4)`` times the axis; ``|mrp| > 1``, the shadow set, gives the same rotation as ``-mrp/|mrp|^2``).

        Examples
        --------
        >>> np.round(Rotation.from_mrp([0.0, 0.0, 1.0]).as_rotvec(), 12)
        array([0.        , 0.        , 3.14159265])
        """
        return _new(_K["from_mrp"](mrp))

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> Rotation:
        """The rotation group ``group``: ``'I'`` (icosahedral, 60), ``'O'`` (octahedral, 24), ``'T'``
        (tetrahedral, 12), ``'Cn'`` (cyclic, ``n`` turns about ``axis``), ``'Dn'`` (dihedral, ``2n``), in
        scipy's order (:mod:`rotations.groups`); ``axis`` ``'X'``, ``'Y'``, ``'Z'`` (or lowercase).

        Examples
        --------
        >>> len(Rotation.create_group("O")), len(Rotation.create_group("D4", axis="x"))
        (24, 8)
        """
        return _new(groups.group_quats(group, axis))

    @classmethod
    def from_axis_angle(cls, axis: ArrayLike, angle: ArrayLike) -> Rotation:
        """Rotations by ``angle`` about ``axis`` (non-zero, any finite length, need not be unit);
        batch shapes broadcast.  ``|angle| < 1e150``, reduced modulo 2 pi exactly.

        Examples
        --------
        >>> np.round(Rotation.from_axis_angle([0, 0, 2.0], np.pi / 2).as_rotvec(), 12)
        array([0.        , 0.        , 1.57079633])
        """
        axis_arg, angle_arg = _K["axis_angle"].args  # as axis_angle_to_matrix declares them
        ax = _api.validated(axis, axis_arg)
        t = _api.validated(angle, angle_arg)
        batch = _api.broadcast_shapes([ax.shape[:-1], t.shape], ["axis", "angle"])
        return cls.from_rotvec(np.broadcast_to(rotvecs_of(unit_axes(ax), t, 1.0), batch + (3,)))

    @classmethod
    def identity(cls, num: int | None = None) -> Rotation:
        """The identity: single if ``num`` is None, else ``num`` copies (batch shape ``(num,)``).

        Examples
        --------
        >>> Rotation.identity(2).as_quat()
        array([[1., 0., 0., 0.],
               [1., 0., 0., 0.]])
        """
        batch = () if num is None else (_api.check_count(num, "num"),)
        q = np.zeros(batch + (4,))
        q[..., 0] = 1.0
        return _new(q)

    @classmethod
    def random(cls, num: int | None = None, rng: int | np.random.Generator | None = None) -> Rotation:
        """Rotations drawn uniformly (Haar measure) on SO(3) by Shoemake's method: single if ``num`` is
        None, else ``num``; ``rng`` a seed or generator (``numpy.random.default_rng(rng)``).  The angle
        ``t`` has density ``(1 - cos t) / pi`` on ``[0, pi]``, the axis is uniform on the sphere
        (``tests/test_rotation.py`` tests both).

        Examples
        --------
        >>> Rotation.random(3, rng=0).shape
        (3,)
        """
        batch = () if num is None else (_api.check_count(num, "num"),)
        return _new(_K["uniform"].own(_api.check_seed(rng, "rng").random(batch + (3,))))

    @classmethod
    def concatenate(cls, rotations: Rotation | list[Rotation]) -> Rotation:
        """One batch of the given rotations in order (single rotations count as batches of one).

        Examples
        --------
        >>> len(Rotation.concatenate([Rotation.identity(), Rotation.random(2, rng=1)]))
        3
        """
        rotations = [rotations] if isinstance(rotations, Rotation) else rotations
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
    def align_vectors(cls, a: ArrayLike, b: ArrayLike, weights: ArrayLike | None = None) -> tuple[Rotation, float]:
        """The rotation ``R`` that best takes the vectors ``b`` onto ``a`` (Wahba's problem), and its residual.

        ``R`` (single) minimises ``sum_i w_i |a_i - R b_i|^2`` over the corresponding vectors ``a``,
        ``b`` (``(N, 3)`` or ``(3,)``; scipy's semantics: ``R.apply(b) ~ a``) and ``weights`` ``(N,)``
        (non-negative, finite, not all zero; scipy's one infinite weight is not supported), by
        Davenport's q-method: the top eigenvector of ``K(B)``, ``B = sum_i w_i a_i b_i^T``.  Vector
        lengths act as weights; a single pair gives the shortest arc, as in scipy.  The residual is
        ``rssd = sqrt(sum_i w_i |a_i - R b_i|^2)``, scipy's "root sum squared distance".  Warns
        (``UserWarning``) when ``R`` is not unique (all vectors parallel, or a degenerate eigenvalue).

        Examples
        --------
        >>> b = np.eye(3)
        >>> a = Rotation.from_rotvec([0.0, 0.0, 0.5]).apply(b)
        >>> r, rssd = Rotation.align_vectors(a, b)
        >>> r.approx_equal(Rotation.from_rotvec([0.0, 0.0, 0.5])), rssd < 1e-12
        (True, True)
        """
        q, rssd, unique = aligned(a, b, weights)
        if not unique:
            warnings.warn("align_vectors: the optimal rotation is not unique (e.g. all vectors parallel)", UserWarning, stacklevel=2)
        return _new(q), rssd

    # ------------------------------------------------------------------ conversions

    def as_quat(self, canonical: bool = False, *, scalar_first: bool = True) -> FloatArray:
        """Unit quaternions ``(..., 4)``, ``w >= 0``, **scalar first** unless ``scalar_first=False`` (scipy's
        default order).  ``canonical`` (scipy's flag): where ``w = 0`` too, the first non-zero of ``x, y, z``
        is positive (``w >= 0`` holds always).

        Examples
        --------
        >>> Rotation.identity().as_quat(scalar_first=False)
        array([0., 0., 0., 1.])
        """
        q = np.array(self._q)
        if _api.check_flag(canonical, "canonical"):
            q = groups.canonical(q)
        return q if _api.check_flag(scalar_first, "scalar_first") else q[..., [1, 2, 3, 0]]

    def as_matrix(self) -> FloatArray:
        """Rotation matrices ``(..., 3, 3)``.

        Examples
        --------
        >>> Rotation.identity().as_matrix()
        array([[1., 0., 0.],
               [0., 1., 0.],
               [0., 0., 1.]])
        """
        w = self._rv  # built from rotation vectors: Rodrigues' formula on them directly, always
        return cast("FloatArray", _K["matrix"].own(self._q) if w is None else _K["exp"].own(w))

    def as_rotvec(self, *, degrees: bool = False) -> FloatArray:
        """Rotation vectors ``(..., 3)`` with ``|w|`` in ``[0, pi]`` (degrees if ``degrees``).

        Examples
        --------
        >>> Rotation.from_rotvec([0.0, 0.0, 0.5]).as_rotvec()
        array([0. , 0. , 0.5])
        """
        w: FloatArray = _K["rotvec"].own(self._q)
        return np.rad2deg(w) if _api.check_flag(degrees, "degrees") else w

    def as_mrp(self) -> FloatArray:
        """Modified Rodrigues parameters ``(..., 3)``, ``|p| <= 1`` (:func:`rotations.quat_to_mrp`).

        Examples
        --------
        >>> np.round(Rotation.from_rotvec([0.0, 0.0, np.pi / 2]).as_mrp(), 12)
        array([0.        , 0.        , 0.41421356])
        """
        return cast("FloatArray", _K["mrp"].own(self._q))

    def as_euler(self, seq: str, *, degrees: bool = False) -> FloatArray:
        """Euler angles ``(..., 3)`` about the three axes of ``seq`` (see :meth:`from_euler`), straight from
        the quaternion (:func:`rotations.quat_to_euler`): the middle angle in ``[-pi/2, pi/2]`` (Tait–Bryan)
        or ``[0, pi]`` (proper Euler, ``'zxz'``, ...), the others in ``[-pi, pi]``; at gimbal lock the
        angle of the last rotation about a fixed axis is 0 (the third for lowercase ``seq``).

        Examples
        --------
        >>> np.round(Rotation.from_euler("zyx", [0.3, 0.2, 0.1]).as_euler("zyx"), 12)
        array([0.3, 0.2, 0.1])
        """
        axes, _ = conventions.parse_axes(seq)
        if len(axes) != 3:
            raise ValueError(f"seq must have three axes for as_euler, got {seq!r}")
        return quat_to_euler(self._q, seq, degrees=_api.check_flag(degrees, "degrees"))

    def as_axis_angle(self) -> tuple[FloatArray, Any]:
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

    def __mul__(self, other: object) -> Rotation:
        """``self * other``: first ``other``, then ``self`` (batch shapes broadcast)."""
        if not isinstance(other, Rotation):
            return NotImplemented
        return _new(_K["compose"].own(self._q, other._q))

    __matmul__ = __mul__

    def __pow__(self, n: float) -> Rotation:
        """The ``n``-th power (any finite ``n`` with ``n`` times the angle a finite float): the rotation
        by ``n`` times the angle about the same axis, the product reduced modulo 2 pi exactly."""
        p = _api.check_real(n, "n")
        axis, angle = self.as_axis_angle()
        return Rotation.from_rotvec(rotvecs_of(axis, angle, p))

    def inv(self) -> Rotation:
        """The inverse rotations (conjugate quaternions; ``w >= 0`` is kept).

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.1, 0.2, 0.3])
        >>> bool(np.allclose((r * r.inv()).as_quat(), [1, 0, 0, 0]))
        True
        """
        q = self._q
        if q.ndim == 1:  # the conjugate: a sign flip, exact
            w, x, y, z = q.tolist()
            return _new(np.array((w, -x, -y, -z)))
        return _new(_K["inverse"].own(q))

    def apply(self, vectors: ArrayLike, inverse: bool = False) -> FloatArray:
        """The ``vectors`` ``(..., 3)`` (finite, ``|v_i| < 1e300``) rotated, ``q (0, v) q*`` (``q* (0, v) q``
        if ``inverse``): of the broadcast batch shape of the rotations and the vectors (``(3,)`` for one of each).

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.0, 0.0, np.pi / 2])
        >>> np.round(r.apply([[1.0, 0, 0], [0, 1.0, 0]]), 12)
        array([[ 0.,  1.,  0.],
               [-1.,  0.,  0.]])
        """
        inv = inverse is True or (inverse is not False and _api.check_flag(inverse, "inverse"))
        return cast("FloatArray", _K["apply_inverse" if inv else "apply"](self._q, vectors))

    def magnitude(self) -> Any:
        """Rotation angles in ``[0, pi]``: a float for a single rotation, else an array of the batch shape.

        Examples
        --------
        >>> round(Rotation.from_rotvec([0.0, 0.3, 0.4]).magnitude(), 12)
        0.5
        """
        return _K["magnitude"].own(self._q)

    def approx_equal(self, other: Rotation, atol: float | None = None, *, degrees: bool = False) -> Any:
        """Whether ``self`` and ``other`` differ by a rotation (``other * self.inv()``, as in scipy) of
        angle below ``atol`` (default 1e-8 rad); batch shapes broadcast.

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.1, 0.2, 0.3])
        >>> r.approx_equal(Rotation.from_quat(-r.as_quat()))
        True
        """
        if not isinstance(other, Rotation):
            raise TypeError(f"other must be a Rotation, got {type(other).__name__}")
        deg = _api.check_flag(degrees, "degrees")
        tol = 1e-8 if atol is None else (math.radians if deg else float)(_api.check_atol(atol))
        angle = (other * self.inv()).magnitude()
        return bool(angle < tol) if np.ndim(angle) == 0 else angle < tol

    def mean(self, weights: ArrayLike | None = None) -> Rotation:
        """The chordal L2 mean: the rotation maximising ``sum_i w_i (q . q_i)^2``, the top eigenvector of
        ``M = sum_i w_i q_i q_i^T`` (Markley et al.), which minimises the weighted sum of squared
        chordal distances ``|R - R_i|_F^2`` whatever the signs of the ``q_i``.  ``weights`` (of the
        batch shape): non-negative, finite, not all zero.  A single rotation is its own mean.

        Examples
        --------
        >>> r = Rotation.from_rotvec([[0.0, 0, 0.1], [0.0, 0, 0.3]])
        >>> r.mean().approx_equal(Rotation.from_rotvec([0.0, 0.0, 0.2]))
        True
        """
        m = chordal_mean(self._q, weights)
        return self if m is self._q else _new(m)

    def reduce(self, left: Rotation | None = None, right: Rotation | None = None, return_indices: bool = False) -> Any:
        """``l * self * r`` of smallest angle over ``l`` in ``left`` and ``r`` in ``right`` (None: the
        identity), as scipy (:func:`rotations.groups.reduced`); with ``return_indices`` also the
        indices chosen (of the batch shape, ``(1,)`` for a single rotation; None for an absent group).

        Examples
        --------
        >>> r = Rotation.from_rotvec([0.0, 0.0, 1.7]).reduce(Rotation.create_group("C4"))
        >>> round(float(r.magnitude()), 12)
        0.129203673205
        """
        indices = _api.check_flag(return_indices, "return_indices")
        for g, name in ((left, "left"), (right, "right")):
            if g is not None and not isinstance(g, Rotation):
                raise TypeError(f"{name} must be a Rotation or None, got {type(g).__name__}")
        if left is None and right is None:
            return (self, None, None) if indices else self
        q, li, ri = groups.reduced(self._q, None if left is None else left._q, None if right is None else right._q)
        return (_new(q), None if left is None else li, None if right is None else ri) if indices else _new(q)

    # ------------------------------------------------------------------ batch behaviour

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape: ``()`` for a single rotation."""
        return cast("FloatArray", self._rv if self._qc is None else self._qc).shape[:-1]

    @property
    def single(self) -> bool:
        """Whether this is a single rotation (not a batch)."""
        return self.shape == ()

    def __len__(self) -> int:
        shape = self.shape
        if not shape:
            raise TypeError("a single rotation has no len()")
        return shape[0]

    def __getitem__(self, index: Any) -> Rotation:
        q = self._q
        if q.ndim == 1:
            raise TypeError("a single rotation is not subscriptable")
        if isinstance(index, Rotation) or isinstance(index, (str, bytes)):
            raise TypeError(f"index must be an integer, slice or array index, got {type(index).__name__}")
        rows = np.arange(math.prod(self.shape)).reshape(self.shape)[index]
        if self._rv is not None:  # the rows keep their rotation vectors (and so their matrices)
            return _from_rotvecs(self._rv.reshape(-1, 3)[rows])
        return _new(q.reshape(-1, 4)[rows])

    def __setitem__(self, index: Any, value: Rotation) -> None:
        """``self[index] = value`` (NumPy's indexing over the batch axes, ``value`` broadcast), as scipy."""
        if self.single:
            raise TypeError("Single rotation is not subscriptable: no item assignment")
        if not isinstance(value, Rotation):
            raise TypeError(f"value must be a Rotation object, got {type(value).__name__}")
        object.__setattr__(self, "_qc", groups.assigned(self._q, index, value._q))
        object.__setattr__(self, "_rv", None)

    def __iter__(self) -> Iterator[Rotation]:
        if self.single:
            raise TypeError("a single rotation is not iterable")
        for k in range(self.shape[0]):
            yield self[k]

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"Rotation.from_quat({np.array2string(self._q, separator=', ', precision=6)})"

