"""The Euler-angle chapter's measurement over all 24 conventions (book/data/euler_conventions.json).

    python scripts/euler_data.py [--pairs 16] [--seed 6] [--out book/data/euler_conventions.json]
    python scripts/euler_data.py --check      # recompute, compare with the committed file, exit 1 if stale

Chapter 6 claims, for every one of the 24 conventions (12 axis sequences, extrinsic and intrinsic):

* **at and near gimbal lock** (the middle angle at each lock and 1e-8 inside it, the other two angles
  random), the angles returned by the matrix route (``matrix_to_euler``) and by the quaternion route
  (``quat_to_euler`` of ``matrix_to_quat``) recompose the rotation to a few eps, against a 50-digit
  mpmath reference, while scipy's ``as_euler`` misses it by more than 1e6 eps;
* **exactly locked** rotations (exact 0/+-1 middle rotation times a turn about the first extrinsic
  axis): both routes set the third angle to zero and return scipy's first angle within 8 eps;
* **the derivation** of each of the 12 extrinsic sequences: its extraction formulas, their signs
  checked against the parity rule, and the SymPy proof that the intrinsic sequence is the reversed
  extrinsic one.

Compiling the kernels of 24 conventions and the mpmath reference cost a reader's kernel minutes, so
the chapter runs :func:`near_lock` and :func:`exactly_locked` here on a few conventions (for
:func:`near_lock` the first of the file's cases, so its worst errors cannot exceed the file's) and
reads the rest from the file this command writes. The file records the command, the UTC date and the commit. Rerun it after changing
an Euler kernel; ``--check`` is the test that the file is current.
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from pathlib import Path

import mpmath as mp
import numpy as np
from scipy.spatial.transform import Rotation

import rotations as rot
from rotations.derivations import euler_seq

sys.path.insert(0, str(Path(__file__).resolve().parent))
from book_data import made_by  # noqa: E402  (the provenance every data file of the book records)

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "book" / "data" / "euler_conventions.json"
EPS = float(np.finfo(float).eps)
#: the 12 extrinsic sequences, then the 12 intrinsic ones (scipy's spelling)
CONVENTIONS = tuple(euler_seq.SEQUENCES) + tuple(s.upper() for s in euler_seq.SEQUENCES)
#: how far inside each lock the "near" cases sit
NEAR = 1e-8
#: the claims: our routes' worst recomposition error, scipy's least worst, our gap to scipy at exact lock (eps)
OURS_MAX, SCIPY_MIN, LOCKED_GAP_MAX = 4.0, 1e6, 8.0


def locks(seq: str) -> tuple[float, float]:
    """The two middle angles of the lock: 0 and pi (proper Euler), -pi/2 and pi/2 (Tait-Bryan)."""
    return (0.0, np.pi) if seq[0].lower() == seq[2].lower() else (-np.pi / 2, np.pi / 2)


def _mp_axis(axis: str, t) -> mp.matrix:
    c, s = mp.cos(t), mp.sin(t)
    return {"x": mp.matrix([[1, 0, 0], [0, c, -s], [0, s, c]]), "y": mp.matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": mp.matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis.lower()]


def mp_euler(seq: str, angles) -> mp.matrix:
    """R of the angles (floats, taken exactly) at mpmath's precision: extrinsic R_k(c) R_j(b) R_i(a),
    intrinsic R_i(a) R_j(b) R_k(c)."""
    Ri, Rj, Rk = (_mp_axis(ax, mp.mpf(float(t))) for ax, t in zip(seq, angles))
    return Rk * Rj * Ri if seq.islower() else Ri * Rj * Rk


def near_lock_cases(seq: str, pairs: int, seed: int) -> np.ndarray:
    """(4 * pairs, 3) angles: the middle one at each lock and NEAR inside it, the other two uniform in
    [-pi, pi) from a stream of each (convention, middle angle): fewer pairs are the first of the file's
    cases, so the chapter's sample is a subset of what the file measured."""
    lo, hi = locks(seq)
    betas = [lo, lo + NEAR, hi, hi - NEAR]
    return np.array([(a, b, g) for k, b in enumerate(betas)
                     for a, g in np.random.default_rng([seed, CONVENTIONS.index(seq), k]).uniform(-np.pi, np.pi, (pairs, 2))])


