"""Search families and references of the SE(3) functions (twists ``xi = (w, v)``, rotation first).

References, written from the mathematics (never from the generated code):

* ``se3_exp``: ``[[exp(hat(w)), J_l(w) v], [0, 1]]`` (Rodrigues and the SO(3) left Jacobian at 50
  digits, :func:`rotations.accuracy.calculus.mp_jacobian`); ``tests/test_se3.py`` checks it against
  ``mpmath.expm`` of the 4x4 twist matrix.
* ``se3_log``: the principal twist ``(w_p, J_l(w_p)^-1 t)`` of the exact transform ``T = exp(xi)`` that the
  float64 input was rounded from (as for ``log_map``); at ``|w_p| = pi`` also ``(-w_p, J_l(-w_p)^-1 t)``.
* ``se3_adjoint``: ``[[R, 0], [hat(t) R, R]]`` of the float64 input itself, in exact arithmetic.
* the Jacobians: ``[[J, 0], [Q, J]]`` with Barfoot's ``Q`` (his seven-term form, not the kernels' reduced
  one; its coefficients by their series below ``theta = 1``); the inverses by inverting that 6x6 in
  mpmath at 80 digits.  ``tests/test_se3.py`` checks the forward ones against ``sum ad(xi)**n/(n+1)!``
  summed in mpmath.

Every error is ``max |out - ref| / max(1, max |ref entry|)`` in eps.
"""
from __future__ import annotations

import math
from typing import Any

import mpmath as mp  # type: ignore[import-untyped]
import numpy as np

from .. import functions as rot
from . import calculus, sampling
from . import references as refs
from .family import Args, Ctx, Family, Outs, Params
from .references import EPS, LD, F64Array, LDArray, Mat, Vec

#: Why the inverse Jacobians' search stops at |w| = pi + 0.5 although the functions accept |w| < 2 pi.
INVERSE_NOTE = (
    "toward |w| = 2 pi the lower-left block -J^-1 Q J^-1 has a part (w.v)/(2 pi - |w|)**2 that the float64 "
    "rounding of w.v enters in full: measured against 50 digits (error / max(1, max |entry|)) 2.2 eps at "
    "|w| = 4.5, 4.7 at 5, 11 at 6, 57 at 6.2, 4.5e3 at 2 pi - 1e-3, 3.7e6 at 2 pi - 1e-6"
)
#: The functions searched here.
FUNCTIONS = ("se3_hat", "se3_exp", "se3_log", "se3_adjoint", "se3_left_jacobian", "se3_right_jacobian",
             "se3_left_jacobian_inv", "se3_right_jacobian_inv")


# --- sampling -------------------------------------------------------------------------------------
@sampling._no_fp_events
def sample_translations(rng: np.random.Generator, n: int, w: sampling.Array) -> sampling.Array:
    """``v`` for the rotation parts ``w``: random directions times 10**U(-3, 3); 10% zero (a pure
    rotation), 10% along ``w`` (a pure screw), 10% orthogonal to ``w``."""
    v = rng.normal(size=(n, 3)) * sampling._p10(rng.uniform(-3, 3, n))[:, None]
    kind = sampling._pick(rng, n, [70, 10, 10, 10])
    nw = np.linalg.norm(w, axis=1)
    safe = np.where(nw > 0, nw, 1.0)
    u = w / safe[:, None]
    along = u * (np.linalg.norm(v, axis=1) * np.where(nw > 0, 1.0, 0.0))[:, None]
    ortho = v - u * np.sum(u * v, axis=1)[:, None]
    v = np.where((kind == 1)[:, None], 0.0, v)
    v = np.where((kind == 2)[:, None] & (nw > 0)[:, None], along, v)
    v = np.where((kind == 3)[:, None], ortho, v)
    out: sampling.Array = v
    return out


def sample_twists(rng: np.random.Generator, n: int, w: sampling.Array) -> Params:
    """``{"w", "v"}``: the rotation parts given, 10% of them set to zero (a pure translation)."""
    w = np.where((rng.random(n) < 0.1)[:, None], 0.0, w)
    return {"w": w, "v": sample_translations(rng, n, w)}


