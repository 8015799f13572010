"""Accuracy of every public function against a 50-digit mpmath reference, in units of float64 eps.

``python -m rotations.accuracy`` prints the table (function, quantity, path, max error in eps,
worst input) and exits 1 if any error exceeds :data:`LIMIT_EPS`.  This module is a tool: it is not
imported by ``rotations/__init__.py`` and depends on mpmath and NumPy only (besides the package).

The reference formulas are written here directly from the mathematics, in mpmath at
``mp.dps = 50`` — Rodrigues' formula for ``exp``, the product ``Rz Ry Rx``, ``q v q*`` for the
quaternion matrix, ``(cos t/2, sin t/2 v)`` — independently of the generated code.

* Forward functions (``exp_map``, ``euler_to_matrix``, ...): the float64 input is taken as exact
  and the reference output is computed from it.
* Inverse functions (``log_map``, ``matrix_to_euler``, ``matrix_to_quat``, ...): the input is the
  float64-rounded value of an exactly computed rotation; the reference output is the known exact
  quantity it was built from (the rotation vector, the angles, ...).
* Error: max absolute entry difference divided by ``eps = 2**-52`` (angles, vectors, matrices and
  quaternions alike).  At ``theta = pi`` exactly (the float64 ``math.pi``) the other sign is also
  accepted: ``-q`` for quaternions, ``-v`` for an axis, ``w - 2 pi w/|w|`` for a rotation vector and
  ``2 pi - |w|`` for an angle (``|w|`` of the float64 ``pi * axis`` may exceed pi by an ulp or two).
* Both code paths are measured: ``batch`` (one call on the stacked inputs) and ``single`` (one call
  per input, which takes the scalar kernels).

The adversarial search
----------------------
``python -m rotations.accuracy --search N --seed S`` (``make accuracy``, N = 10**6) does not rely on
the list above.  Per public function (:func:`families`) it

1. samples N inputs weighted toward every singular region (:func:`sample_angles`,
   :func:`sample_axes`, :func:`sample_quats`, :func:`sample_euler`, :func:`sample_scalar_angles`):
   theta -> 0 (down to 1e-320), the Taylor switch, 2 pi/3 (the log's branch switch), theta -> pi
   from below and above, exactly 0 and the float64 pi, beta -> +-pi/2 from both sides and the
   float64 +-pi/2, q_w -> 0 and q_w = 0, nearly and exactly coordinate-aligned axes (the other
   components down to subnormal), huge and tiny magnitudes (10**+-300) where the API accepts them;
2. screens every output against an 80-bit reference (``np.longdouble``, x87 extended: 64-bit
   significand, checked by :func:`screening_precision`; its rounding is 1/4096 eps);
3. refines the worst 24 inputs per path: 4 rounds of 24 perturbations of a few ulps each,
   keeping any that is worse;
4. confirms the top 8 per path (both paths' candidates, on both paths) in 50-digit mpmath with the
   references of this module, and reports the worst confirmed error, its input, the number of
   inputs tried, and scipy's worst on the same sample (refined the same way) where scipy has the
   function;
5. checks the range guarantees on every sampled output: ``|log_map(R)| <= pi`` and
   ``|quat_to_rotvec(q)| <= pi`` (the exact norm of the float64 output, decided in mpmath near pi),
   ``matrix_to_axis_angle``'s angle in ``[0, fl(pi)]``, ``matrix_to_quat``'s ``w >= 0``.

References, precisely (error = max absolute entry difference / eps, eps = 2**-52):

* forward functions take the float64 input as exact: ``exp_map(w)`` for any ``|w|`` sampled (up to
  pi + 0.5) is compared with the exact ``exp`` of that ``w``; ``axis_angle_to_matrix`` with the
  exact rotation about ``axis/|axis|`` by the exact angle; ``quat_to_matrix`` with the exact
  ``q x q* / |q|^2`` (any non-zero scale); ``quat_multiply`` with the exact ``p q``, the error
  divided by ``|p| |q|`` (relative to the product's scale);
* ``quat_to_rotvec`` takes its float64 ``q`` as exact too, unnormalised: the reference is the
  rotation vector with ``|w| <= pi`` of ``q/|q|``, ``2 atan2(|v|, |q_w|)/|v| sign(q_w) v`` (both
  signs accepted only where ``q_w`` is exactly zero);
* ``quat_to_mrp`` likewise: the exact ``sg v / (|q| + |q_w|)`` of the float64 ``q``, ``sg = -1`` where
  ``q_w < 0`` (both signs accepted only where ``q_w`` is exactly zero: a half turn, ``|p| = 1``);
  ``mrp_to_quat`` takes its ``p`` as exact and is compared with ``(1 - |p|^2, 2 p) / (1 + |p|^2)``
  with ``w >= 0`` (both signs within ``TOL_PI`` of ``w = 0``, where ``|p|`` rounds to 1);
* inverse functions (``log_map``, ``matrix_to_axis_angle``, ``matrix_to_quat``,
  ``matrix_to_euler``) get the correctly rounded exact rotation ``round(exp(w))`` (or
  ``round(Rz Ry Rx)``) and are compared with the quantity it was built from, taken to the
  principal range: for ``|w| > pi`` the reference is ``w (1 - 2 pi/|w|)`` (the rotation vector of
  length ``2 pi - |w|`` of the same rotation), its axis and angle, and its quaternion with ``w >= 0``.
  Within ``TOL_PI`` (64 eps) of pi, where the rounded matrix cannot tell ``w`` from
  ``w - 2 pi w/|w|``, the antipodal reference (``-axis``, ``-q``) is accepted too.  Non-zero
  components of ``w`` are kept >= 1e-150 so that the rounded matrix keeps the axis (entries in the
  normal range); ``matrix_to_euler``'s angles are compared modulo 2 pi, for ``|beta| < pi/2`` only,
  its recomposition everywhere;
* ``angle_between`` gets ``round(exp(w1))`` and ``round(exp(w1) exp(d))`` and is compared with the
  geodesic distance between the rotations nearest to those float64 matrices (their polar factors,
  by Newton's iteration in 50 digits): the rounding of the matrices moves the distance by up to
  ~3 eps from ``|d|``, an error of the inputs, not of the function;
* the SE(3) functions (:mod:`.families_se3`) divide the error by ``max(1, max |reference entry|)``:
  ``se3_exp`` takes its twist as exact (``[[exp(hat(w)), J_l(w) v], [0, 1]]``, checked against
  ``mpmath.expm`` in ``tests/test_se3.py``); ``se3_log`` gets ``round(exp(xi))`` and is compared with the
  principal twist ``(w_p, J_l(w_p)^-1 t)`` of the exact transform (within ``TOL_PI`` of pi also with
  ``(-w_p, J_l(-w_p)^-1 t)``); ``se3_adjoint`` with the exact ``[[R, 0], [hat(t) R, R]]`` of its float64
  input; the Jacobians with ``[[J, 0], [Q, J]]``, ``Q`` in Barfoot's seven-term form (not the kernels'
  reduced one), the inverses with mpmath's inverse of that 6x6 at 80 digits.

What the search cannot do: it samples, so it proves nothing about the inputs it did not try; the
80-bit screen only ranks (only mpmath figures are reported); and it measures the error of one
reference definition -- a function can be "exact" for a different one.

Layout: :mod:`.references` (the mpmath and long-double formulas, written once), :mod:`.stress`
(the fixed stress set and :func:`measure`), :mod:`.sampling`, :mod:`.family` and the families
(:mod:`.families_so3`, :mod:`.families_euler`, :mod:`.families_object`, :mod:`.calculus` for the
Jacobians and Euler rates, :mod:`.families_se3` for rigid motions), :mod:`.search` (the adversarial search and its regression file) and
:mod:`.cli` (``python -m rotations.accuracy``).  This package re-exports their public names.
"""
from __future__ import annotations

