# GENERATED FILE — do not edit by hand. Regenerate with `python -m rotations.codegen` (make regen).
"""Kernels printed from rotations.derivations; see rotations.codegen."""
