"""Print a :class:`~rotations.derivations.kernel.Kernel` as three Python functions.

* ``name_scalar(*floats)`` — the single-input path: the expressions printed for :mod:`math`, with
  plain ``if`` for branches, returning one tuple of floats per output.
* ``name_single(inputs..., atol, outputs...)`` — for one input per argument (an array of the
  argument's shape, a float for shape ``()``): the inputs' rules' printed predicates
  (:meth:`rotations.spec.Rule.printed`, as the batch path screens a row), then ``name_scalar``
  compiled (``name_scalar_jit``), its floats stored into outputs of
  their own shapes.  The public functions' single call is this one compiled call; it returns
  False (outputs untouched) where a rule refuses or would transform an input, and the caller then
  takes the raising path.
* ``name(inputs..., outputs...)`` — the batch path, compiled by numba: arguments are C-contiguous
  float64 arrays of shape ``(n, k)``, outputs are written in place.  It runs the *same printed
  lines* row by row, with three changes that let the compiler vectorise it:

  - a branch evaluates both sides on guarded arguments and selects (``a if c else b``), so the
    loop body has no control flow;
  - every call into libm (``atan2``, ``asin``, ...) is hoisted into a loop of its own.  A row's
    work is split into *phases* at those calls and each phase runs over a block of
    :data:`BLOCK` rows, handing values to the next phase through small scratch arrays.  The
    arithmetic phases then vectorise, and the calls no longer force every live value out of
    registers.  Sine, cosine and arctangent are :mod:`rotations._trig`'s (plain arithmetic,
    printed ``_trig.sin``, ``_trig.cos``, ``_trig.atan``, ``_trig.atan2`` on the single-input
    path): their phase computes one ``_trig.sincos_reduced`` per sine or cosine argument and one
    ``_trig.atan2_reduced`` per arctangent, which vectorise; a loop after it lists the rows whose
    arguments are outside their range (beyond ``_trig.LIMIT``, outside ``_trig.atan2_in_range``),
    and a last loop redoes those with libm;
  - in a phased kernel, ``(n, k)`` inputs and outputs are copied to and from ``(k, BLOCK)``
    scratch columns, because loops that stride through interleaved rows do not vectorise.

All are printed from one walk of the kernel's steps (:func:`_walk`, after the same ``cse``), into
a small line IR (:class:`Body`: :class:`Line` and, per branch or pivot, :class:`Case`); the batch
path's lines are the scalar path's lines re-arranged (renamed, parsed back with :mod:`ast`, never
re-derived), so both paths round identically on the side of a branch that is taken.
"""
from __future__ import annotations

import ast
import math
import re
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple

import sympy as sp
from sympy.printing.precedence import precedence
from sympy.printing.pycode import PythonCodePrinter

from ..derivations.kernel import Branch, Kernel, Let, Pivot

#: Rows per block of a phased batch kernel: its scratch arrays (the block's input and output
#: columns, and the values that cross from one phase to the next) stay in L1/L2 between the phases.
BLOCK = 512
#: Extra elements at the end of each row of a ``(k, BLOCK)`` scratch array (printed
#: ``np.empty((k, BLOCK + COLUMN_PAD))``).  Unpadded, the columns lie exactly 4 KiB apart, so
#: element ``j`` of every column falls in the same set of an 8-way L1 cache: a kernel with more
#: than eight input or output columns (a pair of matrices has 18) evicted its own block on every
#: row.  Measured on one AMD EPYC (Zen 3) core, 4096 rows in cache: angle_between 104-156 -> 82 ns
#: a row, quat_multiply 12.4 -> 10.
COLUMN_PAD = 8
#: The values that cross from one phase to the next are the rows of one ``(k, BLOCK + COLUMN_PAD)``
#: array per type (float, bool, int), not an array each: the compiler cannot tell separate
#: arrays apart, so it checks at run time that no two overlap before it vectorises a loop, and
#: past about 16 arrays in one loop it gives up and runs the loop one row at a time.  Rows of one
#: array lie at known distances.  Measured on one Xeon core (AVX-512), 4096 rows in cache:
#: angle_between (52 crossing values) 60 -> 32 ns a row, outputs bit-identical; kernels with a
#: dozen or fewer crossing values unchanged.
CROSSING = {"float": "cross_b", "bool": "cross_bool_b", "int": "cross_int_b"}
#: Kernels of at least this many printed lines walk blocks of columns even without a libm call:
#: the compiler vectorises their one loop over unit-stride columns, not over interleaved rows.
#: Measured at 10^6 rows, one thread: quat_multiply (388 lines) 34 -> 20 ms, matrix_to_quat (367)
#: 43 -> 29, quat_to_matrix (91) 29 -> 23, the composition (98) 20 -> 12, apply (66) 22 -> 11;
#: hat (9 lines) 13 -> 21, where the copies cost more than the arithmetic they let vectorise.
COLUMN_LINES = 32
#: Rows a summed kernel's ``<name>_sums`` adds in registers per partial sum (:func:`render_sums`):
#: each partial takes at most SUM_BLOCK - 1 roundings, and the caller adds the partials with
#: NumPy's pairwise sum, so the whole sum's error bound grows like SUM_BLOCK + log2(n / SUM_BLOCK)
#: roundings (NumPy's pairwise sum of the terms themselves: about 16 + log2(n)).  Measured on one
#: Xeon core at 10^6 rows, the unweighted mean's sum: 11.4 ms (terms written, then summed) -> 4.5.
SUM_BLOCK = 64
INDENT = "    "


