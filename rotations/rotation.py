"""``Rotation``: an immutable, batch-shaped rotation object over the generated kernels.

Method names and semantics follow :class:`scipy.spatial.transform.Rotation` where the two overlap,
with one deliberate difference: **quaternions are scalar first** ``(w, x, y, z)`` everywhere, as in
the rest of this book.  ``from_quat`` / ``as_quat`` take ``scalar_first=True`` by default, where
scipy's default is ``scalar_first=False`` (``(x, y, z, w)``): pass ``scalar_first=False`` to read or
write scipy's default order.

A ``Rotation`` holds unit quaternions of shape ``batch + (4,)`` with ``w >= 0``; a single rotation
has ``batch == ()``.  Every formula applied to them (composition, action on vectors, slerp, the
averaging and Davenport matrices, the polar factor) is printed from
:mod:`rotations.derivations.ops`; only the eigen-solver and the SVD are NumPy's
(:mod:`rotations.rotation_math`).  The object is a façade: each operation is a runner of
:mod:`rotations._api`, whose rules (:mod:`rotations.spec`) check and name its arguments.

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

from . import _api, conventions
from .functions import euler_to_quat, matrix_to_quat, quat_to_euler
from .rotation_math import elementary_composed, nearest_rotation, pow2_scaled, rotvecs_of, symmetric4, top_eigenvector, unit_axes, wahba
from .spec import ATOL, VECTOR_MAGNITUDE, Arg, Finite, NonZero, Rescaled

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    FloatArray = NDArray[np.float64]

__all__ = ["Rotation", "Slerp", "nearest_rotation"]

# The object's operations: each a generated kernel with its inputs as the object declares them (None:
# the kernel's own; rotations._api.Declared).  Rules the kernels do not declare yet, to move into
# rotations/derivations/ops.py: from_quat's q (quat_normalize declares Finite only) and the vectors'
# bound VECTOR_MAGNITUDE (quat_apply's and quat_apply_inverse's v, attitude_profile's a and b).
_Q = Arg("q", (4,), (Rescaled(), Finite(), NonZero()))  # as every other quaternion input (quat_to_matrix)
# An input declared without rules is the object's own (unit quaternions): nothing to check but the
# kernel's own screen on a batch.
_VECTORS = (Arg("rotations", (4,), ()), Arg("vectors", (3,), (Finite(VECTOR_MAGNITUDE),)))
_K = _api.Facade(
    normalize=("quat_normalize", (_Q,)), to_quat=("rotvec_to_quat", None), matrix=("quat_to_matrix", None),
    exp=("exp_map", None), rotvec=("quat_to_rotvec", None), magnitude=("quat_magnitude", None),
    compose=("quat_compose", (Arg("self", (4,), ()), Arg("other", (4,), ()))), inverse=("quat_inverse", None),
    apply=("quat_apply", _VECTORS), apply_inverse=("quat_apply_inverse", _VECTORS), uniform=("uniform_quat", None),
    slerp=("quat_slerp", None), axis_angle=("axis_angle_to_matrix", None),
)
#: The inputs of align_vectors (as the vectors of apply).
_A, _B = (Arg(name, (3,), (Finite(VECTOR_MAGNITUDE),)) for name in "ab")


def _new(q: FloatArray) -> Rotation:
    """A Rotation around unit canonical quaternions ``q`` (trusted; made read-only, not copied)."""
    r = object.__new__(Rotation)
    q.flags.writeable = False
    object.__setattr__(r, "_qc", q)
    object.__setattr__(r, "_rv", None)
    return r


def _from_rotvecs(w: FloatArray) -> Rotation:
    """Rotations (single or a batch) of validated rotation vectors ``w`` (owned, not shared with the
    caller) whose quaternions are computed on first use: ``as_matrix`` of it is then one kernel
    (``exp_map``), on one rotation as on a batch."""
    r = object.__new__(Rotation)
    w.flags.writeable = False
    object.__setattr__(r, "_qc", None)
    object.__setattr__(r, "_rv", w)
    return r


def _run(op: str, *ins: object) -> FloatArray:
    """The object's operation ``op`` (:data:`_K`) on ``ins``: a new array of the broadcast batch shape."""
    return cast("FloatArray", _K[op](*ins))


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
        if not _api.check_flag(scalar_first, "scalar_first"):
            q = _api.as_real(q, "q", (4,))[..., [3, 0, 1, 2]]
        return _new(_run("normalize", q))

    @classmethod
    def from_rotvec(cls, w: ArrayLike, *, degrees: bool = False) -> Rotation:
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
        arg = _K["to_quat"].args[0]  # the rotation vectors' rules, as rotvec_to_quat declares them
        if degrees is False or not _api.check_flag(degrees, "degrees"):
            return _from_rotvecs(_api.validated(w, arg, copy=True))
        with np.errstate(all="ignore"):  # a tiny angle in radians may underflow
            rad = np.deg2rad(_api.validated(w, Arg(arg.name, arg.shape)))
        return _from_rotvecs(_api.validated(rad, dataclasses.replace(arg, name="w (in radians)"), copy=True))

    @classmethod
    def from_matrix(cls, R: ArrayLike, *, orthonormalize: bool = False, atol: float = ATOL) -> Rotation:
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
        if _api.check_flag(orthonormalize, "orthonormalize"):
            return _new(matrix_to_quat(nearest_rotation(R)))
        return _new(matrix_to_quat(R, atol=atol))

    @classmethod
    def from_euler(cls, seq: str, angles: ArrayLike, *, degrees: bool = False) -> Rotation:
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
        deg = _api.check_flag(degrees, "degrees")
        # the angles' rules as the Euler kernels declare them (|angle| < 1e150), checked as given
        arg = _api.RUNNERS["euler_to_quat_xyz"].args[0]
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
    def align_vectors(cls, a: ArrayLike, b: ArrayLike, weights: ArrayLike | None = None) -> tuple[Rotation, float]:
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
        A, B = _api.validated(a, _A), _api.validated(b, _B)
        for arr, name in ((A, "a"), (B, "b")):
            if arr.ndim > 2:
                raise ValueError(f"{name} must have shape (N, 3) or (3,), got {arr.shape}")
        if A.shape != B.shape:
            raise ValueError(f"a and b must have the same shape, got {A.shape} and {B.shape}")
        A2, B2 = np.ascontiguousarray(A).reshape(-1, 3), np.ascontiguousarray(B).reshape(-1, 3)
        n = A2.shape[0]
        if n == 0:
            raise ValueError("a and b must hold at least one vector")
        w = None if weights is None else _api.check_weights(weights, "weights", (n,))
        q, rssd, unique = wahba(A2, B2, w)
        if not unique:
            warnings.warn("align_vectors: the optimal rotation is not unique (e.g. all vectors parallel)", UserWarning, stacklevel=2)
        return _new(q), rssd

    # ------------------------------------------------------------------ conversions

    def as_quat(self, *, scalar_first: bool = True) -> FloatArray:
        """Unit quaternions ``(..., 4)`` with ``w >= 0``, **scalar first** unless ``scalar_first=False``
        (scipy's default order ``(x, y, z, w)``; note scipy's default is ``False``, ours ``True``).

        Examples
        --------
        >>> Rotation.identity().as_quat(scalar_first=False)
        array([0., 0., 0., 1.])
        """
        if _api.check_flag(scalar_first, "scalar_first"):
            return np.array(self._q)
        return self._q[..., [1, 2, 3, 0]]

    def as_matrix(self) -> FloatArray:
        """Rotation matrices ``(..., 3, 3)``.

        Examples
        --------
        >>> Rotation.identity().as_matrix()
        array([[1., 0., 0.],
               [0., 1., 0.],
               [0., 0., 1.]])
        """
        w = self._rv
        # built from rotation vectors: Rodrigues' formula on them directly, always
        R: FloatArray = _K["matrix"].own(self._q) if w is None else _K["exp"].own(w)
        return R

    def as_rotvec(self, *, degrees: bool = False) -> FloatArray:
        """Rotation vectors ``(..., 3)`` with ``|w|`` in ``[0, pi]`` (degrees if ``degrees``).

        Examples
        --------
        >>> Rotation.from_rotvec([0.0, 0.0, 0.5]).as_rotvec()
        array([0. , 0. , 0.5])
        """
        w: FloatArray = _K["rotvec"].own(self._q)
        return np.rad2deg(w) if _api.check_flag(degrees, "degrees") else w

    def as_euler(self, seq: str, *, degrees: bool = False) -> FloatArray:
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
        inv = inverse is True or (inverse is not False and _api.check_flag(inverse, "inverse"))
        return _run("apply_inverse" if inv else "apply", self._q, vectors)

    def magnitude(self) -> Any:
        """Rotation angles in ``[0, pi]``: a float for a single rotation, else an array of the batch shape.

        Examples
        --------
        >>> round(Rotation.from_rotvec([0.0, 0.3, 0.4]).magnitude(), 12)
        0.5
        """
        return _K["magnitude"].own(self._q)

    def approx_equal(self, other: Rotation, atol: float | None = None, *, degrees: bool = False) -> Any:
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
        deg = _api.check_flag(degrees, "degrees")
        tol = 1e-8 if atol is None else _api.check_atol(atol)
        if deg and atol is not None:
            tol = math.radians(tol)
        angle = (other * self.inv()).magnitude()
        return bool(angle < tol) if np.ndim(angle) == 0 else angle < tol

    def mean(self, weights: ArrayLike | None = None) -> Rotation:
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
        w = None if weights is None else pow2_scaled(_api.check_weights(weights, "weights", q.shape[:-1]))[0]
        if q.ndim == 1:  # given weights were checked all the same
            return self
        if not q.shape[0]:
            raise ValueError("mean of an empty Rotation")
        if w is None:  # the terms at w = 1, bit for bit, without an array of ones to read
            return _new(top_eigenvector(symmetric4(_api.summed("quat_mean_matrix_unweighted", q))))
        return _new(top_eigenvector(symmetric4(_api.summed("quat_mean_matrix", q, w))))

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

    def __iter__(self) -> Iterator[Rotation]:
        if self.single:
            raise TypeError("a single rotation is not iterable")
        for k in range(self.shape[0]):
            yield self[k]

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"Rotation.from_quat({np.array2string(self._q, separator=', ', precision=6)})"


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
    _TIMES = Arg("times", ())

    def __init__(self, times: ArrayLike, rotations: Rotation) -> None:
        if not isinstance(rotations, Rotation):
            raise TypeError(f"rotations must be a Rotation, got {type(rotations).__name__}")
        if rotations.single or rotations._q.ndim != 2:
            raise ValueError(f"rotations must be a 1-d batch of key rotations, got shape {rotations.shape}")
        t = _api.validated(times, Slerp._TIMES)
        if t.ndim != 1 or t.shape[0] != rotations.shape[0]:
            raise ValueError(f"times must have shape ({rotations.shape[0]},), one per key rotation, got {t.shape}")
        if t.shape[0] < 2:
            raise ValueError("times must hold at least 2 key times")
        if not np.all(t[1:] > t[:-1]):  # not np.diff: the difference of keys +-1e308 overflows
            raise ValueError("times must be strictly increasing")
        self.times = np.array(t)
        self.times.flags.writeable = False
        self.rotations = rotations

    def __call__(self, times: ArrayLike) -> Rotation:
        """The interpolated rotations at ``times`` (within ``[times[0], times[-1]]``); single for a scalar."""
        t = _api.validated(times, Slerp._TIMES)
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
        if not t.shape:
            i = int(idx)
            return _new(_K["slerp"].trusted(q[i], q[i + 1], float(frac)))
        return _new(_K["slerp"].own(q[idx], q[idx + 1], frac))
