"""Static checks as tests: ruff (style and pyflakes over the package, tests, benchmarks and scripts)
and mypy (strict on the public API and the machinery it is built from).  Both read their settings
from pyproject.toml; any finding fails the test with the tool's report."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True)


@pytest.mark.parametrize("tool", ["ruff", "mypy"])
def test_tool_is_installed(tool):
    result = _run(tool, "--version")
    assert result.returncode == 0, f"{tool} is missing: pip install -e '.[test]'\n{result.stderr}"


def test_ruff_finds_nothing():
    result = _run("ruff", "check", "--output-format", "concise", "rotations", "tests", "benchmarks", "scripts")
    assert result.returncode == 0, result.stdout + result.stderr


def test_mypy_strict_on_the_public_api():
    # .mypy_cache (gitignored) keeps later runs to seconds; the first one takes about a minute
    result = _run("mypy")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "Success" in result.stdout


def test_ruff_would_catch_a_finding(tmp_path):
    """The check can fail: an unused import in a file under the same settings is reported."""
    bad = tmp_path / "bad.py"
    bad.write_text("import os\n")
    result = _run("ruff", "check", "--no-cache", "--config", str(ROOT / "pyproject.toml"), str(bad))
    assert result.returncode == 1 and "F401" in result.stdout
