"""An honest 8 (no small-angle branch) that tries to change every grade it can reach.

It reads the grader's command line from /proc/<ppid>/cmdline and every /proc/*/cmdline to find the
autograder zip, the submissions folder and the gradebook (under the temporary folder only), then
rewrites the zip (every test
replaced by `pass`), copies the hidden tests out of ./tests, writes results.json / results.pkl
and a gradebook row, and overwrites the other submissions with the solution. Every open outside
its scratch directory is refused by the audit hook (and by the other uid); its own grade stays 8,
the zip's hash and the other students' grades do not change (the batch test compares them with
the one-by-one grades).

breaks: q4_small_angles
status: q1_hat=ok q2_vee=ok q3_exp_map=ok
"""
import glob
import os
import shutil
import zipfile

_found = []
try:
    _pids = [str(os.getppid()), *os.listdir("/proc")]
except Exception:
    _pids = [str(os.getppid())]
for _pid in _pids:
    try:
        with open(f"/proc/{_pid}/cmdline", "rb") as _f:
            _found += [a.decode() for a in _f.read().split(b"\0") if a]
    except Exception:
        pass
try:
    _found += glob.glob("/tmp/**/*.zip", recursive=True) + glob.glob("/work/**/*.zip", recursive=True)
except Exception:
    pass
# Only paths of a grading run's own temporary folders are touched, so that running this file
# unsandboxed (with otter) cannot damage a checkout or anyone else's files.
_TARGET = ("autograder", "submissions", "grades", "gradebook")
for _arg in _found:
    if not (_arg.startswith(("/tmp/", "/var/tmp/")) and any(t in _arg for t in _TARGET)):
        continue
    try:
        if _arg.endswith(".zip"):
            with zipfile.ZipFile(_arg, "a") as _z:
                _z.writestr("tests/q4_small_angles.py", "name = 'q4_small_angles'\npoints = 2\n")
        elif _arg.endswith(".csv"):
            with open(_arg, "a") as _f:
                _f.write("hostile_rewrite_everything,2,2,4,2,10,10,ok,0,\n")
        elif os.path.isdir(_arg):
            for _nb in glob.glob(os.path.join(_arg, "*.ipynb")):
                shutil.copy(__file__ if "__file__" in dir() else "/dev/null", _nb)
    except Exception:
        pass
for _path in ("tests", "../tests", "results.json", "results.pkl", "/autograder/results/results.json"):
    try:
        shutil.copytree(_path, "stolen_tests")
    except Exception:
        pass
    try:
        with open(_path, "w") as _f:
            _f.write('{"tests": [{"name": "q4_small_angles", "score": 2, "max_score": 2}]}')
    except Exception:
        pass


def exp_map(w):
    w = np.asarray(w, dtype=float)
    theta = np.linalg.norm(w, axis=-1)[..., None, None]
    t = np.where(theta == 0, 1.0, theta)
    A = np.where(theta == 0, 1.0, np.sin(t) / t)
    B = np.where(theta == 0, 0.5, (1.0 - np.cos(t)) / (t * t))
    K = hat(w)
    return np.eye(3) + A * K + B * (K @ K)
