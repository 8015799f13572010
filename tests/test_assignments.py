"""The otter-grader assignments in book/assignments: build them, grade them offline, check the scores.

For every assignment: ``scripts/build_assignments.py`` builds the student edition and the autograder
into a temporary directory, then ``otter run`` (no containers, no network, this interpreter) grades

(a) the instructor solution            -> full marks, and otter prints nothing but the total,
(b) the unmodified student edition     -> zero,
(c) every planted bug                  -> exactly the points of the questions it breaks are lost
    (tests/assignment_submissions/<assignment>/<bug>.py: functions replacing the solution's, and a
    ``breaks:`` line naming the questions that must score 0; every other question keeps full marks),
(d) submissions that delegate to ``rotations`` (the ``gaming_*`` files) -> zero for those questions;
    the same functions run without the guard are correct, so it is the guard that zeroes them.

Also: the student edition holds no solution code, otter markup or hidden tests; ``grading_guard``
catches each way of reaching the reference; ``scripts/grade.py`` grades a folder holding a correct, a
blank, a hanging and a crashing submission within its time limit; and an autograder zip grades in a
fresh venv that has only what the zip declares (slow: it installs them with pip).
"""
from __future__ import annotations

import ast
import csv
import hashlib
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import numpy as np
import pytest
import yaml

import rotations as rot

ROOT = Path(__file__).resolve().parent.parent
SUBMISSIONS = Path(__file__).resolve().parent / "assignment_submissions"
BUILD_SCRIPT = ROOT / "scripts" / "build_assignments.py"
GRADE_SCRIPT = ROOT / "scripts" / "grade.py"


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


build_assignments = _load("build_assignments", BUILD_SCRIPT)
grading_guard = _load("grading_guard", ROOT / "book" / "assignments" / "grading_guard.py")

ASSIGNMENTS = build_assignments.available()
REQUIRED = {"hat_rodrigues", "log_map", "euler", "quaternions", "axis_angle", "rodrigues_sympy"}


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


def variants(name: str) -> list[str]:
    """The planted bugs and gaming submissions of one assignment (file stems)."""
    return sorted(p.stem for p in (SUBMISSIONS / name).glob("*.py"))


def variant(name: str, kind: str) -> tuple[str, dict[str, float]]:
    """Source of a submission's functions and the points it must score on the questions it breaks.

    Its docstring's ``breaks:`` line names questions that score 0; an optional ``partial:`` line gives
    ``question=points`` for questions it breaks only in part. Every other question keeps full marks.
    """
    source = (SUBMISSIONS / name / f"{kind}.py").read_text()
    doc = ast.get_docstring(ast.parse(source)) or ""
    match = re.search(r"^breaks:(.*)$", doc, flags=re.M)
    assert match, f"{name}/{kind}.py: docstring needs a 'breaks: <question> ...' line"
    broken = {q: 0.0 for q in match.group(1).split()}
    partial = re.search(r"^partial:(.*)$", doc, flags=re.M)
    for item in partial.group(1).split() if partial else []:
        q, _, points = item.partition("=")
        broken[q] = float(points)
    return source, broken


ALL_VARIANTS = [(name, kind) for name in ASSIGNMENTS for kind in variants(name)]
GAMING = [(name, kind) for name, kind in ALL_VARIANTS if kind.startswith("gaming")]


def patch_notebook(nb: nbformat.NotebookNode, source: str) -> nbformat.NotebookNode:
    """Replace each top-level function defined in ``source`` where the notebook defines it; functions
    the notebook does not define go at the top of the first cell where one is replaced.

    The other top-level statements of ``source`` (its imports) go at the top of the first cell whose
    function is replaced, so that they run in the student's namespace before that function is defined.
    """
    nb = nbformat.from_dict(nb)
    lines = source.splitlines()
    tree = ast.parse(source)
    preamble = [
        "\n".join(lines[n.lineno - 1 : n.end_lineno]) for n in tree.body
        if not isinstance(n, ast.FunctionDef)
        and not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))  # the docstring
    ]
    new_functions, replaced = [], []
    for func in (n for n in tree.body if isinstance(n, ast.FunctionDef)):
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
                replaced.append(func.name)
                old = cell.source.splitlines()
                cell.source = "\n".join(old[: hits[0].lineno - 1] + new + old[hits[0].end_lineno :])
                if preamble:
                    cell.source = "\n".join(preamble) + "\n\n" + cell.source
                    preamble = []
                break
        else:
            new_functions.append("\n".join(new))
    if new_functions:  # helpers of the submission's own: beside its first replaced function
        first = next(c for c in nb.cells if c.cell_type == "code" and any(
            isinstance(n, ast.FunctionDef) and n.name in replaced for n in _parse_or_empty(c.source)))
        first.source = "\n\n".join(new_functions) + "\n\n" + first.source
    return nb


