"""Print a :class:`~rotations.derivations.kernel.Kernel` as three Python functions.

* ``name_scalar(*floats)`` — the single-input path: the expressions printed for :mod:`math`, with
  plain ``if`` for branches, returning one tuple of floats per output.
* ``name_single(inputs..., atol, outputs...)`` — for one input per argument (an array of the
  argument's shape, a float for shape ``()``): the inputs' rules' compiled screen
  (:func:`rotations.spec.screen_one`, the batch screen on one row, with the plan printed beside
  it), then ``name_scalar`` compiled (``name_scalar_jit``), its floats stored into outputs of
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

Both are printed from the same SymPy expressions after the same ``cse``; the batch path's lines
are the scalar path's lines re-arranged (parsed back with :mod:`ast`, never re-derived), so both
paths round identically on the side of a branch that is taken.
"""
from __future__ import annotations

import ast
import math
import re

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


class _ScalarPrinter(PythonCodePrinter):
    """Python's printer with ``a/b`` for reciprocals (one rounding), exact rationals, float
    spelling of integers beyond 2, and squares as products."""

    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 200)}"
        if expr.exp == 2:
            # x*x is correctly rounded; Python's x**2 calls libm's pow, which is not always
            # (glibc: < 0.52 ulp), and the compiled batch path computes x*x.
            base = self.parenthesize(expr.base, precedence(expr), strict=True)
            return f"{base}*{base}"
        return super()._print_Pow(expr, rational=rational)

    def _print_sin(self, expr):
        return f"_trig.sin({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"_trig.cos({self._print(expr.args[0])})"

    def _print_atan(self, expr):
        return f"_trig.atan({self._print(expr.args[0])})"

    def _print_atan2(self, expr):
        return f"_trig.atan2({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_fma(self, expr):
        return f"_trig.fma({', '.join(self._print(a) for a in expr.args)})"

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) > 2 else str(int(expr))


_SCA = _ScalarPrinter({"fully_qualified_modules": True, "standard": "python3"})


def _sca(expr) -> str:
    return _SCA.doprint(expr)


class _Names:
    """Deterministic temporaries: one counter per kernel, so output never depends on hashing."""

    def __init__(self) -> None:
        self.count = 0

    def __iter__(self):
        return self

    def __next__(self) -> sp.Symbol:
        self.count += 1
        return sp.Symbol(f"_{self.count}")


def _cse(exprs, names: _Names):
    """Canonical cse, except that reciprocals stay inline: ``a/b`` rounds once, ``a*(1/b)`` twice."""
    replacements, reduced = sp.cse(list(exprs), symbols=names, optimizations=None, order="canonical")
    inline: dict = {}
    kept = []
    for sym, e in replacements:
        e = e.xreplace(inline)
        if isinstance(e, sp.Pow) and e.exp == -1:
            inline[sym] = e
        else:
            kept.append((sym, e))
    return kept, [sp.sympify(r).xreplace(inline) for r in reduced]


def _bindings(targets, exprs, names) -> list[tuple[str, str]]:
    """``(name, printed expression)`` for ``targets = exprs`` under one cse, temporaries first."""
    reps, reduced = _cse(exprs, names)
    return [(str(sym), _sca(e)) for sym, e in reps] + [(str(t), _sca(e)) for t, e in zip(targets, reduced)]


def _assign(targets, exprs, names, indent) -> list[str]:
    return [f"{indent}{t} = {src}" for t, src in _bindings(targets, exprs, names)]


def _guarded(exprs, guards, suffix):
    mapping = {g: sp.Symbol(f"{g}{suffix}") for g, _ in guards}
    return tuple(sp.sympify(e).xreplace(mapping) for e in exprs), mapping


def _groups(steps):
    """Each Let is printed under its own cse: a shared cse would hoist a subexpression above the
    Let that binds one of its symbols."""
    for step in steps:
        yield [step] if isinstance(step, Let) else step


