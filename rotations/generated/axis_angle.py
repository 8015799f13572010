# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/axis_angle.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of derivations/*.py + codegen/*.py: 43682c8efc3ba9f47819fa3ccaffb465c2b4c639c4c4961be5ad7ac6941f0eda
"""Generated kernels: axis_angle_to_matrix, matrix_to_axis_angle."""
import math

import numpy as np

BLOCK = 8192

_F0p0 = np.array(0.0)
_F0p5 = np.array(0.5)
_F1p0 = np.array(1.0)
_F2p0 = np.array(2.0)
_Fm0p5 = np.array(-0.5)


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
            _v1 = np.absolute(u0)
            _v2 = np.absolute(u1)
            _v3 = np.maximum(_v1, _v2)
            del _v1, _v2
            _v4 = np.absolute(u2)
            m = np.maximum(_v3, _v4)
            del _v3, _v4
            uh0 = u0 / m
            uh1 = u1 / m
            uh2 = u2 / m
            del m
            _v5 = uh0 * uh0
            _v6 = uh1 * uh1
            _v7 = _v5 + _v6
            del _v5, _v6
            _v8 = uh2 * uh2
            _v9 = _v7 + _v8
            del _v7, _v8
            n = np.sqrt(_v9)
            del _v9
            v0 = uh0 / n
            del uh0
            v1 = uh1 / n
            del uh1
            v2 = uh2 / n
            del n, uh2
            c = np.cos(t)
            s = np.sin(t)
            _v10 = _F0p5 * t
            _v11 = np.sin(_v10)
            del _v10
            _v12 = _v11 * _v11
            del _v11
            h = _F2p0 * _v12
            del _v12
            _1 = s * v2
            _2 = h * v0
            _3 = _2 * v1
            _4 = s * v1
            _5 = _2 * v2
            del _2
            _6 = s * v0
            del s
            _v13 = h * v1
            _7 = _v13 * v2
            del _v13
            _v14 = v0 * v0
            del v0
            _v15 = h * _v14
            del _v14
            np.add(c, _v15, out=R[lo:hi, 0])
            del _v15
            np.subtract(_3, _1, out=R[lo:hi, 1])
            np.add(_4, _5, out=R[lo:hi, 2])
            np.add(_1, _3, out=R[lo:hi, 3])
            del _1, _3
            _v21 = v1 * v1
            del v1
            _v22 = h * _v21
            del _v21
            np.add(c, _v22, out=R[lo:hi, 4])
            del _v22
            np.subtract(_7, _6, out=R[lo:hi, 5])
            np.subtract(_5, _4, out=R[lo:hi, 6])
            del _4, _5
            np.add(_6, _7, out=R[lo:hi, 7])
            del _6, _7
            _v29 = v2 * v2
            del v2
            _v30 = h * _v29
            del _v29, h
            np.add(c, _v30, out=R[lo:hi, 8])
            del _v30, c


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
            _v12 = np.absolute(a0)
            _v13 = np.absolute(a1)
            _v14 = np.maximum(_v12, _v13)
            del _v12, _v13
            _v15 = np.absolute(a2)
            m = np.maximum(_v14, _v15)
            del _v14, _v15
            _c1 = m > _F0p0
            _n1 = np.count_nonzero(_c1)
            if _n1 == 0:
                e0 = _F1p0
                e1 = _F0p0
                e2 = _F0p0
                s = _F0p0
            elif _n1 == _c1.shape[0]:
                _2 = a0 / m
                _3 = a1 / m
                _4 = a2 / m
                _v16 = _2 * _2
                _v17 = _3 * _3
                _v18 = _v16 + _v17
                del _v16, _v17
                _v19 = _4 * _4
                _v20 = _v18 + _v19
                del _v18, _v19
                _5 = np.sqrt(_v20)
                del _v20
                e0_then = _2 / _5
                del _2
                e1_then = _3 / _5
                del _3
                e2_then = _4 / _5
                del _4
                s_then = _5 * m
                del _5
                e0 = e0_then
                del e0_then
                e1 = e1_then
                del e1_then
                e2 = e2_then
                del e2_then
                s = s_then
                del s_then
            else:
                m_t = np.where(_c1, m, _F1p0)
                a0_t = np.where(_c1, a0, _F1p0)
                _2 = a0_t / m_t
                del a0_t
                _3 = a1 / m_t
                _4 = a2 / m_t
                _v21 = _2 * _2
                _v22 = _3 * _3
                _v23 = _v21 + _v22
                del _v21, _v22
                _v24 = _4 * _4
                _v25 = _v23 + _v24
                del _v23, _v24
                _5 = np.sqrt(_v25)
                del _v25
                e0_then = _2 / _5
                del _2
                e1_then = _3 / _5
                del _3
                e2_then = _4 / _5
                del _4
                s_then = _5 * m_t
                del _5, m_t
                e0 = np.where(_c1, e0_then, _F1p0)
                del e0_then
                e1 = np.where(_c1, e1_then, _F0p0)
                del e1_then
                e2 = np.where(_c1, e2_then, _F0p0)
                del e2_then
                s = np.where(_c1, s_then, _F0p0)
                del s_then
            del _c1, _n1, m
            np.arctan2(s, c, out=angle[lo:hi])
            del s
            _v27 = r00 - c
            _v28 = r11 - c
            _v29 = r22 - c
            _v30 = np.stack((_v27, _v28, _v29))
            _k2 = np.argmax(_v30, axis=0)
            del _v30
            _v31 = _F0p5 * r01
            _v32 = _v31 + _v6
            del _v31, _v6
            _v33 = _v3 + _v4
            del _v3, _v4
            p0 = np.choose(_k2, (_v27, _v32, _v33))
            del _v27
            _v34 = _F0p5 * r12
            _v35 = _v34 + _v2
            del _v2, _v34
            p1 = np.choose(_k2, (_v32, _v28, _v35))
            del _v28, _v32
            p2 = np.choose(_k2, (_v33, _v35, _v29))
            del _v29, _v33, _v35
            p_a = np.choose(_k2, (a0, a1, a2))
            del _k2, a0, a1, a2
            _v36 = p0 * p0
            _v37 = p1 * p1
            _v38 = _v36 + _v37
            del _v36, _v37
            _v39 = p2 * p2
            _v40 = _v38 + _v39
            del _v38, _v39
            p_norm = np.sqrt(_v40)
            del _v40
            _c3 = c < _Fm0p5
            del c
            _n3 = np.count_nonzero(_c3)
            if _n3 == 0:
                v0 = e0
                v1 = e1
                v2 = e2
            elif _n3 == _c3.shape[0]:
                _v41 = np.copysign(_F1p0, p_a)
                _7 = _v41 / p_norm
                del _v41
                v0_then = _7 * p0
                v1_then = _7 * p1
                v2_then = _7 * p2
                del _7
                v0 = v0_then
                del v0_then
                v1 = v1_then
                del v1_then
                v2 = v2_then
                del v2_then
            else:
                p_norm_t = np.where(_c3, p_norm, _F1p0)
                _v42 = np.copysign(_F1p0, p_a)
                _7 = _v42 / p_norm_t
                del _v42, p_norm_t
                v0_then = _7 * p0
                v1_then = _7 * p1
                v2_then = _7 * p2
                del _7
                v0 = np.where(_c3, v0_then, e0)
                del v0_then
                v1 = np.where(_c3, v1_then, e1)
                del v1_then
                v2 = np.where(_c3, v2_then, e2)
                del v2_then
            del _c3, _n3, e0, e1, e2, p0, p1, p2, p_a, p_norm
            axis[lo:hi, 0] = v0
            axis[lo:hi, 1] = v1
            axis[lo:hi, 2] = v2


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
