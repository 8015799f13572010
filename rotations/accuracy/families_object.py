"""Search families of the ``Rotation`` object's operations."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..rotation import Rotation
from ..slerp import Slerp
from .family import Args, Ctx, Family, LdErr, MpErr, Outs, Params, _scipy
from .references import (
    EPS,
    LD,
    F64Array,
    _abs_err,
    _apply_ref_ld,
    _ld,
    _ld_canon_err,
    _ld_norm,
    _ld_qmul,
    _ld_slerp,
    _ld_unit,
    _mp_canon_refs,
    _mp_err,
    _mp_neg,
    _mp_scaled,
    _mp_unit,
    _mpv,
    _pow2_scaled,
    err_eps,
    mp,
    mp_qmul,
    mp_quat_matrix,
    mp_slerp,
)
from .sampling import _slerp_sample, _vectors, sample_quats, sample_unit_quats


# -- Rotation-object operations that run their own generated kernels (rotations.derivations.ops) -
def _rot_new(q: ArrayLike) -> Rotation:
    """A Rotation holding exactly the float64 quaternions ``q`` (no renormalisation), as the object
    itself stores them after ``from_quat``: the operation's kernel then sees the sampled input."""
    from rotations.rotation import _new

    return _new(np.array(q, dtype=np.float64))


def _stored(params: Params, keys: tuple[str, ...] = ("q",)) -> Params:
    """The refinement's perturbed quaternions made what a Rotation stores again (``from_quat``)."""
    return dict(params, **{k: sample_unit_quats.__wrapped__(None, 0, q=params[k]) for k in keys})  # type: ignore[attr-defined]  # functools.wraps sets it


def _compose_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _ld_canon_err(outs[0], _ld_unit(_ld_qmul(_ld(ctx["p"]), _ld(ctx["q"]))))


def _compose_mp(args: Args, p: Params, outs: Outs) -> float:
    return _mp_err(outs[0], _mp_canon_refs(_mp_unit(mp_qmul(_mpv(p["p"]), _mpv(p["q"])))))


def _apply_ld(inverse: bool) -> LdErr:
    def f(ctx: Ctx, outs: Outs) -> F64Array:
        v = ctx["v"]
        ref = _apply_ref_ld(ctx["q"], v, inverse)
        s = _ld_norm(_ld(v) / np.abs(v).max(axis=1, keepdims=True)) * np.abs(_ld(v)).max(axis=1)
        err: F64Array = (np.abs(_ld(outs[0]) - ref).max(axis=1) / s / LD(EPS)).astype(np.float64)
        return err

    return f


def _apply_mp(inverse: bool) -> MpErr:
    def f(args: Args, p: Params, outs: Outs) -> float:
        M = mp_quat_matrix(_mpv(p["q"]))
        if inverse:
            M = M.T
        v = _mpv(p["v"])
        ref = M * mp.matrix(v)
        s = mp.sqrt(sum(x * x for x in v))
        return float(max(abs(a - ref[i]) for i, a in enumerate(_mpv(outs[0]))) / s / EPS)

    return f


def _apply_fn(inverse: bool) -> Callable[[ArrayLike, ArrayLike], F64Array]:
    def run(q: ArrayLike, v: ArrayLike) -> F64Array:
        return _rot_new(q).apply(v, inverse=inverse)

    return run


def _slerp_fn(p: Any, q: Any, t: Any) -> F64Array:
    """Slerp between the keys p (time 0) and q (time 1) at ``t``: the public object for one input;
    for a batch, the generated kernel exactly as ``Slerp.__call__`` runs it on the rows' key pairs
    (one Slerp object holds one chain of keys, so a batch of independent pairs has no public call)."""
    from .. import slerp as _s

    if np.ndim(t) == 0:
        return Slerp([0.0, 1.0], _rot_new(np.stack([p, q])))(float(t)).as_quat()
    out: F64Array = _s._K["slerp"].own(np.asarray(p), np.asarray(q), np.asarray(t, dtype=np.float64))
    return out


def _slerp_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref, amb = _ld_slerp(ctx["p"], ctx["q"], ctx["t"])
    e = _ld_canon_err(outs[0], ref)
    if amb.any():  # (p* q)_w ~ 0: both arcs are (up to rounding) the shorter one
        ref2, _ = _ld_slerp(ctx["p"][amb], ctx["q"][amb], ctx["t"][amb], other_arc=True)
        e[amb] = np.minimum(e[amb], _ld_canon_err(outs[0][amb], ref2))
    return e


def _slerp_mp(args: Args, prm: Params, outs: Outs) -> float:
    p, q, t = _mpv(prm["p"]), _mpv(prm["q"]), mp.mpf(float(prm["t"]))
    r, amb = mp_slerp(p, q, t)
    refs = _mp_canon_refs(r)
    if amb:
        refs += _mp_canon_refs(mp_slerp(p, q, t, other_arc=True)[0])
    return _mp_err(outs[0], refs)


def _scipy_slerp(args: Args) -> Outs:
    """scipy's Slerp formula, on scipy's own operations: p * from_rotvec(t * (p^-1 q).as_rotvec())."""
    R = _scipy()
    p, q, t = (R.from_quat(_pow2_scaled(args[0]), scalar_first=True), R.from_quat(_pow2_scaled(args[1]), scalar_first=True), args[2])
    return ((p * R.from_rotvec((p.inv() * q).as_rotvec() * t[:, None])).as_quat(canonical=True, scalar_first=True),)


