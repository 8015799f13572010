"""Benchmark every public conversion of ``rotations`` against ``scipy.spatial.transform.Rotation``.

``make bench`` (``.venv/bin/python benchmarks/bench.py``) times ours and scipy's **in the same
run, interleaved** (each repeat times one, then the other, alternating which goes first), takes
the median of the repeats, and prints the ratio ours/scipy with PASS/FAIL against the floors of
issue 5:

* N = 1 (one call; many calls per repeat): ratio <= 0.5;
* N = 10^3: ratio < 1;
* N = 10^6: ratio <= 0.8, and peak memory during the call (``tracemalloc``, which tracks NumPy's
  allocations, plus the compiled kernel's fixed scratch, see :func:`scratch_bytes`) at most 1.5x
  the bytes of input + output.

The object API (``rotations.Rotation``: chains such as ``Rotation.from_rotvec(w).as_matrix()``,
composition, ``apply``, ``inv``, ``mean``, ``align_vectors``, ``Slerp``) is timed in a second
section against scipy's ``Rotation`` with the same floors (no memory column).

Ours runs on one thread in those columns.  Issue 16 adds, under each function row, ours over every
peer that installs here and has the conversion (``benchmarks/peers.py``: pytransform3d,
numpy-quaternion, quaternionic, transforms3d at N = 1 only, roma on torch; the ``bench`` extra;
ours timed interleaved with each peer, as with scipy, a third of the calls), over two floors (a
compiled loop that reads every input and writes a new output, and a copy into
a pre-allocated array), and, where the batch is split, ours on every thread (timed interleaved
with ours on one thread, the speedup's numerator); at N >= 10^6 a
``validation:`` line, for every function and Euler sequence, gives the share validation adds to
the kernel alone (ours on one thread over the generated kernel printed without its screen, on the
same rows, process CPU time; target <= 15 %).  Its targets are
reported on their own lines, outside OVERALL.

Every Euler row (issue 14: all 24 sequences both ways, matrix and quaternion) has the floor 0.5 at
N = 1 and N >= 10^6; ``--euler default`` (the default) runs the default sequence 'xyz', one
Tait–Bryan intrinsic ('ZYX') and one proper Euler sequence ('zxz'), ``--euler all`` all 24.

Options: ``--quick`` (N up to 10^5, fewer repeats; memory at the largest N), ``--json PATH``
(save the results, read by ``book/a2_speed.ipynb``), ``--euler default|all``, ``--full`` (the full
sweep: all 24 Euler sequences, and scipy's peak memory), ``--only NAME...``.
The exit status is always 0.
"""
from __future__ import annotations

import argparse
import functools
import gc
import inspect
import json
import platform
import re
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
import scipy
from scipy.spatial.transform import RigidTransform as ScipyRigid
from scipy.spatial.transform import Rotation
from scipy.spatial.transform import Slerp as ScipySlerp

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import rotations as rot  # noqa: E402
import rotations.generated as gen  # noqa: E402
from rotations import codegen, conventions  # noqa: E402
from rotations.codegen import emit  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import peers as peer_libs  # noqa: E402

FULL_SIZES = (1, 1_000, 1_000_000)
QUICK_SIZES = (1, 1_000, 100_000)


def floor_for(n: int) -> tuple[float, bool]:
    """(ratio floor, strict) for batch size ``n``: ratio <= floor, or < floor when strict."""
    if n == 1:
        return 0.5, False
    if n >= 1_000_000:
        return 0.8, False
    return 1.0, True


MEMORY_FLOOR = 1.5


def _sp_axis_angle(R):
    w = Rotation.from_matrix(R).as_rotvec()
    angle = np.linalg.norm(w, axis=-1)
    return w / angle[..., None], angle


