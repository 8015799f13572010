"""The adversarial search: screen millions of sampled inputs in long double, refine the worst by a
few ulps, confirm the top candidates in mpmath; the regression file of worst inputs."""
from __future__ import annotations

import math
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .families_so3 import _qmul_scipy_ld, _qmul_scipy_mp, families
from .family import Args, Family, LdErr, MpErr, Outs, Params, ScipyFn
from .references import EULER_SEQS, LD, PI_LD, _ld, _ld_norm, mp
from .sampling import CHUNK, screening_precision

if TYPE_CHECKING:
    from os import PathLike

#: Functions the search finds above :data:`LIMIT_EPS`, with the reason and the fix that is pending
#: outside this module (the CLI still fails on them; the tests expect the failure strictly, so they
#: notice when the fix lands).
_SE3_Q = (
    "issue 29's SE(3) Jacobians, within its 8 eps but above this 4 (10**6 searches, seeds 1-3: up to 6.6 eps "
    "forward, 7.95 inverse): the coupling block Q's terms b (W V + V W), e1 (w.v) W and e3 (w.v) W^2 partly "
    "cancel, and the inverses' -J^-1 Q J^-1 is a product of 3x3 matrices whose diagonal cancels; the fix is Q and "
    "that product in double-double (rotations.derivations.eft) or a closed form of the inverse's block"
)
ABOVE_LIMIT: dict[str, str] = {
    "se3_left_jacobian": _SE3_Q,
    "se3_right_jacobian": _SE3_Q,
    "se3_left_jacobian_inv": _SE3_Q,
    "se3_right_jacobian_inv": _SE3_Q,
}
#: Functions the search finds worse than scipy's worst (within :data:`LIMIT_EPS`), likewise pending.
#: ``Rotation.apply`` was (2.48 eps against scipy's 2.28 on the 10**6 search of seed 3) until its
#: kernel took ``|q|^2 - 1`` exactly (``rotations.derivations.ops._rotated``): 1.6-1.7 eps now.
WORSE_THAN_SCIPY: dict[str, str] = {}
N_REFINE = 24  # candidates refined per function and path
REFINE_ROUNDS = 4
REFINE_TRIES = 24  # perturbations per candidate per round
N_CONFIRM = 8  # candidates confirmed in mpmath per function and path


#: scipy's error on a family uses ours unless the outputs differ in kind (here: quat_multiply).
_SCIPY_QUANTITY: dict[str, dict[str, tuple[LdErr, MpErr]]] = {"quat_multiply": {"quat": (_qmul_scipy_ld, _qmul_scipy_mp)}}


def _ours(fn: Callable[..., Any], args: Args, path: str) -> Outs:
    """Outputs of ``fn`` as a tuple of arrays, on the batch path or one call per row."""
    if path == "batch":
        r = fn(*args)
        return r if isinstance(r, tuple) else (r,)
    rows = [fn(*(a[i] for a in args)) for i in range(args[0].shape[0])]
    rows = [r if isinstance(r, tuple) else (r,) for r in rows]
    return tuple(np.array([r[k] for r in rows]) for k in range(len(rows[0])))


def _take(params: Params, idx: Any) -> Params:
    return {k: v[idx] for k, v in params.items()}


def _concat(chunks: Sequence[Params]) -> Params:
    return {k: np.concatenate([c[k] for c in chunks]) for k in chunks[0]}


def _perturb(rng: np.random.Generator, params: Params, m: int) -> Params:
    """``m`` copies of one parameter row, each component moved by up to 8 ulps (or kept); an Euler
    sequence index (``seq``) is kept."""
    out: Params = {}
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
    #: the worst input's parameter row ({name: value as lists}); an empty list when none was confirmed
    input: dict[str, Any] | list[Any]
    scipy_worst: float = math.nan
    scipy_input: dict[str, Any] | list[Any] = field(default_factory=list)
    #: all screened errors of the random sample (for histograms), ours and scipy's
    errors: NDArray[np.float64] | None = None
    scipy_errors: NDArray[np.float64] | None = None


