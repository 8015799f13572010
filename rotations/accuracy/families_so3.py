"""Search families of the SO(3) conversions (exp/log, axis-angle, quaternions, elementary Euler)."""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import functions as rot
from . import calculus
from .families_euler import euler_seq_families
from .families_object import _scipy_qmul, rotation_families
from .family import Args, Ctx, Family, Outs, Params, _rotvec_family_build, _scipy
from .references import (
    EPS,
    LD,
    TOL_PI,
    F64Array,
    LDArray,
    Mat,
    Num,
    Vec,
    _abs_err,
    _angle_err,
    _antipode,
    _flat,
    _ld,
    _ld_axis_angle,
    _ld_distance,
    _ld_euler,
    _ld_exp,
    _ld_hat,
    _ld_mrp_quat,
    _ld_norm,
    _ld_qmul,
    _ld_quat_angle,
    _ld_quat_matrix,
    _ld_quat_mrp,
    _ld_quat_rotvec,
    _ld_rotvec_quat,
    _ld_rx,
    _ld_ry,
    _ld_rz,
    _mp_antipode,
    _mp_err,
    _mp_near_pi,
    _mp_neg,
    _mp_principal,
    _mp_unit_quat_rotvec,
    _mpv,
    _near_pi,
    _pow2_scaled,
    _principal,
    _round,
    angle_err_eps,
    err_eps,
    mp,
    mp_axis_angle,
    mp_distance,
    mp_euler,
    mp_exp,
    mp_hat,
    mp_mrp_quat,
    mp_qmul,
    mp_quat_angle,
    mp_quat_matrix,
    mp_quat_mrp,
    mp_rotvec_quat,
    mp_rx,
    mp_ry,
    mp_rz,
)
from .sampling import _quats_of_magnitude, sample_axes, sample_magnitudes, sample_mrps, sample_quats, sample_rotvecs, sample_scalar_angles


def _matrix_from_w(params: Params) -> tuple[Args, Ctx]:
    w = params["w"]
    return (_ld_exp(w).astype(np.float64),), {"wp": _principal(w)}


def _mp_matrix_from_w(p: Params) -> Args:
    return (_round(mp_exp(_mpv(p["w"]))),)


def _mp_log_refs(p: Params) -> list[Vec]:
    wp = _mp_principal(_mpv(p["w"]))
    return [wp, _mp_antipode(wp)] if _mp_near_pi(wp) else [wp]


def _err_or_twin(wp: LDArray, out: F64Array, ref: LDArray, twin: Callable[[Any], LDArray]) -> F64Array:
    """Error of ``out`` against ``ref``, and where ``|wp|`` is at pi (two answers are right) the smaller
    of that and its error against ``twin(rows)``, the other answer on those rows."""
    e = _abs_err(out, ref)
    alt = _near_pi(wp)
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(out[alt], twin(alt)))
    return e


def _log_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _err_or_twin(ctx["wp"], outs[0], ctx["wp"], lambda alt: _antipode(ctx["wp"][alt]))


def _axis_ref(wp: LDArray) -> LDArray:
    t = _ld_norm(wp)
    return np.where((t > 0)[:, None], wp / np.where(t > 0, t, LD(1))[:, None], np.array([1, 0, 0], dtype=LD))


def _aa_axis_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _axis_ref(ctx["wp"])
    return _err_or_twin(ctx["wp"], outs[0], ref, lambda alt: -ref[alt])


def _aa_axis_mp(args: Args, p: Params, outs: Outs) -> float:
    wp = _mp_principal(_mpv(p["w"]))
    t = mp.sqrt(sum(x * x for x in wp))
    v = [x / t for x in wp] if t != 0 else [mp.mpf(1), mp.mpf(0), mp.mpf(0)]
    return _mp_err(outs[0], [v, _mp_neg(v)] if _mp_near_pi(wp) else [v])


def _aa_angle_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _abs_err(outs[1], _ld_norm(ctx["wp"]))


def _aa_angle_mp(args: Args, p: Params, outs: Outs) -> float:
    wp = _mp_principal(_mpv(p["w"]))
    return err_eps([outs[1]], [mp.sqrt(sum(x * x for x in wp))])


def _quat_from_w(params: Params) -> tuple[Args, Ctx]:
    return _matrix_from_w(params)


def _mq_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _ld_rotvec_quat(ctx["wp"])
    return _err_or_twin(ctx["wp"], outs[0], ref, lambda alt: -ref[alt])


