"""Accuracy of every public function against a 50-digit mpmath reference, in units of float64 eps.

``python -m rotations.accuracy``: the stress table, or the adversarial search (``--search N``)."""
from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import numpy as np

from .references import EPS, mp
from .sampling import screening_precision
from .search import N_CONFIRM, format_found, record, search
from .stress import LIMIT_EPS, failures, format_table, measure, table


def _search_cli(args: argparse.Namespace) -> int:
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


def main(argv: Sequence[str] | None = None) -> int:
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
