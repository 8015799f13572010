"""The little language in which derivations hand kernels to the code generator.

A :class:`Kernel` is straight-line SymPy: named inputs (symbols), a sequence of steps that bind
new symbols, and named outputs (expressions).  There is no ``Piecewise``: a singular point is a
:class:`Branch` whose two sides are evaluated on *guarded* arguments, so that the vectorised
printer can evaluate both sides everywhere without a floating-point warning, and the scalar
printer can emit a plain ``if``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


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
class Kernel:
    """A generated function: ``inputs`` and ``outputs`` are ``(name, shape, symbols/exprs)``.

    Elements are listed in row-major (C) order of ``shape``.
    """

    name: str
    summary: str
    inputs: tuple[tuple[str, tuple[int, ...], tuple[sp.Symbol, ...]], ...]
    steps: tuple[Let | Branch | Pivot, ...]
    outputs: tuple[tuple[str, tuple[int, ...], tuple[sp.Expr, ...]], ...]
    derivation: str = field(default="")


class Maximum(sp.Function):
    """Elementwise ``max(a, b)`` printed as ``np.maximum`` / builtin ``max`` (not ``numpy.amax``)."""

    nargs = 2

    def _numpycode(self, printer):
        a, b = (printer._print(arg) for arg in self.args)
        return f"np.maximum({a}, {b})"

    def _pythoncode(self, printer):
        a, b = (printer._print(arg) for arg in self.args)
        return f"max({a}, {b})"