def _xi(p: Params) -> F64Array:
    return np.concatenate([np.asarray(p["w"], dtype=np.float64).reshape(-1, 3), np.asarray(p["v"], dtype=np.float64).reshape(-1, 3)], axis=-1)


# --- 80-bit references (the screen) ---------------------------------------------------------------
def _ld_matvec(M: LDArray, v: LDArray) -> LDArray:
    out: LDArray = np.einsum("nij,nj->ni", M, v)
    return out


def _ld_se3_exp(w: Any, v: Any) -> LDArray:
    w, v = refs._ld(w), refs._ld(v)
    n = w.shape[0]
    T = np.zeros((n, 4, 4), dtype=LD)
    T[:, :3, :3] = refs._ld_exp(w)
    T[:, :3, 3] = _ld_matvec(calculus._ld_jacobian(w, "left", False), v)
    T[:, 3, 3] = 1
    return T


def _scaled_ld_err(out: Any, ref: LDArray) -> F64Array:
    n = ref.shape[0]
    r = ref.reshape(n, -1)
    scale = np.maximum(LD(1), np.abs(r).max(axis=1))
    err: F64Array = (np.abs(refs._ld(out).reshape(n, -1) - r).max(axis=1) / scale / LD(EPS)).astype(np.float64)
    return err


def _mp_q_series() -> tuple[list[Any], list[Any], list[Any]]:
    """The series of Barfoot's coefficients in ``t**2``: ``c1 = sum (-1)^n t^2n/(2n+3)!``,
    ``c2 = (t^2 + 2 cos t - 2)/(2 t^4) = sum (-1)^n t^2n/(2n+4)!`` and
    ``c3 = (2t - 3 sin t + t cos t)/(2 t^5) = sum (-1)^n (n+1) t^2n/(2n+5)!`` (from the sine and cosine series)."""
    with mp.workdps(60):
        c1 = [mp.mpf((-1) ** n) / mp.factorial(2 * n + 3) for n in range(30)]
        c2 = [mp.mpf((-1) ** n) / mp.factorial(2 * n + 4) for n in range(30)]
        c3 = [mp.mpf((-1) ** n * (n + 1)) / mp.factorial(2 * n + 5) for n in range(30)]
    return c1, c2, c3


_MP_SERIES = _mp_q_series()
_LD_SERIES = tuple([LD(mp.nstr(c, 30)) for c in cs] for cs in _MP_SERIES)


def _ld_q_coefficients(t: LDArray) -> tuple[LDArray, LDArray, LDArray]:
    safe = np.where(t > 0, t, LD(1))
    small = t < 1
    t2 = t * t
    s, c = np.sin(safe), np.cos(safe)
    closed = ((safe - s) / safe**3, (safe**2 + 2 * c - 2) / (2 * safe**4), (2 * safe - 3 * s + safe * c) / (2 * safe**5))
    out = tuple(np.where(small, calculus._ld_poly(cs, t2), cl) for cs, cl in zip(_LD_SERIES, closed))
    return out  # type: ignore[return-value]


def _ld_barfoot_q(w: LDArray, v: LDArray) -> LDArray:
    """Barfoot's seven-term ``Q`` in 80 bits."""
    c1, c2, c3 = _ld_q_coefficients(refs._ld_norm(w))
    W, V = refs._ld_hat(w), refs._ld_hat(v)
    WV, VW, WW = W @ V, V @ W, W @ W
    WVW = WV @ W
    k1, k2, k3 = (c[:, None, None] for c in (c1, c2, c3))
    out: LDArray = V / 2 + k1 * (WV + VW + WVW) + k2 * (WW @ V + V @ WW - 3 * WVW) + k3 * (WVW @ W + WW @ VW)
    return out


def _ld_se3_jacobian(w: Any, v: Any, side: str) -> LDArray:
    w, v = refs._ld(w), refs._ld(v)
    sg = 1 if side == "left" else -1
    J = calculus._ld_jacobian(sg * w, "left", False)
    n = w.shape[0]
    out = np.zeros((n, 6, 6), dtype=LD)
    out[:, :3, :3] = out[:, 3:, 3:] = J
    out[:, 3:, :3] = _ld_barfoot_q(sg * w, sg * v)
    return out