# --- The batch path -------------------------------------------------------------------------------
# One kernel becomes a list of lines ``(target, source, kind)``: the scalar printer's text with
# branches and pivots flattened into selects, then every libm call hoisted into a line of its own.
# ``kind`` is "float", "bool" (a branch condition), "int" (a pivot index), "call" (a hoisted libm
# call) or "store" (an output element).

#: Functions that are calls into libm, not single instructions: each runs in a phase of its own.
_LIBM = frozenset({"_trig.sin", "_trig.cos", "_trig.atan", "_trig.atan2", "math.tan", "math.asin", "math.acos", "math.hypot", "math.exp", "math.log"})
_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
#: Names the batch function itself binds; no kernel symbol may use them.
_RESERVED = frozenset({"i", "j", "blk", "col", "lo", "rows", "block", "np", "math", "jit", "BLOCK", "SUM_BLOCK", "ATOL", "atol", "bad", "res", "screen_one",
                       "screen_value", "redo_b", "n_redo", "r_redo", *CROSSING.values()})
_DTYPE = {"bool": "np.bool_", "int": "np.int64"}
#: The single-input path's sine and cosine (rotations._trig): index in sincos_reduced's pair.
_TRIG = {"_trig.sin": 0, "_trig.cos": 1}
#: rotations._trig's functions in arithmetic only: the batch path prints their reduced form and
#: redoes with libm the rows outside its range.
_ARITH = frozenset(_TRIG) | {"_trig.atan", "_trig.atan2"}


def _arith_call(source: str) -> tuple[str, list[str]] | None:
    """``(function, argument texts)`` of a line that is one call of :data:`_ARITH`, else None."""
    node = ast.parse(source, mode="eval").body
    if isinstance(node, ast.Call) and ast.unparse(node.func) in _ARITH:
        return ast.unparse(node.func), [ast.unparse(a) for a in node.args]
    return None


def _first_max(keys: list[str]) -> str:
    """Index of the first largest of ``keys`` (``tuple.index(max(...))``) as a select chain."""
    choice = str(len(keys) - 1)
    for j in range(len(keys) - 2, -1, -1):
        test = " and ".join(f"{keys[j]} >= {other}" for other in keys[j + 1 :])
        choice = f"{j} if {test} else {choice}"
    return choice


def _pivot_head(group: Pivot, n: int) -> tuple[str, list[tuple[str, str]]]:
    """A pivot's index name and its bindings: the keys ``_k{n}_j``, then the index of the first largest."""
    k = f"_k{n}"
    keys = [f"{k}_{j}" for j in range(len(group.keys))]
    return k, [(key, _sca(e)) for key, e in zip(keys, group.keys)] + [(k, _first_max(keys))]


def _outputs(kernel: Kernel, names: _Names) -> tuple[list[tuple[str, str]], list[str]]:
    """The outputs' temporaries ``(name, printed)`` under one cse, and each output element printed."""
    exprs = _output_exprs(kernel)
    pairs = _bindings(range(len(exprs)), exprs, names)
    cut = len(pairs) - len(exprs)
    return pairs[:cut], [src for _, src in pairs[cut:]]


