# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/so3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): 9539a771ea5cc8ac54ab776eadc020d71ef91911a50a58187d4b380c6b6087be
# sha256 of this file without this line: 4d7c4421a399d0e17de6444ae1343c157e3591a69d30711b7c44dccefb296296
"""Generated kernels: hat, exp_map, log_map, rotation_residual, angle_between."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, Signature, screen_one

BLOCK = 512


@jit
def hat(w, S, atol=ATOL):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs S (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.so3.hat_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(w[i, 0]) < math.inf) & (abs(w[i, 1]) < math.inf) & (abs(w[i, 2]) < math.inf))
        w0 = w[i, 0]
        w1 = w[i, 1]
        w2 = w[i, 2]
        S[i, 0] = 0
        S[i, 1] = -w2
        S[i, 2] = w1
        S[i, 3] = w2
        S[i, 4] = 0
        S[i, 5] = -w0
        S[i, 6] = -w1
        S[i, 7] = w0
        S[i, 8] = 0
    return bad


def hat_scalar(w0, w1, w2):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v. Single-input path (floats in, one tuple of floats per output)."""
    return (0, -w2, w1, w2, 0, -w0, -w1, w0, 0),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
hat_scalar_jit = jit(hat_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_hat_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def hat_single(w, atol, S):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v.

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs S (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _hat_plan[0], atol)):
        return False
    res = hat_scalar_jit(w[0], w[1], w[2])
    S[0, 0] = res[0][0]
    S[0, 1] = res[0][1]
    S[0, 2] = res[0][2]
    S[1, 0] = res[0][3]
    S[1, 1] = res[0][4]
    S[1, 2] = res[0][5]
    S[2, 0] = res[0][6]
    S[2, 1] = res[0][7]
    S[2, 2] = res[0][8]
    return True



@jit
def exp_map(w, R, atol=ATOL):
    """R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.so3.exp_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+16) & (abs(w_b[1, j]) < 1e+16) & (abs(w_b[2, j]) < 1e+16))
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
            _2 = 2*C
            _3 = _2*x2
            _4 = _2*x1
            _5 = 2*x0
            _6 = _2*x0
            R_b[0, j] = d0_3
            R_b[1, j] = -_3 + 2*x0*x1
            R_b[2, j] = _4 + _5*x2
            R_b[3, j] = _3 + _5*x1
            R_b[4, j] = d1_3
            R_b[5, j] = -_6 + 2*x1*x2
            R_b[6, j] = -_4 + 2*x0*x2
            R_b[7, j] = _6 + 2*x1*x2
            R_b[8, j] = d2_3
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def exp_map_scalar(w0, w1, w2):
    """R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double. Single-input path (floats in, one tuple of floats per output)."""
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
    _2 = 2*C
    _3 = _2*x2
    _4 = _2*x1
    _5 = 2*x0
    _6 = _2*x0
    return (d0_3, -_3 + 2*x0*x1, _4 + _5*x2, _3 + _5*x1, d1_3, -_6 + 2*x1*x2, -_4 + 2*x0*x2, _6 + 2*x1*x2, d2_3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
exp_map_scalar_jit = jit(exp_map_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_exp_map_plan = ((np.array([0], np.int64), np.array([1e+16], np.float64)),)


@jit
def exp_map_single(w, atol, R):
    """R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double.

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _exp_map_plan[0], atol)):
        return False
    res = exp_map_scalar_jit(w[0], w[1], w[2])
    R[0, 0] = res[0][0]
    R[0, 1] = res[0][1]
    R[0, 2] = res[0][2]
    R[1, 0] = res[0][3]
    R[1, 1] = res[0][4]
    R[1, 2] = res[0][5]
    R[2, 0] = res[0][6]
    R[2, 1] = res[0][7]
    R[2, 2] = res[0][8]
    return True



@jit
def log_map(R, w, atol=ATOL):
    """w = theta v, theta = atan2(|vee(R - R^T)|/2, (tr R - 1)/2), v along vee(R - R^T) (near pi: the symmetric part's pivot column); |w| <= pi.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs w (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.so3.log_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    w_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((16, BLOCK + 8))
    cross_bool_b = np.empty((2, BLOCK + 8), np.bool_)
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R_b[0, j], R_b[1, j], R_b[2, j], R_b[3, j], R_b[4, j], R_b[5, j], R_b[6, j], R_b[7, j], R_b[8, j])
            bad += not ((_err_R0 <= atol) & (_det_R0 > 0))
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
            w1 = w1_then if _c13 else w1_else
            w2 = w2_then if _c13 else w2_else
            w_b[0, j] = w0
            w_b[1, j] = w1
            w_b[2, j] = w2
        for j in range(block):
            i = lo + j
            for col in range(3):
                w[i, col] = w_b[col, j]
    return bad


def log_map_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """w = theta v, theta = atan2(|vee(R - R^T)|/2, (tr R - 1)/2), v along vee(R - R^T) (near pi: the symmetric part's pivot column); |w| <= pi. Single-input path (floats in, one tuple of floats per output)."""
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
    return (w0, w1, w2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
log_map_scalar_jit = jit(log_map_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_log_map_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def log_map_single(R, atol, w):
    """w = theta v, theta = atan2(|vee(R - R^T)|/2, (tr R - 1)/2), v along vee(R - R^T) (near pi: the symmetric part's pivot column); |w| <= pi.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs w (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _log_map_plan[0], atol)):
        return False
    res = log_map_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    w[0] = res[0][0]
    w[1] = res[0][1]
    w[2] = res[0][2]
    return True



@jit
def rotation_residual(R, err, det, atol=ATOL):
    """(|R R^T - I|_F, det R)

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs err (n,), det (n,), written in place.
    Returns the number of rows whose inputs fail their rules (R: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.so3.residual_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(R[i, 0]) < math.inf) & (abs(R[i, 1]) < math.inf) & (abs(R[i, 2]) < math.inf) & (abs(R[i, 3]) < math.inf) & (abs(R[i, 4]) < math.inf) & (abs(R[i, 5]) < math.inf) & (abs(R[i, 6]) < math.inf) & (abs(R[i, 7]) < math.inf) & (abs(R[i, 8]) < math.inf))
        r00 = R[i, 0]
        r01 = R[i, 1]
        r02 = R[i, 2]
        r10 = R[i, 3]
        r11 = R[i, 4]
        r12 = R[i, 5]
        r20 = R[i, 6]
        r21 = R[i, 7]
        r22 = R[i, 8]
        err[i] = math.sqrt(2*(r00*r10 + r01*r11 + r02*r12)*(r00*r10 + r01*r11 + r02*r12) + 2*(r00*r20 + r01*r21 + r02*r22)*(r00*r20 + r01*r21 + r02*r22) + 2*(r10*r20 + r11*r21 + r12*r22)*(r10*r20 + r11*r21 + r12*r22) + (r00*r00 + r01*r01 + r02*r02 - 1)*(r00*r00 + r01*r01 + r02*r02 - 1) + (r10*r10 + r11*r11 + r12*r12 - 1)*(r10*r10 + r11*r11 + r12*r12 - 1) + (r20*r20 + r21*r21 + r22*r22 - 1)*(r20*r20 + r21*r21 + r22*r22 - 1))
        det[i] = r00*r11*r22 - r00*r12*r21 - r01*r10*r22 + r01*r12*r20 + r02*r10*r21 - r02*r11*r20
    return bad


def rotation_residual_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(|R R^T - I|_F, det R) Single-input path (floats in, one tuple of floats per output)."""
    return (math.sqrt(2*(r00*r10 + r01*r11 + r02*r12)*(r00*r10 + r01*r11 + r02*r12) + 2*(r00*r20 + r01*r21 + r02*r22)*(r00*r20 + r01*r21 + r02*r22) + 2*(r10*r20 + r11*r21 + r12*r22)*(r10*r20 + r11*r21 + r12*r22) + (r00*r00 + r01*r01 + r02*r02 - 1)*(r00*r00 + r01*r01 + r02*r02 - 1) + (r10*r10 + r11*r11 + r12*r12 - 1)*(r10*r10 + r11*r11 + r12*r12 - 1) + (r20*r20 + r21*r21 + r22*r22 - 1)*(r20*r20 + r21*r21 + r22*r22 - 1)),), (r00*r11*r22 - r00*r12*r21 - r01*r10*r22 + r01*r12*r20 + r02*r10*r21 - r02*r11*r20,)


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
rotation_residual_scalar_jit = jit(rotation_residual_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_rotation_residual_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def rotation_residual_single(R, atol, err, det):
    """(|R R^T - I|_F, det R)

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs err (), det (), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _rotation_residual_plan[0], atol)):
        return False
    res = rotation_residual_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    err[()] = res[0][0]
    det[()] = res[1][0]
    return True