def _ld_se3_jacobian_inv(w: Any, v: Any, side: str) -> LDArray:
    w, v = refs._ld(w), refs._ld(v)
    sg = 1 if side == "left" else -1
    Ji = calculus._ld_jacobian(sg * w, "left", True)
    n = w.shape[0]
    out = np.zeros((n, 6, 6), dtype=LD)
    out[:, :3, :3] = out[:, 3:, 3:] = Ji
    out[:, 3:, :3] = -(Ji @ _ld_barfoot_q(sg * w, sg * v) @ Ji)
    return out


def _ld_adjoint(R: Any, t: Any) -> LDArray:
    R, t = refs._ld(R), refs._ld(t)
    n = R.shape[0]
    out = np.zeros((n, 6, 6), dtype=LD)
    out[:, :3, :3] = out[:, 3:, 3:] = R
    out[:, 3:, :3] = refs._ld_hat(t) @ R
    return out


# --- 50-digit references --------------------------------------------------------------------------
def _mp_q_coefficients(t: Any) -> tuple[Any, Any, Any]:
    if t < 1:
        t2 = t * t
        c1, c2, c3 = (mp.fsum(c * t2**n for n, c in enumerate(cs)) for cs in _MP_SERIES)
        return c1, c2, c3
    with mp.workdps(mp.mp.dps + 20):
        s, c = mp.sin(t), mp.cos(t)
        return (t - s) / t**3, (t**2 + 2 * c - 2) / (2 * t**4), (2 * t - 3 * s + t * c) / (2 * t**5)


def mp_barfoot_q(w: Vec, v: Vec) -> Mat:
    """Barfoot's ``Q(w, v)`` (his eq. 7.86 in the (w, v) order) at 50 digits."""
    c1, c2, c3 = _mp_q_coefficients(mp.sqrt(sum(x * x for x in w)))
    W, V = refs.mp_hat(w), refs.mp_hat(v)
    WV, VW, WW = W * V, V * W, W * W
    WVW = WV * W
    return V / 2 + c1 * (WV + VW + WVW) + c2 * (WW * V + V * WW - 3 * WVW) + c3 * (WVW * W + WW * VW)


def _blocks(J: Mat, Q: Mat) -> Mat:
    M = mp.zeros(6, 6)
    for i in range(3):
        for j in range(3):
            M[i, j] = M[i + 3, j + 3] = J[i, j]
            M[i + 3, j] = Q[i, j]
    return M


def mp_se3_exp(w: Vec, v: Vec) -> Mat:
    """``[[exp(hat(w)), J_l(w) v], [0, 1]]`` at 50 digits."""
    R = refs.mp_exp(w)
    t = calculus.mp_jacobian(w, "left") * mp.matrix(list(v))
    T = mp.eye(4)
    for i in range(3):
        for j in range(3):
            T[i, j] = R[i, j]
        T[i, 3] = t[i]
    return T


def mp_se3_jacobian(w: Vec, v: Vec, side: str = "left", inverse: bool = False) -> Mat:
    """``[[J, 0], [Q, J]]`` (``J_r(xi) = J_l(-xi)``); its inverse by mpmath's at 80 digits."""
    if side == "right":
        w, v = [-x for x in w], [-x for x in v]
    J = _blocks(calculus.mp_jacobian(w, "left"), mp_barfoot_q(w, v))
    if not inverse:
        return J
    with mp.workdps(80):
        return mp.inverse(J)


def mp_adjoint(R: Mat, t: Vec) -> Mat:
    """``[[R, 0], [hat(t) R, R]]`` in exact arithmetic (of the float64 entries)."""
    return _blocks(R, refs.mp_hat(t) * R)


def _scaled_mp_err(out: Any, ref: Mat) -> float:
    o = refs._mpv(out)
    r = [ref[i, j] for i in range(ref.rows) for j in range(ref.cols)] if isinstance(ref, mp.matrix) else list(ref)
    scale = max(mp.mpf(1), max(abs(x) for x in r))
    return float(max(abs(a - b) for a, b in zip(o, r)) / scale / EPS)


