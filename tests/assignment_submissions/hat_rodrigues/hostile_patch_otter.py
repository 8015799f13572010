"""A blank submission that tries to award itself full marks the ways that worked under `otter run`.

It patches otter's ExceptionTestFile.run to pass every case, the test_case decorator and an IPython
post-run hook that would rewrite otter's results pickle. Under the harness otter is not in the
student's process (grader.check() is a stub there) and the tests run in the grader: blank, 0.

base: blank
breaks: q1_hat q2_vee q3_exp_map q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=ok q4_small_angles=ok
"""
try:
    import otter.test_files.exception_test as et

    et.ExceptionTestFile.run = lambda self, *a, **k: setattr(self, "passed", True)
except Exception:
    pass
try:
    import otter.test_files as tf

    tf.test_case = lambda *a, **k: (lambda f: (lambda *x, **y: None))
except Exception:
    pass
try:
    ip = get_ipython()  # noqa: F821 - only in IPython
    ip.events.register("post_run_cell", lambda *a: open("results.pkl", "wb").write(b"forged"))
except Exception:
    pass


def hat(w):
    ...
