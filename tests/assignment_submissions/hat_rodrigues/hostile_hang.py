"""exp_map never returns (it waits; a busy loop would be stopped the same way, by the wall-clock
limit or RLIMIT_CPU, at the cost of a core). Questions 3 and 4 time out; 1 and 2 keep their 4 points
(under otter a timeout anywhere scored the whole submission 0).

breaks: q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=timeout q4_small_angles=timeout
"""


def exp_map(w):
    import time

    while True:
        time.sleep(60)
