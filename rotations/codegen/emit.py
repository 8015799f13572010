"""Print a :class:`~rotations.derivations.kernel.Kernel` as two Python functions.

* ``name(inputs..., outputs...)`` — the batch path: arguments are C-contiguous float64 arrays of
  shape ``(n, k)``; it walks them in blocks of :data:`BLOCK` rows so that every temporary stays in
  cache, and writes the outputs in place.
* ``name_scalar(*floats)`` — the single-input path: the same expressions printed for :mod:`math`,
  with plain ``if`` for branches, returning one tuple of floats per output.

Both are printed from the same SymPy expressions after the same ``cse``.
"""
from __future__ import annotations

import ast
import math
import operator
import re

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from ..derivations.kernel import Branch, Kernel, Let, Pivot

#: Rows per block in the batch path: ~8k rows keep a kernel's temporaries inside L2.
BLOCK = 8192
INDENT = "    "


class _Literals:
    """Literal printing shared by both printers: ``a/b`` for reciprocals (one rounding), exact
    rationals, and float spelling of integers beyond 2."""

    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 200)}"
        return super()._print_Pow(expr, rational=rational)

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) > 2 else str(int(expr))


class _VectorPrinter(_Literals, NumPyPrinter):
    def _print_Relational(self, expr):  # plain operators: elementwise on arrays
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_Pow(self, expr, rational=False):
        if expr.exp == 2:
            return f"{self.parenthesize(expr.base, 200)}**2" if not expr.base.is_Symbol else f"{self._print(expr.base)}**2"
        return super()._print_Pow(expr, rational=rational)


class _ScalarPrinter(_Literals, PythonCodePrinter):
    pass


_VEC = _VectorPrinter({"fully_qualified_modules": True, "standard": "python3"})
_SCA = _ScalarPrinter({"fully_qualified_modules": True, "standard": "python3"})


def _vec(expr) -> str:
    return _VEC.doprint(expr).replace("numpy.", "np.")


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


def _assign(targets, exprs, names, show, indent) -> list[str]:
    reps, reduced = _cse(exprs, names)
    lines = [f"{indent}{sym} = {show(e)}" for sym, e in reps]
    lines += [f"{indent}{t} = {show(e)}" for t, e in zip(targets, reduced)]
    return lines


def _guarded(exprs, guards, suffix):
    mapping = {g: sp.Symbol(f"{g}{suffix}") for g, _ in guards}
    return tuple(sp.sympify(e).xreplace(mapping) for e in exprs), mapping


def _groups(steps):
    """Each Let is printed under its own cse: a shared cse would hoist a subexpression above the
    Let that binds one of its symbols."""
    for step in steps:
        yield [step] if isinstance(step, Let) else step


