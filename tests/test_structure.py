"""The package's import graph: no cycle, at module level or inside a function, and nothing inside the
package imports from its ``__init__`` (which only re-exports, lazily: ``import rotations`` loads none
of the kernels).

Every ``import`` and ``from ... import`` statement of every module of ``rotations/`` (generated modules
included) is read with :mod:`ast`, wherever it stands, and resolved to the package's modules.
"""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "rotations"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _imports(name: str, path: Path, modules: dict[str, Path]) -> list[tuple[str, str]]:
    """``(imported module, the name taken from it or "")`` for every import statement of the module."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out += [(a.name, "") for a in node.names if a.name.split(".")[0] == "rotations"]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                target = f"{base}.{node.module}" if node.module else base
            elif node.module and node.module.split(".")[0] == "rotations":
                target = node.module
            else:
                continue
            for a in node.names:
                sub = f"{target}.{a.name}"
                out.append((sub, "") if sub in modules else (target, a.name))
    return out


def _graph() -> dict[str, set[str]]:
    modules = _modules()
    return {name: {m for m, _ in _imports(name, path, modules) if m in modules and m != name} for name, path in modules.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str]:
    """One cycle of ``graph`` as a path of module names, or []."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str]:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return []

    for n in sorted(graph):
        if n not in state and (found := visit(n)):
            return found
    return []


def test_the_import_graph_has_no_cycle():
    cycle = _cycle(_graph())
    assert not cycle, " -> ".join(cycle)


def test_the_cycle_finder_finds_one():
    """The check above can fail: a graph with a function-level import back has a cycle."""
    graph = _graph()
    graph["rotations.spec"] = graph["rotations.spec"] | {"rotations.generated.so3"}
    assert _cycle(graph)[0] in ("rotations.spec", "rotations.generated.so3")


def test_nothing_inside_the_package_imports_from_its_init():
    modules = _modules()
    offenders = [
        f"{name}: {what or 'import rotations'}"
        for name, path in modules.items()
        if name != "rotations"
        for target, what in _imports(name, path, modules)
        if target == "rotations"
    ]
    assert not offenders, offenders


def test_import_rotations_loads_no_kernel_and_no_numba():
    """``import rotations`` is re-exports only: the generated modules, numba and SymPy load on the
    first use of a name (and ``python -m rotations.codegen`` runs where the generated files do not)."""
    code = (
        "import sys, rotations\n"
        "heavy = [m for m in ('numba', 'sympy', 'rotations.generated', 'rotations.functions', 'rotations._api') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
        "assert callable(rotations.exp_map) and 'rotations.functions' in sys.modules\n"
        "rotations.Rotation  # the docstrings are rendered from generated.SIGNATURES: no kernel module loads for them\n"
        "loaded = sorted(m for m in sys.modules if m.startswith('rotations.generated.'))\n"
        "assert loaded == ['rotations.generated.so3'], loaded  # the screens' rotation residual\n"
        "assert rotations.exp_map.__module__ == 'rotations' and 'exp_map' in dir(rotations)\n"
        "assert rotations.generated.MODULES and rotations.accuracy.families\n"
        "try:\n    rotations.no_such_name\nexcept AttributeError as e:\n    assert 'no_such_name' in str(e)\n"
        "else:\n    raise SystemExit('no AttributeError')\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=PACKAGE.parent)