# --- the log: the principal twist of the exact transform ------------------------------------------
def _ld_principal_twist(w: Any, v: Any) -> tuple[LDArray, LDArray, LDArray]:
    """``(w_p, v_p, t)``: the principal twist of ``exp(xi)`` and its translation, 80 bits."""
    w, v = refs._ld(w), refs._ld(v)
    t = _ld_matvec(calculus._ld_jacobian(w, "left", False), v)
    wp = refs._principal(w)
    return wp, _ld_matvec(calculus._ld_jacobian(wp, "left", True), t), t


def _log_build(p: Params) -> tuple[Args, Ctx]:
    T = _ld_se3_exp(p["w"], p["v"])
    Tf = T.astype(np.float64)
    wp, vp, _ = _ld_principal_twist(p["w"], p["v"])
    # the twin at pi: -w_p, with the float64 translation (the input) through J_l(-w_p)^-1
    tw = refs._ld(Tf[:, :3, 3])
    twin = np.concatenate([-wp, _ld_matvec(calculus._ld_jacobian(-wp, "left", True), tw)], axis=-1)
    return (Tf,), {"ref": np.concatenate([wp, vp], axis=-1), "twin": twin, "wp": wp}


def _log_ld(ctx: Ctx, outs: Outs) -> F64Array:
    e = _scaled_ld_err(outs[0], ctx["ref"])
    alt = refs._near_pi(ctx["wp"])
    if alt.any():
        e[alt] = np.minimum(e[alt], _scaled_ld_err(outs[0][alt], ctx["twin"][alt]))
    return e


def _mp_exact_T(p: Params) -> Mat:
    return mp_se3_exp(refs._mpv(p["w"]), refs._mpv(p["v"]))


def _log_exact_inputs(p: Params) -> Args:
    return (refs._round(_mp_exact_T(p)),)


def _log_mp(args: Args, p: Params, outs: Outs) -> float:
    T = _mp_exact_T(p)
    t = [T[i, 3] for i in range(3)]
    wp = refs._mp_principal(refs._mpv(p["w"]))
    cands = [wp, refs._mp_antipode(wp)] if refs._mp_near_pi(wp) else [wp]
    best = math.inf
    for w in cands:
        v = calculus.mp_jacobian(w, "left", inverse=True) * mp.matrix(t)
        best = min(best, _scaled_mp_err(outs[0], [*w, *v]))
    return best


# --- the families ---------------------------------------------------------------------------------
def _twist_build(p: Params) -> tuple[Args, Ctx]:
    return (_xi(p),), p


def _scipy_rt() -> Any:
    from scipy.spatial.transform import RigidTransform  # a reference only; never imported by the package

    return RigidTransform


def _jacobian_family(side: str, inverse: bool) -> Family:
    name = f"se3_{side}_jacobian" + ("_inv" if inverse else "")

    def sample(rng: np.random.Generator, n: int) -> Params:
        # the inverses: |w| <= pi + 0.5 (the log's range and beyond), not toward 2 pi: there the lower-left
        # block's (w.v)/(2 pi - |w|)**2 part amplifies the rounding of w.v (INVERSE_NOTE)
        w = sampling.sample_rotvecs(rng, n) if inverse else calculus.sample_jacobian_rotvecs(rng, n, inverse=False)
        return sample_twists(rng, n, w)

    def ld(ctx: Ctx, outs: Outs) -> F64Array:
        f = _ld_se3_jacobian_inv if inverse else _ld_se3_jacobian
        return _scaled_ld_err(outs[0], f(ctx["w"], ctx["v"], side))

    def mpe(args: Args, p: Params, outs: Outs) -> float:
        return _scaled_mp_err(outs[0], mp_se3_jacobian(refs._mpv(p["w"]), refs._mpv(p["v"]), side, inverse))

    return Family(
        name, getattr(rot, name), sample, _twist_build, {"matrix (/ max(1, |J|))": (ld, mpe)},
        domain=("w as for exp_map (|w| <= pi + 0.5; see INVERSE_NOTE), " if inverse else "w as for left_jacobian, ")
        + "10% w = 0; v 10**U(-3, 3) random, 10% zero, along w, orthogonal to w; error / max(1, max |entry|)",
    )


