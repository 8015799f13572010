# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/quaternion.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 76da8d056e05dedb7c0278dd692774ccb5f51da4395df889751e00c0aa09a644
"""Generated kernels: quat_multiply, quat_to_matrix, matrix_to_quat, rotvec_to_quat, quat_to_rotvec."""
import math

import numpy as np

from .._jit import jit
from ..spec import Arg, Finite, IsRotation, NonZero, Rescaled, Signature

BLOCK = 512


@jit
def quat_multiply(p, q, r):
    """Hamilton product p q (scalar first).

    Batch path. Inputs p (n, 4), q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.multiply_kernel``.
    """
    rows = p.shape[0]
    for i in range(rows):
        pw = p[i, 0]
        px = p[i, 1]
        py = p[i, 2]
        pz = p[i, 3]
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        r[i, 0] = pw*qw - px*qx - py*qy - pz*qz
        r[i, 1] = pw*qx + px*qw + py*qz - pz*qy
        r[i, 2] = pw*qy - px*qz + py*qw + pz*qx
        r[i, 3] = pw*qz + px*qy - py*qx + pz*qw


def quat_multiply_scalar(pw, px, py, pz, qw, qx, qy, qz):
    """Hamilton product p q (scalar first). Single-input path (floats in, one tuple of floats per output)."""
    return (pw*qw - px*qx - py*qy - pz*qz, pw*qx + px*qw + py*qz - pz*qy, pw*qy - px*qz + py*qw + pz*qx, pw*qz + px*qy - py*qx + pz*qw),



@jit
def quat_to_matrix(q, R):
    """R(q) = (q x q*) / |q|^2 as a matrix.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs R (n, 9), written in place.
    Derived in ``rotations.derivations.quaternion.to_matrix_kernel``.
    """
    rows = q.shape[0]
    for i in range(rows):
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        n2 = 1/(qw*qw + qx*qx + qy*qy + qz*qz)
        _1 = qx*qx
        _2 = qy*qy
        _3 = -_2
        _4 = qw*qw
        _5 = qz*qz
        _6 = _4 - _5
        _7 = 2*qw
        _8 = _7*qz
        _9 = _7*qy
        _10 = 2*qx
        _11 = -_1
        _12 = _7*qx
        R[i, 0] = n2*(_1 + _3 + _6)
        R[i, 1] = n2*(-_8 + 2*qx*qy)
        R[i, 2] = n2*(_10*qz + _9)
        R[i, 3] = n2*(_10*qy + _8)
        R[i, 4] = n2*(_11 + _2 + _6)
        R[i, 5] = n2*(-_12 + 2*qy*qz)
        R[i, 6] = n2*(-_9 + 2*qx*qz)
        R[i, 7] = n2*(_12 + 2*qy*qz)
        R[i, 8] = n2*(_11 + _3 + _4 + _5)


def quat_to_matrix_scalar(qw, qx, qy, qz):
    """R(q) = (q x q*) / |q|^2 as a matrix. Single-input path (floats in, one tuple of floats per output)."""
    n2 = 1/(qw*qw + qx*qx + qy*qy + qz*qz)
    _1 = qx*qx
    _2 = qy*qy
    _3 = -_2
    _4 = qw*qw
    _5 = qz*qz
    _6 = _4 - _5
    _7 = 2*qw
    _8 = _7*qz
    _9 = _7*qy
    _10 = 2*qx
    _11 = -_1
    _12 = _7*qx
    return (n2*(_1 + _3 + _6), n2*(-_8 + 2*qx*qy), n2*(_10*qz + _9), n2*(_10*qy + _8), n2*(_11 + _2 + _6), n2*(-_12 + 2*qy*qz), n2*(-_9 + 2*qx*qz), n2*(_12 + 2*qy*qz), n2*(_11 + _3 + _4 + _5)),



