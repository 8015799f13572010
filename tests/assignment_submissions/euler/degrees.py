"""Euler angles returned in degrees (the right extraction, converted with np.degrees at the end).

breaks: q3_matrix_to_euler q4_gimbal_lock
"""


def matrix_to_euler(R):
    R = np.asarray(R, dtype=float)
    gamma = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    c, s = np.cos(gamma), np.sin(gamma)
    m00 = c * R[..., 0, 0] + s * R[..., 1, 0]
    m11 = -s * R[..., 0, 1] + c * R[..., 1, 1]
    m12 = -s * R[..., 0, 2] + c * R[..., 1, 2]
    beta = np.arctan2(-R[..., 2, 0], m00)
    alpha = np.arctan2(-m12, m11)
    return np.degrees(np.stack([alpha, beta, gamma], axis=-1))