class _ScalarPrinter(PythonCodePrinter):  # type: ignore[misc]  # SymPy is untyped
    """Python's printer with ``a/b`` for reciprocals (one rounding), exact rationals, float
    spelling of integers beyond 2, and squares as products."""

    def _print_Pow(self, expr: Any, rational: bool = False) -> str:
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 200)}"
        if expr.exp == 2:
            # x*x is correctly rounded; Python's x**2 calls libm's pow, which is not always
            # (glibc: < 0.52 ulp), and the compiled batch path computes x*x.
            base = self.parenthesize(expr.base, precedence(expr), strict=True)
            return f"{base}*{base}"
        return str(super()._print_Pow(expr, rational=rational))

    def _print_sin(self, expr: Any) -> str:
        return f"_trig.sin({self._print(expr.args[0])})"

    def _print_cos(self, expr: Any) -> str:
        return f"_trig.cos({self._print(expr.args[0])})"

    def _print_atan(self, expr: Any) -> str:
        return f"_trig.atan({self._print(expr.args[0])})"

    def _print_atan2(self, expr: Any) -> str:
        return f"_trig.atan2({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_fma(self, expr: Any) -> str:
        return f"_trig.fma({', '.join(self._print(a) for a in expr.args)})"

    def _print_Rational(self, expr: Any) -> str:
        return f"{expr.p}/{expr.q}" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr: Any) -> str:
        return f"{int(expr)}.0" if abs(int(expr)) > 2 else str(int(expr))


_SCA = _ScalarPrinter({"fully_qualified_modules": True, "standard": "python3"})


def _sca(expr: Any) -> str:
    return str(_SCA.doprint(expr))


class _Names:
    """Deterministic temporaries: one counter per kernel, so output never depends on hashing."""

    def __init__(self) -> None:
        self.count = 0

    def __iter__(self) -> _Names:
        return self

    def __next__(self) -> Any:
        self.count += 1
        return sp.Symbol(f"_{self.count}")


def _cse(exprs: Iterable[Any], names: _Names) -> tuple[list[tuple[Any, Any]], list[Any]]:
    """Canonical cse, except that reciprocals stay inline: ``a/b`` rounds once, ``a*(1/b)`` twice."""
    replacements, reduced = sp.cse(list(exprs), symbols=names, optimizations=None, order="canonical")
    inline: dict[Any, Any] = {}
    kept = []
    for sym, e in replacements:
        e = e.xreplace(inline)
        if isinstance(e, sp.Pow) and e.exp == -1:
            inline[sym] = e
        else:
            kept.append((sym, e))
    return kept, [sp.sympify(r).xreplace(inline) for r in reduced]


# --- The line IR -----------------------------------------------------------------------------------
# One walk of a kernel's steps (_walk) prints every expression once, into a Body: straight-line
# Lines, and a Case for each branch or pivot, whose arms keep their lines printed for the Case's
# own targets.  The scalar path prints a Case as if/elif/else; the batch and summed paths flatten
# it into selects (_flatten), renaming each arm's targets and guarded symbols in the printed text,
# so that every path rounds what the same walk printed.

#: What a line binds: "float", "bool" (a branch condition), "int" (a pivot index), "call" (a
#: hoisted libm call, batch path) or "store" (an output element, batch and summed paths).
Kind = Literal["float", "bool", "int", "call", "store"]


@dataclass(frozen=True)
class Line:
    """``target = source``: one printed statement."""

    target: str
    source: str
    kind: Kind = "float"


@dataclass(frozen=True)
class Guard:
    """A symbol that an arm reads, and the safe value it reads instead where the arm is not taken
    (:attr:`~rotations.derivations.kernel.Branch.guard_then`); ``stand_in`` names the guarded value."""

    symbol: str
    stand_in: str
    safe: str


@dataclass(frozen=True)
class Arm:
    """One side of a branch or option of a pivot: its lines bind the Case's targets; flattened,
    they bind ``target + suffix`` and read each guard's stand-in."""

    suffix: str
    lines: tuple[Line, ...]
    guards: tuple[Guard, ...] = ()


@dataclass(frozen=True)
class Case:
    """A branch or a pivot: ``targets`` take the values of the first arm whose test holds.

    A branch has ``cond`` (named ``selector``, printed inline by the scalar path) and two arms; a
    pivot has ``head`` (its keys, then ``selector``, the index of the first largest) and an arm
    per option, selected by ``selector == j``."""

    targets: tuple[str, ...]
    selector: str
    arms: tuple[Arm, ...]
    head: tuple[Line, ...] = ()
    cond: Line | None = None

    def test(self, j: int, *, inline: bool) -> str:
        """What selects arm ``j`` (all but the last; a branch has one): the condition or the index test."""
        if self.cond is not None:
            return self.cond.source if inline else self.selector
        return f"{self.selector} == {j}"


