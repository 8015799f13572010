# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/euler_seq.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 39e63eba094479bbb046ccb7515ade7c94346754893e8d54195e6967cdd6ec31
"""Generated kernels: euler_to_matrix_xyx, matrix_to_euler_xyx, euler_to_quat_xyx, quat_to_euler_xyx, euler_to_quat_xyz, quat_to_euler_xyz, euler_to_matrix_xzx, matrix_to_euler_xzx, euler_to_quat_xzx, quat_to_euler_xzx, euler_to_matrix_xzy, matrix_to_euler_xzy, euler_to_quat_xzy, quat_to_euler_xzy, euler_to_matrix_yxy, matrix_to_euler_yxy, euler_to_quat_yxy, quat_to_euler_yxy, euler_to_matrix_yxz, matrix_to_euler_yxz, euler_to_quat_yxz, quat_to_euler_yxz, euler_to_matrix_yzx, matrix_to_euler_yzx, euler_to_quat_yzx, quat_to_euler_yzx, euler_to_matrix_yzy, matrix_to_euler_yzy, euler_to_quat_yzy, quat_to_euler_yzy, euler_to_matrix_zxy, matrix_to_euler_zxy, euler_to_quat_zxy, quat_to_euler_zxy, euler_to_matrix_zxz, matrix_to_euler_zxz, euler_to_quat_zxz, quat_to_euler_zxz, euler_to_matrix_zyx, matrix_to_euler_zyx, euler_to_quat_zyx, quat_to_euler_zyx, euler_to_matrix_zyz, matrix_to_euler_zyz, euler_to_quat_zyz, quat_to_euler_zyz."""
import math

import numpy as np

from .._jit import jit
from ..spec import Arg, Finite, IsRotation, NonZero, Rescaled, Signature

BLOCK = 512


@jit
def euler_to_matrix_xyx(angles, R):
    """R = Rx(gamma) Ry(beta) Rx(alpha) (extrinsic 'xyx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xyx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(beta)
            _1_b[j] = _1
            _2 = math.sin(alpha)
            _2_b[j] = _2
            _3 = math.sin(beta)
            _3_b[j] = _3
            _4 = math.cos(alpha)
            _4_b[j] = _4
            _5 = math.sin(gamma)
            _5_b[j] = _5
            _6 = math.cos(gamma)
            _6_b[j] = _6
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _6 = _6_b[j]
            _7 = _2*_5
            _8 = _2*_6
            _9 = _4*_5
            R_b[0, j] = _1
            R_b[1, j] = _2*_3
            R_b[2, j] = _3*_4
            R_b[3, j] = _3*_5
            R_b[4, j] = -_1*_7 + _4*_6
            R_b[5, j] = -_1*_9 - _8
            R_b[6, j] = -_3*_6
            R_b[7, j] = _1*_8 + _9
            R_b[8, j] = _1*_4*_6 - _7
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_xyx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Ry(beta) Rx(alpha) (extrinsic 'xyx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(beta)
    _2 = math.sin(alpha)
    _3 = math.sin(beta)
    _4 = math.cos(alpha)
    _5 = math.sin(gamma)
    _6 = math.cos(gamma)
    _7 = _2*_5
    _8 = _2*_6
    _9 = _4*_5
    return (_1, _2*_3, _3*_4, _3*_5, -_1*_7 + _4*_6, -_1*_9 - _8, -_3*_6, _1*_8 + _9, _1*_4*_6 - _7),



@jit
def matrix_to_euler_xyx(R, angles):
    """(alpha, beta, gamma) of extrinsic 'xyx', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xyx_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r20/h_t
            s_g_then = r10/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r00)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_xyx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'xyx', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = -r20/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r12 - r22*s_g, c_g*r11 + r21*s_g), math.atan2(h, r00), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_xyx(angles, q):
    """q = qx(gamma) qy(beta) qx(alpha) (extrinsic 'xyx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_xyx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*gamma
            _4_b[j] = _4
            _6 = (1/2)*beta
            _6_b[j] = _6
            _8 = (1/2)*alpha
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.cos(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_8)
            _11_b[j] = _11
            _12 = math.cos(_4)
            _12_b[j] = _12
            _13 = math.sin(_6)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _13*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_7)
            q_b[1, j] = s*(_10*_12 + _11*_5*_7)
            q_b[2, j] = s*(_11*_12*_13 + _14*_5)
            q_b[3, j] = s*(_11*_13*_5 - _12*_14)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_xyx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qy(beta) qx(alpha) (extrinsic 'xyx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*gamma
    _5 = math.sin(_4)
    _6 = (1/2)*beta
    _7 = math.cos(_6)
    _8 = (1/2)*alpha
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_8)
    _12 = math.cos(_4)
    _13 = math.sin(_6)
    _14 = _13*_9
    return (s*(-_10*_5 + _11*_12*_7), s*(_10*_12 + _11*_5*_7), s*(_11*_12*_13 + _14*_5), s*(_11*_13*_5 - _12*_14)),



@jit
def quat_to_euler_xyx(q, angles):
    """(alpha, beta, gamma) of extrinsic 'xyx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_xyx_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qx
            b_b[j] = b
            c = qy
            c_b[j] = c
            d = qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_xyx_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'xyx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qy
    d = qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),



@jit
def euler_to_quat_xyz(angles, q):
    """q = qz(gamma) qy(beta) qx(alpha) (extrinsic 'xyz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_xyz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*alpha
            _4_b[j] = _4
            _6 = (1/2)*beta
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_4)
            _11_b[j] = _11
            _12 = math.cos(_6)
            _12_b[j] = _12
            _13 = math.cos(_8)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, _f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _12*_13
            _15 = _13*_7
            q_b[0, j] = s*(_10*_5 + _11*_14)
            q_b[1, j] = s*(-_10*_11 + _14*_5)
            q_b[2, j] = s*(_11*_15 + _12*_5*_9)
            q_b[3, j] = s*(_11*_12*_9 - _15*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_xyz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qy(beta) qx(alpha) (extrinsic 'xyz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*alpha
    _5 = math.sin(_4)
    _6 = (1/2)*beta
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_4)
    _12 = math.cos(_6)
    _13 = math.cos(_8)
    _14 = _12*_13
    _15 = _13*_7
    return (s*(_10*_5 + _11*_14), s*(-_10*_11 + _14*_5), s*(_11*_15 + _12*_5*_9), s*(_11*_12*_9 - _15*_5)),



@jit
def quat_to_euler_xyz(q, angles):
    """(alpha, beta, gamma) of extrinsic 'xyz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_xyz_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            a_b[j] = a
            b = qx + qz
            b_b[j] = b
            c = qw + qy
            c_b[j] = c
            d = -qx + qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_xyz_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'xyz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = qx + qz
    c = qw + qy
    d = -qx + qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, gw),



