"""Sampling for the adversarial search: inputs weighted toward every singular region."""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, ParamSpec, TypeVar, cast

import numpy as np

from ..rotation import Rotation
from .references import EPS, EULER_SEQS, LD, _by_seq, _is_proper, _ld, _ld_euler_seq_quat1, _ld_qmul, _ld_rotvec_quat, _pow2_scaled

CHUNK = 1 << 16
P = ParamSpec("P")
T = TypeVar("T")
Array = np.ndarray[Any, Any]


def screening_precision() -> str:
    fi = np.finfo(LD)
    if fi.nmant < 63:
        raise RuntimeError(f"np.longdouble has a {fi.nmant + 1}-bit significand; the search needs x87 80-bit (64)")
    return f"np.longdouble, {fi.nmant + 1}-bit significand (x87 80-bit), eps {float(fi.eps):.2e}"


def _no_fp_events(f: Callable[P, T]) -> Callable[P, T]:
    """Sampling computes 10**-320 and friends on purpose: underflow there is not an error."""
    import functools

    @functools.wraps(f)
    def run(*args: P.args, **kwargs: P.kwargs) -> T:
        with np.errstate(all="ignore"):
            return f(*args, **kwargs)

    return run


def _p10(x: Any) -> Array:
    """``10**x`` in 80-bit (``powl``, scalar x87 code) rounded to float64: NumPy's float64 ``**`` is
    a CPU-specific SIMD loop, so this keeps the samples, and the search's results, the same on every CPU."""
    return (np.longdouble(10) ** np.asarray(x, dtype=np.longdouble)).astype(np.float64)


def _u(rng: np.random.Generator, n: int, lo: float, hi: float) -> Array:
    return rng.uniform(lo, hi, n)


def _pick(rng: np.random.Generator, n: int, weights: Sequence[float]) -> Array:
    p = np.asarray(weights, dtype=float)
    return rng.choice(len(p), size=n, p=p / p.sum())


@_no_fp_events
def sample_angles(rng: np.random.Generator, n: int, *, lo_exp: float = -320, beyond_pi: bool = True) -> Array:
    """Rotation angles in [0, pi + 0.5]: uniform, toward 0 (down to 10**lo_exp), around the Taylor
    switch (t**2 = 1e-8), around 2 pi/3 (the log's branch switch), toward pi from below (and
    above), exactly 0 and the float64 pi."""
    kind = _pick(rng, n, [20, 12, 4, 5, 8, 22, 10 if beyond_pi else 0, 2, 2, 5])
    t = np.empty(n)
    sgn = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    for k, (mask) in enumerate(kind == i for i in range(10)):
        m = int(mask.sum())
        if m == 0:
            continue
        if k == 0:
            v = _u(rng, m, 0, math.pi)
        elif k == 1:
            v = _p10(_u(rng, m, -20, 0))
        elif k == 2:
            v = _p10(_u(rng, m, max(lo_exp, -320), -20))
        elif k == 3:
            v = 1e-4 * (1 + sgn[mask] * _p10(_u(rng, m, -15, -2)))
        elif k == 4:
            v = 2 * math.pi / 3 + sgn[mask] * _p10(_u(rng, m, -16, -3))
        elif k == 5:
            v = math.pi - _p10(_u(rng, m, -16.5, -1))
        elif k == 6:
            v = math.pi + _p10(_u(rng, m, -16.5, math.log10(0.5)))
        elif k == 7:
            v = np.zeros(m)
        elif k == 8:
            v = np.full(m, math.pi)
        else:
            v = math.pi * (1 - _p10(_u(rng, m, -16, -6)))
        t[mask] = v
    return t


