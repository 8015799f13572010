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

import mpmath as mp

import rotations as rot

from . import accuracy as acc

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


def _coefficients(w):
    """``(a, b, c)`` at 50 digits: ``(1 - cos t)/t**2``, ``(t - sin t)/t**3``, ``(1 - (t/2)cot(t/2))/t**2``;
    the working precision grows with ``1/t**2``, the cancellation of the last two."""
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        return mp.mpf(1) / 2, mp.mpf(1) / 6, mp.mpf(1) / 12
    with mp.workdps(mp.mp.dps + 10 + max(0, int(-2 * mp.log10(t)))):
        return (1 - mp.cos(t)) / t**2, (t - mp.sin(t)) / t**3, (1 - t / 2 * mp.cot(t / 2)) / t**2


def mp_jacobian(w, side: str = "left", inverse: bool = False):
    """``J_l``, ``J_r`` (``side``) or their inverses at 50 digits: ``I +- a S + b S**2``, ``I -+ S/2 + c S**2``."""
    a, b, c = _coefficients(w)
    sg = 1 if side == "left" else -1
    S = acc.mp_hat(w)
    if inverse:
        return mp.eye(3) - sg * S / 2 + c * (S * S)
    return mp.eye(3) + sg * a * S + b * (S * S)


def mp_euler_rates(ang):
    """``E = (Rz(g) Ry(b) e_x, Rz(g) e_y, e_z)``: ``w = E (a', b', g')`` for ``R = Rz(g) Ry(b) Rx(a)``."""
    _, b, g = ang
    cb, sb, cg, sg = mp.cos(b), mp.sin(b), mp.cos(g), mp.sin(g)
    return mp.matrix([[cb * cg, -sg, 0], [cb * sg, cg, 0], [-sb, 0, 1]])


def rotvec_cases():
    """The accuracy stress set's rotation vectors plus :data:`EXTRA_THETAS` on the same axes."""
    cases = acc.rotvec_cases()
    for tl, t in EXTRA_THETAS:
        for al, a in acc.axes():
            cases.append(acc.Case(f"theta={tl}, axis={al}", (t * a,), theta=t, data={"t_label": tl}))
    return cases


def scaled_err_eps(out, ref) -> float:
    """:func:`~rotations.accuracy.err_eps` divided by ``max(1, max |ref entry|)``."""
    return acc.err_eps(out, ref) / float(max(mp.mpf(1), max(abs(x) for x in acc._flat(ref))))


def measure() -> list[acc.Measurement]:
    """Errors of the calculus kernels' public functions on their stress set, both paths."""
    out = []
    rv = rotvec_cases()
    for c in rv:
        c.data["w"] = acc._mpv(c.args[0])
    inside = [c for c in rv if c.theta < 2 * math.pi]
    for side in ("left", "right"):
        name = f"{side}_jacobian"
        out += acc._measure(name, getattr(rot, name), rv, {"matrix": lambda c, o, s=side: acc.err_eps(o[0], mp_jacobian(c.data["w"], s))})
        out += acc._measure(
            name + "_inv",
            getattr(rot, name + "_inv"),
            inside,
            {"matrix (/ max(1, |J^-1|))": lambda c, o, s=side: scaled_err_eps(o[0], mp_jacobian(c.data["w"], s, inverse=True))},
        )
    ec = acc.euler_cases()
    out += acc._measure("euler_rates_matrix", rot.euler_rates_matrix, ec, {"matrix": lambda c, o: acc.err_eps(o[0], mp_euler_rates(acc._mpv(c.args[0])))})
    return out


def self_check() -> float:
    """Largest disagreement between the closed-form reference and the defining series
    ``sum S**n/(n+1)!`` (summed to convergence at 50 digits) on a few angles up to 2 pi, and between
    ``J_l`` times its reference inverse and ``I``: the reference is right far below float64 precision."""
    worst = mp.mpf(0)
    for t in (1e-12, 1e-3, 0.7, 1.0, 3.0, math.pi, 5.0, 6.2):
        w = [mp.mpf(t) * x for x in (mp.mpf(2) / 7, mp.mpf(3) / 7, mp.mpf(6) / 7)]
        S = acc.mp_hat(w)
        term, series = mp.eye(3), mp.eye(3)
        for n in range(1, 200):
            term = term * S / (n + 1)
            series += term
        worst = max(worst, mp.mnorm(series - mp_jacobian(w), 1))
        for side in ("left", "right"):
            worst = max(worst, mp.mnorm(mp_jacobian(w, side) * mp_jacobian(w, side, inverse=True) - mp.eye(3), 1))
    return float(worst)


def table(measurements=None):
    """Rows in :func:`rotations.accuracy.table`'s format."""
    return acc.table(measure() if measurements is None else measurements)


if __name__ == "__main__":  # pragma: no cover
    print(acc.format_table(table()))
    print("self-check (reference vs series / J J^-1 - I):", f"{self_check():.1e}")
