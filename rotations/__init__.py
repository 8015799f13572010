"""Rotations for computer vision and robotics: NumPy kernels generated from SymPy derivations.

Conventions (see ``DESIGN.md``):

* vectors are the last axis — rotation vector ``(..., 3)``, matrix ``(..., 3, 3)``, quaternion
  ``(..., 4)`` scalar-first ``(w, x, y, z)`` with ``w >= 0`` on output of conversions;
* leading dimensions broadcast; a single input gives a single output;
* Euler angles ``(alpha, beta, gamma)`` about X, Y, Z with ``R = Rz(gamma) @ Ry(beta) @ Rx(alpha)``;
* radians; :func:`log_map` returns ``|w|`` in ``[0, pi]``;
* bad input raises ``ValueError`` (``TypeError`` for non-numeric input) naming the argument.

>>> import numpy as np, rotations as rot
>>> R = rot.exp_map([0.0, 0.0, np.pi / 2])
>>> np.round(R @ [1.0, 0.0, 0.0], 12)
array([0., 1., 0.])
"""
from __future__ import annotations

import math
import sys

import numpy as np

from . import _api
from ._api import ATOL, MAX_MAGNITUDE
from .generated import axis_angle as _axis_angle
from .generated import euler as _euler
from .generated import quaternion as _quat
from .generated import so3 as _so3

__all__ = [
    "ATOL",
    "hat",
    "vee",
    "exp_map",
    "log_map",
    "rot_x",
    "rot_y",
    "rot_z",
    "euler_to_matrix",
    "matrix_to_euler",
    "axis_angle_to_matrix",
    "matrix_to_axis_angle",
    "quat_to_matrix",
    "matrix_to_quat",
    "quat_multiply",
    "rotvec_to_quat",
    "quat_to_rotvec",
    "is_rotation",
]

_VEC, _MAT, _QUAT, _SCALAR = (3,), (3, 3), (4,), ()
_BIG = MAX_MAGNITUDE
_ANY = math.inf


_SCALARS: dict = {}
_F64 = np.float64
#: Quaternions whose largest component lies outside this range are rescaled (see _quat_arg).
_Q_HUGE, _Q_TINY = 1e150, 1e-150


def _scalar_kernel(kernel):
    fn = _SCALARS.get(kernel)
    if fn is None:
        fn = _SCALARS[kernel] = getattr(sys.modules[kernel.__module__], kernel.__name__ + "_scalar")
    return fn


def _apply(kernel, args, out_shapes, *, rotation=None, atol=ATOL, nonzero=(), rescale=()):
    """Validate ``args`` — ``(value, name, trailing shape, magnitude bound)`` — and run ``kernel``.

    ``rotation`` names the argument that must be a rotation matrix within ``atol``; ``nonzero``
    names arguments whose last axis must not be all zeros (quaternions, axes); ``rescale`` names
    quaternion arguments first passed through :func:`_quat_arg`.

    Two fast paths handle valid input: one plain-float single input, and a batch screened by
    compiled yes/no checks before the compiled kernel runs.  Whenever either meets anything unusual (another input type, a bad
    or extreme value), the call is redone by :func:`_apply_checked`, which raises the error.
    """
    values = _single_values(args)
    if values is not None:
        out = _apply_single(kernel, values, args, out_shapes, rotation, atol, nonzero, rescale)
    else:
        out = _apply_batch(kernel, args, out_shapes, rotation, atol, nonzero, rescale)
    if out is None:
        return _apply_checked(kernel, args, out_shapes, rotation=rotation, atol=atol, nonzero=nonzero, rescale=rescale)
    return out


def _floats(x, size):
    """``x`` as a list of ``size`` Python floats if it is one plain single input, else None."""
    if type(x) is np.ndarray:
        if x.dtype == _F64 and x.size == size and x.ndim <= 2:
            return x.ravel().tolist()
        return None
    if type(x) is list or type(x) is tuple:
        if len(x) == 3 and size == 9:
            rows = [_floats(r, 3) for r in x]
            return None if None in rows else rows[0] + rows[1] + rows[2]
        if len(x) != size:
            return None
        vals = []
        for v in x:
            if type(v) is float or type(v) is _F64:
                vals.append(float(v))
            elif type(v) is int and -(2**62) < v < 2**62:
                vals.append(float(v))
            else:
                return None
        return vals
    if size == 1 and (type(x) is float or type(x) is _F64 or (type(x) is int and -(2**62) < x < 2**62)):
        return [float(x)]
    return None


