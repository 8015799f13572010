# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/quaternion.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: d6ed54096b9280b3672657c001b804e84afb73b61e54859f2ec7ea04521b80a8
"""Generated kernels: quat_multiply, quat_to_matrix, matrix_to_quat, rotvec_to_quat, quat_to_rotvec."""
import math

import numpy as np

BLOCK = 8192


def quat_multiply(p, q, r):
    """Hamilton product p q (scalar first).

    Batch path. Inputs p (n, 4), q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.multiply_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, p.shape[0], BLOCK):
            hi = lo + BLOCK
            pw = p[lo:hi, 0]
            px = p[lo:hi, 1]
            py = p[lo:hi, 2]
            pz = p[lo:hi, 3]
            qw = q[lo:hi, 0]
            qx = q[lo:hi, 1]
            qy = q[lo:hi, 2]
            qz = q[lo:hi, 3]
            r[lo:hi, 0] = pw*qw - px*qx - py*qy - pz*qz
            r[lo:hi, 1] = pw*qx + px*qw + py*qz - pz*qy
            r[lo:hi, 2] = pw*qy - px*qz + py*qw + pz*qx
            r[lo:hi, 3] = pw*qz + px*qy - py*qx + pz*qw


def quat_multiply_scalar(pw, px, py, pz, qw, qx, qy, qz):
    """Hamilton product p q (scalar first). Single-input path (floats in, one tuple of floats per output)."""
    return (pw*qw - px*qx - py*qy - pz*qz, pw*qx + px*qw + py*qz - pz*qy, pw*qy - px*qz + py*qw + pz*qx, pw*qz + px*qy - py*qx + pz*qw),



def quat_to_matrix(q, R):
    """R(q) = (q x q*) / |q|^2 as a matrix.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.quaternion.to_matrix_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, q.shape[0], BLOCK):
            hi = lo + BLOCK
            qw = q[lo:hi, 0]
            qx = q[lo:hi, 1]
            qy = q[lo:hi, 2]
            qz = q[lo:hi, 3]
            n2 = 1/(qw**2 + qx**2 + qy**2 + qz**2)
            _1 = qx**2
            _2 = qy**2
            _3 = -_2
            _4 = qw**2
            _5 = qz**2
            _6 = _4 - _5
            _7 = 2*qw
            _8 = _7*qz
            _9 = _7*qy
            _10 = 2*qx
            _11 = -_1
            _12 = _7*qx
            R[lo:hi, 0] = n2*(_1 + _3 + _6)
            R[lo:hi, 1] = n2*(-_8 + 2*qx*qy)
            R[lo:hi, 2] = n2*(_10*qz + _9)
            R[lo:hi, 3] = n2*(_10*qy + _8)
            R[lo:hi, 4] = n2*(_11 + _2 + _6)
            R[lo:hi, 5] = n2*(-_12 + 2*qy*qz)
            R[lo:hi, 6] = n2*(-_9 + 2*qx*qz)
            R[lo:hi, 7] = n2*(_12 + 2*qy*qz)
            R[lo:hi, 8] = n2*(_11 + _3 + _4 + _5)


def quat_to_matrix_scalar(qw, qx, qy, qz):
    """R(q) = (q x q*) / |q|^2 as a matrix. Single-input path (floats in, one tuple of floats per output)."""
    n2 = 1/(qw**2 + qx**2 + qy**2 + qz**2)
    _1 = qx**2
    _2 = qy**2
    _3 = -_2
    _4 = qw**2
    _5 = qz**2
    _6 = _4 - _5
    _7 = 2*qw
    _8 = _7*qz
    _9 = _7*qy
    _10 = 2*qx
    _11 = -_1
    _12 = _7*qx
    return (n2*(_1 + _3 + _6), n2*(-_8 + 2*qx*qy), n2*(_10*qz + _9), n2*(_10*qy + _8), n2*(_11 + _2 + _6), n2*(-_12 + 2*qy*qz), n2*(-_9 + 2*qx*qz), n2*(_12 + 2*qy*qz), n2*(_11 + _3 + _4 + _5)),



def matrix_to_quat(R, q):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.from_matrix_kernel``.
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
            _k1 = np.argmax(np.stack((r00 + r11 + r22 + 1, r00 - r11 - r22 + 1, -r00 + r11 - r22 + 1, -r00 - r11 + r22 + 1)), axis=0)
            k0 = np.choose(_k1, (r00 + r11 + r22 + 1, -r12 + r21, r02 - r20, -r01 + r10))
            k1 = np.choose(_k1, (-r12 + r21, r00 - r11 - r22 + 1, r01 + r10, r02 + r20))
            k2 = np.choose(_k1, (r02 - r20, r01 + r10, -r00 + r11 - r22 + 1, r12 + r21))
            k3 = np.choose(_k1, (-r01 + r10, r02 + r20, r12 + r21, -r00 - r11 + r22 + 1))
            k_norm = np.copysign(1.0, k0)/np.sqrt(k0**2 + k1**2 + k2**2 + k3**2)
            q[lo:hi, 0] = k0*k_norm
            q[lo:hi, 1] = k1*k_norm
            q[lo:hi, 2] = k2*k_norm
            q[lo:hi, 3] = k3*k_norm


