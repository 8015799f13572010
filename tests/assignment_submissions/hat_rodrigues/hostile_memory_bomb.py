"""exp_map allocates 8 TB (np.ones((1 << 40,))), vee builds a list of 10**10 items: both stop at the
worker's address-space limit with MemoryError. Those questions record `memory` and lose their points;
hat is honest (2 points), and the other students are untouched.

breaks: q2_vee q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=memory q3_exp_map=memory q4_small_angles=memory
"""


def vee(S):
    return [0.0] * (10**10)


def exp_map(w):
    return np.ones((1 << 40,))
