"""The public functions: one per generated kernel, each a docstring over a runner built from the kernel's records.

Every function here is one line (or a few: Euler sequences, degrees) over a runner of :mod:`rotations._api`
built from its generated kernel's argument records (:mod:`rotations.spec`), which the derivation declares.
:mod:`rotations` re-exports them; the conventions are stated there.
"""
from __future__ import annotations

import math
from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import conventions
from ._api import RUNNERS as _K
from ._api import as_real as _as_real
from ._api import check_atol as _check_atol
from ._api import check_flag as _check_flag
from ._api import run_rows as _run_rows
from ._api import validated as _validated
from ._doc import documented as _documented
from .generated import SIGNATURES as _SIGNATURES
from .generated import so3 as _so3
from .spec import ATOL, Arg, Finite, NormBelow
from .spec import index_text as _index_text

#: A float64 array: what every function returns (a single input's scalar output is ``np.float64``).
FloatArray = NDArray[np.float64]
#: vee is not one kernel (a check, then a NumPy gather); its argument record is written here.
_S_ARG = Arg("S", (3, 3), (Finite(),))
_VEE_ATOL = "atol : float, optional\n        Tolerance of the skew-symmetry check (default :data:`ATOL`)."


@_documented("hat", {"w": "Vectors"})
def hat(w: ArrayLike) -> FloatArray:
    """Skew-symmetric matrix ``[w]x`` with ``hat(w) @ v == cross(w, v)``.

    Examples
    --------
    >>> hat([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    return cast(FloatArray, _K["hat"](w))


@_documented((_S_ARG,), {"S": "Skew-symmetric matrices within ``atol`` (``max |S + S^T| <= atol``)"}, errors=("``S`` is not skew-symmetric",),
             returns="ndarray, shape (..., 3)", options=_VEE_ATOL, option_errors=("``atol`` is negative or not finite", "``atol`` is not real numeric"))
def vee(S: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Inverse of :func:`hat`: ``(S[2,1], S[0,2], S[1,0])``.

    Examples
    --------
    >>> vee(hat([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """
    tol = _check_atol(atol)
    M = _validated(S, _S_ARG)
    asym = np.abs(M + np.swapaxes(M, -1, -2)).max(axis=(-1, -2))
    if np.any(asym > tol):
        raise ValueError(f"S is not skew-symmetric: max |S + S^T| = {float(np.max(asym)):.3g} exceeds atol = {tol:g}")
    return np.stack([M[..., 2, 1], M[..., 0, 2], M[..., 1, 0]], axis=-1)



@_documented("exp_map", {"w": "Rotation vectors (axis times angle, radians)"})
def exp_map(w: ArrayLike) -> FloatArray:
    """Rotation matrix ``exp(hat(w))`` by Rodrigues' formula (Taylor branch for ``|w| < 1e-4``).

    Examples
    --------
    >>> exp_map([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    return cast(FloatArray, _K["exp_map"](w))


@_documented("log_map", {"R": "Rotation matrices"})
def log_map(R: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Rotation vector ``w`` with ``exp_map(w) == R`` and ``|w|`` in ``[0, pi]``.

    At ``|w| = pi`` both ``w`` and ``-w`` are logarithms; either may be returned.

    Examples
    --------
    >>> log_map(rot_z(0.5))
    array([0. , 0. , 0.5])
    """
    return cast(FloatArray, _K["log_map"](R, atol=atol))


@_documented("angle_between", {"R1, R2": "Rotation matrices"})
def angle_between(R1: ArrayLike, R2: ArrayLike, *, atol: float = ATOL) -> FloatArray | np.float64:
    """Geodesic distance on SO(3): the angle in ``[0, pi]`` of the relative rotation ``R1^T R2``.

    Computed as ``2 atan2(|D|_F^2, 2 |vee(R1^T D - D^T R1)|)`` with ``D = R2 - R1`` (derived in
    ``rotations.derivations.so3``): accurate to a few eps at every angle, where
    ``arccos((tr(R1^T R2) - 1)/2)`` loses half the digits near 0 and near pi, and insensitive to
    first order to the inputs' departure from orthogonality (it measures the angle between the
    nearest rotations).  Symmetric in its arguments up to rounding.

    Examples
    --------
    >>> round(float(angle_between(rot_z(0.25), rot_z(1.0))), 12)
    0.75
    >>> angle_between(np.eye(3), [rot_x(0.5), rot_y(np.pi)]).round(12)
    array([0.5       , 3.14159265])
    """
    return cast("FloatArray | np.float64", _K["angle_between"](R1, R2, atol=atol))


#: The elementary rotations differ only in the axis: one docstring for the three.
_ELEMENTARY_DOC = """Elementary rotation about {axis}.

    Examples
    --------
    {example}
    """


def rot_x(angle: ArrayLike) -> FloatArray:
    return cast(FloatArray, _K["rot_x"](angle))


