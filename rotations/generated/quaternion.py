# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/quaternion.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 43682c8efc3ba9f47819fa3ccaffb465c2b4c639c4c4961be5ad7ac6941f0eda
"""Generated kernels: quat_multiply, quat_to_matrix, matrix_to_quat, rotvec_to_quat, quat_to_rotvec."""
import math

import numpy as np

BLOCK = 8192

_F0p020833333333333332 = np.array(0.020833333333333332)
_F0p3333333333333333 = np.array(0.3333333333333333)
_F0p5 = np.array(0.5)
_F1em08 = np.array(1e-08)
_F1p0 = np.array(1.0)
_F2p0 = np.array(2.0)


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
            _v1 = pw * qw
            _v2 = px * qx
            _v3 = _v1 - _v2
            del _v1, _v2
            _v4 = py * qy
            _v5 = _v3 - _v4
            del _v3, _v4
            _v6 = pz * qz
            np.subtract(_v5, _v6, out=r[lo:hi, 0])
            del _v5, _v6
            _v8 = pw * qx
            _v9 = px * qw
            _v10 = _v8 + _v9
            del _v8, _v9
            _v11 = py * qz
            _v12 = _v10 + _v11
            del _v10, _v11
            _v13 = pz * qy
            np.subtract(_v12, _v13, out=r[lo:hi, 1])
            del _v12, _v13
            _v15 = pw * qy
            _v16 = px * qz
            _v17 = _v15 - _v16
            del _v15, _v16
            _v18 = py * qw
            _v19 = _v17 + _v18
            del _v17, _v18
            _v20 = pz * qx
            np.add(_v19, _v20, out=r[lo:hi, 2])
            del _v19, _v20
            _v22 = pw * qz
            _v23 = px * qy
            _v24 = _v22 + _v23
            del _v22, _v23
            _v25 = py * qx
            _v26 = _v24 - _v25
            del _v24, _v25
            _v27 = pz * qw
            np.add(_v26, _v27, out=r[lo:hi, 3])
            del _v26, _v27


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
            _v1 = qw * qw
            _v2 = qx * qx
            _v3 = _v1 + _v2
            _v4 = qy * qy
            _v5 = _v3 + _v4
            del _v3
            _v6 = qz * qz
            _v7 = _v5 + _v6
            del _v5
            n2 = _F1p0 / _v7
            del _v7
            _3 = -_v4
            _6 = _v1 - _v6
            _7 = _F2p0 * qw
            _8 = _7 * qz
            _9 = _7 * qy
            _10 = _F2p0 * qx
            _12 = _7 * qx
            del _7
            _v8 = _v2 - _v4
            _v9 = _v8 + _6
            del _v8
            np.multiply(n2, _v9, out=R[lo:hi, 0])
            del _v9
            _v12 = _10 * qy
            _v13 = _v12 - _8
            np.multiply(n2, _v13, out=R[lo:hi, 1])
            del _v13
            _v15 = _10 * qz
            del _10
            _v16 = _v15 + _9
            np.multiply(n2, _v16, out=R[lo:hi, 2])
            del _v16
            _v18 = _v12 + _8
            del _8, _v12
            np.multiply(n2, _v18, out=R[lo:hi, 3])
            del _v18
            _v20 = _v4 - _v2
            del _v4
            _v21 = _v20 + _6
            del _6, _v20
            np.multiply(n2, _v21, out=R[lo:hi, 4])
            del _v21
            _v24 = _F2p0 * qy
            _v25 = _v24 * qz
            del _v24
            _v26 = _v25 - _12
            np.multiply(n2, _v26, out=R[lo:hi, 5])
            del _v26
            _v29 = _v15 - _9
            del _9, _v15
            np.multiply(n2, _v29, out=R[lo:hi, 6])
            del _v29
            _v31 = _12 + _v25
            del _12, _v25
            np.multiply(n2, _v31, out=R[lo:hi, 7])
            del _v31
            _v33 = _3 - _v2
            del _3, _v2
            _v34 = _v33 + _v1
            del _v1, _v33
            _v35 = _v34 + _v6
            del _v34, _v6
            np.multiply(n2, _v35, out=R[lo:hi, 8])
            del _v35, n2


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
            _v1 = r00 + r11
            _v2 = _v1 + r22
            del _v1
            _v3 = _v2 + _F1p0
            del _v2
            _v4 = r00 - r11
            _v5 = _v4 - r22
            del _v4
            _v6 = _v5 + _F1p0
            del _v5
            _v7 = -r00
            _v8 = r11 - r00
            _v9 = _v8 - r22
            del _v8
            _v10 = _v9 + _F1p0
            del _v9
            _v11 = _v7 - r11
            del _v7
            _v12 = _v11 + r22
            del _v11
            _v13 = _v12 + _F1p0
            del _v12
            _v14 = np.stack((_v3, _v6, _v10, _v13))
            _k1 = np.argmax(_v14, axis=0)
            del _v14
            _v16 = r21 - r12
            _v17 = r02 - r20
            _v19 = r10 - r01
            k0 = np.choose(_k1, (_v3, _v16, _v17, _v19))
            del _v3
            _v20 = r01 + r10
            _v21 = r02 + r20
            k1 = np.choose(_k1, (_v16, _v6, _v20, _v21))
            del _v16, _v6
            _v22 = r12 + r21
            k2 = np.choose(_k1, (_v17, _v20, _v10, _v22))
            del _v10, _v17, _v20
            k3 = np.choose(_k1, (_v19, _v21, _v22, _v13))
            del _k1, _v13, _v19, _v21, _v22
            _v23 = np.copysign(_F1p0, k0)
            _v24 = k0 * k0
            _v25 = k1 * k1
            _v26 = _v24 + _v25
            del _v24, _v25
            _v27 = k2 * k2
            _v28 = _v26 + _v27
            del _v26, _v27
            _v29 = k3 * k3
            _v30 = _v28 + _v29
            del _v28, _v29
            _v31 = np.sqrt(_v30)
            del _v30
            k_norm = _v23 / _v31
            del _v23, _v31
            np.multiply(k0, k_norm, out=q[lo:hi, 0])
            del k0
            np.multiply(k1, k_norm, out=q[lo:hi, 1])
            del k1
            np.multiply(k2, k_norm, out=q[lo:hi, 2])
            del k2
            np.multiply(k3, k_norm, out=q[lo:hi, 3])
            del k3, k_norm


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
            _v1 = w0 * w0
            _v2 = w1 * w1
            _v3 = _v1 + _v2
            del _v1, _v2
            _v4 = w2 * w2
            t2 = _v3 + _v4
            del _v3, _v4
            _c1 = t2 < _F1em08
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                _1 = np.sqrt(t2)
                _v5 = _F0p5 * _1
                _v6 = np.sin(_v5)
                del _v5
                A_else = _v6 / _1
                del _1, _v6
                A = A_else
                del A_else
            elif _n1 == _c1.shape[0]:
                _v7 = _F0p020833333333333332 * t2
                A_then = _F0p5 - _v7
                del _v7
                A = A_then
                del A_then
            else:
                t2_e = np.where(_c1, _F1p0, t2)
                _v8 = _F0p020833333333333332 * t2
                A_then = _F0p5 - _v8
                del _v8
                _1 = np.sqrt(t2_e)
                del t2_e
                _v9 = _F0p5 * _1
                _v10 = np.sin(_v9)
                del _v9
                A_else = _v10 / _1
                del _1, _v10
                A = np.where(_c1, A_then, A_else)
                del A_else, A_then
            del _c1, _n1
            _v11 = np.sqrt(t2)
            del t2
            _v12 = _F0p5 * _v11
            del _v11
            _v13 = np.cos(_v12)
            del _v12
            sg = np.copysign(_F1p0, _v13)
            _2 = A * sg
            del A
            np.multiply(sg, _v13, out=q[lo:hi, 0])
            del _v13, sg
            np.multiply(_2, w0, out=q[lo:hi, 1])
            np.multiply(_2, w1, out=q[lo:hi, 2])
            np.multiply(_2, w2, out=q[lo:hi, 3])
            del _2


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
            sg = np.copysign(_F1p0, qw)
            _v1 = qx * qx
            _v2 = qy * qy
            _v3 = _v1 + _v2
            del _v1, _v2
            _v4 = qz * qz
            _v5 = _v3 + _v4
            del _v3, _v4
            s = np.sqrt(_v5)
            del _v5
            _v6 = np.absolute(qw)
            phi = np.arctan2(s, _v6)
            del _v6
            p2 = phi * phi
            _c1 = p2 < _F1em08
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                _v7 = _F2p0 * phi
                k_else = _v7 / s
                del _v7
                k = k_else
                del k_else
            elif _n1 == _c1.shape[0]:
                _v8 = _F0p3333333333333333 * p2
                _v9 = _v8 + _F2p0
                del _v8
                _v10 = qw * qw
                _v11 = s * s
                _v12 = _v10 + _v11
                del _v10, _v11
                _v13 = np.sqrt(_v12)
                del _v12
                k_then = _v9 / _v13
                del _v13, _v9
                k = k_then
                del k_then
            else:
                s_e = np.where(_c1, _F1p0, s)
                _v14 = _F0p3333333333333333 * p2
                _v15 = _v14 + _F2p0
                del _v14
                _v16 = qw * qw
                _v17 = s * s
                _v18 = _v16 + _v17
                del _v16, _v17
                _v19 = np.sqrt(_v18)
                del _v18
                k_then = _v15 / _v19
                del _v15, _v19
                _v20 = _F2p0 * phi
                k_else = _v20 / s_e
                del _v20, s_e
                k = np.where(_c1, k_then, k_else)
                del k_else, k_then
            del _c1, _n1, p2, phi, s
            _1 = k * sg
            del k, sg
            np.multiply(_1, qx, out=w[lo:hi, 0])
            np.multiply(_1, qy, out=w[lo:hi, 1])
            np.multiply(_1, qz, out=w[lo:hi, 2])
            del _1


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
