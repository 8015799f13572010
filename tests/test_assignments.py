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
import importlib.util
import json
import os
import re
import subprocess
import sys
import time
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
    """Replace each top-level function defined in ``source`` where the notebook defines it.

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
                old = cell.source.splitlines()
                cell.source = "\n".join(old[: hits[0].lineno - 1] + new + old[hits[0].end_lineno :])
                if preamble:
                    cell.source = "\n".join(preamble) + "\n\n" + cell.source
                    preamble = []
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


def notebooks(built: Path, name: str) -> dict[str, nbformat.NotebookNode]:
    solution = nbformat.read(built / name / "autograder" / f"{name}.ipynb", as_version=4)
    student = nbformat.read(built / name / "student" / f"{name}.ipynb", as_version=4)
    out = {"solution": solution, "student": student}
    for kind in variants(name):
        out[kind] = patch_notebook(solution, variant(name, kind)[0])
    return out


@pytest.fixture(scope="module")
def graded(built, tmp_path_factory):
    """(assignment, kind) -> (per-question scores, stdout), for all submissions (graded two at a time)."""
    jobs = {}
    for name in ASSIGNMENTS:
        autograder = built / name / "autograder" / f"{name}-autograder.zip"
        for kind, nb in notebooks(built, name).items():
            d = tmp_path_factory.mktemp(f"{name}-{kind}")
            nbformat.write(nb, d / f"{name}.ipynb")
            jobs[name, kind] = (autograder, d / f"{name}.ipynb")
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = {key: pool.submit(otter_run, *args) for key, args in jobs.items()}
        return {key: f.result() for key, f in futures.items()}


# ----------------------------------------------------------------------------- tests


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


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_solution_gets_full_marks_quietly(graded, name):
    scores, stdout = graded[name, "solution"]
    expected = {q: (info["points"], info["points"]) for q, info in questions(name).items()}
    assert scores == expected
    # no "No log found with which to verify student scores." or any other notice: only the total
    assert stdout.strip() == "Total Score: 10.000 / 10.000 (100.000%)", stdout


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_student_edition_gets_zero(graded, name):
    expected = {q: (0, info["points"]) for q, info in questions(name).items()}
    assert graded[name, "student"][0] == expected


@pytest.mark.parametrize(("name", "kind"), ALL_VARIANTS)
def test_planted_bug_loses_exactly_the_broken_questions(graded, name, kind):
    qs = questions(name)
    breaks = variant(name, kind)[1]
    assert breaks and set(breaks) <= set(qs), f"{name}/{kind}: 'breaks' must name some of {sorted(qs)}"
    assert all(points < qs[q]["points"] for q, points in breaks.items()), f"{name}/{kind}: a broken question loses points"
    if not kind.startswith("gaming"):
        assert set(breaks) < set(qs), f"{name}/{kind}: a planted bug must leave some question intact"
    expected = {q: (breaks.get(q, info["points"]), info["points"]) for q, info in qs.items()}
    assert graded[name, kind][0] == expected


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


# ----------------------------------------------------------------------------- the gradebook


def test_grade_script_survives_hangs_and_crashes(built, tmp_path):
    name, timeout = "hat_rodrigues", 60  # a correct submission takes 10-20 s on a loaded machine
    folder = tmp_path / "submissions"
    folder.mkdir()
    nbs = notebooks(built, name)
    nbformat.write(nbs["solution"], folder / "correct.ipynb")
    nbformat.write(nbs["student"], folder / "blank.ipynb")
    nbformat.write(patch_notebook(nbs["solution"], "def exp_map(w):\n    while True:\n        pass\n"),
                   folder / "hanging.ipynb")
    crashing = nbformat.from_dict(nbs["solution"])
    crashing.cells.insert(3, nbformat.v4.new_code_cell("import os\nos._exit(3)  # the kernel dies"))
    nbformat.write(crashing, folder / "crashing.ipynb")

    out = tmp_path / "grades" / "gradebook.csv"
    start = time.monotonic()
    proc = subprocess.run(
        [sys.executable, str(GRADE_SCRIPT), str(folder), name, "--timeout", str(timeout), "--jobs", "2",
         "--autograder", str(built / name / "autograder" / f"{name}-autograder.zip"), "--out", str(out)],
        capture_output=True, text=True, timeout=20 * timeout, cwd=tmp_path,
    )
    elapsed = time.monotonic() - start
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert elapsed < 3 * timeout, f"grading four submissions took {elapsed:.0f} s"
    rows = {r["student"]: r for r in csv.DictReader(out.open())}
    qs = questions(name)
    assert list(next(csv.reader(out.open()))) == ["student", *sorted(qs), "total", "max", "status", "seconds", "note"]
    assert set(rows) == {"correct", "blank", "hanging", "crashing"}
    assert (rows["correct"]["status"], rows["correct"]["total"]) == ("ok", "10")
    assert all(float(rows["correct"][q]) == info["points"] for q, info in qs.items())
    assert (rows["blank"]["status"], rows["blank"]["total"]) == ("ok", "0")
    assert (rows["hanging"]["status"], rows["hanging"]["total"]) == ("timeout", "0")
    assert timeout <= float(rows["hanging"]["seconds"]) < timeout + 15
    assert (rows["crashing"]["status"], rows["crashing"]["total"]) == ("error", "0")
    assert "DeadKernelError" in rows["crashing"]["note"]
    # quiet: one line per student and the two paths, nothing from otter or the kernels
    lines = proc.stdout.strip().splitlines()
    assert len(lines) == 6 and proc.stderr == "", proc.stdout + proc.stderr
    assert not (tmp_path / "grades" / "logs" / "correct.log").read_text().count("WARNING")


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
