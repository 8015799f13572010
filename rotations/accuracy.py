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
  ~3 eps from ``|d|``, an error of the inputs, not of the function.

What the search cannot do: it samples, so it proves nothing about the inputs it did not try; the
80-bit screen only ranks (only mpmath figures are reported); and it measures the error of one
reference definition -- a function can be "exact" for a different one.
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field

import mpmath
import numpy as np

from . import conventions, portable
from . import functions as rot
from .rotation import Rotation, Slerp

mpmath.mp.dps = 50
mp = mpmath.mp
EPS = float(np.finfo(np.float64).eps)
#: An error above this many eps fails the CLI.
LIMIT_EPS = 4.0

#: (label, float64 angle) of the stress set.
THETAS = (
    ("0", 0.0),
    ("1e-300", 1e-300),
    ("1e-16", 1e-16),
    ("1e-8", 1e-8),
    ("1e-4", 1e-4),
    ("1e-3-1e-12", 1e-3 - 1e-12),
    ("1e-3+1e-12", 1e-3 + 1e-12),
    ("1", 1.0),
    ("3", 3.0),
    ("pi-1e-6", math.pi - 1e-6),
    ("pi-1e-12", math.pi - 1e-12),
    ("pi", math.pi),
)
N_RANDOM_AXES = 20
N_RANDOM = 64
SEED = 0


# ---------------------------------------------------------------------------------------------
# the stress set
# ---------------------------------------------------------------------------------------------
@dataclass
class Case:
    """One input: a label, the float64 arguments and whatever exact data the reference needs."""

    label: str
    args: tuple
    theta: float = math.nan  # rotation angle, for plots (nan when not applicable)
    data: dict = field(default_factory=dict)


def axes():
    """(label, float64 unit axis): the coordinate axes, (1,1,1)/sqrt(3) and seeded random axes."""
    out = [("x", np.array([1.0, 0, 0])), ("y", np.array([0, 1.0, 0])), ("z", np.array([0, 0, 1.0]))]
    out.append(("(1,1,1)/sqrt3", np.full(3, 1 / math.sqrt(3))))
    rng = np.random.default_rng(SEED)
    for i in range(N_RANDOM_AXES):
        a = rng.normal(size=3)
        out.append((f"rand{i}", portable.normalize(a)))
    return out


def rotvec_cases():
    """w = theta * axis (rounded to float64) for every stress angle and axis."""
    cases = []
    for tl, t in THETAS:
        for al, a in axes():
            w = t * a
            cases.append(Case(f"theta={tl}, axis={al}", (w,), theta=t, data={"t_label": tl}))
    return cases


def euler_cases():
    """(alpha, beta, gamma) with beta at, near and away from gimbal lock; alpha, gamma random."""
    rng = np.random.default_rng(SEED + 1)
    betas = []
    for s, sl in ((1.0, "+"), (-1.0, "-")):
        betas += [(f"{sl}pi/2", s * (math.pi / 2), "lock"), (f"{sl}(pi/2-1e-8)", s * (math.pi / 2 - 1e-8), "near")]
        betas += [(f"{sl}(pi/2-1e-4)", s * (math.pi / 2 - 1e-4), "away")]
    betas += [(f"rand{i}", float(b), "away") for i, b in enumerate(rng.uniform(-1.5, 1.5, size=10))]
    cases = []
    for bl, b, kind in betas:
        for j in range(8):
            a, g = rng.uniform(-math.pi, math.pi, size=2)
            ang = np.array([a, b, g])
            cases.append(Case(f"beta={bl}, alpha/gamma #{j}", (ang,), data={"kind": kind}))
    return cases


def random_quats(n=N_RANDOM, seed=SEED + 2, unit=True):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    if unit:
        q = portable.normalize(q)
    return q


# ---------------------------------------------------------------------------------------------
# mpmath references (written from the mathematics, not from the generated code)
# ---------------------------------------------------------------------------------------------
def _mpv(x):
    return [mp.mpf(float(v)) for v in np.ravel(x)]


def mp_hat(w):
    a, b, c = w
    z = mp.mpf(0)
    return mp.matrix([[z, -c, b], [c, z, -a], [-b, a, z]])


def mp_exp(w):
    """Rodrigues: I + sin(t)/t S + 2 sin(t/2)^2/t^2 S^2 (the half-angle form keeps tiny t exact)."""
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        A, B = mp.mpf(1), mp.mpf(1) / 2
    else:
        A, B = mp.sin(t) / t, 2 * mp.sin(t / 2) ** 2 / t**2
    S = mp_hat(w)
    return mp.eye(3) + A * S + B * (S * S)


def mp_log(R):
    """Rotation vector of an (exact) rotation matrix: atan2 for the angle, the antisymmetric part
    for the axis, the symmetric part near pi.  Used to cross-check the reference itself."""
    a = [(R[2, 1] - R[1, 2]) / 2, (R[0, 2] - R[2, 0]) / 2, (R[1, 0] - R[0, 1]) / 2]
    c = (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2
    s = mp.sqrt(sum(x * x for x in a))
    t = mp.atan2(s, c)
    if s == 0 and c > 0:
        return [mp.mpf(0)] * 3
    if c > -0.5:
        return [t / s * x for x in a]
    P = [[(R[i, j] + R[j, i]) / 2 - (c if i == j else 0) for j in range(3)] for i in range(3)]
    k = max(range(3), key=lambda i: P[i][i])
    col = [P[i][k] for i in range(3)]
    n = mp.sqrt(sum(x * x for x in col))
    sg = -1 if a[k] < 0 else 1
    return [sg * t * x / n for x in col]


def mp_rx(a):
    c, s = mp.cos(a), mp.sin(a)
    return mp.matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def mp_ry(b):
    c, s = mp.cos(b), mp.sin(b)
    return mp.matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def mp_rz(g):
    c, s = mp.cos(g), mp.sin(g)
    return mp.matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def mp_euler(ang):
    a, b, g = ang
    return mp_rz(g) * mp_ry(b) * mp_rx(a)


def mp_axis_angle(axis, t):
    n = mp.sqrt(sum(x * x for x in axis))
    v = [x / n for x in axis]
    V = mp.matrix(v)
    return mp.cos(t) * mp.eye(3) + mp.sin(t) * mp_hat(v) + 2 * mp.sin(t / 2) ** 2 * (V * V.T)


def mp_qmul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return [
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    ]


def mp_quat_matrix(q):
    """The matrix of x -> q (0, x) q* / |q|^2, column by column from the Hamilton product."""
    n2 = sum(c * c for c in q)
    conj = [q[0], -q[1], -q[2], -q[3]]
    cols = []
    for e in range(3):
        x = [mp.mpf(0)] * 4
        x[e + 1] = mp.mpf(1)
        r = mp_qmul(mp_qmul(q, x), conj)
        cols.append([r[1] / n2, r[2] / n2, r[3] / n2])
    return mp.matrix([[cols[j][i] for j in range(3)] for i in range(3)])


def mp_rotvec_quat(w):
    """(cos t/2, sin(t/2)/t w); for t <= pi this already has w >= 0."""
    t = mp.sqrt(sum(x * x for x in w))
    k = mp.mpf(1) / 2 if t == 0 else mp.sin(t / 2) / t
    return [mp.cos(t / 2)] + [k * x for x in w]


def mp_quat_rotvec(q):
    """Rotation vector, |w| <= pi, of a (not necessarily unit) quaternion."""
    if q[0] < 0:
        q = [-c for c in q]
    s = mp.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    if s == 0:
        return [mp.mpf(0)] * 3
    t = 2 * mp.atan2(s, q[0])
    return [t * c / s for c in q[1:]]


def _flat(M):
    return [M[i, j] for i in range(3) for j in range(3)] if isinstance(M, mp.matrix) else list(M)


def _round(M):
    """float64 rounding of an exact matrix/vector, as an ndarray of the natural shape."""
    if isinstance(M, mp.matrix):
        return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])
    return np.array([float(x) for x in M])


def err_eps(out, ref):
    """max |out - ref| / eps, ``out`` float64 (any shape), ``ref`` mpmath (matrix or list)."""
    o = _mpv(out)
    r = _flat(ref)
    return float(max(abs(a - b) for a, b in zip(o, r)) / EPS)


def angle_err_eps(out, ref):
    """Like :func:`err_eps` for angles: differences are taken modulo 2 pi."""
    worst = mp.mpf(0)
    for a, b in zip(_mpv(out), ref):
        d = (a - b + mp.pi) % (2 * mp.pi) - mp.pi
        worst = max(worst, abs(d))
    return float(worst / EPS)


# ---------------------------------------------------------------------------------------------
# measurement
# ---------------------------------------------------------------------------------------------
@dataclass
class Measurement:
    function: str
    quantity: str
    path: str
    errors: np.ndarray
    cases: list

    @property
    def worst(self) -> int:
        return int(np.argmax(self.errors))

    @property
    def max_error(self) -> float:
        return float(self.errors.max())

    @property
    def thetas(self) -> np.ndarray:
        return np.array([c.theta for c in self.cases])


def _outputs(fn, cases, path):
    """Per-case tuples of float64 outputs of ``fn`` on the batch or the single-input path."""
    if path == "single":
        res = [fn(*c.args) for c in cases]
        return [r if isinstance(r, tuple) else (r,) for r in res]
    nargs = len(cases[0].args)
    stacked = [np.stack([np.asarray(c.args[k], dtype=np.float64) for c in cases]) for k in range(nargs)]
    res = fn(*stacked)
    res = res if isinstance(res, tuple) else (res,)
    return [tuple(r[i] for r in res) for i in range(len(cases))]


def _measure(name, fn, cases, quantities, paths=("batch", "single")):
    """``quantities``: {quantity: f(case, outputs) -> error in eps or None (not measured)}."""
    found = []
    for path in paths:
        outs = _outputs(fn, cases, path)
        for q, f in quantities.items():
            pairs = [(c, f(c, o)) for c, o in zip(cases, outs)]
            pairs = [(c, e) for c, e in pairs if e is not None]
            found.append(Measurement(name, q, path, np.array([e for _, e in pairs]), [c for c, _ in pairs]))
    return found


