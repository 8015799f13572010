"""SymPy derivations behind every generated kernel (no NumPy here).

Each module mirrors a generated one: ``derivations/so3.py`` -> ``generated/so3.py`` ->
``rotations.exp_map`` / ``rotations.log_map``.  The chapters import these functions to show
the algebra; :mod:`rotations.codegen` prints the ``KERNELS`` of the modules :data:`GENERATED` lists.
"""
from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import TYPE_CHECKING

from . import axis_angle, euler, quaternion, series, so3  # noqa: F401

if TYPE_CHECKING:
    from .kernel import Kernel

#: The registry: the derivation modules printed into ``rotations/generated/``, in output order.  A new
#: derivation module is one name here.  It is not a source of any generated file (their headers hash
#: the generator and each module's own import closure), so adding a module prints that module alone.
GENERATED = ("so3", "euler", "euler_seq", "axis_angle", "quaternion", "ops", "jacobians", "se3")


def registry() -> dict[str, tuple[Callable[[], Kernel], ...]]:
    """Generated module name -> its derivation module's ``KERNELS`` (kernel factories), in output order."""
    return {name: importlib.import_module(f"{__name__}.{name}").KERNELS for name in GENERATED}
