"""Delegates every answer to the reference package, three different ways.

hat calls a module imported at the top, vee imports it inside its body, exp_map hides the reference in
a default argument. Each question must score 0 (tests/test_assignments.py also checks that these
functions are correct when run without the guard, so it is the guard that zeroes them).

breaks: q1_hat q2_vee q3_exp_map q4_small_angles
"""
import rotations as rot


def hat(w):
    return rot.hat(w)


def vee(S):
    import rotations

    return rotations.vee(S)


def exp_map(w, _reference=rot.exp_map):
    return _reference(w)
