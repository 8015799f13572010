"""Data files behind the book's heavy figures (book/data/*.json).

    python scripts/book_data.py accuracy [--n 20000] [--seed 0] [--out book/data/accuracy.json]
    python scripts/book_data.py calculus [--out book/data/calculus_accuracy.json]

``accuracy`` runs what the verified-numerics appendix shows but cannot afford to recompute in a
reader's kernel: the stress-set measurement of every public function on both paths (twice, to show
that it is deterministic), and the adversarial search of ``rotations.accuracy.search`` (N inputs per
function, batch path, scipy beside ours) with every screened error binned for the histograms. The
file records the command, the UTC date and the commit it was made at; the appendix prints them
under each figure and re-derives a sample of the file through the same code (the stress-set rows of
one function, the mpmath error at every recorded worst input), so a file that no longer matches the
kernels fails the notebook's test. ``calculus`` does the same for the stress-set table of the
Jacobians and the Euler-rate matrix (``rotations.accuracy.calculus``), read by the calculus chapter.
Rerun both after changing a kernel.
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "book" / "data"

#: Histogram bins of the search's screened errors, in eps; errors are clipped into [1e-3, 10].
HIST_EDGES = np.geomspace(1e-3, 1e1, 41)
HIST_LO, HIST_HI = 1e-3, 10.0


def made_by(command: str) -> dict:
    """The command, the UTC time, and the commit of the package code it ran (``+dirty`` when
    rotations/ had uncommitted changes): what every data file of the book records
    (scripts/euler_data.py too)."""

    def git(*args):
        try:
            return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""

    commit = git("rev-parse", "--short=7", "HEAD") or "unknown"
    if git("status", "--porcelain", "--", "rotations"):
        commit += "+dirty"
    return {"command": command, "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": commit}


def provenance(command: str) -> dict:
    """:func:`made_by` and the versions of what computed the figures."""
    import mpmath
    import scipy

    return {
        **made_by(command),
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "mpmath": mpmath.__version__,
    }


def histogram(errors) -> list[int]:
    e = np.asarray(errors, dtype=float)
    e = e[~np.isnan(e)]
    counts, _ = np.histogram(np.clip(e, HIST_LO, HIST_HI), bins=HIST_EDGES)
    return counts.tolist()


def stress_data(accuracy) -> dict:
    ms = accuracy.measure()
    rows = accuracy.table(ms)
    again = accuracy.table(accuracy.measure())
    # the worst error per stress angle (batch path) of each function of one rotation angle
    by_theta = {}
    for m in ms:
        if m.path != "batch" or m.function in ("hat", "rot_x", "rot_y", "rot_z") or np.isnan(m.thetas).all():
            continue
        t = m.thetas
        keep = ~np.isnan(t)
        ts = sorted(set(t[keep].tolist()))
        worst = [float(m.errors[keep][t[keep] == x].max()) for x in ts]
        name = f"{m.function} ({m.quantity})" if m.function in ("matrix_to_axis_angle", "quat_to_rotvec") else m.function
        by_theta[name] = {"theta": ts, "worst": worst}
    gimbal = []
    for m in ms:
        if m.function == "matrix_to_euler" and m.path == "batch":
            kinds = np.array([c.data["kind"] for c in m.cases])
            for kind in ("lock", "near", "away"):
                sel = kinds == kind
                if sel.any():
                    gimbal.append({"quantity": m.quantity, "beta": kind, "max": float(m.errors[sel].max()), "inputs": int(sel.sum())})
    return {
        "n_rotvecs": len(accuracy.rotvec_cases()),
        "n_euler": len(accuracy.euler_cases()),
        "thetas": [label for label, _ in accuracy.THETAS],
        "self_check": accuracy.self_check(),
        "rows": [{"function": f, "quantity": q, "path": p, "max_eps": float(e), "worst_input": w} for f, q, p, e, w in rows],
        "second_run_identical": [r[:4] + (r[4],) for r in rows] == [r[:4] + (r[4],) for r in again],
        "failures": len(accuracy.failures(ms)),
        "by_theta": by_theta,
        "gimbal": gimbal,
    }


def search_data(accuracy, n: int, seed: int) -> dict:
    found, violations = accuracy.search(n, seed, paths=("batch",), keep_errors=True)
    return {
        "n": n,
        "seed": seed,
        "paths": ["batch"],
        "hist_edges": HIST_EDGES.tolist(),
        "range_violations": {k: int(v) for k, v in violations.items()},
        "found": [
            {
                "function": f.function,
                "quantity": f.quantity,
                "path": f.path,
                "tried": f.tried,
                "worst": f.worst,
                "input": f.input,
                "scipy_worst": None if math.isnan(f.scipy_worst) else f.scipy_worst,
                "scipy_input": f.scipy_input or None,
                "hist": histogram(f.errors),
                "scipy_hist": None if f.scipy_errors is None else histogram(f.scipy_errors),
                "sampled": int(np.size(f.errors)),
            }
            for f in found
        ],
    }


def accuracy_file(n: int, seed: int, out: Path) -> Path:
    from rotations import accuracy

    cmd = "python scripts/book_data.py accuracy" + (f" --n {n}" if n != 20_000 else "") + (f" --seed {seed}" if seed else "")
    t0 = time.perf_counter()
    data = {"about": "stress-set table and adversarial search of rotations.accuracy, read by book/a1_verified_numerics.ipynb",
            **provenance(cmd)}
    data["stress"] = stress_data(accuracy)
    print(f"stress set measured ({time.perf_counter() - t0:.0f} s)", flush=True)
    data["search"] = search_data(accuracy, n, seed)
    data["seconds"] = round(time.perf_counter() - t0)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1, allow_nan=False) + "\n")
    print(f"wrote {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out} ({data['seconds']} s)")
    return out


def calculus_file(out: Path) -> Path:
    from rotations.accuracy import calculus

    t0 = time.perf_counter()
    data = {"about": "stress-set table of rotations.accuracy.calculus, read by book/10_calculus_so3.ipynb",
            **provenance("python scripts/book_data.py calculus")}
    data["rows"] = [{"function": f, "quantity": q, "path": p, "max_eps": float(e), "worst_input": w}
                    for f, q, p, e, w in calculus.table()]
    data["seconds"] = round(time.perf_counter() - t0)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1, allow_nan=False) + "\n")
    print(f"wrote {out} ({data['seconds']} s)")
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python scripts/book_data.py", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    acc = sub.add_parser("accuracy", help="book/data/accuracy.json: stress-set table and adversarial search")
    acc.add_argument("--n", type=int, default=20_000, help="search inputs per function (default %(default)s)")
    acc.add_argument("--seed", type=int, default=0, help="seed of the search (default %(default)s)")
    acc.add_argument("--out", type=Path, default=DATA / "accuracy.json")
    cal = sub.add_parser("calculus", help="book/data/calculus_accuracy.json: the calculus kernels' stress-set table")
    cal.add_argument("--out", type=Path, default=DATA / "calculus_accuracy.json")
    args = parser.parse_args(argv)
    if args.what == "accuracy":
        accuracy_file(args.n, args.seed, args.out.resolve())
    elif args.what == "calculus":
        calculus_file(args.out.resolve())
    return 0


if __name__ == "__main__":
    sys.exit(main())
