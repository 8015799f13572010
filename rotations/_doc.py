"""The Parameters, Returns and Raises sections of the public functions' docstrings, rendered from the
records their runners are built from: each argument's name, shape and rules (:mod:`rotations.spec`,
whose rules say what they ask and what they refuse) and each output's shape.  A function states by
hand only what no record holds: its summary, what an argument means, its options and its examples.
"""
from __future__ import annotations

import math
import textwrap
from collections.abc import Callable, Sequence
from typing import TypeVar

from . import generated
from .spec import Arg, Finite, IsRotation, NonZero, NormBelow, Rescaled, Rule, Signature

F = TypeVar("F", bound=Callable[..., object])

_WIDTH = 104
_ATOL_DOC = "atol : float, optional\n        Tolerance of the rotation check (default :data:`ATOL`)."


def signature(kernel: str) -> Signature:
    """The generated kernel ``kernel``'s records (``KeyError`` if no generated module has it)."""
    if kernel not in generated.KERNEL_MODULES:
        raise KeyError(f"no generated kernel is named {kernel!r}")
    sig: Signature = generated.SIGNATURES[kernel]  # the records only: no kernel is loaded
    return sig


def requirement(rule: Rule) -> str:
    """What ``rule`` asks of an input, for its Parameters entry.  Written here rather than beside each
    rule's predicate in spec.py: the generated modules' headers hash spec.py, so that a word changed
    there would recompile every kernel."""
    if isinstance(rule, Finite):
        if rule.bound == math.inf:
            return "finite"
        return f"entries of magnitude below ``{rule.bound:g}``" + (f" ({rule.reason})" if rule.reason else "")
    if isinstance(rule, NonZero):
        return "non-zero"
    if isinstance(rule, IsRotation):
        return "finite, and within ``atol`` of a rotation: ``|R R^T - I|_F <= atol`` and ``det R > 0``"
    if isinstance(rule, NormBelow):
        return f"norm below ``{rule.bound!r}`` (tested as ``x.x < {rule.param!r}`` in float64)"
    if isinstance(rule, Rescaled):
        return "any scale (tiny or huge ones are rescaled exactly first)"
    raise TypeError(f"rotations._doc does not document the rule {rule!r}: add what it asks and refuses")


def refusals(rule: Rule) -> tuple[tuple[str, str], ...]:
    """How the inputs ``rule`` refuses are described under Raises: ``("has", "a NaN/inf entry")``,
    ``("is", "all zeros")``; none for a rule that refuses nothing (a transform)."""
    if isinstance(rule, Finite):
        return (("has", "a NaN/inf entry"),) + (() if rule.bound == math.inf else (("has", f"an entry of magnitude ``>= {rule.bound:g}``"),))
    if isinstance(rule, NonZero):
        return (("is", "all zeros"),)
    if isinstance(rule, IsRotation):
        return (("is", "not a rotation (the message gives the index of the first bad one of a batch)"),)
    if isinstance(rule, NormBelow):
        return (("has", f"a norm ``>= {rule.bound!r}``"),)
    if isinstance(rule, Rescaled):
        return ()
    raise TypeError(f"rotations._doc does not document the rule {rule!r}: add what it asks and refuses")


