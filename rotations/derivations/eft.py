"""Error-free transformations as kernel steps: double-double sums of squares and square roots.

A rotation angle ``|w|`` rounded to float64 carries a relative error of about one ulp, and near
``pi`` every entry of ``exp(w)`` (and of ``q(w)``) inherits it in full.  Computing ``|w|**2`` as an
unevaluated sum ``hi + lo`` (the exact product ``p + e = a b``, ``e = fma(a, b, -p)``, and Knuth's
``two_sum``) and ``|w| = r + r_lo`` with one Newton correction removes that error for about 20
flops and no libm call.  The fused multiply-add is :func:`rotations._trig.fma` (:class:`fma` here,
printed ``_trig.fma``): correctly rounded on every CPU (an instruction where the CPU has FMA, libm's
exact ``fma`` elsewhere), and the interpreted scalar path calls the same compiled function, so both
paths round identically, which the tests check bit for bit.  It replaced Dekker's product with
Veltkamp's split (17 operations a product, the same ``e`` wherever ``a b`` does not underflow),
which made the double-double kernels compute-bound.

Every operation is its own :class:`~rotations.derivations.kernel.Let`, one binary operation on
symbols: SymPy would otherwise simplify ``c - (c - a)`` to ``a`` and undo the transformation.
Valid for finite inputs whose squares neither overflow nor (for the error terms to matter)
underflow; the public functions bound their inputs (``|w_i| <= 1e150``).
"""
from __future__ import annotations

import sympy as sp

from .kernel import Branch, Let


class fma(sp.Function):
    """``a b + c`` rounded once, never evaluated on symbols (printed ``_trig.fma(a, b, c)``).  In exact
    arithmetic it is ``a b + c``: substituting numbers gives that."""

    nargs = 3

    @classmethod
    def eval(cls, a, b, c):  # type: ignore[no-untyped-def]
        if all(x.is_Number for x in (a, b, c)):
            return a * b + c
        return None


def _syms(prefix: str, names: str):
    return sp.symbols(" ".join(f"{prefix}_{n}" for n in names.split()))


def two_sum(a: sp.Symbol, b: sp.Symbol, prefix: str):
    """Steps binding ``s = fl(a + b)`` and ``e`` with ``s + e == a + b`` exactly (Knuth)."""
    s, bb, t1, t2, t3, e = _syms(prefix, "s bb t1 t2 t3 e")
    steps = [Let(s, a + b), Let(bb, s - a), Let(t1, s - bb), Let(t2, a - t1), Let(t3, b - bb), Let(e, t2 + t3)]
    return steps, (s, e)


def two_square(a: sp.Symbol, prefix: str):
    """Steps binding ``p = fl(a*a)`` and ``e = fma(a, a, -p)``, so that ``p + e == a*a`` exactly."""
    p, e = _syms(prefix, "p e")
    return [Let(p, a * a), Let(e, fma(a, a, -p))], (p, e)


def sum_of_squares(xs, prefix: str):
    """Steps binding ``(hi, lo)``, ``hi + lo = sum(x**2)`` to about 2**-100 relative."""
    steps, ps, es = [], [], []
    for i, x in enumerate(xs):
        st, (p, e) = two_square(x, f"{prefix}{i}")
        steps += st
        ps.append(p)
        es.append(e)
    acc, errs = ps[0], list(es)
    for i, p in enumerate(ps[1:]):
        st, (acc, f) = two_sum(acc, p, f"{prefix}s{i}")
        steps += st
        errs.append(f)
    lo = sp.Symbol(f"{prefix}_lo")
    tail = errs[0]
    for j, f in enumerate(errs[1:]):
        nxt = lo if j == len(errs) - 2 else sp.Symbol(f"{prefix}_l{j}")
        steps.append(Let(nxt, tail + f))
        tail = nxt
    return steps, (acc, lo)


def sqrt_dd(hi: sp.Symbol, lo: sp.Symbol, prefix: str):
    """Steps binding ``(r, r_lo)``, ``r + r_lo = sqrt(hi + lo)`` to about 2**-100 relative:
    ``r = fl(sqrt(hi))`` and one Newton step, ``r_lo = (hi - r*r + lo) / (2 r)`` (``r*r`` exact).
    ``hi`` must be positive (guard it)."""
    r, d1, d2, d3, rl = _syms(prefix, "r d1 d2 d3 rl")
    st, (p, pe) = two_square(r, f"{prefix}q")
    steps = [Let(r, sp.sqrt(hi)), *st, Let(d1, hi - p), Let(d2, d1 - pe), Let(d3, d2 + lo), Let(rl, d3 / (2 * r))]
    return steps, (r, rl)


