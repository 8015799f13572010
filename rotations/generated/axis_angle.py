# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/axis_angle.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: d6ed54096b9280b3672657c001b804e84afb73b61e54859f2ec7ea04521b80a8
"""Generated kernels: axis_angle_to_matrix, matrix_to_axis_angle."""
import math

import numpy as np

BLOCK = 8192


def axis_angle_to_matrix(axis, angle, R):
    """R = cos(t) I + sin(t) [v]x + 2 sin(t/2)^2 v v^T, v = axis/|axis|.

    Batch path. Inputs axis (n, 3), angle (n,) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.axis_angle.to_matrix_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, axis.shape[0], BLOCK):
            hi = lo + BLOCK
            u0 = axis[lo:hi, 0]
            u1 = axis[lo:hi, 1]
            u2 = axis[lo:hi, 2]
            t = angle[lo:hi]
            m = np.maximum(np.maximum(abs(u0), abs(u1)), abs(u2))
            uh0 = u0/m
            uh1 = u1/m
            uh2 = u2/m
            n = np.sqrt(uh0**2 + uh1**2 + uh2**2)
            v0 = uh0/n
            v1 = uh1/n
            v2 = uh2/n
            c = np.cos(t)
            s = np.sin(t)
            h = 2*(np.sin((1/2)*t))**2
            _1 = s*v2
            _2 = h*v0
            _3 = _2*v1
            _4 = s*v1
            _5 = _2*v2
            _6 = s*v0
            _7 = h*v1*v2
            R[lo:hi, 0] = c + h*v0**2
            R[lo:hi, 1] = -_1 + _3
            R[lo:hi, 2] = _4 + _5
            R[lo:hi, 3] = _1 + _3
            R[lo:hi, 4] = c + h*v1**2
            R[lo:hi, 5] = -_6 + _7
            R[lo:hi, 6] = -_4 + _5
            R[lo:hi, 7] = _6 + _7
            R[lo:hi, 8] = c + h*v2**2


def axis_angle_to_matrix_scalar(u0, u1, u2, t):
    """R = cos(t) I + sin(t) [v]x + 2 sin(t/2)^2 v v^T, v = axis/|axis|. Single-input path (floats in, one tuple of floats per output)."""
    m = max(max(abs(u0), abs(u1)), abs(u2))
    uh0 = u0/m
    uh1 = u1/m
    uh2 = u2/m
    n = math.sqrt(uh0**2 + uh1**2 + uh2**2)
    v0 = uh0/n
    v1 = uh1/n
    v2 = uh2/n
    c = math.cos(t)
    s = math.sin(t)
    h = 2*math.sin((1/2)*t)**2
    _1 = s*v2
    _2 = h*v0
    _3 = _2*v1
    _4 = s*v1
    _5 = _2*v2
    _6 = s*v0
    _7 = h*v1*v2
    return (c + h*v0**2, -_1 + _3, _4 + _5, _1 + _3, c + h*v1**2, -_6 + _7, -_4 + _5, _6 + _7, c + h*v2**2),



def matrix_to_axis_angle(R, axis, angle):
    """Unit axis from vee(R - R^T) (from the symmetric part near pi) and t = atan2(|vee|/2, (tr R - 1)/2).

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs axis (n, 3), angle (n,), written in place.
    Derived in ``rotations.derivations.axis_angle.from_matrix_kernel``.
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
            a0 = -1/2*r12 + (1/2)*r21
            a1 = (1/2)*r02 - 1/2*r20
            a2 = -1/2*r01 + (1/2)*r10
            c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
            m = np.maximum(np.maximum(abs(a0), abs(a1)), abs(a2))
            _c1 = (m > 0)
            m_t = np.where(_c1, m, 1)
            a0_t = np.where(_c1, a0, 1)
            _2 = a0_t/m_t
            _3 = a1/m_t
            _4 = a2/m_t
            _5 = np.sqrt(_2**2 + _3**2 + _4**2)
            e0_then = _2/_5
            e1_then = _3/_5
            e2_then = _4/_5
            s_then = _5*m_t
            e0_else = 1
            e1_else = 0
            e2_else = 0
            s_else = 0
            e0 = np.where(_c1, e0_then, e0_else)
            e1 = np.where(_c1, e1_then, e1_else)
            e2 = np.where(_c1, e2_then, e2_else)
            s = np.where(_c1, s_then, s_else)
            theta_ = np.arctan2(s, c)
            _k2 = np.argmax(np.stack((-c + r00, -c + r11, -c + r22)), axis=0)
            p0 = np.choose(_k2, (-c + r00, (1/2)*r01 + (1/2)*r10, (1/2)*r02 + (1/2)*r20))
            p1 = np.choose(_k2, ((1/2)*r01 + (1/2)*r10, -c + r11, (1/2)*r12 + (1/2)*r21))
            p2 = np.choose(_k2, ((1/2)*r02 + (1/2)*r20, (1/2)*r12 + (1/2)*r21, -c + r22))
            p_a = np.choose(_k2, (a0, a1, a2))
            p_norm = np.sqrt(p0**2 + p1**2 + p2**2)
            _c3 = (c < -1/2)
            p_norm_t = np.where(_c3, p_norm, 1)
            _7 = np.copysign(1.0, p_a)/p_norm_t
            v0_then = _7*p0
            v1_then = _7*p1
            v2_then = _7*p2
            v0_else = e0
            v1_else = e1
            v2_else = e2
            v0 = np.where(_c3, v0_then, v0_else)
            v1 = np.where(_c3, v1_then, v1_else)
            v2 = np.where(_c3, v2_then, v2_else)
            axis[lo:hi, 0] = v0
            axis[lo:hi, 1] = v1
            axis[lo:hi, 2] = v2
            angle[lo:hi] = theta_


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
        _5 = math.sqrt(_2**2 + _3**2 + _4**2)
        e0 = _2/_5
        e1 = _3/_5
        e2 = _4/_5
        s = _5*m
    else:
        e0 = 1
        e1 = 0
        e2 = 0
        s = 0
    theta_ = math.atan2(s, c)
    _keys = (-c + r00, -c + r11, -c + r22)
    _k = _keys.index(max(_keys))
    if _k == 0:
        p0 = -c + r00
        p1 = (1/2)*r01 + (1/2)*r10
        p2 = (1/2)*r02 + (1/2)*r20
        p_a = a0
    elif _k == 1:
        p0 = (1/2)*r01 + (1/2)*r10
        p1 = -c + r11
        p2 = (1/2)*r12 + (1/2)*r21
        p_a = a1
    else:
        p0 = (1/2)*r02 + (1/2)*r20
        p1 = (1/2)*r12 + (1/2)*r21
        p2 = -c + r22
        p_a = a2
    p_norm = math.sqrt(p0**2 + p1**2 + p2**2)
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
