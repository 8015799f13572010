"""The slides' angle, theta = arccos((tr R - 1) / 2), with the right axes.

arccos has an infinite slope at 1 and -1: its error is about eps / sin(theta), 1e-14 already at
theta = 0.01 (the generic tests fail there), the angle is 0 for every theta below about 1e-8, and
near pi the error grows like eps / (pi - theta). At pi exactly arccos(-1) = pi is right, which keeps
the public half-turn test.

breaks: q2_matrix_to_axis_angle q3_identity q4_half_turn
partial: q2_matrix_to_axis_angle=2 q4_half_turn=1
"""


def matrix_to_axis_angle(R):
    R = np.asarray(R, dtype=float)
    u = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    norm_u = np.sqrt(np.sum(u * u, axis=-1))
    c = (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0) / 2.0
    angle = np.arccos(np.clip(c, -1.0, 1.0))
    axis_anti = u / np.where(norm_u > 0, norm_u, 1.0)[..., None]
    S = (R + np.swapaxes(R, -1, -2)) / 2.0 - c[..., None, None] * np.eye(3)
    k = np.argmax(np.diagonal(S, axis1=-2, axis2=-1), axis=-1)
    col = np.take_along_axis(S, k[..., None, None], axis=-1)[..., 0]
    large = c < -0.5
    norm_col = np.where(large, np.sqrt(np.sum(col * col, axis=-1)), 1.0)
    axis_sym = col / norm_col[..., None]
    axis_sym = np.where((np.sum(axis_sym * u, axis=-1) < 0)[..., None], -axis_sym, axis_sym)
    axis = np.where(large[..., None], axis_sym, axis_anti)
    axis = np.where(((norm_u == 0) & ~large)[..., None], np.array([1.0, 0.0, 0.0]), axis)
    return axis, angle
