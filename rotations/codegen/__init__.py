"""Generate ``rotations/generated/*.py`` from ``rotations/derivations``.

``python -m rotations.codegen`` (or ``--update``) writes the modules; ``--check`` regenerates in
memory, prints a unified diff and exits 1 when a committed file is stale; ``--check --quick`` reads
the hashes each header records instead (its sources', and its own text's) and exits 1 when a source
changed since the file was printed or the file was edited: a second, where regenerating takes
twenty (``make check`` runs it; ``make test`` regenerates).  ``--out DIR`` writes elsewhere.
Output is a pure function of the derivation sources and the SymPy version.
"""
from __future__ import annotations

import argparse
import ast
import difflib
import hashlib
import sys
from collections.abc import Callable
from pathlib import Path

import sympy as sp

from ..derivations.kernel import Kernel
from ..spec import IsRotation
from .emit import BLOCK, SUM_BLOCK, render_kernel

PACKAGE = Path(__file__).resolve().parent.parent
GENERATED = PACKAGE / "generated"


def modules() -> dict[str, tuple[Callable[[], Kernel], ...]]:
    """The registry: generated module name -> its derivation module's ``KERNELS`` (factories
    decorated with :func:`~rotations.derivations.kernel.kernel_factory`), in output order.

    A kernel is registered by listing its factory in its derivation module's ``KERNELS``; a new
    derivation module is registered by one line here.  Everything downstream (the generated module,
    its ``SIGNATURES``, ``rotations.generated.MODULES``, the API's runners, conftest's checks)
    follows from this table."""
    from ..derivations import axis_angle, euler, euler_seq, jacobians, ops, quaternion, se3, so3

    return {
        "so3": so3.KERNELS,
        "euler": euler.KERNELS,
        "euler_seq": euler_seq.KERNELS,
        "axis_angle": axis_angle.KERNELS,
        "quaternion": quaternion.KERNELS,
        "ops": ops.KERNELS,
        "jacobians": jacobians.KERNELS,
        "se3": se3.KERNELS,
    }


def find(name: str) -> tuple[str, Kernel]:
    """``(generated module, kernel)`` for the kernel called ``name`` (``KeyError`` if none): the one
    lookup the benchmark and the tests use (every factory builds its kernel once per process)."""
    for module, factories in modules().items():
        for factory in factories:
            kernel = factory()
            if kernel.name == name:
                return module, kernel
    raise KeyError(name)


