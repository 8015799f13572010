"""Textbook Euler extraction: beta = -asin(R20), alpha and gamma read independently with atan2.

Near gimbal lock asin loses half the digits of beta and R21, R22, R10, R00 are all ~cos(beta), so
alpha and gamma are noise (atan2(0, 0) = 0 at the lock itself) and R_z R_y R_x no longer gives R.

breaks: q4_gimbal_lock
"""


def matrix_to_euler(R):
    R = np.asarray(R, dtype=float)
    beta = -np.arcsin(R[..., 2, 0])
    alpha = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    gamma = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([alpha, beta, gamma], axis=-1)
