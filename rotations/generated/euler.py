# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/euler.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 43682c8efc3ba9f47819fa3ccaffb465c2b4c639c4c4961be5ad7ac6941f0eda
"""Generated kernels: rot_x, rot_y, rot_z, euler_to_matrix, matrix_to_euler."""
import math

import numpy as np

BLOCK = 8192

_F0p0 = np.array(0.0)
_F1p0 = np.array(1.0)


def rot_x(angle, R):
    """The elementary rotation Rx(a) about X.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler.rot_x``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, angle.shape[0], BLOCK):
            hi = lo + BLOCK
            a = angle[lo:hi]
            _1 = np.cos(a)
            _2 = np.sin(a)
            np.negative(_2, out=R[lo:hi, 5])
            R[lo:hi, 0] = 1
            R[lo:hi, 1] = 0
            R[lo:hi, 2] = 0
            R[lo:hi, 3] = 0
            R[lo:hi, 4] = _1
            R[lo:hi, 6] = 0
            R[lo:hi, 7] = _2
            R[lo:hi, 8] = _1


def rot_x_scalar(a):
    """The elementary rotation Rx(a) about X. Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(a)
    _2 = math.sin(a)
    return (1, 0, 0, 0, _1, -_2, 0, _2, _1),



def rot_y(angle, R):
    """The elementary rotation Ry(a) about Y.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler.rot_y``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, angle.shape[0], BLOCK):
            hi = lo + BLOCK
            a = angle[lo:hi]
            _1 = np.cos(a)
            _2 = np.sin(a)
            np.negative(_2, out=R[lo:hi, 6])
            R[lo:hi, 0] = _1
            R[lo:hi, 1] = 0
            R[lo:hi, 2] = _2
            R[lo:hi, 3] = 0
            R[lo:hi, 4] = 1
            R[lo:hi, 5] = 0
            R[lo:hi, 7] = 0
            R[lo:hi, 8] = _1


def rot_y_scalar(a):
    """The elementary rotation Ry(a) about Y. Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(a)
    _2 = math.sin(a)
    return (_1, 0, _2, 0, 1, 0, -_2, 0, _1),



def rot_z(angle, R):
    """The elementary rotation Rz(a) about Z.

    Batch path. Inputs angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler.rot_z``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, angle.shape[0], BLOCK):
            hi = lo + BLOCK
            a = angle[lo:hi]
            _1 = np.cos(a)
            _2 = np.sin(a)
            np.negative(_2, out=R[lo:hi, 1])
            R[lo:hi, 0] = _1
            R[lo:hi, 2] = 0
            R[lo:hi, 3] = _2
            R[lo:hi, 4] = _1
            R[lo:hi, 5] = 0
            R[lo:hi, 6] = 0
            R[lo:hi, 7] = 0
            R[lo:hi, 8] = 1


def rot_z_scalar(a):
    """The elementary rotation Rz(a) about Z. Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(a)
    _2 = math.sin(a)
    return (_1, -_2, 0, _2, _1, 0, 0, 0, 1),