def _is_pi(case):
    return case.data.get("t_label") == "pi"


def measure() -> list[Measurement]:
    """Errors of every public function on the stress set, both paths."""
    out = []
    rv = rotvec_cases()
    for c in rv:
        c.data["w"] = _mpv(c.args[0])
        c.data["R"] = mp_exp(c.data["w"])
        t = mp.sqrt(sum(x * x for x in c.data["w"]))
        c.data["t"] = t
        c.data["v"] = [x / t for x in c.data["w"]] if t != 0 else [mp.mpf(1), mp.mpf(0), mp.mpf(0)]

    # hat, exp_map: forward from the float64 rotation vector.
    out += _measure("hat", rot.hat, rv, {"matrix": lambda c, o: err_eps(o[0], mp_hat(c.data["w"]))})
    out += _measure("exp_map", rot.exp_map, rv, {"matrix": lambda c, o: err_eps(o[0], c.data["R"])})

    # log_map: input round(exp(w)), reference w; at theta = pi also w - 2 pi v.
    inv = [Case(c.label, (_round(c.data["R"]),), c.theta, c.data) for c in rv]

    def log_err(c, o):
        e = err_eps(o[0], c.data["w"])
        if _is_pi(c):
            alt = [x - 2 * mp.pi * v for x, v in zip(c.data["w"], c.data["v"])]
            e = min(e, err_eps(o[0], alt))
        return e

    out += _measure("log_map", rot.log_map, inv, {"rotvec": log_err})

    # angle_between: R1 = round(exp(w0)) for a fixed w0 (and the identity), R2 = round(exp(w0) exp(w));
    # reference: the angle between the polar factors of the float64 pair (mp_distance).
    E0 = mp_exp(_mpv([0.3, -1.2, 2.1]))
    pairs = []
    for c in rv:
        for base, bl in ((E0, "R1=exp(0.3,-1.2,2.1)"), (mp.eye(3), "R1=I")):
            R1, R2 = _round(base), _round(base * c.data["R"])
            pairs.append(Case(f"{c.label}, {bl}", (R1, R2), c.theta, {"ref": mp_distance(mp.matrix(R1.tolist()), mp.matrix(R2.tolist()))}))
    out += _measure("angle_between", rot.angle_between, pairs, {"angle": lambda c, o: err_eps([o[0]], [c.data["ref"]])})

    # axis_angle_to_matrix: forward; axes of several scales (the function normalises).
    aa = []
    for c in rv:
        for scale in (1.0, 3.7, 1e-200, 1e200):
            ax = np.array([1.0, 0, 0]) if c.theta == 0 else c.args[0] / c.theta
            ax = ax * scale
            aa.append(Case(f"{c.label}, scale={scale:g}", (ax, np.float64(c.theta)), c.theta, {"t_label": c.data["t_label"]}))
    out += _measure(
        "axis_angle_to_matrix", rot.axis_angle_to_matrix, aa, {"matrix": lambda c, o: err_eps(o[0], mp_axis_angle(_mpv(c.args[0]), mp.mpf(c.args[1])))}
    )

    # matrix_to_axis_angle: input round(exp(w)), reference (w/|w|, |w|); identity -> (1, 0, 0).
    def axis_err(c, o):
        e = err_eps(o[0], c.data["v"])
        if _is_pi(c):
            e = min(e, err_eps(o[0], [-x for x in c.data["v"]]))
        return e

    def angle_aa_err(c, o):
        # |w| may round to just above pi; the angle in [0, pi] of that rotation is then 2 pi - |w|.
        e = err_eps([o[1]], [c.data["t"]])
        return min(e, err_eps([o[1]], [2 * mp.pi - c.data["t"]])) if _is_pi(c) else e

    out += _measure(
        "matrix_to_axis_angle",
        rot.matrix_to_axis_angle,
        inv,
        {"axis": axis_err, "angle": angle_aa_err},
    )

    # rotvec_to_quat (forward) and quat_to_rotvec (inverse: round(q(w)) -> w).
    def q_err(o, ref, pi):
        e = err_eps(o, ref)
        return min(e, err_eps(o, [-x for x in ref])) if pi else e

    out += _measure("rotvec_to_quat", rot.rotvec_to_quat, rv, {"quat": lambda c, o: q_err(o[0], mp_rotvec_quat(c.data["w"]), _is_pi(c))})
    qin = [Case(c.label, (_round(mp_rotvec_quat(c.data["w"])),), c.theta, c.data) for c in rv]
    out += _measure("quat_to_rotvec", rot.quat_to_rotvec, qin, {"rotvec (from q(w))": log_err})
    rq = [Case(f"random q #{i}", (q,)) for i, q in enumerate(random_quats(unit=False))]
    out += _measure("quat_to_rotvec", rot.quat_to_rotvec, rq, {"rotvec (random q)": lambda c, o: err_eps(o[0], mp_quat_rotvec(_mpv(c.args[0])))})

    # quat_to_matrix: forward, from q(w) rounded and from random non-unit quaternions.
    out += _measure(
        "quat_to_matrix", rot.quat_to_matrix, qin + rq, {"matrix": lambda c, o: err_eps(o[0], mp_quat_matrix(_mpv(c.args[0])))}
    )

    # matrix_to_quat: input round(exp(w)), reference q(w); random rotations too.
    ru = [Case(f"random unit q #{i}", (q,)) for i, q in enumerate(random_quats())]
    mq = [Case(c.label, c.args, c.theta, dict(c.data, q=mp_rotvec_quat(c.data["w"]))) for c in inv]
    for c in ru:
        q = _mpv(c.args[0])
        n = mp.sqrt(sum(x * x for x in q))
        q = [x / n for x in q]
        if q[0] < 0:
            q = [-x for x in q]
        mq.append(Case(c.label, (_round(mp_quat_matrix(q)),), data={"q": q}))
    out += _measure("matrix_to_quat", rot.matrix_to_quat, mq, {"quat": lambda c, o: q_err(o[0], c.data["q"], _is_pi(c))})

    # quat_multiply: forward on random unit pairs and on stress-set quaternions.
    rp = random_quats(seed=SEED + 3)
    qm = [Case(f"random pair #{i}", (p, q)) for i, (p, q) in enumerate(zip(rp, random_quats()))]
    qm += [Case(f"q({a.label}) * q({b.label})", (a.args[0], b.args[0])) for a, b in zip(qin, qin[::-1])]
    out += _measure("quat_multiply", rot.quat_multiply, qm, {"quat": lambda c, o: err_eps(o[0], mp_qmul(_mpv(c.args[0]), _mpv(c.args[1])))})

    # rot_x, rot_y, rot_z: forward on +-theta and random angles.
    rng = np.random.default_rng(SEED + 4)
    el = [Case(f"a={s}{tl}", (np.float64(sg * t),), t) for tl, t in THETAS for s, sg in (("+", 1.0), ("-", -1.0))]
    el += [Case(f"a=random #{i}", (np.float64(a),)) for i, a in enumerate(rng.uniform(-math.pi, math.pi, N_RANDOM))]
    for name, fn, ref in (("rot_x", rot.rot_x, mp_rx), ("rot_y", rot.rot_y, mp_ry), ("rot_z", rot.rot_z, mp_rz)):
        out += _measure(name, fn, el, {"matrix": lambda c, o, ref=ref: err_eps(o[0], ref(mp.mpf(float(c.args[0]))))})

    # euler_to_matrix (forward) and matrix_to_euler (inverse: recomposition, and angles off the lock).
    ec = euler_cases()
    for c in ec:
        c.data["ang"] = _mpv(c.args[0])
        c.data["R"] = mp_euler(c.data["ang"])
    out += _measure("euler_to_matrix", rot.euler_to_matrix, ec, {"matrix": lambda c, o: err_eps(o[0], c.data["R"])})
    einv = [Case(c.label, (_round(c.data["R"]),), data=c.data) for c in ec]
    out += _measure(
        "matrix_to_euler",
        rot.matrix_to_euler,
        einv,
        {
            # the exact matrix of the returned angles vs the exact rotation the input was rounded from
            "recomposition": lambda c, o: float(max(abs(a - b) for a, b in zip(_flat(mp_euler(_mpv(o[0]))), _flat(c.data["R"]))) / EPS),
            "angles (beta != +-pi/2)": lambda c, o: angle_err_eps(o[0], c.data["ang"]) if c.data["kind"] != "lock" else None,
        },
    )
    return out


def self_check() -> float:
    """Largest disagreement (absolute) between the mpmath log and the known rotation vectors away
    from theta = pi: a check that the reference is right to far below float64 precision."""
    worst = mp.mpf(0)
    for c in rotvec_cases():
        if c.data["t_label"] == "pi":
            continue
        w = _mpv(c.args[0])
        worst = max(worst, max(abs(a - b) for a, b in zip(mp_log(mp_exp(w)), w)))
    return float(worst)


# ---------------------------------------------------------------------------------------------
# table and CLI
# ---------------------------------------------------------------------------------------------
def table(measurements=None) -> list[tuple[str, str, str, float, str]]:
    """Rows ``(function, quantity, path, max error in eps, worst input label)``."""
    measurements = measure() if measurements is None else measurements
    rows = []
    for m in measurements:
        rows.append((m.function, m.quantity, m.path, m.max_error, m.cases[m.worst].label))
    return rows


def format_table(rows) -> str:
    head = ("function", "quantity", "path", "max err [eps]", "worst input")
    body = [(f, q, p, f"{e:.1f}", w) for f, q, p, e, w in rows]
    widths = [max(len(r[i]) for r in [head, *body]) for i in range(5)]
    fmt = "  ".join(f"{{:{'>' if i == 3 else '<'}{w}}}" for i, w in enumerate(widths))
    lines = [fmt.format(*head), "  ".join("-" * w for w in widths)]
    lines += [fmt.format(*r) for r in body]
    return "\n".join(lines)


def failures(measurements, limit=LIMIT_EPS):
    """(measurement, case index, error) for every input whose error exceeds ``limit``."""
    return [(m, i, float(e)) for m in measurements for i, e in enumerate(m.errors) if e > limit]


