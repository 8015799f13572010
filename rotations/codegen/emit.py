"""Print a :class:`~rotations.derivations.kernel.Kernel` as two Python functions.

* ``name(inputs..., outputs...)`` — the batch path: arguments are C-contiguous float64 arrays of
  shape ``(n, k)``; it walks them in blocks of :data:`BLOCK` rows so that every temporary stays in
  cache, and writes the outputs in place.
* ``name_scalar(*floats)`` — the single-input path: the same expressions printed for :mod:`math`,
  with plain ``if`` for branches, returning one tuple of floats per output.

Both are printed from the same SymPy expressions after the same ``cse``.
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from ..derivations.kernel import Branch, Kernel, Let, Pivot

#: Rows per block in the batch path: ~8k rows keep a kernel's temporaries inside L2.
BLOCK = 8192
INDENT = "    "


class _VectorPrinter(NumPyPrinter):
    def _print_Relational(self, expr):  # plain operators: elementwise on arrays
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) > 2 else str(int(expr))

    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 200)}"
        if expr.exp == 2:
            return f"{self.parenthesize(expr.base, 200)}**2" if not expr.base.is_Symbol else f"{self._print(expr.base)}**2"
        return super()._print_Pow(expr, rational=rational)


class _ScalarPrinter(PythonCodePrinter):
    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 200)}"
        return super()._print_Pow(expr, rational=rational)

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) > 2 else str(int(expr))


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


def _vector_body(kernel: Kernel, names: _Names, ind: str) -> list[str]:
    lines: list[str] = []
    n_cond = 0
    for group in _groups(kernel.steps):
        if isinstance(group, list):
            lines += _assign([s.target for s in group], [s.expr for s in group], names, _vec, ind)
        elif isinstance(group, Branch):
            n_cond += 1
            cond = f"_c{n_cond}"
            lines.append(f"{ind}{cond} = {_vec(group.cond)}")
            then, tmap = _guarded(group.then, group.guard_then, "_t")
            other, emap = _guarded(group.otherwise, group.guard_else, "_e")
            for (g, safe), gs in zip(group.guard_then, tmap.values()):
                lines.append(f"{ind}{gs} = np.where({cond}, {g}, {_vec(safe)})")
            for (g, safe), gs in zip(group.guard_else, emap.values()):
                lines.append(f"{ind}{gs} = np.where({cond}, {_vec(safe)}, {g})")
            t_names = [sp.Symbol(f"{t}_then") for t in group.targets]
            e_names = [sp.Symbol(f"{t}_else") for t in group.targets]
            lines += _assign(t_names, then, names, _vec, ind)
            lines += _assign(e_names, other, names, _vec, ind)
            lines += [f"{ind}{t} = np.where({cond}, {a}, {b})" for t, a, b in zip(group.targets, t_names, e_names)]
        elif isinstance(group, Pivot):
            n_cond += 1
            idx = f"_k{n_cond}"
            keys = ", ".join(_vec(k) for k in group.keys)
            lines.append(f"{ind}{idx} = np.argmax(np.stack(({keys})), axis=0)")
            for i, t in enumerate(group.targets):
                opts = ", ".join(_vec(o[i]) for o in group.options)
                lines.append(f"{ind}{t} = np.choose({idx}, ({opts}))")
        else:  # pragma: no cover - the spec types are closed
            raise TypeError(group)
    return lines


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


def _flat_outputs(kernel: Kernel):
    targets, exprs = [], []
    for name, _shape, elems in kernel.outputs:
        for i, e in enumerate(elems):
            targets.append(sp.Symbol(f"{name}_{i}"))
            exprs.append(e)
    return targets, exprs


def _width(shape) -> int:
    size = 1
    for d in shape:
        size *= d
    return size


def render_kernel(kernel: Kernel) -> str:
    """Both functions for one kernel, as source text."""
    ins = [name for name, _, _ in kernel.inputs]
    outs = [name for name, _, _ in kernel.outputs]
    clash = {str(s) for _, _, syms in kernel.inputs for s in syms} & set(ins + outs)
    if clash:
        raise ValueError(f"kernel {kernel.name}: symbol names {sorted(clash)} shadow its array arguments")
    shapes = ", ".join(f"{n} {(('n',) + tuple(s))}".replace("'", "") for n, s, _ in kernel.inputs)
    oshapes = ", ".join(f"{n} (n, {_width(s)})" if s else f"{n} (n,)" for n, s, _ in kernel.outputs)
    out_t, out_e = _flat_outputs(kernel)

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
    names = _Names()
    v += _vector_body(kernel, names, ind)
    reps, reduced = _cse(out_e, names)
    v += [f"{ind}{s} = {_vec(e)}" for s, e in reps]
    k = 0
    for name, shape, elems in kernel.outputs:
        for i in range(len(elems)):
            dest = f"{name}[lo:hi, {i}]" if shape else f"{name}[lo:hi]"
            v.append(f"{ind}{dest} = {_vec(reduced[k])}")
            k += 1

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
    return "\n".join(v) + "\n\n\n" + "\n".join(s_lines) + "\n"