def _mq_mp(args: Args, p: Params, outs: Outs) -> float:
    wp = _mp_principal(_mpv(p["w"]))
    q = mp_rotvec_quat(wp)
    return _mp_err(outs[0], [q, _mp_neg(q)] if _mp_near_pi(wp) else [q])


def _pair_from_w(params: Params) -> tuple[Args, Ctx]:
    """``R1 = round(exp(w1))`` and ``R2 = round(exp(w1) exp(d))`` (rounded from 80 bits): rotations
    up to rounding.  The reference is the angle between the rotations nearest to these float64
    matrices (their polar factors), not ``|d|``: the matrices' rounding moves that by up to ~3 eps,
    which no function of them can recover."""
    E1 = _ld_exp(params["w1"])
    R1, R2 = E1.astype(np.float64), (E1 @ _ld_exp(params["d"])).astype(np.float64)
    return (R1, R2), {"R1": R1, "R2": R2}


def _mp_pair_from_w(p: Params) -> Args:
    E1 = mp_exp(_mpv(p["w1"]))
    return _round(E1), _round(E1 * mp_exp(_mpv(p["d"])))


def _distance_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _abs_err(np.asarray(outs[0])[:, None], _ld_distance(ctx["R1"], ctx["R2"])[:, None])


def _distance_mp(args: Args, p: Params, outs: Outs) -> float:
    return err_eps([outs[0]], [mp_distance(*(mp.matrix(np.asarray(a).tolist()) for a in args))])


def _scipy_distance(args: Args) -> Outs:
    R = _scipy()
    return ((R.from_matrix(args[0]).inv() * R.from_matrix(args[1])).magnitude(),)


def _qpair_from_w(params: Params) -> tuple[Args, Ctx]:
    """``p`` sampled at any scale, ``q = round(p r(d) s)`` with ``r(d)`` the quaternion of ``d`` and ``s``
    a scale of its own: pairs at every angle, down to 0 and up to pi; the reference is the exact angle
    of these float64 pairs."""
    p = params["p"]
    q = np.asarray(_ld_qmul(_ld(p), _ld_rotvec_quat(params["d"])) * _ld(params["s"])[:, None]).astype(np.float64)
    return (p, q), {"p": p, "q": q}


def _qangle_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _abs_err(np.asarray(outs[0])[:, None], np.asarray(_ld_quat_angle(_ld(ctx["p"]), _ld(ctx["q"])))[:, None])


def _qangle_mp(args: Args, p: Params, outs: Outs) -> float:
    return err_eps([outs[0]], [mp_quat_angle(_mpv(args[0]), _mpv(args[1]))])


def _scipy_quat_distance(args: Args) -> Outs:
    R = _scipy()
    return ((R.from_quat(_pow2_scaled(args[0]), scalar_first=True).inv() * R.from_quat(_pow2_scaled(args[1]), scalar_first=True)).magnitude(),)


def _err_or_neg(out: F64Array, ref: LDArray, alt: Any) -> F64Array:
    """The error against ``ref``, or against ``-ref`` where that is smaller on the rows ``alt`` (two right answers)."""
    e = _abs_err(out, ref)
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(out[alt], -ref[alt]))
    return e


def _rq_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _ld_rotvec_quat(ctx["w"])
    return _err_or_neg(outs[0], ref, np.abs(ref[:, 0]) <= LD(TOL_PI))  # cos(t/2) ~ (pi - t)/2: the antipodal ambiguity


def _rq_mp(args: Args, p: Params, outs: Outs) -> float:
    q = mp_rotvec_quat(_mpv(p["w"]))
    if q[0] < 0:
        q = _mp_neg(q)
    return _mp_err(outs[0], [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q])


def _qr_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _err_or_neg(outs[0], _ld_quat_rotvec(ctx["q"]), ctx["q"][:, 0] == 0)


def _qr_mp(args: Args, p: Params, outs: Outs) -> float:
    q = _mpv(p["q"])
    ref = _mp_unit_quat_rotvec(q)
    return _mp_err(outs[0], [ref, _mp_neg(ref)] if q[0] == 0 else [ref])


def _qp_ld(ctx: Ctx, outs: Outs) -> F64Array:
    # q_w = 0, a half turn: p and -p (|p| = 1) are both the representative (the kernel reads w's sign bit)
    return _err_or_neg(outs[0], _ld_quat_mrp(ctx["q"]), ctx["q"][:, 0] == 0)