# ---------------------------------------------------------------------------------------------
# adversarial search
# ---------------------------------------------------------------------------------------------
# The stress set above is a list; the search below samples millions of inputs weighted toward
# every singular region, screens them against an 80-bit reference, refines the worst by a few
# ulps, and confirms the top candidates in 50-digit mpmath (the only figures it reports).
#
# Screening precision: ``np.longdouble`` is the x87 80-bit format on x86-64 Linux (64-bit
# significand, ``np.finfo(np.longdouble).nmant == 63``); :func:`screening_precision` checks it.
# Its rounding (2**-64) is 1/4096 of float64's eps, so a screened error is right to about
# 0.001 eps -- enough to rank candidates; mpmath decides.
LD = np.longdouble
PI_LD = LD("3.14159265358979323846264338327950288")
#: Inputs within this distance of pi (angle) are ambiguous after rounding: there the antipodal
#: representative (-q, -axis, w - 2 pi w/|w|) is accepted too (64 eps, far above the few-eps
#: uncertainty of the rounded input's angle, far below any real error).
TOL_PI = 64 * EPS
CHUNK = 1 << 16
#: Functions the search finds above :data:`LIMIT_EPS`, with the reason and the fix that is pending
#: outside this module (the CLI still fails on them; the tests expect the failure strictly, so they
#: notice when the fix lands).
ABOVE_LIMIT: dict[str, str] = {}
#: Functions the search finds worse than scipy's worst (within :data:`LIMIT_EPS`), likewise pending.
#: ``Rotation.apply`` was (2.48 eps against scipy's 2.28 on the 10**6 search of seed 3) until its
#: kernel took ``|q|^2 - 1`` exactly (``rotations.derivations.ops._rotated``): 1.6-1.7 eps now.
WORSE_THAN_SCIPY: dict[str, str] = {}
N_REFINE = 24  # candidates refined per function and path
REFINE_ROUNDS = 4
REFINE_TRIES = 24  # perturbations per candidate per round
N_CONFIRM = 8  # candidates confirmed in mpmath per function and path


def screening_precision() -> str:
    fi = np.finfo(LD)
    if fi.nmant < 63:
        raise RuntimeError(f"np.longdouble has a {fi.nmant + 1}-bit significand; the search needs x87 80-bit (64)")
    return f"np.longdouble, {fi.nmant + 1}-bit significand (x87 80-bit), eps {float(fi.eps):.2e}"


def _no_fp_events(f):
    """Sampling computes 10**-320 and friends on purpose: underflow there is not an error."""
    import functools

    @functools.wraps(f)
    def run(*args, **kwargs):
        with np.errstate(all="ignore"):
            return f(*args, **kwargs)

    return run


def _p10(x):
    """``10**x`` in 80-bit (``powl``, scalar x87 code) rounded to float64: NumPy's float64 ``**`` is
    a CPU-specific SIMD loop, so this keeps the samples, and the search's results, the same on every CPU."""
    return (np.longdouble(10) ** np.asarray(x, dtype=np.longdouble)).astype(np.float64)


def _u(rng, n, lo, hi):
    return rng.uniform(lo, hi, n)


def _pick(rng, n, weights):
    p = np.asarray(weights, dtype=float)
    return rng.choice(len(p), size=n, p=p / p.sum())


@_no_fp_events
def sample_angles(rng, n, *, lo_exp=-320, beyond_pi=True):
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
def sample_axes(rng, n, *, tiny_exp=-320):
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
    return a / nrm[:, None]


@_no_fp_events
def sample_rotvecs(rng, n, *, tiny_exp=-320, beyond_pi=True):
    t = sample_angles(rng, n, lo_exp=tiny_exp, beyond_pi=beyond_pi)
    w = t[:, None] * sample_axes(rng, n, tiny_exp=tiny_exp)
    if tiny_exp > -300:  # matrix inputs: keep every non-zero component normal (see the docs)
        w = np.where(np.abs(w) < 10.0**tiny_exp, 0.0, w)
    return w


@_no_fp_events
def sample_magnitudes(rng, n, lo=-300, hi=300):
    """Scale factors: 1 (half), a few ulps off 1, 10**U(lo, hi) (huge and tiny)."""
    kind = _pick(rng, n, [45, 15, 40])
    s = np.ones(n)
    s[kind == 1] = 1 + rng.integers(-8, 9, int((kind == 1).sum())) * EPS
    s[kind == 2] = _p10(rng.uniform(lo, hi, int((kind == 2).sum())))
    return s


@_no_fp_events
def sample_quats(rng, n, *, lo=-300, hi=300):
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
    return q


@_no_fp_events
def sample_euler(rng, n):
    """(alpha, beta, gamma): alpha, gamma uniform, near 0 and near +-pi; beta uniform, toward
    +-pi/2 from inside (and just outside), exactly the float64 +-pi/2, near 0."""

    def outer(m):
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
def sample_scalar_angles(rng, n):
    """Angles for rot_x/y/z and axis_angle_to_matrix: +- the sampled rotation angles, near +-pi/2,
    and large ones (up to 1e6 rad)."""
    kind = _pick(rng, n, [75, 10, 10, 5])
    s = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    a = s * sample_angles(rng, n)
    a = np.where(kind == 1, s * (math.pi / 2 + rng.choice([-1.0, 1.0], n) * _p10(rng.uniform(-16.5, -1, n))), a)
    a = np.where(kind == 2, rng.uniform(-2 * math.pi, 2 * math.pi, n), a)
    return np.where(kind == 3, s * _p10(rng.uniform(0, 6, n)), a)


# -- 80-bit references ---------------------------------------------------------------------------
def _ld(x):
    return np.asarray(x).astype(LD)


def _ld_norm(v):
    return np.sqrt(np.sum(v * v, axis=-1))


def _ld_hat(w):
    z = np.zeros_like(w[..., 0])
    a, b, c = w[..., 0], w[..., 1], w[..., 2]
    return np.stack([z, -c, b, c, z, -a, -b, a, z], axis=-1).reshape(w.shape[:-1] + (3, 3))


def _ld_exp(w):
    """Rodrigues in 80 bits: I + sin t/t S + 2 sin^2(t/2)/t^2 S^2 (t = 0: A = 1, B = 1/2)."""
    w = _ld(w)
    t = _ld_norm(w)
    safe = np.where(t > 0, t, LD(1))
    A = np.where(t > 0, np.sin(safe) / safe, LD(1))
    B = np.where(t > 0, 2 * (np.sin(safe / 2) / safe) ** 2, LD(0.5))
    S = _ld_hat(w)
    return np.eye(3, dtype=LD) + A[:, None, None] * S + B[:, None, None] * (S @ S)


def _principal(w):
    """The principal rotation vector (|w| <= pi) of the rotation exp(w), in 80 bits."""
    w = _ld(w)
    t = _ld_norm(w)
    r = np.mod(t, 2 * PI_LD)
    r = np.where(r > PI_LD, r - 2 * PI_LD, r)
    return w * np.where(t > 0, r / np.where(t > 0, t, LD(1)), LD(1))[:, None]


def _ld_rx(a):
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([o, z, z, z, c, -s, z, s, c], -1).reshape(a.shape + (3, 3))


def _ld_ry(b):
    c, s, o, z = np.cos(b), np.sin(b), np.ones_like(b), np.zeros_like(b)
    return np.stack([c, z, s, z, o, z, -s, z, c], -1).reshape(b.shape + (3, 3))


def _ld_rz(g):
    c, s, o, z = np.cos(g), np.sin(g), np.ones_like(g), np.zeros_like(g)
    return np.stack([c, -s, z, s, c, z, z, z, o], -1).reshape(g.shape + (3, 3))


def _ld_euler(ang):
    ang = _ld(ang)
    return _ld_rz(ang[:, 2]) @ _ld_ry(ang[:, 1]) @ _ld_rx(ang[:, 0])


def _ld_axis_angle(axis, t):
    axis, t = _ld(axis), _ld(t)
    m = np.abs(axis).max(axis=1, keepdims=True)
    v = axis / m
    v = v / _ld_norm(v)[:, None]
    S = _ld_hat(v)
    c, s, h = np.cos(t), np.sin(t), 2 * np.sin(t / 2) ** 2
    return c[:, None, None] * np.eye(3, dtype=LD) + s[:, None, None] * S + h[:, None, None] * (v[:, :, None] * v[:, None, :])


