# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/euler.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): eb1ba1924715641f3bbd55ab40ec7369bb8a5cbbb9b393e24cf36c27819d2ded
# sha256 of this file without this line: 854061e2189d067aa9732e8c8bfcee7487869b0dd3e5559aa9948be36a57cfff
"""Generated kernels: rot_x, rot_y, rot_z, euler_to_matrix, matrix_to_euler."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, Signature, screen_one, screen_value
from .so3 import rotation_residual_scalar_jit

BLOCK = 512


@jit
def rot_x(angle, R, atol=ATOL):
    """The elementary rotation Rx(a) about X.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angle: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler.rot_x_kernel``.
    """
    rows = angle.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((2, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            bad += not ((abs(angle[i]) < 1e+150))
        for j in range(block):
            R_b[0, j] = 1
            R_b[1, j] = 0
            R_b[2, j] = 0
            R_b[3, j] = 0
            R_b[6, j] = 0
        for j in range(block):
            i = lo + j
            a = angle[i]
            _2, _1 = _trig.sincos_reduced(a)
            cross_b[0, j] = _1
            cross_b[1, j] = _2
        n_redo = 0
        for j in range(block):
            i = lo + j
            a = angle[i]
            redo_b[n_redo] = j
            n_redo += not ((abs(a) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            i = lo + j
            a = angle[i]
            if not (abs(a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(a)
                cross_b[0, j] = math.cos(a)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            R_b[4, j] = _1
            R_b[5, j] = -_2
            R_b[7, j] = _2
            R_b[8, j] = _1
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def rot_x_scalar(a):
    """The elementary rotation Rx(a) about X. Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(a)
    _2 = _trig.sin(a)
    return (1, 0, 0, 0, _1, -_2, 0, _2, _1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
rot_x_scalar_jit = jit(rot_x_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_rot_x_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def rot_x_single(angle, atol, R):
    """The elementary rotation Rx(a) about X.

    Single-input path, compiled. Inputs angle (float), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_value(angle, _rot_x_plan[0], atol)):
        return False
    res = rot_x_scalar_jit(angle)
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
def rot_y(angle, R, atol=ATOL):
    """The elementary rotation Ry(a) about Y.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angle: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler.rot_y_kernel``.
    """
    rows = angle.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((2, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            bad += not ((abs(angle[i]) < 1e+150))
        for j in range(block):
            R_b[1, j] = 0
            R_b[3, j] = 0
            R_b[4, j] = 1
            R_b[5, j] = 0
            R_b[7, j] = 0
        for j in range(block):
            i = lo + j
            a = angle[i]
            _2, _1 = _trig.sincos_reduced(a)
            cross_b[0, j] = _1
            cross_b[1, j] = _2
        n_redo = 0
        for j in range(block):
            i = lo + j
            a = angle[i]
            redo_b[n_redo] = j
            n_redo += not ((abs(a) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            i = lo + j
            a = angle[i]
            if not (abs(a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(a)
                cross_b[0, j] = math.cos(a)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            R_b[0, j] = _1
            R_b[2, j] = _2
            R_b[6, j] = -_2
            R_b[8, j] = _1
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def rot_y_scalar(a):
    """The elementary rotation Ry(a) about Y. Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(a)
    _2 = _trig.sin(a)
    return (_1, 0, _2, 0, 1, 0, -_2, 0, _1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
rot_y_scalar_jit = jit(rot_y_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_rot_y_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def rot_y_single(angle, atol, R):
    """The elementary rotation Ry(a) about Y.

    Single-input path, compiled. Inputs angle (float), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_value(angle, _rot_y_plan[0], atol)):
        return False
    res = rot_y_scalar_jit(angle)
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
def rot_z(angle, R, atol=ATOL):
    """The elementary rotation Rz(a) about Z.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angle: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler.rot_z_kernel``.
    """
    rows = angle.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    cross_b = np.empty((2, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            bad += not ((abs(angle[i]) < 1e+150))
        for j in range(block):
            R_b[2, j] = 0
            R_b[5, j] = 0
            R_b[6, j] = 0
            R_b[7, j] = 0
            R_b[8, j] = 1
        for j in range(block):
            i = lo + j
            a = angle[i]
            _2, _1 = _trig.sincos_reduced(a)
            cross_b[0, j] = _1
            cross_b[1, j] = _2
        n_redo = 0
        for j in range(block):
            i = lo + j
            a = angle[i]
            redo_b[n_redo] = j
            n_redo += not ((abs(a) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            i = lo + j
            a = angle[i]
            if not (abs(a) <= _trig.LIMIT):
                cross_b[1, j] = math.sin(a)
                cross_b[0, j] = math.cos(a)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            R_b[0, j] = _1
            R_b[1, j] = -_2
            R_b[3, j] = _2
            R_b[4, j] = _1
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def rot_z_scalar(a):
    """The elementary rotation Rz(a) about Z. Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(a)
    _2 = _trig.sin(a)
    return (_1, -_2, 0, _2, _1, 0, 0, 0, 1),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
rot_z_scalar_jit = jit(rot_z_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_rot_z_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def rot_z_single(angle, atol, R):
    """The elementary rotation Rz(a) about Z.

    Single-input path, compiled. Inputs angle (float), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_value(angle, _rot_z_plan[0], atol)):
        return False
    res = rot_z_scalar_jit(angle)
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
def euler_to_matrix(angles, R, atol=ATOL):
    """R = Rz(gamma) Ry(beta) Rx(alpha).

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (angles: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler.to_matrix_kernel``.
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
            _5, _1 = _trig.sincos_reduced(beta)
            cross_b[0, j] = _1
            _3, _2 = _trig.sincos_reduced(gamma)
            cross_b[1, j] = _2
            cross_b[2, j] = _3
            _6, _4 = _trig.sincos_reduced(alpha)
            cross_b[3, j] = _4
            cross_b[4, j] = _5
            cross_b[5, j] = _6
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
                cross_b[2, j] = math.sin(gamma)
                cross_b[1, j] = math.cos(gamma)
            if not (abs(alpha) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(alpha)
                cross_b[3, j] = math.cos(alpha)
        for j in range(block):
            _1 = cross_b[0, j]
            _2 = cross_b[1, j]
            _3 = cross_b[2, j]
            _4 = cross_b[3, j]
            _5 = cross_b[4, j]
            _6 = cross_b[5, j]
            _7 = _2*_6
            _8 = _3*_6
            _9 = _2*_4
            R_b[0, j] = _1*_2
            R_b[1, j] = -_3*_4 + _5*_7
            R_b[2, j] = _5*_9 + _8
            R_b[3, j] = _1*_3
            R_b[4, j] = _5*_8 + _9
            R_b[5, j] = _3*_4*_5 - _7
            R_b[6, j] = -_5
            R_b[7, j] = _1*_6
            R_b[8, j] = _1*_4
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def euler_to_matrix_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Ry(beta) Rx(alpha). Single-input path (floats in, one tuple of floats per output)."""
    _1 = _trig.cos(beta)
    _2 = _trig.cos(gamma)
    _3 = _trig.sin(gamma)
    _4 = _trig.cos(alpha)
    _5 = _trig.sin(beta)
    _6 = _trig.sin(alpha)
    _7 = _2*_6
    _8 = _3*_6
    _9 = _2*_4
    return (_1*_2, -_3*_4 + _5*_7, _5*_9 + _8, _1*_3, _5*_8 + _9, _3*_4*_5 - _7, -_5, _1*_6, _1*_4),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
euler_to_matrix_scalar_jit = jit(euler_to_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_euler_to_matrix_plan = ((np.array([0], np.int64), np.array([1e+150], np.float64)),)


@jit
def euler_to_matrix_single(angles, atol, R):
    """R = Rz(gamma) Ry(beta) Rx(alpha).

    Single-input path, compiled. Inputs angles (3,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(angles, 3, _euler_to_matrix_plan[0], atol)):
        return False
    res = euler_to_matrix_scalar_jit(angles[0], angles[1], angles[2])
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
def matrix_to_euler(R, angles, atol=ATOL):
    """(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2].

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.euler.from_matrix_kernel``.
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
            _f1 = _trig.atan2_reduced(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g)
            cross_b[3, j] = _f1
            _f2 = _trig.atan2_reduced(-r20, h)
            cross_b[4, j] = _f2
            _f3 = _trig.atan2_reduced(s_g, c_g)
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
            n_redo += not (_trig.atan2_in_range(-c_g * r12 + r02 * s_g, c_g * r11 - r01 * s_g) & _trig.atan2_in_range(-r20, h) & _trig.atan2_in_range(s_g, c_g))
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
            if not _trig.atan2_in_range(-r20, h):
                cross_b[4, j] = math.atan2(-r20, h)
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


def matrix_to_euler_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2]. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00*r00 + r10*r10)
    if (h > 0):
        c_g = r00/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    return (_trig.atan2(-c_g*r12 + r02*s_g, c_g*r11 - r01*s_g), _trig.atan2(-r20, h), _trig.atan2(s_g, c_g)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_euler_scalar_jit = jit(matrix_to_euler_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_euler_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_euler_single(R, atol, angles):
    """(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2].

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs angles (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_euler_plan[0], atol)):
        return False
    res = matrix_to_euler_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    angles[0] = res[0][0]
    angles[1] = res[0][1]
    angles[2] = res[0][2]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'rot_x': Signature(inputs=(Arg(name='angle', shape=(), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'rot_y': Signature(inputs=(Arg(name='angle', shape=(), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'rot_z': Signature(inputs=(Arg(name='angle', shape=(), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'euler_to_matrix': Signature(inputs=(Arg(name='angles', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('R', (3, 3)),)),
    'matrix_to_euler': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('angles', (3,)),)),
}