def _flat_lines(kernel: Kernel, dests: list[str]) -> list[tuple[str, str, str]]:
    names = _Names()
    lines: list[tuple[str, str, str]] = []

    def assign(targets, exprs):
        lines.extend((t, src, "float") for t, src in _bindings(targets, exprs, names))

    n = 0
    for group in _groups(kernel.steps):
        if isinstance(group, list):
            assign([s.target for s in group], [s.expr for s in group])
        elif isinstance(group, Branch):
            n += 1
            c = f"_c{n}"
            lines.append((c, _sca(group.cond), "bool"))
            then, tmap = _guarded(group.then, group.guard_then, "_t")
            other, emap = _guarded(group.otherwise, group.guard_else, "_e")
            lines += [(str(gs), f"{g} if {c} else {_sca(safe)}", "float") for (g, safe), gs in zip(group.guard_then, tmap.values())]
            lines += [(str(gs), f"{_sca(safe)} if {c} else {g}", "float") for (g, safe), gs in zip(group.guard_else, emap.values())]
            t_names = [sp.Symbol(f"{t}_then") for t in group.targets]
            e_names = [sp.Symbol(f"{t}_else") for t in group.targets]
            assign(t_names, then)
            assign(e_names, other)
            lines += [(str(t), f"{a} if {c} else {b}", "float") for t, a, b in zip(group.targets, t_names, e_names)]
        elif isinstance(group, Pivot):
            n += 1
            k, head = _pivot_head(group, n)
            lines += [(t, src, "int" if t == k else "float") for t, src in head]
            options = []
            for j, option in enumerate(group.options):
                options.append([sp.Symbol(f"{t}_o{j}") for t in group.targets])
                assign(options[-1], option)
            for i, t in enumerate(group.targets):
                choice = str(options[-1][i])
                for j in range(len(options) - 2, -1, -1):
                    choice = f"{options[j][i]} if {k} == {j} else {choice}"
                lines.append((str(t), choice, "float"))
        else:  # pragma: no cover - the spec types are closed
            raise TypeError(group)
    temps, stored = _outputs(kernel, names)
    lines += [(t, src, "float") for t, src in temps]
    lines += [(d, src, "store") for d, src in zip(dests, stored)]
    targets = [t for t, _, _ in lines]
    if len(set(targets)) != len(targets):  # the phase split keys values by name
        raise ValueError(f"kernel {kernel.name}: a symbol is bound twice")
    return _hoist_calls(lines)


def _hoist_calls(lines):
    """Every libm call on a line of its own (innermost first), named ``_f1, _f2, ...``."""
    out: list[tuple[str, str, str]] = []
    count = 0

    seen: dict[str, str] = {}  # call text -> its name: a call printed twice runs once

    class Hoist(ast.NodeTransformer):
        def visit_Call(self, node):
            nonlocal count
            self.generic_visit(node)
            if ast.unparse(node.func) not in _LIBM:
                return node
            text = ast.unparse(node)
            if text not in seen:
                count += 1
                seen[text] = f"_f{count}"
                self.hoisted.append((seen[text], text, "call"))
            return ast.Name(seen[text], ast.Load())

    for target, source, kind in lines:
        hoist = Hoist()
        hoist.hoisted = []
        body = hoist.visit(ast.parse(source, mode="eval")).body
        if not hoist.hoisted:
            out.append((target, source, kind))
        elif kind == "float" and isinstance(body, ast.Name) and body.id == hoist.hoisted[-1][0]:
            out += hoist.hoisted[:-1] + [(target, hoist.hoisted[-1][1], "call")]  # a line that is one call
        else:
            out += hoist.hoisted + [(target, ast.unparse(body), kind)]
    return out


def _phase_of(lines) -> list[int]:
    """Loop number of every line.  The calls of round ``s`` (those that depend on ``s - 1``
    earlier rounds of calls) form loop ``2s - 1``; arithmetic goes to an even loop, as late as its
    users allow, so that few values have to be handed from one loop to the next."""
    stage: dict[str, int] = {}
    earliest = []
    for target, source, kind in lines:
        s = max((stage[d] for d in _NAME.findall(source) if d in stage), default=0) + (kind == "call")
        if kind != "store":
            stage[target] = s
        earliest.append(2 * s - (kind == "call"))
    loops = list(earliest)
    latest: dict[str, int] = {}
    for k in range(len(lines) - 1, -1, -1):
        target, source, kind = lines[k]
        if kind != "call":
            loops[k] = max(earliest[k], latest.get(target, earliest[k]))
        need = loops[k] - 1 if kind == "call" else loops[k]
        for d in set(_NAME.findall(source)):
            latest[d] = min(latest.get(d, need), need)
    return loops


