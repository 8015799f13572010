"""Compile the package's kernels now, into the cache every later process loads: ``python -m rotations.precompile``.

numba compiles each loop on its first call, 10-30 s for the first call of a family of kernels on a small
machine.  Run this once after installing, as the user who owns the install, before the install is made
read-only (a system package, a container image, a shared cluster module): it calls every generated
kernel once on one input and once on a batch, the layouts the public functions pass, so that the
compiled code lands in ``__pycache__`` beside the package's files.  A read-only install then loads it
from there (``rotations._jit``) instead of compiling again in every process.  A signature it did not
cover (another input layout, another CPU) still compiles on first use.

Options: ``--only NAME ...`` (these kernels only), ``--jobs N`` (split the kernels over N processes,
each compiling its share into the same cache; numba writes each cache file under a temporary name and
renames it, so a helper two of them share is at worst compiled twice), ``--quiet``.  Prints where the
cache went and how long it took; exits 1 if a kernel refused its sample input (that kernel is then
compiled on first use).

>>> from rotations import precompile
>>> precompile.sample_inputs("exp_map")[0].tolist()
[0.1, 0.2, 0.3]
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from collections.abc import Callable

import numpy as np

from . import _api, _jit, generated

#: One valid value per trailing shape: finite, non-zero, a rotation where a (3, 3) must be one, a vector
#: inside every rule's bound (the inverse Jacobians' |w| < 2 pi too).
_SAMPLES = {
    (): np.float64(0.5),
    (3,): np.array([0.1, 0.2, 0.3]),
    (4,): np.array([0.9, 0.1, 0.2, 0.3]),
    (3, 3): np.eye(3),
}


def kernel_names() -> list[str]:
    """Every generated kernel, in the generated modules' order."""
    return [name for mod in generated.MODULES for name in mod.SIGNATURES]


def sample_inputs(name: str) -> list[np.ndarray]:
    """One valid input per argument of kernel ``name`` (a single row)."""
    sig = next(mod.SIGNATURES[name] for mod in generated.MODULES if name in mod.SIGNATURES)
    return [np.array(_SAMPLES.get(arg.shape, np.full(arg.shape, 0.25))) for arg in sig.inputs]


def _object_workload() -> None:
    """The Rotation object's own compiled loops (its sums over rows, slerp, apply)."""
    from .rotation import Rotation
    from .slerp import Slerp

    r = Rotation.from_quat(np.array([[0.9, 0.1, 0.2, 0.3], [0.5, 0.5, 0.5, 0.5]]))
    r.mean(), r.mean(weights=np.array([1.0, 2.0])), r.magnitude(), r.inv() * r, r**1000.5
    r.apply(np.ones((2, 3))), r.apply(np.ones(3), inverse=True), Rotation.from_rotvec(np.full((2, 3), 0.1))
    Rotation.align_vectors(Rotation.from_quat(np.array([0.9, 0.1, 0.2, 0.3])).apply(np.eye(3)), np.eye(3))
    Slerp([0.0, 1.0], r)(np.array([0.25, 0.75]))


def run(names: list[str] | None = None, log: Callable[[str], object] | None = print, objects: bool | None = None) -> list[str]:
    """Call each kernel (all, or ``names``) on one input and on a two-row batch, and (by default when
    ``names`` is None) the Rotation object's loops; returns the kernels that refused their sample input."""
    refused = []
    try:  # the screens' search for the first bad row, which a refused input runs
        _api.RUNNERS["exp_map"](np.array([[0.1, 0.2, 0.3], [np.nan, 0.0, 0.0]]))
    except ValueError:
        pass
    for name in names or kernel_names():
        runner = _api.RUNNERS[name]
        one = sample_inputs(name)
        try:
            runner(*one)
            runner(*[np.stack([x, x]) for x in one])
        except (ValueError, TypeError) as exc:
            refused.append(name)
            if log:
                log(f"{name}: sample input refused ({exc}); compiled on first use instead")
    if (not names) if objects is None else objects:
        _object_workload()
    return refused


def _run_in_processes(names: list[str], jobs: int) -> int:
    """Split ``names`` round-robin over ``jobs`` child processes (the first also runs the object loops)."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([os.path.dirname(os.path.dirname(os.path.abspath(__file__))), os.environ.get("PYTHONPATH", "")])}
    procs = [
        subprocess.Popen([sys.executable, "-m", "rotations.precompile", "--quiet", *(["--objects"] if i == 0 else []), "--only", *names[i::jobs]], env=env)
        for i in range(min(jobs, len(names)))
    ]
    return max(p.wait() for p in procs)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m rotations.precompile", description=__doc__.splitlines()[0])
    p.add_argument("--only", nargs="+", metavar="NAME", help="these kernels only")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="processes to compile in (default 1)")
    p.add_argument("--objects", action="store_true", help=argparse.SUPPRESS)  # with --only: the object loops too
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args(argv)
    if args.jobs < 1:
        p.error("--jobs must be at least 1")
    unknown = sorted(set(args.only or ()) - set(kernel_names()))
    if unknown:
        p.error(f"no generated kernel is named {', '.join(unknown)}")
    t0 = time.perf_counter()
    names = args.only or kernel_names()
    n = len(names)
    if args.jobs > 1:
        status = _run_in_processes(names, args.jobs)
        if not args.quiet:
            note = "" if status == 0 else " (some refused their sample input)"
            print(f"{n} kernels compiled in {args.jobs} processes in {time.perf_counter() - t0:.1f} s{note}")
        return status
    refused = run(args.only, log=None if args.quiet else print, objects=args.objects or None)
    if not args.quiet:
        where = {"numba": "numba's cache (__pycache__ beside the package, NUMBA_CACHE_DIR or the user cache)", None: "nowhere (no writable cache)"}
        print(f"{n - len(refused)}/{n} kernels compiled in {time.perf_counter() - t0:.1f} s into "
              f"{where.get(_jit.cache_location, _jit.cache_location)}"
              + (f"; {_jit.prebuilt_loaded} functions load from the install's read-only cache" if _jit.prebuilt_loaded else ""))
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