@jit
def euler_to_matrix_xzx(angles, R):
    """R = Rx(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xzx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(beta)
            _1_b[j] = _1
            _2 = math.sin(beta)
            _2_b[j] = _2
            _3 = math.cos(alpha)
            _3_b[j] = _3
            _4 = math.sin(alpha)
            _4_b[j] = _4
            _5 = math.cos(gamma)
            _5_b[j] = _5
            _6 = math.sin(gamma)
            _6_b[j] = _6
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _6 = _6_b[j]
            _7 = _4*_6
            _8 = _3*_6
            _9 = _4*_5
            R_b[0, j] = _1
            R_b[1, j] = -_2*_3
            R_b[2, j] = _2*_4
            R_b[3, j] = _2*_5
            R_b[4, j] = _1*_3*_5 - _7
            R_b[5, j] = -_1*_9 - _8
            R_b[6, j] = _2*_6
            R_b[7, j] = _1*_8 + _9
            R_b[8, j] = -_1*_7 + _3*_5
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_xzx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(beta)
    _2 = math.sin(beta)
    _3 = math.cos(alpha)
    _4 = math.sin(alpha)
    _5 = math.cos(gamma)
    _6 = math.sin(gamma)
    _7 = _4*_6
    _8 = _3*_6
    _9 = _4*_5
    return (_1, -_2*_3, _2*_4, _2*_5, _1*_3*_5 - _7, -_1*_9 - _8, _2*_6, _1*_8 + _9, -_1*_7 + _3*_5),



@jit
def matrix_to_euler_xzx(R, angles):
    """(alpha, beta, gamma) of extrinsic 'xzx', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xzx_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r10/h_t
            s_g_then = r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r00)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_xzx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'xzx', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = r10/h
        s_g = r20/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r21 - r11*s_g, c_g*r22 - r12*s_g), math.atan2(h, r00), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_xzx(angles, q):
    """q = qx(gamma) qz(beta) qx(alpha) (extrinsic 'xzx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_xzx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*gamma
            _4_b[j] = _4
            _6 = (1/2)*beta
            _6_b[j] = _6
            _8 = (1/2)*alpha
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.cos(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_8)
            _11_b[j] = _11
            _12 = math.cos(_4)
            _12_b[j] = _12
            _13 = math.sin(_6)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _12*_13
            _15 = _13*_5
            q_b[0, j] = s*(-_10*_5 + _11*_12*_7)
            q_b[1, j] = s*(_10*_12 + _11*_5*_7)
            q_b[2, j] = s*(-_11*_15 + _14*_9)
            q_b[3, j] = s*(_11*_14 + _15*_9)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_xzx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qz(beta) qx(alpha) (extrinsic 'xzx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*gamma
    _5 = math.sin(_4)
    _6 = (1/2)*beta
    _7 = math.cos(_6)
    _8 = (1/2)*alpha
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_8)
    _12 = math.cos(_4)
    _13 = math.sin(_6)
    _14 = _12*_13
    _15 = _13*_5
    return (s*(-_10*_5 + _11*_12*_7), s*(_10*_12 + _11*_5*_7), s*(-_11*_15 + _14*_9), s*(_11*_14 + _15*_9)),



@jit
def quat_to_euler_xzx(q, angles):
    """(alpha, beta, gamma) of extrinsic 'xzx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_xzx_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qx
            b_b[j] = b
            c = qz
            c_b[j] = c
            d = -qy
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_xzx_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'xzx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qz
    d = -qy
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),



@jit
def euler_to_matrix_xzy(angles, R):
    """R = Ry(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xzy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(beta)
            _1_b[j] = _1
            _2 = math.cos(gamma)
            _2_b[j] = _2
            _3 = math.sin(alpha)
            _3_b[j] = _3
            _4 = math.sin(gamma)
            _4_b[j] = _4
            _6 = math.sin(beta)
            _6_b[j] = _6
            _7 = math.cos(alpha)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _7 = _7_b[j]
            _5 = _3*_4
            _8 = _4*_7
            _9 = _2*_3
            R_b[0, j] = _1*_2
            R_b[1, j] = -_2*_6*_7 + _5
            R_b[2, j] = _6*_9 + _8
            R_b[3, j] = _6
            R_b[4, j] = _1*_7
            R_b[5, j] = -_1*_3
            R_b[6, j] = -_1*_4
            R_b[7, j] = _6*_8 + _9
            R_b[8, j] = _2*_7 - _5*_6
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_xzy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(beta)
    _2 = math.cos(gamma)
    _3 = math.sin(alpha)
    _4 = math.sin(gamma)
    _5 = _3*_4
    _6 = math.sin(beta)
    _7 = math.cos(alpha)
    _8 = _4*_7
    _9 = _2*_3
    return (_1*_2, -_2*_6*_7 + _5, _6*_9 + _8, _6, _1*_7, -_1*_3, -_1*_4, _6*_8 + _9, _2*_7 - _5*_6),



@jit
def matrix_to_euler_xzy(R, angles):
    """(alpha, beta, gamma) of extrinsic 'xzy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xzy_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r00 = R_b[0, j]
            r20 = R_b[6, j]
            h = math.sqrt(r00*r00 + r20*r20)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r00/h_t
            s_g_then = -r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(r10, h)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_xzy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'xzy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00*r00 + r20*r20)
    if (h > 0):
        c_g = r00/h
        s_g = -r20/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r21 + r01*s_g, c_g*r22 + r02*s_g), math.atan2(r10, h), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_xzy(angles, q):
    """q = qy(gamma) qz(beta) qx(alpha) (extrinsic 'xzy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_xzy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*alpha
            _4_b[j] = _4
            _6 = (1/2)*beta
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_4)
            _11_b[j] = _11
            _12 = math.cos(_6)
            _12_b[j] = _12
            _13 = math.cos(_8)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _12*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_13)
            q_b[1, j] = s*(_10*_11 + _12*_13*_5)
            q_b[2, j] = s*(_11*_14 + _13*_5*_7)
            q_b[3, j] = s*(_11*_13*_7 - _14*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_xzy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qz(beta) qx(alpha) (extrinsic 'xzy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, -math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*alpha
    _5 = math.sin(_4)
    _6 = (1/2)*beta
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_4)
    _12 = math.cos(_6)
    _13 = math.cos(_8)
    _14 = _12*_9
    return (s*(-_10*_5 + _11*_12*_13), s*(_10*_11 + _12*_13*_5), s*(_11*_14 + _13*_5*_7), s*(_11*_13*_7 - _14*_5)),



@jit
def quat_to_euler_xzy(q, angles):
    """(alpha, beta, gamma) of extrinsic 'xzy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_xzy_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            a_b[j] = a
            b = qx - qy
            b_b[j] = b
            c = qw + qz
            c_b[j] = c
            d = -qx - qy
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = -gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_xzy_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'xzy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx - qy
    c = qw + qz
    d = -qx - qy
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, -gw),



