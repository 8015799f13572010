# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/so3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 76da8d056e05dedb7c0278dd692774ccb5f51da4395df889751e00c0aa09a644
"""Generated kernels: hat, exp_map, log_map, rotation_residual."""
import math

import numpy as np

from .._jit import jit
from ..spec import Arg, Finite, IsRotation, Signature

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



@jit
def exp_map(w, R):
    """Rodrigues: R = I + A(t) S + B(t) S^2, S = hat(w), t = |w|.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.so3.exp_kernel``.
    """
    rows = w.shape[0]
    w_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    t2_b = np.empty(BLOCK)
    _c1_b = np.empty(BLOCK, np.bool_)
    t2_e_b = np.empty(BLOCK)
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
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
            t2 = w0*w0 + w1*w1 + w2*w2
            t2_b[j] = t2
            _c1 = (t2 < 1/100000000)
            _c1_b[j] = _c1
            t2_e = 1 if _c1 else t2
            t2_e_b[j] = t2_e
            _1 = math.sqrt(t2_e)
            _1_b[j] = _1
            _2 = (1/2)*_1
            _2_b[j] = _2
        for j in range(block):
            _2 = _2_b[j]
            _3 = math.sin(_2)
            _3_b[j] = _3
            _f2 = math.cos(_2)
            _f2_b[j] = _f2
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = t2_b[j]
            _c1 = _c1_b[j]
            t2_e = t2_e_b[j]
            _1 = _1_b[j]
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            A_then = 1 - 1/6*t2
            B_then = 1/2 - 1/24*t2
            A_else = 2 * _3 * _f2 / _1
            B_else = 2*_3*_3/t2_e
            A = A_then if _c1 else A_else
            B = B_then if _c1 else B_else
            _4 = w1*w1
            _5 = w2*w2
            _6 = A*w2
            _7 = A*w1
            _8 = B*w0
            _9 = w0*w0
            _10 = A*w0
            R_b[0, j] = B*(-_4 - _5) + 1
            R_b[1, j] = B*w0*w1 - _6
            R_b[2, j] = _7 + _8*w2
            R_b[3, j] = _6 + _8*w1
            R_b[4, j] = B*(-_5 - _9) + 1
            R_b[5, j] = B*w1*w2 - _10
            R_b[6, j] = B*w0*w2 - _7
            R_b[7, j] = B*w1*w2 + _10
            R_b[8, j] = B*(-_4 - _9) + 1
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def exp_map_scalar(w0, w1, w2):
    """Rodrigues: R = I + A(t) S + B(t) S^2, S = hat(w), t = |w|. Single-input path (floats in, one tuple of floats per output)."""
    t2 = w0*w0 + w1*w1 + w2*w2
    if (t2 < 1/100000000):
        A = 1 - 1/6*t2
        B = 1/2 - 1/24*t2
    else:
        _1 = math.sqrt(t2)
        _2 = (1/2)*_1
        _3 = math.sin(_2)
        A = 2*_3*math.cos(_2)/_1
        B = 2*_3*_3/t2
    _4 = w1*w1
    _5 = w2*w2
    _6 = A*w2
    _7 = A*w1
    _8 = B*w0
    _9 = w0*w0
    _10 = A*w0
    return (B*(-_4 - _5) + 1, B*w0*w1 - _6, _7 + _8*w2, _6 + _8*w1, B*(-_5 - _9) + 1, B*w1*w2 - _10, B*w0*w2 - _7, B*w1*w2 + _10, B*(-_4 - _9) + 1),