def families() -> list[Family]:
    """One search family per SE(3) function (``se3_vee`` is a gather)."""
    RT = _scipy_rt
    rotvecs = sampling.sample_rotvecs
    return [
        Family(
            "se3_hat", rot.se3_hat, lambda rng, n: sample_twists(rng, n, rotvecs(rng, n)), _twist_build,
            {"matrix": (lambda ctx, o: refs._abs_err(o[0], _ld_twist_matrix(ctx["w"], ctx["v"])),
                        lambda a, p, o: refs.err_eps(o[0], [x for i in range(4) for x in _mp_twist_row(p, i)]))},
            domain="twists as for se3_exp",
        ),
        Family(
            "se3_exp", rot.se3_exp, lambda rng, n: sample_twists(rng, n, rotvecs(rng, n)), _twist_build,
            {"matrix (/ max(1, |T|))": (lambda ctx, o: _scaled_ld_err(o[0], _ld_se3_exp(ctx["w"], ctx["v"])),
                                        lambda a, p, o: _scaled_mp_err(o[0], mp_se3_exp(refs._mpv(p["w"]), refs._mpv(p["v"]))))},
            scipy=lambda args: (RT().from_exp_coords(args[0]).as_matrix(),),
            domain="w as for exp_map, 10% zero (pure translations); v 10**U(-3, 3) random, 10% zero, along w, orthogonal to w; "
                   "error / max(1, max |entry|)",
        ),
        Family(
            "se3_log", rot.se3_log, lambda rng, n: sample_twists(rng, n, rotvecs(rng, n, tiny_exp=-150)), _log_build,
            {"twist (/ max(1, |xi|))": (_log_ld, _log_mp)},
            scipy=lambda args: (RT().from_matrix(args[0]).as_exp_coords(),),
            exact_inputs=_log_exact_inputs,
            domain="T = round(exp(xi)), xi as for se3_exp with w's non-zero components >= 1e-150; reference: the principal twist "
                   "of the exact exp(xi) (either twin at |w| = pi); error / max(1, max |entry|)",
        ),
        Family(
            "se3_adjoint", rot.se3_adjoint, lambda rng, n: sample_twists(rng, n, rotvecs(rng, n)), _adjoint_build,
            {"matrix (/ max(1, |Ad|))": (lambda ctx, o: _scaled_ld_err(o[0], _ld_adjoint(ctx["T"][:, :3, :3], ctx["T"][:, :3, 3])),
                                         lambda a, p, o: _scaled_mp_err(o[0], _mp_adjoint_of(a[0])))},
            domain="T = round(exp(xi)), xi as for se3_exp; reference: Ad of the float64 T itself; error / max(1, max |entry|)",
        ),
        _jacobian_family("left", False),
        _jacobian_family("right", False),
        _jacobian_family("left", True),
        _jacobian_family("right", True),
    ]


def _mp_twist_row(p: Params, i: int) -> list[Any]:
    """Row ``i`` of the twist matrix ``[[hat(w), v], [0, 0]]`` at 50 digits (exact: a gather)."""
    if i == 3:
        return [mp.mpf(0)] * 4
    W = refs.mp_hat(refs._mpv(p["w"]))
    return [W[i, 0], W[i, 1], W[i, 2], refs._mpv(p["v"])[i]]


def _ld_twist_matrix(w: Any, v: Any) -> LDArray:
    w, v = refs._ld(w), refs._ld(v)
    X = np.zeros((w.shape[0], 4, 4), dtype=LD)
    X[:, :3, :3] = refs._ld_hat(w)
    X[:, :3, 3] = v
    return X


def _adjoint_build(p: Params) -> tuple[Args, Ctx]:
    T = _ld_se3_exp(p["w"], p["v"]).astype(np.float64)
    return (T,), {"T": T}


def _mp_adjoint_of(T: Any) -> Mat:
    T = np.asarray(T, dtype=np.float64)
    R = mp.matrix(T[:3, :3].tolist())
    return mp_adjoint(R, [mp.mpf(float(x)) for x in T[:3, 3]])
