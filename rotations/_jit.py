"""The one place where the package's loops are compiled: the generated batch kernels and the API's screens.

``@jit`` is ``numba.njit`` with the package's options and an on-disk cache, so that only the first
process compiles.  Importing must never fail because that cache cannot be written (a read-only
install, a ``HOME`` that is not writable): numba itself raises ``RuntimeError: cannot cache function
...: no locator available`` at decoration time then.  The cache goes, in order, to

1. what numba finds itself: ``NUMBA_CACHE_DIR`` if set, ``__pycache__`` beside the package's files if
   writable, else the user cache (``~/.cache/numba`` or ``$XDG_CACHE_HOME/numba``);
2. a private per-user directory under the system's temporary directory (created with mode 0700 and
   used only if it is this user's and nobody else can write to it: compiled code is loaded from it);
3. nowhere: the loops are compiled in every process, with one :class:`RuntimeWarning` saying so.
"""
from __future__ import annotations

import os
import stat
import tempfile
import warnings

import numba
from numba.core import config

# error_model="numpy": a division yields inf/nan instead of testing for zero first (the kernels'
# guards already keep zero out), which would put a branch in every loop.  nogil: callers may run
# kernels on threads.
OPTIONS = {"error_model": "numpy", "nogil": True}

#: Where the cache went: "numba" (numba's own locators), a directory path, or None (not cached).
cache_location: str | None = "numba"
_warned = False


def _private_dir() -> str | None:
    """A directory only this user can write, under the temporary directory, or None."""
    getuid = getattr(os, "getuid", None)
    try:
        # gettempdir itself raises when no candidate directory is writable
        path = os.path.join(tempfile.gettempdir(), f"rotations-numba-cache-{getuid() if getuid else 'user'}")
        os.makedirs(path, mode=0o700, exist_ok=True)
        st = os.lstat(path)
        if not stat.S_ISDIR(st.st_mode) or (getuid and st.st_uid != getuid()) or st.st_mode & 0o022:
            return None
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return None
    return path


def _no_locator(exc: RuntimeError) -> bool:
    return "no locator available" in str(exc)


def _njit(fn, location, options):
    """``numba.njit`` with ``options``, cached in ``location`` ("numba": numba's own choice)."""
    if location is None:
        return numba.njit(cache=False, **options)(fn)
    saved = config.CACHE_DIR
    if location != "numba":
        config.CACHE_DIR = location  # read once, when the cache is set up for this function
    try:
        return numba.njit(cache=True, **options)(fn)
    finally:
        config.CACHE_DIR = saved


def jit(fn=None, *, inline=False):
    """Compile ``fn`` with the package's numba options, cached on disk where any cache can be written.

    ``@jit(inline=True)``: numba inlines the function into its compiled callers (``inline="always"``),
    so that the loops that call it can vectorise.  numba's cache does not see a callee change: after
    editing an inlined function, delete the cache (``__pycache__/*.nbi``, ``*.nbc``)."""
    if fn is None:
        return lambda f: jit(f, inline=inline)
    options = {**OPTIONS, "inline": "always"} if inline else OPTIONS
    global cache_location, _warned
    # each fallback is tried once per process: the first function that cannot cache moves every
    # later one to the next location
    while True:
        try:
            return _njit(fn, cache_location, options)
        except RuntimeError as exc:
            if cache_location is None or not _no_locator(exc):
                raise
            cache_location = _private_dir() if cache_location == "numba" else None
        if cache_location is None and not _warned:
            _warned = True
            warnings.warn(
                "rotations: no writable directory for numba's cache (package directory, NUMBA_CACHE_DIR, the user "
                "cache and the temporary directory all failed); the kernels are compiled again in every process. "
                "Set NUMBA_CACHE_DIR to a writable directory to cache them.",
                RuntimeWarning,
                stacklevel=2,
            )
