"""50-digit mpmath references and the stress set for the calculus kernels (Jacobians, Euler rates).

An extension of :mod:`rotations.accuracy` (whose cases, helpers and :class:`~rotations.accuracy.Measurement`
it reuses): ``measure()`` returns the same records for ``left_jacobian``, ``right_jacobian``,
``left_jacobian_inv``, ``right_jacobian_inv`` and ``euler_rates_matrix``, both paths.

Errors are absolute, in eps, on entries of size at most 1.  Entries of the inverse Jacobians grow
like ``theta/2`` (the ``S/2`` term) and without bound toward their pole at ``theta = 2 pi``; their
error is divided by ``max(1, max |reference entry|)`` (relative to the largest entry).
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import mpmath as mp  # type: ignore[import-untyped]
import numpy as np

from .. import functions as rot
from . import family, sampling, stress
from . import references as refs
from .references import F64Array, LDArray, Mat, Num, Vec

#: Angles added to :data:`rotations.accuracy.THETAS` for the calculus kernels: both sides of their
#: Taylor threshold ``theta**2 = 1``, beyond pi, and toward the inverses' pole at 2 pi.
EXTRA_THETAS = (
    ("1-1e-12", 1.0 - 1e-12),
    ("1+1e-12", 1.0 + 1e-12),
    ("pi+1e-6", math.pi + 1e-6),
    ("4", 4.0),
    ("5.5", 5.5),
    ("2pi-1e-3", 2 * math.pi - 1e-3),
    ("2pi-1e-6", 2 * math.pi - 1e-6),
    ("2pi-1e-9", 2 * math.pi - 1e-9),
)
#: The functions measured here.
FUNCTIONS = ("left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv", "euler_rates_matrix")


def _coefficients(w: Vec) -> tuple[Num, Num, Num]:
    """``(a, b, c)`` at 50 digits: ``(1 - cos t)/t**2``, ``(t - sin t)/t**3``, ``(1 - (t/2)cot(t/2))/t**2``;
    the working precision grows with ``1/t**2``, the cancellation of the last two."""
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        return mp.mpf(1) / 2, mp.mpf(1) / 6, mp.mpf(1) / 12
    with mp.workdps(mp.mp.dps + 10 + max(0, int(-2 * mp.log10(t)))):
        return (1 - mp.cos(t)) / t**2, (t - mp.sin(t)) / t**3, (1 - t / 2 * mp.cot(t / 2)) / t**2


def mp_jacobian(w: Vec, side: str = "left", inverse: bool = False) -> Mat:
    """``J_l``, ``J_r`` (``side``) or their inverses at 50 digits: ``I +- a S + b S**2``, ``I -+ S/2 + c S**2``."""
    a, b, c = _coefficients(w)
    sg = 1 if side == "left" else -1
    S = refs.mp_hat(w)
    if inverse:
        return mp.eye(3) - sg * S / 2 + c * (S * S)
    return mp.eye(3) + sg * a * S + b * (S * S)


def mp_euler_rates(ang: Vec) -> Mat:
    """``E = (Rz(g) Ry(b) e_x, Rz(g) e_y, e_z)``: ``w = E (a', b', g')`` for ``R = Rz(g) Ry(b) Rx(a)``."""
    _, b, g = ang
    cb, sb, cg, sg = mp.cos(b), mp.sin(b), mp.cos(g), mp.sin(g)
    return mp.matrix([[cb * cg, -sg, 0], [cb * sg, cg, 0], [-sb, 0, 1]])


def rotvec_cases() -> list[stress.Case]:
    """The accuracy stress set's rotation vectors plus :data:`EXTRA_THETAS` on the same axes."""
    cases = stress.rotvec_cases()
    for tl, t in EXTRA_THETAS:
        for al, a in stress.axes():
            cases.append(stress.Case(f"theta={tl}, axis={al}", (t * a,), theta=t, data={"t_label": tl}))
    return cases


def scaled_err_eps(out: Any, ref: Mat) -> float:
    """:func:`~rotations.accuracy.err_eps` divided by ``max(1, max |ref entry|)``."""
    return refs.err_eps(out, ref) / float(max(mp.mpf(1), max(abs(x) for x in refs._flat(ref))))


def measure() -> list[stress.Measurement]:
    """Errors of the calculus kernels' public functions on their stress set, both paths."""
    out: list[stress.Measurement] = []
    rv = rotvec_cases()
    for c in rv:
        c.data["w"] = refs._mpv(c.args[0])
    inside = [c for c in rv if c.theta < 2 * math.pi]
    for side in ("left", "right"):
        name = f"{side}_jacobian"

        def jac_err(c: stress.Case, o: tuple[Any, ...], s: str = side) -> float:
            return refs.err_eps(o[0], mp_jacobian(c.data["w"], s))

        def jac_inv_err(c: stress.Case, o: tuple[Any, ...], s: str = side) -> float:
            return scaled_err_eps(o[0], mp_jacobian(c.data["w"], s, inverse=True))

        out += stress._measure(name, getattr(rot, name), rv, {"matrix": jac_err})
        out += stress._measure(
            name + "_inv",
            getattr(rot, name + "_inv"),
            inside,
            {"matrix (/ max(1, |J^-1|))": jac_inv_err},
        )
    ec = stress.euler_cases()
    out += stress._measure("euler_rates_matrix", rot.euler_rates_matrix, ec, {"matrix": lambda c, o: refs.err_eps(o[0], mp_euler_rates(refs._mpv(c.args[0])))})
    return out


def self_check() -> float:
    """Largest disagreement between the closed-form reference and the defining series
    ``sum S**n/(n+1)!`` (summed to convergence at 50 digits) on a few angles up to 2 pi, and between
    ``J_l`` times its reference inverse and ``I``: the reference is right far below float64 precision."""
    worst = mp.mpf(0)
    for t in (1e-12, 1e-3, 0.7, 1.0, 3.0, math.pi, 5.0, 6.2):
        w = [mp.mpf(t) * x for x in (mp.mpf(2) / 7, mp.mpf(3) / 7, mp.mpf(6) / 7)]
        S = refs.mp_hat(w)
        term, series = mp.eye(3), mp.eye(3)
        for n in range(1, 200):
            term = term * S / (n + 1)
            series += term
        worst = max(worst, mp.mnorm(series - mp_jacobian(w), 1))
        for side in ("left", "right"):
            worst = max(worst, mp.mnorm(mp_jacobian(w, side) * mp_jacobian(w, side, inverse=True) - mp.eye(3), 1))
    return float(worst)


def table(measurements: Sequence[stress.Measurement] | None = None) -> list[tuple[str, str, str, float, str]]:
    """Rows in :func:`rotations.accuracy.table`'s format."""
    return stress.table(measure() if measurements is None else measurements)



# ---------------------------------------------------------------------------------------------
# the adversarial search's families (rotations.accuracy.families() appends these)
# ---------------------------------------------------------------------------------------------
TWO_PI_LD = 2 * refs.PI_LD


@sampling._no_fp_events
def sample_jacobian_rotvecs(rng: np.random.Generator, n: int, *, inverse: bool) -> sampling.Array:
    """Rotation vectors for the Jacobians: the exp_map angles (0 down to 1e-320, pi from both sides),
    both sides of the Taylor threshold t**2 = 1, [pi, 2 pi) and 2 pi - 10**U(-15.5, -1) toward the
    inverses' pole (the domain limit |w| < 2 pi); the forward ones also beyond 2 pi, up to 100."""
    t = sampling.sample_angles(rng, n)
    kind = sampling._pick(rng, n, [40, 10, 15, 25, 0 if inverse else 10])
    s = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    t = np.where(kind == 1, 1 + s * sampling._p10(rng.uniform(-16, -2, n)), t)
    t = np.where(kind == 2, rng.uniform(math.pi, 2 * math.pi, n), t)
    t = np.where(kind == 3, 2 * math.pi - sampling._p10(rng.uniform(-15.5, -1, n)), t)
    t = np.where(kind == 4, np.where(rng.random(n) < 0.5, 2 * math.pi + sampling._p10(rng.uniform(-15, 0, n)), rng.uniform(2 * math.pi, 100, n)), t)
    w = t[:, None] * sampling.sample_axes(rng, n)
    out: sampling.Array = _inside_pole({"w": w})["w"] if inverse else w
    return out


def _inside_pole(params: dict[str, Any]) -> dict[str, Any]:
    """The inverses' domain |w| < 2 pi (the API tests w.w < (2 pi)**2 in float64): rows within 8 ulps
    of the pole, or beyond, are pulled to 16 ulps inside it (also after the refinement's perturbation)."""
    w = np.array(params["w"])
    out = refs._ld_norm(refs._ld(w)) >= TWO_PI_LD * (1 - 8 * refs.LD(refs.EPS))
    w[out] *= (1 - 16 * refs.EPS) * (2 * math.pi) / refs._ld_norm(refs._ld(w[out])).astype(np.float64)[:, None]
    return dict(params, w=w)


def _series_coefficients() -> tuple[list[np.longdouble], list[np.longdouble]]:
    """80-bit coefficients of the series in t**2, below t = 1 where the closed forms cancel:
    b = sum_n (-1)^n t^2n / (2n+3)!, c = (1 - x cot x)/t^2 (x = t/2) = sum_n>=1 (-1)^(n+1) B_2n t^(2n-2) / (2n)!
    (from x cot x = sum_n (-1)^n 2^2n B_2n x^2n / (2n)!); terms to t^28, the next below 1e-25 at t = 1."""
    with mp.workdps(40):
        b = [refs.LD(mp.nstr(mp.mpf((-1) ** n) / mp.factorial(2 * n + 3), 30)) for n in range(15)]
        c = [refs.LD(mp.nstr((-1) ** (n + 1) * mp.bernoulli(2 * n) / mp.factorial(2 * n), 30)) for n in range(1, 16)]
    return b, c


_B_COEF, _C_COEF = _series_coefficients()


def _ld_poly(coeffs: Sequence[np.longdouble], x: LDArray) -> LDArray:
    out = np.zeros_like(x)
    for c in reversed(coeffs):
        out = out * x + c
    return out


def _ld_coefficients(w: Any) -> tuple[LDArray, LDArray, LDArray, LDArray]:
    """(a, b, c) in 80 bits: 2 sin^2(t/2)/t^2; (t - sin t)/t^3 and (1 - (t/2) cot(t/2))/t^2 by their
    series below t = 1, closed forms above."""
    w = refs._ld(w)
    t = refs._ld_norm(w)
    t2 = t * t
    safe = np.where(t > 0, t, refs.LD(1))
    a = np.where(t > 0, 2 * (np.sin(safe / 2) / safe) ** 2, refs.LD(0.5))
    small = t < 1
    b = np.where(small, _ld_poly(_B_COEF, t2), (safe - np.sin(safe)) / safe**3)
    c = np.where(small, _ld_poly(_C_COEF, t2), (1 - safe / 2 / np.tan(safe / 2)) / safe**2)
    return w, a, b, c


def _ld_jacobian(w: Any, side: str, inverse: bool) -> LDArray:
    w, a, b, c = _ld_coefficients(w)
    S: LDArray = refs._ld_hat(w)
    S2 = S @ S
    sg = 1 if side == "left" else -1
    eye = np.eye(3, dtype=refs.LD)
    if inverse:
        return eye - sg * S / 2 + c[:, None, None] * S2
    return eye + sg * a[:, None, None] * S + b[:, None, None] * S2


def _jac_ld(side: str, inverse: bool) -> Callable[[dict[str, Any], tuple[Any, ...]], F64Array]:
    def f(ctx: dict[str, Any], outs: tuple[Any, ...]) -> F64Array:
        ref = _ld_jacobian(ctx["w"], side, inverse)
        n = ref.shape[0]
        scale = np.maximum(refs.LD(1), np.abs(ref.reshape(n, -1)).max(axis=1))
        err: F64Array = (np.abs(refs._ld(outs[0]).reshape(n, -1) - ref.reshape(n, -1)).max(axis=1) / scale / refs.LD(refs.EPS)).astype(np.float64)
        return err

    return f


def _jac_mp(side: str, inverse: bool) -> Callable[[Any, dict[str, Any], tuple[Any, ...]], float]:
    return lambda args, p, outs: scaled_err_eps(outs[0], mp_jacobian(refs._mpv(p["w"]), side, inverse))


def _ld_euler_rates(ang: Any) -> LDArray:
    ang = refs._ld(ang)
    b, g = ang[:, 1], ang[:, 2]
    cb, sb, cg, sg = np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    z, o = np.zeros_like(b), np.ones_like(b)
    return np.stack([cb * cg, -sg, z, cb * sg, cg, z, -sb, z, o], axis=-1).reshape(-1, 3, 3)


def families() -> list[family.Family]:
    """One search family per calculus function (no scipy counterpart): J_l, J_r (any angle), their
    inverses (|w| < 2 pi, weighted to both ends), the Euler-rates matrix (beta toward +-pi/2)."""
    out: list[family.Family] = []
    for side in ("left", "right"):
        for inverse in (False, True):
            name = f"{side}_jacobian" + ("_inv" if inverse else "")

            def sample(rng: np.random.Generator, n: int, inv: bool = inverse) -> family.Params:
                return {"w": sample_jacobian_rotvecs(rng, n, inverse=inv)}

            out.append(family.Family(
                name, getattr(rot, name),
                sample,
                family._rotvec_family_build,
                {("matrix (/ max(1, |J^-1|))" if inverse else "matrix"): (_jac_ld(side, inverse), _jac_mp(side, inverse))},
                domain=("|w| < 2 pi: theta -> 0 (down to 1e-320), t**2 = 1 both sides, pi, [pi, 2 pi), 2 pi - 10**U(-15.5, -1); "
                        "error / max(1, max |entry|)") if inverse else
                       "theta as for exp_map, t**2 = 1 both sides, [pi, 2 pi), toward 2 pi, beyond up to 100",
                project=_inside_pole if inverse else None,
            ))
    out.append(family.Family(
        "euler_rates_matrix", rot.euler_rates_matrix, lambda rng, n: {"angles": sampling.sample_euler(rng, n)},
        lambda p: ((p["angles"],), p),
        {"matrix": (lambda ctx, o: refs._abs_err(o[0], _ld_euler_rates(ctx["angles"])),
                    lambda a, p, o: refs.err_eps(o[0], mp_euler_rates(refs._mpv(p["angles"]))))},
        domain="angles as for euler_to_matrix (beta toward +-pi/2)",
    ))
    return out


if __name__ == "__main__":  # pragma: no cover
    print(stress.format_table(table()))
    print("self-check (reference vs series / J J^-1 - I):", f"{self_check():.1e}")