@jit
def euler_to_matrix_yxy(angles, R):
    """R = Ry(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yxy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(gamma)
            _2_b[j] = _2
            _3 = math.cos(beta)
            _3_b[j] = _3
            _4 = math.sin(alpha)
            _4_b[j] = _4
            _5 = math.sin(gamma)
            _5_b[j] = _5
            _7 = math.sin(beta)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _6 = _4*_5
            _8 = _2*_4
            _9 = _1*_5
            R_b[0, j] = _1*_2 - _3*_6
            R_b[1, j] = _5*_7
            R_b[2, j] = _3*_9 + _8
            R_b[3, j] = _4*_7
            R_b[4, j] = _3
            R_b[5, j] = -_1*_7
            R_b[6, j] = -_3*_8 - _9
            R_b[7, j] = _2*_7
            R_b[8, j] = _1*_2*_3 - _6
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_yxy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(gamma)
    _3 = math.cos(beta)
    _4 = math.sin(alpha)
    _5 = math.sin(gamma)
    _6 = _4*_5
    _7 = math.sin(beta)
    _8 = _2*_4
    _9 = _1*_5
    return (_1*_2 - _3*_6, _5*_7, _3*_9 + _8, _4*_7, _3, -_1*_7, -_3*_8 - _9, _2*_7, _1*_2*_3 - _6),



@jit
def matrix_to_euler_yxy(R, angles):
    """(alpha, beta, gamma) of extrinsic 'yxy', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yxy_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r21/h_t
            s_g_then = r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r11)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_yxy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'yxy', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = r21/h
        s_g = r01/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r02 - r22*s_g, c_g*r00 - r20*s_g), math.atan2(h, r11), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_yxy(angles, q):
    """q = qy(gamma) qx(beta) qy(alpha) (extrinsic 'yxy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_yxy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*beta
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.cos(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_6)
            _11_b[j] = _11
            _12 = math.cos(_8)
            _12_b[j] = _12
            _13 = math.sin(_4)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _12*_7
            _15 = _11*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_5)
            q_b[1, j] = s*(_10*_13 + _11*_12*_13)
            q_b[2, j] = s*(_14*_5 + _15*_5)
            q_b[3, j] = s*(_13*_14 - _13*_15)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_yxy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qx(beta) qy(alpha) (extrinsic 'yxy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*beta
    _5 = math.cos(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_6)
    _12 = math.cos(_8)
    _13 = math.sin(_4)
    _14 = _12*_7
    _15 = _11*_9
    return (s*(-_10*_5 + _11*_12*_5), s*(_10*_13 + _11*_12*_13), s*(_14*_5 + _15*_5), s*(_13*_14 - _13*_15)),



@jit
def quat_to_euler_yxy(q, angles):
    """(alpha, beta, gamma) of extrinsic 'yxy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_yxy_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qy
            b_b[j] = b
            c = qx
            c_b[j] = c
            d = -qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_yxy_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'yxy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qx
    d = -qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),