@dataclass(frozen=True)
class Body:
    """A kernel printed once: its steps, then the outputs' temporaries, and each output element."""

    steps: tuple[Line | Case, ...]
    results: tuple[str, ...]


def _bindings(targets: Iterable[object], exprs: Iterable[Any], names: _Names) -> list[Line]:
    """``targets = exprs`` under one cse, temporaries first."""
    reps, reduced = _cse(exprs, names)
    return [Line(str(sym), _sca(e)) for sym, e in reps] + [Line(str(t), _sca(e)) for t, e in zip(targets, reduced)]


def _groups(steps: Iterable[Let | Branch | Pivot]) -> Iterator[list[Let] | Branch | Pivot]:
    """Each Let is printed under its own cse: a shared cse would hoist a subexpression above the
    Let that binds one of its symbols."""
    for step in steps:
        yield [step] if isinstance(step, Let) else step


def _first_max(keys: list[str]) -> str:
    """Index of the first largest of ``keys`` (``tuple.index(max(...))``) as a select chain."""
    choice = str(len(keys) - 1)
    for j in range(len(keys) - 2, -1, -1):
        test = " and ".join(f"{keys[j]} >= {other}" for other in keys[j + 1 :])
        choice = f"{j} if {test} else {choice}"
    return choice


def _output_exprs(kernel: Kernel) -> list[Any]:
    return [e for _name, _shape, elems in kernel.outputs for e in elems]


def _walk(kernel: Kernel) -> Body:
    """The one walk of ``kernel``'s steps: every expression printed once, in order, under one
    counter of temporaries (branches and pivots numbered ``_c{n}``, ``_k{n}`` in the same count)."""
    names = _Names()
    steps: list[Line | Case] = []
    n = 0
    for group in _groups(kernel.steps):
        if isinstance(group, list):
            steps += _bindings([s.target for s in group], [s.expr for s in group], names)
        elif isinstance(group, Branch):
            n += 1
            sides = []
            for suffix, side, guards, mark in (("_then", group.then, group.guard_then, "_t"), ("_else", group.otherwise, group.guard_else, "_e")):
                lines = tuple(_bindings(group.targets, side, names))
                sides.append(Arm(suffix, lines, tuple(Guard(str(g), f"{g}{mark}", _sca(safe)) for g, safe in guards)))
            cond = Line(f"_c{n}", _sca(group.cond), "bool")
            steps.append(Case(tuple(map(str, group.targets)), cond.target, tuple(sides), cond=cond))
        elif isinstance(group, Pivot):
            n += 1
            k = f"_k{n}"
            keys = [f"{k}_{j}" for j in range(len(group.keys))]
            head = [Line(key, _sca(e)) for key, e in zip(keys, group.keys)] + [Line(k, _first_max(keys), "int")]
            arms = tuple(Arm(f"_o{j}", tuple(_bindings(group.targets, option, names))) for j, option in enumerate(group.options))
            steps.append(Case(tuple(map(str, group.targets)), k, arms, head=tuple(head)))
        else:  # pragma: no cover - the spec types are closed
            raise TypeError(group)
    exprs = _output_exprs(kernel)
    pairs = _bindings(range(len(exprs)), exprs, names)
    cut = len(pairs) - len(exprs)
    return Body(tuple(steps + pairs[:cut]), tuple(line.source for line in pairs[cut:]))


#: A name in printed source, not an attribute (``_trig.sin``) nor part of a number (``1e5``).
_IDENT = re.compile(r"(?<![\w.])[A-Za-z_][A-Za-z_0-9]*")


def _renamed(line: Line, targets: tuple[str, ...], arm: Arm) -> Line:
    """``line`` of ``arm`` as the flattened batch path binds it: its own names for the targets, and
    the guards' stand-ins for the guarded symbols."""
    target = line.target + arm.suffix if line.target in targets else line.target
    if not arm.guards:
        return Line(target, line.source, line.kind)
    stand_in = {g.symbol: g.stand_in for g in arm.guards}
    return Line(target, _IDENT.sub(lambda m: stand_in.get(m.group(0), m.group(0)), line.source), line.kind)


def _flatten(steps: Iterable[Line | Case]) -> list[Line]:
    """Straight-line code: each Case's arms all evaluated (guarded) and their values selected."""
    out: list[Line] = []
    for step in steps:
        if isinstance(step, Line):
            out.append(step)
            continue
        out += step.head
        if step.cond is not None:  # a branch: arm 0 where cond holds; each reads its guards' stand-ins
            then, other = step.arms
            out.append(step.cond)
            out += [Line(g.stand_in, f"{g.symbol} if {step.selector} else {g.safe}") for g in then.guards]
            out += [Line(g.stand_in, f"{g.safe} if {step.selector} else {g.symbol}") for g in other.guards]
        for arm in step.arms:
            out += [_renamed(line, step.targets, arm) for line in arm.lines]
        for t in step.targets:
            choice = t + step.arms[-1].suffix
            for j in range(len(step.arms) - 2, -1, -1):
                choice = f"{t}{step.arms[j].suffix} if {step.test(j, inline=False)} else {choice}"
            out.append(Line(t, choice))
    return out


