"""Axis from the antisymmetric part at every angle (no symmetric branch), identity guarded.

Near pi, u = 2 sin(theta) v is small and its rounding error is not, so the axis has an error of
about eps / (pi - theta); at pi exactly u = 0 and the guard returns (1, 0, 0).

breaks: q4_half_turn
"""


def matrix_to_axis_angle(R):
    R = np.asarray(R, dtype=float)
    u = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    norm_u = np.sqrt(np.sum(u * u, axis=-1))
    c = (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0) / 2.0
    angle = np.arctan2(norm_u / 2.0, c)
    axis = u / np.where(norm_u > 0, norm_u, 1.0)[..., None]
    axis = np.where((norm_u == 0)[..., None], np.array([1.0, 0.0, 0.0]), axis)
    return axis, angle
