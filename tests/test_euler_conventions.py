"""All 24 Euler conventions (12 axis sequences x extrinsic/intrinsic): the derivation's proofs,
accuracy against 50-digit mpmath references written here from the mathematics, agreement with
scipy, ranges, gimbal lock, and bad sequences.

``python tests/test_euler_conventions.py`` prints the accuracy table (worst forward, extraction,
recomposition at and near lock, per convention) beside scipy's ``from_euler``/``as_euler``.
"""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation as Scipy

import rotations as rot
from rotations.accuracy import _mpv as _mp
from rotations.accuracy import _round, mp_qmul
from rotations.accuracy import angle_err_eps as _angle_err
from rotations.accuracy import err_eps as _err
from rotations.derivations import euler, euler_seq

mp = mpmath.mp  # 50 digits, set by rotations.accuracy
EPS = 2.0**-52
LIMIT = 4.0
EXTRINSIC = euler_seq.SEQUENCES
CONVENTIONS = EXTRINSIC + tuple(s.upper() for s in EXTRINSIC)


# ---------------------------------------------------------------------------------------------
# mpmath references, from the definitions
# ---------------------------------------------------------------------------------------------
def mp_axis(axis: str, t):
    """Rotation by ``t`` about the coordinate axis ``axis``."""
    n = "xyz".index(axis.lower())
    c, s = mp.cos(t), mp.sin(t)
    M = mp.eye(3)
    p, q = [m for m in range(3) if m != n]
    M[p, p], M[p, q], M[q, p], M[q, q] = c, -s, s, c
    if n == 1:  # the y axis: (z, x) is the positively oriented plane
        M[p, q], M[q, p] = s, -s
    return M


def mp_matrix(seq: str, ang):
    """Extrinsic (lowercase): ``R_k(c) R_j(b) R_i(a)``, fixed axes, the first rotation on the right.
    Intrinsic (uppercase): ``R_i(a) R_j(b) R_k(c)``, each rotation about the axis already moved."""
    a, b, c = ang
    Ri, Rj, Rk = mp_axis(seq[0], a), mp_axis(seq[1], b), mp_axis(seq[2], c)
    return Rk * Rj * Ri if seq.islower() else Ri * Rj * Rk


