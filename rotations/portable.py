"""Fixed-order arithmetic for figures the book prints: the same bits on every CPU.

``np.linalg.norm``, ``@``, ``np.linalg.det`` and NumPy's transcendental ufuncs (``np.sin``,
``np.arctan2``, ``**`` on arrays, ...) run through OpenBLAS kernels and SIMD loops chosen for the
reader's CPU, and their last bits differ between machines.  A chapter that prints a figure computed
with them passes its nbval check only on the CPU its outputs were made on.  The functions here use
only IEEE-754 elementwise operations (``+ - * /`` and ``sqrt``, each correctly rounded) in a fixed
order, and Python's :mod:`math` on single floats, so their results do not depend on the CPU.

They are slower than BLAS and meant for the book's measurements and the tests, not for the
package's hot paths.

>>> import numpy as np
>>> from rotations import portable
>>> portable.norm([3.0, 4.0])
5.0
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["norm", "normalize", "matmul", "matvec", "transpose", "det", "orthogonality_error", "power10", "uniform_unit_vectors"]


def _f(x: ArrayLike) -> NDArray[np.float64]:
    return np.asarray(x, dtype=np.float64)


def norm(v: ArrayLike) -> float | NDArray[np.float64]:
    """Euclidean norm over the last axis, ``(..., k) -> (...)``, summed left to right, then ``sqrt``.

    >>> norm(np.array([[1.0, 2.0, 2.0]]))
    array([3.])
    """
    v = _f(v)
    acc = v[..., 0] * v[..., 0]
    for k in range(1, v.shape[-1]):
        acc = acc + v[..., k] * v[..., k]
    out = np.sqrt(acc)
    return float(out) if out.ndim == 0 else out


def normalize(v: ArrayLike) -> NDArray[np.float64]:
    """``v / norm(v)`` over the last axis, ``(..., k) -> (..., k)``."""
    v = _f(v)
    out: NDArray[np.float64] = v / np.asarray(norm(v))[..., None]
    return out


def transpose(A: ArrayLike) -> NDArray[np.float64]:
    """Swap the last two axes, ``(..., m, n) -> (..., n, m)`` (a view)."""
    return np.swapaxes(_f(A), -1, -2)


def matmul(A: ArrayLike, B: ArrayLike) -> NDArray[np.float64]:
    """``A @ B`` for ``(..., m, k) @ (..., k, n)`` or ``(..., m, k) @ (k,)``, each entry summed over k left to right.

    >>> matmul(np.eye(3), np.array([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """
    A, B = _f(A), _f(B)
    if B.ndim == 1:
        acc: NDArray[np.float64] = A[..., 0] * B[0]
        for k in range(1, A.shape[-1]):
            acc = acc + A[..., k] * B[k]
        return acc
    acc = A[..., :, 0, None] * B[..., 0, None, :]
    for k in range(1, A.shape[-1]):
        acc = acc + A[..., :, k, None] * B[..., k, None, :]
    return acc


def matvec(A: ArrayLike, v: ArrayLike) -> NDArray[np.float64]:
    """``A v`` for ``(..., m, k)`` matrices and ``(..., k)`` vectors, summed over k left to right, ``-> (..., m)``."""
    A, v = _f(A), _f(v)
    acc = A[..., :, 0] * v[..., 0, None]
    for k in range(1, A.shape[-1]):
        acc = acc + A[..., :, k] * v[..., k, None]
    return acc


def det(R: ArrayLike) -> NDArray[np.float64]:
    """Determinant of ``(..., 3, 3)`` matrices by cofactor expansion along the first row, ``-> (...)``."""
    R = _f(R)
    c0 = R[..., 1, 1] * R[..., 2, 2] - R[..., 1, 2] * R[..., 2, 1]
    c1 = R[..., 1, 2] * R[..., 2, 0] - R[..., 1, 0] * R[..., 2, 2]
    c2 = R[..., 1, 0] * R[..., 2, 1] - R[..., 1, 1] * R[..., 2, 0]
    return R[..., 0, 0] * c0 + R[..., 0, 1] * c1 + R[..., 0, 2] * c2


def orthogonality_error(R: ArrayLike) -> float:
    """``max |R^T R - I|`` over every entry of every matrix in ``(..., 3, 3)``."""
    R = _f(R)
    return float(np.abs(matmul(transpose(R), R) - np.eye(3)).max())


def power10(x: ArrayLike) -> NDArray[np.float64]:
    """``10 ** x`` elementwise through Python's ``math.pow`` (NumPy's array ``**`` is a SIMD loop)."""
    x = _f(x)
    return np.array([math.pow(10.0, float(v)) for v in x.ravel()]).reshape(x.shape)


def uniform_unit_vectors(rng: np.random.Generator, n: int, dim: int = 3) -> NDArray[np.float64]:
    """``n`` unit vectors uniform on the sphere in ``dim`` dimensions: normalised Gaussian samples, ``(n, dim)``."""
    return normalize(rng.normal(size=(n, dim)))
