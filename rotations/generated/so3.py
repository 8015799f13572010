# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/so3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py + spec.py + _trig.py: 6b803ecece23fe40e10b5f01bf83ee703316e06ab622c52bab97a60324e6b9bb
"""Generated kernels: hat, exp_map, log_map, rotation_residual."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import Arg, Finite, IsRotation, Signature, screen_one

BLOCK = 512


@jit
def hat(w, S):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs S (n, 9), written in place.
    Derived in ``rotations.derivations.so3.hat_kernel``.
    """
    rows = w.shape[0]
    for i in range(rows):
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
def exp_map(w, R):
    """R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.so3.exp_kernel``.
    """
    rows = w.shape[0]
    w_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    n0_p_b = np.empty(BLOCK)
    n1_p_b = np.empty(BLOCK)
    n2_p_b = np.empty(BLOCK)
    ns0_s_b = np.empty(BLOCK)
    ns1_s_b = np.empty(BLOCK)
    t2_b = np.empty(BLOCK)
    _c1_b = np.empty(BLOCK, np.bool_)
    t2_g_b = np.empty(BLOCK)
    t_r_b = np.empty(BLOCK)
    h_b = np.empty(BLOCK)
    s0_b = np.empty(BLOCK)
    c0_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_p_b[j] = n0_p
            n1_p = w1*w1
            n1_p_b[j] = n1_p
            n2_p = w2*w2
            n2_p_b[j] = n2_p
            ns0_s = n0_p + n1_p
            ns0_s_b[j] = ns0_s
            ns1_s = n2_p + ns0_s
            ns1_s_b[j] = ns1_s
            t2 = ns1_s
            t2_b[j] = t2
            _c1 = (t2 < 1/100000000)
            _c1_b[j] = _c1
            t2_g_then = 1
            t2_g_else = ns1_s
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_g_b[j] = t2_g
            t_r = math.sqrt(t2_g)
            t_r_b[j] = t_r
            h = (1/2)*t_r
            h_b[j] = h
        for j in range(block):
            h = h_b[j]
            s0, c0 = _trig.sincos_reduced(h)
            s0_b[j] = s0
            c0_b[j] = c0
        for j in range(block):
            h = h_b[j]
            if not abs(h) <= _trig.LIMIT:
                s0_b[j] = math.sin(h)
                c0_b[j] = math.cos(h)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = n0_p_b[j]
            n1_p = n1_p_b[j]
            n2_p = n2_p_b[j]
            ns0_s = ns0_s_b[j]
            ns1_s = ns1_s_b[j]
            t2 = t2_b[j]
            _c1 = _c1_b[j]
            t2_g = t2_g_b[j]
            t_r = t_r_b[j]
            s0 = s0_b[j]
            c0 = c0_b[j]
            n0_c = 134217729.0*w0
            n0_d = n0_c - w0
            n0_ah = n0_c - n0_d
            n0_al = -n0_ah + w0
            n0_m1 = n0_ah*n0_ah
            n0_e1 = n0_m1 - n0_p
            n0_m2 = 2*n0_ah*n0_al
            n0_e2 = n0_e1 + n0_m2
            n0_m3 = n0_al*n0_al
            n0_e = n0_e2 + n0_m3
            n1_c = 134217729.0*w1
            n1_d = n1_c - w1
            n1_ah = n1_c - n1_d
            n1_al = -n1_ah + w1
            n1_m1 = n1_ah*n1_ah
            n1_e1 = n1_m1 - n1_p
            n1_m2 = 2*n1_ah*n1_al
            n1_e2 = n1_e1 + n1_m2
            n1_m3 = n1_al*n1_al
            n1_e = n1_e2 + n1_m3
            n2_c = 134217729.0*w2
            n2_d = n2_c - w2
            n2_ah = n2_c - n2_d
            n2_al = -n2_ah + w2
            n2_m1 = n2_ah*n2_ah
            n2_e1 = n2_m1 - n2_p
            n2_m2 = 2*n2_ah*n2_al
            n2_e2 = n2_e1 + n2_m2
            n2_m3 = n2_al*n2_al
            n2_e = n2_e2 + n2_m3
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2_lg_then = 0
            t2_lg_else = n_lo
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            tq_c = 134217729.0*t_r
            tq_d = -t_r + tq_c
            tq_ah = tq_c - tq_d
            tq_al = t_r - tq_ah
            tq_p = t_r*t_r
            tq_m1 = tq_ah*tq_ah
            tq_e1 = tq_m1 - tq_p
            tq_m2 = 2*tq_ah*tq_al
            tq_e2 = tq_e1 + tq_m2
            tq_m3 = tq_al*tq_al
            tq_e = tq_e2 + tq_m3
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            h_lo = (1/2)*t_rl
            s1 = c0*h_lo + s0
            c1 = c0 - h_lo*s0
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (-s0*t_rl/t_r + s1)/t_r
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


