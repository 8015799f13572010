# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
"""Kernels printed from rotations.derivations; see rotations.codegen."""
from . import axis_angle, euler, euler_seq, jacobians, ops, quaternion, se3, so3

#: Every generated module, in the registry's order (rotations._api builds the public functions from their SIGNATURES).
MODULES = (so3, euler, euler_seq, axis_angle, quaternion, ops, jacobians, se3,)
