# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/axis_angle.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): ed90eeeb172e10eaff20cafe1b734c4a200eefce96444f15cb9cbf243f86f721
# sha256 of this file without this line: 90f29775b9c9f3e6ce35ce74103bafd5d6d8c2a787c52d375eb558b429922cc1
"""Generated kernels: axis_angle_to_matrix, matrix_to_axis_angle."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, NonZero, Signature, screen_one, screen_value
from .so3 import rotation_residual_scalar_jit

BLOCK = 512


@jit
def axis_angle_to_matrix(axis, angle, R, atol=ATOL):
    """R(q) of the unit quaternion q = (cos(t/2), sin(t/2) v), v = axis/|axis|.

    Batch path. Inputs axis (n, 3), angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (axis: Finite, NonZero; angle: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.axis_angle.to_matrix_kernel``.
    """
    rows = axis.shape[0]
    bad = 0
    axis_b = np.empty((3, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((2, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                axis_b[col, j] = axis[i, col]
        for j in range(block):
            i = lo + j
            bad += not ((abs(axis_b[0, j]) < math.inf) & (abs(axis_b[1, j]) < math.inf) & (abs(axis_b[2, j]) < math.inf) & ((axis_b[0, j] != 0) | (axis_b[1, j] != 0) | (axis_b[2, j] != 0)) & (abs(angle[i]) < 1e+150))
        for j in range(block):
            i = lo + j
            t = angle[i]
            sh, ch = _trig.sincos_reduced(1 / 2 * t)
            cross_b[0, j] = sh
            cross_b[1, j] = ch
        n_redo = 0
        for j in range(block):
            i = lo + j
            t = angle[i]
            redo_b[n_redo] = j
            n_redo += not ((abs(1 / 2 * t) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            i = lo + j
            t = angle[i]
            if not (abs(1 / 2 * t) <= _trig.LIMIT):
                cross_b[0, j] = math.sin(1 / 2 * t)
                cross_b[1, j] = math.cos(1 / 2 * t)
        for j in range(block):
            u0 = axis_b[0, j]
            u1 = axis_b[1, j]
            u2 = axis_b[2, j]
            sh = cross_b[0, j]
            ch = cross_b[1, j]
            m = max(max(abs(u0), abs(u1)), abs(u2))
            uh0 = u0/m
            uh1 = u1/m
            uh2 = u2/m
            n = math.sqrt(uh0*uh0 + uh1*uh1 + uh2*uh2)
            g = sh/n
            x0 = g*uh0
            x1 = g*uh1
            x2 = g*uh2
            xx0 = x0*x0
            xx1 = x1*x1
            xx2 = x2*x2
            cc = ch*ch
            d0_1 = xx0 - xx1
            d0_2 = d0_1 - xx2
            d0_3 = cc + d0_2
            d1_1 = xx1 - xx2
            d1_2 = d1_1 - xx0
            d1_3 = cc + d1_2
            d2_1 = -xx0 + xx2
            d2_2 = d2_1 - xx1
            d2_3 = cc + d2_2
            _1 = 2*ch
            _2 = _1*x2
            _3 = _1*x1
            _4 = 2*x0
            _5 = _1*x0
            R_b[0, j] = d0_3
            R_b[1, j] = -_2 + 2*x0*x1
            R_b[2, j] = _3 + _4*x2
            R_b[3, j] = _2 + _4*x1
            R_b[4, j] = d1_3
            R_b[5, j] = -_5 + 2*x1*x2
            R_b[6, j] = -_3 + 2*x0*x2
            R_b[7, j] = _5 + 2*x1*x2
            R_b[8, j] = d2_3
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def axis_angle_to_matrix_scalar(u0, u1, u2, t):
    """R(q) of the unit quaternion q = (cos(t/2), sin(t/2) v), v = axis/|axis|. Single-input path (floats in, one tuple of floats per output)."""
    m = max(max(abs(u0), abs(u1)), abs(u2))
    uh0 = u0/m
    uh1 = u1/m
    uh2 = u2/m
    n = math.sqrt(uh0*uh0 + uh1*uh1 + uh2*uh2)
    sh = _trig.sin((1/2)*t)
    ch = _trig.cos((1/2)*t)
    g = sh/n
    x0 = g*uh0
    x1 = g*uh1
    x2 = g*uh2
    xx0 = x0*x0
    xx1 = x1*x1
    xx2 = x2*x2
    cc = ch*ch
    d0_1 = xx0 - xx1
    d0_2 = d0_1 - xx2
    d0_3 = cc + d0_2
    d1_1 = xx1 - xx2
    d1_2 = d1_1 - xx0
    d1_3 = cc + d1_2
    d2_1 = -xx0 + xx2
    d2_2 = d2_1 - xx1
    d2_3 = cc + d2_2
    _1 = 2*ch
    _2 = _1*x2
    _3 = _1*x1
    _4 = 2*x0
    _5 = _1*x0
    return (d0_3, -_2 + 2*x0*x1, _3 + _4*x2, _2 + _4*x1, d1_3, -_5 + 2*x1*x2, -_3 + 2*x0*x2, _5 + 2*x1*x2, d2_3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
axis_angle_to_matrix_scalar_jit = jit(axis_angle_to_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_axis_angle_to_matrix_plan = ((np.array([0, 1], np.int64), np.array([math.inf, 0.0], np.float64)), (np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def axis_angle_to_matrix_single(axis, angle, atol, R):
    """R(q) of the unit quaternion q = (cos(t/2), sin(t/2) v), v = axis/|axis|.

    Single-input path, compiled. Inputs axis (3,), angle (float), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(axis, 3, _axis_angle_to_matrix_plan[0], atol) and screen_value(angle, _axis_angle_to_matrix_plan[1], atol)):
        return False
    res = axis_angle_to_matrix_scalar_jit(axis[0], axis[1], axis[2], angle)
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
def matrix_to_axis_angle(R, axis, angle, atol=ATOL):
    """Unit axis from vee(R - R^T) (from the symmetric part near pi) and t = atan2(|vee|/2, (tr R - 1)/2).

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs axis (n, 3), angle (n,), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.axis_angle.from_matrix_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    axis_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((3, BLOCK + 8))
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
            a1 = (1/2)*r02 - 1/2*r20
            a2 = -1/2*r01 + (1/2)*r10
            c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
            cross_b[0, j] = c
            m = max(max(abs(a0), abs(a1)), abs(a2))
            _c1 = (m > 0)
            m_t = m if _c1 else 1
            a0_t = a0 if _c1 else 1
            _2 = a0_t/m_t
            _3 = a1/m_t
            _4 = a2/m_t
            _5 = math.sqrt(_2*_2 + _3*_3 + _4*_4)
            e0_then = _2/_5
            e1_then = _3/_5
            e2_then = _4/_5
            s_then = _5*m_t
            e0_else = 1
            e1_else = 0
            e2_else = 0
            s_else = 0
            e0 = e0_then if _c1 else e0_else
            e1 = e1_then if _c1 else e1_else
            e2 = e2_then if _c1 else e2_else
            s = s_then if _c1 else s_else
            cross_b[1, j] = s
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
            _7 = math.copysign(1.0, p_a)/p_norm_t
            v0_then = _7*p0
            v1_then = _7*p1
            v2_then = _7*p2
            v0_else = e0
            v1_else = e1
            v2_else = e2
            v0 = v0_then if _c3 else v0_else
            v1 = v1_then if _c3 else v1_else
            v2 = v2_then if _c3 else v2_else
            axis_b[0, j] = v0
            axis_b[1, j] = v1
            axis_b[2, j] = v2
        for j in range(block):
            c = cross_b[0, j]
            s = cross_b[1, j]
            theta_ = _trig.atan2_reduced(s, c)
            cross_b[2, j] = theta_
        n_redo = 0
        for j in range(block):
            c = cross_b[0, j]
            s = cross_b[1, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(s, c))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            c = cross_b[0, j]
            s = cross_b[1, j]
            if not _trig.atan2_in_range(s, c):
                cross_b[2, j] = math.atan2(s, c)
        for j in range(block):
            i = lo + j
            theta_ = cross_b[2, j]
            angle[i] = theta_
        for j in range(block):
            i = lo + j
            for col in range(3):
                axis[i, col] = axis_b[col, j]
    return bad


def matrix_to_axis_angle_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Unit axis from vee(R - R^T) (from the symmetric part near pi) and t = atan2(|vee|/2, (tr R - 1)/2). Single-input path (floats in, one tuple of floats per output)."""
    a0 = -1/2*r12 + (1/2)*r21
    a1 = (1/2)*r02 - 1/2*r20
    a2 = -1/2*r01 + (1/2)*r10
    c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
    m = max(max(abs(a0), abs(a1)), abs(a2))
    if (m > 0):
        _2 = a0/m
        _3 = a1/m
        _4 = a2/m
        _5 = math.sqrt(_2*_2 + _3*_3 + _4*_4)
        e0 = _2/_5
        e1 = _3/_5
        e2 = _4/_5
        s = _5*m
    else:
        e0 = 1
        e1 = 0
        e2 = 0
        s = 0
    theta_ = _trig.atan2(s, c)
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
        _7 = math.copysign(1.0, p_a)/p_norm
        v0 = _7*p0
        v1 = _7*p1
        v2 = _7*p2
    else:
        v0 = e0
        v1 = e1
        v2 = e2
    return (v0, v1, v2), (theta_,)


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_axis_angle_scalar_jit = jit(matrix_to_axis_angle_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_axis_angle_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_axis_angle_single(R, atol, axis, angle):
    """Unit axis from vee(R - R^T) (from the symmetric part near pi) and t = atan2(|vee|/2, (tr R - 1)/2).

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs axis (3,), angle (), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_axis_angle_plan[0], atol)):
        return False
    res = matrix_to_axis_angle_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    axis[0] = res[0][0]
    axis[1] = res[0][1]
    axis[2] = res[0][2]
    angle[()] = res[1][0]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'axis_angle_to_matrix': Signature(inputs=(Arg(name='axis', shape=(3,), rules=(Finite(), NonZero())), Arg(name='angle', shape=(), rules=(Finite(1e+150),))), outputs=(('R', (3, 3)),)),
    'matrix_to_axis_angle': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('axis', (3,)), ('angle', ()))),
}