def near_lock(seq: str, pairs: int = 2, seed: int = 6) -> dict[str, float]:
    """Worst recomposition error (eps) of each route over :func:`near_lock_cases`: the rotation is the
    50-digit R of the angles rounded to doubles; each route's angles are recomposed at 50 digits."""
    with mp.workdps(50):
        cases = near_lock_cases(seq, pairs, seed)
        refs = [mp_euler(seq, c) for c in cases]
        Rf = np.array([[[float(M[i, j]) for j in range(3)] for i in range(3)] for M in refs])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # scipy's "Gimbal lock detected"
            routes = {"matrix": rot.matrix_to_euler(Rf, seq), "quat": rot.quat_to_euler(rot.matrix_to_quat(Rf), seq),
                      "scipy": Rotation.from_matrix(Rf).as_euler(seq)}

        def error(angles, ref):
            M = mp_euler(seq, angles)
            return float(max(abs(M[i, j] - ref[i, j]) for i in range(3) for j in range(3)) / EPS)

        return {k: max(error(a, M) for a, M in zip(v, refs)) for k, v in routes.items()}


def exactly_locked(seq: str) -> dict[str, float]:
    """Exactly locked rotations: the middle rotation at each lock rounded to its exact 0/+-1 entries,
    times a turn by 0.7, -2.5 or 3.0 about the first extrinsic axis; both routes. Returns the count and
    the worst gap to scipy's angles (eps); raises if a route does not zero the third angle or misses
    the lock's middle angle by more than eps."""
    elementary = {"x": rot.rot_x, "y": rot.rot_y, "z": rot.rot_z}
    axis = (seq[2] if seq.isupper() else seq[0]).lower()
    # one batch per route: the kernels near_lock compiled already
    betas = np.repeat(locks(seq), 3)
    middles = np.round(rot.euler_to_matrix(np.stack([0 * betas, betas, 0 * betas], axis=-1), seq))
    R = np.array([m @ elementary[axis](t) for m, t in zip(middles, (0.7, -2.5, 3.0) * 2)])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's "Gimbal lock detected"
        theirs = Rotation.from_matrix(R).as_euler(seq)
    worst, count = 0.0, 0
    for ours in (rot.matrix_to_euler(R, seq), rot.quat_to_euler(rot.matrix_to_quat(R), seq)):
        for o, th, b in zip(ours, theirs, betas):
            if not (o[2] == 0.0 == th[2] and abs(o[1] - b) <= EPS):
                raise AssertionError(f"{seq}: at beta = {b} the angles are {o}, scipy's {th}")
            gap = np.abs((o - th + np.pi) % (2 * np.pi) - np.pi).max()
            worst, count = max(worst, float(gap) / EPS), count + 1
    return {"count": count, "gap_to_scipy": worst}


def extraction_row(seq: str) -> dict:
    """The extraction of an extrinsic sequence as the derivation reads it off the product (indices from
    0): family, parity p, h, beta and gamma, each sign checked against the parity rule; and whether the
    intrinsic sequence is proved to be the reversed extrinsic one (a SymPy proof of a few seconds)."""
    i, j, k = euler_seq.axes(seq)
    e = euler_seq.extraction(seq)
    m = euler_seq.third(i, j)
    def sign(s):
        return "" if s > 0 else "-"
    return {"family": "proper" if e["proper"] else "Tait-Bryan",
            "p": euler_seq.parity(i, j, m if e["proper"] else k),
            "h": f"hypot(R{e['pc']}{i}, R{e['ps']}{i})",
            "beta": f"atan2(h, R{i}{i})" if e["proper"] else f"atan2({sign(e['sb'])}R{k}{i}, h)",
            "gamma": f"atan2({sign(e['ss'])}R{e['ps']}{i}, {sign(e['sc'])}R{e['pc']}{i})",
            "parity_rule": bool(euler_seq.parity_rule(seq)),
            "intrinsic_is_reversed_extrinsic": bool(euler_seq.intrinsic_is_reversed_extrinsic(seq))}


