"""Sine, cosine and arctangent in plain arithmetic: the same bits on every CPU, and loops over them vectorise.

The generated kernels call :func:`sin` and :func:`cos` on their single-input path and
:func:`sincos_reduced` on their batch path, where a libm call would keep the
compiler from vectorising the loop (numba has no vector libm here) and would cost most of a
kernel's time: libm's ``sin`` and ``cos`` of 10^6 angles take 13 ms on one core here, these 5.  They also make the
results independent of the libm: glibc picks a different ``sin`` on CPUs with FMA.

The method is fdlibm's (FreeBSD msun, ``k_sin.c``, ``k_cos.c``, ``e_rem_pio2.c``; Sun's notice
below), made branch-free:

* reduction ``x = n pi/2 + (y0 + y1)``, ``|y0| <= pi/4 (1 + 2^-20)``, with ``pi/2`` in three 33-bit
  parts and a tail, so that ``n p_k`` is exact for ``|n| < 2^20``; both subtractions that can
  round are error-free transformations (TwoSum), so ``y0 + y1`` is the reduced argument to about
  2^-100 relative, where fdlibm tests the exponent to decide how many parts it needs;
* the kernels' minimax polynomials on ``[-pi/4, pi/4]`` (``|sin x - S(x)| < 2^-58``,
  ``|cos x - C(x)| < 2^-58``), with the tail ``y1`` carried to first order;
* the quadrant ``n mod 4`` picks sin or cos and a sign by selects.

The arctangent (:func:`atan2`, :func:`atan`; :func:`atan2_reduced` on the batch path, where libm's
``atan2`` took 20 ns a call, most of ``matrix_to_euler``'s time) is computed to about twice the
working precision and rounded once:

* ``t = min(|x|, |y|) / max(|x|, |y|)`` in ``[0, 1]`` as a double pair (the quotient's remainder
  from an exact product, :func:`fma`);
* ``atan t = atan(c) + atan(z)`` with ``c = k/16`` the nearest sixteenth (a table of ``atan(k/16)``
  as double pairs) and ``z = (t - c) / (1 + c t)``, ``|z| <= 1/32``, also a double pair; ``atan z`` is
  its Taylor series to ``z^13`` (the next term is below ``2^-74 |z|``);
* the octant's ``pi/2 - a``, ``pi - a``, ``pi/2 + a`` with pi and pi/2 as double pairs, one TwoSum,
  one last rounding, and the sign of ``y``.

``max(|x|, |y|)`` outside ``[2^-960, 2^960]`` (zeros, infinities, NaN, and where the products
would under- or overflow) goes to :mod:`math`, as the sine's large arguments do.

Arguments beyond :data:`LIMIT` (``|x| > 2^19 pi/2``), and non-finite ones, go to :mod:`math`
(Payne–Hanek reduction): :func:`sin`/:func:`cos` branch, and a batch kernel's loop over
:func:`sin_reduced` (which gives 0 there without overflowing) is followed by a loop that redoes
those rows with :mod:`math`.  Both paths round the same.  Errors measured against 50-digit mpmath
on 4·10^6 arguments: see ``tests/test_trig.py``.

    ====================================================
    Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.

    Developed at SunPro, a Sun Microsystems, Inc. business.
    Permission to use, copy, modify, and distribute this
    software is freely granted, provided that this notice
    is preserved.
    ====================================================
"""
from __future__ import annotations

import math

import numpy as np
from numba.core import types
from numba.extending import intrinsic

from ._jit import jit

#: Largest ``|x|`` reduced here: ``n = round(x 2/pi)`` then has at most 20 bits, which keeps
#: ``n`` times each 33-bit part of pi/2 exact.
LIMIT = 823549.6653753203  # 2^19 pi/2

_INVPIO2 = 6.36619772367581382433e-01  # 2/pi
_PIO2_1 = 1.57079632673412561417e00  # first 33 bits of pi/2
_PIO2_2 = 6.07710050630396597660e-11  # second 33 bits
_PIO2_3 = 2.02226624871116645580e-21  # third 33 bits
_PIO2_3T = 8.47842766036889956997e-32  # pi/2 - (_PIO2_1 + _PIO2_2 + _PIO2_3)
_ROUND = 6755399441055744.0  # 1.5 * 2^52: (t + _ROUND) - _ROUND is t rounded to an integer

