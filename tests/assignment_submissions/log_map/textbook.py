"""The slides' logarithm: theta = arccos((tr R - 1) / 2), w = theta / (2 sin theta) vee(R - R^T).

0/0 at the identity, NaN or no digits for tiny angles (arccos near 1), and near pi the axis comes
from R - R^T, which has no digits left (exactly 0 at a symmetric half turn).

breaks: q3_near_zero q4_near_pi
"""


def log_map(R):
    R = np.asarray(R, dtype=float)
    theta = np.arccos((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0)
    return (theta / (2.0 * np.sin(theta)))[..., None] * vee(R - np.swapaxes(R, -1, -2))
