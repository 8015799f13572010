"""Parse a SymPy expression sent by a worker (its ``srepr``) without ``eval``.

Only literals and calls of a fixed list of SymPy constructors are accepted, with constant keyword
arguments (a Symbol's assumptions, a Float's precision). Sizes are bounded before SymPy evaluates
anything (integer digits, exponents of exact powers, factorial arguments, node count), so that an
answer cannot make the grader compute a huge number. ``rewrite`` turns sinc, sec, csc and cot into
sin and cos, the forms the tests compare with.
"""
from __future__ import annotations

import ast

import sympy as sp
from sympy.functions.elementary.piecewise import ExprCondPair

MAX_CHARS = 2_000_000
MAX_NODES = 200_000
MAX_DIGITS = 400
MAX_EXPONENT = 1000


class NotPlainData(ValueError):
    """An answer that is not plain data."""


_FUNCS = {name: getattr(sp, name) for name in (
    "Symbol", "Integer", "Rational", "Float", "Add", "Mul", "Pow", "sin", "cos", "tan", "cot", "sec", "csc",
    "asin", "acos", "atan", "atan2", "acot", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "exp", "log",
    "sqrt", "Abs", "sign", "sinc", "factorial", "Piecewise", "Eq", "Ne", "Lt", "Le", "Gt",
    "Ge", "StrictLessThan", "StrictGreaterThan", "LessThan", "GreaterThan", "Unequality", "Equality",
    "And", "Or", "Not", "Max", "Min", "re", "im", "conjugate", "floor", "ceiling", "Tuple",
    "MutableDenseMatrix", "ImmutableDenseMatrix", "Matrix", "Heaviside", "binomial",
)}
_FUNCS["ExprCondPair"] = ExprCondPair
_NAMES = {"pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo, "zoo": sp.zoo, "nan": sp.nan,
          "true": sp.true, "false": sp.false, "None": None, "True": True, "False": False}
_NULLARY = {"Pi": sp.pi, "Exp1": sp.E, "ImaginaryUnit": sp.I, "Infinity": sp.oo, "NegativeInfinity": -sp.oo,
            "Zero": sp.Integer(0), "One": sp.Integer(1), "NegativeOne": sp.Integer(-1), "BooleanTrue": sp.true,
            "BooleanFalse": sp.false, "NaN": sp.nan, "ComplexInfinity": sp.zoo}
_ASSUMPTIONS = {"real", "positive", "negative", "nonnegative", "nonpositive", "integer", "rational", "finite",
                "complex", "commutative", "nonzero", "zero", "odd", "even", "prime", "imaginary", "extended_real",
                "extended_positive", "extended_negative", "extended_nonnegative", "extended_nonpositive",
                "extended_nonzero", "infinite", "algebraic", "transcendental", "irrational", "composite",
                "noninteger", "hermitian", "antihermitian"}


def parse(text: str):
    if not isinstance(text, str) or len(text) > MAX_CHARS:
        raise NotPlainData("SymPy answer too long")
    try:
        tree = ast.parse(text, mode="eval")
    except (SyntaxError, RecursionError, MemoryError, ValueError) as e:
        raise NotPlainData(f"SymPy answer does not parse: {type(e).__name__}") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise NotPlainData("SymPy answer too large")
    try:
        return rewrite(_build(tree.body, 0))
    except NotPlainData:
        raise
    except RecursionError:
        raise NotPlainData("SymPy answer nested too deeply") from None
    except Exception as e:  # SymPy refusing the arguments: not a valid expression
        raise NotPlainData(f"not a SymPy expression: {type(e).__name__}: {str(e)[:200]}") from None


def _const(node):
    if isinstance(node, ast.Constant) and type(node.value) in (int, float, str, bool) or (
            isinstance(node, ast.Constant) and node.value is None):
        if type(node.value) is int and len(str(abs(node.value))) > MAX_DIGITS:
            raise NotPlainData("integer too long")
        if type(node.value) is str and len(node.value) > 10_000:
            raise NotPlainData("string too long")
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        value = _const(node.operand)
        if type(value) in (int, float):
            return -value
    raise NotPlainData(f"not a constant: {type(node).__name__}")


def _build(node, depth):
    if depth > 200:
        raise NotPlainData("SymPy answer nested too deeply")
    if isinstance(node, (ast.Constant, ast.UnaryOp)):
        return _const(node)
    if isinstance(node, ast.Name):
        if node.id in _NAMES:
            return _NAMES[node.id]
        raise NotPlainData(f"unknown name {node.id!r}")
    if isinstance(node, (ast.List, ast.Tuple)):
        items = [_build(e, depth + 1) for e in node.elts]
        return items if isinstance(node, ast.List) else tuple(items)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
        name = node.func.id
        if name in _NULLARY and not node.args and not node.keywords:
            return _NULLARY[name]
        if name not in _FUNCS:
            raise NotPlainData(f"{name}() is not accepted in an answer")
        args = [_build(a, depth + 1) for a in node.args]
        kwargs = {}
        for kw in node.keywords:
            if kw.arg is None:
                raise NotPlainData("no ** in an answer")
            value = _const(kw.value)
            if name == "Symbol" and (kw.arg not in _ASSUMPTIONS or type(value) is not bool):
                raise NotPlainData(f"Symbol assumption {kw.arg}={value!r} is not accepted")
            if name == "Float" and (kw.arg != "precision" or type(value) is not int or not 1 <= value <= 1000):
                raise NotPlainData("Float takes only precision=<bits>")
            if name not in ("Symbol", "Float"):
                raise NotPlainData(f"{name}() takes no keywords in an answer")
            kwargs[kw.arg] = value
        if name == "Symbol" and (len(args) != 1 or type(args[0]) is not str):
            raise NotPlainData("Symbol takes one name")
        if name == "Float" and (len(args) != 1 or type(args[0]) not in (str, int, float) or len(str(args[0])) > 500):
            raise NotPlainData("Float takes one number")
        if name == "Pow" and len(args) == 2:
            base, exponent = (sp.sympify(a) for a in args)
            if exponent.is_Number and abs(exponent) > MAX_EXPONENT and base.is_Number and abs(base) != 1:
                raise NotPlainData("exponent too large")
        if name in ("factorial", "binomial") and any(sp.sympify(a).is_Number and abs(sp.sympify(a)) > MAX_EXPONENT
                                                     for a in args):
            raise NotPlainData("factorial argument too large")
        return _FUNCS[name](*args, **kwargs)
    raise NotPlainData(f"{type(node).__name__} is not accepted in an answer")


def rewrite(expr):
    """sinc, sec, csc and cot in terms of sin and cos: exact closed forms compare as such."""
    if isinstance(expr, tuple):
        return tuple(rewrite(e) for e in expr)
    if isinstance(expr, list):
        return [rewrite(e) for e in expr]
    if not isinstance(expr, (sp.Basic, sp.MatrixBase)):
        return expr
    rules = {sp.sinc: lambda x: sp.sin(x) / x, sp.sec: lambda x: 1 / sp.cos(x),
             sp.csc: lambda x: 1 / sp.sin(x), sp.cot: lambda x: sp.cos(x) / sp.sin(x)}
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(rewrite)
    for f, g in rules.items():
        expr = expr.replace(f, g)
    return expr