from . import calculus, references, stress
from .cli import main
from .families_euler import LOCK_MARGIN, euler_seq_families
from .families_object import rotation_families
from .families_so3 import families
from .family import Family
from .references import (
    EPS,
    EULER_SEQS,
    LD,
    PI_LD,
    TOL_PI,
    angle_err_eps,
    err_eps,
    mp,
    mp_axis_angle,
    mp_distance,
    mp_euler,
    mp_euler_angles,
    mp_euler_seq,
    mp_euler_seq_quat,
    mp_exp,
    mp_hat,
    mp_log,
    mp_polar,
    mp_qmul,
    mp_quat_matrix,
    mp_quat_rotvec,
    mp_rotvec_quat,
    mp_rx,
    mp_ry,
    mp_rz,
    mp_slerp,
)
from .sampling import (
    CHUNK,
    sample_angles,
    sample_axes,
    sample_euler,
    sample_euler_seq,
    sample_magnitudes,
    sample_quats,
    sample_rotvecs,
    sample_scalar_angles,
    sample_unit_quats,
    screening_precision,
)
from .search import (
    ABOVE_LIMIT,
    N_CONFIRM,
    N_REFINE,
    REFINE_ROUNDS,
    REFINE_TRIES,
    WORSE_THAN_SCIPY,
    WORST_CASES,
    Found,
    describe_input,
    evaluate,
    exact_args,
    format_found,
    recheck,
    record,
    search,
    search_family,
    zlib_crc,
)
from .stress import (
    LIMIT_EPS,
    N_RANDOM,
    N_RANDOM_AXES,
    SEED,
    THETAS,
    Case,
    Measurement,
    axes,
    euler_cases,
    failures,
    format_table,
    measure,
    random_quats,
    rotvec_cases,
    self_check,
    table,
)