_S1 = -1.66666666666666324348e-01
_S1_HI = -0.1666666679084301  # _S1 in two 26-bit halves (split as in Dekker's product)
_S1_LO = _S1 - _S1_HI
_S2 = 8.33333333332248946124e-03
_S3 = -1.98412698298579493134e-04
_S4 = 2.75573137070700676789e-06
_S5 = -2.50507602534068634195e-08
_S6 = 1.58969099521155010221e-10

_C1 = 4.16666666666666019037e-02
_C2 = -1.38888888888741095749e-03
_C3 = 2.48015872894767294178e-05
_C4 = -2.75573143513906633035e-07
_C5 = 2.08757232129817482790e-09
_C6 = -1.13596475577881948265e-11


@jit(inline=True)
def _reduce(x):  # type: ignore[no-untyped-def]
    """``(q, y0, y1)``: ``x = n pi/2 + y0 + y1`` with ``q = n - 4 round(n/4)`` in {-2, ..., 2}."""
    x = x if abs(x) <= LIMIT else 0.0  # not reduced here; keeps the products below finite
    fn = (x * _INVPIO2 + _ROUND) - _ROUND
    r0 = x - fn * _PIO2_1  # exact: x and fn p1 are within a factor 2 (Sterbenz) or fn = 0
    w1 = fn * _PIO2_2
    r1 = r0 - w1
    b1 = r1 - r0
    e1 = (r0 - (r1 - b1)) - (w1 + b1)  # TwoSum: r0 - w1 = r1 + e1 exactly
    w2 = fn * _PIO2_3
    r2 = r1 - w2
    b2 = r2 - r1
    e2 = (r1 - (r2 - b2)) - (w2 + b2)
    tail = (e1 + e2) - fn * _PIO2_3T
    y0 = r2 + tail
    y1 = (r2 - y0) + tail
    y0 = x if fn == 0.0 else y0  # already reduced, and keeps the sign of a zero
    y1 = 0.0 if fn == 0.0 else y1
    q = fn - 4.0 * ((fn * 0.25 + _ROUND) - _ROUND)
    return q, y0, y1


@jit(inline=True)
def _kernels(y0, y1):  # type: ignore[no-untyped-def]
    """sin and cos of ``y0 + y1`` for ``|y0| <= pi/4``, ``|y1| <= ulp(y0)`` (fdlibm's k_sin, k_cos).

    The cosine's ``1 - z/2`` uses ``z = y0^2`` and the sine's ``S1 y0^3`` uses ``y0^3`` to twice
    the working precision (Dekker's products, no FMA): those roundings are what took fdlibm's
    kernels to 0.71 (sin) and 0.75 ulp (cos) near ``pi/4``; these measure 0.55."""
    z = y0 * y0
    w = z * z
    r = _S2 + z * (_S3 + z * _S4) + z * w * (_S5 + z * _S6)
    c0 = 134217729.0 * y0  # 2^27 + 1: y0 = yh + yl with 26-bit halves
    yh = c0 - (c0 - y0)
    yl = y0 - yh
    z_lo = ((yh * yh - z) + 2.0 * yh * yl) + yl * yl  # z + z_lo = y0^2 exactly
    cz = 134217729.0 * z
    zh = cz - (cz - z)
    zl = z - zh
    v = z * y0
    v_lo = ((((zh * yh - v) + zh * yl) + zl * yh) + zl * yl) + z_lo * y0  # v + v_lo = y0^3 to 2^-104
    cv = 134217729.0 * v
    vh = cv - (cv - v)
    vl = v - vh
    p = v * _S1
    p_lo = (((vh * _S1_HI - p) + vh * _S1_LO) + vl * _S1_HI) + vl * _S1_LO  # p + p_lo = v S1 exactly
    s_hi = y0 + p
    e = (y0 - s_hi) + p  # exact: |p| < |y0| / 6
    s = s_hi + ((e + p_lo) + (v_lo * _S1 + (y1 - z * (0.5 * y1 - v * r))))
    s = y0 if y0 == 0.0 else s  # sin(-0) = -0
    rc = z * (_C1 + z * (_C2 + z * _C3)) + w * w * (_C4 + z * (_C5 + z * _C6))
    hz = 0.5 * z
    wc = 1.0 - hz
    c = wc + ((((1.0 - wc) - hz) - 0.5 * z_lo) + (z * rc - y0 * y1))
    return s, c