@jit
def euler_to_matrix_yxz(angles, R):
    """R = Rz(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yxz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(gamma)
            _2_b[j] = _2
            _3 = math.sin(beta)
            _3_b[j] = _3
            _4 = math.sin(alpha)
            _4_b[j] = _4
            _5 = math.sin(gamma)
            _5_b[j] = _5
            _7 = math.cos(beta)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _6 = _4*_5
            _8 = _2*_4
            _9 = _1*_5
            R_b[0, j] = _1*_2 - _3*_6
            R_b[1, j] = -_5*_7
            R_b[2, j] = _3*_9 + _8
            R_b[3, j] = _3*_8 + _9
            R_b[4, j] = _2*_7
            R_b[5, j] = -_1*_2*_3 + _6
            R_b[6, j] = -_4*_7
            R_b[7, j] = _3
            R_b[8, j] = _1*_7
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_yxz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(gamma)
    _3 = math.sin(beta)
    _4 = math.sin(alpha)
    _5 = math.sin(gamma)
    _6 = _4*_5
    _7 = math.cos(beta)
    _8 = _2*_4
    _9 = _1*_5
    return (_1*_2 - _3*_6, -_5*_7, _3*_9 + _8, _3*_8 + _9, _2*_7, -_1*_2*_3 + _6, -_4*_7, _3, _1*_7),



@jit
def matrix_to_euler_yxz(R, angles):
    """(alpha, beta, gamma) of extrinsic 'yxz', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yxz_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r01 = R_b[1, j]
            r11 = R_b[4, j]
            h = math.sqrt(r01*r01 + r11*r11)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = -r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(r21, h)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_yxz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'yxz', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r11*r11)
    if (h > 0):
        c_g = r11/h
        s_g = -r01/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r02 + r12*s_g, c_g*r00 + r10*s_g), math.atan2(r21, h), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_yxz(angles, q):
    """q = qz(gamma) qx(beta) qy(alpha) (extrinsic 'yxz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_yxz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*beta
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_6)
            _11_b[j] = _11
            _12 = math.cos(_4)
            _12_b[j] = _12
            _13 = math.cos(_8)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _13*_7
            _15 = _11*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_13)
            q_b[1, j] = s*(-_10*_12 + _11*_13*_5)
            q_b[2, j] = s*(_12*_14 + _15*_5)
            q_b[3, j] = s*(_12*_15 + _14*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_yxz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qx(beta) qy(alpha) (extrinsic 'yxz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, -math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*beta
    _5 = math.sin(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_6)
    _12 = math.cos(_4)
    _13 = math.cos(_8)
    _14 = _13*_7
    _15 = _11*_9
    return (s*(-_10*_5 + _11*_12*_13), s*(-_10*_12 + _11*_13*_5), s*(_12*_14 + _15*_5), s*(_12*_15 + _14*_5)),



@jit
def quat_to_euler_yxz(q, angles):
    """(alpha, beta, gamma) of extrinsic 'yxz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_yxz_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            a_b[j] = a
            b = qy - qz
            b_b[j] = b
            c = qw + qx
            c_b[j] = c
            d = -qy - qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = -gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_yxz_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'yxz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy - qz
    c = qw + qx
    d = -qy - qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, -gw),



@jit
def euler_to_matrix_yzx(angles, R):
    """R = Rx(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yzx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(beta)
            _2_b[j] = _2
            _3 = math.sin(beta)
            _3_b[j] = _3
            _4 = math.sin(alpha)
            _4_b[j] = _4
            _5 = math.sin(gamma)
            _5_b[j] = _5
            _7 = math.cos(gamma)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _6 = _4*_5
            _8 = _1*_7
            _9 = _4*_7
            R_b[0, j] = _1*_2
            R_b[1, j] = -_3
            R_b[2, j] = _2*_4
            R_b[3, j] = _3*_8 + _6
            R_b[4, j] = _2*_7
            R_b[5, j] = -_1*_5 + _3*_9
            R_b[6, j] = _1*_3*_5 - _9
            R_b[7, j] = _2*_5
            R_b[8, j] = _3*_6 + _8
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_yzx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(beta)
    _3 = math.sin(beta)
    _4 = math.sin(alpha)
    _5 = math.sin(gamma)
    _6 = _4*_5
    _7 = math.cos(gamma)
    _8 = _1*_7
    _9 = _4*_7
    return (_1*_2, -_3, _2*_4, _3*_8 + _6, _2*_7, -_1*_5 + _3*_9, _1*_3*_5 - _9, _2*_5, _3*_6 + _8),



@jit
def matrix_to_euler_yzx(R, angles):
    """(alpha, beta, gamma) of extrinsic 'yzx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yzx_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r11 = R_b[4, j]
            r21 = R_b[7, j]
            h = math.sqrt(r11*r11 + r21*r21)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(-r01, h)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_yzx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'yzx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r11*r11 + r21*r21)
    if (h > 0):
        c_g = r11/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r20 + r10*s_g, c_g*r22 - r12*s_g), math.atan2(-r01, h), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_yzx(angles, q):
    """q = qx(gamma) qz(beta) qy(alpha) (extrinsic 'yzx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_yzx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*gamma
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*beta
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_4)
            _11_b[j] = _11
            _12 = math.cos(_6)
            _12_b[j] = _12
            _13 = math.cos(_8)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, _f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _13*_7
            _15 = _12*_9
            q_b[0, j] = s*(_10*_5 + _11*_12*_13)
            q_b[1, j] = s*(-_10*_11 + _12*_13*_5)
            q_b[2, j] = s*(_11*_14 - _15*_5)
            q_b[3, j] = s*(_11*_15 + _14*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_yzx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qz(beta) qy(alpha) (extrinsic 'yzx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*gamma
    _5 = math.sin(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*beta
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_4)
    _12 = math.cos(_6)
    _13 = math.cos(_8)
    _14 = _13*_7
    _15 = _12*_9
    return (s*(_10*_5 + _11*_12*_13), s*(-_10*_11 + _12*_13*_5), s*(_11*_14 - _15*_5), s*(_11*_15 + _14*_5)),



@jit
def quat_to_euler_yzx(q, angles):
    """(alpha, beta, gamma) of extrinsic 'yzx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_yzx_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            a_b[j] = a
            b = qx + qy
            b_b[j] = b
            c = qw + qz
            c_b[j] = c
            d = qx - qy
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_yzx_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'yzx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx + qy
    c = qw + qz
    d = qx - qy
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, gw),