def euler_to_matrix(angles, R):
    """R = Rz(gamma) Ry(beta) Rx(alpha).

    Batch path. Inputs angles (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.euler.to_matrix_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, angles.shape[0], BLOCK):
            hi = lo + BLOCK
            alpha = angles[lo:hi, 0]
            beta = angles[lo:hi, 1]
            gamma = angles[lo:hi, 2]
            _1 = np.cos(beta)
            _2 = np.cos(gamma)
            _3 = np.sin(gamma)
            _4 = np.cos(alpha)
            _5 = np.sin(beta)
            _6 = np.sin(alpha)
            _7 = _2 * _6
            _8 = _3 * _6
            _9 = _2 * _4
            np.multiply(_1, _2, out=R[lo:hi, 0])
            del _2
            _v2 = -_3
            _v3 = _v2 * _4
            del _v2
            _v4 = _5 * _7
            np.add(_v3, _v4, out=R[lo:hi, 1])
            del _v3, _v4
            _v6 = _5 * _9
            np.add(_v6, _8, out=R[lo:hi, 2])
            del _v6
            np.multiply(_1, _3, out=R[lo:hi, 3])
            _v9 = _5 * _8
            del _8
            np.add(_v9, _9, out=R[lo:hi, 4])
            del _9, _v9
            _v11 = _3 * _4
            del _3
            _v12 = _v11 * _5
            del _v11
            np.subtract(_v12, _7, out=R[lo:hi, 5])
            del _7, _v12
            np.negative(_5, out=R[lo:hi, 6])
            del _5
            np.multiply(_1, _6, out=R[lo:hi, 7])
            del _6
            np.multiply(_1, _4, out=R[lo:hi, 8])
            del _1, _4


def euler_to_matrix_scalar(alpha, beta, gamma):
    """R = Rz(gamma) Ry(beta) Rx(alpha). Single-input path (floats in, one tuple of floats per output)."""
    _1 = math.cos(beta)
    _2 = math.cos(gamma)
    _3 = math.sin(gamma)
    _4 = math.cos(alpha)
    _5 = math.sin(beta)
    _6 = math.sin(alpha)
    _7 = _2*_6
    _8 = _3*_6
    _9 = _2*_4
    return (_1*_2, -_3*_4 + _5*_7, _5*_9 + _8, _1*_3, _5*_8 + _9, _3*_4*_5 - _7, -_5, _1*_6, _1*_4),



def matrix_to_euler(R, angles):
    """(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2].

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs angles (n, 3), written in place.
    Derived in ``rotations.derivations.euler.from_matrix_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, R.shape[0], BLOCK):
            hi = lo + BLOCK
            r00 = R[lo:hi, 0]
            r01 = R[lo:hi, 1]
            r02 = R[lo:hi, 2]
            r10 = R[lo:hi, 3]
            r11 = R[lo:hi, 4]
            r12 = R[lo:hi, 5]
            r20 = R[lo:hi, 6]
            r21 = R[lo:hi, 7]
            r22 = R[lo:hi, 8]
            _v1 = r00 * r00
            _v2 = r10 * r10
            _v3 = _v1 + _v2
            del _v1, _v2
            h = np.sqrt(_v3)
            del _v3
            _c1 = h > _F0p0
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                c_g = _F1p0
                s_g = _F0p0
            elif _n1 == _c1.shape[0]:
                c_g_then = r00 / h
                s_g_then = r10 / h
                c_g = c_g_then
                del c_g_then
                s_g = s_g_then
                del s_g_then
            else:
                h_t = np.where(_c1, h, _F1p0)
                c_g_then = r00 / h_t
                s_g_then = r10 / h_t
                del h_t
                c_g = np.where(_c1, c_g_then, _F1p0)
                del c_g_then
                s_g = np.where(_c1, s_g_then, _F0p0)
                del s_g_then
            del _c1, _n1
            _v4 = -c_g
            _v5 = _v4 * r12
            del _v4
            _v6 = r02 * s_g
            _v7 = _v5 + _v6
            del _v5, _v6
            _v8 = c_g * r11
            _v9 = r01 * s_g
            _v10 = _v8 - _v9
            del _v8, _v9
            np.arctan2(_v7, _v10, out=angles[lo:hi, 0])
            del _v10, _v7
            _v12 = -r20
            np.arctan2(_v12, h, out=angles[lo:hi, 1])
            del _v12, h
            np.arctan2(s_g, c_g, out=angles[lo:hi, 2])
            del c_g, s_g


def matrix_to_euler_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(alpha, beta, gamma) with beta = atan2(-R31, hypot(R11, R21)) in [-pi/2, pi/2]. Single-input path (floats in, one tuple of floats per output)."""
    h = math.sqrt(r00**2 + r10**2)
    if (h > 0):
        c_g = r00/h
        s_g = r10/h
    else:
        c_g = 1
        s_g = 0
    return (math.atan2(-c_g*r12 + r02*s_g, c_g*r11 - r01*s_g), math.atan2(-r20, h), math.atan2(s_g, c_g)),
