"""The one place where the package's loops are compiled: the generated batch kernels and the API's screens.

``@jit`` is ``numba.njit`` with the package's options and an on-disk cache, so that only the first
process compiles.  Importing must never fail because that cache cannot be written (a read-only
install, a ``HOME`` that is not writable): numba itself raises ``RuntimeError: cannot cache function
...: no locator available`` at decoration time then.  The cache goes, in order, to

1. what numba finds itself: ``NUMBA_CACHE_DIR`` if set, ``__pycache__`` beside the package's files if
   writable; else that ``__pycache__`` read only, where it holds this function's index (a cache built
   when the package was installed, ``python -m rotations.precompile``, in an install that is read-only
   now: loaded, never written, so a signature it lacks compiles in memory); else the user cache
   (``~/.cache/numba`` or ``$XDG_CACHE_HOME/numba``);
2. a private per-user directory under the system's temporary directory (created with mode 0700 and
   used only if it is this user's and nobody else can write to it: compiled code is loaded from it);
3. nowhere: the loops are compiled in every process, with one :class:`RuntimeWarning` saying so.
"""
from __future__ import annotations

import glob
import os
import stat
import tempfile
import warnings
from collections.abc import Callable
from typing import Any

import numba
from numba.core import caching, config

# error_model="numpy": a division yields inf/nan instead of testing for zero first (the kernels'
# guards already keep zero out), which would put a branch in every loop.  nogil: callers may run
# kernels on threads.
OPTIONS: dict[str, Any] = {"error_model": "numpy", "nogil": True}

#: Where the cache went: "numba" (numba's own locators), a directory path, or None (not cached), for the
#: functions the install's read-only cache (built by ``python -m rotations.precompile``) does not hold.
cache_location: str | None = "numba"
#: How many functions load from that read-only cache (compiled there at install time, never written to).
prebuilt_loaded = 0
_warned = False


_PACKAGE = os.path.dirname(os.path.abspath(__file__))


class _PrebuiltCacheLocator(caching.InTreeCacheLocator):
    """This package's ``__pycache__`` when it cannot be written but holds the function's index: the cache
    ``python -m rotations.precompile`` built at install time.  numba's own in-tree locator refuses a
    directory it cannot write to, so without this a read-only install compiles again in every process
    (or in every user's cache)."""

    def ensure_cache_path(self) -> None:
        if not os.path.isdir(self._cache_path):
            raise OSError(f"no prebuilt cache in {self._cache_path}")

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> _PrebuiltCacheLocator | None:
        return cls(py_func, py_file) if _has_prebuilt_index(py_func, py_file) else None


def _has_prebuilt_index(py_func: Any, py_file: str | None = None) -> bool:
    """Whether this package's ``__pycache__`` beside ``py_func``'s file holds an index for it."""
    py_file = os.path.abspath(py_file or py_func.__code__.co_filename)
    if not py_file.startswith(_PACKAGE + os.sep) or not os.path.exists(py_file):
        return False
    name = f"{os.path.splitext(os.path.basename(py_file))[0]}.{py_func.__qualname__}-{py_func.__code__.co_firstlineno}"
    return bool(glob.glob(os.path.join(glob.escape(os.path.join(os.path.dirname(py_file), "__pycache__")), glob.escape(name) + ".py*.nbi")))


def _install_prebuilt_locator() -> bool:
    """Put :class:`_PrebuiltCacheLocator` right after numba's in-tree locator (it is consulted only
    where that one refuses); False where this numba's caching internals differ (then it is not used)."""
    try:
        classes = caching.CacheImpl._locator_classes
        if _PrebuiltCacheLocator not in classes:
            classes.insert(classes.index(caching.InTreeCacheLocator) + 1, _PrebuiltCacheLocator)
    except (AttributeError, ValueError):
        return False
    return True


_PREBUILT = _install_prebuilt_locator()


def _read_only_if_prebuilt(dispatcher: Any) -> Any:
    """A dispatcher whose cache is the prebuilt one never writes to it: a signature the cache lacks is
    compiled in memory (the install is read-only; numba would raise on the write)."""
    global prebuilt_loaded
    cache = getattr(dispatcher, "_cache", None)
    if cache is not None and isinstance(getattr(getattr(cache, "_impl", None), "locator", None), _PrebuiltCacheLocator):
        cache.save_overload = lambda sig, data: None
        prebuilt_loaded += 1
    return dispatcher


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


def _njit(fn: Callable[..., Any], location: str | None, options: dict[str, Any]) -> Any:
    """``numba.njit`` with ``options``, cached in ``location`` ("numba": numba's own choice)."""
    if location is None:
        return numba.njit(cache=False, **options)(fn)
    saved = getattr(config, "CACHE_DIR")
    if location != "numba":
        setattr(config, "CACHE_DIR", location)  # read once, when the cache is set up for this function
    try:
        return _read_only_if_prebuilt(numba.njit(cache=True, **options)(fn))
    finally:
        setattr(config, "CACHE_DIR", saved)


def jit(fn: Callable[..., Any] | None = None, *, inline: bool = False) -> Any:
    """Compile ``fn`` with the package's numba options, cached on disk where any cache can be written.

    ``@jit(inline=True)``: numba inlines the function into its compiled callers (``inline="always"``),
    so that the loops that call it can vectorise; its code lives in its callers' cache entries, so it
    has none of its own (nor needs a writable directory).  numba's cache does not see a callee change:
    after editing an inlined function, delete the cache (``__pycache__/*.nbi``, ``*.nbc``)."""
    if fn is None:
        return lambda f: jit(f, inline=inline)
    if inline:
        return numba.njit(cache=False, **{**OPTIONS, "inline": "always"})(fn)
    options = OPTIONS
    global cache_location, _warned
    if cache_location != "numba" and _PREBUILT and _has_prebuilt_index(fn):
        # a fallback was taken for functions the install did not prebuild; this one it did: load it
        try:
            return _njit(fn, "numba", options)
        except RuntimeError as exc:
            if not _no_locator(exc):
                raise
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