#: name -> (ours, scipy, input kind); each callable takes the tuple of inputs.
CASES = {
    "exp_map": (lambda w: rot.exp_map(w), lambda w: Rotation.from_rotvec(w).as_matrix(), "rotvec"),
    "log_map": (lambda R: rot.log_map(R), lambda R: Rotation.from_matrix(R).as_rotvec(), "matrix"),
    "euler_to_matrix": (
        lambda a: rot.euler_to_matrix(a),
        lambda a: Rotation.from_euler("xyz", a).as_matrix(),
        "euler",
    ),
    "matrix_to_euler": (lambda R: rot.matrix_to_euler(R), lambda R: Rotation.from_matrix(R).as_euler("xyz"), "matrix"),
    "quat_to_matrix": (
        lambda q: rot.quat_to_matrix(q),
        lambda q: Rotation.from_quat(q, scalar_first=True).as_matrix(),
        "quat",
    ),
    "matrix_to_quat": (
        lambda R: rot.matrix_to_quat(R),
        lambda R: Rotation.from_matrix(R).as_quat(scalar_first=True),
        "matrix",
    ),
    "axis_angle_to_matrix": (
        lambda ax, t: rot.axis_angle_to_matrix(ax, t),
        lambda ax, t: Rotation.from_rotvec(ax * np.asarray(t)[..., None]).as_matrix(),
        "axis_angle",
    ),
    "matrix_to_axis_angle": (lambda R: rot.matrix_to_axis_angle(R), _sp_axis_angle, "matrix"),
    "quat_multiply": (
        lambda p, q: rot.quat_multiply(p, q),
        lambda p, q: (Rotation.from_quat(p, scalar_first=True) * Rotation.from_quat(q, scalar_first=True)).as_quat(scalar_first=True),
        "quat_pair",
    ),
    "quat_to_mrp": (
        lambda q: rot.quat_to_mrp(q),
        lambda q: Rotation.from_quat(q, scalar_first=True).as_mrp(),
        "quat",
    ),
    "mrp_to_quat": (
        lambda p: rot.mrp_to_quat(p),
        lambda p: Rotation.from_mrp(p).as_quat(scalar_first=True),
        "mrp",
    ),
    "angle_between": (
        lambda R1, R2: rot.angle_between(R1, R2),
        lambda R1, R2: (Rotation.from_matrix(R1).inv() * Rotation.from_matrix(R2)).magnitude(),
        "matrix_pair",
    ),
    "quat_angle_between": (
        lambda p, q: rot.quat_angle_between(p, q),
        lambda p, q: (Rotation.from_quat(p, scalar_first=True).inv() * Rotation.from_quat(q, scalar_first=True)).magnitude(),
        "quat_pair",
    ),
    # scipy's RigidTransform (exponential coordinates in the same (w, v) order)
    "se3_exp": (lambda xi: rot.se3_exp(xi), lambda xi: ScipyRigid.from_exp_coords(xi).as_matrix(), "twist"),
    "se3_log": (lambda T: rot.se3_log(T), lambda T: ScipyRigid.from_matrix(T).as_exp_coords(), "transform"),
}
#: Public names with no row above, and why (tests/test_registration.py requires a row or a reason here).
NOT_BENCHED = {
    "ATOL": "a constant",
    "hat": "no scipy operation (a gather of three numbers)",
    "vee": "no scipy operation (a gather of three numbers)",
    "rot_x": "scipy's from_euler('x'): timed as the Euler rows' kernels (one angle of them)",
    "rot_y": "scipy's from_euler('y'): timed as the Euler rows' kernels (one angle of them)",
    "rot_z": "scipy's from_euler('z'): timed as the Euler rows' kernels (one angle of them)",
    "rotvec_to_quat": "scipy's from_rotvec().as_quat(): not yet a row (its rotvec-to-quaternion step is exp_map's first half)",
    "quat_to_rotvec": "scipy's from_quat().as_rotvec(): not yet a row",
    "euler_rates_matrix": "no scipy operation",
    "is_rotation": "no scipy operation (scipy's from_matrix orthogonalises instead of checking)",
    "Rotation": "the object: its operations are the object-API rows (OBJECT_CASES)",
    "Slerp": "the object-API row 'slerp' (OBJECT_CASES)",
    "RigidTransform": "the object: its operations are the object-API rows 'rigid ...' (OBJECT_CASES)",
    "nearest_rotation": "scipy's from_matrix (its polar step): not yet a row",
    "se3_hat": "no scipy operation (a gather of six numbers)",
    "se3_vee": "no scipy operation (a gather of six numbers)",
    "se3_adjoint": "no scipy operation (RigidTransform has no adjoint)",
    "se3_left_jacobian": "no scipy operation (RigidTransform has no Jacobians)",
    "se3_right_jacobian": "no scipy operation (RigidTransform has no Jacobians)",
    "se3_left_jacobian_inv": "no scipy operation (RigidTransform has no Jacobians)",
    "se3_right_jacobian_inv": "no scipy operation (RigidTransform has no Jacobians)",
}


#: Every Euler convention both ways (issue 14): scipy's spelling, lowercase extrinsic, uppercase intrinsic.
EULER_SEQS = conventions.SEQUENCES
#: bench name -> (generated kernel it runs, the sequence), for the per-sequence rows below.
EULER_ROWS: dict[str, tuple[str, str]] = {}
for _seq in EULER_SEQS:
    _ext = conventions.to_extrinsic(_seq)
    for _base, _ours, _theirs, _kind in (
        ("euler_to_matrix", lambda a, s=_seq: rot.euler_to_matrix(a, s), lambda a, s=_seq: Rotation.from_euler(s, a).as_matrix(), f"euler:{_seq}"),
        ("matrix_to_euler", lambda R, s=_seq: rot.matrix_to_euler(R, s), lambda R, s=_seq: Rotation.from_matrix(R).as_euler(s), "matrix"),
        ("euler_to_quat", lambda a, s=_seq: rot.euler_to_quat(a, s), lambda a, s=_seq: Rotation.from_euler(s, a).as_quat(scalar_first=True), f"euler:{_seq}"),
        ("quat_to_euler", lambda q, s=_seq: rot.quat_to_euler(q, s), lambda q, s=_seq: Rotation.from_quat(q, scalar_first=True).as_euler(s), "quat"),
    ):
        if _seq == "xyz" and _base in CASES:  # the default rows above
            continue
        # intrinsic extraction has kernels of its own (its angle order and gimbal-lock choice)
        _kernel = conventions.extraction_kernel(_base, _seq) if _base.endswith("_to_euler") else conventions.kernel_name(_base, _ext)
        EULER_ROWS[f"{_base}[{_seq}]"] = (_kernel, _seq)
        CASES[f"{_base}[{_seq}]"] = (_ours, _theirs, _kind)
#: Issue 14's floor for every Euler row (the default 'xyz' rows too) at N >= 10^6 and N = 1: ours <= 0.5x scipy.
EULER_FLOOR = 0.5
EULER_TARGET_ROWS = frozenset(EULER_ROWS) | {"euler_to_matrix", "matrix_to_euler"}
#: ``--euler default``: the default sequence ('xyz', whose rows are always run), one Tait–Bryan
#: intrinsic (aerospace yaw-pitch-roll) and one proper Euler sequence; ``--euler all``: all 24.
EULER_DEFAULT = ("xyz", "ZYX", "zxz")


def euler_skipped(which: str) -> set[str]:
    """The per-sequence Euler rows that ``--euler which`` (``"all"`` or ``"default"``) leaves out."""
    keep = EULER_SEQS if which == "all" else EULER_DEFAULT
    return {name for name, (_kernel, seq) in EULER_ROWS.items() if seq not in keep}

#: The calculus kernels (issue 15) have no scipy counterpart: each is timed against our own
#: ``exp_map`` on the same rotation vectors (the "scipy" column of these rows), floor 1.5x at every N.
JACOBIAN_ROWS = ("left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv")
JACOBIAN_FLOOR = 1.5
for _name in JACOBIAN_ROWS:
    CASES[_name] = (getattr(rot, _name), rot.exp_map, "rotvec")


