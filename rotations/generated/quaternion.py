# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
# Derived in rotations/derivations/quaternion.py; printed by rotations/codegen/emit.py.
# SymPy 1.14.0; sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): 736d987de1953d3c7d4ea40c8831e1d40123e9e638d1f97071ff8c983a43b51e
# sha256 of this file without this line: 5bd0ad153f9b39d157f3b34459b1d16e2fb7813a49f6e72aed18107a116f22f0
"""Generated kernels: quat_multiply, quat_to_matrix, matrix_to_quat, rotvec_to_quat, quat_to_rotvec."""
import math

import numpy as np

from .. import _trig
from .._jit import jit
from ..spec import ATOL, Arg, Finite, IsRotation, NonZero, Rescaled, Signature, screen_one
from .so3 import rotation_residual_scalar_jit

BLOCK = 512


@jit
def quat_multiply(p, q, r, atol=ATOL):
    """Hamilton product p q (scalar first), each component a compensated dot product (one rounding).

    Batch path. Inputs p (n, 4), q (n, 4) (rows flattened C-order); outputs r (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (p: Finite, NonZero; q: Finite, NonZero; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.quaternion.multiply_kernel``.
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
            bad += not ((abs(p_b[0, j]) < 1e+150) & (abs(p_b[1, j]) < 1e+150) & (abs(p_b[2, j]) < 1e+150) & (abs(p_b[3, j]) < 1e+150) & ((p_b[0, j] != 0) | (p_b[1, j] != 0) | (p_b[2, j] != 0) | (p_b[3, j] != 0)) & (abs(q_b[0, j]) < 1e+150) & (abs(q_b[1, j]) < 1e+150) & (abs(q_b[2, j]) < 1e+150) & (abs(q_b[3, j]) < 1e+150) & ((q_b[0, j] != 0) | (q_b[1, j] != 0) | (q_b[2, j] != 0) | (q_b[3, j] != 0)))
        for j in range(block):
            pw = p_b[0, j]
            px = p_b[1, j]
            py = p_b[2, j]
            pz = p_b[3, j]
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            h00_p = pw*qw
            h00_e = _trig.fma(pw, qw, -h00_p)
            h01_p = px*qx
            h01_e = _trig.fma(px, qx, -h01_p)
            h01_n = -h01_p
            h01_ne = -h01_e
            h0s1_s = h00_p + h01_n
            h0s1_bb = -h00_p + h0s1_s
            h0s1_t1 = -h0s1_bb + h0s1_s
            h0s1_t2 = h00_p - h0s1_t1
            h0s1_t3 = h01_n - h0s1_bb
            h0s1_e = h0s1_t2 + h0s1_t3
            h02_p = py*qy
            h02_e = _trig.fma(py, qy, -h02_p)
            h02_n = -h02_p
            h02_ne = -h02_e
            h0s2_s = h02_n + h0s1_s
            h0s2_bb = -h0s1_s + h0s2_s
            h0s2_t1 = -h0s2_bb + h0s2_s
            h0s2_t2 = h0s1_s - h0s2_t1
            h0s2_t3 = h02_n - h0s2_bb
            h0s2_e = h0s2_t2 + h0s2_t3
            h03_p = pz*qz
            h03_e = _trig.fma(pz, qz, -h03_p)
            h03_n = -h03_p
            h03_ne = -h03_e
            h0s3_s = h03_n + h0s2_s
            h0s3_bb = -h0s2_s + h0s3_s
            h0s3_t1 = -h0s3_bb + h0s3_s
            h0s3_t2 = h0s2_s - h0s3_t1
            h0s3_t3 = h03_n - h0s3_bb
            h0s3_e = h0s3_t2 + h0s3_t3
            h0_l0 = h00_e + h01_ne
            h0_l1 = h0_l0 + h0s1_e
            h0_l2 = h02_ne + h0_l1
            h0_l3 = h0_l2 + h0s2_e
            h0_l4 = h03_ne + h0_l3
            h0_l5 = h0_l4 + h0s3_e
            r0 = h0_l5 + h0s3_s
            h10_p = pw*qx
            h10_e = _trig.fma(pw, qx, -h10_p)
            h11_p = px*qw
            h11_e = _trig.fma(px, qw, -h11_p)
            h1s1_s = h10_p + h11_p
            h1s1_bb = -h10_p + h1s1_s
            h1s1_t1 = -h1s1_bb + h1s1_s
            h1s1_t2 = h10_p - h1s1_t1
            h1s1_t3 = h11_p - h1s1_bb
            h1s1_e = h1s1_t2 + h1s1_t3
            h12_p = py*qz
            h12_e = _trig.fma(py, qz, -h12_p)
            h1s2_s = h12_p + h1s1_s
            h1s2_bb = -h1s1_s + h1s2_s
            h1s2_t1 = -h1s2_bb + h1s2_s
            h1s2_t2 = h1s1_s - h1s2_t1
            h1s2_t3 = h12_p - h1s2_bb
            h1s2_e = h1s2_t2 + h1s2_t3
            h13_p = pz*qy
            h13_e = _trig.fma(pz, qy, -h13_p)
            h13_n = -h13_p
            h13_ne = -h13_e
            h1s3_s = h13_n + h1s2_s
            h1s3_bb = -h1s2_s + h1s3_s
            h1s3_t1 = -h1s3_bb + h1s3_s
            h1s3_t2 = h1s2_s - h1s3_t1
            h1s3_t3 = h13_n - h1s3_bb
            h1s3_e = h1s3_t2 + h1s3_t3
            h1_l0 = h10_e + h11_e
            h1_l1 = h1_l0 + h1s1_e
            h1_l2 = h12_e + h1_l1
            h1_l3 = h1_l2 + h1s2_e
            h1_l4 = h13_ne + h1_l3
            h1_l5 = h1_l4 + h1s3_e
            r1 = h1_l5 + h1s3_s
            h20_p = pw*qy
            h20_e = _trig.fma(pw, qy, -h20_p)
            h21_p = px*qz
            h21_e = _trig.fma(px, qz, -h21_p)
            h21_n = -h21_p
            h21_ne = -h21_e
            h2s1_s = h20_p + h21_n
            h2s1_bb = -h20_p + h2s1_s
            h2s1_t1 = -h2s1_bb + h2s1_s
            h2s1_t2 = h20_p - h2s1_t1
            h2s1_t3 = h21_n - h2s1_bb
            h2s1_e = h2s1_t2 + h2s1_t3
            h22_p = py*qw
            h22_e = _trig.fma(py, qw, -h22_p)
            h2s2_s = h22_p + h2s1_s
            h2s2_bb = -h2s1_s + h2s2_s
            h2s2_t1 = -h2s2_bb + h2s2_s
            h2s2_t2 = h2s1_s - h2s2_t1
            h2s2_t3 = h22_p - h2s2_bb
            h2s2_e = h2s2_t2 + h2s2_t3
            h23_p = pz*qx
            h23_e = _trig.fma(pz, qx, -h23_p)
            h2s3_s = h23_p + h2s2_s
            h2s3_bb = -h2s2_s + h2s3_s
            h2s3_t1 = -h2s3_bb + h2s3_s
            h2s3_t2 = h2s2_s - h2s3_t1
            h2s3_t3 = h23_p - h2s3_bb
            h2s3_e = h2s3_t2 + h2s3_t3
            h2_l0 = h20_e + h21_ne
            h2_l1 = h2_l0 + h2s1_e
            h2_l2 = h22_e + h2_l1
            h2_l3 = h2_l2 + h2s2_e
            h2_l4 = h23_e + h2_l3
            h2_l5 = h2_l4 + h2s3_e
            r2 = h2_l5 + h2s3_s
            h30_p = pw*qz
            h30_e = _trig.fma(pw, qz, -h30_p)
            h31_p = px*qy
            h31_e = _trig.fma(px, qy, -h31_p)
            h3s1_s = h30_p + h31_p
            h3s1_bb = -h30_p + h3s1_s
            h3s1_t1 = -h3s1_bb + h3s1_s
            h3s1_t2 = h30_p - h3s1_t1
            h3s1_t3 = h31_p - h3s1_bb
            h3s1_e = h3s1_t2 + h3s1_t3
            h32_p = py*qx
            h32_e = _trig.fma(py, qx, -h32_p)
            h32_n = -h32_p
            h32_ne = -h32_e
            h3s2_s = h32_n + h3s1_s
            h3s2_bb = -h3s1_s + h3s2_s
            h3s2_t1 = -h3s2_bb + h3s2_s
            h3s2_t2 = h3s1_s - h3s2_t1
            h3s2_t3 = h32_n - h3s2_bb
            h3s2_e = h3s2_t2 + h3s2_t3
            h33_p = pz*qw
            h33_e = _trig.fma(pz, qw, -h33_p)
            h3s3_s = h33_p + h3s2_s
            h3s3_bb = -h3s2_s + h3s3_s
            h3s3_t1 = -h3s3_bb + h3s3_s
            h3s3_t2 = h3s2_s - h3s3_t1
            h3s3_t3 = h33_p - h3s3_bb
            h3s3_e = h3s3_t2 + h3s3_t3
            h3_l0 = h30_e + h31_e
            h3_l1 = h3_l0 + h3s1_e
            h3_l2 = h32_ne + h3_l1
            h3_l3 = h3_l2 + h3s2_e
            h3_l4 = h33_e + h3_l3
            h3_l5 = h3_l4 + h3s3_e
            r3 = h3_l5 + h3s3_s
            r_b[0, j] = r0
            r_b[1, j] = r1
            r_b[2, j] = r2
            r_b[3, j] = r3
        for j in range(block):
            i = lo + j
            for col in range(4):
                r[i, col] = r_b[col, j]
    return bad


def quat_multiply_scalar(pw, px, py, pz, qw, qx, qy, qz):
    """Hamilton product p q (scalar first), each component a compensated dot product (one rounding). Single-input path (floats in, one tuple of floats per output)."""
    h00_p = pw*qw
    h00_e = _trig.fma(pw, qw, -h00_p)
    h01_p = px*qx
    h01_e = _trig.fma(px, qx, -h01_p)
    h01_n = -h01_p
    h01_ne = -h01_e
    h0s1_s = h00_p + h01_n
    h0s1_bb = -h00_p + h0s1_s
    h0s1_t1 = -h0s1_bb + h0s1_s
    h0s1_t2 = h00_p - h0s1_t1
    h0s1_t3 = h01_n - h0s1_bb
    h0s1_e = h0s1_t2 + h0s1_t3
    h02_p = py*qy
    h02_e = _trig.fma(py, qy, -h02_p)
    h02_n = -h02_p
    h02_ne = -h02_e
    h0s2_s = h02_n + h0s1_s
    h0s2_bb = -h0s1_s + h0s2_s
    h0s2_t1 = -h0s2_bb + h0s2_s
    h0s2_t2 = h0s1_s - h0s2_t1
    h0s2_t3 = h02_n - h0s2_bb
    h0s2_e = h0s2_t2 + h0s2_t3
    h03_p = pz*qz
    h03_e = _trig.fma(pz, qz, -h03_p)
    h03_n = -h03_p
    h03_ne = -h03_e
    h0s3_s = h03_n + h0s2_s
    h0s3_bb = -h0s2_s + h0s3_s
    h0s3_t1 = -h0s3_bb + h0s3_s
    h0s3_t2 = h0s2_s - h0s3_t1
    h0s3_t3 = h03_n - h0s3_bb
    h0s3_e = h0s3_t2 + h0s3_t3
    h0_l0 = h00_e + h01_ne
    h0_l1 = h0_l0 + h0s1_e
    h0_l2 = h02_ne + h0_l1
    h0_l3 = h0_l2 + h0s2_e
    h0_l4 = h03_ne + h0_l3
    h0_l5 = h0_l4 + h0s3_e
    r0 = h0_l5 + h0s3_s
    h10_p = pw*qx
    h10_e = _trig.fma(pw, qx, -h10_p)
    h11_p = px*qw
    h11_e = _trig.fma(px, qw, -h11_p)
    h1s1_s = h10_p + h11_p
    h1s1_bb = -h10_p + h1s1_s
    h1s1_t1 = -h1s1_bb + h1s1_s
    h1s1_t2 = h10_p - h1s1_t1
    h1s1_t3 = h11_p - h1s1_bb
    h1s1_e = h1s1_t2 + h1s1_t3
    h12_p = py*qz
    h12_e = _trig.fma(py, qz, -h12_p)
    h1s2_s = h12_p + h1s1_s
    h1s2_bb = -h1s1_s + h1s2_s
    h1s2_t1 = -h1s2_bb + h1s2_s
    h1s2_t2 = h1s1_s - h1s2_t1
    h1s2_t3 = h12_p - h1s2_bb
    h1s2_e = h1s2_t2 + h1s2_t3
    h13_p = pz*qy
    h13_e = _trig.fma(pz, qy, -h13_p)
    h13_n = -h13_p
    h13_ne = -h13_e
    h1s3_s = h13_n + h1s2_s
    h1s3_bb = -h1s2_s + h1s3_s
    h1s3_t1 = -h1s3_bb + h1s3_s
    h1s3_t2 = h1s2_s - h1s3_t1
    h1s3_t3 = h13_n - h1s3_bb
    h1s3_e = h1s3_t2 + h1s3_t3
    h1_l0 = h10_e + h11_e
    h1_l1 = h1_l0 + h1s1_e
    h1_l2 = h12_e + h1_l1
    h1_l3 = h1_l2 + h1s2_e
    h1_l4 = h13_ne + h1_l3
    h1_l5 = h1_l4 + h1s3_e
    r1 = h1_l5 + h1s3_s
    h20_p = pw*qy
    h20_e = _trig.fma(pw, qy, -h20_p)
    h21_p = px*qz
    h21_e = _trig.fma(px, qz, -h21_p)
    h21_n = -h21_p
    h21_ne = -h21_e
    h2s1_s = h20_p + h21_n
    h2s1_bb = -h20_p + h2s1_s
    h2s1_t1 = -h2s1_bb + h2s1_s
    h2s1_t2 = h20_p - h2s1_t1
    h2s1_t3 = h21_n - h2s1_bb
    h2s1_e = h2s1_t2 + h2s1_t3
    h22_p = py*qw
    h22_e = _trig.fma(py, qw, -h22_p)
    h2s2_s = h22_p + h2s1_s
    h2s2_bb = -h2s1_s + h2s2_s
    h2s2_t1 = -h2s2_bb + h2s2_s
    h2s2_t2 = h2s1_s - h2s2_t1
    h2s2_t3 = h22_p - h2s2_bb
    h2s2_e = h2s2_t2 + h2s2_t3
    h23_p = pz*qx
    h23_e = _trig.fma(pz, qx, -h23_p)
    h2s3_s = h23_p + h2s2_s
    h2s3_bb = -h2s2_s + h2s3_s
    h2s3_t1 = -h2s3_bb + h2s3_s
    h2s3_t2 = h2s2_s - h2s3_t1
    h2s3_t3 = h23_p - h2s3_bb
    h2s3_e = h2s3_t2 + h2s3_t3
    h2_l0 = h20_e + h21_ne
    h2_l1 = h2_l0 + h2s1_e
    h2_l2 = h22_e + h2_l1
    h2_l3 = h2_l2 + h2s2_e
    h2_l4 = h23_e + h2_l3
    h2_l5 = h2_l4 + h2s3_e
    r2 = h2_l5 + h2s3_s
    h30_p = pw*qz
    h30_e = _trig.fma(pw, qz, -h30_p)
    h31_p = px*qy
    h31_e = _trig.fma(px, qy, -h31_p)
    h3s1_s = h30_p + h31_p
    h3s1_bb = -h30_p + h3s1_s
    h3s1_t1 = -h3s1_bb + h3s1_s
    h3s1_t2 = h30_p - h3s1_t1
    h3s1_t3 = h31_p - h3s1_bb
    h3s1_e = h3s1_t2 + h3s1_t3
    h32_p = py*qx
    h32_e = _trig.fma(py, qx, -h32_p)
    h32_n = -h32_p
    h32_ne = -h32_e
    h3s2_s = h32_n + h3s1_s
    h3s2_bb = -h3s1_s + h3s2_s
    h3s2_t1 = -h3s2_bb + h3s2_s
    h3s2_t2 = h3s1_s - h3s2_t1
    h3s2_t3 = h32_n - h3s2_bb
    h3s2_e = h3s2_t2 + h3s2_t3
    h33_p = pz*qw
    h33_e = _trig.fma(pz, qw, -h33_p)
    h3s3_s = h33_p + h3s2_s
    h3s3_bb = -h3s2_s + h3s3_s
    h3s3_t1 = -h3s3_bb + h3s3_s
    h3s3_t2 = h3s2_s - h3s3_t1
    h3s3_t3 = h33_p - h3s3_bb
    h3s3_e = h3s3_t2 + h3s3_t3
    h3_l0 = h30_e + h31_e
    h3_l1 = h3_l0 + h3s1_e
    h3_l2 = h32_ne + h3_l1
    h3_l3 = h3_l2 + h3s2_e
    h3_l4 = h33_e + h3_l3
    h3_l5 = h3_l4 + h3s3_e
    r3 = h3_l5 + h3s3_s
    return (r0, r1, r2, r3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_multiply_scalar_jit = jit(quat_multiply_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_multiply_plan = ((np.array([0, 1], np.int64), np.array([1e+150, 0.0], np.float64)), (np.array([0, 1], np.int64), np.array([1e+150, 0.0], np.float64)),)


@jit
def quat_multiply_single(p, q, atol, r):
    """Hamilton product p q (scalar first), each component a compensated dot product (one rounding).

    Single-input path, compiled. Inputs p (4,), q (4,), screened by their rules; outputs r (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(p, 4, _quat_multiply_plan[0], atol) and screen_one(q, 4, _quat_multiply_plan[1], atol)):
        return False
    res = quat_multiply_scalar_jit(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3])
    r[0] = res[0][0]
    r[1] = res[0][1]
    r[2] = res[0][2]
    r[3] = res[0][3]
    return True



