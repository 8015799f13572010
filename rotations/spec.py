"""What a kernel's inputs must satisfy: argument records and their rules, each rule defined once.

A derivation declares every input of a kernel with its rules (``derivations.kernel.Input``); the
code generator prints them, as the :class:`Arg` and :class:`Signature` records of this module, into
the generated module's ``SIGNATURES``; :mod:`rotations._api` builds each public function from
them.  So the argument's name, trailing shape and rules are written once, in the derivation.

A rule is one class here, and each rule's semantics is written once in it:

* :meth:`Check.ok` — the predicate on one input's floats (the single-input path, plain Python);
* :meth:`Check.first_bad` — the same predicate over the ``(n, k)`` rows of a batch, compiled:
  ``-1`` when every row passes, else the first failing row (the batch path, which raises with it);
* :meth:`Check.message` — the one error text, built from the failing input's (or row's) floats.

:class:`Rescaled` is not a check but a transform (quaternions whose squared norm would under- or
overflow are divided by their largest component); it runs before the checks that follow it.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from types import ModuleType
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ._jit import jit

if TYPE_CHECKING:
    from numpy.typing import NDArray

    Rows = NDArray[np.float64]

__all__ = ["ATOL", "MAX_MAGNITUDE", "Arg", "Check", "Finite", "IsRotation", "NonZero", "NormBelow", "Rescaled", "Rule", "Signature"]

#: Default tolerance of the rotation check: ``|R R^T - I|_F <= atol`` and ``det R > 0``.
ATOL = 1e-6
#: Rotation vectors, angles and quaternion factors beyond this magnitude are rejected: their squares would overflow.
MAX_MAGNITUDE = 1e150
#: Quaternions whose largest component lies outside ``[Q_TINY, Q_HUGE]`` are rescaled (:class:`Rescaled`).
#: Q_TINY is 1e-100, not 1e-150: the squares of components 1e-16 times smaller than the largest must
#: stay normal (at 1e-150 they underflowed, and quat_to_euler took its gimbal-lock branch 23 eps off).
Q_TINY, Q_HUGE = 1e-100, 1e150


def index_text(i: int, batch: tuple[int, ...]) -> str:
    """`` (at index (i, j, ...))``: a flat row number as an index into the batch shape."""
    return f" (at index {tuple(int(j) for j in np.unravel_index(i, batch))})"


class Rule:
    """An input rule: :meth:`single` and :meth:`batch` return the (possibly transformed) value or raise."""

    #: Whether the rule reads the caller's ``atol`` (the public function then takes ``atol=``).
    uses_atol: ClassVar[bool] = False

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        raise NotImplementedError

    def batch(self, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
        raise NotImplementedError

    def screen(self, rows: Rows, atol: float) -> Rows | None:
        """:meth:`batch` without the error: the (possibly transformed) rows, or None if one fails
        (the caller then runs :meth:`batch` over the whole input, which raises naming the row)."""
        raise NotImplementedError


class Check(Rule):
    """A rule that accepts or refuses; subclasses define :meth:`ok`, :meth:`first_bad` and :meth:`message`."""

    def ok(self, vals: list[float], atol: float) -> bool:
        raise NotImplementedError

    def first_bad(self, rows: Rows, atol: float) -> int:
        raise NotImplementedError

    def message(self, vals: list[float], name: str, atol: float) -> str:
        raise NotImplementedError

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        if not self.ok(vals, atol):
            raise ValueError(self.message(vals, name, atol))
        return vals

    def screen(self, rows: Rows, atol: float) -> Rows | None:
        return None if self.first_bad(rows, atol) >= 0 else rows

    def batch(self, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
        i = self.first_bad(rows, atol)
        if i >= 0:
            row = rows[i].ravel().tolist()
            raise ValueError(self.message(row, name, atol) + index_text(i, batch))
        return rows


@dataclass(frozen=True, repr=False)
class Finite(Check):
    """Every entry finite with ``|x| < bound`` (every input carries one; the default bound is infinite)."""

    bound: float = math.inf

    def __repr__(self) -> str:  # printed into generated code: valid Python, no ``inf``
        return "Finite()" if self.bound == math.inf else f"Finite({self.bound!r})"

    def ok(self, vals: list[float], atol: float) -> bool:
        b = self.bound
        for v in vals:
            if not -b < v < b:  # NaN fails too; inf fails at b = inf
                return False
        return True

    def first_bad(self, rows: Rows, atol: float) -> int:
        return int(_first_outside(rows, self.bound))

    def message(self, vals: list[float], name: str, atol: float) -> str:
        if not all(math.isfinite(v) for v in vals):
            return f"{name} contains NaN or inf"
        return f"{name} has an entry of magnitude above {self.bound:g}"


@dataclass(frozen=True)
class NonZero(Check):
    """Not all zeros (a quaternion, an axis)."""

    def ok(self, vals: list[float], atol: float) -> bool:
        return any(vals)

    def first_bad(self, rows: Rows, atol: float) -> int:
        return int(_first_zero_row(rows))

    def message(self, vals: list[float], name: str, atol: float) -> str:
        return f"{name} must be non-zero, got all zeros"


@functools.cache
def _so3() -> ModuleType:  # the generated module imports this one: import it late
    from .generated import so3

    return so3


@dataclass(frozen=True)
class IsRotation(Check):
    """A rotation matrix within the caller's ``atol``: ``|R R^T - I|_F <= atol`` and ``det R > 0``."""

    uses_atol: ClassVar[bool] = True

    def ok(self, vals: list[float], atol: float) -> bool:
        (err,), (det,) = _so3().rotation_residual_scalar(*vals)
        return bool(err <= atol and det > 0)

    def first_bad(self, rows: Rows, atol: float) -> int:
        n = rows.shape[0]
        err, det = np.empty(n), np.empty(n)
        _so3().rotation_residual(rows, err, det)
        return int(_first_not_rotation(err, det, atol))

    def message(self, vals: list[float], name: str, atol: float) -> str:
        (err,), (det,) = _so3().rotation_residual_scalar(*vals)
        if not det > 0:
            return f"{name} is not a rotation: det = {det:.3g} (a reflection or singular matrix)"
        return f"{name} is not a rotation: |R R^T - I|_F = {err:.3g} exceeds atol = {atol:g}"