def _scalar_lines(steps: Iterable[Line | Case], ind: str) -> list[str]:
    """The single-input path's statements: a Case as ``if``/``elif``/``else`` over its arms."""
    out: list[str] = []
    for step in steps:
        if isinstance(step, Line):
            out.append(f"{ind}{step.target} = {step.source}")
            continue
        out += [f"{ind}{line.target} = {line.source}" for line in step.head]
        last = len(step.arms) - 1
        for j, arm in enumerate(step.arms):
            out.append(f"{ind}else:" if 0 < j == last else f"{ind}{'elif' if j else 'if'} {step.test(j, inline=True)}:")
            out += [f"{ind}{INDENT}{line.target} = {line.source}" for line in arm.lines]
    return out


# --- The batch path -------------------------------------------------------------------------------
# A kernel's Body flattened, its outputs stored, then every libm call hoisted into a line of its own.

#: Functions that are calls into libm, not single instructions: each runs in a phase of its own.
_LIBM = frozenset({"_trig.sin", "_trig.cos", "_trig.atan", "_trig.atan2", "math.tan", "math.asin", "math.acos", "math.hypot", "math.exp", "math.log"})
_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
#: Names the batch function itself binds; no kernel symbol may use them.
_RESERVED = frozenset({"i", "j", "blk", "col", "lo", "rows", "block", "np", "math", "jit", "BLOCK", "SUM_BLOCK", "ATOL", "atol", "bad", "res",
                       "redo_b", "n_redo", "r_redo", *CROSSING.values()})
_DTYPE = {"bool": "np.bool_", "int": "np.int64"}
#: The single-input path's sine and cosine (rotations._trig): index in sincos_reduced's pair.
_TRIG = {"_trig.sin": 0, "_trig.cos": 1}
#: rotations._trig's functions in arithmetic only: the batch path prints their reduced form and
#: redoes with libm the rows outside its range.
_ARITH = frozenset(_TRIG) | {"_trig.atan", "_trig.atan2"}
#: Indentation inside the loop over a block's rows, and inside the loop over blocks.
_ROW = INDENT * 3
_BLOCK = INDENT * 2


def _arith_call(source: str) -> tuple[str, list[str]] | None:
    """``(function, argument texts)`` of a line that is one call of :data:`_ARITH`, else None."""
    node = ast.parse(source, mode="eval").body
    if isinstance(node, ast.Call) and ast.unparse(node.func) in _ARITH:
        return ast.unparse(node.func), [ast.unparse(a) for a in node.args]
    return None


def _flat_lines(kernel: Kernel, body: Body, dests: list[str]) -> list[Line]:
    """The batch and summed paths' lines: ``body`` flattened, output element ``k`` stored to ``dests[k]``."""
    lines = _flatten(body.steps) + [Line(d, src, "store") for d, src in zip(dests, body.results)]
    targets = [line.target for line in lines]
    if len(set(targets)) != len(targets):  # the phase split keys values by name
        raise ValueError(f"kernel {kernel.name}: a symbol is bound twice")
    return _hoist_calls(lines)


class _Hoist(ast.NodeTransformer):
    """Names every libm call ``_f1, _f2, ...`` (innermost first); a call printed twice runs once.
    ``hoisted``: the calls first named in the line last visited."""

    def __init__(self) -> None:
        self.seen: dict[str, str] = {}  # call text -> its name
        self.hoisted: list[Line] = []

    def visit_Call(self, node: ast.Call) -> ast.expr:
        self.generic_visit(node)
        if ast.unparse(node.func) not in _LIBM:
            return node
        text = ast.unparse(node)
        if text not in self.seen:
            self.seen[text] = f"_f{len(self.seen) + 1}"
            self.hoisted.append(Line(self.seen[text], text, "call"))
        return ast.Name(self.seen[text], ast.Load())


def _hoist_calls(lines: list[Line]) -> list[Line]:
    """Every libm call on a line of its own, before the line that uses it."""
    out: list[Line] = []
    hoist = _Hoist()
    for line in lines:
        hoist.hoisted = []
        body = hoist.visit(ast.parse(line.source, mode="eval")).body
        calls = hoist.hoisted
        if not calls:
            out.append(line)
        elif line.kind == "float" and isinstance(body, ast.Name) and body.id == calls[-1].target:
            out += calls[:-1] + [Line(line.target, calls[-1].source, "call")]  # a line that is one call
        else:
            out += calls + [Line(line.target, ast.unparse(body), line.kind)]
    return out


def _phase_of(lines: list[Line]) -> list[int]:
    """Loop number of every line.  The calls of round ``s`` (those that depend on ``s - 1``
    earlier rounds of calls) form loop ``2s - 1``; arithmetic goes to an even loop, as late as its
    users allow, so that few values have to be handed from one loop to the next."""
    stage: dict[str, int] = {}
    earliest = []
    for line in lines:
        call = line.kind == "call"
        s = max((stage[d] for d in _NAME.findall(line.source) if d in stage), default=0) + call
        if line.kind != "store":
            stage[line.target] = s
        earliest.append(2 * s - call)
    loops = list(earliest)
    latest: dict[str, int] = {}
    for k in range(len(lines) - 1, -1, -1):
        line = lines[k]
        if line.kind != "call":
            loops[k] = max(earliest[k], latest.get(line.target, earliest[k]))
        need = loops[k] - 1 if line.kind == "call" else loops[k]
        for d in set(_NAME.findall(line.source)):
            latest[d] = min(latest.get(d, need), need)
    return loops


