# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/jacobians.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): b3dc846ae11610bedf9249838e37cf6bef5d599064679a6df56d534bee106e4f
# sha256 of this file without this line: b505e56b9b71de2c57f1596f4e8d5e22e126562ca7d9a016b168af2c837c0942
"""Generated kernels: left_jacobian, right_jacobian, left_jacobian_inv, right_jacobian_inv, euler_rates_matrix."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, NormBelow, Signature, screen_one

BLOCK = 512


@jit
def left_jacobian(w, J, atol=ATOL):
    """J_l = I + a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1).

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs J (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.jacobians.left_jacobian_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    J_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+150) & (abs(w_b[1, j]) < 1e+150) & (abs(w_b[2, j]) < 1e+150))
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_e = _trig.fma(w0, w0, -n0_p)
            n1_p = w1*w1
            n1_e = _trig.fma(w1, w1, -n1_p)
            n2_p = w2*w2
            n2_e = _trig.fma(w2, w2, -n2_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2 = ns1_s
            cross_b[0, j] = t2
            _c1 = (t2 < 1/100000000)
            t2_g_then = 1
            t2_lg_then = 0
            t2_g_else = ns1_s
            t2_lg_else = n_lo
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            t_r = math.sqrt(t2_g)
            cross_b[1, j] = t_r
            tq_p = t_r*t_r
            tq_e = _trig.fma(t_r, t_r, -tq_p)
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            cross_b[2, j] = t_rl
            h = (1/2)*t_r
            cross_b[3, j] = h
            h_lo = (1/2)*t_rl
            cross_b[4, j] = h_lo
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            s0, c0 = _trig.sincos_reduced(h)
            cross_b[5, j] = s0
            cross_b[6, j] = c0
            s_lo, c_lo = _trig.sincos_reduced(h_lo)
            cross_b[7, j] = s_lo
            cross_b[8, j] = c_lo
        n_redo = 0
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h) <= _trig.LIMIT) & (abs(h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            if not (abs(h) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(h)
                cross_b[6, j] = math.cos(h)
            if not (abs(h_lo) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_lo)
                cross_b[8, j] = math.cos(h_lo)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = cross_b[0, j]
            t_r = cross_b[1, j]
            t_rl = cross_b[2, j]
            s0 = cross_b[5, j]
            c0 = cross_b[6, j]
            s_lo = cross_b[7, j]
            c_lo = cross_b[8, j]
            s1 = _trig.fma(s0, c_lo, c0*s_lo)
            c1 = _trig.fma(c0, c_lo, -s0*s_lo)
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (s1 - s1*t_rl/t_r)/t_r
            C_else = c1
            K = K_then if _c2 else K_else
            C = C_then if _c2 else C_else
            a = 2*K*K
            _c3 = (t2 < 1)
            t2_t = t2 if _c3 else 0
            t2_e = 1 if _c3 else t2
            b_then = t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*((1/121645100408832000)*t2_t - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            b_else = (-2*C*K + 1)/t2_e
            b = b_then if _c3 else b_else
            _2 = w1*w1
            _3 = w2*w2
            _4 = a*w2
            _5 = a*w1
            _6 = b*w0
            _7 = w0*w0
            _8 = a*w0
            J_b[0, j] = b*(-_2 - _3) + 1
            J_b[1, j] = -_4 + b*w0*w1
            J_b[2, j] = _5 + _6*w2
            J_b[3, j] = _4 + _6*w1
            J_b[4, j] = b*(-_3 - _7) + 1
            J_b[5, j] = -_8 + b*w1*w2
            J_b[6, j] = -_5 + b*w0*w2
            J_b[7, j] = _8 + b*w1*w2
            J_b[8, j] = b*(-_2 - _7) + 1
        for j in range(block):
            i = lo + j
            for col in range(9):
                J[i, col] = J_b[col, j]
    return bad


def left_jacobian_scalar(w0, w1, w2):
    """J_l = I + a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1). Single-input path (floats in, one tuple of floats per output)."""
    n0_p = w0*w0
    n0_e = _trig.fma(w0, w0, -n0_p)
    n1_p = w1*w1
    n1_e = _trig.fma(w1, w1, -n1_p)
    n2_p = w2*w2
    n2_e = _trig.fma(w2, w2, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    t2 = ns1_s
    if (t2 < 1/100000000):
        t2_g = 1
        t2_lg = 0
    else:
        t2_g = ns1_s
        t2_lg = n_lo
    t_r = math.sqrt(t2_g)
    tq_p = t_r*t_r
    tq_e = _trig.fma(t_r, t_r, -tq_p)
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s_lo = _trig.sin(h_lo)
    c_lo = _trig.cos(h_lo)
    s1 = _trig.fma(s0, c_lo, c0*s_lo)
    c1 = _trig.fma(c0, c_lo, -s0*s_lo)
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (s1 - s1*t_rl/t_r)/t_r
        C = c1
    a = 2*K*K
    if (t2 < 1):
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*((1/121645100408832000)*t2 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
    else:
        b = (-2*C*K + 1)/t2
    _2 = w1*w1
    _3 = w2*w2
    _4 = a*w2
    _5 = a*w1
    _6 = b*w0
    _7 = w0*w0
    _8 = a*w0
    return (b*(-_2 - _3) + 1, -_4 + b*w0*w1, _5 + _6*w2, _4 + _6*w1, b*(-_3 - _7) + 1, -_8 + b*w1*w2, -_5 + b*w0*w2, _8 + b*w1*w2, b*(-_2 - _7) + 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
left_jacobian_scalar_jit = jit(left_jacobian_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_left_jacobian_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def left_jacobian_single(w, atol, J):
    """J_l = I + a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1).

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs J (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _left_jacobian_plan[0], atol)):
        return False
    res = left_jacobian_scalar_jit(w[0], w[1], w[2])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[1, 0] = res[0][3]
    J[1, 1] = res[0][4]
    J[1, 2] = res[0][5]
    J[2, 0] = res[0][6]
    J[2, 1] = res[0][7]
    J[2, 2] = res[0][8]
    return True



@jit
def right_jacobian(w, J, atol=ATOL):
    """J_r = I - a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1).

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs J (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.jacobians.right_jacobian_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    J_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+150) & (abs(w_b[1, j]) < 1e+150) & (abs(w_b[2, j]) < 1e+150))
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_e = _trig.fma(w0, w0, -n0_p)
            n1_p = w1*w1
            n1_e = _trig.fma(w1, w1, -n1_p)
            n2_p = w2*w2
            n2_e = _trig.fma(w2, w2, -n2_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2 = ns1_s
            cross_b[0, j] = t2
            _c1 = (t2 < 1/100000000)
            t2_g_then = 1
            t2_lg_then = 0
            t2_g_else = ns1_s
            t2_lg_else = n_lo
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            t_r = math.sqrt(t2_g)
            cross_b[1, j] = t_r
            tq_p = t_r*t_r
            tq_e = _trig.fma(t_r, t_r, -tq_p)
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            cross_b[2, j] = t_rl
            h = (1/2)*t_r
            cross_b[3, j] = h
            h_lo = (1/2)*t_rl
            cross_b[4, j] = h_lo
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            s0, c0 = _trig.sincos_reduced(h)
            cross_b[5, j] = s0
            cross_b[6, j] = c0
            s_lo, c_lo = _trig.sincos_reduced(h_lo)
            cross_b[7, j] = s_lo
            cross_b[8, j] = c_lo
        n_redo = 0
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h) <= _trig.LIMIT) & (abs(h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            if not (abs(h) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(h)
                cross_b[6, j] = math.cos(h)
            if not (abs(h_lo) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_lo)
                cross_b[8, j] = math.cos(h_lo)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = cross_b[0, j]
            t_r = cross_b[1, j]
            t_rl = cross_b[2, j]
            s0 = cross_b[5, j]
            c0 = cross_b[6, j]
            s_lo = cross_b[7, j]
            c_lo = cross_b[8, j]
            s1 = _trig.fma(s0, c_lo, c0*s_lo)
            c1 = _trig.fma(c0, c_lo, -s0*s_lo)
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (s1 - s1*t_rl/t_r)/t_r
            C_else = c1
            K = K_then if _c2 else K_else
            C = C_then if _c2 else C_else
            a = 2*K*K
            _c3 = (t2 < 1)
            t2_t = t2 if _c3 else 0
            t2_e = 1 if _c3 else t2
            b_then = t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*((1/121645100408832000)*t2_t - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            b_else = (-2*C*K + 1)/t2_e
            b = b_then if _c3 else b_else
            _2 = w1*w1
            _3 = w2*w2
            _4 = a*w2
            _5 = b*w0
            _6 = a*w1
            _7 = w0*w0
            _8 = a*w0
            J_b[0, j] = b*(-_2 - _3) + 1
            J_b[1, j] = _4 + _5*w1
            J_b[2, j] = -_6 + b*w0*w2
            J_b[3, j] = -_4 + b*w0*w1
            J_b[4, j] = b*(-_3 - _7) + 1
            J_b[5, j] = _8 + b*w1*w2
            J_b[6, j] = _5*w2 + _6
            J_b[7, j] = -_8 + b*w1*w2
            J_b[8, j] = b*(-_2 - _7) + 1
        for j in range(block):
            i = lo + j
            for col in range(9):
                J[i, col] = J_b[col, j]
    return bad


def right_jacobian_scalar(w0, w1, w2):
    """J_r = I - a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1). Single-input path (floats in, one tuple of floats per output)."""
    n0_p = w0*w0
    n0_e = _trig.fma(w0, w0, -n0_p)
    n1_p = w1*w1
    n1_e = _trig.fma(w1, w1, -n1_p)
    n2_p = w2*w2
    n2_e = _trig.fma(w2, w2, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    t2 = ns1_s
    if (t2 < 1/100000000):
        t2_g = 1
        t2_lg = 0
    else:
        t2_g = ns1_s
        t2_lg = n_lo
    t_r = math.sqrt(t2_g)
    tq_p = t_r*t_r
    tq_e = _trig.fma(t_r, t_r, -tq_p)
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s_lo = _trig.sin(h_lo)
    c_lo = _trig.cos(h_lo)
    s1 = _trig.fma(s0, c_lo, c0*s_lo)
    c1 = _trig.fma(c0, c_lo, -s0*s_lo)
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (s1 - s1*t_rl/t_r)/t_r
        C = c1
    a = 2*K*K
    if (t2 < 1):
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*((1/121645100408832000)*t2 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
    else:
        b = (-2*C*K + 1)/t2
    _2 = w1*w1
    _3 = w2*w2
    _4 = a*w2
    _5 = b*w0
    _6 = a*w1
    _7 = w0*w0
    _8 = a*w0
    return (b*(-_2 - _3) + 1, _4 + _5*w1, -_6 + b*w0*w2, -_4 + b*w0*w1, b*(-_3 - _7) + 1, _8 + b*w1*w2, _5*w2 + _6, -_8 + b*w1*w2, b*(-_2 - _7) + 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
right_jacobian_scalar_jit = jit(right_jacobian_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_right_jacobian_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def right_jacobian_single(w, atol, J):
    """J_r = I - a S + b S^2, a = (1 - cos t)/t^2 = 2 K^2 with exp_map's K = sin(t/2)/t, b = (t - sin t)/t^3 = (1 - 2 K cos(t/2))/t^2 (Taylor below t^2 = 1).

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs J (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _right_jacobian_plan[0], atol)):
        return False
    res = right_jacobian_scalar_jit(w[0], w[1], w[2])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[1, 0] = res[0][3]
    J[1, 1] = res[0][4]
    J[1, 2] = res[0][5]
    J[2, 0] = res[0][6]
    J[2, 1] = res[0][7]
    J[2, 2] = res[0][8]
    return True



@jit
def left_jacobian_inv(w, J, atol=ATOL):
    """J_l^-1 = I - S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs J (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite, NormBelow; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.jacobians.left_jacobian_inv_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    J_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+150) & (abs(w_b[1, j]) < 1e+150) & (abs(w_b[2, j]) < 1e+150) & (w_b[0, j]*w_b[0, j] + w_b[1, j]*w_b[1, j] + w_b[2, j]*w_b[2, j] < 39.47841760435743))
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_e = _trig.fma(w0, w0, -n0_p)
            n1_p = w1*w1
            n1_e = _trig.fma(w1, w1, -n1_p)
            n2_p = w2*w2
            n2_e = _trig.fma(w2, w2, -n2_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2 = ns1_s
            cross_b[0, j] = t2
            _c1 = (t2 < 1/100000000)
            t2_g_then = 1
            t2_lg_then = 0
            t2_g_else = ns1_s
            t2_lg_else = n_lo
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            t_r = math.sqrt(t2_g)
            cross_b[1, j] = t_r
            tq_p = t_r*t_r
            tq_e = _trig.fma(t_r, t_r, -tq_p)
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            cross_b[2, j] = t_rl
            h = (1/2)*t_r
            cross_b[3, j] = h
            h_lo = (1/2)*t_rl
            cross_b[4, j] = h_lo
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            s0, c0 = _trig.sincos_reduced(h)
            cross_b[5, j] = s0
            cross_b[6, j] = c0
            s_lo, c_lo = _trig.sincos_reduced(h_lo)
            cross_b[7, j] = s_lo
            cross_b[8, j] = c_lo
        n_redo = 0
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h) <= _trig.LIMIT) & (abs(h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            if not (abs(h) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(h)
                cross_b[6, j] = math.cos(h)
            if not (abs(h_lo) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_lo)
                cross_b[8, j] = math.cos(h_lo)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = cross_b[0, j]
            t_r = cross_b[1, j]
            t_rl = cross_b[2, j]
            s0 = cross_b[5, j]
            c0 = cross_b[6, j]
            s_lo = cross_b[7, j]
            c_lo = cross_b[8, j]
            s1 = _trig.fma(s0, c_lo, c0*s_lo)
            c1 = _trig.fma(c0, c_lo, -s0*s_lo)
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (s1 - s1*t_rl/t_r)/t_r
            C_else = c1
            K = K_then if _c2 else K_else
            C = C_then if _c2 else C_else
            _c3 = (t2 < 1)
            t2_t = t2 if _c3 else 0
            t2_e = 1 if _c3 else t2
            c_then = t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*((77683/14101100039391805440000)*t2_t + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
            c_else = (1/2)*(-C + 2*K)/(K*t2_e)
            c = c_then if _c3 else c_else
            _2 = w1*w1
            _3 = w2*w2
            _4 = (1/2)*w2
            _5 = c*w0
            _6 = _5*w1
            _7 = (1/2)*w1
            _8 = _5*w2
            _9 = w0*w0
            _10 = (1/2)*w0
            _11 = c*w1*w2
            J_b[0, j] = c*(-_2 - _3) + 1
            J_b[1, j] = _4 + _6
            J_b[2, j] = -_7 + _8
            J_b[3, j] = -_4 + _6
            J_b[4, j] = c*(-_3 - _9) + 1
            J_b[5, j] = _10 + _11
            J_b[6, j] = _7 + _8
            J_b[7, j] = -_10 + _11
            J_b[8, j] = c*(-_2 - _9) + 1
        for j in range(block):
            i = lo + j
            for col in range(9):
                J[i, col] = J_b[col, j]
    return bad


def left_jacobian_inv_scalar(w0, w1, w2):
    """J_l^-1 = I - S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi. Single-input path (floats in, one tuple of floats per output)."""
    n0_p = w0*w0
    n0_e = _trig.fma(w0, w0, -n0_p)
    n1_p = w1*w1
    n1_e = _trig.fma(w1, w1, -n1_p)
    n2_p = w2*w2
    n2_e = _trig.fma(w2, w2, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    t2 = ns1_s
    if (t2 < 1/100000000):
        t2_g = 1
        t2_lg = 0
    else:
        t2_g = ns1_s
        t2_lg = n_lo
    t_r = math.sqrt(t2_g)
    tq_p = t_r*t_r
    tq_e = _trig.fma(t_r, t_r, -tq_p)
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s_lo = _trig.sin(h_lo)
    c_lo = _trig.cos(h_lo)
    s1 = _trig.fma(s0, c_lo, c0*s_lo)
    c1 = _trig.fma(c0, c_lo, -s0*s_lo)
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (s1 - s1*t_rl/t_r)/t_r
        C = c1
    if (t2 < 1):
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*((77683/14101100039391805440000)*t2 + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    else:
        c = (1/2)*(-C + 2*K)/(K*t2)
    _2 = w1*w1
    _3 = w2*w2
    _4 = (1/2)*w2
    _5 = c*w0
    _6 = _5*w1
    _7 = (1/2)*w1
    _8 = _5*w2
    _9 = w0*w0
    _10 = (1/2)*w0
    _11 = c*w1*w2
    return (c*(-_2 - _3) + 1, _4 + _6, -_7 + _8, -_4 + _6, c*(-_3 - _9) + 1, _10 + _11, _7 + _8, -_10 + _11, c*(-_2 - _9) + 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
left_jacobian_inv_scalar_jit = jit(left_jacobian_inv_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_left_jacobian_inv_plan = ((np.array([0, 3], np.int64), np.array([1e+150, 39.47841760435743], np.float64)),)


@jit
def left_jacobian_inv_single(w, atol, J):
    """J_l^-1 = I - S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi.

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs J (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _left_jacobian_inv_plan[0], atol)):
        return False
    res = left_jacobian_inv_scalar_jit(w[0], w[1], w[2])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[1, 0] = res[0][3]
    J[1, 1] = res[0][4]
    J[1, 2] = res[0][5]
    J[2, 0] = res[0][6]
    J[2, 1] = res[0][7]
    J[2, 2] = res[0][8]
    return True



@jit
def right_jacobian_inv(w, J, atol=ATOL):
    """J_r^-1 = I + S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs J (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite, NormBelow; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.jacobians.right_jacobian_inv_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    J_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+150) & (abs(w_b[1, j]) < 1e+150) & (abs(w_b[2, j]) < 1e+150) & (w_b[0, j]*w_b[0, j] + w_b[1, j]*w_b[1, j] + w_b[2, j]*w_b[2, j] < 39.47841760435743))
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_e = _trig.fma(w0, w0, -n0_p)
            n1_p = w1*w1
            n1_e = _trig.fma(w1, w1, -n1_p)
            n2_p = w2*w2
            n2_e = _trig.fma(w2, w2, -n2_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2 = ns1_s
            cross_b[0, j] = t2
            _c1 = (t2 < 1/100000000)
            t2_g_then = 1
            t2_lg_then = 0
            t2_g_else = ns1_s
            t2_lg_else = n_lo
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            t_r = math.sqrt(t2_g)
            cross_b[1, j] = t_r
            tq_p = t_r*t_r
            tq_e = _trig.fma(t_r, t_r, -tq_p)
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            cross_b[2, j] = t_rl
            h = (1/2)*t_r
            cross_b[3, j] = h
            h_lo = (1/2)*t_rl
            cross_b[4, j] = h_lo
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            s0, c0 = _trig.sincos_reduced(h)
            cross_b[5, j] = s0
            cross_b[6, j] = c0
            s_lo, c_lo = _trig.sincos_reduced(h_lo)
            cross_b[7, j] = s_lo
            cross_b[8, j] = c_lo
        n_redo = 0
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h) <= _trig.LIMIT) & (abs(h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            if not (abs(h) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(h)
                cross_b[6, j] = math.cos(h)
            if not (abs(h_lo) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_lo)
                cross_b[8, j] = math.cos(h_lo)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = cross_b[0, j]
            t_r = cross_b[1, j]
            t_rl = cross_b[2, j]
            s0 = cross_b[5, j]
            c0 = cross_b[6, j]
            s_lo = cross_b[7, j]
            c_lo = cross_b[8, j]
            s1 = _trig.fma(s0, c_lo, c0*s_lo)
            c1 = _trig.fma(c0, c_lo, -s0*s_lo)
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (s1 - s1*t_rl/t_r)/t_r
            C_else = c1
            K = K_then if _c2 else K_else
            C = C_then if _c2 else C_else
            _c3 = (t2 < 1)
            t2_t = t2 if _c3 else 0
            t2_e = 1 if _c3 else t2
            c_then = t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*((77683/14101100039391805440000)*t2_t + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
            c_else = (1/2)*(-C + 2*K)/(K*t2_e)
            c = c_then if _c3 else c_else
            _2 = w1*w1
            _3 = w2*w2
            _4 = (1/2)*w2
            _5 = c*w0
            _6 = _5*w1
            _7 = (1/2)*w1
            _8 = _5*w2
            _9 = w0*w0
            _10 = (1/2)*w0
            _11 = c*w1*w2
            J_b[0, j] = c*(-_2 - _3) + 1
            J_b[1, j] = -_4 + _6
            J_b[2, j] = _7 + _8
            J_b[3, j] = _4 + _6
            J_b[4, j] = c*(-_3 - _9) + 1
            J_b[5, j] = -_10 + _11
            J_b[6, j] = -_7 + _8
            J_b[7, j] = _10 + _11
            J_b[8, j] = c*(-_2 - _9) + 1
        for j in range(block):
            i = lo + j
            for col in range(9):
                J[i, col] = J_b[col, j]
    return bad


def right_jacobian_inv_scalar(w0, w1, w2):
    """J_r^-1 = I + S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi. Single-input path (floats in, one tuple of floats per output)."""
    n0_p = w0*w0
    n0_e = _trig.fma(w0, w0, -n0_p)
    n1_p = w1*w1
    n1_e = _trig.fma(w1, w1, -n1_p)
    n2_p = w2*w2
    n2_e = _trig.fma(w2, w2, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    t2 = ns1_s
    if (t2 < 1/100000000):
        t2_g = 1
        t2_lg = 0
    else:
        t2_g = ns1_s
        t2_lg = n_lo
    t_r = math.sqrt(t2_g)
    tq_p = t_r*t_r
    tq_e = _trig.fma(t_r, t_r, -tq_p)
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s_lo = _trig.sin(h_lo)
    c_lo = _trig.cos(h_lo)
    s1 = _trig.fma(s0, c_lo, c0*s_lo)
    c1 = _trig.fma(c0, c_lo, -s0*s_lo)
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (s1 - s1*t_rl/t_r)/t_r
        C = c1
    if (t2 < 1):
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*((77683/14101100039391805440000)*t2 + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    else:
        c = (1/2)*(-C + 2*K)/(K*t2)
    _2 = w1*w1
    _3 = w2*w2
    _4 = (1/2)*w2
    _5 = c*w0
    _6 = _5*w1
    _7 = (1/2)*w1
    _8 = _5*w2
    _9 = w0*w0
    _10 = (1/2)*w0
    _11 = c*w1*w2
    return (c*(-_2 - _3) + 1, -_4 + _6, _7 + _8, _4 + _6, c*(-_3 - _9) + 1, -_10 + _11, -_7 + _8, _10 + _11, c*(-_2 - _9) + 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
right_jacobian_inv_scalar_jit = jit(right_jacobian_inv_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_right_jacobian_inv_plan = ((np.array([0, 3], np.int64), np.array([1e+150, 39.47841760435743], np.float64)),)


@jit
def right_jacobian_inv_single(w, atol, J):
    """J_r^-1 = I + S/2 + c S^2, c = (1 - (t/2) cot(t/2))/t^2 = (2K - cos(t/2))/(2K t^2) with exp_map's K = sin(t/2)/t (Taylor below t^2 = 1); |w| < 2 pi.

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs J (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _right_jacobian_inv_plan[0], atol)):
        return False
    res = right_jacobian_inv_scalar_jit(w[0], w[1], w[2])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[1, 0] = res[0][3]
    J[1, 1] = res[0][4]
    J[1, 2] = res[0][5]
    J[2, 0] = res[0][6]
    J[2, 1] = res[0][7]
    J[2, 2] = res[0][8]
    return True



@jit
def euler_rates_matrix(angles, E, atol=ATOL):
    """E with w = E (alpha', beta', gamma') for R = Rz(gamma) Ry(beta) Rx(alpha), [w]x = R' R^T; det E = cos(beta).

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs E (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.jacobians.euler_rates_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    E_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((4, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            bad += not ((abs(angles_b[0, j]) < 1e+150) & (abs(angles_b[1, j]) < 1e+150) & (abs(angles_b[2, j]) < 1e+150))
        for j in range(block):
            E_b[2, j] = 0
            E_b[5, j] = 0
            E_b[7, j] = 0
            E_b[8, j] = 1
        for j in range(block):
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _f4, _1 = _trig.sincos_reduced(beta)
            cross_b[0, j] = _1
            _3, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            cross_b[2, j] = _3
            cross_b[3, j] = _f4
        n_redo = 0
        for j in range(block):
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(beta) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(beta)
                cross_b[0, j] = math.cos(beta)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _f4 = cross_b[3, j]
            E_b[0, j] = _1*_2
            E_b[1, j] = -_3
            E_b[3, j] = _1*_3
            E_b[4, j] = _2
            E_b[6, j] = -_f4
        for j in range(block):
            i = lo + j
            for col in range(9):
                E[i, col] = E_b[col, j]
    return bad


def euler_rates_matrix_scalar(alpha, beta, gamma):
    """E with w = E (alpha', beta', gamma') for R = Rz(gamma) Ry(beta) Rx(alpha), [w]x = R' R^T; det E = cos(beta). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(beta)
    _2 = _trig.cos(gamma)
    _3 = _trig.sin(gamma)
    return (_1*_2, -_3, 0, _1*_3, _2, 0, -_trig.sin(beta), 0, 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_rates_matrix_scalar_jit = jit(euler_rates_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_rates_matrix_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_rates_matrix_single(angles, atol, E):
    """E with w = E (alpha', beta', gamma') for R = Rz(gamma) Ry(beta) Rx(alpha), [w]x = R' R^T; det E = cos(beta).

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs E (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_rates_matrix_plan[0], atol)):
        return False
    res = euler_rates_matrix_scalar_jit(angles[0], angles[1], angles[2])
    E[0, 0] = res[0][0]
    E[0, 1] = res[0][1]
    E[0, 2] = res[0][2]
    E[1, 0] = res[0][3]
    E[1, 1] = res[0][4]
    E[1, 2] = res[0][5]
    E[2, 0] = res[0][6]
    E[2, 1] = res[0][7]
    E[2, 2] = res[0][8]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'left_jacobian': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('J', (3, 3)),)),
    'right_jacobian': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('J', (3, 3)),)),
    'left_jacobian_inv': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150), NormBelow(6.283185307179586))),), outputs=(('J', (3, 3)),)),
    'right_jacobian_inv': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150), NormBelow(6.283185307179586))),), outputs=(('J', (3, 3)),)),
    'euler_rates_matrix': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('E', (3, 3)),)),
}
