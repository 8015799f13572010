"""The commands that write the book's data files (book/data/*.json) run, and the committed files are current.

The chapters read their large samples from these files (``make book-data`` writes them) and recompute a
small sample through the same code; these tests rerun the commands themselves, so a kernel change that
leaves a file stale fails here even where no chapter's sample would notice.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "book" / "data"
#: what a file records about how and where it was made, not what it measured
PROVENANCE = {"about", "command", "date", "commit", "python", "numpy", "scipy", "mpmath", "seconds"}

pytestmark = pytest.mark.slow


def _run(*args: str) -> subprocess.CompletedProcess:
    done = subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, f"{' '.join(args)} failed:\n{(done.stdout + done.stderr)[-3000:]}"
    return done


def _measured(path: Path) -> dict:
    return {k: v for k, v in json.loads(path.read_text()).items() if k not in PROVENANCE}


def test_euler_conventions_file_is_current():
    _run("scripts/euler_data.py", "--check")


def test_calculus_file_is_current(tmp_path):
    out = tmp_path / "calculus.json"
    _run("scripts/book_data.py", "calculus", "--out", str(out))
    assert _measured(out) == _measured(DATA / "calculus_accuracy.json"), "book/data/calculus_accuracy.json is stale: make book-data"


def test_accuracy_file_stress_table_is_current_and_the_search_has_its_schema(tmp_path):
    """The stress-set table does not depend on the search's size, so a small search reproduces it exactly;
    the 20,000-input search itself is too long for the suite, so only its shape is checked."""
    out = tmp_path / "accuracy.json"
    _run("scripts/book_data.py", "accuracy", "--n", "200", "--out", str(out))
    fresh, committed = _measured(out), _measured(DATA / "accuracy.json")
    assert fresh["stress"] == committed["stress"], "book/data/accuracy.json's stress table is stale: make book-data"
    assert fresh["search"].keys() == committed["search"].keys()