@_no_fp_events
def sample_axes(rng: np.random.Generator, n: int, *, tiny_exp: float = -320) -> Array:
    """Unit axes (float64-normalised): uniform on the sphere, nearly coordinate-aligned (the other
    components down to 10**tiny_exp, subnormal included), exactly aligned, in a coordinate plane."""
    kind = _pick(rng, n, [40, 25, 8, 10, 10, 7])
    a = rng.normal(size=(n, 3))
    k = rng.integers(0, 3, n)
    rows = np.arange(n)
    sg = np.where(rng.random((n, 3)) < 0.5, -1.0, 1.0)
    near = (kind == 1) | (kind == 4)
    small = np.where((kind == 4)[:, None], _p10(rng.uniform(tiny_exp, max(tiny_exp, -290), (n, 3))), _p10(rng.uniform(-20, -1, (n, 3))))
    small *= rng.random((n, 3)) < 0.8  # some exactly zero
    a = np.where(near[:, None], sg * small, a)
    a = np.where((kind == 2)[:, None], 0.0, a)
    a[rows[near | (kind == 2)], k[near | (kind == 2)]] = sg[rows[near | (kind == 2)], 0]
    plane = kind == 3
    a[rows[plane], k[plane]] = 0.0
    eq = kind == 5  # (1, 1, 1)-like diagonals: every component the same size
    a[eq] = sg[eq] * (1 + 1e-3 * rng.normal(size=(int(eq.sum()), 3)))
    m = np.abs(a).max(axis=1)
    b = a / m[:, None]
    nrm = np.sqrt(b[:, 0] * b[:, 0] + b[:, 1] * b[:, 1] + b[:, 2] * b[:, 2]) * m  # fixed order: the same on every CPU
    return cast(Array, a / nrm[:, None])


@_no_fp_events
def sample_rotvecs(rng: np.random.Generator, n: int, *, tiny_exp: float = -320, beyond_pi: bool = True) -> Array:
    t = sample_angles(rng, n, lo_exp=tiny_exp, beyond_pi=beyond_pi)
    w = t[:, None] * sample_axes(rng, n, tiny_exp=tiny_exp)
    if tiny_exp > -300:  # matrix inputs: keep every non-zero component normal (see the docs)
        w = np.where(np.abs(w) < 10.0**tiny_exp, 0.0, w)
    return cast(Array, w)


@_no_fp_events
def sample_magnitudes(rng: np.random.Generator, n: int, lo: float = -300, hi: float = 300) -> Array:
    """Scale factors: 1 (half), a few ulps off 1, 10**U(lo, hi) (huge and tiny)."""
    kind = _pick(rng, n, [45, 15, 40])
    s = np.ones(n)
    s[kind == 1] = 1 + rng.integers(-8, 9, int((kind == 1).sum())) * EPS
    s[kind == 2] = _p10(rng.uniform(lo, hi, int((kind == 2).sum())))
    return s


@_no_fp_events
def sample_quats(rng: np.random.Generator, n: int, *, lo: float = -300, hi: float = 300) -> Array:
    """Quaternions: q(w) for sampled rotation vectors (w -> 0 is theta -> pi), both signs, random
    normal ones, scalar part exactly 0, all scaled by huge and tiny magnitudes."""
    w = sample_rotvecs(rng, n)
    ld = _ld_rotvec_quat(w)
    q = ld.astype(np.float64)
    kind = _pick(rng, n, [70, 20, 10])
    q[kind == 1] = rng.normal(size=(int((kind == 1).sum()), 4))
    q[kind == 2, 0] = 0.0
    q *= np.where(rng.random(n) < 0.5, -1.0, 1.0)[:, None]
    q = q * sample_magnitudes(rng, n, lo, hi)[:, None]
    q[~np.any(q != 0, axis=1), 0] = 1.0  # never all-zero (the API rejects it)
    return cast(Array, q)


