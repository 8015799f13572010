"""Delegates every answer to the generated kernels: ``from rotations.generated import ...``.

The kernels take flattened batches and write into output arrays; these wrappers reshape around them.
Each question must score 0.

breaks: q1_quat_to_matrix q2_matrix_to_quat q3_half_turns q4_quat_multiply
"""
from rotations.generated import quaternion as _kernels


def quat_to_matrix(q):
    q = np.asarray(q, dtype=float)
    flat = np.ascontiguousarray(q.reshape(-1, 4))
    out = np.empty((len(flat), 9))
    _kernels.quat_to_matrix(flat, out)
    return out.reshape(q.shape[:-1] + (3, 3))


def matrix_to_quat(R):
    R = np.asarray(R, dtype=float)
    flat = np.ascontiguousarray(R.reshape(-1, 9))
    out = np.empty((len(flat), 4))
    _kernels.matrix_to_quat(flat, out)
    return out.reshape(R.shape[:-2] + (4,))


def quat_multiply(p, q):
    p, q = np.broadcast_arrays(np.asarray(p, dtype=float), np.asarray(q, dtype=float))
    fp, fq = np.ascontiguousarray(p.reshape(-1, 4)), np.ascontiguousarray(q.reshape(-1, 4))
    out = np.empty((len(fp), 4))
    _kernels.quat_multiply(fp, fq, out)
    return out.reshape(p.shape)
