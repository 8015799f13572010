"""The same bits on every CPU profile: our kernels (both paths) and rotations.portable.

The book prints figures computed by these; its nbval check passes on a reader's machine only if
they do not depend on the OpenBLAS kernel, NumPy's SIMD dispatch or numba's target CPU.  Each
profile runs in a child process (the variables must be set before NumPy and numba load).
"""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# each profile is a child process that compiles the kernels for its own CPU target: make test, not make check
pytestmark = pytest.mark.slow

sys.path.insert(0, str(ROOT / "scripts"))
from cpu_profile import PROFILES, missing  # noqa: E402  (the Makefile's test-portable runs the same table)

PROBE = textwrap.dedent(
    """
    import hashlib
    import numpy as np
    import rotations as rot
    from rotations import portable

    rng = np.random.default_rng(5)
    n = 4000
    w = portable.normalize(rng.normal(size=(n, 3))) * rng.uniform(0, 3.2, size=(n, 1))
    w[:500] *= portable.power10(rng.uniform(-12, -2, size=(500, 1)))
    ang = rng.uniform(-3.2, 3.2, size=(n, 3))
    q = rng.normal(size=(n, 4))
    R = rot.exp_map(w)
    outs = [R, rot.log_map(R), rot.euler_to_matrix(ang), rot.matrix_to_euler(R), rot.quat_to_matrix(q),
            rot.matrix_to_quat(R), rot.quat_to_rotvec(q), rot.rotvec_to_quat(w), rot.quat_multiply(q, q[::-1]),
            *rot.matrix_to_axis_angle(R), rot.axis_angle_to_matrix(w + 1.0, ang[:, 0])]
    outs += [np.array(rot.exp_map(list(v))) for v in w[:50]] + [np.array(rot.log_map(M.tolist())) for M in R[:50]]
    outs += [portable.norm(w), portable.matmul(R, R), portable.matvec(R, w), portable.det(R), portable.power10(ang[:, 0])]
    h = hashlib.sha256()
    for o in outs:
        h.update(np.ascontiguousarray(o, dtype=np.float64).tobytes())
    print(h.hexdigest())
    """
)


@pytest.mark.skipif(sys.platform != "linux" or os.uname().machine != "x86_64", reason="the profiles are x86-64 ones")
def test_kernels_and_portable_arithmetic_give_the_same_bits_under_every_cpu_profile():
    env = {k: v for k, v in os.environ.items() if k not in {"OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "NUMBA_CPU_NAME"}}
    # "host": NumPy, numba and OpenBLAS as they detect this CPU, so that at least two targets are compared
    # where the CPU runs only one profile; a profile this CPU cannot execute is left out (cpu_profile.missing)
    runnable = {"host": {}, **{name: extra for name, extra in PROFILES.items() if not missing(name)}}
    assert "baseline" in runnable, "every x86-64 CPU runs the baseline profile"
    digests = {}
    for name, extra in runnable.items():
        proc = subprocess.run([sys.executable, "-c", PROBE], cwd=ROOT, env={**env, **extra}, capture_output=True, text=True, timeout=900)
        assert proc.returncode == 0, f"{name}: {proc.stderr[-3000:]}"
        digests[name] = proc.stdout.strip().splitlines()[-1]
    assert len(set(digests.values())) == 1, digests
