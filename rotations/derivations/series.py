"""Taylor series and the matrix exponential (slides: "matrix exponential and its properties").

Every small-angle formula the generator emits comes from :func:`even_taylor`, i.e. from
``sympy.series`` applied to the exact expression; none is typed in by hand.
"""
from __future__ import annotations

import sympy as sp

#: float64 unit roundoff; a truncated series is accepted once its first omitted term is below
#: a quarter of it at the branch threshold.
UNIT_ROUNDOFF = sp.Rational(1, 2**53)

x = sp.Symbol("x", real=True)
n = sp.Symbol("n", integer=True, nonnegative=True)


def taylor(f: sp.Expr, var: sp.Symbol = x, x0=0, order: int = 8) -> sp.Expr:
    """Taylor polynomial of ``f`` about ``x0`` with terms below ``(var - x0)**order``."""
    return sp.series(f, var, x0, order).removeO()


def sums_to(term: sp.Expr, k: sp.Symbol, f: sp.Expr) -> bool:
    """True when SymPy evaluates ``sum_{k>=0} term`` in closed form and it simplifies to ``f``.

    This is how a regrouped series is *identified*: by its general term, not by a few orders.
    """
    closed = sp.Sum(term, (k, 0, sp.oo)).doit()
    return not closed.has(sp.Sum) and sp.simplify(closed - f) == 0


def exp_series(M: sp.Matrix, order: int) -> sp.Matrix:
    """The matrix exponential series ``sum_{k=0}^{order} M**k / k!`` (exact, truncated)."""
    term = sp.eye(M.shape[0])
    total = term
    for k in range(1, order + 1):
        term = term * M / k
        total = total + term
    return sp.expand(total)


def even_taylor(f: sp.Expr, var: sp.Symbol, var2: sp.Symbol, var2_max) -> sp.Expr:
    """Taylor polynomial of an even function ``f(var)`` written in ``var2 = var**2``.

    The number of terms is the smallest for which the first omitted term, evaluated at
    ``var2 = var2_max``, is below ``UNIT_ROUNDOFF / 4`` relative to ``f(0)``: below that
    threshold the truncated series is exact to rounding.
    """
    f0 = sp.limit(f, var, 0)
    order = 2
    while True:
        poly = sp.series(f, var, 0, order).removeO()
        nxt = sp.series(f, var, 0, order + 2).removeO() - poly
        bound = sp.Abs(nxt.subs(var, sp.sqrt(sp.nsimplify(var2_max))) / f0)
        if bound < UNIT_ROUNDOFF / 4:
            break
        order += 2
    poly = sp.expand(poly)
    if any(m % 2 for (m,) in sp.Poly(poly, var).monoms()):
        raise ValueError(f"{f} is not even in {var}")
    return sp.expand(poly.subs(var, sp.sqrt(var2)))


def trig_is_zero(expr: sp.Expr, angles) -> bool:
    """Whether ``expr``, rational in ``angles``, their sines, cosines, tangents and cotangents (and of their
    halves), vanishes identically, proved exactly: with each angle written ``2 u``, ``sin u`` and ``cos u``
    become symbols ``S, C`` and the numerator over one denominator is reduced modulo ``S**2 + C**2 - 1`` (a
    Groebner basis: the leading terms are coprime), which leaves zero exactly when the identity holds on the
    circle (wherever ``expr`` is defined)."""
    us = [sp.Symbol(f"u{n}", real=True) for n in range(len(angles))]
    expr = sp.expand_trig(expr.subs(dict(zip(angles, (2 * u for u in us))), simultaneous=True))
    gens, basis, subs = [], [], {}
    for n, u in enumerate(us):
        S, C = sp.symbols(f"S{n} C{n}", real=True)
        subs[sp.sin(u)], subs[sp.cos(u)], subs[sp.tan(u)], subs[sp.cot(u)] = S, C, S / C, C / S
        gens += [S, C]
        basis.append(S**2 + C**2 - 1)
    poly = sp.expand(expr.subs(subs))
    if poly == 0:
        return True
    if not poly.is_polynomial(*gens):  # cot, tan or a division by an angle: its numerator
        poly = sp.expand(sp.numer(sp.together(poly)))
    _, rem = sp.reduced(poly, basis, *gens)
    return sp.expand(rem) == 0