def make_inputs(kind: str, n: int, seed: int = 5):
    """Random valid inputs: uniform random rotations (``n == 1``: a single, unbatched input)."""
    rng = np.random.default_rng(seed)
    m = max(n, 1)
    q = rng.normal(size=(m, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 0] < 0] *= -1
    r = Rotation.from_quat(q, scalar_first=True)
    if kind == "rotvec":
        x = (r.as_rotvec(),)
    elif kind == "matrix":
        x = (np.ascontiguousarray(r.as_matrix()),)
    elif kind == "euler":
        x = (r.as_euler("xyz"),)
    elif kind.startswith("euler:"):
        x = (r.as_euler(kind[len("euler:") :]),)
    elif kind == "quat":
        x = (q,)
    elif kind == "mrp":
        x = (r.as_mrp(),)
    elif kind == "quat_pair":
        x = (q, np.roll(q, 1, axis=0))
    elif kind == "matrix_pair":  # the second rotation's quaternion has its components rotated: another rotation
        x = (np.ascontiguousarray(r.as_matrix()), np.ascontiguousarray(Rotation.from_quat(np.roll(q, 1, axis=1), scalar_first=True).as_matrix()))
    elif kind in ("twist", "transform"):  # twists with translations of size ~1; their transforms
        xi = np.concatenate([r.as_rotvec(), rng.normal(size=(m, 3))], axis=1)
        x = (xi,) if kind == "twist" else (np.ascontiguousarray(ScipyRigid.from_exp_coords(xi).as_matrix()),)
    elif kind == "axis_angle":
        w = r.as_rotvec()
        t = np.linalg.norm(w, axis=1)
        x = (w / t[:, None], t)
    else:  # pragma: no cover
        raise ValueError(kind)
    if n == 1:
        x = tuple(a[0] if a.ndim > 1 else float(a[0]) for a in x)
    return x


def _nbytes(obj) -> int:
    if isinstance(obj, tuple):
        return sum(_nbytes(o) for o in obj)
    return np.asarray(obj).nbytes


def settle() -> None:
    """Collect garbage, then freeze what is left (``gc.freeze``): the timing loops' ``gc.collect()``
    before every repeat then walks only the objects made since, not SymPy's, numba's and scipy's
    heap (0.13-0.18 s a collection here, 3,000 collections in a run: most of ``make bench``'s time
    was spent collecting)."""
    gc.collect()
    gc.freeze()


def _time_calls(fn, args, loops: int) -> float:
    t0 = time.perf_counter()
    for _ in range(loops):
        fn(*args)
    return (time.perf_counter() - t0) / loops