@jit
def angle_between(R1, R2, angle, atol=ATOL):
    """theta = 2 atan2(|D|_F^2, 2 |vee(R1^T D - D^T R1)|), D = R2 - R1 (below |D|_F^2 = 1/4: atan2(|vee(...)|, 2 - |D|_F^2/2)), in double-double: the angle in [0, pi] of R1^T R2.

    Batch path. Inputs R1 (n, 3, 3), R2 (n, 3, 3) (rows flattened C-order); outputs angle (n,), written in place.
    Returns the number of rows whose inputs fail their rules (R1: IsRotation; R2: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.so3.distance_kernel``.
    """
    rows = R1.shape[0]
    bad = 0
    R1_b = np.empty((9, BLOCK + 8))
    R2_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((48, BLOCK + 8))
    cross_bool_b = np.empty((3, BLOCK + 8), np.bool_)
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R1_b[col, j] = R1[i, col]
            for col in range(9):
                R2_b[col, j] = R2[i, col]
        for j in range(block):
            (_err_R10,), (_det_R10,) = rotation_residual_scalar_jit(R1_b[0, j], R1_b[1, j], R1_b[2, j], R1_b[3, j], R1_b[4, j], R1_b[5, j], R1_b[6, j], R1_b[7, j], R1_b[8, j])
            (_err_R20,), (_det_R20,) = rotation_residual_scalar_jit(R2_b[0, j], R2_b[1, j], R2_b[2, j], R2_b[3, j], R2_b[4, j], R2_b[5, j], R2_b[6, j], R2_b[7, j], R2_b[8, j])
            bad += not ((_err_R10 <= atol) & (_det_R10 > 0) & (_err_R20 <= atol) & (_det_R20 > 0))
        for j in range(block):
            r00 = R1_b[0, j]
            r01 = R1_b[1, j]
            r02 = R1_b[2, j]
            r10 = R1_b[3, j]
            r11 = R1_b[4, j]
            r12 = R1_b[5, j]
            r20 = R1_b[6, j]
            r21 = R1_b[7, j]
            r22 = R1_b[8, j]
            q00 = R2_b[0, j]
            q01 = R2_b[1, j]
            q02 = R2_b[2, j]
            q10 = R2_b[3, j]
            q11 = R2_b[4, j]
            q12 = R2_b[5, j]
            q20 = R2_b[6, j]
            q21 = R2_b[7, j]
            q22 = R2_b[8, j]
            dn0 = -r00
            dd0_s = dn0 + q00
            dd0_bb = dd0_s - q00
            dd0_t1 = -dd0_bb + dd0_s
            dd0_t2 = -dd0_t1 + q00
            dd0_t3 = -dd0_bb + dn0
            dd0_e = dd0_t2 + dd0_t3
            dh0 = dd0_s
            cross_b[0, j] = dh0
            dl0 = dd0_e
            cross_b[1, j] = dl0
            dn1 = -r01
            dd1_s = dn1 + q01
            dd1_bb = dd1_s - q01
            dd1_t1 = -dd1_bb + dd1_s
            dd1_t2 = -dd1_t1 + q01
            dd1_t3 = -dd1_bb + dn1
            dd1_e = dd1_t2 + dd1_t3
            dh1 = dd1_s
            cross_b[2, j] = dh1
            dl1 = dd1_e
            cross_b[3, j] = dl1
            dn2 = -r02
            dd2_s = dn2 + q02
            dd2_bb = dd2_s - q02
            dd2_t1 = -dd2_bb + dd2_s
            dd2_t2 = -dd2_t1 + q02
            dd2_t3 = -dd2_bb + dn2
            dd2_e = dd2_t2 + dd2_t3
            dh2 = dd2_s
            cross_b[4, j] = dh2
            dl2 = dd2_e
            cross_b[5, j] = dl2
            dn3 = -r10
            dd3_s = dn3 + q10
            dd3_bb = dd3_s - q10
            dd3_t1 = -dd3_bb + dd3_s
            dd3_t2 = -dd3_t1 + q10
            dd3_t3 = -dd3_bb + dn3
            dd3_e = dd3_t2 + dd3_t3
            dh3 = dd3_s
            cross_b[6, j] = dh3
            dl3 = dd3_e
            cross_b[7, j] = dl3
            dn4 = -r11
            dd4_s = dn4 + q11
            dd4_bb = dd4_s - q11
            dd4_t1 = -dd4_bb + dd4_s
            dd4_t2 = -dd4_t1 + q11
            dd4_t3 = -dd4_bb + dn4
            dd4_e = dd4_t2 + dd4_t3
            dh4 = dd4_s
            cross_b[8, j] = dh4
            dl4 = dd4_e
            cross_b[9, j] = dl4
            dn5 = -r12
            dd5_s = dn5 + q12
            dd5_bb = dd5_s - q12
            dd5_t1 = -dd5_bb + dd5_s
            dd5_t2 = -dd5_t1 + q12
            dd5_t3 = -dd5_bb + dn5
            dd5_e = dd5_t2 + dd5_t3
            dh5 = dd5_s
            cross_b[10, j] = dh5
            dl5 = dd5_e
            cross_b[11, j] = dl5
            dn6 = -r20
            dd6_s = dn6 + q20
            dd6_bb = dd6_s - q20
            dd6_t1 = -dd6_bb + dd6_s
            dd6_t2 = -dd6_t1 + q20
            dd6_t3 = -dd6_bb + dn6
            dd6_e = dd6_t2 + dd6_t3
            dh6 = dd6_s
            cross_b[12, j] = dh6
            dl6 = dd6_e
            cross_b[13, j] = dl6
            dn7 = -r21
            dd7_s = dn7 + q21
            dd7_bb = dd7_s - q21
            dd7_t1 = -dd7_bb + dd7_s
            dd7_t2 = -dd7_t1 + q21
            dd7_t3 = -dd7_bb + dn7
            dd7_e = dd7_t2 + dd7_t3
            dh7 = dd7_s
            cross_b[14, j] = dh7
            dl7 = dd7_e
            cross_b[15, j] = dl7
            dn8 = -r22
            dd8_s = dn8 + q22
            dd8_bb = dd8_s - q22
            dd8_t1 = -dd8_bb + dd8_s
            dd8_t2 = -dd8_t1 + q22
            dd8_t3 = -dd8_bb + dn8
            dd8_e = dd8_t2 + dd8_t3
            dh8 = dd8_s
            cross_b[16, j] = dh8
            dl8 = dd8_e
            cross_b[17, j] = dl8
            ap00_p = dh1*r02
            ap00_e = _trig.fma(r02, dh1, -ap00_p)
            ap01_p = dh4*r12
            ap01_e = _trig.fma(r12, dh4, -ap01_p)
            ap0s1_s = ap00_p + ap01_p
            ap0s1_bb = -ap00_p + ap0s1_s
            ap0s1_t1 = -ap0s1_bb + ap0s1_s
            ap0s1_t2 = ap00_p - ap0s1_t1
            ap0s1_t3 = ap01_p - ap0s1_bb
            ap0s1_e = ap0s1_t2 + ap0s1_t3
            ap02_p = dh7*r22
            ap02_e = _trig.fma(r22, dh7, -ap02_p)
            ap0s2_s = ap02_p + ap0s1_s
            ap0s2_bb = -ap0s1_s + ap0s2_s
            ap0s2_t1 = -ap0s2_bb + ap0s2_s
            ap0s2_t2 = ap0s1_s - ap0s2_t1
            ap0s2_t3 = ap02_p - ap0s2_bb
            ap0s2_e = ap0s2_t2 + ap0s2_t3
            ap03_p = dh2*r01
            ap03_e = _trig.fma(r01, dh2, -ap03_p)
            ap03_n = -ap03_p
            ap03_ne = -ap03_e
            ap0s3_s = ap03_n + ap0s2_s
            ap0s3_bb = -ap0s2_s + ap0s3_s
            ap0s3_t1 = -ap0s3_bb + ap0s3_s
            ap0s3_t2 = ap0s2_s - ap0s3_t1
            ap0s3_t3 = ap03_n - ap0s3_bb
            ap0s3_e = ap0s3_t2 + ap0s3_t3
            ap04_p = dh5*r11
            ap04_e = _trig.fma(r11, dh5, -ap04_p)
            ap04_n = -ap04_p
            ap04_ne = -ap04_e
            ap0s4_s = ap04_n + ap0s3_s
            ap0s4_bb = -ap0s3_s + ap0s4_s
            ap0s4_t1 = -ap0s4_bb + ap0s4_s
            ap0s4_t2 = ap0s3_s - ap0s4_t1
            ap0s4_t3 = ap04_n - ap0s4_bb
            ap0s4_e = ap0s4_t2 + ap0s4_t3
            ap05_p = dh8*r21
            ap05_e = _trig.fma(r21, dh8, -ap05_p)
            ap05_n = -ap05_p
            ap05_ne = -ap05_e
            ap0s5_s = ap05_n + ap0s4_s
            ap0s5_bb = -ap0s4_s + ap0s5_s
            ap0s5_t1 = -ap0s5_bb + ap0s5_s
            ap0s5_t2 = ap0s4_s - ap0s5_t1
            ap0s5_t3 = ap05_n - ap0s5_bb
            ap0s5_e = ap0s5_t2 + ap0s5_t3
            ap0_l0 = ap00_e + ap01_e
            ap0_l1 = ap0_l0 + ap0s1_e
            ap0_l2 = ap02_e + ap0_l1
            ap0_l3 = ap0_l2 + ap0s2_e
            ap0_l4 = ap03_ne + ap0_l3
            ap0_l5 = ap0_l4 + ap0s3_e
            ap0_l6 = ap04_ne + ap0_l5
            ap0_l7 = ap0_l6 + ap0s4_e
            ap0_l8 = ap05_ne + ap0_l7
            ap0_l9 = ap0_l8 + ap0s5_e
            ap0_l10 = ap0_l9 + dl1*r02
            ap0_l11 = ap0_l10 + dl4*r12
            ap0_l12 = ap0_l11 + dl7*r22
            ap0_l13 = ap0_l12 - dl2*r01
            ap0_l14 = ap0_l13 - dl5*r11
            ap0_l15 = ap0_l14 - dl8*r21
            da0 = ap0_l15 + ap0s5_s
            cross_b[18, j] = da0
            ap10_p = dh2*r00
            ap10_e = _trig.fma(r00, dh2, -ap10_p)
            ap11_p = dh5*r10
            ap11_e = _trig.fma(r10, dh5, -ap11_p)
            ap1s1_s = ap10_p + ap11_p
            ap1s1_bb = -ap10_p + ap1s1_s
            ap1s1_t1 = -ap1s1_bb + ap1s1_s
            ap1s1_t2 = ap10_p - ap1s1_t1
            ap1s1_t3 = ap11_p - ap1s1_bb
            ap1s1_e = ap1s1_t2 + ap1s1_t3
            ap12_p = dh8*r20
            ap12_e = _trig.fma(r20, dh8, -ap12_p)
            ap1s2_s = ap12_p + ap1s1_s
            ap1s2_bb = -ap1s1_s + ap1s2_s
            ap1s2_t1 = -ap1s2_bb + ap1s2_s
            ap1s2_t2 = ap1s1_s - ap1s2_t1
            ap1s2_t3 = ap12_p - ap1s2_bb
            ap1s2_e = ap1s2_t2 + ap1s2_t3
            ap13_p = dh0*r02
            ap13_e = _trig.fma(r02, dh0, -ap13_p)
            ap13_n = -ap13_p
            ap13_ne = -ap13_e
            ap1s3_s = ap13_n + ap1s2_s
            ap1s3_bb = -ap1s2_s + ap1s3_s
            ap1s3_t1 = -ap1s3_bb + ap1s3_s
            ap1s3_t2 = ap1s2_s - ap1s3_t1
            ap1s3_t3 = ap13_n - ap1s3_bb
            ap1s3_e = ap1s3_t2 + ap1s3_t3
            ap14_p = dh3*r12
            ap14_e = _trig.fma(r12, dh3, -ap14_p)
            ap14_n = -ap14_p
            ap14_ne = -ap14_e
            ap1s4_s = ap14_n + ap1s3_s
            ap1s4_bb = -ap1s3_s + ap1s4_s
            ap1s4_t1 = -ap1s4_bb + ap1s4_s
            ap1s4_t2 = ap1s3_s - ap1s4_t1
            ap1s4_t3 = ap14_n - ap1s4_bb
            ap1s4_e = ap1s4_t2 + ap1s4_t3
            ap15_p = dh6*r22
            ap15_e = _trig.fma(r22, dh6, -ap15_p)
            ap15_n = -ap15_p
            ap15_ne = -ap15_e
            ap1s5_s = ap15_n + ap1s4_s
            ap1s5_bb = -ap1s4_s + ap1s5_s
            ap1s5_t1 = -ap1s5_bb + ap1s5_s
            ap1s5_t2 = ap1s4_s - ap1s5_t1
            ap1s5_t3 = ap15_n - ap1s5_bb
            ap1s5_e = ap1s5_t2 + ap1s5_t3
            ap1_l0 = ap10_e + ap11_e
            ap1_l1 = ap1_l0 + ap1s1_e
            ap1_l2 = ap12_e + ap1_l1
            ap1_l3 = ap1_l2 + ap1s2_e
            ap1_l4 = ap13_ne + ap1_l3
            ap1_l5 = ap1_l4 + ap1s3_e
            ap1_l6 = ap14_ne + ap1_l5
            ap1_l7 = ap1_l6 + ap1s4_e
            ap1_l8 = ap15_ne + ap1_l7
            ap1_l9 = ap1_l8 + ap1s5_e
            ap1_l10 = ap1_l9 + dl2*r00
            ap1_l11 = ap1_l10 + dl5*r10
            ap1_l12 = ap1_l11 + dl8*r20
            ap1_l13 = ap1_l12 - dl0*r02
            ap1_l14 = ap1_l13 - dl3*r12
            ap1_l15 = ap1_l14 - dl6*r22
            da1 = ap1_l15 + ap1s5_s
            cross_b[19, j] = da1
            ap20_p = dh0*r01
            ap20_e = _trig.fma(r01, dh0, -ap20_p)
            ap21_p = dh3*r11
            ap21_e = _trig.fma(r11, dh3, -ap21_p)
            ap2s1_s = ap20_p + ap21_p
            ap2s1_bb = -ap20_p + ap2s1_s
            ap2s1_t1 = -ap2s1_bb + ap2s1_s
            ap2s1_t2 = ap20_p - ap2s1_t1
            ap2s1_t3 = ap21_p - ap2s1_bb
            ap2s1_e = ap2s1_t2 + ap2s1_t3
            ap22_p = dh6*r21
            ap22_e = _trig.fma(r21, dh6, -ap22_p)
            ap2s2_s = ap22_p + ap2s1_s
            ap2s2_bb = -ap2s1_s + ap2s2_s
            ap2s2_t1 = -ap2s2_bb + ap2s2_s
            ap2s2_t2 = ap2s1_s - ap2s2_t1
            ap2s2_t3 = ap22_p - ap2s2_bb
            ap2s2_e = ap2s2_t2 + ap2s2_t3
            ap23_p = dh1*r00
            ap23_e = _trig.fma(r00, dh1, -ap23_p)
            ap23_n = -ap23_p
            ap23_ne = -ap23_e
            ap2s3_s = ap23_n + ap2s2_s
            ap2s3_bb = -ap2s2_s + ap2s3_s
            ap2s3_t1 = -ap2s3_bb + ap2s3_s
            ap2s3_t2 = ap2s2_s - ap2s3_t1
            ap2s3_t3 = ap23_n - ap2s3_bb
            ap2s3_e = ap2s3_t2 + ap2s3_t3
            ap24_p = dh4*r10
            ap24_e = _trig.fma(r10, dh4, -ap24_p)
            ap24_n = -ap24_p
            ap24_ne = -ap24_e
            ap2s4_s = ap24_n + ap2s3_s
            ap2s4_bb = -ap2s3_s + ap2s4_s
            ap2s4_t1 = -ap2s4_bb + ap2s4_s
            ap2s4_t2 = ap2s3_s - ap2s4_t1
            ap2s4_t3 = ap24_n - ap2s4_bb
            ap2s4_e = ap2s4_t2 + ap2s4_t3
            ap25_p = dh7*r20
            ap25_e = _trig.fma(r20, dh7, -ap25_p)
            ap25_n = -ap25_p
            ap25_ne = -ap25_e
            ap2s5_s = ap25_n + ap2s4_s
            ap2s5_bb = -ap2s4_s + ap2s5_s
            ap2s5_t1 = -ap2s5_bb + ap2s5_s
            ap2s5_t2 = ap2s4_s - ap2s5_t1
            ap2s5_t3 = ap25_n - ap2s5_bb
            ap2s5_e = ap2s5_t2 + ap2s5_t3
            ap2_l0 = ap20_e + ap21_e
            ap2_l1 = ap2_l0 + ap2s1_e
            ap2_l2 = ap22_e + ap2_l1
            ap2_l3 = ap2_l2 + ap2s2_e
            ap2_l4 = ap23_ne + ap2_l3
            ap2_l5 = ap2_l4 + ap2s3_e
            ap2_l6 = ap24_ne + ap2_l5
            ap2_l7 = ap2_l6 + ap2s4_e
            ap2_l8 = ap25_ne + ap2_l7
            ap2_l9 = ap2_l8 + ap2s5_e
            ap2_l10 = ap2_l9 + dl0*r01
            ap2_l11 = ap2_l10 + dl3*r11
            ap2_l12 = ap2_l11 + dl6*r21
            ap2_l13 = ap2_l12 - dl1*r00
            ap2_l14 = ap2_l13 - dl4*r10
            ap2_l15 = ap2_l14 - dl7*r20
            da2 = ap2_l15 + ap2s5_s
            cross_b[20, j] = da2
            ch0_p = dh0*dh0
            cross_b[21, j] = ch0_p
            ch1_p = dh1*dh1
            cross_b[22, j] = ch1_p
            ch2_p = dh2*dh2
            cross_b[23, j] = ch2_p
            ch3_p = dh3*dh3
            cross_b[24, j] = ch3_p
            ch4_p = dh4*dh4
            cross_b[25, j] = ch4_p
            ch5_p = dh5*dh5
            cross_b[26, j] = ch5_p
            ch6_p = dh6*dh6
            cross_b[27, j] = ch6_p
            ch7_p = dh7*dh7
            cross_b[28, j] = ch7_p
            ch8_p = dh8*dh8
            cross_b[29, j] = ch8_p
            chs0_s = ch0_p + ch1_p
            cross_b[30, j] = chs0_s
            chs1_s = ch2_p + chs0_s
            cross_b[31, j] = chs1_s
            chs2_s = ch3_p + chs1_s
            cross_b[32, j] = chs2_s
            chs3_s = ch4_p + chs2_s
            cross_b[33, j] = chs3_s
            chs4_s = ch5_p + chs3_s
            cross_b[34, j] = chs4_s
            chs5_s = ch6_p + chs4_s
            cross_b[35, j] = chs5_s
            chs6_s = ch7_p + chs5_s
            cross_b[36, j] = chs6_s
            chs7_s = ch8_p + chs6_s
            cross_b[37, j] = chs7_s
            an0_p = da0*da0
            cross_b[38, j] = an0_p
            an1_p = da1*da1
            cross_b[39, j] = an1_p
            an2_p = da2*da2
            cross_b[40, j] = an2_p
            ans0_s = an0_p + an1_p
            cross_b[41, j] = ans0_s
            ans1_s = an2_p + ans0_s
            cross_b[42, j] = ans1_s
            _c1 = (ans1_s > 0)
            cross_bool_b[0, j] = _c1
            an_g_then = ans1_s
            an_g_else = 1
            an_g = an_g_then if _c1 else an_g_else
            cross_b[43, j] = an_g
            as_r = math.sqrt(an_g)
            cross_b[44, j] = as_r
            _c2 = (ans1_s > 0)
            cross_bool_b[1, j] = _c2
            sk_then = as_r
            sk_else = 0
            sk = sk_then if _c2 else sk_else
            _c3 = (chs7_s < 1/4)
            cross_bool_b[2, j] = _c3
            at_y_then = sk
            at_x_then = 2 - 1/2*chs7_s
            at_y_else = chs7_s
            at_x_else = 2*sk
            at_y = at_y_then if _c3 else at_y_else
            cross_b[45, j] = at_y
            at_x = at_x_then if _c3 else at_x_else
            cross_b[46, j] = at_x
        for j in range(block):
            at_y = cross_b[45, j]
            at_x = cross_b[46, j]
            at_t0 = _trig.atan2_reduced(at_y, at_x)
            cross_b[47, j] = at_t0
        n_redo = 0
        for j in range(block):
            at_y = cross_b[45, j]
            at_x = cross_b[46, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(at_y, at_x))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            at_y = cross_b[45, j]
            at_x = cross_b[46, j]
            if not _trig.atan2_in_range(at_y, at_x):
                cross_b[47, j] = math.atan2(at_y, at_x)
        for j in range(block):
            i = lo + j
            dh0 = cross_b[0, j]
            dl0 = cross_b[1, j]
            dh1 = cross_b[2, j]
            dl1 = cross_b[3, j]
            dh2 = cross_b[4, j]
            dl2 = cross_b[5, j]
            dh3 = cross_b[6, j]
            dl3 = cross_b[7, j]
            dh4 = cross_b[8, j]
            dl4 = cross_b[9, j]
            dh5 = cross_b[10, j]
            dl5 = cross_b[11, j]
            dh6 = cross_b[12, j]
            dl6 = cross_b[13, j]
            dh7 = cross_b[14, j]
            dl7 = cross_b[15, j]
            dh8 = cross_b[16, j]
            dl8 = cross_b[17, j]
            da0 = cross_b[18, j]
            da1 = cross_b[19, j]
            da2 = cross_b[20, j]
            ch0_p = cross_b[21, j]
            ch1_p = cross_b[22, j]
            ch2_p = cross_b[23, j]
            ch3_p = cross_b[24, j]
            ch4_p = cross_b[25, j]
            ch5_p = cross_b[26, j]
            ch6_p = cross_b[27, j]
            ch7_p = cross_b[28, j]
            ch8_p = cross_b[29, j]
            chs0_s = cross_b[30, j]
            chs1_s = cross_b[31, j]
            chs2_s = cross_b[32, j]
            chs3_s = cross_b[33, j]
            chs4_s = cross_b[34, j]
            chs5_s = cross_b[35, j]
            chs6_s = cross_b[36, j]
            chs7_s = cross_b[37, j]
            an0_p = cross_b[38, j]
            an1_p = cross_b[39, j]
            an2_p = cross_b[40, j]
            ans0_s = cross_b[41, j]
            ans1_s = cross_b[42, j]
            _c1 = cross_bool_b[0, j]
            an_g = cross_b[43, j]
            as_r = cross_b[44, j]
            _c2 = cross_bool_b[1, j]
            _c3 = cross_bool_b[2, j]
            at_y = cross_b[45, j]
            at_x = cross_b[46, j]
            at_t0 = cross_b[47, j]
            ch0_e = _trig.fma(dh0, dh0, -ch0_p)
            ch1_e = _trig.fma(dh1, dh1, -ch1_p)
            ch2_e = _trig.fma(dh2, dh2, -ch2_p)
            ch3_e = _trig.fma(dh3, dh3, -ch3_p)
            ch4_e = _trig.fma(dh4, dh4, -ch4_p)
            ch5_e = _trig.fma(dh5, dh5, -ch5_p)
            ch6_e = _trig.fma(dh6, dh6, -ch6_p)
            ch7_e = _trig.fma(dh7, dh7, -ch7_p)
            ch8_e = _trig.fma(dh8, dh8, -ch8_p)
            chs0_bb = -ch0_p + chs0_s
            chs0_t1 = -chs0_bb + chs0_s
            chs0_t2 = ch0_p - chs0_t1
            chs0_t3 = ch1_p - chs0_bb
            chs0_e = chs0_t2 + chs0_t3
            chs1_bb = -chs0_s + chs1_s
            chs1_t1 = -chs1_bb + chs1_s
            chs1_t2 = chs0_s - chs1_t1
            chs1_t3 = ch2_p - chs1_bb
            chs1_e = chs1_t2 + chs1_t3
            chs2_bb = -chs1_s + chs2_s
            chs2_t1 = -chs2_bb + chs2_s
            chs2_t2 = chs1_s - chs2_t1
            chs2_t3 = ch3_p - chs2_bb
            chs2_e = chs2_t2 + chs2_t3
            chs3_bb = -chs2_s + chs3_s
            chs3_t1 = -chs3_bb + chs3_s
            chs3_t2 = chs2_s - chs3_t1
            chs3_t3 = ch4_p - chs3_bb
            chs3_e = chs3_t2 + chs3_t3
            chs4_bb = -chs3_s + chs4_s
            chs4_t1 = -chs4_bb + chs4_s
            chs4_t2 = chs3_s - chs4_t1
            chs4_t3 = ch5_p - chs4_bb
            chs4_e = chs4_t2 + chs4_t3
            chs5_bb = -chs4_s + chs5_s
            chs5_t1 = -chs5_bb + chs5_s
            chs5_t2 = chs4_s - chs5_t1
            chs5_t3 = ch6_p - chs5_bb
            chs5_e = chs5_t2 + chs5_t3
            chs6_bb = -chs5_s + chs6_s
            chs6_t1 = -chs6_bb + chs6_s
            chs6_t2 = chs5_s - chs6_t1
            chs6_t3 = ch7_p - chs6_bb
            chs6_e = chs6_t2 + chs6_t3
            chs7_bb = -chs6_s + chs7_s
            chs7_t1 = -chs7_bb + chs7_s
            chs7_t2 = chs6_s - chs7_t1
            chs7_t3 = ch8_p - chs7_bb
            chs7_e = chs7_t2 + chs7_t3
            ch_l0 = ch0_e + ch1_e
            ch_l1 = ch2_e + ch_l0
            ch_l2 = ch3_e + ch_l1
            ch_l3 = ch4_e + ch_l2
            ch_l4 = ch5_e + ch_l3
            ch_l5 = ch6_e + ch_l4
            ch_l6 = ch7_e + ch_l5
            ch_l7 = ch8_e + ch_l6
            ch_l8 = ch_l7 + chs0_e
            ch_l9 = ch_l8 + chs1_e
            ch_l10 = ch_l9 + chs2_e
            ch_l11 = ch_l10 + chs3_e
            ch_l12 = ch_l11 + chs4_e
            ch_l13 = ch_l12 + chs5_e
            ch_l14 = ch_l13 + chs6_e
            ch_lo = ch_l14 + chs7_e
            ch_lo2 = ch_lo + 2*dh0*dl0 + 2*dh1*dl1 + 2*dh2*dl2 + 2*dh3*dl3 + 2*dh4*dl4 + 2*dh5*dl5 + 2*dh6*dl6 + 2*dh7*dl7 + 2*dh8*dl8
            an0_e = _trig.fma(da0, da0, -an0_p)
            an1_e = _trig.fma(da1, da1, -an1_p)
            an2_e = _trig.fma(da2, da2, -an2_p)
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
            sk_lo_then = as_rl
            sk_lo_else = 0
            sk_lo = sk_lo_then if _c2 else sk_lo_else
            at_ylo_then = sk_lo
            at_xlo_then = -1/2*ch_lo2
            at_ylo_else = ch_lo2
            at_xlo_else = 2*sk_lo
            at_ylo = at_ylo_then if _c3 else at_ylo_else
            at_xlo = at_xlo_then if _c3 else at_xlo_else
            at_den = at_x*at_x + at_y*at_y
            _c4 = (chs7_s < 1/4)
            d_angle_then = at_t0 + (at_x*at_ylo - at_xlo*at_y)/at_den
            d_angle_else = 2*at_t0 + 2*(at_x*at_ylo - at_xlo*at_y)/at_den
            d_angle = d_angle_then if _c4 else d_angle_else
            angle[i] = d_angle
    return bad


