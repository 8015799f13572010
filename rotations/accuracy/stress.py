"""The fixed stress set (angles at and near every singular point, many axes) and its measurement:
:func:`measure` runs every public function on both paths against the mpmath references."""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import functions as rot
from .. import portable
from .references import (
    EPS,
    _flat,
    _mpv,
    _round,
    angle_err_eps,
    err_eps,
    mp,
    mp_axis_angle,
    mp_distance,
    mp_euler,
    mp_exp,
    mp_hat,
    mp_log,
    mp_mrp_quat,
    mp_qmul,
    mp_quat_angle,
    mp_quat_matrix,
    mp_quat_mrp,
    mp_quat_rotvec,
    mp_rotvec_quat,
    mp_rx,
    mp_ry,
    mp_rz,
)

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
    args: tuple[Any, ...]
    theta: float = math.nan  # rotation angle, for plots (nan when not applicable)
    data: dict[str, Any] = field(default_factory=dict)


def axes() -> list[tuple[str, np.ndarray[Any, Any]]]:
    """(label, float64 unit axis): the coordinate axes, (1,1,1)/sqrt(3) and seeded random axes."""
    out = [("x", np.array([1.0, 0, 0])), ("y", np.array([0, 1.0, 0])), ("z", np.array([0, 0, 1.0]))]
    out.append(("(1,1,1)/sqrt3", np.full(3, 1 / math.sqrt(3))))
    rng = np.random.default_rng(SEED)
    for i in range(N_RANDOM_AXES):
        a = rng.normal(size=3)
        out.append((f"rand{i}", portable.normalize(a)))
    return out


def rotvec_cases() -> list[Case]:
    """w = theta * axis (rounded to float64) for every stress angle and axis."""
    cases = []
    for tl, t in THETAS:
        for al, a in axes():
            w = t * a
            cases.append(Case(f"theta={tl}, axis={al}", (w,), theta=t, data={"t_label": tl}))
    return cases


def euler_cases() -> list[Case]:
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


def random_quats(n: int = N_RANDOM, seed: int = SEED + 2, unit: bool = True) -> np.ndarray[Any, Any]:
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    if unit:
        q = portable.normalize(q)
    return q


# ---------------------------------------------------------------------------------------------
# measurement
# ---------------------------------------------------------------------------------------------
@dataclass
class Measurement:
    function: str
    quantity: str
    path: str
    errors: np.ndarray[Any, Any]
    cases: list[Case]

    @property
    def worst(self) -> int:
        return int(np.argmax(self.errors))

    @property
    def max_error(self) -> float:
        return float(self.errors.max())

    @property
    def thetas(self) -> np.ndarray[Any, Any]:
        return np.array([c.theta for c in self.cases])


#: ``f(case, outputs) -> error in eps``, or None where the case is not measured.
Quantity = Callable[[Case, tuple[Any, ...]], float | None]


def _outputs(fn: Callable[..., Any], cases: Sequence[Case], path: str) -> list[tuple[Any, ...]]:
    """Per-case tuples of float64 outputs of ``fn`` on the batch or the single-input path."""
    if path == "single":
        res = [fn(*c.args) for c in cases]
        return [r if isinstance(r, tuple) else (r,) for r in res]
    nargs = len(cases[0].args)
    stacked = [np.stack([np.asarray(c.args[k], dtype=np.float64) for c in cases]) for k in range(nargs)]
    out = fn(*stacked)
    outs = out if isinstance(out, tuple) else (out,)
    return [tuple(r[i] for r in outs) for i in range(len(cases))]


def _measure(name: str, fn: Callable[..., Any], cases: Sequence[Case], quantities: dict[str, Quantity],
             paths: Sequence[str] = ("batch", "single")) -> list[Measurement]:
    """``quantities``: {quantity: f(case, outputs) -> error in eps or None (not measured)}."""
    found = []
    for path in paths:
        outs = _outputs(fn, cases, path)
        for q, f in quantities.items():
            pairs = [(c, f(c, o)) for c, o in zip(cases, outs)]
            pairs = [(c, e) for c, e in pairs if e is not None]
            found.append(Measurement(name, q, path, np.array([e for _, e in pairs]), [c for c, _ in pairs]))
    return found