@jit
def euler_to_matrix_yzy(angles, R):
    """R = Ry(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yzy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.sin(alpha)
            _1_b[j] = _1
            _2 = math.sin(gamma)
            _2_b[j] = _2
            _4 = math.cos(alpha)
            _4_b[j] = _4
            _5 = math.cos(beta)
            _5_b[j] = _5
            _6 = math.cos(gamma)
            _6_b[j] = _6
            _7 = math.sin(beta)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _6 = _6_b[j]
            _7 = _7_b[j]
            _3 = _1*_2
            _8 = _2*_4
            _9 = _1*_6
            R_b[0, j] = -_3 + _4*_5*_6
            R_b[1, j] = -_6*_7
            R_b[2, j] = _5*_9 + _8
            R_b[3, j] = _4*_7
            R_b[4, j] = _5
            R_b[5, j] = _1*_7
            R_b[6, j] = -_5*_8 - _9
            R_b[7, j] = _2*_7
            R_b[8, j] = -_3*_5 + _4*_6
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_yzy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.sin(alpha)
    _2 = math.sin(gamma)
    _3 = _1*_2
    _4 = math.cos(alpha)
    _5 = math.cos(beta)
    _6 = math.cos(gamma)
    _7 = math.sin(beta)
    _8 = _2*_4
    _9 = _1*_6
    return (-_3 + _4*_5*_6, -_6*_7, _5*_9 + _8, _4*_7, _5, _1*_7, -_5*_8 - _9, _2*_7, -_3*_5 + _4*_6),



@jit
def matrix_to_euler_yzy(R, angles):
    """(alpha, beta, gamma) of extrinsic 'yzy', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yzy_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r01/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r11)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_yzy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'yzy', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = -r01/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r20 - r00*s_g, c_g*r22 + r02*s_g), math.atan2(h, r11), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_yzy(angles, q):
    """q = qy(gamma) qz(beta) qy(alpha) (extrinsic 'yzy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_yzy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*gamma
            _4_b[j] = _4
            _6 = (1/2)*beta
            _6_b[j] = _6
            _8 = (1/2)*alpha
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.cos(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_8)
            _11_b[j] = _11
            _12 = math.cos(_4)
            _12_b[j] = _12
            _13 = math.sin(_6)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _13*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_7)
            q_b[1, j] = s*(_11*_13*_5 - _12*_14)
            q_b[2, j] = s*(_10*_12 + _11*_5*_7)
            q_b[3, j] = s*(_11*_12*_13 + _14*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_yzy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qz(beta) qy(alpha) (extrinsic 'yzy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*gamma
    _5 = math.sin(_4)
    _6 = (1/2)*beta
    _7 = math.cos(_6)
    _8 = (1/2)*alpha
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_8)
    _12 = math.cos(_4)
    _13 = math.sin(_6)
    _14 = _13*_9
    return (s*(-_10*_5 + _11*_12*_7), s*(_11*_13*_5 - _12*_14), s*(_10*_12 + _11*_5*_7), s*(_11*_12*_13 + _14*_5)),



@jit
def quat_to_euler_yzy(q, angles):
    """(alpha, beta, gamma) of extrinsic 'yzy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_yzy_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qy
            b_b[j] = b
            c = qz
            c_b[j] = c
            d = qx
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_yzy_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'yzy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qz
    d = qx
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),



@jit
def euler_to_matrix_zxy(angles, R):
    """R = Ry(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zxy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(gamma)
            _2_b[j] = _2
            _4 = math.sin(beta)
            _4_b[j] = _4
            _5 = math.sin(alpha)
            _5_b[j] = _5
            _6 = math.sin(gamma)
            _6_b[j] = _6
            _9 = math.cos(beta)
            _9_b[j] = _9
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _6 = _6_b[j]
            _9 = _9_b[j]
            _3 = _1*_2
            _7 = _5*_6
            _8 = _2*_5
            R_b[0, j] = _3 + _4*_7
            R_b[1, j] = _1*_4*_6 - _8
            R_b[2, j] = _6*_9
            R_b[3, j] = _5*_9
            R_b[4, j] = _1*_9
            R_b[5, j] = -_4
            R_b[6, j] = -_1*_6 + _4*_8
            R_b[7, j] = _3*_4 + _7
            R_b[8, j] = _2*_9
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_zxy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(gamma)
    _3 = _1*_2
    _4 = math.sin(beta)
    _5 = math.sin(alpha)
    _6 = math.sin(gamma)
    _7 = _5*_6
    _8 = _2*_5
    _9 = math.cos(beta)
    return (_3 + _4*_7, _1*_4*_6 - _8, _6*_9, _5*_9, _1*_9, -_4, -_1*_6 + _4*_8, _3*_4 + _7, _2*_9),



@jit
def matrix_to_euler_zxy(R, angles):
    """(alpha, beta, gamma) of extrinsic 'zxy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zxy_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r02 = R_b[2, j]
            r22 = R_b[8, j]
            h = math.sqrt(r02*r02 + r22*r22)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(-r12, h)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_zxy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'zxy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r01 + r21*s_g, c_g*r00 - r20*s_g), math.atan2(-r12, h), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_zxy(angles, q):
    """q = qy(gamma) qx(beta) qz(alpha) (extrinsic 'zxy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_zxy_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*beta
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_4)
            _11_b[j] = _11
            _12 = math.cos(_6)
            _12_b[j] = _12
            _13 = math.cos(_8)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, _f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _12*_13
            _15 = _13*_7
            q_b[0, j] = s*(_10*_5 + _11*_14)
            q_b[1, j] = s*(_10*_11 + _14*_5)
            q_b[2, j] = s*(_11*_12*_9 - _15*_5)
            q_b[3, j] = s*(_11*_15 - _12*_5*_9)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_zxy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qx(beta) qz(alpha) (extrinsic 'zxy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*beta
    _5 = math.sin(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_4)
    _12 = math.cos(_6)
    _13 = math.cos(_8)
    _14 = _12*_13
    _15 = _13*_7
    return (s*(_10*_5 + _11*_14), s*(_10*_11 + _14*_5), s*(_11*_12*_9 - _15*_5), s*(_11*_15 - _12*_5*_9)),



@jit
def quat_to_euler_zxy(q, angles):
    """(alpha, beta, gamma) of extrinsic 'zxy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_zxy_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            a_b[j] = a
            b = qy + qz
            b_b[j] = b
            c = qw + qx
            c_b[j] = c
            d = qy - qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_zxy_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'zxy' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy + qz
    c = qw + qx
    d = qy - qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, gw),