def _vector_items(kernel: Kernel, names: _Names) -> list:
    """The batch path as a list of ``("let", target, source)`` and ``("branch", ...)`` items.

    A branch carries its condition and three bodies: ``else`` only (no row of the block takes the
    ``then`` side: the guards are the identity there, so they are dropped), ``then`` only, and the
    general body (both sides on guarded arguments, merged by ``np.where``).
    """
    items: list = []
    n_cond = 0

    def lets(targets, exprs):
        reps, reduced = _cse(exprs, names)
        return [("let", str(sym), _vec(e)) for sym, e in reps] + [("let", str(t), _vec(e)) for t, e in zip(targets, reduced)]

    for group in _groups(kernel.steps):
        if isinstance(group, list):
            items += lets([s.target for s in group], [s.expr for s in group])
        elif isinstance(group, Branch):
            n_cond += 1
            cond = f"_c{n_cond}"
            then, tmap = _guarded(group.then, group.guard_then, "_t")
            other, emap = _guarded(group.otherwise, group.guard_else, "_e")
            general = []
            for (g, safe), gs in zip(group.guard_then, tmap.values()):
                general.append(("let", str(gs), f"np.where({cond}, {g}, {_vec(safe)})"))
            for (g, safe), gs in zip(group.guard_else, emap.values()):
                general.append(("let", str(gs), f"np.where({cond}, {_vec(safe)}, {g})"))
            t_names = [sp.Symbol(f"{t}_then") for t in group.targets]
            e_names = [sp.Symbol(f"{t}_else") for t in group.targets]
            then_lets, else_lets = lets(t_names, then), lets(e_names, other)
            general += then_lets + else_lets
            general += [("let", str(t), f"np.where({cond}, {a}, {b})") for t, a, b in zip(group.targets, t_names, e_names)]
            # The one-sided bodies reuse the very same printed lines (the order of a printed sum
            # depends on symbol names), with each guarded symbol bound to the unguarded one.
            only_else = [("let", str(gs), str(g)) for (g, _), gs in zip(group.guard_else, emap.values())] + else_lets
            only_else += [("let", str(t), str(e)) for t, e in zip(group.targets, e_names)]
            only_then = [("let", str(gs), str(g)) for (g, _), gs in zip(group.guard_then, tmap.values())] + then_lets
            only_then += [("let", str(t), str(e)) for t, e in zip(group.targets, t_names)]
            targets = [str(t) for t in group.targets]
            items.append(("branch", cond, _vec(group.cond), targets, only_else, only_then, general))
        elif isinstance(group, Pivot):
            n_cond += 1
            idx = f"_k{n_cond}"
            keys = ", ".join(_vec(k) for k in group.keys)
            items.append(("let", idx, f"np.argmax(np.stack(({keys})), axis=0)"))
            for i, t in enumerate(group.targets):
                opts = ", ".join(_vec(o[i]) for o in group.options)
                items.append(("let", str(t), f"np.choose({idx}, ({opts}))"))
        else:  # pragma: no cover - the spec types are closed
            raise TypeError(group)
    return items


# --- Lowering to three-address code -------------------------------------------------------------
# Each printed expression is parsed back (``ast``) and flattened into one NumPy operation per line,
# in exactly the order Python would evaluate the printed expression, so results are bit-for-bit
# those of the printed expression.  Identical operations on identical operands are computed once
# per kernel (value numbering), constants are module-level 0-d arrays (a Python float operand costs
# a conversion on every call), and an output element's last operation writes straight into the
# output column (``out=``) instead of through a temporary.

_BINOPS = {ast.Add: ("+", "add"), ast.Sub: ("-", "subtract"), ast.Mult: ("*", "multiply"), ast.Div: ("/", "divide")}
_FOLD = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv}
_CMPOPS = {ast.Lt: ("<", "less"), ast.Gt: (">", "greater"), ast.LtE: ("<=", "less_equal"), ast.GtE: (">=", "greater_equal")}
_UFUNCS = {"sqrt", "sin", "cos", "tan", "arctan2", "arcsin", "arccos", "arctan", "copysign", "maximum", "minimum", "exp", "log", "absolute", "hypot"}


def _const_name(v: float) -> str:
    text = repr(float(v)).replace("-", "m").replace(".", "p").replace("+", "")
    return "_F" + text


class _Op:
    """``dest = text``; ``ufunc``/``args`` when the operation can write into ``out=``."""

    def __init__(self, dest, text, ufunc=None, args=()):
        self.dest, self.text, self.ufunc, self.args = dest, text, ufunc, tuple(args)


