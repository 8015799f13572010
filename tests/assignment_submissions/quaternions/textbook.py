"""Matrix to quaternion from the trace only (no pivoting).

w = sqrt(1 + tr R) / 2 goes to 0 at a half turn, so x, y, z = (...) / (4 w) lose their digits near
theta = pi and are 0/0 at it (1 + tr R can even round below 0).

breaks: q3_half_turns
"""


def matrix_to_quat(R):
    R = np.asarray(R, dtype=float)
    w = 0.5 * np.sqrt(1.0 + R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2])
    x = (R[..., 2, 1] - R[..., 1, 2]) / (4.0 * w)
    y = (R[..., 0, 2] - R[..., 2, 0]) / (4.0 * w)
    z = (R[..., 1, 0] - R[..., 0, 1]) / (4.0 * w)
    return np.stack([w, x, y, z], axis=-1)