def _is_pi(case: Case) -> bool:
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

    def log_err(c: Case, o: tuple[Any, ...]) -> float:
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
    def axis_err(c: Case, o: tuple[Any, ...]) -> float:
        e = err_eps(o[0], c.data["v"])
        if _is_pi(c):
            e = min(e, err_eps(o[0], [-x for x in c.data["v"]]))
        return e

    def angle_aa_err(c: Case, o: tuple[Any, ...]) -> float:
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
    def q_err(o: Any, ref: Any, pi: bool) -> float:
        e = err_eps(o, ref)
        return min(e, err_eps(o, [-x for x in ref])) if pi else e

    out += _measure("rotvec_to_quat", rot.rotvec_to_quat, rv, {"quat": lambda c, o: q_err(o[0], mp_rotvec_quat(c.data["w"]), _is_pi(c))})
    qin = [Case(c.label, (_round(mp_rotvec_quat(c.data["w"])),), c.theta, c.data) for c in rv]
    out += _measure("quat_to_rotvec", rot.quat_to_rotvec, qin, {"rotvec (from q(w))": log_err})
    rq = [Case(f"random q #{i}", (q,)) for i, q in enumerate(random_quats(unit=False))]
    out += _measure("quat_to_rotvec", rot.quat_to_rotvec, rq, {"rotvec (random q)": lambda c, o: err_eps(o[0], mp_quat_rotvec(_mpv(c.args[0])))})

    # quat_to_mrp: forward on the same quaternions; mrp_to_quat: forward on round(p(q(w))), the shadows
    # -p/|p|^2 of those, p within ulps of |p| = 1 (w ~ 0: both signs accepted), tiny and huge p.
    out += _measure("quat_to_mrp", rot.quat_to_mrp, qin + rq, {"mrp": lambda c, o: err_eps(o[0], mp_quat_mrp(_mpv(c.args[0])))})
    pm = [Case(f"p(q({c.label}))", (_round(mp_quat_mrp(_mpv(c.args[0]))),), c.theta) for c in qin]
    big = [c for c in pm if np.abs(c.args[0]).max() > 1e-140]  # their shadows lie below the 1e150 bound
    pm += [Case(f"shadow of {c.label}", (_round([-x / sum(y * y for y in _mpv(c.args[0])) for x in _mpv(c.args[0])]),)) for c in big]
    pm += [Case(f"|p| = 1 {k:+d} ulp ({lbl})", (a * (1 + k * 2.0**-53),)) for k in (-3, -1, 0, 1, 3) for lbl, a in axes()[:4]]
    pm += [Case(f"|p| = 1e{e} ({lbl})", (a * 10.0**e,)) for e in (-300, -160, -8, 8, 100, 149) for lbl, a in axes()[:4]]

    def mq_err(c: Case, o: tuple[Any, ...]) -> float:
        ref = mp_mrp_quat(_mpv(c.args[0]))
        e = err_eps(o[0], ref)
        return min(e, err_eps(o[0], [-x for x in ref])) if abs(ref[0]) <= 64 * 2.0**-52 else e

    out += _measure("mrp_to_quat", rot.mrp_to_quat, pm, {"quat": mq_err})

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

    # quat_angle_between: p = q(0.3, -1.2, 2.1) (and the identity), q = round(p q(w)) for the stress
    # set's w; reference: the exact angle of the float64 pair (mp_quat_angle).
    one = [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    qa = []
    for c in rv:
        for base, bl in ((mp_rotvec_quat(_mpv([0.3, -1.2, 2.1])), "p=q(0.3,-1.2,2.1)"), (one, "p=1")):
            qa.append(Case(f"{c.label}, {bl}", (_round(base), _round(mp_qmul(base, mp_rotvec_quat(c.data["w"])))), c.theta))
    out += _measure("quat_angle_between", rot.quat_angle_between, qa,
                    {"angle": lambda c, o: err_eps([o[0]], [mp_quat_angle(_mpv(c.args[0]), _mpv(c.args[1]))])})

    # rot_x, rot_y, rot_z: forward on +-theta and random angles.
    rng = np.random.default_rng(SEED + 4)
    el = [Case(f"a={s}{tl}", (np.float64(sg * t),), t) for tl, t in THETAS for s, sg in (("+", 1.0), ("-", -1.0))]
    el += [Case(f"a=random #{i}", (np.float64(a),)) for i, a in enumerate(rng.uniform(-math.pi, math.pi, N_RANDOM))]
    for name, fn, ref in (("rot_x", rot.rot_x, mp_rx), ("rot_y", rot.rot_y, mp_ry), ("rot_z", rot.rot_z, mp_rz)):
        def el_err(c: Case, o: tuple[Any, ...], ref: Callable[[Any], Any] = ref) -> float:
            return err_eps(o[0], ref(mp.mpf(float(c.args[0]))))

        out += _measure(name, fn, el, {"matrix": el_err})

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
def table(measurements: Sequence[Measurement] | None = None) -> list[tuple[str, str, str, float, str]]:
    """Rows ``(function, quantity, path, max error in eps, worst input label)``."""
    measurements = measure() if measurements is None else measurements
    rows = []
    for m in measurements:
        rows.append((m.function, m.quantity, m.path, m.max_error, m.cases[m.worst].label))
    return rows


def format_table(rows: Sequence[tuple[str, str, str, float, str]]) -> str:
    head = ("function", "quantity", "path", "max err [eps]", "worst input")
    body = [(f, q, p, f"{e:.1f}", w) for f, q, p, e, w in rows]
    widths = [max(len(r[i]) for r in [head, *body]) for i in range(5)]
    fmt = "  ".join(f"{{:{'>' if i == 3 else '<'}{w}}}" for i, w in enumerate(widths))
    lines = [fmt.format(*head), "  ".join("-" * w for w in widths)]
    lines += [fmt.format(*r) for r in body]
    return "\n".join(lines)


def failures(measurements: Sequence[Measurement], limit: float = LIMIT_EPS) -> list[tuple[Measurement, int, float]]:
    """(measurement, case index, error) for every input whose error exceeds ``limit``."""
    return [(m, i, float(e)) for m in measurements for i, e in enumerate(m.errors) if e > limit]