def _ld_qmul(p, q):
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def _ld_quat_matrix(q):
    q = _ld(q)
    q = q / np.abs(q).max(axis=1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    n2 = w * w + x * x + y * y + z * z
    M = np.stack(
        [
            w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z,
        ],
        axis=-1,
    ) / n2[:, None]
    return M.reshape(-1, 3, 3)


def _ld_rotvec_quat(w):
    """(cos t/2, sin(t/2)/t w), negated where cos t/2 < 0."""
    w = _ld(w)
    t = _ld_norm(w)
    safe = np.where(t > 0, t, LD(1))
    k = np.where(t > 0, np.sin(safe / 2) / safe, LD(0.5))
    q = np.concatenate([np.cos(t / 2)[:, None], k[:, None] * w], axis=1)
    return np.where(q[:, :1] < 0, -q, q)


def _ld_quat_rotvec(q):
    """2 atan2(|v|, |q_w|)/|v| sign(q_w) v: |w| <= pi."""
    q = _ld(q)
    q = q / np.abs(q).max(axis=1, keepdims=True)
    sg = np.where(np.signbit(q[:, 0]), LD(-1), LD(1))
    s = _ld_norm(q[:, 1:])
    safe = np.where(s > 0, s, LD(1))
    k = np.where(s > 0, 2 * np.arctan2(s, np.abs(q[:, 0])) / safe, 2 / np.abs(q[:, 0]))
    return (sg * k)[:, None] * q[:, 1:]


def _abs_err(out, ref):
    """max |out - ref| / eps per row (out float64, ref longdouble), rows flattened."""
    n = out.shape[0]
    return (np.abs(_ld(out).reshape(n, -1) - ref.reshape(n, -1)).max(axis=1) / LD(EPS)).astype(np.float64)


def _angle_err(out, ref):
    n = out.shape[0]
    d = _ld(out).reshape(n, -1) - ref.reshape(n, -1)
    d = np.mod(d + PI_LD, 2 * PI_LD) - PI_LD
    return (np.abs(d).max(axis=1) / LD(EPS)).astype(np.float64)


def _near_pi(w_principal):
    return np.abs(_ld_norm(w_principal) - PI_LD) <= LD(TOL_PI)


def _antipode(wp):
    t = _ld_norm(wp)
    return wp - (2 * PI_LD * wp / np.where(t > 0, t, LD(1))[:, None])


# -- 50-digit references for one input (from the mathematics: see the section above) -------------
def _mp_principal(w):
    t = mp.sqrt(sum(x * x for x in w))
    if t == 0:
        return list(w)
    r = t % (2 * mp.pi)
    if r > mp.pi:
        r -= 2 * mp.pi
    return [x * r / t for x in w]


def _mp_near_pi(wp):
    return abs(mp.sqrt(sum(x * x for x in wp)) - mp.pi) <= TOL_PI


def _mp_err(out, refs):
    return min(err_eps(out, r) for r in refs)


def _mp_neg(v):
    return [-x for x in v]


def _mp_antipode(wp):
    t = mp.sqrt(sum(x * x for x in wp))
    return [x - 2 * mp.pi * x / t for x in wp]


def _mp_scaled(q):
    m = max(abs(x) for x in q)
    return [x / m for x in q]


def _mp_unit_quat_rotvec(q):
    return mp_quat_rotvec(_mp_scaled(q))


# -- the families: one per public function and quantity ---------------------------------------
@dataclass
class Family:
    """What the search needs for one public function.

    ``sample(rng, n)`` -> dict of float64 parameter arrays (what the refinement perturbs);
    ``build(params)`` -> (args, ctx): the float64 arguments (rows) and whatever the references need;
    ``quantities``: {name: (ld_err(ctx, outs), mp_err(args_row, params_row, outs_row))}, ``outs`` the
    tuple of outputs (batch arrays / one row); ``scipy(args)`` -> outputs shaped like ours, or None;
    ``exact_inputs(params_row)`` -> the float64 arguments rebuilt from 50-digit values (inverse
    functions: the correctly rounded exact rotation), or None when ``build``'s are already exact.
    """

    function: str
    fn: object
    sample: object
    build: object
    quantities: dict
    scipy: object = None
    exact_inputs: object = None
    #: the domain, in words (docs and chapter 9)
    domain: str = ""
    #: ``project(params) -> params``: brings the refinement's perturbed rows back into the domain
    project: object = None


def _rotvec_family_build(params):
    w = params["w"]
    return (w,), {"w": w}


def _matrix_from_w(params):
    w = params["w"]
    return (_ld_exp(w).astype(np.float64),), {"wp": _principal(w)}


def _mp_matrix_from_w(p):
    return (_round(mp_exp(_mpv(p["w"]))),)


def _mp_log_refs(p):
    wp = _mp_principal(_mpv(p["w"]))
    return [wp, _mp_antipode(wp)] if _mp_near_pi(wp) else [wp]


def _log_ld(ctx, outs):
    e = _abs_err(outs[0], ctx["wp"])
    alt = _near_pi(ctx["wp"])
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], _antipode(ctx["wp"][alt])))
    return e


def _axis_ref(wp):
    t = _ld_norm(wp)
    return np.where((t > 0)[:, None], wp / np.where(t > 0, t, LD(1))[:, None], np.array([1, 0, 0], dtype=LD))


def _aa_axis_ld(ctx, outs):
    ref = _axis_ref(ctx["wp"])
    e = _abs_err(outs[0], ref)
    alt = _near_pi(ctx["wp"])
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _aa_axis_mp(args, p, outs):
    wp = _mp_principal(_mpv(p["w"]))
    t = mp.sqrt(sum(x * x for x in wp))
    v = [x / t for x in wp] if t != 0 else [mp.mpf(1), mp.mpf(0), mp.mpf(0)]
    return _mp_err(outs[0], [v, _mp_neg(v)] if _mp_near_pi(wp) else [v])


def _aa_angle_ld(ctx, outs):
    return _abs_err(outs[1], _ld_norm(ctx["wp"]))


def _aa_angle_mp(args, p, outs):
    wp = _mp_principal(_mpv(p["w"]))
    return err_eps([outs[1]], [mp.sqrt(sum(x * x for x in wp))])


def _quat_from_w(params):
    return _matrix_from_w(params)


def _mq_ld(ctx, outs):
    ref = _ld_rotvec_quat(ctx["wp"])
    e = _abs_err(outs[0], ref)
    alt = _near_pi(ctx["wp"])
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _mq_mp(args, p, outs):
    wp = _mp_principal(_mpv(p["w"]))
    q = mp_rotvec_quat(wp)
    return _mp_err(outs[0], [q, _mp_neg(q)] if _mp_near_pi(wp) else [q])


def _pair_from_w(params):
    """``R1 = round(exp(w1))`` and ``R2 = round(exp(w1) exp(d))`` (rounded from 80 bits): rotations
    up to rounding.  The reference is the angle between the rotations nearest to these float64
    matrices (their polar factors), not ``|d|``: the matrices' rounding moves that by up to ~3 eps,
    which no function of them can recover."""
    E1 = _ld_exp(params["w1"])
    R1, R2 = E1.astype(np.float64), (E1 @ _ld_exp(params["d"])).astype(np.float64)
    return (R1, R2), {"R1": R1, "R2": R2}


def _mp_pair_from_w(p):
    E1 = mp_exp(_mpv(p["w1"]))
    return _round(E1), _round(E1 * mp_exp(_mpv(p["d"])))


def _ld_polar(R):
    """The nearest rotation to nearly orthogonal matrices: two Newton-Schulz steps
    ``Q (3 I - Q^T Q)/2`` (quadratic: an eps-sized defect becomes 1e-32, below 80-bit rounding)."""
    Q = _ld(R)
    for _ in range(2):
        Q = Q @ (3 * np.eye(3, dtype=LD) - np.swapaxes(Q, -1, -2) @ Q) / 2
    return Q


def _ld_distance(R1, R2):
    """The angle of ``P1^T P2`` for the polar factors, in 80 bits: ``2 atan2(|D|^2, 2 |vee(P1^T D - D^T P1)|)``
    with ``D = P2 - P1`` (for exact rotations every formula agrees; this one keeps the digits at 0 and pi)."""
    P1, P2 = _ld_polar(R1), _ld_polar(R2)
    D = P2 - P1
    X = np.swapaxes(P1, -1, -2) @ D
    X = X - np.swapaxes(X, -1, -2)
    a = np.stack([X[:, 2, 1], X[:, 0, 2], X[:, 1, 0]], axis=-1)
    return 2 * np.arctan2(np.sum(D * D, axis=(1, 2)), 2 * _ld_norm(a))


def mp_polar(R):
    """The rotation nearest (Frobenius) to a nearly orthogonal ``R``: Newton's ``Q <- (Q + Q^-T)/2``
    until it moves by less than 1e-45 (quadratic convergence: three or four steps from an eps)."""
    Q = mp.matrix(R)
    for _ in range(12):
        N = (Q + mp.inverse(Q).T) / 2
        done = max(abs(x) for x in _flat(N - Q)) < mp.mpf(10) ** -45
        Q = N
        if done:
            break
    return Q


def mp_distance(R1, R2):
    """Geodesic distance between the rotations nearest to ``R1`` and ``R2``: ``atan2(|a|, c)`` for
    ``M = P1^T P2``, ``a = vee(M - M^T)/2``, ``c = (tr M - 1)/2`` (exact rotations to 45 digits)."""
    M = mp_polar(R1).T * mp_polar(R2)
    a = [(M[2, 1] - M[1, 2]) / 2, (M[0, 2] - M[2, 0]) / 2, (M[1, 0] - M[0, 1]) / 2]
    return mp.atan2(mp.sqrt(sum(x * x for x in a)), (M[0, 0] + M[1, 1] + M[2, 2] - 1) / 2)


def _distance_ld(ctx, outs):
    return _abs_err(np.asarray(outs[0])[:, None], _ld_distance(ctx["R1"], ctx["R2"])[:, None])


def _distance_mp(args, p, outs):
    return err_eps([outs[0]], [mp_distance(*(mp.matrix(np.asarray(a).tolist()) for a in args))])


def _scipy_distance(args):
    R = _scipy()
    return ((R.from_matrix(args[0]).inv() * R.from_matrix(args[1])).magnitude(),)


def _rq_ld(ctx, outs):
    ref = _ld_rotvec_quat(ctx["w"])
    e = _abs_err(outs[0], ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)  # cos(t/2) ~ (pi - t)/2: the antipodal ambiguity
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _rq_mp(args, p, outs):
    q = mp_rotvec_quat(_mpv(p["w"]))
    if q[0] < 0:
        q = _mp_neg(q)
    return _mp_err(outs[0], [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q])


def _qr_ld(ctx, outs):
    q = ctx["q"]
    ref = _ld_quat_rotvec(q)
    e = _abs_err(outs[0], ref)
    alt = q[:, 0] == 0
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _qr_mp(args, p, outs):
    q = _mpv(p["q"])
    ref = _mp_unit_quat_rotvec(q)
    return _mp_err(outs[0], [ref, _mp_neg(ref)] if q[0] == 0 else [ref])


def _qm_scale(p, q):
    return _ld_norm(_ld(p)) * _ld_norm(_ld(q))


def _qmul_ld(ctx, outs):
    p, q = ctx["p"], ctx["q"]
    return _abs_err(outs[0] / 1.0, _ld_qmul(_ld(p), _ld(q))) / _qm_scale(p, q).astype(np.float64)


def _qmul_mp(args, prm, outs):
    p, q = _mpv(prm["p"]), _mpv(prm["q"])
    s = mp.sqrt(sum(x * x for x in p)) * mp.sqrt(sum(x * x for x in q))
    r = mp_qmul(p, q)
    return float(max(abs(a - b) for a, b in zip(_mpv(outs[0]), r)) / s / EPS)