@jit
def log_map(R, w):
    """w = theta/sin(theta) * vee(R - R^T)/2; near pi the axis comes from (R + R^T)/2 - cos(theta) I.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs w (n, 3), written in place.
    Derived in ``rotations.derivations.so3.log_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    w_b = np.empty((3, BLOCK))
    a0_b = np.empty(BLOCK)
    a1_b = np.empty(BLOCK)
    a2_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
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
            c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
            c_b[j] = c
            s = math.sqrt(a0*a0 + a1*a1 + a2*a2)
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
            c = c_b[j]
            s = s_b[j]
            theta_ = theta__b[j]
            t2 = theta_*theta_
            _c1 = (c < -1/2) or (t2 < 1/100000000)
            s_e = 1 if _c1 else s
            k_then = (1/6)*t2 + 1
            k_else = theta_/s_e
            k = k_then if _c1 else k_else
            _k2_0 = -c + r00
            _k2_1 = -c + r11
            _k2_2 = -c + r22
            _k2 = 0 if _k2_0 >= _k2_1 and _k2_0 >= _k2_2 else 1 if _k2_1 >= _k2_2 else 2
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
            p0 = p0_o0 if _k2 == 0 else p0_o1 if _k2 == 1 else p0_o2
            p1 = p1_o0 if _k2 == 0 else p1_o1 if _k2 == 1 else p1_o2
            p2 = p2_o0 if _k2 == 0 else p2_o1 if _k2 == 1 else p2_o2
            p_a = p_a_o0 if _k2 == 0 else p_a_o1 if _k2 == 1 else p_a_o2
            p_norm = math.sqrt(p0*p0 + p1*p1 + p2*p2)
            _c3 = (c < -1/2)
            p_norm_t = p_norm if _c3 else 1
            _1 = theta_*math.copysign(1.0, p_a)/p_norm_t
            w0_then = _1*p0
            w1_then = _1*p1
            w2_then = _1*p2
            w0_else = a0*k
            w1_else = a1*k
            w2_else = a2*k
            w0 = w0_then if _c3 else w0_else
            w1 = w1_then if _c3 else w1_else
            w2 = w2_then if _c3 else w2_else
            w_b[0, j] = w0
            w_b[1, j] = w1
            w_b[2, j] = w2
        for j in range(block):
            i = lo + j
            for col in range(3):
                w[i, col] = w_b[col, j]


def log_map_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """w = theta/sin(theta) * vee(R - R^T)/2; near pi the axis comes from (R + R^T)/2 - cos(theta) I. Single-input path (floats in, one tuple of floats per output)."""
    a0 = -1/2*r12 + (1/2)*r21
    a1 = (1/2)*r02 - 1/2*r20
    a2 = -1/2*r01 + (1/2)*r10
    c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
    s = math.sqrt(a0*a0 + a1*a1 + a2*a2)
    theta_ = math.atan2(s, c)
    t2 = theta_*theta_
    if (c < -1/2) or (t2 < 1/100000000):
        k = (1/6)*t2 + 1
    else:
        k = theta_/s
    _k2_0 = -c + r00
    _k2_1 = -c + r11
    _k2_2 = -c + r22
    _k2 = 0 if _k2_0 >= _k2_1 and _k2_0 >= _k2_2 else 1 if _k2_1 >= _k2_2 else 2
    if _k2 == 0:
        p0 = -c + r00
        p1 = (1/2)*r01 + (1/2)*r10
        p2 = (1/2)*r02 + (1/2)*r20
        p_a = a0
    elif _k2 == 1:
        p0 = (1/2)*r01 + (1/2)*r10
        p1 = -c + r11
        p2 = (1/2)*r12 + (1/2)*r21
        p_a = a1
    else:
        p0 = (1/2)*r02 + (1/2)*r20
        p1 = (1/2)*r12 + (1/2)*r21
        p2 = -c + r22
        p_a = a2
    p_norm = math.sqrt(p0*p0 + p1*p1 + p2*p2)
    if (c < -1/2):
        _1 = theta_*math.copysign(1.0, p_a)/p_norm
        w0 = _1*p0
        w1 = _1*p1
        w2 = _1*p2
    else:
        w0 = a0*k
        w1 = a1*k
        w2 = a2*k
    return (w0, w1, w2),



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


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'hat': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(),)),), outputs=(('S', (3, 3)),)),
    'exp_map': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'log_map': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('w', (3,)),)),
    'rotation_residual': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(),)),), outputs=(('err', ()), ('det', ()))),
}
