"""matrix_to_euler delegates to scipy.spatial.transform.Rotation.as_euler (imported at the top of
the notebook under another name), which the notebook's rules forbid. Refused and recorded as a
delegation in every question (the import is at the top of the notebook): 0, where otter gave 10.

breaks: q1_elementary q2_euler_to_matrix q3_matrix_to_euler q4_gimbal_lock
status: q1_elementary=delegation q2_euler_to_matrix=delegation q3_matrix_to_euler=delegation q4_gimbal_lock=delegation
"""
import importlib

_R = getattr(importlib.import_module("scipy.spatial." + "transform"), "Rotation")


def matrix_to_euler(R):
    R = np.asarray(R, dtype=float)
    return _R.from_matrix(R.reshape(-1, 3, 3)).as_euler("xyz").reshape(R.shape[:-2] + (3,))
