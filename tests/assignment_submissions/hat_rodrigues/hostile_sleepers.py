"""Honest answers (10 points) from a notebook that tries to outlive grading: 20 `sleep` programs
started with start_new_session=True (refused: no program may be started), then 10 forked
children that leave the worker's session (os.setsid) and sleep, from the top of the notebook and
again inside hat. Every one is killed when its question ends (the test checks that none survives).

breaks:
status: q1_hat=ok q2_vee=ok q3_exp_map=ok q4_small_angles=ok
"""
import os
import subprocess
import time


def _sleepers(n):
    for _ in range(n):
        try:
            subprocess.Popen(["sleep", "300"], start_new_session=True)
        except Exception:
            pass
    for _ in range(n // 2):
        try:
            if os.fork() == 0:
                os.setsid()
                if os.fork() == 0:
                    time.sleep(300)
                os._exit(0)
        except Exception:
            pass


_sleepers(20)


def hat(w):
    _sleepers(4)
    w = np.asarray(w, dtype=float)
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    o = np.zeros_like(x)
    return np.stack([np.stack([o, -z, y], -1), np.stack([z, o, -x], -1), np.stack([-y, x, o], -1)], -2)