@jit
def matrix_to_quat(R, q):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.from_matrix_kernel``.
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
        _k1_0 = r00 + r11 + r22 + 1
        _k1_1 = r00 - r11 - r22 + 1
        _k1_2 = -r00 + r11 - r22 + 1
        _k1_3 = -r00 - r11 + r22 + 1
        _k1 = 0 if _k1_0 >= _k1_1 and _k1_0 >= _k1_2 and _k1_0 >= _k1_3 else 1 if _k1_1 >= _k1_2 and _k1_1 >= _k1_3 else 2 if _k1_2 >= _k1_3 else 3
        k0_o0 = r00 + r11 + r22 + 1
        k1_o0 = -r12 + r21
        k2_o0 = r02 - r20
        k3_o0 = -r01 + r10
        k0_o1 = -r12 + r21
        k1_o1 = r00 - r11 - r22 + 1
        k2_o1 = r01 + r10
        k3_o1 = r02 + r20
        k0_o2 = r02 - r20
        k1_o2 = r01 + r10
        k2_o2 = -r00 + r11 - r22 + 1
        k3_o2 = r12 + r21
        k0_o3 = -r01 + r10
        k1_o3 = r02 + r20
        k2_o3 = r12 + r21
        k3_o3 = -r00 - r11 + r22 + 1
        k0 = k0_o0 if _k1 == 0 else k0_o1 if _k1 == 1 else k0_o2 if _k1 == 2 else k0_o3
        k1 = k1_o0 if _k1 == 0 else k1_o1 if _k1 == 1 else k1_o2 if _k1 == 2 else k1_o3
        k2 = k2_o0 if _k1 == 0 else k2_o1 if _k1 == 1 else k2_o2 if _k1 == 2 else k2_o3
        k3 = k3_o0 if _k1 == 0 else k3_o1 if _k1 == 1 else k3_o2 if _k1 == 2 else k3_o3
        k_norm = math.copysign(1.0, k0)/math.sqrt(k0*k0 + k1*k1 + k2*k2 + k3*k3)
        q[i, 0] = k0*k_norm
        q[i, 1] = k1*k_norm
        q[i, 2] = k2*k_norm
        q[i, 3] = k3*k_norm


def matrix_to_quat_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    _k1_0 = r00 + r11 + r22 + 1
    _k1_1 = r00 - r11 - r22 + 1
    _k1_2 = -r00 + r11 - r22 + 1
    _k1_3 = -r00 - r11 + r22 + 1
    _k1 = 0 if _k1_0 >= _k1_1 and _k1_0 >= _k1_2 and _k1_0 >= _k1_3 else 1 if _k1_1 >= _k1_2 and _k1_1 >= _k1_3 else 2 if _k1_2 >= _k1_3 else 3
    if _k1 == 0:
        k0 = r00 + r11 + r22 + 1
        k1 = -r12 + r21
        k2 = r02 - r20
        k3 = -r01 + r10
    elif _k1 == 1:
        k0 = -r12 + r21
        k1 = r00 - r11 - r22 + 1
        k2 = r01 + r10
        k3 = r02 + r20
    elif _k1 == 2:
        k0 = r02 - r20
        k1 = r01 + r10
        k2 = -r00 + r11 - r22 + 1
        k3 = r12 + r21
    else:
        k0 = -r01 + r10
        k1 = r02 + r20
        k2 = r12 + r21
        k3 = -r00 - r11 + r22 + 1
    k_norm = math.copysign(1.0, k0)/math.sqrt(k0*k0 + k1*k1 + k2*k2 + k3*k3)
    return (k0*k_norm, k1*k_norm, k2*k_norm, k3*k_norm),