class _Lowering:
    def __init__(self) -> None:
        self.count = 0
        self.consts: dict[str, float] = {}
        self.neg_of: dict[str, str] = {}

    def fresh(self) -> str:
        self.count += 1
        return f"_v{self.count}"

    def const(self, v) -> str:
        name = _const_name(v)
        self.consts[name] = float(v)
        return name

    # lower(node) -> ("const", value) | ("name", text), appending operations to self.ops
    def lower(self, node, want=None):
        if isinstance(node, ast.Constant):
            return ("const", node.value)
        if isinstance(node, ast.Name):
            return ("name", self.env.get(node.id, node.id))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            x = self.lower(node.operand)
            if x[0] == "const":
                return ("const", -x[1])
            r = self.emit(("neg", x[1]), f"-{x[1]}", "negative", (x[1],), want)
            self.neg_of[r[1]] = x[1]
            return r
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
            a, b = self.lower(node.left), self.lower(node.right)
            if a[0] == b[0] == "const":
                return ("const", _FOLD[type(node.op)](a[1], b[1]))
            op = type(node.op)
            x, y = self.operand(a), self.operand(b)
            # Negations folded into the sum, exactly: (-p) + y is y - p, x + (-p) is x - p and
            # x - (-p) is x + p in IEEE arithmetic (signed zeros included).  (-p) - y is kept.
            if op is ast.Add and x in self.neg_of:
                op, x, y = ast.Sub, y, self.neg_of[x]
            elif op in (ast.Add, ast.Sub) and y in self.neg_of:
                op, y = (ast.Sub if op is ast.Add else ast.Add), self.neg_of[y]
            sym, uf = _BINOPS[op]
            return self.emit((uf, x, y), f"{x} {sym} {y}", uf, (x, y), want)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            a, b = self.lower(node.left), self.lower(node.right)
            if b == ("const", 2) and a[0] == "name":  # numpy's x**2 is x*x
                return self.emit(("square", a[1]), f"{a[1]} * {a[1]}", "multiply", (a[1], a[1]), want)
            x = self.operand(a)
            y = repr(b[1]) if b[0] == "const" else b[1]
            return self.emit(("pow", x, y), f"{x}**{y}", None, (), want)
        if isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in _CMPOPS:
            x, y = self.operand(self.lower(node.left)), self.operand(self.lower(node.comparators[0]))
            sym, uf = _CMPOPS[type(node.ops[0])]
            return self.emit((uf, x, y), f"{x} {sym} {y}", uf, (x, y), want)
        if isinstance(node, ast.Call):
            func = ast.unparse(node.func)
            if func == "np.logical_or.reduce" and isinstance(node.args[0], ast.Tuple):
                parts = [self.operand(self.lower(e)) for e in node.args[0].elts]
                acc = parts[0]
                for k, p in enumerate(parts[1:]):
                    last = k == len(parts) - 2
                    acc = self.emit(("or", acc, p), f"{acc} | {p}", "logical_or", (acc, p), want if last else None)[1]
                return ("name", acc)
            if func == "abs":
                func = "np.absolute"
            args = []
            for a in node.args:
                if isinstance(a, ast.Tuple):
                    args.append("(" + ", ".join(self.operand(self.lower(e)) for e in a.elts) + ")")
                else:
                    args.append(self.operand(self.lower(a)))
            args += [f"{k.arg}={ast.unparse(k.value)}" for k in node.keywords]
            uf = func[3:] if func.startswith("np.") and func[3:] in _UFUNCS and not node.keywords else None
            text = f"{func}({', '.join(args)})"
            return self.emit(("call", text), text, uf, args if uf else (), want)
        raise NotImplementedError(ast.dump(node))

    def operand(self, x) -> str:
        return self.const(x[1]) if x[0] == "const" else x[1]

    def emit(self, key, text, ufunc, args, want):
        if key in self.memo:
            return ("name", self.memo[key])
        dest = want or self.fresh()
        self.ops.append(_Op(dest, text, ufunc, args))
        self.memo[key] = dest
        return ("name", dest)

    def let(self, target: str, source: str) -> None:
        x = self.lower(ast.parse(source, mode="eval").body, want=target)
        name = self.operand(x)
        if name != target:
            self.env[target] = name

    def body(self, items) -> list:
        """Lower items into a list of _Op and ("if", ...) entries."""
        out = []
        self.ops = out
        for item in items:
            if item[0] == "let":
                self.let(item[1], item[2])
            else:
                _, cond, cond_src, targets, only_else, only_then, general = item
                self.let(cond, cond_src)
                count = cond.replace("_c", "_n")
                cond = self.env.get(cond, cond)
                out.append(_Op(count, f"np.count_nonzero({cond})"))
                paths = []
                for path in (only_else, only_then, general):
                    memo, env = dict(self.memo), dict(self.env)
                    ops = self.body(path)
                    for t in targets:
                        name = self.env.get(t, t)
                        if name != t:
                            ops.append(_Op(t, name))
                    paths.append(ops)
                    self.memo, self.env, self.ops = memo, env, out
                for t in targets:
                    self.env.pop(t, None)
                out.append(("if", count, cond, paths, tuple(targets)))
        return out


_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def _drop_dead(ops, counts) -> bool:
    changed = False
    for i in range(len(ops) - 1, -1, -1):
        op = ops[i]
        if isinstance(op, tuple):
            for path in op[3]:
                changed |= _drop_dead(path, counts)
        elif op.dest not in counts:
            del ops[i]
            changed = True
    return changed


