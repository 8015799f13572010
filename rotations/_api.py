"""The machinery behind every public function: one :class:`Runner` per generated kernel.

A runner is built from its kernel's :class:`~rotations.spec.Signature` (printed into the
generated module from the derivation's Kernel spec).  A call converts the arguments, applies each
argument's rules (:mod:`rotations.spec`) and runs one of the kernel's two printed paths:

* a single input (a float64 array of the argument's shape, or plain nested lists of floats) — one
  compiled call, the generated ``*_single`` function: the rules' compiled screen on that one row
  and the printed scalar formula, writing into outputs of their own shapes (the whole public call
  costs about a microsecond).  An input the screen does not pass goes to the rules' Python
  predicates (which raise with their message, or transform it) and the ``*_scalar`` function
  compiled;
* a batch — the compiled batch function, one part of the rows per thread, writing into
  preallocated outputs and screening each block of rows against the rules in the same pass; a row
  that fails sends the call to the raising path (every rule over the whole batch, then the kernel).

Either path raises the rule's own message, naming the argument (and the index of the first bad row
in a batch).  No numerics live here.
"""
from __future__ import annotations

import dataclasses
import math
import numbers
from types import ModuleType
from typing import TYPE_CHECKING, Any

import numpy as np

from . import generated
from ._jit import jit
from ._screens import SCREEN_ROWS, _screen, apply_batch, apply_single, screen
from ._threads import get_num_threads, run_parts
from .spec import ATOL, FINITE, Arg

if TYPE_CHECKING:
    from numpy.typing import NDArray

_F64 = np.float64
#: The dtype the compiled single path takes without conversion (:func:`_as_is`).
_F64_DTYPE = np.dtype(np.float64)
#: Python ints beyond this magnitude are left to NumPy's conversion (the fast path takes exact ones).
_INT_LIMIT = 2**62


#: The unit of a thread's part of a batch (a multiple of the kernels' BLOCK, so that splitting does
#: not move a block boundary).
CHUNK_ROWS = 8192
#: Rows each thread gets at least: smaller batches run on one thread.  Measured on this 2-core machine
#: (idle): 2 threads over 1 at 8704 rows split 8192 + 512, 0.86-0.99x; at 12288 rows (8192 + 4096)
#: 1.17-1.39x; at 16384 rows (8192 + 8192) 1.20-1.63x; at 10^6 rows 1.90-1.94x.
THREAD_MIN_ROWS = 8192


