# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/euler_seq.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): b9cf6a6dd4314a994f816afa7e63b751c4c024df01e315a0816552ce68826189
# sha256 of this file without this line: 966ee8814cd4788e34c4344d5ac771f9002f723c0b49334b81af6efba66da6d0
"""Generated kernels: euler_to_matrix_xyx, matrix_to_euler_xyx, euler_to_quat_xyx, quat_to_euler_xyx, euler_to_quat_xyz, quat_to_euler_xyz, euler_to_matrix_xzx, matrix_to_euler_xzx, euler_to_quat_xzx, quat_to_euler_xzx, euler_to_matrix_xzy, matrix_to_euler_xzy, euler_to_quat_xzy, quat_to_euler_xzy, euler_to_matrix_yxy, matrix_to_euler_yxy, euler_to_quat_yxy, quat_to_euler_yxy, euler_to_matrix_yxz, matrix_to_euler_yxz, euler_to_quat_yxz, quat_to_euler_yxz, euler_to_matrix_yzx, matrix_to_euler_yzx, euler_to_quat_yzx, quat_to_euler_yzx, euler_to_matrix_yzy, matrix_to_euler_yzy, euler_to_quat_yzy, quat_to_euler_yzy, euler_to_matrix_zxy, matrix_to_euler_zxy, euler_to_quat_zxy, quat_to_euler_zxy, euler_to_matrix_zxz, matrix_to_euler_zxz, euler_to_quat_zxz, quat_to_euler_zxz, euler_to_matrix_zyx, matrix_to_euler_zyx, euler_to_quat_zyx, quat_to_euler_zyx, euler_to_matrix_zyz, matrix_to_euler_zyz, euler_to_quat_zyz, quat_to_euler_zyz, matrix_to_euler_XYX, quat_to_euler_XYX, matrix_to_euler_ZYX, quat_to_euler_ZYX, matrix_to_euler_XZX, quat_to_euler_XZX, matrix_to_euler_YZX, quat_to_euler_YZX, matrix_to_euler_YXY, quat_to_euler_YXY, matrix_to_euler_ZXY, quat_to_euler_ZXY, matrix_to_euler_XZY, quat_to_euler_XZY, matrix_to_euler_YZY, quat_to_euler_YZY, matrix_to_euler_YXZ, quat_to_euler_YXZ, matrix_to_euler_ZXZ, quat_to_euler_ZXZ, matrix_to_euler_XYZ, quat_to_euler_XYZ, matrix_to_euler_ZYZ, quat_to_euler_ZYZ."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, NonZero, Rescaled, Signature, screen_one
from .so3 import rotation_residual_scalar_jit

BLOCK = 512


@jit
def euler_to_matrix_xyx(angles, R, atol=ATOL):
    """R = Rx(gamma) Ry(beta) Rx(alpha) (extrinsic 'xyx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xyx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _3, _1 = _trig.sincos_reduced(beta)
            cross_b[0, j] = _1
            _2, _4 = _trig.sincos_reduced(alpha)
            cross_b[1, j] = _2
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            _5, _6 = _trig.sincos_reduced(gamma)
            cross_b[4, j] = _5
            cross_b[5, j] = _6
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(beta) <= _trig.LIMIT) & (abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(beta)
                cross_b[0, j] = math.cos(beta)
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(alpha)
                cross_b[3, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[5, j] = math.cos(gamma)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _6 = cross_b[5, j]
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
    return bad


def euler_to_matrix_xyx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Ry(beta) Rx(alpha) (extrinsic 'xyx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(beta)
    _2 = _trig.sin(alpha)
    _3 = _trig.sin(beta)
    _4 = _trig.cos(alpha)
    _5 = _trig.sin(gamma)
    _6 = _trig.cos(gamma)
    _7 = _2*_5
    _8 = _2*_6
    _9 = _4*_5
    return (_1, _2*_3, _3*_4, _3*_5, -_1*_7 + _4*_6, -_1*_9 - _8, -_3*_6, _1*_8 + _9, _1*_4*_6 - _7),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_xyx_scalar_jit = jit(euler_to_matrix_xyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_xyx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_xyx_single(angles, atol, R):
    """R = Rx(gamma) Ry(beta) Rx(alpha) (extrinsic 'xyx').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_xyx_plan[0], atol)):
        return False
    res = euler_to_matrix_xyx_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_xyx(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'xyx', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xyx_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r20/h_t
            s_g_then = r10/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r00)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g) & _trig.atan2_in_range(h, r00) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g)
            if not _trig.atan2_in_range(h, r00):
                cross_b[4, j] = math.atan2(h, r00)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_xyx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'xyx', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = -r20/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r12 - r22*s_g, c_g*r11 + r21*s_g), _trig.atan2(h, r00), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_xyx_scalar_jit = jit(matrix_to_euler_xyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_xyx_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_xyx_single(R, atol, angles):
    """Euler angles of extrinsic 'xyx', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_xyx_plan[0], atol)):
        return False
    res = matrix_to_euler_xyx_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_xyx(angles, q, atol=ATOL):
    """q = qx(gamma) qy(beta) qx(alpha) (extrinsic 'xyx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_xyx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            t10_p = c_a*p_c_bs_g_p
            t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_c_bs_g_e + t10_e
            t11_p = p_c_bc_g_p*s_a
            t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
            t11_tail = p_c_bc_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t20_p = c_a*p_s_bc_g_p
            t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bc_g_e + t20_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t21_p = p_s_bs_g_p*s_a
            t21_e = _trig.fma(p_s_bs_g_p, s_a, -t21_p)
            t21_tail = p_s_bs_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bs_g_p
            t30_e = _trig.fma(p_s_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bs_g_e + t30_e
            t31_p = p_s_bc_g_p*s_a
            t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
            t31_tail = p_s_bc_g_e*s_a + t31_e
            q3_in1 = -t31_p
            q3s0_s = q3_in1 + t30_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = q3_in1 - q3s0_bb
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail - t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_xyx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qy(beta) qx(alpha) (extrinsic 'xyx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    t10_p = c_a*p_c_bs_g_p
    t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_c_bs_g_e + t10_e
    t11_p = p_c_bc_g_p*s_a
    t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
    t11_tail = p_c_bc_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t20_p = c_a*p_s_bc_g_p
    t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bc_g_e + t20_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t21_p = p_s_bs_g_p*s_a
    t21_e = _trig.fma(p_s_bs_g_p, s_a, -t21_p)
    t21_tail = p_s_bs_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bs_g_p
    t30_e = _trig.fma(p_s_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bs_g_e + t30_e
    t31_p = p_s_bc_g_p*s_a
    t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
    t31_tail = p_s_bc_g_e*s_a + t31_e
    q3_in1 = -t31_p
    q3s0_s = q3_in1 + t30_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = q3_in1 - q3s0_bb
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail - t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_xyx_scalar_jit = jit(euler_to_quat_xyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_xyx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_xyx_single(angles, atol, q):
    """q = qx(gamma) qy(beta) qx(alpha) (extrinsic 'xyx'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_xyx_plan[0], atol)):
        return False
    res = euler_to_quat_xyx_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_xyx(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'xyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_xyx_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qx
            c = qy
            d = qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_xyx_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'xyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qy
    d = qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_xyx_scalar_jit = jit(quat_to_euler_xyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_xyx_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_xyx_single(q, atol, angles):
    """Euler angles of extrinsic 'xyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_xyx_plan[0], atol)):
        return False
    res = quat_to_euler_xyx_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_xyz(angles, q, atol=ATOL):
    """q = qz(gamma) qy(beta) qx(alpha) (extrinsic 'xyz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_xyz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0s0_s = t00_p + t01_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = -q0s0_bb + t01_p
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail + t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            t10_p = p_c_bc_g_p*s_a
            t10_e = _trig.fma(p_c_bc_g_p, s_a, -t10_p)
            t10_tail = p_c_bc_g_e*s_a + t10_e
            t11_p = c_a*p_s_bs_g_p
            t11_e = _trig.fma(p_s_bs_g_p, c_a, -t11_p)
            t11_tail = c_a*p_s_bs_g_e + t11_e
            q1_in1 = -t11_p
            q1s0_s = q1_in1 + t10_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = q1_in1 - q1s0_bb
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail - t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t20_p = c_a*p_s_bc_g_p
            t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bc_g_e + t20_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t21_p = p_c_bs_g_p*s_a
            t21_e = _trig.fma(p_c_bs_g_p, s_a, -t21_p)
            t21_tail = p_c_bs_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_c_bs_g_p
            t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_c_bs_g_e + t30_e
            t31_p = p_s_bc_g_p*s_a
            t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
            t31_tail = p_s_bc_g_e*s_a + t31_e
            q3_in1 = -t31_p
            q3s0_s = q3_in1 + t30_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = q3_in1 - q3s0_bb
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail - t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_xyz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qy(beta) qx(alpha) (extrinsic 'xyz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0s0_s = t00_p + t01_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = -q0s0_bb + t01_p
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail + t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    t10_p = p_c_bc_g_p*s_a
    t10_e = _trig.fma(p_c_bc_g_p, s_a, -t10_p)
    t10_tail = p_c_bc_g_e*s_a + t10_e
    t11_p = c_a*p_s_bs_g_p
    t11_e = _trig.fma(p_s_bs_g_p, c_a, -t11_p)
    t11_tail = c_a*p_s_bs_g_e + t11_e
    q1_in1 = -t11_p
    q1s0_s = q1_in1 + t10_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = q1_in1 - q1s0_bb
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail - t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t20_p = c_a*p_s_bc_g_p
    t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bc_g_e + t20_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t21_p = p_c_bs_g_p*s_a
    t21_e = _trig.fma(p_c_bs_g_p, s_a, -t21_p)
    t21_tail = p_c_bs_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_c_bs_g_p
    t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_c_bs_g_e + t30_e
    t31_p = p_s_bc_g_p*s_a
    t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
    t31_tail = p_s_bc_g_e*s_a + t31_e
    q3_in1 = -t31_p
    q3s0_s = q3_in1 + t30_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = q3_in1 - q3s0_bb
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail - t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_xyz_scalar_jit = jit(euler_to_quat_xyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_xyz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_xyz_single(angles, atol, q):
    """q = qz(gamma) qy(beta) qx(alpha) (extrinsic 'xyz'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_xyz_plan[0], atol)):
        return False
    res = euler_to_quat_xyz_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_xyz(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'xyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_xyz_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            b = qx + qz
            c = qw + qy
            d = -qx + qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_xyz_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'xyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = qx + qz
    c = qw + qy
    d = -qx + qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_xyz_scalar_jit = jit(quat_to_euler_xyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_xyz_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_xyz_single(q, atol, angles):
    """Euler angles of extrinsic 'xyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_xyz_plan[0], atol)):
        return False
    res = quat_to_euler_xyz_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_xzx(angles, R, atol=ATOL):
    """R = Rx(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xzx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _2, _1 = _trig.sincos_reduced(beta)
            cross_b[0, j] = _1
            cross_b[1, j] = _2
            _4, _3 = _trig.sincos_reduced(alpha)
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            _6, _5 = _trig.sincos_reduced(gamma)
            cross_b[4, j] = _5
            cross_b[5, j] = _6
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(beta) <= _trig.LIMIT) & (abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(beta)
                cross_b[0, j] = math.cos(beta)
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[2, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(gamma)
                cross_b[4, j] = math.cos(gamma)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _6 = cross_b[5, j]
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
    return bad


def euler_to_matrix_xzx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(beta)
    _2 = _trig.sin(beta)
    _3 = _trig.cos(alpha)
    _4 = _trig.sin(alpha)
    _5 = _trig.cos(gamma)
    _6 = _trig.sin(gamma)
    _7 = _4*_6
    _8 = _3*_6
    _9 = _4*_5
    return (_1, -_2*_3, _2*_4, _2*_5, _1*_3*_5 - _7, -_1*_9 - _8, _2*_6, _1*_8 + _9, -_1*_7 + _3*_5),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_xzx_scalar_jit = jit(euler_to_matrix_xzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_xzx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_xzx_single(angles, atol, R):
    """R = Rx(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzx').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_xzx_plan[0], atol)):
        return False
    res = euler_to_matrix_xzx_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_xzx(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'xzx', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xzx_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r10/h_t
            s_g_then = r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r00)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g) & _trig.atan2_in_range(h, r00) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g):
                cross_b[3, j] = math.atan2(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g)
            if not _trig.atan2_in_range(h, r00):
                cross_b[4, j] = math.atan2(h, r00)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_xzx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'xzx', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = r10/h
        s_g = r20/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r21 - r11*s_g, c_g*r22 - r12*s_g), _trig.atan2(h, r00), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_xzx_scalar_jit = jit(matrix_to_euler_xzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_xzx_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_xzx_single(R, atol, angles):
    """Euler angles of extrinsic 'xzx', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_xzx_plan[0], atol)):
        return False
    res = matrix_to_euler_xzx_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_xzx(angles, q, atol=ATOL):
    """q = qx(gamma) qz(beta) qx(alpha) (extrinsic 'xzx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_xzx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            t10_p = c_a*p_c_bs_g_p
            t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_c_bs_g_e + t10_e
            t11_p = p_c_bc_g_p*s_a
            t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
            t11_tail = p_c_bc_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t20_p = p_s_bc_g_p*s_a
            t20_e = _trig.fma(p_s_bc_g_p, s_a, -t20_p)
            t20_tail = p_s_bc_g_e*s_a + t20_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t21_p = c_a*p_s_bs_g_p
            t21_e = _trig.fma(p_s_bs_g_p, c_a, -t21_p)
            t21_tail = c_a*p_s_bs_g_e + t21_e
            q2_in1 = -t21_p
            q2s0_s = q2_in1 + t20_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = q2_in1 - q2s0_bb
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail - t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bc_g_p
            t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bc_g_e + t30_e
            t31_p = p_s_bs_g_p*s_a
            t31_e = _trig.fma(p_s_bs_g_p, s_a, -t31_p)
            t31_tail = p_s_bs_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_xzx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qz(beta) qx(alpha) (extrinsic 'xzx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    t10_p = c_a*p_c_bs_g_p
    t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_c_bs_g_e + t10_e
    t11_p = p_c_bc_g_p*s_a
    t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
    t11_tail = p_c_bc_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t20_p = p_s_bc_g_p*s_a
    t20_e = _trig.fma(p_s_bc_g_p, s_a, -t20_p)
    t20_tail = p_s_bc_g_e*s_a + t20_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t21_p = c_a*p_s_bs_g_p
    t21_e = _trig.fma(p_s_bs_g_p, c_a, -t21_p)
    t21_tail = c_a*p_s_bs_g_e + t21_e
    q2_in1 = -t21_p
    q2s0_s = q2_in1 + t20_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = q2_in1 - q2s0_bb
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail - t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bc_g_p
    t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bc_g_e + t30_e
    t31_p = p_s_bs_g_p*s_a
    t31_e = _trig.fma(p_s_bs_g_p, s_a, -t31_p)
    t31_tail = p_s_bs_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_xzx_scalar_jit = jit(euler_to_quat_xzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_xzx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_xzx_single(angles, atol, q):
    """q = qx(gamma) qz(beta) qx(alpha) (extrinsic 'xzx'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_xzx_plan[0], atol)):
        return False
    res = euler_to_quat_xzx_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_xzx(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'xzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_xzx_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qx
            c = qz
            d = -qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_xzx_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'xzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qz
    d = -qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_xzx_scalar_jit = jit(quat_to_euler_xzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_xzx_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_xzx_single(q, atol, angles):
    """Euler angles of extrinsic 'xzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_xzx_plan[0], atol)):
        return False
    res = quat_to_euler_xzx_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_xzy(angles, R, atol=ATOL):
    """R = Ry(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_xzy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _6, _1 = _trig.sincos_reduced(beta)
            cross_b[0, j] = _1
            _4, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            _3, _7 = _trig.sincos_reduced(alpha)
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            cross_b[4, j] = _6
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(beta) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(alpha) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(beta)
                cross_b[0, j] = math.cos(beta)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(alpha)
                cross_b[5, j] = math.cos(alpha)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _6 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_xzy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(beta)
    _2 = _trig.cos(gamma)
    _3 = _trig.sin(alpha)
    _4 = _trig.sin(gamma)
    _5 = _3*_4
    _6 = _trig.sin(beta)
    _7 = _trig.cos(alpha)
    _8 = _4*_7
    _9 = _2*_3
    return (_1*_2, -_2*_6*_7 + _5, _6*_9 + _8, _6, _1*_7, -_1*_3, -_1*_4, _6*_8 + _9, _2*_7 - _5*_6),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_xzy_scalar_jit = jit(euler_to_matrix_xzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_xzy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_xzy_single(angles, atol, R):
    """R = Ry(gamma) Rz(beta) Rx(alpha) (extrinsic 'xzy').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_xzy_plan[0], atol)):
        return False
    res = euler_to_matrix_xzy_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_xzy(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'xzy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_xzy_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r20 = R_b[6, j]
            h = math.sqrt(r00*r00 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r00/h_t
            s_g_then = -r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(r10, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g) & _trig.atan2_in_range(r10, h) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g):
                cross_b[3, j] = math.atan2(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g)
            if not _trig.atan2_in_range(r10, h):
                cross_b[4, j] = math.atan2(r10, h)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_xzy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'xzy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00*r00 + r20*r20)
    if (h > 0):
        c_g = r00/h
        s_g = -r20/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r21 + r01*s_g, c_g*r22 + r02*s_g), _trig.atan2(r10, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_xzy_scalar_jit = jit(matrix_to_euler_xzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_xzy_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_xzy_single(R, atol, angles):
    """Euler angles of extrinsic 'xzy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_xzy_plan[0], atol)):
        return False
    res = matrix_to_euler_xzy_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_xzy(angles, q, atol=ATOL):
    """q = qy(gamma) qz(beta) qx(alpha) (extrinsic 'xzy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_xzy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            t10_p = c_a*p_s_bs_g_p
            t10_e = _trig.fma(p_s_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bs_g_e + t10_e
            t11_p = p_c_bc_g_p*s_a
            t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
            t11_tail = p_c_bc_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t20_p = c_a*p_c_bs_g_p
            t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_c_bs_g_e + t20_e
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t21_p = p_s_bc_g_p*s_a
            t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
            t21_tail = p_s_bc_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bc_g_p
            t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bc_g_e + t30_e
            t31_p = p_c_bs_g_p*s_a
            t31_e = _trig.fma(p_c_bs_g_p, s_a, -t31_p)
            t31_tail = p_c_bs_g_e*s_a + t31_e
            q3_in1 = -t31_p
            q3s0_s = q3_in1 + t30_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = q3_in1 - q3s0_bb
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail - t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_xzy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qz(beta) qx(alpha) (extrinsic 'xzy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    t10_p = c_a*p_s_bs_g_p
    t10_e = _trig.fma(p_s_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bs_g_e + t10_e
    t11_p = p_c_bc_g_p*s_a
    t11_e = _trig.fma(p_c_bc_g_p, s_a, -t11_p)
    t11_tail = p_c_bc_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t20_p = c_a*p_c_bs_g_p
    t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_c_bs_g_e + t20_e
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t21_p = p_s_bc_g_p*s_a
    t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
    t21_tail = p_s_bc_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bc_g_p
    t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bc_g_e + t30_e
    t31_p = p_c_bs_g_p*s_a
    t31_e = _trig.fma(p_c_bs_g_p, s_a, -t31_p)
    t31_tail = p_c_bs_g_e*s_a + t31_e
    q3_in1 = -t31_p
    q3s0_s = q3_in1 + t30_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = q3_in1 - q3s0_bb
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail - t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_xzy_scalar_jit = jit(euler_to_quat_xzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_xzy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_xzy_single(angles, atol, q):
    """q = qy(gamma) qz(beta) qx(alpha) (extrinsic 'xzy'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_xzy_plan[0], atol)):
        return False
    res = euler_to_quat_xzy_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_xzy(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'xzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_xzy_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            b = qx - qy
            c = qw + qz
            d = -qx - qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = -ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_xzy_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'xzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx - qy
    c = qw + qz
    d = -qx - qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, -ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_xzy_scalar_jit = jit(quat_to_euler_xzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_xzy_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_xzy_single(q, atol, angles):
    """Euler angles of extrinsic 'xzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_xzy_plan[0], atol)):
        return False
    res = quat_to_euler_xzy_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_yxy(angles, R, atol=ATOL):
    """R = Ry(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yxy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _4, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _5, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            _7, _3 = _trig.sincos_reduced(beta)
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            cross_b[4, j] = _5
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(beta)
                cross_b[2, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_yxy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(gamma)
    _3 = _trig.cos(beta)
    _4 = _trig.sin(alpha)
    _5 = _trig.sin(gamma)
    _6 = _4*_5
    _7 = _trig.sin(beta)
    _8 = _2*_4
    _9 = _1*_5
    return (_1*_2 - _3*_6, _5*_7, _3*_9 + _8, _4*_7, _3, -_1*_7, -_3*_8 - _9, _2*_7, _1*_2*_3 - _6),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_yxy_scalar_jit = jit(euler_to_matrix_yxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_yxy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_yxy_single(angles, atol, R):
    """R = Ry(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxy').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_yxy_plan[0], atol)):
        return False
    res = euler_to_matrix_yxy_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_yxy(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'yxy', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yxy_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r21/h_t
            s_g_then = r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r11)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g) & _trig.atan2_in_range(h, r11) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g):
                cross_b[3, j] = math.atan2(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g)
            if not _trig.atan2_in_range(h, r11):
                cross_b[4, j] = math.atan2(h, r11)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_yxy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'yxy', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = r21/h
        s_g = r01/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r02 - r22*s_g, c_g*r00 - r20*s_g), _trig.atan2(h, r11), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_yxy_scalar_jit = jit(matrix_to_euler_yxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_yxy_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_yxy_single(R, atol, angles):
    """Euler angles of extrinsic 'yxy', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_yxy_plan[0], atol)):
        return False
    res = matrix_to_euler_yxy_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_yxy(angles, q, atol=ATOL):
    """q = qy(gamma) qx(beta) qy(alpha) (extrinsic 'yxy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_yxy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t10_p = c_a*p_s_bc_g_p
            t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bc_g_e + t10_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t11_p = p_s_bs_g_p*s_a
            t11_e = _trig.fma(p_s_bs_g_p, s_a, -t11_p)
            t11_tail = p_s_bs_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_c_bs_g_p
            t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_c_bs_g_e + t20_e
            t21_p = p_c_bc_g_p*s_a
            t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
            t21_tail = p_c_bc_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = p_s_bc_g_p*s_a
            t30_e = _trig.fma(p_s_bc_g_p, s_a, -t30_p)
            t30_tail = p_s_bc_g_e*s_a + t30_e
            t31_p = c_a*p_s_bs_g_p
            t31_e = _trig.fma(p_s_bs_g_p, c_a, -t31_p)
            t31_tail = c_a*p_s_bs_g_e + t31_e
            q3_in1 = -t31_p
            q3s0_s = q3_in1 + t30_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = q3_in1 - q3s0_bb
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail - t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_yxy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qx(beta) qy(alpha) (extrinsic 'yxy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t10_p = c_a*p_s_bc_g_p
    t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bc_g_e + t10_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t11_p = p_s_bs_g_p*s_a
    t11_e = _trig.fma(p_s_bs_g_p, s_a, -t11_p)
    t11_tail = p_s_bs_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_c_bs_g_p
    t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_c_bs_g_e + t20_e
    t21_p = p_c_bc_g_p*s_a
    t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
    t21_tail = p_c_bc_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = p_s_bc_g_p*s_a
    t30_e = _trig.fma(p_s_bc_g_p, s_a, -t30_p)
    t30_tail = p_s_bc_g_e*s_a + t30_e
    t31_p = c_a*p_s_bs_g_p
    t31_e = _trig.fma(p_s_bs_g_p, c_a, -t31_p)
    t31_tail = c_a*p_s_bs_g_e + t31_e
    q3_in1 = -t31_p
    q3s0_s = q3_in1 + t30_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = q3_in1 - q3s0_bb
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail - t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_yxy_scalar_jit = jit(euler_to_quat_yxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_yxy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_yxy_single(angles, atol, q):
    """q = qy(gamma) qx(beta) qy(alpha) (extrinsic 'yxy'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_yxy_plan[0], atol)):
        return False
    res = euler_to_quat_yxy_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_yxy(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'yxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_yxy_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qy
            c = qx
            d = -qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_yxy_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'yxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qx
    d = -qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_yxy_scalar_jit = jit(quat_to_euler_yxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_yxy_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_yxy_single(q, atol, angles):
    """Euler angles of extrinsic 'yxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_yxy_plan[0], atol)):
        return False
    res = quat_to_euler_yxy_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_yxz(angles, R, atol=ATOL):
    """R = Rz(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yxz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _4, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _5, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            _3, _7 = _trig.sincos_reduced(beta)
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            cross_b[4, j] = _5
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(beta)
                cross_b[5, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_yxz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(gamma)
    _3 = _trig.sin(beta)
    _4 = _trig.sin(alpha)
    _5 = _trig.sin(gamma)
    _6 = _4*_5
    _7 = _trig.cos(beta)
    _8 = _2*_4
    _9 = _1*_5
    return (_1*_2 - _3*_6, -_5*_7, _3*_9 + _8, _3*_8 + _9, _2*_7, -_1*_2*_3 + _6, -_4*_7, _3, _1*_7),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_yxz_scalar_jit = jit(euler_to_matrix_yxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_yxz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_yxz_single(angles, atol, R):
    """R = Rz(gamma) Rx(beta) Ry(alpha) (extrinsic 'yxz').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_yxz_plan[0], atol)):
        return False
    res = euler_to_matrix_yxz_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_yxz(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'yxz', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yxz_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r11 = R_b[4, j]
            h = math.sqrt(r01*r01 + r11*r11)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = -r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(r21, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g) & _trig.atan2_in_range(r21, h) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g):
                cross_b[3, j] = math.atan2(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g)
            if not _trig.atan2_in_range(r21, h):
                cross_b[4, j] = math.atan2(r21, h)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_yxz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'yxz', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r11*r11)
    if (h > 0):
        c_g = r11/h
        s_g = -r01/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r02 + r12*s_g, c_g*r00 + r10*s_g), _trig.atan2(r21, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_yxz_scalar_jit = jit(matrix_to_euler_yxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_yxz_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_yxz_single(R, atol, angles):
    """Euler angles of extrinsic 'yxz', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_yxz_plan[0], atol)):
        return False
    res = matrix_to_euler_yxz_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_yxz(angles, q, atol=ATOL):
    """q = qz(gamma) qx(beta) qy(alpha) (extrinsic 'yxz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_yxz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t10_p = c_a*p_s_bc_g_p
            t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bc_g_e + t10_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t11_p = p_c_bs_g_p*s_a
            t11_e = _trig.fma(p_c_bs_g_p, s_a, -t11_p)
            t11_tail = p_c_bs_g_e*s_a + t11_e
            q1_in1 = -t11_p
            q1s0_s = q1_in1 + t10_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = q1_in1 - q1s0_bb
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail - t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_s_bs_g_p
            t20_e = _trig.fma(p_s_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bs_g_e + t20_e
            t21_p = p_c_bc_g_p*s_a
            t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
            t21_tail = p_c_bc_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_c_bs_g_p
            t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_c_bs_g_e + t30_e
            t31_p = p_s_bc_g_p*s_a
            t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
            t31_tail = p_s_bc_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_yxz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qx(beta) qy(alpha) (extrinsic 'yxz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t10_p = c_a*p_s_bc_g_p
    t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bc_g_e + t10_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t11_p = p_c_bs_g_p*s_a
    t11_e = _trig.fma(p_c_bs_g_p, s_a, -t11_p)
    t11_tail = p_c_bs_g_e*s_a + t11_e
    q1_in1 = -t11_p
    q1s0_s = q1_in1 + t10_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = q1_in1 - q1s0_bb
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail - t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_s_bs_g_p
    t20_e = _trig.fma(p_s_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bs_g_e + t20_e
    t21_p = p_c_bc_g_p*s_a
    t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
    t21_tail = p_c_bc_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_c_bs_g_p
    t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_c_bs_g_e + t30_e
    t31_p = p_s_bc_g_p*s_a
    t31_e = _trig.fma(p_s_bc_g_p, s_a, -t31_p)
    t31_tail = p_s_bc_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_yxz_scalar_jit = jit(euler_to_quat_yxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_yxz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_yxz_single(angles, atol, q):
    """q = qz(gamma) qx(beta) qy(alpha) (extrinsic 'yxz'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_yxz_plan[0], atol)):
        return False
    res = euler_to_quat_yxz_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_yxz(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'yxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_yxz_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            b = qy - qz
            c = qw + qx
            d = -qy - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = -ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_yxz_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'yxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy - qz
    c = qw + qx
    d = -qy - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, -ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_yxz_scalar_jit = jit(quat_to_euler_yxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_yxz_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_yxz_single(q, atol, angles):
    """Euler angles of extrinsic 'yxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_yxz_plan[0], atol)):
        return False
    res = quat_to_euler_yxz_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_yzx(angles, R, atol=ATOL):
    """R = Rx(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yzx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _4, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _3, _2 = _trig.sincos_reduced(beta)
            cross_b[1, j] = _2
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            _5, _7 = _trig.sincos_reduced(gamma)
            cross_b[4, j] = _5
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(beta)
                cross_b[1, j] = math.cos(beta)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[5, j] = math.cos(gamma)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_yzx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(beta)
    _3 = _trig.sin(beta)
    _4 = _trig.sin(alpha)
    _5 = _trig.sin(gamma)
    _6 = _4*_5
    _7 = _trig.cos(gamma)
    _8 = _1*_7
    _9 = _4*_7
    return (_1*_2, -_3, _2*_4, _3*_8 + _6, _2*_7, -_1*_5 + _3*_9, _1*_3*_5 - _9, _2*_5, _3*_6 + _8),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_yzx_scalar_jit = jit(euler_to_matrix_yzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_yzx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_yzx_single(angles, atol, R):
    """R = Rx(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzx').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_yzx_plan[0], atol)):
        return False
    res = euler_to_matrix_yzx_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_yzx(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'yzx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yzx_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r11 = R_b[4, j]
            r21 = R_b[7, j]
            h = math.sqrt(r11*r11 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(-r01, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g) & _trig.atan2_in_range(-r01, h) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g)
            if not _trig.atan2_in_range(-r01, h):
                cross_b[4, j] = math.atan2(-r01, h)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_yzx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'yzx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r11*r11 + r21*r21)
    if (h > 0):
        c_g = r11/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r20 + r10*s_g, c_g*r22 - r12*s_g), _trig.atan2(-r01, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_yzx_scalar_jit = jit(matrix_to_euler_yzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_yzx_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_yzx_single(R, atol, angles):
    """Euler angles of extrinsic 'yzx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_yzx_plan[0], atol)):
        return False
    res = matrix_to_euler_yzx_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_yzx(angles, q, atol=ATOL):
    """q = qx(gamma) qz(beta) qy(alpha) (extrinsic 'yzx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_yzx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0s0_s = t00_p + t01_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = -q0s0_bb + t01_p
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail + t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t10_p = c_a*p_c_bs_g_p
            t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_c_bs_g_e + t10_e
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t11_p = p_s_bc_g_p*s_a
            t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
            t11_tail = p_s_bc_g_e*s_a + t11_e
            q1_in1 = -t11_p
            q1s0_s = q1_in1 + t10_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = q1_in1 - q1s0_bb
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail - t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = p_c_bc_g_p*s_a
            t20_e = _trig.fma(p_c_bc_g_p, s_a, -t20_p)
            t20_tail = p_c_bc_g_e*s_a + t20_e
            t21_p = c_a*p_s_bs_g_p
            t21_e = _trig.fma(p_s_bs_g_p, c_a, -t21_p)
            t21_tail = c_a*p_s_bs_g_e + t21_e
            q2_in1 = -t21_p
            q2s0_s = q2_in1 + t20_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = q2_in1 - q2s0_bb
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail - t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bc_g_p
            t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bc_g_e + t30_e
            t31_p = p_c_bs_g_p*s_a
            t31_e = _trig.fma(p_c_bs_g_p, s_a, -t31_p)
            t31_tail = p_c_bs_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_yzx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qz(beta) qy(alpha) (extrinsic 'yzx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0s0_s = t00_p + t01_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = -q0s0_bb + t01_p
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail + t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t10_p = c_a*p_c_bs_g_p
    t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_c_bs_g_e + t10_e
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t11_p = p_s_bc_g_p*s_a
    t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
    t11_tail = p_s_bc_g_e*s_a + t11_e
    q1_in1 = -t11_p
    q1s0_s = q1_in1 + t10_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = q1_in1 - q1s0_bb
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail - t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = p_c_bc_g_p*s_a
    t20_e = _trig.fma(p_c_bc_g_p, s_a, -t20_p)
    t20_tail = p_c_bc_g_e*s_a + t20_e
    t21_p = c_a*p_s_bs_g_p
    t21_e = _trig.fma(p_s_bs_g_p, c_a, -t21_p)
    t21_tail = c_a*p_s_bs_g_e + t21_e
    q2_in1 = -t21_p
    q2s0_s = q2_in1 + t20_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = q2_in1 - q2s0_bb
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail - t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bc_g_p
    t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bc_g_e + t30_e
    t31_p = p_c_bs_g_p*s_a
    t31_e = _trig.fma(p_c_bs_g_p, s_a, -t31_p)
    t31_tail = p_c_bs_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_yzx_scalar_jit = jit(euler_to_quat_yzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_yzx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_yzx_single(angles, atol, q):
    """q = qx(gamma) qz(beta) qy(alpha) (extrinsic 'yzx'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_yzx_plan[0], atol)):
        return False
    res = euler_to_quat_yzx_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_yzx(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'yzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_yzx_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            b = qx + qy
            c = qw + qz
            d = qx - qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_yzx_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'yzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx + qy
    c = qw + qz
    d = qx - qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_yzx_scalar_jit = jit(quat_to_euler_yzx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_yzx_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_yzx_single(q, atol, angles):
    """Euler angles of extrinsic 'yzx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_yzx_plan[0], atol)):
        return False
    res = quat_to_euler_yzx_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_yzy(angles, R, atol=ATOL):
    """R = Ry(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_yzy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1, _4 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _2, _6 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            cross_b[2, j] = _4
            _7, _5 = _trig.sincos_reduced(beta)
            cross_b[3, j] = _5
            cross_b[4, j] = _6
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[0, j] = math.sin(alpha)
                cross_b[2, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(gamma)
                cross_b[4, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(beta)
                cross_b[3, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            _5 = cross_b[3, j]
            _6 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_yzy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.sin(alpha)
    _2 = _trig.sin(gamma)
    _3 = _1*_2
    _4 = _trig.cos(alpha)
    _5 = _trig.cos(beta)
    _6 = _trig.cos(gamma)
    _7 = _trig.sin(beta)
    _8 = _2*_4
    _9 = _1*_6
    return (-_3 + _4*_5*_6, -_6*_7, _5*_9 + _8, _4*_7, _5, _1*_7, -_5*_8 - _9, _2*_7, -_3*_5 + _4*_6),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_yzy_scalar_jit = jit(euler_to_matrix_yzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_yzy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_yzy_single(angles, atol, R):
    """R = Ry(gamma) Rz(beta) Ry(alpha) (extrinsic 'yzy').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_yzy_plan[0], atol)):
        return False
    res = euler_to_matrix_yzy_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_yzy(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'yzy', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_yzy_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r01/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r11)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g) & _trig.atan2_in_range(h, r11) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g)
            if not _trig.atan2_in_range(h, r11):
                cross_b[4, j] = math.atan2(h, r11)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_yzy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'yzy', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = -r01/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r20 - r00*s_g, c_g*r22 + r02*s_g), _trig.atan2(h, r11), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_yzy_scalar_jit = jit(matrix_to_euler_yzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_yzy_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_yzy_single(R, atol, angles):
    """Euler angles of extrinsic 'yzy', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_yzy_plan[0], atol)):
        return False
    res = matrix_to_euler_yzy_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_yzy(angles, q, atol=ATOL):
    """q = qy(gamma) qz(beta) qy(alpha) (extrinsic 'yzy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_yzy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t10_p = c_a*p_s_bs_g_p
            t10_e = _trig.fma(p_s_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bs_g_e + t10_e
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t11_p = p_s_bc_g_p*s_a
            t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
            t11_tail = p_s_bc_g_e*s_a + t11_e
            q1_in1 = -t11_p
            q1s0_s = q1_in1 + t10_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = q1_in1 - q1s0_bb
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail - t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_c_bs_g_p
            t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_c_bs_g_e + t20_e
            t21_p = p_c_bc_g_p*s_a
            t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
            t21_tail = p_c_bc_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bc_g_p
            t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bc_g_e + t30_e
            t31_p = p_s_bs_g_p*s_a
            t31_e = _trig.fma(p_s_bs_g_p, s_a, -t31_p)
            t31_tail = p_s_bs_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_yzy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qz(beta) qy(alpha) (extrinsic 'yzy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t10_p = c_a*p_s_bs_g_p
    t10_e = _trig.fma(p_s_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bs_g_e + t10_e
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t11_p = p_s_bc_g_p*s_a
    t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
    t11_tail = p_s_bc_g_e*s_a + t11_e
    q1_in1 = -t11_p
    q1s0_s = q1_in1 + t10_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = q1_in1 - q1s0_bb
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail - t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_c_bs_g_p
    t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_c_bs_g_e + t20_e
    t21_p = p_c_bc_g_p*s_a
    t21_e = _trig.fma(p_c_bc_g_p, s_a, -t21_p)
    t21_tail = p_c_bc_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bc_g_p
    t30_e = _trig.fma(p_s_bc_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bc_g_e + t30_e
    t31_p = p_s_bs_g_p*s_a
    t31_e = _trig.fma(p_s_bs_g_p, s_a, -t31_p)
    t31_tail = p_s_bs_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_yzy_scalar_jit = jit(euler_to_quat_yzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_yzy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_yzy_single(angles, atol, q):
    """q = qy(gamma) qz(beta) qy(alpha) (extrinsic 'yzy'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_yzy_plan[0], atol)):
        return False
    res = euler_to_quat_yzy_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_yzy(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'yzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_yzy_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qy
            c = qz
            d = qx
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_yzy_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'yzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qz
    d = qx
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_yzy_scalar_jit = jit(quat_to_euler_yzy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_yzy_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_yzy_single(q, atol, angles):
    """Euler angles of extrinsic 'yzy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_yzy_plan[0], atol)):
        return False
    res = quat_to_euler_yzy_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_zxy(angles, R, atol=ATOL):
    """R = Ry(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxy').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zxy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _5, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _6, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            _4, _9 = _trig.sincos_reduced(beta)
            cross_b[2, j] = _4
            cross_b[3, j] = _5
            cross_b[4, j] = _6
            cross_b[5, j] = _9
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(beta)
                cross_b[5, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            _5 = cross_b[3, j]
            _6 = cross_b[4, j]
            _9 = cross_b[5, j]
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
    return bad


def euler_to_matrix_zxy_scalar(alpha, beta, gamma):
    """R = Ry(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxy'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(gamma)
    _3 = _1*_2
    _4 = _trig.sin(beta)
    _5 = _trig.sin(alpha)
    _6 = _trig.sin(gamma)
    _7 = _5*_6
    _8 = _2*_5
    _9 = _trig.cos(beta)
    return (_3 + _4*_7, _1*_4*_6 - _8, _6*_9, _5*_9, _1*_9, -_4, -_1*_6 + _4*_8, _3*_4 + _7, _2*_9),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_zxy_scalar_jit = jit(euler_to_matrix_zxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_zxy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_zxy_single(angles, atol, R):
    """R = Ry(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxy').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_zxy_plan[0], atol)):
        return False
    res = euler_to_matrix_zxy_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_zxy(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'zxy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zxy_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r22 = R_b[8, j]
            h = math.sqrt(r02*r02 + r22*r22)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(-r12, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g) & _trig.atan2_in_range(-r12, h) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g)
            if not _trig.atan2_in_range(-r12, h):
                cross_b[4, j] = math.atan2(-r12, h)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_zxy_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'zxy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r01 + r21*s_g, c_g*r00 - r20*s_g), _trig.atan2(-r12, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_zxy_scalar_jit = jit(matrix_to_euler_zxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_zxy_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_zxy_single(R, atol, angles):
    """Euler angles of extrinsic 'zxy', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_zxy_plan[0], atol)):
        return False
    res = matrix_to_euler_zxy_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_zxy(angles, q, atol=ATOL):
    """q = qy(gamma) qx(beta) qz(alpha) (extrinsic 'zxy'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_zxy_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0s0_s = t00_p + t01_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = -q0s0_bb + t01_p
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail + t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t10_p = c_a*p_s_bc_g_p
            t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bc_g_e + t10_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t11_p = p_c_bs_g_p*s_a
            t11_e = _trig.fma(p_c_bs_g_p, s_a, -t11_p)
            t11_tail = p_c_bs_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_c_bs_g_p
            t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_c_bs_g_e + t20_e
            t21_p = p_s_bc_g_p*s_a
            t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
            t21_tail = p_s_bc_g_e*s_a + t21_e
            q2_in1 = -t21_p
            q2s0_s = q2_in1 + t20_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = q2_in1 - q2s0_bb
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail - t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = p_c_bc_g_p*s_a
            t30_e = _trig.fma(p_c_bc_g_p, s_a, -t30_p)
            t30_tail = p_c_bc_g_e*s_a + t30_e
            t31_p = c_a*p_s_bs_g_p
            t31_e = _trig.fma(p_s_bs_g_p, c_a, -t31_p)
            t31_tail = c_a*p_s_bs_g_e + t31_e
            q3_in1 = -t31_p
            q3s0_s = q3_in1 + t30_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = q3_in1 - q3s0_bb
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail - t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_zxy_scalar(alpha, beta, gamma):
    """q = qy(gamma) qx(beta) qz(alpha) (extrinsic 'zxy'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0s0_s = t00_p + t01_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = -q0s0_bb + t01_p
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail + t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t10_p = c_a*p_s_bc_g_p
    t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bc_g_e + t10_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t11_p = p_c_bs_g_p*s_a
    t11_e = _trig.fma(p_c_bs_g_p, s_a, -t11_p)
    t11_tail = p_c_bs_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_c_bs_g_p
    t20_e = _trig.fma(p_c_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_c_bs_g_e + t20_e
    t21_p = p_s_bc_g_p*s_a
    t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
    t21_tail = p_s_bc_g_e*s_a + t21_e
    q2_in1 = -t21_p
    q2s0_s = q2_in1 + t20_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = q2_in1 - q2s0_bb
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail - t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = p_c_bc_g_p*s_a
    t30_e = _trig.fma(p_c_bc_g_p, s_a, -t30_p)
    t30_tail = p_c_bc_g_e*s_a + t30_e
    t31_p = c_a*p_s_bs_g_p
    t31_e = _trig.fma(p_s_bs_g_p, c_a, -t31_p)
    t31_tail = c_a*p_s_bs_g_e + t31_e
    q3_in1 = -t31_p
    q3s0_s = q3_in1 + t30_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = q3_in1 - q3s0_bb
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail - t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_zxy_scalar_jit = jit(euler_to_quat_zxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_zxy_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_zxy_single(angles, atol, q):
    """q = qy(gamma) qx(beta) qz(alpha) (extrinsic 'zxy'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_zxy_plan[0], atol)):
        return False
    res = euler_to_quat_zxy_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_zxy(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'zxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_zxy_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            b = qy + qz
            c = qw + qx
            d = qy - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_zxy_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'zxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy + qz
    c = qw + qx
    d = qy - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_zxy_scalar_jit = jit(quat_to_euler_zxy_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_zxy_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_zxy_single(q, atol, angles):
    """Euler angles of extrinsic 'zxy' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_zxy_plan[0], atol)):
        return False
    res = quat_to_euler_zxy_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_zxz(angles, R, atol=ATOL):
    """R = Rz(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zxz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _4, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _5, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            _9, _3 = _trig.sincos_reduced(beta)
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            cross_b[4, j] = _5
            cross_b[5, j] = _9
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(beta)
                cross_b[2, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _9 = cross_b[5, j]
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
    return bad


def euler_to_matrix_zxz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(gamma)
    _3 = _trig.cos(beta)
    _4 = _trig.sin(alpha)
    _5 = _trig.sin(gamma)
    _6 = _4*_5
    _7 = _2*_4
    _8 = _1*_5
    _9 = _trig.sin(beta)
    return (_1*_2 - _3*_6, -_3*_8 - _7, _5*_9, _3*_7 + _8, _1*_2*_3 - _6, -_2*_9, _4*_9, _1*_9, _3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_zxz_scalar_jit = jit(euler_to_matrix_zxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_zxz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_zxz_single(angles, atol, R):
    """R = Rz(gamma) Rx(beta) Rz(alpha) (extrinsic 'zxz').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_zxz_plan[0], atol)):
        return False
    res = euler_to_matrix_zxz_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_zxz(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'zxz', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zxz_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r12/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r22)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g) & _trig.atan2_in_range(h, r22) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g)
            if not _trig.atan2_in_range(h, r22):
                cross_b[4, j] = math.atan2(h, r22)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_zxz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'zxz', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = -r12/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r01 - r11*s_g, c_g*r00 + r10*s_g), _trig.atan2(h, r22), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_zxz_scalar_jit = jit(matrix_to_euler_zxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_zxz_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_zxz_single(R, atol, angles):
    """Euler angles of extrinsic 'zxz', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_zxz_plan[0], atol)):
        return False
    res = matrix_to_euler_zxz_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_zxz(angles, q, atol=ATOL):
    """q = qz(gamma) qx(beta) qz(alpha) (extrinsic 'zxz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_zxz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t10_p = c_a*p_s_bc_g_p
            t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
            t10_tail = c_a*p_s_bc_g_e + t10_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t11_p = p_s_bs_g_p*s_a
            t11_e = _trig.fma(p_s_bs_g_p, s_a, -t11_p)
            t11_tail = p_s_bs_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_s_bs_g_p
            t20_e = _trig.fma(p_s_bs_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bs_g_e + t20_e
            t21_p = p_s_bc_g_p*s_a
            t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
            t21_tail = p_s_bc_g_e*s_a + t21_e
            q2_in1 = -t21_p
            q2s0_s = q2_in1 + t20_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = q2_in1 - q2s0_bb
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail - t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_c_bs_g_p
            t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_c_bs_g_e + t30_e
            t31_p = p_c_bc_g_p*s_a
            t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
            t31_tail = p_c_bc_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_zxz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qx(beta) qz(alpha) (extrinsic 'zxz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t10_p = c_a*p_s_bc_g_p
    t10_e = _trig.fma(p_s_bc_g_p, c_a, -t10_p)
    t10_tail = c_a*p_s_bc_g_e + t10_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t11_p = p_s_bs_g_p*s_a
    t11_e = _trig.fma(p_s_bs_g_p, s_a, -t11_p)
    t11_tail = p_s_bs_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_s_bs_g_p
    t20_e = _trig.fma(p_s_bs_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bs_g_e + t20_e
    t21_p = p_s_bc_g_p*s_a
    t21_e = _trig.fma(p_s_bc_g_p, s_a, -t21_p)
    t21_tail = p_s_bc_g_e*s_a + t21_e
    q2_in1 = -t21_p
    q2s0_s = q2_in1 + t20_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = q2_in1 - q2s0_bb
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail - t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_c_bs_g_p
    t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_c_bs_g_e + t30_e
    t31_p = p_c_bc_g_p*s_a
    t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
    t31_tail = p_c_bc_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_zxz_scalar_jit = jit(euler_to_quat_zxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_zxz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_zxz_single(angles, atol, q):
    """q = qz(gamma) qx(beta) qz(alpha) (extrinsic 'zxz'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_zxz_plan[0], atol)):
        return False
    res = euler_to_quat_zxz_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_zxz(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'zxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_zxz_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qz
            c = qx
            d = qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_zxz_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'zxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qx
    d = qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_zxz_scalar_jit = jit(quat_to_euler_zxz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_zxz_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_zxz_single(q, atol, angles):
    """Euler angles of extrinsic 'zxz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_zxz_plan[0], atol)):
        return False
    res = quat_to_euler_zxz_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_zyx(angles, R, atol=ATOL):
    """R = Rx(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyx').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zyx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _3, _1 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _4, _2 = _trig.sincos_reduced(beta)
            cross_b[1, j] = _2
            cross_b[2, j] = _3
            cross_b[3, j] = _4
            _7, _5 = _trig.sincos_reduced(gamma)
            cross_b[4, j] = _5
            cross_b[5, j] = _7
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[2, j] = math.sin(alpha)
                cross_b[0, j] = math.cos(alpha)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(beta)
                cross_b[1, j] = math.cos(beta)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(gamma)
                cross_b[4, j] = math.cos(gamma)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _7 = cross_b[5, j]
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
    return bad


def euler_to_matrix_zyx_scalar(alpha, beta, gamma):
    """R = Rx(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyx'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(alpha)
    _2 = _trig.cos(beta)
    _3 = _trig.sin(alpha)
    _4 = _trig.sin(beta)
    _5 = _trig.cos(gamma)
    _6 = _3*_5
    _7 = _trig.sin(gamma)
    _8 = _1*_7
    _9 = _3*_7
    return (_1*_2, -_2*_3, _4, _4*_8 + _6, _1*_5 - _4*_9, -_2*_7, -_1*_4*_5 + _9, _4*_6 + _8, _2*_5),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_zyx_scalar_jit = jit(euler_to_matrix_zyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_zyx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_zyx_single(angles, atol, R):
    """R = Rx(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyx').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_zyx_plan[0], atol)):
        return False
    res = euler_to_matrix_zyx_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_zyx(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'zyx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zyx_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r12 = R_b[5, j]
            r22 = R_b[8, j]
            h = math.sqrt(r12*r12 + r22*r22)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = -r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(r02, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g) & _trig.atan2_in_range(r02, h) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g):
                cross_b[3, j] = math.atan2(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g)
            if not _trig.atan2_in_range(r02, h):
                cross_b[4, j] = math.atan2(r02, h)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_zyx_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'zyx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r12*r12 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = -r12/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r10 + r20*s_g, c_g*r11 + r21*s_g), _trig.atan2(r02, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_zyx_scalar_jit = jit(matrix_to_euler_zyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_zyx_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_zyx_single(R, atol, angles):
    """Euler angles of extrinsic 'zyx', beta in [-pi/2, pi/2], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_zyx_plan[0], atol)):
        return False
    res = matrix_to_euler_zyx_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_zyx(angles, q, atol=ATOL):
    """q = qx(gamma) qy(beta) qz(alpha) (extrinsic 'zyx'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_zyx_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t01_p = p_s_bs_g_p*s_a
            t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
            t01_tail = p_s_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t10_p = c_a*p_c_bs_g_p
            t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
            t10_tail = c_a*p_c_bs_g_e + t10_e
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t11_p = p_s_bc_g_p*s_a
            t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
            t11_tail = p_s_bc_g_e*s_a + t11_e
            q1s0_s = t10_p + t11_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = -q1s0_bb + t11_p
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail + t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_s_bc_g_p
            t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bc_g_e + t20_e
            t21_p = p_c_bs_g_p*s_a
            t21_e = _trig.fma(p_c_bs_g_p, s_a, -t21_p)
            t21_tail = p_c_bs_g_e*s_a + t21_e
            q2_in1 = -t21_p
            q2s0_s = q2_in1 + t20_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = q2_in1 - q2s0_bb
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail - t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_s_bs_g_p
            t30_e = _trig.fma(p_s_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_s_bs_g_e + t30_e
            t31_p = p_c_bc_g_p*s_a
            t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
            t31_tail = p_c_bc_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_zyx_scalar(alpha, beta, gamma):
    """q = qx(gamma) qy(beta) qz(alpha) (extrinsic 'zyx'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t01_p = p_s_bs_g_p*s_a
    t01_e = _trig.fma(p_s_bs_g_p, s_a, -t01_p)
    t01_tail = p_s_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t10_p = c_a*p_c_bs_g_p
    t10_e = _trig.fma(p_c_bs_g_p, c_a, -t10_p)
    t10_tail = c_a*p_c_bs_g_e + t10_e
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t11_p = p_s_bc_g_p*s_a
    t11_e = _trig.fma(p_s_bc_g_p, s_a, -t11_p)
    t11_tail = p_s_bc_g_e*s_a + t11_e
    q1s0_s = t10_p + t11_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = -q1s0_bb + t11_p
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail + t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_s_bc_g_p
    t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bc_g_e + t20_e
    t21_p = p_c_bs_g_p*s_a
    t21_e = _trig.fma(p_c_bs_g_p, s_a, -t21_p)
    t21_tail = p_c_bs_g_e*s_a + t21_e
    q2_in1 = -t21_p
    q2s0_s = q2_in1 + t20_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = q2_in1 - q2s0_bb
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail - t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_s_bs_g_p
    t30_e = _trig.fma(p_s_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_s_bs_g_e + t30_e
    t31_p = p_c_bc_g_p*s_a
    t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
    t31_tail = p_c_bc_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_zyx_scalar_jit = jit(euler_to_quat_zyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_zyx_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_zyx_single(angles, atol, q):
    """q = qx(gamma) qy(beta) qz(alpha) (extrinsic 'zyx'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_zyx_plan[0], atol)):
        return False
    res = euler_to_quat_zyx_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_zyx(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'zyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_zyx_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            b = -qx + qz
            c = qw + qy
            d = -qx - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = -ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_zyx_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'zyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = -qx + qz
    c = qw + qy
    d = -qx - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, -ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_zyx_scalar_jit = jit(quat_to_euler_zyx_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_zyx_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_zyx_single(q, atol, angles):
    """Euler angles of extrinsic 'zyx' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_zyx_plan[0], atol)):
        return False
    res = quat_to_euler_zyx_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_matrix_zyz(angles, R, atol=ATOL):
    """R = Rz(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyz').

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_matrix_zyz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            _1, _4 = _trig.sincos_reduced(alpha)
            cross_b[0, j] = _1
            _2, _6 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            cross_b[2, j] = _4
            _9, _5 = _trig.sincos_reduced(beta)
            cross_b[3, j] = _5
            cross_b[4, j] = _6
            cross_b[5, j] = _9
        n_redo = 0
        for j in range(block):
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(alpha) <= _trig.LIMIT) & (abs(gamma) <= _trig.LIMIT) & (abs(beta) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[0, j] = math.sin(alpha)
                cross_b[2, j] = math.cos(alpha)
            if not (abs(gamma) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(gamma)
                cross_b[4, j] = math.cos(gamma)
            if not (abs(beta) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(beta)
                cross_b[3, j] = math.cos(beta)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            _5 = cross_b[3, j]
            _6 = cross_b[4, j]
            _9 = cross_b[5, j]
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
    return bad


def euler_to_matrix_zyz_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyz'). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.sin(alpha)
    _2 = _trig.sin(gamma)
    _3 = _1*_2
    _4 = _trig.cos(alpha)
    _5 = _trig.cos(beta)
    _6 = _trig.cos(gamma)
    _7 = _2*_4
    _8 = _1*_6
    _9 = _trig.sin(beta)
    return (-_3 + _4*_5*_6, -_5*_8 - _7, _6*_9, _5*_7 + _8, -_3*_5 + _4*_6, _2*_9, -_4*_9, _1*_9, _5),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_zyz_scalar_jit = jit(euler_to_matrix_zyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_zyz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_zyz_single(angles, atol, R):
    """R = Rz(gamma) Ry(beta) Rz(alpha) (extrinsic 'zyz').

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_zyz_plan[0], atol)):
        return False
    res = euler_to_matrix_zyz_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler_zyz(R, angles, atol=ATOL):
    """Euler angles of extrinsic 'zyz', beta in [0, pi], gamma = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_zyz_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r02/h_t
            s_g_then = r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            _f1 = _trig.atan2_reduced(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(h, r22)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g) & _trig.atan2_in_range(h, r22) & _trig.atan2_in_range(s_g, c_g))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g):
                cross_b[3, j] = math.atan2(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g)
            if not _trig.atan2_in_range(h, r22):
                cross_b[4, j] = math.atan2(h, r22)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[5, j] = math.atan2(s_g, c_g)
        for j in range(block):
            _f1 = cross_b[3, j]
            _f2 = cross_b[4, j]
            _f3 = cross_b[5, j]
            angles_b[0, j] = _f1
            angles_b[1, j] = _f2
            angles_b[2, j] = _f3
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_zyz_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of extrinsic 'zyz', beta in [0, pi], gamma = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = r02/h
        s_g = r12/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(c_g*r10 - r00*s_g, c_g*r11 - r01*s_g), _trig.atan2(h, r22), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_zyz_scalar_jit = jit(matrix_to_euler_zyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_zyz_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_zyz_single(R, atol, angles):
    """Euler angles of extrinsic 'zyz', beta in [0, pi], gamma = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_zyz_plan[0], atol)):
        return False
    res = matrix_to_euler_zyz_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def euler_to_quat_zyz(angles, q, atol=ATOL):
    """q = qz(gamma) qy(beta) qz(alpha) (extrinsic 'zyz'), w >= 0.

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.to_quat_zyz_kernel``.
    """
    rows = angles.shape[0]
    bad = 0
    angles_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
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
            alpha = angles_b[0, j]
            beta = angles_b[1, j]
            gamma = angles_b[2, j]
            h_a = (1/2)*alpha
            cross_b[0, j] = h_a
            h_b = (1/2)*beta
            cross_b[3, j] = h_b
            h_g = (1/2)*gamma
            cross_b[6, j] = h_g
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            s_a, c_a = _trig.sincos_reduced(h_a)
            cross_b[1, j] = s_a
            cross_b[2, j] = c_a
            s_b, c_b = _trig.sincos_reduced(h_b)
            cross_b[4, j] = s_b
            cross_b[5, j] = c_b
            s_g, c_g = _trig.sincos_reduced(h_g)
            cross_b[7, j] = s_g
            cross_b[8, j] = c_g
        n_redo = 0
        for j in range(block):
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h_a) <= _trig.LIMIT) & (abs(h_b) <= _trig.LIMIT) & (abs(h_g) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h_a = cross_b[0, j]
            h_b = cross_b[3, j]
            h_g = cross_b[6, j]
            if not (abs(h_a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(h_a)
                cross_b[2, j] = math.cos(h_a)
            if not (abs(h_b) <= _trig.LIMIT):
                cross_b[4, j] = math.sin(h_b)
                cross_b[5, j] = math.cos(h_b)
            if not (abs(h_g) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_g)
                cross_b[8, j] = math.cos(h_g)
        for j in range(block):
            s_a = cross_b[1, j]
            c_a = cross_b[2, j]
            s_b = cross_b[4, j]
            c_b = cross_b[5, j]
            s_g = cross_b[7, j]
            c_g = cross_b[8, j]
            p_c_bc_g_p = c_b*c_g
            p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
            t00_p = c_a*p_c_bc_g_p
            t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
            t00_tail = c_a*p_c_bc_g_e + t00_e
            p_c_bs_g_p = c_b*s_g
            p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
            t01_p = p_c_bs_g_p*s_a
            t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
            t01_tail = p_c_bs_g_e*s_a + t01_e
            q0_in1 = -t01_p
            q0s0_s = q0_in1 + t00_p
            q0s0_bb = q0s0_s - t00_p
            q0s0_t1 = -q0s0_bb + q0s0_s
            q0s0_t2 = -q0s0_t1 + t00_p
            q0s0_t3 = q0_in1 - q0s0_bb
            q0s0_e = q0s0_t2 + q0s0_t3
            q0_lo = q0s0_e
            q0_tails = t00_tail - t01_tail
            q0_r = q0_lo + q0_tails + q0s0_s
            p_s_bc_g_p = c_g*s_b
            p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
            t10_p = p_s_bc_g_p*s_a
            t10_e = _trig.fma(p_s_bc_g_p, s_a, -t10_p)
            t10_tail = p_s_bc_g_e*s_a + t10_e
            p_s_bs_g_p = s_b*s_g
            p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
            t11_p = c_a*p_s_bs_g_p
            t11_e = _trig.fma(p_s_bs_g_p, c_a, -t11_p)
            t11_tail = c_a*p_s_bs_g_e + t11_e
            q1_in1 = -t11_p
            q1s0_s = q1_in1 + t10_p
            q1s0_bb = q1s0_s - t10_p
            q1s0_t1 = -q1s0_bb + q1s0_s
            q1s0_t2 = -q1s0_t1 + t10_p
            q1s0_t3 = q1_in1 - q1s0_bb
            q1s0_e = q1s0_t2 + q1s0_t3
            q1_lo = q1s0_e
            q1_tails = t10_tail - t11_tail
            q1_r = q1_lo + q1_tails + q1s0_s
            t20_p = c_a*p_s_bc_g_p
            t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
            t20_tail = c_a*p_s_bc_g_e + t20_e
            t21_p = p_s_bs_g_p*s_a
            t21_e = _trig.fma(p_s_bs_g_p, s_a, -t21_p)
            t21_tail = p_s_bs_g_e*s_a + t21_e
            q2s0_s = t20_p + t21_p
            q2s0_bb = q2s0_s - t20_p
            q2s0_t1 = -q2s0_bb + q2s0_s
            q2s0_t2 = -q2s0_t1 + t20_p
            q2s0_t3 = -q2s0_bb + t21_p
            q2s0_e = q2s0_t2 + q2s0_t3
            q2_lo = q2s0_e
            q2_tails = t20_tail + t21_tail
            q2_r = q2_lo + q2_tails + q2s0_s
            t30_p = c_a*p_c_bs_g_p
            t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
            t30_tail = c_a*p_c_bs_g_e + t30_e
            t31_p = p_c_bc_g_p*s_a
            t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
            t31_tail = p_c_bc_g_e*s_a + t31_e
            q3s0_s = t30_p + t31_p
            q3s0_bb = q3s0_s - t30_p
            q3s0_t1 = -q3s0_bb + q3s0_s
            q3s0_t2 = -q3s0_t1 + t30_p
            q3s0_t3 = -q3s0_bb + t31_p
            q3s0_e = q3s0_t2 + q3s0_t3
            q3_lo = q3s0_e
            q3_tails = t30_tail + t31_tail
            q3_r = q3_lo + q3_tails + q3s0_s
            s = math.copysign(1.0, q0_r)
            q_b[0, j] = q0_r*s
            q_b[1, j] = q1_r*s
            q_b[2, j] = q2_r*s
            q_b[3, j] = q3_r*s
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def euler_to_quat_zyz_scalar(alpha, beta, gamma):
    """q = qz(gamma) qy(beta) qz(alpha) (extrinsic 'zyz'), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h_a = (1/2)*alpha
    s_a = _trig.sin(h_a)
    c_a = _trig.cos(h_a)
    h_b = (1/2)*beta
    s_b = _trig.sin(h_b)
    c_b = _trig.cos(h_b)
    h_g = (1/2)*gamma
    s_g = _trig.sin(h_g)
    c_g = _trig.cos(h_g)
    p_c_bc_g_p = c_b*c_g
    p_c_bc_g_e = _trig.fma(c_b, c_g, -p_c_bc_g_p)
    t00_p = c_a*p_c_bc_g_p
    t00_e = _trig.fma(p_c_bc_g_p, c_a, -t00_p)
    t00_tail = c_a*p_c_bc_g_e + t00_e
    p_c_bs_g_p = c_b*s_g
    p_c_bs_g_e = _trig.fma(c_b, s_g, -p_c_bs_g_p)
    t01_p = p_c_bs_g_p*s_a
    t01_e = _trig.fma(p_c_bs_g_p, s_a, -t01_p)
    t01_tail = p_c_bs_g_e*s_a + t01_e
    q0_in1 = -t01_p
    q0s0_s = q0_in1 + t00_p
    q0s0_bb = q0s0_s - t00_p
    q0s0_t1 = -q0s0_bb + q0s0_s
    q0s0_t2 = -q0s0_t1 + t00_p
    q0s0_t3 = q0_in1 - q0s0_bb
    q0s0_e = q0s0_t2 + q0s0_t3
    q0_lo = q0s0_e
    q0_tails = t00_tail - t01_tail
    q0_r = q0_lo + q0_tails + q0s0_s
    p_s_bc_g_p = c_g*s_b
    p_s_bc_g_e = _trig.fma(s_b, c_g, -p_s_bc_g_p)
    t10_p = p_s_bc_g_p*s_a
    t10_e = _trig.fma(p_s_bc_g_p, s_a, -t10_p)
    t10_tail = p_s_bc_g_e*s_a + t10_e
    p_s_bs_g_p = s_b*s_g
    p_s_bs_g_e = _trig.fma(s_b, s_g, -p_s_bs_g_p)
    t11_p = c_a*p_s_bs_g_p
    t11_e = _trig.fma(p_s_bs_g_p, c_a, -t11_p)
    t11_tail = c_a*p_s_bs_g_e + t11_e
    q1_in1 = -t11_p
    q1s0_s = q1_in1 + t10_p
    q1s0_bb = q1s0_s - t10_p
    q1s0_t1 = -q1s0_bb + q1s0_s
    q1s0_t2 = -q1s0_t1 + t10_p
    q1s0_t3 = q1_in1 - q1s0_bb
    q1s0_e = q1s0_t2 + q1s0_t3
    q1_lo = q1s0_e
    q1_tails = t10_tail - t11_tail
    q1_r = q1_lo + q1_tails + q1s0_s
    t20_p = c_a*p_s_bc_g_p
    t20_e = _trig.fma(p_s_bc_g_p, c_a, -t20_p)
    t20_tail = c_a*p_s_bc_g_e + t20_e
    t21_p = p_s_bs_g_p*s_a
    t21_e = _trig.fma(p_s_bs_g_p, s_a, -t21_p)
    t21_tail = p_s_bs_g_e*s_a + t21_e
    q2s0_s = t20_p + t21_p
    q2s0_bb = q2s0_s - t20_p
    q2s0_t1 = -q2s0_bb + q2s0_s
    q2s0_t2 = -q2s0_t1 + t20_p
    q2s0_t3 = -q2s0_bb + t21_p
    q2s0_e = q2s0_t2 + q2s0_t3
    q2_lo = q2s0_e
    q2_tails = t20_tail + t21_tail
    q2_r = q2_lo + q2_tails + q2s0_s
    t30_p = c_a*p_c_bs_g_p
    t30_e = _trig.fma(p_c_bs_g_p, c_a, -t30_p)
    t30_tail = c_a*p_c_bs_g_e + t30_e
    t31_p = p_c_bc_g_p*s_a
    t31_e = _trig.fma(p_c_bc_g_p, s_a, -t31_p)
    t31_tail = p_c_bc_g_e*s_a + t31_e
    q3s0_s = t30_p + t31_p
    q3s0_bb = q3s0_s - t30_p
    q3s0_t1 = -q3s0_bb + q3s0_s
    q3s0_t2 = -q3s0_t1 + t30_p
    q3s0_t3 = -q3s0_bb + t31_p
    q3s0_e = q3s0_t2 + q3s0_t3
    q3_lo = q3s0_e
    q3_tails = t30_tail + t31_tail
    q3_r = q3_lo + q3_tails + q3s0_s
    s = math.copysign(1.0, q0_r)
    return (q0_r*s, q1_r*s, q2_r*s, q3_r*s),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_quat_zyz_scalar_jit = jit(euler_to_quat_zyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_quat_zyz_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_quat_zyz_single(angles, atol, q):
    """q = qz(gamma) qy(beta) qz(alpha) (extrinsic 'zyz'), w >= 0.

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_quat_zyz_plan[0], atol)):
        return False
    res = euler_to_quat_zyz_scalar_jit(angles[0], angles[1], angles[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_euler_zyz(q, angles, atol=ATOL):
    """Euler angles of extrinsic 'zyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_zyz_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qz
            c = qy
            d = -qx
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = a*a - b*b
            y_a_else = 2*a*b
            x_g_else = 1
            y_g_else = 0
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = c*c - d*d
            y_a1_else = -2*c*d
            x_g1_else = 1
            y_g1_else = 0
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = al
            angles_b[1, j] = beta
            angles_b[2, j] = ga
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_zyz_scalar(qw, qx, qy, qz):
    """Euler angles of extrinsic 'zyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qy
    d = -qx
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = a*a - b*b
        y_a = 2*a*b
        x_g = 1
        y_g = 0
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = c*c - d*d
        y_a1 = -2*c*d
        x_g1 = 1
        y_g1 = 0
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (al, beta, ga),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_zyz_scalar_jit = jit(quat_to_euler_zyz_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_zyz_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_zyz_single(q, atol, angles):
    """Euler angles of extrinsic 'zyz' straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_zyz_plan[0], atol)):
        return False
    res = quat_to_euler_zyz_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_XYX(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'XYX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_XYX_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r20/h_t
            s_g_then = r10/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r00)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r00))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r12 - r22 * s_g, c_g * r11 + r21 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r00):
                cross_b[5, j] = math.atan2(h, r00)
        for j in range(block):
            r00 = R_b[0, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r00 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_XYX_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'XYX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = -r20/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r12 - r22*s_g, c_g*r11 + r21*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r00 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r00), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_XYX_scalar_jit = jit(matrix_to_euler_XYX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_XYX_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_XYX_single(R, atol, angles):
    """Euler angles of intrinsic 'XYX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_XYX_plan[0], atol)):
        return False
    res = matrix_to_euler_XYX_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_XYX(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'XYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_XYX_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qx
            c = qy
            d = qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_XYX_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'XYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qy
    d = qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_XYX_scalar_jit = jit(quat_to_euler_XYX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_XYX_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_XYX_single(q, atol, angles):
    """Euler angles of intrinsic 'XYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_XYX_plan[0], atol)):
        return False
    res = quat_to_euler_XYX_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_ZYX(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZYX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_ZYX_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r10 = R_b[3, j]
            h = math.sqrt(r00*r00 + r10*r10)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r00/h_t
            s_g_then = r10/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(-r20, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(-r20, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(-r20, h):
                cross_b[5, j] = math.atan2(-r20, h)
        for j in range(block):
            r20 = R_b[6, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (-r20 > 0)
            g_1_s_then = -1
            g_1_s_else = 1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_ZYX_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'ZYX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00*r00 + r10*r10)
    if (h > 0):
        c_g = r00/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r12 + r02*s_g, c_g*r11 - r01*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (-r20 > 0):
        g_1_s = -1
    else:
        g_1_s = 1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(-r20, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_ZYX_scalar_jit = jit(matrix_to_euler_ZYX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_ZYX_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_ZYX_single(R, atol, angles):
    """Euler angles of intrinsic 'ZYX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_ZYX_plan[0], atol)):
        return False
    res = matrix_to_euler_ZYX_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_ZYX(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_ZYX_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            b = qx + qz
            c = qw + qy
            d = -qx + qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_ZYX_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'ZYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = qx + qz
    c = qw + qy
    d = -qx + qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_ZYX_scalar_jit = jit(quat_to_euler_ZYX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_ZYX_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_ZYX_single(q, atol, angles):
    """Euler angles of intrinsic 'ZYX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_ZYX_plan[0], atol)):
        return False
    res = quat_to_euler_ZYX_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_XZX(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'XZX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_XZX_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r10 = R_b[3, j]
            r20 = R_b[6, j]
            h = math.sqrt(r10*r10 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r10/h_t
            s_g_then = r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r00)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r00))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g):
                cross_b[3, j] = math.atan2(c_g * r21 - r11 * s_g, c_g * r22 - r12 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r00):
                cross_b[5, j] = math.atan2(h, r00)
        for j in range(block):
            r00 = R_b[0, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r00 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_XZX_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'XZX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r10*r10 + r20*r20)
    if (h > 0):
        c_g = r10/h
        s_g = r20/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r21 - r11*s_g, c_g*r22 - r12*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r00 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r00), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_XZX_scalar_jit = jit(matrix_to_euler_XZX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_XZX_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_XZX_single(R, atol, angles):
    """Euler angles of intrinsic 'XZX' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_XZX_plan[0], atol)):
        return False
    res = matrix_to_euler_XZX_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_XZX(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'XZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_XZX_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qx
            c = qz
            d = -qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_XZX_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'XZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qx
    c = qz
    d = -qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_XZX_scalar_jit = jit(quat_to_euler_XZX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_XZX_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_XZX_single(q, atol, angles):
    """Euler angles of intrinsic 'XZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_XZX_plan[0], atol)):
        return False
    res = quat_to_euler_XZX_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_YZX(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'YZX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_YZX_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r20 = R_b[6, j]
            h = math.sqrt(r00*r00 + r20*r20)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r00/h_t
            s_g_then = -r20/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(r10, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(r10, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g):
                cross_b[3, j] = math.atan2(c_g * r21 + r01 * s_g, c_g * r22 + r02 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(r10, h):
                cross_b[5, j] = math.atan2(r10, h)
        for j in range(block):
            r10 = R_b[3, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r10 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_YZX_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'YZX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00*r00 + r20*r20)
    if (h > 0):
        c_g = r00/h
        s_g = -r20/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r21 + r01*s_g, c_g*r22 + r02*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r10 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(r10, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_YZX_scalar_jit = jit(matrix_to_euler_YZX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_YZX_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_YZX_single(R, atol, angles):
    """Euler angles of intrinsic 'YZX' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_YZX_plan[0], atol)):
        return False
    res = matrix_to_euler_YZX_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_YZX(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'YZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_YZX_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            b = qx - qy
            c = qw + qz
            d = -qx - qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = -ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_YZX_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'YZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx - qy
    c = qw + qz
    d = -qx - qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (-ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_YZX_scalar_jit = jit(quat_to_euler_YZX_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_YZX_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_YZX_single(q, atol, angles):
    """Euler angles of intrinsic 'YZX' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_YZX_plan[0], atol)):
        return False
    res = quat_to_euler_YZX_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_YXY(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'YXY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_YXY_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r21/h_t
            s_g_then = r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r11)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r11))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g):
                cross_b[3, j] = math.atan2(c_g * r02 - r22 * s_g, c_g * r00 - r20 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r11):
                cross_b[5, j] = math.atan2(h, r11)
        for j in range(block):
            r11 = R_b[4, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r11 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_YXY_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'YXY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = r21/h
        s_g = r01/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r02 - r22*s_g, c_g*r00 - r20*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r11 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r11), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_YXY_scalar_jit = jit(matrix_to_euler_YXY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_YXY_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_YXY_single(R, atol, angles):
    """Euler angles of intrinsic 'YXY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_YXY_plan[0], atol)):
        return False
    res = matrix_to_euler_YXY_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_YXY(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'YXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_YXY_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qy
            c = qx
            d = -qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_YXY_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'YXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qx
    d = -qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_YXY_scalar_jit = jit(quat_to_euler_YXY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_YXY_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_YXY_single(q, atol, angles):
    """Euler angles of intrinsic 'YXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_YXY_plan[0], atol)):
        return False
    res = quat_to_euler_YXY_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_ZXY(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZXY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_ZXY_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r11 = R_b[4, j]
            h = math.sqrt(r01*r01 + r11*r11)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = -r01/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(r21, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(r21, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g):
                cross_b[3, j] = math.atan2(c_g * r02 + r12 * s_g, c_g * r00 + r10 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(r21, h):
                cross_b[5, j] = math.atan2(r21, h)
        for j in range(block):
            r21 = R_b[7, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r21 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_ZXY_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'ZXY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r11*r11)
    if (h > 0):
        c_g = r11/h
        s_g = -r01/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r02 + r12*s_g, c_g*r00 + r10*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r21 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(r21, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_ZXY_scalar_jit = jit(matrix_to_euler_ZXY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_ZXY_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_ZXY_single(R, atol, angles):
    """Euler angles of intrinsic 'ZXY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_ZXY_plan[0], atol)):
        return False
    res = matrix_to_euler_ZXY_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_ZXY(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_ZXY_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            b = qy - qz
            c = qw + qx
            d = -qy - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = -ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_ZXY_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'ZXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy - qz
    c = qw + qx
    d = -qy - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (-ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_ZXY_scalar_jit = jit(quat_to_euler_ZXY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_ZXY_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_ZXY_single(q, atol, angles):
    """Euler angles of intrinsic 'ZXY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_ZXY_plan[0], atol)):
        return False
    res = quat_to_euler_ZXY_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_XZY(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'XZY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_XZY_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r11 = R_b[4, j]
            r21 = R_b[7, j]
            h = math.sqrt(r11*r11 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r11/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(-r01, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(-r01, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r20 + r10 * s_g, c_g * r22 - r12 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(-r01, h):
                cross_b[5, j] = math.atan2(-r01, h)
        for j in range(block):
            r01 = R_b[1, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (-r01 > 0)
            g_1_s_then = -1
            g_1_s_else = 1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_XZY_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'XZY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r11*r11 + r21*r21)
    if (h > 0):
        c_g = r11/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r20 + r10*s_g, c_g*r22 - r12*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (-r01 > 0):
        g_1_s = -1
    else:
        g_1_s = 1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(-r01, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_XZY_scalar_jit = jit(matrix_to_euler_XZY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_XZY_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_XZY_single(R, atol, angles):
    """Euler angles of intrinsic 'XZY' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_XZY_plan[0], atol)):
        return False
    res = matrix_to_euler_XZY_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_XZY(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'XZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_XZY_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qz
            b = qx + qy
            c = qw + qz
            d = qx - qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_XZY_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'XZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qz
    b = qx + qy
    c = qw + qz
    d = qx - qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_XZY_scalar_jit = jit(quat_to_euler_XZY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_XZY_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_XZY_single(q, atol, angles):
    """Euler angles of intrinsic 'XZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_XZY_plan[0], atol)):
        return False
    res = quat_to_euler_XZY_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_YZY(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'YZY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_YZY_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r01 = R_b[1, j]
            r21 = R_b[7, j]
            h = math.sqrt(r01*r01 + r21*r21)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r01/h_t
            s_g_then = r21/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r11)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r11))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r02 = R_b[2, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r20 - r00 * s_g, c_g * r22 + r02 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r11):
                cross_b[5, j] = math.atan2(h, r11)
        for j in range(block):
            r11 = R_b[4, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r11 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_YZY_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'YZY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r01*r01 + r21*r21)
    if (h > 0):
        c_g = -r01/h
        s_g = r21/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r20 - r00*s_g, c_g*r22 + r02*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r11 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r11), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_YZY_scalar_jit = jit(matrix_to_euler_YZY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_YZY_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_YZY_single(R, atol, angles):
    """Euler angles of intrinsic 'YZY' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_YZY_plan[0], atol)):
        return False
    res = matrix_to_euler_YZY_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_YZY(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'YZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_YZY_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qy
            c = qz
            d = qx
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_YZY_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'YZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qy
    c = qz
    d = qx
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_YZY_scalar_jit = jit(quat_to_euler_YZY_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_YZY_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_YZY_single(q, atol, angles):
    """Euler angles of intrinsic 'YZY' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_YZY_plan[0], atol)):
        return False
    res = quat_to_euler_YZY_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_YXZ(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'YXZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_YXZ_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r22 = R_b[8, j]
            h = math.sqrt(r02*r02 + r22*r22)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(-r12, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(-r12, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r01 + r21 * s_g, c_g * r00 - r20 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(-r12, h):
                cross_b[5, j] = math.atan2(-r12, h)
        for j in range(block):
            r12 = R_b[5, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (-r12 > 0)
            g_1_s_then = -1
            g_1_s_else = 1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_YXZ_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'YXZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r01 + r21*s_g, c_g*r00 - r20*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (-r12 > 0):
        g_1_s = -1
    else:
        g_1_s = 1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(-r12, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_YXZ_scalar_jit = jit(matrix_to_euler_YXZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_YXZ_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_YXZ_single(R, atol, angles):
    """Euler angles of intrinsic 'YXZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_YXZ_plan[0], atol)):
        return False
    res = matrix_to_euler_YXZ_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_YXZ(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'YXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_YXZ_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qx
            b = qy + qz
            c = qw + qx
            d = qy - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_YXZ_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'YXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qx
    b = qy + qz
    c = qw + qx
    d = qy - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_YXZ_scalar_jit = jit(quat_to_euler_YXZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_YXZ_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_YXZ_single(q, atol, angles):
    """Euler angles of intrinsic 'YXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_YXZ_plan[0], atol)):
        return False
    res = quat_to_euler_YXZ_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_ZXZ(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZXZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_ZXZ_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = -r12/h_t
            s_g_then = r02/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r22)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r22))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g):
                cross_b[3, j] = math.atan2(-c_g * r01 - r11 * s_g, c_g * r00 + r10 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r22):
                cross_b[5, j] = math.atan2(h, r22)
        for j in range(block):
            r22 = R_b[8, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r22 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_ZXZ_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'ZXZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = -r12/h
        s_g = r02/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(-c_g*r01 - r11*s_g, c_g*r00 + r10*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r22 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r22), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_ZXZ_scalar_jit = jit(matrix_to_euler_ZXZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_ZXZ_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_ZXZ_single(R, atol, angles):
    """Euler angles of intrinsic 'ZXZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_ZXZ_plan[0], atol)):
        return False
    res = matrix_to_euler_ZXZ_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_ZXZ(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_ZXZ_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qz
            c = qx
            d = qy
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_ZXZ_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'ZXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qx
    d = qy
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_ZXZ_scalar_jit = jit(quat_to_euler_ZXZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_ZXZ_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_ZXZ_single(q, atol, angles):
    """Euler angles of intrinsic 'ZXZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_ZXZ_plan[0], atol)):
        return False
    res = quat_to_euler_ZXZ_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_XYZ(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'XYZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_XYZ_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r12 = R_b[5, j]
            r22 = R_b[8, j]
            h = math.sqrt(r12*r12 + r22*r22)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r22/h_t
            s_g_then = -r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(r02, h)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(r02, h))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g):
                cross_b[3, j] = math.atan2(c_g * r10 + r20 * s_g, c_g * r11 + r21 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(r02, h):
                cross_b[5, j] = math.atan2(r02, h)
        for j in range(block):
            r02 = R_b[2, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r02 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_XYZ_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'XYZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r12*r12 + r22*r22)
    if (h > 0):
        c_g = r22/h
        s_g = -r12/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r10 + r20*s_g, c_g*r11 + r21*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r02 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(r02, h), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_XYZ_scalar_jit = jit(matrix_to_euler_XYZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_XYZ_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_XYZ_single(R, atol, angles):
    """Euler angles of intrinsic 'XYZ' (its order), beta in [-pi/2, pi/2], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_XYZ_plan[0], atol)):
        return False
    res = matrix_to_euler_XYZ_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_XYZ(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'XYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_XYZ_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw - qy
            b = -qx + qz
            c = qw + qy
            d = -qx - qz
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/4)*math.pi
            half_b_L_then = 3.0616169978683830e-17
            half_b_S_then = -1
            half_b_H_else = -1/4*math.pi
            half_b_L_else = -3.0616169978683830e-17
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = -ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_XYZ_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'XYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw - qy
    b = -qx + qz
    c = qw + qy
    d = -qx - qz
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/4)*math.pi
        half_b_L = 3.0616169978683830e-17
        half_b_S = -1
    else:
        half_b_H = -1/4*math.pi
        half_b_L = -3.0616169978683830e-17
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (-ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_XYZ_scalar_jit = jit(quat_to_euler_XYZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_XYZ_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_XYZ_single(q, atol, angles):
    """Euler angles of intrinsic 'XYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_XYZ_plan[0], atol)):
        return False
    res = quat_to_euler_XYZ_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def matrix_to_euler_ZYZ(R, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZYZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_matrix_ZYZ_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((6, BLOCK + 8))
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
            r02 = R_b[2, j]
            r12 = R_b[5, j]
            h = math.sqrt(r02*r02 + r12*r12)
            cross_b[0, j] = h
            _c1 = (h > 0)
            h_t = h if _c1 else 1
            c_g_then = r02/h_t
            s_g_then = r12/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = c_g_then if _c1 else c_g_else
            cross_b[1, j] = c_g
            s_g = s_g_then if _c1 else s_g_else
            cross_b[2, j] = s_g
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            a_0 = _trig.atan2_reduced(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g)
            cross_b[3, j] = a_0
            g_0 = _trig.atan2_reduced(s_g, c_g)
            cross_b[4, j] = g_0
            _f3 = _trig.atan2_reduced(h, r22)
            cross_b[5, j] = _f3
        n_redo = 0
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g) & _trig.atan2_in_range(s_g, c_g) & _trig.atan2_in_range(h, r22))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r22 = R_b[8, j]
            h = cross_b[0, j]
            c_g = cross_b[1, j]
            s_g = cross_b[2, j]
            if not _trig.atan2_in_range(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g):
                cross_b[3, j] = math.atan2(c_g * r10 - r00 * s_g, c_g * r11 - r01 * s_g)
            if not _trig.atan2_in_range(s_g, c_g):
                cross_b[4, j] = math.atan2(s_g, c_g)
            if not _trig.atan2_in_range(h, r22):
                cross_b[5, j] = math.atan2(h, r22)
        for j in range(block):
            r22 = R_b[8, j]
            h = cross_b[0, j]
            a_0 = cross_b[3, j]
            g_0 = cross_b[4, j]
            _f3 = cross_b[5, j]
            _c2 = (r22 > 0)
            g_1_s_then = 1
            g_1_s_else = -1
            g_1_s = g_1_s_then if _c2 else g_1_s_else
            _c3 = (h > 0)
            a_1_then = a_0
            g_1_then = g_0
            a_1_else = 0
            g_1_else = a_0*g_1_s
            a_1 = a_1_then if _c3 else a_1_else
            g_1 = g_1_then if _c3 else g_1_else
            angles_b[0, j] = g_1
            angles_b[1, j] = _f3
            angles_b[2, j] = a_1
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def matrix_to_euler_ZYZ_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Euler angles of intrinsic 'ZYZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r02*r02 + r12*r12)
    if (h > 0):
        c_g = r02/h
        s_g = r12/h
    else:
        c_g = 1
        s_g = 0
    a_0 = _trig.atan2(c_g*r10 - r00*s_g, c_g*r11 - r01*s_g)
    g_0 = _trig.atan2(s_g, c_g)
    if (r22 > 0):
        g_1_s = 1
    else:
        g_1_s = -1
    if (h > 0):
        a_1 = a_0
        g_1 = g_0
    else:
        a_1 = 0
        g_1 = a_0*g_1_s
    return (g_1, _trig.atan2(h, r22), a_1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_ZYZ_scalar_jit = jit(matrix_to_euler_ZYZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_ZYZ_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_ZYZ_single(R, atol, angles):
    """Euler angles of intrinsic 'ZYZ' (its order), beta in [0, pi], the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_ZYZ_plan[0], atol)):
        return False
    res = matrix_to_euler_ZYZ_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True



@jit
def quat_to_euler_ZYZ(q, angles, atol=ATOL):
    """Euler angles of intrinsic 'ZYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler_seq.from_quat_ZYZ_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    angles_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((12, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            a = qw
            b = qz
            c = qy
            d = -qx
            s_ab = a*a + b*b
            cross_b[0, j] = s_ab
            s_cd = c*c + d*d
            cross_b[1, j] = s_cd
            _c1 = (s_cd > s_ab)
            lo_b_then = s_ab
            hi_b_then = s_cd
            lo_b_else = s_cd
            hi_b_else = s_ab
            lo_b = lo_b_then if _c1 else lo_b_else
            hi_b = hi_b_then if _c1 else hi_b_else
            r_b = math.sqrt(lo_b/hi_b)
            cross_b[2, j] = r_b
            _c3 = (s_cd > 0)
            _1 = a*c
            _2 = b*d
            _3 = a*d
            x_a_then = _1 + _2
            y_a_then = -_3 + b*c
            x_g_then = _1 - _2
            y_g_then = _3 + b*c
            x_a_else = 1
            y_a_else = 0
            x_g_else = a*a - b*b
            y_g_else = 2*a*b
            x_a = x_a_then if _c3 else x_a_else
            y_a = y_a_then if _c3 else y_a_else
            x_g = x_g_then if _c3 else x_g_else
            y_g = y_g_then if _c3 else y_g_else
            _c4 = (s_ab > 0)
            x_a1_then = x_a
            y_a1_then = y_a
            x_g1_then = x_g
            y_g1_then = y_g
            x_a1_else = 1
            y_a1_else = 0
            x_g1_else = c*c - d*d
            y_g1_else = 2*c*d
            x_a1 = x_a1_then if _c4 else x_a1_else
            cross_b[4, j] = x_a1
            y_a1 = y_a1_then if _c4 else y_a1_else
            cross_b[5, j] = y_a1
            x_g1 = x_g1_then if _c4 else x_g1_else
            cross_b[6, j] = x_g1
            y_g1 = y_g1_then if _c4 else y_g1_else
            cross_b[7, j] = y_g1
            _c5 = (abs(y_a1) > abs(x_a1))
            al_lo_then = abs(x_a1)
            al_hi_then = abs(y_a1)
            al_lo_else = abs(y_a1)
            al_hi_else = abs(x_a1)
            al_lo = al_lo_then if _c5 else al_lo_else
            al_hi = al_hi_then if _c5 else al_hi_else
            _c6 = (al_hi > 0)
            al_hi_t = al_hi if _c6 else 1
            al_r_then = al_lo/al_hi_t
            al_r_else = 0
            al_r = al_r_then if _c6 else al_r_else
            cross_b[8, j] = al_r
            _c9 = (abs(y_g1) > abs(x_g1))
            ga_lo_then = abs(x_g1)
            ga_hi_then = abs(y_g1)
            ga_lo_else = abs(y_g1)
            ga_hi_else = abs(x_g1)
            ga_lo = ga_lo_then if _c9 else ga_lo_else
            ga_hi = ga_hi_then if _c9 else ga_hi_else
            _c10 = (ga_hi > 0)
            ga_hi_t = ga_hi if _c10 else 1
            ga_r_then = ga_lo/ga_hi_t
            ga_r_else = 0
            ga_r = ga_r_then if _c10 else ga_r_else
            cross_b[10, j] = ga_r
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            t_b = _trig.atan2_reduced(r_b, 1.0)
            cross_b[3, j] = t_b
            al_t = _trig.atan2_reduced(al_r, 1.0)
            cross_b[9, j] = al_t
            ga_t = _trig.atan2_reduced(ga_r, 1.0)
            cross_b[11, j] = ga_t
        n_redo = 0
        for j in range(block):
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(r_b, 1.0) & _trig.atan2_in_range(al_r, 1.0) & _trig.atan2_in_range(ga_r, 1.0))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            r_b = cross_b[2, j]
            al_r = cross_b[8, j]
            ga_r = cross_b[10, j]
            if not _trig.atan2_in_range(r_b, 1.0):
                cross_b[3, j] = math.atan(r_b)
            if not _trig.atan2_in_range(al_r, 1.0):
                cross_b[9, j] = math.atan(al_r)
            if not _trig.atan2_in_range(ga_r, 1.0):
                cross_b[11, j] = math.atan(ga_r)
        for j in range(block):
            s_ab = cross_b[0, j]
            s_cd = cross_b[1, j]
            t_b = cross_b[3, j]
            x_a1 = cross_b[4, j]
            y_a1 = cross_b[5, j]
            x_g1 = cross_b[6, j]
            y_g1 = cross_b[7, j]
            al_t = cross_b[9, j]
            ga_t = cross_b[11, j]
            _c2 = (s_cd > s_ab)
            half_b_H_then = (1/2)*math.pi
            half_b_L_then = 6.1232339957367660e-17
            half_b_S_then = -1
            half_b_H_else = 0
            half_b_L_else = 0
            half_b_S_else = 1
            half_b_H = half_b_H_then if _c2 else half_b_H_else
            half_b_L = half_b_L_then if _c2 else half_b_L_else
            half_b_S = half_b_S_then if _c2 else half_b_S_else
            half_b_v = half_b_L + half_b_S*t_b
            half_b = half_b_H + half_b_v
            beta = 2*half_b
            _c7 = (abs(y_a1) > abs(x_a1))
            al_th_H0_then = (1/2)*math.pi
            al_th_L0_then = 6.1232339957367660e-17
            al_th_S0_then = -1
            al_th_H0_else = 0
            al_th_L0_else = 0
            al_th_S0_else = 1
            al_th_H0 = al_th_H0_then if _c7 else al_th_H0_else
            al_th_L0 = al_th_L0_then if _c7 else al_th_L0_else
            al_th_S0 = al_th_S0_then if _c7 else al_th_S0_else
            _c8 = (x_a1 < 0)
            al_th_H_then = math.pi - al_th_H0
            al_th_L_then = 1.2246467991473532e-16 - al_th_L0
            al_th_S_then = -al_th_S0
            al_th_H_else = al_th_H0
            al_th_L_else = al_th_L0
            al_th_S_else = al_th_S0
            al_th_H = al_th_H_then if _c8 else al_th_H_else
            al_th_L = al_th_L_then if _c8 else al_th_L_else
            al_th_S = al_th_S_then if _c8 else al_th_S_else
            al_th_v = al_t*al_th_S + al_th_L
            al_th = al_th_H + al_th_v
            al = al_th*math.copysign(1.0, y_a1)
            _c11 = (abs(y_g1) > abs(x_g1))
            ga_th_H0_then = (1/2)*math.pi
            ga_th_L0_then = 6.1232339957367660e-17
            ga_th_S0_then = -1
            ga_th_H0_else = 0
            ga_th_L0_else = 0
            ga_th_S0_else = 1
            ga_th_H0 = ga_th_H0_then if _c11 else ga_th_H0_else
            ga_th_L0 = ga_th_L0_then if _c11 else ga_th_L0_else
            ga_th_S0 = ga_th_S0_then if _c11 else ga_th_S0_else
            _c12 = (x_g1 < 0)
            ga_th_H_then = math.pi - ga_th_H0
            ga_th_L_then = 1.2246467991473532e-16 - ga_th_L0
            ga_th_S_then = -ga_th_S0
            ga_th_H_else = ga_th_H0
            ga_th_L_else = ga_th_L0
            ga_th_S_else = ga_th_S0
            ga_th_H = ga_th_H_then if _c12 else ga_th_H_else
            ga_th_L = ga_th_L_then if _c12 else ga_th_L_else
            ga_th_S = ga_th_S_then if _c12 else ga_th_S_else
            ga_th_v = ga_t*ga_th_S + ga_th_L
            ga_th = ga_th_H + ga_th_v
            ga = ga_th*math.copysign(1.0, y_g1)
            angles_b[0, j] = ga
            angles_b[1, j] = beta
            angles_b[2, j] = al
        for j in range(block):
            i = lo + j
            for col in range(3):
                angles[i, col] = angles_b[col, j]
    return bad


def quat_to_euler_ZYZ_scalar(qw, qx, qy, qz):
    """Euler angles of intrinsic 'ZYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock. Single-input path (floats in, one tuple of floats per output)."""
    a = qw
    b = qz
    c = qy
    d = -qx
    s_ab = a*a + b*b
    s_cd = c*c + d*d
    if (s_cd > s_ab):
        lo_b = s_ab
        hi_b = s_cd
    else:
        lo_b = s_cd
        hi_b = s_ab
    r_b = math.sqrt(lo_b/hi_b)
    t_b = _trig.atan(r_b)
    if (s_cd > s_ab):
        half_b_H = (1/2)*math.pi
        half_b_L = 6.1232339957367660e-17
        half_b_S = -1
    else:
        half_b_H = 0
        half_b_L = 0
        half_b_S = 1
    half_b_v = half_b_L + half_b_S*t_b
    half_b = half_b_H + half_b_v
    beta = 2*half_b
    if (s_cd > 0):
        _1 = a*c
        _2 = b*d
        _3 = a*d
        x_a = _1 + _2
        y_a = -_3 + b*c
        x_g = _1 - _2
        y_g = _3 + b*c
    else:
        x_a = 1
        y_a = 0
        x_g = a*a - b*b
        y_g = 2*a*b
    if (s_ab > 0):
        x_a1 = x_a
        y_a1 = y_a
        x_g1 = x_g
        y_g1 = y_g
    else:
        x_a1 = 1
        y_a1 = 0
        x_g1 = c*c - d*d
        y_g1 = 2*c*d
    if (abs(y_a1) > abs(x_a1)):
        al_lo = abs(x_a1)
        al_hi = abs(y_a1)
    else:
        al_lo = abs(y_a1)
        al_hi = abs(x_a1)
    if (al_hi > 0):
        al_r = al_lo/al_hi
    else:
        al_r = 0
    al_t = _trig.atan(al_r)
    if (abs(y_a1) > abs(x_a1)):
        al_th_H0 = (1/2)*math.pi
        al_th_L0 = 6.1232339957367660e-17
        al_th_S0 = -1
    else:
        al_th_H0 = 0
        al_th_L0 = 0
        al_th_S0 = 1
    if (x_a1 < 0):
        al_th_H = math.pi - al_th_H0
        al_th_L = 1.2246467991473532e-16 - al_th_L0
        al_th_S = -al_th_S0
    else:
        al_th_H = al_th_H0
        al_th_L = al_th_L0
        al_th_S = al_th_S0
    al_th_v = al_t*al_th_S + al_th_L
    al_th = al_th_H + al_th_v
    al = al_th*math.copysign(1.0, y_a1)
    if (abs(y_g1) > abs(x_g1)):
        ga_lo = abs(x_g1)
        ga_hi = abs(y_g1)
    else:
        ga_lo = abs(y_g1)
        ga_hi = abs(x_g1)
    if (ga_hi > 0):
        ga_r = ga_lo/ga_hi
    else:
        ga_r = 0
    ga_t = _trig.atan(ga_r)
    if (abs(y_g1) > abs(x_g1)):
        ga_th_H0 = (1/2)*math.pi
        ga_th_L0 = 6.1232339957367660e-17
        ga_th_S0 = -1
    else:
        ga_th_H0 = 0
        ga_th_L0 = 0
        ga_th_S0 = 1
    if (x_g1 < 0):
        ga_th_H = math.pi - ga_th_H0
        ga_th_L = 1.2246467991473532e-16 - ga_th_L0
        ga_th_S = -ga_th_S0
    else:
        ga_th_H = ga_th_H0
        ga_th_L = ga_th_L0
        ga_th_S = ga_th_S0
    ga_th_v = ga_t*ga_th_S + ga_th_L
    ga_th = ga_th_H + ga_th_v
    ga = ga_th*math.copysign(1.0, y_g1)
    return (ga, beta, al),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_euler_ZYZ_scalar_jit = jit(quat_to_euler_ZYZ_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_euler_ZYZ_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_euler_ZYZ_single(q, atol, angles):
    """Euler angles of intrinsic 'ZYZ' (its order) straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_euler_ZYZ_plan[0], atol)):
        return False
    res = quat_to_euler_ZYZ_scalar_jit(q[0], q[1], q[2], q[3])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True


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
    'matrix_to_euler_XYX': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_XYX': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_ZYX': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_ZYX': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_XZX': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_XZX': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_YZX': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_YZX': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_YXY': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_YXY': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_ZXY': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_ZXY': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_XZY': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_XZY': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_YZY': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_YZY': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_YXZ': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_YXZ': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_ZXZ': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_ZXZ': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_XYZ': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_XYZ': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
    'matrix_to_euler_ZYZ': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
    'quat_to_euler_ZYZ': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('angles', (3,)),)),
}
