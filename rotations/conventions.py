"""The one table of Euler conventions: the 24 axis sequences, how they are spelled, parsed and reversed.

Everything that enumerates or parses a sequence reads this module: the SymPy derivation of the 24
kernels (:mod:`rotations.derivations.euler_seq`), the public functions (:mod:`rotations.functions`),
:class:`rotations.Rotation`, the accuracy search and the benchmark.  Spelling is scipy's: lowercase
letters are rotations about the fixed axes (extrinsic), uppercase about the moving axes (intrinsic).
Intrinsic ``'IJK'`` with angles ``(a, b, c)`` is extrinsic ``'kji'`` with ``(c, b, a)``, so the kernels
are derived for the 12 extrinsic sequences (plus, for extraction, the 12 intrinsic ones, whose third
angle is the one zeroed at gimbal lock).

>>> from rotations import conventions
>>> len(conventions.SEQUENCES), conventions.to_extrinsic("ZYX"), conventions.is_proper("zxz")
(24, 'xyz', True)
"""
from __future__ import annotations

AXES = "xyz"
#: Axis letter (either case) -> index of the coordinate it rotates about.
AXIS_INDEX = {**{c: i for i, c in enumerate(AXES)}, **{c.upper(): i for i, c in enumerate(AXES)}}
#: The 12 extrinsic sequences, no axis twice in a row, in ``itertools.product`` order.
EXTRINSIC: tuple[str, ...] = tuple(a + b + c for a in AXES for b in AXES for c in AXES if a != b and b != c)
#: The same 12 about the moving axes.
INTRINSIC: tuple[str, ...] = tuple(s.upper() for s in EXTRINSIC)
#: All 24: the extrinsic ones, then the intrinsic ones.
SEQUENCES: tuple[str, ...] = EXTRINSIC + INTRINSIC
#: The book's convention ``R = Rz(gamma) Ry(beta) Rx(alpha)``, scipy's extrinsic ``'xyz'``; the functions' default.
DEFAULT = "xyz"
#: The 24 with the default first (the accuracy search's ``seq`` parameter is an index into it).
DEFAULT_FIRST: tuple[str, ...] = (DEFAULT,) + tuple(s for s in SEQUENCES if s != DEFAULT)
#: How a valid three-axis sequence is described in error messages.
HELP = "three axes from 'xyz' (extrinsic) or 'XYZ' (intrinsic), no axis twice in a row, e.g. 'xyz', 'ZYX', 'zxz'"


def to_extrinsic(seq: str) -> str:
    """The extrinsic sequence with the same matrix as ``seq`` (angles reversed): itself if lowercase."""
    return seq.lower()[::-1] if seq.isupper() else seq


#: Sequence -> its extrinsic equivalent, for the 24 the functions accept.
_EXTRINSIC_OF = {s: to_extrinsic(s) for s in SEQUENCES}


def is_proper(seq: str) -> bool:
    """Whether ``seq`` is a proper Euler sequence (first axis = last axis), e.g. ``'zxz'``."""
    return seq[0].lower() == seq[2].lower()


def parse(seq: object) -> str:
    """The extrinsic sequence the kernels take for one of the 24 ``seq``; TypeError/ValueError otherwise."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a str ({HELP}), got {type(seq).__name__}")
    ext = _EXTRINSIC_OF.get(seq)
    if ext is None:
        raise ValueError(f"seq must be {HELP}; got {seq!r}")
    return ext


def parse_axes(seq: object) -> tuple[tuple[int, ...], bool]:
    """Axis indices and intrinsic-ness of one to three axes (the ``Rotation`` methods' ``seq``, as scipy's)."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a string such as 'xyz', got {type(seq).__name__}")
    if not 1 <= len(seq) <= 3 or not (set(seq) <= set(AXES) or set(seq) <= set(AXES.upper())):
        raise ValueError(f"seq must be 1 to 3 axes, all from 'xyz' (extrinsic) or all from 'XYZ' (intrinsic), got {seq!r}")
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError(f"seq must not repeat an axis in a row, got {seq!r}")
    return tuple(AXIS_INDEX[c] for c in seq), seq.isupper()


def kernel_name(base: str, ext: str) -> str:
    """The generated kernel of ``base`` (``'euler_to_matrix'``, ...) for the extrinsic sequence ``ext``:
    ``euler.py``'s own for the default sequence's matrix kernels, ``euler_seq.py``'s otherwise."""
    return base if ext == DEFAULT and base in ("euler_to_matrix", "matrix_to_euler") else f"{base}_{ext}"


def extraction_kernel(base: str, seq: str) -> str:
    """The kernel extracting the angles of ``seq`` (checked): an intrinsic sequence has its own (angles in
    its order, its third angle zeroed at gimbal lock), not the reversed extrinsic one's."""
    ext = parse(seq)
    return kernel_name(base, ext) if ext == seq else f"{base}_{seq}"


def to_intrinsic(ext: str) -> str:
    """The intrinsic sequence with the same matrix as the extrinsic ``ext`` (angles reversed): ``'xyz'`` -> ``'ZYX'``."""
    return ext[::-1].upper()