__all__ = [
    'ABOVE_LIMIT', 'CHUNK', 'Case', 'EPS', 'EULER_SEQS', 'Family', 'Found', 'LD', 'LIMIT_EPS', 'LOCK_MARGIN',
    'Measurement', 'N_CONFIRM', 'N_RANDOM', 'N_RANDOM_AXES', 'N_REFINE', 'PI_LD', 'REFINE_ROUNDS',
    'REFINE_TRIES', 'SEED', 'THETAS', 'TOL_PI', 'WORSE_THAN_SCIPY', 'WORST_CASES', 'angle_err_eps', 'axes',
    'describe_input', 'err_eps', 'euler_cases', 'euler_seq_families', 'evaluate', 'exact_args', 'failures',
    'families', 'format_found', 'format_table', 'main', 'measure', 'mp', 'mp_axis_angle', 'mp_distance',
    'mp_euler', 'mp_euler_angles', 'mp_euler_seq', 'mp_euler_seq_quat', 'mp_exp', 'mp_hat', 'mp_log',
    'mp_polar', 'mp_qmul', 'mp_quat_matrix', 'mp_quat_rotvec', 'mp_rotvec_quat', 'mp_rx', 'mp_ry', 'mp_rz',
    'mp_slerp', 'random_quats', 'recheck', 'record', 'rotation_families', 'rotvec_cases', 'sample_angles',
    'sample_axes', 'sample_euler', 'sample_euler_seq', 'sample_magnitudes', 'sample_quats', 'sample_rotvecs',
    'sample_scalar_angles', 'sample_unit_quats', 'screening_precision', 'search', 'search_family',
    'self_check', 'table', 'zlib_crc', 'calculus',
]

# The low-level helpers the book's chapters call to show how one measurement is made (a1, 10),
# and tests/test_euler_conventions.py's oracle: not in __all__.
_abs_err, _ld_exp, _mpv, _round = references._abs_err, references._ld_exp, references._mpv, references._round
_measure = stress._measure