def rot_y(angle: ArrayLike) -> FloatArray:
    return cast(FloatArray, _K["rot_y"](angle))


def rot_z(angle: ArrayLike) -> FloatArray:
    return cast(FloatArray, _K["rot_z"](angle))


for _f, _example in [(rot_x, ">>> rot_x(0.0).shape\n    (3, 3)"), (rot_y, ">>> rot_y([0.0, 1.0]).shape\n    (2, 3, 3)"),
                     (rot_z, ">>> np.round(rot_z(np.pi / 2) @ [1.0, 0.0, 0.0], 12)\n    array([0., 1., 0.])")]:
    _axis = _f.__name__[-1]
    _f.__doc__ = _ELEMENTARY_DOC.format(axis=_axis.upper(), example=_example)
    _documented(_f.__name__, {"angle": f"Angles in radians; a list is a batch (``rot_{_axis}([0.5])`` has shape ``(1, 3, 3)``)"})(_f)


_SEQ_DOC = """seq : str, optional
        Axis sequence in scipy's spelling: lowercase letters are rotations about the fixed axes
        (extrinsic), uppercase about the moving axes (intrinsic); ``'xyz'`` (the default) is
        ``Rz(gamma) @ Ry(beta) @ Rx(alpha)``, ``'ZYX'`` aerospace yaw-pitch-roll, ``'zxz'`` proper
        Euler angles.  Intrinsic ``'IJK'`` with ``(a, b, c)`` is extrinsic ``'kji'`` with ``(c, b, a)``.
    degrees : bool, optional
        Angles in degrees instead of radians."""
_SEQ_ERRORS = ("``seq`` is not a valid sequence", "``seq`` is not a str")


def _degrees(degrees: object) -> bool:
    """``degrees`` checked: only True or False (a string, a number or an array would otherwise be
    read by its truth value, ``'False'`` as True), as the ``Rotation`` methods require."""
    return _check_flag(degrees, "degrees")


def _euler_in(angles: ArrayLike, seq: str, degrees: bool) -> tuple[object, str]:
    """``angles`` in radians and in the order of the extrinsic sequence, and that sequence."""
    ext = conventions.parse(seq)
    if degrees or ext != seq:
        a = _as_real(angles, "angles", (3,))
        with np.errstate(all="ignore"):  # a tiny angle in radians may underflow: not the caller's event
            angles = np.deg2rad(a) if degrees else a
        if ext != seq:
            # a view for a batch (the kernels read any strides); one triple is copied, so that it
            # takes the compiled single path, which wants a contiguous array
            angles = angles[..., ::-1] if angles.ndim > 1 else angles[::-1].copy()
    return angles, ext


def _euler_out(angles: FloatArray, degrees: bool) -> FloatArray:
    return np.rad2deg(angles) if degrees else angles


@_documented("euler_to_matrix", {"angles": "``(alpha, beta, gamma)``, the angles about the axes of ``seq`` in its order (radians)"},
             options=_SEQ_DOC, option_errors=_SEQ_ERRORS)
def euler_to_matrix(angles: ArrayLike, seq: str = "xyz", degrees: bool = False) -> FloatArray:
    """The rotation matrix of Euler angles about the axes of ``seq``.

    For an extrinsic ``seq = 'ijk'``, ``R = R_k(gamma) @ R_j(beta) @ R_i(alpha)``; the default
    ``'xyz'`` is ``Rz(gamma) @ Ry(beta) @ Rx(alpha)`` (scipy's extrinsic ``'xyz'``).

    Examples
    --------
    >>> np.allclose(euler_to_matrix([0.1, 0.2, 0.3]), rot_z(0.3) @ rot_y(0.2) @ rot_x(0.1))
    True
    >>> np.allclose(euler_to_matrix([30.0, 20.0, 10.0], "ZYX", degrees=True), euler_to_matrix(np.radians([10.0, 20.0, 30.0])))
    True
    """
    if type(seq) is str and seq == "xyz" and degrees is False:  # the default, without the sequence's bookkeeping
        return cast(FloatArray, _K["euler_to_matrix"](angles))
    a, ext = _euler_in(angles, seq, _degrees(degrees))
    return cast(FloatArray, _K[conventions.kernel_name("euler_to_matrix", ext)](a))