def _row_element(name: str, shape: tuple[int, ...], k: int, phased: bool) -> str:
    """Element ``k`` of a row of a batch argument: through its ``(k, BLOCK)`` scratch when phased, for ``(n, k)`` arrays."""
    return f"{name}[i]" if not shape else f"{name}_b[{k}, j]" if phased else f"{name}[i, {k}]"


@dataclass(frozen=True)
class _Layout:
    """Where a batch function's values live: each line's loop, each input symbol's load, and (phased)
    the values that one loop hands to a later one, each in its row of a :data:`CROSSING` array."""

    kernel: Kernel
    lines: list[Line]
    loops: list[int]
    phased: bool  # walks blocks of rows through (k, BLOCK) scratch columns
    loads: dict[str, str]
    home: dict[str, int]  # value -> the loop that computes it
    crossing: list[str]  # values read in a loop after their own, in order of definition
    rows_of: dict[str, list[str]]  # crossing values by type (CROSSING's keys), in order of definition
    slot: dict[str, str]  # crossing value -> its element of a CROSSING array


def _layout(kernel: Kernel, body: Body) -> _Layout:
    outputs = [(name, shape, k) for name, shape, elems in kernel.outputs for k in range(len(elems))]
    lines = _flat_lines(kernel, body, [_row_element(*o, False) for o in outputs])
    loops = _phase_of(lines)
    phased = len(set(loops)) > 1 or len(lines) >= COLUMN_LINES
    if phased:  # the store targets move to the scratch; the phases did not depend on their spelling
        moved = {_row_element(*o, False): _row_element(*o, True) for o in outputs}
        lines = [Line(moved.get(line.target, line.target), line.source, line.kind) for line in lines]
    loads = {str(s): _row_element(a.name, a.shape, k, phased) for a in kernel.inputs for k, s in enumerate(a.symbols)}
    home = {line.target: lp for line, lp in zip(lines, loops) if line.kind != "store"}
    defined_at = {line.target: k for k, line in enumerate(lines)}
    # in order of definition: the printed text must not depend on set (hash) order
    crossing = sorted({d for line, lp in zip(lines, loops) for d in _NAME.findall(line.source) if d in home and home[d] != lp}, key=defined_at.__getitem__)
    kinds = {line.target: line.kind for line in lines}
    rows_of: dict[str, list[str]] = {}  # crossing values by type, in order of definition
    for d in crossing:
        rows_of.setdefault(kinds[d] if kinds[d] in _DTYPE else "float", []).append(d)
    slot = {d: f"{CROSSING[kind]}[{k}, j]" for kind, names in rows_of.items() for k, d in enumerate(names)}
    return _Layout(kernel, lines, loops, phased, loads, home, crossing, rows_of, slot)


def _screen_lines(kernel: Kernel, phased: bool, gathered: set[str], ind: str) -> list[str]:
    """Every row's rules (every input's, the implied ones left out), counted into ``bad``."""
    out, tests = [], []
    for a in kernel.inputs:
        elems = [_row_element(a.name, a.shape, k, phased and a.name in gathered) for k in range(len(a.symbols))]
        for n, rule in enumerate(a.arg().screened):
            stmts, test = rule.printed(elems, f"{a.name}{n}")
            out += [f"{ind}{line}" for line in stmts]
            tests.append(test)
    return out + [f"{ind}bad += not ({' & '.join(tests)})"]


def _copy_loop(pairs: list[tuple[str, int]], copy: Callable[[str], str]) -> list[str]:
    """A loop over the block's rows copying, for each ``(name, k)``, ``k`` columns by ``copy(name)``."""
    out = [f"{_BLOCK}for j in range(block):", f"{_ROW}i = lo + j"]
    for name, k in pairs:
        out += [f"{_ROW}for col in range({k}):", f"{_ROW}{INDENT}" + copy(name)]
    return out


def _loop_head(lay: _Layout, here: set[str], lp: int, stores: bool) -> list[str]:
    """The start of loop ``lp`` over a block's rows: loads of the inputs and the crossing values that
    the names ``here`` read (``i`` only where an ``(n,)`` array or a store needs it)."""
    out = [f"{_BLOCK}for j in range(block):"]
    if any(lay.loads[s].endswith("[i]") for s in lay.loads if s in here) or stores:
        out.append(f"{_ROW}i = lo + j")
    out += [f"{_ROW}{s} = {src}" for s, src in lay.loads.items() if s in here]
    return out + [f"{_ROW}{d} = {lay.slot[d]}" for d in lay.crossing if lay.home[d] != lp and d in here]


class _Redo(NamedTuple):
    """A reduced call's rows outside its range: the argument texts, the in-range test, the libm lines."""

    args: list[str]
    cond: str
    lines: list[str]


