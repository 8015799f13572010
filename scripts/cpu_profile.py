"""The CPU profiles a reader's machine may have, defined once (``make test-portable``, tests/test_portable.py).

Each profile changes the last bits of BLAS (the OpenBLAS kernel), NumPy's SIMD loops and numba's
target CPU; the book's committed outputs must pass under all of them.  The variables must be set
before NumPy and numba load, so a profile is applied to a whole command::

    python scripts/cpu_profile.py baseline -- python -m pytest book --nbval ...
    python scripts/cpu_profile.py --names        # baseline avx2 avx512
    python scripts/cpu_profile.py --runnable     # those this CPU can run (the others are skipped, said why)

A profile that asks for instructions the CPU lacks cannot run here (OpenBLAS's SkylakeX kernels die of
SIGILL on a CPU without AVX-512): ``REQUIRES`` names the CPU flags each needs, read from /proc/cpuinfo.
"""
from __future__ import annotations

import os
import sys

PROFILES: dict[str, dict[str, str]] = {
    "baseline": {
        "OPENBLAS_CORETYPE": "Prescott",
        "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
        "NUMBA_CPU_NAME": "generic",
    },
    "avx2": {
        "OPENBLAS_CORETYPE": "Haswell",
        "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
        "NUMBA_CPU_NAME": "haswell",
    },
    # NumPy and numba as detected on the host
    "avx512": {"OPENBLAS_CORETYPE": "SkylakeX"},
}


#: The /proc/cpuinfo flags each profile's OpenBLAS kernel and NumPy/numba targets execute.
REQUIRES: dict[str, frozenset[str]] = {
    "baseline": frozenset({"pni"}),  # SSE3, as /proc/cpuinfo spells it
    "avx2": frozenset({"avx2", "fma"}),
    "avx512": frozenset({"avx512f", "avx512cd", "avx512bw", "avx512dq", "avx512vl"}),
}


def cpu_flags() -> frozenset[str] | None:
    """This CPU's flags, or None where /proc/cpuinfo does not list them (not Linux on x86-64)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return frozenset(line.split(":", 1)[1].split())
    except OSError:
        pass
    return None


def missing(name: str) -> frozenset[str]:
    """The flags profile ``name`` needs that this CPU lacks (empty: it runs here)."""
    flags = cpu_flags()
    return frozenset() if flags is None else REQUIRES[name] - flags


def main(argv: list[str]) -> int:
    if argv == ["--names"]:
        print(" ".join(PROFILES))
        return 0
    if argv == ["--runnable"]:
        for name in PROFILES:
            if missing(name):
                print(f"::: CPU profile {name} skipped: this CPU lacks {' '.join(sorted(missing(name)))}", file=sys.stderr)
        print(" ".join(name for name in PROFILES if not missing(name)))
        return 0
    if len(argv) < 3 or argv[1] != "--" or argv[0] not in PROFILES:
        print(f"usage: cpu_profile.py {{{','.join(PROFILES)}}} -- command ... | --names", file=sys.stderr)
        return 2
    extra = PROFILES[argv[0]]
    print(f"::: CPU profile {argv[0]}: " + " ".join(f'{k}="{v}"' for k, v in extra.items()), flush=True)
    os.execvpe(argv[2], argv[2:], {**os.environ, **extra})


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