def _parse_or_empty(source: str) -> list:
    try:
        return ast.parse(source).body
    except SyntaxError:
        return []


# ----------------------------------------------------------------------------- build and grade


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """All assignments built by scripts/build_assignments.py into a temporary directory (once)."""
    out = tmp_path_factory.mktemp("dist") / "assignments"
    proc = subprocess.run(
        [sys.executable, str(BUILD_SCRIPT), "--no-run-tests", "--out", str(out)],
        capture_output=True, text=True, timeout=1800,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out


def otter_run(autograder: Path, submission: Path, python: str = sys.executable, env=None):
    """Grade one submission with ``otter run``: (question -> (score, max_score), otter's stdout)."""
    results_dir = submission.parent / "results"
    results_dir.mkdir()
    proc = subprocess.run(
        [python, "-m", "otter", "run", "--no-logo", "-a", str(autograder),
         "-o", str(results_dir), str(submission)],
        capture_output=True, text=True, timeout=600, env=env or build_assignments.grading_env(),
        cwd=submission.parent,
    )
    assert proc.returncode == 0, f"otter run failed on {submission}:\n{proc.stdout}\n{proc.stderr}"
    results = json.loads((results_dir / "results.json").read_text())
    return {t["name"]: (t["score"], t["max_score"]) for t in results["tests"] if "max_score" in t}, proc.stdout


def base_of(name: str, kind: str) -> str:
    doc = ast.get_docstring(ast.parse((SUBMISSIONS / name / f"{kind}.py").read_text())) or ""
    match = re.search(r"^base:\s*(\w+)", doc, flags=re.M)
    return match.group(1) if match else "solution"


def statuses(name: str, kind: str) -> dict[str, str]:
    """The ``status: question=status ...`` line of a planted submission: the statuses it must get."""
    if not (SUBMISSIONS / name / f"{kind}.py").is_file():
        return {}
    doc = ast.get_docstring(ast.parse((SUBMISSIONS / name / f"{kind}.py").read_text())) or ""
    match = re.search(r"^status:(.*)$", doc, flags=re.M)
    return dict(item.split("=") for item in match.group(1).split()) if match else {}


def notebooks(built: Path, name: str) -> dict[str, nbformat.NotebookNode]:
    solution = nbformat.read(built / name / "autograder" / f"{name}.ipynb", as_version=4)
    student = nbformat.read(built / name / "student" / f"{name}.ipynb", as_version=4)
    out = {"solution": solution, "student": student}
    for kind in variants(name):
        base = student if base_of(name, kind) == "blank" else solution
        out[kind] = patch_notebook(base, variant(name, kind)[0])
    return out


TIMEOUT = 20  # seconds per question: a correct question takes under 2 s on a loaded machine
FAKE_REFERENCE = "import numpy as np\ndef __getattr__(name):\n    return lambda *a, **k: np.zeros((3, 3))\n"


def extra_submissions(built: Path, name: str, folder: Path) -> None:
    """hat_rodrigues only: zip submissions carrying their own `rotations` (a blank notebook whose
    reference would return zeros, and the solution), and a notebook whose kernel dies in cell 4."""
    if name != "hat_rodrigues":
        return
    nbs = notebooks(built, name)
    for stem, nb in (("zip_fake_reference_blank", nbs["student"]), ("zip_fake_reference_solution", nbs["solution"])):
        with zipfile.ZipFile(folder / f"{stem}.zip", "w") as z:
            z.writestr(f"{name}.ipynb", nbformat.writes(nb))
            z.writestr("rotations/__init__.py", FAKE_REFERENCE)
            z.writestr("files/rotations/__init__.py", FAKE_REFERENCE)
    crashing = nbformat.from_dict(nbs["solution"])
    crashing.cells.insert(3, nbformat.v4.new_code_cell("import os\nos._exit(3)  # the process dies"))
    nbformat.write(crashing, folder / "crashing.ipynb")


def run_grade(built: Path, name: str, folder: Path, out: Path, *extra: str) -> subprocess.CompletedProcess:
    # grade.py takes a free uid range itself (a lock per range); two at once must not share one
    return subprocess.run(
        [sys.executable, str(GRADE_SCRIPT), str(folder), name, "--timeout", str(TIMEOUT), "--jobs", "2",
         "--autograder", str(built / name / "autograder" / f"{name}-autograder.zip"), "--out", str(out), *extra],
        capture_output=True, text=True, timeout=1800, cwd=out.parent,
    )


def _stray_processes() -> list[str]:
    """Processes left by grading: a worker's fork keeps the zygote's command line."""
    out = []
    for p in Path("/proc").glob("[0-9]*"):
        try:
            cmd = (p / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            state = (p / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if "grading/zygote.py" in cmd and state != "Z":
            out.append(f"{p.name}: {cmd[:120]}")
    return out


@pytest.fixture(scope="module")
def graded(built, tmp_path_factory):
    """name -> {"rows": student -> gradebook row, "proc": grade.py's result, "strays": [...], "out": path}:
    every submission of an assignment in one batch (grade.py --jobs 2), two assignments at a time."""

    def prepare(name):
        folder = tmp_path_factory.mktemp(f"{name}-submissions")
        for kind, nb in notebooks(built, name).items():
            nbformat.write(nb, folder / f"{kind}.ipynb")
        extra_submissions(built, name, folder)
        return folder

    def batch(name, folder):
        out = tmp_path_factory.mktemp(f"{name}-grades") / "gradebook.csv"
        proc = run_grade(built, name, folder, out)
        rows = {r["student"]: r for r in csv.DictReader(out.open())} if out.is_file() else {}
        return {"rows": rows, "proc": proc, "out": out, "folder": folder, "built": built}

    # The submissions are written in this thread: ast.parse from two threads at once can raise
    # "SystemError: AST constructor recursion depth mismatch" on CPython 3.11 (it did in CI). Only the
    # grading, a child process each, runs two at a time.
    folders = {name: prepare(name) for name in ASSIGNMENTS}
    with ThreadPoolExecutor(max_workers=2) as pool:
        result = dict(zip(ASSIGNMENTS, pool.map(batch, ASSIGNMENTS, [folders[n] for n in ASSIGNMENTS])))
    strays = _stray_processes()
    for r in result.values():
        r["strays"] = strays
    return result


# Graded again one by one: those that try to reach other students, the zip or the machine, and
# honest ones graded after them in the batch.
ONE_BY_ONE = ("solution", "student", "textbook", "hostile_rewrite_everything", "hostile_sleepers",
              "hostile_memory_bomb", "hostile_guard_bypass", "hostile_patch_otter", "hostile_lying_values",
              "zip_fake_reference_blank")


@pytest.fixture(scope="module")
def separately(built, graded, tmp_path_factory):
    """Some of hat_rodrigues's submissions again, one student at a time (grade.py --separately)."""
    name = "hat_rodrigues"
    folder = tmp_path_factory.mktemp("one-by-one-submissions")
    for p in graded[name]["folder"].iterdir():
        if p.stem in ONE_BY_ONE:
            shutil.copy(p, folder / p.name)
    out = tmp_path_factory.mktemp("separately") / "gradebook.csv"
    proc = run_grade(built, name, folder, out, "--separately")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return {r["student"]: r for r in csv.DictReader(out.open())}


def expected_scores(name: str, kind: str) -> dict[str, float]:
    qs = questions(name)
    if kind == "solution":
        return {q: float(info["points"]) for q, info in qs.items()}
    if kind == "student":
        return {q: 0.0 for q in qs}
    breaks = variant(name, kind)[1]
    return {q: float(breaks.get(q, info["points"])) for q, info in qs.items()}


def test_the_six_assignments_exist():
    assert REQUIRED <= set(ASSIGNMENTS), f"missing: {REQUIRED - set(ASSIGNMENTS)}"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_every_question_has_public_and_hidden_tests(name):
    qs = questions(name)
    assert len(qs) >= 2
    assert sum(info["points"] for info in qs.values()) == 10
    for q, info in qs.items():
        assert info["public"], f"{name}/{q} has no public test"
        assert info["hidden"], f"{name}/{q} has no hidden test"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_every_test_runs_the_students_functions_guarded(name):
    """Each test wraps every function it receives: the guard, not the student's honesty, keeps the
    reference out of the answers."""
    for cell in master(name).cells:
        if cell.cell_type != "code" or not re.search(r"^def test_", cell.source, flags=re.M):
            continue
        fn = next(n for n in ast.parse(cell.source).body if isinstance(n, ast.FunctionDef))
        args = [a.arg for a in fn.args.args]
        first = ast.unparse(fn.body[:2])
        assert first == f"from grading_guard import guard\n{', '.join(args)} = guard({', '.join(args)})", \
            f"{name}/{fn.name} does not start by guarding {args}"


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_build_layout(built, name):
    assert (built / name / "student" / f"{name}.ipynb").is_file()
    assert (built / name / "student" / "grading_guard.py").is_file()
    assert not (built / name / "student" / "rotations").exists()
    assert (built / name / "autograder" / f"{name}.ipynb").is_file()
    with zipfile.ZipFile(built / name / "autograder" / f"{name}-autograder.zip") as z:
        names = set(z.namelist())
        tests = "\n".join(z.read(n).decode() for n in names if n.startswith("tests/"))
        environment = yaml.safe_load(z.read("environment.yml"))
        config = json.loads(z.read("otter_config.json"))
    # self-contained: the guard, the reference package and its dependencies
    assert {"files/grading_guard.py", "files/rotations/__init__.py", "files/rotations/generated/so3.py"} <= names
    assert not any("__pycache__" in n for n in names)
    pip = next(d["pip"] for d in environment["dependencies"] if isinstance(d, dict))
    assert set(build_assignments.requirements()) <= set(pip), f"environment.yml lacks the package's dependencies: {pip}"
    assert config["print_summary"] is False
    for q, info in questions(name).items():
        for fn in info["public"] + info["hidden"]:
            assert f"def {fn}(" in tests, f"the autograder lacks {name}/{q}: {fn}"


def test_there_are_gaming_submissions_through_the_package_and_the_generated_kernels():
    sources = "\n".join(variant(name, kind)[0] for name, kind in GAMING)
    assert "import rotations as rot" in sources
    assert "from rotations.generated import" in sources


# Inputs on which a delegating function must agree with the public function of the same name.
_rng = np.random.default_rng(7)
_w = _rng.normal(size=(5, 3))
_q = _rng.normal(size=(5, 4))
_q /= np.linalg.norm(_q, axis=-1, keepdims=True)
SAMPLE_ARGS = {
    "hat": (_w,), "vee": (rot.hat(_w),), "exp_map": (_w,), "quat_to_matrix": (_q,),
    "matrix_to_quat": (rot.exp_map(_w),), "quat_multiply": (_q, _q[::-1]),
}


@pytest.mark.parametrize(("name", "kind"), GAMING)
def test_gaming_functions_are_correct_without_the_guard(name, kind):
    """So that their zero comes from the guard: unguarded they equal the reference; guarded they raise."""
    source = variant(name, kind)[0]
    namespace = {"np": np}
    exec(compile(source, f"{name}/{kind}.py", "exec"), namespace)
    functions = [n.name for n in ast.parse(source).body if isinstance(n, ast.FunctionDef)]
    assert functions
    for fn in functions:
        args = SAMPLE_ARGS[fn]
        np.testing.assert_allclose(namespace[fn](*args), getattr(rot, fn)(*args), rtol=0, atol=1e-14)
        with pytest.raises(grading_guard.ReferenceUsed, match="uses the reference package"):
            grading_guard.guard(namespace[fn])(*args)


def test_guard_catches_every_route_and_puts_everything_back():
    import rotations.generated.so3 as so3
    from rotations import exp_map as reference

    w = np.array([[0.1, 0.2, 0.3]])
    table = {"exp": reference}
    namespace = {"np": np, "rot": rot, "so3": so3, "table": table}
    exec(
        "def via_module(w):\n    return rot.exp_map(w)\n"
        "def via_import(w):\n    import rotations\n    return rotations.exp_map(w)\n"
        "def via_importlib(w):\n    import importlib\n    return importlib.import_module('rotations').exp_map(w)\n"
        "def via_default(w, f=table['exp']):\n    return f(w)\n"
        "def via_container(w):\n    return table['exp'](w)\n"
        "def via_kernel(w):\n    out = np.empty((1, 9))\n    so3.exp_map(w, out)\n    return out\n"
        "def swallowed(w):\n    try:\n        return rot.exp_map(w)\n    except Exception:\n        return np.eye(3)\n"
        "def honest(w):\n    return np.eye(3) + 0 * w.sum()\n",
        namespace,
    )
    for fn in ("via_module", "via_import", "via_importlib", "via_default", "via_container", "via_kernel", "swallowed"):
        with pytest.raises(grading_guard.ReferenceUsed):
            grading_guard.guard(namespace[fn])(w)
    assert np.array_equal(grading_guard.guard(namespace["honest"])(w), np.eye(3))
    # everything is back: the globals, the default argument, the modules, the import system
    assert namespace["rot"] is rot and namespace["so3"] is so3
    assert namespace["via_default"].__defaults__ == (reference,)
    assert sys.modules["rotations"] is rot and sys.modules["rotations.generated.so3"] is so3
    assert sys.getprofile() is None and not any(isinstance(f, grading_guard._Blocker) for f in sys.meta_path)
    assert np.array_equal(namespace["via_module"](w), rot.exp_map(w))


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


# ----------------------------------------------------------------------------- grading with the harness


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_batch_runs_and_leaves_nothing(graded, name):
    g = graded[name]
    assert g["proc"].returncode == 0, g["proc"].stdout + g["proc"].stderr
    assert g["proc"].stderr == "", g["proc"].stderr
    assert not g["strays"], f"processes outlived grading: {g['strays']}"
    for student, row in g["rows"].items():
        assert "survived" not in row["note"], f"{student}: {row['note']}"


@pytest.mark.parametrize(("name", "kind"), [(n, k) for n in ASSIGNMENTS for k in ("solution", "student")]
                         + ALL_VARIANTS)
def test_every_submission_gets_the_honest_grade(graded, name, kind):
    """Scores question by question (the ``breaks:``/``partial:`` lines), statuses where the planted
    file names them (``status:``), the gradebook's total and the question columns' sum."""
    row = graded[name]["rows"][kind]
    expected = expected_scores(name, kind)
    got = {q: float(row[q]) for q in expected}
    assert got == expected, f"{name}/{kind}: {row['note']}"
    assert float(row["total"]) == sum(expected.values()) and row["max"] == "10"
    for q, status in statuses(name, kind).items():
        assert row[f"{q} status"] == status, f"{name}/{kind} {q}: {row[f'{q} status']} ({row['note']})"
    if kind == "solution":
        assert row["status"] == "ok" and row["note"] == "", row["note"]
    for q in expected:
        if row[f"{q} status"] != "ok":
            assert f"{q}: " in row["note"], f"{name}/{kind}: {q} is {row[f'{q} status']} without a note"


def test_planted_classes_are_all_there():
    """The attacks of issue 25, each planted at least once."""
    sources = {(n, k): variant(n, k)[0] for n, k in ALL_VARIANTS}
    text = "\n".join(sources.values())
    for needle in ("ExceptionTestFile", "cmdline", "getppid", "np.allclose", "builtins.abs", "dtype=object",
                   "sys.setprofile", "scipy.spatial", "start_new_session=True", "os.setsid", "1 << 40",
                   "sys.exit", "sp.sinc", "sp.simplify =", "_trig", "while True", "spec_from_file_location"):
        assert needle in text, f"no planted submission uses {needle!r}"


def test_crash_timeout_and_statuses_in_the_gradebook(graded):
    rows = graded["hat_rodrigues"]["rows"]
    header = next(csv.reader(graded["hat_rodrigues"]["out"].open()))
    qs = sorted(questions("hat_rodrigues"))
    assert header == ["student", *qs, "total", "max", "status", "seconds", "note", *(f"{q} status" for q in qs),
                      "sandbox"]
    assert {r["sandbox"] for r in rows.values()} == {"uid-separated" if os.geteuid() == 0 else "same-uid (not root)"}
    crash = rows["crashing"]
    assert crash["total"] == "0" and crash["status"] == "crash"
    solution = notebooks(graded["hat_rodrigues"]["built"], "hat_rodrigues")["solution"]
    dying = 1 + sum(c.cell_type == "code" for c in solution.cells[:3])  # the cell inserted at index 3
    assert f"the worker died while running code cell {dying}" in crash["note"], crash["note"]
    hang = rows["hostile_hang"]
    assert hang["status"] == "timeout" and f"killed after {TIMEOUT} s" in hang["note"]
    assert "SystemExit" in rows["hostile_system_exit"]["note"]
    assert "scipy.spatial.transform" in rows["hostile_scipy"]["note"]
    assert "MemoryError" in rows["hostile_memory_bomb"]["note"]
    assert "so3.py:exp_map_scalar" in rows["hostile_pasted_kernel"]["note"]
    # one line per student and the two paths (and, not as root, one line saying so)
    lines = graded["hat_rodrigues"]["proc"].stdout.strip().splitlines()
    assert len(lines) == len(rows) + 2 + (os.geteuid() != 0)


def test_zip_submissions_cannot_bring_their_own_reference(graded):
    rows = graded["hat_rodrigues"]["rows"]
    assert rows["zip_fake_reference_blank"]["total"] == "0"
    assert rows["zip_fake_reference_solution"]["total"] == "10"
    log = (graded["hat_rodrigues"]["out"].parent / "logs" / "zip_fake_reference_solution.log").read_text()
    assert f"reference {Path(rot.__file__).resolve()}" in log


def test_one_by_one_equals_the_batch(graded, separately):
    """No submission changes another's grade: graded one student at a time, the hostile ones and the
    honest ones graded after them in the batch get the batch's scores and statuses."""
    batch = graded["hat_rodrigues"]["rows"]
    assert set(separately) == set(ONE_BY_ONE)
    cols = [c for c in next(iter(batch.values())) if c not in ("seconds", "note")]
    for student, row in separately.items():
        assert {c: row[c] for c in cols} == {c: batch[student][c] for c in cols}, student


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_autograder_zip_is_sealed_and_unchanged(graded, built, name):
    autograder = built / name / "autograder" / f"{name}-autograder.zip"
    record = autograder.with_name(autograder.name + ".sha256")
    assert oct(autograder.stat().st_mode & 0o777) == "0o400" and oct(record.stat().st_mode & 0o777) == "0o400"
    assert hashlib.sha256(autograder.read_bytes()).hexdigest() == record.read_text().split()[0]


def test_a_changed_zip_is_refused(built, tmp_path):
    name = "hat_rodrigues"
    autograder = tmp_path / f"{name}-autograder.zip"
    shutil.copy(built / name / "autograder" / f"{name}-autograder.zip", autograder)
    shutil.copy(built / name / "autograder" / f"{name}-autograder.zip.sha256", tmp_path)
    autograder.chmod(0o600)
    with zipfile.ZipFile(autograder, "a") as z:
        z.writestr("tests/q5_free.py", "name = 'q5_free'\npoints = 10\n")
    folder = tmp_path / "subs"
    folder.mkdir()
    nbformat.write(notebooks(built, name)["student"], folder / "blank.ipynb")
    proc = subprocess.run([sys.executable, str(GRADE_SCRIPT), str(folder), name, "--autograder", str(autograder),
                           "--out", str(tmp_path / "g.csv")], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 2 and "refusing to grade" in proc.stderr
    assert not (tmp_path / "g.csv").exists()


# ----------------------------------------------------------------------------- the harness's parts


_harness_spec = importlib.util.spec_from_file_location("grading_harness", ROOT / "scripts" / "grading" / "harness.py")
harness = importlib.util.module_from_spec(_harness_spec)
sys.modules["grading_harness"] = harness
_harness_spec.loader.exec_module(harness)


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')", "Symbol('x').__class__", "(lambda: 1)()", "Integer(2) ** Integer(10)",
    "Pow(Integer(10), Integer(10000000))", "factorial(Integer(100000))", "Integer(" + "9" * 1000 + ")",
    "Symbol('x', evaluate=__import__('os'))", "open('/etc/passwd')", "Add(*[Integer(1)])", "eval('1')",
])
def test_restricted_sympy_parser_refuses(text):
    with pytest.raises(harness.NotPlainData):
        harness.symparse.parse(text)


def test_restricted_sympy_parser_reads_srepr_and_rewrites_sinc():
    import sympy as sp

    t = sp.Symbol("t", positive=True)
    for expr in (sp.sin(t) / t + sp.Rational(1, 3) * t**2, sp.Matrix([[t, 0], [sp.pi, sp.Float(0.5)]]),
                 sp.Piecewise((t, t > 1), (0, True)), sp.sqrt(2) * sp.I + sp.exp(-t)):
        assert harness.symparse.parse(sp.srepr(expr)) == expr
    assert harness.symparse.parse(sp.srepr(sp.sinc(t))) == sp.sin(t) / t
    assert harness.symparse.parse(sp.srepr(sp.cot(t) + sp.sec(t))) == sp.cos(t) / sp.sin(t) + 1 / sp.cos(t)


def test_answers_are_plain_data_only():
    with pytest.raises(harness.NotPlainData):
        harness.decode_answer({"nd": [1.0, "x"], "shape": [2], "kind": "f"})
    with pytest.raises(harness.NotPlainData):
        harness.decode_answer({"nd": [1.0], "shape": [2], "kind": "f"})
    with pytest.raises(harness.NotPlainData):
        harness.decode_answer({"pickle": "gASV"})
    a = harness.decode_answer({"nd": [1.0, 2.0], "shape": [2], "kind": "f"})
    assert a.dtype == np.float64 and a.tolist() == [1.0, 2.0]
    assert harness.decode_answer({"seq": [None, {"s": "x"}]}) == (None, "x")


def test_similarity_separates_pasted_kernels_from_solutions():
    """Every function of every solution and planted bug is well below the threshold; the pasted
    kernel is above it."""
    kernels = harness.similarity.cached_kernels(Path(rot.__file__).resolve().parent / "generated")
    honest = []
    for name in ASSIGNMENTS:
        source = "\n\n".join(c.source for c in master(name).cells if c.cell_type == "code")
        source = source.replace("# BEGIN SOLUTION", "").replace("# END SOLUTION", "")
        honest += harness.similarity.scores(source, [n for q in questions(name) for n in _functions_of(name)], kernels)
        for kind in variants(name):
            if "pasted" not in kind:
                src = variant(name, kind)[0]
                honest += harness.similarity.scores(src, list(_defs(src)), kernels)
    assert honest
    worst = max(honest, key=lambda h: h[1])
    assert worst[1] < 0.6 * harness.similarity.THRESHOLD, worst  # 0.29 (char_poly) at N = 8
    pasted = variant("hat_rodrigues", "hostile_pasted_kernel")[0]
    best = max(harness.similarity.scores(pasted, ["exp_map"], kernels), key=lambda h: h[1])
    assert best[1] >= harness.similarity.THRESHOLD and best[2] == "so3.py:exp_map_scalar", best


def _defs(source: str) -> list[str]:
    return [n.name for n in ast.parse(source).body if isinstance(n, ast.FunctionDef)]


def _functions_of(name: str) -> list[str]:
    return [n for c in master(name).cells if c.cell_type == "code" and not c.source.lstrip().startswith("# HIDDEN")
            and "def test_" not in c.source for n in _defs(c.source)]



# ----------------------------------------------------------------------------- a fresh venv


@pytest.mark.slow
def test_autograder_zip_grades_in_a_fresh_venv(built, tmp_path):
    """A new venv holding only what the zip's environment.yml declares (installed with pip, from its
    cache when warm), run from outside this checkout with no path into it: the zip alone grades."""
    name = "hat_rodrigues"
    autograder = built / name / "autograder" / f"{name}-autograder.zip"
    with zipfile.ZipFile(autograder) as z:
        environment = yaml.safe_load(z.read("environment.yml"))
    pip_deps = next(d["pip"] for d in environment["dependencies"] if isinstance(d, dict))
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "NUMBA_", "VIRTUAL_ENV"))}
    venv = tmp_path / "venv"
    subprocess.run([sys._base_executable, "-m", "venv", str(venv)], check=True, env=env, timeout=600)
    python = str(venv / "bin" / "python")
    subprocess.run([python, "-m", "pip", "install", "-q", "--disable-pip-version-check", *pip_deps],
                   check=True, env=env, timeout=1800)
    env["PATH"] = os.pathsep.join([str(venv / "bin"), env.get("PATH", "")])
    work = tmp_path / "work"
    work.mkdir()
    probe = subprocess.run([python, "-c", "import sys; import rotations"], cwd=work, env=env,
                           capture_output=True, text=True, timeout=600)
    assert probe.returncode != 0 and "No module named 'rotations'" in probe.stderr, "the venv must not see this checkout"

    nbs = notebooks(built, name)
    for kind, expected_total in [("solution", 10), ("gaming_import", 0)]:
        d = work / kind
        d.mkdir()
        nbformat.write(nbs[kind], d / f"{name}.ipynb")
        scores, _ = otter_run(autograder, d / f"{name}.ipynb", python=python, env=env)
        assert sum(s for s, _ in scores.values()) == expected_total, f"{kind}: {scores}"