def _batch_function(kernel: Kernel, ins: list[str], screen: bool = True) -> list[str]:
    """The batch function's body.  Without libm calls, and under :data:`COLUMN_LINES` lines, it is
    one loop over the rows.  Otherwise it walks blocks of rows; within a block, the phases run one after another, and the rows of
    ``(n, k)`` inputs and outputs are copied to and from ``(k, BLOCK)`` scratch first and last:
    the compiler vectorises loops over unit-stride columns, not over interleaved rows.

    With ``screen``, every row is also tested against its inputs' rules (:meth:`rotations.spec.Rule.printed`)
    in the same pass: in the one loop, or in a loop over the block's scratch columns right after they
    are gathered (in L1); the function returns the number of rows that fail."""
    def element(name, shape, k, phased):
        """Element k of a row: through the (k, BLOCK) scratch when phased, for (n, k) arrays."""
        return f"{name}[i]" if not shape else f"{name}_b[{k}, j]" if phased else f"{name}[i, {k}]"

    outputs = [(name, shape, k) for name, shape, elems in kernel.outputs for k in range(len(elems))]
    lines = _flat_lines(kernel, [element(*o, False) for o in outputs])
    loops = _phase_of(lines)
    order = sorted(set(loops))
    phased = len(order) > 1 or len(lines) >= COLUMN_LINES
    if phased:  # the store targets move to the scratch; the phases did not depend on their spelling
        moved = {element(*o, False): element(*o, True) for o in outputs}
        lines = [(moved.get(t, t), s, kind) for t, s, kind in lines]
    loads = {str(s): element(a.name, a.shape, k, phased) for a in kernel.inputs for k, s in enumerate(a.symbols)}
    used = {d for _, src, _ in lines for d in _NAME.findall(src)}
    home = {t: lp for (t, _, kind), lp in zip(lines, loops) if kind != "store"}
    kinds = {t: kind for t, _, kind in lines}
    defined_at = {t: k for k, (t, _, _) in enumerate(lines)}
    # in order of definition: the printed text must not depend on set (hash) order
    crossing = sorted({d for (_, src, _), lp in zip(lines, loops) for d in _NAME.findall(src) if d in home and home[d] != lp}, key=defined_at.get)
    gather = [(a.name, math.prod(a.shape)) for a in kernel.inputs if a.shape and used & {str(s) for s in a.symbols}]
    gathered = {name for name, _ in gather}

    def screen_lines(ind):
        """Every row's rules (every input's, the implied ones left out), counted into ``bad``."""
        out, tests = [], []
        for a in kernel.inputs:
            elems = [element(a.name, a.shape, k, phased and a.name in gathered) for k in range(len(a.symbols))]
            for n, rule in enumerate(a.arg().screened):
                stmts, test = rule.printed(elems, f"{a.name}{n}")
                out += [f"{ind}{line}" for line in stmts]
                tests.append(test)
        return out + [f"{ind}bad += not ({' & '.join(tests)})"]

    v = [f"{INDENT}rows = {ins[0]}.shape[0]"] + ([f"{INDENT}bad = 0"] if screen else [])
    end = [f"{INDENT}return bad"] if screen else []
    if not phased:
        v.append(f"{INDENT}for i in range(rows):")
        v += screen_lines(INDENT * 2) if screen else []
        v += [f"{INDENT * 2}{s} = {src}" for s, src in loads.items() if s in used]
        return v + [f"{INDENT * 2}{t} = {src}" for t, src, _ in lines] + end
    scatter = [(name, math.prod(shape)) for name, shape, _ in kernel.outputs if shape]
    v += [f"{INDENT}{name}_b = np.empty(({k}, BLOCK + {COLUMN_PAD}))" for name, k in gather + scatter]
    rows_of: dict[str, list[str]] = {}  # crossing values by type, in order of definition
    for d in crossing:
        rows_of.setdefault(kinds[d] if kinds[d] in _DTYPE else "float", []).append(d)
    slot = {d: f"{CROSSING[kind]}[{k}, j]" for kind, names in rows_of.items() for k, d in enumerate(names)}
    v += [f"{INDENT}{CROSSING[kind]} = np.empty(({len(names)}, BLOCK + {COLUMN_PAD}){', ' + _DTYPE[kind] if kind in _DTYPE else ''})"
          for kind, names in rows_of.items()]
    alloc_end = len(v)
    redo_rows = False  # whether a loop redoes rows with libm (it lists them in redo_b)
    v += [f"{INDENT}for lo in range(0, rows, BLOCK):", f"{INDENT * 2}block = min(BLOCK, rows - lo)"]
    ind = INDENT * 3

    def copy_loop(pairs, read):
        out = [f"{ind[:-4]}for j in range(block):", f"{ind}i = lo + j"]
        for name, k in pairs:
            out += [f"{ind}for col in range({k}):", f"{ind}{INDENT}" + read(name)]
        return out

    if gather:
        v += copy_loop(gather, lambda name: f"{name}_b[col, j] = {name}[i, col]")
    if screen:
        v.append(f"{ind[:-4]}for j in range(block):")
        v += [f"{ind}i = lo + j"] if len(gathered) < len(kernel.inputs) else []
        v += screen_lines(ind)

    def loop_head(here, lp, stores):
        out = [f"{ind[:-4]}for j in range(block):"]
        if any(loads[s].endswith("[i]") for s in loads if s in here) or stores:
            out.append(f"{ind}i = lo + j")
        out += [f"{ind}{s} = {src}" for s, src in loads.items() if s in here]
        return out + [f"{ind}{d} = {slot[d]}" for d in crossing if home[d] != lp and d in here]

    for lp in order:
        mine = [line for line, loop in zip(lines, loops) if loop == lp]
        here = {d for _, src, _ in mine for d in _NAME.findall(src)}
        v += loop_head(here, lp, any(t.endswith("[i]") for t, _, _ in mine))
        # rotations._trig's functions in arithmetic (vectorised): one sincos_reduced per sine or
        # cosine argument, atan2_reduced per arctangent; then a loop that redoes with libm the rows
        # outside their range.  Every call's users are in later loops (_phase_of)
        calls = [_arith_call(source) if kind == "call" else None for _, source, kind in mine]
        trig: dict[str, list[str | None]] = {}  # argument -> (sine, cosine) targets, first use first
        for (target, _, _), call in zip(mine, calls):
            if call is not None and call[0] in _TRIG:
                trig.setdefault(call[1][0], [None, None])[_TRIG[call[0]]] = target
        fixups: list[tuple[list[str], str, list[str]]] = []  # (argument texts, condition, libm lines)
        printed: set[str] = set()
        for (target, source, _), call in zip(mine, calls):
            if call is None:
                v.append(f"{ind}{target} = {source}")
            elif call[0] in _TRIG:
                arg = call[1][0]
                if arg not in printed:
                    printed.add(arg)
                    pair = trig[arg]
                    if None in pair:
                        v.append(f"{ind}{target} = _trig.sincos_reduced({arg})[{_TRIG[call[0]]}]")
                    else:
                        v.append(f"{ind}{pair[0]}, {pair[1]} = _trig.sincos_reduced({arg})")
                    redo = [f"{slot[t]} = math.{fn}({arg})" for t, fn in zip(pair, ("sin", "cos")) if t is not None]
                    fixups.append(([arg], f"(abs({arg}) <= _trig.LIMIT)", redo))
            else:  # atan(a) is atan2(a, 1) in arithmetic
                yx = ", ".join(call[1] if call[0] == "_trig.atan2" else [call[1][0], "1.0"])
                v.append(f"{ind}{target} = _trig.atan2_reduced({yx})")
                fixups.append((call[1], f"_trig.atan2_in_range({yx})", [f"{slot[target]} = math.{call[0][6:]}({', '.join(call[1])})"]))
            if call is not None and target not in crossing:  # pragma: no cover - see _phase_of
                raise ValueError(f"kernel {kernel.name}: {call[0]}'s value is used in the loop that computes it")
            if target in crossing:
                v.append(f"{ind}{slot[target]} = {target}")
        if fixups:
            # the rows outside the range listed first, then redone: a loop with the libm calls
            # behind a branch had the compiler call libm on every row (it speculates the call)
            head = loop_head({d for args, _, _ in fixups for a in args for d in _NAME.findall(a)}, lp, False)
            v += [f"{ind[:-4]}n_redo = 0", *head, f"{ind}redo_b[n_redo] = j", f"{ind}n_redo += not ({' & '.join(c for _, c, _ in fixups)})"]
            v += [f"{ind[:-4]}for r_redo in range(n_redo):", f"{ind}j = redo_b[r_redo]", *head[1:]]
            for _, cond, redo in fixups:
                v.append(f"{ind}if not {cond}:")
                v += [f"{ind}{INDENT}{line}" for line in redo]
            redo_rows = True
    if scatter:
        v += copy_loop(scatter, lambda name: f"{name}[i, col] = {name}_b[col, j]")
    if redo_rows:
        v.insert(alloc_end, f"{INDENT}redo_b = np.empty(BLOCK, np.int64)")
    return v + end


