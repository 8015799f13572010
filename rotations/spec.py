"""What a kernel's inputs must satisfy: argument records and their rules, each rule defined once.

A derivation declares every input of a kernel with its rules (``derivations.kernel.Input``); the
code generator prints them, as the :class:`Arg` and :class:`Signature` records of this module, into
the generated module's ``SIGNATURES``; :mod:`rotations._api` builds each public function from
them.  So the argument's name, trailing shape and rules are written once, in the derivation.

A rule is one class here: what it asks (its :attr:`Rule.code` and :attr:`Rule.param`), which other
rules it implies, its predicate as source (:meth:`Rule.printed`) and its error text
(:meth:`Check.message`).  This module declares; it computes nothing and imports nothing of the
package, so that the generator, the derivations and the generated modules all read it, and none of
them imports back (no cycle).

Two forms of each predicate exist, and ``tests/test_fused.py`` proves them equal row by row: the
printed one, which the generator prints into every kernel (the batch kernels screen each block of
rows while it is in L1; the single paths screen their one input, straight-line), and the runtime's
compiled count of failing rows (:func:`rotations._screens._count_rows`), which finds the row an
error names and screens the inputs of functions that are not one kernel.

:class:`Rescaled` is not a check but a transform (quaternions whose squared norm would under- or
overflow are divided by their largest component); it runs before the checks that follow it.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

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


#: The rules' codes in the compiled screen (:func:`rotations._screens._count_rows`): one per rule, listed once.
FINITE, NON_ZERO, IS_ROTATION, NORM_BELOW, IN_RANGE = range(5)


class Rule:
    """An input rule, declared: the runtime (:mod:`rotations._screens`) applies it, a check refusing and a
    transform (:class:`Rescaled`) rewriting, and the generated kernels screen with :meth:`printed`."""

    #: Whether the rule reads the caller's ``atol`` (the public function then takes ``atol=``).
    uses_atol: ClassVar[bool] = False
    #: The rule's compiled row predicate in :func:`rotations._screens._count_rows` (a transform: the condition under which it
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
        the loop over rows vectorises; it passes exactly the rows :func:`rotations._screens._count_rows` passes
        (``tests/test_fused.py``)."""
        raise NotImplementedError


class Check(Rule):
    """A rule that accepts or refuses; subclasses define :meth:`message` (the runtime,
    :mod:`rotations._screens`, evaluates the predicate: compiled, from :func:`rotations._screens._count_rows`)."""

    def message(self, vals: list[float], name: str, atol: float) -> str:
        """The error text for a refused input: ``vals`` its floats (for :class:`IsRotation`, the
        residual and determinant the runtime measured)."""
        raise NotImplementedError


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

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        return [], "(" + " | ".join(f"({e} != 0)" for e in elems) + ")"

    def message(self, vals: list[float], name: str, atol: float) -> str:
        return f"{name} must be non-zero, got all zeros"


@dataclass(frozen=True)
class IsRotation(Check):
    """A rotation matrix within the caller's ``atol``: ``|R R^T - I|_F <= atol`` and ``det R > 0``."""

    uses_atol: ClassVar[bool] = True
    code: ClassVar[int] = IS_ROTATION

    def implies(self, other: Rule) -> bool:  # a NaN or inf entry makes the residual NaN or inf, which fails
        return isinstance(other, Finite) and other.bound == math.inf

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        # the generated residual, compiled (every generated module that screens a rotation imports it)
        return [f"(_err_{tag},), (_det_{tag},) = rotation_residual_scalar_jit({', '.join(elems)})"], f"(_err_{tag} <= atol) & (_det_{tag} > 0)"

    def message(self, vals: list[float], name: str, atol: float) -> str:
        err, det = vals  # the residual and determinant, measured by the runtime (the generated residual)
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

    def printed(self, elems: list[str], tag: str) -> tuple[list[str], str]:
        # the sum in order, as the compiled count's (0.0 + x*x is x*x exactly)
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

    def rescale(self, vals: list[float]) -> list[float]:
        """One input's floats, rescaled where their largest magnitude is out of range."""
        m = max(map(abs, vals))
        if Q_TINY <= m <= Q_HUGE or not 0 < m < math.inf:
            return vals
        e = math.frexp(m)[1]
        return [math.ldexp(v, -e) for v in vals]

    def rescale_rows(self, rows: Rows) -> Rows:
        """The ``(n, k)`` finite ``rows``, each rescaled where its largest magnitude is out of range."""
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
