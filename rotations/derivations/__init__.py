"""SymPy derivations behind every generated kernel (no NumPy here).

Each module mirrors a generated one: ``derivations/so3.py`` -> ``generated/so3.py`` ->
``rotations.exp_map`` / ``rotations.log_map``.  The chapters import these functions to show
the algebra; :mod:`rotations.codegen` imports their ``KERNELS`` to print the code.
"""
from . import axis_angle, euler, quaternion, series, so3  # noqa: F401