def _phase_lines(lay: _Layout, mine: list[Line]) -> tuple[list[str], list[_Redo]]:
    """One loop's statements, and what to redo with libm.  rotations._trig's functions in arithmetic
    (vectorised): one sincos_reduced per sine or cosine argument, atan2_reduced per arctangent."""
    calls = [_arith_call(line.source) if line.kind == "call" else None for line in mine]
    trig: dict[str, list[str | None]] = {}  # argument -> (sine, cosine) targets, first use first
    for line, call in zip(mine, calls):
        if call is not None and call[0] in _TRIG:
            trig.setdefault(call[1][0], [None, None])[_TRIG[call[0]]] = line.target
    v: list[str] = []
    redos: list[_Redo] = []
    printed: set[str] = set()
    for line, call in zip(mine, calls):
        target = line.target
        if call is None:
            v.append(f"{_ROW}{target} = {line.source}")
        elif call[0] in _TRIG:
            arg = call[1][0]
            if arg not in printed:
                printed.add(arg)
                pair = trig[arg]
                if None in pair:
                    v.append(f"{_ROW}{target} = _trig.sincos_reduced({arg})[{_TRIG[call[0]]}]")
                else:
                    v.append(f"{_ROW}{pair[0]}, {pair[1]} = _trig.sincos_reduced({arg})")
                redo = [f"{lay.slot[t]} = math.{fn}({arg})" for t, fn in zip(pair, ("sin", "cos")) if t is not None]
                redos.append(_Redo([arg], f"(abs({arg}) <= _trig.LIMIT)", redo))
        else:  # atan(a) is atan2(a, 1) in arithmetic
            yx = ", ".join(call[1] if call[0] == "_trig.atan2" else [call[1][0], "1.0"])
            v.append(f"{_ROW}{target} = _trig.atan2_reduced({yx})")
            redos.append(_Redo(call[1], f"_trig.atan2_in_range({yx})", [f"{lay.slot[target]} = math.{call[0][6:]}({', '.join(call[1])})"]))
        if call is not None and target not in lay.crossing:  # pragma: no cover - see _phase_of
            raise ValueError(f"kernel {lay.kernel.name}: {call[0]}'s value is used in the loop that computes it")
        if target in lay.crossing:
            v.append(f"{_ROW}{lay.slot[target]} = {target}")
    return v, redos


def _redo_loops(lay: _Layout, lp: int, redos: list[_Redo]) -> list[str]:
    """The rows outside the reduced calls' range listed first, then redone: a loop with the libm
    calls behind a branch had the compiler call libm on every row (it speculates the call)."""
    head = _loop_head(lay, {d for r in redos for a in r.args for d in _NAME.findall(a)}, lp, False)
    v = [f"{_BLOCK}n_redo = 0", *head, f"{_ROW}redo_b[n_redo] = j", f"{_ROW}n_redo += not ({' & '.join(r.cond for r in redos)})"]
    v += [f"{_BLOCK}for r_redo in range(n_redo):", f"{_ROW}j = redo_b[r_redo]", *head[1:]]
    for r in redos:
        v.append(f"{_ROW}if not {r.cond}:")
        v += [f"{_ROW}{INDENT}{line}" for line in r.lines]
    return v


def _batch_function(kernel: Kernel, ins: list[str], screen: bool, body: Body) -> list[str]:
    """The batch function's body.  Without libm calls, and under :data:`COLUMN_LINES` lines, it is
    one loop over the rows.  Otherwise it walks blocks of rows; within a block, the phases run one after another, and the rows of
    ``(n, k)`` inputs and outputs are copied to and from ``(k, BLOCK)`` scratch first and last:
    the compiler vectorises loops over unit-stride columns, not over interleaved rows.

    With ``screen``, every row is also tested against its inputs' rules (:meth:`rotations.spec.Rule.printed`)
    in the same pass: in the one loop, or in a loop over the block's scratch columns right after they
    are gathered (in L1); the function returns the number of rows that fail."""
    lay = _layout(kernel, body)
    used = {d for line in lay.lines for d in _NAME.findall(line.source)}
    gather = [(a.name, math.prod(a.shape)) for a in kernel.inputs if a.shape and used & {str(s) for s in a.symbols}]
    gathered = {name for name, _ in gather}
    v = [f"{INDENT}rows = {ins[0]}.shape[0]"] + ([f"{INDENT}bad = 0"] if screen else [])
    end = [f"{INDENT}return bad"] if screen else []
    if not lay.phased:
        v.append(f"{INDENT}for i in range(rows):")
        v += _screen_lines(kernel, False, gathered, INDENT * 2) if screen else []
        v += [f"{INDENT * 2}{s} = {src}" for s, src in lay.loads.items() if s in used]
        return v + [f"{INDENT * 2}{line.target} = {line.source}" for line in lay.lines] + end
    scatter = [(name, math.prod(shape)) for name, shape, _ in kernel.outputs if shape]
    v += [f"{INDENT}{name}_b = np.empty(({k}, BLOCK + {COLUMN_PAD}))" for name, k in gather + scatter]
    v += [f"{INDENT}{CROSSING[kind]} = np.empty(({len(names)}, BLOCK + {COLUMN_PAD}){', ' + _DTYPE[kind] if kind in _DTYPE else ''})"
          for kind, names in lay.rows_of.items()]
    alloc_end = len(v)
    redo_rows = False  # whether a loop redoes rows with libm (it lists them in redo_b)
    v += [f"{INDENT}for lo in range(0, rows, BLOCK):", f"{_BLOCK}block = min(BLOCK, rows - lo)"]
    if gather:
        v += _copy_loop(gather, lambda name: f"{name}_b[col, j] = {name}[i, col]")
    if screen:
        v.append(f"{_BLOCK}for j in range(block):")
        v += [f"{_ROW}i = lo + j"] if len(gathered) < len(kernel.inputs) else []
        v += _screen_lines(kernel, True, gathered, _ROW)
    for lp in sorted(set(lay.loops)):
        mine = [line for line, loop in zip(lay.lines, lay.loops) if loop == lp]
        here = {d for line in mine for d in _NAME.findall(line.source)}
        v += _loop_head(lay, here, lp, any(line.target.endswith("[i]") for line in mine))
        lines, redos = _phase_lines(lay, mine)
        v += lines
        if redos:
            v += _redo_loops(lay, lp, redos)
            redo_rows = True
    if scatter:
        v += _copy_loop(scatter, lambda name: f"{name}[i, col] = {name}_b[col, j]")
    if redo_rows:
        v.insert(alloc_end, f"{INDENT}redo_b = np.empty(BLOCK, np.int64)")
    return v + end