def _qmul_scipy_ld(ctx, outs):
    """scipy returns the normalised product with either sign: compare with p q / (|p||q|)."""
    p, q = ctx["p"], ctx["q"]
    ref = _ld_qmul(_ld(p), _ld(q)) / _qm_scale(p, q)[:, None]
    return np.minimum(_abs_err(outs[0], ref), _abs_err(outs[0], -ref))


def _qmul_scipy_mp(args, prm, outs):
    p, q = _mpv(prm["p"]), _mpv(prm["q"])
    s = mp.sqrt(sum(x * x for x in p)) * mp.sqrt(sum(x * x for x in q))
    r = [x / s for x in mp_qmul(p, q)]
    return _mp_err(outs[0], [r, _mp_neg(r)])


def _euler_from_ang(params):
    a = params["angles"]
    R = _ld_euler(a)
    return (R.astype(np.float64),), {"R": R, "angles": a}


def _recomp_ld(ctx, outs):
    """The exact matrix of the returned angles against the exact rotation the input was rounded from."""
    return (np.abs(_ld_euler(outs[0]).reshape(-1, 9) - ctx["R"].reshape(-1, 9)).max(axis=1) / LD(EPS)).astype(np.float64)


def _recomp_mp(args, p, outs):
    R = mp_euler(_mpv(p["angles"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler(_mpv(outs[0]))), _flat(R))) / EPS)


def _inside(b):
    return np.abs(b) < math.pi / 2


def _euler_angles_ld(ctx, outs):
    a = ctx["angles"]
    e = _angle_err(outs[0], _ld(a))
    return np.where(_inside(a[:, 1]), e, np.nan)  # |beta| > pi/2 maps to other angles; = pi/2: lock


def _euler_angles_mp(args, p, outs):
    return angle_err_eps(outs[0], _mpv(p["angles"])) if abs(p["angles"][1]) < math.pi / 2 else math.nan


def _elementary_family(name, fn, ld_rot, mp_rot, scipy_axis):
    return Family(
        name,
        fn,
        lambda rng, n: {"a": sample_scalar_angles(rng, n)},
        lambda p: ((p["a"],), {"a": p["a"]}),
        {"matrix": (lambda ctx, o: _abs_err(o[0], ld_rot(_ld(ctx["a"]))), lambda a, p, o: err_eps(o[0], mp_rot(mp.mpf(float(p["a"])))))},
        scipy=lambda args: (_scipy().from_euler(scipy_axis, args[0][:, None]).as_matrix(),),
        domain="+-(angles as for exp_map), near +-pi/2, uniform in [-2 pi, 2 pi], up to 1e6 rad",
    )


def _scipy():
    from scipy.spatial.transform import Rotation  # a reference only; never imported by the package

    return Rotation


def _quiet(f):
    """scipy warns at gimbal lock; the warning is not an error here."""

    def run(args):
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return f(args)

    return run


def families() -> list[Family]:
    """One :class:`Family` per public function (``vee`` and ``is_rotation`` are not conversions) and
    per Rotation operation that runs a kernel of its own (:func:`rotation_families`)."""
    from . import accuracy_calculus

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
    ]
    return out + es[2:] + accuracy_calculus.families() + rotation_families()


# -- Euler sequences (all 24), Rotation-object operations, the calculus kernels ------------------
#: The 24 sequences of :func:`rotations.euler_to_matrix` and friends; the search's parameter
#: ``seq`` is an index into this tuple (a float, so that the refinement can perturb it harmlessly:
#: it is rounded back).  Index 0 is the default ``'xyz'``.
EULER_SEQS = conventions.DEFAULT_FIRST
_AXIS = conventions.AXIS_INDEX


def _seq_index(params):
    """The sequence index of every row (a missing ``seq``, as in the first regression entries: 'xyz')."""
    s = params.get("seq")
    n = params["angles"].shape[0] if "angles" in params else params["q"].shape[0]
    return np.zeros(n, dtype=int) if s is None else np.rint(np.asarray(s, dtype=float)).astype(int)


def _parity(i, j, k):
    return 1 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


_is_proper = conventions.is_proper


def _extrinsic(seq):
    """(extrinsic axes (i, j, k), reversed?) — intrinsic 'IJK' with (a, b, c) is extrinsic 'kji' with (c, b, a)."""
    ax = tuple(_AXIS[c.lower()] for c in seq)
    return (ax[::-1], True) if seq.isupper() else (ax, False)


def mp_euler_seq(seq, ang):
    """The exact matrix of Euler angles: extrinsic 'ijk' is R_k(c) R_j(b) R_i(a), intrinsic 'IJK' is
    R_I(a) R_J(b) R_K(c) (rotations about fixed vs moving axes, scipy's definition)."""
    el = (mp_rx, mp_ry, mp_rz)
    m = [el[_AXIS[c.lower()]](a) for c, a in zip(seq, ang)]
    return m[0] * m[1] * m[2] if seq.isupper() else m[2] * m[1] * m[0]


def mp_euler_seq_quat(seq, ang):
    """The same product of elementary quaternions (cos a/2, sin a/2 e_axis), sign chosen w >= 0."""
    el = []
    for c, a in zip(seq, ang):
        e = [mp.cos(a / 2), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
        e[1 + _AXIS[c.lower()]] = mp.sin(a / 2)
        el.append(e)
    q = mp_qmul(mp_qmul(el[0], el[1]), el[2]) if seq.isupper() else mp_qmul(mp_qmul(el[2], el[1]), el[0])
    return _mp_neg(q) if q[0] < 0 else q


def _extract(R, seq, atan2, hypot):
    """Euler angles of a rotation matrix (any R[i][j] indexable), from column i and row k (Tait-Bryan)
    or row i (proper) of R = R_k(g) R_j(b) R_i(a), p the parity of (i, j, k):
    Tait-Bryan: column i = (cos b cos g, p cos b sin g, -p sin b), row k = (-p sin b, p cos b sin a, cos b cos a)
    at (i, j, k); proper (i, j, i), k the third axis: column i = (cos b, sin b sin g, -p sin b cos g),
    row i = (cos b, sin b sin a, p sin b cos a)."""
    (i, j, k), rev = _extrinsic(seq)
    if i == k:
        k = 3 - i - j
        p = _parity(i, j, k)
        b = atan2(hypot(R[j][i], R[k][i]), R[i][i])
        g = atan2(R[j][i], -p * R[k][i])
        a = atan2(R[i][j], p * R[i][k])
    else:
        p = _parity(i, j, k)
        b = atan2(-p * R[k][i], hypot(R[i][i], R[j][i]))
        g = atan2(p * R[j][i], R[i][i])
        a = atan2(p * R[k][j], R[k][k])
    return [g, b, a] if rev else [a, b, g]


def mp_euler_angles(seq, R):
    """The exact Euler angles (Tait-Bryan beta in [-pi/2, pi/2], proper in [0, pi]) of an exact R."""
    rows = [[R[r, c] for c in range(3)] for r in range(3)]
    return _extract(rows, seq, mp.atan2, lambda x, y: mp.sqrt(x * x + y * y))


def _ld_rot_axis(k, a):
    return (_ld_rx, _ld_ry, _ld_rz)[k](a)


def _ld_euler_seq1(seq, ang):
    ang = _ld(ang)
    m = [_ld_rot_axis(_AXIS[c.lower()], ang[:, n]) for n, c in enumerate(seq)]
    return m[0] @ m[1] @ m[2] if seq.isupper() else m[2] @ m[1] @ m[0]


def _ld_euler_seq_quat1(seq, ang):
    ang = _ld(ang)
    el = []
    for n, c in enumerate(seq):
        e = np.zeros((ang.shape[0], 4), dtype=LD)
        e[:, 0] = np.cos(ang[:, n] / 2)
        e[:, 1 + _AXIS[c.lower()]] = np.sin(ang[:, n] / 2)
        el.append(e)
    q = _ld_qmul(_ld_qmul(el[0], el[1]), el[2]) if seq.isupper() else _ld_qmul(_ld_qmul(el[2], el[1]), el[0])
    return np.where(q[:, :1] < 0, -q, q)


def _ld_euler_angles1(seq, R):
    rows = [[R[:, r, c] for c in range(3)] for r in range(3)]
    return np.stack(_extract(rows, seq, np.arctan2, lambda x, y: np.sqrt(x * x + y * y)), axis=-1)


def _by_seq(idx, f, *arrays, shape, dtype=LD):
    """``f(seq, *rows_of_that_seq)`` for every sequence present, assembled in row order."""
    out = np.empty((idx.shape[0],) + shape, dtype=dtype)
    for k in np.unique(idx):
        m = idx == k
        out[m] = f(EULER_SEQS[k], *(a[m] for a in arrays))
    return out


def _seq_fn(fn):
    """A public ``fn(x, seq)`` as a search function of (x, sequence index): one call per sequence on
    the batch path (rows of one sequence stacked), one call per row on the single path."""

    def run(x, idx):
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


def _scipy_seq(f):
    """scipy beside ours on mixed sequences: ``f(seq, x)`` per sequence present."""

    def run(args):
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


@_no_fp_events
def sample_euler_seq(rng, n, *, xyz_share=0.25):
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


def _seq_args(p):
    return (p["angles"], _seq_index(p))


def _e2m_ld(ctx, outs):
    return _abs_err(outs[0], _by_seq(ctx["idx"], _ld_euler_seq1, ctx["angles"], shape=(3, 3)))


def _e2m_mp(args, p, outs):
    return err_eps(outs[0], mp_euler_seq(EULER_SEQS[int(args[1])], _mpv(p["angles"])))


def _e2q_ld(ctx, outs):
    ref = _by_seq(ctx["idx"], _ld_euler_seq_quat1, ctx["angles"], shape=(4,))
    e = _abs_err(outs[0], ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)  # w ~ 0: q and -q are both canonical up to rounding
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _e2q_mp(args, p, outs):
    q = mp_euler_seq_quat(EULER_SEQS[int(args[1])], _mpv(p["angles"]))
    return _mp_err(outs[0], [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q])


def _recomp_seq_ld(ctx, outs):
    """The exact matrix of the returned angles against the exact rotation ``ctx["R"]``."""
    back = _by_seq(ctx["idx"], _ld_euler_seq1, outs[0], shape=(3, 3))
    return (np.abs(back.reshape(-1, 9) - ctx["R"].reshape(-1, 9)).max(axis=1) / LD(EPS)).astype(np.float64)


def _inside_seq(idx, b):
    """beta strictly inside its range (no lock, no wrap-around): |b| < pi/2, or 0 < b < pi."""
    proper = np.array([_is_proper(EULER_SEQS[k]) for k in np.atleast_1d(idx)], dtype=bool)
    b = np.atleast_1d(b)
    return np.where(proper, (b > 0) & (b < math.pi), np.abs(b) < math.pi / 2)


def _m2e_build(params):
    idx = _seq_index(params)
    R = _by_seq(idx, _ld_euler_seq1, params["angles"], shape=(3, 3))
    return (R.astype(np.float64), idx), {"R": R, "angles": params["angles"], "idx": idx}


def _m2e_recomp_mp(args, p, outs):
    seq = EULER_SEQS[int(args[1])]
    R = mp_euler_seq(seq, _mpv(p["angles"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler_seq(seq, _mpv(outs[0]))), _flat(R))) / EPS)


