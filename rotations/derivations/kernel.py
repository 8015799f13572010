"""The little language in which derivations hand kernels to the code generator.

A :class:`Kernel` is straight-line SymPy: typed inputs (:class:`Input`: the public argument's
name, trailing shape, symbols and rules), a sequence of steps that bind new symbols, and named
outputs (expressions).  There is no ``Piecewise``: a singular point is a :class:`Branch` whose two
sides are evaluated on *guarded* arguments, so that the vectorised printer can evaluate both
sides everywhere without a floating-point warning, and the scalar printer can emit a plain ``if``.

An input's rules (:mod:`rotations.spec`: ``Finite(bound)``, ``NonZero()``, ``IsRotation()``,
``Rescaled()``) are printed into the generated module; the public function validates with them.
Every kernel factory is decorated with :func:`kernel_factory`.
"""
from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..spec import Arg, Finite, Rule


class CopySign1(sp.Function):
    """``copysign(1, x)``: +1 or -1, never 0 (``sympy.sign(0) == 0`` would zero a pivot)."""

    nargs = 1

    def _numpycode(self, printer):
        return f"np.copysign(1.0, {printer._print(self.args[0])})"

    def _pythoncode(self, printer):
        return f"math.copysign(1.0, {printer._print(self.args[0])})"


@dataclass(frozen=True)
class Let:
    """Bind ``target`` to ``expr`` (evaluated everywhere)."""

    target: sp.Symbol
    expr: sp.Expr


@dataclass(frozen=True)
class Branch:
    """``targets = then if cond else otherwise``, both sides safe to evaluate everywhere.

    ``guard_then`` maps symbols used by ``then`` to a safe stand-in value used where ``cond`` is
    false (and ``guard_else`` likewise where ``cond`` is true), e.g. ``{t2: 1}`` so that a
    division by ``t2`` on the untaken side never sees zero.
    """

    targets: tuple[sp.Symbol, ...]
    cond: sp.Basic
    then: tuple[sp.Expr, ...]
    otherwise: tuple[sp.Expr, ...]
    guard_then: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()
    guard_else: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()


@dataclass(frozen=True)
class Pivot:
    """``targets = options[k]`` where ``k`` is the index of the largest of ``keys`` (first on ties)."""

    targets: tuple[sp.Symbol, ...]
    keys: tuple[sp.Expr, ...]
    options: tuple[tuple[sp.Expr, ...], ...]


@dataclass(frozen=True)
class Input:
    """One input array of a kernel: ``name`` is the public function's argument name (and the one its
    errors print), ``shape`` the trailing shape, ``symbols`` its elements in row-major (C) order,
    ``rules`` what a value must satisfy, applied in order (every input is at least finite)."""

    name: str
    shape: tuple[int, ...]
    symbols: tuple[sp.Symbol, ...]
    rules: tuple[Rule, ...] = (Finite(),)

    def arg(self) -> Arg:
        """The record printed into the generated module (everything but the symbols)."""
        return Arg(self.name, self.shape, self.rules)


@dataclass(frozen=True)
class Kernel:
    """A generated function: typed ``inputs``; ``outputs`` are ``(name, shape, exprs)``.

    Elements are listed in row-major (C) order of ``shape``.  An input given as a plain
    ``(name, shape, symbols)`` tuple becomes an :class:`Input` with the default rule (finite).
    ``derivation`` (the factory's dotted name) is filled in by :func:`kernel_factory`.
    ``summed``: the callers want the outputs summed over the rows (a weighted sum of outer
    products, say); the generator also prints ``<name>_sums``, which adds them in registers
    (:func:`rotations.codegen.emit.render_sums`).
    """

    name: str
    summary: str
    inputs: tuple[Input, ...]
    steps: tuple[Let | Branch | Pivot, ...]
    outputs: tuple[tuple[str, tuple[int, ...], tuple[sp.Expr, ...]], ...]
    derivation: str = field(default="")
    summed: bool = field(default=False)

    def __post_init__(self) -> None:
        typed = tuple(i if isinstance(i, Input) else Input(*i) for i in self.inputs)
        object.__setattr__(self, "inputs", typed)


def kernel_factory(fn: Callable[[], Kernel]) -> Callable[[], Kernel]:
    """Decorate every kernel factory: the kernel is built once per process (SymPy is slow), and its
    ``derivation`` is the factory's own dotted name, so the generated docstring cannot point elsewhere."""
    where = f"{fn.__module__}.{fn.__qualname__}"

    @functools.cache
    @functools.wraps(fn)
    def build() -> Kernel:
        kernel = fn()
        if kernel.derivation not in ("", where):
            raise ValueError(f"kernel {kernel.name}: derivation={kernel.derivation!r}, but it is built by {where}")
        return dataclasses.replace(kernel, derivation=where)

    return build


class Maximum(sp.Function):
    """Elementwise ``max(a, b)`` printed as ``np.maximum`` / builtin ``max`` (not ``numpy.amax``)."""

    nargs = 2

    def _numpycode(self, printer):
        a, b = (printer._print(arg) for arg in self.args)
        return f"np.maximum({a}, {b})"

    def _pythoncode(self, printer):
        a, b = (printer._print(arg) for arg in self.args)
        return f"max({a}, {b})"
