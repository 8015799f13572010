"""Grade a folder of submissions with an assignment's autograder: one CSV gradebook, a time limit each.

Usage (``make grade SUBMISSIONS=dir ASSIGNMENT=name`` runs the first form):

    .venv/bin/python scripts/grade.py SUBMISSIONS ASSIGNMENT
    .venv/bin/python scripts/grade.py SUBMISSIONS ASSIGNMENT --timeout 60 --out grades/euler.csv --jobs 2

Every ``*.ipynb`` or ``*.zip`` (what the notebook's export cell writes) directly in ``SUBMISSIONS`` is
one student, named by the file's stem. Each is graded by ``otter run`` in a process group of its own,
offline and without containers, with the autograder zip
``dist/assignments/<ASSIGNMENT>/autograder/<ASSIGNMENT>-autograder.zip`` (built first if missing).
A submission that runs past ``--timeout`` seconds is killed with its kernel and recorded as
``timeout``; one whose grading fails (a dead kernel, an unreadable file) as ``error``; either way the
run goes on with the next student.

The gradebook (default ``grades/<ASSIGNMENT>/gradebook.csv``) has the columns

    student, <one column per question: points>, total, max, status (ok / timeout / error), seconds, note

and otter's full output for each student goes to ``logs/<student>.log`` beside it. The kernel's
start-up notices are silenced, so the terminal shows one line per student and the logs only what
grading printed.
"""
from __future__ import annotations

import argparse
import ast
import csv
import importlib.util
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

_spec = importlib.util.spec_from_file_location("build_assignments", ROOT / "scripts" / "build_assignments.py")
build_assignments = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_assignments)

# IPKernelApp warns on every start that its TCP transport is not encrypted (the kernel only listens on
# localhost here); an IPython directory of our own raises its log level for the grading kernels only.
KERNEL_CONFIG = 'c.IPKernelApp.log_level = "ERROR"\n'


@dataclass
class Grade:
    student: str
    status: str
    seconds: float
    scores: dict[str, float] = field(default_factory=dict)
    note: str = ""


def questions(autograder: Path) -> dict[str, float]:
    """Question name -> points of an autograder zip, in order: the ``points`` of each ``tests/<name>.py``."""
    out = {}
    with zipfile.ZipFile(autograder) as z:
        for name in sorted(n for n in z.namelist() if n.startswith("tests/") and n.endswith(".py")):
            points = 1
            for node in ast.parse(z.read(name).decode()).body:
                if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "points" for t in node.targets):
                    points = ast.literal_eval(node.value)
            out[Path(name).stem] = float(sum(points) if isinstance(points, list) else points)
    return out


def submissions(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.is_file() and p.suffix in (".ipynb", ".zip"))


def quiet_env(ipython_dir: Path) -> dict[str, str]:
    env = build_assignments.grading_env()
    profile = ipython_dir / "profile_default"
    profile.mkdir(parents=True, exist_ok=True)
    (profile / "ipython_kernel_config.py").write_text(KERNEL_CONFIG)
    env["IPYTHONDIR"] = str(ipython_dir)
    return env


def _descendants(pid: int) -> list[int]:
    """Processes below ``pid`` (Linux /proc; empty elsewhere): jupyter starts kernels in sessions of their own."""
    children: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        children.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    out, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def kill_tree(pid: int) -> None:
    """Kill otter's process group and every process it started, the kernel included."""
    for p in _descendants(pid):
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        os.killpg(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def grade_one(submission: Path, autograder: Path, timeout: float, log_dir: Path, env: dict) -> Grade:
    """Run otter on one submission in a scratch directory; never raises for the student's faults."""
    student = submission.stem
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix=f"grade-{student}-") as tmp:
        results = Path(tmp) / "results"
        results.mkdir()
        cmd = [sys.executable, "-m", "otter", "run", "--no-logo", "-a", str(autograder),
               "-o", str(results), str(submission)]
        # a session of its own, so that a timeout kills otter, its kernel and anything they started
        proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        try:
            output, _ = proc.communicate(timeout=timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            kill_tree(proc.pid)
            output, _ = proc.communicate()
            timed_out = True
        seconds = time.monotonic() - start
        (log_dir / f"{student}.log").write_text(output or "")
        if timed_out:
            return Grade(student, "timeout", seconds, note=f"killed after {timeout:g} s")
        path = results / "results.json"
        if proc.returncode != 0 or not path.is_file():
            last = next((line for line in reversed((output or "").splitlines()) if line.strip()), "")
            return Grade(student, "error", seconds, note=f"otter exit {proc.returncode}: {last[:200]}")
        tests = json.loads(path.read_text()).get("tests", [])
        scores = {t["name"]: t["score"] for t in tests if "max_score" in t}
        return Grade(student, "ok", seconds, scores)


def write_gradebook(path: Path, grades: list[Grade], points: dict[str, float]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["student", *points, "total", "max", "status", "seconds", "note"])
        for g in grades:
            # a timeout or an error earns nothing; its question cells stay empty
            row = [f"{g.scores.get(q, 0.0):g}" if g.status == "ok" else "" for q in points]
            out.writerow([g.student, *row, f"{sum(g.scores.get(q, 0.0) for q in points):g}",
                          f"{sum(points.values()):g}", g.status, f"{g.seconds:.1f}", g.note])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("submissions", type=Path, help="folder of .ipynb / .zip submissions, one per student")
    parser.add_argument("assignment", help=f"one of {build_assignments.available()}")
    parser.add_argument("--autograder", type=Path, help="autograder zip (default: the one make assignments built)")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per submission (default 120)")
    parser.add_argument("--out", type=Path, help="gradebook CSV (default grades/<assignment>/gradebook.csv)")
    parser.add_argument("--jobs", type=int, default=1, help="submissions graded at once (default 1)")
    args = parser.parse_args(argv)

    if args.assignment not in build_assignments.available():
        parser.error(f"unknown assignment {args.assignment!r}; choose from {build_assignments.available()}")
    if not args.submissions.is_dir():
        parser.error(f"SUBMISSIONS must be a folder, got {args.submissions}")
    autograder = args.autograder
    if autograder is None:
        dest = build_assignments.DEFAULT_OUT / args.assignment
        autograder = dest / "autograder" / f"{args.assignment}-autograder.zip"
        if not autograder.is_file():
            print(f"building the {args.assignment} autograder first", flush=True)
            build_assignments.build(args.assignment, build_assignments.DEFAULT_OUT)
    autograder = autograder.resolve()
    out = (args.out or Path("grades") / args.assignment / "gradebook.csv").resolve()
    log_dir = out.parent / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    files = submissions(args.submissions)
    if not files:
        parser.error(f"no .ipynb or .zip files in {args.submissions}")
    points = questions(autograder)

    with tempfile.TemporaryDirectory(prefix="grade-ipython-") as ipython_dir:
        env = quiet_env(Path(ipython_dir))

        def run(path: Path) -> Grade:
            g = grade_one(path.resolve(), autograder, args.timeout, log_dir, env)
            total = sum(g.scores.values())
            print(f"{g.student}: {total:g}/{sum(points.values()):g} {g.status} ({g.seconds:.1f} s)"
                  + (f" {g.note}" if g.note else ""), flush=True)
            return g

        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            grades = list(pool.map(run, files))
    write_gradebook(out, grades, points)
    print(f"gradebook: {out}")
    print(f"logs:      {log_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