def _shape(trailing: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"


def _join(items: Sequence[str]) -> str:
    """``a``, ``a or b``, ``a, b or c``."""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " or " + items[-1]


def _entry(head: str, text: str) -> list[str]:
    return [f"    {head}", *textwrap.wrap(text, _WIDTH, initial_indent=" " * 8, subsequent_indent=" " * 8, break_on_hyphens=False)]


def _groups(args: Sequence[Arg], meaning: dict[str, str]) -> list[tuple[list[Arg], str]]:
    """Arguments documented together (``p, q``: one meaning for the names listed in one key, which must
    share shape and rules), each with its meaning."""
    by_name = {a.name: a for a in args}
    groups = []
    for key, text in meaning.items():
        members = [by_name[n] for n in key.split(", ")]
        if any((m.shape, m.rules) != (members[0].shape, members[0].rules) for m in members):
            raise ValueError(f"{key}: arguments documented together must share shape and rules")
        groups.append((members, text))
    listed = [a.name for members, _ in groups for a in members]
    if sorted(listed) != sorted(by_name):
        raise ValueError(f"meaning= must describe each of {sorted(by_name)} once, got {listed}")
    return groups


def _parameter(members: list[Arg], text: str, several: bool) -> list[str]:
    arg = members[0]
    # a rule implied by another that already says it (IsRotation's "finite") is not said twice
    asks = [requirement(r) for r in arg.rules if requirement(r)
            and not any(o is not r and o.implies(r) and requirement(r) in requirement(o) for o in arg.rules)]
    body = text + (": " + ", ".join(asks) if asks else "") + "."
    if several:
        body += " Batch shapes broadcast with the other arguments'."
    return _entry(f"{', '.join(a.name for a in members)} : array_like, shape {_shape(arg.shape)}", body)


def _refused(members: list[Arg]) -> str:
    arg = members[0]
    has, is_ = ["the wrong shape"], list[str]()
    for rule in arg.rules:
        for verb, what in refusals(rule):
            (has if verb == "has" else is_).append(what)
    return f"{_join([f'``{a.name}``' for a in members])} has {_join(has)}" + (f" or is {_join(is_)}" if is_ else "")


def _returns(sig: Signature) -> list[str]:
    def one(shape: tuple[int, ...]) -> str:
        return f"ndarray, shape {_shape(shape)}" + ("" if shape else ", or ``np.float64`` for a single input")

    if len(sig.outputs) == 1:
        return [f"    {one(sig.outputs[0][1])}"]
    return [f"    {name} : {one(shape)}" for name, shape in sig.outputs]


def sections(sig: Signature, meaning: dict[str, str], *, options: str = "", option_errors: tuple[str, str] = ("", ""),
             errors: Sequence[str] = (), returns: str = "") -> str:
    """The three numpydoc sections of a function over ``sig``'s arguments, indented for a docstring.

    ``meaning``: what each argument (or ``"p, q"``, documented together) is, before its rules'
    requirements; ``options``: the entries of the parameters that follow the arrays (as written);
    ``option_errors``: their ValueError and TypeError clauses; ``errors``: further ValueError clauses
    (a check of the function's own); ``returns``: the Returns section's text, where the outputs'
    records do not say it."""
    args = sig.inputs
    several = len(args) > 1
    lines = ["    Parameters", "    ----------"]
    groups = _groups(args, meaning)
    for members, text in groups:
        lines += _parameter(members, text, several)
    if options:
        lines += ["    " + options.strip("\n")]
    if sig.uses_atol:
        lines += ["    " + _ATOL_DOC]
    lines += ["", "    Returns", "    -------", *(["    " + returns] if returns else _returns(sig))]
    value = [_refused(members) for members, _ in groups] + list(errors)
    if several:
        value.append("the batch shapes do not broadcast")
    if sig.uses_atol:
        value.append("``atol`` is negative or not finite")
    if option_errors[0]:
        value.append(option_errors[0])
    arrays = _join([f"``{a.name}``" for a in args])
    if sig.uses_atol:
        type_text = f"If {_join([f'``{a.name}``' for a in args] + ['``atol``'])} is not real numeric, or {arrays} is a masked array"
    else:
        type_text = f"If {arrays} is not real numeric or is a masked array"
    if option_errors[1]:
        type_text += f"; if {option_errors[1]}"
    lines += ["", "    Raises", "    ------"]
    lines += _entry("ValueError", "If " + "; if ".join(value) + ".")
    lines += _entry("TypeError", type_text + ".")
    return "\n".join(lines) + "\n"


def documented(kernel: str | Sequence[Arg], meaning: dict[str, str], **kwargs: object) -> Callable[[F], F]:
    """Decorate a public function whose docstring holds its summary and examples: its Parameters,
    Returns and Raises are rendered from the records of ``kernel`` (a generated kernel's name, or the
    argument records of a function that is not one kernel) and put before its Examples."""

    def decorate(fn: F) -> F:
        try:
            sig = signature(kernel) if isinstance(kernel, str) else Signature(inputs=tuple(kernel), outputs=())
        except KeyError:  # generated files older than a new kernel: `python -m rotations.codegen` must still run
            return fn
        text = sections(sig, meaning, **kwargs)  # type: ignore[arg-type]
        doc = fn.__doc__ or ""
        at = doc.find("\n    Examples\n")
        fn.__doc__ = (doc.rstrip() + "\n\n" + text) if at < 0 else doc[:at].rstrip() + "\n\n" + text + doc[at:]
        return fn

    return decorate
