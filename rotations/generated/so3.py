# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/so3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: d6ed54096b9280b3672657c001b804e84afb73b61e54859f2ec7ea04521b80a8
"""Generated kernels: hat, exp_map, log_map, rotation_residual."""
import math

import numpy as np

BLOCK = 8192


def hat(w, S):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs S (n, 9), written in place.
    Derived in ``rotations.derivations.so3.hat_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, w.shape[0], BLOCK):
            hi = lo + BLOCK
            w0 = w[lo:hi, 0]
            w1 = w[lo:hi, 1]
            w2 = w[lo:hi, 2]
            S[lo:hi, 0] = 0
            S[lo:hi, 1] = -w2
            S[lo:hi, 2] = w1
            S[lo:hi, 3] = w2
            S[lo:hi, 4] = 0
            S[lo:hi, 5] = -w0
            S[lo:hi, 6] = -w1
            S[lo:hi, 7] = w0
            S[lo:hi, 8] = 0


def hat_scalar(w0, w1, w2):
    """[w]x, the skew-symmetric matrix with hat(w) v = w x v. Single-input path (floats in, one tuple of floats per output)."""
    return (0, -w2, w1, w2, 0, -w0, -w1, w0, 0),



def exp_map(w, R):
    """Rodrigues: R = I + A(t) S + B(t) S^2, S = hat(w), t = |w|.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.so3.exp_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, w.shape[0], BLOCK):
            hi = lo + BLOCK
            w0 = w[lo:hi, 0]
            w1 = w[lo:hi, 1]
            w2 = w[lo:hi, 2]
            t2 = w0**2 + w1**2 + w2**2
            _c1 = (t2 < 1/100000000)
            t2_e = np.where(_c1, 1, t2)
            A_then = 1 - 1/6*t2
            B_then = 1/2 - 1/24*t2
            _1 = np.sqrt(t2_e)
            A_else = np.sin(_1)/_1
            B_else = 2*(np.sin((1/2)*_1))**2/t2_e
            A = np.where(_c1, A_then, A_else)
            B = np.where(_c1, B_then, B_else)
            _2 = w1**2
            _3 = w2**2
            _4 = A*w2
            _5 = A*w1
            _6 = B*w0
            _7 = w0**2
            _8 = A*w0
            R[lo:hi, 0] = B*(-_2 - _3) + 1
            R[lo:hi, 1] = B*w0*w1 - _4
            R[lo:hi, 2] = _5 + _6*w2
            R[lo:hi, 3] = _4 + _6*w1
            R[lo:hi, 4] = B*(-_3 - _7) + 1
            R[lo:hi, 5] = B*w1*w2 - _8
            R[lo:hi, 6] = B*w0*w2 - _5
            R[lo:hi, 7] = B*w1*w2 + _8
            R[lo:hi, 8] = B*(-_2 - _7) + 1


def exp_map_scalar(w0, w1, w2):
    """Rodrigues: R = I + A(t) S + B(t) S^2, S = hat(w), t = |w|. Single-input path (floats in, one tuple of floats per output)."""
    t2 = w0**2 + w1**2 + w2**2
    if (t2 < 1/100000000):
        A = 1 - 1/6*t2
        B = 1/2 - 1/24*t2
    else:
        _1 = math.sqrt(t2)
        A = math.sin(_1)/_1
        B = 2*math.sin((1/2)*_1)**2/t2
    _2 = w1**2
    _3 = w2**2
    _4 = A*w2
    _5 = A*w1
    _6 = B*w0
    _7 = w0**2
    _8 = A*w0
    return (B*(-_2 - _3) + 1, B*w0*w1 - _4, _5 + _6*w2, _4 + _6*w1, B*(-_3 - _7) + 1, B*w1*w2 - _8, B*w0*w2 - _5, B*w1*w2 + _8, B*(-_2 - _7) + 1),



def log_map(R, w):
    """w = theta/sin(theta) * vee(R - R^T)/2; near pi the axis comes from (R + R^T)/2 - cos(theta) I.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs w (n, 3), written in place.
    Derived in ``rotations.derivations.so3.log_kernel``.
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
            s = np.sqrt(a0**2 + a1**2 + a2**2)
            theta_ = np.arctan2(s, c)
            t2 = theta_**2
            _c1 = np.logical_or.reduce(((c < -1/2),(t2 < 1/100000000)))
            s_e = np.where(_c1, 1, s)
            k_then = (1/6)*t2 + 1
            k_else = theta_/s_e
            k = np.where(_c1, k_then, k_else)
            _k2 = np.argmax(np.stack((-c + r00, -c + r11, -c + r22)), axis=0)
            p0 = np.choose(_k2, (-c + r00, (1/2)*r01 + (1/2)*r10, (1/2)*r02 + (1/2)*r20))
            p1 = np.choose(_k2, ((1/2)*r01 + (1/2)*r10, -c + r11, (1/2)*r12 + (1/2)*r21))
            p2 = np.choose(_k2, ((1/2)*r02 + (1/2)*r20, (1/2)*r12 + (1/2)*r21, -c + r22))
            p_a = np.choose(_k2, (a0, a1, a2))
            p_norm = np.sqrt(p0**2 + p1**2 + p2**2)
            _c3 = (c < -1/2)
            p_norm_t = np.where(_c3, p_norm, 1)
            _1 = theta_*np.copysign(1.0, p_a)/p_norm_t
            w0_then = _1*p0
            w1_then = _1*p1
            w2_then = _1*p2
            w0_else = a0*k
            w1_else = a1*k
            w2_else = a2*k
            w0 = np.where(_c3, w0_then, w0_else)
            w1 = np.where(_c3, w1_then, w1_else)
            w2 = np.where(_c3, w2_then, w2_else)
            w[lo:hi, 0] = w0
            w[lo:hi, 1] = w1
            w[lo:hi, 2] = w2