def check_claims(results: dict) -> list[str]:
    """The chapter's claims on a set of per-convention results; an empty list when all hold."""
    bad = []
    for seq, r in results.items():
        if max(r["matrix"], r["quat"]) > OURS_MAX:
            bad.append(f"{seq}: our recomposition error {max(r['matrix'], r['quat']):.2f} eps > {OURS_MAX}")
        if r["scipy"] <= SCIPY_MIN:
            bad.append(f"{seq}: scipy's worst recomposition error {r['scipy']:.3g} eps is not above {SCIPY_MIN:g}")
        if r["gap_to_scipy"] > LOCKED_GAP_MAX:
            bad.append(f"{seq}: at exact lock {r['gap_to_scipy']:.2f} eps from scipy's angles > {LOCKED_GAP_MAX}")
    return bad


def measure(pairs: int, seed: int) -> dict:
    return {seq: {**near_lock(seq, pairs, seed), **exactly_locked(seq)} for seq in CONVENTIONS}


def derivations() -> dict:
    rows = {seq: extraction_row(seq) for seq in euler_seq.SEQUENCES}
    bad = [seq for seq, r in rows.items() if not (r["parity_rule"] and r["intrinsic_is_reversed_extrinsic"])]
    if bad:
        raise AssertionError(f"the derivation fails for {bad}")
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=16, help="random (alpha, gamma) pairs per middle angle")
    parser.add_argument("--seed", type=int, default=6)
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--check", action="store_true", help="compare with --out instead of writing it")
    args = parser.parse_args(argv)
    results = measure(args.pairs, args.seed)
    rows = derivations()
    bad = check_claims(results)
    for line in bad:
        print("claim fails:", line, file=sys.stderr)
    if args.check:
        saved = json.loads(args.out.read_text(encoding="utf-8"))
        # our routes' figures are our kernels' and must match; scipy's only has to keep its claim
        stale = [f"{seq}.{k}: file {saved['results'][seq][k]!r}, now {r[k]!r}"
                 for seq, r in results.items() for k in ("matrix", "quat", "count")
                 if saved["results"].get(seq, {}).get(k) != r[k]]
        stale += [f"extraction of {seq}: file {saved.get('extraction', {}).get(seq)!r}, now {r!r}"
                  for seq, r in rows.items() if saved.get("extraction", {}).get(seq) != r]
        if saved.get("pairs") != args.pairs or saved.get("seed") != args.seed:
            stale.append(f"the file was made with --pairs {saved.get('pairs')} --seed {saved.get('seed')}")
        for line in stale:
            print("stale:", line, file=sys.stderr)
        if stale:
            print(f"rerun: python scripts/euler_data.py --pairs {args.pairs} --seed {args.seed}", file=sys.stderr)
        ok = not bad and not stale
        print(f"{args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}: "
              f"{'current' if ok else 'STALE or failing'} ({len(results)} conventions)")
        return 0 if ok else 1
    command = "python scripts/euler_data.py" + ("" if args.pairs == 16 else f" --pairs {args.pairs}") + \
              ("" if args.seed == 6 else f" --seed {args.seed}")
    data = {**made_by(command), "pairs": args.pairs, "seed": args.seed, "near": NEAR,
            "cases_per_convention": 4 * args.pairs, "results": results, "extraction": rows}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {args.out} ({len(results)} conventions, {4 * args.pairs} cases each)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
