"""Generate ``rotations/generated/*.py`` from ``rotations/derivations``.

``python -m rotations.codegen`` (or ``--update``) writes the modules; ``--check`` regenerates in
memory, prints a unified diff and exits 1 when a committed file is stale; ``--out DIR`` writes
elsewhere.  Output is a pure function of the derivation sources and the SymPy version.
"""
from __future__ import annotations

import argparse
import difflib
import hashlib
import sys
from pathlib import Path

import sympy as sp

from .emit import BLOCK, render_kernel

PACKAGE = Path(__file__).resolve().parent.parent
GENERATED = PACKAGE / "generated"


def modules() -> dict[str, tuple]:
    """Generated module name -> kernel factories, in output order."""
    from ..derivations import axis_angle, euler, quaternion, so3

    return {
        "so3": so3.KERNELS,
        "euler": euler.KERNELS,
        "axis_angle": axis_angle.KERNELS,
        "quaternion": quaternion.KERNELS,
    }


def source_hash() -> str:
    """sha256 over the derivation and generator sources (sorted by path, newline-normalised)."""
    h = hashlib.sha256()
    for folder in ("derivations", "codegen"):
        for path in sorted((PACKAGE / folder).glob("*.py")):
            h.update(f"{folder}/{path.name}\n".encode())
            h.update(path.read_text(encoding="utf-8").replace("\r\n", "\n").encode())
    return h.hexdigest()


def render_module(name: str, factories) -> str:
    kernels = [f() for f in factories]
    header = [
        "# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).",
        f"# Derived in rotations/derivations/{name}.py; printed by rotations/codegen/emit.py.",
        f"# SymPy {sp.__version__}; sha256 of derivations/*.py + codegen/*.py: {source_hash()}",
        f'"""Generated kernels: {", ".join(k.name for k in kernels)}."""',
        "import math",
        "",
        "import numpy as np",
        "",
        "from .._jit import jit",
        "",
        f"BLOCK = {BLOCK}",
    ]
    body = "\n\n\n".join(render_kernel(k) for k in kernels)
    return "\n".join(header) + "\n\n\n" + body


def generate() -> dict[str, str]:
    """File name -> text of every generated module."""
    files = {name + ".py": render_module(name, f) for name, f in modules().items()}
    files["__init__.py"] = (
        "# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).\n"
        '"""Kernels printed from rotations.derivations; see rotations.codegen."""\n'
    )
    return files


def check(directory: Path = GENERATED) -> list[str]:
    """Unified diffs between what the derivations generate and what is on disk (empty: up to date)."""
    diffs = []
    for fname, text in sorted(generate().items()):
        path = directory / fname
        old = path.read_text(encoding="utf-8") if path.exists() else ""
        if old != text:
            diffs.append(
                "".join(difflib.unified_diff(old.splitlines(True), text.splitlines(True), f"a/{path.name}", f"b/{path.name} (regenerated)"))
            )
    return diffs


def write(directory: Path = GENERATED) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for fname, text in sorted(generate().items()):
        path = directory / fname
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8", newline="\n")
            written.append(path)
    return written


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rotations.codegen", description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="exit 1 (printing a diff) if generated files are stale")
    mode.add_argument("--update", action="store_true", help="write the generated files (the default)")
    parser.add_argument("--out", type=Path, default=GENERATED, help="directory to write or check (default: rotations/generated)")
    args = parser.parse_args(argv)
    if args.check:
        diffs = check(args.out)
        for d in diffs:
            sys.stdout.write(d)
        if diffs:
            print(f"\nrotations.codegen --check: {len(diffs)} generated file(s) are stale; run `make regen`.", file=sys.stderr)
            return 1
        print("rotations.codegen --check: generated files are up to date.")
        return 0
    for path in write(args.out):
        print(f"wrote {path}")
    return 0
