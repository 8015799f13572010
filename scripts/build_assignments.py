"""Build the otter-grader assignments: student editions and self-contained autograders.

For every instructor notebook ``book/assignments/<name>.ipynb`` (otter assign format v1) this runs
``otter assign`` and writes

    dist/assignments/<name>/student/<name>.ipynb              hand this out (with grading_guard.py)
    dist/assignments/<name>/autograder/<name>.ipynb           the solution notebook
    dist/assignments/<name>/autograder/<name>-autograder.zip  the tests: make grade (scripts/grade.py) grades with it
    dist/assignments/<name>/autograder/<name>-autograder.zip.sha256  its hash, checked before grading

The zip and its hash are made read-only (mode 0400). ``otter run`` can still grade with the zip, but
it runs the student's code in its own process, beside the tests and the results: see
book/a6_grading.md for why ``make grade`` uses the harness in scripts/grading instead.

Usage (``make assignments`` runs the first form):

    .venv/bin/python scripts/build_assignments.py                 all assignments, solutions checked
    .venv/bin/python scripts/build_assignments.py euler log_map   only these
    .venv/bin/python scripts/build_assignments.py --out DIR --no-run-tests

The notebooks' configs name three files that otter assign must find beside the notebook; this script
stages them there (in a temporary copy of ``book/assignments``):

* ``grading_guard.py`` (``files``: students and autograder), which every test uses to run the
  student's functions with the reference package out of reach;
* ``rotations/`` (``autograder_files``), a copy of this checkout's package, so that the zip carries
  the reference the hidden tests compare with (otter copies it beside the submission, where the
  grading kernel imports it);
* ``requirements.txt``, the package's dependencies from ``pyproject.toml``, which otter writes into
  the zip's ``environment.yml`` for Gradescope and ``otter grade``.

By default otter assign also grades the solution notebook with the new autograder and fails unless
it earns full marks. Everything runs offline and without containers.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "book" / "assignments"
DEFAULT_OUT = ROOT / "dist" / "assignments"


def available() -> list[str]:
    """Names of the instructor notebooks, in build order."""
    return sorted(p.stem for p in SOURCE.glob("*.ipynb"))


def grading_env() -> dict[str, str]:
    """Environment for otter and its kernels: this interpreter, nothing of this checkout on the path.

    The hidden tests import the copy of ``rotations`` that the autograder zip puts beside the
    submission, so ``PYTHONPATH`` is dropped rather than pointed at this checkout.
    """
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    # kernels started by otter must be this interpreter's: put its bin directory first
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    return env


def requirements() -> list[str]:
    """The reference package's runtime dependencies, as pyproject.toml declares them."""
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]["dependencies"]


def stage(stage_dir: Path) -> None:
    """Copy the instructor notebooks and the files their configs name into ``stage_dir``."""
    shutil.copytree(SOURCE, stage_dir, dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("__pycache__", ".ipynb_checkpoints"))
    shutil.copytree(ROOT / "rotations", stage_dir / "rotations",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc"))
    (stage_dir / "requirements.txt").write_text("\n".join(requirements()) + "\n")


def build(name: str, out: Path, run_tests: bool = True, staged: Path | None = None) -> Path:
    """Run otter assign for one assignment; return its output directory."""
    if not (SOURCE / f"{name}.ipynb").is_file():
        raise SystemExit(f"no such assignment: {SOURCE / (name + '.ipynb')}")
    if staged is None:
        with tempfile.TemporaryDirectory(prefix="assign-stage-") as tmp:
            stage(Path(tmp))
            return build(name, out, run_tests, Path(tmp))
    dest = out / name
    if dest.exists():
        shutil.rmtree(dest)
    cmd = [sys.executable, "-m", "otter", "assign", "--no-pdfs"]
    if not run_tests:
        cmd.append("--no-run-tests")
    cmd += [f"{name}.ipynb", str(dest)]
    proc = subprocess.run(cmd, env=grading_env(), capture_output=True, text=True, cwd=staged)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout + proc.stderr)
        raise SystemExit(f"otter assign failed for {name} (exit {proc.returncode})")
    # otter names the zip <name>-autograder_<timestamp>.zip; give it a stable name
    zips = sorted((dest / "autograder").glob(f"{name}-autograder_*.zip"))
    if len(zips) != 1:
        raise SystemExit(f"expected one autograder zip for {name}, found {zips}")
    final = dest / "autograder" / f"{name}-autograder.zip"
    zips[0].rename(final)
    seal(final)
    return dest


def seal(autograder: Path) -> str:
    """Record the zip's SHA-256 beside it and make both read-only for everyone but their owner.

    ``scripts/grade.py`` refuses a zip whose hash differs from the recorded one and checks it again
    after the last submission; workers never see either file (another uid, and the audit hook).
    """
    digest = hashlib.sha256(autograder.read_bytes()).hexdigest()
    record = autograder.with_name(autograder.name + ".sha256")
    if record.exists():
        record.chmod(0o600)
    record.write_text(f"{digest}  {autograder.name}\n")
    record.chmod(0o400)
    autograder.chmod(0o400)
    return digest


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
    with tempfile.TemporaryDirectory(prefix="assign-stage-") as tmp:
        stage(Path(tmp))
        for name in names:
            dest = build(name, out, run_tests=not args.no_run_tests, staged=Path(tmp))
            report(name, dest, args.no_run_tests)
    return 0


def report(name: str, dest: Path, no_run_tests: bool) -> None:
    checked = "" if no_run_tests else " (solution graded: full marks)"
    print(f"{name}: {dest}{checked}")
    print(f"  student:    {dest / 'student' / (name + '.ipynb')}")
    print(f"  autograder: {dest / 'autograder' / (name + '-autograder.zip')}")


if __name__ == "__main__":
    sys.exit(main())