def log_map_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """w = theta/sin(theta) * vee(R - R^T)/2; near pi the axis comes from (R + R^T)/2 - cos(theta) I. Single-input path (floats in, one tuple of floats per output)."""
    a0 = -1/2*r12 + (1/2)*r21
    a1 = (1/2)*r02 - 1/2*r20
    a2 = -1/2*r01 + (1/2)*r10
    c = (1/2)*r00 + (1/2)*r11 + (1/2)*r22 - 1/2
    s = math.sqrt(a0**2 + a1**2 + a2**2)
    theta_ = math.atan2(s, c)
    t2 = theta_**2
    if (c < -1/2) or (t2 < 1/100000000):
        k = (1/6)*t2 + 1
    else:
        k = theta_/s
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
        _1 = theta_*math.copysign(1.0, p_a)/p_norm
        w0 = _1*p0
        w1 = _1*p1
        w2 = _1*p2
    else:
        w0 = a0*k
        w1 = a1*k
        w2 = a2*k
    return (w0, w1, w2),



def rotation_residual(R, err, det):
    """(|R R^T - I|_F, det R)

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs err (n,), det (n,), written in place.
    Derived in ``rotations.derivations.so3.residual_kernel``.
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
            err[lo:hi] = np.sqrt(2*(r00*r10 + r01*r11 + r02*r12)**2 + 2*(r00*r20 + r01*r21 + r02*r22)**2 + 2*(r10*r20 + r11*r21 + r12*r22)**2 + (r00**2 + r01**2 + r02**2 - 1)**2 + (r10**2 + r11**2 + r12**2 - 1)**2 + (r20**2 + r21**2 + r22**2 - 1)**2)
            det[lo:hi] = r00*r11*r22 - r00*r12*r21 - r01*r10*r22 + r01*r12*r20 + r02*r10*r21 - r02*r11*r20


def rotation_residual_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(|R R^T - I|_F, det R) Single-input path (floats in, one tuple of floats per output)."""
    return (math.sqrt(2*(r00*r10 + r01*r11 + r02*r12)**2 + 2*(r00*r20 + r01*r21 + r02*r22)**2 + 2*(r10*r20 + r11*r21 + r12*r22)**2 + (r00**2 + r01**2 + r02**2 - 1)**2 + (r10**2 + r11**2 + r12**2 - 1)**2 + (r20**2 + r21**2 + r22**2 - 1)**2),), (r00*r11*r22 - r00*r12*r21 - r01*r10*r22 + r01*r12*r20 + r02*r10*r21 - r02*r11*r20,)