def _m2e_angles_ld(ctx, outs):
    a = ctx["angles"]
    e = _angle_err(outs[0], _ld(a))
    return np.where(_inside_seq(ctx["idx"], a[:, 1]), e, np.nan)


def _m2e_angles_mp(args, p, outs):
    if not _inside_seq(int(args[1]), p["angles"][1])[0]:
        return math.nan
    return angle_err_eps(outs[0], _mpv(p["angles"]))


def _m2e_exact(p):
    k = int(round(float(p.get("seq", 0.0))))
    return (_round(mp_euler_seq(EULER_SEQS[k], _mpv(p["angles"]))), k)


@_no_fp_events
def _q2e_sample(rng, n):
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


def _q2e_build(params):
    idx = _seq_index(params)
    return (params["q"], idx), {"q": params["q"], "idx": idx, "R": _ld_quat_matrix(params["q"])}


#: The angle error is reported where it is well conditioned: beta at least pi/6 from the lock
#: (Tait-Bryan |beta| <= pi/3, proper pi/6 <= beta <= 5 pi/6); elsewhere (up to and at the lock,
#: where the other two angles are ill-determined) the recomposition error measures the output.
LOCK_MARGIN = math.pi / 6


def _well_conditioned(idx, b):
    proper = np.array([_is_proper(EULER_SEQS[k]) for k in np.atleast_1d(idx)], dtype=bool)
    b = np.atleast_1d(np.asarray(b, dtype=float))
    return np.where(proper, np.abs(b - math.pi / 2) <= math.pi / 2 - LOCK_MARGIN, np.abs(b) <= math.pi / 2 - LOCK_MARGIN)


def _q2e_angles_ld(ctx, outs):
    ref = _by_seq(ctx["idx"], _ld_euler_angles1, ctx["R"], shape=(3,))
    e = _angle_err(outs[0], ref)
    return np.where(_well_conditioned(ctx["idx"], ref[:, 1].astype(np.float64)), e, np.nan)


def _q2e_recomp_mp(args, p, outs):
    seq = EULER_SEQS[int(args[1])]
    R = mp_quat_matrix(_mpv(p["q"]))
    return float(max(abs(a - b) for a, b in zip(_flat(mp_euler_seq(seq, _mpv(outs[0]))), _flat(R))) / EPS)


def _q2e_angles_mp(args, p, outs):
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


# -- Rotation-object operations that run their own generated kernels (rotations.derivations.ops) -
def _rot_new(q):
    """A Rotation holding exactly the float64 quaternions ``q`` (no renormalisation), as the object
    itself stores them after ``from_quat``: the operation's kernel then sees the sampled input."""
    from rotations.rotation import _new

    return _new(np.array(q, dtype=np.float64))


@_no_fp_events
def sample_unit_quats(rng, n, q=None):
    """What a Rotation stores: ``from_quat`` of sampled quaternions (unit, w >= 0, w -> 0 included)."""
    return np.asarray(Rotation.from_quat(sample_quats(rng, n) if q is None else q).as_quat())


def _stored(params, keys=("q",)):
    """The refinement's perturbed quaternions made what a Rotation stores again (``from_quat``)."""
    return dict(params, **{k: sample_unit_quats.__wrapped__(None, 0, q=params[k]) for k in keys})


def _mp_unit(q):
    n = mp.sqrt(sum(x * x for x in q))
    return [x / n for x in q]


def _mp_canon_refs(q):
    """[q] with w >= 0, and -q too where |q_w| <= 64 eps (the sign is decided by a rounded w)."""
    q = _mp_neg(q) if q[0] < 0 else q
    return [q, _mp_neg(q)] if abs(q[0]) <= TOL_PI else [q]


def _ld_canon_err(out, ref):
    ref = np.where(ref[:, :1] < 0, -ref, ref)
    e = _abs_err(out, ref)
    alt = np.abs(ref[:, 0]) <= LD(TOL_PI)
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(out[alt], -ref[alt]))
    return e


def _ld_unit(q):
    q = _ld(q)
    return q / _ld_norm(q)[:, None]


def _compose_ld(ctx, outs):
    return _ld_canon_err(outs[0], _ld_unit(_ld_qmul(_ld(ctx["p"]), _ld(ctx["q"]))))


def _compose_mp(args, p, outs):
    return _mp_err(outs[0], _mp_canon_refs(_mp_unit(mp_qmul(_mpv(p["p"]), _mpv(p["q"])))))


@_no_fp_events
def _vectors(rng, n):
    """Directions as for the axes, times 10**U(-300, 299) for half of them (the API takes |v_i| < 1e300)."""
    v = sample_axes(rng, n)
    m = np.where(rng.random(n) < 0.5, 1.0, _p10(rng.uniform(-300, 299, n)))
    return v * m[:, None] * np.where(rng.random(n) < 0.3, rng.uniform(0.1, 10, n), 1.0)[:, None]


def _apply_ref_ld(q, v, inverse):
    M = _ld_quat_matrix(q)
    if inverse:
        M = np.swapaxes(M, -1, -2)
    return (M @ _ld(v)[:, :, None])[:, :, 0]


def _apply_ld(inverse):
    def f(ctx, outs):
        v = ctx["v"]
        ref = _apply_ref_ld(ctx["q"], v, inverse)
        s = _ld_norm(_ld(v) / np.abs(v).max(axis=1, keepdims=True)) * np.abs(_ld(v)).max(axis=1)
        return (np.abs(_ld(outs[0]) - ref).max(axis=1) / s / LD(EPS)).astype(np.float64)

    return f


def _apply_mp(inverse):
    def f(args, p, outs):
        M = mp_quat_matrix(_mpv(p["q"]))
        if inverse:
            M = M.T
        v = _mpv(p["v"])
        ref = M * mp.matrix(v)
        s = mp.sqrt(sum(x * x for x in v))
        return float(max(abs(a - ref[i]) for i, a in enumerate(_mpv(outs[0]))) / s / EPS)

    return f


def _apply_fn(inverse):
    def run(q, v):
        return _rot_new(q).apply(v, inverse=inverse)

    return run


@_no_fp_events
def _slerp_sample(rng, n):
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


def _slerp_fn(p, q, t):
    """Slerp between the keys p (time 0) and q (time 1) at ``t``: the public object for one input;
    for a batch, the generated kernel exactly as ``Slerp.__call__`` runs it on the rows' key pairs
    (one Slerp object holds one chain of keys, so a batch of independent pairs has no public call)."""
    from . import rotation as _r

    if np.ndim(t) == 0:
        return Slerp([0.0, 1.0], _rot_new(np.stack([p, q])))(float(t)).as_quat()
    return _r._call(_r._ops.quat_slerp, [np.asarray(p), np.asarray(q), np.asarray(t, dtype=np.float64)], (len(t),), (4,))


def _ld_slerp(p, q, t, other_arc=False):
    """80-bit :func:`mp_slerp`; ``other_arc``: along -d instead (the longer arc)."""
    p, q, t = _ld_unit(p), _ld_unit(q), _ld(t)
    d = _ld_qmul(p * np.array([1, -1, -1, -1], dtype=LD), q)
    flip = (d[:, 0] < 0) != other_arc
    d[flip] = -d[flip]
    s = _ld_norm(d[:, 1:])
    phi = np.arctan2(s, d[:, 0])
    safe = np.where(s > 0, s, LD(1))
    e = np.concatenate([np.cos(t * phi)[:, None], (np.where(s > 0, np.sin(t * phi) / safe, LD(0)))[:, None] * d[:, 1:]], axis=1)
    return _ld_qmul(p, e), np.abs(d[:, 0]) <= LD(TOL_PI)


def _slerp_ld(ctx, outs):
    ref, amb = _ld_slerp(ctx["p"], ctx["q"], ctx["t"])
    e = _ld_canon_err(outs[0], ref)
    if amb.any():  # (p* q)_w ~ 0: both arcs are (up to rounding) the shorter one
        ref2, _ = _ld_slerp(ctx["p"][amb], ctx["q"][amb], ctx["t"][amb], other_arc=True)
        e[amb] = np.minimum(e[amb], _ld_canon_err(outs[0][amb], ref2))
    return e


def mp_slerp(p, q, t, other_arc=False):
    """p exp(t log(p* q)) for the unit p, q of the keys, on the shorter arc (d = +-p* q with d_w >= 0;
    ``other_arc``: d_w <= 0): log d = (0, phi u), phi = atan2(|d_v|, d_w), u = d_v/|d_v|;
    exp(t log d) = (cos t phi, sin t phi u).  Also: whether |d_w| <= 64 eps (both arcs accepted)."""
    p, q = _mp_unit(p), _mp_unit(q)
    d = mp_qmul([p[0], -p[1], -p[2], -p[3]], q)
    if (d[0] < 0) != other_arc:
        d = _mp_neg(d)
    s = mp.sqrt(d[1] ** 2 + d[2] ** 2 + d[3] ** 2)
    phi = mp.atan2(s, d[0])
    e = [mp.cos(t * phi)] + ([mp.sin(t * phi) * x / s for x in d[1:]] if s != 0 else [mp.mpf(0)] * 3)
    return mp_qmul(p, e), abs(d[0]) <= TOL_PI