_SIZES = {_VEC: 3, _MAT: 9, _QUAT: 4, _SCALAR: 1}


def _single_values(args):
    """Per argument, its list of floats when every argument is one plain single input."""
    out = []
    for x, _name, t, _bound in args:
        vals = _floats(x, _SIZES[t])
        if vals is None or (type(x) is np.ndarray and x.shape != t):
            return None
        out.append(vals)
    return out


def _single_error(vals, name, bound, rotation, atol, nonzero):
    """What is wrong with one argument's list of floats, as the ``ValueError`` to raise, or None."""
    for v in vals:
        if not -bound < v < bound:  # NaN fails too, inf fails at bound = inf
            return _api.bad_values(vals, name, bound)
    if name in nonzero and not any(vals):
        return ValueError(f"{name} must be non-zero, got all zeros")
    if name == rotation:
        (err,), (det,) = _so3.rotation_residual_scalar(*vals)
        if not (err <= atol and det > 0):
            return _api.rotation_failure(err, det, name, atol)
    return None


def _apply_single(kernel, values, args, out_shapes, rotation, atol, nonzero, rescale):
    """Happy path of a single input given as floats; None when anything needs the checked path."""
    flat = []
    for vals, (_, name, _, bound) in zip(values, args):
        if name in rescale and not _Q_TINY <= max(abs(v) for v in vals) <= _Q_HUGE:
            return None  # zero, extreme or non-finite: the checked path rescales or raises
        if _single_error(vals, name, bound, rotation, atol, nonzero) is not None:
            return None
        flat += vals
    return _pack(_scalar_kernel(kernel)(*flat), out_shapes)


def _arrays(args):
    """Validated float arrays of ``args``, their trailing shapes and the broadcast batch shape."""
    arrays = [_api.as_real(x, name, t) for x, name, t, _ in args]
    trailing = [t for _, _, t, _ in args]
    if len(arrays) == 1:
        batch = arrays[0].shape[: arrays[0].ndim - len(trailing[0])]
    else:
        arrays, batch = _api.broadcast(arrays, [a[1] for a in args], trailing)
    return arrays, trailing, batch


def _pack(results, out_shapes):
    """Single-path results (one tuple of floats per output) as arrays / scalars, unwrapped if one."""
    outs = [np.array(r, dtype=_F64).reshape(s) if s else _F64(r[0]) for r, s in zip(results, out_shapes)]
    return outs[0] if len(outs) == 1 else tuple(outs)


def _rows(a, n, t):
    """``a`` as the C-contiguous ``(n, k)`` (or ``(n,)``) array a kernel takes; a view when possible."""
    shape = (n, _SIZES[t]) if t else (n,)
    if a.shape == shape and a.flags.c_contiguous:
        return a
    return np.ascontiguousarray(a).reshape(shape)


def _run(kernel, flat, batch, out_shapes):
    """Run the batch kernel on the ``(n, k)`` rows ``flat`` into new outputs of shape ``batch + s``."""
    n = math.prod(batch)
    outs = [np.empty(batch + s) for s in out_shapes]
    kernel(*flat, *[o.reshape((n, _SIZES[s]) if s else (n,)) for o, s in zip(outs, out_shapes)])
    return outs[0] if len(outs) == 1 else tuple(outs)


def _apply_batch(kernel, args, out_shapes, rotation, atol, nonzero, rescale):
    """Batch happy path: compiled yes/no checks, then the kernel; None when anything is unusual."""
    arrays, trailing, batch = _arrays(args)
    if batch == ():
        return None
    n = math.prod(batch)
    flat = []
    for a, t, (_, name, _, bound) in zip(arrays, trailing, args):
        f = _rows(a, n, t)
        if name in rescale:
            if not _api.quats_in_range(f, _Q_TINY, _Q_HUGE):
                return None
        elif not _api.all_within(f, bound) or (name in nonzero and not _api.rows_nonzero(f)):
            return None
        if name == rotation and not _api.all_rotations(*_residual(f), atol):
            return None
        flat.append(f)
    return _run(kernel, flat, batch, out_shapes)