@jit
def euler_to_matrix_zxz(angles, R):
    """R = Rz(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zxz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(gamma)
            _2_b[j] = _2
            _3 = math.cos(beta)
            _3_b[j] = _3
            _4 = math.sin(alpha)
            _4_b[j] = _4
            _5 = math.sin(gamma)
            _5_b[j] = _5
            _9 = math.sin(beta)
            _9_b[j] = _9
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _9 = _9_b[j]
            _6 = _4*_5
            _7 = _2*_4
            _8 = _1*_5
            R_b[0, j] = _1*_2 - _3*_6
            R_b[1, j] = -_3*_8 - _7
            R_b[2, j] = _5*_9
            R_b[3, j] = _3*_7 + _8
            R_b[4, j] = _1*_2*_3 - _6
            R_b[5, j] = -_2*_9
            R_b[6, j] = _4*_9
            R_b[7, j] = _1*_9
            R_b[8, j] = _3
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_zxz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(gamma)
    _3 = math.cos(beta)
    _4 = math.sin(alpha)
    _5 = math.sin(gamma)
    _6 = _4*_5
    _7 = _2*_4
    _8 = _1*_5
    _9 = math.sin(beta)
    return (_1*_2 - _3*_6, -_3*_8 - _7, _5*_9, _3*_7 + _8, _1*_2*_3 - _6, -_2*_9, _4*_9, _1*_9, _3),



@jit
def matrix_to_euler_zxz(R, angles):
    """(alpha, beta, gamma) of extrinsic 'zxz', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zxz_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r12/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r22)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_zxz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'zxz', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = -r12/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r01 - r11*s_g, c_g*r00 + r10*s_g), math.atan2(h, r22), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_zxz(angles, q):
    """q = qz(gamma) qx(beta) qz(alpha) (extrinsic 'zxz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_zxz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*beta
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.cos(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_6)
            _11_b[j] = _11
            _12 = math.cos(_8)
            _12_b[j] = _12
            _13 = math.sin(_4)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _12*_7
            q_b[0, j] = s*(-_10*_5 + _11*_12*_5)
            q_b[1, j] = s*(_10*_13 + _11*_12*_13)
            q_b[2, j] = s*(_11*_13*_9 - _13*_14)
            q_b[3, j] = s*(_11*_5*_9 + _14*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_zxz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qx(beta) qz(alpha) (extrinsic 'zxz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*beta
    _5 = math.cos(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_6)
    _12 = math.cos(_8)
    _13 = math.sin(_4)
    _14 = _12*_7
    return (s*(-_10*_5 + _11*_12*_5), s*(_10*_13 + _11*_12*_13), s*(_11*_13*_9 - _13*_14), s*(_11*_5*_9 + _14*_5)),



@jit
def quat_to_euler_zxz(q, angles):
    """(alpha, beta, gamma) of extrinsic 'zxz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_zxz_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qz
            b_b[j] = b
            c = qx
            c_b[j] = c
            d = qy
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_zxz_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'zxz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qx
    d = qy
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),



@jit
def euler_to_matrix_zyx(angles, R):
    """R = Rx(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zyx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.cos(alpha)
            _1_b[j] = _1
            _2 = math.cos(beta)
            _2_b[j] = _2
            _3 = math.sin(alpha)
            _3_b[j] = _3
            _4 = math.sin(beta)
            _4_b[j] = _4
            _5 = math.cos(gamma)
            _5_b[j] = _5
            _7 = math.sin(gamma)
            _7_b[j] = _7
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _6 = _3*_5
            _8 = _1*_7
            _9 = _3*_7
            R_b[0, j] = _1*_2
            R_b[1, j] = -_2*_3
            R_b[2, j] = _4
            R_b[3, j] = _4*_8 + _6
            R_b[4, j] = _1*_5 - _4*_9
            R_b[5, j] = -_2*_7
            R_b[6, j] = -_1*_4*_5 + _9
            R_b[7, j] = _4*_6 + _8
            R_b[8, j] = _2*_5
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_zyx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(alpha)
    _2 = math.cos(beta)
    _3 = math.sin(alpha)
    _4 = math.sin(beta)
    _5 = math.cos(gamma)
    _6 = _3*_5
    _7 = math.sin(gamma)
    _8 = _1*_7
    _9 = _3*_7
    return (_1*_2, -_2*_3, _4, _4*_8 + _6, _1*_5 - _4*_9, -_2*_7, -_1*_4*_5 + _9, _4*_6 + _8, _2*_5),



@jit
def matrix_to_euler_zyx(R, angles):
    """(alpha, beta, gamma) of extrinsic 'zyx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zyx_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r12 = R_b[5, j]
            r22 = R_b[8, j]
            h = math.sqrt(r12*r12 + r22*r22)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = -r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(r02, h)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_zyx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'zyx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r12*r12 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = -r12/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r10 + r20*s_g, c_g*r11 + r21*s_g), math.atan2(r02, h), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_zyx(angles, q):
    """q = qx(gamma) qy(beta) qz(alpha) (extrinsic 'zyx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_zyx_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _f6_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*beta
            _2_b[j] = _2
            _3 = (1/2)*gamma
            _3_b[j] = _3
            _4 = (1/2)*gamma
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*beta
            _8_b[j] = _8
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _3 = _3_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _f1 = math.sin(_1)
            _f1_b[j] = _f1
            _f2 = math.sin(_2)
            _f2_b[j] = _f2
            _f3 = math.sin(_3)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _f6 = math.cos(_3)
            _f6_b[j] = _f6
            _5 = math.sin(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_6)
            _11_b[j] = _11
            _12 = math.cos(_8)
            _12_b[j] = _12
            _13 = math.cos(_4)
            _13_b[j] = _13
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _f6 = _f6_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_f1 * _f2 * _f3 + _f4 * _f5 * _f6)
            _10 = _7*_9
            _14 = _12*_7
            q_b[0, j] = s*(-_10*_5 + _11*_12*_13)
            q_b[1, j] = s*(_10*_13 + _11*_12*_5)
            q_b[2, j] = s*(_11*_13*_9 - _14*_5)
            q_b[3, j] = s*(_11*_5*_9 + _13*_14)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_zyx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qy(beta) qz(alpha) (extrinsic 'zyx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*beta
    _3 = (1/2)*gamma
    s = math.copysign(1.0, -math.sin(_1)*math.sin(_2)*math.sin(_3) + math.cos(_1)*math.cos(_2)*math.cos(_3))
    _4 = (1/2)*gamma
    _5 = math.sin(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*beta
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_6)
    _12 = math.cos(_8)
    _13 = math.cos(_4)
    _14 = _12*_7
    return (s*(-_10*_5 + _11*_12*_13), s*(_10*_13 + _11*_12*_5), s*(_11*_13*_9 - _14*_5), s*(_11*_5*_9 + _13*_14)),



@jit
def quat_to_euler_zyx(q, angles):
    """(alpha, beta, gamma) of extrinsic 'zyx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_zyx_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            a_b[j] = a
            b = -qx + qz
            b_b[j] = b
            c = qw + qy
            c_b[j] = c
            d = -qx - qz
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3 - 1 / 2 * math.pi
            angles_b[2, j] = -gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_zyx_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'zyx' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = -qx + qz
    c = qw + qy
    d = -qx - qz
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab) - 1/2*math.pi, -gw),