@_no_fp_events
def sample_mrps(rng: np.random.Generator, n: int) -> Array:
    """Modified Rodrigues parameters: sampled axes times ``tan(t/4)`` of sampled angles (``|p| <= 1``,
    up to 1 at pi), a few ulps from ``|p| = 1`` (where ``1 - |p|^2`` cancels), their shadows
    ``1 / tan(t/4)``, and ``10**U(-300, 149)`` (tiny, and huge shadows below the 1e150 bound)."""
    u = sample_axes(rng, n)
    kind = _pick(rng, n, [40, 20, 20, 20])
    t = sample_angles(rng, n, lo_exp=-300, beyond_pi=False)
    m = np.tan(np.minimum(t, math.pi) / 4)
    m = np.where(kind == 1, 1 + rng.integers(-40, 41, n) * EPS / 2, m)
    with np.errstate(divide="ignore"):
        m = np.where((kind == 2) & (m > 1e-140), 1 / np.where(m > 1e-140, m, 1.0), m)  # shadows below the bound
    m = np.where(kind == 3, _p10(rng.uniform(-300, 149, n)), m)
    return cast(Array, u * m[:, None])


@_no_fp_events
def sample_euler(rng: np.random.Generator, n: int) -> Array:
    """(alpha, beta, gamma): alpha, gamma uniform, near 0 and near +-pi; beta uniform, toward
    +-pi/2 from inside (and just outside), exactly the float64 +-pi/2, near 0."""

    def outer(m: int) -> Array:
        kind = _pick(rng, m, [60, 15, 15, 5, 5])
        s = np.where(rng.random(m) < 0.5, -1.0, 1.0)
        v = rng.uniform(-math.pi, math.pi, m)
        v = np.where(kind == 1, s * _p10(rng.uniform(-20, -1, m)), v)
        v = np.where(kind == 2, s * (math.pi - _p10(rng.uniform(-16, -1, m))), v)
        v = np.where(kind == 3, 0.0, v)
        return np.where(kind == 4, s * math.pi, v)

    kind = _pick(rng, n, [30, 40, 10, 10, 10])
    s = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    b = rng.uniform(-math.pi / 2, math.pi / 2, n)
    b = np.where(kind == 1, s * (math.pi / 2 - _p10(rng.uniform(-17, -1, n))), b)
    b = np.where(kind == 2, s * (math.pi / 2), b)
    b = np.where(kind == 3, s * _p10(rng.uniform(-20, -1, n)), b)
    b = np.where(kind == 4, s * (math.pi / 2 + _p10(rng.uniform(-17, -1, n))), b)
    return np.column_stack([outer(n), b, outer(n)])


@_no_fp_events
def sample_scalar_angles(rng: np.random.Generator, n: int) -> Array:
    """Angles for rot_x/y/z and axis_angle_to_matrix: +- the sampled rotation angles, near +-pi/2,
    and large ones (up to 1e6 rad)."""
    kind = _pick(rng, n, [75, 10, 10, 5])
    s = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    a = s * sample_angles(rng, n)
    a = np.where(kind == 1, s * (math.pi / 2 + rng.choice([-1.0, 1.0], n) * _p10(rng.uniform(-16.5, -1, n))), a)
    a = np.where(kind == 2, rng.uniform(-2 * math.pi, 2 * math.pi, n), a)
    return np.where(kind == 3, s * _p10(rng.uniform(0, 6, n)), a)


@_no_fp_events
def sample_euler_seq(rng: np.random.Generator, n: int, *, xyz_share: float = 0.25) -> dict[str, Array]:
    """(angles, sequence index): the sequence uniform over the 24 (``xyz_share`` of the rows the
    default 'xyz'); angles by :func:`sample_euler` with beta toward that sequence's gimbal lock:
    +-pi/2 for Tait-Bryan, 0 and pi for proper Euler sequences (from both sides, and exactly)."""
    idx = np.where(rng.random(n) < xyz_share, 0, rng.integers(0, len(EULER_SEQS), n))
    ang = sample_euler(rng, n)
    proper = np.array([_is_proper(EULER_SEQS[k]) for k in idx], dtype=bool)
    if proper.any():
        m = int(proper.sum())
        kind = _pick(rng, m, [30, 40, 10, 10, 10])
        at_pi = rng.random(m) < 0.5
        d = _p10(rng.uniform(-17, -1, m))
        b = rng.uniform(0, math.pi, m)
        b = np.where(kind == 1, np.where(at_pi, math.pi - d, d), b)  # toward the lock from inside
        b = np.where(kind == 2, np.where(at_pi, math.pi, 0.0), b)  # exactly at it
        b = np.where(kind == 3, np.where(at_pi, math.pi / 2 + d, math.pi / 2 - d), b)  # the middle
        b = np.where(kind == 4, np.where(at_pi, math.pi + d, -d), b)  # just outside [0, pi]
        ang[proper, 1] = b
    return {"angles": ang, "seq": idx.astype(float)}