def part_bounds(n: int) -> list[int]:
    """Row bounds of the parts of an ``n``-row batch, one per thread, at multiples of ``CHUNK_ROWS``."""
    parts = max(1, min(get_num_threads(), n // THREAD_MIN_ROWS))
    chunks = -(-n // CHUNK_ROWS)
    return [min(n, (chunks * k // parts) * CHUNK_ROWS) for k in range(parts)] + [n]


def _read_only(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """A read-only view of ``a`` (no copy): how every kernel input is passed."""
    v = a.view()
    v.flags.writeable = False
    return v


def _writable_c(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """``a``, or a copy of it where it is not a writable aligned C-contiguous array: the one layout
    the rules' compiled screens (rotations.spec) see, on the raising path (a copy costs little there)."""
    f = a.flags
    return a if f.c_contiguous and f.writeable and f.aligned else np.array(a, order="C")


def _canonical(a: NDArray[np.float64]) -> bool:
    """Whether ``a`` can be passed as a kernel input as it is: C-contiguous and aligned (read-only or not)."""
    return bool(a.flags.c_contiguous and a.flags.aligned)


def run_rows(kernel: Any, ins: list[NDArray[np.float64]], outs: list[NDArray[np.float64]], atol: float = ATOL, threads: bool = True) -> int:
    """``kernel(*ins, *outs, atol)`` on rows (a batch kernel), one part per thread; the number of
    rows that failed its screen.

    Every input reaches the compiled kernel as one type, a read-only C-contiguous float64 array, and
    ``atol`` as a float: numba compiles a function once per argument type, and an input's layout
    (C or Fortran order, strided, broadcast, read-only) is part of its type, so that each layout a
    caller passed used to compile the kernel again (10-29 s on a loaded 2-core machine, and in every
    process of a read-only install).  A C-contiguous input is passed as a read-only view; any other
    is copied, ``CHUNK_ROWS`` rows at a time, into a buffer of the part (a broadcast input is not
    materialised whole).  Chunks start at multiples of ``CHUNK_ROWS``, a multiple of the kernels'
    BLOCK: the rows are computed exactly as in one call."""
    n = ins[0].shape[0] if ins else outs[0].shape[0]
    direct = all(_canonical(a) for a in ins)
    views = [_read_only(a) if _canonical(a) else a for a in ins]

    def part(lo: int, hi: int) -> int:
        if direct:
            return int(kernel(*[a[lo:hi] for a in views], *[o[lo:hi] for o in outs], atol))
        bufs = [None if _canonical(a) else np.empty((min(CHUNK_ROWS, hi - lo),) + a.shape[1:]) for a in ins]
        bad = 0
        for s in range(lo, hi, CHUNK_ROWS):
            e = min(hi, s + CHUNK_ROWS)
            args = []
            for a, b in zip(views, bufs):
                if b is None:
                    args.append(a[s:e])
                else:
                    b[: e - s] = a[s:e]
                    args.append(_read_only(b[: e - s]))
            bad += int(kernel(*args, *[o[s:e] for o in outs], atol))
        return bad

    bounds = part_bounds(n) if threads else [0, n]
    if len(bounds) == 2:
        return part(0, n)
    counts: list[int] = []

    def work(lo: int, hi: int) -> bool:
        counts.append(part(lo, hi))
        return True

    run_parts(work, bounds)
    return sum(counts)


def sum_rows(sums: Any, ins: list[NDArray[np.float64]], k: int, block: int) -> NDArray[np.float64]:
    """The ``(k, ceil(n / block))`` partial sums of a summed kernel's path (``<name>_sums``), its
    inputs passed as :func:`run_rows` passes them (one compiled type): a non-contiguous one in chunks
    of ``CHUNK_ROWS`` rows, a multiple of ``block``, so that the partials are those of one call."""
    n = ins[0].shape[0]
    partial = np.empty((k, -(-n // block)))
    if all(_canonical(a) for a in ins):
        sums(*[_read_only(a) for a in ins], partial)
        return partial
    for s in range(0, n, CHUNK_ROWS):
        e = min(n, s + CHUNK_ROWS)
        args = [_read_only(a[s:e]) if _canonical(a) else _read_only(np.ascontiguousarray(a[s:e])) for a in ins]
        p = np.empty((k, -(-(e - s) // block)))
        sums(*args, p)
        partial[:, s // block : s // block + p.shape[1]] = p
    return partial


def _shape_text(trailing: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"


def _real_objects(arr: NDArray[Any]) -> bool:
    """Whether an object array holds only real numbers (Python ints too large for int64, floats)."""
    return all(isinstance(v, (numbers.Real, np.number)) and not isinstance(v, (bool, np.bool_, np.complexfloating)) for v in arr.flat)


def as_real(x: object, name: str, trailing: tuple[int, ...]) -> NDArray[np.float64]:
    """``x`` as a float64 array whose last dimensions are ``trailing`` (no finiteness check).

    Refuses non-numeric input and masked arrays (``TypeError``: a mask would be silently dropped)
    and wrong shapes (``ValueError``), naming ``name``."""
    if type(x) is np.ndarray and x.dtype == _F64:
        arr = x
    else:
        if isinstance(x, np.ma.MaskedArray) or (isinstance(x, (list, tuple)) and any(isinstance(v, np.ma.MaskedArray) for v in x)):
            raise TypeError(f"{name} must not be a masked array (its mask would be ignored); pass x.filled(...) or x.compressed()")
        if isinstance(x, (str, bytes)) or x is None:
            raise TypeError(f"{name} must be a real numeric array, got {type(x).__name__}")
        try:
            arr = np.asarray(x)
        except ValueError as exc:  # ragged nesting
            raise ValueError(f"{name} must be a rectangular array of shape {_shape_text(trailing)}: {exc}") from None
        if arr.dtype == object and arr.size and _real_objects(arr):
            try:  # integers beyond int64 (10**20): exact Python ints, converted as float() would
                arr = arr.astype(_F64)
            except OverflowError:
                raise ValueError(f"{name} has an entry too large for a float") from None
        if arr.dtype.kind not in "iuf":
            if arr.dtype == object and arr.ndim == 0:  # not an array at all (a Rotation, any object)
                raise TypeError(f"{name} must be a real numeric array, got {type(x).__name__}")
            raise TypeError(f"{name} must hold real numbers, got dtype {arr.dtype}")
        arr = arr.astype(_F64, copy=False)
    nt = len(trailing)
    if arr.ndim < nt or arr.shape[arr.ndim - nt :] != trailing:
        raise ValueError(f"{name} must have shape {_shape_text(trailing)}, got {arr.shape}")
    return arr


def check_atol(atol: object) -> float:
    """``atol`` as a float: a real number (a 0-d array too), finite and non-negative."""
    if type(atol) is float and 0.0 <= atol < math.inf:
        return atol
    if isinstance(atol, np.ndarray) and atol.ndim == 0:
        atol = atol[()]
    if isinstance(atol, (bool, np.bool_)) or not isinstance(atol, numbers.Real):
        raise TypeError(f"atol must be a real number, got {type(atol).__name__}")
    try:
        value = float(atol)
    except OverflowError:  # an int beyond float's range (10**400): not finite as a float
        value = math.inf
    if not 0.0 <= value < math.inf:
        raise ValueError(f"atol must be a finite non-negative number, got {short_repr(atol)}")
    return value


def short_repr(x: object, limit: int = 40) -> str:
    """``repr(x)`` cut to about ``limit`` characters (a 400-digit int in a message is no help)."""
    text = repr(x)
    return text if len(text) <= limit else f"{text[: limit // 2]}...{text[-8:]} ({len(text)} characters)"


def _plain(x: object, t: tuple[int, ...]) -> list[float] | None:
    """``x`` as a list of floats if it is one plain single input of trailing shape ``t``, else None.

    Plain means a float64 array of exactly that shape, or (nested) lists/tuples of Python floats or
    small ints with exactly that nesting; anything else takes the array path, which decides."""
    if type(x) is np.ndarray:
        if x.shape != t or not (x.dtype is _F64_DTYPE or x.dtype == _F64):
            return None
        return x.tolist() if x.ndim == 1 else x.ravel().tolist()
    if not t:
        if type(x) is float or type(x) is _F64 or (type(x) is int and -_INT_LIMIT < x < _INT_LIMIT):
            return [float(x)]
        return None
    if (type(x) is not list and type(x) is not tuple) or len(x) != t[0]:
        return None
    if len(t) > 1:
        vals: list[float] = []
        for row in x:
            r = _plain(row, t[1:])
            if r is None:
                return None
            vals += r
        return vals
    vals = []
    for v in x:
        if type(v) is float or type(v) is _F64 or (type(v) is int and -_INT_LIMIT < v < _INT_LIMIT):
            vals.append(float(v))
        else:
            return None
    return vals


def _pack(results: tuple[tuple[float, ...], ...], out_shapes: tuple[tuple[int, ...], ...]) -> Any:
    """Single-path results (one tuple of floats per output) as arrays / scalars, unwrapped if one."""
    outs = [np.array(r, dtype=_F64).reshape(s) if s else _F64(r[0]) for r, s in zip(results, out_shapes)]
    return outs[0] if len(outs) == 1 else tuple(outs)


def _rows(a: NDArray[np.float64], n: int, arg: Arg) -> NDArray[np.float64]:
    """``a`` as the ``(n, k)`` (or ``(n,)``) rows a kernel takes: a view wherever one exists (the
    kernels read any strides: a reversed, sliced or broadcast input is not copied), else a copy."""
    shape = (n, arg.size) if arg.shape else (n,)
    return a if a.shape == shape else a.reshape(shape)


#: The most dimensions a NumPy array may have (NPY_MAXDIMS: 64 from NumPy 2, 32 before).
MAX_DIMS = 64 if int(np.__version__.split(".")[0]) >= 2 else 32


def broadcast_shapes(batches: list[tuple[int, ...]], names: list[str]) -> tuple[int, ...]:
    """NumPy's broadcasting rule on batch shapes, in Python: ``np.broadcast_shapes`` raises a
    RuntimeError beyond 32 dimensions (NumPy 2 arrays have up to 64), and its message does not name
    the arguments; this one raises ``ValueError`` naming each argument's batch shape."""
    ndim = max(len(b) for b in batches)
    out = []
    for k in range(ndim):
        sizes = {b[len(b) - ndim + k] for b in batches if len(b) - ndim + k >= 0} - {1}
        if len(sizes) > 1:
            raise ValueError("cannot broadcast " + " with ".join(f"{n} batch shape {b}" for n, b in zip(names, batches)))
        out.append(sizes.pop() if sizes else 1)
    return tuple(out)


def check_dims(batch: tuple[int, ...], out_shapes: tuple[tuple[int, ...], ...], names: list[str]) -> None:
    """Refuse a batch whose outputs would have more dimensions than a NumPy array may, naming the inputs."""
    most = max((len(s) for s in out_shapes), default=0)
    if len(batch) + most > MAX_DIMS:
        raise ValueError(
            f"{' and '.join(names)} {'has' if len(names) == 1 else 'have'} {len(batch)} batch dimensions: the output "
            f"would have {len(batch) + most}, more than the {MAX_DIMS} a NumPy array may have"
        )


def broadcast(arrays: list[NDArray[np.float64]], args: tuple[Arg, ...]) -> tuple[list[NDArray[np.float64]], tuple[int, ...]]:
    """Broadcast the leading (batch) dimensions of several arrays; returns the arrays and the batch shape."""
    batches = [a.shape[: a.ndim - len(g.shape)] for a, g in zip(arrays, args)]
    if all(b == batches[0] for b in batches):  # the common case, without broadcasting's cost
        return arrays, batches[0]
    batch = broadcast_shapes(batches, [g.name for g in args])
    out = [a if a.shape[: a.ndim - len(g.shape)] == batch else np.broadcast_to(a, batch + g.shape) for a, g in zip(arrays, args)]
    return out, batch


def _as_is(x: object, shape: tuple[int, ...]) -> bool:
    """Whether the compiled single path takes ``x`` as it is (one compiled variant, no conversion):
    a C-contiguous float64 array of exactly ``shape``, or a float where ``shape`` is ``()``.  An
    identity test on the dtype: a byte-swapped or other float64 dtype takes the conversion path."""
    if type(x) is np.ndarray:
        return x.shape == shape and bool(shape) and x.dtype is _F64_DTYPE and bool(x.flags.carray)
    return not shape and (type(x) is float or type(x) is _F64)


def _as_floats(x: Any) -> list[float]:
    """A single input as the compiled single path took it (an array, or a float) as the raising path's floats."""
    if type(x) is np.ndarray:
        return x.tolist() if x.ndim == 1 else x.ravel().tolist()
    return [x]


class Runner:
    """Validate, convert and run one generated kernel: the body of one public function."""

    __slots__ = ("module", "name", "args", "scalar", "single", "out_shapes", "uses_atol", "singles", "shapes")
    #: Whether a batch is split between threads (:func:`run_rows`).
    threads = True

    def __init__(self, module: ModuleType, name: str) -> None:
        sig = module.SIGNATURES[name]
        self.module, self.name = module, name
        self.args: tuple[Arg, ...] = sig.inputs
        self.shapes: tuple[tuple[int, ...], ...] = tuple(a.shape for a in self.args)
        # the single-input path: screen and formula in one compiled call (the printed *_single)
        self.single = getattr(module, name + "_single")
        # the raising path's kernel: the printed *_scalar function compiled (the one *_single calls),
        # the same floats as the interpreter's (tests/test_fused.py) in 0.3-0.5 us, not up to 25 us
        self.scalar = getattr(module, name + "_scalar_jit")
        self.out_shapes: tuple[tuple[int, ...], ...] = tuple(shape for _, shape in sig.outputs)
        self.uses_atol: bool = sig.uses_atol
        # the raising path's rules, per input
        self.singles = tuple((a.name, a.rules) for a in self.args)

    def __call__(self, *values: object, atol: object = ATOL) -> Any:
        tol = check_atol(atol) if self.uses_atol else ATOL
        for x, shape in zip(values, self.shapes):
            if not _as_is(x, shape):
                return self._converted(values, tol)
        return self._run_single(values, tol)

    def _converted(self, values: tuple[object, ...], atol: float) -> Any:
        """A call with an input the compiled single path does not take as it is: plain nested lists
        of floats become arrays for it; anything else takes the array path, which decides."""
        ins: list[Any] = []
        for x, shape in zip(values, self.shapes):
            vals = _plain(x, shape)
            if vals is None:
                return self._arrays(values, atol)
            ins.append(np.array(vals).reshape(shape) if shape else vals[0])
        return self._run_single(ins, atol)

    def _run_single(self, ins: Any, atol: float) -> Any:
        """The compiled single path on inputs it takes as they are; the rules decide where its screen refuses."""
        shapes = self.out_shapes
        if len(shapes) == 1:
            out = np.empty(shapes[0])
            if self.single(*ins, atol, out):
                return out if shapes[0] else out[()]
        else:
            outs = [np.empty(s) for s in shapes]
            if self.single(*ins, atol, *outs):
                return tuple([o if s else o[()] for o, s in zip(outs, shapes)])
        # refused or to be transformed: the rules' Python predicates raise or transform
        return self._single([_as_floats(x) for x in ins], atol)

    def _single(self, singles: list[list[float]], atol: float) -> Any:
        flat: list[float] = []
        for vals, (name, rules) in zip(singles, self.singles):
            for rule in rules:
                vals = apply_single(rule, vals, name, atol)
            flat += vals
        return self._out(self.scalar(*flat))

    def _out(self, res: tuple[tuple[float, ...], ...]) -> Any:
        """The compiled scalar formula's results as the single path's outputs."""
        return _pack(res, self.out_shapes)

    def _arrays(self, values: tuple[object, ...], atol: float) -> Any:
        arrays = [as_real(x, g.name, g.shape) for x, g in zip(values, self.args)]
        if len(arrays) == 1:
            batch = arrays[0].shape[: arrays[0].ndim - len(self.args[0].shape)]
        else:
            arrays, batch = broadcast(arrays, self.args)
        if batch == ():
            return self._single([a.ravel().tolist() for a in arrays], atol)
        check_dims(batch, self.out_shapes, [g.name for g in self.args])
        n = math.prod(batch)
        flat = [_rows(a, n, arg) for a, arg in zip(arrays, self.args)]
        outs = [np.empty(batch + s) for s in self.out_shapes]
        oflat = [o.reshape((n, math.prod(s)) if s else (n,)) for o, s in zip(outs, self.out_shapes)]
        # looked up per call: tests wrap the module's compiled kernels (conftest)
        kernel = getattr(self.module, self.name)
        if not self._fused(kernel, flat, oflat, n, atol):
            # the raising path: the rules (and transforms) over the whole batch raise naming the first bad row
            for k, arg in enumerate(self.args):
                flat[k] = _writable_c(flat[k])
                for rule in arg.rules:
                    flat[k] = apply_batch(rule, flat[k], arg.name, atol, batch)
            run_rows(kernel, flat, oflat, atol, self.threads)
        return outs[0] if len(outs) == 1 else tuple(outs)

    def _fused(self, kernel: Any, flat: list[NDArray[np.float64]], oflat: list[NDArray[np.float64]], n: int, atol: float) -> bool:
        """Compute and screen the rows in one pass, one part per thread; False when any row fails a
        rule (the caller then takes the raising path, which rewrites the outputs).

        The generated batch kernel screens every block of rows against its inputs' rules while the
        block is in L1 (the rules' printed predicates, :meth:`rotations.spec.Rule.printed`) and
        returns how many failed.  The kernels are straight-line arithmetic (no data-dependent index
        or loop), so a bad row costs nothing but its garbage output, discarded with the call."""
        return run_rows(kernel, flat, oflat, atol, self.threads) == 0


@jit
def _copy_screened(src, dst, k, codes, params, atol):  # type: ignore[no-untyped-def]
    """``dst[:] = src`` (flat, ``n * k`` floats) and whether every row passes the rules ``codes``,
    ``params`` (:attr:`rotations.spec.Arg.plan`) untransformed: one pass over memory, each block of
    ``SCREEN_ROWS`` rows screened (:func:`rotations._screens._screen`) while in L1; False at the first
    block that fails (the copy stops there)."""
    if codes.size == 1 and codes[0] == FINITE:  # one bound (rotation vectors, angles): one vectorised loop
        p = params[0]
        bad = 0
        for i in range(src.size):
            v = src[i]
            dst[i] = v
            bad += not ((-p < v) & (v < p))  # NaN fails, as the rule's compiled predicate
        return bad == 0
    n = src.size // k
    for b in range(0, n, SCREEN_ROWS):
        e = min(b + SCREEN_ROWS, n)
        dst[b * k : e * k] = src[b * k : e * k]
        if not _screen(dst, k, b, e, codes, params, atol):
            return False
    return True


def validated(x: object, arg: Arg, atol: float = ATOL, *, copy: bool = False) -> NDArray[np.float64]:
    """``x`` converted and checked against ``arg``'s rules, for functions that are not one kernel.

    ``copy``: the result never shares the caller's memory (an object that keeps its input); a
    C-contiguous batch is copied and screened in one compiled pass (:func:`_copy_screened`)."""
    vals = _plain(x, arg.shape)  # one plain single input: no array conversion
    if vals is None:
        a = as_real(x, arg.name, arg.shape)
        batch = a.shape[: a.ndim - len(arg.shape)]
        if batch != ():
            rows = _rows(a, math.prod(batch), arg)
            if copy and _canonical(rows):
                out = np.empty(rows.shape)
                codes, params = arg.plan
                # read-only, as every kernel input: one compiled type whatever the caller's flags
                if _copy_screened(_read_only(rows.reshape(-1)), out.reshape(-1), arg.size, codes, params, atol):
                    return out.reshape(batch + arg.shape)
            f = _writable_c(rows)
            for rule in arg.rules:
                f = apply_batch(rule, f, arg.name, atol, batch)
            return (np.array(f) if copy and f is rows else f).reshape(batch + arg.shape)
        vals = a.ravel().tolist()
    for rule in arg.rules:
        vals = apply_single(rule, vals, arg.name, atol)
    return np.array(vals) if len(arg.shape) == 1 else np.array(vals).reshape(arg.shape)


class _OneArray(Runner):
    """A runner of one array input (most kernels): the same call as :class:`Runner`'s, its single
    path without the loop over arguments, and for one array output (``out_shape``, else None)
    without the loop over outputs (together a third of the call's time)."""

    __slots__ = ("shape", "out_shape")

    def __init__(self, module: ModuleType, name: str) -> None:
        super().__init__(module, name)
        (self.shape,) = self.shapes
        self.out_shape = self.out_shapes[0] if len(self.out_shapes) == 1 and self.out_shapes[0] else None

    def __call__(self, *values: object, atol: object = ATOL) -> Any:
        tol = check_atol(atol) if self.uses_atol else ATOL
        if len(values) == 1:
            x = values[0]
            if _as_is(x, self.shape):
                if self.out_shape is None:
                    return self._run_single(values, tol)
                out = np.empty(self.out_shape)
                if self.single(x, tol, out):
                    return out
                return self._single([_as_floats(x)], tol)
        return super().__call__(*values, atol=tol)


class _TwoToArray(Runner):
    """A runner of two inputs (arrays, or an array and a float) and one array output, as :class:`_OneArray`."""

    __slots__ = ("shape0", "shape1", "out_shape")

    def __init__(self, module: ModuleType, name: str) -> None:
        super().__init__(module, name)
        ((self.shape0, self.shape1), (self.out_shape,)) = self.shapes, self.out_shapes

    def __call__(self, *values: object, atol: object = ATOL) -> Any:
        tol = check_atol(atol) if self.uses_atol else ATOL
        if len(values) == 2:
            x, y = values
            if _as_is(x, self.shape0) and _as_is(y, self.shape1):
                out = np.empty(self.out_shape)
                if self.single(x, y, tol, out):
                    return out
                return self._single([_as_floats(x), _as_floats(y)], tol)
        return super().__call__(*values, atol=tol)


def _runner(module: ModuleType, name: str) -> Runner:
    """The runner of kernel ``name``, of the class whose single path fits its signature."""
    sig = module.SIGNATURES[name]
    if len(sig.inputs) == 1 and sig.inputs[0].shape:
        return _OneArray(module, name)
    if len(sig.inputs) == 2 and sig.inputs[0].shape and len(sig.outputs) == 1 and sig.outputs[0][1]:
        return _TwoToArray(module, name)
    return Runner(module, name)


class _Runners(dict[str, Runner]):
    """Kernel name -> its runner, built on first use: importing the package reads no signature, so
    ``python -m rotations.codegen`` still runs when the generated files are stale."""

    def __missing__(self, name: str) -> Runner:
        if name not in generated.KERNEL_MODULES:
            raise KeyError(f"no generated kernel is named {name!r}")
        runner = self[name] = _runner(generated.module_of(name), name)  # that kernel's module only
        return runner


#: One runner per generated kernel, by kernel name.
RUNNERS = _Runners()


# --- the façades' calls (the Rotation object): the same runners, rules and checks, written once


class Declared(Runner):
    """The runner of kernel ``name`` with its inputs declared by the caller, on the caller's thread:
    ``args`` holds per input an :class:`~rotations.spec.Arg` of the kernel's shape (no rules: the
    caller's own valid state) or a name (the kernel's input renamed, its declared rules kept).

    For a façade whose arguments carry names of their own (``self``, ``vectors``) or rules other
    than the kernel's (``rotation_math``'s elementary angles).  A single input takes the raising
    path's steps as its fast path: each declared rule's Python predicate on its floats (the object's read-only
    arrays included, which the compiled single path would have to copy), then the compiled scalar
    formula.  A batch takes the batch path, the declared rules that differ from the kernel's
    screened (compiled: :func:`rotations._screens.screen`) before the kernel's fused screen; an input
    they refuse or transform takes the raising path with them, which names the argument as declared."""

    __slots__ = ("extra", "shape1", "kind", "ndim0")
    threads = False

    def __init__(self, module: ModuleType, name: str, args: tuple[Arg | str, ...] | None = None) -> None:
        super().__init__(module, name)
        # a name alone: the kernel's input renamed, with the rules its derivation declares
        decl = self.args if args is None else tuple(dataclasses.replace(o, name=a) if isinstance(a, str) else a for a, o in zip(args, self.args, strict=True))
        if tuple(a.shape for a in decl) != self.shapes:
            raise ValueError(f"{name} takes inputs of shapes {self.shapes}, declared {tuple(a.shape for a in decl)}")
        #: the inputs whose declared rules the kernel's own screen does not run (none declared: the
        #: caller's own valid state, the kernel's screen is enough)
        self.extra = tuple(k for k, (a, own) in enumerate(zip(decl, self.args)) if a.rules and a.rules != own.rules)
        self.args = decl
        self.singles = tuple((a.name, a.rules) for a in decl)
        self.uses_atol = any(r.uses_atol for a in decl for r in a.rules)
        #: the shape of the one output (None for several)
        self.shape1 = self.out_shapes[0] if len(self.out_shapes) == 1 else None
        #: how :meth:`_out` packs the results: 0 one float, 1 one vector, 2 one array of more dimensions, 3 several
        self.kind = 3 if self.shape1 is None else min(len(self.shape1), 2)
        #: the first input's number of dimensions: an own array of it is a single input
        self.ndim0 = len(self.shapes[0]) if self.shapes else -1

    def __call__(self, *values: object, atol: object = ATOL) -> Any:
        tol = check_atol(atol) if self.uses_atol else ATOL
        singles = []
        for x, shape in zip(values, self.shapes):
            vals = _plain(x, shape)
            if vals is None:
                return self._converted(values, tol)
            singles.append(vals)
        return self._single(singles, tol)

    def own(self, x: NDArray[np.float64], *more: NDArray[np.float64]) -> Any:
        """The kernel on the caller's own arrays (valid by construction, of the inputs' trailing
        shapes): single inputs by :meth:`trusted`, a batch by the batch path (screened by the kernel)."""
        if not more:
            if x.ndim == self.ndim0:  # single
                res = self.scalar(*(x.tolist() if x.ndim == 1 else x.ravel().tolist()))
                kind = self.kind  # _out inline: a fifth of the call
                if kind == 1:
                    return np.array(res[0])
                if kind == 0:
                    return res[0][0]
                return np.array(res[0]).reshape(self.shape1) if kind == 2 else _pack(res, self.out_shapes)
            return self(x)
        values = (x, *more)
        for x, shape in zip(values, self.shapes):
            if x.shape != shape:
                return self(*values)
        return self.trusted(*values)

    def trusted(self, *values: object) -> Any:
        """The kernel on single inputs that satisfy its rules by construction (a façade's own state:
        the Rotation's unit quaternions, its checked rotation vectors; floats it computed): the
        compiled scalar formula on their floats, unscreened."""
        flat: list[float] = []
        for x in values:
            flat += _as_floats(x)
        return self._out(self.scalar(*flat))

    def _out(self, res: tuple[tuple[float, ...], ...]) -> Any:
        """The compiled scalar formula's results as the single path's outputs (:func:`_pack`)."""
        kind = self.kind
        if kind == 1:
            return np.array(res[0])
        if kind == 0:
            return res[0][0]
        return np.array(res[0]).reshape(self.shape1) if kind == 2 else _pack(res, self.out_shapes)

    def _fused(self, kernel: Any, flat: list[NDArray[np.float64]], oflat: list[NDArray[np.float64]], n: int, atol: float) -> bool:
        for k in self.extra:
            if not screen(flat[k], self.args[k], atol):
                return False
        return super()._fused(kernel, flat, oflat, n, atol)


class Facade(dict[str, Declared]):
    """A façade's operations, by name: each ``(kernel name, its inputs as declared, or None for the
    kernel's own)``, its :class:`Declared` runner built on first use (as :data:`RUNNERS`)."""

    def __init__(self, **plans: tuple[str, tuple[Arg | str, ...] | None]) -> None:
        super().__init__()
        self.plans = plans

    def __missing__(self, key: str) -> Declared:
        name, args = self.plans[key]
        runner = self[key] = Declared(RUNNERS[name].module, name, args)
        return runner


def summed(name: str, *ins: NDArray[np.float64]) -> NDArray[np.float64]:
    """``sum_i`` of kernel ``name``'s (one) output over the rows of its inputs (arrays of its
    inputs' shapes with one batch dimension, not screened): its summed path (``<name>_sums``), the
    terms added in registers over blocks of the module's ``SUM_BLOCK`` rows, the blocks' partial
    sums pairwise (NumPy)."""
    module = RUNNERS[name].module
    sig = module.SIGNATURES[name]
    rows = [a.reshape((-1, arg.size) if arg.shape else (-1,)) for a, arg in zip(ins, sig.inputs)]
    k = math.prod(sig.outputs[0][1])
    partial = sum_rows(getattr(module, name + "_sums"), rows, k, module.SUM_BLOCK)
    return np.asarray(partial.sum(axis=1), dtype=_F64)


def check_flag(x: object, name: str) -> bool:
    """``x`` as a bool: only True or False (a string, a number or an array would otherwise be read by
    its truth value, ``'False'`` as True)."""
    if x is True or x is False:
        return x
    if isinstance(x, np.bool_):
        return bool(x)
    raise TypeError(f"{name} must be True or False, got {x!r}")


def check_real(x: object, name: str) -> float:
    """``x`` as a float: a real number (not a bool), finite."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(x).__name__}")
    try:
        value = float(x)
    except OverflowError:  # an int beyond float's range
        value = math.inf
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {short_repr(x)}")
    return value


def check_count(x: object, name: str) -> int:
    """``x`` as an int: an integer (not a bool), non-negative."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Integral):
        raise TypeError(f"{name} must be None or a non-negative integer, got {type(x).__name__}")
    if x < 0:
        raise ValueError(f"{name} must be non-negative, got {x}")
    return int(x)


def check_seed(rng: object, name: str) -> np.random.Generator:
    """``numpy.random.default_rng(rng)`` of None, a non-negative int seed, a SeedSequence or a Generator."""
    if isinstance(rng, (bool, np.bool_)) or (rng is not None and not isinstance(rng, (numbers.Integral, np.random.Generator, np.random.SeedSequence))):
        raise TypeError(f"{name} must be None, an int seed or a numpy.random.Generator, got {type(rng).__name__}")
    if isinstance(rng, numbers.Integral) and rng < 0:
        raise ValueError(f"{name} must be a non-negative int seed, got {short_repr(rng)}")
    return np.random.default_rng(rng)  # type: ignore[arg-type]


def check_weights(weights: object, name: str, batch: tuple[int, ...]) -> NDArray[np.float64]:
    """Weights of shape ``batch`` (one per row), finite and non-negative with a positive sum, as a
    flat C-contiguous array."""
    w = validated(weights, Arg(name, ()))
    if w.shape != batch:
        raise ValueError(f"{name} must have shape {batch} (one per rotation/observation), got {w.shape}")
    if w.size and w.min() < 0:
        raise ValueError(f"{name} must be non-negative, got {float(w.min()):g}")
    if not w.size or not w.max() > 0:
        raise ValueError(f"{name} must not all be zero")
    return np.ascontiguousarray(w).reshape(-1)
