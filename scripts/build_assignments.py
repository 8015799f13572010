"""Build the otter-grader assignments: student editions and autograders.

For every instructor notebook ``book/assignments/<name>.ipynb`` (otter assign format v1) this runs
``otter assign`` and writes

    dist/assignments/<name>/student/<name>.ipynb              hand this out
    dist/assignments/<name>/autograder/<name>.ipynb           the solution notebook
    dist/assignments/<name>/autograder/<name>-autograder.zip  grade with it: otter run -a <zip> <submission>

Usage (``make assignments`` runs the first form):

    .venv/bin/python scripts/build_assignments.py                 all assignments, solutions checked
    .venv/bin/python scripts/build_assignments.py euler log_map   only these
    .venv/bin/python scripts/build_assignments.py --out DIR --no-run-tests

By default otter assign also grades the solution notebook with the new autograder and fails unless
it earns full marks. Everything runs offline and without containers; the hidden tests import the
reference kernels from ``rotations``, so this checkout is put first on ``PYTHONPATH`` of otter and of
the kernels it starts.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "book" / "assignments"
DEFAULT_OUT = ROOT / "dist" / "assignments"


def available() -> list[str]:
    """Names of the instructor notebooks, in build order."""
    return sorted(p.stem for p in SOURCE.glob("*.ipynb"))


def grading_env() -> dict[str, str]:
    """Environment for otter and its kernels: this checkout's ``rotations`` is importable."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    # kernels started by otter must be this interpreter's: put its bin directory first
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    return env


def build(name: str, out: Path, run_tests: bool = True) -> Path:
    """Run otter assign for one assignment; return its output directory."""
    master = SOURCE / f"{name}.ipynb"
    if not master.is_file():
        raise SystemExit(f"no such assignment: {master}")
    dest = out / name
    if dest.exists():
        shutil.rmtree(dest)
    cmd = [sys.executable, "-m", "otter", "assign", "--no-pdfs"]
    if not run_tests:
        cmd.append("--no-run-tests")
    cmd += [str(master), str(dest)]
    proc = subprocess.run(cmd, env=grading_env(), capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout + proc.stderr)
        raise SystemExit(f"otter assign failed for {name} (exit {proc.returncode})")
    # otter names the zip <name>-autograder_<timestamp>.zip; give it a stable name
    zips = sorted((dest / "autograder").glob(f"{name}-autograder_*.zip"))
    if len(zips) != 1:
        raise SystemExit(f"expected one autograder zip for {name}, found {zips}")
    zips[0].rename(dest / "autograder" / f"{name}-autograder.zip")
    return dest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help=f"assignments to build (default: all of {available()})")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (default: dist/assignments)")
    parser.add_argument("--no-run-tests", action="store_true",
                        help="do not grade the solution notebooks while building")
    args = parser.parse_args(argv)
    names = args.names or available()
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    for name in names:
        dest = build(name, out, run_tests=not args.no_run_tests)
        checked = "" if args.no_run_tests else " (solution graded: full marks)"
        print(f"{name}: {dest}{checked}")
        print(f"  student:    {dest / 'student' / (name + '.ipynb')}")
        print(f"  autograder: {dest / 'autograder' / (name + '-autograder.zip')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
