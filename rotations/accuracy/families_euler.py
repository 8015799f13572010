"""Search families of the 24 Euler sequences, both ways."""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import functions as rot
from .family import Args, Ctx, Family, Outs, Params, ScipyFn, _quiet, _scipy
from .references import (
    EPS,
    EULER_SEQS,
    LD,
    TOL_PI,
    F64Array,
    _abs_err,
    _angle_err,
    _by_seq,
    _flat,
    _is_proper,
    _ld,
    _ld_euler_angles1,
    _ld_euler_seq1,
    _ld_euler_seq_quat1,
    _ld_quat_matrix,
    _mp_err,
    _mp_neg,
    _mp_scaled,
    _mpv,
    _pow2_scaled,
    _round,
    _seq_index,
    angle_err_eps,
    err_eps,
    mp_euler_angles,
    mp_euler_seq,
    mp_euler_seq_quat,
    mp_quat_matrix,
)
from .sampling import _q2e_sample, sample_euler_seq


def _seq_fn(fn: Callable[[Any, str], Any]) -> Callable[[Any, Any], Any]:
    """A public ``fn(x, seq)`` as a search function of (x, sequence index): one call per sequence on
    the batch path (rows of one sequence stacked), one call per row on the single path."""

    def run(x: Any, idx: Any) -> Any:
        if np.ndim(idx) == 0:
            return fn(x, EULER_SEQS[int(idx)])
        idx = np.asarray(idx).astype(int)
        parts = {k: fn(x[idx == k], EULER_SEQS[k]) for k in np.unique(idx)}
        first = next(iter(parts.values()))
        out = np.empty((idx.shape[0],) + first.shape[1:])
        for k, v in parts.items():
            out[idx == k] = v
        return out

    return run


def _scipy_seq(f: Callable[[str, Any], Any]) -> ScipyFn:
    """scipy beside ours on mixed sequences: ``f(seq, x)`` per sequence present."""

    def run(args: Args) -> Outs:
        x, idx = args
        idx = np.asarray(idx).astype(int)
        first = None
        for k in np.unique(idx):
            v = f(EULER_SEQS[k], x[idx == k])
            if first is None:
                first = np.empty((idx.shape[0],) + v.shape[1:])
            first[idx == k] = v
        return (first,)

    return _quiet(run)


def _seq_args(p: Params) -> Args:
    return (p["angles"], _seq_index(p))


def _e2m_ld(ctx: Ctx, outs: Outs) -> F64Array:
    return _abs_err(outs[0], _by_seq(ctx["idx"], _ld_euler_seq1, ctx["angles"], shape=(3, 3)))


def _e2m_mp(args: Args, p: Params, outs: Outs) -> float:
    return err_eps(outs[0], mp_euler_seq(EULER_SEQS[int(args[1])], _mpv(p["angles"])))


def _e2q_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _by_seq(ctx["idx"], _ld_euler_seq_quat1, ctx["angles"], shape=(4,))
    e = _abs_err(outs[0], ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)  # w ~ 0: q and -q are both canonical up to rounding
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _e2q_mp(args: Args, p: Params, outs: Outs) -> float:
    q = mp_euler_seq_quat(EULER_SEQS[int(args[1])], _mpv(p["angles"]))
    return _mp_err(outs[0], [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q])


def _recomp_seq_ld(ctx: Ctx, outs: Outs) -> F64Array:
    """The exact matrix of the returned angles against the exact rotation ``ctx["R"]``."""
    back = _by_seq(ctx["idx"], _ld_euler_seq1, outs[0], shape=(3, 3))
    err: F64Array = (np.abs(back.reshape(-1, 9) - ctx["R"].reshape(-1, 9)).max(axis=1) / LD(EPS)).astype(np.float64)
    return err


def _inside_seq(idx: Any, b: Any) -> NDArray[np.bool_]:
    """beta strictly inside its range (no lock, no wrap-around): |b| < pi/2, or 0 < b < pi."""
    proper = np.array([_is_proper(EULER_SEQS[k]) for k in np.atleast_1d(idx)], dtype=bool)
    b = np.atleast_1d(b)
    inside: NDArray[np.bool_] = np.where(proper, (b > 0) & (b < math.pi), np.abs(b) < math.pi / 2)
    return inside


def _m2e_build(params: Params) -> tuple[Args, Ctx]:
    idx = _seq_index(params)
    R = _by_seq(idx, _ld_euler_seq1, params["angles"], shape=(3, 3))
    return (R.astype(np.float64), idx), {"R": R, "angles": params["angles"], "idx": idx}


def _m2e_recomp_mp(args: Args, p: Params, outs: Outs) -> float:
    seq = EULER_SEQS[int(args[1])]
    R = mp_euler_seq(seq, _mpv(p["angles"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler_seq(seq, _mpv(outs[0]))), _flat(R))) / EPS)


def _m2e_angles_ld(ctx: Ctx, outs: Outs) -> F64Array:
    a = ctx["angles"]
    e = _angle_err(outs[0], _ld(a))
    return np.where(_inside_seq(ctx["idx"], a[:, 1]), e, np.nan)