def _qp_mp(args: Args, p: Params, outs: Outs) -> float:
    q = _mpv(p["q"])
    ref = mp_quat_mrp(q)
    return _mp_err(outs[0], [ref, _mp_neg(ref)] if q[0] == 0 else [ref])


def _pq_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _ld_mrp_quat(ctx["p"])
    return _err_or_neg(outs[0], ref, np.abs(ref[:, 0]) <= LD(TOL_PI))  # |p| ~ 1: w ~ 0, q and -q equally canonical


def _pq_mp(args: Args, p: Params, outs: Outs) -> float:
    q = mp_mrp_quat(_mpv(p["p"]))
    return _mp_err(outs[0], [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q])


def _scipy_canonical(q: Any) -> Any:
    """scipy's quaternions (scalar first) with ``w >= 0``, as ours (its canonical form breaks the tie at ``w = 0`` otherwise)."""
    return np.where(q[..., :1] < 0, -q, q)


def _qm_scale(p: Any, q: Any) -> LDArray:
    scale: LDArray = _ld_norm(_ld(p)) * _ld_norm(_ld(q))
    return scale


def _qmul_ld(ctx: Ctx, outs: Outs) -> F64Array:
    p, q = ctx["p"], ctx["q"]
    return _abs_err(outs[0] / 1.0, _ld_qmul(_ld(p), _ld(q))) / _qm_scale(p, q).astype(np.float64)


def _qmul_mp(args: Args, prm: Params, outs: Outs) -> float:
    p, q = _mpv(prm["p"]), _mpv(prm["q"])
    s = mp.sqrt(sum(x * x for x in p)) * mp.sqrt(sum(x * x for x in q))
    r = mp_qmul(p, q)
    return float(max(abs(a - b) for a, b in zip(_mpv(outs[0]), r)) / s / EPS)


def _qmul_scipy_ld(ctx: Ctx, outs: Outs) -> F64Array:
    """scipy returns the normalised product with either sign: compare with p q / (|p||q|)."""
    p, q = ctx["p"], ctx["q"]
    ref = _ld_qmul(_ld(p), _ld(q)) / _qm_scale(p, q)[:, None]
    return np.minimum(_abs_err(outs[0], ref), _abs_err(outs[0], -ref))


def _qmul_scipy_mp(args: Args, prm: Params, outs: Outs) -> float:
    p, q = _mpv(prm["p"]), _mpv(prm["q"])
    s = mp.sqrt(sum(x * x for x in p)) * mp.sqrt(sum(x * x for x in q))
    r = [x / s for x in mp_qmul(p, q)]
    return _mp_err(outs[0], [r, _mp_neg(r)])


def _euler_from_ang(params: Params) -> tuple[Args, Ctx]:
    a = params["angles"]
    R = _ld_euler(a)
    return (R.astype(np.float64),), {"R": R, "angles": a}


def _recomp_ld(ctx: Ctx, outs: Outs) -> F64Array:
    """The exact matrix of the returned angles against the exact rotation the input was rounded from."""
    err: F64Array = (np.abs(_ld_euler(outs[0]).reshape(-1, 9) - ctx["R"].reshape(-1, 9)).max(axis=1) / LD(EPS)).astype(np.float64)
    return err


def _recomp_mp(args: Args, p: Params, outs: Outs) -> float:
    R = mp_euler(_mpv(p["angles"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler(_mpv(outs[0]))), _flat(R))) / EPS)


def _inside(b: Any) -> NDArray[np.bool_]:
    inside: NDArray[np.bool_] = np.abs(b) < math.pi / 2
    return inside


def _euler_angles_ld(ctx: Ctx, outs: Outs) -> F64Array:
    a = ctx["angles"]
    e = _angle_err(outs[0], _ld(a))
    return np.where(_inside(a[:, 1]), e, np.nan)  # |beta| > pi/2 maps to other angles; = pi/2: lock


def _euler_angles_mp(args: Args, p: Params, outs: Outs) -> float:
    return angle_err_eps(outs[0], _mpv(p["angles"])) if abs(p["angles"][1]) < math.pi / 2 else math.nan


