# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/se3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): 05753e96d4429a033d58564b61f53996394c7b81954ca382f73c1c441757532d
# sha256 of this file without this line: 8b82cc5908fab44a130e83b3c244d48199b03deb31cb07ab040aff3f80e6c320
"""Generated kernels: se3_hat, se3_exp, se3_log_rt, se3_adjoint_rt, se3_left_jacobian, se3_right_jacobian, se3_left_jacobian_inv, se3_right_jacobian_inv."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, Signature
from .so3 import rotation_residual_scalar_jit

BLOCK = 512


@jit
def se3_hat(xi, X, atol=ATOL):
    """[[hat(w), v], [0, 0]] for the twist xi = (w, v).

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs X (n, 16), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.hat_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(xi[i, 0]) < math.inf) & (abs(xi[i, 1]) < math.inf) & (abs(xi[i, 2]) < math.inf) & (abs(xi[i, 3]) < math.inf) & (abs(xi[i, 4]) < math.inf) & (abs(xi[i, 5]) < math.inf))
        w0 = xi[i, 0]
        w1 = xi[i, 1]
        w2 = xi[i, 2]
        vx = xi[i, 3]
        vy = xi[i, 4]
        vz = xi[i, 5]
        X[i, 0] = 0
        X[i, 1] = -w2
        X[i, 2] = w1
        X[i, 3] = vx
        X[i, 4] = w2
        X[i, 5] = 0
        X[i, 6] = -w0
        X[i, 7] = vy
        X[i, 8] = -w1
        X[i, 9] = w0
        X[i, 10] = 0
        X[i, 11] = vz
        X[i, 12] = 0
        X[i, 13] = 0
        X[i, 14] = 0
        X[i, 15] = 0
    return bad


def se3_hat_scalar(w0, w1, w2, vx, vy, vz):
    """[[hat(w), v], [0, 0]] for the twist xi = (w, v). Single-input path (floats in, one tuple of floats per output)."""
    return (0, -w2, w1, vx, w2, 0, -w0, vy, -w1, w0, 0, vz, 0, 0, 0, 0),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_hat_scalar_jit = jit(se3_hat_scalar)