def _row(params: Params, i: int) -> Params:
    return {k: v[i] for k, v in params.items()}


def _worst_first(err: ArrayLike, k: int) -> NDArray[np.intp]:
    """Indices of the ``k`` largest errors, ties in input order.

    A stable sort, because NumPy's default quicksort dispatches to CPU-specific SIMD sorts
    (AVX2, AVX-512) that order ties differently, and the search must name the same worst input
    on every machine (chapter 9 prints it under nbval).
    """
    return np.argsort(-np.asarray(err), kind="stable")[:k]


class _Top:
    """The ``k`` worst parameter rows seen so far."""

    k: int
    err: NDArray[np.float64]
    params: Params | None  # None until the first add

    def __init__(self, k: int) -> None:
        self.k, self.err, self.params = k, np.empty(0), None

    def add(self, err: NDArray[np.float64], params: Params) -> None:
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


def _screen(fam: Family, qfun: LdErr, params: Params, path: str, scipy: bool = False) -> tuple[Any, Outs]:
    args, ctx = fam.build(params)
    if scipy:
        outs = cast(ScipyFn, fam.scipy)(args)
    else:
        with np.errstate(all="ignore"):
            outs = _ours(fam.fn, args, path)
    with np.errstate(all="ignore"):
        return qfun(ctx, outs), outs


def _check_ranges(fam: Family, args: Args, outs: Outs) -> int:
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


def search_family(fam: Family, n: int, seed: int, *, paths: Sequence[str] = ("batch", "single"), with_scipy: bool = True,
                  keep_errors: bool = False, log: Callable[[Found], object] | None = None,
                  single_n: int | None = None) -> tuple[list[Found], int]:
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
    errs: dict[tuple[str, str], list[Any]] = {k: [] for k in tops}
    serrs: dict[str, list[Any]] = {q: [] for q in stops}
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
                souts = cast(ScipyFn, fam.scipy)(args)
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
    pooled: dict[str, _Top] = {}
    for (q, p), top in tops.items():
        pooled.setdefault(q, _Top(N_CONFIRM * len(paths)))
        order = _worst_first(top.err, N_CONFIRM)
        pooled[q].add(top.err[order], _take(cast(Params, top.params), order))
    found: list[Found] = []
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


def _refine(fam: Family, fld: LdErr, top: _Top, path: str, rng: np.random.Generator) -> int:
    """Perturb each candidate by a few ulps, keep what is worse; returns the number of inputs tried."""
    tried = 0
    rows = cast(Params, top.params)  # set wherever top.err has rows
    for i in range(len(top.err)):
        best_e, best = top.err[i], _row(rows, i)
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
        for k in rows:
            rows[k][i] = best[k]
    return tried


def zlib_crc(s: str) -> int:
    import zlib

    return zlib.crc32(s.encode())


def _confirm(fam: Family, q: str, fmp: MpErr, top: _Top, path: str, k: int = N_CONFIRM) -> tuple[float, dict[str, Any] | list[Any]]:
    """mpmath error of the top screened candidates (inputs rebuilt exactly); the worst, and its input."""
    order = _worst_first(top.err, k)
    worst = -1.0
    worst_in: dict[str, Any] | list[Any] = []
    for i in order:
        prm = _row(cast(Params, top.params), i)
        args1 = exact_args(fam, prm)
        e = evaluate(fam, q, prm, args1, path, fmp)
        if e > worst:
            worst, worst_in = e, {k: np.asarray(v).tolist() for k, v in prm.items()}
    return worst, worst_in


def exact_args(fam: Family, prm: Params) -> tuple[NDArray[np.float64], ...]:
    """The float64 arguments of one parameter row (inverse functions: rounded from 50 digits)."""
    if fam.exact_inputs:
        return tuple(np.asarray(a, dtype=np.float64) for a in fam.exact_inputs(prm))
    return tuple(np.asarray(a[0], dtype=np.float64) for a in fam.build({k: np.asarray(v)[None] for k, v in prm.items()})[0])