def _elementary_family(name: str, fn: Callable[..., Any], ld_rot: Callable[[LDArray], LDArray], mp_rot: Callable[[Num], Mat], scipy_axis: str) -> Family:
    return Family(
        name,
        fn,
        lambda rng, n: {"a": sample_scalar_angles(rng, n)},
        lambda p: ((p["a"],), {"a": p["a"]}),
        {"matrix": (lambda ctx, o: _abs_err(o[0], ld_rot(_ld(ctx["a"]))), lambda a, p, o: err_eps(o[0], mp_rot(mp.mpf(float(p["a"])))))},
        scipy=lambda args: (_scipy().from_euler(scipy_axis, args[0][:, None]).as_matrix(),),
        domain="+-(angles as for exp_map), near +-pi/2, uniform in [-2 pi, 2 pi], up to 1e6 rad",
    )


def families() -> list[Family]:
    """One :class:`Family` per public function (``vee`` and ``is_rotation`` are not conversions) and
    per Rotation operation that runs a kernel of its own (:func:`rotation_families`)."""

    R = _scipy
    es = euler_seq_families()
    out = [
        Family(
            "hat", rot.hat, lambda rng, n: {"w": sample_rotvecs(rng, n)}, _rotvec_family_build,
            {"matrix": (lambda ctx, o: _abs_err(o[0], _ld_hat(_ld(ctx["w"]))), lambda a, p, o: err_eps(o[0], mp_hat(_mpv(p["w"]))))},
            domain="rotation vectors as for exp_map",
        ),
        Family(
            "exp_map", rot.exp_map, lambda rng, n: {"w": sample_rotvecs(rng, n)}, _rotvec_family_build,
            {"matrix": (lambda ctx, o: _abs_err(o[0], _ld_exp(ctx["w"])), lambda a, p, o: err_eps(o[0], mp_exp(_mpv(p["w"]))))},
            scipy=lambda args: (R().from_rotvec(args[0]).as_matrix(),),
            domain="|w| in [0, pi + 0.5], theta -> 0 (down to 1e-320), near 1e-4, 2pi/3, pi (both sides); axes as sampled",
        ),
        Family(
            "log_map", rot.log_map, lambda rng, n: {"w": sample_rotvecs(rng, n, tiny_exp=-150)}, _matrix_from_w,
            {"rotvec": (_log_ld, lambda a, p, o: _mp_err(o[0], _mp_log_refs(p)))},
            scipy=lambda args: (R().from_matrix(args[0]).as_rotvec(),),
            exact_inputs=_mp_matrix_from_w,
            domain="R = round(exp(w)), w as for exp_map with non-zero components >= 1e-150",
        ),
        Family(
            "angle_between", rot.angle_between,
            lambda rng, n: {"w1": sample_rotvecs(rng, n, tiny_exp=-150), "d": sample_rotvecs(rng, n, tiny_exp=-150)},
            _pair_from_w, {"angle": (_distance_ld, _distance_mp)},
            scipy=_scipy_distance, exact_inputs=_mp_pair_from_w,
            domain="R1 = round(exp(w1)), R2 = round(exp(w1) exp(d)), w1 and d as for log_map; reference: the angle between the float64 matrices' polar factors",
        ),
        Family(
            "quat_angle_between", rot.quat_angle_between,
            lambda rng, n: {"p": _quats_of_magnitude(rng, n), "d": sample_rotvecs(rng, n, tiny_exp=-150),
                            "s": sample_magnitudes(rng, n, -60, 60)},
            _qpair_from_w, {"angle": (_qangle_ld, _qangle_mp)},
            scipy=_scipy_quat_distance,
            domain="p sampled, scaled by 10**U(-60, 60); q = round(p r(d)) scaled by 10**U(-60, 60), d as for log_map (angles 0 to pi)",
        ),
        _elementary_family("rot_x", rot.rot_x, _ld_rx, mp_rx, "x"),
        _elementary_family("rot_y", rot.rot_y, _ld_ry, mp_ry, "y"),
        _elementary_family("rot_z", rot.rot_z, _ld_rz, mp_rz, "z"),
        *es[:2],
        Family(
            "axis_angle_to_matrix", rot.axis_angle_to_matrix,
            lambda rng, n: {"axis": sample_axes(rng, n) * sample_magnitudes(rng, n, -320, 300)[:, None], "angle": sample_scalar_angles(rng, n)},
            lambda p: ((p["axis"], p["angle"]), p),
            {"matrix": (lambda ctx, o: _abs_err(o[0], _ld_axis_angle(ctx["axis"], ctx["angle"])),
                        lambda a, p, o: err_eps(o[0], mp_axis_angle(_mpv(p["axis"]), mp.mpf(float(p["angle"])))))},
            domain="axes as sampled times 10**U(-320, 300) (subnormal included); angles as for rot_x",
        ),
        Family(
            "matrix_to_axis_angle", rot.matrix_to_axis_angle, lambda rng, n: {"w": sample_rotvecs(rng, n, tiny_exp=-150)}, _matrix_from_w,
            {"axis": (_aa_axis_ld, _aa_axis_mp), "angle": (_aa_angle_ld, _aa_angle_mp)},
            exact_inputs=_mp_matrix_from_w,
            domain="as for log_map",
        ),
        Family(
            "quat_to_matrix", rot.quat_to_matrix, lambda rng, n: {"q": sample_quats(rng, n)}, lambda p: ((p["q"],), p),
            {"matrix": (lambda ctx, o: _abs_err(o[0], _ld_quat_matrix(ctx["q"])), lambda a, p, o: err_eps(o[0], mp_quat_matrix(_mpv(p["q"]))))},
            scipy=lambda args: (R().from_quat(_pow2_scaled(args[0]), scalar_first=True).as_matrix(),),
            domain="q(w) for sampled w, random normal q, q_w = 0, either sign, scaled by 10**U(-300, 300)",
        ),
        Family(
            "matrix_to_quat", rot.matrix_to_quat, lambda rng, n: {"w": sample_rotvecs(rng, n, tiny_exp=-150)}, _matrix_from_w,
            {"quat": (_mq_ld, _mq_mp)},
            scipy=lambda args: (R().from_matrix(args[0]).as_quat(canonical=True, scalar_first=True),),
            exact_inputs=_mp_matrix_from_w,
            domain="as for log_map",
        ),
        Family(
            "quat_multiply", rot.quat_multiply,
            lambda rng, n: {"p": _quats_of_magnitude(rng, n), "q": _quats_of_magnitude(rng, n)},
            lambda p: ((p["p"], p["q"]), p),
            {"quat": (_qmul_ld, _qmul_mp)},
            scipy=lambda args: (_scipy_qmul(*args),),
            domain="pairs of sampled quaternions scaled by 10**U(-60, 60); error relative to |p||q|",
        ),
        Family(
            "rotvec_to_quat", rot.rotvec_to_quat, lambda rng, n: {"w": sample_rotvecs(rng, n)}, _rotvec_family_build,
            {"quat": (_rq_ld, _rq_mp)},
            scipy=lambda args: (R().from_rotvec(args[0]).as_quat(canonical=True, scalar_first=True),),
            domain="as for exp_map",
        ),
        Family(
            "quat_to_rotvec", rot.quat_to_rotvec, lambda rng, n: {"q": sample_quats(rng, n)}, lambda p: ((p["q"],), p),
            {"rotvec": (_qr_ld, _qr_mp)},
            scipy=lambda args: (R().from_quat(_pow2_scaled(args[0]), scalar_first=True).as_rotvec(),),
            domain="as for quat_to_matrix; reference: the exact rotation vector of the float64 q",
        ),
        Family(
            "quat_to_mrp", rot.quat_to_mrp, lambda rng, n: {"q": sample_quats(rng, n)}, lambda p: ((p["q"],), p),
            {"mrp": (_qp_ld, _qp_mp)},
            scipy=lambda args: (R().from_quat(_pow2_scaled(args[0]), scalar_first=True).as_mrp(),),
            domain="as for quat_to_matrix; reference: the exact p = sg v / (|q| + |q_w|) of the float64 q (sg = -1 where q_w < 0; both signs where q_w = 0)",
        ),
        Family(
            "mrp_to_quat", rot.mrp_to_quat, lambda rng, n: {"p": sample_mrps(rng, n)}, lambda p: ((p["p"],), p),
            {"quat": (_pq_ld, _pq_mp)},
            scipy=lambda args: (_scipy_canonical(R().from_mrp(args[0]).as_quat(scalar_first=True)),),
            domain="axes times tan(t/4), |p| within ulps of 1, shadows 1/tan(t/4), 10**U(-300, 149); reference: the exact (1 - |p|^2, 2p)/(1 + |p|^2), w >= 0",
            project=lambda p: {**p, "p": np.clip(p["p"], -1e149, 1e149)},
        ),
    ]
    from . import families_se3  # imports this module's siblings only: no cycle

    return out + es[2:] + calculus.families() + families_se3.families() + rotation_families()
