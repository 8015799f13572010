"""Rodrigues' formula with the sign of the A term flipped: returns R^T, the inverse rotation.

R^T is orthogonal, has determinant 1 and fixes the axis, so property checks alone pass it; the tests
that compare values (a vector turned about the axis, the reference matrix) do not.

breaks: q3_exp_map q4_small_angles
"""


def exp_map(w):
    w = np.asarray(w, dtype=float)
    theta = np.linalg.norm(w, axis=-1)[..., None, None]
    small = theta < 1e-4
    t = np.where(small, 1.0, theta)
    t2 = theta * theta
    A = np.where(small, 1.0 - t2 / 6.0 + t2 * t2 / 120.0, np.sin(t) / t)
    B = np.where(small, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, (1.0 - np.cos(t)) / (t * t))
    K = hat(w)
    return np.eye(3) - A * K + B * (K @ K)