def _element(name: str, shape: tuple[int, ...], k: int) -> str:
    """Element ``k`` (row-major) of a single input or output of ``shape``: ``R[1, 2]``, ``w[0]``, ``t[()]``."""
    index, rest = [], k
    for n in reversed(shape):
        index.append(rest % n)
        rest //= n
    return f"{name}[{', '.join(map(str, reversed(index))) or '()'}]"


def _single_function(kernel: Kernel, ins: list[str], outs: list[str]) -> list[str]:
    """The scalar path compiled (``name_scalar_jit``) and ``name_single``: the inputs' rules (their
    printed predicates, straight-line), then that compiled scalar path on the input elements, stored
    into the outputs; True if it computed."""
    shapes = ", ".join(f"{a.name} {tuple(a.shape)}" if a.shape else f"{a.name} (float)" for a in kernel.inputs)
    oshapes = ", ".join(f"{n} {tuple(s)}" for n, s, _ in kernel.outputs)
    elements = {a.name: [_element(a.name, a.shape, k) for k in range(math.prod(a.shape))] if a.shape else [a.name] for a in kernel.inputs}
    stmts, tests = [], []
    for a in kernel.inputs:
        for n, rule in enumerate(a.arg().screened):
            more, test = rule.printed(elements[a.name], f"{a.name}{n}")
            stmts += [f"{INDENT}{line}" for line in more]
            tests.append(test)
    v = [
        "#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.",
        f"{kernel.name}_scalar_jit = jit({kernel.name}_scalar)",
        "",
        "",
        "@jit",
        f"def {kernel.name}_single({', '.join(ins + ['atol'] + outs)}):",
        f'{INDENT}"""{kernel.summary}',
        "",
        f"{INDENT}Single-input path, compiled. Inputs {shapes}, screened by their rules; outputs {oshapes}, written in",
        f"{INDENT}place. False (outputs untouched) where a rule refuses or would transform an input.",
        f'{INDENT}"""',
        *stmts,
        f"{INDENT}if not ({' & '.join(tests)}):",
        f"{INDENT * 2}return False",
        f"{INDENT}res = {kernel.name}_scalar_jit({', '.join(e for a in kernel.inputs for e in elements[a.name])})",
    ]
    for j, (name, shape, elems) in enumerate(kernel.outputs):
        v += [f"{INDENT}{_element(name, shape, k)} = res[{j}][{k}]" for k in range(len(elems))]
    return v + [f"{INDENT}return True"]


