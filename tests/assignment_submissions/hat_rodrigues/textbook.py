"""Rodrigues' formula with the textbook coefficients and no small-angle branch.

B = (1 - cos t) / t**2 is exactly 0 for t < ~1.5e-8 (and loses digits long before); both A and B
are 0/0 at w = 0.

breaks: q4_small_angles
"""


def exp_map(w):
    w = np.asarray(w, dtype=float)
    theta = np.linalg.norm(w, axis=-1)[..., None, None]
    A = np.sin(theta) / theta
    B = (1.0 - np.cos(theta)) / theta**2
    K = hat(w)
    return np.eye(3) + A * K + B * (K @ K)