@jit(inline=True)
def sincos_reduced(x):  # type: ignore[no-untyped-def]
    """``(sin x, cos x)`` for ``|x| <= LIMIT`` in arithmetic only (0 beyond: see the module docstring)."""
    q, y0, y1 = _reduce(x)
    s, c = _kernels(y0, y1)
    odd = abs(q) == 1.0  # x = n pi/2 + y: n odd swaps sine and cosine
    vs = c if odd else s
    vc = s if odd else c
    return (-vs if (q < 0.0 or q > 1.5) else vs), (-vc if (q > 0.5 or q < -1.5) else vc)


@jit
def sin(x):  # type: ignore[no-untyped-def]
    """``sin(x)`` for every float: :func:`sincos_reduced` within :data:`LIMIT`, else :func:`math.sin`.

    Examples
    --------
    >>> sin(-0.0), sin(math.pi / 6)
    (-0.0, 0.49999999999999994)
    """
    return sincos_reduced(x)[0] if abs(x) <= LIMIT else math.sin(x)


@jit
def cos(x):  # type: ignore[no-untyped-def]
    """``cos(x)`` for every float: :func:`sincos_reduced` within :data:`LIMIT`, else :func:`math.cos`.

    Examples
    --------
    >>> cos(0.0), cos(math.pi / 3)
    (1.0, 0.5000000000000001)
    """
    return sincos_reduced(x)[1] if abs(x) <= LIMIT else math.cos(x)


# --- the arctangent ------------------------------------------------------------------------------

#: ``max(|x|, |y|)`` in this range: :func:`atan2_reduced`'s products neither overflow nor lose
#: bits to underflow; outside it (and for NaN) :mod:`math` decides.
ATAN2_MIN, ATAN2_MAX = 2.0**-960, 2.0**960

#: ``atan(k/16)``, ``k = 0..16``, as double pairs ``hi + lo`` (50-digit mpmath; tests/test_trig.py).
_ATAN_HI = np.array([0.0, 0.06241880999595735, 0.12435499454676144, 0.18534794999569476, 0.24497866312686414, 0.3028848683749714,
                     0.35877067027057225, 0.4124104415973873, 0.4636476090008061, 0.5123894603107377, 0.5585993153435624,
                     0.6022873461349642, 0.6435011087932844, 0.6823165548747481, 0.7188299996216245, 0.7531512809621944,
                     0.7853981633974483])
_ATAN_LO = np.array([0.0, -1.5490756308295046e-18, -3.1253241424539383e-18, 4.180692268843079e-18, 1.0698755618734451e-17,
                     -1.1010827903001369e-17, -2.4623815582638635e-17, -1.587652227770689e-17, 2.2698777452961687e-17,
                     -2.5462781472855804e-17, -5.4556305485916264e-18, 2.950430737228402e-17, 1.5834785051444286e-17,
                     6.943223671560008e-18, -2.1478388444456983e-17, -2.4256934659182068e-17, 3.061616997868383e-17])
_PI_HI, _PI_LO = 3.141592653589793, 1.2246467991473532e-16
_PIO2_HI, _PIO2_LO = 1.5707963267948966, 6.123233995736766e-17


@intrinsic
def _llvm_fma(typingctx, a, b, c):  # type: ignore[no-untyped-def]
    """LLVM's ``llvm.fma.f64``: one instruction where the target CPU has FMA, else libm's ``fma``."""
    if not all(isinstance(t, types.Float) for t in (a, b, c)):
        return None
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        return builder.fma(*[context.cast(builder, v, t, types.float64) for v, t in zip(args, signature.args)])

    return sig, codegen


@jit(inline=True)
def fma(a, b, c):  # type: ignore[no-untyped-def]
    """``a b + c`` rounded once (IEEE 754 fusedMultiplyAdd): the same bits on every CPU.

    The generated kernels' error-free products are ``p = a*b`` and ``e = fma(a, b, -p)``, for which
    ``p + e == a b`` exactly.  On a CPU with FMA (x86-64 since 2013, every AArch64) that is one
    instruction and the loops vectorise; elsewhere it is libm's ``fma``, which is also correctly
    rounded (glibc emulates it exactly), so only the speed differs.  Dekker's product with
    Veltkamp's split (17 operations) gives the same ``e`` wherever ``a b`` does not underflow; it
    made the double-double kernels compute-bound (``quat_multiply``'s kernel at 10^6 on one AMD
    EPYC core with AVX2: 16.3 ms, 10.9 with FMA).  Called from interpreted Python it goes
    through numba's dispatcher (about 0.2 us), so the interpreted and compiled kernels round alike.

    Parameters
    ----------
    a, b, c : float

    Returns
    -------
    float

    Examples
    --------
    >>> from rotations._trig import fma
    >>> p = 0.1 * 0.1
    >>> fma(0.1, 0.1, -p)  # the rounding error of 0.1 * 0.1
    -8.326672684688674e-19
    """
    return _llvm_fma(float(a), float(b), float(c))  # type: ignore[call-arg]  # numba passes the typing context