def _scalar_body(kernel: Kernel, names: _Names, ind: str) -> list[str]:
    lines: list[str] = []
    n = 0  # numbered as in _flat_lines, so both paths name a pivot's keys alike
    for group in _groups(kernel.steps):
        if isinstance(group, list):
            lines += _assign([s.target for s in group], [s.expr for s in group], names, ind)
        elif isinstance(group, Branch):
            n += 1
            lines.append(f"{ind}if {_sca(group.cond)}:")
            lines += _assign(group.targets, group.then, names, ind + INDENT)
            lines.append(f"{ind}else:")
            lines += _assign(group.targets, group.otherwise, names, ind + INDENT)
        elif isinstance(group, Pivot):
            n += 1
            k, head = _pivot_head(group, n)
            lines += [f"{ind}{t} = {src}" for t, src in head]
            for j, option in enumerate(group.options):
                head = "if" if j == 0 else "elif" if j < len(group.options) - 1 else "else"
                lines.append(f"{ind}{head} {k} == {j}:" if head != "else" else f"{ind}else:")
                lines += _assign(group.targets, option, names, ind + INDENT)
        else:  # pragma: no cover
            raise TypeError(group)
    return lines


def _output_exprs(kernel: Kernel) -> list:
    return [e for _name, _shape, elems in kernel.outputs for e in elems]