def mp_quat(seq: str, ang):
    """The half-angle quaternions composed in the order of :func:`mp_matrix`, made ``w >= 0``."""
    qs = []
    for axis, t in zip(seq, ang):
        q = [mp.cos(t / 2), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
        q[1 + "xyz".index(axis.lower())] = mp.sin(t / 2)
        qs.append(q)
    q = mp_qmul(mp_qmul(qs[2], qs[1]), qs[0]) if seq.islower() else mp_qmul(mp_qmul(qs[0], qs[1]), qs[2])
    return [-x for x in q] if q[0] < 0 else q


def proper(seq: str) -> bool:
    return seq[0].lower() == seq[2].lower()


def middle_locks(seq: str):
    return (0.0, math.pi) if proper(seq) else (-math.pi / 2, math.pi / 2)


def cases(seq: str, n_ag: int = 4, seed: int = 0):
    """``(kind, angles)``: beta at lock, 1e-8 and 1e-4 from it (both locks), and random; alpha and
    gamma random in ``(-pi, pi)``; every beta inside the documented range."""
    rng = np.random.default_rng(seed + sum(map(ord, seq)))
    lo, hi = middle_locks(seq)
    betas = [("lock", lo), ("lock", hi), ("near", lo + 1e-8), ("near", hi - 1e-8), ("away", lo + 1e-4), ("away", hi - 1e-4)]
    betas += [("random", float(b)) for b in rng.uniform(lo + 0.01, hi - 0.01, 6)]
    out = []
    for kind, b in betas:
        for a, g in rng.uniform(-math.pi, math.pi, (n_ag, 2)):
            out.append((kind, np.array([a, b, g])))
    return out


def in_range(seq: str, ang: np.ndarray) -> bool:
    lo, hi = middle_locks(seq)
    a, b, g = ang
    return lo <= b <= hi and -math.pi <= a <= math.pi and -math.pi <= g <= math.pi


def _scipy_quat(q):
    return Scipy.from_quat([q[1], q[2], q[3], q[0]])


def measure(seq: str, n_ag: int = 4) -> dict[str, float]:
    """Worst errors (eps) of one convention, ours (both paths: the batch call and one call per
    input) and scipy's."""
    cs = cases(seq, n_ag)
    A = np.array([a for _, a in cs])
    refs = [mp_matrix(seq, _mp(a)) for a in A]
    qrefs = [mp_quat(seq, _mp(a)) for a in A]
    Rf = np.array([_round(R) for R in refs])
    Qf = np.array([[float(x) for x in q] for q in qrefs])
    worst: dict[str, float] = {}

    def keep(key, value):
        worst[key] = max(worst.get(key, 0.0), value)

    batches = {
        "fwd": rot.euler_to_matrix(A, seq),
        "ang": rot.matrix_to_euler(Rf, seq),
        "qfwd": rot.euler_to_quat(A, seq),
        "qang": rot.quat_to_euler(Qf, seq),
    }
    sc_fwd = Scipy.from_euler(seq, A).as_matrix()
    sc_ang = Scipy.from_matrix(Rf).as_euler(seq)
    for n, (kind, a) in enumerate(cs):
        singles = {
            "fwd": rot.euler_to_matrix(a, seq),
            "ang": rot.matrix_to_euler(Rf[n], seq),
            "qfwd": rot.euler_to_quat(a, seq),
            "qang": rot.quat_to_euler(Qf[n], seq),
        }
        for path in (batches, singles):
            keep("forward", _err(path["fwd"][n] if path is batches else path["fwd"], refs[n]))
            q = path["qfwd"][n] if path is batches else path["qfwd"]
            keep("quat forward", _err(q, qrefs[n]))
            for key, route in (("ang", "matrix route"), ("qang", "quat route")):
                out = path[key][n] if path is batches else path[key]
                assert in_range(seq, out), (seq, route, out)
                rec = float(max(abs(x - y) for x, y in zip(mp_matrix(seq, _mp(out)), refs[n])) / EPS)
                keep(f"{route} recomposition", rec)
                if kind in ("lock", "near"):
                    keep(f"{route} recomposition at/near lock", rec)
                if kind != "lock":
                    keep(f"{route} angles", _angle_err(out, _mp(a)))
                if kind == "random":
                    keep(f"{route} angles, beta random", _angle_err(out, _mp(a)))
        keep("scipy forward", _err(sc_fwd[n], refs[n]))
        rec = float(max(abs(x - y) for x, y in zip(mp_matrix(seq, _mp(sc_ang[n])), refs[n])) / EPS)
        keep("scipy recomposition at/near lock" if kind in ("lock", "near") else "scipy recomposition", rec)
        if kind != "lock":
            keep("scipy angles", _angle_err(sc_ang[n], _mp(a)))
        if kind == "random":
            keep("scipy angles, beta random", _angle_err(sc_ang[n], _mp(a)))
    return worst


@pytest.fixture(scope="module")
def measured():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's "Gimbal lock detected"
        return {seq: measure(seq, 2 if seq.isupper() else 3) for seq in CONVENTIONS}


# ---------------------------------------------------------------------------------------------
# the derivation
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("seq", EXTRINSIC)
def test_extraction_structure_follows_the_parity(seq):
    assert euler_seq.parity_rule(seq)


@pytest.mark.parametrize("seq", EXTRINSIC)
def test_intrinsic_is_reversed_extrinsic(seq):
    assert euler_seq.intrinsic_is_reversed_extrinsic(seq)


def test_proof_helper_can_fail():
    import sympy as sp

    a = euler.alpha
    assert euler_seq.trig_is_zero(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1)
    assert not euler_seq.trig_is_zero(sp.sin(a) ** 2 - sp.cos(a) ** 2)
    # intrinsic is not the extrinsic sequence read in the same order
    lhs = euler_seq.intrinsic_matrix("xyz")
    assert not all(euler_seq.trig_is_zero(e) for e in lhs - euler_seq.extrinsic_matrix("xyz"))


@pytest.mark.parametrize("seq", EXTRINSIC)
def test_quaternion_structure(seq):
    assert euler_seq.bv_structure_holds(seq)


@pytest.mark.parametrize("seq", EXTRINSIC)
def test_gimbal_lock_leaves_one_combination(seq):
    import sympy as sp

    a, g = euler.alpha, euler.gamma
    for lock in euler_seq.lock_angles(seq):
        M = euler_seq.gimbal_lock_matrix(seq, lock)
        # R depends on alpha and gamma only through alpha + s gamma: d/d alpha = s d/d gamma
        assert any(all(sp.simplify(sp.diff(e, a) - s * sp.diff(e, g)) == 0 for e in M) for s in (1, -1))


def test_general_derivation_reproduces_the_slides_kernels():
    import sympy as sp

    pairs = ((euler_seq.to_matrix("xyz"), euler.to_matrix_kernel()), (euler_seq.from_matrix("xyz"), euler.from_matrix_kernel()))
    for general, slides in pairs:
        for (_, _, got), (_, _, want) in zip(general.outputs, slides.outputs):
            assert all(sp.simplify(x - y) == 0 for x, y in zip(got, want))
        assert general.steps == slides.steps


# ---------------------------------------------------------------------------------------------
# accuracy, ranges, agreement with scipy
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("seq", CONVENTIONS)
def test_accuracy_within_4_eps(measured, seq):
    w = measured[seq]
    keys = ("forward", "quat forward", "matrix route angles", "matrix route recomposition", "matrix route recomposition at/near lock")
    for key in keys + ("quat route recomposition", "quat route recomposition at/near lock"):
        assert w[key] <= LIMIT, (seq, key, w[key])


def test_scipy_recomposes_badly_near_lock(measured):
    """The comparison the book shows: scipy's as_euler loses R near gimbal lock, ours does not."""
    assert max(w["scipy recomposition at/near lock"] for w in measured.values()) > 1e6
    assert max(w["matrix route recomposition at/near lock"] for w in measured.values()) <= LIMIT


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_matches_scipy_and_round_trips(seq, rng):
    lo, hi = middle_locks(seq)
    A = np.column_stack([rng.uniform(-math.pi, math.pi, 200), rng.uniform(lo, hi, 200), rng.uniform(-math.pi, math.pi, 200)])
    R = rot.euler_to_matrix(A, seq)
    assert np.abs(R - Scipy.from_euler(seq, A).as_matrix()).max() <= LIMIT * EPS
    q = rot.euler_to_quat(A, seq)
    qs = Scipy.from_euler(seq, A).as_quat()[:, [3, 0, 1, 2]]
    qs *= np.where(qs[:, :1] < 0, -1.0, 1.0)
    assert np.abs(q - qs).max() <= LIMIT * EPS
    back = rot.matrix_to_euler(R, seq)
    assert np.abs(rot.euler_to_matrix(back, seq) - R).max() <= LIMIT * EPS
    assert np.abs(((back - A) + math.pi) % (2 * math.pi) - math.pi).max() < 1e-9
    assert np.abs(rot.euler_to_matrix(rot.quat_to_euler(q, seq), seq) - R).max() <= LIMIT * EPS
    # degrees: the same angles, converted
    deg = rot.matrix_to_euler(R, seq, degrees=True)
    np.testing.assert_allclose(deg, np.degrees(back), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.euler_to_matrix(deg, seq, degrees=True), R, rtol=0, atol=1e-14)


def test_default_is_scipy_extrinsic_xyz(rng):
    A = rng.uniform(-3, 3, (50, 3))
    want = np.stack([rot.rot_z(g) @ rot.rot_y(b) @ rot.rot_x(a) for a, b, g in A])
    assert np.array_equal(rot.euler_to_matrix(A), rot.euler_to_matrix(A, "xyz"))
    assert np.abs(rot.euler_to_matrix(A) - want).max() <= 4 * EPS
    assert np.abs(rot.euler_to_matrix(A) - Scipy.from_euler("xyz", A).as_matrix()).max() <= 4 * EPS
    assert np.array_equal(rot.matrix_to_euler(want), rot.matrix_to_euler(want, "xyz"))


def _wrapped(x):
    """Angles moved into ``[-pi, pi)`` (differences compared modulo 2 pi)."""
    return (np.asarray(x) + math.pi) % (2 * math.pi) - math.pi


def _scipy_angles(R, seq):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "Gimbal lock detected": the case under test
        return Scipy.from_matrix(R).as_euler(seq)


def _locked_matrices(seq):
    """Exactly gimbal-locked rotations of ``seq`` (the in-plane pair exactly zero; float ``pi/2`` is
    not an exact lock): the middle rotation at each lock, rounded to its exact 0/+-1 entries, times a
    rotation about the axis of the first extrinsic rotation."""
    for b in middle_locks(seq):
        P = np.round(rot.euler_to_matrix([0.0, b, 0.0], seq))
        axis = seq[2] if seq.isupper() else seq[0]
        for t in (0.7, -2.5, 3.0, 0.0):
            yield b, P @ getattr(rot, f"rot_{axis.lower()}")(t)


def _extractions(R, seq):
    """Every route: the matrix kernel's batch and single paths, the quaternion kernel's."""
    q = rot.matrix_to_quat(R)
    return (rot.matrix_to_euler(R, seq), rot.matrix_to_euler(R[None], seq)[0], rot.quat_to_euler(q, seq), rot.quat_to_euler(q[None], seq)[0])


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_gimbal_lock_zeroes_the_third_angle_as_scipy(seq):
    """At exact lock only alpha +- gamma is determined: the third angle is 0 for all 24 sequences,
    scipy's choice, and the first is scipy's (which is then well-defined) — to a few eps."""
    for b, R in _locked_matrices(seq):
        theirs = _scipy_angles(R, seq)
        assert theirs[2] == 0.0
        for out in _extractions(R, seq):
            assert out[2] == 0.0, (seq, b, out)
            assert abs(out[1] - b) <= EPS, (seq, b, out)
            assert np.abs(_wrapped(out - theirs)).max() <= 8 * EPS, (seq, b, out, theirs)
            assert np.abs(rot.euler_to_matrix(out, seq) - R).max() <= LIMIT * EPS


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_near_lock_angles_are_scipys_where_scipy_is_well_defined(seq, rng):
    """Off lock by ``d`` beyond scipy's ``1e-7`` threshold, the angles are scipy's within their
    conditioning (each of alpha, gamma moves by about eps/d there), and they recompose R to rounding."""
    lo, hi = middle_locks(seq)
    for d in (1e-6, 1e-4, 1e-2):
        for b in (lo + d, hi - d):
            A = np.column_stack([rng.uniform(-3.1, 3.1, 50), np.full(50, b), rng.uniform(-3.1, 3.1, 50)])
            R = rot.euler_to_matrix(A, seq)
            theirs = _scipy_angles(R, seq)
            q = rot.matrix_to_quat(R)
            for out in (rot.matrix_to_euler(R, seq), rot.quat_to_euler(q, seq)):
                assert np.abs(_wrapped(out - theirs)).max() <= 64 * EPS / d, (seq, d, b)
                assert np.abs(rot.euler_to_matrix(out, seq) - R).max() <= LIMIT * EPS, (seq, d, b)


def test_scipy_zeroes_the_third_angle_inside_its_threshold_where_ours_recompose():
    """Within 1e-7 of lock scipy zeroes the third angle too (its angles no longer recompose R); ours
    do not zero it there: they are the angles of R."""
    A = np.array([[0.4, math.pi / 2 - 1e-9, -1.1]])
    R = rot.euler_to_matrix(A, "ZYX")
    theirs = _scipy_angles(R, "ZYX")
    ours = rot.matrix_to_euler(R, "ZYX")
    assert theirs[0, 2] == 0.0 and np.abs(rot.euler_to_matrix(theirs, "ZYX") - R).max() > 1e-10
    assert ours[0, 2] != 0.0 and np.abs(rot.euler_to_matrix(ours, "ZYX") - R).max() <= LIMIT * EPS


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_batch_and_single_paths_agree_bit_for_bit(seq, rng):
    """Over more than one block (512 rows) and its remainder, with exact locks, identities and signed
    zeros among random rows: the compiled batch path rounds exactly as the single-input path."""
    A = np.column_stack([rng.uniform(-3.1, 3.1, 600), rng.uniform(-1.5, 3.1, 600), rng.uniform(-3.1, 3.1, 600)])
    A[:8, 1] = middle_locks(seq) * 4
    R = rot.euler_to_matrix(A, seq)
    R[8:16] = np.stack([R for _, R in _locked_matrices(seq)])[:8]
    R[16] = np.eye(3)
    q = rot.matrix_to_quat(R)
    q[17] = [1.0, -0.0, 0.0, -0.0]
    q[18] = [0.0, 0.0, -1.0, 0.0]
    for fn, x in ((rot.euler_to_matrix, A), (rot.euler_to_quat, A), (rot.matrix_to_euler, R), (rot.quat_to_euler, q)):
        batch = fn(x, seq)
        single = np.stack([fn(row, seq) for row in x])
        assert np.array_equal(batch, single), (fn.__name__, seq)


def test_pi_lo_is_the_rounding_of_pi():
    with mpmath.workdps(50):
        assert float(euler_seq.PI_LO) == float(mpmath.pi - mpmath.mpf(math.pi))


@pytest.mark.parametrize("seq", EXTRINSIC)
def test_lock_sign_is_proved(seq):
    """The combination a locked matrix determines: ``alpha + s gamma`` for one sign, not the other."""
    for lock in euler_seq.lock_angles(seq):
        s = euler_seq.lock_sign(seq, lock)
        a, g = euler_seq.alpha, euler_seq.gamma
        other = euler_seq.extrinsic_matrix(seq, a - s * g, lock, 0) - euler_seq.extrinsic_matrix(seq, a, lock, g)
        assert not all(euler_seq.trig_is_zero(e) for e in other)


FUNCTIONS = (
    (rot.euler_to_matrix, [0.1, 0.2, 0.3]),
    (rot.matrix_to_euler, np.eye(3)),
    (rot.euler_to_quat, [0.1, 0.2, 0.3]),
    (rot.quat_to_euler, [1.0, 0.0, 0.0, 0.0]),
)


@pytest.mark.parametrize("bad", ["xxy", "xyZ", "xy", "xyzx", "", "abc", "xYz"])
def test_bad_sequence_raises_value_error_naming_seq(bad):
    for fn, arg in FUNCTIONS:
        with pytest.raises(ValueError, match="seq"):
            fn(arg, bad)


@pytest.mark.parametrize("bad", [3, None, b"xyz", ["x", "y", "z"]])
def test_non_str_sequence_raises_type_error_naming_seq(bad):
    for fn, arg in FUNCTIONS:
        with pytest.raises(TypeError, match="seq"):
            fn(arg, bad)


def test_bad_angles_still_name_angles():
    with pytest.raises(ValueError, match="angles"):
        rot.euler_to_matrix([0.1, np.nan, 0.3], "ZYX", degrees=True)
    with pytest.raises(TypeError, match="angles"):
        rot.euler_to_quat("abc", "zxz")


def table(measured) -> str:
    cols = (
        ("forward", "fwd"),
        ("matrix route angles", "angles"),
        ("matrix route recomposition at/near lock", "recomp@lock"),
        ("quat forward", "q fwd"),
        ("quat route angles", "q angles"),
        ("quat route angles, beta random", "q angles (random beta)"),
        ("quat route recomposition at/near lock", "q recomp@lock"),
        ("scipy forward", "scipy fwd"),
        ("scipy angles", "scipy angles"),
        ("scipy angles, beta random", "scipy angles (random beta)"),
        ("scipy recomposition at/near lock", "scipy recomp@lock"),
    )
    lines = ["| seq | " + " | ".join(c for _, c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for seq, w in measured.items():
        lines.append(f"| {seq} | " + " | ".join(f"{w.get(k, 0.0):.3g}" for k, _ in cols) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    import warnings

    warnings.simplefilter("ignore")
    print(table({seq: measure(seq, 2 if seq.isupper() else 3) for seq in CONVENTIONS}))