def _apply_checked(kernel, args, out_shapes, *, rotation=None, atol=ATOL, nonzero=(), rescale=()):
    """The reference path: every check over the whole input, raising the error that names it."""
    args = [(_quat_arg(x, name) if name in rescale else x, name, t, b) for x, name, t, b in args]
    arrays, trailing, batch = _arrays(args)
    if batch == ():
        values = []
        for a, (_, name, _, bound) in zip(arrays, args):
            vals = a.tolist() if a.ndim == 1 else a.ravel().tolist() if a.ndim else [float(a)]
            exc = _single_error(vals, name, bound, rotation, atol, nonzero)
            if exc is not None:
                raise exc
            values += vals
        return _pack(_scalar_kernel(kernel)(*values), out_shapes)
    n = math.prod(batch)
    flat = []
    for a, t, (_, name, _, bound) in zip(arrays, trailing, args):
        f = _rows(a, n, t)
        _api.check_finite(f, name, bound)
        if name in nonzero and not np.all(np.any(f != 0, axis=1)):
            raise ValueError(f"{name} must be non-zero, got an all-zero entry at index {_first_zero(f, batch)}")
        if name == rotation:
            _check_rotations(f, name, atol, batch)
        flat.append(f)
    return _run(kernel, flat, batch, out_shapes)


def _index(i, batch):
    return tuple(int(j) for j in np.unravel_index(i, batch))


def _first_zero(f, batch):
    return _index(int(np.argmin(np.any(f != 0, axis=1))), batch)


def _residual(f):
    n = f.shape[0]
    err, det = np.empty(n), np.empty(n)
    _so3.rotation_residual(f, err, det)
    return err, det


def _check_rotations(f, name, atol, batch):
    err, det = _residual(f)
    ok = (err <= atol) & (det > 0)
    if not ok.all():
        i = int(np.argmin(ok))
        exc = _api.rotation_failure(float(err[i]), float(det[i]), name, atol)
        raise ValueError(f"{exc} (at index {_index(i, batch)})")