def unit_steps(xs, out, sign, prefix: str):
    """Steps binding ``out_i = sign * x_i / |x|`` to about one rounding each: ``|x|^2`` in double-double
    (:func:`sum_of_squares`), its square root ``n + n_lo`` in double-double (:func:`sqrt_dd`), and each
    quotient ``e = x_i / n`` corrected by its exact residual, ``(x_i - e n - e n_lo) / n``
    (:func:`two_prod`).  ``x`` must be non-zero.  Returns the steps and ``|x|^2`` as ``(hi, lo)``."""
    sq, (N, Nl) = sum_of_squares(xs, f"{prefix}n")
    rt, (n, nl) = sqrt_dd(N, Nl, f"{prefix}r")
    steps = [*sq, *rt]
    for i, (x, o) in enumerate(zip(xs, out)):
        e, r1, r2, r3 = _syms(f"{prefix}{i}", "e r1 r2 r3")
        dt, (d, de) = two_prod(e, n, f"{prefix}d{i}")
        steps += [Let(e, x / n), *dt, Let(r1, x - d), Let(r2, r1 - de), Let(r3, r2 - e * nl), Let(o, sign * (e + r3 / n))]
    return steps, (N, Nl)


#: ``3 * 2**25``: adding and subtracting it rounds any ``|a| <= 2**25`` to a multiple of ``2**-26``.
GRID = sp.Integer(3 * 2**25)


def grid_split(a: sp.Symbol, prefix: str):
    """Steps binding ``(h, l)``, ``h + l == a`` exactly, ``h = (a + GRID) - GRID`` the nearest
    multiple of ``2**-26`` and ``|l| <= 2**-27`` (for ``|a| <= 2**25``: ``a + GRID`` then lies in
    ``[2**26, 2**27)``, where the spacing is ``2**-26``, and the subtraction is exact by Sterbenz).

    Unlike Veltkamp's split, the grid is the same for every operand: for ``|a|, |b| <= 1`` the product
    ``h_a h_b`` is an integer multiple of ``2**-52`` below ``2**52`` of them, hence exact, and so is
    every sum of such products below 2 in magnitude.  Three operations, where Veltkamp's split takes four.
    """
    t, h, lo = _syms(prefix, "t h l")
    return [Let(t, a + GRID), Let(h, t - GRID), Let(lo, a - h)], (h, lo)


def two_prod(a: sp.Symbol, b: sp.Symbol, prefix: str):
    """Steps binding ``p = fl(a*b)`` and ``e = fma(a, b, -p)``, so that ``p + e == a*b`` exactly."""
    p, e = _syms(prefix, "p e")
    return [Let(p, a * b), Let(e, fma(a, b, -p))], (p, e)


def _exact(x: float) -> sp.Rational:
    """A float64 constant as the exact rational it is (printed p/q: Python rounds that exactly back)."""
    return sp.Rational(*float(x).as_integer_ratio())


#: pi**2 as a double-double, and the float64 pi (below pi by 1.2e-16).
_PI2 = sp.pi**2
PI2_HI = _exact(float(sp.N(_PI2, 40)))
PI2_LO = _exact(float(sp.N(_PI2 - PI2_HI, 40)))
PI_F64 = _exact(float(sp.N(sp.pi, 40)))
#: Multiplying a (normal) float by this rounds it to its neighbour toward zero.
TOWARD_ZERO = 1 - sp.Rational(1, 2**53)


def clamp_to_pi_steps(w, out, prefix: str):
    """Steps binding ``out`` to ``w``, or, where ``|w| > pi`` (decided in double-double), to ``w``
    scaled onto the sphere of radius ``fl(pi)`` with every component rounded toward zero: then
    ``|out| <= pi`` holds exactly, for every input.

    The scale factor ``f = fl(pi)/|w|`` is a double-double and each product ``w_i f`` is rounded
    to nearest and moved one ulp toward zero where ``two_prod`` shows it was rounded away, so
    ``|out| <= |w| f = fl(pi)`` up to 2**-100.  The projection onto a ball does not move a point
    further from any point inside it, so the error grows only by that rounding (under 1 ulp per
    component) and ``pi - fl(pi)`` (0.55 eps).  It acts only where rounding put ``|w|`` above pi.
    """
    sq, (n, nl) = sum_of_squares(w, f"{prefix}n")
    d1, d2, d3, ng, nlg, fh, f1, f2, f3, flo = _syms(prefix, "d1 d2 d3 ng nlg fh f1 f2 f3 flo")
    outside = sp.StrictGreaterThan(d3, 0)
    rt, (r, rl) = sqrt_dd(ng, nlg, f"{prefix}r")
    pt, (p, pe) = two_prod(fh, r, f"{prefix}p")
    steps = [
        *sq,
        Let(d1, n - PI2_HI), Let(d2, d1 + nl), Let(d3, d2 - PI2_LO),
        Branch((ng, nlg), outside, (n, nl), (sp.Integer(1), sp.Integer(0))),
        *rt,
        Let(fh, PI_F64 / r), *pt,
        Let(f1, PI_F64 - p), Let(f2, f1 - pe), Let(f3, f2 - fh * rl), Let(flo, f3 / r),
    ]  # fmt: skip
    # f = fn + fn_lo with fn = fl(f): each w_i fn is then within one ulp of w_i f.
    ft, (fn, fnl) = two_sum(fh, flo, f"{prefix}f")
    steps += ft
    scaled = []
    for i, wi in enumerate(w):
        ct, (c, ce) = two_prod(wi, fn, f"{prefix}c{i}")
        rho, cz = sp.symbols(f"{prefix}_rho{i} {prefix}_cz{i}")
        steps += [*ct, Let(rho, ce + wi * fnl), Branch((cz,), sp.StrictLessThan(rho * c, 0), (c * TOWARD_ZERO,), (c,))]
        scaled.append(cz)
    steps.append(Branch(tuple(out), outside, tuple(scaled), tuple(w)))
    return steps