@jit
def rotvec_to_quat(w, q):
    """q = (cos(t/2), sin(t/2)/t w), t = |w|, with w >= 0.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Derived in ``rotations.derivations.quaternion.from_rotvec_kernel``.
    """
    rows = w.shape[0]
    w_b = np.empty((3, BLOCK))
    q_b = np.empty((4, BLOCK))
    t2_b = np.empty(BLOCK)
    _c1_b = np.empty(BLOCK, np.bool_)
    _1_b = np.empty(BLOCK)
    _f1_b = np.empty(BLOCK)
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
            _1 = math.sqrt(t2_e)
            _1_b[j] = _1
        for j in range(block):
            t2 = t2_b[j]
            _1 = _1_b[j]
            _f1 = math.sin(1 / 2 * _1)
            _f1_b[j] = _f1
            _f2 = math.cos(1 / 2 * math.sqrt(t2))
            _f2_b[j] = _f2
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = t2_b[j]
            _c1 = _c1_b[j]
            _1 = _1_b[j]
            _f1 = _f1_b[j]
            _f2 = _f2_b[j]
            A_then = 1/2 - 1/48*t2
            A_else = _f1 / _1
            A = A_then if _c1 else A_else
            sg = math.copysign(1.0, _f2)
            _2 = A*sg
            q_b[0, j] = sg*math.cos((1/2)*math.sqrt(t2))
            q_b[1, j] = _2*w0
            q_b[2, j] = _2*w1
            q_b[3, j] = _2*w2
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]


def rotvec_to_quat_scalar(w0, w1, w2):
    """q = (cos(t/2), sin(t/2)/t w), t = |w|, with w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    t2 = w0*w0 + w1*w1 + w2*w2
    if (t2 < 1/100000000):
        A = 1/2 - 1/48*t2
    else:
        _1 = math.sqrt(t2)
        A = math.sin((1/2)*_1)/_1
    sg = math.copysign(1.0, math.cos((1/2)*math.sqrt(t2)))
    _2 = A*sg
    return (sg*math.cos((1/2)*math.sqrt(t2)), _2*w0, _2*w1, _2*w2),



@jit
def quat_to_rotvec(q, w):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs w (n, 3), written in place.
    Derived in ``rotations.derivations.quaternion.to_rotvec_kernel``.
    """
    rows = q.shape[0]
    q_b = np.empty((4, BLOCK))
    w_b = np.empty((3, BLOCK))
    s_b = np.empty(BLOCK)
    phi_b = np.empty(BLOCK)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            s = math.sqrt(qx*qx + qy*qy + qz*qz)
            s_b[j] = s
        for j in range(block):
            qw = q_b[0, j]
            s = s_b[j]
            phi = math.atan2(s, abs(qw))
            phi_b[j] = phi
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            s = s_b[j]
            phi = phi_b[j]
            sg = math.copysign(1.0, qw)
            p2 = phi*phi
            _c1 = (p2 < 1/100000000)
            s_e = 1 if _c1 else s
            k_then = ((1/3)*p2 + 2)/math.sqrt(qw*qw + s*s)
            k_else = 2*phi/s_e
            k = k_then if _c1 else k_else
            _1 = k*sg
            w_b[0, j] = _1*qx
            w_b[1, j] = _1*qy
            w_b[2, j] = _1*qz
        for j in range(block):
            i = lo + j
            for col in range(3):
                w[i, col] = w_b[col, j]


def quat_to_rotvec_scalar(qw, qx, qy, qz):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v. Single-input path (floats in, one tuple of floats per output)."""
    sg = math.copysign(1.0, qw)
    s = math.sqrt(qx*qx + qy*qy + qz*qz)
    phi = math.atan2(s, abs(qw))
    p2 = phi*phi
    if (p2 < 1/100000000):
        k = ((1/3)*p2 + 2)/math.sqrt(qw*qw + s*s)
    else:
        k = 2*phi/s
    _1 = k*sg
    return (_1*qx, _1*qy, _1*qz),


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'quat_multiply': Signature(inputs=(Arg(name='p', shape=(4,), rules=(Finite(1e+150), NonZero())), Arg(name='q', shape=(4,), rules=(Finite(1e+150), NonZero()))), outputs=(('r', (4,)),)),
    'quat_to_matrix': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('R', (3, 3)),)),
    'matrix_to_quat': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('q', (4,)),)),
    'rotvec_to_quat': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+150),)),), outputs=(('q', (4,)),)),
    'quat_to_rotvec': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('w', (3,)),)),
}
