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

import numpy as np  # noqa: F401  (the functions' docstring examples run in this namespace: doctest.testmod(rotations))

from ._threads import get_num_threads as get_num_threads  # not in __all__ (conversions and checks)
from ._threads import set_num_threads as set_num_threads
from .functions import (
    angle_between,
    axis_angle_to_matrix,
    euler_rates_matrix,
    euler_to_matrix,
    euler_to_quat,
    exp_map,
    hat,
    is_rotation,
    left_jacobian,
    left_jacobian_inv,
    log_map,
    matrix_to_axis_angle,
    matrix_to_euler,
    matrix_to_quat,
    quat_multiply,
    quat_to_euler,
    quat_to_matrix,
    quat_to_rotvec,
    right_jacobian,
    right_jacobian_inv,
    rot_x,
    rot_y,
    rot_z,
    rotvec_to_quat,
    se3_adjoint,
    se3_exp,
    se3_hat,
    se3_left_jacobian,
    se3_left_jacobian_inv,
    se3_log,
    se3_right_jacobian,
    se3_right_jacobian_inv,
    se3_vee,
    vee,
)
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
    "rotvec_to_quat",
    "quat_to_rotvec",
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
    "nearest_rotation",
]

# The functions are documented, pickled and shown as rotations.<name>, where users find them (as NumPy
# does for its submodules' functions); the classes keep their modules (rotations.rotation, rotations.slerp).
for _name in __all__:
    _obj = globals()[_name]
    if getattr(_obj, "__module__", None) == "rotations.functions":
        _obj.__module__ = __name__
del _name, _obj
