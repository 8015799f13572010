"""Validation and broadcasting around the generated kernels.

Every public function is a thin layer: check and convert the arguments (naming the bad one), pick
the single-input path (``*_scalar``: plain :mod:`math` on floats) or the batch path (compiled
loops writing into preallocated outputs), and reshape.  No numerics live here.

The batch path's checks (:func:`all_within`, :func:`rows_nonzero`, :func:`quats_in_range`,
:func:`all_rotations`) are compiled too: each is one pass without temporaries, where a NumPy
expression would make several passes and temporaries.  They only answer yes or no; the
error message comes from the NumPy checks below, run when the answer is no.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

from ._jit import jit

#: Default tolerance of the rotation check: ``|R R^T - I|_F <= atol`` and ``det R > 0``.
ATOL = 1e-6
#: Rotation vectors and angles beyond this magnitude are rejected: their squares would overflow.
MAX_MAGNITUDE = 1e150


def _shape_text(trailing) -> str:
    return "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"


def as_real(x, name: str, trailing: tuple[int, ...]) -> np.ndarray:
    """``x`` as a float64 array whose last dimensions are ``trailing`` (no finiteness check)."""
    if type(x) is np.ndarray and x.dtype == np.float64:
        arr = x
    else:
        if isinstance(x, (str, bytes)) or x is None:
            raise TypeError(f"{name} must be a real numeric array, got {type(x).__name__}")
        try:
            arr = np.asarray(x)
        except ValueError as exc:  # ragged nesting
            raise ValueError(f"{name} must be a rectangular array of shape {_shape_text(trailing)}: {exc}") from None
        if arr.dtype.kind not in "iuf":
            raise TypeError(f"{name} must hold real numbers, got dtype {arr.dtype}")
        arr = arr.astype(np.float64, copy=False)
    nt = len(trailing)
    if arr.ndim < nt or arr.shape[arr.ndim - nt :] != trailing:
        raise ValueError(f"{name} must have shape {_shape_text(trailing)}, got {arr.shape}")
    return arr


def bad_values(values, name: str, bound: float) -> ValueError:
    """The error for ``values`` (an array or a list of floats) holding a non-finite or too large entry."""
    if not np.all(np.isfinite(values)):
        return ValueError(f"{name} contains NaN or inf")
    return ValueError(f"{name} has an entry of magnitude above {bound:g}")


def check_finite(arr: np.ndarray, name: str, bound: float = math.inf) -> None:
    """Raise ``ValueError`` unless every entry is finite with ``|x| < bound``."""
    if arr.size and not (-bound < arr.min() and arr.max() < bound):  # NaN fails both, inf fails at bound=inf
        raise bad_values(arr, name, bound)


def rotation_failure(err: float, det: float, name: str, atol: float) -> ValueError:
    if det <= 0:
        return ValueError(f"{name} is not a rotation: det = {det:.3g} (a reflection or singular matrix)")
    return ValueError(f"{name} is not a rotation: |R R^T - I|_F = {err:.3g} exceeds atol = {atol:g}")


def check_atol(atol) -> float:
    if isinstance(atol, bool) or not isinstance(atol, numbers.Real) or not math.isfinite(atol) or atol < 0:
        raise ValueError(f"atol must be a finite non-negative number, got {atol!r}")
    return float(atol)


def broadcast(arrays, names, trailing):
    """Broadcast the leading (batch) dimensions of several arrays; returns arrays and batch shape."""
    batches = [a.shape[: a.ndim - len(t)] for a, t in zip(arrays, trailing)]
    if all(b == batches[0] for b in batches):  # the common case, without broadcast_shapes' cost
        return arrays, batches[0]
    try:
        batch = np.broadcast_shapes(*batches)
    except ValueError:
        raise ValueError(
            "cannot broadcast " + " with ".join(f"{n} batch shape {b}" for n, b in zip(names, batches))
        ) from None
    out = [a if a.shape[: a.ndim - len(t)] == batch else np.broadcast_to(a, batch + t) for a, t in zip(arrays, trailing)]
    return out, batch


@jit
def all_within(f, bound):
    """Whether every entry of ``f`` is finite with ``|x| < bound`` (NaN fails every comparison)."""
    flat = f.ravel()
    bad = 0
    for k in range(flat.size):  # a count, not an early exit: the loop vectorises (bad input is rare)
        bad += not ((-bound < flat[k]) & (flat[k] < bound))
    return bad == 0


@jit
def rows_nonzero(f):
    """Whether no row of the 2-d array ``f`` is all zeros."""
    for i in range(f.shape[0]):
        zero = True
        for k in range(f.shape[1]):
            if f[i, k] != 0:
                zero = False
                break
        if zero:
            return False
    return True


@jit
def quats_in_range(f, tiny, huge):
    """Whether every row's largest magnitude lies in ``[tiny, huge]`` (so ``|q|^2`` neither under-
    nor overflows) and every entry is finite."""
    for i in range(f.shape[0]):
        big = 0.0
        for k in range(f.shape[1]):
            a = abs(f[i, k])
            if not a <= huge:
                return False
            big = max(big, a)
        if big < tiny:
            return False
    return True


@jit
def all_rotations(err, det, atol):
    """Whether every ``err <= atol`` and ``det > 0`` (the outputs of the residual kernel)."""
    for i in range(err.shape[0]):
        if not (err[i] <= atol and det[i] > 0):
            return False
    return True