def angle_between_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22, q00, q01, q02, q10, q11, q12, q20, q21, q22):
    """theta = 2 atan2(|D|_F^2, 2 |vee(R1^T D - D^T R1)|), D = R2 - R1 (below |D|_F^2 = 1/4: atan2(|vee(...)|, 2 - |D|_F^2/2)), in double-double: the angle in [0, pi] of R1^T R2. Single-input path (floats in, one tuple of floats per output)."""
    dn0 = -r00
    dd0_s = dn0 + q00
    dd0_bb = dd0_s - q00
    dd0_t1 = -dd0_bb + dd0_s
    dd0_t2 = -dd0_t1 + q00
    dd0_t3 = -dd0_bb + dn0
    dd0_e = dd0_t2 + dd0_t3
    dh0 = dd0_s
    dl0 = dd0_e
    dn1 = -r01
    dd1_s = dn1 + q01
    dd1_bb = dd1_s - q01
    dd1_t1 = -dd1_bb + dd1_s
    dd1_t2 = -dd1_t1 + q01
    dd1_t3 = -dd1_bb + dn1
    dd1_e = dd1_t2 + dd1_t3
    dh1 = dd1_s
    dl1 = dd1_e
    dn2 = -r02
    dd2_s = dn2 + q02
    dd2_bb = dd2_s - q02
    dd2_t1 = -dd2_bb + dd2_s
    dd2_t2 = -dd2_t1 + q02
    dd2_t3 = -dd2_bb + dn2
    dd2_e = dd2_t2 + dd2_t3
    dh2 = dd2_s
    dl2 = dd2_e
    dn3 = -r10
    dd3_s = dn3 + q10
    dd3_bb = dd3_s - q10
    dd3_t1 = -dd3_bb + dd3_s
    dd3_t2 = -dd3_t1 + q10
    dd3_t3 = -dd3_bb + dn3
    dd3_e = dd3_t2 + dd3_t3
    dh3 = dd3_s
    dl3 = dd3_e
    dn4 = -r11
    dd4_s = dn4 + q11
    dd4_bb = dd4_s - q11
    dd4_t1 = -dd4_bb + dd4_s
    dd4_t2 = -dd4_t1 + q11
    dd4_t3 = -dd4_bb + dn4
    dd4_e = dd4_t2 + dd4_t3
    dh4 = dd4_s
    dl4 = dd4_e
    dn5 = -r12
    dd5_s = dn5 + q12
    dd5_bb = dd5_s - q12
    dd5_t1 = -dd5_bb + dd5_s
    dd5_t2 = -dd5_t1 + q12
    dd5_t3 = -dd5_bb + dn5
    dd5_e = dd5_t2 + dd5_t3
    dh5 = dd5_s
    dl5 = dd5_e
    dn6 = -r20
    dd6_s = dn6 + q20
    dd6_bb = dd6_s - q20
    dd6_t1 = -dd6_bb + dd6_s
    dd6_t2 = -dd6_t1 + q20
    dd6_t3 = -dd6_bb + dn6
    dd6_e = dd6_t2 + dd6_t3
    dh6 = dd6_s
    dl6 = dd6_e
    dn7 = -r21
    dd7_s = dn7 + q21
    dd7_bb = dd7_s - q21
    dd7_t1 = -dd7_bb + dd7_s
    dd7_t2 = -dd7_t1 + q21
    dd7_t3 = -dd7_bb + dn7
    dd7_e = dd7_t2 + dd7_t3
    dh7 = dd7_s
    dl7 = dd7_e
    dn8 = -r22
    dd8_s = dn8 + q22
    dd8_bb = dd8_s - q22
    dd8_t1 = -dd8_bb + dd8_s
    dd8_t2 = -dd8_t1 + q22
    dd8_t3 = -dd8_bb + dn8
    dd8_e = dd8_t2 + dd8_t3
    dh8 = dd8_s
    dl8 = dd8_e
    ap00_p = dh1*r02
    ap00_e = _trig.fma(r02, dh1, -ap00_p)
    ap01_p = dh4*r12
    ap01_e = _trig.fma(r12, dh4, -ap01_p)
    ap0s1_s = ap00_p + ap01_p
    ap0s1_bb = -ap00_p + ap0s1_s
    ap0s1_t1 = -ap0s1_bb + ap0s1_s
    ap0s1_t2 = ap00_p - ap0s1_t1
    ap0s1_t3 = ap01_p - ap0s1_bb
    ap0s1_e = ap0s1_t2 + ap0s1_t3
    ap02_p = dh7*r22
    ap02_e = _trig.fma(r22, dh7, -ap02_p)
    ap0s2_s = ap02_p + ap0s1_s
    ap0s2_bb = -ap0s1_s + ap0s2_s
    ap0s2_t1 = -ap0s2_bb + ap0s2_s
    ap0s2_t2 = ap0s1_s - ap0s2_t1
    ap0s2_t3 = ap02_p - ap0s2_bb
    ap0s2_e = ap0s2_t2 + ap0s2_t3
    ap03_p = dh2*r01
    ap03_e = _trig.fma(r01, dh2, -ap03_p)
    ap03_n = -ap03_p
    ap03_ne = -ap03_e
    ap0s3_s = ap03_n + ap0s2_s
    ap0s3_bb = -ap0s2_s + ap0s3_s
    ap0s3_t1 = -ap0s3_bb + ap0s3_s
    ap0s3_t2 = ap0s2_s - ap0s3_t1
    ap0s3_t3 = ap03_n - ap0s3_bb
    ap0s3_e = ap0s3_t2 + ap0s3_t3
    ap04_p = dh5*r11
    ap04_e = _trig.fma(r11, dh5, -ap04_p)
    ap04_n = -ap04_p
    ap04_ne = -ap04_e
    ap0s4_s = ap04_n + ap0s3_s
    ap0s4_bb = -ap0s3_s + ap0s4_s
    ap0s4_t1 = -ap0s4_bb + ap0s4_s
    ap0s4_t2 = ap0s3_s - ap0s4_t1
    ap0s4_t3 = ap04_n - ap0s4_bb
    ap0s4_e = ap0s4_t2 + ap0s4_t3
    ap05_p = dh8*r21
    ap05_e = _trig.fma(r21, dh8, -ap05_p)
    ap05_n = -ap05_p
    ap05_ne = -ap05_e
    ap0s5_s = ap05_n + ap0s4_s
    ap0s5_bb = -ap0s4_s + ap0s5_s
    ap0s5_t1 = -ap0s5_bb + ap0s5_s
    ap0s5_t2 = ap0s4_s - ap0s5_t1
    ap0s5_t3 = ap05_n - ap0s5_bb
    ap0s5_e = ap0s5_t2 + ap0s5_t3
    ap0_l0 = ap00_e + ap01_e
    ap0_l1 = ap0_l0 + ap0s1_e
    ap0_l2 = ap02_e + ap0_l1
    ap0_l3 = ap0_l2 + ap0s2_e
    ap0_l4 = ap03_ne + ap0_l3
    ap0_l5 = ap0_l4 + ap0s3_e
    ap0_l6 = ap04_ne + ap0_l5
    ap0_l7 = ap0_l6 + ap0s4_e
    ap0_l8 = ap05_ne + ap0_l7
    ap0_l9 = ap0_l8 + ap0s5_e
    ap0_l10 = ap0_l9 + dl1*r02
    ap0_l11 = ap0_l10 + dl4*r12
    ap0_l12 = ap0_l11 + dl7*r22
    ap0_l13 = ap0_l12 - dl2*r01
    ap0_l14 = ap0_l13 - dl5*r11
    ap0_l15 = ap0_l14 - dl8*r21
    da0 = ap0_l15 + ap0s5_s
    ap10_p = dh2*r00
    ap10_e = _trig.fma(r00, dh2, -ap10_p)
    ap11_p = dh5*r10
    ap11_e = _trig.fma(r10, dh5, -ap11_p)
    ap1s1_s = ap10_p + ap11_p
    ap1s1_bb = -ap10_p + ap1s1_s
    ap1s1_t1 = -ap1s1_bb + ap1s1_s
    ap1s1_t2 = ap10_p - ap1s1_t1
    ap1s1_t3 = ap11_p - ap1s1_bb
    ap1s1_e = ap1s1_t2 + ap1s1_t3
    ap12_p = dh8*r20
    ap12_e = _trig.fma(r20, dh8, -ap12_p)
    ap1s2_s = ap12_p + ap1s1_s
    ap1s2_bb = -ap1s1_s + ap1s2_s
    ap1s2_t1 = -ap1s2_bb + ap1s2_s
    ap1s2_t2 = ap1s1_s - ap1s2_t1
    ap1s2_t3 = ap12_p - ap1s2_bb
    ap1s2_e = ap1s2_t2 + ap1s2_t3
    ap13_p = dh0*r02
    ap13_e = _trig.fma(r02, dh0, -ap13_p)
    ap13_n = -ap13_p
    ap13_ne = -ap13_e
    ap1s3_s = ap13_n + ap1s2_s
    ap1s3_bb = -ap1s2_s + ap1s3_s
    ap1s3_t1 = -ap1s3_bb + ap1s3_s
    ap1s3_t2 = ap1s2_s - ap1s3_t1
    ap1s3_t3 = ap13_n - ap1s3_bb
    ap1s3_e = ap1s3_t2 + ap1s3_t3
    ap14_p = dh3*r12
    ap14_e = _trig.fma(r12, dh3, -ap14_p)
    ap14_n = -ap14_p
    ap14_ne = -ap14_e
    ap1s4_s = ap14_n + ap1s3_s
    ap1s4_bb = -ap1s3_s + ap1s4_s
    ap1s4_t1 = -ap1s4_bb + ap1s4_s
    ap1s4_t2 = ap1s3_s - ap1s4_t1
    ap1s4_t3 = ap14_n - ap1s4_bb
    ap1s4_e = ap1s4_t2 + ap1s4_t3
    ap15_p = dh6*r22
    ap15_e = _trig.fma(r22, dh6, -ap15_p)
    ap15_n = -ap15_p
    ap15_ne = -ap15_e
    ap1s5_s = ap15_n + ap1s4_s
    ap1s5_bb = -ap1s4_s + ap1s5_s
    ap1s5_t1 = -ap1s5_bb + ap1s5_s
    ap1s5_t2 = ap1s4_s - ap1s5_t1
    ap1s5_t3 = ap15_n - ap1s5_bb
    ap1s5_e = ap1s5_t2 + ap1s5_t3
    ap1_l0 = ap10_e + ap11_e
    ap1_l1 = ap1_l0 + ap1s1_e
    ap1_l2 = ap12_e + ap1_l1
    ap1_l3 = ap1_l2 + ap1s2_e
    ap1_l4 = ap13_ne + ap1_l3
    ap1_l5 = ap1_l4 + ap1s3_e
    ap1_l6 = ap14_ne + ap1_l5
    ap1_l7 = ap1_l6 + ap1s4_e
    ap1_l8 = ap15_ne + ap1_l7
    ap1_l9 = ap1_l8 + ap1s5_e
    ap1_l10 = ap1_l9 + dl2*r00
    ap1_l11 = ap1_l10 + dl5*r10
    ap1_l12 = ap1_l11 + dl8*r20
    ap1_l13 = ap1_l12 - dl0*r02
    ap1_l14 = ap1_l13 - dl3*r12
    ap1_l15 = ap1_l14 - dl6*r22
    da1 = ap1_l15 + ap1s5_s
    ap20_p = dh0*r01
    ap20_e = _trig.fma(r01, dh0, -ap20_p)
    ap21_p = dh3*r11
    ap21_e = _trig.fma(r11, dh3, -ap21_p)
    ap2s1_s = ap20_p + ap21_p
    ap2s1_bb = -ap20_p + ap2s1_s
    ap2s1_t1 = -ap2s1_bb + ap2s1_s
    ap2s1_t2 = ap20_p - ap2s1_t1
    ap2s1_t3 = ap21_p - ap2s1_bb
    ap2s1_e = ap2s1_t2 + ap2s1_t3
    ap22_p = dh6*r21
    ap22_e = _trig.fma(r21, dh6, -ap22_p)
    ap2s2_s = ap22_p + ap2s1_s
    ap2s2_bb = -ap2s1_s + ap2s2_s
    ap2s2_t1 = -ap2s2_bb + ap2s2_s
    ap2s2_t2 = ap2s1_s - ap2s2_t1
    ap2s2_t3 = ap22_p - ap2s2_bb
    ap2s2_e = ap2s2_t2 + ap2s2_t3
    ap23_p = dh1*r00
    ap23_e = _trig.fma(r00, dh1, -ap23_p)
    ap23_n = -ap23_p
    ap23_ne = -ap23_e
    ap2s3_s = ap23_n + ap2s2_s
    ap2s3_bb = -ap2s2_s + ap2s3_s
    ap2s3_t1 = -ap2s3_bb + ap2s3_s
    ap2s3_t2 = ap2s2_s - ap2s3_t1
    ap2s3_t3 = ap23_n - ap2s3_bb
    ap2s3_e = ap2s3_t2 + ap2s3_t3
    ap24_p = dh4*r10
    ap24_e = _trig.fma(r10, dh4, -ap24_p)
    ap24_n = -ap24_p
    ap24_ne = -ap24_e
    ap2s4_s = ap24_n + ap2s3_s
    ap2s4_bb = -ap2s3_s + ap2s4_s
    ap2s4_t1 = -ap2s4_bb + ap2s4_s
    ap2s4_t2 = ap2s3_s - ap2s4_t1
    ap2s4_t3 = ap24_n - ap2s4_bb
    ap2s4_e = ap2s4_t2 + ap2s4_t3
    ap25_p = dh7*r20
    ap25_e = _trig.fma(r20, dh7, -ap25_p)
    ap25_n = -ap25_p
    ap25_ne = -ap25_e
    ap2s5_s = ap25_n + ap2s4_s
    ap2s5_bb = -ap2s4_s + ap2s5_s
    ap2s5_t1 = -ap2s5_bb + ap2s5_s
    ap2s5_t2 = ap2s4_s - ap2s5_t1
    ap2s5_t3 = ap25_n - ap2s5_bb
    ap2s5_e = ap2s5_t2 + ap2s5_t3
    ap2_l0 = ap20_e + ap21_e
    ap2_l1 = ap2_l0 + ap2s1_e
    ap2_l2 = ap22_e + ap2_l1
    ap2_l3 = ap2_l2 + ap2s2_e
    ap2_l4 = ap23_ne + ap2_l3
    ap2_l5 = ap2_l4 + ap2s3_e
    ap2_l6 = ap24_ne + ap2_l5
    ap2_l7 = ap2_l6 + ap2s4_e
    ap2_l8 = ap25_ne + ap2_l7
    ap2_l9 = ap2_l8 + ap2s5_e
    ap2_l10 = ap2_l9 + dl0*r01
    ap2_l11 = ap2_l10 + dl3*r11
    ap2_l12 = ap2_l11 + dl6*r21
    ap2_l13 = ap2_l12 - dl1*r00
    ap2_l14 = ap2_l13 - dl4*r10
    ap2_l15 = ap2_l14 - dl7*r20
    da2 = ap2_l15 + ap2s5_s
    ch0_p = dh0*dh0
    ch0_e = _trig.fma(dh0, dh0, -ch0_p)
    ch1_p = dh1*dh1
    ch1_e = _trig.fma(dh1, dh1, -ch1_p)
    ch2_p = dh2*dh2
    ch2_e = _trig.fma(dh2, dh2, -ch2_p)
    ch3_p = dh3*dh3
    ch3_e = _trig.fma(dh3, dh3, -ch3_p)
    ch4_p = dh4*dh4
    ch4_e = _trig.fma(dh4, dh4, -ch4_p)
    ch5_p = dh5*dh5
    ch5_e = _trig.fma(dh5, dh5, -ch5_p)
    ch6_p = dh6*dh6
    ch6_e = _trig.fma(dh6, dh6, -ch6_p)
    ch7_p = dh7*dh7
    ch7_e = _trig.fma(dh7, dh7, -ch7_p)
    ch8_p = dh8*dh8
    ch8_e = _trig.fma(dh8, dh8, -ch8_p)
    chs0_s = ch0_p + ch1_p
    chs0_bb = -ch0_p + chs0_s
    chs0_t1 = -chs0_bb + chs0_s
    chs0_t2 = ch0_p - chs0_t1
    chs0_t3 = ch1_p - chs0_bb
    chs0_e = chs0_t2 + chs0_t3
    chs1_s = ch2_p + chs0_s
    chs1_bb = -chs0_s + chs1_s
    chs1_t1 = -chs1_bb + chs1_s
    chs1_t2 = chs0_s - chs1_t1
    chs1_t3 = ch2_p - chs1_bb
    chs1_e = chs1_t2 + chs1_t3
    chs2_s = ch3_p + chs1_s
    chs2_bb = -chs1_s + chs2_s
    chs2_t1 = -chs2_bb + chs2_s
    chs2_t2 = chs1_s - chs2_t1
    chs2_t3 = ch3_p - chs2_bb
    chs2_e = chs2_t2 + chs2_t3
    chs3_s = ch4_p + chs2_s
    chs3_bb = -chs2_s + chs3_s
    chs3_t1 = -chs3_bb + chs3_s
    chs3_t2 = chs2_s - chs3_t1
    chs3_t3 = ch4_p - chs3_bb
    chs3_e = chs3_t2 + chs3_t3
    chs4_s = ch5_p + chs3_s
    chs4_bb = -chs3_s + chs4_s
    chs4_t1 = -chs4_bb + chs4_s
    chs4_t2 = chs3_s - chs4_t1
    chs4_t3 = ch5_p - chs4_bb
    chs4_e = chs4_t2 + chs4_t3
    chs5_s = ch6_p + chs4_s
    chs5_bb = -chs4_s + chs5_s
    chs5_t1 = -chs5_bb + chs5_s
    chs5_t2 = chs4_s - chs5_t1
    chs5_t3 = ch6_p - chs5_bb
    chs5_e = chs5_t2 + chs5_t3
    chs6_s = ch7_p + chs5_s
    chs6_bb = -chs5_s + chs6_s
    chs6_t1 = -chs6_bb + chs6_s
    chs6_t2 = chs5_s - chs6_t1
    chs6_t3 = ch7_p - chs6_bb
    chs6_e = chs6_t2 + chs6_t3
    chs7_s = ch8_p + chs6_s
    chs7_bb = -chs6_s + chs7_s
    chs7_t1 = -chs7_bb + chs7_s
    chs7_t2 = chs6_s - chs7_t1
    chs7_t3 = ch8_p - chs7_bb
    chs7_e = chs7_t2 + chs7_t3
    ch_l0 = ch0_e + ch1_e
    ch_l1 = ch2_e + ch_l0
    ch_l2 = ch3_e + ch_l1
    ch_l3 = ch4_e + ch_l2
    ch_l4 = ch5_e + ch_l3
    ch_l5 = ch6_e + ch_l4
    ch_l6 = ch7_e + ch_l5
    ch_l7 = ch8_e + ch_l6
    ch_l8 = ch_l7 + chs0_e
    ch_l9 = ch_l8 + chs1_e
    ch_l10 = ch_l9 + chs2_e
    ch_l11 = ch_l10 + chs3_e
    ch_l12 = ch_l11 + chs4_e
    ch_l13 = ch_l12 + chs5_e
    ch_l14 = ch_l13 + chs6_e
    ch_lo = ch_l14 + chs7_e
    ch_lo2 = ch_lo + 2*dh0*dl0 + 2*dh1*dl1 + 2*dh2*dl2 + 2*dh3*dl3 + 2*dh4*dl4 + 2*dh5*dl5 + 2*dh6*dl6 + 2*dh7*dl7 + 2*dh8*dl8
    an0_p = da0*da0
    an0_e = _trig.fma(da0, da0, -an0_p)
    an1_p = da1*da1
    an1_e = _trig.fma(da1, da1, -an1_p)
    an2_p = da2*da2
    an2_e = _trig.fma(da2, da2, -an2_p)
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
        sk = as_r
        sk_lo = as_rl
    else:
        sk = 0
        sk_lo = 0
    if (chs7_s < 1/4):
        at_y = sk
        at_ylo = sk_lo
        at_x = 2 - 1/2*chs7_s
        at_xlo = -1/2*ch_lo2
    else:
        at_y = chs7_s
        at_ylo = ch_lo2
        at_x = 2*sk
        at_xlo = 2*sk_lo
    at_t0 = _trig.atan2(at_y, at_x)
    at_den = at_x*at_x + at_y*at_y
    if (chs7_s < 1/4):
        d_angle = at_t0 + (at_x*at_ylo - at_xlo*at_y)/at_den
    else:
        d_angle = 2*at_t0 + 2*(at_x*at_ylo - at_xlo*at_y)/at_den
    return (d_angle,),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