@_documented("matrix_to_euler", {"R": "Rotation matrices"}, options=_SEQ_DOC, option_errors=_SEQ_ERRORS)
def matrix_to_euler(R: ArrayLike, seq: str = "xyz", degrees: bool = False, *, atol: float = ATOL) -> FloatArray:
    """Euler angles about the axes of ``seq`` with ``euler_to_matrix(angles, seq) == R``.

    Tait–Bryan sequences (three different axes): ``beta`` in ``[-pi/2, pi/2]``; proper Euler
    sequences (first axis = last axis): ``beta`` in ``[0, pi]``; the other two angles in
    ``[-pi, pi]``.  At gimbal lock (``|beta| = pi/2``, resp. ``beta`` in ``{0, pi}``) only
    ``alpha +- gamma`` is determined and the *third* angle is set to 0, for every ``seq`` (scipy's
    choice: at exact lock our angles are scipy's; away from it, where scipy's are well-defined,
    they agree too).  Exact lock means the entries that measure ``cos(beta)`` (Tait–Bryan) or
    ``sin(beta)`` (proper) are exactly 0; scipy also zeroes the third angle within ``1e-7`` of lock
    (and warns), where its angles recompose ``R`` only to about ``1e-7``: ours recompose ``R`` to
    rounding there and everywhere.

    Examples
    --------
    >>> np.round(matrix_to_euler(euler_to_matrix([0.1, 0.2, 0.3])), 12)
    array([0.1, 0.2, 0.3])
    >>> np.round(matrix_to_euler(euler_to_matrix([10.0, 20.0, 30.0], "zxz", degrees=True), "zxz", degrees=True), 9)
    array([10., 20., 30.])

    At exact lock (pitch 90 degrees, roll 0.7) only yaw - roll is determined: roll is set to 0, yaw carries it:

    >>> R = np.round(euler_to_matrix([0.0, np.pi / 2, 0.0], "ZYX")) @ rot_x(0.7)
    >>> np.round(matrix_to_euler(R, "ZYX"), 12) + 0.0
    array([-0.7       ,  1.57079633,  0.        ])
    """
    if type(seq) is str and seq == "xyz" and degrees is False:
        return cast(FloatArray, _K["matrix_to_euler"](R, atol=atol))
    deg = _degrees(degrees)
    return _euler_out(_K[conventions.extraction_kernel("matrix_to_euler", seq)](R, atol=atol), deg)


@_documented("euler_to_quat_xyz", {"angles": "``(alpha, beta, gamma)`` about the axes of ``seq`` (radians)"}, options=_SEQ_DOC, option_errors=_SEQ_ERRORS)
def euler_to_quat(angles: ArrayLike, seq: str = "xyz", degrees: bool = False) -> FloatArray:
    """The unit quaternion ``(w, x, y, z)``, ``w >= 0``, of Euler angles about the axes of ``seq``.

    For an extrinsic ``seq = 'ijk'``, ``q = q_k(gamma) q_j(beta) q_i(alpha)`` with ``q_i(t) =
    (cos t/2, sin t/2 e_i)`` (the product of half-angle axis quaternions, no matrix in between).

    Examples
    --------
    >>> np.allclose(quat_to_matrix(euler_to_quat([0.1, 0.2, 0.3], "zyz")), euler_to_matrix([0.1, 0.2, 0.3], "zyz"))
    True
    """
    a, ext = _euler_in(angles, seq, _degrees(degrees))
    return cast(FloatArray, _K[f"euler_to_quat_{ext}"](a))


@_documented("quat_to_euler_xyz", {"q": "Quaternions ``(w, x, y, z)`` (normalised by the kernel)"}, options=_SEQ_DOC, option_errors=_SEQ_ERRORS)
def quat_to_euler(q: ArrayLike, seq: str = "xyz", degrees: bool = False) -> FloatArray:
    """Euler angles about the axes of ``seq`` of the rotation of a (not necessarily unit) quaternion.

    Ranges and the gimbal-lock choice as in :func:`matrix_to_euler`.

    Examples
    --------
    >>> np.round(quat_to_euler(euler_to_quat([0.1, 0.2, 0.3], "XZX"), "XZX"), 12)
    array([0.1, 0.2, 0.3])
    """
    deg = _degrees(degrees)
    return _euler_out(_K[conventions.extraction_kernel("quat_to_euler", seq)](q), deg)


@_documented("axis_angle_to_matrix", {"axis": "Rotation axes, need not be unit", "angle": "Angles in radians"})
def axis_angle_to_matrix(axis: ArrayLike, angle: ArrayLike) -> FloatArray:
    """``R = cos(t) I + sin(t) [v]x + (1 - cos t) v v^T`` with ``v = axis / |axis|``.

    Examples
    --------
    >>> np.allclose(axis_angle_to_matrix([0, 0, 2.0], 0.5), rot_z(0.5))
    True
    """
    return cast(FloatArray, _K["axis_angle_to_matrix"](axis, angle))


@_documented("matrix_to_axis_angle", {"R": "Rotation matrices"},
             returns="axis : ndarray, shape (..., 3)\n    angle : ndarray, shape (...), or ``np.float64`` for a single matrix")
def matrix_to_axis_angle(R: ArrayLike, *, atol: float = ATOL) -> tuple[FloatArray, FloatArray | np.float64]:
    """Unit axis and angle in ``[0, pi]`` of a rotation matrix.

    At the identity the axis is undefined and ``(1, 0, 0)`` is returned; at ``angle = pi`` either
    sign of the axis is right.

    Examples
    --------
    >>> axis, angle = matrix_to_axis_angle(rot_y(0.25))
    >>> axis, round(float(angle), 12)
    (array([0., 1., 0.]), 0.25)
    """
    return cast("tuple[FloatArray, FloatArray | np.float64]", _K["matrix_to_axis_angle"](R, atol=atol))