@dataclass(frozen=True, repr=False)
class NormBelow(Check):
    """Euclidean norm below ``bound``: ``fl(fl(x0*x0 + x1*x1) + ...) < bound*bound`` (a domain, e.g. the
    inverse Jacobians' ``|w| < 2 pi``; put after :class:`Finite`, whose bound keeps the squares finite)."""

    bound: float

    def __repr__(self) -> str:
        return f"NormBelow({self.bound!r})"

    def ok(self, vals: list[float], atol: float) -> bool:
        s = 0.0
        for v in vals:
            s += v * v
        return s < self.bound * self.bound

    def first_bad(self, rows: Rows, atol: float) -> int:
        return int(_first_norm_not_below(rows, self.bound * self.bound))

    def message(self, vals: list[float], name: str, atol: float) -> str:
        return f"{name} must have norm below {self.bound!r}, got {math.sqrt(sum(v * v for v in vals))!r}"


@dataclass(frozen=True)
class Rescaled(Rule):
    """Scale a quaternion by the power of two that brings its largest component into ``[0.5, 1)``
    when its squared norm would under- or overflow (the kernel is homogeneous in ``q``).  A power of
    two, so that the scaling is exact: dividing by the largest component itself rounds every other
    one, and the search (``python -m rotations.accuracy --search``) measured that rounding as up to
    5.6 eps in ``quat_to_euler``'s recomposition.  Zero and non-finite input passes unchanged, for
    the checks after it."""

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        m = max(abs(v) for v in vals)
        if Q_TINY <= m <= Q_HUGE or not 0 < m < math.inf:
            return vals
        e = math.frexp(m)[1]
        return [math.ldexp(v, -e) for v in vals]

    def batch(self, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
        if _quats_in_range(rows, Q_TINY, Q_HUGE) or not np.isfinite(rows).all():
            return rows
        m = np.abs(rows).max(axis=1, keepdims=True)
        e = np.frexp(m)[1]
        return np.ldexp(rows, np.where((m > Q_HUGE) | ((m < Q_TINY) & (m > 0)), -e, 0))

    def screen(self, rows: Rows, atol: float) -> Rows | None:  # row by row, so a block of rows is rescaled as the whole batch
        return self.batch(rows, "", atol, ())


@dataclass(frozen=True)
class Arg:
    """One input of a kernel: the public argument's name, its trailing shape and its rules, in order."""

    name: str
    shape: tuple[int, ...]
    rules: tuple[Rule, ...] = (Finite(),)

    @property
    def size(self) -> int:
        return math.prod(self.shape)


@dataclass(frozen=True)
class Signature:
    """A generated kernel's inputs and outputs ``(name, trailing shape)``."""

    inputs: tuple[Arg, ...]
    outputs: tuple[tuple[str, tuple[int, ...]], ...]

    @property
    def uses_atol(self) -> bool:
        return any(r.uses_atol for a in self.inputs for r in a.rules)


# --- compiled halves of the checks: one pass that vectorises (a count, no early exit: bad input is
# rare), then, only when something failed, a second pass for the first failing row.


@jit
def _first_outside(f, bound):  # type: ignore[no-untyped-def]
    flat = f.ravel()
    bad = 0
    for k in range(flat.size):
        bad += not ((-bound < flat[k]) & (flat[k] < bound))
    if bad == 0:
        return -1
    width = flat.size // f.shape[0]
    for k in range(flat.size):
        if not ((-bound < flat[k]) & (flat[k] < bound)):
            return k // width
    return -1


@jit
def _first_zero_row(f):  # type: ignore[no-untyped-def]
    for i in range(f.shape[0]):
        zero = True
        for k in range(f.shape[1]):
            if f[i, k] != 0:
                zero = False
                break
        if zero:
            return i
    return -1


@jit
def _first_norm_not_below(f, bound2):  # type: ignore[no-untyped-def]
    for i in range(f.shape[0]):
        s = 0.0
        for k in range(f.shape[1]):
            s += f[i, k] * f[i, k]
        if not s < bound2:
            return i
    return -1


@jit
def _first_not_rotation(err, det, atol):  # type: ignore[no-untyped-def]
    for i in range(err.shape[0]):
        if not (err[i] <= atol and det[i] > 0):
            return i
    return -1


@jit
def _quats_in_range(f, tiny, huge):  # type: ignore[no-untyped-def]
    """Whether every row's largest magnitude lies in ``[tiny, huge]`` (all entries finite)."""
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
