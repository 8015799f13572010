# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/so3.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 43682c8efc3ba9f47819fa3ccaffb465c2b4c639c4c4961be5ad7ac6941f0eda
"""Generated kernels: hat, exp_map, log_map, rotation_residual."""
import math

import numpy as np

BLOCK = 8192

_F0p041666666666666664 = np.array(0.041666666666666664)
_F0p16666666666666666 = np.array(0.16666666666666666)
_F0p5 = np.array(0.5)
_F1em08 = np.array(1e-08)
_F1p0 = np.array(1.0)
_F2p0 = np.array(2.0)
_Fm0p5 = np.array(-0.5)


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
            np.negative(w2, out=S[lo:hi, 1])
            np.negative(w0, out=S[lo:hi, 5])
            np.negative(w1, out=S[lo:hi, 6])
            S[lo:hi, 0] = 0
            S[lo:hi, 2] = w1
            S[lo:hi, 3] = w2
            S[lo:hi, 4] = 0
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
            _v1 = w0 * w0
            _v2 = w1 * w1
            _v3 = _v1 + _v2
            _v4 = w2 * w2
            t2 = _v3 + _v4
            del _v3
            _c1 = t2 < _F1em08
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                _1 = np.sqrt(t2)
                _v5 = np.sin(_1)
                A_else = _v5 / _1
                del _v5
                _v6 = _F0p5 * _1
                del _1
                _v7 = np.sin(_v6)
                del _v6
                _v8 = _v7 * _v7
                del _v7
                _v9 = _F2p0 * _v8
                del _v8
                B_else = _v9 / t2
                del _v9
                A = A_else
                del A_else
                B = B_else
                del B_else
            elif _n1 == _c1.shape[0]:
                _v10 = _F0p16666666666666666 * t2
                A_then = _F1p0 - _v10
                del _v10
                _v11 = _F0p041666666666666664 * t2
                B_then = _F0p5 - _v11
                del _v11
                A = A_then
                del A_then
                B = B_then
                del B_then
            else:
                t2_e = np.where(_c1, _F1p0, t2)
                _v12 = _F0p16666666666666666 * t2
                A_then = _F1p0 - _v12
                del _v12
                _v13 = _F0p041666666666666664 * t2
                B_then = _F0p5 - _v13
                del _v13
                _1 = np.sqrt(t2_e)
                _v14 = np.sin(_1)
                A_else = _v14 / _1
                del _v14
                _v15 = _F0p5 * _1
                del _1
                _v16 = np.sin(_v15)
                del _v15
                _v17 = _v16 * _v16
                del _v16
                _v18 = _F2p0 * _v17
                del _v17
                B_else = _v18 / t2_e
                del _v18, t2_e
                A = np.where(_c1, A_then, A_else)
                del A_else, A_then
                B = np.where(_c1, B_then, B_else)
                del B_else, B_then
            del _c1, _n1, t2
            _4 = A * w2
            _5 = A * w1
            _6 = B * w0
            _8 = A * w0
            del A
            _v19 = -_v2
            del _v2
            _v20 = _v19 - _v4
            _v21 = B * _v20
            del _v20
            np.add(_v21, _F1p0, out=R[lo:hi, 0])
            del _v21
            _v23 = _6 * w1
            np.subtract(_v23, _4, out=R[lo:hi, 1])
            _v25 = _6 * w2
            del _6
            np.add(_5, _v25, out=R[lo:hi, 2])
            np.add(_4, _v23, out=R[lo:hi, 3])
            del _4, _v23
            _v28 = -_v4
            del _v4
            _v29 = _v28 - _v1
            del _v28
            _v30 = B * _v29
            del _v29
            np.add(_v30, _F1p0, out=R[lo:hi, 4])
            del _v30
            _v32 = B * w1
            _v33 = _v32 * w2
            del _v32
            np.subtract(_v33, _8, out=R[lo:hi, 5])
            np.subtract(_v25, _5, out=R[lo:hi, 6])
            del _5, _v25
            np.add(_v33, _8, out=R[lo:hi, 7])
            del _8, _v33
            _v37 = _v19 - _v1
            del _v1, _v19
            _v38 = B * _v37
            del B, _v37
            np.add(_v38, _F1p0, out=R[lo:hi, 8])
            del _v38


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
            _v1 = _Fm0p5 * r12
            _v2 = _F0p5 * r21
            a0 = _v1 + _v2
            del _v1
            _v3 = _F0p5 * r02
            _v4 = _F0p5 * r20
            a1 = _v3 - _v4
            _v5 = _Fm0p5 * r01
            _v6 = _F0p5 * r10
            a2 = _v5 + _v6
            del _v5
            _v7 = _F0p5 * r00
            _v8 = _F0p5 * r11
            _v9 = _v7 + _v8
            del _v7, _v8
            _v10 = _F0p5 * r22
            _v11 = _v9 + _v10
            del _v10, _v9
            c = _v11 - _F0p5
            del _v11
            _v12 = a0 * a0
            _v13 = a1 * a1
            _v14 = _v12 + _v13
            del _v12, _v13
            _v15 = a2 * a2
            _v16 = _v14 + _v15
            del _v14, _v15
            s = np.sqrt(_v16)
            del _v16
            theta_ = np.arctan2(s, c)
            t2 = theta_ * theta_
            _v17 = c < _Fm0p5
            _v18 = t2 < _F1em08
            _c1 = _v17 | _v18
            del _v18
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                k_else = theta_ / s
                k = k_else
                del k_else
            elif _n1 == _c1.shape[0]:
                _v19 = _F0p16666666666666666 * t2
                k_then = _v19 + _F1p0
                del _v19
                k = k_then
                del k_then
            else:
                s_e = np.where(_c1, _F1p0, s)
                _v20 = _F0p16666666666666666 * t2
                k_then = _v20 + _F1p0
                del _v20
                k_else = theta_ / s_e
                del s_e
                k = np.where(_c1, k_then, k_else)
                del k_else, k_then
            del _c1, _n1, s, t2
            _v22 = r00 - c
            _v23 = r11 - c
            _v24 = r22 - c
            del c
            _v25 = np.stack((_v22, _v23, _v24))
            _k2 = np.argmax(_v25, axis=0)
            del _v25
            _v26 = _F0p5 * r01
            _v27 = _v26 + _v6
            del _v26, _v6
            _v28 = _v3 + _v4
            del _v3, _v4
            p0 = np.choose(_k2, (_v22, _v27, _v28))
            del _v22
            _v29 = _F0p5 * r12
            _v30 = _v29 + _v2
            del _v2, _v29
            p1 = np.choose(_k2, (_v27, _v23, _v30))
            del _v23, _v27
            p2 = np.choose(_k2, (_v28, _v30, _v24))
            del _v24, _v28, _v30
            p_a = np.choose(_k2, (a0, a1, a2))
            del _k2
            _v31 = p0 * p0
            _v32 = p1 * p1
            _v33 = _v31 + _v32
            del _v31, _v32
            _v34 = p2 * p2
            _v35 = _v33 + _v34
            del _v33, _v34
            p_norm = np.sqrt(_v35)
            del _v35
            _n3 = np.count_nonzero(_v17)
            if _n3 == 0:
                w0_else = a0 * k
                w1_else = a1 * k
                w2_else = a2 * k
                w0 = w0_else
                del w0_else
                w1 = w1_else
                del w1_else
                w2 = w2_else
                del w2_else
            elif _n3 == _v17.shape[0]:
                _v36 = np.copysign(_F1p0, p_a)
                _v37 = theta_ * _v36
                del _v36
                _1 = _v37 / p_norm
                del _v37
                w0_then = _1 * p0
                w1_then = _1 * p1
                w2_then = _1 * p2
                del _1
                w0 = w0_then
                del w0_then
                w1 = w1_then
                del w1_then
                w2 = w2_then
                del w2_then
            else:
                p_norm_t = np.where(_v17, p_norm, _F1p0)
                _v38 = np.copysign(_F1p0, p_a)
                _v39 = theta_ * _v38
                del _v38
                _1 = _v39 / p_norm_t
                del _v39, p_norm_t
                w0_then = _1 * p0
                w1_then = _1 * p1
                w2_then = _1 * p2
                del _1
                w0_else = a0 * k
                w1_else = a1 * k
                w2_else = a2 * k
                w0 = np.where(_v17, w0_then, w0_else)
                del w0_else, w0_then
                w1 = np.where(_v17, w1_then, w1_else)
                del w1_else, w1_then
                w2 = np.where(_v17, w2_then, w2_else)
                del w2_else, w2_then
            del _n3, _v17, a0, a1, a2, k, p0, p1, p2, p_a, p_norm, theta_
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
            _v1 = r00 * r10
            _v2 = r01 * r11
            _v3 = _v1 + _v2
            del _v1, _v2
            _v4 = r02 * r12
            _v5 = _v3 + _v4
            del _v3, _v4
            _v6 = _v5 * _v5
            del _v5
            _v7 = _F2p0 * _v6
            del _v6
            _v8 = r00 * r20
            _v9 = r01 * r21
            _v10 = _v8 + _v9
            del _v8, _v9
            _v11 = r02 * r22
            _v12 = _v10 + _v11
            del _v10, _v11
            _v13 = _v12 * _v12
            del _v12
            _v14 = _F2p0 * _v13
            del _v13
            _v15 = _v7 + _v14
            del _v14, _v7
            _v16 = r10 * r20
            _v17 = r11 * r21
            _v18 = _v16 + _v17
            del _v16, _v17
            _v19 = r12 * r22
            _v20 = _v18 + _v19
            del _v18, _v19
            _v21 = _v20 * _v20
            del _v20
            _v22 = _F2p0 * _v21
            del _v21
            _v23 = _v15 + _v22
            del _v15, _v22
            _v24 = r00 * r00
            _v25 = r01 * r01
            _v26 = _v24 + _v25
            del _v24, _v25
            _v27 = r02 * r02
            _v28 = _v26 + _v27
            del _v26, _v27
            _v29 = _v28 - _F1p0
            del _v28
            _v30 = _v29 * _v29
            del _v29
            _v31 = _v23 + _v30
            del _v23, _v30
            _v32 = r10 * r10
            _v33 = r11 * r11
            _v34 = _v32 + _v33
            del _v32, _v33
            _v35 = r12 * r12
            _v36 = _v34 + _v35
            del _v34, _v35
            _v37 = _v36 - _F1p0
            del _v36
            _v38 = _v37 * _v37
            del _v37
            _v39 = _v31 + _v38
            del _v31, _v38
            _v40 = r20 * r20
            _v41 = r21 * r21
            _v42 = _v40 + _v41
            del _v40, _v41
            _v43 = r22 * r22
            _v44 = _v42 + _v43
            del _v42, _v43
            _v45 = _v44 - _F1p0
            del _v44
            _v46 = _v45 * _v45
            del _v45
            _v47 = _v39 + _v46
            del _v39, _v46
            np.sqrt(_v47, out=err[lo:hi])
            del _v47
            _v49 = r00 * r11
            _v50 = _v49 * r22
            del _v49
            _v51 = r00 * r12
            _v52 = _v51 * r21
            del _v51
            _v53 = _v50 - _v52
            del _v50, _v52
            _v54 = r01 * r10
            _v55 = _v54 * r22
            del _v54
            _v56 = _v53 - _v55
            del _v53, _v55
            _v57 = r01 * r12
            _v58 = _v57 * r20
            del _v57
            _v59 = _v56 + _v58
            del _v56, _v58
            _v60 = r02 * r10
            _v61 = _v60 * r21
            del _v60
            _v62 = _v59 + _v61
            del _v59, _v61
            _v63 = r02 * r11
            _v64 = _v63 * r20
            del _v63
            np.subtract(_v62, _v64, out=det[lo:hi])
            del _v62, _v64


def rotation_residual_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """(|R R^T - I|_F, det R) Single-input path (floats in, one tuple of floats per output)."""
    return (math.sqrt(2*(r00*r10 + r01*r11 + r02*r12)**2 + 2*(r00*r20 + r01*r21 + r02*r22)**2 + 2*(r10*r20 + r11*r21 + r12*r22)**2 + (r00**2 + r01**2 + r02**2 - 1)**2 + (r10**2 + r11**2 + r12**2 - 1)**2 + (r20**2 + r21**2 + r22**2 - 1)**2),), (r00*r11*r22 - r00*r12*r21 - r01*r10*r22 + r01*r12*r20 + r02*r10*r21 - r02*r11*r20,)