def _magnitude_ld(ctx: Ctx, outs: Outs) -> F64Array:
    q = _ld(ctx["q"])
    return _abs_err(outs[0][:, None], (2 * np.arctan2(_ld_norm(q[:, 1:]), np.abs(q[:, 0])))[:, None])


def _magnitude_mp(args: Args, p: Params, outs: Outs) -> float:
    q = _mpv(p["q"])
    return err_eps([outs[0]], [2 * mp.atan2(mp.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2), abs(q[0]))])


def _from_quat_ld(ctx: Ctx, outs: Outs) -> F64Array:
    q = _ld(ctx["q"])
    q = q / np.abs(q).max(axis=1, keepdims=True)
    ref = q / _ld_norm(q)[:, None]
    ref = np.where(ref[:, :1] < 0, -ref, ref)
    e = _abs_err(outs[0], ref)
    alt = ctx["q"][:, 0] == 0
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _from_quat_mp(args: Args, p: Params, outs: Outs) -> float:
    q = _mp_unit(_mp_scaled(_mpv(p["q"])))
    q = _mp_neg(q) if q[0] < 0 else q
    return _mp_err(outs[0], [q, _mp_neg(q)] if q[0] == 0 else [q])


def rotation_families() -> list[Family]:
    """The Rotation object's own kernels: composition, apply (and its inverse), Slerp, magnitude,
    from_quat's normalisation.  Inputs are the unit quaternions the object stores, taken as exact;
    the references are for the rotation ``q/|q|`` of those float64 values."""
    R = _scipy

    def sq(a: Any) -> Any:
        return R().from_quat(_pow2_scaled(a), scalar_first=True)

    return [
        Family(
            "Rotation.__mul__", lambda p, q: (_rot_new(p) * _rot_new(q)).as_quat(),
            lambda rng, n: {"p": sample_unit_quats(rng, n), "q": sample_unit_quats(rng, n)},
            lambda p: ((p["p"], p["q"]), p), {"quat": (_compose_ld, _compose_mp)},
            scipy=lambda args: ((sq(args[0]) * sq(args[1])).as_quat(canonical=True, scalar_first=True),),
            project=lambda p: _stored(p, ("p", "q")),
            domain="pairs of stored unit quaternions (from_quat of sampled q); reference pq/|pq|, w >= 0",
        ),
        Family(
            "Rotation.apply", _apply_fn(False),
            lambda rng, n: {"q": sample_unit_quats(rng, n), "v": _vectors(rng, n)},
            lambda p: ((p["q"], p["v"]), p), {"vector (/ |v|)": (_apply_ld(False), _apply_mp(False))},
            scipy=lambda args: (sq(args[0]).apply(args[1]),), project=_stored,
            domain="stored unit q; vectors as the axes times 10**U(-300, 299); reference R(q/|q|) v, error relative to |v|",
        ),
        Family(
            "Rotation.apply(inverse)", _apply_fn(True),
            lambda rng, n: {"q": sample_unit_quats(rng, n), "v": _vectors(rng, n)},
            lambda p: ((p["q"], p["v"]), p), {"vector (/ |v|)": (_apply_ld(True), _apply_mp(True))},
            scipy=lambda args: (sq(args[0]).apply(args[1], inverse=True),), project=_stored,
            domain="as for Rotation.apply; reference R(q/|q|)^T v",
        ),
        Family(
            "Slerp", _slerp_fn, _slerp_sample, lambda p: ((p["p"], p["q"], p["t"]), p),
            {"quat": (_slerp_ld, _slerp_mp)},
            scipy=_scipy_slerp, project=lambda p: _stored(dict(p, t=np.clip(p["t"], 0.0, 1.0)), ("p", "q")),
            domain="key pairs a sampled rotation apart (up to pi + 0.5), t in [0, 1] toward 0, 1/2, 1; "
                   "both arcs accepted where |(p* q)_w| <= 64 eps",
        ),
        Family(
            "Rotation.magnitude", lambda q: _rot_new(q).magnitude(),
            lambda rng, n: {"q": sample_unit_quats(rng, n)}, lambda p: ((p["q"],), p),
            {"angle": (_magnitude_ld, _magnitude_mp)},
            scipy=lambda args: (sq(args[0]).magnitude(),), project=_stored,
            domain="stored unit q; reference 2 atan2(|q_v|, |q_w|) of the float64 q",
        ),
        Family(
            "Rotation.from_quat", lambda q: Rotation.from_quat(q).as_quat(),
            lambda rng, n: {"q": sample_quats(rng, n)}, lambda p: ((p["q"],), p),
            {"quat": (_from_quat_ld, _from_quat_mp)},
            scipy=lambda args: (sq(args[0]).as_quat(canonical=True, scalar_first=True),),
            domain="as for quat_to_matrix; reference q/|q| with w >= 0 (either sign where q_w = 0)",
        ),
    ]


def _scipy_qmul(p: Any, q: Any) -> Any:
    R = _scipy()
    return (R.from_quat(_pow2_scaled(p), scalar_first=True) * R.from_quat(_pow2_scaled(q), scalar_first=True)).as_quat(scalar_first=True)