def _slerp_mp(args, prm, outs):
    p, q, t = _mpv(prm["p"]), _mpv(prm["q"]), mp.mpf(float(prm["t"]))
    r, amb = mp_slerp(p, q, t)
    refs = _mp_canon_refs(r)
    if amb:
        refs += _mp_canon_refs(mp_slerp(p, q, t, other_arc=True)[0])
    return _mp_err(outs[0], refs)


def _scipy_slerp(args):
    """scipy's Slerp formula, on scipy's own operations: p * from_rotvec(t * (p^-1 q).as_rotvec())."""
    R = _scipy()
    p, q, t = (R.from_quat(_pow2_scaled(args[0]), scalar_first=True), R.from_quat(_pow2_scaled(args[1]), scalar_first=True), args[2])
    return ((p * R.from_rotvec((p.inv() * q).as_rotvec() * t[:, None])).as_quat(canonical=True, scalar_first=True),)


def _magnitude_ld(ctx, outs):
    q = _ld(ctx["q"])
    return _abs_err(outs[0][:, None], (2 * np.arctan2(_ld_norm(q[:, 1:]), np.abs(q[:, 0])))[:, None])


def _magnitude_mp(args, p, outs):
    q = _mpv(p["q"])
    return err_eps([outs[0]], [2 * mp.atan2(mp.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2), abs(q[0]))])


def _from_quat_ld(ctx, outs):
    q = _ld(ctx["q"])
    q = q / np.abs(q).max(axis=1, keepdims=True)
    ref = q / _ld_norm(q)[:, None]
    ref = np.where(ref[:, :1] < 0, -ref, ref)
    e = _abs_err(outs[0], ref)
    alt = ctx["q"][:, 0] == 0
    if alt.any():
        e[alt] = np.minimum(e[alt], _abs_err(outs[0][alt], -ref[alt]))
    return e


def _from_quat_mp(args, p, outs):
    q = _mp_unit(_mp_scaled(_mpv(p["q"])))
    q = _mp_neg(q) if q[0] < 0 else q
    return _mp_err(outs[0], [q, _mp_neg(q)] if q[0] == 0 else [q])


def rotation_families() -> list[Family]:
    """The Rotation object's own kernels: composition, apply (and its inverse), Slerp, magnitude,
    from_quat's normalisation.  Inputs are the unit quaternions the object stores, taken as exact;
    the references are for the rotation ``q/|q|`` of those float64 values."""
    R = _scipy

    def sq(a):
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


def _quats_of_magnitude(rng, n, lo=-60, hi=60):
    """Sampled quaternions with the largest component scaled to 10**U(lo, hi), so that no product
    underflows (the error is relative to |p||q|)."""
    return _pow2_scaled(sample_quats(rng, n)) * sample_magnitudes(rng, n, lo, hi)[:, None]


def _scipy_qmul(p, q):
    R = _scipy()
    return (R.from_quat(_pow2_scaled(p), scalar_first=True) * R.from_quat(_pow2_scaled(q), scalar_first=True)).as_quat(scalar_first=True)


def _pow2_scaled(q):
    """``q`` times the power of two that brings its largest component into [0.5, 1): exact, and it
    spares scipy the norm's overflow and underflow (it rejects such quaternions as zero)."""
    _, e = np.frexp(np.abs(q).max(axis=-1, keepdims=True))
    return np.ldexp(q, -e)


#: scipy's error on a family uses ours unless the outputs differ in kind (here: quat_multiply).
_SCIPY_QUANTITY = {"quat_multiply": {"quat": (_qmul_scipy_ld, _qmul_scipy_mp)}}


def _ours(fn, args, path):
    """Outputs of ``fn`` as a tuple of arrays, on the batch path or one call per row."""
    if path == "batch":
        r = fn(*args)
        return r if isinstance(r, tuple) else (r,)
    rows = [fn(*(a[i] for a in args)) for i in range(args[0].shape[0])]
    rows = [r if isinstance(r, tuple) else (r,) for r in rows]
    return tuple(np.array([r[k] for r in rows]) for k in range(len(rows[0])))


def _take(params, idx):
    return {k: v[idx] for k, v in params.items()}


def _concat(chunks):
    return {k: np.concatenate([c[k] for c in chunks]) for k in chunks[0]}


def _perturb(rng, params, m):
    """``m`` copies of one parameter row, each component moved by up to 8 ulps (or kept); an Euler
    sequence index (``seq``) is kept."""
    out = {}
    for k, v in params.items():
        v = np.repeat(v[None], m, axis=0)
        if k == "seq":
            out[k] = v
            continue
        steps = rng.integers(-8, 9, v.shape) * (rng.random(v.shape) < 0.7)
        out[k] = v + steps * np.spacing(v)
    return out


@dataclass
class Found:
    """The search's result for one (function, quantity, path)."""

    function: str
    quantity: str
    path: str
    tried: int
    worst: float  # confirmed in mpmath
    input: list
    scipy_worst: float = math.nan
    scipy_input: list = field(default_factory=list)
    #: all screened errors of the random sample (for histograms), ours and scipy's
    errors: np.ndarray | None = None
    scipy_errors: np.ndarray | None = None


def _row(params, i):
    return {k: v[i] for k, v in params.items()}


def _worst_first(err, k):
    """Indices of the ``k`` largest errors, ties in input order.

    A stable sort, because NumPy's default quicksort dispatches to CPU-specific SIMD sorts
    (AVX2, AVX-512) that order ties differently, and the search must name the same worst input
    on every machine (chapter 9 prints it under nbval).
    """
    return np.argsort(-np.asarray(err), kind="stable")[:k]


class _Top:
    """The ``k`` worst parameter rows seen so far."""

    def __init__(self, k):
        self.k, self.err, self.params = k, np.empty(0), None

    def add(self, err, params):
        err = np.where(np.isnan(err), -1.0, err)
        keep = _worst_first(err, self.k)
        cand = _take(params, keep)
        if self.params is None:
            self.err, self.params = err[keep], cand
        else:
            self.err = np.concatenate([self.err, err[keep]])
            self.params = _concat([self.params, cand])
            order = _worst_first(self.err, self.k)
            self.err, self.params = self.err[order], _take(self.params, order)


def _screen(fam, qfun, params, path, scipy=False):
    args, ctx = fam.build(params)
    if scipy:
        outs = fam.scipy(args)
    else:
        with np.errstate(all="ignore"):
            outs = _ours(fam.fn, args, path)
    with np.errstate(all="ignore"):
        return qfun(ctx, outs), outs


def _check_ranges(fam, args, outs):
    """Range guarantees, exact in float64: the count of violating rows (|w| > pi, angle outside
    [0, pi], q_w < 0).  A norm is checked in 80 bits with a margin and, near pi, in mpmath."""
    name = fam.function
    if name in ("log_map", "quat_to_rotvec"):
        n = _ld_norm(_ld(outs[0]))
        sus = np.flatnonzero(n > PI_LD - LD(1e-14))
        bad = 0
        for i in sus:
            if mp.sqrt(sum(mp.mpf(float(x)) ** 2 for x in outs[0][i])) > mp.pi:
                bad += 1
        return bad
    if name == "matrix_to_axis_angle":
        a = outs[1]
        return int(np.count_nonzero(~((a >= 0) & (a <= math.pi))))  # math.pi < pi: exact
    if name == "matrix_to_quat":
        return int(np.count_nonzero(~(outs[0][:, 0] >= 0)))
    return 0


def search_family(fam: Family, n: int, seed: int, *, paths=("batch", "single"), with_scipy=True, keep_errors=False, log=None,
                  single_n=None):
    """Search one function: ``n`` sampled inputs (both paths), refinement, mpmath confirmation.
    ``single_n``: sample only the first ``single_n`` inputs on the single-input path too (one Python
    call per input is most of the search's time; the batch path takes all ``n``).

    Returns ``(list of Found, range violations)``.
    """
    rng = np.random.default_rng([seed, zlib_crc(fam.function)])
    quantities = dict(fam.quantities)
    sq = _SCIPY_QUANTITY.get(fam.function, quantities)
    tops = {(q, p): _Top(N_REFINE) for q in quantities for p in paths}
    stops = {q: _Top(N_REFINE) for q in sq} if (with_scipy and fam.scipy) else {}
    tried = {(q, p): 0 for q in quantities for p in paths}
    errs = {k: [] for k in tops}
    serrs = {q: [] for q in stops}
    violations = 0
    done = 0
    while done < n:
        m = min(CHUNK, n - done)
        params = fam.sample(rng, m)
        args, ctx = fam.build(params)
        batch_outs = None
        for p in paths:
            if p == "single" and single_n is not None and done >= single_n:
                continue
            with np.errstate(all="ignore"):
                outs = _ours(fam.fn, args, p)
            violations += _check_ranges(fam, args, outs)
            if p == "single" and batch_outs is not None and all(
                np.array_equal(a, b, equal_nan=True) for a, b in zip(outs, batch_outs)
            ):
                same = True
            else:
                same = False
            for q, (fld, _) in quantities.items():
                if same:
                    e = errs[(q, "batch")][-1]
                else:
                    with np.errstate(all="ignore"):
                        e = fld(ctx, outs)
                tops[(q, p)].add(e, params)
                tried[(q, p)] += m
                errs[(q, p)].append(e)
            batch_outs = outs if p == "batch" else batch_outs
        for q, stop in stops.items():
            with np.errstate(all="ignore"):
                souts = fam.scipy(args)
                e = sq[q][0](ctx, souts)
            stops[q].add(e, params)
            serrs[q].append(e)
        done += m
    # refinement around the worst rows (scipy's too: its worst gets the same chance)
    for (q, p), top in tops.items():
        tried[(q, p)] += _refine(fam, quantities[q][0], top, p, rng)
    for q, top in stops.items():
        _refine(fam, sq[q][0], top, "scipy", rng)
    # every path's candidates are confirmed on every path (the paths should agree bit for bit)
    pooled = {}
    for (q, p), top in tops.items():
        pooled.setdefault(q, _Top(N_CONFIRM * len(paths)))
        order = _worst_first(top.err, N_CONFIRM)
        pooled[q].add(top.err[order], _take(top.params, order))
    found = []
    for (q, p), top in tops.items():
        worst, inp = _confirm(fam, q, quantities[q][1], pooled[q], p, k=N_CONFIRM * len(paths))
        f = Found(fam.function, q, p, tried[(q, p)], worst, inp)
        if keep_errors:
            f.errors = np.concatenate(errs[(q, p)])
        if q in stops:
            f.scipy_worst, f.scipy_input = _confirm(fam, q, sq[q][1], stops[q], "scipy")
            if keep_errors:
                f.scipy_errors = np.concatenate(serrs[q])
        found.append(f)
        if log:
            log(f)
    return found, violations


