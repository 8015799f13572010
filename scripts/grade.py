"""Grade a folder of submissions with an assignment's autograder: one CSV gradebook, a time limit each.

Usage (``make grade SUBMISSIONS=dir ASSIGNMENT=name`` runs the first form):

    .venv/bin/python scripts/grade.py SUBMISSIONS ASSIGNMENT
    .venv/bin/python scripts/grade.py SUBMISSIONS ASSIGNMENT --timeout 60 --out grades/euler.csv --jobs 2

Every ``*.ipynb`` or ``*.zip`` (what the notebook's export cell writes) directly in ``SUBMISSIONS`` is
one student, named by the file's stem. Grading uses the harness in ``scripts/grading`` (see
book/a6_grading.md), not ``otter run``: the tests of the autograder zip
``dist/assignments/<ASSIGNMENT>/autograder/<ASSIGNMENT>-autograder.zip`` (built first if missing;
refused unless its SHA-256 matches the ``.sha256`` file written when it was built) run in this
process against this interpreter's ``rotations``; the student's functions run in a worker process
per question (another uid when run as root, resource limits, an audit hook) and only plain data
crosses. ``--timeout`` is per question: a hang or crash costs that question only.

The gradebook (default ``grades/<ASSIGNMENT>/gradebook.csv``) has the columns

    student, <one column per question: points>, total, max, status, seconds, note,
    <one column per question: "<question> status">, sandbox

``status`` is ``ok`` when every question's is, else the distinct non-ok statuses joined by ``+``.
A question's status is one of ok, crash (the student's code raised, returned something that is
not plain data, or its worker died; the note says which exception), timeout, memory, delegation
(an import or file of ``rotations`` or ``scipy.spatial.transform``: the question scores 0) or
similarity (a function is the package's printed source: the question scores 0). ``sandbox`` says
whether workers ran as another uid (root) or as the grader's own (not root). What each question's
worker did (cell errors, refused calls, failed tests) goes to ``logs/<student>.log`` beside it.
"""
from __future__ import annotations

import argparse
import csv
import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

_spec = importlib.util.spec_from_file_location("build_assignments", ROOT / "scripts" / "build_assignments.py")
build_assignments = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_assignments)
_spec = importlib.util.spec_from_file_location("grading_harness", ROOT / "scripts" / "grading" / "harness.py")
harness = importlib.util.module_from_spec(_spec)
sys.modules["grading_harness"] = harness  # its dataclasses look their module up there
_spec.loader.exec_module(harness)


def submissions(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.is_file() and p.suffix in (".ipynb", ".zip"))


def overall(statuses: list[str]) -> str:
    bad = list(dict.fromkeys(s for s in statuses if s != "ok"))
    return "+".join(bad) if bad else "ok"


def write_gradebook(path: Path, results: dict, points: dict[str, float], sandbox: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["student", *points, "total", "max", "status", "seconds", "note",
                      *(f"{q} status" for q in points), "sandbox"])
        for student, qs in results.items():
            scores = [qs[q]["score"] for q in points]
            notes = "; ".join(f"{q}: {qs[q]['note']}" for q in points if qs[q]["note"])
            out.writerow([student, *(f"{s:g}" for s in scores), f"{sum(scores):g}", f"{sum(points.values()):g}",
                          overall([qs[q]["status"] for q in points]), f"{sum(qs[q]['seconds'] for q in points):.1f}",
                          notes, *(qs[q]["status"] for q in points), sandbox])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("submissions", type=Path, help="folder of .ipynb / .zip submissions, one per student")
    parser.add_argument("assignment", help=f"one of {build_assignments.available()}")
    parser.add_argument("--autograder", type=Path, help="autograder zip (default: the one make assignments built)")
    parser.add_argument("--sha256", help="the zip's expected SHA-256 (default: its .sha256 file)")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per question (default 60)")
    parser.add_argument("--out", type=Path, help="gradebook CSV (default grades/<assignment>/gradebook.csv)")
    parser.add_argument("--jobs", type=int, default=1, help="questions graded at once (default 1)")
    parser.add_argument("--memory", type=int, default=2048, help="address space of a worker, MiB (default 2048)")
    parser.add_argument("--similarity", type=float, default=harness.similarity.THRESHOLD,
                        help="share of a function's token 8-grams found in one printed kernel that flags it "
                             f"(default {harness.similarity.THRESHOLD})")
    parser.add_argument("--uid-base", type=int, default=harness.DEFAULT_UID_BASE,
                        help="as root: worker k runs as uid/gid UID_BASE + k, which no one else may use "
                             f"(default {harness.DEFAULT_UID_BASE})")
    parser.add_argument("--separately", action="store_true",
                        help="grade one student at a time (to compare with a batch)")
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
    expected = args.sha256 or harness.expected_hash(autograder)
    if expected is None:
        parser.error(f"no recorded hash for {autograder} (rebuild it with scripts/build_assignments.py, "
                     "or pass --sha256)")
    data = autograder.read_bytes()
    if harness.sha256(data) != expected:
        print(f"refusing to grade: {autograder} has SHA-256 {harness.sha256(data)}, expected {expected}",
              file=sys.stderr)
        return 2
    out = (args.out or Path("grades") / args.assignment / "gradebook.csv").resolve()
    log_dir = out.parent / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    files = submissions(args.submissions)
    if not files:
        parser.error(f"no .ipynb or .zip files in {args.submissions}")
    questions = harness.load_questions(data)
    points = {q.name: q.points for q in questions.values()}
    students = {p.stem: p.resolve() for p in files}
    logs = {s: [] for s in students}

    results = harness.grade(students, questions, args.assignment, timeout=args.timeout, jobs=args.jobs,
                            threshold=args.similarity, memory_mb=args.memory, uid_base=args.uid_base,
                            log=lambda s, text: logs[s].append(text), separately=args.separately)
    sandbox = "uid-separated" if harness.os.geteuid() == 0 else "same-uid (not root)"
    for student, qs in results.items():
        (log_dir / f"{student}.log").write_text("\n".join(logs[student]) + "\n")
        total = sum(r["score"] for r in qs.values())
        status = overall([qs[q]["status"] for q in points])
        seconds = sum(r["seconds"] for r in qs.values())
        print(f"{student}: {total:g}/{sum(points.values()):g} {status} ({seconds:.1f} s)", flush=True)
    write_gradebook(out, results, points, sandbox)
    if harness.sha256(autograder.read_bytes()) != expected:
        print(f"WARNING: {autograder} changed while grading", file=sys.stderr)
        return 2
    if sandbox != "uid-separated":
        print("note: not root, so workers ran as this user (see the sandbox column)")
    print(f"gradebook: {out}")
    print(f"logs:      {log_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
