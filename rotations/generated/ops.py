# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/ops.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): be6b17d46568ca64b3cd72e52c7e827b9f571ec8c3b02809f9add262ac3245b8
# sha256 of this file without this line: 6d8d03276143977ec33f230de5af78dbcc63bc51b0f93d5e82d928295d9e1d01
"""Generated kernels: quat_compose, quat_inverse, quat_apply, quat_apply_inverse, quat_slerp, quat_magnitude, quat_normalize, quat_mean_matrix, quat_mean_matrix_unweighted, attitude_profile, davenport_matrix, align_residual, polar_rotation, uniform_quat, shortest_arc."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, NonZero, Rescaled, Signature, screen_one, screen_value

BLOCK = 512
SUM_BLOCK = 64


@jit
def quat_compose(p, q, r, atol=ATOL):
    """r = +-(p q)/|p q|: the Hamilton product renormalised (to first order in |pq|^2 - 1), sign chosen so that w >= 0.

    Batch path. Inputs p (n, 4), q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (p: Finite; q: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.compose_kernel``.
    """
    rows = p.shape[0]
    bad = 0
    p_b = np.empty((4, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    r_b = np.empty((4, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                p_b[col, j] = p[i, col]
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(p_b[0, j]) < math.inf) & (abs(p_b[1, j]) < math.inf) & (abs(p_b[2, j]) < math.inf) & (abs(p_b[3, j]) < math.inf) & (abs(q_b[0, j]) < math.inf) & (abs(q_b[1, j]) < math.inf) & (abs(q_b[2, j]) < math.inf) & (abs(q_b[3, j]) < math.inf))
        for j in range(block):
            pw = p_b[0, j]
            px = p_b[1, j]
            py = p_b[2, j]
            pz = p_b[3, j]
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            h0 = pw*qw - px*qx - py*qy - pz*qz
            h1 = pw*qx + px*qw + py*qz - pz*qy
            h2 = pw*qy - px*qz + py*qw + pz*qx
            h3 = pw*qz + px*qy - py*qx + pz*qw
            h_sg = math.copysign(1.0, h0)
            hn0_p = h0*h0
            hn0_e = _trig.fma(h0, h0, -hn0_p)
            hn1_p = h1*h1
            hn1_e = _trig.fma(h1, h1, -hn1_p)
            hn2_p = h2*h2
            hn2_e = _trig.fma(h2, h2, -hn2_p)
            hn3_p = h3*h3
            hn3_e = _trig.fma(h3, h3, -hn3_p)
            hns0_s = hn0_p + hn1_p
            hns0_bb = -hn0_p + hns0_s
            hns0_t1 = -hns0_bb + hns0_s
            hns0_t2 = hn0_p - hns0_t1
            hns0_t3 = hn1_p - hns0_bb
            hns0_e = hns0_t2 + hns0_t3
            hns1_s = hn2_p + hns0_s
            hns1_bb = -hns0_s + hns1_s
            hns1_t1 = -hns1_bb + hns1_s
            hns1_t2 = hns0_s - hns1_t1
            hns1_t3 = hn2_p - hns1_bb
            hns1_e = hns1_t2 + hns1_t3
            hns2_s = hn3_p + hns1_s
            hns2_bb = -hns1_s + hns2_s
            hns2_t1 = -hns2_bb + hns2_s
            hns2_t2 = hns1_s - hns2_t1
            hns2_t3 = hn3_p - hns2_bb
            hns2_e = hns2_t2 + hns2_t3
            hn_l0 = hn0_e + hn1_e
            hn_l1 = hn2_e + hn_l0
            hn_l2 = hn3_e + hn_l1
            hn_l3 = hn_l2 + hns0_e
            hn_l4 = hn_l3 + hns1_e
            hn_lo = hn_l4 + hns2_e
            h_off = hns2_s - 1
            h_dev = h_off + hn_lo
            h_half = (1/2)*h_dev
            hc0 = h0*h_half
            hc1 = h1*h_half
            hc2 = h2*h_half
            hc3 = h3*h_half
            h_norm = h_sg/math.sqrt(hns2_s)
            _c1 = (abs(h_dev) <= 1/1073741824)
            r0_then = h_sg*(h0 - hc0)
            r1_then = h_sg*(h1 - hc1)
            r2_then = h_sg*(h2 - hc2)
            r3_then = h_sg*(h3 - hc3)
            r0_else = h0*h_norm
            r1_else = h1*h_norm
            r2_else = h2*h_norm
            r3_else = h3*h_norm
            r0 = r0_then if _c1 else r0_else
            r1 = r1_then if _c1 else r1_else
            r2 = r2_then if _c1 else r2_else
            r3 = r3_then if _c1 else r3_else
            r_b[0, j] = r0
            r_b[1, j] = r1
            r_b[2, j] = r2
            r_b[3, j] = r3
        for j in range(block):
            i = lo + j
            for col in range(4):
                r[i, col] = r_b[col, j]
    return bad


def quat_compose_scalar(pw, px, py, pz, qw, qx, qy, qz):
    """r = +-(p q)/|p q|: the Hamilton product renormalised (to first order in |pq|^2 - 1), sign chosen so that w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    h0 = pw*qw - px*qx - py*qy - pz*qz
    h1 = pw*qx + px*qw + py*qz - pz*qy
    h2 = pw*qy - px*qz + py*qw + pz*qx
    h3 = pw*qz + px*qy - py*qx + pz*qw
    h_sg = math.copysign(1.0, h0)
    hn0_p = h0*h0
    hn0_e = _trig.fma(h0, h0, -hn0_p)
    hn1_p = h1*h1
    hn1_e = _trig.fma(h1, h1, -hn1_p)
    hn2_p = h2*h2
    hn2_e = _trig.fma(h2, h2, -hn2_p)
    hn3_p = h3*h3
    hn3_e = _trig.fma(h3, h3, -hn3_p)
    hns0_s = hn0_p + hn1_p
    hns0_bb = -hn0_p + hns0_s
    hns0_t1 = -hns0_bb + hns0_s
    hns0_t2 = hn0_p - hns0_t1
    hns0_t3 = hn1_p - hns0_bb
    hns0_e = hns0_t2 + hns0_t3
    hns1_s = hn2_p + hns0_s
    hns1_bb = -hns0_s + hns1_s
    hns1_t1 = -hns1_bb + hns1_s
    hns1_t2 = hns0_s - hns1_t1
    hns1_t3 = hn2_p - hns1_bb
    hns1_e = hns1_t2 + hns1_t3
    hns2_s = hn3_p + hns1_s
    hns2_bb = -hns1_s + hns2_s
    hns2_t1 = -hns2_bb + hns2_s
    hns2_t2 = hns1_s - hns2_t1
    hns2_t3 = hn3_p - hns2_bb
    hns2_e = hns2_t2 + hns2_t3
    hn_l0 = hn0_e + hn1_e
    hn_l1 = hn2_e + hn_l0
    hn_l2 = hn3_e + hn_l1
    hn_l3 = hn_l2 + hns0_e
    hn_l4 = hn_l3 + hns1_e
    hn_lo = hn_l4 + hns2_e
    h_off = hns2_s - 1
    h_dev = h_off + hn_lo
    h_half = (1/2)*h_dev
    hc0 = h0*h_half
    hc1 = h1*h_half
    hc2 = h2*h_half
    hc3 = h3*h_half
    h_norm = h_sg/math.sqrt(hns2_s)
    if (abs(h_dev) <= 1/1073741824):
        r0 = h_sg*(h0 - hc0)
        r1 = h_sg*(h1 - hc1)
        r2 = h_sg*(h2 - hc2)
        r3 = h_sg*(h3 - hc3)
    else:
        r0 = h0*h_norm
        r1 = h1*h_norm
        r2 = h2*h_norm
        r3 = h3*h_norm
    return (r0, r1, r2, r3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_compose_scalar_jit = jit(quat_compose_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_compose_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_compose_single(p, q, atol, r):
    """r = +-(p q)/|p q|: the Hamilton product renormalised (to first order in |pq|^2 - 1), sign chosen so that w >= 0.

    Single-input path, compiled. Inputs p (4,), q (4,), screened by their rules; outputs r (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(p, 4, _quat_compose_plan[0], atol) and screen_one(q, 4, _quat_compose_plan[1], atol)):
        return False
    res = quat_compose_scalar_jit(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3])
    r[0] = res[0][0]
    r[1] = res[0][1]
    r[2] = res[0][2]
    r[3] = res[0][3]
    return True



@jit
def quat_inverse(q, r, atol=ATOL):
    """q* = (w, -x, -y, -z): the inverse of a unit quaternion (w >= 0 is kept).

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.inverse_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(q[i, 0]) < math.inf) & (abs(q[i, 1]) < math.inf) & (abs(q[i, 2]) < math.inf) & (abs(q[i, 3]) < math.inf))
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        r[i, 0] = qw
        r[i, 1] = -qx
        r[i, 2] = -qy
        r[i, 3] = -qz
    return bad


def quat_inverse_scalar(qw, qx, qy, qz):
    """q* = (w, -x, -y, -z): the inverse of a unit quaternion (w >= 0 is kept). Single-input path (floats in, one tuple of floats per output)."""
    return (qw, -qx, -qy, -qz),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_inverse_scalar_jit = jit(quat_inverse_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_inverse_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_inverse_single(q, atol, r):
    """q* = (w, -x, -y, -z): the inverse of a unit quaternion (w >= 0 is kept).

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs r (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_inverse_plan[0], atol)):
        return False
    res = quat_inverse_scalar_jit(q[0], q[1], q[2], q[3])
    r[0] = res[0][0]
    r[1] = res[0][1]
    r[2] = res[0][2]
    r[3] = res[0][3]
    return True



@jit
def quat_apply(q, v, u, atol=ATOL):
    """v' = R(q) v = q (0, v) q* / |q|^2 (the vector rotated by q; |q|^2 - 1 exact, the scale joining the last product).

    Batch path. Inputs q (n, 4), v (n, 3) (rows flattened C-order); outputs u (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; v: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.apply_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    v_b = np.empty((3, BLOCK + 8))
    u_b = np.empty((3, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
            for col in range(3):
                v_b[col, j] = v[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) < math.inf) & (abs(q_b[1, j]) < math.inf) & (abs(q_b[2, j]) < math.inf) & (abs(q_b[3, j]) < math.inf) & (abs(v_b[0, j]) < 1e+300) & (abs(v_b[1, j]) < 1e+300) & (abs(v_b[2, j]) < 1e+300))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            x0 = v_b[0, j]
            x1 = v_b[1, j]
            x2 = v_b[2, j]
            sp0_t = qw + 100663296.0
            sp0_h = sp0_t - 100663296.0
            sp0_l = qw - sp0_h
            sqE00 = sp0_h*sp0_h
            sqC01 = sp0_l*(qw + sp0_h)
            sp1_t = qx + 100663296.0
            sp1_h = sp1_t - 100663296.0
            sp1_l = qx - sp1_h
            sqE02 = sp1_h*sp1_h
            sqC03 = sp1_l*(qx + sp1_h)
            sp2_t = qy + 100663296.0
            sp2_h = sp2_t - 100663296.0
            sp2_l = qy - sp2_h
            sqE04 = sp2_h*sp2_h
            sqC05 = sp2_l*(qy + sp2_h)
            sp3_t = qz + 100663296.0
            sp3_h = sp3_t - 100663296.0
            sp3_l = qz - sp3_h
            sqE06 = sp3_h*sp3_h
            sqC07 = sp3_l*(qz + sp3_h)
            sE08 = sqE00 + sqE02
            sC09 = sqC01 + sqC03
            sE10 = sqE04 + sqE06
            sC11 = sqC05 + sqC07
            sE12 = sE08 + sE10
            sC13 = sC09 + sC11
            n1_14 = sE12 - 1
            d15 = n1_14 + sC13
            neg_g = -d15/(sC13 + sE12)
            sE16 = sE08 - sE10
            sC17 = sC09 - sC11
            m0 = sC17 + sE16
            p18 = 2*qx*qy
            p19 = 2*qw*qz
            m1 = p18 - p19
            p20 = 2*qx*qz
            p21 = 2*qw*qy
            m2 = p20 + p21
            m3 = p18 + p19
            sE22 = sqE00 - sqE02
            sC23 = sqC01 - sqC03
            sE24 = sqE04 - sqE06
            sC25 = sqC05 - sqC07
            sE26 = sE22 + sE24
            sC27 = sC23 + sC25
            m4 = sC27 + sE26
            p28 = 2*qy*qz
            p29 = 2*qw*qx
            m5 = p28 - p29
            m6 = p20 - p21
            m7 = p28 + p29
            sE30 = sE22 - sE24
            sC31 = sC23 - sC25
            m8 = sC31 + sE30
            ab0 = m0*x0 + m1*x1
            c0 = m2*x2
            ck0 = c0 + neg_g*(ab0 + c0)
            ab1 = m3*x0 + m4*x1
            c1 = m5*x2
            ck1 = c1 + neg_g*(ab1 + c1)
            ab2 = m6*x0 + m7*x1
            c2 = m8*x2
            ck2 = c2 + neg_g*(ab2 + c2)
            u_b[0, j] = ab0 + ck0
            u_b[1, j] = ab1 + ck1
            u_b[2, j] = ab2 + ck2
        for j in range(block):
            i = lo + j
            for col in range(3):
                u[i, col] = u_b[col, j]
    return bad


def quat_apply_scalar(qw, qx, qy, qz, x0, x1, x2):
    """v' = R(q) v = q (0, v) q* / |q|^2 (the vector rotated by q; |q|^2 - 1 exact, the scale joining the last product). Single-input path (floats in, one tuple of floats per output)."""
    sp0_t = qw + 100663296.0
    sp0_h = sp0_t - 100663296.0
    sp0_l = qw - sp0_h
    sqE00 = sp0_h*sp0_h
    sqC01 = sp0_l*(qw + sp0_h)
    sp1_t = qx + 100663296.0
    sp1_h = sp1_t - 100663296.0
    sp1_l = qx - sp1_h
    sqE02 = sp1_h*sp1_h
    sqC03 = sp1_l*(qx + sp1_h)
    sp2_t = qy + 100663296.0
    sp2_h = sp2_t - 100663296.0
    sp2_l = qy - sp2_h
    sqE04 = sp2_h*sp2_h
    sqC05 = sp2_l*(qy + sp2_h)
    sp3_t = qz + 100663296.0
    sp3_h = sp3_t - 100663296.0
    sp3_l = qz - sp3_h
    sqE06 = sp3_h*sp3_h
    sqC07 = sp3_l*(qz + sp3_h)
    sE08 = sqE00 + sqE02
    sC09 = sqC01 + sqC03
    sE10 = sqE04 + sqE06
    sC11 = sqC05 + sqC07
    sE12 = sE08 + sE10
    sC13 = sC09 + sC11
    n1_14 = sE12 - 1
    d15 = n1_14 + sC13
    neg_g = -d15/(sC13 + sE12)
    sE16 = sE08 - sE10
    sC17 = sC09 - sC11
    m0 = sC17 + sE16
    p18 = 2*qx*qy
    p19 = 2*qw*qz
    m1 = p18 - p19
    p20 = 2*qx*qz
    p21 = 2*qw*qy
    m2 = p20 + p21
    m3 = p18 + p19
    sE22 = sqE00 - sqE02
    sC23 = sqC01 - sqC03
    sE24 = sqE04 - sqE06
    sC25 = sqC05 - sqC07
    sE26 = sE22 + sE24
    sC27 = sC23 + sC25
    m4 = sC27 + sE26
    p28 = 2*qy*qz
    p29 = 2*qw*qx
    m5 = p28 - p29
    m6 = p20 - p21
    m7 = p28 + p29
    sE30 = sE22 - sE24
    sC31 = sC23 - sC25
    m8 = sC31 + sE30
    ab0 = m0*x0 + m1*x1
    c0 = m2*x2
    ck0 = c0 + neg_g*(ab0 + c0)
    ab1 = m3*x0 + m4*x1
    c1 = m5*x2
    ck1 = c1 + neg_g*(ab1 + c1)
    ab2 = m6*x0 + m7*x1
    c2 = m8*x2
    ck2 = c2 + neg_g*(ab2 + c2)
    return (ab0 + ck0, ab1 + ck1, ab2 + ck2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_apply_scalar_jit = jit(quat_apply_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_apply_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([1e+300], np.float64)),)


@jit
def quat_apply_single(q, v, atol, u):
    """v' = R(q) v = q (0, v) q* / |q|^2 (the vector rotated by q; |q|^2 - 1 exact, the scale joining the last product).

    Single-input path, compiled. Inputs q (4,), v (3,), screened by their rules; outputs u (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_apply_plan[0], atol) and screen_one(v, 3, _quat_apply_plan[1], atol)):
        return False
    res = quat_apply_scalar_jit(q[0], q[1], q[2], q[3], v[0], v[1], v[2])
    u[0] = res[0][0]
    u[1] = res[0][1]
    u[2] = res[0][2]
    return True



@jit
def quat_apply_inverse(q, v, u, atol=ATOL):
    """v' = R(q)^T v = q* (0, v) q / |q|^2 (the vector rotated by the inverse of q; as quat_apply).

    Batch path. Inputs q (n, 4), v (n, 3) (rows flattened C-order); outputs u (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; v: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.apply_inverse_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    v_b = np.empty((3, BLOCK + 8))
    u_b = np.empty((3, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
            for col in range(3):
                v_b[col, j] = v[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) < math.inf) & (abs(q_b[1, j]) < math.inf) & (abs(q_b[2, j]) < math.inf) & (abs(q_b[3, j]) < math.inf) & (abs(v_b[0, j]) < 1e+300) & (abs(v_b[1, j]) < 1e+300) & (abs(v_b[2, j]) < 1e+300))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            x0 = v_b[0, j]
            x1 = v_b[1, j]
            x2 = v_b[2, j]
            sp0_t = qw + 100663296.0
            sp0_h = sp0_t - 100663296.0
            sp0_l = qw - sp0_h
            sqE00 = sp0_h*sp0_h
            sqC01 = sp0_l*(qw + sp0_h)
            sp1_t = qx + 100663296.0
            sp1_h = sp1_t - 100663296.0
            sp1_l = qx - sp1_h
            sqE02 = sp1_h*sp1_h
            sqC03 = sp1_l*(qx + sp1_h)
            sp2_t = qy + 100663296.0
            sp2_h = sp2_t - 100663296.0
            sp2_l = qy - sp2_h
            sqE04 = sp2_h*sp2_h
            sqC05 = sp2_l*(qy + sp2_h)
            sp3_t = qz + 100663296.0
            sp3_h = sp3_t - 100663296.0
            sp3_l = qz - sp3_h
            sqE06 = sp3_h*sp3_h
            sqC07 = sp3_l*(qz + sp3_h)
            sE08 = sqE00 + sqE02
            sC09 = sqC01 + sqC03
            sE10 = sqE04 + sqE06
            sC11 = sqC05 + sqC07
            sE12 = sE08 + sE10
            sC13 = sC09 + sC11
            n1_14 = sE12 - 1
            d15 = n1_14 + sC13
            neg_g = -d15/(sC13 + sE12)
            sE16 = sE08 - sE10
            sC17 = sC09 - sC11
            m0 = sC17 + sE16
            p18 = 2*qx*qy
            p19 = 2*qw*qz
            m1 = p18 - p19
            p20 = 2*qx*qz
            p21 = 2*qw*qy
            m2 = p20 + p21
            m3 = p18 + p19
            sE22 = sqE00 - sqE02
            sC23 = sqC01 - sqC03
            sE24 = sqE04 - sqE06
            sC25 = sqC05 - sqC07
            sE26 = sE22 + sE24
            sC27 = sC23 + sC25
            m4 = sC27 + sE26
            p28 = 2*qy*qz
            p29 = 2*qw*qx
            m5 = p28 - p29
            m6 = p20 - p21
            m7 = p28 + p29
            sE30 = sE22 - sE24
            sC31 = sC23 - sC25
            m8 = sC31 + sE30
            ab0 = m0*x0 + m3*x1
            c0 = m6*x2
            ck0 = c0 + neg_g*(ab0 + c0)
            ab1 = m1*x0 + m4*x1
            c1 = m7*x2
            ck1 = c1 + neg_g*(ab1 + c1)
            ab2 = m2*x0 + m5*x1
            c2 = m8*x2
            ck2 = c2 + neg_g*(ab2 + c2)
            u_b[0, j] = ab0 + ck0
            u_b[1, j] = ab1 + ck1
            u_b[2, j] = ab2 + ck2
        for j in range(block):
            i = lo + j
            for col in range(3):
                u[i, col] = u_b[col, j]
    return bad


def quat_apply_inverse_scalar(qw, qx, qy, qz, x0, x1, x2):
    """v' = R(q)^T v = q* (0, v) q / |q|^2 (the vector rotated by the inverse of q; as quat_apply). Single-input path (floats in, one tuple of floats per output)."""
    sp0_t = qw + 100663296.0
    sp0_h = sp0_t - 100663296.0
    sp0_l = qw - sp0_h
    sqE00 = sp0_h*sp0_h
    sqC01 = sp0_l*(qw + sp0_h)
    sp1_t = qx + 100663296.0
    sp1_h = sp1_t - 100663296.0
    sp1_l = qx - sp1_h
    sqE02 = sp1_h*sp1_h
    sqC03 = sp1_l*(qx + sp1_h)
    sp2_t = qy + 100663296.0
    sp2_h = sp2_t - 100663296.0
    sp2_l = qy - sp2_h
    sqE04 = sp2_h*sp2_h
    sqC05 = sp2_l*(qy + sp2_h)
    sp3_t = qz + 100663296.0
    sp3_h = sp3_t - 100663296.0
    sp3_l = qz - sp3_h
    sqE06 = sp3_h*sp3_h
    sqC07 = sp3_l*(qz + sp3_h)
    sE08 = sqE00 + sqE02
    sC09 = sqC01 + sqC03
    sE10 = sqE04 + sqE06
    sC11 = sqC05 + sqC07
    sE12 = sE08 + sE10
    sC13 = sC09 + sC11
    n1_14 = sE12 - 1
    d15 = n1_14 + sC13
    neg_g = -d15/(sC13 + sE12)
    sE16 = sE08 - sE10
    sC17 = sC09 - sC11
    m0 = sC17 + sE16
    p18 = 2*qx*qy
    p19 = 2*qw*qz
    m1 = p18 - p19
    p20 = 2*qx*qz
    p21 = 2*qw*qy
    m2 = p20 + p21
    m3 = p18 + p19
    sE22 = sqE00 - sqE02
    sC23 = sqC01 - sqC03
    sE24 = sqE04 - sqE06
    sC25 = sqC05 - sqC07
    sE26 = sE22 + sE24
    sC27 = sC23 + sC25
    m4 = sC27 + sE26
    p28 = 2*qy*qz
    p29 = 2*qw*qx
    m5 = p28 - p29
    m6 = p20 - p21
    m7 = p28 + p29
    sE30 = sE22 - sE24
    sC31 = sC23 - sC25
    m8 = sC31 + sE30
    ab0 = m0*x0 + m3*x1
    c0 = m6*x2
    ck0 = c0 + neg_g*(ab0 + c0)
    ab1 = m1*x0 + m4*x1
    c1 = m7*x2
    ck1 = c1 + neg_g*(ab1 + c1)
    ab2 = m2*x0 + m5*x1
    c2 = m8*x2
    ck2 = c2 + neg_g*(ab2 + c2)
    return (ab0 + ck0, ab1 + ck1, ab2 + ck2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_apply_inverse_scalar_jit = jit(quat_apply_inverse_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_apply_inverse_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([1e+300], np.float64)),)


@jit
def quat_apply_inverse_single(q, v, atol, u):
    """v' = R(q)^T v = q* (0, v) q / |q|^2 (the vector rotated by the inverse of q; as quat_apply).

    Single-input path, compiled. Inputs q (4,), v (3,), screened by their rules; outputs u (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_apply_inverse_plan[0], atol) and screen_one(v, 3, _quat_apply_inverse_plan[1], atol)):
        return False
    res = quat_apply_inverse_scalar_jit(q[0], q[1], q[2], q[3], v[0], v[1], v[2])
    u[0] = res[0][0]
    u[1] = res[0][1]
    u[2] = res[0][2]
    return True



@jit
def quat_slerp(p, q, t, r, atol=ATOL):
    """p exp(t log(+-p* q)) on the shorter arc, renormalised with w >= 0.

    Batch path. Inputs p (n, 4), q (n, 4), t (n,) (rows flattened C-order); outputs r (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (p: Finite; q: Finite; t: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.slerp_kernel``.
    """
    rows = p.shape[0]
    bad = 0
    p_b = np.empty((4, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    r_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((11, BLOCK + 8))
    cross_bool_b = np.empty((1, BLOCK + 8), np.bool_)
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                p_b[col, j] = p[i, col]
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            i = lo + j
            bad += not ((abs(p_b[0, j]) < math.inf) & (abs(p_b[1, j]) < math.inf) & (abs(p_b[2, j]) < math.inf) & (abs(p_b[3, j]) < math.inf) & (abs(q_b[0, j]) < math.inf) & (abs(q_b[1, j]) < math.inf) & (abs(q_b[2, j]) < math.inf) & (abs(q_b[3, j]) < math.inf) & (abs(t[i]) < math.inf))
        for j in range(block):
            pw = p_b[0, j]
            px = p_b[1, j]
            py = p_b[2, j]
            pz = p_b[3, j]
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            d0 = pw*qw + px*qx + py*qy + pz*qz
            cross_b[0, j] = d0
            d1 = pw*qx - px*qw - py*qz + pz*qy
            cross_b[1, j] = d1
            d2 = pw*qy + px*qz - py*qw - pz*qx
            cross_b[2, j] = d2
            d3 = pw*qz - px*qy + py*qx - pz*qw
            cross_b[3, j] = d3
            s = math.sqrt(d1*d1 + d2*d2 + d3*d3)
            cross_b[4, j] = s
        for j in range(block):
            d0 = cross_b[0, j]
            s = cross_b[4, j]
            phi = _trig.atan2_reduced(s, abs(d0))
            cross_b[5, j] = phi
        n_redo = 0
        for j in range(block):
            d0 = cross_b[0, j]
            s = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(s, abs(d0)))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            d0 = cross_b[0, j]
            s = cross_b[4, j]
            if not _trig.atan2_in_range(s, abs(d0)):
                cross_b[5, j] = math.atan2(s, abs(d0))
        for j in range(block):
            i = lo + j
            tau = t[i]
            phi = cross_b[5, j]
            a = phi*tau
            cross_b[6, j] = a
            a2 = a*a
            cross_b[7, j] = a2
            _c2 = (a2 < 1/100000000)
            cross_bool_b[0, j] = _c2
            a_e = 1 if _c2 else a
            cross_b[8, j] = a_e
        for j in range(block):
            a = cross_b[6, j]
            a_e = cross_b[8, j]
            _f2 = _trig.sincos_reduced(a_e)[0]
            cross_b[9, j] = _f2
            e0 = _trig.sincos_reduced(a)[1]
            cross_b[10, j] = e0
        n_redo = 0
        for j in range(block):
            a = cross_b[6, j]
            a_e = cross_b[8, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(a_e) <= _trig.LIMIT) & (abs(a) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            a = cross_b[6, j]
            a_e = cross_b[8, j]
            if not (abs(a_e) <= _trig.LIMIT):
                cross_b[9, j] = math.sin(a_e)
            if not (abs(a) <= _trig.LIMIT):
                cross_b[10, j] = math.cos(a)
        for j in range(block):
            i = lo + j
            pw = p_b[0, j]
            px = p_b[1, j]
            py = p_b[2, j]
            pz = p_b[3, j]
            tau = t[i]
            d0 = cross_b[0, j]
            d1 = cross_b[1, j]
            d2 = cross_b[2, j]
            d3 = cross_b[3, j]
            s = cross_b[4, j]
            phi = cross_b[5, j]
            a2 = cross_b[7, j]
            _c2 = cross_bool_b[0, j]
            a_e = cross_b[8, j]
            _f2 = cross_b[9, j]
            e0 = cross_b[10, j]
            sg = math.copysign(1.0, d0)
            p2 = phi*phi
            _c1 = (p2 < 1/100000000)
            s_e = 1 if _c1 else s
            k_then = ((1/6)*p2 + 1)/math.sqrt(d0*d0 + s*s)
            k_else = phi/s_e
            k = k_then if _c1 else k_else
            sa_then = 1 - 1/6*a2
            sa_else = _f2 / a_e
            sa = sa_then if _c2 else sa_else
            e1 = d1*k*sa*sg*tau
            e2 = d2*k*sa*sg*tau
            e3 = d3*k*sa*sg*tau
            h0 = e0*pw - e1*px - e2*py - e3*pz
            h1 = e0*px + e1*pw - e2*pz + e3*py
            h2 = e0*py + e1*pz + e2*pw - e3*px
            h3 = e0*pz - e1*py + e2*px + e3*pw
            h_norm = math.copysign(1.0, h0)/math.sqrt(h0*h0 + h1*h1 + h2*h2 + h3*h3)
            r_b[0, j] = h0*h_norm
            r_b[1, j] = h1*h_norm
            r_b[2, j] = h2*h_norm
            r_b[3, j] = h3*h_norm
        for j in range(block):
            i = lo + j
            for col in range(4):
                r[i, col] = r_b[col, j]
    return bad


def quat_slerp_scalar(pw, px, py, pz, qw, qx, qy, qz, tau):
    """p exp(t log(+-p* q)) on the shorter arc, renormalised with w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    d0 = pw*qw + px*qx + py*qy + pz*qz
    d1 = pw*qx - px*qw - py*qz + pz*qy
    d2 = pw*qy + px*qz - py*qw - pz*qx
    d3 = pw*qz - px*qy + py*qx - pz*qw
    sg = math.copysign(1.0, d0)
    s = math.sqrt(d1*d1 + d2*d2 + d3*d3)
    phi = _trig.atan2(s, abs(d0))
    p2 = phi*phi
    if (p2 < 1/100000000):
        k = ((1/6)*p2 + 1)/math.sqrt(d0*d0 + s*s)
    else:
        k = phi/s
    a = phi*tau
    a2 = a*a
    if (a2 < 1/100000000):
        sa = 1 - 1/6*a2
    else:
        sa = _trig.sin(a)/a
    e0 = _trig.cos(a)
    e1 = d1*k*sa*sg*tau
    e2 = d2*k*sa*sg*tau
    e3 = d3*k*sa*sg*tau
    h0 = e0*pw - e1*px - e2*py - e3*pz
    h1 = e0*px + e1*pw - e2*pz + e3*py
    h2 = e0*py + e1*pz + e2*pw - e3*px
    h3 = e0*pz - e1*py + e2*px + e3*pw
    h_norm = math.copysign(1.0, h0)/math.sqrt(h0*h0 + h1*h1 + h2*h2 + h3*h3)
    return (h0*h_norm, h1*h_norm, h2*h_norm, h3*h_norm),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_slerp_scalar_jit = jit(quat_slerp_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_slerp_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_slerp_single(p, q, t, atol, r):
    """p exp(t log(+-p* q)) on the shorter arc, renormalised with w >= 0.

    Single-input path, compiled. Inputs p (4,), q (4,), t (float), screened by their rules; outputs r (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(p, 4, _quat_slerp_plan[0], atol) and screen_one(q, 4, _quat_slerp_plan[1], atol) and screen_value(t, _quat_slerp_plan[2], atol)):
        return False
    res = quat_slerp_scalar_jit(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3], t)
    r[0] = res[0][0]
    r[1] = res[0][1]
    r[2] = res[0][2]
    r[3] = res[0][3]
    return True



@jit
def quat_magnitude(q, angle, atol=ATOL):
    """Rotation angle 2 atan2(|v|, |w|) in [0, pi] of a quaternion (w, v).

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs angle (n,), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.magnitude_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((1, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) < math.inf) & (abs(q_b[1, j]) < math.inf) & (abs(q_b[2, j]) < math.inf) & (abs(q_b[3, j]) < math.inf))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            _f1 = _trig.atan2_reduced(math.sqrt(qx * qx + qy * qy + qz * qz), abs(qw))
            cross_b[0, j] = _f1
        n_redo = 0
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(math.sqrt(qx * qx + qy * qy + qz * qz), abs(qw)))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            if not _trig.atan2_in_range(math.sqrt(qx * qx + qy * qy + qz * qz), abs(qw)):
                cross_b[0, j] = math.atan2(math.sqrt(qx * qx + qy * qy + qz * qz), abs(qw))
        for j in range(block):
            i = lo + j
            _f1 = cross_b[0, j]
            angle[i] = 2 * _f1
    return bad


def quat_magnitude_scalar(qw, qx, qy, qz):
    """Rotation angle 2 atan2(|v|, |w|) in [0, pi] of a quaternion (w, v). Single-input path (floats in, one tuple of floats per output)."""
    return (2*_trig.atan2(math.sqrt(qx*qx + qy*qy + qz*qz), abs(qw)),),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_magnitude_scalar_jit = jit(quat_magnitude_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_magnitude_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_magnitude_single(q, atol, angle):
    """Rotation angle 2 atan2(|v|, |w|) in [0, pi] of a quaternion (w, v).

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs angle (), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_magnitude_plan[0], atol)):
        return False
    res = quat_magnitude_scalar_jit(q[0], q[1], q[2], q[3])
    angle[()] = res[0][0]
    return True



@jit
def quat_normalize(q, r, atol=ATOL):
    """q/|q| with the sign chosen so that w >= 0 (the canonical unit quaternion), |q| in double-double; q kept if |q|^2 is within 1 eps of 1.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.normalize_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    r_b = np.empty((4, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            sg = math.copysign(1.0, qw)
            un0_p = qw*qw
            un0_e = _trig.fma(qw, qw, -un0_p)
            un1_p = qx*qx
            un1_e = _trig.fma(qx, qx, -un1_p)
            un2_p = qy*qy
            un2_e = _trig.fma(qy, qy, -un2_p)
            un3_p = qz*qz
            un3_e = _trig.fma(qz, qz, -un3_p)
            uns0_s = un0_p + un1_p
            uns0_bb = -un0_p + uns0_s
            uns0_t1 = -uns0_bb + uns0_s
            uns0_t2 = un0_p - uns0_t1
            uns0_t3 = un1_p - uns0_bb
            uns0_e = uns0_t2 + uns0_t3
            uns1_s = un2_p + uns0_s
            uns1_bb = -uns0_s + uns1_s
            uns1_t1 = -uns1_bb + uns1_s
            uns1_t2 = uns0_s - uns1_t1
            uns1_t3 = un2_p - uns1_bb
            uns1_e = uns1_t2 + uns1_t3
            uns2_s = un3_p + uns1_s
            uns2_bb = -uns1_s + uns2_s
            uns2_t1 = -uns2_bb + uns2_s
            uns2_t2 = uns1_s - uns2_t1
            uns2_t3 = un3_p - uns2_bb
            uns2_e = uns2_t2 + uns2_t3
            un_l0 = un0_e + un1_e
            un_l1 = un2_e + un_l0
            un_l2 = un3_e + un_l1
            un_l3 = un_l2 + uns0_e
            un_l4 = un_l3 + uns1_e
            un_lo = un_l4 + uns2_e
            ur_r = math.sqrt(uns2_s)
            urq_p = ur_r*ur_r
            urq_e = _trig.fma(ur_r, ur_r, -urq_p)
            ur_d1 = uns2_s - urq_p
            ur_d2 = ur_d1 - urq_e
            ur_d3 = un_lo + ur_d2
            ur_rl = (1/2)*ur_d3/ur_r
            u0_e = qw/ur_r
            ud0_p = u0_e*ur_r
            ud0_e = _trig.fma(u0_e, ur_r, -ud0_p)
            u0_r1 = qw - ud0_p
            u0_r2 = u0_r1 - ud0_e
            u0_r3 = -u0_e*ur_rl + u0_r2
            u0 = sg*(u0_e + u0_r3/ur_r)
            u1_e = qx/ur_r
            ud1_p = u1_e*ur_r
            ud1_e = _trig.fma(u1_e, ur_r, -ud1_p)
            u1_r1 = qx - ud1_p
            u1_r2 = u1_r1 - ud1_e
            u1_r3 = -u1_e*ur_rl + u1_r2
            u1 = sg*(u1_e + u1_r3/ur_r)
            u2_e = qy/ur_r
            ud2_p = u2_e*ur_r
            ud2_e = _trig.fma(u2_e, ur_r, -ud2_p)
            u2_r1 = qy - ud2_p
            u2_r2 = u2_r1 - ud2_e
            u2_r3 = -u2_e*ur_rl + u2_r2
            u2 = sg*(u2_e + u2_r3/ur_r)
            u3_e = qz/ur_r
            ud3_p = u3_e*ur_r
            ud3_e = _trig.fma(u3_e, ur_r, -ud3_p)
            u3_r1 = qz - ud3_p
            u3_r2 = u3_r1 - ud3_e
            u3_r3 = -u3_e*ur_rl + u3_r2
            u3 = sg*(u3_e + u3_r3/ur_r)
            n2_off = uns2_s - 1
            n2_dev = n2_off + un_lo
            _c1 = (abs(n2_dev) <= 2.22044604925031e-16)
            r0_then = qw*sg
            r1_then = qx*sg
            r2_then = qy*sg
            r3_then = qz*sg
            r0_else = u0
            r1_else = u1
            r2_else = u2
            r3_else = u3
            r0 = r0_then if _c1 else r0_else
            r1 = r1_then if _c1 else r1_else
            r2 = r2_then if _c1 else r2_else
            r3 = r3_then if _c1 else r3_else
            r_b[0, j] = r0
            r_b[1, j] = r1
            r_b[2, j] = r2
            r_b[3, j] = r3
        for j in range(block):
            i = lo + j
            for col in range(4):
                r[i, col] = r_b[col, j]
    return bad


def quat_normalize_scalar(qw, qx, qy, qz):
    """q/|q| with the sign chosen so that w >= 0 (the canonical unit quaternion), |q| in double-double; q kept if |q|^2 is within 1 eps of 1. Single-input path (floats in, one tuple of floats per output)."""
    sg = math.copysign(1.0, qw)
    un0_p = qw*qw
    un0_e = _trig.fma(qw, qw, -un0_p)
    un1_p = qx*qx
    un1_e = _trig.fma(qx, qx, -un1_p)
    un2_p = qy*qy
    un2_e = _trig.fma(qy, qy, -un2_p)
    un3_p = qz*qz
    un3_e = _trig.fma(qz, qz, -un3_p)
    uns0_s = un0_p + un1_p
    uns0_bb = -un0_p + uns0_s
    uns0_t1 = -uns0_bb + uns0_s
    uns0_t2 = un0_p - uns0_t1
    uns0_t3 = un1_p - uns0_bb
    uns0_e = uns0_t2 + uns0_t3
    uns1_s = un2_p + uns0_s
    uns1_bb = -uns0_s + uns1_s
    uns1_t1 = -uns1_bb + uns1_s
    uns1_t2 = uns0_s - uns1_t1
    uns1_t3 = un2_p - uns1_bb
    uns1_e = uns1_t2 + uns1_t3
    uns2_s = un3_p + uns1_s
    uns2_bb = -uns1_s + uns2_s
    uns2_t1 = -uns2_bb + uns2_s
    uns2_t2 = uns1_s - uns2_t1
    uns2_t3 = un3_p - uns2_bb
    uns2_e = uns2_t2 + uns2_t3
    un_l0 = un0_e + un1_e
    un_l1 = un2_e + un_l0
    un_l2 = un3_e + un_l1
    un_l3 = un_l2 + uns0_e
    un_l4 = un_l3 + uns1_e
    un_lo = un_l4 + uns2_e
    ur_r = math.sqrt(uns2_s)
    urq_p = ur_r*ur_r
    urq_e = _trig.fma(ur_r, ur_r, -urq_p)
    ur_d1 = uns2_s - urq_p
    ur_d2 = ur_d1 - urq_e
    ur_d3 = un_lo + ur_d2
    ur_rl = (1/2)*ur_d3/ur_r
    u0_e = qw/ur_r
    ud0_p = u0_e*ur_r
    ud0_e = _trig.fma(u0_e, ur_r, -ud0_p)
    u0_r1 = qw - ud0_p
    u0_r2 = u0_r1 - ud0_e
    u0_r3 = -u0_e*ur_rl + u0_r2
    u0 = sg*(u0_e + u0_r3/ur_r)
    u1_e = qx/ur_r
    ud1_p = u1_e*ur_r
    ud1_e = _trig.fma(u1_e, ur_r, -ud1_p)
    u1_r1 = qx - ud1_p
    u1_r2 = u1_r1 - ud1_e
    u1_r3 = -u1_e*ur_rl + u1_r2
    u1 = sg*(u1_e + u1_r3/ur_r)
    u2_e = qy/ur_r
    ud2_p = u2_e*ur_r
    ud2_e = _trig.fma(u2_e, ur_r, -ud2_p)
    u2_r1 = qy - ud2_p
    u2_r2 = u2_r1 - ud2_e
    u2_r3 = -u2_e*ur_rl + u2_r2
    u2 = sg*(u2_e + u2_r3/ur_r)
    u3_e = qz/ur_r
    ud3_p = u3_e*ur_r
    ud3_e = _trig.fma(u3_e, ur_r, -ud3_p)
    u3_r1 = qz - ud3_p
    u3_r2 = u3_r1 - ud3_e
    u3_r3 = -u3_e*ur_rl + u3_r2
    u3 = sg*(u3_e + u3_r3/ur_r)
    n2_off = uns2_s - 1
    n2_dev = n2_off + un_lo
    if (abs(n2_dev) <= 2.22044604925031e-16):
        r0 = qw*sg
        r1 = qx*sg
        r2 = qy*sg
        r3 = qz*sg
    else:
        r0 = u0
        r1 = u1
        r2 = u2
        r3 = u3
    return (r0, r1, r2, r3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_normalize_scalar_jit = jit(quat_normalize_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_normalize_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_normalize_single(q, atol, r):
    """q/|q| with the sign chosen so that w >= 0 (the canonical unit quaternion), |q| in double-double; q kept if |q|^2 is within 1 eps of 1.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs r (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_normalize_plan[0], atol)):
        return False
    res = quat_normalize_scalar_jit(q[0], q[1], q[2], q[3])
    r[0] = res[0][0]
    r[1] = res[0][1]
    r[2] = res[0][2]
    r[3] = res[0][3]
    return True



@jit
def quat_mean_matrix(q, weight, m, atol=ATOL):
    """Upper triangle (row by row) of w q q^T, the averaging matrix's term of one rotation.

    Batch path. Inputs q (n, 4), weight (n,) (rows flattened C-order); outputs m (n, 10), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; weight: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.mean_matrix_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(q[i, 0]) < math.inf) & (abs(q[i, 1]) < math.inf) & (abs(q[i, 2]) < math.inf) & (abs(q[i, 3]) < math.inf) & (abs(weight[i]) < math.inf))
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        wt = weight[i]
        _1 = qw*wt
        _2 = qx*wt
        m[i, 0] = qw*qw*wt
        m[i, 1] = _1*qx
        m[i, 2] = _1*qy
        m[i, 3] = _1*qz
        m[i, 4] = qx*qx*wt
        m[i, 5] = _2*qy
        m[i, 6] = _2*qz
        m[i, 7] = qy*qy*wt
        m[i, 8] = qy*qz*wt
        m[i, 9] = qz*qz*wt
    return bad


@jit
def quat_mean_matrix_sums(q, weight, m):
    """Upper triangle (row by row) of w q q^T, the averaging matrix's term of one rotation.

    Summed path. Inputs q (n, 4), weight (n,); output m (10, ceil(n / SUM_BLOCK)), written in place:
    column blk is the sum of rows blk * SUM_BLOCK up to the next block's first, in row order. Not screened.
    Derived in ``rotations.derivations.ops.mean_matrix_kernel``.
    """
    rows = q.shape[0]
    for blk in range(m.shape[1]):
        m_0 = 0.0
        m_1 = 0.0
        m_2 = 0.0
        m_3 = 0.0
        m_4 = 0.0
        m_5 = 0.0
        m_6 = 0.0
        m_7 = 0.0
        m_8 = 0.0
        m_9 = 0.0
        for i in range(blk * SUM_BLOCK, min(rows, blk * SUM_BLOCK + SUM_BLOCK)):
            qw = q[i, 0]
            qx = q[i, 1]
            qy = q[i, 2]
            qz = q[i, 3]
            wt = weight[i]
            _1 = qw*wt
            _2 = qx*wt
            m_0 += qw*qw*wt
            m_1 += _1*qx
            m_2 += _1*qy
            m_3 += _1*qz
            m_4 += qx*qx*wt
            m_5 += _2*qy
            m_6 += _2*qz
            m_7 += qy*qy*wt
            m_8 += qy*qz*wt
            m_9 += qz*qz*wt
        m[0, blk] = m_0
        m[1, blk] = m_1
        m[2, blk] = m_2
        m[3, blk] = m_3
        m[4, blk] = m_4
        m[5, blk] = m_5
        m[6, blk] = m_6
        m[7, blk] = m_7
        m[8, blk] = m_8
        m[9, blk] = m_9


def quat_mean_matrix_scalar(qw, qx, qy, qz, wt):
    """Upper triangle (row by row) of w q q^T, the averaging matrix's term of one rotation. Single-input path (floats in, one tuple of floats per output)."""
    _1 = qw*wt
    _2 = qx*wt
    return (qw*qw*wt, _1*qx, _1*qy, _1*qz, qx*qx*wt, _2*qy, _2*qz, qy*qy*wt, qy*qz*wt, qz*qz*wt),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_mean_matrix_scalar_jit = jit(quat_mean_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_mean_matrix_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_mean_matrix_single(q, weight, atol, m):
    """Upper triangle (row by row) of w q q^T, the averaging matrix's term of one rotation.

    Single-input path, compiled. Inputs q (4,), weight (float), screened by their rules; outputs m (10,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_mean_matrix_plan[0], atol) and screen_value(weight, _quat_mean_matrix_plan[1], atol)):
        return False
    res = quat_mean_matrix_scalar_jit(q[0], q[1], q[2], q[3], weight)
    m[0] = res[0][0]
    m[1] = res[0][1]
    m[2] = res[0][2]
    m[3] = res[0][3]
    m[4] = res[0][4]
    m[5] = res[0][5]
    m[6] = res[0][6]
    m[7] = res[0][7]
    m[8] = res[0][8]
    m[9] = res[0][9]
    return True



@jit
def quat_mean_matrix_unweighted(q, m, atol=ATOL):
    """Upper triangle (row by row) of q q^T, the unweighted averaging matrix's term of one rotation.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs m (n, 10), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.mean_matrix_unweighted_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(q[i, 0]) < math.inf) & (abs(q[i, 1]) < math.inf) & (abs(q[i, 2]) < math.inf) & (abs(q[i, 3]) < math.inf))
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        m[i, 0] = qw*qw
        m[i, 1] = qw*qx
        m[i, 2] = qw*qy
        m[i, 3] = qw*qz
        m[i, 4] = qx*qx
        m[i, 5] = qx*qy
        m[i, 6] = qx*qz
        m[i, 7] = qy*qy
        m[i, 8] = qy*qz
        m[i, 9] = qz*qz
    return bad


@jit
def quat_mean_matrix_unweighted_sums(q, m):
    """Upper triangle (row by row) of q q^T, the unweighted averaging matrix's term of one rotation.

    Summed path. Inputs q (n, 4); output m (10, ceil(n / SUM_BLOCK)), written in place:
    column blk is the sum of rows blk * SUM_BLOCK up to the next block's first, in row order. Not screened.
    Derived in ``rotations.derivations.ops.mean_matrix_unweighted_kernel``.
    """
    rows = q.shape[0]
    for blk in range(m.shape[1]):
        m_0 = 0.0
        m_1 = 0.0
        m_2 = 0.0
        m_3 = 0.0
        m_4 = 0.0
        m_5 = 0.0
        m_6 = 0.0
        m_7 = 0.0
        m_8 = 0.0
        m_9 = 0.0
        for i in range(blk * SUM_BLOCK, min(rows, blk * SUM_BLOCK + SUM_BLOCK)):
            qw = q[i, 0]
            qx = q[i, 1]
            qy = q[i, 2]
            qz = q[i, 3]
            m_0 += qw*qw
            m_1 += qw*qx
            m_2 += qw*qy
            m_3 += qw*qz
            m_4 += qx*qx
            m_5 += qx*qy
            m_6 += qx*qz
            m_7 += qy*qy
            m_8 += qy*qz
            m_9 += qz*qz
        m[0, blk] = m_0
        m[1, blk] = m_1
        m[2, blk] = m_2
        m[3, blk] = m_3
        m[4, blk] = m_4
        m[5, blk] = m_5
        m[6, blk] = m_6
        m[7, blk] = m_7
        m[8, blk] = m_8
        m[9, blk] = m_9


def quat_mean_matrix_unweighted_scalar(qw, qx, qy, qz):
    """Upper triangle (row by row) of q q^T, the unweighted averaging matrix's term of one rotation. Single-input path (floats in, one tuple of floats per output)."""
    return (qw*qw, qw*qx, qw*qy, qw*qz, qx*qx, qx*qy, qx*qz, qy*qy, qy*qz, qz*qz),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_mean_matrix_unweighted_scalar_jit = jit(quat_mean_matrix_unweighted_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_mean_matrix_unweighted_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def quat_mean_matrix_unweighted_single(q, atol, m):
    """Upper triangle (row by row) of q q^T, the unweighted averaging matrix's term of one rotation.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs m (10,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_mean_matrix_unweighted_plan[0], atol)):
        return False
    res = quat_mean_matrix_unweighted_scalar_jit(q[0], q[1], q[2], q[3])
    m[0] = res[0][0]
    m[1] = res[0][1]
    m[2] = res[0][2]
    m[3] = res[0][3]
    m[4] = res[0][4]
    m[5] = res[0][5]
    m[6] = res[0][6]
    m[7] = res[0][7]
    m[8] = res[0][8]
    m[9] = res[0][9]
    return True



@jit
def attitude_profile(a, b, weight, B, atol=ATOL):
    """w a b^T, one observation's term of Wahba's attitude profile matrix B (row-major).

    Batch path. Inputs a (n, 3), b (n, 3), weight (n,) (rows flattened C-order); outputs B (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (a: Finite; b: Finite; weight: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.profile_kernel``.
    """
    rows = a.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(a[i, 0]) < 1e+300) & (abs(a[i, 1]) < 1e+300) & (abs(a[i, 2]) < 1e+300) & (abs(b[i, 0]) < 1e+300) & (abs(b[i, 1]) < 1e+300) & (abs(b[i, 2]) < 1e+300) & (abs(weight[i]) < math.inf))
        a0 = a[i, 0]
        a1 = a[i, 1]
        a2 = a[i, 2]
        b0 = b[i, 0]
        b1 = b[i, 1]
        b2 = b[i, 2]
        wt = weight[i]
        _1 = a0*wt
        _2 = a1*wt
        _3 = a2*wt
        B[i, 0] = _1*b0
        B[i, 1] = _1*b1
        B[i, 2] = _1*b2
        B[i, 3] = _2*b0
        B[i, 4] = _2*b1
        B[i, 5] = _2*b2
        B[i, 6] = _3*b0
        B[i, 7] = _3*b1
        B[i, 8] = _3*b2
    return bad


@jit
def attitude_profile_sums(a, b, weight, B):
    """w a b^T, one observation's term of Wahba's attitude profile matrix B (row-major).

    Summed path. Inputs a (n, 3), b (n, 3), weight (n,); output B (9, ceil(n / SUM_BLOCK)), written in place:
    column blk is the sum of rows blk * SUM_BLOCK up to the next block's first, in row order. Not screened.
    Derived in ``rotations.derivations.ops.profile_kernel``.
    """
    rows = a.shape[0]
    for blk in range(B.shape[1]):
        B_0 = 0.0
        B_1 = 0.0
        B_2 = 0.0
        B_3 = 0.0
        B_4 = 0.0
        B_5 = 0.0
        B_6 = 0.0
        B_7 = 0.0
        B_8 = 0.0
        for i in range(blk * SUM_BLOCK, min(rows, blk * SUM_BLOCK + SUM_BLOCK)):
            a0 = a[i, 0]
            a1 = a[i, 1]
            a2 = a[i, 2]
            b0 = b[i, 0]
            b1 = b[i, 1]
            b2 = b[i, 2]
            wt = weight[i]
            _1 = a0*wt
            _2 = a1*wt
            _3 = a2*wt
            B_0 += _1*b0
            B_1 += _1*b1
            B_2 += _1*b2
            B_3 += _2*b0
            B_4 += _2*b1
            B_5 += _2*b2
            B_6 += _3*b0
            B_7 += _3*b1
            B_8 += _3*b2
        B[0, blk] = B_0
        B[1, blk] = B_1
        B[2, blk] = B_2
        B[3, blk] = B_3
        B[4, blk] = B_4
        B[5, blk] = B_5
        B[6, blk] = B_6
        B[7, blk] = B_7
        B[8, blk] = B_8


def attitude_profile_scalar(a0, a1, a2, b0, b1, b2, wt):
    """w a b^T, one observation's term of Wahba's attitude profile matrix B (row-major). Single-input path (floats in, one tuple of floats per output)."""
    _1 = a0*wt
    _2 = a1*wt
    _3 = a2*wt
    return (_1*b0, _1*b1, _1*b2, _2*b0, _2*b1, _2*b2, _3*b0, _3*b1, _3*b2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
attitude_profile_scalar_jit = jit(attitude_profile_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_attitude_profile_plan = ((np.array([0], np.int64), np.array([1e+300], np.float64)), (np.array([0], np.int64), np.array([1e+300], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def attitude_profile_single(a, b, weight, atol, B):
    """w a b^T, one observation's term of Wahba's attitude profile matrix B (row-major).

    Single-input path, compiled. Inputs a (3,), b (3,), weight (float), screened by their rules; outputs B (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(a, 3, _attitude_profile_plan[0], atol) and screen_one(b, 3, _attitude_profile_plan[1], atol) and screen_value(weight, _attitude_profile_plan[2], atol)):
        return False
    res = attitude_profile_scalar_jit(a[0], a[1], a[2], b[0], b[1], b[2], weight)
    B[0, 0] = res[0][0]
    B[0, 1] = res[0][1]
    B[0, 2] = res[0][2]
    B[1, 0] = res[0][3]
    B[1, 1] = res[0][4]
    B[1, 2] = res[0][5]
    B[2, 0] = res[0][6]
    B[2, 1] = res[0][7]
    B[2, 2] = res[0][8]
    return True



@jit
def davenport_matrix(B, K, atol=ATOL):
    """Upper triangle (row by row) of Davenport's K(B): sum_i w_i a_i . R(q) b_i = q^T K q.

    Batch path. Inputs B (n, 3, 3) (rows flattened C-order); outputs K (n, 10), written in place.
    Returns the number of rows whose inputs fail their rules (B: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.davenport_kernel``.
    """
    rows = B.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(B[i, 0]) < math.inf) & (abs(B[i, 1]) < math.inf) & (abs(B[i, 2]) < math.inf) & (abs(B[i, 3]) < math.inf) & (abs(B[i, 4]) < math.inf) & (abs(B[i, 5]) < math.inf) & (abs(B[i, 6]) < math.inf) & (abs(B[i, 7]) < math.inf) & (abs(B[i, 8]) < math.inf))
        B00 = B[i, 0]
        B01 = B[i, 1]
        B02 = B[i, 2]
        B10 = B[i, 3]
        B11 = B[i, 4]
        B12 = B[i, 5]
        B20 = B[i, 6]
        B21 = B[i, 7]
        B22 = B[i, 8]
        _1 = B11 + B22
        K[i, 0] = B00 + _1
        K[i, 1] = -B12 + B21
        K[i, 2] = B02 - B20
        K[i, 3] = -B01 + B10
        K[i, 4] = B00 - _1
        K[i, 5] = B01 + B10
        K[i, 6] = B02 + B20
        K[i, 7] = -B00 + B11 - B22
        K[i, 8] = B12 + B21
        K[i, 9] = -B00 - B11 + B22
    return bad


def davenport_matrix_scalar(B00, B01, B02, B10, B11, B12, B20, B21, B22):
    """Upper triangle (row by row) of Davenport's K(B): sum_i w_i a_i . R(q) b_i = q^T K q. Single-input path (floats in, one tuple of floats per output)."""
    _1 = B11 + B22
    return (B00 + _1, -B12 + B21, B02 - B20, -B01 + B10, B00 - _1, B01 + B10, B02 + B20, -B00 + B11 - B22, B12 + B21, -B00 - B11 + B22),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
davenport_matrix_scalar_jit = jit(davenport_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_davenport_matrix_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def davenport_matrix_single(B, atol, K):
    """Upper triangle (row by row) of Davenport's K(B): sum_i w_i a_i . R(q) b_i = q^T K q.

    Single-input path, compiled. Inputs B (3, 3), screened by their rules; outputs K (10,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(B, 9, _davenport_matrix_plan[0], atol)):
        return False
    res = davenport_matrix_scalar_jit(B[0, 0], B[0, 1], B[0, 2], B[1, 0], B[1, 1], B[1, 2], B[2, 0], B[2, 1], B[2, 2])
    K[0] = res[0][0]
    K[1] = res[0][1]
    K[2] = res[0][2]
    K[3] = res[0][3]
    K[4] = res[0][4]
    K[5] = res[0][5]
    K[6] = res[0][6]
    K[7] = res[0][7]
    K[8] = res[0][8]
    K[9] = res[0][9]
    return True



@jit
def align_residual(q, a, b, weight, e, atol=ATOL):
    """w |a - q (0, b) q*|^2 for a unit q: one observation's squared alignment error.

    Batch path. Inputs q (n, 4), a (n, 3), b (n, 3), weight (n,) (rows flattened C-order); outputs e (n,), written in place.
    Returns the number of rows whose inputs fail their rules (q: Finite; a: Finite; b: Finite; weight: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.residual_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(q[i, 0]) < math.inf) & (abs(q[i, 1]) < math.inf) & (abs(q[i, 2]) < math.inf) & (abs(q[i, 3]) < math.inf) & (abs(a[i, 0]) < math.inf) & (abs(a[i, 1]) < math.inf) & (abs(a[i, 2]) < math.inf) & (abs(b[i, 0]) < math.inf) & (abs(b[i, 1]) < math.inf) & (abs(b[i, 2]) < math.inf) & (abs(weight[i]) < math.inf))
        qw = q[i, 0]
        qx = q[i, 1]
        qy = q[i, 2]
        qz = q[i, 3]
        a0 = a[i, 0]
        a1 = a[i, 1]
        a2 = a[i, 2]
        b0 = b[i, 0]
        b1 = b[i, 1]
        b2 = b[i, 2]
        wt = weight[i]
        _1 = qw*qw
        _2 = qx*qx
        _3 = 2*qy
        _4 = _3*qx
        _5 = _3*b2
        _6 = 2*qz
        _7 = qy*qy
        _8 = qz*qz
        e[i] = wt*((-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz)*(-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz) + (-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx)*(-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx) + (-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx)*(-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx))
    return bad


@jit
def align_residual_sums(q, a, b, weight, e):
    """w |a - q (0, b) q*|^2 for a unit q: one observation's squared alignment error.

    Summed path. Inputs q (n, 4), a (n, 3), b (n, 3), weight (n,); output e (1, ceil(n / SUM_BLOCK)), written in place:
    column blk is the sum of rows blk * SUM_BLOCK up to the next block's first, in row order. Not screened.
    Derived in ``rotations.derivations.ops.residual_kernel``.
    """
    rows = q.shape[0]
    for blk in range(e.shape[1]):
        e_0 = 0.0
        for i in range(blk * SUM_BLOCK, min(rows, blk * SUM_BLOCK + SUM_BLOCK)):
            qw = q[i, 0]
            qx = q[i, 1]
            qy = q[i, 2]
            qz = q[i, 3]
            a0 = a[i, 0]
            a1 = a[i, 1]
            a2 = a[i, 2]
            b0 = b[i, 0]
            b1 = b[i, 1]
            b2 = b[i, 2]
            wt = weight[i]
            _1 = qw*qw
            _2 = qx*qx
            _3 = 2*qy
            _4 = _3*qx
            _5 = _3*b2
            _6 = 2*qz
            _7 = qy*qy
            _8 = qz*qz
            e_0 += wt*((-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz)*(-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz) + (-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx)*(-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx) + (-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx)*(-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx))
        e[0, blk] = e_0


def align_residual_scalar(qw, qx, qy, qz, a0, a1, a2, b0, b1, b2, wt):
    """w |a - q (0, b) q*|^2 for a unit q: one observation's squared alignment error. Single-input path (floats in, one tuple of floats per output)."""
    _1 = qw*qw
    _2 = qx*qx
    _3 = 2*qy
    _4 = _3*qx
    _5 = _3*b2
    _6 = 2*qz
    _7 = qy*qy
    _8 = qz*qz
    return (wt*((-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz)*(-_1*b0 - _2*b0 - _4*b1 - _5*qw - _6*b2*qx + _7*b0 + _8*b0 + a0 + 2*b1*qw*qz) + (-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx)*(-_1*b1 + _2*b1 - _4*b0 - _5*qz - _6*b0*qw - _7*b1 + _8*b1 + a1 + 2*b2*qw*qx) + (-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx)*(-_1*b2 + _2*b2 - _3*b1*qz - _6*b0*qx + _7*b2 - _8*b2 + a2 + 2*b0*qw*qy - 2*b1*qw*qx)),),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
align_residual_scalar_jit = jit(align_residual_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_align_residual_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def align_residual_single(q, a, b, weight, atol, e):
    """w |a - q (0, b) q*|^2 for a unit q: one observation's squared alignment error.

    Single-input path, compiled. Inputs q (4,), a (3,), b (3,), weight (float), screened by their rules; outputs e (), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _align_residual_plan[0], atol) and screen_one(a, 3, _align_residual_plan[1], atol) and screen_one(b, 3, _align_residual_plan[2], atol) and screen_value(weight, _align_residual_plan[3], atol)):
        return False
    res = align_residual_scalar_jit(q[0], q[1], q[2], q[3], a[0], a[1], a[2], b[0], b[1], b[2], weight)
    e[()] = res[0][0]
    return True



@jit
def polar_rotation(U, Vt, R, atol=ATOL):
    """U diag(1, 1, d) Vt with d = sign(det U det Vt): the nearest rotation to U S Vt.

    Batch path. Inputs U (n, 3, 3), Vt (n, 3, 3) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (U: Finite; Vt: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.polar_kernel``.
    """
    rows = U.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(U[i, 0]) < math.inf) & (abs(U[i, 1]) < math.inf) & (abs(U[i, 2]) < math.inf) & (abs(U[i, 3]) < math.inf) & (abs(U[i, 4]) < math.inf) & (abs(U[i, 5]) < math.inf) & (abs(U[i, 6]) < math.inf) & (abs(U[i, 7]) < math.inf) & (abs(U[i, 8]) < math.inf) & (abs(Vt[i, 0]) < math.inf) & (abs(Vt[i, 1]) < math.inf) & (abs(Vt[i, 2]) < math.inf) & (abs(Vt[i, 3]) < math.inf) & (abs(Vt[i, 4]) < math.inf) & (abs(Vt[i, 5]) < math.inf) & (abs(Vt[i, 6]) < math.inf) & (abs(Vt[i, 7]) < math.inf) & (abs(Vt[i, 8]) < math.inf))
        u00 = U[i, 0]
        u01 = U[i, 1]
        u02 = U[i, 2]
        u10 = U[i, 3]
        u11 = U[i, 4]
        u12 = U[i, 5]
        u20 = U[i, 6]
        u21 = U[i, 7]
        u22 = U[i, 8]
        v00 = Vt[i, 0]
        v01 = Vt[i, 1]
        v02 = Vt[i, 2]
        v10 = Vt[i, 3]
        v11 = Vt[i, 4]
        v12 = Vt[i, 5]
        v20 = Vt[i, 6]
        v21 = Vt[i, 7]
        v22 = Vt[i, 8]
        d = math.copysign(1.0, (u00*u11*u22 - u00*u12*u21 - u01*u10*u22 + u01*u12*u20 + u02*u10*u21 - u02*u11*u20)*(v00*v11*v22 - v00*v12*v21 - v01*v10*v22 + v01*v12*v20 + v02*v10*v21 - v02*v11*v20))
        _1 = d*u02
        _2 = d*u12
        _3 = d*u22
        R[i, 0] = _1*v20 + u00*v00 + u01*v10
        R[i, 1] = _1*v21 + u00*v01 + u01*v11
        R[i, 2] = _1*v22 + u00*v02 + u01*v12
        R[i, 3] = _2*v20 + u10*v00 + u11*v10
        R[i, 4] = _2*v21 + u10*v01 + u11*v11
        R[i, 5] = _2*v22 + u10*v02 + u11*v12
        R[i, 6] = _3*v20 + u20*v00 + u21*v10
        R[i, 7] = _3*v21 + u20*v01 + u21*v11
        R[i, 8] = _3*v22 + u20*v02 + u21*v12
    return bad


def polar_rotation_scalar(u00, u01, u02, u10, u11, u12, u20, u21, u22, v00, v01, v02, v10, v11, v12, v20, v21, v22):
    """U diag(1, 1, d) Vt with d = sign(det U det Vt): the nearest rotation to U S Vt. Single-input path (floats in, one tuple of floats per output)."""
    d = math.copysign(1.0, (u00*u11*u22 - u00*u12*u21 - u01*u10*u22 + u01*u12*u20 + u02*u10*u21 - u02*u11*u20)*(v00*v11*v22 - v00*v12*v21 - v01*v10*v22 + v01*v12*v20 + v02*v10*v21 - v02*v11*v20))
    _1 = d*u02
    _2 = d*u12
    _3 = d*u22
    return (_1*v20 + u00*v00 + u01*v10, _1*v21 + u00*v01 + u01*v11, _1*v22 + u00*v02 + u01*v12, _2*v20 + u10*v00 + u11*v10, _2*v21 + u10*v01 + u11*v11, _2*v22 + u10*v02 + u11*v12, _3*v20 + u20*v00 + u21*v10, _3*v21 + u20*v01 + u21*v11, _3*v22 + u20*v02 + u21*v12),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
polar_rotation_scalar_jit = jit(polar_rotation_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_polar_rotation_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def polar_rotation_single(U, Vt, atol, R):
    """U diag(1, 1, d) Vt with d = sign(det U det Vt): the nearest rotation to U S Vt.

    Single-input path, compiled. Inputs U (3, 3), Vt (3, 3), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(U, 9, _polar_rotation_plan[0], atol) and screen_one(Vt, 9, _polar_rotation_plan[1], atol)):
        return False
    res = polar_rotation_scalar_jit(U[0, 0], U[0, 1], U[0, 2], U[1, 0], U[1, 1], U[1, 2], U[2, 0], U[2, 1], U[2, 2], Vt[0, 0], Vt[0, 1], Vt[0, 2], Vt[1, 0], Vt[1, 1], Vt[1, 2], Vt[2, 0], Vt[2, 1], Vt[2, 2])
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
def uniform_quat(u, q, atol=ATOL):
    """Shoemake: (sqrt(1-u1) sin 2pi u2, sqrt(1-u1) cos 2pi u2, sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3), w >= 0.

    Batch path. Inputs u (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (u: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.uniform_kernel``.
    """
    rows = u.shape[0]
    bad = 0
    u_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((7, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                u_b[col, j] = u[i, col]
        for j in range(block):
            bad += not ((abs(u_b[0, j]) < math.inf) & (abs(u_b[1, j]) < math.inf) & (abs(u_b[2, j]) < math.inf))
        for j in range(block):
            u2 = u_b[1, j]
            u3 = u_b[2, j]
            _1 = 2*math.pi
            _2 = _1*u2
            cross_b[1, j] = _2
            _4 = _1*u3
            cross_b[2, j] = _4
        for j in range(block):
            u2 = u_b[1, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            _f1 = _trig.sincos_reduced(2 * math.pi * u2)[0]
            cross_b[0, j] = _f1
            _f2, _f3 = _trig.sincos_reduced(_2)
            cross_b[3, j] = _f2
            cross_b[4, j] = _f3
            _f4, _f5 = _trig.sincos_reduced(_4)
            cross_b[5, j] = _f4
            cross_b[6, j] = _f5
        n_redo = 0
        for j in range(block):
            u2 = u_b[1, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(2 * math.pi * u2) <= _trig.LIMIT) & (abs(_2) <= _trig.LIMIT) & (abs(_4) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            u2 = u_b[1, j]
            _2 = cross_b[1, j]
            _4 = cross_b[2, j]
            if not (abs(2 * math.pi * u2) <= _trig.LIMIT):
                cross_b[0, j] = math.sin(2 * math.pi * u2)
            if not (abs(_2) <= _trig.LIMIT):
                cross_b[3, j] = math.sin(_2)
                cross_b[4, j] = math.cos(_2)
            if not (abs(_4) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(_4)
                cross_b[6, j] = math.cos(_4)
        for j in range(block):
            u1 = u_b[0, j]
            _f1 = cross_b[0, j]
            _f2 = cross_b[3, j]
            _f3 = cross_b[4, j]
            _f4 = cross_b[5, j]
            _f5 = cross_b[6, j]
            r1 = math.sqrt(1 - u1)
            r2 = math.sqrt(u1)
            sg = math.copysign(1.0, _f1)
            _3 = r1*sg
            _5 = r2*sg
            q_b[0, j] = _3 * _f2
            q_b[1, j] = _3 * _f3
            q_b[2, j] = _5 * _f4
            q_b[3, j] = _5 * _f5
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def uniform_quat_scalar(u1, u2, u3):
    """Shoemake: (sqrt(1-u1) sin 2pi u2, sqrt(1-u1) cos 2pi u2, sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3), w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    r1 = math.sqrt(1 - u1)
    r2 = math.sqrt(u1)
    sg = math.copysign(1.0, _trig.sin(2*math.pi*u2))
    _1 = 2*math.pi
    _2 = _1*u2
    _3 = r1*sg
    _4 = _1*u3
    _5 = r2*sg
    return (_3*_trig.sin(_2), _3*_trig.cos(_2), _5*_trig.sin(_4), _5*_trig.cos(_4)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
uniform_quat_scalar_jit = jit(uniform_quat_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_uniform_quat_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def uniform_quat_single(u, atol, q):
    """Shoemake: (sqrt(1-u1) sin 2pi u2, sqrt(1-u1) cos 2pi u2, sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3), w >= 0.

    Single-input path, compiled. Inputs u (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(u, 3, _uniform_quat_plan[0], atol)):
        return False
    res = uniform_quat_scalar_jit(u[0], u[1], u[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def shortest_arc(a, b, h, atol=ATOL):
    """(|a||b| + a.b, b x a) (|b x a|^2 / (|a||b| - a.b) for a.b < 0): the unnormalised quaternion of the shortest rotation taking b onto a.

    Batch path. Inputs a (n, 3), b (n, 3) (rows flattened C-order); outputs h (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (a: Finite; b: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.ops.shortest_arc_kernel``.
    """
    rows = a.shape[0]
    bad = 0
    for i in range(rows):
        bad += not ((abs(a[i, 0]) < math.inf) & (abs(a[i, 1]) < math.inf) & (abs(a[i, 2]) < math.inf) & (abs(b[i, 0]) < math.inf) & (abs(b[i, 1]) < math.inf) & (abs(b[i, 2]) < math.inf))
        a0 = a[i, 0]
        a1 = a[i, 1]
        a2 = a[i, 2]
        b0 = b[i, 0]
        b1 = b[i, 1]
        b2 = b[i, 2]
        c0_w = a1*b2
        c0_e = _trig.fma(-b2, a1, c0_w)
        c0_f = _trig.fma(b1, a2, -c0_w)
        c0 = c0_e + c0_f
        c1_w = a2*b0
        c1_e = _trig.fma(-b0, a2, c1_w)
        c1_f = _trig.fma(b2, a0, -c1_w)
        c1 = c1_e + c1_f
        c2_w = a0*b1
        c2_e = _trig.fma(-b1, a0, c2_w)
        c2_f = _trig.fma(b0, a1, -c2_w)
        c2 = c2_e + c2_f
        n_ab = math.sqrt(a0*a0 + a1*a1 + a2*a2)*math.sqrt(b0*b0 + b1*b1 + b2*b2)
        d_ab = a0*b0 + a1*b1 + a2*b2
        den = n_ab + abs(d_ab)
        c_c = c0*c0 + c1*c1 + c2*c2
        _c1 = (d_ab < 0)
        den_t = den if _c1 else 1
        h0_then = c_c/den_t
        h0_else = d_ab + n_ab
        h0 = h0_then if _c1 else h0_else
        h[i, 0] = h0
        h[i, 1] = c0
        h[i, 2] = c1
        h[i, 3] = c2
    return bad


def shortest_arc_scalar(a0, a1, a2, b0, b1, b2):
    """(|a||b| + a.b, b x a) (|b x a|^2 / (|a||b| - a.b) for a.b < 0): the unnormalised quaternion of the shortest rotation taking b onto a. Single-input path (floats in, one tuple of floats per output)."""
    c0_w = a1*b2
    c0_e = _trig.fma(-b2, a1, c0_w)
    c0_f = _trig.fma(b1, a2, -c0_w)
    c0 = c0_e + c0_f
    c1_w = a2*b0
    c1_e = _trig.fma(-b0, a2, c1_w)
    c1_f = _trig.fma(b2, a0, -c1_w)
    c1 = c1_e + c1_f
    c2_w = a0*b1
    c2_e = _trig.fma(-b1, a0, c2_w)
    c2_f = _trig.fma(b0, a1, -c2_w)
    c2 = c2_e + c2_f
    n_ab = math.sqrt(a0*a0 + a1*a1 + a2*a2)*math.sqrt(b0*b0 + b1*b1 + b2*b2)
    d_ab = a0*b0 + a1*b1 + a2*b2
    den = n_ab + abs(d_ab)
    c_c = c0*c0 + c1*c1 + c2*c2
    if (d_ab < 0):
        h0 = c_c/den
    else:
        h0 = d_ab + n_ab
    return (h0, c0, c1, c2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
shortest_arc_scalar_jit = jit(shortest_arc_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_shortest_arc_plan = ((np.array([0], np.int64), np.array([math.inf], np.float64)), (np.array([0], np.int64), np.array([math.inf], np.float64)),)


@jit
def shortest_arc_single(a, b, atol, h):
    """(|a||b| + a.b, b x a) (|b x a|^2 / (|a||b| - a.b) for a.b < 0): the unnormalised quaternion of the shortest rotation taking b onto a.

    Single-input path, compiled. Inputs a (3,), b (3,), screened by their rules; outputs h (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(a, 3, _shortest_arc_plan[0], atol) and screen_one(b, 3, _shortest_arc_plan[1], atol)):
        return False
    res = shortest_arc_scalar_jit(a[0], a[1], a[2], b[0], b[1], b[2])
    h[0] = res[0][0]
    h[1] = res[0][1]
    h[2] = res[0][2]
    h[3] = res[0][3]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'quat_compose': Signature(inputs=(Arg(name='p', shape=(4,), rules=(Finite(),)), Arg(name='q', shape=(4,), rules=(Finite(),))), outputs=(('r', (4,)),)),
    'quat_inverse': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)),), outputs=(('r', (4,)),)),
    'quat_apply': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)), Arg(name='v', shape=(3,), rules=(Finite(1e+300),))), outputs=(('u', (3,)),)),
    'quat_apply_inverse': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)), Arg(name='v', shape=(3,), rules=(Finite(1e+300),))), outputs=(('u', (3,)),)),
    'quat_slerp': Signature(inputs=(Arg(name='p', shape=(4,), rules=(Finite(),)), Arg(name='q', shape=(4,), rules=(Finite(),)), Arg(name='t', shape=(), rules=(Finite(),))), outputs=(('r', (4,)),)),
    'quat_magnitude': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)),), outputs=(('angle', ()),)),
    'quat_normalize': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('r', (4,)),)),
    'quat_mean_matrix': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)), Arg(name='weight', shape=(), rules=(Finite(),))), outputs=(('m', (10,)),)),
    'quat_mean_matrix_unweighted': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)),), outputs=(('m', (10,)),)),
    'attitude_profile': Signature(inputs=(Arg(name='a', shape=(3,), rules=(Finite(1e+300),)), Arg(name='b', shape=(3,), rules=(Finite(1e+300),)), Arg(name='weight', shape=(), rules=(Finite(),))), outputs=(('B', (3, 3)),)),
    'davenport_matrix': Signature(inputs=(Arg(name='B', shape=(3, 3), rules=(Finite(),)),), outputs=(('K', (10,)),)),
    'align_residual': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Finite(),)), Arg(name='a', shape=(3,), rules=(Finite(),)), Arg(name='b', shape=(3,), rules=(Finite(),)), Arg(name='weight', shape=(), rules=(Finite(),))), outputs=(('e', ()),)),
    'polar_rotation': Signature(inputs=(Arg(name='U', shape=(3, 3), rules=(Finite(),)), Arg(name='Vt', shape=(3, 3), rules=(Finite(),))), outputs=(('R', (3, 3)),)),
    'uniform_quat': Signature(inputs=(Arg(name='u', shape=(3,), rules=(Finite(),)),), outputs=(('q', (4,)),)),
    'shortest_arc': Signature(inputs=(Arg(name='a', shape=(3,), rules=(Finite(),)), Arg(name='b', shape=(3,), rules=(Finite(),))), outputs=(('h', (4,)),)),
}