@jit
def quat_to_matrix(q, R, atol=ATOL):
    """R(q) = (q x q*) / |q|^2 as a matrix, |q|^2 in double-double.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs R (n, 9), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.quaternion.to_matrix_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    R_b = np.empty((9, BLOCK + 8))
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
            n0_p = qw*qw
            n0_e = _trig.fma(qw, qw, -n0_p)
            n1_p = qx*qx
            n1_e = _trig.fma(qx, qx, -n1_p)
            n2_p = qy*qy
            n2_e = _trig.fma(qy, qy, -n2_p)
            n3_p = qz*qz
            n3_e = _trig.fma(qz, qz, -n3_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            ns2_s = n3_p + ns1_s
            ns2_bb = -ns1_s + ns2_s
            ns2_t1 = -ns2_bb + ns2_s
            ns2_t2 = ns1_s - ns2_t1
            ns2_t3 = n3_p - ns2_bb
            ns2_e = ns2_t2 + ns2_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n3_e + n_l1
            n_l3 = n_l2 + ns0_e
            n_l4 = n_l3 + ns1_e
            n_lo = n_l4 + ns2_e
            n_inv = 1/ns2_s
            f = -n_inv*n_lo/ns2_s + n_inv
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
            R_b[0, j] = f*(_1 + _3 + _6)
            R_b[1, j] = f*(-_8 + 2*qx*qy)
            R_b[2, j] = f*(_10*qz + _9)
            R_b[3, j] = f*(_10*qy + _8)
            R_b[4, j] = f*(_11 + _2 + _6)
            R_b[5, j] = f*(-_12 + 2*qy*qz)
            R_b[6, j] = f*(-_9 + 2*qx*qz)
            R_b[7, j] = f*(_12 + 2*qy*qz)
            R_b[8, j] = f*(_11 + _3 + _4 + _5)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R[i, col] = R_b[col, j]
    return bad


def quat_to_matrix_scalar(qw, qx, qy, qz):
    """R(q) = (q x q*) / |q|^2 as a matrix, |q|^2 in double-double. Single-input path (floats in, one tuple of floats per output)."""
    n0_p = qw*qw
    n0_e = _trig.fma(qw, qw, -n0_p)
    n1_p = qx*qx
    n1_e = _trig.fma(qx, qx, -n1_p)
    n2_p = qy*qy
    n2_e = _trig.fma(qy, qy, -n2_p)
    n3_p = qz*qz
    n3_e = _trig.fma(qz, qz, -n3_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    ns2_s = n3_p + ns1_s
    ns2_bb = -ns1_s + ns2_s
    ns2_t1 = -ns2_bb + ns2_s
    ns2_t2 = ns1_s - ns2_t1
    ns2_t3 = n3_p - ns2_bb
    ns2_e = ns2_t2 + ns2_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n3_e + n_l1
    n_l3 = n_l2 + ns0_e
    n_l4 = n_l3 + ns1_e
    n_lo = n_l4 + ns2_e
    n_inv = 1/ns2_s
    f = -n_inv*n_lo/ns2_s + n_inv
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
    return (f*(_1 + _3 + _6), f*(-_8 + 2*qx*qy), f*(_10*qz + _9), f*(_10*qy + _8), f*(_11 + _2 + _6), f*(-_12 + 2*qy*qz), f*(-_9 + 2*qx*qz), f*(_12 + 2*qy*qz), f*(_11 + _3 + _4 + _5)),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_matrix_scalar_jit = jit(quat_to_matrix_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_matrix_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_matrix_single(q, atol, R):
    """R(q) = (q x q*) / |q|^2 as a matrix, |q|^2 in double-double.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs R (3, 3), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_matrix_plan[0], atol)):
        return False
    res = quat_to_matrix_scalar_jit(q[0], q[1], q[2], q[3])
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
def matrix_to_quat(R, q, atol=ATOL):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0; K and the norm in double-double, one rounding.

    Batch path. Inputs R (n, 3, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (R: IsRotation; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.quaternion.from_matrix_kernel``.
    """
    rows = R.shape[0]
    bad = 0
    R_b = np.empty((9, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(9):
                R_b[col, j] = R[i, col]
        for j in range(block):
            (_err_R0,), (_det_R0,) = rotation_residual_scalar_jit(R_b[0, j], R_b[1, j], R_b[2, j], R_b[3, j], R_b[4, j], R_b[5, j], R_b[6, j], R_b[7, j], R_b[8, j])
            bad += not ((_err_R0 <= atol) & (_det_R0 > 0))
        for j in range(block):
            r00 = R_b[0, j]
            r01 = R_b[1, j]
            r02 = R_b[2, j]
            r10 = R_b[3, j]
            r11 = R_b[4, j]
            r12 = R_b[5, j]
            r20 = R_b[6, j]
            r21 = R_b[7, j]
            r22 = R_b[8, j]
            K00_in0 = 1
            K00s0_s = K00_in0 + r00
            K00s0_bb = -K00_in0 + K00s0_s
            K00s0_t1 = -K00s0_bb + K00s0_s
            K00s0_t2 = K00_in0 - K00s0_t1
            K00s0_t3 = -K00s0_bb + r00
            K00s0_e = K00s0_t2 + K00s0_t3
            K00s1_s = K00s0_s + r11
            K00s1_bb = -K00s0_s + K00s1_s
            K00s1_t1 = -K00s1_bb + K00s1_s
            K00s1_t2 = K00s0_s - K00s1_t1
            K00s1_t3 = -K00s1_bb + r11
            K00s1_e = K00s1_t2 + K00s1_t3
            K00s2_s = K00s1_s + r22
            K00s2_bb = -K00s1_s + K00s2_s
            K00s2_t1 = -K00s2_bb + K00s2_s
            K00s2_t2 = K00s1_s - K00s2_t1
            K00s2_t3 = -K00s2_bb + r22
            K00s2_e = K00s2_t2 + K00s2_t3
            K00_l0 = K00s0_e + K00s1_e
            K00_l1 = K00_l0 + K00s2_e
            K00_lo = K00_l1
            K01_in0 = -r12
            K01s0_s = K01_in0 + r21
            K01s0_bb = -K01_in0 + K01s0_s
            K01s0_t1 = -K01s0_bb + K01s0_s
            K01s0_t2 = K01_in0 - K01s0_t1
            K01s0_t3 = -K01s0_bb + r21
            K01s0_e = K01s0_t2 + K01s0_t3
            K01_lo = K01s0_e
            K02_in0 = -r20
            K02s0_s = K02_in0 + r02
            K02s0_bb = -K02_in0 + K02s0_s
            K02s0_t1 = -K02s0_bb + K02s0_s
            K02s0_t2 = K02_in0 - K02s0_t1
            K02s0_t3 = -K02s0_bb + r02
            K02s0_e = K02s0_t2 + K02s0_t3
            K02_lo = K02s0_e
            K03_in0 = -r01
            K03s0_s = K03_in0 + r10
            K03s0_bb = -K03_in0 + K03s0_s
            K03s0_t1 = -K03s0_bb + K03s0_s
            K03s0_t2 = K03_in0 - K03s0_t1
            K03s0_t3 = -K03s0_bb + r10
            K03s0_e = K03s0_t2 + K03s0_t3
            K03_lo = K03s0_e
            K11_in0 = 1
            K11_in1 = -r11
            K11_in2 = -r22
            K11s0_s = K11_in0 + K11_in1
            K11s0_bb = -K11_in0 + K11s0_s
            K11s0_t1 = -K11s0_bb + K11s0_s
            K11s0_t2 = K11_in0 - K11s0_t1
            K11s0_t3 = K11_in1 - K11s0_bb
            K11s0_e = K11s0_t2 + K11s0_t3
            K11s1_s = K11_in2 + K11s0_s
            K11s1_bb = -K11s0_s + K11s1_s
            K11s1_t1 = -K11s1_bb + K11s1_s
            K11s1_t2 = K11s0_s - K11s1_t1
            K11s1_t3 = K11_in2 - K11s1_bb
            K11s1_e = K11s1_t2 + K11s1_t3
            K11s2_s = K11s1_s + r00
            K11s2_bb = -K11s1_s + K11s2_s
            K11s2_t1 = -K11s2_bb + K11s2_s
            K11s2_t2 = K11s1_s - K11s2_t1
            K11s2_t3 = -K11s2_bb + r00
            K11s2_e = K11s2_t2 + K11s2_t3
            K11_l0 = K11s0_e + K11s1_e
            K11_l1 = K11_l0 + K11s2_e
            K11_lo = K11_l1
            K12s0_s = r01 + r10
            K12s0_bb = K12s0_s - r01
            K12s0_t1 = -K12s0_bb + K12s0_s
            K12s0_t2 = -K12s0_t1 + r01
            K12s0_t3 = -K12s0_bb + r10
            K12s0_e = K12s0_t2 + K12s0_t3
            K12_lo = K12s0_e
            K13s0_s = r02 + r20
            K13s0_bb = K13s0_s - r02
            K13s0_t1 = -K13s0_bb + K13s0_s
            K13s0_t2 = -K13s0_t1 + r02
            K13s0_t3 = -K13s0_bb + r20
            K13s0_e = K13s0_t2 + K13s0_t3
            K13_lo = K13s0_e
            K22_in0 = 1
            K22_in1 = -r00
            K22_in2 = -r22
            K22s0_s = K22_in0 + K22_in1
            K22s0_bb = -K22_in0 + K22s0_s
            K22s0_t1 = -K22s0_bb + K22s0_s
            K22s0_t2 = K22_in0 - K22s0_t1
            K22s0_t3 = K22_in1 - K22s0_bb
            K22s0_e = K22s0_t2 + K22s0_t3
            K22s1_s = K22_in2 + K22s0_s
            K22s1_bb = -K22s0_s + K22s1_s
            K22s1_t1 = -K22s1_bb + K22s1_s
            K22s1_t2 = K22s0_s - K22s1_t1
            K22s1_t3 = K22_in2 - K22s1_bb
            K22s1_e = K22s1_t2 + K22s1_t3
            K22s2_s = K22s1_s + r11
            K22s2_bb = -K22s1_s + K22s2_s
            K22s2_t1 = -K22s2_bb + K22s2_s
            K22s2_t2 = K22s1_s - K22s2_t1
            K22s2_t3 = -K22s2_bb + r11
            K22s2_e = K22s2_t2 + K22s2_t3
            K22_l0 = K22s0_e + K22s1_e
            K22_l1 = K22_l0 + K22s2_e
            K22_lo = K22_l1
            K23s0_s = r12 + r21
            K23s0_bb = K23s0_s - r12
            K23s0_t1 = -K23s0_bb + K23s0_s
            K23s0_t2 = -K23s0_t1 + r12
            K23s0_t3 = -K23s0_bb + r21
            K23s0_e = K23s0_t2 + K23s0_t3
            K23_lo = K23s0_e
            K33_in0 = 1
            K33_in1 = -r00
            K33_in2 = -r11
            K33s0_s = K33_in0 + K33_in1
            K33s0_bb = -K33_in0 + K33s0_s
            K33s0_t1 = -K33s0_bb + K33s0_s
            K33s0_t2 = K33_in0 - K33s0_t1
            K33s0_t3 = K33_in1 - K33s0_bb
            K33s0_e = K33s0_t2 + K33s0_t3
            K33s1_s = K33_in2 + K33s0_s
            K33s1_bb = -K33s0_s + K33s1_s
            K33s1_t1 = -K33s1_bb + K33s1_s
            K33s1_t2 = K33s0_s - K33s1_t1
            K33s1_t3 = K33_in2 - K33s1_bb
            K33s1_e = K33s1_t2 + K33s1_t3
            K33s2_s = K33s1_s + r22
            K33s2_bb = -K33s1_s + K33s2_s
            K33s2_t1 = -K33s2_bb + K33s2_s
            K33s2_t2 = K33s1_s - K33s2_t1
            K33s2_t3 = -K33s2_bb + r22
            K33s2_e = K33s2_t2 + K33s2_t3
            K33_l0 = K33s0_e + K33s1_e
            K33_l1 = K33_l0 + K33s2_e
            K33_lo = K33_l1
            _k1_0 = K00s2_s
            _k1_1 = K11s2_s
            _k1_2 = K22s2_s
            _k1_3 = K33s2_s
            _k1 = 0 if _k1_0 >= _k1_1 and _k1_0 >= _k1_2 and _k1_0 >= _k1_3 else 1 if _k1_1 >= _k1_2 and _k1_1 >= _k1_3 else 2 if _k1_2 >= _k1_3 else 3
            k0_o0 = K00s2_s
            l0_o0 = K00_lo
            k1_o0 = K01s0_s
            l1_o0 = K01_lo
            k2_o0 = K02s0_s
            l2_o0 = K02_lo
            k3_o0 = K03s0_s
            l3_o0 = K03_lo
            k0_o1 = K01s0_s
            l0_o1 = K01_lo
            k1_o1 = K11s2_s
            l1_o1 = K11_lo
            k2_o1 = K12s0_s
            l2_o1 = K12_lo
            k3_o1 = K13s0_s
            l3_o1 = K13_lo
            k0_o2 = K02s0_s
            l0_o2 = K02_lo
            k1_o2 = K12s0_s
            l1_o2 = K12_lo
            k2_o2 = K22s2_s
            l2_o2 = K22_lo
            k3_o2 = K23s0_s
            l3_o2 = K23_lo
            k0_o3 = K03s0_s
            l0_o3 = K03_lo
            k1_o3 = K13s0_s
            l1_o3 = K13_lo
            k2_o3 = K23s0_s
            l2_o3 = K23_lo
            k3_o3 = K33s2_s
            l3_o3 = K33_lo
            k0 = k0_o0 if _k1 == 0 else k0_o1 if _k1 == 1 else k0_o2 if _k1 == 2 else k0_o3
            l0 = l0_o0 if _k1 == 0 else l0_o1 if _k1 == 1 else l0_o2 if _k1 == 2 else l0_o3
            k1 = k1_o0 if _k1 == 0 else k1_o1 if _k1 == 1 else k1_o2 if _k1 == 2 else k1_o3
            l1 = l1_o0 if _k1 == 0 else l1_o1 if _k1 == 1 else l1_o2 if _k1 == 2 else l1_o3
            k2 = k2_o0 if _k1 == 0 else k2_o1 if _k1 == 1 else k2_o2 if _k1 == 2 else k2_o3
            l2 = l2_o0 if _k1 == 0 else l2_o1 if _k1 == 1 else l2_o2 if _k1 == 2 else l2_o3
            k3 = k3_o0 if _k1 == 0 else k3_o1 if _k1 == 1 else k3_o2 if _k1 == 2 else k3_o3
            l3 = l3_o0 if _k1 == 0 else l3_o1 if _k1 == 1 else l3_o2 if _k1 == 2 else l3_o3
            kn0_p = k0*k0
            kn0_e = _trig.fma(k0, k0, -kn0_p)
            kn1_p = k1*k1
            kn1_e = _trig.fma(k1, k1, -kn1_p)
            kn2_p = k2*k2
            kn2_e = _trig.fma(k2, k2, -kn2_p)
            kn3_p = k3*k3
            kn3_e = _trig.fma(k3, k3, -kn3_p)
            kns0_s = kn0_p + kn1_p
            kns0_bb = -kn0_p + kns0_s
            kns0_t1 = -kns0_bb + kns0_s
            kns0_t2 = kn0_p - kns0_t1
            kns0_t3 = kn1_p - kns0_bb
            kns0_e = kns0_t2 + kns0_t3
            kns1_s = kn2_p + kns0_s
            kns1_bb = -kns0_s + kns1_s
            kns1_t1 = -kns1_bb + kns1_s
            kns1_t2 = kns0_s - kns1_t1
            kns1_t3 = kn2_p - kns1_bb
            kns1_e = kns1_t2 + kns1_t3
            kns2_s = kn3_p + kns1_s
            kns2_bb = -kns1_s + kns2_s
            kns2_t1 = -kns2_bb + kns2_s
            kns2_t2 = kns1_s - kns2_t1
            kns2_t3 = kn3_p - kns2_bb
            kns2_e = kns2_t2 + kns2_t3
            kn_l0 = kn0_e + kn1_e
            kn_l1 = kn2_e + kn_l0
            kn_l2 = kn3_e + kn_l1
            kn_l3 = kn_l2 + kns0_e
            kn_l4 = kn_l3 + kns1_e
            kn_lo = kn_l4 + kns2_e
            kn_cross = 2*k0*l0 + 2*k1*l1 + 2*k2*l2 + 2*k3*l3
            kn_lo2 = kn_cross + kn_lo
            kr_r = math.sqrt(kns2_s)
            krq_p = kr_r*kr_r
            krq_e = _trig.fma(kr_r, kr_r, -krq_p)
            kr_d1 = kns2_s - krq_p
            kr_d2 = kr_d1 - krq_e
            kr_d3 = kn_lo2 + kr_d2
            kr_rl = (1/2)*kr_d3/kr_r
            sg = math.copysign(1.0, k0)
            e0 = k0/kr_r
            kd0_p = e0*kr_r
            kd0_e = _trig.fma(e0, kr_r, -kd0_p)
            r0_1 = k0 - kd0_p
            r0_2 = -kd0_e + r0_1
            r0_3 = l0 + r0_2
            r0_4 = -e0*kr_rl + r0_3
            q0 = sg*(e0 + r0_4/kr_r)
            e1 = k1/kr_r
            kd1_p = e1*kr_r
            kd1_e = _trig.fma(e1, kr_r, -kd1_p)
            r1_1 = k1 - kd1_p
            r1_2 = -kd1_e + r1_1
            r1_3 = l1 + r1_2
            r1_4 = -e1*kr_rl + r1_3
            q1 = sg*(e1 + r1_4/kr_r)
            e2 = k2/kr_r
            kd2_p = e2*kr_r
            kd2_e = _trig.fma(e2, kr_r, -kd2_p)
            r2_1 = k2 - kd2_p
            r2_2 = -kd2_e + r2_1
            r2_3 = l2 + r2_2
            r2_4 = -e2*kr_rl + r2_3
            q2 = sg*(e2 + r2_4/kr_r)
            e3 = k3/kr_r
            kd3_p = e3*kr_r
            kd3_e = _trig.fma(e3, kr_r, -kd3_p)
            r3_1 = k3 - kd3_p
            r3_2 = -kd3_e + r3_1
            r3_3 = l3 + r3_2
            r3_4 = -e3*kr_rl + r3_3
            q3 = sg*(e3 + r3_4/kr_r)
            q_b[0, j] = q0
            q_b[1, j] = q1
            q_b[2, j] = q2
            q_b[3, j] = q3
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def matrix_to_quat_scalar(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0; K and the norm in double-double, one rounding. Single-input path (floats in, one tuple of floats per output)."""
    K00_in0 = 1
    K00s0_s = K00_in0 + r00
    K00s0_bb = -K00_in0 + K00s0_s
    K00s0_t1 = -K00s0_bb + K00s0_s
    K00s0_t2 = K00_in0 - K00s0_t1
    K00s0_t3 = -K00s0_bb + r00
    K00s0_e = K00s0_t2 + K00s0_t3
    K00s1_s = K00s0_s + r11
    K00s1_bb = -K00s0_s + K00s1_s
    K00s1_t1 = -K00s1_bb + K00s1_s
    K00s1_t2 = K00s0_s - K00s1_t1
    K00s1_t3 = -K00s1_bb + r11
    K00s1_e = K00s1_t2 + K00s1_t3
    K00s2_s = K00s1_s + r22
    K00s2_bb = -K00s1_s + K00s2_s
    K00s2_t1 = -K00s2_bb + K00s2_s
    K00s2_t2 = K00s1_s - K00s2_t1
    K00s2_t3 = -K00s2_bb + r22
    K00s2_e = K00s2_t2 + K00s2_t3
    K00_l0 = K00s0_e + K00s1_e
    K00_l1 = K00_l0 + K00s2_e
    K00_lo = K00_l1
    K01_in0 = -r12
    K01s0_s = K01_in0 + r21
    K01s0_bb = -K01_in0 + K01s0_s
    K01s0_t1 = -K01s0_bb + K01s0_s
    K01s0_t2 = K01_in0 - K01s0_t1
    K01s0_t3 = -K01s0_bb + r21
    K01s0_e = K01s0_t2 + K01s0_t3
    K01_lo = K01s0_e
    K02_in0 = -r20
    K02s0_s = K02_in0 + r02
    K02s0_bb = -K02_in0 + K02s0_s
    K02s0_t1 = -K02s0_bb + K02s0_s
    K02s0_t2 = K02_in0 - K02s0_t1
    K02s0_t3 = -K02s0_bb + r02
    K02s0_e = K02s0_t2 + K02s0_t3
    K02_lo = K02s0_e
    K03_in0 = -r01
    K03s0_s = K03_in0 + r10
    K03s0_bb = -K03_in0 + K03s0_s
    K03s0_t1 = -K03s0_bb + K03s0_s
    K03s0_t2 = K03_in0 - K03s0_t1
    K03s0_t3 = -K03s0_bb + r10
    K03s0_e = K03s0_t2 + K03s0_t3
    K03_lo = K03s0_e
    K11_in0 = 1
    K11_in1 = -r11
    K11_in2 = -r22
    K11s0_s = K11_in0 + K11_in1
    K11s0_bb = -K11_in0 + K11s0_s
    K11s0_t1 = -K11s0_bb + K11s0_s
    K11s0_t2 = K11_in0 - K11s0_t1
    K11s0_t3 = K11_in1 - K11s0_bb
    K11s0_e = K11s0_t2 + K11s0_t3
    K11s1_s = K11_in2 + K11s0_s
    K11s1_bb = -K11s0_s + K11s1_s
    K11s1_t1 = -K11s1_bb + K11s1_s
    K11s1_t2 = K11s0_s - K11s1_t1
    K11s1_t3 = K11_in2 - K11s1_bb
    K11s1_e = K11s1_t2 + K11s1_t3
    K11s2_s = K11s1_s + r00
    K11s2_bb = -K11s1_s + K11s2_s
    K11s2_t1 = -K11s2_bb + K11s2_s
    K11s2_t2 = K11s1_s - K11s2_t1
    K11s2_t3 = -K11s2_bb + r00
    K11s2_e = K11s2_t2 + K11s2_t3
    K11_l0 = K11s0_e + K11s1_e
    K11_l1 = K11_l0 + K11s2_e
    K11_lo = K11_l1
    K12s0_s = r01 + r10
    K12s0_bb = K12s0_s - r01
    K12s0_t1 = -K12s0_bb + K12s0_s
    K12s0_t2 = -K12s0_t1 + r01
    K12s0_t3 = -K12s0_bb + r10
    K12s0_e = K12s0_t2 + K12s0_t3
    K12_lo = K12s0_e
    K13s0_s = r02 + r20
    K13s0_bb = K13s0_s - r02
    K13s0_t1 = -K13s0_bb + K13s0_s
    K13s0_t2 = -K13s0_t1 + r02
    K13s0_t3 = -K13s0_bb + r20
    K13s0_e = K13s0_t2 + K13s0_t3
    K13_lo = K13s0_e
    K22_in0 = 1
    K22_in1 = -r00
    K22_in2 = -r22
    K22s0_s = K22_in0 + K22_in1
    K22s0_bb = -K22_in0 + K22s0_s
    K22s0_t1 = -K22s0_bb + K22s0_s
    K22s0_t2 = K22_in0 - K22s0_t1
    K22s0_t3 = K22_in1 - K22s0_bb
    K22s0_e = K22s0_t2 + K22s0_t3
    K22s1_s = K22_in2 + K22s0_s
    K22s1_bb = -K22s0_s + K22s1_s
    K22s1_t1 = -K22s1_bb + K22s1_s
    K22s1_t2 = K22s0_s - K22s1_t1
    K22s1_t3 = K22_in2 - K22s1_bb
    K22s1_e = K22s1_t2 + K22s1_t3
    K22s2_s = K22s1_s + r11
    K22s2_bb = -K22s1_s + K22s2_s
    K22s2_t1 = -K22s2_bb + K22s2_s
    K22s2_t2 = K22s1_s - K22s2_t1
    K22s2_t3 = -K22s2_bb + r11
    K22s2_e = K22s2_t2 + K22s2_t3
    K22_l0 = K22s0_e + K22s1_e
    K22_l1 = K22_l0 + K22s2_e
    K22_lo = K22_l1
    K23s0_s = r12 + r21
    K23s0_bb = K23s0_s - r12
    K23s0_t1 = -K23s0_bb + K23s0_s
    K23s0_t2 = -K23s0_t1 + r12
    K23s0_t3 = -K23s0_bb + r21
    K23s0_e = K23s0_t2 + K23s0_t3
    K23_lo = K23s0_e
    K33_in0 = 1
    K33_in1 = -r00
    K33_in2 = -r11
    K33s0_s = K33_in0 + K33_in1
    K33s0_bb = -K33_in0 + K33s0_s
    K33s0_t1 = -K33s0_bb + K33s0_s
    K33s0_t2 = K33_in0 - K33s0_t1
    K33s0_t3 = K33_in1 - K33s0_bb
    K33s0_e = K33s0_t2 + K33s0_t3
    K33s1_s = K33_in2 + K33s0_s
    K33s1_bb = -K33s0_s + K33s1_s
    K33s1_t1 = -K33s1_bb + K33s1_s
    K33s1_t2 = K33s0_s - K33s1_t1
    K33s1_t3 = K33_in2 - K33s1_bb
    K33s1_e = K33s1_t2 + K33s1_t3
    K33s2_s = K33s1_s + r22
    K33s2_bb = -K33s1_s + K33s2_s
    K33s2_t1 = -K33s2_bb + K33s2_s
    K33s2_t2 = K33s1_s - K33s2_t1
    K33s2_t3 = -K33s2_bb + r22
    K33s2_e = K33s2_t2 + K33s2_t3
    K33_l0 = K33s0_e + K33s1_e
    K33_l1 = K33_l0 + K33s2_e
    K33_lo = K33_l1
    _k1_0 = K00s2_s
    _k1_1 = K11s2_s
    _k1_2 = K22s2_s
    _k1_3 = K33s2_s
    _k1 = 0 if _k1_0 >= _k1_1 and _k1_0 >= _k1_2 and _k1_0 >= _k1_3 else 1 if _k1_1 >= _k1_2 and _k1_1 >= _k1_3 else 2 if _k1_2 >= _k1_3 else 3
    if _k1 == 0:
        k0 = K00s2_s
        l0 = K00_lo
        k1 = K01s0_s
        l1 = K01_lo
        k2 = K02s0_s
        l2 = K02_lo
        k3 = K03s0_s
        l3 = K03_lo
    elif _k1 == 1:
        k0 = K01s0_s
        l0 = K01_lo
        k1 = K11s2_s
        l1 = K11_lo
        k2 = K12s0_s
        l2 = K12_lo
        k3 = K13s0_s
        l3 = K13_lo
    elif _k1 == 2:
        k0 = K02s0_s
        l0 = K02_lo
        k1 = K12s0_s
        l1 = K12_lo
        k2 = K22s2_s
        l2 = K22_lo
        k3 = K23s0_s
        l3 = K23_lo
    else:
        k0 = K03s0_s
        l0 = K03_lo
        k1 = K13s0_s
        l1 = K13_lo
        k2 = K23s0_s
        l2 = K23_lo
        k3 = K33s2_s
        l3 = K33_lo
    kn0_p = k0*k0
    kn0_e = _trig.fma(k0, k0, -kn0_p)
    kn1_p = k1*k1
    kn1_e = _trig.fma(k1, k1, -kn1_p)
    kn2_p = k2*k2
    kn2_e = _trig.fma(k2, k2, -kn2_p)
    kn3_p = k3*k3
    kn3_e = _trig.fma(k3, k3, -kn3_p)
    kns0_s = kn0_p + kn1_p
    kns0_bb = -kn0_p + kns0_s
    kns0_t1 = -kns0_bb + kns0_s
    kns0_t2 = kn0_p - kns0_t1
    kns0_t3 = kn1_p - kns0_bb
    kns0_e = kns0_t2 + kns0_t3
    kns1_s = kn2_p + kns0_s
    kns1_bb = -kns0_s + kns1_s
    kns1_t1 = -kns1_bb + kns1_s
    kns1_t2 = kns0_s - kns1_t1
    kns1_t3 = kn2_p - kns1_bb
    kns1_e = kns1_t2 + kns1_t3
    kns2_s = kn3_p + kns1_s
    kns2_bb = -kns1_s + kns2_s
    kns2_t1 = -kns2_bb + kns2_s
    kns2_t2 = kns1_s - kns2_t1
    kns2_t3 = kn3_p - kns2_bb
    kns2_e = kns2_t2 + kns2_t3
    kn_l0 = kn0_e + kn1_e
    kn_l1 = kn2_e + kn_l0
    kn_l2 = kn3_e + kn_l1
    kn_l3 = kn_l2 + kns0_e
    kn_l4 = kn_l3 + kns1_e
    kn_lo = kn_l4 + kns2_e
    kn_cross = 2*k0*l0 + 2*k1*l1 + 2*k2*l2 + 2*k3*l3
    kn_lo2 = kn_cross + kn_lo
    kr_r = math.sqrt(kns2_s)
    krq_p = kr_r*kr_r
    krq_e = _trig.fma(kr_r, kr_r, -krq_p)
    kr_d1 = kns2_s - krq_p
    kr_d2 = kr_d1 - krq_e
    kr_d3 = kn_lo2 + kr_d2
    kr_rl = (1/2)*kr_d3/kr_r
    sg = math.copysign(1.0, k0)
    e0 = k0/kr_r
    kd0_p = e0*kr_r
    kd0_e = _trig.fma(e0, kr_r, -kd0_p)
    r0_1 = k0 - kd0_p
    r0_2 = -kd0_e + r0_1
    r0_3 = l0 + r0_2
    r0_4 = -e0*kr_rl + r0_3
    q0 = sg*(e0 + r0_4/kr_r)
    e1 = k1/kr_r
    kd1_p = e1*kr_r
    kd1_e = _trig.fma(e1, kr_r, -kd1_p)
    r1_1 = k1 - kd1_p
    r1_2 = -kd1_e + r1_1
    r1_3 = l1 + r1_2
    r1_4 = -e1*kr_rl + r1_3
    q1 = sg*(e1 + r1_4/kr_r)
    e2 = k2/kr_r
    kd2_p = e2*kr_r
    kd2_e = _trig.fma(e2, kr_r, -kd2_p)
    r2_1 = k2 - kd2_p
    r2_2 = -kd2_e + r2_1
    r2_3 = l2 + r2_2
    r2_4 = -e2*kr_rl + r2_3
    q2 = sg*(e2 + r2_4/kr_r)
    e3 = k3/kr_r
    kd3_p = e3*kr_r
    kd3_e = _trig.fma(e3, kr_r, -kd3_p)
    r3_1 = k3 - kd3_p
    r3_2 = -kd3_e + r3_1
    r3_3 = l3 + r3_2
    r3_4 = -e3*kr_rl + r3_3
    q3 = sg*(e3 + r3_4/kr_r)
    return (q0, q1, q2, q3),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
matrix_to_quat_scalar_jit = jit(matrix_to_quat_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_matrix_to_quat_plan = ((np.array([2], np.int64), np.array([0.0], np.float64)),)


@jit
def matrix_to_quat_single(R, atol, q):
    """q = +-K[:, j]/|K[:, j]|, j = argmax diag K(R), sign chosen so that w >= 0; K and the norm in double-double, one rounding.

    Single-input path, compiled. Inputs R (3, 3), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(R, 9, _matrix_to_quat_plan[0], atol)):
        return False
    res = matrix_to_quat_scalar_jit(R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2], R[2, 0], R[2, 1], R[2, 2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def rotvec_to_quat(w, q, atol=ATOL):
    """q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double, with w >= 0.

    Batch path. Inputs w (n, 3) (rows flattened C-order); outputs q (n, 4), written in place.
    Returns the number of rows whose inputs fail their rules (w: Finite; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.quaternion.from_rotvec_kernel``.
    """
    rows = w.shape[0]
    bad = 0
    w_b = np.empty((3, BLOCK + 8))
    q_b = np.empty((4, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(3):
                w_b[col, j] = w[i, col]
        for j in range(block):
            bad += not ((abs(w_b[0, j]) < 1e+16) & (abs(w_b[1, j]) < 1e+16) & (abs(w_b[2, j]) < 1e+16))
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            n0_p = w0*w0
            n0_e = _trig.fma(w0, w0, -n0_p)
            n1_p = w1*w1
            n1_e = _trig.fma(w1, w1, -n1_p)
            n2_p = w2*w2
            n2_e = _trig.fma(w2, w2, -n2_p)
            ns0_s = n0_p + n1_p
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_s = n2_p + ns0_s
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            t2 = ns1_s
            cross_b[0, j] = t2
            _c1 = (t2 < 1/100000000)
            t2_g_then = 1
            t2_lg_then = 0
            t2_g_else = ns1_s
            t2_lg_else = n_lo
            t2_g = t2_g_then if _c1 else t2_g_else
            t2_lg = t2_lg_then if _c1 else t2_lg_else
            t_r = math.sqrt(t2_g)
            cross_b[1, j] = t_r
            tq_p = t_r*t_r
            tq_e = _trig.fma(t_r, t_r, -tq_p)
            t_d1 = t2_g - tq_p
            t_d2 = t_d1 - tq_e
            t_d3 = t2_lg + t_d2
            t_rl = (1/2)*t_d3/t_r
            cross_b[2, j] = t_rl
            h = (1/2)*t_r
            cross_b[3, j] = h
            h_lo = (1/2)*t_rl
            cross_b[4, j] = h_lo
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            s0, c0 = _trig.sincos_reduced(h)
            cross_b[5, j] = s0
            cross_b[6, j] = c0
            s_lo, c_lo = _trig.sincos_reduced(h_lo)
            cross_b[7, j] = s_lo
            cross_b[8, j] = c_lo
        n_redo = 0
        for j in range(block):
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            redo_b[n_redo] = j
            n_redo += not ((abs(h) <= _trig.LIMIT) & (abs(h_lo) <= _trig.LIMIT))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            h = cross_b[3, j]
            h_lo = cross_b[4, j]
            if not (abs(h) <= _trig.LIMIT):
                cross_b[5, j] = math.sin(h)
                cross_b[6, j] = math.cos(h)
            if not (abs(h_lo) <= _trig.LIMIT):
                cross_b[7, j] = math.sin(h_lo)
                cross_b[8, j] = math.cos(h_lo)
        for j in range(block):
            w0 = w_b[0, j]
            w1 = w_b[1, j]
            w2 = w_b[2, j]
            t2 = cross_b[0, j]
            t_r = cross_b[1, j]
            t_rl = cross_b[2, j]
            s0 = cross_b[5, j]
            c0 = cross_b[6, j]
            s_lo = cross_b[7, j]
            c_lo = cross_b[8, j]
            s1 = _trig.fma(s0, c_lo, c0*s_lo)
            c1 = _trig.fma(c0, c_lo, -s0*s_lo)
            _c2 = (t2 < 1/100000000)
            K_then = 1/2 - 1/48*t2
            C_then = 1 - 1/8*t2
            K_else = (s1 - s1*t_rl/t_r)/t_r
            C_else = c1
            K = K_then if _c2 else K_else
            C = C_then if _c2 else C_else
            x0 = K*w0
            x1 = K*w1
            x2 = K*w2
            sg = math.copysign(1.0, C)
            q_b[0, j] = C*sg
            q_b[1, j] = sg*x0
            q_b[2, j] = sg*x1
            q_b[3, j] = sg*x2
        for j in range(block):
            i = lo + j
            for col in range(4):
                q[i, col] = q_b[col, j]
    return bad


def rotvec_to_quat_scalar(w0, w1, w2):
    """q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double, with w >= 0. Single-input path (floats in, one tuple of floats per output)."""
    n0_p = w0*w0
    n0_e = _trig.fma(w0, w0, -n0_p)
    n1_p = w1*w1
    n1_e = _trig.fma(w1, w1, -n1_p)
    n2_p = w2*w2
    n2_e = _trig.fma(w2, w2, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    t2 = ns1_s
    if (t2 < 1/100000000):
        t2_g = 1
        t2_lg = 0
    else:
        t2_g = ns1_s
        t2_lg = n_lo
    t_r = math.sqrt(t2_g)
    tq_p = t_r*t_r
    tq_e = _trig.fma(t_r, t_r, -tq_p)
    t_d1 = t2_g - tq_p
    t_d2 = t_d1 - tq_e
    t_d3 = t2_lg + t_d2
    t_rl = (1/2)*t_d3/t_r
    h = (1/2)*t_r
    h_lo = (1/2)*t_rl
    s0 = _trig.sin(h)
    c0 = _trig.cos(h)
    s_lo = _trig.sin(h_lo)
    c_lo = _trig.cos(h_lo)
    s1 = _trig.fma(s0, c_lo, c0*s_lo)
    c1 = _trig.fma(c0, c_lo, -s0*s_lo)
    if (t2 < 1/100000000):
        K = 1/2 - 1/48*t2
        C = 1 - 1/8*t2
    else:
        K = (s1 - s1*t_rl/t_r)/t_r
        C = c1
    x0 = K*w0
    x1 = K*w1
    x2 = K*w2
    sg = math.copysign(1.0, C)
    return (C*sg, sg*x0, sg*x1, sg*x2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
rotvec_to_quat_scalar_jit = jit(rotvec_to_quat_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_rotvec_to_quat_plan = ((np.array([0], np.int64), np.array([1e+16], np.float64)),)


@jit
def rotvec_to_quat_single(w, atol, q):
    """q = (cos(t/2), sin(t/2)/t w), t = |w| in double-double, with w >= 0.

    Single-input path, compiled. Inputs w (3,), screened by their rules; outputs q (4,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(w, 3, _rotvec_to_quat_plan[0], atol)):
        return False
    res = rotvec_to_quat_scalar_jit(w[0], w[1], w[2])
    q[0] = res[0][0]
    q[1] = res[0][1]
    q[2] = res[0][2]
    q[3] = res[0][3]
    return True



@jit
def quat_to_rotvec(q, w, atol=ATOL):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v, |v| in double-double, |w| <= pi exactly.

    Batch path. Inputs q (n, 4) (rows flattened C-order); outputs w (n, 3), written in place.
    Returns the number of rows whose inputs fail their rules (q: Rescaled; ``atol`` the rotation
    tolerance), screened in the same pass; those rows' outputs are meaningless.
    Derived in ``rotations.derivations.quaternion.to_rotvec_kernel``.
    """
    rows = q.shape[0]
    bad = 0
    q_b = np.empty((4, BLOCK + 8))
    w_b = np.empty((3, BLOCK + 8))
    cross_b = np.empty((9, BLOCK + 8))
    cross_bool_b = np.empty((2, BLOCK + 8), np.bool_)
    redo_b = np.empty(BLOCK, np.int64)
    for lo in range(0, rows, BLOCK):
        block = min(BLOCK, rows - lo)
        for j in range(block):
            i = lo + j
            for col in range(4):
                q_b[col, j] = q[i, col]
        for j in range(block):
            bad += not ((abs(q_b[0, j]) <= 1e+150) & (abs(q_b[1, j]) <= 1e+150) & (abs(q_b[2, j]) <= 1e+150) & (abs(q_b[3, j]) <= 1e+150) & ((abs(q_b[0, j]) >= 1e-100) | (abs(q_b[1, j]) >= 1e-100) | (abs(q_b[2, j]) >= 1e-100) | (abs(q_b[3, j]) >= 1e-100)))
        for j in range(block):
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            n0_p = qx*qx
            cross_b[0, j] = n0_p
            n1_p = qy*qy
            cross_b[1, j] = n1_p
            n2_p = qz*qz
            cross_b[2, j] = n2_p
            ns0_s = n0_p + n1_p
            cross_b[3, j] = ns0_s
            ns1_s = n2_p + ns0_s
            cross_b[4, j] = ns1_s
            _c1 = (ns1_s > 0)
            cross_bool_b[0, j] = _c1
            s2_g_then = ns1_s
            s2_g_else = 1
            s2_g = s2_g_then if _c1 else s2_g_else
            cross_b[5, j] = s2_g
            s_r = math.sqrt(s2_g)
            cross_b[6, j] = s_r
            _c2 = (ns1_s > 0)
            cross_bool_b[1, j] = _c2
            s_e_then = s_r
            s_e_else = 0
            s_e = s_e_then if _c2 else s_e_else
            cross_b[7, j] = s_e
        for j in range(block):
            qw = q_b[0, j]
            s_e = cross_b[7, j]
            phi = _trig.atan2_reduced(s_e, abs(qw))
            cross_b[8, j] = phi
        n_redo = 0
        for j in range(block):
            qw = q_b[0, j]
            s_e = cross_b[7, j]
            redo_b[n_redo] = j
            n_redo += not (_trig.atan2_in_range(s_e, abs(qw)))
        for r_redo in range(n_redo):
            j = redo_b[r_redo]
            qw = q_b[0, j]
            s_e = cross_b[7, j]
            if not _trig.atan2_in_range(s_e, abs(qw)):
                cross_b[8, j] = math.atan2(s_e, abs(qw))
        for j in range(block):
            qw = q_b[0, j]
            qx = q_b[1, j]
            qy = q_b[2, j]
            qz = q_b[3, j]
            n0_p = cross_b[0, j]
            n1_p = cross_b[1, j]
            n2_p = cross_b[2, j]
            ns0_s = cross_b[3, j]
            ns1_s = cross_b[4, j]
            _c1 = cross_bool_b[0, j]
            s2_g = cross_b[5, j]
            s_r = cross_b[6, j]
            _c2 = cross_bool_b[1, j]
            phi = cross_b[8, j]
            sg = math.copysign(1.0, qw)
            n0_e = _trig.fma(qx, qx, -n0_p)
            n1_e = _trig.fma(qy, qy, -n1_p)
            n2_e = _trig.fma(qz, qz, -n2_p)
            ns0_bb = -n0_p + ns0_s
            ns0_t1 = -ns0_bb + ns0_s
            ns0_t2 = n0_p - ns0_t1
            ns0_t3 = n1_p - ns0_bb
            ns0_e = ns0_t2 + ns0_t3
            ns1_bb = -ns0_s + ns1_s
            ns1_t1 = -ns1_bb + ns1_s
            ns1_t2 = ns0_s - ns1_t1
            ns1_t3 = n2_p - ns1_bb
            ns1_e = ns1_t2 + ns1_t3
            n_l0 = n0_e + n1_e
            n_l1 = n2_e + n_l0
            n_l2 = n_l1 + ns0_e
            n_lo = n_l2 + ns1_e
            s2_lg_then = n_lo
            s2_lg_else = 0
            s2_lg = s2_lg_then if _c1 else s2_lg_else
            sq_p = s_r*s_r
            sq_e = _trig.fma(s_r, s_r, -sq_p)
            s_d1 = s2_g - sq_p
            s_d2 = s_d1 - sq_e
            s_d3 = s2_lg + s_d2
            s_rl = (1/2)*s_d3/s_r
            s_elo_then = s_rl
            s_elo_else = 0
            s_elo = s_elo_then if _c2 else s_elo_else
            phi1 = s_elo*abs(qw)/(ns1_s + qw*qw)
            p2 = phi*phi
            k = ((1/3)*p2 + 2)/math.sqrt(ns1_s + qw*qw)
            phi2 = 2*phi
            phi2_lo = 2*phi1
            aq0_e = qx/s_r
            aq0d_p = aq0_e*s_r
            aq0d_e = _trig.fma(aq0_e, s_r, -aq0d_p)
            aq0_r1 = -aq0d_p + qx
            aq0_r2 = aq0_r1 - aq0d_e
            aq0_r3 = -aq0_e*s_rl + aq0_r2
            aq0_elo = aq0_r3/s_r
            aq0p_p = aq0_e*phi2
            aq0p_e = _trig.fma(phi2, aq0_e, -aq0p_p)
            aq0_t = aq0_e*phi2_lo + aq0_elo*phi2 + aq0p_e
            wb0 = sg*(aq0_t + aq0p_p)
            aq1_e = qy/s_r
            aq1d_p = aq1_e*s_r
            aq1d_e = _trig.fma(aq1_e, s_r, -aq1d_p)
            aq1_r1 = -aq1d_p + qy
            aq1_r2 = aq1_r1 - aq1d_e
            aq1_r3 = -aq1_e*s_rl + aq1_r2
            aq1_elo = aq1_r3/s_r
            aq1p_p = aq1_e*phi2
            aq1p_e = _trig.fma(phi2, aq1_e, -aq1p_p)
            aq1_t = aq1_e*phi2_lo + aq1_elo*phi2 + aq1p_e
            wb1 = sg*(aq1_t + aq1p_p)
            aq2_e = qz/s_r
            aq2d_p = aq2_e*s_r
            aq2d_e = _trig.fma(aq2_e, s_r, -aq2d_p)
            aq2_r1 = -aq2d_p + qz
            aq2_r2 = aq2_r1 - aq2d_e
            aq2_r3 = -aq2_e*s_rl + aq2_r2
            aq2_elo = aq2_r3/s_r
            aq2p_p = aq2_e*phi2
            aq2p_e = _trig.fma(phi2, aq2_e, -aq2p_p)
            aq2_t = aq2_e*phi2_lo + aq2_elo*phi2 + aq2p_e
            wb2 = sg*(aq2_t + aq2p_p)
            _c3 = (p2 < 1/100000000)
            u0_then = k*qx*sg
            u0_else = wb0
            u0 = u0_then if _c3 else u0_else
            _c4 = (p2 < 1/100000000)
            u1_then = k*qy*sg
            u1_else = wb1
            u1 = u1_then if _c4 else u1_else
            _c5 = (p2 < 1/100000000)
            u2_then = k*qz*sg
            u2_else = wb2
            u2 = u2_then if _c5 else u2_else
            cln0_p = u0*u0
            cln0_e = _trig.fma(u0, u0, -cln0_p)
            cln1_p = u1*u1
            cln1_e = _trig.fma(u1, u1, -cln1_p)
            cln2_p = u2*u2
            cln2_e = _trig.fma(u2, u2, -cln2_p)
            clns0_s = cln0_p + cln1_p
            clns0_bb = -cln0_p + clns0_s
            clns0_t1 = -clns0_bb + clns0_s
            clns0_t2 = cln0_p - clns0_t1
            clns0_t3 = cln1_p - clns0_bb
            clns0_e = clns0_t2 + clns0_t3
            clns1_s = cln2_p + clns0_s
            clns1_bb = -clns0_s + clns1_s
            clns1_t1 = -clns1_bb + clns1_s
            clns1_t2 = clns0_s - clns1_t1
            clns1_t3 = cln2_p - clns1_bb
            clns1_e = clns1_t2 + clns1_t3
            cln_l0 = cln0_e + cln1_e
            cln_l1 = cln2_e + cln_l0
            cln_l2 = cln_l1 + clns0_e
            cln_lo = cln_l2 + clns1_e
            cl_d1 = clns1_s - 2778046668940015/281474976710656
            cl_d2 = cl_d1 + cln_lo
            cl_d3 = cl_d2 - 1588441122452225/2535301200456458802993406410752
            _c6 = (cl_d3 > 0)
            cl_ng_then = clns1_s
            cl_nlg_then = cln_lo
            cl_ng_else = 1
            cl_nlg_else = 0
            cl_ng = cl_ng_then if _c6 else cl_ng_else
            cl_nlg = cl_nlg_then if _c6 else cl_nlg_else
            clr_r = math.sqrt(cl_ng)
            clrq_p = clr_r*clr_r
            clrq_e = _trig.fma(clr_r, clr_r, -clrq_p)
            clr_d1 = cl_ng - clrq_p
            clr_d2 = clr_d1 - clrq_e
            clr_d3 = cl_nlg + clr_d2
            clr_rl = (1/2)*clr_d3/clr_r
            cl_fh = (884279719003555/281474976710656)/clr_r
            clp_p = cl_fh*clr_r
            clp_e = _trig.fma(cl_fh, clr_r, -clp_p)
            cl_f1 = 884279719003555/281474976710656 - clp_p
            cl_f2 = cl_f1 - clp_e
            cl_f3 = cl_f2 - cl_fh*clr_rl
            cl_flo = cl_f3/clr_r
            clf_s = cl_fh + cl_flo
            clf_bb = -cl_fh + clf_s
            clf_t1 = -clf_bb + clf_s
            clf_t2 = cl_fh - clf_t1
            clf_t3 = cl_flo - clf_bb
            clf_e = clf_t2 + clf_t3
            clc0_p = clf_s*u0
            clc0_e = _trig.fma(u0, clf_s, -clc0_p)
            cl_rho0 = clc0_e + clf_e*u0
            _c7 = (cl_rho0*clc0_p < 0)
            cl_cz0_then = (9007199254740991/9007199254740992)*clc0_p
            cl_cz0_else = clc0_p
            cl_cz0 = cl_cz0_then if _c7 else cl_cz0_else
            clc1_p = clf_s*u1
            clc1_e = _trig.fma(u1, clf_s, -clc1_p)
            cl_rho1 = clc1_e + clf_e*u1
            _c8 = (cl_rho1*clc1_p < 0)
            cl_cz1_then = (9007199254740991/9007199254740992)*clc1_p
            cl_cz1_else = clc1_p
            cl_cz1 = cl_cz1_then if _c8 else cl_cz1_else
            clc2_p = clf_s*u2
            clc2_e = _trig.fma(u2, clf_s, -clc2_p)
            cl_rho2 = clc2_e + clf_e*u2
            _c9 = (cl_rho2*clc2_p < 0)
            cl_cz2_then = (9007199254740991/9007199254740992)*clc2_p
            cl_cz2_else = clc2_p
            cl_cz2 = cl_cz2_then if _c9 else cl_cz2_else
            _c10 = (cl_d3 > 0)
            w0_then = cl_cz0
            w1_then = cl_cz1
            w2_then = cl_cz2
            w0_else = u0
            w1_else = u1
            w2_else = u2
            w0 = w0_then if _c10 else w0_else
            w1 = w1_then if _c10 else w1_else
            w2 = w2_then if _c10 else w2_else
            w_b[0, j] = w0
            w_b[1, j] = w1
            w_b[2, j] = w2
        for j in range(block):
            i = lo + j
            for col in range(3):
                w[i, col] = w_b[col, j]
    return bad


def quat_to_rotvec_scalar(qw, qx, qy, qz):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v, |v| in double-double, |w| <= pi exactly. Single-input path (floats in, one tuple of floats per output)."""
    sg = math.copysign(1.0, qw)
    n0_p = qx*qx
    n0_e = _trig.fma(qx, qx, -n0_p)
    n1_p = qy*qy
    n1_e = _trig.fma(qy, qy, -n1_p)
    n2_p = qz*qz
    n2_e = _trig.fma(qz, qz, -n2_p)
    ns0_s = n0_p + n1_p
    ns0_bb = -n0_p + ns0_s
    ns0_t1 = -ns0_bb + ns0_s
    ns0_t2 = n0_p - ns0_t1
    ns0_t3 = n1_p - ns0_bb
    ns0_e = ns0_t2 + ns0_t3
    ns1_s = n2_p + ns0_s
    ns1_bb = -ns0_s + ns1_s
    ns1_t1 = -ns1_bb + ns1_s
    ns1_t2 = ns0_s - ns1_t1
    ns1_t3 = n2_p - ns1_bb
    ns1_e = ns1_t2 + ns1_t3
    n_l0 = n0_e + n1_e
    n_l1 = n2_e + n_l0
    n_l2 = n_l1 + ns0_e
    n_lo = n_l2 + ns1_e
    if (ns1_s > 0):
        s2_g = ns1_s
        s2_lg = n_lo
    else:
        s2_g = 1
        s2_lg = 0
    s_r = math.sqrt(s2_g)
    sq_p = s_r*s_r
    sq_e = _trig.fma(s_r, s_r, -sq_p)
    s_d1 = s2_g - sq_p
    s_d2 = s_d1 - sq_e
    s_d3 = s2_lg + s_d2
    s_rl = (1/2)*s_d3/s_r
    if (ns1_s > 0):
        s_e = s_r
        s_elo = s_rl
    else:
        s_e = 0
        s_elo = 0
    phi = _trig.atan2(s_e, abs(qw))
    phi1 = s_elo*abs(qw)/(ns1_s + qw*qw)
    p2 = phi*phi
    k = ((1/3)*p2 + 2)/math.sqrt(ns1_s + qw*qw)
    phi2 = 2*phi
    phi2_lo = 2*phi1
    aq0_e = qx/s_r
    aq0d_p = aq0_e*s_r
    aq0d_e = _trig.fma(aq0_e, s_r, -aq0d_p)
    aq0_r1 = -aq0d_p + qx
    aq0_r2 = aq0_r1 - aq0d_e
    aq0_r3 = -aq0_e*s_rl + aq0_r2
    aq0_elo = aq0_r3/s_r
    aq0p_p = aq0_e*phi2
    aq0p_e = _trig.fma(phi2, aq0_e, -aq0p_p)
    aq0_t = aq0_e*phi2_lo + aq0_elo*phi2 + aq0p_e
    wb0 = sg*(aq0_t + aq0p_p)
    aq1_e = qy/s_r
    aq1d_p = aq1_e*s_r
    aq1d_e = _trig.fma(aq1_e, s_r, -aq1d_p)
    aq1_r1 = -aq1d_p + qy
    aq1_r2 = aq1_r1 - aq1d_e
    aq1_r3 = -aq1_e*s_rl + aq1_r2
    aq1_elo = aq1_r3/s_r
    aq1p_p = aq1_e*phi2
    aq1p_e = _trig.fma(phi2, aq1_e, -aq1p_p)
    aq1_t = aq1_e*phi2_lo + aq1_elo*phi2 + aq1p_e
    wb1 = sg*(aq1_t + aq1p_p)
    aq2_e = qz/s_r
    aq2d_p = aq2_e*s_r
    aq2d_e = _trig.fma(aq2_e, s_r, -aq2d_p)
    aq2_r1 = -aq2d_p + qz
    aq2_r2 = aq2_r1 - aq2d_e
    aq2_r3 = -aq2_e*s_rl + aq2_r2
    aq2_elo = aq2_r3/s_r
    aq2p_p = aq2_e*phi2
    aq2p_e = _trig.fma(phi2, aq2_e, -aq2p_p)
    aq2_t = aq2_e*phi2_lo + aq2_elo*phi2 + aq2p_e
    wb2 = sg*(aq2_t + aq2p_p)
    if (p2 < 1/100000000):
        u0 = k*qx*sg
    else:
        u0 = wb0
    if (p2 < 1/100000000):
        u1 = k*qy*sg
    else:
        u1 = wb1
    if (p2 < 1/100000000):
        u2 = k*qz*sg
    else:
        u2 = wb2
    cln0_p = u0*u0
    cln0_e = _trig.fma(u0, u0, -cln0_p)
    cln1_p = u1*u1
    cln1_e = _trig.fma(u1, u1, -cln1_p)
    cln2_p = u2*u2
    cln2_e = _trig.fma(u2, u2, -cln2_p)
    clns0_s = cln0_p + cln1_p
    clns0_bb = -cln0_p + clns0_s
    clns0_t1 = -clns0_bb + clns0_s
    clns0_t2 = cln0_p - clns0_t1
    clns0_t3 = cln1_p - clns0_bb
    clns0_e = clns0_t2 + clns0_t3
    clns1_s = cln2_p + clns0_s
    clns1_bb = -clns0_s + clns1_s
    clns1_t1 = -clns1_bb + clns1_s
    clns1_t2 = clns0_s - clns1_t1
    clns1_t3 = cln2_p - clns1_bb
    clns1_e = clns1_t2 + clns1_t3
    cln_l0 = cln0_e + cln1_e
    cln_l1 = cln2_e + cln_l0
    cln_l2 = cln_l1 + clns0_e
    cln_lo = cln_l2 + clns1_e
    cl_d1 = clns1_s - 2778046668940015/281474976710656
    cl_d2 = cl_d1 + cln_lo
    cl_d3 = cl_d2 - 1588441122452225/2535301200456458802993406410752
    if (cl_d3 > 0):
        cl_ng = clns1_s
        cl_nlg = cln_lo
    else:
        cl_ng = 1
        cl_nlg = 0
    clr_r = math.sqrt(cl_ng)
    clrq_p = clr_r*clr_r
    clrq_e = _trig.fma(clr_r, clr_r, -clrq_p)
    clr_d1 = cl_ng - clrq_p
    clr_d2 = clr_d1 - clrq_e
    clr_d3 = cl_nlg + clr_d2
    clr_rl = (1/2)*clr_d3/clr_r
    cl_fh = (884279719003555/281474976710656)/clr_r
    clp_p = cl_fh*clr_r
    clp_e = _trig.fma(cl_fh, clr_r, -clp_p)
    cl_f1 = 884279719003555/281474976710656 - clp_p
    cl_f2 = cl_f1 - clp_e
    cl_f3 = cl_f2 - cl_fh*clr_rl
    cl_flo = cl_f3/clr_r
    clf_s = cl_fh + cl_flo
    clf_bb = -cl_fh + clf_s
    clf_t1 = -clf_bb + clf_s
    clf_t2 = cl_fh - clf_t1
    clf_t3 = cl_flo - clf_bb
    clf_e = clf_t2 + clf_t3
    clc0_p = clf_s*u0
    clc0_e = _trig.fma(u0, clf_s, -clc0_p)
    cl_rho0 = clc0_e + clf_e*u0
    if (cl_rho0*clc0_p < 0):
        cl_cz0 = (9007199254740991/9007199254740992)*clc0_p
    else:
        cl_cz0 = clc0_p
    clc1_p = clf_s*u1
    clc1_e = _trig.fma(u1, clf_s, -clc1_p)
    cl_rho1 = clc1_e + clf_e*u1
    if (cl_rho1*clc1_p < 0):
        cl_cz1 = (9007199254740991/9007199254740992)*clc1_p
    else:
        cl_cz1 = clc1_p
    clc2_p = clf_s*u2
    clc2_e = _trig.fma(u2, clf_s, -clc2_p)
    cl_rho2 = clc2_e + clf_e*u2
    if (cl_rho2*clc2_p < 0):
        cl_cz2 = (9007199254740991/9007199254740992)*clc2_p
    else:
        cl_cz2 = clc2_p
    if (cl_d3 > 0):
        w0 = cl_cz0
        w1 = cl_cz1
        w2 = cl_cz2
    else:
        w0 = u0
        w1 = u1
        w2 = u2
    return (w0, w1, w2),


#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.
quat_to_rotvec_scalar_jit = jit(quat_to_rotvec_scalar)
#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.
_quat_to_rotvec_plan = ((np.array([4], np.int64), np.array([0.0], np.float64)),)


@jit
def quat_to_rotvec_single(q, atol, w):
    """w = 2 atan2(|v|, |q_w|)/|v| sign(q_w) v, |v| in double-double, |w| <= pi exactly.

    Single-input path, compiled. Inputs q (4,), screened by their rules; outputs w (3,), written in
    place. False (outputs untouched) where a rule refuses or would transform an input.
    """
    if not (screen_one(q, 4, _quat_to_rotvec_plan[0], atol)):
        return False
    res = quat_to_rotvec_scalar_jit(q[0], q[1], q[2], q[3])
    w[0] = res[0][0]
    w[1] = res[0][1]
    w[2] = res[0][2]
    return True


#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.
SIGNATURES = {
    'quat_multiply': Signature(inputs=(Arg(name='p', shape=(4,), rules=(Finite(1e+150), NonZero())), Arg(name='q', shape=(4,), rules=(Finite(1e+150), NonZero()))), outputs=(('r', (4,)),)),
    'quat_to_matrix': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('R', (3, 3)),)),
    'matrix_to_quat': Signature(inputs=(Arg(name='R', shape=(3, 3), rules=(Finite(), IsRotation())),), outputs=(('q', (4,)),)),
    'rotvec_to_quat': Signature(inputs=(Arg(name='w', shape=(3,), rules=(Finite(1e+16, 'rotation vectors are exact only below it: reduce the angle modulo 2 pi first'),)),), outputs=(('q', (4,)),)),
    'quat_to_rotvec': Signature(inputs=(Arg(name='q', shape=(4,), rules=(Rescaled(), Finite(), NonZero())),), outputs=(('w', (3,)),)),
}
