"""The input rules at run time: each rule's compiled count of failing rows, and the raising path.

:mod:`rotations.spec` declares the rules (codes, bounds, printed predicates, messages) and computes
nothing; the generated kernels screen their own inputs with the printed predicates.  This module is
what runs a rule outside a kernel:

* :func:`_count_rows` — each rule's predicate over the rows ``[lo, hi)`` of a batch, compiled and
  branch-free (bad input is rare: no early exit inside a block).  It passes exactly the rows the
  printed predicate passes (``tests/test_fused.py``, row by row);
* :func:`screen` — every rule of an argument over a block of :data:`SCREEN_ROWS` rows while it is
  in L1, for functions that are not one kernel (:func:`rotations._api.validated`);
* :func:`apply_single` and :func:`apply_batch` — the raising path: a check raises its rule's
  message naming the first failing row (:func:`first_bad`), a transform (:class:`~rotations.spec.Rescaled`)
  rewrites the rows it must.

The rotation rule reads so3's generated residual, compiled; the generated modules import only
:mod:`rotations.spec`, so that importing them here closes no cycle.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ._jit import jit
from .generated.so3 import rotation_residual_scalar_jit
from .spec import FINITE, IN_RANGE, IS_ROTATION, NON_ZERO, NORM_BELOW, Q_HUGE, Q_TINY, Arg, Check, IsRotation, Rescaled, Rule, index_text

if TYPE_CHECKING:
    from numpy.typing import NDArray

    Rows = NDArray[np.float64]

__all__ = ["SCREEN_ROWS", "apply_batch", "apply_single", "first_bad", "screen"]

#: Rows the screen checks against every rule before moving on: 256 rows of 3x3 matrices are 18 KB,
#: which stay in L1 while each rule reads them.
SCREEN_ROWS = 256


@jit
def _count(f, k, lo, hi, code, p, atol):  # type: ignore[no-untyped-def]
    """Rows in ``[lo, hi)`` of the ``(n, k)`` rows ``f`` (flattened) that fail the rule ``code`` with parameter ``p``."""
    # the row widths of the kernels' inputs as constants: the compiler unrolls the loop over a row
    # and vectorises the loop over rows (2-4x faster than with k unknown)
    if k == 3:
        return _count_rows(f, 3, lo, hi, code, p, atol)
    if k == 4:
        return _count_rows(f, 4, lo, hi, code, p, atol)
    if k == 9:
        return _count_rows(f, 9, lo, hi, code, p, atol)
    return _count_rows(f, k, lo, hi, code, p, atol)


@jit
def _count_rows(f, k, lo, hi, code, p, atol):  # type: ignore[no-untyped-def]
    # indices counted from 0 in a slice: the compiler then drops the negative-index test, which
    # would keep the loops from vectorising
    x = f[lo * k : hi * k]
    m = hi - lo
    bad = 0
    if code == FINITE:  # every entry in (-p, p): NaN fails too, inf fails at p = inf
        for t in range(x.size):
            bad += not ((-p < x[t]) & (x[t] < p))
    elif code == NON_ZERO:
        for i in range(m):
            nz = False
            for c in range(k):
                nz |= x[i * k + c] != 0
            bad += not nz
    elif code == IS_ROTATION:  # NaN or inf entries make err NaN or inf: they fail too
        for i in range(m):
            b = i * 9
            (err,), (det,) = rotation_residual_scalar_jit(x[b], x[b + 1], x[b + 2], x[b + 3], x[b + 4], x[b + 5], x[b + 6], x[b + 7], x[b + 8])
            bad += not ((err <= atol) & (det > 0))
    elif code == NORM_BELOW:  # p is the squared bound; the sum in order, as NormBelow.printed
        for i in range(m):
            s = 0.0
            for c in range(k):
                s += x[i * k + c] * x[i * k + c]
            bad += not s < p
    elif code == IN_RANGE:  # the largest magnitude in [Q_TINY, Q_HUGE] (so every entry is finite)
        for i in range(m):
            big, fin = 0.0, True
            for c in range(k):
                a = abs(x[i * k + c])
                fin &= a <= Q_HUGE  # NaN fails here
                big = max(big, a)
            bad += not (fin & (big >= Q_TINY))
    return bad


@jit
def _screen(f, k, lo, hi, codes, params, atol):  # type: ignore[no-untyped-def]
    """Whether every row in ``[lo, hi)`` passes every rule ``codes`` (in blocks of ``SCREEN_ROWS``)."""
    for b in range(lo, hi, SCREEN_ROWS):
        e = min(b + SCREEN_ROWS, hi)
        for r in range(codes.size):
            if _count(f, k, b, e, codes[r], params[r], atol):
                return False
    return True


@jit
def _first_failing(f, k, code, p, atol):  # type: ignore[no-untyped-def]
    """The first of the ``f.size // k`` rows that fails the rule ``code``, or -1."""
    n = f.size // k if k else 0
    for b in range(0, n, SCREEN_ROWS):
        e = min(b + SCREEN_ROWS, n)
        if _count(f, k, b, e, code, p, atol):
            for i in range(b, e):
                if _count(f, k, i, i + 1, code, p, atol):
                    return i
    return -1


def screen(rows: Rows, arg: Arg, atol: float, lo: int = 0, hi: int = -1) -> bool:
    """Whether rows ``[lo, hi)`` of ``rows`` (``(n, k)`` or ``(n,)``, C-contiguous) pass every rule of
    ``arg`` untransformed; False sends the caller to :func:`apply_batch`, which raises naming the row."""
    codes, params = arg.plan
    return bool(_screen(rows.reshape(-1), arg.size, lo, rows.shape[0] if hi < 0 else hi, codes, params, atol))


def first_bad(rule: Rule, rows: Rows, atol: float) -> int:
    """The first row of ``rows`` (``(n, k)`` or ``(n,)``) that fails ``rule``'s predicate, or -1."""
    k = rows.size // max(rows.shape[0], 1)
    return int(_first_failing(rows.reshape(-1), k, rule.code, rule.param, atol))


def _message(rule: Check, vals: list[float], name: str, atol: float) -> str:
    if isinstance(rule, IsRotation):  # its message reads the residual and determinant
        (err,), (det,) = rotation_residual_scalar_jit(*vals)
        vals = [err, det]
    return rule.message(vals, name, atol)


def apply_batch(rule: Rule, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
    """``rule`` applied to the ``(n, k)`` (or ``(n,)``) ``rows`` of an input of batch shape ``batch``:
    the rows (a transform's rewritten copy) or ``ValueError`` naming the first failing row."""
    if isinstance(rule, Rescaled):
        if first_bad(rule, rows, atol) < 0 or not np.isfinite(rows).all():  # zero, NaN, inf: for the checks after it
            return rows
        return rule.rescale_rows(rows)
    assert isinstance(rule, Check)
    i = first_bad(rule, rows, atol)
    if i >= 0:
        raise ValueError(_message(rule, rows[i].ravel().tolist(), name, atol) + index_text(i, batch))
    return rows


def apply_single(rule: Rule, vals: list[float], name: str, atol: float) -> list[float]:
    """``rule`` applied to one input's floats: the floats (a transform's rewritten ones) or ``ValueError``."""
    if isinstance(rule, Rescaled):
        return rule.rescale(vals)
    assert isinstance(rule, Check)
    if first_bad(rule, np.array([vals]), atol) >= 0:
        raise ValueError(_message(rule, vals, name, atol))
    return vals