def angle_times_unit_steps(v, n, nl, ang, ang_lo, sg, out, prefix: str):
    """Steps binding ``out_i = sg (ang + ang_lo) v_i / (n + nl)`` (``n + nl = |v|``, ``sg = +-1``) with
    one rounding at the end: each quotient ``v_i / n`` as ``e + e_lo`` (its remainder from
    :func:`two_prod`), the product with ``ang`` by :func:`two_prod`, the small terms added before
    the final addition.  A rotation vector's error is then the angle's and that one rounding."""
    steps = []
    for i, (vi, oi) in enumerate(zip(v, out)):
        e, r1, r2, r3, el, t = _syms(f"{prefix}{i}", "e r1 r2 r3 elo t")
        dt, (d, de) = two_prod(e, n, f"{prefix}{i}d")
        pt, (p, pe) = two_prod(ang, e, f"{prefix}{i}p")
        steps += [
            Let(e, vi / n), *dt, Let(r1, vi - d), Let(r2, r1 - de), Let(r3, r2 - e * nl), Let(el, r3 / n),
            *pt, Let(t, pe + ang * el + ang_lo * e), Let(oi, sg * (p + t)),
        ]  # fmt: skip
    return steps


def dot_steps(terms, out: sp.Symbol, prefix: str, low=()):
    """Steps binding ``out = fl(sum of sign * a * b over terms)`` from the exact products and sums
    (``two_prod``, ``two_sum``; Ogita, Rump and Oishi's Dot2): one final rounding, as if computed
    in twice the precision.  ``terms``: ``(sign, a, b)`` with ``sign`` +1 or -1 and ``a``, ``b`` symbols.
    ``low``: small expressions (the low parts of double-double operands times
    the other factor) added to the error terms before the final rounding."""
    steps, acc, errs = [], None, []
    for i, (sign, a, b) in enumerate(terms):
        pt, (p, pe) = two_prod(a, b, f"{prefix}{i}")
        steps += pt
        if sign < 0:
            q, qe = _syms(f"{prefix}{i}", "n ne")
            steps += [Let(q, -p), Let(qe, -pe)]
            p, pe = q, qe
        errs.append(pe)
        if acc is None:
            acc = p
        else:
            st, (acc, f) = two_sum(acc, p, f"{prefix}s{i}")
            steps += st
            errs.append(f)
    errs += low
    tail = errs[0]
    for j, f in enumerate(errs[1:]):
        nxt = sp.Symbol(f"{prefix}_l{j}")
        steps.append(Let(nxt, tail + f))
        tail = nxt
    steps.append(Let(out, acc + tail))
    return steps


def exact_sum(terms, prefix: str):
    """Steps binding ``(hi, lo)`` with ``hi + lo`` the sum of ``terms`` (symbols or their negations,
    or constants) to about 2**-100: a chain of :func:`two_sum`, the errors added up in ``lo``."""
    steps, syms = [], []
    for i, t in enumerate(terms):
        if isinstance(t, sp.Symbol):
            syms.append(t)
        else:
            b = sp.Symbol(f"{prefix}_in{i}")
            steps.append(Let(b, t))
            syms.append(b)
    acc, errs = syms[0], []
    for i, x in enumerate(syms[1:]):
        st, (acc, e) = two_sum(acc, x, f"{prefix}s{i}")
        steps += st
        errs.append(e)
    lo = sp.Symbol(f"{prefix}_lo")
    if not errs:
        steps.append(Let(lo, sp.Integer(0)))
        return steps, (acc, lo)
    tail = errs[0]
    for j, e in enumerate(errs[1:]):
        nxt = sp.Symbol(f"{prefix}_l{j}")
        steps.append(Let(nxt, tail + e))
        tail = nxt
    steps.append(Let(lo, tail))
    return steps, (acc, lo)
