"""What the search needs for one public function: :class:`Family`."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .references import F64Array

#: A parameter dict: float64 arrays of rows (what ``sample`` returns and the refinement perturbs), or one row.
Params = dict[str, Any]
#: What ``build`` hands the long-double references besides the arguments.
Ctx = dict[str, Any]
#: A function's arguments or outputs as a tuple: batch arrays, or one row's.
Args = tuple[Any, ...]
Outs = tuple[Any, ...]
#: ``ld_err(ctx, outs)``: the screened errors in eps, one per row (NaN where not measured).
LdErr = Callable[[Ctx, Outs], F64Array]
#: ``mp_err(args_row, params_row, outs_row)``: the 50-digit error of one row in eps (NaN or None where not measured).
MpErr = Callable[[Args, Params, Outs], float | None]
#: ``scipy(args)``: scipy's outputs shaped like ours.
ScipyFn = Callable[[Args], Outs]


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
    fn: Callable[..., Any]
    sample: Callable[[np.random.Generator, int], Params]
    build: Callable[[Params], tuple[Args, Ctx]]
    quantities: dict[str, tuple[LdErr, MpErr]]
    scipy: ScipyFn | None = None
    exact_inputs: Callable[[Params], Args] | None = None
    #: the domain, in words (docs and chapter 9)
    domain: str = ""
    #: ``project(params) -> params``: brings the refinement's perturbed rows back into the domain
    project: Callable[[Params], Params] | None = None


def _rotvec_family_build(params: Params) -> tuple[Args, Ctx]:
    w = params["w"]
    return (w,), {"w": w}


def _scipy() -> Any:
    from scipy.spatial.transform import Rotation  # a reference only; never imported by the package

    return Rotation


def _quiet(f: Callable[[Args], Outs]) -> ScipyFn:
    """scipy warns at gimbal lock; the warning is not an error here."""

    def run(args: Args) -> Outs:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return f(args)

    return run