def plan(n: int, quick: bool) -> tuple[int, int]:
    """(repeats, most calls per repeat) for batch size ``n``: about the same work per repeat."""
    if n == 1:
        return (9, 1000) if quick else (15, 3000)
    if n <= 10_000:
        return (9, max(1, 20_000 // n)) if quick else (15, max(1, 100_000 // n))
    if n <= 100_000:
        return (5, 2) if quick else (7, 3)
    return (5, 1) if quick else (7, 1)


def light_plan(n: int, quick: bool) -> tuple[int, int]:
    """:func:`plan` cut to a third of the calls: for the peers and floors, some of which are slow."""
    repeats, loops = plan(n, quick)
    return min(repeats, 5), max(1, loops // 3)


#: Seconds of calls that one side of a timing pair makes per repeat, at most: a repeat of a fast
#: call makes :func:`plan`'s calls, a slow one's fewer (scipy's single ``matrix_to_quat`` takes
#: 100 us, ours 2 us: 3000 of scipy's were 0.3 s a repeat, and most of ``make bench``'s time).
#: The median of the repeats, interleaved, is taken as before; each side's time per call is its
#: own loop's total over its own count, so the two counts need not be equal.
REPEAT_S = 0.02


def _loops(fn, args, most: int) -> int:
    """Calls of ``fn`` per repeat: :data:`REPEAT_S` worth, estimated from one call and then from
    ten (a first call may still warm a cache), and between 1 and ``most``."""
    if most == 1:
        return 1
    per = _time_calls(fn, args, 1)
    if per * 10 < REPEAT_S:
        per = _time_calls(fn, args, 10)
    return max(1, min(most, int(REPEAT_S / max(per, 1e-9))))


def time_pair(ours, theirs, args, n: int, quick: bool, theirs_args=None, light: bool = False, warm: bool = True) -> tuple[float, float]:
    """Median seconds per call of ours and scipy's (or a peer's), timed interleaved in the same loop
    (theirs on ``theirs_args`` when given: the object rows pass each library its own objects);
    ``light``: :func:`light_plan`'s calls.  Each side makes at most the plan's calls per repeat,
    fewer where :data:`REPEAT_S` is reached first (:func:`_loops`).  ``warm=False``: the caller has
    just called both (the agreement check), so the warm-up call is left out."""
    repeats, most = (light_plan if light else plan)(n, quick)
    targs = args if theirs_args is None else theirs_args
    if warm:
        ours(*args), theirs(*targs)  # warm-up (imports, caches)
    loops_ours, loops_theirs = _loops(ours, args, most), _loops(theirs, targs, most)
    t_ours, t_sp = [], []
    for r in range(repeats):
        gc.collect()
        if r % 2 == 0:
            t_ours.append(_time_calls(ours, args, loops_ours))
            t_sp.append(_time_calls(theirs, targs, loops_theirs))
        else:
            t_sp.append(_time_calls(theirs, targs, loops_theirs))
            t_ours.append(_time_calls(ours, args, loops_ours))
    return statistics.median(t_ours), statistics.median(t_sp)


def peak_memory(fn, args) -> int:
    """Peak bytes allocated during one call (tracemalloc; includes the returned output)."""
    gc.collect()
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        tracemalloc.reset_peak()
        out = fn(*args)
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    del out
    return peak


#: Rows whose public function runs another kernel on parts of its input: that kernel, and the parts.
ON_BLOCKS = {"se3_log": ("se3_log_rt", lambda T: (T[..., :3, :3], T[..., :3, 3]))}


def scratch_bytes(name: str) -> int:
    """Bytes of scratch the compiled kernel ``name`` allocates per call (numba's allocator, which
    tracemalloc does not see): its ``np.empty(BLOCK, ...)`` and ``np.empty((k, BLOCK + pad), ...)``
    arrays (the padding is ``emit.COLUMN_PAD``), at 1 byte per element of a bool array and 8 of
    any other.  A constant, independent of N."""
    name = EULER_ROWS.get(name, (name, ""))[0]
    name = ON_BLOCKS[name][0] if name in ON_BLOCKS else name
    for module in gen.MODULES:
        if hasattr(module, name):
            src = inspect.getsource(getattr(module, name).py_func)
            found = re.findall(r"np\.empty\((?:\((\d+), )?BLOCK(?: \+ (\d+))?\)?(, np\.bool_)?", src)
            return sum((int(k) if k else 1) * (module.BLOCK + int(pad or 0)) * (1 if boolean else 8) for k, pad, boolean in found)
    raise KeyError(name)


def check_agreement(name, ours, theirs, args) -> float:
    """Max abs difference between our result and scipy's (sanity check of the comparison)."""
    a, b = ours(*args), theirs(*args)
    if name in ("matrix_to_quat", "quat_multiply"):  # q and -q are the same rotation
        a, b = np.asarray(a), np.asarray(b)
        b = np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -b, b)
    if name == "log_map":  # w and w (1 - 2 pi / |w|) are the same rotation: compare the matrices
        a, b = rot.exp_map(a), rot.exp_map(b)
    if name == "matrix_to_euler":  # compare the matrices the angles compose to
        a, b = rot.euler_to_matrix(a), rot.euler_to_matrix(b)
    if name in EULER_ROWS and "_to_euler" in name:  # at gimbal lock the angles may differ: compare matrices
        seq = EULER_ROWS[name][1]
        a, b = rot.euler_to_matrix(a, seq), rot.euler_to_matrix(b, seq)
    if name in EULER_ROWS and name.startswith("euler_to_quat"):  # q and -q
        a, b = np.asarray(a), np.asarray(b)
        b = np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -b, b)
    if name in JACOBIAN_ROWS:  # the reference is exp_map, not the same operation: check J J^-1 = I instead
        inv = name.removesuffix("_inv") if name.endswith("_inv") else name + "_inv"
        return float(np.max(np.abs(np.einsum("...ij,...jk->...ik", a, getattr(rot, inv)(*args)) - np.eye(3))))
    if isinstance(a, tuple):
        return max(float(np.max(np.abs(np.asarray(x) - np.asarray(y)))) for x, y in zip(a, b))
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))))


#: The peers that import here (benchmarks/peers.py; the optional ``bench`` extra).
PEERS = peer_libs.available()
#: Threads for the two-thread column (issue 16); every other column runs ours on one thread.
THREADS = rot.get_num_threads()
#: Issue 16's targets (reported on their own line, not in OVERALL): at N >= 10^6 ours on one
#: thread <= 0.8x the fastest peer that has the conversion; on THREADS threads, exp_map <= 1.5x
#: and every other row <= 4x the read/write floor, and >= 1.7x faster than on one thread.
PEER_TARGET, EXP_FLOOR_TARGET, FLOOR_TARGET, SPEEDUP_TARGET = 0.8, 1.5, 4.0, 1.7


def _median_time(fn, args, n: int, quick: bool) -> float:
    """Median seconds per call of ``fn`` alone (the floors): :func:`light_plan`'s calls."""
    repeats, most = light_plan(n, quick)
    fn(*args)
    loops = _loops(fn, args, most)
    times = []
    for _ in range(repeats):
        gc.collect()
        times.append(_time_calls(fn, args, loops))
    return statistics.median(times)


def time_others(name: str, ours, args, n: int, quick: bool) -> dict:
    """The row's peers (seconds per call, ours timed with each, agreement with ours), floors, and
    ours on THREADS threads."""
    out: dict = {"peers": {}, "ours_vs": {}, "peer_diff": {}, "floors": {}}
    for peer, (_version, table, batch) in PEERS.items():
        if name not in table or (n > 1 and not batch):
            continue
        prep, fn, post = table[name]
        pargs = prep(*args)
        out["peer_diff"][peer] = check_agreement(name, ours, lambda *_a, fn=fn, post=post, pargs=pargs: post(fn(*pargs)), args)
        # ours and the peer interleaved in one loop, as ours against scipy: the ratio divides two
        # times taken under the same conditions (page faults of a fresh output, caches, clock)
        out["ours_vs"][peer], out["peers"][peer] = time_pair(ours, fn, args, n, quick, theirs_args=pargs, light=True, warm=False)
    first = ours(*args)
    first = first[0] if isinstance(first, tuple) else first
    k = int(np.prod(np.shape(first)[1:] if n > 1 else np.shape(first)))
    floors = peer_libs.floors(args, max(n, 1), k)
    for label, f in floors.items():
        out["floors"][label] = _median_time(f, (), n, quick)
    if THREADS > 1 and n >= 2 * rot._api.THREAD_MIN_ROWS:
        # one thread against THREADS, interleaved in one loop like ours against scipy: the speedup
        # is a ratio of two times taken under the same conditions (page faults, caches, clock)
        out["ours_one_s"], out["ours_threads_s"] = time_pair(_on_threads(1, ours), _on_threads(THREADS, ours), args, n, quick)
        # the read/write floor split the same way: how far THREADS threads can speed up a pass that
        # only reads the inputs and writes a new output (its first touch of fresh pages included)
        rw = floors["read/write"]
        out["floor_one_s"], out["floor_threads_s"] = time_pair(_on_threads(1, rw), _on_threads(THREADS, rw), (), n, quick, light=True)
    return out


