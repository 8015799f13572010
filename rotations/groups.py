"""The finite rotation groups of ``Rotation.create_group``, ``Rotation.reduce`` and item assignment.

scipy's tables and orders (``scipy.spatial.transform._rotation_groups``), so that the elements and the
indices ``reduce`` returns are the same: the tetrahedral group ``T`` (12 elements: the identity, the
three half turns about the coordinate axes, the eight third turns ``(1, +-1, +-1, +-1) / 2``), the
octahedral ``O`` (``T`` and 12 more: quarter turns and half turns about face diagonals, ``sqrt(2)/2``
entries), the icosahedral ``I`` (``T`` and the 48 even permutations of ``(1/2, phi/2, 1/(2 phi), 0)``),
the cyclic ``Cn`` (the turns by ``2 pi k / n`` about one axis) and the dihedral ``Dn`` (``Cn`` and ``n``
half turns about axes perpendicular to it, at angles ``pi k / n``).  Quaternions are scalar first here
and normalised by the ``quat_normalize`` kernel; rotation vectors go through ``rotvec_to_quat``.

``reduce`` picks, for each rotation ``p``, the ``l`` of ``left`` and ``r`` of ``right`` that make
``l p r`` the smallest rotation (the largest ``|w|``; the first such pair in ``left``-major order, pairs
within rounding of the largest counted as ties: there scipy's pick follows its own last bits, an equally
small rotation), each product a ``quat_compose`` kernel.

>>> import numpy as np
>>> len(group_quats("O")), len(group_quats("I")), len(group_quats("D3"))
(24, 60, 6)
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from . import _api
from .spec import Arg

if TYPE_CHECKING:
    from numpy.typing import NDArray

    FloatArray = NDArray[np.float64]
    IntArray = NDArray[np.intp]

__all__ = ["assigned", "canonical", "group_quats", "reduced"]

_K = _api.Facade(
    normalize=("quat_normalize", None), to_quat=("rotvec_to_quat", None),
    compose=("quat_compose", (Arg("p", (4,), ()), Arg("q", (4,), ()))),
)
_AXES = ("x", "y", "z", "X", "Y", "Z")
_PHI = (1 + math.sqrt(5)) / 2  # scipy.constants.golden


def _scalar_last(q: FloatArray) -> FloatArray:
    """Unit scalar-first quaternions of scipy's scalar-last table rows (normalised, ``w >= 0``)."""
    return cast("FloatArray", _K["normalize"](np.ascontiguousarray(q[:, [3, 0, 1, 2]])))


def _tetrahedral() -> FloatArray:
    c = 0.5
    g2 = np.array([[c, -c, -c, +c], [c, -c, +c, +c], [c, +c, -c, +c], [c, +c, +c, +c],
                   [c, -c, -c, -c], [c, -c, +c, -c], [c, +c, -c, -c], [c, +c, +c, -c]])  # fmt: skip
    return np.concatenate((np.eye(4), g2))


def _octahedral() -> FloatArray:
    c = math.sqrt(2) / 2
    g2 = np.array([[+c, 0, 0, +c], [0, +c, 0, +c], [0, 0, +c, +c], [0, 0, -c, +c], [0, -c, 0, +c], [-c, 0, 0, +c],
                   [0, +c, +c, 0], [0, -c, +c, 0], [+c, 0, +c, 0], [-c, 0, +c, 0], [+c, +c, 0, 0], [-c, +c, 0, 0]])  # fmt: skip
    return np.concatenate((_tetrahedral(), g2))


#: scipy's 48 further rows of the icosahedral group (scalar last), entries of a = 1/2, b = 1/(2 phi), c = phi/2.
_ICOSAHEDRAL = (
    "+a +b +c 0", "+a +b -c 0", "+a +c 0 +b", "+a +c 0 -b", "+a -b +c 0", "+a -b -c 0", "+a -c 0 +b", "+a -c 0 -b",
    "+a 0 +b +c", "+a 0 +b -c", "+a 0 -b +c", "+a 0 -b -c", "+b +a 0 +c", "+b +a 0 -c", "+b +c +a 0", "+b +c -a 0",
    "+b -a 0 +c", "+b -a 0 -c", "+b -c +a 0", "+b -c -a 0", "+b 0 +c +a", "+b 0 +c -a", "+b 0 -c +a", "+b 0 -c -a",
    "+c +a +b 0", "+c +a -b 0", "+c +b 0 +a", "+c +b 0 -a", "+c -a +b 0", "+c -a -b 0", "+c -b 0 +a", "+c -b 0 -a",
    "+c 0 +a +b", "+c 0 +a -b", "+c 0 -a +b", "+c 0 -a -b", "0 +a +c +b", "0 +a +c -b", "0 +a -c +b", "0 +a -c -b",
    "0 +b +a +c", "0 +b +a -c", "0 +b -a +c", "0 +b -a -c", "0 +c +b +a", "0 +c +b -a", "0 +c -b +a", "0 +c -b -a",
)


def _icosahedral() -> FloatArray:
    val = {"+a": 0.5, "-a": -0.5, "+b": 0.5 / _PHI, "-b": -0.5 / _PHI, "+c": _PHI / 2, "-c": -_PHI / 2, "0": 0.0}
    g2 = np.array([[val[e] for e in row.split()] for row in _ICOSAHEDRAL])
    return np.concatenate((_tetrahedral(), g2))


def _cyclic_rotvecs(n: int, axis: int) -> FloatArray:
    thetas = np.linspace(0, 2 * np.pi, n, endpoint=False)
    rv = np.vstack([thetas, np.zeros(n), np.zeros(n)]).T
    return np.roll(rv, axis, axis=1)


