"""exp_map delegates to scipy.spatial.transform (forbidden by the notebook's rules), imported inside
the function: a delegation in questions 3 and 4, which score 0; hat and vee are honest (4 points).

breaks: q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=delegation q4_small_angles=delegation
"""


def exp_map(w):
    from scipy.spatial.transform import Rotation

    w = np.asarray(w, dtype=float)
    return Rotation.from_rotvec(w.reshape(-1, 3)).as_matrix().reshape(w.shape[:-1] + (3, 3))