def _on_threads(threads: int, fn):
    """``fn`` called with the thread count set to ``threads`` (restored after the call)."""

    def call(*args):
        before = rot.set_num_threads(threads)
        try:
            return fn(*args)
        finally:
            rot.set_num_threads(before)

    return call


def peer_ratio(r: dict, peer: str) -> float:
    """Ours over ``peer`` in a row: the two timed interleaved (results saved before that was so
    divide the row's time from the scipy pair instead)."""
    return r.get("ours_vs", {}).get(peer, r["ours_s"]) / r["peers"][peer]


def fastest_peer(r: dict) -> str:
    """The row's peer that ours is slowest against (the one the targets are held to)."""
    return max(r["peers"], key=lambda p: peer_ratio(r, p))


def speedup(r: dict) -> float:
    """A row's THREADS-thread speedup: one thread's time over THREADS threads', timed interleaved
    (results saved before that was so divide the row's one-thread time instead)."""
    return r.get("ours_one_s", r["ours_s"]) / r["ours_threads_s"]


def floor_speedup(r: dict) -> float | None:
    """The read/write floor's THREADS-thread speedup in a row (None in results saved before it was timed)."""
    return r["floor_one_s"] / r["floor_threads_s"] if "floor_threads_s" in r else None


def _speedup_text(r: dict) -> str:
    floor = floor_speedup(r)
    return f"{speedup(r):.2f}x" + ("" if floor is None else f", the read/write floor {floor:.2f}x")


#: Issue 16: validation at N >= 10^6 costs at most this share of the kernel-only time.
VALIDATION_TARGET = 0.15


#: Where the unscreened kernels are written as modules, so that numba caches their compiled code
#: beside them (ignored by git): compiling one takes seconds, and every run needs one per function.
UNSCREENED_DIR = Path(__file__).resolve().parent / ".unscreened"
_HEADER_HASH = re.compile(r"^# SymPy .*sha256 of its sources[^:]*: ([0-9a-f]{64})$", re.M)


