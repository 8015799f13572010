"""Run a student's functions with the reference package out of reach.

Every test of the assignments wraps the student's functions with :func:`guard` before calling them::

    from grading_guard import guard
    exp_map = guard(exp_map)

While a guarded function runs,

* ``rotations`` and its submodules are taken out of ``sys.modules`` and importing them fails, so
  ``import rotations`` inside a function body cannot fetch the reference;
* every name in the function's globals (the notebook's namespace), and every default argument or
  closure cell of a function found there, that holds a module, function or kernel of ``rotations``
  is replaced by a stand-in that records any use and raises;
* a profile hook records any Python frame that runs code from the package's files (a reference
  function reached some other way, e.g. through a dict).

Any such use makes the call fail with :class:`ReferenceUsed` after the student's function returns,
even when the student's code caught the error, so a test that calls a delegating function fails, and
a question whose tests all do scores zero. The tests compute their reference values before and after
the guarded call, never inside it. Everything is put back when the call ends.
"""
from __future__ import annotations

import functools
import importlib.abc
import os
import sys
import types

PACKAGE = "rotations"


class ReferenceUsed(AssertionError):
    """A student's function used the reference package."""


def _is_reference(obj) -> bool:
    if isinstance(obj, types.ModuleType):
        name = obj.__name__
    else:
        try:
            name = getattr(obj, "__module__", None)
        except Exception:  # objects whose attribute lookup itself fails are not the package's
            return False
    return isinstance(name, str) and (name == PACKAGE or name.startswith(PACKAGE + "."))


def _package_dir() -> str | None:
    module = sys.modules.get(PACKAGE)
    path = getattr(module, "__file__", None)
    return os.path.dirname(os.path.abspath(path)) + os.sep if path else None


class _Blocker(importlib.abc.MetaPathFinder):
    def __init__(self, record):
        self.record = record

    def find_spec(self, name, path=None, target=None):
        if name == PACKAGE or name.startswith(PACKAGE + "."):
            self.record(f"import {name}")
            raise ImportError(f"{name} is not available to graded code")
        return None


class _StandIn:
    """Takes the place of a reference object during a guarded call."""

    def __init__(self, what, record):
        object.__setattr__(self, "_what", what)
        object.__setattr__(self, "_record", record)

    def _use(self):
        self._record(self._what)
        raise ReferenceUsed(f"{self._what} is not available to graded code")

    def __getattr__(self, name):
        self._use()

    def __call__(self, *args, **kwargs):
        self._use()


class _Guard:
    """The state of one guarded call: what was hidden, and every use of the package."""

    def __init__(self, functions):
        self.functions = functions
        self.uses: list[str] = []
        self.undo: list = []

    def record(self, what):
        self.uses.append(what)

    def _replace(self, obj, what):
        return _StandIn(what, self.record) if _is_reference(obj) else obj

    def _hide_in_function(self, fn, label):
        if fn.__defaults__ and any(map(_is_reference, fn.__defaults__)):
            old = fn.__defaults__
            fn.__defaults__ = tuple(self._replace(v, f"a default argument of {label}") for v in old)
            self.undo.append(lambda fn=fn, old=old: setattr(fn, "__defaults__", old))
        if fn.__kwdefaults__ and any(map(_is_reference, fn.__kwdefaults__.values())):
            old = fn.__kwdefaults__
            fn.__kwdefaults__ = {k: self._replace(v, f"a default argument of {label}") for k, v in old.items()}
            self.undo.append(lambda fn=fn, old=old: setattr(fn, "__kwdefaults__", old))
        for cell in fn.__closure__ or ():
            try:
                value = cell.cell_contents
            except ValueError:  # an empty cell
                continue
            if _is_reference(value):
                cell.cell_contents = _StandIn(f"a closure variable of {label}", self.record)
                self.undo.append(lambda cell=cell, value=value: setattr(cell, "cell_contents", value))

    def __enter__(self):
        namespaces = {id(fn.__globals__): fn.__globals__ for fn in self.functions
                      if isinstance(fn, types.FunctionType)}
        functions = {id(fn): fn for fn in self.functions if isinstance(fn, types.FunctionType)}
        for ns in namespaces.values():
            for key, value in list(ns.items()):
                if key.startswith("__"):
                    continue
                if _is_reference(value):
                    ns[key] = _StandIn(f"the global {key!r} ({PACKAGE})", self.record)
                    self.undo.append(lambda ns=ns, key=key, value=value: ns.__setitem__(key, value))
                elif isinstance(value, types.FunctionType):
                    functions.setdefault(id(value), value)
        for fn in functions.values():
            self._hide_in_function(fn, fn.__qualname__)

        self.package_dir = _package_dir()
        modules = {k: v for k, v in sys.modules.items() if k == PACKAGE or k.startswith(PACKAGE + ".")}
        for key in modules:
            del sys.modules[key]
        self.undo.append(lambda: sys.modules.update(modules))
        blocker = _Blocker(self.record)
        sys.meta_path.insert(0, blocker)
        self.undo.append(lambda: sys.meta_path.remove(blocker))

        previous = sys.getprofile()
        sys.setprofile(self._profile)
        self.undo.append(lambda: sys.setprofile(previous))
        return self

    def _profile(self, frame, event, arg):
        if event == "call" and self.package_dir and frame.f_code.co_filename.startswith(self.package_dir):
            self.record(f"{PACKAGE} code ({frame.f_code.co_name})")

    def __exit__(self, *exc):
        for undo in reversed(self.undo):
            undo()
        self.undo.clear()
        return False


def _guarded(fn):
    @functools.wraps(fn)
    def call(*args, **kwargs):
        g = _Guard([fn])
        error = None
        with g:
            try:
                result = fn(*args, **kwargs)
            except Exception as e:  # decided below: a use of the package outranks any other error
                error = e
        if g.uses:
            raise ReferenceUsed(
                f"{getattr(fn, '__name__', fn)} uses the reference package {PACKAGE!r} "
                f"({', '.join(sorted(set(g.uses)))}): this question scores 0"
            ) from error
        if error is not None:
            raise error
        return result

    return call


def guard(*functions):
    """Wrap the student's functions so that any use of ``rotations`` while they run fails the test.

    Returns the one wrapped function, or a tuple of them for several arguments.
    """
    wrapped = tuple(_guarded(fn) for fn in functions)
    return wrapped[0] if len(wrapped) == 1 else wrapped