def evaluate(fam: Family, q: str, prm: Params, args1: Args, path: str, fmp: MpErr | None = None) -> float:
    """The 50-digit error of one input on ``path`` ("batch", "single" or "scipy")."""
    fmp = fmp or fam.quantities[q][1]
    with np.errstate(all="ignore"):
        if path == "single":
            r = fam.fn(*args1)
            outs = r if isinstance(r, tuple) else (r,)
        else:
            stacked = tuple(np.asarray(a)[None] for a in args1)
            r = cast(ScipyFn, fam.scipy)(stacked) if path == "scipy" else fam.fn(*stacked)
            r = r if isinstance(r, tuple) else (r,)
            outs = tuple(np.asarray(x)[0] for x in r)
    e = fmp(args1, prm, outs)
    return -1.0 if e is None or (isinstance(e, float) and math.isnan(e)) else float(e)


def search(n: int, seed: int, *, names: Collection[str] | None = None, paths: Sequence[str] = ("batch", "single"), with_scipy: bool = True,
           keep_errors: bool = False, log: Callable[[Found], object] | None = None,
           single_n: int | None = None) -> tuple[list[Found], dict[str, int]]:
    """Run :func:`search_family` for every family (or those in ``names``)."""
    screening_precision()
    results: list[Found] = []
    violations: dict[str, int] = {}
    for fam in families():
        if names and fam.function not in names:
            continue
        f, v = search_family(fam, n, seed, paths=paths, with_scipy=with_scipy, keep_errors=keep_errors, log=log, single_n=single_n)
        results += f
        violations[fam.function] = v
    return results, violations


def format_found(found: Iterable[Found]) -> str:
    head = ("function", "quantity", "path", "tried", "worst [eps]", "scipy worst", "worst input")
    body: list[tuple[str, str, str, str, str, str, str]] = []
    for f in found:
        sp_ = "-" if math.isnan(f.scipy_worst) else f"{f.scipy_worst:.2f}"
        inp = describe_input(cast(Params, f.input))
        body.append((f.function, f.quantity, f.path, str(f.tried), f"{f.worst:.2f}", sp_, inp))
    widths = [max(len(r[i]) for r in [head, *body]) for i in range(6)]
    lines = ["  ".join(h.ljust(w) if i not in (3, 4, 5) else h.rjust(w) for i, (h, w) in enumerate(zip(head, widths))) + "  " + head[6]]
    for r in body:
        lines.append("  ".join(c.ljust(w) if i not in (3, 4, 5) else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))) + "  " + r[6])
    return "\n".join(lines)


#: The regression file: every worst input the search ever confirmed (``--record``).
WORST_CASES = str(__import__("pathlib").Path(__file__).resolve().parents[2] / "tests" / "data" / "worst_cases.json")


def record(found: Iterable[Found], path: str | PathLike[str] = WORST_CASES) -> int:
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


def recheck(path: str | PathLike[str] = WORST_CASES) -> list[tuple[dict[str, Any], float, float]]:
    """(case, error on the batch path, error on the single path) for every regression input, in mpmath."""
    import json
    from pathlib import Path

    fams = {f.function: f for f in families()}
    out: list[tuple[dict[str, Any], float, float]] = []
    for c in json.loads(Path(path).read_text())["cases"]:
        fam = fams[c["function"]]
        prm = {k: np.asarray(v, dtype=np.float64) for k, v in c["params"].items()}
        args1 = exact_args(fam, prm)
        out.append((c, evaluate(fam, c["quantity"], prm, args1, "batch"), evaluate(fam, c["quantity"], prm, args1, "single")))
    return out


def describe_input(params: Mapping[str, Any]) -> str:
    """``k=value; ...`` of one parameter row, an Euler sequence index shown as its sequence."""
    return "; ".join(f"{k}={EULER_SEQS[int(round(float(v)))]!r}" if k == "seq" else f"{k}={_short(v)}" for k, v in params.items())


def _short(v: Any) -> str:
    return "[" + ", ".join(repr(float(x)) for x in np.ravel(v)) + "]" if np.ndim(v) else repr(float(v))