@jit
def se3_hat_single(xi, atol, X):
    """[[hat(w), v], [0, 0]] for the twist xi = (w, v).

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs X (4, 4), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < math.inf) & (abs(xi[1]) < math.inf) & (abs(xi[2]) < math.inf) & (abs(xi[3]) < math.inf) & (abs(xi[4]) < math.inf) & (abs(xi[5]) < math.inf)):
        return False
    res = se3_hat_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    X[0, 0] = res[0][0]
    X[0, 1] = res[0][1]
    X[0, 2] = res[0][2]
    X[0, 3] = res[0][3]
    X[1, 0] = res[0][4]
    X[1, 1] = res[0][5]
    X[1, 2] = res[0][6]
    X[1, 3] = res[0][7]
    X[2, 0] = res[0][8]
    X[2, 1] = res[0][9]
    X[2, 2] = res[0][10]
    X[2, 3] = res[0][11]
    X[3, 0] = res[0][12]
    X[3, 1] = res[0][13]
    X[3, 2] = res[0][14]
    X[3, 3] = res[0][15]
    return True



@jit
def se3_exp(xi, T, atol=ATOL):
    """[[R, t], [0, 1]]: R = exp_map(w) (its half-angle quaternion), t = J_l(w) v = (sin t/t) v + a w x v + b (w.v) w with left_jacobian's a, b.

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs T (n, 16), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.exp_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    xi_b = np.empty((6, BLOCK + 8))
    T_b = np.empty((16, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi_b[col, j] = xi[i, col]
        for j in range(block):
            bad += not ((abs(xi_b[0, j]) < 1e+16) & (abs(xi_b[1, j]) < 1e+16) & (abs(xi_b[2, j]) < 1e+16) & (abs(xi_b[3, j]) < 1e+16) & (abs(xi_b[4, j]) < 1e+16) & (abs(xi_b[5, j]) < 1e+16))
        for j in range(block):
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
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
            T_b[12, j] = 0
            T_b[13, j] = 0
            T_b[14, j] = 0
            T_b[15, j] = 1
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
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
            vx = xi_b[3, j]
            vy = xi_b[4, j]
            vz = xi_b[5, j]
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
            x0 = K*w0
            x1 = K*w1
            x2 = K*w2
            xx0 = x0*x0
            xx1 = x1*x1
            xx2 = x2*x2
            cc = C*C
            d0_1 = xx0 - xx1
            d0_2 = d0_1 - xx2
            d0_3 = cc + d0_2
            d1_1 = xx1 - xx2
            d1_2 = d1_1 - xx0
            d1_3 = cc + d1_2
            d2_1 = -xx0 + xx2
            d2_2 = d2_1 - xx1
            d2_3 = cc + d2_2
            a = 2*K*K
            _c3 = (t2 < 1)
            t2_t = t2 if _c3 else 0
            t2_e = 1 if _c3 else t2
            b_then = t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*(t2_t*((1/121645100408832000)*t2_t - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            b_else = (-2*C*K + 1)/t2_e
            b = b_then if _c3 else b_else
            sinc = 2*C*K
            wv0 = -vy*w2 + vz*w1
            wv1 = vx*w2 - vz*w0
            wv2 = -vx*w1 + vy*w0
            dwv = vx*w0 + vy*w1 + vz*w2
            _2 = 2*C
            _3 = _2*x2
            _4 = _2*x1
            _5 = 2*x0
            _6 = b*dwv
            _7 = _2*x0
            T_b[0, j] = d0_3
            T_b[1, j] = -_3 + 2*x0*x1
            T_b[2, j] = _4 + _5*x2
            T_b[3, j] = _6*w0 + a*wv0 + sinc*vx
            T_b[4, j] = _3 + _5*x1
            T_b[5, j] = d1_3
            T_b[6, j] = -_7 + 2*x1*x2
            T_b[7, j] = _6*w1 + a*wv1 + sinc*vy
            T_b[8, j] = -_4 + 2*x0*x2
            T_b[9, j] = _7 + 2*x1*x2
            T_b[10, j] = d2_3
            T_b[11, j] = _6*w2 + a*wv2 + sinc*vz
        for j in range(block):
            i = lo + j
            for col in range(16):
                T[i, col] = T_b[col, j]
    return bad


def se3_exp_scalar(w0, w1, w2, vx, vy, vz):
    """[[R, t], [0, 1]]: R = exp_map(w) (its half-angle quaternion), t = J_l(w) v = (sin t/t) v + a w x v + b (w.v) w with left_jacobian's a, b. Single-input path (floats in, one tuple of floats per output)."""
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
    x0 = K*w0
    x1 = K*w1
    x2 = K*w2
    xx0 = x0*x0
    xx1 = x1*x1
    xx2 = x2*x2
    cc = C*C
    d0_1 = xx0 - xx1
    d0_2 = d0_1 - xx2
    d0_3 = cc + d0_2
    d1_1 = xx1 - xx2
    d1_2 = d1_1 - xx0
    d1_3 = cc + d1_2
    d2_1 = -xx0 + xx2
    d2_2 = d2_1 - xx1
    d2_3 = cc + d2_2
    a = 2*K*K
    if (t2 < 1):
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*((1/121645100408832000)*t2 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
    else:
        b = (-2*C*K + 1)/t2
    sinc = 2*C*K
    wv0 = -vy*w2 + vz*w1
    wv1 = vx*w2 - vz*w0
    wv2 = -vx*w1 + vy*w0
    dwv = vx*w0 + vy*w1 + vz*w2
    _2 = 2*C
    _3 = _2*x2
    _4 = _2*x1
    _5 = 2*x0
    _6 = b*dwv
    _7 = _2*x0
    return (d0_3, -_3 + 2*x0*x1, _4 + _5*x2, _6*w0 + a*wv0 + sinc*vx, _3 + _5*x1, d1_3, -_7 + 2*x1*x2, _6*w1 + a*wv1 + sinc*vy, -_4 + 2*x0*x2, _7 + 2*x1*x2, d2_3, _6*w2 + a*wv2 + sinc*vz, 0, 0, 0, 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_exp_scalar_jit = jit(se3_exp_scalar)


@jit
def se3_exp_single(xi, atol, T):
    """[[R, t], [0, 1]]: R = exp_map(w) (its half-angle quaternion), t = J_l(w) v = (sin t/t) v + a w x v + b (w.v) w with left_jacobian's a, b.

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs T (4, 4), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < 1e+16) & (abs(xi[1]) < 1e+16) & (abs(xi[2]) < 1e+16) & (abs(xi[3]) < 1e+16) & (abs(xi[4]) < 1e+16) & (abs(xi[5]) < 1e+16)):
        return False
    res = se3_exp_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    T[0, 0] = res[0][0]
    T[0, 1] = res[0][1]
    T[0, 2] = res[0][2]
    T[0, 3] = res[0][3]
    T[1, 0] = res[0][4]
    T[1, 1] = res[0][5]
    T[1, 2] = res[0][6]
    T[1, 3] = res[0][7]
    T[2, 0] = res[0][8]
    T[2, 1] = res[0][9]
    T[2, 2] = res[0][10]
    T[2, 3] = res[0][11]
    T[3, 0] = res[0][12]
    T[3, 1] = res[0][13]
    T[3, 2] = res[0][14]
    T[3, 3] = res[0][15]
    return True



@jit
def se3_log_rt(R, t, xi, atol=ATOL):
    """xi = (w, v): w = log_map(R) (|w| <= pi), v = J_l(w)^-1 t = t - w x t/2 + c w x (w x t) with left_jacobian_inv's c.

    Batch path. Inputs R (n, 3, 3), t (n, 3) (rows flattened C-order); outputs xi (n, 6), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; t: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.log_rt_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    t_b = np.empty((3, BLOCK + 8))
    xi_b = np.empty((6, BLOCK + 8))
    cross_b = np.empty((28, BLOCK + 8))
    cross_bool_b = np.empty((2, BLOCK + 8), np.bool_)
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
            for col in range(3):
                t_b[col, j] = t[i, col]
        for j in range(block):
            (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R_b[0, j], R_b[1, j], R_b[2, j], R_b[3, j], R_b[4, j], R_b[5, j], R_b[6, j], R_b[7, j], R_b[8, j])
            bad += not ((_err_R0 <= atol) & (_det_R0 > 0) & (abs(t_b[0, j]) < math.inf) & (abs(t_b[1, j]) < math.inf) & (abs(t_b[2, j]) < math.inf))
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            a0 = -1/2*r12 + (1/2)*r21
            cross_b[0, j] = a0
            a1 = (1/2)*r02 - 1/2*r20
            cross_b[1, j] = a1
            a2 = -1/2*r01 + (1/2)*r10
            cross_b[2, j] = a2
            tra_s = r00 + r11
            cross_b[3, j] = tra_s
            trb_s = r22 + tra_s
            cross_b[4, j] = trb_s
            trc_s = trb_s - 1
            cross_b[5, j] = trc_s
            c = (1/2)*trc_s
            cross_b[6, j] = c
            an0_p = a0*a0
            cross_b[7, j] = an0_p
            an1_p = a1*a1
            cross_b[8, j] = an1_p
            an2_p = a2*a2
            cross_b[9, j] = an2_p
            ans0_s = an0_p + an1_p
            cross_b[10, j] = ans0_s
            ans1_s = an2_p + ans0_s
            cross_b[11, j] = ans1_s
            _c1 = (ans1_s > 0)
            cross_bool_b[0, j] = _c1
            an_g_then = ans1_s
            an_g_else = 1
            an_g = an_g_then if _c1 else an_g_else
            cross_b[12, j] = an_g
            as_r = math.sqrt(an_g)
            cross_b[13, j] = as_r
            _c2 = (ans1_s > 0)
            cross_bool_b[1, j] = _c2
            s_then = as_r
            s_else = 0
            s = s_then if _c2 else s_else
            cross_b[14, j] = s
        for j in range(block):
            c = cross_b[6, j]
            s = cross_b[14, j]
            theta_ = _trig.atan2_reduced(s, c)
            cross_b[15, j] = theta_
        n_redo = 0
        for j in range(block):
            c = cross_b[6, j]
            s = cross_b[14, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(s, c))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            c = cross_b[6, j]
            s = cross_b[14, j]
            if not _trig.atan2_in_range(s, c):
                cross_b[15, j] = math.atan2(s, c)
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            a0 = cross_b[0, j]
            a1 = cross_b[1, j]
            a2 = cross_b[2, j]
            tra_s = cross_b[3, j]
            trb_s = cross_b[4, j]
            trc_s = cross_b[5, j]
            c = cross_b[6, j]
            an0_p = cross_b[7, j]
            an1_p = cross_b[8, j]
            an2_p = cross_b[9, j]
            ans0_s = cross_b[10, j]
            ans1_s = cross_b[11, j]
            _c1 = cross_bool_b[0, j]
            an_g = cross_b[12, j]
            as_r = cross_b[13, j]
            _c2 = cross_bool_b[1, j]
            s = cross_b[14, j]
            theta_ = cross_b[15, j]
            tra_bb = -r00 + tra_s
            tra_t1 = -tra_bb + tra_s
            tra_t2 = r00 - tra_t1
            tra_t3 = r11 - tra_bb
            tra_e = tra_t2 + tra_t3
            trb_bb = -tra_s + trb_s
            trb_t1 = -trb_bb + trb_s
            trb_t2 = tra_s - trb_t1
            trb_t3 = r22 - trb_bb
            trb_e = trb_t2 + trb_t3
            trc_bb = -trb_s + trc_s
            trc_t1 = -trc_bb + trc_s
            trc_t2 = trb_s - trc_t1
            trc_t3 = -trc_bb - 1
            trc_e = trc_t2 + trc_t3
            c_lo = (1/2)*tra_e + (1/2)*trb_e + (1/2)*trc_e
            an0_e = _trig.fma(a0, a0, -an0_p)
            an1_e = _trig.fma(a1, a1, -an1_p)
            an2_e = _trig.fma(a2, a2, -an2_p)
            ans0_bb = -an0_p + ans0_s
            ans0_t1 = -ans0_bb + ans0_s
            ans0_t2 = an0_p - ans0_t1
            ans0_t3 = an1_p - ans0_bb
            ans0_e = ans0_t2 + ans0_t3
            ans1_bb = -ans0_s + ans1_s
            ans1_t1 = -ans1_bb + ans1_s
            ans1_t2 = ans0_s - ans1_t1
            ans1_t3 = an2_p - ans1_bb
            ans1_e = ans1_t2 + ans1_t3
            an_l0 = an0_e + an1_e
            an_l1 = an2_e + an_l0
            an_l2 = an_l1 + ans0_e
            an_lo = an_l2 + ans1_e
            an_lg_then = an_lo
            an_lg_else = 0
            an_lg = an_lg_then if _c1 else an_lg_else
            asq_p = as_r*as_r
            asq_e = _trig.fma(as_r, as_r, -asq_p)
            as_d1 = an_g - asq_p
            as_d2 = as_d1 - asq_e
            as_d3 = an_lg + as_d2
            as_rl = (1/2)*as_d3/as_r
            s_lo_then = as_rl
            s_lo_else = 0
            s_lo = s_lo_then if _c2 else s_lo_else
            den = c*c + s*s
            theta_lo = (c*s_lo - c_lo*s)/den
            t2 = theta_*theta_
            k = (1/6)*t2 + 1
            _k3_0 = -c + r00
            _k3_1 = -c + r11
            _k3_2 = -c + r22
            _k3 = 0 if _k3_0 >= _k3_1 and _k3_0 >= _k3_2 else 1 if _k3_1 >= _k3_2 else 2
            p0_o0 = -c + r00
            p1_o0 = (1/2)*r01 + (1/2)*r10
            p2_o0 = (1/2)*r02 + (1/2)*r20
            p_a_o0 = a0
            p0_o1 = (1/2)*r01 + (1/2)*r10
            p1_o1 = -c + r11
            p2_o1 = (1/2)*r12 + (1/2)*r21
            p_a_o1 = a1
            p0_o2 = (1/2)*r02 + (1/2)*r20
            p1_o2 = (1/2)*r12 + (1/2)*r21
            p2_o2 = -c + r22
            p_a_o2 = a2
            p0 = p0_o0 if _k3 == 0 else p0_o1 if _k3 == 1 else p0_o2
            p1 = p1_o0 if _k3 == 0 else p1_o1 if _k3 == 1 else p1_o2
            p2 = p2_o0 if _k3 == 0 else p2_o1 if _k3 == 1 else p2_o2
            p_a = p_a_o0 if _k3 == 0 else p_a_o1 if _k3 == 1 else p_a_o2
            pn0_p = p0*p0
            pn0_e = _trig.fma(p0, p0, -pn0_p)
            pn1_p = p1*p1
            pn1_e = _trig.fma(p1, p1, -pn1_p)
            pn2_p = p2*p2
            pn2_e = _trig.fma(p2, p2, -pn2_p)
            pns0_s = pn0_p + pn1_p
            pns0_bb = -pn0_p + pns0_s
            pns0_t1 = -pns0_bb + pns0_s
            pns0_t2 = pn0_p - pns0_t1
            pns0_t3 = pn1_p - pns0_bb
            pns0_e = pns0_t2 + pns0_t3
            pns1_s = pn2_p + pns0_s
            pns1_bb = -pns0_s + pns1_s
            pns1_t1 = -pns1_bb + pns1_s
            pns1_t2 = pns0_s - pns1_t1
            pns1_t3 = pn2_p - pns1_bb
            pns1_e = pns1_t2 + pns1_t3
            pn_l0 = pn0_e + pn1_e
            pn_l1 = pn2_e + pn_l0
            pn_l2 = pn_l1 + pns0_e
            pn_lo = pn_l2 + pns1_e
            _c4 = (pns1_s > 0)
            pn_g_then = pns1_s
            pn_lg_then = pn_lo
            pn_g_else = 1
            pn_lg_else = 0
            pn_g = pn_g_then if _c4 else pn_g_else
            pn_lg = pn_lg_then if _c4 else pn_lg_else
            ps_r = math.sqrt(pn_g)
            psq_p = ps_r*ps_r
            psq_e = _trig.fma(ps_r, ps_r, -psq_p)
            ps_d1 = pn_g - psq_p
            ps_d2 = ps_d1 - psq_e
            ps_d3 = pn_lg + ps_d2
            ps_rl = (1/2)*ps_d3/ps_r
            _c5 = (c < -1/2)
            v0_then = p0
            v1_then = p1
            v2_then = p2
            v_n_then = ps_r
            v_nlo_then = ps_rl
            sg_then = math.copysign(1.0, p_a)
            v0_else = a0
            v1_else = a1
            v2_else = a2
            v_n_else = as_r
            v_nlo_else = as_rl
            sg_else = 1
            v0 = v0_then if _c5 else v0_else
            v1 = v1_then if _c5 else v1_else
            v2 = v2_then if _c5 else v2_else
            v_n = v_n_then if _c5 else v_n_else
            v_nlo = v_nlo_then if _c5 else v_nlo_else
            sg = sg_then if _c5 else sg_else
            aw0_e = v0/v_n
            aw0d_p = aw0_e*v_n
            aw0d_e = _trig.fma(aw0_e, v_n, -aw0d_p)
            aw0_r1 = -aw0d_p + v0
            aw0_r2 = aw0_r1 - aw0d_e
            aw0_r3 = -aw0_e*v_nlo + aw0_r2
            aw0_elo = aw0_r3/v_n
            aw0p_p = aw0_e*theta_
            aw0p_e = _trig.fma(theta_, aw0_e, -aw0p_p)
            aw0_t = aw0_e*theta_lo + aw0_elo*theta_ + aw0p_e
            wb0 = sg*(aw0_t + aw0p_p)
            aw1_e = v1/v_n
            aw1d_p = aw1_e*v_n
            aw1d_e = _trig.fma(aw1_e, v_n, -aw1d_p)
            aw1_r1 = -aw1d_p + v1
            aw1_r2 = aw1_r1 - aw1d_e
            aw1_r3 = -aw1_e*v_nlo + aw1_r2
            aw1_elo = aw1_r3/v_n
            aw1p_p = aw1_e*theta_
            aw1p_e = _trig.fma(theta_, aw1_e, -aw1p_p)
            aw1_t = aw1_e*theta_lo + aw1_elo*theta_ + aw1p_e
            wb1 = sg*(aw1_t + aw1p_p)
            aw2_e = v2/v_n
            aw2d_p = aw2_e*v_n
            aw2d_e = _trig.fma(aw2_e, v_n, -aw2d_p)
            aw2_r1 = -aw2d_p + v2
            aw2_r2 = aw2_r1 - aw2d_e
            aw2_r3 = -aw2_e*v_nlo + aw2_r2
            aw2_elo = aw2_r3/v_n
            aw2p_p = aw2_e*theta_
            aw2p_e = _trig.fma(theta_, aw2_e, -aw2p_p)
            aw2_t = aw2_e*theta_lo + aw2_elo*theta_ + aw2p_e
            wb2 = sg*(aw2_t + aw2p_p)
            _c6 = (t2 < 1/100000000)
            u0_then = a0*k
            u0_else = wb0
            u0 = u0_then if _c6 else u0_else
            _c7 = (t2 < 1/100000000)
            u1_then = a1*k
            u1_else = wb1
            u1 = u1_then if _c7 else u1_else
            _c8 = (t2 < 1/100000000)
            u2_then = a2*k
            u2_else = wb2
            u2 = u2_then if _c8 else u2_else
            cln0_p = u0*u0
            cln0_e = _trig.fma(u0, u0, -cln0_p)
            cln1_p = u1*u1
            cln1_e = _trig.fma(u1, u1, -cln1_p)
            cln2_p = u2*u2
            cln2_e = _trig.fma(u2, u2, -cln2_p)
            clns0_s = cln0_p + cln1_p
            clns0_bb = -cln0_p + clns0_s
            clns0_t1 = -clns0_bb + clns0_s
            clns0_t2 = cln0_p - clns0_t1
            clns0_t3 = cln1_p - clns0_bb
            clns0_e = clns0_t2 + clns0_t3
            clns1_s = cln2_p + clns0_s
            clns1_bb = -clns0_s + clns1_s
            clns1_t1 = -clns1_bb + clns1_s
            clns1_t2 = clns0_s - clns1_t1
            clns1_t3 = cln2_p - clns1_bb
            clns1_e = clns1_t2 + clns1_t3
            cln_l0 = cln0_e + cln1_e
            cln_l1 = cln2_e + cln_l0
            cln_l2 = cln_l1 + clns0_e
            cln_lo = cln_l2 + clns1_e
            cl_d1 = clns1_s - 2778046668940015/281474976710656
            cl_d2 = cl_d1 + cln_lo
            cl_d3 = cl_d2 - 1588441122452225/2535301200456458802993406410752
            _c9 = (cl_d3 > 0)
            cl_ng_then = clns1_s
            cl_nlg_then = cln_lo
            cl_ng_else = 1
            cl_nlg_else = 0
            cl_ng = cl_ng_then if _c9 else cl_ng_else
            cl_nlg = cl_nlg_then if _c9 else cl_nlg_else
            clr_r = math.sqrt(cl_ng)
            clrq_p = clr_r*clr_r
            clrq_e = _trig.fma(clr_r, clr_r, -clrq_p)
            clr_d1 = cl_ng - clrq_p
            clr_d2 = clr_d1 - clrq_e
            clr_d3 = cl_nlg + clr_d2
            clr_rl = (1/2)*clr_d3/clr_r
            cl_fh = (884279719003555/281474976710656)/clr_r
            clp_p = cl_fh*clr_r
            clp_e = _trig.fma(cl_fh, clr_r, -clp_p)
            cl_f1 = 884279719003555/281474976710656 - clp_p
            cl_f2 = cl_f1 - clp_e
            cl_f3 = cl_f2 - cl_fh*clr_rl
            cl_flo = cl_f3/clr_r
            clf_s = cl_fh + cl_flo
            clf_bb = -cl_fh + clf_s
            clf_t1 = -clf_bb + clf_s
            clf_t2 = cl_fh - clf_t1
            clf_t3 = cl_flo - clf_bb
            clf_e = clf_t2 + clf_t3
            clc0_p = clf_s*u0
            clc0_e = _trig.fma(u0, clf_s, -clc0_p)
            cl_rho0 = clc0_e + clf_e*u0
            _c10 = (cl_rho0*clc0_p < 0)
            cl_cz0_then = (9007199254740991/9007199254740992)*clc0_p
            cl_cz0_else = clc0_p
            cl_cz0 = cl_cz0_then if _c10 else cl_cz0_else
            clc1_p = clf_s*u1
            clc1_e = _trig.fma(u1, clf_s, -clc1_p)
            cl_rho1 = clc1_e + clf_e*u1
            _c11 = (cl_rho1*clc1_p < 0)
            cl_cz1_then = (9007199254740991/9007199254740992)*clc1_p
            cl_cz1_else = clc1_p
            cl_cz1 = cl_cz1_then if _c11 else cl_cz1_else
            clc2_p = clf_s*u2
            clc2_e = _trig.fma(u2, clf_s, -clc2_p)
            cl_rho2 = clc2_e + clf_e*u2
            _c12 = (cl_rho2*clc2_p < 0)
            cl_cz2_then = (9007199254740991/9007199254740992)*clc2_p
            cl_cz2_else = clc2_p
            cl_cz2 = cl_cz2_then if _c12 else cl_cz2_else
            _c13 = (cl_d3 > 0)
            w0_then = cl_cz0
            w1_then = cl_cz1
            w2_then = cl_cz2
            w0_else = u0
            w1_else = u1
            w2_else = u2
            w0 = w0_then if _c13 else w0_else
            cross_b[16, j] = w0
            w1 = w1_then if _c13 else w1_else
            cross_b[17, j] = w1
            w2 = w2_then if _c13 else w2_else
            cross_b[18, j] = w2
            j_n0_p = w0*w0
            j_n0_e = _trig.fma(w0, w0, -j_n0_p)
            j_n1_p = w1*w1
            j_n1_e = _trig.fma(w1, w1, -j_n1_p)
            j_n2_p = w2*w2
            j_n2_e = _trig.fma(w2, w2, -j_n2_p)
            j_ns0_s = j_n0_p + j_n1_p
            j_ns0_bb = -j_n0_p + j_ns0_s
            j_ns0_t1 = -j_ns0_bb + j_ns0_s
            j_ns0_t2 = j_n0_p - j_ns0_t1
            j_ns0_t3 = j_n1_p - j_ns0_bb
            j_ns0_e = j_ns0_t2 + j_ns0_t3
            j_ns1_s = j_n2_p + j_ns0_s
            j_ns1_bb = -j_ns0_s + j_ns1_s
            j_ns1_t1 = -j_ns1_bb + j_ns1_s
            j_ns1_t2 = j_ns0_s - j_ns1_t1
            j_ns1_t3 = j_n2_p - j_ns1_bb
            j_ns1_e = j_ns1_t2 + j_ns1_t3
            j_n_l0 = j_n0_e + j_n1_e
            j_n_l1 = j_n2_e + j_n_l0
            j_n_l2 = j_n_l1 + j_ns0_e
            j_n_lo = j_n_l2 + j_ns1_e
            j_t2 = j_ns1_s
            cross_b[19, j] = j_t2
            _c14 = (j_t2 < 1/100000000)
            j_t2_g_then = 1
            j_t2_lg_then = 0
            j_t2_g_else = j_ns1_s
            j_t2_lg_else = j_n_lo
            j_t2_g = j_t2_g_then if _c14 else j_t2_g_else
            j_t2_lg = j_t2_lg_then if _c14 else j_t2_lg_else
            j_t_r = math.sqrt(j_t2_g)
            cross_b[20, j] = j_t_r
            j_tq_p = j_t_r*j_t_r
            j_tq_e = _trig.fma(j_t_r, j_t_r, -j_tq_p)
            j_t_d1 = j_t2_g - j_tq_p
            j_t_d2 = j_t_d1 - j_tq_e
            j_t_d3 = j_t2_lg + j_t_d2
            j_t_rl = (1/2)*j_t_d3/j_t_r
            cross_b[21, j] = j_t_rl
            j_h = (1/2)*j_t_r
            cross_b[22, j] = j_h
            j_h_lo = (1/2)*j_t_rl
            cross_b[23, j] = j_h_lo
            xi_b[0, j] = w0
            xi_b[1, j] = w1
            xi_b[2, j] = w2
        for j in range(block):
            j_h = cross_b[22, j]
            j_h_lo = cross_b[23, j]
            j_s0, j_c0 = _trig.sincos_reduced(j_h)
            cross_b[24, j] = j_s0
            cross_b[25, j] = j_c0
            j_s_lo, j_c_lo = _trig.sincos_reduced(j_h_lo)
            cross_b[26, j] = j_s_lo
            cross_b[27, j] = j_c_lo
        n_redo = 0
        for j in range(block):
            j_h = cross_b[22, j]
            j_h_lo = cross_b[23, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(j_h) <= _trig.LIMIT) & (abs(j_h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            j_h = cross_b[22, j]
            j_h_lo = cross_b[23, j]
            if not (abs(j_h) <= _trig.LIMIT):
                cross_b[24, j] = math.sin(j_h)
                cross_b[25, j] = math.cos(j_h)
            if not (abs(j_h_lo) <= _trig.LIMIT):
                cross_b[26, j] = math.sin(j_h_lo)
                cross_b[27, j] = math.cos(j_h_lo)
        for j in range(block):
            tx = t_b[0, j]
            ty = t_b[1, j]
            tz = t_b[2, j]
            w0 = cross_b[16, j]
            w1 = cross_b[17, j]
            w2 = cross_b[18, j]
            j_t2 = cross_b[19, j]
            j_t_r = cross_b[20, j]
            j_t_rl = cross_b[21, j]
            j_s0 = cross_b[24, j]
            j_c0 = cross_b[25, j]
            j_s_lo = cross_b[26, j]
            j_c_lo = cross_b[27, j]
            j_s1 = _trig.fma(j_s0, j_c_lo, j_c0*j_s_lo)
            j_c1 = _trig.fma(j_c0, j_c_lo, -j_s0*j_s_lo)
            _c15 = (j_t2 < 1/100000000)
            j_K_then = 1/2 - 1/48*j_t2
            j_C_then = 1 - 1/8*j_t2
            j_K_else = (j_s1 - j_s1*j_t_rl/j_t_r)/j_t_r
            j_C_else = j_c1
            j_K = j_K_then if _c15 else j_K_else
            j_C = j_C_then if _c15 else j_C_else
            _c16 = (j_t2 < 1)
            j_t2_t = j_t2 if _c16 else 0
            j_t2_e = 1 if _c16 else j_t2
            j_c_then = j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*(j_t2_t*((77683/14101100039391805440000)*j_t2_t + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
            j_c_else = (1/2)*(-j_C + 2*j_K)/(j_K*j_t2_e)
            j_c = j_c_then if _c16 else j_c_else
            wt0 = -ty*w2 + tz*w1
            wt1 = tx*w2 - tz*w0
            wt2 = -tx*w1 + ty*w0
            wwt0 = w1*wt2 - w2*wt1
            wwt1 = -w0*wt2 + w2*wt0
            wwt2 = w0*wt1 - w1*wt0
            xi_b[3, j] = j_c*wwt0 + tx - 1/2*wt0
            xi_b[4, j] = j_c*wwt1 + ty - 1/2*wt1
            xi_b[5, j] = j_c*wwt2 + tz - 1/2*wt2
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi[i, col] = xi_b[col, j]
    return bad


def se3_log_rt_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22, tx, ty, tz):
    """xi = (w, v): w = log_map(R) (|w| <= pi), v = J_l(w)^-1 t = t - w x t/2 + c w x (w x t) with left_jacobian_inv's c. Single-input path (floats in, one tuple of floats per output)."""
    a0 = -1/2*r12 + (1/2)*r21
    a1 = (1/2)*r02 - 1/2*r20
    a2 = -1/2*r01 + (1/2)*r10
    tra_s = r00 + r11
    tra_bb = -r00 + tra_s
    tra_t1 = -tra_bb + tra_s
    tra_t2 = r00 - tra_t1
    tra_t3 = r11 - tra_bb
    tra_e = tra_t2 + tra_t3
    trb_s = r22 + tra_s
    trb_bb = -tra_s + trb_s
    trb_t1 = -trb_bb + trb_s
    trb_t2 = tra_s - trb_t1
    trb_t3 = r22 - trb_bb
    trb_e = trb_t2 + trb_t3
    trc_s = trb_s - 1
    trc_bb = -trb_s + trc_s
    trc_t1 = -trc_bb + trc_s
    trc_t2 = trb_s - trc_t1
    trc_t3 = -trc_bb - 1
    trc_e = trc_t2 + trc_t3
    c = (1/2)*trc_s
    c_lo = (1/2)*tra_e + (1/2)*trb_e + (1/2)*trc_e
    an0_p = a0*a0
    an0_e = _trig.fma(a0, a0, -an0_p)
    an1_p = a1*a1
    an1_e = _trig.fma(a1, a1, -an1_p)
    an2_p = a2*a2
    an2_e = _trig.fma(a2, a2, -an2_p)
    ans0_s = an0_p + an1_p
    ans0_bb = -an0_p + ans0_s
    ans0_t1 = -ans0_bb + ans0_s
    ans0_t2 = an0_p - ans0_t1
    ans0_t3 = an1_p - ans0_bb
    ans0_e = ans0_t2 + ans0_t3
    ans1_s = an2_p + ans0_s
    ans1_bb = -ans0_s + ans1_s
    ans1_t1 = -ans1_bb + ans1_s
    ans1_t2 = ans0_s - ans1_t1
    ans1_t3 = an2_p - ans1_bb
    ans1_e = ans1_t2 + ans1_t3
    an_l0 = an0_e + an1_e
    an_l1 = an2_e + an_l0
    an_l2 = an_l1 + ans0_e
    an_lo = an_l2 + ans1_e
    if (ans1_s > 0):
        an_g = ans1_s
        an_lg = an_lo
    else:
        an_g = 1
        an_lg = 0
    as_r = math.sqrt(an_g)
    asq_p = as_r*as_r
    asq_e = _trig.fma(as_r, as_r, -asq_p)
    as_d1 = an_g - asq_p
    as_d2 = as_d1 - asq_e
    as_d3 = an_lg + as_d2
    as_rl = (1/2)*as_d3/as_r
    if (ans1_s > 0):
        s = as_r
        s_lo = as_rl
    else:
        s = 0
        s_lo = 0
    theta_ = _trig.atan2(s, c)
    den = c*c + s*s
    theta_lo = (c*s_lo - c_lo*s)/den
    t2 = theta_*theta_
    k = (1/6)*t2 + 1
    _k3_0 = -c + r00
    _k3_1 = -c + r11
    _k3_2 = -c + r22
    _k3 = 0 if _k3_0 >= _k3_1 and _k3_0 >= _k3_2 else 1 if _k3_1 >= _k3_2 else 2
    if _k3 == 0:
        p0 = -c + r00
        p1 = (1/2)*r01 + (1/2)*r10
        p2 = (1/2)*r02 + (1/2)*r20
        p_a = a0
    elif _k3 == 1:
        p0 = (1/2)*r01 + (1/2)*r10
        p1 = -c + r11
        p2 = (1/2)*r12 + (1/2)*r21
        p_a = a1
    else:
        p0 = (1/2)*r02 + (1/2)*r20
        p1 = (1/2)*r12 + (1/2)*r21
        p2 = -c + r22
        p_a = a2
    pn0_p = p0*p0
    pn0_e = _trig.fma(p0, p0, -pn0_p)
    pn1_p = p1*p1
    pn1_e = _trig.fma(p1, p1, -pn1_p)
    pn2_p = p2*p2
    pn2_e = _trig.fma(p2, p2, -pn2_p)
    pns0_s = pn0_p + pn1_p
    pns0_bb = -pn0_p + pns0_s
    pns0_t1 = -pns0_bb + pns0_s
    pns0_t2 = pn0_p - pns0_t1
    pns0_t3 = pn1_p - pns0_bb
    pns0_e = pns0_t2 + pns0_t3
    pns1_s = pn2_p + pns0_s
    pns1_bb = -pns0_s + pns1_s
    pns1_t1 = -pns1_bb + pns1_s
    pns1_t2 = pns0_s - pns1_t1
    pns1_t3 = pn2_p - pns1_bb
    pns1_e = pns1_t2 + pns1_t3
    pn_l0 = pn0_e + pn1_e
    pn_l1 = pn2_e + pn_l0
    pn_l2 = pn_l1 + pns0_e
    pn_lo = pn_l2 + pns1_e
    if (pns1_s > 0):
        pn_g = pns1_s
        pn_lg = pn_lo
    else:
        pn_g = 1
        pn_lg = 0
    ps_r = math.sqrt(pn_g)
    psq_p = ps_r*ps_r
    psq_e = _trig.fma(ps_r, ps_r, -psq_p)
    ps_d1 = pn_g - psq_p
    ps_d2 = ps_d1 - psq_e
    ps_d3 = pn_lg + ps_d2
    ps_rl = (1/2)*ps_d3/ps_r
    if (c < -1/2):
        v0 = p0
        v1 = p1
        v2 = p2
        v_n = ps_r
        v_nlo = ps_rl
        sg = math.copysign(1.0, p_a)
    else:
        v0 = a0
        v1 = a1
        v2 = a2
        v_n = as_r
        v_nlo = as_rl
        sg = 1
    aw0_e = v0/v_n
    aw0d_p = aw0_e*v_n
    aw0d_e = _trig.fma(aw0_e, v_n, -aw0d_p)
    aw0_r1 = -aw0d_p + v0
    aw0_r2 = aw0_r1 - aw0d_e
    aw0_r3 = -aw0_e*v_nlo + aw0_r2
    aw0_elo = aw0_r3/v_n
    aw0p_p = aw0_e*theta_
    aw0p_e = _trig.fma(theta_, aw0_e, -aw0p_p)
    aw0_t = aw0_e*theta_lo + aw0_elo*theta_ + aw0p_e
    wb0 = sg*(aw0_t + aw0p_p)
    aw1_e = v1/v_n
    aw1d_p = aw1_e*v_n
    aw1d_e = _trig.fma(aw1_e, v_n, -aw1d_p)
    aw1_r1 = -aw1d_p + v1
    aw1_r2 = aw1_r1 - aw1d_e
    aw1_r3 = -aw1_e*v_nlo + aw1_r2
    aw1_elo = aw1_r3/v_n
    aw1p_p = aw1_e*theta_
    aw1p_e = _trig.fma(theta_, aw1_e, -aw1p_p)
    aw1_t = aw1_e*theta_lo + aw1_elo*theta_ + aw1p_e
    wb1 = sg*(aw1_t + aw1p_p)
    aw2_e = v2/v_n
    aw2d_p = aw2_e*v_n
    aw2d_e = _trig.fma(aw2_e, v_n, -aw2d_p)
    aw2_r1 = -aw2d_p + v2
    aw2_r2 = aw2_r1 - aw2d_e
    aw2_r3 = -aw2_e*v_nlo + aw2_r2
    aw2_elo = aw2_r3/v_n
    aw2p_p = aw2_e*theta_
    aw2p_e = _trig.fma(theta_, aw2_e, -aw2p_p)
    aw2_t = aw2_e*theta_lo + aw2_elo*theta_ + aw2p_e
    wb2 = sg*(aw2_t + aw2p_p)
    if (t2 < 1/100000000):
        u0 = a0*k
    else:
        u0 = wb0
    if (t2 < 1/100000000):
        u1 = a1*k
    else:
        u1 = wb1
    if (t2 < 1/100000000):
        u2 = a2*k
    else:
        u2 = wb2
    cln0_p = u0*u0
    cln0_e = _trig.fma(u0, u0, -cln0_p)
    cln1_p = u1*u1
    cln1_e = _trig.fma(u1, u1, -cln1_p)
    cln2_p = u2*u2
    cln2_e = _trig.fma(u2, u2, -cln2_p)
    clns0_s = cln0_p + cln1_p
    clns0_bb = -cln0_p + clns0_s
    clns0_t1 = -clns0_bb + clns0_s
    clns0_t2 = cln0_p - clns0_t1
    clns0_t3 = cln1_p - clns0_bb
    clns0_e = clns0_t2 + clns0_t3
    clns1_s = cln2_p + clns0_s
    clns1_bb = -clns0_s + clns1_s
    clns1_t1 = -clns1_bb + clns1_s
    clns1_t2 = clns0_s - clns1_t1
    clns1_t3 = cln2_p - clns1_bb
    clns1_e = clns1_t2 + clns1_t3
    cln_l0 = cln0_e + cln1_e
    cln_l1 = cln2_e + cln_l0
    cln_l2 = cln_l1 + clns0_e
    cln_lo = cln_l2 + clns1_e
    cl_d1 = clns1_s - 2778046668940015/281474976710656
    cl_d2 = cl_d1 + cln_lo
    cl_d3 = cl_d2 - 1588441122452225/2535301200456458802993406410752
    if (cl_d3 > 0):
        cl_ng = clns1_s
        cl_nlg = cln_lo
    else:
        cl_ng = 1
        cl_nlg = 0
    clr_r = math.sqrt(cl_ng)
    clrq_p = clr_r*clr_r
    clrq_e = _trig.fma(clr_r, clr_r, -clrq_p)
    clr_d1 = cl_ng - clrq_p
    clr_d2 = clr_d1 - clrq_e
    clr_d3 = cl_nlg + clr_d2
    clr_rl = (1/2)*clr_d3/clr_r
    cl_fh = (884279719003555/281474976710656)/clr_r
    clp_p = cl_fh*clr_r
    clp_e = _trig.fma(cl_fh, clr_r, -clp_p)
    cl_f1 = 884279719003555/281474976710656 - clp_p
    cl_f2 = cl_f1 - clp_e
    cl_f3 = cl_f2 - cl_fh*clr_rl
    cl_flo = cl_f3/clr_r
    clf_s = cl_fh + cl_flo
    clf_bb = -cl_fh + clf_s
    clf_t1 = -clf_bb + clf_s
    clf_t2 = cl_fh - clf_t1
    clf_t3 = cl_flo - clf_bb
    clf_e = clf_t2 + clf_t3
    clc0_p = clf_s*u0
    clc0_e = _trig.fma(u0, clf_s, -clc0_p)
    cl_rho0 = clc0_e + clf_e*u0
    if (cl_rho0*clc0_p < 0):
        cl_cz0 = (9007199254740991/9007199254740992)*clc0_p
    else:
        cl_cz0 = clc0_p
    clc1_p = clf_s*u1
    clc1_e = _trig.fma(u1, clf_s, -clc1_p)
    cl_rho1 = clc1_e + clf_e*u1
    if (cl_rho1*clc1_p < 0):
        cl_cz1 = (9007199254740991/9007199254740992)*clc1_p
    else:
        cl_cz1 = clc1_p
    clc2_p = clf_s*u2
    clc2_e = _trig.fma(u2, clf_s, -clc2_p)
    cl_rho2 = clc2_e + clf_e*u2
    if (cl_rho2*clc2_p < 0):
        cl_cz2 = (9007199254740991/9007199254740992)*clc2_p
    else:
        cl_cz2 = clc2_p
    if (cl_d3 > 0):
        w0 = cl_cz0
        w1 = cl_cz1
        w2 = cl_cz2
    else:
        w0 = u0
        w1 = u1
        w2 = u2
    j_n0_p = w0*w0
    j_n0_e = _trig.fma(w0, w0, -j_n0_p)
    j_n1_p = w1*w1
    j_n1_e = _trig.fma(w1, w1, -j_n1_p)
    j_n2_p = w2*w2
    j_n2_e = _trig.fma(w2, w2, -j_n2_p)
    j_ns0_s = j_n0_p + j_n1_p
    j_ns0_bb = -j_n0_p + j_ns0_s
    j_ns0_t1 = -j_ns0_bb + j_ns0_s
    j_ns0_t2 = j_n0_p - j_ns0_t1
    j_ns0_t3 = j_n1_p - j_ns0_bb
    j_ns0_e = j_ns0_t2 + j_ns0_t3
    j_ns1_s = j_n2_p + j_ns0_s
    j_ns1_bb = -j_ns0_s + j_ns1_s
    j_ns1_t1 = -j_ns1_bb + j_ns1_s
    j_ns1_t2 = j_ns0_s - j_ns1_t1
    j_ns1_t3 = j_n2_p - j_ns1_bb
    j_ns1_e = j_ns1_t2 + j_ns1_t3
    j_n_l0 = j_n0_e + j_n1_e
    j_n_l1 = j_n2_e + j_n_l0
    j_n_l2 = j_n_l1 + j_ns0_e
    j_n_lo = j_n_l2 + j_ns1_e
    j_t2 = j_ns1_s
    if (j_t2 < 1/100000000):
        j_t2_g = 1
        j_t2_lg = 0
    else:
        j_t2_g = j_ns1_s
        j_t2_lg = j_n_lo
    j_t_r = math.sqrt(j_t2_g)
    j_tq_p = j_t_r*j_t_r
    j_tq_e = _trig.fma(j_t_r, j_t_r, -j_tq_p)
    j_t_d1 = j_t2_g - j_tq_p
    j_t_d2 = j_t_d1 - j_tq_e
    j_t_d3 = j_t2_lg + j_t_d2
    j_t_rl = (1/2)*j_t_d3/j_t_r
    j_h = (1/2)*j_t_r
    j_h_lo = (1/2)*j_t_rl
    j_s0 = _trig.sin(j_h)
    j_c0 = _trig.cos(j_h)
    j_s_lo = _trig.sin(j_h_lo)
    j_c_lo = _trig.cos(j_h_lo)
    j_s1 = _trig.fma(j_s0, j_c_lo, j_c0*j_s_lo)
    j_c1 = _trig.fma(j_c0, j_c_lo, -j_s0*j_s_lo)
    if (j_t2 < 1/100000000):
        j_K = 1/2 - 1/48*j_t2
        j_C = 1 - 1/8*j_t2
    else:
        j_K = (j_s1 - j_s1*j_t_rl/j_t_r)/j_t_r
        j_C = j_c1
    if (j_t2 < 1):
        j_c = j_t2*(j_t2*(j_t2*(j_t2*(j_t2*(j_t2*(j_t2*(j_t2*(j_t2*((77683/14101100039391805440000)*j_t2 + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    else:
        j_c = (1/2)*(-j_C + 2*j_K)/(j_K*j_t2)
    wt0 = -ty*w2 + tz*w1
    wt1 = tx*w2 - tz*w0
    wt2 = -tx*w1 + ty*w0
    wwt0 = w1*wt2 - w2*wt1
    wwt1 = -w0*wt2 + w2*wt0
    wwt2 = w0*wt1 - w1*wt0
    return (w0, w1, w2, j_c*wwt0 + tx - 1/2*wt0, j_c*wwt1 + ty - 1/2*wt1, j_c*wwt2 + tz - 1/2*wt2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_log_rt_scalar_jit = jit(se3_log_rt_scalar)


@jit
def se3_log_rt_single(R, t, atol, xi):
    """xi = (w, v): w = log_map(R) (|w| <= pi), v = J_l(w)^-1 t = t - w x t/2 + c w x (w x t) with left_jacobian_inv's c.

    Single-input path, compiled. Inputs R (3, 3), t (3,), screened by their rules; outputs xi (6,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    if not ((_err_R0 <= atol) & (_det_R0 > 0) & (abs(t[0]) < math.inf) & (abs(t[1]) < math.inf) & (abs(t[2]) < math.inf)):
        return False
    res = se3_log_rt_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2], t[0], t[1], t[2])
    xi[0] = res[0][0]
    xi[1] = res[0][1]
    xi[2] = res[0][2]
    xi[3] = res[0][3]
    xi[4] = res[0][4]
    xi[5] = res[0][5]
    return True



@jit
def se3_adjoint_rt(R, t, Ad, atol=ATOL):
    """Ad(T) = [[R, 0], [hat(t) R, R]] in the (w, v) order.

    Batch path. Inputs R (n, 3, 3), t (n, 3) (rows flattened C-order); outputs Ad (n, 36), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; t: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.adjoint_rt_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    t_b = np.empty((3, BLOCK + 8))
    Ad_b = np.empty((36, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
            for col in range(3):
                t_b[col, j] = t[i, col]
        for j in range(block):
            (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R_b[0, j], R_b[1, j], R_b[2, j], R_b[3, j], R_b[4, j], R_b[5, j], R_b[6, j], R_b[7, j], R_b[8, j])
            bad += not ((_err_R0 <= atol) & (_det_R0 > 0) & (abs(t_b[0, j]) < math.inf) & (abs(t_b[1, j]) < math.inf) & (abs(t_b[2, j]) < math.inf))
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            tx = t_b[0, j]
            ty = t_b[1, j]
            tz = t_b[2, j]
            Ad_b[0, j] = r00
            Ad_b[1, j] = r01
            Ad_b[2, j] = r02
            Ad_b[3, j] = 0
            Ad_b[4, j] = 0
            Ad_b[5, j] = 0
            Ad_b[6, j] = r10
            Ad_b[7, j] = r11
            Ad_b[8, j] = r12
            Ad_b[9, j] = 0
            Ad_b[10, j] = 0
            Ad_b[11, j] = 0
            Ad_b[12, j] = r20
            Ad_b[13, j] = r21
            Ad_b[14, j] = r22
            Ad_b[15, j] = 0
            Ad_b[16, j] = 0
            Ad_b[17, j] = 0
            Ad_b[18, j] = -r10*tz + r20*ty
            Ad_b[19, j] = -r11*tz + r21*ty
            Ad_b[20, j] = -r12*tz + r22*ty
            Ad_b[21, j] = r00
            Ad_b[22, j] = r01
            Ad_b[23, j] = r02
            Ad_b[24, j] = r00*tz - r20*tx
            Ad_b[25, j] = r01*tz - r21*tx
            Ad_b[26, j] = r02*tz - r22*tx
            Ad_b[27, j] = r10
            Ad_b[28, j] = r11
            Ad_b[29, j] = r12
            Ad_b[30, j] = -r00*ty + r10*tx
            Ad_b[31, j] = -r01*ty + r11*tx
            Ad_b[32, j] = -r02*ty + r12*tx
            Ad_b[33, j] = r20
            Ad_b[34, j] = r21
            Ad_b[35, j] = r22
        for j in range(block):
            i = lo + j
            for col in range(36):
                Ad[i, col] = Ad_b[col, j]
    return bad


def se3_adjoint_rt_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22, tx, ty, tz):
    """Ad(T) = [[R, 0], [hat(t) R, R]] in the (w, v) order. Single-input path (floats in, one tuple of floats per output)."""
    return (r00, r01, r02, 0, 0, 0, r10, r11, r12, 0, 0, 0, r20, r21, r22, 0, 0, 0, -r10*tz + r20*ty, -r11*tz + r21*ty, -r12*tz + r22*ty, r00, r01, r02, r00*tz - r20*tx, r01*tz - r21*tx, r02*tz - r22*tx, r10, r11, r12, -r00*ty + r10*tx, -r01*ty + r11*tx, -r02*ty + r12*tx, r20, r21, r22),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_adjoint_rt_scalar_jit = jit(se3_adjoint_rt_scalar)


@jit
def se3_adjoint_rt_single(R, t, atol, Ad):
    """Ad(T) = [[R, 0], [hat(t) R, R]] in the (w, v) order.

    Single-input path, compiled. Inputs R (3, 3), t (3,), screened by their rules; outputs Ad (6, 6), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    if not ((_err_R0 <= atol) & (_det_R0 > 0) & (abs(t[0]) < math.inf) & (abs(t[1]) < math.inf) & (abs(t[2]) < math.inf)):
        return False
    res = se3_adjoint_rt_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2], t[0], t[1], t[2])
    Ad[0, 0] = res[0][0]
    Ad[0, 1] = res[0][1]
    Ad[0, 2] = res[0][2]
    Ad[0, 3] = res[0][3]
    Ad[0, 4] = res[0][4]
    Ad[0, 5] = res[0][5]
    Ad[1, 0] = res[0][6]
    Ad[1, 1] = res[0][7]
    Ad[1, 2] = res[0][8]
    Ad[1, 3] = res[0][9]
    Ad[1, 4] = res[0][10]
    Ad[1, 5] = res[0][11]
    Ad[2, 0] = res[0][12]
    Ad[2, 1] = res[0][13]
    Ad[2, 2] = res[0][14]
    Ad[2, 3] = res[0][15]
    Ad[2, 4] = res[0][16]
    Ad[2, 5] = res[0][17]
    Ad[3, 0] = res[0][18]
    Ad[3, 1] = res[0][19]
    Ad[3, 2] = res[0][20]
    Ad[3, 3] = res[0][21]
    Ad[3, 4] = res[0][22]
    Ad[3, 5] = res[0][23]
    Ad[4, 0] = res[0][24]
    Ad[4, 1] = res[0][25]
    Ad[4, 2] = res[0][26]
    Ad[4, 3] = res[0][27]
    Ad[4, 4] = res[0][28]
    Ad[4, 5] = res[0][29]
    Ad[5, 0] = res[0][30]
    Ad[5, 1] = res[0][31]
    Ad[5, 2] = res[0][32]
    Ad[5, 3] = res[0][33]
    Ad[5, 4] = res[0][34]
    Ad[5, 5] = res[0][35]
    return True



@jit
def se3_left_jacobian(xi, J, atol=ATOL):
    """J_l = [[J, 0], [Q, J]]: J the SO(3) one, Q = a V + b (W V + V W) + e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1.

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs J (n, 36), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.left_jacobian_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    xi_b = np.empty((6, BLOCK + 8))
    J_b = np.empty((36, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi_b[col, j] = xi[i, col]
        for j in range(block):
            bad += not ((abs(xi_b[0, j]) < 1e+50) & (abs(xi_b[1, j]) < 1e+50) & (abs(xi_b[2, j]) < 1e+50) & (abs(xi_b[3, j]) < 1e+50) & (abs(xi_b[4, j]) < 1e+50) & (abs(xi_b[5, j]) < 1e+50))
        for j in range(block):
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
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
            J_b[3, j] = 0
            J_b[4, j] = 0
            J_b[5, j] = 0
            J_b[9, j] = 0
            J_b[10, j] = 0
            J_b[11, j] = 0
            J_b[15, j] = 0
            J_b[16, j] = 0
            J_b[17, j] = 0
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
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
            vx = xi_b[3, j]
            vy = xi_b[4, j]
            vz = xi_b[5, j]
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
            t2_q = t2
            _c4 = (t2_q < 9.0)
            t2_q_t = t2_q if _c4 else 0
            t2_q_e = 1 if _c4 else t2_q
            bq_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*((1/10888869450418352160768000000)*t2_q_t - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            e1_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q_t) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
            e3_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q_t) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
            _3 = 2*K
            bq_else = b
            e1_else = _3*(C - _3)/t2_q_e
            e3_else = (a - 3.0*b)/t2_q_e
            bq = bq_then if _c4 else bq_else
            e1 = e1_then if _c4 else e1_else
            e3 = e3_then if _c4 else e3_else
            amb = a - bq
            dwv = vx*w0 + vy*w1 + vz*w2
            f1 = dwv*e1
            f3 = dwv*e3
            qc0 = -vy*w2 + vz*w1
            qc1 = vx*w2 - vz*w0
            qc2 = -vx*w1 + vy*w0
            qu0 = -qc1*w2 + qc2*w1
            qu1 = qc0*w2 - qc2*w0
            qu2 = -qc0*w1 + qc1*w0
            _4 = w1*w1
            _5 = w2*w2
            _6 = b*(-_4 - _5) + 1
            _7 = a*w2
            _8 = -_7 + b*w0*w1
            _9 = a*w1
            _10 = b*w0
            _11 = _10*w2 + _9
            _12 = _10*w1 + _7
            _13 = w0*w0
            _14 = b*(-_13 - _5) + 1
            _15 = a*w0
            _16 = -_15 + b*w1*w2
            _17 = -_9 + b*w0*w2
            _18 = w1*w2
            _19 = _15 + _18*b
            _20 = b*(-_13 - _4) + 1
            _21 = vy*w1
            _22 = vz*w2
            _23 = vx*w1 + vy*w0
            _24 = a*vz + f1*w2
            _25 = vx*w2 + vz*w0
            _26 = f3*w0
            _27 = a*vy + f1*w1
            _28 = vx*w0
            _29 = vy*w2 + vz*w1
            _30 = a*vx + f1*w0
            J_b[0, j] = _6
            J_b[1, j] = _8
            J_b[2, j] = _11
            J_b[6, j] = _12
            J_b[7, j] = _14
            J_b[8, j] = _16
            J_b[12, j] = _17
            J_b[13, j] = _19
            J_b[14, j] = _20
            J_b[18, j] = -amb*(_21 + _22) + e3*qu0*w0
            J_b[19, j] = _23*bq - _24 + f3*w0*w1
            J_b[20, j] = _25*bq + _26*w2 + _27
            J_b[21, j] = _6
            J_b[22, j] = _8
            J_b[23, j] = _11
            J_b[24, j] = _23*bq + _24 + _26*w1
            J_b[25, j] = -amb*(_22 + _28) + e3*qu1*w1
            J_b[26, j] = _29*bq - _30 + f3*w1*w2
            J_b[27, j] = _12
            J_b[28, j] = _14
            J_b[29, j] = _16
            J_b[30, j] = _25*bq - _27 + f3*w0*w2
            J_b[31, j] = _18*f3 + _29*bq + _30
            J_b[32, j] = -amb*(_21 + _28) + e3*qu2*w2
            J_b[33, j] = _17
            J_b[34, j] = _19
            J_b[35, j] = _20
        for j in range(block):
            i = lo + j
            for col in range(36):
                J[i, col] = J_b[col, j]
    return bad


def se3_left_jacobian_scalar(w0, w1, w2, vx, vy, vz):
    """J_l = [[J, 0], [Q, J]]: J the SO(3) one, Q = a V + b (W V + V W) + e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1. Single-input path (floats in, one tuple of floats per output)."""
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
    t2_q = t2
    if (t2_q < 9.0):
        bq = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*((1/10888869450418352160768000000)*t2_q - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
        e1 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
        e3 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
    else:
        _3 = 2*K
        bq = b
        e1 = _3*(C - _3)/t2_q
        e3 = (a - 3.0*b)/t2_q
    amb = a - bq
    dwv = vx*w0 + vy*w1 + vz*w2
    f1 = dwv*e1
    f3 = dwv*e3
    qc0 = -vy*w2 + vz*w1
    qc1 = vx*w2 - vz*w0
    qc2 = -vx*w1 + vy*w0
    qu0 = -qc1*w2 + qc2*w1
    qu1 = qc0*w2 - qc2*w0
    qu2 = -qc0*w1 + qc1*w0
    _4 = w1*w1
    _5 = w2*w2
    _6 = b*(-_4 - _5) + 1
    _7 = a*w2
    _8 = -_7 + b*w0*w1
    _9 = a*w1
    _10 = b*w0
    _11 = _10*w2 + _9
    _12 = _10*w1 + _7
    _13 = w0*w0
    _14 = b*(-_13 - _5) + 1
    _15 = a*w0
    _16 = -_15 + b*w1*w2
    _17 = -_9 + b*w0*w2
    _18 = w1*w2
    _19 = _15 + _18*b
    _20 = b*(-_13 - _4) + 1
    _21 = vy*w1
    _22 = vz*w2
    _23 = vx*w1 + vy*w0
    _24 = a*vz + f1*w2
    _25 = vx*w2 + vz*w0
    _26 = f3*w0
    _27 = a*vy + f1*w1
    _28 = vx*w0
    _29 = vy*w2 + vz*w1
    _30 = a*vx + f1*w0
    return (_6, _8, _11, 0, 0, 0, _12, _14, _16, 0, 0, 0, _17, _19, _20, 0, 0, 0, -amb*(_21 + _22) + e3*qu0*w0, _23*bq - _24 + f3*w0*w1, _25*bq + _26*w2 + _27, _6, _8, _11, _23*bq + _24 + _26*w1, -amb*(_22 + _28) + e3*qu1*w1, _29*bq - _30 + f3*w1*w2, _12, _14, _16, _25*bq - _27 + f3*w0*w2, _18*f3 + _29*bq + _30, -amb*(_21 + _28) + e3*qu2*w2, _17, _19, _20),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_left_jacobian_scalar_jit = jit(se3_left_jacobian_scalar)


@jit
def se3_left_jacobian_single(xi, atol, J):
    """J_l = [[J, 0], [Q, J]]: J the SO(3) one, Q = a V + b (W V + V W) + e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1.

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs J (6, 6), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < 1e+50) & (abs(xi[1]) < 1e+50) & (abs(xi[2]) < 1e+50) & (abs(xi[3]) < 1e+50) & (abs(xi[4]) < 1e+50) & (abs(xi[5]) < 1e+50)):
        return False
    res = se3_left_jacobian_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[0, 3] = res[0][3]
    J[0, 4] = res[0][4]
    J[0, 5] = res[0][5]
    J[1, 0] = res[0][6]
    J[1, 1] = res[0][7]
    J[1, 2] = res[0][8]
    J[1, 3] = res[0][9]
    J[1, 4] = res[0][10]
    J[1, 5] = res[0][11]
    J[2, 0] = res[0][12]
    J[2, 1] = res[0][13]
    J[2, 2] = res[0][14]
    J[2, 3] = res[0][15]
    J[2, 4] = res[0][16]
    J[2, 5] = res[0][17]
    J[3, 0] = res[0][18]
    J[3, 1] = res[0][19]
    J[3, 2] = res[0][20]
    J[3, 3] = res[0][21]
    J[3, 4] = res[0][22]
    J[3, 5] = res[0][23]
    J[4, 0] = res[0][24]
    J[4, 1] = res[0][25]
    J[4, 2] = res[0][26]
    J[4, 3] = res[0][27]
    J[4, 4] = res[0][28]
    J[4, 5] = res[0][29]
    J[5, 0] = res[0][30]
    J[5, 1] = res[0][31]
    J[5, 2] = res[0][32]
    J[5, 3] = res[0][33]
    J[5, 4] = res[0][34]
    J[5, 5] = res[0][35]
    return True



@jit
def se3_right_jacobian(xi, J, atol=ATOL):
    """J_r(xi) = J_l(-xi) = [[J, 0], [Q, J]]: J the SO(3) one, Q = -a V + b (W V + V W) - e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1.

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs J (n, 36), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.right_jacobian_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    xi_b = np.empty((6, BLOCK + 8))
    J_b = np.empty((36, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi_b[col, j] = xi[i, col]
        for j in range(block):
            bad += not ((abs(xi_b[0, j]) < 1e+50) & (abs(xi_b[1, j]) < 1e+50) & (abs(xi_b[2, j]) < 1e+50) & (abs(xi_b[3, j]) < 1e+50) & (abs(xi_b[4, j]) < 1e+50) & (abs(xi_b[5, j]) < 1e+50))
        for j in range(block):
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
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
            J_b[3, j] = 0
            J_b[4, j] = 0
            J_b[5, j] = 0
            J_b[9, j] = 0
            J_b[10, j] = 0
            J_b[11, j] = 0
            J_b[15, j] = 0
            J_b[16, j] = 0
            J_b[17, j] = 0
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
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
            vx = xi_b[3, j]
            vy = xi_b[4, j]
            vz = xi_b[5, j]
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
            t2_q = t2
            _c4 = (t2_q < 9.0)
            t2_q_t = t2_q if _c4 else 0
            t2_q_e = 1 if _c4 else t2_q
            bq_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*((1/10888869450418352160768000000)*t2_q_t - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            e1_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q_t) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
            e3_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q_t) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
            _3 = 2*K
            bq_else = b
            e1_else = _3*(C - _3)/t2_q_e
            e3_else = (a - 3.0*b)/t2_q_e
            bq = bq_then if _c4 else bq_else
            e1 = e1_then if _c4 else e1_else
            e3 = e3_then if _c4 else e3_else
            amb = a - bq
            dwv = vx*w0 + vy*w1 + vz*w2
            f1 = dwv*e1
            f3 = dwv*e3
            qc0 = -vy*w2 + vz*w1
            qc1 = vx*w2 - vz*w0
            qc2 = -vx*w1 + vy*w0
            qu0 = -qc1*w2 + qc2*w1
            qu1 = qc0*w2 - qc2*w0
            qu2 = -qc0*w1 + qc1*w0
            _4 = w1*w1
            _5 = w2*w2
            _6 = b*(-_4 - _5) + 1
            _7 = a*w2
            _8 = b*w0
            _9 = _7 + _8*w1
            _10 = a*w1
            _11 = -_10 + b*w0*w2
            _12 = -_7 + b*w0*w1
            _13 = w0*w0
            _14 = b*(-_13 - _5) + 1
            _15 = a*w0
            _16 = w1*w2
            _17 = _15 + _16*b
            _18 = _10 + _8*w2
            _19 = -_15 + b*w1*w2
            _20 = b*(-_13 - _4) + 1
            _21 = vy*w1
            _22 = vz*w2
            _23 = vx*w1 + vy*w0
            _24 = f3*w0
            _25 = a*vz + f1*w2
            _26 = vx*w2 + vz*w0
            _27 = a*vy + f1*w1
            _28 = vx*w0
            _29 = vy*w2 + vz*w1
            _30 = a*vx + f1*w0
            J_b[0, j] = _6
            J_b[1, j] = _9
            J_b[2, j] = _11
            J_b[6, j] = _12
            J_b[7, j] = _14
            J_b[8, j] = _17
            J_b[12, j] = _18
            J_b[13, j] = _19
            J_b[14, j] = _20
            J_b[18, j] = -amb*(_21 + _22) + e3*qu0*w0
            J_b[19, j] = _23*bq + _24*w1 + _25
            J_b[20, j] = _26*bq - _27 + f3*w0*w2
            J_b[21, j] = _6
            J_b[22, j] = _9
            J_b[23, j] = _11
            J_b[24, j] = _23*bq - _25 + f3*w0*w1
            J_b[25, j] = -amb*(_22 + _28) + e3*qu1*w1
            J_b[26, j] = _16*f3 + _29*bq + _30
            J_b[27, j] = _12
            J_b[28, j] = _14
            J_b[29, j] = _17
            J_b[30, j] = _24*w2 + _26*bq + _27
            J_b[31, j] = _29*bq - _30 + f3*w1*w2
            J_b[32, j] = -amb*(_21 + _28) + e3*qu2*w2
            J_b[33, j] = _18
            J_b[34, j] = _19
            J_b[35, j] = _20
        for j in range(block):
            i = lo + j
            for col in range(36):
                J[i, col] = J_b[col, j]
    return bad


def se3_right_jacobian_scalar(w0, w1, w2, vx, vy, vz):
    """J_r(xi) = J_l(-xi) = [[J, 0], [Q, J]]: J the SO(3) one, Q = -a V + b (W V + V W) - e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1. Single-input path (floats in, one tuple of floats per output)."""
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
    t2_q = t2
    if (t2_q < 9.0):
        bq = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*((1/10888869450418352160768000000)*t2_q - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
        e1 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
        e3 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
    else:
        _3 = 2*K
        bq = b
        e1 = _3*(C - _3)/t2_q
        e3 = (a - 3.0*b)/t2_q
    amb = a - bq
    dwv = vx*w0 + vy*w1 + vz*w2
    f1 = dwv*e1
    f3 = dwv*e3
    qc0 = -vy*w2 + vz*w1
    qc1 = vx*w2 - vz*w0
    qc2 = -vx*w1 + vy*w0
    qu0 = -qc1*w2 + qc2*w1
    qu1 = qc0*w2 - qc2*w0
    qu2 = -qc0*w1 + qc1*w0
    _4 = w1*w1
    _5 = w2*w2
    _6 = b*(-_4 - _5) + 1
    _7 = a*w2
    _8 = b*w0
    _9 = _7 + _8*w1
    _10 = a*w1
    _11 = -_10 + b*w0*w2
    _12 = -_7 + b*w0*w1
    _13 = w0*w0
    _14 = b*(-_13 - _5) + 1
    _15 = a*w0
    _16 = w1*w2
    _17 = _15 + _16*b
    _18 = _10 + _8*w2
    _19 = -_15 + b*w1*w2
    _20 = b*(-_13 - _4) + 1
    _21 = vy*w1
    _22 = vz*w2
    _23 = vx*w1 + vy*w0
    _24 = f3*w0
    _25 = a*vz + f1*w2
    _26 = vx*w2 + vz*w0
    _27 = a*vy + f1*w1
    _28 = vx*w0
    _29 = vy*w2 + vz*w1
    _30 = a*vx + f1*w0
    return (_6, _9, _11, 0, 0, 0, _12, _14, _17, 0, 0, 0, _18, _19, _20, 0, 0, 0, -amb*(_21 + _22) + e3*qu0*w0, _23*bq + _24*w1 + _25, _26*bq - _27 + f3*w0*w2, _6, _9, _11, _23*bq - _25 + f3*w0*w1, -amb*(_22 + _28) + e3*qu1*w1, _16*f3 + _29*bq + _30, _12, _14, _17, _24*w2 + _26*bq + _27, _29*bq - _30 + f3*w1*w2, -amb*(_21 + _28) + e3*qu2*w2, _18, _19, _20),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_right_jacobian_scalar_jit = jit(se3_right_jacobian_scalar)


@jit
def se3_right_jacobian_single(xi, atol, J):
    """J_r(xi) = J_l(-xi) = [[J, 0], [Q, J]]: J the SO(3) one, Q = -a V + b (W V + V W) - e1 (w.v) W + e3 (w.v) W^2 (Barfoot's Q reduced), Taylor below t^2 = 1.

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs J (6, 6), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < 1e+50) & (abs(xi[1]) < 1e+50) & (abs(xi[2]) < 1e+50) & (abs(xi[3]) < 1e+50) & (abs(xi[4]) < 1e+50) & (abs(xi[5]) < 1e+50)):
        return False
    res = se3_right_jacobian_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[0, 3] = res[0][3]
    J[0, 4] = res[0][4]
    J[0, 5] = res[0][5]
    J[1, 0] = res[0][6]
    J[1, 1] = res[0][7]
    J[1, 2] = res[0][8]
    J[1, 3] = res[0][9]
    J[1, 4] = res[0][10]
    J[1, 5] = res[0][11]
    J[2, 0] = res[0][12]
    J[2, 1] = res[0][13]
    J[2, 2] = res[0][14]
    J[2, 3] = res[0][15]
    J[2, 4] = res[0][16]
    J[2, 5] = res[0][17]
    J[3, 0] = res[0][18]
    J[3, 1] = res[0][19]
    J[3, 2] = res[0][20]
    J[3, 3] = res[0][21]
    J[3, 4] = res[0][22]
    J[3, 5] = res[0][23]
    J[4, 0] = res[0][24]
    J[4, 1] = res[0][25]
    J[4, 2] = res[0][26]
    J[4, 3] = res[0][27]
    J[4, 4] = res[0][28]
    J[4, 5] = res[0][29]
    J[5, 0] = res[0][30]
    J[5, 1] = res[0][31]
    J[5, 2] = res[0][32]
    J[5, 3] = res[0][33]
    J[5, 4] = res[0][34]
    J[5, 5] = res[0][35]
    return True



@jit
def se3_left_jacobian_inv(xi, J, atol=ATOL):
    """J_l^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_left_jacobian's; |w| < 2 pi (checked by the API).

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs J (n, 36), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.left_jacobian_inv_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    xi_b = np.empty((6, BLOCK + 8))
    J_b = np.empty((36, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi_b[col, j] = xi[i, col]
        for j in range(block):
            bad += not ((abs(xi_b[0, j]) < 1e+50) & (abs(xi_b[1, j]) < 1e+50) & (abs(xi_b[2, j]) < 1e+50) & (abs(xi_b[3, j]) < 1e+50) & (abs(xi_b[4, j]) < 1e+50) & (abs(xi_b[5, j]) < 1e+50))
        for j in range(block):
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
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
            J_b[3, j] = 0
            J_b[4, j] = 0
            J_b[5, j] = 0
            J_b[9, j] = 0
            J_b[10, j] = 0
            J_b[11, j] = 0
            J_b[15, j] = 0
            J_b[16, j] = 0
            J_b[17, j] = 0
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
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
            vx = xi_b[3, j]
            vy = xi_b[4, j]
            vz = xi_b[5, j]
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
            t2_q = t2
            _c4 = (t2_q < 9.0)
            t2_q_t = t2_q if _c4 else 0
            t2_q_e = 1 if _c4 else t2_q
            bq_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*((1/10888869450418352160768000000)*t2_q_t - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            e1_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q_t) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
            e3_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q_t) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
            _3 = 2*K
            bq_else = b
            e1_else = _3*(C - _3)/t2_q_e
            e3_else = (a - 3.0*b)/t2_q_e
            bq = bq_then if _c4 else bq_else
            e1 = e1_then if _c4 else e1_else
            e3 = e3_then if _c4 else e3_else
            amb = a - bq
            t2_c = t2
            _c5 = (t2_c < 1)
            t2_c_t = t2_c if _c5 else 0
            t2_c_e = 1 if _c5 else t2_c
            c_then = t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*((77683/14101100039391805440000)*t2_c_t + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
            c_else = (1/2)*(-C + 2*K)/(K*t2_c_e)
            c = c_then if _c5 else c_else
            dwv = vx*w0 + vy*w1 + vz*w2
            f1 = dwv*e1
            f3 = dwv*e3
            qc0 = -vy*w2 + vz*w1
            qc1 = vx*w2 - vz*w0
            qc2 = -vx*w1 + vy*w0
            qu0 = -qc1*w2 + qc2*w1
            qu1 = qc0*w2 - qc2*w0
            qu2 = -qc0*w1 + qc1*w0
            ji0 = c*(-w1*w1 - w2*w2) + 1
            ji1 = c*w0*w1 + (1/2)*w2
            ji2 = c*w0*w2 - 1/2*w1
            ji3 = c*w0*w1 - 1/2*w2
            ji4 = c*(-w0*w0 - w2*w2) + 1
            ji5 = c*w1*w2 + (1/2)*w0
            ji6 = c*w0*w2 + (1/2)*w1
            ji7 = c*w1*w2 - 1/2*w0
            ji8 = c*(-w0*w0 - w1*w1) + 1
            qq0 = -amb*(vy*w1 + vz*w2) + e3*qu0*w0
            qq1 = -a*vz + bq*(vx*w1 + vy*w0) - f1*w2 + f3*w0*w1
            qq2 = a*vy + bq*(vx*w2 + vz*w0) + f1*w1 + f3*w0*w2
            qq3 = a*vz + bq*(vx*w1 + vy*w0) + f1*w2 + f3*w0*w1
            qq4 = -amb*(vx*w0 + vz*w2) + e3*qu1*w1
            qq5 = -a*vx + bq*(vy*w2 + vz*w1) - f1*w0 + f3*w1*w2
            qq6 = -a*vy + bq*(vx*w2 + vz*w0) - f1*w1 + f3*w0*w2
            qq7 = a*vx + bq*(vy*w2 + vz*w1) + f1*w0 + f3*w1*w2
            qq8 = -amb*(vx*w0 + vy*w1) + e3*qu2*w2
            pq0 = ji0*qq0 + ji3*qq1 + ji6*qq2
            pq1 = ji1*qq0 + ji4*qq1 + ji7*qq2
            pq2 = ji2*qq0 + ji5*qq1 + ji8*qq2
            pq3 = ji0*qq3 + ji3*qq4 + ji6*qq5
            pq4 = ji1*qq3 + ji4*qq4 + ji7*qq5
            pq5 = ji2*qq3 + ji5*qq4 + ji8*qq5
            pq6 = ji0*qq6 + ji3*qq7 + ji6*qq8
            pq7 = ji1*qq6 + ji4*qq7 + ji7*qq8
            pq8 = ji2*qq6 + ji5*qq7 + ji8*qq8
            mq0 = -ji0*pq0 - ji1*pq3 - ji2*pq6
            mq1 = -ji0*pq1 - ji1*pq4 - ji2*pq7
            mq2 = -ji0*pq2 - ji1*pq5 - ji2*pq8
            mq3 = -ji3*pq0 - ji4*pq3 - ji5*pq6
            mq4 = -ji3*pq1 - ji4*pq4 - ji5*pq7
            mq5 = -ji3*pq2 - ji4*pq5 - ji5*pq8
            mq6 = -ji6*pq0 - ji7*pq3 - ji8*pq6
            mq7 = -ji6*pq1 - ji7*pq4 - ji8*pq7
            mq8 = -ji6*pq2 - ji7*pq5 - ji8*pq8
            J_b[0, j] = ji0
            J_b[1, j] = ji1
            J_b[2, j] = ji2
            J_b[6, j] = ji3
            J_b[7, j] = ji4
            J_b[8, j] = ji5
            J_b[12, j] = ji6
            J_b[13, j] = ji7
            J_b[14, j] = ji8
            J_b[18, j] = mq0
            J_b[19, j] = mq1
            J_b[20, j] = mq2
            J_b[21, j] = ji0
            J_b[22, j] = ji1
            J_b[23, j] = ji2
            J_b[24, j] = mq3
            J_b[25, j] = mq4
            J_b[26, j] = mq5
            J_b[27, j] = ji3
            J_b[28, j] = ji4
            J_b[29, j] = ji5
            J_b[30, j] = mq6
            J_b[31, j] = mq7
            J_b[32, j] = mq8
            J_b[33, j] = ji6
            J_b[34, j] = ji7
            J_b[35, j] = ji8
        for j in range(block):
            i = lo + j
            for col in range(36):
                J[i, col] = J_b[col, j]
    return bad


def se3_left_jacobian_inv_scalar(w0, w1, w2, vx, vy, vz):
    """J_l^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_left_jacobian's; |w| < 2 pi (checked by the API). Single-input path (floats in, one tuple of floats per output)."""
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
    t2_q = t2
    if (t2_q < 9.0):
        bq = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*((1/10888869450418352160768000000)*t2_q - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
        e1 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
        e3 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
    else:
        _3 = 2*K
        bq = b
        e1 = _3*(C - _3)/t2_q
        e3 = (a - 3.0*b)/t2_q
    amb = a - bq
    t2_c = t2
    if (t2_c < 1):
        c = t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*((77683/14101100039391805440000)*t2_c + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    else:
        c = (1/2)*(-C + 2*K)/(K*t2_c)
    dwv = vx*w0 + vy*w1 + vz*w2
    f1 = dwv*e1
    f3 = dwv*e3
    qc0 = -vy*w2 + vz*w1
    qc1 = vx*w2 - vz*w0
    qc2 = -vx*w1 + vy*w0
    qu0 = -qc1*w2 + qc2*w1
    qu1 = qc0*w2 - qc2*w0
    qu2 = -qc0*w1 + qc1*w0
    ji0 = c*(-w1*w1 - w2*w2) + 1
    ji1 = c*w0*w1 + (1/2)*w2
    ji2 = c*w0*w2 - 1/2*w1
    ji3 = c*w0*w1 - 1/2*w2
    ji4 = c*(-w0*w0 - w2*w2) + 1
    ji5 = c*w1*w2 + (1/2)*w0
    ji6 = c*w0*w2 + (1/2)*w1
    ji7 = c*w1*w2 - 1/2*w0
    ji8 = c*(-w0*w0 - w1*w1) + 1
    qq0 = -amb*(vy*w1 + vz*w2) + e3*qu0*w0
    qq1 = -a*vz + bq*(vx*w1 + vy*w0) - f1*w2 + f3*w0*w1
    qq2 = a*vy + bq*(vx*w2 + vz*w0) + f1*w1 + f3*w0*w2
    qq3 = a*vz + bq*(vx*w1 + vy*w0) + f1*w2 + f3*w0*w1
    qq4 = -amb*(vx*w0 + vz*w2) + e3*qu1*w1
    qq5 = -a*vx + bq*(vy*w2 + vz*w1) - f1*w0 + f3*w1*w2
    qq6 = -a*vy + bq*(vx*w2 + vz*w0) - f1*w1 + f3*w0*w2
    qq7 = a*vx + bq*(vy*w2 + vz*w1) + f1*w0 + f3*w1*w2
    qq8 = -amb*(vx*w0 + vy*w1) + e3*qu2*w2
    pq0 = ji0*qq0 + ji3*qq1 + ji6*qq2
    pq1 = ji1*qq0 + ji4*qq1 + ji7*qq2
    pq2 = ji2*qq0 + ji5*qq1 + ji8*qq2
    pq3 = ji0*qq3 + ji3*qq4 + ji6*qq5
    pq4 = ji1*qq3 + ji4*qq4 + ji7*qq5
    pq5 = ji2*qq3 + ji5*qq4 + ji8*qq5
    pq6 = ji0*qq6 + ji3*qq7 + ji6*qq8
    pq7 = ji1*qq6 + ji4*qq7 + ji7*qq8
    pq8 = ji2*qq6 + ji5*qq7 + ji8*qq8
    mq0 = -ji0*pq0 - ji1*pq3 - ji2*pq6
    mq1 = -ji0*pq1 - ji1*pq4 - ji2*pq7
    mq2 = -ji0*pq2 - ji1*pq5 - ji2*pq8
    mq3 = -ji3*pq0 - ji4*pq3 - ji5*pq6
    mq4 = -ji3*pq1 - ji4*pq4 - ji5*pq7
    mq5 = -ji3*pq2 - ji4*pq5 - ji5*pq8
    mq6 = -ji6*pq0 - ji7*pq3 - ji8*pq6
    mq7 = -ji6*pq1 - ji7*pq4 - ji8*pq7
    mq8 = -ji6*pq2 - ji7*pq5 - ji8*pq8
    return (ji0, ji1, ji2, 0, 0, 0, ji3, ji4, ji5, 0, 0, 0, ji6, ji7, ji8, 0, 0, 0, mq0, mq1, mq2, ji0, ji1, ji2, mq3, mq4, mq5, ji3, ji4, ji5, mq6, mq7, mq8, ji6, ji7, ji8),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_left_jacobian_inv_scalar_jit = jit(se3_left_jacobian_inv_scalar)


@jit
def se3_left_jacobian_inv_single(xi, atol, J):
    """J_l^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_left_jacobian's; |w| < 2 pi (checked by the API).

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs J (6, 6), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < 1e+50) & (abs(xi[1]) < 1e+50) & (abs(xi[2]) < 1e+50) & (abs(xi[3]) < 1e+50) & (abs(xi[4]) < 1e+50) & (abs(xi[5]) < 1e+50)):
        return False
    res = se3_left_jacobian_inv_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[0, 3] = res[0][3]
    J[0, 4] = res[0][4]
    J[0, 5] = res[0][5]
    J[1, 0] = res[0][6]
    J[1, 1] = res[0][7]
    J[1, 2] = res[0][8]
    J[1, 3] = res[0][9]
    J[1, 4] = res[0][10]
    J[1, 5] = res[0][11]
    J[2, 0] = res[0][12]
    J[2, 1] = res[0][13]
    J[2, 2] = res[0][14]
    J[2, 3] = res[0][15]
    J[2, 4] = res[0][16]
    J[2, 5] = res[0][17]
    J[3, 0] = res[0][18]
    J[3, 1] = res[0][19]
    J[3, 2] = res[0][20]
    J[3, 3] = res[0][21]
    J[3, 4] = res[0][22]
    J[3, 5] = res[0][23]
    J[4, 0] = res[0][24]
    J[4, 1] = res[0][25]
    J[4, 2] = res[0][26]
    J[4, 3] = res[0][27]
    J[4, 4] = res[0][28]
    J[4, 5] = res[0][29]
    J[5, 0] = res[0][30]
    J[5, 1] = res[0][31]
    J[5, 2] = res[0][32]
    J[5, 3] = res[0][33]
    J[5, 4] = res[0][34]
    J[5, 5] = res[0][35]
    return True



@jit
def se3_right_jacobian_inv(xi, J, atol=ATOL):
    """J_r^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_right_jacobian's; |w| < 2 pi (checked by the API).

    Batch path. Inputs xi (n, 6) (rows flattened C-order); outputs J (n, 36), written in place.
    Returns the number of rows whose inputs fail their rules (xi: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.se3.right_jacobian_inv_kernel``.
    """
    rows = xi.shape[0]
    bad = 0
    xi_b = np.empty((6, BLOCK + 8))
    J_b = np.empty((36, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(6):
                xi_b[col, j] = xi[i, col]
        for j in range(block):
            bad += not ((abs(xi_b[0, j]) < 1e+50) & (abs(xi_b[1, j]) < 1e+50) & (abs(xi_b[2, j]) < 1e+50) & (abs(xi_b[3, j]) < 1e+50) & (abs(xi_b[4, j]) < 1e+50) & (abs(xi_b[5, j]) < 1e+50))
        for j in range(block):
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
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
            J_b[3, j] = 0
            J_b[4, j] = 0
            J_b[5, j] = 0
            J_b[9, j] = 0
            J_b[10, j] = 0
            J_b[11, j] = 0
            J_b[15, j] = 0
            J_b[16, j] = 0
            J_b[17, j] = 0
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
            w0 = xi_b[0, j]
            w1 = xi_b[1, j]
            w2 = xi_b[2, j]
            vx = xi_b[3, j]
            vy = xi_b[4, j]
            vz = xi_b[5, j]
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
            t2_q = t2
            _c4 = (t2_q < 9.0)
            t2_q_t = t2_q if _c4 else 0
            t2_q_e = 1 if _c4 else t2_q
            bq_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*((1/10888869450418352160768000000)*t2_q_t - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
            e1_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q_t) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
            e3_then = t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(t2_q_t*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q_t) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
            _3 = 2*K
            bq_else = b
            e1_else = _3*(C - _3)/t2_q_e
            e3_else = (a - 3.0*b)/t2_q_e
            bq = bq_then if _c4 else bq_else
            e1 = e1_then if _c4 else e1_else
            e3 = e3_then if _c4 else e3_else
            amb = a - bq
            t2_c = t2
            _c5 = (t2_c < 1)
            t2_c_t = t2_c if _c5 else 0
            t2_c_e = 1 if _c5 else t2_c
            c_then = t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*(t2_c_t*((77683/14101100039391805440000)*t2_c_t + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
            c_else = (1/2)*(-C + 2*K)/(K*t2_c_e)
            c = c_then if _c5 else c_else
            dwv = vx*w0 + vy*w1 + vz*w2
            f1 = dwv*e1
            f3 = dwv*e3
            qc0 = -vy*w2 + vz*w1
            qc1 = vx*w2 - vz*w0
            qc2 = -vx*w1 + vy*w0
            qu0 = -qc1*w2 + qc2*w1
            qu1 = qc0*w2 - qc2*w0
            qu2 = -qc0*w1 + qc1*w0
            ji0 = c*(-w1*w1 - w2*w2) + 1
            ji1 = c*w0*w1 - 1/2*w2
            ji2 = c*w0*w2 + (1/2)*w1
            ji3 = c*w0*w1 + (1/2)*w2
            ji4 = c*(-w0*w0 - w2*w2) + 1
            ji5 = c*w1*w2 - 1/2*w0
            ji6 = c*w0*w2 - 1/2*w1
            ji7 = c*w1*w2 + (1/2)*w0
            ji8 = c*(-w0*w0 - w1*w1) + 1
            qq0 = -amb*(vy*w1 + vz*w2) + e3*qu0*w0
            qq1 = a*vz + bq*(vx*w1 + vy*w0) + f1*w2 + f3*w0*w1
            qq2 = -a*vy + bq*(vx*w2 + vz*w0) - f1*w1 + f3*w0*w2
            qq3 = -a*vz + bq*(vx*w1 + vy*w0) - f1*w2 + f3*w0*w1
            qq4 = -amb*(vx*w0 + vz*w2) + e3*qu1*w1
            qq5 = a*vx + bq*(vy*w2 + vz*w1) + f1*w0 + f3*w1*w2
            qq6 = a*vy + bq*(vx*w2 + vz*w0) + f1*w1 + f3*w0*w2
            qq7 = -a*vx + bq*(vy*w2 + vz*w1) - f1*w0 + f3*w1*w2
            qq8 = -amb*(vx*w0 + vy*w1) + e3*qu2*w2
            pq0 = ji0*qq0 + ji3*qq1 + ji6*qq2
            pq1 = ji1*qq0 + ji4*qq1 + ji7*qq2
            pq2 = ji2*qq0 + ji5*qq1 + ji8*qq2
            pq3 = ji0*qq3 + ji3*qq4 + ji6*qq5
            pq4 = ji1*qq3 + ji4*qq4 + ji7*qq5
            pq5 = ji2*qq3 + ji5*qq4 + ji8*qq5
            pq6 = ji0*qq6 + ji3*qq7 + ji6*qq8
            pq7 = ji1*qq6 + ji4*qq7 + ji7*qq8
            pq8 = ji2*qq6 + ji5*qq7 + ji8*qq8
            mq0 = -ji0*pq0 - ji1*pq3 - ji2*pq6
            mq1 = -ji0*pq1 - ji1*pq4 - ji2*pq7
            mq2 = -ji0*pq2 - ji1*pq5 - ji2*pq8
            mq3 = -ji3*pq0 - ji4*pq3 - ji5*pq6
            mq4 = -ji3*pq1 - ji4*pq4 - ji5*pq7
            mq5 = -ji3*pq2 - ji4*pq5 - ji5*pq8
            mq6 = -ji6*pq0 - ji7*pq3 - ji8*pq6
            mq7 = -ji6*pq1 - ji7*pq4 - ji8*pq7
            mq8 = -ji6*pq2 - ji7*pq5 - ji8*pq8
            J_b[0, j] = ji0
            J_b[1, j] = ji1
            J_b[2, j] = ji2
            J_b[6, j] = ji3
            J_b[7, j] = ji4
            J_b[8, j] = ji5
            J_b[12, j] = ji6
            J_b[13, j] = ji7
            J_b[14, j] = ji8
            J_b[18, j] = mq0
            J_b[19, j] = mq1
            J_b[20, j] = mq2
            J_b[21, j] = ji0
            J_b[22, j] = ji1
            J_b[23, j] = ji2
            J_b[24, j] = mq3
            J_b[25, j] = mq4
            J_b[26, j] = mq5
            J_b[27, j] = ji3
            J_b[28, j] = ji4
            J_b[29, j] = ji5
            J_b[30, j] = mq6
            J_b[31, j] = mq7
            J_b[32, j] = mq8
            J_b[33, j] = ji6
            J_b[34, j] = ji7
            J_b[35, j] = ji8
        for j in range(block):
            i = lo + j
            for col in range(36):
                J[i, col] = J_b[col, j]
    return bad


def se3_right_jacobian_inv_scalar(w0, w1, w2, vx, vy, vz):
    """J_r^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_right_jacobian's; |w| < 2 pi (checked by the API). Single-input path (floats in, one tuple of floats per output)."""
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
    t2_q = t2
    if (t2_q < 9.0):
        bq = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*((1/10888869450418352160768000000)*t2_q - 1/15511210043330985984000000) + 1/25852016738884976640000) - 1/51090942171709440000) + 1/121645100408832000) - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
        e1 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/16803810880275234816000000 - 1/11726474792758225403904000000*t2_q) - 1/28202200078783610880000) + 1/56200036388880384000) - 1/135161222676480000) + 1/400148356608000) - 1/1494484992000) + 1/7264857600) - 1/47900160) + 1/453600) - 1/6720) + 1/180) - 1/12
        e3 = t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(t2_q*(1/453702893767431340032000000 - 1/340067768989988536713216000000*t2_q) - 1/705055001969590272000000) + 1/1292600836944248832000) - 1/2838385676206080000) + 1/7602818775552000) - 1/25406244864000) + 1/108972864000) - 1/622702080) + 1/4989600) - 1/60480) + 1/1260) - 1/60
    else:
        _3 = 2*K
        bq = b
        e1 = _3*(C - _3)/t2_q
        e3 = (a - 3.0*b)/t2_q
    amb = a - bq
    t2_c = t2
    if (t2_c < 1):
        c = t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*(t2_c*((77683/14101100039391805440000)*t2_c + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    else:
        c = (1/2)*(-C + 2*K)/(K*t2_c)
    dwv = vx*w0 + vy*w1 + vz*w2
    f1 = dwv*e1
    f3 = dwv*e3
    qc0 = -vy*w2 + vz*w1
    qc1 = vx*w2 - vz*w0
    qc2 = -vx*w1 + vy*w0
    qu0 = -qc1*w2 + qc2*w1
    qu1 = qc0*w2 - qc2*w0
    qu2 = -qc0*w1 + qc1*w0
    ji0 = c*(-w1*w1 - w2*w2) + 1
    ji1 = c*w0*w1 - 1/2*w2
    ji2 = c*w0*w2 + (1/2)*w1
    ji3 = c*w0*w1 + (1/2)*w2
    ji4 = c*(-w0*w0 - w2*w2) + 1
    ji5 = c*w1*w2 - 1/2*w0
    ji6 = c*w0*w2 - 1/2*w1
    ji7 = c*w1*w2 + (1/2)*w0
    ji8 = c*(-w0*w0 - w1*w1) + 1
    qq0 = -amb*(vy*w1 + vz*w2) + e3*qu0*w0
    qq1 = a*vz + bq*(vx*w1 + vy*w0) + f1*w2 + f3*w0*w1
    qq2 = -a*vy + bq*(vx*w2 + vz*w0) - f1*w1 + f3*w0*w2
    qq3 = -a*vz + bq*(vx*w1 + vy*w0) - f1*w2 + f3*w0*w1
    qq4 = -amb*(vx*w0 + vz*w2) + e3*qu1*w1
    qq5 = a*vx + bq*(vy*w2 + vz*w1) + f1*w0 + f3*w1*w2
    qq6 = a*vy + bq*(vx*w2 + vz*w0) + f1*w1 + f3*w0*w2
    qq7 = -a*vx + bq*(vy*w2 + vz*w1) - f1*w0 + f3*w1*w2
    qq8 = -amb*(vx*w0 + vy*w1) + e3*qu2*w2
    pq0 = ji0*qq0 + ji3*qq1 + ji6*qq2
    pq1 = ji1*qq0 + ji4*qq1 + ji7*qq2
    pq2 = ji2*qq0 + ji5*qq1 + ji8*qq2
    pq3 = ji0*qq3 + ji3*qq4 + ji6*qq5
    pq4 = ji1*qq3 + ji4*qq4 + ji7*qq5
    pq5 = ji2*qq3 + ji5*qq4 + ji8*qq5
    pq6 = ji0*qq6 + ji3*qq7 + ji6*qq8
    pq7 = ji1*qq6 + ji4*qq7 + ji7*qq8
    pq8 = ji2*qq6 + ji5*qq7 + ji8*qq8
    mq0 = -ji0*pq0 - ji1*pq3 - ji2*pq6
    mq1 = -ji0*pq1 - ji1*pq4 - ji2*pq7
    mq2 = -ji0*pq2 - ji1*pq5 - ji2*pq8
    mq3 = -ji3*pq0 - ji4*pq3 - ji5*pq6
    mq4 = -ji3*pq1 - ji4*pq4 - ji5*pq7
    mq5 = -ji3*pq2 - ji4*pq5 - ji5*pq8
    mq6 = -ji6*pq0 - ji7*pq3 - ji8*pq6
    mq7 = -ji6*pq1 - ji7*pq4 - ji8*pq7
    mq8 = -ji6*pq2 - ji7*pq5 - ji8*pq8
    return (ji0, ji1, ji2, 0, 0, 0, ji3, ji4, ji5, 0, 0, 0, ji6, ji7, ji8, 0, 0, 0, mq0, mq1, mq2, ji0, ji1, ji2, mq3, mq4, mq5, ji3, ji4, ji5, mq6, mq7, mq8, ji6, ji7, ji8),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
se3_right_jacobian_inv_scalar_jit = jit(se3_right_jacobian_inv_scalar)


@jit
def se3_right_jacobian_inv_single(xi, atol, J):
    """J_r^-1 = [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] with the SO(3) inverse J^-1 and Q as se3_right_jacobian's; |w| < 2 pi (checked by the API).

    Single-input path, compiled. Inputs xi (6,), screened by their rules; outputs J (6, 6), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not ((abs(xi[0]) < 1e+50) & (abs(xi[1]) < 1e+50) & (abs(xi[2]) < 1e+50) & (abs(xi[3]) < 1e+50) & (abs(xi[4]) < 1e+50) & (abs(xi[5]) < 1e+50)):
        return False
    res = se3_right_jacobian_inv_scalar_jit(xi[0], xi[1], xi[2], xi[3], xi[4], xi[5])
    J[0, 0] = res[0][0]
    J[0, 1] = res[0][1]
    J[0, 2] = res[0][2]
    J[0, 3] = res[0][3]
    J[0, 4] = res[0][4]
    J[0, 5] = res[0][5]
    J[1, 0] = res[0][6]
    J[1, 1] = res[0][7]
    J[1, 2] = res[0][8]
    J[1, 3] = res[0][9]
    J[1, 4] = res[0][10]
    J[1, 5] = res[0][11]
    J[2, 0] = res[0][12]
    J[2, 1] = res[0][13]
    J[2, 2] = res[0][14]
    J[2, 3] = res[0][15]
    J[2, 4] = res[0][16]
    J[2, 5] = res[0][17]
    J[3, 0] = res[0][18]
    J[3, 1] = res[0][19]
    J[3, 2] = res[0][20]
    J[3, 3] = res[0][21]
    J[3, 4] = res[0][22]
    J[3, 5] = res[0][23]
    J[4, 0] = res[0][24]
    J[4, 1] = res[0][25]
    J[4, 2] = res[0][26]
    J[4, 3] = res[0][27]
    J[4, 4] = res[0][28]
    J[4, 5] = res[0][29]
    J[5, 0] = res[0][30]
    J[5, 1] = res[0][31]
    J[5, 2] = res[0][32]
    J[5, 3] = res[0][33]
    J[5, 4] = res[0][34]
    J[5, 5] = res[0][35]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'se3_hat': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(),)),), outputs=(('X', (4, 4)),)),
    'se3_exp': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(1e+16, 'rotation vectors are exact only below it: reduce the angle modulo 2 pi first'),)),), outputs=(('T', (4, 4)),)),
    'se3_log_rt': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())), Arg(name='t', shape=(3,), rules=(Finite(),))), outputs=(('xi', (6,)),)),
    'se3_adjoint_rt': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())), Arg(name='t', shape=(3,), rules=(Finite(),))), outputs=(('Ad', (6, 6)),)),
    'se3_left_jacobian': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(1e+50),)),), outputs=(('J', (6, 6)),)),
    'se3_right_jacobian': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(1e+50),)),), outputs=(('J', (6, 6)),)),
    'se3_left_jacobian_inv': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(1e+50),)),), outputs=(('J', (6, 6)),)),
    'se3_right_jacobian_inv': Signature(inputs=(Arg(name='xi', shape=(6,), rules=(Finite(1e+50),)),), outputs=(('J', (6, 6)),)),
}