angle_between_scalar_jit = jit(angle_between_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_angle_between_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)), (np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def angle_between_single(R1, R2, atol, angle):
    """theta = 2 atan2(|D|_F^2, 2 |vee(R1^T D - D^T R1)|), D = R2 - R1 (below |D|_F^2 = 1/4: atan2(|vee(...)|, 2 - |D|_F^2/2)), in double-double: the angle in [0, pi] of R1^T R2.

    Single-input path, compiled. Inputs R1 (3, 3), R2 (3, 3), screened by their rules; outputs angle (), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R1, 9, _angle_between_plan[0], atol) and screen_one(R2, 9, _angle_between_plan[1], atol)):
        return False
    res = angle_between_scalar_jit(R1[0, 0], R1[0, 1], R1[0, 2], R1[1, 0], R1[1, 1], R1[1, 2], R1[2, 0], R1[2, 1], R1[2, 2], R2[0, 0], R2[0, 1], R2[0, 2], R2[1, 0], R2[1, 1], R2[1, 2], R2[2, 0], R2[2, 1], R2[2, 2])
    angle[()] = res[0][0]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'hat': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(),)),), outputs=(('S', (3, 3)),)),
    'exp_map': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+16, 'rotation vectors are exact only below it: reduce the angle modulo 2 pi first'),)),), outputs=(('R', (3, 3)),)),
    'log_map': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('w', (3,)),)),
    'rotation_residual': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(),)),), outputs=(('err', ()), ('det', ()))),
    'angle_between': Signature(inputs=(Arg(name='R1', shape=(3, 3), rules=(Finite(), IsRotation())), Arg(name='R2', shape=(3, 3), rules=(Finite(), IsRotation()))), outputs=(('angle', ()),)),
}