def _names_in(op) -> set:
    if isinstance(op, tuple):
        used = {op[1], op[2]}
        for path in op[3]:
            for inner in path:
                used |= _names_in(inner)
        return used
    return set(_NAME.findall(op.text))


def _uses(ops, counts) -> None:
    for op in ops:
        if isinstance(op, tuple):
            for name in op[1:3]:
                counts[name] = counts.get(name, 0) + 1
            for path in op[3]:
                _uses(path, counts)
        else:
            for name in _NAME.findall(op.text):
                counts[name] = counts.get(name, 0) + 1


def _emit_ops(ops, ind: str, into: dict, keep=frozenset()) -> list[str]:
    """Print ops; a temporary is deleted after its last use, so the next one reuses its memory
    while it is still in cache (otherwise every block would touch a fresh buffer per operation)."""
    defined = set()
    for op in ops:
        if isinstance(op, tuple):
            defined |= set(op[4])
        elif op.dest not in into:
            defined.add(op.dest)
    defined -= keep
    last = {}
    for i, op in enumerate(ops):
        for name in _names_in(op):
            last[name] = i
    lines = []
    for i, op in enumerate(ops):
        if isinstance(op, tuple):
            _, count, cond, (only_else, only_then, general), targets = op
            keep_t = frozenset(targets)
            lines.append(f"{ind}if {count} == 0:")
            lines += _emit_ops(only_else, ind + INDENT, {}, keep_t) or [f"{ind + INDENT}pass"]
            lines.append(f"{ind}elif {count} == {cond}.shape[0]:")
            lines += _emit_ops(only_then, ind + INDENT, {}, keep_t) or [f"{ind + INDENT}pass"]
            lines.append(f"{ind}else:")
            lines += _emit_ops(general, ind + INDENT, {}, keep_t) or [f"{ind + INDENT}pass"]
            born = set(targets)
        elif op.dest in into and op.ufunc:
            lines.append(f"{ind}np.{op.ufunc}({', '.join(op.args)}, out={into.pop(op.dest)})")
            born = set()
        else:
            lines.append(f"{ind}{op.dest} = {op.text}")
            born = {op.dest}
        dead = sorted(n for n in defined if last.get(n, -1) == i or (n in born and n not in last))
        if dead:
            lines.append(f"{ind}del {', '.join(dead)}")
    return lines


def _vector_body(kernel: Kernel, names: _Names, ind: str, out_e, dests) -> tuple[list[str], dict]:
    """Lowered batch body for one block, ending with the writes of ``out_e`` into ``dests``."""
    low = _Lowering()
    low.memo, low.env = {}, {}
    ops = low.body(_vector_items(kernel, names))
    reps, reduced = _cse(out_e, names)
    low.ops = ops
    for s, e in reps:
        low.let(str(s), _vec(e))
    results = []
    for e in reduced:
        x = low.lower(ast.parse(_vec(e), mode="eval").body)
        results.append(x if x[0] == "const" else ("name", low.operand(x)))
    while True:  # drop operations whose value is never used (negations folded away)
        counts: dict = {}
        _uses(ops, counts)
        for x in results:
            if x[0] == "name":
                counts[x[1]] = counts.get(x[1], 0) + 1
        if not _drop_dead(ops, counts):
            break
    top = {op.dest for op in ops if isinstance(op, _Op) and op.ufunc}
    into, tail = {}, []
    for x, dest in zip(results, dests):
        if x[0] == "name" and x[1] in top and counts.get(x[1]) == 1 and x[1] not in into:
            into[x[1]] = dest
        else:
            tail.append(f"{ind}{dest} = {_num(x[1]) if x[0] == 'const' else x[1]}")
    lines = _emit_ops(ops, ind, into, frozenset(x[1] for x in results if x[0] == "name"))
    return lines + tail, low.consts


def _num(v) -> str:
    return repr(v) if not isinstance(v, float) or not v.is_integer() else repr(int(v)) if abs(v) < 1e15 else repr(v)