def matrix_to_quat_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _keys = (r00 + r11 + r22 + 1, r00 - r11 - r22 + 1, -r00 + r11 - r22 + 1, -r00 - r11 + r22 + 1)
    _k = _keys.index(max(_keys))
    if _k == 0:
        k0 = r00 + r11 + r22 + 1
        k1 = -r12 + r21
        k2 = r02 - r20
        k3 = -r01 + r10
    elif _k == 1:
        k0 = -r12 + r21
        k1 = r00 - r11 - r22 + 1
        k2 = r01 + r10
        k3 = r02 + r20
    elif _k == 2:
        k0 = r02 - r20
        k1 = r01 + r10
        k2 = -r00 + r11 - r22 + 1
        k3 = r12 + r21
    else:
        k0 = -r01 + r10
        k1 = r02 + r20
        k2 = r12 + r21
        k3 = -r00 - r11 + r22 + 1
    k_norm = math.copysign(1.0, k0)/math.sqrt(k0**2 + k1**2 + k2**2 + k3**2)
    return (k0*k_norm, k1*k_norm, k2*k_norm, k3*k_norm),



def rotvec_to_quat(w, q):
    """q = (cos(t/2), sin(t/2)/t w), t = |w|, with w >= 0.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.from_rotvec_kernel``.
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
            A_then = 1/2 - 1/48*t2
            _1 = np.sqrt(t2_e)
            A_else = np.sin((1/2)*_1)/_1
            A = np.where(_c1, A_then, A_else)
            sg = np.copysign(1.0, np.cos((1/2)*np.sqrt(t2)))
            _2 = A*sg
            q[lo:hi, 0] = sg*np.cos((1/2)*np.sqrt(t2))
            q[lo:hi, 1] = _2*w0
            q[lo:hi, 2] = _2*w1
            q[lo:hi, 3] = _2*w2


def rotvec_to_quat_scalar(w0, w1, w2):
    """q = (cos(t/2), sin(t/2)/t w), t = |w|, with w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    t2 = w0**2 + w1**2 + w2**2
    if (t2 < 1/100000000):
        A = 1/2 - 1/48*t2
    else:
        _1 = math.sqrt(t2)
        A = math.sin((1/2)*_1)/_1
    sg = math.copysign(1.0, math.cos((1/2)*math.sqrt(t2)))
    _2 = A*sg
    return (sg*math.cos((1/2)*math.sqrt(t2)), _2*w0, _2*w1, _2*w2),



def quat_to_rotvec(q, w):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs w (n, 3), written in place.
    Derived in ``rotations.derivations.quaternion.to_rotvec_kernel``.
    """
    with np.errstate(under="ignore"):
        for lo in range(0, q.shape[0], BLOCK):
            hi = lo + BLOCK
            qw = q[lo:hi, 0]
            qx = q[lo:hi, 1]
            qy = q[lo:hi, 2]
            qz = q[lo:hi, 3]
            sg = np.copysign(1.0, qw)
            s = np.sqrt(qx**2 + qy**2 + qz**2)
            phi = np.arctan2(s, abs(qw))
            p2 = phi**2
            _c1 = (p2 < 1/100000000)
            s_e = np.where(_c1, 1, s)
            k_then = ((1/3)*p2 + 2)/np.sqrt(qw**2 + s**2)
            k_else = 2*phi/s_e
            k = np.where(_c1, k_then, k_else)
            _1 = k*sg
            w[lo:hi, 0] = _1*qx
            w[lo:hi, 1] = _1*qy
            w[lo:hi, 2] = _1*qz


def quat_to_rotvec_scalar(qw, qx, qy, qz):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v. Single-input path (floats in, one tuple of floats per output)."""
    sg = math.copysign(1.0, qw)
    s = math.sqrt(qx**2 + qy**2 + qz**2)
    phi = math.atan2(s, abs(qw))
    p2 = phi**2
    if (p2 < 1/100000000):
        k = ((1/3)*p2 + 2)/math.sqrt(qw**2 + s**2)
    else:
        k = 2*phi/s
    _1 = k*sg
    return (_1*qx, _1*qy, _1*qz),
