"""What a kernel's inputs must satisfy: argument records and their rules, each rule defined once.

A derivation declares every input of a kernel with its rules (``derivations.kernel.Input``); the
code generator prints them, as the :class:`Arg` and :class:`Signature` records of this module, into
the generated module's ``SIGNATURES``; :mod:`rotations._api` builds each public function from
them.  So the argument's name, trailing shape and rules are written once, in the derivation.

A rule is one class here, and each rule's semantics is written once in it:

* :meth:`Check.ok` — the predicate on one input's floats (the single-input path's raising step,
  plain Python: it runs where the compiled screen of that one input, :func:`screen_one`, refused);
* :meth:`Check.first_bad` — the same predicate over the ``(n, k)`` rows of a batch, compiled:
  ``-1`` when every row passes, else the first failing row (the batch path, which raises with it);
* :meth:`Check.message` — the one error text, built from the failing input's (or row's) floats.

The batch predicate is written once per rule as a compiled count of the failing rows in ``[lo, hi)``
(``_count_*`` below, each named by its rule's :attr:`Check.code`).  :func:`screen` runs every rule of
an argument over a block of ``SCREEN_ROWS`` rows while it is in L1 before moving on;
:meth:`Check.first_bad` runs one rule's count to find the first failing row; :func:`screen_one` is
the screen of one input, called by the generated compiled single paths.

The batch kernels screen their own rows: :meth:`Rule.printed` is each rule's predicate as source,
which the code generator prints into the kernel's pass over a block of rows (one pass over memory,
no temporaries); the kernel returns how many rows failed.

:class:`Rescaled` is not a check but a transform (quaternions whose squared norm would under- or
overflow are divided by their largest component); it runs before the checks that follow it.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from types import ModuleType
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ._jit import jit

if TYPE_CHECKING:
    from numpy.typing import NDArray

    Rows = NDArray[np.float64]

__all__ = [
    "ATOL", "MAX_MAGNITUDE", "ROTVEC_MAGNITUDE", "VECTOR_MAGNITUDE",
    "Arg", "Check", "Finite", "IsRotation", "NonZero", "NormBelow", "Rescaled", "Rule", "Signature",
]

#: Default tolerance of the rotation check: ``|R R^T - I|_F <= atol`` and ``det R > 0``.
ATOL = 1e-6
#: Rotation vectors, angles and quaternion factors beyond this magnitude are rejected: their squares would overflow.
MAX_MAGNITUDE = 1e150
#: Vectors a rotation acts on (``Rotation.apply``, ``Rotation.align_vectors``) beyond this magnitude in an
#: entry are rejected: sums of a few products of them must not overflow.
VECTOR_MAGNITUDE = 1e300
#: Rotation vectors (exp_map, rotvec_to_quat, Rotation.from_rotvec) beyond this magnitude in an entry are
#: rejected.  Their angle ``|w|`` is a double-double, within about 2**-106 relative of the exact one, and
#: its half is reduced modulo 2 pi exactly (:func:`rotations.derivations.so3.half_angle_quaternion_steps`):
#: within 4 eps of the exact exp up to here (2.6 eps measured at entries of 3e16, 8.6 at 1e17).  An exact
#: result beyond needs ``|w|`` to ``log2|w| + 60`` bits (560 at 1e150), where one ulp of an entry
#: already turns the rotation by ``2**-53 |w|`` radians (above a radian from 1e16 on).
ROTVEC_MAGNITUDE = 1e16
ROTVEC_REASON = "rotation vectors are exact only below it: reduce the angle modulo 2 pi first"
#: Quaternions whose largest component lies outside ``[Q_TINY, Q_HUGE]`` are rescaled (:class:`Rescaled`).
#: Q_TINY is 1e-100, not 1e-150: the squares of components 1e-16 times smaller than the largest must
#: stay normal (at 1e-150 they underflowed, and quat_to_euler took its gimbal-lock branch 23 eps off).
Q_TINY, Q_HUGE = 1e-100, 1e150


def index_text(i: int, batch: tuple[int, ...]) -> str:
    """`` (at index (i, j, ...))``: a flat row number as an index into the batch shape."""
    return f" (at index {tuple(int(j) for j in np.unravel_index(i, batch))})"


#: The rules' codes in the compiled screen (:func:`_count`): one per rule, listed once.
FINITE, NON_ZERO, IS_ROTATION, NORM_BELOW, IN_RANGE = range(5)


class Rule:
    """An input rule: :meth:`single` and :meth:`batch` return the (possibly transformed) value or raise."""

    #: Whether the rule reads the caller's ``atol`` (the public function then takes ``atol=``).
    uses_atol: ClassVar[bool] = False
    #: The rule's compiled row predicate in :func:`_count` (a transform: the condition under which it
    #: leaves the rows unchanged, so that a block passing every code needs no transform).
    code: ClassVar[int]

    @property
    def param(self) -> float:
        """The number the compiled predicate reads (a bound), 0 if none."""
        return 0.0

    def implies(self, other: Rule) -> bool:
        """Whether every row passing this rule's compiled predicate passes ``other``'s (the screen
        then leaves ``other`` out: one predicate less over every row)."""
        return False

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        """The compiled predicate as source for the generated batch kernels, which screen each block
        of rows while computing it: ``(statements, boolean expression)`` over one row's elements
        ``elems`` (``tag`` keeps the statements' names apart).  Branch-free (``&``, ``|``), so that
        the loop over rows vectorises; it passes exactly the rows :func:`_count` passes
        (``tests/test_fused.py``)."""
        raise NotImplementedError

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        raise NotImplementedError

    def batch(self, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
        raise NotImplementedError


class Check(Rule):
    """A rule that accepts or refuses; subclasses define :meth:`ok`, :meth:`first_bad` and :meth:`message`."""

    def ok(self, vals: list[float], atol: float) -> bool:
        raise NotImplementedError

    def message(self, vals: list[float], name: str, atol: float) -> str:
        raise NotImplementedError

    def first_bad(self, rows: Rows, atol: float) -> int:
        """The first row of ``rows`` (``(n, k)`` or ``(n,)``) that fails, or -1."""
        _bind()
        flat = rows.reshape(-1)
        return int(_first_failing(flat, rows.size // max(rows.shape[0], 1), self.code, self.param, atol))

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        if not self.ok(vals, atol):
            raise ValueError(self.message(vals, name, atol))
        return vals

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
    #: why the bound, appended to the message (empty: the squares would overflow)
    reason: str = ""
    code: ClassVar[int] = FINITE

    def __repr__(self) -> str:  # printed into generated code: valid Python, no ``inf``
        if self.reason:
            return f"Finite({self.bound!r}, {self.reason!r})"
        return "Finite()" if self.bound == math.inf else f"Finite({self.bound!r})"

    @property
    def param(self) -> float:
        return self.bound

    def ok(self, vals: list[float], atol: float) -> bool:
        b = self.bound
        for v in vals:
            if not -b < v < b:  # NaN fails too; inf fails at b = inf
                return False
        return True

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        bound = "math.inf" if self.bound == math.inf else repr(self.bound)
        return [], " & ".join(f"(abs({e}) < {bound})" for e in elems)  # NaN fails: every comparison is False

    def message(self, vals: list[float], name: str, atol: float) -> str:
        if not all(math.isfinite(v) for v in vals):
            return f"{name} contains NaN or inf"
        return f"{name} has an entry of magnitude above {self.bound:g}" + (f" ({self.reason})" if self.reason else "")


@dataclass(frozen=True)
class NonZero(Check):
    """Not all zeros (a quaternion, an axis)."""

    code: ClassVar[int] = NON_ZERO

    def ok(self, vals: list[float], atol: float) -> bool:
        return any(vals)

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        return [], "(" + " | ".join(f"({e} != 0)" for e in elems) + ")"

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
    code: ClassVar[int] = IS_ROTATION

    def implies(self, other: Rule) -> bool:  # a NaN or inf entry makes the residual NaN or inf, which fails
        return isinstance(other, Finite) and other.bound == math.inf

    def ok(self, vals: list[float], atol: float) -> bool:
        # the compiled residual: the same printed formula, a third of the interpreter's time
        _bind()
        (err,), (det,) = _rotation_residual(*vals)
        return bool(err <= atol and det > 0)

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        # the generated residual, compiled (every generated module that screens a rotation imports it)
        return [f"(_err_{tag},), (_det_{tag},) = rotation_residual_scalar_jit({', '.join(elems)})"], f"(_err_{tag} <= atol) & (_det_{tag} > 0)"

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
    code: ClassVar[int] = NORM_BELOW

    def __repr__(self) -> str:
        return f"NormBelow({self.bound!r})"

    @property
    def param(self) -> float:
        return self.bound * self.bound

    def ok(self, vals: list[float], atol: float) -> bool:
        s = 0.0
        for v in vals:
            s += v * v
        return s < self.bound * self.bound

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        # the sum in order, as ok's (0.0 + x*x is x*x exactly)
        return [], f"({' + '.join(f'{e}*{e}' for e in elems)} < {self.param!r})"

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

    code: ClassVar[int] = IN_RANGE  # every row's largest magnitude in [Q_TINY, Q_HUGE]: nothing to rescale

    def implies(self, other: Rule) -> bool:  # entries of magnitude <= Q_HUGE, one of them >= Q_TINY > 0
        return isinstance(other, NonZero) or (isinstance(other, Finite) and Q_HUGE < other.bound)

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        # every entry <= Q_HUGE (NaN fails) and one >= Q_TINY: the largest magnitude in range
        huge = " & ".join(f"(abs({e}) <= {Q_HUGE!r})" for e in elems)
        return [], f"{huge} & (" + " | ".join(f"(abs({e}) >= {Q_TINY!r})" for e in elems) + ")"

    def single(self, vals: list[float], name: str, atol: float) -> list[float]:
        m = max(map(abs, vals))
        if Q_TINY <= m <= Q_HUGE or not 0 < m < math.inf:
            return vals
        e = math.frexp(m)[1]
        return [math.ldexp(v, -e) for v in vals]

    def batch(self, rows: Rows, name: str, atol: float, batch: tuple[int, ...]) -> Rows:
        _bind()
        if _first_failing(rows.reshape(-1), rows.shape[1], IN_RANGE, 0.0, 0.0, ) < 0 or not np.isfinite(rows).all():
            return rows
        m = np.abs(rows).max(axis=1, keepdims=True)
        e = np.frexp(m)[1]
        return np.ldexp(rows, np.where((m > Q_HUGE) | ((m < Q_TINY) & (m > 0)), -e, 0))


@dataclass(frozen=True)
class Arg:
    """One input of a kernel: the public argument's name, its trailing shape and its rules, in order."""

    name: str
    shape: tuple[int, ...]
    rules: tuple[Rule, ...] = (Finite(),)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    @property
    def screened(self) -> tuple[Rule, ...]:
        """The rules a screen tests, in order: those no other rule of this argument implies."""
        return tuple(r for r in self.rules if not any(o is not r and o.implies(r) for o in self.rules))

    @functools.cached_property
    def plan(self) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """The :attr:`screened` rules as the compiled screen reads them: their codes and parameters."""
        rules = self.screened
        return np.array([r.code for r in rules], np.int64), np.array([r.param for r in rules], np.float64)


@dataclass(frozen=True)
class Signature:
    """A generated kernel's inputs and outputs ``(name, trailing shape)``."""

    inputs: tuple[Arg, ...]
    outputs: tuple[tuple[str, tuple[int, ...]], ...]

    @property
    def uses_atol(self) -> bool:
        return any(r.uses_atol for a in self.inputs for r in a.rules)


# --- the compiled predicates: each rule's count of failing rows, branch-free so that it vectorises
# (bad input is rare: no early exit inside a block), over the rows [lo, hi) of a flat (n * k,) array.

#: Rows the screen checks against every rule before moving on: 256 rows of 3x3 matrices are 18 KB,
#: which stay in L1 while each rule reads them.
SCREEN_ROWS = 256


#: The generated rotation residual ``(|R R^T - I|_F, det R)`` on nine floats, compiled: the formula is
#: derived once, in ``derivations/so3.py``.  A global, read when the screens are compiled, bound by
#: :func:`_bind` before the first of them runs (the generated module imports this one: it is imported
#: late, and a compiled function does not take another as an argument without a costly dispatch).
_rotation_residual: Any = None


def _bind() -> None:
    global _rotation_residual
    if _rotation_residual is None:
        _rotation_residual = jit(_so3().rotation_residual_scalar)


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
            (err,), (det,) = _rotation_residual(x[b], x[b + 1], x[b + 2], x[b + 3], x[b + 4], x[b + 5], x[b + 6], x[b + 7], x[b + 8])
            bad += not ((err <= atol) & (det > 0))
    elif code == NORM_BELOW:  # p is the squared bound; the sum in order, as NormBelow.ok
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


@jit
def screen_one(x, k, plan, atol):  # type: ignore[no-untyped-def]
    """Whether one input ``x`` (a C-contiguous array of ``k`` entries, any shape) passes every rule of
    ``plan`` (:attr:`Arg.plan`): the batch screen on one row, for the generated ``*_single`` paths."""
    return _screen(x.reshape(k), k, 0, 1, plan[0], plan[1], atol)


@jit
def screen_value(v, plan, atol):  # type: ignore[no-untyped-def]
    """:func:`screen_one` of one float (an input of shape ``()``)."""
    x = np.empty(1)
    x[0] = v
    return _screen(x, 1, 0, 1, plan[0], plan[1], atol)


def screen(rows: Rows, arg: Arg, atol: float, lo: int = 0, hi: int = -1) -> bool:
    """Whether rows ``[lo, hi)`` of ``rows`` (``(n, k)`` or ``(n,)``, C-contiguous) pass every rule of
    ``arg`` untransformed; False sends the caller to :meth:`Rule.batch`, which raises naming the row."""
    _bind()
    codes, params = arg.plan
    return bool(_screen(rows.reshape(-1), arg.size, lo, rows.shape[0] if hi < 0 else hi, codes, params, atol))
