"""Sine and cosine in plain arithmetic: the same bits on every CPU, and loops over them vectorise.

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
def _reduce(x):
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
def _kernels(y0, y1):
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
def sincos_reduced(x):
    """``(sin x, cos x)`` for ``|x| <= LIMIT`` in arithmetic only (0 beyond: see the module docstring)."""
    q, y0, y1 = _reduce(x)
    s, c = _kernels(y0, y1)
    odd = abs(q) == 1.0  # x = n pi/2 + y: n odd swaps sine and cosine
    vs = c if odd else s
    vc = s if odd else c
    return (-vs if (q < 0.0 or q > 1.5) else vs), (-vc if (q > 0.5 or q < -1.5) else vc)


@jit
def sin(x):
    """``sin(x)`` for every float: :func:`sincos_reduced` within :data:`LIMIT`, else :func:`math.sin`.

    Examples
    --------
    >>> sin(-0.0), sin(math.pi / 6)
    (-0.0, 0.49999999999999994)
    """
    return sincos_reduced(x)[0] if abs(x) <= LIMIT else math.sin(x)


@jit
def cos(x):
    """``cos(x)`` for every float: :func:`sincos_reduced` within :data:`LIMIT`, else :func:`math.cos`.

    Examples
    --------
    >>> cos(0.0), cos(math.pi / 3)
    (1.0, 0.5000000000000001)
    """
    return sincos_reduced(x)[1] if abs(x) <= LIMIT else math.cos(x)