def hat(w):
    """Skew-symmetric matrix ``[w]x`` with ``hat(w) @ v == cross(w, v)``.

    ``w``: ``(..., 3)`` -> ``(..., 3, 3)``.

    >>> hat([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    return _apply(_so3.hat, [(w, "w", _VEC, _ANY)], [_MAT])


def vee(S, *, atol=ATOL):
    """Inverse of :func:`hat`: ``(S[2,1], S[0,2], S[1,0])``.

    ``S``: ``(..., 3, 3)`` skew-symmetric within ``atol`` (``max |S + S^T| <= atol``) -> ``(..., 3)``.

    >>> vee(hat([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """
    atol = _api.check_atol(atol)
    S = _api.as_real(S, "S", _MAT)
    _api.check_finite(S, "S")
    asym = np.abs(S + np.swapaxes(S, -1, -2)).max(axis=(-1, -2))
    if np.any(asym > atol):
        raise ValueError(f"S is not skew-symmetric: max |S + S^T| = {float(np.max(asym)):.3g} exceeds atol = {atol:g}")
    return np.stack([S[..., 2, 1], S[..., 0, 2], S[..., 1, 0]], axis=-1)


def exp_map(w):
    """Rotation matrix ``exp(hat(w))`` by Rodrigues' formula (Taylor branch for ``|w| < 1e-4``).

    ``w``: rotation vector ``(..., 3)`` (axis times angle, radians, ``|w_i| <= 1e150``) -> ``(..., 3, 3)``.

    >>> exp_map([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    return _apply(_so3.exp_map, [(w, "w", _VEC, _BIG)], [_MAT])


def log_map(R, *, atol=ATOL):
    """Rotation vector ``w`` with ``exp_map(w) == R`` and ``|w|`` in ``[0, pi]``.

    ``R``: ``(..., 3, 3)`` rotation (``|R R^T - I|_F <= atol``, ``det R > 0``) -> ``(..., 3)``.
    At ``|w| = pi`` both ``w`` and ``-w`` are logarithms; either may be returned.

    >>> log_map(rot_z(0.5))
    array([0. , 0. , 0.5])
    """
    return _apply(_so3.log_map, [(R, "R", _MAT, _ANY)], [_VEC], rotation="R", atol=_api.check_atol(atol))


def rot_x(a):
    """Elementary rotation about X. ``a``: angle(s) ``(...)`` in radians -> ``(..., 3, 3)``.

    >>> rot_x(0.0).shape
    (3, 3)
    """
    return _apply(_euler.rot_x, [(a, "a", _SCALAR, _BIG)], [_MAT])


def rot_y(b):
    """Elementary rotation about Y. ``b``: angle(s) ``(...)`` in radians -> ``(..., 3, 3)``.

    >>> rot_y([0.0, 1.0]).shape
    (2, 3, 3)
    """
    return _apply(_euler.rot_y, [(b, "b", _SCALAR, _BIG)], [_MAT])


def rot_z(g):
    """Elementary rotation about Z. ``g``: angle(s) ``(...)`` in radians -> ``(..., 3, 3)``.

    >>> np.round(rot_z(np.pi / 2) @ [1.0, 0.0, 0.0], 12)
    array([0., 1., 0.])
    """
    return _apply(_euler.rot_z, [(g, "g", _SCALAR, _BIG)], [_MAT])


def euler_to_matrix(angles):
    """``R = Rz(gamma) @ Ry(beta) @ Rx(alpha)``.

    ``angles``: ``(..., 3)`` holding ``(alpha, beta, gamma)`` in radians -> ``(..., 3, 3)``.

    >>> np.allclose(euler_to_matrix([0.1, 0.2, 0.3]), rot_z(0.3) @ rot_y(0.2) @ rot_x(0.1))
    True
    """
    return _apply(_euler.euler_to_matrix, [(angles, "angles", _VEC, _BIG)], [_MAT])


def matrix_to_euler(R, *, atol=ATOL):
    """Angles ``(alpha, beta, gamma)`` with ``euler_to_matrix(angles) == R``.

    ``R``: ``(..., 3, 3)`` rotation -> ``(..., 3)``; ``beta`` in ``[-pi/2, pi/2]``, ``alpha``,
    ``gamma`` in ``[-pi, pi]``.  At gimbal lock (``|beta| = pi/2``) only ``alpha -+ gamma`` is
    determined; the angles returned recompose ``R`` to rounding there and nearby.

    >>> np.round(matrix_to_euler(euler_to_matrix([0.1, 0.2, 0.3])), 12)
    array([0.1, 0.2, 0.3])
    """
    return _apply(_euler.matrix_to_euler, [(R, "R", _MAT, _ANY)], [_VEC], rotation="R", atol=_api.check_atol(atol))


def axis_angle_to_matrix(axis, angle):
    """``R = cos(t) I + sin(t) [v]x + (1 - cos t) v v^T`` with ``v = axis / |axis|``.

    ``axis``: ``(..., 3)``, non-zero, need not be unit; ``angle``: ``(...)`` radians; batch shapes
    broadcast -> ``(..., 3, 3)``.

    >>> np.allclose(axis_angle_to_matrix([0, 0, 2.0], 0.5), rot_z(0.5))
    True
    """
    return _apply(
        _axis_angle.axis_angle_to_matrix,
        [(axis, "axis", _VEC, _ANY), (angle, "angle", _SCALAR, _BIG)],
        [_MAT],
        nonzero=("axis",),
    )


def matrix_to_axis_angle(R, *, atol=ATOL):
    """Unit axis and angle in ``[0, pi]`` of a rotation matrix.

    ``R``: ``(..., 3, 3)`` -> ``(axis (..., 3), angle (...))``.  At the identity the axis is
    undefined and ``(1, 0, 0)`` is returned; at ``angle = pi`` either sign of the axis is right.

    >>> axis, angle = matrix_to_axis_angle(rot_y(0.25))
    >>> axis, round(float(angle), 12)
    (array([0., 1., 0.]), 0.25)
    """
    return _apply(_axis_angle.matrix_to_axis_angle, [(R, "R", _MAT, _ANY)], [_VEC, _SCALAR], rotation="R", atol=_api.check_atol(atol))


def _quat_arg(q, name):
    """Rescale quaternions whose squared norm would under- or overflow (rare; homogeneous use only)."""
    q = _api.as_real(q, name, _QUAT)
    if q.size and q.ndim and np.isfinite(q).all():
        m = np.abs(q).max(axis=-1, keepdims=True)
        if np.any((m > _Q_HUGE) | ((m < _Q_TINY) & (m > 0))):
            q = q / np.where(m > 0, m, 1.0)
    return q


def quat_to_matrix(q):
    """Rotation matrix of a quaternion ``(w, x, y, z)``; ``q`` need not be unit (``R x = q x q* / |q|^2``).

    ``q``: ``(..., 4)``, non-zero -> ``(..., 3, 3)``.

    >>> np.allclose(quat_to_matrix([np.cos(0.25), 0, 0, np.sin(0.25)]), rot_z(0.5))
    True
    """
    return _apply(_quat.quat_to_matrix, [(q, "q", _QUAT, _ANY)], [_MAT], nonzero=("q",), rescale=("q",))


def matrix_to_quat(R, *, atol=ATOL):
    """Unit quaternion ``(w, x, y, z)`` with ``w >= 0`` by largest-pivot extraction.

    ``R``: ``(..., 3, 3)`` rotation -> ``(..., 4)``.

    >>> np.round(matrix_to_quat(rot_x(np.pi)), 12)
    array([0., 1., 0., 0.])
    """
    return _apply(_quat.matrix_to_quat, [(R, "R", _MAT, _ANY)], [_QUAT], rotation="R", atol=_api.check_atol(atol))


def quat_multiply(p, q):
    """Hamilton product ``p q`` (scalar first); ``quat_to_matrix(p q) == quat_to_matrix(p) @ quat_to_matrix(q)``.

    ``p``, ``q``: ``(..., 4)``, non-zero, batch shapes broadcast -> ``(..., 4)``.  The product is
    returned as computed (not renormalised, sign not flipped): it is an algebraic operation.

    >>> quat_multiply([0, 1.0, 0, 0], [0, 0, 1.0, 0])
    array([0., 0., 0., 1.])
    """
    return _apply(_quat.quat_multiply, [(p, "p", _QUAT, _BIG), (q, "q", _QUAT, _BIG)], [_QUAT], nonzero=("p", "q"))


def rotvec_to_quat(w):
    """Unit quaternion ``(cos(t/2), sin(t/2) w/t)``, ``t = |w|``, sign chosen so that ``w >= 0``.

    ``w``: ``(..., 3)`` -> ``(..., 4)``.

    >>> rotvec_to_quat([0.0, 0.0, 0.0])
    array([1., 0., 0., 0.])
    """
    return _apply(_quat.rotvec_to_quat, [(w, "w", _VEC, _BIG)], [_QUAT])


def quat_to_rotvec(q):
    """Rotation vector (``|w| <= pi``) of a quaternion ``(w, x, y, z)``; ``q`` need not be unit.

    ``q``: ``(..., 4)``, non-zero -> ``(..., 3)``.

    >>> np.round(quat_to_rotvec([np.cos(0.25), 0, 0, np.sin(0.25)]), 12)
    array([0. , 0. , 0.5])
    """
    return _apply(_quat.quat_to_rotvec, [(q, "q", _QUAT, _ANY)], [_VEC], nonzero=("q",), rescale=("q",))


def is_rotation(R, atol=ATOL):
    """Whether ``R`` is a rotation: ``|R R^T - I|_F <= atol`` and ``det R > 0``.

    ``R``: ``(..., 3, 3)`` -> ``bool`` for a single matrix, a bool array for a batch.  NaN or inf
    entries give ``False``.

    >>> is_rotation(np.eye(3)), is_rotation(np.diag([1.0, 1.0, -1.0]))
    (True, False)
    """
    atol = _api.check_atol(atol)
    R = _api.as_real(R, "R", _MAT)
    batch = R.shape[:-2]
    f = np.ascontiguousarray(R).reshape(-1, 9)
    finite = np.isfinite(f).all(axis=1)
    with np.errstate(all="ignore"):  # non-finite rows are reported False below, not as warnings
        err, det = _residual(np.where(finite[:, None], f, 0.0))
    ok = finite & (err <= atol) & (det > 0)
    return bool(ok[0]) if batch == () else ok.reshape(batch)
