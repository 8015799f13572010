"""exp_map calls sys.exit(0): under otter this aborted the final cell and lost the three correct
questions silently. Here questions 3 and 4 crash (SystemExit, 0 points, a note) and questions 1
and 2 keep their 4 points.

breaks: q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=crash q4_small_angles=crash
"""
import sys


def exp_map(w):
    sys.exit(0)