def _dicyclic_rotvecs(n: int, axis: int) -> FloatArray:
    g1 = cast("FloatArray", _api.RUNNERS["quat_to_rotvec"](_K["to_quat"](_cyclic_rotvecs(n, axis))))
    thetas = np.linspace(0, np.pi, n, endpoint=False)
    rv = np.pi * np.vstack([np.zeros(n), np.cos(thetas), np.sin(thetas)]).T
    return np.concatenate((g1, np.roll(rv, axis, axis=1)))


def group_quats(group: object, axis: object = "Z") -> FloatArray:
    """The unit quaternions ``(n, 4)`` (scalar first, ``w >= 0``) of the rotation group ``group``
    (``'I'``, ``'O'``, ``'T'``, ``'Dn'``, ``'Cn'``, ``n >= 1``) in scipy's order; ``axis`` (``'X'``, ``'Y'``,
    ``'Z'`` or lowercase) is the main axis of ``Cn`` and ``Dn``.  Refuses anything else with a
    ``ValueError`` naming the argument, in scipy's words."""
    if not isinstance(group, str):
        raise ValueError(f"`group` argument must be a string ('I', 'O', 'T', 'Dn' or 'Cn'), got {type(group).__name__}")
    if not isinstance(axis, str) or axis not in _AXES:
        raise ValueError(f"`axis` must be one of {', '.join(_AXES)}, got {axis!r}")
    ax = "xyz".index(axis.lower())
    if group in ("I", "O", "T"):
        return _scalar_last({"I": _icosahedral, "O": _octahedral, "T": _tetrahedral}[group]())
    digits = group[1:]
    if group[:1] not in ("C", "D") or not (digits.isascii() and digits.isdigit()):
        raise ValueError(f"`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn' (n a positive integer), got {group!r}")
    n = int(digits)
    if n < 1:
        raise ValueError(f"Group order must be positive, got `group` {group!r}")
    rv = _cyclic_rotvecs(n, ax) if group[0] == "C" else _dicyclic_rotvecs(n, ax)
    return cast("FloatArray", _K["to_quat"](rv))


#: Products ``|w(l p r)|`` this close to the largest are ties (each is within a few eps of its exact value).
_TIE = 16 * np.finfo(np.float64).eps
#: Most quaternions ``l p r`` formed at once by :func:`reduced` (a block of rotations at a time).
_BLOCK = 1 << 18


def reduced(p: FloatArray, left: FloatArray | None, right: FloatArray | None) -> tuple[FloatArray, IntArray, IntArray]:
    """``l p r`` of smallest angle for each unit quaternion of ``p`` (``(..., 4)``) over ``l`` in ``left``
    and ``r`` in ``right`` (``(L, 4)``, ``(R, 4)``; None: the identity), and the indices of the chosen
    ``l`` and ``r``, of ``p``'s batch shape (``(1,)`` for a single ``p``, as in scipy).  Ties (within :data:`_TIE`) go to the first pair in
    ``left``-major order."""
    ident = np.array([[1.0, 0.0, 0.0, 0.0]])
    lq = ident if left is None else left.reshape(-1, 4)
    rq = ident if right is None else right.reshape(-1, 4)
    batch = p.shape[:-1]
    flat = p.reshape(-1, 4)
    nl, nr = lq.shape[0], rq.shape[0]
    li = np.empty(flat.shape[0], dtype=np.intp)
    ri = np.empty(flat.shape[0], dtype=np.intp)
    step = max(1, _BLOCK // (nl * nr))
    compose = _K["compose"].own
    for s in range(0, flat.shape[0], step):
        blk = flat[s : s + step]
        pr = compose(blk[:, None, :], rq[None, :, :])  # (b, R, 4): p r
        w = np.abs(compose(lq[None, :, None, :], pr[:, None, :, :])[..., 0])  # (b, L, R): |w(l p r)|
        flat_w = w.reshape(blk.shape[0], -1)
        # the first pair within rounding of the largest |w|: exact ties (C4 on both sides, say: the angle of
        # Rz(a) p Rz(b) depends on a + b only) are decided by the order, not by the last bits of the products
        best = np.argmax(flat_w >= flat_w.max(axis=1, keepdims=True) - _TIE, axis=1)
        li[s : s + step], ri[s : s + step] = np.divmod(best, nr)
    out = compose(lq[li], compose(flat, rq[ri]))
    shape = batch or (1,)  # a single rotation's indices have shape (1,), as scipy's
    return cast("FloatArray", out.reshape(batch + (4,))), li.reshape(shape), ri.reshape(shape)


def canonical(q: FloatArray) -> FloatArray:
    """scipy's canonical form of unit quaternions ``q`` with ``w >= 0`` (scalar first): where ``w = 0``,
    the sign that makes the first non-zero of ``x, y, z`` positive (a new array)."""
    lead = np.take_along_axis(q[..., 1:], np.argmax(q[..., 1:] != 0, axis=-1)[..., None], axis=-1)[..., 0]
    flip = (q[..., 0] == 0) & (lead < 0)
    return cast("FloatArray", np.where(flip[..., None], -q, q))


def assigned(q: FloatArray, index: Any, value: FloatArray) -> FloatArray:
    """A new array of the quaternions ``q`` (``batch + (4,)``) with ``q[index] = value`` (NumPy's indexing
    and broadcasting over the batch axes), read-only; ``q`` itself is not changed (other rotations
    may share it)."""
    if isinstance(index, (str, bytes)) or hasattr(index, "_qc"):
        raise TypeError(f"index must be an integer, slice or array index, got {type(index).__name__}")
    out = np.array(q)
    try:
        out[index] = value
    except ValueError as e:
        raise ValueError(f"value (batch shape {value.shape[:-1]}) does not fit the rotations at index {index!r}: {e}") from None
    out.flags.writeable = False
    return out