def exp_map_scalar(w0, w1, w2):
    """R(q) of the half-angle quaternion q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double. Single-input path (floats in, one tuple of floats per output)."""
    n0_c = 134217729.0*w0
    n0_d = n0_c - w0
    n0_ah = n0_c - n0_d
    n0_al = -n0_ah + w0
    n0_p = w0*w0
    n0_m1 = n0_ah*n0_ah
    n0_e1 = n0_m1 - n0_p
    n0_m2 = 2*n0_ah*n0_al
    n0_e2 = n0_e1 + n0_m2
    n0_m3 = n0_al*n0_al
    n0_e = n0_e2 + n0_m3
    n1_c = 134217729.0*w1
    n1_d = n1_c - w1
    n1_ah = n1_c - n1_d
    n1_al = -n1_ah + w1
    n1_p = w1*w1
    n1_m1 = n1_ah*n1_ah
    n1_e1 = n1_m1 - n1_p
    n1_m2 = 2*n1_ah*n1_al
    n1_e2 = n1_e1 + n1_m2
    n1_m3 = n1_al*n1_al
    n1_e = n1_e2 + n1_m3
    n2_c = 134217729.0*w2
    n2_d = n2_c - w2
    n2_ah = n2_c - n2_d
    n2_al = -n2_ah + w2
    n2_p = w2*w2
    n2_m1 = n2_ah*n2_ah
    n2_e1 = n2_m1 - n2_p
    n2_m2 = 2*n2_ah*n2_al
    n2_e2 = n2_e1 + n2_m2
    n2_m3 = n2_al*n2_al
    n2_e = n2_e2 + n2_m3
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
    tq_c = 134217729.0*t_r
    tq_d = -t_r + tq_c
    tq_ah = tq_c - tq_d
    tq_al = t_r - tq_ah
    tq_p = t_r*t_r
    tq_m1 = tq_ah*tq_ah
    tq_e1 = tq_m1 - tq_p
    tq_m2 = 2*tq_ah*tq_al
    tq_e2 = tq_e1 + tq_m2
    tq_m3 = tq_al*tq_al
    tq_e = tq_e2 + tq_m3
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s1 = c0*h_lo + s0
    c1 = c0 - h_lo*s0
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (-s0*t_rl/t_r + s1)/t_r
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
_exp_map_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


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
def log_map(R, w):
    """w = theta v, theta = atan2(|vee(R - R^T)|/2, (tr R - 1)/2), v along vee(R - R^T) (near pi: the symmetric part's pivot column); |w| <= pi.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs w (n, 3), written in place.
    Derived in ``rotations.derivations.so3.log_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    w_b = np.empty((3, BLOCK))
    a0_b = np.empty(BLOCK)
    a1_b = np.empty(BLOCK)
    a2_b = np.empty(BLOCK)
    tra_s_b = np.empty(BLOCK)
    trb_s_b = np.empty(BLOCK)
    trc_s_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    an0_p_b = np.empty(BLOCK)
    an1_p_b = np.empty(BLOCK)
    an2_p_b = np.empty(BLOCK)
    ans0_s_b = np.empty(BLOCK)
    ans1_s_b = np.empty(BLOCK)
    _c1_b = np.empty(BLOCK, np.bool_)
    an_g_b = np.empty(BLOCK)
    as_r_b = np.empty(BLOCK)
    _c2_b = np.empty(BLOCK, np.bool_)
    s_b = np.empty(BLOCK)
    theta__b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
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
            a0_b[j] = a0
            a1 = (1/2)*r02 - 1/2*r20
            a1_b[j] = a1
            a2 = -1/2*r01 + (1/2)*r10
            a2_b[j] = a2
            tra_s = r00 + r11
            tra_s_b[j] = tra_s
            trb_s = r22 + tra_s
            trb_s_b[j] = trb_s
            trc_s = trb_s - 1
            trc_s_b[j] = trc_s
            c = (1/2)*trc_s
            c_b[j] = c
            an0_p = a0*a0
            an0_p_b[j] = an0_p
            an1_p = a1*a1
            an1_p_b[j] = an1_p
            an2_p = a2*a2
            an2_p_b[j] = an2_p
            ans0_s = an0_p + an1_p
            ans0_s_b[j] = ans0_s
            ans1_s = an2_p + ans0_s
            ans1_s_b[j] = ans1_s
            _c1 = (ans1_s > 0)
            _c1_b[j] = _c1
            an_g_then = ans1_s
            an_g_else = 1
            an_g = an_g_then if _c1 else an_g_else
            an_g_b[j] = an_g
            as_r = math.sqrt(an_g)
            as_r_b[j] = as_r
            _c2 = (ans1_s > 0)
            _c2_b[j] = _c2
            s_then = as_r
            s_else = 0
            s = s_then if _c2 else s_else
            s_b[j] = s
        for j in range(block):
            c = c_b[j]
            s = s_b[j]
            theta_ = math.atan2(s, c)
            theta__b[j] = theta_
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
            a0 = a0_b[j]
            a1 = a1_b[j]
            a2 = a2_b[j]
            tra_s = tra_s_b[j]
            trb_s = trb_s_b[j]
            trc_s = trc_s_b[j]
            c = c_b[j]
            an0_p = an0_p_b[j]
            an1_p = an1_p_b[j]
            an2_p = an2_p_b[j]
            ans0_s = ans0_s_b[j]
            ans1_s = ans1_s_b[j]
            _c1 = _c1_b[j]
            an_g = an_g_b[j]
            as_r = as_r_b[j]
            _c2 = _c2_b[j]
            s = s_b[j]
            theta_ = theta__b[j]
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
            an0_c = 134217729.0*a0
            an0_d = -a0 + an0_c
            an0_ah = an0_c - an0_d
            an0_al = a0 - an0_ah
            an0_m1 = an0_ah*an0_ah
            an0_e1 = an0_m1 - an0_p
            an0_m2 = 2*an0_ah*an0_al
            an0_e2 = an0_e1 + an0_m2
            an0_m3 = an0_al*an0_al
            an0_e = an0_e2 + an0_m3
            an1_c = 134217729.0*a1
            an1_d = -a1 + an1_c
            an1_ah = an1_c - an1_d
            an1_al = a1 - an1_ah
            an1_m1 = an1_ah*an1_ah
            an1_e1 = an1_m1 - an1_p
            an1_m2 = 2*an1_ah*an1_al
            an1_e2 = an1_e1 + an1_m2
            an1_m3 = an1_al*an1_al
            an1_e = an1_e2 + an1_m3
            an2_c = 134217729.0*a2
            an2_d = -a2 + an2_c
            an2_ah = an2_c - an2_d
            an2_al = a2 - an2_ah
            an2_m1 = an2_ah*an2_ah
            an2_e1 = an2_m1 - an2_p
            an2_m2 = 2*an2_ah*an2_al
            an2_e2 = an2_e1 + an2_m2
            an2_m3 = an2_al*an2_al
            an2_e = an2_e2 + an2_m3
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
            asq_c = 134217729.0*as_r
            asq_d = -as_r + asq_c
            asq_ah = asq_c - asq_d
            asq_al = as_r - asq_ah
            asq_p = as_r*as_r
            asq_m1 = asq_ah*asq_ah
            asq_e1 = asq_m1 - asq_p
            asq_m2 = 2*asq_ah*asq_al
            asq_e2 = asq_e1 + asq_m2
            asq_m3 = asq_al*asq_al
            asq_e = asq_e2 + asq_m3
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
            pn0_c = 134217729.0*p0
            pn0_d = -p0 + pn0_c
            pn0_ah = pn0_c - pn0_d
            pn0_al = p0 - pn0_ah
            pn0_p = p0*p0
            pn0_m1 = pn0_ah*pn0_ah
            pn0_e1 = pn0_m1 - pn0_p
            pn0_m2 = 2*pn0_ah*pn0_al
            pn0_e2 = pn0_e1 + pn0_m2
            pn0_m3 = pn0_al*pn0_al
            pn0_e = pn0_e2 + pn0_m3
            pn1_c = 134217729.0*p1
            pn1_d = -p1 + pn1_c
            pn1_ah = pn1_c - pn1_d
            pn1_al = p1 - pn1_ah
            pn1_p = p1*p1
            pn1_m1 = pn1_ah*pn1_ah
            pn1_e1 = pn1_m1 - pn1_p
            pn1_m2 = 2*pn1_ah*pn1_al
            pn1_e2 = pn1_e1 + pn1_m2
            pn1_m3 = pn1_al*pn1_al
            pn1_e = pn1_e2 + pn1_m3
            pn2_c = 134217729.0*p2
            pn2_d = -p2 + pn2_c
            pn2_ah = pn2_c - pn2_d
            pn2_al = p2 - pn2_ah
            pn2_p = p2*p2
            pn2_m1 = pn2_ah*pn2_ah
            pn2_e1 = pn2_m1 - pn2_p
            pn2_m2 = 2*pn2_ah*pn2_al
            pn2_e2 = pn2_e1 + pn2_m2
            pn2_m3 = pn2_al*pn2_al
            pn2_e = pn2_e2 + pn2_m3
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
            psq_c = 134217729.0*ps_r
            psq_d = -ps_r + psq_c
            psq_ah = psq_c - psq_d
            psq_al = ps_r - psq_ah
            psq_p = ps_r*ps_r
            psq_m1 = psq_ah*psq_ah
            psq_e1 = psq_m1 - psq_p
            psq_m2 = 2*psq_ah*psq_al
            psq_e2 = psq_e1 + psq_m2
            psq_m3 = psq_al*psq_al
            psq_e = psq_e2 + psq_m3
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
            aw0d_ca = 134217729.0*aw0_e
            aw0d_da = -aw0_e + aw0d_ca
            aw0d_ah = aw0d_ca - aw0d_da
            aw0d_al = aw0_e - aw0d_ah
            aw0d_cb = 134217729.0*v_n
            aw0d_db = aw0d_cb - v_n
            aw0d_bh = aw0d_cb - aw0d_db
            aw0d_bl = -aw0d_bh + v_n
            aw0d_p = aw0_e*v_n
            aw0d_m1 = aw0d_ah*aw0d_bh
            aw0d_e1 = aw0d_m1 - aw0d_p
            aw0d_m2 = aw0d_ah*aw0d_bl
            aw0d_e2 = aw0d_e1 + aw0d_m2
            aw0d_m3 = aw0d_al*aw0d_bh
            aw0d_e3 = aw0d_e2 + aw0d_m3
            aw0d_m4 = aw0d_al*aw0d_bl
            aw0d_e = aw0d_e3 + aw0d_m4
            aw0_r1 = -aw0d_p + v0
            aw0_r2 = aw0_r1 - aw0d_e
            aw0_r3 = -aw0_e*v_nlo + aw0_r2
            aw0_elo = aw0_r3/v_n
            aw0p_ca = 134217729.0*theta_
            aw0p_da = aw0p_ca - theta_
            aw0p_ah = aw0p_ca - aw0p_da
            aw0p_al = -aw0p_ah + theta_
            aw0p_cb = 134217729.0*aw0_e
            aw0p_db = -aw0_e + aw0p_cb
            aw0p_bh = aw0p_cb - aw0p_db
            aw0p_bl = aw0_e - aw0p_bh
            aw0p_p = aw0_e*theta_
            aw0p_m1 = aw0p_ah*aw0p_bh
            aw0p_e1 = aw0p_m1 - aw0p_p
            aw0p_m2 = aw0p_ah*aw0p_bl
            aw0p_e2 = aw0p_e1 + aw0p_m2
            aw0p_m3 = aw0p_al*aw0p_bh
            aw0p_e3 = aw0p_e2 + aw0p_m3
            aw0p_m4 = aw0p_al*aw0p_bl
            aw0p_e = aw0p_e3 + aw0p_m4
            aw0_t = aw0_e*theta_lo + aw0_elo*theta_ + aw0p_e
            wb0 = sg*(aw0_t + aw0p_p)
            aw1_e = v1/v_n
            aw1d_ca = 134217729.0*aw1_e
            aw1d_da = -aw1_e + aw1d_ca
            aw1d_ah = aw1d_ca - aw1d_da
            aw1d_al = aw1_e - aw1d_ah
            aw1d_cb = 134217729.0*v_n
            aw1d_db = aw1d_cb - v_n
            aw1d_bh = aw1d_cb - aw1d_db
            aw1d_bl = -aw1d_bh + v_n
            aw1d_p = aw1_e*v_n
            aw1d_m1 = aw1d_ah*aw1d_bh
            aw1d_e1 = aw1d_m1 - aw1d_p
            aw1d_m2 = aw1d_ah*aw1d_bl
            aw1d_e2 = aw1d_e1 + aw1d_m2
            aw1d_m3 = aw1d_al*aw1d_bh
            aw1d_e3 = aw1d_e2 + aw1d_m3
            aw1d_m4 = aw1d_al*aw1d_bl
            aw1d_e = aw1d_e3 + aw1d_m4
            aw1_r1 = -aw1d_p + v1
            aw1_r2 = aw1_r1 - aw1d_e
            aw1_r3 = -aw1_e*v_nlo + aw1_r2
            aw1_elo = aw1_r3/v_n
            aw1p_ca = 134217729.0*theta_
            aw1p_da = aw1p_ca - theta_
            aw1p_ah = aw1p_ca - aw1p_da
            aw1p_al = -aw1p_ah + theta_
            aw1p_cb = 134217729.0*aw1_e
            aw1p_db = -aw1_e + aw1p_cb
            aw1p_bh = aw1p_cb - aw1p_db
            aw1p_bl = aw1_e - aw1p_bh
            aw1p_p = aw1_e*theta_
            aw1p_m1 = aw1p_ah*aw1p_bh
            aw1p_e1 = aw1p_m1 - aw1p_p
            aw1p_m2 = aw1p_ah*aw1p_bl
            aw1p_e2 = aw1p_e1 + aw1p_m2
            aw1p_m3 = aw1p_al*aw1p_bh
            aw1p_e3 = aw1p_e2 + aw1p_m3
            aw1p_m4 = aw1p_al*aw1p_bl
            aw1p_e = aw1p_e3 + aw1p_m4
            aw1_t = aw1_e*theta_lo + aw1_elo*theta_ + aw1p_e
            wb1 = sg*(aw1_t + aw1p_p)
            aw2_e = v2/v_n
            aw2d_ca = 134217729.0*aw2_e
            aw2d_da = -aw2_e + aw2d_ca
            aw2d_ah = aw2d_ca - aw2d_da
            aw2d_al = aw2_e - aw2d_ah
            aw2d_cb = 134217729.0*v_n
            aw2d_db = aw2d_cb - v_n
            aw2d_bh = aw2d_cb - aw2d_db
            aw2d_bl = -aw2d_bh + v_n
            aw2d_p = aw2_e*v_n
            aw2d_m1 = aw2d_ah*aw2d_bh
            aw2d_e1 = aw2d_m1 - aw2d_p
            aw2d_m2 = aw2d_ah*aw2d_bl
            aw2d_e2 = aw2d_e1 + aw2d_m2
            aw2d_m3 = aw2d_al*aw2d_bh
            aw2d_e3 = aw2d_e2 + aw2d_m3
            aw2d_m4 = aw2d_al*aw2d_bl
            aw2d_e = aw2d_e3 + aw2d_m4
            aw2_r1 = -aw2d_p + v2
            aw2_r2 = aw2_r1 - aw2d_e
            aw2_r3 = -aw2_e*v_nlo + aw2_r2
            aw2_elo = aw2_r3/v_n
            aw2p_ca = 134217729.0*theta_
            aw2p_da = aw2p_ca - theta_
            aw2p_ah = aw2p_ca - aw2p_da
            aw2p_al = -aw2p_ah + theta_
            aw2p_cb = 134217729.0*aw2_e
            aw2p_db = -aw2_e + aw2p_cb
            aw2p_bh = aw2p_cb - aw2p_db
            aw2p_bl = aw2_e - aw2p_bh
            aw2p_p = aw2_e*theta_
            aw2p_m1 = aw2p_ah*aw2p_bh
            aw2p_e1 = aw2p_m1 - aw2p_p
            aw2p_m2 = aw2p_ah*aw2p_bl
            aw2p_e2 = aw2p_e1 + aw2p_m2
            aw2p_m3 = aw2p_al*aw2p_bh
            aw2p_e3 = aw2p_e2 + aw2p_m3
            aw2p_m4 = aw2p_al*aw2p_bl
            aw2p_e = aw2p_e3 + aw2p_m4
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
            cln0_c = 134217729.0*u0
            cln0_d = cln0_c - u0
            cln0_ah = cln0_c - cln0_d
            cln0_al = -cln0_ah + u0
            cln0_p = u0*u0
            cln0_m1 = cln0_ah*cln0_ah
            cln0_e1 = cln0_m1 - cln0_p
            cln0_m2 = 2*cln0_ah*cln0_al
            cln0_e2 = cln0_e1 + cln0_m2
            cln0_m3 = cln0_al*cln0_al
            cln0_e = cln0_e2 + cln0_m3
            cln1_c = 134217729.0*u1
            cln1_d = cln1_c - u1
            cln1_ah = cln1_c - cln1_d
            cln1_al = -cln1_ah + u1
            cln1_p = u1*u1
            cln1_m1 = cln1_ah*cln1_ah
            cln1_e1 = cln1_m1 - cln1_p
            cln1_m2 = 2*cln1_ah*cln1_al
            cln1_e2 = cln1_e1 + cln1_m2
            cln1_m3 = cln1_al*cln1_al
            cln1_e = cln1_e2 + cln1_m3
            cln2_c = 134217729.0*u2
            cln2_d = cln2_c - u2
            cln2_ah = cln2_c - cln2_d
            cln2_al = -cln2_ah + u2
            cln2_p = u2*u2
            cln2_m1 = cln2_ah*cln2_ah
            cln2_e1 = cln2_m1 - cln2_p
            cln2_m2 = 2*cln2_ah*cln2_al
            cln2_e2 = cln2_e1 + cln2_m2
            cln2_m3 = cln2_al*cln2_al
            cln2_e = cln2_e2 + cln2_m3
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
            clrq_c = 134217729.0*clr_r
            clrq_d = -clr_r + clrq_c
            clrq_ah = clrq_c - clrq_d
            clrq_al = clr_r - clrq_ah
            clrq_p = clr_r*clr_r
            clrq_m1 = clrq_ah*clrq_ah
            clrq_e1 = clrq_m1 - clrq_p
            clrq_m2 = 2*clrq_ah*clrq_al
            clrq_e2 = clrq_e1 + clrq_m2
            clrq_m3 = clrq_al*clrq_al
            clrq_e = clrq_e2 + clrq_m3
            clr_d1 = cl_ng - clrq_p
            clr_d2 = clr_d1 - clrq_e
            clr_d3 = cl_nlg + clr_d2
            clr_rl = (1/2)*clr_d3/clr_r
            cl_fh = (884279719003555/281474976710656)/clr_r
            clp_ca = 134217729.0*cl_fh
            clp_da = -cl_fh + clp_ca
            clp_ah = clp_ca - clp_da
            clp_al = cl_fh - clp_ah
            clp_cb = 134217729.0*clr_r
            clp_db = clp_cb - clr_r
            clp_bh = clp_cb - clp_db
            clp_bl = -clp_bh + clr_r
            clp_p = cl_fh*clr_r
            clp_m1 = clp_ah*clp_bh
            clp_e1 = clp_m1 - clp_p
            clp_m2 = clp_ah*clp_bl
            clp_e2 = clp_e1 + clp_m2
            clp_m3 = clp_al*clp_bh
            clp_e3 = clp_e2 + clp_m3
            clp_m4 = clp_al*clp_bl
            clp_e = clp_e3 + clp_m4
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
            clc0_ca = 134217729.0*u0
            clc0_da = clc0_ca - u0
            clc0_ah = clc0_ca - clc0_da
            clc0_al = -clc0_ah + u0
            clc0_cb = 134217729.0*clf_s
            clc0_db = clc0_cb - clf_s
            clc0_bh = clc0_cb - clc0_db
            clc0_bl = -clc0_bh + clf_s
            clc0_p = clf_s*u0
            clc0_m1 = clc0_ah*clc0_bh
            clc0_e1 = clc0_m1 - clc0_p
            clc0_m2 = clc0_ah*clc0_bl
            clc0_e2 = clc0_e1 + clc0_m2
            clc0_m3 = clc0_al*clc0_bh
            clc0_e3 = clc0_e2 + clc0_m3
            clc0_m4 = clc0_al*clc0_bl
            clc0_e = clc0_e3 + clc0_m4
            cl_rho0 = clc0_e + clf_e*u0
            _c10 = (cl_rho0*clc0_p < 0)
            cl_cz0_then = (9007199254740991/9007199254740992)*clc0_p
            cl_cz0_else = clc0_p
            cl_cz0 = cl_cz0_then if _c10 else cl_cz0_else
            clc1_ca = 134217729.0*u1
            clc1_da = clc1_ca - u1
            clc1_ah = clc1_ca - clc1_da
            clc1_al = -clc1_ah + u1
            clc1_cb = 134217729.0*clf_s
            clc1_db = clc1_cb - clf_s
            clc1_bh = clc1_cb - clc1_db
            clc1_bl = -clc1_bh + clf_s
            clc1_p = clf_s*u1
            clc1_m1 = clc1_ah*clc1_bh
            clc1_e1 = clc1_m1 - clc1_p
            clc1_m2 = clc1_ah*clc1_bl
            clc1_e2 = clc1_e1 + clc1_m2
            clc1_m3 = clc1_al*clc1_bh
            clc1_e3 = clc1_e2 + clc1_m3
            clc1_m4 = clc1_al*clc1_bl
            clc1_e = clc1_e3 + clc1_m4
            cl_rho1 = clc1_e + clf_e*u1
            _c11 = (cl_rho1*clc1_p < 0)
            cl_cz1_then = (9007199254740991/9007199254740992)*clc1_p
            cl_cz1_else = clc1_p
            cl_cz1 = cl_cz1_then if _c11 else cl_cz1_else
            clc2_ca = 134217729.0*u2
            clc2_da = clc2_ca - u2
            clc2_ah = clc2_ca - clc2_da
            clc2_al = -clc2_ah + u2
            clc2_cb = 134217729.0*clf_s
            clc2_db = clc2_cb - clf_s
            clc2_bh = clc2_cb - clc2_db
            clc2_bl = -clc2_bh + clf_s
            clc2_p = clf_s*u2
            clc2_m1 = clc2_ah*clc2_bh
            clc2_e1 = clc2_m1 - clc2_p
            clc2_m2 = clc2_ah*clc2_bl
            clc2_e2 = clc2_e1 + clc2_m2
            clc2_m3 = clc2_al*clc2_bh
            clc2_e3 = clc2_e2 + clc2_m3
            clc2_m4 = clc2_al*clc2_bl
            clc2_e = clc2_e3 + clc2_m4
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
    an0_c = 134217729.0*a0
    an0_d = -a0 + an0_c
    an0_ah = an0_c - an0_d
    an0_al = a0 - an0_ah
    an0_p = a0*a0
    an0_m1 = an0_ah*an0_ah
    an0_e1 = an0_m1 - an0_p
    an0_m2 = 2*an0_ah*an0_al
    an0_e2 = an0_e1 + an0_m2
    an0_m3 = an0_al*an0_al
    an0_e = an0_e2 + an0_m3
    an1_c = 134217729.0*a1
    an1_d = -a1 + an1_c
    an1_ah = an1_c - an1_d
    an1_al = a1 - an1_ah
    an1_p = a1*a1
    an1_m1 = an1_ah*an1_ah
    an1_e1 = an1_m1 - an1_p
    an1_m2 = 2*an1_ah*an1_al
    an1_e2 = an1_e1 + an1_m2
    an1_m3 = an1_al*an1_al
    an1_e = an1_e2 + an1_m3
    an2_c = 134217729.0*a2
    an2_d = -a2 + an2_c
    an2_ah = an2_c - an2_d
    an2_al = a2 - an2_ah
    an2_p = a2*a2
    an2_m1 = an2_ah*an2_ah
    an2_e1 = an2_m1 - an2_p
    an2_m2 = 2*an2_ah*an2_al
    an2_e2 = an2_e1 + an2_m2
    an2_m3 = an2_al*an2_al
    an2_e = an2_e2 + an2_m3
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
    asq_c = 134217729.0*as_r
    asq_d = -as_r + asq_c
    asq_ah = asq_c - asq_d
    asq_al = as_r - asq_ah
    asq_p = as_r*as_r
    asq_m1 = asq_ah*asq_ah
    asq_e1 = asq_m1 - asq_p
    asq_m2 = 2*asq_ah*asq_al
    asq_e2 = asq_e1 + asq_m2
    asq_m3 = asq_al*asq_al
    asq_e = asq_e2 + asq_m3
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
    theta_ = math.atan2(s, c)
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
    pn0_c = 134217729.0*p0
    pn0_d = -p0 + pn0_c
    pn0_ah = pn0_c - pn0_d
    pn0_al = p0 - pn0_ah
    pn0_p = p0*p0
    pn0_m1 = pn0_ah*pn0_ah
    pn0_e1 = pn0_m1 - pn0_p
    pn0_m2 = 2*pn0_ah*pn0_al
    pn0_e2 = pn0_e1 + pn0_m2
    pn0_m3 = pn0_al*pn0_al
    pn0_e = pn0_e2 + pn0_m3
    pn1_c = 134217729.0*p1
    pn1_d = -p1 + pn1_c
    pn1_ah = pn1_c - pn1_d
    pn1_al = p1 - pn1_ah
    pn1_p = p1*p1
    pn1_m1 = pn1_ah*pn1_ah
    pn1_e1 = pn1_m1 - pn1_p
    pn1_m2 = 2*pn1_ah*pn1_al
    pn1_e2 = pn1_e1 + pn1_m2
    pn1_m3 = pn1_al*pn1_al
    pn1_e = pn1_e2 + pn1_m3
    pn2_c = 134217729.0*p2
    pn2_d = -p2 + pn2_c
    pn2_ah = pn2_c - pn2_d
    pn2_al = p2 - pn2_ah
    pn2_p = p2*p2
    pn2_m1 = pn2_ah*pn2_ah
    pn2_e1 = pn2_m1 - pn2_p
    pn2_m2 = 2*pn2_ah*pn2_al
    pn2_e2 = pn2_e1 + pn2_m2
    pn2_m3 = pn2_al*pn2_al
    pn2_e = pn2_e2 + pn2_m3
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
    psq_c = 134217729.0*ps_r
    psq_d = -ps_r + psq_c
    psq_ah = psq_c - psq_d
    psq_al = ps_r - psq_ah
    psq_p = ps_r*ps_r
    psq_m1 = psq_ah*psq_ah
    psq_e1 = psq_m1 - psq_p
    psq_m2 = 2*psq_ah*psq_al
    psq_e2 = psq_e1 + psq_m2
    psq_m3 = psq_al*psq_al
    psq_e = psq_e2 + psq_m3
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
    aw0d_ca = 134217729.0*aw0_e
    aw0d_da = -aw0_e + aw0d_ca
    aw0d_ah = aw0d_ca - aw0d_da
    aw0d_al = aw0_e - aw0d_ah
    aw0d_cb = 134217729.0*v_n
    aw0d_db = aw0d_cb - v_n
    aw0d_bh = aw0d_cb - aw0d_db
    aw0d_bl = -aw0d_bh + v_n
    aw0d_p = aw0_e*v_n
    aw0d_m1 = aw0d_ah*aw0d_bh
    aw0d_e1 = aw0d_m1 - aw0d_p
    aw0d_m2 = aw0d_ah*aw0d_bl
    aw0d_e2 = aw0d_e1 + aw0d_m2
    aw0d_m3 = aw0d_al*aw0d_bh
    aw0d_e3 = aw0d_e2 + aw0d_m3
    aw0d_m4 = aw0d_al*aw0d_bl
    aw0d_e = aw0d_e3 + aw0d_m4
    aw0_r1 = -aw0d_p + v0
    aw0_r2 = aw0_r1 - aw0d_e
    aw0_r3 = -aw0_e*v_nlo + aw0_r2
    aw0_elo = aw0_r3/v_n
    aw0p_ca = 134217729.0*theta_
    aw0p_da = aw0p_ca - theta_
    aw0p_ah = aw0p_ca - aw0p_da
    aw0p_al = -aw0p_ah + theta_
    aw0p_cb = 134217729.0*aw0_e
    aw0p_db = -aw0_e + aw0p_cb
    aw0p_bh = aw0p_cb - aw0p_db
    aw0p_bl = aw0_e - aw0p_bh
    aw0p_p = aw0_e*theta_
    aw0p_m1 = aw0p_ah*aw0p_bh
    aw0p_e1 = aw0p_m1 - aw0p_p
    aw0p_m2 = aw0p_ah*aw0p_bl
    aw0p_e2 = aw0p_e1 + aw0p_m2
    aw0p_m3 = aw0p_al*aw0p_bh
    aw0p_e3 = aw0p_e2 + aw0p_m3
    aw0p_m4 = aw0p_al*aw0p_bl
    aw0p_e = aw0p_e3 + aw0p_m4
    aw0_t = aw0_e*theta_lo + aw0_elo*theta_ + aw0p_e
    wb0 = sg*(aw0_t + aw0p_p)
    aw1_e = v1/v_n
    aw1d_ca = 134217729.0*aw1_e
    aw1d_da = -aw1_e + aw1d_ca
    aw1d_ah = aw1d_ca - aw1d_da
    aw1d_al = aw1_e - aw1d_ah
    aw1d_cb = 134217729.0*v_n
    aw1d_db = aw1d_cb - v_n
    aw1d_bh = aw1d_cb - aw1d_db
    aw1d_bl = -aw1d_bh + v_n
    aw1d_p = aw1_e*v_n
    aw1d_m1 = aw1d_ah*aw1d_bh
    aw1d_e1 = aw1d_m1 - aw1d_p
    aw1d_m2 = aw1d_ah*aw1d_bl
    aw1d_e2 = aw1d_e1 + aw1d_m2
    aw1d_m3 = aw1d_al*aw1d_bh
    aw1d_e3 = aw1d_e2 + aw1d_m3
    aw1d_m4 = aw1d_al*aw1d_bl
    aw1d_e = aw1d_e3 + aw1d_m4
    aw1_r1 = -aw1d_p + v1
    aw1_r2 = aw1_r1 - aw1d_e
    aw1_r3 = -aw1_e*v_nlo + aw1_r2
    aw1_elo = aw1_r3/v_n
    aw1p_ca = 134217729.0*theta_
    aw1p_da = aw1p_ca - theta_
    aw1p_ah = aw1p_ca - aw1p_da
    aw1p_al = -aw1p_ah + theta_
    aw1p_cb = 134217729.0*aw1_e
    aw1p_db = -aw1_e + aw1p_cb
    aw1p_bh = aw1p_cb - aw1p_db
    aw1p_bl = aw1_e - aw1p_bh
    aw1p_p = aw1_e*theta_
    aw1p_m1 = aw1p_ah*aw1p_bh
    aw1p_e1 = aw1p_m1 - aw1p_p
    aw1p_m2 = aw1p_ah*aw1p_bl
    aw1p_e2 = aw1p_e1 + aw1p_m2
    aw1p_m3 = aw1p_al*aw1p_bh
    aw1p_e3 = aw1p_e2 + aw1p_m3
    aw1p_m4 = aw1p_al*aw1p_bl
    aw1p_e = aw1p_e3 + aw1p_m4
    aw1_t = aw1_e*theta_lo + aw1_elo*theta_ + aw1p_e
    wb1 = sg*(aw1_t + aw1p_p)
    aw2_e = v2/v_n
    aw2d_ca = 134217729.0*aw2_e
    aw2d_da = -aw2_e + aw2d_ca
    aw2d_ah = aw2d_ca - aw2d_da
    aw2d_al = aw2_e - aw2d_ah
    aw2d_cb = 134217729.0*v_n
    aw2d_db = aw2d_cb - v_n
    aw2d_bh = aw2d_cb - aw2d_db
    aw2d_bl = -aw2d_bh + v_n
    aw2d_p = aw2_e*v_n
    aw2d_m1 = aw2d_ah*aw2d_bh
    aw2d_e1 = aw2d_m1 - aw2d_p
    aw2d_m2 = aw2d_ah*aw2d_bl
    aw2d_e2 = aw2d_e1 + aw2d_m2
    aw2d_m3 = aw2d_al*aw2d_bh
    aw2d_e3 = aw2d_e2 + aw2d_m3
    aw2d_m4 = aw2d_al*aw2d_bl
    aw2d_e = aw2d_e3 + aw2d_m4
    aw2_r1 = -aw2d_p + v2
    aw2_r2 = aw2_r1 - aw2d_e
    aw2_r3 = -aw2_e*v_nlo + aw2_r2
    aw2_elo = aw2_r3/v_n
    aw2p_ca = 134217729.0*theta_
    aw2p_da = aw2p_ca - theta_
    aw2p_ah = aw2p_ca - aw2p_da
    aw2p_al = -aw2p_ah + theta_
    aw2p_cb = 134217729.0*aw2_e
    aw2p_db = -aw2_e + aw2p_cb
    aw2p_bh = aw2p_cb - aw2p_db
    aw2p_bl = aw2_e - aw2p_bh
    aw2p_p = aw2_e*theta_
    aw2p_m1 = aw2p_ah*aw2p_bh
    aw2p_e1 = aw2p_m1 - aw2p_p
    aw2p_m2 = aw2p_ah*aw2p_bl
    aw2p_e2 = aw2p_e1 + aw2p_m2
    aw2p_m3 = aw2p_al*aw2p_bh
    aw2p_e3 = aw2p_e2 + aw2p_m3
    aw2p_m4 = aw2p_al*aw2p_bl
    aw2p_e = aw2p_e3 + aw2p_m4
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
    cln0_c = 134217729.0*u0
    cln0_d = cln0_c - u0
    cln0_ah = cln0_c - cln0_d
    cln0_al = -cln0_ah + u0
    cln0_p = u0*u0
    cln0_m1 = cln0_ah*cln0_ah
    cln0_e1 = cln0_m1 - cln0_p
    cln0_m2 = 2*cln0_ah*cln0_al
    cln0_e2 = cln0_e1 + cln0_m2
    cln0_m3 = cln0_al*cln0_al
    cln0_e = cln0_e2 + cln0_m3
    cln1_c = 134217729.0*u1
    cln1_d = cln1_c - u1
    cln1_ah = cln1_c - cln1_d
    cln1_al = -cln1_ah + u1
    cln1_p = u1*u1
    cln1_m1 = cln1_ah*cln1_ah
    cln1_e1 = cln1_m1 - cln1_p
    cln1_m2 = 2*cln1_ah*cln1_al
    cln1_e2 = cln1_e1 + cln1_m2
    cln1_m3 = cln1_al*cln1_al
    cln1_e = cln1_e2 + cln1_m3
    cln2_c = 134217729.0*u2
    cln2_d = cln2_c - u2
    cln2_ah = cln2_c - cln2_d
    cln2_al = -cln2_ah + u2
    cln2_p = u2*u2
    cln2_m1 = cln2_ah*cln2_ah
    cln2_e1 = cln2_m1 - cln2_p
    cln2_m2 = 2*cln2_ah*cln2_al
    cln2_e2 = cln2_e1 + cln2_m2
    cln2_m3 = cln2_al*cln2_al
    cln2_e = cln2_e2 + cln2_m3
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
    clrq_c = 134217729.0*clr_r
    clrq_d = -clr_r + clrq_c
    clrq_ah = clrq_c - clrq_d
    clrq_al = clr_r - clrq_ah
    clrq_p = clr_r*clr_r
    clrq_m1 = clrq_ah*clrq_ah
    clrq_e1 = clrq_m1 - clrq_p
    clrq_m2 = 2*clrq_ah*clrq_al
    clrq_e2 = clrq_e1 + clrq_m2
    clrq_m3 = clrq_al*clrq_al
    clrq_e = clrq_e2 + clrq_m3
    clr_d1 = cl_ng - clrq_p
    clr_d2 = clr_d1 - clrq_e
    clr_d3 = cl_nlg + clr_d2
    clr_rl = (1/2)*clr_d3/clr_r
    cl_fh = (884279719003555/281474976710656)/clr_r
    clp_ca = 134217729.0*cl_fh
    clp_da = -cl_fh + clp_ca
    clp_ah = clp_ca - clp_da
    clp_al = cl_fh - clp_ah
    clp_cb = 134217729.0*clr_r
    clp_db = clp_cb - clr_r
    clp_bh = clp_cb - clp_db
    clp_bl = -clp_bh + clr_r
    clp_p = cl_fh*clr_r
    clp_m1 = clp_ah*clp_bh
    clp_e1 = clp_m1 - clp_p
    clp_m2 = clp_ah*clp_bl
    clp_e2 = clp_e1 + clp_m2
    clp_m3 = clp_al*clp_bh
    clp_e3 = clp_e2 + clp_m3
    clp_m4 = clp_al*clp_bl
    clp_e = clp_e3 + clp_m4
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
    clc0_ca = 134217729.0*u0
    clc0_da = clc0_ca - u0
    clc0_ah = clc0_ca - clc0_da
    clc0_al = -clc0_ah + u0
    clc0_cb = 134217729.0*clf_s
    clc0_db = clc0_cb - clf_s
    clc0_bh = clc0_cb - clc0_db
    clc0_bl = -clc0_bh + clf_s
    clc0_p = clf_s*u0
    clc0_m1 = clc0_ah*clc0_bh
    clc0_e1 = clc0_m1 - clc0_p
    clc0_m2 = clc0_ah*clc0_bl
    clc0_e2 = clc0_e1 + clc0_m2
    clc0_m3 = clc0_al*clc0_bh
    clc0_e3 = clc0_e2 + clc0_m3
    clc0_m4 = clc0_al*clc0_bl
    clc0_e = clc0_e3 + clc0_m4
    cl_rho0 = clc0_e + clf_e*u0
    if (cl_rho0*clc0_p < 0):
        cl_cz0 = (9007199254740991/9007199254740992)*clc0_p
    else:
        cl_cz0 = clc0_p
    clc1_ca = 134217729.0*u1
    clc1_da = clc1_ca - u1
    clc1_ah = clc1_ca - clc1_da
    clc1_al = -clc1_ah + u1
    clc1_cb = 134217729.0*clf_s
    clc1_db = clc1_cb - clf_s
    clc1_bh = clc1_cb - clc1_db
    clc1_bl = -clc1_bh + clf_s
    clc1_p = clf_s*u1
    clc1_m1 = clc1_ah*clc1_bh
    clc1_e1 = clc1_m1 - clc1_p
    clc1_m2 = clc1_ah*clc1_bl
    clc1_e2 = clc1_e1 + clc1_m2
    clc1_m3 = clc1_al*clc1_bh
    clc1_e3 = clc1_e2 + clc1_m3
    clc1_m4 = clc1_al*clc1_bl
    clc1_e = clc1_e3 + clc1_m4
    cl_rho1 = clc1_e + clf_e*u1
    if (cl_rho1*clc1_p < 0):
        cl_cz1 = (9007199254740991/9007199254740992)*clc1_p
    else:
        cl_cz1 = clc1_p
    clc2_ca = 134217729.0*u2
    clc2_da = clc2_ca - u2
    clc2_ah = clc2_ca - clc2_da
    clc2_al = -clc2_ah + u2
    clc2_cb = 134217729.0*clf_s
    clc2_db = clc2_cb - clf_s
    clc2_bh = clc2_cb - clc2_db
    clc2_bl = -clc2_bh + clf_s
    clc2_p = clf_s*u2
    clc2_m1 = clc2_ah*clc2_bh
    clc2_e1 = clc2_m1 - clc2_p
    clc2_m2 = clc2_ah*clc2_bl
    clc2_e2 = clc2_e1 + clc2_m2
    clc2_m3 = clc2_al*clc2_bh
    clc2_e3 = clc2_e2 + clc2_m3
    clc2_m4 = clc2_al*clc2_bl
    clc2_e = clc2_e3 + clc2_m4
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
def rotation_residual(R, err, det):
    """(|R R^T - I|_F, det R)

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs err (n,), det (n,), written in place.
    Derived in ``rotations.derivations.so3.residual_kernel``.
    """
    rows = R.shape[0]
    for i in range(rows):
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


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'hat': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(),)),), outputs=(('S', (3, 3)),)),
    'exp_map': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'log_map': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('w', (3,)),)),
    'rotation_residual': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(),)),), outputs=(('err', ()), ('det', ()))),
}
