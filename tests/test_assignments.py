"""The otter-grader assignments in book/assignments: build them, grade them offline, check the scores.

For every assignment: ``scripts/build_assignments.py`` builds the student edition and the autograder
into a temporary directory, then ``otter run`` (no containers, no network, this interpreter) grades

(a) the instructor solution            -> full marks,
(b) the unmodified student edition     -> zero,
(c) a plausible wrong submission       -> exactly the points of the questions it breaks are lost
    (tests/assignment_submissions/<name>.py: functions replacing the solution's, and a ``breaks:``
    line naming the questions that must score 0; every other question must score full marks).

The student edition is also scanned for solution code, otter markup and hidden tests.
"""
from __future__ import annotations

import ast
import importlib.util
import json
import re
import subprocess
import sys
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
SUBMISSIONS = Path(__file__).resolve().parent / "assignment_submissions"
BUILD_SCRIPT = ROOT / "scripts" / "build_assignments.py"

_spec = importlib.util.spec_from_file_location("build_assignments", BUILD_SCRIPT)
build_assignments = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_assignments)

ASSIGNMENTS = build_assignments.available()
KINDS = ("solution", "student", "wrong")
REQUIRED = {"hat_rodrigues", "log_map", "euler", "quaternions"}


# ----------------------------------------------------------------------------- master notebooks


def master(name: str) -> nbformat.NotebookNode:
    return nbformat.read(ROOT / "book" / "assignments" / f"{name}.ipynb", as_version=4)


def questions(name: str) -> dict[str, dict]:
    """Question name -> {"points": total, "public": [test names], "hidden": [test names]}."""
    out, current, in_tests = {}, None, False
    for cell in master(name).cells:
        src = cell.source.strip()
        if cell.cell_type == "raw":
            first, _, rest = src.partition("\n")
            if re.fullmatch(r"#\s*BEGIN\s+QUESTION", first.strip(), flags=re.I):
                config = yaml.safe_load(rest)
                points = config.get("points", 1)
                current = config["name"]
                out[current] = {"points": sum(points) if isinstance(points, list) else points,
                                "public": [], "hidden": []}
            elif re.fullmatch(r"#\s*BEGIN\s+TESTS", first.strip(), flags=re.I):
                in_tests = True
            elif re.fullmatch(r"#\s*END\s+TESTS", first.strip(), flags=re.I):
                in_tests = False
            continue
        if in_tests and cell.cell_type == "code":
            hidden = bool(re.match(r"#.*\bhidden\b", src, flags=re.I))
            fn = next(n.name for n in ast.parse(src).body if isinstance(n, ast.FunctionDef))
            out[current]["hidden" if hidden else "public"].append(fn)
    return out


def solution_lines(name: str) -> list[str]:
    """Code lines between ``# BEGIN SOLUTION`` and ``# END SOLUTION`` in the master notebook."""
    lines, inside = [], False
    for cell in master(name).cells:
        if cell.cell_type != "code":
            continue
        for line in cell.source.splitlines():
            stripped = line.strip()
            if stripped.startswith("# BEGIN SOLUTION"):
                inside = True
            elif stripped.startswith("# END SOLUTION"):
                inside = False
            elif inside:
                code = stripped.split("  #")[0].strip()
                if len(code) >= 12 and not code.startswith("#"):
                    lines.append(code)
    return lines


def wrong_submission(name: str) -> tuple[str, set[str]]:
    """Source of the wrong functions and the questions they must break."""
    source = (SUBMISSIONS / f"{name}.py").read_text()
    doc = ast.get_docstring(ast.parse(source)) or ""
    match = re.search(r"^breaks:(.*)$", doc, flags=re.M)
    assert match, f"{name}.py: docstring needs a 'breaks: <question> ...' line"
    return source, set(match.group(1).split())


def patch_notebook(nb: nbformat.NotebookNode, source: str) -> nbformat.NotebookNode:
    """Replace each top-level function defined in ``source`` where the notebook defines it."""
    nb = nbformat.from_dict(nb)
    lines = source.splitlines()
    for func in (n for n in ast.parse(source).body if isinstance(n, ast.FunctionDef)):
        new = lines[func.lineno - 1 : func.end_lineno]
        for cell in nb.cells:
            if cell.cell_type != "code":
                continue
            try:
                body = ast.parse(cell.source).body
            except SyntaxError:
                continue
            hits = [n for n in body if isinstance(n, ast.FunctionDef) and n.name == func.name]
            if hits:
                old = cell.source.splitlines()
                cell.source = "\n".join(old[: hits[0].lineno - 1] + new + old[hits[0].end_lineno :])
                break
        else:
            raise AssertionError(f"no cell of the solution notebook defines {func.name}()")
    return nb