def _refine(fam, fld, top, path, rng) -> int:
    """Perturb each candidate by a few ulps, keep what is worse; returns the number of inputs tried."""
    tried = 0
    for i in range(len(top.err)):
        best_e, best = top.err[i], _row(top.params, i)
        for _ in range(REFINE_ROUNDS):
            cand = _perturb(rng, best, REFINE_TRIES)
            if fam.project:
                cand = fam.project(cand)
            e, _o = _screen(fam, fld, cand, path, scipy=path == "scipy")
            tried += REFINE_TRIES
            e = np.where(np.isnan(e), -1.0, e)
            j = int(np.argmax(e))
            if e[j] > best_e:
                best_e, best = e[j], _row(cand, j)
        top.err[i] = best_e
        for k in top.params:
            top.params[k][i] = best[k]
    return tried


def zlib_crc(s: str) -> int:
    import zlib

    return zlib.crc32(s.encode())


def _confirm(fam, q, fmp, top, path, k=N_CONFIRM):
    """mpmath error of the top screened candidates (inputs rebuilt exactly); the worst, and its input."""
    order = _worst_first(top.err, k)
    worst, worst_in = -1.0, []
    for i in order:
        prm = _row(top.params, i)
        args1 = exact_args(fam, prm)
        e = evaluate(fam, q, prm, args1, path, fmp)
        if e > worst:
            worst, worst_in = e, {k: np.asarray(v).tolist() for k, v in prm.items()}
    return worst, worst_in


def exact_args(fam, prm):
    """The float64 arguments of one parameter row (inverse functions: rounded from 50 digits)."""
    if fam.exact_inputs:
        return tuple(np.asarray(a, dtype=np.float64) for a in fam.exact_inputs(prm))
    return tuple(np.asarray(a[0], dtype=np.float64) for a in fam.build({k: np.asarray(v)[None] for k, v in prm.items()})[0])


def evaluate(fam, q, prm, args1, path, fmp=None):
    """The 50-digit error of one input on ``path`` ("batch", "single" or "scipy")."""
    fmp = fmp or fam.quantities[q][1]
    with np.errstate(all="ignore"):
        if path == "single":
            r = fam.fn(*args1)
            outs = r if isinstance(r, tuple) else (r,)
        else:
            stacked = tuple(np.asarray(a)[None] for a in args1)
            r = fam.scipy(stacked) if path == "scipy" else fam.fn(*stacked)
            r = r if isinstance(r, tuple) else (r,)
            outs = tuple(np.asarray(x)[0] for x in r)
    e = fmp(args1, prm, outs)
    return -1.0 if e is None or (isinstance(e, float) and math.isnan(e)) else float(e)


def search(n: int, seed: int, *, names=None, paths=("batch", "single"), with_scipy=True, keep_errors=False, log=None, single_n=None):
    """Run :func:`search_family` for every family (or those in ``names``)."""
    screening_precision()
    results, violations = [], {}
    for fam in families():
        if names and fam.function not in names:
            continue
        f, v = search_family(fam, n, seed, paths=paths, with_scipy=with_scipy, keep_errors=keep_errors, log=log, single_n=single_n)
        results += f
        violations[fam.function] = v
    return results, violations


def format_found(found) -> str:
    head = ("function", "quantity", "path", "tried", "worst [eps]", "scipy worst", "worst input")
    body = []
    for f in found:
        sp_ = "-" if math.isnan(f.scipy_worst) else f"{f.scipy_worst:.2f}"
        inp = describe_input(f.input)
        body.append((f.function, f.quantity, f.path, str(f.tried), f"{f.worst:.2f}", sp_, inp))
    widths = [max(len(r[i]) for r in [head, *body]) for i in range(6)]
    lines = ["  ".join(h.ljust(w) if i not in (3, 4, 5) else h.rjust(w) for i, (h, w) in enumerate(zip(head, widths))) + "  " + head[6]]
    for r in body:
        lines.append("  ".join(c.ljust(w) if i not in (3, 4, 5) else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))) + "  " + r[6])
    return "\n".join(lines)


#: The regression file: every worst input the search ever confirmed (``--record``).
WORST_CASES = str(__import__("pathlib").Path(__file__).resolve().parent.parent / "tests" / "data" / "worst_cases.json")


def record(found, path=WORST_CASES) -> int:
    """Merge the confirmed worst inputs (ours and scipy's) into ``path``; returns its size."""
    import json
    from pathlib import Path

    p = Path(path)
    cases = json.loads(p.read_text())["cases"] if p.exists() else []
    seen = {(c["function"], c["quantity"], json.dumps(c["params"], sort_keys=True)) for c in cases}
    for f in found:
        for inp, err, who in ((f.input, f.worst, f.path), (f.scipy_input, f.scipy_worst, "scipy")):
            key = (f.function, f.quantity, json.dumps(inp, sort_keys=True))
            if inp and key not in seen:
                seen.add(key)
                cases.append({"function": f.function, "quantity": f.quantity, "params": inp, "found_eps": round(err, 3), "found_on": who})
    cases.sort(key=lambda c: (c["function"], c["quantity"], -c["found_eps"]))
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps({"about": "worst inputs found by python -m rotations.accuracy --search; "
                             "params are the float64 parameters of rotations.accuracy.families()", "cases": cases}, indent=1) + "\n")
    return len(cases)


def recheck(path=WORST_CASES):
    """(case, error on the batch path, error on the single path) for every regression input, in mpmath."""
    import json
    from pathlib import Path

    fams = {f.function: f for f in families()}
    out = []
    for c in json.loads(Path(path).read_text())["cases"]:
        fam = fams[c["function"]]
        prm = {k: np.asarray(v, dtype=np.float64) for k, v in c["params"].items()}
        args1 = exact_args(fam, prm)
        out.append((c, evaluate(fam, c["quantity"], prm, args1, "batch"), evaluate(fam, c["quantity"], prm, args1, "single")))
    return out


def describe_input(params) -> str:
    """``k=value; ...`` of one parameter row, an Euler sequence index shown as its sequence."""
    return "; ".join(f"{k}={EULER_SEQS[int(round(float(v)))]!r}" if k == "seq" else f"{k}={_short(v)}" for k, v in params.items())


def _short(v):
    return "[" + ", ".join(repr(float(x)) for x in np.ravel(v)) + "]" if np.ndim(v) else repr(float(v))


def _search_cli(args) -> int:
    import time

    t0 = time.perf_counter()
    print(f"search: N = {args.search} per function, seed {args.seed}; screening in {screening_precision()}; "
          f"top {N_CONFIRM} per function and path confirmed in mpmath ({mp.dps} digits)", flush=True)
    found, violations = search(args.search, args.seed, names=args.only, single_n=args.single,
                               log=lambda f: print(f"  {f.function} [{f.quantity}, {f.path}]: {f.worst:.2f} eps", flush=True))
    print()
    print(format_found(found))
    if args.record:
        n = record(found, args.record)
        print(f"\n{n} input(s) in {args.record}")
    bad = [f for f in found if f.worst > args.limit]
    worse = [f for f in found if not math.isnan(f.scipy_worst) and f.worst > f.scipy_worst]
    broken = {k: v for k, v in violations.items() if v}
    print(f"\nrange violations (|w| > pi, angle outside [0, pi], q_w < 0): {broken or 'none'}")
    for f in bad:
        print(f"FAIL {f.function} [{f.quantity}, {f.path}] {f.worst:.2f} eps > {args.limit:g}")
    for f in worse:
        print(f"FAIL {f.function} [{f.quantity}, {f.path}] {f.worst:.2f} eps > scipy's worst {f.scipy_worst:.2f} eps")
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 1 if (bad or worse or broken) else 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rotations.accuracy", description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=LIMIT_EPS, help="fail above this many eps (default %(default)s)")
    parser.add_argument("--search", type=int, metavar="N", help="adversarial search: N sampled inputs per function")
    parser.add_argument("--seed", type=int, default=0, help="seed of the search (default %(default)s)")
    parser.add_argument("--only", nargs="*", metavar="FUNCTION", help="search these functions only")
    parser.add_argument("--single", type=int, metavar="M", help="only the first M inputs (in chunks of 65536) also on the single-input path")
    parser.add_argument("--record", metavar="JSON", help="merge every confirmed worst input into this regression file")
    args = parser.parse_args(argv)
    if args.search:
        return _search_cli(args)
    ms = measure()
    print(format_table(table(ms)))
    bad = failures(ms, args.limit)
    if bad:
        print(f"\n{len(bad)} input(s) exceed {args.limit:g} eps:")
        for m, i, e in bad:
            c = m.cases[i]
            inputs = ", ".join(repr(np.asarray(a).tolist()) for a in c.args)
            print(f"  {m.function} [{m.quantity}, {m.path}] {e:.1f} eps at {c.label}: input {inputs}")
        return 1
    print(f"\nall errors <= {args.limit:g} eps (eps = 2**-52 = {EPS:.3e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