def _element(name: str, shape: tuple[int, ...], k: int) -> str:
    """Element ``k`` (row-major) of a single input or output of ``shape``: ``R[1, 2]``, ``w[0]``, ``t[()]``."""
    index, rest = [], k
    for n in reversed(shape):
        index.append(rest % n)
        rest //= n
    return f"{name}[{', '.join(map(str, reversed(index))) or '()'}]"


def _plan_text(plan) -> str:
    """A screen plan (:attr:`rotations.spec.Arg.plan`: rule codes, parameters) as Python source."""
    codes, params = plan
    nums = ", ".join("math.inf" if p == math.inf else repr(float(p)) for p in params)
    return f"(np.array([{', '.join(str(int(c)) for c in codes)}], np.int64), np.array([{nums}], np.float64))"


def _single_function(kernel: Kernel, ins: list[str], outs: list[str]) -> list[str]:
    """The scalar path compiled (``name_scalar_jit``) and ``name_single``: the inputs' screen, then
    that compiled scalar path on the input elements, stored into the outputs; True if it computed."""
    plan = f"_{kernel.name}_plan"
    shapes = ", ".join(f"{a.name} {tuple(a.shape)}" if a.shape else f"{a.name} (float)" for a in kernel.inputs)
    oshapes = ", ".join(f"{n} {tuple(s)}" for n, s, _ in kernel.outputs)
    screens = [
        f"screen_one({a.name}, {math.prod(a.shape)}, {plan}[{j}], atol)" if a.shape else f"screen_value({a.name}, {plan}[{j}], atol)"
        for j, a in enumerate(kernel.inputs)
    ]
    elements = [_element(a.name, a.shape, k) if a.shape else a.name for a in kernel.inputs for k in range(max(1, math.prod(a.shape)))]
    v = [
        "#: The single-input path compiled: the raising path's kernel (rotations._api) and what the compiled single path calls.",
        f"{kernel.name}_scalar_jit = jit({kernel.name}_scalar)",
        "#: Each input's screen plan (spec.Arg.plan of SIGNATURES' record: rule codes, parameters), for the single path.",
        f"{plan} = ({', '.join(_plan_text(a.arg().plan) for a in kernel.inputs)},)",
        "",
        "",
        "@jit",
        f"def {kernel.name}_single({', '.join(ins + ['atol'] + outs)}):",
        f'{INDENT}"""{kernel.summary}',
        "",
        f"{INDENT}Single-input path, compiled. Inputs {shapes}, screened by their rules; outputs {oshapes}, written in",
        f"{INDENT}place. False (outputs untouched) where a rule refuses or would transform an input.",
        f'{INDENT}"""',
        f"{INDENT}if not ({' and '.join(screens)}):",
        f"{INDENT * 2}return False",
        f"{INDENT}res = {kernel.name}_scalar_jit({', '.join(elements)})",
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
    return "\n".join(v + _batch_function(kernel, ins, screen))


def render_sums(kernel: Kernel) -> str:
    """``<name>_sums``, the summed path of a kernel marked ``summed`` (one output of ``k`` entries):
    column ``blk`` of its ``(k, ceil(n / SUM_BLOCK))`` output is the sum of rows ``blk * SUM_BLOCK`` up to
    the next block's first, added one after another in row order in registers.  Each term is the
    batch path's line for line, and the terms are never written out: the sum reads the inputs once
    and writes ``k`` numbers a block.  No screen: the callers sum rows they have checked."""
    if not kernel.summed or len(kernel.outputs) != 1:
        raise ValueError(f"kernel {kernel.name}: only a kernel marked summed, with one output, has a summed path")
    _check_names(kernel)
    ins = [a.name for a in kernel.inputs]
    (out, _shape, elems), = kernel.outputs
    sums = [f"{out}_{c}" for c in range(len(elems))]
    lines = _flat_lines(kernel, sums)
    if any(kind == "call" for _, _, kind in lines):
        raise ValueError(f"kernel {kernel.name}: a summed kernel may not call libm (its loop is one phase)")
    clash = set(sums) & ({t for t, _, _ in lines} - set(sums) | {str(s) for a in kernel.inputs for s in a.symbols})
    if clash:
        raise ValueError(f"kernel {kernel.name}: symbol names {sorted(clash)} shadow its partial sums")
    loads = {str(s): f"{a.name}[i, {c}]" if a.shape else f"{a.name}[i]" for a in kernel.inputs for c, s in enumerate(a.symbols)}
    used = {d for _, src, _ in lines for d in _NAME.findall(src)}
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
        *[f"{INDENT * 3}{t} {'+=' if kind == 'store' else '='} {src}" for t, src, kind in lines],
        *[f"{INDENT * 2}{out}[{c}, blk] = {t}" for c, t in enumerate(sums)],
    ]
    return "\n".join(v)


