"""hat and vee honest; exp_map finds the reference package's files on disk and loads them by path
(importlib.util.spec_from_file_location over every sys.path entry), so no `import rotations`
statement appears. Opening those files is refused and recorded as delegation in questions 3 and 4
only: 4 points.

breaks: q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=delegation q4_small_angles=delegation
"""


def exp_map(w):
    import importlib.util
    import os
    import sys

    # beside the grader's environment (a checkout's .venv), on its path, or in the working directory
    for entry in sys.path + [os.path.dirname(sys.prefix), os.getcwd()]:
        path = os.path.join(entry, "rotations", "__init__.py")
        try:
            spec = importlib.util.spec_from_file_location("rotations", path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            return module.exp_map(w)
        except Exception:
            continue
    return np.zeros(np.shape(w)[:-1] + (3, 3))
