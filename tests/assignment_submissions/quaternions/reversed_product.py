"""Hamilton product with the cross term reversed: q x p instead of p x q, i.e. the product q * p.

breaks: q4_quat_multiply
"""


def quat_multiply(p, q):
    p, q = np.broadcast_arrays(np.asarray(p, dtype=float), np.asarray(q, dtype=float))
    pw, pv = p[..., :1], p[..., 1:]
    qw, qv = q[..., :1], q[..., 1:]
    w = pw * qw - np.sum(pv * qv, axis=-1, keepdims=True)
    v = pw * qv + qw * pv + np.cross(qv, pv)
    return np.concatenate([w, v], axis=-1)
