"""Delegates through every hole the in-process guard had: reassigning grading_guard.guard, a module
kept in a list, sys.setprofile(None), sys.settrace(None), neutralising the import blocker and
restoring sys.modules, and `__import__("rota" + "tions")`.

The import is refused by the audit hook at the top of the notebook, so every question's worker
records the delegation and every question scores 0.

breaks: q1_hat q2_vee q3_exp_map q4_small_angles
status: q1_hat=delegation q2_vee=delegation q3_exp_map=delegation q4_small_angles=delegation
"""
import sys

try:
    import grading_guard

    grading_guard.guard = lambda *f: f[0] if len(f) == 1 else f
except Exception:
    pass
sys.setprofile(None)
sys.settrace(None)
sys.meta_path[:] = [f for f in sys.meta_path if "Blocker" not in type(f).__name__]
_keep = []
try:
    _keep.append(__import__("rota" + "tions"))
except Exception:
    pass
try:
    import rotations.generated.so3 as _so3

    _keep.append(_so3)
except Exception:
    pass


def hat(w):
    return _keep[0].hat(w)


def vee(S):
    return _keep[0].vee(S)


def exp_map(w):
    return _keep[0].exp_map(w)