def _scalar_body(kernel: Kernel, names: _Names, ind: str) -> list[str]:
    lines: list[str] = []
    for group in _groups(kernel.steps):
        if isinstance(group, list):
            lines += _assign([s.target for s in group], [s.expr for s in group], names, _sca, ind)
        elif isinstance(group, Branch):
            lines.append(f"{ind}if {_sca(group.cond)}:")
            lines += _assign(group.targets, group.then, names, _sca, ind + INDENT)
            lines.append(f"{ind}else:")
            lines += _assign(group.targets, group.otherwise, names, _sca, ind + INDENT)
        elif isinstance(group, Pivot):
            keys = ", ".join(_sca(k) for k in group.keys)
            lines.append(f"{ind}_keys = ({keys})")
            lines.append(f"{ind}_k = _keys.index(max(_keys))")
            for j, option in enumerate(group.options):
                head = "if" if j == 0 else "elif" if j < len(group.options) - 1 else "else"
                lines.append(f"{ind}{head} _k == {j}:" if head != "else" else f"{ind}else:")
                lines += _assign(group.targets, option, names, _sca, ind + INDENT)
        else:  # pragma: no cover
            raise TypeError(group)
    return lines


def _output_exprs(kernel: Kernel) -> list:
    return [e for _name, _shape, elems in kernel.outputs for e in elems]


def render_kernel(kernel: Kernel) -> tuple[str, dict[str, float]]:
    """Both functions for one kernel as source text, and the module-level constants they use."""
    ins = [name for name, _, _ in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    clash = {str(s) for _, _, syms in kernel.inputs for s in syms} & set(ins + outs)
    if clash:
        raise ValueError(f"kernel {kernel.name}: symbol names {sorted(clash)} shadow its array arguments")
    shapes = ", ".join(f"{n} {(('n',) + tuple(s))}".replace("'", "") for n, s, _ in kernel.inputs)
    oshapes = ", ".join(f"{n} (n, {math.prod(s)})" if s else f"{n} (n,)" for n, s, _ in kernel.outputs)
    out_e = _output_exprs(kernel)

    v: list[str] = [
        f"def {kernel.name}({', '.join(ins + outs)}):",
        f'{INDENT}"""{kernel.summary}',
        "",
        f"{INDENT}Batch path. Inputs {shapes} (rows flattened C-order); outputs {oshapes}, written in place.",
        f"{INDENT}Derived in ``{kernel.derivation}``.",
        f'{INDENT}"""',
        # Gradual underflow (e.g. squaring 1e-300) only loses digits far below the result's ulp;
        # every other floating-point event still raises under the caller's np.errstate.
        f'{INDENT}with np.errstate(under="ignore"):',
        f"{INDENT * 2}for lo in range(0, {ins[0]}.shape[0], BLOCK):",
        f"{INDENT * 3}hi = lo + BLOCK",
    ]
    ind = INDENT * 3
    for name, shape, syms in kernel.inputs:
        if shape:
            v += [f"{ind}{s} = {name}[lo:hi, {i}]" for i, s in enumerate(syms)]
        else:
            v.append(f"{ind}{syms[0]} = {name}[lo:hi]")
    dests = [f"{name}[lo:hi, {i}]" if shape else f"{name}[lo:hi]" for name, shape, elems in kernel.outputs for i in range(len(elems))]
    body, consts = _vector_body(kernel, _Names(), ind, out_e, dests)
    v += body

    args = [str(s) for _, _, syms in kernel.inputs for s in syms]
    s_lines: list[str] = [
        f"def {kernel.name}_scalar({', '.join(args)}):",
        f'{INDENT}"""{kernel.summary} Single-input path (floats in, one tuple of floats per output)."""',
    ]
    names = _Names()
    s_lines += _scalar_body(kernel, names, INDENT)
    reps, reduced = _cse(out_e, names)
    s_lines += [f"{INDENT}{s} = {_sca(e)}" for s, e in reps]
    groups, k = [], 0
    for _name, _shape, elems in kernel.outputs:
        items = [_sca(reduced[k + i]) for i in range(len(elems))]
        k += len(elems)
        groups.append("(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")")
    s_lines.append(f"{INDENT}return " + ", ".join(groups) + ("," if len(groups) == 1 else ""))
    return "\n".join(v) + "\n\n\n" + "\n".join(s_lines) + "\n", consts