@functools.cache
def unscreened_kernel(kernel_name: str):
    """The generated batch kernel ``kernel_name`` printed without its rules' screen and compiled:
    the kernel alone, which no public path runs.  Written to :data:`UNSCREENED_DIR` under the name
    of the kernel and its generated module's source hash (the header's), so that a changed
    derivation or generator prints and compiles it anew."""
    import importlib.util

    module = next(m for m in gen.MODULES if kernel_name in m.SIGNATURES)
    digest = _HEADER_HASH.search(Path(module.__file__).read_text(encoding="utf-8")).group(1)
    path = UNSCREENED_DIR / f"{kernel_name}_{digest[:20]}.py"
    if not path.exists():
        _, kernel = codegen.find(kernel_name)
        source = (
            f"# {kernel_name} printed without its screen, for benchmarks/bench.py (written by it; not committed)\n"
            "import numba\n\n"
            f"import {module.__name__} as _generated\n"
            "from rotations._jit import OPTIONS\n\n"
            "globals().update({k: v for k, v in vars(_generated).items() if not k.startswith('__')})\n\n\n"
            "def jit(f):\n"
            "    return numba.njit(cache=True, **OPTIONS)(f)\n\n\n" + emit.render_batch(kernel, screen=False)
        )
        UNSCREENED_DIR.mkdir(exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(source, encoding="utf-8")
        tmp.replace(path)  # whole or not at all: a concurrent run never reads half a file
    name = f"_unscreened_{kernel_name}"
    spec = importlib.util.spec_from_file_location(name, path)
    loaded = importlib.util.module_from_spec(spec)
    sys.modules[name] = loaded  # numba's cache finds the kernel's globals by the module's name
    spec.loader.exec_module(loaded)
    return getattr(loaded, kernel_name)


def _kernel_only(name: str, args):
    """The row's generated kernel alone (printed without its screen) on the same inputs, outputs
    allocated, no conversion or check: the denominator of the validation share."""
    if name in ON_BLOCKS:
        name, parts = ON_BLOCKS[name]
        args = parts(*args)
    runner = rot._api.RUNNERS[EULER_ROWS.get(name, (name, ""))[0]]
    n = int(np.prod(np.shape(args[0])[: np.ndim(args[0]) - len(runner.args[0].shape)]))
    flat = [rot._api._rows(np.asarray(a, dtype=np.float64), n, g) for a, g in zip(args, runner.args)]
    kernel = unscreened_kernel(runner.name)

    def run():
        kernel(*flat, *[np.empty((n, int(np.prod(s))) if s else (n,)) for s in runner.out_shapes])

    return run


def validation_share(name: str, ours, args, n: int, quick: bool) -> dict:
    """Ours (1 thread, validation included) vs the kernel alone, best of interleaved repeats in
    process CPU time (this thread only: robust to other processes on a shared machine)."""
    kernel = _kernel_only(name, args)
    repeats = 5 if quick else 9
    ours(*args), kernel()
    t_ours, t_kernel = [], []
    for _ in range(repeats):
        gc.collect()
        t0 = time.thread_time()
        ours(*args)
        t_ours.append(time.thread_time() - t0)
        t0 = time.thread_time()
        kernel()
        t_kernel.append(time.thread_time() - t0)
    total, alone = min(t_ours), min(t_kernel)
    return {"total_s": total, "kernel_s": alone, "share": total / alone - 1}


def format_others(r: dict) -> str:
    """The second line of a row: ours over each peer and each floor (lower is better)."""
    parts = [f"{p} {peer_ratio(r, p):.2f}x" + ("" if r["peer_diff"][p] <= 1e-9 else f" (differs {r['peer_diff'][p]:.1e})") for p in r["peers"]]
    floors = ", ".join(f"{f} {r['ours_s'] / t:.2f}x" for f, t in r["floors"].items())
    text = "    ours/peer: " + (", ".join(parts) if parts else "none") + " | ours/floor: " + floors
    if "ours_threads_s" in r:
        text += f" | {THREADS} threads: {_speedup_text(r)} faster; {r['ours_threads_s'] / r['floors']['read/write']:.2f}x read/write"
    if "validation" in r:
        v = r["validation"]
        text += (
            f"\n    validation: total {_fmt_t(v['total_s']).strip()} vs kernel only {_fmt_t(v['kernel_s']).strip()}, "
            f"share {100 * v['share']:.1f}% (target <= {100 * VALIDATION_TARGET:.0f}%) {'PASS' if v['share'] <= VALIDATION_TARGET else 'FAIL'}"
        )
    return text


def timing_row(name: str, n: int, t_ours: float, t_sp: float, diff: float, floor_strict=None) -> dict:
    """One result row: the times, their ratio and whether it meets the floor (``floor_for(n)`` unless
    ``floor_strict`` is given)."""
    floor, strict = floor_for(n) if floor_strict is None else floor_strict
    ratio = t_ours / t_sp
    return {
        "name": name,
        "n": n,
        "ours_s": t_ours,
        "scipy_s": t_sp,
        "ratio": ratio,
        "floor": floor,
        "strict": strict,
        "ok": bool(ratio < floor if strict else ratio <= floor),
        "max_abs_diff": diff,
    }


def _rotations(n: int, seed: int):
    """The same uniform random rotations as ours and scipy's objects (``n == 1``: single ones)."""
    q = make_inputs("quat", n, seed)[0]
    return rot.Rotation.from_quat(q), Rotation.from_quat(q, scalar_first=True)


def _rigid(n: int, seed: int):
    """The same random rigid transforms as ours and scipy's objects (``n == 1``: single ones)."""
    (ro, rt), t = _rotations(n, seed), np.random.default_rng(seed).normal(size=(max(n, 1), 3))
    t = t[0] if n == 1 else t
    return rot.RigidTransform.from_components(t, ro), ScipyRigid.from_components(t, rt)


def _rigid_inputs(kind: str, n: int, rng):
    ours, theirs = _rigid(n, 5)
    if kind == "rigid":
        return (ours,), (theirs,)
    if kind == "rigid_two":
        o2, t2 = _rigid(n, 6)
        return (ours, o2), (theirs, t2)
    v = rng.normal(size=(max(n, 1), 3))
    v = v[0] if n == 1 else v
    return (ours, v), (theirs, v)


def _object_inputs(kind: str, n: int):
    """(our args, scipy's args) of an object-API case: rotations are built outside the timing."""
    rng = np.random.default_rng(7)
    m = max(n, 1)
    if kind == "rotvec":
        (w,) = make_inputs("rotvec", n)
        return (w,), (w,)
    if kind == "matrix":
        (R,) = make_inputs("matrix", n)
        return (R,), (R,)
    if kind == "exp_coords":
        xi = np.concatenate([make_inputs("rotvec", max(n, 1))[0].reshape(-1, 3), rng.normal(size=(m, 3))], axis=1)
        xi = xi[0] if n == 1 else xi
        return (xi,), (xi,)
    if kind.startswith("rigid"):
        return _rigid_inputs(kind, n, rng)
    ours, theirs = _rotations(n, 5)
    if kind == "one":
        return (ours,), (theirs,)
    if kind == "two":
        o2, t2 = _rotations(n, 6)
        return (ours, o2), (theirs, t2)
    if kind == "vectors":
        v = rng.normal(size=(m, 3))
        v = v[0] if n == 1 else v
        return (ours, v), (theirs, v)
    if kind == "align":
        b = rng.normal(size=(m, 3))
        a = theirs.apply(b) + 1e-3 * rng.normal(size=(m, 3)) if n > 1 else theirs.apply(b[0])
        b = b[0] if n == 1 else b
        return (a, b), (a, b)
    if kind == "slerp":
        keys_o, keys_t = _rotations(2, 8)
        t = rng.random(m)
        t = float(t[0]) if n == 1 else t
        return (rot.Slerp([0.0, 1.0], keys_o), t), (ScipySlerp([0.0, 1.0], keys_t), t)
    raise ValueError(kind)  # pragma: no cover


#: Object-API chains (issue 13): name -> (ours, scipy, input kind, how to compare the results).
OBJECT_CASES = {
    "from_rotvec.as_matrix": (
        lambda w: rot.Rotation.from_rotvec(w).as_matrix(),
        lambda w: Rotation.from_rotvec(w).as_matrix(),
        "rotvec",
    ),
    "from_matrix.as_quat": (
        lambda R: rot.Rotation.from_matrix(R).as_quat(),
        lambda R: Rotation.from_matrix(R).as_quat(canonical=True, scalar_first=True),
        "matrix",
    ),
    "compose p*q": (lambda p, q: p * q, lambda p, q: p * q, "two"),
    "apply": (lambda r, v: r.apply(v), lambda r, v: r.apply(v), "vectors"),
    "apply inverse": (lambda r, v: r.apply(v, inverse=True), lambda r, v: r.apply(v, inverse=True), "vectors"),
    "inv": (lambda r: r.inv(), lambda r: r.inv(), "one"),
    "magnitude": (lambda r: r.magnitude(), lambda r: r.magnitude(), "one"),
    "mean": (lambda r: r.mean(), lambda r: r.mean(), "one"),
    "align_vectors": (lambda a, b: rot.Rotation.align_vectors(a, b), lambda a, b: Rotation.align_vectors(a, b), "align"),
    "slerp": (lambda s, t: s(t), lambda s, t: s(t), "slerp"),
    # RigidTransform (issue 29): its operations against scipy's RigidTransform
    "rigid from_exp_coords.as_matrix": (
        lambda xi: rot.RigidTransform.from_exp_coords(xi).as_matrix(),
        lambda xi: ScipyRigid.from_exp_coords(xi).as_matrix(),
        "exp_coords",
    ),
    "rigid as_exp_coords": (lambda T: T.as_exp_coords(), lambda T: T.as_exp_coords(), "rigid"),
    "rigid compose p*q": (lambda p, q: p * q, lambda p, q: p * q, "rigid_two"),
    "rigid apply": (lambda T, v: T.apply(v), lambda T, v: T.apply(v), "rigid_vectors"),
    "rigid inv": (lambda T: T.inv(), lambda T: T.inv(), "rigid"),
}


def _as_array(x):
    """A comparable array of a result: rotations as matrices, align_vectors' (rotation, rssd) flattened."""
    if isinstance(x, tuple):
        return np.concatenate([_as_array(e).ravel() for e in x])
    if isinstance(x, (rot.Rotation, Rotation, rot.RigidTransform, ScipyRigid)):
        return x.as_matrix()
    return np.asarray(x, dtype=float)


def run_objects(sizes=FULL_SIZES, quick: bool = False, names=None, log=print) -> list[dict]:
    """Time the object-API chains against scipy's at every size (same floors as the functions)."""
    rows = []
    for n in sizes:
        for name, (ours, theirs, kind) in OBJECT_CASES.items():
            if names and name not in names:
                continue
            settle()
            args_o, args_t = _object_inputs(kind, n)
            diff = float(np.max(np.abs(_as_array(ours(*args_o)) - _as_array(theirs(*args_t)))))
            t_ours, t_sp = time_pair(ours, theirs, args_o, n, quick, theirs_args=args_t, warm=False)
            row = timing_row(name, n, t_ours, t_sp, diff)
            row["api"] = "object"
            rows.append(row)
            if log:
                log(format_row(row))
    return rows


def run(sizes=FULL_SIZES, quick: bool = False, names=None, memory: bool = True, log=print, others: bool = True,
        scipy_memory: bool = False) -> dict:
    """Time every case at every size; returns a JSON-able dict of results.

    ``others=False`` skips the peers, floors and thread columns (the speed chapter's quick run);
    ``scipy_memory`` also measures scipy's peak memory at the largest N (``--full``: scipy's calls
    under ``tracemalloc`` were a sixth of a default run).
    """
    rows = []
    mem_n = max(sizes)
    for n in sizes:
        for name, (ours, theirs, kind) in CASES.items():
            if names and name not in names:
                continue
            settle()
            args = make_inputs(kind, n)
            diff = check_agreement(name, ours, theirs, args)
            t_ours, t_sp = time_pair(ours, theirs, args, n, quick, warm=False)
            floor, strict = floor_for(n)
            if name in EULER_TARGET_ROWS and (n == 1 or n >= 1_000_000):
                floor, strict = EULER_FLOOR, False
            if name in JACOBIAN_ROWS:
                floor, strict = JACOBIAN_FLOOR, False
            row = timing_row(name, n, t_ours, t_sp, diff, floor_strict=(floor, strict))
            if memory and n == mem_n and n > 1:
                io = _nbytes(args) + _nbytes(ours(*args))
                row["io_bytes"] = io
                row["scratch_bytes"] = scratch_bytes(name)
                row["peak_bytes"] = peak_memory(ours, args) + row["scratch_bytes"]
                if scipy_memory:
                    row["scipy_peak_bytes"] = peak_memory(theirs, args)
                row["mem_ratio"] = row["peak_bytes"] / io
                row["mem_ok"] = bool(row["mem_ratio"] <= MEMORY_FLOOR)
            if others:
                row.update(time_others(name, ours, args, n, quick))
                if n >= 1_000_000:  # every function, each Euler sequence too
                    row["validation"] = validation_share(name, ours, args, n, quick)
            rows.append(row)
            if log:
                log(format_row(row))
                if others:
                    log(format_others(row))
    return {
        "sizes": list(sizes),
        "quick": quick,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "machine": platform.machine(),
        "peers": {p: v for p, (v, _t, _b) in PEERS.items()},
        "threads": THREADS,
        "rows": rows,
    }


def _fmt_t(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:8.2f} µs"
    if s < 1:
        return f"{s * 1e3:8.2f} ms"
    return f"{s:8.3f} s "


HEADER = f"{'conversion':<22} {'N':>9} {'ours':>11} {'scipy':>11} {'ours/scipy':>10}  {'floor':<7} {'time':<4}  {'peak/(in+out)':>13}  {'mem':<4}"


def format_row(r: dict) -> str:
    floor = ("< " if r["strict"] else "<= ") + f"{r['floor']:g}"
    mem = f"{r['mem_ratio']:13.2f}  {'PASS' if r['mem_ok'] else 'FAIL':<4}" if "mem_ratio" in r else f"{'':13}  {'':4}"
    return (
        f"{r['name']:<22} {r['n']:>9,} {_fmt_t(r['ours_s'])} {_fmt_t(r['scipy_s'])} {r['ratio']:10.3f}  "
        f"{floor:<7} {'PASS' if r['ok'] else 'FAIL':<4}  {mem}"
    )


def summary(results: dict) -> str:
    rows = results["rows"]
    t_fail = [r for r in rows if not r["ok"]]
    m_rows = [r for r in rows if "mem_ratio" in r]
    m_fail = [r for r in m_rows if not r["mem_ok"]]
    lines = [
        f"time:   {len(rows) - len(t_fail)}/{len(rows)} rows PASS"
        + ("" if not t_fail else "; FAIL: " + ", ".join(f"{r['name']}@N={r['n']:,} ({r['ratio']:.2f})" for r in t_fail)),
        f"memory: {len(m_rows) - len(m_fail)}/{len(m_rows)} rows PASS (peak during the call <= {MEMORY_FLOOR}x input+output bytes)"
        + ("" if not m_fail else "; FAIL: " + ", ".join(f"{r['name']} ({r['mem_ratio']:.2f}x)" for r in m_fail)),
        "OVERALL: " + ("PASS" if not t_fail and not m_fail else "FAIL"),
    ]
    if not any("peers" in r for r in rows):  # results saved before issue 16 (benchmarks/results.json)
        return "\n".join(lines)
    big = [r for r in rows if r["n"] >= 1_000_000 and "peers" in r]  # the function rows
    peer_fail = [r for r in big if r["peers"] and peer_ratio(r, fastest_peer(r)) > PEER_TARGET]
    lines.append(
        f"issue 16, ours (1 thread) <= {PEER_TARGET}x the fastest peer at N >= 10^6: {sum(1 for r in big if r['peers']) - len(peer_fail)}/"
        f"{sum(1 for r in big if r['peers'])} PASS"
        + "".join(f"; FAIL {r['name']} ({peer_ratio(r, fastest_peer(r)):.2f}x {fastest_peer(r)})" for r in peer_fail)
    )
    single = [r for r in rows if r["n"] == 1 and r.get("peers")]
    single_fail = [r for r in single if peer_ratio(r, fastest_peer(r)) > 1]
    lines.append(
        f"issue 16, N = 1: ours <= the fastest peer's single call: {len(single) - len(single_fail)}/{len(single)} PASS"
        + "".join(f"; FAIL {r['name']} ({peer_ratio(r, fastest_peer(r)):.2f}x {fastest_peer(r)})" for r in single_fail)
    )
    threaded = [r for r in big if "ours_threads_s" in r]
    floor_fail = [r for r in threaded if r["ours_threads_s"] > (EXP_FLOOR_TARGET if r["name"] == "exp_map" else FLOOR_TARGET) * r["floors"]["read/write"]]
    lines.append(
        f"issue 16, {THREADS} threads <= {EXP_FLOOR_TARGET}x (exp_map) / {FLOOR_TARGET}x the read/write floor: "
        f"{len(threaded) - len(floor_fail)}/{len(threaded)} PASS"
        + "".join(f"; FAIL {r['name']} ({r['ours_threads_s'] / r['floors']['read/write']:.2f}x)" for r in floor_fail)
    )
    if threaded:
        speed = [speedup(r) for r in threaded]
        slow = [r for r, x in zip(threaded, speed) if x < SPEEDUP_TARGET]
        lines.append(
            f"issue 16, {THREADS}-thread speedup >= {SPEEDUP_TARGET}x at N >= 10^6: {len(speed) - len(slow)}/{len(speed)} PASS"
            + "".join(f"; FAIL {r['name']} ({_speedup_text(r)})" for r in slow)
            + f" (min {min(speed):.2f}x, median {statistics.median(speed):.2f}x, max {max(speed):.2f}x)"
        )
    checked = [r for r in rows if "validation" in r]
    if checked:
        v_fail = [r for r in checked if r["validation"]["share"] > VALIDATION_TARGET]
        lines.append(
            f"issue 16, validation <= {100 * VALIDATION_TARGET:.0f}% of the kernel-only time at N >= 10^6: {len(checked) - len(v_fail)}/{len(checked)} PASS"
            + "".join(f"; FAIL {r['name']} ({100 * r['validation']['share']:.1f}%)" for r in v_fail)
        )
    lines.append("(the issue 16 lines are reported, not part of OVERALL)")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="N in (1, 1e3, 1e5) with fewer repeats")
    p.add_argument("--json", type=Path, help="save the results as JSON to this path")
    p.add_argument("--only", nargs="*", help="run only these conversions")
    p.add_argument("--sizes", type=int, nargs="*", help="override the batch sizes")
    p.add_argument("--euler", choices=("default", "all"), default="default", help="Euler rows: 'xyz', 'ZYX' and 'zxz' (default), or all 24")
    p.add_argument("--full", action="store_true", help="the full sweep: all 24 Euler sequences (--euler all) and scipy's peak memory")
    args = p.parse_args(argv)
    sizes = tuple(args.sizes) if args.sizes else QUICK_SIZES if args.quick else FULL_SIZES
    print(f"rotations vs scipy {scipy.__version__} Rotation (numpy {np.__version__}, Python {platform.python_version()})")
    print("median of interleaved repeats; time per call; ratio = ours/scipy (lower is better); ours on 1 thread but where marked")
    print("peers: " + (", ".join(f"{p} {v}" for p, (v, _t, _b) in PEERS.items()) or "none installed (pip install -e .[bench])"))
    print(HEADER)
    print("-" * len(HEADER))
    before = rot.set_num_threads(1)
    try:
        euler = "all" if args.full else args.euler
        results = run(sizes, quick=args.quick, names=args.only or [n for n in CASES if n not in euler_skipped(euler)],
                      scipy_memory=args.full)
        print("-" * len(HEADER))
        print("object API (rotations.Rotation vs scipy's Rotation; the same floors)")
        print("-" * len(HEADER))
        results["rows"] += run_objects(sizes, quick=args.quick, names=args.only)
    finally:
        rot.set_num_threads(before)
    print("-" * len(HEADER))
    print(summary(results))
    bad = [r for r in results["rows"] if r["max_abs_diff"] > 1e-9]
    for r in bad:
        print(f"WARNING: {r['name']} at N={r['n']} differs from scipy by {r['max_abs_diff']:.3g}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
        print(f"results saved to {args.json}")
    return 0


if __name__ == "__main__":
    main()
    sys.exit(0)