@jit(inline=True)
def _two_prod(a, b):  # type: ignore[no-untyped-def]
    """``(p, e)`` with ``p + e = a b`` exactly (where ``a b`` does not underflow)."""
    p = a * b
    return p, fma(a, b, -p)


@jit(inline=True)
def _two_sum(a, b):  # type: ignore[no-untyped-def]
    """``(s, e)`` with ``s + e = a + b`` exactly (Knuth's TwoSum)."""
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


@jit(inline=True)
def atan2_in_range(y, x):  # type: ignore[no-untyped-def]
    """Whether :func:`atan2_reduced` computes ``atan2(y, x)``: ``max(|x|, |y|)`` in ``[ATAN2_MIN, ATAN2_MAX]``."""
    m = max(abs(x), abs(y))
    return (m >= ATAN2_MIN) & (m <= ATAN2_MAX)


@jit(inline=True)
def atan2_reduced(y, x):  # type: ignore[no-untyped-def]
    """``atan2(y, x)`` in arithmetic only, where :func:`atan2_in_range` (else meaningless, finite or not)."""
    ax, ay = abs(x), abs(y)
    swap = ay > ax
    num = ax if swap else ay
    den = ay if swap else ax
    den = den if den > 0 else 1.0  # (out of range) keeps the division below finite
    t = num / den
    p, pe = _two_prod(t, den)
    tl = ((num - p) - pe) / den  # t + tl = num / den to about 2^-106
    k = int(t * 16.0 + 0.5)
    k = min(max(k, 0), 16)  # (out of range: NaN or inf) a valid index
    c = k * 0.0625
    n_hi, n_lo = _two_sum(t - c, tl)  # t - c is exact: c/2 <= t <= 2c, or c = 0
    q = c * t  # c has 5 bits: Dekker's product with c unsplit
    ct = 134217729.0 * t
    th = ct - (ct - t)
    qe = (c * th - q) + c * (t - th)
    d_hi = 1.0 + q  # q <= 1: exact Fast2Sum
    d_lo = ((1.0 - d_hi) + q) + (qe + c * tl)
    z = n_hi / d_hi
    zp, zpe = _two_prod(z, d_hi)
    z_lo = ((((n_hi - zp) - zpe) + n_lo) - z * d_lo) / d_hi  # z + z_lo = (t - c) / (1 + c t) to about 2^-104
    z2 = z * z
    tail = z * z2 * (-1.0 / 3.0 + z2 * (0.2 + z2 * (-1.0 / 7.0 + z2 * (1.0 / 9.0 + z2 * (-1.0 / 11.0 + z2 * (1.0 / 13.0))))))
    a_hi, a_e = _two_sum(_ATAN_HI[k], z)
    a_lo = a_e + (_ATAN_LO[k] + (z_lo + tail))  # atan t = a_hi + a_lo
    negx = math.copysign(1.0, x) < 0.0
    sign = -1.0 if swap != negx else 1.0
    base_hi = _PIO2_HI if swap else (_PI_HI if negx else 0.0)
    base_lo = _PIO2_LO if swap else (_PI_LO if negx else 0.0)
    s, e = _two_sum(base_hi, sign * a_hi)
    return math.copysign(s + (e + (base_lo + sign * a_lo)), y)


@jit
def atan2(y, x):  # type: ignore[no-untyped-def]
    """``atan2(y, x)`` for every pair of floats: :func:`atan2_reduced` where :func:`atan2_in_range`,
    else :func:`math.atan2`.

    Examples
    --------
    >>> atan2(1.0, -1.0) == 3 * math.pi / 4, atan2(-0.0, -1.0)
    (True, -3.141592653589793)
    """
    return atan2_reduced(y, x) if atan2_in_range(y, x) else math.atan2(y, x)


@jit
def atan(x):  # type: ignore[no-untyped-def]
    """``atan(x)`` for every float: ``atan2(x, 1)`` by :func:`atan2_reduced` where in range, else :func:`math.atan`.

    Examples
    --------
    >>> atan(1.0) == math.pi / 4, atan(-0.0)
    (True, -0.0)
    """
    return atan2_reduced(x, 1.0) if atan2_in_range(x, 1.0) else math.atan(x)
