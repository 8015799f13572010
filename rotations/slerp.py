"""``Slerp``: spherical linear interpolation between the key rotations of a :class:`~rotations.Rotation`.

Each interpolated rotation is the generated ``quat_slerp`` kernel (:mod:`rotations.derivations.ops`)
on the two keys around its time, reached through :mod:`rotations._api` as every operation of the
object.  A module of its own that imports ``Rotation`` (``rotation.py`` does not import it back).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import _api
from .rotation import Rotation, _new
from .spec import Arg

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["Slerp"]

#: quat_slerp on the key rotations' own unit quaternions and the fractions computed here.
_K = _api.Facade(slerp=("quat_slerp", None))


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
    times: NDArray[np.float64]
    rotations: Rotation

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
        self.rotations = rotations[:]  # its own keys: a later r[i] = ... on the caller's batch does not move them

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