def _check_names(kernel: Kernel) -> None:
    ins = [a.name for a in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    symbols = {str(s) for a in kernel.inputs for s in a.symbols}
    for step in kernel.steps:
        symbols |= {str(step.target)} if isinstance(step, Let) else {str(t) for t in step.targets}
    clash = (symbols & (set(ins + outs) | _RESERVED)) | (set(ins + outs) & _RESERVED)
    if clash:
        raise ValueError(f"kernel {kernel.name}: symbol names {sorted(clash)} shadow its array arguments or loop variables")


def _input_shapes(kernel: Kernel) -> str:
    """The inputs' batch shapes for a docstring: ``q (n, 4), weight (n,)``."""
    return ", ".join(f"{a.name} {(('n',) + tuple(a.shape))}".replace("'", "") for a in kernel.inputs)


def render_batch(kernel: Kernel, screen: bool = True) -> str:
    """The batch function's source.  ``screen=False`` leaves the rules' screen out: the kernel alone,
    which the benchmark compiles to measure what the screen costs (no public path runs it)."""
    return _render_batch(kernel, screen, None)


def _render_batch(kernel: Kernel, screen: bool, body: Body | None) -> str:
    _check_names(kernel)
    ins = [a.name for a in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    shapes = _input_shapes(kernel)
    oshapes = ", ".join(f"{n} (n, {math.prod(s)})" if s else f"{n} (n,)" for n, s, _ in kernel.outputs)
    rules = "; ".join(f"{a.name}: " + ", ".join(type(r).__name__ for r in a.arg().screened) for a in kernel.inputs)
    v: list[str] = [
        # rotations._jit holds the numba options and the cache fallback (read-only installs).
        "@jit",
        f"def {kernel.name}({', '.join(ins + outs + (['atol=ATOL'] if screen else []))}):",
        f'{INDENT}"""{kernel.summary}',
        "",
        f"{INDENT}Batch path. Inputs {shapes} (rows flattened C-order); outputs {oshapes}, written in place.",
        *(
            [
                f"{INDENT}Returns the number of rows whose inputs fail their rules ({rules}; ``atol`` the rotation",
                f"{INDENT}tolerance), screened in the same pass; those rows' outputs are meaningless.",
            ]
            if screen
            else []
        ),
        f"{INDENT}Derived in ``{kernel.derivation}``.",
        f'{INDENT}"""',
    ]
    return "\n".join(v + _batch_function(kernel, ins, screen, body or _walk(kernel)))


def render_sums(kernel: Kernel) -> str:
    """``<name>_sums``, the summed path of a kernel marked ``summed`` (one output of ``k`` entries):
    column ``blk`` of its ``(k, ceil(n / SUM_BLOCK))`` output is the sum of rows ``blk * SUM_BLOCK`` up to
    the next block's first, added one after another in row order in registers.  Each term is the
    batch path's line for line, and the terms are never written out: the sum reads the inputs once
    and writes ``k`` numbers a block.  No screen: the callers sum rows they have checked."""
    return _render_sums(kernel, None)


def _render_sums(kernel: Kernel, body: Body | None) -> str:
    if not kernel.summed or len(kernel.outputs) != 1:
        raise ValueError(f"kernel {kernel.name}: only a kernel marked summed, with one output, has a summed path")
    _check_names(kernel)
    ins = [a.name for a in kernel.inputs]
    (out, _shape, elems), = kernel.outputs
    sums = [f"{out}_{c}" for c in range(len(elems))]
    lines = _flat_lines(kernel, body or _walk(kernel), sums)
    if any(line.kind == "call" for line in lines):
        raise ValueError(f"kernel {kernel.name}: a summed kernel may not call libm (its loop is one phase)")
    clash = set(sums) & ({line.target for line in lines} - set(sums) | {str(s) for a in kernel.inputs for s in a.symbols})
    if clash:
        raise ValueError(f"kernel {kernel.name}: symbol names {sorted(clash)} shadow its partial sums")
    loads = {str(s): f"{a.name}[i, {c}]" if a.shape else f"{a.name}[i]" for a in kernel.inputs for c, s in enumerate(a.symbols)}
    used = {d for line in lines for d in _NAME.findall(line.source)}
    shapes = _input_shapes(kernel)
    v = [
        "@jit",
        f"def {kernel.name}_sums({', '.join(ins)}, {out}):",
        f'{INDENT}"""{kernel.summary}',
        "",
        f"{INDENT}Summed path. Inputs {shapes}; output {out} ({len(elems)}, ceil(n / SUM_BLOCK)), written in place:",
        f"{INDENT}column blk is the sum of rows blk * SUM_BLOCK up to the next block's first, in row order. Not screened.",
        f"{INDENT}Derived in ``{kernel.derivation}``.",
        f'{INDENT}"""',
        f"{INDENT}rows = {ins[0]}.shape[0]",
        f"{INDENT}for blk in range({out}.shape[1]):",
        *[f"{INDENT * 2}{t} = 0.0" for t in sums],
        f"{INDENT * 2}for i in range(blk * SUM_BLOCK, min(rows, blk * SUM_BLOCK + SUM_BLOCK)):",
        *[f"{INDENT * 3}{sym} = {src}" for sym, src in loads.items() if sym in used],
        *[f"{INDENT * 3}{line.target} {'+=' if line.kind == 'store' else '='} {line.source}" for line in lines],
        *[f"{INDENT * 2}{out}[{c}, blk] = {t}" for c, t in enumerate(sums)],
    ]
    return "\n".join(v)


def _scalar_function(kernel: Kernel, body: Body) -> list[str]:
    """``name_scalar``: floats in, one tuple of floats per output."""
    args = [str(s) for a in kernel.inputs for s in a.symbols]
    v = [
        f"def {kernel.name}_scalar({', '.join(args)}):",
        f'{INDENT}"""{kernel.summary} Single-input path (floats in, one tuple of floats per output)."""',
        *_scalar_lines(body.steps, INDENT),
    ]
    groups, k = [], 0
    for _name, _shape, elems in kernel.outputs:
        items = body.results[k : k + len(elems)]
        k += len(elems)
        groups.append("(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")")
    return v + [f"{INDENT}return " + ", ".join(groups) + ("," if len(groups) == 1 else "")]


def render_kernel(kernel: Kernel) -> str:
    """The functions of one kernel as source text: the batch path (screening its rows), for a
    summed kernel the summed path, the single-input path (interpreted) and the compiled
    single-input path, all printed from one walk of its steps."""
    ins = [a.name for a in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    body = _walk(kernel)
    batch = _render_batch(kernel, True, body)
    sums = [_render_sums(kernel, body)] if kernel.summed else []
    scalar = _scalar_function(kernel, body)
    return "\n\n\n".join([batch, *sums, "\n".join(scalar), "\n".join(_single_function(kernel, ins, outs))]) + "\n"
