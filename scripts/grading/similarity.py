"""How much of a student's function is the package's printed source: normalised token n-grams.

Each function is parsed, its docstring dropped and printed back by ``ast.unparse`` (comments and
layout gone), then tokenised with every identifier replaced by ``_`` except attribute names
(``math.sin`` stays ``_ . sin``), keywords and numbers: renaming variables does not hide a pasted
kernel. A function's score against a reference function is the share of its ``N``-grams that occur
in the reference (containment); a question is flagged when any function it uses (the functions the
tests call and those they call in turn, as far as the notebook defines them) has at least
``MIN_GRAMS`` n-grams and scores ``THRESHOLD`` or more against some function of
``rotations/generated``.
"""
from __future__ import annotations

import ast
import hashlib
import io
import json
import keyword
import os
import tokenize
from pathlib import Path

N = 8
THRESHOLD = 0.6
MIN_GRAMS = 30


def strip_magics(source: str) -> str:
    return "\n".join("pass" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines())


def _grams(fn: ast.FunctionDef) -> frozenset:
    body = fn.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:] or [ast.Pass()]
    clone = ast.FunctionDef(name="f", args=fn.args, body=body, decorator_list=[], returns=None,
                            type_comment=None, lineno=1, col_offset=0)
    try:
        text = ast.unparse(clone)
    except Exception:
        return frozenset()
    toks, prev = [], None
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type in (tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT, tokenize.COMMENT,
                            tokenize.ENDMARKER):
                continue
            if tok.type == tokenize.NAME and not keyword.iskeyword(tok.string) and prev != ".":
                toks.append("_")
            elif tok.type == tokenize.STRING:
                toks.append("S")
            else:
                toks.append(tok.string)
            prev = tok.string
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return frozenset()
    return frozenset(tuple(toks[i:i + N]) for i in range(len(toks) - N + 1))


def _functions(source: str) -> dict[str, ast.FunctionDef]:
    try:
        trees = [ast.parse(source)]
    except SyntaxError:
        trees = []
        for chunk in source.split("\n\n"):
            try:
                trees.append(ast.parse(chunk))
            except SyntaxError:
                continue
    out = {}
    for tree in trees:
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                out.setdefault(node.name, node)
    return out


def reference_kernels(folder: Path) -> list[tuple[str, frozenset]]:
    """(label, n-grams) of every function in the package's generated modules."""
    out = []
    for path in sorted(folder.glob("*.py")):
        for name, fn in _functions(path.read_text()).items():
            grams = _grams(fn)
            if len(grams) >= MIN_GRAMS:
                out.append((f"{path.name}:{name}", grams))
    return out


def cached_kernels(folder: Path) -> list[tuple[str, frozenset]]:
    """``reference_kernels``, kept in the grader's cache (JSON, keyed by the sources' hash and this file's)."""
    digest = hashlib.sha256(Path(__file__).read_bytes())
    for path in sorted(folder.glob("*.py")):
        digest.update(path.name.encode() + path.read_bytes())
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "rotations-grading"
    path = cache / f"kernels-{digest.hexdigest()[:24]}.json"
    try:
        return [(label, frozenset(map(tuple, grams))) for label, grams in json.loads(path.read_text())]
    except (OSError, ValueError, TypeError):
        pass
    kernels = reference_kernels(folder)
    try:
        cache.mkdir(parents=True, exist_ok=True, mode=0o700)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps([(label, sorted(grams)) for label, grams in kernels]))
        tmp.replace(path)
    except OSError:
        pass
    return kernels


def scores(source: str, entry: list[str], kernels) -> list[tuple[str, float, str]]:
    """(student function, best containment, reference label) for each function the entries reach."""
    defs = _functions(source)
    seen, todo = [], [n for n in entry if n in defs]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.append(name)
        for node in ast.walk(defs[name]):
            if isinstance(node, ast.Name) and node.id in defs and node.id not in seen:
                todo.append(node.id)
    out = []
    for name in seen:
        grams = _grams(defs[name])
        if len(grams) < MIN_GRAMS:
            continue
        best, label = 0.0, ""
        for ref, ref_grams in kernels:
            c = len(grams & ref_grams) / len(grams)
            if c > best:
                best, label = c, ref
        out.append((name, best, label))
    return out


def flag(source: str, entry: list[str], kernels, threshold: float = THRESHOLD) -> str | None:
    """A note when a function the question uses is the package's source; None otherwise."""
    hits = [(c, name, label) for name, c, label in scores(source, entry, kernels) if c >= threshold]
    if not hits:
        return None
    c, name, label = max(hits)
    return f"{name} is {c:.0%} the package's printed {label} (threshold {threshold:.0%})"