def _imported_sources(path: Path) -> set[Path]:
    """The package's own modules that ``path`` imports, transitively (``from .x``, ``from ..x``,
    ``from . import x``, also inside functions; what a package's ``__init__`` re-exports is not followed,
    nor anything under ``generated/``)."""
    seen: set[Path] = set()
    todo = [path]
    while todo:
        here = todo.pop()
        if here in seen or not here.exists():
            continue
        seen.add(here)
        for node in ast.walk(ast.parse(here.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.ImportFrom) or node.level == 0:
                continue
            base = here.parent
            for _ in range(node.level - 1):
                base = base.parent
            parts = node.module.split(".") if node.module else []
            targets = [base.joinpath(*parts)] if parts else [base / alias.name for alias in node.names]
            if parts:  # from .x import a: a may be a module of package x too
                targets += [base.joinpath(*parts, alias.name) for alias in node.names]
            for t in targets:
                # the generated files are the output, not a source (spec.py imports so3's residual)
                todo += [c for c in (t.with_suffix(".py"), t / "__init__.py") if c.exists() and c.is_relative_to(PACKAGE) and not c.is_relative_to(GENERATED)]
    return seen


def _hashed_sources(module: str, body: str | None = None) -> list[tuple[str, Path]]:
    """What generated ``module`` is printed from: the generator, the derivation module and the package's
    modules it imports (spec.py among them: the generated single paths call its compiled screen),
    ``_trig.py`` where a kernel of the module takes a sine (they inline it), and so3's sources where the
    module calls so3's compiled rotation residual.  numba's on-disk cache of a function is invalidated
    only by its own file: the new hash in the header then recompiles what embeds a changed screen or sine."""
    derivations = {PACKAGE / "derivations" / f"{module}.py"}
    if body is None:  # the printed screen of an IsRotation input calls so3's residual
        uses_residual = any(isinstance(r, IsRotation) for f in modules()[module] for i in _build(f).inputs for r in i.rules)
    else:
        uses_residual = "rotation_residual_scalar_jit(" in body
    if module != "so3" and uses_residual:
        derivations.add(PACKAGE / "derivations" / "so3.py")
    files = set(sorted((PACKAGE / "codegen").glob("*.py"))) | {PACKAGE / "spec.py", PACKAGE / "_trig.py"}
    for d in derivations:
        files |= _imported_sources(d)
    return sorted(((p.relative_to(PACKAGE).as_posix(), p) for p in files), key=lambda item: item[0])


def source_hash(module: str, body: str | None = None) -> str:
    """sha256 over :func:`_hashed_sources` of generated ``module`` (sorted by path, newline-normalised);
    ``body``: its printed kernels, where the caller has them."""
    h = hashlib.sha256()
    for name, path in _hashed_sources(module, body):
        h.update(f"{name}\n".encode())
        h.update(path.read_text(encoding="utf-8").replace("\r\n", "\n").encode())
    return h.hexdigest()


def _signatures(kernels: list[Kernel]) -> list[str]:
    """``SIGNATURES``: each kernel's argument records (its inputs without the symbols), for rotations._api."""
    lines = ["#: Each kernel's inputs (name, trailing shape, rules) and outputs, from its Kernel spec; read by rotations._api.", "SIGNATURES = {"]
    for k in kernels:
        outputs = tuple((name, shape) for name, shape, _ in k.outputs)
        lines.append(f"    {k.name!r}: Signature(inputs={tuple(i.arg() for i in k.inputs)!r}, outputs={outputs!r}),")
    return lines + ["}"]


def _build(factory: Callable[[], Kernel]) -> Kernel:
    """The factory's kernel, refused unless its ``derivation`` names the factory (what
    :func:`~rotations.derivations.kernel.kernel_factory` fills in)."""
    kernel = factory()
    where = f"{factory.__module__}.{factory.__qualname__}"
    if kernel.derivation != where:
        raise ValueError(f"kernel {kernel.name}: derivation is {kernel.derivation!r}, not {where!r}; decorate {where} with @kernel_factory")
    return kernel


#: The header line recording the sha256 of the file's text without that line (``--check --quick``).
TEXT_HASH = "# sha256 of this file without this line: "
#: The header line recording the SymPy version and the sha256 of the module's sources.
SOURCES_HASH = "sha256 of its sources (its derivation and what that imports, codegen/*.py, spec.py, _trig.py): "


def _text_hash(lines: list[str]) -> str:
    return hashlib.sha256("\n".join(lines).encode("utf-8")).hexdigest()


def render_module(name: str, factories: tuple[Callable[[], Kernel], ...]) -> str:
    kernels = [_build(f) for f in factories]
    rules = sorted({type(r).__name__ for k in kernels for i in k.inputs for r in i.rules})
    screens = sorted({"screen_one" if i.shape else "screen_value" for k in kernels for i in k.inputs})
    body = "\n\n\n".join(render_kernel(k) for k in kernels)
    header = [
        "# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).",
        f"# Derived in rotations/derivations/{name}.py; printed by rotations/codegen/emit.py.",
        f"# SymPy {sp.__version__}; {SOURCES_HASH}{source_hash(name, body)}",
        f'"""Generated kernels: {", ".join(k.name for k in kernels)}."""',
        "import math",
        "",
        "import numpy as np",
        "",
        *(["from .. import _trig"] if "_trig." in body else []),
        "from .._jit import jit",
        f"from ..spec import ATOL, Arg, {', '.join(rules)}, Signature, {', '.join(screens)}",
        # the rotation screen's residual: so3's own kernel, compiled (spec.IsRotation.printed)
        *(["from .so3 import rotation_residual_scalar_jit"] if name != "so3" and "rotation_residual_scalar_jit(" in body else []),
        "",
        f"BLOCK = {BLOCK}",
        *([f"SUM_BLOCK = {SUM_BLOCK}"] if any(k.summed for k in kernels) else []),
    ]
    lines = ("\n".join(header) + "\n\n\n" + body + "\n\n" + "\n".join(_signatures(kernels)) + "\n").split("\n")
    return "\n".join([*lines[:3], TEXT_HASH + _text_hash(lines), *lines[3:]])


def _init_text(names: list[str]) -> str:
    return (
        "# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).\n"
        '"""Kernels printed from rotations.derivations; see rotations.codegen."""\n'
        f"from . import {', '.join(sorted(names))}\n\n"
        "#: Every generated module, in the registry's order (rotations._api builds the public functions from their SIGNATURES).\n"
        f"MODULES = ({', '.join(names)},)\n"
    )


def generate() -> dict[str, str]:
    """File name -> text of every generated module."""
    registry = modules()
    files = {name + ".py": render_module(name, f) for name, f in registry.items()}
    files["__init__.py"] = _init_text(list(registry))
    return files


def quick_check(directory: Path = GENERATED) -> list[str]:
    """Why each generated file is stale, read from the hashes its header records (empty: up to date).

    A file is current when its text hashes to what its header records (no hand edit) and its
    sources, the SymPy version included, hash to what they hashed to when it was printed: the
    printing is a pure function of them (``make test`` proves it, regenerating and comparing)."""
    names = list(modules())
    problems = []
    init = directory / "__init__.py"
    if not init.exists() or init.read_text(encoding="utf-8") != _init_text(names):
        problems.append("__init__.py: missing, or not the registry's module list")
    for name in names:
        path = directory / f"{name}.py"
        if not path.exists():
            problems.append(f"{name}.py: missing")
            continue
        lines = path.read_text(encoding="utf-8").split("\n")
        if len(lines) < 4 or not lines[3].startswith(TEXT_HASH) or not lines[2].startswith("# SymPy "):
            problems.append(f"{name}.py: no header hashes (printed by an older generator)")
            continue
        rest = lines[:3] + lines[4:]
        if lines[3].removeprefix(TEXT_HASH) != _text_hash(rest):
            problems.append(f"{name}.py: edited since it was printed (its text does not hash to its header's)")
        elif lines[2] != f"# SymPy {sp.__version__}; {SOURCES_HASH}{source_hash(name, chr(10).join(rest))}":
            problems.append(f"{name}.py: its sources or the SymPy version changed since it was printed")
    return problems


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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rotations.codegen", description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="exit 1 (printing a diff) if generated files are stale")
    mode.add_argument("--update", action="store_true", help="write the generated files (the default)")
    parser.add_argument("--quick", action="store_true", help="with --check: read the headers' hashes instead of regenerating")
    parser.add_argument("--out", type=Path, default=GENERATED, help="directory to write or check (default: rotations/generated)")
    args = parser.parse_args(argv)
    if args.quick and not args.check:
        parser.error("--quick goes with --check")
    if args.check and args.quick:
        problems = quick_check(args.out)
        for p in problems:
            print(p, file=sys.stderr)
        if problems:
            print(f"\nrotations.codegen --check --quick: {len(problems)} generated file(s) are stale; run `make regen`.", file=sys.stderr)
            return 1
        print("rotations.codegen --check --quick: generated files are up to date (by their headers' hashes).")
        return 0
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
