# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/euler.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: d6ed54096b9280b3672657c001b804e84afb73b61e54859f2ec7ea04521b80a8
"""Generated kernels: rot_x, rot_y, rot_z, euler_to_matrix, matrix_to_euler."""
import math

import numpy as np

BLOCK = 8192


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
            R[lo:hi, 0] = 1
            R[lo:hi, 1] = 0
            R[lo:hi, 2] = 0
            R[lo:hi, 3] = 0
            R[lo:hi, 4] = _1
            R[lo:hi, 5] = -_2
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
            R[lo:hi, 0] = _1
            R[lo:hi, 1] = 0
            R[lo:hi, 2] = _2
            R[lo:hi, 3] = 0
            R[lo:hi, 4] = 1
            R[lo:hi, 5] = 0
            R[lo:hi, 6] = -_2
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
            R[lo:hi, 0] = _1
            R[lo:hi, 1] = -_2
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
            _7 = _2*_6
            _8 = _3*_6
            _9 = _2*_4
            R[lo:hi, 0] = _1*_2
            R[lo:hi, 1] = -_3*_4 + _5*_7
            R[lo:hi, 2] = _5*_9 + _8
            R[lo:hi, 3] = _1*_3
            R[lo:hi, 4] = _5*_8 + _9
            R[lo:hi, 5] = _3*_4*_5 - _7
            R[lo:hi, 6] = -_5
            R[lo:hi, 7] = _1*_6
            R[lo:hi, 8] = _1*_4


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
            h = np.sqrt(r00**2 + r10**2)
            _c1 = (h > 0)
            h_t = np.where(_c1, h, 1)
            c_g_then = r00/h_t
            s_g_then = r10/h_t
            c_g_else = 1
            s_g_else = 0
            c_g = np.where(_c1, c_g_then, c_g_else)
            s_g = np.where(_c1, s_g_then, s_g_else)
            angles[lo:hi, 0] = np.arctan2(-c_g*r12 + r02*s_g, c_g*r11 - r01*s_g)
            angles[lo:hi, 1] = np.arctan2(-r20, h)
            angles[lo:hi, 2] = np.arctan2(s_g, c_g)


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