def _m2e_angles_mp(args: Args, p: Params, outs: Outs) -> float:
    if not _inside_seq(int(args[1]), p["angles"][1])[0]:
        return math.nan
    return angle_err_eps(outs[0], _mpv(p["angles"]))


def _m2e_exact(p: Params) -> Args:
    k = int(round(float(p.get("seq", 0.0))))
    return (_round(mp_euler_seq(EULER_SEQS[k], _mpv(p["angles"]))), k)


def _q2e_build(params: Params) -> tuple[Args, Ctx]:
    idx = _seq_index(params)
    return (params["q"], idx), {"q": params["q"], "idx": idx, "R": _ld_quat_matrix(params["q"])}


#: The angle error is reported where it is well conditioned: beta at least pi/6 from the lock
#: (Tait-Bryan |beta| <= pi/3, proper pi/6 <= beta <= 5 pi/6); elsewhere (up to and at the lock,
#: where the other two angles are ill-determined) the recomposition error measures the output.
LOCK_MARGIN = math.pi / 6


def _well_conditioned(idx: Any, b: Any) -> NDArray[np.bool_]:
    proper = np.array([_is_proper(EULER_SEQS[k]) for k in np.atleast_1d(idx)], dtype=bool)
    b = np.atleast_1d(np.asarray(b, dtype=float))
    ok: NDArray[np.bool_] = np.where(proper, np.abs(b - math.pi / 2) <= math.pi / 2 - LOCK_MARGIN, np.abs(b) <= math.pi / 2 - LOCK_MARGIN)
    return ok


def _q2e_angles_ld(ctx: Ctx, outs: Outs) -> F64Array:
    ref = _by_seq(ctx["idx"], _ld_euler_angles1, ctx["R"], shape=(3,))
    e = _angle_err(outs[0], ref)
    return np.where(_well_conditioned(ctx["idx"], ref[:, 1].astype(np.float64)), e, np.nan)


def _q2e_recomp_mp(args: Args, p: Params, outs: Outs) -> float:
    seq = EULER_SEQS[int(args[1])]
    R = mp_quat_matrix(_mpv(p["q"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler_seq(seq, _mpv(outs[0]))), _flat(R))) / EPS)


def _q2e_angles_mp(args: Args, p: Params, outs: Outs) -> float:
    seq = EULER_SEQS[int(args[1])]
    ref = mp_euler_angles(seq, mp_quat_matrix(_mp_scaled(_mpv(p["q"]))))
    if not _well_conditioned(int(args[1]), float(ref[1]))[0]:
        return math.nan
    return angle_err_eps(outs[0], ref)


def euler_seq_families() -> list[Family]:
    """The four Euler conversions over all 24 sequences (parameter ``seq``: an index into
    :data:`EULER_SEQS`); ``euler_to_matrix`` and ``matrix_to_euler`` replace the 'xyz'-only ones."""
    R = _scipy
    dom = "the 24 sequences ('xyz' a quarter of the rows); beta toward +-pi/2 (Tait-Bryan) or 0, pi (proper) from both sides and exactly"
    return [
        Family(
            "euler_to_matrix", _seq_fn(rot.euler_to_matrix), sample_euler_seq,
            lambda p: (_seq_args(p), {"angles": p["angles"], "idx": _seq_index(p)}),
            {"matrix": (_e2m_ld, _e2m_mp)},
            scipy=_scipy_seq(lambda s, a: R().from_euler(s, a).as_matrix()),
            domain=dom + "; alpha, gamma uniform, near 0, near +-pi",
        ),
        Family(
            "matrix_to_euler", _seq_fn(rot.matrix_to_euler), sample_euler_seq, _m2e_build,
            {"recomposition": (_recomp_seq_ld, _m2e_recomp_mp), "angles (beta inside its range)": (_m2e_angles_ld, _m2e_angles_mp)},
            scipy=_scipy_seq(lambda s, M: R().from_matrix(M).as_euler(s)),
            exact_inputs=_m2e_exact,
            domain="R = round(R_seq(angles)) of the euler_to_matrix angles",
        ),
        Family(
            "euler_to_quat", _seq_fn(rot.euler_to_quat), sample_euler_seq,
            lambda p: (_seq_args(p), {"angles": p["angles"], "idx": _seq_index(p)}),
            {"quat": (_e2q_ld, _e2q_mp)},
            scipy=_scipy_seq(lambda s, a: R().from_euler(s, a).as_quat(canonical=True, scalar_first=True)),
            domain="as for euler_to_matrix; q and -q both accepted where |q_w| <= 64 eps",
        ),
        Family(
            "quat_to_euler", _seq_fn(rot.quat_to_euler), _q2e_sample, _q2e_build,
            {"recomposition": (_recomp_seq_ld, _q2e_recomp_mp),
             "angles (beta >= pi/6 from lock)": (_q2e_angles_ld, _q2e_angles_mp)},
            scipy=_scipy_seq(lambda s, q: R().from_quat(_pow2_scaled(q), scalar_first=True).as_euler(s)),
            domain="q of euler_to_quat's angles (rounded, taken as exact), a tenth random normal, either sign, "
                   "a third scaled by 10**U(-300, 300); reference: the exact rotation q/|q|",
        ),
    ]