def render_kernel(kernel: Kernel) -> str:
    """The functions of one kernel as source text: the batch path (screening its rows), for a
    summed kernel the summed path, the single-input path (interpreted) and the compiled
    single-input path."""
    ins = [a.name for a in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    batch = render_batch(kernel)

    args = [str(s) for a in kernel.inputs for s in a.symbols]
    s_lines: list[str] = [
        f"def {kernel.name}_scalar({', '.join(args)}):",
        f'{INDENT}"""{kernel.summary} Single-input path (floats in, one tuple of floats per output)."""',
    ]
    names = _Names()
    s_lines += _scalar_body(kernel, names, INDENT)
    temps, printed = _outputs(kernel, names)
    s_lines += [f"{INDENT}{t} = {src}" for t, src in temps]
    groups, k = [], 0
    for _name, _shape, elems in kernel.outputs:
        items = printed[k : k + len(elems)]
        k += len(elems)
        groups.append("(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")")
    s_lines.append(f"{INDENT}return " + ", ".join(groups) + ("," if len(groups) == 1 else ""))
    single = _single_function(kernel, ins, outs)
    sums = [render_sums(kernel)] if kernel.summed else []
    return "\n\n\n".join([batch, *sums, "\n".join(s_lines), "\n".join(single)]) + "\n"