@_no_fp_events
def _q2e_sample(rng: np.random.Generator, n: int) -> dict[str, Array]:
    """Quaternions near every sequence's gimbal lock: q of sampled angles (rounded, then taken as
    exact), a tenth random normal ones, either sign, scaled by 10**U(-300, 300) for a third."""
    prm = sample_euler_seq(rng, n)
    idx = prm["seq"].astype(int)
    q = _by_seq(idx, _ld_euler_seq_quat1, prm["angles"], shape=(4,)).astype(np.float64)
    rnd = rng.random(n) < 0.1
    q[rnd] = rng.normal(size=(int(rnd.sum()), 4))
    q *= np.where(rng.random(n) < 0.5, -1.0, 1.0)[:, None]
    big = rng.random(n) < 0.3
    q[big] *= _p10(rng.uniform(-300, 300, int(big.sum())))[:, None]
    q[~np.any(q != 0, axis=1), 0] = 1.0
    return {"q": q, "seq": prm["seq"]}


@_no_fp_events
def sample_unit_quats(rng: np.random.Generator, n: int, q: Array | None = None) -> Array:
    """What a Rotation stores: ``from_quat`` of sampled quaternions (unit, w >= 0, w -> 0 included)."""
    return np.asarray(Rotation.from_quat(sample_quats(rng, n) if q is None else q).as_quat())


@_no_fp_events
def _vectors(rng: np.random.Generator, n: int) -> Array:
    """Directions as for the axes, times 10**U(-300, 299) for half of them (the API takes |v_i| < 1e300)."""
    v = sample_axes(rng, n)
    m = np.where(rng.random(n) < 0.5, 1.0, _p10(rng.uniform(-300, 299, n)))
    return cast(Array, v * m[:, None] * np.where(rng.random(n) < 0.3, rng.uniform(0.1, 10, n), 1.0)[:, None])


@_no_fp_events
def _slerp_sample(rng: np.random.Generator, n: int) -> dict[str, Array]:
    """Key pairs (p, q) a sampled rotation apart (angle in [0, pi + 0.5]: tiny, near pi where the
    shorter arc switches, beyond), either key first; t uniform, toward 0 and 1, exactly 0, 1/2, 1."""
    p = sample_unit_quats(rng, n)
    d = _ld_rotvec_quat(sample_rotvecs(rng, n))
    q = np.asarray(Rotation.from_quat(_ld_qmul(_ld(p), d).astype(np.float64)).as_quat())
    kind = _pick(rng, n, [50, 15, 15, 5, 5, 5, 5])
    t = rng.random(n)
    t = np.where(kind == 1, _p10(rng.uniform(-320, -1, n)), t)
    t = np.where(kind == 2, 1 - _p10(rng.uniform(-16.5, -1, n)), t)
    t = np.where(kind == 3, 0.0, t)
    t = np.where(kind == 4, 1.0, t)
    t = np.where(kind == 5, 0.5, t)
    t = np.where(kind == 6, 0.5 + rng.choice([-1.0, 1.0], n) * _p10(rng.uniform(-16, -1, n)), t)
    swap = rng.random(n) < 0.5
    return {"p": np.where(swap[:, None], q, p), "q": np.where(swap[:, None], p, q), "t": t}


def _quats_of_magnitude(rng: np.random.Generator, n: int, lo: float = -60, hi: float = 60) -> Array:
    """Sampled quaternions with the largest component scaled to 10**U(lo, hi), so that no product
    underflows (the error is relative to |p||q|)."""
    return cast(Array, _pow2_scaled(sample_quats(rng, n)) * sample_magnitudes(rng, n, lo, hi)[:, None])