# ----------------------------------------------------------------------------- build and grade


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """All assignments built by scripts/build_assignments.py into a temporary directory."""
    out = tmp_path_factory.mktemp("dist") / "assignments"
    proc = subprocess.run(
        [sys.executable, str(BUILD_SCRIPT), "--no-run-tests", "--out", str(out)],
        capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, f"build_assignments.py failed:\n{proc.stdout}\n{proc.stderr}"
    return out


def otter_run(autograder: Path, submission: Path) -> dict[str, tuple[float, float]]:
    """Grade one submission with ``otter run``; question -> (score, max_score)."""
    results_dir = submission.parent / "results"
    results_dir.mkdir()
    proc = subprocess.run(
        [sys.executable, "-m", "otter", "run", "--no-logo", "-a", str(autograder),
         "-o", str(results_dir), str(submission)],
        capture_output=True, text=True, timeout=600, env=build_assignments.grading_env(),
        cwd=submission.parent,
    )
    assert proc.returncode == 0, f"otter run failed on {submission}:\n{proc.stdout}\n{proc.stderr}"
    results = json.loads((results_dir / "results.json").read_text())
    return {t["name"]: (t["score"], t["max_score"]) for t in results["tests"] if "max_score" in t}


@pytest.fixture(scope="module")
def graded(built, tmp_path_factory) -> dict[tuple[str, str], dict[str, tuple[float, float]]]:
    """(assignment, kind) -> per-question scores, for all submissions (graded two at a time)."""
    jobs = {}
    for name in ASSIGNMENTS:
        autograder = built / name / "autograder" / f"{name}-autograder.zip"
        solution = nbformat.read(built / name / "autograder" / f"{name}.ipynb", as_version=4)
        student = nbformat.read(built / name / "student" / f"{name}.ipynb", as_version=4)
        wrong = patch_notebook(solution, wrong_submission(name)[0])
        for kind, nb in zip(KINDS, (solution, student, wrong)):
            d = tmp_path_factory.mktemp(f"{name}-{kind}")
            nbformat.write(nb, d / f"{name}.ipynb")
            jobs[name, kind] = (autograder, d / f"{name}.ipynb")
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = {key: pool.submit(otter_run, *args) for key, args in jobs.items()}
        return {key: f.result() for key, f in futures.items()}


# ----------------------------------------------------------------------------- tests


def test_the_four_assignments_exist():
    assert REQUIRED <= set(ASSIGNMENTS), f"missing: {REQUIRED - set(ASSIGNMENTS)}"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_every_question_has_public_and_hidden_tests(name):
    qs = questions(name)
    assert len(qs) >= 2
    for q, info in qs.items():
        assert info["public"], f"{name}/{q} has no public test"
        assert info["hidden"], f"{name}/{q} has no hidden test"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_build_layout(built, name):
    assert (built / name / "student" / f"{name}.ipynb").is_file()
    assert (built / name / "autograder" / f"{name}.ipynb").is_file()
    with zipfile.ZipFile(built / name / "autograder" / f"{name}-autograder.zip") as z:
        tests = "\n".join(z.read(n).decode() for n in z.namelist() if n.startswith("tests/"))
    for q, info in questions(name).items():
        for fn in info["public"] + info["hidden"]:
            assert f"def {fn}(" in tests, f"the autograder lacks {name}/{q}: {fn}"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_solution_gets_full_marks(graded, name):
    expected = {q: (info["points"], info["points"]) for q, info in questions(name).items()}
    assert graded[name, "solution"] == expected


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_student_edition_gets_zero(graded, name):
    expected = {q: (0, info["points"]) for q, info in questions(name).items()}
    assert graded[name, "student"] == expected


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_wrong_submission_loses_exactly_the_broken_questions(graded, name):
    qs = questions(name)
    breaks = wrong_submission(name)[1]
    assert breaks and breaks < set(qs), f"{name}: 'breaks' must name some, not all, of {sorted(qs)}"
    expected = {q: (0 if q in breaks else info["points"], info["points"]) for q, info in qs.items()}
    assert graded[name, "wrong"] == expected


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_student_edition_has_no_solutions_or_hidden_tests(built, name):
    student_dir = built / name / "student"
    files = [p for p in student_dir.rglob("*") if p.is_file()]
    assert files
    text = "\n".join(p.read_text(errors="replace") for p in files)
    for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN QUESTION", "BEGIN TESTS",
                   "ASSIGNMENT CONFIG", "# HIDDEN", "hidden=True"):
        assert marker not in text, f"student edition of {name} contains {marker!r}"

    nb = nbformat.read(student_dir / f"{name}.ipynb", as_version=4)
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    leaked = [line for line in solution_lines(name) if line in code]
    assert not leaked, f"solution code in the student edition of {name}: {leaked[:5]}"

    for q, info in questions(name).items():
        for fn in info["hidden"]:
            assert fn not in text, f"hidden test {fn} ({name}/{q}) is in the student edition"
        for fn in info["public"]:
            assert f"def {fn}(" in text, f"public test {fn} ({name}/{q}) is missing from the student edition"