@jit
def euler_to_matrix_zyz(angles, R):
    """R = Rz(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zyz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    R_b = np.empty((9, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = math.sin(alpha)
            _1_b[j] = _1
            _2 = math.sin(gamma)
            _2_b[j] = _2
            _4 = math.cos(alpha)
            _4_b[j] = _4
            _5 = math.cos(beta)
            _5_b[j] = _5
            _6 = math.cos(gamma)
            _6_b[j] = _6
            _9 = math.sin(beta)
            _9_b[j] = _9
        for j in range(block):
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _5 = _5_b[j]
            _6 = _6_b[j]
            _9 = _9_b[j]
            _3 = _1*_2
            _7 = _2*_4
            _8 = _1*_6
            R_b[0, j] = -_3 + _4*_5*_6
            R_b[1, j] = -_5*_8 - _7
            R_b[2, j] = _6*_9
            R_b[3, j] = _5*_7 + _8
            R_b[4, j] = -_3*_5 + _4*_6
            R_b[5, j] = _2*_9
            R_b[6, j] = -_4*_9
            R_b[7, j] = _1*_9
            R_b[8, j] = _5
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]


def euler_to_matrix_zyz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.sin(alpha)
    _2 = math.sin(gamma)
    _3 = _1*_2
    _4 = math.cos(alpha)
    _5 = math.cos(beta)
    _6 = math.cos(gamma)
    _7 = _2*_4
    _8 = _1*_6
    _9 = math.sin(beta)
    return (-_3 + _4*_5*_6, -_5*_8 - _7, _6*_9, _5*_7 + _8, -_3*_5 + _4*_6, _2*_9, -_4*_9, _1*_9, _5),



@jit
def matrix_to_euler_zyz(R, angles):
    """(alpha, beta, gamma) of extrinsic 'zyz', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zyz_kernel``.
    """
    rows = R.shape[0]
    R_b = np.empty((9, BLOCK))
    angles_b = np.empty((3, BLOCK))
    h_b = np.empty(BLOCK)
    c_g_b = np.empty(BLOCK)
    s_g_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            h_b[j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r02/h_t
            s_g_then = r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            c_g_b[j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            s_g_b[j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = h_b[j]
            c_g = c_g_b[j]
            s_g = s_g_b[j]
            _f1 = math.atan2(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g)
            _f1_b[j] = _f1
            _f2 = math.atan2(h, r22)
            _f2_b[j] = _f2
            _f3 = math.atan2(s_g, c_g)
            _f3_b[j] = _f3
        for j in range(block):
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def matrix_to_euler_zyz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) of extrinsic 'zyz', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = r02/h
        s_g = r12/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(c_g*r10 - r00*s_g, c_g*r11 - r01*s_g), math.atan2(h, r22), math.atan2(s_g, c_g)),



@jit
def euler_to_quat_zyz(angles, q):
    """q = qz(gamma) qy(beta) qz(alpha) (extrinsic 'zyz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.euler_seq.to_quat_zyz_kernel``.
    """
    rows = angles.shape[0]
    angles_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    _1_b = np.empty(BLOCK)
    _2_b = np.empty(BLOCK)
    _3_b = np.empty(BLOCK)
    _f2_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    _f4_b = np.empty(BLOCK)
    _f5_b = np.empty(BLOCK)
    _4_b = np.empty(BLOCK)
    _5_b = np.empty(BLOCK)
    _6_b = np.empty(BLOCK)
    _7_b = np.empty(BLOCK)
    _8_b = np.empty(BLOCK)
    _9_b = np.empty(BLOCK)
    _11_b = np.empty(BLOCK)
    _12_b = np.empty(BLOCK)
    _13_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles_b[col, j] = angles[i, col]
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1 = (1/2)*alpha
            _1_b[j] = _1
            _2 = (1/2)*gamma
            _2_b[j] = _2
            _4 = (1/2)*beta
            _4_b[j] = _4
            _6 = (1/2)*alpha
            _6_b[j] = _6
            _8 = (1/2)*gamma
            _8_b[j] = _8
        for j in range(block):
            beta = angles_b[1, j]
            _1 = _1_b[j]
            _2 = _2_b[j]
            _4 = _4_b[j]
            _6 = _6_b[j]
            _8 = _8_b[j]
            _3 = math.cos(1 / 2 * beta)
            _3_b[j] = _3
            _f2 = math.sin(_1)
            _f2_b[j] = _f2
            _f3 = math.sin(_2)
            _f3_b[j] = _f3
            _f4 = math.cos(_1)
            _f4_b[j] = _f4
            _f5 = math.cos(_2)
            _f5_b[j] = _f5
            _5 = math.cos(_4)
            _5_b[j] = _5
            _7 = math.sin(_6)
            _7_b[j] = _7
            _9 = math.sin(_8)
            _9_b[j] = _9
            _11 = math.cos(_6)
            _11_b[j] = _11
            _12 = math.cos(_8)
            _12_b[j] = _12
            _13 = math.sin(_4)
            _13_b[j] = _13
        for j in range(block):
            _3 = _3_b[j]
            _f2 = _f2_b[j]
            _f3 = _f3_b[j]
            _f4 = _f4_b[j]
            _f5 = _f5_b[j]
            _5 = _5_b[j]
            _7 = _7_b[j]
            _9 = _9_b[j]
            _11 = _11_b[j]
            _12 = _12_b[j]
            _13 = _13_b[j]
            s = math.copysign(1.0, -_3 * _f2 * _f3 + _3 * _f4 * _f5)
            _10 = _7*_9
            _14 = _12*_7
            _15 = _11*_9
            q_b[0, j] = s*(-_10*_5 + _11*_12*_5)
            q_b[1, j] = s*(_13*_14 - _13*_15)
            q_b[2, j] = s*(_10*_13 + _11*_12*_13)
            q_b[3, j] = s*(_14*_5 + _15*_5)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def euler_to_quat_zyz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qy(beta) qz(alpha) (extrinsic 'zyz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _1 = (1/2)*alpha
    _2 = (1/2)*gamma
    _3 = math.cos((1/2)*beta)
    s = math.copysign(1.0, -_3*math.sin(_1)*math.sin(_2) + _3*math.cos(_1)*math.cos(_2))
    _4 = (1/2)*beta
    _5 = math.cos(_4)
    _6 = (1/2)*alpha
    _7 = math.sin(_6)
    _8 = (1/2)*gamma
    _9 = math.sin(_8)
    _10 = _7*_9
    _11 = math.cos(_6)
    _12 = math.cos(_8)
    _13 = math.sin(_4)
    _14 = _12*_7
    _15 = _11*_9
    return (s*(-_10*_5 + _11*_12*_5), s*(_13*_14 - _13*_15), s*(_10*_13 + _11*_12*_13), s*(_14*_5 + _15*_5)),



@jit
def quat_to_euler_zyz(q, angles):
    """(alpha, beta, gamma) of extrinsic 'zyz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler_seq.from_quat_zyz_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    angles_b = np.empty((3, BLOCK))
    a_b = np.empty(BLOCK)
    b_b = np.empty(BLOCK)
    c_b = np.empty(BLOCK)
    d_b = np.empty(BLOCK)
    n_ab_b = np.empty(BLOCK)
    n_cd_b = np.empty(BLOCK)
    t_p_b = np.empty(BLOCK)
    t_m_b = np.empty(BLOCK)
    _f3_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            a_b[j] = a
            b = qz
            b_b[j] = b
            c = qy
            c_b[j] = c
            d = -qx
            d_b[j] = d
            n_ab = math.sqrt(a*a + b*b)
            n_ab_b[j] = n_ab
            n_cd = math.sqrt(c*c + d*d)
            n_cd_b[j] = n_cd
        for j in range(block):
            a = a_b[j]
            b = b_b[j]
            c = c_b[j]
            d = d_b[j]
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = math.atan2(b, a)
            t_p_b[j] = t_p
            t_m = math.atan2(-d, c)
            t_m_b[j] = t_m
            _f3 = math.atan2(n_cd, n_ab)
            _f3_b[j] = _f3
        for j in range(block):
            n_ab = n_ab_b[j]
            n_cd = n_cd_b[j]
            t_p = t_p_b[j]
            t_m = t_m_b[j]
            _f3 = _f3_b[j]
            _c1 = (n_cd > 0)
            al_then = t_m + t_p
            ga_then = -t_m + t_p
            al_else = 2*t_p
            ga_else = 0
            al = al_then if _c1 else al_else
            ga = ga_then if _c1 else ga_else
            _c2 = (n_ab > 0)
            al2_then = al
            ga2_then = ga
            al2_else = 2*t_m
            ga2_else = 0
            al2 = al2_then if _c2 else al2_else
            ga2 = ga2_then if _c2 else ga2_else
            _c3 = (al2 > math.pi)
            aw_w_then = al2 - 2*math.pi
            aw_w_else = al2
            aw_w = aw_w_then if _c3 else aw_w_else
            _c4 = (aw_w < -math.pi)
            aw_then = aw_w + 2*math.pi
            aw_else = aw_w
            aw = aw_then if _c4 else aw_else
            _c5 = (ga2 > math.pi)
            gw_w_then = ga2 - 2*math.pi
            gw_w_else = ga2
            gw_w = gw_w_then if _c5 else gw_w_else
            _c6 = (gw_w < -math.pi)
            gw_then = gw_w + 2*math.pi
            gw_else = gw_w
            gw = gw_then if _c6 else gw_else
            angles_b[0, j] = aw
            angles_b[1, j] = 2 * _f3
            angles_b[2, j] = gw
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]


