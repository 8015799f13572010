"""Rotations for computer vision and robotics: NumPy kernels generated from SymPy derivations.

Conventions (the README's *Architecture* section shows how the package is built; ``CONTRIBUTING.md``
walks through adding a kernel):

* vectors are the last axis — rotation vector ``(..., 3)``, matrix ``(..., 3, 3)``, quaternion
  ``(..., 4)`` scalar-first ``(w, x, y, z)`` with ``w >= 0`` on output of conversions;
* leading dimensions broadcast; a single input gives a single output;
* Euler angles ``(alpha, beta, gamma)`` about X, Y, Z with ``R = Rz(gamma) @ Ry(beta) @ Rx(alpha)``;
* radians; :func:`log_map` returns ``|w|`` in ``[0, pi]``;
* bad input raises ``ValueError`` (``TypeError`` for non-numeric input) naming the argument.

Every function below is one line over a runner built from its generated kernel's argument records
(:mod:`rotations.spec`), which the derivation declares.

>>> import numpy as np, rotations as rot
>>> R = rot.exp_map([0.0, 0.0, np.pi / 2])
>>> np.round(R @ [1.0, 0.0, 0.0], 12)
array([0., 1., 0.])
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

import numpy as np  # noqa: F401  (the functions' docstring examples run in this namespace: doctest.testmod(rotations))

if TYPE_CHECKING:  # what the names below are, for type checkers; at run time each is imported on first use
    from ._threads import get_num_threads as get_num_threads
    from ._threads import set_num_threads as set_num_threads
    from .functions import *  # noqa: F403  (every public function: the names of __all__ not imported below)
    from .rigid import RigidTransform
    from .rotation import Rotation, nearest_rotation
    from .slerp import Slerp
    from .spec import ATOL

__all__ = [
    "ATOL",
    "hat",
    "vee",
    "exp_map",
    "log_map",
    "angle_between",
    "rot_x",
    "rot_y",
    "rot_z",
    "euler_to_matrix",
    "matrix_to_euler",
    "euler_to_quat",
    "quat_to_euler",
    "axis_angle_to_matrix",
    "matrix_to_axis_angle",
    "quat_to_matrix",
    "matrix_to_quat",
    "quat_multiply",
    "quat_angle_between",
    "rotvec_to_quat",
    "quat_to_rotvec",
    "quat_to_mrp",
    "mrp_to_quat",
    "left_jacobian",
    "right_jacobian",
    "left_jacobian_inv",
    "right_jacobian_inv",
    "euler_rates_matrix",
    "is_rotation",
    "se3_hat",
    "se3_vee",
    "se3_exp",
    "se3_log",
    "se3_adjoint",
    "se3_left_jacobian",
    "se3_right_jacobian",
    "se3_left_jacobian_inv",
    "se3_right_jacobian_inv",
    "Rotation",
    "Slerp",
    "RigidTransform",
    "nearest_rotation",
]

#: Where each public name that is not a function of :mod:`rotations.functions` lives.  ``import rotations``
#: imports none of them: the generated kernels and numba load on the first use of a name, and
#: ``python -m rotations.codegen`` runs even where the generated modules do not import.
_HOME = {"RigidTransform": "rigid", "Rotation": "rotation", "nearest_rotation": "rotation", "Slerp": "slerp", "ATOL": "spec",
         "get_num_threads": "_threads", "set_num_threads": "_threads"}  # the thread count: public, not in __all__


def __getattr__(name: str) -> Any:
    home = _HOME.get(name, "functions" if name in __all__ else None)
    if home is None:  # a submodule (rotations.generated, rotations.accuracy, ...), as an attribute
        try:
            return importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as e:
            if e.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{home}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__) | set(_HOME))
