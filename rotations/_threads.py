"""How many threads a large batch is split across, and the pool that runs the parts.

The compiled kernels and screens release the GIL (``nogil``, :mod:`rotations._jit`), so a batch
is cut into parts of whole blocks of rows and the parts run at once on a small thread pool (the
caller's thread runs one part itself).  Every row is computed by the same compiled code with the
same block boundaries whatever the thread count, so the results are bit-identical to one thread.

The thread count is, in order: the last :func:`set_num_threads`, the environment variable
``ROTATIONS_NUM_THREADS`` (read at import), or the number of CPUs this process may run on.
"""
from __future__ import annotations

import operator
import os
import threading
import warnings
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor

__all__ = ["get_num_threads", "set_num_threads"]

ENV = "ROTATIONS_NUM_THREADS"


def _cpus() -> int:
    affinity = getattr(os, "sched_getaffinity", None)
    return len(affinity(0)) if affinity else os.cpu_count() or 1


def _from_env() -> int:
    text = os.environ.get(ENV, "").strip()
    if not text:
        return _cpus()
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        warnings.warn(f"rotations: {ENV}={text!r} is not a positive integer; using {_cpus()} threads", RuntimeWarning, stacklevel=2)
        return _cpus()
    return n


_threads = _from_env()
_pool: ThreadPoolExecutor | None = None
_pool_size = 0
_lock = threading.Lock()


def get_num_threads() -> int:
    """The number of threads a large batch is split across.

    Returns
    -------
    int
        At least 1: the last :func:`set_num_threads`, else ``ROTATIONS_NUM_THREADS``, else the
        number of CPUs this process may run on.

    Examples
    --------
    >>> import rotations
    >>> rotations.get_num_threads() >= 1
    True
    """
    return _threads


def set_num_threads(n: int) -> int:
    """Split large batches across ``n`` threads (``1``: never split); returns the previous count.

    Results do not depend on the count, bit for bit; a batch is split only where each thread gets
    at least ``THREAD_MIN_ROWS`` (8192) rows: smaller parts would be slower than one thread.

    Parameters
    ----------
    n : int
        Threads, ``>= 1``.

    Returns
    -------
    int
        The count before the call, so that it can be restored.

    Raises
    ------
    TypeError
        If ``n`` is not an integer.
    ValueError
        If ``n < 1``.

    Examples
    --------
    >>> import rotations
    >>> before = rotations.set_num_threads(1)
    >>> rotations.get_num_threads()
    1
    >>> _ = rotations.set_num_threads(before)
    """
    global _threads
    if isinstance(n, bool):
        raise TypeError("n must be an integer, got bool")
    try:
        n = operator.index(n)
    except TypeError:
        raise TypeError(f"n must be an integer, got {type(n).__name__}") from None
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    before, _threads = _threads, n
    return before


def _submit(work: Callable[[int, int], bool], parts: list[tuple[int, int]]) -> list[Future[bool]]:
    """Submit ``parts`` to a pool of at least ``len(parts)`` workers, growing it if needed.

    The pool is looked up, replaced and submitted to under one lock: a pool replaced by a larger
    one is shut down (its queued work still runs), and a caller that had fetched it outside the lock
    could then submit to a shut-down pool (``RuntimeError: cannot schedule new futures after
    shutdown``) when concurrent calls grow the pool.  Submitting only queues the parts (a few
    microseconds); the work itself runs outside the lock."""
    global _pool, _pool_size
    with _lock:
        if _pool is None or _pool_size < len(parts):
            if _pool is not None:
                _pool.shutdown(wait=False)
            _pool, _pool_size = ThreadPoolExecutor(max_workers=len(parts), thread_name_prefix="rotations"), len(parts)
        return [_pool.submit(work, lo, hi) for lo, hi in parts]


def run_parts(work: Callable[[int, int], bool], bounds: list[int]) -> bool:
    """``work(bounds[k], bounds[k + 1])`` for every part, the first in this thread and the others
    on the pool; True when every part returned True."""
    parts = list(zip(bounds[:-1], bounds[1:]))
    if len(parts) == 1:
        return work(*parts[0])
    futures = _submit(work, parts[1:])
    ok = work(*parts[0])
    return all([f.result() for f in futures]) and ok