def quat_to_euler_zyz_scalar(qw, qx, qy, qz):
    """(alpha, beta, gamma) of extrinsic 'zyz' straight from q (Bernardes & Viollet 2022), gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qy
    d = -qx
    n_ab = math.sqrt(a*a + b*b)
    n_cd = math.sqrt(c*c + d*d)
    t_p = math.atan2(b, a)
    t_m = math.atan2(-d, c)
    if (n_cd > 0):
        al = t_m + t_p
        ga = -t_m + t_p
    else:
        al = 2*t_p
        ga = 0
    if (n_ab > 0):
        al2 = al
        ga2 = ga
    else:
        al2 = 2*t_m
        ga2 = 0
    if (al2 > math.pi):
        aw_w = al2 - 2*math.pi
    else:
        aw_w = al2
    if (aw_w < -math.pi):
        aw = aw_w + 2*math.pi
    else:
        aw = aw_w
    if (ga2 > math.pi):
        gw_w = ga2 - 2*math.pi
    else:
        gw_w = ga2
    if (gw_w < -math.pi):
        gw = gw_w + 2*math.pi
    else:
        gw = gw_w
    return (aw, 2*math.atan2(n_cd, n_ab), gw),


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'euler_to_matrix_xyx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_xyx': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_xyx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_xyx': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_xyz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_xyz': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_xzx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_xzx': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_xzx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_xzx': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_xzy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_xzy': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_xzy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_xzy': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_yxy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_yxy': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_yxy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_yxy': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_yxz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_yxz': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_yxz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_yxz': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_yzx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_yzx': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_yzx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_yzx': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_yzy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_yzy': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_yzy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_yzy': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_zxy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_zxy': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_zxy': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_zxy': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_zxz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_zxz': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_zxz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_zxz': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_zyx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_zyx': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_zyx': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_zyx': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'euler_to_matrix_zyz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler_zyz': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'euler_to_quat_zyz': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_euler_zyz': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
}