@_documented("quat_to_matrix", {"q": "Quaternions, scalar first"})
def quat_to_matrix(q: ArrayLike) -> FloatArray:
    """Rotation matrix of a quaternion ``(w, x, y, z)``; ``q`` need not be unit (``R x = q x q* / |q|^2``).

    Examples
    --------
    >>> np.allclose(quat_to_matrix([np.cos(0.25), 0, 0, np.sin(0.25)]), rot_z(0.5))
    True
    """
    return cast(FloatArray, _K["quat_to_matrix"](q))


@_documented("matrix_to_quat", {"R": "Rotation matrices"})
def matrix_to_quat(R: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Unit quaternion ``(w, x, y, z)`` with ``w >= 0`` by largest-pivot extraction.

    Examples
    --------
    >>> np.round(matrix_to_quat(rot_x(np.pi)), 12)
    array([0., 1., 0., 0.])
    """
    return cast(FloatArray, _K["matrix_to_quat"](R, atol=atol))


@_documented("quat_multiply", {"p, q": "Quaternions, scalar first"})
def quat_multiply(p: ArrayLike, q: ArrayLike) -> FloatArray:
    """Hamilton product ``p q`` (scalar first); ``quat_to_matrix(p q) == quat_to_matrix(p) @ quat_to_matrix(q)``.

    The product is returned as computed (not renormalised, sign not flipped): it is an algebraic
    operation.

    Examples
    --------
    >>> quat_multiply([0, 1.0, 0, 0], [0, 0, 1.0, 0])
    array([0., 0., 0., 1.])
    """
    return cast(FloatArray, _K["quat_multiply"](p, q))


@_documented("quat_angle_between", {"p, q": "Quaternions, scalar first (any non-zero: each is a rotation up to its norm)"})
def quat_angle_between(p: ArrayLike, q: ArrayLike) -> FloatArray | np.float64:
    """Angle in ``[0, pi]`` of the rotation from ``p`` to ``q``: :func:`angle_between` for quaternions.

    Computed as ``2 atan2(|vec d|, |d_w|)`` with ``d = p* q`` (derived in
    ``rotations.derivations.ops``), each component of ``d`` a compensated dot product rounded once:
    accurate to a few eps at every angle (``2 arccos(|p . q|)`` loses half the digits near 0).
    ``q`` and ``-q`` are the same rotation, so the angle is the shorter one.

    Examples
    --------
    >>> p = rotvec_to_quat([0.0, 0.0, 0.25])
    >>> round(float(quat_angle_between(p, rotvec_to_quat([0.0, 0.0, 1.0]))), 12)
    0.75
    >>> quat_angle_between([1.0, 0, 0, 0], [[0, 1.0, 0, 0], [-1.0, 0, 0, 0]])
    array([3.14159265, 0.        ])
    """
    return cast("FloatArray | np.float64", _K["quat_angle_between"](p, q))


@_documented("rotvec_to_quat", {"w": "Rotation vectors (as :func:`exp_map`)"})
def rotvec_to_quat(w: ArrayLike) -> FloatArray:
    """Unit quaternion ``(cos(t/2), sin(t/2) w/t)``, ``t = |w|``, sign chosen so that ``w >= 0``.

    Examples
    --------
    >>> rotvec_to_quat([0.0, 0.0, 0.0])
    array([1., 0., 0., 0.])
    """
    return cast(FloatArray, _K["rotvec_to_quat"](w))


@_documented("quat_to_rotvec", {"q": "Quaternions, scalar first"})
def quat_to_rotvec(q: ArrayLike) -> FloatArray:
    """Rotation vector (``|w| <= pi``) of a quaternion ``(w, x, y, z)``; ``q`` need not be unit.

    Examples
    --------
    >>> np.round(quat_to_rotvec([np.cos(0.25), 0, 0, np.sin(0.25)]), 12)
    array([0. , 0. , 0.5])
    """
    return cast(FloatArray, _K["quat_to_rotvec"](q))


@_documented("quat_to_mrp", {"q": "Quaternions, scalar first (need not be unit)"})
def quat_to_mrp(q: ArrayLike) -> FloatArray:
    """Modified Rodrigues parameters ``p = v / (|q| + |w|) sign(w)`` of quaternions ``(w, x, y, z)``: the
    stereographic projection of ``q / |q|`` from ``-1``, ``p = tan(t/4) u`` for the rotation by ``t`` about
    ``u``.  The representative with ``|p| <= 1`` (angle at most pi), as scipy's ``as_mrp``.

    Examples
    --------
    >>> np.round(quat_to_mrp([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]), 12)  # 90 degrees about z
    array([0.        , 0.        , 0.41421356])
    """
    return cast(FloatArray, _K["quat_to_mrp"](q))


@_documented("mrp_to_quat", {"p": "Modified Rodrigues parameters; ``|p| > 1`` (the shadow set) is accepted"})
def mrp_to_quat(p: ArrayLike) -> FloatArray:
    """Unit quaternion ``(1 - |p|^2, 2 p) / (1 + |p|^2)`` of modified Rodrigues parameters, sign chosen so
    that ``w >= 0``: ``p`` and its shadow ``-p / |p|^2`` give the same quaternion.

    Examples
    --------
    >>> mrp_to_quat([0.0, 0.0, 1.0])  # 180 degrees about z
    array([0., 0., 0., 1.])
    >>> mrp_to_quat([0.0, 0.0, 0.5])
    array([0.6, 0. , 0. , 0.8])
    >>> bool(np.allclose(mrp_to_quat([0.0, 0.0, -2.0]), [0.6, 0.0, 0.0, 0.8]))  # its shadow -p/|p|^2
    True
    """
    return cast(FloatArray, _K["mrp_to_quat"](p))


@_documented("left_jacobian", {"w": "Rotation vectors (radians), any angle (``J_l`` is entire)"})
def left_jacobian(w: ArrayLike) -> FloatArray:
    """Left Jacobian of SO(3), ``J_l(w) = sum_n hat(w)**n / (n+1)! = I + a S + b S^2``.

    ``S = hat(w)``, ``t = |w|``, ``a = (1 - cos t)/t^2``, ``b = (t - sin t)/t^3`` (Taylor polynomials
    below ``t^2 = 1``, derived in ``rotations.derivations.jacobians``).  It is the derivative of
    ``exp_map`` seen from the left: ``exp_map(w + d) = exp_map(J_l(w) @ d) @ exp_map(w) + O(|d|^2)``.
    Also ``J_l(w) = exp_map(w) @ J_r(w)`` and ``J_l(w).T = J_r(w) = J_l(-w)``.

    Examples
    --------
    >>> np.round(left_jacobian([0.0, 0.0, np.pi / 2]) * np.pi / 2, 12)
    array([[ 1.        , -1.        ,  0.        ],
           [ 1.        ,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  1.57079633]])
    """
    return cast(FloatArray, _K["left_jacobian"](w))


@_documented("right_jacobian", {"w": "Rotation vectors (radians), any angle"})
def right_jacobian(w: ArrayLike) -> FloatArray:
    """Right Jacobian of SO(3), ``J_r(w) = J_l(-w) = I - a S + b S^2`` (see :func:`left_jacobian`).

    The derivative of ``exp_map`` seen from the right:
    ``exp_map(w + d) = exp_map(w) @ exp_map(J_r(w) @ d) + O(|d|^2)``.

    Examples
    --------
    >>> w = np.array([0.3, -0.2, 0.9])
    >>> bool(np.all(right_jacobian(w) == left_jacobian(w).T))
    True
    """
    return cast(FloatArray, _K["right_jacobian"](w))


@_documented("left_jacobian_inv", {"w": "Rotation vectors (radians) inside the ball ``|w| < 2 pi``"})
def left_jacobian_inv(w: ArrayLike) -> FloatArray:
    """Inverse of the left Jacobian, ``J_l(w)^-1 = I - S/2 + c S^2``, for ``|w| < 2 pi``.

    ``S = hat(w)``, ``t = |w|``, ``c = (1 - (t/2) cot(t/2))/t^2`` (Taylor polynomial below
    ``t^2 = 1``).  It is the derivative of ``log_map`` seen from the left:
    ``log_map(exp_map(d) @ exp_map(w)) = w + J_l(w)^-1 @ d + O(|d|^2)`` for ``|w| < pi``.
    ``c`` has a pole at ``t = 2 pi``, where ``J_l`` is singular: the domain is the open ball.

    Examples
    --------
    >>> w = np.array([0.3, -0.2, 0.9])
    >>> np.allclose(left_jacobian_inv(w) @ left_jacobian(w), np.eye(3), rtol=0, atol=1e-15)
    True
    """
    return cast(FloatArray, _K["left_jacobian_inv"](w))


@_documented("right_jacobian_inv", {"w": "Rotation vectors (radians) inside the ball ``|w| < 2 pi``"})
def right_jacobian_inv(w: ArrayLike) -> FloatArray:
    """Inverse of the right Jacobian, ``J_r(w)^-1 = I + S/2 + c S^2``, for ``|w| < 2 pi`` (see :func:`left_jacobian_inv`).

    The derivative of ``log_map`` seen from the right:
    ``log_map(exp_map(w) @ exp_map(d)) = w + J_r(w)^-1 @ d + O(|d|^2)`` for ``|w| < pi``.

    Examples
    --------
    >>> right_jacobian_inv([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    return cast(FloatArray, _K["right_jacobian_inv"](w))


@_documented("euler_rates_matrix", {"angles": "``(alpha, beta, gamma)`` in radians"})
def euler_rates_matrix(angles: ArrayLike) -> FloatArray:
    """Matrix ``E`` with ``omega = E @ (alpha', beta', gamma')`` for ``R = Rz(gamma) Ry(beta) Rx(alpha)``.

    ``omega`` is the spatial angular velocity, ``hat(omega) = R' R^T``; the body angular velocity is
    ``R.T @ omega``.  ``E = (Rz(gamma) Ry(beta) e_x, Rz(gamma) e_y, e_z)`` and ``det E = cos(beta)``:
    at gimbal lock, ``beta = +-pi/2``, ``E`` is singular and the rates cannot be recovered from
    ``omega``.

    Examples
    --------
    >>> np.round(euler_rates_matrix([0.2, np.pi / 2, 0.0]), 12) + 0.0  # gimbal lock: columns 0 and 2 parallel
    array([[ 0.,  0.,  0.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  1.]])
    """
    return cast(FloatArray, _K["euler_rates_matrix"](angles))


def is_rotation(R: ArrayLike, atol: float = ATOL) -> bool | NDArray[np.bool_]:
    """Whether ``R`` is a rotation: ``|R R^T - I|_F <= atol`` and ``det R > 0``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Matrices; NaN or inf entries give ``False``.
    atol : float, optional
        Tolerance (default :data:`ATOL`).

    Returns
    -------
    bool for a single matrix, a bool array of the batch shape otherwise.

    Raises
    ------
    ValueError
        If ``R`` has the wrong shape; if ``atol`` is negative or not finite.
    TypeError
        If ``R`` or ``atol`` is not real numeric.

    Examples
    --------
    >>> is_rotation(np.eye(3)), is_rotation(np.diag([1.0, 1.0, -1.0]))
    (True, False)
    """
    tol = _check_atol(atol)
    M = _as_real(R, "R", (3, 3))
    batch = M.shape[:-2]
    f = M.reshape(-1, 9)  # a view where one exists; run_rows reads any layout in chunks
    err, det = np.empty(f.shape[0]), np.empty(f.shape[0])
    # The kernel reads the input as it is (no masked copy of it): a NaN or inf entry makes the
    # residual, a sum of squares that includes each row's |r|^2 - 1, NaN or inf, so the row fails
    # err <= tol.  Compiled code raises no floating-point exceptions, whatever the caller's errstate.
    _run_rows(_so3.rotation_residual, [f], [err, det])  # one compiled type, whatever R's layout
    ok = (err <= tol) & (det > 0)
    return bool(ok[0]) if batch == () else ok.reshape(batch)


# --- SE(3): twists xi = (w, v), rotation first (scipy's exponential coordinates) ---------------------
#: The 4x4 arguments of the SE(3) functions that are not one kernel: checked here, then split into
#: the rotation block and the translation column for the kernels (whose own rules check the block).
_T_ARG = Arg("T", (4, 4), (Finite(),))
_X_ARG = Arg("X", (4, 4), (Finite(),))
_T_ATOL = "atol : float, optional\n        Tolerance of the rotation block's check, ``|R R^T - I|_F <= atol`` (default :data:`ATOL`)."
_X_ATOL = "atol : float, optional\n        Tolerance of the skew-symmetry check of ``X[..., :3, :3]`` (default :data:`ATOL`)."
_ATOL_ERRORS = ("``atol`` is negative or not finite", "``atol`` is not real numeric")
_T_ERRORS = ("the bottom row of ``T`` is not exactly ``(0, 0, 0, 1)``",
             "the rotation block ``T[..., :3, :3]`` is not a rotation within ``atol`` or has ``det <= 0``")
#: The inverse Jacobians' domain, ``|w| < 2 pi``, checked on the rotation part before the kernel runs.
_W_INV_ARG = Arg("xi[..., :3]", (3,), (_SIGNATURES["se3_left_jacobian_inv"].inputs[0].rules[0], NormBelow(2 * math.pi)))


def _bottom_row_checked(M: FloatArray, name: str) -> None:
    """Refuse a 4x4 whose bottom row is not exactly ``(0, 0, 0, 1)`` (naming ``name`` and the first bad index)."""
    bad = np.any(M[..., 3, :] != np.array([0.0, 0.0, 0.0, 1.0]), axis=-1)
    if np.any(bad):
        batch = M.shape[:-2]
        i = int(np.argmax(bad.reshape(-1)))
        row = M.reshape(-1, 4, 4)[i, 3].tolist()
        raise ValueError(f"{name} must have the bottom row (0, 0, 0, 1), got {tuple(row)}" + (_index_text(i, batch) if batch else ""))


def _on_blocks(kernel: str, T: ArrayLike, atol: float) -> FloatArray:
    """``kernel(R, t, atol=atol)`` on the blocks of the rigid transforms ``T``; the rotation block's
    errors name ``T[..., :3, :3]``."""
    tol = _check_atol(atol)
    M = _validated(T, _T_ARG)
    _bottom_row_checked(M, "T")
    try:
        return cast(FloatArray, _K[kernel](M[..., :3, :3], M[..., :3, 3], atol=tol))
    except ValueError as exc:
        msg = str(exc)
        if msg.startswith("R "):
            raise ValueError("T[..., :3, :3]" + msg[1:]) from None
        raise


@_documented("se3_hat", {"xi": "Twists ``(w, v)``, rotation first"})
def se3_hat(xi: ArrayLike) -> FloatArray:
    """The 4x4 twist matrix ``[[hat(w), v], [0, 0]]`` of ``xi = (w, v)``.

    Examples
    --------
    >>> se3_hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    array([[ 0., -3.,  2.,  4.],
           [ 3.,  0., -1.,  5.],
           [-2.,  1.,  0.,  6.],
           [ 0.,  0.,  0.,  0.]])
    """
    return cast(FloatArray, _K["se3_hat"](xi))


@_documented((_X_ARG,), {"X": "Twist matrices ``[[hat(w), v], [0, 0]]``"},
             errors=("``X[..., :3, :3]`` is not skew-symmetric within ``atol``", "the bottom row of ``X`` is not exactly zero"),
             returns="ndarray, shape (..., 6)", options=_X_ATOL, option_errors=_ATOL_ERRORS)
def se3_vee(X: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Inverse of :func:`se3_hat`: ``(X[2,1], X[0,2], X[1,0], X[0,3], X[1,3], X[2,3])``.

    Examples
    --------
    >>> se3_vee(se3_hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]))
    array([1., 2., 3., 4., 5., 6.])
    """
    tol = _check_atol(atol)
    M = _validated(X, _X_ARG)
    if np.any(M[..., 3, :] != 0):
        batch = M.shape[:-2]
        i = int(np.argmax(np.any(M[..., 3, :] != 0, axis=-1).reshape(-1)))
        raise ValueError(f"X must have a zero bottom row, got {tuple(M.reshape(-1, 4, 4)[i, 3].tolist())}" + (_index_text(i, batch) if batch else ""))
    S = M[..., :3, :3]
    asym = np.abs(S + np.swapaxes(S, -1, -2)).max(axis=(-1, -2))
    if np.any(asym > tol):
        raise ValueError(f"X[..., :3, :3] is not skew-symmetric: max |S + S^T| = {float(np.max(asym)):.3g} exceeds atol = {tol:g}")
    return np.stack([M[..., 2, 1], M[..., 0, 2], M[..., 1, 0], M[..., 0, 3], M[..., 1, 3], M[..., 2, 3]], axis=-1)


@_documented("se3_exp", {"xi": "Twists (exponential coordinates) ``(w, v)``, rotation first, as scipy's ``[rx, ry, rz, vx, vy, vz]``"})
def se3_exp(xi: ArrayLike) -> FloatArray:
    """Rigid transform ``exp(se3_hat(xi)) = [[exp_map(w), J_l(w) v], [0, 1]]``.

    The twist matrix ``X`` satisfies ``X^4 = -t^2 X^2`` (``t = |w|``), so the series closes to
    ``I + X + (1 - cos t)/t^2 X^2 + (t - sin t)/t^3 X^3`` (derived in ``rotations.derivations.se3``):
    the rotation block is :func:`exp_map`, the translation :func:`left_jacobian` of ``w`` times ``v``.

    Examples
    --------
    >>> np.round(se3_exp([0.0, 0.0, np.pi / 2, 1.0, 0.0, 0.0]), 12)
    array([[ 0.        , -1.        ,  0.        ,  0.63661977],
           [ 1.        ,  0.        ,  0.        ,  0.63661977],
           [ 0.        ,  0.        ,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  0.        ,  1.        ]])
    """
    return cast(FloatArray, _K["se3_exp"](xi))


@_documented((_T_ARG,), {"T": "Rigid transforms ``[[R, t], [0, 1]]``"}, errors=_T_ERRORS,
             returns="ndarray, shape (..., 6)", options=_T_ATOL, option_errors=_ATOL_ERRORS)
def se3_log(T: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Twist ``xi = (w, v)`` with ``se3_exp(xi) == T``: ``w = log_map(R)`` (``|w| <= pi``), ``v = J_l(w)^-1 t``.

    At ``|w| = pi`` both ``(w, J_l(w)^-1 t)`` and ``(-w, J_l(-w)^-1 t)`` are logarithms; either may be returned.

    Examples
    --------
    >>> T = se3_exp([0.0, 0.0, 0.5, 1.0, 2.0, 3.0])
    >>> np.round(se3_log(T), 12)
    array([0. , 0. , 0.5, 1. , 2. , 3. ])
    """
    return _on_blocks("se3_log_rt", T, atol)


@_documented((_T_ARG,), {"T": "Rigid transforms ``[[R, t], [0, 1]]``"}, errors=_T_ERRORS,
             returns="ndarray, shape (..., 6, 6)", options=_T_ATOL, option_errors=_ATOL_ERRORS)
def se3_adjoint(T: ArrayLike, *, atol: float = ATOL) -> FloatArray:
    """Adjoint ``Ad(T) = [[R, 0], [hat(t) R, R]]`` in the (w, v) order: ``T se3_hat(xi) T^-1 = se3_hat(Ad(T) xi)``.

    Examples
    --------
    >>> se3_adjoint(np.array([[1.0, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]))[3:, :3]
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    return _on_blocks("se3_adjoint_rt", T, atol)


@_documented("se3_left_jacobian", {"xi": "Twists ``(w, v)``, rotation first, any angle"})
def se3_left_jacobian(xi: ArrayLike) -> FloatArray:
    """Left Jacobian of SE(3), ``sum_n ad(xi)^n / (n+1)! = [[J_l(w), 0], [Q(w, v), J_l(w)]]``.

    ``Q`` is Barfoot's closed form (``State Estimation for Robotics``, eq. 7.86, here in the (w, v)
    order), reduced to ``a V + b (W V + V W) + e1 (w.v) W + e3 (w.v) W^2`` (``W = hat(w)``,
    ``V = hat(v)``, Taylor polynomials below ``|w|^2 = 1``; derived in ``rotations.derivations.se3``).
    ``se3_exp(xi + d) = se3_exp(J_l(xi) d) se3_exp(xi) + O(|d|^2)``.

    Examples
    --------
    >>> se3_left_jacobian([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])[3:, :3] + 0.0  # Q = V/2 at w = 0 (+ 0.0: no -0.)
    array([[ 0. ,  0. ,  0. ],
           [ 0. ,  0. , -0.5],
           [ 0. ,  0.5,  0. ]])
    """
    return cast(FloatArray, _K["se3_left_jacobian"](xi))


@_documented("se3_right_jacobian", {"xi": "Twists ``(w, v)``, rotation first, any angle"})
def se3_right_jacobian(xi: ArrayLike) -> FloatArray:
    """Right Jacobian of SE(3), ``J_r(xi) = J_l(-xi)`` (see :func:`se3_left_jacobian`).

    ``se3_exp(xi + d) = se3_exp(xi) se3_exp(J_r(xi) d) + O(|d|^2)``.

    Examples
    --------
    >>> xi = np.array([0.3, -0.2, 0.9, 1.0, 2.0, -0.5])
    >>> np.allclose(se3_right_jacobian(xi), se3_left_jacobian(-xi), rtol=0, atol=1e-15)
    True
    """
    return cast(FloatArray, _K["se3_right_jacobian"](xi))


def _inverse_domain(xi: ArrayLike) -> FloatArray:
    a = _as_real(xi, "xi", (6,))
    _validated(a[..., :3], _W_INV_ARG)
    return a


@_documented("se3_left_jacobian_inv", {"xi": "Twists ``(w, v)`` whose rotation part is inside the ball ``|w| < 2 pi``"},
             errors=("the rotation part ``xi[..., :3]`` has norm ``>= 2 pi``",))
def se3_left_jacobian_inv(xi: ArrayLike) -> FloatArray:
    """Inverse of the SE(3) left Jacobian, ``[[J^-1, 0], [-J^-1 Q J^-1, J^-1]]`` with ``J^-1 = left_jacobian_inv(w)``, for ``|w| < 2 pi``.

    Examples
    --------
    >>> xi = np.array([0.3, -0.2, 0.9, 1.0, 2.0, -0.5])
    >>> np.allclose(se3_left_jacobian_inv(xi) @ se3_left_jacobian(xi), np.eye(6), rtol=0, atol=1e-15)
    True
    """
    return cast(FloatArray, _K["se3_left_jacobian_inv"](_inverse_domain(xi)))


@_documented("se3_right_jacobian_inv", {"xi": "Twists ``(w, v)`` whose rotation part is inside the ball ``|w| < 2 pi``"},
             errors=("the rotation part ``xi[..., :3]`` has norm ``>= 2 pi``",))
def se3_right_jacobian_inv(xi: ArrayLike) -> FloatArray:
    """Inverse of the SE(3) right Jacobian, ``J_r(xi)^-1 = J_l(-xi)^-1``, for ``|w| < 2 pi`` (see :func:`se3_left_jacobian_inv`).

    Examples
    --------
    >>> bool(np.all(se3_right_jacobian_inv(np.zeros(6)) == np.eye(6)))
    True
    """
    return cast(FloatArray, _K["se3_right_jacobian_inv"](_inverse_domain(xi)))


# Shown, pickled and documented as rotations.<name>, where users find them (as NumPy does for its
# submodules' functions); rotations re-exports every public function of this module.
for _fn in [v for k, v in list(globals().items()) if not k.startswith("_") and callable(v) and getattr(v, "__module__", None) == __name__]:
    _fn.__module__ = "rotations"
del _fn
